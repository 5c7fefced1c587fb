"""Record the dispatcher's oracle: loads, stores, push-down, index, branch and switch ops run on
Luminary099's own interpreter (tools/flight_oracle.py), written to
tests/interp/data/oracle_dispatch.json.gz.  Needs the Luminary099 source:

    python tools/record_oracle_dispatch.py /path/to/virtualagc/Luminary099
"""

from __future__ import annotations

import gzip
import json
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tools.flight_oracle import FlightInterpreter  # noqa: E402

OUT = Path(__file__).resolve().parents[1] / "tests/interp/data/oracle_dispatch.json.gz"

E = {0o1100: [0o10000, 1, 0o20000, 3, 0o30000, 5], 0o1106: [0o4000, 2, 0o77776, 0o1234, 7, 0o70000],
     0o1120: [3, 0o77775, 0, 0o40000]}
S = {"OPA": 0o1100, "OPB": 0o1106, "OPC": 0o3000, "CNT": 0o1120}
W = [0, 0o77777, 1, 0o77776, 0o37777, 0o40000, 0o12345, 0o65432]
TWO = ["@L1 DLOAD", "OPB"]  # a branch target after a fall-through DLOAD OPA


def cases(fi):
    rng = random.Random(1)
    c = []

    def add(lines, **kw):
        c.append({"lines": lines, **kw})

    def cells(extra=None):
        d = {k: list(v) for k, v in E.items()}
        d.update(extra or {})
        return d

    for op in ("DLOAD", "SLOAD", "TLOAD", "VLOAD"):
        add([op, "OPA"], symbols=S, cells=cells())
        add([op, "40D"], symbols=S, cells=cells(), vac={40: 0o1111, 41: 0o2222, 42: 3, 43: 4})
    add(["DLOAD GOTO", "KON", "FIN", "@KON OCT 12345", "OCT 54321", "@FIN DLOAD", "KON"],
        symbols=S)
    for a, b in (("VLOAD", "PUSH"), ("DLOAD", "PUSH"), ("TLOAD", "PUSH"),
                 ("VLOAD", "PDDL"), ("TLOAD", "PDDL"), ("DLOAD", "PDDL"), ("DLOAD", "PDVL"),
                 ("VLOAD", "PDVL"), ("TLOAD", "PDVL")):
        ops = [f"{a} {b}", "OPA"] + (["OPB"] if b != "PUSH" else [])
        add(ops, symbols=S, cells=cells(), pushloc=4, vac={i: 0o1000 + i for i in range(16)})
    add(["VLOAD", "OPA", "STORE OPC"], symbols=S, cells=cells(), read={"c": [0o3000, 6]})
    add(["TLOAD", "OPA", "STORE OPC"], symbols=S, cells=cells(), read={"c": [0o3000, 6]})
    add(["DLOAD", "OPA", "STODL OPC", "OPB"], symbols=S, cells=cells(), read={"c": [0o3000, 6]})
    add(["VLOAD", "OPA", "STOVL OPC", "OPB"], symbols=S, cells=cells(), read={"c": [0o3000, 6]})
    add(["DLOAD", "OPA", "STORE 4D"], symbols=S, cells=cells())
    add(["SETPD VLOAD", "4D", "OPA", "PUSH"], symbols=S, cells=cells())
    add(["DLOAD", "OPA", "STODL 4D", "4D"], symbols=S, cells=cells())
    add(["AXT,1 AXT,2", "3", "5", "DLOAD*", "OPA,1"], symbols=S, cells=cells())
    add(["AXT,2", "2", "DLOAD*", "OPB,2"], symbols=S, cells=cells())
    add(["AXT,1", "2", "VLOAD*", "42D,1"], symbols=S, cells=cells(), vac={i: 0o2000 + i for i in range(43)})
    add(["GOTO", "L1", "DLOAD", "OPA", "@L1 DLOAD", "OPB"], symbols=S, cells=cells())
    add(["CALL", "L1", "GOTO", "FIN", "@L1 DLOAD RVQ", "OPB", "@FIN DLOAD", "OPA"], symbols=S,
        cells=cells())
    for br in ("BZE", "BPL", "BMN", "BHIZ"):
        for _ in range(14):
            mp = [rng.choice(W) for _ in range(3)] + [0] * 4
            add([br, "L1", "DLOAD", "OPA"] + TWO, symbols=S, cells=cells(), mpac=mp, mode=1)
    for ov in (0, 1, 0o77776, 0o77777, 5):
        add(["BOV", "L1", "DLOAD", "OPA"] + TWO, symbols=S, cells=cells(), ovfind=ov)
        add(["BOVB", "L1", "DLOAD", "OPA", "@L1 TCF DANZIG"], symbols=S, cells=cells(), ovfind=ov)
    add(["RTB", "L1", "DLOAD GOTO", "OPA", "FIN", "@L1 CA ONE", "TCF DANZIG", "@FIN DLOAD",
         "OPB"], symbols=dict(S, ONE=0o1120), cells=cells())
    for ix in ("AXT,1", "AXT,2", "AXC,1", "AXC,2", "INCR,1", "INCR,2"):
        add([ix, "5", "DLOAD*", "OPB,1" if ix.endswith("1") else "OPB,2"], symbols=S, cells=cells(),
            vac={38: 2, 39: 0o77775})
    for ix in ("LXA", "LXC", "SXA", "XCHX", "XAD", "XSU"):
        for x in "12":
            add([f"{ix},{x}", "CNT"], symbols=S, cells=cells(), vac={38: 2, 39: 0o77775},
                read={"c": [0o1120, 1]})
            add([f"{ix},{x}", "40D"], symbols=S, cells=cells(), vac={38: 2, 39: 0o77775, 40: 7})
    for s1 in (0, 1, 2, 3, 5):
        for x in (0, 1, 2, 3, 6, 0o77776):
            add(["TIX,1", "L1", "DLOAD", "OPA"] + TWO, symbols=S, cells=cells(), vac={38: x, 40: s1})
            add(["TIX,2", "L1", "DLOAD", "OPA"] + TWO, symbols=S, cells=cells(), vac={39: x, 41: s1})
    add(["SSP", "CNT", "12345", "DLOAD", "CNT"], symbols=S, cells=cells(), read={"c": [0o1120, 1]})
    add(["SSP", "40D", "12345"], symbols=S, cells=cells())
    for k in (0, 1, 2):
        add(["CGOTO", "CNT", "TBL", "DLOAD GOTO", "OPA", "FIN", "@L1 DLOAD GOTO", "OPB", "FIN",
             "@L2 DLOAD GOTO", "OPA", "FIN", "@L3 SLOAD GOTO", "OPB", "FIN", "@TBL CADR L1",
             "CADR L2", "CADR L3", "@FIN DLOAD", "OPA"], symbols=S, cells=cells({0o1120: [k]}))
    for k in (0, 1):
        add(["CCALL", "CNT", "TBL", "DLOAD GOTO", "OPA", "FIN", "@L1 DLOAD RVQ", "OPB",
             "@L2 SLOAD RVQ", "OPA", "@TBL CADR L1", "CADR L2", "@FIN DLOAD", "OPA"], symbols=S,
            cells=cells({0o1120: [k]}))
    add(["DLOAD", "OPA", "STCALL OPC", "L1", "GOTO", "FIN", "@L1 DLOAD RVQ", "OPB", "@FIN DLOAD",
         "OPA"], symbols=S, cells=cells(), read={"c": [0o3000, 2]})
    add(["CALL", "L1", "GOTO", "FIN", "@L1 ITA", "CNT", "DLOAD RVQ", "OPB", "@FIN DLOAD", "OPA"],
        symbols=S, cells=cells(), read={"c": [0o1120, 1]})
    add(["VLOAD", "OPA", "STADR", "STORE OPC"], symbols=S, cells=cells(), read={"c": [0o3000, 6]})
    add(["DLOAD", "OPA", "STORE OPC,1"], symbols=S, cells=cells(), vac={38: 2},
        read={"c": [0o2775, 6]})
    add(["DLOAD", "OPA", "STORE OPC,2"], symbols=S, cells=cells(), vac={39: 0o77775},
        read={"c": [0o3000, 6]})
    add(["DLOAD", "OPA", "STODL* OPC", "OPB,1"], symbols=S, cells=cells(), vac={38: 2},
        read={"c": [0o3000, 6]})
    add(["VLOAD", "OPA", "STOVL* OPC", "OPB,2"], symbols=S, cells=cells(), vac={39: 2},
        read={"c": [0o3000, 6]})
    add(["DLOAD", "OPA", "STODL OPC"], symbols=S, cells=cells(), pushloc=6,
        vac={4: 0o1111, 5: 0o2222}, read={"c": [0o3000, 6]})
    add(["VLOAD", "OPA", "STOVL OPC"], symbols=S, cells=cells(), pushloc=8,
        vac={2: 0o1111, 3: 0o2222}, read={"c": [0o3000, 6]})
    add(["DLOAD", "DLOAD"], symbols=S, cells=cells(), pushloc=6, vac={4: 0o1111, 5: 0o2222})
    add(["VLOAD", "TLOAD"], symbols=S, cells=cells(), pushloc=10, vac={i: i * 3 for i in range(10)})
    add(["VLOAD"], symbols=S, cells=cells(), pushloc=10, vac={i: i * 3 for i in range(10)})
    # GOTO through an erasable cell (the cell holds the FCADR of L1 in bank 30)
    _, _, a = fi.build(["GOTO", "TGT", "DLOAD", "OPA"] + TWO, dict(S, TGT=0o1130))
    fcadr = (0o30 << 10) + a.address_of("L1").offset
    add(["GOTO", "TGT", "DLOAD", "OPA"] + TWO, symbols=dict(S, TGT=0o1130),
        cells=cells({0o1130: [fcadr]}))
    add(["GOTO", "12D", "DLOAD", "OPA"] + TWO, symbols=S, cells=cells(), vac={12: fcadr})
    for op in ("SET", "CLEAR", "INVERT", "BON", "BOFF", "SETGO", "CLRGO", "INVGO", "BONSET",
               "BOFSET", "BONCLR", "BOFCLR", "BONINV", "BOFINV"):
        for flag in ("48D", "5D"):
            for st in (0, 0o77777):
                br = op.startswith("B") or op.endswith("GO")
                lines = [op, "FLAG"] + (["L1", "DLOAD", "OPA"] + TWO if br else [])
                add(lines, symbols=dict(S, FLAG=flag), cells=cells(), flags={3: st, 0: st})
    # arithmetic ops in context: pairs, work-area / fixed / indexed operands, pops, shifts
    for op in ("DAD", "DSU", "BDSU", "DMP", "DMPR", "DDV", "BDDV", "SIGN"):
        add(["DLOAD " + op, "OPA", "OPB"], symbols=S, cells=cells())
        add(["DLOAD", "OPA", op, "20D"], symbols=S, cells=cells(), vac={20: 0o3000, 21: 0o77})
        if op != "SIGN":  # SIGN's routine is in a switched bank: a fixed operand derails it
            add(["DLOAD", "OPA", op, "KON", "GOTO", "FIN", "@KON OCT 04000", "OCT 00033",
                 "@FIN DLOAD", "OPB"], symbols=S, cells=cells())
        add(["AXT,1", "2", "DLOAD", "OPA", op + "*", "OPB,1"], symbols=S, cells=cells())
        add(["AXT,2", "4", "DLOAD", "OPA", op + "*", "OPB,2"], symbols=S, cells=cells())
        add(["DLOAD PDDL", "OPB", "OPA", op], symbols=S, cells=cells(), pushloc=2)
    add(["TLOAD TAD", "OPA", "OPB"], symbols=S, cells=cells())
    add(["TLOAD PUSH", "OPB", "TLOAD TAD", "OPA"], symbols=S, cells=cells())
    for sh in ("SL", "SR", "SLR", "SRR"):
        for n in (0, 1, 3, 14, 15, 29):
            add(["DLOAD " + sh, "OPB", f"{n}D"], symbols=S, cells=cells())
        add(["AXT,1", "7", "DLOAD", "OPB", sh + "*", "3,1"], symbols=S, cells=cells())
        add(["AXT,2", "2", "DLOAD", "OPB", sh + "*", "5,2"], symbols=S, cells=cells())
    for sh in ("SL1", "SR2", "SL3R", "SR4R"):
        add(["DLOAD " + sh, "OPA"], symbols=S, cells=cells())
        add([f"{sh} DAD", "OPB"], symbols=S, cells=cells(), mpac=[0o1234, 0o4321, 0o777, 0, 0, 0, 0])
    add(["TLOAD NORM", "OPB", "CNT"], symbols=S, cells=cells(), read={"c": [0o1120, 1]})
    add(["DLOAD DSQ", "OPA", "ROUND DCOMP"], symbols=S, cells=cells())
    return c


def main(argv):
    src = argv[1] if len(argv) > 1 else "/tmp/lum"
    fi = FlightInterpreter(src)
    out = []
    for case in cases(fi):
        kw = {k: v for k, v in case.items() if k != "lines"}
        kw2 = dict(kw)
        kw2["cells"] = {int(k): v for k, v in kw.get("cells", {}).items()}
        kw2["read"] = {k: tuple(v) for k, v in kw.get("read", {}).items()}
        r = fi.run(case["lines"], **kw2)
        case["cells"] = {str(k): v for k, v in kw.get("cells", {}).items()}
        case["vac"] = {str(k): v for k, v in kw.get("vac", {}).items()}
        case["flags"] = {str(k): v for k, v in kw.get("flags", {}).items()}
        case["result"] = r
        out.append(case)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    with gzip.open(OUT, "wt") as f:
        json.dump({"source": "Luminary099 INTERPRETER.agc on agc's CPU (tools/flight_oracle.py)",
                   "cases": out}, f)
    print(f"{len(out)} cases -> {OUT}")


if __name__ == "__main__":
    main(sys.argv)
