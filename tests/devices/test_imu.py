"""The IMU device: gimbal angles through the CDUs as counter pulses (REF §2/§5: 15-bit
two's-complement angles, 2^15 counts = 360°, PCDU/MCDU), sensed velocity through the PIPAs
(one pulse a weight, PINC/MINC), on the machine's own counters."""

import math

import numpy as np
import pytest

from agc import layout as Lay
from agc.devices.imu import (CDU_LSB, Imu, body_from_gimbals, counts, gimbal_angles, rx, ry,
                             rz)
from agc.system import LGC
from agc.word import to_int


def test_gimbal_order_and_round_trip():
    # R-446 1.2.2: inner about SM Y, middle about Z, outer about body X
    assert np.allclose(body_from_gimbals(0.3, 0, 0), rx(0.3))
    assert np.allclose(body_from_gimbals(0, 0.3, 0), ry(0.3))
    assert np.allclose(body_from_gimbals(0, 0, 0.3), rz(0.3))
    rng = np.random.default_rng(3)
    for _ in range(200):
        o, i = rng.uniform(-math.pi, math.pi, 2)
        m = rng.uniform(-1.5, 1.5)
        got = gimbal_angles(body_from_gimbals(o, i, m))
        assert np.allclose(got, (o, i, m), atol=1e-12)


def test_counts_are_two_complement_angles():
    assert counts(0.0) == 0
    assert counts(math.pi / 2) == 0o20000          # 90° = 2^13
    assert counts(-math.pi / 2) == 0o60000         # -90° = 2^15 - 2^13
    assert counts(math.pi) == 0o40000


def _cdu(lgc):
    return [int(lgc.machine.mem[c]) & 0o77777 for c in (Lay.CDUX, Lay.CDUY, Lay.CDUZ)]


def test_cdu_counters_follow_the_gimbals_within_one_count():
    lgc = LGC.demo()                                # any rope: the counters are hardware
    imu = Imu(lgc.machine)
    rng = np.random.default_rng(7)
    for _ in range(20):
        o, i = rng.uniform(-math.pi, math.pi, 2)
        m = rng.uniform(-1.4, 1.4)
        imu.send(body_from_gimbals(o, i, m))
        lgc.run(seconds=2.6)                       # up to 16384 counts at 6564 a second
        want = [counts(o), counts(i), counts(m)]
        for got, w in zip(_cdu(lgc), want):
            d = (got - w) % 2 ** 15
            assert min(d, 2 ** 15 - d) <= 1
    # the counts' rate: a 90° turn is 8192 counts, about 1.25 s at the fast rate
    imu.send(body_from_gimbals(0, 0, 0))
    lgc.run(seconds=1.5)
    imu.send(body_from_gimbals(math.pi / 2, 0, 0))
    lgc.run(seconds=1.0)
    assert 0 < _cdu(lgc)[0] < 0o20000               # still counting
    lgc.run(seconds=0.5)
    assert _cdu(lgc)[0] == 0o20000


def test_pipa_counts_integrate_the_velocity_within_one_pulse():
    lgc = LGC.demo()
    lgc.machine.mem[Lay.PIPAX:Lay.PIPAZ + 1] = 0
    imu = Imu(lgc.machine)
    rng = np.random.default_rng(11)
    total = np.zeros(3)
    for _ in range(50):
        dv = rng.uniform(-0.3, 0.5, 3)
        total += dv
        imu.send(np.eye(3), dv)
        lgc.run(seconds=0.01)
    lgc.run(seconds=0.2)
    # the demo rope reads and zeroes PIPAX in T3RUPT (PIPSUM); Y and Z accumulate in place
    got_y = to_int(int(lgc.machine.mem[Lay.PIPAY]) & 0o77777) * 0.01
    got_z = to_int(int(lgc.machine.mem[Lay.PIPAZ]) & 0o77777) * 0.01
    assert abs(got_y - total[1]) < 0.01 and abs(got_z - total[2]) < 0.01
    assert np.all(np.abs(imu.pulses_sent * 0.01 - total) < 0.01)


def test_gimbal_lock_is_the_middle_gimbal_at_90_degrees():
    cbs = body_from_gimbals(0.2, 0.4, math.pi / 2)
    o, i, m = gimbal_angles(cbs)
    assert m == pytest.approx(math.pi / 2)
    assert counts(m) == 0o20000
    assert CDU_LSB == pytest.approx(2 * math.pi / 32768)


# --- CDU drive, gyro torquing, errors, counting between updates (issue 6) --------------------
from agc.devices.imu import (COARSE_COUNTS, GYRO_PULSE, ImuErrors, rotation,  # noqa: E402
                             rotation_vector)
from agc.devices.truth import Truth  # noqa: E402


def _truth(cbi, mct=0, w=(0.0, 0.0, 0.0), dv=None, dt=0.0, horizon=0):
    return Truth(mct=mct, r=np.array([1.8e6, 0, 0]), v=np.zeros(3), cbi=np.asarray(cbi),
                 w_body=np.asarray(w, dtype=float), csel=np.eye(3), moon_omega=0.0, dv=dv,
                 dt=dt, horizon=horizon)


