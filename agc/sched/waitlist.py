"""The Waitlist, native (REF §8; Luminary099 WAITLIST.agc): up to 9 tasks on TIME3.

State, in the flight layout: TIME3 = 16384 - (T1 - now) centiseconds; LST1 (E3,1400-1407) the
deltas -(T(k+1) - T(k)) + 1; LST2 (E3,1410-1431) the tasks' 2CADRs, empty slots holding ENDTASK
81.92 s apart.  WAITLIST/TWIDDLE/FIXDELAY/VARDELAY insert a task (a task due at the same time
as one already listed goes after it); T3RUPT dispatches the first task with interrupts
inhibited; TASKOVER dispatches the next if it is due already (RUPTAGN), else resumes the
interrupted program.  Overflow: BAILOUT 1203; dt <= 0: POODOO 1204 (REF §8).
"""

from __future__ import annotations

from .. import layout as Lay
from ..word import from_int, to_int
from . import cells as C
from .base import M15, Service

MAX_DT = 16250  # 162.5 s


class Waitlist(Service):
    SERVICES = ("WAITLIST", "TWIDDLE", "FIXDELAY", "VARDELAY", "LONGCALL", "T3RUPT",
                "TASKOVER", "LONGCYCL")

    def __init__(self, machine, symbols, alarms=None):
        super().__init__(machine, symbols)
        self.alarms = alarms
        self._was_first = False

    # --- the list as times ---------------------------------------------------------------------
    def endtask(self) -> tuple[int, int]:
        """The 2CADR of an empty slot's task (SVCT3, in fixed-fixed: BBCON 0)."""
        return self.address("SVCT3"), 0

    def clear(self) -> None:
        """Fresh start: every slot ENDTASK, 81.93 s apart; TIME3 = POSMAX (the first is 1 cs
        off), as Luminary099's fresh start leaves them."""
        for i in range(C.WAIT_TASKS - 1):
            self.set_e(C.LST1 + i, C.NEG1_2)
        g, b = self.endtask()
        for i in range(C.WAIT_TASKS):
            self.set_e(C.LST2 + 2 * i, g)
            self.set_e(C.LST2 + 2 * i + 1, b)
        self.set_e(Lay.TIME3, 0o37777)

    def _t1_from_now(self) -> int:
        """T1 - now in centiseconds (negative or zero when T3RUPT is due already)."""
        t3 = self.e(Lay.TIME3)
        if t3 < 0o200:  # TIME3 has overflowed: C(TIME3) = now - T1
            return -t3
        return 0o40000 - t3

    def tasks(self) -> list[tuple[int, int, int]]:
        """The listed tasks as (due in cs from now, GENADR, BBCON), ENDTASK slots included."""
        t = self._t1_from_now()
        out = []
        for i in range(C.WAIT_TASKS):
            out.append((t, self.e(C.LST2 + 2 * i), self.e(C.LST2 + 2 * i + 1)))
            if i < C.WAIT_TASKS - 1:
                t += 1 - to_int(self.e(C.LST1 + i))
        return out

    def _insert(self, dt: int, genadr: int, bbcon: int, ret: int | None) -> bool:
        """WAIT2: put the task dt cs from now into the list; False (1203) if it is full."""
        if dt <= 0 or dt & 0o40000:
            self.alarms.poodoo(0o1204, ret)
            return False
        lst = self.tasks()
        n = 0
        while n < C.WAIT_TASKS and lst[n][0] <= dt:
            n += 1
        if n == C.WAIT_TASKS or lst[-1][1] != self.endtask()[0]:
            self.alarms.bailout(0o1203, ret)
            return False
        self._was_first = n == 0
        lst.insert(n, (dt, genadr, bbcon))
        lst.pop()
        if n == 0:  # the new task is first: TIME3 := 1.0 - dt
            self.set_e(Lay.TIME3, (0o40000 - dt) & M15)
        for i in range(C.WAIT_TASKS - 1):
            self.set_e(C.LST1 + i, from_int(1 - (lst[i + 1][0] - lst[i][0])))
        for i, (_, g, b) in enumerate(lst):
            self.set_e(C.LST2 + 2 * i, g)
            self.set_e(C.LST2 + 2 * i + 1, b)
        return True

    def _cost(self, base: int) -> int:
        """Measured WAITLIST-family cost: flat for any position (each further comparison costs
        what it saves in shifting), 8 less when the task goes first, 4 more when TIME3 has
        overflowed already."""
        return base + (4 if self.e(Lay.TIME3) < 0o200 else 0)

    # --- entry points ---------------------------------------------------------------------------
    def WAITLIST(self) -> None:
        """``CA dt; TC WAITLIST; 2CADR task``: returns to the word after the 2CADR."""
        self.inhint()
        q = self.q()
        cost = self._cost(121)
        if self._insert(to_int(self.a15()), self.word(q), self.word(q + 1), q + 2):
            self.charge(cost - (8 if self._was_first else 0))
            self.goto(q + 2)

    def TWIDDLE(self) -> None:
        """``CA dt; TC TWIDDLE; ADRES task``: a task in the caller's banks."""
        self.inhint()
        q = self.q()
        bb = int(self.mem[Lay.BB]) | self.superbank_bits()
        cost = self._cost(133)
        if self._insert(to_int(self.a15()), self.word(q), bb, q + 1):
            self.charge(cost - (8 if self._was_first else 0))
            self.goto(q + 1)

    def FIXDELAY(self) -> None:
        """``TC FIXDELAY; DEC dt`` inside a task: the task goes on at the next word after dt."""
        q = self.q()
        bb = int(self.mem[Lay.BB]) | self.superbank_bits()
        cost = self._cost(130)
        if self._insert(to_int(self.word(q)), q + 1, bb, None):
            self.charge(cost - (8 if self._was_first else 0))
            self.TASKOVER()

    def VARDELAY(self) -> None:
        """``CA dt; TC VARDELAY`` inside a task: the task goes on at Q after dt."""
        q = self.q()
        bb = int(self.mem[Lay.BB]) | self.superbank_bits()
        cost = self._cost(124)
        if self._insert(to_int(self.a15()), q, bb, None):
            self.charge(cost - (8 if self._was_first else 0))
            self.TASKOVER()

    def LONGCALL(self) -> None:
        """``EXTEND; DCA dt; TC LONGCALL; 2CADR task``: dt (TIME2/TIME1 scale, cs) may exceed
        162.5 s; the task is reached through LONGCYCL in steps of at most 16250 cs."""
        self.inhint()
        q = self.q()
        dt = to_int(self.a15()) * 0o40000 + to_int(self.l15())
        self.set_e(C.LONGCADR, self.word(q))
        self.set_e(C.LONGCADR + 1, self.word(q + 1))
        self.set_e(C.LONGEXIT, q + 2)
        self.set_e(C.LONGEXIT + 1, int(self.mem[Lay.BB]))
        self.charge(40)
        if self._long_step(dt, q + 2):
            self.goto(q + 2)

    def _long_step(self, dt: int, ret) -> bool:
        if dt <= MAX_DT:
            self.set_e(C.LONGTIME, 0)
            self.set_e(C.LONGTIME + 1, 0)
            return self._insert(dt, self.e(C.LONGCADR), self.e(C.LONGCADR + 1), ret)
        rest = dt - MAX_DT
        self.set_e(C.LONGTIME, from_int(rest // 0o40000))
        self.set_e(C.LONGTIME + 1, from_int(rest % 0o40000))
        return self._insert(MAX_DT, self.address("LONGCYCL"), 0, ret)

    def LONGCYCL(self) -> None:
        """The LONGCALL task between steps."""
        dt = to_int(self.e(C.LONGTIME)) * 0o40000 + to_int(self.e(C.LONGTIME + 1))
        self.charge(30)
        if self._long_step(dt, None):
            self.TASKOVER()

    def T3RUPT(self) -> None:
        """From the T3RUPT lead-in (A = the interrupted BBANK): dispatch the first task."""
        self.set_e(C.BANKRUPT, self.a15() | self.superbank_bits())
        self.swap_q()
        self._dispatch_first()

    def _dispatch_first(self) -> None:
        """T3RUPT2: move the lists up, re-arm TIME3, run the first task (interrupts off)."""
        d = self.e(C.LST1)
        for i in range(C.WAIT_TASKS - 2):
            self.set_e(C.LST1 + i, self.e(C.LST1 + i + 1))
        self.set_e(C.LST1 + C.WAIT_TASKS - 2, C.NEG1_2)
        # TIME3 := TIME3 + d + POSMAX: an overflow means the next task is due already
        t3 = to_int(self.e(Lay.TIME3)) + to_int(d) + 0o37777
        if t3 > 0o37777:
            self.set_e(Lay.TIME3, t3 - 0o40000)  # TS keeps the overflow-corrected sum
            self.set_e(C.RUPTAGN, 1)
        else:
            self.set_e(Lay.TIME3, t3)
            self.set_e(C.RUPTAGN, C.NEG0)
        genadr, bbcon = self.e(C.LST2), self.e(C.LST2 + 1)
        for i in range(C.WAIT_TASKS - 1):
            self.set_e(C.LST2 + 2 * i, self.e(C.LST2 + 2 * i + 2))
            self.set_e(C.LST2 + 2 * i + 1, self.e(C.LST2 + 2 * i + 3))
        g, b = self.endtask()
        self.set_e(C.LST2 + 16, g)
        self.set_e(C.LST2 + 17, b)
        # measured: 77 MCT after the lead-in (75 when RUPTAGN is set), whatever the list holds
        self.charge(75 if self.e(C.RUPTAGN) == 1 else 77)
        self.dtcb(genadr, bbcon)

    def TASKOVER(self) -> None:
        """The end of a task: the next one if it is due, else back to the interrupted program."""
        if self.e(C.RUPTAGN) == 1:  # measured: 76 to the next task (T3RUPT2's 75-77 included)
            self.charge(-1)
            self._dispatch_first()
            return
        self.charge(18 - 12)  # measured: 18 to the RESUME; resume() charges 12
        self.resume()

    def resume(self) -> None:
        """RESUME: Q, BBANK, A, L of the interrupted program back; RELINT; RESUME."""
        self.swap_q()
        self.charge(12)
        self.resume_noq()
