"""Linearise a MuJoCo model about a static state: mass and stiffness matrices, normal modes.

The modes solve the generalised eigenproblem ``K φ = ω² M φ`` with ``M`` from ``mj_fullM``
and ``K = −∂f/∂q`` by central finite differences of the smooth generalised force

    f(q) = qfrc_passive + qfrc_actuator − qfrc_bias                         (1)

at the state's velocity (constraint forces — e.g. leaf friction — are left out: the
linearisation is of the friction-free, elastic system).  Damping is not part of the
eigenproblem; :func:`damping_matrix` gives ``C = −∂f/∂q̇`` for a damped analysis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckride.errors import InputError

__all__ = ["generalized_force", "mass_matrix", "stiffness_matrix", "damping_matrix", "NormalModes",
           "normal_modes", "point_jacobian", "mac"]


def generalized_force(m, d, out: np.ndarray | None = None) -> np.ndarray:
    """f = qfrc_passive + qfrc_actuator − qfrc_bias at the current state (runs ``mj_forward``) [N, N·m]."""
    import mujoco

    mujoco.mj_forward(m, d)
    f = np.empty(m.nv) if out is None else out
    np.subtract(d.qfrc_passive + d.qfrc_actuator, d.qfrc_bias, out=f)
    return f


def mass_matrix(m, d) -> np.ndarray:
    """Dense joint-space inertia matrix M(q) [kg, kg·m, kg·m²]."""
    import mujoco

    mujoco.mj_forward(m, d)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    return M


def _perturbed(m, d, fun, dofs, eps, which):
    import mujoco

    q0, v0 = d.qpos.copy(), d.qvel.copy()
    J = np.zeros((m.nv, len(dofs)))
    dq = np.zeros(m.nv)
    for col, k in enumerate(dofs):
        for sgn in (1.0, -1.0):
            d.qpos[:], d.qvel[:] = q0, v0
            if which == "q":
                dq[:] = 0.0
                dq[k] = sgn * eps
                mujoco.mj_integratePos(m, d.qpos, dq, 1.0)
            else:
                d.qvel[k] += sgn * eps
            J[:, col] += sgn * fun(m, d)
        J[:, col] /= 2 * eps
    d.qpos[:], d.qvel[:] = q0, v0
    mujoco.mj_forward(m, d)
    return J


def stiffness_matrix(m, d, dofs=None, eps: float = 1e-6) -> np.ndarray:
    """K = −∂f/∂q (eq. 1) by central differences over ``dofs`` (default all) [N/m, N·m/rad].

    Returns the square block ``K[dofs][:, dofs]``.
    """
    dofs = np.arange(m.nv) if dofs is None else np.asarray(dofs, dtype=int)
    J = _perturbed(m, d, generalized_force, dofs, eps, "q")
    return -J[dofs]


def damping_matrix(m, d, dofs=None, eps: float = 1e-6) -> np.ndarray:
    """C = −∂f/∂q̇ by central differences over ``dofs`` (default all) [N·s/m, N·m·s/rad]."""
    dofs = np.arange(m.nv) if dofs is None else np.asarray(dofs, dtype=int)
    J = _perturbed(m, d, generalized_force, dofs, eps, "v")
    return -J[dofs]


@dataclass
class NormalModes:
    """Undamped normal modes of a linearised model.

    Attributes
    ----------
    frequency : ndarray, shape (k,)
        Natural frequencies [Hz], ascending (rigid-body modes ≈ 0).
    shapes : ndarray, shape (nv, k)
        Mode shapes in generalised coordinates (zero on the dofs held fixed), mass-normalised.
    dofs : ndarray
        The free dofs used.
    """

    frequency: np.ndarray
    shapes: np.ndarray
    dofs: np.ndarray


def normal_modes(m, d, dofs=None, eps: float = 1e-6) -> NormalModes:
    """Solve ``K φ = ω² M φ`` on ``dofs`` (the others held fixed) at the current state.

    Parameters
    ----------
    m, d : mujoco.MjModel, mujoco.MjData
        The state to linearise about (a static equilibrium, or any state for the bare frame
        without gravity).
    dofs : array of int, optional
        Free dofs (default all).
    eps : float
        Finite-difference step [m or rad].
    """
    dofs = np.arange(m.nv) if dofs is None else np.asarray(dofs, dtype=int)
    if dofs.size == 0:
        raise InputError("normal_modes needs at least one free dof")
    M = mass_matrix(m, d)[np.ix_(dofs, dofs)]
    K = stiffness_matrix(m, d, dofs, eps)
    K = 0.5 * (K + K.T)  # symmetric up to finite-difference round-off
    import scipy.linalg  # here: the static solve imports this module, not the eigensolver

    w2, phi = scipy.linalg.eigh(K, M)
    order = np.argsort(w2)
    w2, phi = w2[order], phi[:, order]
    shapes = np.zeros((m.nv, dofs.size))
    shapes[dofs] = phi
    return NormalModes(frequency=np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi), shapes=shapes, dofs=dofs)


def point_jacobian(m, d, body_id: int, point, rows=(2,)) -> np.ndarray:
    """Rows of the translational Jacobian of a world point fixed to ``body_id`` (default z)."""
    import mujoco

    jacp = np.zeros((3, m.nv))
    mujoco.mj_jac(m, d, jacp, None, np.asarray(point, dtype=float), body_id)
    return jacp[list(rows)]


def mac(a: np.ndarray, b: np.ndarray) -> float:
    """Modal assurance criterion |aᵀb|² / ((aᵀa)(bᵀb)) of two real shape vectors (1 = same shape)."""
    a, b = np.ravel(a), np.ravel(b)
    return float(np.dot(a, b) ** 2 / (np.dot(a, a) * np.dot(b, b)))
