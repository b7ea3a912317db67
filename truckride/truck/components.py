"""The set-up's stateful parts between MuJoCo steps: load-scaled tire springs, Fancher leaves, air springs.

Each component finds its rows in the compiled model once, is set to the static state by
:meth:`begin` after every equilibrium solve, and applies its law of :mod:`truckride.truck.kernels`
to one truck's arrays by :meth:`step` (the Python engines; the compiled kernel takes the arrays of
:meth:`LoadScaledSprings.pack`, :attr:`FancherLeaves.constants` and :class:`AirSprings`' and
inlines the same law).
"""

from __future__ import annotations

import numpy as np

from truckride.errors import InputError

__all__ = ["LoadScaledSprings", "FancherLeaves", "AirSprings", "tendon_coefficients"]


def tendon_coefficients(m, tendon_ids) -> np.ndarray:
    """The fixed tendons' joint coefficients, shape (n, nv) [m/unit]: a tendon's length changes by
    Σ_j c_j dq_j (``mj_step`` leaves ``ten_length`` at the step's starting state; the state after
    it is ten_length + h Σ c_j q̇_j)."""
    import mujoco

    lcoef = np.zeros((len(tendon_ids), m.nv))
    for k, t in enumerate(tendon_ids):
        for w in range(int(m.tendon_adr[t]), int(m.tendon_adr[t] + m.tendon_num[t])):
            if m.wrap_type[w] == mujoco.mjtWrap.mjWRAP_JOINT:
                lcoef[k, int(m.jnt_dofadr[m.wrap_objid[w]])] += float(m.wrap_prm[w])
    return np.ascontiguousarray(lcoef)


class LoadScaledSprings:
    """The tire springs whose stiffness follows the vertical load every control period.

    Rows: the lateral carcass springs ``tire_<c>_fy`` (corner order), then the driven tires'
    longitudinal slip springs ``tire_<c>_fxs`` (eq. 3 of
    :func:`truckride.truck.subsystems.tires.add_tire_lateral`).

    Attributes
    ----------
    corner, act, dof, qadr : ndarray of intp
        Per row: corner index, spring actuator, contact-patch dof and qpos address (−1: a standing tire).
    c0 : ndarray
        The patch's slip damping at the static load [N·s/m] (the model's ``dof_damping``).
    cmin : ndarray
        The floor h k [N·s/m] that keeps an unloaded patch stable and under its wheel.
    dmax : ndarray
        The friction limit as a carcass deflection μ F_z0 / k [m], set by :meth:`begin`.
    n_lateral : int
        How many rows are lateral springs.
    """

    def __init__(self, m, corners, tire_act, patch_dof, patch_qadr, friction):
        import mujoco

        def aid(n):
            return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n)

        rows = []
        for i, c in enumerate(corners):
            a = aid(f"tire_{c}_fy")
            if a >= 0:
                rows.append((i, a, int(patch_dof[i]), int(patch_qadr[i])))
        self.n_lateral = len(rows)
        for i, c in enumerate(corners):
            a = aid(f"tire_{c}_fxs")
            if a >= 0:
                j = m.joint(f"tire_slip_{c}_x")
                rows.append((i, a, int(j.dofadr[0]), int(j.qposadr[0])))
        r = np.array(rows, dtype=np.intp).reshape(-1, 4)
        self.corner, self.act, self.dof, self.qadr = (r[:, k].copy() for k in range(4))
        self.c0 = np.array([float(m.dof_damping[i]) if i >= 0 else 0.0 for i in self.dof])
        self.cmin = m.opt.timestep * -m.actuator_biasprm[self.act, 1]
        self.k = -m.actuator_biasprm[self.act, 1].copy()  # carcass stiffness at the static load [N/m]
        self.mu = np.array([friction[c.rsplit("_", 1)[0]] for c in (corners[i] for i in self.corner)])
        self.dmax = np.zeros(len(rows))
        self._tire_act = np.asarray(tire_act, dtype=np.intp)  # the vertical tire actuators, per corner
        self._fz0 = np.zeros(len(corners))
        self._pack = None
        self._hook = None

    @property
    def size(self) -> int:
        """Number of springs (0: the truck has none)."""
        return int(self.act.size)

    @property
    def slip_act(self) -> np.ndarray:
        """The longitudinal slip springs' actuators."""
        return self.act[self.n_lateral:].copy()

    def restore(self, m) -> None:
        """The patches' slip damping in ``m`` back to its static value (a previous run scaled it)."""
        rolling = self.dof >= 0
        m.dof_damping[self.dof[rolling]] = self.c0[rolling]

    def begin(self, fz0) -> None:
        """The static state: the vertical tire loads ``fz0`` [N] per corner (the friction limit
        follows them); :meth:`pack` is rebuilt."""
        self._fz0 = np.asarray(fz0, dtype=float)
        self.dmax = self.mu * self._fz0[self.corner] / self.k
        self._pack = None

    def pack(self):
        """The springs' constants in two arrays, built once per :meth:`begin`: ``idx`` (4, n) vertical
        tire actuators, spring actuators, patch dofs, patch qpos addresses; ``par`` (6, n) F_z0,
        slip damping, its floor, deflection limit and two scratch rows
        (:func:`truckride.truck.kernels.load_scaled_springs`)."""
        if self._pack is None:
            n = self.size
            idx = np.ascontiguousarray(np.stack([self._tire_act[self.corner], self.act,
                                                 self.dof, self.qadr]).reshape(4, n), dtype=np.intp)
            par = np.ascontiguousarray(np.stack([self._fz0[self.corner], self.c0, self.cmin, self.dmax, np.zeros(n),
                                                 np.zeros(n)]).reshape(6, n))
            self._pack = (idx, par)
        return self._pack

    def step(self, actuator_force, actuator_length, ctrl, qpos, dof_damping) -> None:
        """The law on one truck's arrays (its mjData's, or a batch's bound rows with its model's
        ``dof_damping``): :func:`truckride.truck.kernels.load_scaled_springs`, numba-compiled on
        first use (its arrays packed into two keep numba's dispatch short)."""
        if self._hook is None:
            from truckride.truck.kernels import compiled, load_scaled_springs

            self._hook = compiled(load_scaled_springs)
        idx, par = self.pack()
        self._hook(actuator_force, ctrl, dof_damping, actuator_length, qpos, idx, par)


