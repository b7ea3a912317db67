"""The two-DOF quarter car: :class:`QuarterCarParams` (SI units).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride.errors import InputError
from truckride.params._checks import _nonneg, _pos

__all__ = ["QuarterCarParams"]


@dataclass(frozen=True)
class QuarterCarParams:
    """Two-DOF quarter car (thesis Ch. 4, Table 4.2 after Blanchard 2003).

    Attributes
    ----------
    name : str
    sprung_mass, unsprung_mass : float
        M_s, M_u [kg].
    spring_rate : float
        k_s [N/m].
    tire_stiffness : float
        k_t [N/m].
    damping : float
        Passive damper coefficient c_s [N·s/m].
    tire_damping : float
        c_t [N·s/m] (0 in Table 4.2).
    c_min, c_max : float
        Range of the controllable damper [N·s/m].
    c_sky, c_gnd : float
        Skyhook and groundhook gains [N·s/m].
    """

    name: str
    sprung_mass: float
    unsprung_mass: float
    spring_rate: float
    tire_stiffness: float
    damping: float
    tire_damping: float = 0.0
    c_min: float = 0.0
    c_max: float = 0.0
    c_sky: float = 0.0
    c_gnd: float = 0.0
    description: str = ""

    def __post_init__(self):
        _pos(self, "sprung_mass", "unsprung_mass", unit="kg")
        _pos(self, "spring_rate", "tire_stiffness", unit="N/m")
        _nonneg(self, "damping", "tire_damping", "c_min", "c_max", "c_sky", "c_gnd", unit="N s/m")
        if self.c_max < self.c_min:
            raise InputError(f"c_max must be >= c_min = {self.c_min:g} N s/m, got {self.c_max:g}")
