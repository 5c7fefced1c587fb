"""The native interpreter's costs against the published figures (interpreter_timing.md: the
Apollo 11 LM interpreter, hardware-corrected, standard context: the op alone in its word, a
direct E-bank operand, an op word next).  Data-independent rows only; each snippet also pays
TC INTPRET's 26 MCT and EXIT's 12."""

import pytest

from .oracle import native_harness

E = {0o1100: [0o10000, 1, 0o20000, 3, 0o30000, 5], 0o1106: [0o4000, 2, 0o1234, 0o4321, 7, 0o70]}
S = {"OPA": 0o1100, "OPB": 0o1106, "CNT": 0o1120}

# (snippet, MPAC, MODE, published MCT from dispatch to the next op's dispatch)
ROWS = [
    (["DLOAD", "OPA"], None, 0, 74),
    (["DLOAD", "40D"], None, 0, 65),           # work-area operand
    (["SLOAD", "OPA"], None, 0, 75),
    (["TLOAD", "OPA"], None, 0, 79),
    (["VLOAD", "OPA"], None, 0, 91),
    (["DLOAD*", "OPA,1"], None, 0, 91),        # X1-indexed E-bank: 90, hardware 91
    (["DMP", "OPB"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 110),
    (["DSQ"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 71),
    (["DCOMP"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 51),
    (["DAD", "OPB"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 70),
    (["DSU", "OPB"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 71),
    (["BDSU", "OPB"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 78),
    (["VXM", "OPA"], [0o4000, 0o100, 0, 0o2000, 0, 0o1000, 0], 0o77776, 781),
    (["VCOMP"], [0o4000, 0o100, 0, 0o2000, 0, 0o1000, 0], 0o77776, 60),
    (["SR1"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 78),
    (["SR3R"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 91),
    (["AXT,1", "5"], None, 0, 61),
    (["AXT,2", "5"], None, 0, 63),
    (["INCR,1", "5"], None, 0, 62),
    (["SSP", "OPA", "12345"], None, 0, 70),
    (["SETPD", "4D"], None, 0, 51),
    (["PUSH"], [0o4000, 0o100, 0, 0, 0, 0, 0], 0, 54),
    # a load followed by a store code: its "to dispatcher" figure + the store-code tail (17)
    (["DLOAD", "OPA", "STORE OPB"], None, 0, 54 + 17 + 66),
    (["VLOAD", "OPA", "STOVL OPB", "OPA"], None, 0, 71 + 17 + 152),
    (["CLEAR", "FLAG"], None, 0, 102),
    (["SET", "FLAG"], None, 0, 104),
]


@pytest.mark.parametrize("lines,mpac,mode,mct", ROWS, ids=[" ".join(r[0]) for r in ROWS])
def test_native_cost_equals_the_published_figure(lines, mpac, mode, mct):
    kw = dict(symbols=dict(S, FLAG="48D"), cells=E, mode=mode, native=True)
    if mpac is not None:
        kw["mpac"] = mpac
    if "OPA,1" in lines:
        kw["vac"] = {38: 0}
    r = native_harness().run(lines, **kw)
    assert r["end"] == "DONE"
    assert r["mct"] - r["ctr"] == 26 + mct + 12
