"""The CSM as a rendezvous target: a point-mass conic about the Moon.

The CSM's state at any MCT is the two-body (Kepler) propagation of its state at mct0, by
`kepler_propagate` (universal variables), so it is exact for the point-mass Moon and drifts
from a harmonics-integrated orbit (about 5 km per revolution at 80 n.mi., docs/plant.md).
"""

import numpy as np

from .moon import MOON, Moon
from .orbit import circular_orbit, kepler_propagate, mct_to_seconds


class CSM:
    """A conic target: inertial r0 (m), v0 (m/s) valid at MCT count mct0."""

    def __init__(self, r0, v0, mct0: int = 0, moon: Moon = MOON):
        if int(mct0) != mct0:
            raise ValueError("CSM: mct0 must be a whole number of MCTs")
        self.r0 = np.array(r0, dtype=np.float64)
        self.v0 = np.array(v0, dtype=np.float64)
        self.r0.setflags(write=False)
        self.v0.setflags(write=False)
        self.mct0 = int(mct0)
        self.moon = moon

    @classmethod
    def circular(cls, altitude_m: float = 148160.0, moon: Moon = MOON,
                 inclination_rad: float = 0.0, phase_rad: float = 0.0, mct0: int = 0) -> "CSM":
        """A circular orbit (80 n.mi. by default) whose plane is tilted by inclination_rad
        about inertial x (ascending node on +x), starting phase_rad forward along the orbit
        from +x at mct0."""
        r, v = circular_orbit(altitude_m, moon, inclination_rad)
        a, speed = float(r[0]), float(np.sqrt(v @ v))
        e1 = r / a                      # +x, the ascending node
        e2 = v / speed                  # the direction of motion there
        c, s = np.cos(phase_rad), np.sin(phase_rad)
        return cls(a * (c * e1 + s * e2), speed * (c * e2 - s * e1), mct0, moon)

    def state(self, mct: int):
        """(r, v), inertial m and m/s, at MCT count mct (before or after mct0)."""
        if int(mct) != mct:
            raise ValueError("CSM.state: mct must be a whole number of MCTs")
        dt = mct_to_seconds(int(mct) - self.mct0)
        if dt == 0.0:
            return self.r0.copy(), self.v0.copy()
        return kepler_propagate(self.r0, self.v0, dt, self.moon.mu)

    def __repr__(self) -> str:
        return f"CSM(r0={self.r0.tolist()}, v0={self.v0.tolist()}, mct0={self.mct0})"
