"""Record the flight interpreter's vector ops: the oracle cases of ``tests/interp/test_vector.py``.

Runs deterministic cases (fixed seed) of every vector op on Luminary099's interpreter inside
the emulator (``tools/flight_oracle.py``) and writes ``tests/interp/data/oracle_vector.json.gz``.

    python tools/record_oracle_vector.py [/path/to/Luminary099]   # default /tmp/lum

Each case: ``op`` (mnemonic; ``VXSC``/``V/SC`` with ``mode`` telling which operand kind),
``x`` (operand words or null), ``n`` (general shift count), ``mpac``, ``mode``, ``ovfind``,
``pushloc``, ``vac`` (push-down words, VDEF), and what the flight code left: ``out_mpac``,
``out_mode``, ``out_ovfind``, ``out_vac`` (VAC cells 34-37: LVSQUARE, LV), ``out_pushloc``,
``end``, ``mct`` (``TC INTPRET`` .. after ``EXIT``), ``steals`` (counter cycles the emulator's
timers took during the run: TIME1/3/4/5 increments) and ``cost`` = mct - steals - 58, the op's
cost under ``agc.interp.context`` (26 ``TC INTPRET``, 20 dispatcher tail, 12 ``EXIT``).

The operand sits at E-bank address 01100 (unswitched, direct ECADR).
"""

from __future__ import annotations

import gzip
import json
import math
import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tools.flight_oracle import FlightInterpreter  # noqa: E402

OUT = ROOT / "tests" / "interp" / "data" / "oracle_vector.json.gz"
SEED = 19690720
OPA = 0o1100
VEC, DP, TP = 0o77776, 0o00000, 0o00001
M15 = 0o77777
TIMERS = (0o24, 5)  # TIME2, TIME1, TIME3, TIME4, TIME5

PER_OP = 300
PER_SHORT = 48


# --- word generators ---------------------------------------------------------------------
class Gen:
    def __init__(self, seed):
        self.r = random.Random(seed)

    def sign(self, w):
        return w if self.r.random() < 0.5 else ~w & M15

    def word(self):
        """A 15-bit word: +-0, tiny, near max, or uniform; either sign."""
        r = self.r
        k = r.random()
        if k < 0.07:
            return 0
        if k < 0.13:
            return M15
        if k < 0.28:
            w = r.randrange(0, 0o40)
        elif k < 0.40:
            w = r.randrange(0o37700, 0o40000)
        else:
            w = r.randrange(0, 0o40000)
        return self.sign(w)

    def dp_val(self, x):
        """Agreeing DP words of the float x (|x| < 1), truncated."""
        n = int(abs(x) * (1 << 28))
        n = min(n, (1 << 28) - 1)
        hi, lo = n >> 14, n & 0o37777
        if x < 0 or (x == 0 and self.r.random() < 0.2):
            return [~hi & M15, ~lo & M15]
        return [hi, lo]

    def dp(self, style=None):
        r = self.r
        style = style or r.choice(["words", "words", "value", "value", "small", "mixed", "zero",
                                   "max"])
        if style == "words":
            return [self.word(), self.word()]
        if style == "value":
            return self.dp_val(r.uniform(-1, 1))
        if style == "small":
            return self.dp_val(r.uniform(-1, 1) * 2.0 ** -r.randrange(1, 29))
        if style == "mixed":  # high and low words of opposite signs
            hi = r.randrange(1, 0o40000)
            lo = r.randrange(1, 0o40000)
            return [hi, ~lo & M15] if r.random() < 0.5 else [~hi & M15, lo]
        if style == "zero":
            return [r.choice([0, M15]), r.choice([0, M15])]
        return [self.sign(r.randrange(0o37000, 0o40000)), self.sign(r.randrange(0, 0o40000))]

    def vec(self, style=None):
        r = self.r
        if style is None and r.random() < 0.35:
            # one scale for the whole vector, so that magnitudes span the range together
            s = 2.0 ** -r.randrange(0, 30)
            return [w for _ in range(3) for w in self.dp_val(r.uniform(-1, 1) * s)]
        return [w for _ in range(3) for w in self.dp(style)]

    def mpac(self, v=None):
        v = v if v is not None else self.vec()
        return [v[0], v[1], self.word(), v[2], v[3], v[4], v[5]]

    def ovfind(self):
        return self.r.choice([0, 0, 0, 0, 1, 0o77776])


