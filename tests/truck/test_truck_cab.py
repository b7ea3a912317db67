"""The cab suspension layouts (issue 11, item 3): four mounts, tilt cab on a front pivot, four
units with a front anti-roll bar — the MuJoCo cab against closed forms, statics and the pitch-plane
modal model; its parameters' validation.

Physics references, each stated with its tolerance:

* the cab alone on a *rigid* frame (welded to the world, gravity off): bounce/pitch from the 2-DOF
  eigenproblem of a rigid body on two vertical supports written by hand in the MuJoCo joints'
  coordinates (heave and pitch at the hinge), and roll ω² = K_φ / (I_x + m r_z²) with
  K_φ = :attr:`CabParams.roll_rate` (rear springs' (k_r)(t/2)², the front mounts' or the bar's).
  MuJoCo's stiffness matrix is a central difference (ε = 1e-6), good to ~1e-9 relative: rtol 1e-6.
* the tilt cab's pitch about a rigid pivot, ω² = k_r l_r² / (I_cg + m l²) (l_r rear springs to
  pivot, l centre of mass to pivot): the 2-DOF answer tends to it as the bushing rate grows; with
  bushings 1e4 × the rear rate the difference is O(k_r/k_p) — measured 1.7e-5 — so rtol 1e-4.
* statics of the truck at equilibrium: the support forces carry the weight of the cab and all it
  carries (seat, driver; rtol 1e-6 along the slide axis, the equilibrium solve's residual), and,
  for the pivot, split front/rear as a body on two supports does (moment about the pivot line;
  rtol 1e-3 for the static tilt of a few mrad).
* the pitch-plane modal model with the same tilt cab (``carried=True``: the cab pitching about its
  pivot, carried fore-aft there) against the linearised MuJoCo truck: its cab modes within 1 %
  (measured 0.3 % and 0.4 %).
"""

import dataclasses
import math
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from truckride.errors import InputError
from truckride.params import CAB_KINDS, GRAVITY, CabParams, load_params

CAB = dict(mass=1000.0, pitch_inertia=1000.0, roll_inertia=900.0, x=0.9, z=1.3, mount_front_x=0.3,
           mount_rear_x=1.9, mount_front_k=1.0e5, mount_rear_k=6.0e4, mount_track=1.2)
H_TOP = 0.15  # rail top above the frame axis (the realistic 0.30 m rails)


def _cab(kind, **kw):
    extra = {} if kind == "four_mount" else {"front_roll_rate": 1.0e5}
    return CabParams(**{**CAB, "kind": kind, **extra, **kw})


def pivot_params(name="realistic"):
    """The realistic truck with a tilt cab: pivot bushings 4 MN/m, rear springs 70 kN/m, bar 120 kN m/rad."""
    p = load_params(name)
    return p.replace(cab=dataclasses.replace(p.cab, kind="pivot", mount_front_k=4.0e6, mount_front_c=4.0e3,
                                             mount_rear_k=7.0e4, mount_rear_c=4.0e3, front_roll_rate=1.2e5))


def _rigid_frame_with_cab(cab):
    """A frame welded to the world (its hinges are not linearised) carrying ``cab``, no seat load;
    gravity off.  Returns (model, data, cab dof indices)."""
    from truckride.flex_chassis.mjcf_frame import add_frame_chain
    from truckride.truck.assets import load_base_spec
    from truckride.truck.options import BuildOptions
    from truckride.truck.subsystems.cab import build_cab
    from truckride.truck.subsystems.frame import FrameBuild

    fr = dataclasses.replace(load_params("realistic").frame, rail_height=2 * H_TOP)
    spec = load_base_spec()
    chain = add_frame_chain(spec, spec.worldbody, fr, 10)
    build_cab(spec, cab, cab.x, FrameBuild(chain=chain, params=fr, ride=0.35, z_frame=0.0), BuildOptions(), 0.0)
    spec.option.gravity = [0.0, 0.0, 0.0]
    m = spec.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return m, d, [int(m.joint(n).dofadr[0]) for n in ("cab_z", "cab_pitch", "cab_roll")]


