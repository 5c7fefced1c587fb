"""The IMU as a device: gimbal angles to CDU counter pulses, sensed velocity to PIPA pulses.

The plant gives the attitude of the body relative to the stable member (a direction-cosine
matrix) and the velocity change sensed along the stable-member axes; this device turns them
into the counter pulses the LGC sees, through the machine's counter queue, never past it:

- **Gimbals** (R-446 1.2.2): the inner gimbal turns about the stable member's Y axis, the
  middle about Z, the outer about the body's X axis, so body = Rx(OGA) Rz(MGA) Ry(IGA) · SM
  (passive rotations).  The middle gimbal at ±90° is gimbal lock.
- **CDUs** (REF §2, §5): CDUX counts the outer gimbal angle, CDUY the inner, CDUZ the middle,
  as 15-bit two's-complement angles (2^15 counts = 360°); each change arrives as PCDU/MCDU
  pulses at the fast rate, 6400 a second (one every 13 MCT here: 6564/s).
- **PIPAs**: one PINC/MINC pulse per LM pulse weight (1 cm/s, Luminary's KPIP) of sensed
  velocity along each stable-member axis; the remainder is kept for the next update, so the
  counts integrate the truth to within one pulse.

- **CDU drive** (REF §6 channels 12, 14; Luminary IMU MODE SWITCHING): the program puts a
  pulse count in CDUXCMD/CDUYCMD/CDUZCMD and sets channel 14 bits 15/14/13; the output drive
  (agc/devices/drive.py) sends them as POUT/MOUT pulses.  With channel 12 bit 6 (enable the ISS
  error counters) they land in the CDUs' error counters: in coarse align (bit 4) each pulse turns
  a gimbal by 4 CDU counts (Luminary's COARS shifts the angle difference right 2 before
  sending), so the stable member moves and the body stays; otherwise the counter holds an
  attitude error (same weight, clamped at ±384 pulses) that the control model turns into body
  rates (`attitude_error`).  Dropping bit 6 clears the error counters.  Bit 5 zeroes the CDUs:
  while it is set they send nothing and count from zero when it drops.
- **Gyro torquing** (channel 14 bits 6-10, GYROCMD): with the gyro power enabled (bit 6) each
  GYROCMD pulse turns the stable member by 2^-21 revolution (0.618 arc-second) about the
  gyro selected by bits 8, 7 (01 X, 10 Y, 11 Z), negative with bit 9.
- **Errors** (R-446 Table 1.1, 1σ, drawn once from the scenario's seeded generator): PIPA bias
  0.2 cm/s², scale factor 100 ppm, input-axis non-orthogonality 0.1 mr; gyro bias drift 10 meru
  and acceleration-sensitive drift 10 meru/g (1 meru = 0.015°/h).  The acceleration-squared term
  (1 meru/g²) and the acceleration-sensitive scale factor (10 ppm/g) are left out: both stay
  below a count over a landing.
- **Discretes** (channel 30, inverted): IMU operate and stable-member temperature in limits are
  present; cage, CDU fail, IMU fail and turn-on request are absent.

The device owns the counter cells CDUX, CDUY, CDUZ and PIPAX, PIPAY, PIPAZ, and channel 30
bits 9 and 11-15.
"""

from __future__ import annotations

import math

import numpy as np

from .. import layout as Lay
from .owners import IMU as IMU_OWNS

CDU_COUNTS = 1 << 15
CDU_LSB = 2 * math.pi / CDU_COUNTS          # rad a count
PIPA_WEIGHT = 0.01                          # m/s a pulse (LM)
CDU_INTERVAL = 12                           # MCT between pulses (+1 each: 13 MCT, 6564/s)
COARSE_COUNTS = 4                           # CDU counts a coarse-align / error pulse
ERROR_LIMIT = 384                           # pulses the CDU error counter holds
GYRO_PULSE = 2 * math.pi / (1 << 21)        # rad a gyro torquing pulse
MERU = 0.015 / 3600 * math.pi / 180         # rad/s
G_EARTH = 9.80665
CH30_BITS = 0o76400                         # bits 9, 11-15
CH30_PRESENT = 0o40400                      # operate (9) and temperature (15): present (0)
CMD = (Lay.CDUXCMD, Lay.CDUYCMD, Lay.CDUZCMD)
OWNS = IMU_OWNS
assert OWNS.channels[Lay.CH_CHAN30] == CH30_BITS


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def body_from_gimbals(oga: float, iga: float, mga: float) -> np.ndarray:
    """The stable-member-to-body matrix for the gimbal angles (rad)."""
    return rx(oga) @ rz(mga) @ ry(iga)


