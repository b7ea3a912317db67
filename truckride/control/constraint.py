"""The semi-active constraint, enforced here and nowhere else.

A semi-active damper can only dissipate: its force (tension ``F``, extension rate ``v``; see
:mod:`truckride.control.base`) obeys ``F · v >= 0``, and it can only make forces inside its
envelope ``[f_lo(v), f_hi(v)]`` at the present velocity
(:meth:`truckride.damper.Damper.force_envelope`; for a viscous damper ``c_min v … c_max v``,
thesis eq. 4.7). :func:`semi_active_clip` projects a wanted force onto the intersection of
the two sets and says where it had to.

The constraint is the reason the clipped laws of thesis eqs. 4.7, 4.19 and 4.26 take the form
``max[c_min, min[F/v, c_max]]``: the projection of ``F`` onto ``[c_min v, c_max v]`` is that.
"""

from __future__ import annotations

import numpy as np

__all__ = ["semi_active_clip", "semi_active_clip_floats"]


def semi_active_clip(f_wanted, v_rel, f_lo, f_hi):
    """Project a wanted force onto what a semi-active damper can do.

    Parameters
    ----------
    f_wanted : array_like
        Wanted damper tension [N] (may be active).
    v_rel : array_like
        Extension rate [m/s].
    f_lo, f_hi : array_like
        Envelope of the damper at ``v_rel`` [N] (``f_lo <= f_hi``).

    Returns
    -------
    f : ndarray
        The nearest force in ``[f_lo, f_hi] ∩ {F : F v_rel >= 0}`` [N]. Where the envelope lies
        wholly on the active side (possible only for a hysteretic model near a reversal), the
        envelope end nearest zero force is returned.
    clipped : ndarray of bool
        True where ``f`` differs from ``f_wanted`` (a projection returns an admissible request
        bit for bit, so the comparison is exact).
    """
    fw = np.asarray(f_wanted, dtype=float)
    v = np.asarray(v_rel, dtype=float)
    lo = np.asarray(f_lo, dtype=float)
    hi = np.asarray(f_hi, dtype=float)
    # Dissipative half-line: F >= 0 when v > 0, F <= 0 when v < 0, F = 0 when v = 0.
    lo_d = np.where(v < 0, lo, np.maximum(lo, 0.0))
    hi_d = np.where(v > 0, hi, np.minimum(hi, 0.0))
    f = np.minimum(np.maximum(fw, lo_d), hi_d)
    empty = lo_d > hi_d
    if empty.any():
        # No dissipative force is available: the least active one is the envelope end nearest 0.
        f = np.where(empty, np.where(np.abs(lo) < np.abs(hi), lo, hi), f)
    return f, f != fw


def semi_active_clip_floats(f_wanted: list, v_rel: list, f_lo: list, f_hi: list) -> tuple[list, list]:
    """:func:`semi_active_clip` on lists of floats (the ECU's path for a few corners).

    The same projection, written with the comparisons NumPy's ``maximum``/``minimum``/``where``
    make (NaN propagation included), so the result equals the array version bit for bit
    (``tests/control/test_control_laws.py``); for 4 corners it costs ~1 µs instead of ~7.

    Returns
    -------
    f : list of float
        Admissible forces [N].
    clipped : list of bool
    """
    f_out, clipped = [], []
    for fw, v, lo, hi in zip(f_wanted, v_rel, f_lo, f_hi, strict=True):
        lo_d = lo if v < 0 else (0.0 if 0.0 > lo else lo)  # np.maximum(lo, 0.0)
        hi_d = hi if v > 0 else (0.0 if 0.0 < hi else hi)  # np.minimum(hi, 0.0)
        f = lo_d if (lo_d > fw or lo_d != lo_d) else fw  # np.maximum(fw, lo_d), NaN from either
        f = hi_d if (hi_d < f or hi_d != hi_d) else f  # np.minimum(f, hi_d)
        if lo_d > hi_d:  # no dissipative force available: the envelope end nearest 0
            f = lo if abs(lo) < abs(hi) else hi
        f_out.append(f)
        clipped.append(f != fw)
    return f_out, clipped
