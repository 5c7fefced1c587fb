"""Device ownership of input bits and counters (issue 6: two devices owning the same bit is
an error at start)."""

import pytest

from agc import layout as Lay
from agc.devices.owners import DSKY, IMU, DeviceConflict, Owns, check


def test_the_packages_devices_do_not_overlap():
    from agc.devices import drive, engine, imu, lr, radar, rr

    assert imu.OWNS is IMU
    check([DSKY, imu.OWNS, engine.OWNS, rr.OWNS, lr.OWNS, radar.OWNS, drive.OWNS])


def test_a_shared_channel_bit_is_an_error_naming_both():
    other = Owns("HANDCONTROLLER", {Lay.CH_CHAN32: 0o30000})   # bit 14 is the DSKY's PRO
    with pytest.raises(DeviceConflict, match="channel 32 bit 14: driven by both DSKY and HAND"):
        check([DSKY, IMU, other])


def test_a_shared_counter_is_an_error_naming_it():
    rr = Owns("RR", {}, (Lay.CDUT, Lay.CDUS, Lay.CDUX))
    with pytest.raises(DeviceConflict, match="counter CDUX: driven by both IMU and RR"):
        check([IMU, rr])
