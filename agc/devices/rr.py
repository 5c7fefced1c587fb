"""The rendezvous radar (RR): range and range-rate words, gimbal angles through CDUT/CDUS.

R-446 1.2.8 (digest §1.8): an X-band monopulse radar tracking the CSM's transponder from
400 n.mi. down to 50 ft, measuring range, range rate and the line-of-sight angles; two gimbal
axes read through two CDUs; the LGC points it (designate) and reads three discretes.

- **Gimbals** (Luminary RRNB): the line of sight in LM navigation-base axes is
  (sin S cos T, -sin T, cos S cos T), T the trunnion angle (CDUT, cell 035), S the shaft angle
  (CDUS, 036).  Given a line of sight, T = asin(-y) in [-90°, 90°] and S = atan2(x, z).
- **CDUs** (REF §2, §5): 15-bit two's-complement angles (2^15 counts = 360°), changes sent as
  PCDU/MCDU pulses at the fast rate, exactly as the IMU's CDUs (``imu.counts``,
  ``imu.CDU_INTERVAL``).  Channel 12 bit 1 zeroes the RR CDUs: while it is set the CDU sends
  nothing and its count is 0 (the program clears the cells); on release it counts up to the
  true angles, which arrive as a pulse train.
- **Auto track** (channel 12 bit 14): with the target inside the beam (BEAM_HALF_ANGLE of the
  boresight) and within Table 1.3's limits (50 ft to 400 n.mi., |Rdot| <= 4900 ft/s), the
  antenna locks on and then follows the line of sight; data good is set while locked.
- **Designate** (channel 12 bit 2 enables the error counters): the net POUT - MOUT of the
  output counters CDUTCMD (053) / CDUSCMD (054), as the drive hardware leaves them in
  ``machine.dout[cell, 0]``, accumulates in each CDU's error counter (held within ±384), and
  the counter drives the gimbal *rate*, DESIGNATE_K per count.  Luminary's designate gain
  RDESGAIN = .53624 turns an angle error (scaled at 4 rad) into a pulse count (scaled at 2^14):
  N = .53624 * 2^12 * err = 2196.4 err pulses, meant to null half the error in the 0.5 s
  designate cycle, so N * K * 0.5 s = err / 2 gives K = 1/2196.4 rad/s = 4.553e-4 rad/s a count.
  The rate is held within MAX_RATE (a choice, 10°/s; the ±384 limit alone gives 10.02°/s).
  The error counter clears when bit 2 drops.  Locked, the antenna ignores designate.
- **Words** (Luminary CONTROLLED CONSTANTS): range, low scale RANGCONV = 2.859024 m (9.38 ft) a
  count, high scale 8 times that (75.04 ft); the radar is in low scale below
  LOW_SCALE_BELOW (a choice, 50 n.mi.; low scale reaches 2^15 * 9.38 ft = 50.6 n.mi.).
  Range rate: count = 17000 (RDOTBIAS) + Rdot / (-0.19135344 m/s) (RDOTCONV = -0.0019135344
  m/cs a count, -0.6278 ft/s), Rdot positive opening.  Words are clamped to 0..2^15-1; with no
  lock the words are 0.
- **Discretes** (REF §6; inverted, 0 = present): channel 33 bit 2 RR auto-power (on and in
  LGC mode), bit 3 range low scale, bit 4 data good; channel 30 bit 7 RR CDU fail.
- **Fault** ``cdu_flood=RATE``: the Apollo 11 phase-mismatch failure: CDUT and CDUS each
  receive a continuous stream of RATE pulses a second on top of normal behaviour, alternately
  PCDU and MCDU (the angle dithers by one count and does not run away).  The stream is queued
  up to FLOOD_AHEAD MCT (20 ms) ahead of the machine, topped up when less than half of that
  is left, as rows whose first pulse is due at its exact time on a running float clock (the
  fractions carry), so the count per counter over any interval is RATE times it to within a
  few pulses, and exact in total; ``next_event`` returns before the queued stream runs out.
- **Errors** (only with ``rng``; Table 1.3 3σ figures read as 3σ of zero-mean Gaussians):
  range σ = (1% R + 5 ft)/3 and range rate σ = (1% |Rdot| + 1 ft/s)/3, drawn afresh for
  each word read; angle noise σ = 3 mr/3 = 1 mr on each CDU axis, drawn at each update; a fixed
  angle bias on each CDU axis drawn once, σ = 15 mr/3 = 5 mr clipped to ±15 mr ("15 mr max").
  With ``rng=None`` the words and angles are the exact truth, rounded to the nearest count.
  ``errors="an1.3"`` takes AN-1.3's PGNCS rendezvous-radar model (§5.5.2.3, 1σ) instead:
  range noise max(0.33 % R, 27 ft) and a bias drawn once, 170 ft beyond 50.8 n.mi. and 27 ft
  inside; range-rate noise max(0.43 % |Rdot|, 0.43 ft/s) and a 0.33 ft/s bias; line-of-sight
  noise 1.7 mr at 400 n.mi. falling to 1 mr at 200, 1 mr to 5 n.mi., rising to 3.7 mr at 1 n.mi.
  and 3.7 mr below, and a 5 mr bias on each axis.
"""

