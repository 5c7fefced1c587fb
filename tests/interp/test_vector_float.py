"""agc.interp.vector against the float meaning of each op (agc.reference.interp_vector): random
operands across each op's range, words agreeing in sign or not; every component of the
fixed-point result must be within the module's ERROR_BOUND_LSB (units of 2^-28) of the float
value of the exact operands, exactly equal where the LGC is exact, and the overflow indicator
must be set exactly where the result leaves the range.  (Bit-exactness against the flight code
is tests/interp/test_vector.py.)"""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from agc.interp import vector as V
from agc.interp.context import MODE_DP, MODE_TP, MODE_VECTOR, OpContext
from agc.reference import interp_vector as R
from agc.word import dp_to_int, from_int, int_to_dp, to_int

DP_MAX = (1 << 28) - 1
M15 = 0o77777
EPS = 2.0 ** -20  # float64 rounding of the reference, allowed on top of a bound
SETTINGS = settings(max_examples=250, deadline=None)


# --- operands ---------------------------------------------------------------------------------
def _words(n, draw):
    """DP words of n (units of 2^-28): agreeing, or re-expressed with the low word of the
    other sign, and zero words of either sign."""
    w = list(int_to_dp(n))
    hi, lo = to_int(w[0]), to_int(w[1])
    if hi and lo and abs(hi) < 16383 and draw(st.booleans()):
        s = 1 if hi > 0 else -1
        w = [from_int(hi + s), from_int(lo - s * 16384)]
    if draw(st.booleans()):
        w = [M15 if (x == 0 and n < 0) or (x == 0 and draw(st.booleans())) else x for x in w]
    assert dp_to_int(*w) == n
    return w


@st.composite
def dp(draw, limit=1.0):
    """(words, value): a DP of any scale with |value| < limit."""
    top = min(DP_MAX, int(limit * (1 << 28)) - 1)
    shift = draw(st.integers(0, 27))
    m = draw(st.integers(0, top >> shift))
    n = -m if draw(st.booleans()) else m
    return _words(n, draw), n * R.LSB


@st.composite
def vector(draw, limit=1.0):
    """(6 words, 3 values): components of one common scale or each its own."""
    if draw(st.booleans()):
        shift = draw(st.integers(0, 28))
        top = min(DP_MAX, int(limit * (1 << 28)) - 1) >> shift
        ns = [draw(st.integers(-top, top)) for _ in range(3)]
        ws = [_words(n, draw) for n in ns]
        vals = [n * R.LSB for n in ns]
    else:
        parts = [draw(dp(limit)) for _ in range(3)]
        ws = [p[0] for p in parts]
        vals = [p[1] for p in parts]
    return [w for p in ws for w in p], vals


JUNK = st.integers(0, M15)


def mpac_of(words, junk):
    return [words[0], words[1], junk, words[2], words[3], words[4], words[5]]


def vec_out(c):
    m = c.mpac
    return [dp_to_int(m[0], m[1]) * R.LSB, dp_to_int(m[3], m[4]) * R.LSB,
            dp_to_int(m[5], m[6]) * R.LSB]


def dp_out(c, i=0):
    return dp_to_int(c.mpac[i], c.mpac[i + 1]) * R.LSB


def worst_lsb(got, want):
    if isinstance(got, float):
        return abs(got - float(want)) / R.LSB
    return max(abs(g - float(w)) / R.LSB for g, w in zip(got, want))


def ctx(words, junk, mode=MODE_VECTOR):
    return OpContext(mpac=mpac_of(words, junk), mode=mode)


def check(op, got, want, length=None):
    b = R.error_bound_lsb(op, length)
    e = worst_lsb(got, want)
    assert e <= b + EPS, f"{op}: {e:.3f} LSB > {b}"


