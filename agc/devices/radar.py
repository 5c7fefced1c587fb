"""The radar read: channel 13's select code and activity bit, RNRAD and RADARUPT.

How the LGC reads a radar (REF §6 channel 13; Luminary099 RADAR READ INITIALIZATION and
RADAREAD): the program writes the data select code into channel 13 bits 1-3 and sets bit 4,
radar activity (Luminary writes OCT 11, 12, 14, 15, 16, 17: activity + select).  The radar
interface then gathers the selected 15-bit word, shifts it serially into RNRAD (cell 046),
most significant bit first, one SHINC (a 0 bit) or SHANC (a 1 bit) counter pulse per bit
(REF §5), raises RADARUPT (interrupt 9, REF §4) and drops the activity bit; Luminary's
RADARUPT handler takes the word from RNRAD, and RESAMPLE sets bit 4 again for another sample.

| select | data | from |
|---|---|---|
| 1 | RR range | :class:`agc.devices.rr.RendezvousRadar` |
| 2 | RR range rate | " |
| 4, 5, 6 | LR velocity X, Y, Z | :class:`agc.devices.lr.LandingRadar` |
| 7 | LR altitude (slant range) | " |

Bit 3 of the select (4) means the landing radar.  A select of a radar that is not attached
(or a code it does not define, 3) gives a word of 0; select 0 starts no read.

Timing (choices, docs/radar.md): a read starts at the MCT of the channel-13 write that sets
bit 4 (0 -> 1, or a write with bit 4 set while no read is in progress) with a nonzero select;
it completes ``read_ms`` later (default 80 ms).  SHIFT_LEAD MCT before that the interface takes
the radar's current word and queues its 15 pulses BIT_MCT apart through the machine's counter
queue (each pulse steals one MCT, as every counter pulse does); at the due time, once all of
RNRAD's pulses have been serviced, it requests RADARUPT and clears channel 13 bit 4 (if pulses
are still waiting it looks again RETRY_MCT later).  A write that clears bit 4 during a read,
or a GOJAM (which zeroes channel 13), cancels it: no RADARUPT.  The select is latched when the
read starts.

The module also holds what both radars share: the quantiser and the "1% ± x" noise model.
"""

from __future__ import annotations

import math

from .. import layout as Lay
from .owners import Owns

FT = 0.3048                         # m a foot
NMI = 1852.0                        # m a nautical mile
WORD_MAX = 0o77777                  # radar words are 15-bit unsigned counts

ACTIVITY = 0o10                     # channel 13 bit 4
SELECT = 0o7                        # channel 13 bits 1-3
LR_SELECT = 0o4                     # select bit 3: the landing radar
RR_RANGE, RR_RDOT = 1, 2
LR_VX, LR_VY, LR_VZ, LR_ALT = 4, 5, 6, 7
READ_MS = 80.0                      # read time (a choice)
SHIFT_LEAD = 256                    # MCT before the due time that the shift starts (3 ms)
BIT_MCT = 8                         # MCT between the 15 shift pulses (all in by due - 144)
RETRY_MCT = 16                      # look again after this if RNRAD's pulses are still queued
N_BITS = 15
RADARUPT = Lay.RUPT_RADAR           # 9
SHINC, SHANC = Lay.SEQ_CODES["SHINC"], Lay.SEQ_CODES["SHANC"]

OWNS = Owns("radar interface", {}, (Lay.RNRAD,))


def quantise(count: float) -> int:
    """A radar count: rounded to the nearest integer, clamped to 0..2^15 - 1."""
    if not math.isfinite(count):
        return WORD_MAX if count > 0 else 0
    return max(0, min(WORD_MAX, int(math.floor(count + 0.5))))


def percent_sigma(value: float, floor: float, percent: float = 1.0) -> float:
    """The 1-sigma of a Table 1.3/1.4 "1% ± floor" 3-sigma figure: (percent% |value| + floor)/3."""
    return (percent / 100.0 * abs(value) + floor) / 3.0


