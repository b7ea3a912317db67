"""Rigid-body static loads of the truck: what sets the builders' spring preloads.

The preloads (leaf ``springlength``, tire free radius, cab mount and seat spring references) are
chosen so that the drawn geometry is within millimetres of the static equilibrium;
:func:`truckride.truck.equilibrium.solve_equilibrium` then finds the flexible truck's
equilibrium exactly.  Nothing here touches MuJoCo.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from truckride.params.vehicle import GRAVITY, LEAD_UNIT

__all__ = ["sprung_items", "static_axle_loads", "total_mass", "tire_free_radius", "axle_cams", "bogie_shares",
           "static_solution", "StaticSolution"]


def sprung_items(params, driver_mass: float = 0.0) -> list[tuple[float, float]]:
    """(mass [kg], station [m]) of everything carried by the springs: frame, lumped items, cab,
    seat with cushion and driver (``driver_mass`` [kg]); the cargo body after the lumped items
    where the set has one (the thesis set has none: its sums are unchanged term for term)."""
    p = params
    items = [(p.frame.mass, p.frame.length / 2)]
    items += [(lm.mass, lm.x) for lm in p.lumped]
    if getattr(p, "body", None) is not None:
        items.append((p.body.mass, p.body.x))
    if p.cab is not None:
        items.append((p.cab.mass, p.cab.x))
    items.append((p.seat.mass + p.seat.cushion_mass + driver_mass, p.seat.x))
    return items


def total_mass(params, driver_mass: float = 0.0) -> float:
    """Sprung items of every unit plus every axle's unsprung mass [kg] (what the speed servo drives)."""
    return (sum(m for m, _ in sprung_items(params, driver_mass)) + sum(a.unsprung_mass for a in params.axles)
            + sum(t.mass for t in getattr(params, "trailers", ())))


def bogie_shares(bogie, axles) -> tuple[float, float]:
    """The fractions (s1, s2) of a bogie's group load that its two axles carry statically (s1 + s2
    = 1): a walking beam by the lever rule about its pivot, an equaliser by its rocker's arms and
    the leaves' eye fractions, an air tandem by its bags' areas and lever ratios (one pressure)
    (:meth:`truckride.params.bogie.BogieParams.static_axle_loads`).

    Parameters
    ----------
    bogie : truckride.params.BogieParams
    axles : pair of truckride.params.AxleParams
        The group's axles, front first.
    """
    areas = None
    if bogie.kind == "air":
        areas = tuple(2 * a.bags_per_side * a.air_spring.effective_area for a in axles)
    f1, f2 = bogie.static_axle_loads(1.0, areas)
    return float(f1) / (f1 + f2), float(f2) / (f1 + f2)


class StaticSolution(NamedTuple):
    """The rigid units' statics on their axles (:func:`static_solution`).

    Attributes
    ----------
    axle_loads : ndarray
        Static spring load of each axle [N], front to rear (``params.axles`` order).
    coupling_loads : ndarray
        Vertical load each coupling carries [N] (``params.trailers`` order): down on the towing
        unit, up on the trailer.
    """

    axle_loads: np.ndarray
    coupling_loads: np.ndarray


def _unit_items(params, driver_mass):
    items = {LEAD_UNIT: sprung_items(params, driver_mass)}
    for t in params.trailers:
        items[t.name] = t.items()
    return items


