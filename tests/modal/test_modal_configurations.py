"""The pitch-plane modal twin for any layout: N axles per unit, bogies, air axles and a pinned
semitrailer (truckride.modal.units, truckride.modal.bogies; issue 23 §6).

Test vehicles are built from ``realistic`` (a 3-axle rigid with a rear tandem, a tractor with a
tri-axle semitrailer of 20 t payload); the shipped ``rigid-6x4`` and ``tractor-semitrailer`` sets
are checked too where they exist.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import scipy.linalg

from truckride.errors import InputError
from truckride.modal import build_pitch_plane
from truckride.modal.bogies import bogie_geometry, group_name, zener_maxwell
from truckride.modal.units import static_loads
from truckride.params import GRAVITY, load_params
from truckride.params.air_spring import AirSpringParams
from truckride.params.body import LumpedMass
from truckride.params.bogie import BogieParams
from truckride.params.coupling import CouplingParams, TrailerParams
from truckride.params.io import BUILTIN_SETS
from truckride.params.statics import static_solution
from truckride.suspension import air_spring as air_law
from truckride.suspension.bogie import (
    equaliser_loads,
    walking_beam_loads,
    walking_beam_pitch_frequency,
)

SHIPPED = [n for n in ("rigid-6x4", "tractor-semitrailer") if n in BUILTIN_SETS and BUILTIN_SETS[n].exists()]


# --------------------------------------------------------------------------------- test vehicles
def rigid_6x4(kind="walking_beam", rear2=None, **bogie):
    """realistic with its rear axle doubled into a tandem at 4.3 / 5.65 m (each like its rear)."""
    p = load_params("realistic")
    f, r = p.axles
    r2 = dataclasses.replace(r, name="rear2", x=5.65, **(rear2 or {}))
    axles = (f, dataclasses.replace(r, name="rear1", x=4.3), r2)
    return p.replace(axles=axles, bogies=(BogieParams(kind=kind, axles=("rear1", "rear2"), **bogie),), name="rigid3")


def semitrailer(payload=20000.0, ei_factor=1.0, **trailer_axle):
    """realistic as a tractor (no body, no subframe) with a 13 m semitrailer (frame like realistic's)
    from x = 3.0 m, kingpin at 4.5 m, three axles like realistic's rear at 12.0 / 13.3 / 14.6 m."""
    p = load_params("realistic")
    f, r = p.axles
    frame = dataclasses.replace(p.frame, length=13.0, EI=p.frame.EI * ei_factor)
    tax = tuple(dataclasses.replace(r, name=f"trailer{i + 1}", x=x, unit="semitrailer", driven=False, **trailer_axle)
                for i, x in enumerate((12.0, 13.3, 14.6)))
    pay = LumpedMass(name="payload", mass=payload, x=9.5, length=12.0, pitch_inertia=payload * 12.0**2 / 12, z=1.0)
    t = TrailerParams(name="semitrailer", frame=frame, frame_start=3.0, coupling=CouplingParams(x=4.5), lumped=(pay,))
    lead_frame = dataclasses.replace(p.frame, EI=p.frame.EI * ei_factor)
    return p.replace(axles=(f, r) + tax, trailers=(t,), body=None, frame=lead_frame,
                     lumped=tuple(m for m in p.lumped if m.name != "subframe"), name="semi")


def b_double():
    """The semitrailer towing a second 9 m semitrailer (10 t) kinged on its rear at 15.0 m, two axles."""
    p = semitrailer()
    t1 = p.trailers[0]
    r = p.axles[-1]
    pay = LumpedMass(name="pay2", mass=10000.0, x=19.0, length=8.0, pitch_inertia=10000.0 * 8.0**2 / 12, z=1.0)
    t2 = TrailerParams(name="second", frame=dataclasses.replace(t1.frame, length=9.0), frame_start=14.0,
                       coupling=CouplingParams(x=15.0), towed_by="semitrailer", lumped=(pay,))
    ax = tuple(dataclasses.replace(r, name=f"second{i + 1}", x=x, unit="second") for i, x in enumerate((20.5, 21.85)))
    return p.replace(trailers=(t1, t2), axles=p.axles + ax, name="b_double")


def air_axle(a):
    """The axle with one default air spring per side instead of its leaf."""
    sus = dataclasses.replace(a.suspension, spring_rate=None, friction_force=0.0, friction_model="coulomb")
    return dataclasses.replace(a, suspension=sus, air_spring=AirSpringParams())


VEHICLES = {
    "walking_beam": rigid_6x4,
    "walking_beam_offset": lambda: rigid_6x4(pivot_offset=0.2, beam_inertia=150.0),
    "equaliser": lambda: rigid_6x4("equaliser", rocker_arm_front=0.12, rocker_arm_rear=0.2, eye_fraction_front=0.45),
    "semitrailer": semitrailer,
    "b_double": b_double,
    **{n: (lambda n=n: load_params(n)) for n in SHIPPED},
}


def weight_sprung(p, driver_mass=0.0):
    from truckride.params.statics import sprung_items

    return GRAVITY * (sum(m for m, _ in sprung_items(p, driver_mass)) + sum(t.mass for t in p.trailers))


def _loads(sl, p):
    return np.array([sl.axle_loads[a.name] for a in p.axles]), np.array([sl.coupling_loads[t.name] for t in p.trailers])


def _held(model, prefix_free):
    """(K, M, names) of the sub-block of the DOFs whose names start with one of ``prefix_free``
    (every other DOF held)."""
    idx = [i for i, d in enumerate(model.dofs) if d.startswith(tuple(prefix_free))]
    return model.K[np.ix_(idx, idx)], model.M[np.ix_(idx, idx)], [model.dofs[i] for i in idx]


def _condense(K, M, names, keep):
    """Schur complement of K on the DOFs ``keep`` (the others massless: the series rates), and
    the mass sub-block of ``keep``."""
    k = [i for i, n in enumerate(names) if n in keep]
    o = [i for i in range(len(names)) if i not in k]
    Kr = K[np.ix_(k, k)] - K[np.ix_(k, o)] @ np.linalg.solve(K[np.ix_(o, o)], K[np.ix_(o, k)])
    return Kr, M[np.ix_(k, k)]


# ----------------------------------------------------------------------------------------- statics
@pytest.mark.parametrize("name", list(VEHICLES))
def test_static_loads_equal_static_solution_rigid_frames(name):
    """Rigid frames (n_modes = 0), the sprung weight on the springs (static_solution's load case):
    every axle's and coupling's load equals static_solution within 1e-9, and they add up to the
    weight."""
    p = VEHICLES[name]()
    m = build_pitch_plane(p, n_modes=0, driver=False)
    sl = static_loads(m, unsprung_weight=False)
    ref = static_solution(p, 0.0)
    axles, coup = _loads(sl, p)
    W = weight_sprung(p)
    np.testing.assert_allclose(axles, ref.axle_loads, rtol=1e-9, atol=1e-9 * W)
    np.testing.assert_allclose(coup, ref.coupling_loads, rtol=1e-9, atol=1e-9 * W)
    assert abs(axles.sum() - W) < 1e-9 * W
    assert abs(sl.weight - W) < 1e-9 * W


def test_static_loads_with_a_seated_driver():
    """A Patil driver (all of him on the cushion at the seat station) adds his mass at seat.x, as
    static_solution's driver_mass does."""
    p = rigid_6x4()
    p = p.replace(driver=dataclasses.replace(p.driver, model="patil1977"))
    m = build_pitch_plane(p, n_modes=0, driver=True)
    dm = float(np.sum(m.M[np.ix_(*[[i for i, d in enumerate(m.dofs) if d.startswith("driver_")]] * 2)]))
    sl = static_loads(m, unsprung_weight=False)
    np.testing.assert_allclose(_loads(sl, p)[0], static_solution(p, dm).axle_loads, rtol=1e-9)


@pytest.mark.parametrize("name", ["semitrailer", "walking_beam_offset"])
def test_stiff_frames_tend_to_the_rigid_statics(name):
    """Flexible frames of 10⁷ × the bending stiffness (3 modes each): the loads tend to the rigid
    units' (the semitrailer on four supports is statically indeterminate, so its frame's
    bending shares the load; the error falls as 1/EI)."""
    p = VEHICLES[name]()
    stiff = p.replace(frame=dataclasses.replace(p.frame, EI=p.frame.EI * 1e7),
                      trailers=tuple(dataclasses.replace(t, frame=dataclasses.replace(t.frame, EI=t.frame.EI * 1e7))
                                     for t in p.trailers))
    ref = static_solution(p, 0.0)
    W = weight_sprung(p)
    flex = _loads(static_loads(build_pitch_plane(p, n_modes=3, driver=False), unsprung_weight=False), p)
    rig = _loads(static_loads(build_pitch_plane(stiff, n_modes=3, driver=False), unsprung_weight=False), p)
    np.testing.assert_allclose(rig[0], ref.axle_loads, atol=1e-6 * W)
    np.testing.assert_allclose(rig[1], ref.coupling_loads, atol=1e-6 * W)
    assert abs(flex[0].sum() - W) < 1e-9 * W  # a flexible frame shares differently, same total


@pytest.mark.parametrize("name", list(VEHICLES))
def test_tire_loads_add_up_to_the_gross_weight(name):
    """Full gravity, flexible frames: the tires carry every unit's sprung mass and every axle."""
    p = VEHICLES[name]()
    sl = static_loads(build_pitch_plane(p, n_modes=3, driver=False))
    W = weight_sprung(p) + GRAVITY * p.unsprung_mass
    assert abs(sum(sl.tire_loads.values()) - W) < 1e-9 * W
    assert abs(sl.weight - W) < 1e-9 * W


def test_walking_beam_centred_shares_equally_whatever_its_axles():
    """A centred pivot: equal spring loads, even with unequal axles (heavier, stiffer tires on
    rear2), on a flexible frame with full gravity — the beam is statically determinate (eq. (1)
    of truckride.suspension.bogie); an offset pivot shares by the lever rule."""
    r = load_params("realistic").axles[1]
    p = rigid_6x4(rear2=dict(unsprung_mass=1400.0, tire=dataclasses.replace(r.tire, stiffness=1.3e6)))
    sl = static_loads(build_pitch_plane(p, n_modes=3, driver=True))
    f1, f2 = sl.axle_loads["rear1"], sl.axle_loads["rear2"]
    assert abs(f1 - f2) < 1e-9 * f1
    p = rigid_6x4(pivot_offset=0.25)
    sl = static_loads(build_pitch_plane(p, n_modes=3, driver=True))
    f1, f2 = sl.axle_loads["rear1"], sl.axle_loads["rear2"]
    e1, e2 = walking_beam_loads(f1 + f2, 1.35, 0.25)
    assert abs(f1 - e1) < 1e-9 * f1 and abs(f2 - e2) < 1e-9 * f2


def test_equaliser_shares_by_its_rocker_and_balances_it():
    """Eq. (3): F1 = W β2 r2/(β1 r1 + β2 r2); the leaves' forces balance the rocker,
    β1 F1 r1 = β2 F2 r2 (the condensed rocker DOF, eq. (2) of truckride.modal.bogies)."""
    b = dict(rocker_arm_front=0.12, rocker_arm_rear=0.2, eye_fraction_front=0.45, eye_fraction_rear=0.55)
    p = rigid_6x4("equaliser", **b)
    m = build_pitch_plane(p, n_modes=3, driver=False)
    sl = static_loads(m)
    f1, f2 = sl.axle_loads["rear1"], sl.axle_loads["rear2"]
    e = equaliser_loads(f1 + f2, 0.12, 0.2, 0.45, 0.55)
    assert abs(f1 - e.front) < 1e-9 * f1 and abs(f2 - e.rear) < 1e-9 * f2
    y = m.static_response(m.gravity_load(GRAVITY))
    k = p.axles[1].suspension.spring_rate
    F1, F2 = k * y["rear1_leaf_defl"], k * y["rear2_leaf_defl"]
    assert abs(F1 - f1) < 1e-9 * f1 and abs(F2 - f2) < 1e-9 * f2
    assert abs(0.45 * F1 * 0.12 - 0.55 * F2 * 0.2) < 1e-9 * F1
    # the symmetric equaliser's spring is the two leaves' rate
    geo = bogie_geometry(rigid_6x4("equaliser"), rigid_6x4("equaliser").bogies[0])
    assert geo.rate == pytest.approx(2 * k, rel=1e-14) and geo.shares == (0.5, 0.5)


# ------------------------------------------------------------------------------------- bogie pitch
@pytest.mark.parametrize("offset, inertia", [(0.0, 0.0), (0.0, 300.0), (0.2, 150.0)])
def test_walking_beam_pitch_frequency_with_the_frame_held(offset, inertia):
    """Frame (and everything on it) held, the pivot still: the beam's pitch about the pivot
    (z1 = −a θ, z2 = b θ) has √((k_t1 a² + k_t2 b²)/(J_b + m1 a² + m2 b²))/2π
    (walking_beam_pitch_frequency).  Centred on equal axles the pitch mode is one of the axle
    pair's two modes exactly (the pivot stays still by symmetry)."""
    r = load_params("realistic").axles[1]
    rear2 = {} if offset == 0.0 else dict(unsprung_mass=1300.0, tire=dataclasses.replace(r.tire, stiffness=1.2e6))
    p = rigid_6x4(pivot_offset=offset, beam_inertia=inertia, rear2=rear2)
    m = build_pitch_plane(p, n_modes=3, driver=False)
    K, M, names = _held(m, ["rear1_axle", "rear2_axle"])
    a1, a2 = p.axles[1], p.axles[2]
    ref = walking_beam_pitch_frequency(1.35, a1.tire.axle_stiffness, a2.tire.axle_stiffness, offset, inertia,
                                       a1.unsprung_mass, a2.unsprung_mass)
    a = 0.675 + offset
    b = 1.35 - a
    t = np.array([-a, b])
    f = math.sqrt((t @ K @ t) / (t @ M @ t)) / (2 * math.pi)
    assert abs(f - ref) < 1e-12 * ref
    if offset == 0.0:
        fr = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True)) / (2 * math.pi)
        assert np.min(np.abs(fr - ref)) < 1e-12 * ref
    # the beam's pitch output is (z2 − z1)/s
    m = build_pitch_plane(p, n_modes=0, driver=False)
    j = m.outputs.index(f"{group_name(p.bogies[0])}_beam_pitch")
    i1, i2 = m.dofs.index("rear1_axle"), m.dofs.index("rear2_axle")
    assert m.C[j, i2] == pytest.approx(1 / 1.35) and m.C[j, i1] == pytest.approx(-1 / 1.35)


