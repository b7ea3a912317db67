"""Leaf-spring suspension of one axle: :class:`SuspensionParams` (units and conventions:
:mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import in_range
from truckride.errors import InputError
from truckride.params._checks import _nonneg, _pos

__all__ = ["DEFAULT_BUMP_CLEARANCE", "DEFAULT_REBOUND_CLEARANCE", "SuspensionParams"]

#: [m] default suspension travel from the static (laden) position to the bump stop and to the
#: rebound limit, each leaf-spring axle: ~3 in, the deflection range over which the leaf springs
#: of Fancher et al. (1986, UMTRI DOT HS 807 125) were measured about their static load.
#: UNVERIFIED: quoted from memory of that factbook, not checked against its tables; a truck's own
#: drawings (axle-to-frame clearance at the jounce bumper, rebound strap length) replace it.
DEFAULT_BUMP_CLEARANCE = 0.075
DEFAULT_REBOUND_CLEARANCE = 0.075


@dataclass(frozen=True)
class SuspensionParams:
    """Leaf-spring suspension of one axle (both sides together).

    Attributes
    ----------
    spring_rate : float or None
        Vertical rate at the axle [N/m].  None only on an air-sprung axle
        (``AxleParams.air_spring``), whose rate is the bags' (:attr:`AxleParams.air_rate`).
    damping : float
        Linear coefficient of the (passive) damper at the axle [N·s/m]; the LTI path uses it,
        the integrator path may replace it by a damper object.
    friction_force : float
        Inter-leaf Coulomb friction of the leaf pack at the axle, half the width of the
        force–deflection hysteresis band [N] (3-D / nonlinear models; not in the LTI model).
    leaf_length : float
        Eye-to-eye length of the leaf spring [m] (3-D model).
    anti_roll_rate : float
        Auxiliary roll stiffness of the axle relative to the frame, beyond what the two leaves'
        vertical rates give (anti-roll bar, leaf-pack twist) [N·m/rad] (3-D model).
    bump_clearance : float
        Compression from the static position at which the axle meets its bump stop (jounce
        bumper) [m], > 0; default :data:`DEFAULT_BUMP_CLEARANCE`.  Beyond it the linear leaf
        is out of its range (:mod:`truckride.range_checks`).
    rebound_clearance : float
        Extension from the static position at which the rebound limit (strap, damper end
        stop) is reached [m], > 0; default :data:`DEFAULT_REBOUND_CLEARANCE`.
    bump_stop_rate, rebound_stop_rate : float
        Initial rate of the bump stop and of the rebound stop beyond their clearances, the axle's
        two sides together [N/m] (3-D model: progressive stops,
        :mod:`truckride.truck.subsystems.stops`); 0 (default): no stop.
    friction_model : {"coulomb", "fancher"}
        ``coulomb`` (default): MuJoCo's friction loss, a rigid stick inside the band; ``fancher``:
        Fancher's exponential law with a finite pre-sliding slope and a band growing with the
        leaf load (:mod:`truckride.leaf_friction`; the compiled engine and the Python loop).
    friction_beta : float
        Fancher's length β [m]: a reversal approaches the opposite envelope as exp(−|Δδ|/β)
        (pre-sliding slope 2 F_c/β); only with ``friction_model = "fancher"``.
    """

    damping: float
    spring_rate: float | None = None
    friction_force: float = 0.0
    leaf_length: float = 1.4
    anti_roll_rate: float = 0.0
    bump_clearance: float = DEFAULT_BUMP_CLEARANCE
    rebound_clearance: float = DEFAULT_REBOUND_CLEARANCE
    bump_stop_rate: float = 0.0
    rebound_stop_rate: float = 0.0
    friction_model: str = "coulomb"
    friction_beta: float = 0.002

    def __post_init__(self):
        # None: an air-sprung axle, whose rate its AxleParams derives from the bags
        if self.spring_rate is not None:
            _pos(self, "spring_rate", unit="N/m")
        if self.friction_model not in ("coulomb", "fancher"):
            raise InputError(f"friction_model must be one of coulomb, fancher, got {self.friction_model!r}")
        object.__setattr__(self, "friction_beta", in_range("friction_beta", self.friction_beta, 0.0, 0.1, "m",
                                                           closed=False))
        _nonneg(self, "damping", unit="N s/m")
        _nonneg(self, "friction_force", unit="N")
        _pos(self, "leaf_length", unit="m")
        _nonneg(self, "anti_roll_rate", unit="N m/rad")
        # a clearance <= 0 would put the stop at or inside the static position
        for n in ("bump_clearance", "rebound_clearance"):
            object.__setattr__(self, n, in_range(n, getattr(self, n), 0.0, 1.0, "m", closed=False))
        _nonneg(self, "bump_stop_rate", "rebound_stop_rate", unit="N/m")

    @property
    def spring_rate_per_side(self) -> float:
        """[N/m]"""
        return self.spring_rate / 2

    @property
    def damping_per_side(self) -> float:
        """[N·s/m]"""
        return self.damping / 2
