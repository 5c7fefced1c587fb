"""Record the flight interpreter's scalar ops (the oracle for agc/interp/scalar.py).

Runs deterministic random cases of DAD DSU BDSU TAD DMP DMPR DDV BDDV SIGN DSQ ROUND DCOMP
ABS NORM, the short shifts SL1..SR4R and the general shifts SL SR SLR SRR (direct counts
0..45, and indexed forms whose count changes sign) on Luminary099's own interpreter
(tools/flight_oracle.py) and writes tests/interp/data/oracle_scalar.json.gz.

    python tools/record_oracle_scalar.py [/path/to/Luminary099]

Each case: ``op``, ``mpac`` (7 words), ``mode``, ``ovfind`` (before), ``x`` (operand words,
for addressed ops), ``n`` (shift count; for indexed shifts ``n`` is the count word and ``x1``
the index register), and ``out``: the oracle's ``mpac``, ``mode``, ``ovfind``, ``mct``
(TC INTPRET to after EXIT, recorded with the timer scaler stopped so that no counter cycle
is stolen; the op alone costs mct - 58) and for NORM ``word`` (the word
stored at X).  MPAC words the op does not use are random junk so that a routine that touches
them shows; MPAC+2 is junk in DP mode too where the flight code reads it.
"""

from __future__ import annotations

import gzip
import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import tools.flight_oracle as flight_oracle  # noqa: E402
from agc import layout as Lay  # noqa: E402
from agc.cpu.machine import Machine  # noqa: E402
from tools.flight_oracle import FlightInterpreter  # noqa: E402

OUT = ROOT / "tests" / "interp" / "data" / "oracle_scalar.json.gz"
OPB = 0o1102          # operand cell (unswitched erasable, E-bank 2 window)
SEED = 0o1202
M15 = 0o77777

ADDRESSED = {"DAD": 2, "DSU": 2, "BDSU": 2, "TAD": 3, "DMP": 2, "DMPR": 2, "DDV": 2,
             "BDDV": 2, "SIGN": 2}
UNARY = ["DSQ", "ROUND", "DCOMP", "ABS"]
SHORT = [f"S{d}{n}{r}" for n in range(1, 5) for d in "LR" for r in ("", "R")]
GENERAL = ["SL", "SR", "SLR", "SRR"]


# --- word generators ------------------------------------------------------------------------
def neg(w):
    return w ^ M15


def word(rng):
    """A 15-bit word drawn across the whole range with the awkward values over-represented."""
    k = rng.random()
    if k < 0.40:
        return rng.randrange(0o100000)
    if k < 0.50:
        return rng.choice((0, M15))
    if k < 0.60:
        m = rng.randrange(1, 64)
    elif k < 0.70:
        m = 0o37777 - rng.randrange(64)
    elif k < 0.80:
        m = 0o20000 + rng.randrange(-64, 64)
    elif k < 0.90:
        m = 1 << rng.randrange(14)
    else:
        m = rng.randrange(1, 0o40000) >> rng.randrange(14)
    m = max(0, min(m, 0o37777))
    return neg(m) if rng.random() < 0.5 else m


def agreeing(rng, n):
    """n words of one sign."""
    ws = [rng.randrange(0o40000) for _ in range(n)]
    if rng.random() < 0.3:
        ws[0] >>= rng.randrange(15)
    if rng.random() < 0.5:
        ws = [neg(w) for w in ws]
    return ws


def mixed(rng, n):
    """n words, the first one sign and the rest the other (e.g. high +, low -)."""
    ws = agreeing(rng, n)
    return [ws[0]] + [neg(w) for w in ws[1:]]


def operand(rng, n):
    k = rng.random()
    if k < 0.45:
        return [word(rng) for _ in range(n)]
    if k < 0.80:
        return agreeing(rng, n)
    return mixed(rng, n)


def junk(rng):
    return [rng.randrange(0o100000) for _ in range(4)]


def acc(rng, n=3):
    """MPAC..+2 (n of them meaningful, the rest junk) + junk MPAC+3..6."""
    w = operand(rng, n) + [rng.randrange(0o100000) for _ in range(3 - n)]
    return w + junk(rng)


def mode(rng):
    return rng.choice((0, 1))


def ovf0(rng):
    return 0 if rng.random() < 0.85 else rng.choice((1, 0o77776))


