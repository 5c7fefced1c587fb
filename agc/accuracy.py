"""Fixed point against float: how far each interpretive op's result is from the exact value.

For every arithmetic op, random operands across its scaling range (a fixed seed: the table is
reproducible) are run through the native op (bit-identical to Luminary099's interpreter) and
through the op's float meaning; the difference is reported in LSBs of the result (2^-28 for a
DP, 2^-42 counted as 2^-14 DP LSB for a TP) and relative to the exact value.

``agc accuracy`` prints the table; ``agc accuracy --markdown docs/accuracy.md`` writes the
document.  The bounds the tests hold the ops to are in ``agc.reference.interp_*``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .interp import scalar as S
from .interp import trig as T
from .interp.context import MODE_DP, MODE_TP, MODE_VECTOR, OpContext
from .word import int_to_dp, int_to_tp, to_int

LSB = 2.0 ** -28
DP_UNITS = 1 << 28
TP_UNITS = 1 << 42


def _dp_words(x: float) -> list[int]:
    return list(int_to_dp(int(round(x * DP_UNITS))))


def _tp_words(x: float) -> list[int]:
    return list(int_to_tp(int(round(x * TP_UNITS))))


def _dp(words, i=0) -> float:
    return (to_int(words[i]) * 16384 + to_int(words[i + 1])) * LSB


def _tp(words) -> float:
    return ((to_int(words[0]) * 16384 + to_int(words[1])) * 16384 + to_int(words[2])) / TP_UNITS


def _vec_words(v) -> list[int]:
    out = [0] * 7
    for k, i in enumerate((0, 3, 5)):
        out[i], out[i + 1] = _dp_words(v[k])
    return out


def _vec(words) -> np.ndarray:
    return np.array([_dp(words, 0), _dp(words, 3), _dp(words, 5)])


@dataclass
class OpSpec:
    name: str
    sample: object      # rng -> (ctx, operand words or None, exact result: float or array)
    run: object         # (ctx, operand) -> None
    result: object      # ctx -> float or array
    note: str = ""


def _ctx_dp(a):
    return OpContext(_dp_words(a) + [0] * 5, MODE_DP)


def _ctx_tp(a):
    return OpContext(_tp_words(a) + [0] * 4, MODE_TP)


def _ctx_vec(v):
    return OpContext(_vec_words(v), MODE_VECTOR)


def _u(rng, lo, hi):
    """A random DP value (a multiple of 2^-28): the exact value is computed from the operand
    the op really gets."""
    return round(float(rng.uniform(lo, hi)) * DP_UNITS) / DP_UNITS


def _q(v):
    return np.round(np.asarray(v, dtype=float) * DP_UNITS) / DP_UNITS


def _binary_dp(name, fn, exact, lo=-0.5, hi=0.5, result="dp", guard=None):
    def sample(rng):
        while True:
            a, b = _u(rng, lo, hi), _u(rng, lo, hi)
            if guard is None or guard(a, b):
                break
        return _ctx_dp(a), _dp_words(b), exact(a, b)
    return OpSpec(name, sample, fn, (lambda c: _tp(c.mpac)) if result == "tp" else
                  (lambda c: _dp(c.mpac)))


def _u_tp(rng, lo, hi):
    """A random TP value (a multiple of 2^-42)."""
    return round(float(rng.uniform(lo, hi)) * TP_UNITS) / TP_UNITS


def _unary(name, fn, exact, lo, hi, result="dp", tp_in=False):
    def sample(rng):
        a = _u_tp(rng, lo, hi) if tp_in else _u(rng, lo, hi)
        return (_ctx_tp(a) if tp_in else _ctx_dp(a)), None, exact(a)
    return OpSpec(name, sample, lambda c, x: fn(c), (lambda c: _tp(c.mpac)) if result == "tp"
                  else (lambda c: _dp(c.mpac)))


def _shift(name, left, rounded, general):
    def sample(rng):
        n = int(rng.integers(1, 5 if not general else 15))
        lim = 0.999 / 2 ** n if left else 0.999
        a = _u_tp(rng, -lim, lim)
        return (n, _ctx_tp(a)), None, a * (2.0 ** n if left else 2.0 ** -n)

    def run(ctxn, x):
        n, c = ctxn
        if general:
            S.general_shift(c, left, rounded, n)
        else:
            S.short_shift(c, left, rounded, n)
    return OpSpec(name, sample, run, (lambda cn: _dp(cn[1].mpac)) if rounded else
                  (lambda cn: _tp(cn[1].mpac)))


def _vector_specs() -> list[OpSpec]:
    try:
        from .interp import vector as V
    except ImportError:  # pragma: no cover
        return []

    def rv(rng, r=0.5):
        return _q(rng.uniform(-r, r, 3) / math.sqrt(3))

    def vv(name, fn, exact, r=0.5, result="vec"):
        def sample(rng):
            a, b = rv(rng, r), rv(rng, r)
            words = _vec_words(b)
            return _ctx_vec(a), [words[i] for i in (0, 1, 3, 4, 5, 6)], exact(a, b)
        return OpSpec(name, sample, fn, (lambda c: _vec(c.mpac)) if result == "vec"
                      else (lambda c: _dp(c.mpac)))

    def sample_unit(rng):
        a = rv(rng, 0.9)
        return _ctx_vec(a), None, a / (2 * np.linalg.norm(a))

    def sample_mxv(rng):
        m = _q(rng.uniform(-0.5, 0.5, (3, 3)) / math.sqrt(3))
        v = rv(rng, 0.9)
        words = []
        for x in m.ravel():
            words += _dp_words(x)
        return _ctx_vec(v), words, m @ v

    def sample_vxsc(rng):
        v, s = rv(rng, 0.9), _u(rng, -0.99, 0.99)
        return _ctx_vec(v), _dp_words(s), v * s

    def sample_vsc(rng):
        v = rv(rng, 0.4)
        s = _u(rng, 0.5, 0.99) * (1 if rng.integers(2) else -1)
        return _ctx_vec(v), _dp_words(s), v / s

    def sample_abval(rng):
        a = rv(rng, 0.9)
        return _ctx_vec(a), None, float(np.linalg.norm(a))

    vec = lambda c: _vec(c.mpac)  # noqa: E731
    return [
        vv("VAD", V.vad, lambda a, b: a + b),
        vv("VSU", V.vsu, lambda a, b: a - b),
        vv("DOT", V.dot, lambda a, b: float(a @ b), result="dp"),
        vv("VXV", V.vxv, np.cross),
        vv("VPROJ", V.vproj, lambda a, b: float(a @ b) * b),
        OpSpec("VXSC", sample_vxsc, V.vxsc, vec),
        OpSpec("V/SC", sample_vsc, V.vsc, vec),
        OpSpec("MXV", sample_mxv, V.mxv, vec),
        OpSpec("UNIT", sample_unit, lambda c, x: V.unit(c), vec, "half-unit vector v/(2|v|)"),
        OpSpec("ABVAL", sample_abval, lambda c, x: V.abval(c), lambda c: _dp(c.mpac)),
        OpSpec("VSQ", lambda rng: (lambda a: (_ctx_vec(a), None, float(a @ a)))(rv(rng, 0.9)),
               lambda c, x: V.vsq(c), lambda c: _dp(c.mpac)),
    ]


def specs() -> list[OpSpec]:
    two_pi = 2 * math.pi
    out = [
        _binary_dp("DAD", S.dad, lambda a, b: a + b),
        _binary_dp("DSU", S.dsu, lambda a, b: a - b),
        _binary_dp("BDSU", S.bdsu, lambda a, b: b - a),
        _binary_dp("DMP", S.dmp, lambda a, b: a * b, -0.999, 0.999, result="tp"),
        _binary_dp("DMPR", S.dmpr, lambda a, b: a * b, -0.999, 0.999),
        _binary_dp("DDV", S.ddv, lambda a, b: a / b, -0.999, 0.999,
                   guard=lambda a, b: abs(a) < abs(b) * 0.999),
        _binary_dp("BDDV", S.bddv, lambda a, b: b / a, -0.999, 0.999,
                   guard=lambda a, b: abs(b) < abs(a) * 0.999),
        _unary("DSQ", S.dsq, lambda a: a * a, -0.999, 0.999, result="tp"),
        _unary("ROUND", S.round_, lambda a: a, -0.999, 0.999, tp_in=True),
        _shift("SR1..SR4", False, False, False),
        _shift("SR1R..SR4R", False, True, False),
        _shift("SL1..SL4", True, False, False),
        _shift("SR (general, 1-14)", False, False, True),
        _shift("SRR (general, 1-14)", False, True, True),
        _unary("SQRT", T.sqrt, math.sqrt, 0.0, 0.999),
        _unary("SIN", T.sin, lambda x: 0.5 * math.sin(two_pi * x), -0.999, 0.999),
        _unary("COS", T.cos, lambda x: 0.5 * math.cos(two_pi * x), -0.999, 0.999),
        _unary("ASIN", T.asin, lambda x: math.asin(2 * x) / two_pi, -0.4999, 0.4999),
        _unary("ACOS", T.acos, lambda x: math.acos(2 * x) / two_pi, -0.4999, 0.4999),
    ]
    out += _vector_specs()
    return out


@dataclass
class Row:
    name: str
    samples: int
    worst_lsb: float
    median_lsb: float
    p99_lsb: float
    worst_rel: float
    median_rel: float


def measure(spec: OpSpec, n: int = 2000, seed: int = 1) -> Row:
    rng = np.random.default_rng(seed)
    errs, rels = [], []
    for _ in range(n):
        ctx, x, exact = spec.sample(rng)
        spec.run(ctx, x)
        got = spec.result(ctx)
        e = np.abs(np.asarray(got, dtype=float) - np.asarray(exact, dtype=float))
        mag = np.abs(np.asarray(exact, dtype=float))
        errs.append(float(np.max(e)) / LSB)
        big = mag >= 2.0 ** -6
        if np.any(big):
            rels.append(float(np.max(e[big] / mag[big])))
    errs = np.array(errs)
    rels = np.array(rels) if rels else np.zeros(1)
    return Row(spec.name, n, float(errs.max()), float(np.median(errs)),
               float(np.percentile(errs, 99)), float(rels.max()), float(np.median(rels)))


def table(n: int = 2000, seed: int = 1) -> list[Row]:
    return [measure(s, n, seed) for s in specs()]


def format_rows(rows: list[Row], markdown: bool = False) -> str:
    head = ("op", "samples", "worst (LSB)", "median (LSB)", "99% (LSB)", "worst rel.",
            "median rel.")
    lines = []
    if markdown:
        lines.append("| " + " | ".join(head) + " |")
        lines.append("|" + "---|" * len(head))
    else:
        lines.append(f"{head[0]:<22}{head[1]:>8}{head[2]:>13}{head[3]:>14}{head[4]:>11}"
                     f"{head[5]:>12}{head[6]:>13}")
    for r in rows:
        cells = (r.name, f"{r.samples}", f"{r.worst_lsb:.3g}", f"{r.median_lsb:.3g}",
                 f"{r.p99_lsb:.3g}", f"{r.worst_rel:.2e}", f"{r.median_rel:.2e}")
        if markdown:
            lines.append("| " + " | ".join(cells) + " |")
        else:
            lines.append(f"{cells[0]:<22}{cells[1]:>8}{cells[2]:>13}{cells[3]:>14}{cells[4]:>11}"
                         f"{cells[5]:>12}{cells[6]:>13}")
    return "\n".join(lines)


def document(rows: list[Row], samples: int, seed: int) -> str:
    """docs/accuracy.md: the table and how to read it."""
    return f"""# Accuracy of the interpretive ops against floating point

