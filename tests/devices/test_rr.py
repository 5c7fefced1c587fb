"""The rendezvous radar: range/range-rate words at Luminary's scales (RANGCONV, RDOTCONV,
RDOTBIAS), lock-on within the beam and Table 1.3's limits, the gimbals through CDUT/CDUS
(Luminary RRNB: LOS = (sin S cos T, -sin T, cos S cos T)), CDU zero, designate through the
error counters (RDESGAIN), the Apollo 11 CDU pulse flood, and the Table 1.3 error model."""

import math

import numpy as np
import pytest

from agc import layout as Lay
from agc.devices.radar import RadarInterface
from agc.devices.rr import RendezvousRadar

from .test_radar import (CH12, CH13, CH30, CH33, FT, MCT_S, NMI, READ_MCT, advance,
                         idle_machine, truth, world, write)

LSB = 2 * math.pi / 32768                # a CDU count (2^15 = 360°)
RANGCONV = 2.859024                      # m a count, low scale
RDOT_M_S = -0.0019135344 * 100           # RDOTCONV, m/cs -> m/s a count
K = 1.0 / (0.53624 * 2 ** 14 / 4)        # RDESGAIN: pulses = .53624 * (err / 4 rad) * 2^14,
                                         # half the error in 0.5 s -> K = 1/2196.4 rad/s a pulse
LM_R = np.array([2.0e6, 1.0e5, -3.0e4])
CBI = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])   # inertial -> body


def hand_counts(angle):
    return int(round(angle / LSB)) % 32768


def near(cell_value, want):
    d = (int(cell_value) - want) % 32768
    return min(d, 32768 - d) <= 1


def target_at(los_body, rng_m, rdot=0.0):
    """Target position/velocity for a body-axes line of sight, range and range rate."""
    u = CBI.T @ (np.asarray(los_body, float) / np.linalg.norm(los_body))
    return LM_R + rng_m * u, rdot * u


def tr(m, los_body=(0.0, 0.0, 1.0), rng_m=10 * NMI, rdot=0.0, **kw):
    tr_, tv = target_at(los_body, rng_m, rdot)
    return truth(m, r=LM_R, cbi=CBI, target_r=tr_, target_v=tv, **kw)


def ch33(m):
    return int(m.chan[CH33])


def test_lock_on_and_cdus_match_the_hand_solved_gimbal_angles():
    m = idle_machine()
    # LOS (1, -1, 1)/sqrt3: sin T = 1/sqrt3 -> T = 35.264°, tan S = 1 -> S = 45°
    T, S = math.asin(1 / math.sqrt(3)), math.pi / 4
    rr = RendezvousRadar(m, trunnion=math.radians(35.0), shaft=math.radians(45.5))
    los = (1.0, -1.0, 1.0)
    rr.update(tr(m, los))
    assert not rr.locked and ch33(m) & 0o10               # no auto track yet: no data good
    assert rr.read_word(1) == 0
    write(m, [rr], CH12, 0o20000)                          # bit 14: lock-on / auto track
    rr.update(tr(m, los))
    assert rr.locked and not ch33(m) & 0o10                # data good (0 = present)
    assert not ch33(m) & 0o2                               # auto-power present
    assert rr.trunnion == pytest.approx(T, abs=1e-12) and rr.shaft == pytest.approx(S, abs=1e-12)
    m.run(mct=int(1.0 * MCT_S))
    assert near(m.mem[Lay.CDUT], hand_counts(T)) and near(m.mem[Lay.CDUS], hand_counts(S))
    # it follows the target: LOS (-1, 2, 2)/3 -> T = asin(-2/3), S = atan2(-1, 2)
    rr.update(tr(m, (-1.0, 2.0, 2.0)))
    m.run(mct=int(1.5 * MCT_S))
    T2, S2 = math.asin(-2 / 3), math.atan2(-1, 2)
    assert near(m.mem[Lay.CDUT], hand_counts(T2)) and near(m.mem[Lay.CDUS], hand_counts(S2))
    assert hand_counts(T2) > 16384 and hand_counts(S2) > 16384   # negative angles wrap
    # auto track off: lock lost, data good goes
    write(m, [rr], CH12, 0)
    rr.update(tr(m, (-1.0, 2.0, 2.0)))
    assert not rr.locked and ch33(m) & 0o10


