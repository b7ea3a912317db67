"""Bogie subsystem: the load-sharing linkage of a tandem axle group.

Each axle of a group is built as usual (:func:`~truckride.truck.subsystems.axles.build_axle`, its
corner tendons ``leaf_<axle>_<side>`` with the damper, the inter-leaf friction, the plugin damper
and the stops); this module then adds what links the two axles, one template per kind
(:data:`BOGIE_BUILDERS`):

* **walking beam** (:func:`add_walking_beam`): a beam per side pivoted on the frame carries both
  axles at its ends; the group's spring sits at the pivot.  Per side a fixed tendon
  ``bogie_<a1>_<a2>_<side>`` = the pivot's height up relative to the frame there by the lever rule,

      t = (b δ₁ + a δ₂) / s,   a = s/2 + e,  b = s/2 − e                             (1)

  (δ_i the axle seat's rise relative to the frame at the pivot, s the spread, e the pivot's offset
  behind the middle), with the rate k₁ + k₂ of the two axles' leaves and their static preload; the
  members' own tendons lose their rate (their dampers and friction stay).  The beam's pitch
  (δ₁ − δ₂ at constant t) has no spring: the tires alone hold it, and the static loads are the
  lever rule's, F₁ = W b/s, F₂ = W a/s, whatever the rates (:func:`truckride.suspension.bogie.walking_beam_loads`).
* **equaliser** (:func:`add_equaliser`): a four-spring tandem: each axle on its own leaf, the two
  inner eyes on a rocker ``rocker_<a1>_<a2>_<side>`` pivoted on the frame at the middle of the
  group (hinge y, inertia :data:`ROCKER_INERTIA`, Coulomb friction moment
  ``BogieParams.rocker_friction_moment`` as MuJoCo's friction loss).  The leaves are symmetric
  about their axles (eye fraction ½), their inner eyes at the rocker's ends x_m ∓ r, so each
  leaf's length is s − 2r; the rocker's moment balance r₁ F₁ = r₂ F₂ shares the load
  (:func:`truckride.suspension.bogie.equaliser_loads`), and its friction lets the shares stand in a
  band (:func:`~truckride.suspension.bogie.equaliser_load_band`).
* **air** (:func:`add_air_tandem`): the bags of the two axles share one pressure: a coupling of
  the bags' gas (:mod:`truckride.truck.subsystems.air`), nothing to add to the linkage here.

The beam's and rocker's small-angle kinematics are written into fixed tendons (MuJoCo's Jacobians
are linear in them), as the leaves' eye-and-shackle lines are (:mod:`truckride.truck.subsystems.axles`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from truckride.errors import InputError
from truckride.flex_chassis.mjcf_frame import relative_vertical_coefs
from truckride.truck.subsystems.common import SIDES, add_body

__all__ = ["BOGIE_BUILDERS", "BogieBuild", "ROCKER_INERTIA", "ROCKER_MASS", "add_walking_beam", "add_equaliser",
           "add_air_tandem", "bogie_name", "equaliser_leaf_length"]

#: [kg·m²] pitch inertia of an equaliser rocker about its pivot: a ~15 kg forged rocker of
#: ~0.4 m between its eyes, m l²/12 ≈ 0.2, with its shackles ≈ 0.3 (ESTIMATE: no drawing read)
ROCKER_INERTIA = 0.3
#: [kg] the rocker's mass (ESTIMATE, as above)
ROCKER_MASS = 15.0


@dataclass
class BogieBuild:
    """What a bogie template made: its tendons (per side) and the static load per side on its spring
    (walking beam), its rocker hinges (equaliser)."""

    name: str
    kind: str
    tendons: dict = field(default_factory=dict)
    joints: dict = field(default_factory=dict)
    spring_load: float = 0.0


def bogie_name(bogie) -> str:
    """``<front axle>_<rear axle>``: the prefix of the bogie's bodies, joints and tendons."""
    return f"{bogie.axles[0]}_{bogie.axles[1]}"


def equaliser_leaf_length(bogie) -> float:
    """Eye-to-eye length of each leaf of an equaliser bogie [m]: s − 2 r (symmetric leaves whose
    inner eyes hang on the rocker's ends; the two arms must be equal for that)."""
    return bogie.spread - 2.0 * bogie.rocker_arm_front


def _seat_coefs(ab, ref: int, chain, sign: float) -> dict:
    """The axle seat's rise at side ``sign`` relative to frame segment ``ref`` [m per joint unit]."""
    a = ab.params
    out = {f"axle_{a.name}_z": 1.0, f"axle_{a.name}_roll": sign * ab.leaf_y}
    for jn, cf in relative_vertical_coefs(chain, ref, a.x, sign * ab.leaf_y).items():
        out[jn] = out.get(jn, 0.0) + cf
    return out


def _strip_rate(spec, corner: str) -> None:
    """The member's corner tendon keeps its damper and friction, the rate moves to the linkage."""
    t = spec.tendon(f"leaf_{corner}")
    t.stiffness = [0.0, 0.0, 0.0]


