"""Engines of one run set-up against each other: rollout and batch equal the Python loop bit for bit.

Reference: the Python loop (:func:`truckride.truck.engines.loop.run_loop`), itself tested against
the analytic models elsewhere.  ``mujoco.rollout`` and ``mujoco.batch`` run the same ``mj_step`` on
the same state and controls, so every sensor must agree exactly (tolerance 0); the batch engine's
leaf friction is solved from ``qfrc_constraint`` (least squares) instead of read from
``efc_force``, so the leaf force agrees to round-off (1e-9 of the static leaf load).
"""

from pathlib import Path

import numpy as np
import pytest

from truckride.errors import InputError
from truckride.params import load_params
from truckride.terrain import generate_road, to_heightfield
from truckride.truck.engines import rollout as rollout_engine
from truckride.truck.engines.batch import run_batch_setups
from truckride.truck.semi_active import make_truck_plugin
from truckride.truck.setup import TruckSetup
from truckride.truck.simulate import TruckSimulation

P = load_params("realistic").open_loop()  # the open-loop rollout steps the vertical / roll truck, Coulomb leaves
#: the realistic set with its box body welded to the frame as a spread payload (before issue 11 item 1):
#: the tests below that were measured on it keep its numbers
WELDED = load_params(str(Path(__file__).resolve().parents[1] / "data" / "realistic_welded_payload.toml"))
V, T = 60 / 3.6, 1.5


def _road(seed, cls="C"):
    return to_heightfield(generate_road(cls, length=V * T + 20, dx=0.05, seed=seed), cell_y=0.25)


def _same(a, b, names, atol=0.0):
    for ch in names:
        np.testing.assert_allclose(a[ch], b[ch], rtol=0, atol=atol, err_msg=ch)


def test_rollout_equals_python_loop_bit_for_bit(monkeypatch):
    sim = TruckSimulation(P, _road(1), speed=V, duration=T)
    ref = sim.run(engine="python-loop", trace_rate=25.0)
    trace = sim.qpos_trace.copy()
    got = sim.run(engine="rollout", trace_rate=25.0)
    assert ref.meta["engine"] == "python-loop" and got.meta["engine"] == "rollout"
    leaf = [n for n in got.names if n.startswith("leaf_")]
    common = [n for n in got.names if n not in leaf]
    assert len(leaf) == 4 and got.names == ref.names
    _same(got, ref, common)
    np.testing.assert_array_equal(sim.qpos_trace, trace)
    for ch in leaf:  # friction solved from qfrc_constraint: round-off of the static load
        np.testing.assert_allclose(got[ch], ref[ch], rtol=0, atol=1e-9 * ref[ch][0])
    # chunked rollouts continue from the last state and warm start: still bit-identical
    monkeypatch.setattr(rollout_engine, "CHUNK_STEPS", 333)
    _same(sim.run(engine="rollout", leaf_forces=False), ref, common)


def test_auto_engine_picks_rollout_only_when_it_can_deliver():
    sim = TruckSimulation(P, _road(2), speed=V, duration=0.5)
    assert sim.run().meta["engine"] == "rollout"
    assert sim.run(plugin=lambda t, m: None).meta["engine"] == "python-loop"
    live = TruckSimulation(P.with_tire_envelope("point"), _road(2), speed=V, duration=0.5)  # live sampling: point tires
    assert live.run(scheduled_road=False).meta["engine"] == "python-loop"
    with pytest.raises(InputError, match="needs the scheduled road"):
        sim.run(scheduled_road=False)  # the cams' effective road is computed ahead
    with pytest.raises(InputError, match="engine 'rollout' runs passive"):
        sim.run(engine="rollout", plugin=lambda t, m: None)
    with pytest.raises(InputError, match="engine"):
        sim.run(engine="warp")


def test_batch_with_vectorised_plugin_equals_serial_runs():
    """Three roads, skyhook at every corner: one plugin call per period for 12 corners (axle-major)
    gives each truck exactly what its own serial run with its own plugin gives."""
    roads = [_road(s) for s in (1, 2, 3)]
    ref = []
    for r in roads:
        plug, _ = make_truck_plugin(P, "skyhook")
        ref.append(TruckSimulation(P, r, speed=V, duration=T).run(plugin=plug))
    plug, _ = make_truck_plugin(P, "skyhook")
    got = run_batch_setups([TruckSetup(P, r, speed=V, duration=T) for r in roads], plug, nthread=2)
    sens = ["seat_acc_z", "seat_acc_y", "frame_mid_acc_z", "axle_rear_acc_z", "tire_front_L_force",
            "damper_front_L_force", "damper_rear_R_force", "susp_rear_L_vel"]
    for a, b in zip(ref, got, strict=True):
        _same(b, a, sens)
        for c in ("front_L", "rear_R"):
            np.testing.assert_allclose(b[f"leaf_{c}_force"], a[f"leaf_{c}_force"], rtol=0,
                                       atol=1e-9 * a[f"leaf_{c}_force"][0])
    assert "compiled plugin" in got[0].meta["engine"]  # the ECU kernel in the fleet loop
    assert abs(np.std(got[0]["seat_acc_z"]) / np.std(got[1]["seat_acc_z"]) - 1) > 1e-3  # roads differ