from __future__ import annotations

import math

import numpy as np

from .. import layout as Lay
from .imu import CDU_COUNTS, CDU_INTERVAL, counts
from .owners import Owns
from .radar import FT, NMI, RR_RANGE, RR_RDOT, percent_sigma, quantise

RANGE_LSB_LOW = 2.859024            # m a count, low scale (RANGCONV)
RANGE_LSB_HIGH = 8 * RANGE_LSB_LOW  # m a count, high scale
RDOT_BIAS = 17000                   # RDOTBIAS
RDOT_LSB = -0.19135344              # m/s a count (RDOTCONV, m/cs, times 100)
LOW_SCALE_BELOW = 50.0 * NMI        # m (a choice)
RANGE_MIN, RANGE_MAX = 50.0 * FT, 400.0 * NMI    # Table 1.3
RDOT_MAX = 4900.0 * FT                           # m/s, Table 1.3
BEAM_HALF_ANGLE = math.radians(2.0)              # a choice
RDESGAIN = 0.53624
DESIGNATE_K = 1.0 / (RDESGAIN * 4096.0)          # rad/s an error-counter count (4.553e-4)
ERROR_LIMIT = 384
MAX_RATE = math.radians(10.0)                    # rad/s (a choice)
RANGE_FLOOR, RDOT_FLOOR = 5.0 * FT, 1.0 * FT     # Table 1.3 "1% ± 5 ft", "1% ± 1 fps"
ANGLE_SIGMA = 0.003 / 3.0                        # rad (3 mr 3σ)
BIAS_SIGMA, BIAS_MAX = 0.015 / 3.0, 0.015        # rad (15 mr max)
FLOOD_AHEAD = 1707                               # MCT (20 ms) of flood queued ahead
ERROR_MODELS = ("table1.3", "an1.3")
# AN-1.3 §5.5.2.3, 1σ
AN13_RANGE_FRACTION, AN13_RANGE_FLOOR = 0.0033, 27.0 * FT
AN13_RANGE_BIAS_FAR, AN13_RANGE_BIAS_NEAR, AN13_BIAS_SWITCH = 170.0 * FT, 27.0 * FT, 50.8 * NMI
AN13_RDOT_FRACTION, AN13_RDOT_FLOOR, AN13_RDOT_BIAS = 0.0043, 0.43 * FT, 0.33 * FT
AN13_LOS_BIAS = 0.005
AN13_LOS_NOISE = ((1.0 * NMI, 0.0037), (5.0 * NMI, 0.001), (200.0 * NMI, 0.001),
                  (400.0 * NMI, 0.0017))       # (range, sigma) knots, linear between


def an13_los_sigma(range_m: float) -> float:
    """AN-1.3's line-of-sight noise (rad, 1σ) at a range."""
    knots = AN13_LOS_NOISE
    if range_m <= knots[0][0]:
        return knots[0][1]
    for (r0, s0), (r1, s1) in zip(knots, knots[1:]):
        if range_m <= r1:
            return s0 + (s1 - s0) * (range_m - r0) / (r1 - r0)
    return knots[-1][1]

