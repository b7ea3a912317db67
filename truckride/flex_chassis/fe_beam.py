"""Finite-element free-free beam (Hermite cubic elements): an independent check of the modal models.

Two nodal unknowns (deflection ``w`` [m], slope ``w'`` [rad]) per node, consistent element
mass (translational ``ρA`` and rotary ``ρI``) and stiffness matrices of the Euler–Bernoulli
element, lumped masses and inertias added on the nearest node (the mesh is cut at every item,
see :func:`fe_beam_mesh`). Converges as ``h⁴`` in frequency; 200 elements reproduce the first
modes of a 10 m frame to ~1e-9 relative.

References
----------
.. [1] M. Petyt, *Introduction to Finite Element Vibration Analysis*, 2nd ed., Cambridge, 2010,
   §3.6 (beam element mass and stiffness matrices, rotary inertia matrix eq. 3.104).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from truckride.errors import InputError
from truckride.flex_chassis.assumed_modes import (
    DistributedMass,
    LumpedMass,
    _breaks,
    _check_lumped,
    _points,
    _spread,
)
from truckride.flex_chassis.beam import BeamProperties, _count

__all__ = ["fe_beam_mesh", "fe_beam_matrices", "fe_beam_frequencies"]


def fe_beam_mesh(length: float, n_elements: int, points: Sequence[float] = ()) -> np.ndarray:
    """Node positions [m] with a node on every point of ``points``.

    The frame is cut at the points and each piece gets ``ceil(n_elements · piece / L)`` equal
    elements, so no element is much shorter than the others (a tiny element would make the
    stiffness matrix ill-conditioned: element stiffness grows as ``h⁻³``). Points closer than
    1 % of the nominal element to another point or an end are merged with it.
    """
    n_elements = _count("n_elements", n_elements)
    if n_elements < 1:
        raise InputError(f"n_elements must be >= 1, got {n_elements}")
    h = length / n_elements
    cuts = [0.0]
    for p in sorted(float(x) for x in points):
        if p - cuts[-1] > 0.01 * h and length - p > 0.01 * h:
            cuts.append(p)
    cuts.append(length)
    nodes = [0.0]
    for a, b in zip(cuts[:-1], cuts[1:], strict=True):
        n = max(1, int(np.ceil((b - a) / h - 1e-9)))
        nodes.extend(np.linspace(a, b, n + 1)[1:])
    return np.array(nodes)


def fe_beam_matrices(
    beam: BeamProperties, lumped: Sequence[LumpedMass | DistributedMass] = (), n_elements: int = 200
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Global mass and stiffness matrices; returns ``(M, K, nodes)``, dofs ``[w0, θ0, w1, θ1, …]``.

    Point items add to the nearest node (the mesh has a node at each); a
    :class:`~truckride.flex_chassis.DistributedMass` adds its ``μ`` and ``j`` to the consistent
    mass of the elements it covers (the mesh is cut at its ends)."""
    lumped = _check_lumped(beam, lumped)
    nodes = fe_beam_mesh(beam.length, n_elements, _breaks(lumped))
    n = len(nodes)
    M = np.zeros((2 * n, 2 * n))
    K = np.zeros((2 * n, 2 * n))
    EI = beam.EI
    spread = _spread(lumped)
    for e in range(n - 1):
        h = nodes[e + 1] - nodes[e]
        xm = 0.5 * (nodes[e] + nodes[e + 1])
        # a distributed item adds to ρA and ρI of the elements it covers (the mesh is cut at its ends)
        ra = beam.mass_per_length + sum(d.mass_per_length for d in spread if d.x_start <= xm <= d.x_end)
        ri = beam.rotary_inertia_per_length + sum(d.rotary_inertia_per_length for d in spread
                                                  if d.x_start <= xm <= d.x_end)
        ke = EI / h**3 * np.array(
            [[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
             [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]]
        )
        me = ra * h / 420.0 * np.array(
            [[156, 22 * h, 54, -13 * h], [22 * h, 4 * h * h, 13 * h, -3 * h * h],
             [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h * h, -22 * h, 4 * h * h]]
        )
        if ri > 0.0:
            me = me + ri / (30.0 * h) * np.array(
                [[36, 3 * h, -36, 3 * h], [3 * h, 4 * h * h, -3 * h, -h * h],
                 [-36, -3 * h, 36, -3 * h], [3 * h, -h * h, -3 * h, 4 * h * h]]
            )
        sl = slice(2 * e, 2 * e + 4)
        K[sl, sl] += ke
        M[sl, sl] += me
    for p in _points(lumped):
        i = int(np.argmin(np.abs(nodes - p.x)))
        M[2 * i, 2 * i] += p.mass
        M[2 * i + 1, 2 * i + 1] += p.inertia
    return M, K, nodes


def fe_beam_frequencies(
    beam: BeamProperties, lumped: Sequence[LumpedMass] = (), n_modes: int = 4, n_elements: int = 200
) -> np.ndarray:
    """First ``n_modes`` flexible natural frequencies [Hz] of the FE free-free beam (the two
    rigid-body zero eigenvalues are skipped)."""
    n_modes = _count("n_modes", n_modes)
    M, K, nodes = fe_beam_matrices(beam, lumped, n_elements)
    # slope dofs in units of one element length (θ·h): equilibrates the rows of K and M
    # (rotational terms ~h² smaller) so the Cholesky-based solver keeps its digits
    d = np.ones(K.shape[0])
    d[1::2] = 1.0 / (beam.length / (len(nodes) - 1))
    K, M = d[:, None] * K * d[None, :], d[:, None] * M * d[None, :]
    # Shift-invert: the lowest λ of K φ = λ M φ are the largest μ = 1/(λ + σ) of
    # M φ = μ (K + σ M) φ, which the solver gets to relative round-off; solving K, M directly
    # loses eps·λ_max (~ h⁻⁴) on them (3e-6 relative on f1 with 400 elements).
    sigma = beam.EI / (beam.mass_per_length * beam.length**4)
    from scipy import linalg  # here, not at import

    n = K.shape[0]
    mu = linalg.eigh(M, K + sigma * M, eigvals_only=True, subset_by_index=[n - 2 - n_modes, n - 3])
    lam = 1.0 / mu[::-1] - sigma
    return np.sqrt(np.clip(lam, 0.0, None)) / (2 * np.pi)
