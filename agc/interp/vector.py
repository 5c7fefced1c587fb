"""The vector interpretive ops, native: what Luminary099's interpreter computes, bit for bit,
and what it costs (REF §7; ``interpreter_timing.md``).

Every function takes an :class:`~agc.interp.context.OpContext` (and the operand words where the
op has an operand: 2 for a DP scalar, 6 for a vector, 18 for a 3x3 matrix, row-major) and
mutates it: the seven MPAC words, MODE, OVFIND, the VAC cells LVSQUARE/LV and the push-down
pointer, plus ``cost`` (module docstring of ``context``: the op's "to dispatcher" MCTs in the
standard context, a direct E-bank operand).

The flight routines work word by word on the ones'-complement CPU, and their results carry the
marks of it: products and sums whose words disagree in sign, a truncated third word left in
MPAC+2, a -0 here and there, junk left in the unused MPAC words by DOT and VSQ.  So the
arithmetic below is done with the CPU's own word primitives (MP, DAS, DV ... REF §1/§3), and
each op follows the flight algorithm's order of operations; the MCT counts are those of the
instruction paths taken (REF §3: TC/TCF/EXTEND 1, most 2, DCA/DCS/DAS/DXCH/MP 3, DV 6,
BZF/BZMF 1 taken / 2 not; a subroutine return ``TC Q`` is 2 since the word in Q executes).

Facts of the flight code that show in the results (all checked against the flight interpreter,
``tests/interp/test_vector.py``):

* VAD/VSU/BVSU, the final sum of DOT/VSQ, VXV and left shifts go through the interpreter's
  OVERFLOW fix-up when a high word overflows: it re-adds +-1.0 across the DP, which repairs a
  sum that only overflowed for sign disagreement (no OVFIND then) and otherwise leaves the
  wrapped (overflow-corrected) words with OVFIND = +-1 (the sign of the overflow, 1 or 77776).
* DOT and VSQ accumulate the X and Y products in a buffer whose high word may overflow without
  fix-up (OVFIND := +-1, sum wrapped); they leave MPAC+3,+4 = +0 and MPAC+5 = that buffer's high
  word (or +-1 after such an overflow), MPAC+6 = +0.
* VXSC rounds each component (MPAC+2 left +0); VXV, MXV/VXM keep the third word of the last
  product in MPAC+2; VSR leaves MPAC+2 = +0 except for counts 14, 28, ... (which end on a
  whole-word move: MPAC+2 keeps its rounding word, the doubled low word of Z); VSL and VAD
  leave it alone.
* UNIT and V/SC first force sign agreement in every component (a high -0 becomes +0); their
  division overflow exit (DVOVF: |V|^2 >= 1, zero divisor, quotient >= 1, and for UNIT every
  component below 2^-21 in magnitude, whose squares vanish from the TP |V|^2) sets +-POSMAX and
  OVFIND = 1.  Where it is taken before the component's sign is known (UNIT;
  V/SC's zero or tiny divisor) the sign comes from the interpreter's DVSIGN cell (= DOTINC), a
  leftover of an earlier op; it is taken as positive here (its value after DOT/VXM/MXV or power
  up; the flight code gives -POSMAX when the previous division had a negative quotient).  A
  V/SC overflow in a component ends the op there, leaving the components rotated in MPAC as
  the routine had them.
* ABVAL is VSQ then the interpreter's SQRT, with no overflow test (|V|^2 >= 1 gives the root of
  the wrapped square, OVFIND set).  VSQ's high word is never negative, so its SQRT cannot abort;
  a square whose high word is +0 and middle word negative (sign-disagreeing input) gives 0.
"""

from __future__ import annotations

from .context import MODE_DP, MODE_VECTOR, OpContext
# the fast exact forms (numba kernels) of the hot subroutines; the register-level code below
# stays as their reference (``regs._dmpsub``, ``_dotsub_ref``, ``_vxv_ref`` ...), checked against
# them in tests/interp/test_fast_words.py
from .fastword import dmpsub as _fdmpsub, dotsub as _kdotsub, sqrtsub as _ksqrtsub
from .fastword import unitdv as _kunitdv, vsqsub as _kvsqsub, vxv as _kvxv
from .regs import _add, _ccs as _cls, _das, _ddoubl, _dim, _dmpsub, _dsqsub, _incr, _int, _mp
from .regs import _oc, _ovf, _pm1, _sr_edit, _sx, _ts_carry
# DV refusing a dividend not smaller than the divisor, as the kernels do (``regs._dv_strict``)
from .regs import _dv_strict as _dv

__all__ = [
    "vad", "vsu", "bvsu", "dot", "vxv", "vproj", "vxsc", "vsc", "mxv", "vxm", "unit",
    "abval", "vsq", "vcomp", "vdef", "vector_shift", "vector_short_shift", "vgshift", "OPS",
]

M15 = 0o77777
M16 = 0o177777
POSMAX = 0o37777
NEGMAX = 0o40000
HALF = 0o20000
QUARTER = 0o10000
NEG0 = 0o77777
# constants of the flight SQRT (INTERPRETER.agc SLOPEHI .5884, BIASHI .4192 B-1, SLOPELO .8324,
# BIASLO .2974 B-1 as assembled) and of its range tests
SLOPEHI, BIASHI, SLOPELO, BIASLO = 0o22650, 0o06552, 0o32506, 0o04604
MINUS_HALF_PLUS_2 = 0o60001
NEG12 = 0o77763
NEGONE = 0o77776

# Costs of getting to an op's routine (OPJUMP to the routine's first instruction).
ADDR_PREFIX = 39     # addressed op, direct E-bank operand (ADDRESS .. GEADDR .. INDJUMP)
UNARY_PREFIX = 16    # unary op (OPJUMP2, OPJUMP3, UNAJUMP)
SHORT_PREFIX = 15    # short shift in vector mode (OPJUMP3, CCS MODE, TCF SHORTV)
GSHIFT_PREFIX = 52   # general shift through GSHIFT to GENSHFT2 (fixed-range address word)


# ============================================================================================
# CPU word primitives (REF §1, §3; 15-bit words in memory, A and L values 16-bit): those of
# ``regs``, plus the few only the vector routines use
# ============================================================================================
def _cls16(v):
    """CCS class of a 16-bit A value (overflow counts by its true sign)."""
    o = _ovf(v)
    if o == 1:
        return 0
    if o == -1:
        return 2
    return _cls(_oc(v))


