"""Axle subsystem: a rigid axle beam under the frame and, per side, its leaf spring and damper.

Template (topology): body ``axle_<name>`` under the frame segment holding the axle station, on
``axle_<name>_z`` (slide), ``axle_<name>_roll`` (hinge x, auxiliary roll rate; with lateral
freedom at the axle's roll centre, :func:`roll_centre_height`) and, with the SAE
leaf, ``axle_<name>_windup`` (hinge y); per side a fixed tendon ``leaf_<axle>_<side>`` = axle
seat up relative to the frame line between the leaf's eye and shackle (compression positive),
carrying the passive damper, the inter-leaf Coulomb friction (friction loss) and the plugin
damper ``damper_<axle>_<side>`` (a motor on the tendon); with ``leaf_model="sae3"`` the rate
moves to the two link-joint tendons ``leaf_<axle>_<side>_jointA|B``
(:mod:`truckride.truck.leaf_sae`).  Parameters (:class:`~truckride.params.AxleParams`,
:class:`~truckride.params.SuspensionParams`): station, unsprung mass, roll inertia, track, leaf
rate, damping, friction, length, anti-roll rate; the frame's rail spacing places the leaves.

Signs: ``leaf_front_L = axle_front_z + (s/2)·axle_front_roll − ½(Δz_eye + Δz_shackle)``, Δz the
frame points' displacement relative to the axle's segment through the hinges between them
(:func:`~truckride.flex_chassis.mjcf_frame.relative_vertical_coefs`), so the leaf loads the frame
at its eye and shackle, half each.  Preload: the spring length −½W/k per side carries the axle's
static spring load W (:func:`truckride.params.statics.static_axle_loads`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from truckride.errors import InputError
from truckride.flex_chassis.mjcf_frame import relative_vertical_coefs
from truckride.truck.leaf_sae import joint_rate, joint_tendon_coefs, sae3_geometry
from truckride.truck.subsystems.common import add_body

__all__ = ["AxleBuild", "LeafBuild", "build_axle", "add_leaf", "roll_centre_height", "AXLE_PITCH_RADIUS"]

#: [m] radius of gyration of the axle about y (pitch inertia m·r², only the SAE wind-up mode
#: feels it: 22.8 / 24.0 Hz on the realistic set, ``assets/truck_mjcf/README.md``)
AXLE_PITCH_RADIUS = 0.15


@dataclass
class AxleBuild:
    """What :func:`build_axle` made, for the leaves and tires of its two sides.

    Attributes
    ----------
    params : truckride.params.AxleParams
    body : mujoco.MjsBody
        ``axle_<name>``.
    segment : int
        Index of the frame segment the axle hangs under.
    spring_load : float
        Static load on the axle's springs W [N] (both sides).
    leaf_y : float
        Lateral offset of each leaf from the centre line [m] (half the rail spacing).
    sites : list of str
        Accelerometer sites added: ``axle_<name>_imu``, ``frame_<name>_imu``.
    """

    params: object
    body: object
    segment: int
    spring_load: float
    leaf_y: float
    sites: list = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.params.name


@dataclass
class LeafBuild:
    """One leaf: corner name, the vertical rate and rest length of its vertical tendon, and for
    ``sae3`` the link joints (``k_theta`` [N·m/rad], ``link`` l [m], ``rest`` (ψ_A, ψ_B) [rad];
    None for the ``tendon`` leaf).  The leaf force is k (δ − rest) for either model.  ``wraps``:
    the vertical tendon's joint coefficients (δ = Σ coef·q; the stops reuse them)."""

    corner: str
    rate: float
    rest: float
    joints: dict | None = None
    wraps: dict = field(default_factory=dict)


def roll_centre_height(axle, fb) -> float:
    """Height of axle ``axle``'s roll centre above the road [m].

    ``AxleParams.roll_centre_height`` where given; otherwise the leaf's eye and shackle height,
    on the frame's neutral axis over the axle (the axle centre, one loaded radius up, plus
    ``FrameParams.height_above_axles``): a leaf spring is stiff laterally and passes the side
    force to the frame through its eye and shackle, so the axle rolls relative to the frame about
    that line: the roll centre of semi-elliptic leaf springs lies "roughly at spring-eye level",
    lowering as the camber flattens under payload (text seen via ``search``; probably Heisler,
    *Advanced Vehicle Technology*, Fig. 10.28 — attribution unconfirmed; no measured heights of
    truck axles were found).
    """
    if axle.roll_centre_height is not None:
        return float(axle.roll_centre_height)
    return float(fb.z_frame)