# --------------------------------------------------------------------------------- the semitrailer
def _trailer_rigid(p):
    """(m, x_cg, J_cg) of the semitrailer's frame and payload on their axis (heights off)."""
    t = p.trailers[0]
    fr = t.frame
    items = [(fr.mass, t.frame_start + fr.length / 2, fr.pitch_inertia if fr.pitch_inertia is not None
              else fr.mass * fr.length**2 / 12)] + [(x.mass, x.x, x.pitch_inertia) for x in t.lumped]
    m = sum(i[0] for i in items)
    xg = sum(i[0] * i[1] for i in items) / m
    return m, xg, sum(i[2] + i[0] * (i[1] - xg) ** 2 for i in items)


def _series(a):
    return 1.0 / (1.0 / a.suspension.spring_rate + 1.0 / a.tire.axle_stiffness)


def test_semitrailer_pinned_on_a_held_tractor_pitches_about_the_kingpin():
    """Tractor held, rigid trailer frame: the trailer is one pitch DOF about the kingpin on its
    axles' series leaf–tire rates, ω² = Σ k_i (x_i − x_c)² / (J_cg + m (x_c − x̄)²) (the axles
    taken massless: the Schur complement of the trailer's axle DOFs).  The pin eliminates the
    trailer's bounce: its pitch about the centre of mass stays, z = z_c − (x_c − x̄) θ."""
    p = semitrailer()
    m = build_pitch_plane(p, n_modes=0, driver=False, heights=False)
    assert "semitrailer_frame_bounce" not in m.dofs and "semitrailer_frame_pitch" in m.dofs
    K, M, names = _held(m, ["semitrailer_", "trailer"])
    Kr, Mr = _condense(K, M, names, ["semitrailer_frame_pitch"])
    mt, xg, J = _trailer_rigid(p)
    xc = p.trailers[0].coupling.x
    k_th = sum(_series(a) * (a.x - xc) ** 2 for a in tax_of(p))
    assert Mr[0, 0] == pytest.approx(J + mt * (xc - xg) ** 2, rel=1e-12)
    assert Kr[0, 0] == pytest.approx(k_th, rel=1e-12)


