"""Measure, on Luminary099 itself, how many memory cycles (MCT) the Executive, Waitlist and
ALARM routines take, and run the same cases on agc's native services (agc/sched) for
comparison.

    python tools/measure_sched_costs.py [/path/to/Luminary099] [--md OUT.md]

Developer tool (needs the Luminary099 source, default /tmp/lum; the rope and symbols are
cached by tools/flight_oracle.py in /tmp/flight_oracle_cache).

How a case runs.  One snippet of basic code (the calls ``TC NOVAC; 2CADR job`` etc., jobs and
tasks that are a single ``TCF self`` / ``TC TASKOVER``) is assembled at fixed bank 30 and
overlaid on two ropes:

- *flight*: Luminary099 (our assembler's rope), run on the bare emulator;
- *native*: the project rope (programs/system) with the snippet appended, run with the native
  operating layer (agc.sched.OperatingLayer) taking its trap addresses.

For each case the erasable state (core sets, VACnUSE, NEWJOB, waitlist, FAILREG...) is written
in the flight layout, Z is put on the calling ``TC`` (or the interrupt vector 04014, or DANZIG),
and the machine runs until the first instruction the routine returns or jumps to (a trap).  The
figure is MCT from the dispatch of the start instruction to the dispatch of that instruction,
so it includes the caller's ``TC`` (1 MCT).  The 3200 Hz scaler is stopped (no TIMEn
increments) and any counter cycles (S_CTR_CYCLES) are subtracted anyway: the figures are the
routines' own instruction cycles.  After each case the scheduling cells of the two machines
are compared (a native behaviour that differs from the flight routine shows as "state differs").

Each group is then fitted to a small linear formula (least squares, coefficients rounded to
integers); the table gives the worst deviation of the formula over the measurements.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agc import layout as Lay  # noqa: E402
from agc.asm import assemble_text  # noqa: E402
from agc.cpu.machine import Machine  # noqa: E402
from agc.word import from_int, to_int  # noqa: E402
from tools.flight_oracle import FlightInterpreter  # noqa: E402

M15 = 0o77777
NEG0 = 0o77777
BANK = 0o30
BB30 = 0o60063          # BBCON of the snippet (FB 30, superbank bits 3, EB 3), as 2CADR makes it
SB30 = 0o60             # channel 7 superbank bits that go with it
# erasable cells (Luminary099 = programs/system/erasable.agc)
MPAC, CORE0 = 0o154, 0o154
CS_LOC, CS_BANKSET, CS_PUSHLOC, CS_PRIORITY = 8, 9, 10, 11
NEWJOB, OVFIND, FIXLOC, LOCCTR, EDOP = 0o67, 0o121, 0o120, 0o64, 0o23
LST1, LST2, RUPTAGN, BANKRUPT = 0o1400, 0o1410, 0o734, 0o16
FAILREG, DSPTAB11 = 0o375, 0o1023 + 11
FAKEPRET = MPAC - 36    # the low 9 bits of a NOVAC job's PRIORITY
PRIO = lambda n: n * 0o1000  # noqa: E731  (n = 1..31: bits 14-10 of the PRIORITY word)


def sx16(w15):
    """A 15-bit word as the 16-bit register contents (sign copied into bit 16)."""
    w = w15 & M15
    return w | ((w & 0o40000) << 1)


def cs(k, off):
    return CORE0 + 12 * k + off


def vacuse(n):
    return 0o400 + 0o54 * (n - 1)


# --- the snippet ---------------------------------------------------------------------------------
SNIPPET = [
    ("XNOVAC", "TC", "NOVAC"), ("", "2CADR", "XNEWJ"), ("RNOVAC", "TCF", "RNOVAC"),
    ("XFINDV", "TC", "FINDVAC"), ("", "2CADR", "XNEWJ"), ("RFINDV", "TCF", "RFINDV"),
    ("XENDJ", "TC", "ENDOFJOB"),
    ("XCHG1", "TC", "CHANG1"), ("RCHG1", "TCF", "RCHG1"),
    ("XSLEEP", "TC", "JOBSLEEP"),
    ("XWAKE", "TC", "JOBWAKE"), ("RWAKE", "TCF", "RWAKE"),
    ("XPRIO", "TC", "PRIOCHNG"), ("RPRIO", "TCF", "RPRIO"),
    ("XWAIT", "TC", "WAITLIST"), ("", "2CADR", "XNEWT"), ("RWAIT", "TCF", "RWAIT"),
    ("XTWID", "TC", "TWIDDLE"), ("", "ADRES", "XNEWT"), ("RTWID", "TCF", "RTWID"),
    ("XFIXD", "TC", "FIXDELAY"), ("", "DEC", "500"), ("", "TC", "TASKOVER"),
    ("XVARD", "TC", "VARDELAY"), ("", "TC", "TASKOVER"),
    ("XALARM", "TC", "ALARM"), ("", "OCT", "1234"), ("RALARM", "TCF", "RALARM"),
    ("XLOOP", "TCF", "XLOOP"),
    ("XNEWJ", "TCF", "XNEWJ"),
    ("XNEWT", "TC", "TASKOVER"),
] + [(f"XJOB{k}", "TCF", f"XJOB{k}") for k in range(1, 8)] \
  + [(f"XTASK{k}", "TC", "TASKOVER") for k in range(1, 10)]

FLIGHT_NAMES = ["NOVAC", "FINDVAC", "ENDOFJOB", "CHANG1", "JOBSLEEP", "JOBWAKE", "PRIOCHNG",
                "WAITLIST", "TWIDDLE", "FIXDELAY", "VARDELAY", "TASKOVER", "ALARM"]


def snippet_text() -> str:
    t = "        BANK    30\n        EBANK=  LST1\n"
    for lab, op, arg in SNIPPET:
        t += f"{lab:<8} {op:<7} {arg}\n"
    return t


def full12(addr12: int, fb: int = BANK) -> int:
    """Trap index of a 12-bit address (fixed-fixed, or switched in bank ``fb``)."""
    if 0o4000 <= addr12 < 0o10000:
        return addr12  # banks 2, 3: rope index = the address
    if 0o2000 <= addr12 < 0o4000:
        return fb * 0o2000 + addr12 - 0o2000
    raise ValueError(oct(addr12))


def pseudo_full(p: int) -> int:
    """Trap index of a yaYUL pseudo-address (fixed)."""
    return p if p < 0o10000 else p - 0o10000


# --- the two engines -----------------------------------------------------------------------------
class Engine:
    native = False

    def label(self, name) -> int:
        """12-bit address of a snippet label (in bank 30)."""
        return self.snip[name]

    def lfull(self, name) -> int:
        return full12(self.snip[name])

    def reset(self):
        m = self.m
        m.power_up()
        m.st[Lay.S_NEXT_TICK] = Lay.NEVER      # the scaler stopped: no TIMEn increments
        m.st[Lay.S_INTEN] = 0
        m.set_banks(eb=3, fb=BANK)
        m.chan[7] = SB30
        mem = m.mem
        for k in range(8):
            mem[cs(k, CS_PRIORITY)] = NEG0
        for n in range(1, 6):
            mem[vacuse(n)] = vacuse(n)
        mem[NEWJOB] = NEG0
        mem[OVFIND] = 0
        mem[RUPTAGN] = NEG0
        for i in range(3):
            mem[FAILREG + i] = 0
        mem[DSPTAB11] = 0
        set_waitlist(self, [])
        return m

    def run(self, start12: int, ends: dict, *, max_mct=20000, via=None):
        """Run from ``start12`` (12-bit, current banks) to the first of ``ends`` (name -> trap
        index).  ``via``: trap indexes to note the MCT at (flight side).  Returns (mct, end
        name, {via: mct})."""
        m = self.m
        inv = {v: k for k, v in ends.items()}
        had = {f: int(m.traps[f]) for f in list(inv) + list(via or []) + self.aborts}
        for f in had:
            m.set_trap(f)
        m.z = start12
        m.st[Lay.S_TRAP_SKIP] = 0
        t0, c0 = m.mct, int(m.st[Lay.S_CTR_CYCLES])
        seen = {}
        self.charged = 0
        try:
            while True:
                stop = m.run(max_mct)
                if stop.reason != Lay.STOP_TRAP:
                    raise RuntimeError(f"{self.name}: stopped ({stop.name}) at {m.z:o}")
                full = m.full_address(m.z)
                if full in inv:
                    break
                if via and full in via and full not in seen:
                    seen[full] = m.mct - t0 - (int(m.st[Lay.S_CTR_CYCLES]) - c0)
                    if not (self.native and full in self.table):
                        continue
                    before = m.mct
                    self.table[full](m.mct + max_mct)
                    self.charged += m.mct - before
                    continue
                if self.native and full in self.table:
                    before = m.mct
                    self.table[full](m.mct + max_mct)
                    self.charged += m.mct - before
                    continue
                if full in self.aborts:
                    raise RuntimeError(f"{self.name}: reached abort entry {m.z:o}")
                raise RuntimeError(f"{self.name}: unexpected trap at {m.z:o}")
        finally:
            for f, h in had.items():
                m.set_trap(f, bool(h))
        mct = m.mct - t0 - (int(m.st[Lay.S_CTR_CYCLES]) - c0)
        return mct, inv[full], seen


class Flight(Engine):
    name = "flight"

    def __init__(self, src):
        fi = FlightInterpreter(src)
        self.sym = {k: int(v) for k, v in fi.symbols.items()}
        text = "        SETLOC  1400\nLST1    ERASE\n"
        for n in FLIGHT_NAMES:
            text += f"{n:<8} EQUALS  {self.sym[n]:o}\n"
        a = assemble_text(text + snippet_text(), buggers=False)
        if not a.ok:
            raise RuntimeError(f"snippet: {a.errors[0]}")
        base = BANK * 0o2000
        self.m = Machine(alarms=0)
        self.m.rom[:] = fi.rom
        self.m.rom[base:base + 0o2000] = a.rope.words[base:base + 0o2000]
        self.snip = {lab: 0o2000 + a.address_of(lab).offset for lab, _, _ in SNIPPET if lab}
        s = self.sym
        self.aborts = [pseudo_full(s[n]) for n in ("BAILOUT", "BAILOUT1", "POODOO", "P00DOO1",
                                                   "CCSHOLE", "CURTAINS", "ABORT")]
        rom = self.m.rom
        self.endtask = (~int(rom[s["ENDTASK"]]) & M15, ~int(rom[s["ENDTASK"] + 1]) & M15)

    def entry(self, name):
        """(12-bit address, trap index) of a rope routine."""
        p = self.sym[name]
        return (p if p < 0o10000 else 0o2000 + (p & 0o1777)), pseudo_full(p)


class Native(Engine):
    name = "native"
    native = True

    def __init__(self):
        from agc.system import LGC

        self.lgc = LGC.system(extra=snippet_text(), alarms=0)
        self.m = self.lgc.machine
        self.os = self.lgc.os
        self.table = self.os.table
        self.sym = dict(self.lgc.symbols)
        self.snip = {lab: self.sym[lab] for lab, _, _ in SNIPPET if lab}
        self.snip = {k: (0o2000 + (v & 0o1777) if v >= 0o10000 else v) for k, v in self.snip.items()}
        self.aborts = []
        self.endtask = self.os.waitlist.endtask()

    def entry(self, name):
        p = self.sym[name]
        return (p if p < 0o10000 else 0o2000 + (p & 0o1777)), pseudo_full(p)


# --- state helpers -------------------------------------------------------------------------------
def put_job(m, k, prio, loc=None, *, vac=None, sleeping=False, interp=False, bankset=BB30,
            pushneg=False):
    """Core set k holds a job: priority ``prio`` (+ its VAC address or FAKEPRET)."""
    mem = m.mem
    low = vacuse(vac) + 1 if vac else FAKEPRET
    p = (prio + low) & M15
    mem[cs(k, CS_PRIORITY)] = (~p & M15) if sleeping else p
    mem[cs(k, CS_PUSHLOC)] = (~low & M15) if pushneg else low
    if loc is not None:
        mem[cs(k, CS_LOC)] = (~loc & M15) if interp else loc
    mem[cs(k, CS_BANKSET)] = bankset
    for i in range(8):
        mem[cs(k, i)] = 0o1000 + 0o20 * k + i  # MPAC, MODE: a marker per core set
    if vac:
        mem[vacuse(vac)] = 0
    return p


def running(m, prio=PRIO(20), loc=None, vac=None):
    """A job running in core set 0 (NEWJOB +0, FIXLOC at its work area)."""
    p = put_job(m, 0, prio, loc, vac=vac)
    m.mem[FIXLOC] = p & 0o777
    m.mem[NEWJOB] = 0
    return p


EMPTY_DT = 8193  # Luminary's empty-slot spacing: LST1 = NEG1/2 = 057777 = -(8193) + 1 (81.93 s)


def set_waitlist(eng, tasks, t_first_empty=EMPTY_DT):
    """The waitlist holds ``tasks`` = [(cs from now, GENADR, BBCON)] (ascending), then empty
    slots (ENDTASK) 81.93 s apart, as Luminary's fresh start leaves them."""
    mem = eng.m.mem
    times = [t for t, _, _ in tasks]
    cadrs = [(g, b) for _, g, b in tasks]
    e = t_first_empty
    while len(times) < 9:
        times.append(e)
        cadrs.append(eng.endtask)
        e += EMPTY_DT
    for i in range(8):
        mem[LST1 + i] = from_int(1 - (times[i + 1] - times[i]))
    for i, (g, b) in enumerate(cadrs):
        mem[LST2 + 2 * i] = g
        mem[LST2 + 2 * i + 1] = b
    mem[Lay.TIME3] = (0o40000 - times[0]) & 0o37777


