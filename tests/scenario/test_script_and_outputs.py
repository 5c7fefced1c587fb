"""A scenario's script (keys, waits by time and by DSKY state, crew inputs), its stop
condition, and what `agc run SCENARIO` writes (docs/scenarios.md)."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from agc.scenario import load_scenario, run_scenario
from sched.rope import GROUP1_PAD, restart_table   # tests/ is on sys.path

ROOT = Path(__file__).resolve().parents[2]

KEYS = """
[scenario]
name = "keys"
duration = 8.0
[truth]
orbit = { altitude_nmi = 80.0 }
harmonics = false
[[script]]
at = 1.0
keys = "V16N36E"
[[script]]
until = { display = "V16N36" }
timeout = 5.0
[[script]]
at = 4.0
press = "abort"
[outputs]
every = 1.0
[[assert]]
metric = "restarts"
equals = 0
"""


def _write(tmp_path, text, name="s.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_keys_reach_pinball_and_the_clock_runs(tmp_path):
    run = run_scenario(load_scenario(_write(tmp_path, KEYS)))
    assert run.ok, run.failure
    shown = [line for _, line in run.transcript if "VERB 16 NOUN 36" in line]
    assert len(shown) >= 2                           # V16 N36 monitors: R3 counts up
    r3 = [line.split("R3 ")[1][:6] for line in shown]
    assert len(set(r3)) >= 2
    assert any(kind == "input" and det == "abort=on" for _, kind, det in run.events)
    assert not run.samples["channels"][-1][4] & 0o1   # channel 30 bit 1, inverted: pressed


def test_abort_stage_leaves_the_descent_stage_behind(tmp_path):
    text = KEYS.replace('press = "abort"', 'press = "abort_stage"') + (
        "[devices.engines]\ndescent_stage_kg = 5000.0\n")
    run = run_scenario(load_scenario(_write(tmp_path, text)))
    assert run.samples["mass"][0] == 15000.0 and run.samples["mass"][-1] == 10000.0
    assert run.world.engines.engine == "APS"


def test_an_until_that_never_comes_fails_the_run(tmp_path):
    text = KEYS.replace('until = { display = "V16N36" }', 'until = { prog = "63" }')
    run = run_scenario(load_scenario(_write(tmp_path, text)))
    assert not run.ok and "not reached within 5 s" in run.failure


def test_stop_when_ends_the_run_early(tmp_path):
    text = KEYS.replace('duration = 8.0', 'duration = 8.0\nstop_when = { engine = "off" }')
    run = run_scenario(load_scenario(_write(tmp_path, text)))
    assert run.samples["t"][-1] < 1.5 and run.ok
    assert any(kind == "stop" for _, kind, _ in run.events)


def test_the_cli_writes_the_outputs_and_a_digest(tmp_path):
    p = _write(tmp_path, KEYS)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "agc", "run", str(p), "--out", str(out), "--quiet"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for f in ("telemetry.npz", "telemetry.csv", "dsky.txt", "events.csv", "summary.txt",
              "metrics.json", "attitude.png", "engine_pipa_duty.png"):
        assert (out / f).stat().st_size > 0, f
    digest = [x for x in r.stdout.splitlines() if x.startswith("digest: ")][0]
    meta = json.loads((out / "metrics.json").read_text())
    assert digest == "digest: " + meta["digest"]
    npz = np.load(out / "telemetry.npz")
    rows = (out / "telemetry.csv").read_text().splitlines()
    assert len(rows) == 1 + len(npz["t"])
    assert "VERB 16 NOUN 36" in (out / "dsky.txt").read_text()
    # the same file and seed again: the same digest
    r2 = subprocess.run(cmd[:-3] + ["--out", str(tmp_path / "again"), "--quiet", "--no-plots"],
                        capture_output=True, text=True)
    assert digest in r2.stdout


def test_a_failed_assertion_exits_1(tmp_path):
    p = _write(tmp_path, KEYS.replace("equals = 0", "equals = 5"))
    r = subprocess.run([sys.executable, "-m", "agc", "run", str(p), "--out",
                        str(tmp_path / "o"), "--quiet", "--no-plots"], capture_output=True,
                       text=True)
    assert r.returncode == 1 and "FAIL  restarts = 0" in r.stdout


def test_a_fault_set_by_the_script_starts_then(tmp_path):
    # the RR CDU flood from 4 s on: the counter cycles rise by 2 x 6400/s from then
    text = KEYS.replace('[[script]]\nat = 4.0\npress = "abort"',
                        '[[script]]\nat = 4.0\nfault = "rr_cdu_flood"\nvalue = 6400.0') + \
        "[devices.rr]\n"
    run = run_scenario(load_scenario(_write(tmp_path, text)))
    assert any(kind == "fault" and det == "rr_cdu_flood=6400.0" for _, kind, det in run.events)
    duty = dict(zip(np.round(run.samples["t"]).astype(int), run.samples["duty"]))
    assert duty[3] < 0.05 and duty[7] > 0.15         # 15 % more once the flood is on
    bad = KEYS.replace('press = "abort"', 'fault = "lr_power_off"')
    from agc.errors import ScenarioError
    import pytest
    with pytest.raises(ScenarioError, match="needs the LR"):
        run_scenario(load_scenario(_write(tmp_path, bad, "b.toml")))


FLASHER = """
$%s

		SETLOC	1350
