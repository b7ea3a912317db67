"""Range warnings of the modal models (truckride.range_checks, modal part) as the commands give them:
``modal-drive`` on class H at 100 km/h warns of tire lift-off and travel in the time domain and on the
spectral path, class C at 60 km/h gives an empty list; the spectral probabilities against the
Gaussian closed form; the sine study against the steady-state sine's closed form."""

import json
import math

import numpy as np
import pytest
from scipy.stats import norm

from truckride.cli import main
from truckride.errors import InputError
from truckride.modal import build_pitch_plane
from truckride.modal.quarter_car import build_quarter_car
from truckride.modal.response import axle_offsets
from truckride.modal.sine_study import sine_study
from truckride.params import load_quarter_car
from truckride.range_checks import (
    SPECTRAL_MIN_PROBABILITY,
    gaussian_exceedance,
    modal_range_outputs,
    modal_spectral_range,
    modal_spectral_warnings,
)


def _modal_drive(capsys, road, speed, *extra):
    assert main(["modal-drive", "--road", road, "--speed", str(speed), "--length", "1000", "--n", "2",
                 *extra]) == 0
    return capsys.readouterr().out


def test_modal_drive_class_h_at_100_kmh_warns_lift_off_and_travel_on_both_paths(capsys):
    out = json.loads(_modal_drive(capsys, "H", 100, "--json"))
    w = out["warnings"]
    for axle in ("front", "rear"):
        # measured (2000 m, seed 1): tire force negative 42-44 % of the time, travel to 1.1-1.7 m
        assert any(x.startswith(f"linear model: {axle} tire force negative") for x in w), w
        assert any(x.startswith(f"linear model: {axle} suspension compressed beyond its bump clearance 0.075 m")
                   for x in w), w
        assert any(x.startswith(f"linear model: {axle} suspension extended beyond its rebound clearance 0.075 m")
                   for x in w), w
        assert any(x.startswith(f"linear model (spectral): {axle} tire force negative with probability")
                   and "P = Q(F_static/sigma_F)" in x and "zero-mean Gaussian" in x for x in w), w
        r = out["spectral_range"][axle]
        # the probability is the Gaussian tail of the spectral r.m.s., Q(F_static/sigma)
        assert r["p_tire_force_negative"] == pytest.approx(
            0.5 * math.erfc(r["static_tire_force_n"] / (r["tire_force_rms_n"] * math.sqrt(2))), rel=1e-12)
        assert r["p_tire_force_negative"] > 0.3 and r["p_beyond_bump"] > 0.3
        # and a linear response to a Gaussian road is Gaussian: the time-domain fraction agrees
        frac = float(next(x for x in w if x.startswith(f"linear model: {axle} tire force negative"))
                     .split("negative ")[1].split(" %")[0]) / 100
        assert frac == pytest.approx(r["p_tire_force_negative"], abs=0.03)
    assert all("\n" not in x for x in w)
    text = _modal_drive(capsys, "H", 100)
    assert text.count("\nwarning: linear model") == len(w)


def test_modal_drive_class_c_at_60_kmh_gives_an_empty_warnings_list(capsys):
    out = json.loads(_modal_drive(capsys, "C", 60, "--json"))
    assert out["warnings"] == []
    # far inside the range: the largest Gaussian probability is many decades below the threshold
    p = max(v for r in out["spectral_range"].values() for k, v in r.items() if k.startswith("p_"))
    assert p < 1e-9
    assert "warning:" not in _modal_drive(capsys, "C", 60)


def test_gaussian_exceedance_is_the_normal_tail():
    for a in (0.0, 0.5, 1.0, 2.0, 3.0, 5.0):
        for s in (0.01, 1.0, 7.0):
            assert gaussian_exceedance(a * s, s) == pytest.approx(norm.sf(a), rel=1e-12, abs=1e-300)
    assert gaussian_exceedance(1.0, 1.0) == pytest.approx(0.158655253931457, rel=1e-12)  # Q(1)
    assert gaussian_exceedance(-1.0, 1.0) == pytest.approx(1 - 0.158655253931457, rel=1e-12)
    assert (gaussian_exceedance(0.1, 0.0), gaussian_exceedance(-0.1, 0.0)) == (0.0, 1.0)
    with pytest.raises(InputError, match=r"sigma must be a finite number >= 0, got -1"):
        gaussian_exceedance(1.0, -1.0)
    with pytest.raises(InputError, match=r"level must be finite, got inf"):
        gaussian_exceedance(math.inf, 1.0)


