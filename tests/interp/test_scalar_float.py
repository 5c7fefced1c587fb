"""agc.interp.scalar against the float meaning of each op (agc.reference.interp_scalar):
random operands across each op's range, words agreeing in sign or not; the fixed-point result
must be within ERROR_BOUND_LSB (units of 2^-28) of the float value, exactly equal where the
LGC is exact.  (Bit-exactness against the flight code is tests/interp/test_scalar.py.)"""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from agc.interp import scalar as S
from agc.interp.context import MODE_DP, MODE_TP, OpContext
from agc.reference import interp_scalar as R
from agc.word import from_int, int_to_dp, int_to_tp, to_int

DP_MAX = (1 << 28) - 1
TP_MAX = (1 << 42) - 1
M15 = 0o77777
# float64 rounding of the reference (a*b, a/b) is < 2^-24 LSB here; allowed on top of a bound
EPS = 2.0 ** -20
SETTINGS = settings(max_examples=300, deadline=None)


# --- operands ---------------------------------------------------------------------------------
def _mix(words, k):
    """Re-express words[k-1], words[k] with disagreeing signs (same value), if possible."""
    hi, lo = to_int(words[k - 1]), to_int(words[k])
    if hi == 0 or lo == 0 or (hi > 0) != (lo > 0) or abs(hi) >= 16383:
        return words
    s = 1 if hi > 0 else -1
    w = list(words)
    w[k - 1] = from_int(hi + s)
    w[k] = from_int(lo - s * 16384)
    return w


@st.composite
def dp(draw, max_int=DP_MAX, allow_mixed=True):
    """(words, value as an int of 2^-28): magnitudes of every scale, any sign representation."""
    shift = draw(st.integers(0, 27))
    m = draw(st.integers(0, max_int >> shift))
    n = -m if draw(st.booleans()) else m
    words = list(int_to_dp(n))
    if n and draw(st.booleans()):              # a zero of the other sign in a zero word
        words = [M15 if (w == 0 and n < 0) else w for w in words]
    if allow_mixed and draw(st.booleans()):
        words = _mix(words, 1)
    assert (to_int(words[0]) << 14) + to_int(words[1]) == n
    return words, n


@st.composite
def tp(draw, max_int=TP_MAX, allow_mixed=True):
    shift = draw(st.integers(0, 41))
    m = draw(st.integers(0, max_int >> shift))
    n = -m if draw(st.booleans()) else m
    words = list(int_to_tp(n))
    if allow_mixed and draw(st.booleans()):
        words = _mix(words, draw(st.sampled_from((1, 2))))
    assert (to_int(words[0]) << 28) + (to_int(words[1]) << 14) + to_int(words[2]) == n
    return words, n


JUNK = st.lists(st.integers(0, M15), min_size=4, max_size=4)


def dp_val(m):
    return ((to_int(m[0]) << 14) + to_int(m[1])) * R.LSB


def tp_val(m):
    return ((to_int(m[0]) << 28) + (to_int(m[1]) << 14) + to_int(m[2])) * R.TP_LSB


def err_lsb(got, want):
    return abs(got - float(want)) / R.LSB


def ctx(words, junk, mode=MODE_DP):
    w = list(words) + [0] * (3 - len(words))
    return OpContext(w + junk, mode)


