"""Typed, validated parameters of a rigid truck and of a quarter car.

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

import math
from dataclasses import dataclass, field

from truckride._validate import choice, in_range, non_negative, positive
from truckride.errors import InputError

__all__ = [
    "FrameParams",
    "LumpedMass",
    "BodyParams",
    "BODY_KINDS",
    "SuspensionParams",
    "TireParams",
    "AxleParams",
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

GRAVITY = 9.81  #: standard gravity used for static loads [m/s²]

#: [kg] the heaviest single mass of a parameter set (frame, lumped mass, cargo body): 200 t, beyond
#: any road truck's gross weight (EU 40-44 t, the heaviest road trains ~150 t); more is refused before
#: the model is built (MuJoCo's equilibrium and the linearised truck break down, issue 24 item 20)
MAX_ITEM_MASS = 2.0e5
#: [m] the tire radii that can be built: below 0.15 m no rim and axle fit inside the tire, above 2 m
#: is a mining-truck tire; :func:`vehicle_warnings` warns outside the road truck's range
TIRE_RADIUS_RANGE = (0.15, 2.0)
#: [m] static loaded radii of road-truck tires (17.5 in to 24.5 in rims); outside it a warning
_TIRE_RADIUS_TYPICAL = (0.35, 0.65)
#: [kg] above this gross mass a warning: beyond the heaviest road trucks of one unit (EU 44 t, EMS 60 t)
_GROSS_MASS_TYPICAL = 60000.0

#: [m] default suspension travel from the static (laden) position to the bump stop and to the
#: rebound limit, each leaf-spring axle: ~3 in, the deflection range over which the leaf springs
#: of Fancher et al. (1986, UMTRI DOT HS 807 125) were measured about their static load.
#: UNVERIFIED: quoted from memory of that factbook, not checked against its tables; a truck's own
#: drawings (axle-to-frame clearance at the jounce bumper, rebound strap length) replace it.
DEFAULT_BUMP_CLEARANCE = 0.075
DEFAULT_REBOUND_CLEARANCE = 0.075

#: Cargo body kinds (:attr:`BodyParams.kind`): a van box, a tank, a tipper (dump) body.  The kind
#: names the body for the reader and the picture; its numbers are the parameters'.
BODY_KINDS = ("box", "tank", "tipper")

#: Cab suspension layouts (:attr:`CabParams.kind`): four vertical mounts (the first model), a tilt
#: cab on front pivot bushings with rear springs/dampers, or four spring/damper units with a front
#: anti-roll bar (:mod:`truckride.truck.subsystems.cab`).
CAB_KINDS = ("four_mount", "pivot", "four_point_arb")

#: Roads a tire can follow (:attr:`TireParams.envelope`): the point under the hub, Schmeitz's
#: tandem elliptical cam, the radial-spring tire (:mod:`truckride.terrain.envelope`).
TIRE_ENVELOPES = ("point", "cam", "radial")

#: Driver parameter sets known to :mod:`truckride.driver` (``PatilDriver.<name>()``).
DRIVER_MODELS = ("thesis", "patil1977")


def _pos(obj, *names, unit=""):
    for n in names:
        object.__setattr__(obj, n, positive(n, getattr(obj, n), unit))


def _max_mass(obj, what: str) -> None:
    if obj.mass > MAX_ITEM_MASS:
        raise InputError(f"{what} = {obj.mass:g} kg is beyond any truck; allowed: up to {MAX_ITEM_MASS:g} kg")


def _nonneg(obj, *names, unit=""):
    for n in names:
        object.__setattr__(obj, n, non_negative(n, getattr(obj, n), unit))


@dataclass(frozen=True)
class FrameParams:
    """The ladder frame as a uniform free-free beam (thesis §2.2, Table 2.1).

    Attributes
    ----------
    length : float
        Frame length [m].
    mass : float
        Bare frame mass, uniformly distributed [kg].
    EI : float
        Vertical bending rigidity of the frame (both rails) [N·m²].
    GJ : float
        Torsional rigidity of the frame [N·m²] (3-D model only).
    structural_damping : float
        Kelvin–Voigt internal damping coefficient μ_I [Pa·s] (thesis eq. 2.29): stress
        σ = E ε + μ_I ε̇, which gives the stiffness-proportional modal damping
        ζ_i = μ_I ω_i / (2 E). 0 = undamped.
    youngs_modulus : float
        E of the rail material [Pa] (steel 210 GPa); with EI it gives the second moment I.
    pitch_inertia : float or None
        Pitch inertia of the bare frame about its centre [kg·m²]. ``None`` (default) means the
        uniform-beam value m L²/12. The thesis prints 24 000 kg·m², which is *not* m L²/12 of its
        own beam (36 250 kg·m²); the thesis set keeps it to reproduce its figures.
    rail_height, rail_flange_width, rail_web_thickness, rail_flange_thickness : float
        C-section of one side rail [m] (3-D model, rotary inertia of the Rayleigh beam).
    rail_spacing : float
        Lateral distance between the two rails' webs [m].
    roll_inertia_per_length : float or None
        Roll (polar) mass moment of inertia of the frame per length [kg·m²/m] (3-D model).
        ``None`` (default): all frame mass in the two rails, ρA((s/2)² + h²/12)
        (:attr:`rail_roll_inertia_per_length`); give a value where cross members, brackets or a
        subframe put mass elsewhere.
    height_above_axles : float
        Ride height: height of the frame's neutral axis above the axle centres at static
        equilibrium [m] (3-D model: hanger geometry; sets the roll lever arms and where the axle
        and leaves are drawn; not in the pitch-plane model).
    """

    length: float
    mass: float
    EI: float
    GJ: float
    structural_damping: float = 0.0
    youngs_modulus: float = 210e9
    pitch_inertia: float | None = None
    rail_height: float = 0.27
    rail_flange_width: float = 0.08
    rail_web_thickness: float = 0.007
    rail_flange_thickness: float = 0.007
    rail_spacing: float = 0.86
    roll_inertia_per_length: float | None = None
    height_above_axles: float = 0.35

    def __post_init__(self):
        _pos(self, "length", "mass", "EI", "GJ", "youngs_modulus", "rail_height", "rail_flange_width",
             "rail_web_thickness", "rail_flange_thickness", "rail_spacing")
        _nonneg(self, "structural_damping")
        _max_mass(self, "frame mass")
        object.__setattr__(self, "height_above_axles", in_range("height_above_axles", self.height_above_axles,
                                                                0.05, 2.0, "m"))
        if self.roll_inertia_per_length is not None:
            object.__setattr__(self, "roll_inertia_per_length",
                               positive("roll_inertia_per_length", self.roll_inertia_per_length, "kg m^2/m"))
        if self.pitch_inertia is not None:
            object.__setattr__(self, "pitch_inertia", positive("pitch_inertia", self.pitch_inertia, "kg m^2"))
        if 2 * self.rail_flange_thickness >= self.rail_height:
            raise InputError(
                f"rail_flange_thickness must be < rail_height/2 = {self.rail_height / 2:g} m, "
                f"got {self.rail_flange_thickness:g}"
            )
        if self.rail_web_thickness >= self.rail_flange_width:
            raise InputError(
                f"rail_web_thickness must be < rail_flange_width = {self.rail_flange_width:g} m, "
                f"got {self.rail_web_thickness:g}"
            )

    @property
    def second_moment(self) -> float:
        """Area second moment of the frame I = EI / E [m⁴]."""
        return self.EI / self.youngs_modulus

    @property
    def mass_per_length(self) -> float:
        """ρA [kg/m]."""
        return self.mass / self.length

    @property
    def rail_area(self) -> float:
        """Cross-section area of one C rail [m²]."""
        h, b, tw, tf = self.rail_height, self.rail_flange_width, self.rail_web_thickness, self.rail_flange_thickness
        return h * tw + 2 * (b - tw) * tf

    @property
    def rail_second_moment(self) -> float:
        """Second moment of one C rail about its horizontal axis [m⁴] (b h³ − (b − t_w)(h − 2t_f)³)/12."""
        h, b, tw, tf = self.rail_height, self.rail_flange_width, self.rail_web_thickness, self.rail_flange_thickness
        return (b * h**3 - (b - tw) * (h - 2 * tf) ** 3) / 12.0

    @property
    def radius_of_gyration(self) -> float:
        """r = sqrt(I/A) of the rail section [m]: the rotary-inertia length of the Rayleigh beam."""
        return math.sqrt(self.rail_second_moment / self.rail_area)

    @property
    def rail_roll_inertia_per_length(self) -> float:
        """ρA((s/2)² + h²/12) [kg·m²/m]: all frame mass in two rails of height h at ±s/2 (the rails'
        own flange width adds < 1 % and is neglected)."""
        return self.mass_per_length * ((self.rail_spacing / 2) ** 2 + self.rail_height**2 / 12.0)

    @property
    def frame_roll_inertia_per_length(self) -> float:
        """The roll inertia per length used: :attr:`roll_inertia_per_length` or the rails' [kg·m²/m]."""
        if self.roll_inertia_per_length is None:
            return self.rail_roll_inertia_per_length
        return self.roll_inertia_per_length

    @property
    def uniform_pitch_inertia(self) -> float:
        """m L² / 12 of the bare uniform frame [kg·m²]."""
        return self.mass * self.length**2 / 12.0

    @property
    def frame_pitch_inertia(self) -> float:
        """The pitch inertia used: :attr:`pitch_inertia` or the uniform value [kg·m²]."""
        return self.uniform_pitch_inertia if self.pitch_inertia is None else self.pitch_inertia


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
    pitch-plane models; issue 11, item 1).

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


