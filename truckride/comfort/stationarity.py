"""Is a response stationary? Window r.m.s. values, their trend and the spread a stationary Gaussian
response of the same bandwidth gives: pure functions of a signal.

A ride engineer compares the a_w of runs of different lengths; that is only meaningful when the
response is stationary on the scale of the runs.  An undamped mode driven by a random input is not:
its amplitude integrates the input and wanders on a time scale of minutes, so the a_w of a drive
depends on how long it lasted.  This module makes the property a test.

Window mean squares
    The record x(t) [m/s²] (a dynamic response, zero mean) is cut into N consecutive windows of
    T [s] (10 s by default; incomplete tail dropped) and each window's mean square
    m_i = (1/T) ∫_window x² dt and r.m.s. √m_i are formed (unweighted: the test is about the
    model's response, whichever weighting a report applies later).

Statistical bandwidth and the spread of a window mean square [1]_ (ch. 8)
    For a stationary zero-mean Gaussian x with one-sided PSD S(f) and autocorrelation R(τ),
    Cov[x²(t), x²(s)] = 2R(t − s)², so for T much longer than the correlation time

        Var[m] = (2/T) ∫ R(τ)² dτ = (1/T) ∫₀^∞ S(f)² df      (Parseval, one-sided S)
        ε² = Var[m] / E[m]² = ∫S² df / (T (∫S df)²) = 1 / (B_e T),
        B_e = (∫S df)² / ∫S² df                               (statistical bandwidth),

    exactly B for white noise band-limited to a band of width B.  m is a weighted sum of many
    squared Gaussians: it is modelled as (E[m]/ν) χ²_ν with the same relative variance,
    ν = 2 B_e T degrees of freedom ([1]_ §8.2 treats the mean-square estimate as χ² with 2BT dof).
    S is estimated from the signal itself: the mean of the Hann-windowed periodograms of the
    same N windows (Welch without overlap, mean removed per window; resolution 1/T, which is
    what a mean square over T sees: its exact finite-T variance is that of the Fejér-smoothed
    spectrum).  An average of K periodograms has E[Ŝ²] = S² (1 + 1/K) per bin, so
    ∫S² df is estimated as Σ Ŝ_k² Δf / (1 + 1/K).

Window independence
    Adjacent windows' mean squares are correlated by ρ₁ = ∫₀^{2T} min(τ, 2T − τ) R² dτ /
    (T ∫_{-∞}^{∞} R² dτ) ≈ τ̄ / T with τ̄ the R²-weighted mean lag; for an exponentially decaying
    correlation (a damped mode, R² ∝ e^{−2στ}: B_e = σ) τ̄ = 1/(2σ) and ρ₁ ≈ 1/(4 B_e T).  A ride
    response (modes of 1–30 Hz damped by 5–30 %, broadband road input) has B_e of several Hz,
    B_e T ≥ 20 at T = 10 s and ρ₁ ≤ 0.01: its 10-s windows are nearly independent.  A response
    with B_e T < :data:`MIN_BT` = 2.5 (ρ₁ > 0.1: a correlation time 1/B_e beyond T/2.5, i.e. a
    mode with ζ·f ≲ 0.04 Hz at T = 10 s) is judged *not stationary on the window scale*: its
    window r.m.s. is no stable statistic and the independence both tests rely on fails.  An
    undamped (or ζ = 0.05 %) 24 Hz axle wind-up has B_e ≈ 2πζf ≈ 0.08 Hz; at T = 10 s its
    periodograms resolve it to about 0.5/T (the Hann window's statistical bandwidth), B_e T ≈ 1.

The spread bound: range of N window mean squares
    For N independent m_i ~ (μ/ν) χ²_ν the ratio R = max m / min m does not depend on μ and

        P(R ≤ r) = N ∫₀^∞ f(y) [F(r y) − F(y)]^{N−1} dy = N ∫₀¹ [F(r F⁻¹(u)) − u]^{N−1} du

    (f, F the χ²_ν density and distribution; the range of an i.i.d. sample, [2]_ §2.2 applied to
    ln m).  The bound r_α solves P(R ≤ r_α) = 1 − α, so a stationary Gaussian response of that
    bandwidth exceeds it with probability α exactly (no Bonferroni/Šidák slack); on the r.m.s.
    values the bound is √r_α.  For N = 2 it is closed form: R = max(F, 1/F) with F ~ F(ν, ν), so
    r_α = F⁻¹_{ν,ν}(1 − α/2) (a test).

Trend test: Mann–Kendall
    Kendall's τ between window index and window r.m.s. (:func:`scipy.stats.kendalltau`, exact
    p-value for small N without ties) is the Mann–Kendall trend test [3]_, [4]_: rank based, so it
    needs neither Gaussian window values nor a linear trend, only independent windows (above).
    Its smallest two-sided p-value is 2/N!: with N = 6 windows 0.0028, so α ≥ 0.003 needs N ≥ 6.

:func:`assess` applies both at level α/2 each (union bound: a stationary response fails with
probability ≤ α) plus the bandwidth condition; :func:`stationarity` runs the whole chain on a
record; :class:`WindowStats` accumulates the same window sums block by block for streamed drives
and gives bit-for-bit what :func:`stationarity` gives on the whole record.

References
----------
.. [1] J. S. Bendat, A. G. Piersol, *Random Data: Analysis and Measurement Procedures*, 4th ed.,
   Wiley (2010), ch. 8 (statistical errors of mean-square estimates, B_e T) and §11.5 (Welch).
.. [2] H. A. David, H. N. Nagaraja, *Order Statistics*, 3rd ed., Wiley (2003), §2.2
   (distribution of the sample range).
.. [3] H. B. Mann, "Nonparametric tests against trend", Econometrica 13 (1945) 245–259.
.. [4] M. G. Kendall, *Rank Correlation Methods*, 4th ed., Griffin (1975).
.. [5] P. D. Welch, "The use of fast Fourier transform for the estimation of power spectra",
   IEEE Trans. Audio Electroacoust. 15 (1967) 70–73.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from truckride._validate import positive
from truckride.errors import InputError

__all__ = ["WINDOW_S", "MIN_BT", "ALPHA", "StationarityResult", "WindowStats", "window_mean_squares",
           "statistical_bandwidth", "bandwidth_from_periodograms", "range_ratio_bound", "range_ratio_cdf",
           "trend_pvalue", "assess", "stationarity", "excess_factor", "SUBWINDOWS"]

WINDOW_S = 10.0  #: [s] default window length T
MIN_BT = 5.0  #: smallest B_e T accepted: adjacent windows correlated by ρ₁ ≈ 1/(4 B_e T) ≤ 0.05
ALPHA = 0.01  #: default false-alarm probability of :func:`assess` (both tests together)

# Gauss-Legendre nodes on (0, 1) for the range distribution's u-integral
# (composite: 40 nodes on each of 18 panels graded towards both ends, where the tails live)
def _nodes():
    x, w = np.polynomial.legendre.leggauss(40)
    tail = [1e-12, 1e-10, 1e-8, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1]
    edges = np.array([0.0, *tail, 0.5, *(1.0 - t for t in reversed(tail)), 1.0])
    a, b = edges[:-1, None], edges[1:, None]
    return ((a + b) / 2 + (b - a) / 2 * x).ravel(), ((b - a) / 2 * w).ravel()


_GL_U, _GL_W = _nodes()


@dataclass(frozen=True)
class StationarityResult:
    """What :func:`assess` found.

    Attributes
    ----------
    window_rms : ndarray
        r.m.s. of each window [units of x, e.g. m/s²].
    window_s : float
        Window length T [s].
    ratio : float
        max / min of ``window_rms`` [-] (inf when a window is zero and another is not).
    bound : float
        The largest ratio a stationary Gaussian response of this bandwidth exceeds with
        probability α/2 [-] (:func:`range_ratio_bound` on the mean squares, square-rooted).
    bandwidth_hz : float
        Statistical bandwidth B_e estimated from the signal [Hz].
    dof : float
        ν = 2 B_e T [-].
    trend_p : float
        Two-sided Mann–Kendall p-value of window r.m.s. against time [-].
    trend_tau : float
        Kendall's τ [-] (positive: growing).
    alpha : float
        False-alarm probability the verdict was made at [-].
    stationary : bool
    reason : str
        One sentence: why not, or what was checked.
    """

    window_rms: np.ndarray
    window_s: float
    ratio: float
    bound: float
    bandwidth_hz: float
    dof: float
    trend_p: float
    trend_tau: float
    alpha: float
    stationary: bool
    reason: str

    @property
    def n_windows(self) -> int:
        return int(self.window_rms.size)

    def to_dict(self) -> dict:
        """JSON-able fields (window r.m.s. as a list)."""
        return {"window_rms": [float(v) for v in self.window_rms], "window_s": self.window_s,
                "ratio": self.ratio, "bound": self.bound, "bandwidth_hz": self.bandwidth_hz, "dof": self.dof,
                "trend_p": self.trend_p, "trend_tau": self.trend_tau, "alpha": self.alpha,
                "stationary": self.stationary, "reason": self.reason}


#: sub-windows per window for :func:`excess_factor` (1 s in a 10 s window)
SUBWINDOWS = 10


def _window_samples(fs: float, window_s: float) -> int:
    fs = positive("sampling rate fs", fs, "Hz")
    T = positive("window length", window_s, "s")
    m = int(round(T * fs))
    if m < 4:
        raise InputError(f"window of {T:g} s holds {m} samples at {fs:g} Hz; need at least 4")
    return m


def _as_signal(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.ndim != 1:
        raise InputError(f"signal must be one-dimensional, got shape {x.shape}")
    if not np.isfinite(x).all():
        raise InputError("signal has a non-finite sample; all samples must be finite")
    return x


def window_mean_squares(x, fs: float, window_s: float = WINDOW_S) -> np.ndarray:
    """Mean square of each complete window of ``window_s`` [s]: m_i = mean(x²) over window i.

    Parameters
    ----------
    x : array_like
        Signal [m/s²] (any unit u), 1-D, finite.
    fs : float
        Sampling rate [Hz].
    window_s : float
        Window length T [s] (``round(T fs)`` samples; the incomplete tail is dropped).

    Returns
    -------
    ndarray
        N mean squares [u²], N = ⌊len(x) / (T fs)⌋.
    """
    x = _as_signal(x)
    m = _window_samples(fs, window_s)
    n = x.size // m
    w = x[: n * m].reshape(n, m)
    return np.einsum("ij,ij->i", w, w) / m


@functools.lru_cache(maxsize=8)
def _hann(m: int) -> np.ndarray:
    return np.hanning(m + 1)[:m]  # periodic Hann (scipy.signal.get_window("hann", m))


def _periodograms(w: np.ndarray) -> np.ndarray:
    """Un-normalised Hann periodograms |FFT(hann · (w − mean))|² of the rows of ``w`` (scale
    drops out of B_e)."""
    d = w - w.mean(axis=1, keepdims=True)
    return np.abs(np.fft.rfft(d * _hann(w.shape[1]), axis=1)) ** 2


def bandwidth_from_periodograms(psd_sum, n_averages: int, df: float) -> float:
    """Statistical bandwidth B_e = (∫S df)² / ∫S² df [Hz] from a sum of K periodograms.

    Parameters
    ----------
    psd_sum : array_like
        Sum (or mean) of the K periodograms per frequency bin (any scale).
    n_averages : int
        K [-]: ∫S² is taken as Σ Ŝ² Δf / (1 + 1/K), since E[Ŝ²] = S² (1 + 1/K) for the mean of K
        independent periodograms ([1]_ of the module, §11.5).
    df : float
        Bin spacing Δf [Hz] (1/T).

    Returns
    -------
    float
        B_e [Hz]; nan for an all-zero spectrum.
    """
    s = np.asarray(psd_sum, dtype=float)
    s2 = float(np.sum(s * s)) / (1.0 + 1.0 / int(n_averages))
    if s2 <= 0.0:
        return math.nan
    return float(np.sum(s)) ** 2 / s2 * df


def statistical_bandwidth(x, fs: float, window_s: float = WINDOW_S) -> float:
    """B_e = (∫S df)² / ∫S² df [Hz] of ``x``, S the mean Hann periodogram of its T-windows.

    Parameters
    ----------
    x : array_like
        Signal, 1-D, finite, at least one window long.
    fs : float
        Sampling rate [Hz].
    window_s : float
        Window (segment) length T [s]: the spectrum's resolution 1/T.

    Returns
    -------
    float
        B_e [Hz]: B for white noise band-limited to a band of width B (to O(1/(BT)) at the band's
        edges); nan for a zero signal.

    Raises
    ------
    InputError
        A record shorter than one window.
    """
    x = _as_signal(x)
    m = _window_samples(fs, window_s)
    n = x.size // m
    if n < 1:
        raise InputError(f"record of {x.size / fs:g} s is shorter than one window of {window_s:g} s")
    P = _periodograms(x[: n * m].reshape(n, m))
    return bandwidth_from_periodograms(P.sum(axis=0), n, fs / m)


def _range_cdf(r: float, n_windows: int, half_dof: float, y: np.ndarray) -> float:
    """N ∫₀¹ [F(r F⁻¹(u)) − u]^{N−1} du with y = F⁻¹(u) at the Gauss–Legendre nodes (F of χ²_ν,
    ``half_dof`` = ν/2, y in units of 2: F(y) = P(ν/2, y), the regularised lower incomplete gamma)."""
    from scipy.special import gammainc

    g = np.clip(gammainc(half_dof, r * y) - _GL_U, 0.0, 1.0)
    return float(min(1.0, n_windows * np.sum(_GL_W * g ** (n_windows - 1))))


def _quantiles(half_dof: float) -> np.ndarray:
    from scipy.special import gammaincinv

    return gammaincinv(half_dof, _GL_U)


def range_ratio_cdf(r: float, n_windows: int, dof: float) -> float:
    """P(max m / min m ≤ r) for ``n_windows`` independent m ~ χ²_ν (module notes) [-].

    Computed as N ∫₀¹ [F(r F⁻¹(u)) − u]^{N−1} du by composite Gauss–Legendre quadrature (760 nodes graded towards u = 0 and 1)
    (agrees with adaptive quadrature of the y-form to 1e-8, tested).
    """
    if r <= 1.0:
        return 0.0
    return _range_cdf(float(r), int(n_windows), dof / 2.0, _quantiles(dof / 2.0))


@functools.lru_cache(maxsize=4096)
def _bound_ms(n_windows: int, dof: float, alpha: float) -> float:
    from scipy.optimize import brentq

    a, y = dof / 2.0, _quantiles(dof / 2.0)
    target = 1.0 - alpha
    hi = 2.0
    while _range_cdf(hi, n_windows, a, y) < target:
        hi *= 2.0
        if hi > 1e300:
            return math.inf
    return float(brentq(lambda r: _range_cdf(r, n_windows, a, y) - target, 1.0, hi, xtol=1e-10, rtol=1e-10))


def range_ratio_bound(n_windows: int, dof: float, alpha: float) -> float:
    """The max/min ratio of N window mean squares that a stationary Gaussian response exceeds with
    probability ``alpha`` [-].

    Solves P(R ≤ r) = 1 − α for R = max m / min m of N independent m ~ χ²_ν
    (:func:`range_ratio_cdf`).  The bound on the window r.m.s. ratio is its square root.

    Parameters
    ----------
    n_windows : int
        N ≥ 2.
    dof : float
        ν = 2 B_e T > 0.
    alpha : float
        False-alarm probability in (0, 1).

    Returns
    -------
    float
        r_α ≥ 1 [-].

    Raises
    ------
    InputError
        N < 2, ν ≤ 0 or α outside (0, 1).

    Examples
    --------
    >>> round(range_ratio_bound(2, 20.0, 0.05), 3)            # F(20, 20) quantile 0.975
    2.464
    """
    n = int(n_windows)
    if n != n_windows or n < 2:
        raise InputError(f"range bound needs a whole number of windows >= 2, got {n_windows!r}")
    if not (dof > 0.0 and math.isfinite(dof)):
        raise InputError(f"degrees of freedom must be finite and > 0, got {dof!r}")
    if not 0.0 < alpha < 1.0:
        raise InputError(f"false-alarm probability alpha must lie in (0, 1), got {alpha!r}")
    return _bound_ms(n, round(float(dof), 6), float(alpha))


def trend_pvalue(values) -> tuple[float, float]:
    """Mann–Kendall trend test of a sequence against its index: (Kendall's τ, two-sided p) [-].

    :func:`scipy.stats.kendalltau` of (index, value): exact p-value for N < 50 without ties,
    normal approximation otherwise.  A constant sequence gives (0, 1).
    """
    from scipy import stats

    v = np.asarray(values, dtype=float)
    if v.size < 3 or np.ptp(v) == 0.0:
        return 0.0, 1.0
    res = stats.kendalltau(np.arange(v.size), v)
    return float(res.statistic), float(res.pvalue)


def excess_factor(rel_var, bandwidth_hz: float, sub_s: float) -> float:
    """How much more a record's short-time mean square varies than a Gaussian response's: g [-].

    ``rel_var`` holds, per window, the relative variance of the mean squares of its
    :data:`SUBWINDOWS` sub-windows of ``sub_s`` seconds; a Gaussian response of statistical
    bandwidth B_e has 1/(B_e T_sub) there (Bendat & Piersol [1]_ §8.2, the estimate of the last
    equation of the module notes at T_sub).  Their ratio, averaged over the windows, is g ≥ 1
    (a Gaussian record gives 1 within its scatter, clipped to 1).  Why inside the windows: a slowly
    wandering amplitude (the defect the check is for) moves the windows' mean squares, not the
    spread of the sub-windows within one, so g does not hide it; an impulsive but stationary
    response (a leaf's stick–slip, lift-off knocks: within-window kurtosis ~6 on the thesis truck's
    frame roll readings on class D) spreads both, and its windows are then judged on ν = 2 B_e T / g
    degrees of freedom instead of being called non-stationary.
    """
    r = np.asarray(rel_var, dtype=float)
    r = r[np.isfinite(r)]
    if r.size == 0 or not (bandwidth_hz > 0.0 and math.isfinite(bandwidth_hz)):
        return 1.0
    return max(1.0, float(np.mean(r)) * bandwidth_hz * float(sub_s))


def assess(mean_squares, bandwidth_hz: float, window_s: float = WINDOW_S, *, alpha: float = ALPHA,
           min_bt: float = MIN_BT, unit: str = "m/s^2", excess: float = 1.0) -> StationarityResult:
    """Verdict on N window mean squares of a response with statistical bandwidth B_e.

    Not stationary when (module notes): B_e T < ``min_bt`` (correlation time beyond the window);
    or the Mann–Kendall p < α/2; or max/min of the window r.m.s. > √r_{α/2}(N, ν = 2 B_e T).
    A stationary Gaussian response with B_e T ≥ ``min_bt`` fails with probability ≤ α.

    Parameters
    ----------
    mean_squares : array_like
        N ≥ 3 window mean squares [u²] (:func:`window_mean_squares`).
    bandwidth_hz : float
        B_e [Hz] (:func:`statistical_bandwidth`); nan for a zero signal.
    window_s : float
        T [s].
    alpha : float
        False-alarm probability in (0, 1).
    min_bt : float
        Smallest B_e T accepted [-].
    excess : float
        g of :func:`excess_factor` (≥ 1; 1: a Gaussian response): the window mean squares are judged
        on ν = 2 B_e T / g degrees of freedom.
    unit : str
        Unit of the r.m.s. in ``reason``.

    Returns
    -------
    StationarityResult

    Raises
    ------
    InputError
        Fewer than 3 windows, a negative mean square, alpha outside (0, 1).
    """
    ms = np.asarray(mean_squares, dtype=float)
    if ms.ndim != 1 or ms.size < 3:
        raise InputError(f"stationarity needs at least 3 windows, got {ms.size}")
    if not (np.isfinite(ms).all() and (ms >= 0).all()):
        raise InputError("window mean squares must be finite and >= 0")
    if not 0.0 < alpha < 1.0:
        raise InputError(f"false-alarm probability alpha must lie in (0, 1), got {alpha!r}")
    T = positive("window length", window_s, "s")
    rms = np.sqrt(ms)
    n = rms.size
    lo, hi = float(rms.min()), float(rms.max())
    span = f"window r.m.s. from {lo:.3g} to {hi:.3g} {unit}"

    def out(ratio, bound, dof, tau, p, ok, why):
        return StationarityResult(rms, T, ratio, bound, float(bandwidth_hz), dof, p, tau, float(alpha), ok, why)

    if hi == 0.0 or not math.isfinite(bandwidth_hz):
        return out(1.0, math.inf, math.nan, 0.0, 1.0, True, "zero signal: nothing to judge")
    ratio = hi / lo if lo > 0.0 else math.inf
    bt = bandwidth_hz * T
    # a non-Gaussian (impulsive) response's mean square varies more than a Gaussian one's of the same
    # bandwidth: g = excess_factor > 1 divides the degrees of freedom (the χ² of the same variance)
    g = float(excess) if math.isfinite(excess) and excess > 1.0 else 1.0
    dof = 2.0 * bt / g
    tau, p = trend_pvalue(rms)
    if bt < min_bt:
        return out(ratio, math.inf, dof, tau, p, False,
                   f"{span}: statistical bandwidth {bandwidth_hz:.3g} Hz gives B_e T = {bt:.2g} < {min_bt:g}, "
                   f"a correlation time beyond the {T:g} s window (a lightly damped mode)")
    bound = math.sqrt(range_ratio_bound(n, dof, alpha / 2))
    if p < alpha / 2:
        return out(ratio, bound, dof, tau, p, False,
                   f"{span}: {'rising' if tau > 0 else 'falling'} trend (Mann-Kendall p = {p:.2g} < {alpha / 2:.2g})")
    if ratio > bound:
        return out(ratio, bound, dof, tau, p, False,
                   f"{span}: max/min {ratio:.3g} above {bound:.3g}, the stationary bound for B_e = "
                   f"{bandwidth_hz:.3g} Hz over {n} windows of {T:g} s (false alarm {alpha / 2:.2g})")
    return out(ratio, bound, dof, tau, p, True,
               f"{span}: max/min {ratio:.3g} within {bound:.3g}, no trend (p = {p:.2g}), B_e T = {bt:.3g}")


def stationarity(x, fs: float, window_s: float = WINDOW_S, *, alpha: float = ALPHA, min_bt: float = MIN_BT,
                 unit: str = "m/s^2") -> StationarityResult:
    """Window r.m.s., trend and spread test of a record (module notes): :func:`assess` of its
    :func:`window_mean_squares` and :func:`statistical_bandwidth`.

    Parameters
    ----------
    x : array_like
        Signal [m/s²], 1-D, finite, zero-mean dynamic response, at least 3 windows long.
    fs : float
        Sampling rate [Hz].
    window_s : float
        Window length T [s].
    alpha, min_bt, unit
        As :func:`assess`.

    Returns
    -------
    StationarityResult

    Raises
    ------
    InputError
        Fewer than 3 whole windows, a non-finite sample, bad fs / T / alpha.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.random.default_rng(0).standard_normal(200_000)      # white, B_e = 500 Hz
    >>> r = stationarity(x, 1000.0)
    >>> r.n_windows, r.stationary, round(r.bandwidth_hz, -1)
    (20, True, 500.0)
    """
    w = WindowStats(fs, 1, window_s)
    w.update(_as_signal(x)[:, None])
    return w.result(alpha=alpha, min_bt=min_bt, unit=unit)[0]


class WindowStats:
    """Window mean squares and periodograms of k channels, fed block by block (streamed drives).

    Keeps per channel the running sum of the current window's samples (at most one window,
    ``round(T fs)`` samples, is held), the list of complete windows' mean squares and the sum of
    their Hann periodograms, so any split of the record gives exactly what :func:`stationarity`
    gives on the whole of it.

    Parameters
    ----------
    fs : float
        Sampling rate [Hz].
    n_channels : int
        Columns k of each block.
    window_s : float
        T [s].
    skip : int
        Leading samples not used (run-in) [-].
    """

    def __init__(self, fs: float, n_channels: int, window_s: float = WINDOW_S, *, skip: int = 0):
        self.fs = positive("sampling rate fs", fs, "Hz")
        self.window_s = positive("window length", window_s, "s")
        self.m = _window_samples(self.fs, self.window_s)
        self.k = int(n_channels)
        if self.k < 1 or self.k != n_channels or int(skip) != skip or skip < 0:
            raise InputError(f"window statistics need n_channels >= 1 and skip >= 0 whole, got {n_channels!r}, {skip!r}")
        self._skip = int(skip)
        self._buf = np.empty((0, self.k))
        self._ms: list[np.ndarray] = []
        self._rel: list[np.ndarray] = []
        self.m_sub = self.m // SUBWINDOWS
        self._psd = np.zeros((self.k, self.m // 2 + 1))

    def update(self, block) -> None:
        """Feed samples of shape (n, k) (or (n,) for one channel) [u]."""
        x = np.asarray(block, dtype=float)
        if x.ndim == 1 and self.k == 1:
            x = x[:, None]
        if x.ndim != 2 or x.shape[1] != self.k:
            raise InputError(f"window statistics block has shape {x.shape}; it takes (n, {self.k})")
        if self._skip:
            d = min(self._skip, x.shape[0])
            x, self._skip = x[d:], self._skip - d
        x = np.concatenate([self._buf, x]) if self._buf.size else x
        n = x.shape[0] // self.m
        if n:
            w = x[: n * self.m].reshape(n, self.m, self.k).transpose(2, 0, 1)  # (k, n, m)
            self._ms.append(np.einsum("kij,kij->ik", w, w) / self.m)
            # sub-window mean squares inside each window: their relative variance measures how
            # impulsive the record is on the short scale (see excess_factor)
            ms_ = self.m_sub
            sub = (w[:, :, : SUBWINDOWS * ms_].reshape(self.k, n, SUBWINDOWS, ms_) ** 2).mean(axis=3)  # (k, n, S)
            mean = sub.mean(axis=2)
            with np.errstate(invalid="ignore", divide="ignore"):
                rel = sub.var(axis=2, ddof=1) / mean**2
            self._rel.append(np.where(mean > 0, rel, np.nan).T)
            for c in range(self.k):
                for P in _periodograms(w[c]):  # one window at a time: the same sums whatever the blocks
                    self._psd[c] += P
        self._buf = x[n * self.m:].copy()

    @property
    def n_windows(self) -> int:
        return sum(a.shape[0] for a in self._ms)

    def mean_squares(self) -> np.ndarray:
        """(N, k) mean squares of the complete windows so far [u²]."""
        return np.concatenate(self._ms) if self._ms else np.empty((0, self.k))

    def bandwidths(self) -> np.ndarray:
        """B_e per channel [Hz] (nan before the first window or for a zero channel)."""
        n = self.n_windows
        if n == 0:
            return np.full(self.k, math.nan)
        return np.array([bandwidth_from_periodograms(self._psd[c], n, self.fs / self.m) for c in range(self.k)])

    def result(self, *, alpha: float = ALPHA, min_bt: float = MIN_BT, unit: str = "m/s^2") -> list[StationarityResult]:
        """:func:`assess` per channel.

        Raises
        ------
        InputError
            Fewer than 3 complete windows.
        """
        n = self.n_windows
        if n < 3:
            raise InputError(f"stationarity needs at least 3 windows of {self.window_s:g} s, got {n}")
        ms, be, g = self.mean_squares(), self.bandwidths(), self.excess_factors()
        return [assess(ms[:, c], be[c], self.window_s, alpha=alpha, min_bt=min_bt, unit=unit, excess=g[c])
                for c in range(self.k)]

    def excess_factors(self) -> np.ndarray:
        """g per channel [-]: the variance of the mean square over a sub-window (T / :data:`SUBWINDOWS`)
        observed inside the windows, over what a Gaussian response of bandwidth B_e gives there,
        1/(B_e T_sub) relative; at least 1 (:func:`excess_factor`)."""
        be = self.bandwidths()
        if not self._rel:
            return np.ones(self.k)
        rel = np.concatenate(self._rel)  # (N, k)
        return np.array([excess_factor(rel[:, c], be[c], self.m_sub / self.fs) for c in range(self.k)])
