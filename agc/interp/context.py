"""What an interpretive arithmetic op sees: the running job's accumulator and a cost counter.

The op routines (``scalar``, ``vector``, ``trig``) are pure functions of an :class:`OpContext`
and their operand words; the dispatcher (``agc.interp.dispatch``) builds the context from the
job's erasable cells (REF §7 "State"), fetches the operand, calls the op and writes the
context back.  Every word is a 15-bit ones'-complement value (0..0o77777), as in memory.

Cost convention: an op adds to ``cost`` what the flight interpreter (Luminary099) takes for
it in the standard context (alone in its word, direct E-bank operand, next word an op word),
minus the dispatcher's 20-MCT tail: the "to dispatcher" column of
``interpreter_timing.md``, including its data-dependent part.  The dispatcher adds the
operand-kind, pairing and tail terms.
"""

from __future__ import annotations

# MODE cell values (REF §7): +1 TP, +0 DP, -1 vector
MODE_TP = 0o00001
MODE_DP = 0o00000
MODE_VECTOR = 0o77776

# VAC-relative cells (REF §7)
LVSQUARE, LV, X1, X2, S1, S2, QPRET = 34, 36, 38, 39, 40, 41, 42


class InterpAbort(Exception):
    """An op ended the job (POODOO/abort, e.g. SQRT of a negative number: 1302)."""

    def __init__(self, code: int):
        super().__init__(f"interpretive abort {code:o}")
        self.code = code


class OpContext:
    """The accumulator of the running job as an op sees it.

    ``mpac``   7 words (MPAC..MPAC+6): DP = mpac[0:2], TP = mpac[0:3], vector = (0,1), (3,4), (5,6)
    ``mode``   the MODE cell (MODE_TP / MODE_DP / MODE_VECTOR)
    ``ovfind`` the OVFIND cell (an op that overflows sets it non-zero, as the flight code does)
    ``vac``    the job's VAC area (43 words, a list), for LVSQUARE/LV and the push-down list
    ``pushloc`` the push-down pointer, VAC-relative (PUSHLOC - FIXLOC)
    ``cost``   MCTs charged so far (see the module docstring)
    ``alarms`` program alarm codes raised (ALARM: the job goes on), in order
    """

    __slots__ = ("mpac", "mode", "ovfind", "vac", "pushloc", "cost", "alarms")

    def __init__(self, mpac=None, mode: int = MODE_DP, ovfind: int = 0, vac=None,
                 pushloc: int = 0):
        self.mpac = list(mpac) if mpac is not None else [0] * 7
        self.mode = mode
        self.ovfind = ovfind
        self.vac = list(vac) if vac is not None else [0] * 43
        self.pushloc = pushloc
        self.cost = 0
        self.alarms: list[int] = []

    def pop(self, n: int) -> list[int]:
        """Pop ``n`` words off the push-down list (PUSHLOC moves down first)."""
        self.pushloc -= n
        return self.vac[self.pushloc:self.pushloc + n]

    def push(self, words) -> None:
        """Push words at PUSHLOC and advance it."""
        for w in words:
            self.vac[self.pushloc] = w
            self.pushloc += 1

    def alarm(self, code: int) -> None:
        """A non-fatal program alarm (TC ALARM): recorded; the op goes on."""
        self.alarms.append(code)

    def abort(self, code: int):
        """A fatal program alarm (POODOO/abort): the job ends here."""
        raise InterpAbort(code)
