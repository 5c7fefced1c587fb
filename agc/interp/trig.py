"""SQRT, SIN, COS, ASIN, ACOS: the interpreter's unary scalar functions, bit for bit and cycle
for cycle as Luminary099's interpreter computes them (REF §7; costs per ``context``).

Each op takes its argument from MPAC (DP, or TP where the routine reads MPAC+2) and leaves
its result in MPAC..MPAC+2.  None of them writes MODE or OVFIND: a TP argument leaves MODE
TP, and MPAC+2 holds whatever the routine's last step put there (SIN/COS/ASIN/ACOS: the low
word of the final triple-precision product; SQRT: the unnormalisation's low word, or the
argument's own MPAC+2 when no unnormalisation was needed).

The arithmetic is done on AGC words with the CPU's rules (REF §1, §3): ones'-complement
16-bit adds with end-around carry, MP with its ±0 rules, DV, DAS with its carry and
overflow indicator, and the edited registers SR (shift right) and CYL (cycle left): the
primitives of ``regs``, shared with ``scalar`` and ``vector``.

Algorithms (learned from the flight code, written afresh):

* SQRT: the argument is normalised by whole words (each step counts 7 result shifts) and
  then by two bits at a time into y in [1/8, 1/2) with 2y = 4^k * x; a linear seed
  X0/2 = slope*y + bias/2 (0.5884/0.4192 for y >= 1/4, 0.8324/0.2974 below), one SP
  Newton step and one DP Newton step (a DP quotient built from two DVs) give sqrt(2y) in
  [1/2, 1) (the flight code's guard, POSMAX on a DP overflow of the last step, is kept,
  though no argument reaches it).  The root is shifted right k places (TP, truncating;
  MPAC+2 receives the bits).  Negative arguments give 0 when the high word is ±0 (the
  first non-zero word below it is negative) or -1 with a low word that is not negative;
  every other negative argument aborts with 1302.  The argument's 28 leading bits count (MPAC+2 only
  when shifts bring it up).
* SIN: 2x is formed with DDOUBL (an overflow drops a half revolution and complements),
  then y = 2x with |y| >= 1/2 is folded to ±1 - y; the result is y*P(y^2) with Hastings'
  quartic P (the interpreter's POLY, Horner in DP with TP products) doubled twice in TP.
  COS(x) = SIN(1/4 - |x|), the sign of x taken from MPAC..MPAC+2 (first non-zero word).
* ACOS: for x > 0 acos(2x)/2pi = sqrt(1/2 - x) * P7(x) (P7 a 7th-degree polynomial);
  x < 0 uses 1/2 - acos(-x); x = 0 gives 1/4.  ASIN = 1/4 - ACOS.  A high word of exactly
  1/2 gives 0 unless the low word is negative; a high word of 1/2 + 1 LSB gives 0 quietly;
  larger magnitudes raise alarm 1301 (ALARM: the job goes on) and give the |2x| = 1
  value: ACOS 0 or 1/2, ASIN 1/4 or -1/4.  The sign is that of the first non-zero word of
  MPAC..MPAC+2, so MPAC+2 matters even in DP mode, as it does in SQRT's normalisation.

Costs (MCT) count every instruction of the path taken, with the hardware's 2 MCT for a
BZF/BZMF that does not branch, from the unary dispatch (16 MCT, shared by the five ops) to
the return to DANZIG.  The ALARM call is charged for the case where FAILREG is empty (its
first alarm); an alarm landing in FAILREG+1 costs 3 MCT less, in FAILREG+2 4 more, and a
fourth alarm 9 more.
"""

from __future__ import annotations

from agc.word import dp_from_float

from .context import OpContext
from .fastword import sine as _ksine  # SINE as one numba kernel; ``_sine`` is its reference
from .regs import _add, _das, _ddoubl, _mp, _oc, _sr_edit as _sr, _sx
from .regs import _dmpsub as _dmpsub_words, _dsqsub as _dsqsub_words

