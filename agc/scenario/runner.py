"""Running a scenario: build the LGC, the plant and the devices, play the script, sample the
telemetry, compute the metrics and check the assertions (docs/scenarios.md)."""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field

import numpy as np

from .. import layout as Lay
from ..devices.dsky import Dsky
from ..devices.engine import Engines
from ..devices.imu import CDU_INTERVAL, Imu, count_diff, body_from_gimbals, counts, gimbal_angles
from ..errors import AgcError, ScenarioError
from ..plant.csm import CSM
from ..plant.lm import LMPlant, LMState, quat_from_dcm
from ..plant.moon import MOON, Moon
from ..plant.orbit import kepler_propagate
from ..plant.terrain import Terrain
from ..world import World
from .spec import Scenario

SAMPLE_FIELDS = ("t", "mct", "r", "v", "mass", "thrust", "q", "w", "altitude", "gimbals", "cdu",
                 "cdu_error", "cdu_rr", "pipa", "dv_sm", "engine_on", "thrust_cmd", "duty",
                 "idle_mct", "channels")


def signed(word: int) -> int:
    """A ones'-complement counter word as a signed number."""
    word &= 0o77777
    return -(word ^ 0o77777) if word & 0o40000 else word


def cdu_diff(a: int, b: int) -> int:
    """a - b between two CDU angles (two's complement counts), the short way round."""
    return count_diff(a - b)


@dataclass
class Run:
    """What a scenario run produced."""

    scenario: Scenario
    seed: int
    samples: dict = field(default_factory=dict)          # name -> np.ndarray
    transcript: list = field(default_factory=list)       # (t, DSKY line)
    events: list = field(default_factory=list)           # (t, kind, detail)
    metrics: dict = field(default_factory=dict)
    results: list = field(default_factory=list)          # (Check, value, ok)
    radar_reads: list = field(default_factory=list)
    wall: float = 0.0
    ok: bool = True
    failure: str | None = None


# -- building ------------------------------------------------------------------------------------

def initial_orbit(truth: dict, moon: Moon):
    if "r" in truth:
        return np.array(truth["r"]), np.array(truth["v"])
    o = truth["orbit"]
    if o["perilune"] is not None:
        rp, ra = moon.radius + o["perilune"], moon.radius + o["apolune"]
    else:
        rp = ra = moon.radius + o["altitude"]
    a = 0.5 * (rp + ra)
    vp = math.sqrt(moon.mu * (2.0 / rp - 1.0 / a))
    inc = o["inclination"]
    return np.array([rp, 0.0, 0.0]), vp * np.array([0.0, math.cos(inc), math.sin(inc)])


def lvlh(r, v) -> np.ndarray:
    """Inertial -> local-vertical DCM: X up, Z downrange, Y = Z x X (right-handed)."""
    x = r / np.linalg.norm(r)
    z = v - (v @ x) * x
    z /= np.linalg.norm(z)
    y = np.cross(z, x)
    return np.array([x, y, z])


