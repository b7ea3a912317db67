"""The set-up's stateful parts between MuJoCo steps: load-scaled tire springs and Fancher leaves.

Each component finds its rows in the compiled model once, is set to the static state by
:meth:`begin` after every equilibrium solve, and applies its law of :mod:`truckride.truck.kernels`
to one truck's arrays by :meth:`step` (the Python engines; the compiled kernel takes the arrays of
:meth:`LoadScaledSprings.pack` and :attr:`FancherLeaves.constants` and inlines the same law).
"""

from __future__ import annotations

import numpy as np

from truckride.errors import InputError

__all__ = ["LoadScaledSprings", "FancherLeaves"]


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

    Attributes
    ----------
    constants : tuple of ndarray
        Per corner F_c0 [N], k/W [1/m], β [m] (eq. 2).
    leaf_ids, fric_act : ndarray of intp
        Leaf tendons and their friction motors.
    lcoef : ndarray, shape (n_corners, nv)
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

        if fric_act.size != len(corners):
            raise InputError("Fancher leaf friction on some axles only; give every axle the same friction_model")
        sus = {a.name: a.suspension for a in params.axles}
        s_of = [sus[c.rsplit("_", 1)[0]] for c in corners]
        W = {c: leaf_rate[c] * -2.0 * leaf_rest[c] for c in corners}
        self.constants = (np.array([0.5 * s.friction_force for s in s_of]),
                          np.array([leaf_rate[c] / max(W[c] / 2.0, 1e-9) for c in corners]),
                          np.array([s.friction_beta for s in s_of]))
        self.leaf_ids, self.fric_act = leaf_ids, fric_act
        lcoef = np.zeros((len(corners), m.nv))
        for k, t in enumerate(leaf_ids):
            for w in range(int(m.tendon_adr[t]), int(m.tendon_adr[t] + m.tendon_num[t])):
                if m.wrap_type[w] == mujoco.mjtWrap.mjWRAP_JOINT:
                    lcoef[k, int(m.jnt_dofadr[m.wrap_objid[w]])] += float(m.wrap_prm[w])
        self.lcoef, self.h = np.ascontiguousarray(lcoef), float(m.opt.timestep)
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