def scaled(g, x):
    """A vector of the floats x (each |x| < 1)."""
    return [w for v in x for w in g.dp_val(v)]


# --- the cases -----------------------------------------------------------------------------
def cases_addsub(g, op):
    out = []
    for i in range(PER_OP):
        k = i % 10
        if k < 5:
            m, x = g.vec(), g.vec()
        elif k == 5:  # overflowing sums of like signs
            s = g.r.choice([1, -1])
            m = scaled(g, [s * g.r.uniform(0.5, 1) for _ in range(3)])
            x = scaled(g, [s * g.r.uniform(0.5, 1) * (1 if op != "VSU" else -1) for _ in range(3)])
            if op == "BVSU":
                x = scaled(g, [-s * g.r.uniform(0.5, 1) for _ in range(3)])
        elif k == 6:  # high words overflow, low words of the other sign: the repair case
            m, x = [], []
            for _ in range(3):
                a = g.r.randrange(0o20000, 0o40000)
                b = g.r.randrange(0o40000 - a, 0o40000)
                sgn = g.r.random() < 0.5
                lo1, lo2 = g.r.randrange(1, 0o40000), g.r.randrange(0, 0o40000)
                pm = [a, ~lo1 & M15]
                px = [b, ~lo2 & M15]
                if sgn:
                    pm = [~w & M15 for w in pm]
                    px = [~w & M15 for w in px]
                if op == "VSU":
                    px = [~w & M15 for w in px]
                if op == "BVSU":
                    pm = [~w & M15 for w in pm]
                m += pm
                x += px
        elif k == 7:  # x + (-x), -0 results
            m = g.vec()
            x = [~w & M15 for w in m] if op == "VAD" else list(m)
            if op == "BVSU":
                x = list(m)
        else:
            m, x = g.vec("words"), g.vec("mixed")
        out.append(dict(op=op, x=x, mpac=g.mpac(m), mode=VEC, ovfind=g.ovfind()))
    return out


def cases_products(g, op):
    out = []
    for i in range(PER_OP):
        k = i % 8
        if k == 0:  # large: overflowing sums (DOT, VPROJ), big cross products
            m = scaled(g, [g.r.choice([1, -1]) * g.r.uniform(0.6, 1) for _ in range(3)])
            x = scaled(g, [g.r.choice([1, -1]) * g.r.uniform(0.6, 1) for _ in range(3)])
        elif k == 1:
            m, x = g.vec("max"), g.vec("max")
        elif k == 2:
            m, x = g.vec("zero"), g.vec()
        elif k == 3:
            m, x = g.vec("mixed"), g.vec("mixed")
        else:
            m, x = g.vec(), g.vec()
        out.append(dict(op=op, x=x, mpac=g.mpac(m), mode=VEC, ovfind=g.ovfind()))
    return out


def cases_vxsc(g):
    out = []
    for i in range(PER_OP):
        k = i % 6
        s = g.dp("max") if k == 0 else g.dp()
        v = g.vec("max") if k == 1 else g.vec()
        if k == 2:  # halving an (odd, 037777) component: the rounding carries into the high word
            s = [0o20000, 0] if g.r.random() < 0.5 else [0o57777, M15]
            v = []
            for _ in range(3):
                w = [g.r.randrange(1, 0o40000) | 1, 0o37777]
                v += w if g.r.random() < 0.5 else [~x & M15 for x in w]
        if i % 2 == 0:
            out.append(dict(op="VXSC", x=s, mpac=g.mpac(v), mode=VEC, ovfind=g.ovfind()))
        else:
            out.append(dict(op="VXSC", x=v, mpac=s + [g.word() for _ in range(5)],
                            mode=g.r.choice([DP, TP]), ovfind=g.ovfind()))
    return out