# --- case makers ----------------------------------------------------------------------------
def addressed_cases(rng, op, count):
    n = ADDRESSED[op]
    out = []
    for i in range(count):
        m = acc(rng)
        x = operand(rng, n)
        if op in ("DAD", "DSU", "BDSU", "TAD") and i % 4 == 0:
            # overflow sums: both near 1 in magnitude, same (or for DSU opposite) signs
            s = rng.random() < 0.5
            big = [0o37777 - rng.randrange(0o4000)] + [rng.randrange(0o40000) for _ in range(n - 1)]
            other = [0o37777 - rng.randrange(0o4000)] + [rng.randrange(0o40000) for _ in range(n - 1)]
            if rng.random() < 0.4:
                other[1] = neg(other[1])
            if s:
                big = [neg(w) for w in big]
            flip = (op in ("DSU", "BDSU")) != s
            other = [neg(w) for w in other] if flip else other
            m[:n] = big
            x = other
        if op == "SIGN" and i % 3 == 0:
            x = [rng.choice((0, M15)), word(rng)]
        out.append({"op": op, "mpac": m, "mode": mode(rng), "ovfind": ovf0(rng), "x": x})
    return out


def divide_cases(rng, op, count):
    """DDV/BDDV: dividend and divisor of every relation (smaller, equal majors, larger,
    zero), ±1 and ±0 major parts with minor parts of either sign."""
    out = []
    for i in range(count):
        k = i % 10
        if k == 0:
            num, den = operand(rng, 2), operand(rng, 2)
        elif k in (1, 2, 3):            # |dividend| < |divisor|, agreeing or mixed signs
            d = rng.randrange(1, 0o40000)
            n_ = rng.randrange(0, d)
            num = [n_, rng.randrange(0o40000)]
            den = [d, rng.randrange(0o40000)]
            if rng.random() < 0.3:
                num[1] = neg(num[1])
            if rng.random() < 0.3:
                den[1] = neg(den[1])
            if rng.random() < 0.5:
                num = [neg(w) for w in num]
            if rng.random() < 0.5:
                den = [neg(w) for w in den]
        elif k == 4:                    # equal major parts (MAXDV and its overflow)
            d = rng.randrange(1, 0o40000)
            num = [d, rng.randrange(0o40000)]
            den = [d, rng.randrange(0o40000)]
            if rng.random() < 0.3:
                num[1] = neg(num[1])
            if rng.random() < 0.3:
                den[1] = neg(den[1])
            if rng.random() < 0.5:
                num = [neg(w) for w in num]
            if rng.random() < 0.5:
                den = [neg(w) for w in den]
        elif k == 5:                    # majors one apart
            d = rng.randrange(1, 0o40000)
            num = [d - 1, rng.randrange(0o40000)]
            den = [d, rng.randrange(0o40000)]
            if rng.random() < 0.5:
                num[1] = neg(num[1])
            if rng.random() < 0.5:
                den[1] = neg(den[1])
            if rng.random() < 0.5:
                num = [neg(w) for w in num]
        elif k == 6:                    # divisor major +-0 / +-1
            den = [rng.choice((0, M15, 1, neg(1))), word(rng)]
            num = operand(rng, 2) if rng.random() < 0.5 else [rng.choice((0, M15)), word(rng)]
        elif k == 7:                    # zero dividend / zero divisor
            z = [rng.choice((0, M15)), rng.choice((0, M15))]
            if rng.random() < 0.5:
                num, den = z, operand(rng, 2)
            else:
                num, den = operand(rng, 2), z
        elif k == 8:                    # tiny operands (normalization)
            s = rng.randrange(14)
            den = [rng.randrange(1, 0o40000) >> s, rng.randrange(0o40000)]
            num = [rng.randrange(0, max(1, den[0])), rng.randrange(0o40000)]
            if rng.random() < 0.5:
                num[1] = neg(num[1])
            if rng.random() < 0.5:
                num = [neg(w) for w in num]
        else:                           # dividend >= divisor
            den = operand(rng, 2)
            num = [w for w in den] if rng.random() < 0.3 else operand(rng, 2)
        m = acc(rng, 2)
        if op == "DDV":
            m[0:2] = num
            x = den
        else:
            m[0:2] = den
            x = num
        out.append({"op": op, "mpac": m, "mode": mode(rng), "ovfind": ovf0(rng), "x": x})
    return out


