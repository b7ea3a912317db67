"""The compiled engine: one truck with its semi-active ECU stepped without Python per period.

The Python loop (:mod:`~truckride.truck.engines.loop`) pays per control period for a ``mj_step``
call, the measurement views, the plugin and the record copies — with the ECU, more than MuJoCo's
own step.  Here the whole period runs in one `numba <https://numba.pydata.org>`_ function:
``mj_step`` is called straight from ``libmujoco`` (the same C function the Python binding calls,
on the same ``mjModel``/``mjData``), the scheduled tire controls are written, the plugin's ECU is
evaluated by :func:`truckride.control.compiled.ecu_period`'s kernel (the transcription of the
Python laws, :func:`~truckride.control.compiled.pack_plugin`), its forces written to the damper
actuators, and the sensors and ``qfrc_constraint`` recorded — in the Python loop's order, so the
``sensordata`` rows equal the loop's (bit for bit for the memoryless laws; the H∞ products to
~1e-11, ``tests/truck/test_truck_engines.py``).

Stability is tested every 10 periods inside the kernel (MuJoCo's bad-state warnings, a non-finite
or runaway velocity); the run then stops and :meth:`TruckSetup.check_stable` raises the same
error as the loop.  The leaves' friction comes from ``qfrc_constraint`` as in the rollout engine.

What the kernel cannot do (a plugin without a compiled form, live road sampling) is refused by
:func:`compiled_plugin` with the reason; :meth:`TruckSimulation.run` then takes the Python loop.
"""

from __future__ import annotations

import os

import numpy as np

from truckride.errors import InputError, UnstableSimulationError
from truckride.truck.record import RunRecord
from truckride.truck.setup import VELOCITY_LIMIT, TireSchedule

__all__ = ["run_compiled", "run_compiled_fleet", "compiled_plugin", "available"]


def _load_mujoco_symbols() -> bool:
    """Make ``libmujoco``'s symbols visible to numba's linker (once per process)."""
    import llvmlite.binding as llvm
    import mujoco

    here = os.path.dirname(mujoco.__file__)
    libs = sorted(f for f in os.listdir(here) if f.startswith("libmujoco.so"))
    if not libs:  # pragma: no cover - every mujoco wheel ships it
        return False
    llvm.load_library_permanently(os.path.join(here, libs[0]))
    return True


try:
    from numba import njit, types

    _OK = _load_mujoco_symbols()
    _mj_step = types.ExternalFunction("mj_step", types.void(types.intp, types.intp))
except ImportError:  # pragma: no cover - numba is a dependency
    _OK = False

