"""The cab on its suspension: :class:`CabParams` (units and conventions: :mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import in_range
from truckride.errors import InputError
from truckride.params._checks import _nonneg, _pos

__all__ = ["CAB_KINDS", "CabParams"]

#: Cab suspension layouts (:attr:`CabParams.kind`): four vertical mounts (the first model), a tilt
#: cab on front pivot bushings with rear springs/dampers, or four spring/damper units with a front
#: anti-roll bar (:mod:`truckride.truck.subsystems.cab`).
CAB_KINDS = ("four_mount", "pivot", "four_point_arb")


@dataclass(frozen=True)
class CabParams:
    """Cab on its suspension: a rigid body in bounce, pitch and roll on the frame.

    Three layouts (``kind``, :data:`CAB_KINDS`); the MuJoCo template is
    :func:`truckride.truck.subsystems.cab.build_cab`, the pitch-plane one
    :func:`truckride.modal.pitch_plane.build_pitch_plane`:

    * ``"four_mount"`` (default): four vertical mounts, front pair at ``mount_front_x`` and rear
      pair at ``mount_rear_x``, ``mount_track`` apart; the cab pitches and rolls about a hinge in
      the mount plane at the mounts' centre, resisted by the mounts only.  Roll rate
      ``K_φ = (k_f + k_r) (t/2)²`` [N·m/rad].
    * ``"pivot"``: the tilt cab of a semi-floating suspension — front pivot bushings on a transverse
      axis at ``mount_front_x`` (``mount_front_k``: their vertical rate, both together, stiff; the
      cab pitches about the pivot line), a front anti-roll (torsion) bar ``front_roll_rate``
      resisting roll at the front, rear springs (coil or air) with dampers at ``mount_rear_x``,
      ``mount_track`` apart (their own roll rate ``k_r (t/2)²``).  Roll rate
      ``K_φ = front_roll_rate + k_r (t/2)²``; on a rigid frame with rigid bushings the pitch
      mode is ``ω² = (k_r l_r² − m g h) / (I_cg + m l²)`` about the pivot (``l_r`` rear springs
      to pivot, ``l`` and ``h`` the centre of mass's distance and height from the pivot).
      ``lateral_rod``: a rear lateral (Panhard) rod, recorded only — the truck has no lateral
      freedom yet, so a rod that carries lateral force has nothing to act on in this vertical /
      roll model.
    * ``"four_point_arb"``: full-floating — four spring/damper units as ``"four_mount"`` plus a
      front anti-roll bar ``front_roll_rate`` (roll rate added at the front):
      ``K_φ = (k_f + k_r) (t/2)² + front_roll_rate``.

    Attributes
    ----------
    mass, pitch_inertia, roll_inertia : float
        [kg], about its centre of mass [kg·m²].
    x : float
        Station of its centre of mass [m].
    z : float
        Height of its centre of mass above the frame's neutral axis [m] (3-D model).
    mount_front_x, mount_rear_x : float
        Stations of the front mounts (``"pivot"``: the pivot line) and the rear mounts [m].
    mount_front_k, mount_rear_k : float
        Vertical rates of the front and rear mount pairs (both sides) [N/m]; ``"pivot"``: the
        front is the pivot bushings' vertical rate (both).
    mount_front_c, mount_rear_c : float
        Damping of the front and rear mount pairs [N·s/m].
    mount_track : float
        Lateral distance between the left and right cab mounts [m] (3-D model); ``"pivot"``: of
        the rear springs (the front bushings do not resist roll, the torsion bar does).
    kind : {"four_mount", "pivot", "four_point_arb"}
        The suspension layout (see above).
    front_roll_rate : float
        Front anti-roll (torsion) bar rate about the cab's roll axis [N·m/rad], > 0 for
        ``"pivot"`` and ``"four_point_arb"``, 0 (not given) for ``"four_mount"``; 3-D model only
        (roll is out of the pitch plane).
    lateral_rod : bool
        ``"pivot"``: a rear lateral (Panhard) rod is fitted (inactive here, see above).
    """

    mass: float
    pitch_inertia: float
    x: float
    mount_front_x: float
    mount_rear_x: float
    mount_front_k: float
    mount_rear_k: float
    mount_front_c: float = 0.0
    mount_rear_c: float = 0.0
    roll_inertia: float = 0.0
    z: float = 1.2
    mount_track: float = 1.2
    kind: str = "four_mount"
    front_roll_rate: float = 0.0
    lateral_rod: bool = False

    def __post_init__(self):
        if self.kind not in CAB_KINDS:
            raise InputError(f"kind must be one of {', '.join(CAB_KINDS)}, got {self.kind!r}")
        _pos(self, "mass", unit="kg")
        _pos(self, "pitch_inertia", unit="kg m^2")
        object.__setattr__(self, "mount_track", in_range("mount_track", self.mount_track, 0.1, 3.0, "m"))
        _pos(self, "mount_front_k", "mount_rear_k", unit="N/m")
        _nonneg(self, "mount_front_c", "mount_rear_c", unit="N s/m")
        _nonneg(self, "roll_inertia")
        if self.kind == "four_mount":
            if self.front_roll_rate != 0.0:
                raise InputError(f"front_roll_rate applies to kind 'pivot' or 'four_point_arb' (an anti-roll bar); "
                                 f"kind 'four_mount' has none, got {self.front_roll_rate!r} N m/rad")
        else:
            _pos(self, "front_roll_rate", unit="N m/rad")
        if self.lateral_rod and self.kind != "pivot":
            raise InputError(f"lateral_rod applies to kind 'pivot' only, got kind {self.kind!r}")
        for n in ("x", "mount_front_x", "mount_rear_x", "z"):
            object.__setattr__(self, n, in_range(n, getattr(self, n), -1e6, 1e6, "m"))
        if not self.mount_front_x < self.mount_rear_x:
            raise InputError(
                f"mount_rear_x must be > mount_front_x = {self.mount_front_x:g} m, got {self.mount_rear_x:g}"
            )

    @property
    def hinge_x(self) -> float:
        """Station of the cab's pitch/roll hinge [m]: the pivot line (``"pivot"``), else the mounts' centre."""
        return self.mount_front_x if self.kind == "pivot" else 0.5 * (self.mount_front_x + self.mount_rear_x)

    @property
    def roll_rate(self) -> float:
        """Roll rate of the cab suspension about its hinge [N·m/rad] (springs and bar, no gravity)."""
        rear = self.mount_rear_k * (self.mount_track / 2) ** 2
        if self.kind == "pivot":
            return self.front_roll_rate + rear
        return self.mount_front_k * (self.mount_track / 2) ** 2 + rear + self.front_roll_rate
