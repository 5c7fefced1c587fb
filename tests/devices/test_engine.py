"""The engine interface: channel 11 bits 13/14 ENGINE ON/OFF (REF §6), throttle pulses of
1/BITPERF newtons (Luminary SCALEFAC 0.0797959872 pulses/N), channel 30's inverted arm and
abort inputs."""

import pytest

from agc import layout as Lay
from agc.devices.engine import BITPERF, Engines
from agc.system import LGC

LBF = 4.4482216152605


def _engines(**kw):
    lgc = LGC.demo()
    return lgc.machine, Engines(lgc.machine, **kw)


def test_on_and_off_bits():
    m, e = _engines()
    e.channel_written(Lay.CH_DSALMOUT, 0o10000, 0)
    assert e.burning()
    e.channel_written(Lay.CH_DSALMOUT, 0o30000, 0)       # OFF overrides ON
    assert not e.burning()
    e.channel_written(Lay.CH_DSALMOUT, 0o00002, 0)       # other lamps do nothing
    assert not e.burning()


def test_an_unarmed_engine_does_not_burn():
    m, e = _engines(armed=False)
    e.channel_written(Lay.CH_DSALMOUT, 0o10000, 0)
    assert not e.burning()
    assert m.read_channel(Lay.CH_CHAN30) & 0o4              # inverted: 1 = not armed
    e.press("armed")
    assert e.burning() and not m.read_channel(Lay.CH_CHAN30) & 0o4


def test_inputs_are_inverted_on_channel_30():
    m, e = _engines()
    ch30 = m.read_channel(Lay.CH_CHAN30)
    assert not ch30 & 0o4 and not ch30 & 0o20              # armed, auto throttle present
    assert ch30 & 0o1 and ch30 & 0o10                      # no abort, no abort stage
    e.press("abort")
    assert not m.read_channel(Lay.CH_CHAN30) & 0o1
    e.press("abort", False)
    assert m.read_channel(Lay.CH_CHAN30) & 0o1
    with pytest.raises(ValueError, match="unknown engine input"):
        e.press("launch")


def test_throttle_pulses_move_the_command_from_the_minimum():
    m, e = _engines()
    assert e.thrust_cmd == pytest.approx(1050 * LBF)
    m.dout[Lay.THRUST, 0] += 1123                         # what the drive sent
    e.update()
    # 1050 lbf + 1123 pulses of 12.532 N = 4671 N + 14073 N
    assert e.thrust_cmd == pytest.approx(1050 * LBF + 1123 / BITPERF)
    assert e.thrust_cmd / LBF == pytest.approx(4213.8, abs=0.1)
    m.dout[Lay.THRUST, 0] += 100000                       # far past full throttle
    e.update()
    assert e.thrust_cmd == pytest.approx(10500 * LBF)
    m.dout[Lay.THRUST, 0] -= 200000
    e.update()
    assert e.thrust_cmd == pytest.approx(1050 * LBF)


def test_unknown_engine_is_refused():
    lgc = LGC.demo()
    with pytest.raises(ValueError, match="neither DPS nor APS"):
        Engines(lgc.machine, engine="SPS")


def test_a_gojam_shuts_the_engine_down():
    # REF §4: GOJAM zeroes channel 11, so ENGINE ON drops with it
    m, e = _engines()
    m.chan[Lay.CH_DSALMOUT] = 0o10000
    e.channel_written(Lay.CH_DSALMOUT, 0o10000, 0)
    assert e.burning()
    m.gojam()
    e.update()
    assert not e.burning()


def test_abort_stage_switches_to_the_ascent_engine():
    m, e = _engines(descent_stage_kg=4000.0)
    assert e.engine == "DPS" and not e.staged
    e.press("abort_stage")
    assert e.engine == "APS" and e.staged and e.dropped == 4000.0
    assert not m.read_channel(Lay.CH_CHAN30) & 0o10        # bit 4, inverted: pressed
    e.press("abort_stage", False)
    e.press("abort_stage")                                  # staging happens once
    assert e.dropped == 4000.0
