"""Nouns from the rope's noun table (agc/sched/nouns.py): components named by typed symbols,
their scale and unit from the @TYPE annotations (REF §9: decimal input -> fraction -> the
noun's scale)."""

import math

import pytest

from agc.asm.symbols import Symbol, TypeInfo
from agc.devices.dsky import Dsky
from agc.sched.nouns import Component, NounError, display, load, load_table
from agc.system import LGC


def test_the_project_ropes_nouns_display_and_load_by_their_types():
    lgc = LGC.system()
    lgc.load_pad("erasable_loads/system_demo.toml")   # RN = (.25, .125, -.0625) @VEC 1 B-1
    dsky = Dsky(lgc)
    lgc.run(seconds=1.0)
    dsky.key_sequence("V06N69E")
    lgc.run(seconds=1.5)
    d = dsky.poll()
    assert (d.r1, d.r2, d.r3) == ("+25000", "+12500", "-06250")
    dsky.key_sequence("V25N69E+12500E-06250E+50000E")
    lgc.run(seconds=1.5)
    # .125 at B-1 is 0.0625 of the word's range: 02000; -.0625 -> -01000 (both words negative)
    assert [lgc.read("RN", i) for i in range(6)] == [0o2000, 0, 0o76777, 0o77777, 0o10000, 0]


def _comp(unit, fmt, kind="DP", scale=0, index=None):
    return Component("X", 0, TypeInfo(kind, unit, scale), index, fmt)


def test_unit_formats_convert_from_the_declared_unit():
    mem = [0] * 8
    c = _comp("m", "ft", scale=-24)              # 3048 m at B-24 -> 10000 ft
    c.write(mem, 3048.0)
    assert display(c, mem) == ["+", "1", "0", "0", "0", "0"]
    v = _comp("m/cs", "fps", scale=-7)           # 0.3048 m/cs = 100 ft/s -> 0100.0
    v.write(mem, 0.3048)
    assert display(v, mem) == list("+01000")
    n = _comp("m", "nmi", scale=-29)             # 185200 m = 100.0 n.mi.
    n.write(mem, 185200.0)
    assert display(n, mem) == list("+01000")
    assert math.isclose(n.read(mem)[0], 185200.0, rel_tol=1e-7)
    mem = [0] * 8
    a = _comp("rev", "deg")                      # 1/8 revolution = 45.00 degrees
    a.write(mem, 0.125)
    assert display(a, mem) == list("+04500")
    assert load(a, mem, "09000", "+") and abs(a.read(mem)[0] - 0.25) < 1e-8


def test_bad_noun_tables_name_the_noun(tmp_path):
    syms = {"CYCLES": Symbol("CYCLES", 0o2000, "E", "f", 1, 1, TypeInfo("SP", "1", 14)),
            "K": Symbol("K", 0o4000, "F", "f", 1, 1)}
    for text, msg in (('[68]\ncomponents = ["NOPE"]\nformats = ["whole"]\n', "NOPE"),
                      ('[68]\ncomponents = ["K"]\nformats = ["whole"]\n', "K is not"),
                      ('[68]\ncomponents = ["CYCLES"]\nformats = ["furlongs"]\n', "furlongs"),
                      ('[68]\ncomponents = ["CYCLES"]\nformats = ["ft"]\n', "typed unit"),
                      ('[100]\ncomponents = ["CYCLES"]\nformats = ["whole"]\n', "1-99"),
                      ('[68\n', "not TOML")):
        p = tmp_path / "n.toml"
        p.write_text(text)
        with pytest.raises(NounError, match=msg):
            load_table(p, syms)
