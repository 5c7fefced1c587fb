"""The LM's flight: translation, attitude, mass and the two main engines.

`LMPlant.advance` steps an `LMState` by a whole number of MCTs: translation, mass and the
engine's actual thrust by classic RK4 in the Moon-centred inertial frame (gravity exactly as
`CoastIntegrator` has it), attitude by exact constant-rate rotation of a quaternion, the body
rate set once per substep by a simple rate-limited control model (`AttitudeControl`) that
stands in for the LM's control system until the RCS is modelled. It returns the new state and
the velocity the thrust alone gave (what ideal accelerometers sense), in inertial axes.

Conventions: body +X is the thrust axis (R-446 4.6); `q` is a unit quaternion, scalar first,
giving the inertial->body direction-cosine matrix `cbi` (v_body = cbi @ v_inertial); body
rates `w` are in body axes.
"""

from dataclasses import dataclass

import numpy as np

from .moon import MOON, Moon
from .orbit import MCT_PER_SECOND_APPROX, CoastIntegrator, mct_to_seconds

LBF = 4.4482216152605    # N per pound-force (1 lbm x 9.80665 m/s^2, exact)
G0 = 9.80665             # m/s^2, standard gravity: Isp (s) x G0 = exhaust velocity
THRUST_CUTOFF_N = 1e-3   # after shutdown, a decaying thrust below this is set to exactly 0
BURN_STEP_MCT = 853      # 0.00999609 s: the substep while an engine burns or control acts


# -- quaternions (scalar first) ------------------------------------------------------------

def _qmul(a, b) -> np.ndarray:
    """Hamilton product a * b."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return np.array([a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
                     a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
                     a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
                     a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0])


def _qconj(q) -> np.ndarray:
    return np.array([q[0], -q[1], -q[2], -q[3]])


def _unit(q) -> np.ndarray:
    return q / float(np.sqrt(q @ q))


def _qexp(phi) -> np.ndarray:
    """The unit quaternion of the rotation vector phi (angle |phi| about phi/|phi|)."""
    theta = float(np.sqrt(phi @ phi))
    if theta == 0.0:
        return np.array([1.0, 0.0, 0.0, 0.0])
    k = np.sin(0.5 * theta) / theta
    return np.array([np.cos(0.5 * theta), k * phi[0], k * phi[1], k * phi[2]])


def _qlog(q) -> np.ndarray:
    """The rotation vector (|.| <= pi) of the unit quaternion q, the shorter way round."""
    if q[0] < 0.0:
        q = -q
    vec = q[1:]
    s = float(np.sqrt(vec @ vec))
    if s == 0.0:
        return np.zeros(3)
    return (2.0 * float(np.arctan2(s, q[0])) / s) * vec


def dcm_from_quat(q) -> np.ndarray:
    """The inertial->body DCM cbi of the unit quaternion q = (q0, q1, q2, q3), scalar first.

    q describes the body frame as the inertial frame turned by the angle a about the unit
    axis n, q = (cos a/2, n sin a/2); the body axes in inertial components are the columns of
    the rotation matrix R(q), and cbi = R(q)^T, so the rows of cbi are the body axes.
    """
    w, x, y, z = (float(c) for c in q)
    return np.array([
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)],
        [2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x)],
        [2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y)],
    ])


def quat_from_dcm(cbi) -> np.ndarray:
    """The unit quaternion (scalar first, q0 >= 0) of an inertial->body DCM (inverse of
    dcm_from_quat), by the largest of the four squared components (Shepperd's choice)."""
    m = np.asarray(cbi, dtype=np.float64).T        # R = cbi^T: body axes as columns
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    pick = int(np.argmax([tr, m[0, 0], m[1, 1], m[2, 2]]))
    if pick == 0:
        w = 0.5 * np.sqrt(1.0 + tr)
        f = 0.25 / w
        q = np.array([w, (m[2, 1] - m[1, 2]) * f, (m[0, 2] - m[2, 0]) * f,
                      (m[1, 0] - m[0, 1]) * f])
    elif pick == 1:
        x = 0.5 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        f = 0.25 / x
        q = np.array([(m[2, 1] - m[1, 2]) * f, x, (m[0, 1] + m[1, 0]) * f,
                      (m[0, 2] + m[2, 0]) * f])
    elif pick == 2:
        y = 0.5 * np.sqrt(1.0 - m[0, 0] + m[1, 1] - m[2, 2])
        f = 0.25 / y
        q = np.array([(m[0, 2] - m[2, 0]) * f, (m[0, 1] + m[1, 0]) * f, y,
                      (m[1, 2] + m[2, 1]) * f])
    else:
        z = 0.5 * np.sqrt(1.0 - m[0, 0] - m[1, 1] + m[2, 2])
        f = 0.25 / z
        q = np.array([(m[1, 0] - m[0, 1]) * f, (m[0, 2] + m[2, 0]) * f,
                      (m[1, 2] + m[2, 1]) * f, z])
    if q[0] < 0.0:
        q = -q
    return _unit(q)


def _body_x(q) -> np.ndarray:
    """Body +X (the thrust axis) in inertial components: the first row of cbi."""
    w, x, y, z = q
    return np.array([1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)])


