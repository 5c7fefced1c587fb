"""Fast exact forms of the interpreter's multi-precision subroutines (shared by the op modules).

``scalar``, ``vector`` and ``trig`` each keep a register-level model of the flight code built
from small word primitives (``_mp``, ``_das``, ``_sx``, ``_oc`` ...).  Those models are the
reference; this module computes the same words with the primitives inlined, because in
CPython the calls and the tuples they return, not the arithmetic, were most of an op's time.
``tests/interp/test_fast_words.py`` checks every function here against the reference models
over random words (both zeros, mixed-sign DPs, overflowing sums included).

Every function is a numba kernel (``agc.jit.kernel``; plain Python with ``AGC_JIT=0``).  The
word-level ones (``dmpsub``, ``dsqsub``, ``das``, ``tpsum``) are cheap to call from Python as
well; the whole-subroutine ones (``dotsub``, ``vsqsub``, ``vxv``, ``sine``, ``sqrtsub``,
``unitdv``) let an op pay the ~0.3 us numba call a few times instead of running dozens of
small Python calls.  What touches the OpContext (OVFIND, the OVERFLOW fix-up, aborts) is left
to the callers, which get the raw sums or a flag to test.

Representation.  Inputs and outputs are 15-bit words (memory format).  Inside, sums are done
on 16-bit ones'-complement accumulator values exactly as the CPU does (REF §1): ``s = a + b``
with the end-around carry ``if s > 0xFFFF: s -= 0xFFFF``.  That keeps +0/-0 right without any
special case (+0 + +0 = +0, anything else summing to zero gives -0), and the 16-bit value
carries the overflow in bits 16/15.

MP is done on magnitudes and signs: MP(A, K) has magnitude |A||K| and, when K is not +-0,
the sign sign(A) xor sign(K) on both words (a zero A gives signed zeros); a +-0 K gives +0,+0
(REF §3).  So ``sign = (sa != sk) and mk`` covers every case, and the 16-bit value of a
negative word of magnitude p is ``0xFFFF - p``.
"""

from __future__ import annotations

from agc.jit import kernel
from agc.word import dp_from_float

from . import regs as _regs

__all__ = ["dmpsub", "dsqsub", "das", "tpsum", "dotsub", "vsqsub", "vxv", "sine", "sqrtsub",
           "unitdv"]


# --- the steps the word-level kernels are made of (numba inlines them where they are called) --
@kernel(inline=True)
def _mag(w):
    """A 15-bit word as (magnitude, negative)."""
    if w & 0o40000:
        return 0o77777 - w, True
    return w, False


@kernel(inline=True)
def _mp16(ma, sa, mk, sk):
    """MP from the magnitudes and signs of A (ma, sa) and K (mk, sk): the product's (hi, lo)
    as 16-bit values, negative when the signs differ and K is not +-0."""
    p = ma * mk
    if sa != sk and mk:
        return 0o177777 - (p >> 14), 0o177777 - (p & 0o37777)
    return p >> 14, p & 0o37777


@kernel(inline=True)
def _das16(hi, lo, a, l):  # noqa: E741
    """DAS on 16-bit values: (hi, lo) + (a, l), the low sum's overflow carried into the high
    sum.  Returns (hi, lo): hi the raw 16-bit sum (its overflow kept, for ``_carry``), lo the
    corrected low word as a 16-bit value."""
    lo += l
    if lo > 0o177777:
        lo -= 0o177777
    hi += a
    if hi > 0o177777:
        hi -= 0o177777
    t = lo & 0o140000
    if t == 0o040000:
        lo &= 0o37777
        hi += 1
        if hi > 0o177777:
            hi -= 0o177777
    elif t == 0o100000:
        lo |= 0o140000
        hi += 0o177776
        if hi > 0o177777:
            hi -= 0o177777
    return hi, lo


