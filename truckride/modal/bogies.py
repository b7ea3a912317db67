"""Axles of the pitch-plane model: single axles, load-sharing bogies and air springs.

Model
-----
Every axle is one unsprung mass ``<axle>_axle`` [m] on its tires (spring + damper to the road
input ``road_<axle>``) and keeps its own damper ``<axle>_susp`` between the frame at its station
and the axle (and its force input ``<axle>_susp_force``).  What carries the load:

* **Single axle** (no bogie): its spring, rate ``suspension.spring_rate``, in ``<axle>_susp`` with
  the damper (the two-axle truck of thesis Fig. 2.1, unchanged).
* **Bogie** (:class:`~truckride.params.BogieParams`, axles 1, 2 front first): one spring
  ``<a1>_<a2>_spring`` on the share-weighted deflection of the pair,

      d = s₁ (z₁ − f₁) + s₂ (z₂ − f₂),      V = ½ k_g d²                               (1)

  with ``z_i`` the axles, ``f_i`` the frame points that carry them and ``s_i`` the group's
  static shares (:func:`truckride.params.statics.bogie_shares`).  The pair's differential motion
  (the bogie's pitch) meets no spring: only the tires resist it (Cebon 1999, *Handbook of
  vehicle–road interaction*, ch. 4: a frictionless load-sharing tandem).  Per kind:

  - ``walking_beam``: the beam pivoted on the frame at ``x_p = x₁ + a`` (a = s/2 + pivot_offset)
    carries both axles; ``s₁ = b/s``, ``s₂ = a/s`` (the lever rule), ``k_g = k₁ + k₂`` (the
    axles' leaf rates, at the pivot), ``f_i`` the frame at each axle station (the MuJoCo truck's
    tendon ½(δ₁ + δ₂) for a centred pivot; on a rigid frame ``s₁ f₁ + s₂ f₂`` is the frame at
    the pivot).  The beam's pitch ``θ_b = (z₂ − z₁)/s`` (rear up +) and its pivot's heave
    ``s₁ z₁ + s₂ z₂`` are an invertible linear map of (z₁, z₂), so the axle pair *is* the beam's
    heave + pitch DOFs; its own inertia ``J_b`` about the pivot adds ``½ J_b θ̇_b²``:
    ``M += J_b/s² (e₂ − e₁)(e₂ − e₁)ᵀ``.  With the frame held and the pivot still, the pitch
    frequency is √((k_t1 a² + k_t2 b²)/(J_b + m₁ a² + m₂ b²))/2π
    (:func:`truckride.suspension.bogie.walking_beam_pitch_frequency`).
  - ``equaliser``: each axle on its own leaf (rate k_i at the axle), the front leaf's front eye on
    a hanger and its rear eye on the rocker's front arm r₁, the rear leaf's front eye on the
    rear arm r₂ and its rear eye on a hanger.  The rocker, pivoted on the frame at the middle of
    the axles (``BogieParams`` gives no station: taken there), has no inertia and no friction
    in the linear model, so its angle ψ is a static (massless) DOF and is condensed out
    exactly: with the leaves' deflections δ₁ = u₁ + g₁ψ, δ₂ = u₂ − g₂ψ (g_i = β_i r_i, u_i the
    deflection with the rocker level), minimising ½(k₁δ₁² + k₂δ₂²) over ψ gives

        ψ = (k₂ g₂ u₂ − k₁ g₁ u₁)/(k₁ g₁² + k₂ g₂²),   k_g = (g₁ + g₂)² / (g₂²/k₁ + g₁²/k₂)   (2)

    on ``d = s₁ u₁ + s₂ u₂`` with ``s₁ = g₂/(g₁ + g₂)`` (eq. (3) of
    :mod:`truckride.suspension.bogie`), ``f_i = (1 − β_i) w(x_hanger,i) + β_i w(x_rocker)``; the
    rocker angle and the leaf deflections are outputs.  ``rocker_friction_moment`` (a band of
    static shares) is left out: a linear model has one equilibrium.
  - ``air``: the bags of both axles share one pressure (a connecting pipe, in its slow limit);
    ``s_i`` by the bags' effective areas and lever ratios, ``k_g = k₁ + k₂`` (the axles' air
    rates), ``f_i`` the frame at each axle.  For two equal axles with bags over the axles this is
    the shared gas volume exactly (``n p (ΣA)²/ΣV``); for unequal ones it is the same
    simplification as :func:`~truckride.params.statics.static_solution`'s bogie support.

* **Air axle**: its rate is ``AxleParams.air_rate``, the bags' slow limit (bag + reservoir at one
  pressure, polytropic).  ``air="zener"`` in :func:`~truckride.modal.build_pitch_plane` adds the
  linearised pipe (:meth:`AirSpringParams.zener`: k_area ∥ (k_bag in series with k_res ∥ c))
  as a Maxwell branch across the axle's damper stroke, the same element written about its slow
  limit (:func:`zener_maxwell`), one first-order state each (:func:`with_air_zener`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckride.errors import InputError
from truckride.params.statics import bogie_shares

__all__ = ["BogieGeometry", "bogie_geometry", "add_axles", "zener_maxwell", "with_air_zener", "group_name"]


def group_name(bogie) -> str:
    """Name of a bogie's spring and outputs: ``<front axle>_<rear axle>``."""
    return f"{bogie.axles[0]}_{bogie.axles[1]}"