def build(sc: Scenario, seed: int):
    """The LGC, the world and the DSKY of a scenario, ready to run at MCT 0."""
    from ..system import LGC

    try:
        lgc = LGC.system(str(sc.rope))
    except AgcError:
        raise
    except ValueError as e:
        raise ScenarioError(f"rope: {e}", path=str(sc.path)) from None
    for pad in sc.pads:
        lgc.load_pad(pad)
    rng = np.random.default_rng(seed)
    t = sc.truth
    moon = MOON
    plant = LMPlant(moon=moon, harmonics=t["harmonics"])
    r0, v0 = initial_orbit(t, moon)
    csi = np.eye(3) if t["sm"] == "inertial" else lvlh(r0, v0)
    cbi = body_from_gimbals(*t["gimbals"]) @ csi
    state = LMState(mct=lgc.mct, r=r0, v=v0, q=quat_from_dcm(cbi), w=np.array(t["rates"]),
                    mass=t["mass"], thrust=0.0)
    m = lgc.machine
    opts = sc.devices
    imu_opts = dict(opts.get("imu", {}))
    scale = sc.dispersions["imu_errors"] or imu_opts.pop("errors", 0.0)
    devices = {"imu": _make(Imu, m, imu_opts, "devices.imu", sc, rng=rng, csi=csi,
                            errors=float(scale))}
    devices["engines"] = _make(Engines, m, opts.get("engines", {}), "devices.engines", sc)
    if "rr" in opts or "lr" in opts or sc.faults["rr_cdu_flood"]:
        from ..devices.lr import LandingRadar
        from ..devices.radar import RadarInterface
        from ..devices.rr import RendezvousRadar

        rrng = rng if sc.dispersions["radar_errors"] else None
        rr_opts = dict(opts.get("rr", {}))
        if rr_opts.pop("designate", False):
            # the crew points the antenna at the target before the program takes over
            if sc.csm is None:
                raise ScenarioError("designate needs a [csm] target", path=str(sc.path),
                                    where="devices.rr.designate")
            from ..devices.rr import gimbal_angles as rr_gimbals

            c = sc.csm
            target = CSM.circular(altitude_m=c["altitude"], moon=moon,
                                  inclination_rad=c["inclination"], phase_rad=c["phase"],
                                  mct0=lgc.mct).state(lgc.mct)[0]
            los = cbi @ (target - r0)
            rr_opts["trunnion"], rr_opts["shaft"] = rr_gimbals(los / np.linalg.norm(los))
        if sc.faults["rr_cdu_flood"]:
            rr_opts["cdu_flood"] = sc.faults["rr_cdu_flood"]
        rr = _make(RendezvousRadar, m, rr_opts, "devices.rr", sc, rng=rrng) \
            if ("rr" in opts or sc.faults["rr_cdu_flood"]) else None
        lr = _make(LandingRadar, m, opts.get("lr", {}), "devices.lr", sc, rng=rrng) \
            if "lr" in opts else None
        if rr is not None:
            devices["rr"] = rr
        if lr is not None:
            devices["lr"] = lr
        devices["radar"] = _make(RadarInterface, m, opts.get("radar", {}), "devices.radar", sc,
                                 rr=rr, lr=lr)
    csm = None
    if sc.csm is not None:
        c = sc.csm
        csm = CSM.circular(altitude_m=c["altitude"], moon=moon, inclination_rad=c["inclination"],
                           phase_rad=c["phase"], mct0=lgc.mct)
    terrain = None
    if sc.terrain is not None:
        tr = sc.terrain
        if tr["kind"] == "flat":
            terrain = Terrain.flat(tr["height"], moon=moon)
        elif tr["kind"] == "slope":
            terrain = Terrain.slope(tr["lat0"], tr["lon0"], tr["azimuth"], tr["height"],
                                    tr["gradient"], moon=moon)
        else:
            terrain = Terrain.profile(tr["lat0"], tr["lon0"], tr["azimuth"], tr["distances"],
                                      tr["heights"], moon=moon)
    world = World(lgc, state, plant, csm=csm, terrain=terrain, devices=devices,
                  coast_step=max(1, round(t["coast_step"] * Lay.MCT_PER_SECOND)),
                  burn_step=max(1, round(t["burn_step"] * Lay.MCT_PER_SECOND)))
    return lgc, world, Dsky(lgc)


def _make(cls, machine, options: dict, where: str, sc: Scenario, **kw):
    try:
        return cls(machine, **{**options, **kw})
    except TypeError as e:
        msg = str(e).split(") ", 1)[-1] if ") " in str(e) else str(e)
        raise ScenarioError(f"bad option: {msg}", path=str(sc.path), where=where) from None
    except ValueError as e:
        raise ScenarioError(str(e), path=str(sc.path), where=where) from None


# -- running --------------------------------------------------------------------------------------