def test_no_lock_outside_the_beam_or_the_table_1_3_limits():
    m = idle_machine()
    rr = RendezvousRadar(m)                                # boresight body +Z
    write(m, [rr], CH12, 0o20000)
    s5 = (math.sin(math.radians(5)), 0.0, math.cos(math.radians(5)))
    rr.update(tr(m, s5))                                   # 5° off: outside the 2° beam
    assert not rr.locked
    s1 = (math.sin(math.radians(1.5)), 0.0, math.cos(math.radians(1.5)))
    for rng_m, rdot, ok in ((30 * FT, 0.0, False), (60 * FT, 0.0, True),
                            (401 * NMI, 0.0, False), (399 * NMI, 0.0, True),
                            (10 * NMI, -4950 * FT, False), (10 * NMI, 4850 * FT, True)):
        rr2 = RendezvousRadar(m)
        write(m, [rr2], CH12, 0o20000)
        rr2.update(tr(m, s1, rng_m, rdot))
        assert rr2.locked is ok, (rng_m, rdot)
        assert bool(ch33(m) & 0o10) is not ok
    rr3 = RendezvousRadar(m, powered=False)
    write(m, [rr3], CH12, 0o20000)
    rr3.update(tr(m, s1))
    assert not rr3.locked and ch33(m) & 0o2                # no auto-power


def test_range_words_low_and_high_scale():
    m = idle_machine()
    rr = RendezvousRadar(m)
    write(m, [rr], CH12, 0o20000)
    rr.update(tr(m, rng_m=10 * NMI))
    assert rr.read_word(1) == round(18520.0 / RANGCONV) == 6478
    assert not ch33(m) & 0o4                               # low scale (0 = present)
    rr.update(tr(m, rng_m=49.9 * NMI))
    assert rr.read_word(1) == round(49.9 * 1852 / RANGCONV) and not ch33(m) & 0o4
    rr.update(tr(m, rng_m=100 * NMI))
    assert rr.read_word(1) == round(185200.0 / (8 * RANGCONV)) == 8097
    assert ch33(m) & 0o4                                   # high scale
    rr.update(tr(m, rng_m=350 * NMI))
    assert rr.read_word(1) == round(350 * 1852 / (8 * RANGCONV))


def test_range_rate_word_bias_and_sign():
    m = idle_machine()
    rr = RendezvousRadar(m)
    write(m, [rr], CH12, 0o20000)
    for fps in (100.0, -100.0, 0.0, -1000.0, 2000.0):
        rr.update(tr(m, rdot=fps * FT))
        want = round(17000 + fps * FT / RDOT_M_S)          # opening (+) lowers the count
        assert rr.read_word(2) == want, fps
    rr.update(tr(m, rdot=100 * FT))
    assert rr.read_word(2) == 16841
    rr.update(tr(m, rdot=-100 * FT))
    assert rr.read_word(2) == 17159
    assert rr.read_word(3) == 0                            # not an RR code


def test_range_word_through_the_radar_read():
    m = idle_machine()
    rr = RendezvousRadar(m)
    iface = RadarInterface(m, rr=rr)
    write(m, [rr, iface], CH12, 0o20000)
    rr.update(tr(m, rng_m=10 * NMI))
    write(m, [rr, iface], CH13, 0o11)                      # RR range
    advance(m, [rr, iface], m.mct + READ_MCT + 50)
    assert int(m.mem[Lay.RNRAD]) == 6478
    assert Lay.RUPT_RADAR in m.pending_interrupts


