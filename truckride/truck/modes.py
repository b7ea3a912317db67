"""Normal modes of the whole MuJoCo truck at static equilibrium, labelled by where their kinetic energy is.

For ``truckride modes --mujoco`` (the modal CLI): the truck is linearised about its static
equilibrium on a flat road (:mod:`truckride.truck.linearize`; leaf friction excluded), the
undamped modes solved, and each mode named after the group holding most of its kinetic energy.

Kinetic energy per body
    A mode shape ``v`` taken as a velocity gives each body ``T_b = ½ vᵀ M_b v`` with
    ``M_b = m_b J_cᵀ J_c + J_rᵀ I_b J_r`` (``mj_jacBodyCom``; ``I_b`` the body's inertia in the
    world frame); ``Σ_b M_b`` plus the dof armature is MuJoCo's own ``M`` (``mj_fullM``) to
    round-off, so the shares are physical and sum to 1.  (Before, the share of a *dof* was taken
    as ``|v_i (M v)_i|``: in relative coordinates that credits the frame's twist joints, which
    carry the cab, with the cab's energy — the 2.23 Hz cab bounce came out "frame torsion".)
Body groups (:func:`body_group`)
    ``frame`` (the segments), ``payload`` and ``frame items`` (engine, fuel tank: welded to the
    segments), ``cargo`` (a cargo body on mounts), ``axle <name>``, ``cab``, ``seat`` (frame and
    cushion), ``driver``.  The frame hinges'
    (negative) armature, the spread payload's rotary-inertia correction, counts as payload.
Motion groups — the labels (:data:`LABELS`)
    The frame and everything welded to it (the *chassis*) is split by how it moves, in its own
    mass metric: ``body`` — the rigid motion of the chassis on its suspension (heave, pitch,
    roll: the root dofs ``truck_*``), the M-orthogonal projection of the chassis motion on them —
    and the remainder, the frame's deformation, shared between ``frame bending`` and ``frame
    torsion`` by its ``*_bend`` and ``*_twist`` components.  A laden frame's bending mode thus is
    "frame bending" even though the payload holds most of its energy; the other groups are as
    for bodies.  A cargo body on subframe mounts (``cargo_body``) is part of the chassis: its
    share of the chassis' rigid motion counts as ``body``; the chassis' deformation energy
    (M_c-orthogonal to the rigid motion) is split by bodies, the cargo body's part as ``cargo`` (its
    rocking and bounce on the mounts) and the frame's shared by bending and torsion in the ratio
    of the dof split.  Both splits are kept (:class:`TruckMode` ``shares``, ``body_shares``).

Damped modes
    The modes listed are the damped system's own (:func:`damped_modes`): the eigenpairs of the
    first-order form of ``M q̈ + C q̇ + K q = 0`` (``K = −∂f/∂q``, ``C = −∂f/∂q̇`` of
    :mod:`truckride.truck.linearize`), each complex pair λ, λ̄ one mode with natural frequency
    |λ|/2π and damping ratio ζ = −Re λ / |λ|, labelled by the kinetic energy of its own shape
    (the displacement part, rotated to its largest real part).  Every frequency thus carries
    its own damping ratio — pairing undamped frequencies with the nearest damped eigenvalue, as
    before, gave close modes one shared ratio and missed modes that damping moves (a tire's
    slip spring in series with its slip damping).  Overdamped (real) eigenvalues — the contact
    patches' relaxation — are not modes and are left out.  At a driving speed
    (``truck_modes(speed=…)``) the tires roll: the lateral and longitudinal contact patches slip
    against C/V (:mod:`truckride.truck.subsystems.tires`), which is what damps the axle wind-up.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["TruckMode", "truck_modes", "damped_modes", "low_damping_reason", "dof_group", "body_group", "out_of_plane", "EnergySplit", "ModePair",
           "compare_with_pitch_plane", "analytic_group", "FRAME_POINTS", "LABELS"]

FRAME_POINTS = 9  #: frame stations (ends included, equally spaced) in the shared MAC coordinates
#: the motion groups a mode is labelled with (``axle <name>`` for each axle)
LABELS = ("body", "frame bending", "frame torsion", "cargo", "axle", "bogie", "trailer", "cab", "seat", "driver")
_CHASSIS = ("frame", "payload", "frame items", "cargo")


@dataclass
class TruckMode:
    """One mode: frequency [Hz], damping ratio [-], label and the kinetic-energy share of that group [-].

    ``shares`` holds every motion group's share of the mode's kinetic energy and ``body_shares``
    every body group's (each sums to 1; see the module docstring).
    """

    frequency: float
    damping_ratio: float
    label: str
    share: float
    shares: dict = field(default_factory=dict)
    body_shares: dict = field(default_factory=dict)
    #: why a mode below 1 % damping is physical (:func:`low_damping_reason`), or None
    reason: str | None = None


def _part_group(name: str) -> str:
    """``axle <name>``, ``cab``, ``seat``, ``driver`` or ``cargo`` by a joint's or body's name prefix,
    else ``other`` (the part groups :func:`dof_group` and :func:`body_group` share)."""
    if name.startswith("axle_"):
        return "axle " + name.split("_")[1]
    if name.startswith("rocker_"):
        return "bogie " + name[len("rocker_"):].rsplit("_", 1)[0]
    for g in ("cab", "seat", "driver", "cargo"):
        if name.startswith(g):
            return g
    return "other"


def dof_group(joint: str) -> str:
    """The group a joint's dof belongs to: ``body`` (root ``truck_*``), ``frame bending`` (``*_bend``),
    ``frame torsion`` (``*_twist``), ``axle <name>``, ``cab``, ``seat``, ``driver``, ``cargo`` (the
    cargo body's ``cargo_*`` on its mounts) or ``other``."""
    if joint.startswith("truck_"):
        return "body"
    if joint.endswith("_bend"):
        return "frame bending"
    if joint.endswith("_twist"):
        return "frame torsion"
    return _part_group(joint)


def out_of_plane(joint: str) -> bool:
    """A joint the pitch-plane model does not have: roll hinges (``*roll*``), frame twist
    (``*_twist``), the lateral and yaw freedom (``truck_y``, ``truck_yaw``) and the rolling tires'
    contact patches (``tire_patch_*``)."""
    return ("roll" in joint or joint.endswith("_twist") or joint in ("truck_y", "truck_yaw")
            or joint.startswith("tire_patch_"))


def body_group(body: str) -> str:
    """The group a body belongs to: ``frame``, ``payload``, ``frame items``, ``axle <name>``, ``cab``,
    ``seat`` (``seat``, ``seat_cushion``), ``driver``, ``cargo`` (``cargo_body``) or ``other``."""
    if body.startswith("frame_seg"):
        return "frame"
    if body.startswith("lumped_payload"):
        return "payload"
    if body.startswith("lumped_"):
        return "frame items"
    return _part_group(body)


def _deformation(M, rigid, u):
    """``u`` less its rigid part: its M-orthogonal projection on the dofs ``rigid`` (the motion those
    dofs alone would carry) taken off, so that what is left is M-orthogonal to the rigid motion."""
    a = np.linalg.lstsq(M[np.ix_(rigid, rigid)], (M @ u)[rigid], rcond=None)[0]
    u = u.copy()
    u[rigid] -= a
    return u


def unit_groups(m) -> dict[int, str]:
    """Body id → ``trailer <name>`` for every body of a trailer's chassis (its frame segments, the items
    welded to them: the subtree of its ``hitch_<name>`` body, axles and rockers excepted)."""
    out = {}
    hitches = {b: m.body(b).name[len("hitch_"):] for b in range(1, m.nbody) if m.body(b).name.startswith("hitch_")}
    for b in range(1, m.nbody):
        name = m.body(b).name
        if name.startswith(("axle_", "rocker_")):
            continue
        p = b
        while p > 0 and p not in hitches:
            p = int(m.body_parentid[p])
        if p > 0:
            out[b] = f"trailer {hitches[p]}"
    return out


def bogie_groups(m) -> dict[str, tuple[str, str]]:
    """Bogie name ``<a1>_<a2>`` → its two axles, found from the walking beams' ``bogie_<a1>_<a2>_L``
    tendons and the equalisers' ``rocker_<a1>_<a2>_L`` bodies."""
    import mujoco

    axles = [m.body(b).name[len("axle_"):] for b in range(1, m.nbody) if m.body(b).name.startswith("axle_")]
    out = {}
    for a1 in axles:
        for a2 in axles:
            n = f"{a1}_{a2}"
            if a1 != a2 and (mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, f"bogie_{n}_L") >= 0
                             or mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"rocker_{n}_L") >= 0):
                out[n] = (a1, a2)
    return out


