"""Reading a scenario file (TOML) into a checked :class:`Scenario` (docs/scenarios.md).

Every key is checked before anything runs; an error names the file, the key path and the
problem on one line (``ScenarioError``), e.g.
``scenarios/coast.toml: truth.orbit.altitude_nmi: must be a number, not 'eighty'``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ScenarioError, load_toml

REPO = Path(__file__).resolve().parents[2]
NMI = 1852.0
FT = 0.3048

SECTIONS = {"scenario", "rope", "truth", "csm", "terrain", "devices", "faults", "dispersions",
            "script", "outputs", "assert"}
DEVICES = {"imu", "engines", "rr", "lr", "radar"}
METRICS = ("alarm_count", "alarms", "burn_time_s", "cdu_error_max_counts", "conic_error_max_m",
           "duration_s", "duty_cycle_max", "duty_cycle_mean", "dv_pipa_mps", "dv_truth_mps",
           "energy_drift_rel", "final_altitude_m", "final_mass_kg", "pipa_error_max_pulses",
           "radar_reads", "restarts")                # docs/scenarios.md, "Metrics"


class _Reader:
    """Typed access to one table, remembering the key path for messages."""

    def __init__(self, data, path: str, file: str):
        if not isinstance(data, dict):
            raise ScenarioError("must be a table", path=file, where=path or None)
        self.data, self.path, self.file = data, path, file
        self.used: set[str] = set()

    def where(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def fail(self, key: str, message: str):
        raise ScenarioError(message, path=self.file, where=self.where(key))

    def has(self, key: str) -> bool:
        return key in self.data

    def get(self, key: str, default=None):
        self.used.add(key)
        return self.data.get(key, default)

    def number(self, key: str, default=None, *, min=None, max=None, required=False) -> float:
        v = self.get(key, None)
        if v is None:
            if required:
                self.fail(key, "is required")
            return default
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.fail(key, f"must be a number, not {v!r}")
        if min is not None and v < min:
            self.fail(key, f"must be at least {min}, not {v}")
        if max is not None and v > max:
            self.fail(key, f"must be at most {max}, not {v}")
        return float(v)

    def integer(self, key: str, default=None, *, min=None) -> int:
        v = self.get(key, None)
        if v is None:
            return default
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(key, f"must be a whole number, not {v!r}")
        if min is not None and v < min:
            self.fail(key, f"must be at least {min}, not {v}")
        return int(v)

    def boolean(self, key: str, default=None) -> bool:
        v = self.get(key, None)
        if v is None:
            return default
        if not isinstance(v, bool):
            self.fail(key, f"must be true or false, not {v!r}")
        return v

    def string(self, key: str, default=None, *, choices=None) -> str:
        v = self.get(key, None)
        if v is None:
            return default
        if not isinstance(v, str):
            self.fail(key, f"must be a string, not {v!r}")
        if choices is not None and v not in choices:
            self.fail(key, f"{v!r} is not one of {', '.join(sorted(choices))}")
        return v

    def vector(self, key: str, n: int = 3, default=None) -> list[float] | None:
        v = self.get(key, None)
        if v is None:
            return default
        if (not isinstance(v, list) or len(v) != n
                or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in v)):
            self.fail(key, f"must be a list of {n} numbers, not {v!r}")
        return [float(x) for x in v]

    def table(self, key: str) -> "_Reader":
        v = self.get(key, {})
        if not isinstance(v, dict):
            self.fail(key, f"must be a table, not {v!r}")
        return _Reader(v, self.where(key), self.file)

    def paths(self, key: str, base: Path) -> list[Path]:
        v = self.get(key, [])
        items = [v] if isinstance(v, str) else v
        if not isinstance(items, list) or not all(isinstance(x, str) for x in items):
            self.fail(key, f"must be a path or a list of paths, not {v!r}")
        out = []
        for x in items:
            p = resolve(x, base)
            if not p.exists():
                self.fail(key, f"no such file: {x}")
            out.append(p)
        return out

    def done(self, allowed=None) -> None:
        """Unknown keys are errors (a typo must not silently do nothing)."""
        allowed = self.used if allowed is None else set(allowed) | self.used
        for k in self.data:
            if k not in allowed:
                self.fail(k, "unknown key")


def resolve(text: str, base: Path) -> Path:
    """A path in a scenario: relative to the scenario's folder, else to the repository."""
    p = Path(text)
    if p.is_absolute():
        return p
    cand = base / p
    return cand if cand.exists() else REPO / p


@dataclass
class Step:
    """One line of the script: when (``at`` seconds, or ``until`` a condition with a timeout),
    then what (keys, a crew input, nothing)."""

    at: float | None = None
    until: dict | None = None
    timeout: float = 600.0
    keys: str | None = None
    press: str | None = None
    release: str | None = None
    fault: str | None = None
    value: object = None
    where: str = ""


@dataclass
class Check:
    metric: str
    min: float | None = None
    max: float | None = None
    equals: object = None
    where: str = ""


