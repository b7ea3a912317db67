"""Rigid-body static loads of the truck: what sets the builders' spring preloads.

The preloads (leaf ``springlength``, tire free radius, cab mount and seat spring references) are
chosen so that the drawn geometry is within millimetres of the static equilibrium;
:func:`truckride.truck.equilibrium.solve_equilibrium` then finds the flexible truck's
equilibrium exactly.  Nothing here touches MuJoCo.
"""

from __future__ import annotations

import numpy as np

from truckride.params.vehicle import GRAVITY

__all__ = ["sprung_items", "static_axle_loads", "total_mass", "tire_free_radius", "axle_cams"]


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
    """Sprung items plus every axle's unsprung mass [kg] (what the speed servo drives)."""
    return sum(m for m, _ in sprung_items(params, driver_mass)) + sum(a.unsprung_mass for a in params.axles)


def static_axle_loads(params, driver_mass: float = 0.0) -> np.ndarray:
    """Static spring loads of the axles [N] with the frame taken rigid, front to rear.

    Two axles: statics.  More axles (statically indeterminate): the rigid sprung body on the
    axles' series leaf–tire rates.  The flexible frame's redistribution is found later by the
    equilibrium solve; this estimate only sets preloads.
    """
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
