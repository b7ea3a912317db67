"""Uniform free-free beam: Euler–Bernoulli and Rayleigh modes of a truck frame (thesis ch. 2).

Coordinates and signs (stated once for the beam models): ``x`` runs along the frame from one
end (``x = 0``) to the other (``x = L``); ``w(x, t)`` is the vertical deflection, positive up.
Which end is the front is decided by the vehicle model that uses the beam. The pitch mode
``W0 = x - x_cg`` is positive when the ``x = L`` end rises.

Mode normalisation (the same for every :class:`Modes` in this package):

* bounce ``W00(x) = 1`` and pitch ``W0(x) = x - x_cg`` (thesis eqs. 2.20–2.21, with
  ``x_cg = L/2`` for the uniform beam): their modal masses are the total mass ``M`` [kg] and
  the pitch inertia ``J`` about the centre of mass [kg·m²] (eqs. 2.27–2.28);
* flexible modes are scaled so that their modal mass equals the total mass ``M``
  (``∫ρA W² dx = M`` for the bare uniform beam, i.e. the mean square of ``W`` over the length is
  1, and ``W(0) = +2`` at the free end ``x = 0``). This is the thesis shape eq. 2.16 / 3.10
  divided by ``sinh(βL) - sin(βL)`` (the thesis leaves it unnormalised; its amplitude grows like
  ``e^{βL}``, which overflows numerically for high modes).

The shapes are evaluated in a cancellation-free form (exponentials referred to the far end),
so 40+ modes stay accurate to round-off.

Where the thesis is wrong (checked against [2], [3] and by the tests):

* eq. 2.12 prints ``EI λ⁴ - ω² ρI λ² - ω² ρA = 0``; substituting ``W = e^{λx}`` in eq. 2.10
  gives ``+ω² ρI λ²`` (rotary inertia lowers the frequencies).
* eq. 2.14 prints ``W(0) = W'(0) = 0`` (a clamped end); free ends need zero moment and shear,
  ``W'' = W''' = 0`` (Euler–Bernoulli) at both ends, which is what eq. 2.15 actually solves.
* eq. 2.15's "solution" ``λ_n = (2n+1)π/(2l)`` is only the asymptote of the roots
  (4.712 vs 4.730 for the first); :func:`free_free_roots` solves the equation.
* eqs. 2.25/2.36 write the Rayleigh modal mass as ``ρA (1 - (I/A) λ_n²) ∫W_n²``: rotary inertia
  *adds* kinetic energy, ``m_n = ∫ρA W_n² + ∫ρI W_n'²`` (used by
  :func:`~truckride.flex_chassis.assumed_modes`); eq. 2.37 ``k_n = m ω_n² ∫W_n²`` repeats the
  integral already in ``m``: ``k_n = m_n ω_n²``.
* eq. 2.63 ``ω_n = (k_n L / L)⁴ sqrt(EI/ρA)`` has the power 4 for 2: ``ω_n = (β_n L)² / L²
  · sqrt(EI/ρA)`` (eq. 3.16b is right).
* Table 2.1 gives the frame pitch inertia 24 000 kg·m², less than the uniform beam's
  ``M L²/12 = 36 250 kg·m²``: the pitch-plane model decides which to use.

References
----------
.. [1] Thesis (``shared/reference/thesis.txt``), ch. 2, eqs. 2.8–2.38, Table 2.1.
.. [2] S. S. Rao, *Vibration of Continuous Systems*, 2nd ed., Wiley, 2019, §11.5 (free-free
   Euler–Bernoulli beam), §11.11 (Rayleigh beam).
.. [3] R. D. Blevins, *Formulas for Natural Frequency and Mode Shape*, Krieger, 1979, Table 8-1
   (βL = 4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from truckride import _validate as v
from truckride.errors import InputError

__all__ = [
    "BeamProperties",
    "Modes",
    "free_free_roots",
    "free_free_shape",
    "euler_bernoulli_modes",
    "rayleigh_frequencies",
    "modal_damping",
    "modal_damping_coefficients",
    "modal_forces",
    "gauss_legendre_nodes",
]


# --------------------------------------------------------------------------- parameters
@dataclass(frozen=True)
class BeamProperties:
    """A uniform beam (the frame of thesis Fig. 2.1 / 3.3).

    Parameters
    ----------
    length : float
        Length ``L`` [m] (thesis Table 2.1: 10 m).
    EI : float
        Flexural rigidity [N·m²] (Table 2.1: 1.05e8).
    mass_per_length : float
        ``ρA`` [kg/m] (Table 2.1: frame mass 4350 kg over 10 m → 435 kg/m). Use
        :meth:`from_total_mass` to give the total mass instead.
    rotary_inertia_per_length : float, optional
        ``ρI`` [kg·m] (mass moment of inertia of a cross-section about its bending axis per unit
        length, the Rayleigh term of eq. 2.8). 0 gives the Euler–Bernoulli beam.
    mu_I : float, optional
        Kelvin–Voigt structural damping as a *retardation time* ``τ = η/E`` [s]: the bending
        moment is ``M = EI (w'' + τ ẇ'')``. The thesis (eqs. 2.29, 2.38) writes the internal
        damping as ``μ_I I (ẇ'')''`` with the modal coefficient ``R_n = μ_I I λ_n⁴ ∫W_n² dx``,
        i.e. its ``μ_I`` is a material viscosity ``η`` [Pa·s] and ``τ = μ_I(thesis)/E``. The
        thesis gives neither ``E`` nor ``I`` separately nor units for its range
        ``μ_I = 0.01–0.1``, so the retardation time is the unambiguous parameter here. Modal
        damping ratio: ``ζ_n = τ ω_n / 2`` (see :func:`modal_damping`).

    Raises
    ------
    InputError
        If a value is not finite or not positive (``rotary_inertia_per_length`` and ``mu_I``
        may be 0).
    """

    length: float
    EI: float
    mass_per_length: float
    rotary_inertia_per_length: float = 0.0
    mu_I: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "length", v.positive("beam length", self.length, "m"))
        object.__setattr__(self, "EI", v.positive("beam EI", self.EI, "N·m²"))
        object.__setattr__(
            self, "mass_per_length", v.positive("beam mass_per_length", self.mass_per_length, "kg/m")
        )
        object.__setattr__(
            self,
            "rotary_inertia_per_length",
            v.non_negative("beam rotary_inertia_per_length", self.rotary_inertia_per_length, "kg·m"),
        )
        object.__setattr__(self, "mu_I", v.non_negative("beam mu_I", self.mu_I, "s"))

    @classmethod
    def from_total_mass(cls, length: float, EI: float, mass: float, **kw) -> BeamProperties:
        """Build from the total mass [kg] instead of the mass per length."""
        length = v.positive("beam length", length, "m")
        return cls(length=length, EI=EI, mass_per_length=v.positive("beam mass", mass, "kg") / length, **kw)

    @classmethod
    def thesis(cls, **kw) -> BeamProperties:
        """Thesis Table 2.1 (from Rideout 2012): L = 10 m, EI = 1.05e8 N·m², 4350 kg."""
        return cls.from_total_mass(10.0, 1.05e8, 4350.0, **kw)

    @property
    def total_mass(self) -> float:
        """``ρA L`` [kg]."""
        return self.mass_per_length * self.length

    @property
    def pitch_inertia(self) -> float:
        """Pitch inertia about the centre ``ρA L³/12 + ρI L`` [kg·m²]."""
        return self.total_mass * self.length**2 / 12.0 + self.rotary_inertia_per_length * self.length

    @property
    def radius_of_gyration(self) -> float:
        """Cross-section radius of gyration ``r = sqrt(ρI/ρA)`` [m]."""
        return math.sqrt(self.rotary_inertia_per_length / self.mass_per_length)

    def check_positions(self, name: str, x) -> np.ndarray:
        """Return ``x`` as a float array, raising InputError if any point is off ``[0, L]``."""
        a = v.finite_array(name, np.atleast_1d(x))
        bad = (a < 0.0) | (a > self.length)
        if bad.any():
            raise InputError(
                f"{name} must lie on the frame, in [0, {self.length:g}] m, got {a[bad][0]:g} m"
            )
        return a


# --------------------------------------------------------------------------- roots, shapes
def free_free_roots(n: int) -> np.ndarray:
    """First ``n`` non-zero roots ``β_k L`` of ``cos(βL)·cosh(βL) = 1`` (thesis eq. 2.15/3.11).

    Solved by Brent's method on the well-conditioned form ``cos z - 1/cosh z = 0`` (the product
    form has slopes ~``e^z``), bracketed by ``(2k+1)π/2 ± 0.5``, where ``cos`` changes sign
    by ±0.48 and ``1/cosh z < 0.02``. Relative accuracy ~1e-15.

    Parameters
    ----------
    n : int
        Number of flexible modes (>= 0).

    Returns
    -------
    numpy.ndarray
        ``β_k L`` [-], shape ``(n,)``: 4.7300407449, 7.8532046241, 10.9956078380, ...
    """
    from scipy.optimize import brentq  # here, not at import: building a truck needs no root finder

    n = _count("number of flexible modes n", n)
    out = np.empty(n)
    for k in range(1, n + 1):
        z0 = (2 * k + 1) * math.pi / 2
        out[k - 1] = brentq(
            lambda z: math.cos(z) - 1.0 / math.cosh(z), z0 - 0.5, z0 + 0.5, xtol=1e-15, rtol=9e-16, maxiter=200
        )
    return out


def _count(name: str, n) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise InputError(f"{name} must be an integer >= 0, got {n!r}")
    return int(n)


def free_free_shape(beta_L: float, length: float, x, derivative: int = 0) -> np.ndarray:
    """Normalised free-free Euler–Bernoulli mode shape (or a derivative) at ``x``.

    ``W(x) = cosh βx + cos βx - σ (sinh βx + sin βx)``, ``σ = (cosh βL - cos βL)/(sinh βL - sin βL)``,
    which is thesis eq. 2.16 divided by ``sinh βL - sin βL``; ``∫₀ᴸ W² dx = L`` and ``W(0) = 2``.
    The hyperbolic part is written as ``[(1-σ) e^{βx} + (1+σ) e^{-βx}]/2`` with ``(1-σ) e^{βx}``
    computed from ``e^{β(x-L)}``, so nothing overflows or cancels.

    Parameters
    ----------
    beta_L : float
        Root of :func:`free_free_roots` [-].
    length : float
        Beam length ``L`` [m].
    x : array_like
        Positions [m].
    derivative : {0, 1, 2, 3}
        Order of the x-derivative; derivative ``d`` has units [m^-d].
    """
    b = beta_L / length
    x = np.asarray(x, dtype=float)
    bl = beta_L
    e = math.exp(-bl)
    den = 0.5 * (1.0 - e * e) - math.sin(bl) * e  # (sinh βL - sin βL) e^{-βL}
    sigma = (0.5 * (1.0 + e * e) - math.cos(bl) * e) / den
    # (1-σ) e^{βx} = (cos βL - sin βL - e^{-βL}) e^{β(x-L)} / den
    grow = (math.cos(bl) - math.sin(bl) - e) * np.exp(b * (x - length)) / den
    decay = (1.0 + sigma) * np.exp(-b * x)
    bx = b * x
    c, s = np.cos(bx), np.sin(bx)
    if derivative == 0:
        out = c - sigma * s + 0.5 * (grow + decay)
    elif derivative == 1:
        out = b * (-s - sigma * c + 0.5 * (grow - decay))
    elif derivative == 2:
        out = b**2 * (-c + sigma * s + 0.5 * (grow + decay))
    elif derivative == 3:
        out = b**3 * (s + sigma * c + 0.5 * (grow - decay))
    else:
        raise InputError(f"derivative must be 0, 1, 2 or 3, got {derivative!r}")
    return out


def gauss_legendre_nodes(length: float, n_panels: int, order: int = 10) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss–Legendre nodes and weights on ``[0, length]`` (exact for polynomials of
    degree ``2·order - 1`` on each panel)."""
    g, w = np.polynomial.legendre.leggauss(order)
    h = length / n_panels
    left = np.arange(n_panels) * h
    x = (left[:, None] + 0.5 * h * (g[None, :] + 1.0)).ravel()
    wt = np.tile(0.5 * h * w, n_panels)
    return x, wt