def cases_vsc(g):
    out = []
    r = g.r
    for i in range(2 * PER_OP):
        k = i % 12
        if k == 0:  # zero divisors
            s = [r.choice([0, M15]), r.choice([0, M15])]
            v = g.vec()
        elif k == 1:  # divisor's major part zero, vector small enough to shift
            s = [r.choice([0, M15]), g.sign(r.randrange(1, 0o40000))]
            v = [r.choice([0, M15]) if j % 2 == 0 else g.sign(r.randrange(0, 0o40000))
                 for j in range(6)]
            if r.random() < 0.3:
                v[2 * r.randrange(3)] = g.sign(r.randrange(1, 0o40))
        elif k == 2:  # divisor's major part zero, vector not small: overflow at some component
            s = [0, g.sign(r.randrange(1, 0o40000))]
            v = g.vec()
        elif k == 3:  # majors equal: the near-one (MAXDV) case
            s = g.dp("value")
            v = []
            for _ in range(3):
                if r.random() < 0.6:
                    hi = s[0] if r.random() < 0.5 else ~s[0] & M15
                    v += [hi, g.sign(r.randrange(0, 0o40000))]
                else:
                    v += g.dp()
        elif k == 4:  # majors one apart
            s = g.dp("value")
            v = []
            for _ in range(3):
                d = r.choice([-1, 0, 1])
                base = s[0] if not s[0] & 0o40000 else ~s[0] & M15
                hi = max(0, min(0o37777, base + d))
                v += [g.sign(hi), g.sign(r.randrange(0, 0o40000))]
        elif k == 5:  # divisor larger than the components: no overflow, tiny divisors too
            e = r.randrange(0, 28)
            s = g.dp_val(r.choice([1, -1]) * r.uniform(0.5, 1) * 2.0 ** -e)
            v = scaled(g, [r.uniform(-1, 1) * 2.0 ** -(e + r.randrange(0, 3)) * 0.5
                           for _ in range(3)])
        elif k == 6:
            s, v = g.dp("mixed"), g.vec("mixed")
        elif k == 7:
            s, v = g.dp("small"), g.vec()
        else:
            s, v = g.dp(), g.vec()
        if i % 2 == 0:
            out.append(dict(op="V/SC", x=s, mpac=g.mpac(v), mode=VEC, ovfind=g.ovfind()))
        else:
            out.append(dict(op="V/SC", x=v, mpac=s + [g.word() for _ in range(5)],
                            mode=r.choice([DP, TP]), ovfind=g.ovfind()))
    return out


def cases_matrix(g, op):
    out = []
    r = g.r
    for i in range(PER_OP):
        k = i % 6
        if k == 0:  # a scaled identity
            d = r.choice([0o20000, 0o37777, 0o10000, 0o77777 & ~0o20000, 1])
            mat = [0] * 18
            for j in range(3):
                mat[8 * j] = d
        elif k == 1:  # a rotation at B1 (entries halved)
            a, b = r.uniform(0, 2 * math.pi), r.uniform(0, 2 * math.pi)
            ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
            rows = [[ca * cb, -sa, ca * sb], [sa * cb, ca, sa * sb], [-sb, 0, cb]]
            mat = [w for row in rows for v in row for w in g.dp_val(v / 2)]
        elif k == 2:  # large entries: overflowing dot products
            mat = [w for _ in range(9) for w in g.dp("max")]
        else:
            mat = [w for _ in range(9) for w in g.dp()]
        v = g.vec("max") if k == 2 else g.vec()
        out.append(dict(op=op, x=mat, mpac=g.mpac(v), mode=VEC, ovfind=g.ovfind()))
    return out


