"""The native vector ops against the flight interpreter (Luminary099 on our emulator).

``data/oracle_vector.json.gz`` is recorded by ``tools/record_oracle_vector.py``: for every case
the native op must leave the same seven MPAC words, MODE, OVFIND, LVSQUARE/LV (VAC 34-37) and
push-down pointer, and charge exactly the recorded cost (the run's MCTs less the emulator's
counter cycles and the 58 MCT of ``TC INTPRET``, dispatcher tail and ``EXIT``).  Cost is exact
on every path, the data-dependent ones included.

The hand-worked cases at the end derive their words from the word formats (REF §1: a DP is
hi*2^-14 + lo*2^-28; REF §3 MP's signed zeros) and the op definitions (REF §7).
"""

from __future__ import annotations

import gzip
import json
from collections import defaultdict
from pathlib import Path

import pytest

from agc.interp import vector as V
from agc.interp.context import MODE_DP, MODE_VECTOR, OpContext

DATA = Path(__file__).parent / "data" / "oracle_vector.json.gz"
_CASES = json.loads(gzip.decompress(DATA.read_bytes()))["cases"]
BY_OP = defaultdict(list)
for _c in _CASES:
    BY_OP[_c["op"]].append(_c)


def _context(case):
    vac = [0] * 43
    for k, w in (case.get("vac") or {}).items():
        vac[int(k)] = w
    return OpContext(mpac=case["mpac"], mode=case["mode"], ovfind=case["ovfind"], vac=vac,
                     pushloc=case.get("pushloc", 0))


def _run(case):
    c = _context(case)
    op = case["op"]
    if case.get("n") is not None:
        V.vector_shift(c, op == "VSL", case["n"])
    elif case["x"] is not None:
        V.OPS[op](c, case["x"])
    else:
        V.OPS[op](c)
    return c


def _diff(case, c):
    d = []
    if c.mpac != case["out_mpac"]:
        d.append("mpac " + " ".join(f"{a:05o}/{b:05o}" for a, b in zip(c.mpac, case["out_mpac"])))
    if c.mode != case["out_mode"]:
        d.append(f"mode {c.mode:o} != {case['out_mode']:o}")
    if c.ovfind != case["out_ovfind"]:
        d.append(f"ovfind {c.ovfind:o} != {case['out_ovfind']:o}")
    if c.vac[34:38] != case["out_vac"]:
        d.append(f"LVSQUARE/LV {[oct(w) for w in c.vac[34:38]]} != "
                 f"{[oct(w) for w in case['out_vac']]}")
    if c.pushloc != case["out_pushloc"]:
        d.append(f"pushloc {c.pushloc} != {case['out_pushloc']}")
    if c.cost != case["cost"]:
        d.append(f"cost {c.cost} != {case['cost']}")
    if c.alarms:
        d.append(f"alarms {c.alarms}")
    return d


def test_recording_is_complete():
    assert all(c["end"] == "DONE" for c in _CASES)
    for op in ("VAD", "VSU", "BVSU", "DOT", "VXV", "VPROJ", "VXSC", "V/SC", "MXV", "VXM", "UNIT",
               "ABVAL", "VSQ", "VCOMP", "VDEF", "VSL", "VSR"):
        assert len(BY_OP[op]) >= 200, op
    for n in range(1, 9):
        assert len(BY_OP[f"VSL{n}"]) >= 30 and len(BY_OP[f"VSR{n}"]) >= 30
    # both operand kinds of VXSC and V/SC, every general shift count
    for op in ("VXSC", "V/SC"):
        assert {c["mode"] == MODE_VECTOR for c in BY_OP[op]} == {True, False}
    for op in ("VSL", "VSR"):
        assert {c["n"] for c in BY_OP[op]} >= set(range(-127, 125))


@pytest.mark.parametrize("op", sorted(BY_OP))
def test_bit_and_cost_exact(op):
    bad = []
    for case in BY_OP[op]:
        c = _run(case)
        d = _diff(case, c)
        if d:
            bad.append(f"mpac={[oct(w) for w in case['mpac']]} x={case['x']} n={case.get('n')}: "
                       + "; ".join(d))
    assert not bad, f"{len(bad)} of {len(BY_OP[op])} {op} cases differ:\n" + "\n".join(bad[:8])


def test_paths_covered():
    """The recording reaches the data-dependent paths (checked on the flight results)."""
    ov = defaultdict(int)
    for case in _CASES:
        if case["out_ovfind"] != case["ovfind"]:
            ov[case["op"]] += 1
    # (VXSC cannot overflow: its products are below 1 - 2^-13 in magnitude)
    for op in ("VAD", "VSU", "BVSU", "DOT", "VXV", "V/SC", "MXV", "VXM", "UNIT", "VSQ", "VSL",
               "VSL1", "VPROJ"):
        assert ov[op] > 0, op
    units = BY_OP["UNIT"]
    assert any(c["out_mpac"][0] == 0o37777 and c["out_ovfind"] == 1 for c in units)  # DVOVF
    assert len({c["cost"] for c in units}) > 50


# --- hand-worked cases ------------------------------------------------------------------------
def _ctx(mpac, mode=MODE_VECTOR):
    return OpContext(mpac=mpac, mode=mode)


