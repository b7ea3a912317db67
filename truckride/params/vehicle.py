"""The whole truck: :class:`VehicleParams` from its subsystems' parameters, and :func:`vehicle_warnings`.

The subsystems' dataclasses live in their own modules (:mod:`~truckride.params.frame`,
:mod:`~truckride.params.body`, :mod:`~truckride.params.suspension`, :mod:`~truckride.params.tire`,
:mod:`~truckride.params.axle`, :mod:`~truckride.params.cab`, :mod:`~truckride.params.seat`,
:mod:`~truckride.params.driver`; the quarter car in :mod:`~truckride.params.quarter_car`) and are
importable from here and from :mod:`truckride.params` as well.

One :class:`VehicleParams` object feeds both the analytic pitch-plane model
(:mod:`truckride.modal`) and the MuJoCo builder, so both models see the same truck.

Conventions (stated once here for every parameter set)
------------------------------------------------------
* **Stations** ``x`` along the frame are distances [m] *rearward from the front end of the
  frame* (the thesis' "distance from the left end", Fig. 2.1 / 3.3). A builder working in
  ISO 8855 axes (x forward) uses ``x_iso = x_ref - x``.
* Heights ``z`` are measured upward from the frame's neutral axis [m].
* **Axle values are totals for the axle** (both sides together): a pitch-plane (single-track)
  model uses them directly, a 3-D model splits them over the two sides
  (:attr:`SuspensionParams.spring_rate_per_side` ...). Tire values are *per tire*, with
  ``count_per_side`` tires on each side (2 for a twin-tired drive axle).
* SI units everywhere: m, kg, s, N, rad; ``EI``/``GJ`` in N·m², inertias in kg·m².

Every ``__post_init__`` validates its own fields and raises :class:`~truckride.errors.InputError`
with one line naming the key, the value and the allowed range; :func:`truckride.params.load_params`
adds the file and the key path.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from truckride._validate import choice
from truckride.errors import InputError
from truckride.params._checks import GRAVITY, MAX_ITEM_MASS
from truckride.params.axle import LEAD_UNIT, AxleParams
from truckride.params.body import BODY_KINDS, BodyParams, LumpedMass
from truckride.params.bogie import BogieParams
from truckride.params.cab import CAB_KINDS, CabParams
from truckride.params.coupling import CouplingParams, TrailerParams
from truckride.params.driver import DRIVER_MODELS, DriverParams
from truckride.params.frame import FrameParams
from truckride.params.quarter_car import QuarterCarParams
from truckride.params.seat import SeatParams
from truckride.params.suspension import (
    DEFAULT_BUMP_CLEARANCE,
    DEFAULT_REBOUND_CLEARANCE,
    SuspensionParams,
)
from truckride.params.tire import (
    _TIRE_RADIUS_TYPICAL,
    TIRE_ENVELOPES,
    TIRE_RADIUS_RANGE,
    TireParams,
)

__all__ = [
    "FrameParams",
    "LumpedMass",
    "BodyParams",
    "BODY_KINDS",
    "SuspensionParams",
    "TireParams",
    "AxleParams",
    "BogieParams",
    "CouplingParams",
    "TrailerParams",
    "LEAD_UNIT",
    "MAX_AXLES_PER_UNIT",
    "CabParams",
    "CAB_KINDS",
    "SeatParams",
    "DriverParams",
    "VehicleParams",
    "QuarterCarParams",
    "DRIVER_MODELS",
    "GRAVITY",
    "DEFAULT_BUMP_CLEARANCE",
    "DEFAULT_REBOUND_CLEARANCE",
    "MAX_ITEM_MASS",
    "TIRE_RADIUS_RANGE",
    "vehicle_warnings",
]

#: axles one unit may carry (a four-axle rigid; a semitrailer's tri- or quad-axle group)
MAX_AXLES_PER_UNIT = 4

#: [kg] above this gross mass a warning: beyond the heaviest road trucks of one unit (EU 44 t, EMS 60 t)
_GROSS_MASS_TYPICAL = 60000.0


@dataclass(frozen=True)
class VehicleParams:
    """A truck: the lead unit (a rigid truck or a tractor) and the trailers it tows.

    Attributes
    ----------
    name : str
        Short name of the set (``thesis``, ``realistic`` or the file stem).
    description : str
        One line saying what truck this is.
    frame : FrameParams
    axles : tuple of AxleParams
        Every axle of the vehicle, front to rear (strictly increasing ``x`` on the one station
        axis), 1 to :data:`MAX_AXLES_PER_UNIT` per unit, at least two on the lead unit; each names
        its unit (``AxleParams.unit``).
    lumped : tuple of LumpedMass
        Bodies carried rigidly by the frame (engine, payload, tanks ...).
    seat : SeatParams
    driver : DriverParams
    cab : CabParams or None
        ``None``: the seat stands on the frame (thesis Fig. 3.3).
    body : BodyParams or None
        The cargo body on subframe mounts (one rigid body); ``None`` (the thesis set): the payload,
        if any, is a :class:`LumpedMass` welded to the frame.
    trailers : tuple of TrailerParams
        The towed units, front to rear, each hitched to the unit in front (``towed_by``); empty
        (default): a rigid truck.
    bogies : tuple of BogieParams
        Load-sharing groups of two adjacent axles of one unit (``BogieParams.axles``); an axle not
        in a bogie is sprung on its own.
    """

    name: str
    frame: FrameParams
    axles: tuple[AxleParams, ...]
    seat: SeatParams
    lumped: tuple[LumpedMass, ...] = ()
    driver: DriverParams = field(default_factory=DriverParams)
    cab: CabParams | None = None
    description: str = ""
    body: BodyParams | None = None
    trailers: tuple[TrailerParams, ...] = ()
    bogies: tuple[BogieParams, ...] = ()

    def __post_init__(self):
        object.__setattr__(self, "axles", tuple(self.axles))
        object.__setattr__(self, "lumped", tuple(self.lumped))
        object.__setattr__(self, "trailers", tuple(self.trailers))
        object.__setattr__(self, "bogies", tuple(self.bogies))
        L = self.frame.length
        self._check_units()
        if len(self.lead_axles) < 2:
            raise InputError(f"the lead unit needs at least 2 axles, got {len(self.lead_axles)}")

        def on_frame(what, x, lo=0.0, hi=L):
            if not (lo - 1e-12 <= x <= hi + 1e-12):
                raise InputError(f"{what} = {x:g} m is off the frame; allowed: [{lo:g}, {hi:g}] m")

        lat = [a.tire.lateral_stiffness is not None for a in self.axles]
        if any(lat) and not all(lat):
            miss = next(i for i, v in enumerate(lat) if not v)
            raise InputError(f"axles[{miss}].tire.lateral_stiffness is missing: a truck with lateral freedom needs "
                             "every axle's tire lateral stiffness (> 0 N/m), or none for a vertical / roll truck")
        env = [a.tire.envelope for a in self.axles]
        if len(set(env)) > 1:
            raise InputError(f"every axle's tire must follow the same road (tire.envelope), got {env}; "
                             f"allowed: one of {', '.join(TIRE_ENVELOPES)} for all")
        names = [a.name for a in self.axles]
        if len(set(names)) != len(names):
            raise InputError(f"axle names must be unique, got {names}")
        for i, a in enumerate(self.axles):
            if a.unit == LEAD_UNIT:
                on_frame(f"axles[{i}].x", a.x)
            else:
                lo, hi = self.unit_span(a.unit)
                if not lo - 1e-12 <= a.x <= hi + 1e-12:
                    raise InputError(f"axles[{i}].x ({a.name}) = {a.x:g} m is off the frame of unit {a.unit!r}; "
                                     f"allowed: [{lo:g}, {hi:g}] m")
            if i and not a.x > self.axles[i - 1].x:
                raise InputError(
                    f"axles[{i}].x = {a.x:g} m must be behind axles[{i - 1}].x = {self.axles[i - 1].x:g} m"
                )
        lnames = [m.name for m in self.lumped] + [m.name for t in self.trailers for m in t.lumped]
        if len(set(lnames)) != len(lnames):
            raise InputError(f"lumped mass names must be unique, got {lnames}")
        # the frame's neutral axis stands a tire radius and the frame's height above the axles over the road
        ground = min(a.tire.radius for a in self.axles) + self.frame.height_above_axles
        for i, m in enumerate(self.lumped):
            on_frame(f"lumped[{i}].x ({m.name})", m.x)
            if m.z < -ground:
                raise InputError(f"lumped[{i}].z ({m.name}) = {m.z:g} m puts its centre of mass below the road; "
                                 f"allowed: >= {-ground:g} m (the frame's neutral axis is {ground:g} m above the "
                                 "road: the smallest tire radius + frame.height_above_axles)")
            if m.length:
                on_frame(f"lumped[{i}] ({m.name}) front end x - length/2", m.x - m.length / 2)
                on_frame(f"lumped[{i}] ({m.name}) rear end x + length/2", m.x + m.length / 2)
        if self.cab is not None:
            on_frame("cab.mount_front_x", self.cab.mount_front_x)
            on_frame("cab.mount_rear_x", self.cab.mount_rear_x)
        on_frame("seat.x", self.seat.x)
        if self.body is not None:
            b = self.body
            on_frame("body.x", b.x)
            for i, xm in enumerate(b.mount_x):
                on_frame(f"body.mount_x[{i}]", xm)
            top = self.frame.rail_height / 2
            if b.z < top - 1e-12:
                raise InputError(f"body.z = {b.z:g} m puts the body's centre of mass below the frame's top face; "
                                 f"allowed: >= {top:g} m (frame.rail_height/2 above the neutral axis)")

        self._check_bogies()

    def _check_units(self) -> None:
        """Unit names unique, every trailer towed by a unit in front, 1–4 axles per unit, every
        axle on a unit that exists, every coupling on the towing unit's frame."""
        names = [LEAD_UNIT] + [t.name for t in self.trailers]
        if len(set(names)) != len(names):
            raise InputError(f"unit names must be unique, got {names}")
        for k, t in enumerate(self.trailers):
            if t.towed_by not in names[:k + 1]:
                raise InputError(f"trailers[{k}] ({t.name}).towed_by = {t.towed_by!r} names no unit in front of it; "
                                 f"allowed: {', '.join(names[:k + 1])}")
            lo, hi = self.unit_span(t.towed_by)
            if not lo - 1e-12 <= t.coupling.x <= hi + 1e-12:
                raise InputError(f"trailers[{k}] ({t.name}).coupling.x = {t.coupling.x:g} m is off the towing unit "
                                 f"{t.towed_by!r}'s frame; allowed: [{lo:g}, {hi:g}] m")
        for a in self.axles:
            if a.unit not in names:
                raise InputError(f"axle {a.name!r}: unit = {a.unit!r} names no unit; allowed: {', '.join(names)}"
                                 + ("" if self.trailers else " (a trailer's axles need a [[trailers]] entry)"))
        for u in names:
            n = sum(a.unit == u for a in self.axles)
            if u != LEAD_UNIT and not 1 <= n <= MAX_AXLES_PER_UNIT:
                raise InputError(f"unit {u!r} has {n} axles; allowed: 1 to {MAX_AXLES_PER_UNIT} "
                                 "(give its axles unit = " + repr(u) + ")")
            if u == LEAD_UNIT and n > MAX_AXLES_PER_UNIT:
                raise InputError(f"the lead unit has {n} axles; allowed: 2 to {MAX_AXLES_PER_UNIT}")

    def _check_bogies(self) -> None:
        """Each bogie names two adjacent axles of one unit, no axle in two bogies; its spread set
        from their stations; an air bogie's axles air-sprung, the other kinds' steel."""
        import dataclasses

        by = {a.name: i for i, a in enumerate(self.axles)}
        seen: set[str] = set()
        fixed = []
        for k, b in enumerate(self.bogies):
            if len(b.axles) != 2:
                raise InputError(f"bogies[{k}].axles must name the group's two axles, got {list(b.axles)!r}")
            for n in b.axles:
                if n not in by:
                    raise InputError(f"bogies[{k}].axles names {n!r}, not an axle; allowed: {', '.join(by)}")
                if n in seen:
                    raise InputError(f"axle {n!r} is in two bogies; allowed: one bogie per axle")
                seen.add(n)
            i, j = by[b.axles[0]], by[b.axles[1]]
            a1, a2 = self.axles[i], self.axles[j]
            if j != i + 1 or a1.unit != a2.unit:
                raise InputError(f"bogies[{k}].axles = {list(b.axles)!r} must be two adjacent axles of one unit, "
                                 "front first")
            air = (a1.is_air, a2.is_air)
            if b.kind == "air" and not all(air):
                raise InputError(f"bogies[{k}] is an air bogie but its axles {list(b.axles)!r} are not both air-sprung "
                                 "([axles.air_spring])")
            if b.kind != "air" and any(air):
                raise InputError(f"bogies[{k}] is kind {b.kind!r} (steel leaves) but an axle of it is air-sprung; "
                                 "allowed: kind = 'air' for air axles")
            spread = a2.x - a1.x
            if spread > 3.0:
                raise InputError(f"bogies[{k}] axles are {spread:g} m apart; allowed: a bogie spread up to 3 m")
            half = spread / 2
            if not -half < b.pivot_offset < half:
                raise InputError(f"bogies[{k}].pivot_offset = {b.pivot_offset:g} m must lie between the axles; "
                                 f"allowed: ({-half:g}, {half:g}) m")
            fixed.append(dataclasses.replace(b, spread=spread) if b.spread != spread else b)
        object.__setattr__(self, "bogies", tuple(fixed))

    # --- units -----------------------------------------------------------------------------
    @property
    def unit_names(self) -> tuple[str, ...]:
        """The lead unit first, then the trailers front to rear."""
        return (LEAD_UNIT,) + tuple(t.name for t in self.trailers)

    def trailer(self, name: str) -> TrailerParams:
        """The trailer ``name``."""
        for t in self.trailers:
            if t.name == name:
                return t
        raise InputError(f"no trailer {name!r}; allowed: {', '.join(t.name for t in self.trailers) or 'none'}")

    def unit_span(self, unit: str) -> tuple[float, float]:
        """Stations of the unit's frame ends [m]."""
        if unit == LEAD_UNIT:
            return 0.0, self.frame.length
        t = self.trailer(unit)
        return t.frame_start, t.frame_end

    def unit_axles(self, unit: str) -> tuple[AxleParams, ...]:
        """The unit's axles, front to rear."""
        return tuple(a for a in self.axles if a.unit == unit)

    @property
    def lead_axles(self) -> tuple[AxleParams, ...]:
        """The lead unit's axles."""
        return self.unit_axles(LEAD_UNIT)

    def bogie_of(self, axle_name: str) -> BogieParams | None:
        """The bogie holding axle ``axle_name`` (None: sprung on its own)."""
        for b in self.bogies:
            if axle_name in b.axles:
                return b
        return None

    @property
    def length(self) -> float:
        """Overall length of the vehicle's frames on the station axis [m], front end to rear end (the
        lead frame's length for a rigid truck)."""
        if not self.trailers:
            return self.frame.length
        return max(self.frame.length, *(t.frame_end for t in self.trailers)) - min(0.0, *(t.frame_start
                                                                                        for t in self.trailers))

    @property
    def gross_mass(self) -> float:
        """Every unit's sprung mass and every axle's unsprung mass, driver excluded [kg]."""
        return self.sprung_mass + sum(t.mass for t in self.trailers) + self.unsprung_mass

    # --- derived quantities used by both models -------------------------------------------
    @property
    def lateral(self) -> bool:
        """The truck has lateral and yaw freedom (its tires give a lateral stiffness)."""
        return self.axles[0].tire.lateral_stiffness is not None

    @property
    def tire_envelope(self) -> str:
        """The road every tire follows (``TireParams.envelope``, one for all axles)."""
        return self.axles[0].tire.envelope

    @property
    def wheelbase(self) -> float:
        """The lead unit's first to last axle [m]."""
        lead = self.lead_axles
        return lead[-1].x - lead[0].x

    @property
    def sprung_mass(self) -> float:
        """Everything above the axles, driver excluded [kg]."""
        cab = self.cab.mass if self.cab is not None else 0.0
        body = self.body.mass if self.body is not None else 0.0
        return (self.frame.mass + sum(m.mass for m in self.lumped) + cab + body + self.seat.mass
                + self.seat.cushion_mass)

    @property
    def unsprung_mass(self) -> float:
        """[kg]"""
        return sum(a.unsprung_mass for a in self.axles)

    def replace(self, **changes) -> VehicleParams:
        """A copy with top-level fields changed (``dataclasses.replace``)."""
        import dataclasses

        return dataclasses.replace(self, **changes)

    def with_tire_envelope(self, envelope: str) -> VehicleParams:
        """The same truck with every tire following ``envelope`` (``TireParams.envelope``: point,
        cam or radial); the cam sizes given stay.  Unchanged where it already does."""
        import dataclasses

        choice("tire envelope", envelope, TIRE_ENVELOPES)
        if self.tire_envelope == envelope:
            return self
        return self.replace(axles=tuple(dataclasses.replace(a, tire=dataclasses.replace(a.tire, envelope=envelope))
                                        for a in self.axles))

    def without_lateral(self) -> VehicleParams:
        """The same truck without lateral and yaw freedom: no tire lateral stiffness, the thesis's
        vertical / roll truck (its roll axis a hinge on the centre line), which the open-loop engines
        (rollout, the batch rollout) step and which drives roads beyond the lateral model's range
        (class H: airborne most of the time).  A set without lateral freedom is returned unchanged."""
        import dataclasses

        if not self.lateral:
            return self
        return self.replace(axles=tuple(dataclasses.replace(a, tire=dataclasses.replace(
            a.tire, lateral_stiffness=None, lateral_damping=0.0, cornering_stiffness=None)) for a in self.axles),
            name=f"{self.name}-vertical")

    def with_leaf_friction(self, model: str) -> VehicleParams:
        """The same truck with every axle's inter-leaf friction ``model`` (``"coulomb"``: MuJoCo's
        friction loss, which the open-loop engines step; ``"fancher"``: the exponential law)."""
        import dataclasses

        return self.replace(axles=tuple(dataclasses.replace(a, suspension=dataclasses.replace(
            a.suspension, friction_model=model)) for a in self.axles))

    def without_longitudinal_slip(self) -> VehicleParams:
        """The same truck with no longitudinal slip force on its tires (``longitudinal_slip_stiffness``
        None): the road's slope force alone, open-loop (the modal cross-checks' and the open-loop
        engines' truck)."""
        import dataclasses

        return self.replace(axles=tuple(dataclasses.replace(a, tire=dataclasses.replace(
            a.tire, longitudinal_slip_stiffness=None)) for a in self.axles))

    def open_loop(self) -> VehicleParams:
        """The same truck in the form the open-loop engines (rollout, the batch rollout) step: no
        lateral freedom (:meth:`without_lateral`), no longitudinal slip
        (:meth:`without_longitudinal_slip`) and Coulomb leaves (:meth:`with_leaf_friction`)."""
        return self.without_lateral().without_longitudinal_slip().with_leaf_friction("coulomb")

    def with_welded_body(self, name: str = "payload") -> VehicleParams:
        """The same truck with its cargo body (if any) welded to the frame instead of on mounts.

        The body becomes a spread :class:`LumpedMass` ``name`` over ``body.length`` centred on
        ``body.x`` (kept on the frame), at height ``body.z``, with the body's pitch and roll inertia
        (its pitch inertia holds the spread part m L²/12 and the tall load's excess): the welded
        lumped-payload option the thesis set uses, for comparisons with the body on mounts and for
        the checks of the welded-item frame chain.  A set without a body is returned unchanged.
        """
        b = self.body
        if b is None:
            return self
        L = min(b.length, 2 * b.x, 2 * (self.frame.length - b.x))
        spread = b.mass * L**2 / 12.0
        pay = LumpedMass(name=name, mass=b.mass, x=b.x, length=L, pitch_inertia=max(b.pitch_inertia, spread),
                         roll_inertia=b.roll_inertia, z=b.z)
        return self.replace(body=None, lumped=self.lumped + (pay,))



