"""The landing radar: the altitude beam's slant range off the terrain at Luminary's scales
(HSCAL 1.079 ft, HISCALIM 460 counts = 2481.7 ft), the velocity words (LVELBIAS 12288,
VXSCAL -0.644, VYSCAL 1.212, VZSCAL 0.8668 ft/s), the antenna positions (channel 12 bit 13,
channel 33 bits 6/7), the Table 1.4 data-good limits and error model."""

import math

import numpy as np
import pytest

from agc import layout as Lay
from agc.devices.lr import LandingRadar
from agc.devices.radar import RadarInterface

from .test_radar import (CH12, CH13, CH33, FT, MCT_S, R_MOON, READ_MCT, Sphere, advance,
                         idle_machine, truth, write)

BEAM = (-0.9374036, 0.0, -0.3482448)      # HBEAMANT doubled, antenna axes
THETA2 = math.atan2(0.3482448, 0.9374036)  # the altitude beam's angle from antenna -X (20.38°)
SPHERE = Sphere()
# body X up along inertial x at the LM; the altitude beam (pos. 2 = body) straight down
C, S = 0.9374036, 0.3482448
NADIR_CBI = np.array([[C, 0.0, -S], [0.0, 1.0, 0.0], [S, 0.0, C]])   # cbi @ (-1,0,0) = beam


def slant_over_sphere(h, theta):
    """Distance from radius R+h along a ray theta from nadir to the sphere of radius R."""
    p = R_MOON + h
    return p * math.cos(theta) - math.sqrt(R_MOON ** 2 - (p * math.sin(theta)) ** 2)


def at(m, h, v=(0.0, 0.0, 0.0), cbi=None, **kw):
    return truth(m, r=(R_MOON + h, 0.0, 0.0), v=v, cbi=cbi, terrain=kw.pop("terrain", SPHERE),
                 **kw)


def lr_in(m, position, **kw):
    if position == 2:
        m.chan[CH12] = 0o10000                   # bit 13 already commanding position 2
    return LandingRadar(m, position=position, **kw)


def ch33(m):
    return int(m.chan[CH33])


def test_nadir_altitude_low_and_high_scale():
    m = idle_machine()
    lr = lr_in(m, 2)
    lr.update(at(m, 2000 * FT, cbi=NADIR_CBI))
    assert lr.slant == pytest.approx(2000 * FT, abs=1e-6)
    assert lr.read_word(7) == round(2000 / 1.079) == 1854
    assert not ch33(m) & 0o20 and not ch33(m) & 0o400     # range good, low scale
    lr.update(at(m, 12000 * FT, cbi=NADIR_CBI))
    assert lr.read_word(7) == round(12000 / 5.395) == 2224
    assert not ch33(m) & 0o20 and ch33(m) & 0o400          # high scale
    lr.update(at(m, 2481.7 * FT, cbi=NADIR_CBI))           # HISCALIM: 460 high-scale counts
    assert lr.read_word(7) == round(2481.7 / 1.079)        # still low below 2,500 ft
    lr.update(at(m, 2600 * FT, cbi=NADIR_CBI))
    assert lr.read_word(7) == round(2600 / 5.395) == 482


def test_tilted_beam_in_both_positions_over_a_sphere():
    m = idle_machine()
    h = 8000 * FT
    lr2 = lr_in(m, 2)                                      # upright LM: body X radial
    lr2.update(at(m, h))
    want2 = slant_over_sphere(h, THETA2)
    assert lr2.slant == pytest.approx(want2, abs=1e-6)
    assert lr2.read_word(7) == round(want2 / FT / 5.395)
    m1 = idle_machine()
    lr1 = lr_in(m1, 1)                                     # position 1: 24° more toward -Z
    lr1.update(at(m1, h))
    want1 = slant_over_sphere(h, THETA2 + math.radians(24))
    assert lr1.slant == pytest.approx(want1, abs=1e-6)
    assert lr1.read_word(7) == round(want1 / FT / 5.395)
    assert want1 / h == pytest.approx(1 / math.cos(math.radians(44.38)), rel=2e-3)


class Plane:
    """A flat terrain: the Moon-fixed plane x = R (a beam must point toward -x to return)."""

    def altitude(self, r_sel):
        return float(r_sel[0]) - R_MOON

    def ray(self, p_sel, d_sel, max_range):
        d = np.asarray(d_sel, float) / np.linalg.norm(d_sel)
        h = float(p_sel[0]) - R_MOON
        if h < 0 or d[0] >= 0:
            return None
        s = h / -d[0]
        return s if s <= max_range else None