def gimbal_angles(cbs: np.ndarray) -> tuple[float, float, float]:
    """(outer, inner, middle) gimbal angles (rad) of a stable-member-to-body matrix; the
    middle angle is in [-90°, 90°] (gimbal lock at the ends)."""
    # cbs = Rx(o) Rz(m) Ry(i): row 0 = (cm ci, sm, -cm si)
    mga = math.asin(max(-1.0, min(1.0, cbs[0, 1])))
    iga = math.atan2(-cbs[0, 2], cbs[0, 0])
    oga = math.atan2(-cbs[2, 1], cbs[1, 1])
    return oga, iga, mga


def counts(angle: float) -> int:
    """A CDU's count for an angle (rad): 15-bit two's complement, 2^15 = 360°."""
    return int(round(angle / CDU_LSB)) % CDU_COUNTS


def rotation(axis_vec) -> np.ndarray:
    """The passive DCM of a rotation vector (rad): components in the turned frame."""
    v = np.asarray(axis_vec, dtype=float)
    a = float(np.linalg.norm(v))
    if a == 0.0:
        return np.eye(3)
    k = v / a
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) - math.sin(a) * kx + (1 - math.cos(a)) * (kx @ kx)


def rotation_vector(c: np.ndarray) -> np.ndarray:
    """The rotation vector of a passive DCM (inverse of :func:`rotation`)."""
    cos_a = max(-1.0, min(1.0, (np.trace(c) - 1.0) / 2.0))
    a = math.acos(cos_a)
    w = np.array([c[1, 2] - c[2, 1], c[2, 0] - c[0, 2], c[0, 1] - c[1, 0]]) / 2.0
    s = math.sin(a)
    return w * (a / s) if s > 1e-12 else w


def count_diff(d: int) -> int:
    """A difference of CDU counts, the short way round."""
    d %= CDU_COUNTS
    return d - CDU_COUNTS if d > CDU_COUNTS // 2 else d


class ImuErrors:
    """Table 1.1 errors, drawn once (``rng`` a numpy Generator; scales multiply the sigmas)."""

    def __init__(self, rng, scale: float = 1.0):
        n = lambda sigma: rng.normal(0.0, sigma * scale, 3)   # noqa: E731
        self.bias = n(0.002)                    # m/s^2
        self.sf = n(100e-6)
        off = rng.normal(0.0, 0.1e-3 * scale, 6)
        self.misalign = np.array([[0, off[0], off[1]], [off[2], 0, off[3]], [off[4], off[5], 0]])
        self.drift = n(10 * MERU)               # rad/s
        self.drift_g = n(10 * MERU)             # rad/s per g along each input axis

    def sense(self, dv_sm: np.ndarray, dt: float) -> np.ndarray:
        return (np.eye(3) + np.diag(self.sf) + self.misalign) @ dv_sm + self.bias * dt

    def drift_angle(self, dv_sm: np.ndarray, dt: float) -> np.ndarray:
        return self.drift * dt + self.drift_g * (dv_sm / G_EARTH)


