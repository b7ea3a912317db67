"""Gymnasium adapter of the truckride dm_control environments (optional extra ``gymnasium``).

:class:`GymnasiumEnv` wraps :func:`truckride.env.load`: the observation is the task's ordered
dict flattened in its order (a ``Box`` of float64, keys and slices in :attr:`GymnasiumEnv.obs_layout`),
the action a ``Box(0, 1, (n_corners,))``.  ``reset(seed=s)`` reseeds the task's episode draws
(road class, speed, road seed, sensor seed).  An episode's end is a time limit (the road is
driven): ``truncated=True``, ``terminated=False``.  Registered as ``truckride/TruckRide-v0``:
``gymnasium.make("truckride.env:truckride/TruckRide-v0")`` in a fresh interpreter (gymnasium >= 1.0
reads no plugin entry points; its ``module:id`` form imports the module), or
``gymnasium.make("truckride/TruckRide-v0")`` once ``truckride.env`` is imported.

``reset`` returns ``info`` with the episode's scenario, units in the key names:
``road_class``, ``speed_m_s``, ``speed_kmh``, ``road_seed``, ``sensor_seed``.
"""

from __future__ import annotations

import gymnasium
import numpy as np
from gymnasium import spaces

__all__ = ["GymnasiumEnv"]


class GymnasiumEnv(gymnasium.Env):
    """A ``gymnasium.Env`` on a truckride task; with no arguments, the default ``ride`` task.

    Parameters
    ----------
    task : str
        A :data:`truckride.env.TASKS` name.
    task_kwargs : dict, optional
        As :func:`truckride.env.load` (``random`` seeds the first episodes).
    """

    metadata = {"render_modes": []}

    def __init__(self, task: str = "ride", task_kwargs: dict | None = None):
        from truckride.env.suite import check_kwargs, load

        self._kw = check_kwargs("task_kwargs", task_kwargs)
        self.env = load(task, task_kwargs=self._kw)
        spec = self.env.observation_spec()
        self.obs_layout = {}
        i = 0
        for k, s in spec.items():
            n = int(np.prod(s.shape))
            self.obs_layout[k] = slice(i, i + n)
            i += n
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(i,), dtype=np.float64)
        a = self.env.action_spec()
        self.action_space = spaces.Box(a.minimum.astype(np.float64), a.maximum.astype(np.float64), dtype=np.float64)

    @property
    def task(self):
        """The dm_control task (scenario, passive_action, ...)."""
        return self.env.task

    def _flat(self, obs) -> np.ndarray:
        return np.concatenate([np.asarray(v, dtype=np.float64).ravel() for v in obs.values()])

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self.env.task._random = np.random.RandomState(int(seed) % 2**32)
        ts = self.env.reset()
        sc = self.env.task.scenario
        return self._flat(ts.observation), {"road_class": sc["road_class"], "speed_m_s": float(sc["speed"]),
                                            "speed_kmh": float(sc["speed"]) * 3.6, "road_seed": sc["road_seed"],
                                            "sensor_seed": sc["sensor_seed"]}

    def step(self, action):
        ts = self.env.step(np.asarray(action, dtype=np.float64))
        truncated = bool(ts.last())
        return self._flat(ts.observation), float(ts.reward), False, truncated, {}

    def close(self):
        pass
