"""The landing radar (LR): slant range and three velocity words, antenna positions, discretes.

R-446 1.2.9 (digest §1.9, Table 1.4): a four-beam doppler velocity radar and altimeter; three
velocity components and the range along the altitude beam; two fixed antenna positions, the
LGC commanding the change; data-good discretes for range and velocity.

- **Beams** (directions in LR antenna axes): the altitude beam (-0.9374036, 0, -0.3482448)
  (Luminary HBEAMANT, which holds it halved), 20.4° from the antenna -X axis toward -Z.  The
  three velocity beams are a choice: VEL_CONE = 20° from -X at azimuths 90°, 210°, 330° about
  -X (azimuth measured from +Y toward +Z: the first opposite the altitude beam's side, the
  other two either side of it).  A beam returns when ``terrain.ray`` finds the surface within
  RANGE_MAX along it (the LM's Moon-fixed position ``truth.r_sel``, the beam turned to
  Moon-fixed axes by ``truth.body_to_sel``).
- **Antenna positions**: antenna-to-body rotations ``position1`` and ``position2`` (options).
  Defaults: position 2 = identity; position 1 = tilted POS1_TILT = 24° about body Y (a
  choice), turning antenna -X toward body -Z (``tilt_about_y``), so the altitude beam points
  44.4° from body -X in position 1.  Channel 12 bit 13 commands position 2 (clear: position
  1); the antenna takes TRAVEL_S (a choice, 5 s) to move, with no data in transit, and a
  command reversed mid-travel takes the full time back.  Channel 33 bit 6 (position 1) and
  bit 7 (position 2) are 0 while the antenna is there, both 1 in transit.
- **Words** (Luminary CONTROLLED CONSTANTS): altitude count = slant range / 1.079 ft (HSCAL)
  in low scale, / 5.395 ft in high scale (HISCALIM, 460 counts = 2481.7 ft); the radar is in
  low scale below LOW_SCALE_BELOW (a choice, 2,500 ft of slant range, no hysteresis; the
  scale of the last good range is kept), reported by channel 33 bit 9 (0 = low scale).
  Velocity count = 12288 (LVELBIAS) + v / scale along the antenna X, Y, Z axes, scales
  -0.644 (VXSCAL), 1.212 (VYSCAL), 0.8668 (VZSCAL) ft/s a count; v is the LM's velocity
  relative to the surface (``truth.v_surface``, turned to body axes by ``truth.cbi``, then to
  antenna axes).  Words are clamped to 0..2^15-1 and are 0 while their data are not good.
- **Data good** (Table 1.4; channel 33, 0 = good): bit 5 range good when the altitude beam
  returns within 5 ft..70,000 ft; bit 8 velocity good when all three velocity beams return and
  |v| <= 2200 ft/s.  Neither in transit or unpowered.
- **Errors** (only with ``rng``; Table 1.4 3σ read as 3σ of zero-mean Gaussians): slant range
  σ = (1% R + 5 ft)/3 and each velocity component σ = (1% |v_axis| + 1 ft/s)/3, drawn afresh
  for each word read; a boresight error drawn once: small rotations of the antenna about its
  Y and Z axes, each σ = 20 mr/3 (in both positions).  With ``rng=None`` the words are the
  exact truth rounded to the nearest count.
"""

from __future__ import annotations

import math

import numpy as np

from .. import layout as Lay
from .owners import Owns
from .radar import FT, LR_ALT, LR_VX, LR_VY, LR_VZ, percent_sigma, quantise

