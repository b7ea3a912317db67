"""truckride.comfort.stationarity: the bound against closed forms, the false-alarm rate on stationary
noise, and the non-stationary signals it must catch (an amplitude ramp, a nearly undamped 24 Hz mode)."""

import math

import numpy as np
import pytest
import scipy.signal
from scipy import integrate, stats

from truckride.comfort.stationarity import (
    MIN_BT,
    WindowStats,
    assess,
    range_ratio_bound,
    range_ratio_cdf,
    stationarity,
    statistical_bandwidth,
    trend_pvalue,
    window_mean_squares,
)
from truckride.errors import InputError

FS = 200.0  # Hz: enough for the 1-40 Hz test bands, cheap enough for hundreds of seeds


def band_noise(rng, n, lo, hi, fs=FS):
    """Ideal band-limited white noise on [lo, hi] Hz (zeroed FFT bins): B_e = hi - lo exactly."""
    X = np.fft.rfft(rng.standard_normal(n))
    f = np.fft.rfftfreq(n, 1 / fs)
    X[(f < lo) | (f > hi)] = 0.0
    return np.fft.irfft(X, n)


def oscillator(rng, n, f0, zeta, fs=1000.0):
    """Acceleration-like response of a lightly damped oscillator driven by white noise (bilinear
    resonator), started from rest and run for 60 s first so it is in its stationary regime."""
    w = 2 * np.pi * f0
    b, a = scipy.signal.bilinear([w * w], [1.0, 2 * zeta * w, w * w], fs)
    k = int(60 * fs)
    return scipy.signal.lfilter(b, a, rng.standard_normal(n + k))[k:]


# ------------------------------------------------------------------------------------ the bound
def test_bound_two_windows_is_the_f_quantile():
    # N = 2: max/min of two chi2_nu/nu is max(F, 1/F), F ~ F(nu, nu): r = F^-1(1 - alpha/2)
    for nu, a in ((4.0, 0.05), (20.0, 0.01), (150.0, 0.001)):
        assert range_ratio_bound(2, nu, a) == pytest.approx(stats.f.ppf(1 - a / 2, nu, nu), rel=1e-6)


def test_range_cdf_against_adaptive_quadrature():
    # the y-form N int f(y) [F(ry) - F(y)]^(N-1) dy by scipy.integrate.quad (another algorithm)
    for n, nu, r in ((16, 100.0, 2.0), (6, 10.0, 6.9), (30, 4.0, 80.0)):
        def f(y, n=n, nu=nu, r=r):
            return n * stats.chi2.pdf(y, nu) * (stats.chi2.cdf(r * y, nu) - stats.chi2.cdf(y, nu)) ** (n - 1)

        ref = integrate.quad(f, 0, np.inf, limit=500)[0]
        assert range_ratio_cdf(r, n, nu) == pytest.approx(ref, abs=1e-7)


def test_bound_against_monte_carlo_chi2():
    rng = np.random.default_rng(0)
    n, nu, a = 16, 40.0, 0.05
    m = rng.chisquare(nu, (100_000, n))
    frac = np.mean(m.max(1) / m.min(1) > range_ratio_bound(n, nu, a))
    assert abs(frac - a) < 4 * math.sqrt(a * (1 - a) / 100_000)  # 4 binomial sigma


def test_bandwidth_of_band_limited_white_noise_and_mean_square_spread():
    """B_e of ideal band-limited white noise is its width B; the window mean squares then have
    relative standard deviation 1/sqrt(B T) (Bendat & Piersol ch. 8)."""
    rng = np.random.default_rng(1)
    T, B = 2.0, 10.0
    x = band_noise(rng, int(2000 * T * FS), 5.0, 5.0 + B)  # 2000 windows
    be = statistical_bandwidth(x, FS, T)
    # Hann resolution blurs each band edge by ~1/T: B_e - B = O(1/T) (here 0.5 Hz of 10 Hz at most)
    assert be == pytest.approx(B, rel=0.05)
    ms = window_mean_squares(x, FS, T)
    eps = ms.std() / ms.mean()
    # the spread of the sample std of 2000 values is ~1.6 % (chi2 kurtosis); 5 % covers 3 sigma
    assert eps == pytest.approx(1 / math.sqrt(B * T), rel=0.05)
    # the sample range of the window r.m.s. vs the derived bound: ~ alpha quantile sits above
    r = stationarity(x[: int(16 * 10 * FS)], FS, 10.0)
    assert r.bound == pytest.approx(math.sqrt(range_ratio_bound(16, 2 * r.bandwidth_hz * 10, 0.005)))
    assert r.bandwidth_hz == pytest.approx(B, rel=0.1)


