"""The world loop (agc/world.py, docs/devices.md): a command acts from the MCT the program
writes it, whatever the world step; the plant and the machine stay on one clock."""

import math
from pathlib import Path

import numpy as np
import pytest

from agc import layout as Lay
from agc.scenario import load_scenario
from agc.scenario.runner import build
from sched.rope import GROUP1_PAD, restart_table   # tests/ is on sys.path

ROOT = Path(__file__).resolve().parents[1]

IGNITER = """
$%s

		SETLOC	5100
		EBANK=	LST1
LIGHT		CAF	ENGON
		EXTEND
		WOR	DSALMOUT	# ENGINE ON, 2.5 s after the start
		TC	TASKOVER
ENGON		OCT	10000

"""


@pytest.fixture
def world(tmp_path):
    (tmp_path / "prog.agc").write_text(IGNITER % (ROOT / "programs" / "system" / "system.agc")
                                       + restart_table("3, 372, LIGHT"))   # 250 cs, a task
    (tmp_path / "pad.toml").write_text(GROUP1_PAD)
    (tmp_path / "s.toml").write_text("""
[scenario]
duration = 5.0
[rope]
source = "prog.agc"
pad = "pad.toml"
[truth]
orbit = { altitude_nmi = 80.0 }
harmonics = false
mass_kg = 15000.0
[devices.imu]
[devices.engines]
""")
    lgc, world, _ = build(load_scenario(tmp_path / "s.toml"), 0)
    return world


def test_an_engine_lit_inside_a_coast_step_burns_from_that_mct(world):
    m = world.machine
    dv = np.zeros(3)
    lit = None
    while m.mct < round(3.5 * Lay.MCT_PER_SECOND):
        world.step(round(3.5 * Lay.MCT_PER_SECOND))
        dv += world.last.dv
        if lit is None and world.engines.burning():
            lit = [t for t, ch, v in world.channel_log if ch == Lay.CH_DSALMOUT and v & 0o10000][0]
    t_on = lit * Lay.MCT_SECONDS
    assert t_on == pytest.approx(2.5, abs=0.02)            # the task: 250 cs after the restart
    # 1,050 lbf (the DPS's minimum) with the 0.2 s lag, from t_on to 3.5 s, on 15,000 kg
    a = 1050 * 4.4482216152605 / 15000.0
    T = 3.5 - t_on
    want = a * (T - 0.2 * (1 - math.exp(-T / 0.2)))
    assert np.linalg.norm(dv) == pytest.approx(want, rel=2e-3)


def test_the_plant_and_the_machine_share_the_clock(world):
    for _ in range(7):
        world.step()
        assert world.state.mct == world.machine.mct
    assert world.state.mct > 5 * 85333 // 2
