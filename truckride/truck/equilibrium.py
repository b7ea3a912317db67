"""Static equilibrium of the truck on the road: Newton's method on the generalised forces.

A run starts from rest on the road (not dropped onto it): the root position, frame bending and
twist, axles, cab, seat and driver are solved so that the smooth generalised force

    f(q) = qfrc_passive + qfrc_actuator − qfrc_bias = 0                          (1)

on every dof but the driven ``truck_x`` (constraint forces — leaf friction — excluded, so the
leaves start in their friction-free elastic position).  Newton's step uses ``K = −∂f/∂q`` by
central differences; the tire controls are refreshed from the road under the hubs before each
evaluation (the hubs move with pitch).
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
        if K is None or it % 4 == 0:
            K = stiffness_matrix(m, d, free, eps)
        dq = np.zeros(m.nv)
        dq[free] = np.linalg.solve(K, f[free])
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
