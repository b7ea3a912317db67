"""Ideal semi-active dampers: continuously variable viscous and on-off.

Both are memoryless viscous dampers ``F = c(u) ẋ``; they are what the skyhook/groundhook
literature (thesis Ch. 4) assumes, and the reference against which an MR model's lag and
hysteresis are judged. The command is normalised:

* :class:`IdealVariableDamper`: ``c = c_min + u (c_max - c_min)``, ``u`` in [0, 1];
* :class:`OnOffDamper`: ``c = c_on`` if ``u >= 0.5`` else ``c_off``.

Default coefficients are the viscous part of thesis Table 5.7 (Ho et al. 2013) at 0 A and
1 A: ``c0a = 6949`` and ``c0a + c0b = 67738`` N s/m, so the ideal and the MR model of the
same thesis chapter span the same range.
"""

from __future__ import annotations

import math

import numpy as np

from truckride._validate import positive
from truckride.damper.base import (
    as_output,
    check_command,
    check_command_floats,
    check_dt,
    check_finite_floats,
    saturate,
    saturate_float,
    small_vector,
)
from truckride.errors import InputError

__all__ = ["IdealVariableDamper", "OnOffDamper", "ViscousDamper"]

_FLOAT = (float, np.float64)


class _Memoryless:
    """Viscous ``F = c(u) ẋ`` with ``c`` between ``c_lo`` and ``c_hi``; subclasses define ``c(u)``.

    Besides the array methods, every model has the float-list kernels of the small-vector fast
    path (:mod:`truckride.damper.base`): ``_forces_floats`` (the step), ``force_envelope_floats``
    and ``command_for_force_floats``; the array methods use them for <= :data:`~truckride.damper.base.SMALL`
    dampers, with the same operations in the same order (bit-identical results).
    """

    command_max = 1.0
    command_unit = "-"
    bank = False  #: per-corner coefficient arrays (:meth:`corner_bank`): array path only

    def reset(self) -> None:
        """Nothing to forget (memoryless); kept for the common interface."""

    @property
    def state(self) -> dict:
        """Empty: the damper has no internal state."""
        return {}

    def coefficient(self, command):
        raise NotImplementedError

    @classmethod
    def corner_bank(cls, lo, hi):
        """One damper object for many corners with their own coefficients ``lo``, ``hi`` [N s/m] (arrays).

        The same element-wise arithmetic as one damper per corner (the array path; the float
        kernels, which hold scalar coefficients, are switched off), so a semi-active ECU can
        serve every corner of a truck — or of a fleet — in one call (``truckride.truck.semi_active``).
        """
        lo = np.array(lo, dtype=float)
        hi = np.array(hi, dtype=float)
        if lo.ndim != 1 or lo.shape != hi.shape or lo.size == 0:
            raise InputError(f"a damper bank needs 1-d coefficient arrays of one length, got {lo.shape} and {hi.shape}")
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(lo >= 0) and np.all(lo < hi)):
            raise InputError("a damper bank needs finite coefficients with 0 <= low < high at every corner")
        d = cls.__new__(cls)
        d.c_lo, d.c_hi, d.bank = lo, hi, True
        d.force_envelope_floats = None  # the ECU's small-vector kernels are scalar-coefficient code
        d.command_for_force_floats = None
        return d

    def _forces_floats(self, xdot: list, command: list) -> list:  # pragma: no cover - interface
        raise NotImplementedError

    def step(self, x, xdot, dt, command):
        """Force ``c(u) ẋ`` [N] at velocity ``xdot`` [m/s] (``x`` is unused)."""
        check_dt(dt)
        if not self.bank and small_vector(xdot, command):
            return np.array(self._forces_floats(xdot.tolist(), command.tolist()))
        if not self.bank and type(xdot) in _FLOAT and type(command) in _FLOAT:
            return self._forces_floats([float(xdot)], [float(command)])[0]
        c = self.coefficient(check_command(command, 1.0, "(normalised)"))
        return as_output(c * np.asarray(xdot, dtype=float))

    def force_at(self, x, xdot, command):
        """Same as :meth:`step` (no state, no lag)."""
        return as_output(
            self.coefficient(np.asarray(command, dtype=float)) * np.asarray(xdot, dtype=float)
        )

    def force_envelope(self, v, x=None):
        """``(min, max)`` of ``c_lo v`` and ``c_hi v`` [N] at velocity ``v`` [m/s]."""
        if not self.bank and small_vector(v):
            lo, hi = self.force_envelope_floats(v.tolist())
            return np.array(lo), np.array(hi)
        v = np.asarray(v, dtype=float)
        f0, f1 = self.c_lo * v, self.c_hi * v
        return as_output(np.minimum(f0, f1)), as_output(np.maximum(f0, f1))

    def force_envelope_floats(self, v: list, x: list | None = None) -> tuple[list, list]:
        """:meth:`force_envelope` on a list of velocities [m/s]: lists ``(f_min, f_max)`` [N]."""
        cl, ch = self.c_lo, self.c_hi
        lo, hi = [], []
        for vi in v:
            f0, f1 = cl * vi, ch * vi
            if f1 < f0:  # np.minimum / np.maximum for finite values (NaN is refused below)
                f0, f1 = f1, f0
            lo.append(f0)
            hi.append(f1)
        check_finite_floats(lo)
        check_finite_floats(hi)
        return lo, hi


