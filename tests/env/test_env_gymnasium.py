"""Gymnasium adapter: check_env, registration, bad actions."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from truckride import env  # noqa: E402  (registers truckride/TruckRide-v0; a fresh interpreter: test_env_hardening.py)


def test_check_env_passes():
    from gymnasium.utils.env_checker import check_env

    e = env.GymnasiumEnv(task_kwargs={"duration": 0.1, "action_repeat": 5})
    check_env(e, skip_render_check=True)


def test_default_constructor_and_registration():
    assert env.GYM_ID in gymnasium.registry
    e = gymnasium.make(env.GYM_ID, task_kwargs={"duration": 0.02})
    obs, info = e.reset(seed=3)
    assert obs.shape == e.observation_space.shape and info["speed_kmh"] == pytest.approx(3.6 * info["speed_m_s"])
    obs2, info2 = e.reset(seed=3)
    np.testing.assert_array_equal(obs, obs2)
    assert info == info2
    done = False
    while not done:
        obs, r, term, trunc, _ = e.step(e.action_space.sample())
        done = term or trunc
    assert trunc and not term
    assert env.GymnasiumEnv().observation_space.shape == (24,)


def test_bad_action_message():
    e = env.GymnasiumEnv(task_kwargs={"duration": 0.02})
    e.reset(seed=0)
    with pytest.raises(ValueError, match=r"action must have shape \(4,\)"):
        e.step(np.zeros(5))