def test_zeroing_the_cdus():
    m = idle_machine()
    T, S = math.asin(1 / math.sqrt(3)), math.pi / 4
    rr = RendezvousRadar(m, trunnion=T, shaft=S)
    rr.update(tr(m))
    m.run(mct=100)                                         # the counts are on their way...
    assert 0 < int(m.mem[Lay.CDUT]) < hand_counts(T)
    write(m, [rr], CH12, 0o1)                              # ...zero: the CDU sends nothing
    m.mem[Lay.CDUT] = m.mem[Lay.CDUS] = 0                  # (the program clears the cells)
    for _ in range(5):
        m.run(mct=int(0.2 * MCT_S))
        rr.update(tr(m))
    assert int(m.mem[Lay.CDUT]) == 0 and int(m.mem[Lay.CDUS]) == 0
    assert rr.cdu == [0, 0]
    write(m, [rr], CH12, 0)                                # release: counts up to the angles
    rr.update(tr(m))
    m.run(mct=int(0.1 * MCT_S))
    assert 0 < int(m.mem[Lay.CDUS]) < hand_counts(S)       # a pulse train, not a jump
    m.run(mct=int(1.0 * MCT_S))
    assert near(m.mem[Lay.CDUT], hand_counts(T)) and near(m.mem[Lay.CDUS], hand_counts(S))


def test_designate_drives_the_gimbal_rate_from_the_error_counters():
    m = idle_machine()
    rr = RendezvousRadar(m)
    write(m, [rr], CH12, 0o2)                              # enable the error counters
    rr.update(truth(m))
    m.dout[Lay.CDUTCMD, 0] += 100                          # the drive hardware's POUTs...
    m.dout[Lay.CDUSCMD, 0] -= 50                           # ...and MOUTs
    rr.update(truth(m))
    assert rr.error == [100, -50]
    t1 = m.mct
    m.run(mct=int(0.5 * MCT_S))
    rr.update(truth(m))
    dt = (m.mct - t1) / MCT_S
    assert rr.trunnion == pytest.approx(100 * K * dt, rel=1e-9)
    assert rr.shaft == pytest.approx(-50 * K * dt, rel=1e-9)
    assert K == pytest.approx(4.553e-4, rel=1e-3)
    m.run(mct=int(0.5 * MCT_S))
    rr.update(truth(m))
    m.run(mct=int(0.5 * MCT_S))
    assert near(m.mem[Lay.CDUT], hand_counts(rr.trunnion))
    assert near(m.mem[Lay.CDUS], hand_counts(rr.shaft))
    # the counter saturates at +-384 and the rate at 10°/s
    m.dout[Lay.CDUTCMD, 0] += 1000
    rr.update(truth(m))
    assert rr.error[0] == 384
    a0, t0 = rr.trunnion, m.mct
    m.run(mct=int(0.25 * MCT_S))
    rr.update(truth(m))
    assert rr.trunnion - a0 == pytest.approx(math.radians(10) * (m.mct - t0) / MCT_S, rel=1e-9)
    # bit 2 dropped: counters clear, no motion, pulses meanwhile are not counted
    write(m, [rr], CH12, 0)
    assert rr.error == [0, 0]
    a0 = (rr.trunnion, rr.shaft)
    m.dout[Lay.CDUTCMD, 0] += 40
    m.run(mct=int(0.25 * MCT_S))
    rr.update(truth(m))
    assert (rr.trunnion, rr.shaft) == a0
    write(m, [rr], CH12, 0o2)
    rr.update(truth(m))
    assert rr.error == [0, 0]


def test_designate_into_the_beam_then_lock_on():
    m = idle_machine()
    rr = RendezvousRadar(m)
    s5 = (math.sin(math.radians(5)), 0.0, math.cos(math.radians(5)))   # S = 5°, T = 0
    write(m, [rr], CH12, 0o20002)
    rr.update(tr(m, s5))
    m.dout[Lay.CDUSCMD, 0] += 100                          # 100 K = 2.61°/s on the shaft
    for _ in range(15):
        rr.update(tr(m, s5))
        if rr.locked:
            break
        m.run(mct=int(0.1 * MCT_S))
    assert rr.locked
    t_lock = 3.0 / math.degrees(100 * K)                   # within 2° once S >= 3°
    assert abs((m.mct - 10) / MCT_S - t_lock) < 0.2
    assert rr.shaft == pytest.approx(math.radians(5), abs=1e-12)


