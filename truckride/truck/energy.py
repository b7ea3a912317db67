"""Energy balance of a truck run: what the road puts in = what the truck dissipates + what it stores.

Frame.  The balance is written in the frame that travels with the set speed V (inertial: V is
constant), the road's frame of :func:`truckride.truck.subsystems.tires.add_tire_slip`'s
``rolling_frame``.  There the truck's bulk motion ½ M V² is gone, the speed servo ``drive_speed``
is a stiff damper F = k_v (V − ẋ) on the deviation ẋ − V (its power −k_v (ẋ − V)² is a dissipation,
reported as ``drive``; the drive's work F V in the world frame is the large fore-and-aft
exchange with the longitudinal tire forces, not the ride's energy), and the root x-slides carry
v' = v − V.  A root x-slide of a body heavier than :data:`ROAD_FRAME_MASS` (the rolling frame) is
the road itself: its v' is 0, its kinetic energy is left out and its children (the slip patches)
move relative to it.

Terms (sign: into the truck positive; all [J])::

    road input   Σ_tires (k_t δ̄ + F_d) Δz_r  +  Σ_motors F_x v'   (tire_<c>, tire_<c>_fx)
    load scaling Σ_springs ΔS at the control instants        (the hooks' stiffness changes, eq. 3 of
                                                               add_tire_lateral)
    dissipated   Σ_dof D v²  + Σ_tendon c ℓ̇²  − qfrc_constraint·v'  (joint, tendon damping;
                 friction losses and stops)  +  Σ_tires F_d (ż_r − ż_h)  +  Σ_springs c ℓ̇²
                 −  Σ_other actuators F ℓ̇'   (the ECU dampers, Fancher friction motors, the drive)
    stored       ½ v'ᵀ M v' + gravity + joint/tendon springs (``mj_energyPos``, incl. the stops'
                 dead-band springs) + Σ_tires ½ k_t δ² + Σ_springs ½ K (ℓ − ℓ*)²

    residual = road input + load scaling − dissipated − (stored_end − stored_start)
    balance_error = residual / road input

Every damping, spring and actuator the model declares enters by kind, not by name: a joint's
damping (the model as built, :attr:`EnergyLayout.dof_damping`; the load-scaled patches' from their
law, :func:`truckride.truck.kernels.lateral_update`, as the hook computes it), a damped tendon, an
affine actuator with a position term (a spring, stored energy about its set point ℓ* = A/K), any
other actuator (its measured power).  Only the tires (road input) and the longitudinal motors
(road forces) are named.  What the model does not declare — a force written into the data, a
damping edited at run time, a friction law that pushes — is then the residual.

Integration.  Rows are the records' ``sensordata`` at the control instants: row r (r ≥ 1) holds
the state at the start of period r's last step and the forces that step applies (MuJoCo's
sensors are evaluated before it integrates).  MuJoCo's Euler is semi-implicit: v⁺ = v + h M⁻¹f(q, v),
q⁺ = q + h v⁺, joint damping taken implicitly (−D v⁺).  With constant M the kinetic energy changes
exactly by h f·v̄, v̄ = (v + v⁺)/2, so every power is integrated as force of the step × trapezoid
velocity of the step (implicit joint damping: D v⁺·v̄); the springs' mismatch against ½ k q²
telescopes to a boundary term (the symplectic Euler's shadow energy), so the residual stays
bounded instead of growing with the run.  With one step per control period (the realistic set)
this is the integrator's own rule; with several (the thesis set, 1/3 ms in 1 ms) the rows are a
third of the steps and the same rule is the trapezoid rule over the period (error O((ωT)²)).
The tire's road end jumps by the road's own displacement Δz_r at each control instant (zero-order
hold of the recorded road): its spring part does k δ̄ Δz_r, δ̄ the mean of the deflections before
and after the step — with the hub's F v̄ h this is the discrete identity of a spring with one
prescribed end under symplectic Euler (the force at the step's start would leave Σ ½ k Δz_r
(Δz_r − Δz_h), as large as the tire's damping at 1 ms) — and its damper part F_d = F − k δ (the
measured force less the spring) does F_d Δz_r.  The tire dissipates F_d (Δz_r − v̄_h h): with the
road's displacement, not the road velocity the schedule wrote, a wrong sign or scale in the
controls is a negative tire dissipation (``negative_dissipation``).

Not in the balance: a lifted tire's spring (stored and dissipated 0 while its force is 0), the
friction limit's slide of a contact patch (a position jump of a patch, ``slide_patches``: only
beyond μ F_z), the rolling frame's own speed drift (1e-6 m/s).
"""