class EnergySplit:
    """Kinetic-energy shares of mode shapes of one MuJoCo model at one state (see the module docstring).

    Builds the per-group mass matrices once (``M_g = Σ_{b∈g} M_b`` plus the armature of the
    group's dofs); :meth:`shares` then costs a few matrix-vector products per mode.

    Attributes
    ----------
    M : ndarray, shape (nv, nv)
        MuJoCo's joint-space inertia matrix (``mj_fullM``) [kg, kg·m, kg·m²].
    group_M : dict of str to ndarray
        Each body group's share of ``M``; they sum to ``M`` (:attr:`residual` is the largest
        relative difference).
    """

    def __init__(self, m, d):
        import mujoco

        from truckride.truck.linearize import mass_matrix

        self.M = mass_matrix(m, d)  # runs mj_forward: xipos, ximat at this state
        nv = m.nv
        jacp, jacr = np.zeros((3, nv)), np.zeros((3, nv))
        self.group_M: dict[str, np.ndarray] = {}
        self._units = unit_groups(m)
        for b in range(1, m.nbody):
            if m.body_mass[b] <= 0.0:
                continue
            mujoco.mj_jacBodyCom(m, d, jacp, jacr, b)
            R = d.ximat[b].reshape(3, 3)
            inertia = R @ np.diag(m.body_inertia[b]) @ R.T
            Mb = m.body_mass[b] * jacp.T @ jacp + jacr.T @ inertia @ jacr
            g = self._units.get(b) or body_group(m.body(b).name)
            self.group_M[g] = self.group_M.get(g, 0.0) + Mb
        # the frame's hinge armature is the spread items' rotary-inertia correction (negative:
        # truckride.truck.subsystems.payload.spread_rotary_armature), so it is the payload's energy,
        # or the other frame items' where no welded payload is left (a cargo body on mounts)
        spread = "payload" if "payload" in self.group_M else "frame items"
        for i in np.flatnonzero(m.dof_armature):
            bi = int(m.dof_bodyid[i])
            g = self._units.get(bi) or body_group(m.body(bi).name)
            g = spread if g == "frame" else g
            self.group_M.setdefault(g, np.zeros((nv, nv)))[i, i] += m.dof_armature[i]
        total = sum(self.group_M.values())
        self.residual = float(np.max(np.abs(total - self.M)) / np.max(np.abs(self.M)))
        joints = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.dof_jntid[i])) for i in range(nv)]
        # a trailer's own dofs (its frame's hinges, its coupling) are its group's, not the lead chassis'
        kind = np.array([self._units.get(int(m.dof_bodyid[i])) or dof_group(j) for i, j in enumerate(joints)])
        self._trailer_dofs = {g: (np.flatnonzero(kind == g), np.array([j.endswith("_bend") for j in joints]),
                                  np.array([j.endswith("_twist") for j in joints]))
                              for g in set(self._units.values()) if g.startswith("trailer ")}
        self._bogies = bogie_groups(m)
        self._rigid = np.flatnonzero(kind == "body")
        self._bend, self._twist = kind == "frame bending", kind == "frame torsion"
        self._cargo = kind == "cargo"
        self._Mc = sum(self.group_M.get(g, 0.0) for g in _CHASSIS)

    def body_shares(self, v) -> dict[str, float]:
        """Each body group's share of the kinetic energy ½ vᵀMv of the shape ``v`` (sums to 1) [-]."""
        e = {g: float(v @ Mg @ v) for g, Mg in self.group_M.items()}
        tot = sum(e.values())
        return {g: x / tot for g, x in e.items()}

    def shares(self, v) -> dict[str, float]:
        """Each motion group's share (``body``, ``frame bending``, ``frame torsion`` and the non-chassis
        body groups) of the kinetic energy of ``v`` (sums to 1) [-]."""
        v = np.asarray(v, dtype=float)
        out = {g: float(v @ Mg @ v) for g, Mg in self.group_M.items() if g not in _CHASSIS}
        Mc, R = self._Mc, self._rigid
        if np.ndim(Mc):
            # chassis motion = rigid part (M_c-orthogonal projection on the root dofs) + deformation
            def deform(u):
                return _deformation(Mc, R, u)

            db, dt = deform(np.where(self._bend, v, 0.0)), deform(np.where(self._twist, v, 0.0))
            dv = db + dt
            e_chassis = float(v @ Mc @ v)
            e_bend, e_twist = float(db @ Mc @ dv), float(dt @ Mc @ dv)
            if "cargo" in self.group_M:
                # a cargo body on mounts: split the chassis energy by bodies, not by dofs (its dofs
                # are relative to the frame segment under it, and in a frame mode they cancel the
                # segment's rotation: dof-wise cross terms are large and of either sign).  The
                # deformation d = v − rigid part is M_c-orthogonal to the rigid motion, so
                # e_chassis = |rigid|² + dᵀ M_c d exactly; dᵀ M_cargo d (the body's kinetic energy
                # beyond the chassis' rigid motion, >= 0) is ``cargo``, the rest of dᵀ M_c d the
                # frame's, shared by bending and torsion in the ratio of the dof split above.
                d = deform(v)
                Mg = self.group_M["cargo"]
                e_cargo = float(d @ Mg @ d)
                e_frame = float(d @ (Mc - Mg) @ d)
                s_bt = e_bend + e_twist
                w = e_bend / s_bt if s_bt > 0 else 0.5
                out["body"] = e_chassis - e_cargo - e_frame
                out["frame bending"], out["frame torsion"] = w * e_frame, (1.0 - w) * e_frame
                out["cargo"] = e_cargo
            else:
                out["body"] = e_chassis - e_bend - e_twist
                out["frame bending"], out["frame torsion"] = e_bend, e_twist
        tot = sum(out.values())
        return {g: x / tot for g, x in out.items()}

    def label(self, v) -> tuple[str, float, dict, dict]:
        """(label, its share, motion shares, body shares) of the shape ``v``."""
        s = self.shares(v)
        lab = max(s, key=s.get)
        share = s[lab]
        for name, (a1, a2) in self._bogies.items():
            # a bogie's own mode moves both of its axles (the beam's or the rocker's pitch, the tandem's hop)
            both = s.get(f"axle {a1}", 0.0) + s.get(f"axle {a2}", 0.0) + s.get(f"bogie {name}", 0.0)
            if lab in (f"axle {a1}", f"axle {a2}", f"bogie {name}") and min(s.get(f"axle {a1}", 0.0),
                                                                         s.get(f"axle {a2}", 0.0)) > 0.2 * both:
                lab, share = f"bogie {name}", both
        if lab in self._trailer_dofs:
            lab = f"{lab} {self._trailer_motion(lab, np.asarray(v, dtype=float))}"
        return lab, share, s, self.body_shares(v)

    def _trailer_motion(self, group: str, v) -> str:
        """``body``, ``bending`` or ``torsion``: the trailer's kinetic energy split as the lead chassis'
        is (:meth:`shares`), in the trailer's own mass metric: its deformation is the motion of its
        frame hinges M-orthogonal to its rigid motion on the coupling's hinges, shared by bending and
        torsion; the rest is its rigid motion (``body``)."""
        idx, bend, twist = self._trailer_dofs[group]
        Mt = self.group_M[group]
        rigid = np.array([i for i in idx if not (bend[i] or twist[i])], dtype=int)

        def deform(u):
            return _deformation(Mt, rigid, u) if rigid.size else u

        on = np.zeros(v.size, dtype=bool)
        on[idx] = True
        db, dt = deform(np.where(on & bend, v, 0.0)), deform(np.where(on & twist, v, 0.0))
        dv = db + dt
        e_tot = float(v @ Mt @ v)
        eb, et = float(db @ Mt @ dv), float(dt @ Mt @ dv)
        return max((("body", e_tot - eb - et), ("bending", eb), ("torsion", et)), key=lambda t: t[1])[0]


