"""The LM's flight: engines, mass, thrust lag, attitude and its control (agc/plant/lm.py)."""

import numpy as np
import pytest

from agc.plant import (
    APS, DPS, G0, LBF, MCT_SECONDS, MOON, AttitudeControl, CoastIntegrator, CoastState,
    LMPlant, LMState, Moon, circular_orbit, dcm_from_quat, period, quat_from_dcm,
)

NO_GRAVITY = LMPlant(moon=Moon(mu=0.0), harmonics=False)
ONE_S = 85333                       # MCT, 0.99999609 s
IDENT = np.array([1.0, 0.0, 0.0, 0.0])


def _mct(seconds):
    return round(seconds / MCT_SECONDS)


def _sec(n):
    return 12 * n / 1024000


def _state(mass=15000.0, q=IDENT, w=(0.0, 0.0, 0.0), thrust=0.0, r=(2.0e6, 0.0, 0.0),
           v=(0.0, 1500.0, 0.0), mct=0):
    return LMState(mct, np.array(r), np.array(v), np.array(q, dtype=float), np.array(w),
                   mass, thrust)


def _quat(axis, angle):
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])


def _angle_between(c1, c2):
    """Rotation angle of the DCM c2 c1^T, from its trace and skew part."""
    m = c2 @ c1.T
    skew = 0.5 * np.array([m[1, 2] - m[2, 1], m[2, 0] - m[0, 2], m[0, 1] - m[1, 0]])
    return np.arctan2(np.linalg.norm(skew), 0.5 * (np.trace(m) - 1.0))


# -- engines ------------------------------------------------------------------------------

def test_engine_numbers():
    assert LBF == pytest.approx(0.45359237 * 9.80665, rel=1e-15)   # lbm x g0
    assert DPS.max_thrust == pytest.approx(46706.33, abs=0.01)       # 10,500 lbf
    assert DPS.min_thrust == pytest.approx(4670.63, abs=0.01)        # 1,050 lbf
    assert APS.max_thrust == pytest.approx(15404.19, abs=0.01)       # 3,463 lbf
    # the table points, interpolation between them, held beyond the ends
    for lbf, isp in ((1197, 289.7), (2645, 293.5), (4214, 295.0), (9903, 301.8)):
        assert DPS.isp(lbf * LBF) == pytest.approx(isp, abs=1e-12)
    assert DPS.isp(3000 * LBF) == pytest.approx(293.5 + 1.5 * 355 / 1569, abs=1e-12)
    assert DPS.isp(1050 * LBF) == 289.7 and DPS.isp(10500 * LBF) == 301.8
    assert APS.isp(0.0) == APS.isp(1e6) == 309.3
    # AN-1.3 5.5 flows: DPS at FTP 32.82 lb/s, APS 6.89 + 4.303 lb/s (their F/mdot is their
    # Isp to 0.03 %)
    assert DPS.mdot(9903 * LBF) == pytest.approx(32.82 * 0.45359237, rel=1e-3)
    assert APS.mdot(APS.max_thrust) == pytest.approx(11.193 * 0.45359237, rel=1e-3)
    assert DPS.mdot(5000.0) == pytest.approx(5000.0 / (289.7 * 9.80665), rel=1e-15)


def test_engine_command_clamps():
    assert DPS.command(True, 500 * LBF) == pytest.approx(1050 * LBF, rel=1e-15)
    assert DPS.command(True, 2e5) == DPS.max_thrust
    assert DPS.command(True, 6000 * LBF) == 6000 * LBF
    assert DPS.command(False, 6000 * LBF) == 0.0
    assert APS.command(True, 0.0) == APS.max_thrust
    assert APS.command(False) == 0.0


# -- the rocket equation and mass flow ------------------------------------------------------

