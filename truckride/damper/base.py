"""The interface every damper model offers, and the input checks they share.

Sign convention (stated once for the damper package)
----------------------------------------------------
``x`` [m] is the damper's relative displacement (extension positive: the distance between
its mounts minus the mid-stroke length), ``xdot`` [m/s] its rate, and the returned force
``F`` [N] is the tension in the damper (positive pulls the mounts together). A passive
viscous damper has ``F = c * xdot``; a damper is dissipative when ``F * xdot >= 0`` on
average, and the *semi-active constraint* is that a controller can only choose ``F``
inside :meth:`Damper.force_envelope` at the present velocity.

All models accept scalars or arrays (one entry per damper, e.g. the 4 corners of a truck);
the internal state takes the broadcast shape of the first :meth:`Damper.step` after
:meth:`Damper.reset`.

Few dampers: float loops
------------------------
A truck has 4 dampers and is stepped at 1 kHz, where NumPy's per-call overhead (~0.5 µs a
ufunc, ~1.5 µs a reduction) costs more than the arithmetic. The models choose by the type of
their inputs: for 1-d float64 arrays of at most :data:`SMALL` entries (:func:`small_vector`;
and for Python/NumPy float scalars where noted) they run the same formulas, in the same
operation order, on Python floats; anything else takes NumPy. Models may also offer
``force_envelope_floats(v, x)`` and ``command_for_force_floats(f, x, xdot)`` on lists of
floats, which the ECU (:class:`truckride.control.ECU`) chains without building arrays in
between. ``tests/damper/test_damper_paths.py`` checks the float loops against the NumPy path
(the same states as one block of more than :data:`SMALL` dampers) bit for bit, and both against
closed forms.
"""

from __future__ import annotations

import math
from typing import Protocol, runtime_checkable

import numpy as np

from truckride.errors import InputError, UnstableSimulationError

__all__ = ["Damper", "check_dt", "check_command", "as_output", "SMALL", "small_vector",
           "check_command_floats", "check_finite_floats", "saturate", "saturate_float",
           "ieee_div", "state_list"]

#: Up to this many dampers the per-element float loops beat NumPy (measured ~7x at 4 corners).
SMALL = 16


@runtime_checkable
class Damper(Protocol):
    """What controllers and simulations may rely on for any damper model.

    Attributes
    ----------
    command_max : float
        Largest command (current [A], voltage [V] or normalised [-]); commands run 0…max.
    command_unit : str
        Unit of the command, e.g. ``"A"``.
    """

    command_max: float
    command_unit: str

    def reset(self) -> None:
        """Forget all internal state (the next step starts at rest)."""

    def step(self, x, xdot, dt: float, command):
        """Advance the internal state over ``dt`` [s] to (``x``, ``xdot``) and return ``F`` [N].

        ``command`` is held constant over the step (zero-order hold, as an ECU does).
        """

    def force_at(self, x, xdot, command):
        """Force [N] at the present internal state if ``command`` acted at once (no lag)."""

    def force_envelope(self, v, x=None):
        """``(f_min, f_max)`` [N] the damper can produce at velocity ``v`` [m/s]."""

    @property
    def state(self) -> dict:
        """Copy of the internal state arrays (empty before the first step)."""


def check_dt(dt) -> float:
    """Time step [s] as float; InputError unless finite and > 0."""
    try:
        v = float(dt)
    except (TypeError, ValueError):
        raise InputError(f"time step dt must be a number > 0 s, got {dt!r}") from None
    if not (v > 0 and math.isfinite(v)):
        raise InputError(f"time step dt must be a finite number > 0 s, got {v:g}")
    return v


