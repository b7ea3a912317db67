"""Whole-truck modes at static equilibrium against closed-form estimates."""

from pathlib import Path

import numpy as np
import pytest

from truckride.params import load_params
from truckride.truck.modes import body_group, dof_group, truck_modes

P = load_params("realistic")
#: the realistic set with its box body welded to the frame as a spread payload (before issue 11
#: item 1): the pairing and item-height tests below were measured on it and keep its numbers
WELDED = load_params(str(Path(__file__).resolve().parents[1] / "data" / "realistic_welded_payload.toml"))


@pytest.fixture(scope="module")
def modes():
    return truck_modes(P, f_max=30.0)


def _undamped_labelled(params):
    """(frequency [Hz], label) of the undamped normal modes (K φ = ω² M φ) of the standing truck."""
    from truckride.truck.equilibrium import static_truck
    from truckride.truck.linearize import normal_modes
    from truckride.truck.modes import EnergySplit

    ts, m, d, free = static_truck(params, None)
    nm = normal_modes(m, d, free)
    split = EnergySplit(m, d)
    return [(float(f), split.label(nm.shapes[:, k])[0]) for k, f in enumerate(nm.frequency) if 0.05 < f < 30.0]


def test_axle_hop_frequencies(modes):
    """Wheel hop with the sprung mass held: f = sqrt((k_leaf + k_tires)/m_u)/2π per axle
    (front 9.12 Hz, rear 10.29 Hz).  The undamped coupled truck shifts them by < 4 % (measured −3.8 %
    front, +0.2 % rear: with the cargo body on its mounts the frame's front end — engine, cab and the
    frame's own ~9 Hz torsion — moves with the front axle; with the welded payload it was held,
    < 2 %).  The damped modes' natural frequencies (the listing) lie within 8 % (a single dof's
    |λ| is sqrt(k/m) whatever its damping; the coupled truck's dampers, axle to frame, are not
    proportional: measured +6.7 % front (ζ 0.45), −0.2 % rear)."""
    und = _undamped_labelled(P)
    for a in P.axles:
        k = a.suspension.spring_rate + a.tire.axle_stiffness
        f_ref = np.sqrt(k / a.unsprung_mass) / (2 * np.pi)
        assert min(abs(f / f_ref - 1) for f, lab in und if lab == f"axle {a.name}") < 0.04
        hop = [md for md in modes if md.label == f"axle {a.name}"]
        assert min(abs(md.frequency / f_ref - 1) for md in hop) < 0.08


def test_body_bounce_and_pitch_in_ride_range(modes):
    body = [md.frequency for md in modes if md.label == "body"]
    assert any(1.0 < f < 2.0 for f in body)  # sprung bounce/pitch of a laden truck: 1-2 Hz


def test_dof_groups():
    assert dof_group("frame_seg03_bend") == "frame bending"
    assert dof_group("axle_rear_roll") == "axle rear"
    assert dof_group("driver_head_z") == "driver" and dof_group("truck_pitch") == "body"


def test_body_groups():
    assert body_group("frame_seg03") == "frame" and body_group("lumped_payload_seg05") == "payload"
    assert body_group("lumped_engine") == "frame items" and body_group("axle_front") == "axle front"
    assert body_group("seat_cushion") == "seat" and body_group("driver_head") == "driver"
    assert body_group("cargo_body") == "cargo" and dof_group("cargo_pitch") == "cargo"


def test_kinetic_energy_shares_sum_to_one_and_rebuild_mujocos_mass_matrix():
    """Σ_b M_b (+ armature) is mj_fullM's M to round-off, so every mode's shares — per motion group and
    per body group — sum to 1.  They are non-negative but for the frame-bending/-torsion split of the
    deformation, whose cross term (items off the centre line couple the two) may leave one slightly
    below zero (measured -5e-7); the payload's share includes the hinges' negative armature.  Both sets:
    the cargo body on mounts (its share by bodies: ``cargo``) and the welded payload."""
    for p in (P, WELDED):
        _shares_sum_to_one(p)


def _shares_sum_to_one(P):
    from truckride.truck.equilibrium import static_truck
    from truckride.truck.modes import EnergySplit

    ts, m, d, free = static_truck(P, None)
    assert EnergySplit(m, d).residual < 1e-12
    for md in truck_modes(P, f_max=30.0):
        for sh in (md.shares, md.body_shares):
            assert sum(sh.values()) == pytest.approx(1.0, abs=1e-9)
            assert min(sh.values()) > -1e-4, (md.frequency, sh)
        assert md.shares[md.label] == md.share == max(md.shares.values())