def _static_truck(params, options, speed=None):
    from truckride.truck.equilibrium import static_truck

    return static_truck(params, options, speed=speed)


def damped_modes(M, K, C, *, tol: float = 1e-6):
    """The damped modes of ``M q̈ + C q̇ + K q = 0``: one per complex eigenvalue pair of the
    first-order form ``ẋ = A x``, ``A = [[0, I], [−M⁻¹K, −M⁻¹C]]``.

    Parameters
    ----------
    M, K, C : ndarray, shape (n, n)
        Mass [kg…], stiffness [N/m…] and damping [N·s/m…] matrices (K and C need not be symmetric).
    tol : float
        |Im λ| below which an eigenvalue counts as real (an overdamped relaxation, left out) [1/s].

    Returns
    -------
    frequency : ndarray (k,)
        Natural frequencies |λ| / 2π [Hz], ascending.
    zeta : ndarray (k,)
        Damping ratios −Re λ / |λ| [-].
    shapes : ndarray (n, k)
        Real mode shapes: the displacement part of each eigenvector, rotated so that its largest
        entry is real, real part taken.

    For proportional damping C = αM + βK the modes are the undamped ones with
    ζ_i = α / (2 ω_i) + β ω_i / 2 (Rayleigh; tests check this).
    """
    M, K, C = (np.asarray(a, dtype=float) for a in (M, K, C))
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    lam, vec = np.linalg.eig(A)
    keep = np.imag(lam) > tol
    lam, psi = lam[keep], vec[:n, keep]
    wn = np.abs(lam)
    order = np.argsort(wn)
    lam, psi, wn = lam[order], psi[:, order], wn[order]
    shapes = np.empty((n, lam.size))
    for k in range(lam.size):
        v = psi[:, k]
        j = int(np.argmax(np.abs(v)))
        shapes[:, k] = np.real(v * np.exp(-1j * np.angle(v[j])))
    return wn / (2 * np.pi), -np.real(lam) / wn, shapes


