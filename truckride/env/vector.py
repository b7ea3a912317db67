"""Many trucks at once: the ``ride`` task vectorised on ``mujoco.batch`` (for sample-hungry methods).

:class:`VectorRide` steps ``n_envs`` trucks of one scenario speed (a batch needs one model
structure: the road length, hence the heightfield's size, follows the speed) on one persistent
``mujoco.batch.Batch`` (GIL released, ``nthread`` threads, each truck bit-identical to stepping
it alone — :mod:`truckride.truck.engines.batch`).  Each truck has its own road class and seed,
drawn as the single task draws them.  Per control period, in :func:`run_loop`'s order: damper
corrections for the held commands, ``Batch.step(nsub)``, the scheduled tire controls, the sensor
model over all corners, the seat signals for the streamed reward.

API (arrays, not dm_env TimeSteps): ``reset() -> obs``; ``step(actions) -> (obs, reward, done)``
with ``obs`` a dict of (n_envs, n_corners) arrays (:data:`~truckride.env.physics.SENSOR_OBSERVATIONS`),
``reward`` (n_envs,) as the single task's, ``done`` once the road is driven (all together).
"""

from __future__ import annotations

import collections

import numpy as np

from truckride._validate import positive_int
from truckride.comfort.streaming import StreamingSos
from truckride.env.physics import SENSOR_OBSERVATIONS
from truckride.env.ride import Ride
from truckride.errors import InputError
from truckride.truck.addresses import site_channel

__all__ = ["VectorRide"]


