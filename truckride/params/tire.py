"""Tires of one axle: :class:`TireParams`, values per tire (units and conventions:
:mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import choice, in_range
from truckride.errors import InputError
from truckride.params._checks import _nonneg, _pos

__all__ = ["TIRE_ENVELOPES", "TIRE_RADIUS_RANGE", "TireParams"]

#: [m] the tire radii that can be built: below 0.15 m no rim and axle fit inside the tire, above 2 m
#: is a mining-truck tire; :func:`vehicle_warnings` warns outside the road truck's range
TIRE_RADIUS_RANGE = (0.15, 2.0)
#: [m] static loaded radii of road-truck tires (17.5 in to 24.5 in rims); outside it a warning
_TIRE_RADIUS_TYPICAL = (0.35, 0.65)

#: Roads a tire can follow (:attr:`TireParams.envelope`): the point under the hub, Schmeitz's
#: tandem elliptical cam, the radial-spring tire (:mod:`truckride.terrain.envelope`).
TIRE_ENVELOPES = ("point", "cam", "radial")


@dataclass(frozen=True)
class TireParams:
    """Tires of one axle: values per tire.

    Attributes
    ----------
    stiffness : float
        Vertical rate of one tire [N/m].
    damping : float
        Vertical damping of one tire [N·s/m].
    radius : float
        Loaded radius [m].
    count_per_side : int
        Tires on each side of the axle (1 single, 2 twin).
    dual_spacing : float
        Centre-to-centre distance of the two tires of a twin pair [m]: each twin follows its own
        track at ±``dual_spacing``/2 from the wheel's centre line (the pair's road is the mean of
        the two, exact for two equal linear tires both in contact).  0: one track under the pair.
        Only for ``count_per_side = 2``.
    lateral_stiffness : float or None
        Lateral (carcass) rate of one tire at its contact point [N/m], > 0; twins: each tire's.
        Given, the truck has lateral and yaw freedom (``truck_y``, ``truck_yaw``) and every
        tire a lateral spring to its lane line (:func:`truckride.truck.subsystems.tires.add_tire_lateral`);
        None (default): no lateral freedom, the thesis's vertical / roll truck.  Every axle
        gives one or none.
    lateral_damping : float
        Lateral damping of one tire's carcass [N·s/m] (with ``lateral_stiffness``).
    friction : float
        Peak lateral friction coefficient μ of the tire on the road [-] (rolling tires: the contact
        patch slides beyond |F_y| = μ F_z); default 0.8, a dry road.
    cornering_stiffness : float or None
        Cornering stiffness of one tire C_α [N/rad] (with ``lateral_stiffness``): a rolling
        tire's contact patch slips sideways against a damping C_α / V, in series with the
        carcass spring (relaxation length σ = C_α / k_y; the patch model of
        :func:`truckride.truck.subsystems.tires.add_tire_lateral`).  None: the patch does not
        slip (a standing tire; also what the linearised modes always use).
    longitudinal_stiffness : float or None
        Longitudinal (carcass) rate of one tire between rim and contact patch [N/m], > 0.  With
        ``longitudinal_slip_stiffness``, a tire on a driven axle (``AxleParams.driven``) rolls with
        a longitudinal slip force (:func:`truckride.truck.subsystems.tires.add_tire_slip`).
    longitudinal_damping : float
        Longitudinal damping of one tire's carcass [N·s/m] (with ``longitudinal_stiffness``).
    longitudinal_slip_stiffness : float or None
        Longitudinal slip stiffness of one tire C_κ = ∂F_x/∂κ at κ = 0 [N] (N per unit slip ratio;
        with ``longitudinal_stiffness``): the contact patch of a rolling tire slips fore-aft
        against a damping C_κ / V in series with the carcass spring (relaxation length
        σ_κ = C_κ / k_x; Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., §7.2).  None: no slip
        force (a free-rolling wheel without spin inertia carries no tangential force anyway).
    envelope : {"point", "cam", "radial"}
        The road the tire follows (every axle of a set gives the same): ``point`` the road under
        the hub (the thesis's point follower); ``cam`` the effective road of Schmeitz's tandem
        elliptical cam (MF-Swift; :class:`truckride.terrain.envelope.TandemCam`: envelops short
        obstacles, starts to climb a step before the hub reaches it, gives the effective slope);
        ``radial`` the radial-spring tire's (:func:`truckride.terrain.envelope.radial_spring_height`).
        ``TruckSetup(tire_model=…)`` and ``drive --tire`` override it.
    cam_half_length, cam_half_height, cam_order, cam_base : float or None
        The tandem cam's a_e [m], b_e [m], c_e [-] and tandem base l_s [m]; None: MF-Swift's
        relations to the free radius and the contact length
        (:meth:`truckride.terrain.envelope.TandemCam.for_tire`).  A cam larger than the tire
        (a_e or b_e above the free radius) is refused when the truck is built.
    """

    stiffness: float
    damping: float = 0.0
    radius: float = 0.5
    count_per_side: int = 1
    dual_spacing: float = 0.0
    lateral_stiffness: float | None = None
    lateral_damping: float = 0.0
    cornering_stiffness: float | None = None
    friction: float = 0.8
    longitudinal_stiffness: float | None = None
    longitudinal_damping: float = 0.0
    longitudinal_slip_stiffness: float | None = None
    envelope: str = "point"
    cam_half_length: float | None = None
    cam_half_height: float | None = None
    cam_order: float | None = None
    cam_base: float | None = None

    def __post_init__(self):
        _pos(self, "stiffness", unit="N/m")
        choice("tire envelope", self.envelope, TIRE_ENVELOPES)
        for name in ("cam_half_length", "cam_half_height", "cam_base"):
            if getattr(self, name) is not None:
                (_nonneg if name == "cam_base" else _pos)(self, name, unit="m")
        if self.cam_order is not None:
            object.__setattr__(self, "cam_order", in_range("cam_order", self.cam_order, 1.0, 10.0))
        _nonneg(self, "damping", unit="N s/m")
        _pos(self, "radius", unit="m")
        lo, hi = TIRE_RADIUS_RANGE
        if not lo <= self.radius <= hi:
            raise InputError(f"radius = {self.radius:g} m is not a tire that can be built; allowed: {lo:g} to {hi:g} m "
                             "(road-truck tires 0.35 to 0.65 m)")
        if self.count_per_side not in (1, 2) or isinstance(self.count_per_side, bool):
            raise InputError(f"count_per_side must be 1 or 2, got {self.count_per_side!r}")
        object.__setattr__(self, "dual_spacing", in_range("dual_spacing", self.dual_spacing, 0.0, 1.0, "m"))
        if self.count_per_side == 1 and self.dual_spacing > 0:
            raise InputError(f"dual_spacing is for twin tires (count_per_side = 2), got {self.dual_spacing:g} m "
                             "with a single tire")
        self._check_carcass("lateral_stiffness", "lateral_damping", "cornering_stiffness", "N/rad",
                            "a tire with lateral freedom")
        object.__setattr__(self, "friction", in_range("friction", self.friction, 0.0, 2.0, "", closed=False))
        self._check_carcass("longitudinal_stiffness", "longitudinal_damping", "longitudinal_slip_stiffness", "N",
                            "the carcass spring in series with the slip")

    def _check_carcass(self, stiffness: str, damping: str, slip: str, slip_unit: str, what: str) -> None:
        """A carcass direction's rate (> 0 or None), damping (>= 0, only with a rate) and slip
        stiffness (> 0, only with a rate): the lateral and the longitudinal tire alike."""
        k = getattr(self, stiffness)
        if k is not None:
            _pos(self, stiffness, unit="N/m")
        _nonneg(self, damping, unit="N s/m")
        if getattr(self, damping) > 0 and k is None:
            raise InputError(f"{damping} = {getattr(self, damping):g} N s/m needs a {stiffness} ({what}); "
                             "allowed: 0 without it")
        if getattr(self, slip) is not None:
            if k is None:
                raise InputError(f"{slip} = {getattr(self, slip):g} {slip_unit} needs a {stiffness} ({what})")
            _pos(self, slip, unit=slip_unit)

    @property
    def longitudinal_relaxation_length(self) -> float | None:
        """σ_κ = C_κ / k_x [m]: the distance rolled for the longitudinal slip force to build up
        (None without a slip stiffness)."""
        if self.longitudinal_slip_stiffness is None:
            return None
        return self.longitudinal_slip_stiffness / self.longitudinal_stiffness

    def tandem_cam(self, free_radius: float):
        """This tire's :class:`~truckride.terrain.envelope.TandemCam` at free radius ``free_radius``
        [m] (its loaded radius :attr:`radius` gives the static deflection); InputError for a cam
        larger than the tire."""
        from truckride.terrain.envelope import TandemCam

        return TandemCam.for_tire(free_radius, free_radius - self.radius, a_e=self.cam_half_length,
                                  b_e=self.cam_half_height, c_e=self.cam_order, l_s=self.cam_base)

    @property
    def axle_stiffness(self) -> float:
        """All tires of the axle together [N/m]."""
        return self.stiffness * 2 * self.count_per_side

    @property
    def axle_damping(self) -> float:
        """All tires of the axle together [N·s/m]."""
        return self.damping * 2 * self.count_per_side

    @property
    def relaxation_length(self) -> float | None:
        """σ = C_α / k_y [m]: the distance rolled for the lateral force to build up (None for a
        non-slipping tire)."""
        if self.cornering_stiffness is None:
            return None
        return self.cornering_stiffness / self.lateral_stiffness

    @property
    def lateral_stiffness_per_side(self) -> float:
        """Lateral rate of one side's tires together [N/m] (0 without lateral freedom)."""
        return (self.lateral_stiffness or 0.0) * self.count_per_side
