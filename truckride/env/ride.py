"""Task ``ride``: drive the truck over a freshly sampled ISO 8608 road, command the dampers, ride softly.

Episode
    A road class, a speed and a road seed are drawn from :attr:`Ride.random` (a
    ``numpy.random.RandomState``, seeded by ``task_kwargs={"random": seed}`` as in the dm_control
    suite): class uniformly from ``road_classes`` (default B, C, D), speed uniformly in
    ``speed_range`` (default 40–90 km/h, given in m/s), seed uniformly in 0 … 2³¹ − 1; any of them
    can be fixed (``road_class=``, ``speed=``, ``road_seed=``) for evaluation.  The road is built
    as the CLI builds it (``generate_road(class, length=hfield_length(V, T, vehicle_length=params.
    length, margin=4 m), dx=0.05 m, seed)``, ``to_heightfield(cell_y=0.25 m)``), the truck starts
    at static equilibrium and the episode ends when ``duration`` [s] of road is driven
    (``discount`` 1: a time limit, not a failure).

Action
    The normalised command per corner in [0, 1] (corner order of the truck, ``front_L, front_R,
    rear_L, rear_R``), mapped onto the damper's envelope
    (:class:`truckride.truck.semi_active.CornerDampers`), so the semi-active constraint holds by
    construction; held for ``action_repeat`` control periods.
    :attr:`Ride.passive_action` is the command equal to the built-in passive damper.

Observation
    An ordered dict of the ECU sensor model's outputs (:class:`truckride.control.SensorModel`:
    white noise, latency, the leaky-integrated body velocity — not privileged state) per corner,
    SI units, extension positive: ``body_acc``, ``wheel_acc`` [m/s²], ``defl`` [m], ``v_rel``,
    ``body_vel``, ``wheel_vel`` [m/s]; with ``observe_state=True`` also ``qpos``, ``qvel`` (the
    full MuJoCo state, for research).

Reward
    Per agent step, the mean over its control periods of

    ``r = −Σ_a (k_a a_w,a)² − w_tire · mean_c ((F_c − F_c,0)/F_c,0)² − w_travel · mean_c (δ_c/δ_ref)²``

    with ``a_w,a`` the seat acceleration frequency-weighted by ISO 2631-1 (Wd for x and y, Wk for
    z) as a streaming filter (:func:`truckride.comfort.weighting_sos`, state carried from step to
    step: the episode's weighted signal is the same as weighting the whole record by
    ``method="iir"``), ``k_a`` = ``axis_weights`` (default 1, 1, 1: the ISO 2631-1 comfort
    factors at the seat surface, so the mean reward of an episode is −a_v², a_v the vibration
    total value), ``F_c`` the tire load [N] and ``δ_c`` the leaf compression from static [m].

Agent rate
    The 1 kHz ECU rate by default; ``action_repeat = n`` holds each action for n control periods
    (the damper force still follows the suspension velocity every period).
"""

from __future__ import annotations

import collections
import math

import numpy as np
from dm_control.suite import base
from dm_env import specs

from truckride._validate import in_range, non_negative, positive
from truckride.comfort.streaming import StreamingSos
from truckride.env.physics import SENSOR_OBSERVATIONS
from truckride.errors import InputError
from truckride.truck.semi_active import CornerDampers

__all__ = ["Ride", "RIDE_DEFAULTS", "build_road", "check_random", "check_episode_size",
           "MAX_SPEED", "MAX_EPISODE_BYTES"]

#: Task arguments of ``ride`` and their defaults (SI: speeds in m/s, times in s, lengths in m).
RIDE_DEFAULTS = {
    "params": "realistic",
    "road_classes": ("B", "C", "D"),
    "speed_range": (40 / 3.6, 90 / 3.6),
    "road_class": None,
    "speed": None,
    "road_seed": None,
    "duration": 10.0,
    "action_repeat": 1,
    "damper": "ideal",
    "envelope": None,
    "sensor_noise": None,
    "sensor_latency": 0.0,
    "sensor_seed": None,
    "observe_state": False,
    "axis_weights": (1.0, 1.0, 1.0),
    "tire_weight": 0.0,
    "travel_weight": 0.0,
    "travel_ref": 0.05,
}

#: the fastest speed accepted [m/s] (400 km/h, as ``truckride drive --speed``)
MAX_SPEED = 400 / 3.6
#: the most memory one episode's road and schedules may take [bytes] (``duration`` x speed sets it)
MAX_EPISODE_BYTES = 2 * 2**30
# bytes per metre of road (heightfield 15 rows of float64 at 0.05 m, the model's float32 copy, the
# profile) and per control period (tire controls, road heights, hub positions, a few channels)
_BYTES_PER_M = 20 * (15 * 8 + 15 * 4 + 32)
_BYTES_PER_PERIOD = 400


