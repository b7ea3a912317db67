"""Occupant subsystem: the multibody seated occupant (:mod:`truckride.driver.occupant`) in MuJoCo.

Bodies ``driver_<segment>`` (pelvis, trunk, viscera, head, thighs, legs, arms, forearms) with the
description's joints ``driver_<joint>``; a joint element is the joint's own spring and damper; a
point element (thighs on the seat pan, ankles on the floor, back on the backrest, hands on the
wheel or in the lap) is a fixed tendon ``driver_<element>`` whose coefficients are the element
point's displacement along its direction per unit of each joint coordinate. The coefficients are
read from MuJoCo itself (``mj_jac`` of the occupant compiled alone on a fixed seat), not from the
linear twin, so that the twin's own kinematics are checked against MuJoCo's
(``truckride validate --group occupant``). A support that moves relative to the cushion (in the
truck: the floor and the wheel under the seat suspension and the cushion, the backrest under the
cushion) adds the coefficients of those joints (``support_joints``).

Every element is preloaded (joint ``springref``, tendon ``springlength``) with the linear static
forces of :func:`truckride.driver.occupant_twin.static_element_forces`, so q = 0 is the static
pose. Sites ``driver_pelvis_imu``, ``driver_torso_imu`` (trunk centre of mass) and
``driver_head_imu`` (head centre of mass) carry the accelerometers, as the 7-DOF driver's do.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["OccupantBuild", "add_occupant", "tendon_coefficients", "seat_borne_mass"]

#: MuJoCo's name of an occupant joint / element / body
PREFIX = "driver_"


@dataclass
class OccupantBuild:
    """What :func:`add_occupant` added: the occupant, joint and tendon names, sensor sites."""

    driver: object
    joints: list
    tendons: list
    sites: list = field(default_factory=list)

    @property
    def total_mass(self) -> float:
        return self.driver.total_mass


def _add_bodies(spec, parent, occupant, pos, cls):
    import mujoco

    G, J = mujoco.mjtGeom, mujoco.mjtJoint
    made = {"seat": parent}
    joints = {}
    for b in occupant.bodies:
        p = np.asarray(b.pos, float) + (np.asarray(pos, float) if b.parent == "seat" else 0.0)
        body = made[b.parent].add_body(name=PREFIX + b.name, pos=[float(x) for x in p])
        body.explicitinertial = True
        body.mass = float(b.mass)
        body.ipos = [float(x) for x in b.com]
        inertia = np.asarray(b.inertia, float)
        body.fullinertia = [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]]
        for j in b.joints:
            jt = body.add_joint(default=cls, name=PREFIX + j.name,
                                type=J.mjJNT_HINGE if j.kind == "hinge" else J.mjJNT_SLIDE,
                                axis=[float(x) for x in j.axis], pos=[float(x) for x in j.pos])
            joints[j.name] = jt
        for k, (a, bb, r) in enumerate(b.capsules):
            body.add_geom(default=cls, name=f"{PREFIX}{b.name}_{k}", type=G.mjGEOM_CAPSULE, size=[r, 0, 0],
                          fromto=[*a, *bb])
        made[b.name] = body
    return made, joints


def tendon_coefficients(occupant) -> dict:
    """Per point element, ``{joint name: coefficient}``: the element point's displacement along its
    direction per unit joint coordinate [m/m, m/rad], from MuJoCo's Jacobians of the occupant
    compiled alone on a fixed seat at its posture (zeros dropped)."""
    import mujoco

    from truckride.truck.assets import load_base_spec

    spec = load_base_spec()
    spec.modelname = "occupant_probe"
    seat = spec.worldbody.add_body(name="probe_seat", pos=[0, 0, 0.5])
    _add_bodies(spec, seat, occupant, (0.0, 0.0, 0.0), spec.find_default("driver"))
    m = spec.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    out = {}
    jacp = np.zeros((3, m.nv))
    for e in occupant.elements:
        if e.joint is not None:
            continue
        coef = np.zeros(m.nv)
        for body, point, sign in ((e.body, e.point, 1.0), (e.other_body, e.other_point, -1.0)):
            if body is None:
                continue
            bid = m.body(PREFIX + body).id
            world = d.xpos[bid] + d.xmat[bid].reshape(3, 3) @ np.asarray(point, float)
            mujoco.mj_jac(m, d, jacp, None, world, bid)
            coef += sign * (np.asarray(e.direction, float) @ jacp)
        names = {}
        for jid in range(m.njnt):
            c = coef[m.jnt_dofadr[jid]]
            if abs(c) > 1e-12:
                names[m.joint(jid).name[len(PREFIX):]] = float(c)
        out[e.name] = names
    return out


def seat_borne_mass(occupant, supports=("seat", "backrest")) -> float:
    """The part of the occupant's weight [kg] that the given supports carry in the static pose."""
    from truckride.driver.occupant import static_support_loads
    from truckride.params.vehicle import GRAVITY

    loads = static_support_loads(occupant)
    return float(sum(loads[s] for s in supports) / GRAVITY)


def add_occupant(spec, parent, occupant, pos=(0.0, 0.0, 0.0), support_joints=None) -> OccupantBuild:
    """Seat ``occupant`` (:class:`truckride.driver.occupant.Occupant`) on body ``parent`` at ``pos``.

    Parameters
    ----------
    spec : mujoco.MjSpec
    parent : mujoco.MjsBody
        The cushion (``pos``: the cushion top at the ischial contact point, in its frame).
    occupant : Occupant
    pos : tuple
        [m] in ``parent``'s frame.
    support_joints : dict, optional
        Support (``"floor"``, ``"wheel"``, ``"backrest"``) -> sequence of ``(joint, axis)``: slide
        joints between that support and the cushion, ``axis`` their world direction; an element
        against that support gains the coefficient ``direction · axis`` on each (default: none, the
        supports move with the cushion, as on a rig).

    Returns
    -------
    OccupantBuild
    """
    from truckride.driver.occupant_twin import static_element_forces

    cls = spec.find_default("driver")
    coefs = tendon_coefficients(occupant)
    forces = static_element_forces(occupant)
    made, joints = _add_bodies(spec, parent, occupant, pos, cls)
    tendons = []
    for e in occupant.elements:
        preload = forces[e.name] / e.k  # spring force −k(x − x_ref) = f at x = 0
        if e.joint is not None:
            jt = joints[e.joint]
            jt.stiffness = [float(e.k), 0.0, 0.0]
            jt.damping = [float(e.c), 0.0, 0.0]
            jt.springref = float(preload)
            continue
        t = spec.add_tendon(name=PREFIX + e.name)
        t.stiffness = [float(e.k), 0.0, 0.0]
        t.damping = [float(e.c), 0.0, 0.0]
        t.springlength = [float(preload), float(preload)]
        for jn, c in coefs[e.name].items():
            t.wrap_joint(PREFIX + jn, c)
        for jn, axis in (support_joints or {}).get(e.support, ()):
            c = float(np.dot(e.direction, axis))
            if abs(c) > 1e-12:
                t.wrap_joint(jn, c)
        tendons.append(t.name)
    cls_imu = spec.find_default("imu")
    sites = []
    for stem, (body, point) in occupant.sites.items():
        made[body].add_site(default=cls_imu, name=f"{PREFIX}{stem}_imu", pos=[float(x) for x in point])
        sites.append(f"{PREFIX}{stem}_imu")
    return OccupantBuild(driver=occupant, joints=[PREFIX + n for n in occupant.joints], tendons=tendons, sites=sites)
