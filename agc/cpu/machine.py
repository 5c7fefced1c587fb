"""The machine: the state arrays of one LGC and the two engines that run them.

``Machine`` owns the flat arrays described in :mod:`agc.layout` and runs them with either the
numba kernel (``engine="kernel"``, fast) or the pure-Python reference stepper
(``engine="reference"``, slow, traceable).  Both implement docs/cpu.md exactly, so a machine
can switch engines at any boundary.

>>> from agc.cpu.machine import Machine
>>> m = Machine()
>>> m.z
2048
>>> oct(m.z)
'0o4000'
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import layout as Lay
from ..layout import (
    A, BB, CTRQ_CAP, CTRQ_COLS, EB, ERASABLE_WORDS, FB, FIXED_WORDS, L, N_CHANNELS, NEVER,
    Q, ST_SIZE, TRAP_SIZE, Z,
)


_NATIVE_WORK = []


def _native_work():
    """The kernel's native_work_k, imported once (the kernel module compiles on first use)."""
    if not _NATIVE_WORK:
        from .kernel import native_work_k

        _NATIVE_WORK.append(native_work_k)
    return _NATIVE_WORK[0]


class MachineError(ValueError):
    """A request the machine cannot honour (address out of range, full counter queue...)."""


@dataclass(frozen=True)
class Stop:
    """Why a run returned: ``reason`` is one of ``agc.layout.STOP_*``."""

    reason: int
    mct: int
    channel: int = -1
    value: int = 0

    @property
    def name(self) -> str:
        return Lay.STOP_NAMES.get(self.reason, str(self.reason))