class FancherLeaves:
    """The Fancher leaves' friction (:mod:`truckride.leaf_friction`, eq. 1–2): motors
    ``leaf_<c>_fric`` updated after every physics step.

    Rows: the steel-leaf corners (every corner of a truck without air springs; an air-sprung
    axle's corners have no leaf friction and no row).

    Attributes
    ----------
    rows : ndarray of intp
        The rows' corners (indices into the set-up's corners).
    constants : tuple of ndarray
        Per row F_c0 [N], k/W [1/m], β [m] (eq. 2).
    leaf_ids, fric_act : ndarray of intp
        Leaf tendons and their friction motors, per row.
    lcoef : ndarray, shape (n_rows, nv)
        The leaf tendons' joint coefficients: the leaves' length in the state after a step is
        ten_length + h Σ c_j q̇_j (``mj_step`` leaves ten_length at the step's starting state).
    h : float
        Physics step [s].
    state : tuple of ndarray
        (g, δ_prev, L0, δ) set by :meth:`begin`: friction parts [N], last compression [m], leaf
        lengths at equilibrium [m], scratch.
    """

    def __init__(self, m, params, corners, leaf_ids, fric_act, leaf_rate, leaf_rest):
        import mujoco

        # the Fancher corners: every steel leaf's (air-sprung corners have no leaf friction)
        air = {a.name for a in params.axles if getattr(a, "is_air", False)}
        has = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"leaf_{c}_fric") >= 0 for c in corners]
        if fric_act.size != sum(has) or any(not h and c.rsplit("_", 1)[0] not in air
                                            for c, h in zip(corners, has, strict=True)):
            raise InputError("Fancher leaf friction on some axles only; give every steel-leaf axle the same "
                             "friction_model")
        #: the corners (indices into ``corners``) of the rows: all of them on a truck of steel leaves
        self.rows = np.array([i for i, h in enumerate(has) if h], dtype=np.intp)
        corners = [corners[i] for i in self.rows]
        leaf_ids = np.ascontiguousarray(np.asarray(leaf_ids)[self.rows], dtype=np.intp)
        sus = {a.name: a.suspension for a in params.axles}
        s_of = [sus[c.rsplit("_", 1)[0]] for c in corners]
        W = {c: leaf_rate[c] * -2.0 * leaf_rest[c] for c in corners}
        self.constants = (np.array([0.5 * s.friction_force for s in s_of]),
                          np.array([leaf_rate[c] / max(W[c] / 2.0, 1e-9) for c in corners]),
                          np.array([s.friction_beta for s in s_of]))
        self.leaf_ids, self.fric_act = leaf_ids, fric_act
        self.lcoef, self.h = tendon_coefficients(m, leaf_ids), float(m.opt.timestep)
        self.state = None
        self._hook = None

    def begin(self, ten_length) -> None:
        """The friction state at the equilibrium now (no friction, compression measured from here)."""
        nc = self.leaf_ids.size
        self.state = (np.zeros(nc), np.zeros(nc), ten_length[self.leaf_ids].copy(), np.zeros(nc))

    def step(self, ten_length, ctrl, qvel) -> None:
        """After one physics step, on one truck's arrays: :func:`truckride.truck.kernels.fancher_leaves`
        (numba-compiled on first use) from :meth:`begin`'s state into the motors' ``ctrl``."""
        if self._hook is None:
            from truckride.truck.kernels import compiled, fancher_leaves

            self._hook = compiled(fancher_leaves)
        g, dp, L0, dn = self.state
        fc0, kw, beta = self.constants
        self._hook(ten_length, qvel, self.lcoef, self.h, self.leaf_ids, L0, g, dp, dn, fc0, kw, beta, ctrl,
                   self.fric_act)


