"""The LGC as a user sees it: a machine, its rope, one clock, and (later) its devices.

This is the only module that wires the CPU to what surrounds it; today that is the rope, the
snapshot files and the trace/final-state reports.

>>> from agc import LGC
>>> lgc = LGC.demo()
>>> stop = lgc.run(seconds=1.0)
>>> lgc.read(0o100)  # T3RUPTs in the first second: at 15 ms, then every 20 ms
50
"""

from __future__ import annotations

from pathlib import Path

from . import layout as Lay
from .cpu.machine import Machine, Stop


class LGC:
    """A Block II LM Guidance Computer.

    Args:
        rope: a path to a ``.bin`` rope, a :class:`agc.rope.Rope`, or None for an empty rope.
        engine: ``"kernel"`` (numba, fast) or ``"reference"`` (pure Python, traceable).
        alarms: which hardware alarms may restart the machine (``agc.layout.ALARM_*`` bits).
        check_parity: check fixed-memory parity (None: when the rope carries parity bits).
    """

    def __init__(self, rope=None, *, engine: str = "kernel", alarms: int = Lay.ALARM_ALL,
                 check_parity: bool | None = None):
        self.machine = Machine(engine=engine, alarms=alarms)
        self.symbols: dict[str, int] = {}
        self.erasable: dict[str, int] = {}  # erasable symbols: flat addresses (bank*0400+offset)
        self.rope_path: str | None = None
        self.os = None  # the native operating layer (agc.sched), when the rope has its entries
        if rope is not None:
            self.load_rope(rope, check_parity=check_parity)

    @classmethod
    def system(cls, source: str | None = None, *, extra: str = "", **kw) -> "LGC":
        """An LGC running the project rope with its native operating layer.

        ``source``: an AGC source file (default programs/system/main.agc); ``extra``: source text
        appended to it (tests add jobs, tasks and a restart table this way)."""
        from .asm import assemble, assemble_text

        path = Path(source) if source else SYSTEM_SOURCE
        if extra:
            text = path.read_text() + "\n" + extra
            cwd = Path.cwd()
            import os

            os.chdir(path.parent)
            try:
                asm = assemble_text(text, name=path.name)
            finally:
                os.chdir(cwd)
        else:
            asm = assemble(path)
        if not asm.ok:
            raise ValueError(str(asm.errors[0]))
        return cls.from_assembly(asm, **kw)

    @classmethod
    def from_assembly(cls, asm, *, nouns_file=None, **kw) -> "LGC":
        """An LGC with an assembled rope, its symbols, and the native services it has entries
        for.  ``nouns_file``: the rope's noun table (default: ``nouns.toml`` beside its main
        source, if there is one; agc.sched.nouns)."""
        from .sched import OperatingLayer

        lgc = cls(**kw)
        asm.rope.install(lgc.machine)
        lgc.rope_path = str(asm.files[0]) if getattr(asm, "files", None) else "<assembled>"
        lgc.typed_symbols = asm.symbols
        for name, sym in asm.symbols.items():
            if sym.value is None:
                continue
            lgc.symbols[name] = int(sym.value)
            if sym.kind == "E":
                lgc.erasable[name] = int(sym.value)
        if "INTPRET" in lgc.symbols and "GOPROG" in lgc.symbols:
            nouns = None
            if nouns_file is None and getattr(asm, "files", None):
                cand = Path(asm.files[0]).parent / "nouns.toml"
                nouns_file = cand if cand.exists() else None
            if nouns_file is not None:
                from .sched.nouns import load_table

                nouns = load_table(nouns_file, asm.symbols)
            lgc.os = OperatingLayer(lgc.machine, lgc.symbols, nouns=nouns)
        return lgc

    @classmethod
    def demo(cls, **kw) -> "LGC":
        """An LGC loaded with the hand-encoded demonstration rope (agc.demo)."""
        from .demo import build_demo_rope

        lgc = cls(**kw)
        rom, symbols = build_demo_rope()
        m = lgc.machine
        m.rom[:] = rom
        for i in range(Lay.FIXED_WORDS):
            m.parity[i] = 1 - (bin(int(rom[i])).count("1") & 1)
        lgc.symbols = symbols
        lgc.rope_path = "<demo>"
        return lgc

    # --- rope and state --------------------------------------------------------------------
    def load_rope(self, rope, *, check_parity: bool | None = None) -> None:
        from .rope import Rope, load_rope

        if not isinstance(rope, Rope):
            if str(rope).lower().endswith(".binsource"):
                from .binsource import load_binsource

                rope = load_binsource(rope)
            else:
                rope = load_rope(rope, check_parity=check_parity)
        rope.install(self.machine, check_parity=check_parity)
        self.rope_path = str(rope.path) if rope.path else None

    def load_pad(self, path) -> int:
        """Apply a pad load (TOML, docs/padload.md) by the rope's typed symbols."""
        from .padload import load_pad

        syms = getattr(self, "typed_symbols", None)
        if syms is None:
            raise ValueError("pad loads need the rope's symbol table (an assembled rope)")
        return load_pad(path, syms, self.machine)

    def save_snapshot(self, path) -> None:
        from .snapshot import save_snapshot

        save_snapshot(self.machine, path)

    def restore_snapshot(self, path) -> None:
        from .snapshot import restore_snapshot

        restore_snapshot(self.machine, path)

    # --- running ---------------------------------------------------------------------------
    @property
    def mct(self) -> int:
        return self.machine.mct

    @property
    def seconds(self) -> float:
        """LGC time since power-up, from the MCT count."""
        return self.machine.mct * Lay.MCT_SECONDS

    def run(self, seconds: float | None = None, *, mct: int | None = None,
            until_mct: int | None = None, instructions: int | None = None, trace=None) -> Stop:
        """Run for ``seconds`` of LGC time (or ``mct`` cycles, or until an absolute MCT)."""
        if seconds is not None:
            mct = round(seconds * Lay.MCT_PER_SECOND)
        if self.os is not None and instructions is None and trace is None:
            return self.os.run(mct, until_mct=until_mct)
        return self.machine.run(mct, until_mct=until_mct, instructions=instructions, trace=trace)

    def step(self, trace=None) -> Stop:
        return self.machine.step(trace=trace)

    def run_until(self, addr12: int, *, max_mct: int = 10_000_000) -> Stop:
        return self.machine.run_until(addr12, max_mct=max_mct)

    # --- memory and channels -------------------------------------------------------------
    def address(self, name_or_addr) -> int:
        if isinstance(name_or_addr, str):
            if name_or_addr in self.symbols:
                return self.symbols[name_or_addr]
            if name_or_addr in Lay.REGISTER_ADDRESSES:
                return Lay.REGISTER_ADDRESSES[name_or_addr]
            raise KeyError(f"unknown symbol {name_or_addr!r}")
        return int(name_or_addr)

    def read(self, addr, offset: int = 0) -> int:
        """The word at a symbol (+ offset) or a 12-bit address (current banks).  An erasable
        symbol is read where it is (its own bank), whatever EB holds."""
        if isinstance(addr, str) and addr in self.erasable:
            return int(self.machine.mem[self.erasable[addr] + offset]) & 0o77777
        return self.machine.read(self.address(addr) + offset)

    def write(self, addr, value: int) -> None:
        self.machine.write(self.address(addr), value)

    def read_channel(self, ch: int) -> int:
        return self.machine.read_channel(ch)

    def set_input(self, ch: int, value: int, mask: int = 0o77777) -> None:
        self.machine.set_input(ch, value, mask)

    def queue_counter(self, counter, kind, count: int = 1, *, at: int | None = None,
                      interval: int = 0) -> None:
        self.machine.queue_counter(self.address(counter), kind, count, at=at, interval=interval)

    def press_key(self, code: int) -> None:
        """Put a 5-bit key code on channel 15 and raise KEYRUPT1 (REF §6)."""
        self.machine.set_input(Lay.CH_MNKEYIN, code & 0o37, 0o37)
        self.machine.request_interrupt(Lay.RUPT_KEY1)

    # --- reports ---------------------------------------------------------------------------
    def final_state(self) -> list[str]:
        return final_state_lines(self.machine)