Generated by `agc accuracy --samples {samples} --seed {seed} --markdown docs/accuracy.md`.

Each op runs natively (`agc/interp`, bit-identical to Luminary099's interpreter, checked against
recordings of it in `tests/interp/`) on {samples} random operands spread over its scaling range,
and its result is compared with the exact value of the same operation on the same operand
values in float64 (`agc/accuracy.py`; the ops' meanings and the bounds the tests enforce are
in `agc/reference/interp_*.py`). Errors are in LSBs of a DP word (2^-28 of the fraction; a TP
result's finer bits count as fractions of that LSB). Relative errors are over the samples whose
exact value is at least 2^-6 in magnitude.

Ranges: adds and subtracts on operands in (-1/2, 1/2); multiplies on (-1, 1); DDV/BDDV with
|dividend| < |divisor|; shifts by 1-4 (short) or 1-14 (general) on TP operands that stay in
range; SQRT on [0, 1); SIN/COS on (-1, 1) revolutions (result 1/2 sin 2πx); ASIN/ACOS on
(-1/2, 1/2) (result asin(2x)/2π revolutions); vector components of magnitude below 1/2 (UNIT
below 0.9 in length); MXV with matrix elements below 0.3.

What the figures say:
- Exact where the LGC is exact: DAD, DSU, BDSU, VAD, VSU, truncating left shifts (0 LSB).
- Truncation below one DP LSB where a TP result is kept: DMP, DSQ, SRn (about 6e-5 LSB: the
  lost TP bits).
- Rounding to DP: DMPR, ROUND, SRnR, VXSC at most 1/2 LSB.
- Accumulated roundings: DOT, MXV, VXV, VPROJ, VSQ 1-2 LSB.
- Division and iterations: DDV/BDDV a few LSB (the flight routine's s^2 terms; up to 12 with
  mixed-sign operand words, see `agc/reference/interp_scalar.py`), V/SC, UNIT, ABVAL, SQRT.
- The polynomial approximations: SIN/COS and ASIN/ACOS a few LSB, measured worst cases over
  1.2 M samples are in `agc/reference/interp_trig.py`.

{format_rows(rows, markdown=True)}
"""
