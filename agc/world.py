"""The LGC in its world: the machine, its devices and the plant on the one MCT clock.

A world step is a span of MCTs (1 s coasting, 20 ms while an engine burns, both parameters).
Within a step the machine runs on its own; it stops early only when the program writes a
channel a device watches (the device hears it at that MCT) or when a device has something due
(a radar read completing), so device actions land on the exact MCT.  At the end of the step
the plant advances over the MCTs the machine ran, with the engine and attitude commands the
devices hold, and every device is updated with the new truth: the IMU queues its CDU and PIPA
pulses, the radars their discretes, the output drive its pulse trains.  The machine and the
plant never run ahead of each other by more than one step (docs/world.md).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from . import layout as Lay
from .devices.drive import OutputDrive
from .devices.engine import Engines
from .devices.imu import Imu
from .devices.owners import check
from .devices.truth import Truth
from .plant.lm import APS, DPS, LMPlant, LMState
from .plant.moon import spin_angle

NEVER = 1 << 62
COAST_STEP = 85333            # MCT (1 s)
BURN_STEP = 1707              # MCT (20 ms)


def _csel(angle: float) -> np.ndarray:
    """Inertial -> selenographic DCM for the spin angle (rotation about z)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass
class World:
    """``lgc`` (agc.system.LGC), the LM's truth ``state`` and ``plant``, and its devices."""

    lgc: object
    state: LMState
    plant: LMPlant = field(default_factory=LMPlant)
    csm: object = None                 # agc.plant.csm.CSM or None
    terrain: object = None             # agc.plant.terrain.Terrain or None
    devices: dict = field(default_factory=dict)
    coast_step: int = COAST_STEP
    burn_step: int = BURN_STEP
    on_advance: object = None          # called with the world after each plant advance, before
                                       # the devices hear of it (telemetry: agc/scenario)
    log_channels: bool = True          # keep (mct, channel, value) of every watched write

    def __post_init__(self):
        m = self.machine
        if "drive" not in self.devices:
            self.devices = {"drive": OutputDrive(m), **self.devices}
        check([d.OWNS for d in self.devices.values()])
        self.channel_log: list[tuple[int, int, int]] = []
        self._watch: dict[int, list] = {}
        for d in self.devices.values():
            for ch in d.WATCH:
                self._watch.setdefault(ch, []).append(d)
                m.watch_channel(ch)
        if self.state.mct != m.mct:
            raise ValueError(f"the truth state is at MCT {self.state.mct}, the machine at {m.mct}")
        self.last = self.truth(dv=np.zeros(3), dt=0.0)
        self.last.horizon = self.coast_step
        for d in self.devices.values():
            d.update(self.last)

    @property
    def machine(self):
        return self.lgc.machine

    @property
    def imu(self) -> Imu | None:
        return self.devices.get("imu")

    @property
    def engines(self) -> Engines | None:
        return self.devices.get("engines")

    def truth(self, dv=None, dt: float = 0.0) -> Truth:
        s = self.state
        moon = self.plant.moon
        angle = spin_angle(s.mct * Lay.MCT_SECONDS, moon, self.plant.epoch_angle)
        tr = tv = None
        if self.csm is not None:
            tr, tv = self.csm.state(s.mct)
        return Truth(mct=s.mct, r=s.r, v=s.v, cbi=s.cbi, w_body=s.w, csel=_csel(angle),
                     moon_omega=moon.omega, terrain=self.terrain, target_r=tr, target_v=tv,
                     dv=dv, dt=dt)

    # -- running ---------------------------------------------------------------------------
    def _commands(self):
        eng = self.engines
        if eng is None:
            return None, False, 0.0
        engine = DPS if eng.engine == "DPS" else APS
        return engine, eng.burning(), eng.thrust_cmd

    def step(self, until_mct: int | None = None) -> None:
        """One world step (shorter if ``until_mct`` comes first)."""
        m = self.machine
        # the commands in force over this step: a write that changes them ends the step, and
        # the new ones act from the next (so from the MCT of the write)
        engine, on, cmd = self._commands()
        att = self._attitude_error()
        span = self._span(on, att)
        # steps end on a grid of their span, so that an overshoot (a native service or an
        # interpretive op can carry the machine a few ms past a target) does not accumulate
        end = (m.mct // span + 1) * span
        if until_mct is not None:
            end = min(until_mct, end)
        while m.mct < end:
            due = min(self._due(d) for d in self.devices.values())
            stop = self.lgc.run(until_mct=min(end, max(due, m.mct + 1)))
            for d in self.devices.values():
                t = d.next_event()
                if t is not None and t <= m.mct:
                    d.service(m.mct)
            if stop is not None and stop.reason == Lay.STOP_CHANNEL:
                if self.log_channels:
                    self.channel_log.append((m.mct, stop.channel, stop.value))
                for d in self._watch.get(stop.channel, ()):
                    d.channel_written(stop.channel, stop.value, m.mct)
                # a command changed at this MCT: the plant flies to here with the old ones
                break
        n = m.mct - self.state.mct
        t0 = self.state.mct
        self.state, dv = self.plant.advance(self.state, n, engine=engine, on=on,
                                            thrust_cmd=cmd, att_error=att)
        if self.engines is not None and self.engines.dropped:
            # staging: the descent stage stays behind
            self.state = dataclasses.replace(self.state,
                                             mass=self.state.mass - self.engines.dropped)
            self.engines.dropped = 0.0
        self.last = self.truth(dv=dv, dt=(m.mct - t0) * Lay.MCT_SECONDS)
        self.last.horizon = self._span(self._commands()[1], self._attitude_error())
        if self.on_advance is not None:
            self.on_advance(self)
        for d in self.devices.values():
            d.update(self.last)

    def _attitude_error(self):
        return self.imu.attitude_error(self.state.cbi) if self.imu is not None else None

    def _span(self, on: bool, att) -> int:
        """A step's length: short while an engine burns (``on``) or tails off, or the control
        model is flying an attitude error (``att``); long in free coast."""
        busy = on or self.state.thrust > 0.0 or att is not None
        return self.burn_step if busy else self.coast_step

    @staticmethod
    def _due(d) -> int:
        t = d.next_event()
        return NEVER if t is None else int(t)

    def run(self, seconds: float | None = None, *, until_mct: int | None = None) -> None:
        m = self.machine
        target = until_mct if until_mct is not None else m.mct + round(seconds * Lay.MCT_PER_SECOND)
        while m.mct < target:
            self.step(target)
