"""Reading the operating layer's state out of erasable memory: jobs, VAC areas, waitlist
tasks, restart groups, alarms (what explains a 1202).  Works on any machine whose rope keeps
the Luminary099 layout (the project rope, or a flight rope)."""

from __future__ import annotations

from dataclasses import dataclass

from .. import layout as Lay
from ..word import to_int
from . import cells as C

M15 = 0o77777


@dataclass(frozen=True)
class Job:
    core_set: int      # 0 = running (or the last to run)
    priority: int      # 0-31 (PRIOnn)
    state: str         # "running", "waiting", "asleep"
    loc: int           # LOC (negated while an interpretive job is suspended)
    bankset: int
    vac: int | None    # VAC area number 1-5, None for a NOVAC job
    interpretive: bool


@dataclass(frozen=True)
class Task:
    due_cs: int        # centiseconds from now
    genadr: int
    bbcon: int


def jobs(mem) -> list[Job]:
    out = []
    newjob = int(mem[C.NEWJOB]) & M15
    for k in range(C.CORE_SETS):
        base = C.CORE_SET_0 + C.CORE_SET_WORDS * k
        p = int(mem[base + C.CS_PRIORITY]) & M15
        if p == C.NEG0:
            continue
        asleep = bool(p & 0o40000)
        pw = (~p & M15) if asleep else p
        vaca = pw & 0o777
        vac = None
        for n in range(1, C.VAC_AREAS + 1):
            if vaca == C.VAC1USE + (C.VAC_WORDS + 1) * (n - 1) + 1:
                vac = n
        loc = int(mem[base + C.CS_LOC]) & M15
        if asleep:
            state = "asleep"
        elif k == 0 and newjob != C.NEG0:
            state = "running"
        else:
            state = "waiting"
        out.append(Job(k, (pw >> 9) & 0o37, state, loc, int(mem[base + C.CS_BANKSET]) & M15, vac,
                       bool(loc & 0o40000) and loc != C.NEG0))
    return out


def vac_use(mem) -> list[bool]:
    """True for each VAC area that is taken."""
    return [(int(mem[C.VAC1USE + (C.VAC_WORDS + 1) * n]) & M15) == 0 for n in range(C.VAC_AREAS)]


def tasks(mem, *, endtask: int | None = None) -> list[Task]:
    """The waitlist (without its empty ENDTASK slots when ``endtask`` is given)."""
    t3 = int(mem[Lay.TIME3]) & M15
    t = -t3 if t3 < 0o200 else 0o40000 - t3
    out = []
    for i in range(C.WAIT_TASKS):
        g = int(mem[C.LST2 + 2 * i]) & M15
        b = int(mem[C.LST2 + 2 * i + 1]) & M15
        if endtask is None or g != endtask:
            out.append(Task(t, g, b))
        if i < C.WAIT_TASKS - 1:
            t += 1 - to_int(int(mem[C.LST1 + i]) & M15)
    return out


def restart_groups(mem) -> dict[int, tuple[int, bool]]:
    """Group -> (phase, pair consistent)."""
    out = {}
    for g in range(1, C.RESTART_GROUPS + 1):
        a = C.PHASES + 2 * (g - 1)
        p, mp = int(mem[a + 1]) & M15, int(mem[a]) & M15
        out[g] = (p, mp == (~p & M15))
    return out


def alarms(mem) -> list[int]:
    return [int(mem[C.FAILREG + i]) & M15 for i in range(3)]


def report(lgc) -> str:
    """A text report of the operating layer of an LGC (as ``agc run --os`` prints it)."""
    mem = lgc.machine.mem
    lines = [f"t = {lgc.seconds:.3f} s   NEWJOB {int(mem[C.NEWJOB]) & M15:05o}"
             f"   REDOCTR {int(mem[C.REDOCTR]) & M15}"
             f"   FAILREG {' '.join(f'{a:05o}' for a in alarms(mem))}"]
    if lgc.os is not None:
        lines[0] += f"   duty cycle {100 * lgc.os.duty_cycle():.1f}% (since power-up)"
    lines.append("jobs:  core set  prio  state     LOC    BANKSET  VAC")
    for j in jobs(mem):
        lines.append(f"       {j.core_set:8d}  {j.priority:4o}  {j.state:8s}  {j.loc:05o}  {j.bankset:05o}"
                     f"    {j.vac if j.vac else '-'}{'  (interpretive)' if j.interpretive else ''}")
    lines.append("VAC areas taken: " + " ".join(str(i + 1) for i, t in enumerate(vac_use(mem)) if t))
    end = lgc.symbols.get("SVCT3")
    lines.append("waitlist:  due (s)   task")
    for t in tasks(mem, endtask=end):
        lines.append(f"           {t.due_cs / 100:7.2f}   {t.genadr:05o} bb {t.bbcon:05o}")
    groups = restart_groups(mem)
    active = [f"{g}.{p}" + ("" if ok else " (BAD PAIR)") for g, (p, ok) in groups.items()
              if p or not ok]
    lines.append("restart groups: " + (", ".join(active) if active else "none active"))
    return "\n".join(lines)
