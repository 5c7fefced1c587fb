"""agc.interp.trig against the float reference (agc.reference.interp_trig): across each op's
argument range the DP result (MPAC, MPAC+1) is within the flight algorithm's measured error
(ERROR_BOUND_LSB, in units of 2^-28) of the exactly scaled function (REF §7)."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from agc.interp import trig
from agc.interp.context import MODE_DP, MODE_TP, OpContext
from agc.reference import interp_trig as R
from agc.word import dp_to_int, tp_to_int

LSB = 2.0 ** -28
word = st.integers(0, 0o77777)
SETTINGS = settings(max_examples=400, deadline=None)


def _dp_result(c):
    return dp_to_int(c.mpac[0], c.mpac[1]) * LSB


def _check(op, mpac, mode, x):
    c = OpContext(mpac=mpac, mode=mode)
    trig.OPS[op](c)
    ref = float(R.REFERENCE[op](x))
    err = abs(_dp_result(c) - ref) / LSB
    assert err <= R.ERROR_BOUND_LSB[op], f"{op}({x!r}) error {err:.2f} LSB"
    assert c.mode == mode and c.mpac[3:] == mpac[3:]
    return c


@SETTINGS
@given(word, word)
def test_sqrt_dp(hi, lo):
    x = dp_to_int(hi, lo) * LSB
    if x < 0:
        return
    _check("SQRT", [hi, lo, 0, 0, 0, 0, 0], MODE_DP, x)


@SETTINGS
@given(st.integers(1, (1 << 42) - 1))
def test_sqrt_tp(n):
    w = [(n >> 28) & 0o37777, (n >> 14) & 0o37777, n & 0o37777]
    _check("SQRT", w + [0, 0, 0, 0], MODE_TP, tp_to_int(*w) * 2.0 ** -42)


@SETTINGS
@given(st.sampled_from(["SIN", "COS"]), word, word)
def test_sin_cos(op, hi, lo):
    _check(op, [hi, lo, 0, 0, 0, 0, 0], MODE_DP, dp_to_int(hi, lo) * LSB)


@SETTINGS
@given(st.sampled_from(["SIN", "COS"]), st.integers(-8, 8), st.integers(-(1 << 16), 1 << 16))
def test_sin_cos_near_eighths(op, k, d):
    n = k * (1 << 25) + d
    if abs(n) >= 1 << 28:
        return
    m = abs(n)
    w = [m >> 14, m & 0o37777]
    if n < 0:
        w = [~v & 0o77777 for v in w]
    _check(op, w + [0, 0, 0, 0, 0], MODE_DP, n * LSB)


half_word = st.one_of(st.integers(0, 0o20000), st.integers(0o57777, 0o77777))


@SETTINGS
@given(st.sampled_from(["ASIN", "ACOS"]), half_word, word)
def test_asin_acos(op, hi, lo):
    x = dp_to_int(hi, lo) * LSB
    if abs(x) > 0.5:
        return
    c = _check(op, [hi, lo, 0, 0, 0, 0, 0], MODE_DP, x)
    assert not c.alarms


@SETTINGS
@given(st.sampled_from(["ASIN", "ACOS"]), word, word)
def test_asin_acos_alarm_domain(op, hi, lo):
    # alarm 1301 exactly when the high word exceeds 1/2 by more than one LSB; the result is
    # then the |2x| = 1 value, 0 or 1/2 (ACOS), +-1/4 (ASIN)
    c = OpContext(mpac=[hi, lo, 0, 0, 0, 0, 0])
    trig.OPS[op](c)
    mag = hi if not hi & 0o40000 else ~hi & 0o77777
    if mag == 0:
        expect_alarm = False      # the sign then comes from the low word; |x| < 1/2
    else:
        expect_alarm = mag >= 0o20002
    assert (c.alarms == [0o1301]) == expect_alarm
    if expect_alarm:
        neg = bool(hi & 0o40000)
        want = {("ACOS", False): 0.0, ("ACOS", True): 0.5,
                ("ASIN", False): 0.25, ("ASIN", True): -0.25}[(op, neg)]
        assert _dp_result(c) == want


def test_bounds_table():
    assert set(R.ERROR_BOUND_LSB) == set(trig.OPS)
    for op, b in R.ERROR_BOUND_LSB.items():
        assert R.ERROR_TYPICAL_LSB[op] < R.ERROR_WORST_LSB[op] < b
