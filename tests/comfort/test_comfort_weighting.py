"""Weightings against the standard's tables and the digital realisations against the analogue definition."""

import csv
from pathlib import Path

import numpy as np
import pytest

import truckride.data as _reference_data
from truckride.comfort import WEIGHTINGS, frequency_response, weight, weighting_sos
from truckride.comfort.weighting import band_limiting_response
from truckride.errors import InputError

DATA = Path(_reference_data.__file__).parent  # the reference data shipped in the package (truckride/data)
NOMINAL = [0.5, 0.63, 0.8, 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8, 10, 12.5, 16, 20, 25, 31.5, 40, 50, 63, 80]


def _rows(name):
    lines = [ln for ln in (DATA / name).read_text().splitlines() if not ln.startswith("#")]
    return list(csv.DictReader(lines))


def test_iso2631_table3_at_nominal_frequencies():
    # ISO 2631-1 Table 3 (truckride/data/iso2631_table.csv, corrected from thesis Table 3.1) prints
    # factors x1000 to 3 significant figures and dB to 0.01 dB, evaluated at the nominal band
    # frequencies. Tolerance: one unit of the last printed digit (the standard's own rounding
    # of intermediate values leaves two entries, Wk 1.25 and 16 Hz, 0.55 and 0.70 units off),
    # and 0.01 dB for the dB column.
    checked = 0
    for r in _rows("iso2631_table.csv"):
        f = float(r["f_nominal_hz"])
        for w in ("Wk", "Wd", "Wf"):
            if not r[f"{w}_x1000"]:
                continue
            tab = float(r[f"{w}_x1000"])
            got = abs(frequency_response(w, f)) * 1000
            unit = 10 ** (np.floor(np.log10(tab)) - 2)
            assert abs(got - tab) <= unit, (w, f, got, tab)
            assert abs(20 * np.log10(got / 1000) - float(r[f"{w}_dB"])) <= 0.0101, (w, f)
            checked += 1
    assert checked == 30 + 30 + 11


def test_thesis_table_3_1_misprints_are_real():
    # The five corrected cells really disagree with the definition as printed in the thesis.
    assert abs(20 * np.log10(abs(frequency_response("Wd", 0.8)))) < 0.1  # thesis: -0.70 dB
    assert 20 * np.log10(abs(frequency_response("Wd", 3.15))) == pytest.approx(-3.85, abs=0.01)  # thesis: +3.85
    assert abs(frequency_response("Wd", 10.0)) * 1000 == pytest.approx(202, abs=1)  # thesis: 21
    assert 20 * np.log10(abs(frequency_response("Wd", 8.0))) == pytest.approx(-11.93, abs=0.01)  # thesis: -11.3


@pytest.mark.parametrize("w", ["Wb", "Wc", "Wd", "We", "Wf", "Wj", "Wk"])
def test_iso8041_annex_b_exact_band_centres(w):
    # ISO 8041-1 Annex B: 4 significant figures at f = 10^(n/10); tolerance half a unit of the
    # 4th digit plus 1e-9 (pure rounding: the definition must reproduce every cell).
    n_checked = 0
    for r in _rows("iso8041_annexB.csv"):
        if not r[w]:
            continue
        tab = float(r[w])
        got = abs(frequency_response(w, 10 ** (int(r["n"]) / 10)))
        half_unit = 0.5 * 10 ** (np.floor(np.log10(tab)) - 3)
        assert abs(got - tab) <= half_unit * 1.0001 + 1e-9, (w, r["n"], got, tab)
        n_checked += 1
    assert n_checked == (21 if w == "Wf" else 37)


def test_band_limiting_is_butterworth():
    # -3 dB at both corners, unity in the pass band (Annex A, Q1 = 1/sqrt 2)
    h = np.abs(band_limiting_response("Wk", np.array([0.4, 6.3, 100.0])))
    np.testing.assert_allclose(h, [2**-0.5, 1.0, 2**-0.5], rtol=0, atol=2e-4)


def _steady_gain(y, fs, f, t0):
    t = np.arange(y.size) / fs
    m = t >= t0
    basis = np.column_stack([np.sin(2 * np.pi * f * t[m]), np.cos(2 * np.pi * f * t[m])])
    c, *_ = np.linalg.lstsq(basis, y[m], rcond=None)
    return np.hypot(*c)