@kernel(inline=True)
def _carry(hi):
    """A DAS's high sum -> (A, hi): A its net overflow as the DAS leaves it in A (+1, -1 =
    177776, or +0), hi the sum corrected (the word wraps) as a 16-bit value."""
    t = hi & 0o140000
    if t == 0o040000:
        return 1, hi & 0o37777
    if t == 0o100000:
        return 0o177776, hi | 0o140000
    return 0, hi


@kernel
def dmpsub(m0, m1, x0, x1):
    """DMPSUB: (m0, m1) x (x0, x1) -> the TP words (p0, p1, p2), exactly as the flight
    sequence: minor x minor keeps its high word only; x1*m0 and m1*x0 are added with DAS into
    (p1, p2); the carry out of p1 and x0*m0 are then added with DAS into (p0, p1)."""
    a0, s0 = _mag(m0)
    a1, s1 = _mag(m1)
    b0, t0 = _mag(x0)
    b1, t1 = _mag(x1)
    h, _ = _mp16(a1, s1, b1, t1)                    # MP m1, x1: the high word only
    # MP x1, m0; DAS (+0, h) += it.  The high sum cannot overflow (|hi| <= 16382, plus at most
    # one carry), so its 16-bit value is already a corrected word.
    hi, lo = _mp16(b1, t1, a0, s0)
    hi, lo = _das16(hi, lo, 0, h)
    # MP m1, x0; DAS into (hi, lo), keeping the carry out
    hi2, lo2 = _mp16(a1, s1, b0, t0)
    hi, lo = _das16(hi, lo, hi2, lo2)
    p2 = lo
    carry, hi = _carry(hi)
    # MP m0, x0; DAS (carry, hi) += it; the final overflow is dropped
    hi3, lo3 = _mp16(a0, s0, b0, t0)
    hi, lo = _das16(hi3, hi, carry, lo3)
    return _oc(hi), _oc(lo), _oc(p2)


@kernel
def dsqsub(m0, m1):
    """DSQSUB: (m0, m1)^2 -> the TP words: minor^2 (high word only) into the low word, the
    cross product doubled with DDOUBL (its high word keeping a 16-bit overflow) added with DAS,
    then major^2 with the carry.  Squares are positive, so their words are too."""
    a0, s0 = _mag(m0)
    a1, s1 = _mag(m1)
    h, _ = _mp16(a1, s1, a1, s1)
    hi, lo = _mp16(a1, s1, a0, s0)                  # MP m1, m0
    hi, lo = _das16(hi, lo, hi, lo)                 # DDOUBL
    hi, lo = _das16(hi, lo, 0, h)                   # DAS (+0, h) += (hi, lo)
    p2 = lo
    carry, hi = _carry(hi)
    hi3, lo3 = _mp16(a0, s0, a0, s0)                # DAS (carry, hi) += MP m0, m0
    hi, lo = _das16(hi3, hi, carry, lo3)
    return _oc(hi), _oc(lo), _oc(p2)


@kernel
def das(k0, k1, a, l):  # noqa: E741
    """DAS: the words (k0, k1) += the 16-bit (A, L); returns (k0', k1', A') with A' the net
    overflow of the high sum as A holds it (+1, -1 = 177776, or +0).  The same contract as the
    reference ``regs._das``."""
    hi, lo = _das16(_sx(k0), _sx(k1), a, l)
    carry, hi = _carry(hi)
    return _oc(hi), _oc(lo), carry


@kernel
def tpsum(k0, k1, k2, x0, x1, x2):
    """The TP sum of DOTSUB/VSQSUB: DAS of the minor pairs, then AD of both major words and
    the DAS carry.  Returns (A, w1, w2): A the 16-bit sum of the majors (overflow kept, for the
    caller's test), w1, w2 the summed minor words.  (Ones'-complement addition is commutative
    and associative, zeros included, so the order of the three major terms does not matter.)"""
    hi, lo = _das16(_sx(k1), _sx(k2), _sx(x1), _sx(x2))
    carry, hi = _carry(hi)
    return _add(_add(_sx(x0), _sx(k0)), carry), _oc(hi), _oc(lo)


