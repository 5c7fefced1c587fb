"""Which device owns which input bits and counter cells (issue 6: two devices owning the same
bit is an error at start).  Each device module declares what it drives; :func:`check` is called
with the devices attached to one LGC before it runs."""

from __future__ import annotations

from dataclasses import dataclass, field

from .. import layout as Lay


@dataclass(frozen=True)
class Owns:
    """What one device drives: ``channels`` {channel: bit mask}, ``counters`` (cell addresses)."""

    name: str
    channels: dict = field(default_factory=dict)
    counters: tuple = ()


class DeviceConflict(ValueError):
    """Two devices drive the same channel bit or counter cell."""


# The devices of this package (their modules say why)
DSKY = Owns("DSKY", {Lay.CH_MNKEYIN: 0o37, Lay.CH_CHAN32: 0o20000})
IMU = Owns("IMU", {Lay.CH_CHAN30: 0o76400},   # operate, cage, CDU fail, IMU fail, turn-on, temp
           (Lay.CDUX, Lay.CDUY, Lay.CDUZ, Lay.PIPAX, Lay.PIPAY, Lay.PIPAZ))


def check(devices) -> None:
    """Raise DeviceConflict if two of ``devices`` (Owns) drive the same bit or counter."""
    bits: dict[tuple[int, int], str] = {}
    cells: dict[int, str] = {}
    for d in devices:
        for ch, mask in d.channels.items():
            for b in range(15):
                if mask >> b & 1:
                    other = bits.setdefault((ch, b), d.name)
                    if other != d.name:
                        raise DeviceConflict(f"channel {ch:o} bit {b + 1}: driven by both "
                                             f"{other} and {d.name}")
        for c in d.counters:
            other = cells.setdefault(c, d.name)
            if other != d.name:
                name = Lay.REGISTER_NAMES.get(c, f"{c:o}")
                raise DeviceConflict(f"counter {name}: driven by both {other} and {d.name}")