@pytest.mark.parametrize("w", ["Wk", "Wd", "Wc", "We", "Wj", "Wb"])
def test_fft_weighting_matches_analogue_within_0p1_db(w):
    # Issue requirement: 0.1 dB from 0.5 to 80 Hz at fs = 1 kHz. The FFT realisation is exact,
    # so the measured error is ~1e-8 dB; the assertion is the requirement itself.
    fs = 1000.0
    t = np.arange(int(30 * fs)) / fs
    for f in NOMINAL:
        y = weight(np.sin(2 * np.pi * f * t), fs, w)
        g = _steady_gain(y, fs, f, t0=15.0)  # 15 s = 27 time constants of the 0.4 Hz high-pass
        err_db = 20 * np.log10(g / abs(frequency_response(w, f)))
        assert abs(err_db) < 0.1, (w, f, err_db)
        assert abs(err_db) < 1e-4  # what the method actually achieves


def test_fft_weighting_wf_motion_sickness():
    fs = 100.0
    t = np.arange(int(400 * fs)) / fs
    for f in [0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5]:
        g = _steady_gain(weight(np.sin(2 * np.pi * f * t), fs, "Wf"), fs, f, t0=200.0)
        assert 20 * np.log10(g / abs(frequency_response("Wf", f))) == pytest.approx(0, abs=1e-3)


@pytest.mark.parametrize("w", sorted(set(WEIGHTINGS) - {"Wf"}))
def test_iir_bilinear_prewarped_accuracy(w):
    # The streaming realisation: documented accuracy at fs = 1 kHz is 0.13 dB up to 80 Hz
    # (frequency warping of the 100 Hz low-pass), 0.05 dB up to 40 Hz; at 4 kHz within 0.1 dB
    # everywhere. This is why "fft" is the default (module docstring of digital.py).
    import scipy.signal

    f = np.logspace(np.log10(0.5), np.log10(80), 120)
    for fs, lim, lim40 in ((1000.0, 0.13, 0.05), (4000.0, 0.1, 0.01)):
        _, h = scipy.signal.sosfreqz(weighting_sos(w, fs), worN=f, fs=fs)
        err = np.abs(20 * np.log10(np.abs(h) / np.abs(frequency_response(w, f))))
        assert err.max() < lim, (w, fs, err.max())
        assert err[f <= 40].max() < lim40, (w, fs, err[f <= 40].max())


def test_weight_is_linear_and_causal():
    fs = 1000.0
    x = np.zeros(5000)
    x[2000] = 1.0
    y = weight(x, fs, "Wk")
    # causal up to band-limiting: the response is exact only below Nyquist, so the impulse
    # response rings slightly before t0 (|W(fs/2)| ~ 1e-3 is not 0, a sinc tail decaying as
    # 1/t): < 2e-3 of the peak one sample before, < 1e-4 from 50 ms before (measured 1.6e-3, 9e-5).
    pk = np.max(np.abs(y))
    assert np.max(np.abs(y[:1999])) < 2e-3 * pk
    assert np.max(np.abs(y[:1950])) < 1e-4 * pk
    rng = np.random.default_rng(3)
    a, b = rng.standard_normal(3000), rng.standard_normal(3000)
    np.testing.assert_allclose(weight(2 * a + b, fs, "Wd"), 2 * weight(a, fs, "Wd") + weight(b, fs, "Wd"), atol=1e-12)


def test_bad_inputs():
    with pytest.raises(InputError, match="unknown weighting 'Wz'; allowed: Wk"):
        weight(np.ones(10), 1000, "Wz")
    with pytest.raises(InputError, match=r"fs = 200 Hz is too low for weighting Wk: need fs >= 250 Hz"):
        weight(np.ones(10), 200, "Wk")
    with pytest.raises(InputError, match="non-finite sample"):
        weight(np.array([0.0, np.nan, 1.0]), 1000, "Wk")
    with pytest.raises(InputError, match="non-finite sample"):
        weight(np.array([0.0, np.inf, 1.0]), 1000, "Wk")
    with pytest.raises(InputError, match="at least 2 samples"):
        weight(np.array([]), 1000, "Wk")
    with pytest.raises(InputError, match="unknown weighting method 'fir'"):
        weight(np.ones(10), 1000, "Wk", method="fir")
    with pytest.raises(InputError, match="frequency has a non-finite"):
        frequency_response("Wk", [1.0, np.nan])
