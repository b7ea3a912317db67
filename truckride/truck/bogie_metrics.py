"""Load sharing of a drive's bogies and its axles' dynamic load coefficients, from the tire-force channels.

Each axle's vertical road force is the sum of its corners' ``tire_<axle>_<side>_force`` channels
[N] (a twin pair counted once per side: the channel is the pair's).  A bogie's load-sharing
coefficient is eq. (6) of :mod:`truckride.suspension.bogie` (Sweatman 1983; Davis & Bunker 2009),
an axle's DLC eq. (7) (Cebon 1999).
"""

from __future__ import annotations

import numpy as np

from truckride.suspension.bogie import dynamic_load_coefficient, load_sharing_coefficient
from truckride.truck.subsystems.common import SIDES

__all__ = ["axle_forces", "axle_dlc", "bogie_load_sharing"]


def axle_forces(channels, axle: str) -> np.ndarray:
    """The axle's vertical road force history [N]: its two sides' tire-force channels summed."""
    return np.sum([np.asarray(channels[f"tire_{axle}_{s}_force"], dtype=float) for s, _ in SIDES], axis=0)


def axle_dlc(channels, params) -> dict[str, float]:
    """DLC of every axle, σ_F / F̄ (eq. 7 of :mod:`truckride.suspension.bogie`) [-], by axle name."""
    return {a.name: float(dynamic_load_coefficient(axle_forces(channels, a.name))) for a in params.axles}


def bogie_load_sharing(channels, params, static_loads=None) -> dict[str, dict]:
    """Per bogie (``<a1>_<a2>``) its kind, axles and the load-sharing coefficient over the record
    (``lsc``, eq. 6); with ``static_loads`` (axle name → static road force [N]) the static one too
    (``lsc_static``; None without)."""
    out = {}
    for b in params.bogies:
        f = np.array([axle_forces(channels, n) for n in b.axles])
        st = None if static_loads is None else [float(x) for x in load_sharing_coefficient(
            [static_loads[n] for n in b.axles])]
        out[f"{b.axles[0]}_{b.axles[1]}"] = {"kind": b.kind, "axles": list(b.axles),
                                            "lsc": [float(x) for x in load_sharing_coefficient(f)], "lsc_static": st}
    return out
