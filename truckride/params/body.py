"""What the frame carries: welded :class:`LumpedMass` items and the cargo body on mounts
:class:`BodyParams` (units and conventions: :mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import in_range, non_negative, positive
from truckride.errors import InputError
from truckride.params._checks import GRAVITY, _max_mass, _nonneg, _pos

__all__ = ["BODY_KINDS", "BodyParams", "LumpedMass"]

#: Cargo body kinds (:attr:`BodyParams.kind`): a van box, a tank, a tipper (dump) body.  The kind
#: names the body for the reader and the picture; its numbers are the parameters'.
BODY_KINDS = ("box", "tank", "tipper")


@dataclass(frozen=True)
class LumpedMass:
    """A body carried rigidly by the frame (engine, payload, fuel tank ...).

    Attributes
    ----------
    name : str
        Identifier (``engine``, ``payload`` ...), used in channel names.
    mass : float
        [kg].
    x : float
        Station of its centre of mass [m] (rearward from the frame front).
    pitch_inertia : float
        Pitch inertia about its own centre of mass [kg·m²].
    length : float
        Length over which it rests on the frame [m]; 0 = a point mount. A payload is spread
        uniformly over ``[x − length/2, x + length/2]`` (a long load does not stiffen the frame at
        one point); ``pitch_inertia`` must then be ≥ m·length²/12 (that part is the spread mass).
    roll_inertia : float
        Roll inertia about its own centre of mass [kg·m²] (3-D model).
    z : float
        Height of its centre of mass above the frame's neutral axis [m] (3-D model).
    y : float
        Lateral position of its centre of mass, left positive (ISO 8855) [m] (3-D model; a
        side-mounted tank or battery box).  The pitch-plane model ignores it.
    """

    name: str
    mass: float
    x: float
    pitch_inertia: float = 0.0
    length: float = 0.0
    roll_inertia: float = 0.0
    z: float = 0.0
    y: float = 0.0

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise InputError(f"lumped mass name must be an identifier (letters, digits, _), got {self.name!r}")
        _pos(self, "mass", unit="kg")
        _max_mass(self, f"lumped mass {self.name!r}")
        _nonneg(self, "pitch_inertia", "length", "roll_inertia")
        object.__setattr__(self, "x", in_range("x", self.x, -1e6, 1e6, "m"))
        object.__setattr__(self, "z", in_range("z", self.z, -10, 10, "m"))
        object.__setattr__(self, "y", in_range("y", self.y, -2.0, 2.0, "m"))
        spread = self.mass * self.length**2 / 12.0
        if self.pitch_inertia < spread * (1 - 1e-9):
            raise InputError(
                f"pitch_inertia of {self.name!r} must be >= mass*length^2/12 = {spread:g} kg m^2 "
                f"(its spread mass), got {self.pitch_inertia:g}"
            )



@dataclass(frozen=True)
class BodyParams:
    """The cargo body with its load: one rigid body on subframe mounts to the frame (3-D and
    pitch-plane models).

    The body (box, tank or tipper) and its cargo move as one rigid body with their own mass,
    centre of mass and full inertia.  It stands on mount pairs (left and right) on the rails' top
    face at the body builders' bracket stations, front to rear: compliant mounts behind the cab
    (rubber blocks, Belleville washers or coil springs on brackets) that let the frame bend and
    twist under the body, their stiffness rising toward the rear, and stiff shear plates near the
    rear suspension.  Fore-aft the body is carried at the rearmost pair (a shear plate; the
    flexible mounts let it slide: Scania, "a flexible attachment allows a certain movement
    longitudinally and/or upwards").  Sources and rates: ``truckride/params/realistic.toml``,
    ``assets/truck_mjcf/README.md``.

    Attributes
    ----------
    kind : {"box", "tank", "tipper"}
        What body it is (:data:`BODY_KINDS`).
    mass : float
        Body and cargo [kg] (a subframe that bends with the frame is a :class:`LumpedMass`).
    x : float
        Station of its centre of mass [m] (rearward from the frame front).
    z : float
        Height of its centre of mass above the frame's neutral axis [m]; not below the frame's top
        face (``FrameParams.rail_height / 2``, checked by :class:`VehicleParams`).
    pitch_inertia, roll_inertia : float
        Principal inertias about its centre of mass, about y and x [kg·m²] (> 0).
    mount_x : tuple of float
        Stations of the mount pairs [m], strictly increasing, at least two; the last is the
        pivot that carries the body fore-aft.
    mount_k : tuple of float
        Vertical rate of each pair, both sides together [N/m] (> 0).
    mount_c : tuple of float
        Damping of each pair [N·s/m] (>= 0); empty: no damping.
    mount_track : float
        Lateral distance between the left and right mounts [m] (on the rails: their spacing).
    yaw_inertia : float or None
        About z [kg·m²]; ``None``: :attr:`principal_yaw_inertia` (yaw is not a degree of freedom
        of the truck; only a physical inertia is needed).
    length, width, height : float
        Outer size of the body [m] (the picture only; the inertias are parameters).
    """

    kind: str
    mass: float
    x: float
    z: float
    pitch_inertia: float
    roll_inertia: float
    mount_x: tuple[float, ...]
    mount_k: tuple[float, ...]
    mount_c: tuple[float, ...] = ()
    mount_track: float = 0.86
    yaw_inertia: float | None = None
    length: float = 5.0
    width: float = 2.5
    height: float = 2.5

    def __post_init__(self):
        if self.kind not in BODY_KINDS:
            raise InputError(f"kind must be one of {', '.join(BODY_KINDS)}, got {self.kind!r}")
        _pos(self, "mass", unit="kg")
        _max_mass(self, "body mass")
        _pos(self, "pitch_inertia", "roll_inertia", unit="kg m^2")
        _pos(self, "length", "width", "height", unit="m")
        object.__setattr__(self, "mount_track", in_range("mount_track", self.mount_track, 0.1, 3.0, "m"))
        object.__setattr__(self, "z", in_range("z", self.z, 0.0, 10.0, "m", closed=False))
        object.__setattr__(self, "x", in_range("x", self.x, -1e6, 1e6, "m"))
        xs = tuple(float(v) for v in self.mount_x)
        n = len(xs)
        if n < 2:
            raise InputError(f"mount_x must list at least 2 mount stations [m], got {n}")
        for i, v in enumerate(xs):
            in_range(f"mount_x[{i}]", v, -1e6, 1e6, "m")
            if i and not v > xs[i - 1]:
                raise InputError(f"mount_x[{i}] must be > mount_x[{i - 1}] = {xs[i - 1]:g} m, got {v:g}")
        cs = tuple(float(v) for v in self.mount_c) or (0.0,) * n
        for name, vals in (("mount_k", tuple(float(v) for v in self.mount_k)), ("mount_c", cs)):
            if len(vals) != n:
                raise InputError(f"{name} must have one entry per mount station ({n}), got {len(vals)}")
        # a mount of zero or negative rate holds nothing (and a negative one is unstable)
        ks = tuple(positive(f"mount_k[{i}]", v, "N/m") for i, v in enumerate(self.mount_k))
        cs = tuple(non_negative(f"mount_c[{i}]", v, "N s/m") for i, v in enumerate(cs))
        object.__setattr__(self, "mount_x", xs)
        object.__setattr__(self, "mount_k", ks)
        object.__setattr__(self, "mount_c", cs)
        if self.yaw_inertia is not None:
            object.__setattr__(self, "yaw_inertia", positive("yaw_inertia", self.yaw_inertia, "kg m^2"))
        a, b, c = self.roll_inertia, self.pitch_inertia, self.principal_yaw_inertia
        if not (a + b >= c * (1 - 1e-9) and b + c >= a * (1 - 1e-9) and a + c >= b * (1 - 1e-9)):
            raise InputError(f"roll, pitch and yaw inertia {a:g}, {b:g}, {c:g} kg m^2 are not those of a body "
                             "(each must be <= the sum of the other two)")

    @property
    def principal_yaw_inertia(self) -> float:
        """The yaw inertia used [kg·m²]: :attr:`yaw_inertia`, or ``max(I_x, I_y)`` plus a tenth of the
        smaller (a long box: I_z ≈ I_y; stays inside the triangle inequality)."""
        if self.yaw_inertia is not None:
            return self.yaw_inertia
        return max(self.pitch_inertia, self.roll_inertia) + 0.1 * min(self.pitch_inertia, self.roll_inertia)

    @property
    def pivot_x(self) -> float:
        """Station of the rearmost mount pair, which carries the body fore-aft [m]."""
        return self.mount_x[-1]

    def static_mount_loads(self, g: float | None = None) -> tuple[float, ...]:
        """Static load of each mount pair [N] with the frame rigid: the body on its mount springs.

        Vertical and moment balance of the rigid body on springs k_i at stations x_i (heave z and
        pitch θ about the centre of mass): Σ k_i (z + θ (x_i − x)) = W, Σ k_i (x_i − x)(z + θ (x_i − x)) = 0,
        W = m g; load_i = k_i (z + θ (x_i − x)).  Two pairs: the two-support statics
        W_rear = W (x − x_f)/(x_r − x_f) exactly, whatever the rates.  The flexible frame's
        redistribution (several pairs are statically indeterminate) is the equilibrium solve's.
        """
        g = GRAVITY if g is None else g
        W = self.mass * g
        k = [float(v) for v in self.mount_k]
        s = [xi - self.x for xi in self.mount_x]
        a11, a12, a22 = sum(k), sum(ki * si for ki, si in zip(k, s, strict=True)), \
            sum(ki * si * si for ki, si in zip(k, s, strict=True))
        det = a11 * a22 - a12 * a12
        z, th = W * a22 / det, -W * a12 / det
        return tuple(ki * (z + th * si) for ki, si in zip(k, s, strict=True))
