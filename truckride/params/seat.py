"""The driver's suspended seat: :class:`SeatParams` (units and conventions: :mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import in_range
from truckride.params._checks import _nonneg, _pos

__all__ = ["SeatParams"]


@dataclass(frozen=True)
class SeatParams:
    """Driver's seat: a suspended seat frame and a cushion, under the driver's pelvis.

    Chain (bottom to top): frame or cab floor —(suspension_k, suspension_c, friction_force,
    end-stops at ± stroke/2)— seat frame ``mass`` —(cushion_k, cushion_c)— cushion top
    ``cushion_mass`` — driver's contact element.  The suspension's friction and end-stops are
    nonlinear (3-D model and seat rig only; the modal models take the linear seat).

    Attributes
    ----------
    x : float
        Station of the seat [m] (on the cab if the vehicle has one, else on the frame).
    mass : float
        Seat frame and pan moving on the seat suspension [kg].
    suspension_k, suspension_c : float
        Seat suspension rate [N/m] and damping [N·s/m].
    cushion_mass : float
        Moving part of the cushion foam [kg].
    cushion_k, cushion_c : float
        Cushion rate [N/m] and damping [N·s/m].
    friction_force : float
        Coulomb (break-out) friction of the seat mechanism (scissors, rollers, guides, air
        spring) acting on the seat suspension [N], 0–1000 N; 0 (default): frictionless.  3-D model:
        MuJoCo friction loss on ``seat_z`` (:mod:`truckride.truck.subsystems.seat`); the seat rig:
        the Dahl slider of :mod:`truckride.seat.model` (:func:`truckride.seat.seat_from_seat_params`).
    stroke : float
        Total seat-suspension travel between the end-stops [m], 0.005–0.5 m: ± ``stroke/2`` from
        the static (mid-ride) position, as in :class:`truckride.seat.SuspensionSeat`.
    stop_rate : float
        Initial rate of each end-stop buffer once touched (bottom and top alike) [N/m]; 0
        (default): no stops.  The buffer is progressive: rate k from ``stroke/2``, 3k from
        ``stroke/2 + stop_progression`` (:mod:`truckride.truck.subsystems.stops`).
    stop_progression : float
        Buffer compression after which the end-stop's rate triples [m], 0 < p < 0.1 m.  The
        piecewise-linear buffer equals the rig's cubic one, ``F = k δ + k₃ δ³`` with
        ``k₃ = k / (4 p²)``, at δ = 2p (both ``4 k p``).
    """

    x: float
    mass: float
    suspension_k: float
    suspension_c: float
    cushion_mass: float
    cushion_k: float
    cushion_c: float
    friction_force: float = 0.0
    stroke: float = 0.100
    stop_rate: float = 0.0
    stop_progression: float = 0.005

    def __post_init__(self):
        object.__setattr__(self, "x", in_range("x", self.x, -1e6, 1e6, "m"))
        _pos(self, "mass", "cushion_mass", unit="kg")
        _pos(self, "suspension_k", "cushion_k", unit="N/m")
        _nonneg(self, "suspension_c", "cushion_c", unit="N s/m")
        # above ~1 kN a seat would not move under a driver; the rig's stroke limits (5 mm-0.5 m)
        object.__setattr__(self, "friction_force", in_range("friction_force", self.friction_force, 0.0, 1000.0, "N"))
        object.__setattr__(self, "stroke", in_range("stroke", self.stroke, 0.005, 0.5, "m"))
        _nonneg(self, "stop_rate", unit="N/m")
        object.__setattr__(self, "stop_progression",
                           in_range("stop_progression", self.stop_progression, 0.0, 0.1, "m", closed=False))

    @property
    def clearance(self) -> float:
        """Free travel from the static (mid-ride) position to either end-stop [m] (``stroke / 2``)."""
        return 0.5 * self.stroke
