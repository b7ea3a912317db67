"""The other ride-comfort protocols the thesis names (section 3.2): VDI 2057 K-value,
absorbed power (Pradko), BS 6841.

VDI 2057 (1979/1987) K-value
    Weighted vibration strength of sinusoids or one-third-octave band r.m.s. values a [m/s²]
    at frequency f [Hz], combined over bands as K = (Σ K_i²)^½ (VDI 2057 Blatt 1, 1987):

    * vertical z:   K = 10·a·√f (1–4 Hz), 20·a (4–8 Hz), 160·a/f (8–80 Hz)
    * horizontal x, y: K = 28·a (1–2 Hz), 56·a/f (2–80 Hz)

    The vertical branches are the thesis's eqs. (3.3)–(3.5) (corrected, below); the
    horizontal ones follow the same construction on the ISO 2631:1978 horizontal curve
    (flat 1–2 Hz, ∝ f above) and are quoted from memory of VDI 2057:1987, not checked
    against its text in this session.

    Thesis eq. (3.5) prints the 8–80 Hz branch as ``160 a √f``; it must be ``160 a / f``
    (continuity with 20·a at 8 Hz, and the 1978 ISO curve shape it was built on). The
    2002 edition replaced K with ISO 2631-1's a_w; K belongs to the 1987 edition.

Absorbed power (AP)
    Pradko, Lee & Kaluza (1966) define the power absorbed by the body as
    AP = Σ K_i a_i² (thesis eq. 3.1) with a_i the r.m.s. acceleration at (or in the band
    around) frequency f_i and K_i [W/(m/s²)²] coefficients from measured driving-point
    impedance. Default model (``"pradko"``): the vertical absorbed-power transfer
    function of that work as used by the US Army ride-quality/NRMM tools (6 W limit) and
    published in Project Chrono (``ChAbsorbed_Power_Vertical``, src/chrono/utils/
    ChFilters.cpp) as bilinear coefficients, from which the analogue form is recovered
    exactly (the test rebuilds Chrono's coefficients bit for bit):

        H(s) = 14.5·s·(s + 44) / ((s + 63)(s² + 24 s + 750)),  input acceleration in ft/s²,
        AP = mean(y²) [W],  i.e.  K(f) = |H(j2πf)|²·(3.2808 ft/m)²  [W/(m/s²)²],

    largest (2.2 W/(m/s²)²) between 4 and 5 Hz. Pradko's original tabulated K_i were not available
    to us; this filter is the form in which the method is used today. Alternative
    (:class:`ApparentMassModel`): Pradko's own derivation AP = Re{F·v*} from a driving-
    point model, F = M(jω)·a, v = a/(jω), so K(f) = −Im{M(j2πf)}/(2πf), with the seated
    apparent mass of Wei & Griffin (1998, J. Sound Vib. 212, 855–874; single-degree-of-
    freedom model with support mass, m1 = 6.0 kg, m2 = 45.6 kg, k2 = 44 130 N/m,
    c2 = 1 485 N·s/m, parameters quoted from memory of that paper: verify before relying
    on them); it gives 1.4 W/(m/s²)² at 5 Hz, the same order as Pradko's filter.

BS 6841:1987
    Seat-surface weightings Wb (z), Wd (x, y), backrest Wc (x), rotational We, motion
    sickness Wf; r.m.s., VDV and the estimated VDV eVDV = 1.4·a_rms·T^¼ (BS 6841 7.3.2),
    with the action level 15 m/s^1.75 (BS 6841 Appendix A: VDVs in this region usually
    cause severe discomfort).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.fft

from truckride._validate import choice, finite_array, positive
from truckride.comfort.digital import weight
from truckride.comfort.metrics import rms, vdv
from truckride.errors import InputError

__all__ = [
    "PRADKO_VERTICAL",
    "vdi2057_weight",
    "vdi2057_k",
    "ApparentMassModel",
    "WEI_GRIFFIN_1998",
    "absorbed_power_coefficient",
    "absorbed_power",
    "absorbed_power_time",
    "BS6841_WEIGHTING",
    "BS6841_ACTION_VDV",
    "bs6841",
]


def vdi2057_weight(f, axis: str = "z") -> np.ndarray:
    """VDI 2057 (1987) K-value factor K/a [s²/m] at frequencies f [Hz]; 0 outside 1–80 Hz."""
    choice("axis", axis, ("x", "y", "z"))
    f = np.asarray(f, dtype=float)
    ok = (f >= 1.0 - 1e-9) & (f <= 80.0 + 1e-9)
    fs = np.where(ok, f, 1.0)
    if axis == "z":
        w = np.where(fs < 4, 10 * np.sqrt(fs), np.where(fs <= 8, 20.0, 160.0 / fs))
    else:
        w = np.where(fs <= 2, 28.0, 56.0 / fs)
    return np.where(ok, w, 0.0)


def vdi2057_k(centres, band_rms, axis: str = "z") -> float:
    """VDI 2057 (1987) K-value [-] of a one-third-octave spectrum: K = (Σ (w_K(f_i)·a_i)²)^½."""
    c = finite_array("band centres", centres, ndim=1)
    r = finite_array("band r.m.s.", band_rms, ndim=1)
    if c.shape != r.shape:
        raise InputError(f"band centres {c.shape} and band r.m.s. {r.shape} differ in shape")
    return float(np.sqrt(np.sum((vdi2057_weight(c, axis) * r) ** 2)))


@dataclass(frozen=True)
class ApparentMassModel:
    """Seated-human vertical apparent mass: rigid mass m1 plus a mass m2 on spring k2 and damper c2.

    Parameters
    ----------
    m1 : float
        Mass moving with the seat [kg].
    m2 : float
        Suspended mass [kg].
    k2 : float
        Stiffness [N/m].
    c2 : float
        Damping [N·s/m].
    source : str
        Where the numbers come from.
    """

    m1: float
    m2: float
    k2: float
    c2: float
    source: str = ""

    def apparent_mass(self, f) -> np.ndarray:
        """M(j2πf) = F/a [kg] (complex)."""
        s = 2j * np.pi * np.asarray(f, dtype=float)
        return self.m1 + self.m2 * (self.c2 * s + self.k2) / (self.m2 * s * s + self.c2 * s + self.k2)


WEI_GRIFFIN_1998 = ApparentMassModel(6.0, 45.6, 44130.0, 1485.0, "Wei & Griffin 1998, JSV 212, SDOF model with support mass")

# Pradko vertical absorbed-power filter (numerator, denominator in descending powers of s),
# input acceleration in ft/s², output y with AP = mean(y²) [W]; see module docstring.
PRADKO_VERTICAL = (14.5 * np.polymul([1.0, 0.0], [1.0, 44.0]), np.polymul([1.0, 63.0], [1.0, 24.0, 750.0]))
_FT_PER_M = 1.0 / 0.3048


def _pradko_h(f):
    s = 2j * np.pi * np.asarray(f, dtype=float)
    num, den = PRADKO_VERTICAL
    return np.polyval(num, s) / np.polyval(den, s) * _FT_PER_M  # per m/s² input


def _model(model):
    if isinstance(model, ApparentMassModel):
        return model
    choice("absorbed power model", model, ("pradko", "wei_griffin"))
    return model if model == "pradko" else WEI_GRIFFIN_1998


def absorbed_power_coefficient(f, model="pradko") -> np.ndarray:
    """Absorbed power per mean-square acceleration K(f) [W/(m/s²)²].

    ``model``: ``"pradko"`` (|H|² of the Pradko filter), ``"wei_griffin"`` or an
    :class:`ApparentMassModel` (K = −Im M(j2πf)/(2πf)).
    """
    m = _model(model)
    f = np.asarray(f, dtype=float)
    if m == "pradko":
        return np.abs(_pradko_h(f)) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        k = -np.imag(m.apparent_mass(f)) / (2 * np.pi * f)
    return np.where(f > 0, k, 0.0)


def absorbed_power(f, psd, model="pradko", *, band=(1.0, 80.0)) -> float:
    """Average absorbed power [W] of a one-sided acceleration PSD [(m/s²)²/Hz]: ∫ K(f) S(f) df.

    The continuous form of Pradko's AP = Σ K_i a_i² (thesis eq. 3.1), over ``band`` [Hz]
    (Pradko's 1–80 Hz by default; ``None`` for the whole grid).
    """
    f = finite_array("PSD frequencies", f, ndim=1, min_len=2)
    s = finite_array("PSD", psd, ndim=1, min_len=2)
    if s.shape != f.shape or np.any(np.diff(f) <= 0) or np.any(s < 0):
        raise InputError("absorbed power needs increasing frequencies and a PSD >= 0 of the same shape")
    if band is not None:
        m = (f >= band[0]) & (f <= band[1])
        f, s = f[m], s[m]
        if f.size < 2:
            raise InputError(f"band {band} holds fewer than 2 PSD frequencies")
    return float(np.trapezoid(absorbed_power_coefficient(f, model) * s, f))


def absorbed_power_time(a, fs: float, model="pradko") -> float:
    """Average absorbed power [W] of a seat acceleration history ``a`` [m/s²].

    ``"pradko"``: mean of y² with y the Pradko filter output, computed exactly in the
    frequency domain from rest (zero-padded FFT, as :func:`truckride.comfort.weight`).
    Apparent-mass model: mean of c2·(ż2 − ż1)², the model's only sink, where the
    relative velocity obeys m2·ü_r + c2·u̇_r + k2·u_r = −m2·a, i.e. u̇_r = H(s)·a with
    H(s) = −m2·s/(m2 s² + c2 s + k2), discretised with the bilinear transform (fine for
    fs >> 5 Hz).
    """
    a = finite_array("acceleration", a, ndim=1, min_len=2)
    fs = positive("sampling rate fs", fs, "Hz")
    model = _model(model)
    if model == "pradko":
        n = a.size
        nfft = scipy.fft.next_fast_len(n + int(2.0 * fs), real=True)  # slowest pole 1/12 s: 2 s pad
        spec = scipy.fft.rfft(a, nfft) * _pradko_h(np.arange(nfft // 2 + 1) * fs / nfft)
        y = scipy.fft.irfft(spec, nfft)[:n]
        return float(np.mean(y * y))
    from scipy import signal  # here, not at import: scipy.signal alone costs ~1 s to import

    b, den = signal.bilinear([-model.m2, 0.0], [model.m2, model.c2, model.k2], fs)
    v = signal.lfilter(b, den, a)
    return float(model.c2 * np.mean(v * v))


# BS 6841:1987 Table 3 weightings for a seated person
BS6841_WEIGHTING = {"z": "Wb", "x": "Wd", "y": "Wd", "rx": "We", "ry": "We", "rz": "We"}
BS6841_ACTION_VDV = 15.0  # m/s^1.75


def bs6841(a, fs: float, axis: str = "z", *, weighting: str | None = None) -> dict:
    """BS 6841:1987 evaluation of a seat-surface acceleration history.

    Returns
    -------
    dict
        ``weighting``, ``a_w`` [m/s²], ``vdv`` [m/s^1.75], ``evdv`` = 1.4·a_w·T^¼
        [m/s^1.75], ``vdv_over_action_level`` (VDV >= 15 m/s^1.75).
    """
    choice("axis", axis, BS6841_WEIGHTING)
    w = weighting or BS6841_WEIGHTING[axis]
    a = finite_array("acceleration", a, ndim=1, min_len=2)
    aw = weight(a, fs, w)
    T = a.size / fs
    a_w = rms(aw)
    v = vdv(aw, fs)
    return {"weighting": w, "a_w": a_w, "vdv": v, "evdv": 1.4 * a_w * T**0.25, "vdv_over_action_level": bool(v >= BS6841_ACTION_VDV)}