def test_cdu_flood_gives_rate_pulses_a_second_on_each_counter():
    rate = 6400.0
    m, control = idle_machine(), idle_machine()
    rr = RendezvousRadar(m, cdu_flood=rate)
    steps = np.random.default_rng(5)
    marks = {}

    def serviced(cell):
        q = m.ctrq
        rows = (q[:, Lay.Q_CTR] == cell) & (q[:, Lay.Q_COUNT] > 0)
        return rr.flood_queued[cell] - int(q[rows, Lay.Q_COUNT].sum())

    for name, until in (("a", int(0.5 * MCT_S)), ("b", int(1.5 * MCT_S))):
        # irregular world steps, 1-45 ms: the stream must not depend on them
        world(m, [rr], until, lambda: int(steps.integers(85, 3840)), truth)
        control.run(until_mct=m.mct)
        marks[name] = (m.mct, serviced(Lay.CDUT), serviced(Lay.CDUS),
                       int(m.st[Lay.S_CTR_CYCLES]) - int(control.st[Lay.S_CTR_CYCLES]))
    (ta, ta_t, ta_s, ca), (tb, tb_t, tb_s, cb) = marks["a"], marks["b"]
    secs = (tb - ta) / MCT_S
    for n in (tb_t - ta_t, tb_s - ta_s):
        assert abs(n - rate * secs) <= 8                  # per counter, per second
    assert abs((cb - ca) - 2 * rate * secs) <= 16         # machine time spent on them
    # the alternation keeps the angles where they were
    for cell in (Lay.CDUT, Lay.CDUS):
        assert near(m.mem[cell], 0)
    # and the stream is even, not bursts: 16 pulses in every 2.5 ms (6400/s), give or take
    per = []
    for _ in range(40):
        before = serviced(Lay.CDUT)
        advance(m, [rr], m.mct + round(0.0025 * MCT_S))
        per.append(serviced(Lay.CDUT) - before)
    assert min(per) >= 13 and max(per) <= 19, per
    # and the total queued is the rate times the time to the queue's horizon, fractions kept
    horizon = rr._flood_next - 10
    assert abs(rr.flood_queued[Lay.CDUT] - rate * horizon / MCT_S) <= 1
    # stopping it
    rr.set_flood(0)
    assert rr.next_event() is None


def test_the_cdu_fail_discrete():
    m = idle_machine()
    rr = RendezvousRadar(m)
    assert int(m.chan[CH30]) & 0o100                       # no fail (inverted)
    rr.set_cdu_fail(True)
    assert not int(m.chan[CH30]) & 0o100
    assert int(m.chan[CH30]) & 0o37677 == 0o37677          # other bits untouched


def _locked(seed, m=None):
    m = idle_machine() if m is None else m
    rr = RendezvousRadar(m, rng=None if seed is None else np.random.default_rng(seed))
    write(m, [rr], CH12, 0o20000)
    return m, rr


def test_errors_are_deterministic_for_a_seed():
    out = []
    for seed in (11, 11, 12):
        m, rr = _locked(seed)
        words = []
        for k in range(20):
            rr.update(tr(m, rng_m=(10 + k) * NMI, rdot=-300 * FT))
            words += [rr.read_word(1), rr.read_word(2), *rr.cdu_angles()]
        out.append((tuple(rr.bias), words))
    assert out[0] == out[1]
    assert out[0] != out[2]