@dataclass(frozen=True)
class BogieGeometry:
    """Kinematics of one bogie's load-sharing spring, eqs. (1)–(2).

    Attributes
    ----------
    shares : (float, float)
        s₁, s₂ (s₁ + s₂ = 1).
    rate : float
        k_g [N/m].
    top : list of (weight, station)
        ``Σ s_i f_i`` as weights on frame stations [m].
    pivot_x : float
        Station of the beam's pivot or of the rocker [m] (an air bogie: the load's centre).
    leaf : tuple or None
        Equaliser: ``(g₁, g₂, k₁, k₂, f₁, f₂)``, the ``f_i`` as ``[(weight, station)]``.
    """

    shares: tuple
    rate: float
    top: list
    pivot_x: float
    leaf: tuple | None = None


def bogie_geometry(params, bogie) -> BogieGeometry:
    """:class:`BogieGeometry` of ``bogie`` on ``params`` (eqs. (1)–(2)).

    Raises
    ------
    InputError
        An equaliser whose rocker arms reach past its axles.
    """
    by = {a.name: a for a in params.axles}
    a1, a2 = by[bogie.axles[0]], by[bogie.axles[1]]
    x1, x2 = a1.x, a2.x
    k1, k2 = a1.suspension.spring_rate, a2.suspension.spring_rate
    s1, s2 = bogie_shares(bogie, (a1, a2))
    if bogie.kind == "walking_beam":
        return BogieGeometry((s1, s2), k1 + k2, [(s1, x1), (s2, x2)], x1 + 0.5 * (x2 - x1) + bogie.pivot_offset)
    if bogie.kind == "air":
        return BogieGeometry((s1, s2), k1 + k2, [(s1, x1), (s2, x2)], s1 * x1 + s2 * x2)
    # equaliser: the rocker at the axles' middle, its eyes r1 ahead and r2 behind
    b1, b2 = bogie.eye_fraction_front, bogie.eye_fraction_rear
    r1, r2 = bogie.rocker_arm_front, bogie.rocker_arm_rear
    xr = 0.5 * (x1 + x2)
    xe1, xe2 = xr - r1, xr + r2
    if not (xe1 > x1 and xe2 < x2):
        raise InputError(f"bogie {group_name(bogie)}: rocker arms {r1:g} m and {r2:g} m reach past its axles "
                         f"({x2 - x1:g} m apart, rocker at the middle); allowed: each arm < {0.5 * (x2 - x1):g} m")
    xh1 = x1 - b1 * (xe1 - x1) / (1.0 - b1)  # front hanger: the axle at β1 of the leaf from it
    xh2 = xe2 + (x2 - xe2) / (1.0 - b2)  # rear hanger: the axle at β2 of the leaf from it
    g1, g2 = b1 * r1, b2 * r2
    rate = (g1 + g2) ** 2 / (g2 * g2 / k1 + g1 * g1 / k2)
    s1, s2 = g2 / (g1 + g2), g1 / (g1 + g2)
    f1 = [(1.0 - b1, xh1), (b1, xr)]
    f2 = [(1.0 - b2, xh2), (b2, xr)]
    top = [(s1 * w, x) for w, x in f1] + [(s2 * w, x) for w, x in f2]
    return BogieGeometry((s1, s2), rate, top, xr, leaf=(g1, g2, k1, k2, f1, f2))