def unit_vectors(g, n):
    r = g.r
    out = []
    for i in range(n):
        k = i % 10
        if k < 4:  # magnitudes across the whole range, 2^0 .. 2^-30
            e = r.randrange(0, 31) if k else r.randrange(10, 31)
            x = [r.uniform(-1, 1) * 2.0 ** -e for _ in range(3)]
            v = scaled(g, x)
        elif k == 4:  # zero vectors (+-0 words)
            v = [r.choice([0, M15]) for _ in range(6)]
        elif k == 5:  # |V|^2 >= 1
            v = scaled(g, [r.choice([1, -1]) * r.uniform(0.58, 1) for _ in range(3)])
        elif k == 6:  # one component only
            v = [0] * 6
            j = 2 * r.randrange(3)
            v[j:j + 2] = g.dp(r.choice(["value", "small"]))
        elif k == 7:  # tiny: low words only
            v = [w for _ in range(3) for w in (r.choice([0, M15]), g.sign(r.randrange(0, 0o400)))]
        elif k == 8:
            v = g.vec("mixed") if i % 20 < 10 else near_cancelling(g)
        elif i % 20 == 19:  # |V| just below 1: the SQRT's root overflows to POSMAX
            v = [0] * 6
            j = 2 * r.randrange(3)
            v[j:j + 2] = [g.sign(0o37777) if r.random() < 0.8 else g.sign(0o37776),
                          r.randrange(0o30000, 0o40000)]
            if v[j] & 0o40000:
                v[j + 1] = ~v[j + 1] & M15
        else:
            v = g.vec()
        out.append(v)
    return out


def near_cancelling(g):
    """Components (k, -(2^14 k - j)) and the like: tiny values in sign-disagreeing words, whose
    squares come out as -0s or +0s in the TP."""
    r = g.r
    v = []
    for _ in range(3):
        if r.random() < 0.3:
            v += [r.choice([0, M15]), r.choice([0, M15])]
            continue
        k = r.randrange(1, 4)
        j = r.randrange(1, 0o40000) if r.random() < 0.3 else r.randrange(1, 300)
        hi, lo = k, ~max(0, 0o40000 - j) & M15
        if r.random() < 0.5:
            hi, lo = ~hi & M15, ~lo & M15
        v += [hi, lo]
    return v


# Fixed vectors for the length ops: squares that come out as signed zeros in the TP, a
# component at the top of the range, low words only.
SPECIAL = [
    [1, ~(0o40000 - 1) & M15, 0, 0, 0, 0],
    [~1 & M15, 0o37777, 0, 0, 0, 0],
    [1, ~(0o40000 - 1) & M15, 2, ~(0o40000 - 3) & M15, 0, M15],
    [0, M15, M15, 0, 0, M15],
    [M15, M15, M15, M15, M15, M15],
    [0o37777, 0o37777, 0, 0, 0, 0],
    [0o40000, 0o40000, 0, 0, 0, 0],
    [0, 0o177, 0, 0o177, 0, 0o177],
    [0, 0o200, 0, 0, 0, 0],
    [0, 1, 0, 0, 0, 0],
    [0o20000, 0, 0o20000, 0, 0o20000, 0],
    [0o22500, 0, 0o22500, 0, 0o22500, 0],
]


def cases_unary(g, op):
    out = [dict(op=op, x=None, mpac=g.mpac(list(v)), mode=VEC, ovfind=g.ovfind())
           for v in SPECIAL]
    vs = unit_vectors(g, PER_OP - len(SPECIAL))
    for v in vs:
        out.append(dict(op=op, x=None, mpac=g.mpac(v), mode=VEC, ovfind=g.ovfind()))
    return out


def cases_vdef(g):
    out = []
    for _ in range(PER_OP):
        p = g.r.randrange(4, 35)
        vac = {p - 4 + j: g.word() for j in range(4)}
        out.append(dict(op="VDEF", x=None, mpac=[g.word() for _ in range(7)],
                        mode=g.r.choice([DP, TP]), ovfind=g.ovfind(), pushloc=p, vac=vac))
    return out


