"""The output-counter drive (REF §5 DINC, §6 channel 14): a drive bit empties its counter one
DINC at a time, POUT for a positive count and MOUT for a negative one, ends with ZOUT and
clears the bit; about 3,200 pulses a second (Luminary FRATE: 32 a centisecond)."""

from agc import layout as Lay
from agc.devices.drive import DRIVES, INTERVAL, OutputDrive, magnitude
from agc.system import LGC


def _start(value, bit=0o10, ctr=Lay.THRUST):
    lgc = LGC.demo()                       # any rope: this is hardware
    m = lgc.machine
    drive = OutputDrive(m)
    m.mem[ctr] = value
    m.chan[Lay.CH_CHAN14] |= bit
    drive.channel_written(Lay.CH_CHAN14, int(m.chan[Lay.CH_CHAN14]), m.mct)
    return lgc, m, drive


def test_the_table_is_channel_14_of_the_reference():
    # REF §6: 4 thrust drive, 10 gyro activity, 11 drive CDU S, 12 T, 13 Z, 14 Y, 15 X
    assert DRIVES[1 << 3] == Lay.THRUST and DRIVES[1 << 9] == Lay.GYROCMD
    assert [DRIVES[1 << b] for b in (10, 11, 12, 13, 14)] == [
        Lay.CDUSCMD, Lay.CDUTCMD, Lay.CDUZCMD, Lay.CDUYCMD, Lay.CDUXCMD]
    assert magnitude(0o00144) == 100 and magnitude(0o77633) == 100
    assert magnitude(0) == 0 and magnitude(0o77777) == 0


def test_a_positive_count_goes_out_as_pouts_then_the_bit_clears():
    lgc, m, drive = _start(100)
    t0 = m.mct
    lgc.run(mct=100 * (INTERVAL + 10))
    drive.poll()
    assert int(m.dout[Lay.THRUST, 0]) == 100          # net POUT - MOUT
    assert int(m.dout[Lay.THRUST, 1]) == 1            # the train ends with one ZOUT
    assert int(m.mem[Lay.THRUST]) in (0, 0o77777)      # the adder's +1 - 1 is -0
    assert not m.chan[Lay.CH_CHAN14] & 0o10           # the hardware ended the train
    assert not drive.active
    # the rate: one pulse every INTERVAL + 1 MCT at best, so not faster than 3,300/s
    assert m.mct - t0 >= 100 * (INTERVAL + 1)


def test_a_negative_count_goes_out_as_mouts():
    lgc, m, drive = _start(0o77777 ^ 50)              # -50 in ones' complement
    lgc.run(mct=60 * (INTERVAL + 10))
    drive.poll()
    assert int(m.dout[Lay.THRUST, 0]) == -50
    assert int(m.mem[Lay.THRUST]) in (0, 0o77777)


def test_a_refill_before_zero_keeps_the_train_going():
    lgc, m, drive = _start(40)
    lgc.run(mct=10 * (INTERVAL + 3))
    sent = int(m.dout[Lay.THRUST, 0])
    assert 0 < sent < 40
    m.mem[Lay.THRUST] = int(m.mem[Lay.THRUST]) + 30   # Luminary adds to GYROCMD mid-train
    for _ in range(10):                               # the world polls after each slice
        lgc.run(mct=10 * (INTERVAL + 10))
        drive.poll()
    assert int(m.dout[Lay.THRUST, 0]) == 70
    assert not m.chan[Lay.CH_CHAN14] & 0o10


def test_clearing_the_bit_stops_the_train():
    lgc, m, drive = _start(200)
    lgc.run(mct=20 * (INTERVAL + 3))
    m.chan[Lay.CH_CHAN14] &= ~0o10
    drive.poll()
    sent = int(m.dout[Lay.THRUST, 0])
    lgc.run(mct=200 * (INTERVAL + 10))
    assert int(m.dout[Lay.THRUST, 0]) == sent < 200
