"""A program written in interpretive source, assembled into the project rope with our assembler
and run there as a job: its vector and matrix results against values worked by hand (REF §7:
VXV right-handed, MXV = M V, DOT, UNIT = V/(2|V|) with LVSQUARE and LV, ABVAL = |V|), its words
against Luminary099's interpreter running the same source, and its MCT cost against the flight
interpreter's (counter cycles and interrupt time excluded on both sides)."""

import gzip
import json
from pathlib import Path

from agc.interp.cells import LV, LVSQUARE
from agc.word import to_int

from sched.rope import build, restart_table  # (tests/ is on sys.path: tests/sched is a package)
from .program import CELLS, LINES, SYMBOLS

DATA = Path(__file__).resolve().parent / "data" / "oracle_program.json.gz"
LSB = 2.0 ** -28


def _program_rope():
    erasable = "".join(f"\t\tSETLOC\t{a:o}\n{n}\t\tERASE\n" for n, a in SYMBOLS.items())
    job = "IJOB\t\tTC\tINTPRET\n" + "".join(f"\t\t{ln}\n" for ln in LINES) + \
        "\t\tEXIT\n\t\tTC\tNEWPHASE\n\t\tOCT\t1000\n\t\tTC\tENDOFJOB\n"
    src = restart_table("2, 20000, IJOB") + erasable + "\t\tSETLOC\t5100\n" + job
    lgc = build(src, groups={1: 1})
    for addr, words in CELLS.items():
        for i, w in enumerate(words):
            lgc.machine.mem[addr + i] = w
    return lgc


def _dp(lgc, name, i=0):
    return (to_int(lgc.read(name, i)) * 16384 + to_int(lgc.read(name, i + 1))) * LSB


def _vec(lgc, name):
    return [_dp(lgc, name, 2 * k) for k in range(3)]


def test_program_results_match_hand_worked_values():
    lgc = _program_rope()
    lgc.run(seconds=1.0)
    assert lgc.read("FAILREG") == 0
    # VA x VB = (1/8 (-1/4) - 1/2 1/4, 1/2 1/2 - 1/4 (-1/4), 1/4 1/4 - 1/8 1/2)
    assert _vec(lgc, "VC") == [-5 / 32, 5 / 16, 0.0]
    # diag(1/2, 1/4, -1/2) (1/4, 1/8, 1/2)
    assert _vec(lgc, "VM") == [1 / 8, 1 / 32, -1 / 4]
    assert _dp(lgc, "DOTAB") == 1 / 8 + 1 / 32 - 1 / 8
    # |VU| = sqrt(9 + 16)/16 = 5/16: a half-unit vector (3/10, 4/10, 0), within UNIT's bound
    vun = _vec(lgc, "VUN")
    for got, want in zip(vun, [0.3, 0.4, 0.0]):
        assert abs(got - want) <= 10 * LSB
    assert abs(_dp(lgc, "ABU") - 5 / 16) <= 8 * LSB


def test_program_words_and_cost_match_the_flight_interpreter():
    with gzip.open(DATA, "rt") as f:
        rec = json.load(f)
    assert rec["lines"] == LINES
    want = rec["result"]
    lgc = _program_rope()
    lgc.run(seconds=1.0)
    for name in ("VC", "VM", "DOTAB", "VUN", "ABU"):
        n = len(want[name])
        assert [lgc.read(name, i) for i in range(n)] == want[name], name
    # the VAC cells UNIT leaves (LVSQUARE 34D, LV 36D), read through FIXLOC of the ended job
    fixloc = 0o401
    m = lgc.machine.mem
    assert [int(m[fixloc + LVSQUARE + i]) for i in range(4)] == want["vac"][LVSQUARE:LV + 2]
    # the interpretive stretch's MCTs, less the timers' counter cycles and interrupt time
    ip = lgc.os.interp
    (m0, c0, i0), (m1, c1, i1) = ip.entered_at, ip.exited_at
    native = (m1 - m0) - (c1 - c0) - (i1 - i0)
    assert native == want["mct"] - want["ctr"]
