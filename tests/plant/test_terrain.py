"""Terrain heights along a ground track and ray crossings (agc/plant/terrain.py)."""

import numpy as np
import pytest

from agc.plant import MOON, Moon, Terrain

R = MOON.radius


def _sel(lat, lon):
    """Unit vector at selenographic latitude/longitude (x toward lon 0 lat 0, z north)."""
    return np.array([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)])


def _sphere_hit(p, d, rho):
    """First t >= 0 with |p + t d| = rho (d unit), from t^2 + 2 b t + c = 0."""
    b = p @ d
    c = p @ p - rho * rho
    return -b - np.sqrt(b * b - c)


# -- flat ---------------------------------------------------------------------------------

@pytest.mark.parametrize("h", [0.0, -1500.0, 2300.0])
def test_flat_nadir_ray_is_the_altitude(h):
    t = Terrain.flat(h)
    p = (R + h + 15240.0) * _sel(0.2, -0.7)
    assert t.altitude(p) == pytest.approx(15240.0, abs=1e-8)
    hit = t.ray(p, -p, 1e6)
    assert hit == pytest.approx(15240.0, abs=1e-3)


@pytest.mark.parametrize("alt, off_nadir_deg", [(15000.0, 30.0), (148160.0, 10.0),
                                                (3000.0, 75.0), (500.0, 1.0)])