class VectorRide:
    """``n_envs`` ride episodes stepped together (module docstring).

    Parameters
    ----------
    n_envs : int
    task_kwargs : dict, optional
        As the ``ride`` task (``random`` seeds the draws; ``speed`` fixed or drawn once per reset).
    nthread : int
        Threads of the batch.
    """

    def __init__(self, n_envs: int, task_kwargs: dict | None = None, *, nthread: int = 2):
        positive_int("n_envs", n_envs)
        positive_int("nthread", nthread)
        self.n_envs, self.nthread = n_envs, nthread
        self.task = Ride(**dict(task_kwargs or {}))
        self.corners = self.task.corners
        self.passive_action = np.tile(self.task.passive_action, (n_envs, 1))

    def reset(self, scenarios=None):
        """New roads (one speed), every truck at static equilibrium; the first observation.

        Parameters
        ----------
        scenarios : list of dict, optional
            One per truck, keys of :meth:`Ride.draw_scenario` (``road_class``, ``speed`` [m/s],
            ``road_seed``, ``sensor_seed``) to drive given roads (training on common roads); the
            first truck's speed and sensor seed serve all.  Default: drawn from the task's stream.
        """
        from mujoco.batch import Batch

        from truckride.truck.semi_active import CornerDampers

        t = self.task
        if scenarios is None:
            scen = [t.draw_scenario() for _ in range(self.n_envs)]
        else:
            scen = self._check_scenarios(scenarios)
        v = scen[0]["speed"]
        for s in scen:
            s["speed"] = v  # one speed for the whole batch (one model structure)
        self.scenarios = scen
        self.setups = [t.make_setup(s) for s in scen]
        s0 = self.setups[0]
        n = s0.n_periods(None)[1]
        self.n_periods, self.k = n, 0
        self.U = []
        for s in self.setups:
            s.reset()
            _, z, sl = s.road_schedule(n)
            self.U.append(s.tire_controls(z, sl))
        self.U = np.stack(self.U)
        b = Batch(s0.model, nsim=self.n_envs, nthread=self.nthread, persistent=True)
        b.set_models([s.model for s in self.setups])
        for f in ("qpos", "qvel", "act", "ctrl", "qacc_warmstart"):
            arr = b.bind(f)
            if arr.size:
                for i, s in enumerate(self.setups):
                    arr[i] = getattr(s.data, f)
        b.bind("time")[:] = 0.0
        self.batch = b
        self._ctrl, self._sd = b.bind("ctrl"), b.bind("sensordata")
        # the load-scaled tire springs follow each truck's vertical loads every period (TruckSetup.springs)
        self._lat = (b.bind("actuator_force"), b.bind("actuator_length"), b.bind("qpos")) if s0.load_scaled else None
        # Fancher leaves and air springs: each truck's friction and gas after every physics step
        # (TruckSetup.leaves and .air, begun by each reset)
        stepped = s0.leaves is not None or getattr(s0, "air", None) is not None
        self._ten = b.bind("ten_length") if stepped else None
        self._qvel = b.bind("qvel") if stepped else None
        nc = len(self.corners)
        self._ctrl[:, s0.adr.sched_act] = self.U[:, 0]
        st = np.array([s.static_sensordata for s in self.setups])
        self._static = st
        seat = int(s0.adr.acc_adr[[site_channel(a) for a in s0.adr.acc_sites].index("seat")])
        self._seat = slice(seat, seat + 3)
        self.dampers = CornerDampers(t.params, self.corners * self.n_envs, t.damper_kind, t.envelope)
        self.sensors = t._make_sensors(scen[0]["sensor_seed"])
        self.sensors.reset(self.n_envs * nc, s0.control_period)
        self.command = self.passive_action.copy()
        self._filt_d = StreamingSos(t._sos_d, 2 * self.n_envs, axis=0)
        self._filt_k = StreamingSos(t._sos_k, self.n_envs, axis=0)
        self._f0 = st[:, s0.adr.tire_adr]
        self.measured = self._measure()
        return self._obs()

    def _check_scenarios(self, scenarios) -> list:
        from truckride._validate import in_range
        from truckride.env.ride import MAX_SPEED, check_episode_size
        from truckride.terrain import normalize_class

        keys = ("road_class", "speed", "road_seed", "sensor_seed")
        if not isinstance(scenarios, list | tuple) or len(scenarios) != self.n_envs:
            raise InputError(f"scenarios must be a list of {self.n_envs} dicts (one per truck), got {scenarios!r}"[:300])
        out = []
        for i, sc in enumerate(scenarios):
            if not isinstance(sc, dict) or set(sc) != set(keys):
                raise InputError(f"scenario {i} must be a dict with the keys {', '.join(keys)}, got {sc!r}"[:300])
            out.append({"road_class": normalize_class(sc["road_class"]),
                        "speed": in_range(f"scenario {i} speed", sc["speed"], 0.0, MAX_SPEED, "m/s", closed=False),
                        "road_seed": Ride._int(f"scenario {i} road_seed", sc["road_seed"]),
                        "sensor_seed": Ride._int(f"scenario {i} sensor_seed", sc["sensor_seed"])})
        check_episode_size(self.task.duration, out[0]["speed"], self.task.control_period)
        return out

    def _measure(self):
        s0, sd, st = self.setups[0], np.array(self._sd), self._static
        defl = (sd[:, s0.adr.defl_adr] - st[:, s0.adr.defl_adr]).ravel()
        rate = sd[:, s0.adr.vel_adr].ravel()
        bz, wz = np.maximum(s0.adr.body_z_adr, 0), np.maximum(s0.adr.wheel_z_adr, 0)
        body = ((sd[:, bz] - st[:, bz]) * (s0.adr.body_z_adr >= 0)).ravel()
        wheel = ((sd[:, wz] - st[:, wz]) * (s0.adr.wheel_z_adr >= 0)).ravel()
        return self.sensors.measure(self.k * s0.control_period, body, wheel, -defl, -rate)

    def _obs(self):
        m, shape = self.measured, (self.n_envs, len(self.corners))
        return collections.OrderedDict((k, np.array(getattr(m, k)).reshape(shape)) for k in SENSOR_OBSERVATIONS)

    def step(self, actions):
        """Hold ``actions`` (n_envs, n_corners) in [0, 1] for ``action_repeat`` periods."""
        shape = (self.n_envs, len(self.corners))
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != shape:
            raise InputError(f"actions must have shape {shape} (trucks x corners), got shape {a.shape}")
        if not np.all(np.isfinite(a)) or np.any(a < 0) or np.any(a > 1):
            raise InputError("actions must lie in [0, 1] (normalised damper command)")
        if self.k >= self.n_periods:
            raise InputError("the episode's road is driven (call reset)")
        t, s0 = self.task, self.setups[0]
        nstep = min(t.action_repeat, self.n_periods - self.k)
        u = a.ravel()
        ctrl, sd, st = self._ctrl, self._sd, self._static
        dmp, tire = s0.adr.damper_act, s0.adr.sched_act
        seat = np.empty((nstep, self.n_envs, 3))
        tire_f = np.empty((nstep, self.n_envs, len(self.corners)))
        defl_b = np.empty_like(tire_f)
        for j in range(nstep):
            defl = sd[:, s0.adr.defl_adr] - st[:, s0.adr.defl_adr]
            ctrl[:, dmp] = self.dampers.correction(u, defl.ravel(), sd[:, s0.adr.vel_adr].ravel(),
                                                   s0.control_period).reshape(shape)
            if self._ten is None:
                self.batch.step(nstep=s0.nsub)
            else:
                for _ in range(s0.nsub):
                    self.batch.step(nstep=1)
                    for i, s in enumerate(self.setups):
                        for c in (s.leaves, s.air):
                            if c is not None:
                                c.step(self._ten[i], ctrl[i], self._qvel[i])
            self.k += 1
            if self._lat is not None:
                af, al, qp = self._lat
                for i, s in enumerate(self.setups):
                    s.springs.step(af[i], al[i], ctrl[i], qp[i], s.model.dof_damping)
            ctrl[:, tire] = self.U[:, self.k]
            self.measured = self._measure()
            seat[j] = sd[:, self._seat] - st[:, self._seat]
            tire_f[j] = sd[:, s0.adr.tire_adr]
            defl_b[j] = sd[:, s0.adr.defl_adr] - st[:, s0.adr.defl_adr]
        for i in range(self.n_envs):
            err = self.batch.error(i)
            if err:
                from truckride.errors import UnstableSimulationError

                raise UnstableSimulationError(f"truck {i} of the vector env went unstable: {err}")
        xy = self._filt_d(seat[:, :, :2].reshape(nstep, -1)).reshape(nstep, self.n_envs, 2)
        z = self._filt_k(seat[:, :, 2])
        w = t.axis_weights
        r = -(w[0] ** 2 * xy[..., 0] ** 2 + w[1] ** 2 * xy[..., 1] ** 2 + w[2] ** 2 * z ** 2)
        if t.tire_weight:
            r = r - t.tire_weight * np.mean(((tire_f - self._f0) / self._f0) ** 2, axis=2)
        if t.travel_weight:
            r = r - t.travel_weight * np.mean((defl_b / t.travel_ref) ** 2, axis=2)
        self.block_seat = seat
        return self._obs(), r.mean(axis=0), self.k >= self.n_periods
