"""A towed unit and its coupling: :class:`TrailerParams`, :class:`CouplingParams` (units and
conventions: :mod:`truckride.params.vehicle`).

A vehicle is units and axles: the lead unit (the rigid truck or the tractor: ``VehicleParams``'s
own frame, cab, seat and occupant) and, behind it, the trailers in ``VehicleParams.trailers``, each
a segmented flexible ladder frame of its own with its lumped items and cargo body, hitched to the
unit in front by a coupling.  Every station of the vehicle (axles, lumped items, the coupling, a
trailer's frame ends) lies on **one station axis**, rearward from the lead frame's front end, with
the combination drawn straight: a trailer's frame spans ``[frame_start, frame_start + length]``.

The semitrailer's frame stands level at its design height: the fifth wheel's plate height above
the tractor frame follows from the two frames' ride heights over their tires
(:func:`coupling_height`), as the kingpin plate of a real semitrailer is set for a level trailer.
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import choice, in_range
from truckride.errors import InputError
from truckride.params._checks import _nonneg
from truckride.params.body import LumpedMass
from truckride.params.frame import FrameParams

__all__ = ["COUPLING_KINDS", "CouplingParams", "TrailerParams", "coupling_height"]

#: the couplings built: a fifth wheel (kingpin on the tractor's plate) for a semitrailer
COUPLING_KINDS = ("fifth_wheel",)


@dataclass(frozen=True)
class CouplingParams:
    """The hitch of a trailer to the unit in front.

    Attributes
    ----------
    kind : {"fifth_wheel"}
        ``fifth_wheel``: the semitrailer's kingpin in the tractor's fifth-wheel plate, a universal
        joint: pitch free (the plate's transverse pivot), yaw free (the kingpin; with lateral
        freedom), roll stiff with the compliance below.
    x : float
        Station of the kingpin (over the fifth wheel's centre) [m], on the vehicle's station axis.
    roll_stiffness : float
        Roll stiffness of the coupling between the two frames [N·m/rad], > 0: the plate's and its
        mounting's compliance (a fifth wheel transmits roll moment: the semitrailer's roll is held by
        the tractor's frame through it).
    roll_damping : float
        Roll damping of the coupling [N·m·s/rad], >= 0.
    pitch_friction_moment : float
        Coulomb friction moment of the plate's transverse pivot and the greased plate [N·m], >= 0
        (0: a free pivot).
    vertical_stiffness : float
        Vertical stiffness of the plate on its mounting (brackets, rubber bushes) [N/m], > 0: the
        kingpin load is this spring's force, a channel of every drive (ESTIMATE default 5e7: a
        bushed mounting deflecting ~2 mm under a 10 t kingpin load; no measured value read).
    vertical_damping : float
        Its damping [N·s/m], >= 0 (ESTIMATE default 5e4: ζ ≈ 0.1 against a 2 t share of the frames).
    """

    x: float
    kind: str = "fifth_wheel"
    roll_stiffness: float = 2.0e6
    roll_damping: float = 2.0e4
    pitch_friction_moment: float = 0.0
    vertical_stiffness: float = 5.0e7
    vertical_damping: float = 5.0e4

    def __post_init__(self):
        choice("coupling kind", self.kind, COUPLING_KINDS)
        object.__setattr__(self, "x", in_range("x", self.x, -1e3, 1e3, "m"))
        object.__setattr__(self, "roll_stiffness",
                           in_range("roll_stiffness", self.roll_stiffness, 0.0, 1e9, "N m/rad", closed=False))
        _nonneg(self, "roll_damping", unit="N m s/rad")
        _nonneg(self, "pitch_friction_moment", unit="N m")
        object.__setattr__(self, "vertical_stiffness", in_range("vertical_stiffness", self.vertical_stiffness, 0.0,
                                                                1e10, "N/m", closed=False))
        _nonneg(self, "vertical_damping", unit="N s/m")


@dataclass(frozen=True)
class TrailerParams:
    """A towed unit: its frame, what it carries, and its coupling to the unit in front.

    Attributes
    ----------
    name : str
        The unit's name (an identifier; its axles give it as ``AxleParams.unit``, its channels and
        bodies carry it as prefix).
    frame : FrameParams
        Its own segmented ladder frame.
    frame_start : float
        Station of the frame's front end on the vehicle's station axis [m] (ahead of the kingpin:
        a semitrailer's front overhang; it may lie ahead of the lead unit's rear axle).
    coupling : CouplingParams
        The hitch to the unit in front (its ``x`` on both frames).
    lumped : tuple of LumpedMass
        Items welded to the trailer's frame (stations on the vehicle's axis): its payload too (a
        semitrailer's load floor is its frame; a cargo body on mounts is the lead unit's ``[body]``).
    towed_by : str
        The unit in front: ``"lead"`` (default) or an earlier trailer's name.
    description : str
    """

    name: str
    frame: FrameParams
    frame_start: float
    coupling: CouplingParams
    lumped: tuple[LumpedMass, ...] = ()
    towed_by: str = "lead"
    description: str = ""

    def __post_init__(self):
        object.__setattr__(self, "lumped", tuple(self.lumped))
        if not isinstance(self.name, str) or not self.name.isidentifier() or self.name == "lead":
            raise InputError(f"trailer name must be an identifier other than 'lead', got {self.name!r}")
        object.__setattr__(self, "frame_start", in_range("frame_start", self.frame_start, -1e3, 1e3, "m"))
        lo, hi = self.frame_start, self.frame_end
        if not lo - 1e-12 <= self.coupling.x <= hi + 1e-12:
            raise InputError(f"coupling.x = {self.coupling.x:g} m is off the trailer {self.name!r}'s frame; "
                             f"allowed: [{lo:g}, {hi:g}] m")
        for i, m in enumerate(self.lumped):
            if not lo - 1e-12 <= m.x <= hi + 1e-12:
                raise InputError(f"lumped[{i}].x ({m.name}) = {m.x:g} m is off the trailer {self.name!r}'s frame; "
                                 f"allowed: [{lo:g}, {hi:g}] m")
            if m.length and not (lo - 1e-12 <= m.x - m.length / 2 and m.x + m.length / 2 <= hi + 1e-12):
                raise InputError(f"lumped[{i}] ({m.name}) of length {m.length:g} m at x = {m.x:g} m overhangs the "
                                 f"trailer {self.name!r}'s frame; allowed: inside [{lo:g}, {hi:g}] m")

    @property
    def frame_end(self) -> float:
        """Station of the frame's rear end [m]."""
        return self.frame_start + self.frame.length

    @property
    def mass(self) -> float:
        """The unit's sprung mass: frame and lumped items [kg]."""
        return self.frame.mass + sum(m.mass for m in self.lumped)

    def items(self) -> list[tuple[float, float]]:
        """(mass [kg], station [m]) of everything its frame carries (frame, lumped items)."""
        return [(self.frame.mass, self.frame_start + self.frame.length / 2)] + [(m.mass, m.x) for m in self.lumped]


def coupling_height(front_ride: float, trailer_ride: float) -> float:
    """Height of the trailer's frame neutral axis above the towing frame's at the coupling [m] for a
    level trailer: the difference of the two frames' design heights above the road (each its
    largest loaded tire radius + ``height_above_axles``).

    Parameters
    ----------
    front_ride, trailer_ride : float
        Neutral-axis height above the road of the towing frame and of the trailer's frame [m].
    """
    dz = trailer_ride - front_ride
    if dz < 0.0:
        raise InputError(f"the trailer's frame would stand {-dz:.3g} m below the towing frame's neutral axis at "
                         "the coupling; allowed: a trailer frame at or above it (raise the trailer's "
                         "frame.height_above_axles)")
    return dz