# ============================================================================================
# Whole subroutines as kernels: one call per DOTSUB / VSQSUB / VXV / SINE / SQRTSUB / UNITDV,
# so that an op pays numba's call overhead (~0.3 us) a few times, not per primitive.  The
# rare paths that touch the OpContext (OVERFLOW fix-ups, OVFIND, aborts) stay with the caller:
# the kernels return the raw 16-bit sums or a flag for it to test.
# ============================================================================================
@kernel
def dotsub(m0, m1, m3, m4, m5, m6, x0, x1, y0, y1, z0, z1):
    """DOTSUB's arithmetic: the three DMPSUB products, X + Y (the BUF sum), then + Z.
    Returns (A1, A2, s1, s2): A1 the 16-bit major sum of X + Y (its overflow is tested by the
    caller: OVFIND, the junk word), A2 that of the final sum (OVERFLOW if it overflowed),
    s1, s2 the final minor words."""
    p0, p1, p2 = dmpsub(m0, m1, x0, x1)
    q0, q1, q2 = dmpsub(m3, m4, y0, y1)
    r0, r1, r2 = dmpsub(m5, m6, z0, z1)
    a1, b1, b2 = tpsum(p0, p1, p2, q0, q1, q2)
    b0 = (a1 & 0o37777) | ((a1 >> 1) & 0o40000)
    a2, s1, s2 = tpsum(r0, r1, r2, b0, b1, b2)
    return a1, a2, s1, s2


@kernel
def vsqsub(m0, m1, m3, m4, m5, m6):
    """VSQSUB's arithmetic (DSQSUB three times, then the sums of ``dotsub``)."""
    p0, p1, p2 = dsqsub(m0, m1)
    q0, q1, q2 = dsqsub(m3, m4)
    r0, r1, r2 = dsqsub(m5, m6)
    a1, b1, b2 = tpsum(p0, p1, p2, q0, q1, q2)
    b0 = (a1 & 0o37777) | ((a1 >> 1) & 0o40000)
    a2, s1, s2 = tpsum(r0, r1, r2, b0, b1, b2)
    return a1, a2, s1, s2


@kernel
def vxv(u0, u1, v0, v1, w0, w1, x0, x1, y0, y1, z0, z1):
    """VXV's arithmetic, MPAC (u, v, w) x X (x, y, z): six DMPSUBs and three DAS differences.
    Returns the seven MPAC words before any OVERFLOW fix-up and the three DAS overflows
    (A values: +1, 177776 or +0) of the Z, Y and X components, which the caller fixes in that
    order."""
    a0, a1, _ = dmpsub(w0, w1, x0, x1)                      # x w
    b0, b1, _ = dmpsub(~v0 & 0o77777, ~v1 & 0o77777, x0, x1)  # -x v
    d0, d1, _ = dmpsub(~w0 & 0o77777, ~w1 & 0o77777, y0, y1)  # -y w
    e0, e1, _ = dmpsub(u0, u1, y0, y1)                      # y u
    f0, f1, _ = dmpsub(~u0 & 0o77777, ~u1 & 0o77777, z0, z1)  # -z u
    g0, g1, g2 = dmpsub(v0, v1, z0, z1)                     # z v
    r0, r1, ovz = das(b0, b1, _sx(e0), _sx(e1))
    q0, q1, ovy = das(a0, a1, _sx(f0), _sx(f1))
    p0, p1, ovx = das(g0, g1, _sx(d0), _sx(d1))
    return p0, p1, g2, q0, q1, r0, r1, ovz, ovy, ovx


# --- word helpers for the kernels below: ``regs``'s primitives compiled (numba inlines them),
# and kernel forms of the others (``regs._mp`` and ``regs._dv`` call helpers numba cannot) ---
_sx = kernel(inline=True)(_regs._sx)
_oc = kernel(inline=True)(_regs._oc)
_add = kernel(inline=True)(_regs._add)
_ovf = kernel(_regs._ovf)
_cls = kernel(_regs._ccs)


