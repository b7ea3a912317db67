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
law, :func:`truckride.truck.tires.lateral_update`, as the hook computes it), a damped tendon, an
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
#: |balance_error| every engine and tire model closes within (issue 20: 2 %)
TOLERANCE = 0.02


class EnergyLayout:
    """Where the audit reads each row, and the model's declared constants, found once per set-up.

    Raises ValueError if the model has no energy sensors (a static build) or a joint with more
    than one dof.
    """

    def __init__(self, setup):
        import mujoco

        from truckride.truck.subsystems.sensors import ENERGY_PREFIX as P

        m = setup.model
        self.setup = setup
        if not np.all(np.isin(m.jnt_type, [int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_HINGE)])):
            raise ValueError("the energy audit needs 1-dof joints (slide, hinge)")

        def adr(name):
            i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, name)
            if i < 0:
                raise ValueError(f"no energy sensor {name!r} (a truck built without a speed has none)")
            return int(m.sensor_adr[i])

        jn = [m.joint(j).name for j in range(m.njnt)]
        an = [m.actuator(a).name for a in range(m.nu)]
        self.q_adr = np.array([adr(f"{P}q_{n}") for n in jn], dtype=np.intp)
        self.v_adr = np.array([adr(f"{P}v_{n}") for n in jn], dtype=np.intp)
        self.jnt_dof = m.jnt_dofadr.copy()
        self.jnt_qpos = m.jnt_qposadr.copy()
        self.f_adr = np.array([adr(f"{P}f_{n}") for n in an], dtype=np.intp)
        self.av_adr = np.array([adr(f"{P}v_{n}") for n in an], dtype=np.intp)
        self.al_adr = np.array([adr(f"{P}l_{n}") for n in an], dtype=np.intp)
        # the model as declared (a fresh compile of its spec): run-time edits are not physics
        declared = setup.truck_spec.compile()
        self.dof_damping = declared.dof_damping.copy()
        damped = np.nonzero(declared.tendon_damping > 0)[0]
        self.ten_c = declared.tendon_damping[damped].copy()
        self.tv_adr = np.array([adr(f"{P}tv_{m.tendon(int(t)).name}") for t in damped], dtype=np.intp)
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
        # actuator moments on the root slides (constant: fore-aft gears on small angles), at equilibrium
        d = mujoco.MjData(m)
        d.qpos[:] = setup.data.qpos
        self.moment = np.zeros((m.nu, len(roots)))
        for k, dof in enumerate(roots):
            d.qvel[:] = 0.0
            d.qvel[dof] = 1.0
            mujoco.mj_forward(m, d)
            self.moment[:, k] = d.actuator_velocity
        # actuator kinds
        tires = [int(a) for a in setup.tires.act]
        self.tire_act = np.array(tires, dtype=np.intp)
        self.tire_k, self.tire_c, self.tire_r0 = (-bp[tires, 1], -bp[tires, 2], np.asarray(setup.tires.r0, float))
        idx, par = setup.lateral_pack() if setup.spring_act.size else (np.zeros((4, 0), np.intp), np.zeros((6, 0)))
        self.spring_act = idx[1].astype(np.intp)
        self.spring_tire = np.array([tires.index(int(a)) for a in idx[0]], dtype=np.intp)  # corner column
        self.spring_dof = idx[2].astype(np.intp)
        self.spring_par = par[:3].copy()  # F_z0, slip damping at the static load, its floor
        road_motor = [a for a in range(m.nu) if an[a].startswith("tire_") and an[a].endswith("_fx")]
        self.road_act = np.array(road_motor, dtype=np.intp)
        taken = set(tires) | set(self.spring_act.tolist()) | set(road_motor)
        self.other_act = np.array([a for a in range(m.nu) if a not in taken], dtype=np.intp)
        self.other_kind = [_kind(an[a]) for a in self.other_act]
        self.hooked_dof = self.spring_dof[self.spring_dof >= 0]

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


def _kind(name: str) -> str:
    """Dissipation category of an actuator that is neither a tire nor a road force."""
    if name.startswith("damper_"):
        return "dampers"
    if name.endswith("_fric"):
        return "leaf_friction"
    if name == "drive_speed":
        return "drive"
    return "other_actuators"


def _spring_law(lay, fz_prev):
    """(1 − u, slip damping) of the load-scaled springs per row from the previous row's vertical
    tire forces (:func:`truckride.truck.tires.lateral_update`, as the hook computes them)."""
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
    """Energy stored in one state [J]: kinetic in the travelling frame (the road frame left out),
    gravity and joint/tendon springs (``mj_energyPos``), the tires' ½ k δ² (δ ≥ 0) and the
    load-scaled springs' energy (given)."""
    import mujoco

    lay = EnergyLayout.of(setup)
    m = setup.model
    d = mujoco.MjData(m)
    d.qpos[lay.jnt_qpos] = q
    vp = np.zeros(m.nv)
    vp[lay.jnt_dof] = v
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