def test_the_beam_is_cast_from_the_moon_fixed_position_in_moon_fixed_axes():
    m = idle_machine()
    lr = lr_in(m, 2)
    h = 5000 * FT
    # the Moon has turned 90°: inertial -> selenographic is a rotation about z
    a = math.radians(90)
    csel = np.array([[math.cos(a), math.sin(a), 0], [-math.sin(a), math.cos(a), 0], [0, 0, 1]])
    r_inertial = csel.T @ np.array([R_MOON + h, 0.0, 0.0])
    cbi = csel                                             # body axes = selenographic axes
    lr.update(truth(m, r=r_inertial, cbi=cbi, csel=csel, terrain=Plane()))
    assert lr.slant == pytest.approx(h / math.cos(THETA2), abs=1e-6)
    assert lr.velocity_good


def test_velocity_words():
    m = idle_machine()
    lr = lr_in(m, 2)                                       # antenna axes = body axes
    v = (-10.0, 3.0, 50.0)                                 # m/s (body = inertial here)
    lr.update(at(m, 3000 * FT, v=v))
    fps = np.array(v) / FT
    want = [round(12288 + fps[0] / -0.644), round(12288 + fps[1] / 1.212),
            round(12288 + fps[2] / 0.8668)]
    assert [lr.read_word(k) for k in (4, 5, 6)] == want == [12339, 12296, 12477]
    assert not ch33(m) & 0o200                             # velocity good
    # position 1: antenna X = body (cos 24°, 0, sin 24°), antenna Z = (-sin 24°, 0, cos 24°)
    m1 = idle_machine()
    lr1 = lr_in(m1, 1)
    lr1.update(at(m1, 3000 * FT, v=v))
    a = math.radians(24)
    vx = fps @ [math.cos(a), 0, math.sin(a)]
    vz = fps @ [-math.sin(a), 0, math.cos(a)]
    assert lr1.read_word(4) == round(12288 + vx / -0.644)
    assert lr1.read_word(5) == want[1]
    assert lr1.read_word(6) == round(12288 + vz / 0.8668)
    # velocity relative to the turning surface: an LM riding with the Moon reads zero
    w = 2.661699477e-6
    r = np.array([R_MOON + 3000 * FT, 0.0, 0.0])
    ride = np.cross([0, 0, w], r)
    lr.update(truth(m, r=r, v=ride, omega=w, terrain=SPHERE))
    assert [lr.read_word(k) for k in (4, 5, 6)] == [12288] * 3
    lr.update(truth(m, r=r, v=ride + [0, 0, 50.0], omega=w, terrain=SPHERE))
    assert lr.read_word(6) == want[2]


def test_data_good_limits():
    m = idle_machine()
    lr = lr_in(m, 2)
    for h_ft, good in ((80000, False), (69000, True), (3, False), (6, True)):
        lr.update(at(m, h_ft * FT, cbi=NADIR_CBI))
        assert lr.range_good is good, h_ft
        assert bool(ch33(m) & 0o20) is not good
        if not good:
            assert lr.read_word(7) == 0
    for v_fps, good in ((2300, False), (2100, True)):
        lr.update(at(m, 5000 * FT, v=(0.0, 0.0, v_fps * FT)))
        assert lr.velocity_good is good and lr.range_good
        assert bool(ch33(m) & 0o200) is not good
    assert lr.read_word(6) == round(12288 + 2100 / 0.8668)
    # upside down: no beam sees the surface
    flip = np.diag([-1.0, 1.0, -1.0])
    lr.update(at(m, 5000 * FT, cbi=flip))
    assert not lr.range_good and not lr.velocity_good
    assert ch33(m) & 0o220 == 0o220
    assert [lr.read_word(k) for k in (4, 5, 6, 7)] == [0, 0, 0, 0]
    # no terrain, no returns
    lr.update(at(m, 5000 * FT, terrain=None))
    assert not lr.range_good


