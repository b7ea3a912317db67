"""Semi-active dampers and controllers on the MuJoCo truck (truckride.truck.semi_active)."""

import math
from pathlib import Path

import numpy as np
import pytest

from truckride.comfort import evaluate
from truckride.errors import InputError
from truckride.params import load_params, load_quarter_car
from truckride.terrain import generate_road
from truckride.truck.semi_active import (
    ENVELOPE,
    V_REF,
    corner_quarter_cars,
    make_corner_damper,
    make_truck_plugin,
    parse_controller_params,
)
from truckride.truck.simulate import TruckSimulation

P = load_params("realistic")
#: the realistic set with its box body welded to the frame as a spread payload (before issue 11 item 1):
#: the tests below that were measured on it keep its numbers
WELDED = load_params(str(Path(__file__).resolve().parents[1] / "data" / "realistic_welded_payload.toml"))
ROAD = generate_road("C", length=80, dx=0.05, seed=3)
V = 60 / 3.6


def _aw(sig, ch, run_in=0.5):
    e = sig.after(run_in)
    return evaluate(e[ch], e.fs, axis="z", location="seat", spectrum=False).a_w


@pytest.fixture(scope="module")
def passive_run():
    return TruckSimulation(P, ROAD, speed=V, duration=2.0).run()


def test_corner_masses_add_up_to_the_built_truck():
    """Conservation check: the corners' sprung + unsprung masses sum to MuJoCo's total model mass
    (mj_getTotalmass, an independent count of every body the builder made, driver included)."""
    import mujoco

    sim = TruckSimulation(P, None, speed=10.0, duration=0.5)
    qc = corner_quarter_cars(P)
    total = sum(2 * (q.sprung_mass + q.unsprung_mass) for q in qc.values())
    # the truck's subtree: the rolling tires' contact patches (0.1 kg world bodies, numerical) are not the truck's
    m = sim.model
    assert total == pytest.approx(mujoco.mj_getTotalmass(m) - float(m.body_subtreemass[0] - m.body_subtreemass[
        m.body("frame_seg00").id]), rel=1e-9)


def test_truck_gains_keep_the_reference_damping_ratios():
    """Closed form: c_sky / (2 sqrt(k_s M_s)) and c_gnd / (2 sqrt((k_s + k_t) m_u)) of every truck corner
    equal the thesis Table 4.2 quarter car's (1290 / (2 sqrt(19960 * 365)) = 0.2389; 1290 / (2 sqrt(195460 * 40))
    = 0.2307); the envelope is 0.2 ... 2.2 of the corner's passive coefficient (258/1290, 2838/1290)."""
    ref = load_quarter_car("thesis")
    assert 1290 / (2 * math.sqrt(19960 * 365)) == pytest.approx(0.2389, abs=1e-4)
    for a in P.axles:
        q = corner_quarter_cars(P)[a.name]
        assert q.c_sky / (2 * math.sqrt(q.spring_rate * q.sprung_mass)) == pytest.approx(0.2389, abs=1e-4)
        assert q.c_gnd / (2 * math.sqrt((q.spring_rate + q.tire_stiffness) * q.unsprung_mass)) == pytest.approx(
            0.2307, abs=1e-4)
        assert q.damping == a.suspension.damping / 2
        assert (q.c_min / q.damping, q.c_max / q.damping) == pytest.approx((ref.c_min / ref.damping,
                                                                             ref.c_max / ref.damping))
        assert q.spring_rate == a.suspension.spring_rate / 2
    assert ENVELOPE == pytest.approx((258 / 1290, 2838 / 1290))


