"""The instrument chain verified the way ISO 8041-1:2017 verifies human-vibration meters."""

import csv
import math
from pathlib import Path

import numpy as np
import pytest
import scipy.fft

import truckride.data as _reference_data
from truckride.comfort import mtvv, rms, running_rms, vdv, weight
from truckride.comfort.iso8041 import sawtooth_burst, switched_sine
from truckride.comfort.weighting import band_limiting_response

DATA = Path(_reference_data.__file__).parent  # the reference data shipped in the package (truckride/data)
FS = 1000.0  # the rate truckride simulations deliver
# ISO 8041-1 Table 8 tolerances: 10 % (r.m.s., MTVV), 12 % (VDV)
TOL = {"rms": 0.10, "vdv": 0.12, "mtvv_linear": 0.10, "mtvv_exponential": 0.10}


def _table8():
    lines = [ln for ln in (DATA / "iso8041_sawtooth_burst.csv").read_text().splitlines() if not ln.startswith("#")]
    return list(csv.DictReader(lines))


def _indications(aw, fs):
    return {"rms": rms(aw), "vdv": vdv(aw, fs), "mtvv_linear": mtvv(aw, fs, 1.0, method="linear"), "mtvv_exponential": mtvv(aw, fs, 1.0)}


def _band_limited(a, fs):
    n = a.size
    nfft = scipy.fft.next_fast_len(2 * n)
    spec = scipy.fft.rfft(a, nfft)
    return scipy.fft.irfft(spec * band_limiting_response("Wk", np.arange(spec.size) * fs / nfft), nfft)[:n]


def test_sawtooth_signal_geometry():
    t, a = sawtooth_burst(FS, 1)
    on = np.flatnonzero(a)
    assert t[on[0]] == pytest.approx(1.0, abs=1.5 / FS)  # first burst at 1 s, rising from 0
    step = 2 * (100 / (2 * math.pi)) / FS  # ramp rise per sample (2A per period)
    assert a.max() <= 1.0 and a.min() >= -1.0 and a.max() > 1 - step
    # one cycle of 2π/100 s per burst, six bursts in 60 s
    assert np.count_nonzero(np.diff((a != 0).astype(int)) == 1) == 6


@pytest.mark.parametrize("method", ["fft", "iir"])
def test_sawtooth_burst_table8(method):
    # Every Table 8 cell (band-limiting, Wb, Wc, Wd, We, Wj, Wk x 1, 2, 4, 8, 16 cycles and
    # continuous x r.m.s., VDV, MTVV lin/exp) within the standard's tolerance at fs = 1 kHz.
    # Measured worst deviation 2.3 % (fft) / 2.3 % (iir): checked below at 3 %.
    worst = 0.0
    for r in _table8():
        cycles = int(r["cycles"]) or None
        if method == "iir" and r["weighting"] == "band-limiting":
            continue
        _, a = sawtooth_burst(FS, cycles)
        aw = _band_limited(a, FS) if r["weighting"] == "band-limiting" else weight(a, FS, r["weighting"], method=method)
        got = _indications(aw, FS)
        for q, tol in TOL.items():
            dev = got[q] / float(r[q]) - 1
            assert abs(dev) <= tol, (r["weighting"], cycles, q, got[q], r[q])
            worst = max(worst, abs(dev))
    assert worst < 0.03


@pytest.mark.parametrize("method,expect,tol", [("linear", 0.99, 0.05), ("exponential", 4.61, 0.25)])
def test_running_rms_decay_time(method, expect, tol):
    # ISO 8041-1 Tables 10/11: after a steady reference sinusoid (100 rad/s) is switched off the
    # 1 s running r.m.s. falls to 10 % in 0.99 ± 0.05 s (linear) or 4.61 ± 0.25 s (exponential;
    # closed form 2τ ln 10 = 4.605 s). Measured through the whole Wk chain.
    f = 100 / (2 * math.pi)
    t, a = switched_sine(FS, f, 0.0, 20.0, 30.0)
    y = running_rms(weight(a, FS, "Wk"), FS, 1.0, method=method)
    k_off = int(20.0 * FS)
    k10 = k_off + int(np.argmax(y[k_off:] <= 0.1 * y[k_off - 1]))
    decay = t[k10] - t[k_off]
    assert abs(decay - expect) <= tol
    if method == "exponential":
        assert decay == pytest.approx(2 * math.log(10), abs=0.02)


@pytest.mark.parametrize("tb", [0.25, 0.5, 1.0, 2.0, 4.0])
def test_tone_burst_running_rms(tb):
    # Tone burst of duration Tb at the 100 rad/s reference frequency. Closed forms (from rest):
    # exponential: MTVV² = A²/2·(1 − e^{−Tb/τ}) (the 2ω ripple adds ≤ 1/√(1+(2ωτ)²) = 0.5 %);
    # linear 1 s window: MTVV² = A²/2·min(Tb, τ)/τ. Unweighted signal: tolerance 0.6 %; through
    # Wk (|W| = 0.767 at 15.9 Hz, switch-on transients of ~0.1 s): 3 %.
    A, f, tau = 1.0, 100 / (2 * math.pi), 1.0
    _, a = switched_sine(FS, f, 1.0, 1.0 + tb, 8.0, A)
    exp_ = A / math.sqrt(2) * math.sqrt(1 - math.exp(-tb / tau))
    lin_ = A / math.sqrt(2) * math.sqrt(min(tb, tau) / tau)
    assert mtvv(a, FS, tau) == pytest.approx(exp_, rel=6e-3)
    assert mtvv(a, FS, tau, method="linear") == pytest.approx(lin_, rel=6e-3)
    from truckride.comfort import frequency_response

    W = abs(frequency_response("Wk", f))
    aw = weight(a, FS, "Wk")
    assert mtvv(aw, FS, tau) == pytest.approx(W * exp_, rel=0.03)
    assert mtvv(aw, FS, tau, method="linear") == pytest.approx(W * lin_, rel=0.03)
