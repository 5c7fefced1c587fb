"""Nouns defined by the rope's typed symbols: a noun is one table entry naming the erasable
symbols of its components and how the DSKY shows each; the scale and unit come from the
symbol's ``@TYPE UNIT Bn`` annotation (the typed symbol table), so nothing is scaled twice.

A noun file (TOML, e.g. ``programs/system/nouns.toml``)::

    [68]                                   # the noun number
    components = ["CYCLES", "TEMP1", "RN[2]"]   # typed erasable symbols ([i]: a vector's component)
    formats = ["whole", "fraction", "fraction"]

Formats: ``octal`` (the first word), ``whole`` (an integer), ``fraction`` (.XXXXX), ``degrees``
(XXX.XX of a 15-bit CDU word), and unit formats converted from the symbol's unit: ``ft``
(XXXXX), ``fps`` (XXXX.X ft/s), ``nmi`` (XXXX.X nautical miles), ``m`` (XXXXX), ``mps``
(XXXX.X m/s), ``deg`` (XXX.XX), ``s`` (XXX.XX seconds).
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass

from ..errors import AgcError

M15 = 0o77777
FT, NMI = 0.3048, 1852.0
# display format -> (SI unit it converts from, factor from that unit, decimal places)
UNIT_FORMATS = {"ft": ("m", 1 / FT, 0), "fps": ("m/s", 1 / FT, 1), "nmi": ("m", 1 / NMI, 1),
                "m": ("m", 1.0, 0), "mps": ("m/s", 1.0, 1), "deg": ("rad", 180 / math.pi, 2),
                "s": ("s", 1.0, 2)}
WORD_FORMATS = ("octal", "whole", "fraction", "degrees")
# declared units -> (SI unit, factor to it)
DECLARED = {"m": ("m", 1.0), "m/s": ("m/s", 1.0), "m/cs": ("m/s", 100.0), "cs": ("s", 0.01),
            "s": ("s", 1.0), "rad": ("rad", 1.0), "deg": ("rad", math.pi / 180),
            "rev": ("rad", 2 * math.pi), "ft": ("m", FT), "ft/s": ("m/s", FT)}


class NounError(AgcError, ValueError):
    """A noun table entry that cannot be used (the message names the file, the noun and the
    component)."""


@dataclass(frozen=True)
class Component:
    name: str
    address: int          # flat erasable address of the symbol
    type: object          # its TypeInfo (None for an untyped symbol)
    index: int | None     # the component of a vector
    fmt: str

    def read(self, mem):
        n = self.type.words if self.type is not None else 1
        words = [int(mem[self.address + i]) & M15 for i in range(n)]
        if self.type is None:
            return words[0], words
        v = self.type.from_words(words)
        return (v[self.index] if self.index is not None else v), words

    def write(self, mem, value) -> None:
        cur, words = self.read(mem)
        if self.index is not None:
            vals = list(self.type.from_words(words))
            vals[self.index] = value
            value = vals
        for i, w in enumerate(self.type.to_words(value)):
            mem[self.address + i] = w


def _si(comp: Component, value: float) -> float:
    unit = getattr(comp.type, "unit", "") or ""
    if unit not in DECLARED:
        raise NounError(f"{comp.name}: unit {unit!r} has no conversion")
    return value * DECLARED[unit][1]


def display(comp: Component, mem) -> list[str]:
    """Sign + 5 digits for the DSKY register (V06/V16)."""
    value, words = comp.read(mem)
    if comp.fmt == "octal":
        return [" "] + list(f"{words[0]:05o}")
    if comp.fmt in UNIT_FORMATS:
        si_unit, factor, places = UNIT_FORMATS[comp.fmt]
        v = _si(comp, value) * factor * 10 ** places
    elif comp.fmt == "fraction":
        v = value * 1e5
    elif comp.fmt == "degrees":
        v = (words[0] / 32768) * 36000
    else:  # whole
        v = value
    mag = min(int(round(abs(v))), 99999)
    return ["-" if v < 0 else "+"] + list(f"{mag:05d}")


def load(comp: Component, mem, digits: str, sign: str) -> bool:
    """Store a keyed register (octal if no sign) into the component; False if it cannot."""
    if not sign:
        mem[comp.address] = int(digits, 8) & M15
        return True
    v = int(digits) * (-1 if sign == "-" else 1)
    if comp.fmt in UNIT_FORMATS:
        si_unit, factor, places = UNIT_FORMATS[comp.fmt]
        unit = comp.type.unit
        value = v / 10 ** places / factor / DECLARED[unit][1]
    elif comp.fmt == "fraction":
        value = v / 1e5
    elif comp.fmt == "whole":
        value = v
    else:
        return False
    try:
        comp.write(mem, value)
    except (ValueError, OverflowError):
        return False
    return True


def load_table(path, symbols) -> dict[int, list[Component]]:
    """Read a noun file against the assembler's (typed) symbol table."""
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise NounError(f"{path}: not TOML: {e}") from None
    table = {}
    for key, entry in data.items():
        where = f"{path}: noun [{key}]"
        if not key.isdigit() or not 1 <= int(key) <= 99:
            raise NounError(f"{where}: a noun is a number 1-99")
        names = entry.get("components", [])
        fmts = entry.get("formats", [])
        if not 1 <= len(names) <= 3 or len(fmts) != len(names):
            raise NounError(f"{where}: 1-3 components, one format each")
        comps = []
        for name, fmt in zip(names, fmts):
            m = re.fullmatch(r"([^\[\]]+)(?:\[(\d)\])?", name)
            sym = symbols.get(m.group(1)) if m else None
            if sym is None or getattr(sym, "kind", "E") != "E":
                raise NounError(f"{where}: {name} is not an erasable symbol")
            if fmt not in WORD_FORMATS and fmt not in UNIT_FORMATS:
                raise NounError(f"{where}: unknown format {fmt!r}")
            t = getattr(sym, "type", None)
            if fmt in UNIT_FORMATS and (t is None or t.unit not in DECLARED):
                raise NounError(f"{where}: {name} needs a typed unit for {fmt!r}")
            comps.append(Component(name, int(sym.value), t,
                                   int(m.group(2)) if m.group(2) else None, fmt))
        table[int(key)] = comps
    return table