@kernel
def _dabs(w):
    m = (~w & 0o77777) if w & 0o40000 else w
    return m - 1 if m > 1 else 0


@kernel
def _bzf(v):
    return v == 0 or v == 0o177777


@kernel
def _bzmf(v):
    return v == 0 or (v & 0o100000) != 0


@kernel
def _int(w):
    return -(~w & 0o77777) if w & 0o40000 else w


@kernel
def _mp(a, b):
    """MP of two 15-bit words -> (hi, lo) words (REF §3, as ``vector._mp``)."""
    if b == 0 or b == 0o77777:
        return 0, 0
    if a == 0 or a == 0o77777:
        if (a == 0) == ((b & 0o40000) != 0):
            return 0o77777, 0o77777
        return 0, 0
    p = _int(a) * _int(b)
    m = -p if p < 0 else p
    hi = m >> 14
    lo = m & 0o37777
    if p < 0:
        return ~hi & 0o77777, ~lo & 0o77777
    return hi, lo


@kernel
def _ddoubl(a, l):  # noqa: E741
    lsw = _add(l, l)
    msw = _add(a, a)
    o = _ovf(lsw)
    if o == 1:
        msw = _add(msw, 1)
    elif o == -1:
        msw = _add(msw, 0o177776)
    return msw, _sx(_oc(lsw))


@kernel
def _dv(a, l, d):  # noqa: E741
    """DV for a dividend below the divisor (or zero), as ``vector._dv``."""
    a15 = _oc(a)
    l15 = l & 0o77777
    if a15 == 0 or a15 == 0o77777:
        hi = 0o77777 if l15 & 0o40000 else 0
        lo = l15
    else:
        hi = a15
        lo = l15
        if (l15 & 0o40000) != (a15 & 0o40000):
            if l15 == 0 or l15 == 0o77777:
                lo = 0o77777 if a15 & 0o40000 else 0
            else:
                mh = _int(a15 if not a15 & 0o40000 else ~a15 & 0o77777) - 1
                ml = 0o40000 - (l15 if not l15 & 0o40000 else ~l15 & 0o77777)
                if a15 & 0o40000:
                    hi = ~mh & 0o77777
                    lo = ~ml & 0o77777
                else:
                    hi = mh
                    lo = ml
    abs_a = (~hi & 0o77777) if hi & 0o40000 else hi
    abs_l = (~lo & 0o77777) if lo & 0o40000 else lo
    abs_k = (~d & 0o77777) if d & 0o40000 else d
    if abs_a > abs_k or (abs_a == abs_k and abs_l != 0):
        raise AssertionError("DV with a dividend not smaller than the divisor")
    if abs_a == 0 and abs_l == 0:
        if (l15 & 0o40000) == (d & 0o40000):
            w = 0o37777 if abs_k == 0 else 0
        else:
            w = 0o40000 if abs_k == 0 else 0o77777
        return _sx(w), l
    if abs_a == abs_k:
        return _sx(0o37777 if hi == d else 0o40000), _sx(hi)
    mag = abs_a * 0o40000 + abs_l
    neg_n = (hi & 0o40000) != 0
    neg_d = (d & 0o40000) != 0
    qm = mag // abs_k
    rm = mag - qm * abs_k
    q = qm if neg_n == neg_d else ~qm & 0o77777
    if rm == 0:
        r = 0o77777 if neg_n else 0
    else:
        r = ~rm & 0o77777 if neg_n else rm
    return _sx(q), _sx(r)


@kernel
def _incr(w):
    return _oc(_add(1, _sx(w)))


@kernel
def _dim(w):
    if w == 0 or w == 0o77777:
        return w
    return _oc(_add(_sx(w), 0o177776 if not w & 0o40000 else 1))


