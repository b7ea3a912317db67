"""A truck run's set-up, done once: model, road, step, cached indices, equilibrium, road schedule.

:class:`TruckSetup` is what every engine of :mod:`truckride.truck.engines` steps:

1. the time step (:mod:`truckride.truck.timestep`: chosen from the linearised truck unless given);
2. the truck built for the parameters with the road as heightfield ``road`` and compiled;
3. the truck placed at ``x_start`` (:func:`place_road`) and solved to static equilibrium with
   ``truck_x`` moving at the set speed (:meth:`TruckSetup.reset`);
4. the tire controls of the whole run (:meth:`TruckSetup.road_schedule`): at constant speed the
   road under each hub is a function of time only.

The forward speed is held by a stiff velocity servo on ``truck_x`` (``drive_speed``, kv = total
mass / 50 ms, integrated implicitly); the truck really moves over the heightfield.
"""

from __future__ import annotations

import numpy as np

from truckride._validate import choice, in_range, positive
from truckride.errors import InputError, UnstableSimulationError
from truckride.truck.addresses import TruckAddresses
from truckride.truck.components import AirSprings, FancherLeaves, LoadScaledSprings

__all__ = ["TruckSetup", "TireSchedule", "VELOCITY_LIMIT", "TIRE_MODELS", "place_road"]

#: roads a tire can follow: the parameter set's ``TireParams.envelope`` values and the fixed-footprint patch
TIRE_MODELS = ("point", "patch", "cam", "radial")

VELOCITY_LIMIT = 50.0  #: [m/s, rad/s] any dof but truck_x beyond this is a blow-up


def place_road(params, speed: float, duration: float, hf_x0: float, hf_x1: float, *, margin: float = 1.0) -> float:
    """World x of the frame front at t = 0 so that every hub stays on the field for the run.

    Raises InputError if the road is too short.
    """
    s_first = params.axles[0].x
    s_last = params.axles[-1].x
    x_start = hf_x0 + s_last + margin
    need = x_start - s_first + speed * duration + margin
    if need > hf_x1 + 1e-9:
        raise InputError(
            f"road too short: the run needs the heightfield to x = {need:.1f} m "
            f"({speed * duration:.1f} m travelled + wheelbase + margins), it ends at {hf_x1:.1f} m"
        )
    return x_start


