"""The operating layer, native: Executive, Waitlist, alarms and restarts, the display half of
T4RUPT, and the interpreter, wired to a machine at the trap addresses of a rope that has the
entry points of programs/system (docs/operating_layer.md).

>>> from agc.system import LGC
>>> lgc = LGC.system()                    # the project rope, assembled from programs/system
>>> stop = lgc.run(seconds=1.0)
>>> oct(lgc.read("FAILREG"))              # a cold start: the phase tables were not set up
'0o1107'
"""

from __future__ import annotations

from .. import layout as Lay
from ..errors import AgcError
from ..interp.dispatch import DANZIG, INTPRET3, NOIBNKSW, Interpreter
from ..interp.runner import fixed_fixed_full as _full
from .display import Display
from .executive import Executive
from .pinball import Pinball
from .restart import Restarts
from .waitlist import Waitlist

INTERP_ENTRIES = ("INTPRET", "INTPRET3", "DANZIG", "NOIBNKSW")


class MissingService(AgcError, RuntimeError):
    """The rope jumped to an entry point that has no native service (its NATIVE stop)."""


class OperatingLayer:
    """The native services of one machine, keyed by the rope's symbols (12-bit addresses)."""

    def __init__(self, machine, symbols: dict[str, int], *, nouns=None):
        self.m = machine
        self.symbols = dict(symbols)
        self.display = Display(machine, self.symbols)
        self.restarts = Restarts(machine, self.symbols, display=self.display)
        self.executive = Executive(machine, self.symbols, alarms=self.restarts)
        self.waitlist = Waitlist(machine, self.symbols, alarms=self.restarts)
        self.restarts.executive = self.executive
        self.restarts.waitlist = self.waitlist
        self.pinball = Pinball(machine, self.symbols, executive=self.executive,
                               restarts=self.restarts, display=self.display, nouns=nouns)
        self.display.pinball = self.pinball
        traps = {"INTPRET": self.symbols["INTPRET"], "INTPRET3": self.symbols["INTPRET"] + 3,
                 "DANZIG": self.symbols["DANZIG"], "NOIBNKSW": self.symbols["NOIBNKSW"]}
        self.interp = Interpreter(machine, traps, on_newjob=self.executive.chang2,
                                  on_alarm=lambda code: self.restarts.alarm(code, charge=False),
                                  on_abort=lambda code: self.restarts.poodoo(code),
                                  catch_up=machine.catch_up)
        self.executive.interp = self.interp
        self.table: dict[int, object] = {}
        kinds = {"INTPRET3": INTPRET3, "DANZIG": DANZIG, "NOIBNKSW": NOIBNKSW}
        self.table[_full(traps["INTPRET"])] = self.interp.enter_intpret
        for name in ("INTPRET3", "DANZIG", "NOIBNKSW"):
            self.table[_full(traps[name])] = (lambda k: lambda budget: self.interp.enter(k, budget))(
                kinds[name])
        for svc in (self.executive, self.waitlist, self.restarts, self.display, self.pinball):
            for name in svc.SERVICES:
                if name in self.symbols:
                    fn = getattr(svc, name)
                    self.table[_full(self.symbols[name])] = (lambda f: lambda budget: f())(fn)
        if "NATIVE" in self.symbols:
            self.table[_full(self.symbols["NATIVE"])] = self._missing
        for full in self.table:
            machine.set_trap(full)

    def _missing(self, budget) -> None:
        q = int(self.m.mem[Lay.Q]) & 0o7777
        raise MissingService(f"the rope reached NATIVE (after a TC from {q - 1:04o}, BB "
                             f"{int(self.m.mem[Lay.BB]):05o}): an entry point without its "
                             "service")

    def run(self, mct: int | None = None, *, until_mct: int | None = None):
        """Run the machine with its native services for ``mct`` cycles (or until ``until_mct``);
        returns the last Stop that no service took."""
        m = self.m
        target = until_mct if until_mct is not None else m.mct + int(mct)
        stop = None
        while m.mct < target:
            stop = m.run(until_mct=target)
            if stop.reason != Lay.STOP_TRAP:
                return stop
            fn = self.table.get(m.full_address(m.z))
            if fn is None:
                return stop
            fn(target)
            m.catch_up()  # the time the service charged: timers, counters, alarm monitors
        return stop

    def duty_cycle(self, since_mct: int = 0, idle_at_since: int = 0) -> float:
        """Share of MCTs outside the idle job since ``since_mct`` (idle MCTs then given)."""
        span = self.m.mct - since_mct
        if span <= 0:
            return 0.0
        idle = self.executive.idle_total() - idle_at_since
        return 1.0 - idle / span