# --- add / subtract ---------------------------------------------------------------------------
@SETTINGS
@given(dp(), dp(), JUNK, st.sampled_from(("DAD", "DSU", "BDSU")))
def test_dp_add_sub(a, b, junk, op):
    (aw, av), (bw, bv) = a, b
    ref = {"DAD": R.dad, "DSU": R.dsu, "BDSU": R.bdsu}[op](av * R.LSB, bv * R.LSB)
    c = ctx(aw, junk)
    S.OPS[op](c, bw)
    if R.in_range(ref):
        assert c.ovfind == 0
        assert err_lsb(dp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB[op]
    else:
        assert c.ovfind != 0
    assert c.mpac[3:] == junk


@SETTINGS
@given(tp(), tp(), JUNK)
def test_tad(a, b, junk):
    (aw, av), (bw, bv) = a, b
    ref = R.tad(av * R.TP_LSB, bv * R.TP_LSB)
    c = ctx(aw, junk, MODE_TP)
    S.tad(c, bw)
    if R.in_range(ref):
        assert c.ovfind == 0
        assert err_lsb(tp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["TAD"]
    else:
        assert c.ovfind != 0


# --- multiply -----------------------------------------------------------------------------------
@SETTINGS
@given(dp(), dp(), JUNK, st.sampled_from((MODE_DP, MODE_TP)))
def test_dmp_dmpr(a, b, junk, mode):
    (aw, av), (bw, bv) = a, b
    ref = R.dmp(av * R.LSB, bv * R.LSB)
    c = ctx(aw, junk, mode)
    S.dmp(c, bw)
    assert err_lsb(tp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["DMP"] + EPS
    assert c.mode == mode and c.ovfind == 0
    c = ctx(aw, junk, mode)
    S.dmpr(c, bw)
    assert err_lsb(dp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["DMPR"] + EPS
    assert c.mode == MODE_DP and c.mpac[2] == 0


@SETTINGS
@given(dp(), JUNK)
def test_dsq(a, junk):
    aw, av = a
    c = ctx(aw, junk)
    S.dsq(c)
    assert err_lsb(tp_val(c.mpac), R.dsq(av * R.LSB)) <= R.ERROR_BOUND_LSB["DSQ"] + EPS


# --- divide -----------------------------------------------------------------------------------
@SETTINGS
@given(dp(), dp(), JUNK, st.booleans(), st.sampled_from(("DDV", "BDDV")))
def test_divide(a, b, junk, agree, op):
    """Quotient within the bound when the divisor exceeds the dividend in magnitude, else the
    overflow answer ±(37777, 37777) with OVFIND (REF §7)."""
    (aw, av), (bw, bv) = a, b
    if agree:                                   # re-draw the words with agreeing signs
        aw, bw = list(int_to_dp(av)), list(int_to_dp(bv))
    num, den = (av, bv) if op == "DDV" else (bv, av)
    c = ctx(aw, junk)
    S.OPS[op](c, bw)
    if num == 0 and den != 0:                   # zero dividend: returns at once
        assert dp_val(c.mpac) == 0 and c.ovfind == 0
        return
    if abs(num) < abs(den):
        ref = (R.ddv if op == "DDV" else R.bddv)(av * R.LSB, bv * R.LSB)
        bound = R.DDV_AGREEING_BOUND_LSB if agree else R.ERROR_BOUND_LSB[op]
        assert err_lsb(dp_val(c.mpac), ref) <= bound + EPS
        assert c.ovfind == 0 and c.mpac[2] == 0
    else:
        assert c.ovfind == 1
        neg = (num < 0) != (den < 0) and num != 0
        assert c.mpac[:2] == ([0o40000, 0o40000] if neg else [0o37777, 0o37777])


# --- sign, complement, absolute value, round ------------------------------------------------
@SETTINGS
@given(tp(), dp(), JUNK, st.sampled_from((MODE_DP, MODE_TP)))
def test_sign_dcomp_abs(a, b, junk, mode):
    (aw, av), (bw, bv) = a, b
    x = av * R.TP_LSB
    for fn, ref in ((lambda c: S.sign(c, bw), R.sign(x, bv)), (S.dcomp, R.dcomp(x)),
                    (S.abs_, R.abs_(x))):
        c = ctx(aw, junk, mode)
        fn(c)
        assert err_lsb(tp_val(c.mpac), ref) <= 0
        assert c.mode == mode and c.mpac[3:] == junk


@SETTINGS
@given(tp(), JUNK)
def test_round(a, junk):
    aw, av = a
    c = ctx(aw, junk, MODE_TP)
    S.round_(c)
    ref = R.round_(av * R.TP_LSB)
    if c.ovfind == 0:
        assert err_lsb(dp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["ROUND"]
    else:                                       # rounds up past the largest DP
        assert abs(ref) > 1 - R.LSB
    assert c.mode == MODE_DP and c.mpac[2] == 0


# --- shifts -----------------------------------------------------------------------------------
@SETTINGS
@given(tp(), JUNK, st.integers(1, 45), st.booleans(), st.booleans())
def test_shift_right(a, junk, n, rounded, short):
    aw, av = a
    if short:
        n = 1 + n % 4
    c = ctx(aw, junk, MODE_TP)
    if short:
        S.short_shift(c, False, rounded, n)
    else:
        S.general_shift(c, False, rounded, n)
    ref = R.shift(av * R.TP_LSB, -n)
    if rounded:
        assert err_lsb(dp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["SRR"]
        assert c.mode == MODE_DP
    else:
        assert err_lsb(tp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["SR"]
        assert c.mode == MODE_TP
    assert c.ovfind == 0


@SETTINGS
@given(st.data(), JUNK, st.integers(0, 41), st.booleans(), st.booleans())
def test_shift_left(data, junk, n, rounded, short):
    """Exact (SL) or within half an LSB (SLR) while the high word stays in range; words agree
    in sign here (with disagreeing words the high word may overflow first, see the module
    docstring of agc.reference.interp_scalar)."""
    if short:
        n = 1 + n % 4
    aw, av = data.draw(tp(max_int=TP_MAX >> n, allow_mixed=False))
    c = ctx(aw, junk, MODE_TP)
    if short:
        S.short_shift(c, True, rounded, n)
    else:
        S.general_shift(c, True, rounded, n)
    ref = R.shift(av * R.TP_LSB, n)
    assert c.ovfind == 0
    if rounded:
        assert err_lsb(dp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["SLR"]
    else:
        assert err_lsb(tp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["SL"]


@SETTINGS
@given(tp(), JUNK, st.sampled_from((MODE_DP, MODE_TP)))
def test_norm(a, junk, mode):
    aw, av = a
    c = ctx(aw, junk, mode)
    word = S.norm(c)
    ref, k = R.norm(av * R.TP_LSB)
    assert word == (~int(k)) & M15
    assert err_lsb(tp_val(c.mpac), ref) <= R.ERROR_BOUND_LSB["NORM"]
    if av:
        assert 0.5 <= abs(tp_val(c.mpac)) < 1


def test_left_shift_overflows_on_the_high_word():
    # (020000, -5, 0) is just under 1/2; SL1 overflows (high word doubled) although 2x fits.
    c = OpContext([0o20000, from_int(-5), 0, 0, 0, 0, 0], MODE_TP)
    S.short_shift(c, True, False, 1)
    assert c.ovfind == 1 and c.mpac[:3] == [0, from_int(-10), 0]
    assert math.isclose(2 * (0.5 - 5 * R.LSB), 1 - 10 * R.LSB)
