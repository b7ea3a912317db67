"""Coherence between the left and right wheel tracks of a road.

A 3-D truck rolls, so the two tracks must be neither identical nor independent. Their
relation is a *coherency* ρ(n) = S_LR(n) / S(n) (real for a road whose statistics do not
depend on the direction of travel), and the magnitude-squared coherence that
``scipy.signal.coherence`` estimates is γ²(n) = ρ(n)².

Models
------
isotropic (Dodds & Robson 1973)
    The road surface is a homogeneous *isotropic* 2-D random field: its covariance
    depends only on the distance between two points. A profile PSD then fixes the 2-D
    spectrum S2(κ) through an Abel transform, and the cross-spectrum of two tracks b
    apart is S_b(n) = ∫ S2(√(n²+m²)) cos(2π m b) dm. For the power law
    Gd ∝ n^(−w) the 2-D spectrum is S2 ∝ κ^(−(w+1)) and the integral has the closed form

        ρ(n) = 2/Γ(ν) · (z/2)^ν · K_ν(z),   z = 2π n b,   ν = w/2,

    (Gradshteyn & Ryzhik 3.771.2), which for w = 2 is ρ = z·K₁(z).
    :func:`isotropic_coherency_numeric` evaluates the same integrals numerically for
    any profile PSD (the test checks one against the other).
ammon (Ammon 1992, as quoted by Bogsjö 2008 and Múčka 2015)
    An empirical fit to measured roads whose decay depends on the road's waviness w
    (hence "class dependent"):

        ρ(Ω) = [1 + (Ω·b^a / p)^w]^(−q),   Ω = 2π n [rad/m], b [m].

    **The default parameters (p, a, q) could not be checked against Ammon's original
    text in this work; they are carried as stated in :class:`AmmonCoherence` and can be
    replaced.** The generator realises whatever ρ the model gives.
single
    ρ = 1: left = right (the thesis's single-track road).

References
----------
Dodds, C. J. & Robson, J. D. (1973). The description of road surface roughness.
J. Sound Vib. 31(2), 175–183.
Ammon, D. (1992). Problems in road surface modelling. Vehicle System Dynamics 20(sup1), 28–41.
Bogsjö, K. (2008). Coherence of road roughness in left and right wheel-path.
Vehicle System Dynamics 46(sup1), 599–609.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from truckride._validate import choice, non_negative, positive

__all__ = [
    "COHERENCE_MODELS",
    "AmmonCoherence",
    "isotropic_coherency",
    "isotropic_coherency_numeric",
    "ammon_coherency",
    "track_coherency",
]

COHERENCE_MODELS = ("isotropic", "ammon", "single")


def isotropic_coherency(n, track_width: float, w: float = 2.0) -> np.ndarray:
    """Coherency of two tracks of an isotropic road with Gd ∝ n^(−w) (Dodds & Robson 1973).

    Parameters
    ----------
    n : array_like
        Spatial frequency [cycle/m], >= 0.
    track_width : float
        Lateral distance b between the tracks [m].
    w : float
        Waviness of the profile PSD [-].

    Returns
    -------
    ndarray
        ρ(n) = 2/Γ(w/2)·(z/2)^(w/2)·K_{w/2}(z), z = 2π n b; 1 at n = 0, → 0 for n·b → ∞.
    """
    b = non_negative("track width", track_width, "m")
    from scipy import special  # here, not at import: scipy's sub-packages load on first use

    nu = positive("waviness w", w) / 2.0
    z = 2.0 * math.pi * np.abs(np.asarray(n, dtype=float)) * b
    out = np.ones_like(z)
    k = z > 0
    # K_nu underflows to 0 for z > ~700, where the coherency is 0 anyway
    with np.errstate(under="ignore"):
        out[k] = 2.0 / special.gamma(nu) * (z[k] / 2.0) ** nu * special.kv(nu, z[k])
    return out


def isotropic_coherency_numeric(n, track_width: float, psd: Callable, dpsd: Callable | None = None) -> np.ndarray:
    """Isotropic-road coherency from any profile PSD by numerical integration.

    The 2-D spectrum follows from the profile PSD by the inverse Abel transform
    S2(κ) = −(1/π)∫_κ^∞ S'(s)/√(s²−κ²) ds (Dodds & Robson 1973), written as
    −(1/π)∫_0^∞ S'(κ cosh t) dt to remove the singularity; the cross-spectrum is
    S_b(n) = 2∫_0^∞ S2(√(n²+m²)) cos(2π m b) dm (QUADPACK QAWF for the Fourier
    integral) and the coherency is S_b(n) / S(n).

    Parameters
    ----------
    n : array_like
        Spatial frequencies [cycle/m], > 0 (a few points: nested quadrature).
    track_width : float
        Lateral distance b [m].
    psd : callable
        Profile PSD G(n) [m³] for n > 0; must decay faster than 1/n.
    dpsd : callable, optional
        dG/dn; central differences when omitted.

    Returns
    -------
    ndarray
        ρ(n).
    """
    from scipy import integrate  # here, not at import: scipy.integrate pulls in scipy.optimize

    b = positive("track width", track_width, "m")
    if dpsd is None:

        def dpsd(s):
            h = 1e-6 * s
            return (psd(s + h) - psd(s - h)) / (2 * h)

    def s2(kappa, scale):
        # t up to 40: cosh(40) ~ 1e17, far past where any decaying PSD matters
        val, _ = integrate.quad(lambda t: dpsd(kappa * math.cosh(t)) * scale, 0.0, 40.0, limit=400, epsabs=0.0, epsrel=1e-10)
        return -val / math.pi

    out = []
    for ni in np.atleast_1d(np.asarray(n, dtype=float)):
        scale = 1.0 / float(psd(ni))  # integrate O(1) numbers: QAWF honours only an absolute tolerance
        cross, _ = integrate.quad(
            lambda m, ni=ni, scale=scale: s2(math.hypot(ni, m), scale), 0.0, np.inf,
            weight="cos", wvar=2 * math.pi * b, limlst=200, epsabs=1e-9,
        )
        out.append(2.0 * cross)
    return np.asarray(out)


@dataclass(frozen=True)
class AmmonCoherence:
    """Parameters of Ammon's coherence model ρ(Ω) = [1 + (Ω·b^a/p)^w]^(−q).

    Parameters
    ----------
    p : float
        Reference angular spatial frequency [rad/m · m^(−a)].
    a : float
        Exponent of the track width [-].
    q : float
        Decay exponent [-].

    Notes
    -----
    **The defaults (p = 5.97, a = 0.92, q = 1.34) are UNVERIFIED**: they were carried from
    memory of the secondary literature and no source could be read to confirm them, nor the
    formula's exact form, nor whether it models the coherency γ or the squared coherence γ².
    Searched (Dec 2026, the project's stored-page, code and documentation corpora):

    * Ammon (1992), Vehicle System Dynamics 20(sup1) 28–41, and Ammon & Bormann — not in
      the corpora.
    * Kropáč & Múčka, "Model of coherence function of road unevenness in parallel tracks for
      vehicle simulation" — abstract only. It says the *mean empirical unbiased squared
      coherence function* of 3492 road records was fitted with 11 analytical models, the
      Ammon & Bormann model and a rational function fitting best, with separate results for
      asphalt-concrete and cement-concrete surfaces. So in that paper the Ammon & Bormann
      form is fitted to γ², with fitted parameters per surface type that could not be read.
      If the defaults here come from such a γ² fit, the coherency this class feeds the road
      generator (which realises ρ, see :func:`ammon_coherency`) should be the square root
      of the formula — an open question, flagged, not changed.
    * Bogsjö, PhD thesis, Lund University 2007 ("Road profile statistics relevant for vehicle
      fatigue") — abstract only: its Paper E (Bogsjö 2008, VSD 46 sup1) studies left/right
      coherence and proposes its own one-parameter model; whether it quotes Ammon's values
      could not be seen.

    Replace the defaults (and settle γ vs γ²) when one of these texts is at hand; pass your
    own ``AmmonCoherence(p, a, q)`` meanwhile.
    """

    p: float = 5.97
    a: float = 0.92
    q: float = 1.34


def ammon_coherency(n, track_width: float, w: float = 2.0, params: AmmonCoherence | None = None) -> np.ndarray:
    """Ammon's class-dependent coherency of two tracks b apart.

    Parameters
    ----------
    n : array_like
        Spatial frequency [cycle/m], >= 0.
    track_width : float
        b [m].
    w : float
        Waviness of the road [-] (the class dependence of the model).
    params : AmmonCoherence, optional
        (p, a, q).

    Returns
    -------
    ndarray
        ρ = [1 + (2πn·b^a/p)^w]^(−q).
    """
    prm = params or AmmonCoherence()
    b = non_negative("track width", track_width, "m")
    w = positive("waviness w", w)
    omega = 2.0 * math.pi * np.abs(np.asarray(n, dtype=float))
    return (1.0 + (omega * b**prm.a / prm.p) ** w) ** (-prm.q)


def track_coherency(model: str, n, track_width: float, w: float = 2.0, *, ammon: AmmonCoherence | None = None) -> np.ndarray:
    """Coherency ρ(n) of the named model (``'isotropic'``, ``'ammon'`` or ``'single'``)."""
    choice("coherence model", model, COHERENCE_MODELS)
    n = np.asarray(n, dtype=float)
    if model == "single":
        return np.ones_like(n)
    if model == "isotropic":
        return isotropic_coherency(n, track_width, w)
    return ammon_coherency(n, track_width, w, ammon)
