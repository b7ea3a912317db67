"""The suspension seat and its EN ISO 7096 / ISO 10326-1 test (truckride.seat).

Runs are short (10-16 s of rig time, a rigid load where the driver is not the point) to keep the
suite fast; tolerances say what limits them.
"""

import math

import numpy as np
import pytest
import scipy.signal

from truckride.cli import main
from truckride.errors import InputError
from truckride.seat import (
    Occupant,
    SuspensionSeat,
    generate_input,
    linear_transmissibility,
    psd_tolerance,
    seat_preset,
    seat_test,
    seat_value,
    simulate,
    target_psd,
    transmissibility_test,
)

LINEAR = seat_preset("truck_air_linear")
RIGID75 = Occupant("mass", 75.0)


def _two_dof(seat, m_load, f):
    """Closed-form base-excited 2-DOF chain (frame m1 on k1,c1; load m2 on k2,c2): |X2/X0|."""
    w = 2 * np.pi * np.asarray(f)
    m1, m2 = seat.frame_mass, seat.cushion_mass + m_load
    z1 = seat.spring_rate + 1j * w * seat.damping
    z2 = seat.cushion_rate + 1j * w * seat.cushion_damping
    # (z1 + z2 - w² m1) X1 - z2 X2 = z1 X0 ;  -z2 X1 + (z2 - w² m2) X2 = 0
    d11, d22 = z1 + z2 - w ** 2 * m1, z2 - w ** 2 * m2
    return np.abs(z1 * z2 / (d11 * d22 - z2 ** 2))


def test_linear_frf_equals_closed_form_2dof():
    f = np.geomspace(0.3, 30, 60)
    T = np.abs(linear_transmissibility(LINEAR, f, RIGID75))
    np.testing.assert_allclose(T, _two_dof(LINEAR, 75.0, f), rtol=1e-10)  # same algebra: round-off


def test_linear_frf_tends_to_1dof_with_a_rigid_cushion():
    seat = LINEAR.replace(cushion_rate=1e10, cushion_damping=0.0)
    f = np.geomspace(0.3, 10, 40)
    m = seat.frame_mass + seat.cushion_mass + 75.0
    wn = math.sqrt(seat.spring_rate / m)
    zeta = seat.damping / (2 * math.sqrt(seat.spring_rate * m))
    r = 2 * np.pi * f / wn
    t1 = np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r ** 2) ** 2 + (2 * zeta * r) ** 2))
    # the 1e10 N/m cushion's own mode lies at ~2 kHz: its effect below 10 Hz is < 1e-6
    np.testing.assert_allclose(np.abs(linear_transmissibility(seat, f, RIGID75)), t1, rtol=1e-5)


def test_time_domain_sine_matches_closed_form_for_the_linear_seat():
    f = np.array([0.8, 1.2, 2.0, 4.0])
    tr = transmissibility_test(LINEAR, RIGID75, f=f, displacement_pp=0.01, settle=8.0, cycles=4)
    # RK4 at 1 kHz and the decay of the start transient over 8 s (ζ ≈ 0.24): better than 0.5 %
    np.testing.assert_allclose(tr.T, _two_dof(LINEAR, 75.0, f), rtol=5e-3)
    assert tr.warnings == []


def test_friction_locks_at_small_amplitude_and_isolates_less_at_large():
    seat = seat_preset("truck_air")
    f = np.array([1.0, 1.15, 3.0, 5.0])
    small = transmissibility_test(seat, RIGID75, f=f, displacement_pp=0.002, settle=4.0, cycles=3)
    # locked: the suspension sticks (travel below the Dahl pre-sliding F_c/σ + a little), so the
    # seat moves with the floor at the suspension's resonance (T ≈ 1, not the free seat's 2.2) and
    # becomes a cushion-only seat above it — its ~3.5 Hz cushion resonance amplifies where the free
    # seat isolates (the known behaviour of a stuck seat)
    assert np.all(small.max_travel < 3e-3)
    np.testing.assert_allclose(small.T[:2], 1.0, atol=0.15)
    lin = np.abs(linear_transmissibility(LINEAR, f, RIGID75))
    assert np.all(small.T[2:] > 1.8 * lin[2:])
    # at large amplitude friction is a damper: the resonance peak falls below the linear seat's
    big = transmissibility_test(seat, RIGID75, f=f[:2], displacement_pp=0.04, settle=4.0, cycles=3)
    assert big.T.max() < 0.8 * lin[:2].max()


def test_friction_seat_improves_with_amplitude_and_locks_at_small():
    """The magnitude dependence of real seats (Qiu 2017): SEAT falls as the input grows."""
    fs, scales = 1000.0, np.array([0.05, 0.3, 1.0])
    a = generate_input("EM3", 12.0, fs, seed=0)[:, None] * scales  # one batch: every level in one loop
    fr, lin = (simulate(s, a, fs, RIGID75) for s in (seat_preset("truck_air"), LINEAR))
    sv = [[seat_value(r.top_acc[:, j], a[:, j], fs, run_in=3.0)["seat_percent"] for j in range(3)] for r in (fr, lin)]
    assert sv[0][0] > sv[0][1] > sv[0][2]   # friction lowers SEAT as the amplitude grows
    assert sv[0][0] > 3 * sv[1][0]          # at 5 % of EM3 the seat sticks: a cushion-only seat
    # a linear seat's SEAT does not depend on the level (same seed, same shape): to round-off
    assert sv[1][0] == pytest.approx(sv[1][1], rel=1e-9)