def add_walking_beam(spec, bogie, builds, fb, options) -> BogieBuild:
    """Add the walking beams of ``bogie`` (eq. 1): per side the pivot tendon with the group's rate.

    Parameters
    ----------
    spec : mujoco.MjSpec
    bogie : truckride.params.BogieParams
    builds : pair of AxleBuild
        The group's two axles, front first (their leaves already added).
    fb : truckride.truck.subsystems.frame.FrameBuild
        The unit's frame.
    options : truckride.truck.options.BuildOptions
    """
    b1, b2 = builds
    s, e = bogie.spread, bogie.pivot_offset
    wa, wb = (s / 2 - e) / s, (s / 2 + e) / s  # the lever rule: b/s on axle 1, a/s on axle 2
    x_pivot = b1.params.x + s / 2 + e
    chain = fb.chain
    ref = b1.segment
    k_side = b1.params.suspension.spring_rate_per_side + b2.params.suspension.spring_rate_per_side
    load = b1.spring_load + b2.spring_load
    rest = -0.5 * load / k_side
    name = bogie_name(bogie)
    out = BogieBuild(name=name, kind="walking_beam", spring_load=load)
    for side, sg in SIDES:
        for ab in builds:
            _strip_rate(spec, f"{ab.name}_{side}")
        coefs: dict[str, float] = {}
        for w, ab in ((wa, b1), (wb, b2)):
            for jn, cf in _seat_coefs(ab, ref, chain, sg).items():
                coefs[jn] = coefs.get(jn, 0.0) + w * cf
        for jn, cf in relative_vertical_coefs(chain, ref, x_pivot, sg * b1.leaf_y).items():
            coefs[jn] = coefs.get(jn, 0.0) - cf
        t = spec.add_tendon(default=spec.find_default("leaf"), name=f"bogie_{name}_{side}")
        t.stiffness = [k_side, 0.0, 0.0]
        t.damping = [0.0, 0.0, 0.0]
        t.springlength = [rest, rest]
        for jn, cf in coefs.items():
            if cf:
                t.wrap_joint(jn, cf)
        out.tendons[side] = t.name
        # picture: the beam from axle to axle at the axle centres, on the front axle's body
        b1.body.add_geom(default=spec.find_default("leaf"), name=f"bogie_{name}_{side}_beam",
                         pos=[-s / 2, sg * b1.leaf_y, 0.0], size=[s / 2, 0.04, 0.05])
    return out


def add_equaliser(spec, bogie, builds, fb, options) -> BogieBuild:
    """Add the rockers of a four-spring equaliser ``bogie``: per side a rocker hinge on the frame at
    the group's middle whose ends carry the two leaves' inner eyes (the leaves were built with their
    eyes at x ∓ ``equaliser_leaf_length``/2, the inner ones at the rocker's ends)."""
    import mujoco

    if abs(bogie.rocker_arm_front - bogie.rocker_arm_rear) > 1e-9 or abs(bogie.eye_fraction_front - 0.5) > 1e-9 \
            or abs(bogie.eye_fraction_rear - 0.5) > 1e-9:
        raise InputError("the built equaliser has symmetric leaves on an equal-armed rocker: rocker_arm_front = "
                         f"rocker_arm_rear (got {bogie.rocker_arm_front:g}, {bogie.rocker_arm_rear:g} m) and eye "
                         "fractions 0.5")
    b1, b2 = builds
    r = bogie.rocker_arm_front
    x_mid = b1.params.x + bogie.spread / 2
    chain = fb.chain
    name = bogie_name(bogie)
    out = BogieBuild(name=name, kind="equaliser")
    i, local = chain.local(x_mid)
    for side, sg in SIDES:
        y = sg * b1.leaf_y
        body = add_body(chain.bodies[i], f"rocker_{name}_{side}", [local[0], y, local[2]], ROCKER_MASS,
                        [ROCKER_INERTIA / 2, ROCKER_INERTIA, ROCKER_INERTIA / 2])
        jn = f"rocker_{name}_{side}"
        j = body.add_joint(name=jn, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0])
        j.frictionloss = bogie.rocker_friction_moment
        j.solref_friction = [2 * options.step, 1.0]
        body.add_geom(default=spec.find_default("leaf"), name=f"rocker_{name}_{side}_arm",
                      size=[r, 0.03, 0.04])
        out.joints[side] = jn
        # the inner eyes hang on the rocker's ends: the front leaf's rear eye at x_mid − r (ahead of the
        # pivot: up by −r φ for a rotation φ about +y), the rear leaf's front eye at x_mid + r (up by +r φ);
        # each leaf measures its seat against the mean of its eyes, so half of that enters its tendon
        for ab, lever in ((b1, -r), (b2, r)):
            t = spec.tendon(f"leaf_{ab.name}_{side}")
            t.wrap_joint(jn, -0.5 * lever)
    return out


def add_air_tandem(spec, bogie, builds, fb, options) -> BogieBuild:
    """An air tandem: the linkage is the bags' shared gas (:mod:`truckride.truck.subsystems.air`,
    which connects the two axles' bags per side); no bodies or tendons are added here."""
    return BogieBuild(name=bogie_name(bogie), kind="air")


#: one template per ``BogieParams.kind``: ``(spec, bogie, (front build, rear build), frame build,
#: options) -> BogieBuild``
BOGIE_BUILDERS = {"walking_beam": add_walking_beam, "equaliser": add_equaliser, "air": add_air_tandem}
