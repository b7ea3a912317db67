"""Loaded frame: lumped masses and inertias on the free-free beam by assumed modes (Rayleigh–Ritz).

Real frames carry the engine, cab, payload and fuel tanks at given positions; their mass lowers
and reshapes the bending modes. The deflection is expanded in the modes of the bare uniform
free-free beam (bounce, pitch and ``n_basis`` flexible modes; :mod:`.beam`) plus, by default,
one static-correction shape per item mass and per item inertia (the deflection under a point
force / couple at the item, which carries the shear / moment jump the item causes), and

* ``M_ij = ∫ρA W_i W_j dx + ∫ρI W_i' W_j' dx + Σ_k m_k W_i(x_k) W_j(x_k) + Σ_k J_k W_i'(x_k) W_j'(x_k)``
* ``K_ij = ∫EI W_i'' W_j'' dx``

(integrals by composite Gauss–Legendre quadrature) give the generalised eigenproblem
``K φ = ω² M φ`` solved by :func:`scipy.linalg.eigh`. Ritz frequencies are upper bounds that
decrease monotonically as ``n_basis`` grows. An item's height z above the neutral axis enters
only through its rotary inertia (``J + m·z²``, given with the item: see
:func:`truckride.modal.pitch_plane.frame_items`); spread items are :class:`DistributedMass`
stretches of ``ρA`` and ``ρI`` added to the integrals.

The two zero-frequency modes are returned in their physical form, bounce ``W = 1`` and pitch
about the *loaded* centre of mass ``W = x - x_cg`` (mass-orthogonal to each other and to every
flexible mode), with modal masses equal to the total mass and the total pitch inertia about
``x_cg``. Flexible modes are scaled to modal mass = total mass (the normalisation of
:func:`~truckride.flex_chassis.euler_bernoulli_modes`) and signed so that ``W(0) > 0``.

References
----------
.. [1] L. Meirovitch, *Fundamentals of Vibrations*, McGraw-Hill, 2001, §8.8–8.9 (assumed modes,
   Rayleigh–Ritz).
.. [2] D. L. Margolis, D. Edeal, "Modeling and control of large flexible frame vehicles
   using bond graphs", 1989 (modal frame with attached masses; cited in thesis §2.1).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from truckride import _validate as v
from truckride.errors import InputError
from truckride.flex_chassis.beam import (
    BeamProperties,
    Modes,
    _count,
    _eb_basis,
    free_free_roots,
    gauss_legendre_nodes,
)

__all__ = ["LumpedMass", "DistributedMass", "assumed_modes", "ritz_matrices", "rigid_properties"]


@dataclass(frozen=True)
class LumpedMass:
    """A rigid item attached to the frame at one point.

    Parameters
    ----------
    x : float
        Position along the frame [m], in ``[0, L]`` (checked against the beam on use).
    mass : float
        Mass [kg] (>= 0).
    inertia : float, optional
        Pitch inertia about its own centre of mass [kg·m²] (>= 0). ``mass`` and ``inertia``
        may not both be 0.
    name : str, optional
        Label, e.g. ``"engine"``, ``"cab"``, ``"payload"``.
    """

    x: float
    mass: float
    inertia: float = 0.0
    name: str = ""

    def __post_init__(self):
        label = f"lumped mass {self.name!r}" if self.name else "lumped mass"
        try:
            x = float(self.x)
        except (TypeError, ValueError):
            raise InputError(f"{label} position must be a number [m], got {self.x!r}") from None
        if not math.isfinite(x):
            raise InputError(f"{label} position must be finite [m], got {x}")
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "mass", v.non_negative(f"{label} mass", self.mass, "kg"))
        object.__setattr__(self, "inertia", v.non_negative(f"{label} inertia", self.inertia, "kg·m²"))
        if self.mass == 0.0 and self.inertia == 0.0:
            raise InputError(f"{label} must have a mass > 0 kg or an inertia > 0 kg·m², got both 0")


@dataclass(frozen=True)
class DistributedMass:
    """An item spread uniformly along the frame over ``[x_start, x_end]`` (a payload, a body).

    It adds ``mass_per_length`` to the beam's ``ρA`` and ``rotary_inertia_per_length`` to its
    ``ρI`` on that stretch: ``M_ij += ∫ μ W_i W_j dx + ∫ j W_i' W_j' dx``. A load of height
    ``z`` above the neutral axis spread with ``μ`` has ``j = μ z²`` (parallel axis; its fore-aft
    motion ``z w'`` with the frame's fore-aft position held). A smooth distributed load needs no
    static-correction shape (it puts no kink in the modes: only a jump in the fourth derivative).

    Parameters
    ----------
    x_start, x_end : float
        Stretch [m], ``0 <= x_start < x_end <= L`` (checked against the beam on use).
    mass_per_length : float
        [kg/m] (>= 0).
    rotary_inertia_per_length : float, optional
        [kg·m²/m] (>= 0).
    name : str, optional
    """

    x_start: float
    x_end: float
    mass_per_length: float
    rotary_inertia_per_length: float = 0.0
    name: str = ""

    def __post_init__(self):
        label = f"distributed mass {self.name!r}" if self.name else "distributed mass"
        for a in ("x_start", "x_end"):
            try:
                val = float(getattr(self, a))
            except (TypeError, ValueError):
                raise InputError(f"{label} {a} must be a number [m], got {getattr(self, a)!r}") from None
            if not math.isfinite(val):
                raise InputError(f"{label} {a} must be finite [m], got {val}")
            object.__setattr__(self, a, val)
        if not self.x_end > self.x_start:
            raise InputError(f"{label} must have x_end > x_start, got [{self.x_start:g}, {self.x_end:g}] m")
        object.__setattr__(self, "mass_per_length", v.non_negative(f"{label} mass_per_length",
                                                                   self.mass_per_length, "kg/m"))
        object.__setattr__(self, "rotary_inertia_per_length", v.non_negative(
            f"{label} rotary_inertia_per_length", self.rotary_inertia_per_length, "kg·m²/m"))

    @property
    def length(self) -> float:
        return self.x_end - self.x_start

    @property
    def mass(self) -> float:
        return self.mass_per_length * self.length

    @property
    def x(self) -> float:
        """Centre [m]."""
        return 0.5 * (self.x_start + self.x_end)


def _points(lumped) -> list[LumpedMass]:
    return [p for p in lumped if isinstance(p, LumpedMass)]


def _spread(lumped) -> list[DistributedMass]:
    return [p for p in lumped if isinstance(p, DistributedMass)]


def _breaks(lumped) -> list[float]:
    """Stations where an item makes the modes non-smooth (quadrature panel and FE mesh edges)."""
    out = []
    for p in lumped:
        out += [p.x_start, p.x_end] if isinstance(p, DistributedMass) else [p.x]
    return out


def _check_lumped(beam: BeamProperties, lumped) -> tuple:
    out = tuple(lumped)
    for item in out:
        if isinstance(item, DistributedMass):
            if not (0.0 <= item.x_start and item.x_end <= beam.length * (1 + 1e-12)):
                label = f" {item.name!r}" if item.name else ""
                raise InputError(f"distributed mass{label} must lie on the frame, in [0, {beam.length:g}] m, "
                                 f"got [{item.x_start:g}, {item.x_end:g}] m")
            continue
        if not isinstance(item, LumpedMass):
            raise InputError(f"lumped items must be LumpedMass or DistributedMass objects, got {type(item).__name__}")
        if not 0.0 <= item.x <= beam.length:
            label = f" {item.name!r}" if item.name else ""
            raise InputError(
                f"lumped mass{label} position must lie on the frame, in [0, {beam.length:g}] m, got {item.x:g} m"
            )
    return out


def rigid_properties(beam: BeamProperties, lumped: Sequence[LumpedMass] = ()) -> tuple[float, float, float]:
    """Total mass [kg], centre of mass [m] and pitch inertia about it [kg·m²] of frame + items.

    Closed form (parallel-axis theorem); the reference for the rigid modes of
    :func:`assumed_modes`.
    """
    lumped = _check_lumped(beam, lumped)
    L = beam.length
    m = beam.total_mass + sum(p.mass for p in lumped)
    xcg = (beam.total_mass * L / 2 + sum(p.mass * p.x for p in lumped)) / m
    J = beam.pitch_inertia + beam.total_mass * (L / 2 - xcg) ** 2
    J += sum(p.inertia + p.mass * (p.x - xcg) ** 2 for p in _points(lumped))
    # a uniform stretch: m l²/12 about its centre, plus its rotary inertia j·l
    J += sum(d.mass * d.length**2 / 12.0 + d.rotary_inertia_per_length * d.length + d.mass * (d.x - xcg) ** 2
             for d in _spread(lumped))
    return m, xcg, J


def _static_corrections(beam: BeamProperties, lumped: Sequence[LumpedMass]) -> list[tuple[np.ndarray, float, float, int]]:
    """Static-correction shapes of the free-free beam for the lumped items.

    For an item of mass ``m > 0`` at ``x_k``: the deflection under a unit point force there,
    balanced by its rigid-body inertia relief (a distributed load ``-1/L - b (x - L/2)``); for
    an item with inertia ``J > 0``: the deflection under a unit point couple balanced by
    ``a (x - L/2)``. Both are piecewise polynomials: a smooth quintic plus
    ``(x - x_k)^p H(x - x_k) / p!`` with ``p = 3`` (shear jump) or ``p = 2`` (moment jump), which
    is exactly the non-smoothness the true loaded modes have at the item and the smooth
    uniform-beam modes cannot represent. Returned as ``(poly_coeffs, x_k, kink_coeff, p)``
    (``EI`` scaled out; the Ritz span is unchanged by scale and rigid components).
    """
    L = beam.length
    out = []
    for item in lumped:
        xk = item.x
        if item.mass > 0.0:
            b = 12.0 * (xk - L / 2) / L**3
            # w = -x⁴/(24 L) - b (x⁵/120 - L x⁴/48) + (x - x_k)³/6 H(x - x_k)
            c = np.zeros(6)
            c[4] = -1.0 / (24.0 * L) + b * L / 48.0
            c[5] = -b / 120.0
            out.append((c, xk, 1.0, 3))
        if item.inertia > 0.0:
            a = 12.0 / L**3
            # w = a (x⁵/120 - L x⁴/48) + (x - x_k)²/2 H(x - x_k)
            c = np.zeros(6)
            c[4] = -a * L / 48.0
            c[5] = a / 120.0
            out.append((c, xk, 1.0, 2))
    return out


def _augmented_basis(beam: BeamProperties, roots: np.ndarray, corrections, breaks) -> object:
    """Uniform-beam basis [1, x - L/2, W_1 … W_n] followed by the static corrections with their
    components along that basis removed (L2 projection; the uniform-beam functions are
    orthogonal, ``∫W_n² = L``) and scaled to unit RMS. What is left of each correction is the
    part of the static shape the first ``n`` modes miss, so the augmented basis stays well
    conditioned however large ``n`` is."""
    L = beam.length
    eb = _eb_basis(L, roots, L / 2)
    polys = [np.polynomial.Polynomial(c) for c, _, _, _ in corrections]

    def raw(x: np.ndarray, derivative: int) -> np.ndarray:
        extra = np.empty((len(corrections), x.size))
        for i, ((_, xk, kc, pw), poly) in enumerate(zip(corrections, polys, strict=True)):
            val = poly.deriv(derivative)(x) if derivative else poly(x)
            if derivative <= pw:
                d = x - xk
                kink = np.where(d > 0.0, d, 0.0) ** (pw - derivative) / math.factorial(pw - derivative)
                val = val + kc * np.where(d > 0.0, kink, 0.0)  # Heaviside: 0**0 must not leak left
            extra[i] = val
        return extra

    if not corrections:
        return eb
    xq, wq = _quadrature(L, breaks, max(32, 8 * (len(roots) + 2)))
    H, E = eb(xq, 0), raw(xq, 0)
    norms = (H * H * wq).sum(axis=1)  # L, L³/12, L, L, ...
    P = ((E * wq) @ H.T) / norms  # projection coefficients, (n_corr, n_eb)
    R = E - P @ H
    scale = 1.0 / np.sqrt((R * R * wq).sum(axis=1) / L)

    def basis(x: np.ndarray, derivative: int) -> np.ndarray:
        head = eb(x, derivative)
        return np.vstack([head, (raw(x, derivative) - P @ head) * scale[:, None]])

    return basis


def _quadrature(length: float, breaks: Sequence[float], panels: int) -> tuple[np.ndarray, np.ndarray]:
    """Composite 10-point Gauss–Legendre rule on [0, L] with panel edges at ``breaks`` (where
    the static corrections have a kink), about ``panels`` panels in all."""
    edges = np.unique(np.concatenate([[0.0, length], np.clip(np.asarray(breaks, float), 0.0, length)]))
    xs, ws = [], []
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        if b - a <= 1e-12 * length:
            continue
        n = max(1, int(math.ceil(panels * (b - a) / length)))
        x, w = gauss_legendre_nodes(b - a, n, 10)
        xs.append(a + x)
        ws.append(w)
    return np.concatenate(xs), np.concatenate(ws)


def ritz_matrices(
    beam: BeamProperties,
    lumped: Sequence[LumpedMass],
    n_basis: int,
    quad_panels: int | None = None,
    static_correction: bool = True,
) -> tuple[np.ndarray, np.ndarray, object]:
    """Rayleigh–Ritz mass and stiffness matrices.

    Returns ``(M, K, basis)``: the basis callable has rows ``1``, ``x - L/2``,
    ``W_1 … W_n_basis`` (uniform-beam modes) and, with ``static_correction``, one static-
    correction shape per item mass and per item inertia (:func:`_static_corrections`).
    """
    lumped = _check_lumped(beam, lumped)
    n_basis = _count("n_basis", n_basis)
    L = beam.length
    roots = free_free_roots(n_basis)
    # a stretch of rotary inertia j ends in a step of j: the term (j ẅ')' of the beam equation then
    # holds a point force j·ẅ'(x_end) at each end (a shear jump), so each end gets the static
    # shape of a point force, like a point mass
    ends = [LumpedMass(x=e, mass=1.0) for d in _spread(lumped) if d.rotary_inertia_per_length > 0.0
            for e in (d.x_start, d.x_end)]
    corrections = _static_corrections(beam, _points(lumped) + ends) if static_correction else []
    basis = _augmented_basis(beam, roots, corrections, _breaks(lumped))
    # 10-point panels, 4 per half wave of the highest basis mode: the products are integrated
    # to round-off; panel edges at the items make the kinked corrections exact too.
    panels = quad_panels or max(16, 4 * (n_basis + 2))
    xq, wq = _quadrature(L, _breaks(lumped), panels)
    B0 = basis(xq, 0)
    M = beam.mass_per_length * (B0 * wq) @ B0.T
    if beam.rotary_inertia_per_length > 0.0:
        B1 = basis(xq, 1)
        M += beam.rotary_inertia_per_length * (B1 * wq) @ B1.T
    B2 = basis(xq, 2)
    K = beam.EI * (B2 * wq) @ B2.T
    for dm in _spread(lumped):
        # panel edges at x_start, x_end: the stretch is a union of whole panels
        on = (xq >= dm.x_start) & (xq <= dm.x_end)
        Bd0 = basis(xq[on], 0)
        M += dm.mass_per_length * (Bd0 * wq[on]) @ Bd0.T
        if dm.rotary_inertia_per_length > 0.0:
            Bd1 = basis(xq[on], 1)
            M += dm.rotary_inertia_per_length * (Bd1 * wq[on]) @ Bd1.T
    pts = _points(lumped)
    if pts:
        xs = np.array([p.x for p in pts])
        P0, P1 = basis(xs, 0), basis(xs, 1)
        M += (P0 * np.array([p.mass for p in pts])) @ P0.T
        M += (P1 * np.array([p.inertia for p in pts])) @ P1.T
    M = 0.5 * (M + M.T)
    K = 0.5 * (K + K.T)
    return M, K, basis


def assumed_modes(
    beam: BeamProperties,
    lumped: Sequence[LumpedMass] = (),
    n_basis: int = 12,
    n_modes: int = 3,
    *,
    static_correction: bool = True,
) -> Modes:
    """Modes of the frame with lumped masses, by Rayleigh–Ritz on the free-free beam modes.

    Parameters
    ----------
    beam : BeamProperties
        Uniform frame; ``rotary_inertia_per_length`` enters the mass matrix (Rayleigh beam).
    lumped : sequence of LumpedMass or DistributedMass
        Items on the frame (engine, cab, payload, tanks, ...): points, or uniform stretches.
    n_basis : int
        Flexible basis functions (uniform-beam modes) besides bounce and pitch. Ritz
        frequencies are upper bounds.
    n_modes : int
        Flexible modes returned (``<= n_basis``).
    static_correction : bool
        Add, per item, the static deflection shape of the free-free beam under a point force
        (items with mass) and a point couple (items with inertia) at the item, balanced by
        inertia relief. A point mass puts a jump in the shear force and a point inertia a
        jump in the bending moment, which smooth beam modes resolve slowly (error ~
        ``n_basis⁻³`` and ~ ``n_basis⁻¹``: 0.2 % on mode 3 at ``n_basis = 32`` for a frame
        with engine and cab inertias); with the corrections the kinks are in the span and
        ``n_basis = 12`` is within ~1e-5 of a 200-element FE beam on the first three modes
        (tests/flex_chassis). ``False`` gives the plain uniform-beam basis.

    Returns
    -------
    Modes
        ``2 + n_modes`` modes: bounce, pitch about the loaded centre of mass, ``bend1 …``.

    Raises
    ------
    InputError
        For counts < 0, ``n_modes > n_basis`` or items off the frame.

    Examples
    --------
    A 1.5 t payload at mid-frame lowers the symmetric modes and leaves the antisymmetric ones:

    >>> from truckride.flex_chassis import BeamProperties
    >>> m = assumed_modes(BeamProperties.thesis(), [LumpedMass(5.0, 1500.0, name="payload")], 24, 3)
    >>> [round(float(f), 2) for f in m.frequencies[2:]]
    [14.86, 48.22, 79.9]
    >>> round(m.total_mass), round(m.x_cg, 3)
    (5850, 5.0)
    """
    n_basis = _count("n_basis", n_basis)
    n_modes = _count("n_modes", n_modes)
    if n_modes > n_basis:
        raise InputError(f"n_modes must be <= n_basis ({n_basis}), got {n_modes}")
    lumped = _check_lumped(beam, lumped)
    L = beam.length
    M, K, basis = ritz_matrices(beam, lumped, n_basis, static_correction=static_correction)
    m_tot, xcg, J = rigid_properties(beam, lumped)
    nb = M.shape[0]
    # Rigid motions are exactly span{e0, e1} (zero curvature); the elastic modes are the
    # eigenvectors of the flexible block after making it M-orthogonal to that span, which
    # is what eigh on the full pencil gives (K is exactly zero on the rigid rows/columns).
    coef = np.zeros((2 + n_modes, nb))
    coef[0, 0] = 1.0  # bounce: W = 1
    coef[1, 1], coef[1, 0] = 1.0, L / 2 - xcg  # pitch about x_cg: (x - L/2) + (L/2 - x_cg)
    omega = np.zeros(2 + n_modes)
    mm = np.empty(2 + n_modes)
    mm[0], mm[1] = coef[0] @ M @ coef[0], coef[1] @ M @ coef[1]
    if n_modes:
        # Orthonormalise the basis (plain L2 Gram matrix on the frame) and drop directions a
        # static correction shares with the beam modes, so the pencil stays well conditioned.
        xq, wq = _quadrature(L, _breaks(lumped), max(16, 4 * (n_basis + 2)))
        B = basis(xq, 0)
        G = (B * wq) @ B.T
        from scipy import linalg  # here, not at import: building a truck needs none

        s, V = linalg.eigh(0.5 * (G + G.T))
        keep = s > 1e-11 * s.max()
        T = V[:, keep] / np.sqrt(s[keep])
        lam, y = linalg.eigh(T.T @ K @ T, T.T @ M @ T, subset_by_index=[2, 1 + n_modes])
        vec = T @ y
        x0 = np.zeros(1)
        w0 = basis(x0, 0)[:, 0]
        w1 = basis(x0, 1)[:, 0]
        for k in range(n_modes):
            phi = vec[:, k]
            phi = phi * math.sqrt(m_tot / (phi @ M @ phi))
            ref = phi @ w0 if abs(phi @ w0) > 1e-9 * np.abs(phi).max() else phi @ w1
            if ref < 0:
                phi = -phi
            coef[2 + k] = phi
            omega[2 + k] = math.sqrt(max(lam[k], 0.0))
            mm[2 + k] = m_tot
    names = ("bounce", "pitch") + tuple(f"bend{k}" for k in range(1, n_modes + 1))
    return Modes(
        length=L, omega=omega, modal_mass=mm, modal_stiffness=mm * omega**2, names=names,
        total_mass=m_tot, x_cg=xcg, pitch_inertia=J, basis=basis, coefficients=coef,
    )