def check_random(random) -> None:
    """``random`` as the dm_control suite takes it: None, a seed 0 … 2³² − 1 or a RandomState."""
    if random is None or isinstance(random, np.random.RandomState):
        return
    if isinstance(random, bool) or not isinstance(random, int | np.integer) or not 0 <= random <= 2**32 - 1:
        raise InputError(f"random must be a seed (an integer from 0 to 2**32 - 1), a numpy RandomState or None, "
                         f"got {random!r}")


def check_episode_size(duration: float, speed: float, control_period: float = 1e-3) -> None:
    """Refuse, before anything is allocated, an episode whose road and schedules need more than
    :data:`MAX_EPISODE_BYTES` (the road is built for the whole ``duration`` at ``speed``)."""
    need = duration * speed * _BYTES_PER_M + duration / control_period * _BYTES_PER_PERIOD
    if need > MAX_EPISODE_BYTES:
        raise InputError(f"duration {duration:g} s at {speed * 3.6:.0f} km/h needs about {need / 2**30:.3g} GiB of "
                         f"road and schedules per episode; at most {MAX_EPISODE_BYTES / 2**30:g} GiB is allowed "
                         "(shorten the duration)")


def _timestep(params, control_period: float) -> float:
    """The physics step chosen for ``params`` (:func:`~truckride.truck.timestep.choose_timestep`,
    cached by the model's structure)."""
    from truckride.truck.options import BuildOptions
    from truckride.truck.timestep import choose_timestep

    return choose_timestep(params, BuildOptions(), control_period).timestep


def build_road(params, road_class: str, speed: float, duration: float, seed: int):
    """The heightfield of one episode, exactly as ``truckride drive`` builds it."""
    from truckride.terrain import generate_road, normalize_class, to_heightfield
    from truckride.terrain.convert import hfield_length

    length = hfield_length(speed, duration, vehicle_length=params.length, margin=4.0)
    road = generate_road(normalize_class(road_class), length=length, dx=0.05, seed=int(seed))
    return to_heightfield(road, cell_y=0.25)