def test_error_statistics_match_table_1_3():
    m, rr = _locked(2024)
    n = 4000
    R, rdot = 10 * NMI, -1000 * FT
    rr.update(tr(m, rng_m=R, rdot=rdot))
    rw = np.array([rr.read_word(1) for _ in range(n)]) * RANGCONV - R
    sig_r = (0.01 * R + 5 * FT) / 3                        # "1% ± 5 ft" as 3 sigma
    assert np.std(rw) == pytest.approx(math.hypot(sig_r, RANGCONV / math.sqrt(12)), rel=0.05)
    assert abs(np.mean(rw)) < 4 * sig_r / math.sqrt(n) + RANGCONV / 2
    dw = (np.array([rr.read_word(2) for _ in range(n)]) - 17000) * RDOT_M_S - rdot
    sig_d = (0.01 * abs(rdot) + 1 * FT) / 3                # "1% ± 1 fps"
    assert np.std(dw) == pytest.approx(math.hypot(sig_d, abs(RDOT_M_S) / math.sqrt(12)),
                                       rel=0.05)
    assert abs(np.mean(dw)) < 4 * sig_d / math.sqrt(n) + abs(RDOT_M_S) / 2
    ang = np.array([rr.cdu_angles() for _ in range(n)]) - [rr.trunnion, rr.shaft]
    assert np.std(ang, axis=0) == pytest.approx([0.001, 0.001], rel=0.05)   # 3 mr / 3
    assert np.allclose(np.mean(ang, axis=0), rr.bias, atol=4 * 0.001 / math.sqrt(n))
    # the fixed bias: drawn once per radar, 15 mr max (5 mr sigma, clipped)
    biases = np.array([RendezvousRadar(m, rng=np.random.default_rng(s)).bias
                       for s in range(1500)])
    assert np.abs(biases).max() <= 0.015
    assert np.std(biases) == pytest.approx(0.005, rel=0.06)
    assert np.all(RendezvousRadar(m).bias == 0)


def test_exact_without_rng():
    m, rr = _locked(None)
    rr.update(tr(m, rng_m=12345.6, rdot=-12.3))
    assert {rr.read_word(1) for _ in range(20)} == {round(12345.6 / RANGCONV)}
    assert {rr.read_word(2) for _ in range(20)} == {round(17000 + -12.3 / RDOT_M_S)}


def test_error_statistics_match_an_1_3():
    # AN-1.3 §5.5.2.3 (1 sigma): range noise max(0.33% R, 27 ft), bias 170 ft beyond
    # 50.8 n.mi.; range rate max(0.43% |Rdot|, 0.43 ft/s), bias 0.33 ft/s; LOS noise 1 mr
    # between 5 and 200 n.mi.
    m = idle_machine()
    rr = RendezvousRadar(m, rng=np.random.default_rng(77), errors="an1.3")
    write(m, [rr], CH12, 0o20000)
    n = 4000
    R, rdot = 100 * NMI, -1000 * FT
    rr.update(tr(m, rng_m=R, rdot=rdot))
    assert rr.locked
    lsb = 8 * RANGCONV                                     # beyond 50 n.mi.: high scale
    rw = np.array([rr.read_word(1) for _ in range(n)]) * lsb - R
    sig_r = max(0.0033 * R, 27 * FT)
    assert np.std(rw) == pytest.approx(math.hypot(sig_r, lsb / math.sqrt(12)), rel=0.05)
    assert np.mean(rw) == pytest.approx(rr.range_bias[True], abs=4 * sig_r / math.sqrt(n) + lsb)
    dw = (np.array([rr.read_word(2) for _ in range(n)]) - 17000) * RDOT_M_S - rdot
    sig_d = max(0.0043 * abs(rdot), 0.43 * FT)
    assert np.std(dw) == pytest.approx(math.hypot(sig_d, abs(RDOT_M_S) / math.sqrt(12)),
                                       rel=0.05)
    ang = np.array([rr.cdu_angles() for _ in range(n)]) - [rr.trunnion, rr.shaft]
    assert np.std(ang, axis=0) == pytest.approx([0.001, 0.001], rel=0.05)
    biases = np.array([RendezvousRadar(m, rng=np.random.default_rng(s), errors="an1.3").bias
                       for s in range(1500)])
    assert np.std(biases) == pytest.approx(0.005, rel=0.06)      # 5 mr
    with pytest.raises(ValueError, match="RR errors"):
        RendezvousRadar(m, errors="guess")