def test_oscillator_bandwidth_is_2_pi_zeta_f():
    # statistical bandwidth of a single mode driven by white noise: B_e = 2 pi zeta f_n (Lorentzian)
    rng = np.random.default_rng(2)
    x = oscillator(rng, 400_000, 20.0, 0.02)
    assert statistical_bandwidth(x, 1000.0, 10.0) == pytest.approx(2 * np.pi * 0.02 * 20.0, rel=0.15)


# -------------------------------------------------------------------------- false-alarm rate
@pytest.mark.parametrize("alpha", [0.05, 0.2])
def test_false_alarm_rate_on_stationary_noise(alpha):
    """Filtered Gaussian noise (1-40 Hz, B_e ~ 39 Hz): fails in a fraction alpha of seeds or less
    (the two tests at alpha/2 each: a union bound, near alpha since they are nearly disjoint)."""
    n_seeds, fails, ratio_fails = 200, 0, 0
    for seed in range(n_seeds):
        x = band_noise(np.random.default_rng(100 + seed), int(16 * 10 * FS), 1.0, 40.0)
        r = stationarity(x, FS, 10.0, alpha=alpha)
        fails += not r.stationary
        ratio_fails += r.ratio > r.bound
    sd = math.sqrt(alpha * (1 - alpha) / n_seeds)
    assert alpha - 3.5 * sd < fails / n_seeds < alpha + 3.5 * sd
    assert abs(ratio_fails / n_seeds - alpha / 2) < 3.5 * math.sqrt(alpha / 2 * (1 - alpha / 2) / n_seeds)


def test_trend_test_size():
    # Mann-Kendall on i.i.d. values: p < 0.05 in 5 % of sequences (exact distribution)
    rng = np.random.default_rng(3)
    p = np.array([trend_pvalue(rng.standard_normal(15))[1] for _ in range(1000)])
    assert abs(np.mean(p < 0.05) - 0.05) < 3.5 * math.sqrt(0.05 * 0.95 / 1000)


# ---------------------------------------------------------------- what it must catch
def test_linear_amplitude_ramp_fails_on_its_trend():
    rng = np.random.default_rng(4)
    n = int(16 * 10 * FS)
    x = band_noise(rng, n, 1.0, 40.0) * np.linspace(1.0, 1.5, n)
    r = stationarity(x, FS, 10.0)
    assert not r.stationary
    assert r.trend_p < 1e-4 and r.trend_tau > 0.8
    assert "rising trend" in r.reason and r.reason.startswith("window r.m.s. from ")


def test_nearly_undamped_24hz_mode_fails():
    """A 24 Hz mode with zeta = 0.0005 driven by white noise (the undamped axle wind-up of issue 20):
    correlation time 1/(2 pi zeta f) = 13 s, beyond the 10 s window: the window r.m.s. wanders."""
    for seed in (5, 6, 7):
        x = oscillator(np.random.default_rng(seed), 160_000, 24.0, 0.0005)
        r = stationarity(x, 1000.0, 10.0)
        assert not r.stationary, r.reason
        assert r.bandwidth_hz * 10.0 < MIN_BT
        assert "correlation time beyond the 10 s window" in r.reason


def test_well_damped_mode_plus_broadband_passes():
    # a ride-like response: a 10 Hz mode damped 10 % on a broadband floor
    ok = 0
    for seed in range(10):
        rng = np.random.default_rng(20 + seed)
        x = oscillator(rng, 160_000, 10.0, 0.1) + 0.3 * band_noise(rng, 160_000, 1.0, 40.0, fs=1000.0)
        ok += stationarity(x, 1000.0, 10.0).stationary
    assert ok >= 9  # alpha = 1 %: one failure in ten would already be unlikely


