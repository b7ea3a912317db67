"""ISO 2631-5:2004 shock evaluation: reference responses, closed forms, dose algebra, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from truckride.comfort import iso2631_5 as m
from truckride.errors import InputError


def _shock_test_signal(fs: float = 160.0) -> tuple[np.ndarray, np.ndarray]:
    """Trapezoidal shock test signal [m/s²], 2 s: the one Chrono's utest_CH_ISO2631.cpp feeds
    to its ISO 2631-5 filters ("error limits from ISO 8041")."""
    t = np.arange(int(round(2.0 * fs)) + 1) / fs
    a = np.select(
        [t <= 0.05, t <= 0.2, t <= 0.4, t <= 0.5, t <= 0.55],
        [40.0 * t, 2.0, -20.0 * t + 6.0, -2.0, 40.0 * t - 22.0],
        0.0,
    )
    return t, a


# Expected (global max, global min, max after 0.5 s) [m/s²], Chrono utest_CH_ISO2631.cpp,
# tolerance 10 % there; primary ISO 8041 table not seen (UNVERIFIED).
REF_XY = (3.025, -4.048, 2.065)
REF_Z = (1.661, -1.512, 0.308)


@pytest.mark.parametrize("axis,ref", [("x", REF_XY), ("y", REF_XY), ("z", REF_Z)])
def test_spine_response_matches_reference_test_signal(axis, ref):
    _, a = _shock_test_signal()
    A = m.spine_response(a, 160.0, axis)
    got = (A.max(), A.min(), A[80:].max())
    # x/y reproduce the reference to 4 digits; z within 2 % (reference's own tolerance 10 %).
    rtol = 1e-3 if axis != "z" else 0.02
    np.testing.assert_allclose(got, ref, rtol=rtol)


def test_resampled_input_gives_the_same_response():
    # The same shock at 1000 Hz is resampled to 160 Hz; its z peak stays within 3 % (the
    # anti-aliasing FIR rounds the ramp corners).
    _, a160 = _shock_test_signal(160.0)
    _, a1000 = _shock_test_signal(1000.0)
    p160 = m.spine_response(a160, 160.0, "z").max()
    p1000 = m.spine_response(a1000, 1000.0, "z").max()
    assert p1000 == pytest.approx(p160, rel=0.03)
    assert m.spine_response(a1000, 1000.0, "x").size == a160.size


def test_xy_filter_is_the_sdof_of_2125_hz_and_022_damping():
    # Closed form: the difference equation's poles give f_n and ζ, its finite zero is −ω_n/(2ζ).
    p = np.roots(m.XY_A)
    s = np.log(p) * m.FS_MODEL
    wn = abs(s[0])
    zeta = -s[0].real / wn
    assert wn / (2 * math.pi) == pytest.approx(m.XY_FN, rel=0.005)
    assert zeta == pytest.approx(m.XY_ZETA, rel=0.005)
    z0 = np.roots(m.XY_B)
    z_in = z0[np.abs(z0) < 1][0].real
    assert math.log(z_in) * m.FS_MODEL == pytest.approx(-wn / (2 * zeta), rel=0.01)
    # Unit static gain (a steady acceleration reaches the spine unchanged).
    assert m.XY_B.sum() / m.XY_A.sum() == pytest.approx(1.0, abs=2e-4)
    # Frequency response within 2 % of the analogue SDOF below 10 Hz (the ride band of shocks).
    f = np.linspace(0.1, 10.0, 200)
    hd, hs = m.xy_frequency_response(f)
    np.testing.assert_allclose(np.abs(hd), np.abs(hs), rtol=0.02)


def test_peaks_per_half_cycle():
    A = np.array([0.0, 1.0, 3.0, 1.0, -1.0, -5.0, -2.0, 2.0, 0.5, -0.5])
    np.testing.assert_array_equal(m.response_peaks(A, "x"), [0.0, 3.0, 5.0, 2.0, 0.5])
    np.testing.assert_array_equal(m.response_peaks(A, "z"), [3.0, 2.0])  # compression only
    assert m.acceleration_dose([2.0]) == pytest.approx(2.0)
    assert m.acceleration_dose([1.0] * 64) == pytest.approx(64 ** (1 / 6))
    assert m.acceleration_dose([]) == 0.0


def _jolts(fs=500.0, duration=20.0, amp=6.0):
    t = np.arange(0, duration, 1 / fs)
    return amp * np.exp(-((((t % 2.0) - 1.0) / 0.04) ** 2))


def test_daily_dose_scales_with_exposure_time_to_the_sixth_root():
    az = _jolts()
    r1 = m.shock_dose(None, None, az, 500.0, exposure_time=3600.0)
    r8 = m.shock_dose(None, None, az, 500.0, exposure_time=8 * 3600.0)
    assert r1.d_k == r8.d_k
    assert r8.d_kd["z"] / r1.d_kd["z"] == pytest.approx(8 ** (1 / 6), rel=1e-12)
    assert r8.s_ed / r1.s_ed == pytest.approx(8 ** (1 / 6), rel=1e-12)
    # Daily dose by definition: D_kd = D_k (t_d/t_m)^(1/6), S_ed = m_z D_zd for z alone.
    assert r8.d_kd["z"] == pytest.approx(r8.d_k["z"] * (8 * 3600.0 / r8.measured_time) ** (1 / 6))
    assert r8.s_ed == pytest.approx(m.M_K["z"] * r8.d_kd["z"])
    # Ten jolts in 20 s, one compressive peak each (plus the network's small wiggles).
    assert r8.d_k["z"] > 0 and r8.n_peaks["z"] >= 10


def test_sed_combines_axes_with_the_standard_constants():
    az = _jolts()
    ax = 0.5 * _jolts()
    ay = 0.3 * _jolts()
    r = m.shock_dose(ax, ay, az, 500.0, exposure_time=28800.0)
    expect = sum((m.M_K[k] * r.d_kd[k]) ** 6 for k in "xyz") ** (1 / 6)
    assert r.s_ed == pytest.approx(expect, rel=1e-12)
    assert (m.M_K["x"], m.M_K["y"], m.M_K["z"]) == (0.015, 0.035, 0.032)
    assert r.edition == "ISO 2631-5:2004"
    d = r.as_dict()
    assert d["edition"] == "ISO 2631-5:2004" and d["S_ed (MPa)"] == r.s_ed


def test_peaks_come_from_the_spine_response_not_the_seat_signal():
    # A 2 Hz sine near the x model's resonance is amplified (≈ 2.4×): a dose from seat peaks,
    # as Chrono computes it, would be too low by that factor.
    fs = 400.0
    t = np.arange(0, 30, 1 / fs)
    ax = np.sin(2 * math.pi * 2.125 * t)
    r = m.shock_dose(ax, None, None, fs, exposure_time=30.0)
    seat_dose = m.acceleration_dose(m.response_peaks(ax, "x"))
    assert r.d_k["x"] > 2.0 * seat_dose


def test_factor_r_closed_form():
    # One year: R = S_ed N^(1/6) / (S_u,1 − c), S_u,1 = 6.75 − 0.066 (b + 1).
    r = m.factor_r(0.5, start_age=30.0, years=1, days_per_year=240.0)
    assert r == pytest.approx(0.5 * 240 ** (1 / 6) / (6.75 - 0.066 * 31 - 0.25))
    # R grows with S_ed linearly and with more years.
    assert m.factor_r(1.0, years=10) == pytest.approx(2 * m.factor_r(0.5, years=10))
    assert m.factor_r(0.5, years=20) > m.factor_r(0.5, years=10)
    assert m.factor_r(0.0) == 0.0


@pytest.mark.parametrize(
    "call,match",
    [
        (lambda a: m.shock_dose(a, a, a, 100.0, 3600.0), r"fs = 100 Hz is too low.*>= 160 Hz"),
        (lambda a: m.shock_dose(np.r_[a[:-1], np.nan], a, a, 500.0, 3600.0), r"a_x has a non-finite"),
        (lambda a: m.shock_dose(a, a[:-1], a, 500.0, 3600.0), r"equal lengths"),
        (lambda a: m.shock_dose(a, a, a, 500.0, 0.0), r"daily exposure time must be a finite number > 0"),
        (lambda a: m.shock_dose(None, None, None, 500.0, 3600.0), r"at least one of ax, ay, az"),
        (lambda a: m.spine_response(a, 500.0, "w"), r"unknown axis 'w'; allowed: x, y, z"),
        (lambda a: m.factor_r(0.5, start_age=60, years=40), r"falls below the static stress"),
        (lambda a: m.factor_r(0.5, years=0), r"whole number >= 1"),
    ],
)
def test_bad_input_one_line(call, match):
    a = np.zeros(1000)
    with pytest.raises(InputError, match=match) as err:
        call(a)
    assert "\n" not in str(err.value)


def test_daily_dose_from_repeats_states_its_assumption():
    """Issue 24 item 4: a record met N times a day is the same dose as N records' time of exposure."""
    import numpy as np
    import pytest

    from truckride.comfort.iso2631_5 import shock_dose
    from truckride.errors import InputError

    fs = 500.0
    t = np.arange(0, 10, 1 / fs)
    az = 5.0 * np.exp(-(((t % 2.0) - 1.0) / 0.05) ** 2)
    by_n = shock_dose(None, None, az, fs, repeats=100)
    by_t = shock_dose(None, None, az, fs, exposure_time=100 * 10.0)
    assert by_n.s_ed == pytest.approx(by_t.s_ed, rel=1e-12) and by_n.repeats == pytest.approx(100)
    assert by_n.as_dict()["daily repetitions of the record"] == pytest.approx(100)
    assert "repeated 100 times a day" in by_n.assumption
    with pytest.raises(InputError, match="exactly one of exposure_time"):
        shock_dose(None, None, az, fs, exposure_time=3600.0, repeats=3)
    with pytest.raises(InputError, match="exactly one of exposure_time"):
        shock_dose(None, None, az, fs)