def low_damping_reason(params, label: str, zeta: float, *, rolling: bool) -> str | None:
    """Why a mode of the comfort band below 1 % damping is physical, or None (not explained).

    Known case: the wind-up of a free-rolling axle (``axle <name>`` with ``AxleParams.driven``
    False): its wheels spin on bearings and pass no moment about the spin axis, so no tire force
    acts on the housing's wind-up and no road input drives it; in a real truck the leaves' interleaf
    friction in wind-up and the eye bushes damp it (not in the linear model).  Standing tires
    (``rolling`` False) have no slip damping at all: a driven axle's wind-up is then undamped too.
    """
    if zeta >= 0.01:
        return None
    if label.startswith("axle "):
        name = label.split(" ", 1)[1]
        axle = next((a for a in params.axles if a.name == name), None)
        if axle is not None and not axle.driven:
            return ("free-rolling axle: its wheels pass no spin moment, so no tire force acts on its wind-up and "
                    "the road does not drive it; interleaf friction in wind-up damps it in a real truck (not linear)")
        if not rolling:
            return "standing tires: no longitudinal slip damps the wind-up (give a driving speed)"
    return None


def truck_modes(params, options=None, f_max: float = 60.0, *, speed: float | None = None,
                damped: bool = True) -> list[TruckMode]:
    """Damped modes of the truck below ``f_max`` [Hz] (the driven ``truck_x`` held), labelled by
    kinetic energy (module docstring).

    ``speed`` [m/s]: the truck rolls at that speed — its contact patches slip against C/V
    (lateral tires, driven axles' longitudinal slip); None: standing tires.  ``damped=False``: the
    undamped normal modes (K φ = ω² M φ; ``damping_ratio`` NaN), for comparisons with undamped
    references (closed forms, the pitch-plane model's undamped modes).
    """
    from truckride.truck.linearize import (
        damping_matrix,
        mass_matrix,
        normal_modes,
        stiffness_matrix,
    )

    ts, m, d, free = _static_truck(params, options, speed)
    split = EnergySplit(m, d)
    if damped:
        M = mass_matrix(m, d)[np.ix_(free, free)]
        K = stiffness_matrix(m, d, free)
        C = damping_matrix(m, d, free)
        freq, zeta, phi = damped_modes(M, K, C)
    else:
        nm = normal_modes(m, d, free)
        freq, zeta, phi = nm.frequency, np.full(nm.frequency.size, np.nan), nm.shapes[free]
    out = []
    for k, f in enumerate(freq):
        if f < 0.05 or f > f_max:
            continue
        v = np.zeros(m.nv)
        v[free] = phi[:, k]
        label, share, shares, body = split.label(v)
        out.append(TruckMode(frequency=float(f), damping_ratio=float(zeta[k]), label=label, share=float(share),
                             shares=shares, body_shares=body,
                             reason=(low_damping_reason(params, label, float(zeta[k]), rolling=speed is not None)
                                     if damped else None)))
    return out


