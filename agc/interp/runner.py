"""Run a machine with the native interpreter at its trap addresses.

``run(machine, interp, mct)`` runs the CPU and, whenever it stops at one of the interpreter's
entry points (INTPRET, INTPRET +3, DANZIG, NOIBNKSW), runs the interpretive program natively,
until the MCT budget is spent or the CPU stops for another reason.
"""

from __future__ import annotations

from .. import layout as Lay
from .dispatch import DANZIG, INTPRET3, NOIBNKSW


def fixed_fixed_full(addr12: int) -> int:
    """Trap-space address of a fixed-fixed 12-bit address (where entry points live)."""
    if addr12 >= 0o6000:
        return 3 * 0o2000 + addr12 - 0o6000
    if addr12 >= 0o4000:
        return 2 * 0o2000 + addr12 - 0o4000
    raise ValueError(f"entry point {addr12:o} is not in fixed-fixed memory")


def install(machine, interp) -> dict[int, str]:
    """Set the CPU traps at the interpreter's entry points; returns {full address: name}."""
    names = {}
    for name in ("INTPRET", "INTPRET3", "DANZIG", "NOIBNKSW"):
        full = fixed_fixed_full(interp.traps[name])
        machine.set_trap(full)
        names[full] = name
    return names


def run(machine, interp, mct: int, *, entries: dict[int, str] | None = None, services=None):
    """Run ``mct`` cycles; returns the last CPU Stop that was not an interpreter entry.

    ``services``: optional {full address: callable(budget_mct)} for other native services."""
    entries = entries if entries is not None else install(machine, interp)
    target = machine.mct + int(mct)
    kinds = {"INTPRET3": INTPRET3, "DANZIG": DANZIG, "NOIBNKSW": NOIBNKSW}
    while True:
        stop = machine.run(until_mct=target)
        if stop.reason != Lay.STOP_TRAP:
            return stop
        full = machine.full_address(machine.z)
        name = entries.get(full)
        if name is None:
            fn = services.get(full) if services else None
            if fn is None:
                return stop
            fn(target)
            continue
        if name == "INTPRET":
            interp.enter_intpret(target)
        else:
            interp.enter(kinds[name], target)
        if machine.mct >= target:
            return stop