# --------------------------------------------------------------------------- Modes
BasisFn = Callable[[np.ndarray, int], np.ndarray]


@dataclass(frozen=True, eq=False)
class Modes:
    """Modes of a free-free frame: rigid bounce and pitch first, then flexible modes.

    Every mode ``n`` has a shape ``W_n(x)`` (see the module docstring for the normalisation), a
    modal mass ``m_n`` and a modal stiffness ``k_n = m_n ω_n²``; with modal coordinates ``q`` the
    frame deflection is ``w(x, t) = Σ W_n(x) q_n(t)`` and the equations of motion are
    ``m_n q̈_n + c_n q̇_n + k_n q_n = Σ_i F_i W_n(x_i)`` (thesis eqs. 2.23–2.26, 2.35). Coordinate
    ``q_0`` is the bounce of the centre of mass [m], ``q_1`` the pitch angle [rad], ``q_n`` for
    ``n >= 2`` a flexible amplitude [m].

    Attributes
    ----------
    length : float
        Frame length [m].
    omega : numpy.ndarray
        Natural angular frequencies [rad/s], 0 for the two rigid modes.
    modal_mass : numpy.ndarray
        ``m_n`` [kg] (pitch mode: [kg·m²]).
    modal_stiffness : numpy.ndarray
        ``k_n`` [N/m] (0 for rigid modes).
    names : tuple of str
        ``("bounce", "pitch", "bend1", "bend2", ...)``.
    total_mass : float
        Mass of the frame with everything lumped on it [kg].
    x_cg : float
        Position of the centre of mass [m].
    pitch_inertia : float
        Pitch inertia about the centre of mass [kg·m²] (= ``modal_mass[1]``).
    basis : callable
        ``basis(x, derivative) -> (n_basis, len(x))``: the functions the shapes are built from
        (uniform-beam modes, and for a loaded frame the static corrections).
    coefficients : numpy.ndarray
        ``(n_modes, n_basis)``: ``W_n(x) = coefficients[n] @ basis(x, 0)``.
    n_rigid : int
        Number of rigid modes (2).

    Examples
    --------
    >>> m = euler_bernoulli_modes(BeamProperties.thesis(), 2)
    >>> m.names
    ('bounce', 'pitch', 'bend1', 'bend2')
    >>> m.shapes([0.0, 10.0]).round(9).tolist()     # rows: modes, columns: x (the two ends)
    [[1.0, 1.0], [-5.0, 5.0], [2.0, 2.0], [2.0, -2.0]]
    >>> round(float(m.W(5.0)[2]), 6)                  # bend1 at mid-frame
    -1.215644
    """

    length: float
    omega: np.ndarray
    modal_mass: np.ndarray
    modal_stiffness: np.ndarray
    names: tuple[str, ...]
    total_mass: float
    x_cg: float
    pitch_inertia: float
    basis: BasisFn = field(repr=False)
    coefficients: np.ndarray = field(repr=False)
    n_rigid: int = 2

    @property
    def n_modes(self) -> int:
        """Number of modes, rigid included."""
        return len(self.omega)

    @property
    def frequencies(self) -> np.ndarray:
        """Natural frequencies [Hz] (0 for the rigid modes)."""
        return self.omega / (2.0 * math.pi)

    @property
    def is_rigid(self) -> np.ndarray:
        """Boolean mask of the rigid modes."""
        m = np.zeros(self.n_modes, dtype=bool)
        m[: self.n_rigid] = True
        return m

    def shapes(self, x, derivative: int = 0) -> np.ndarray:
        """Mode shapes (or their x-derivative) at positions ``x`` [m], vectorised.

        Returns an array of shape ``(n_modes,) + np.shape(x)``; row ``n`` is ``W_n`` (units
        [-] for bounce and flexible modes, [m] for pitch; derivative ``d`` adds [m^-d]).
        """
        xa = np.asarray(x, dtype=float)
        flat = np.atleast_1d(xa).ravel()
        if flat.size and (flat.min() < -1e-12 * self.length or flat.max() > self.length * (1 + 1e-12)):
            bad = flat[(flat < 0) | (flat > self.length)][0]
            raise InputError(f"x must lie on the frame, in [0, {self.length:g}] m, got {bad:g} m")
        vals = self.coefficients @ self.basis(flat, derivative)
        return vals.reshape((self.n_modes,) + xa.shape)

    def W(self, x) -> np.ndarray:
        """Shapes ``W_n(x)``; see :meth:`shapes`."""
        return self.shapes(x, 0)

    def dW(self, x) -> np.ndarray:
        """Slopes ``W_n'(x)`` [1/m]; see :meth:`shapes`."""
        return self.shapes(x, 1)

    def d2W(self, x) -> np.ndarray:
        """Curvatures ``W_n''(x)`` [1/m²]; see :meth:`shapes`."""
        return self.shapes(x, 2)

    def mass_matrix(self) -> np.ndarray:
        """Diagonal modal mass matrix."""
        return np.diag(self.modal_mass)

    def stiffness_matrix(self) -> np.ndarray:
        """Diagonal modal stiffness matrix."""
        return np.diag(self.modal_stiffness)

    def truncated(self, n_flexible: int) -> Modes:
        """The rigid modes plus the first ``n_flexible`` flexible modes."""
        n_flexible = _count("n_flexible", n_flexible)
        if n_flexible > self.n_modes - self.n_rigid:
            raise InputError(
                f"n_flexible must be <= {self.n_modes - self.n_rigid} (modes available), got {n_flexible}"
            )
        k = self.n_rigid + n_flexible
        return Modes(
            self.length, self.omega[:k], self.modal_mass[:k], self.modal_stiffness[:k], self.names[:k],
            self.total_mass, self.x_cg, self.pitch_inertia, self.basis, self.coefficients[:k], self.n_rigid,
        )


