"""Issue 6, done-when 3: the RR CDU pulse flood raises the measured duty cycle by what the
injected pulse rate predicts, one MCT a pulse (REF §5: every counter update steals one MCT):
2 counters x 6,400 pulses/s / 85,333 MCT/s = 15.0 %."""

from pathlib import Path

import pytest

from agc import layout as Lay
from agc.scenario import load_scenario, run_scenario

ROOT = Path(__file__).resolve().parents[2]


def _run(rate):
    sc = load_scenario(ROOT / "scenarios" / "rr_flood.toml")
    sc.faults["rr_cdu_flood"] = rate
    return run_scenario(sc)


@pytest.fixture(scope="module")
def runs():
    return _run(6400.0), _run(0.0)


def test_the_flood_costs_one_mct_a_pulse(runs):
    flood, calm = runs
    seconds = flood.samples["t"][-1]
    extra = int(flood.world.machine.st[Lay.S_CTR_CYCLES]) - int(calm.world.machine.st[Lay.S_CTR_CYCLES])
    assert extra / seconds == pytest.approx(2 * 6400.0, rel=2e-3)       # the pulses arrived
    rise = flood.metrics["duty_cycle_mean"] - calm.metrics["duty_cycle_mean"]
    assert rise == pytest.approx(2 * 6400.0 / Lay.MCT_PER_SECOND, abs=0.002)


def test_the_machine_keeps_up(runs):
    flood, calm = runs
    assert flood.ok and flood.metrics["restarts"] == 0
    # the demonstration cycle still completes every 2 s
    assert flood.world.lgc.read("CYCLES") == calm.world.lgc.read("CYCLES") >= 9
