"""The truck's per-step physics between MuJoCo steps: one definition each, for every engine.

Four laws act on the model's state between ``mj_step`` calls, because MuJoCo has no element for
them: the Fancher leaves' friction (:mod:`truckride.leaf_friction`, eq. 1), the air springs' gas
(:mod:`truckride.suspension.air_spring`: :func:`air_springs`), and the tire
springs whose stiffness follows the vertical load — the lateral carcass springs and the driven
axles' longitudinal slip springs (:func:`truckride.truck.subsystems.tires.add_tire_lateral`,
:func:`~truckride.truck.subsystems.tires.add_tire_slip`, eq. 3), with their friction limit.

Each is written here once, as plain loops on arrays (:func:`fancher_update`, :func:`lateral_update`,
:func:`slide_patches`) and as the one-call hook an engine applies to one truck
(:func:`fancher_leaves` and :func:`air_springs` after every physics step, :func:`load_scaled_springs` after every control
period).  ``numba.extending.register_jitable`` makes the same functions callable from the compiled
engine's kernel (:mod:`truckride.truck.engines.compiled`, which inlines them) and, through
:func:`compiled`, from Python (:class:`truckride.truck.setup.TruckSetup`'s components, the Python
loop and the batch loop): the arithmetic exists once, so every engine computes the same numbers.
Without numba the plain functions run as they are.

This module imports nothing above :mod:`truckride.truck.subsystems` (and the gas law of
:mod:`truckride.suspension.air_spring`): the set-up and every engine import it, it imports none of
them.
"""

from __future__ import annotations

import functools
import math

from truckride.suspension import air_spring as _air
from truckride.truck.subsystems.tires import LOAD_RATIO_MAX

try:
    from numba.extending import register_jitable
except ImportError:  # pragma: no cover - numba is a dependency

    def register_jitable(fn):
        return fn


__all__ = ["fancher_update", "lateral_update", "slide_patches", "fancher_leaves", "load_scaled_springs",
           "air_springs", "compiled"]

# the gas law of truckride.suspension.air_spring, callable from numba code (registered in place)
_air.register_jitable_kernels()
air_spring_step, equalise_bags = _air.air_spring_step, _air.equalise_bags

try:  # numba's cache of this module's `compiled` functions must follow the gas law's source too
    from truckride._jit import refresh_cache

    refresh_cache(__file__, [_air.__file__])
except ImportError:  # pragma: no cover
    pass


@register_jitable
def fancher_update(g, d_prev, d, fc0, kw, beta, out):
    """One step of the Fancher law (eq. 1 of :mod:`truckride.leaf_friction`) for every corner:
    friction parts ``g`` [N] at compressions ``d_prev`` → ``out`` at ``d`` [m] (``out`` may be ``g``).

    With the band F_c(δ) = max(F_c0 (1 + (k/W) δ), 0) (eq. 2) and a step Δ = δ − δ_prev,
    g ← F_c(δ) + (g − F_c(δ_prev)) e^(−Δ/β) on loading (Δ > 0) and
    g ← −F_c(δ) + (g + F_c(δ_prev)) e^(Δ/β) on unloading — Fancher et al. (1980), exact for a
    monotone step.

    Parameters
    ----------
    g, d_prev, d : array of float
        Friction parts [N] and the compressions before and after the step [m].
    fc0, kw, beta : array of float
        Half band at the static load F_c0 [N], its load slope k/W [1/m], the decay length β [m].
    out : array of float
        Receives the new friction parts [N].
    """
    for i in range(g.shape[0]):
        step = d[i] - d_prev[i]
        fc_new = fc0[i] * (1.0 + kw[i] * d[i])
        fc_old = fc0[i] * (1.0 + kw[i] * d_prev[i])
        fc_new = fc_new if fc_new > 0.0 else 0.0
        fc_old = fc_old if fc_old > 0.0 else 0.0
        if step > 0.0:
            out[i] = fc_new + (g[i] - fc_old) * math.exp(-step / beta[i])
        elif step < 0.0:
            out[i] = -fc_new + (g[i] + fc_old) * math.exp(step / beta[i])
        else:
            out[i] = g[i]


