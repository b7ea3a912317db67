"""Simulation runner: plugin hook, instability detection, signals."""

import numpy as np
import pytest

from truckride.errors import InputError, UnstableSimulationError
from truckride.params import load_params
from truckride.terrain import generate_road
from truckride.truck.options import BuildOptions
from truckride.truck.simulate import TruckSimulation

P = load_params("realistic")
ROAD = generate_road("C", length=100, dx=0.05, seed=11)


class ExtraDamper:
    """A passive damper plugin: F = -c * deflection rate on every corner."""

    def __init__(self, c):
        self.c = c
        self.calls = 0
        self.info = None

    def reset(self, info):
        self.info = info

    def step(self, t, meas):
        self.calls += 1
        return -self.c * meas.deflection_rate


def test_plugin_damper_equals_built_in_damping():
    """A plugin adding c = 8 kN s/m per corner (explicit, held 1 ms) gives the response of the model
    whose leaf dampers are 8 kN s/m stronger (implicit in MuJoCo): RMS within 3 %."""
    c = 8000.0
    sim = TruckSimulation(P, ROAD, speed=60 / 3.6, duration=3.0)
    plug = ExtraDamper(c)
    s_plug = sim.run(plugin=plug)
    assert plug.calls == 3000 and plug.info.corners == sim.corners and plug.info.control_period == 1e-3
    # recorded with the measurement it was computed from (row 0: before the first call)
    np.testing.assert_allclose(s_plug["damper_front_L_force"][1:], -c * s_plug["susp_front_L_vel"][1:], rtol=1e-12)
    ref = TruckSimulation(P, ROAD, speed=60 / 3.6, duration=3.0)
    ref.model.tendon_damping[ref.adr.leaf_ids] += c
    ref.adr.leaf_c = ref.model.tendon_damping[ref.adr.leaf_ids].copy()
    s_ref = ref.run()
    for ch in ("seat_acc_z", "frame_mid_acc_z", "axle_rear_acc_z", "susp_rear_L_defl"):
        a, b = s_plug.after(0.5)[ch], s_ref.after(0.5)[ch]
        assert np.std(a) == pytest.approx(np.std(b), rel=0.03), ch
    # and the added damping mattered (the test can fail): undamped plugin-free run differs
    s0 = TruckSimulation(P, ROAD, speed=60 / 3.6, duration=3.0).run()
    assert abs(np.std(s0.after(0.5)["axle_rear_acc_z"]) / np.std(s_ref.after(0.5)["axle_rear_acc_z"]) - 1) > 0.05


def test_unstable_explicit_step_is_refused_before_running():
    """An explicit step beyond the linear stability limit (1.375 ms here) is refused at set-up."""
    with pytest.raises(InputError, match="time step 0.004 s is unstable"):
        TruckSimulation(P, ROAD, speed=60 / 3.6, duration=2.0, options=BuildOptions(timestep=4e-3),
                        control_period=4e-3)


def test_instability_during_the_run_is_detected_by_every_engine():
    """A model made unstable after set-up (frame hinges 50x stiffer: ω_max x 7, beyond 2/h) blows up
    in the run and is reported, not returned as numbers — by every engine of the registry, passive
    and with a compiled plugin, one truck and a fleet (the compiled kernel's test is the same for
    both: a single truck is a fleet of one)."""
    from truckride.truck.engines.batch import run_batch_setups
    from truckride.truck.engines.registry import ENGINES
    from truckride.truck.semi_active import make_truck_plugin

    open_loop = P.open_loop()
    for name, eng in ENGINES.items():
        for plugin in (None, make_truck_plugin(P, "skyhook")[0]):
            params = P if eng.refusal(TruckSimulation(P, ROAD, speed=60 / 3.6, duration=0.2), plugin) is None \
                else open_loop
            sim = TruckSimulation(params, ROAD, speed=60 / 3.6, duration=2.0)
            if eng.refusal(sim, plugin) is not None:
                continue  # (rollout takes no plugin)
            sim.model.jnt_stiffness[:] *= 50.0
            with pytest.raises(UnstableSimulationError, match="unstable|blew up"):
                sim.run(plugin=plugin, engine=name)
    setups = [TruckSimulation(P, ROAD, speed=60 / 3.6, duration=1.0) for _ in range(2)]
    setups[1].model.jnt_stiffness[:] *= 50.0
    for plugin in (None, make_truck_plugin(P, "skyhook")[0]):
        with pytest.raises(UnstableSimulationError, match="run 1 of the batch went unstable"):
            run_batch_setups(setups, plugin)


def test_plugin_that_pumps_energy_is_stopped():
    sim = TruckSimulation(P, ROAD, speed=60 / 3.6, duration=3.0)
    with pytest.raises(UnstableSimulationError):
        sim.run(plugin=lambda t, m: 5e6 * m.deflection_rate)  # negative damping, huge


def test_output_rate_and_units():
    sim = TruckSimulation(P, ROAD, speed=60 / 3.6, duration=1.0)
    s = sim.run(output_rate=250.0)
    assert s.fs == pytest.approx(250.0)
    assert s.units["seat_acc_z"] == "m/s^2" and s.units["tire_rear_L_force"] == "N"
    assert s.units["susp_front_L_defl"] == "m" and s.meta["speed_kmh"] == pytest.approx(60.0)


def test_scheduled_road_equals_live_sampling():
    """The default precomputed tire controls (road at the static hub x + V t) against sampling the road
    under the actual hubs every period: the hubs' fore-aft motion (pitch, bending: ~1 cm on this road)
    the road point by ~1 cm, so the RMS responses of seat and frame agree to 0.5 % (measured 0.01-0.05 %);
    the axle, which sees the short waves that a 1 cm shift changes, to 1 % (measured 0.7 %: a point-contact
    detail well inside a real tire's 0.2-0.3 m contact patch); the mid-frame, since the cargo body went on
    its subframe mounts, to 2 % (measured 0.87-1.05 %: the light span between the 20 and 150 MN/m mounts
    takes the axles' short waves); and the channels do differ sample by sample (the two paths are really
    different code)."""
    sim = TruckSimulation(P.with_tire_envelope("point"), ROAD, speed=60 / 3.6, duration=2.0)  # live: point tires
    a, b = sim.run(), sim.run(scheduled_road=False)
    for ch, tol in (("seat_acc_z", 5e-3), ("frame_mid_acc_z", 2e-2), ("axle_rear_acc_z", 1e-2),
                    ("tire_front_L_force", 1e-2)):
        x, y = a.after(0.3)[ch], b.after(0.3)[ch]
        assert np.std(x) == pytest.approx(np.std(y), rel=tol), ch
    assert np.max(np.abs(a["hub_front_L_x"] - b["hub_front_L_x"])) > 1e-4
    np.testing.assert_allclose(a["hub_front_L_x"] - a["hub_front_L_x"][0], a.t * 60 / 3.6, atol=1e-9)
