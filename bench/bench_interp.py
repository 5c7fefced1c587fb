"""The native interpretive layer: op routines per second, and the project rope's 2-second
guidance-like cycle (programs/system/cycle.agc: a task every 2 s entering an interpretive job of
362 ops, about half the machine's time) as a multiple of real time.

Run: python -m pytest bench/bench_interp.py --benchmark-only
Results go to docs/performance.md (machine and date recorded there).
"""

import pytest

from agc.interp import scalar as S
from agc.interp import trig as T
from agc.interp import vector as V
from agc.interp.context import MODE_DP, MODE_VECTOR, OpContext
from agc.system import LGC

N = 2000  # op calls per round

VEC = [0o10000, 0o1234, 0, 0o6000, 0o4321, 0o75777, 0o70000]   # a vector in MPAC
DPA = [0o14000, 0o2345, 0, 0, 0, 0, 0]                          # a DP in MPAC
OPV = [0o3000, 0o111, 0o72000, 0o7654, 0o5000, 0o333]           # a vector operand
OPD = [0o30000, 0o1717]                                          # a DP operand (> DPA: DDV ok)
MAT = [0o20000, 0, 0o4000, 0, 0, 0, 0o74000, 0o77777, 0o20000, 0, 0, 0, 0, 0, 0, 0, 0o20000, 0]

CASES = {
    "DMP": (lambda: OpContext(DPA, MODE_DP), lambda c: S.dmp(c, OPD)),
    "DDV": (lambda: OpContext(DPA, MODE_DP), lambda c: S.ddv(c, OPD)),
    "VXV": (lambda: OpContext(VEC, MODE_VECTOR), lambda c: V.vxv(c, OPV)),
    "UNIT": (lambda: OpContext(VEC, MODE_VECTOR), lambda c: V.unit(c)),
    "SIN": (lambda: OpContext(DPA, MODE_DP), lambda c: T.sin(c)),
    "MXV": (lambda: OpContext(VEC, MODE_VECTOR), lambda c: V.mxv(c, MAT)),
}


@pytest.mark.parametrize("op", list(CASES))
def test_op_rate(benchmark, op):
    make, run = CASES[op]
    ctxs = [make() for _ in range(N)]

    def go():
        for c in ctxs:
            run(c)

    benchmark.pedantic(go, rounds=5, iterations=1, setup=None)
    benchmark.extra_info["ops_per_round"] = N


CYCLE_SECONDS = 60.0


def test_guidance_cycle(benchmark):
    """60 s of LGC time of the demonstration cycle: 30 major cycles, the executive, the
    waitlist, T4RUPT; benchmark.extra_info has the multiple of real time."""
    def setup():
        lgc = LGC.system()
        lgc.load_pad("erasable_loads/system_demo.toml")
        lgc.run(seconds=0.01)
        return (lgc,), {}

    def go(lgc):
        lgc.run(seconds=CYCLE_SECONDS)
        assert lgc.read("CYCLES") >= 29

    benchmark.pedantic(go, setup=setup, rounds=3, iterations=1)
    benchmark.extra_info["lgc_seconds"] = CYCLE_SECONDS