def test_vxv_xhat_quarter_cross_yhat_quarter():
    # (1/4, 0, 0) x (0, 1/4, 0) = (0, 0, 1/16): 1/16 = 2^-4 is high word 2^10 = 02000 (REF §1).
    # VXV forms -M2 and -M3 by complementing (REF §7), so its zero components carry -0s: MP of
    # a zero and a nonzero word of opposite signs gives (-0, -0) (REF §3).  x = M2*X3 + (-M3)*X2
    # = (+0)(+0) + (-0,-0)(1/4) = (-0, -0); y = M3*X1 + (-M1)*X3 = (+0)(+0) + (-1/4)(+0, +0),
    # where MP(X3 word +0, -1/4) in the cross term gives a -0 low word: (+0, -0).  MPAC+2 is the
    # third word of M2*X3: +0.
    c = _ctx([0o10000, 0, 0o12345, 0, 0, 0, 0])
    V.vxv(c, [0, 0, 0o10000, 0, 0, 0])
    assert c.mpac == [0o77777, 0o77777, 0, 0, 0o77777, 0o2000, 0]
    assert c.mode == MODE_VECTOR and c.ovfind == 0
    assert c.cost == 422  # interpreter_timing.md: VXV to dispatcher 422 without overflow


def test_unit_of_quarter_x():
    # UNIT (1/4, 0, 0) = V/(2|V|) = (1/2, 0, 0): high word 2^13 = 020000.  LVSQUARE = 1/16
    # (02000), LV = 1/4 (010000) (REF §7 "UNIT: half-unit vector ... stores |V|^2 and |V|").
    c = _ctx([0o10000, 0, 0, 0, 0, 0, 0])
    V.unit(c)
    assert c.mpac == [0o20000, 0, 0, 0, 0, 0, 0]
    assert c.vac[34:38] == [0o2000, 0, 0o10000, 0]
    assert c.ovfind == 0 and c.mode == MODE_VECTOR


def test_unit_zero_vector_overflows():
    # A zero vector has no direction: DVOVF, +POSMAX in MPAC,+1 and OVFIND = 1 (REF §7).
    c = _ctx([0] * 7)
    V.unit(c)
    assert c.mpac[0:2] == [0o37777, 0o37777] and c.ovfind == 1
    assert c.vac[34:38] == [0, 0, 0, 0]


def test_mxv_by_half_identity():
    # M = I/2 (diagonal high words 020000 = 1/2): M V = V/2, exact here since every component's
    # words are even or the odd low bit of the high word moves into the low word:
    # (024000, 2)/2 = (012000, 1); (010000, 6)/2 = (04000, 3); (030000, 010)/2 = (014000, 4).
    mat = [0] * 18
    mat[0] = mat[8] = mat[16] = 0o20000
    c = _ctx([0o24000, 2, 0o55555, 0o10000, 6, 0o30000, 0o10])
    V.mxv(c, mat)
    assert c.mpac == [0o12000, 1, 0, 0o4000, 3, 0o14000, 4]
    assert c.cost == 760  # interpreter_timing.md: MXV 760 (no overflow)


def test_dot_of_halves():
    # (1/2, 0, 0) . (1/2, 0, 0) = 1/4 = 010000 (TP, MODE DP).  DOTSUB leaves MPAC+3,+4 = +0 and
    # the X+Y partial sum's high word (1/4) in MPAC+5.
    c = _ctx([0o20000, 0, 0, 0, 0, 0, 0])
    V.dot(c, [0o20000, 0, 0, 0, 0, 0])
    assert c.mpac == [0o10000, 0, 0, 0, 0, 0o10000, 0]
    assert c.mode == MODE_DP and c.cost == 256


def test_vad_repairs_sign_disagreement():
    # (1/2, -2^-28) + (1/2, 0): the high words overflow (1/2 + 1/2 = 1) but the value
    # 1 - 2^-28 fits: the OVERFLOW fix-up gives (037777, 037777) and no OVFIND.
    c = _ctx([0o20000, 0o77776, 0, 0, 0, 0, 0])
    V.vad(c, [0o20000, 0, 0, 0, 0, 0])
    assert c.mpac[0:2] == [0o37777, 0o37777] and c.ovfind == 0


def test_vsc_quarter_by_half():
    # (1/4, -1/8, 0) / (1/2) = (1/2, -1/4, 0): -1/4 is 067777 high, -0 low (the sign of the
    # quotient is attached by complementing both words).
    c = _ctx([0o10000, 0, 0, 0o67777, 0o77777, 0, 0])
    V.vsc(c, [0o20000, 0])
    assert c.mpac[0:2] == [0o20000, 0]
    assert c.mpac[3:5] == [0o57777, 0o77777]
    assert c.ovfind == 0


def test_vdef_pops_y_then_z():
    # VDEF: MPAC is X; the last DP pushed (at PUSHLOC-2) is Y, the one before Z; PUSHLOC -= 4.
    vac = [0] * 43
    vac[6:10] = [0o3000, 3, 0o2000, 2]  # Z pushed first, then Y
    c = OpContext(mpac=[0o1000, 1, 0, 0, 0, 0, 0], mode=MODE_DP, vac=vac, pushloc=10)
    V.vdef(c)
    assert c.mpac == [0o1000, 1, 0, 0o2000, 2, 0o3000, 3]
    assert c.pushloc == 6 and c.mode == MODE_VECTOR and c.cost == 44


def test_shift_counts():
    c = _ctx([0o10000, 0o10000, 7, 1, 0, 0o77776, 0o77777])
    V.vector_short_shift(c, False, 1)  # VSR1 rounds: (1, 0)/2 = (0, 020000), -1/2 rounds away
    assert c.mpac == [0o4000, 0o4000, 0, 0, 0o20000, 0o77777, 0o57777]
    c = _ctx([1, 2, 7, 3, 4, 5, 6])
    V.vector_shift(c, True, 0)  # a zero count does nothing: 58 MCT
    assert c.mpac == [1, 2, 7, 3, 4, 5, 6] and c.cost == 58
    with pytest.raises(ValueError):
        V.vector_short_shift(c, True, 9)