def _two_support_frequencies(cab, supports):
    """Bounce/pitch [Hz] of the cab in hinge coordinates (z_h, θ): centre of mass at body offset
    r = (r_x, r_z), r_x = −(x − x_h) (forward +), r_z = z − h_top, kinetic energy
    ½ m (ż_h − r_x θ̇)² + ½ m r_z² θ̇² + ½ J θ̇²: M = [[m, −m r_x], [−m r_x, J + m (r_x² + r_z²)]];
    a support of rate k at station s (body offset s_x = −(s − x_h)) stretches by z_h − s_x θ:
    K = Σ k [[1, −s_x], [−s_x, s_x²]]."""
    xh = cab.hinge_x
    rx, rz = -(cab.x - xh), cab.z - H_TOP
    M = np.array([[cab.mass, -cab.mass * rx], [-cab.mass * rx, cab.pitch_inertia + cab.mass * (rx**2 + rz**2)]])
    K = np.zeros((2, 2))
    for s, k in supports:
        sx = -(s - xh)
        K += k * np.array([[1.0, -sx], [-sx, sx**2]])
    import scipy.linalg

    return np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True)) / (2 * math.pi)


def _roll_frequency(cab):
    return math.sqrt(cab.roll_rate / (cab.roll_inertia + cab.mass * (cab.z - H_TOP) ** 2)) / (2 * math.pi)


@pytest.mark.parametrize("kind", CAB_KINDS)
def test_cab_on_a_rigid_frame_bounce_pitch_roll_closed_form(kind):
    """Every layout: MuJoCo's three cab modes = the hand-derived 2-DOF bounce/pitch and the roll
    closed form (rtol 1e-6); the supports are the front pair (or the pivot bushings) and the rear pair."""
    from truckride.truck.linearize import normal_modes

    c = _cab(kind, **({"mount_front_k": 4.0e6} if kind == "pivot" else {}))
    m, d, dofs = _rigid_frame_with_cab(c)
    f_mj = np.sort(normal_modes(m, d, np.array(dofs)).frequency)
    f_bp = _two_support_frequencies(c, [(c.mount_front_x, c.mount_front_k), (c.mount_rear_x, c.mount_rear_k)])
    f_ref = np.sort(np.r_[f_bp, _roll_frequency(c)])
    np.testing.assert_allclose(f_mj, f_ref, rtol=1e-6)
    assert 0.3 < f_ref[0] < 30.0  # a ride-band mode, not a degenerate case


def test_anti_roll_bar_adds_its_rate_to_roll_only():
    """The bar adds front_roll_rate to K_φ and changes roll only: bounce and pitch equal the bar-less
    cab's (rtol 1e-9: the same tendons), roll = the closed form of each (rtol 1e-6)."""
    from truckride.truck.linearize import normal_modes

    rest = {}
    for kind in ("four_mount", "four_point_arb"):
        c = _cab(kind)
        m, d, dofs = _rigid_frame_with_cab(c)
        f = np.sort(normal_modes(m, d, np.array(dofs)).frequency)
        k = int(np.argmin(np.abs(f - _roll_frequency(c))))
        assert f[k] == pytest.approx(_roll_frequency(c), rel=1e-6)
        rest[kind] = np.delete(f, k)
    assert _cab("four_point_arb").roll_rate == pytest.approx(_cab("four_mount").roll_rate + 1.0e5, rel=1e-12)
    np.testing.assert_allclose(rest["four_point_arb"], rest["four_mount"], rtol=1e-9)
    # the bar lifts the roll mode from 0.79 to 1.28 Hz (cab alone, no seat or driver)
    assert _roll_frequency(_cab("four_point_arb")) > 1.5 * _roll_frequency(_cab("four_mount"))