# -- engines ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Engine:
    """A rocket engine: thrust limits (N), an Isp table ((thrust N, Isp s), ... ascending in
    thrust, linearly interpolated, held beyond the ends), the time constant (s) of the actual
    thrust's first-order lag toward the command, and whether it can be throttled."""

    name: str
    max_thrust: float
    min_thrust: float
    isp_table: tuple
    lag_s: float
    throttleable: bool = True

    def __post_init__(self):
        table = tuple((float(f), float(i)) for f, i in self.isp_table)
        if not table or any(b[0] <= a[0] for a, b in zip(table, table[1:])):
            raise ValueError(f"Engine {self.name}: isp_table needs thrusts strictly increasing")
        if not 0.0 <= self.min_thrust <= self.max_thrust or not self.lag_s > 0.0:
            raise ValueError(f"Engine {self.name}: need 0 <= min_thrust <= max_thrust, lag_s > 0")
        object.__setattr__(self, "isp_table", table)

    def isp(self, thrust: float) -> float:
        """Specific impulse (s) at thrust (N)."""
        table = self.isp_table
        if thrust <= table[0][0]:
            return table[0][1]
        for (f0, i0), (f1, i1) in zip(table, table[1:]):
            if thrust <= f1:
                return i0 + (thrust - f0) / (f1 - f0) * (i1 - i0)
        return table[-1][1]

    def mdot(self, thrust: float) -> float:
        """Propellant flow (kg/s) at thrust (N): thrust / (Isp G0)."""
        return thrust / (self.isp(thrust) * G0)

    def command(self, on: bool, thrust_cmd: float = 0.0) -> float:
        """The thrust (N) the engine is driven toward: 0 when off; max when on and fixed;
        thrust_cmd clamped to [min_thrust, max_thrust] when on and throttleable."""
        if not on:
            return 0.0
        if not self.throttleable:
            return float(self.max_thrust)
        return float(min(max(float(thrust_cmd), self.min_thrust), self.max_thrust))


# Descent engine: throttleable 1050-10,500 lbf (R-446 ch. 4, 4.2.2); Isp vs thrust from
# AN-1.3 5.5 (LM-3 data: 11.5 %, 25 %, 40 %, FTP); lag 0.2 s = Luminary's THROTLAG (20 cs,
# "empirically determined throttle lag time").
DPS = Engine("DPS", max_thrust=10500.0 * LBF, min_thrust=1050.0 * LBF,
             isp_table=((1197.0 * LBF, 289.7), (2645.0 * LBF, 293.5),
                        (4214.0 * LBF, 295.0), (9903.0 * LBF, 301.8)),
             lag_s=0.2, throttleable=True)

# Ascent engine: fixed 3463 lbf, Isp 309.3 s (AN-1.3 5.5); the 0.05 s lag is our choice.
APS = Engine("APS", max_thrust=3463.0 * LBF, min_thrust=3463.0 * LBF,
             isp_table=((3463.0 * LBF, 309.3),), lag_s=0.086, throttleable=False)


# -- state and control -------------------------------------------------------------------------

