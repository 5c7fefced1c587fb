"""agc.interp.scalar against Luminary099's own interpreter (tests/interp/data/oracle_scalar.json.gz,
tools/record_oracle_scalar.py): every recorded case bit-identical in MPAC (7 words), MODE,
OVFIND (and NORM's stored word), and cost == recorded mct - 58 (26 TC INTPRET + 20 DANZIG
tail + 12 EXIT), exactly.  Then a few cases worked by hand from the reference."""

from __future__ import annotations

import gzip
import json
from functools import lru_cache
from pathlib import Path

import pytest

from agc.interp import scalar as S
from agc.interp.context import MODE_DP, MODE_TP, OpContext

DATA = Path(__file__).resolve().parent / "data" / "oracle_scalar.json.gz"
FRAME = 26 + 20 + 12          # TC INTPRET to the first op, DANZIG tail, EXIT
# An X1-indexed shift word (SL* X,1 ...) costs the dispatcher this much more than a direct
# count word; that part is the dispatcher's, not the op's (the op's own part is checked).
INDEXED_X1 = 20
GENERAL = {"SL": (True, False), "SLR": (True, True), "SR": (False, False), "SRR": (False, True)}


@lru_cache(maxsize=1)
def cases_by_op() -> dict[str, list[dict]]:
    with gzip.open(DATA, "rt") as f:
        cases = json.load(f)["cases"]
    out: dict[str, list[dict]] = {}
    for c in cases:
        out.setdefault(c["op"], []).append(c)
    return out


def run_case(case: dict):
    """(context after the op, NORM's word or None, the surcharge not the op's)."""
    op = case["op"]
    c = OpContext(case["mpac"], case["mode"], case["ovfind"])
    extra = 0
    word = None
    if "x" in case:
        S.OPS[op](c, case["x"])
    elif op == "NORM":
        word = S.norm(c)
    elif op in GENERAL:
        S.OPS[op](c, case["n"])
    elif op.endswith("*"):
        left, rounded = GENERAL[op[:-1]]
        n = case["n"] - case["x1"]          # the count word minus X1 (subtractive indexing)
        if n < 0:                           # negative count: the other way, |n| places
            S.general_shift(c, not left, rounded, -n, reversed_=True)
        else:
            S.general_shift(c, left, rounded, n)
        extra = INDEXED_X1
    else:
        S.OPS[op](c)
    return c, word, extra


def _ops():
    return sorted(cases_by_op())


@pytest.mark.parametrize("op", _ops())
def test_oracle(op):
    bad = []
    for case in cases_by_op()[op]:
        c, word, extra = run_case(case)
        want = case["out"]
        got = {"mpac": c.mpac, "mode": c.mode, "ovfind": c.ovfind, "cost": c.cost + extra}
        exp = {"mpac": want["mpac"], "mode": want["mode"], "ovfind": want["ovfind"],
               "cost": want["mct"] - FRAME}
        if word is not None:
            got["word"] = word
            exp["word"] = want["word"]
        if got != exp:
            bad.append((case, got, exp))
    if bad:
        case, got, exp = bad[0]
        pytest.fail(f"{len(bad)} of {len(cases_by_op()[op])} {op} cases differ; first: "
                    f"in mpac={[oct(w) for w in case['mpac']]} mode={case['mode']} "
                    f"x={[oct(w) for w in case.get('x', [])]} n={case.get('n')}: "
                    f"got {got}, want {exp}")


def test_oracle_covers_every_op():
    ops = set(cases_by_op())
    want = {"DAD", "DSU", "BDSU", "TAD", "DMP", "DMPR", "DDV", "BDDV", "SIGN", "DSQ", "ROUND",
            "DCOMP", "ABS", "NORM", "SL", "SR", "SLR", "SRR", "SL*", "SR*", "SLR*", "SRR*"}
    want |= {f"S{d}{n}{r}" for n in range(1, 5) for d in "LR" for r in ("", "R")}
    assert want <= ops
    assert all(len(cases_by_op()[op]) >= 30 for op in want)


# --- worked by hand -----------------------------------------------------------------------
# REF = /work/shared/reference/agc_block2_reference.md.  §1: bit 14 = 1/2, so 0.5 = 020000,
# 0.25 = 010000, 0.75 = 030000; negative = complement; a DP is hi*2^-14 + lo*2^-28.
# Costs of data-independent ops are the "to dispatcher" column of interpreter_timing.md.
JUNK = [0o12345, 0o54321, 0o7070, 0o70707]          # MPAC+3..6: a scalar op never touches them


def ctx(mpac3, mode=MODE_DP):
    return OpContext(list(mpac3) + JUNK, mode)


def test_dmp_half_by_half():
    # REF §7 DMP: TP product, MODE unchanged.  0.5 x 0.5 = 0.25 exactly -> (010000, 0, 0).
    c = ctx([0o20000, 0, 0o11111])
    S.dmp(c, [0o20000, 0])
    assert c.mpac == [0o10000, 0, 0] + JUNK and c.mode == MODE_DP and c.ovfind == 0
    assert c.cost == 90


def test_dmp_negative_is_complemented_tp():
    # -0.5 x 0.5 = -0.25: all three words complemented (REF §1) -> (067777, 077777, 077777).
    c = ctx([0o57777, 0o77777, 0], MODE_TP)
    S.dmp(c, [0o20000, 0])
    assert c.mpac[:3] == [0o67777, 0o77777, 0o77777] and c.mode == MODE_TP


def test_ddv_quarter_by_half():
    # REF §7 DDV: MPAC / X.  0.25 / 0.5 = 0.5 -> (020000, 0), MPAC+2 = 0, no overflow.
    c = ctx([0o10000, 0, 0o4444])
    S.ddv(c, [0o20000, 0])
    assert c.mpac == [0o20000, 0, 0] + JUNK and c.ovfind == 0
    assert 73 <= c.cost <= 464                      # the DDV row of interpreter_timing.md