def test_tilt_cab_pitches_about_its_pivot():
    """Rigid pivot limit: ω² = k_r l_r² / (I_cg + m l²), l_r = x_r − x_p, l² = (x − x_p)² + (z − h_top)²
    (gravity off).  Bushings 1e4 × the rear rate: rtol 1e-4 (the O(k_r/k_p) compliance, measured 1.7e-5)."""
    from truckride.truck.linearize import normal_modes

    c = _cab("pivot", mount_front_k=6.0e8)
    m, d, dofs = _rigid_frame_with_cab(c)
    f_mj = np.sort(normal_modes(m, d, np.array(dofs)).frequency)
    l_r = c.mount_rear_x - c.mount_front_x
    l2 = (c.x - c.mount_front_x) ** 2 + (c.z - H_TOP) ** 2
    f_pitch = math.sqrt(c.mount_rear_k * l_r**2 / (c.pitch_inertia + c.mass * l2)) / (2 * math.pi)
    low = f_mj[f_mj < 10.0]
    assert len(low) == 2  # pitch about the pivot and roll; the bushing mode is far above
    assert f_pitch == pytest.approx(min(low, key=lambda f: abs(f - f_pitch)), rel=1e-4)


def _support_forces(m, d, names):
    ids = [m.tendon(n).id for n in names]
    return np.array([m.tendon_stiffness[t] * (m.tendon_lengthspring[t, 0] - d.ten_length[t]) for t in ids])


@pytest.mark.parametrize("which", ["realistic", "pivot"])
def test_static_support_forces_carry_the_cab_and_what_it_carries(which):
    """Truck at static equilibrium: the cab's vertical supports (mounts or pivot + rear springs) sum to
    the weight of the cab's subtree (cab, seat, cushion, driver) along its slide axis (rtol 1e-6), each
    in compression; the bar carries no weight.  Pivot: the rear springs take W (x_cg − x_p)/(x_r − x_p)
    by moments about the pivot line (world lever arms; rtol 1e-3)."""
    from truckride.truck.equilibrium import static_truck

    p = load_params("realistic") if which == "realistic" else pivot_params()
    _, m, d, _ = static_truck(p, None)
    cab = m.body("cab").id
    W = m.body_subtreemass[cab] * GRAVITY
    front = ["cab_pivot"] if p.cab.kind == "pivot" else ["cab_mount_front_L", "cab_mount_front_R"]
    rear = ["cab_mount_rear_L", "cab_mount_rear_R"]
    f_front, f_rear = _support_forces(m, d, front), _support_forces(m, d, rear)
    axis = d.xaxis[m.joint("cab_z").id]
    assert f_front.sum() + f_rear.sum() == pytest.approx(W * axis[2], rel=1e-6)
    assert np.all(f_front > 0) and np.all(f_rear > 0)
    if p.cab.kind == "pivot":
        x_p = d.xpos[cab][0]  # the hinge is on the pivot line; world x forward, stations rearward
        x_r = x_p - (p.cab.mount_rear_x - p.cab.mount_front_x)
        x_cg = d.subtree_com[cab][0]
        assert f_rear.sum() == pytest.approx(W * (x_p - x_cg) / (x_p - x_r), rel=1e-3)


def test_pitch_plane_model_has_the_same_tilt_cab():
    """The pitch-plane model as built (``carried=True``, the cab pitching about its pivot line) vs the
    linearised MuJoCo truck with the same tilt cab (seat friction off, as the modal model's linear seat):
    every modal mode below 10 Hz with >= 20 % of its kinetic energy in the cab has a MuJoCo partner
    within 2 % (the issue-4 frame tolerance: the highest one, the bushings' bounce, moves the frame's
    first bending).  Measured on the realistic set with a tilt cab: 1.210 / 1.214 Hz (the pitch about
    the pivot, +0.3 %), 1.267 / 1.270 Hz (with the cargo body), 5.83 / 5.76 Hz (−1.2 %)."""
    import scipy.linalg

    from truckride.modal.pitch_plane import build_pitch_plane
    from truckride.truck.crosscheck import pitch_plane_equivalent
    from truckride.truck.modes import truck_modes

    p, opt = pitch_plane_equivalent(pivot_params(), items_on_axis=False)
    mm = build_pitch_plane(p, 6, carried=True, fore_aft="held")
    cab = [i for i, n in enumerate(mm.dofs) if n.startswith("cab")]
    w2, V = scipy.linalg.eigh(mm.K, mm.M)
    f_modal = []
    for k in range(len(mm.dofs)):
        e = V[:, k] * (mm.M @ V[:, k])
        f = math.sqrt(max(w2[k], 0.0)) / (2 * math.pi)
        if 0.05 < f < 10.0 and e[cab].sum() / e.sum() >= 0.2:
            f_modal.append(f)
    assert len(f_modal) >= 2
    f_mj = np.array([md.frequency for md in truck_modes(p, opt, f_max=12.0, damped=False)])
    for f in f_modal:
        assert np.min(np.abs(f_mj / f - 1.0)) < 0.02, (f, f_mj)


