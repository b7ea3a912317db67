"""Fancher's exponential leaf-friction law: a finite pre-sliding slope and a load-dependent band.

MuJoCo's friction loss (the default, ``SuspensionParams.friction_model = "coulomb"``) holds a
leaf rigidly while the band is not exceeded (loop slope 800–4000 × the leaf rate, issue 12), so on
good roads the body rides on the tires alone.  Measured leaf loops (Fancher, Ervin, MacAdam &
Winkler 1980, UMTRI; the model Cebon's handbook and TruckSim use) leave a reversal along an
exponential towards the opposite envelope.  With the friction part g of the leaf force (resisting
compression, so g > 0 while the leaf is compressed) and the leaf compression δ:

    g(δ) = s F_c(δ) + (g_0 − s F_c(δ_0)) exp(−|δ − δ_0| / β),   s = sign(δ − δ_0)          (1)

from the last state (δ_0, g_0), applied step by step (exact for a monotone step, unconditionally
stable).  The band grows with the leaf load (the inter-leaf normal force): per side

    F_c(δ) = F_c0 (1 + k δ / W),   F_c0 = friction_force / 2,  W = the side's static spring load  (2)

(clipped at 0).  Its closed forms for a constant band under a sine δ = X sin ωt (steady loop),
which ``tests/truck/test_truck_leaf_friction.py`` checks the law against:

* force at a reversal    g_r = F_c tanh(X / β)
* energy per cycle       E = 4 X F_c − 2 β (F_c + g_r)(1 − exp(−2X/β))  → 4 X F_c (Coulomb) for X ≫ β
* secant (effective) rate of the leaf  k_eff = k + g_r / X, from k + F_c/β at small amplitude
  down to k: the effective rate falls with amplitude, as measured loops do
* pre-sliding slope at a reversal  dg/dδ = 2 F_c / β (Coulomb: infinite)

The force acts on the leaf tendon through a motor ``leaf_<corner>_fric`` (no constraint row:
the truck then has no friction-loss rows of its leaves), updated after every physics step by the
compiled engine (:mod:`truckride.truck.engines.compiled`) and by the Python loop, from this one
function (:func:`truckride.truck.kernels.fancher_update`, one definition for every engine).  ``β`` is a length; Fancher's
fits are of the order of millimetres for truck leaf packs — the realistic set's value is an
ESTIMATE: no published β or measured loop could be read in the stored sources (searched: SAE
800905; the UMTRI factbook UMTRI-86-12, whose stored copies are readable only from their opening
pages; Cebon's 1986 broad-band leaf-spring study and Kat's 2012 thesis, likewise only their
abstracts).  What the abstracts do say is the shape this law has: the diagonal rate of a measured
loop falls roughly as 1/amplitude and is bounded at the smallest amplitudes (SAE, "Analysis on
the hysteresis loop of the leaf spring", 1991), and a Coulomb model is inaccurate at every frequency
(Cebon 1986).  The modal models follow the law by statistical linearisation
(:func:`truckride.modal.spectral.fancher_linearization`, a Maxwell element per axle), which uses
:func:`fancher_series` for the law's moments on Gaussian samples.
"""

from __future__ import annotations

import math

import numpy as np

from truckride._jit import jitted

__all__ = ["fancher_series", "steady_loop", "band"]


def _series(d, fc, beta, g0, out):
    """Eq. (1) with a constant band along a deflection history (plain loops, numba-compilable)."""
    g = g0
    out[0] = g
    for i in range(1, d.shape[0]):
        step = d[i] - d[i - 1]
        if step > 0.0:
            g = fc + (g - fc) * math.exp(-step / beta)
        elif step < 0.0:
            g = -fc + (g + fc) * math.exp(step / beta)
        out[i] = g


def fancher_series(delta, fc: float, beta: float, g0: float = 0.0) -> np.ndarray:
    """Friction part g [N] of eq. (1) along a whole compression history ``delta`` [m] with a
    constant band ``fc`` [N] (no load term: ``kw = 0``), from ``g0`` at ``delta[0]``.

    The same exact monotone-step update as :func:`truckride.truck.kernels.fancher_update`, run over time in one
    numba-compiled loop (compiled on first use; plain Python where numba is missing).  Used by
    the modal model's statistical linearisation (:func:`truckride.modal.spectral.fancher_linearization`)
    to evaluate the law's moments on long Gaussian samples.
    """
    d = np.ascontiguousarray(delta, dtype=float)
    out = np.empty_like(d)
    if d.size == 0:
        return out
    jitted(_series)(d, float(fc), float(beta), float(g0), out)
    return out


def band(delta, fc0: float, k: float, W: float):
    """Half band F_c [N] of eq. (2) at compression ``delta`` [m] (k [N/m] and W [N] per side)."""
    return np.maximum(fc0 * (1.0 + k * np.asarray(delta, dtype=float) / W), 0.0)


def steady_loop(X: float, fc: float, beta: float, k: float = 0.0) -> dict:
    """Closed forms of the steady loop of eq. (1) with a constant band ``fc`` [N] under a sine of
    amplitude ``X`` [m]: reversal force, energy per cycle [J], secant rate k_eff [N/m] (with the
    leaf rate ``k``) and the pre-sliding slope [N/m]."""
    gr = fc * math.tanh(X / beta)
    e = 4 * X * fc - 2 * beta * (fc + gr) * (1 - math.exp(-2 * X / beta))
    return {"reversal_force": gr, "energy": e, "k_eff": k + gr / X, "presliding_slope": 2 * fc / beta}
