"""Record what Luminary099's interpreter computes for SQRT, SIN, COS, ASIN and ACOS.

Runs deterministic cases (fixed seed) on the flight interpreter (``tools/flight_oracle.py``,
which needs the Luminary099 source) and writes ``tests/interp/data/oracle_trig.json.gz``,
the recording ``tests/interp/test_trig.py`` checks ``agc.interp.trig`` against.

    python tools/record_oracle_trig.py [/path/to/Luminary099] [--out FILE]
    python tools/record_oracle_trig.py --measure N     # error vs the float reference

Each case is one unary op alone between ``TC INTPRET`` and ``EXIT``, started from the
given MPAC (7 words), MODE and OVFIND.  Recorded: the end (``DONE`` or the abort entry),
MPAC, MODE, OVFIND, FAILREG and the MCT total.  The timers keep counting during a run and
each counter increment steals one MCT; the recorder zeroes TIME1-TIME5 beforehand and
records the increments as ``stolen``, so the op's own cost is ``mct - 58 - stolen``
(58 = TC INTPRET 26 + dispatcher tail 20 + EXIT 12; interpreter_timing.md).
"""

from __future__ import annotations

import argparse
import gzip
import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tools.flight_oracle import FlightInterpreter  # noqa: E402

OUT = ROOT / "tests" / "interp" / "data" / "oracle_trig.json.gz"
SEED = 0o1302
TIMERS = 0o24          # TIME2, TIME1, TIME3, TIME4, TIME5, TIME6
M15 = 0o77777


def neg(w):
    return ~w & M15


def rword(rng):
    return rng.randrange(0o100000)


def signed_word(rng, mag_bits=14):
    m = rng.randrange(1 << mag_bits)
    return neg(m) if rng.random() < 0.5 else m


def dp_of(n):
    """DP words (agreeing signs) of n units of 2^-28."""
    m = abs(n)
    hi, lo = m >> 14, m & 0o37777
    return (neg(hi), neg(lo)) if n < 0 else (hi, lo)


def tp_of(n):
    m = abs(n)
    w = [(m >> 28) & 0o37777, (m >> 14) & 0o37777, m & 0o37777]
    return [neg(x) for x in w] if n < 0 else w


class Cases:
    def __init__(self, rng):
        self.rng = rng
        self.items = []

    def add(self, op, words, mode=None, *, m2=None, tail=False, ovfind=0, tag=""):
        """words: 2 (DP) or 3 (TP) words; MPAC+2 for DP cases: m2, else random/zero."""
        rng = self.rng
        w = list(words)
        if mode is None:
            mode = 1 if len(w) == 3 else 0
        if len(w) == 2:
            if m2 is None:
                m2 = rword(rng) if rng.random() < 0.3 else 0
            w.append(m2)
        rest = [rword(rng) for _ in range(4)] if tail else [0, 0, 0, 0]
        self.items.append({"op": op, "mpac_in": w + rest, "mode_in": mode,
                           "ovfind_in": ovfind, "tag": tag})


