"""Energy balance of a run (truckride.truck.energy): road input = dissipated + stored change.

Every engine and every tire model closes within the 2 % of issue 20 (measured: 0.01-0.1 %,
the residual being the symplectic Euler's bounded shadow energy); an energy source the model does
not declare (a negative damping written into the model at run time) opens it.
"""

import numpy as np
import pytest

from truckride.params import load_params
from truckride.terrain import generate_road
from truckride.truck.energy import TOLERANCE, EnergyAudit, energy_of_record
from truckride.truck.simulate import TruckSimulation

V = 60 / 3.6
DUR = 3.0


@pytest.fixture(scope="module")
def road():
    return generate_road("C", length=V * DUR + 40, dx=0.05, seed=1)


@pytest.fixture(scope="module")
def realistic():
    return load_params("realistic")


def _check(e, tol=TOLERANCE):
    assert e is not None
    assert e["road_input_J"] > 0
    assert abs(e["balance_error"]) < tol, e
    assert e["negative_dissipation"] == [], e
    for k in ("joint_damping", "tendon_damping", "tires"):
        assert e["dissipated_by_J"][k] > 0


@pytest.mark.parametrize("engine", ["compiled", "python-loop"])
def test_balance_closes_on_the_stepped_engines(road, realistic, engine):
    sim = TruckSimulation(realistic, road, speed=V, duration=DUR)
    e = sim.run(engine=engine).meta["energy"]
    _check(e)
    assert abs(e["balance_error"]) < 2e-3  # measured 1e-4: the per-step rule is the integrator's own


def test_balance_closes_on_the_rollout_engine_with_three_steps_a_period(road):
    """The thesis set: rollout, 1/3 ms steps in 1 ms periods (the trapezoid rule over the periods)."""
    sim = TruckSimulation(load_params("thesis"), road, speed=V, duration=DUR)
    sig = sim.run(engine="rollout")
    assert sim.nsub == 3 and sig.meta["engine"] == "rollout"
    e = sig.meta["energy"]
    assert abs(e["balance_error"]) < TOLERANCE, e  # measured -0.08 %
    assert e["negative_dissipation"] == []


def test_balance_closes_on_the_batch_engine(road, realistic):
    from truckride.truck.engines.batch import run_batch

    road2 = generate_road("C", length=V * DUR + 40, dx=0.05, seed=2)
    sigs = run_batch(realistic, [road, road2], speed=V, duration=DUR, nthread=1)
    for s in sigs:
        _check(s.meta["energy"])


@pytest.mark.parametrize("model", ["point", "patch", "cam", "radial"])
def test_balance_closes_for_every_tire_model(road, realistic, model):
    kw = {"tire_patch": 0.25} if model == "patch" else {"tire_model": model}
    sim = TruckSimulation(realistic, road, speed=V, duration=DUR, **kw)
    _check(sim.run(engine="compiled").meta["energy"])


def test_balance_closes_with_the_ecu(road, realistic):
    from truckride.truck.semi_active import make_truck_plugin

    sim = TruckSimulation(realistic, road, speed=V, duration=DUR)
    sig = sim.run(plugin=make_truck_plugin(realistic, "skyhook", log=False)[0])
    e = sig.meta["energy"]
    assert abs(e["balance_error"]) < TOLERANCE, e  # measured 5e-5


def test_a_dissipative_plugin_dissipates_and_a_pushing_one_is_named(road, realistic):
    """Each corner's damper is one element: the leaf tendon's passive c_s with the damper actuator.
    F = −c v on the actuators dissipates; F = +c v with c < c_s still leaves a dissipative damper
    (its delivered force is −(c_s − c) v: no source); beyond c_s the damper pushes and is named."""
    sim = TruckSimulation(realistic, road, speed=V, duration=1.0)
    dampers = [f"damper_{c}" for c in sim.corners]
    for c, source in ((2000.0, False), (-2000.0, False), (-1.2 * sim.adr.leaf_c, True)):
        e = sim.run(plugin=lambda t, meas, c=c: -c * meas.deflection_rate, engine="python-loop").meta["energy"]
        assert abs(e["balance_error"]) < (3e-3 if source else 1e-3)  # measured 1.2e-3 with the pushing one
        assert "dampers" not in e["dissipated_by_J"] and "tendon_damping" in e["dissipated_by_J"]
        for k in dampers:
            assert (e["dissipated_by_J"][k] < 0) == source, (k, e["dissipated_by_J"][k])
        assert set(e["negative_dissipation"]) == (set(dampers) if source else set())


def test_a_semi_active_ecu_is_no_energy_source(road, realistic):
    """Skyhook ECU (semi-active clip): the plugin writes the correction F − c_s v, so the damper
    actuator alone may add energy, but each corner's damper (actuator + leaf tendon) dissipates;
    the Fancher friction is reported per leaf and dissipates too."""
    from truckride.truck.semi_active import make_truck_plugin

    sim = TruckSimulation(realistic, road, speed=V, duration=DUR)
    e = sim.run(plugin=make_truck_plugin(realistic, "skyhook", log=False)[0], engine="compiled").meta["energy"]
    assert e["negative_dissipation"] == [], e["dissipated_by_J"]
    for c in sim.corners:
        assert e["dissipated_by_J"][f"damper_{c}"] > 0
        if sim.leaves is not None:
            assert e["dissipated_by_J"][f"leaf_{c}_friction"] > 0


def test_an_undeclared_energy_source_opens_the_balance(road, realistic):
    """A negative damping written into the model after the build (not the declared physics):
    it pumps energy in and the residual says so."""
    sim = TruckSimulation(realistic, road, speed=V, duration=DUR)
    sim.model.tendon_damping[sim.adr.leaf_ids[0]] = -3000.0  # declared +12 kN s/m
    e = sim.run(engine="compiled").meta["energy"]
    assert abs(e["balance_error"]) > TOLERANCE, e
    assert not e["closes"]


def test_chunks_add_up_to_the_whole_run(road, realistic):
    from truckride.truck.engines.compiled import run_compiled
    from truckride.truck.record import RunRecord

    sim = TruckSimulation(realistic, road, speed=V, duration=1.0)
    rec = run_compiled(sim)
    whole = energy_of_record(sim, rec)
    audit = EnergyAudit(sim)
    cut = [0, 1, 317, 640, rec.sensordata.shape[0]]
    for k0, k1 in zip(cut[:-1], cut[1:], strict=True):
        last = rec.final_state if k1 == cut[-1] else None
        audit.add(k0, RunRecord(rec.sensordata[k0:k1], None, rec.damper[k0:k1], rec.road[k0:k1], rec.hub_x[k0:k1],
                                rec.engine, rec.qfrc_constraint[k0:k1], last))
    part = audit.result()
    for k in ("road_input_J", "dissipated_J", "stored_change_J", "residual_J"):
        assert part[k] == pytest.approx(whole[k], rel=1e-9, abs=1e-9)


def test_a_truck_without_the_sensors_has_no_block(road, realistic):
    from truckride.truck.options import BuildOptions

    sim = TruckSimulation(realistic, road, speed=V, duration=0.2, options=BuildOptions(energy=False))
    assert sim.run(engine="compiled").meta["energy"] is None
    assert np.isfinite(sim.run(engine="compiled")["seat_acc_z"]).all()
