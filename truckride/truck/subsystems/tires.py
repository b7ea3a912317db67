"""Tire subsystem: per side a hub site and a road-follower tire actuator (no contact).

Template: site ``axle_<axle>_<side>_hub`` at the wheel centre, visual wheel ``wheel_<axle>_<side>``
and a ``<general>`` actuator ``tire_<axle>_<side>`` on the hub with the world reference site as
``refsite`` (its length is the hub height z_h): F = ctrl − k_t z_h − c_t ż_h, force range
[0, :data:`TIRE_FORCE_MAX`] (lower end 0: lift-off).  The runner writes ctrl from the road
(:mod:`truckride.truck.tires`, eq. 2).  Parameters (:class:`~truckride.params.TireParams`): rate
and damping per tire (twins: the pair's rates added), loaded radius.  The unloaded (free)
radius R_0 = loaded radius + static tire load / rate is what the road follower needs.  With
lateral freedom each side also has a lateral spring at its contact point
(:func:`add_tire_lateral`, ``tire_<axle>_<side>_fy``).
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride.params.statics import tire_free_radius

__all__ = ["TireBuild", "add_tire", "add_tire_fx", "add_tire_lateral", "add_tire_slip", "TIRE_FORCE_MAX", "PATCH_MASS",
           "LANE_TIME", "LOAD_RATIO_MAX", "ROLLING_FRAME_MASS"]

TIRE_FORCE_MAX = 1.0e7  #: [N] upper end of the tire actuators' force range (only 0 matters: lift-off)
#: [kg] mass of a rolling tire's contact patch body (numerical: small against the wheel, its own
#: poles far above ride; :func:`add_tire_lateral`)
PATCH_MASS = 0.1
#: cap on the lateral spring's load factor F_z / F_z0 (a tire at three times its static load)
LOAD_RATIO_MAX = 3.0
#: [s] time constant of the driver's lane keeping on the slipping contact patches (slow against
#: ride: a pole at 1/(2π·10 s) = 0.016 Hz; ESTIMATE, a driver corrects the path over seconds)
LANE_TIME = 10.0
#: [kg] mass of the rolling frame (:func:`add_tire_slip`): an inertial frame in effect; the slip
#: forces' reaction changes its speed by F t / m, 1e-6 m/s after 10 kN for 1000 s
ROLLING_FRAME_MASS = 1.0e10


@dataclass
class TireBuild:
    """One tire (or twin pair): corner name, hub site, actuator and unloaded radius R_0 [m]."""

    corner: str
    hub: str
    actuator: str
    free_radius: float


def _contact_site(spec, ab, side: str, sign: float) -> str:
    """Site ``axle_<axle>_<side>_contact`` a loaded radius under the hub (made once): where the
    longitudinal and lateral tire forces act."""
    a = ab.params
    site = f"axle_{a.name}_{side}_contact"
    if spec.site(site) is None:
        ab.body.add_site(name=site, pos=[0, sign * a.track_width / 2, -a.tire.radius], group=4)
    return site


def add_tire_lateral(spec, ab, side: str, sign: float, *, speed: float | None = None, x_world: float = 0.0) -> str:
    """The lateral tire force of side ``side`` of axle ``ab``: an actuator ``tire_<axle>_<side>_fy``
    on the contact site, the carcass spring (and its damping) of the side's tires together,
    k_y and c_y (``TireParams.lateral_stiffness``, ``lateral_damping`` × ``count_per_side``).

    *Standing tire* (no ``speed``, or no ``cornering_stiffness``): the spring holds the contact
    point to its lane line y_0 (its y as built; ``refsite`` the world reference site)::

        F_y = k_y (y_0 − y_c) − c_y ẏ_c                                           (1)

    *Rolling tire* (``speed`` V and ``TireParams.cornering_stiffness`` C_α): the spring acts
    between the contact point and a contact patch ``tire_patch_<axle>_<side>`` (a world body on
    a lateral slide ``tire_patch_<axle>_<side>_y``) that slips sideways against the damping
    C_α / V per tire — the first-order relaxation model (Pacejka, *Tire and Vehicle Dynamics*,
    ch. 7: a spring k_y in series with the slip damper, relaxation length σ = C_α / k_y; the
    lateral force lags the wheel's lateral motion with the time constant σ / V)::

        F_y = k_y (y_p − y_c) − c_y (ẏ_c − ẏ_p),   C_α/V ẏ_p = −F_y − k_lane y_p        (2)

    The lateral force needs the vertical load; every control period the engines set, from the last
    step's vertical tire force F_z and its static value F_z0 (r = F_z / F_z0 capped at
    :data:`LOAD_RATIO_MAX`; :func:`truckride.truck.kernels.lateral_update`)::

        rolling:  C_α/V → r C_α/V (at least h k_y)        standing:  F_y = r S          (3)

    The cornering stiffness follows the load (to first order), so at lift-off the rolling tire's
    patch follows its wheel within a step and lands under it; the standing tire's spring (a drive
    on tires without ``cornering_stiffness``) is scaled instead.  Either way a wheel in the air
    carries no lateral force.

    The patch's tiny mass (:data:`PATCH_MASS`) gives it poles at −C_α/(V m) (thousands of 1/s,
    MuJoCo's Euler takes joint damping implicitly) and −k_y V / C_α (the relaxation, V/σ; Euler
    takes the carcass spring explicitly: at 1 ms the seat's lateral a_w is +0.55 % against a
    0.25 ms step, +0.19 % at 0.5 ms — standing tires +0.06 %); the
    weak lane spring k_lane = C_α / (V :data:`LANE_TIME`) is the driver holding the lane
    (without it the truck's lateral position and heading would be neutral, the static problem
    singular).  Neglected: the slip from the wheel's own heading (V ψ, a yaw of 1e-3 rad in ride)
    and the friction limit μ F_z (a lift-off is a range warning, :mod:`truckride.range_checks`).
    The force acts at the contact point, so it also rolls the axle about its roll centre.  Returns
    the actuator's name.
    """
    import mujoco

    a = ab.params
    cn = f"{a.name}_{side}"
    site = _contact_site(spec, ab, side, sign)
    n = a.tire.count_per_side
    ky = a.tire.lateral_stiffness_per_side
    cy = a.tire.lateral_damping * n
    y0 = sign * a.track_width / 2
    rolling = speed is not None and a.tire.cornering_stiffness is not None
    if rolling:
        c_slip = a.tire.cornering_stiffness * n / float(speed)
        patch = spec.worldbody.add_body(name=f"tire_patch_{cn}", pos=[float(x_world), y0, 0.0],
                                        mass=PATCH_MASS, inertia=[1e-3, 1e-3, 1e-3])
        pj = patch.add_joint(name=f"tire_patch_{cn}_y", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 1, 0])
        pj.damping = [c_slip, 0.0, 0.0]
        pj.stiffness = [c_slip / LANE_TIME, 0.0, 0.0]
        patch.add_site(name=f"tire_patch_{cn}", pos=[0, 0, 0], group=4)
        ref, bias0 = f"tire_patch_{cn}", 0.0
    else:
        ref, bias0 = "world_ref", ky * y0
    act = spec.add_actuator(name=f"tire_{cn}_fy", target=site, refsite=ref, trntype=mujoco.mjtTrn.mjTRN_SITE)
    act.gear = [0, 1, 0, 0, 0, 0]
    # F = S (1 − u), S the spring of eq. (1)/(2) as the bias and −S as the gain: ctrl u = 0 (the
    # reset value: statics, modes, every rolling tire) is the full spring; the engines write u of a
    # standing tire from its vertical load every period (eq. 3), u = 1 at lift-off
    act.gaintype = mujoco.mjtGain.mjGAIN_AFFINE
    act.gainprm = [-bias0, ky, cy] + [0.0] * 7
    act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
    act.biasprm = [bias0, -ky, -cy] + [0.0] * 7
    act.ctrllimited = True
    act.ctrlrange = [1.0 - LOAD_RATIO_MAX, 1.0]
    return f"tire_{cn}_fy"


def add_tire_fx(spec, ab, side: str, sign: float) -> str:
    """The road's longitudinal force on side ``side`` of axle ``ab``: a motor ``tire_<axle>_<side>_fx``
    along the axle's x at the hub site (ctrl = F_x [N]; :class:`~truckride.truck.options.BuildOptions`
    ``tire_fx``), F_x = −F_z0 β, the fore-aft part of the normal force on the effective road slope β.

    It acts at the hub on every axle: the normal force of a round tire on the effective road plane
    passes through the wheel centre (Schmeitz 2004, ch. 4: the effective plane's normal through the
    wheel centre), so it has no moment about the spin axis and winds no axle up.  The tangential
    (slip) force that does is :func:`add_tire_slip`'s.  Returns the actuator's name."""
    import mujoco

    a = ab.params
    cn = f"{a.name}_{side}"
    act = spec.add_actuator(name=f"tire_{cn}_fx", target=f"axle_{a.name}_{side}_hub", trntype=mujoco.mjtTrn.mjTRN_SITE)
    act.gear = [1, 0, 0, 0, 0, 0]
    act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
    act.gainprm = [1.0] + [0.0] * 9
    act.biastype = mujoco.mjtBias.mjBIAS_NONE
    act.ctrllimited = False
    return f"tire_{cn}_fx"


def _rolling_frame(spec):
    """The world body ``rolling_frame`` on slide ``rolling_frame_x`` (made once): an inertial frame
    that travels with the set speed V (the engines start it at V; nothing but the contact patches'
    reactions acts on it, against :data:`ROLLING_FRAME_MASS`), the road's reference for the
    longitudinal slip of :func:`add_tire_slip`."""
    import mujoco

    body = spec.body("rolling_frame")
    if body is None:
        body = spec.worldbody.add_body(name="rolling_frame", pos=[0.0, 0.0, 0.0], mass=ROLLING_FRAME_MASS,
                                       inertia=[ROLLING_FRAME_MASS] * 3)
        body.add_joint(name="rolling_frame_x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    return body


def add_tire_slip(spec, ab, side: str, sign: float, *, speed: float, x_world: float = 0.0) -> str | None:
    """The longitudinal slip force of side ``side``'s tires on a driven axle ``ab``
    (``AxleParams.driven`` and ``TireParams.longitudinal_slip_stiffness``; else None and nothing
    is added): an actuator ``tire_<axle>_<side>_fxs`` between the contact site
    ``axle_<axle>_<side>_contact`` (a loaded radius under the hub, on the axle housing) and a
    contact patch ``tire_slip_<axle>_<side>``, a child of :func:`_rolling_frame` on a slide
    ``tire_slip_<axle>_<side>_x`` that slips against the damping C_κ / V.

    The relaxation model of the longitudinal slip (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed.,
    §7.2, the single-contact-point transient model: carcass spring k_x in series with the slip,
    relaxation length σ_κ = C_κ / k_x), per side (twins: rates added)::

        F_x = k_x (x_p − x_c) − c_x (ẋ_c − ẋ_p),     C_κ/V · u̇_p = F_x          (1)

    with u_p the patch's slide, its velocity relative to the frame rolling at V.  Why that is the
    slip: the wheel is locked to the housing (a driven axle, driveline taken as locked), so its
    bottom point moves at ẋ_hub − (Ω_0 + θ̇) R = ẋ_c − V (Ω_0 R = V, θ the housing's wind-up,
    ẋ_c the contact site's velocity); the tread at the patch slides over the road at that plus
    the carcass's deflection rate, which is u̇_p.  A free-rolling wheel spins freely and carries
    no tangential force (no wheel spin inertia is modelled).

    Like the lateral patch (:func:`add_tire_lateral`), the slip damping and the carcass spring
    follow the vertical load every control period (eq. 3 there) and the carcass deflection is held
    to the friction limit μ F_z / k_x.  The patch's joint damping is implicit in MuJoCo's Euler;
    its tiny mass (:data:`PATCH_MASS`) puts its own pole far above ride.  What it changes: the
    axle wind-up, which the longitudinal slip damps (24 Hz on the realistic rear axle, ζ = 0 with
    the open-loop force at the contact point).  Neglected: the effective rolling radius's
    variation with load (a slip input on a locked driveline) and the driveline's compliance.
    Returns the actuator's name.
    """
    import mujoco

    a = ab.params
    t = a.tire
    if not a.driven or t.longitudinal_slip_stiffness is None:
        return None
    cn = f"{a.name}_{side}"
    site = _contact_site(spec, ab, side, sign)
    n = t.count_per_side
    kx = t.longitudinal_stiffness * n
    cx = t.longitudinal_damping * n
    frame = _rolling_frame(spec)
    patch = frame.add_body(name=f"tire_slip_{cn}", pos=[float(x_world), sign * a.track_width / 2, 0.0],
                           mass=PATCH_MASS, inertia=[1e-3, 1e-3, 1e-3])
    pj = patch.add_joint(name=f"tire_slip_{cn}_x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    pj.damping = [t.longitudinal_slip_stiffness * n / float(speed), 0.0, 0.0]
    patch.add_site(name=f"tire_slip_{cn}", pos=[0, 0, 0], group=4)
    act = spec.add_actuator(name=f"tire_{cn}_fxs", target=site, refsite=f"tire_slip_{cn}",
                            trntype=mujoco.mjtTrn.mjTRN_SITE)
    act.gear = [1, 0, 0, 0, 0, 0]
    # F = S (1 − u) as the lateral spring: u = 1 − F_z / F_z0 written every period
    act.gaintype = mujoco.mjtGain.mjGAIN_AFFINE
    act.gainprm = [0.0, kx, cx] + [0.0] * 7
    act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
    act.biasprm = [0.0, -kx, -cx] + [0.0] * 7
    act.ctrllimited = True
    act.ctrlrange = [1.0 - LOAD_RATIO_MAX, 1.0]
    return f"tire_{cn}_fxs"


def add_tire(spec, ab, side: str, sign: float) -> TireBuild:
    """Add the tire of side ``side`` (``sign`` ±1) of axle ``ab``
    (:class:`~truckride.truck.subsystems.axles.AxleBuild`).

    The static tire load is half the axle's spring load plus half its unsprung weight.
    """
    import mujoco

    a = ab.params
    tire = a.tire
    cn = f"{a.name}_{side}"
    tw = a.track_width / 2
    kt = tire.stiffness * tire.count_per_side
    ct = tire.damping * tire.count_per_side
    hub = f"axle_{a.name}_{side}_hub"
    ab.body.add_site(name=hub, pos=[0, sign * tw, 0], group=4)
    ab.body.add_geom(default=spec.find_default("tire"), name=f"wheel_{cn}", pos=[0, sign * tw, 0],
                     size=[tire.radius, 0.16 * tire.count_per_side])
    act = spec.add_actuator(default=spec.find_default("tire"), name=f"tire_{cn}", target=hub, refsite="world_ref",
                            trntype=mujoco.mjtTrn.mjTRN_SITE)
    act.gear = [0, 0, 1, 0, 0, 0]
    act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
    act.gainprm = [1.0] + [0.0] * 9
    act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
    act.biasprm = [0.0, -kt, -ct] + [0.0] * 7
    act.forcelimited = True
    act.forcerange = [0.0, TIRE_FORCE_MAX]
    return TireBuild(corner=cn, hub=hub, actuator=f"tire_{cn}", free_radius=tire_free_radius(a, ab.spring_load))