__all__ = ["sqrt", "sin", "cos", "asin", "acos", "OPS", "ALARM_ASIN_ACOS", "ABORT_SQRT",
           "SIN_COEFFS", "ACOS_COEFFS", "SQRT_SEEDS"]

ALARM_ASIN_ACOS = 0o1301
ABORT_SQRT = 0o1302

_M15 = 0o77777
_M16 = 0o177777
_SIGN = 0o40000
_NEG0 = 0o77777
_HALF = 0o20000
_QUARTER = 0o10000
_POSMAX = 0o37777
_NEG_HALF = 0o57777
_NEG_ONE16 = 0o177776  # -1 in A

# --- constants (the rope's 2DEC/DEC words are these decimal values, rounded to nearest) --
# SIN: P(z) = sum a_i z^i, z = y^2; 4*y*P(y^2) ~ sin(pi*y)/2 for |y| <= 1/2.
SIN_COEFFS = tuple(dp_from_float(v) for v in
                   (+.3926990796, -.6459637111, +.318758717, -.074780249, +.009694988))
# ACOS: coefficient i is stored scaled by 2^i.
ACOS_COEFFS = tuple(dp_from_float(v * 2 ** i) for i, v in enumerate(
    (+.353553385, -.0483017006, +.0200273085, -.0112931863, +.00695311612, -.00384617957,
     +.001501297736, -.000284160334)))
# SQRT seeds (slope, bias/2) for y in [1/4, 1/2) ("HI") and [1/8, 1/4) ("LO")
_SLOPEHI = 0o22650   # .5884
_BIASHI = 0o06552    # .4192 B-1
_SLOPELO = 0o32506   # .8324
_BIASLO = 0o04604    # .2974 B-1
SQRT_SEEDS = {"hi": (_SLOPEHI, _BIASHI), "lo": (_SLOPELO, _BIASLO)}

# --- costs of shared pieces (MCT) ------------------------------------------------------
_DISPATCH = 16      # OPJUMP..UNAJUMP: test the prefix bits, select bank 0, jump to the routine
_DMPSUB = 49        # DP x DP -> TP product, including its return (not the calling TC)
_DSQSUB = 33        # DP square -> TP, including its return
_POLY_ENTRY = 34    # TC POLY, read degree/coefficient pointer, load A(N), save x
_POLY_STEP = 61     # TC DMPSUB + product, add the next coefficient, test the count
_POLY_LOOP = 7      # decrement the count and the coefficient pointer
_POLY_RETURN = 2
_TP_SHL1 = 11       # TP shift left one (DCA, DAS, AD, ADS)
_ALARM = 33         # TC ALARM1's body for a first alarm (FAILREG empty) back to the caller


# --- CPU arithmetic on words (REF §1, §3) -----------------------------------------------
def _neg(w):
    return ~w & _M15


def _is_zero(w):
    return w == 0 or w == _NEG0


def _dv(a16, l, k):  # noqa: E741
    """DV: (A, L) / K for a dividend smaller than the divisor -> (quotient, remainder).

    Not ``regs._dv``: L, the quotient and the remainder are 15-bit words here, not register
    values, and a high dividend word as large as the divisor is refused (``regs._dv`` gives
    +-POSMAX there), as is a zero divisor; SQRT's Newton steps never divide so."""
    a = _oc(a16)
    ia = a - _M15 if a & _SIGN else a
    il = l - _M15 if l & _SIGN else l
    value = ia * 0o40000 + il
    neg_dividend = bool(l & _SIGN) if _is_zero(a) else bool(a & _SIGN)
    ik = k - _M15 if k & _SIGN else k
    if value == 0:  # zero dividend: signed zero quotient (the divisor is never 0 here)
        return (_NEG0 if neg_dividend != bool(k & _SIGN) else 0), l
    mag = -value if value < 0 else value
    kmag = -ik if ik < 0 else ik
    if mag >> 14 >= kmag:
        raise AssertionError("DV with a dividend not smaller than the divisor")  # unreachable
    q = mag // kmag
    r = mag - q * kmag
    qw = q if neg_dividend == (ik < 0) else _neg(q)
    if r == 0:
        rw = _NEG0 if neg_dividend else 0
    else:
        rw = _neg(r) if neg_dividend else r
    return qw, rw