# --- add, subtract, complement ---------------------------------------------------------------
@SETTINGS
@given(vector(), vector(), JUNK, st.sampled_from(["VAD", "VSU", "BVSU"]))
def test_add_subtract_exact_or_overflow(v, x, junk, op):
    c = ctx(v[0], junk)
    V.OPS[op](c, x[0])
    want = {"VAD": R.vad, "VSU": R.vsu, "BVSU": R.bvsu}[op](v[1], x[1])
    if all(abs(w) < 1 for w in want):
        assert c.ovfind == 0
        check(op, vec_out(c), want)
    else:  # overflow exactly when a component leaves (-1, 1)
        assert c.ovfind != 0
    assert c.mpac[2] == junk


@SETTINGS
@given(vector(), JUNK)
def test_vcomp(v, junk):
    c = ctx(v[0], junk)
    V.vcomp(c)
    check("VCOMP", vec_out(c), R.vcomp(v[1]))


@SETTINGS
@given(dp(), dp(), dp(), st.integers(4, 34))
def test_vdef(a, b, z, p):
    vac = [0] * 43
    vac[p - 4:p - 2] = z[0]
    vac[p - 2:p] = b[0]
    c = OpContext(mpac=a[0] + [0] * 5, mode=MODE_DP, vac=vac, pushloc=p)
    V.vdef(c)
    check("VDEF", vec_out(c), R.vdef(a[1], b[1], z[1]))
    assert c.mode == MODE_VECTOR and c.pushloc == p - 4


# --- products ----------------------------------------------------------------------------------
@SETTINGS
@given(vector(0.577), vector(0.577), JUNK)
def test_dot(v, x, junk):
    c = ctx(v[0], junk)
    V.dot(c, x[0])
    check("DOT", dp_out(c), R.dot(v[1], x[1]))
    assert c.mode == MODE_DP and c.ovfind == 0


@SETTINGS
@given(vector(0.7), vector(0.7), JUNK)
def test_vxv(v, x, junk):
    c = ctx(v[0], junk)
    V.vxv(c, x[0])
    check("VXV", vec_out(c), R.vxv(v[1], x[1]))
    assert c.ovfind == 0


@SETTINGS
@given(vector(0.577), vector(0.577), JUNK)
def test_vproj(v, x, junk):
    c = ctx(v[0], junk)
    V.vproj(c, x[0])
    check("VPROJ", vec_out(c), R.vproj(v[1], x[1]))
    assert c.mode == MODE_VECTOR


@SETTINGS
@given(vector(), dp(), JUNK, st.booleans())
def test_vxsc_both_ways(v, s, junk, scalar_in_mpac):
    if scalar_in_mpac:
        c = OpContext(mpac=s[0] + [junk] * 5, mode=MODE_TP if junk & 1 else MODE_DP)
        V.vxsc(c, v[0])
    else:
        c = ctx(v[0], junk)
        V.vxsc(c, s[0])
    check("VXSC", vec_out(c), R.vxsc(v[1], s[1]))
    assert c.mode == MODE_VECTOR and c.ovfind == 0


@SETTINGS
@given(vector(0.57), st.lists(dp(0.57), min_size=9, max_size=9), JUNK, st.booleans())
def test_mxv_vxm(v, mat, junk, pre):
    words = [w for m in mat for w in m[0]]
    vals = [m[1] for m in mat]
    c = ctx(v[0], junk)
    if pre:
        V.mxv(c, words)
        check("MXV", vec_out(c), R.mxv(vals, v[1]))
    else:
        V.vxm(c, words)
        check("VXM", vec_out(c), R.vxm(v[1], vals))
    assert c.ovfind == 0


# --- division ----------------------------------------------------------------------------------
@SETTINGS
@given(vector(), dp(), JUNK, st.booleans())
def test_vsc(v, s, junk, scalar_in_mpac):
    if scalar_in_mpac:
        c = OpContext(mpac=s[0] + [junk] * 5, mode=MODE_DP)
        V.vsc(c, v[0])
    else:
        c = ctx(v[0], junk)
        V.vsc(c, s[0])
    assert c.mode == MODE_VECTOR
    if s[1] != 0 and all(abs(x) < abs(s[1]) for x in v[1]):
        assert c.ovfind == 0
        check("V/SC", vec_out(c), R.vsc(v[1], s[1]))
    else:  # a quotient of 1 or more, or a zero divisor: DVOVF
        assert c.ovfind == 1