@dataclass(frozen=True)
class SuspensionParams:
    """Leaf-spring suspension of one axle (both sides together).

    Attributes
    ----------
    spring_rate : float
        Vertical rate at the axle [N/m].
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
        leaf load (:mod:`truckride.truck.leaf_friction`; the compiled engine and the Python loop).
    friction_beta : float
        Fancher's length β [m]: a reversal approaches the opposite envelope as exp(−|Δδ|/β)
        (pre-sliding slope 2 F_c/β); only with ``friction_model = "fancher"``.
    """

    spring_rate: float
    damping: float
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


@dataclass(frozen=True)
class DriverParams:
    """Which 7-DOF Patil driver sits on the seat.

    Attributes
    ----------
    model : str
        Name of a :class:`truckride.driver.PatilDriver` set: ``thesis`` (Table 3.3 as printed,
        corrected where garbled by the driver module) or ``patil1977`` (meant to be the original paper's values; until they are
        checked against Patil et al. 1977/1978 it returns the thesis reading, marked UNVERIFIED).
    """

    model: str = "patil1977"

    def __post_init__(self):
        if self.model not in DRIVER_MODELS:
            raise InputError(f"unknown driver model {self.model!r}; allowed: {', '.join(DRIVER_MODELS)}")

    def build(self):
        """The :class:`truckride.driver.PatilDriver` of this set."""
        from truckride.driver import PatilDriver

        return getattr(PatilDriver, self.model)()


