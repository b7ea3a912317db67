"""Static equilibrium of the truck on the road: Newton's method on the generalised forces.

A run starts from rest on the road (not dropped onto it): the root position, frame bending and
twist, axles, cab, seat and driver are solved so that the smooth generalised force

    f(q) = qfrc_passive + qfrc_actuator − qfrc_bias = 0                          (1)

on every dof but the driven ``truck_x`` (constraint forces — leaf friction — excluded, so the
leaves start in their friction-free elastic position).  Newton's step uses ``K = −∂f/∂q`` by
central differences; the tire controls are refreshed from the road under the hubs before each
evaluation (the hubs move with pitch).  ``K`` is refreshed every fourth step; where that
quasi-Newton iteration diverges (a long combination whose many axles stand on a rough road's start:
``K`` changes fast), the solve starts again from the same state with a fresh ``K`` every step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckride.errors import UnstableSimulationError
from truckride.truck.linearize import generalized_force, stiffness_matrix

__all__ = ["EquilibriumResult", "solve_equilibrium", "static_truck"]


@dataclass
class EquilibriumResult:
    """Iterations used and the final residual ``max |f|`` over the free dofs [N or N·m]."""

    iterations: int
    residual: float


#: [m, rad] a Newton step beyond this in any dof is divergence: the static solve moves millimetres on a
#: smooth road and up to ~0.7 m or rad from the drawn geometry onto a class H road's start
#: (tests/core/test_range_checks.py); a diverging one grows by orders of magnitude per step
MAX_STEP = 20.0


def solve_equilibrium(m, d, free_dofs, update_ctrl=None, *, tol: float = 1e-3, max_iter: int = 30,
                      eps: float = 1e-6) -> EquilibriumResult:
    """Move ``d.qpos`` on ``free_dofs`` to the static equilibrium (eq. 1), in place.

    Parameters
    ----------
    m, d : mujoco.MjModel, mujoco.MjData
        ``d.qvel`` is kept (e.g. the forward speed on ``truck_x``).
    free_dofs : array of int
    update_ctrl : callable(d), optional
        Refresh controls that depend on the configuration (the road followers).
    tol : float
        Residual tolerance [N, N·m].

    Raises
    ------
    UnstableSimulationError
        No equilibrium found (e.g. a tire lifted off under its static load).
    """
    # the state a restart begins from: controls may be set from the forces of the last evaluation
    start = (d.qpos.copy(), d.ctrl.copy(), d.actuator_force.copy())
    try:
        out = _newton(m, d, free_dofs, update_ctrl, tol=tol, max_iter=max_iter, eps=eps, refresh=4)
        if np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.ctrl)):
            return out
    except (UnstableSimulationError, np.linalg.LinAlgError):
        pass
    # the quasi-Newton iteration (K refreshed every 4th step) can diverge where the road under many
    # axles makes K change fast (a long combination on a rough road's start): start again with a
    # fresh K at every step
    d.qpos[:], d.ctrl[:], d.actuator_force[:] = start
    d.warning.number[:] = 0  # the diverged attempt's warnings are not the run's
    d.warning.lastinfo[:] = 0
    return _newton(m, d, free_dofs, update_ctrl, tol=tol, max_iter=max_iter, eps=eps, refresh=1)


def _newton(m, d, free_dofs, update_ctrl, *, tol, max_iter, eps, refresh) -> EquilibriumResult:
    """Newton's method on eq. 1 with ``K`` refreshed every ``refresh`` steps (module docstring)."""
    import mujoco

    free = np.asarray(free_dofs, dtype=int)
    f = np.empty(m.nv)
    K = None
    res = np.inf
    for it in range(1, max_iter + 1):
        if update_ctrl is not None:
            mujoco.mj_kinematics(m, d)
            update_ctrl(d)
        generalized_force(m, d, f)
        res = float(np.max(np.abs(f[free])))
        if res < tol:
            return EquilibriumResult(it - 1, res)
        if K is None or it % refresh == 0:
            K = stiffness_matrix(m, d, free, eps)
        dq = np.zeros(m.nv)
        dq[free] = np.linalg.solve(K, f[free])
        if not np.max(np.abs(dq)) < MAX_STEP:  # diverging (or NaN): stop before MuJoCo sees it
            raise UnstableSimulationError(f"Newton step of {np.max(np.abs(dq)):.3g} m or rad: diverging")
        mujoco.mj_integratePos(m, d.qpos, dq, 1.0)
    raise UnstableSimulationError(
        f"no static equilibrium after {max_iter} Newton steps (residual {res:.3g}); "
        "check that every tire carries load and the springs can hold the weight"
    )


def static_truck(params, options=None, *, speed: float | None = None):
    """The truck built for ``params`` at static equilibrium on a flat road at rest.

    ``speed`` [m/s]: built rolling at that speed (its contact patches slip against C/V:
    :func:`truckride.truck.builder.build_truck_spec`), ``truck_x`` and the rolling frame moving at
    it; the statics are the same.

    Returns
    -------
    ts : TruckSpec
    m, d : mujoco.MjModel, mujoco.MjData
        Compiled model and its data at equilibrium.
    free : ndarray
        Every dof but ``truck_x`` and the rolling frame's ``rolling_frame_x``.
    """
    import mujoco

    from truckride.truck.builder import build_truck_spec
    from truckride.truck.tires import RoadFollower

    ts = build_truck_spec(params, options, speed=speed)
    m = ts.compile()
    d = mujoco.MjData(m)
    rf = RoadFollower(m, ts.corners, ts.tire_free_radius)
    held = [int(m.joint(j).dofadr[0]) for j in ("truck_x", "rolling_frame_x")
            if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) >= 0]
    if speed is not None:
        d.qvel[held] = float(speed)
    free = np.array([i for i in range(m.nv) if i not in held])
    solve_equilibrium(m, d, free, rf.update)
    return ts, m, d, free
