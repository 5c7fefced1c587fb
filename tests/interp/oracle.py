"""Replay recorded flight-interpreter cases (tests/interp/data/oracle_*.json.gz) natively."""

from __future__ import annotations

import gzip
import json
import sys
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def load(name: str) -> list[dict]:
    with gzip.open(DATA / f"oracle_{name}.json.gz", "rt") as f:
        return json.load(f)["cases"]


@lru_cache(maxsize=1)
def native_harness():
    from tools.flight_oracle import FlightInterpreter

    return FlightInterpreter(None)


def replay(case: dict) -> dict:
    """Run a recorded case on the native interpreter (empty rope, same snippet)."""
    kw = {k: v for k, v in case.items() if k not in ("lines", "result", "id")}
    kw["cells"] = {int(k): v for k, v in kw.get("cells", {}).items()}
    kw["vac"] = {int(k): v for k, v in kw.get("vac", {}).items()}
    kw["flags"] = {int(k): v for k, v in kw.get("flags", {}).items()}
    kw["read"] = {k: tuple(v) for k, v in kw.get("read", {}).items()}
    return native_harness().run(case["lines"], native=True, **kw)