class Machine:
    """One Block II LGC: memory, registers, channels, counters, and an engine to run them."""

    def __init__(self, *, engine: str = "kernel", alarms: int = Lay.ALARM_ALL):
        self.rom = np.zeros(FIXED_WORDS, dtype=np.int64)
        self.parity = np.zeros(FIXED_WORDS, dtype=np.int64)
        self.mem = np.zeros(ERASABLE_WORDS, dtype=np.int64)
        self.chan = np.zeros(N_CHANNELS, dtype=np.int64)
        self.st = np.zeros(ST_SIZE, dtype=np.int64)
        self.ctrq = np.zeros((CTRQ_CAP, CTRQ_COLS), dtype=np.int64)
        self.traps = np.zeros(TRAP_SIZE, dtype=np.uint8)
        self.watch = np.zeros(N_CHANNELS, dtype=np.uint8)
        self.dout = np.zeros((0o100, 2), dtype=np.int64)
        self.engine = engine
        self.power_up(alarms=alarms)

    # --- power-up ------------------------------------------------------------------------
    def power_up(self, *, alarms: int | None = None) -> None:
        """Power-on state: erasable cleared, Z = 04000, input channels at their idle values.

        The rope (``rom``/``parity``), traps and watches are kept.
        """
        if alarms is None:
            alarms = int(self.st[Lay.S_ALARM_ENABLE])
        check_parity = int(self.st[Lay.S_CHECK_PARITY])  # a property of the installed rope
        self.mem[:] = 0
        self.chan[:] = 0
        self.st[:] = 0
        self.ctrq[:] = 0
        self.dout[:] = 0
        for ch, v in Lay.POWERUP_CHANNELS.items():
            self.chan[ch] = v
        self.mem[Z] = Lay.GOJAM_VECTOR
        self.st[Lay.S_INTEN] = 1
        self.st[Lay.S_NEXT_TICK] = (80 + 2) // 3
        self.st[Lay.S_CQ_DUE] = NEVER
        self.st[Lay.S_DOWNRUPT_AT] = -1
        self.st[Lay.S_ALARM_ENABLE] = alarms
        self.st[Lay.S_RESTART_LAMP] = 1
        self.st[Lay.S_CHECK_PARITY] = check_parity

    # --- registers -----------------------------------------------------------------------
    def _reg(self, i: int) -> int:
        return int(self.mem[i])

    a = property(lambda self: self._reg(A), lambda self, v: self._set_reg(A, v))
    l = property(lambda self: self._reg(L), lambda self, v: self._set_reg(L, v))  # noqa: E741
    q = property(lambda self: self._reg(Q), lambda self, v: self._set_reg(Q, v))
    z = property(lambda self: self._reg(Z), lambda self, v: self._set_reg(Z, v))
    eb = property(lambda self: self._reg(EB))
    fb = property(lambda self: self._reg(FB))
    bb = property(lambda self: self._reg(BB))

    def _set_reg(self, i: int, v: int) -> None:
        if i in (A, L, Q):
            self.mem[i] = v & 0o177777
        else:
            self.mem[i] = v & 0o7777

    def set_banks(self, *, eb: int | None = None, fb: int | None = None) -> None:
        """Select erasable bank ``eb`` (0-7) and/or fixed bank ``fb`` (0-037), keeping BB in step."""
        if eb is not None:
            self.mem[EB] = (eb & 7) << 8
        if fb is not None:
            self.mem[FB] = (fb & 0o37) << 10
        self.mem[BB] = int(self.mem[FB]) | (int(self.mem[EB]) >> 8)

    @property
    def mct(self) -> int:
        """Memory cycles since power-up."""
        return int(self.st[Lay.S_MCT])

    @property
    def instructions(self) -> int:
        return int(self.st[Lay.S_NINSTR])

    @property
    def superbank(self) -> int:
        return (int(self.chan[Lay.CH_SUPERBNK]) >> 4) & 7

    # --- memory by address ---------------------------------------------------------------
    def resolve(self, addr12: int) -> tuple[str, int]:
        """Map a 12-bit address to ``("E", mem index)`` or ``("F", rom index)`` with the
        current bank registers and superbank bit."""
        if not 0 <= addr12 <= 0o7777:
            raise MachineError(f"address {addr12:o} out of range 0-7777")
        if addr12 < 0o1400:
            return "E", addr12
        if addr12 < 0o2000:
            return "E", ((int(self.mem[EB]) >> 8) & 7) * 0o400 + (addr12 - 0o1400)
        if addr12 < 0o4000:
            bank = (int(self.mem[FB]) >> 10) & 0o37
            if bank >= 0o30 and int(self.chan[Lay.CH_SUPERBNK]) & 0o100:
                bank += 0o10
            if bank >= Lay.FIXED_BANKS:
                raise MachineError(f"fixed bank {bank:o} does not exist")
            return "F", bank * 0o2000 + (addr12 - 0o2000)
        if addr12 < 0o6000:
            return "F", 2 * 0o2000 + (addr12 - 0o4000)
        return "F", 3 * 0o2000 + (addr12 - 0o6000)

    def read(self, addr12: int) -> int:
        """The word at a 12-bit address as the CPU would see it (A, L, Q: 16 bits)."""
        kind, i = self.resolve(addr12)
        return int(self.mem[i]) if kind == "E" else int(self.rom[i])

    def write(self, addr12: int, value: int) -> None:
        """Store a word at an erasable 12-bit address (no editing, no side effects)."""
        kind, i = self.resolve(addr12)
        if kind != "E":
            raise MachineError(f"address {addr12:04o} is fixed memory")
        self.mem[i] = value & (0o177777 if i in (A, L, Q) else 0o77777)

    def read_erasable(self, bank: int, offset: int) -> int:
        self._check_erasable(bank, offset)
        return int(self.mem[bank * 0o400 + offset])

    def write_erasable(self, bank: int, offset: int, value: int) -> None:
        self._check_erasable(bank, offset)
        i = bank * 0o400 + offset
        self.mem[i] = value & (0o177777 if i in (A, L, Q) else 0o77777)

    def read_fixed(self, bank: int, offset: int) -> int:
        self._check_fixed(bank, offset)
        return int(self.rom[bank * 0o2000 + offset])

    def write_fixed(self, bank: int, offset: int, value: int) -> None:
        """Poke a word into the rope (tests and hand-built ropes); parity set to odd."""
        self._check_fixed(bank, offset)
        i = bank * 0o2000 + offset
        self.rom[i] = value & 0o77777
        self.parity[i] = 1 - (bin(value & 0o77777).count("1") & 1)

    def load_fixed(self, addr12: int, words, *, bank: int | None = None) -> None:
        """Poke consecutive words starting at a 12-bit fixed address (``bank`` for 2000-3777)."""
        for k, w in enumerate(words):
            a = addr12 + k
            if a >= 0o4000:
                b, off = (2, a - 0o4000) if a < 0o6000 else (3, a - 0o6000)
            else:
                if bank is None:
                    raise MachineError("switched fixed address needs a bank")
                b, off = bank, a - 0o2000
            self.write_fixed(b, off, w)

    @staticmethod
    def _check_erasable(bank: int, offset: int) -> None:
        if not (0 <= bank < Lay.ERASABLE_BANKS and 0 <= offset < 0o400):
            raise MachineError(f"erasable E{bank},{offset:o} out of range")

    @staticmethod
    def _check_fixed(bank: int, offset: int) -> None:
        if not (0 <= bank < Lay.FIXED_BANKS and 0 <= offset < 0o2000):
            raise MachineError(f"fixed {bank:o},{offset:o} out of range")

    # --- channels ------------------------------------------------------------------------
    def read_channel(self, ch: int) -> int:
        if not 0 <= ch < N_CHANNELS:
            raise MachineError(f"channel {ch:o} out of range 0-777")
        if ch in (1, 2):
            return int(self.mem[ch])
        return int(self.chan[ch])

    def set_input(self, ch: int, value: int, mask: int = 0o77777) -> None:
        """Set input bits of a channel (as a device does): bits in ``mask`` take ``value``."""
        if not 0 <= ch < N_CHANNELS:
            raise MachineError(f"channel {ch:o} out of range 0-777")
        old = int(self.chan[ch])
        self.chan[ch] = (old & ~mask & 0o77777) | (value & mask & 0o77777)

    def relay_rows(self) -> list[int]:
        """The last channel-10 relay word written for each row 0-15."""
        return [int(x) for x in self.st[Lay.S_OUT10:Lay.S_OUT10 + 16]]

    # --- interrupts, counters, restarts ---------------------------------------------------
    def request_interrupt(self, n: int) -> None:
        """Raise interrupt request ``n`` (1 = T6RUPT ... 10 = RUPT10)."""
        if not 1 <= n <= Lay.N_RUPTS:
            raise MachineError(f"interrupt {n} out of range 1-10")
        self.st[Lay.S_RUPTREQ] |= 1 << n

    @property
    def pending_interrupts(self) -> list[int]:
        r = int(self.st[Lay.S_RUPTREQ])
        return [n for n in range(1, Lay.N_RUPTS + 1) if r & (1 << n)]

    def queue_counter(self, counter: int, kind: int | str, count: int = 1, *,
                      at: int | None = None, interval: int = 0) -> None:
        """Queue ``count`` unprogrammed sequences of ``kind`` on ``counter``.

        The first pulse is due at MCT ``at`` (default: now); later ones ``interval`` MCT after
        the previous pulse was serviced (0 = at the next instruction boundary).
        """
        if isinstance(kind, str):
            try:
                kind = Lay.SEQ_CODES[kind.upper()]
            except KeyError:
                raise MachineError(f"unknown counter sequence {kind!r}") from None
        if kind not in Lay.SEQ_NAMES:
            raise MachineError(f"unknown counter sequence {kind}")
        if not Lay.FIRST_COUNTER <= counter <= Lay.LAST_COUNTER:
            raise MachineError(f"{counter:o} is not a counter cell (024-060)")
        if count <= 0:
            return
        due = self.mct if at is None else int(at)
        free = np.flatnonzero(self.ctrq[:, Lay.Q_COUNT] <= 0)
        if free.size == 0:
            raise MachineError("counter queue full")
        row = self.ctrq[free[0]]
        row[Lay.Q_DUE], row[Lay.Q_CTR], row[Lay.Q_KIND] = due, counter, kind
        row[Lay.Q_COUNT], row[Lay.Q_INTERVAL] = count, max(0, int(interval))
        self.st[Lay.S_CQ_DUE] = min(int(self.st[Lay.S_CQ_DUE]), due)

    def pending_counts(self) -> int:
        return int(self.ctrq[:, Lay.Q_COUNT].clip(min=0).sum())

    def catch_up(self) -> None:
        """Do the hardware work due by now (scaler ticks, timers, counter requests), as the CPU
        does between instructions; native services call this after charging their MCTs.  The
        TC-trap monitor counts the service as the TCs and other instructions it stands for."""
        st = self.st
        # nothing due: skip the call (a tick is due every 26.7 MCT, so this is the rare case)
        now = st[Lay.S_MCT]
        if now < st[Lay.S_NEXT_TICK] and now < st[Lay.S_CQ_DUE] and not (
                0 <= st[Lay.S_DOWNRUPT_AT] <= now) and st[Lay.S_PARITY_FAIL] == 0:
            return
        _native_work()(self.mem, self.chan, st, self.ctrq, self.dout)

    def gojam(self) -> None:
        """Force a hardware restart (GOJAM), as a restart-monitor alarm would."""
        from .kernel import gojam_k

        gojam_k(self.mem, self.chan, self.st)

    # --- traps and watches ---------------------------------------------------------------
    def full_address(self, addr12: int) -> int:
        """Full (trap-space) address of a 12-bit address under the current banks."""
        kind, i = self.resolve(addr12)
        return i if kind == "F" else Lay.TRAP_ERASABLE_BASE + i

    def set_trap(self, full: int, on: bool = True) -> None:
        if not 0 <= full < TRAP_SIZE:
            raise MachineError(f"trap address {full} out of range")
        self.traps[full] = 1 if on else 0

    def watch_channel(self, ch: int, on: bool = True) -> None:
        if not 0 <= ch < N_CHANNELS:
            raise MachineError(f"channel {ch:o} out of range 0-777")
        self.watch[ch] = 1 if on else 0

    # --- running -------------------------------------------------------------------------
    def run(self, mct: int | None = None, *, until_mct: int | None = None,
            instructions: int | None = None, trace=None) -> Stop:
        """Run for ``mct`` more memory cycles (or until ``until_mct``, or for ``instructions``).

        Returns at the first boundary where a budget is exhausted, before an instruction at
        a trap address, or after an instruction that wrote a watched channel.  ``trace``
        (reference engine only) is called with a :class:`agc.cpu.reference.TraceRecord` after
        each instruction or interrupt entry.
        """
        target = NEVER
        if mct is not None:
            target = self.mct + int(mct)
        if until_mct is not None:
            target = min(target, int(until_mct))
        itarget = NEVER if instructions is None else self.instructions + int(instructions)
        if target == NEVER and itarget == NEVER:
            raise MachineError("run() needs mct, until_mct or instructions")
        if trace is not None or self.engine == "reference":
            from .reference import run_reference

            reason = run_reference(self.mem, self.rom, self.parity, self.chan, self.st,
                                   self.ctrq, self.traps, self.watch, self.dout, target,
                                   itarget, trace)
        else:
            from .kernel import run_k

            reason = run_k(self.mem, self.rom, self.parity, self.chan, self.st, self.ctrq,
                           self.traps, self.watch, self.dout, target, itarget)
        reason = int(reason)
        if reason == Lay.STOP_TRAP:
            self.st[Lay.S_TRAP_SKIP] = 1  # resuming executes the trapped instruction
        if reason == Lay.STOP_CHANNEL:
            return Stop(reason, self.mct, int(self.st[Lay.S_STOP_CH]), int(self.st[Lay.S_STOP_VAL]))
        return Stop(reason, self.mct)

    def step(self, trace=None) -> Stop:
        """Execute exactly one instruction (with any counter work and interrupt entry first)."""
        return self.run(instructions=1, trace=trace)

    def run_until(self, addr12: int, *, max_mct: int = 10_000_000, trace=None) -> Stop:
        """Run until the next instruction to execute is at ``addr12`` (under the banks in force
        when it is reached) or ``max_mct`` cycles pass."""
        full = self.full_address(addr12) if addr12 < 0o2000 or addr12 >= 0o4000 else None
        if full is None:
            full = self.full_address(addr12)
        had = self.traps[full]
        self.traps[full] = 1
        try:
            return self.run(max_mct, trace=trace)
        finally:
            self.traps[full] = had

    def copy(self) -> "Machine":
        """An independent copy of the whole machine."""
        m = Machine.__new__(Machine)
        for name in ("rom", "parity", "mem", "chan", "st", "ctrq", "traps", "watch", "dout"):
            setattr(m, name, getattr(self, name).copy())
        m.engine = self.engine
        return m

    def state_equal(self, other: "Machine") -> bool:
        """True if both machines are in bit-identical states."""
        return all(np.array_equal(getattr(self, n), getattr(other, n))
                   for n in ("rom", "parity", "mem", "chan", "st", "ctrq", "traps", "watch",
                             "dout"))
