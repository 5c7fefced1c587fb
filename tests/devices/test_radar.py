"""The radar read (REF §6 channel 13, §5 SHINC/SHANC, §4 RADARUPT; Luminary099 RADAR READ
INITIALIZATION / RADAREAD): the select code picks the radar and datum, the word arrives in
RNRAD as 15 serial counter pulses, MSB first, then RADARUPT, and the activity bit drops.

Also the shared helpers of the radar tests: a machine that idles with interrupts inhibited (so
a requested RADARUPT stays pending to be seen), hand-made truth, a flat-sphere terrain and a
small world loop that honours the devices' next_event / service protocol."""

import numpy as np
import pytest

from agc import layout as Lay
from agc.cpu.machine import Machine
from agc.devices import owners
from agc.devices import lr as lr_mod
from agc.devices import radar as radar_mod
from agc.devices import rr as rr_mod
from agc.devices.radar import RadarInterface
from agc.devices.truth import Truth

CH12, CH13, CH30, CH33 = Lay.CH_CHAN12, Lay.CH_CHAN13, Lay.CH_CHAN30, Lay.CH_CHAN33
MCT_S = 1024000.0 / 12.0               # MCT a second (12 pulses of the 1.024 MHz clock)
FT = 0.3048
NMI = 1852.0
R_MOON = 1737400.0


# --- shared helpers ------------------------------------------------------------------------
def idle_machine() -> Machine:
    """INHINT at 4000, then TCF 4001 forever: requested interrupts stay pending; the hardware
    alarms are off (a TCF-only loop would trip the TC trap)."""
    m = Machine(alarms=0)
    m.load_fixed(0o4000, [0o00004, 0o14001])
    m.power_up()
    m.run(mct=10)
    return m


class Sphere:
    """A flat-sphere terrain stand-in: the surface |x| = radius, no relief."""

    def __init__(self, radius: float = R_MOON):
        self.radius = radius

    def altitude(self, r_sel) -> float:
        return float(np.linalg.norm(r_sel)) - self.radius

    def ray(self, p_sel, d_sel, max_range):
        p = np.asarray(p_sel, float)
        d = np.asarray(d_sel, float)
        d = d / np.linalg.norm(d)
        b = p @ d
        c = p @ p - self.radius ** 2
        disc = b * b - c
        if c < 0 or disc < 0:
            return None
        s = -b - np.sqrt(disc)
        if s < 0 or s > max_range:
            return None
        return float(s)


def truth(m, r=(2.0e6, 0.0, 0.0), v=(0.0, 0.0, 0.0), cbi=None, csel=None, omega=0.0,
          terrain=None, target_r=None, target_v=None) -> Truth:
    return Truth(mct=m.mct, r=np.array(r, float), v=np.array(v, float),
                 cbi=np.eye(3) if cbi is None else np.array(cbi, float), w_body=np.zeros(3),
                 csel=np.eye(3) if csel is None else np.array(csel, float), moon_omega=omega,
                 terrain=terrain,
                 target_r=None if target_r is None else np.array(target_r, float),
                 target_v=None if target_v is None else np.array(target_v, float))


def write(m, devices, ch, value):
    """The LGC writes an output channel: store it, tell the devices that watch it."""
    m.chan[ch] = value & 0o77777
    for d in devices:
        if ch in d.WATCH:
            d.channel_written(ch, int(m.chan[ch]), m.mct)


def advance(m, devices, until):
    """Run the machine to ``until``, stopping at each next_event to service the device."""
    for _ in range(100000):
        events = [e for d in devices if (e := d.next_event()) is not None]
        stop = min([until] + events)
        if stop > m.mct:
            m.run(until_mct=stop)
        for d in devices:
            e = d.next_event()
            if e is not None and e <= m.mct:
                d.service(m.mct)
        if m.mct >= until:
            return
    raise AssertionError("world loop did not converge")


def world(m, devices, until, step_mct, make_truth):
    """World steps of ``step_mct`` (an int or a callable giving the next step): advance, then
    update every device with the truth at the machine's MCT."""
    while m.mct < until:
        step = step_mct() if callable(step_mct) else step_mct
        advance(m, devices, min(until, m.mct + step))
        t = make_truth(m)
        for d in devices:
            d.update(t)