def _vec(x, n: int, what: str) -> np.ndarray:
    a = np.array(x, dtype=np.float64).reshape(-1)
    if a.shape != (n,):
        raise ValueError(f"LMState.{what} must have {n} components")
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class LMState:
    """The LM at MCT count mct: inertial position r (m) and velocity v (m/s); attitude q (unit
    quaternion, scalar first, inertial->body); body rates w (rad/s, body axes); mass (kg);
    the engine's actual thrust (N, along body +X). Arrays are copied and read-only."""

    mct: int
    r: np.ndarray
    v: np.ndarray
    q: np.ndarray
    w: np.ndarray
    mass: float
    thrust: float = 0.0

    def __post_init__(self):
        if int(self.mct) != self.mct:
            raise ValueError("LMState.mct must be a whole number of MCTs")
        object.__setattr__(self, "mct", int(self.mct))
        object.__setattr__(self, "r", _vec(self.r, 3, "r"))
        object.__setattr__(self, "v", _vec(self.v, 3, "v"))
        object.__setattr__(self, "q", _vec(self.q, 4, "q"))
        object.__setattr__(self, "w", _vec(self.w, 3, "w"))
        object.__setattr__(self, "mass", float(self.mass))
        object.__setattr__(self, "thrust", float(self.thrust))

    @property
    def cbi(self) -> np.ndarray:
        """Inertial->body DCM: v_body = cbi @ v_inertial."""
        return dcm_from_quat(self.q)

    @property
    def thrust_axis(self) -> np.ndarray:
        """Body +X in inertial components."""
        return _body_x(self.q)


@dataclass(frozen=True)
class AttitudeControl:
    """A rate-limited stand-in for the LM's attitude control: from the attitude error e (body
    axes, rad; rotation vector from the present to the desired attitude) the commanded rate is
    w_c = gain * e, its magnitude clamped to max_rate; the body rate moves toward w_c by at
    most max_accel * h in a step of h seconds (a limit on the magnitude of the change)."""

    gain: float = 1.0                       # 1/s
    max_rate: float = float(np.radians(10.0))   # rad/s
    max_accel: float = float(np.radians(5.0))   # rad/s^2

    def commanded_rate(self, e) -> np.ndarray:
        wc = self.gain * np.asarray(e, dtype=np.float64)
        n = float(np.sqrt(wc @ wc))
        if n > self.max_rate:
            wc = (self.max_rate / n) * wc
        return wc

    def update(self, w, e, h: float) -> np.ndarray:
        """The body rate after a step of h seconds from rate w with error e."""
        w = np.asarray(w, dtype=np.float64)
        dw = self.commanded_rate(e) - w
        n = float(np.sqrt(dw @ dw))
        lim = self.max_accel * h
        if n > lim:
            dw = (lim / n) * dw
        return w + dw


# -- the plant --------------------------------------------------------------------------------