CH12_ZERO_CDU, CH12_ERROR_ENABLE, CH12_AUTO_TRACK = 0o1, 0o2, 0o20000
CH33_AUTO_POWER, CH33_LOW_SCALE, CH33_DATA_GOOD = 0o2, 0o4, 0o10
CH33_BITS = CH33_AUTO_POWER | CH33_LOW_SCALE | CH33_DATA_GOOD
CH30_CDU_FAIL = 0o100
CELLS = (Lay.CDUT, Lay.CDUS)
CMDS = (Lay.CDUTCMD, Lay.CDUSCMD)
PCDU, MCDU = Lay.SEQ_CODES["PCDU"], Lay.SEQ_CODES["MCDU"]

OWNS = Owns("RR", {Lay.CH_CHAN33: CH33_BITS, Lay.CH_CHAN30: CH30_CDU_FAIL}, CELLS)


def line_of_sight(trunnion: float, shaft: float) -> np.ndarray:
    """The antenna boresight in navigation-base axes for gimbal angles T, S (rad)."""
    ct = math.cos(trunnion)
    return np.array([math.sin(shaft) * ct, -math.sin(trunnion), math.cos(shaft) * ct])


def gimbal_angles(los_body) -> tuple[float, float]:
    """(trunnion, shaft) (rad) that point the antenna along a body-axes direction."""
    u = np.asarray(los_body, dtype=float)
    u = u / float(np.linalg.norm(u))
    return math.asin(max(-1.0, min(1.0, -u[1]))), math.atan2(u[0], u[2])


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