@dataclass(frozen=True)
class VehicleParams:
    """A two- (or more-) axle rigid truck.

    Attributes
    ----------
    name : str
        Short name of the set (``thesis``, ``realistic`` or the file stem).
    description : str
        One line saying what truck this is.
    frame : FrameParams
    axles : tuple of AxleParams
        Front to rear (strictly increasing ``x``), at least two.
    lumped : tuple of LumpedMass
        Bodies carried rigidly by the frame (engine, payload, tanks ...).
    seat : SeatParams
    driver : DriverParams
    cab : CabParams or None
        ``None``: the seat stands on the frame (thesis Fig. 3.3).
    body : BodyParams or None
        The cargo body on subframe mounts (one rigid body); ``None`` (the thesis set): the payload,
        if any, is a :class:`LumpedMass` welded to the frame.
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

    def __post_init__(self):
        object.__setattr__(self, "axles", tuple(self.axles))
        object.__setattr__(self, "lumped", tuple(self.lumped))
        L = self.frame.length
        if len(self.axles) < 2:
            raise InputError(f"a vehicle needs at least 2 axles, got {len(self.axles)}")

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
            on_frame(f"axles[{i}].x", a.x)
            if i and not a.x > self.axles[i - 1].x:
                raise InputError(
                    f"axles[{i}].x = {a.x:g} m must be behind axles[{i - 1}].x = {self.axles[i - 1].x:g} m"
                )
        lnames = [m.name for m in self.lumped]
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
        """First to last axle [m]."""
        return self.axles[-1].x - self.axles[0].x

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


@dataclass(frozen=True)
class QuarterCarParams:
    """Two-DOF quarter car (thesis Ch. 4, Table 4.2 after Blanchard 2003).

    Attributes
    ----------
    name : str
    sprung_mass, unsprung_mass : float
        M_s, M_u [kg].
    spring_rate : float
        k_s [N/m].
    tire_stiffness : float
        k_t [N/m].
    damping : float
        Passive damper coefficient c_s [N·s/m].
    tire_damping : float
        c_t [N·s/m] (0 in Table 4.2).
    c_min, c_max : float
        Range of the controllable damper [N·s/m].
    c_sky, c_gnd : float
        Skyhook and groundhook gains [N·s/m].
    """

    name: str
    sprung_mass: float
    unsprung_mass: float
    spring_rate: float
    tire_stiffness: float
    damping: float
    tire_damping: float = 0.0
    c_min: float = 0.0
    c_max: float = 0.0
    c_sky: float = 0.0
    c_gnd: float = 0.0
    description: str = ""

    def __post_init__(self):
        _pos(self, "sprung_mass", "unsprung_mass", unit="kg")
        _pos(self, "spring_rate", "tire_stiffness", unit="N/m")
        _nonneg(self, "damping", "tire_damping", "c_min", "c_max", "c_sky", "c_gnd", unit="N s/m")
        if self.c_max < self.c_min:
            raise InputError(f"c_max must be >= c_min = {self.c_min:g} N s/m, got {self.c_max:g}")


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
        + sum(a.unsprung_mass for a in params.axles if hasattr(a, "unsprung_mass"))
    if gross > _GROSS_MASS_TYPICAL:
        out.append(f"gross mass {gross:.4g} kg is above the heaviest single road vehicles ({_GROSS_MASS_TYPICAL:g} kg)")
    for m in params.lumped:
        if m.z > 3.0:
            out.append(f"lumped mass {m.name!r}: centre of mass {m.z:g} m above the frame (real loads: < 3 m)")
    if params.body is not None and params.body.z > 3.0:
        out.append(f"body: centre of mass {params.body.z:g} m above the frame (real loads: < 3 m)")
    return out