def build_axle(spec, axle, fb, options, spring_load: float, *, lateral: bool = False) -> AxleBuild:
    """Add axle ``axle`` (an :class:`~truckride.params.AxleParams`) under the frame ``fb``.

    Parameters
    ----------
    spec : mujoco.MjSpec
    axle : truckride.params.AxleParams
    fb : truckride.truck.subsystems.frame.FrameBuild
    options : truckride.truck.options.BuildOptions
        ``leaf_model`` decides the wind-up dof.
    spring_load : float
        Static spring load of this axle [N].
    lateral : bool
        The truck has lateral freedom: the roll hinge stands at the axle's roll centre
        (:func:`roll_centre_height`); without it, at the axle centre (where it has no effect).

    Returns
    -------
    AxleBuild
    """
    import mujoco

    a = axle
    # a friction band at least the static load would hold the axle on its leaves by friction alone
    # (the spring never carries the truck: stuck at any deflection, the static state undefined)
    band = a.suspension.friction_force
    if not band < spring_load:
        raise InputError(f"axle {a.name!r}: suspension friction_force = {band:g} N must be below the axle's "
                         f"static spring load {spring_load:.6g} N (a leaf pack's band is a few % of it)")
    chain = fb.chain
    cls_axle = spec.find_default("axle")
    cls_imu = spec.find_default("imu")
    i, local = chain.local(a.x, z=-fb.ride)
    m_u = a.unsprung_mass
    iy = m_u * AXLE_PITCH_RADIUS**2
    ix = max(a.roll_inertia, 1e-3 * m_u)  # a physical inertia even where the set gives none
    ax = add_body(chain.bodies[i], f"axle_{a.name}", local, m_u, [ix, iy, ix + iy])
    J = mujoco.mjtJoint
    ax.add_joint(default=cls_axle, name=f"axle_{a.name}_z", type=J.mjJNT_SLIDE, axis=[0, 0, 1])
    jr = ax.add_joint(default=cls_axle, name=f"axle_{a.name}_roll", type=J.mjJNT_HINGE, axis=[1, 0, 0])
    if lateral:
        # the axle centre stands at z_frame − ride at build time (the frame drawn level)
        jr.pos = [0.0, 0.0, roll_centre_height(a, fb) - (fb.z_frame - fb.ride)]
    jr.stiffness = [a.suspension.anti_roll_rate, 0.0, 0.0]
    if options.leaf_model == "sae3":
        # SAE 3-link leaf: the axle seat winds up about y against the links' joint springs
        ax.add_joint(default=cls_axle, name=f"axle_{a.name}_windup", type=J.mjJNT_HINGE, axis=[0, 1, 0])
    tw = a.track_width / 2
    ax.add_geom(default=cls_axle, name=f"axle_{a.name}_beam", fromto=[0, tw, 0, 0, -tw, 0])
    ax.add_site(default=cls_imu, name=f"axle_{a.name}_imu", pos=[0, 0, 0])
    # frame sensor straight above the axle, on the frame
    j, floc = chain.local(a.x)
    chain.bodies[j].add_site(default=cls_imu, name=f"frame_{a.name}_imu", pos=floc)
    return AxleBuild(params=a, body=ax, segment=i, spring_load=float(spring_load),
                     leaf_y=fb.params.rail_spacing / 2, sites=[f"axle_{a.name}_imu", f"frame_{a.name}_imu"])