class RendezvousRadar:
    """The LM rendezvous radar on a machine (the device protocol, docs/radar.md)."""

    OWNS = OWNS
    WATCH = (Lay.CH_CHAN12,)

    def __init__(self, machine, *, rng=None, trunnion: float = 0.0, shaft: float = 0.0,
                 powered: bool = True, cdu_fail: bool = False, cdu_flood: float = 0.0,
                 low_scale_below: float = LOW_SCALE_BELOW,
                 beam_half_angle: float = BEAM_HALF_ANGLE, max_rate: float = MAX_RATE,
                 errors: str = "table1.3"):
        if errors not in ERROR_MODELS:
            raise ValueError(f"RR errors {errors!r}: one of {', '.join(ERROR_MODELS)}")
        self.machine = machine
        self.rng = rng
        self.model = errors
        self.trunnion, self.shaft = float(trunnion), float(shaft)   # true antenna angles
        self.powered, self.cdu_fail = bool(powered), bool(cdu_fail)
        self.low_scale_below = float(low_scale_below)
        self.beam_half_angle = float(beam_half_angle)
        self.max_rate = float(max_rate)
        self.cdu = [0, 0]                 # CDUT, CDUS counts once the queued pulses are in
        self.error = [0, 0]               # the error counters (trunnion, shaft)
        self._seen = [int(machine.dout[c, 0]) for c in CMDS]
        self.ch12 = int(machine.chan[Lay.CH_CHAN12])
        self.locked = False
        self.range = None                 # m, while locked
        self.rdot = None                  # m/s, while locked
        self.low_scale = False
        self.last_mct = machine.mct
        self.range_bias = {True: 0.0, False: 0.0}    # far (beyond 50.8 n.mi.), near
        self.rdot_bias = 0.0
        if rng is not None and errors == "an1.3":
            self.bias = rng.normal(0.0, AN13_LOS_BIAS, 2)
            self.range_bias = {True: float(rng.normal(0.0, AN13_RANGE_BIAS_FAR)),
                               False: float(rng.normal(0.0, AN13_RANGE_BIAS_NEAR))}
            self.rdot_bias = float(rng.normal(0.0, AN13_RDOT_BIAS))
        elif rng is not None:
            self.bias = np.clip(rng.normal(0.0, BIAS_SIGMA, 2), -BIAS_MAX, BIAS_MAX)
        else:
            self.bias = np.zeros(2)
        # the flood: next pulse time (float MCT), its kind parity, pulses queued per counter
        self.flood_rate = 0.0
        self._flood_next = None
        self._flood_parity = 0
        self.flood_queued = {c: 0 for c in CELLS}
        self.set_flood(cdu_flood)
        self._discretes()

    # -- crew and fault switches ------------------------------------------------------------
    def set_power(self, on: bool) -> None:
        self.powered = bool(on)
        if not on:
            self.locked = False
        self._discretes()

    def set_cdu_fail(self, on: bool) -> None:
        self.cdu_fail = bool(on)
        self._discretes()

    def set_flood(self, rate: float) -> None:
        """Start (rate > 0, pulses a second per counter) or stop the CDU pulse flood."""
        self.flood_rate = max(0.0, float(rate or 0.0))
        self._flood_next = None
        if self.flood_rate > 0:
            self._flood(self.machine.mct)

    # -- the protocol ---------------------------------------------------------------------
    def channel_written(self, ch: int, value: int, mct: int) -> None:
        if ch == Lay.CH_CHAN12:
            self._channel12(int(value), mct)
            self._discretes()

    def _channel12(self, value: int, mct: int) -> None:
        old, self.ch12 = self.ch12, value
        if value & CH12_ZERO_CDU and not old & CH12_ZERO_CDU:
            self._cancel_pulses()
            self.cdu = [0, 0]
            self._flood_next = None
        if not value & CH12_ZERO_CDU and old & CH12_ZERO_CDU:
            self._flood_next = None           # the flood resumes from the release
        if not value & CH12_ERROR_ENABLE:
            self.error = [0, 0]
        if not value & CH12_AUTO_TRACK:
            self.locked = False

    def update(self, truth) -> None:
        m = self.machine
        now = int(truth.mct)
        self._channel12(int(m.chan[Lay.CH_CHAN12]), now)   # GOJAM zeroes channel 12 silently
        dt = max(0, now - self.last_mct) / Lay.MCT_PER_SECOND
        self.last_mct = now
        # designate: the error counters held over the interval drive the gimbal rates
        if not self.locked and self.ch12 & CH12_ERROR_ENABLE and dt > 0:
            rt = max(-self.max_rate, min(self.max_rate, self.error[0] * DESIGNATE_K))
            rs = max(-self.max_rate, min(self.max_rate, self.error[1] * DESIGNATE_K))
            self.trunnion = _wrap(self.trunnion + rt * dt)
            self.shaft = _wrap(self.shaft + rs * dt)
        for i, cell in enumerate(CMDS):
            seen = int(m.dout[cell, 0])
            if self.ch12 & CH12_ERROR_ENABLE:
                e = self.error[i] + seen - self._seen[i]
                self.error[i] = max(-ERROR_LIMIT, min(ERROR_LIMIT, e))
            self._seen[i] = seen
        self._track(truth)
        self._send_angles()
        self._flood(now)
        self._discretes()

    def next_event(self):
        """While flooding: the MCT by which the queued stream needs topping up."""
        if self._flood_next is None:
            return None
        return int(math.ceil(self._flood_next - FLOOD_AHEAD / 2))

    def service(self, mct: int) -> None:
        self._flood(mct)

    # -- the radar ------------------------------------------------------------------------
    def _track(self, truth) -> None:
        self.range = self.rdot = None
        if not self.powered or truth.target_r is None:
            self.locked = False
            return
        u = np.asarray(truth.target_r, dtype=float) - np.asarray(truth.r, dtype=float)
        rng_m = float(np.linalg.norm(u))
        if rng_m <= 0:
            self.locked = False
            return
        u /= rng_m
        tv = np.zeros(3) if truth.target_v is None else np.asarray(truth.target_v, dtype=float)
        rdot = float(u @ (tv - np.asarray(truth.v, dtype=float)))
        los = np.asarray(truth.cbi, dtype=float) @ u
        in_limits = RANGE_MIN <= rng_m <= RANGE_MAX and abs(rdot) <= RDOT_MAX
        if self.ch12 & CH12_AUTO_TRACK and in_limits:
            if not self.locked:
                c = float(np.clip(line_of_sight(self.trunnion, self.shaft) @ los, -1.0, 1.0))
                self.locked = math.acos(c) <= self.beam_half_angle
        else:
            self.locked = False
        if self.locked:
            self.trunnion, self.shaft = gimbal_angles(los)
            self.range, self.rdot = rng_m, rdot
            self.low_scale = rng_m < self.low_scale_below

    @property
    def data_good(self) -> bool:
        return self.locked

    def read_word(self, select: int) -> int:
        """The 15-bit word for a radar select code (1 range, 2 range rate); 0 without lock."""
        if not self.locked or self.range is None:
            return 0
        an13 = self.model == "an1.3"
        if select == RR_RANGE:
            r = self.range
            if self.rng is not None and an13:
                r += self.range_bias[r > AN13_BIAS_SWITCH] + self.rng.normal(
                    0.0, max(AN13_RANGE_FRACTION * r, AN13_RANGE_FLOOR))
            elif self.rng is not None:
                r += self.rng.normal(0.0, percent_sigma(r, RANGE_FLOOR))
            return quantise(r / (RANGE_LSB_LOW if self.low_scale else RANGE_LSB_HIGH))
        if select == RR_RDOT:
            rd = self.rdot
            if self.rng is not None and an13:
                rd += self.rdot_bias + self.rng.normal(
                    0.0, max(AN13_RDOT_FRACTION * abs(rd), AN13_RDOT_FLOOR))
            elif self.rng is not None:
                rd += self.rng.normal(0.0, percent_sigma(rd, RDOT_FLOOR))
            return quantise(RDOT_BIAS + rd / RDOT_LSB)
        return 0

    def cdu_angles(self) -> tuple[float, float]:
        """The angles the CDUs read now (true + bias + noise), rad."""
        t = self.trunnion + self.bias[0]
        s = self.shaft + self.bias[1]
        if self.rng is not None:
            sigma = ANGLE_SIGMA
            if self.model == "an1.3":
                sigma = an13_los_sigma(self.range) if self.range is not None else AN13_LOS_NOISE[-1][1]
            t += self.rng.normal(0.0, sigma)
            s += self.rng.normal(0.0, sigma)
        return t, s

    # -- counters and discretes -------------------------------------------------------------
    def _send_angles(self) -> None:
        if self.ch12 & CH12_ZERO_CDU:
            return
        m = self.machine
        for i, angle in enumerate(self.cdu_angles()):
            target = counts(angle)
            diff = (target - self.cdu[i]) % CDU_COUNTS
            if diff > CDU_COUNTS // 2:
                diff -= CDU_COUNTS
            if diff:
                m.queue_counter(CELLS[i], PCDU if diff > 0 else MCDU, abs(diff),
                                interval=CDU_INTERVAL)
                self.cdu[i] = target

    def _flood(self, now: int) -> None:
        if self.flood_rate <= 0 or self.ch12 & CH12_ZERO_CDU:
            self._flood_next = None
            return
        if self._flood_next is None:
            self._flood_next = float(now)      # (re)start now; a late call still catches up
        if self._flood_next - now > FLOOD_AHEAD / 2:
            return                             # enough queued: refill in chunks of >= 10 ms
        horizon = now + FLOOD_AHEAD
        spacing = Lay.MCT_PER_SECOND / self.flood_rate
        n = int(math.ceil((horizon - self._flood_next) / spacing))
        if n <= 0:
            return
        t0, p = self._flood_next, self._flood_parity
        # pulse j (0..n-1) at t0 + j*spacing, PCDU when (p + j) is even, else MCDU
        first = {PCDU: 0 if p == 0 else 1, MCDU: 1 if p == 0 else 0}
        interval = max(0, int(round(2 * spacing)) - 2)   # less its own MCT and a boundary
        for kind, j0 in first.items():
            k = (n - j0 + 1) // 2
            if k <= 0:
                continue
            for cell in CELLS:
                self.machine.queue_counter(cell, kind, k, at=int(round(t0 + j0 * spacing)),
                                           interval=interval)
        for cell in CELLS:
            self.flood_queued[cell] += n
        self._flood_next = t0 + n * spacing
        self._flood_parity = (p + n) % 2

    def _cancel_pulses(self) -> None:
        q = self.machine.ctrq
        rows = np.isin(q[:, Lay.Q_CTR], CELLS)
        q[rows, Lay.Q_COUNT] = 0

    def _discretes(self) -> None:
        absent = 0
        if not self.powered:
            absent |= CH33_AUTO_POWER
        if not self.low_scale:
            absent |= CH33_LOW_SCALE
        if not self.locked:
            absent |= CH33_DATA_GOOD
        self.machine.set_input(Lay.CH_CHAN33, absent, CH33_BITS)
        self.machine.set_input(Lay.CH_CHAN30, CH30_CDU_FAIL if not self.cdu_fail else 0,
                               CH30_CDU_FAIL)