def tax_of(p):
    return p.unit_axles("semitrailer")


def test_kingpin_force_is_the_pins_multiplier():
    """``<trailer>_coupling_force``: statically the load static_loads finds (the multiplier of the
    pin, both couplings of a B-double too), dynamically the force of a stiff plate spring
    (10¹⁰ N/m: its penalty error ~ 1e-4)."""
    for q in (semitrailer(), b_double()):
        pin = build_pitch_plane(q, n_modes=3)
        y = pin.static_response(pin.gravity_load(GRAVITY))
        for t in q.trailers:
            assert y[f"{t.name}_coupling_force"] == pytest.approx(static_loads(pin).coupling_loads[t.name], rel=1e-9)
    p = semitrailer()
    pin = build_pitch_plane(p, n_modes=3)
    P = static_loads(pin).coupling_loads["semitrailer"]
    assert static_solution(p, 0.0).coupling_loads[0] > 0.8 * P > 0  # the flexible frames share a little
    stiff = build_pitch_plane(p, n_modes=3, coupling=1e10)
    f = [0.5, 1.5, 3.0, 8.0, 15.0]
    io = (["semitrailer_coupling_force"], ["road_front_z", "road_trailer2_z", "trailer1_susp_force"])
    h_pin, h_spring = pin.frf(f, *io), stiff.frf(f, *io)
    assert np.abs(h_pin - h_spring).max() < 1e-3 * np.abs(h_pin).max()