def test_flat_slant_ray_matches_the_sphere(alt, off_nadir_deg):
    h = 120.0
    t = Terrain.flat(h)
    up = _sel(-0.4, 2.9)
    p = (R + h + alt) * up
    side = np.cross(up, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    a = np.radians(off_nadir_deg)
    d = -np.cos(a) * up + np.sin(a) * side
    want = _sphere_hit(p, d, R + h)
    got = t.ray(p, d, 1e7)
    assert got == pytest.approx(want, abs=1e-3)
    # a direction that is not normalised gives the same distance (it is normalised)
    assert t.ray(p, 7.0 * d, 1e7) == pytest.approx(want, abs=1e-3)


def test_ray_none_when_away_beyond_range_or_below():
    t = Terrain.flat(0.0)
    p = (R + 10000.0) * _sel(0.1, 0.3)
    assert t.ray(p, p, 1e9) is None                        # straight up
    assert t.ray(p, -p, 9999.0) is None                    # the ground is 10 km away
    assert t.ray(p, -p, 10000.5) == pytest.approx(10000.0, abs=1e-3)
    # horizontal: the tangent ray never meets a sphere it starts outside of
    horiz = np.cross(p, [0.0, 0.0, 1.0])
    assert t.ray(p, horiz, 1e7) is None
    # already below the surface
    assert t.ray((R - 1.0) * _sel(0.1, 0.3), -p, 1e6) is None
    # a ray that misses the sphere by passing beside it
    up = p / np.linalg.norm(p)
    a = np.arcsin(R / np.linalg.norm(p)) + 1e-3           # just outside the horizon cone
    side = np.cross(up, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    assert t.ray(p, -np.cos(a) * up + np.sin(a) * side, 1e7) is None


# -- slope: downrange and heights ------------------------------------------------------------

def test_downrange_along_the_equator_and_a_meridian():
    east = Terrain.slope(0.0, 0.0, np.pi / 2, 0.0, 0.0)     # the track is the equator, eastward
    north = Terrain.slope(0.0, 0.0, 0.0, 0.0, 0.0)          # the prime meridian, northward
    for beta in (0.01, 1.0, -0.5, 2.5, 3.1, -3.1):
        assert east.downrange(2e6 * _sel(0.0, beta)) == pytest.approx(R * beta, abs=1e-6)
        assert east.downrange(1.8e6 * _sel(0.3, beta)) == pytest.approx(R * beta, abs=1e-6)
        # a meridian through the origin: latitude beta (beyond the pole the longitude flips)
        pt = np.array([np.cos(beta), 0.0, np.sin(beta)])
        assert north.downrange(1.9e6 * pt) == pytest.approx(R * beta, abs=1e-6)


@pytest.mark.parametrize("beta", [0.002, 0.75, -1.2, 2.9, -2.95])
def test_downrange_of_points_turned_along_a_general_track(beta):
    lat0, lon0, az = 0.35, -1.1, np.radians(250.0)
    ter = Terrain.slope(lat0, lon0, az, 400.0, -0.03)
    u0 = _sel(lat0, lon0)
    # the heading: east and north unit vectors at the origin, mixed by the azimuth
    east = np.array([-np.sin(lon0), np.cos(lon0), 0.0])
    north = np.cross(u0, east)
    t0 = np.cos(az) * north + np.sin(az) * east
    normal = np.cross(u0, t0)
    on_track = np.cos(beta) * u0 + np.sin(beta) * t0
    for cross in (0.0, 0.4, -1.0):
        pt = (R + 5000.0) * (np.cos(cross) * on_track + np.sin(cross) * normal)
        assert ter.downrange(pt) == pytest.approx(R * beta, abs=1e-6)
        # the height depends on s only
        assert ter.height(pt) == pytest.approx(400.0 - 0.03 * R * beta, abs=1e-8)
    # and the track points the class builds lie on the same circle
    np.testing.assert_allclose(ter.track_point(R * beta, above=7.0),
                               (R + 400.0 - 0.03 * R * beta + 7.0) * on_track, atol=1e-6)


def test_slope_heights_at_known_points():
    ter = Terrain.slope(0.0, 0.0, np.pi / 2, -200.0, 0.05)   # eastward along the equator
    # 1 km downrange = 1000/R rad of longitude
    assert ter.height(R * _sel(0.0, 1000.0 / R)) == pytest.approx(-150.0, abs=1e-9)
    assert ter.height(R * _sel(0.0, -4000.0 / R)) == pytest.approx(-400.0, abs=1e-9)
    p = (R + 900.0) * _sel(0.0, 2000.0 / R)
    assert ter.altitude(p) == pytest.approx(900.0 - (-200.0 + 100.0), abs=1e-8)


# -- profile --------------------------------------------------------------------------------

def test_profile_interpolates_and_holds_its_ends():
    ter = Terrain.profile(0.0, 0.0, np.pi / 2, [-1000.0, 0.0, 3000.0, 3500.0],
                          [50.0, 0.0, 300.0, 250.0])
    at = lambda s: ter.height(R * _sel(0.0, s / R))
    assert at(-5000.0) == pytest.approx(50.0, abs=1e-9)      # held before the first knot
    assert at(-500.0) == pytest.approx(25.0, abs=1e-9)
    assert at(0.0) == pytest.approx(0.0, abs=1e-9)
    assert at(1000.0) == pytest.approx(100.0, abs=1e-9)
    assert at(3250.0) == pytest.approx(275.0, abs=1e-9)
    assert at(9000.0) == pytest.approx(250.0, abs=1e-9)      # held after the last knot
    assert ter.max_height == 300.0


@pytest.mark.parametrize("d, h", [([0.0, 0.0], [1.0, 2.0]), ([5.0, 3.0], [0.0, 0.0]),
                                  ([0.0, 1.0, 2.0], [0.0, 1.0]), ([], [])])
def test_bad_profile_is_refused(d, h):
    with pytest.raises(ValueError, match="Terrain.profile"):
        Terrain.profile(0.0, 0.0, 0.0, d, h)


# -- rays on sloping ground ----------------------------------------------------------------------

def test_slope_nadir_ray_is_exact():
    # a radial ray keeps its downrange s, so it meets the ground at height h0 + g s exactly
    ter = Terrain.slope(0.0, 0.0, np.pi / 2, 100.0, 0.1)
    s0, above = 2500.0, 1200.0
    p = (R + 100.0 + 0.1 * s0 + above) * _sel(0.0, s0 / R)
    assert ter.ray(p, -p, 1e5) == pytest.approx(above, abs=1e-3)


@pytest.mark.parametrize("dirn", [(-1.0, 0.3, 0.0), (-1.0, -0.8, 0.2), (-0.5, 0.1, -0.6)])
def test_slope_ray_reaches_a_chosen_ground_point(dirn):
    """Aim at a known ground point X from the point L metres back along d: the crossing is at
    L (provided the ray stays above ground until X; the slope is gentle and the ray steep)."""
    lat0, lon0, az = -0.2, 0.6, np.radians(30.0)
    ter = Terrain.slope(lat0, lon0, az, 100.0, 0.08)
    u0 = _sel(lat0, lon0)
    east = np.array([-np.sin(lon0), np.cos(lon0), 0.0])
    north = np.cross(u0, east)
    t0 = np.cos(az) * north + np.sin(az) * east
    s1 = 6000.0
    up = np.cos(s1 / R) * u0 + np.sin(s1 / R) * t0
    x = (R + 100.0 + 0.08 * s1) * up
    # local frame at X: up, along-track, cross-track
    along = -np.sin(s1 / R) * u0 + np.cos(s1 / R) * t0
    cross = np.cross(up, along)
    d = dirn[0] * up + dirn[1] * along + dirn[2] * cross
    d /= np.linalg.norm(d)
    length = 2345.0
    p = x - length * d
    assert ter.altitude(p) > 0
    assert ter.ray(p, d, 1e5) == pytest.approx(length, abs=1e-3)


def test_slant_ray_onto_a_slope_small_region():
    """Small-region check: in a local plane at the origin (x downrange, z up), the ray
    z = H - t cos a, x = t sin a meets z = g x - x^2/(2R) (the sphere's drop). Neglected terms
    are of order g x^2 / R (the height is radial, not vertical) ~ 2 cm here; tolerance 5 cm."""
    g, big_h, a = 0.1, 1000.0, np.radians(30.0)
    ter = Terrain.slope(0.0, 0.0, np.pi / 2, 0.0, g)
    p = (R + big_h) * np.array([1.0, 0.0, 0.0])
    d = np.array([-np.cos(a), np.sin(a), 0.0])
    # H - t cos a = g t sin a - t^2 sin^2 a / (2R): (sin^2 a / 2R) t^2 - (cos a + g sin a) t + H = 0
    qa, qb = np.sin(a) ** 2 / (2 * R), -(np.cos(a) + g * np.sin(a))
    want = (-qb - np.sqrt(qb * qb - 4 * qa * big_h)) / (2 * qa)
    got = ter.ray(p, d, 1e5)
    assert got == pytest.approx(want, abs=0.05)
    # the flat-plane answer without the drop is 0.09 m shorter: the test sees the curvature
    assert got - big_h / (np.cos(a) + g * np.sin(a)) > 0.05


def test_profile_ray_first_crossing_is_the_ridge():
    """A ridge 900 m high at s = 2 km, ground at 0 elsewhere; a shallow ray from 1 km up
    aimed past the ridge hits its near face, not the plain beyond."""
    ter = Terrain.profile(0.0, 0.0, np.pi / 2, [0.0, 1500.0, 2000.0, 2500.0],
                          [0.0, 0.0, 900.0, 0.0])
    x = ter.track_point(1900.0)                           # on the near face, h = 720 m
    assert ter.height(x) == pytest.approx(720.0, abs=1e-6)
    p = ter.track_point(0.0, above=1000.0)
    d = (x - p) / np.linalg.norm(x - p)
    assert ter.ray(p, d, 1e5) == pytest.approx(np.linalg.norm(x - p), abs=1e-3)
    # the same ray over flat ground would go on to the plain near s = 7 km
    assert Terrain.flat(0.0).ray(p, d, 1e5) > 6000.0


def test_other_moon_radius():
    small = Moon(radius=1.0e6)
    ter = Terrain.flat(10.0, moon=small)
    p = np.array([1.0e6 + 510.0, 0.0, 0.0])
    assert ter.altitude(p) == pytest.approx(500.0, abs=1e-9)
    assert ter.ray(p, [-1.0, 0.0, 0.0], 1e4) == pytest.approx(500.0, abs=1e-3)
