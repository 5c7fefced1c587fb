"""The ``agc`` command line.

    agc run [ROPE] [--seconds S] [--engine kernel|reference]   run a rope (default: the demo)
    agc trace ROPE.bin [--until ADDR] [--max-mct N] [--final-only]
    agc demo-rope -o demo.bin                                   write the demo rope
    agc binsource ROPE.binsource -o ROPE.bin                    convert an octal transcription
    agc dsky [ROPE] [--speed X] [--headless] [--port N]         terminal DSKY; socket wire (yaDSKY2)
    agc asm SRC.agc -o ROPE.bin [--listing F] [--symbols F] [--compare REF] [--blk2]
                                                                assemble AGC source

Errors in the input (a bad rope, a bad address) print one line and exit with status 2; they
never produce a traceback.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import layout as Lay
from .errors import AgcError


class UsageError(AgcError):
    pass


def _parse_octal(text: str, what: str) -> int:
    t = text.strip().lower()
    try:
        if t.startswith("0o"):
            return int(t[2:], 8)
        return int(t, 8)
    except ValueError:
        raise UsageError(f"{what}: {text!r} is not an octal number") from None


def _parse_address(text: str) -> tuple[int | None, int]:
    """``ADDR`` (12-bit octal, e.g. 4000) or ``BB,AAAA`` (fixed bank, e.g. 05,2000) or
    ``En,AAAA`` (erasable bank).  Returns (full address or None, addr12)."""
    t = text.strip().upper()
    if "," in t:
        bank_text, addr_text = t.split(",", 1)
        addr = _parse_octal(addr_text, "--until address")
        if bank_text.startswith("E"):
            bank = _parse_octal(bank_text[1:], "--until erasable bank")
            if not (0 <= bank < 8 and 0o1400 <= addr <= 0o1777):
                raise UsageError(f"--until: {text} is not an erasable bank address (E0-E7,1400-1777)")
            return Lay.TRAP_ERASABLE_BASE + bank * 0o400 + (addr - 0o1400), addr
        bank = _parse_octal(bank_text, "--until fixed bank")
        if not (0 <= bank < Lay.FIXED_BANKS and 0o2000 <= addr <= 0o3777):
            raise UsageError(f"--until: {text} is not a fixed bank address (00-43,2000-3777)")
        return Lay.fixed_index(bank, addr - 0o2000), addr
    addr = _parse_octal(t, "--until address")
    if not 0 <= addr <= 0o7777:
        raise UsageError(f"--until: address {text} out of range 0-7777")
    if 0o2000 <= addr < 0o4000:
        raise UsageError(f"--until: {text} is switched fixed memory; give the bank as BB,{addr:04o}")
    if 0o1400 <= addr < 0o2000:
        raise UsageError(f"--until: {text} is switched erasable; give the bank as En,{addr:04o}")
    if addr >= 0o4000:
        bank, off = (2, addr - 0o4000) if addr < 0o6000 else (3, addr - 0o6000)
        return Lay.fixed_index(bank, off), addr
    return Lay.TRAP_ERASABLE_BASE + addr, addr


def _make_lgc(rope: str | None, engine: str, alarms: bool):
    from .system import LGC

    mask = Lay.ALARM_ALL if alarms else 0
    if rope is None:
        return LGC.demo(engine=engine, alarms=mask)
    if str(rope).lower().endswith(".agc"):
        return _system_lgc(rope, engine, mask)
    return LGC(rope, engine=engine, alarms=mask)


def _system_lgc(source, engine: str, mask: int):
    """An LGC on a rope assembled from source, with the native operating layer."""
    from .asm import assemble
    from .system import LGC

    asm = assemble(source)
    if not asm.ok:
        d = asm.errors[0]
        raise AgcError(str(d))
    return LGC.from_assembly(asm, engine=engine, alarms=mask)


SYSTEM_DEMO_PAD = Path(__file__).resolve().parents[1] / "erasable_loads" / "system_demo.toml"


def cmd_scenario(args) -> int:
    """agc run SCENARIO.toml: a scripted program-sequence run (docs/scenarios.md)."""
    from .scenario import load_scenario, run_scenario, summary, write_outputs
    from .scenario.output import digest
    from .scenario.runner import progress_bar

    sc = load_scenario(args.rope)
    out = Path(args.out) if args.out else Path("runs") / sc.name
    show = None if args.quiet else progress_bar()
    run = run_scenario(sc, seed=args.seed, progress=show)
    write_outputs(run, out, plots=sc.outputs["plots"] and not args.no_plots)
    print(summary(run, digest(run)), end="")
    print(f"outputs in {out}/")
    return 0 if run.ok else 1


def cmd_run(args) -> int:
    from .system import SYSTEM_SOURCE

    if args.rope is not None and args.rope.lower().endswith(".toml"):
        return cmd_scenario(args)

    system = args.rope is None and not args.demo
    rope = str(SYSTEM_SOURCE) if system else args.rope
    lgc = _make_lgc(rope, args.engine, not args.no_alarms)
    pad = args.pad
    if system and pad is None:
        pad = str(SYSTEM_DEMO_PAD)
    if pad is not None:
        if lgc.os is None:
            raise AgcError("--pad needs a rope assembled from source (.agc)")
        lgc.load_pad(pad)
    demo = args.rope is None and args.demo
    total = round(args.seconds * Lay.MCT_PER_SECOND)
    if demo:
        # A stand-in accelerometer: 100 PIPAX pulses a second (one every 853 MCT), and the
        # "1" key pressed at 1 s, so the demo shows counters and a KEYRUPT at work.
        lgc.queue_counter(Lay.PIPAX, "PINC", count=int(100 * args.seconds),
                          at=0, interval=853)
    lgc.machine.copy().run(1)  # load (or compile) the kernel outside the timed run
    t0 = time.perf_counter()
    if demo and total > Lay.MCT_PER_SECOND:
        lgc.run(mct=round(Lay.MCT_PER_SECOND))
        lgc.press_key(0o1)
        lgc.run(mct=total - round(Lay.MCT_PER_SECOND))
    else:
        lgc.run(mct=total)
    wall = time.perf_counter() - t0
    m = lgc.machine
    print(f"rope: {lgc.rope_path or args.rope}")
    print(f"ran {m.mct} MCT = {lgc.seconds:.3f} s of LGC time, {m.instructions} instructions, "
          f"{int(m.st[Lay.S_RUPTS_TAKEN])} interrupts, {int(m.st[Lay.S_CTR_CYCLES])} counter cycles, "
          f"{int(m.st[Lay.S_GOJAMS])} hardware restarts")
    if wall > 0:
        print(f"wall time {wall:.3f} s ({m.mct / wall / 1e6:.1f} M MCT/s, "
              f"{m.mct / wall / Lay.MCT_PER_SECOND:.0f}x real time, engine {args.engine})")
    if demo:
        s = lgc.symbols
        print("demo rope results:")
        for name, what in (("T3CNT", "T3RUPTs (TIME3 re-armed every 20 ms)"),
                           ("T4CNT", "T4RUPTs (TIME4 re-armed every 120 ms)"),
                           ("KEYCNT", "KEYRUPT1s"), ("LASTKEY", "last key code (channel 15)"),
                           ("PIPSUM", "PIPAX pulses accumulated by T3RUPT"),
                           ("LOOPS", "background loop passes (mod 16384)"),
                           ("QUOT", "DV quotient of the last MP product")):
            print(f"  {name:<8} = {lgc.read(s[name]):6d}  {what}")
        print(f"  BANKED   = {m.read_erasable(3, 0):6d}  passes counted in E3,1400 by the bank-05 routine")
        print(f"  TIME1    = {lgc.read('TIME1'):6d}  centiseconds")
        print(f"  channel 11 = {m.read_channel(0o11):05o} (COMP ACTY), channel 10 PROG row = "
              f"{m.relay_rows()[0o13]:05o}")
    if lgc.os is not None:
        from .sched.introspect import report

        print(report(lgc))
        print(f"interpretive ops run natively: {lgc.os.interp.ops_done}")
        if "CYCLES" in lgc.symbols:
            print(f"demo cycle: {lgc.read('CYCLES')} major cycles done (one every 2 s)")
    return 0


def cmd_accuracy(args) -> int:
    from . import accuracy as A

    if args.samples < 1:
        raise UsageError("--samples must be at least 1")
    rows = A.table(args.samples, args.seed)
    print(f"interpretive ops against float, {args.samples} random operands each (seed "
          f"{args.seed}); errors in LSBs of 2^-28, relative errors where |exact| >= 2^-6")
    print(A.format_rows(rows))
    if args.markdown:
        Path(args.markdown).write_text(A.document(rows, args.samples, args.seed))
        print(f"wrote {args.markdown}")
    return 0


def cmd_trace(args) -> int:
    from .cpu.reference import TraceRecord  # noqa: F401  (import errors surface here)
    from .system import final_state_lines

    lgc = _make_lgc(args.rope, "reference" if not args.final_only else args.engine,
                    not args.no_alarms)
    m = lgc.machine
    until = None
    if args.until is not None:
        until, _ = _parse_address(args.until)
        m.set_trap(until)
    out = sys.stdout
    budget = args.max_mct
    if args.final_only:
        m.run(budget)
    else:
        def emit(rec):
            out.write(rec.text() + "\n")
        m.run(budget, trace=emit)
    for line in final_state_lines(m):
        out.write(line + "\n")
    return 0


def cmd_demo_rope(args) -> int:
    from .demo import build_demo_rope
    from .rope import save_rope

    rom, _ = build_demo_rope()
    save_rope(rom, args.output)
    print(f"wrote {args.output}")
    return 0


def cmd_binsource(args) -> int:
    from .binsource import check_bugger_words, load_binsource
    from .rope import save_rope

    rope = load_binsource(args.input)
    bad = check_bugger_words(rope)
    if bad and not args.force:
        banks = ", ".join(f"{b:02o}" for b in bad)
        raise UsageError(f"{args.input}: bank checksum (bugger word) wrong in bank(s) {banks}; "
                         "the transcription has an error (--force writes the rope anyway)")
    save_rope(rope, args.output, parity="keep")  # written 00000 words keep their parity bit
    used = sum(1 for b in range(Lay.FIXED_BANKS)
               if rope.words[Lay.fixed_index(b, 0):Lay.fixed_index(b, 0) + 0o2000].any())
    print(f"wrote {args.output}: {used} banks, checksums {'WRONG in ' + str(len(bad)) if bad else 'ok'}")
    return 0


def _write_text(path: str, text: str) -> None:
    import os
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def _compare_ropes(a, path: str, limit: int = 20) -> int:
    """Print how the assembled rope differs from a reference rope (.bin or .binsource)."""
    import numpy as np

    from .rope import load_rope
    if path.lower().endswith(".binsource"):
        from .binsource import load_binsource
        ref = load_binsource(path)
    else:
        ref = load_rope(path)
    where = {}
    for ln in a.lines:
        if ln.address is not None and ln.address.fixed:
            for i in range(len(ln.words)):
                where[Lay.fixed_index(ln.address.bank, ln.address.offset + i)] = ln.card
    diff = np.flatnonzero(a.rope.words != ref.words)
    used = int(np.count_nonzero((a.rope.words != 0) | (ref.words != 0)))
    print(f"compare {path}: {used - diff.size} of {used} words equal, {diff.size} differ")
    for i in diff[:limit]:
        b, off = divmod(int(i), Lay.FIXED_BANK_WORDS)
        card = where.get(int(i))
        src = f"  {card.file}:{card.line}: {card.text.strip()}" if card else ""
        print(f"  {b:02o},{0o2000 + off:04o}  ours {int(a.rope.words[i]):05o}  "
              f"theirs {int(ref.words[i]):05o}{src}")
    if diff.size > limit:
        print(f"  ... and {diff.size - limit} more")
    return int(diff.size)


def cmd_asm(args) -> int:
    from .asm import assemble
    from .rope import save_rope

    a = assemble(args.source, interp_set="blk2" if args.blk2 else "block2")
    for d in a.diagnostics:
        print(d.format(), file=sys.stderr)
    nerr, nwarn = len(a.errors), len(a.warnings)
    if nerr and not args.force:
        print(f"agc asm: {nerr} error(s), {nwarn} warning(s); no rope written "
              f"(--force writes one anyway)", file=sys.stderr)
        return 1
    if args.compare:
        _compare_ropes(a, args.compare)
    save_rope(a.rope, args.output, parity="keep")  # written +0 words keep their parity bit
    if args.listing:
        _write_text(args.listing, a.listing())
    if args.symbols:
        _write_text(args.symbols, a.symbols_json())
    used = len(a.words_written) + len(a.buggers)
    print(f"{args.source}: {len(a.lines)} cards, {used} fixed words in "
          f"{len(a.buggers)} banks, {a.passes} passes, {nerr} error(s), {nwarn} warning(s) "
          f"-> {args.output}")
    return 1 if nerr else 0


def cmd_dsky(args) -> int:
    from .devices.wire import WireServer
    from .system import SYSTEM_SOURCE

    world = None
    if args.rope is not None and args.rope.lower().endswith(".toml"):
        # a scenario's LGC, devices and plant, interactively (its script is not played)
        from .scenario import load_scenario
        from .scenario.runner import build

        sc = load_scenario(args.rope)
        lgc, world, _ = build(sc, sc.seed)
        system, pad = False, None
    else:
        system = args.rope is None and not args.demo
        lgc = _make_lgc(str(SYSTEM_SOURCE) if system else args.rope, "kernel",
                        not args.no_alarms)
        pad = args.pad if args.pad is not None else (str(SYSTEM_DEMO_PAD) if system else None)
    if pad is not None:
        if lgc.os is None:
            raise AgcError("--pad needs a rope assembled from source (.agc)")
        lgc.load_pad(pad)
    server = None
    if args.headless or not args.no_wire:
        try:
            server = WireServer(lgc, host=args.host, port=args.port)
        except OSError as e:
            if args.headless:
                raise UsageError(f"cannot listen on {args.host}:{args.port}: "
                                 f"{e.strerror or e}") from None
            print(f"agc dsky: no DSKY wire ({args.host}:{args.port}: {e.strerror or e})",
                  file=sys.stderr)
    if not args.headless:
        from .ui.dsky_app import DskyApp
        DskyApp(lgc, speed=args.speed, server=server, world=world).run()
        return 0
    print(f"agc dsky: {lgc.rope_path or args.rope} on {args.host}:{server.port} "
          f"(DSKY wire, LM), {args.speed:g}x real time; Ctrl-C stops", flush=True)
    slice_s = 0.02
    t0 = time.perf_counter()
    lgc_t0 = lgc.seconds
    try:
        while args.seconds is None or lgc.seconds - lgc_t0 < args.seconds:
            (world or lgc).run(seconds=slice_s)
            server.poll(0.0)
            # pace: LGC time runs args.speed times faster than the wall clock
            ahead = (lgc.seconds - lgc_t0) / args.speed - (time.perf_counter() - t0)
            if ahead > 0:
                server.poll(min(ahead, 0.05))
    except KeyboardInterrupt:
        pass
    finally:
        server.close()
    print(f"agc dsky: stopped at {lgc.seconds:.2f} s of LGC time; {server.packets_in} packets in, "
          f"{server.malformed} malformed bytes ignored")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="agc", description="Apollo LM Guidance Computer emulator")
    sub = p.add_subparsers(dest="cmd")
    r = sub.add_parser("run", help="run a scenario (.toml) or a rope (default: the project "
                       "rope's demo cycle) and report")
    r.add_argument("rope", nargs="?", help="a scenario (.toml, docs/scenarios.md), a rope image "
                   "(.bin/.binsource) or AGC source (.agc, run with the native operating layer); "
                   "default: programs/system/main.agc with erasable_loads/system_demo.toml")
    r.add_argument("--demo", action="store_true", help="the hand-encoded demonstration rope")
    r.add_argument("--pad", help="pad load (TOML) to apply before running (.agc ropes)")
    r.add_argument("--seconds", type=float, default=10.0, help="LGC seconds to run (default 10)")
    r.add_argument("--engine", choices=("kernel", "reference"), default="kernel")
    r.add_argument("--no-alarms", action="store_true", help="disable the hardware restart alarms")
    r.add_argument("--out", help="scenarios: the output folder (default runs/NAME)")
    r.add_argument("--seed", type=int, help="scenarios: the seed of the dispersions (default: "
                   "the scenario's)")
    r.add_argument("--no-plots", action="store_true", help="scenarios: skip the PNG plots")
    r.add_argument("--quiet", action="store_true", help="scenarios: no progress bar")
    r.set_defaults(func=cmd_run)
    t = sub.add_parser("trace", help="per-instruction trace and final state (docs/trace.md)")
    t.add_argument("rope", help="rope image (.bin)")
    t.add_argument("--until", help="stop before the instruction at ADDR (4000, BB,AAAA or En,AAAA)")
    t.add_argument("--max-mct", type=int, default=1000, help="MCT budget (default 1000)")
    t.add_argument("--final-only", action="store_true", help="print only the final state")
    t.add_argument("--engine", choices=("kernel", "reference"), default="kernel",
                   help="engine for --final-only runs (traces always use the reference)")
    t.add_argument("--no-alarms", action="store_true", help="disable the hardware restart alarms")
    t.set_defaults(func=cmd_trace)
    ac = sub.add_parser("accuracy", help="fixed point vs float: each interpretive op's error")
    ac.add_argument("--samples", type=int, default=2000, help="random operands per op (2000)")
    ac.add_argument("--seed", type=int, default=1)
    ac.add_argument("--markdown", help="also write the table as a Markdown document")
    ac.set_defaults(func=cmd_accuracy)
    d = sub.add_parser("demo-rope", help="write the demo rope as a .bin file")
    d.add_argument("-o", "--output", required=True)
    d.set_defaults(func=cmd_demo_rope)
    b = sub.add_parser("binsource", help="convert a .binsource octal transcription to a .bin rope")
    b.add_argument("input")
    b.add_argument("-o", "--output", required=True)
    b.add_argument("--force", action="store_true", help="write even if a bank checksum is wrong")
    b.set_defaults(func=cmd_binsource)
    k = sub.add_parser("dsky", help="run a rope with the DSKY on the community's socket wire")
    k.add_argument("rope", nargs="?", help="rope image (.bin/.binsource), source (.agc), or a "
                   "scenario (.toml: its LGC with its devices and plant, script not played); "
                   "default: the project rope (its PINBALL answers the keys)")
    k.add_argument("--demo", action="store_true", help="the hand-encoded demonstration rope")
    k.add_argument("--pad", "--load", dest="pad",
                   help="pad load (TOML) to apply first (.agc ropes)")
    k.add_argument("--headless", action="store_true", help="no terminal UI: serve the socket only")
    k.add_argument("--host", default="127.0.0.1")
    k.add_argument("--port", type=int, default=19797, help="TCP port (LM 19797, CM 19697)")
    k.add_argument("--speed", type=float, default=1.0, help="multiple of real time (default 1)")
    k.add_argument("--seconds", type=float, help="stop after this much LGC time")
    k.add_argument("--no-alarms", action="store_true", help="disable the hardware restart alarms")
    k.add_argument("--no-wire", action="store_true", help="terminal DSKY without the socket server")
    k.set_defaults(func=cmd_dsky)
    a = sub.add_parser("asm", help="assemble AGC source (yaYUL syntax) into a rope")
    a.add_argument("source", help="main source file (.agc)")
    a.add_argument("-o", "--output", required=True, help="rope image to write (.bin)")
    a.add_argument("--listing", help="write the listing here")
    a.add_argument("--symbols", help="write the symbol table (JSON) here")
    a.add_argument("--force", action="store_true", help="write the rope even with errors")
    a.add_argument("--compare", metavar="ROPE",
                   help="report the words that differ from a reference rope (.bin or .binsource)")
    a.add_argument("--blk2", action="store_true",
                   help="the earlier interpretive op numbering (Aurora, Sunburst), as yaYUL --blk2")
    a.set_defaults(func=cmd_asm)
    return p


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.cmd is None:
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except AgcError as e:
        print(f"agc: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"agc: error: {e.filename or ''}: {e.strerror}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