def _eb_basis(length: float, roots: np.ndarray, x_ref: float) -> BasisFn:
    """Basis [1, x - x_ref, W_1 ... W_n] of the uniform free-free beam (and derivatives)."""

    def basis(x: np.ndarray, derivative: int) -> np.ndarray:
        out = np.empty((2 + len(roots), x.size))
        if derivative == 0:
            out[0], out[1] = 1.0, x - x_ref
        elif derivative == 1:
            out[0], out[1] = 0.0, 1.0
        elif derivative in (2, 3):
            out[0], out[1] = 0.0, 0.0
        else:
            raise InputError(f"derivative must be 0, 1, 2 or 3, got {derivative!r}")
        for k, r in enumerate(roots):
            out[2 + k] = free_free_shape(r, length, x, derivative)
        return out

    return basis


def euler_bernoulli_modes(beam: BeamProperties, n: int) -> Modes:
    """Rigid modes and the first ``n`` flexible Euler–Bernoulli modes of the uniform beam.

    ``ω_k = (β_k L)² / L² · sqrt(EI/ρA)`` (thesis eq. 3.16b); rotary inertia is ignored here (use
    :func:`rayleigh_frequencies` or :func:`~truckride.flex_chassis.assumed_modes`).

    Parameters
    ----------
    beam : BeamProperties
    n : int
        Number of flexible modes (>= 0).

    Returns
    -------
    Modes
        ``2 + n`` modes; flexible modal masses equal ``ρA L`` [kg].

    Examples
    --------
    >>> m = euler_bernoulli_modes(BeamProperties.thesis(), 4)
    >>> [round(float(f), 2) for f in m.frequencies[2:]]
    [17.49, 48.22, 94.54, 156.28]
    """
    roots = free_free_roots(n)
    L, M = beam.length, beam.total_mass
    omega_f = (roots / L) ** 2 * math.sqrt(beam.EI / beam.mass_per_length)
    omega = np.concatenate([[0.0, 0.0], omega_f])
    J = M * L**2 / 12.0
    mm = np.concatenate([[M, J], np.full(n, M)])
    names = ("bounce", "pitch") + tuple(f"bend{k}" for k in range(1, n + 1))
    return Modes(
        length=L, omega=omega, modal_mass=mm, modal_stiffness=mm * omega**2, names=names,
        total_mass=M, x_cg=L / 2, pitch_inertia=J, basis=_eb_basis(L, roots, L / 2),
        coefficients=np.eye(2 + n),
    )


