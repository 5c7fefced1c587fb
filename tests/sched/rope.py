"""Build test ropes: the project's operating layer (programs/system/system.agc) plus a test
program, and boot them with chosen restart groups active."""

from __future__ import annotations

from agc.sched import cells as C
from agc.system import LGC, SYSTEM_SOURCE

SYSTEM = SYSTEM_SOURCE.parent / "system.agc"

# Shared pieces of the test programs: a log in erasable and the routine that appends to it.
COMMON = """
\t\tSETLOC\t1100
LOGN\t\tERASE
LOG\t\tERASE\t+27D
CNT\t\tERASE\t+7

\t\tSETLOC\t5000
# LOGIT: append A to LOG (LOGN counts); returns with TC Q.
LOGIT\t\tINDEX\tLOGN
\t\tTS\tLOG
\t\tINCR\tLOGN
\t\tTC\tQ
"""


def build(program: str, *, groups: dict[int, int] | None = None, engine: str = "kernel") -> LGC:
    """An LGC with the test program; ``groups``: restart group -> phase active at power-up, so
    the first GOPROG restarts them (a cold start with none would be a fresh start + 1107)."""
    lgc = LGC.system(str(SYSTEM), extra=COMMON + program, engine=engine)
    mem = lgc.machine.mem
    for g in range(1, C.RESTART_GROUPS + 1):
        p = (groups or {}).get(g, 0)
        mem[C.PHASES + 2 * (g - 1)] = ~p & 0o77777
        mem[C.PHASES + 2 * (g - 1) + 1] = p
    for n in range(1, C.VAC_AREAS + 1):  # a warm machine: VAC areas and core sets as left free
        pass
    return lgc


def log(lgc) -> list[int]:
    n = lgc.read("LOGN")
    return [lgc.read("LOG", i) for i in range(n)]


def restart_table(*entries: str) -> str:
    """RESTARTTAB with group 1 holding the given phase entries (each 'kind, value, label')."""
    lines = ["\t\tSETLOC\t5400", "RESTARTTAB\tADRES\tGROUP1"] + ["\t\tOCT\t0"] * 5
    lines.append(f"GROUP1\t\tDEC\t{len(entries)}")
    for e in entries:
        kind, value, label = [x.strip() for x in e.split(",")]
        lines += [f"\t\tDEC\t{kind}", f"\t\tOCT\t{value}", f"\t\t2CADR\t{label}"]
    return "\n".join(lines) + "\n"


# A pad load (docs/padload.md) with restart group 1 at phase 1 and the others inactive, for
# scenarios whose rope starts its program from RESTARTTAB (the first GOPROG restarts it).
GROUP1_PAD = ('[octal]\nPHASE1 = "00001"\n"-PHASE1" = "77776"\n'
              + "".join(f'"-PHASE{g}" = "77777"\n' for g in range(2, C.RESTART_GROUPS + 1)))