VI		ERASE			# @SP 1 B-14  a speed-like number the display shows
HDOT		ERASE			# @SP 1 B-14
H		ERASE			# @SP 1 B-14
ANSWER		ERASE			# @SP 1 B-14  2 after PRO
		SETLOC	5100
PJOB		CAF	VN0662
		TC	NVSUB
		TC	ENDOFJOB
		TC	FLASHON
		TC	ENDIDLE
		TC	ENDOFJOB
		TC	PROCEED
		TC	ENDOFJOB
PROCEED		CAF	TWO62
		TS	ANSWER
		TC	ENDOFJOB
VN0662		OCT	01476		# verb 06, noun 62
TWO62		DEC	2

"""


def test_until_a_flashing_v06n62_then_pro(tmp_path):
    (tmp_path / "prog.agc").write_text(FLASHER % (ROOT / "programs" / "system" / "system.agc")
                                       + restart_table("1, 20000, PJOB"))   # a NOVAC job

    (tmp_path / "nouns.toml").write_text(
        '[62]\ncomponents = ["VI", "HDOT", "H"]\nformats = ["whole", "whole", "whole"]\n')
    (tmp_path / "pad.toml").write_text('[set]\nVI = 5560\nHDOT = -3\nH = 1000\n' + GROUP1_PAD)
    text = """
[scenario]
duration = 10.0
[rope]
source = "prog.agc"
pad = "pad.toml"
[truth]
orbit = { altitude_nmi = 80.0 }
harmonics = false
[[script]]
until = { display = "V06N62", flashing = true }
timeout = 5.0
keys = "P"
[[script]]
until = { flashing = false }
timeout = 3.0
[outputs]
erasable = ["ANSWER"]
"""
    run = run_scenario(load_scenario(_write(tmp_path, text)))
    assert run.ok, run.failure
    assert run.samples["erasable_ANSWER"][-1] == 2          # ENDIDLE's PRO return
    shown = [line for _, line in run.transcript if "VERB 06 NOUN 62" in line]
    assert shown and "R1 +05560" in shown[0] and "R3 +01000" in shown[0]


def test_until_an_alarm(tmp_path):
    # the project rope's cold start (no restart group set) raises 1107 (docs/operating_layer.md)
    text = """
[scenario]
duration = 3.0
[truth]
orbit = { altitude_nmi = 80.0 }
harmonics = false
[[script]]
until = { alarm = "1107" }
timeout = 2.0
keys = "V05N09E"
"""
    run = run_scenario(load_scenario(_write(tmp_path, text)))
    assert run.ok, run.failure
    assert run.metrics["alarms"] == ["01107"]
    assert any("VERB 05 NOUN 09 R1  01107" in line for _, line in run.transcript)