def read_waitlist(eng):
    mem = eng.m.mem
    t3 = int(mem[Lay.TIME3]) & M15
    t = -t3 if t3 < 0o200 else 0o40000 - t3
    out = []
    for i in range(9):
        g, b = int(mem[LST2 + 2 * i]) & M15, int(mem[LST2 + 2 * i + 1]) & M15
        out.append((t, "END" if (g, b) == tuple(eng.endtask) or g == eng.endtask[0] else g))
        if i < 8:
            t += 1 - to_int(int(mem[LST1 + i]) & M15)
    return out


def sched_state(eng):
    """The cells the two engines must agree on (ENDTASK normalised)."""
    mem = eng.m.mem
    d = {}
    for k in range(8):
        for off in range(12):
            d[f"cs{k}+{off}"] = int(mem[cs(k, off)]) & M15
    for n in range(1, 6):
        d[f"VAC{n}USE"] = int(mem[vacuse(n)]) & M15
    for name, a in (("NEWJOB", NEWJOB), ("OVFIND", OVFIND), ("FIXLOC", FIXLOC),
                    ("RUPTAGN", RUPTAGN), ("FAILREG", FAILREG), ("FAILREG+1", FAILREG + 1),
                    ("FAILREG+2", FAILREG + 2), ("DSPTAB+11", DSPTAB11)):
        d[name] = int(mem[a]) & M15
    d["waitlist"] = read_waitlist(eng)
    return d


