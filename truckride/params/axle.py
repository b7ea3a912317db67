"""One axle: :class:`AxleParams` with its :class:`~truckride.params.suspension.SuspensionParams`
and :class:`~truckride.params.tire.TireParams` (units and conventions: :mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from truckride._validate import in_range
from truckride.errors import InputError
from truckride.params._checks import _nonneg, _pos
from truckride.params.air_spring import AirSpringParams, LevellingValveParams
from truckride.params.suspension import SuspensionParams
from truckride.params.tire import TireParams

__all__ = ["AxleParams", "LEAD_UNIT", "MAX_BAGS_PER_SIDE"]

#: the unit name of the lead unit (the rigid truck, the tractor): ``AxleParams.unit`` default
LEAD_UNIT = "lead"
#: air springs per side of one axle (a drive axle has 1 or 2)
MAX_BAGS_PER_SIDE = 4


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
    unit : str
        The unit carrying the axle: :data:`LEAD_UNIT` (default: the rigid truck or the tractor) or
        a trailer's ``name`` (:class:`~truckride.params.coupling.TrailerParams`).  ``x`` is a
        station of the vehicle's one station axis either way (rearward from the lead frame's front).
    air_spring : AirSpringParams or None
        The axle is air-sprung: ``bags_per_side`` of these bags per side carry it instead of a leaf
        (the ``suspension`` table then gives the damper, the stops and the anti-roll rate, and no
        ``spring_rate``: it is the bags', :attr:`air_rate`).  None (default): a steel leaf.
    levelling_valve : LevellingValveParams or None
        The air axle's height-control valve (None: a bag charged once, no levelling).
    bags_per_side : int
        Air springs per side, 1 to :data:`MAX_BAGS_PER_SIDE` (air axles only; default 1).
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
    unit: str = LEAD_UNIT
    air_spring: AirSpringParams | None = None
    levelling_valve: LevellingValveParams | None = None
    bags_per_side: int = 1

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
        if not isinstance(self.unit, str) or not self.unit.isidentifier():
            raise InputError(f"unit must be an identifier (the lead unit {LEAD_UNIT!r} or a trailer's name), "
                             f"got {self.unit!r}")
        if isinstance(self.bags_per_side, bool) or not isinstance(self.bags_per_side, int) \
                or not 1 <= self.bags_per_side <= MAX_BAGS_PER_SIDE:
            raise InputError(f"bags_per_side = {self.bags_per_side!r} must be an integer in [1, {MAX_BAGS_PER_SIDE}]")
        sus = self.suspension
        if self.air_spring is None:
            if self.levelling_valve is not None:
                raise InputError("levelling_valve is given on a leaf axle; allowed only with air_spring")
            if sus.spring_rate is None:
                raise InputError("suspension.spring_rate is missing: a leaf axle needs its rate (> 0 N/m); an "
                                 "air axle gives [air_spring] instead")
        else:
            if sus.spring_rate is not None and abs(sus.spring_rate - self.air_rate) > 1e-9 * self.air_rate:
                raise InputError(f"suspension.spring_rate = {sus.spring_rate:g} N/m is given on an air axle; its rate "
                                 "is the bags' (leave spring_rate out)")
            if sus.friction_model != "coulomb" or sus.friction_force:
                raise InputError("an air axle has no inter-leaf friction: leave suspension.friction_force and "
                                 "friction_model out")
            if self.levelling_valve is not None:
                self.air_spring.packed(self.levelling_valve)  # supply above the design pressure
            # the linear models' rate: the bags' at the design height, slow limit (bag + reservoir)
            object.__setattr__(self, "suspension", dataclasses.replace(sus, spring_rate=self.air_rate))

    @property
    def is_air(self) -> bool:
        """The axle is air-sprung."""
        return self.air_spring is not None

    @property
    def air_rate(self) -> float:
        """The air axle's vertical rate [N/m], both sides: 2 ``bags_per_side`` bags at the design
        height, polytropic, bag + reservoir (eq. (5) of :mod:`truckride.suspension.air_spring`)."""
        return 2 * self.bags_per_side * self.air_spring.static_rate()

    @property
    def air_design_load(self) -> float:
        """The air axle's nominal spring load [N], both sides: the bags' p_gauge A0."""
        return 2 * self.bags_per_side * self.air_spring.design_load
