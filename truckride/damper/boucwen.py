"""Simple current-controlled Bouc–Wen MR damper of the thesis (eqs. 5.1–5.2, Table 5.7).

.. math::

    F = c_0(i)\\,\\dot x + k_0\\,x + \\alpha(i)\\,z, \\qquad
    \\dot z = -\\gamma|\\dot x| z |z|^{n-1} - \\beta \\dot x |z|^n + B_1 \\dot x,

with ``α(i) = αa + αb i`` and ``c0(i) = c0a + c0b i`` (thesis eq. 5.2 and the lines below
it). Parameters from thesis Table 5.7, attributed there to Ho et al. (2013), identified on a
Lord RD-1005-3 damper.

Notes on the thesis table (Ho et al. 2013 could not be consulted here, so these are
readings of the thesis, flagged as such):

* ``k0`` is listed in "N s m^-1"; it multiplies a displacement in eq. 5.1, so it is a
  stiffness and is taken as 732 N/m.
* The exponent ``n`` is not given. γ and β are given in m^-2, which makes eq. 5.2
  dimensionally consistent (z in m) only for ``n = 2``; n = 2 is used (also Spencer's value).
* With these values the hysteretic force is small: ``|z| <= sqrt(B1/(β+γ)) = 21.7 mm``,
  so ``α z <= 66 N`` at 0.75 A, against ``c0 ẋ ≈ 3.3 kN`` at 0.063 m/s (the 1 Hz, ±10 mm
  loops of thesis Fig. 5.18). The loops are therefore nearly straight lines with a thin
  hysteresis band near zero velocity, as the thesis text says ("hysteresis dominates ...
  when the velocity is lower").
* The RD-8040-1 actually tested in the thesis (Table 5.2) takes up to 1 A continuously,
  so ``current_max = 1 A``.

The optional first-order lag ``eta`` on the current (Spencer's ``u̇ = -η(u - v)``) is off by
default: the thesis model has none.

References
----------
.. [1] Ho et al. (2013), parameters for a Lord RD-1005-3 damper, as cited in the thesis
   (§5.5, Table 5.7); the paper itself was not available to check the table.
.. [2] Spencer, B. F., Dyke, S. J., Sain, M. K., Carlson, J. D. (1997). Phenomenological
   model for magnetorheological dampers. J. Eng. Mech. 123(3), 230–238.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from truckride._validate import non_negative, positive
from truckride.damper.base import (
    as_output,
    check_command,
    check_command_floats,
    check_dt,
    check_finite_floats,
    ieee_div,
    saturate,
    saturate_float,
    small_vector,
    state_list,
)
from truckride.damper.hysteresis import advance_z, advance_z_scalar, turning_point, z_saturation

__all__ = ["BoucWenParams", "BoucWenMRDamper", "boucwen_force"]


@dataclass(frozen=True)
class BoucWenParams:
    """Parameters of the thesis Bouc–Wen model (defaults: thesis Table 5.7, Ho et al. 2013).

    Attributes
    ----------
    gamma, beta : float
        Bouc–Wen loop shape [m^-2] (for ``n = 2``).
    A : float
        ``B1`` of eq. 5.2 [-].
    n : float
        Bouc–Wen exponent [-] (not in the table; 2 from the units, see module notes).
    alpha_a, alpha_b : float
        Hysteretic stiffness ``α = αa + αb i`` [N/m], [N/(m A)].
    c0a, c0b : float
        Viscous coefficient ``c0 = c0a + c0b i`` [N s/m], [N s/(m A)].
    k0 : float
        Stiffness [N/m] (the table's "N s m^-1" is a typo, see module notes).
    current_max : float
        Largest coil current [A] (RD-8040-1 continuous rating, thesis Table 5.2).
    eta : float or None
        Optional current lag rate [1/s]; None (default) means the current acts at once.
    """

    gamma: float = 45570.4
    beta: float = 212114.0
    A: float = 121.0
    n: float = 2.0
    alpha_a: float = 672.0
    alpha_b: float = 3152.0
    c0a: float = 6949.0
    c0b: float = 60789.0
    k0: float = 732.0
    current_max: float = 1.0
    eta: float | None = None

    def __post_init__(self):
        for name in ("A", "n", "current_max"):
            positive(f"BoucWenParams.{name}", getattr(self, name))
        for name in ("alpha_a", "alpha_b", "c0a", "c0b", "k0"):
            non_negative(f"BoucWenParams.{name}", getattr(self, name))
        positive("BoucWenParams.beta + gamma", self.beta + self.gamma, "m^-n")
        if self.eta is not None:
            positive("BoucWenParams.eta", self.eta, "1/s")


def boucwen_force(x, xdot, z, current, p: BoucWenParams):
    """Thesis eq. 5.1: ``F = c0(i) ẋ + k0 x + α(i) z`` [N].

    Parameters
    ----------
    x, xdot : array_like
        Damper displacement [m] and velocity [m/s].
    z : array_like
        Bouc–Wen variable [m].
    current : array_like
        Effective coil current [A].
    p : BoucWenParams
    """
    return (p.c0a + p.c0b * current) * xdot + p.k0 * x + (p.alpha_a + p.alpha_b * current) * z


class BoucWenMRDamper:
    """Current-controlled Bouc–Wen MR damper (thesis eqs. 5.1–5.2), exact z-step.

    The hysteretic variable is advanced with :func:`~truckride.damper.hysteresis.advance_z`
    over the displacement increment of each step (split at the velocity reversal when
    ``ẋ`` changes sign), which is exact for monotone motion and stable for any ``dt``.

    Parameters
    ----------
    params : BoucWenParams, optional
        Defaults to thesis Table 5.7.

    Examples
    --------
    >>> d = BoucWenMRDamper()
    >>> f = d.step(x=1e-4, xdot=0.1, dt=1e-3, command=0.5)
    """

    command_unit = "A"

    def __init__(self, params: BoucWenParams | None = None):
        self.params = params or BoucWenParams()
        self.command_max = self.params.current_max
        self._zsat = z_saturation(self.params.A, self.params.beta, self.params.gamma, self.params.n)
        self.reset()

    def reset(self) -> None:
        """Start again at rest: ``z = 0``, current 0, displacement taken from the next step."""
        self._x = self._xdot = self._z = self._u = None

    @property
    def state(self) -> dict:
        """Copies of ``x`` [m], ``z`` [m] and effective current ``u`` [A] (empty before a step)."""
        if self._x is None:
            return {}
        return {"x": self._x.copy(), "z": self._z.copy(), "u": self._u.copy()}

    def _init(self, x, xdot, cmd):
        shape = np.broadcast_shapes(np.shape(x), np.shape(xdot), np.shape(cmd))
        self._x = np.broadcast_to(np.asarray(x, dtype=float), shape).copy()
        self._xdot = np.broadcast_to(np.asarray(xdot, dtype=float), shape).copy()
        self._z = np.zeros(shape)
        self._u = (
            np.zeros(shape) if self.params.eta is not None else np.broadcast_to(cmd, shape).copy()
        )

    def step(self, x, xdot, dt, command):
        """Advance to (``x`` [m], ``xdot`` [m/s]) over ``dt`` [s] under ``command`` [A]; return F [N]."""
        dt = check_dt(dt)
        if small_vector(x, xdot, command) and self.params.n == 2 and (
                self._x is None or self._x.shape == x.shape):
            return self._step_floats(x, xdot, dt, command)
        cmd = check_command(command, self.command_max, "A")
        x = np.asarray(x, dtype=float)
        xdot = np.asarray(xdot, dtype=float)
        if self._x is None:
            self._init(x, xdot, cmd)
        p = self.params
        if p.eta is None:
            u = np.broadcast_to(cmd, self._u.shape)
        else:  # exact solution of u' = -eta (u - cmd) for cmd held over the step
            u = cmd + (self._u - cmd) * math.exp(-p.eta * dt)
        shape = self._z.shape
        x0, v0, z0 = (a.ravel().tolist() for a in (self._x, self._xdot, self._z))
        x1 = np.broadcast_to(x, shape).ravel().tolist()
        v1 = np.broadcast_to(xdot, shape).ravel().tolist()
        # Split each step at its velocity reversal (if any), then advance z exactly.
        xt = [turning_point(*e, dt) for e in zip(x0, v0, x1, v1, strict=True)]
        if self._z.size <= 16 and p.n == 2:  # few dampers: the float loop beats NumPy's overhead
            A, b, g = p.A, p.beta, p.gamma
            zl = [
                advance_z_scalar(advance_z_scalar(zz, t - a, A, b, g), e - t, A, b, g)
                for zz, a, t, e in zip(z0, x0, xt, x1, strict=True)
            ]
            z = np.array(zl).reshape(shape)
        else:
            xt = np.array(xt).reshape(shape)
            z = advance_z(
                advance_z(self._z, xt - self._x, p.A, p.beta, p.gamma, p.n),
                x - xt,
                p.A,
                p.beta,
                p.gamma,
                p.n,
            )
        f = boucwen_force(x, xdot, z, u, p)
        self._x = np.broadcast_to(x, self._z.shape).copy()
        self._xdot = np.broadcast_to(xdot, self._z.shape).copy()
        self._z = z
        self._u = np.array(u, dtype=float)
        return as_output(f)

    def _step_floats(self, x, xdot, dt, command):
        # step() for a few dampers (1-d float64, n = 2) on Python floats: the same operations
        # in the same order as the array path (tests/damper/test_damper_paths.py).
        p = self.params
        cl = command.tolist()
        check_command_floats(cl, self.command_max, "A")
        x1, v1 = x.tolist(), xdot.tolist()
        if self._x is None:
            x0, v0, z0 = x1, v1, [0.0] * len(x1)
            u0 = [0.0] * len(x1) if p.eta is not None else cl
        else:
            x0, v0, z0, u0 = (a.tolist() for a in (self._x, self._xdot, self._z, self._u))
        decay = None if p.eta is None else math.exp(-p.eta * dt)
        A, b, g = p.A, p.beta, p.gamma
        c0a, c0b, k0, aa, ab = p.c0a, p.c0b, p.k0, p.alpha_a, p.alpha_b
        zl, ul, fl = [], [], []
        for xa, va, za, ua, xe, ve, c in zip(x0, v0, z0, u0, x1, v1, cl, strict=True):
            u = c if decay is None else c + (ua - c) * decay
            t = turning_point(xa, va, xe, ve, dt)
            z = advance_z_scalar(advance_z_scalar(za, t - xa, A, b, g), xe - t, A, b, g)
            zl.append(z)
            ul.append(u)
            fl.append((c0a + c0b * u) * ve + k0 * xe + (aa + ab * u) * z)
        check_finite_floats(fl)
        self._x, self._xdot = x.copy(), xdot.copy()
        self._z, self._u = np.array(zl), np.array(ul)
        return np.array(fl)

    def force_at(self, x, xdot, command):
        """Force [N] at the present ``z`` if ``command`` [A] acted at once (no lag, no step)."""
        z = 0.0 if self._z is None else self._z
        return as_output(
            boucwen_force(
                np.asarray(x, float),
                np.asarray(xdot, float),
                z,
                np.asarray(command, float),
                self.params,
            )
        )

    def command_for_force(self, f_wanted, x, xdot):
        """Current [A] in ``[0, current_max]`` giving ``f_wanted`` [N] at once (closed form).

        Eq. 5.1 is linear in ``i`` at the present ``z``:
        ``i = (F - c0a ẋ - k0 x - αa z) / (c0b ẋ + αb z)``, saturated to the range (the
        end with the nearer force when ``F`` lies outside ``[F(0), F(i_max)]``).
        """
        if small_vector(f_wanted, x, xdot) and (self._z is None or self._z.shape in (x.shape, ())):
            return np.array(self.command_for_force_floats(f_wanted.tolist(), x.tolist(), xdot.tolist()))
        p = self.params
        x = np.asarray(x, dtype=float)
        xdot = np.asarray(xdot, dtype=float)
        z = 0.0 if self._z is None else self._z
        f = np.asarray(f_wanted, dtype=float)
        slope = p.c0b * xdot + p.alpha_b * z
        with np.errstate(all="ignore"):
            u = (f - p.c0a * xdot - p.k0 * x - p.alpha_a * z) / slope
        f_lo = boucwen_force(x, xdot, z, 0.0, p)
        f_hi = boucwen_force(x, xdot, z, self.command_max, p)
        return saturate(u, f, f_lo, f_hi, self.command_max)

    def command_for_force_floats(self, f_wanted: list, x: list, xdot: list) -> list:
        """:meth:`command_for_force` on lists of floats, one entry per damper (same arithmetic)."""
        p = self.params
        z = [0.0] * len(x) if self._z is None else state_list(self._z, len(x))
        imax = self.command_max
        c0a, c0b, k0, aa, ab = p.c0a, p.c0b, p.k0, p.alpha_a, p.alpha_b
        c_lo, a_lo = c0a + c0b * 0.0, aa + ab * 0.0
        c_hi, a_hi = c0a + c0b * imax, aa + ab * imax
        out = []
        for f, xi, v, zi in zip(f_wanted, x, xdot, z, strict=True):
            u = ieee_div(f - c0a * v - k0 * xi - aa * zi, c0b * v + ab * zi)
            f_lo = c_lo * v + k0 * xi + a_lo * zi
            f_hi = c_hi * v + k0 * xi + a_hi * zi
            out.append(saturate_float(u, f, f_lo, f_hi, imax))
        return out

    def force_envelope(self, v, x=None):
        """Post-yield force range ``(f_min, f_max)`` [N] at velocity ``v`` [m/s].

        Uses the saturated hysteretic variable ``z = z_sat sgn(v)`` (sustained motion) and
        the displacement ``x`` (default: the present one, 0 before the first step), at
        current 0 and ``current_max``.
        """
        if (small_vector(v) if x is None else small_vector(v, x)) and (
                self._x is None or self._x.shape in (v.shape, ())):
            lo, hi = self.force_envelope_floats(v.tolist(), None if x is None else x.tolist())
            return np.array(lo), np.array(hi)
        v = np.asarray(v, dtype=float)
        if x is None:
            x = 0.0 if self._x is None else self._x
        z = self._zsat * np.sign(v)
        f0 = boucwen_force(x, v, z, 0.0, self.params)
        f1 = boucwen_force(x, v, z, self.command_max, self.params)
        return as_output(np.minimum(f0, f1)), as_output(np.maximum(f0, f1))

    def force_envelope_floats(self, v: list, x: list | None = None) -> tuple[list, list]:
        """:meth:`force_envelope` on lists of floats (``x`` None: the present displacement)."""
        p = self.params
        if x is None:
            x = [0.0] * len(v) if self._x is None else state_list(self._x, len(v))
        imax, zs, k0 = self.command_max, self._zsat, p.k0
        c_lo, a_lo = p.c0a + p.c0b * 0.0, p.alpha_a + p.alpha_b * 0.0
        c_hi, a_hi = p.c0a + p.c0b * imax, p.alpha_a + p.alpha_b * imax
        lo, hi = [], []
        for vi, xi in zip(v, x, strict=True):
            z = zs * (1.0 if vi > 0 else -1.0 if vi < 0 else 0.0 if vi == 0 else math.nan)
            f0 = c_lo * vi + k0 * xi + a_lo * z
            f1 = c_hi * vi + k0 * xi + a_hi * z
            if f1 < f0:
                f0, f1 = f1, f0
            lo.append(f0)
            hi.append(f1)
        check_finite_floats(lo)
        check_finite_floats(hi)
        return lo, hi