# --- the interpreter's multi-precision subroutines (on the mpac list) --------------------
def _dmpsub(m, b):
    """MPAC(TP) := MPAC(DP) * b(DP): four partial products accumulated with DAS (49 MCT)."""
    m[0], m[1], m[2] = _dmpsub_words(m[0], m[1], b[0], b[1])


def _dsqsub(m):
    """MPAC(TP) := MPAC(DP)^2, the cross term doubled with DDOUBL (33 MCT)."""
    m[0], m[1], m[2] = _dsqsub_words(m[0], m[1])


def _poly(m, coeffs):
    """POLY: MPAC := sum coeffs[i] * x^i, x = MPAC(DP), by Horner; returns its cost."""
    x = (m[0], m[1])
    m[0], m[1] = coeffs[-1]
    for a in reversed(coeffs[:-1]):
        _dmpsub(m, x)
        m[0], m[1], _ = _das(m[0], m[1], _sx(a[0]), _sx(a[1]))
    n = len(coeffs) - 1
    return _POLY_ENTRY + n * _POLY_STEP + (n - 1) * _POLY_LOOP + _POLY_RETURN


def _tp_shl1(m):
    """TP shift left one place (no overflow expected); returns the new high word as A."""
    m[1], m[2], carry = _das(m[1], m[2], _sx(m[1]), _sx(m[2]))
    a = _add(_add(carry, _sx(m[0])), _sx(m[0]))
    m[0] = _oc(a)
    return a


def _branch(m):
    """BRANCH: sign of the TP MPAC from its first non-zero word -> (sign, MCT incl. TC)."""
    cost = 1
    for i in range(3):
        w = m[i]
        cost += 2
        if w == 0 or w == _NEG0:
            if w == 0:
                cost += 1        # +0 takes one more jump than -0
            continue
        if w & _SIGN:
            return -1, cost + 4  # to the negative return (INDEX Q; TC 2)
        return 1, cost + 2       # TC Q
    return 0, cost + 3           # INDEX Q; TC 1


def _dp_half(hi, lo):
    """DP MPAC/2 as SQRTSUB forms it: high word times 1/2, low word through SR, added."""
    h, t = _mp(hi, _HALF)
    return h, _oc(_add(_sx(_sr(lo)), _sx(t)))


class _Negative(Exception):
    """SQRTSUB found a negative argument beyond its tolerance."""


def _sqrt_newton(m, slope, bias):
    """Seed and two Newton steps on y = MPAC(DP) in [1/8, 1/2): MPAC := sqrt(2y) (DP)."""
    y_hi, y_lo = m
    buf = _oc(_add(_sx(_mp(slope, y_hi)[0]), _sx(bias)))          # X0/2
    q, _ = _dv(_sx(y_hi), 0, buf)                                  # y/(X0/2), SP
    x1 = _add(_sx(_mp(q, _HALF)[0]), _sx(buf))                     # X1 = X0/2 + y/X0
    buf = _oc(x1)
    h_hi, h_lo = _mp(_oc(x1), _HALF)                               # X1/2 (DP)
    q1, r1 = _dv(_sx(y_hi), y_lo, buf)                             # y/X1 to DP precision
    q2, _ = _dv(_sx(r1), 0, buf)
    hi, lo, ovf = _das(h_hi, h_lo, _sx(q1), _sx(q2))               # X2 = X1/2 + y/X1
    if ovf == 0:
        m[0], m[1] = hi, lo
        return 57
    m[0] = m[1] = _POSMAX                                          # argument near 1
    return 64