class TruckSetup:
    """The truck on a heightfield road, built, placed and indexed; :meth:`reset` gives equilibrium.

    Parameters
    ----------
    params : truckride.params.VehicleParams
    road : truckride.terrain.HeightField, RoadProfile or None
        None: a flat heightfield long enough for ``duration``.
    speed : float
        Forward speed [m/s] (> 0).
    duration : float
        Planned run length [s] (places the truck and checks the road length).
    options : truckride.truck.options.BuildOptions, optional
        ``timestep=None`` (default): chosen from the model (:func:`~truckride.truck.timestep.choose_timestep`);
        an explicit step is checked (:func:`~truckride.truck.timestep.check_timestep`).
    control_period : float
        Plugin / tire update period [s]; an integer multiple of the time step.
    driver : bool
        Seat the 7-DOF driver.
    tire_patch : float
        Tire enveloping: length ℓ of the contact patch the road is averaged over [m] (0: point
        contact, the default; a truck tire's patch is ~0.2–0.3 m long).  The tire then follows
        the moving average z̄(x) = (1/ℓ) ∫ z dξ over [x − ℓ/2, x + ℓ/2] on MuJoCo's surface,
        with slope (z(x + ℓ/2) − z(x − ℓ/2))/ℓ — the "fixed footprint" enveloping filter of
        Cebon (1999, ch. 5), which passes a road wavelength λ with gain sinc(ℓ/λ) =
        sin(πℓ/λ)/(πℓ/λ) (tested).  Only with the scheduled road.
    tire_model : {"point", "patch", "cam", "radial"} or None
        What road the tires follow: ``point`` (the road under the hub), ``patch`` (the
        fixed-footprint mean over ``tire_patch``), ``cam`` (the effective road of Schmeitz's
        tandem elliptical cam, each tire's :meth:`~truckride.params.TireParams.tandem_cam`:
        :func:`truckride.terrain.envelope.tandem_cam_road`), ``radial`` (the effective road of the
        radial-spring tire at its static deflection, :func:`truckride.terrain.envelope.radial_spring_height`:
        bridges cleats, climbs steps over the contact length).  None (default): ``patch`` with a
        ``tire_patch``, else the parameter set's ``TireParams.envelope`` (the realistic set:
        ``cam``; the thesis set: ``point``).
    periodic : bool
        The road repeats with the heightfield's length P = x[-1] − x[0] (its first and last
        samples equal, as one period of a harmonic ISO 8608 road with its first sample appended:
        :func:`truckride.terrain.generate_road` is periodic on its FFT grid).  The tires read
        z((x − x0) mod P): a drive of any length on a field of one period — memory flat in the
        drive's length.  The field must still hold the wheelbase.

    Attributes
    ----------
    timestep_choice : truckride.truck.timestep.TimestepChoice
        The step used, its margin and why.
    """

    def __init__(self, params, road=None, *, speed: float, duration: float, options=None,
                 control_period: float = 1e-3, driver: bool = True, tire_patch: float = 0.0,
                 periodic: bool = False, tire_model: str | None = None):
        import dataclasses

        import mujoco

        from truckride.terrain import RoadProfile, to_heightfield
        from truckride.truck.builder import build_truck_spec, corner_names
        from truckride.truck.options import BuildOptions, tire_fx_on
        from truckride.truck.road import HFieldSampler
        from truckride.truck.road_models import road_model
        from truckride.truck.timestep import check_timestep, choose_timestep
        from truckride.truck.tires import RoadFollower

        self.speed = positive("speed", speed, "m/s")
        self.tire_patch = in_range("tire_patch", tire_patch, 0.0, 1.0, "m")
        if tire_model is None:
            tire_model = "patch" if self.tire_patch > 0 else params.tire_envelope
        self.tire_model = choice("tire model", tire_model, TIRE_MODELS)
        if self.tire_model == "patch" and self.tire_patch <= 0:
            raise InputError("tire model 'patch' needs tire_patch > 0 [m] (a truck tire's patch is ~0.2-0.3 m)")
        if self.tire_model != "patch" and self.tire_patch > 0:
            raise InputError(f"tire_patch is the 'patch' model's length; tire model {self.tire_model!r} takes none")
        self.duration = positive("duration", duration, "s")
        opt = options or BuildOptions()
        self.control_period = positive("control_period", control_period, "s")
        if opt.timestep is None:
            self.timestep_choice = choose_timestep(params, opt, self.control_period)
        else:
            self.timestep_choice = check_timestep(params, opt, self.control_period, opt.timestep)
        opt = dataclasses.replace(opt, timestep=self.timestep_choice.timestep,
                                  tire_fx=tire_fx_on(opt.tire_fx, self.tire_model),
                                  visual=False if opt.visual is None else opt.visual)  # videos: visual_model()
        self.nsub = int(round(self.control_period / opt.timestep))
        if road is None:
            length = self.speed * self.duration + params.length + 4.0
            road = RoadProfile.flat(length, 0.1, track_width=2.0, x0=0.0)
        if isinstance(road, RoadProfile):
            road = to_heightfield(road)
        self.heightfield = road
        x0, x1 = float(road.x[0]), float(road.x[-1])
        self.periodic = bool(periodic)
        self.road_x0, self.road_period = x0, (x1 - x0 if self.periodic else None)
        if self.periodic:
            if self.tire_model not in ("point", "cam"):
                raise InputError(f"tire model {self.tire_model!r} is not available on a periodic road; "
                                 "allowed there: point, cam")
            self.x_start = place_road(params, 0.0, 1.0, x0, x1)  # the wheelbase must fit the field
        else:
            self.x_start = place_road(params, self.speed, self.duration, x0, x1)
        ts = build_truck_spec(params, opt, x_start=self.x_start, road=road, driver=driver, speed=self.speed)
        self.driver = bool(driver)
        self.truck_spec = ts
        self.options = opt
        self.params = params
        m = ts.compile()
        d = mujoco.MjData(m)
        self.model, self.data = m, d
        self.corners = corner_names(params)
        self.sampler = HFieldSampler.from_model(m, "road")
        spacing = {a.name: a.tire.dual_spacing for a in params.axles}
        #: half the dual spacing per corner [m]: a twin pair's tires follow the tracks at y ± this
        self.twin_half = np.array([0.5 * spacing[c.rsplit("_", 1)[0]] for c in self.corners])
        self.tires = RoadFollower(m, self.corners, ts.tire_free_radius, self.sampler, twin_half=self.twin_half)
        tire_of = {a.name: a.tire for a in params.axles}
        #: per corner, the tandem cam its tire rolls on (``cam`` model; None otherwise)
        self.cams = ([tire_of[c.rsplit("_", 1)[0]].tandem_cam(float(ts.tire_free_radius[c])) for c in self.corners]
                     if self.tire_model == "cam" else None)
        loaded = {a.name: a.tire.radius for a in params.axles}
        r_loaded = np.array([loaded[c.rsplit("_", 1)[0]] for c in self.corners])
        #: what road the tires follow (truckride.truck.road_models): the tire model's, on the field
        #: repeated with its length where periodic, a twin pair on the mean of its two tracks
        self.road = road_model(self.tire_model, self.sampler, patch=self.tire_patch, cams=self.cams,
                               r_free=self.tires.r0, deflection=self.tires.r0 - r_loaded,
                               period=(x0, self.road_period) if self.periodic else None, twin_half=self.twin_half)
        self._hub_build_x = None
        self._static_road = (None,)  # the static solve's last road reading: (stations key, (z, slope))
        if params.lateral:
            mujoco.mj_kinematics(m, d)
            self.tires.lane_y = d.site_xpos[self.tires.site, 1].copy()
            self._hub_build_x = d.site_xpos[self.tires.site, 0].copy()
        self._cache_indices()

    def visual_model(self):
        """The model with its drawing geoms, for pictures: :attr:`model` itself where it has them
        (``BuildOptions.visual``), else the same truck built with them (the same joints, qpos and
        bodies: a recorded trace replays on it), built once."""
        if self.options.visual:
            return self.model
        if getattr(self, "_visual_model", None) is None:
            import dataclasses

            from truckride.truck.builder import build_truck_spec

            self._visual_model = build_truck_spec(self.params, dataclasses.replace(self.options, visual=True),
                                                  x_start=self.x_start, road=self.heightfield, driver=self.driver,
                                                  speed=self.speed).compile()
        return self._visual_model

    # ------------------------------------------------------------------ indices
    def _cache_indices(self):
        m = self.model
        #: every address the engines read, looked up once (truckride.truck.addresses)
        self.adr = TruckAddresses(m, self.corners, self.truck_spec, self.tires.act)
        self._fz0 = np.zeros(len(self.corners))
        # the tire springs that follow the vertical loads every period (lateral, longitudinal slip)
        # and the Fancher leaves' friction after every step: components with begin/step
        friction = {a.name: a.tire.friction for a in self.params.axles}
        a = self.adr
        self.springs = LoadScaledSprings(m, self.corners, self.tires.act, a.patch_dof, a.patch_qadr, friction)
        self.leaves = (FancherLeaves(m, self.params, self.corners, a.leaf_ids, a.fric_act, self.truck_spec.leaf_rate,
                                     self.truck_spec.leaf_rest) if a.fric_act.size else None)
        # the air-sprung corners' gas law after every step (bag motors air_<corner>); None: no air axle
        self.air = (AirSprings(m, self.params, self.corners)
                    if any(getattr(ax, "is_air", False) for ax in self.params.axles) else None)

    @property
    def lateral(self) -> bool:
        """The truck has lateral tire springs (lateral freedom)."""
        return bool(self.adr.fy_act.size)

    @property
    def load_scaled(self) -> bool:
        """The truck has tire springs that follow the vertical loads every period (lateral springs,
        longitudinal slip springs): the engines step :attr:`springs` after every period."""
        return bool(self.springs.size)

    @property
    def stepped(self) -> str | None:
        """Why the truck needs the engine between steps (Fancher leaves, air springs, load-scaled
        tire springs), or None: open-loop engines (rollout, the batch rollout) cannot run such a
        truck.  An air-sprung truck rolled out open-loop would run its linearised bags only (the
        bag motors at 0): refused, not approximated."""
        if self.leaves is not None:
            return "Fancher leaf friction is updated every step"
        if self.air is not None:
            return "the air springs' gas law (bag motors air_<corner>) is updated every step"
        if self.lateral:
            return "the lateral tire forces follow the vertical loads every period"
        if self.load_scaled:
            return "the longitudinal slip forces follow the vertical loads every period"
        return None

    def update_lateral(self, d=None, m=None) -> None:
        """The load-scaled tire springs (:attr:`springs`) from the vertical tire forces now, on ``d``
        (default :attr:`data`); a no-op without such springs."""
        if self.springs.size:
            d = self.data if d is None else d
            m = self.model if m is None else m
            self.springs.step(d.actuator_force, d.actuator_length, d.ctrl, d.qpos, m.dof_damping)

    def step_period(self, d=None) -> None:
        """One control period of physics on ``d`` (default :attr:`data`): ``mj_step`` × :attr:`nsub`,
        with the Fancher leaves' friction (:attr:`leaves`) and the air springs' gas (:attr:`air`)
        after every step, from the state their ``begin`` set, where the truck has them."""
        import mujoco

        d = self.data if d is None else d
        hooks = [c.step for c in (self.leaves, self.air) if c is not None]
        if not hooks:
            mujoco.mj_step(self.model, d, self.nsub)
            return
        for _ in range(self.nsub):
            mujoco.mj_step(self.model, d)
            for step in hooks:
                step(d.ten_length, d.ctrl, d.qvel)

    def sensor_adr(self, name: str) -> int:
        """Address of sensor ``name`` in ``sensordata`` (:func:`truckride.truck.addresses.sensor_adr`)."""
        from truckride.truck.addresses import sensor_adr

        return sensor_adr(self.model, name)

    def friction_rows(self, d=None):
        """(efc rows, corner index, nefc) of the leaves' friction-loss constraints now."""
        import mujoco

        d = self.data if d is None else d
        n = d.nefc
        rows = np.nonzero(d.efc_type[:n] == mujoco.mjtConstraint.mjCNSTR_FRICTION_TENDON)[0]
        keep = [(int(r), self.adr.leaf_row[int(d.efc_id[r])]) for r in rows if int(d.efc_id[r]) in self.adr.leaf_row]
        r = np.array([a for a, _ in keep], dtype=np.intp)
        c = np.array([b for _, b in keep], dtype=np.intp)
        return r, c, n

    def check_stable(self, d=None):
        """Raise on a MuJoCo warning, a non-finite state or a velocity blow-up (one vectorised
        test per call: ~2 µs)."""
        d = self.data if d is None else d
        v = np.abs(d.qvel[self.adr.free_dofs]).max()
        if d.warning.number[self.adr.warn_array].any() or not v <= VELOCITY_LIMIT:  # `not <=` catches NaN
            import mujoco

            for w in self.adr.warn_ids:
                if d.warning[w].number:
                    raise UnstableSimulationError(
                        f"MuJoCo went unstable at t = {d.time:.4g} s ({mujoco.mjtWarning(w).name}); "
                        "reduce the time step or check the parameters"
                    )
            raise UnstableSimulationError(
                f"MuJoCo truck blew up at t = {d.time:.4g} s (velocity beyond {VELOCITY_LIMIT:g})"
            )

    # ------------------------------------------------------------------ equilibrium
    def reset(self):
        """Static equilibrium at ``x_start`` with the set speed; returns the solver result."""
        import mujoco

        from truckride.truck.equilibrium import solve_equilibrium

        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        self.springs.restore(m)  # the patches' slip damping at the static load (a previous run scaled it)
        d.qvel[self.adr.xdof] = self.speed
        if self.adr.rolling_dof >= 0:
            d.qvel[self.adr.rolling_dof] = self.speed
        d.ctrl[self.adr.drive_act] = self.speed
        # solve with the tires as plain linear springs (no lift-off clipping): an unloaded start
        # guess on a rough road would otherwise drop a tire's stiffness from Newton's matrix
        act = self.tires.act
        road_update = (self._patch_update if self.tire_model != "point" and self.tires.sampler is not None
                       else self.tires.update)
        update = road_update
        if self.adr.fx_act.size:  # the longitudinal forces act at rest too: F_x = −F_z s with the loads now

            def update(d):
                road_update(d)
                d.ctrl[self.adr.fx_act] = -d.actuator_force[act] * self.tires.slope
        limited = m.actuator_forcelimited[act].copy()
        m.actuator_forcelimited[act] = 0
        self.tires.station_x = self._hub_build_x  # a lateral truck reads the road at its hubs as built
        self._static_road = (None,)  # read afresh each reset (the field may have been edited)
        try:
            res = solve_equilibrium(m, d, self.adr.static_dofs, update)
            update(d)
        finally:
            m.actuator_forcelimited[act] = limited
            self.tires.station_x = None
        mujoco.mj_forward(m, d)
        if np.any(d.actuator_force[self.tires.act] <= 0):
            raise UnstableSimulationError("a tire carries no load at static equilibrium (lift-off at rest)")
        if self.adr.fx_act.size:  # exactly the schedule's first row, −F_z0 s (a run starts without a jolt)
            d.ctrl[self.adr.fx_act] = -d.actuator_force[self.tires.act] * self.tires.slope
            mujoco.mj_forward(m, d)
        sd = d.sensordata
        self._static_acc = np.array([sd[a:a + 3] for a in self.adr.acc_adr])
        self._static_defl = sd[self.adr.defl_adr].copy()
        self.static_sensordata = sd.copy()
        # energy audit (truckride.truck.energy): the state every run starts from (its stored energy)
        self.reset_state = (d.qpos.copy(), d.qvel.copy())
        self._fz0 = d.actuator_force[self.tires.act].copy()  # static tire loads [N] (tire_fx, lateral)
        self.springs.begin(self._fz0)  # the friction limit follows the static loads
        if self.leaves is not None:
            self.leaves.begin(d.ten_length)
        if self.air is not None:  # the bags charged to carry the equilibrium's loads (motors at 0 now)
            self.air.begin(d.ten_length)
        return res

    # ------------------------------------------------------------------ road
    def road_schedule(self, n: int):
        """Road under each hub at the n + 1 control instants of a run at constant speed.

        At the set forward speed V the hubs pass x_h(t_k) = x_h(0) + V t_k (the speed servo holds V
        to ~1e-11 m/s), so the road-follower control of every tire (:mod:`truckride.truck.tires`,
        eq. 2) is a function of time only and is computed for the whole run at once, vectorised
        on MuJoCo's triangles (:meth:`HFieldSampler.height_slope`).  The hub's own fore-aft
        motion from body pitch (~1 mm) is neglected; the Python loop's ``scheduled_road=False``
        samples the actual hub positions every period instead (tested equal).

        Returns
        -------
        hub_x, z, slope : ndarray, shape (n + 1, n_corners)
            Hub x [m], road height [m] and slope ∂z/∂x [-].
        """
        return self.road_block(0, n + 1)

    def road_block(self, k0: int, k1: int):
        """:meth:`road_schedule` for the control instants k0 … k1 − 1 only (a chunk of a long run)."""
        d = self.data
        tire = self.tires
        xp = d.site_xpos[tire.site]
        if k0 == 0:
            self._hub0 = xp[:, :2].copy()  # hub (x, y) at equilibrium: every block reads from it
            if tire.lane_y is not None:  # lateral freedom: lanes and stations as the static solve read them
                self._hub0[:, 1] = tire.lane_y
                self._hub0[:, 0] = self._hub_build_x
        hub0 = self._hub0
        hub_x = hub0[None, :, 0] + self.speed * (np.arange(k0, k1)[:, None] * self.control_period)
        self.hub_y = hub0[:, 1].copy()  # lateral hub positions used [m] (at static equilibrium)
        if tire.sampler is None:
            return hub_x, np.zeros_like(hub_x), np.zeros_like(hub_x)
        z, sx = self.road.block(hub0[:, 0], self.hub_y, self.speed, self.control_period, k0, k1)
        return hub_x, z, sx

    def tire_controls(self, z, slope) -> np.ndarray:
        """Controls of the scheduled actuators (:attr:`sched_act`) for road height and slope [N]:
        the tires (:mod:`truckride.truck.tires` eq. 2), then, with ``tire_fx``, the longitudinal
        forces F_x = −F_z0 · slope (F_z0 the static tire loads of the last :meth:`reset`)."""
        t = self.tires
        u = t.k * (z + t.r0) + t.c * self.speed * slope
        if not self.adr.fx_act.size:
            return u
        return np.concatenate([u, -self._fz0 * np.asarray(slope)], axis=-1)

    def road_at(self, x, y, *, slope: bool = True):
        """Road height [m] and slope [-] the tires follow at the hubs' world points (last axis: the
        corners): :attr:`road`'s (:class:`truckride.truck.road_models.TwinTracks`).  ``slope=False``:
        the radial tire's heights only (slope None)."""
        return self.road.at(x, y, slope=slope)

    def _patch_update(self, d) -> None:
        """Tire controls from the patch-averaged road under the hubs now (equilibrium solve)."""
        t = self.tires
        xp = d.site_xpos[t.site]
        x = xp[:, 0] if t.station_x is None else t.station_x
        y = xp[:, 1] if t.lane_y is None else t.lane_y
        key = (x.tobytes(), y.tobytes())
        if self._static_road[0] != key:  # a lateral truck reads fixed stations
            self._static_road = (key, self.road_at(x, y))
        z, sx = self._static_road[1]
        t.z_road[:], t.slope[:] = z, sx
        d.ctrl[t.act] = t.k * (z + t.r0) + t.c * float(d.qvel[self.adr.xdof]) * sx

    def trace_every(self, trace_rate: float | None) -> int:
        """Control periods between video frames for ``trace_rate`` [Hz] (0: no trace); InputError
        unless it divides the control rate."""
        if trace_rate is None:
            return 0
        q = 1.0 / (positive("video frame rate (fps)", trace_rate, "Hz") * self.control_period)
        if abs(q - round(q)) > 1e-9 or round(q) < 1:
            raise InputError(f"video frame rate {trace_rate:g} Hz must divide the control rate "
                             f"{1 / self.control_period:g} Hz (e.g. 25, 50, 100)")
        return int(round(q))

    def n_periods(self, duration: float | None) -> tuple[float, int]:
        """(duration [s], control periods) of a run of ``duration`` (default the planned one)."""
        T = self.duration if duration is None else positive("duration", duration, "s")
        if T > self.duration * (1 + 1e-9):
            raise InputError(f"duration {T:g} s exceeds the {self.duration:g} s the road was placed for")
        return T, int(round(T / self.control_period))


class TireSchedule:
    """The tire controls of a run, whole (``block=None``) or computed chunk by chunk.

    ``rows(k0, k1)`` gives (hub x [m], road z [m], tire controls [N]) of instants k0 … k1 − 1,
    each (k1 − k0, n_corners); chunked, only the current block is held (long drives).
    """

    def __init__(self, setup, n: int, block: int | None = None):
        self.setup, self.n = setup, int(n)
        self._all = None
        if block is None:
            hx, z, sx = setup.road_schedule(self.n)
            self._all = (hx, z, setup.tire_controls(z, sx))
        else:
            setup.road_block(0, 1)  # fixes the hubs' start

    def rows(self, k0: int, k1: int):
        k1 = min(k1, self.n + 1)
        if self._all is not None:
            return tuple(a[k0:k1] for a in self._all)
        hx, z, sx = self.setup.road_block(k0, k1)
        return hx, z, self.setup.tire_controls(z, sx)
