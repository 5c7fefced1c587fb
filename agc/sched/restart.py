"""Alarms, aborts and restarts, native (REF §8; Luminary099 ALARM_AND_ABORT.agc,
FRESH_START_AND_RESTART.agc, PHASE_TABLE_MAINTENANCE.agc).

- ``TC ALARM; OCT code``: the code goes to FAILREG, +1 or +2 (a fourth alarm sets bit 15 of
  FAILREG +2); the first lights PROG (DSPTAB +11D bit 9, marked to be sent).  The job goes on.
- ``TC BAILOUT; OCT code``: the alarm, then a software restart: every job and task is dropped
  and the restart groups that are active are restarted (what Apollo 11's 1201/1202 did).
- ``TC POODOO; OCT code``: the alarm, then every group is stopped and the restart takes the
  machine to P00.
- GOPROG (the GOJAM vector): a hardware restart.  REDOCTR counts; if a phase pair does not
  match (-PHASEn must be NOT PHASEn) the alarm is 1107 and a fresh start follows; else the
  active groups restart, and with none active the machine goes to P00.
- ``TC NEWPHASE; OCT gppp``: group g (1-6) is at phase ppp (0 inactive).  The project's restart
  table (rope label RESTARTTAB) says what each phase restarts; its layout is in
  docs/operating_layer.md.
"""

from __future__ import annotations

from .. import layout as Lay
from . import cells as C
from .base import M15, Service

PRIO_P00 = 0o3000      # the P00 job's priority (PRIO3)
KIND_NOVAC, KIND_FINDVAC, KIND_TASK = 1, 2, 3