@pytest.fixture(scope="module")
def as_built_pairs():
    from truckride.truck.modes import compare_with_pitch_plane

    return compare_with_pitch_plane(WELDED)


def test_cab_bounce_is_labelled_cab(as_built_pairs):
    """The old mislabel: per-dof |v_i (M v)_i| gave the 2.23 Hz cab bounce to the frame's twist joints
    (which carry the cab): "frame torsion". By kinetic energy per body it is the cab's, and the
    pitch-plane cab bounce pairs with it within 1 % at MAC >= 0.99."""
    (cb,) = [pr for pr in as_built_pairs if pr.analytic_dof == "cab_bounce"]
    assert cb.mujoco_label == "cab" and cb.label_agrees
    assert abs(cb.error) < 0.01 and cb.mac >= 0.99 and 2.2 < cb.mujoco_hz < 2.25
    assert not any(pr.analytic_label == "cab" and pr.mujoco_label.startswith("frame") for pr in as_built_pairs)


def test_pairing_by_mac_and_label_finds_the_partner(as_built_pairs):
    """Every pair moves the same bodies (labels agree), one-to-one; the cab pitch is no longer paired with
    the 1.37 Hz frame-torsion mode (MAC 0.91 in vertical coordinates alone: torsion is invisible on the
    centre line); the near-coincident front axle hop and driver pelvis (9.3 Hz) each find their own."""
    matched = [pr for pr in as_built_pairs if pr.mujoco_hz == pr.mujoco_hz]
    assert len(matched) >= 18 and all(pr.label_agrees for pr in matched), matched
    assert len({round(pr.mujoco_hz, 4) for pr in matched}) == len(matched)
    (cp,) = [pr for pr in as_built_pairs if pr.analytic_dof == "cab_pitch"]
    assert abs(cp.mujoco_hz - 1.370) > 0.02
    by = {pr.analytic_dof: pr for pr in matched}
    assert by["front_axle"].mujoco_label == "axle front" and abs(by["front_axle"].error) < 0.01
    assert by["driver_pelvis"].mujoco_label == "driver" and abs(by["driver_pelvis"].error) < 0.01
    bends = [pr for pr in matched if pr.analytic_label == "frame bending"]
    assert [pr.analytic_dof for pr in bends] == [f"frame_bend{k}" for k in range(1, 7)]
    assert np.all(np.diff([pr.mujoco_hz for pr in bends]) > 0)


def test_modes_match_the_pitch_plane_model_on_like_physics():
    """The pitch-plane model's physics (truckride.truck.crosscheck.pitch_plane_equivalent: items on the
    frame axis, cab centre of mass in its mount plane, driver on the centreline): every pitch-plane mode
    below 30 Hz of the driver, seat, body and axles has a MuJoCo partner within 1 % at MAC >= 0.99
    (measured <= 0.4 %, MAC >= 0.998); frame bending 1-3 within 6 % at MAC >= 0.99 (measured -1.0/-3.7/
    +1.7 %: the modal beam keeps 6 modes and loads the frame at the axle stations, MuJoCo's leaves at eye
    and shackle); of the cab modes (whose mount representation the modal package is revising) at least
    one within 3 % at MAC >= 0.95 (measured -2.6 %, 0.998)."""
    from truckride.truck.crosscheck import pitch_plane_equivalent
    from truckride.truck.modes import compare_with_pitch_plane

    pairs = compare_with_pitch_plane(*pitch_plane_equivalent(WELDED))
    assert len(pairs) >= 15
    cab = [pr for pr in pairs if pr.analytic_dof.startswith("cab")]
    bends = [pr for pr in pairs if pr.analytic_dof.startswith("frame_bend")]
    for pr in pairs:
        if pr in cab:
            continue
        tol = 0.06 if pr in bends else 0.01
        assert abs(pr.error) < tol and pr.mac >= 0.99, pr
    assert len(bends) >= 3 and all(pr.mujoco_label == "frame bending" for pr in bends)
    assert any(abs(pr.error) < 0.03 and pr.mac >= 0.95 for pr in cab), cab


