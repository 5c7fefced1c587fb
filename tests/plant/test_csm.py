"""The CSM as a conic target (agc/plant/csm.py)."""

import numpy as np
import pytest

from agc.plant import CSM, MCT_SECONDS, MOON, kepler_propagate

A80 = MOON.radius + 148160.0                      # 1,886,250 m
N80 = np.sqrt(MOON.mu / A80 ** 3)                 # mean motion, rad/s
T80 = 2 * np.pi / N80                             # 7,351.19 s


def test_circular_default_is_80_nmi_on_plus_x():
    csm = CSM.circular()
    r, v = csm.state(0)
    np.testing.assert_array_equal(r, [A80, 0.0, 0.0])
    np.testing.assert_allclose(v, [0.0, np.sqrt(MOON.mu / A80), 0.0], rtol=1e-15)
    assert T80 == pytest.approx(7351.19, abs=0.01)


def test_circular_returns_to_its_start_after_a_period():
    csm = CSM.circular(inclination_rad=2.7, mct0=5000)     # retrograde, like the LPO
    r0, v0 = csm.state(5000)
    n = round(T80 / MCT_SECONDS)
    r1, v1 = csm.state(5000 + n)
    # n MCTs differ from T80 by at most half an MCT: 5.9e-6 s x 1612 m/s = 9.4e-3 m
    assert np.linalg.norm(r1 - r0) < 0.01
    assert np.linalg.norm(v1 - v0) < 1e-5
    # a quarter period on: a quarter turn, r along the initial velocity
    rq, _ = csm.state(5000 + round(T80 / 4 / MCT_SECONDS))
    np.testing.assert_allclose(rq / A80, v0 / np.linalg.norm(v0), atol=1e-8)


@pytest.mark.parametrize("incl", [0.0, 0.5, 2.9])
def test_phase_rotates_the_start_forward(incl):
    phi = 1.1
    csm = CSM.circular(inclination_rad=incl, phase_rad=phi)
    r, v = csm.state(0)
    e1 = np.array([1.0, 0.0, 0.0])
    e2 = np.array([0.0, np.cos(incl), np.sin(incl)])
    speed = np.sqrt(MOON.mu / A80)
    np.testing.assert_allclose(r, A80 * (np.cos(phi) * e1 + np.sin(phi) * e2), atol=1e-8)
    np.testing.assert_allclose(v, speed * (-np.sin(phi) * e1 + np.cos(phi) * e2), atol=1e-11)
    # the phased orbit is the unphased one phi / n seconds later
    ref = CSM.circular(inclination_rad=incl)
    rk, vk = kepler_propagate(*ref.state(0), phi / N80)
    assert np.linalg.norm(rk - r) < 1e-5 and np.linalg.norm(vk - v) < 1e-8


def test_state_is_kepler_propagate_from_mct0():
    r0 = np.array([1.70e6, 3.0e5, -2.0e5])
    v0 = np.array([-250.0, 1500.0, 600.0])
    csm = CSM(r0, v0, mct0=123456)
    for mct in (123456 + 85333 * 600, 123456 - 7 * 85333, 9):
        rk, vk = kepler_propagate(r0, v0, (12 * (mct - 123456)) / 1024000, MOON.mu)
        r, v = csm.state(mct)
        np.testing.assert_array_equal(r, rk)
        np.testing.assert_array_equal(v, vk)
    r, v = csm.state(123456)
    np.testing.assert_array_equal(r, r0)
    # the stored state is not the caller's array
    r0[0] = 0.0
    assert csm.state(123456)[0][0] == 1.70e6


def test_whole_mcts_only():
    with pytest.raises(ValueError):
        CSM.circular().state(1.5)