class Restarts(Service):
    SERVICES = ("ALARM", "BAILOUT", "POODOO", "GOPROG", "NEWPHASE", "FRESHSTART")

    def __init__(self, machine, symbols, executive=None, waitlist=None, display=None):
        super().__init__(machine, symbols)
        self.executive = executive
        self.waitlist = waitlist
        self.display = display
        self.log: list[tuple[int, str, int]] = []   # (MCT, what, code): alarms and restarts

    # --- alarms ---------------------------------------------------------------------------------
    def alarm(self, code: int, *, charge: bool = True) -> None:
        """Record a program alarm (FAILREG, PROG lamp).  ``charge=False`` when the caller has
        counted the ALARM routine's MCTs already (the interpreter's ops do)."""
        code &= M15
        self.log.append((self.m.mct, "alarm", code))
        cost = 39  # measured: 39 first, 36 second, 43 third, 48 fourth and later
        if self.e(C.FAILREG) == 0:
            self.set_e(C.FAILREG, code)
            lamps = self.e(C.DSPTAB + 11)
            self.set_e(C.DSPTAB + 11, lamps | 0o40000 | C.PROG_LAMP)
        elif self.e(C.FAILREG + 1) == 0:
            self.set_e(C.FAILREG + 1, code)
            cost = 36
        elif self.e(C.FAILREG + 2) & 0o37777 == 0:
            self.set_e(C.FAILREG + 2, code)
            cost = 43
        else:
            self.set_e(C.FAILREG + 2, code | 0o40000)
            cost = 48
        if charge:
            self.charge(cost)

    def ALARM(self) -> None:
        q = self.q()
        self.inhint()
        self.alarm(self.word(q))
        self.relint()
        self.goto(q + 1)

    def BAILOUT(self) -> None:
        q = self.q()
        self.bailout(self.word(q), q)

    def POODOO(self) -> None:
        q = self.q()
        self.poodoo(self.word(q), q)

    def bailout(self, code: int, ret=None) -> None:
        """Alarm, then a software restart of the active groups (ENEMA)."""
        self.inhint()
        self.alarm(code)
        self.log.append((self.m.mct, "software restart", code))
        if self._phases_agree():  # ENEMA: GOPROG without REDOCTR and the hardware checks
            self._restart(hardware=False)

    def poodoo(self, code: int, ret=None) -> None:
        """Alarm, then stop every group and go to P00."""
        self.inhint()
        self.alarm(code)
        self.log.append((self.m.mct, "abort to P00", code))
        for g in range(1, C.RESTART_GROUPS + 1):
            self.set_phase(g, 0)
        self._restart(hardware=False)

    # --- phases ---------------------------------------------------------------------------------
    def set_phase(self, group: int, phase: int) -> None:
        a = C.PHASES + 2 * (group - 1)
        self.set_e(a, ~phase & M15)
        self.set_e(a + 1, phase & M15)

    def phase(self, group: int) -> tuple[int, int]:
        a = C.PHASES + 2 * (group - 1)
        return self.e(a + 1), self.e(a)

    def NEWPHASE(self) -> None:
        q = self.q()
        w = self.word(q)
        g, p = w >> 9, w & 0o777
        self.inhint()
        if 1 <= g <= C.RESTART_GROUPS:
            self.set_phase(g, p)
        self.relint()
        self.charge(22)
        self.goto(q + 1)

    # --- restarts -------------------------------------------------------------------------------
    def GOPROG(self) -> None:
        """The GOJAM vector (after INHINT; CAF GOBB; XCH BBANK): a hardware restart."""
        self.inhint()
        self.set_e(C.REDOCTR, (self.e(C.REDOCTR) + 1) & M15)
        self.set_e(C.RSBBQ, int(self.mem[Lay.Q]) & M15)
        self.set_e(C.RSBBQ + 1, self.a15())
        if self._phases_agree():
            self.log.append((self.m.mct, "hardware restart", 0))
            self._restart(hardware=True)

    def _phases_agree(self) -> bool:
        """GOPROG3: every -PHASEn must be NOT PHASEn, else alarm 1107 and a fresh start."""
        for g in range(1, C.RESTART_GROUPS + 1):
            p, mp = self.phase(g)
            if mp != (~p & M15):
                self.log.append((self.m.mct, "phase table failure", g))
                self.fresh_start(clear_failreg=False)
                self.alarm(0o1107)
                return False
        return True

    def FRESHSTART(self) -> None:
        """V36 (SLAP1): a fresh start that also clears FAILREG."""
        self.fresh_start(clear_failreg=True)

    def fresh_start(self, *, clear_failreg: bool = True) -> None:
        """Everything to its initial state, then P00 (STARTSUB / DOFSTART)."""
        self.inhint()
        self.log.append((self.m.mct, "fresh start", 0))
        if clear_failreg:
            for i in range(3):
                self.set_e(C.FAILREG + i, 0)
        self.set_e(C.REDOCTR, 0)
        for g in range(1, C.RESTART_GROUPS + 1):
            self.set_phase(g, 0)
        for i in range(C.FLAGWORDS):
            self.set_e(C.STATE + i, 0)
        self.set_e(C.MODREG, C.NEG0)
        if self.display is not None:
            self.display.clear()
        self.charge(400)
        self._restart(hardware=True, groups=False)

    def _restart(self, *, hardware: bool, groups: bool = True) -> None:
        """Drop every job and task, restart the active groups (or P00), then idle."""
        ex, wl = self.executive, self.waitlist
        ex.clear()
        wl.clear()
        ex.DUMMYJOB()  # the idle loop, NEWJOB = -0; the jobs entered below wake it
        if self.display is not None:
            self.display.start()
        started = 0
        if groups:
            for g in range(1, C.RESTART_GROUPS + 1):
                p, _ = self.phase(g)
                if p == 0 or p & 0o40000:
                    continue
                entry = self._table_entry(g, p)
                if entry is None:
                    continue
                kind, value, genadr, bbcon = entry
                if kind in (KIND_NOVAC, KIND_FINDVAC):
                    ex.enter_job(value, genadr, bbcon, vac=(kind == KIND_FINDVAC))
                elif kind == KIND_TASK:
                    wl._insert(value, genadr, bbcon, None)
                started += 1
        if started == 0:
            ex.enter_job(PRIO_P00, self.address("GOTOP00H"), 0, vac=False)
        self.charge(60 + 40 * started)

    def _table_entry(self, group: int, phase: int):
        """RESTARTTAB + g - 1 holds the address of group g's table (0: none); the table's first
        word is its number of phases, then 4 words a phase: kind, priority/dt, GENADR, BBCON."""
        tab = self.sym.get("RESTARTTAB")
        if tab is None:
            return None
        gt = self.word(tab + group - 1)
        if gt == 0 or self.word(gt) < phase:
            return None
        base = gt + 1 + 4 * (phase - 1)
        return tuple(self.word(base + i) for i in range(4))