def test_antenna_position_switching():
    m = idle_machine()
    lr = LandingRadar(m)                                    # position 1
    h = 6000 * FT
    lr.update(at(m, h))
    assert ch33(m) & 0o140 == 0o100                         # bit 6 = 0 (in position 1)
    assert lr.range_good and lr.next_event() is None
    t0 = m.mct
    write(m, [lr], CH12, 0o10000)                           # bit 13: go to position 2
    arrive = t0 + round(5.0 * MCT_S)
    assert lr.next_event() == arrive
    assert ch33(m) & 0o140 == 0o140                         # in transit: neither
    m.run(mct=int(1.0 * MCT_S))
    lr.update(at(m, h))
    assert not lr.range_good and not lr.velocity_good       # no data in transit
    advance(m, [lr], arrive)
    assert ch33(m) & 0o140 == 0o040                         # bit 7 = 0 (in position 2)
    lr.update(at(m, h))
    assert lr.slant == pytest.approx(slant_over_sphere(h, THETA2), abs=1e-6)
    write(m, [lr], CH12, 0)                                 # back to position 1
    assert lr.next_event() == m.mct + round(5.0 * MCT_S)
    advance(m, [lr], lr.next_event())
    assert ch33(m) & 0o140 == 0o100
    lr.update(at(m, h))
    assert lr.slant == pytest.approx(slant_over_sphere(h, THETA2 + math.radians(24)), abs=1e-6)


def test_words_through_the_radar_read():
    m = idle_machine()
    lr = lr_in(m, 2)
    iface = RadarInterface(m, lr=lr)
    lr.update(at(m, 2000 * FT, v=(-10.0, 0.0, 0.0), cbi=np.eye(3)))
    slant = slant_over_sphere(2000 * FT, THETA2)
    for value, want in ((0o17, round(slant / FT / 1.079)), (0o14, 12339), (0o15, 12288)):
        write(m, [lr, iface], CH13, value)
        advance(m, [lr, iface], m.mct + READ_MCT + 50)
        assert int(m.mem[Lay.RNRAD]) == want
        assert Lay.RUPT_RADAR in m.pending_interrupts
        m.st[Lay.S_RUPTREQ] = 0


def test_errors_are_deterministic_for_a_seed():
    out = []
    for seed in (3, 3, 4):
        m = idle_machine()
        lr = lr_in(m, 2, rng=np.random.default_rng(seed))
        words = []
        for k in range(20):
            lr.update(at(m, (4000 + 100 * k) * FT, v=(-5.0, 1.0, 30.0)))
            words += [lr.read_word(s) for s in (4, 5, 6, 7)]
        out.append((tuple(lr.boresight), words))
    assert out[0] == out[1] and out[0] != out[2]


def test_error_statistics_match_table_1_4():
    m = idle_machine()
    lr = lr_in(m, 2, rng=np.random.default_rng(77))
    n = 4000
    vz = 500 * FT
    lr.update(at(m, 10000 * FT, v=(0.0, 0.0, vz)))
    slant = lr.slant                                        # true slant (boresight included)
    alt = np.array([lr.read_word(7) for _ in range(n)]) * 5.395 * FT - slant
    sig = (0.01 * slant + 5 * FT) / 3                       # "1% ± 5 ft" as 3 sigma
    q = 5.395 * FT / math.sqrt(12)
    assert np.std(alt) == pytest.approx(math.hypot(sig, q), rel=0.05)
    assert abs(np.mean(alt)) < 4 * sig / math.sqrt(n) + 5.395 * FT / 2
    vzt = lr.v_ant[2]
    vw = (np.array([lr.read_word(6) for _ in range(n)]) - 12288) * 0.8668 * FT - vzt
    sig_v = (0.01 * abs(vzt) + 1 * FT) / 3                  # "1% ± 1 fps"
    assert np.std(vw) == pytest.approx(math.hypot(sig_v, 0.8668 * FT / math.sqrt(12)), rel=0.05)
    # the boresight error: drawn once per radar, 20 mr 3 sigma about antenna Y and Z
    bs = np.array([LandingRadar(m, rng=np.random.default_rng(s)).boresight
                   for s in range(1500)])
    assert np.std(bs, axis=0) == pytest.approx([0.02 / 3] * 2, rel=0.06)
    off = LandingRadar(m, rng=np.random.default_rng(9))
    beam_err = math.acos(np.clip((off.antenna_to_body(2) @ BEAM) @ BEAM, -1, 1))
    assert 0 < beam_err < 0.05
    assert np.all(LandingRadar(m).antenna_to_body(2) == np.eye(3))
