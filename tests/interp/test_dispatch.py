"""The native dispatcher against Luminary099's own interpreter (REF §7): loads, stores and store
codes, the push-down list, index, branch and switch ops, with their MCT costs.

The expected values were recorded by running the same snippets on the flight interpreter in
the emulator (tools/record_oracle_dispatch.py); here the snippets run on the native one."""

import pytest

from .oracle import load, replay

CASES = load("dispatch")


def _id(c):
    return " / ".join(c["lines"][:3])


@pytest.mark.parametrize("case", CASES, ids=[f"{i}:{_id(c)}" for i, c in enumerate(CASES)])
def test_native_matches_flight(case):
    want = case["result"]
    got = replay(case)
    diffs = {k: (want[k], got[k]) for k in want if want[k] != got.get(k)}
    assert not diffs


def test_recording_covers_the_control_ops():
    ops = " ".join(" ".join(c["lines"]) for c in CASES)
    for op in ("BZE", "BPL", "BMN", "BHIZ", "BOV", "BOVB", "RTB", "TIX", "CGOTO", "CCALL",
               "STCALL", "STADR", "SETPD", "PDDL", "PDVL", "PUSH", "SSP", "ITA", "XCHX", "BONCLR"):
        assert op in ops
    assert all(c["result"]["end"] == "DONE" for c in CASES)