def _dabs(w):
    """CCS's diminished absolute value of a 15-bit word, as a 16-bit A value."""
    m = (~w & M15) if w & 0o40000 else w
    return m - 1 if m > 1 else 0


def _bzf(v):
    return v == 0 or v == M16


def _bzmf(v):
    return v == 0 or (v & 0o100000) != 0


def _cyl_edit(w):
    """A word written to CYL (022): cycled left one."""
    return ((w << 1) | (w >> 14)) & M15


# ============================================================================================
# Interpreter subroutines (each returns its results and its MCTs, including its return)
# ============================================================================================
def _overflow(c, hi, lo, a):
    """OVERFLOW: the DP (hi, lo) whose high-word add overflowed (A = +-1) gets +-1.0 added back
    across its two words; OVFIND := +-1 if the high word overflows again.  Returns
    (hi, lo, cost) from OVERFLOW's first instruction to its return."""
    buf = POSMAX if a == 1 else NEGMAX
    acc = _add(_sx(buf), 1 if a == 1 else 0o177776)  # AUG A: magnitude up -> overflow
    s = _add(acc, _sx(lo))
    lo = _oc(s)
    cost = 15
    acc, dc = _ts_carry(s)
    cost += dc
    s = _add(_add(acc, _sx(buf)), _sx(hi))
    hi = _oc(s)
    cost += 8
    o = _ovf(s)
    if o:
        c.ovfind = _oc(_pm1(o))
        cost += 1 + 2 + 2
    else:
        cost += 2
    return hi, lo, cost


def _fix(c, hi, lo, a, comp):
    """A component's add just done (A = net overflow): the BZF test and, on overflow, the call of
    OVERFLOW (comp 0 via OVERFLOW, 1 via OVERFLWY, 2 via OVERFLWZ).  Returns (hi, lo, cost)
    counted from the EXTEND before the BZF."""
    if a == 0:
        return hi, lo, 2
    hi, lo, k = _overflow(c, hi, lo, a)
    return hi, lo, 3 + 1 + (0, 6, 7)[comp] + k


def _alsignag(hi, lo):
    """ALSIGNAG: force sign agreement of a DP (a high -0 becomes +0).  Returns (hi, lo, cost)."""
    k = _cls(hi)
    if k == 1 or k == 3:
        return 0, lo, 4
    d = _dabs(hi)
    if k == 0:
        acc = _add(_add(_sx(lo), HALF), HALF)
        if _ovf(acc):
            return d + 1, _oc(acc), 17
        return d, _oc(acc), 16
    acc = _add(_add(_sx(lo), _sx(NEGMAX)), _sx(NEGONE))
    if _ovf(acc):
        return ~(d + 1) & M15, _oc(acc), 19
    return ~d & M15, _oc(acc), 18


def _vecagree(m):
    """VECAGREE on the vector words of MPAC; returns (new mpac list, cost incl. return)."""
    m = list(m)
    cost = 25
    for i in (0, 3, 5):
        m[i], m[i + 1], k = _alsignag(m[i], m[i + 1])
        cost += k
    return m, cost


def _dot_sum(c, p, q, r):
    """The accumulation of DOTSUB/VSQSUB from the three TP products: X + Y into BUF (overflow:
    OVFIND := +-1, no fix-up), then + Z into MPAC (overflow: OVERFLOW).  Returns the 7 MPAC words
    and the data-dependent cost (the Y-sum branch and the final test with its return)."""
    b1, b2, ov = _das(p[1], p[2], _sx(q[1]), _sx(q[2]))
    acc = _add(_add(ov, _sx(q[0])), _sx(p[0]))
    b0 = _oc(acc)
    o = _ovf(acc)
    if o:
        acc = _pm1(o)
        c.ovfind = _oc(acc)
        cost = 2
    else:
        cost = 1
    junk = _oc(acc)  # what A held goes into MPAC+5 with the DXCH that brings Z in
    s1, s2, ov = _das(r[1], r[2], _sx(b1), _sx(b2))
    acc = _add(_add(ov, _sx(r[0])), _sx(b0))
    s0 = _oc(acc)
    o = _ovf(acc)
    if o:
        s0, s1, k = _overflow(c, s0, s1, _pm1(o))
        cost += 1 + k + 2
    else:
        cost += 2
    return [s0, s1, s2, 0, 0, junk, 0], cost


# DOTSUB from its first instruction to (excluding) the final test: QXCH, 3 calls of DMPSUB (50
# each with the TC), the DXCHs, the ADDRWD steps and the two sums.
_DOTSUB_FIXED = 3 + 50 + 9 + 4 + 4 + 50 + 12 + 6 + 4 + 50 + 12
# VSQSUB likewise with DSQSUB (34 with the TC); TCF ENDDOT.
_VSQSUB_FIXED = 3 + 34 + 9 + 4 + 34 + 12 + 6 + 34 + 1 + 12


def _dotsub_ref(c, m, a, b, d):
    """DOTSUB, register level (the reference of ``_dotsub``): MPAC vector . (a, b, d) (three DP
    word pairs).  Returns (mpac7, cost incl. the return via DOTRET)."""
    p = _dmpsub(m[0], m[1], a[0], a[1])
    q = _dmpsub(m[3], m[4], b[0], b[1])
    r = _dmpsub(m[5], m[6], d[0], d[1])
    out, k = _dot_sum(c, p, q, r)
    return out, _DOTSUB_FIXED + k


def _vsqsub_ref(c, m):
    """VSQSUB, register level (the reference of ``_vsqsub``).  Returns (mpac7, cost)."""
    p = _dsqsub(m[0], m[1])
    q = _dsqsub(m[3], m[4])
    r = _dsqsub(m[5], m[6])
    out, k = _dot_sum(c, p, q, r)
    return out, _VSQSUB_FIXED + k


def _dot_tail(c, a1, a2, s1, s2):
    """The tests after the sums of DOTSUB/VSQSUB (``fastword.dotsub``'s A1, A2): an X + Y
    overflow sets OVFIND := +-1 and leaves +-1 in A (the MPAC+5 junk word), a final overflow
    takes OVERFLOW.  Returns the 7 MPAC words and the data-dependent cost (as ``_dot_sum``)."""
    t = a1 & 0o140000
    if t == 0o040000 or t == 0o100000:
        junk = 1 if t == 0o040000 else 0o77776
        c.ovfind = junk
        cost = 2
    else:
        junk = (a1 & 0o37777) | ((a1 >> 1) & 0o40000)
        cost = 1
    s0 = (a2 & 0o37777) | ((a2 >> 1) & 0o40000)
    t = a2 & 0o140000
    if t == 0o040000 or t == 0o100000:
        s0, s1, k = _overflow(c, s0, s1, 1 if t == 0o040000 else 0o177776)
        cost += 1 + k + 2
    else:
        cost += 2
    return [s0, s1, s2, 0, 0, junk, 0], cost