def add_axles(sb, params, frames: dict, rigid: list, *, force_inputs: bool = True) -> list:
    """Add every axle of ``params`` (unsprung mass, tires, damper, spring or bogie spring).

    Parameters
    ----------
    sb : SystemBuilder
    params : VehicleParams
    frames : dict
        Unit name -> :class:`truckride.modal.units.UnitFrame` (each axle hangs from its unit's).
    rigid : list
        ``(dof, 1.0)`` pairs of the model's rigid translation, extended here.
    force_inputs : bool
        One force input ``<axle>_susp_force`` per axle (at its damper).

    Returns
    -------
    list of (name, kind, vector, unit)
        The bogies' outputs to declare (beam pitch, rocker angle, leaf deflections, spring
        deflection).
    """
    for a in params.axles:
        sb.add_body([f"{a.name}_axle"], [[a.unsprung_mass]])
        rigid.append((f"{a.name}_axle", 1.0))
    by = {a.name: a for a in params.axles}
    for b in params.bogies:
        if b.kind == "walking_beam" and b.beam_inertia > 0.0:
            d = sb.unit(f"{b.axles[1]}_axle") - sb.unit(f"{b.axles[0]}_axle")
            sb.add_mass(b.beam_inertia / b.spread**2 * np.outer(d, d))
    outputs = []
    for a in params.axles:
        fr = frames[a.unit]
        top = fr.pt(a.x)
        ax = sb.unit(f"{a.name}_axle")
        grouped = params.bogie_of(a.name) is not None
        # a bogie's axle keeps its own damper; its spring is the group's
        sb.spring(f"{a.name}_susp", top, ax, 0.0 if grouped else a.suspension.spring_rate, a.suspension.damping)
        sb.tire(f"{a.name}_tire", ax, f"road_{a.name}", a.tire.axle_stiffness, a.tire.axle_damping)
        if force_inputs:
            sb.force_input(f"{a.name}_susp_force", top, ax)
        b = params.bogie_of(a.name)
        if b is not None and a.name == b.axles[1]:
            outputs += _add_group_spring(sb, b, bogie_geometry(params, b), fr, by)
    return outputs


def _add_group_spring(sb, b, geo: BogieGeometry, fr, by) -> list:
    g = group_name(b)
    e1, e2 = sb.unit(f"{b.axles[0]}_axle"), sb.unit(f"{b.axles[1]}_axle")
    s1, s2 = geo.shares

    def frame_sum(pts):
        return sum(w * sb.pad(fr.pt(x)) for w, x in pts)

    sb.spring(f"{g}_spring", frame_sum(geo.top), s1 * e1 + s2 * e2, geo.rate, 0.0)
    out = [(f"{g}_spring_defl", "deflection", f"{g}_spring", "m")]
    if b.kind == "walking_beam":
        out.append((f"{g}_beam_pitch", "disp", (e2 - e1) / b.spread, "rad"))
    elif b.kind == "equaliser":
        g1, g2, k1, k2, f1, f2 = geo.leaf
        u1, u2 = e1 - frame_sum(f1), e2 - frame_sum(f2)
        psi = (k2 * g2 * u2 - k1 * g1 * u1) / (k1 * g1 * g1 + k2 * g2 * g2)
        out += [(f"{g}_rocker_angle", "disp", psi, "rad"),
                (f"{b.axles[0]}_leaf_defl", "disp", u1 + g1 * psi, "m"),
                (f"{b.axles[1]}_leaf_defl", "disp", u2 - g2 * psi, "m")]
    return out


def zener_maxwell(axle) -> tuple[float, float] | None:
    """``(k_M [N/m], c_M [N·s/m])`` of an air axle's Zener element about its slow limit.

    The bag + reservoir + pipe, ``K(s) = k_a + k_b (k_r + s c)/(k_b + k_r + s c)``
    (:func:`truckride.suspension.air_spring.zener_model`, per bag), equals its slow rate
    ``k_a + k_b k_r/(k_b + k_r)`` (:attr:`AxleParams.air_rate`) in parallel with a Maxwell branch

        k_M = k_b²/(k_b + k_r),   c_M = k_b² c/(k_b + k_r)²                               (3)

    (the same pole ``−(k_b + k_r)/c`` and fast limit ``k_a + k_b``), times the axle's
    ``2 × bags_per_side`` bags.  None: no reservoir in the flow (``flow_law = "none"``: the bag
    alone, no internal state) or a leaf axle.
    """
    if not axle.is_air or axle.air_spring.flow_law == "none":
        return None
    z = axle.air_spring.zener()
    nb = 2 * axle.bags_per_side
    kb, kr = z.k_bag, z.k_res
    return nb * kb * kb / (kb + kr), nb * kb * kb * z.c / (kb + kr) ** 2


def with_air_zener(model):
    """The model with each air axle's Zener branch (3) across its damper stroke (one state
    ``<axle>_maxwell_force`` each, :func:`truckride.modal.spectral.with_maxwell`): for the
    spectral and ZOH paths (no builder: no further ``with_damping``, no :func:`static_loads`; the
    branch carries no static load).  A model without air axles is returned unchanged.
    """
    from truckride.modal.spectral import with_maxwell

    p = model.meta["params_object"]
    el = {a.name: zener_maxwell(a) for a in p.axles}
    el = {k: v for k, v in el.items() if v is not None}
    if not el:
        return model
    out = with_maxwell(model, el)
    out.meta["air"] = "zener"
    out.meta["params_object"] = p
    return out