def analytic_group(dof: str, trailers=()) -> str:
    """The motion group (:data:`LABELS`) of a pitch-plane model's DOF: ``frame_bounce``/``frame_pitch`` →
    ``body``, ``frame_bend<k>`` → ``frame bending``, ``<name>_axle`` → ``axle <name>``, ``cab_*`` → ``cab``,
    ``seat_frame``/``cushion`` → ``seat``, ``driver_*`` → ``driver``, ``cargo_*`` → ``cargo``; a trailer's
    (name in ``trailers``) ``<trailer>_frame_bend<k>`` → ``trailer <trailer> bending`` and its other frame
    DOFs → ``trailer <trailer> body``, as :class:`EnergySplit` labels the MuJoCo trailer."""
    for t in trailers:
        if dof.startswith(f"{t}_frame_"):
            return f"trailer {t} {'bending' if '_bend' in dof else 'body'}"
    if dof in ("frame_bounce", "frame_pitch", "surge"):
        return "body"
    if dof.startswith("frame_bend"):
        return "frame bending"
    if dof.endswith("_axle"):
        return "axle " + dof[: -len("_axle")]
    if dof.startswith("cab"):
        return "cab"
    if dof in ("seat_frame", "cushion"):
        return "seat"
    if dof.startswith("driver"):
        return "driver"
    if dof.startswith("cargo"):
        return "cargo"
    return "other"


