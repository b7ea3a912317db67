"""The thesis quarter car in MuJoCo (``assets/truck_mjcf/quarter_car.xml``, packaged as ``truckride/_mjcf``), run by the same ECU.

:class:`MujocoQuarterCar` loads the MJCF, overwrites its masses, spring, preload and tire from a
:class:`~truckride.params.QuarterCarParams` (so the XML and the analytic model share one source),
and :meth:`MujocoQuarterCar.run` drives it over a road with a controller through
:class:`truckride.control.ECU`:

* every control period: ``mj_forward`` (sensors at the present state, the previous damper force
  and the present road), the ECU update from the accelerometers (minus their static ``+g``) and
  the height sensor, the damper stepped with the true tendon length and rate, its tension
  written to the ``damper`` motor (held for the period);
* every physics step: the tire's road follower ``ctrl = z_r + (M_s + M_u) g / k_t``.

This is the timing of :func:`truckride.studies.quarter_car.simulate`, so the two differ only by
MuJoCo's integrator (implicitfast, here semi-implicit Euler) against the exact matrix exponential.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from truckride._validate import positive
from truckride.control import ECU, SensorModel, get_controller
from truckride.control.base import Controller
from truckride.errors import InputError, UnstableSimulationError
from truckride.params import GRAVITY, QuarterCarParams, load_quarter_car
from truckride.studies.quarter_car import CHANNELS, QuarterCarRun, make_damper

__all__ = ["MJCF_PATH", "MujocoQuarterCar"]  # noqa: F822 - MJCF_PATH is resolved lazily (__getattr__)


def __getattr__(name: str):
    # ``MJCF_PATH``: the MJCF, found through the package's ``_mjcf`` link
    # (:data:`truckride.truck.assets.ASSET_DIR`) so that an installed wheel, which carries the files
    # there, finds it too; resolved on first use, since importing truckride.truck loads its builder.
    if name == "MJCF_PATH":
        from truckride.truck.assets import ASSET_DIR

        return ASSET_DIR / "quarter_car.xml"
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class MujocoQuarterCar:
    """The quarter car of ``quarter_car.xml`` with parameters from ``params``.

    Parameters
    ----------
    params : QuarterCarParams or str
        Parameter set (default thesis Table 4.2).
    timestep : float
        MuJoCo time step [s] (default 0.1 ms).
    mjcf : path, optional
        The MJCF file (default :data:`MJCF_PATH`, ``quarter_car.xml`` of the packaged assets).
    """

    def __init__(self, params="thesis", *, timestep: float = 1e-4, mjcf=None):
        import mujoco

        if mjcf is None:
            mjcf = __getattr__("MJCF_PATH")
        self.params = p = params if isinstance(params, QuarterCarParams) else load_quarter_car(params)
        if not Path(mjcf).is_file():
            raise InputError(f"quarter-car MJCF not found: {mjcf}")
        m = mujoco.MjModel.from_xml_path(str(mjcf))
        m.opt.timestep = positive("timestep", timestep, "s")
        g = GRAVITY
        m.opt.gravity[:] = (0.0, 0.0, -g)
        bid = m.body("body").id
        wid = m.body("wheel").id
        m.body_mass[bid] = p.sprung_mass
        m.body_mass[wid] = p.unsprung_mass
        ten = m.tendon("suspension").id
        m.tendon_stiffness[ten] = p.spring_rate
        m.tendon_lengthspring[ten] = (p.sprung_mass * g / p.spring_rate,) * 2
        tire = m.actuator("tire").id
        m.actuator_gainprm[tire, 0] = p.tire_stiffness
        m.actuator_biasprm[tire, :3] = (0.0, -p.tire_stiffness, -p.tire_damping)
        self.model = m
        self.data = mujoco.MjData(m)
        self._g = g
        self._tire_offset = (p.sprung_mass + p.unsprung_mass) * g / p.tire_stiffness
        self._static_tire = (p.sprung_mass + p.unsprung_mass) * g
        self._act_damper = m.actuator("damper").id
        self._act_tire = tire

        def adr(name):
            return int(m.sensor_adr[m.sensor(name).id])

        self._s = {n: adr(n) for n in ("body_acc", "wheel_acc", "susp_travel", "susp_rate", "tire_force",
                                       "body_pos", "wheel_pos")}

    def run(self, controller: Controller | str, road_z, *, control_rate: float = 1000.0, damper="ideal",
            sensors: SensorModel | None = None, meta: dict | None = None) -> QuarterCarRun:
        """Drive the model over ``road_z`` (sampled at the MuJoCo time step) under ``controller``.

        Returns
        -------
        QuarterCarRun
            The channels of :func:`truckride.studies.quarter_car.simulate`, one case, recorded
            once per control period; ``meta["warnings"]`` the range warnings of the run
            (:func:`truckride.modal.quarter_car.quarter_car_range_warnings`: negative tire force,
            travel beyond the default clearances).
        """
        import mujoco

        m, d = self.model, self.data
        p = self.params
        ctrl = get_controller(controller, p) if isinstance(controller, str) else controller
        dmp = make_damper(damper, p) if isinstance(damper, str) else damper
        zr = np.asarray(road_z, dtype=float).ravel()
        if zr.size < 2 or not np.all(np.isfinite(zr)):
            raise InputError("road_z must hold >= 2 finite samples")
        h = m.opt.timestep
        ecu = ECU(ctrl, dmp, control_rate=control_rate, sensors=sensors)
        nsub = int(round(ecu.dt / h))
        if nsub < 1 or abs(ecu.dt / h - nsub) > 1e-6:
            raise InputError(f"control period {ecu.dt:g} s must be a whole multiple of the time step {h:g} s")
        mujoco.mj_resetData(m, d)
        ecu.reset(1)
        s = self._s
        sd = d.sensordata
        g = self._g
        nrec = (zr.size - 1) // nsub + 1
        out = {k: np.empty((nrec, 1)) for k in CHANNELS}
        F = 0.0
        for r in range(nrec):
            k = r * nsub
            d.ctrl[self._act_tire] = zr[k] + self._tire_offset
            mujoco.mj_forward(m, d)
            ba, wa = sd[s["body_acc"] + 2] - g, sd[s["wheel_acc"] + 2] - g
            x, v = sd[s["susp_travel"]], sd[s["susp_rate"]]
            cmd = ecu.update(d.time, [ba], [wa], [x], [v], [d.qvel[0]])
            F = float(np.asarray(dmp.step(x, v, ecu.dt, cmd[0])))
            d.ctrl[self._act_damper] = F
            mujoco.mj_forward(m, d)  # record with the force of this period
            o = out
            o["body_acc"][r], o["wheel_acc"][r] = sd[s["body_acc"] + 2] - g, sd[s["wheel_acc"] + 2] - g
            o["body_disp"][r], o["wheel_disp"][r] = sd[s["body_pos"]], sd[s["wheel_pos"]]
            o["travel"][r], o["travel_rate"][r] = x, v
            o["tire_force"][r] = sd[s["tire_force"]] - self._static_tire
            o["f_wanted"][r], o["f_target"][r], o["f_delivered"][r] = ecu.f_wanted[0], ecu.f_target[0], F
            o["clipped"][r] = ecu.clipped[0]
            o["road_z"][r] = zr[k]
            if r == nrec - 1:
                break
            for j in range(nsub):
                d.ctrl[self._act_tire] = zr[min(k + j, zr.size - 1)] + self._tire_offset
                mujoco.mj_step(m, d)
            if not np.all(np.isfinite(d.qvel)):
                raise UnstableSimulationError(f"MuJoCo quarter car went unstable at t = {d.time:.4g} s")
        t = np.arange(nrec) * nsub * h
        info = {"model": "MuJoCo quarter car (quarter_car.xml)", "controller": ctrl.name, "timestep": h,
                "control_rate": control_rate, **(meta or {})}
        run = QuarterCarRun(t, out, info)
        from truckride.modal.quarter_car import quarter_car_range_warnings

        # the linear tire may pull, as the analytic one: the same range warnings (whole run, from rest)
        info["warnings"] = quarter_car_range_warnings(run.signals(0), p)
        return run