def test_tall_items_lower_the_first_loaded_bending_mode():
    """Engine, payload and cab above the frame axis, welded to the segments, add m z² of rotary inertia
    where the frame turns: MuJoCo's first loaded bending mode drops from 7.5 Hz (items on the axis) to
    4.6 Hz (as built) — the effect the cross-check explains (assets/truck_mjcf/README.md)."""
    from truckride.truck.crosscheck import pitch_plane_equivalent

    def bend1(params, opt=None):
        return min(md.frequency for md in truck_modes(params, opt, f_max=12.0, damped=False) if md.label == "frame bending")

    on_axis = bend1(*pitch_plane_equivalent(WELDED, friction=True))
    as_built = bend1(WELDED)
    assert 7.0 < on_axis < 8.0 and as_built < 0.7 * on_axis


def test_damped_modes_of_a_rayleigh_damped_chain():
    """Three masses on springs (fixed-free chain) with C = αM + βK: the damped modes are the undamped
    ones with ζ_i = α/(2ω_i) + βω_i/2 exactly (Rayleigh), each frequency with its own ratio."""
    import scipy.linalg

    from truckride.truck.modes import damped_modes

    m = np.diag([2.0, 1.0, 0.5])
    k1, k2, k3 = 4.0e4, 2.0e4, 1.0e4
    k = np.array([[k1 + k2, -k2, 0.0], [-k2, k2 + k3, -k3], [0.0, -k3, k3]])
    alpha, beta = 0.8, 2.0e-4
    w2, phi = scipy.linalg.eigh(k, m)
    w = np.sqrt(w2)
    f, zeta, shapes = damped_modes(m, k, alpha * m + beta * k)
    np.testing.assert_allclose(f, w / (2 * np.pi), rtol=1e-10)
    np.testing.assert_allclose(zeta, alpha / (2 * w) + beta * w / 2, rtol=1e-10)
    for i in range(3):  # the real shapes are the undamped ones (up to scale)
        a, b = shapes[:, i], phi[:, i]
        assert abs(a @ b) ** 2 / ((a @ a) * (b @ b)) == pytest.approx(1.0, abs=1e-10)
    # an overdamped dof is no mode: a fourth mass on a dashpot only gives a real eigenvalue
    m4, k4, c4 = np.diag([2.0, 1.0, 0.5, 0.1]), np.zeros((4, 4)), np.zeros((4, 4))
    k4[:3, :3], c4[:3, :3] = k, alpha * m + beta * k
    k4[2, 2] += 1e3
    k4[2, 3] = k4[3, 2] = -1e3
    k4[3, 3] = 1e3
    c4[3, 3] = 1e3
    assert damped_modes(m4, k4, c4)[0].size == 3


def test_every_listed_mode_is_an_eigenvalue_of_the_rolling_truck():
    """Each listed frequency and damping ratio is one eigenvalue λ = ω_n (−ζ + i √(1−ζ²)) of the truck's
    own quadratic pencil λ²M + λC + K (smallest singular value ~0): no frequency borrows another
    mode's ratio (the listing once gave 10.23/10.32/10.48 Hz one ratio, 0.2481).  And in the ISO 2631
    band no mode of the rolling realistic truck is below 1 % damping without its physical reason."""
    from truckride.truck.equilibrium import static_truck
    from truckride.truck.linearize import damping_matrix, mass_matrix, stiffness_matrix

    V = 60 / 3.6
    modes = truck_modes(P, f_max=80.0, speed=V)
    ts, m, d, free = static_truck(P, None, speed=V)
    M = mass_matrix(m, d)[np.ix_(free, free)]
    K, C = stiffness_matrix(m, d, free), damping_matrix(m, d, free)
    for md in modes:
        wn, z = 2 * np.pi * md.frequency, md.damping_ratio
        lam = wn * (-z + 1j * np.sqrt(1 - z * z))
        sv = np.linalg.svd(lam * lam * M + lam * C + K, compute_uv=False)
        assert sv[-1] / sv[0] < 1e-9, (md.frequency, z)
    zs = [round(md.damping_ratio, 6) for md in modes]
    assert len(set(zs)) == len(zs)
    for md in modes:
        if 0.5 <= md.frequency <= 80.0 and md.damping_ratio < 0.01:
            assert md.reason, (md.frequency, md.label, md.damping_ratio)
    rear = [md for md in modes if md.label == "axle rear"]
    assert min(md.damping_ratio for md in rear) > 0.05  # the driven axle's wind-up, damped by its slip