# --- SIN (trig._sine) ------------------------------------------------------------------------
# Hastings' coefficients, the DP words of trig.SIN_COEFFS (the same decimals; a test checks
# they agree).  A global tuple: numba compiles it in as a constant.
SIN_COEFFS = tuple(dp_from_float(v) for v in
                   (+.3926990796, -.6459637111, +.318758717, -.074780249, +.009694988))


@kernel
def sine(hi, lo):
    """trig._sine on MPAC = (hi, lo): returns the TP result words and the MCT from SINE."""
    l2 = _add(_sx(lo), _sx(lo))
    a = _add(_sx(hi), _sx(hi))
    o = _ovf(l2)
    if o == 1:
        a = _add(a, 1)
    elif o == -1:
        a = _add(a, 0o177776)
    l2 = _oc(l2)
    if _ovf(a) != 0:                    # |2x| >= 1: drop a half turn and complement
        a = ~a & 0o177777
        l2 = ~l2 & 0o77777
        cost = 15
    else:
        cost = 12
    m0 = _oc(a)
    m1 = l2
    d = _add(_sx(m0), _sx(m0))
    cost += 6
    o = _ovf(d)
    if o != 0:                          # |y| >= 1/2: y := +-1 - y
        one = 0o040000 if o == 1 else 0o137777
        m0 = _oc(_add(one, _sx(~m0 & 0o77777)))
        m1 = ~m1 & 0o77777
        cost += 15
    else:
        cost += 1
    y0 = m0
    y1 = m1
    z0, z1, _ = dsqsub(m0, m1)
    # POLY (Horner, DP coefficients, TP products truncated by the DAS into the DP)
    m0 = SIN_COEFFS[4][0]
    m1 = SIN_COEFFS[4][1]
    m2 = 0
    for i in range(3, -1, -1):
        m0, m1, m2 = dmpsub(m0, m1, z0, z1)
        m0, m1, _ = das(m0, m1, _sx(SIN_COEFFS[i][0]), _sx(SIN_COEFFS[i][1]))
    m0, m1, m2 = dmpsub(m0, m1, y0, y1)
    for _ in range(2):                  # TP shift left one, twice
        m1, m2, carry = das(m1, m2, _sx(m1), _sx(m2))
        m0 = _oc(_add(_add(carry, _sx(m0)), _sx(m0)))
    # the straight-line MCT: DSQSUB call, POLY (4 steps), DMPSUB call, the two shifts
    return m0, m1, m2, cost + 7 + 1 + 33 + (34 + 4 * 61 + 3 * 7 + 2) + 5 + 49 + 2 * 11 + 1


# --- SQRTSUB and UNITDV (vector._sqrtsub, vector._unitdv and what they call) -----------------
_SLOPEHI, _BIASHI, _SLOPELO, _BIASLO = 0o22650, 0o06552, 0o32506, 0o04604


@kernel
def _halve(t0, t1):
    hi, lo = _mp(t0, 0o20000)
    return hi, _oc(_add(_sx((t1 >> 1) | (t1 & 0o40000)), _sx(lo)))


@kernel
def _tp_shift_left(t0, t1, t2):
    t1, t2, ov = das(t1, t2, _sx(t1), _sx(t2))
    acc = _add(_add(ov, _sx(t0)), _sx(t0))
    return _oc(acc), t1, t2, acc


@kernel
def _cyl_edit(w):
    return ((w << 1) | (w >> 14)) & 0o77777


@kernel
def _sqrt_core(m0, m1, slope, bias):
    hi, _ = _mp(slope, m0)
    buf = _oc(_add(_sx(hi), _sx(bias)))
    q1, _ = _dv(_sx(m0), 0, buf)
    h, _ = _mp(_oc(q1), 0o20000)
    x1 = _oc(_add(_sx(h), _sx(buf)))
    r0, r1 = _mp(x1, 0o20000)
    qa, ra = _dv(_sx(m0), _sx(m1), x1)
    q2, _ = _dv(ra, 0, x1)
    r0, r1, ov = das(r0, r1, qa, q2)
    cost = 8 + 53
    if ov == 0:
        return r0, r1, cost + 2 + 2
    return 0o37777, 0o37777, cost + 3 + 8


