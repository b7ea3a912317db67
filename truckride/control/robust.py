"""PID, H∞, PID-H∞, PID-double-H∞ (thesis §4.5–4.6) and the clipped-optimal LQR.

All are designed as *active* force laws on the linear quarter car and made semi-active by the
ECU's projection (:func:`truckride.control.constraint.semi_active_clip`), the "clipped-optimal"
construction of Karnopp (1974) / Tseng & Hedrick (1994). Stability of the clipped loop needs no
proof by the linear design: the damper only dissipates, so the energy of the passive quarter
car cannot grow; the linear (unclipped) closed loop is checked by :func:`design_hinf`.

Generalised plant of the H∞ designs (:func:`quarter_car_hinf_plant`)
--------------------------------------------------------------------
States ``[x1 - x2, ẋ1, x2 - x_r, ẋ2]`` (extension, body velocity, tire deflection, wheel
velocity) of the Table 4.2 quarter car with the damper's least damping ``c_min`` always present
and the control ``u`` [N] the tension added to it. Exogenous inputs ``w = [ẋ_r, n_1, n_2]``:
the road velocity [m/s] (white for ISO 8608 roads with ``w = 2``) and unit sensor noises.
Performance outputs, each divided by a "tolerated" size so that 1 means "as bad as allowed":

=============  ========================================  ===========================
``z_acc``      ``ẍ1 / a_tol``                              body acceleration (comfort)
``z_travel``   ``(x1 - x2) / d_tol``                       suspension travel
``z_tire``     ``k_t (x2 - x_r) / F_tol``                  dynamic tire load (holding)
``z_u``        ``u / u_tol``                               actuator force
=============  ========================================  ===========================

Measurements ``y = [x1 - x2 + σ_d n_1, ẋ1 + σ_v n_2]``: the height sensor and the integrated
body accelerometer of :class:`truckride.control.sensors.SensorModel`. :data:`RIDE_WEIGHTS`
(controller ``K1``: comfort) and :data:`HOLDING_WEIGHTS` (``K2``: road holding) are our
documented choices; the thesis (Appendix F) gives no numbers. ``control.hinfsyn`` (SLICOT
SB10AD) returns the γ-suboptimal central controller; it is discretised by Tustin's rule at
the control rate.

Each controller's arithmetic is its scalar function in :mod:`truckride.control.kernels` (shared
with the compiled ECU); the classes design, discretise and pack (PID-H∞ and PID-double-H∞: a
weighted sum of their terms' functions).

PID and Table 4.4
-----------------
Thesis eq. 4.39 with the body acceleration fed back (set point 0, "from the output the
acceleration is sent back as feedback", §4.5): ``u = K_P ẍ1 + K_I ∫ẍ1 + K_D d ẍ1/dt``. The
error is taken as measurement minus set point so that non-negative gains (as the thesis
requires) act against the motion; the integral of the acceleration is the body velocity, so
``K_I`` is a skyhook gain [N s/m] (Table 4.4: 16000 and 206855 N s/m, far above ``c_max``:
the PID then mostly saturates the damper, as the thesis' settings imply), ``K_P`` a mass
[kg] and ``K_D`` [kg s]. The ECU's integrator is leaky (0.05 Hz) and the derivative filtered
(30 Hz). Table 4.4: PID-H∞ ``K_P, K_I, K_D = 100, 16000, 1``, ``α = 0.5`` (eq. 4.40);
PID-double-H∞ ``500, 206854.87, 10``, ``α = β = 0.45`` (eq. 4.41).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from truckride._validate import positive
from truckride.control.base import check_gain, check_weight
from truckride.control.kernels import KernelLaw
from truckride.errors import InputError
from truckride.params import QuarterCarParams, load_quarter_car

__all__ = [
    "HinfWeights",
    "RIDE_WEIGHTS",
    "HOLDING_WEIGHTS",
    "HinfDesign",
    "quarter_car_hinf_plant",
    "design_hinf",
    "PID",
    "Hinf",
    "PIDHinf",
    "PIDDoubleHinf",
    "ClippedLQR",
    "lqr_gain",
    "TABLE_4_4",
    "RCOND_MIN",
]

#: Thesis Table 4.4 (gains and weights of the robust controllers).
TABLE_4_4 = {
    "pid-hinf": {"kp": 100.0, "ki": 16000.0, "kd": 1.0, "alpha": 0.5},
    "pid-double-hinf": {"kp": 500.0, "ki": 206854.87, "kd": 10.0, "alpha": 0.45, "beta": 0.45},
}


@dataclass(frozen=True)
class HinfWeights:
    """Tolerated sizes of the H∞ performance outputs and the sensor noise levels.

    Attributes
    ----------
    a_tol : float
        Body acceleration [m/s²].
    d_tol : float
        Suspension travel [m].
    f_tol : float
        Dynamic tire load [N].
    u_tol : float
        Actuator force [N].
    road_scale : float
        Size of the road velocity input [m/s].
    sigma_defl, sigma_vel : float
        Noise of the height sensor [m] and the velocity estimate [m/s].
    """

    a_tol: float = 1.0
    d_tol: float = 0.1
    f_tol: float = 2000.0
    u_tol: float = 2000.0
    road_scale: float = 0.1
    sigma_defl: float = 1e-2
    sigma_vel: float = 0.1

    def __post_init__(self):
        for k in ("a_tol", "d_tol", "f_tol", "u_tol", "road_scale", "sigma_defl", "sigma_vel"):
            positive(f"H-infinity weight {k}", getattr(self, k))


#: K1 (ride): 1 m/s² of body acceleration weighs as much as 2 kN of tire load (half the static
#: wheel load of 3973 N) or 0.1 m of travel; noisy measurements (1 cm, 0.1 m/s) keep the design
#: well conditioned.
RIDE_WEIGHTS = HinfWeights(a_tol=1.0, d_tol=0.1, f_tol=2000.0, u_tol=2000.0, sigma_defl=1e-2, sigma_vel=0.1)
#: K2 (road holding): 500 N of tire load weighs as much as 5 m/s² of body acceleration.
HOLDING_WEIGHTS = HinfWeights(a_tol=5.0, d_tol=0.1, f_tol=500.0, u_tol=2000.0, sigma_defl=1e-3, sigma_vel=1e-2)

#: Smallest reciprocal condition number of the two Riccati solutions accepted from SB10AD; weights
#: that put a closed-loop pole near the imaginary axis (e.g. an unweighted wheel-hop mode, which the
#: body acceleration cannot see at the invariant point) drive it to ~1e-13, and then the returned γ is
#: not the norm of the closed loop (checked in tests/control on a frequency grid).
RCOND_MIN = 1e-8


def _qc(params) -> QuarterCarParams:
    return params if isinstance(params, QuarterCarParams) else load_quarter_car(params)


def _plant_matrices(p: QuarterCarParams, c0: float):
    ms, mu, ks, kt = p.sprung_mass, p.unsprung_mass, p.spring_rate, p.tire_stiffness
    A = np.array([
        [0.0, 1.0, 0.0, -1.0],
        [-ks / ms, -c0 / ms, 0.0, c0 / ms],
        [0.0, 0.0, 0.0, 1.0],
        [ks / mu, c0 / mu, -kt / mu, -c0 / mu],
    ])
    Bw = np.array([0.0, 0.0, -1.0, 0.0])  # road velocity enters the tire deflection
    Bu = np.array([0.0, -1.0 / ms, 0.0, 1.0 / mu])  # tension pulls the body down, the wheel up
    acc_row, acc_u = A[1].copy(), -1.0 / ms
    return A, Bw, Bu, acc_row, acc_u


def quarter_car_hinf_plant(params="thesis", weights: HinfWeights = RIDE_WEIGHTS, c0: float | None = None):
    """The weighted generalised plant ``P`` (inputs ``[w_road, n_defl, n_vel, u]``).

    Parameters
    ----------
    params : QuarterCarParams or str
    weights : HinfWeights
    c0 : float, optional
        Damping always present [N s/m] (default the set's ``c_min``).

    Returns
    -------
    control.StateSpace
        Outputs ``[z_acc, z_travel, z_tire, z_u, y_defl, y_vel]``.
    """
    import control

    p = _qc(params)
    c0 = p.c_min if c0 is None else float(c0)
    w = weights
    A, Bw, Bu, acc_row, acc_u = _plant_matrices(p, c0)
    B = np.column_stack([Bw * w.road_scale, np.zeros(4), np.zeros(4), Bu])
    C = np.vstack([
        acc_row / w.a_tol,
        np.array([1.0, 0, 0, 0]) / w.d_tol,
        np.array([0, 0, p.tire_stiffness, 0]) / w.f_tol,
        np.zeros(4),
        np.array([1.0, 0, 0, 0]),
        np.array([0, 1.0, 0, 0]),
    ])
    D = np.zeros((6, 4))
    D[0, 3] = acc_u / w.a_tol
    D[3, 3] = 1.0 / w.u_tol
    D[4, 1] = w.sigma_defl
    D[5, 2] = w.sigma_vel
    return control.ss(A, B, C, D, inputs=["w_road", "n_defl", "n_vel", "u"],
                      outputs=["z_acc", "z_travel", "z_tire", "z_u", "y_defl", "y_vel"])


@dataclass
class HinfDesign:
    """Result of :func:`design_hinf`.

    Attributes
    ----------
    K : control.StateSpace
        Controller ``y = [defl, body_vel] -> u`` [N].
    gamma : float
        Closed-loop H∞ norm achieved (γ) [-].
    closed_loop_poles : ndarray
        Poles of the linear closed loop [rad/s]; all with negative real part.
    stable : bool
        True when every closed-loop pole has ``Re < 0``.
    c0 : float
        Damping in the design plant [N s/m].
    weights : HinfWeights
    """

    K: object
    gamma: float
    closed_loop_poles: np.ndarray
    stable: bool
    c0: float
    weights: HinfWeights

    def discretize(self, dt: float):
        """Tustin discretisation ``(Ad, Bd, Cd, Dd)`` of ``K`` at period ``dt`` [s]."""
        from scipy.signal import cont2discrete

        K = self.K
        Ad, Bd, Cd, Dd, _ = cont2discrete((K.A, K.B, K.C, K.D), dt, method="bilinear")
        return Ad, Bd, Cd, Dd


_DESIGN_CACHE: dict = {}


def design_hinf(params="thesis", weights: HinfWeights = RIDE_WEIGHTS, c0: float | None = None) -> HinfDesign:
    """Synthesise the H∞ controller with ``control.hinfsyn`` (SLICOT SB10AD).

    Returns
    -------
    HinfDesign
        Controller, γ and the closed-loop poles (checked independently of ``hinfsyn``'s own
        closed loop by forming ``A_cl`` from the plant and controller matrices).

    Raises
    ------
    InputError
        If python-control/slycot are missing or the synthesis fails for these weights.
    """
    try:
        import control
    except ImportError:  # pragma: no cover - optional extra
        raise InputError("the H-infinity controllers need python-control and slycot: pip install 'truckride[control]'") from None
    p = _qc(params)
    c0v = p.c_min if c0 is None else float(c0)
    key = (p, weights, c0v)
    if key in _DESIGN_CACHE:
        return _DESIGN_CACHE[key]
    P = quarter_car_hinf_plant(p, weights, c0v)
    try:
        K, _, gam, rcond = control.hinfsyn(P, 2, 1)
    except Exception as exc:  # slycot raises its own error types
        raise InputError(f"H-infinity synthesis failed for these weights: {str(exc).splitlines()[0]}") from None
    if min(rcond[2], rcond[3]) < RCOND_MIN:
        raise InputError(f"H-infinity synthesis is ill-conditioned for these weights (Riccati rcond "
                         f"{min(rcond[2], rcond[3]):.1e} < {RCOND_MIN:g}); raise the noise or tire weights")
    # Closed loop from the matrices: plant states x, controller states xk, u = Ck xk + Dk y,
    # y = C2 x + D21 w (D22 = 0).
    A, B2 = P.A, P.B[:, 3:]
    C2 = P.C[4:, :]
    Acl = np.block([[A + B2 @ K.D @ C2, B2 @ K.C], [K.B @ C2, K.A]])
    poles = np.linalg.eigvals(Acl)
    d = HinfDesign(K=K, gamma=float(gam), closed_loop_poles=poles, stable=bool(np.all(poles.real < 0)),
                   c0=c0v, weights=weights)
    _DESIGN_CACHE[key] = d
    return d


#: Corner frequency of the PID's leaky integrator [Hz] (bounded response to an accelerometer bias).
INTEGRATOR_CUTOFF = 0.05


class PID(KernelLaw):
    """PID on the body acceleration, thesis eq. 4.39 (see the module notes for the reading).

    Parameters
    ----------
    kp : float
        Proportional gain on ``ẍ1`` [kg].
    ki : float
        Integral gain (on ``∫ẍ1 = ẋ1``) [N s/m].
    kd : float
        Derivative gain (on the jerk) [kg s].
    derivative_filter : float
        Corner frequency of the derivative's low-pass [Hz].
    """

    name = "pid"
    kernel = "pid"
    linear = True

    def __init__(self, kp: float = 100.0, ki: float = 16000.0, kd: float = 1.0, derivative_filter: float = 30.0):
        self.kp = check_gain("PID gain kp", kp, "kg")
        self.ki = check_gain("PID gain ki", ki, "N s/m")
        self.kd = check_gain("PID gain kd", kd, "kg s")
        self.derivative_filter = positive("derivative_filter", derivative_filter, "Hz")

    def _prepare(self, n, dt):
        # trapezoidal leaky integrator 1/(s + ω_c) and Tustin derivative filter at the period dt
        wc = 2 * math.pi * INTEGRATOR_CUTOFF
        self._p = (1 - wc * dt / 2) / (1 + wc * dt / 2)
        self._q = (dt / 2) / (1 + wc * dt / 2)
        tau = 1 / (2 * math.pi * self.derivative_filter)
        self._da = (2 * tau - dt) / (2 * tau + dt)
        self._db = 2 / (2 * tau + dt)

    def _row(self):
        return [self.kp, self.ki, self.kd, self._p, self._q, self._da, self._db]

    def _state0(self, n):
        return np.zeros((n, 5))  # integrator y, its previous input, derivative, previous e, started


class Hinf(KernelLaw):
    """H∞ output feedback ``u = K(s) [defl, ẋ1]``; wanted force ``c0 v + u`` (see module notes).

    Parameters
    ----------
    params : QuarterCarParams or str
        Plant of the design.
    weights : HinfWeights
        Default :data:`RIDE_WEIGHTS` (controller K1).
    """

    name = "hinf"
    kernel = "hinf"
    linear = True

    def __init__(self, params="thesis", weights: HinfWeights = RIDE_WEIGHTS):
        self.design = design_hinf(params, weights)
        if not self.design.stable:  # pragma: no cover - hinfsyn returns stabilising controllers
            raise InputError("H-infinity design is not closed-loop stable for these weights")
        self.gamma = self.design.gamma

    def _prepare(self, n, dt):
        self._Ad, self._Bd, self._Cd, self._Dd = self.design.discretize(dt)

    def _row(self):
        k = self._Ad.shape[0]
        return [self.design.c0, float(k), *self._Cd[0].tolist(), *self._Dd[0].tolist(),
                *self._Ad.T.ravel().tolist(), *self._Bd.T.ravel().tolist()]

    def _state0(self, n):
        return np.zeros((n, self._Ad.shape[0]))

    @property
    def _xk(self) -> np.ndarray:
        """Controller state per corner, shape (n, order) (a view of the law's state)."""
        return self._pk.S.reshape(self._pk.n, -1)

    def describe(self):
        return {"name": self.name, "gamma": self.gamma, "controller_order": int(self.design.K.nstates)}


class PIDHinf(KernelLaw):
    """PID-based H∞, thesis eq. 4.40: ``F = α F_H∞ + (1 - α) F_PID`` (Table 4.4 defaults)."""

    name = "pid-hinf"
    linear = True
    _composite = True

    def __init__(self, kp: float = 100.0, ki: float = 16000.0, kd: float = 1.0, alpha: float = 0.5,
                 params="thesis", weights: HinfWeights = RIDE_WEIGHTS):
        self.alpha = check_weight("alpha (H-infinity weight)", alpha)
        self._pid = PID(kp, ki, kd)
        self._hinf = Hinf(params, weights)
        self.kp, self.ki, self.kd = self._pid.kp, self._pid.ki, self._pid.kd
        self.gamma = self._hinf.gamma

    def _prepare(self, n, dt):
        self._pid._prepare(n, dt)
        self._hinf._prepare(n, dt)

    def _terms(self):
        return [(self.alpha, self._hinf), (1 - self.alpha, self._pid)]


class PIDDoubleHinf(KernelLaw):
    """PID-based double H∞, thesis eq. 4.41: ``α F_K1 + β F_K2 + (1 - α - β) F_PID``.

    ``K1`` uses :data:`RIDE_WEIGHTS`, ``K2`` :data:`HOLDING_WEIGHTS` (Table 4.4 defaults
    ``α = β = 0.45``, ``K_P, K_I, K_D = 500, 206854.87, 10``).
    """

    name = "pid-double-hinf"
    linear = True
    _composite = True

    def __init__(self, kp: float = 500.0, ki: float = 206854.87, kd: float = 10.0, alpha: float = 0.45,
                 beta: float = 0.45, params="thesis"):
        self.alpha = check_weight("alpha (K1 weight)", alpha)
        self.beta = check_weight("beta (K2 weight)", beta)
        if self.alpha + self.beta > 1 + 1e-12:
            raise InputError(f"alpha + beta must be <= 1, got {self.alpha:g} + {self.beta:g}")
        self._pid = PID(kp, ki, kd)
        self._k1 = Hinf(params, RIDE_WEIGHTS)
        self._k2 = Hinf(params, HOLDING_WEIGHTS)
        self.kp, self.ki, self.kd = self._pid.kp, self._pid.ki, self._pid.kd
        self.gamma_k1, self.gamma_k2 = self._k1.gamma, self._k2.gamma

    def _prepare(self, n, dt):
        for c in (self._pid, self._k1, self._k2):
            c._prepare(n, dt)

    def _terms(self):
        a, b = self.alpha, self.beta
        return [(a, self._k1), (b, self._k2), (1 - a - b, self._pid)]


def lqr_gain(params="thesis", *, q_acc: float = 1.0, q_tire: float = 1e-6, q_travel: float = 0.0,
             r: float = 1e-8) -> np.ndarray:
    """State-feedback gain ``K`` of the active LQR on ``[x1-x2, ẋ1, x2-x_r, ẋ2]``, ``F = -K x``.

    Minimises ``∫ q_acc ẍ1² + q_tire (k_t (x2-x_r))² + q_travel (x1-x2)² + r F² dt`` on the
    undamped quarter car (the damper force ``F`` is the whole input), with the cross term from
    ``ẍ1`` depending on ``F`` (``scipy.linalg.solve_continuous_are`` with ``s = N``).
    """
    from scipy.linalg import solve_continuous_are

    p = _qc(params)
    A, _, Bu, acc_row, acc_u = _plant_matrices(p, 0.0)
    rows = [np.sqrt(q_acc) * acc_row, np.sqrt(q_tire) * np.array([0, 0, p.tire_stiffness, 0]),
            np.sqrt(q_travel) * np.array([1.0, 0, 0, 0])]
    du = np.array([np.sqrt(q_acc) * acc_u, 0.0, 0.0])
    C1 = np.vstack(rows)
    Q = C1.T @ C1
    N = (C1.T @ du)[:, None]
    R = np.array([[du @ du + r]])
    B = Bu[:, None]
    X = solve_continuous_are(A, B, Q, R, s=N)
    return (np.linalg.solve(R, B.T @ X + N.T)).ravel()


class ClippedLQR(KernelLaw):
    """Clipped-optimal LQR (Tseng & Hedrick 1994): ``F = -K x̂``, then the semi-active projection.

    The state is what the ECU has: extension and its rate (height sensor), the integrated body
    velocity, ``ẋ2 = ẋ1 - v``, and the tire deflection from the wheel's equation of motion
    ``x2 - x_r = (k_s (x1-x2) + F - m_u ẍ2)/k_t`` with the last commanded force ``F`` (a
    model-based virtual sensor).

    Parameters
    ----------
    q_acc, q_tire, q_travel, r : float
        Weights of :func:`lqr_gain` (>= 0; ``r`` > 0).
    """

    name = "lqr"
    kernel = "lqr"
    linear = True

    def __init__(self, params="thesis", q_acc: float = 1.0, q_tire: float = 1e-6, q_travel: float = 0.0,
                 r: float = 1e-8):
        self.q_acc = check_gain("LQR weight q_acc", q_acc)
        self.q_tire = check_gain("LQR weight q_tire", q_tire)
        self.q_travel = check_gain("LQR weight q_travel", q_travel)
        self.r = positive("LQR weight r", r)
        self._p = _qc(params)
        self.K = lqr_gain(self._p, q_acc=self.q_acc, q_tire=self.q_tire, q_travel=self.q_travel, r=self.r)

    def _row(self):
        p = self._p
        return [*self.K.tolist(), p.spring_rate, p.unsprung_mass, p.tire_stiffness]
