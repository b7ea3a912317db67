"""7-DOF Patil driver: matrices, modes, state space and FRFs against closed forms and physics."""

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import truckride.data as _reference_data
from truckride.driver import (
    SEGMENTS,
    PatilDriver,
    driver_frf,
    driver_modes,
    driver_on_seat_ss,
    outside_ranges,
    patil_matrices,
    plot_driver_frf,
    read_reference_range,
)
from truckride.errors import InputError

DATA = Path(_reference_data.__file__).parent  # the reference data shipped in the package (truckride/data)
F = np.geomspace(0.5, 20.0, 60)


@pytest.fixture(params=["thesis", "patil1977"])
def driver(request):
    return getattr(PatilDriver, request.param)()


def test_thesis_masses_add_up_to_table_3_3_total():
    d = PatilDriver.thesis()
    # thesis §3.3.1: "a total mass of 79.97 kg"; the printed segment masses sum to 80.000 kg
    assert d.total_mass == pytest.approx(80.0, abs=1e-9)
    assert dict(zip(SEGMENTS, d.masses, strict=True))["head"] == 5.45
    assert "UNVERIFIED" in PatilDriver.patil1977().source


def test_matrices_symmetric_positive_definite(driver):
    m = patil_matrices(driver)
    for a in (m.M, m.K, m.C):
        np.testing.assert_array_equal(a, a.T)
    assert np.all(np.linalg.eigvalsh(m.M) > 0)
    assert np.all(np.linalg.eigvalsh(m.K) > 0)  # grounded through the seat link
    assert np.all(np.linalg.eigvalsh(m.C) > -1e-9 * np.abs(m.C).max())
    # a rigid translation of body and seat together stretches no spring: K·1 = b_k, C·1 = b_c
    np.testing.assert_allclose(m.K @ np.ones(7), m.b_k, atol=1e-9)
    np.testing.assert_allclose(m.C @ np.ones(7), m.b_c, atol=1e-9)


def test_static_limit_apparent_mass_and_transmissibility(driver):
    frf = driver_frf(driver, [0.0, 1e-3])
    for s in SEGMENTS:
        np.testing.assert_allclose(frf.transmissibility[s], 1.0, atol=1e-5)
    np.testing.assert_allclose(frf.apparent_mass, driver.total_mass, rtol=1e-5)


def test_rigid_body_limit_is_single_dof_on_the_seat_link(driver):
    # internal links 1e6 times stiffer and more damped: the body moves as one mass M on the
    # buttock link k, c, whose apparent mass is M (k + iωc)/(k - ω²M + iωc) (closed form).
    rigid = driver.scaled(stiffness=1e6, damping=1e6, internal_only=True)
    k, c = driver.stiffness[0], driver.damping[0]
    M = driver.total_mass
    w = 2 * math.pi * F
    closed = M * (k + 1j * w * c) / (k - w**2 * M + 1j * w * c)
    frf = driver_frf(rigid, F)
    # residual internal flexibility shifts the result by ~ (f/f_internal)² < 1e-4
    np.testing.assert_allclose(frf.apparent_mass, closed, rtol=2e-4)
    for s in SEGMENTS:
        np.testing.assert_allclose(frf.transmissibility[s], closed / M, rtol=2e-4)


def test_seat_force_equals_momentum_rate(driver):
    # F_seat computed from the seat link must equal Σ m_j z̈_j (Newton): apparent mass = Σ m_j T_j
    frf = driver_frf(driver, F)
    momentum = sum(m * frf.transmissibility[s] for s, m in zip(SEGMENTS, driver.masses, strict=True))
    np.testing.assert_allclose(frf.apparent_mass, momentum, rtol=1e-10)


def test_passivity_absorbed_power_non_negative(driver):
    # a passive body absorbs power: Re(F v*) = Re(Z) |v|² >= 0 at every frequency
    frf = driver_frf(driver, np.geomspace(0.1, 100, 400))
    assert np.all(frf.impedance.real >= -1e-9 * np.abs(frf.impedance).max())