class AirSprings:
    """The air-sprung corners' gas (:mod:`truckride.suspension.air_spring`): bag motors ``air_<c>``
    updated after every physics step by :func:`truckride.truck.kernels.air_springs`.

    One row per air-sprung corner (corner order): the ``bags_per_side`` bags of that side as one
    chamber (:meth:`truckride.params.AirSpringParams.packed` with ``bags``; each bag with its own
    reservoir, pipe and levelling valve, the valve's flow per bag).  The compression x of the law is
    measured from the equilibrium of :meth:`begin`: the ride (design) height is the static height
    the levelling valve holds.  An air bogie (``VehicleParams.bogies`` of kind ``air``) joins its
    two axles' corners on each side into one chamber (:data:`pairs`; a connecting pipe of unbounded
    conductance: one pressure after every step, eq. (11) of the law), each corner keeping its own
    reservoir and valve.

    Attributes
    ----------
    rows : ndarray of intp
        The rows' corners (indices into the set-up's corners).
    ten_ids, act : ndarray of intp
        Their tendons ``leaf_<c>`` and bag motors ``air_<c>``.
    k, rest : ndarray
        The tendons' linear rates [N/m] and rest lengths [m] (the model's).
    P : ndarray, shape (n, N_PACKED)
        The packed law per row, referenced to the design pressure.
    pairs : ndarray of intp, shape (n_pairs, 2)
        Rows whose bags share one pressure.
    lcoef : ndarray, shape (n, nv)
        The tendons' joint coefficients.
    h : float
        Physics step [s].
    state : tuple of ndarray
        ``(L0, F0, gas, x, force)`` set by :meth:`begin`: tendon lengths [m] and spring forces [N]
        at equilibrium, the gas (m_b, m_r, t_out) per row, and the last step's compressions [m]
        and motor controls [N].
    """

    def __init__(self, m, params, corners):
        import mujoco

        by = {a.name: a for a in params.axles}
        rows = [i for i, c in enumerate(corners) if getattr(by[c.rsplit("_", 1)[0]], "is_air", False)]
        self.rows = np.array(rows, dtype=np.intp)
        names = [corners[i] for i in rows]
        self.ten_ids = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, f"leaf_{c}") for c in names],
                                dtype=np.intp)
        self.act = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"air_{c}") for c in names],
                            dtype=np.intp)
        if np.any(self.act < 0) or np.any(self.ten_ids < 0):
            raise InputError("an air-sprung corner has no bag motor air_<corner>; build the truck with "
                             "truckride.truck.builder (subsystems.air.add_air_spring)")
        self.k = m.tendon_stiffness[self.ten_ids].copy()
        self.rest = m.tendon_lengthspring[self.ten_ids, 0].copy()
        P = []
        for c in names:
            a = by[c.rsplit("_", 1)[0]]
            P.append(a.air_spring.packed(a.levelling_valve, bags=a.bags_per_side))
        self.P = np.ascontiguousarray(np.array(P, dtype=float).reshape(len(names), -1))
        row_of = {c: r for r, c in enumerate(names)}
        pairs = []
        for b in getattr(params, "bogies", ()):
            if b.kind != "air":
                continue
            a1, a2 = b.axles
            if by[a1].air_spring.polytropic_index != by[a2].air_spring.polytropic_index:
                raise InputError(f"air bogie {a1}/{a2}: polytropic_index {by[a1].air_spring.polytropic_index:g} and "
                                 f"{by[a2].air_spring.polytropic_index:g} differ; allowed: one index for bags sharing "
                                 "one chamber")
            for c in corners:
                ax, side = c.rsplit("_", 1)
                if ax == a1:
                    pairs.append((row_of[c], row_of[f"{a2}_{side}"]))
        self.pairs = np.array(pairs, dtype=np.intp).reshape(-1, 2)
        self.lcoef, self.h = tendon_coefficients(m, self.ten_ids), float(m.opt.timestep)
        self.state = None
        self._hook = None

    @property
    def size(self) -> int:
        """Number of air-sprung corners."""
        return int(self.rows.size)

    def begin(self, ten_length) -> None:
        """The static state: the equilibrium's tendon lengths ℓ0 and spring forces F0 = k (ℓ0 − rest)
        [N]; every row's bag and reservoir at one pressure with the bag force (4) equal to F0 at
        x = 0: p = p_atm + F0 / A0 (an air bogie's pair: one pressure (F0_i + F0_j)/(A0_i + A0_j)
        above p_atm, so each carries its area's share — the statics' share, within the linear
        equilibrium's millimetres); the valves' timers 0.

        Raises
        ------
        InputError
            A corner's spring carries no load at equilibrium (no pressure can hold it).
        """
        from truckride.suspension.air_spring import initial_state

        L0 = ten_length[self.ten_ids].copy()
        F0 = self.k * (L0 - self.rest)
        gauge = F0 / self.P[:, 0]  # the force per unit gauge pressure at the ride height: A0
        for i, j in self.pairs:
            gauge[i] = gauge[j] = (F0[i] + F0[j]) / (self.P[i, 0] + self.P[j, 0])
        if not np.all(gauge > 0.0):
            raise InputError(f"an air spring carries {F0.min():.6g} N at equilibrium; allowed: a positive load")
        gas = np.array([initial_state(self.P[r], gauge_pressure=float(gauge[r])) for r in range(self.size)],
                       dtype=float).reshape(self.size, 3)
        self.state = (L0, F0, np.ascontiguousarray(gas), np.zeros(self.size), np.zeros(self.size))

    def step(self, ten_length, ctrl, qvel) -> None:
        """After one physics step, on one truck's arrays: :func:`truckride.truck.kernels.air_springs`
        (numba-compiled on first use) from :meth:`begin`'s state into the bag motors' ``ctrl``."""
        if self._hook is None:
            from truckride.truck.kernels import air_springs, compiled

            self._hook = compiled(air_springs)
        L0, F0, gas, x, force = self.state
        self._hook(ten_length, qvel, self.lcoef, self.h, self.ten_ids, L0, self.k, F0, gas, self.P, self.pairs, ctrl,
                   self.act, x, force)

    def pressures(self) -> np.ndarray:
        """Gauge pressure of each row's bag now [Pa] (from :attr:`state`: the last step's gas and
        compression)."""
        from truckride.suspension.air_spring import packed_pressure

        L0, F0, gas, x, force = self.state
        return np.array([packed_pressure(gas[r, 0], x[r], self.P[r]) - self.P[r, 9] for r in range(self.size)])
