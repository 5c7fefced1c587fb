"""Run interpretive code on the flight interpreter (Luminary099 in our emulator) and record
what it computes: the oracle that agc's native interpreter is checked against.

This is a developer tool, not part of the package: it needs the community's Luminary099
source (virtualagc, ``Luminary099/``), which the repository does not carry.  Its recordings
(JSON under ``tests/interp/data/``) are what CI uses.

How a case runs: our assembler builds Luminary099 (for its symbols and rope); the snippet
``TC INTPRET / <interpretive lines> / EXIT / TCF DONE`` is assembled at the start of fixed
bank 30 (P20-P25 code the interpreter never calls) and overlaid on that rope; the machine is
set up with interrupts off, NEWJOB = +0, FIXLOC = VAC1 (0401), the given MPAC/MODE/cells,
then run from the ``TC INTPRET`` until ``DONE`` or an abort entry (POODOO/BAILOUT/ABORT).

    from tools.flight_oracle import FlightInterpreter
    fi = FlightInterpreter("/path/to/Luminary099")
    r = fi.run(["DLOAD DAD", "OPA", "OPB"], cells={0o1100: [0o10000, 0], 0o1102: [0o4000, 1]})
    r["mpac"], r["mode"], r["ovfind"], r["mct"]

Timing: ``mct`` runs from the ``TC INTPRET`` to ``DONE``; it includes ``TC INTPRET``'s 26 MCT
to the first op and EXIT's 12 (interpreter_timing.md).  Interrupts are off, but the timers
still count: ``ctr`` is the counter cycles they stole during the run (1 MCT each), which
``mct`` includes.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agc import layout as Lay  # noqa: E402
from agc.asm import assemble, assemble_text  # noqa: E402
from agc.cpu.machine import Machine  # noqa: E402
from agc.interp.runner import fixed_fixed_full  # noqa: E402

ORACLE_BANK = 0o30
VAC = 0o401          # VAC1: the job's VAC area, FIXLOC
# job cells (REF §7)
MPAC, MODE, LOC, BANKSET, PUSHLOC, PRIORITY = 0o154, 0o163, 0o164, 0o165, 0o166, 0o167
FIXLOC, OVFIND, NEWJOB, FAILREG = 0o120, 0o121, 0o067, 0o375
STATE = 0o74         # flagwords, 12 of them in Luminary099
# Luminary099's interpreter entry points and abort entries (fixed-fixed), as our assembler
# places them; a native run traps there, so recordings replay on an empty rope.
LUMINARY099_ENTRIES = {"INTPRET": 0o6037, "DANZIG": 0o6061, "NOIBNKSW": 0o6063,
                       "POODOO": 0o5652, "BAILOUT": 0o5634, "ABORT": 0o5644, "CCSHOLE": 0o5705,
                       "CURTAINS": 0o5711}


class FlightInterpreter:
    """Luminary099's interpreter running in the emulator (reference engine off: numba kernel)."""

    def __init__(self, source_dir: str | os.PathLike | None = None, *,
                 cache: str | os.PathLike | None = None):
        """``source_dir``: the Luminary099 source; None for a machine with an empty rope, on
        which only ``native=True`` runs are possible (what CI does)."""
        import numpy as np

        self._cache: dict[str, tuple] = {}
        if source_dir is None:
            self.symbols = dict(LUMINARY099_ENTRIES)
            self.rom = np.zeros(Lay.FIXED_WORDS, dtype=np.int64)
            self.flight = False
            return
        self.flight = True
        src = Path(source_dir)
        cache = Path(cache) if cache else Path("/tmp/flight_oracle_cache")
        cache.mkdir(parents=True, exist_ok=True)
        sym_path = cache / "luminary099_symbols.json"
        rope_path = cache / "luminary099.npy"
        if sym_path.exists() and rope_path.exists():
            self.symbols = json.loads(sym_path.read_text())
            self.rom = np.load(rope_path)
        else:
            cwd = os.getcwd()
            try:
                os.chdir(src)
                a = assemble("MAIN.agc")
            finally:
                os.chdir(cwd)
            if not a.ok:
                raise RuntimeError(f"Luminary099 did not assemble: {a.errors[0]}")
            self.symbols = {s["name"]: s["value"] for s in json.loads(a.symbols_json())["symbols"]
                            if s["value"] is not None}
            self.rom = np.array(a.rope.words, dtype=np.int64)
            sym_path.write_text(json.dumps(self.symbols))
            np.save(rope_path, self.rom)
        for k, v in LUMINARY099_ENTRIES.items():
            if int(self.symbols[k]) != v:
                raise RuntimeError(f"Luminary099 {k} is at {int(self.symbols[k]):o}, not {v:o}")

    def address(self, name: str) -> int:
        return int(self.symbols[name])

    # --- building the snippet ------------------------------------------------------------
    def _equates(self) -> str:
        names = ["INTPRET", "DANZIG"]
        return "".join(f"{n:<8}EQUALS  {self.symbols[n]:o}\n" for n in names)

    def build(self, lines: list[str], symbols: dict[str, int] | None = None) -> tuple:
        """Assemble a snippet; returns (words, done_offset). ``symbols``: name -> address
        (octal erasable ECADR, or a fixed address the snippet defines itself)."""
        key = json.dumps([lines, sorted((symbols or {}).items(), key=str)])
        if key in self._cache:
            return self._cache[key]
        text = self._equates()
        for n, v in sorted((symbols or {}).items()):
            if isinstance(v, str):  # a number as written, e.g. a flag number "48D"
                text += f"{n}\t=\t{v}\n"
            elif v < 0o4000:  # an erasable cell: declare it as one, so it is an address
                text += f"        SETLOC  {v:o}\n{n:<8}ERASE\n"
            else:
                text += f"{n:<8}EQUALS  {v:o}\n"
        text += f"        BANK    {ORACLE_BANK:o}\n"
        text += "ORACLE  TC      INTPRET\n"
        for ln in lines:
            ln = ln.rstrip()
            if ln.startswith("@"):       # "@LABEL OP ...": a labelled line
                label, _, rest = ln[1:].partition(" ")
                text += f"{label:<8}{rest.strip()}\n"
            else:
                text += "        " + ln.strip() + "\n"
        text += "        EXIT\n"
        text += "DONE    TCF     DONE\n"
        a = assemble_text(text, buggers=False)
        if not a.ok:
            raise ValueError("snippet: " + "; ".join(str(d) for d in a.errors[:3]) + "\n" + text)
        base = ORACLE_BANK * 0o2000
        words = [int(w) for w in a.rope.words[base:base + 0o2000]]
        used = max(i for i, w in enumerate(words) if w != 0 or i == 0) + 1
        done_off = a.address_of("DONE").offset
        out = (words[:used + 1], done_off, a)
        self._cache[key] = out
        return out

    # --- running -------------------------------------------------------------------------
    def run(self, lines: list[str], *, symbols: dict[str, int] | None = None,
            mpac: list[int] | None = None, mode: int = 0, cells: dict[int, list[int]] | None = None,
            pushloc: int = 0, vac: dict[int, int] | None = None, ovfind: int = 0,
            flags: dict[int, int] | None = None, max_mct: int = 200_000,
            read: dict[str, tuple[int, int]] | None = None, native: bool = False) -> dict:
        """Run one snippet. ``cells``: erasable address (12-bit unswitched, or E-bank ECADR
        >= 01400 as bank*0400+offset... given as the interpretive ECADR) -> words.
        ``vac``: VAC-relative offset -> word (push-down list, X1=38, X2=39, S1=40, S2=41).
        ``read``: name -> (ECADR, count) to read back after the run."""
        if not native and not self.flight:
            raise RuntimeError("no flight rope: only native runs")
        words, done_off, _ = self.build(lines, symbols)
        m = Machine(alarms=0)
        m.rom[:] = self.rom
        base = ORACLE_BANK * 0o2000
        m.rom[base:base + len(words)] = words
        m.power_up()
        m.st[Lay.S_INTEN] = 0
        m.set_banks(eb=0, fb=ORACLE_BANK)
        mem = m.mem
        mem[FIXLOC] = VAC
        mem[PUSHLOC] = VAC + pushloc
        mem[OVFIND] = ovfind
        mem[NEWJOB] = 0
        mem[MODE] = mode
        mem[PRIORITY] = 0o20000 + VAC  # a plausible running job (priority 20, VAC1)
        mem[VAC - 1] = 0  # VAC1USE: taken
        for i, w in enumerate(mpac or [0] * 7):
            mem[MPAC + i] = w
        for off, w in (vac or {}).items():
            mem[VAC + off] = w
        for addr, ws in (cells or {}).items():
            for i, w in enumerate(ws):
                mem[_ecadr_index(addr + i)] = w
        for word, w in (flags or {}).items():
            mem[STATE + word] = w
        m.z = 0o2000  # ORACLE, in bank 30
        full_done = ORACLE_BANK * 0o2000 + done_off
        m.set_trap(full_done)
        stops = {}
        for n in ("POODOO", "BAILOUT", "ABORT", "CCSHOLE", "CURTAINS"):
            stops[int(self.symbols[n])] = n
        for a12 in stops:
            m.set_trap(fixed_fixed_full(a12))
        start = m.mct
        ctr0 = int(m.st[Lay.S_CTR_CYCLES])
        aborted = []
        if native:
            from agc.interp.dispatch import Interpreter
            from agc.interp.runner import run as run_native

            def on_alarm(code):
                for i in range(3):
                    if mem[FAILREG + i] == 0:
                        mem[FAILREG + i] = code
                        return

            def on_abort(code):
                aborted.append(code)
                on_alarm(code)
                m.z = int(self.symbols["POODOO"])

            s = self.symbols
            interp = Interpreter(m, {"INTPRET": s["INTPRET"], "INTPRET3": s["INTPRET"] + 3,
                                     "DANZIG": s["DANZIG"], "NOIBNKSW": s["NOIBNKSW"]},
                                 on_alarm=on_alarm, on_abort=on_abort, catch_up=None)
            stop = run_native(m, interp, max_mct)
        else:
            stop = m.run(max_mct)
        pc = m.z
        where = "DONE" if (stop.reason == Lay.STOP_TRAP and pc == 0o2000 + done_off) else \
            stops.get(pc, f"stop {stop.name} at {pc:o}")
        res = {
            "end": where,
            "mct": m.mct - start,
            "ctr": int(m.st[Lay.S_CTR_CYCLES]) - ctr0,  # counter cycles stolen during the run
            "mpac": [int(mem[MPAC + i]) for i in range(7)],
            "mode": int(mem[MODE]),
            "ovfind": int(mem[OVFIND]),
            "pushloc": int(mem[PUSHLOC]) - VAC,
            "vac": [int(mem[VAC + i]) for i in range(43)],
            "failreg": [int(mem[FAILREG + i]) for i in range(3)],
            "a": int(mem[Lay.A]),
            "flags": [int(mem[STATE + i]) for i in range(12)],
        }
        for name, (addr, n) in (read or {}).items():
            res[name] = [int(mem[_ecadr_index(addr + i)]) for i in range(n)]
        return res


def _ecadr_index(ecadr: int) -> int:
    """Erasable array index of an interpretive ECADR (REF §7: e(X) = 0400*bank + offset)."""
    if not 0 <= ecadr < 0o4000:
        raise ValueError(f"not an erasable address: {ecadr:o}")
    return ecadr  # the flat erasable array is indexed bank*0400+offset = the ECADR itself


if __name__ == "__main__":
    fi = FlightInterpreter(sys.argv[1] if len(sys.argv) > 1 else "/tmp/lum")
    r = fi.run(["DLOAD DAD", "OPA", "OPB"], symbols={"OPA": 0o1100, "OPB": 0o1102},
               cells={0o1100: [0o10000, 0o1], 0o1102: [0o4000, 0o2]})
    print(json.dumps(r))