def test_end_stop_engages_beyond_the_stroke():
    seat = LINEAR.replace(stroke=0.02)  # ±10 mm
    fs = 1000.0
    t = np.arange(int(6 * fs)) / fs
    a = -(0.03 * (2 * np.pi * 1.2) ** 2) * np.sin(2 * np.pi * 1.2 * t) * np.clip(t, 0, 1)
    run = simulate(seat, a, fs, RIGID75)
    free = simulate(LINEAR, a, fs, RIGID75)
    assert free.max_travel[0] > 0.02 and free.stop_contact_fraction[0] == 0.0
    assert run.stop_contact_fraction[0] > 0.05
    # the progressive buffer holds the travel to a few mm past the clearance
    assert 0.010 < run.max_travel[0] < 0.025
    assert any("end-stop contact" in w for w in run.warnings)
    small = simulate(seat, 0.01 * a, fs, RIGID75)
    assert small.warnings == [] and small.stop_contact_fraction[0] == 0.0


@pytest.mark.parametrize("cls", ["EM3", "EM6"])
def test_input_psd_matches_the_standard(cls):
    fs, x = 200.0, generate_input(cls, 600.0, 200.0, seed=3)
    f, p = scipy.signal.welch(x, fs, nperseg=2048)
    band = (f >= 1.0) & (f <= 15.0)
    # ±10 % of the target's maximum, the tolerance of the test-signal PSD (HVLab / ISO 7096);
    # Welch's Hann window smears the 4th-order skirts a little, well inside it
    assert np.max(np.abs(p[band] - target_psd(cls, f[band]))) < psd_tolerance(cls)


def test_input_rms_matches_the_standard():
    x = generate_input("EM3", 300.0, 200.0, seed=1, taper=0.0)
    # whole-band r.m.s. vs the standard's 0.89-11.22 Hz value: the skirts outside add < 1 %
    assert np.sqrt(np.mean(x ** 2)) == pytest.approx(1.73, rel=0.02)


def test_seeded_input_and_test_are_bit_identical():
    np.testing.assert_array_equal(generate_input("EM3", 10, 500, seed=7), generate_input("EM3", 10, 500, seed=7))
    assert not np.array_equal(generate_input("EM3", 10, 500, seed=7), generate_input("EM3", 10, 500, seed=8))
    seat = seat_preset("truck_air")
    a = seat_test(seat, "EM3", RIGID75, duration=10, seed=2, sweep=False, run_in=2.0)
    b = seat_test(seat, "EM3", RIGID75, duration=10, seed=2, sweep=False, run_in=2.0)
    assert a.to_dict() == b.to_dict()
    np.testing.assert_array_equal(a.seat_acc, b.seat_acc)


def test_patil_driver_on_the_seat_runs_and_matches_its_linear_frf():
    f = np.array([1.0, 4.0])
    occ = Occupant("patil")
    tr = transmissibility_test(LINEAR, occ, f=f, displacement_pp=0.01, settle=8.0, cycles=4)
    np.testing.assert_allclose(tr.T, np.abs(linear_transmissibility(LINEAR, f, occ)), rtol=5e-3)


def test_bad_parameters_are_refused_in_one_line():
    with pytest.raises(InputError, match="friction_force must be a finite number >= 0"):
        LINEAR.replace(friction_force=-1.0)
    with pytest.raises(InputError, match="stroke must be in"):
        LINEAR.replace(stroke=0.0)
    with pytest.raises(InputError, match="unknown input spectral class 'EM10'"):
        generate_input("EM10")
    with pytest.raises(InputError, match="unknown occupant"):
        Occupant.parse("dummy")
    with pytest.raises(InputError, match="seed must be an integer"):
        generate_input("EM3", 10, 500, seed=-1)
    # the checks live in the constructor, not only in .replace: a seat built directly is refused alike
    fields = {f: getattr(LINEAR, f) for f in LINEAR.__dataclass_fields__ if LINEAR.__dataclass_fields__[f].init}
    with pytest.raises(InputError, match="friction_force must be a finite number >= 0"):
        SuspensionSeat(**(fields | {"friction_force": float("nan")}))


def test_cli_bad_input_exit_2(tmp_path, capsys):
    assert main(["seat-test", "--input", "EM0"]) == 2
    assert "unknown input spectral class" in capsys.readouterr().err
    bad = tmp_path / "s.toml"
    bad.write_text("frame_mass = 15.0\nspring_rate = -6000.0\n")
    assert main(["seat-test", "--seat", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("truckride seat-test: error: seat file") and "\n" not in err
    assert main(["seat-test", "--occupant", "mass:x"]) == 2


def test_cli_seat_file_json(tmp_path, capsys):
    import json

    f = tmp_path / "myseat.toml"
    keys = {k: getattr(LINEAR, k) for k in ("frame_mass", "spring_rate", "damping", "friction_force",
                                            "friction_stiffness", "stroke", "stop_rate", "stop_rate_cubic",
                                            "stop_damping", "cushion_mass", "cushion_rate", "cushion_damping")}
    f.write_text("".join(f"{k} = {v!r}\n" for k, v in keys.items()))
    assert main(["seat-test", "--seat", str(f), "--duration", "10", "--occupant", "mass:75", "--no-sweep",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["seat"] == "myseat" and 20 < out["seat_percent"] < 150 and out["warnings"] == []