def test_bddv_quarter_by_half():
    # BDDV X: X / MPAC.  X = 0.25, MPAC = 0.5 -> 0.5.
    c = ctx([0o20000, 0, 0])
    S.bddv(c, [0o10000, 0])
    assert c.mpac[:3] == [0o20000, 0, 0] and c.ovfind == 0


def test_ddv_overflow_and_zero_divisor():
    # REF §7: divisor not exceeding the dividend, or zero -> ±POSMAX (37777, 37777), OVFIND set,
    # sign = product of the signs.
    c = ctx([0o20000, 0, 0])
    S.ddv(c, [0o10000, 0])                         # 0.5 / 0.25
    assert c.mpac[:2] == [0o37777, 0o37777] and c.ovfind == 1
    c = ctx([0o57777, 0o77777, 0])
    S.ddv(c, [0, 0])                                # -0.5 / 0
    assert c.mpac[:2] == [0o40000, 0o40000] and c.ovfind == 1


def test_dad_and_dsu():
    # 0.25 + 0.5 = 0.75.
    c = ctx([0o10000, 0, 0o333])
    S.dad(c, [0o20000, 0])
    assert c.mpac == [0o30000, 0, 0o333] + JUNK and c.cost == 50 and c.ovfind == 0
    # 0.25 - 0.5 = -0.25: the low words add +0 + -0 = -0 (REF §1), so (067777, 077777).
    c = ctx([0o10000, 0, 0])
    S.dsu(c, [0o20000, 0])
    assert c.mpac[:2] == [0o67777, 0o77777] and c.cost == 51


def test_dad_overflow_left_wrapped():
    # REF §7: on overflow OVFIND := 1 and the result is left wrapped: 0.75 + 0.5 = 1.25 -> 0.25.
    c = ctx([0o30000, 0, 0])
    S.dad(c, [0o20000, 0])
    assert c.mpac[:2] == [0o10000, 0] and c.ovfind == 1


def test_short_shifts():
    # SR1: 0.5 -> 0.25 (TP shift, MODE kept); SL1: 0.25 -> 0.5; SL1 of 0.75 overflows:
    # 1.5 wraps to 0.5 with OVFIND set.
    c = ctx([0o20000, 0, 0])
    S.short_shift(c, False, False, 1)
    assert c.mpac[:3] == [0o10000, 0, 0] and c.cost == 58
    c = ctx([0o10000, 0, 0])
    S.short_shift(c, True, False, 1)
    assert c.mpac[:3] == [0o20000, 0, 0] and c.cost == 47 and c.ovfind == 0
    c = ctx([0o30000, 0, 0])
    S.short_shift(c, True, False, 1)
    assert c.mpac[:3] == [0o20000, 0, 0] and c.ovfind == 1


def test_srr_rounds_half_up():
    # 2^-28 >> 1 = 2^-29, exactly half an LSB: rounded away from zero back to 2^-28, DP mode.
    c = ctx([0, 1, 0], MODE_TP)
    S.general_shift(c, False, True, 1)
    assert c.mpac[:3] == [0, 1, 0] and c.mode == MODE_DP


def test_general_shift_by_14_is_a_word_move():
    # SR 14D: (020000, 0, 0) -> (0, 020000, 0); cheaper than SR 13D (interpreter_timing.md).
    c = ctx([0o20000, 0, 0])
    S.general_shift(c, False, False, 14)
    c13 = ctx([0o20000, 0, 0])
    S.general_shift(c13, False, False, 13)
    assert c.mpac[:3] == [0, 0o20000, 0] and c13.mpac[:3] == [1, 0, 0]      # 2^-14
    assert c.cost < c13.cost


def test_round():
    # REF §7 DMPR/ROUND: add 1 LSB if |MPAC+2| >= 1/2, MODE DP.  (0, 037777, 020000) ->
    # MPAC+1 overflows to +0 and carries into MPAC: (1, 0, 0).
    c = ctx([0, 0o37777, 0o20000], MODE_TP)
    S.round_(c)
    assert c.mpac[:3] == [1, 0, 0] and c.mode == MODE_DP and c.ovfind == 0
    c = ctx([0, 5, 0o17777], MODE_TP)               # below one half: truncated
    S.round_(c)
    assert c.mpac[:3] == [0, 5, 0]


def test_dsq_half():
    c = ctx([0o20000, 0, 0o7777])
    S.dsq(c)
    assert c.mpac[:3] == [0o10000, 0, 0] and c.cost == 51


def test_norm():
    # REF §7 NORM X: shift until |MPAC| >= 1/2, store -(shift count).  2^-5 = 01000 needs 4.
    c = ctx([0o1000, 0, 0], MODE_TP)
    assert S.norm(c) == (~4) & 0o77777
    assert c.mpac[:3] == [0o20000, 0, 0]


def test_sign_abs_dcomp():
    # REF §7 SIGN X: negate MPAC if X negative (high word, or low if high ±0).
    c = ctx([0o10000, 0, 0])
    S.sign(c, [0o77777, 0o77776])                   # (-0, -1): negative
    assert c.mpac[:3] == [0o67777, 0o77777, 0o77777]
    c = ctx([0o10000, 0, 0])
    S.sign(c, [0, 1])
    assert c.mpac[:3] == [0o10000, 0, 0]
    c = ctx([0o67777, 0o77777, 0o77777])
    S.abs_(c)
    assert c.mpac[:3] == [0o10000, 0, 0]
    c = ctx([0o10000, 0, 0])
    S.dcomp(c)
    assert c.mpac[:3] == [0o67777, 0o77777, 0o77777] and c.cost == 31
