"""agc.interp.trig against Luminary099's interpreter (recorded by tools/record_oracle_trig.py).

Every recorded case must match bit for bit: MPAC (7 words), MODE, OVFIND, the alarm codes
(FAILREG) or the abort code, and the cost: the recording's MCT minus 58 (TC INTPRET 26,
dispatcher tail 20, EXIT 12; interpreter_timing.md) minus the counter cycles the timers
stole during the run.  No tolerance: every path is cost-exact.
"""

from __future__ import annotations

import gzip
import json
from fractions import Fraction
from pathlib import Path

import pytest

from agc.interp import trig
from agc.interp.context import MODE_DP, MODE_TP, InterpAbort, OpContext
from agc.word import dp_from_float, dp_value, tp_value

DATA = Path(__file__).parent / "data" / "oracle_trig.json.gz"
OVERHEAD = 58


def _load():
    with gzip.open(DATA, "rt") as f:
        return json.load(f)["cases"]


CASES = _load()


def _run(case):
    c = OpContext(mpac=case["mpac_in"], mode=case["mode_in"], ovfind=case["ovfind_in"])
    try:
        trig.OPS[case["op"]](c)
    except InterpAbort as e:
        return c, e.code
    return c, None


def test_recording_covers_every_op():
    ops = {}
    for case in CASES:
        ops[case["op"]] = ops.get(case["op"], 0) + 1
    assert set(ops) == set(trig.OPS)
    assert min(ops.values()) >= 300
    ends = {(c["op"], c["end"]) for c in CASES}
    assert ("SQRT", "ABORT") in ends
    assert any(c["failreg"][0] == 0o1301 for c in CASES if c["op"] == "ASIN")
    assert any(c["failreg"][0] == 0o1301 for c in CASES if c["op"] == "ACOS")


@pytest.mark.parametrize("op", sorted(trig.OPS))
def test_bit_and_cost_exact(op):
    bad = []
    for case in CASES:
        if case["op"] != op:
            continue
        c, aborted = _run(case)
        tag = f"{op} {[oct(w) for w in case['mpac_in'][:3]]} mode {case['mode_in']}"
        if case["end"] != "DONE":
            # the abort (POODOO 1302) ends the job; MPAC is as the abort found it
            if aborted != case["failreg"][0] or c.mpac != case["mpac"]:
                bad.append(f"{tag}: abort {aborted} vs {case['end']} {case['failreg']}")
            continue
        want_alarms = [w for w in case["failreg"] if w]
        got = (c.mpac, c.mode, c.ovfind, c.alarms, aborted)
        want = (case["mpac"], case["mode"], case["ovfind"], want_alarms, None)
        if got != want:
            bad.append(f"{tag}: {[oct(w) for w in c.mpac[:3]]} vs "
                       f"{[oct(w) for w in case['mpac'][:3]]} ({got[1:]} vs {want[1:]})")
        cost = case["mct"] - OVERHEAD - case["stolen"]
        if c.cost != cost:
            bad.append(f"{tag}: cost {c.cost} vs {cost}")
    assert not bad, f"{len(bad)} mismatches:\n" + "\n".join(bad[:20])


# --- hand-worked cases (REF §7 scalings), independent of the recording --------------------
def _ctx(hi, lo, m2=0, mode=MODE_DP):
    return OpContext(mpac=[hi, lo, m2, 0, 0, 0, 0], mode=mode)


def test_sqrt_exact_squares():
    # REF §7: SQRT takes the root of the fraction: sqrt(1/4) = 1/2, sqrt(1/16) = 1/4
    c = _ctx(0o10000, 0)
    trig.sqrt(c)
    assert abs(dp_value(*c.mpac[:2]) - Fraction(1, 2)) <= Fraction(2, 1 << 28)
    c = _ctx(0o2000, 0)
    trig.sqrt(c)
    assert abs(dp_value(*c.mpac[:2]) - Fraction(1, 4)) <= Fraction(2, 1 << 28)
    c = _ctx(0, 0)
    trig.sqrt(c)
    assert c.mpac[:3] == [0, 0, 0]


def test_sqrt_negative():
    # high word -0 or -1: answer 0; more negative: abort 1302 (REF §7)
    c = _ctx(0o77776, 0o00005)
    trig.sqrt(c)
    assert c.mpac[:2] == [0, 0] and not c.alarms
    with pytest.raises(InterpAbort) as e:
        trig.sqrt(_ctx(0o77775, 0))
    assert e.value.code == 0o1302


def test_sin_cos_quarter_turn():
    # SIN(1/4 rev) = 1/2 sin(pi/2) = 1/2; COS(0) = 1/2; SIN(0) = 0 (REF §7)
    c = _ctx(0o10000, 0)
    trig.sin(c)
    assert abs(tp_value(*c.mpac[:3]) - Fraction(1, 2)) < Fraction(1, 1 << 24)
    c = _ctx(0, 0)
    trig.cos(c)
    assert abs(tp_value(*c.mpac[:3]) - Fraction(1, 2)) < Fraction(1, 1 << 24)
    c = _ctx(0, 0)
    trig.sin(c)
    assert tp_value(*c.mpac[:3]) == 0
    # 1/12 revolution: sin(30 deg)/2 = 1/4
    c = _ctx(*dp_from_float(1 / 12))
    trig.sin(c)
    assert abs(tp_value(*c.mpac[:3]) - Fraction(1, 4)) < Fraction(1, 1 << 24)


def test_asin_acos_values():
    # ASIN(1/4) = asin(1/2)/2pi = 1/12; ACOS(0) = 1/4; ASIN(1/2) = 1/4 (REF §7)
    c = _ctx(0o10000, 0)
    trig.asin(c)
    assert abs(dp_value(*c.mpac[:2]) - Fraction(1, 12)) < Fraction(1, 1 << 24)
    c = _ctx(0, 0)
    trig.acos(c)
    assert c.mpac[:2] == [0o10000, 0]
    c = _ctx(0o20000, 0)
    trig.asin(c)
    assert dp_value(*c.mpac[:2]) == Fraction(1, 4) and not c.alarms
    c = _ctx(*dp_from_float(-0.25))
    trig.acos(c)   # acos(-1/2)/2pi = 1/3
    assert abs(dp_value(*c.mpac[:2]) - Fraction(1, 3)) < Fraction(1, 1 << 24)


def test_arc_alarm_clamps():
    # |2x| > 1: alarm 1301, the result of |2x| = 1 (REF §7)
    c = _ctx(0o30000, 0)
    trig.asin(c)
    assert c.alarms == [0o1301] and dp_value(*c.mpac[:2]) == Fraction(1, 4)
    c = _ctx(0o50000, 0)   # -0.75
    trig.acos(c)
    assert c.alarms == [0o1301] and dp_value(*c.mpac[:2]) == Fraction(1, 2)


def test_mode_and_tail_untouched():
    c = OpContext(mpac=[0o12345, 0o1234, 0o777, 1, 2, 3, 4], mode=MODE_TP, ovfind=1)
    trig.sin(c)
    assert c.mode == MODE_TP and c.ovfind == 1 and c.mpac[3:] == [1, 2, 3, 4]


def test_constants_match_the_decimal_values():
    # the rope's 2DEC words (read from the assembled Luminary099) are these roundings
    assert trig.SIN_COEFFS[0] == (0o14441, 0o37325)
    assert trig.ACOS_COEFFS[7] == (0o76654, 0o42244)
    assert trig.SQRT_SEEDS == {"hi": (0o22650, 0o06552), "lo": (0o32506, 0o04604)}