def vehicle_warnings(params: VehicleParams) -> list[str]:
    """Values that can be built but lie outside any real road truck, one line each (empty: none).

    The checks: a tire radius outside the road-truck range (17.5 in to 24.5 in rims), a gross
    mass above that of the heaviest single road vehicle, a lumped mass or cargo body whose centre
    of mass stands more than 3 m above the frame.
    """
    out = []
    lo, hi = _TIRE_RADIUS_TYPICAL
    for a in params.axles:
        if not lo <= a.tire.radius <= hi:
            out.append(f"axle {a.name}: tire radius {a.tire.radius:g} m is outside road-truck tires ({lo:g} to "
                       f"{hi:g} m); the results are not those of a road truck")
    gross = params.frame.mass + sum(m.mass for m in params.lumped) + (params.body.mass if params.body else 0.0) \
        + sum(a.unsprung_mass for a in params.axles if hasattr(a, "unsprung_mass")) \
        + sum(t.mass for t in getattr(params, "trailers", ()))
    if gross > _GROSS_MASS_TYPICAL:
        out.append(f"gross mass {gross:.4g} kg is above the heaviest single road vehicles ({_GROSS_MASS_TYPICAL:g} kg)")
    for m in params.lumped:
        if m.z > 3.0:
            out.append(f"lumped mass {m.name!r}: centre of mass {m.z:g} m above the frame (real loads: < 3 m)")
    if params.body is not None and params.body.z > 3.0:
        out.append(f"body: centre of mass {params.body.z:g} m above the frame (real loads: < 3 m)")
    return out