def static_solution(params, driver_mass: float = 0.0) -> StaticSolution:
    """Static axle and coupling loads of the vehicle with every unit's frame taken rigid.

    Each unit heaves and pitches rigidly (z_u, θ_u about its centre of mass x̄_u) on its axles'
    series leaf–tire rates k_i (deflection d = z_u + θ_u (x − x̄_u)); a bogie acts as one support of
    rate k_1 + k_2 at x̄ = s_1 x_1 + s_2 x_2 whose load splits by its static shares
    (:func:`bogie_shares`); a coupling at x_c is a pin: the two units' deflections there are equal
    and it carries a vertical force P (up on the trailer, down on the towing unit).  The linear
    system (two equilibrium equations per unit, one compatibility per coupling) is solved at once;
    the loads add up to the weight to round-off whatever the rates (they only share the load where
    a unit stands on more than two supports).

    Parameters
    ----------
    params : truckride.params.VehicleParams
    driver_mass : float
        The seated driver's mass [kg] (on the lead unit's seat).
    """
    units = list(params.unit_names)
    items = _unit_items(params, driver_mass)
    col = {u: 2 * k for k, u in enumerate(units)}
    xg = {u: sum(m * x for m, x in items[u]) / sum(m for m, _ in items[u]) for u in units}
    W = {u: GRAVITY * sum(m for m, _ in items[u]) for u in units}
    index = {a.name: i for i, a in enumerate(params.axles)}
    k_ax = [1.0 / (1.0 / a.suspension.spring_rate + 1.0 / a.tire.axle_stiffness) for a in params.axles]
    # supports: (unit, station, rate, [(axle index, share)])
    supports, grouped = [], set()
    for b in params.bogies:
        i, j = index[b.axles[0]], index[b.axles[1]]
        s1, s2 = bogie_shares(b, (params.axles[i], params.axles[j]))
        a1, a2 = params.axles[i], params.axles[j]
        supports.append((a1.unit, s1 * a1.x + s2 * a2.x, k_ax[i] + k_ax[j], [(i, s1), (j, s2)]))
        grouped |= {i, j}
    for i, a in enumerate(params.axles):
        if i not in grouped:
            supports.append((a.unit, a.x, k_ax[i], [(i, 1.0)]))
    nu, nc = len(units), len(params.trailers)
    n = 2 * nu + nc
    A, rhs = np.zeros((n, n)), np.zeros(n)
    for u, x, k, _ in supports:
        c, r = col[u], x - xg[u]
        A[c, c] += k
        A[c, c + 1] += k * r
        A[c + 1, c] += k * r
        A[c + 1, c + 1] += k * r * r
    for u in units:
        rhs[col[u]] = W[u]
    for m, t in enumerate(params.trailers):
        p = 2 * nu + m
        xc = t.coupling.x
        for u, sign in ((t.name, 1.0), (t.towed_by, -1.0)):
            c = col[u]
            # P up on the trailer, down on the towing unit: force and moment equations
            A[c, p] += sign
            A[c + 1, p] += sign * (xc - xg[u])
            # compatibility: d_trailer(x_c) − d_towing(x_c) = 0
            A[p, c] += sign
            A[p, c + 1] += sign * (xc - xg[u])
    sol = np.linalg.solve(A, rhs)
    loads = np.zeros(len(params.axles))
    for u, x, k, shares in supports:
        c = col[u]
        F = k * (sol[c] + sol[c + 1] * (x - xg[u]))
        for i, s in shares:
            loads[i] = s * F
    return StaticSolution(axle_loads=loads, coupling_loads=sol[2 * nu:].copy())


def static_axle_loads(params, driver_mass: float = 0.0) -> np.ndarray:
    """Static spring loads of the axles [N] with the frame taken rigid, front to rear.

    Two axles: statics.  More axles (statically indeterminate): the rigid sprung body on the
    axles' series leaf–tire rates.  A vehicle with bogies or trailers: :func:`static_solution`.  The flexible frame's redistribution is found later by the
    equilibrium solve; this estimate only sets preloads.
    """
    if getattr(params, "trailers", ()) or getattr(params, "bogies", ()):
        return static_solution(params, driver_mass).axle_loads
    items = sprung_items(params, driver_mass)
    W = GRAVITY * sum(m for m, _ in items)
    xg = sum(m * x for m, x in items) / sum(m for m, _ in items)
    xs = np.array([a.x for a in params.axles])
    k = np.array([1.0 / (1.0 / a.suspension.spring_rate + 1.0 / a.tire.axle_stiffness) for a in params.axles])
    # z + theta (x - xg) at each axle; sum k_i d_i = W, sum k_i d_i (x_i - xg) = 0
    A = np.array([[k.sum(), (k * (xs - xg)).sum()], [(k * (xs - xg)).sum(), (k * (xs - xg) ** 2).sum()]])
    z, th = np.linalg.solve(A, [W, 0.0])
    return k * (z + th * (xs - xg))


def tire_free_radius(axle, spring_load: float) -> float:
    """Free (unloaded) radius of the axle's tires [m]: the loaded radius plus the static
    deflection under half the axle's spring load and unsprung weight (per side)."""
    t = axle.tire
    return t.radius + 0.5 * (spring_load + axle.unsprung_mass * GRAVITY) / (t.stiffness * t.count_per_side)


def axle_cams(params, driver_mass: float = 0.0):
    """Per axle, the :class:`~truckride.terrain.envelope.TandemCam` of its tires at their static
    load (:func:`static_axle_loads`), front to rear; None where the tires do not roll on cams
    (``TireParams.envelope`` other than ``cam``)."""
    if params.tire_envelope != "cam":
        return None
    loads = static_axle_loads(params, driver_mass)
    return [a.tire.tandem_cam(tire_free_radius(a, W)) for a, W in zip(params.axles, loads, strict=True)]