# --------------------------------------------------------------------------- Rayleigh beam
def _rayleigh_wavenumbers(beam: BeamProperties, omega: float) -> tuple[float, float]:
    """(α, γ) of ``EI λ⁴ + ω² ρI λ² - ω² ρA = 0``: ``λ² = α²`` (hyperbolic), ``λ² = -γ²``.

    The thesis eq. 2.12 prints ``- ω² ρI λ²``; substituting ``W = e^{λx}`` into eq. 2.10
    gives ``+ω² ρI λ²`` (rotary inertia lowers the frequencies), which is used here.
    """
    a = omega**2 * beam.rotary_inertia_per_length / beam.EI
    b = omega**2 * beam.mass_per_length / beam.EI
    root = math.sqrt(a * a + 4.0 * b)
    gamma2 = 0.5 * (a + root)
    alpha2 = b / gamma2  # = (root - a)/2 without cancellation (product of roots α²γ² = b)
    return math.sqrt(alpha2), math.sqrt(gamma2)


def _rayleigh_det(beam: BeamProperties, omega: float) -> float:
    """Free-free 4×4 boundary determinant of the Rayleigh beam at ``omega`` [rad/s].

    ``W = A e^{-αx} + B e^{α(x-L)} + C cos γx + D sin γx`` (every basis function bounded by 1
    on [0, L], so the determinant neither overflows nor loses the root to cancellation).
    Free end: moment ``W'' = 0`` and shear ``W''' + ω² (ρI/EI) W' = 0`` (from the boundary
    terms of the variational form, thesis eq. 2.52b). Rows are scaled by ``α²``, ``γ³``-like
    factors so the determinant is O(1).
    """
    L = beam.length
    al, ga = _rayleigh_wavenumbers(beam, omega)
    r = omega**2 * beam.rotary_inertia_per_length / beam.EI
    ea = math.exp(-al * L)

    def rows(xx: float, e_minus: float, e_plus: float) -> tuple[list[float], list[float]]:
        c, s = math.cos(ga * xx), math.sin(ga * xx)
        # derivatives of each basis function: d1, d2, d3
        f = [
            (-al * e_minus, al**2 * e_minus, -(al**3) * e_minus),
            (al * e_plus, al**2 * e_plus, al**3 * e_plus),
            (-ga * s, -(ga**2) * c, ga**3 * s),
            (ga * c, -(ga**2) * s, -(ga**3) * c),
        ]
        moment = [d2 for (_, d2, _) in f]
        shear = [d3 + r * d1 for (d1, _, d3) in f]
        return moment, shear

    m0, s0 = rows(0.0, 1.0, ea)
    mL, sL = rows(L, ea, 1.0)
    A = np.array([m0, s0, mL, sL])
    A[[0, 2]] /= ga**2
    A[[1, 3]] /= ga**3
    return float(np.linalg.det(A))


