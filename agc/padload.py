"""Pad loads: erasable memory set by symbol name in engineering units, or by address in octal.

A pad load is a TOML file (``erasable_loads/``)::

    [set]                 # by symbol, in the unit and scale its typed annotation declares
    PROD = 12345          # @DP 1 B-28: an integer count
    RN = [1.0e6, 0.0, 2.5e5]   # @VEC m B-29: three components

    [octal]               # by address: a symbol, 0100, or E3,1400; value(s) in octal
    LOOPS = "00005"
    "E3,1400" = ["00007", "00010"]

Values are converted through the typed symbol table (``agc.asm.symbols.TypeInfo``, agc.word's
rounding).  Every entry is checked and converted before anything is written: a bad entry is
one error naming the file and the key, and the machine is left as it was.  :func:`dump_pad`
writes the typed symbols back in the same format.
"""

from __future__ import annotations

import os
import re

from .asm.address import Address
from .asm.symbols import TypeInfo
from .errors import AgcError, load_toml


class PadLoadError(AgcError):
    """A pad load that cannot be applied (``where`` = the TOML key)."""


def _address(key: str, symbols, path) -> Address:
    k = key.strip()
    if k in symbols:
        sym = symbols[k]
        if sym.kind != "E":
            raise PadLoadError(f"{k} is not an erasable location (kind {sym.kind})", path=path,
                               where=f"[octal] {key}")
        return Address.from_pseudo(sym.value)
    m = re.fullmatch(r"E([0-7]),([0-7]{4})", k.upper())
    if m:
        off = int(m.group(2), 8)
        if not 0o1400 <= off <= 0o1777:
            raise PadLoadError(f"{k}: a banked address is E<bank>,1400-1777", path=path,
                               where=f"[octal] {key}")
        return Address("E", int(m.group(1)), off - 0o1400)
    if re.fullmatch(r"[0-7]{1,4}", k) and int(k, 8) < 0o1400:
        return Address.from_pseudo(int(k, 8))
    raise PadLoadError(f"{k!r} is neither a symbol nor an erasable address (0000-1377, "
                       "En,1400-1777)", path=path, where=f"[octal] {key}")


def _octal_words(value, path, where) -> list[int]:
    vals = value if isinstance(value, list) else [value]
    out = []
    for v in vals:
        t = str(v).strip()
        if not re.fullmatch(r"[0-7]{1,5}", t):
            raise PadLoadError(f"{v!r} is not a 15-bit octal word", path=path, where=where)
        out.append(int(t, 8))
    return out


def plan_pad(data: dict, symbols, path=None) -> list[tuple[Address, list[int]]]:
    """Check and convert a parsed pad load: [(address, words)], or raise PadLoadError."""
    plan = []
    unknown = set(data) - {"set", "octal"}
    if unknown:
        raise PadLoadError(f"unknown section [{sorted(unknown)[0]}] (sections: set, octal)",
                           path=path)
    for key, value in data.get("set", {}).items():
        where = f"[set] {key}"
        sym = symbols.get(key)
        if sym is None:
            raise PadLoadError(f"unknown symbol {key}", path=path, where=where)
        t: TypeInfo | None = sym.type
        if t is None:
            raise PadLoadError(f"{key} has no type annotation (@SP/@DP/@TP/@VEC/@MAT): set it "
                               "under [octal]", path=path, where=where)
        if sym.kind != "E":
            raise PadLoadError(f"{key} is not in erasable memory", path=path, where=where)
        try:
            words = t.to_words(value)
        except (TypeError, ValueError) as e:
            raise PadLoadError(f"{value!r} does not fit {t.kind} {t.unit} B{t.scale}: {e}",
                               path=path, where=where) from None
        plan.append((Address.from_pseudo(sym.value), words))
    for key, value in data.get("octal", {}).items():
        where = f"[octal] {key}"
        plan.append((_address(key, symbols, path), _octal_words(value, path, where)))
    for a, words in plan:
        if a.offset + len(words) > 0o400 and a.bank >= 3:
            raise PadLoadError(f"{len(words)} words from {a} run past the end of its bank",
                               path=path)
    return plan


def load_pad(path: str | os.PathLike, symbols, machine) -> int:
    """Apply a pad load file to ``machine`` (all or nothing); returns the words written."""
    p = os.fspath(path)
    plan = plan_pad(load_toml(p, PadLoadError), symbols, p)
    n = 0
    for a, words in plan:
        for i, w in enumerate(words):
            machine.write_erasable((a.bank * 0o400 + a.offset + i) // 0o400,
                                   (a.offset + i) % 0o400, w)
            n += 1
    return n


def dump_pad(symbols, machine) -> str:
    """The typed erasable symbols' current values as a pad load ([set] section)."""
    lines = ["# pad load dumped by agc (values in each symbol's declared unit)", "[set]"]
    for name in sorted(symbols):
        sym = symbols[name]
        if sym.kind != "E" or sym.type is None:
            continue
        a = Address.from_pseudo(sym.value)
        words = [int(machine.read_erasable((a.bank * 0o400 + a.offset + i) // 0o400,
                                           (a.offset + i) % 0o400))
                 for i in range(sym.type.words)]
        v = sym.type.from_words(words)
        text = "[" + ", ".join(repr(float(x)) for x in v) + "]" if isinstance(v, list) \
            else repr(float(v))
        unit = f"  # {sym.type.kind} {sym.type.unit} B{sym.type.scale}".rstrip()
        key = name if re.fullmatch(r"[A-Za-z0-9_-]+", name) else '"' + name + '"'
        lines.append(f"{key} = {text}{unit}")
    return "\n".join(lines) + "\n"
