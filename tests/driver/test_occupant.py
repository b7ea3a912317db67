"""The multibody occupant's description and its linear twin against closed forms and invariances."""

import math

import numpy as np
import pytest

from truckride.driver.anthropometry import body_size, segments
from truckride.driver.occupant import (
    ELEMENTS,
    POSTURES,
    OccupantParams,
    build_occupant,
    static_support_loads,
)
from truckride.driver.occupant_twin import (
    forward_kinematics,
    occupant_frf,
    occupant_matrices,
    occupant_modes,
    static_element_forces,
)
from truckride.errors import InputError
from truckride.units import GRAVITY


@pytest.fixture(scope="module", params=sorted(POSTURES))
def occupant(request):
    return OccupantParams(posture=request.param).build()


def test_segments_add_up_to_the_body_mass(occupant):
    """Paired limbs are one body each: the bodies carry the whole de Leva body mass (1e-12)."""
    assert occupant.total_mass == pytest.approx(occupant.size.mass_kg, rel=1e-3)  # de Leva fractions sum to 1 ± 1e-4
    seg = segments(occupant.size)
    expect = (seg["head"].mass + seg["upper_trunk"].mass + seg["middle_trunk"].mass + seg["lower_trunk"].mass
              + 2 * sum(seg[s].mass for s in ("upper_arm", "forearm", "hand", "thigh", "shank", "foot")))
    assert occupant.total_mass == pytest.approx(expect, rel=1e-12)


def test_static_loads_add_up_to_the_weight(occupant):
    """Linear statics: the supports carry m g (closed form, 1e-9), the seat pan the most of it."""
    loads = static_support_loads(occupant)
    assert sum(loads.values()) == pytest.approx(occupant.total_mass * GRAVITY, rel=1e-9)
    assert loads["seat"] > 0.6 * occupant.total_mass * GRAVITY
    assert all(v >= -1e-9 for v in loads.values())


def test_preloads_make_the_posture_an_equilibrium(occupant):
    """Gravity's generalised force plus the elements' static forces vanish at q = 0 (1e-9 of the weight)."""
    mats = occupant_matrices(occupant)
    G = -sum(b.mass * GRAVITY * mats.Jv[b.name][2] for b in occupant.bodies)
    f = static_element_forces(occupant)
    total = G + sum(f[e.name] * mats.a[e.name] for e in occupant.elements)
    assert np.max(np.abs(total)) <= 1e-9 * occupant.total_mass * GRAVITY


@pytest.mark.parametrize("axis", ["z", "x", "y"])
def test_low_frequency_limits(occupant, axis):
    """f → 0: the body moves with the seat (T → 1) and the supports together carry the whole
    mass (Σ apparent masses → m: Newton's second law for a rigid body) — closed forms, to 1e-3
    at 0.01 Hz (the first mode is above 1 Hz: (f/f₁)² < 1e-4)."""
    r = occupant_frf(occupant, [0.01], axis)
    assert abs(r.seat_to_head[0]) == pytest.approx(1.0, rel=1e-3)
    total = sum(v[0] for v in r.support_mass.values())
    if axis == "y":  # no lateral floor, backrest or wheel element: the seat carries it all
        total = r.support_mass["seat"][0]
    assert abs(total) == pytest.approx(occupant.total_mass, rel=1e-3)


def test_rigid_body_limit_of_the_mass_matrix():
    """Every joint locked but the pelvis slides: the twin is one rigid body, its mass matrix the
    total mass on the slides (1e-9) and its pitch inertia the parallel-axis sum (1e-9)."""
    occ = OccupantParams(posture="lap").build()
    mats = occupant_matrices(occ)
    j = mats.joints
    m = occ.total_mass
    for s in ("pelvis_x", "pelvis_y", "pelvis_z"):
        assert mats.M[j.index(s), j.index(s)] == pytest.approx(m, rel=1e-9)
    poses = forward_kinematics(occ, np.zeros(len(j)))
    iyy = sum(np.asarray(b.inertia)[1, 1] + b.mass * ((poses[b.name][1] + b.com)[0] ** 2
                                                     + (poses[b.name][1] + b.com)[2] ** 2) for b in occ.bodies)
    assert mats.M[j.index("pelvis_pitch"), j.index("pelvis_pitch")] == pytest.approx(iyy, rel=1e-7)