class Sampler:
    """Telemetry at a fixed interval of mission time, taken at the end of world steps."""

    def __init__(self, world: World, every: float, erasable: list[str], lgc, dsky: Dsky):
        self.world, self.lgc, self.dsky = world, lgc, dsky
        self.every = max(1, round(every * Lay.MCT_PER_SECOND)) if every > 0 else 1
        # a whole number of world steps where it can be, so samples fall on step ends
        for step in (world.coast_step, world.burn_step):
            if self.every >= step:
                self.every = round(self.every / step) * step
                break
        self.next = world.machine.mct + self.every
        self.rows: dict[str, list] = {k: [] for k in SAMPLE_FIELDS}
        self.erasable = erasable
        self.eras_rows: dict[str, list] = {k: [] for k in erasable}
        self.dv_sm = np.zeros(3)
        self.transcript: list = []
        self.events: list = []
        self._fail = [0, 0, 0]
        self._duty_at = (world.machine.mct, self._idle())
        self._last_display = None

    def _idle(self) -> int:
        os_ = self.lgc.os
        return os_.executive.idle_total() if os_ is not None else 0

    def step(self, world: World) -> None:
        # called after the plant advanced, before the devices were told: the CDU counters now
        # hold the pulses of the previous truth, the state is the new truth (docs/scenarios.md)
        # The PIPA pulses of a step are queued when the step ends, so the counts lag the truth
        # by one step (<= 20 ms in a burn): dv_sm is the sensed velocity through the previous
        # step, what the counts stand for (docs/scenarios.md).
        m = world.machine
        if m.mct >= self.next:
            while self.next <= m.mct:          # on a fixed grid of sample times
                self.next += self.every
            self.sample(world)
        if world.last.dv is not None and world.imu is not None:
            self.dv_sm += world.imu.csi @ world.last.dv

    def sample(self, world: World) -> None:
        m, s = world.machine, world.state
        row = self.rows
        row["t"].append(m.mct * Lay.MCT_SECONDS)
        row["mct"].append(m.mct)
        row["r"].append(s.r)
        row["v"].append(s.v)
        row["mass"].append(s.mass)
        row["thrust"].append(s.thrust)
        row["q"].append(s.q)
        row["w"].append(s.w)
        tr = world.last
        if world.terrain is not None:
            row["altitude"].append(world.terrain.altitude(tr.csel @ s.r))
        else:
            row["altitude"].append(float(np.linalg.norm(s.r)) - world.plant.moon.radius)
        imu = world.imu
        g = imu.gimbals(s.cbi)
        row["gimbals"].append(g)
        cdu = [int(m.mem[c]) for c in (Lay.CDUX, Lay.CDUY, Lay.CDUZ)]
        row["cdu"].append(cdu)
        row["cdu_error"].append([cdu_diff(cdu[i], counts(g[i])) for i in range(3)])
        row["cdu_rr"].append([int(m.mem[Lay.CDUT]), int(m.mem[Lay.CDUS])])
        row["pipa"].append([signed(int(m.mem[c])) for c in (Lay.PIPAX, Lay.PIPAY, Lay.PIPAZ)])
        row["dv_sm"].append(self.dv_sm.copy())
        eng = world.engines
        row["engine_on"].append(bool(eng.burning()) if eng else False)
        row["thrust_cmd"].append(eng.thrust_cmd if eng else 0.0)
        mct0, idle0 = self._duty_at
        idle = self._idle()
        span = m.mct - mct0
        row["duty"].append(1.0 - (idle - idle0) / span if span > 0 and self.lgc.os else 0.0)
        row["idle_mct"].append(idle)
        self._duty_at = (m.mct, idle)
        row["channels"].append([int(m.chan[c]) for c in (0o11, 0o12, 0o13, 0o14, 0o30, 0o33)])
        for name in self.erasable:
            self.eras_rows[name].append(self.lgc.read(name))
        self.poll_dsky()
        self.poll_alarms()

    def poll_dsky(self) -> None:
        d = self.dsky.display()
        text = d.text()
        if text != self._last_display:
            self._last_display = text
            self.transcript.append((self.lgc.seconds, text))

    def poll_alarms(self) -> None:
        if "FAILREG" not in self.lgc.symbols:
            return
        base = self.lgc.symbols["FAILREG"]
        now = [int(self.world.machine.mem[base + i]) for i in range(3)]
        for i in range(3):
            if now[i] != self._fail[i] and now[i]:
                self.events.append((self.lgc.seconds, "alarm", f"{now[i]:05o}"))
        self._fail = now

    def arrays(self) -> dict:
        out = {k: np.array(v) for k, v in self.rows.items()}
        for k, v in self.eras_rows.items():
            out["erasable_" + k] = np.array(v)
        return out


def _condition(cond: dict, lgc, world: World, dsky: Dsky, sampler: Sampler) -> bool:
    d = dsky.display()
    ok = True
    if "prog" in cond:
        ok &= d.prog == str(cond["prog"]).zfill(2)
    if "display" in cond:
        text = str(cond["display"]).upper()
        ok &= f"V{d.verb}N{d.noun}" == text or (d.verb == text[1:3] and "N" not in text)
    if "flashing" in cond:
        ok &= ("VERB/NOUN FLASH" in d.flashing) == bool(cond["flashing"])
    if "alarm" in cond:
        sampler.poll_alarms()
        want = str(cond["alarm"])
        ok &= any(kind == "alarm" and int(det, 8) == int(want, 8)
                  for _, kind, det in sampler.events)
    if "altitude_below_m" in cond:
        s = world.state
        alt = (world.terrain.altitude(world.last.csel @ s.r) if world.terrain is not None
               else float(np.linalg.norm(s.r)) - world.plant.moon.radius)
        ok &= alt < float(cond["altitude_below_m"])
    if "engine" in cond:
        eng = world.engines
        ok &= bool(eng and eng.burning()) == (str(cond["engine"]).lower() in ("on", "true", "1"))
    return bool(ok)