@dataclass
class ModePair:
    """A pitch-plane mode and the MuJoCo truck mode matched to it (by MAC and label).

    Attributes
    ----------
    analytic_hz, mujoco_hz : float
        Undamped natural frequencies [Hz].
    error : float
        mujoco / analytic − 1 [-].
    mac : float
        Modal assurance criterion of the two shapes in the shared coordinates [-].
    analytic_dof : str
        The pitch-plane mode's dominant DOF (largest kinetic energy); ``analytic_label`` its motion group.
    mujoco_label : str
        The MuJoCo mode's label (the motion group with the largest kinetic-energy share,
        :class:`EnergySplit`); ``mujoco_share`` that share [-].
    symmetric_share : float
        Share of the MuJoCo mode's vertical motion that is left-right symmetric (1: planar) [-].
    label_agrees : bool
        Whether the two labels name the same group.
    """

    analytic_hz: float
    mujoco_hz: float
    error: float
    mac: float
    analytic_dof: str
    mujoco_label: str
    symmetric_share: float
    analytic_label: str = ""
    mujoco_share: float = float("nan")
    label_agrees: bool = False

    def to_dict(self) -> dict:
        """Plain dict for JSON (NaN of an unmatched pair as None)."""
        return {k: ((None if v != v else round(v, 6)) if isinstance(v, float) else v) for k, v in self.__dict__.items()}


def _shared_points(p):
    """Names and stations of the shared frame coordinates: :data:`FRAME_POINTS` stations on the lead
    frame (``p<k>``) and on each trailer's (``<trailer>_p<k>``)."""
    L = p.frame.length
    pts = [(f"p{k}", L * k / (FRAME_POINTS - 1)) for k in range(FRAME_POINTS)]
    for t in p.trailers:
        pts += [(f"{t.name}_p{k}", t.frame_start + t.frame.length * k / (FRAME_POINTS - 1))
                for k in range(FRAME_POINTS)]
    return pts