def _dotsub(c, m, x, i, j, k):
    """DOTSUB: MPAC vector . (x[i], x[i+1]), (x[j], x[j+1]), (x[k], x[k+1]) (three DP word
    pairs of the operand).  Returns (mpac7, cost incl. the return via DOTRET)."""
    a1, a2, s1, s2 = _kdotsub(m[0], m[1], m[3], m[4], m[5], m[6],
                              x[i], x[i + 1], x[j], x[j + 1], x[k], x[k + 1])
    out, cost = _dot_tail(c, a1, a2, s1, s2)
    return out, _DOTSUB_FIXED + cost


def _vsqsub(c, m):
    """VSQSUB: MPAC vector . itself.  Returns (mpac7, cost incl. the return via DOTRET)."""
    a1, a2, s1, s2 = _kvsqsub(m[0], m[1], m[3], m[4], m[5], m[6])
    out, cost = _dot_tail(c, a1, a2, s1, s2)
    return out, _VSQSUB_FIXED + cost


def _vround(c, p0, p1, p2):
    """VROUND: round the TP (p0, p1, p2) to DP (a carry out of the high word sets OVFIND +-1,
    the word left wrapped).  Returns (hi, lo, cost incl. return)."""
    acc = _add(_sx(p2), _sx(p2))
    o = _ovf(acc)
    if not o:
        return p0, p1, 8
    s = _add(_pm1(o), _sx(p1))
    p1 = _oc(s)
    o = _ovf(s)
    if not o:
        return p0, p1, 12
    s = _add(_pm1(o), _sx(p0))
    p0 = _oc(s)
    o = _ovf(s)
    if not o:
        return p0, p1, 16
    c.ovfind = _oc(_pm1(o))
    return p0, p1, 18


def _tp_shift_left(t0, t1, t2):
    """DCA MPAC+1, DAS MPAC+1, AD MPAC, ADS MPAC: the TP doubled; returns words and the 16-bit A."""
    t1, t2, ov = _das(t1, t2, _sx(t1), _sx(t2))
    acc = _add(_add(ov, _sx(t0)), _sx(t0))
    return _oc(acc), t1, t2, acc


def _halve(t0, t1):
    """The SQRT routine's DP shift right one (MP by HALF, the minor word through SR)."""
    hi, lo = _mp(t0, HALF)
    return hi, _oc(_add(_sx(_sr_edit(t1)), _sx(lo)))


def _sqrt_core(m0, m1, slope, bias):
    """ARGHI/ARGLO: linear first guess, one SP then one DP Newton step.  (m0, m1) is the
    argument already halved.  Returns (r0, r1, cost from ARGHI's SLOPE load to the return)."""
    hi, _ = _mp(slope, m0)
    buf = _oc(_add(_sx(hi), _sx(bias)))
    q1, _ = _dv(_sx(m0), 0, buf)
    h, _ = _mp(_oc(q1), HALF)
    x1 = _oc(_add(_sx(h), _sx(buf)))
    r0, r1 = _mp(x1, HALF)
    qa, ra = _dv(_sx(m0), _sx(m1), x1)
    q2, _ = _dv(ra, 0, x1)
    r0, r1, ov = _das(r0, r1, qa, q2)
    cost = 8 + 53
    if ov == 0:
        return r0, r1, cost + 2 + 2
    return POSMAX, POSMAX, cost + 3 + 8


def _sqrtsub(c, t0, t1, t2):
    """SQRTSUB on the TP (t0, t1, t2): the normalized root (>= .5 unless zero), the third word
    the normalization left in MPAC+2 and the right-shift count.  Returns
    (r0, r1, t2, count, cost incl. return); raises InterpAbort 1302 on a negative argument."""
    n = 0
    cost = 4 + 2
    k = _cls(t0)
    if k == 2:  # SQRTNEG
        cost += 1 + 2
        if _dabs(t0) > 0:
            c.abort(0o1302)
        cost += 2
        k1 = _cls(t1)
        if k1 == 2:
            c.abort(0o1302)
        cost += (3 if k1 == 0 else 1) + 6
        return 0, 0, t2, n, cost
    if k != 0:  # high word zero: shift left 14
        cost += (1 if k == 1 else 0) + 6 + 4 + 2
        t0, t1, t2 = t1, t2, 0
        n = 7
        k = _cls(t0)
        if k == 2:
            return 0, 0, t2, n, cost + 1 + 3 + 6
        if k != 0:
            cost += (1 if k == 1 else 0) + 4 + 4 + 2
            t0, t1 = t1, 0
            n = 14
            k = _cls(t0)
            if k == 1:
                return t0, t1, t2, n, cost + 2
            if k == 2:
                return 0, 0, t2, n, cost + 1 + 3 + 6
            if k == 3:
                return 0, 0, t2, n, cost + 1 + 6
    cost += 1  # TCF SMPAC+
    acc = _add(_dabs(t0), _sx(MINUS_HALF_PLUS_2))
    cost += 2 + 1
    if not _bzmf(acc):  # argument >= .5: halve, ARGHI
        cost += 2 + 16
        h0, h1 = _halve(t0, t1)
        r0, r1, k = _sqrt_core(h0, h1, SLOPEHI, BIASHI)
        return r0, r1, t2, n, cost + k
    cost += 1 + 2 + 1  # SRTEST
    acc = _add(acc, QUARTER)
    if not _bzmf(acc):  # [.25, .5): halve, ARGLO
        cost += 2 + 16
        h0, h1 = _halve(t0, t1)
        r0, r1, k = _sqrt_core(h0, h1, SLOPELO, BIASLO)
        return r0, r1, t2, n, cost + 1 + k
    cost += 1
    # SQRTNORM: shift left one (the /2 the root wants), then by two until >= .125
    while True:
        n += 1
        t0, t1, t2, acc = _tp_shift_left(t0, t1, t2)
        cost += 17
        c1 = _cyl_edit(_oc(_add(acc, acc)))
        k1 = _cls(c1)
        cost += 2
        if k1 == 2:
            dest = "hi"
        elif k1 == 1:
            dest = "nm2"
        elif k1 == 3:
            dest = "lo"
        else:
            cost += 2
            k2 = _cls(_cyl_edit(c1))
            dest = ("nm2", "hi", "lo", None)[k2]
            if dest is None:
                raise AssertionError("SQRT normalization: CYL -0")
        cost += 1
        if dest == "hi":
            r0, r1, k = _sqrt_core(t0, t1, SLOPEHI, BIASHI)
            return r0, r1, t2, n, cost + k
        if dest == "lo":
            r0, r1, k = _sqrt_core(t0, t1, SLOPELO, BIASLO)
            return r0, r1, t2, n, cost + 1 + k
        t0, t1, t2, _ = _tp_shift_left(t0, t1, t2)
        cost += 11