class Ride(base.Task):
    """The ``ride`` task (module docstring); keyword arguments: :data:`RIDE_DEFAULTS`.

    Parameters
    ----------
    random : int, numpy.random.RandomState or None
        Seed of the episode draws (road class, speed, road seed, sensor-noise seed).
    """

    def __init__(self, random=None, **kw):
        unknown = sorted(set(kw) - set(RIDE_DEFAULTS))
        if unknown:
            raise InputError(f"unknown argument(s) {', '.join(map(repr, unknown))} of task 'ride'; "
                             f"allowed: random, {', '.join(RIDE_DEFAULTS)}")
        check_random(random)
        super().__init__(random=random)
        from truckride.params import load_params
        from truckride.params.io import BUILTIN_SETS
        from truckride.terrain import normalize_class
        from truckride.truck.builder import corner_names

        o = {**RIDE_DEFAULTS, **kw}
        from truckride.params import VehicleParams

        if isinstance(o["params"], str):
            self.params = load_params(o["params"])
        elif isinstance(o["params"], VehicleParams):
            self.params = o["params"]
        else:
            raise InputError(f"params must be a parameter-set name ({', '.join(BUILTIN_SETS)}), a TOML path or a "
                             f"VehicleParams, got {o['params']!r}")
        rc = o["road_classes"]
        if isinstance(rc, str):
            rc = (rc,)
        if not isinstance(rc, list | tuple) or not rc:
            raise InputError(f"road_classes must be a non-empty list of ISO 8608 classes (A-H), got {o['road_classes']!r}")
        self.road_classes = tuple(normalize_class(c) for c in rc)
        sr = o["speed_range"]
        if not isinstance(sr, list | tuple | np.ndarray) or len(sr) != 2:
            raise InputError(f"speed_range must be two speeds (low, high) [m/s], got {sr!r}")
        lo, hi = (in_range("speed_range", v, 0.0, MAX_SPEED, "m/s", closed=False) for v in sr)
        if hi < lo:
            raise InputError(f"speed_range must be (low, high) with low <= high, got ({lo:g}, {hi:g}) m/s")
        self.speed_range = (lo, hi)
        self.road_class = None if o["road_class"] is None else normalize_class(o["road_class"])
        self.speed = None if o["speed"] is None else in_range("speed", o["speed"], 0.0, MAX_SPEED, "m/s",
                                                              closed=False)
        self.road_seed = None if o["road_seed"] is None else self._int("road_seed", o["road_seed"])
        self.control_period = 1e-3
        self.duration = positive("duration", o["duration"], "s")
        if self.duration < self.control_period:
            raise InputError(f"duration must be at least one control period ({self.control_period:g} s), "
                             f"got {self.duration:g} s")
        self.action_repeat = self._int("action_repeat", o["action_repeat"], 1)
        self.damper_kind = o["damper"]
        env_ = o["envelope"]
        if env_ is not None:
            if not isinstance(env_, list | tuple) or len(env_) != 2:
                raise InputError(f"envelope must be (c_min, c_max) as multiples of the passive damping, got {env_!r}")
            elo, ehi = (non_negative("envelope", v) for v in env_)
            if not elo < ehi:
                raise InputError(f"envelope must be (c_min, c_max) with c_min < c_max, got ({elo:g}, {ehi:g})")
            env_ = (elo, ehi)
        self.envelope = env_
        noise = o["sensor_noise"]
        if noise is not None and not isinstance(noise, dict):
            raise InputError(f"sensor_noise must be a dict of noise channel -> standard deviation, got {noise!r}")
        self.sensor_noise = dict(noise or {})
        self.sensor_latency = non_negative("sensor_latency", o["sensor_latency"], "s")
        self.sensor_seed = None if o["sensor_seed"] is None else self._int("sensor_seed", o["sensor_seed"])
        if not isinstance(o["observe_state"], bool | np.bool_):
            raise InputError(f"observe_state must be True or False, got {o['observe_state']!r}")
        self.observe_state = bool(o["observe_state"])
        try:
            w = np.asarray(o["axis_weights"], dtype=float)
        except (TypeError, ValueError):
            w = np.array([np.nan])
        if w.shape != (3,) or not np.all(np.isfinite(w)) or np.any(w < 0):
            raise InputError(f"axis_weights must be three numbers >= 0 (x, y, z), got {o['axis_weights']!r}")
        self.axis_weights = w
        self.tire_weight = non_negative("tire_weight", o["tire_weight"])
        self.travel_weight = non_negative("travel_weight", o["travel_weight"])
        self.travel_ref = positive("travel_ref", o["travel_ref"], "m")
        check_episode_size(self.duration, self.speed if self.speed is not None else self.speed_range[1],
                           self.control_period)
        self.corners = corner_names(self.params)
        self.timestep = _timestep(self.params, self.control_period)
        self.dampers = CornerDampers(self.params, self.corners, self.damper_kind, self.envelope)
        self.passive_action = self.dampers.passive_command.copy()
        self._make_sensors(0)  # checks the noise channels now
        fs = 1.0 / self.control_period
        from truckride.comfort import weighting_sos

        self._sos_d = weighting_sos("Wd", fs)
        self._sos_k = weighting_sos("Wk", fs)
        self._filt_d = StreamingSos(self._sos_d, 2, axis=0)
        self._filt_k = StreamingSos(self._sos_k, 1, axis=0)
        self.scenario = None
        self._reward = 0.0

    @staticmethod
    def _int(name, v, lo=0):
        if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < lo:
            raise InputError(f"{name} must be an integer >= {lo}, got {v!r}")
        return int(v)

    def _make_sensors(self, seed):
        from truckride.control import SensorModel

        return SensorModel(noise=self.sensor_noise, latency=self.sensor_latency, seed=int(seed))

    # ------------------------------------------------------------------ episode
    def draw_scenario(self) -> dict:
        """Road class, speed [m/s], road seed and sensor seed of the next episode (from :attr:`random`)."""
        r = self.random
        # always draw all four, in this order, so fixing one leaves the others' stream unchanged
        c = self.road_classes[int(r.randint(len(self.road_classes)))]
        v = float(r.uniform(*self.speed_range))
        seed = int(r.randint(2**31 - 1))
        sseed = int(r.randint(2**31 - 1))
        return {"road_class": self.road_class or c, "speed": self.speed if self.speed is not None else v,
                "road_seed": self.road_seed if self.road_seed is not None else seed,
                "sensor_seed": self.sensor_seed if self.sensor_seed is not None else sseed}

    def make_setup(self, scenario: dict):
        """The :class:`~truckride.truck.setup.TruckSetup` of a scenario (road built as the CLI does)."""
        from truckride.truck.options import BuildOptions
        from truckride.truck.setup import TruckSetup

        hf = build_road(self.params, scenario["road_class"], scenario["speed"], self.duration, scenario["road_seed"])
        return TruckSetup(self.params, hf, speed=scenario["speed"], duration=self.duration,
                          options=BuildOptions(timestep=self.timestep), control_period=self.control_period)

    def initial_setup(self):
        """A truck for the Physics before the first episode (mid-range speed, flat road)."""
        from truckride.truck.options import BuildOptions
        from truckride.truck.setup import TruckSetup

        return TruckSetup(self.params, None, speed=0.5 * sum(self.speed_range), duration=self.duration,
                          options=BuildOptions(timestep=self.timestep), control_period=self.control_period)

    def initialize_episode(self, physics):
        self.scenario = self.draw_scenario()
        setup = self.make_setup(self.scenario)
        physics.attach(setup, self.dampers, self._make_sensors(self.scenario["sensor_seed"]))
        self._filt_d.reset()
        self._filt_k.reset()
        self._reward = 0.0
        self._f0 = physics.tire_static.copy()
        # not base.Task.initialize_episode: it calls after_step (reward colours) before any step

    # ------------------------------------------------------------------ specs
    def action_spec(self, physics):
        n = len(self.corners)
        return specs.BoundedArray(shape=(n,), dtype=np.float64, minimum=np.zeros(n), maximum=np.ones(n),
                                  name="damper_command")

    def observation_spec(self, physics):
        n = len(self.corners)
        out = collections.OrderedDict(
            (k, specs.Array(shape=(n,), dtype=np.float64, name=k)) for k in SENSOR_OBSERVATIONS)
        if self.observe_state:
            out["qpos"] = specs.Array(shape=(physics.model.nq,), dtype=np.float64, name="qpos")
            out["qvel"] = specs.Array(shape=(physics.model.nv,), dtype=np.float64, name="qvel")
        return out

    def check_action(self, action) -> np.ndarray:
        """``action`` as a float array of shape (n_corners,) in [0, 1], else InputError (one line)."""
        n = len(self.corners)
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError):
            raise InputError(f"action must be {n} numbers in [0, 1] (one per corner: {', '.join(self.corners)}), "
                             f"got {action!r}") from None
        if a.shape != (n,):
            raise InputError(f"action must have shape ({n},) (one normalised damper command per corner: "
                             f"{', '.join(self.corners)}), got shape {a.shape}")
        if not np.all(np.isfinite(a)) or np.any(a < 0.0) or np.any(a > 1.0):
            raise InputError(f"action must lie in [0, 1] (normalised damper command), got {a.tolist()}")
        return a

    # ------------------------------------------------------------------ step
    def before_step(self, action, physics):
        physics.set_command(self.check_action(action))

    def after_step(self, physics):
        a = physics.block_seat
        xy = self._filt_d(a[:, :2])
        z = self._filt_k(a[:, 2:3])[:, 0]
        w = self.axis_weights
        r = -(w[0] ** 2 * xy[:, 0] ** 2 + w[1] ** 2 * xy[:, 1] ** 2 + w[2] ** 2 * z ** 2)
        if self.tire_weight:
            r = r - self.tire_weight * np.mean(((physics.block_tire - self._f0) / self._f0) ** 2, axis=1)
        if self.travel_weight:
            r = r - self.travel_weight * np.mean((physics.block_defl / self.travel_ref) ** 2, axis=1)
        self.weighted_seat = np.column_stack([xy, z])  # this step's a_w(t) rows, x y z [m/s²]
        self._reward = float(np.mean(r))

    def get_observation(self, physics):
        m = physics.measured
        obs = collections.OrderedDict()
        for k in SENSOR_OBSERVATIONS:
            obs[k] = np.array(getattr(m, k), dtype=np.float64)
        if self.observe_state:
            obs["qpos"] = physics.data.qpos.copy()
            obs["qvel"] = physics.data.qvel.copy()
        return obs

    def get_reward(self, physics):
        return self._reward

    def get_termination(self, physics):
        return 1.0 if physics.done else None

    def describe(self) -> dict:
        """The episode now: scenario, damper envelope, rates (for reports)."""
        return {"scenario": dict(self.scenario or {}), "damper": self.damper_kind,
                "c_min": self.dampers.c_min.tolist(), "c_max": self.dampers.c_max.tolist(),
                "passive_action": self.passive_action.tolist(), "control_period_s": self.control_period,
                "action_repeat": self.action_repeat, "agent_rate_hz": 1.0 / (self.control_period * self.action_repeat),
                "timestep_s": self.timestep, "duration_s": self.duration, "speed_kmh": None if self.scenario is None
                else round(self.scenario["speed"] * 3.6, 3), "n_agent_steps": math.ceil(
                    round(self.duration / self.control_period) / self.action_repeat)}