def test_dps_min_thrust_burn_obeys_the_rocket_equation():
    """1050 lbf is below the first Isp point, so Isp = 289.7 s throughout, lag transient
    included, and dv = Isp g0 ln(m0/m1) holds exactly for the ODE."""
    q = _quat([0, 0, 1], np.radians(30.0))           # body +X = (cos 30, sin 30, 0)
    s0 = _state(mass=15000.0, q=q)
    n = _mct(30.0)
    s1, dv = NO_GRAVITY.advance(s0, n, engine=DPS, on=True, thrust_cmd=1050 * LBF)
    assert s1.mct == n
    c = 289.7 * G0
    assert np.linalg.norm(dv) == pytest.approx(c * np.log(15000.0 / s1.mass), rel=1e-6)
    np.testing.assert_allclose(dv / np.linalg.norm(dv), [np.cos(np.pi / 6), 0.5, 0.0],
                               atol=1e-12)
    np.testing.assert_allclose(s1.v - s0.v, dv, rtol=0, atol=1e-9)  # no gravity: all sensed
    # the mass used is the lagged thrust's integral / c: F (t - tau (1 - e^(-t/tau))) / c
    t, tau, f = _sec(n), 0.2, 1050 * LBF
    used = f * (t - tau * (1.0 - np.exp(-t / tau))) / c
    assert 15000.0 - s1.mass == pytest.approx(used, rel=1e-6)
    assert s1.thrust == pytest.approx(f, rel=1e-12)


def test_aps_full_thrust_burn_obeys_the_rocket_equation():
    s0 = _state(mass=4700.0)
    s1, dv = NO_GRAVITY.advance(s0, _mct(60.0), engine=APS, on=True, thrust_cmd=123.0)
    c = 309.3 * G0
    assert np.linalg.norm(dv) == pytest.approx(c * np.log(4700.0 / s1.mass), rel=1e-6)
    assert np.linalg.norm(dv) > 190.0                 # ~203 m/s: a real burn
    assert s1.thrust == pytest.approx(APS.max_thrust, rel=1e-12)   # fixed thrust, not 123 N
    np.testing.assert_allclose(dv, [np.linalg.norm(dv), 0.0, 0.0], atol=1e-12)


@pytest.mark.parametrize("lbf, isp", [(4214.0, 295.0), (3000.0, 293.5 + 1.5 * 355 / 1569),
                                      (10000.0, 301.8)])
def test_mass_flow_at_steady_thrust(lbf, isp):
    f = lbf * LBF
    s0 = _state(mass=14000.0, thrust=f)              # already at the command: no transient
    n = _mct(10.0)
    s1, dv = NO_GRAVITY.advance(s0, n, engine=DPS, on=True, thrust_cmd=f)
    assert s1.thrust == f
    flow = f / (isp * G0)
    assert 14000.0 - s1.mass == pytest.approx(flow * _sec(n), rel=1e-9)


def test_thrust_turns_with_the_body_during_a_burn():
    """Steady 1050 lbf (Isp 289.7 s throughout) while turning 90 deg about body Z in 9 s:
    dv = F int (cos wt, sin wt, 0) / (m0 - mdot t) dt, by Simpson's rule here."""
    f, m0 = 1050 * LBF, 15000.0
    mdot = f / (289.7 * G0)
    w = (np.pi / 2) / 9.0
    s1, dv = NO_GRAVITY.advance(_state(mass=m0, thrust=f, w=(0, 0, w)), 768000, engine=DPS,
                                on=True, thrust_cmd=f)
    t = np.linspace(0.0, 9.0, 20001)
    k = np.ones_like(t)
    k[1:-1:2], k[2:-1:2] = 4.0, 2.0
    simpson = lambda y: (t[1] - t[0]) / 3.0 * float(k @ y)
    want = [simpson(f * np.cos(w * t) / (m0 - mdot * t)),
            simpson(f * np.sin(w * t) / (m0 - mdot * t)), 0.0]
    np.testing.assert_allclose(dv, want, rtol=0, atol=1e-9)
    assert m0 - s1.mass == pytest.approx(mdot * 9.0, rel=1e-9)


# -- the throttle lag ---------------------------------------------------------------------------