def _fsqrtsub(c, t0, t1, t2):
    """``_sqrtsub`` by its kernel (``fastword.sqrtsub``): the same results; the abort raised
    here."""
    r0, r1, t2, n, cost, bad = _ksqrtsub(t0, t1, t2)
    if bad:
        c.abort(0o1302)
    return r0, r1, t2, n, cost


def _finaldv(acc, q0, d0, neg):
    """FINALDV: the minor quotient word (acc, 0)/d0, then the sign.  Returns (q0, q1, cost incl.
    the return)."""
    a, _ = _dv(acc, 0, d0)
    return _final_sign(q0, _oc(a), neg, 2 + 7)


def _final_sign(q0, q1, neg, cost):
    """FINALDV+3: store the minor word, complement on a -0 DVSIGN, return."""
    cost += 2 + 2
    if neg:
        return ~q0 & M15, ~q1 & M15, cost + 4 + 3 + 2 + 2
    return q0, q1, cost + 2


def _genddv(a, l, d0, d1, neg):  # noqa: E741
    """GENDDV+1 .. FINALDV: the DP (A, L) / (d0, d1) (d0 >= .5, A < d0) by two DVs with the
    remainder correction.  Returns (q0, q1, cost incl. the return)."""
    qa, ra = _dv(a, l, d0)
    q = _oc(qa)
    r = _oc(ra)
    h, _ = _mp(~q & M15, d1)
    acc = _add(_sx(h), _sx(r))
    cost = 7 + 3 + 2 + 4 + 2 + 2
    if _ovf(acc):
        acc = _add(acc, _sx(~d0 & M15))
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
        acc = _add(acc, _sx(~d0 & M15))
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


def _maxtest(a, l, shifts, d0, d1, maxdv, neg):  # noqa: E741
    """The pre-divide DDOUBL chain entered ``shifts`` places before MAXTEST, MAXTEST and the
    divide (MAXDV when ``maxdv``, the near-one case).  (a, l) 16-bit.  Returns (q0, q1, cost
    from the first DDOUBL to the return)."""
    for _ in range(shifts):
        a, l = _ddoubl(a, l)  # noqa: E741
    m0, m1 = _oc(a), _oc(l)
    cost = 3 * shifts + 3 + 2
    if not maxdv:
        q0, q1, k = _genddv(_sx(m0), _sx(m1), d0, d1, neg)
        return q0, q1, cost + 3 + k
    acc = _add(_sx(~m0 & M15), _sx(d0))
    cost += 1 + 2 + 2 + 1
    if not _bzf(acc):
        q0, q1, k = _genddv(_sx(m0), _sx(m1), d0, d1, neg)
        return q0, q1, cost + 2 + 1 + 3 + k
    acc = _add(_add(_sx(~d1 & M15), _sx(m1)), _sx(d0))
    cost += 1 + 2 + 2 + 2 + 2 + 1 + 2
    q0, q1, k = _finaldv(acc, POSMAX, d0, neg)
    return q0, q1, cost + k


def _dvovf(c, neg):
    """DVOVF: +-POSMAX in MPAC,+1 and OVFIND := 1; the op ends.  Returns (hi, lo, cost)."""
    c.ovfind = 1
    if neg:
        return NEGMAX, NEGMAX, 2 + 2 + 1 + 2 + 2 + 4 + 3 + 2 + 2 + 2 + 2 + 1
    return POSMAX, POSMAX, 2 + 2 + 1 + 2 + 2 + 2 + 2 + 2 + 1


# ============================================================================================
# The ops
# ============================================================================================
def _vadd(c, x, sub, back):
    """VAD/VSU/BVSU: the Y, Z then X components, each a DAS and the OVERFLOW test."""
    m = c.mpac
    # VAD: CAF PRIO30, ADS ADDRWD (4); VSU: CAF BIT15, TCF +2, ADS (5).  Each component's
    # operand fetch and DAS: VAD/VSU EXTEND INDEX DCA, DAS (9), X with TCF ENDVXV (10); BVSU
    # DCA, DXCH, DCOM, DAS (16), X with TCF ENDVXV (17).
    cost = ADDR_PREFIX + (0 if back else (5 if sub else 4))
    for i, j, comp in ((3, 2, 1), (5, 4, 2), (0, 0, 0)):  # MPAC index, operand index
        xh, xl = x[j], x[j + 1]
        mh, ml = m[i], m[i + 1]
        if back:
            h, lo, a = _das(xh, xl, _sx(~mh & M15), _sx(~ml & M15))
        elif sub:
            h, lo, a = _das(mh, ml, _sx(~xh & M15), _sx(~xl & M15))
        else:
            h, lo, a = _das(mh, ml, _sx(xh), _sx(xl))
        m[i], m[i + 1], k = _fix(c, h, lo, a, comp)
        cost += (16 if back else 9) + (1 if comp == 0 else 0) + k
        if comp == 0 and a != 0:
            cost += 1  # TCF DANZIG after SETOVF's TC OVERFLOW
    c.cost += cost


def vad(c: OpContext, x) -> None:
    """VAD X: MPAC vector += X (component adds Y, Z, X; OVERFLOW fix-up each)."""
    _vadd(c, x, False, False)


def vsu(c: OpContext, x) -> None:
    """VSU X: MPAC vector -= X."""
    _vadd(c, x, True, False)


def bvsu(c: OpContext, x) -> None:
    """BVSU X: MPAC vector := X - MPAC."""
    _vadd(c, x, False, True)