def test_batch_of_parameter_variants_and_speeds():
    """Runs of one structure with other values (seat stiffness) and another speed: each its own model."""
    import dataclasses

    stiff = dataclasses.replace(P, seat=dataclasses.replace(P.seat, suspension_k=1.3 * P.seat.suspension_k))
    setups = [TruckSetup(P, _road(4), speed=V, duration=T), TruckSetup(stiff, _road(4), speed=V, duration=T),
              TruckSetup(P, _road(4), speed=0.8 * V, duration=T)]
    got = run_batch_setups(setups, None, nthread=2, leaf_forces=False)
    for s, g in zip(setups, got, strict=True):
        ref = TruckSimulation(s.params, s.heightfield, speed=s.speed, duration=T).run(leaf_forces=False)
        _same(g, ref, ref.names)
    assert abs(np.std(got[1]["seat_acc_z"]) / np.std(got[0]["seat_acc_z"]) - 1) > 1e-3


def test_chunked_rollout_streams_the_same_record():
    from truckride.truck.engines.rollout import run_rollout

    s = TruckSetup(P, _road(6), speed=V, duration=1.0)
    full = run_rollout(s)
    parts = []
    rollout_engine_chunk = rollout_engine.CHUNK_STEPS
    try:
        rollout_engine.CHUNK_STEPS = 250
        assert run_rollout(s, keep=False, on_chunk=lambda k0, r: parts.append((k0, r))) is None
    finally:
        rollout_engine.CHUNK_STEPS = rollout_engine_chunk
    assert [k for k, _ in parts][:3] == [0, 1, 251]
    np.testing.assert_array_equal(np.concatenate([r.sensordata for _, r in parts]), full.sensordata)
    np.testing.assert_allclose(np.concatenate([r.leaf_friction for _, r in parts]), full.leaf_friction,
                               rtol=0, atol=1e-6)


def test_batch_refuses_other_structures():
    a = TruckSetup(P, _road(1), speed=V, duration=T)
    b = TruckSetup(P, _road(1), speed=V, duration=T, driver=False)
    with pytest.raises(InputError, match="another model structure"):
        run_batch_setups([a, b])
    with pytest.raises(InputError, match="at least one run"):
        run_batch_setups([])


def test_chunked_loop_streams_the_same_record():
    """keep=False hands the record over in chunks (memory flat in the drive's length): the rows,
    friction and plugin forces concatenated equal the kept record exactly."""
    from truckride.truck.engines.loop import run_loop

    s = TruckSetup(P, _road(5), speed=V, duration=1.0)
    for make in (lambda: None, lambda: make_truck_plugin(P, "skyhook")[0]):
        full = run_loop(s, plugin=make())
        parts = []
        out = run_loop(s, plugin=make(), keep=False, chunk_periods=333,
                       on_chunk=lambda k0, r, parts=parts: parts.append((k0, r.sensordata.copy(), r.leaf_friction.copy(),
                                                            r.damper.copy())))
        assert out is None and [p[0] for p in parts][:3] == [0, 1, 334]
        for i, ref in ((1, full.sensordata), (2, full.leaf_friction), (3, full.damper)):
            np.testing.assert_array_equal(np.concatenate([p[i] for p in parts]), ref)


def test_plugins_get_the_true_body_velocity():
    """meas.body_vel_z is the world-frame vertical velocity of the frame above each axle: its time
    derivative (central differences at 1 kHz) is the frame accelerometer's dynamic z reading up to
    the accelerometer's own axes, which tilt with the local frame slope (pitch + bending) and so
    mix in the fore-aft acceleration — measured 4.5 % front, 6.6 % rear r.m.s., tested at 10 %; and
    a skyhook fed the true velocity wants a force (issue 9: the truck plugin used to pass none,
    so such a skyhook wanted 0 N)."""
    from truckride.control import ECU, SensorModel, TruckPlugin, get_controller
    from truckride.damper import IdealVariableDamper

    rec = {"v": [], "a": []}

    def probe(t, meas):
        rec["v"].append(meas.body_vel_z.copy())
        rec["a"].append(meas.body_acc_z.copy())

    # on the welded-payload set, where 4.5 / 6.6 % were measured: with the cargo body on mounts the
    # frame over the rear axle carries the stiff shear plates and much of its acceleration variance
    # lies above 100 Hz, where 1 kHz central differences lose it (measured 23 % rear with 50 MN/m plates)
    TruckSimulation(WELDED, _road(7), speed=V, duration=1.0).run(plugin=probe)
    v, a = np.array(rec["v"]), np.array(rec["a"])
    dv = (v[2:] - v[:-2]) / 2e-3
    err = np.sqrt(np.mean((dv - a[1:-1]) ** 2, axis=0)) / np.sqrt(np.mean(a[1:-1] ** 2, axis=0))
    assert np.all(err < 0.10), err
    plug = TruckPlugin(ECU(get_controller("skyhook", c_sky=3e4), IdealVariableDamper(2e3, 3e4),
                           sensors=SensorModel(velocity="true")))
    TruckSimulation(P, _road(7), speed=V, duration=0.5).run(plugin=plug)
    assert np.max(np.abs(np.array(plug.log["f_wanted"]))) > 100.0