def test_gravity_stiffness_of_the_upper_body_is_an_inverted_pendulum():
    """K_g of the lumbar pitch = −Σ m_b g h_b over the bodies above the lumbar joint (h_b: their
    centres' heights above it) — the closed form of a rigid inverted pendulum (1e-5: the
    twin's finite-difference Hessian)."""
    occ = OccupantParams(posture="lap").build()
    mats = occupant_matrices(occ)
    poses = forward_kinematics(occ, np.zeros(len(mats.joints)))
    lumbar = poses["trunk"][1]
    above = ("trunk", "viscera", "head", "arms", "forearms")
    expect = -sum(b.mass * GRAVITY * ((poses[b.name][1] + b.com)[2] - lumbar[2]) for b in occ.bodies if b.name in above)
    i = mats.joints.index("lumbar_pitch")
    assert mats.K_g[i, i] == pytest.approx(expect, rel=1e-5)


def test_frequencies_do_not_depend_on_body_mass_at_a_fixed_stature():
    """Rates scale with the mass (translational ∝ m, rotational ∝ m h²) and so do the segment
    masses: at one stature the modes are the same (1e-9) and the apparent mass scales with m."""
    a = build_occupant(body_size(body_mass=60.0, stature=1.75), "lap")
    b = build_occupant(body_size(body_mass=90.0, stature=1.75), "lap")
    np.testing.assert_allclose(occupant_modes(a)["undamped_hz"], occupant_modes(b)["undamped_hz"], rtol=1e-7)
    fa, fb = occupant_frf(a, [2.0, 5.0], "z"), occupant_frf(b, [2.0, 5.0], "z")
    np.testing.assert_allclose(fb.apparent_mass / fa.apparent_mass, 1.5, rtol=1e-7)
    np.testing.assert_allclose(fb.seat_to_head, fa.seat_to_head, rtol=1e-7)


def test_every_mode_is_stable_and_damped(occupant):
    """Positive definite K (gravity's negative stiffness outweighed) and every mode damped
    (ζ ≥ 0.2: the fit's floor is 0.3 at the reference body, other postures add supports)."""
    md = occupant_modes(occupant)
    assert md["stable"]
    assert np.min(md["damping_ratio"]) >= 0.2


def test_percentiles_order_the_apparent_mass():
    """5th-percentile female < 50th < 95th-percentile male apparent mass at 0.5 Hz."""
    am = [abs(occupant_frf(OccupantParams(percentile=p, sex=s, posture="lap").build(), [0.5], "z").apparent_mass[0])
          for p, s in ((5, "female"), (50, "male"), (95, "male"))]
    assert am[0] < am[1] < am[2]


def test_elements_follow_the_posture():
    for name, (backrest, hands, _) in POSTURES.items():
        occ = OccupantParams(posture=name).build()
        names = {e.name for e in occ.elements}
        assert ("backrest" in names) == backrest
        assert ("hand_lap" in names) == (hands == "lap")
        assert ("hand_wheel_z" in names) == (hands == "wheel")
        assert names <= set(ELEMENTS)


@pytest.mark.parametrize("kw, match", [
    ({"posture": "slouch"}, "posture"),
    ({"sex": "x"}, "sex"),
    ({"percentile": 0.5}, "percentile"),
    ({"body_mass": 20.0, "stature": 1.7}, "body mass"),
    ({"body_mass": 70.0}, "together"),
    ({"rates": {"spine": (1.0, 1.0)}}, "element"),
    ({"rates": {"neck_pitch": (-1.0, 1.0)}}, "stiffness"),
])
def test_bad_input_is_one_line(kw, match):
    with pytest.raises(InputError, match=match) as e:
        OccupantParams(**kw)
    assert "\n" not in str(e.value)


def test_the_twin_refuses_bad_frequencies():
    occ = OccupantParams(posture="lap").build()
    with pytest.raises(InputError, match="> 0 Hz"):
        occupant_frf(occ, [0.0, 1.0])
    with pytest.raises(InputError, match="axis"):
        occupant_frf(occ, [1.0], "w")
    assert math.isfinite(abs(occupant_frf(occ, [1.0]).seat_to_head[0]))