# --------------------------------------------------------------------------- mechanics
def test_streamed_windows_equal_the_whole_record():
    rng = np.random.default_rng(8)
    x = np.column_stack([band_noise(rng, 12_345, 1.0, 30.0), oscillator(rng, 12_345, 24.0, 0.01, fs=FS)])
    w = WindowStats(FS, 2, 5.0, skip=345)
    for blk in np.array_split(x, 7):
        w.update(blk)
    for c in range(2):
        ref = stationarity(x[345:, c], FS, 5.0)
        got = w.result()[c]
        np.testing.assert_array_equal(got.window_rms, ref.window_rms)
        assert got.bandwidth_hz == ref.bandwidth_hz and got.bound == ref.bound and got.reason == ref.reason


def test_window_mean_squares_closed_form():
    x = np.repeat([1.0, 2.0, 3.0], 10)  # three windows of 1 s at 10 Hz, then a dropped tail
    np.testing.assert_allclose(window_mean_squares(np.r_[x, 9.0], 10.0, 1.0), [1.0, 4.0, 9.0])


def test_zero_signal_is_stationary():
    r = stationarity(np.zeros(4000), 100.0, 10.0)
    assert r.stationary and r.reason == "zero signal: nothing to judge"


def test_bad_input():
    with pytest.raises(InputError, match="at least 3 windows of 10 s, got 2"):
        stationarity(np.ones(2000), 100.0, 10.0)
    with pytest.raises(InputError, match="non-finite"):
        stationarity(np.r_[np.ones(4000), np.nan], 100.0, 10.0)
    with pytest.raises(InputError, match="alpha must lie in"):
        assess(np.ones(5), 3.0, alpha=1.5)
    with pytest.raises(InputError, match="windows >= 2"):
        range_ratio_bound(1, 10.0, 0.05)
    with pytest.raises(InputError, match="degrees of freedom"):
        range_ratio_bound(5, 0.0, 0.05)


def _bursty(seed, n=300_000, fs=1000.0):
    """Stationary but impulsive: white noise band-limited to 50 Hz, switched on in random 0.2 s bursts
    (a quarter of the time) — the statistics of stick–slip knocks, not of a wandering amplitude."""
    import scipy.signal

    rng = np.random.default_rng(seed)
    b, a = scipy.signal.butter(4, 50.0, fs=fs)
    x = scipy.signal.lfilter(b, a, rng.standard_normal(n))
    on = np.repeat(rng.random(n // 200) < 0.25, 200)[:n]
    return x * (0.2 + on)


def test_impulsive_stationary_records_pass_on_their_excess_factor():
    """The excess factor g (sub-window mean squares' relative variance over the Gaussian 1/(B_e T_sub))
    is ~1 for Gaussian noise and well above 1 for bursty noise; judged on ν = 2 B_e T / g the bursty
    records are stationary, judged as Gaussian (g = 1) most of them are not."""
    from truckride.comfort.stationarity import WindowStats, assess

    g_gauss = WindowStats(1000.0, 1)
    g_gauss.update(np.random.default_rng(1).standard_normal(300_000))
    assert g_gauss.excess_factors()[0] == pytest.approx(1.0, abs=0.15)
    passed_g = passed_gauss = 0
    for seed in range(10):
        w = WindowStats(1000.0, 1)
        w.update(_bursty(seed))
        g = w.excess_factors()[0]
        assert g > 2.0
        passed_g += w.result(alpha=0.01)[0].stationary
        passed_gauss += assess(w.mean_squares()[:, 0], w.bandwidths()[0], alpha=0.01).stationary
    assert passed_g >= 9 and passed_gauss <= 5, (passed_g, passed_gauss)


def test_a_wandering_amplitude_is_not_hidden_by_the_excess_factor():
    """A Gaussian response whose amplitude drifts by 2x over the record (on minutes, not inside a
    window) keeps g ~ 1 and still fails."""
    from truckride.comfort.stationarity import WindowStats

    x = np.random.default_rng(3).standard_normal(300_000) * np.linspace(1.0, 2.0, 300_000)
    w = WindowStats(1000.0, 1)
    w.update(x)
    assert w.excess_factors()[0] == pytest.approx(1.0, abs=0.15)
    assert not w.result(alpha=0.01)[0].stationary