def dot(c: OpContext, x) -> None:
    """DOT X: MPAC := MPAC . X (TP, MODE DP)."""
    out, k = _dotsub(c, c.mpac, x, 0, 2, 4)
    c.mpac = out
    c.mode = MODE_DP
    c.cost += ADDR_PREFIX + 5 + k + 5


def vxv(c: OpContext, x) -> None:
    """VXV X: MPAC := MPAC x X (right-handed); the TP products are truncated to DP before the
    differences; MPAC+2 keeps the third word of the last product (M2 X3)."""
    m = c.mpac
    p0, p1, p2, q0, q1, r0, r1, ovz, ovy, ovx = _kvxv(m[0], m[1], m[3], m[4], m[5], m[6],
                                                      x[0], x[1], x[2], x[3], x[4], x[5])
    cost = ADDR_PREFIX + 89 + 6 * 49
    # the OVERFLOW fix-ups in the flight order Z, Y, X (the last one sets OVFIND); the BZF
    # tests (2 MCT each) are in the fixed cost, an OVERFLOW call adds _fix's figure less those 2
    if ovz:
        r0, r1, k = _fix(c, r0, r1, ovz, 2)
        cost += k - 2
    if ovy:
        q0, q1, k = _fix(c, q0, q1, ovy, 1)
        cost += k - 2
    if ovx:
        p0, p1, k = _fix(c, p0, p1, ovx, 0)
        cost += k - 2 + 1
    c.mpac = [p0, p1, p2, q0, q1, r0, r1]
    c.cost += cost


def _vxv_ref(c: OpContext, x) -> None:
    """VXV, register level (the reference of ``vxv``): MPAC := MPAC x X, the products and
    differences word by word as the flight code does them."""
    m = c.mpac
    m1, m2, m3 = (m[0], m[1]), (m[3], m[4]), (m[5], m[6])
    x1, x2, x3 = (x[0], x[1]), (x[2], x[3]), (x[4], x[5])
    neg = lambda p: (~p[0] & M15, ~p[1] & M15)  # noqa: E731
    cost = ADDR_PREFIX + 89 + 6 * 49
    a = _dmpsub(*m3, *x1)            # x1 m3
    b = _dmpsub(*neg(m2), *x1)       # -x1 m2
    d = _dmpsub(*neg(m3), *x2)       # -x2 m3
    e = _dmpsub(*m1, *x2)            # x2 m1
    z0, z1, ov = _das(b[0], b[1], _sx(e[0]), _sx(e[1]))
    z0, z1, k = _fix(c, z0, z1, ov, 2)
    cost += k - 2
    f = _dmpsub(*neg(m1), *x3)       # -x3 m1
    y0, y1, ov = _das(a[0], a[1], _sx(f[0]), _sx(f[1]))
    y0, y1, k = _fix(c, y0, y1, ov, 1)
    cost += k - 2
    g = _dmpsub(*m2, *x3)            # x3 m2
    w0, w1, ov = _das(g[0], g[1], _sx(d[0]), _sx(d[1]))
    w0, w1, k = _fix(c, w0, w1, ov, 0)
    cost += k - 2 + (1 if ov else 0)
    c.mpac = [w0, w1, g[2], y0, y1, z0, z1]
    c.cost += cost


def _dvxsc_core(c, s, x):
    """DVXSC: scalar (s0, s1) times the vector x, each component rounded; returns the 7 words and
    the cost from DVXSC's first instruction to the mode change."""
    cost = 4 + 3 + 14 + 13 + 9 + 1 + 5
    out = [0] * 7
    for i, j in ((0, 0), (3, 2), (5, 4)):
        p = _fdmpsub(s[0], s[1], x[j], x[j + 1])
        out[i], out[i + 1], k = _vround(c, *p)
        cost += 51 + k
    return out, cost


def vxsc(c: OpContext, x) -> None:
    """VXSC X: vector times scalar, each component rounded.  ``x`` is the DP scalar (2 words) when
    MPAC holds a vector, the vector (6 words) when MPAC holds a scalar (MODE DP or TP)."""
    if c.mode == MODE_VECTOR:
        m = c.mpac
        out = list(m)
        cost = ADDR_PREFIX + 2 + 18 + 13
        for i in (0, 3, 5):
            p = _fdmpsub(m[i], m[i + 1], x[0], x[1])
            out[i], out[i + 1], k = _vround(c, *p)
            cost += 51 + k
        out[2] = 0
        c.mpac = out
    else:
        out, k = _dvxsc_core(c, c.mpac[0:2], x)
        c.mpac = out
        c.mode = MODE_VECTOR
        cost = ADDR_PREFIX + 2 + 1 + k
    c.cost += cost


def vproj(c: OpContext, x) -> None:
    """VPROJ X: MPAC := (MPAC . X) X (the dot product's DP part times X, rounded per component)."""
    d, k = _dotsub(c, c.mpac, x, 0, 2, 4)
    out, k2 = _dvxsc_core(c, d[0:2], x)
    c.mpac = out
    c.mode = MODE_VECTOR
    c.cost += ADDR_PREFIX + 5 + k + 4 + k2


def _matrix(c, x, rows):
    m = c.mpac  # DOTSUB only reads it; the new list is built at the end
    cost = 2 + 24 + 28 + 22 + 16 + 3 * (1 + _DOTSUB_FIXED)
    (i0, j0, k0), (i1, j1, k1), (i2, j2, k2) = rows
    r0, k = _dotsub(c, m, x, i0, j0, k0)
    cost += k - _DOTSUB_FIXED
    r1, k = _dotsub(c, m, x, i1, j1, k1)
    cost += k - _DOTSUB_FIXED
    r2, k = _dotsub(c, m, x, i2, j2, k2)
    cost += k - _DOTSUB_FIXED
    c.mpac = [r0[0], r0[1], r2[2], r1[0], r1[1], r2[0], r2[1]]
    return cost


def mxv(c: OpContext, x) -> None:
    """MXV X: MPAC := M V, M the 3x3 DP matrix at X (18 words, row-major)."""
    k = _matrix(c, x, ((0, 2, 4), (6, 8, 10), (12, 14, 16)))
    c.cost += ADDR_PREFIX + 5 + k


def vxm(c: OpContext, x) -> None:
    """VXM X: MPAC := V^T M (the dot products with M's columns)."""
    k = _matrix(c, x, ((0, 6, 12), (2, 8, 14), (4, 10, 16)))
    c.cost += ADDR_PREFIX + 6 + k


