"""The dm_control environment: dm_env contract, determinism, passive equivalence, bad input."""

import unittest

import dm_env
import numpy as np
import pytest
from dm_env import test_utils

from truckride import env
from truckride.errors import InputError

SHORT = {"duration": 0.3}  # 300 control periods: keeps every test episode short


class TestDmEnvMixin(test_utils.EnvironmentTestMixin, unittest.TestCase):
    """dm_env's own contract checks (reset/step types, specs, episode ends)."""

    def make_object_under_test(self):
        return env.load("ride", task_kwargs={"random": 0, **SHORT, "action_repeat": 10})


def _run(e, actions=None, n=None):
    ts = e.reset()
    obs, rew = [ts.observation], []
    k = 0
    while not ts.last() and (n is None or k < n):
        a = e.task.passive_action if actions is None else actions(k)
        ts = e.step(a)
        obs.append(ts.observation)
        rew.append(ts.reward)
        k += 1
    return obs, np.array(rew)


def test_same_seed_same_episode_bit_identical():
    kw = {"random": 7, **SHORT, "sensor_noise": {"body_acc": 0.05, "v_rel": 0.001}}
    rng = np.random.default_rng(3)
    acts = rng.uniform(0, 1, (300, 4))
    o1, r1 = _run(env.load("ride", task_kwargs=kw), lambda k: acts[k])
    o2, r2 = _run(env.load("ride", task_kwargs=kw), lambda k: acts[k])
    np.testing.assert_array_equal(r1, r2)
    for a, b in zip(o1, o2, strict=True):
        for key in a:
            np.testing.assert_array_equal(a[key], b[key])
    e3 = env.load("ride", task_kwargs={**kw, "random": 8})
    e3.reset()
    e1 = env.load("ride", task_kwargs=kw)
    e1.reset()
    assert e3.task.scenario != e1.task.scenario  # another seed, another road


def test_passive_constant_action_reproduces_passive_run_exactly():
    """u = passive_action writes ±0 to the damper actuators: the built-in passive truck, bit for bit."""
    from truckride.truck.engines.loop import run_loop
    from truckride.truck.simulate import TruckSimulation

    e = env.load("ride", task_kwargs={"random": 2, "road_class": "D", "speed": 70 / 3.6, "road_seed": 5, **SHORT})
    ts = e.reset()
    rows = [e.physics.data.sensordata.copy()]
    while not ts.last():
        ts = e.step(e.task.passive_action)
        rows.append(e.physics.data.sensordata.copy())
    rows = np.array(rows)
    task = e.task
    from truckride.env.ride import build_road

    hf = build_road(task.params, "D", 70 / 3.6, SHORT["duration"], 5)
    sim = TruckSimulation(task.params, hf, speed=70 / 3.6, duration=SHORT["duration"])  # CLI-default set-up
    rec = run_loop(sim)
    assert rows.shape == rec.sensordata.shape
    np.testing.assert_array_equal(rows, rec.sensordata)
    assert np.ptp(rows[:, sim.adr.acc_adr[0] + 2]) > 0.1  # the road really excites the truck


def test_reward_is_streamed_iso_weighting():
    """Mean reward = −(a_wx² + a_wy² + a_wz²) of the IIR-weighted seat signals (ISO 2631-1)."""
    from truckride.comfort import weight

    e = env.load("ride", task_kwargs={"random": 4, **SHORT, "action_repeat": 3})
    ts = e.reset()
    seat, rew, n = [], [], []
    while not ts.last():
        ts = e.step(np.full(4, 0.7))
        seat.append(e.physics.block_seat.copy())
        rew.append(ts.reward)
        n.append(len(seat[-1]))
    a = np.vstack(seat)
    aw = [weight(a[:, i], 1000.0, w, method="iir") for i, w in enumerate(("Wd", "Wd", "Wk"))]
    expect = -(aw[0] ** 2 + aw[1] ** 2 + aw[2] ** 2).mean()
    got = np.dot(rew, n) / sum(n)
    np.testing.assert_allclose(got, expect, rtol=1e-12)  # the same filter, summed in another order


def test_physics_named_indexing():
    e = env.load("ride", task_kwargs={"random": 0, **SHORT})
    e.reset()
    p = e.physics
    assert p.named.data.sensordata["seat_imu_acc"].shape == (3,)
    assert p.named.data.ctrl["damper_front_L"] == 0.0
    assert p.named.data.qvel["truck_x"] == pytest.approx(e.task.scenario["speed"])
    assert p.timestep() == pytest.approx(1e-3)


def test_full_state_option_and_repeat_length():
    e = env.load("ride", task_kwargs={"random": 0, "duration": 0.05, "action_repeat": 7, "observe_state": True})
    ts = e.reset()
    assert ts.observation["qpos"].shape == (e.physics.model.nq,)
    steps = 0
    while not ts.last():
        ts = e.step(np.zeros(4))
        steps += 1
    assert steps == 8 and ts.discount == 1.0  # 50 periods in 7-period steps: the last one shorter
    assert e.physics.k == 50


@pytest.mark.parametrize("damper", ["spencer"])
def test_mr_damper_runs(damper):
    e = env.load("ride", task_kwargs={"random": 0, "duration": 0.05, "damper": damper})
    ts = e.reset()
    while not ts.last():
        ts = e.step(np.ones(4))
    assert np.isfinite(ts.reward)


def test_bad_input_one_line_value_errors():
    with pytest.raises(ValueError, match=r"unknown task 'walk'; choose one of: ride"):
        env.load("walk")
    with pytest.raises(ValueError, match=r"unknown argument\(s\) 'speeed' of task 'ride'; allowed: random, params"):
        env.load("ride", task_kwargs={"speeed": 3})
    with pytest.raises(ValueError, match=r"unknown environment argument\(s\) 'time_limit'"):
        env.load("ride", environment_kwargs={"time_limit": 3})
    e = env.load("ride", task_kwargs={"random": 0, **SHORT})
    e.reset()
    # what the user catches is ValueError; truckride raises its InputError, a ValueError
    with pytest.raises(ValueError, match=r"action must have shape \(4,\) .*got shape \(3,\)") as err:
        e.step(np.zeros(3))
    assert isinstance(err.value, InputError)
    with pytest.raises(ValueError, match=r"action must lie in \[0, 1\]"):
        e.step(np.array([0, 0, 1.5, 0]))
    with pytest.raises(ValueError, match=r"action must lie in \[0, 1\]"):
        e.step(np.array([0, np.nan, 0, 0]))
    assert e.step(np.zeros(4)).step_type == dm_env.StepType.MID