def rnrad_rows(m):
    q = m.ctrq
    rows = (q[:, Lay.Q_CTR] == Lay.RNRAD) & (q[:, Lay.Q_COUNT] > 0)
    order = np.argsort(q[rows, Lay.Q_DUE], kind="stable")
    return q[rows][order]


class FakeRadar:
    """Records the selects it is asked for; the word is a function of the select."""

    def __init__(self, base):
        self.base, self.asked = base, []

    def read_word(self, select):
        self.asked.append(select)
        return self.base + select


READ_MCT = round(0.080 * MCT_S)        # 80 ms = 6826.7 -> 6827 MCT


# --- the tests -----------------------------------------------------------------------------
def test_the_radar_devices_own_disjoint_bits_and_cells():
    from agc.devices import drive, engine

    devs = [owners.DSKY, owners.IMU, rr_mod.OWNS, lr_mod.OWNS, radar_mod.OWNS, engine.OWNS,
            drive.OWNS]
    owners.check(devs)
    assert rr_mod.OWNS.counters == (Lay.CDUT, Lay.CDUS)
    assert rr_mod.OWNS.channels == {CH33: 0o16, CH30: 0o100}       # ch33 bits 2-4, ch30 bit 7
    assert lr_mod.OWNS.channels == {CH33: 0o760}                   # ch33 bits 5-9
    assert radar_mod.OWNS.counters == (Lay.RNRAD,)
    assert RadarInterface.WATCH == (CH13,)
    assert rr_mod.RendezvousRadar.WATCH == (CH12,) and lr_mod.LandingRadar.WATCH == (CH12,)


def test_a_read_shifts_the_word_msb_first_then_radarupt_and_clears_activity():
    m = idle_machine()
    control = idle_machine()
    lr = FakeRadar(0o12340)                        # LR altitude (select 7): word 0o12347
    iface = RadarInterface(m, lr=lr)
    m.mem[Lay.RNRAD] = 0o01234                     # old contents are shifted out
    t0 = m.mct
    write(m, [iface], CH13, 0o17)                  # Luminary: activity + LR altitude
    due = t0 + READ_MCT
    assert iface.next_event() == due - 256
    m.run(until_mct=due - 256)
    control.run(until_mct=m.mct)
    cycles0, ccycles0 = int(m.st[Lay.S_CTR_CYCLES]), int(control.st[Lay.S_CTR_CYCLES])
    iface.service(m.mct)
    assert lr.asked == [7]
    word = 0o12347
    rows = rnrad_rows(m)
    kinds = [int(k) for k in rows[:, Lay.Q_KIND]]
    want = [Lay.SHANC if (word >> (14 - k)) & 1 else Lay.SHINC for k in range(15)]
    assert kinds == want                           # MSB first, SHANC = 1, SHINC = 0
    assert kinds.count(Lay.SHANC) == bin(word).count("1")
    assert iface.next_event() == due
    # not before the due time...
    m.run(until_mct=due - 1)
    control.run(until_mct=m.mct)
    iface.service(m.mct)
    assert Lay.RUPT_RADAR not in m.pending_interrupts
    assert int(m.chan[CH13]) & 0o10
    # ...at it: all 15 pulses in (each one MCT of counter time), RADARUPT, bit 4 down
    assert int(m.st[Lay.S_CTR_CYCLES]) - cycles0 == \
        int(control.st[Lay.S_CTR_CYCLES]) - ccycles0 + 15
    assert int(m.mem[Lay.RNRAD]) == word
    m.run(until_mct=due)
    iface.service(m.mct)
    assert m.pending_interrupts == [Lay.RUPT_RADAR]
    assert iface.rupt_mct == m.mct and due <= m.mct <= due + 10
    assert int(m.chan[CH13]) == 0o07               # select kept, activity cleared
    assert iface.next_event() is None and iface.reads == 1 and iface.last_word == word