def run_scenario(sc: Scenario, *, seed: int | None = None, progress=None) -> Run:
    import time

    seed = sc.seed if seed is None else seed
    lgc, world, dsky = build(sc, seed)
    run = Run(sc, seed)
    sampler = Sampler(world, sc.outputs["every"], sc.outputs["erasable"], lgc, dsky)
    for name in sc.outputs["erasable"]:
        if name not in lgc.symbols:
            raise ScenarioError(f"no such symbol in the rope: {name}", path=str(sc.path),
                                where="outputs.erasable")
    world.on_advance = sampler.step
    sampler.sample(world)
    end = round(sc.duration * Lay.MCT_PER_SECOND)
    t0 = time.perf_counter()

    def advance(until: int) -> None:
        while world.machine.mct < until:
            world.step(until)
            if progress is not None:
                progress(world.machine.mct / end if end else 1.0)
            if sc.stop_when and _condition(sc.stop_when, lgc, world, dsky, sampler):
                sampler.events.append((lgc.seconds, "stop", str(sc.stop_when)))
                raise _Stopped()

    try:
        for st in sc.script:
            if st.at is not None:
                advance(min(end, round(st.at * Lay.MCT_PER_SECOND)))
            else:
                limit = world.machine.mct + round(st.timeout * Lay.MCT_PER_SECOND)
                while not _condition(st.until, lgc, world, dsky, sampler):
                    if world.machine.mct >= min(limit, end):
                        raise _StepFailed(f"{st.where}: {st.until} not reached within "
                                          f"{st.timeout:g} s")
                    advance(min(limit, end, world.machine.mct + world.coast_step))
            if world.machine.mct >= end and st.at is not None and st.at * Lay.MCT_PER_SECOND > end:
                break
            _act(st, sc, world, dsky, sampler)
        advance(end)
    except _StepFailed as e:
        run.ok, run.failure = False, str(e)
    except _Stopped:
        pass
    run.wall = time.perf_counter() - t0
    if sampler.rows["mct"][-1] != world.machine.mct:
        sampler.sample(world)
    run.samples = sampler.arrays()
    run.transcript = sampler.transcript
    run.events = sampler.events + [(mct * Lay.MCT_SECONDS, "channel", f"{ch:02o}={v:05o}")
                                   for mct, ch, v in world.channel_log]
    run.events.sort(key=lambda e: e[0])
    if "radar" in world.devices:
        run.radar_reads = list(world.devices["radar"].log)
    run.metrics = metrics(run, world)
    for c in sc.checks:
        if c.metric not in run.metrics:
            raise ScenarioError(f"unknown metric {c.metric!r} ({', '.join(sorted(run.metrics))})",
                                path=str(sc.path), where=c.where)
        v = run.metrics[c.metric]
        ok = True
        if c.min is not None:
            ok &= v >= c.min
        if c.max is not None:
            ok &= v <= c.max
        if c.equals is not None:
            ok &= v == c.equals
        run.results.append((c, v, bool(ok)))
        run.ok &= bool(ok)
    run.world = world
    return run


class _StepFailed(Exception):
    pass


class _Stopped(Exception):
    """The scenario's stop_when condition came true: the run ends there (not a failure)."""


def _act(st, sc: Scenario, world: World, dsky: Dsky, sampler: Sampler) -> None:
    gap = round(0.3 * Lay.MCT_PER_SECOND)
    if st.keys:
        from ..devices.dsky import DskyError

        for ch in st.keys.replace(" ", ""):
            try:
                dsky.press(ch)
            except DskyError as e:
                raise ScenarioError(str(e), path=str(sc.path), where=f"{st.where}.keys") from None
            target = world.machine.mct + gap
            while world.machine.mct < target:
                world.step(target)
            sampler.poll_dsky()
            if ch.upper() == "P" or ch.upper() == "PRO":
                dsky.release_pro()
    if st.fault:
        _fault(st, sc, world, sampler)
    for name, on in ((st.press, True), (st.release, False)):
        if name:
            eng = world.engines
            try:
                eng.press(name, on)
            except ValueError as e:
                raise ScenarioError(str(e), path=str(sc.path), where=st.where) from None
            sampler.events.append((world.machine.mct * Lay.MCT_SECONDS, "input",
                                   f"{name}={'on' if on else 'off'}"))