def _vdiv_component(c, m0, m1, buf, buf2, dvnorm, vsign):
    """V/SCDV: one agreed component / the normalized divisor.  Returns (q0, q1, cost, ovf)
    where ovf means DVOVF was taken (the words are then +-POSMAX and the op ends)."""
    dvsign = vsign  # CA VBUF+5, TS DVSIGN: -1 for a positive divisor, -0 for a negative one
    cost = 4 + 2
    k = _cls(m0)
    if k == 1 or k == 3:
        cost += (1 if k == 1 else 0) + 2
        k = _cls(m1)
        if k == 1 or k == 3:
            return m0, m1, cost + 2, False
    cost += 1
    if k == 2:  # /MPAC-: complement, INCR DVSIGN
        m0, m1 = ~m0 & M15, ~m1 & M15
        dvsign = _incr(dvsign)
        cost += 4 + 3 + 2
    neg = dvsign == NEG0  # only a -0 DVSIGN makes FINALDV complement the quotient
    cost += 4
    acc = _add(_sx(~m0 & M15), _sx(buf2[0]))
    cost += 4 + 2
    kk = _cls16(acc)
    maxdv = False
    if kk == 2:
        q0, q1, kd = _dvovf(c, neg)
        return q0, q1, cost + 1 + kd, True
    if kk != 0:
        cost += (1 if kk == 1 else 0) + 2
        maxdv = True
        acc = _add(_sx(~m1 & M15), _sx(buf2[1]))
        cost += 4 + 1
        if _bzmf(acc):
            q0, q1, kd = _dvovf(c, neg)
            return q0, q1, cost + 1 + kd, True
        cost += 2
    else:
        cost += 1
    shifts = -dvnorm - 1
    q0, q1, kd = _maxtest(_sx(m0), _sx(m1), shifts, buf[0], buf[1], maxdv, neg)
    return q0, q1, cost + 3 + 2 + 1 + kd, False


def vsc(c: OpContext, x) -> None:
    """V/SC X: vector / scalar.  ``x`` is the DP scalar when MPAC holds a vector, the vector when
    MPAC holds a scalar (MPAC+2 is kept).  Quotients >= 1 (or a zero divisor) take DVOVF."""
    if c.mode == MODE_VECTOR:
        m = list(c.mpac)
        buf = [x[0], x[1]]
        cost = ADDR_PREFIX + 2 + 6 + 3 + 4 + 1
    else:
        m = [x[0], x[1], c.mpac[2], x[2], x[3], x[4], x[5]]
        buf = list(c.mpac[0:2])
        c.mode = MODE_VECTOR
        cost = ADDR_PREFIX + 2 + 1 + 6 + 3 + 6 + 3 + 2 + 2 + 6 + 3 + 1 + 3 + 4 + 1
    vsign = 0o77776  # VBUF+5: -1 for a positive divisor
    cost += 6 + 1
    m, k = _vecagree(m)
    cost += k + 3 + 1 + 3
    buf[0], buf[1], k = _alsignag(buf[0], buf[1])
    cost += k + 2
    kb = _cls(buf[0])
    if kb == 1 or kb == 3:  # divisor's major part zero: shift everything left 14
        cost += (1 if kb == 1 else 0) + 8
        b0 = buf[0]
        buf = [buf[1], 0]
        carry = b0
        for i in (0, 3, 5):
            hi, lo = m[i], m[i + 1]
            m[i], m[i + 1] = lo, carry
            carry = hi
            cost += 1
            if not _bzf(_sx(hi)):
                # a nonzero major part cannot move up 14 places: DVOVF (this component's words
                # have already been exchanged; the sign is the leftover DVSIGN's, taken +)
                q0, q1, kd = _dvovf(c, False)
                m[0], m[1] = q0, q1
                c.mpac = m
                c.cost += cost + 2 + 1 + kd
                return
            cost += 1 + (4 if i != 5 else 0)
        cost += 2
        kb = _cls(buf[0])
        if kb == 1 or kb == 3:
            q0, q1, kd = _dvovf(c, False)
            m[0], m[1] = q0, q1
            c.mpac = m
            c.cost += cost + 1 + kd
            return
    cost += 1
    if kb == 2:  # /BUF-
        buf = [~buf[0] & M15, ~buf[1] & M15]
        vsign = NEG0
        cost += 4 + 3 + 2
    buf2 = list(buf)
    cost += 4 + 3 + 1
    dvnorm = -1
    while True:  # /NORM: double the divisor until >= .5
        acc = _add(_sx(buf[0]), _sx(buf[0]))
        cost += 6
        if _ovf(acc):
            break
        dvnorm -= 1
        buf[0], buf[1], _ = _das(buf[0], buf[1], _sx(buf[0]), _sx(buf[1]))
        cost += 1 + 10
    # the components: x, then y (swapped into MPAC), then z; VROTATEX puts them back
    order = [(0, 1), (3, 4), (5, 6)]
    res = []
    for n, (i, j) in enumerate(order):
        cost += 1
        q0, q1, k, ovf = _vdiv_component(c, m[i], m[j], buf, buf2, dvnorm, vsign)
        cost += k
        if ovf:
            # the op ends in DVOVF: MPAC has this component's +-POSMAX, the results so far sit
            # where the swaps put them (x in MPAC+3, y in MPAC+5), the others untouched
            out = list(m)
            out[0], out[1] = q0, q1
            if n >= 1:
                out[3], out[4] = res[0]
            if n == 2:
                out[5], out[6] = res[1]
            c.mpac = out
            c.cost += cost
            return
        res.append((q0, q1))
        cost += 9 if n < 2 else 1 + 13
    c.mpac = [res[0][0], res[0][1], m[2], res[1][0], res[1][1], res[2][0], res[2][1]]
    c.cost += cost


def _unitdv(m0, m1, mt, d0, d1):
    """UNITDV: one agreed component pre-shifted by the UNIT count ``mt`` and divided by the
    normalized length (d0, d1).  Returns (q0, q1, cost incl. return)."""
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
        a, l = ~_sx(m0) & M16, _sx(~m1 & M15)  # noqa: E741
        cost += 11
    else:
        neg = False
        a, l = _sx(m0), _sx(m1)  # noqa: E741
        cost += 8
    if mt == -20:  # the prologue shifting right one (|V| >= .5: no normalization)
        sr = _sr_edit(_oc(l))
        hi, lo = _mp(_oc(a), HALF)
        a, l = _sx(hi), _sx(_oc(_add(_sx(lo), _sx(sr))))  # noqa: E741
        q0, q1, k = _genddv(a, l, d0, d1, neg)
        return q0, q1, cost + 13 + k
    q0, q1, k = _maxtest(a, l, -mt, d0, d1, False, neg)
    return q0, q1, cost + k


