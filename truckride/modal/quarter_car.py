"""Two-DOF quarter car (thesis ch. 4, Table 4.2 after Blanchard 2003) and its invariant points.

Sprung mass ``m_s`` on the suspension (``k_s``, ``c_s``, plus a force input for semi-active
dampers) on the unsprung mass ``m_u`` on the tire (``k_t``, ``c_t``) on the road ``z_r``.

Invariant points (Hedrick & Butsuen 1990): with a lossless tire, whatever force the suspension
makes, the sprung-mass acceleration at the wheel-hop frequency ``ω₁ = sqrt(k_t/m_u)`` is
``z̈_s/z_r = k_t/m_s``, and the suspension deflection at ``ω₂ = sqrt(k_t/(m_s + m_u))`` is
``(z_u − z_s)/z_r = (m_s + m_u)/m_s``. Derivation: the unsprung equation at ``ω₁`` forces the
suspension force to ``−k_t z_r``; the sum of both equations at ``ω₂`` fixes the deflection.

References
----------
.. [1] J. K. Hedrick, T. Butsuen, "Invariant properties of automotive suspensions", Proc. IMechE
   D 204 (1990) 21–27.
.. [2] P. J. Blanchard, *Semi-active suspension of a quarter car*, 2003 (parameters via thesis
   Table 4.2).
"""

from __future__ import annotations

import math

import numpy as np

from truckride.modal.system import LinearModel, SystemBuilder
from truckride.params import QuarterCarParams, load_quarter_car

__all__ = ["build_quarter_car", "quarter_car_tf", "invariant_points", "quarter_car_range_warnings"]


def build_quarter_car(params="thesis", *, damping: float | None = None) -> LinearModel:
    """The quarter car as a named :class:`LinearModel`.

    Parameters
    ----------
    params : QuarterCarParams or str
        Set name (``thesis``) or TOML path.
    damping : float, optional
        Override of the passive damper ``c_s`` [N·s/m].

    Returns
    -------
    LinearModel
        Inputs ``road_z`` [m], ``road_v`` [m/s], ``susp_force`` [N] (tension +); outputs
        ``body_acc``, ``wheel_acc`` [m/s²], ``body_disp`` [m], ``susp_defl`` [m] (compression +,
        i.e. ``z_u − z_s``), ``susp_rate`` [m/s], ``tire_force`` [N] (dynamic, compression +).
    """
    p: QuarterCarParams = load_quarter_car(params)
    cs = p.damping if damping is None else float(damping)
    sb = SystemBuilder()
    sb.add_body(["body"], [[p.sprung_mass]])
    sb.add_body(["wheel"], [[p.unsprung_mass]])
    body, wheel = sb.unit("body"), sb.unit("wheel")
    sb.spring("susp", body, wheel, p.spring_rate, cs)
    sb.tire("tire", wheel, "road", p.tire_stiffness, p.tire_damping)
    sb.force_input("susp_force", body, wheel)
    sb.output("body_acc", "acc", body, unit="m/s^2")
    sb.output("wheel_acc", "acc", wheel, unit="m/s^2")
    sb.output("body_disp", "disp", body, unit="m")
    sb.output("susp_defl", "deflection", "susp", unit="m")
    sb.output("susp_rate", "rate", "susp", unit="m/s")
    sb.output("tire_force", "force", "tire", unit="N")
    return sb.build({"model": "quarter_car", "params": p.name, "axle_x": [0.0], "axles": ["road"],
                     "rigid_translation": [1.0, 1.0], "damping": cs})


def quarter_car_tf(params, f, *, damping: float | None = None) -> dict[str, np.ndarray]:
    """Closed-form transfer functions from road displacement (independent of the state space).

    ``Δ = (m_s s² + c_s s + k_s)(m_u s² + (c_s + c_t)s + k_s + k_t) − (c_s s + k_s)²``,
    ``Z_s/Z_r = (c_s s + k_s)(c_t s + k_t)/Δ``,
    ``Z_u/Z_r = (m_s s² + c_s s + k_s)(c_t s + k_t)/Δ``.

    Returns ``body_acc`` (s² Z_s/Z_r) [1/s²], ``susp_defl`` ((Z_u − Z_s)/Z_r) [-] and
    ``tire_force`` ((k_t + c_t s)(1 − Z_u/Z_r)) [N/m] at ``f`` [Hz].
    """
    p = load_quarter_car(params)
    cs = p.damping if damping is None else float(damping)
    s = 2j * np.pi * np.asarray(f, float)
    ms, mu, ks, kt, ct = p.sprung_mass, p.unsprung_mass, p.spring_rate, p.tire_stiffness, p.tire_damping
    delta = (ms * s**2 + cs * s + ks) * (mu * s**2 + (cs + ct) * s + ks + kt) - (cs * s + ks) ** 2
    zs = (cs * s + ks) * (ct * s + kt) / delta
    zu = (ms * s**2 + cs * s + ks) * (ct * s + kt) / delta
    return {"body_acc": s**2 * zs, "susp_defl": zu - zs, "tire_force": (kt + ct * s) * (1 - zu)}


def invariant_points(params="thesis") -> dict[str, dict[str, float]]:
    """Frequencies [Hz] and transfer magnitudes fixed whatever the suspension force (lossless tire).

    Returns
    -------
    dict
        ``body_acc``: ``f = sqrt(k_t/m_u)/2π``, ``|z̈_s/z_r| = k_t/m_s`` [1/s²];
        ``susp_defl``: ``f = sqrt(k_t/(m_s+m_u))/2π``, ``|(z_u − z_s)/z_r| = (m_s+m_u)/m_s`` [-].
    """
    p = load_quarter_car(params)
    ms, mu, kt = p.sprung_mass, p.unsprung_mass, p.tire_stiffness
    return {
        "body_acc": {"frequency_hz": math.sqrt(kt / mu) / (2 * math.pi), "magnitude": kt / ms},
        "susp_defl": {"frequency_hz": math.sqrt(kt / (ms + mu)) / (2 * math.pi), "magnitude": (ms + mu) / ms},
    }


def quarter_car_range_warnings(signals, params="thesis", *, clearances: dict | None = None) -> list[str]:
    """:func:`truckride.range_checks.modal_range_warnings` of a quarter-car study run (analytic or MuJoCo).

    Parameters
    ----------
    signals : truckride.signals.Signals
        :meth:`truckride.studies.quarter_car.QuarterCarRun.signals`: ``tire_force`` [N] (dynamic,
        compression positive) and ``travel`` [m] (suspension extension from static, positive
        apart; or ``susp_defl``, compression positive).
    params : QuarterCarParams or str
        The quarter car that ran (its static wheel load ``(m_s + m_u) g``).
    clearances : dict, optional
        ``{"quarter car": (bump, rebound)}`` [m]; default the
        :data:`~truckride.params.vehicle.DEFAULT_BUMP_CLEARANCE` /
        ``DEFAULT_REBOUND_CLEARANCE`` (the quarter car's parameters have none).

    Returns
    -------
    list of str
        One line per finding; empty when the run stayed in range.
    """
    from truckride.range_checks import modal_range_warnings
    from truckride.signals import Signals

    ch = {}
    if "tire_force" in signals:
        ch["tire_force"] = np.asarray(signals["tire_force"], float)
    if "susp_defl" in signals:
        ch["susp_defl"] = np.asarray(signals["susp_defl"], float)
    elif "travel" in signals:
        ch["susp_defl"] = -np.asarray(signals["travel"], float)  # extension + -> compression +
    return modal_range_warnings(Signals(signals.t, ch), build_quarter_car(params), clearances=clearances)
