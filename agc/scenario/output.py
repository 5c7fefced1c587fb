"""What a scenario run leaves behind: telemetry (.npz and CSV), the DSKY transcript, the
events, plots (PNG), a summary, and a digest that is the same for the same file and seed."""

from __future__ import annotations

import csv
import hashlib
import json
from pathlib import Path

import numpy as np

from .runner import Run

COLUMNS = {  # sample array -> CSV column names (vectors get one column a component)
    "r": ("x_m", "y_m", "z_m"), "v": ("vx_mps", "vy_mps", "vz_mps"),
    "q": ("q0", "q1", "q2", "q3"), "w": ("wx_rps", "wy_rps", "wz_rps"),
    "gimbals": ("oga_rad", "iga_rad", "mga_rad"), "cdu": ("cdux", "cduy", "cduz"),
    "cdu_error": ("cdux_err", "cduy_err", "cduz_err"), "cdu_rr": ("cdut", "cdus"),
    "pipa": ("pipax", "pipay", "pipaz"), "dv_sm": ("dvx_sm_mps", "dvy_sm_mps", "dvz_sm_mps"),
    "channels": ("ch11", "ch12", "ch13", "ch14", "ch30", "ch33"),
}


def digest(run: Run) -> str:
    """SHA-256 (first 16 hex digits) of everything the run computed, in a fixed order."""
    h = hashlib.sha256()
    for k in sorted(run.samples):
        a = np.ascontiguousarray(run.samples[k])
        h.update(k.encode())
        h.update(str(a.dtype.str).encode() + str(a.shape).encode())
        h.update(a.tobytes())
    for t, line in run.transcript:
        h.update(f"{t!r} {line}\n".encode())
    for t, kind, det in run.events:
        h.update(f"{t!r} {kind} {det}\n".encode())
    for r in run.radar_reads:
        h.update(repr(sorted((k, v) for k, v in r.items() if k != "truth")).encode())
    h.update(json.dumps(run.metrics, sort_keys=True, default=str).encode())
    return h.hexdigest()[:16]


def summary(run: Run, dig: str) -> str:
    sc = run.scenario
    lines = [f"scenario {sc.name}: {sc.description}".rstrip(": "),
             f"file {sc.path}, seed {run.seed}, {run.metrics['duration_s']:.1f} s of mission time "
             f"in {run.wall:.2f} s wall"
             + (f" ({run.metrics['duration_s'] / run.wall:.0f}x real time)" if run.wall > 0 else "")]
    if run.failure:
        lines.append(f"SCRIPT FAILED: {run.failure}")
    lines.append("metrics:")
    for k in sorted(run.metrics):
        v = run.metrics[k]
        lines.append(f"  {k:<24} {v:.6g}" if isinstance(v, float) else f"  {k:<24} {v}")
    if run.results:
        lines.append("assertions:")
        for c, v, ok in run.results:
            want = " ".join(f"{n} {x}" for n, x in (("min", c.min), ("max", c.max),
                                                   ("equals", c.equals)) if x is not None)
            lines.append(f"  {'pass' if ok else 'FAIL'}  {c.metric} = {v} ({want})")
    lines.append(f"result: {'ok' if run.ok else 'FAILED'}")
    lines.append(f"digest: {dig}")
    return "\n".join(lines) + "\n"


def write_outputs(run: Run, out: Path, *, plots: bool = True) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    written = []
    npz = out / "telemetry.npz"
    np.savez(npz, **run.samples)
    written.append(npz)
    csvp = out / "telemetry.csv"
    with open(csvp, "w", newline="") as f:
        w = csv.writer(f)
        names, cols = [], []
        for k in run.samples:
            a = run.samples[k]
            if a.ndim == 1:
                names.append(k)
                cols.append(a)
            else:
                sub = COLUMNS.get(k, tuple(f"{k}{i}" for i in range(a.shape[1])))
                names.extend(sub)
                cols.extend(a[:, i] for i in range(a.shape[1]))
        w.writerow(names)
        for row in zip(*cols):
            w.writerow([repr(float(x)) if isinstance(x, (float, np.floating)) else int(x)
                        for x in row])
    written.append(csvp)
    tp = out / "dsky.txt"
    tp.write_text("".join(f"{t:10.2f}  {line}\n" for t, line in run.transcript))
    written.append(tp)
    ep = out / "events.csv"
    with open(ep, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t_s", "kind", "detail"])
        for e in run.events:
            w.writerow([f"{e[0]:.6f}", e[1], e[2]])
    written.append(ep)
    if run.radar_reads:
        rp = out / "radar.csv"
        with open(rp, "w", newline="") as f:
            w = csv.writer(f)
            keys = ("select", "word", "start_mct", "done_mct", "truth_mct")
            w.writerow(keys)
            for r in run.radar_reads:
                w.writerow([r[k] for k in keys])
        written.append(rp)
    dig = digest(run)
    sp = out / "summary.txt"
    sp.write_text(summary(run, dig))
    written.append(sp)
    (out / "metrics.json").write_text(json.dumps(
        {"metrics": run.metrics, "digest": dig, "seed": run.seed, "ok": run.ok},
        indent=1, sort_keys=True, default=str))
    written.append(out / "metrics.json")
    if plots:
        written.extend(plot(run, out))
    return written


def plot(run: Run, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.samples
    t = s["t"]
    files = []
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax[0].plot(t, s["altitude"] / 1000.0)
    ax[0].set_ylabel("altitude (km)")
    ax[1].plot(t, np.degrees(s["gimbals"]))
    ax[1].legend(["outer (CDUX)", "inner (CDUY)", "middle (CDUZ)"], fontsize=7)
    ax[1].set_ylabel("gimbal angle (deg)")
    ax[2].plot(t, s["cdu_error"])
    ax[2].set_ylabel("CDU - truth (counts)")
    ax[2].set_xlabel("mission time (s)")
    fig.suptitle(run.scenario.name)
    fig.tight_layout()
    p = out / "attitude.png"
    fig.savefig(p, dpi=90)
    plt.close(fig)
    files.append(p)
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax[0].plot(t, s["pipa"] * 0.01)
    ax[0].plot(t, s["dv_sm"], "k:", linewidth=0.8)
    ax[0].set_ylabel("PIPA counts x 1 cm/s (m/s)\n(dotted: truth)")
    ax[1].plot(t, s["thrust"] / 1000.0)
    ax[1].set_ylabel("thrust (kN)")
    ax[2].plot(t, 100 * s["duty"])
    ax[2].set_ylabel("duty cycle (%)")
    ax[2].set_xlabel("mission time (s)")
    fig.tight_layout()
    p = out / "engine_pipa_duty.png"
    fig.savefig(p, dpi=90)
    plt.close(fig)
    files.append(p)
    return files
