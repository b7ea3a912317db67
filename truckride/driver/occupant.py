"""A seated multibody occupant: segments, joints and compliant supports, described once.

The occupant is a tree of rigid segments rooted on the seat cushion, written here as plain data
(:class:`Occupant`: bodies, joints, spring–damper elements, sensor sites) so that two independent
realisations are built from one description: the MuJoCo bodies of the truck and of the shaker rig
(:mod:`truckride.truck.subsystems.occupant`) and the analytic linear twin
(:mod:`truckride.driver.occupant_twin`, a Lagrangian linearisation written without MuJoCo).

Segments (de Leva 1996 segment parameters, :mod:`truckride.driver.anthropometry`, scaled to the
body mass and stature): ``pelvis`` (lower trunk), ``trunk`` (middle and upper trunk, less the
abdominal viscera), ``viscera`` (a share of the middle trunk on an axial spring), ``head`` (head
and neck), ``arms`` (both upper arms), ``forearms`` (both forearms and hands), ``thighs`` and
``legs`` (both shanks and feet). Paired limbs are one body on the mid-plane: the occupant is
symmetric, and its lateral motion is carried by the pelvis, lumbar and neck roll joints.

Joints (all zero in the seated posture; body frames are world-aligned there):

* pelvis on the cushion: slides x, y, z and hinges about y (pitch) and x (roll) at the ischial
  contact point — the compliance of buttock tissue and cushion shear;
* lumbar joint (between lower and middle trunk): pitch, roll and an axial slide along the trunk
  line (spinal and abdominal compression);
* viscera: an axial slide in the trunk; neck (at the cervicale): pitch and roll;
* hip, knee, shoulder and elbow: pitch.

Supports are linear spring–dampers (:class:`Element`): a joint's own spring, or a point of a
segment against the seat pan (thighs), the floor (ankles, fore-aft and vertical), the backrest
(normal to the trunk line) or the steering wheel (hands, fore-aft and vertical), or between two
segments (hands resting on the thighs). Each is linear in the joint coordinates about the posture
(a contact that never separates: lift-off of a shock is not modelled). Every element is
preloaded with the linear static solution under gravity, so that the posture is the static
equilibrium and the weight is shared between seat, floor, backrest and wheel as the linear
statics share it (:func:`static_support_loads`).

Postures (:data:`POSTURES`): ``lap`` (no backrest contact, hands in the lap: the ISO 5982
condition), ``backrest-lap``, ``wheel`` and ``backrest-wheel`` (the truck driver).

Rates are given for the reference body the fit used (:data:`REFERENCE_MASS`,
:data:`REFERENCE_STATURE`) and scaled with the body: translational rates k, c ∝ m (natural
frequencies and damping ratios kept), rotational rates ∝ m·h² (segment inertia ∝ m·h²).
The scaling is a similarity assumption of this model, not a published law.

References
----------
.. [1] P. de Leva, "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
   J. Biomech. 29(9) (1996) 1223–1230.
.. [2] ISO 5982:2001, seated subjects, feet supported, hands in lap, no backrest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from truckride import _validate as v
from truckride.errors import InputError
from truckride.units import GRAVITY

__all__ = ["POSTURES", "ELEMENTS", "REFERENCE_MASS", "REFERENCE_STATURE", "REFERENCE_RATES", "Joint", "Body",
           "Element", "Occupant", "OccupantParams", "build_occupant", "static_support_loads"]

#: posture name -> (backrest contact, hands) ; trunk incline [deg from vertical, backwards]
POSTURES = {
    "lap": (False, "lap", 0.0),
    "backrest-lap": (True, "lap", 10.0),
    "wheel": (False, "wheel", 0.0),
    "backrest-wheel": (True, "wheel", 10.0),
}

#: supports an element can act against ("internal": between two segments or a segment's joint)
SUPPORTS = ("seat", "floor", "backrest", "wheel", "internal")

#: element name -> (unit kind, posture condition): "t" translational [N/m, N s/m], "r" rotational
#: [N m/rad, N m s/rad]; condition: None (always), "backrest", "lap", "wheel"
ELEMENTS = {
    "pelvis_x": ("t", None), "pelvis_y": ("t", None), "pelvis_z": ("t", None),
    "pelvis_pitch": ("r", None), "pelvis_roll": ("r", None),
    "thigh_seat": ("t", None),
    "lumbar_pitch": ("r", None), "lumbar_roll": ("r", None), "lumbar_axial": ("t", None),
    "viscera": ("t", None),
    "neck_pitch": ("r", None), "neck_roll": ("r", None),
    "hip": ("r", None), "knee": ("r", None), "shoulder": ("r", None), "elbow": ("r", None),
    "foot_x": ("t", None), "foot_z": ("t", None),
    "backrest": ("t", "backrest"),
    "hand_lap": ("t", "lap"),
    "hand_wheel_x": ("t", "wheel"), "hand_wheel_z": ("t", "wheel"),
}

#: the body the rates below are given for [kg], [m] (the ISO 5982 subjects' mean body mass and a
#: 50th-percentile stature; see truckride.driver.occupant_fit)
REFERENCE_MASS = 75.0
REFERENCE_STATURE = 1.755

#: (k, c) per element for the reference body: translational [N/m, N s/m], rotational
#: [N m/rad, N m s/rad]. The fitted ones come from truckride/data/occupant_fit.json
#: (python -m truckride.driver.occupant_fit); the rest are ESTIMATEs (see that file's notes).
REFERENCE_RATES = {
    "pelvis_x": (2.9413e+04, 5.0000e+02), "pelvis_y": (3.0e4, 1.6e3), "pelvis_z": (9.1545e+04, 2.6948e+03),
    "pelvis_pitch": (5.3047e+02, 4.4381e+01), "pelvis_roll": (2.0e3, 2.5e2),
    "thigh_seat": (1.1834e+04, 5.0000e+01),
    "lumbar_pitch": (9.9513e+03, 1.3263e+02), "lumbar_roll": (1.5e3, 1.2e2), "lumbar_axial": (3.2580e+05, 1.6967e+03),
    "viscera": (1.2105e+04, 1.5740e+02),
    "neck_pitch": (4.0379e+02, 2.0000e+00), "neck_roll": (1.0e2, 5.0),
    "hip": (2.0e2, 1.0e1), "knee": (2.0e2, 1.0e1), "shoulder": (5.0e1, 3.0), "elbow": (5.0e1, 3.0),
    "foot_x": (2.0e4, 3.0e2), "foot_z": (6.0625e+03, 1.3128e+02),
    "backrest": (2.0e4, 5.0e2),
    "hand_lap": (5.0169e+04, 6.9397e+02),
    "hand_wheel_x": (5.0e3, 5.0e1), "hand_wheel_z": (5.0e3, 5.0e1),
}

#: share of the middle trunk's mass that moves as abdominal viscera (ESTIMATE: the abdominal
#: contents are roughly half of the segment between xiphion and omphalion; no table found)
VISCERA_FRACTION = 0.5

# ---- seated posture, as fractions of segment lengths (ESTIMATE: a drawn posture, not measured)
#: hip joint centre above and ahead of the ischial contact, in lower-trunk lengths
HIP_FROM_ISCHIUM = (0.35, 0.62)
#: where on the thighs they rest on the seat pan (fraction of thigh length from the hip)
THIGH_SEAT_AT = 0.5
#: shank angle forward of vertical [deg]; thigh pitch above horizontal [deg]
SHANK_ANGLE = 10.0
THIGH_ANGLE = 5.0
#: shoulder below the cervicale, in upper-trunk lengths
SHOULDER_BELOW_C7 = 0.15
#: arm angles [deg]: upper arm forward of vertical, forearm below (+) / above (−) horizontal
ARM_ANGLES = {"lap": (15.0, 40.0), "wheel": (35.0, -10.0)}
#: backrest contact point along the trunk line above the lumbar joint, in trunk lengths
BACKREST_AT = 0.45
#: static normal force of the back on the backrest, as a share of the body weight (ESTIMATE: a
#: driver leaning on a 10° backrest; no measured value was found)
BACKREST_LEAN = 0.08
#: where the hands rest on the thighs (fraction of thigh length from the hip), posture "lap"
HAND_LAP_AT = 0.8


@dataclass(frozen=True)
class Joint:
    """A joint of a body: ``kind`` "slide" or "hinge", unit ``axis`` and ``pos`` [m] in the body frame."""

    name: str
    kind: str
    axis: tuple
    pos: tuple = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Body:
    """A rigid segment.

    Attributes
    ----------
    name, parent : str
        ``parent`` is another body's name or ``"seat"`` (the cushion the occupant sits on).
    pos : tuple
        Body-frame origin in the parent frame [m] (frames are world-aligned in the posture).
    mass : float
        [kg].
    com : tuple
        Centre of mass in the body frame [m].
    inertia : numpy.ndarray
        3×3 inertia tensor about the centre of mass, world axes [kg m²].
    joints : tuple of Joint
        Applied in order (MuJoCo's convention).
    capsules : tuple
        Visual capsules ``(from, to, radius)`` in the body frame [m].
    """

    name: str
    parent: str
    pos: tuple
    mass: float
    com: tuple
    inertia: np.ndarray
    joints: tuple = ()
    capsules: tuple = ()


@dataclass(frozen=True)
class Element:
    """A linear spring–damper of the occupant, f = −(k δ + c δ̇) along its direction.

    Either ``joint`` (the joint's own spring: δ = q_joint) or a point element: ``body``/``point``
    [m, body frame] moving along unit ``direction`` (world) against ``support`` (δ: the point's
    displacement along ``direction`` relative to the support), or relative to a second point
    ``other_body``/``other_point`` of the occupant (``support = "internal"``).
    ``k`` [N/m or N m/rad], ``c`` [N s/m or N m s/rad].
    """

    name: str
    k: float
    c: float
    support: str
    joint: str | None = None
    body: str | None = None
    point: tuple | None = None
    direction: tuple | None = None
    other_body: str | None = None
    other_point: tuple | None = None


@dataclass(frozen=True, eq=False)
class Occupant:
    """A built occupant: bodies (parents first), elements, sensor sites and what it was built from.

    ``sites``: channel stem -> (body, point in the body frame): ``pelvis``, ``torso`` (the trunk's
    centre of mass) and ``head`` (the head's centre of mass, where a bite bar measures).
    ``backrest_force``: the static normal force of the back on the backrest [N] (0 without one).
    """

    bodies: tuple
    elements: tuple
    sites: dict
    size: object
    posture: str
    name: str = ""
    backrest_force: float = 0.0

    @property
    def total_mass(self) -> float:
        """[kg]."""
        return float(sum(b.mass for b in self.bodies))

    @property
    def joints(self) -> list[str]:
        """Joint names in tree order (the twin's coordinate order)."""
        return [j.name for b in self.bodies for j in b.joints]

    def body(self, name: str) -> Body:
        for b in self.bodies:
            if b.name == name:
                return b
        raise KeyError(name)

    def element(self, name: str) -> Element:
        for e in self.elements:
            if e.name == name:
                return e
        raise KeyError(name)


@dataclass(frozen=True)
class OccupantParams:
    """Which occupant sits on the seat.

    Attributes
    ----------
    percentile : float or None
        Body-size percentile of ``sex`` (:func:`truckride.driver.anthropometry.body_size`), used
        when ``body_mass`` and ``stature`` are not given; default 50.
    sex : {"male", "female"}
    body_mass : float or None
        [kg]; given together with ``stature`` [m] instead of a percentile.
    stature : float or None
        [m].
    posture : str
        One of :data:`POSTURES`.
    rates : tuple
        Pairs ``(element name, (k, c))`` for the reference body, overriding :data:`REFERENCE_RATES`.
    """

    percentile: float | None = 50.0
    sex: str = "male"
    body_mass: float | None = None
    stature: float | None = None
    posture: str = "backrest-wheel"
    rates: tuple = ()

    def __post_init__(self):
        v.choice("occupant posture", self.posture, POSTURES)
        v.choice("occupant sex", self.sex, ("male", "female"))
        if (self.body_mass is None) != (self.stature is None):
            raise InputError("give occupant body_mass and stature together (or a percentile), got only "
                             + ("body_mass" if self.stature is None else "stature"))
        object.__setattr__(self, "rates", tuple((str(n), tuple(float(x) for x in kc)) for n, kc in dict(self.rates).items()))
        for name, kc in self.rates:
            if name not in ELEMENTS:
                raise InputError(f"unknown occupant element {name!r}; allowed: {', '.join(ELEMENTS)}")
            if len(tuple(kc)) != 2:
                raise InputError(f"occupant rates of {name!r} must be (k, c), got {kc!r}")
            v.positive(f"occupant {name} stiffness", kc[0])
            v.non_negative(f"occupant {name} damping", kc[1])
        self.size()  # range checks of the body size, before any work

    def size(self):
        """The :class:`~truckride.driver.anthropometry.BodySize`."""
        from truckride.driver.anthropometry import body_size

        if self.body_mass is not None:
            return body_size(body_mass=self.body_mass, stature=self.stature, sex=self.sex)
        return body_size(percentile=50.0 if self.percentile is None else self.percentile, sex=self.sex)

    def build(self) -> Occupant:
        """The :class:`Occupant` (:func:`build_occupant`)."""
        return build_occupant(self.size(), self.posture, {**REFERENCE_RATES, **dict(self.rates)})


def _inertia(seg, axis_angle_deg: float = 0.0) -> np.ndarray:
    """A segment's inertia tensor [kg m²] about its centre of mass, world axes, its long axis in the
    sagittal plane at ``axis_angle_deg`` from vertical (positive: tilted forward, about +y)."""
    # de Leva's radii are about the segment's sagittal (antero-posterior, x), transverse
    # (medio-lateral, y) and longitudinal (z, along the segment) axes
    local = np.diag(seg.inertia)
    a = math.radians(axis_angle_deg)
    R = np.array([[math.cos(a), 0.0, math.sin(a)], [0.0, 1.0, 0.0], [-math.sin(a), 0.0, math.cos(a)]])
    return R @ local @ R.T


def _lump(parts) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass [kg], centre [m] and inertia about it [kg m²] of parts ``(mass, centre, inertia)``."""
    m = sum(p[0] for p in parts)
    c = sum(p[0] * np.asarray(p[1], float) for p in parts) / m
    J = np.zeros((3, 3))
    for mi, ci, Ji in parts:
        r = np.asarray(ci, float) - c
        J += Ji + mi * (np.dot(r, r) * np.eye(3) - np.outer(r, r))
    return m, c, J


def _scaled_rates(rates: dict, size) -> dict:
    sm = size.mass_kg / REFERENCE_MASS
    sh = size.stature_m / REFERENCE_STATURE
    out = {}
    for name, (kind, _) in ELEMENTS.items():
        k, c = rates[name]
        f = sm if kind == "t" else sm * sh * sh
        out[name] = (float(k) * f, float(c) * f)
    return out


def build_occupant(size, posture: str = "lap", rates: dict | None = None) -> Occupant:
    """Build the occupant of body ``size`` in ``posture`` (world-aligned frames, joints at zero).

    Parameters
    ----------
    size : truckride.driver.anthropometry.BodySize
    posture : str
        One of :data:`POSTURES`.
    rates : dict, optional
        Element -> (k, c) for the reference body (default :data:`REFERENCE_RATES`); scaled to
        ``size`` (module docstring).

    Returns
    -------
    Occupant
        Positions in the frame of the cushion top at the ischial contact point (x forward, z up).
    """
    from truckride.driver.anthropometry import segments

    v.choice("occupant posture", posture, POSTURES)
    rates = _scaled_rates({**REFERENCE_RATES, **(rates or {})}, size)
    backrest, hands, incline = POSTURES[posture]
    seg = segments(size)
    b = math.radians(incline)
    u = np.array([-math.sin(b), 0.0, math.cos(b)])  # trunk line, leaning back by the incline
    Y = (0.0, 1.0, 0.0)
    X = (1.0, 0.0, 0.0)
    Z = (0.0, 0.0, 1.0)

    lpt, mpt, upt, head = seg["lower_trunk"], seg["middle_trunk"], seg["upper_trunk"], seg["head"]
    hip = np.array([HIP_FROM_ISCHIUM[0] * lpt.length, 0.0, HIP_FROM_ISCHIUM[1] * lpt.length])
    lumbar = hip + lpt.length * u  # omphalion level
    xyph = lumbar + mpt.length * u
    c7 = xyph + upt.length * u
    tilt = -incline  # long axis angle from vertical, forward positive

    # pelvis: lower trunk, its centre 61.15 % ... from the omphalion end (de Leva's proximal end)
    p_com = lumbar - lpt.com * u
    pelvis_parts = [(lpt.mass, p_com, _inertia(lpt, tilt))]
    m_p, c_p, J_p = _lump(pelvis_parts)

    # trunk: middle trunk (less viscera) and upper trunk; de Leva's proximal ends: xiphion, cervicale
    mpt_com = xyph - mpt.com * u
    upt_com = c7 - upt.com * u
    m_v = VISCERA_FRACTION * mpt.mass
    trunk_parts = [((1 - VISCERA_FRACTION) * mpt.mass, mpt_com, (1 - VISCERA_FRACTION) * _inertia(mpt, tilt)),
                   (upt.mass, upt_com, _inertia(upt, tilt))]
    m_t, c_t, J_t = _lump(trunk_parts)
    viscera_at = mpt_com + np.array([0.04 * mpt.length, 0.0, 0.0])  # anterior abdomen
    J_v = np.eye(3) * m_v * (0.15 * mpt.length) ** 2  # a compact mass: ESTIMATE radius 0.15 L

    # head with neck, upright: de Leva's head runs from the vertex (proximal) to the cervicale
    head_com = c7 + (head.length - head.com) * np.array(Z)
    J_h = _inertia(head, 0.0)

    # legs: thighs from the hip, shanks from the knee (with the feet)
    th, sh, ft = seg["thigh"], seg["shank"], seg["foot"]
    ta = math.radians(THIGH_ANGLE)
    t_dir = np.array([math.cos(ta), 0.0, math.sin(ta)])
    knee = hip + th.length * t_dir
    thigh_com = hip + th.com * t_dir
    J_th = 2 * _inertia(th, 90.0 - THIGH_ANGLE)
    sa = math.radians(SHANK_ANGLE)
    s_dir = np.array([math.sin(sa), 0.0, -math.cos(sa)])
    ankle = knee + sh.length * s_dir
    shank_com = knee + sh.com * s_dir
    # the foot forward of the ankle, a quarter of its length, and below it (ESTIMATE: posture)
    foot_com = ankle + np.array([0.25 * ft.length, 0.0, -0.04 * size.stature_m / 1.741])
    m_l, c_l, J_l = _lump([(2 * sh.mass, shank_com, 2 * _inertia(sh, 180.0 - SHANK_ANGLE)),
                           (2 * ft.mass, foot_com, 2 * _inertia(ft, 90.0))])

    # arms: shoulder below the cervicale, upper arms and forearms with hands
    ua, fa, hd = seg["upper_arm"], seg["forearm"], seg["hand"]
    shoulder = c7 - SHOULDER_BELOW_C7 * upt.length * np.array(Z) + np.array([0.02 * size.stature_m, 0.0, 0.0])
    a_ua, a_fa = (math.radians(x) for x in ARM_ANGLES[hands])
    ua_dir = np.array([math.sin(a_ua), 0.0, -math.cos(a_ua)])
    fa_dir = np.array([math.cos(a_fa), 0.0, -math.sin(a_fa)])
    elbow = shoulder + ua.length * ua_dir
    wrist = elbow + fa.length * fa_dir
    hand_point = wrist + hd.com * fa_dir
    arm_com = shoulder + ua.com * ua_dir
    J_ua = 2 * _inertia(ua, 180.0 - math.degrees(a_ua))
    fa_ang = 90.0 + math.degrees(a_fa)
    m_f, c_f, J_f = _lump([(2 * fa.mass, elbow + fa.com * fa_dir, 2 * _inertia(fa, fa_ang)),
                           (2 * hd.mass, hand_point, 2 * _inertia(hd, fa_ang))])

    def rel(p, origin):
        return tuple(float(x) for x in (np.asarray(p) - np.asarray(origin)))

    def cap(a, bb, r):
        return (tuple(float(x) for x in a), tuple(float(x) for x in bb), float(r))

    s = size.stature_m / 1.741
    origin = np.zeros(3)
    bodies = [
        Body("pelvis", "seat", (0.0, 0.0, 0.0), m_p, rel(c_p, origin), J_p,
             (Joint("pelvis_x", "slide", X), Joint("pelvis_y", "slide", Y), Joint("pelvis_z", "slide", Z),
              Joint("pelvis_pitch", "hinge", Y), Joint("pelvis_roll", "hinge", X)),
             (cap(rel(hip, origin), rel(lumbar, origin), 0.12 * s),)),
        Body("trunk", "pelvis", rel(lumbar, origin), m_t, rel(c_t, lumbar), J_t,
             (Joint("lumbar_pitch", "hinge", Y), Joint("lumbar_roll", "hinge", X),
              Joint("lumbar_axial", "slide", tuple(float(x) for x in u))),
             (cap((0, 0, 0), rel(c7, lumbar), 0.14 * s),)),
        Body("viscera", "trunk", rel(viscera_at, lumbar), m_v, (0.0, 0.0, 0.0), J_v,
             (Joint("viscera", "slide", tuple(float(x) for x in u)),), ()),
        Body("head", "trunk", rel(c7, lumbar), head.mass, rel(head_com, c7), J_h,
             (Joint("neck_pitch", "hinge", Y), Joint("neck_roll", "hinge", X)),
             (cap((0, 0, 0.02 * s), rel(head_com + 0.03 * s * np.array(Z), c7), 0.095 * s),)),
        Body("thighs", "pelvis", rel(hip, origin), 2 * th.mass, rel(thigh_com, hip), J_th,
             (Joint("hip", "hinge", Y),), (cap((0, 0, 0), rel(knee, hip), 0.075 * s),)),
        Body("legs", "thighs", rel(knee, hip), m_l, rel(c_l, knee), J_l,
             (Joint("knee", "hinge", Y),),
             (cap((0, 0, 0), rel(ankle, knee), 0.05 * s),
              cap(rel(ankle - np.array([0.05 * s, 0, 0.05 * s]), knee),
                  rel(ankle + np.array([0.18 * s, 0, -0.05 * s]), knee), 0.04 * s))),
        Body("arms", "trunk", rel(shoulder, lumbar), 2 * ua.mass, rel(arm_com, shoulder), J_ua,
             (Joint("shoulder", "hinge", Y),), (cap((0, 0, 0), rel(elbow, shoulder), 0.045 * s),)),
        Body("forearms", "arms", rel(elbow, shoulder), m_f, rel(c_f, elbow), J_f,
             (Joint("elbow", "hinge", Y),), (cap((0, 0, 0), rel(hand_point, elbow), 0.04 * s),)),
    ]

    def E(name, **kw):
        k, c = rates[name]
        return Element(name, k, c, **kw)

    joint_elements = ("pelvis_x", "pelvis_y", "pelvis_z", "pelvis_pitch", "pelvis_roll")
    elements = [E(n, support="seat", joint=n) for n in joint_elements]
    elements.append(E("thigh_seat", support="seat", body="thighs",
                      point=rel(hip + THIGH_SEAT_AT * th.length * t_dir, hip), direction=Z))
    for n in ("lumbar_pitch", "lumbar_roll", "lumbar_axial", "viscera", "neck_pitch", "neck_roll", "hip", "knee",
              "shoulder", "elbow"):
        elements.append(E(n, support="internal", joint=n))
    elements.append(E("foot_x", support="floor", body="legs", point=rel(ankle, knee), direction=X))
    elements.append(E("foot_z", support="floor", body="legs", point=rel(ankle, knee), direction=Z))
    if backrest:
        at = lumbar + BACKREST_AT * (mpt.length + upt.length) * u - 0.12 * s * np.array([math.cos(b), 0, math.sin(b)])
        n_back = (-math.cos(b), 0.0, -math.sin(b))  # into the backrest: compression when the back moves back
        elements.append(E("backrest", support="backrest", body="trunk", point=rel(at, lumbar), direction=n_back))
    if hands == "lap":
        lap = hip + HAND_LAP_AT * th.length * t_dir
        elements.append(E("hand_lap", support="internal", body="forearms", point=rel(hand_point, elbow), direction=Z,
                          other_body="thighs", other_point=rel(lap, hip)))
    else:
        elements.append(E("hand_wheel_x", support="wheel", body="forearms", point=rel(hand_point, elbow), direction=X))
        elements.append(E("hand_wheel_z", support="wheel", body="forearms", point=rel(hand_point, elbow), direction=Z))

    sites = {"pelvis": ("pelvis", rel(c_p, origin)), "torso": ("trunk", rel(c_t, lumbar)), "head": ("head", rel(head_com, c7))}
    label = getattr(size, "label", "") or f"{size.mass_kg:g} kg, {size.stature_m:g} m {size.sex}"
    m_total = sum(bd.mass for bd in bodies)
    return Occupant(bodies=tuple(bodies), elements=tuple(elements), sites=sites, size=size, posture=posture,
                    name=f"occupant ({label}, {posture})",
                    backrest_force=BACKREST_LEAN * m_total * GRAVITY if backrest else 0.0)


def static_support_loads(occupant: Occupant) -> dict:
    """Vertical static load the occupant puts on each support [N]
    (:func:`truckride.driver.occupant_twin.static_element_forces`): ``seat`` (seat pan and
    pelvis), ``backrest``, ``floor``, ``wheel``; they add up to m g."""
    from truckride.driver.occupant_twin import static_element_forces

    forces = static_element_forces(occupant)
    out = {s: 0.0 for s in ("seat", "backrest", "floor", "wheel")}
    for e in occupant.elements:
        if e.support in out:
            z = 1.0 if e.joint == "pelvis_z" else (0.0 if e.joint is not None else float(e.direction[2]))
            # a force f on the body along the direction loads the support by f·d_z downwards
            out[e.support] += forces[e.name] * z
    return out
