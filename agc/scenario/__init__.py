"""Scripted program-sequence runs: a scenario file (TOML) names the rope, the pad loads, the
initial truth, the devices, faults and dispersions, a script of keystrokes and waits, the
outputs and the assertions; `agc run SCENARIO` plays it (docs/scenarios.md)."""

from .spec import Scenario, load_scenario
from .runner import Run, run_scenario
from .output import digest, summary, write_outputs

__all__ = ["Run", "Scenario", "digest", "load_scenario", "run_scenario", "summary",
           "write_outputs"]
