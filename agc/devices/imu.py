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

The device owns the counter cells CDUX, CDUY, CDUZ and PIPAX, PIPAY, PIPAZ.
"""

from __future__ import annotations

import math

import numpy as np

from .. import layout as Lay

CDU_COUNTS = 1 << 15
CDU_LSB = 2 * math.pi / CDU_COUNTS          # rad a count
PIPA_WEIGHT = 0.01                          # m/s a pulse (LM)
CDU_INTERVAL = 12                           # MCT between pulses (+1 each: 13 MCT, 6564/s)
OWNS = (Lay.CDUX, Lay.CDUY, Lay.CDUZ, Lay.PIPAX, Lay.PIPAY, Lay.PIPAZ)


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


class Imu:
    """The IMU's CDUs and PIPAs on an LGC (anything with ``.machine``)."""

    def __init__(self, lgc, *, pipa_weight: float = PIPA_WEIGHT):
        self.lgc = lgc
        self.weight = pipa_weight
        self.cdu = [0, 0, 0]                  # counts sent so far (CDUX, CDUY, CDUZ)
        self.residual = np.zeros(3)           # sensed velocity not yet sent (m/s)
        self.pulses_sent = np.zeros(3, dtype=np.int64)

    def update(self, cbs: np.ndarray, dv_sm=(0.0, 0.0, 0.0)) -> None:
        """The attitude now (stable member to body) and the velocity sensed since the last
        update, along the stable-member axes (m/s): queue the pulses that bring the counters
        there."""
        m = self.lgc.machine
        oga, iga, mga = gimbal_angles(np.asarray(cbs, dtype=float))
        for i, (cell, angle) in enumerate(((Lay.CDUX, oga), (Lay.CDUY, iga), (Lay.CDUZ, mga))):
            target = counts(angle)
            diff = (target - self.cdu[i]) % CDU_COUNTS
            if diff > CDU_COUNTS // 2:
                diff -= CDU_COUNTS
            if diff:
                m.queue_counter(cell, "PCDU" if diff > 0 else "MCDU", abs(diff),
                                interval=CDU_INTERVAL)
                self.cdu[i] = target
        self.residual += np.asarray(dv_sm, dtype=float) / self.weight
        for i, cell in enumerate((Lay.PIPAX, Lay.PIPAY, Lay.PIPAZ)):
            n = int(math.trunc(self.residual[i]))
            if n:
                m.queue_counter(cell, "PINC" if n > 0 else "MINC", abs(n), interval=0)
                self.residual[i] -= n
                self.pulses_sent[i] += n

    def busy(self) -> bool:
        """Pulses still waiting in the counter queue."""
        return self.lgc.machine.pending_counts() > 0