from __future__ import annotations

import numpy as np

__all__ = ["EnergyLayout", "EnergyAudit", "energy_of_record", "stored_energy", "ROAD_FRAME_MASS", "TOLERANCE"]

#: [kg] a root x-slide body at least this heavy is the road's travelling frame (v' = 0)
ROAD_FRAME_MASS = 1.0e6
#: |balance_error| every engine and tire model closes within (2 %: a source or sink the model should not have shows up at once)
TOLERANCE = 0.02
#: an element's net energy below −ROUND_OFF × (Σ |terms| + road input) is an energy source
ROUND_OFF = 1e-9


class EnergyLayout:
    """Where the audit reads each row, and the model's declared constants, found once per set-up.

    Every quantity is read from the sensor that measures it — the audit's own
    (:func:`~truckride.truck.subsystems.sensors.add_energy_sensors`) or one of the truck's with the
    same type and object.  Raises ValueError if the model has no energy sensors (a static build), a
    joint with more than one dof, or a damped dof without a velocity sensor.
    """

    def __init__(self, setup):
        import mujoco

        from truckride.truck.subsystems.sensors import ENERGY_PREFIX as P

        m = setup.model
        self.setup = setup
        if not np.all(np.isin(m.jnt_type, [int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_HINGE)])):
            raise ValueError("the energy audit needs 1-dof joints (slide, hinge)")
        if not any(m.sensor(s).name.startswith(P) for s in range(m.nsensor)):
            raise ValueError("no energy sensors (a truck built without a speed has none)")
        S, Obj, Trn = mujoco.mjtSensor, mujoco.mjtObj, mujoco.mjtTrn
        keys: dict = {}
        for s in range(m.nsensor):
            keys.setdefault((int(m.sensor_type[s]), int(m.sensor_objtype[s]), int(m.sensor_objid[s])),
                            int(m.sensor_adr[s]))

        def adr(kind, obj, i, what):
            a = keys.get((int(kind), int(obj), int(i)))
            if a is None:
                raise ValueError(f"no sensor of {what} for the energy audit")
            return a

        an = [m.actuator(a).name for a in range(m.nu)]
        # the model as declared (a fresh compile of its spec): run-time edits are not physics
        declared = setup.truck_spec.compile()
        # measured dofs: the joints with a velocity sensor (damped, friction loss, limits, transmissions)
        jv = [(j, keys[(int(S.mjSENS_JOINTVEL), int(Obj.mjOBJ_JOINT), j)]) for j in range(m.njnt)
              if (int(S.mjSENS_JOINTVEL), int(Obj.mjOBJ_JOINT), j) in keys]
        self.vdof = np.array([int(m.jnt_dofadr[j]) for j, _ in jv], dtype=np.intp)
        vd_adr = np.array([a for _, a in jv], dtype=np.intp)
        col_of_dof = {int(d): c for c, d in enumerate(self.vdof)}
        self.unmeasured = np.setdiff1d(np.arange(m.nv), self.vdof).astype(np.intp)
        self.dof_damping = declared.dof_damping[self.vdof].copy()
        missing = [m.joint(int(m.dof_jntid[d])).name for d in np.nonzero(declared.dof_damping > 0)[0]
                   if int(d) not in col_of_dof]
        if missing:
            raise ValueError(f"damped joints without a velocity sensor: {missing}")
        damped = np.nonzero(declared.tendon_damping > 0)[0]
        self.ten_id = damped.astype(np.intp)
        self.ten_c = declared.tendon_damping[damped].copy()
        tv_adr = np.array([adr(S.mjSENS_TENDONVEL, Obj.mjOBJ_TENDON, t, f"tendon {m.tendon(int(t)).name}")
                           for t in damped], dtype=np.intp)
        gp, bp = declared.actuator_gainprm[:, :3].copy(), declared.actuator_biasprm[:, :3].copy()
        self.gainprm, self.biasprm = gp, bp
        self.implicit = (setup.nsub == 1 and m.opt.integrator == mujoco.mjtIntegrator.mjINT_EULER
                         and not m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_EULERDAMP)
        self.h = float(setup.control_period)  # row spacing (= the step with nsub 1)
        self.nsub, self.step = int(setup.nsub), float(m.opt.timestep)
        self.speed = float(setup.speed)
        # frame dofs: root x-slides (their v' = v − V), the road frame among them (v' = 0)
        slide, x = int(mujoco.mjtJoint.mjJNT_SLIDE), np.array([1.0, 0.0, 0.0])
        roots, road = [], []
        for j in range(m.njnt):
            b = int(m.jnt_bodyid[j])
            if m.jnt_type[j] == slide and m.body_parentid[b] == 0 and np.allclose(m.jnt_axis[j], x):
                roots.append(int(m.jnt_dofadr[j]))
                road.append(bool(m.body_subtreemass[b] >= ROAD_FRAME_MASS))
        self.root_dof = np.array(roots, dtype=np.intp)
        self.road_dof = self.root_dof[np.array(road, dtype=bool)] if roots else self.root_dof
        # the measured dofs' frame velocity w (v' = v − w; the road frame's v' is 0 by definition)
        self.w = np.zeros(len(self.vdof))
        self.road_col = np.array([col_of_dof[int(d)] for d in self.road_dof if int(d) in col_of_dof], dtype=np.intp)
        for d in self.root_dof:
            if int(d) in col_of_dof:
                self.w[col_of_dof[int(d)]] = self.speed
        # actuator moments on the root slides (constant: fore-aft gears on small angles), at
        # equilibrium; the frame's share of each actuator's velocity, V Σ moment (the road frame at V)
        d = mujoco.MjData(m)
        d.qpos[:] = setup.data.qpos
        moment = np.zeros((m.nu, len(roots)))
        for k, dof in enumerate(roots):
            d.qvel[:] = 0.0
            d.qvel[dof] = 1.0
            mujoco.mj_forward(m, d)
            moment[:, k] = d.actuator_velocity
        self.shift = self.speed * moment.sum(axis=1)
        # each actuator's velocity: its joint's or tendon's velocity × gear, else its own sensor
        av_adr, self.av_scale = np.zeros(m.nu, np.intp), np.ones(m.nu)
        for a in range(m.nu):
            t, i, g = int(m.actuator_trntype[a]), int(m.actuator_trnid[a, 0]), float(m.actuator_gear[a, 0])
            if t == int(Trn.mjTRN_JOINT):
                av_adr[a], self.av_scale[a] = adr(S.mjSENS_JOINTVEL, Obj.mjOBJ_JOINT, i, f"joint of {an[a]}"), g
            elif t == int(Trn.mjTRN_TENDON):
                av_adr[a], self.av_scale[a] = adr(S.mjSENS_TENDONVEL, Obj.mjOBJ_TENDON, i, f"tendon of {an[a]}"), g
            else:
                av_adr[a] = adr(S.mjSENS_ACTUATORVEL, Obj.mjOBJ_ACTUATOR, a, f"actuator {an[a]}")
        # actuator kinds
        tires = [int(a) for a in setup.tires.act]
        self.tire_act = np.array(tires, dtype=np.intp)
        self.tire_k, self.tire_c, self.tire_r0 = (-bp[tires, 1], -bp[tires, 2], np.asarray(setup.tires.r0, float))
        idx, par = setup.springs.pack() if setup.springs.size else (np.zeros((4, 0), np.intp), np.zeros((6, 0)))
        self.spring_act = idx[1].astype(np.intp)
        self.spring_tire = np.array([tires.index(int(a)) for a in idx[0]], dtype=np.intp)  # corner column
        self.spring_dof = idx[2].astype(np.intp)
        has = self.spring_dof >= 0
        self.spring_col = np.array([col_of_dof[int(dd)] for dd in self.spring_dof[has]], dtype=np.intp)
        road_motor = [a for a in range(m.nu) if an[a].startswith("tire_") and an[a].endswith("_fx")]
        self.road_act = np.array(road_motor, dtype=np.intp)
        taken = set(tires) | set(self.spring_act.tolist()) | set(road_motor)
        self.other_act = np.array([a for a in range(m.nu) if a not in taken], dtype=np.intp)
        # elements: a semi-active damper is its actuator with the passive damping of its tendon
        # (semi_active.py: the plugin writes the correction F − c_s v, the tendon keeps c_s)
        self.other_elem, ten_elem = [], ["tendon_damping"] * len(damped)
        ten_pos = {int(t): c for c, t in enumerate(damped)}
        for a in self.other_act:
            name = _element(an[a])
            self.other_elem.append(name)
            if (name.startswith("damper_") and int(m.actuator_trntype[a]) == int(Trn.mjTRN_TENDON)
                    and int(m.actuator_trnid[a, 0]) in ten_pos):
                ten_elem[ten_pos[int(m.actuator_trnid[a, 0])]] = name
        self.ten_elem = ten_elem
        self.hooked_dof = self.spring_dof[has]
        # one gather per chunk: the columns of sensordata the audit reads, and their slices
        lengths = np.concatenate([self.tire_act, self.spring_act]).astype(np.intp)
        forces = np.concatenate([self.tire_act, self.road_act, self.other_act]).astype(np.intp)
        al = np.array([adr(S.mjSENS_ACTUATORPOS, Obj.mjOBJ_ACTUATOR, a, f"actuator {an[a]} (length)")
                       for a in lengths], dtype=np.intp)
        fa = np.array([adr(S.mjSENS_ACTUATORFRC, Obj.mjOBJ_ACTUATOR, a, f"actuator {an[a]} (force)")
                       for a in forces], dtype=np.intp)
        vel_act = np.concatenate([self.tire_act, self.spring_act, self.road_act, self.other_act]).astype(np.intp)
        parts = {"v": vd_adr, "tv": tv_adr, "l": al, "f": fa, "av": av_adr[vel_act]}
        self.av_scale = self.av_scale[vel_act]
        self.cols, self.sl, o = np.concatenate(list(parts.values())).astype(np.intp), {}, 0
        for key, arr in parts.items():
            self.sl[key] = slice(o, o + arr.size)
            o += arr.size
        nt, ns, nr = len(tires), self.spring_act.size, self.road_act.size
        # within the "l", "f" and "av" blocks
        self.l_tire, self.l_spring = slice(0, nt), slice(nt, nt + ns)
        self.f_tire, self.f_road, self.f_other = slice(0, nt), slice(nt, nt + nr), slice(nt + nr, None)
        self.v_tire, self.v_spring = slice(0, nt), slice(nt, nt + ns)
        self.v_road, self.v_other = slice(nt + ns, nt + ns + nr), slice(nt + ns + nr, None)
        self.shift_road, self.shift_other = self.shift[self.road_act], self.shift[self.other_act]

    @classmethod
    def of(cls, setup):
        """The set-up's layout (built once and kept on it), or None for a truck without the sensors."""
        lay = getattr(setup, "_energy_layout", None)
        if lay is None or lay.setup is not setup:
            try:
                lay = cls(setup)
            except ValueError:
                return None
            setup._energy_layout = lay
        return lay

    @property
    def spring_par(self):
        """F_z0, slip damping at the static load and its floor of the load-scaled springs, as the
        last reset packed them (:meth:`~truckride.truck.components.LoadScaledSprings.pack`)."""
        return self.setup.springs.pack()[1][:3]

    def rows(self, sd):
        """The audit's compact rows of ``sensordata`` rows (one gather): joint and tendon velocities,
        lengths, forces and actuator velocities, by :attr:`sl`."""
        X = sd[:, self.cols]
        X[:, self.sl["av"]] *= self.av_scale
        return X