def test_state_space_frf_matches_direct_solution(driver):
    ss = driver_on_seat_ss(driver)
    w = 2 * math.pi * F
    frf = driver_frf(driver, F)
    # seat displacement Z_s = 1 → inputs u = [1, iω]; accelerations = -ω² Z_j
    for i, wi in enumerate(w):
        G = ss.C @ np.linalg.solve(1j * wi * np.eye(14) - ss.A, ss.B) + ss.D
        y = G @ np.array([1.0, 1j * wi])
        acc = y[:7]
        np.testing.assert_allclose(acc, -(wi**2) * np.array([frf.transmissibility[s][i] for s in SEGMENTS]), rtol=1e-9)
        assert y[ss.output_index("seat_force")] == pytest.approx(-(wi**2) * frf.apparent_mass[i], rel=1e-9)
    # scipy-friendly: time simulation through scipy.signal.lsim (exact ZOH of a linear system)
    # of a 4 Hz seat sine reaches the FRF's steady-state head acceleration amplitude
    f0, Z = 4.0, 1e-3
    t = np.arange(0.0, 12.0, 2e-4)
    u = np.column_stack([Z * np.sin(2 * math.pi * f0 * t), Z * 2 * math.pi * f0 * np.cos(2 * math.pi * f0 * t)])
    _, y, _ = scipy.signal.lsim(ss.to_scipy(), u, t)
    head = y[t > 9.0, ss.output_index("head_acc")]
    expected = abs(driver_frf(driver, [f0]).seat_to_head[0]) * (2 * math.pi * f0) ** 2 * Z
    assert np.abs(head).max() == pytest.approx(expected, rel=2e-3)  # ZOH + sampled-peak error
    assert ss.state_names[0] == "pelvis_z" and ss.input_names == ("seat_z", "seat_v")
    with pytest.raises(InputError, match=r"unknown output 'neck_acc'; allowed: pelvis_acc"):
        ss.output_index("neck_acc")


def test_modes_undamped_and_damped_eigenvalues(driver):
    mats = patil_matrices(driver)
    modes = driver_modes(driver)
    # undamped: K φ = ω² M φ, mass-normalised
    phi = modes.shapes
    np.testing.assert_allclose(phi.T @ mats.M @ phi, np.eye(7), atol=1e-10)
    np.testing.assert_allclose(phi.T @ mats.K @ phi, np.diag((2 * math.pi * modes.frequencies) ** 2), rtol=1e-9,
                               atol=1e-6)
    # with C = 0 the state-matrix eigenvalues are ±iω of the undamped problem
    undamped = PatilDriver(driver.masses, driver.stiffness, (0.0,) * len(driver.links), driver.links)
    lam = scipy.linalg.eigvals(driver_on_seat_ss(undamped).A)
    np.testing.assert_allclose(np.sort(np.abs(lam.imag))[::2], 2 * math.pi * modes.frequencies, rtol=1e-8)
    # damped: each state eigenvalue makes the quadratic pencil singular (independent check)
    for s in modes.eigenvalues:
        P = s * s * mats.M + s * mats.C + mats.K
        sv = np.linalg.svd(P, compute_uv=False)
        assert sv[-1] / sv[0] < 1e-9
    assert np.all((modes.damping_ratios > 0) & (modes.damping_ratios <= 1 + 1e-12))
    assert len(modes.eigenvalues) >= 7
    assert set(modes.dominant) <= set(SEGMENTS)


def test_thesis_driver_whole_body_resonance_in_seated_range():
    # Seated-body apparent mass peaks at 4-6 Hz (Fairley & Griffin 1989: 5 Hz; ISO 5982 ranges);
    # the thesis driver's primary peak must lie in 3-6 Hz (it peaks near 4 Hz).
    f = np.linspace(1, 10, 901)
    frf = driver_frf(PatilDriver.thesis(), f)
    f_peak = f[np.argmax(np.abs(frf.apparent_mass))]
    assert 3.0 < f_peak < 6.0
    f_head = f[np.argmax(np.abs(frf.seat_to_head))]
    assert 3.0 < f_head < 6.0


def test_outside_ranges_tabulation_against_reference_file():
    ref = read_reference_range(DATA / "iso5982_apparent_mass_approx.csv")
    assert "NOT a transcription" in ref.source and "normalised" in ref.quantity
    d = PatilDriver.thesis()
    frf = driver_frf(d, F)
    norm = np.abs(frf.apparent_mass) / np.abs(driver_frf(d, [0.5]).apparent_mass[0])
    rows = outside_ranges(F, norm, ref)
    lo, _, up = ref.at(F)
    # independent check of the tabulation: exactly the points outside [lower, upper]
    expected = F[(norm < lo) | (norm > up)]
    np.testing.assert_allclose([r["frequency_hz"] for r in rows], expected)
    for r in rows:
        assert (r["side"] == "above") == (r["excess"] > 0)
    # the thesis driver's peak (~2.5x static near 4 Hz) is above the stand-in band there
    assert any(r["side"] == "above" and 3 < r["frequency_hz"] < 5 for r in rows)


