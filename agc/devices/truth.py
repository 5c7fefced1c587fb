"""What a device may know of the world at one MCT: the truth the plant hands it.

Devices never import the plant (docs/architecture.md); the system layer (agc/world.py) builds
a :class:`Truth` from the plant's state at each world step and passes it to every device's
``update``.  Everything is float64 SI.

Frames: *inertial* (Moon-centred, non-rotating), *selenographic* (Moon-fixed, the terrain's
frame), *body* (LM navigation base: +X up through the ascent engine, +Z forward, +Y right).
A DCM ``c_ab`` turns a vector's components from frame b to frame a: ``v_a = c_ab @ v_b``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass
class Truth:
    mct: int
    r: np.ndarray            # LM position, inertial (m)
    v: np.ndarray            # LM velocity, inertial (m/s)
    cbi: np.ndarray          # inertial -> body DCM
    w_body: np.ndarray       # LM body rates, body axes (rad/s)
    csel: np.ndarray         # inertial -> selenographic DCM at this MCT
    moon_omega: float        # the Moon's spin rate about inertial z (rad/s)
    terrain: Any = None      # agc.plant.terrain.Terrain-like: ray(p_sel, d_sel, max_range), altitude(r_sel)
    target_r: np.ndarray | None = None   # rendezvous target (CSM) position, inertial (m)
    target_v: np.ndarray | None = None   # its velocity, inertial (m/s)
    dv: np.ndarray | None = None         # velocity sensed (non-gravitational) since the last world step, inertial (m/s)
    dt: float = 0.0                      # seconds since the last world step
    horizon: int = 0                     # MCTs until the next world step is expected (0: unknown)

    # -- derived quantities the radars use ------------------------------------------------
    @property
    def r_sel(self) -> np.ndarray:
        """LM position in Moon-fixed axes."""
        return self.csel @ self.r

    @property
    def v_surface(self) -> np.ndarray:
        """LM velocity relative to the rotating surface, inertial axes (v - w x r)."""
        w = np.array([0.0, 0.0, self.moon_omega])
        return self.v - np.cross(w, self.r)

    @property
    def cbsel(self) -> np.ndarray:
        """Selenographic -> body DCM."""
        return self.cbi @ self.csel.T

    def body_to_sel(self, vec_body) -> np.ndarray:
        return self.csel @ (self.cbi.T @ np.asarray(vec_body, dtype=float))