@kernel
def sqrtsub(t0, t1, t2):
    """vector._sqrtsub on the TP (t0, t1, t2): returns (r0, r1, t2, n, cost, abort) with
    abort = 1 where the flight code aborts (1302, a negative argument; the caller raises)."""
    n = 0
    cost = 4 + 2
    k = _cls(t0)
    if k == 2:  # SQRTNEG
        cost += 1 + 2
        if _dabs(t0) > 0:
            return 0, 0, t2, n, cost, 1
        cost += 2
        k1 = _cls(t1)
        if k1 == 2:
            return 0, 0, t2, n, cost, 1
        cost += (3 if k1 == 0 else 1) + 6
        return 0, 0, t2, n, cost, 0
    if k != 0:  # high word zero: shift left 14
        cost += (1 if k == 1 else 0) + 6 + 4 + 2
        t0, t1, t2 = t1, t2, 0
        n = 7
        k = _cls(t0)
        if k == 2:
            return 0, 0, t2, n, cost + 1 + 3 + 6, 0
        if k != 0:
            cost += (1 if k == 1 else 0) + 4 + 4 + 2
            t0, t1 = t1, 0
            n = 14
            k = _cls(t0)
            if k == 1:
                return t0, t1, t2, n, cost + 2, 0
            if k == 2:
                return 0, 0, t2, n, cost + 1 + 3 + 6, 0
            if k == 3:
                return 0, 0, t2, n, cost + 1 + 6, 0
    cost += 1
    acc = _add(_dabs(t0), 0o160001)  # _sx(MINUS_HALF_PLUS_2)
    cost += 2 + 1
    if not _bzmf(acc):  # argument >= .5: halve, ARGHI
        cost += 2 + 16
        h0, h1 = _halve(t0, t1)
        r0, r1, k = _sqrt_core(h0, h1, _SLOPEHI, _BIASHI)
        return r0, r1, t2, n, cost + k, 0
    cost += 1 + 2 + 1
    acc = _add(acc, 0o10000)
    if not _bzmf(acc):  # [.25, .5): halve, ARGLO
        cost += 2 + 16
        h0, h1 = _halve(t0, t1)
        r0, r1, k = _sqrt_core(h0, h1, _SLOPELO, _BIASLO)
        return r0, r1, t2, n, cost + 1 + k, 0
    cost += 1
    while True:  # SQRTNORM; dest 0 = hi, 1 = shift by two more, 2 = lo
        n += 1
        t0, t1, t2, acc = _tp_shift_left(t0, t1, t2)
        cost += 17
        c1 = _cyl_edit(_oc(_add(acc, acc)))
        k1 = _cls(c1)
        cost += 2
        if k1 == 2:
            dest = 0
        elif k1 == 1:
            dest = 1
        elif k1 == 3:
            dest = 2
        else:
            cost += 2
            k2 = _cls(_cyl_edit(c1))
            if k2 == 3:
                raise AssertionError("SQRT normalization: CYL -0")
            dest = 1 if k2 == 0 else (0 if k2 == 1 else 2)
        cost += 1
        if dest == 0:
            r0, r1, k = _sqrt_core(t0, t1, _SLOPEHI, _BIASHI)
            return r0, r1, t2, n, cost + k, 0
        if dest == 2:
            r0, r1, k = _sqrt_core(t0, t1, _SLOPELO, _BIASLO)
            return r0, r1, t2, n, cost + 1 + k, 0
        t0, t1, t2, _ = _tp_shift_left(t0, t1, t2)
        cost += 11


@kernel
def _final_sign(q0, q1, neg, cost):
    cost += 2 + 2
    if neg:
        return ~q0 & 0o77777, ~q1 & 0o77777, cost + 4 + 3 + 2 + 2
    return q0, q1, cost + 2