def test_semitrailer_on_a_vanishing_coupling_is_two_separate_bodies():
    """coupling = 0 N/m: the tractor's modes are the tractor's alone, the trailer's rigid heave and
    pitch those of the 2-DOF body on its axles (closed form); a stiff coupling tends to the pin."""
    p = semitrailer()
    free = build_pitch_plane(p, n_modes=2, driver=False, heights=False, coupling=0.0)
    # the trailer alone: 2-DOF heave/pitch of a rigid body on its series rates
    m0 = build_pitch_plane(p, n_modes=0, driver=False, heights=False, coupling=0.0)
    K, M, names = _held(m0, ["semitrailer_", "trailer"])
    Kr, Mr = _condense(K, M, names, ["semitrailer_frame_bounce", "semitrailer_frame_pitch"])
    mt, xg, J = _trailer_rigid(p)
    tax = p.unit_axles("semitrailer")
    k = np.array([_series(a) for a in tax])
    r = np.array([a.x - xg for a in tax])
    K2 = np.array([[k.sum(), (k * r).sum()], [(k * r).sum(), (k * r * r).sum()]])
    np.testing.assert_allclose(Mr, np.diag([mt, J]), rtol=1e-12, atol=1e-9 * J)
    np.testing.assert_allclose(Kr, K2, rtol=1e-10, atol=1e-10 * K2.max())
    # the tractor's block is the tractor alone (no coupling, no trailer)
    tractor = p.replace(axles=p.lead_axles, trailers=())
    alone = build_pitch_plane(tractor, n_modes=2, driver=False, heights=False)
    idx = [free.dofs.index(d) for d in alone.dofs]
    assert np.allclose(free.K[np.ix_(idx, idx)], alone.K, rtol=0, atol=1e-9 * np.abs(alone.K).max())
    assert np.array_equal(free.M[np.ix_(idx, idx)], alone.M)
    f_alone = alone.undamped_frequencies()
    f_free = free.undamped_frequencies()
    for f in f_alone:
        assert np.min(np.abs(f_free - f)) < 1e-9 * f
    # a stiff coupling spring tends to the pin
    pin = build_pitch_plane(p, n_modes=2, driver=False, heights=False)
    stiff = build_pitch_plane(p, n_modes=2, driver=False, heights=False, coupling=1e11)
    fp, fs = pin.undamped_frequencies(), stiff.undamped_frequencies()[:-1]  # the spring's own mode last
    np.testing.assert_allclose(fs[:8], fp[:8], rtol=1e-4)
    lp, ls = static_loads(pin), static_loads(stiff)
    assert ls.coupling_loads["semitrailer"] == pytest.approx(lp.coupling_loads["semitrailer"], rel=1e-6)