def _element(name: str) -> str:
    """The element an actuator that is neither a tire nor a road force is reported as."""
    if name.startswith("damper_"):
        return name  # with its tendon's passive damping (EnergyLayout)
    if name.endswith("_fric"):
        return name[:-len("_fric")] + "_friction"  # a Fancher leaf's friction motor: its leaf's friction
    if name == "drive_speed":
        return "drive"
    return name


def _spring_law(lay, fz_prev):
    """(1 − u, slip damping) of the load-scaled springs per row from the previous row's vertical
    tire forces (:func:`truckride.truck.kernels.lateral_update`, as the hook computes them)."""
    from truckride.truck.subsystems.tires import LOAD_RATIO_MAX

    fz0, c0, cmin = lay.spring_par
    r = np.clip(fz_prev[:, lay.spring_tire] / fz0, 0.0, LOAD_RATIO_MAX)
    c = np.where(c0 > 0, np.maximum(c0 * r, cmin), 0.0)
    return r, c


def _spring_state(lay, r, L):
    """Stiffness K, set point ℓ* and damping C of the load-scaled spring actuators (F = r (b0 − k ℓ − c ℓ̇),
    the affine gain and bias of add_tire_lateral / add_tire_slip with ctrl u = 1 − r)."""
    a = lay.spring_act
    g, b = lay.gainprm[a], lay.biasprm[a]
    u = 1.0 - r
    K = -(g[:, 1] * u + b[:, 1])
    C = -(g[:, 2] * u + b[:, 2])
    A = g[:, 0] * u + b[:, 0]
    Ls = np.divide(A, K, out=np.zeros_like(A), where=np.abs(K) > 0)
    return K, Ls, C