@pytest.mark.parametrize("kind", ["spencer", "boucwen"])
def test_scaled_mr_damper_is_parallel_units(kind):
    """An MR damper scaled by s is s units in parallel: along the same stroke its force is exactly s times
    the unscaled model's (rtol 1e-12: the internal states are the same, only the force parameters scale),
    and its secant at full command and V_REF equals the corner's c_max."""
    from truckride.damper import BoucWenMRDamper, SpencerMRDamper

    q = corner_quarter_cars(P)["rear"]
    d, info = make_corner_damper(kind, q)
    s = info["units_in_parallel"]
    base = SpencerMRDamper() if kind == "spencer" else BoucWenMRDamper()
    t = np.arange(1, 400) * 1e-3
    x = 0.01 * np.sin(2 * np.pi * 2.5 * t)
    xd = 0.01 * 2 * np.pi * 2.5 * np.cos(2 * np.pi * 2.5 * t)
    cmd = base.command_max * (t > 0.2)
    f1 = [d.step(np.array([a]), np.array([b]), 1e-3, np.array([c]))[0] for a, b, c in zip(x, xd, cmd, strict=True)]
    f0 = [base.step(np.array([a]), np.array([b]), 1e-3, np.array([c]))[0] for a, b, c in zip(x, xd, cmd, strict=True)]
    np.testing.assert_allclose(f1, s * np.array(f0), rtol=1e-12, atol=1e-9 * s * np.max(np.abs(f0)))
    d.reset()
    _, hi = d.force_envelope(np.array([V_REF]), np.array([0.0]))
    assert hi[0] / V_REF == pytest.approx(q.c_max, rel=1e-12)
    assert 0 < info["c_min"] < info["c_max"]


def test_passive_through_the_ecu_equals_the_builtin_damper(passive_run):
    """``passive`` (the corner's c_s through sensor model, ECU, projection, inverse and ideal damper) writes a
    correction of round-off size: the run equals the truck's built-in passive damper to 1e-9 (it is bit-identical
    with the float paths today); the force the plugin logs is c_s times the extension rate the truck recorded."""
    plug, used = make_truck_plugin(P, "passive")
    s = TruckSimulation(P, ROAD, speed=V, duration=2.0).run(plugin=plug)
    for ch in ("seat_acc_z", "frame_mid_acc_z", "driver_head_acc_z", "susp_front_L_defl", "tire_rear_R_force"):
        ref = passive_run[ch]
        np.testing.assert_allclose(s[ch], ref, rtol=1e-9, atol=1e-9 * np.max(np.abs(ref)))
    f = np.array(plug.log["f_delivered"])
    for i, c in enumerate(plug.corners):
        cs = used[c.rsplit("_", 1)[0]]["passive_c"]
        np.testing.assert_allclose(f[:, i], -cs * s[f"susp_{c}_vel"][1:], rtol=1e-12, atol=1e-9)
    assert not np.any(plug.log["clipped"])
    assert used["front"]["controller"]["c"] == P.axles[0].suspension.damping / 2


def test_skyhook_lowers_frame_aw_and_stays_dissipative(passive_run):
    """Skyhook (truck-scale c_sky, ideal damper 0.2...2.2 c_s) on class C at 60 km/h, 2 s: the frame a_w
    above the axles and mid-frame drop vs passive (measured ratios 0.80-0.81 here, seat 0.95; asserted < 0.92, i.e. a margin
    of at least 8 %), and every control step is dissipative, F v >= 0 (the plugin's own log, whose velocities
    are the extension rates the truck recorded).  On the welded-payload set, where the ratios were
    measured: with the cargo body on mounts the mid-frame, a light beam between the mounts, rises
    under the same skyhook (measured 1.18 with 50 MN/m shear plates) — a law tuned for the welded
    truck."""
    plug, used = make_truck_plugin(WELDED, "skyhook")
    s = TruckSimulation(WELDED, ROAD, speed=V, duration=2.0).run(plugin=plug)
    passive = TruckSimulation(WELDED, ROAD, speed=V, duration=2.0).run()
    for ch in ("frame_front_acc_z", "frame_mid_acc_z", "frame_rear_acc_z"):
        ratio = _aw(s, ch) / _aw(passive, ch)
        assert ratio < 0.92, (ch, ratio)
    f = np.array(plug.log["f_delivered"])
    v = np.array(plug.log["v_ext"])
    np.testing.assert_array_equal(v, -np.column_stack([s[f"susp_{c}_vel"][1:] for c in plug.corners]))
    assert np.all(f * v >= 0.0)
    summ = plug.summary()
    assert set(summ) == set(plug.corners)
    for c, r in summ.items():
        assert 0.05 < r["clipped_share"] < 0.95 and r["min_power_W"] >= 0.0
        assert 0 < r["mean_abs_force_N"] < r["peak_abs_force_N"]
        # delivered force inside the envelope c_min |v| ... c_max |v|
        q = corner_quarter_cars(P)[c.rsplit("_", 1)[0]]
        i = plug.corners.index(c)
        assert np.all(np.abs(f[:, i]) <= q.c_max * np.abs(v[:, i]) * (1 + 1e-12))
        assert np.all(np.abs(f[:, i]) >= q.c_min * np.abs(v[:, i]) * (1 - 1e-12))
    assert used["rear"]["controller"]["c_sky"] > used["front"]["controller"]["c_sky"] > 10 * 1290