def test_articulated_model_runs_the_spectral_and_time_paths():
    """The pinned model drives like the rigid truck: road inputs per axle delayed by station,
    ISO 2631 spectral comfort at the seat, a ZOH response."""
    from truckride.modal.response import axle_offsets, simulate_zoh
    from truckride.modal.spectral import spectral_comfort

    p = semitrailer()
    m = build_pitch_plane(p, n_modes=3)
    assert [f"road_{a.name}" for a in p.axles] == list(m.road_inputs)
    np.testing.assert_allclose(axle_offsets(m), [a.x - p.axles[0].x for a in p.axles])
    assert np.all(m.poles().real < 0)
    a = spectral_comfort(m, 80 / 3.6, road_class="B", outputs=["seat_acc", "semitrailer_frame_mid_acc"])
    assert 0.05 < a.a_w["seat_acc"] < 3.0 and np.isfinite(a.a_w["semitrailer_frame_mid_acc"])
    t = np.arange(0, 1.0, 1e-3)
    U = np.zeros((t.size, len(m.inputs)))
    U[:, m.inputs.index("road_trailer1_z")] = 0.01
    y = simulate_zoh(m, t, U, outputs=["semitrailer_coupling_acc", "frame_trailer1_acc"])
    assert np.all(np.isfinite(y["semitrailer_coupling_acc"]))