@register_jitable
def lateral_update(fz, fz0, c0, cmin, u, c):
    """The load-scaled tire springs' load dependence, per spring, from the vertical tire forces now
    (eq. 3 of :func:`truckride.truck.subsystems.tires.add_tire_lateral`).

    With r = clip(F_z / F_z0, 0, :data:`~truckride.truck.subsystems.tires.LOAD_RATIO_MAX`) the
    carcass spring is scaled, ``u = 1 − r`` (F = S (1 − u)), and a rolling tire's slip damping
    (``c0`` > 0, C/V at the static load) too, ``c = max(c0 r, cmin)`` — carcass and slip stiffness
    both follow the load, so the relaxation length stays; a wheel in the air (r = 0) carries no
    force.  ``c`` is 0 for a standing tire (``c0`` = 0).

    Parameters
    ----------
    fz, fz0 : array of float
        Vertical tire force now and at static equilibrium [N] (``fz0`` > 0).
    c0, cmin : array of float
        Slip damping at the static load and its floor [N·s/m] (0: a standing tire).
    u, c : array of float
        Receive the spring actuators' controls [-] and the patches' damping [N·s/m].
    """
    for i in range(fz.shape[0]):
        r = fz[i] / fz0[i]
        if r < 0.0:
            r = 0.0
        elif r > LOAD_RATIO_MAX:
            r = LOAD_RATIO_MAX
        u[i] = 1.0 - r
        c[i] = max(c0[i] * r, cmin[i]) if c0[i] > 0.0 else 0.0


@register_jitable
def slide_patches(alen, spring_act, patch_qadr, dmax, qpos):
    """Friction limit of the rolling tires: a carcass deflection beyond ``dmax`` = μ F_z0 / k slides
    the contact patch along, so that |F| = r k |Δ| ≤ μ F_z (r = F_z / F_z0 scales both; Δ the spring
    actuator's length ``alen[spring_act]``).  A wheel in the air carries no force and lands with at
    most ``dmax`` deflection (without the limit a patch left where its wheel took off lands far
    aside and kicks the truck).  Springs without a patch (``patch_qadr`` < 0) are left alone."""
    for i in range(spring_act.shape[0]):
        if patch_qadr[i] >= 0:
            e = alen[spring_act[i]]
            if e > dmax[i]:
                qpos[patch_qadr[i]] += e - dmax[i]
            elif e < -dmax[i]:
                qpos[patch_qadr[i]] += e + dmax[i]


@register_jitable
def load_scaled_springs(afrc, ctrl, dof_damping, alen, qpos, idx, par):
    """One truck's load-scaled tire springs after a control period, in one call: :func:`lateral_update`
    from the vertical tire forces, the springs' controls and the rolling patches' damping written,
    then :func:`slide_patches`.

    Parameters
    ----------
    afrc, ctrl, dof_damping, alen, qpos : array of float
        The truck's ``actuator_force``, ``ctrl``, its model's ``dof_damping``, ``actuator_length``
        and ``qpos`` (mjData's arrays or views of them).
    idx : int array, shape (4, n)
        Vertical tire actuators, spring actuators, patch dofs, patch qpos addresses (−1: standing).
    par : float array, shape (6, n)
        F_z0 [N], slip damping [N·s/m], its floor, deflection limit [m], and two scratch rows.
    """
    n = idx.shape[1]
    fz = par[4].copy()
    for i in range(n):
        fz[i] = afrc[idx[0, i]]
    lateral_update(fz, par[0], par[1], par[2], par[4], par[5])
    for i in range(n):
        ctrl[idx[1, i]] = par[4, i]
        if idx[2, i] >= 0:
            dof_damping[idx[2, i]] = par[5, i]
    slide_patches(alen, idx[1], idx[3], par[3], qpos)


@register_jitable
def fancher_leaves(ten_length, qvel, lcoef, h, leaf_ids, L0, g, dp, dn, fc0, kw, beta, ctrl, fric_act):
    """One truck's Fancher leaves after a physics step: compression from ``L0``, :func:`fancher_update`,
    the friction motors' controls.

    ``ten_length`` after ``mj_step`` is still the step's starting length (MuJoCo computes it
    before the position update); the leaves' length in the new state is that plus
    h Σ_j c_j q̇_j (``lcoef`` the fixed tendons' joint coefficients, ``qvel`` the new velocity:
    the position update moves q by h q̇), so the friction acts on the state it was computed from.

    Parameters
    ----------
    ten_length, qvel : array of float
        The truck's ``ten_length`` [m] and ``qvel``.
    lcoef : array, shape (n_leaves, nv)
        The leaf tendons' joint coefficients [m/unit].
    h : float
        Physics step [s].
    leaf_ids, fric_act : int arrays
        Leaf tendons and their friction motors.
    L0 : array of float
        Leaf lengths at equilibrium [m].
    g, dp, dn : array of float
        Friction parts [N], last and new compressions [m] (state, updated in place).
    fc0, kw, beta : array of float
        The law's constants per leaf (:func:`fancher_update`).
    ctrl : array of float
        The truck's ``ctrl``: receives −g at ``fric_act``.
    """
    for i in range(leaf_ids.shape[0]):
        dl = 0.0
        for j in range(qvel.shape[0]):
            dl += lcoef[i, j] * qvel[j]
        dn[i] = ten_length[leaf_ids[i]] + h * dl - L0[i]
    fancher_update(g, dp, dn, fc0, kw, beta, g)
    for i in range(leaf_ids.shape[0]):
        dp[i] = dn[i]
        ctrl[fric_act[i]] = -g[i]


