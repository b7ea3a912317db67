"""Time-domain metrics of a (weighted) acceleration history: ISO 2631-1:1997 clause 6.

All functions take samples ``a`` [m/s²] at rate ``fs`` [Hz] and are pure; weighting is
done beforehand (:func:`truckride.comfort.weight`).

* r.m.s. ``a_w = [1/T ∫ a_w² dt]^½`` (6.1, eq. 1)
* running r.m.s. (6.3.1, τ = 1 s), exponential form
  ``a_w(t0) = [1/τ ∫_{-∞}^{t0} a_w²(t) e^{(t-t0)/τ} dt]^½`` realised as the first-order
  recursion ``m[n] = e^{-Δt/τ} m[n-1] + (1 - e^{-Δt/τ}) a²[n]`` (:func:`scipy.signal.lfilter`,
  no Python loop; unit DC gain so a steady signal reads its mean square exactly), or the
  linear form ``[1/τ ∫_{t0-τ}^{t0} a_w² dt]^½`` (rectangular window)
* MTVV = max over t0 of the running r.m.s. (6.3.1)
* VDV ``= [∫ a_w⁴ dt]^¼`` [m/s^1.75] (6.3.2); MSDV ``= [∫ a_w² dt]^½`` [m/s^1.5] (clause 9, Wf)
* crest factor = max|a_w| / a_w (6.2.1)

Closed forms the tests use: a sine A·sin(2πft) over whole periods T has r.m.s. A/√2 and
VDV = A·(3T/8)^¼ (since ∫ sin⁴ = 3T/8); its exponential running mean square settles to
A²/2·[1 + cos(...)/√(1+(4πfτ)²)], so MTVV → A/√2·[1 + 1/√(1+(4πfτ)²)]^½.
"""

from __future__ import annotations

import math

import numpy as np

from truckride._validate import choice, finite_array, positive

__all__ = [
    "rms",
    "running_rms",
    "mtvv",
    "vdv",
    "msdv",
    "peak",
    "crest_factor",
    "additional_methods",
]

# ISO 2631-1 6.2.1 and 6.3.3: thresholds above which the basic r.m.s. method may underestimate
CREST_FACTOR_LIMIT = 9.0
MTVV_RATIO_LIMIT = 1.5
VDV_RATIO_LIMIT = 1.75


def _arr(a):
    return finite_array("acceleration", a, ndim=1, min_len=1)


def rms(a) -> float:
    """r.m.s. value [unit of a] (ISO 2631-1 eq. 1 on sampled data)."""
    a = _arr(a)
    return float(np.sqrt(np.mean(a * a)))


def running_rms(a, fs: float, tau: float = 1.0, *, method: str = "exponential") -> np.ndarray:
    """Running r.m.s. history a_w(t0) (ISO 2631-1 6.3.1).

    Parameters
    ----------
    a : array_like, shape (n,)
        Weighted acceleration [m/s²].
    fs : float
        Sampling rate [Hz].
    tau : float
        Integration time τ [s] (ISO 2631-1 recommends 1 s for MTVV).
    method : {"exponential", "linear"}
        Exponential averaging or linear integration over the last τ (rectangular
        window; the first τ seconds average over the elapsed time, as a meter started at
        t = 0 with empty memory).

    Returns
    -------
    ndarray, shape (n,)
        Running r.m.s. [m/s²], from a zero initial state.
    """
    a = _arr(a)
    fs = positive("sampling rate fs", fs, "Hz")
    tau = positive("running r.m.s. time constant tau", tau, "s")
    choice("running r.m.s. method", method, ("exponential", "linear"))
    a2 = a * a
    if method == "exponential":
        from scipy import signal  # here, not at import: scipy.signal alone costs ~1 s to import

        decay = math.exp(-1.0 / (fs * tau))
        ms = signal.lfilter([1.0 - decay], [1.0, -decay], a2)
    else:
        w = max(1, int(round(tau * fs)))
        c = np.concatenate(([0.0], np.cumsum(a2)))
        ms = (c[w:] - c[:-w]) / w if a.size >= w else np.empty(0)
        ms = np.concatenate((c[1 : min(w, a.size + 1)] / w, ms))[: a.size]
    return np.sqrt(np.maximum(ms, 0.0))


def mtvv(a, fs: float, tau: float = 1.0, *, method: str = "exponential") -> float:
    """Maximum transient vibration value: max of :func:`running_rms` [m/s²] (ISO 2631-1 6.3.1)."""
    return float(np.max(running_rms(a, fs, tau, method=method)))


def vdv(a, fs: float) -> float:
    """Fourth-power vibration dose value [m/s^1.75] (ISO 2631-1 6.3.2; BS 6841)."""
    a = _arr(a)
    fs = positive("sampling rate fs", fs, "Hz")
    a2 = a * a
    return float(np.sum(a2 * a2) / fs) ** 0.25


def msdv(a, fs: float) -> float:
    """Motion sickness dose value [m/s^1.5] of a Wf-weighted history (ISO 2631-1 clause 9)."""
    a = _arr(a)
    fs = positive("sampling rate fs", fs, "Hz")
    return float(np.sum(a * a) / fs) ** 0.5


def peak(a) -> float:
    """Largest absolute sample [unit of a]."""
    return float(np.max(np.abs(_arr(a))))


def crest_factor(a) -> float:
    """Crest factor max|a| / r.m.s. [-] (ISO 2631-1 6.2.1); inf for an all-zero signal."""
    r = rms(a)
    return peak(a) / r if r > 0 else math.inf


def additional_methods(a_w: float, cf: float, mtvv_value: float, vdv_value: float, duration: float) -> dict:
    """ISO 2631-1 6.2/6.3.3 rule: does the basic r.m.s. method need the MTVV/VDV methods?

    Parameters
    ----------
    a_w : float
        Weighted r.m.s. [m/s²].
    cf : float
        Crest factor [-].
    mtvv_value : float
        MTVV [m/s²] (τ = 1 s).
    vdv_value : float
        VDV [m/s^1.75].
    duration : float
        Measurement duration T [s].

    Returns
    -------
    dict
        ``mtvv_ratio`` = MTVV/a_w, ``vdv_ratio`` = VDV/(a_w·T^¼) and booleans
        ``crest_factor_exceeded`` (> 9), ``mtvv_ratio_exceeded`` (> 1.5),
        ``vdv_ratio_exceeded`` (> 1.75) and ``needed`` (any of them).
    """
    mr = mtvv_value / a_w if a_w > 0 else math.inf
    vr = vdv_value / (a_w * duration**0.25) if a_w > 0 else math.inf
    out = {
        "crest_factor": cf,
        "mtvv_ratio": mr,
        "vdv_ratio": vr,
        "crest_factor_exceeded": bool(cf > CREST_FACTOR_LIMIT),
        "mtvv_ratio_exceeded": bool(mr > MTVV_RATIO_LIMIT),
        "vdv_ratio_exceeded": bool(vr > VDV_RATIO_LIMIT),
    }
    out["needed"] = out["crest_factor_exceeded"] or out["mtvv_ratio_exceeded"] or out["vdv_ratio_exceeded"]
    return out