def _sqrtsub(m):
    """SQRTSUB on the TP MPAC: normalised root in MPAC, MPAC+1 -> (shift count k, MCT).

    The root must be shifted right k places.  Raises _Negative for the abort cases.
    """
    cost = 7                       # TC SQRTSUB, zero the count, CCS MPAC
    k = 0
    for level in range(3):
        h = m[0]
        if h != 0 and h != _NEG0 and not h & _SIGN:
            break                  # positive: normalise bits below
        if h & _SIGN and h != _NEG0:
            if level == 0:         # a negative argument
                cost += 1
                if h != 0o77776:
                    raise _Negative
                cost += 4          # |h| = 1 LSB: CCS A, CCS MPAC+1
                l = m[1]
                if l & _SIGN and l != _NEG0:
                    raise _Negative
                cost += 3 if l != 0 and l != _NEG0 else 1  # (ZEROANS, +0, -0 paths)
            else:                  # the shifted-up word is negative: tiny, call it 0
                cost += 1 + 3
            m[0] = m[1] = 0
            return k, cost + 6     # FIXROOT
        # a zero word: shift MPAC left one word
        if h == 0:
            cost += 1
        if level == 0:
            m[0], m[1], m[2] = m[1], m[2], 0
            k = 7
            cost += 12
        elif level == 1:
            m[0], m[1] = m[1], 0
            k = 14
            cost += 10
        else:
            if h == 0:             # (the +0 "jump" here is the return itself)
                return k, cost + 1
            m[0] = m[1] = 0        # -0: FIXROOT with +0
            return k, cost + 1 + 6
    cost += 1                      # to SMPAC+
    h = m[0]
    cost += 3                      # >= 1/2 ? (AD, EXTEND; BZMF below)
    if h >= _HALF:
        cost += 2 + 16             # BZMF not taken; MPAC/2
        m[0], m[1] = _dp_half(m[0], m[1])
        seed = "hi"
    else:
        cost += 1 + 3              # >= 1/4 ?
        if h >= _QUARTER:
            cost += 2 + 16
            m[0], m[1] = _dp_half(m[0], m[1])
            seed = "lo"
        else:
            cost += 1
            # y = 2 * 4^(k'-1) * MPAC: shift the TP left 1, then 2 at a time, until
            # y >= 1/8 (the test reads the CYL-cycled double of the high word).
            k += 1
            a = _tp_shl1(m)
            cost += 17
            while True:
                w = _oc(_add(a, a))
                if w & 0o20000:          # y >= 1/4
                    cost += 3
                    seed = "hi"
                    break
                if w & 0o10000:          # y >= 1/8
                    cost += 5
                    seed = "lo"
                    break
                cost += 5 + 11 + 17
                _tp_shl1(m)
                k += 1
                a = _tp_shl1(m)
    pair = [m[0], m[1]]
    if seed == "hi":
        cost += 8
    else:
        cost += 9
    cost += _sqrt_newton(pair, *SQRT_SEEDS[seed])
    m[0], m[1] = pair
    return k, cost


def _shr_trunc(m, k):
    """MPAC(TP) := (MPAC, MPAC+1, 0) shifted right k <= 13 places by multiplication."""
    s = 1 << (14 - k)
    h0, l0 = _mp(s, m[0])
    h1, l1 = _mp(s, m[1])
    m[0] = h0
    m[1], m[2], _ = _das(l0, m[2], _sx(h1), _sx(l1))