def _fault(st, sc: Scenario, world: World, sampler: Sampler) -> None:
    radar = "lr" if st.fault.startswith("lr") else "rr"
    dev = world.devices.get(radar)
    if dev is None:
        raise ScenarioError(f"fault {st.fault} needs the {radar.upper()} ([devices.{radar}])",
                            path=str(sc.path), where=f"{st.where}.fault")
    if st.fault == "rr_cdu_flood":
        dev.set_flood(st.value)
    elif st.fault == "rr_cdu_fail":
        dev.set_cdu_fail(st.value)
    else:
        dev.set_power(not st.value)
    sampler.events.append((world.machine.mct * Lay.MCT_SECONDS, "fault", f"{st.fault}={st.value}"))


# -- metrics --------------------------------------------------------------------------------------

def metrics(run: Run, world: World) -> dict:
    s = run.samples
    out: dict = {}
    out["duration_s"] = float(s["t"][-1])
    # after the CDUs' count-up from zero at power-up (at the fast rate, one count every
    # CDU_INTERVAL + 1 MCT plus the wait for an instruction boundary)
    up = np.abs(s["cdu_error"][0]).max() * (CDU_INTERVAL + 3) * Lay.MCT_SECONDS
    err = s["cdu_error"][s["t"] - s["t"][0] > up]
    out["cdu_error_max_counts"] = int(np.abs(err).max()) if len(err) else 0
    weight = world.imu.weight
    out["pipa_error_max_pulses"] = float(np.abs(s["pipa"] - s["dv_sm"] / weight).max())
    out["dv_truth_mps"] = float(np.linalg.norm(s["dv_sm"][-1]))
    out["dv_pipa_mps"] = float(np.linalg.norm(s["pipa"][-1]) * weight)
    r0, v0 = s["r"][0], s["v"][0]
    mu = world.plant.moon.mu
    err = [np.linalg.norm(kepler_propagate(r0, v0, t - s["t"][0], mu)[0] - r)
           for t, r in zip(s["t"], s["r"])]
    out["conic_error_max_m"] = float(max(err))
    e = 0.5 * np.einsum("ij,ij->i", s["v"], s["v"]) - mu / np.linalg.norm(s["r"], axis=1)
    out["energy_drift_rel"] = float(np.abs((e - e[0]) / e[0]).max())
    # from the second sample (after power-up and the fresh start) to the last
    duty = s["duty"][2:] if len(s["duty"]) > 2 else s["duty"][1:]
    span = int(s["mct"][-1] - s["mct"][1]) if len(s["mct"]) > 1 else 0
    out["duty_cycle_mean"] = (1.0 - float(s["idle_mct"][-1] - s["idle_mct"][1]) / span
                              if span > 0 and world.lgc.os is not None else 0.0)
    out["duty_cycle_max"] = float(np.max(duty)) if len(duty) else 0.0
    out["final_altitude_m"] = float(s["altitude"][-1])
    out["final_mass_kg"] = float(s["mass"][-1])
    out["alarms"] = sorted({d for _, k, d in run.events if k == "alarm"})
    out["alarm_count"] = len(out["alarms"])
    out["restarts"] = int(world.machine.st[Lay.S_GOJAMS])
    out["burn_time_s"] = float(np.sum(s["engine_on"][:-1] * np.diff(s["t"]))) if len(s["t"]) > 1 else 0.0
    out["radar_reads"] = len(run.radar_reads)
    return out


def progress_bar(stream=sys.stderr, width: int = 40):
    """A text progress bar for the CLI (updates at most every 1 %)."""
    state = {"last": -1}

    def show(frac: float) -> None:
        pct = int(min(1.0, max(0.0, frac)) * 100)
        if pct != state["last"]:
            state["last"] = pct
            n = pct * width // 100
            stream.write(f"\r[{'#' * n}{'.' * (width - n)}] {pct:3d}%")
            if pct == 100:
                stream.write("\n")
            stream.flush()
    return show
