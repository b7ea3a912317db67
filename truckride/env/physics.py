"""The truck as a :class:`dm_control.mujoco.Physics`: one ``step`` is one control period.

:class:`TruckPhysics` wraps the **same** ``mujoco.MjData`` as a
:class:`~truckride.truck.setup.TruckSetup` (``dm_control.mujoco.wrapper.MjData`` accepts a
``mujoco.MjData``), so the truck's sensors, joints and actuators are reachable by name
(``physics.named.data.sensordata["seat_acc"]``, ``physics.named.data.qpos["truck_x"]``,
``physics.named.data.ctrl["damper_front_L"]``) and the set-up's equilibrium, road schedule and
cached indices serve it unchanged.

Why a period and not a MuJoCo step: the truck's road input is the tire actuators' control, updated
once per control period (:meth:`TruckSetup.road_schedule`), and the damper force is a zero-order
hold over the period.  :meth:`TruckPhysics.step` ``(n)`` runs ``n`` periods, each in the order of
:func:`truckride.truck.engines.loop.run_loop` (which makes a passive-equivalent command reproduce
the passive run bit for bit):

1. damper actuators ← the correction for the held command at the state now
   (:class:`~truckride.truck.semi_active.CornerDampers`);
2. ``mj_step(model, data, nsub)``;
3. tire actuators ← the scheduled road controls of the new instant ``U[k]``;
4. the ECU's sensor model reads the new instant (noise, latency, integrated velocities), and the
   seat acceleration, tire forces and leaf compressions of the period are kept for the reward.

:meth:`timestep` is therefore the control period [s], so ``dm_control.rl.control.Environment``'s
``n_sub_steps`` is the action repeat.
"""

from __future__ import annotations

import numpy as np
from dm_control import mujoco as dm_mujoco
from dm_control.mujoco import wrapper

from truckride.errors import InputError
from truckride.truck.addresses import site_channel

__all__ = ["TruckPhysics", "SENSOR_OBSERVATIONS"]

#: ECU sensor-model outputs in the observation, per corner, in this order (SensorModel's Measured fields).
SENSOR_OBSERVATIONS = ("body_acc", "wheel_acc", "defl", "v_rel", "body_vel", "wheel_vel")