ALT_BEAM = np.array([-0.9374036, 0.0, -0.3482448])    # antenna axes (HBEAMANT x 2)
ALT_BEAM /= np.linalg.norm(ALT_BEAM)                    # (its length is 1 + 2.5e-8)
VEL_CONE = math.radians(20.0)                           # a choice
VEL_AZIMUTHS = tuple(math.radians(a) for a in (90.0, 210.0, 330.0))
ALT_LSB_LOW, ALT_LSB_HIGH = 1.079 * FT, 5.395 * FT      # m a count (HSCAL; HISCALIM)
LOW_SCALE_BELOW = 2500.0 * FT                           # m of slant range (a choice)
VEL_BIAS = 12288                                        # LVELBIAS
VEL_LSB = np.array([-0.644, 1.212, 0.8668]) * FT        # m/s a count (VXSCAL, VYSCAL, VZSCAL)
RANGE_MIN, RANGE_MAX = 5.0 * FT, 70000.0 * FT           # Table 1.4
VEL_MAX = 2200.0 * FT                                   # m/s, Table 1.4
RANGE_FLOOR, VEL_FLOOR = 5.0 * FT, 1.0 * FT             # Table 1.4 "1% ± 5 ft", "1% ± 1 fps"
BORESIGHT_SIGMA = 0.020 / 3.0                           # rad (20 mr 3σ)
POS1_TILT = 24.0                                        # degrees (a choice)
TRAVEL_S = 5.0                                          # s (a choice)

CH12_POS2 = 0o10000                                     # channel 12 bit 13
CH33_RANGE_GOOD, CH33_POS1, CH33_POS2 = 0o20, 0o40, 0o100
CH33_VEL_GOOD, CH33_LOW_SCALE = 0o200, 0o400
CH33_BITS = CH33_RANGE_GOOD | CH33_POS1 | CH33_POS2 | CH33_VEL_GOOD | CH33_LOW_SCALE
OWNS = Owns("LR", {Lay.CH_CHAN33: CH33_BITS}, ())


def tilt_about_y(degrees: float) -> np.ndarray:
    """Antenna-to-body rotation tilting the antenna by ``degrees`` about body Y, turning
    antenna -X toward body -Z: v_body = M @ v_ant, M @ (-1, 0, 0) = (-cos a, 0, -sin a)."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])


def velocity_beams(cone: float = VEL_CONE, azimuths=VEL_AZIMUTHS) -> np.ndarray:
    """The velocity beams' unit vectors in antenna axes (rows)."""
    c, s = math.cos(cone), math.sin(cone)
    return np.array([[-c, s * math.cos(a), s * math.sin(a)] for a in azimuths])


def _small_rotation(ry: float, rz: float) -> np.ndarray:
    """The rotation by small angles about Y then Z (exact, not linearised)."""
    cy, sy, cz, sz = math.cos(ry), math.sin(ry), math.cos(rz), math.sin(rz)
    my = np.array([[cy, 0.0, sy], [0.0, 1.0, 0.0], [-sy, 0.0, cy]])
    mz = np.array([[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]])
    return mz @ my