def check_command(command, cmax: float, unit: str) -> np.ndarray:
    """Command as an array; InputError unless every entry is in ``[0, cmax]``.

    The check is two reductions (no per-element Python) so it stays cheap in the step loop;
    a small float64 vector (:func:`small_vector`) is checked on Python floats instead, which
    is cheaper still (same rule, same message).
    """
    if small_vector(command):
        check_command_floats(command.tolist(), cmax, unit)
        return command
    c = np.asarray(command, dtype=float)
    lo, hi = (c.min(), c.max()) if c.ndim else (c, c)
    if not (lo >= 0.0 and hi <= cmax):  # NaN fails both comparisons
        bad = c.flat[int(np.argmax(~((c >= 0) & (c <= cmax))))] if c.ndim else float(c)
        raise InputError(f"damper command must be in [0, {cmax:g}] {unit}, got {float(bad):g}")
    return c


def as_output(f):
    """Return a float for 0-d results, else the array; raise if the force is not finite."""
    if small_vector(f):
        check_finite_floats(f.tolist())
        return f
    f = np.asarray(f)
    if not np.all(np.isfinite(f)):
        raise UnstableSimulationError("damper force is not finite (diverged or invalid input)")
    return float(f) if f.ndim == 0 else f


def small_vector(*arrays) -> bool:
    """True when every argument is a 1-d float64 ndarray of one length <= :data:`SMALL`.

    The test the models use to choose the float loops; anything else (scalars, other
    dtypes, broadcasting shapes, many dampers) takes the array path.
    """
    n = -1
    for a in arrays:
        if type(a) is not np.ndarray or a.ndim != 1 or a.dtype.char != "d":
            return False
        if n < 0:
            n = a.shape[0]
            if n > SMALL:
                return False
        elif a.shape[0] != n:
            return False
    return True


def check_command_floats(commands: list, cmax: float, unit: str) -> None:
    """:func:`check_command` on a list of floats (same rule, same message, first bad entry)."""
    for c in commands:
        if not (0.0 <= c <= cmax):  # NaN fails
            raise InputError(f"damper command must be in [0, {cmax:g}] {unit}, got {float(c):g}")


def check_finite_floats(values: list) -> None:
    """:func:`as_output`'s finiteness check on a list of floats."""
    for f in values:
        if f - f != 0.0:  # inf - inf and NaN - NaN are NaN; finite - finite is 0
            raise UnstableSimulationError("damper force is not finite (diverged or invalid input)")


def saturate(u, f, f_lo, f_hi, umax):
    """Clip ``u`` to ``[0, umax]``; outside ``[F(0), F(umax)]`` return the nearer end.

    The saturation rule of every inverse model: ``f_lo``, ``f_hi`` [N] are the forces at
    command 0 and ``umax``; a wanted force ``f`` beyond either gets that end's command.
    """
    f = np.asarray(f, dtype=float)
    s = np.where(np.asarray(f_hi) >= np.asarray(f_lo), 1.0, -1.0)
    u = np.clip(np.nan_to_num(u, nan=0.0, posinf=umax, neginf=0.0), 0.0, umax)
    u = np.where(s * (f - f_lo) <= 0, 0.0, np.where(s * (f - f_hi) >= 0, umax, u))
    return float(u) if u.ndim == 0 else u


def saturate_float(u: float, f: float, f_lo: float, f_hi: float, umax: float) -> float:
    """:func:`saturate` for one value: the same comparisons in the same order, on floats."""
    s = 1.0 if f_hi >= f_lo else -1.0
    if s * (f - f_lo) <= 0:
        return 0.0
    if s * (f - f_hi) >= 0:
        return umax
    if u != u:  # np.nan_to_num(nan=0), then np.clip(0, umax) as NumPy evaluates it
        return 0.0
    u = u if u > 0.0 else 0.0
    return u if u < umax else umax


def ieee_div(a: float, b: float) -> float:
    """``a / b`` on floats with IEEE semantics for ``b == 0`` (what NumPy gives, without the error)."""
    if b != 0.0:  # NaN included
        return a / b
    if a != a or a == 0.0:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


def state_list(a: np.ndarray, n: int) -> list:
    """A state array as a list of ``n`` floats, broadcast as the array path would (e.g. the 0-d
    state of a damper stepped with scalars, read by an ECU with one corner)."""
    return a.tolist() if a.shape == (n,) else np.broadcast_to(a, (n,)).tolist()
