"""Frequency weighting of sampled acceleration histories.

Two realisations of the analogue weightings of :mod:`truckride.comfort.weighting`:

``method="fft"`` (default): exact frequency-domain weighting. The record is zero-padded
(by the impulse-response length of the slowest pole, at least 25 time constants, so the
circular wrap-around is below e⁻²⁵ ≈ 1e-11 of the signal), transformed, multiplied by the
complex analogue response W(j2πf) at every bin and transformed back; the first ``n``
samples are kept. The result is the *linear, causal* convolution with the (band-limited)
analogue impulse response, i.e. a filter switched on at t = 0 with zero state, which is
what ISO 8041-1 5.9 assumes when it tabulates burst responses (up to band-limiting: as
W(j2πf) is cut at fs/2 where |W| ≈ 1e-3 for Wk at 1 kHz, an impulse response rings
before its onset by < 2e-3 of its peak, decaying as 1/t; tested). Why this is the default:

* it matches the analogue magnitude *and* phase exactly at every FFT bin up to the
  Nyquist frequency, at any sampling rate: the bilinear transform compresses the
  frequency axis (ω_a = 2/T·tan(ω_d T/2)), and even pre-warped per section it is
  ≈0.2 dB off at 80 Hz for fs = 1 kHz (measured in ``tests/comfort``), more than the
  0.1 dB budget;
* phase matters for MTVV, VDV and the crest factor (peaks), so a zero-phase or
  magnitude-only weighting would be wrong there;
* cost is O(n log n) and one core weights an hour of 1 kHz data (3.6 M samples) in well
  under a second (``benchmarks/bench_comfort.py``).

Its price is memory (the whole record is transformed at once) and that it is not a
streaming filter. ``method="iir"`` gives the streaming alternative: every analogue
second-order stage mapped by the bilinear transform pre-warped at its own
characteristic frequency (``scipy.signal.bilinear_zpk``), cascaded as second-order
sections; use it for online processing and at fs >= 4 kHz, where its warping error is
within 0.1 dB up to 80 Hz (tested). Sampling-rate rule (both methods): ``fs >= 2.5·f2``
(250 Hz for the 100 Hz band-limit of Wk, Wd, Wb, Wc, We, Wj; 1.575 Hz for Wf), so that
the Nyquist frequency lies above the upper edge of the 80 Hz one-third-octave band
(89.1 Hz) and the band-limiting low-pass is represented beyond its corner.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.fft

from truckride._validate import choice, finite_array, positive
from truckride.comfort.weighting import (
    WeightingParams,
    analog_sections,
    frequency_response,
    weighting_params,
)
from truckride.errors import InputError

__all__ = ["weight", "weighting_sos", "min_sampling_rate", "check_sampling_rate"]

_FS_FACTOR = 2.5  # fs >= 2.5·f2: Nyquist 1.25·f2 above the low-pass corner (> 89.1 Hz edge)
_PAD_TIME_CONSTANTS = 25.0  # zero-padding length in slowest-pole time constants (wrap < 1e-11)


def min_sampling_rate(weighting: str | WeightingParams) -> float:
    """Smallest sampling rate accepted for a weighting: 2.5 × its low-pass corner f2 [Hz]."""
    return _FS_FACTOR * weighting_params(weighting).f2


def check_sampling_rate(fs: float, weighting: str | WeightingParams) -> float:
    """Return ``fs`` [Hz] or raise InputError if it is below :func:`min_sampling_rate`."""
    fs = positive("sampling rate fs", fs, "Hz")
    p = weighting_params(weighting)
    fmin = min_sampling_rate(p)
    if fs < fmin:
        raise InputError(
            f"sampling rate fs = {fs:g} Hz is too low for weighting {p.name}: need fs >= {fmin:g} Hz "
            f"(2.5 x its {p.f2:g} Hz band limit, so the 80 Hz one-third-octave band is resolved)"
        )
    return fs


def weighting_sos(weighting: str | WeightingParams, fs: float) -> np.ndarray:
    """Second-order sections of the pre-warped bilinear realisation of a weighting.

    Each analogue stage (ISO 2631-1 A.1-A.4) is mapped separately with the bilinear
    transform pre-warped at its characteristic frequency (f1, f2, f4, √(f5 f6)), so that
    stage is exact there; the stages are then cascaded.

    Parameters
    ----------
    weighting : str or WeightingParams
        Weighting name.
    fs : float
        Sampling rate [Hz].

    Returns
    -------
    ndarray, shape (n_sections, 6)
        For :func:`scipy.signal.sosfilt`.
    """
    from scipy import signal  # here, not at import: the FFT weighting needs none

    fs = check_sampling_rate(fs, weighting)
    secs, k, warp = analog_sections(weighting)
    sos = []
    for (b, a), fw in zip(secs, warp, strict=True):
        z, p, g = signal.tf2zpk(b, a)
        # pre-warp: scale the s-plane so that 2πfw maps exactly onto digital fw
        wa = 2 * math.pi * fw
        wd = 2 * fs * math.tan(math.pi * fw / fs)
        scale = wd / wa
        z, p = z * scale, p * scale
        g = g * scale ** (len(p) - len(z))
        zd, pd, gd = signal.bilinear_zpk(z, p, g, fs)
        sos.append(signal.zpk2sos(zd, pd, gd))  # gd carries the stage's own gain
    out = np.vstack(sos)
    out[0, :3] *= k
    return out


def weight(a, fs: float, weighting: str | WeightingParams = "Wk", *, method: str = "fft") -> np.ndarray:
    """Frequency-weighted acceleration a_w(t) of a sampled history (ISO 2631-1 6.4, Annex A).

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration samples [m/s²] (or [rad/s²] for ``We``), finite.
    fs : float
        Sampling rate [Hz], >= 2.5·f2 of the weighting (250 Hz for Wk).
    weighting : str or WeightingParams
        ``"Wk", "Wd", "Wf", "Wc", "We", "Wj"`` or ``"Wb"``.
    method : {"fft", "iir"}
        Exact frequency-domain weighting from rest (default) or pre-warped bilinear
        second-order sections (streaming); see the module docstring.

    Returns
    -------
    ndarray, shape (n,)
        Weighted acceleration [same unit as ``a``], starting from zero filter state.

    Raises
    ------
    InputError
        Non-finite or empty ``a``, unknown weighting or method, ``fs`` too low.
    """
    p = weighting_params(weighting)
    a = finite_array("acceleration", a, ndim=1, min_len=2)
    fs = check_sampling_rate(fs, p)
    choice("weighting method", method, ("fft", "iir"))
    if method == "iir":
        from scipy import signal

        return signal.sosfilt(weighting_sos(p, fs), a)
    n = a.size
    pad = int(math.ceil(_PAD_TIME_CONSTANTS * p.slowest_time_constant * fs))
    nfft = scipy.fft.next_fast_len(n + pad, real=True)
    spec = scipy.fft.rfft(a, nfft)
    f = np.arange(spec.size) * (fs / nfft)
    spec *= frequency_response(p, f)
    return scipy.fft.irfft(spec, nfft)[:n]