# ---------------------------------------------------------------------------------------- air axles
def test_air_axles_take_the_slow_rate_and_the_zener_branch():
    """An air axle's spring is its bags' slow limit (AxleParams.air_rate); air='zener' adds the
    Maxwell branch (3) whose sum with the slow rate is the Zener element (6)/(7) of
    truckride.suspension.air_spring: the same complex stiffness at every frequency, the slow
    limit at low frequency."""
    p = semitrailer(air_spring=AirSpringParams(),
                    suspension=dataclasses.replace(load_params("realistic").axles[1].suspension, spring_rate=None,
                                                   friction_force=0.0, friction_model="coulomb"))
    ax = p.axles[2]
    assert ax.is_air
    slow = build_pitch_plane(p, n_modes=3)
    el = {e.name: e for e in slow.elements}
    assert el["trailer1_susp"].k == ax.air_rate
    kM, cM = zener_maxwell(ax)
    z = ax.air_spring.zener()
    nb = 2 * ax.bags_per_side
    w = np.array([0.1, 1.0, 10.0, 100.0, 1e3])
    K_model = ax.air_rate + kM * 1j * w * cM / (kM + 1j * w * cM)
    np.testing.assert_allclose(K_model, nb * air_law.complex_stiffness(w, z), rtol=1e-12)
    zen = build_pitch_plane(p, n_modes=3, air="zener")
    assert zen.n_states == slow.n_states + 3 and np.all(zen.poles().real < 0)
    h0 = slow.frf([1e-3], ["semitrailer_frame_mid_acc"], ["road_trailer1_z"])
    h1 = zen.frf([1e-3], ["semitrailer_frame_mid_acc"], ["road_trailer1_z"])
    assert abs(h1 - h0).max() < 1e-3 * abs(h0).max()
    # an air bogie: one spring of the two air rates on the area-weighted deflection
    p2 = semitrailer()
    axles = p2.axles[:3] + (air_axle(p2.axles[3]), air_axle(p2.axles[4]))
    p2 = p2.replace(axles=axles, bogies=(BogieParams(kind="air", axles=("trailer2", "trailer3")),))
    m2 = build_pitch_plane(p2, n_modes=0, driver=False)
    e2 = {e.name: e for e in m2.elements}
    assert e2["trailer2_trailer3_spring"].k == pytest.approx(axles[3].air_rate + axles[4].air_rate, rel=1e-14)
    sl = static_loads(m2, unsprung_weight=False)
    np.testing.assert_allclose(_loads(sl, p2)[0], static_solution(p2, 0.0).axle_loads, rtol=1e-9)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_sets_build_every_way(name):
    """The shipped multi-axle sets: stable with flexible frames, with air axles' Zener states (one
    per air axle with a reservoir) and carried (a single unit only)."""
    p = load_params(name)
    m = build_pitch_plane(p, n_modes=3)
    assert np.all(m.poles().real < 0)
    n_air = sum(zener_maxwell(a) is not None for a in p.axles)
    z = build_pitch_plane(p, n_modes=3, air="zener")
    assert z.n_states == m.n_states + n_air and np.all(z.poles().real < 0)
    if not p.trailers:
        c = build_pitch_plane(p, carried=True)
        sl = static_loads(c)
        assert abs(sum(sl.tire_loads.values()) - sl.weight) < 1e-9 * sl.weight
        assert np.all(c.poles().real < 0)


