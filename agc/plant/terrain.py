"""Terrain: Moon-fixed surface heights along a ground track, and where a ray meets them.

Heights are above the mean radius `moon.radius`, in selenographic axes (x toward lon 0,
lat 0; z north). A terrain is a function of the downrange distance s alone: s is the arc
length (at radius `moon.radius`) from a track origin (lat0, lon0) to a point's projection onto
the great circle through the origin with heading `azimuth` (radians from north, clockwise
toward east). Cross-track the height does not change. Three shapes: flat, a constant slope,
and a piecewise-linear profile held constant beyond its ends.
"""

from dataclasses import dataclass

import numpy as np

from .moon import MOON, Moon

RAY_STEP_FRACTION = 1.0 / 20.0  # march steps are at most this fraction of the altitude ...
RAY_MIN_STEP = 2.0              # ... and at least this many metres
RAY_TOLERANCE = 1e-4            # m, width of the final bracket around the crossing


def _track_axes(lat0: float, lon0: float, azimuth: float):
    """Unit vectors of the track origin and of the track's heading there (selenographic)."""
    cl, sl = np.cos(lat0), np.sin(lat0)
    co, so = np.cos(lon0), np.sin(lon0)
    origin = np.array([cl * co, cl * so, sl])
    east = np.array([-so, co, 0.0])
    north = np.array([-sl * co, -sl * so, cl])
    tangent = np.cos(azimuth) * north + np.sin(azimuth) * east
    return tuple(float(c) for c in origin), tuple(float(c) for c in tangent)


