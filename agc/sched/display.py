"""T4RUPT's display half, native (REF §8 "T4RUPT"): every 120 ms one pending DSPTAB entry goes
to the DSKY relays on channel 10.

DSPTAB +0..+10 hold the relay data (bits 11-1: the flag bit and two 5-bit digit codes) of rows
11..1, stored complemented while they wait to be sent (the flight convention: a negative entry
is pending); DSPTAB +11D is the lamp word of row 12 (PROG, ...), with bit 15 marking a change
to send.  The rest of T4RUPT's work in the flight rope (PRO key, IMU and RCS
monitors) belongs to the programs that need it.
"""

from __future__ import annotations

from .. import layout as Lay
from . import cells as C
from .base import M15, Service

T4_REARM = 0o37764      # 16372: the next T4RUPT 120 ms on
T4_RELAY = 0o37776      # 16382: 20 ms after a relay word went out


class Display(Service):
    SERVICES = ("T4RUPT",)

    def clear(self) -> None:
        """Fresh start: every row blank and to be sent, every lamp off."""
        for i in range(11):
            self.set_e(C.DSPTAB + i, M15)  # blank (data 0), to be sent
        self.set_e(C.DSPTAB + 11, 0o40000)

    def start(self) -> None:
        """After a restart: re-send everything, arm T4RUPT."""
        for i in range(11):
            w = self.e(C.DSPTAB + i)
            if not w & 0o40000:
                self.set_e(C.DSPTAB + i, ~w & M15)
        self.set_e(C.DSPTAB + 11, self.e(C.DSPTAB + 11) | 0o40000)
        self.set_e(Lay.TIME4, T4_REARM)

    pinball = None  # the PINBALL service, for its once-a-second monitor displays

    def T4RUPT(self) -> None:
        """From the T4RUPT lead-in (A = the interrupted BBANK)."""
        self.set_e(C.BANKRUPT, self.a15() | self.superbank_bits())
        if self.pinball is not None:
            self.pinball.tick()
        sent = self._send_one()
        self.set_e(Lay.TIME4, T4_RELAY if sent else T4_REARM)
        self.charge(45 if sent else 30)
        self.resume_noq()

    def _send_one(self) -> bool:
        lamps = self.e(C.DSPTAB + 11)
        if lamps & 0o40000:
            self.set_e(C.DSPTAB + 11, lamps & 0o37777)
            self._out((0o14 << 11) | (lamps & 0o3777))
            return True
        for i in range(11):
            w = self.e(C.DSPTAB + i)
            if w & 0o40000:
                w = ~w & 0o3777
                self.set_e(C.DSPTAB + i, w)
                self._out(((11 - i) << 11) | w)
                return True
        return False

    def _out(self, word: int) -> None:
        self.m.chan[0o10] = word
        self.m.st[Lay.S_OUT10 + ((word >> 11) & 0o17)] = word