def test_carried_truck_with_a_bogie():
    """carried=True on the tandem: stable, the tires carry the weight, the centred beam still shares
    equally (the bogie's spring loads in the heights' geometric stiffness from static_solution)."""
    m = build_pitch_plane(rigid_6x4(), carried=True)
    assert np.all(m.poles().real < 0)
    sl = static_loads(m)
    assert abs(sum(sl.tire_loads.values()) - sl.weight) < 1e-9 * sl.weight
    assert abs(sl.axle_loads["rear1"] - sl.axle_loads["rear2"]) < 1e-9 * sl.axle_loads["rear1"]


# --------------------------------------------------------------------------------------- refusals
def test_bad_layouts_refused():
    p = semitrailer()
    with pytest.raises(InputError, match="carried"):
        build_pitch_plane(p, carried=True)
    with pytest.raises(InputError, match="coupling"):
        build_pitch_plane(p, coupling=-1.0)
    with pytest.raises(InputError, match="coupling"):
        build_pitch_plane(p, coupling="hinge")
    with pytest.raises(InputError, match="air"):
        build_pitch_plane(p, air="fast")
    with pytest.raises(InputError, match="force_inputs"):
        build_pitch_plane(p, air="zener", force_inputs=False)
    with pytest.raises(InputError, match="rocker arms"):
        build_pitch_plane(rigid_6x4("equaliser", rocker_arm_front=0.7))


def test_two_axle_truck_has_no_new_structure():
    """The two-axle sets build as before: no constraint, no bogie outputs, no layout meta."""
    m = build_pitch_plane("realistic")
    assert not m.builder.constraints and "units" not in m.meta and "rigid_translation_full" not in m.meta
    assert [e.name for e in m.elements][:3] == ["front_susp", "front_tire", "rear_susp"]