def common(c: Cases, op: str, n_random: int):
    rng = c.rng
    # random arguments across the whole range, DP and TP mode
    for i in range(n_random):
        hi, lo = rword(rng), rword(rng)
        if i % 3 == 0:
            c.add(op, [hi, lo, rword(rng)], 1, tag="random-tp",
                  tail=(i % 7 == 0), ovfind=(1 if i % 11 == 0 else 0))
        else:
            c.add(op, [hi, lo], 0, tag="random-dp", tail=(i % 5 == 0),
                  ovfind=(1 if i % 13 == 0 else 0))
    # agreeing-sign random DP values (the common case in flight)
    for _ in range(n_random // 3):
        c.add(op, dp_of(rng.randrange(-(1 << 28) + 1, 1 << 28)), 0, tag="random-agree")
    # zeros in every combination
    for hi in (0, M15):
        for lo in (0, M15):
            for m2 in (0, M15, 1, neg(1)):
                c.add(op, [hi, lo], 0, m2=m2, tag="zeros")
                c.add(op, [hi, lo, m2], 1, tag="zeros")
    # mixed-sign words
    for _ in range(12):
        a = rng.randrange(1, 0o40000)
        b = rng.randrange(1, 0o40000)
        c.add(op, [a, neg(b)], 0, tag="mixed")
        c.add(op, [neg(a), b], 0, tag="mixed")
        c.add(op, [a, neg(b), rng.randrange(0o100000)], 1, tag="mixed")
        c.add(op, [0, a, neg(b)], 1, tag="mixed")
    # powers of two (DP and TP) and tiny values
    for k in range(1, 29, 1):
        c.add(op, dp_of(1 << (28 - k)), 0, m2=0, tag="pow2")
        c.add(op, dp_of(-(1 << (28 - k))), 0, m2=0, tag="pow2")
    for k in range(29, 43, 2):
        c.add(op, tp_of(1 << (42 - k)), 1, tag="pow2-tp")
    for _ in range(10):
        c.add(op, [0, rng.randrange(1, 0o200)], 0, m2=0, tag="tiny")
        c.add(op, [0, 0, rng.randrange(1, 0o40000)], 1, tag="tiny-tp")
        c.add(op, [0, neg(rng.randrange(1, 0o200))], 0, m2=0, tag="tiny")


def sqrt_cases(c: Cases):
    rng = c.rng
    common(c, "SQRT", 150)
    # positives in each normalisation band, with TP low words
    for k in range(0, 14):
        for _ in range(3):
            hi = rng.randrange(1, 0o40000) >> k or 1
            c.add("SQRT", [hi, rword(rng) & 0o37777, rng.randrange(0o40000)], 1, tag="band")
            c.add("SQRT", [hi, rword(rng)], 0, tag="band")
    # band edges: 1/2, 1/4, 1/8 and their neighbours, near POSMAX
    for hi in (0o20000, 0o17777, 0o10000, 0o7777, 0o4000, 0o3777, 0o37777, 0o37776, 1, 2, 3):
        for lo in (0, 1, 0o37777, neg(1), M15):
            c.add("SQRT", [hi, lo], 0, m2=0, tag="edge")
    c.add("SQRT", [0o37777, 0o37777, 0o37777], 1, tag="edge")
    # SQRT(0.25) = 0.5, SQRT(1/16) = 1/4, SQRT(2^-28) = 2^-14
    for words in ([0o10000, 0], [0o2000, 0], [0, 1]):
        c.add("SQRT", words, 0, m2=0, tag="exact")
    # small negatives within the tolerance (-0 / -1 high word) -> 0
    for lo in (0, M15, 1, 0o37777, 0o123):
        c.add("SQRT", [0o77776, lo], 0, m2=0, tag="neg-tolerated")
        c.add("SQRT", [M15, neg(lo) if lo not in (0, M15) else lo], 0, m2=0, tag="neg-tolerated")
    for _ in range(6):
        c.add("SQRT", [M15, neg(rng.randrange(1, 0o40000))], 0, tag="neg-tolerated")
        c.add("SQRT", [0, M15, neg(rng.randrange(1, 0o40000))], 1, tag="neg-tolerated")
        c.add("SQRT", [0, 0, neg(rng.randrange(1, 0o40000))], 1, tag="neg-tolerated")
    # real negatives -> abort 1302
    for lo in (neg(1), neg(0o37777)):
        c.add("SQRT", [0o77776, lo], 0, m2=0, tag="neg-abort")
    for hi in (0o77775, 0o77774, 0o40000, 0o57777):
        c.add("SQRT", [hi, 0], 0, m2=0, tag="neg-abort")
    for _ in range(10):
        c.add("SQRT", dp_of(-rng.randrange(1 << 15, 1 << 28)), 0, tag="neg-abort")


def sincos_cases(c: Cases, op: str):
    rng = c.rng
    common(c, op, 130)
    # around the multiples of 1/8 revolution (0o4000 in the high word), both signs
    for k in range(-8, 9):
        base = k * 0o4000
        for d in (0, 1, -1, 2, -2):
            n = base * 0o40000 + d
            if abs(n) < (1 << 28):
                c.add(op, dp_of(n), 0, m2=0, tag="eighths")
        for _ in range(2):
            n = base * 0o40000 + rng.randrange(-0o40000, 0o40000)
            if abs(n) < (1 << 28):
                c.add(op, dp_of(n), 0, tag="eighths")
                c.add(op, list(dp_of(n)) + [signed_word(rng)], 1, tag="eighths-tp")
    # the exact words of the multiples of 1/8 with the other sign in the low word
    for k in range(-7, 8):
        hi = (k * 0o4000) if k >= 0 else neg(-k * 0o4000)
        for lo in (1, neg(1), M15):
            c.add(op, [hi & M15, lo], 0, m2=0, tag="eighths-mixed")


def arc_cases(c: Cases, op: str):
    rng = c.rng
    common(c, op, 130)
    # |2x| = 1 and its neighbourhood
    for hi in (0o20000, 0o57777):
        for lo in (0, M15, 1, neg(1), 0o37777, neg(0o37777)):
            for m2 in (0, 0o12345):
                c.add(op, [hi, lo], 0, m2=m2, tag="half")
    for hi in (0o20001, 0o20002, 0o20003, 0o57776, 0o57775, 0o57774, 0o37777, 0o40000):
        for lo in (0, 0o12345, neg(0o12345)):
            c.add(op, [hi, lo], 0, m2=0, tag="above-half")
    for _ in range(15):
        hi = rng.randrange(0o20001, 0o40000)
        c.add(op, [hi, rword(rng)], 0, tag="above-half")
        c.add(op, [neg(hi), rword(rng)], 0, tag="above-half")
    # just below 1/2 in magnitude: the square root's argument needs word shifts
    for d in range(1, 12):
        n = (1 << 27) - d * rng.randrange(1, 1 << (2 * d))
        for s in (1, -1):
            c.add(op, dp_of(s * n), 0, tag="below-half")
            c.add(op, list(dp_of(s * n)) + [signed_word(rng)], 1, tag="below-half-tp")
    # x = 1/4 (asin = 1/12), x = -1/4, small arguments
    for words in ([0o10000, 0], [neg(0o10000), M15], [0o1000, 0]):
        c.add(op, words, 0, m2=0, tag="exact")


def build(rng):
    c = Cases(rng)
    sqrt_cases(c)
    sincos_cases(c, "SIN")
    sincos_cases(c, "COS")
    arc_cases(c, "ASIN")
    arc_cases(c, "ACOS")
    return c.items


def record(fi: FlightInterpreter, case: dict) -> dict:
    r = fi.run([case["op"]], mpac=case["mpac_in"], mode=case["mode_in"], ovfind=case["ovfind_in"],
               cells={TIMERS: [0] * 6}, read={"timers": (TIMERS, 6)})
    t = r["timers"]
    stolen = sum(t[1:6])  # TIME1, TIME3, TIME4, TIME5, TIME6 increments (1 MCT each)
    out = dict(case)
    out.update({"end": r["end"], "mpac": r["mpac"], "mode": r["mode"], "ovfind": r["ovfind"],
                "failreg": r["failreg"], "mct": r["mct"], "stolen": stolen})
    return out


# --- the algorithm's error against the float reference (agc.reference.interp_trig) ------
def _measure_args(op, rng, n):
    """Argument words (7) and MODE: any word pairs, agreeing-sign values, SQRT TP values."""
    from agc.reference.interp_trig import DOMAIN, LSB

    out = []
    for i in range(n):
        kind = i % 4
        if op == "SQRT" and kind == 3:        # TP argument, log-uniform magnitude
            v = min(int(2.0 ** rng.uniform(0, 42)), (1 << 42) - 1)
            out.append((list(tp_of(v)) + [0] * 4, 1))
            continue
        if kind == 2:                         # signs agreeing, uniform over the domain
            lo_v, hi_v = DOMAIN[op]
            v = int(rng.uniform(lo_v, hi_v) / LSB)
            w = list(dp_of(max(min(v, (1 << 28) - 1), -(1 << 28) + 1)))
        else:                                 # any pair of words
            w = [rword(rng), rword(rng)]
            if op in ("ASIN", "ACOS") and kind == 1:
                w[0] = rng.choice([rng.randrange(0o20001), M15 - rng.randrange(0o20001)])
        out.append((w + [0] * 5, 0))
    return out


def measure_errors(n=300_000, seed=1):
    """Run agc.interp.trig on n arguments per op against the float reference: the error of
    the DP result in LSB of 2^-28 (worst, median, 99th percentile) and the worst relative
    error where the result's magnitude is at least 1/16."""
    from agc.interp import trig
    from agc.interp.context import OpContext
    from agc.reference import interp_trig as R
    from agc.word import dp_to_int, tp_to_int

    rng = random.Random(seed)
    stats = {}
    for op, fn in trig.OPS.items():
        errs, rel, worst_at = [], 0.0, None
        lo_d, hi_d = R.DOMAIN[op]
        for words, mode in _measure_args(op, rng, n):
            x = (tp_to_int(*words[:3]) * 2.0 ** -42) if mode else dp_to_int(*words[:2]) * R.LSB
            if not lo_d <= x < hi_d or (op in ("ASIN", "ACOS") and x > 0.5):
                continue
            c = OpContext(mpac=words, mode=mode)
            fn(c)
            y = dp_to_int(c.mpac[0], c.mpac[1]) * R.LSB
            r = float(R.REFERENCE[op](x))
            e = abs(y - r) / R.LSB
            errs.append(e)
            if worst_at is None or e > worst_at[0]:
                worst_at = (e, [oct(w) for w in words[:3]], mode)
            if abs(r) >= 2.0 ** -4:
                rel = max(rel, abs(y - r) / abs(r))
        errs.sort()
        stats[op] = {"worst": errs[-1], "median": errs[len(errs) // 2],
                     "p99": errs[int(len(errs) * 0.99)], "relative": rel, "at": worst_at[1:],
                     "n": len(errs)}
    return stats


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source", nargs="?", default="/tmp/lum", help="Luminary099 source directory")
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--measure", type=int, metavar="N",
                    help="instead, measure agc.interp.trig's error on N arguments per op")
    args = ap.parse_args(argv)
    if args.measure:
        from agc.reference.interp_trig import ERROR_BOUND_LSB

        for op, st in measure_errors(args.measure).items():
            print(f"{op:5} n={st['n']} worst {st['worst']:.2f} LSB at {st['at']}  median "
                  f"{st['median']:.2f}  p99 {st['p99']:.2f}  relative {st['relative']:.2g}"
                  f"  (bound {ERROR_BOUND_LSB[op]})")
        return
    fi = FlightInterpreter(args.source)
    items = build(random.Random(SEED))
    recs = [record(fi, c) for c in items]
    data = {"source": "Luminary099 INTERPRETER.agc via tools/flight_oracle.py", "seed": SEED,
            "cost": "op cost = mct - 58 - stolen", "cases": recs}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(data, separators=(",", ":")).encode()
    with open(out, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as f:
        f.write(text)  # mtime 0: the same cases give the same bytes
    counts = {}
    for r in recs:
        counts[r["op"]] = counts.get(r["op"], 0) + 1
    print(f"wrote {out} ({out.stat().st_size} bytes): {counts}")


if __name__ == "__main__":
    main()
