"""The compiled engine against the Python loop (truckride.truck.engines.compiled).

Reference: :func:`truckride.truck.engines.loop.run_loop` with the plugin's Python ECUs
(``compiled=False``).  The compiled loop calls the same ``mj_step`` on the same ``mjData`` with the
same controls, and its ECU kernel does the Python ECU's operations in the same order, so every
sensor agrees bit for bit for the memoryless laws (tolerance 0); the H∞ law sums its state
products in another order (1e-11 relative, the kernel test in tests/control holds it to 1e-9), which
the truck's stick-slip friction (leaves, seat) carries in closed loop to ~3e-9 of the force range
over 1.5 s (measured): asserted at 1e-7.
The leaf friction is solved from ``qfrc_constraint`` as in the rollout engine: 1e-9 of the static
leaf load.
"""

import numpy as np
import pytest

from truckride.control import SensorModel
from truckride.errors import InputError
from truckride.params import load_params
from truckride.terrain import generate_road, to_heightfield
from truckride.truck.engines.compiled import run_compiled
from truckride.truck.engines.loop import run_loop
from truckride.truck.semi_active import make_truck_plugin
from truckride.truck.setup import TruckSetup
from truckride.truck.simulate import TruckSimulation

P = load_params("realistic")
V, T = 60 / 3.6, 1.5


def _road(seed, cls="C"):
    return to_heightfield(generate_road(cls, length=V * T + 20, dx=0.05, seed=seed), cell_y=0.25)


def _noisy():
    return SensorModel(noise={"body_acc": 0.1, "v_rel": 0.01}, latency=2.5e-3, seed=5)


@pytest.mark.parametrize("law,sensors,rtol", [("skyhook", None, 0.0), ("hy-sh-gh-b", _noisy, 0.0),
                                             ("lqr", _noisy, 0.0), ("skyhook-kashem", None, 0.0),
                                             ("pid-hinf", _noisy, 1e-7)])
def test_compiled_equals_python_loop(law, sensors, rtol):
    s = TruckSetup(P, _road(1), speed=V, duration=T)
    ref_plug, _ = make_truck_plugin(P, law, sensors=sensors, compiled=False)
    ref = run_loop(s, plugin=ref_plug)
    plug, _ = make_truck_plugin(P, law, sensors=sensors)
    got = run_compiled(s, plugin=plug)
    assert got.engine == "compiled"
    span = np.ptp(ref.sensordata, axis=0) + 1e-300
    assert np.max(np.abs(got.sensordata - ref.sensordata) / span) <= rtol
    assert np.max(np.abs(got.damper - ref.damper)) <= rtol * np.abs(ref.damper).max()
    np.testing.assert_allclose(got.leaf_friction, ref.leaf_friction, rtol=0,
                               atol=1e-9 * np.abs(s.static_sensordata[s.adr.tire_adr]).max())
    a, b = ref_plug.summary(), plug.summary()
    for c in a:
        for k in a[c]:
            assert b[c][k] == pytest.approx(a[c][k], rel=max(rtol, 1e-12), abs=1e-12), (c, k)


def test_passive_compiled_equals_loop_and_trace():
    s = TruckSetup(P, _road(2), speed=V, duration=1.0)
    ref = run_loop(s, trace_rate=25.0)
    tr = s.qpos_trace.copy()
    got = run_compiled(s, trace_rate=25.0)
    np.testing.assert_array_equal(got.sensordata, ref.sensordata)
    np.testing.assert_array_equal(s.qpos_trace, tr)


def test_chunked_compiled_streams_the_same_record():
    s = TruckSetup(P, _road(5), speed=V, duration=1.0)
    mk = lambda: make_truck_plugin(P, "hy-sh-b", sensors=_noisy)[0]  # noqa: E731
    full = run_compiled(s, plugin=mk())
    parts = []
    out = run_compiled(s, plugin=mk(), keep=False, chunk_periods=333,
                       on_chunk=lambda k0, r: parts.append((k0, r.sensordata.copy(), r.damper.copy())))
    assert out is None and [p[0] for p in parts][:3] == [0, 1, 334]
    np.testing.assert_array_equal(np.concatenate([p[1] for p in parts]), full.sensordata)
    np.testing.assert_array_equal(np.concatenate([p[2] for p in parts]), full.damper)


def test_auto_engine_picks_compiled_where_the_ecu_has_a_compiled_form():
    sim = TruckSimulation(P, _road(3), speed=V, duration=0.5)
    assert sim.run(plugin=make_truck_plugin(P, "skyhook")[0]).meta["engine"] == "compiled"
    # an MR model keeps its Python state: the loop, said so in the meta
    assert sim.run(plugin=make_truck_plugin(P, "skyhook", damper="spencer")[0]).meta["engine"] == "python-loop"
    assert sim.run(plugin=lambda t, m: None).meta["engine"] == "python-loop"
    # a plugin built to run its Python ECUs (the reference) is not compiled behind its back
    assert sim.run(plugin=make_truck_plugin(P, "skyhook", compiled=False)[0]).meta["engine"] == "python-loop"
    with pytest.raises(InputError, match="engine 'compiled' cannot run this plugin: damper"):
        sim.run(plugin=make_truck_plugin(P, "skyhook", damper="boucwen")[0], engine="compiled")
    with pytest.raises(InputError, match="scheduled road"):
        sim.run(plugin=make_truck_plugin(P, "skyhook")[0], engine="compiled", scheduled_road=False)


def test_compiled_fleet_equals_the_batch_step_loop_on_any_thread_count():
    """The batch engine's compiled fleet loop (trucks split over threads, the ECU kernel per corner)
    against its Batch.step loop with the Python ECUs: bit for bit, noise and latency included."""
    from truckride.truck.engines.batch import run_batch_setups

    roads = [_road(s) for s in (1, 2, 3)]
    pv = P.open_loop()  # the Batch.step loop steps neither lateral tires nor Fancher leaves
    mk = lambda **kw: make_truck_plugin(pv, "hy-sh-b", sensors=_noisy, **kw)[0]  # noqa: E731
    ref = run_batch_setups([TruckSetup(pv, r, speed=V, duration=1.0) for r in roads], mk(compiled=False),
                           compiled=False, nthread=1)
    assert "vectorised plugin" in ref[0].meta["engine"]
    with pytest.raises(InputError, match="compiled plugin only"):
        run_batch_setups([TruckSetup(P, roads[0], speed=V, duration=1.0)], make_truck_plugin(
            P, "skyhook", compiled=False)[0], compiled=False)
    for nth in (1, 2):
        plug = mk()
        got = run_batch_setups([TruckSetup(pv, r, speed=V, duration=1.0) for r in roads], plug, nthread=nth)
        assert "compiled plugin" in got[0].meta["engine"]
        for a, b in zip(ref, got, strict=True):
            for ch in a.names:
                np.testing.assert_array_equal(b[ch], a[ch], err_msg=ch)
        assert len(plug.log["t"]) == 1000  # the fleet's log, one row per control instant