def unit(c: OpContext) -> None:
    """UNIT: MPAC := V / (2|V|) (the half-unit vector), LVSQUARE := |V|^2, LV := |V|.
    |V|^2 >= 1, or every component below 2^-21 (a TP square of 0: a zero vector, say), takes
    DVOVF (+POSMAX, OVFIND := 1; LVSQUARE and LV are stored as far as the routine got)."""
    cost = UNARY_PREFIX + 1
    v, k = _vecagree(c.mpac)
    cost += k + 24 + 6 + 1
    saved = c.ovfind
    c.ovfind = 0
    sq, k = _vsqsub(c, v)
    cost += k + 4 + 1
    ov = c.ovfind
    c.ovfind = saved
    if ov:
        sq[0], sq[1], kd = _dvovf(c, False)
        c.mpac = sq
        c.cost += cost + 2 + 1 + kd
        return
    cost += 1 + 4 + 2 + 3 + 1
    c.vac[34], c.vac[35] = sq[0], sq[1]
    r0, r1, r2, n, k = _fsqrtsub(c, sq[0], sq[1], sq[2])
    cost += k + 2
    vb = [v[0], v[1], v[3], v[4], v[5], v[6]]
    if _cls(r0) != 0:
        c.vac[36], c.vac[37] = 0, 0
        h, lo, kd = _dvovf(c, False)
        c.mpac = [h, lo, r2] + sq[3:7]
        c.cost += cost + 2 + 2 + 3 + 1 + kd
        return
    cost += 1 + 2 + 2 + 2
    if n > 14:  # SMALL: |V|^2 < 2^-28; components shifted left 14 first
        mt = 15 - n
        cost += 2 + 1 + 32
        vb = [vb[1], 0, vb[3], vb[0], vb[5], vb[2]]
        hi, _ = _mp(1 << (28 - n), r0)
        lv = (0, hi)
    elif n == 14:
        mt = -13
        cost += 2 + 2 + 2 + 2 + 2 + 1
        lv = (0, r0)
    else:
        cost += 1 + 2
        if n == 0:
            mt = -20
            cost += 2 + 2 + 4 + 1
            lv = (r0, r1)
        else:
            mt = -(n - 1)
            cost += 1 + 28
            s = 1 << (14 - n)
            b, _ = _mp(s, r1)
            h, lo = _mp(s, r0)
            lv = (h, _oc(_add(_sx(lo), _sx(b))))
    c.vac[36], c.vac[37] = lv
    cost += 9
    out = [0] * 7
    for i, j in ((0, 0), (3, 2), (5, 4)):
        q0, q1, k = _kunitdv(vb[j], vb[j + 1], mt, r0, r1)
        out[i], out[i + 1] = q0, q1
        cost += 10 + k
    out[2] = r2
    c.mpac = out
    c.cost += cost + 1 + 13


def _sqrt_tail(r0, r1, r2, n):
    """The SQRT instruction after SQRTSUB: unnormalize the root by ``n`` places (truncating).
    Returns (the three MPAC words, cost to DANZIG)."""
    cost = 2  # CCS MPTEMP
    if n == 0:
        return [r0, r1, r2], cost + 1
    cost += 1 + 2 + 1  # TCF +2, AD NEG12, EXTEND
    if n <= 13:  # SQRTSHFT .. MPACSHR+3
        return _shr_tp(r0, r1, 0, 1 << (14 - n)), cost + 1 + 30
    cost += 2 + 2 + 2 + 1  # BZMF, ZL, LXCH ADDRWD, TCF GENSCR+4
    t = [r0, r1, r2]
    a = n - 13
    while True:  # GENSCR+4: a whole-word shift, then the rest through DOSSHFT
        a = _add(a, _sx(NEGONE))
        mp = _oc(a)
        t = [0, t[0], t[1]]
        cost += 14
        k = _cls(mp)
        if k == 3:
            return t, cost + 7
        if k != 0:
            raise AssertionError("SQRT shift count")
        mp = _dabs(mp)
        a = _add(mp, _sx(NEG12))
        cost += 2 + 1 + 2 + 1
        if _bzmf(a):
            s = 1 << (13 - mp)
            h, _ = _mp(s, t[2])
            return _shr_tp(t[0], t[1], h, s), cost + 1 + 40
        cost += 2


def _shr_tp(t0, t1, t2, s):
    """MPACSHR+3: MPAC+2 := t2, then (t0, t1) times the shifting bit s added in."""
    h, lo = _mp(s, t0)
    b, bl = _mp(s, t1)
    p1, p2, _ = _das(lo, t2, _sx(b), _sx(bl))
    return [h, p1, p2]


def abval(c: OpContext) -> None:
    """ABVAL: MPAC := |V| (MODE DP), LVSQUARE := |V|^2 (VSQ, then the SQRT instruction)."""
    sq, k = _vsqsub(c, c.mpac)
    cost = UNARY_PREFIX + 2 + 1 + k + 2 + 4 + 2 + 3 + 1
    c.mode = MODE_DP
    c.vac[34], c.vac[35] = sq[0], sq[1]
    r0, r1, r2, n, k = _fsqrtsub(c, sq[0], sq[1], sq[2])
    cost += k
    t, k = _sqrt_tail(r0, r1, r2, n)
    c.mpac = t + sq[3:7]
    c.cost += cost + k


def vsq(c: OpContext) -> None:
    """VSQ: MPAC := V . V (TP, MODE DP)."""
    out, k = _vsqsub(c, c.mpac)
    c.mpac = out
    c.mode = MODE_DP
    c.cost += UNARY_PREFIX + 1 + k + 1 + 5


def vcomp(c: OpContext) -> None:
    """VCOMP (DCOMP in vector mode): negate the six vector words; MPAC+2 kept."""
    m = c.mpac
    for i in (0, 1, 3, 4, 5, 6):
        m[i] = ~m[i] & M15
    c.cost += UNARY_PREFIX + 24