# --- the ops ------------------------------------------------------------------------------
def sqrt(c: OpContext) -> None:
    """SQRT: MPAC := sqrt(MPAC) (TP argument, DP root; REF §7)."""
    m = c.mpac
    try:
        k, cost = _sqrtsub(m)
    except _Negative:
        c.abort(ABORT_SQRT)
    cost += _DISPATCH + 2          # CCS MPTEMP
    if k == 0:
        c.cost += cost + 1
        return
    cost += 1 + 3                  # to the k <= 13 test (AD NEG12, EXTEND)
    if k <= 13:
        cost += 1 + 9 + 21         # BZMF taken; select the shift bit; MPACSHR
        m[2] = 0
        _shr_trunc(m, k)
    else:
        cost += 2 + 5 + 14         # BZMF not taken; no-round setup; one-word shift (GENSCR)
        m[0], m[1], m[2] = 0, m[0], m[1]
        r = k - 14
        if r == 0:
            cost += 7              # count exhausted (-0), no round: to DANZIG
        else:
            cost += 3 + 4 + 13 + 6 + 21   # count again, DOSSHFT, full TP MPACSHR
            s = 1 << (14 - r)
            m2 = _mp(s, m[2])[0]
            h0, l0 = _mp(s, m[0])
            h1, l1 = _mp(s, m[1])
            m[0] = h0
            m[1], m[2], _ = _das(l0, m2, _sx(h1), _sx(l1))
    c.cost += cost


def _sine(m):
    """SIN of MPAC(DP) in revolutions, scaled 1/2 -> TP MPAC; returns the MCT from SINE.
    (Register level: the reference of ``fastword.sine``, which the ops call.)"""
    a, l2 = _ddoubl(_sx(m[0]), _sx(m[1]))
    l2 = _oc(l2)
    t = a & 0o140000
    if t == 0o040000 or t == 0o100000:   # |2x| >= 1: drop a half turn and complement
        a = ~a & _M16
        l2 = _neg(l2)
        cost = 15
    else:
        cost = 12
    m[0], m[1] = _oc(a), l2
    d = _add(_sx(m[0]), _sx(m[0]))
    t = d & 0o140000
    cost += 6
    if t == 0o040000 or t == 0o100000:   # |y| >= 1/2: y := ±1 - y
        one = _add(_sx(_HALF), _sx(_HALF)) if t == 0o040000 else \
            _add(_sx(_NEG_HALF), _sx(_NEG_HALF))
        m[0] = _oc(_add(one, _sx(_neg(m[0]))))
        m[1] = _neg(m[1])
        cost += 15
    else:
        cost += 1
    y = (m[0], m[1])
    _dsqsub(m)
    cost += 7 + 1 + _DSQSUB
    cost += _poly(m, SIN_COEFFS)
    _dmpsub(m, y)
    cost += 5 + _DMPSUB
    _tp_shl1(m)
    _tp_shl1(m)
    return cost + 2 * _TP_SHL1 + 1


def sin(c: OpContext) -> None:
    """SIN: MPAC := sin(2 pi MPAC)/2 (REF §7)."""
    m = c.mpac
    m[0], m[1], m[2], cost = _ksine(m[0], m[1])
    c.cost += _DISPATCH + cost


def cos(c: OpContext) -> None:
    """COS: MPAC := cos(2 pi MPAC)/2 = SIN(1/4 - |MPAC|) (REF §7)."""
    m = c.mpac
    sign, cost = _branch(m)
    cost += 1
    if sign > 0:
        m[0], m[1] = _neg(m[0]), _neg(m[1])
        cost += 7
    m[0] = _oc(_add(_sx(_QUARTER), _sx(m[0])))
    m[0], m[1], m[2], k = _ksine(m[0], m[1])
    c.cost += _DISPATCH + cost + 4 + k