# --- the cases -----------------------------------------------------------------------------------
class Case:
    def __init__(self, group, desc, feats, setup, start, ends, *, via=None, check=None,
                 ignore=()):
        self.group, self.desc, self.feats = group, desc, feats
        self.setup, self.start, self.ends = setup, start, ends
        self.via, self.check, self.ignore = via, check, ignore


def cases():
    out = []
    add = out.append

    # 1. NOVAC / FINDVAC ---------------------------------------------------------------------------
    def entry_setup(kind, m_taken, v_taken, newprio):
        def f(eng):
            m = eng.reset()
            for n in range(1, v_taken + 1):
                m.mem[vacuse(n)] = 0
            if kind == "idle0free":        # idle, core set 0 free; 1..m sleeping jobs
                for k in range(1, m_taken + 1):
                    put_job(m, k, PRIO(10), 0o60000 + k, sleeping=True, bankset=0o63)
            elif kind == "idle0asleep":    # idle, core sets 0..m-1 hold sleeping jobs
                for k in range(m_taken):
                    put_job(m, k, PRIO(10), 0o60000 + k, sleeping=True, bankset=0o63)
            else:                          # a job running in core set 0, 1..m-1 waiting (lower)
                running(m, PRIO(20), eng.label("XLOOP"))
                for k in range(1, m_taken):
                    put_job(m, k, PRIO(10), eng.label(f"XJOB{k}"))
            m.mem[Lay.A] = sx16(newprio)
        return f

    for call, ret, vs in (("NOVAC", "RNOVAC", [0]), ("FINDVAC", "RFINDV", range(5))):
        start = "XNOVAC" if call == "NOVAC" else "XFINDV"
        for v in vs:
            for kind, ms, prio in (("idle0free", range(0, 8), PRIO(20)),
                                   ("idle0asleep", range(1, 8), PRIO(20)),
                                   ("run-lower", range(1, 8), PRIO(5)),
                                   ("run-higher", range(1, 8), PRIO(30))):
                for mm in ms:
                    k_found = 0 if kind == "idle0free" else mm
                    newjob_set = kind in ("idle0asleep", "run-higher")
                    add(Case(call, f"{kind} taken={mm} vac_taken={v}",
                             {"k": k_found, "v": v, "set": int(newjob_set), "k0": int(k_found == 0)},
                             entry_setup(kind, mm, v, prio), start, [ret]))

    # 2. ENDOFJOB --------------------------------------------------------------------------------
    def eoj_setup(pattern, vacjob=False, ovf=0):
        """pattern: 7 entries for core sets 1..7: None free, 'S' sleeping, n active PRIO(n)."""
        def f(eng):
            m = eng.reset()
            running(m, PRIO(20), eng.label("XLOOP"), vac=1 if vacjob else None)
            m.mem[OVFIND] = ovf
            for k, p in enumerate(pattern, start=1):
                if p == "S":
                    put_job(m, k, PRIO(7), 0o60000 + k, sleeping=True, bankset=0o63)
                elif p is not None:
                    put_job(m, k, PRIO(p), eng.label(f"XJOB{k}"))
        return f

    def feats_of(pattern):
        """S sleeping, W active, H new highs in the scan, T ties (equal to the highest so far)."""
        S = sum(1 for p in pattern if p == "S")
        W = sum(1 for p in pattern if p not in (None, "S"))
        H, T, best = 0, 0, None
        for p in pattern:
            if p not in (None, "S"):
                if best is None or p > best:
                    best, H = p, H + 1
                elif p == best:
                    T += 1
        return S, W, H, T

    def target(pattern):
        best, bk = None, None
        for k, p in enumerate(pattern, start=1):
            if p not in (None, "S") and (best is None or p > best):
                best, bk = p, k
        return bk

    patterns = []
    for w in range(1, 8):
        patterns.append([10 + i for i in range(w)] + [None] * (7 - w))        # ascending: H = W
        patterns.append([30 - i for i in range(w)] + [None] * (7 - w))        # descending: H = 1
        patterns.append([None] * (7 - w) + [10 + i for i in range(w)])        # at the end
    for j in range(7):
        patterns.append(["S"] * j + [12] + ["S"] * (6 - j))                  # sleepers around
    patterns.append(["S" if i % 2 else 10 + i for i in range(7)])
    patterns.append([12, "S", 14, None, 11, "S", 16])
    patterns.append(["S", 15, 15, 15, None, 14, 17])                           # equal priorities
    uniq = []
    for pat in patterns:
        if pat not in uniq:
            uniq.append(pat)
    patterns = uniq

    def pdesc(pat):
        S, W, H, T = feats_of(pat)
        d = "".join("." if p is None else "s" if p == "S" else "j" for p in pat)
        return f"cs1-7={d} (S={S} W={W} H={H}{f' T={T}' if T else ''})"

    for pat in patterns:
        S, W, H, T = feats_of(pat)
        tk = target(pat)
        add(Case("ENDOFJOB->job", pdesc(pat),
                 {"S": S, "W": W, "H": H, "T": T, "vac": 0}, eoj_setup(pat), "XENDJ", [f"XJOB{tk}"]))
    for pat in ([12] + [None] * 6, [10, 11, 12, None, None, None, None]):
        S, W, H, T = feats_of(pat)
        add(Case("ENDOFJOB->job", "VAC job ends, " + pdesc(pat),
                 {"S": S, "W": W, "H": H, "T": T, "vac": 1},
                 eoj_setup(pat, vacjob=True), "XENDJ", [f"XJOB{target(pat)}"]))
    for s in range(8):
        pat = ["S"] * s + [None] * (7 - s)
        for vj in (False, True):
            add(Case("ENDOFJOB->idle", f"{s} asleep, {'VAC' if vj else 'NOVAC'} job ends",
                     {"S": s, "vac": int(vj)}, eoj_setup(pat, vacjob=vj), "XENDJ", ["ADVAN"]))

    # 3. CHANG1 / CHANG2 --------------------------------------------------------------------------
    def chg_setup(k, interp_target, ovf, pushneg, danzig=False):
        def f(eng):
            m = eng.reset()
            running(m, PRIO(20), eng.label("XLOOP"), vac=1 if danzig else None)
            put_job(m, k, PRIO(30), eng.label(f"XJOB{k}"), interp=interp_target, pushneg=pushneg,
                    vac=2 if interp_target else None)
            m.mem[NEWJOB] = 12 * k
            m.mem[OVFIND] = ovf
            if danzig:
                m.mem[cs(0, CS_LOC)] = eng.label("XLOOP")   # the interpretive LOC (any address)
                m.mem[cs(0, CS_BANKSET)] = BB30
                m.mem[EDOP] = 0
        return f

    for k in range(1, 8):
        for it in (False, True):
            for ovf, pn in ((0, False), (1, False), (0, True)):
                end = "INTPRET3" if it else f"XJOB{k}"
                d = f"k={k} to {'interp' if it else 'basic'} job, OVFIND={ovf}, its PUSHLOC {'-' if pn else '+'}"
                add(Case("CHANG1", d, {"interp": int(it), "ovf": ovf, "pn": int(pn)},
                         chg_setup(k, it, ovf, pn), "XCHG1", [end]))
                add(Case("CHANG2", d, {"interp": int(it), "ovf": ovf, "pn": int(pn)},
                         chg_setup(k, it, ovf, pn, danzig=True), "DANZIG", [end]))

    # 4. JOBSLEEP, JOBWAKE, PRIOCHNG -----------------------------------------------------------
    def sleep_setup(pattern):
        def f(eng):
            eoj_setup(pattern)(eng)
            eng.m.mem[Lay.A] = sx16(0o60000 + 0o1000)   # the wake CADR
        return f

    for pat in patterns + [[None] * 7, ["S"] * 3 + [None] * 4]:
        S, W, H, T = feats_of(pat)
        if W:
            add(Case("JOBSLEEP->job", pdesc(pat), {"S": S, "W": W, "H": H, "T": T},
                     sleep_setup(pat), "XSLEEP", [f"XJOB{target(pat)}"]))
        else:
            add(Case("JOBSLEEP->idle", f"{S} asleep", {"S": S}, sleep_setup(pat), "XSLEEP",
                     ["ADVAN"]))

    def wake_setup(k, before_sleepers, before_active, higher, idle=False, found=True, free=0):
        def f(eng):
            m = eng.reset()
            cadr = 0o60000 + (eng.label(f"XJOB{max(k, 1)}") & 0o1777)
            if idle:
                m.mem[NEWJOB] = NEG0
            else:
                running(m, PRIO(20), eng.label("XLOOP"))
            j = 1
            for _ in range(before_active):
                put_job(m, j, PRIO(10), eng.label(f"XJOB{j}"))
                j += 1
            for _ in range(before_sleepers):
                put_job(m, j, PRIO(10), 0o60000 + 0o1700 + j, sleeping=True, bankset=0o63)
                j += 1
            j += free   # free core sets (PRIORITY -0) before the sleeper
            if found:
                put_job(m, k, PRIO(30 if higher else 10), cadr, sleeping=True, bankset=0o63)
            m.mem[Lay.A] = sx16(cadr)
        return f

    for k in range(1, 8):
        for bs, fr in sorted({(0, 0), (k - 1, 0), (0, k - 1)}):
            for hi in (False, True):
                ba = k - 1 - bs - fr
                add(Case("JOBWAKE", f"sleeper in cs{k} (before it: {ba} active, {bs} other "
                         f"sleepers, {fr} free), {'higher' if hi else 'lower'} than running",
                         {"k": k, "s": bs, "f": fr, "set": int(hi), "spec": 0},
                         wake_setup(k, bs, ba, hi, free=fr), "XWAKE", ["RWAKE"]))
    add(Case("JOBWAKE", "idle, sleeper in cs0", {"k": 0, "s": 0, "f": 0, "set": 0, "spec": 1},
             wake_setup(0, 0, 0, False, idle=True), "XWAKE", ["RWAKE"]))
    for bs, fr in ((0, 0), (3, 0), (7, 0), (0, 7), (2, 3)):
        add(Case("JOBWAKE not found", f"{bs} other sleepers, {7 - bs - fr} active, {fr} free",
                 {"s": bs, "f": fr},
                 wake_setup(1, bs, 7 - bs - fr, False, found=False, free=fr), "XWAKE", ["RWAKE"]))

    def prio_setup(pattern, newprio, ovf=0):
        def f(eng):
            eoj_setup(pattern, ovf=ovf)(eng)
            eng.m.mem[Lay.A] = sx16(newprio)
        return f

    for w in range(0, 8):
        pat = [10] * w + [None] * (7 - w)
        add(Case("PRIOCHNG stays", f"{w} lower jobs waiting", {"W": w, "S": 0},
                 prio_setup(pat, PRIO(25)), "XPRIO", ["RPRIO"]))
        pat = ["S"] * w + [None] * (7 - w)
        if w:
            add(Case("PRIOCHNG stays", f"{w} asleep", {"W": 0, "S": w},
                     prio_setup(pat, PRIO(25)), "XPRIO", ["RPRIO"]))
    add(Case("PRIOCHNG stays", "OVFIND=1, 1 lower job", {"W": 1, "S": 0},
             prio_setup([10] + [None] * 6, PRIO(25), ovf=1), "XPRIO", ["RPRIO"]))
    for w in range(1, 8):
        pat = [24 + i for i in range(w)] + [None] * (7 - w)
        S, W, H, T = feats_of(pat)
        add(Case("PRIOCHNG->job", f"{w} higher jobs waiting (H={H})", {"W": W, "H": H},
                 prio_setup(pat, PRIO(5)), "XPRIO", [f"XJOB{target(pat)}"]))
        pat = [31 - i for i in range(w)] + [None] * (7 - w)
        if w == 1:
            continue
        S, W, H, T = feats_of(pat)
        add(Case("PRIOCHNG->job", f"{w} higher jobs waiting (H={H})", {"W": W, "H": H},
                 prio_setup(pat, PRIO(5)), "XPRIO", [f"XJOB{target(pat)}"]))

    # 5. the Waitlist ------------------------------------------------------------------------------
    def wl_setup(n, p, *, rupt=False, a=500):
        """n tasks listed, the new one (dt 500) goes to position p (1..n+1)."""
        def f(eng):
            m = eng.reset()
            times = [50 * i for i in range(1, p)] + [1000 * i for i in range(p, n + 1)]
            set_waitlist(eng, [(t, eng.label(f"XTASK{i + 1}"), BB30) for i, t in enumerate(times)])
            m.mem[Lay.A] = sx16(a)
            if rupt:   # inside a task: the interrupted program is XLOOP
                m.st[Lay.S_INISR] = 1
                m.mem[Lay.ZRUPT] = eng.label("XLOOP") + 1
                m.mem[Lay.BRUPT] = int(m.read(eng.label("XLOOP")))
                m.mem[BANKRUPT] = BB30
                m.mem[Lay.QRUPT] = 0o1234
        return f

    def wl_check(n, p):
        def chk(eng):
            lst = read_waitlist(eng)
            if lst[p - 1][0] != 500:
                return f"task not at position {p}: {lst[:n + 2]}"
            return None
        return chk

    for n in range(9):
        for p in range(1, n + 2):
            feats = {"p": p, "n": n, "first": int(p == 1)}
            add(Case("WAITLIST", f"{n} listed, new at {p}", feats, wl_setup(n, p), "XWAIT",
                     ["RWAIT"], check=wl_check(n, p)))
            add(Case("TWIDDLE", f"{n} listed, new at {p}", feats, wl_setup(n, p), "XTWID",
                     ["RTWID"], check=wl_check(n, p)))
            add(Case("FIXDELAY+TASKOVER", f"{n} listed, new at {p}", feats,
                     wl_setup(n, p, rupt=True), "XFIXD", ["XLOOP"], check=wl_check(n, p)))
            add(Case("VARDELAY+TASKOVER", f"{n} listed, new at {p}", feats,
                     wl_setup(n, p, rupt=True), "XVARD", ["XLOOP"], check=wl_check(n, p)))

    def wl_over_setup(p):
        """TIME3 overflowed 3 cs ago (T3RUPT pending), the new task (dt 500) at position p."""
        def f(eng):
            m = eng.reset()
            times = [-3] + [50 * i for i in range(1, p - 1)] + [1000 * i for i in range(p, 5)]
            set_waitlist(eng, [(t, eng.label(f"XTASK{i + 1}"), BB30) for i, t in enumerate(times)])
            m.mem[Lay.A] = sx16(500)
        return f

    for p in range(2, 6):
        add(Case("WAITLIST, TIME3 overflowed", f"T3RUPT pending (task 1 due 3 cs ago), new at {p}",
                 {"p": p}, wl_over_setup(p), "XWAIT", ["RWAIT"], check=wl_check(5, p)))

    def t3_setup(n, again):
        def f(eng):
            m = eng.reset()
            times = [0] + ([0] if again else []) + [100 * i for i in range(1, 9)]
            times = times[:n]
            set_waitlist(eng, [(t, eng.label(f"XTASK{i + 1}"), BB30) for i, t in enumerate(times)],
                         t_first_empty=0 if n == 0 else EMPTY_DT)
            m.mem[Lay.A] = sx16(0o1111)
            m.mem[Lay.L] = sx16(0o2222)
            m.mem[Lay.Q] = sx16(0o3333)
            m.z = eng.label("XLOOP")
            m.st[Lay.S_INTEN] = 1
            m.request_interrupt(3)
            st = eng.run(eng.label("XLOOP"), {"vector": 0o4014})
            if st[1] != "vector":
                raise RuntimeError("no T3RUPT")
        return f

    for n in range(0, 10):
        for again in ((False, True) if n >= 2 else (False,)):
            end = "XTASK1" if n else "SVCT3"
            add(Case("T3RUPT", f"{n} listed{', next due too' if again else ''}",
                     {"n": n, "again": int(again)}, t3_setup(n, again), 0o4014, [end]))

    def tov_setup(n, again):
        def f(eng):
            t3_setup(n, again)(eng)
            eng.run(0o4014, {"task": eng.lfull("XTASK1")})
        return f

    for n in range(1, 10):
        for again in ((False, True) if n >= 2 else (False,)):
            add(Case("TASKOVER", f"{n} listed, {'next task due' if again else 'resume'}",
                     {"n": n, "again": int(again)}, tov_setup(n, again), "XTASK1",
                     ["XTASK2" if again else "XLOOP"]))

    # 6. ALARM ------------------------------------------------------------------------------------
    for i, fr in enumerate(([0, 0, 0], [0o1201, 0, 0], [0o1201, 0o1202, 0], [0o1201, 0o1202, 0o1203],
                            [0o1201, 0o1202, 0o41203])):
        def f(eng, fr=fr):
            m = eng.reset()
            running(m, PRIO(20), eng.label("XLOOP"))
            for j in range(3):
                m.mem[FAILREG + j] = fr[j]
        add(Case("ALARM", ["first alarm", "second", "third", "fourth (MULTFAIL)",
                           "fifth (MULTFAIL)"][i], {"first": int(i == 0), "multi": int(i >= 3),
                                                    "third": int(i == 2)}, f, "XALARM", ["RALARM"]))

    # extras: the idle loop picking up a job --------------------------------------------------------
    def idle_setup(newjob):
        def f(eng):
            m = eng.reset()
            if newjob == 0:
                put_job(m, 0, PRIO(20), eng.label("XNEWJ"))
                m.mem[NEWJOB] = 0
            else:
                put_job(m, 0, PRIO(20), 0o60000 + 0o1700, sleeping=True, bankset=0o63)
                put_job(m, newjob // 12, PRIO(30), eng.label("XNEWJ"))
                m.mem[NEWJOB] = newjob
        return f

    add(Case("idle->job (NUDIRECT)", "ADVAN, NEWJOB=+0", {}, idle_setup(0), "ADVAN",
             ["XNEWJ"]))
    add(Case("idle->job (NUCHANG2)", "ADVAN, NEWJOB=36 (core set 3)", {}, idle_setup(36), "ADVAN",
             ["XNEWJ"]))
    return out


# --- running ---------------------------------------------------------------------------------------
def resolve_start(eng, start):
    """(12-bit address, fixed bank to select or None)."""
    if isinstance(start, int):
        return start, None
    if start in eng.snip:
        return eng.label(start), BANK
    p = eng.sym[start]
    if p < 0o10000:
        return p, None
    return 0o2000 + (p & 0o1777), (p - 0o10000) // 0o2000


def resolve_end(eng, name):
    if name in eng.snip:
        return eng.lfull(name)
    if name == "INTPRET3":   # INTRSM's LXCH BBANK; TCF INTPRET +3 (the native dispatch goes there)
        return eng.entry("INTPRET")[1] + 3
    return eng.entry(name)[1]


VIA = {  # Luminary labels passed on the way: the segments between them are reported too
    "NOVAC": ["NOVAC2", "ENDFIND"], "FINDVAC": ["FINDVAC2", "NOVAC2", "ENDFIND"],
    "ENDOFJOB->job": ["EJSCAN", "CHANJOB"], "ENDOFJOB->idle": ["EJSCAN", "DUMMYJOB"],
    "JOBSLEEP->job": ["EJSCAN", "CHANJOB"], "JOBSLEEP->idle": ["EJSCAN", "DUMMYJOB"],
    "PRIOCHNG stays": ["EJSCAN", "ENDPRCHG"], "PRIOCHNG->job": ["EJSCAN", "CHANJOB"],
    "CHANG1": ["CHANJOB", "ENDPRCHG"], "CHANG2": ["CHANG2", "CHANJOB", "ENDPRCHG"],
    "JOBWAKE": ["JOBWAKE2", "ENDFIND"], "JOBWAKE not found": ["JOBWAKE2", "ENDFIND"],
    "WAITLIST": ["WAIT2", "LVWTLIST"], "TWIDDLE": ["WAIT2", "LVWTLIST"],
    "WAITLIST, TIME3 overflowed": ["WAIT2", "LVWTLIST"],
    "FIXDELAY+TASKOVER": ["WAIT2", "LVWTLIST", "TASKOVER"],
    "VARDELAY+TASKOVER": ["WAIT2", "LVWTLIST", "TASKOVER"],
    "T3RUPT": ["T3RUPT", "T3RUPT2"], "TASKOVER": ["T3RUPT2", "RESUME"],
    "ALARM": ["CHKFAIL1", "MULTEXIT"],
    "idle->job (NUDIRECT)": ["NUDIRECT"], "idle->job (NUCHANG2)": ["NUCHANG2", "CHANJOB"],
}


def run_case(eng, c):
    c.setup(eng)
    ends = {n: resolve_end(eng, n) for n in c.ends}
    via = None
    names = [] if eng.native else list(dict.fromkeys((c.via or []) + VIA.get(c.group, [])))
    if names:
        via = [eng.entry(v)[1] for v in names]
    start, fb = resolve_start(eng, c.start)
    if fb is not None:
        eng.m.set_banks(fb=fb)
    mct, end, seen = eng.run(start, ends, via=via)
    note = c.check(eng) if c.check else None
    vias = {}
    for v in names:
        f = eng.entry(v)[1]
        if f in seen:
            vias[v] = seen[f]
    vias = dict(sorted(vias.items(), key=lambda kv: kv[1]))
    return mct, vias, note, sched_state(eng), getattr(eng, "charged", 0)


def fit(rows, keys, field="flight"):
    """Least squares mct ~ c0 + sum c_k * feat_k, integers; returns (coeffs, max deviation)."""
    if not rows:
        return np.zeros(len(keys) + 1, dtype=int), 0
    X = np.array([[1.0] + [r["feats"][k] for k in keys] for r in rows])
    y = np.array([r[field] for r in rows], dtype=float)
    live = [0] + [j for j in range(1, X.shape[1]) if np.ptp(X[:, j]) > 0]  # constant: no term
    cl, *_ = np.linalg.lstsq(X[:, live], y, rcond=None)
    c = np.zeros(X.shape[1])
    c[live] = cl
    c = np.round(c).astype(int)
    dev = int(np.max(np.abs(X @ c - y))) if len(rows) else 0
    return c, dev


def fmt_formula(c, keys):
    s = f"{c[0]}"
    for v, k in zip(c[1:], keys):
        if v:
            s += f" {'+' if v > 0 else '-'} {abs(v)}·{k}"
    return s


FITS = {  # group -> feature keys, meaning
    "NOVAC": (["k", "set"], "k = core set found = core sets taken before the first free one (0-7; k = 0 only when idle with core set 0 free: SPECTEST, NEWJOB := +0), set = NEWJOB set to the new job (it outranks the running job, or core set 0 holds a sleeper while idle)"),
    "FINDVAC": (["v", "k", "set"], "v = VAC areas taken before the first free one (0-4); k, set as NOVAC"),
    "ENDOFJOB->job": (["S", "W", "H", "T", "vac"], "S = sleeping jobs in core sets 1-7, W = active jobs waiting, H = times a new highest is found in the scan (1..W), T = active jobs whose PRIORITY word equals the highest so far (ties: the earlier core set wins), vac = the ending job had a VAC area; free core sets cost nothing extra"),
    "ENDOFJOB->idle": (["S", "vac"], "to ADVAN (DUMMYJOB's 8 included); S sleeping jobs"),
    "CHANG1": (["interp", "ovf", "pn"], "interp = new job interpretive (to INTRSM), ovf = OVFIND set, pn = new job's saved PUSHLOC negative (its OVFIND)"),
    "CHANG2": (["interp", "ovf", "pn"], "from DANZIG (EDOP 0, NEWJOB set)"),
    "JOBSLEEP->job": (["S", "W", "H", "T"], "as ENDOFJOB"),
    "JOBSLEEP->idle": (["S"], "to ADVAN"),
    "JOBWAKE": (["k", "s", "f", "set", "spec"], "k = core set of the sleeper (core sets scanned before it), s = non-matching sleepers and f = free core sets among them, set = woken job outranks the running one (NEWJOB set), spec = idle and the sleeper in core set 0 (SPECTEST)"),
    "JOBWAKE not found": (["s", "f"], "all 8 core sets scanned; s = sleeping (non-matching) jobs, f = free core sets; LOCCTR := -1"),
    "PRIOCHNG stays": (["W", "S"], "W lower active jobs waiting, S sleeping"),
    "PRIOCHNG->job": (["W", "H"], "to the highest waiting job"),
    "WAITLIST": (["first"], "first = the new task goes first (TIME3 reset); otherwise the cost is the same whatever its position p = 2..9 and the number n of tasks listed (each further WTLST5 test costs 5 MCT, the one XCH + one DXCH it saves cost 5)"),
    "TWIDDLE": (["first"], "as WAITLIST"),
    "WAITLIST, TIME3 overflowed": ([], "WAIT2's other branch (C(TIME3) < 0200: T3RUPT due but not taken yet)"),
    "FIXDELAY+TASKOVER": (["first"], "TC FIXDELAY to the resumed program (TASKOVER's resume, 21 - 1, included)"),
    "VARDELAY+TASKOVER": (["first"], "as FIXDELAY"),
    "T3RUPT": (["n", "again"], "04014 to the first task's first instruction; again = RUPTAGN set"),
    "TASKOVER": (["again"], "TC TASKOVER to the resumed program / to the next task (RUPTAGN +1)"),
    "ALARM": (["first", "third", "multi"], "TC ALARM to the word after the code"),
    "idle->job (NUDIRECT)": ([], "from ADVAN (the idle loop's CCS NEWJOB) to the job"),
    "idle->job (NUCHANG2)": ([], "from ADVAN to the job (CHANJOB included)"),
}


NATIVE_FITS = {  # features the native services' current charges depend on (agc/sched)
    "NOVAC": ["k", "set", "k0"], "FINDVAC": ["v", "k", "set", "k0"],
    "ENDOFJOB->job": ["H"], "ENDOFJOB->idle": [], "JOBSLEEP->job": ["H"], "JOBSLEEP->idle": [],
    "CHANG1": ["interp"], "CHANG2": ["interp"], "JOBWAKE": ["k", "spec"], "JOBWAKE not found": [],
    "PRIOCHNG stays": [], "PRIOCHNG->job": ["H"], "WAITLIST": ["p"], "TWIDDLE": ["p"],
    "FIXDELAY+TASKOVER": ["p"], "VARDELAY+TASKOVER": ["p"], "WAITLIST, TIME3 overflowed": ["p"], "T3RUPT": [], "TASKOVER": ["again"],
    "ALARM": [],
}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("src", nargs="?", default="/tmp/lum")
    ap.add_argument("--md", default=None, help="write the markdown table here")
    ap.add_argument("--no-native", action="store_true")
    args = ap.parse_args(argv)
    fl = Flight(args.src)
    na = None if args.no_native else Native()
    rows = []
    for c in cases():
        r = {"group": c.group, "desc": c.desc, "feats": c.feats}
        try:
            r["flight"], r["fvia"], r["fnote"], fst, _ = run_case(fl, c)
        except RuntimeError as e:
            r["flight"], r["fvia"], r["fnote"], fst = None, {}, str(e), None
        r["native"], r["nnote"], r["diff"] = None, None, []
        if na is not None:
            try:
                r["native"], _, r["nnote"], nst, r["charged"] = run_case(na, c)
                r["rope"] = r["native"] - r["charged"]   # instructions the project rope runs
                if r["flight"] is not None:
                    r["need"] = r["flight"] - r["rope"]
                if fst is not None:
                    ign = set(c.ignore)
                    if c.group not in ("NOVAC", "FINDVAC", "JOBWAKE"):
                        # after a dispatch (DXCH LOC; DTCB) core set 0's LOC/BANKSET hold the
                        # old A, L in the flight code: don't-care words
                        ign |= {"cs0+8", "cs0+9"}
                    r["diff"] = [k for k in fst if fst[k] != nst[k] and k not in ign]
                    r["states"] = (fst, nst)
            except RuntimeError as e:
                r["nnote"] = str(e)
        rows.append(r)
    lines = report(rows)
    print("\n".join(lines))
    if args.md:
        Path(args.md).write_text("\n".join(lines) + "\n")
    return rows


def report(rows):
    out = []
    groups = []
    for r in rows:
        if r["group"] not in groups:
            groups.append(r["group"])
    out.append("## Formulas\n")
    out.append("flight = Luminary099, MCT from the dispatch of the calling TC (or 04014, DANZIG, "
               "ADVAN) to the dispatch of the first instruction returned/jumped to; dev = worst "
               "|formula - measurement|.  native = agc/sched on the project rope, same start and "
               "end; rope = what the project rope itself executes on the way (the TC, the "
               "T3RUPT lead-in, RESUME...); *should charge* = flight - rope, what the services "
               "must charge to match the flight cost.\n")
    out.append("| routine | flight formula | dev | cases | native - flight | rope | native charges now | dev | should charge | dev |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for g in groups:
        rs = [r for r in rows if r["group"] == g and r["flight"] is not None]
        keys, meaning = FITS.get(g, ([], ""))
        c, dev = fit(rs, keys)
        nr = [r for r in rs if r["native"] is not None]
        ds = [r["native"] - r["flight"] for r in nr]
        nd = (f"{min(ds):+d} .. {max(ds):+d}" if min(ds) != max(ds) else f"{ds[0]:+d}") if ds else "-"
        ropes = sorted({r["rope"] for r in nr})
        rope = "/".join(str(x) for x in ropes) if ropes else "-"
        nk = NATIVE_FITS.get(g, keys)
        if nr:
            cn, devn = fit(nr, nk, "charged")
            cs_, devs = fit(nr, keys, "need")
            now, need = fmt_formula(cn, nk), fmt_formula(cs_, keys)
        else:
            now = need = "-"
            devn = devs = ""
        out.append(f"| {g} | {fmt_formula(c, keys)} | {dev} | {len(rs)} | {nd} | {rope} | "
                   f"{now} | {devn} | {need} | {devs} |")
    out.append("")
    out.append("## Segments (flight): the same formulas between the Luminary labels passed\n")
    out.append("| routine | segment | formula | dev |")
    out.append("|---|---|---|---|")
    for g in groups:
        rs = [r for r in rows if r["group"] == g and r["flight"] is not None]
        keys, _ = FITS.get(g, ([], ""))
        orders = {tuple(r["fvia"]) for r in rs}
        for order in sorted(orders):
            sub = [r for r in rs if tuple(r["fvia"]) == order]
            pts = ["start"] + list(order) + ["end"]
            for a, b in zip(pts, pts[1:]):
                for r in sub:
                    va = 0 if a == "start" else r["fvia"][a]
                    vb = r["flight"] if b == "end" else r["fvia"][b]
                    r["_seg"] = vb - va
                c, dev = fit(sub, keys, "_seg")
                tag = f" ({len(sub)} of {len(rs)} cases)" if len(orders) > 1 else ""
                out.append(f"| {g}{tag} | {a} -> {b} | {fmt_formula(c, keys)} | {dev} |")
    out.append("")
    for g in groups:
        keys, meaning = FITS.get(g, ([], ""))
        out.append(f"### {g}\n")
        if meaning:
            out.append(meaning + "\n")
        out.append("| case | flight | native | native - flight | native charged | notes |")
        out.append("|---|---|---|---|---|---|")
        for r in rows:
            if r["group"] != g:
                continue
            f, n = r["flight"], r["native"]
            notes = []
            if g in ("NOVAC", "FINDVAC", "JOBWAKE", "JOBWAKE not found") and "states" in r:
                notes.append(f"NEWJOB after: {_o(r['states'][0]['NEWJOB'])}")
            if r.get("fvia"):
                notes.append("at " + ", ".join(f"{k} {v}" for k, v in r["fvia"].items()))
            if r["fnote"]:
                notes.append("flight: " + r["fnote"])
            if r["nnote"]:
                notes.append("native: " + r["nnote"])
            if r["diff"]:
                fst, nst = r["states"]
                notes.append("state differs (flight/native): " + ", ".join(
                    _diff(k, fst[k], nst[k]) for k in r["diff"][:6]))
            d = f"{n - f:+d}" if (f is not None and n is not None) else ""
            out.append(f"| {r['desc']} | {f if f is not None else '-'} | "
                       f"{n if n is not None else '-'} | {d} | {r.get('charged', '-')} | "
                       f"{'; '.join(notes)} |")
        out.append("")
    return out


def _diff(k, a, b):
    if k == "waitlist":
        d = [f"slot {i + 1} {x}/{y}" for i, (x, y) in enumerate(zip(a, b)) if x != y]
        return "waitlist " + ", ".join(d)
    return f"{k} {_o(a)}/{_o(b)}"


def _o(v):
    if isinstance(v, int):
        return f"{v:o}"
    return str(v)


if __name__ == "__main__":
    main()