@dataclass
class Scenario:
    path: Path
    name: str
    description: str
    duration: float
    seed: int
    rope: Path
    pads: list[Path]
    nouns: Path | None
    truth: dict
    csm: dict | None
    terrain: dict | None
    devices: dict
    faults: dict
    dispersions: dict
    script: list[Step]
    outputs: dict
    checks: list[Check] = field(default_factory=list)
    stop_when: dict | None = None


def load_scenario(path) -> Scenario:
    p = Path(os.fspath(path))
    return parse_scenario(load_toml(p, ScenarioError), p, str(path))


def parse_scenario(data: dict, p: Path, file: str) -> Scenario:
    top = _Reader(data, "", file)
    base = p.parent
    for k in data:
        if k not in SECTIONS:
            top.fail(k, f"unknown section (one of {', '.join(sorted(SECTIONS))})")

    sc = top.table("scenario")
    name = sc.string("name", p.stem)
    description = sc.string("description", "")
    duration = sc.number("duration", required=True, min=0.0, max=30 * 86400.0)
    seed = sc.integer("seed", 0, min=0)
    stop = sc.get("stop_when")
    if stop is not None:
        if not isinstance(stop, dict) or not stop:
            sc.fail("stop_when", "must be a table such as {altitude_below_m = 0.0}")
        _check_condition(sc, "stop_when", stop, extra=("altitude_below_m",))
    sc.done()

    ro = top.table("rope")
    src = ro.get("source")
    if src is None:
        rope = REPO / "programs" / "system" / "main.agc"
    else:
        rope = ro.paths("source", base)[0]
        if rope.suffix != ".agc":
            ro.fail("source", f"must be AGC source (.agc), not {rope.name}")
    pads = ro.paths("pad", base)
    nouns = ro.paths("nouns", base)
    ro.done()

    truth = _truth(top.table("truth"))
    csm = _csm(top.table("csm")) if "csm" in data else None
    terrain = _terrain(top.table("terrain")) if "terrain" in data else None

    dv = top.table("devices")
    devices = {}
    for k in dv.data:
        if k not in DEVICES:
            dv.fail(k, f"unknown device (one of {', '.join(sorted(DEVICES))})")
        t = dv.table(k)
        devices[k] = dict(t.data)
    dv.done()

    fa = top.table("faults")
    faults = {"rr_cdu_flood": fa.number("rr_cdu_flood", None, min=0.0, max=100000.0)}
    fa.done()
    di = top.table("dispersions")
    dispersions = {"imu_errors": di.number("imu_errors", 0.0, min=0.0),
                   "radar_errors": di.boolean("radar_errors", False)}
    di.done()

    script = []
    items = top.get("script", [])
    if not isinstance(items, list):
        top.fail("script", "must be an array of tables ([[script]])")
    for i, item in enumerate(items):
        script.append(_step(_Reader(item, f"script[{i}]", file)))

    ou = top.table("outputs")
    outputs = {"every": ou.number("every", 1.0, min=0.0),
               "plots": ou.boolean("plots", True),
               "erasable": ou.get("erasable", [])}
    if not isinstance(outputs["erasable"], list) or not all(
            isinstance(x, str) for x in outputs["erasable"]):
        ou.fail("erasable", "must be a list of symbol names")
    ou.done()

    checks = []
    items = top.get("assert", [])
    if not isinstance(items, list):
        top.fail("assert", "must be an array of tables ([[assert]])")
    for i, item in enumerate(items):
        r = _Reader(item, f"assert[{i}]", file)
        c = Check(r.string("metric") or r.fail("metric", "is required"),
                  r.number("min"), r.number("max"), r.get("equals"), r.where("metric"))
        if c.metric not in METRICS:
            r.fail("metric", f"unknown metric {c.metric!r} (one of {', '.join(METRICS)})")
        if c.min is None and c.max is None and c.equals is None:
            r.fail("metric", "needs min, max or equals")
        r.done()
        checks.append(c)

    return Scenario(p, name, description, duration, seed, rope, pads,
                    nouns[0] if nouns else None, truth, csm, terrain, devices, faults,
                    dispersions, script, outputs, checks, stop)


def _truth(r: _Reader) -> dict:
    out: dict = {}
    orbit = r.table("orbit")
    if r.has("r") or r.has("v"):
        out["r"] = r.vector("r") or r.fail("r", "is required with v")
        out["v"] = r.vector("v") or r.fail("v", "is required with r")
    else:
        out["orbit"] = {
            "altitude": orbit.number("altitude_nmi", 80.0, min=1.0, max=1e5) * NMI,
            "perilune": None, "apolune": None,
            "inclination": math.radians(orbit.number("inclination_deg", 0.0, min=-180, max=180)),
        }
        if orbit.has("perilune_ft") or orbit.has("apolune_nmi"):
            out["orbit"]["perilune"] = orbit.number("perilune_ft", required=True, min=0) * FT
            out["orbit"]["apolune"] = orbit.number("apolune_nmi", required=True, min=0) * NMI
            if out["orbit"]["apolune"] < out["orbit"]["perilune"]:
                orbit.fail("apolune_nmi", "must not be below the perilune")
        orbit.done()
    out["harmonics"] = r.boolean("harmonics", True)
    out["mass"] = r.number("mass_kg", 15000.0, min=1.0)
    out["sm"] = r.string("sm", "inertial", choices={"inertial", "lvlh"})
    out["gimbals"] = [math.radians(x) for x in r.vector("gimbals_deg", 3, [0.0, 0.0, 0.0])]
    if abs(out["gimbals"][2]) >= math.radians(90):
        r.fail("gimbals_deg", "the middle gimbal must be inside ±90° (gimbal lock)")
    out["rates"] = [math.radians(x) for x in r.vector("rates_deg_s", 3, [0.0, 0.0, 0.0])]
    out["coast_step"] = r.number("coast_step_s", 1.0, min=0.001, max=10.0)
    out["burn_step"] = r.number("burn_step_s", 0.02, min=0.001, max=1.0)
    r.done()
    return out