def _arccos(c, m, is_asin):
    """ACOS (and the ASIN epilogue) on MPAC; returns the MCT after the dispatch."""
    cost = 5 if is_asin else 4
    sign, bc = _branch(m)
    cost += bc
    if sign == 0:                        # acos(0) = 1/4 (the low word keeps its zero)
        m[0] = _QUARTER
        cost += 1 + 3 + 2
        return cost + _epilogue(m, False, is_asin)
    negative = sign < 0
    if negative:                         # acos(x) = 1/2 - acos(-x)
        m[0], m[1] = _neg(m[0]), _neg(m[1])
        cost += 13
    else:
        cost += 1
    cost += 6
    d = _oc(_add(_sx(m[0]), _sx(_neg(_HALF))))   # high word - 1/2
    zero_answer = False
    if d == _NEG0:                       # high word exactly 1/2
        cost += 2
        l = m[1]
        if l != 0 and l != _NEG0 and l & _SIGN:
            cost += 1
        else:
            zero_answer = True
            cost += 3 if (l != 0 and l != _NEG0) else (1 if l == 0 else 0)
    elif not d & _SIGN:                  # above 1/2
        cost += 1 + 1
        if d == 1:                       # only 1 LSB above: 0 without an alarm
            cost += 1
        else:
            cost += 2 + 1 + 3 + 1 + _ALARM + 2 + 1
            c.alarm(ALARM_ASIN_ACOS)
        zero_answer = True
    else:
        cost += 1
    if zero_answer:
        m[0] = m[1] = 0
        cost += 4
        return cost + _epilogue(m, negative, is_asin)
    # acos(2x)/2pi = sqrt(1/2 - x) * P7(x)
    x = (m[0], m[1])
    m[0] = _oc(_add(_sx(_neg(m[0])), _sx(_HALF)))
    m[1] = _neg(m[1])
    cost += 12
    try:
        k, sc = _sqrtsub(m)
    except _Negative:                    # 1/2 - x is never negative here
        raise AssertionError("ACOS: negative SQRTSUB argument")
    cost += sc + 2
    if k:
        # shift the root right k places, rounding into MPAC+1, MPAC+2 := 0
        s = 1 << (14 - k)
        h1, l1 = _mp(s, m[1])
        d = _add(_sx(l1), _sx(l1))
        t = d & 0o140000
        cost += 1 + 6 + 1 + 11 + 4 + 1 + 15 + 1
        if t == 0o040000 or t == 0o100000:
            h1 = _oc(_add(1 if t == 0o040000 else _NEG_ONE16, _sx(h1)))
            cost += 1
        h0, l0 = _mp(m[0], s)
        m[0], m[1], _ = _das(0, h1, _sx(h0), _sx(l0))
        m[2] = 0
    root = (m[0], m[1])
    m[0], m[1] = x
    cost += 9
    cost += _poly(m, ACOS_COEFFS)
    _dmpsub(m, root)
    cost += 5 + _DMPSUB
    return cost + _epilogue(m, negative, is_asin)


def _epilogue(m, negative, is_asin):
    """The exits through ESCAPE: 1/2 - r for a negative argument, then 1/4 - r for ASIN."""
    cost = 2                             # TC ESCAPE and the jump kept there
    if negative:
        m[0] = _oc(_add(_sx(_neg(m[0])), _sx(_HALF)))
        m[1] = _neg(m[1])
        cost += 9 + 2                    # and TC ESCAPE2
    if is_asin:
        m[0] = _oc(_add(_sx(_neg(m[0])), _sx(_QUARTER)))
        m[1] = _neg(m[1])
        cost += 9 + 1                    # and its TCF DANZIG
    return cost


def acos(c: OpContext) -> None:
    """ACOS: MPAC := acos(2 MPAC)/(2 pi) (REF §7); |2x| > 1: alarm 1301, 0 or 1/2."""
    c.cost += _DISPATCH + _arccos(c, c.mpac, False)


def asin(c: OpContext) -> None:
    """ASIN: MPAC := asin(2 MPAC)/(2 pi) = 1/4 - ACOS (REF §7); |2x| > 1: alarm 1301, ±1/4."""
    c.cost += _DISPATCH + _arccos(c, c.mpac, True)


OPS = {"SQRT": sqrt, "SIN": sin, "COS": cos, "ASIN": asin, "ACOS": acos}