def compare_with_pitch_plane(params, options=None, *, n_frame_modes: int = 6, f_max: float = 30.0,
                             min_symmetric: float = 0.5, min_mac: float = 0.5, cluster: float = 0.01,
                             label_weight: float = 0.5) -> list[ModePair]:
    """Modes of the linearised MuJoCo truck beside the pitch-plane modal model's (``truckride modes --mujoco``).

    Both models' undamped modes are expressed in the same physical coordinates — vertical
    displacements of :data:`FRAME_POINTS` frame stations on the centreline, both axle centres,
    the cab at the seat station, the seat frame, the cushion and the driver's segments (the
    pitch-plane model's through its acceleration outputs: for an undamped mode a = −ω² u), plus
    the left-right antisymmetric vertical motion of the rails at those stations and of the axle
    ends (zero in the planar model, so a MuJoCo mode that also twists the frame or rolls an axle
    resembles a planar shape less) — and labelled by kinetic energy: the MuJoCo mode by
    :class:`EnergySplit`, the pitch-plane mode by its DOFs' energy (:func:`analytic_group`).

    The pitch-plane modes below ``f_max`` are paired one-to-one with the mostly symmetric MuJoCo
    modes (left-right symmetric share ≥ ``min_symmetric``) so that the total score is largest
    (``scipy.optimize.linear_sum_assignment``), the score being the MAC, times ``label_weight``
    where the two labels differ: a partner must look alike *and* move the same bodies — not the
    next mode in frequency order.  MuJoCo modes within ``cluster`` (relative) of each other are
    near-coincident: any small asymmetry (seat and fuel tank off the centre line) mixes them
    arbitrarily — the 2.22 and 2.23 Hz modes are each part cab bounce, part frame torsion — so
    a pitch-plane shape is compared with their common subspace (MAC = |P u|²/|u|², P its
    orthogonal projector), and the partner is the combination of the cluster's modes that best
    reproduces it (least squares), with its Rayleigh-quotient frequency and its own label.  A
    pair with MAC < ``min_mac`` is reported unmatched (MuJoCo frequency NaN).

    Returns
    -------
    list of ModePair
        Ascending in the analytic frequency.
    """
    import scipy.linalg
    from scipy.optimize import linear_sum_assignment

    from truckride.flex_chassis.mjcf_frame import segment_at
    from truckride.modal.pitch_plane import build_pitch_plane
    from truckride.params import load_params
    from truckride.truck.linearize import normal_modes, point_jacobian

    p = load_params(params)
    pts = _shared_points(p)
    # a trailer on the fifth wheel's plate spring, as the MuJoCo builder hitches it (not a rigid pin)
    kw = {"coupling": p.trailers[0].coupling.vertical_stiffness} if p.trailers else {}
    model = build_pitch_plane(p, n_frame_modes, frame_points={n: x for n, x in pts}, **kw)
    names = [f"frame_{n}_acc" for n, _ in pts] + [f"{a.name}_axle_acc" for a in p.axles]
    if p.cab is not None:
        names.append("cab_floor_acc")
    names += ["seat_frame_acc", "seat_acc"] + [f"{s}_acc" for s in model.meta["driver_segments"]]
    n = len(model.dofs)
    w2, V = scipy.linalg.eigh(model.K, model.M)
    Cacc = model.C[model.output_index(names), :n]
    # analytic shapes in the shared coordinates: u = −(C_acc v)/ω² (undamped: M⁻¹K v = ω² v)
    keep = [k for k in range(n) if 0.05 < np.sqrt(max(w2[k], 0.0)) / (2 * np.pi) <= f_max]
    ana_f = np.sqrt(w2[keep]) / (2 * np.pi)
    n_anti = len(pts) + len(p.axles)
    ana_u = np.vstack([-(Cacc @ V[:, keep]) / w2[keep], np.zeros((n_anti, len(keep)))])
    ana_dof, ana_lab = [], []
    for k in keep:
        e = V[:, k] * (model.M @ V[:, k])  # kinetic energy per DOF (sums to vᵀMv)
        ana_dof.append(model.dofs[int(np.argmax(e))])
        g = {}
        trailers = [t.name for t in p.trailers]
        for dof, x in zip(model.dofs, e, strict=True):
            grp = analytic_group(dof, trailers)
            g[grp] = g.get(grp, 0.0) + x
        ana_lab.append(max(g, key=g.get))

    ts, m, d, free = _static_truck(p, options)
    nm = normal_modes(m, d, free)
    split = EnergySplit(m, d)
    x0 = float(d.xpos[m.body("frame_seg00").id][0])  # world x of the frame front

    def frame_of(name):
        """(body prefix, segment edges, world x and z of the frame front, half rail spacing) of the
        frame a shared point lies on: a trailer's for ``<trailer>_p<k>``, else the lead's."""
        for t in p.trailers:
            if name.startswith(f"{t.name}_"):
                fb = ts.frames[t.name]
                front = d.xpos[m.body(f"{t.name}_seg00").id]
                return t.name, fb.edges, float(front[0]) + float(fb.edges[0]), float(front[2]), \
                    t.frame.rail_spacing / 2
        return "frame", ts.edges, x0, z_frame, p.frame.rail_spacing / 2

    # rows of J_z: frame centreline points (x = x_front − station) and the rails beside them
    z_frame = float(d.xpos[m.body("frame_seg00").id][2])
    rows, rows_l, rows_r = [], [], []
    for name, st in pts:
        pre, edges, xf, zf, s_half = frame_of(name)
        b = m.body(f"{pre}_seg{segment_at(edges, st):02d}").id
        rows.append(point_jacobian(m, d, b, [xf - st, 0.0, zf])[0])
        rows_l.append(point_jacobian(m, d, b, [xf - st, s_half, zf])[0])
        rows_r.append(point_jacobian(m, d, b, [xf - st, -s_half, zf])[0])
    for a in p.axles:
        b = m.body(f"axle_{a.name}").id
        rows.append(point_jacobian(m, d, b, d.xpos[b])[0])
        for side, out in ((1.0, rows_l), (-1.0, rows_r)):
            out.append(point_jacobian(m, d, b, d.xpos[b] + np.array([0.0, side * a.track_width / 2, 0.0]))[0])
    if p.cab is not None:
        b = m.body("cab").id
        rows.append(point_jacobian(m, d, b, [x0 - p.seat.x, float(d.xpos[b][1]), float(d.xpos[b][2])])[0])
    for nmb in ["seat", "seat_cushion"] + list(model.meta["driver_segments"]):
        try:  # a 7-DOF driver's segment is a body; the multibody occupant's outputs are its sites
            b = m.body(nmb).id
            at = d.xpos[b]
        except KeyError:
            sid = m.site(f"{nmb}_imu").id
            b, at = int(m.site_bodyid[sid]), d.site_xpos[sid]
        rows.append(point_jacobian(m, d, b, at)[0])
    J, JL, JR = np.array(rows), np.array(rows_l), np.array(rows_r)
    JA = 0.5 * (JL - JR)  # antisymmetric: half the left-right difference (roll, torsion)
    mj_k, mj_f, mj_u, mj_sym = [], [], [], []
    for k, f in enumerate(nm.frequency):
        if f < 0.05 or f > 1.5 * f_max:
            continue
        v = nm.shapes[:, k]
        c, sym, anti = J @ v, 0.5 * (JL @ v + JR @ v), JA @ v
        e_sym = c @ c + sym @ sym
        mj_k.append(k)
        mj_f.append(float(f))
        mj_u.append(np.concatenate([c, anti]))
        mj_sym.append(float(e_sym / max(e_sym + anti @ anti, 1e-300)))
    cands = [i for i in range(len(mj_f)) if mj_sym[i] >= min_symmetric]
    if not cands:
        return []

    def partner(u, i):
        """(MAC, shape, frequency) of the MuJoCo mode i — or of the combination of i's cluster that
        best reproduces the analytic shape u."""
        cl = [j for j in range(len(mj_f)) if abs(mj_f[j] / mj_f[i] - 1) < cluster]
        U = np.column_stack([mj_u[j] for j in cl])
        c = np.linalg.lstsq(U, u, rcond=None)[0] if len(cl) > 1 else np.ones(1)
        c = c / np.linalg.norm(c)
        fit = U @ c
        mac_ = float((fit @ u) ** 2 / ((fit @ fit) * (u @ u)))
        phi = nm.shapes[:, [mj_k[j] for j in cl]] @ c  # mass-normalised modes: Rayleigh quotient Σc²ω²
        f = float(np.sqrt(np.sum(c**2 * np.array([mj_f[j] for j in cl]) ** 2)))
        return mac_, phi, f

    info = [[partner(ana_u[:, j], i) for i in cands] for j in range(len(keep))]
    labels = [[split.label(x[1]) for x in row] for row in info]
    W = np.array([[x[0] for x in row] for row in info])
    agree = np.array([[lab[0] == ana_lab[j] for lab in row] for j, row in enumerate(labels)])
    rows_j, cols_i = linear_sum_assignment(-(W * np.where(agree, 1.0, label_weight)))
    out = []
    for j, ci in sorted(zip(rows_j, cols_i, strict=True)):
        best = cands[ci]
        if W[j, ci] < min_mac:  # no MuJoCo counterpart of this shape
            out.append(ModePair(float(ana_f[j]), float("nan"), float("nan"), float(W[j, ci]), ana_dof[j], "-",
                                float("nan"), analytic_label=ana_lab[j]))
            continue
        f_mj = info[j][ci][2]
        lab, share = labels[j][ci][0], labels[j][ci][1]
        out.append(ModePair(analytic_hz=float(ana_f[j]), mujoco_hz=f_mj, error=f_mj / float(ana_f[j]) - 1,
                            mac=float(W[j, ci]), analytic_dof=ana_dof[j], mujoco_label=lab,
                            symmetric_share=mj_sym[best], analytic_label=ana_lab[j], mujoco_share=float(share),
                            label_agrees=bool(agree[j, ci])))
    return out