def stored_energy(setup, q, v, tire_defl, spring_energy) -> dict:
    """Energy stored in one state [J] (``q`` qpos, ``v`` qvel): kinetic in the travelling frame (the
    road frame left out), gravity and joint/tendon springs (``mj_energyPos``), the tires' ½ k δ²
    (δ ≥ 0) and the load-scaled springs' energy (given)."""
    import mujoco

    lay = EnergyLayout.of(setup)
    m = setup.model
    d = mujoco.MjData(m)
    d.qpos[:] = q
    vp = np.array(v, dtype=float)
    vp[lay.root_dof] -= lay.speed
    vp[lay.road_dof] = 0.0
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    mujoco.mj_crb(m, d)
    mujoco.mj_tendon(m, d)
    mujoco.mj_energyPos(m, d)
    Mv = np.zeros(m.nv)
    mujoco.mj_mulM(m, d, Mv, vp)
    kin = 0.5 * float(vp @ Mv)
    pot = float(d.energy[0])
    tire = float(np.sum(0.5 * lay.tire_k * np.maximum(tire_defl, 0.0) ** 2))
    return {"kinetic": kin, "potential": pot, "tires": tire, "tire_springs": float(spring_energy),
            "total": kin + pot + tire + float(spring_energy)}


def _sensordata_of_state(setup, q, v):
    """``sensordata`` of the state (q, v) (its position and velocity sensors; forces meaningless)."""
    import mujoco

    m = setup.model
    d = mujoco.MjData(m)
    d.qpos[:] = q
    d.qvel[:] = v
    d.ctrl[:] = setup.data.ctrl
    mujoco.mj_forward(m, d)
    return d.sensordata.copy()


