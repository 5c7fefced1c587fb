"""Issue 6, done-when 1: the LM coasting an hour in lunar orbit.  The CDU counters match the
truth gimbal angles within one count, the PIPA counts integrate the sensed velocity within a
pulse, and the truth orbit matches the conic within the integrator's stated error
(docs/plant.md: RK4 at 1 s steps, 2.5e-7 m after an orbit)."""

import math
from pathlib import Path

import numpy as np
import pytest

from agc.scenario import digest, load_scenario, run_scenario

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def coast():
    return run_scenario(load_scenario(ROOT / "scenarios" / "coast_1h.toml"))


def _gimbals(c):
    """(outer, inner, middle) of a stable-member-to-body DCM, worked by hand from
    body = Rx(o) Rz(m) Ry(i) (R-446 1.2.2): row 0 = (cos m cos i, sin m, -cos m sin i),
    column 1 = (sin m, cos o cos m, -sin o cos m)."""
    m = math.asin(c[0, 1])
    i = math.atan2(-c[0, 2], c[0, 0])
    o = math.atan2(-c[2, 1], c[1, 1])
    return o, i, m


def _dcm(q):
    w, x, y, z = q                      # scalar first, inertial -> body
    return np.array([[w*w + x*x - y*y - z*z, 2*(x*y + w*z), 2*(x*z - w*y)],
                     [2*(x*y - w*z), w*w - x*x + y*y - z*z, 2*(y*z + w*x)],
                     [2*(x*z + w*y), 2*(y*z - w*x), w*w - x*x - y*y + z*z]])


def test_an_hour_of_mission_time_passes_its_assertions(coast):
    assert coast.ok, coast.results
    assert coast.metrics["duration_s"] == pytest.approx(3600.0, abs=1e-3)
    assert [ok for _, _, ok in coast.results] == [True] * 4


def test_cdus_match_gimbals_computed_by_hand(coast):
    s = coast.samples
    r0, v0 = s["r"][0], s["v"][0]
    x = r0 / np.linalg.norm(r0)                      # the SM: local vertical at t = 0
    z = v0 - (v0 @ x) * x
    z /= np.linalg.norm(z)
    csi = np.array([x, np.cross(z, x), z])
    moved = 0
    for k in range(1, len(s["t"])):
        cbs = _dcm(s["q"][k]) @ csi.T
        for cdu, angle in zip(s["cdu"][k], _gimbals(cbs)):
            want = round(angle / (2 * math.pi / 32768)) % 32768
            assert abs((int(cdu) - want + 16384) % 32768 - 16384) <= 1
        moved = max(moved, abs(int(s["cdu"][k][1]) - int(s["cdu"][1][1])))
    assert moved > 10000                             # the inner gimbal went a long way round


def test_pipas_count_free_fall_as_nothing(coast):
    s = coast.samples
    assert np.all(s["pipa"] == 0) and np.all(s["dv_sm"] == 0)


def test_truth_orbit_is_the_conic(coast):
    assert coast.metrics["conic_error_max_m"] < 1e-5
    assert coast.metrics["energy_drift_rel"] < 1e-12
    # 80 n.mi. circular: r stays 1,886,250 m (AN-1.3 R_m + 148,160 m)
    assert np.allclose(np.linalg.norm(coast.samples["r"], axis=1), 1738090.0 + 148160.0,
                       atol=1e-3)


def test_the_same_file_and_seed_give_the_same_digest(tmp_path):
    text = (ROOT / "scenarios" / "coast_1h.toml").read_text()
    text = text.replace("duration = 3600.0", "duration = 30.0")
    text += "\n[dispersions]\nimu_errors = 1.0\n"
    p = tmp_path / "short.toml"
    p.write_text(text)
    sc = load_scenario(p)
    a, b = run_scenario(sc), run_scenario(sc)
    assert digest(a) == digest(b)
    for k in a.samples:
        assert np.array_equal(a.samples[k], b.samples[k]), k
    c = run_scenario(sc, seed=sc.seed + 1)          # other IMU errors: other gimbal drift
    assert digest(c) != digest(a)