class IdealVariableDamper(_Memoryless):
    """Continuously variable viscous damper, ``c = c_min + u (c_max - c_min)``.

    Parameters
    ----------
    c_min, c_max : float
        Smallest and largest damping coefficient [N s/m], ``0 <= c_min < c_max``.
    """

    def __init__(self, c_min: float = 6949.0, c_max: float = 67738.0):
        self.c_lo = positive("c_min", c_min, "N s/m") if c_min != 0 else 0.0
        self.c_hi = positive("c_max", c_max, "N s/m")
        if not self.c_lo < self.c_hi:
            raise InputError(f"c_max must exceed c_min, got c_min={c_min:g}, c_max={c_max:g} N s/m")

    def coefficient(self, command):
        """Damping coefficient [N s/m] for normalised command ``u``."""
        return self.c_lo + command * (self.c_hi - self.c_lo)

    def _forces_floats(self, xdot, command):
        check_command_floats(command, 1.0, "(normalised)")
        cl, cd = self.c_lo, self.c_hi - self.c_lo
        out = [(cl + u * cd) * v for u, v in zip(command, xdot, strict=True)]
        check_finite_floats(out)
        return out

    def command_for_force(self, f_wanted, x, xdot):
        """Normalised command for ``f_wanted`` [N]: ``u = (F/ẋ - c_min)/(c_max - c_min)``, saturated."""
        if not self.bank and small_vector(f_wanted, xdot):
            return np.array(self.command_for_force_floats(f_wanted.tolist(), None, xdot.tolist()))
        v = np.asarray(xdot, dtype=float)
        f = np.asarray(f_wanted, dtype=float)
        with np.errstate(all="ignore"):
            u = (f / v - self.c_lo) / (self.c_hi - self.c_lo)
        return saturate(u, f, self.c_lo * v, self.c_hi * v, 1.0)

    def command_for_force_floats(self, f_wanted: list, x, xdot: list) -> list:
        """:meth:`command_for_force` on lists of floats (``x`` unused)."""
        cl, ch = self.c_lo, self.c_hi
        cd = ch - cl
        out = []
        for f, v in zip(f_wanted, xdot, strict=True):
            # v == 0 reaches the interior branch only for a NaN force, where NumPy gives NaN -> 0
            u = (f / v - cl) / cd if v != 0.0 else math.nan
            out.append(saturate_float(u, f, cl * v, ch * v, 1.0))
        return out


class OnOffDamper(_Memoryless):
    """Two-state viscous damper: ``c_on`` for command >= 0.5, else ``c_off``.

    Parameters
    ----------
    c_off, c_on : float
        Damping coefficients [N s/m], ``0 <= c_off < c_on``.
    """

    def __init__(self, c_off: float = 6949.0, c_on: float = 67738.0):
        self.c_lo = positive("c_off", c_off, "N s/m") if c_off != 0 else 0.0
        self.c_hi = positive("c_on", c_on, "N s/m")
        if not self.c_lo < self.c_hi:
            raise InputError(f"c_on must exceed c_off, got c_off={c_off:g}, c_on={c_on:g} N s/m")

    def coefficient(self, command):
        """``c_on`` where command >= 0.5, else ``c_off`` [N s/m]."""
        return np.where(np.asarray(command) >= 0.5, self.c_hi, self.c_lo)

    def _forces_floats(self, xdot, command):
        check_command_floats(command, 1.0, "(normalised)")
        cl, ch = self.c_lo, self.c_hi
        out = [(ch if u >= 0.5 else cl) * v for u, v in zip(command, xdot, strict=True)]
        check_finite_floats(out)
        return out

    def command_for_force(self, f_wanted, x, xdot):
        """1 where ``c_on ẋ`` is nearer ``f_wanted`` [N] than ``c_off ẋ``, else 0."""
        if not self.bank and small_vector(f_wanted, xdot):
            return np.array(self.command_for_force_floats(f_wanted.tolist(), None, xdot.tolist()))
        v = np.asarray(xdot, dtype=float)
        f = np.asarray(f_wanted, dtype=float)
        u = np.where(np.abs(self.c_hi * v - f) < np.abs(self.c_lo * v - f), 1.0, 0.0)
        return float(u) if u.ndim == 0 else u

    def command_for_force_floats(self, f_wanted: list, x, xdot: list) -> list:
        """:meth:`command_for_force` on lists of floats (``x`` unused)."""
        cl, ch = self.c_lo, self.c_hi
        return [1.0 if abs(ch * v - f) < abs(cl * v - f) else 0.0
                for f, v in zip(f_wanted, xdot, strict=True)]


class ViscousDamper(_Memoryless):
    """Passive linear damper ``F = c ẋ`` (command ignored; the passive reference).

    Parameters
    ----------
    c : float
        Damping coefficient [N s/m].
    """

    def __init__(self, c: float):
        self.c_lo = self.c_hi = positive("c", c, "N s/m")

    def coefficient(self, command):
        """The constant coefficient [N s/m]."""
        return self.c_lo

    def _forces_floats(self, xdot, command):
        check_command_floats(command, 1.0, "(normalised)")
        c = self.c_lo
        out = [c * v for v in xdot]
        check_finite_floats(out)
        return out

    def command_for_force(self, f_wanted, x, xdot):
        """Closed form of the saturated inverse: 0 where ``f_wanted <= c ẋ`` [N], else 1.

        The force does not depend on the command, so every command is "nearest"; this is the
        answer :func:`~truckride.damper.inverse_command`'s bisection gives (its saturation
        rule picks the lower end when the wanted force is not above the one available), except
        for a NaN request, which gets 0 here.
        """
        f = np.asarray(f_wanted, dtype=float)
        v = np.asarray(xdot, dtype=float)
        u = np.where(f > self.c_lo * v, 1.0, 0.0)
        return float(u) if u.ndim == 0 else u

    def command_for_force_floats(self, f_wanted: list, x, xdot: list) -> list:
        """:meth:`command_for_force` on lists of floats (``x`` unused)."""
        c = self.c_lo
        return [1.0 if f > c * v else 0.0 for f, v in zip(f_wanted, xdot, strict=True)]