def rayleigh_frequencies(beam: BeamProperties, n: int, exact: bool = True) -> np.ndarray:
    """Natural frequencies [Hz] of the first ``n`` flexible modes of the free-free Rayleigh beam.

    Parameters
    ----------
    beam : BeamProperties
        Its ``rotary_inertia_per_length`` ``ρI`` is the Rayleigh term (0 → Euler–Bernoulli).
    n : int
        Number of flexible modes.
    exact : bool
        ``True``: roots of the exact free-free characteristic determinant of
        ``EI W'''' + ω² ρI W'' - ω² ρA W = 0`` (see :func:`_rayleigh_det`), found by scanning ω
        from below the first Euler–Bernoulli frequency and refining each sign change with
        Brent's method (rotary inertia only lowers frequencies, so ω_n ≤ ω_n^EB).
        ``False``: thesis eq. 2.17, ``ω_n = λ_n² sqrt(EI/ρA) / sqrt(1 + λ_n² I/A)`` with the
        Euler–Bernoulli wavenumber ``λ_n = β_n L / L`` and ``I/A = ρI/ρA`` (exact for a pinned-
        pinned beam, an approximation for free ends).

    Returns
    -------
    numpy.ndarray
        Frequencies [Hz], shape ``(n,)``.

    Examples
    --------
    Thesis frame with a rail section of radius of gyration 0.2 m (``ρI = ρA r²``):

    >>> beam = BeamProperties.thesis(rotary_inertia_per_length=435.0 * 0.2**2)
    >>> [round(float(f), 2) for f in rayleigh_frequencies(beam, 3)]
    [17.32, 47.21, 91.19]
    >>> [round(float(f), 2) for f in rayleigh_frequencies(beam, 3, exact=False)]
    [17.42, 47.64, 92.33]
    """
    n = _count("number of flexible modes n", n)
    roots = free_free_roots(n)
    lam = roots / beam.length
    w_eb = lam**2 * math.sqrt(beam.EI / beam.mass_per_length)
    rg2 = beam.rotary_inertia_per_length / beam.mass_per_length
    if not exact or rg2 == 0.0 or n == 0:
        if rg2 == 0.0:
            return w_eb / (2 * math.pi)
        return w_eb / np.sqrt(1.0 + lam**2 * rg2) / (2 * math.pi)
    found: list[float] = []
    # step: a small fraction of the EB spacing near ω1; roots of a Rayleigh beam are more
    # closely spaced than EB ones only by the factor (1 + λ² r²)^-1/2, so 1/40 of the local
    # EB-based spacing, shrunk by that factor, cannot jump over two roots.
    w = 0.05 * w_eb[0]
    f_prev = _rayleigh_det(beam, w)
    while len(found) < n:
        k = len(found)
        spacing = (w_eb[k] - (w_eb[k - 1] if k else 0.0)) / math.sqrt(1.0 + lam[k] ** 2 * rg2)
        step = spacing / 40.0
        w_next = w + step
        f_next = _rayleigh_det(beam, w_next)
        if f_prev == 0.0:
            found.append(w)
        elif f_prev * f_next < 0.0:
            from scipy.optimize import brentq

            found.append(brentq(lambda om: _rayleigh_det(beam, om), w, w_next, xtol=1e-13 * w, rtol=9e-16))
        w, f_prev = w_next, f_next
        if w > 2.0 * w_eb[-1] + 10 * step:  # cannot happen physically; guard against a bug
            raise RuntimeError("Rayleigh root search ran past the Euler–Bernoulli bound")
    return np.array(found) / (2 * math.pi)