class EnergyAudit:
    """Accumulates the balance over a run's records, whole or chunk by chunk (:meth:`add`), and
    gives the ``energy`` block (:meth:`result`).

    Parameters
    ----------
    setup : truckride.truck.setup.TruckSetup
        With the energy sensors (a rolling truck); else :meth:`result` is None.
    """

    def __init__(self, setup):
        self.setup = setup
        self.layout = EnergyLayout.of(setup)
        self.terms: dict[str, float] = {}
        self._prev = None  # the last row (sensordata, qfrc_constraint, road) and its road
        self._first = None
        self.rows = 0

    def add(self, k0: int, rec) -> None:
        """Rows k0 … of a :class:`~truckride.truck.record.RunRecord` (consecutive chunks of one run)."""
        lay = self.layout
        if lay is None:
            return
        sd, road = rec.sensordata, rec.road
        qc = rec.qfrc_constraint
        if qc is None:
            qc = np.full((sd.shape[0], self.setup.model.nv), np.nan)
        fz = sd[:, lay.f_adr[lay.tire_act]]
        if k0 == 0:  # row 0 is the equilibrium before the first step (row 1 holds the same state)
            self._carry = (road[0], fz[0])
            sd, road, qc, fz = sd[1:], road[1:], qc[1:], fz[1:]
        if not sd.shape[0]:
            return
        # per row: the road under the tires and the vertical loads the hooks scaled the springs
        # with — both the previous instant's (written after the previous period)
        z_prev, fz_prev = self._carry
        z_used = np.concatenate([z_prev[None], road[:-1]])
        fz_used = np.concatenate([fz_prev[None], fz[:-1]])
        self._carry = (road[-1], fz[-1])
        if self._prev is not None:
            psd, pqc, pz, pf = self._prev
            sd, qc = np.concatenate([psd[None], sd]), np.concatenate([pqc[None], qc])
            z_used, fz_used = np.concatenate([pz[None], z_used]), np.concatenate([pf[None], fz_used])
        if self._first is None:
            self._first = self._state(sd[0], z_used[0], fz_used[0])
        self._integrate(sd, qc, z_used, fz_used)
        self._prev = (sd[-1], qc[-1], z_used[-1], fz_used[-1])

    def _state(self, row, z, fz_prev):
        lay = self.layout
        q, v = row[lay.q_adr], row[lay.v_adr]
        L = row[lay.al_adr]
        defl = z + lay.tire_r0 - L[lay.tire_act]
        e_spring = 0.0
        if lay.spring_act.size:
            r, _ = _spring_law(lay, np.atleast_2d(fz_prev))
            K, Ls, _ = _spring_state(lay, r[0], L[lay.spring_act])
            e_spring = float(np.sum(0.5 * K * (L[lay.spring_act] - Ls) ** 2))
        return stored_energy(self.setup, q, v, defl, e_spring)

    def _add(self, key, value):
        self.terms[key] = self.terms.get(key, 0.0) + float(value)

    def _integrate(self, sd, qc, z_used, fz_used):
        """Steps between consecutive rows of ``sd`` (force of the first row, trapezoid velocity)."""
        lay = self.layout
        n = sd.shape[0] - 1
        if n < 1:
            return
        self.rows += n
        h = lay.h
        a, b = slice(0, n), slice(1, n + 1)
        v = sd[:, lay.v_adr]  # per joint = per dof (1-dof joints)
        vd = np.zeros((n + 1, self.setup.model.nv))
        vd[:, lay.jnt_dof] = v
        w = np.zeros_like(vd)  # the frame velocity of each dof
        w[:, lay.root_dof] = lay.speed
        w[:, lay.road_dof] = vd[:, lay.road_dof]
        vp = vd - w
        vbar = 0.5 * (vp[a] + vp[b])
        # joint damping (declared; the load-scaled patches' from their law), implicit with one step a period
        D = np.broadcast_to(lay.dof_damping, (n, vd.shape[1])).copy()
        F = sd[:, lay.f_adr]
        fz = F[:, lay.tire_act]
        if lay.spring_act.size:
            r_all, c_all = _spring_law(lay, fz_used)  # rows 0 … n
            has = lay.spring_dof >= 0
            D[:, lay.spring_dof[has]] = c_all[:n, has]
        if lay.implicit:
            p_damp = D * vp[b] * vbar
        else:
            p_damp = D * 0.5 * (vp[a] ** 2 + vp[b] ** 2)
        self._add("joint_damping", h * p_damp.sum())
        # tendon damping (explicit)
        if lay.tv_adr.size:
            tv = sd[:, lay.tv_adr]
            self._add("tendon_damping", h * np.sum(lay.ten_c * tv[a] * 0.5 * (tv[a] + tv[b])))
        # constraints: friction losses, limits
        if np.isfinite(qc).all():
            self._add("friction_and_stops", -h * np.sum(qc[a] * vbar))
        else:
            self._add("friction_and_stops", np.nan)
        # actuators
        Lv = sd[:, lay.av_adr]
        L = sd[:, lay.al_adr]
        # tires: the road end jumps by Δz_r at each instant; spring part k δ̄ Δz_r (δ̄ the mean of the
        # rows' deflections: with the step's hub work F v̄ h the tire's ledger then closes exactly),
        # damper part F_d Δz_r with F_d = F − k δ the damper force of the step; dissipation
        # F_d (Δz_r − v̄_h h) (the road's own displacement: a wrong road velocity in the controls
        # shows as a negative dissipation)
        t = lay.tire_act
        dz = z_used[b] - z_used[a]
        Ft = fz[a]
        defl = z_used + lay.tire_r0 - L[:, t]
        contact = Ft > 0
        Fd = np.where(contact, Ft - lay.tire_k * defl[a], 0.0)
        if lay.nsub == 1:
            after = defl[b]
        else:  # the jump comes one step after the row: the deflection just after it, hub extrapolated
            after = z_used[b] + lay.tire_r0 - L[a][:, t] - lay.step * Lv[a][:, t]
        Fs = np.where(contact, lay.tire_k * 0.5 * (defl[a] + after), 0.0)
        vh = Lv[:, t]
        self._add("road_tires", np.sum((Fs + Fd) * dz))
        self._add("tires", np.sum(Fd * (dz - h * 0.5 * (vh[a] + vh[b]))))
        # load-scaled springs: damping, and the stiffness changes at the instants (the hooks' work)
        if lay.spring_act.size:
            s = lay.spring_act
            K, Ls, C = _spring_state(lay, r_all, L[:, s])
            Lvs = Lv[:, s]
            self._add("tire_springs", h * np.sum(C[a] * Lvs[a] * 0.5 * (Lvs[a] + Lvs[b])))
            Ls_next = L[b][:, s]
            e_new = 0.5 * K[b] * (Ls_next - Ls[b]) ** 2
            e_old = 0.5 * K[a] * (Ls_next - Ls[a]) ** 2
            self._add("load_scaling", np.sum(e_new - e_old))
        # road forces and the other actuators: measured power in the travelling frame
        shift = w[:, lay.root_dof] if lay.root_dof.size else np.zeros((n + 1, 0))
        if lay.road_act.size:
            ra = lay.road_act
            lv = 0.5 * (Lv[a][:, ra] + Lv[b][:, ra]) - 0.5 * (shift[a] + shift[b]) @ lay.moment[ra].T
            self._add("road_forces", h * np.sum(F[a][:, ra] * lv))
        if lay.other_act.size:
            oa = lay.other_act
            lv = 0.5 * (Lv[a][:, oa] + Lv[b][:, oa]) - 0.5 * (shift[a] + shift[b]) @ lay.moment[oa].T
            p = -h * np.sum(F[a][:, oa] * lv, axis=0)
            for kind, val in zip(lay.other_kind, p, strict=True):
                self._add(kind, val)

    def result(self) -> dict | None:
        """The ``energy`` block: road input, dissipated, stored change, balance error and the terms."""
        lay = self.layout
        if lay is None or self._first is None or self.rows < 1:
            return None
        sd, _, z, f = self._prev
        last = self._state(sd, z, f)
        first = self._first
        t = self.terms
        road = t.get("road_tires", 0.0) + t.get("road_forces", 0.0)
        loads = t.get("load_scaling", 0.0)
        diss_keys = ["joint_damping", "tendon_damping", "friction_and_stops", "tires", "tire_springs", "dampers",
                     "leaf_friction", "drive", "other_actuators"]
        diss = {k: t[k] for k in diss_keys if k in t}
        dissipated = float(sum(diss.values()))
        stored = last["total"] - first["total"]
        resid = road + loads - dissipated - stored
        err = resid / road if road != 0 else float("nan")
        sources = sorted(k for k, val in diss.items() if val < 0 and k != "other_actuators")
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