class RadarInterface:
    """Channel 13's radar read on one machine (the device protocol of docs/radar.md).

    ``rr`` and ``lr`` are the radars (anything with ``read_word(select) -> int``), or None.
    """

    OWNS = OWNS
    WATCH = (Lay.CH_CHAN13,)

    def __init__(self, machine, rr=None, lr=None, *, rng=None, read_ms: float = READ_MS):
        self.machine = machine
        self.rr, self.lr = rr, lr
        self.read_mct = max(1, int(round(read_ms * Lay.MCT_PER_SECOND / 1000.0)))
        self.select = 0             # select code of the read in progress (0 = none)
        self.started = None         # MCT the read started
        self.shift_at = None        # MCT the shift is to start (None once queued)
        self.due = None             # MCT the read completes (RADARUPT)
        self.word = None            # the word being shifted in
        self.reads = 0              # reads completed (RADARUPTs requested)
        self.last_word = None       # the word of the last completed read
        self.rupt_mct = None        # MCT RADARUPT was last requested
        self.log: list[dict] = []   # every completed read: select, word, start, done MCTs and
                                    # the truth the word was measured from (key "truth")
        self._truth = None          # the truth of the last update (what the radars measured)
        self._word_truth = None

    # -- the protocol ---------------------------------------------------------------------
    def channel_written(self, ch: int, value: int, mct: int) -> None:
        if ch != Lay.CH_CHAN13:
            return
        if not value & ACTIVITY:
            self._cancel()
        elif self.due is None and value & SELECT:
            self._start(value & SELECT, mct)

    def update(self, truth=None) -> None:
        self._truth = truth
        if self.due is not None and not int(self.machine.chan[Lay.CH_CHAN13]) & ACTIVITY:
            self._cancel()              # a GOJAM (or a write we were not told of) ended it

    def next_event(self):
        if self.due is None:
            return None
        return self.shift_at if self.shift_at is not None else self.due

    def service(self, mct: int) -> None:
        if self.due is None:
            return
        m = self.machine
        if not int(m.chan[Lay.CH_CHAN13]) & ACTIVITY:
            self._cancel()
            return
        if self.shift_at is not None and mct >= self.shift_at:
            self._shift(max(mct, self.shift_at))
        if self.shift_at is None and mct >= self.due:
            if self.pending_bits():
                self.due = mct + RETRY_MCT
                return
            m.request_interrupt(RADARUPT)
            m.set_input(Lay.CH_CHAN13, 0, ACTIVITY)
            self.reads += 1
            self.last_word = self.word
            self.rupt_mct = mct
            self.log.append({"select": self.select, "word": int(self.word),
                             "start_mct": int(self.started), "done_mct": int(mct),
                             "truth_mct": -1 if self._word_truth is None
                             else int(self._word_truth.mct), "truth": self._word_truth})
            self._clear()

    # -- helpers ----------------------------------------------------------------------------
    @property
    def busy(self) -> bool:
        return self.due is not None

    def pending_bits(self) -> int:
        """RNRAD pulses still waiting in the counter queue."""
        q = self.machine.ctrq
        rows = (q[:, Lay.Q_CTR] == Lay.RNRAD) & (q[:, Lay.Q_COUNT] > 0)
        return int(q[rows, Lay.Q_COUNT].sum())

    def radar_word(self, select: int) -> int:
        """The selected radar's current 15-bit word (0 if that radar is absent)."""
        radar = self.lr if select & LR_SELECT else self.rr
        if radar is None:
            return 0
        return int(radar.read_word(select)) & WORD_MAX

    def _start(self, select: int, mct: int) -> None:
        self.select = select
        self.started = mct
        self.due = mct + self.read_mct
        self.shift_at = max(mct, self.due - SHIFT_LEAD)
        self.word = None

    def _shift(self, at: int) -> None:
        self.word = self.radar_word(self.select)
        self._word_truth = self._truth
        for k in range(N_BITS):
            bit = (self.word >> (N_BITS - 1 - k)) & 1
            self.machine.queue_counter(Lay.RNRAD, SHANC if bit else SHINC, 1,
                                       at=at + k * BIT_MCT)
        self.shift_at = None

    def _cancel(self) -> None:
        """End a read without RADARUPT (pulses already queued still shift in)."""
        self._clear()

    def _clear(self) -> None:
        self.select = 0
        self.started = self.shift_at = self.due = None
