"""Index maps of a fleet: (truck, corner) and the flat axle-major corner order its plugin sees.

A fleet's plugin is called once per period for all corners of all trucks, axle-major (every
truck's front corners, then every truck's rear ones), so an axle's controller
(:class:`truckride.truck.semi_active.SemiActivePlugin`) sees one contiguous block and evaluates its
law once for the whole fleet.  A single truck is a fleet of one: its flat order is its corner order.
"""

from __future__ import annotations

import numpy as np

from truckride.errors import InputError

__all__ = ["FleetIndex", "check_same_structure"]

class FleetIndex:
    """Flat axle-major corner order of ``setups`` (all of one structure, :func:`check_same_structure`).

    Attributes
    ----------
    truck, corner : ndarray of intp
        Truck and corner index of each flat corner.
    names : list of str
        Corner name of each flat corner (the plugin's ``PluginInfo.corners``).
    """

    def __init__(self, setups):
        s0 = setups[0]
        self.ns, self.nc = len(setups), len(s0.corners)
        axles = [c.rsplit("_", 1)[0] for c in s0.corners]
        order = []
        for a in dict.fromkeys(axles):
            cs = [i for i, x in enumerate(axles) if x == a]
            order += [(s, c) for s in range(self.ns) for c in cs]
        self.truck = np.array([o[0] for o in order], dtype=np.intp)
        self.corner = np.array([o[1] for o in order], dtype=np.intp)
        self.names = [s0.corners[c] for c in self.corner]

    def flat(self, per_truck):
        """(n_trucks, n_corners) → flat axle-major (n_trucks · n_corners,)."""
        return per_truck[self.truck, self.corner]


def check_same_structure(setups) -> None:
    """InputError unless every set-up has the first one's
    :func:`~truckride.truck.options.compiled_structure_key` (model sizes, corners, step, control
    period): the trucks of one fleet differ only in roads, speeds and parameter values."""
    from truckride.truck.options import STRUCTURE_SIZES, compiled_structure_key

    keys = [compiled_structure_key(s.model, s.corners, s.nsub, s.control_period) for s in setups]
    for i, k in enumerate(keys[1:], 1):
        if k[:2] != keys[0][:2]:
            raise InputError(f"run {i} of the batch has another model structure (sizes {', '.join(STRUCTURE_SIZES)}); "
                             "batch runs must differ only in roads, speeds and parameter values")
        if k != keys[0]:
            raise InputError(f"run {i} of the batch has another time step or control period")