SYSTEM_SOURCE = Path(__file__).resolve().parents[1] / "programs" / "system" / "main.agc"


def final_state_lines(m: Machine) -> list[str]:
    """The final-state report of docs/trace.md: one ``NAME=octal`` item per line."""
    out = [f"MCT={m.mct}", f"INSTRUCTIONS={m.instructions}"]
    for name, reg in (("A", Lay.A), ("L", Lay.L), ("Q", Lay.Q)):
        out.append(f"{name}={int(m.mem[reg]):06o}")
    for name, reg in (("EB", Lay.EB), ("FB", Lay.FB), ("Z", Lay.Z), ("BB", Lay.BB)):
        out.append(f"{name}={int(m.mem[reg]):05o}")
    out.append(f"SUPERBANK={m.superbank:o}")
    for name in ("TIME1", "TIME2", "TIME3", "TIME4", "TIME5", "TIME6"):
        out.append(f"{name}={int(m.mem[Lay.REGISTER_ADDRESSES[name]]):05o}")
    for ch in range(Lay.N_CHANNELS):
        if ch in (1, 2):
            continue
        v = int(m.chan[ch])
        if v:
            out.append(f"CH{ch:04o}={v:05o}")
    for i in range(8, Lay.ERASABLE_WORDS):
        v = int(m.mem[i])
        if v:
            bank, off = divmod(i, Lay.ERASABLE_BANK_WORDS)
            out.append(f"E{bank},{0o1400 + off:04o}={v:05o}")
    return out


def write_rope_file(path, rom, parity=True) -> None:
    """Save fixed memory (rom index order) as a community ``.bin`` rope."""
    from .rope import save_rope

    save_rope(rom, Path(path), parity=parity)