class EnergyAudit:
    """Accumulates the balance over a run's records, whole or chunk by chunk (:meth:`add`), and
    gives the ``energy`` block (:meth:`result`).

    The run's ends are states, not rows: it starts from the set-up's state after
    :meth:`TruckSetup.reset` (``reset_state``; row 0's sensors are that state's) and ends at the
    state after the last step (the record's ``final_state``, else the set-up's data, where every
    engine leaves it).  Between them the rows: interval 0 → 1 lasts (nsub − 1) steps (row 1 is the
    start of period 1's last step; none with one step a period), the rows are a control period
    apart, and the last row is one step before the end (its force, the end's velocity).

    Parameters
    ----------
    setup : truckride.truck.setup.TruckSetup
        With the energy sensors (a rolling truck); else :meth:`result` is None.
    """

    def __init__(self, setup):
        self.setup = setup
        self.layout = EnergyLayout.of(setup)
        self.terms: dict[str, float] = {}
        self._prev = None  # the last row (compact, qfrc_constraint, road, loads) and its index
        self._first = None
        self._final = None
        self._leak = 0.0  # largest constraint force on a dof without a velocity sensor
        self.rows = 0

    def add(self, k0: int, rec) -> None:
        """Rows k0 … of a :class:`~truckride.truck.record.RunRecord` (consecutive chunks of one run)."""
        lay = self.layout
        if lay is None:
            return
        if rec.final_state is not None:
            self._final = rec.final_state
        X = lay.rows(rec.sensordata)
        road = rec.road
        n_rows = X.shape[0]
        if not n_rows:
            return
        qfull = rec.qfrc_constraint
        if qfull is None:
            qc = np.full((n_rows, lay.vdof.size), np.nan)
        else:
            qc = qfull[:, lay.vdof]
            if lay.unmeasured.size:
                self._leak = max(self._leak, float(np.max(np.abs(qfull[:, lay.unmeasured]), initial=0.0)))
        fz = X[:, lay.sl["f"]][:, lay.f_tire]
        if k0 == 0:  # row 0: the reset state, on its own road and loads
            self._carry = (road[0], fz[0])
        # per row: the road under the tires and the vertical loads the hooks scaled the springs
        # with — both the previous instant's (written after the previous period)
        z_prev, fz_prev = self._carry
        z_used = np.concatenate([z_prev[None], road[:-1]])
        fz_used = np.concatenate([fz_prev[None], fz[:-1]])
        self._carry = (road[-1], fz[-1])
        idx = np.arange(k0, k0 + n_rows)
        if k0 == 0 and self._first is None:
            q0, v0 = self.setup.reset_state
            self._first = self._state(q0, v0, X[0], z_used[0], fz_used[0])
        if self._prev is not None:
            pX, pqc, pz, pf, pk = self._prev
            X, qc = np.concatenate([pX[None], X]), np.concatenate([pqc[None], qc])
            z_used, fz_used = np.concatenate([pz[None], z_used]), np.concatenate([pf[None], fz_used])
            idx = np.concatenate([[pk], idx])
        if X.shape[0] > 1:
            # interval ending at row r: a control period, (nsub − 1) steps for r = 1
            b = idx[1:]
            h = np.where(b == 1, (lay.nsub - 1) * lay.step, lay.h)
            self._integrate(X, qc, z_used, fz_used, h, self.terms)
            self.rows += X.shape[0] - 1
        self._prev = (X[-1], qc[-1], z_used[-1], fz_used[-1], idx[-1])

    def _state(self, q, v, row, z, fz_prev):
        lay = self.layout
        L = row[lay.sl["l"]]
        defl = z + lay.tire_r0 - L[lay.l_tire]
        e_spring = 0.0
        if lay.spring_act.size:
            r, _ = _spring_law(lay, np.atleast_2d(fz_prev))
            Ls_ = L[lay.l_spring]
            K, Ls, _ = _spring_state(lay, r[0], Ls_)
            e_spring = float(np.sum(0.5 * K * (Ls_ - Ls) ** 2))
        return stored_energy(self.setup, q, v, defl, e_spring)

    @staticmethod
    def _put(terms, key, value):
        terms[key] = terms.get(key, 0.0) + float(value)

    def _integrate(self, X, qc, z_used, fz_used, h, terms):
        """Intervals between consecutive compact rows ``X`` (force of the first row, trapezoid
        velocity), ``h`` [s] each."""
        lay = self.layout
        put = self._put
        n = X.shape[0] - 1
        a, b = slice(0, n), slice(1, n + 1)
        hc = h[:, None]
        sl = lay.sl
        vp = X[:, sl["v"]] - lay.w  # the measured dofs in the travelling frame
        if lay.road_col.size:
            vp[:, lay.road_col] = 0.0
        vbar = 0.5 * (vp[a] + vp[b])
        # joint damping (declared; the load-scaled patches' from their law), implicit with one step a period
        F = X[:, sl["f"]]
        fz = F[:, lay.f_tire]
        Lv = X[:, sl["av"]]
        L = X[:, sl["l"]]
        if lay.spring_act.size:
            r_all, c_all = _spring_law(lay, fz_used)  # rows 0 … n
            has = lay.spring_dof >= 0
        if lay.implicit:
            p = vp[b] * vbar
        else:
            p = 0.5 * (vp[a] ** 2 + vp[b] ** 2)
        D = lay.dof_damping
        if lay.spring_act.size and lay.spring_col.size:
            Dp = np.broadcast_to(D, p.shape).copy()
            Dp[:, lay.spring_col] = c_all[:n, has]
            put(terms, "joint_damping", np.sum(hc * Dp * p))
        else:
            put(terms, "joint_damping", np.sum(hc * (p @ D[:, None])) if D.size else 0.0)
        # tendon damping (explicit); a semi-active damper's tendon goes with its actuator
        if lay.ten_id.size:
            tv = X[:, sl["tv"]]
            pt = np.sum(hc * tv[a] * 0.5 * (tv[a] + tv[b]), axis=0) * lay.ten_c
            for name, val in zip(lay.ten_elem, pt, strict=True):
                put(terms, name, val)
        # constraints: friction losses, limits (only the measured dofs carry any: else NaN in result)
        put(terms, "friction_and_stops", -np.sum(hc * qc[a] * vbar))
        # tires: the road end jumps by Δz_r at each instant; spring part k δ̄ Δz_r (δ̄ the mean of the
        # rows' deflections: with the step's hub work F v̄ h the tire's ledger then closes exactly),
        # damper part F_d Δz_r with F_d = F − k δ the damper force of the step; dissipation
        # F_d (Δz_r − v̄_h h) (the road's own displacement: a wrong road velocity in the controls
        # shows as a negative dissipation)
        dz = z_used[b] - z_used[a]
        Ft = fz[a]
        Lt = L[:, lay.l_tire]
        vh = Lv[:, lay.v_tire]
        defl = z_used + lay.tire_r0 - Lt
        contact = Ft > 0
        Fd = np.where(contact, Ft - lay.tire_k * defl[a], 0.0)
        if lay.nsub == 1:
            after = defl[b]
        else:  # the jump comes one step after the row: the deflection just after it, hub extrapolated
            after = z_used[b] + lay.tire_r0 - Lt[a] - lay.step * vh[a]
        Fs = np.where(contact, lay.tire_k * 0.5 * (defl[a] + after), 0.0)
        put(terms, "road_tires", np.sum((Fs + Fd) * dz))
        put(terms, "tires", np.sum(Fd * (dz - hc * 0.5 * (vh[a] + vh[b]))))
        # load-scaled springs: damping, and the stiffness changes at the instants (the hooks' work)
        if lay.spring_act.size:
            K, Ls, C = _spring_state(lay, r_all, L[:, lay.l_spring])
            Lvs = Lv[:, lay.v_spring]
            put(terms, "tire_springs", np.sum(hc * C[a] * Lvs[a] * 0.5 * (Lvs[a] + Lvs[b])))
            Ls_next = L[b][:, lay.l_spring]
            e_new = 0.5 * K[b] * (Ls_next - Ls[b]) ** 2
            e_old = 0.5 * K[a] * (Ls_next - Ls[a]) ** 2
            put(terms, "load_scaling", np.sum(e_new - e_old))
        # road forces and the other actuators: measured power in the travelling frame
        if lay.road_act.size:
            lv = 0.5 * (Lv[a][:, lay.v_road] + Lv[b][:, lay.v_road]) - lay.shift_road
            put(terms, "road_forces", np.sum(hc * F[a][:, lay.f_road] * lv))
        if lay.other_act.size:
            lv = 0.5 * (Lv[a][:, lay.v_other] + Lv[b][:, lay.v_other]) - lay.shift_other
            p = -np.sum(hc * F[a][:, lay.f_other] * lv, axis=0)
            for name, val in zip(lay.other_elem, p, strict=True):
                put(terms, name, val)

    def result(self) -> dict | None:
        """The ``energy`` block: road input, dissipated per element, stored change, balance error."""
        lay = self.layout
        if lay is None or self._first is None or self._prev is None:
            return None
        d = self.setup.data
        qf, vf = self._final if self._final is not None else (d.qpos.copy(), d.qvel.copy())
        Xf = lay.rows(_sensordata_of_state(self.setup, qf, vf)[None, :])[0]
        pX, pqc, pz, pf, _ = self._prev
        t = dict(self.terms)
        # the last row's step: its force, the end's velocity (no road jump, no new loads after it)
        self._integrate(np.stack([pX, Xf]), pqc[None], np.stack([pz, pz]), np.stack([pf, pf]),
                        np.array([lay.step]), t)
        last = self._state(qf, vf, Xf, pz, pf)
        first = self._first
        if self._leak > 0:  # a constraint force on a dof the audit does not measure: its power is unknown
            t["friction_and_stops"] = float("nan")
        road = t.get("road_tires", 0.0) + t.get("road_forces", 0.0)
        loads = t.get("load_scaling", 0.0)
        skip = {"road_tires", "road_forces", "load_scaling"}
        diss = {k: val for k, val in t.items() if k not in skip}
        dissipated = float(sum(diss.values()))
        stored = last["total"] - first["total"]
        resid = road + loads - dissipated - stored
        err = resid / road if road != 0 else float("nan")
        # an energy source: an element whose net dissipation over the run is negative beyond
        # round-off (a semi-active damper, a hysteretic MR model may push briefly after a reversal)
        scale = sum(abs(val) for val in diss.values() if np.isfinite(val)) + abs(road)
        floor = ROUND_OFF * scale
        sources = sorted(k for k, val in diss.items() if val < -floor)
        return {"road_input_J": road, "dissipated_J": dissipated, "stored_change_J": stored,
                "balance_error": err, "residual_J": resid, "load_scaling_J": loads,
                "road_tires_J": t.get("road_tires", 0.0), "road_forces_J": t.get("road_forces", 0.0),
                "dissipated_by_J": diss,
                "stored_J": {"start": first, "end": last},
                "negative_dissipation": sources,
                "closes": bool(abs(err) <= TOLERANCE),
                "tolerance": TOLERANCE,
                "rule": ("force of each step x trapezoid velocity of the step (implicit joint damping: D v+ . vbar)"
                         if lay.implicit else "trapezoid rule over the control periods"),
                "frame": "travelling with the set speed (drive_speed a damper on the deviation)"}


def energy_of_record(setup, rec) -> dict | None:
    """The ``energy`` block of a whole run's record (None: no energy sensors, or no step)."""
    audit = EnergyAudit(setup)
    audit.add(0, rec)
    return audit.result()