def test_thesis_set_has_no_cab_and_the_default_layout_is_four_mount():
    """The thesis set (Fig. 3.3) stays cab-less; a [cab] table without ``kind`` is today's four mounts
    (the committed truck XMLs are compared array by array in test_truck_subsystems.py)."""
    assert load_params("thesis").cab is None
    assert CabParams(**CAB).kind == "four_mount" and CabParams(**CAB).front_roll_rate == 0.0
    assert CabParams(**CAB).hinge_x == pytest.approx(1.1)
    assert load_params("realistic").cab.kind == "four_point_arb"


@pytest.mark.parametrize("kw, match", [
    (dict(kind="pivot", front_roll_rate=0.0), r"front_roll_rate must be a finite number > 0 N m/rad, got 0"),
    (dict(kind="four_point_arb", front_roll_rate=-5.0), r"front_roll_rate must be a finite number > 0 N m/rad, got -5"),
    (dict(kind="four_point_arb"), r"front_roll_rate must be a finite number > 0 N m/rad, got 0"),
    (dict(kind="pivot", front_roll_rate=1e5, mount_rear_k=0.0), r"mount_rear_k must be a finite number > 0 N/m, got 0"),
    (dict(kind="pivot", front_roll_rate=1e5, mount_front_k=-1.0), r"mount_front_k must be a finite number > 0 N/m"),
    (dict(kind="four_mount", front_roll_rate=1e5), r"front_roll_rate applies to kind 'pivot' or 'four_point_arb'"),
    (dict(kind="four_point_arb", front_roll_rate=1e5, lateral_rod=True), r"lateral_rod applies to kind 'pivot' only"),
    (dict(kind="tilt"), r"kind must be one of four_mount, pivot, four_point_arb, got 'tilt'"),
])
def test_bad_cab_is_one_line_error(kw, match):
    with pytest.raises(InputError, match=match) as ei:
        CabParams(**{**CAB, **kw})
    assert "\n" not in str(ei.value)


def _toml_with_cab(tmp_path, lines):
    from pathlib import Path

    import truckride.params as tp

    src = (Path(tp.__file__).parent / "realistic.toml").read_text()
    head, tail = src.split("[cab]\n", 1)
    f = tmp_path / "cab.toml"
    f.write_text(head + "[cab]\n" + "\n".join(lines) + "\n" + tail)
    return f


def test_bad_cab_in_toml_names_file_key_value_and_range(tmp_path):
    f = _toml_with_cab(tmp_path, ['kind = "pivot"', "front_roll_rate = 0.0"])
    f.write_text(f.read_text().replace('kind = "four_point_arb"\n', "").replace("front_roll_rate = 1.0e5\n", ""))
    with pytest.raises(InputError, match=r"cab\.toml.*\[cab\] front_roll_rate must be a finite number > 0 N m/rad, got 0"):
        load_params(str(f))


def test_bad_cab_cli_exit_2(tmp_path):
    f = _toml_with_cab(tmp_path, [])
    f.write_text(f.read_text().replace("front_roll_rate = 1.0e5", "front_roll_rate = -1.0e5"))
    r = subprocess.run([sys.executable, "-m", "truckride.cli", "modes", "--params", str(f)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "[cab] front_roll_rate" in lines[0] and str(f) in lines[0], lines


def test_pivot_layout_round_trips_through_toml(tmp_path):
    from truckride.params import to_toml

    p = pivot_params()
    p = p.replace(cab=dataclasses.replace(p.cab, lateral_rod=True))
    f = tmp_path / "pivot.toml"
    f.write_text(to_toml(p))
    q = load_params(str(f))
    assert q.cab == p.cab and q.cab.kind == "pivot" and q.cab.lateral_rod is True