def shift_vector(g):
    r = g.r
    k = r.random()
    if k < 0.3:  # small components: left shifts without overflow
        e = r.randrange(1, 29)
        return scaled(g, [r.uniform(-1, 1) * 2.0 ** -e for _ in range(3)])
    if k < 0.45:
        return g.vec("mixed")
    return g.vec()


def cases_short_shifts(g):
    out = []
    for left in (True, False):
        for n in range(1, 9):
            op = f"VS{'L' if left else 'R'}{n}"
            for _ in range(PER_SHORT):
                out.append(dict(op=op, x=None, mpac=g.mpac(shift_vector(g)), mode=VEC,
                                ovfind=g.ovfind()))
    return out


def cases_general_shifts(g):
    out = []
    for op in ("VSL", "VSR"):
        counts = list(range(-127, 125)) + [g.r.randrange(-30, 60) for _ in range(150)]
        for n in counts:
            out.append(dict(op=op, x=None, n=n, mpac=g.mpac(shift_vector(g)), mode=VEC,
                            ovfind=g.ovfind()))
    return out


def all_cases():
    g = Gen(SEED)
    cases = []
    for op in ("VAD", "VSU", "BVSU"):
        cases += cases_addsub(g, op)
    for op in ("DOT", "VXV", "VPROJ"):
        cases += cases_products(g, op)
    cases += cases_vxsc(g)
    cases += cases_vsc(g)
    for op in ("MXV", "VXM"):
        cases += cases_matrix(g, op)
    for op in ("UNIT", "ABVAL", "VSQ", "VCOMP"):
        cases += cases_unary(g, op)
    cases += cases_vdef(g)
    cases += cases_short_shifts(g)
    cases += cases_general_shifts(g)
    return cases


# --- running -------------------------------------------------------------------------------
def run_case(fi, case):
    kw = dict(mpac=case["mpac"], mode=case["mode"], ovfind=case["ovfind"], read={"t": TIMERS})
    op = case["op"]
    if case.get("n") is not None:
        n = case["n"]
        lines = [op, f"{n}D" if n >= 0 else f"-{-n}D"]
    elif case["x"] is not None:
        lines = [op, "OPA"]
        kw.update(symbols={"OPA": OPA}, cells={OPA: case["x"]})
    else:
        lines = [op]
    if "vac" in case:
        kw.update(vac=case["vac"], pushloc=case["pushloc"])
    r = fi.run(lines, **kw)
    t = r["t"]
    steals = t[1] + t[2] + t[3] + t[4]
    return dict(out_mpac=r["mpac"], out_mode=r["mode"], out_ovfind=r["ovfind"],
                out_vac=r["vac"][34:38], out_pushloc=r["pushloc"], end=r["end"],
                mct=r["mct"], steals=steals, cost=r["mct"] - steals - 58)


def main(argv):
    src = argv[1] if len(argv) > 1 else "/tmp/lum"
    fi = FlightInterpreter(src)
    cases = all_cases()
    t0 = time.time()
    for i, case in enumerate(cases):
        case.update(run_case(fi, case))
        if "vac" in case:
            case["vac"] = {str(k): v for k, v in case["vac"].items()}
        if (i + 1) % 1000 == 0:
            print(f"{i + 1}/{len(cases)} cases, {time.time() - t0:.0f} s", flush=True)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    doc = {"source": "Luminary099 INTERPRETER.agc on agc's emulator (tools/flight_oracle.py)",
           "seed": SEED, "operand_ecadr": OPA, "cases": cases}
    data = json.dumps(doc, separators=(",", ":")).encode()
    with open(OUT, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", compresslevel=9,
                                               mtime=0) as f:
        f.write(data)
    counts = {}
    for c in cases:
        counts[c["op"]] = counts.get(c["op"], 0) + 1
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes, {len(cases)} cases)")
    print(counts)


if __name__ == "__main__":
    main(sys.argv)