def add_leaf(spec, ab: AxleBuild, fb, options, side: str, sign: float) -> LeafBuild:
    """Add the leaf spring and damper of side ``side`` (``"L"``/``"R"``, ``sign`` ±1) of axle ``ab``.

    Raises
    ------
    InputError
        The leaf's eye or shackle (axle station ∓ leaf_length/2) lies off the frame.
    """
    import mujoco

    a = ab.params
    sus = a.suspension
    chain = fb.chain
    i = ab.segment
    ax = ab.body
    W = ab.spring_load
    s_half = ab.leaf_y
    ride = fb.ride
    cls_leaf = spec.find_default("leaf")
    cn = f"{a.name}_{side}"
    k_side = sus.spring_rate_per_side
    rest = -0.5 * W / k_side
    # leaf: visual pack on the frame side of the axle, fixed tendon in the axle joints
    ll = sus.leaf_length
    ax.add_geom(default=cls_leaf, name=f"leaf_{cn}", pos=[0, sign * s_half, ride / 2], size=[ll / 2, 0.04, 0.03])
    t = spec.add_tendon(default=cls_leaf, name=f"leaf_{cn}")
    t.stiffness = [k_side, 0.0, 0.0]
    t.damping = [sus.damping_per_side, 0.0, 0.0]
    # Coulomb: MuJoCo's friction loss; Fancher: a motor on the tendon driven by the engines
    # (truckride.leaf_friction), no constraint row
    t.frictionloss = 0.5 * sus.friction_force if sus.friction_model == "coulomb" else 0.0
    # inter-leaf Coulomb friction as MuJoCo's (implicit, regularised) friction loss; the
    # regularisation time constant at its floor 2h makes the loop sharp: identified rate,
    # damping and friction within 2 % (tests/truck/test_truck_leaf.py); MuJoCo's default 0.02 s
    # smears it into ~35 % friction plus extra viscous damping
    t.solref_friction = [2 * options.step, 1.0]
    t.springlength = [rest, rest]
    # leaf = axle seat up relative to the frame line between eye and shackle: the spring loads
    # the frame at the eye and the shackle (half each), not at the axle station
    seat = {f"axle_{a.name}_z": 1.0, f"axle_{a.name}_roll": sign * s_half}
    wraps = dict(seat)
    lo, hi = float(fb.edges[0]), float(fb.edges[-1])  # the unit's frame ends on the vehicle's station axis
    for st in (a.x - ll / 2, a.x + ll / 2):
        if not lo - 1e-9 <= st <= hi + 1e-9:
            raise InputError(f"leaf spring of axle {a.name!r} reaches x = {st:g} m, off the frame [{lo:g}, {hi:g}] m")
        for jn, cf in relative_vertical_coefs(chain, i, st, sign * s_half).items():
            wraps[jn] = wraps.get(jn, 0.0) - 0.5 * cf
    for jn, cf in wraps.items():
        t.wrap_joint(jn, cf)
    joints = None
    if options.leaf_model == "sae3":
        # the rate moves from the vertical tendon to the two link joints, eqs. (1)-(3) of
        # truckride.truck.leaf_sae; the vertical tendon keeps friction and damper
        t.stiffness = [0.0, 0.0, 0.0]
        g3 = sae3_geometry(ll)
        eye = relative_vertical_coefs(chain, i, a.x - ll / 2, sign * s_half)
        shackle = relative_vertical_coefs(chain, i, a.x + ll / 2, sign * s_half)
        psi_a, psi_b = joint_tendon_coefs(g3, seat, f"axle_{a.name}_windup", eye, shackle)
        k_th = joint_rate(k_side, g3)
        joints = {"k_theta": k_th, "link": g3.link, "rest": (rest / g3.link, -rest / g3.link)}
        for tag, coefs, r in (("A", psi_a, rest / g3.link), ("B", psi_b, -rest / g3.link)):
            tj = spec.add_tendon(default=cls_leaf, name=f"leaf_{cn}_joint{tag}")
            tj.stiffness = [k_th, 0.0, 0.0]
            tj.springlength = [r, r]
            for jn, cf in coefs.items():
                tj.wrap_joint(jn, cf)
        # picture: the two half-leaf links and the seat, straight at design height
        zl = ride / 2
        for tag, x0, x1 in (("front_link", g3.joint_offset, g3.half_length),
                            ("rear_link", -g3.joint_offset, -g3.half_length)):
            ax.add_geom(default=cls_leaf, name=f"leaf_{cn}_{tag}", type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                        fromto=[x0, sign * s_half, zl, x1, sign * s_half, zl], size=[0.025, 0, 0])
    dm = spec.add_actuator(default=spec.find_default("damper"), name=f"damper_{cn}", target=f"leaf_{cn}",
                           trntype=mujoco.mjtTrn.mjTRN_TENDON)
    dm.set_to_motor()
    if sus.friction_model == "fancher":
        fm = spec.add_actuator(default=spec.find_default("damper"), name=f"leaf_{cn}_fric", target=f"leaf_{cn}",
                               trntype=mujoco.mjtTrn.mjTRN_TENDON)
        fm.set_to_motor()
    return LeafBuild(corner=cn, rate=k_side, rest=rest, joints=joints, wraps=wraps)