@register_jitable
def air_springs(ten_length, qvel, lcoef, h, ten_ids, L0, k, F0, gas, P, pairs, ctrl, air_act, x, force):
    """One truck's air springs after a physics step: each corner's gas law, the air bogies' shared
    pressure, the bag motors' controls.

    Per corner i (a row: the ``bags_per_side`` bags of one side of an air axle as one chamber,
    :meth:`truckride.params.AirSpringParams.packed`) the compression from the equilibrium in the
    state after the step (as :func:`fancher_leaves`: ``ten_length`` + h Σ_j c_j q̇_j),
    x_i = ℓ_i − ℓ_i0, steps :func:`truckride.suspension.air_spring.air_spring_step` over h (volume,
    pipe to the reservoir, levelling valve); each air bogie pair (i, j) then shares one pressure
    (:func:`~truckride.suspension.air_spring.equalise_bags`, eq. 11); the bag motor's control is the
    nonlinear remainder::

        u_i = F0_i + k_i x_i − F_air,i                                                       (1)

    so that the tendon's linear spring −k_i (ℓ_i − rest_i) = −F0_i − k_i x_i plus u_i is −F_air,i
    along the tendon: the bag pushes axle and frame apart with its gas force.  u_i is 0 at the
    equilibrium (the charge of :meth:`truckride.truck.components.AirSprings.begin`).  Gas
    exchange, valve and equalisation are unconditionally stable; the explicit part is u's
    stiffness, at most the bag-alone rate less k (far inside the step's limit: a few ×1e5 N/m on
    the axle's mass).

    Parameters
    ----------
    ten_length, qvel : array of float
        The truck's ``ten_length`` [m] and ``qvel``.
    lcoef : array, shape (n, nv)
        The corners' tendon joint coefficients [m/unit].
    h : float
        Physics step [s].
    ten_ids, air_act : int arrays, shape (n,)
        The corners' tendons ``leaf_<c>`` and bag motors ``air_<c>``.
    L0, k, F0 : array of float, shape (n,)
        Tendon lengths at equilibrium [m], the tendons' linear rates [N/m], their spring forces at
        equilibrium k (ℓ0 − rest) [N].
    gas : array, shape (n, 3)
        Per corner (m_b [kg], m_r [kg], t_out [s]): the state, updated in place.
    P : array, shape (n, N_PACKED)
        Per corner the packed law (:func:`truckride.suspension.air_spring.pack`).
    pairs : int array, shape (n_pairs, 2)
        Rows whose bags share one pressure (an air bogie's two corners on one side).
    ctrl : array of float
        The truck's ``ctrl``: receives u at ``air_act``.
    x, force : array of float, shape (n,)
        Receive the compressions [m] and the motors' controls u [N] (the force along the tendon).
    """
    for i in range(ten_ids.shape[0]):
        dl = 0.0
        for j in range(qvel.shape[0]):
            dl += lcoef[i, j] * qvel[j]
        x[i] = ten_length[ten_ids[i]] + h * dl - L0[i]
        mb, mr, t_out, f = air_spring_step(gas[i, 0], gas[i, 1], gas[i, 2], x[i], h, P[i])
        gas[i, 0] = mb
        gas[i, 1] = mr
        gas[i, 2] = t_out
        force[i] = f
    for p in range(pairs.shape[0]):
        a, b = pairs[p, 0], pairs[p, 1]
        ma, mb, fa, fb = equalise_bags(gas[a, 0], x[a], P[a], gas[b, 0], x[b], P[b])
        gas[a, 0] = ma
        gas[b, 0] = mb
        force[a] = fa
        force[b] = fb
    for i in range(ten_ids.shape[0]):
        u = F0[i] + k[i] * x[i] - force[i]
        force[i] = u
        ctrl[air_act[i]] = u


@functools.cache
def compiled(fn):
    """``fn`` of this module numba-compiled for Python callers (``cache=True, nogil=True``), once per
    process; ``fn`` itself where numba is missing."""
    try:
        from numba import njit
    except ImportError:  # pragma: no cover - numba is a dependency
        return fn
    return njit(cache=True, nogil=True)(fn)
