"""The LGC's output-counter drive: channel 14's activity bits send DINC pulse trains.

When the program sets a drive bit of channel 14 (REF §6), the LGC's own hardware empties the
matching output counter one DINC at a time (REF §5): each DINC steps the counter toward zero
and emits a POUT (it was positive) or MOUT (negative), which travel to the device on the other
end; at zero the DINC emits ZOUT, the train ends and the hardware clears the activity bit, so a
program that wants another train writes the counter and sets the bit again (Luminary's THRUST
and GYROCMD code does exactly that).  The devices read the net POUT - MOUT count the machine
records in ``dout[counter, 0]``.

| ch14 bit | counter | goes to |
|---|---|---|
| 3 | ALTM | altitude / altitude-rate meter |
| 4 | THRUST | descent engine throttle (DECA) |
| 10 | GYROCMD | IMU gyro torquing |
| 11, 12 | CDUSCMD, CDUTCMD | RR shaft, trunnion |
| 13, 14, 15 | CDUZCMD, CDUYCMD, CDUXCMD | IMU CDU error counters |

The trains run at about 3,200 pulses a second (FRATE in Luminary's throttle code is 32 per
centisecond, its gyro timing 3,200/s): one pulse every 26 MCT after the previous one was
serviced, so 27 MCT apart plus the wait for an instruction boundary.  This is LGC hardware, so
it owns no input bits; it drives only channel 14's activity bits back to 0.
"""

from __future__ import annotations

from .. import layout as Lay
from .owners import Owns

DRIVES = {  # channel 14 bit mask -> output counter
    0o4: Lay.ALTM,
    0o10: Lay.THRUST,
    0o1000: Lay.GYROCMD,
    0o2000: Lay.CDUSCMD,
    0o4000: Lay.CDUTCMD,
    0o10000: Lay.CDUZCMD,
    0o20000: Lay.CDUYCMD,
    0o40000: Lay.CDUXCMD,
}
BIT_OF = {c: b for b, c in DRIVES.items()}
INTERVAL = 26                      # MCT after a serviced pulse (about 3,200/s)
DINC = Lay.SEQ_CODES["DINC"]
OWNS = Owns("output drive", {}, ())


def magnitude(word: int) -> int:
    """How many DINCs empty a counter holding ``word`` (ones' complement, ±0 = none)."""
    word &= 0o77777
    return (word ^ 0o77777) if word & 0o40000 else word


class OutputDrive:
    """Channel 14's pulse trains on one machine (the device protocol of docs/devices.md)."""

    OWNS = OWNS
    WATCH = (Lay.CH_CHAN14,)

    def __init__(self, machine, **_):
        self.machine = machine
        self.active: dict[int, int] = {}     # counter -> ZOUT count when its train started

    def channel_written(self, ch: int, value: int, mct: int) -> None:
        self._finish_done()          # a train that reached zero before this write is over
        for bit, ctr in DRIVES.items():
            if value & bit and ctr not in self.active:
                self._start(ctr)

    def _finish_done(self) -> list[int]:
        m = self.machine
        done = [c for c, z in self.active.items() if int(m.dout[c, 1]) > z]
        for c in done:
            self._cancel(c)
        return done

    def _start(self, ctr: int) -> None:
        m = self.machine
        self.active[ctr] = int(m.dout[ctr, 1])
        # the pulses that empty it, and one more for the ZOUT that ends the train
        m.queue_counter(ctr, DINC, magnitude(int(m.mem[ctr])) + 1, interval=INTERVAL)

    def update(self, truth=None) -> None:
        self.poll()

    def poll(self) -> None:
        """End the trains that reached zero; keep going the ones a program refilled."""
        m = self.machine
        for ctr in self._finish_done():
            m.chan[Lay.CH_CHAN14] &= ~BIT_OF[ctr] & 0o77777
        for ctr in list(self.active):
            if not m.chan[Lay.CH_CHAN14] & BIT_OF[ctr]:   # the program stopped it (or GOJAM)
                self._cancel(ctr)
            elif not self._queued(ctr):                   # refilled mid-train: keep going
                self._start(ctr)

    def _queued(self, ctr: int) -> bool:
        q = self.machine.ctrq
        return bool(((q[:, Lay.Q_CTR] == ctr) & (q[:, Lay.Q_KIND] == DINC)
                     & (q[:, Lay.Q_COUNT] > 0)).any())

    def _cancel(self, ctr: int) -> None:
        q = self.machine.ctrq
        rows = (q[:, Lay.Q_CTR] == ctr) & (q[:, Lay.Q_KIND] == DINC)
        q[rows, Lay.Q_COUNT] = 0
        self.active.pop(ctr, None)

    def next_event(self):
        return None

    def service(self, mct: int) -> None:
        self.poll()