@pytest.mark.parametrize("name, kw, msg", [
    ("nope", {}, r"unknown controller 'nope'; choose one of: passive, .*skyhook"),
    ("skyhook", {"c_sky": -1.0}, r"c_sky must be a finite number >= 0"),
    ("hy-sh-b", {"sky": 1.5}, r"skyhook weight must be in \[0, 1\], got 1.5"),
    ("skyhook", {"gain": 3.0}, r"unknown parameter 'gain' for controller 'skyhook'"),
    ("pid-double-hinf", {}, r"not available on the truck"),
])
def test_bad_controller_input(name, kw, msg):
    with pytest.raises(InputError, match=msg):
        make_truck_plugin(P, name, overrides=kw)


def test_bad_damper_envelope_and_params():
    with pytest.raises(InputError, match=r"unknown damper 'mr'; choose one of: ideal, onoff, spencer, boucwen"):
        make_truck_plugin(P, "skyhook", damper="mr")
    with pytest.raises(InputError, match="must exceed"):
        make_truck_plugin(P, "skyhook", envelope=(2.0, 1.0))
    with pytest.raises(InputError, match="must be KEY=VALUE"):
        parse_controller_params(["c_sky"])
    with pytest.raises(InputError, match="must be a number, got 'abc'"):
        parse_controller_params(["c_sky=abc"])
    assert parse_controller_params(["c_sky=2e4", " alpha = 0.3"]) == {"c_sky": 2e4, "alpha": 0.3}


def test_user_override_and_truck_scale_robust_designs():
    """Overrides are absolute and reach every axle; H-infinity designs on the corner quarter cars succeed
    (stable, gamma finite) and PID gains scale with the corner's mass."""
    plug, used = make_truck_plugin(P, "skyhook", overrides={"c_sky": 20000.0})
    assert all(u["controller"]["c_sky"] == 20000.0 for u in used.values())
    _, used = make_truck_plugin(P, "hinf")
    assert all(0 < u["controller"]["gamma"] < 10 for u in used.values())
    _, used = make_truck_plugin(P, "pid")
    q = corner_quarter_cars(P)["front"]
    assert used["front"]["controller"]["kp"] == pytest.approx(100.0 * q.sprung_mass / 365.0)


def test_every_controller_runs_on_the_truck_and_is_dissipative():
    """Every registered law but pid-double-hinf (refused) builds at truck scale with every damper model
    (parameters JSON-able) and, with the ideal damper, drives the truck 0.3 s with F v >= 0 at every step."""
    import json

    from truckride.control import controller_names
    from truckride.truck.semi_active import DAMPERS

    sim = TruckSimulation(P, ROAD, speed=V, duration=0.3)
    for name in controller_names():
        if name == "pid-double-hinf":
            continue
        for d in DAMPERS:
            _, used = make_truck_plugin(P, name, damper=d)
            json.dumps(used)
        plug, _ = make_truck_plugin(P, name)
        s = sim.run(plugin=plug)
        assert np.all(np.isfinite(s["seat_acc_z"])), name
        assert min(r["min_power_W"] for r in plug.summary().values()) >= 0.0, name