@kernel
def _finaldv(acc, q0, d0, neg):
    a, _ = _dv(acc, 0, d0)
    return _final_sign(q0, _oc(a), neg, 2 + 7)


@kernel
def _genddv(a, l, d0, d1, neg):  # noqa: E741
    qa, ra = _dv(a, l, d0)
    q = _oc(qa)
    r = _oc(ra)
    h, _ = _mp(~q & 0o77777, d1)
    acc = _add(_sx(h), _sx(r))
    cost = 7 + 3 + 2 + 4 + 2 + 2
    if _ovf(acc):
        acc = _add(acc, _sx(~d0 & 0o77777))
        q = _incr(q)
        cost += 3 + 2 + 1
        down = True
    else:
        cost += 1 + 1
        if _bzmf(acc):
            cost += 1
            down = False
        else:
            cost += 2
            down = True
    if down:
        acc = _add(acc, _sx(~d0 & 0o77777))
        cost += 3 + 1
        if _bzf(acc):
            q = _incr(q)
            cost += 1 + 2 + 1
        else:
            cost += 2 + 1
            if _bzmf(acc):
                acc = _add(acc, _sx(d0))
                cost += 1 + 2
            else:
                q = _incr(q)
                cost += 2 + 2 + 1
    else:
        cost += 1
        if _bzf(acc):
            return _final_sign(q, _oc(acc), neg, cost + 1)
        q = _dim(q)
        acc = _add(acc, _sx(d0))
        cost += 2 + 3 + 2
    q0, q1, k = _finaldv(acc, q, d0, neg)
    return q0, q1, cost + k


@kernel
def _maxtest(a, l, shifts, d0, d1, maxdv, neg):  # noqa: E741
    for _ in range(shifts):
        a, l = _ddoubl(a, l)  # noqa: E741
    m0 = _oc(a)
    m1 = _oc(l)
    cost = 3 * shifts + 3 + 2
    if not maxdv:
        q0, q1, k = _genddv(_sx(m0), _sx(m1), d0, d1, neg)
        return q0, q1, cost + 3 + k
    acc = _add(_sx(~m0 & 0o77777), _sx(d0))
    cost += 1 + 2 + 2 + 1
    if not _bzf(acc):
        q0, q1, k = _genddv(_sx(m0), _sx(m1), d0, d1, neg)
        return q0, q1, cost + 2 + 1 + 3 + k
    acc = _add(_add(_sx(~d1 & 0o77777), _sx(m1)), _sx(d0))
    cost += 1 + 2 + 2 + 2 + 2 + 1 + 2
    q0, q1, k = _finaldv(acc, 0o37777, d0, neg)
    return q0, q1, cost + k


@kernel
def unitdv(m0, m1, mt, d0, d1):
    """vector._unitdv: one agreed component pre-shifted by the UNIT count ``mt`` and divided
    by the normalized length (d0, d1).  Returns (q0, q1, cost incl. return)."""
    cost = 2
    k = _cls(m0)
    if k == 1 or k == 3:
        cost += (1 if k == 1 else 0) + 2
        k = _cls(m1)
        if k == 1 or k == 3:
            return m0, m1, cost + 2
    cost += 1
    if k == 2:
        neg = True
        a = ~_sx(m0) & 0o177777
        l = _sx(~m1 & 0o77777)  # noqa: E741
        cost += 11
    else:
        neg = False
        a = _sx(m0)
        l = _sx(m1)  # noqa: E741
        cost += 8
    if mt == -20:  # the prologue shifting right one (|V| >= .5: no normalization)
        lw = _oc(l)
        sr = (lw >> 1) | (lw & 0o40000)
        hi, lo = _mp(_oc(a), 0o20000)
        q0, q1, k = _genddv(_sx(hi), _sx(_oc(_add(_sx(lo), _sx(sr)))), d0, d1, neg)
        return q0, q1, cost + 13 + k
    q0, q1, k = _maxtest(a, l, -mt, d0, d1, False, neg)
    return q0, q1, cost + k
