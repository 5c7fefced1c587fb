"""The Executive, native (REF §8; Luminary099 EXECUTIVE.agc): jobs in 8 core sets of 12 words,
5 VAC areas, priorities, NEWJOB, sleeping and waking, the idle job and COMP ACTY.

Every entry point is a service at the rope label of the same name.  The state is the flight
layout: core set k at 0154 + 12k (MPAC, MODE, LOC, BANKSET, PUSHLOC, PRIORITY), core set 0 the
running job; PRIORITY = priority (bits 14-10) + VAC address (bits 9-1), -0 free, complemented
while asleep; VACnUSE holds its own address when free and 0 when taken; NEWJOB = 12k of a
waiting higher-priority job, +0 none, -0 idling.  So a snapshot or :func:`agc.sched.introspect`
reads exactly what the flight Executive would leave.

Costs are those measured on Luminary099's own routines (tools/measure_sched_costs.py,
docs/operating_layer.md), less the calling TC the CPU has charged already.
"""

from __future__ import annotations

from .. import layout as Lay
from . import cells as C
from .base import M15, Service

COMP_ACTY = 0o2  # channel 11 bit 2
CHANJOB_MCT = 103  # measured on Luminary099 (tools/measure_sched_costs.py)


def cs(k: int, off: int) -> int:
    """Address of word ``off`` of core set ``k``."""
    return C.CORE_SET_0 + C.CORE_SET_WORDS * k + off


def vacuse(n: int) -> int:
    """Address of VACnUSE (n = 1..5)."""
    return C.VAC1USE + (C.VAC_WORDS + 1) * (n - 1)