def test_spectral_warnings_of_a_known_sigma():
    """Quarter car (static tire load (m_s + m_u) g): sigma_F = F_static/2 gives P = Q(2) = 2.28 %,
    sigma_d = 0.075 m / 3 gives Q(3) = 0.135 % on each side; Q(4) = 3.2e-5 is below the threshold."""
    q = build_quarter_car()
    qp = load_quarter_car("thesis")
    f0 = (qp.sprung_mass + qp.unsprung_mass) * 9.81
    rms = {"tire_force": f0 / 2, "susp_defl": 0.075 / 3}
    r = modal_spectral_range(rms, q)["quarter car"]
    assert r["static_tire_force_n"] == pytest.approx(f0, rel=1e-9)
    assert r["p_tire_force_negative"] == pytest.approx(0.5 * math.erfc(2 / math.sqrt(2)), rel=1e-9)
    assert r["p_beyond_bump"] == pytest.approx(0.5 * math.erfc(3 / math.sqrt(2)), rel=1e-9)
    assert r["p_beyond_rebound"] == r["p_beyond_bump"]
    w = modal_spectral_warnings(rms, q)
    assert len(w) == 3
    assert w[0].startswith("linear model (spectral): quarter car tire force negative with probability 2.28 % "
                           f"(dynamic r.m.s. {f0 / 2:.4g} N, static {f0:.4g} N; P = Q(F_static/sigma_F)")
    assert "compressed beyond its bump clearance 0.075 m with probability 0.135 %" in w[1]
    assert "extended beyond its rebound clearance 0.075 m with probability 0.135 %" in w[2]
    assert modal_spectral_warnings({"tire_force": f0 / 4, "susp_defl": 0.075 / 4}, q) == []  # Q(4) < 1e-4
    assert SPECTRAL_MIN_PROBABILITY == 1e-4
    assert len(modal_spectral_warnings(rms, q, min_probability=0.01)) == 1
    assert len(modal_spectral_warnings(rms, q, clearances={"quarter car": (0.2, 0.2)})) == 1
    with pytest.raises(InputError, match=r"min_probability must be in \(0, 1\), got 0"):
        modal_spectral_warnings(rms, q, min_probability=0.0)
    with pytest.raises(InputError, match=r"clearances\['quarter car'\] must be > 0 m, got \(-0.1, 0.1\)"):
        modal_spectral_range(rms, q, clearances={"quarter car": (-0.1, 0.1)})


def test_range_outputs_of_the_pitch_plane_model():
    m = build_pitch_plane("realistic", 1)
    assert modal_range_outputs(m) == ["front_susp_defl", "front_tire_force", "rear_susp_defl", "rear_tire_force"]
    assert modal_range_outputs(build_quarter_car()) == ["susp_defl", "tire_force"]


def test_sine_study_lift_off_fraction_is_the_steady_sines():
    """A sine tire force of amplitude F_a about the static F_0 < F_a is below -F_0 a fraction
    arccos(F_0/F_a)/pi of the time: the thesis truck's front tire on the 1 cm, 50 rad/s sine
    (F_a 13.8 kN, F_0 12.0 kN: 16.2 %); the realistic truck's tire forces stay below their loads."""
    r = sine_study("thesis", duration=6.0)
    m = build_pitch_plane("thesis", 3, structural_damping=True, driver=True)
    v, w = 60 / 3.6, 50.0
    f = np.array([w / (2 * np.pi)])
    H = m.frf(f, outputs=["front_tire_force"], inputs=[i for i in m.inputs if i.startswith("road_")])
    jw = 2j * np.pi * f
    tot = sum((H[:, 0, 2 * i] + jw * H[:, 0, 2 * i + 1]) * np.exp(-jw * tau)
              for i, tau in enumerate(axle_offsets(m) / v))
    f_a = 0.01 * float(np.abs(tot[0]))
    f_0 = m.static_response(m.gravity_load(9.81))["front_tire_force"]
    expected = math.acos(f_0 / f_a) / math.pi
    line = next(x for x in r["warnings"] if x.startswith("damped: linear model: front tire force negative"))
    assert float(line.split("negative ")[1].split(" %")[0]) / 100 == pytest.approx(expected, abs=0.005)
    assert not any("rear tire" in x for x in r["warnings"])  # 14.6 kN against 32.9 kN
    assert sine_study("realistic", duration=6.0)["warnings"] == []