class LMPlant:
    """The LM's equations of motion on the MCT clock.

    Coasting (no thrust, engine off, no attitude control) it steps step_mct MCTs at a time
    with the same RK4 arithmetic as CoastIntegrator (bit-identical translation); while the
    engine is on, the thrust is nonzero or attitude control is acting it steps burn_step_mct.
    """

    def __init__(self, moon: Moon = MOON, harmonics: bool = True, epoch_angle: float = 0.0,
                 step_mct: int = MCT_PER_SECOND_APPROX, burn_step_mct: int = BURN_STEP_MCT,
                 control: AttitudeControl = AttitudeControl()):
        if int(burn_step_mct) != burn_step_mct or burn_step_mct <= 0:
            raise ValueError("burn_step_mct must be a positive whole number of MCTs")
        self._coast = CoastIntegrator(moon, harmonics, step_mct, epoch_angle)
        self.moon = moon
        self.harmonics = harmonics
        self.epoch_angle = epoch_angle
        self.step_mct = self._coast.step_mct
        self.burn_step_mct = int(burn_step_mct)
        self.control = control

    def gravity(self, r_in, t_s: float) -> np.ndarray:
        """Gravitational acceleration (m/s^2, inertial) at r_in at t_s seconds."""
        return self._coast.acceleration(r_in, t_s)

    # one coast step: CoastIntegrator's own, so an unpowered LM flies exactly its orbit
    def _rk4_coast(self, r, v, t, h):
        return self._coast._rk4(r, v, t, h)

    # one powered step of (r, v, m, F) and the sensed velocity; x0, xm, x1 are the thrust
    # axis (inertial) at the step's start, middle and end
    def _rk4_powered(self, r, v, m, f, t, h, engine, f_cmd, x0, xm, x1):
        acc = self._coast.acceleration
        tau = engine.lag_s
        mdot = engine.mdot
        hh = 0.5 * h

        b1 = (f / m) * x0
        a1 = acc(r, t) + b1
        dm1, df1 = -mdot(f), (f_cmd - f) / tau
        r2, v2, m2, f2 = r + hh * v, v + hh * a1, m + hh * dm1, f + hh * df1

        b2 = (f2 / m2) * xm
        a2 = acc(r2, t + hh) + b2
        dm2, df2 = -mdot(f2), (f_cmd - f2) / tau
        r3, v3, m3, f3 = r + hh * v2, v + hh * a2, m + hh * dm2, f + hh * df2

        b3 = (f3 / m3) * xm
        a3 = acc(r3, t + hh) + b3
        dm3, df3 = -mdot(f3), (f_cmd - f3) / tau
        r4, v4, m4, f4 = r + h * v3, v + h * a3, m + h * dm3, f + h * df3

        b4 = (f4 / m4) * x1
        a4 = acc(r4, t + h) + b4
        dm4, df4 = -mdot(f4), (f_cmd - f4) / tau

        k = h / 6.0
        return (r + k * (v + 2.0 * v2 + 2.0 * v3 + v4),
                v + k * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
                m + k * (dm1 + 2.0 * dm2 + 2.0 * dm3 + dm4),
                f + k * (df1 + 2.0 * df2 + 2.0 * df3 + df4),
                k * (b1 + 2.0 * b2 + 2.0 * b3 + b4))

    def advance(self, state: LMState, n_mct: int, *, engine: Engine | None = None,
                on: bool = False, thrust_cmd: float = 0.0, att_error=None, att_target=None):
        """(state n_mct MCTs later, dv_sensed): dv_sensed (m/s, inertial) is the integral of
        the thrust acceleration over the call.

        engine/on/thrust_cmd: the engine, whether it is on, the commanded thrust (N; clamped
        by `Engine.command`). att_error: attitude error (rotation vector, body axes, rad) at
        the call's start; it fixes a desired attitude for the whole call, and the error is
        taken afresh from it at every substep. att_target: the desired attitude directly (a
        quaternion, inertial->body), for runs split across calls. Neither: the body rate is
        held (free rotation at constant w).
        """
        if int(n_mct) != n_mct or n_mct < 0:
            raise ValueError("n_mct must be a non-negative whole number")
        if att_error is not None and att_target is not None:
            raise ValueError("give att_error or att_target, not both")
        r = np.array(state.r, dtype=np.float64)
        v = np.array(state.v, dtype=np.float64)
        q = np.array(state.q, dtype=np.float64)
        w = np.array(state.w, dtype=np.float64)
        m, f = float(state.mass), float(state.thrust)
        if engine is None and (on or f != 0.0):
            raise ValueError("LMPlant.advance: the engine is on or thrusting; name the engine")
        f_cmd = engine.command(on, thrust_cmd) if engine is not None else 0.0
        if engine is not None and (f_cmd != 0.0 or f != 0.0):
            if mct_to_seconds(self.burn_step_mct) > engine.lag_s:
                raise ValueError(f"burn step longer than the {engine.name} lag")
        if att_error is not None:
            q_d = _unit(_qmul(q, _qexp(np.asarray(att_error, dtype=np.float64))))
        elif att_target is not None:
            q_d = _unit(np.array(att_target, dtype=np.float64))
        else:
            q_d = None

        dv = np.zeros(3)
        mct, end = int(state.mct), int(state.mct) + int(n_mct)
        while mct < end:
            powered = f != 0.0 or f_cmd != 0.0
            fine = powered or q_d is not None
            n = min(self.burn_step_mct if fine else self.step_mct, end - mct)
            t, h = mct_to_seconds(mct), mct_to_seconds(n)
            if q_d is not None:
                w = self.control.update(w, _qlog(_qmul(_qconj(q), q_d)), h)
            spinning = bool(w.any())
            q1 = _unit(_qmul(q, _qexp(w * h))) if spinning else q
            if powered:
                qm = _unit(_qmul(q, _qexp(w * (0.5 * h)))) if spinning else q
                r, v, m, f, ddv = self._rk4_powered(r, v, m, f, t, h, engine, f_cmd,
                                                    _body_x(q), _body_x(qm), _body_x(q1))
                dv = dv + ddv
                if f_cmd == 0.0 and abs(f) < THRUST_CUTOFF_N:
                    f = 0.0
            else:
                r, v = self._rk4_coast(r, v, t, h)
            q = q1
            mct += n
        return LMState(mct, r, v, q, w, m, f), dv