if _OK:
    from numba import carray
    from numba.extending import intrinsic

    from truckride.control.compiled import _ecu_kernel
    from truckride.truck.leaf_friction import fancher_update
    from truckride.truck.tires import lateral_update, slide_patches

    _fancher = njit(cache=True, nogil=True)(fancher_update)
    _lateral = njit(cache=True, nogil=True)(lateral_update)
    _slide = njit(cache=True, nogil=True)(slide_patches)

    @njit(cache=True, nogil=True)
    def lateral_hook(afrc, ctrl, dof_damping, alen, qpos, idx, par):
        """One truck's lateral tire update of a period in one call (the Python engines' hook,
        :meth:`TruckSetup.lateral_step`; the kernels inline the same two functions):
        :func:`~truckride.truck.tires.lateral_update`, the controls and the patch damping written,
        :func:`~truckride.truck.tires.slide_patches`.  ``idx`` rows: vertical tire actuators, lateral
        actuators, patch dofs, patch qpos addresses; ``par`` rows: F_z0, slip damping, its floor,
        deflection limit, and the scratch u, c (few arguments: numba's dispatch costs per argument)."""
        n = idx.shape[1]
        fz = np.empty(n)
        for i in range(n):
            fz[i] = afrc[idx[0, i]]
        _lateral(fz, par[0], par[1], par[2], par[4], par[5])
        for i in range(n):
            ctrl[idx[1, i]] = par[4, i]
            if idx[2, i] >= 0:
                dof_damping[idx[2, i]] = par[5, i]
        _slide(alen, idx[1], idx[3], par[3], qpos)

    @njit(cache=True, nogil=True)
    def fancher_hook(ten_length, qvel, lcoef, h, leaf_ids, L0, g, dp, dn, fc0, kw, beta, ctrl, fric_act):
        """One truck's Fancher leaves after a physics step in one call (the Python engines' hook,
        :meth:`TruckSetup.fancher_step`, and the compiled and fleet kernels'): compression from ``L0``,
        :func:`~truckride.truck.leaf_friction.fancher_update`, the motors' controls.

        ``ten_length`` after ``mj_step`` is still the step's starting length (MuJoCo computes it
        before the position update); the leaves' length in the new state is that plus
        h Σ_j c_j q̇_j (``lcoef`` the fixed tendons' joint coefficients, ``qvel`` the new velocity:
        Euler moves q by h q̇ exactly), so the friction acts on the state it was computed from, not
        one step late (the lag cost the seat's fore-aft a_w 0.14 % at 1 ms)."""
        for i in range(leaf_ids.shape[0]):
            dl = 0.0
            for j in range(qvel.shape[0]):
                dl += lcoef[i, j] * qvel[j]
            dn[i] = ten_length[leaf_ids[i]] + h * dl - L0[i]
        _fancher(g, dp, dn, fc0, kw, beta, g)
        for i in range(leaf_ids.shape[0]):
            dp[i] = dn[i]
            ctrl[fric_act[i]] = -g[i]

    def _pointer_intrinsic(elem, doc):
        """An intrinsic turning an address (int) into a pointer to ``elem`` (``carray`` then views it)."""

        def ptr(typingctx, addr):
            ptype = types.CPointer(elem)

            def codegen(context, builder, signature, args):
                return builder.inttoptr(args[0], context.get_value_type(ptype))

            return ptype(types.intp), codegen

        ptr.__doc__ = doc
        return intrinsic(ptr)

    #: each truck's mjData arrays (sensordata, ctrl, qvel, qfrc_constraint) and warning counters
    _f64_ptr = _pointer_intrinsic(types.float64, "An address as a ``double*``.")
    _i32_ptr = _pointer_intrinsic(types.int32, "An address as an ``int*``.")

    @njit(cache=True, nogil=True, inline="always")
    def _corner_inputs(sd, static, c, defl_adr, vel_adr, bw_adr):
        """Corner ``c``'s ECU inputs from a truck's sensordata ``sd`` and its static row: leaf
        compression from static and its rate, dynamic body and wheel z acceleration, body z velocity
        (address −1: no such sensor, 0)."""
        de = sd[defl_adr[c]] - static[defl_adr[c]]
        ra = sd[vel_adr[c]]
        ba = sd[bw_adr[0, c]] - static[bw_adr[0, c]] if bw_adr[0, c] >= 0 else 0.0
        wa = sd[bw_adr[1, c]] - static[bw_adr[1, c]] if bw_adr[1, c] >= 0 else 0.0
        vt = sd[bw_adr[2, c]] if bw_adr[2, c] >= 0 else 0.0
        return de, ra, ba, wa, vt

    @njit(cache=True, nogil=True)
    def _fleet_periods(trucks, fidx, mptr, dptr, k_from, k_to, k0, nsub, adr, sizes, warn_ids, free_dofs, vlimit, U,
                       tire_act, damp_act, plug, fl_truck, fl_corner, defl_adr, vel_adr, bw_adr, static, noise, rec_sd,
                       rec_qc, rec_damp, rec_fdel, rec_clip,
                       icfg, fcfg, sig, term_kind, term_p0, term_s0, term_ns, term_w, corner_t0, corner_nt, P, S,
                       damper_kind, c_lo, c_hi, c_passive, sens, dbuf, vbuf, head, f_out, f_del, clipped, scratch,
                       lat_idx, lat_par, damp_adr,
                       fan, leaf_ids, lcoef, hstep, L0, fan_g, fan_d, fc0, kw, beta, fric_act, rec_fric):
        """Periods ``k_from … k_to`` of the trucks ``trucks`` (their flat corners ``fidx``), without the
        GIL: disjoint truck sets run in parallel threads.  ``adr[t]``: addresses of truck t's sensordata,
        ctrl, qvel, qfrc_constraint, warning counters, actuator_force, actuator_length, qpos and
        ten_length; ``sizes``: nsensordata, nu, nv, number of warning kinds, stride of the counters
        [int32], nq, ntendon.  ``plug`` False: passive (the ECU is not called).  ``lat_idx``
        (non-empty; ``lat_par[t]`` truck t's :meth:`TruckSetup.lateral_pack`): the lateral tires' load
        dependence after every period (:func:`lateral_hook`, the patch damping written into truck t's
        model's dof_damping at ``damp_adr[t]``).  ``fan``: Fancher leaves, each truck's friction state ``fan_g[t]``,
        ``fan_d[t]`` updated after every step from its tendon lengths and recorded in ``rec_fric``,
        as :func:`_periods` does.  Returns
        ``truck * (k_to + 1) + period`` of the first failed stability test, or −1."""
        nsd, nu, nv, nq = sizes[0], sizes[1], sizes[2], sizes[5]
        nf = fl_truck.shape[0]
        ncl = leaf_ids.shape[0]
        fan_dn = np.zeros(ncl)
        ntl = sizes[6]
        ba = np.zeros(nf)
        wa = np.zeros(nf)
        vt = np.zeros(nf)
        de = np.zeros(nf)
        ra = np.zeros(nf)
        for kk in range(k_from, k_to + 1):
            j = kk - k0
            for t in trucks:
                ctrl = carray(_f64_ptr(adr[t, 1]), (nu,))
                for _ in range(nsub):
                    _mj_step(mptr[t], dptr[t])
                    if fan:
                        fancher_hook(carray(_f64_ptr(adr[t, 8]), (ntl,)), carray(_f64_ptr(adr[t, 2]), (nv,)),
                                     lcoef, hstep, leaf_ids, L0[t], fan_g[t], fan_d[t], fan_dn, fc0[t], kw[t], beta[t],
                                     ctrl, fric_act)
                if fan:
                    for i in range(ncl):
                        rec_fric[t, j, i] = -fan_g[t, i]
                if lat_idx.shape[1]:
                    lateral_hook(carray(_f64_ptr(adr[t, 5]), (nu,)), ctrl, carray(_f64_ptr(damp_adr[t]), (nv,)),
                                 carray(_f64_ptr(adr[t, 6]), (nu,)), carray(_f64_ptr(adr[t, 7]), (nq,)), lat_idx,
                                 lat_par[t])
                for i in range(tire_act.shape[0]):
                    ctrl[tire_act[i]] = U[t, j, i]
            if plug:
                for f in fidx:
                    t = fl_truck[f]
                    sd = carray(_f64_ptr(adr[t, 0]), (nsd,))
                    de[f], ra[f], ba[f], wa[f], vt[f] = _corner_inputs(sd, static[t], fl_corner[f], defl_adr,
                                                                       vel_adr, bw_adr)
                _ecu_kernel(fidx, ba, wa, de, ra, vt, noise[kk - k_from], icfg, fcfg, sig, term_kind, term_p0,
                            term_s0, term_ns, term_w, corner_t0, corner_nt, P, S, damper_kind, c_lo, c_hi,
                            c_passive, sens, dbuf, vbuf, head, f_out, f_del, clipped, scratch)
                for f in fidx:
                    t, c = fl_truck[f], fl_corner[f]
                    ctrl = carray(_f64_ptr(adr[t, 1]), (nu,))
                    ctrl[damp_act[c]] = f_out[f]
                    rec_damp[t, j, c] = f_out[f]
                    rec_fdel[t, j, c] = f_del[f]
                    rec_clip[t, j, c] = clipped[f]
            for t in trucks:
                sd = carray(_f64_ptr(adr[t, 0]), (nsd,))
                for i in range(nsd):
                    rec_sd[t, j, i] = sd[i]
                qc = carray(_f64_ptr(adr[t, 3]), (nv,))
                for i in range(nv):
                    rec_qc[t, j, i] = qc[i]
            if (kk - k_from) % 10 == 9 or kk == k_to:
                for t in trucks:
                    qv = carray(_f64_ptr(adr[t, 2]), (nv,))
                    wn = carray(_i32_ptr(adr[t, 4]), (sizes[3] * sizes[4],))
                    bad = False
                    for w in warn_ids:
                        if wn[w * sizes[4]] != 0:
                            bad = True
                    for i in free_dofs:
                        if not abs(qv[i]) <= vlimit:
                            bad = True
                    if bad:
                        return t * (k_to + 1) + kk
        return -1

    @njit(cache=True)
    def _periods(mptr, dptr, k_from, k_to, k0, nsub, sd, ctrl, qvel, qpos, qfrc, warn, warn_ids, free_dofs, vlimit,
                 U, tire_act, damp_act, plug, defl_adr, vel_adr, static, bw_adr, noise,
                 rec_sd, rec_qc, rec_damp, rec_fdel, rec_clip, every, trace,
                 icfg, fcfg, sig, term_kind, term_p0, term_s0, term_ns, term_w, corner_t0, corner_nt, P, S,
                 damper_kind, c_lo, c_hi, c_passive, sens, dbuf, vbuf, head, f_out, f_del, clipped, scratch,
                 fan, ten_len, leaf_ids, lcoef, hstep, L0, fan_g, fan_d, fan_dn, fc0, kw, beta, fric_act, rec_fric,
                 afrc, alen, dof_damping, lat_idx, lat_par):
        """Periods ``k_from … k_to`` (buffer rows ``k − k0``); the period that failed the stability
        test, or −1.  ``fan``: Fancher leaves, their friction updated after every step
        (:func:`truckride.truck.leaf_friction.fancher_update`) and recorded in ``rec_fric``;
        ``lat_idx``/``lat_par`` (:meth:`TruckSetup.lateral_pack`, non-empty): the lateral tires'
        load dependence after every period (:func:`lateral_hook`: the springs' controls, the rolling
        tires' patch damping in the model's ``dof_damping``, the friction limit)."""
        nc = damp_act.shape[0]
        idx = np.arange(nc)
        ba = np.zeros(nc)
        wa = np.zeros(nc)
        vt = np.zeros(nc)
        de = np.zeros(nc)
        ra = np.zeros(nc)
        for kk in range(k_from, k_to + 1):
            j = kk - k0
            for _ in range(nsub):
                _mj_step(mptr, dptr)
                if fan:
                    fancher_hook(ten_len, qvel, lcoef, hstep, leaf_ids, L0, fan_g, fan_d, fan_dn, fc0, kw, beta,
                                 ctrl, fric_act)
            if fan:
                for i in range(nc):
                    rec_fric[j, i] = -fan_g[i]
            if lat_idx.shape[1]:
                lateral_hook(afrc, ctrl, dof_damping, alen, qpos, lat_idx, lat_par)
            for i in range(tire_act.shape[0]):
                ctrl[tire_act[i]] = U[j, i]
            if plug:
                for i in range(nc):
                    de[i], ra[i], ba[i], wa[i], vt[i] = _corner_inputs(sd, static, i, defl_adr, vel_adr, bw_adr)
                _ecu_kernel(idx, ba, wa, de, ra, vt, noise[kk - k_from], icfg, fcfg, sig, term_kind, term_p0,
                            term_s0, term_ns, term_w, corner_t0, corner_nt, P, S, damper_kind, c_lo, c_hi,
                            c_passive, sens, dbuf, vbuf, head, f_out, f_del, clipped, scratch)
                for i in range(nc):
                    ctrl[damp_act[i]] = f_out[i]
                    rec_damp[j, i] = f_out[i]
                    rec_fdel[j, i] = f_del[i]
                    rec_clip[j, i] = clipped[i]
            for i in range(sd.shape[0]):
                rec_sd[j, i] = sd[i]
            for i in range(qfrc.shape[0]):
                rec_qc[j, i] = qfrc[i]
            if every > 0 and kk % every == 0:
                for i in range(qpos.shape[0]):
                    trace[kk // every, i] = qpos[i]
            if (kk - k_from) % 10 == 9 or kk == k_to:
                bad = False
                for w in warn_ids:
                    if warn[w] != 0:
                        bad = True
                for i in free_dofs:
                    if not abs(qvel[i]) <= vlimit:  # `not <=` catches NaN
                        bad = True
                if bad:
                    return kk
        return -1


def _lateral_args(setup, d):
    """The kernel's lateral-tire arguments: actuator_force, actuator_length and the model's
    dof_damping views, and :meth:`TruckSetup.lateral_pack` (empty without lateral freedom)."""
    return (d.actuator_force, d.actuator_length, setup.model.dof_damping, *setup.lateral_pack())


def available() -> bool:
    """Whether the compiled engine can run here (numba and libmujoco's symbols)."""
    return bool(_OK)


def compiled_plugin(plugin):
    """``(CompiledECU, None)`` for a plugin the kernel transcribes, else ``(None, reason)``.

    The plugin must be reset (:meth:`reset` with the truck's :class:`PluginInfo`) before packing;
    ``None`` (passive) packs to ``(None, None)``.
    """
    if plugin is None:
        return None, None
    if not _OK:
        return None, "numba is not installed"
    if getattr(plugin, "compiled", True) is False:
        return None, "the plugin asks for its Python ECUs (compiled=False)"
    packed = getattr(plugin, "_cpl", None)  # packed by the plugin's own reset (SemiActivePlugin)
    if packed is not None:
        return packed[0], None
    from truckride.control.compiled import NotCompilable, pack_plugin

    try:
        return pack_plugin(plugin), None
    except NotCompilable as exc:
        return None, str(exc)


def run_compiled(setup, duration=None, plugin=None, *, trace_rate: float | None = None, on_chunk=None,
                 keep: bool = True, chunk_periods: int = 10000) -> RunRecord | None:
    """Integrate ``duration`` [s] with ``plugin``'s ECU compiled into the loop (see the module notes).

    Parameters and return as :func:`~truckride.truck.engines.loop.run_loop` (scheduled road only).

    Raises
    ------
    InputError
        The plugin has no compiled form (the message says why), or numba is missing.
    UnstableSimulationError
        As the loop.
    """
    from truckride.truck.engines.rollout import friction_from_qfrc
    from truckride.truck.plugin import PluginInfo

    if not _OK:
        raise InputError("engine 'compiled' needs numba (pip install numba); use engine 'python-loop'")
    T, n = setup.n_periods(duration)
    m, d = setup.model, setup.data
    every = setup.trace_every(trace_rate)
    setup.reset()
    nc = len(setup.corners)
    cpl = None
    if plugin is not None:
        if hasattr(plugin, "reset"):
            plugin.reset(PluginInfo(list(setup.corners), setup.control_period, setup.speed, setup.params))
        cpl, why = compiled_plugin(plugin)
        if cpl is None:
            raise InputError(f"engine 'compiled' cannot run this plugin: {why}; use engine 'python-loop'")
    C = n + 1 if keep else max(1, min(int(chunk_periods), n + 1))
    sd = d.sensordata
    rec_sd = np.empty((C, sd.size))
    rec_qc = np.zeros((C, m.nv))
    rec_damp = np.zeros((C, nc))
    rec_fdel = np.zeros((C, nc))
    rec_clip = np.zeros((C, nc), dtype=np.bool_)
    sched = TireSchedule(setup, n, None if keep else C)
    hub_blk, road_blk, U = sched.rows(0, C)
    act = np.ascontiguousarray(setup.sched_act, dtype=np.intp)
    d.ctrl[act] = U[0]
    trace = np.empty((n // every + 1 if every else 1, m.nq))
    if every:
        trace[0] = d.qpos
    rec_sd[0] = sd
    rec_qc[0] = d.qfrc_constraint
    bwa = np.stack([setup.body_z_adr, setup.wheel_z_adr, setup.body_vz_adr]).astype(np.intp)
    if cpl is None:  # passive: an empty ECU the kernel never calls
        from truckride.control.compiled import empty_ecu

        cpl = empty_ecu(nc)
        plug = False
    else:
        plug = True
    out = cpl.outputs()
    log = getattr(plugin, "log", None) if getattr(plugin, "keep_log", False) else None
    dt = setup.control_period
    args_fixed = (int(m._address), int(d._address))
    views = (sd, d.ctrl, d.qvel, d.qpos, d.qfrc_constraint, d.warning.number, np.array(setup.warn_ids, np.intp),
             np.ascontiguousarray(setup.free_dofs, dtype=np.intp), float(VELOCITY_LIMIT))
    ecu = (cpl.icfg, cpl.fcfg, cpl.sig, cpl.term_kind, cpl.term_p0, cpl.term_s0, cpl.term_ns, cpl.term_w,
           cpl.corner_t0, cpl.corner_nt, cpl.P, cpl.S, cpl.damper_kind, cpl.c_lo, cpl.c_hi, cpl.c_passive,
           cpl.sens, cpl.dbuf, cpl.vbuf, cpl.head, out["f_out"], out["f_del"], out["clipped"], out["scratch"])
    defl_adr = np.ascontiguousarray(setup.defl_adr, dtype=np.intp)
    vel_adr = np.ascontiguousarray(setup.vel_adr, dtype=np.intp)
    damp_act = np.ascontiguousarray(setup.damper_act, dtype=np.intp)
    static = np.ascontiguousarray(setup.static_sensordata, dtype=float)  # = _static_defl at the leaves
    fan = setup.fancher is not None
    rec_fric = np.zeros((C, nc))
    if fan:
        fc0, kw, beta = (np.ascontiguousarray(a, dtype=float) for a in setup.fancher)
        leaf_ids = np.ascontiguousarray(setup.leaf_ids, dtype=np.intp)
        L0 = d.ten_length[leaf_ids].copy()  # compression from the equilibrium
        fric_act = np.ascontiguousarray(setup.fric_act, dtype=np.intp)
    else:
        fc0 = kw = beta = L0 = np.zeros(nc)
        leaf_ids = fric_act = np.zeros(nc, dtype=np.intp)
    lcoef, hstep = setup.leaf_lag if fan else (np.zeros((nc, m.nv)), 0.0)
    fan_args = (fan, d.ten_length, leaf_ids, lcoef, hstep, L0, np.zeros(nc), np.zeros(nc), np.zeros(nc), fc0, kw, beta,
                fric_act, rec_fric, *_lateral_args(setup, d))

    def flush(k0, rows):
        fric = rec_fric[:rows].copy() if fan else friction_from_qfrc(setup, rec_qc[:rows])
        part = RunRecord(rec_sd[:rows], fric, rec_damp[:rows], road_blk[:rows], hub_blk[:rows], "compiled",
                         rec_qc[:rows] if keep else rec_qc[:rows].copy())
        if k0 + rows - 1 == n:  # the last rows: the state after the last step (the energy balance's end)
            part.final_state = (d.qpos.copy(), d.qvel.copy())
        if log is not None and plug:
            r0 = 1 if k0 == 0 else 0  # the equilibrium row is not a control instant
            # one row per period, as the Python ECU logs them: rows of fresh block copies (a per-row
            # loop of copies cost 10 % of a 10 s drive with the ECU)
            log["t"].extend([(k0 + j) * dt for j in range(r0, rows)])
            log["f_delivered"].extend(rec_fdel[r0:rows].copy())
            log["v_ext"].extend(-rec_sd[r0:rows][:, setup.vel_adr])
            log["clipped"].extend(rec_clip[r0:rows].copy())
        if on_chunk is not None:
            on_chunk(k0, part)
        return part

    k0 = 0
    if not keep:
        flush(0, 1)
        k0 = 1
        hub_blk, road_blk, U = sched.rows(k0, k0 + C)
        rec_damp[:] = 0.0
        rec_fric[:] = 0.0
    k = 1
    while k <= n:
        stop = min(n, k0 + C - 1)
        noise = cpl.draw_noise(stop - k + 1) if plug else np.zeros((1, 4, nc))  # period k's draw first
        Uc = np.ascontiguousarray(U)
        failed = _periods(*args_fixed, k, stop, k0, setup.nsub, *views, Uc, act, damp_act, plug, defl_adr, vel_adr,
                          static, bwa, noise, rec_sd, rec_qc,
                          rec_damp, rec_fdel, rec_clip, int(every), trace, *ecu, *fan_args)
        if failed >= 0:
            setup.check_stable()
            raise UnstableSimulationError(f"MuJoCo truck went unstable by t = {failed * dt:.4g} s; "
                                          "reduce the time step or check the parameters")
        k = stop + 1
        if not keep and (k - k0 == C or k > n):
            flush(k0, k - k0)
            k0 = k
            if k <= n:
                hub_blk, road_blk, U = sched.rows(k0, k0 + C)
            rec_damp[:] = 0.0
    setup.qpos_trace = trace if every else None
    if not keep:
        return None
    return flush(0, n + 1)


def run_compiled_fleet(setups, plugin, n: int, tables, *, nthread: int = 2):
    """The batch engine's plugin runs compiled: per period every truck's steps, then the ECU kernel
    over its corners (axle-major, as the Python batch loop calls the plugin), in one numba loop —
    the fleet split into ``nthread`` groups of trucks, each group's loop in its own thread without
    the GIL (the corners' ECUs are independent, so the split changes no number).  ``tables``: each set-up's (hub x, road z, tire controls) of
    instants 0 … n, each set-up at its equilibrium (:meth:`TruckSetup.reset`).  Returns the records
    (sensordata, qfrc_constraint, damper force, and the Fancher leaves' friction or None), each
    (n_trucks, n + 1, ·).

    Raises
    ------
    InputError
        The plugin has no compiled form (:func:`compiled_plugin`).
    UnstableSimulationError
        Which run went unstable, and when.
    """
    from concurrent.futures import ThreadPoolExecutor

    from truckride.truck.engines.batch import _Fleet
    from truckride.truck.plugin import PluginInfo

    s0 = setups[0]
    ns, nc = len(setups), len(s0.corners)
    fleet = _Fleet(setups)
    if plugin is None:  # passive (trucks the batch rollout cannot step: lateral tires)
        from truckride.control.compiled import empty_ecu

        cpl = empty_ecu(ns * nc)
    else:
        if hasattr(plugin, "reset"):
            plugin.reset(PluginInfo(list(fleet.names), s0.control_period, s0.speed, s0.params, n_trucks=ns))
        cpl, why = compiled_plugin(plugin)
        if cpl is None:
            raise InputError(f"the compiled fleet loop cannot run this plugin: {why}")
    m0 = s0.model
    nsd, nu, nv = m0.nsensordata, m0.nu, m0.nv
    mptr = np.array([int(s.model._address) for s in setups], dtype=np.intp)
    dptr = np.array([int(s.data._address) for s in setups], dtype=np.intp)
    adr = np.array([[s.data.sensordata.ctypes.data, s.data.ctrl.ctypes.data, s.data.qvel.ctypes.data,
                     s.data.qfrc_constraint.ctypes.data, s.data.warning.number.ctypes.data,
                     s.data.actuator_force.ctypes.data, s.data.actuator_length.ctypes.data,
                     s.data.qpos.ctypes.data, s.data.ten_length.ctypes.data] for s in setups], dtype=np.intp)
    U = np.ascontiguousarray(np.stack([t[2] for t in tables]))  # (ns, n + 1, nc)
    tire_act = np.ascontiguousarray(s0.sched_act, dtype=np.intp)
    for s, u in zip(setups, U, strict=True):
        s.data.ctrl[tire_act] = u[0]
    static = np.ascontiguousarray([s.static_sensordata for s in setups])
    bwa = np.stack([s0.body_z_adr, s0.wheel_z_adr, s0.body_vz_adr]).astype(np.intp)
    rec_sd = np.empty((ns, n + 1, nsd))
    rec_qc = np.zeros((ns, n + 1, nv))
    rec_damp = np.zeros((ns, n + 1, nc))
    rec_fdel = np.zeros((ns, n + 1, nc))
    rec_clip = np.zeros((ns, n + 1, nc), dtype=np.bool_)
    for i, s in enumerate(setups):
        rec_sd[i, 0] = s.data.sensordata
        rec_qc[i, 0] = s.data.qfrc_constraint
    out = cpl.outputs()
    ecu = (cpl.icfg, cpl.fcfg, cpl.sig, cpl.term_kind, cpl.term_p0, cpl.term_s0, cpl.term_ns, cpl.term_w,
           cpl.corner_t0, cpl.corner_nt, cpl.P, cpl.S, cpl.damper_kind, cpl.c_lo, cpl.c_hi, cpl.c_passive,
           cpl.sens, cpl.dbuf, cpl.vbuf, cpl.head, out["f_out"], out["f_del"], out["clipped"], out["scratch"])
    fixed = (mptr, dptr)
    wnum = s0.data.warning.number  # a strided view into mjData's warning structs (lastinfo, number)
    rest = (s0.nsub, adr, np.array([nsd, nu, nv, wnum.shape[0], wnum.strides[0] // 4, m0.nq, m0.ntendon],
                                   dtype=np.intp),
            np.array(s0.warn_ids, np.intp),
            np.ascontiguousarray(s0.free_dofs, dtype=np.intp), float(VELOCITY_LIMIT), U, tire_act,
            np.ascontiguousarray(s0.damper_act, dtype=np.intp), plugin is not None, fleet.truck, fleet.corner,
            np.ascontiguousarray(s0.defl_adr, dtype=np.intp), np.ascontiguousarray(s0.vel_adr, dtype=np.intp), bwa,
            static)
    f = np.ascontiguousarray
    lat = (s0.lateral_pack()[0], f([s.lateral_pack()[1] for s in setups]),
           np.array([s.model.dof_damping.ctypes.data for s in setups], dtype=np.intp))
    fan = s0.fancher is not None
    rec_fric = np.zeros((ns, n + 1, nc))
    if fan:  # each truck's law constants and friction state (compression from its equilibrium)
        fan_c = [f(np.stack([s.fancher[k] for s in setups])) for k in range(3)]
        L0 = f([s.data.ten_length[s.leaf_ids] for s in setups])
        fan_args = (True, f(s0.leaf_ids, dtype=np.intp), *s0.leaf_lag, L0, np.zeros((ns, nc)), np.zeros((ns, nc)),
                    *fan_c, f(s0.fric_act, dtype=np.intp), rec_fric)
    else:
        z = np.zeros((ns, 0))
        fan_args = (False, np.zeros(0, np.intp), np.zeros((0, m0.nv)), 0.0, z, z.copy(), z.copy(), z.copy(), z.copy(),
                    z.copy(), np.zeros(0, np.intp), rec_fric)
    # trucks split into nthread groups, each with its own flat corners and delay-line head: the
    # groups share nothing but read-only inputs, so each runs a whole block in its own thread
    groups = [np.array(g, dtype=np.intp) for g in np.array_split(np.arange(ns), max(1, min(int(nthread), ns)))]
    fidx = [np.nonzero(np.isin(fleet.truck, g))[0].astype(np.int64) for g in groups]
    heads = [cpl.head.copy() for _ in groups]
    pool = ThreadPoolExecutor(len(groups)) if len(groups) > 1 else None
    try:
        k, block = 1, 2000  # periods per kernel call: the noise of one block is drawn at a time
        while k <= n:
            stop = min(n, k + block - 1)
            noise = cpl.draw_noise(stop - k + 1)

            def run(gi, k=k, stop=stop, noise=noise):
                return _fleet_periods(groups[gi], fidx[gi], *fixed, k, stop, 0, *rest, noise, rec_sd, rec_qc,
                                      rec_damp, rec_fdel, rec_clip, *ecu[:19], heads[gi], *ecu[20:], *lat, *fan_args)

            res = list(pool.map(run, range(len(groups)))) if pool is not None else [run(0)]
            failed = min((r for r in res if r >= 0), default=-1)
            if failed >= 0:
                t, kk = divmod(failed, stop + 1)
                raise UnstableSimulationError(f"run {t} of the batch went unstable by t = "
                                              f"{kk * s0.control_period:.4g} s; reduce the time step or check "
                                              "the parameters")
            k = stop + 1
    finally:
        if pool is not None:
            pool.shutdown()
    log = getattr(plugin, "log", None) if getattr(plugin, "keep_log", False) else None
    if log is not None:
        dt = s0.control_period
        tr, co = fleet.truck, fleet.corner
        va = s0.vel_adr[co]
        log["t"].extend([j * dt for j in range(1, n + 1)])
        # rows of one gathered block each (fancy indexing copies): the Python ECU's per-period rows
        log["f_delivered"].extend(rec_fdel[tr, 1:n + 1, co].T)
        log["v_ext"].extend(-rec_sd[tr, 1:n + 1, va].T)
        log["clipped"].extend(rec_clip[tr, 1:n + 1, co].T)
    return rec_sd, rec_qc, rec_damp, (rec_fric if fan else None)