# --------------------------------------------------------------------------- damping, forces
def modal_damping(beam: BeamProperties, modes: Modes) -> np.ndarray:
    """Modal damping ratios of Kelvin–Voigt structural damping, ``ζ_n = μ_I ω_n / 2`` [-].

    With ``M = EI (w'' + μ_I ẇ'')`` the damping operator is ``μ_I`` times the stiffness
    operator, so in any set of undamped modes (uniform or loaded frame) the modal damping is
    ``c_n = μ_I k_n`` and diagonal: thesis eq. 2.38 ``R_n = μ_I I λ_n⁴ ∫W_n² dx`` with the
    thesis's viscosity ``μ_I = τ E``. Rigid modes are undamped (no strain).
    """
    return 0.5 * beam.mu_I * modes.omega


def modal_damping_coefficients(beam: BeamProperties, modes: Modes) -> np.ndarray:
    """Modal damping coefficients ``c_n = μ_I k_n = 2 ζ_n m_n ω_n`` [N·s/m] (eq. 2.35/2.38)."""
    return beam.mu_I * modes.modal_stiffness


def modal_forces(modes: Modes, x_points) -> np.ndarray:
    """Participation matrix ``Φ[n, i] = W_n(x_i)`` of point forces (thesis eqs. 2.22–2.26).

    A vertical force ``F_i`` [N] at ``x_i`` gives the generalised forces ``Q = Φ @ F`` (bounce:
    [N], pitch: moment about the centre of mass [N·m], flexible: [N]); the same matrix maps
    modal velocities to point velocities, ``ẇ(x_i) = Φᵀ q̇``.

    Parameters
    ----------
    modes : Modes
    x_points : array_like
        Force positions on the frame [m], each in ``[0, L]``.

    Returns
    -------
    numpy.ndarray
        Shape ``(n_modes, n_points)``.
    """
    x = v.finite_array("x_points", np.atleast_1d(np.asarray(x_points, dtype=float)), ndim=1)
    return modes.shapes(x, 0)
