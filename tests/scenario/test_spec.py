"""Scenario files: every key checked before anything runs, errors that name the key."""

import subprocess
import sys
from pathlib import Path

import pytest

from agc.errors import ScenarioError
from agc.scenario import load_scenario

GOOD = """
[scenario]
name = "t"
duration = 10.0
[truth]
orbit = { altitude_nmi = 80.0 }
"""


def _load(tmp_path, text):
    p = tmp_path / "s.toml"
    p.write_text(text)
    return load_scenario(p)


def test_a_minimal_scenario_reads_with_defaults(tmp_path):
    sc = _load(tmp_path, GOOD)
    assert sc.duration == 10.0 and sc.seed == 0
    assert sc.rope.name == "main.agc" and sc.pads == []
    assert sc.truth["orbit"]["altitude"] == pytest.approx(80 * 1852.0)
    assert sc.truth["coast_step"] == 1.0 and sc.truth["burn_step"] == 0.02


@pytest.mark.parametrize("text, where, message", [
    (GOOD.replace("duration = 10.0", ""), "scenario.duration", "is required"),
    (GOOD.replace("10.0", '"ten"'), "scenario.duration", "must be a number"),
    (GOOD + "[bogus]\n", "bogus", "unknown section"),
    (GOOD.replace('name = "t"', 'name = "t"\nspeed = 3'), "scenario.speed", "unknown key"),
    (GOOD.replace("altitude_nmi = 80.0", "altitude_nmi = -5.0"), "truth.orbit.altitude_nmi",
     "at least"),
    (GOOD + "gimbals_deg = [1, 2]\n", "truth.gimbals_deg", "list of 3 numbers"),
    (GOOD + "gimbals_deg = [0, 0, 95]\n", "truth.gimbals_deg", "gimbal lock"),
    (GOOD + "[rope]\npad = 'nope.toml'\n", "rope.pad", "no such file: nope.toml"),
    (GOOD + "[devices.sextant]\n", "devices.sextant", "unknown device"),
    (GOOD + "[[script]]\nkeys = 'V16N36E'\n", "script[0].at", "exactly one of at"),
    (GOOD + "[[script]]\nat = 1.0\nuntil = {prog = '63'}\n", "script[0].at", "exactly one"),
    (GOOD + "[[script]]\nuntil = {weather = 'fine'}\n", "script[0].until.weather",
     "unknown condition"),
    (GOOD + "[[script]]\nuntil = {alarm = '12x2'}\n", "script[0].until.alarm",
     "an octal code"),
    (GOOD + "[[script]]\nuntil = {display = 'N62'}\n", "script[0].until.display",
     "a verb and noun"),
    (GOOD.replace('name = "t"', 'name = "t"\nstop_when = {engine = "maybe"}'),
     "scenario.stop_when.engine", "\"on\" or \"off\""),
    (GOOD + "[[assert]]\nmetric = 'duty_cycle_mean'\n", "assert[0].metric",
     "needs min, max or equals"),
    (GOOD + "[[assert]]\nmetric = 'speed'\nmax = 1\n", "assert[0].metric", "unknown metric"),
    (GOOD + "[terrain]\nkind = 'profile'\ndistances_m = [0, 0]\nheights_m = [1, 2]\n",
     "terrain.distances_m", "strictly increasing"),
    ("[scenario\n", None, "not TOML"),
])
def test_errors_name_the_key(tmp_path, text, where, message):
    with pytest.raises(ScenarioError, match=message) as e:
        _load(tmp_path, text)
    assert e.value.path.endswith("s.toml")
    if where is not None:
        assert e.value.where == where
    assert "\n" not in str(e.value)


def test_the_cli_reports_a_bad_scenario_in_one_line(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text(GOOD.replace("10.0", "-1.0"))
    r = subprocess.run([sys.executable, "-m", "agc", "run", str(p)], capture_output=True,
                       text=True)
    assert r.returncode != 0
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and "scenario.duration" in lines[0] and "Traceback" not in r.stderr


def test_a_bad_device_option_names_the_device(tmp_path):
    from agc.scenario import run_scenario

    sc = _load(tmp_path, GOOD + "[devices.imu]\nwobble = 3\n")
    with pytest.raises(ScenarioError, match="unexpected keyword argument 'wobble'") as e:
        run_scenario(sc)
    assert e.value.where == "devices.imu"
    sc = _load(tmp_path, GOOD + "[devices.engines]\nengine = 'SPS'\n")
    with pytest.raises(ScenarioError, match="neither DPS nor APS") as e:
        run_scenario(sc)
    assert e.value.where == "devices.engines"
    sc = _load(tmp_path, GOOD + "[outputs]\nerasable = ['NOSUCH']\n")
    with pytest.raises(ScenarioError, match="no such symbol in the rope: NOSUCH"):
        run_scenario(sc)


def test_the_metrics_a_run_computes_are_the_ones_a_file_may_name(tmp_path):
    from agc.scenario import run_scenario
    from agc.scenario.spec import METRICS

    run = run_scenario(_load(tmp_path, GOOD.replace("10.0", "2.0")))
    assert set(run.metrics) == set(METRICS)