class Executive(Service):
    """The Executive's entry points (NOVAC, FINDVAC, SPVAC, CHANG1, CHANG2, JOBSLEEP, JOBWAKE,
    PRIOCHNG, ENDOFJOB) and the idle loop's (DUMMYJOB, NUDIRECT, NUCHANG2)."""

    SERVICES = ("NOVAC", "FINDVAC", "SPVAC", "CHANG1", "JOBSLEEP", "JOBWAKE", "PRIOCHNG",
                "ENDOFJOB", "DUMMYJOB", "NUDIRECT", "NUCHANG2")

    def __init__(self, machine, symbols, alarms=None):
        super().__init__(machine, symbols)
        self.alarms = alarms          # the Alarms service (BAILOUT 1201/1202)
        self.idle_since = None        # (MCT, ISR MCT) when the idle job started
        self.idle_mct = 0             # MCTs spent idling (outside interrupts) since power-up
        self.interp = None            # the native interpreter (for CHANG2 resumes)

    # --- initial state (fresh start) ----------------------------------------------------------
    def clear(self) -> None:
        """No jobs: every core set free, every VAC area free, NEWJOB = -0 (STARTSUB)."""
        for k in range(C.CORE_SETS):
            self.set_e(cs(k, C.CS_PRIORITY), C.NEG0)
        for n in range(1, C.VAC_AREAS + 1):
            self.set_e(vacuse(n), vacuse(n))
        self.set_e(C.NEWJOB, C.NEG0)

    # --- entering jobs ------------------------------------------------------------------------
    def NOVAC(self) -> None:
        """``CAF prio; TC NOVAC; 2CADR job``: a job without a VAC area."""
        self.inhint()
        q = self.q()
        newprio = (self.a15() + C.FAKEPRET) & M15
        self._enter(newprio, self.word(q), self.word(q + 1), q + 2, 72)

    def FINDVAC(self) -> None:
        """``CAF prio; TC FINDVAC; 2CADR job``: a job with a VAC area (interpretive jobs)."""
        self.inhint()
        q = self.q()
        self._findvac(self.a15(), self.word(q), self.word(q + 1), q + 2, 83)

    def SPVAC(self) -> None:
        """FINDVAC with the priority already in NEWPRIO and the 2CADR in A, L; returns to Q."""
        self._findvac(self.e(C.NEWPRIO), self.a15(), self.l15(), self.q(), 78)  # not measured

    def _findvac(self, prio, genadr, bbcon, ret, cost) -> None:
        for n in range(1, C.VAC_AREAS + 1):
            if self.e(vacuse(n)) not in (0, C.NEG0):
                self.set_e(vacuse(n), 0)
                self._enter((prio + vacuse(n) + 1) & M15, genadr, bbcon, ret, cost)
                return
            cost += 2  # measured: 2 MCT a VAC area taken before the free one
        self.charge(cost)
        self.alarms.bailout(0o1201, ret)

    def _enter(self, newprio, genadr, bbcon, ret, cost) -> None:
        """NOVAC2: find a free core set and enter the job there (CORFOUND, SETLOC, SPECTEST)."""
        self.set_e(C.NEWPRIO, newprio)
        self.set_e(C.NEWLOC, genadr)
        self.set_e(C.NEWLOC + 1, bbcon)
        for k in range(C.CORE_SETS):
            if self.e(cs(k, C.CS_PRIORITY)) == C.NEG0:
                break
            cost += 14  # measured: 14 MCT a taken core set
        else:
            self.charge(cost)
            self.alarms.bailout(0o1202, ret)
            return
        self.set_e(C.LOCCTR, C.CORE_SET_WORDS * k)
        self.set_e(cs(k, C.CS_PRIORITY), newprio)
        self.set_e(cs(k, C.CS_PUSHLOC), newprio & 0o777)
        newjob = self.e(C.NEWJOB)
        if k == 0:  # nothing was running: the job goes straight into core set 0
            self.set_e(C.OVFIND, 0)
            self.set_e(C.FIXLOC, newprio & 0o777)
            if newjob == C.NEG0:
                self.set_e(C.NEWJOB, 0)
                self.set_e(cs(0, C.CS_LOC), genadr)
                self.set_e(cs(0, C.CS_BANKSET), bbcon)
                self.charge(cost if ret is not None else 0)
                if ret is not None:
                    self.goto(ret)
                return
        self.set_e(cs(k, C.CS_LOC), genadr)
        self.set_e(cs(k, C.CS_BANKSET), bbcon)
        # compare with the highest job so far (the running one, or the one NEWJOB names);
        # INDEX -0 (idling) indexes by zero
        ref = 0 if newjob in (0, C.NEG0) else newjob
        highest = self.e(C.CORE_SET_0 + ref + C.CS_PRIORITY)
        if _signed(newprio) - _signed(highest) > 0:
            self.set_e(C.NEWJOB, C.CORE_SET_WORDS * k)
            cost += 6
        self.charge(cost if ret is not None else 0)
        if ret is not None:
            self.goto(ret)

    def enter_job(self, prio: int, genadr: int, bbcon: int, *, vac: bool) -> None:
        """Enter a job from native code (a restart): as NOVAC/FINDVAC, without a return."""
        if vac:
            self._findvac(prio, genadr, bbcon, None, 0)
        else:
            self._enter((prio + C.FAKEPRET) & M15, genadr, bbcon, None, 0)

    # --- changing jobs ------------------------------------------------------------------------
    def CHANG1(self) -> None:
        """A basic job yields to the job NEWJOB names (``CCS NEWJOB; TC CHANG1``)."""
        ret = self.q()
        bb = int(self.mem[Lay.BB]) | self.superbank_bits()
        self.charge(7)
        self._chanjob(ret, bb)

    def chang2(self) -> None:
        """From the interpreter's NEWJOB poll: suspend the interpretive job (LOC negated)."""
        self.charge(11)  # DANZIG's poll (9, charged by the interpreter's tail) + CHANG2 to CHANJOB
        self._chanjob(~self.e(C.LOC) & M15, self.e(C.BANKSET) | self.superbank_bits())

    def _chanjob(self, loc, bankset) -> None:
        """CHANJOB: swap core set 0 with NEWJOB's core set and dispatch the new job."""
        self.inhint()
        k = self.e(C.NEWJOB) // C.CORE_SET_WORDS
        cost = CHANJOB_MCT
        self.set_e(C.LOC, loc)
        self.set_e(C.BANKSET, bankset | self.superbank_bits())  # ROR SUPERBNK
        if self.e(C.OVFIND) != 0:  # OVFIND travels as the sign of the saved PUSHLOC
            self.set_e(C.PUSHLOC, ~self.e(C.PUSHLOC) & M15)
            cost += 5
        self.set_e(C.OVFIND, 0)
        for off in range(C.CORE_SET_WORDS):
            a, b = cs(0, off), cs(k, off)
            wa, wb = self.e(a), self.e(b)
            self.set_e(a, wb)
            self.set_e(b, wa)
        self.set_superbank(self.e(C.BANKSET))
        self.set_e(C.FIXLOC, self.e(C.PRIORITY) & 0o777)
        pl = self.e(C.PUSHLOC)
        if pl & 0o40000:
            self.set_e(C.PUSHLOC, ~pl & M15)
            self.set_e(C.OVFIND, 1)
            cost += 5
        self.set_e(C.NEWJOB, 0)
        self.charge(cost)
        self._dispatch()

    def _dispatch(self) -> None:
        """ENDPRCHG: RELINT and start core set 0 (basic: DTCB; interpretive: INTRSM)."""
        self.relint()
        loc = self.e(C.LOC)
        bankset = self.e(C.BANKSET)
        self._busy()
        if loc & 0o40000 and loc != C.NEG0:  # an interpretive job: LOC was saved negated
            self.set_e(C.LOC, (~loc & M15) + 1)
            self.set_bb(bankset)
            self.set_superbank(bankset)
            self.charge(6)  # COM; AD ONE; TS LOC; TCF INTRSM; LXCH BBANK; TCF INTPRET +3
            self.goto(self.address("INTPRET") + 3)
        else:
            self.dtcb(loc, bankset)

    def JOBSLEEP(self) -> None:
        """``CA wakeadr; TC JOBSLEEP``: this job sleeps until JOBWAKE names that address."""
        self.inhint()
        self.set_e(C.LOC, self.a15())
        self.set_e(C.PRIORITY, ~self.e(C.PRIORITY) & M15)
        self.set_e(C.BANKSET, (int(self.mem[Lay.BB]) & 0o7) | self.superbank_bits())
        self.charge(43)
        self._scan(C.NEG0, prioch=False)

    def JOBWAKE(self) -> None:
        """``CA wakeadr; TC JOBWAKE``: wake the job sleeping on that address (LOCCTR = -1 if
        none); returns to Q."""
        self.inhint()
        cadr = self.a15()
        ret = self.q()
        # measured: 88 + 14 a core set passed + 10 a non-matching sleeper - 1 a free set
        # (+6 when NEWJOB is set); not found 144 + 10 per sleeper - 1 per free set
        cost = 88
        for k in range(C.CORE_SETS):
            p = self.e(cs(k, C.CS_PRIORITY))
            if p & 0o40000 and p != C.NEG0 and self.e(cs(k, C.CS_LOC)) == cadr:
                break
            cost += 14 + (10 if (p & 0o40000 and p != C.NEG0) else 0) - (1 if p == C.NEG0 else 0)
        else:
            self.set_e(C.LOCCTR, ~1 & M15)
            self.charge(cost - 14 * C.CORE_SETS + 56)
            self.goto(ret)
            return
        newprio = ~p & M15
        self.set_e(cs(k, C.CS_PRIORITY), newprio)
        self.set_e(C.NEWPRIO, newprio)
        self.set_e(C.LOCCTR, C.CORE_SET_WORDS * k)
        genadr = (cadr & 0o1777) + 0o2000 if cadr >= 0o2000 else cadr
        bbcon = ((cadr & 0o76000) + self.e(cs(k, C.CS_BANKSET))) & M15 if cadr >= 0o4000 else \
            self.e(cs(k, C.CS_BANKSET))
        newjob = self.e(C.NEWJOB)
        if k == 0:  # SPECTEST: the sleeper is in the run position already
            if newjob == C.NEG0:
                self.set_e(C.NEWJOB, 0)
            self.set_e(C.LOC, genadr)
            self.set_e(C.BANKSET, bbcon)
            self.charge(83)
            self.goto(ret)
            return
        self.set_e(cs(k, C.CS_LOC), genadr)
        self.set_e(cs(k, C.CS_BANKSET), bbcon)
        ref = 0 if newjob in (0, C.NEG0) else newjob
        if _signed(newprio) - _signed(self.e(C.CORE_SET_0 + ref + C.CS_PRIORITY)) > 0:
            self.set_e(C.NEWJOB, C.CORE_SET_WORDS * k)
            cost += 6
        self.charge(cost)
        self.goto(ret)

    def wake(self, cadr: int, offset: int = 0) -> bool:
        """JOBWAKE from native code (PINBALL's ENDIDLE/NVSUBUSY): wake the job asleep on
        ``cadr``, resuming ``offset`` words after it; False if no job sleeps there."""
        a, q = int(self.mem[Lay.A]), int(self.mem[Lay.Q])
        z, skip = int(self.mem[Lay.Z]), int(self.m.st[Lay.S_TRAP_SKIP])
        self.set_a(cadr)
        self.mem[Lay.Q] = z
        self.JOBWAKE()
        k = self.e(C.LOCCTR)
        self.mem[Lay.A], self.mem[Lay.Q], self.mem[Lay.Z] = a, q, z
        self.m.st[Lay.S_TRAP_SKIP] = skip
        if k & 0o40000:
            return False
        k //= C.CORE_SET_WORDS
        self.set_e(cs(k, C.CS_LOC), self.e(cs(k, C.CS_LOC)) + offset)
        return True

    def PRIOCHNG(self) -> None:
        """``CAF prio; TC PRIOCHNG``: change this job's priority; a higher waiting job runs
        first."""
        self.inhint()
        ret = self.q()
        self.set_e(C.NEWPRIO, self.a15())
        self.set_e(C.BANKSET, int(self.mem[Lay.BB]))
        self.set_e(C.LOC, ret)
        newp = ((self.e(C.PRIORITY) & 0o777) + self.a15()) & M15
        self.set_e(C.PRIORITY, newp)
        self.charge(49)
        self._scan(~newp & M15, prioch=True)

    def ENDOFJOB(self) -> None:
        """Free this job's core set and VAC area and run the highest waiting job (or idle)."""
        self.inhint()
        old = self.e(C.PRIORITY)
        self.set_e(C.PRIORITY, C.NEG0)
        vac = old & 0o777
        cost = 39
        if vac > C.FAKEPRET:  # a VAC job: VACnUSE := its own address (free)
            self.set_e(vac - 1, vac - 1)
            cost += 7
        self.charge(cost)
        self._scan(C.NEG0, prioch=False)

    def _scan(self, minus_high: int, prioch: bool) -> None:
        """EJSCAN: the highest active priority among core sets 1-7 (the first of equals); then
        change to it, keep the job (PRIOCHNG, still highest) or idle.  Measured: a free core set
        costs 0, a sleeping one 1, an active one 11, a new highest 7 more, a tie 1 less."""
        high = _signed(~minus_high & M15) if minus_high != C.NEG0 else None
        found = None
        cost = 0
        for k in range(1, C.CORE_SETS):
            p = self.e(cs(k, C.CS_PRIORITY))
            if p == C.NEG0:
                continue
            if p & 0o40000:  # asleep
                cost += 1
                continue
            cost += 11
            if high is None or _signed(p) - high > 0:
                high = _signed(p)
                found = k
                cost += 7
            elif _signed(p) == high:
                cost -= 1
        self.charge(cost)
        if found is None:
            if prioch:  # still the highest: go on (ENDPRCHG)
                self.set_e(C.NEWJOB, 0)
                self.charge(15)
                self._dispatch()
                return
            if high is None:
                self.DUMMYJOB()
                return
        self.set_e(C.NEWJOB, C.CORE_SET_WORDS * found)
        self.charge(16)
        self._chanjob(self.e(C.LOC), self.e(C.BANKSET))

    # --- idling -----------------------------------------------------------------------------
    def DUMMYJOB(self) -> None:
        """The idle job: NEWJOB := -0, COMP ACTY off, then the rope's idle loop (ADVAN)."""
        self.set_e(C.NEWJOB, C.NEG0)
        self.relint()
        self.m.chan[0o11] = int(self.m.chan[0o11]) & ~COMP_ACTY
        self.charge(10)
        if self.idle_since is None:
            self.idle_since = self._busy_clocks()
        self.set_bb(0)
        self.goto(self.address("ADVAN"))

    def NUDIRECT(self) -> None:
        """The idle loop found NEWJOB = +0: the new job is in core set 0 already."""
        self.m.chan[0o11] = int(self.m.chan[0o11]) | COMP_ACTY
        self.charge(16)
        self._busy()
        self.dtcb(self.e(C.LOC), self.e(C.BANKSET))

    def NUCHANG2(self) -> None:
        """The idle loop found NEWJOB > 0: change to that job (core set 0 holds a sleeper)."""
        self.inhint()
        if self.e(C.NEWJOB) == 0:
            self.relint()
            self.NUDIRECT()
            return
        self.m.chan[0o11] = int(self.m.chan[0o11]) | COMP_ACTY
        self.charge(7)  # 110 to the job with CHANJOB's 103
        self._chanjob(self.e(C.LOC), self.e(C.BANKSET))

    def _busy_clocks(self) -> tuple[int, int]:
        """(MCT, MCTs not the idle loop's own: interrupt routines and counter cycles)."""
        st = self.m.st
        return self.m.mct, int(st[Lay.S_ISR_MCT]) + int(st[Lay.S_CTR_CYCLES])

    def _busy(self) -> None:
        if self.idle_since is not None:
            mct0, busy0 = self.idle_since
            mct1, busy1 = self._busy_clocks()
            self.idle_mct += (mct1 - mct0) - (busy1 - busy0)
            self.idle_since = None

    def idle_total(self) -> int:
        """MCTs spent in the idle job since power-up, up to now: interrupt time and the cycles
        counters stole (one MCT a pulse) are busy time even while idling."""
        total = self.idle_mct
        if self.idle_since is not None:
            mct0, busy0 = self.idle_since
            mct1, busy1 = self._busy_clocks()
            total += (mct1 - mct0) - (busy1 - busy0)
        return total


def _signed(w: int) -> int:
    """A 15-bit word as a signed number (-0 as 0)."""
    return w - 0o77777 if w & 0o40000 else w
