"""The engines as the LGC sees them: on/off discretes out, throttle pulses out, arm and abort in.

- **On/off** (REF §6 channel 11): bit 13 ENGINE ON, bit 14 ENGINE OFF.  The engine burns while
  ON is set, OFF is clear and the engine is armed.
- **Throttle** (Luminary THROTTLE CONTROL ROUTINES): the program writes a signed pulse count to
  THRUST and sets channel 14 bit 4; the output drive (agc/devices/drive.py) sends the pulses to
  the descent engine control assembly, which adds each one to its thrust command.  One pulse is
  1/BITPERF newtons, BITPERF = 0.0797959872 pulses/N (Luminary's SCALEFAC), 12.53 N = 2.82 lbf.
  The command starts at the minimum (the DPS lights at its low setting) and is held within the
  engine's range by the plant.
- **Inputs** (channel 30, inverted, 0 = present): bit 1 abort, bit 3 engine armed, bit 4 abort
  stage, bit 5 auto throttle.  `armed` and `auto_throttle` are device options; `press("abort")`
  / `press("abort_stage")` are the crew's buttons (a scenario's script can press them).

Which engine burns is the device's `engine` option (DPS before staging, APS after); pressing
ABORT STAGE stages the LM: from then on ENGINE ON lights the ascent engine, and the world drops
`descent_stage_kg` from the LM's mass (the descent stage with what is left in it; 0 by
default, so the mass is the plant's business).  The plant (agc/plant/lm.py) knows the engines'
thrust, Isp and lag.
"""

from __future__ import annotations

from .. import layout as Lay
from .owners import Owns

BITPERF = 0.0797959872          # throttle pulses a newton (Luminary SCALEFAC)
PULSE_N = 1.0 / BITPERF         # 12.532 N a pulse
ON_BIT, OFF_BIT = 0o10000, 0o20000   # channel 11 bits 13, 14
CH30 = {"abort": 0o1, "armed": 0o4, "abort_stage": 0o10, "auto_throttle": 0o20}
OWNS = Owns("engines", {Lay.CH_CHAN30: 0o35}, ())


class Engines:
    """The descent/ascent engine interface on a machine (the device protocol, docs/devices.md)."""

    OWNS = OWNS
    WATCH = (Lay.CH_DSALMOUT,)

    def __init__(self, machine, *, rng=None, engine: str = "DPS", armed: bool = True,
                 auto_throttle: bool = True, min_thrust: float = 1050 * 4.4482216152605,
                 max_thrust: float = 10500 * 4.4482216152605, descent_stage_kg: float = 0.0):
        self.machine = machine
        if engine not in ("DPS", "APS"):
            raise ValueError(f"engine: {engine!r} is neither DPS nor APS")
        self.engine = engine
        self.staged = engine == "APS"
        self.descent_stage_kg = float(descent_stage_kg)
        self.dropped = 0.0                  # mass (kg) the world is to take off at staging
        self.min_thrust, self.max_thrust = float(min_thrust), float(max_thrust)
        self.thrust_cmd = self.min_thrust   # the DECA's command (N)
        self.on = False
        self._seen = int(machine.dout[Lay.THRUST, 0])
        self.inputs = {"armed": armed, "auto_throttle": auto_throttle, "abort": False,
                       "abort_stage": False}
        self._drive_inputs()

    def _drive_inputs(self) -> None:
        absent = 0
        for name, bit in CH30.items():
            if not self.inputs[name]:
                absent |= bit
        self.machine.set_input(Lay.CH_CHAN30, absent, OWNS.channels[Lay.CH_CHAN30])

    def press(self, name: str, on: bool = True) -> None:
        """Set one of the crew's inputs: abort, abort_stage, armed, auto_throttle."""
        if name not in CH30:
            raise ValueError(f"unknown engine input {name!r} (one of {', '.join(CH30)})")
        self.inputs[name] = bool(on)
        if name == "abort_stage" and on and not self.staged:
            self.staged, self.engine = True, "APS"
            self.dropped += self.descent_stage_kg
        self._drive_inputs()

    def channel_written(self, ch: int, value: int, mct: int) -> None:
        self.on = bool(value & ON_BIT) and not value & OFF_BIT

    def update(self, truth=None) -> None:
        # a GOJAM zeroes channel 11 without a write the world hears of: the engine goes off
        self.channel_written(Lay.CH_DSALMOUT, int(self.machine.chan[Lay.CH_DSALMOUT]), 0)
        now = int(self.machine.dout[Lay.THRUST, 0])
        n, self._seen = now - self._seen, now
        if n and self.engine == "DPS":
            self.thrust_cmd = min(self.max_thrust, max(self.min_thrust,
                                                      self.thrust_cmd + n * PULSE_N))

    def burning(self) -> bool:
        return self.on and self.inputs["armed"]

    def next_event(self):
        return None

    def service(self, mct: int) -> None:
        pass
