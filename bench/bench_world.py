"""An hour of coasting mission time with the devices (issue 6): the project rope idling in
P00, the IMU's CDUs following a turning LM and its PIPAs, the plant's orbit, as a multiple of
real time (target: 300x or better).  The scenario is scenarios/coast_1h.toml without its
outputs.

Run: python -m pytest bench/bench_world.py --benchmark-only
Results go to docs/performance.md (machine and date recorded there).
"""

from pathlib import Path

from agc.scenario import load_scenario, run_scenario

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "coast_1h.toml"


def test_an_hour_of_coasting(benchmark):
    sc = load_scenario(SCENARIO)
    run_scenario(sc)                      # compile and warm up outside the timed rounds
    runs = []

    def go():
        runs.append(run_scenario(sc))

    benchmark.pedantic(go, rounds=3, iterations=1)
    run = runs[-1]
    assert run.ok
    # the stepping loop alone (build and assembly excluded), as a multiple of real time
    benchmark.extra_info["x_real_time_loop"] = round(sc.duration / run.wall, 1)
    benchmark.extra_info["x_real_time_whole"] = round(sc.duration / benchmark.stats["mean"], 1)