def test_coarse_align_pulses_turn_the_gimbals_four_counts_each():
    # Luminary COARS: (THETAD - CDU) shifted right 2 is the pulse count, so a pulse = 4 counts
    lgc = LGC.demo()
    m = lgc.machine
    cbi = body_from_gimbals(0.2, -0.1, 0.05)           # SM = inertial: cbs = cbi
    imu = Imu(m)
    imu.update(_truth(cbi))
    before = [counts(a) for a in gimbal_angles(cbi)]
    m.chan[Lay.CH_CHAN12] |= 0o50                       # bits 4 (coarse align) and 6
    m.dout[Lay.CDUXCMD, 0] += 25
    m.dout[Lay.CDUZCMD, 0] -= 10
    imu.update(_truth(cbi))                             # the body has not moved
    after = [counts(a) for a in imu.gimbals(cbi)]
    assert (after[0] - before[0]) % 32768 == 25 * COARSE_COUNTS
    assert after[1] == before[1]
    assert (after[2] - before[2]) % 32768 == (-10 * COARSE_COUNTS) % 32768
    lgc.run(mct=40000)
    assert _cdu(lgc) == after                           # and the CDUs counted the move


def test_error_counters_command_the_body_not_the_gimbals():
    lgc = LGC.demo()
    m = lgc.machine
    cbi = body_from_gimbals(0.1, 0.2, 0.3)
    imu = Imu(m)
    imu.update(_truth(cbi))
    assert imu.attitude_error(cbi) is None              # counters not enabled
    m.chan[Lay.CH_CHAN12] |= 0o40                       # bit 6 only: attitude error
    m.dout[Lay.CDUYCMD, 0] += 10
    imu.update(_truth(cbi))
    err = imu.attitude_error(cbi)
    # turning the body by err puts the inner gimbal 40 counts on, the others where they were
    want = rotation(err) @ cbi
    got = gimbal_angles(want)
    assert got[1] - 0.2 == pytest.approx(10 * COARSE_COUNTS * CDU_LSB, abs=1e-12)
    assert got[0] == pytest.approx(0.1, abs=1e-12) and got[2] == pytest.approx(0.3, abs=1e-12)
    assert np.allclose(imu.csi, np.eye(3))              # the stable member stayed put
    imu.channel_written(Lay.CH_CHAN12, 0, 0)            # dropping bit 6 clears the counters
    m.chan[Lay.CH_CHAN12] = 0o40
    assert np.allclose(imu.attitude_error(cbi), 0.0)


def test_gyro_pulses_turn_the_stable_member_about_the_selected_axis():
    lgc = LGC.demo()
    m = lgc.machine
    imu = Imu(m)
    # bit 6 power, bits 8,7 = 10: the Y gyro, bit 9: negative
    m.chan[Lay.CH_CHAN14] |= 0o40 | 0o200 | 0o400
    m.dout[Lay.GYROCMD, 0] += 5825                      # 5825 x 2^-21 rev = 0.99993 deg
    imu.update(_truth(np.eye(3)))
    angle = 5825 * 2 * math.pi / 2 ** 21
    assert GYRO_PULSE == pytest.approx(math.radians(0.61798 / 3600), rel=1e-4)
    assert np.allclose(rotation_vector(imu.csi), [0.0, -angle, 0.0], atol=1e-13)


def test_cdus_count_with_the_gimbals_between_updates():
    # a constant body rate: the pulses of one update are spread over the next span, so at
    # any time within it the counter is never behind the truth and at most one count ahead
    lgc = LGC.demo()
    m = lgc.machine
    w = np.radians([0.3, -0.5, 0.2])
    cbi0 = body_from_gimbals(0.4, 1.0, -0.3)
    imu = Imu(m)
    imu.update(_truth(cbi0))                            # at rest: count up from zero
    lgc.run(mct=150000)
    t0 = m.mct
    span = 85333
    worst = 0

    def body(t):
        return rotation(w * (t - t0) * Lay.MCT_SECONDS) @ cbi0

    for _ in range(5):                                  # five updates, 1 s apart
        imu.update(_truth(body(m.mct), mct=m.mct, w=w, horizon=span))
        for _ in range(10):
            lgc.run(mct=span // 10)
            g = [counts(a) for a in imu.gimbals(body(m.mct))]
            for c, want in zip(_cdu(lgc), g):
                worst = max(worst, abs((c - want + 16384) % 32768 - 16384))
    assert worst <= 1


def test_table_1_1_errors_are_drawn_once_and_applied():
    rng = np.random.default_rng(11)
    e = ImuErrors(rng)
    # 1 sigma: bias 0.2 cm/s^2, SF 100 ppm, misalignment 0.1 mr, drift 10 meru
    assert np.all(np.abs(e.bias) < 5 * 0.002)
    assert np.all(np.abs(e.sf) < 5 * 100e-6)
    assert np.all(np.abs(e.drift) < 5 * 10 * 0.015 / 3600 * math.pi / 180)
    dv = np.array([1.0, -2.0, 0.5])
    want = (np.eye(3) + np.diag(e.sf) + e.misalign) @ dv + e.bias * 2.0
    assert np.allclose(e.sense(dv, 2.0), want)
    assert np.allclose(ImuErrors(np.random.default_rng(11)).bias, e.bias)   # seeded