def test_select_codes_route_to_the_radars():
    m = idle_machine()
    rr, lr = FakeRadar(0o1000), FakeRadar(0o2000)
    iface = RadarInterface(m, rr=rr, lr=lr)
    for value in (0o11, 0o12, 0o14, 0o15, 0o16, 0o17):    # Luminary's six reads
        write(m, [iface], CH13, value)
        advance(m, [iface], m.mct + READ_MCT + 50)
        sel = value & 7
        assert int(m.mem[Lay.RNRAD]) == (0o2000 if sel & 4 else 0o1000) + sel
        assert not int(m.chan[CH13]) & 0o10
        m.st[Lay.S_RUPTREQ] = 0
    assert rr.asked == [1, 2] and lr.asked == [4, 5, 6, 7]
    # select 0 starts nothing
    write(m, [iface], CH13, 0o10)
    assert iface.next_event() is None


def test_an_absent_radar_reads_zero_and_still_interrupts():
    m = idle_machine()
    iface = RadarInterface(m, lr=FakeRadar(5))     # no RR
    m.mem[Lay.RNRAD] = 0o7777
    write(m, [iface], CH13, 0o11)
    advance(m, [iface], m.mct + READ_MCT + 50)
    assert int(m.mem[Lay.RNRAD]) == 0
    assert m.pending_interrupts == [Lay.RUPT_RADAR]


def test_dropping_activity_or_a_gojam_cancels_the_read_and_resample_rearms():
    m = idle_machine()
    lr = FakeRadar(100)
    iface = RadarInterface(m, lr=lr)
    write(m, [iface], CH13, 0o17)
    m.run(mct=1000)
    write(m, [iface], CH13, 0o07)                  # the program drops bit 4
    assert iface.next_event() is None
    advance(m, [iface], m.mct + READ_MCT + 50)
    assert m.pending_interrupts == []
    # a write with bit 4 set during a read does not restart it
    write(m, [iface], CH13, 0o17)
    due = iface.due
    m.run(mct=500)
    write(m, [iface], CH13, 0o117)                 # e.g. a WOR of bit 7
    assert iface.due == due
    advance(m, [iface], due + 20)
    assert m.pending_interrupts == [Lay.RUPT_RADAR] and iface.reads == 1
    m.st[Lay.S_RUPTREQ] = 0
    # RESAMPLE: bit 4 set again -> another read
    write(m, [iface], CH13, int(m.chan[CH13]) | 0o10)
    assert iface.busy
    m.run(mct=1000)
    m.gojam()                                      # zeroes channel 13
    iface.update(truth(m))
    assert not iface.busy
    advance(m, [iface], m.mct + READ_MCT)
    assert m.pending_interrupts == []


def test_radarupt_waits_for_rnrad_pulses_still_queued():
    m = idle_machine()
    iface = RadarInterface(m, rr=FakeRadar(0o100))
    write(m, [iface], CH13, 0o11)
    due = iface.due
    m.run(until_mct=iface.next_event())
    iface.service(m.mct)                           # the 15 pulses are queued...
    iface.service(due)                             # ...and not yet serviced at "due"
    assert m.pending_interrupts == []
    assert iface.next_event() == due + 16
    advance(m, [iface], due + 40)
    assert m.pending_interrupts == [Lay.RUPT_RADAR]
    assert int(m.mem[Lay.RNRAD]) == 0o101


def test_read_time_is_a_parameter():
    m = idle_machine()
    iface = RadarInterface(m, rr=FakeRadar(1), read_ms=10.0)
    t0 = m.mct
    write(m, [iface], CH13, 0o11)
    assert iface.due == t0 + round(0.010 * MCT_S)


def test_a_full_15_bit_word_arrives_in_rnrad():
    # Luminary RADAREAD reads bit 15 of RNRAD (docs/cpu.md: SHINC/SHANC keep 15 bits)
    m = idle_machine()
    iface = RadarInterface(m, rr=FakeRadar(0o52520))
    write(m, [iface], CH13, 0o12)
    advance(m, [iface], m.mct + READ_MCT + 50)
    assert int(m.mem[Lay.RNRAD]) == 0o52522