class LandingRadar:
    """The LM landing radar on a machine (the device protocol, docs/radar.md)."""

    OWNS = OWNS
    WATCH = (Lay.CH_CHAN12,)

    def __init__(self, machine, *, rng=None, position: int = 1, position1=None, position2=None,
                 travel_s: float = TRAVEL_S, powered: bool = True,
                 low_scale_below: float = LOW_SCALE_BELOW):
        if position not in (1, 2):
            raise ValueError(f"LR antenna position {position!r}: 1 or 2")
        self.machine = machine
        self.rng = rng
        self.mount = {
            1: tilt_about_y(POS1_TILT) if position1 is None else np.asarray(position1, float),
            2: np.eye(3) if position2 is None else np.asarray(position2, float)}
        if rng is not None:
            self.boresight = rng.normal(0.0, BORESIGHT_SIGMA, 2)
            self.misalign = _small_rotation(*self.boresight)
        else:
            self.boresight = np.zeros(2)
            self.misalign = np.eye(3)
        self.travel_mct = int(round(float(travel_s) * Lay.MCT_PER_SECOND))
        self.powered = bool(powered)
        self.low_scale_below = float(low_scale_below)
        self.position = position          # where the antenna is (or last was)
        self.target = position            # where it is going
        self.arrive = None                # MCT it gets there (None: not moving)
        self.ch12 = int(machine.chan[Lay.CH_CHAN12])
        self.slant = None                 # m along the altitude beam (None: no good range)
        self.v_ant = None                 # m/s, antenna axes (None: no good velocity)
        self.low_scale = False
        self.beams = velocity_beams()
        self._command(self.ch12, machine.mct)
        self._discretes()

    # -- geometry -------------------------------------------------------------------------
    def antenna_to_body(self, position: int | None = None) -> np.ndarray:
        """v_body = M @ v_antenna in a position (default: the present one)."""
        return self.mount[self.position if position is None else position] @ self.misalign

    @property
    def moving(self) -> bool:
        return self.arrive is not None

    def set_power(self, on: bool) -> None:
        self.powered = bool(on)
        if not on:
            self.slant = self.v_ant = None
        self._discretes()

    # -- the protocol ---------------------------------------------------------------------
    def channel_written(self, ch: int, value: int, mct: int) -> None:
        if ch == Lay.CH_CHAN12:
            self._command(int(value), mct)
            self._discretes()

    def _command(self, value: int, mct: int) -> None:
        self.ch12 = value
        want = 2 if value & CH12_POS2 else 1
        if want != self.target:
            self.target = want
            self.arrive = int(mct) + self.travel_mct
            self.slant = self.v_ant = None
        self._arrive(mct)

    def _arrive(self, mct: int) -> None:
        if self.arrive is not None and mct >= self.arrive:
            self.position, self.arrive = self.target, None

    def update(self, truth) -> None:
        now = int(truth.mct)
        if int(self.machine.chan[Lay.CH_CHAN12]) != self.ch12:   # GOJAM zeroes channel 12
            self._command(int(self.machine.chan[Lay.CH_CHAN12]), now)
        self._arrive(now)
        self._measure(truth)
        self._discretes()

    def next_event(self):
        return self.arrive

    def service(self, mct: int) -> None:
        self._arrive(mct)
        self._discretes()

    # -- the radar ------------------------------------------------------------------------
    def _measure(self, truth) -> None:
        self.slant = self.v_ant = None
        if not self.powered or self.moving or truth.terrain is None:
            return
        m_ab = self.antenna_to_body()
        p = truth.r_sel

        def ray(d_ant):
            d_sel = truth.body_to_sel(m_ab @ d_ant)
            return truth.terrain.ray(p, d_sel, RANGE_MAX)

        s = ray(ALT_BEAM)
        if s is not None and RANGE_MIN <= s <= RANGE_MAX:
            self.slant = float(s)
            self.low_scale = self.slant < self.low_scale_below
        if all(ray(b) is not None for b in self.beams):
            v_body = np.asarray(truth.cbi, dtype=float) @ truth.v_surface
            v_ant = m_ab.T @ v_body
            if float(np.linalg.norm(v_ant)) <= VEL_MAX:
                self.v_ant = v_ant

    @property
    def range_good(self) -> bool:
        return self.slant is not None

    @property
    def velocity_good(self) -> bool:
        return self.v_ant is not None

    def read_word(self, select: int) -> int:
        """The 15-bit word for a select code (4, 5, 6 velocity X, Y, Z; 7 altitude);
        0 while that datum is not good."""
        if select == LR_ALT:
            if self.slant is None:
                return 0
            r = self.slant
            if self.rng is not None:
                r += self.rng.normal(0.0, percent_sigma(r, RANGE_FLOOR))
            return quantise(r / (ALT_LSB_LOW if self.low_scale else ALT_LSB_HIGH))
        if select in (LR_VX, LR_VY, LR_VZ):
            if self.v_ant is None:
                return 0
            i = select - LR_VX
            v = float(self.v_ant[i])
            if self.rng is not None:
                v += self.rng.normal(0.0, percent_sigma(v, VEL_FLOOR))
            return quantise(VEL_BIAS + v / VEL_LSB[i])
        return 0

    def _discretes(self) -> None:
        absent = CH33_BITS
        if not self.moving:
            absent &= ~(CH33_POS1 if self.position == 1 else CH33_POS2)
        if self.slant is not None:
            absent &= ~CH33_RANGE_GOOD
        if self.v_ant is not None:
            absent &= ~CH33_VEL_GOOD
        if self.low_scale:
            absent &= ~CH33_LOW_SCALE
        self.machine.set_input(Lay.CH_CHAN33, absent, CH33_BITS)
