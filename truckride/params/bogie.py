"""A tandem axle group's load-sharing linkage: :class:`BogieParams` (the laws:
:mod:`truckride.suspension.bogie`; axle 1 is the group's front axle, stations run rearward).

Every field is a plain float or string, so a TOML table maps onto the class key by key
(:func:`truckride.params.io.build_dataclass`).

Defaults: an axle spread of 1.35 m, inside the 1.3–1.8 m band for which EU Directive 96/53/EC
(Annex I) sets the motor-vehicle tandem limit of 18 t (19 t with twin tyres and air suspension on
the driven axle) — UNVERIFIED: quoted from memory of the directive, not read in a stored copy; the
pivot centred (equal shares); rocker arms of 0.15 m with centred axles on symmetric leaves (β = ½)
and a frictionless rocker: ESTIMATE (no drawing of a real equaliser could be read).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import choice, in_range, positive
from truckride.errors import InputError
from truckride.params._checks import _nonneg
from truckride.suspension import bogie as law

__all__ = ["BOGIE_KINDS", "BogieParams"]

BOGIE_KINDS = ("walking_beam", "equaliser", "air")


@dataclass(frozen=True)
class BogieParams:
    """Load-sharing linkage of a two-axle group.

    Attributes
    ----------
    kind : {"walking_beam", "equaliser", "air"}
        ``walking_beam``: a rigid beam pivoted on the frame carries both axles; ``equaliser``: a
        four-spring tandem, each axle on its own leaf, the inner leaf eyes on a rocker pivoted on
        the frame; ``air``: air springs whose bags share one pressure through a connecting pipe.
    spread : float
        Distance between the group's two axles [m], in (0, 3].
    pivot_offset : float
        Walking beam: the pivot's distance behind the middle of the axles [m]; |offset| <
        spread/2.  0: equal shares.
    rocker_arm_front, rocker_arm_rear : float
        Equaliser: lever arms r1, r2 of the rocker, pivot to the front and the rear leaf's eye [m].
    eye_fraction_front : float
        Equaliser: β1, the fraction of the front axle's load its leaf puts on the rocker (its rear
        eye): the axle's distance from the leaf's front eye over the eye-to-eye length, in (0, 1).
    eye_fraction_rear : float
        Equaliser: β2, the fraction of the rear axle's load on the rocker (the rear leaf's front
        eye): the axle's distance from the leaf's rear eye over its length, in (0, 1).
    rocker_friction_moment : float
        Equaliser: Coulomb friction moment at the rocker's pivot [N·m], >= 0; it lets the axle loads
        stand anywhere in a band (:meth:`load_band`).
    lever_ratio_front, lever_ratio_rear : float
        Air: axle load per unit bag force of each axle (bag arm / axle arm of a trailing arm), > 0;
        1 for bags over the axle.
    beam_inertia : float
        Walking beam: the beam's own pitch inertia about its pivot [kg·m²], >= 0 (the axles add
        m1 a² + m2 b²).
    axles : tuple of str
        In a vehicle (``VehicleParams.bogies``): the names of the group's two axles, front first,
        adjacent on one unit; the vehicle sets ``spread`` from their stations.
    """

    kind: str = "walking_beam"
    spread: float = 1.35
    pivot_offset: float = 0.0
    rocker_arm_front: float = 0.15
    rocker_arm_rear: float = 0.15
    eye_fraction_front: float = 0.5
    eye_fraction_rear: float = 0.5
    rocker_friction_moment: float = 0.0
    lever_ratio_front: float = 1.0
    lever_ratio_rear: float = 1.0
    beam_inertia: float = 0.0
    axles: tuple[str, ...] = ()

    def __post_init__(self):
        choice("bogie kind", self.kind, BOGIE_KINDS)
        object.__setattr__(self, "axles", tuple(self.axles))
        if self.axles and (len(self.axles) != 2 or not all(isinstance(a, str) for a in self.axles)):
            raise InputError(f"bogie axles must be the names of two axles, front first, got {list(self.axles)!r}")

        def put(name, lo, hi, unit, closed=False):
            object.__setattr__(self, name, in_range(name, getattr(self, name), lo, hi, unit, closed=closed))

        spread = positive("spread", self.spread, "m")
        if spread > 3.0:
            raise InputError(f"spread must be in (0, 3] m, got {spread:g}")
        object.__setattr__(self, "spread", spread)
        half = 0.5 * self.spread
        put("pivot_offset", -half, half, "m (inside the axles)")
        put("rocker_arm_front", 0.0, 1.0, "m")
        put("rocker_arm_rear", 0.0, 1.0, "m")
        put("eye_fraction_front", 0.0, 1.0, "")
        put("eye_fraction_rear", 0.0, 1.0, "")
        _nonneg(self, "rocker_friction_moment", unit="N m")
        put("lever_ratio_front", 0.0, 10.0, "")
        put("lever_ratio_rear", 0.0, 10.0, "")
        _nonneg(self, "beam_inertia", unit="kg m²")

    def static_axle_loads(self, group_load: float, areas=None) -> tuple[float, float]:
        """``(F1, F2)`` [N] of the group's two axles under ``group_load`` [N] (frictionless
        linkage; ``areas`` [m²]: the air kind's total effective area on each axle)."""
        if self.kind == "walking_beam":
            return law.walking_beam_loads(group_load, self.spread, self.pivot_offset)
        if self.kind == "equaliser":
            e = law.equaliser_loads(group_load, self.rocker_arm_front, self.rocker_arm_rear,
                                    self.eye_fraction_front, self.eye_fraction_rear)
            return e.front, e.rear
        if areas is None or len(areas) != 2:
            raise InputError("an air bogie's static loads need areas = (front, rear) effective areas in m²")
        loads, _ = law.air_tandem_loads(group_load, areas, (self.lever_ratio_front, self.lever_ratio_rear))
        return float(loads[0]), float(loads[1])

    def pitch_frequency(self, k_front: float, k_rear: float, m_front: float, m_rear: float) -> float:
        """Walking beam: pitch frequency [Hz] about the pivot on tires of rates ``k_front``,
        ``k_rear`` [N/m] with axle masses ``m_front``, ``m_rear`` [kg]
        (:func:`truckride.suspension.bogie.walking_beam_pitch_frequency`)."""
        if self.kind != "walking_beam":
            raise InputError(f"a pitch frequency is a walking beam's; this bogie is kind {self.kind!r}")
        return law.walking_beam_pitch_frequency(self.spread, k_front, k_rear, self.pivot_offset,
                                                self.beam_inertia, m_front, m_rear)

    def load_band(self, group_load: float) -> tuple[float, float]:
        """``(F1_min, F1_max)`` [N]: the front axle loads the linkage can hold statically (the
        equaliser's friction band; a single value for the other kinds, which have no friction)."""
        if self.kind == "equaliser":
            return law.equaliser_load_band(group_load, self.rocker_arm_front, self.rocker_arm_rear,
                                           self.eye_fraction_front, self.eye_fraction_rear,
                                           self.rocker_friction_moment)
        if self.kind == "air":
            raise InputError("an air bogie's load band needs the bags' areas: use static_axle_loads")
        f1, _ = self.static_axle_loads(group_load)
        return f1, f1
