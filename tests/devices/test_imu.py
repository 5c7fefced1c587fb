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