@pytest.mark.parametrize("engine, f0, f_cmd", [
    (DPS, 0.0, 6000 * LBF), (DPS, 10000 * LBF, 2000 * LBF), (APS, 0.0, APS.max_thrust),
])
def test_thrust_lag_one_time_constant(engine, f0, f_cmd):
    n = _mct(engine.lag_s)                           # 17,067 MCT (DPS), 4,267 (APS)
    s1, _ = NO_GRAVITY.advance(_state(thrust=f0), n, engine=engine, on=True, thrust_cmd=f_cmd)
    t = _sec(n)
    want = f_cmd + (f0 - f_cmd) * np.exp(-t / engine.lag_s)
    assert s1.thrust == pytest.approx(want, rel=1e-4)
    assert abs(t / engine.lag_s - 1.0) < 1.2e-4         # within half an MCT of one time constant
    assert (s1.thrust - f0) / (f_cmd - f0) == pytest.approx(1 - np.exp(-1.0), rel=2e-4)


def test_shutdown_tails_off_then_coasts():
    f0 = 9000 * LBF
    plant = LMPlant(harmonics=False)
    s0 = _state(mass=12000.0, thrust=f0)
    n = _mct(0.2)
    s1, dv = plant.advance(s0, n, engine=DPS, on=False)
    assert s1.thrust == pytest.approx(f0 * np.exp(-_sec(n) / 0.2), rel=1e-4)
    # tail-off impulse so far: F0 tau (1 - e^-1) / m, about 1.9 m/s at 12 t
    assert np.linalg.norm(dv) == pytest.approx(f0 * 0.2 * (1 - np.exp(-_sec(n) / 0.2))
                                               / 12000.0, rel=1e-3)
    # 5 s later the thrust is exactly zero and the plant coasts like CoastIntegrator
    s2, _ = plant.advance(s1, _mct(5.0), engine=DPS, on=False)
    assert s2.thrust == 0.0
    s3, dv3 = plant.advance(s2, 10 * ONE_S + 17, engine=DPS, on=False)
    c3 = CoastIntegrator(harmonics=False).advance(CoastState(s2.r, s2.v, s2.mct), 10 * ONE_S + 17)
    assert np.array_equal(s3.r, c3.r) and np.array_equal(s3.v, c3.v)
    assert s3.mass == s2.mass and not dv3.any()


def test_thrust_and_gravity_add():
    # one second of APS thrust straight up from 1 km over the surface, point-mass Moon
    plant = LMPlant(harmonics=False)
    r0 = MOON.radius + 1000.0
    s0 = _state(mass=4700.0, thrust=APS.max_thrust, r=(r0, 0, 0), v=(0, 0, 0))
    s1, dv = plant.advance(s0, ONE_S, engine=APS, on=True)
    assert dv[0] == pytest.approx(APS.max_thrust / 4700.0 * _sec(ONE_S), rel=1e-3)
    # what the accelerometers miss is gravity: -mu/r^2 t (r moves < 1 m: 1e-6 relative)
    grav = (s1.v - s0.v) - dv
    assert grav[0] == pytest.approx(-MOON.mu / r0 ** 2 * _sec(ONE_S), rel=1e-5)
    assert abs(grav[1]) + abs(grav[2]) == 0.0


# -- attitude ---------------------------------------------------------------------------------

