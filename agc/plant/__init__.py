"""The plant: a float64 SI truth model of the Moon, its terrain, the CSM and the LM's flight.

The plant knows nothing about the AGC. Its only contact with the rest of `agc` is the one
clock: integrators step by whole memory cycles (MCT, 12/1024000 s), so a device can ask for the
truth state at any MCT count the machine reaches.
"""

from .csm import CSM
from .lm import (
    APS,
    DPS,
    G0,
    LBF,
    AttitudeControl,
    Engine,
    LMPlant,
    LMState,
    dcm_from_quat,
    quat_from_dcm,
)
from .moon import MOON, Moon, gravity, potential, spin_angle, to_inertial, to_selenographic
from .orbit import (
    MCT_SECONDS,
    CoastIntegrator,
    CoastState,
    circular_orbit,
    kepler_propagate,
    orbital_energy,
    period,
)
from .terrain import Terrain

__all__ = [
    "APS", "CSM", "DPS", "G0", "LBF", "MCT_SECONDS", "MOON", "AttitudeControl",
    "CoastIntegrator", "CoastState", "Engine", "LMPlant", "LMState", "Moon", "Terrain",
    "circular_orbit", "dcm_from_quat", "gravity", "kepler_propagate", "orbital_energy",
    "period", "potential", "quat_from_dcm", "spin_angle", "to_inertial", "to_selenographic",
]