def unary_cases(rng, op, count):
    out = []
    for i in range(count):
        m = acc(rng)
        if op in ("ROUND", "ABS") and i % 3 == 0:
            m[2] = rng.choice((0o20000, 0o17777, neg(0o20000), neg(0o17777), 0, M15))
            if i % 2:
                m[1] = rng.choice((0o37777, neg(0o37777)))
                m[0] = rng.choice((0o37777, neg(0o37777), 0, M15))
        if op == "ABS" and i % 5 == 1:
            m[0] = rng.choice((0, M15))
            m[1] = rng.choice((0, M15, word(rng)))
        out.append({"op": op, "mpac": m, "mode": mode(rng), "ovfind": ovf0(rng)})
    return out


def norm_cases(rng, count):
    out = []
    for i in range(count):
        m = acc(rng)
        s = rng.randrange(43)
        if i % 3 == 0:                  # a TP scaled down by s places
            v = rng.randrange(1, 1 << 42) >> s
            ws = [(v >> 28) & 0o37777, (v >> 14) & 0o37777, v & 0o37777]
            if rng.random() < 0.5:
                ws = [neg(w) for w in ws]
            m[0:3] = ws
        elif i % 3 == 1:
            m[0:3] = [rng.choice((0, M15)), rng.choice((0, M15)), word(rng)]
            if rng.random() < 0.3:
                m[2] = rng.choice((0, M15))
        out.append({"op": "NORM", "mpac": m, "mode": mode(rng), "ovfind": ovf0(rng)})
    return out


def short_cases(rng, op, count):
    out = []
    for i in range(count):
        m = acc(rng)
        if op[1] == "L" and i % 3 == 0:     # large values: overflow
            m[0] = rng.choice((0o37777 - rng.randrange(0o10000), neg(0o37777 - rng.randrange(0o10000))))
        out.append({"op": op, "mpac": m, "mode": mode(rng), "ovfind": ovf0(rng)})
    return out


def general_cases(rng, op, per_count):
    out = []
    for n in range(0, 46):
        for i in range(per_count if n <= 30 else 2):
            m = acc(rng)
            if op.startswith("SL") and n > 0 and i % 2 == 0:
                m[0] = m[0] >> min(14, n + rng.randrange(3)) if not m[0] & 0o40000 else \
                    neg(neg(m[0]) >> min(14, n + rng.randrange(3)))
            out.append({"op": op, "mpac": m, "mode": mode(rng), "ovfind": ovf0(rng), "n": n})
    return out


def indexed_cases(rng, count):
    """SL*/SR*/SLR*/SRR* with X1: counts that stay positive and that change sign."""
    out = []
    for i in range(count):
        op = rng.choice(GENERAL)
        n = rng.randrange(0, 30)
        x1 = rng.randrange(-30, 31)
        out.append({"op": op + "*", "mpac": acc(rng), "mode": mode(rng), "ovfind": ovf0(rng),
                    "n": n, "x1": x1})
    return out


# dividend, divisor (normalized, minor part negative) whose first correction step lands
# exactly on the divisor (GENDDV's +DOWN with a zero difference), found by a search
DDV_EXACT = [(0o27512, 0o77157, 0o31471, 0o71624), (0o17562, 0o52706, 0o25777, 0o46363),
             (0o663, 0o5000, 0o20474, 0o74004), (0o12574, 0o27355, 0o32725, 0o55604),
             (0o5213, 0o10770, 0o36635, 0o43562), (0o4001, 0o74471, 0o32051, 0o73321)]


