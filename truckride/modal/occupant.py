"""The multibody occupant in the pitch-plane truck: its sagittal linear twin coupled to seat, cab and floor.

The occupant's linear twin (:func:`truckride.driver.occupant_twin.occupant_matrices`) is written in
joint coordinates q relative to the cushion. In the pitch-plane model the cushion moves vertically
by z_c, so the twin is rewritten in the coordinates p = q + e z_c (e: the pelvis's vertical slide,
which translates the whole occupant): every body's vertical velocity is then J ṗ (J e = e_z), the
kinetic energy ½ ṗᵀ M ṗ carries no coupling to the cushion, and each element's elongation is

* seat pan: δ = aᵀp − a_e z_c  (a_e = aᵀe, the element's vertical share);
* floor, wheel (on the cab): δ = aᵀp − d_z z_floor; backrest (on the seat frame): δ = aᵀp − d_z z_seat,

since for those a_e = d_z (a vertical translation moves the element's point by d_z). Only the
sagittal joints are kept (x, z, pitch): the lateral ones are decoupled from them in the linear twin
(symmetric body; checked in ``tests/modal/test_modal_occupant.py``) and nothing in the pitch plane
drives them. Gravity's stiffness K_g (the upper body as an inverted pendulum) stays in the
occupant's own stiffness.

A segment ahead of (or behind) the cushion point also moves vertically when what carries the seat
pitches (kinetic cross terms m x (r J_zᵀ + J_z rᵀ), m x² r rᵀ). With ``carried`` (bodies at their heights, :func:`truckride.modal.pitch_plane.build_pitch_plane`),
each segment also moves fore-aft with the rotations of what carries the seat (its lever chain) and
rotates with the cab: kinetic cross terms m (u Jₓᵀ + Jₓ uᵀ) and I_yy (r J_ωᵀ + J_ω rᵀ + r rᵀ), and the
gravity cross term −m g (r Jₓᵀ + Jₓ rᵀ) of its internal fore-aft motion turned by the cab's pitch r.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckride.units import GRAVITY

__all__ = ["OccupantPlane", "occupant_plane", "add_occupant"]

#: joints of the sagittal plane (the others are the lateral ones: pelvis_y, rolls)
SAGITTAL = ("pelvis_x", "pelvis_z", "pelvis_pitch", "lumbar_pitch", "lumbar_axial", "viscera", "neck_pitch", "hip",
            "knee", "shoulder", "elbow")
#: the joint that translates the whole occupant vertically
VERTICAL = "pelvis_z"


@dataclass(frozen=True, eq=False)
class OccupantPlane:
    """The occupant's sagittal twin for the pitch-plane model (module docstring).

    ``names``: DOF names ``driver_<joint>``; ``M``, ``K`` (gravity's K_g: the elements are springs of
    their own), ``C`` (zero) over them; ``elements``:
    ``(name, a, k, c, support, share)`` with ``share`` the coefficient of the support's vertical
    motion; ``sites``: stem -> vertical-displacement row; ``bodies``: ``(mass, height above the
    cushion [m], fore-aft row Jₓ, I_yy [kg m²], pitch row J_ω)``; ``total_mass`` [kg].
    """

    names: tuple
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    elements: tuple
    sites: dict
    bodies: tuple
    total_mass: float


def occupant_plane(occupant) -> OccupantPlane:
    """The :class:`OccupantPlane` of a built :class:`~truckride.driver.occupant.Occupant`."""
    from truckride.driver.occupant_twin import _site_jacobian, forward_kinematics, occupant_matrices

    mats = occupant_matrices(occupant)
    idx = [mats.joints.index(j) for j in SAGITTAL]
    e_v = np.zeros(len(idx))
    e_v[SAGITTAL.index(VERTICAL)] = 1.0
    sub = np.ix_(idx, idx)
    els = []
    for e in occupant.elements:
        a = mats.a[e.name][idx]
        if e.support == "internal":
            share = 0.0
        elif e.support == "seat":
            share = float(a @ e_v)
        else:
            share = float(e.direction[2])
        els.append((e.name, a, e.k, e.c, e.support, share))
    poses = forward_kinematics(occupant, np.zeros(len(mats.joints)))
    bodies = []
    for b in occupant.bodies:
        R, p0 = poses[b.name]
        c = p0 + R @ np.asarray(b.com)
        bodies.append((b.mass, float(c[2]), mats.Jv[b.name][0][idx], float(np.asarray(b.inertia)[1, 1]),
                       mats.Jw[b.name][1][idx], float(c[0]), mats.Jv[b.name][2][idx]))
    sites = {s: _site_jacobian(occupant, mats, s)[2][idx] for s in occupant.sites}
    # K, C of the body itself: gravity's stiffness only; the elements add K_e and C as springs
    return OccupantPlane(names=tuple(f"driver_{j}" for j in SAGITTAL), M=mats.M[sub], K=mats.K_g[sub],
                         C=np.zeros_like(mats.C[sub]),
                         elements=tuple(els), sites=sites, bodies=tuple(bodies), total_mass=occupant.total_mass)


def add_occupant(sb, plane: OccupantPlane, *, cushion, seat_frame, floor, carried: bool, seat_levers=None,
                 surge=None, height: float = 0.0):
    """Add ``plane`` to the pitch-plane :class:`~truckride.modal.system.SystemBuilder` ``sb``.

    ``cushion``, ``seat_frame``, ``floor``: point vectors of the supports' vertical motion (the floor
    is the cab floor at the seat, which also carries the wheel); ``seat_levers(h)``: the lever
    chain of a body ``h`` above the mount plane, its last lever's rotation the cab's (or the
    frame's) pitch; ``height``: the cushion top above the mount plane [m].

    Returns ``(outputs, rigid)``: ``[(name, vector)]`` of the site accelerations
    ``driver_<stem>_acc`` and ``[(dof, 1.0)]`` of a rigid vertical translation.
    """
    ds = sb.add_body(list(plane.names), plane.M, plane.K, plane.C)
    n0 = ds.start

    def occ_vec(row):
        v = np.zeros(sb.n)
        v[n0:n0 + len(row)] = row
        return v

    bases = {"seat": cushion, "backrest": seat_frame, "floor": floor, "wheel": floor}
    for name, a, k, c, support, share in plane.elements:
        top = occ_vec(a)
        bottom = np.zeros(sb.n) if support == "internal" else share * sb.pad(bases[support])
        sb.spring(f"driver_{name}", top, bottom, k, c)
    for m, h, _jx, _iyy, _jw, x, jz in plane.bodies if seat_levers is not None else ():
        # a segment x ahead of the cushion point sinks by x·θ when what carries the seat pitches
        # by θ (the last lever's rotation): kinetic energy ½ m (J_z ṗ − x θ̇)²
        r_rot = sb.pad(np.asarray(seat_levers(height + h)[-1][0], float))
        Z = occ_vec(jz)
        sb.add_mass(m * (x * x * np.outer(r_rot, r_rot) - x * (np.outer(r_rot, Z) + np.outer(Z, r_rot))))
    if carried:
        for m, h, jx, iyy, jw, _, _ in plane.bodies:
            levers = seat_levers(height + h)
            sb.carried_mass(m, levers, surge)
            u = np.zeros(sb.n) if surge is None else sb.pad(np.asarray(surge, float))
            for r, hh in levers:
                u = u + float(hh) * sb.pad(np.asarray(r, float))
            r_rot = sb.pad(np.asarray(levers[-1][0], float))
            X, W = occ_vec(jx), occ_vec(jw)
            sb.add_mass(m * (np.outer(u, X) + np.outer(X, u)) + iyy * (np.outer(r_rot, W) + np.outer(W, r_rot)
                                                                       + np.outer(r_rot, r_rot)))
            sb.add_stiffness(-m * GRAVITY * (np.outer(r_rot, X) + np.outer(X, r_rot)))
    outputs = [(f"driver_{s}", occ_vec(row)) for s, row in plane.sites.items()]
    return outputs, [(f"driver_{VERTICAL}", 1.0)]
