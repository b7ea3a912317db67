"""One axle: :class:`AxleParams` with its :class:`~truckride.params.suspension.SuspensionParams`
and :class:`~truckride.params.tire.TireParams` (units and conventions: :mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import in_range
from truckride.errors import InputError
from truckride.params._checks import _nonneg, _pos
from truckride.params.suspension import SuspensionParams
from truckride.params.tire import TireParams

__all__ = ["AxleParams"]


@dataclass(frozen=True)
class AxleParams:
    """One axle: position, unsprung body, suspension and tires.

    Attributes
    ----------
    name : str
        ``front``, ``rear`` ... (used in channel names).
    x : float
        Station of the axle [m].
    unsprung_mass : float
        Axle, hubs, brakes, wheels and tires [kg].
    roll_inertia : float
        Roll inertia of the unsprung axle [kg·m²] (3-D model).
    track_width : float
        Distance between the tire centres of the two sides [m] (3-D model).
    suspension : SuspensionParams
    tire : TireParams
    roll_centre_height : float or None
        Height above the road of the axle's roll centre [m]: the point of its centre plane about
        which the axle rolls relative to the frame and through which the leaves pass the lateral
        force (3-D model with lateral freedom, ``tire.lateral_stiffness``).  None: at the leaf's
        eye and shackle, on the frame's neutral axis over the axle (loaded radius +
        ``FrameParams.height_above_axles``) — the leaf is laterally stiff and takes the side
        force at its ends (:func:`truckride.truck.subsystems.axles.roll_centre_height`).
        Without lateral freedom the lateral position is held at the root and the roll centre
        has no effect: the hinge stays at the axle centre.
    driven : bool
        The axle drives its wheels (a differential, a driveline to the engine), taken as locked:
        the wheels turn with the axle housing (no driveline compliance).  With the longitudinal
        tire forces (``BuildOptions.tire_fx``) and the tire's ``longitudinal_slip_stiffness``, its
        tires then carry a longitudinal slip force at the contact point, which winds the axle up
        by F_x · R and damps its wind-up (:func:`truckride.truck.subsystems.tires.add_tire_slip`).
        A free-rolling axle's wheels spin freely (bearings, no spin inertia modelled): they carry
        no tangential force.  The road's normal force on the effective slope acts through the
        wheel centre on either kind (a round tire: the normal passes through the hub).
        Default False.
    """

    name: str
    x: float
    unsprung_mass: float
    suspension: SuspensionParams
    tire: TireParams
    roll_inertia: float = 0.0
    track_width: float = 2.0
    roll_centre_height: float | None = None
    driven: bool = False

    def __post_init__(self):
        if not isinstance(self.driven, bool):
            raise InputError(f"driven must be true or false, got {self.driven!r}")
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise InputError(f"axle name must be an identifier (letters, digits, _), got {self.name!r}")
        object.__setattr__(self, "x", in_range("x", self.x, -1e6, 1e6, "m"))
        _pos(self, "unsprung_mass", unit="kg")
        _pos(self, "track_width", unit="m")
        _nonneg(self, "roll_inertia")
        if self.roll_centre_height is not None:
            object.__setattr__(self, "roll_centre_height",
                               in_range("roll_centre_height", self.roll_centre_height, 0.0, 3.0, "m", closed=False))