def test_dcm_and_quaternion():
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    # body = inertial turned +30 deg about z: body X is (c, s, 0) in inertial axes
    cbi = dcm_from_quat(_quat([0, 0, 1], np.radians(30)))
    np.testing.assert_allclose(cbi, [[c, s, 0], [-s, c, 0], [0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(cbi @ np.array([c, s, 0.0]), [1, 0, 0], atol=1e-15)
    assert np.array_equal(_state(q=_quat([0, 0, 1], np.radians(30))).cbi, cbi)
    # round trips, including half turns (q0 = 0) that need the other branches
    for axis, ang in (([1, 2, 3], 0.4), ([1, 0, 0], np.pi), ([0, 1, 0], np.pi),
                      ([0, 0, 1], np.pi), ([-1, 1, 0.5], 2.9), ([0.3, -0.2, 0.9], 0.0)):
        q = _quat(axis, ang)
        m = dcm_from_quat(q)
        np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-15)
        back = quat_from_dcm(m)
        assert back[0] >= 0.0
        np.testing.assert_allclose(back, q if q[0] >= 0 else -q, atol=1e-15)


@pytest.mark.parametrize("axis, rows", [
    (0, lambda c: [c[0], c[2], -c[1]]),
    (1, lambda c: [-c[2], c[1], c[0]]),
    (2, lambda c: [c[1], -c[0], c[2]]),
])
def test_ninety_degrees_about_a_body_axis(axis, rows):
    """The rows of cbi are the body axes in inertial components. +90 deg about body X takes
    Y to Z and Z to -Y, so the new rows are (X, Z, -Y); about Y: (-Z, Y, X); about Z:
    (Y, -X, Z)."""
    q0 = _quat([0.2, -0.5, 0.8], 1.3)
    c0 = dcm_from_quat(q0)
    n = 768000                                     # exactly 9 s: 9 steps of 85,333 and one of 3
    w = np.zeros(3)
    w[axis] = (np.pi / 2) / 9.0
    s1, _ = LMPlant().advance(_state(q=q0, w=w), n)
    np.testing.assert_allclose(s1.cbi, np.array(rows(c0)), atol=1e-13)
    np.testing.assert_array_equal(s1.w, w)         # no control: the rate is held
    # from the identity, 90 deg about Z
    s2, _ = LMPlant().advance(_state(w=(0, 0, np.pi / 18)), n)
    np.testing.assert_allclose(s2.cbi, [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], atol=1e-13)


def test_quaternion_stays_unit_under_free_rotation():
    s1, _ = LMPlant(harmonics=False).advance(_state(w=(0.3, -0.2, 0.5)), 200 * ONE_S + 5)
    assert abs(np.linalg.norm(s1.q) - 1.0) < 1e-15
    c = s1.cbi
    np.testing.assert_allclose(c @ c.T, np.eye(3), atol=1e-14)


def test_attitude_control_slews_with_its_limits():
    ctl = AttitudeControl()
    assert ctl.max_rate == pytest.approx(np.radians(10)) and ctl.gain == 1.0
    assert ctl.max_accel == pytest.approx(np.radians(5))
    plant = LMPlant(harmonics=False)
    target = _quat([1, 2, -2], np.radians(60))
    s = _state(mass=12000.0)
    h = _sec(plant.burn_step_mct)
    rates, steps = [], []
    for _ in range(2000):                           # 20 s, one substep per call
        s_next, _ = plant.advance(s, plant.burn_step_mct, att_target=target)
        rates.append(np.linalg.norm(s_next.w))
        steps.append(np.linalg.norm(s_next.w - s.w))
        s = s_next
        assert abs(np.linalg.norm(s.q) - 1.0) < 1e-15
    assert max(rates) <= np.radians(10) * (1 + 1e-12)            # the rate clamp
    assert max(rates) > np.radians(10) * 0.999                   # ... and it was reached
    assert max(steps) <= np.radians(5) * h * (1 + 1e-12)         # the acceleration limit
    assert max(steps) > np.radians(5) * h * 0.999
    assert _angle_between(s.cbi, dcm_from_quat(target)) < 1e-6   # converged
    assert np.linalg.norm(s.w) < 1e-5
    # the slew is about the error's axis: the rate stays along (1, 2, -2)/3
    mid, _ = plant.advance(_state(), 400 * plant.burn_step_mct, att_target=target)
    np.testing.assert_allclose(mid.w / np.linalg.norm(mid.w), np.array([1, 2, -2]) / 3,
                               atol=1e-12)
    # one call with the same error as a rotation vector gives the same flight
    e = np.radians(60) * np.array([1, 2, -2]) / 3
    one, _ = plant.advance(_state(mass=12000.0), 2000 * plant.burn_step_mct, att_error=e)
    np.testing.assert_allclose(one.q, s.q, atol=1e-12)
    np.testing.assert_allclose(one.w, s.w, atol=1e-12)


def test_small_error_decays_at_the_gain():
    # 1 deg error: w_c = 0.017 rad/s is reached in 0.2 s, then e decays as exp(-gain t)
    plant = LMPlant(harmonics=False)
    e = np.radians(1.0) * np.array([0.0, 0.0, 1.0])
    s1, _ = plant.advance(_state(), _mct(3.0), att_error=e)
    left = _angle_between(s1.cbi, dcm_from_quat(_quat([0, 0, 1], np.radians(1.0))))
    # the 0.2 s ramp costs ~0.1 s of decay: between exp(-3) and exp(-2.8) of the start
    assert np.radians(1.0) * np.exp(-3.0) < left < np.radians(1.0) * np.exp(-2.8)


# -- agreement with the coast integrator, determinism ----------------------------------------------

def test_engine_off_matches_the_coast_integrator_over_an_orbit():
    r, v = circular_orbit(148160.0, inclination_rad=1.2)
    n = round(period(np.linalg.norm(r)) / MCT_SECONDS) + 3
    coast = CoastIntegrator(harmonics=True, epoch_angle=0.4).advance(CoastState(r, v, 77), n)
    plant = LMPlant(harmonics=True, epoch_angle=0.4)
    s1, dv = plant.advance(_state(r=r, v=v, mct=77, w=(0.01, 0.0, -0.02)), n)
    assert s1.mct == coast.mct == 77 + n
    assert np.array_equal(s1.r, coast.r) and np.array_equal(s1.v, coast.v)
    assert s1.mass == 15000.0 and s1.thrust == 0.0 and not dv.any()


def _burn(plant, s, n):
    return plant.advance(s, n, engine=DPS, on=True, thrust_cmd=7000 * LBF,
                         att_target=_quat([0, 1, 0], 0.3))


def test_deterministic_and_split_runs_are_identical():
    plant = LMPlant()
    r, v = circular_orbit(15000.0)
    s0 = _state(mass=15000.0, r=r, v=v, w=(0.0, 0.01, 0.0), mct=1000)
    n = 250 * plant.burn_step_mct + 300
    a, dva = _burn(plant, s0, n)
    b, dvb = _burn(plant, s0, n)
    mid, dv1 = _burn(plant, s0, 97 * plant.burn_step_mct)
    c, dv2 = _burn(plant, mid, n - 97 * plant.burn_step_mct)
    for x in (b, c):
        assert x.mct == a.mct
        for f in ("r", "v", "q", "w"):
            assert np.array_equal(getattr(x, f), getattr(a, f))
        assert x.mass == a.mass and x.thrust == a.thrust
    assert np.array_equal(dva, dvb)
    # the sensed velocity is summed per call, so the pieces add up to the whole to rounding
    np.testing.assert_allclose(dv1 + dv2, dva, rtol=0, atol=1e-14 * np.linalg.norm(dva))
    # coasting too, split at a whole step
    k, _ = plant.advance(s0, 5 * ONE_S + 11)
    k1, _ = plant.advance(s0, 2 * ONE_S)
    k2, _ = plant.advance(k1, 3 * ONE_S + 11)
    assert np.array_equal(k.r, k2.r) and np.array_equal(k.q, k2.q)


def test_bad_calls():
    plant = LMPlant()
    with pytest.raises(ValueError):
        plant.advance(_state(), -1)
    with pytest.raises(ValueError):
        plant.advance(_state(), 10, on=True)             # on, but which engine?
    with pytest.raises(ValueError):
        plant.advance(_state(thrust=10.0), 10)           # thrusting, but which engine?
    with pytest.raises(ValueError):
        plant.advance(_state(), 10, att_error=[0, 0, 0.1], att_target=IDENT)
