"""Spencer, Dyke, Sain & Carlson (1997) phenomenological MR damper (modified Bouc–Wen).

Mechanical model (Spencer et al. 1997, Fig. 6 and eqs. 11–16): a Bouc–Wen element in
parallel with a dashpot ``c0`` and a spring ``k0``, in series with a dashpot ``c1``, plus
an accumulator spring ``k1``. With the internal displacement ``y`` [m],

.. math::

    F &= c_1 \\dot y + k_1 (x - x_0) \\\\
    \\dot y &= \\frac{\\alpha z + c_0 \\dot x + k_0 (x - y)}{c_0 + c_1} \\\\
    \\dot z &= -\\gamma |\\dot x - \\dot y| z |z|^{n-1} - \\beta (\\dot x - \\dot y)|z|^n
               + A (\\dot x - \\dot y) \\\\
    \\alpha &= \\alpha_a + \\alpha_b u,\\quad c_1 = c_{1a} + c_{1b} u,\\quad
    c_0 = c_{0a} + c_{0b} u,\\quad \\dot u = -\\eta (u - v),

where ``v`` [V] is the command voltage and ``u`` its first-order filtered value (the
electromagnet's response).

Integration per step (why it is stable and accurate with ``dt`` of 1 ms or more):

* ``u`` is advanced exactly (exponential, ``v`` held over the step);
* ``z`` is advanced exactly over the increment of ``r = x - y``
  (:func:`~truckride.damper.hysteresis.advance_z`), which removes its ~0.05 ms stiffness;
* ``y`` is implicit: the θ-method (default θ = 0.5, trapezoidal, second order)
  ``y1 = y0 + h [θ ẏ(y1, z(y1), x1, ẋ1, u1) + (1-θ) ẏ0]`` solved by Newton on the scalar
  residual, which is monotone in ``y1`` (derivative ``1 + θ h (α dz/dr + k0)/(c0 + c1) > 0``),
  so it converges from any start (about 2 iterations per sub-step);
* the (y, z) coupling keeps a genuine fast time constant near each velocity reversal,
  ``(c0 + c1)/(α A)`` ≈ 0.6 ms at 2.25 V (the force swings from one branch to the other
  that fast), so a control step is split into sub-steps ``h <= max_substep`` (0.25 ms)
  along the cubic Hermite interpolant of the (x, ẋ) end points. With this, the force
  error against a Radau reference (rtol 1e-10) is below 0.5 N of 1.7 kN for control
  steps of 1–20 ms; θ = 1 (backward Euler, L-stable) is available but first order
  (~13 N at the same steps).

Parameters (:class:`SpencerParams` defaults) are Spencer et al. (1997), Table 1 (values
as reprinted in many codes; the set c0a = 21.0 N s/cm, c0b = 3.50 N s/(cm V),
k0 = 46.9 N/cm, c1a = 283 N s/cm, c1b = 2.95 N s/(cm V), k1 = 5.00 N/cm, x0 = 14.3 cm,
αa = 140 N/cm, αb = 695 N/(cm V), γ = β = 363 cm^-2, A = 301, n = 2, η = 190 s^-1),
converted here to SI. The prototype damper was tested at 0…2.25 V.

References
----------
.. [1] Spencer, B. F., Dyke, S. J., Sain, M. K., Carlson, J. D. (1997). Phenomenological
   model for magnetorheological dampers. J. Eng. Mech. 123(3), 230–238.
   doi:10.1061/(ASCE)0733-9399(1997)123:3(230)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from truckride._validate import in_range, non_negative, positive
from truckride.damper.base import (
    SMALL,
    as_output,
    check_command,
    check_dt,
    check_finite_floats,
    saturate,
    saturate_float,
    small_vector,
    state_list,
)
from truckride.damper.hysteresis import advance_z, advance_z_scalar, z_rate, z_saturation, z_slope

__all__ = ["SpencerParams", "SpencerMRDamper", "spencer_rhs", "spencer_ydot", "spencer_force"]


@dataclass(frozen=True)
class SpencerParams:
    """Spencer et al. (1997) Table 1 parameters in SI units.

    Attributes
    ----------
    c0a, c0b : float
        High-velocity viscous damping ``c0 = c0a + c0b u`` [N s/m], [N s/(m V)].
    k0 : float
        Stiffness in parallel with the Bouc–Wen element [N/m].
    c1a, c1b : float
        Low-velocity (series) dashpot ``c1 = c1a + c1b u`` [N s/m], [N s/(m V)].
    k1 : float
        Accumulator stiffness [N/m].
    x0 : float
        Initial displacement of ``k1`` [m] (gives the constant force offset ``-k1 x0``).
    alpha_a, alpha_b : float
        Bouc–Wen gain ``α = αa + αb u`` [N/m], [N/(m V)].
    gamma, beta : float
        Bouc–Wen loop shape [m^-2].
    A : float
        Bouc–Wen gain [-].
    n : float
        Bouc–Wen exponent [-].
    eta : float
        Rate of the first-order command filter [1/s].
    voltage_max : float
        Largest command voltage [V] (the paper's tests ran 0…2.25 V).
    """

    c0a: float = 21.0e2
    c0b: float = 3.50e2
    k0: float = 46.9e2
    c1a: float = 283.0e2
    c1b: float = 2.95e2
    k1: float = 5.00e2
    x0: float = 14.3e-2
    alpha_a: float = 140.0e2
    alpha_b: float = 695.0e2
    gamma: float = 363.0e4
    beta: float = 363.0e4
    A: float = 301.0
    n: float = 2.0
    eta: float = 190.0
    voltage_max: float = 2.25

    def __post_init__(self):
        for name in ("c1a", "A", "n", "eta", "voltage_max"):
            positive(f"SpencerParams.{name}", getattr(self, name))
        for name in ("c0a", "c0b", "k0", "c1b", "k1", "alpha_a", "alpha_b"):
            non_negative(f"SpencerParams.{name}", getattr(self, name))
        positive("SpencerParams.beta + gamma", self.beta + self.gamma, "m^-n")

    def coefficients(self, u):
        """``(α, c0, c1)`` at effective voltage ``u`` [V]."""
        return (self.alpha_a + self.alpha_b * u, self.c0a + self.c0b * u, self.c1a + self.c1b * u)


def spencer_ydot(x, xdot, y, z, u, p: SpencerParams):
    """Internal rate ``ẏ = (α z + c0 ẋ + k0 (x - y)) / (c0 + c1)`` [m/s] (Spencer eq. 13)."""
    alpha, c0, c1 = p.coefficients(u)
    return (alpha * z + c0 * xdot + p.k0 * (x - y)) / (c0 + c1)


def spencer_force(x, ydot, u, p: SpencerParams):
    """Damper force ``F = c1 ẏ + k1 (x - x0)`` [N] (Spencer eq. 15)."""
    return (p.c1a + p.c1b * u) * ydot + p.k1 * (x - p.x0)


def spencer_rhs(x, xdot, y, z, u, v, p: SpencerParams):
    """Right-hand side ``(ẏ, ż, u̇)`` of Spencer's model for prescribed ``x``, ``ẋ``.

    Parameters
    ----------
    x, xdot : array_like
        Damper displacement [m] and velocity [m/s].
    y, z, u : array_like
        Internal displacement [m], Bouc–Wen variable [m], filtered voltage [V].
    v : array_like
        Command voltage [V].
    p : SpencerParams

    Returns
    -------
    tuple of ndarray
        ``ẏ`` [m/s], ``ż`` [m/s], ``u̇`` [V/s].
    """
    ydot = spencer_ydot(x, xdot, y, z, u, p)
    zdot = z_rate(z, xdot - ydot, p.A, p.beta, p.gamma, p.n)
    return ydot, zdot, -p.eta * (np.asarray(u) - v)


_SCALAR_MAX = SMALL  # up to this many dampers the per-element float loop is faster


def _hermite(s, x0, v0, x1, v1, dt):
    """Cubic Hermite position and velocity at fraction ``s`` of a step of length ``dt``."""
    s2 = s * s
    s3 = s2 * s
    x = (
        (2 * s3 - 3 * s2 + 1) * x0
        + (s3 - 2 * s2 + s) * dt * v0
        + (3 * s2 - 2 * s3) * x1
        + (s3 - s2) * dt * v1
    )
    v = (6 * s2 - 6 * s) * (x0 - x1) / dt + (3 * s2 - 4 * s + 1) * v0 + (3 * s2 - 2 * s) * v1
    return x, v


class SpencerMRDamper:
    """Voltage-controlled MR damper of Spencer et al. (1997); stable implicit/exact step.

    Parameters
    ----------
    params : SpencerParams, optional
        Defaults to the paper's Table 1 (SI).
    max_substep : float
        Longest internal sub-step [s] (default 0.25 ms; see the module notes).
    theta : float
        θ of the implicit step for ``y``, in [0.5, 1] (0.5 trapezoidal, 1 backward Euler).
    newton_tol : float
        Convergence tolerance of the Newton iteration on ``y`` [m].

    Examples
    --------
    >>> d = SpencerMRDamper()
    >>> f = d.step(x=[0.0, 1e-4, 0.0, 0.0], xdot=[0.0, 0.1, 0.0, 0.0], dt=1e-3, command=1.0)
    """

    command_unit = "V"

    def __init__(
        self,
        params: SpencerParams | None = None,
        *,
        max_substep: float = 2.5e-4,
        theta: float = 0.5,
        newton_tol: float = 1e-14,
    ):
        self.max_substep = positive("max_substep", max_substep, "s")
        self.theta = in_range("theta", theta, 0.5, 1.0)
        self.params = params or SpencerParams()
        self.command_max = self.params.voltage_max
        self.newton_tol = newton_tol
        self._zsat = z_saturation(self.params.A, self.params.beta, self.params.gamma, self.params.n)
        self.reset()

    def reset(self) -> None:
        """Start again at rest: ``z = 0``, ``u = 0``, ``y`` equal to the next step's ``x``."""
        self._x = self._y = self._z = self._u = None

    @property
    def state(self) -> dict:
        """Copies of ``x``, ``y`` [m], ``z`` [m] and filtered voltage ``u`` [V]."""
        if self._x is None:
            return {}
        return {"x": self._x.copy(), "y": self._y.copy(), "z": self._z.copy(), "u": self._u.copy()}

    def step(self, x, xdot, dt, command):
        """Advance to (``x`` [m], ``xdot`` [m/s]) over ``dt`` [s] under ``command`` [V]; return F [N].

        Steps longer than ``max_substep`` are split; inside the step the motion is the
        cubic Hermite interpolant of the (x, ẋ) end points, so positions and velocities
        stay consistent.
        """
        dt = check_dt(dt)
        v = check_command(command, self.command_max, "V")
        x = np.asarray(x, dtype=float)
        xdot = np.asarray(xdot, dtype=float)
        if self._x is None:
            shape = np.broadcast_shapes(x.shape, xdot.shape, v.shape)
            self._x = np.broadcast_to(x, shape).copy()
            self._xdot = np.broadcast_to(xdot, shape).copy()
            self._y = self._x.copy()
            self._z = np.zeros(shape)
            self._u = np.zeros(shape)
        m = max(1, math.ceil(dt / self.max_substep - 1e-9))
        if self._x.size <= _SCALAR_MAX and self.params.n == 2:
            return as_output(self._step_scalar(x, xdot, dt, v, m))
        if m == 1:
            return as_output(self._substep(x, xdot, dt, v))
        xa, va = self._x, self._xdot
        for k in range(1, m + 1):
            xs, vs = _hermite(k / m, xa, va, x, xdot, dt)
            f = self._substep(xs, vs, dt / m, v)
        return as_output(f)

    def _step_scalar(self, x, xdot, dt, v, m):
        # Same scheme as _substep, element by element on Python floats: for the few
        # dampers of one vehicle this avoids NumPy's per-operation overhead.
        p = self.params
        shape = self._x.shape
        xb = np.broadcast_to(x, shape).ravel().tolist()
        vb = np.broadcast_to(xdot, shape).ravel().tolist()
        cb = np.broadcast_to(v, shape).ravel().tolist()
        X, V, Y, Z, U = (
            a.ravel().tolist() for a in (self._x, self._xdot, self._y, self._z, self._u)
        )
        h = dt / m
        decay = math.exp(-p.eta * h)
        A, beta, gamma, k0, th, tol = p.A, p.beta, p.gamma, p.k0, self.theta, self.newton_tol
        # SpencerParams.coefficients written out (same operations), parameters as locals
        aa, ab, c0a, c0b, c1a, c1b, k1, xoff = p.alpha_a, p.alpha_b, p.c0a, p.c0b, p.c1a, p.c1b, p.k1, p.x0
        fracs = [k / m for k in range(1, m + 1)]
        out = []
        for i in range(len(xb)):
            xa, va, x1, v1, y, z, u, vc = X[i], V[i], xb[i], vb[i], Y[i], Z[i], U[i], cb[i]
            xp, vp = xa, va
            for sk in fracs:
                if m == 1:
                    xk, vk = x1, v1
                else:
                    xk, vk = _hermite(sk, xa, va, x1, v1, dt)
                a0, c00, c10 = aa + ab * u, c0a + c0b * u, c1a + c1b * u
                ydot0 = (a0 * z + c00 * vp + k0 * (xp - y)) / (c00 + c10)
                u = vc + (u - vc) * decay
                alpha, c0, c1 = aa + ab * u, c0a + c0b * u, c1a + c1b * u
                kz = 1.0 / (c0 + c1)
                y0, z0, dx = y, z, xk - xp
                y = y0 + h * ydot0
                for _ in range(50):
                    dr = dx - (y - y0)
                    z = advance_z_scalar(z0, dr, A, beta, gamma)
                    ydot = (alpha * z + c0 * vk + k0 * (xk - y)) * kz
                    az = abs(z)
                    slope = A - beta * az * az - gamma * (-1.0 if dr < 0 else 1.0) * z * az
                    dy = (y - y0 - h * (th * ydot + (1.0 - th) * ydot0)) / (
                        1.0 + th * h * (alpha * slope + k0) * kz
                    )
                    y -= dy
                    if abs(dy) <= tol:
                        break
                ydot = (alpha * z + c0 * vk + k0 * (xk - y)) * kz
                xp, vp = xk, vk
            X[i], V[i], Y[i], Z[i], U[i] = xp, vp, y, z, u
            out.append(c1 * ydot + k1 * (x1 - xoff))
        self._x, self._xdot, self._y, self._z, self._u = (
            np.array(a).reshape(shape) for a in (X, V, Y, Z, U)
        )
        return np.array(out).reshape(shape)

    def _substep(self, x, xdot, dt, v):
        p = self.params
        u = v + (self._u - v) * math.exp(-p.eta * dt)
        alpha, c0, c1 = p.coefficients(u)
        cs = c0 + c1
        x0, y0, z0 = self._x, self._y, self._z
        dx = x - x0
        th = self.theta
        a0, c00, c10 = p.coefficients(self._u)
        ydot0 = (a0 * z0 + c00 * self._xdot + p.k0 * (x0 - y0)) / (c00 + c10)
        # Newton on the theta-method residual R(y1) (monotone in y1), explicit predictor.
        y = y0 + dt * ydot0
        kz = 1.0 / cs
        for _ in range(50):
            dr = dx - (y - y0)
            z = advance_z(z0, dr, p.A, p.beta, p.gamma, p.n)
            ydot = (alpha * z + c0 * xdot + p.k0 * (x - y)) * kz
            res = y - y0 - dt * (th * ydot + (1.0 - th) * ydot0)
            h = z_slope(z, dr, p.A, p.beta, p.gamma, p.n)
            dy = res / (1.0 + th * dt * (alpha * h + p.k0) * kz)
            y = y - dy
            if np.all(np.abs(dy) <= self.newton_tol):
                break
        # z of the last iterate is kept: the final correction moved r by <= newton_tol,
        # i.e. z by <= A * newton_tol (1e-12 m at the defaults), below anything resolved.
        ydot = (alpha * z + c0 * xdot + p.k0 * (x - y)) * kz
        self._x = np.broadcast_to(x, z.shape).copy()
        self._xdot = np.broadcast_to(xdot, z.shape).copy()
        self._y, self._z, self._u = y, z, np.array(u, dtype=float)
        return c1 * ydot + p.k1 * (x - p.x0)

    def force_at(self, x, xdot, command):
        """Force [N] at the present ``y``, ``z`` if ``command`` [V] acted at once (no lag)."""
        x = np.asarray(x, dtype=float)
        y = x if self._y is None else self._y
        z = 0.0 if self._z is None else self._z
        u = np.asarray(command, dtype=float)
        return as_output(
            spencer_force(
                x, spencer_ydot(x, np.asarray(xdot, float), y, z, u, self.params), u, self.params
            )
        )

    def _state_floats(self, n: int, x: list):
        """Present ``y`` and ``z`` as lists (``y = x``, ``z = 0`` before the first step)."""
        if self._y is None:
            return x, [0.0] * n
        return state_list(self._y, n), state_list(self._z, n)

    def command_for_force(self, f_wanted, x, xdot):
        """Voltage [V] in ``[0, voltage_max]`` giving ``f_wanted`` [N] at once (closed form).

        At the present ``y``, ``z``: ``F(u) - k1 (x - x0) = c1(u) N(u) / D(u)`` with ``N``, ``D``
        linear in ``u`` (:func:`spencer_ydot`), so ``F(u) = f`` is the quadratic
        ``c1b N1 u² + (c1a N1 + c1b N0 - G D1) u + (c1a N0 - G D0) = 0``; the root inside
        the range is returned, or the end whose force is nearer when ``f`` is outside
        ``[F(0), F(voltage_max)]`` (saturation).
        """
        if small_vector(f_wanted, x, xdot) and (self._y is None or self._y.shape in (x.shape, ())):
            return np.array(self.command_for_force_floats(f_wanted.tolist(), x.tolist(), xdot.tolist()))
        p = self.params
        x = np.asarray(x, dtype=float)
        xdot = np.asarray(xdot, dtype=float)
        y = x if self._y is None else self._y
        z = 0.0 if self._z is None else self._z
        g = np.asarray(f_wanted, dtype=float) - p.k1 * (x - p.x0)
        n0 = p.alpha_a * z + p.c0a * xdot + p.k0 * (x - y)
        n1 = p.alpha_b * z + p.c0b * xdot
        d0, d1 = p.c0a + p.c1a, p.c0b + p.c1b
        a2 = p.c1b * n1
        a1 = p.c1a * n1 + p.c1b * n0 - g * d1
        a0 = p.c1a * n0 - g * d0
        umax = self.command_max
        with np.errstate(all="ignore"):
            disc = np.sqrt(np.maximum(a1 * a1 - 4.0 * a2 * a0, 0.0))
            q = -0.5 * (a1 + np.where(a1 >= 0, disc, -disc))
            r1 = np.where(a2 != 0, q / a2, np.inf)
            r2 = np.where(q != 0, a0 / q, np.inf)
        slack = 1e-9 * umax
        in1 = (r1 >= -slack) & (r1 <= umax + slack)
        u = np.where(in1, r1, r2)
        f_lo = self.force_at(x, xdot, np.zeros_like(g))
        f_hi = self.force_at(x, xdot, np.full_like(g, umax))
        return saturate(u, f_wanted, f_lo, f_hi, umax)

    def command_for_force_floats(self, f_wanted: list, x: list, xdot: list) -> list:
        """:meth:`command_for_force` on lists of floats, one entry per damper (same arithmetic)."""
        p = self.params
        n = len(x)
        y, z = self._state_floats(n, x)
        umax = self.command_max
        slack = 1e-9 * umax
        k1, x0, k0 = p.k1, p.x0, p.k0
        aa, ab, c0a, c0b, c1a, c1b = p.alpha_a, p.alpha_b, p.c0a, p.c0b, p.c1a, p.c1b
        d0, d1 = c0a + c1a, c0b + c1b
        # forces at voltage 0 and umax (force_at): coefficients as SpencerParams.coefficients
        al_hi, c0_hi, c1_hi = aa + ab * umax, c0a + c0b * umax, c1a + c1b * umax
        al_lo, c0_lo, c1_lo = aa + ab * 0.0, c0a + c0b * 0.0, c1a + c1b * 0.0
        out = []
        f_los, f_his = [], []
        for i in range(n):
            xi, vi, yi, zi = x[i], xdot[i], y[i], z[i]
            f_los.append(c1_lo * ((al_lo * zi + c0_lo * vi + k0 * (xi - yi)) / (c0_lo + c1_lo)) + k1 * (xi - x0))
            f_his.append(c1_hi * ((al_hi * zi + c0_hi * vi + k0 * (xi - yi)) / (c0_hi + c1_hi)) + k1 * (xi - x0))
        check_finite_floats(f_los)
        check_finite_floats(f_his)
        for i in range(n):
            xi, vi, yi, zi, f = x[i], xdot[i], y[i], z[i], f_wanted[i]
            g = f - k1 * (xi - x0)
            n0 = aa * zi + c0a * vi + k0 * (xi - yi)
            n1 = ab * zi + c0b * vi
            a2 = c1b * n1
            a1 = c1a * n1 + c1b * n0 - g * d1
            a0 = c1a * n0 - g * d0
            dd = a1 * a1 - 4.0 * a2 * a0
            disc = math.sqrt(dd if not dd < 0.0 else 0.0) if dd == dd else math.nan
            q = -0.5 * (a1 + (disc if a1 >= 0 else -disc))
            r1 = q / a2 if a2 != 0 else math.inf
            r2 = a0 / q if q != 0 else math.inf
            u = r1 if (r1 >= -slack and r1 <= umax + slack) else r2
            out.append(saturate_float(u, f, f_los[i], f_his[i], umax))
        return out

    def force_envelope(self, v, x=None):
        """Post-yield force range ``(f_min, f_max)`` [N] at velocity ``v`` [m/s].

        ``z = z_sat sgn(v)``, the present ``x - y`` (0 before the first step) and the
        displacement ``x`` (default: present), at voltage 0 and ``voltage_max``.
        """
        if (small_vector(v) if x is None else small_vector(v, x)) and (
                self._x is None or self._x.shape in (v.shape, ())):
            lo, hi = self.force_envelope_floats(v.tolist(), None if x is None else x.tolist())
            return np.array(lo), np.array(hi)
        v = np.asarray(v, dtype=float)
        if x is None:
            x = 0.0 if self._x is None else self._x
        x = np.asarray(x, dtype=float)
        y = x if self._y is None else x - (self._x - self._y)
        z = self._zsat * np.sign(v)
        fs = [
            spencer_force(x, spencer_ydot(x, v, y, z, u, self.params), u, self.params)
            for u in (0.0, self.command_max)
        ]
        return as_output(np.minimum(*fs)), as_output(np.maximum(*fs))

    def force_envelope_floats(self, v: list, x: list | None = None) -> tuple[list, list]:
        """:meth:`force_envelope` on lists of floats (``x`` None: the present displacement)."""
        p = self.params
        n = len(v)
        if x is None:
            x = [0.0] * n if self._x is None else state_list(self._x, n)
        if self._y is None:
            y = x
        else:
            y = [xi - (X - Y) for xi, X, Y in zip(x, state_list(self._x, n), state_list(self._y, n), strict=True)]
        zs, k0, k1, x0 = self._zsat, p.k0, p.k1, p.x0
        lo, hi = [], []
        coef = [p.coefficients(u) for u in (0.0, self.command_max)]
        for xi, vi, yi in zip(x, v, y, strict=True):
            z = zs * (1.0 if vi > 0 else -1.0 if vi < 0 else 0.0 if vi == 0 else math.nan)
            f0, f1 = (c1 * ((al * z + c0 * vi + k0 * (xi - yi)) / (c0 + c1)) + k1 * (xi - x0)
                      for al, c0, c1 in coef)
            if f1 < f0:
                f0, f1 = f1, f0
            lo.append(f0)
            hi.append(f1)
        check_finite_floats(lo)
        check_finite_floats(hi)
        return lo, hi