def _csm(r: _Reader) -> dict:
    out = {"altitude": r.number("altitude_nmi", 80.0, min=1.0) * NMI,
           "phase": math.radians(r.number("phase_deg", 0.0)),
           "inclination": math.radians(r.number("inclination_deg", 0.0, min=-180, max=180))}
    r.done()
    return out


def _terrain(r: _Reader) -> dict:
    kind = r.string("kind", "flat", choices={"flat", "slope", "profile"})
    out = {"kind": kind, "height": r.number("height_m", 0.0)}
    if kind != "flat":
        out["lat0"] = math.radians(r.number("lat0_deg", 0.0, min=-90, max=90))
        out["lon0"] = math.radians(r.number("lon0_deg", 0.0, min=-180, max=360))
        out["azimuth"] = math.radians(r.number("azimuth_deg", 90.0))
    if kind == "slope":
        out["gradient"] = r.number("gradient", 0.0, min=-1.0, max=1.0)
    if kind == "profile":
        d = r.get("distances_m")
        h = r.get("heights_m")
        if not isinstance(d, list) or not isinstance(h, list) or len(d) != len(h) or len(d) < 2:
            r.fail("distances_m", "distances_m and heights_m must be lists of the same length (2 or more)")
        if any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in d + h):
            r.fail("distances_m", "distances_m and heights_m must hold numbers")
        if any(b <= a for a, b in zip(d, d[1:])):
            r.fail("distances_m", "must be strictly increasing")
        out["distances"], out["heights"] = [float(x) for x in d], [float(x) for x in h]
    r.done()
    return out


CONDITIONS = {"prog", "display", "flashing", "alarm", "engine"}


def _check_condition(r: "_Reader", key: str, cond: dict, extra=()) -> None:
    """Each condition's value of the right kind (docs/scenarios.md)."""
    import re

    allowed = CONDITIONS | set(extra)
    for k, v in cond.items():
        where = f"{key}.{k}"
        if k not in allowed:
            r.fail(where, f"unknown condition (one of {', '.join(sorted(allowed))})")
        ok = {"prog": lambda: re.fullmatch(r"\d{1,2}", str(v)) is not None,
              "display": lambda: isinstance(v, str) and re.fullmatch(r"V\d\d(N\d\d)?", v.upper()),
              "flashing": lambda: isinstance(v, bool),
              "alarm": lambda: isinstance(v, str) and re.fullmatch(r"[0-7]{1,5}", v),
              "engine": lambda: isinstance(v, str) and v.lower() in ("on", "off"),
              "altitude_below_m": lambda: isinstance(v, (int, float)) and not isinstance(v, bool),
              }[k]()
        if not ok:
            want = {"prog": "a program number such as \"63\"",
                    "display": "a verb and noun such as \"V06N62\"",
                    "flashing": "true or false", "alarm": "an octal code such as \"1202\"",
                    "engine": "\"on\" or \"off\"", "altitude_below_m": "a number"}[k]
            r.fail(where, f"must be {want}, not {v!r}")


def _step(r: _Reader) -> Step:
    s = Step(where=r.path)
    s.at = r.number("at", None, min=0.0)
    u = r.get("until")
    if u is not None:
        if not isinstance(u, dict) or not u:
            r.fail("until", "must be a table such as {prog = \"00\"} or {display = \"V06N62\", flashing = true}")
        _check_condition(r, "until", u, extra=("altitude_below_m",))
        s.until = dict(u)
    if (s.at is None) == (s.until is None):
        r.fail("at", "each script step needs exactly one of at (seconds) or until (a condition)")
    s.timeout = r.number("timeout", 600.0, min=0.0)
    s.keys = r.string("keys")
    s.press = r.string("press")
    s.release = r.string("release")
    s.fault = r.string("fault", choices=set(FAULTS))
    if s.fault is not None:
        kind = FAULTS[s.fault]
        s.value = (r.number("value", required=True, min=0.0) if kind is float
                   else r.boolean("value", True))
    r.done()
    return s


# faults a script can set at a time: name -> the kind of its value
FAULTS = {"rr_cdu_flood": float, "rr_cdu_fail": bool, "rr_power_off": bool,
          "lr_power_off": bool}