@dataclass(frozen=True)
class Terrain:
    """Terrain heights h(s) (m above moon.radius) along a reference great circle.

    Build with `Terrain.flat`, `Terrain.slope` or `Terrain.profile`. `kind` is "flat",
    "slope" or "profile"; for a slope h = heights[0] + gradient * s, for a profile h is
    interpolated in (distances, heights), for flat h = heights[0].
    """

    moon: Moon
    origin: tuple       # unit vector of the track origin, selenographic
    tangent: tuple      # unit vector of the track heading at the origin
    kind: str
    distances: tuple    # m downrange (profile knots; (0.0,) otherwise)
    heights: tuple      # m above moon.radius
    gradient: float = 0.0

    # -- constructors ---------------------------------------------------------------------

    @classmethod
    def flat(cls, height: float = 0.0, moon: Moon = MOON) -> "Terrain":
        """A sphere of radius moon.radius + height (the track is irrelevant: +x heading +y)."""
        return cls(moon, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), "flat", (0.0,), (float(height),))

    @classmethod
    def slope(cls, lat0: float, lon0: float, azimuth: float, height0: float, gradient: float,
              moon: Moon = MOON) -> "Terrain":
        """h = height0 + gradient * s along the track through (lat0, lon0) heading azimuth."""
        origin, tangent = _track_axes(lat0, lon0, azimuth)
        return cls(moon, origin, tangent, "slope", (0.0,), (float(height0),), float(gradient))

    @classmethod
    def profile(cls, lat0: float, lon0: float, azimuth: float, distances, heights,
                moon: Moon = MOON) -> "Terrain":
        """Piecewise-linear h(s) through (distances[i], heights[i]), constant beyond the ends."""
        d = tuple(float(x) for x in np.asarray(distances, dtype=np.float64).ravel())
        h = tuple(float(x) for x in np.asarray(heights, dtype=np.float64).ravel())
        if len(d) == 0 or len(d) != len(h):
            raise ValueError(f"Terrain.profile: need as many heights as distances, at least "
                             f"one (got {len(d)} distances, {len(h)} heights)")
        if not all(np.isfinite(d)) or not all(np.isfinite(h)):
            raise ValueError("Terrain.profile: distances and heights must be finite")
        for i in range(1, len(d)):
            if not d[i] > d[i - 1]:
                raise ValueError(f"Terrain.profile: distances must be strictly increasing "
                                 f"(distances[{i}] = {d[i]} after {d[i - 1]})")
        origin, tangent = _track_axes(lat0, lon0, azimuth)
        return cls(moon, origin, tangent, "profile", d, h)

    # -- heights --------------------------------------------------------------------------

    @property
    def max_height(self) -> float:
        """An upper bound of h over the whole Moon (s runs over [-pi R, pi R])."""
        if self.kind == "slope":
            return self.heights[0] + abs(self.gradient) * np.pi * self.moon.radius
        return max(self.heights)

    def downrange(self, r_sel) -> float:
        """s (m): arc distance at moon.radius from the origin to r_sel's projection onto the
        track's great circle, positive along the heading, in (-pi R, pi R]."""
        r = np.asarray(r_sel, dtype=np.float64)
        along = float(r @ np.asarray(self.tangent))
        toward = float(r @ np.asarray(self.origin))
        return self.moon.radius * float(np.arctan2(along, toward))

    def height_at(self, s: float) -> float:
        """h (m above moon.radius) at downrange s (m)."""
        if self.kind == "flat":
            return self.heights[0]
        if self.kind == "slope":
            return self.heights[0] + self.gradient * s
        d, h = self.distances, self.heights
        if s <= d[0]:
            return h[0]
        if s >= d[-1]:
            return h[-1]
        i = int(np.searchsorted(d, s, side="right")) - 1   # d[i] <= s < d[i + 1]
        f = (s - d[i]) / (d[i + 1] - d[i])
        return h[i] + f * (h[i + 1] - h[i])

    def height(self, r_sel) -> float:
        """Terrain height (m above moon.radius) under r_sel."""
        if self.kind == "flat":
            return self.heights[0]
        return self.height_at(self.downrange(r_sel))

    def altitude(self, r_sel) -> float:
        """|r| - radius - height: the radial height of r_sel above the terrain (m)."""
        r = np.asarray(r_sel, dtype=np.float64)
        return float(np.sqrt(r @ r)) - self.moon.radius - self.height(r)

    def track_point(self, s: float, above: float = 0.0) -> np.ndarray:
        """The selenographic point on the track at downrange s, `above` m over the terrain."""
        a = s / self.moon.radius
        u = np.cos(a) * np.asarray(self.origin) + np.sin(a) * np.asarray(self.tangent)
        return (self.moon.radius + self.height_at(s) + above) * u

    # -- rays -----------------------------------------------------------------------------

    def ray(self, p_sel, d_sel, max_range: float):
        """Distance (m) along the direction d_sel (normalised here) from p_sel to the first
        crossing of the surface |x| = radius + height(x), or None if there is none within
        max_range or if p_sel is below the surface.

        Marches in steps of max(altitude / 20, 2 m), so no crossing is stepped over where the
        altitude along the ray changes by less than 20 m per metre (terrain slopes below ~19
        near the track), then bisects the bracket to < 0.1 mm. Gives up early once the ray is
        moving outward above the highest terrain.
        """
        p = np.asarray(p_sel, dtype=np.float64)
        d = np.asarray(d_sel, dtype=np.float64)
        d = d / float(np.sqrt(d @ d))
        f0 = self.altitude(p)
        if f0 < 0.0:
            return None
        if f0 == 0.0:
            return 0.0
        top = self.moon.radius + self.max_height
        # Nothing can be hit before the ray reaches the sphere through the highest terrain:
        # start there (for flat terrain that sphere is the surface, and the answer).
        pd, pp = float(p @ d), float(p @ p)
        disc = pd * pd - (pp - top * top)
        if pp > top * top:
            if disc < 0.0 or pd >= 0.0:
                return None                   # misses (or leaves) the highest sphere
            t0 = -pd - float(np.sqrt(disc))
            if t0 > max_range:
                return None
            if self.kind == "flat":
                return t0
        else:
            t0 = 0.0
        t, f = t0, self.altitude(p + t0 * d)
        if f <= 0.0:
            return t0
        while t < max_range:
            x = p + t * d
            if float(x @ d) >= 0.0 and float(np.sqrt(x @ x)) > top:
                return None                   # climbing, and above every hill: no crossing
            t_next = min(t + max(f * RAY_STEP_FRACTION, RAY_MIN_STEP), float(max_range))
            f_next = self.altitude(p + t_next * d)
            if f_next <= 0.0:
                return self._refine(p, d, t, f, t_next, f_next)
            t, f = t_next, f_next
        return None

    def _refine(self, p, d, lo, f_lo, hi, f_hi) -> float:
        """Bisect [lo, hi] (altitude > 0 at lo, <= 0 at hi) to RAY_TOLERANCE, then take the
        secant point inside the last bracket."""
        for _ in range(200):
            if hi - lo <= RAY_TOLERANCE:
                break
            mid = 0.5 * (lo + hi)
            f_mid = self.altitude(p + mid * d)
            if f_mid > 0.0:
                lo, f_lo = mid, f_mid
            else:
                hi, f_hi = mid, f_mid
        if f_lo == f_hi:
            return hi
        return lo + (hi - lo) * f_lo / (f_lo - f_hi)