class TruckPhysics(dm_mujoco.Physics):
    """A dm_control Physics stepping the truck of one :class:`TruckSetup` per control period.

    Build with :meth:`from_setup`; a new episode's truck (a new road) is swapped in with
    :meth:`attach`, keeping the object the Environment holds.
    """

    _setup = None

    @classmethod
    def from_setup(cls, setup, dampers, sensors):
        """Physics sharing ``setup``'s MjData; ``dampers``: CornerDampers, ``sensors``: SensorModel."""
        phys = cls(wrapper.MjData(setup.data))
        phys.attach(setup, dampers, sensors)
        return phys

    def attach(self, setup, dampers, sensors) -> None:
        """Make ``setup`` (reset to equilibrium here) the truck of this physics."""
        self._setup = None  # after_reset of the reload must not step the old truck
        self._reload_from_data(wrapper.MjData(setup.data))
        self._setup = setup
        self.dampers = dampers
        self.sensors = sensors
        self._begin()

    # ------------------------------------------------------------ episode
    def _begin(self) -> None:
        s = self._setup
        s.reset()  # begins the Fancher leaves' state too
        n = s.n_periods(None)[1]
        self.n_periods = n
        hub_x, z, slope = s.road_schedule(n)
        self.road_z = z
        self.U = s.tire_controls(z, slope)
        d = s.data
        d.ctrl[s.adr.sched_act] = self.U[0]  # = the equilibrium's controls (same road sample)
        self.k = 0
        nc = len(s.corners)
        self.command = np.array(self.dampers.passive_command, dtype=float)
        self.dampers.reset()
        self.sensors.reset(nc, s.control_period)
        sd = d.sensordata
        st = s.static_sensordata
        self._sd = sd
        seat = int(s.adr.acc_adr[[site_channel(a) for a in s.adr.acc_sites].index("seat")])
        self._seat = slice(seat, seat + 3)
        self._seat0 = st[self._seat].copy()
        self._defl0 = st[s.adr.defl_adr].copy()
        self.tire_static = st[s.adr.tire_adr].copy()
        bz, wz = s.adr.body_z_adr, s.adr.wheel_z_adr
        self._bz = np.maximum(bz, 0)
        self._wz = np.maximum(wz, 0)
        self._bz_ok = (bz >= 0).astype(float)
        self._wz_ok = (wz >= 0).astype(float)
        self._bz0 = st[self._bz] * self._bz_ok
        self._wz0 = st[self._wz] * self._wz_ok
        self._dmp = s.adr.damper_act
        self._tire_act = s.adr.sched_act
        self.block_seat = np.zeros((0, 3))
        self.block_tire = np.zeros((0, nc))
        self.block_defl = np.zeros((0, nc))
        self.measured = self._measure()

    def _measure(self):
        """The sensor model's reading of the instant now (corners: extension positive)."""
        s, sd = self._setup, self._sd
        defl = sd[s.adr.defl_adr] - self._defl0
        rate = sd[s.adr.vel_adr]
        body = sd[self._bz] * self._bz_ok - self._bz0
        wheel = sd[self._wz] * self._wz_ok - self._wz0
        m = self.sensors.measure(float(self.data.time), body, wheel, -defl, -rate)
        return m

    @property
    def setup(self):
        """The :class:`~truckride.truck.setup.TruckSetup` of the current episode."""
        return self._setup

    def timestep(self) -> float:
        """The control period [s]: one :meth:`step` of this physics (module docstring)."""
        return self._setup.control_period if self._setup is not None else float(self.model.opt.timestep)

    def set_command(self, u) -> None:
        """Hold the normalised damper command ``u`` (checked by the task) from now on."""
        self.command[:] = u

    def step(self, nstep: int = 1) -> None:
        """Advance ``nstep`` control periods (module docstring), keeping their reward signals."""

        s = self._setup
        if s is None:  # a bare physics (never the case inside the environment)
            return super().step(nstep)
        # the last agent step of an episode whose length is not a multiple of the repeat is shorter
        nstep = min(int(nstep), self.n_periods - self.k)
        if nstep <= 0:
            raise InputError(f"the episode's {self.n_periods} control periods are driven (reset the environment)")
        d = s.data
        sd = self._sd
        nc = len(s.corners)
        if self.block_seat.shape[0] != nstep:
            self.block_seat = np.empty((nstep, 3))
            self.block_tire = np.empty((nstep, nc))
            self.block_defl = np.empty((nstep, nc))
        dt = s.control_period
        dmp, tire_act = self._dmp, self._tire_act
        with self.check_invalid_state():
            for j in range(nstep):
                defl = sd[s.adr.defl_adr] - self._defl0
                d.ctrl[dmp] = self.dampers.correction(self.command, defl, sd[s.adr.vel_adr], dt)
                s.step_period(d)  # with the Fancher leaves' friction after every step
                self.k += 1
                s.update_lateral(d)  # lateral tire springs from this step's vertical loads (no-op without)
                d.ctrl[tire_act] = self.U[self.k]
                self.measured = self._measure()
                np.subtract(sd[self._seat], self._seat0, out=self.block_seat[j])
                self.block_tire[j] = sd[s.adr.tire_adr]
                np.subtract(sd[s.adr.defl_adr], self._defl0, out=self.block_defl[j])
                if self.k % 10 == 0:
                    s.check_stable()
        s.check_stable()

    @property
    def done(self) -> bool:
        """Whether the episode's road has been driven."""
        return self._setup is not None and self.k >= self.n_periods

    def after_reset(self):
        # dm_control's after_reset runs mj_forward with actuation disabled; the truck's tires are
        # actuators, and the set-up's reset already ends in the actuated mj_forward of the
        # equilibrium.  A second mj_forward is not neutral either (the next PGS solve differs by
        # ~1e-7 relative: tested), so nothing is done here once a truck is attached
        if self._setup is None:
            return super().after_reset()

    def reset(self, keyframe_id=None):
        # the truck's reset is its static equilibrium, done by the task with the episode's road
        if self._setup is None:
            return super().reset(keyframe_id)