class Imu:
    """The IMU's CDUs, PIPAs, CDU drive and gyro torquing on a machine (the device protocol,
    docs/devices.md).  ``csi``: the stable member's orientation (inertial -> SM DCM)."""

    OWNS = OWNS
    WATCH = (Lay.CH_CHAN12, Lay.CH_CHAN14)

    def __init__(self, machine, *, rng=None, csi=None, errors: bool | float = False,
                 pipa_weight: float = PIPA_WEIGHT):
        self.machine = getattr(machine, "machine", machine)
        self.weight = pipa_weight
        self.csi = np.eye(3) if csi is None else np.array(csi, dtype=float)
        self.cdu = [0, 0, 0]                  # counts sent so far (CDUX, CDUY, CDUZ)
        self.residual = np.zeros(3)           # sensed velocity not yet sent (pulses)
        self.pulses_sent = np.zeros(3, dtype=np.int64)
        self.error_counter = np.zeros(3, dtype=np.int64)   # CDU error counters (pulses)
        self.zeroed = False
        self.errors = ImuErrors(rng, float(errors)) if (errors and rng is not None) else None
        self._seen = {c: 0 for c in CMD + (Lay.GYROCMD,)}
        for c in self._seen:
            self._seen[c] = int(self.machine.dout[c, 0])
        self.machine.set_input(Lay.CH_CHAN30, CH30_PRESENT ^ CH30_BITS, CH30_BITS)

    # -- the device protocol -----------------------------------------------------------------
    def channel_written(self, ch: int, value: int, mct: int) -> None:
        if ch == Lay.CH_CHAN12:
            if not value & 0o40:
                self.error_counter[:] = 0
            zero = bool(value & 0o20)
            if zero and not self.zeroed:
                self.cdu = [0, 0, 0]
            self.zeroed = zero

    def next_event(self):
        return None

    def service(self, mct: int) -> None:
        pass

    def update(self, truth) -> None:
        """Apply the drive and torquing pulses sent since the last update, the drift, then send
        the CDU and PIPA pulses for the truth now."""
        m = self.machine
        ch12, ch14 = int(m.chan[Lay.CH_CHAN12]), int(m.chan[Lay.CH_CHAN14])
        self.channel_written(Lay.CH_CHAN12, ch12, m.mct)   # a GOJAM zeroes it unannounced
        net = []
        for c in CMD:
            now = int(m.dout[c, 0])
            net.append(now - self._seen[c])
            self._seen[c] = now
        g_now = int(m.dout[Lay.GYROCMD, 0])
        gyro, self._seen[Lay.GYROCMD] = g_now - self._seen[Lay.GYROCMD], g_now
        if any(net) and ch12 & 0o40:
            if ch12 & 0o10:                   # coarse align: the gimbals move, the body stays
                cbs = truth.cbi @ self.csi.T
                oga, iga, mga = gimbal_angles(cbs)
                d = [n * COARSE_COUNTS * CDU_LSB for n in net]
                cbs = body_from_gimbals(oga + d[0], iga + d[1], mga + d[2])
                self.csi = cbs.T @ truth.cbi
            else:
                self.error_counter = np.clip(self.error_counter + net, -ERROR_LIMIT, ERROR_LIMIT)
        if gyro and ch14 & 0o40:
            axis = (ch14 >> 6) & 3            # bits 8, 7: 01 X, 10 Y, 11 Z
            if axis:
                turn = np.zeros(3)
                turn[axis - 1] = abs(gyro) * GYRO_PULSE * (-1 if ch14 & 0o400 else 1)
                self.csi = rotation(turn) @ self.csi
        dv = np.zeros(3) if truth.dv is None else np.asarray(truth.dv, dtype=float)
        dv_sm = self.csi @ dv
        if self.errors is not None:
            self.csi = rotation(self.errors.drift_angle(dv_sm, truth.dt)) @ self.csi
            dv_sm = self.errors.sense(dv_sm, truth.dt)
        cbs = truth.cbi @ self.csi.T
        ahead = None
        horizon = int(getattr(truth, "horizon", 0) or 0)
        if horizon > 0:
            # the body turning at its present rate for the next span (SM drift is too slow
            # to matter within one)
            turn = np.asarray(truth.w_body, dtype=float) * (horizon * Lay.MCT_SECONDS)
            ahead = rotation(turn) @ cbs
        self.send(cbs, dv_sm, ahead=ahead, horizon=horizon)

    # -- what the world asks -----------------------------------------------------------------
    def gimbals(self, cbi: np.ndarray) -> tuple[float, float, float]:
        """The true (outer, inner, middle) gimbal angles for the body attitude ``cbi``."""
        return gimbal_angles(cbi @ self.csi.T)

    def attitude_error(self, cbi: np.ndarray):
        """The body-axis rotation (rad) the error counters command, or None when they are off
        (channel 12 bit 6 clear, or coarse align)."""
        ch12 = int(self.machine.chan[Lay.CH_CHAN12])
        if not ch12 & 0o40 or ch12 & 0o10:
            return None
        cbs = cbi @ self.csi.T
        g = gimbal_angles(cbs)
        e = self.error_counter * (COARSE_COUNTS * CDU_LSB)
        want = body_from_gimbals(g[0] + e[0], g[1] + e[1], g[2] + e[2])
        return rotation_vector(want @ cbs.T)

    # -- pulses --------------------------------------------------------------------------------
    def send(self, cbs: np.ndarray, dv_sm=(0.0, 0.0, 0.0), *, ahead=None,
             horizon: int = 0) -> None:
        """The attitude now (stable member to body) and the velocity sensed since the last
        update, along the stable-member axes (m/s): queue the pulses that bring the counters
        there.  ``ahead``: the attitude predicted ``horizon`` MCTs from now (from the body
        rates); the CDU pulses are then spread evenly over that span so that the counters
        turn with the gimbals instead of jumping at each update, as the real CDUs count
        continuously.  Pulses still waiting from the last update are taken back first."""
        m = self.machine
        if not self.zeroed:
            self._take_back()
            now = gimbal_angles(np.asarray(cbs, dtype=float))
            later = now if ahead is None else gimbal_angles(np.asarray(ahead, dtype=float))
            for i, cell in enumerate((Lay.CDUX, Lay.CDUY, Lay.CDUZ)):
                # first catch up with the gimbal at the fast rate, then follow it
                catch = count_diff(counts(now[i]) - self.cdu[i])
                self._queue(cell, catch, m.mct, CDU_INTERVAL)
                follow = count_diff(counts(later[i]) - counts(now[i]))
                if follow:
                    # n pulses a period apart, the last one period before the span ends (a
                    # pulse also waits for an instruction boundary): never late, at most
                    # one count ahead
                    start = abs(catch) * (CDU_INTERVAL + 3)
                    gap = max(CDU_INTERVAL, (horizon - start) // (abs(follow) + 1) - 3)
                    self._queue(cell, follow, m.mct + start + gap, gap)
                self.cdu[i] = (self.cdu[i] + catch + follow) % CDU_COUNTS
        self.residual += np.asarray(dv_sm, dtype=float) / self.weight
        for i, cell in enumerate((Lay.PIPAX, Lay.PIPAY, Lay.PIPAZ)):
            n = int(math.trunc(self.residual[i]))
            if n:
                m.queue_counter(cell, "PINC" if n > 0 else "MINC", abs(n), interval=0)
                self.residual[i] -= n
                self.pulses_sent[i] += n

    def _queue(self, cell: int, n: int, at: int, gap: int) -> None:
        if n:
            self.machine.queue_counter(cell, "PCDU" if n > 0 else "MCDU", abs(n), at=at,
                                       interval=gap)

    def _take_back(self) -> None:
        """Cancel the CDU pulses not yet counted (the device owns these counters, so every
        PCDU/MCDU row on them is its own) and forget them."""
        q = self.machine.ctrq
        for i, cell in enumerate((Lay.CDUX, Lay.CDUY, Lay.CDUZ)):
            rows = (q[:, Lay.Q_CTR] == cell) & (q[:, Lay.Q_COUNT] > 0)
            if not rows.any():
                continue
            for r in np.flatnonzero(rows):
                n = int(q[r, Lay.Q_COUNT])
                sign = 1 if q[r, Lay.Q_KIND] == Lay.SEQ_CODES["PCDU"] else -1
                self.cdu[i] = (self.cdu[i] - sign * n) % CDU_COUNTS
                q[r, Lay.Q_COUNT] = 0

    def busy(self) -> bool:
        """Pulses still waiting in the counter queue."""
        return self.machine.pending_counts() > 0