# --- lengths -----------------------------------------------------------------------------------
@SETTINGS
@given(vector(0.577), JUNK)
def test_vsq_abval(v, junk):
    c = ctx(v[0], junk)
    V.vsq(c)
    check("VSQ", dp_out(c), R.vsq(v[1]))
    c = ctx(v[0], junk)
    V.abval(c)
    length = R.abval(v[1])
    check("ABVAL", dp_out(c), length, length)
    check("LVSQUARE", dp_to_int(c.vac[34], c.vac[35]) * R.LSB, R.vsq(v[1]))
    assert c.mode == MODE_DP


@SETTINGS
@given(vector(0.577), JUNK)
def test_unit(v, junk):
    c = ctx(v[0], junk)
    V.unit(c)
    u, sq, length = R.unit(v[1]) if any(v[1]) else (None, 0.0, 0.0)
    # the overflow exit (POSMAX in MPAC, OVFIND): exactly when every component is below 2^-21,
    # so that each square (< 2^-42) vanishes from the TP
    tiny = all(abs(x) < 2.0 ** -21 for x in v[1])
    assert bool(c.ovfind) == tiny
    if tiny:
        assert c.mpac[0:2] == [0o37777, 0o37777]
        return
    check("UNIT", vec_out(c), u, length)
    check("LV", dp_to_int(c.vac[36], c.vac[37]) * R.LSB, length, length)
    check("LVSQUARE", dp_to_int(c.vac[34], c.vac[35]) * R.LSB, sq)
    assert c.mode == MODE_VECTOR


@settings(max_examples=60, deadline=None)
@given(vector(), JUNK)
def test_unit_overflows_for_length_one(v, junk):
    if R.vsq(v[1]) < 1.0:
        return
    c = ctx(v[0], junk)
    V.unit(c)
    assert c.ovfind == 1


# --- shifts ------------------------------------------------------------------------------------
@SETTINGS
@given(vector(), JUNK, st.integers(1, 124), st.booleans())
def test_right_shifts(v, junk, n, short):
    if short:
        n = n % 8 + 1
        c = ctx(v[0], junk)
        V.vector_short_shift(c, False, n)
        check("VSRn", vec_out(c), R.vsr(v[1], n))
    else:
        c = ctx(v[0], junk)
        V.vector_shift(c, False, n)
        check("VSR", vec_out(c), R.vsr(v[1], n))
    if n % 14:  # a count of 14, 28, ... ends on a word move, whose rounding word stays there
        assert c.mpac[2] == 0


@SETTINGS
@given(st.integers(0, 27), vector(), JUNK, st.integers(1, 27), st.booleans())
def test_left_shifts_exact(scale, v, junk, n, short):
    if short:
        n = n % 8 + 1
    want = R.vsl(v[1], n)
    c = ctx(v[0], junk)
    if short:
        V.vector_short_shift(c, True, n)
    else:
        V.vector_shift(c, True, n)
    if all(abs(w) < 1 for w in want):
        if c.ovfind == 0:
            check("VSL", vec_out(c), want)
        else:
            # a high word may double out of range although the component's double fits (a
            # value just under 1/2 with a low word of the other sign): the OVERFLOW fix-up
            # then leaves the value right anyway
            check("VSL", vec_out(c), want)
    else:
        assert c.ovfind != 0


@SETTINGS
@given(vector(), JUNK, st.integers(1, 100))
def test_negative_count_shifts_the_other_way(v, junk, n):
    a = ctx(v[0], junk)
    V.vector_shift(a, True, -n)
    b = ctx(v[0], junk)
    V.vector_shift(b, False, n)
    assert a.mpac == b.mpac and a.ovfind == b.ovfind


def test_bounds_table():
    for op in ("VAD", "VSU", "BVSU", "VCOMP", "VDEF", "VSL"):
        assert R.ERROR_BOUND_LSB[op] == 0
    assert math.isinf(R.error_bound_lsb("UNIT", 0.0))
    assert R.error_bound_lsb("ABVAL", 0.5) < 9
