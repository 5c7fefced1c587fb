"""The exceptions of ``agc``: one base class, one subclass per kind of input file.

Every error names the file and the place in it, and prints on one line as
``"{path}: {where}: {message}"`` (parts that are unknown are left out), so that a message can be
pasted into an editor's "go to" or grepped from a log:

>>> str(RopeError("even parity", path="Luminary099.bin", where="bank 05, word 0123 (byte 12345)"))
'Luminary099.bin: bank 05, word 0123 (byte 12345): even parity'
>>> str(SnapshotError("unknown snapshot version 7 (this agc reads 1)", path="s.npz"))
's.npz: unknown snapshot version 7 (this agc reads 1)'

The pieces stay available as attributes (``message``, ``path``, ``where``) for programs that
want to present them differently.
"""

from __future__ import annotations

import os

__all__ = ["AgcError", "RopeError", "SnapshotError", "AsmError", "ScenarioError"]


def load_toml(path, error: type["AgcError"]) -> dict:
    """A TOML file as a dict; an unreadable file or bad TOML is ``error`` naming the file."""
    import tomllib

    p = os.fspath(path)
    try:
        with open(p, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        raise error(e.strerror or str(e), path=p) from None
    except tomllib.TOMLDecodeError as e:
        raise error(f"not TOML: {e}", path=p) from None


class AgcError(Exception):
    """Base class of the errors ``agc`` raises about its inputs.

    ``path`` is the file concerned (``None`` if there is none), ``where`` the place in it in the
    file's own terms: ``"byte 1234"``, ``"bank 05, word 0123"``, ``"line 17"``, ``"array 'mem'"``.
    """

    def __init__(self, message: str, *, path: str | os.PathLike | None = None,
                 where: str | None = None):
        super().__init__(message)
        self.message = str(message)
        self.path = None if path is None else os.fspath(path)
        self.where = where

    def __str__(self) -> str:
        parts = [str(p) for p in (self.path, self.where) if p not in (None, "")]
        parts.append(self.message)
        # One line, whatever the message contained.
        return " ".join(": ".join(parts).split())

    def __repr__(self) -> str:
        return (f"{type(self).__name__}({self.message!r}, path={self.path!r}, "
                f"where={self.where!r})")

    def __reduce__(self):
        # Keyword-only arguments defeat Exception's default pickling (multiprocessing, Dask).
        return (_rebuild, (type(self), self.message, self.path, self.where))


def _rebuild(cls, message, path, where):
    return cls(message, path=path, where=where)


class RopeError(AgcError):
    """A rope image (``.bin``) that cannot be read or written: size, parity, word values."""


class SnapshotError(AgcError):
    """A machine snapshot (``.npz``) or a text core dump that cannot be read or applied."""


class AsmError(AgcError):
    """An assembly source the assembler rejects (``where`` = ``"line N"``)."""


class ScenarioError(AgcError):
    """A scenario file that cannot be read or run (``where`` = ``"line N"`` or a key path)."""