def test_outside_ranges_simple_cases():
    from truckride.driver import ReferenceRange

    ref = ReferenceRange([1.0, 10.0], [0.5, 0.5], [1.0, 1.0], [2.0, 2.0], "test")
    rows = outside_ranges([0.5, 1.0, 3.0, 5.0, 20.0], [9.0, 1.0, 0.1, 2.5, 9.0], ref)
    assert [(r["frequency_hz"], r["side"]) for r in rows] == [(3.0, "below"), (5.0, "above")]
    assert rows[0]["excess"] == pytest.approx(0.1 / 0.5 - 1)
    with pytest.raises(InputError, match="lower <= mean <= upper"):
        ReferenceRange([1.0, 2.0], [1.0, 3.0], [2.0, 2.0], [3.0, 3.0])


def test_plot_driver_frf_writes_file(tmp_path):
    pytest.importorskip("matplotlib")
    ref = read_reference_range(DATA / "iso5982_apparent_mass_approx.csv")
    out = tmp_path / "driver.png"
    fig = plot_driver_frf(PatilDriver.thesis(), apparent_mass_range=ref, path=out)
    assert out.stat().st_size > 1000
    axes = fig.get_axes()
    assert "[Hz]" in axes[1].get_xlabel() and "[-]" in axes[0].get_ylabel()
    import matplotlib.pyplot as plt

    plt.close(fig)


@pytest.mark.parametrize(
    "kw, msg",
    [
        (dict(masses=(1.0,) * 6), r"driver masses must have 7 values"),
        (dict(masses=(1.0, 1, 1, 1, -1, 1, 1)), r"driver torso mass must be a finite number > 0 kg, got -1"),
        (dict(stiffness=(1.0,) * 7), r"driver stiffness must have one value per link \(8\), got 7"),
        (dict(damping=(-1.0,) + (1.0,) * 7), r"driver damping of link seat-pelvis must be a finite number >= 0"),
        (dict(stiffness=(0.0,) + (1.0,) * 7), r"driver stiffness of link seat-pelvis must be a finite number > 0"),
    ],
)
def test_bad_driver_parameters(kw, msg):
    base = dict(masses=(10.0,) * 7, stiffness=(1e4,) * 8, damping=(100.0,) * 8)
    base.update(kw)
    with pytest.raises(InputError, match=msg):
        PatilDriver(**base)


def test_bad_topology_and_frequencies():
    links = (("seat", "pelvis"), ("pelvis", "abdomen"), ("abdomen", "diaphragm"), ("diaphragm", "thorax"),
             ("thorax", "torso"), ("back", "torso"), ("pelvis", "back"), ("back", "neck"))
    with pytest.raises(InputError, match=r"unknown driver link end 'neck'; allowed: seat, pelvis"):
        PatilDriver((10.0,) * 7, (1e4,) * 8, (1.0,) * 8, links)
    floating = links[:-1] + (("back", "torso"),)
    with pytest.raises(InputError, match=r"driver segment\(s\) head not connected to the seat"):
        PatilDriver((10.0,) * 7, (1e4,) * 8, (1.0,) * 8, floating)
    with pytest.raises(InputError, match=r"frequencies must be >= 0 Hz, got -1"):
        driver_frf(PatilDriver.thesis(), [-1.0, 2.0])


def test_driver_range_report_labels_quantities():
    from truckride.driver import ReferenceRange, driver_range_report

    ref = read_reference_range(DATA / "iso5982_apparent_mass_approx.csv")
    tight = ReferenceRange([0.5, 20.0], [0.9, 0.9], [1.0, 1.0], [1.1, 1.1], "flat STHT band")
    rows = driver_range_report(PatilDriver.thesis(), {"apparent_mass": ref, "seat_to_head": tight})
    q = {r["quantity"] for r in rows}
    assert q == {"apparent_mass", "seat_to_head"}
    # the STHT rows are exactly the grid points where |T_head| leaves [0.9, 1.1]
    f = np.geomspace(0.5, 20.0, 65)
    t = np.abs(driver_frf(PatilDriver.thesis(), f).seat_to_head)
    sth = [r["frequency_hz"] for r in rows if r["quantity"] == "seat_to_head"]
    np.testing.assert_allclose(sth, f[(t < 0.9) | (t > 1.1)])
    with pytest.raises(InputError, match=r"unknown range 'head'; allowed: seat_to_head, apparent_mass"):
        driver_range_report(PatilDriver.thesis(), {"head": tight})
