"""Issue 6, done-when 2: a scenario that burns 10 m/s, holds an attitude through CDU drive and
reads both radars off the geometry (scenarios/hold_burn_radar.toml and .agc).  Every expected
value here is worked from the geometry and the published scale factors, independently of the
device code:

- the RR word scales of Luminary's CONTROLLED CONSTANTS (RANGCONV 2.859024 m = 9.38 ft a count
  low scale, 8x high; RDOTCONV -0.6278 ft/s a count about RDOTBIAS 17000) and its line of sight
  (RRNB: (sin S cos T, -sin T, cos S cos T) in body axes);
- the LR's (HSCAL 1.079 ft a count, 5x on high scale; VXSCAL -0.644, VYSCAL 1.212, VZSCAL
  0.8668 ft/s a count about LVELBIAS 12288; the altitude beam HBEAMANT (-.9374, 0, -.3482));
- the throttle (SCALEFAC: 0.0797959872 pulses a newton, from the 1,050 lbf minimum), the
  engine lag (THROTLAG 0.2 s), AN-1.3's DPS Isp at 4,214 lbf (295.0 s);
- the program's own rules: ignition after 100 passes of 100 ms, cutoff once PIPAX >= 1000.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from agc import layout as Lay
from agc.scenario import load_scenario, run_scenario

ROOT = Path(__file__).resolve().parents[2]
FT = 0.3048
LBF = 4.4482216152605
NMI = 1852.0
R_MOON = 1738090.0
MU = 4.902778e12
OMEGA = 2 * math.pi / 2360591.545          # the Moon's spin (AN-1.3)
MCT = 12.0 / 1024000.0
CDU = 2 * math.pi / 32768


@pytest.fixture(scope="module")
def run():
    return run_scenario(load_scenario(ROOT / "scenarios" / "hold_burn_radar.toml"))


def _dcm(q):
    w, x, y, z = q
    return np.array([[w*w + x*x - y*y - z*z, 2*(x*y + w*z), 2*(x*z - w*y)],
                     [2*(x*y - w*z), w*w - x*x + y*y - z*z, 2*(y*z + w*x)],
                     [2*(x*z + w*y), 2*(y*z - w*x), w*w - x*x - y*y + z*z]])


def _csm(t):
    """The CSM: circular, 60 n.mi., equatorial, 3 degrees ahead of +x at t = 0."""
    a = R_MOON + 60 * NMI
    n = math.sqrt(MU / a ** 3)
    u = math.radians(3.0) + n * t
    return a * np.array([math.cos(u), math.sin(u), 0.0]), \
        a * n * np.array([-math.sin(u), math.cos(u), 0.0])


def _csel(t):
    c, s = math.cos(OMEGA * t), math.sin(OMEGA * t)
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def test_the_scenario_passes_its_assertions(run):
    assert run.ok, (run.failure, run.results)
    assert run.metrics["restarts"] == 0 and run.metrics["alarms"] == []


def test_the_attitude_is_held_at_thetad_through_cdu_drive(run):
    s = run.samples
    late = s["t"] > 8.0
    assert late.sum() > 50
    # THETAD = 0: every gimbal within one error-counter pulse (4 counts) of it, rates nulled
    cdu = (s["cdu"][late].astype(int) + 16384) % 32768 - 16384
    assert np.abs(cdu).max() <= 5
    assert np.degrees(np.abs(s["w"][late])).max() < 0.05
    # and it had to be flown there: the start was 3-4 degrees off and turning
    assert np.abs(s["gimbals"][0]).max() > math.radians(2.5)
    # the drive bits went out (channel 14 bits 13-15) and the ISS error counters were on
    assert any(kind == "channel" and det == "14=70000" for _, kind, det in run.events)
    assert np.all(s["channels"][late][:, 1] & 0o40)


def test_the_burn_is_ten_metres_a_second_along_the_held_x_axis(run):
    s = run.samples
    on = [t for t, kind, det in run.events if kind == "channel" and det.startswith("11=")
          and int(det[3:], 8) & 0o10000]
    off = [t for t, kind, det in run.events if kind == "channel" and det.startswith("11=")
           and int(det[3:], 8) & 0o20000]
    # ignition on pass 100: the task runs 10 ms after the start, then every 100 ms
    assert 0.01 + 99 * 0.1 - 0.005 < on[0] < 0.01 + 99 * 0.1 + 0.01
    # thrust: 1,050 lbf + 1,123 throttle pulses of 1/0.0797959872 N
    f = 1050 * LBF + 1123 / 0.0797959872
    assert f / LBF == pytest.approx(4213.8, abs=0.1)
    assert s["thrust"].max() == pytest.approx(f, rel=2e-3)
    # cutoff: PIPAX reached 1000 (read every 100 ms, ~12.5 pulses a pass at this thrust),
    # then the 0.2 s lag tails off F tau / m
    m = s["mass"][-1]
    tail = f * 0.2 / m
    dv = s["dv_sm"][-1]
    assert 10.0 + tail - 0.01 <= dv[0] <= 10.0 + 1.25 * 0.1 + tail + 0.01
    assert off[0] - on[0] == pytest.approx((10.0 / (f / m)) + 0.3, abs=0.3)
    # along the stable member's X (the held body X): the other axes stay under one pulse
    assert np.abs(dv[1:]).max() < 0.01
    # the PIPAs counted it: within a pulse of the truth, all of it along X
    assert np.abs(s["pipa"][-1] * 0.01 - dv).max() < 0.01
    # propellant: the rocket equation at AN-1.3's 295.0 s for 4,214 lbf
    used = 15000.0 - m
    assert used == pytest.approx(15000.0 * (1 - math.exp(-np.linalg.norm(dv) / (295.0 * 9.80665))),
                                 rel=0.01)


def _reads(run, select):
    return [r for r in run.radar_reads if r["select"] == select and r["truth"] is not None]


def test_rr_range_and_range_rate_words_match_the_geometry(run):
    rng, rdot = _reads(run, 1), _reads(run, 2)
    assert len(rng) > 50 and len(rdot) > 50
    for r in rng:
        tr = r["truth"]
        t = tr.mct * MCT
        pc, vc = _csm(t)
        d = float(np.linalg.norm(pc - tr.r))
        lsb = 9.38 * FT * (1 if d < 50 * NMI else 8)
        assert d > 50 * NMI                          # 80 n.mi. away: the high scale
        assert abs(r["word"] - d / (2.859024 * 8)) <= 1
        assert abs(r["word"] - d / lsb) <= 1.5       # the rounded 75.04 ft of the reference
    for r in rdot:
        tr = r["truth"]
        pc, vc = _csm(tr.mct * MCT)
        rel = pc - tr.r
        rate = float(rel @ (vc - tr.v)) / float(np.linalg.norm(rel))
        assert abs(r["word"] - (17000 + rate / (-0.0019135344 * 100))) <= 1
        assert rate > 0                              # the CSM draws away


def test_rr_cdus_point_at_the_csm(run):
    # after the capture manoeuvre (while the LM turns at degrees a second the RR's counts trail
    # by one 20 ms world step, up to ~5 counts)
    s = run.samples
    checked = 0
    for k in range(len(s["t"])):
        if s["t"][k] < 5.0:
            continue
        pc, _ = _csm(s["t"][k])
        los = _dcm(s["q"][k]) @ (pc - s["r"][k])
        los /= np.linalg.norm(los)
        trunnion, shaft = math.asin(-los[1]), math.atan2(los[0], los[2])
        for word, angle in zip(s["cdu_rr"][k], (trunnion, shaft)):
            want = round(angle / CDU) % 32768
            assert abs((int(word) - want + 16384) % 32768 - 16384) <= 1
        checked += 1
    assert checked > 50
    # data good (channel 33 bit 4, inverted) once locked
    assert not s["channels"][-1][5] & 0o10


def test_lr_altitude_and_velocity_words_match_the_geometry(run):
    alt = _reads(run, 7)
    assert len(alt) > 50
    beam = np.array([-0.4687018041, 0.0, -0.1741224271]) * 2     # HBEAMANT, at scale 2
    beam /= np.linalg.norm(beam)
    good = 0
    for r in alt:
        tr = r["truth"]
        if r["done_mct"] * MCT < 5.5:                 # the antenna travels to position 2
            continue
        csel = _csel(tr.mct * MCT)
        p = csel @ tr.r
        d = csel @ (tr.cbi.T @ beam)                  # position 2: antenna axes = body axes
        pd = float(p @ d)
        slant = -pd - math.sqrt(pd * pd - (float(p @ p) - R_MOON ** 2))
        lsb = 1.079 * FT * (1 if slant < 2500 * FT else 5)
        assert abs(r["word"] - slant / lsb) <= 1
        good += 1
    assert good > 40
    scales = np.array([-0.644, 1.212, 0.8668]) * FT
    for axis, select in enumerate((4, 5, 6)):
        reads = [r for r in _reads(run, select) if r["done_mct"] * MCT > 5.5]
        assert len(reads) > 40
        for r in reads:
            tr = r["truth"]
            v_rel = tr.v - np.cross([0.0, 0.0, OMEGA], tr.r)
            v_body = tr.cbi @ v_rel
            assert abs(r["word"] - (12288 + v_body[axis] / scales[axis])) <= 1
    # the program stored the words where Luminary keeps them (radar.agc's RADARUPT)
    s = run.samples
    assert s["erasable_DNLRALT"][-1] in {r["word"] for r in alt}
    assert s["erasable_RADCOUNT"][-1] == len(run.radar_reads) % 16384


def test_lr_position_and_data_good_discretes(run):
    ch33 = run.samples["channels"][:, 5]
    t = run.samples["t"]
    late = t > 6.0
    assert np.all(~ch33[late] & 0o100)                # bit 7: in position 2 (inverted)
    assert np.all(ch33[late] & 0o40)                  # bit 6: not in position 1
    assert np.all(~ch33[late] & 0o20)                 # bit 5: range good
    assert np.all(~ch33[late] & 0o200)                # bit 8: velocity good
    assert np.all(ch33[t < 0.5] & 0o100)              # not yet in position 2 at the start