def test_policy_file_is_a_truck_controller(tmp_path):
    """``policy:FILE`` (truckride learn) runs through make_truck_plugin like any law; zero gains are
    the passive damper (F = c_s v), so the seat a_w is within 2 % of the passive truck's (the ideal
    damper's command is held for the control period, the built-in damper is implicit)."""
    from truckride.control.linear_policy import FEATURES, LinearPolicy
    from truckride.terrain import to_heightfield
    from truckride.truck.semi_active import make_truck_plugin

    p = load_params("realistic")
    f = LinearPolicy(np.zeros((len(p.axles), len(FEATURES))), [a.name for a in p.axles]).save(tmp_path / "pol.json")
    plug, used = make_truck_plugin(p, f"policy:{f}")
    assert used["front"]["controller"]["name"] == "policy"
    road = to_heightfield(generate_road("C", length=60, dx=0.05, seed=2), cell_y=0.25)
    s = TruckSimulation(p, road, speed=60 / 3.6, duration=2.0).run(plugin=plug).after(0.5)
    ref = TruckSimulation(p, road, speed=60 / 3.6, duration=2.0).run().after(0.5)
    a = evaluate(s["seat_acc_z"], s.fs, axis="z", spectrum=False).a_w
    b = evaluate(ref["seat_acc_z"], ref.fs, axis="z", spectrum=False).a_w
    assert a == pytest.approx(b, rel=0.02)
    plug2, _ = make_truck_plugin(p, f"policy:{f}", log=True)
    TruckSimulation(p, road, speed=60 / 3.6, duration=0.5).run(plugin=plug2)
    assert set(plug2.summary()) == {"front_L", "front_R", "rear_L", "rear_R"}
    with pytest.raises(InputError, match="no controller parameters"):
        make_truck_plugin(p, f"policy:{f}", overrides={"c_sky": 1.0})
    with pytest.raises(InputError, match="does not exist"):
        make_truck_plugin(p, f"policy:{tmp_path / 'missing.json'}")


@pytest.mark.parametrize("law", [n for n in __import__("truckride.control", fromlist=["x"]).controller_names()
                                 if n != "pid-double-hinf"])
def test_fused_fleet_ecu_equals_an_ecu_per_axle(law):
    """On the batch engine (9 trucks: 18 corners per axle, beyond the float kernels) every law runs
    through one ECU for all corners (stacked laws, damper bank); an ECU per axle is the reference.
    Same element-wise arithmetic: equal to 1e-9 relative (measured: bit for bit)."""
    from truckride.terrain import to_heightfield
    from truckride.truck.engines.batch import run_batch_setups
    from truckride.truck.semi_active import make_truck_plugin
    from truckride.truck.setup import TruckSetup

    p = load_params("realistic")
    road = to_heightfield(generate_road("C", length=30, dx=0.05, seed=4), cell_y=0.25)
    setups = [TruckSetup(p, road, speed=60 / 3.6, duration=0.3) for _ in range(9)]
    fused, _ = make_truck_plugin(p, law)
    ref, _ = make_truck_plugin(p, law)
    ref.fuse = False
    a = run_batch_setups(setups, fused, leaf_forces=False)
    assert fused._fused is not None and ref._fused is None
    b = run_batch_setups(setups, ref, leaf_forces=False)
    for sa, sb in zip(a, b, strict=True):
        for ch in ("seat_acc_z", "damper_front_L_force", "damper_rear_R_force"):
            np.testing.assert_allclose(sa[ch], sb[ch], rtol=1e-9, atol=1e-9 * np.max(np.abs(sb[ch])), err_msg=ch)