def vdef(c: OpContext) -> None:
    """VDEF: the DP in MPAC is X, the last DP pushed Y, the one before Z (PUSHLOC -= 4); MODE
    vector."""
    y = c.pop(2)
    z = c.pop(2)
    c.mpac[3], c.mpac[4] = y
    c.mpac[5], c.mpac[6] = z
    c.mode = MODE_VECTOR
    c.cost += UNARY_PREFIX + 28


# --- shifts ------------------------------------------------------------------------------------
def _vssr(m, idx):
    """VSSR: shift each component right idx+1 places (0 <= idx <= 12), rounding; MPAC+2 := +0.
    Returns (words, cost from VSSR's first instruction to DANZIG)."""
    s = 1 << (13 - idx)
    out = list(m)
    cost = 6 + 18 + 14
    for i in (0, 3, 5):
        m0, m1 = m[i], m[i + 1]
        h1, l1 = _mp(s, m1)
        acc = _add(_sx(l1), _sx(l1))
        o = _ovf(acc)
        if o:
            h1 = _oc(_add(_pm1(o), _sx(h1)))
            cost += 1
        h0, l0 = _mp(m0, s)
        out[i], out[i + 1], _ = _das(0, h1, _sx(h0), _sx(l0))
        cost += 32
    out[2] = 0
    return out, cost


def _vssl(c, m, mptemp):
    """VSSL: shift left one place at a time (mptemp+1 times), each component doubled with the
    OVERFLOW fix-up.  Returns (words, cost to DANZIG)."""
    m = list(m)
    cost = 0
    while True:
        for i, comp in ((0, 0), (3, 1), (5, 2)):
            h, lo, a = _das(m[i], m[i + 1], _sx(m[i]), _sx(m[i + 1]))
            m[i], m[i + 1], k = _fix(c, h, lo, a, comp)
            cost += 7 + k
        cost += 2
        k = _cls(mptemp)
        if k == 0:
            mptemp = _dabs(mptemp)
            cost += 1 + 2
            continue
        if k != 1:
            raise AssertionError("VSSL count")
        return m, cost + 1


def _vright(c, m, mptemp):
    """RIGHT for vectors from ``CA MPTEMP``: whole-word shifts (rounded) by 14 while the count
    allows, then VSSR.  Returns (words, cost)."""
    m = list(m)
    cost = 2
    a = _sx(mptemp)
    while True:
        a = _add(a, _sx(NEG12))
        cost += 2 + 1
        if _bzmf(a):
            out, k = _vssr(m, 0 if mptemp == M15 else _int(mptemp))
            return out, cost + 1 + k
        cost += 2
        a = _add(a, _sx(NEGONE))
        mptemp = _oc(a)
        cost += 2 + 2 + 2 + 2
        for i in (0, 3, 5):
            hi, lo = m[i], m[i + 1]
            acc = _add(_sx(lo), _sx(lo))
            m[2] = _oc(acc)
            o = _ovf(acc)
            rnd = _pm1(o) if o else 0
            m[i], m[i + 1], _ = _das(0, hi, 0, rnd)
            cost += 4 + (9 if o else 11) + 3
        cost += 2
        k = _cls(mptemp)
        if k == 3:
            return m, cost + 1
        if k == 1:
            a = 0
            cost += 1
            continue
        if k == 2:
            raise AssertionError("VRIGHT2 count")
        mptemp = _dabs(mptemp)
        a = mptemp
        cost += 2 + 1


def vector_short_shift(c: OpContext, left: bool, n: int) -> None:
    """VSLn / VSRn, n = 1..8 (right shifts round, left shifts do not)."""
    if not 1 <= n <= 8:
        raise ValueError(f"short vector shift count {n} outside 1-8")
    cost = SHORT_PREFIX + 8
    if left:
        out, k = _vssl(c, c.mpac, n - 1)
        cost += 1 + k
    else:
        out, k = _vssr(c.mpac, n - 1)
        cost += k
    c.mpac = out
    c.cost += cost


def vector_shift(c: OpContext, left: bool, n: int) -> None:
    """VSL / VSR with the count ``n`` of the address word after indexing (-127..124): a negative
    count shifts the other way (the flight code's pseudo-sign bit 8), 0 does nothing."""
    if not -127 <= n <= 127:
        raise ValueError(f"vector shift count {n} outside -127..127")
    cost = GSHIFT_PREFIX
    if n == 0:  # GENSHIFT: zero count, no round for vectors (MASK, CCS, CAF, MASK, CCS, TCF)
        c.cost += cost - 1 + 2 + 2 + 2 + 1
        return
    low7 = n if n > 0 else 0o200 + n
    mptemp = low7 - 1
    cost += 13
    if n > 0:
        go_left = left
    else:
        go_left = not left
        cost += 1
        if left:  # RIGHT-: |n| - 1 from the 7-bit count
            mptemp = _oc(_add(~_sx(mptemp) & M16, 0o176))
            cost += 2 + 2 + 2 + 1
        else:  # LEFT-
            mptemp = _oc(~_add(~0o176 & M16, _sx(mptemp)) & M16)
            cost += 2 + 2 + 2 + 2
    if go_left:
        cost += (1 if n > 0 else 0) + 2 + 1
        out, k = _vssl(c, c.mpac, mptemp)
    else:
        cost += 2
        out, k = _vright(c, c.mpac, mptemp)
    c.mpac = out
    c.cost += cost + k


def vgshift(c: OpContext, left: bool, n: int, reversed_: bool = False) -> None:
    """The dispatcher's form of VSL/VSR: ``left`` the direction actually shifted, ``n`` >= 0
    places, ``reversed_`` when an indexed count went negative (the op's mnemonic is the other
    direction; the RIGHT-/LEFT- prologue runs)."""
    if reversed_:
        vector_shift(c, not left, -n)
    else:
        vector_shift(c, left, n)


def _short(left, n):
    return lambda c: vector_short_shift(c, left, n)


OPS = {
    "VAD": vad, "VSU": vsu, "BVSU": bvsu, "DOT": dot, "VXV": vxv, "VPROJ": vproj,
    "VXSC": vxsc, "V/SC": vsc, "MXV": mxv, "VXM": vxm, "UNIT": unit, "ABVAL": abval,
    "VSQ": vsq, "VCOMP": vcomp, "VDEF": vdef,
    "VSHORT": vector_short_shift, "VGSHIFT": vgshift,
}
for _n in range(1, 9):
    OPS[f"VSL{_n}"] = _short(True, _n)
    OPS[f"VSR{_n}"] = _short(False, _n)
del _n