def crafted_cases(rng):
    """Paths random operands rarely reach."""
    out = []
    for a0, a1, b0, b1 in DDV_EXACT:
        for s in (False, True):
            num, den = [a0, a1], [b0, b1]
            if s:
                num = [neg(w) for w in num]
            out.append({"op": "DDV", "mpac": num + junk(rng)[:1] + junk(rng),
                        "mode": 0, "ovfind": 0, "x": den})
            out.append({"op": "BDDV", "mpac": den + junk(rng)[:1] + junk(rng),
                        "mode": 1, "ovfind": 0, "x": num})
    # a high-word overflow that the low word absorbs (true |sum| < 1): no OVFIND
    for op in ("DAD", "DSU", "BDSU", "TAD"):
        for _ in range(24):
            h = rng.randrange(1, 0o37777)
            lo_m = rng.randrange(1, 0o40000)
            lo_x = rng.randrange(0, lo_m)
            m = [h, neg(lo_m), rng.randrange(0o40000)]
            x = [0o40000 - h, lo_x, rng.randrange(0o40000)]
            if op in ("DSU", "BDSU"):
                x = [neg(w) for w in x]
            if rng.random() < 0.5:
                m, x = [neg(w) for w in m], [neg(w) for w in x]
            n = ADDRESSED[op]
            out.append({"op": op, "mpac": m + junk(rng), "mode": mode(rng),
                        "ovfind": ovf0(rng), "x": x[:n]})
    # SIGN in vector MODE complements the whole vector
    for _ in range(24):
        out.append({"op": "SIGN", "mpac": acc(rng), "mode": 0o77776, "ovfind": 0,
                    "x": operand(rng, 2)})
    return out


def make_cases(rng):
    cases = crafted_cases(rng)
    for op in ADDRESSED:
        if op in ("DDV", "BDDV"):
            cases += divide_cases(rng, op, 1500)
        else:
            cases += addressed_cases(rng, op, 400)
    for op in UNARY:
        cases += unary_cases(rng, op, 400)
    cases += norm_cases(rng, 900)
    for op in SHORT:
        cases += short_cases(rng, op, 70)
    for op in GENERAL:
        cases += general_cases(rng, op, 12)
    cases += indexed_cases(rng, 200)
    return cases


# --- running --------------------------------------------------------------------------------
class _NoScalerMachine(Machine):
    """The oracle's machine with the 3200 Hz scaler stopped.  The timer counters TIME1/3/4/5
    each steal a cycle every 10 ms (4 MCT per 853 1/3), at fixed times after power-up; the
    contract's costs exclude them (interpreter_timing.md), so the recordings are made without
    them.  Interrupts are off in the oracle, so nothing else changes."""

    def power_up(self, **kw):
        super().power_up(**kw)
        self.st[Lay.S_NEXT_TICK] = Lay.NEVER


def run_case(fi, case):
    op = case["op"]
    kw = dict(mpac=case["mpac"], mode=case["mode"], ovfind=case["ovfind"])
    if op in ADDRESSED:
        r = fi.run([op, "OPB"], symbols={"OPB": OPB}, cells={OPB: case["x"]}, **kw)
    elif op == "NORM":
        r = fi.run([op, "OPB"], symbols={"OPB": OPB}, cells={OPB: [0o12345]},
                   read={"word": (OPB, 1)}, **kw)
    elif op in GENERAL:
        r = fi.run([op, f"{case['n']}D"], **kw)
    elif op.endswith("*"):
        x1 = case["x1"]
        r = fi.run([op, f"{case['n']}D,1"], vac={38: x1 if x1 >= 0 else x1 + M15}, **kw)
    else:
        r = fi.run([op], **kw)
    if r["end"] != "DONE":
        raise RuntimeError(f"{case}: ended at {r['end']}")
    out = {"mpac": r["mpac"], "mode": r["mode"], "ovfind": r["ovfind"], "mct": r["mct"]}
    if op == "NORM":
        out["word"] = r["word"][0]
    return out


def main(argv):
    src = argv[1] if len(argv) > 1 else "/tmp/lum"
    flight_oracle.Machine = _NoScalerMachine
    fi = FlightInterpreter(src)
    rng = random.Random(SEED)
    cases = make_cases(rng)
    for case in cases:
        case["out"] = run_case(fi, case)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps({"source": "Luminary099 INTERPRETER.agc via tools/flight_oracle.py",
                       "seed": SEED, "operand_cell": OPB, "cases": cases},
                      separators=(",", ":"))
    with gzip.GzipFile(OUT, "wb", mtime=0) as f:
        f.write(text.encode())
    counts = {}
    for c in cases:
        counts[c["op"]] = counts.get(c["op"], 0) + 1
    print(f"{len(cases)} cases -> {OUT} ({OUT.stat().st_size} bytes)")
    print(" ".join(f"{k}:{v}" for k, v in counts.items()))


if __name__ == "__main__":
    main(sys.argv)
