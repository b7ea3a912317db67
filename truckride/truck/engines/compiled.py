"""The compiled engine: trucks and their semi-active ECUs stepped without Python per period.

The Python loop (:mod:`~truckride.truck.engines.loop`) pays per control period for a ``mj_step``
call, the measurement views, the plugin and the record copies — with the ECU, more than MuJoCo's
own step.  Here whole blocks of periods run in one `numba <https://numba.pydata.org>`_ kernel
(:func:`_fleet_periods`), for one truck (:func:`run_compiled`: a fleet of one) or many
(:func:`run_compiled_fleet`, the batch engine's, on threads without the GIL): ``mj_step`` called
straight from ``libmujoco`` (:mod:`~truckride.truck.engines.native`: the same C function the
Python binding calls, on the same ``mjModel``/``mjData``), the per-step physics of
:mod:`truckride.truck.kernels` (Fancher leaves, air springs, load-scaled tire springs), the scheduled tire
controls, the ECU kernel of :mod:`truckride.control.compiled` for every corner, and the sensors
and ``qfrc_constraint`` recorded — in the Python loop's order, so the ``sensordata`` rows equal
the loop's (bit for bit for the memoryless laws; the H∞ products to ~1e-11,
``tests/truck/test_truck_engines.py``).

The kernel's inputs are a handful of named tuples (:class:`Fleet`, :class:`Schedule`,
:class:`Corners`, :class:`Leaves`, :class:`Springs`, :class:`EcuState`, :class:`Records`), built
by :func:`_kernel_state` for any number of trucks.

Stability is tested every 10 periods inside the kernel (MuJoCo's bad-state warnings, a non-finite
or runaway velocity); the run then stops and :meth:`TruckSetup.check_stable` raises the same
error as the loop.  The leaves' friction comes from ``qfrc_constraint`` as in the rollout engine.

What the kernel cannot do (a plugin without a compiled form, live road sampling) is refused by
:func:`compiled_plugin` with the reason; the engine registry (:mod:`truckride.truck.engines`)
then takes the Python loop.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np

from truckride.errors import InputError, UnstableSimulationError
from truckride.truck.engines.fleet import FleetIndex
from truckride.truck.engines.native import available, require, status
from truckride.truck.record import RunRecord
from truckride.truck.setup import VELOCITY_LIMIT, TireSchedule

__all__ = ["run_compiled", "run_compiled_fleet", "compiled_plugin", "available", "Fleet", "Schedule",
           "Corners", "Leaves", "Air", "Springs", "EcuState", "Records"]

#: the trucks: model and data pointers, per truck the addresses of its mjData's sensordata, ctrl,
#: qvel, qfrc_constraint, warning counters, actuator_force, actuator_length, qpos, ten_length and
#: its model's dof_damping; ``sizes`` nsensordata, nu, nv, warning kinds, the counters' stride
#: [int32], nq, ntendon
Fleet = namedtuple("Fleet", "mptr dptr adr sizes nsub warn_ids free_dofs vlimit")
#: the scheduled actuators' controls of every truck and instant (n_trucks, rows, n_sched)
Schedule = namedtuple("Schedule", "U act")
#: the flat corners (axle-major, :class:`~truckride.truck.engines.fleet.FleetIndex`) and what the
#: ECU reads: damper actuators, leaf deflection and rate addresses, body/wheel z acceleration and
#: body z velocity addresses (3, nc), each truck's static sensordata
Corners = namedtuple("Corners", "truck corner damp_act defl_adr vel_adr bw_adr static")
#: the Fancher leaves (``on`` False: none): tendons, joint coefficients, step, equilibrium lengths,
#: friction state g and last compression per truck, the law's constants per truck, the motors, and
#: the rows' corners (all of them on a truck of steel leaves)
Leaves = namedtuple("Leaves", "on leaf_ids lcoef h L0 g dp fc0 kw beta fric_act rows")
#: the air springs (``on`` False: none; :class:`~truckride.truck.components.AirSprings`): tendons,
#: joint coefficients, step; per truck the equilibrium lengths, rates, spring forces, gas state
#: (n, 3) and packed law (n, N_PACKED); the bogie pairs, bag motors; per truck the compressions and
#: the motors' forces of the last step; the rows' corners
Air = namedtuple("Air", "on ten_ids lcoef h L0 k F0 gas P pairs act x force rows")
#: the load-scaled tire springs (:meth:`~truckride.truck.components.LoadScaledSprings.pack`): idx (4, n), par per truck
Springs = namedtuple("Springs", "idx par")
#: the ECU kernel's arrays (:class:`~truckride.control.compiled.CompiledECU` and its outputs)
EcuState = namedtuple("EcuState", "icfg fcfg sig term_kind term_p0 term_s0 term_ns term_w corner_t0 corner_nt P S "
                                  "damper_kind c_lo c_hi c_passive sens dbuf vbuf head f_out f_del clipped scratch")
#: the records (n_trucks, rows, ·): sensordata, qfrc_constraint, damper force, delivered force,
#: clipped, leaf friction (the Fancher motors' and the bag motors' force along the tendon, per
#: corner); ``trace`` (rows, nq) of truck 0 every ``every`` periods (0: none)
Records = namedtuple("Records", "sd qc damp fdel clip fric trace every")

if available():
    import os

    from numba import carray, njit

    import truckride.control.compiled as _cc
    import truckride.control.kernels as _ck
    import truckride.suspension.air_spring as _as
    import truckride.truck.kernels as _tk
    from truckride._jit import refresh_cache

    # the kernel inlines the truck's per-step physics and calls the ECU kernel: numba's cache of this
    # module must follow their sources too
    refresh_cache(__file__, [m.__file__ for m in (_tk, _ck, _cc, _as)] + [os.path.join(os.path.dirname(__file__),
                                                                                      "native.py")])

    from truckride.control.compiled import _ecu_kernel
    from truckride.truck.engines.native import f64_ptr, i32_ptr, mj_step
    from truckride.truck.kernels import air_springs, fancher_leaves, load_scaled_springs

    _mj_step, _f64_ptr, _i32_ptr = mj_step(), f64_ptr(), i32_ptr()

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
    def _fleet_periods(trucks, fidx, k_from, k_to, k0, F, R, C, L, A, T, E, noise, rec, plug):
        """Periods ``k_from … k_to`` (record rows ``k − k0``) of the trucks ``trucks`` (their flat
        corners ``fidx``), without the GIL: disjoint truck sets run in parallel threads.  Per period:
        each truck's ``nsub`` steps with its Fancher leaves and air springs after each, its
        load-scaled springs, its tire controls; then (``plug``) the ECU for every corner and the
        damper forces; the records.  Returns ``truck * (k_to + 1) + period`` of the first failed
        stability test, or −1."""
        nsd, nu, nv, nq, ntl = F.sizes[0], F.sizes[1], F.sizes[2], F.sizes[5], F.sizes[6]
        nf = C.truck.shape[0]
        ncl = L.leaf_ids.shape[0]
        fan_dn = np.zeros(ncl)
        ba = np.zeros(nf)
        wa = np.zeros(nf)
        vt = np.zeros(nf)
        de = np.zeros(nf)
        ra = np.zeros(nf)
        for kk in range(k_from, k_to + 1):
            j = kk - k0
            for t in trucks:
                ctrl = carray(_f64_ptr(F.adr[t, 1]), (nu,))
                for _ in range(F.nsub):
                    _mj_step(F.mptr[t], F.dptr[t])
                    if L.on:
                        fancher_leaves(carray(_f64_ptr(F.adr[t, 8]), (ntl,)), carray(_f64_ptr(F.adr[t, 2]), (nv,)),
                                       L.lcoef, L.h, L.leaf_ids, L.L0[t], L.g[t], L.dp[t], fan_dn, L.fc0[t], L.kw[t],
                                       L.beta[t], ctrl, L.fric_act)
                    if A.on:
                        air_springs(carray(_f64_ptr(F.adr[t, 8]), (ntl,)), carray(_f64_ptr(F.adr[t, 2]), (nv,)),
                                    A.lcoef, A.h, A.ten_ids, A.L0[t], A.k[t], A.F0[t], A.gas[t], A.P[t], A.pairs,
                                    ctrl, A.act, A.x[t], A.force[t])
                if L.on:
                    for i in range(ncl):
                        rec.fric[t, j, L.rows[i]] = -L.g[t, i]
                if A.on:
                    for i in range(A.rows.shape[0]):
                        rec.fric[t, j, A.rows[i]] = A.force[t, i]
                if T.idx.shape[1]:
                    load_scaled_springs(carray(_f64_ptr(F.adr[t, 5]), (nu,)), ctrl,
                                        carray(_f64_ptr(F.adr[t, 9]), (nv,)), carray(_f64_ptr(F.adr[t, 6]), (nu,)),
                                        carray(_f64_ptr(F.adr[t, 7]), (nq,)), T.idx, T.par[t])
                for i in range(R.act.shape[0]):
                    ctrl[R.act[i]] = R.U[t, j, i]
            if plug:
                for f in fidx:
                    t = C.truck[f]
                    sd = carray(_f64_ptr(F.adr[t, 0]), (nsd,))
                    de[f], ra[f], ba[f], wa[f], vt[f] = _corner_inputs(sd, C.static[t], C.corner[f], C.defl_adr,
                                                                       C.vel_adr, C.bw_adr)
                _ecu_kernel(fidx, ba, wa, de, ra, vt, noise[kk - k_from], E.icfg, E.fcfg, E.sig, E.term_kind,
                            E.term_p0, E.term_s0, E.term_ns, E.term_w, E.corner_t0, E.corner_nt, E.P, E.S,
                            E.damper_kind, E.c_lo, E.c_hi, E.c_passive, E.sens, E.dbuf, E.vbuf, E.head, E.f_out,
                            E.f_del, E.clipped, E.scratch)
                for f in fidx:
                    t, c = C.truck[f], C.corner[f]
                    ctrl = carray(_f64_ptr(F.adr[t, 1]), (nu,))
                    ctrl[C.damp_act[c]] = E.f_out[f]
                    rec.damp[t, j, c] = E.f_out[f]
                    rec.fdel[t, j, c] = E.f_del[f]
                    rec.clip[t, j, c] = E.clipped[f]
            for t in trucks:
                sd = carray(_f64_ptr(F.adr[t, 0]), (nsd,))
                for i in range(nsd):
                    rec.sd[t, j, i] = sd[i]
                qc = carray(_f64_ptr(F.adr[t, 3]), (nv,))
                for i in range(nv):
                    rec.qc[t, j, i] = qc[i]
            if rec.every > 0 and kk % rec.every == 0:
                qp = carray(_f64_ptr(F.adr[0, 7]), (nq,))
                for i in range(nq):
                    rec.trace[kk // rec.every, i] = qp[i]
            if (kk - k_from) % 10 == 9 or kk == k_to:
                for t in trucks:
                    qv = carray(_f64_ptr(F.adr[t, 2]), (nv,))
                    wn = carray(_i32_ptr(F.adr[t, 4]), (F.sizes[3] * F.sizes[4],))
                    bad = False
                    for w in F.warn_ids:
                        if wn[w * F.sizes[4]] != 0:
                            bad = True
                    for i in F.free_dofs:
                        if not abs(qv[i]) <= F.vlimit:  # `not <=` catches NaN
                            bad = True
                    if bad:
                        return t * (k_to + 1) + kk
        return -1


def _kernel_state(setups, cpl, rows: int, every: int = 0, n_trace: int = 1):
    """The kernel's named tuples for ``setups`` (each at its equilibrium) and the ECU ``cpl``, with
    records of ``rows`` instants (``every`` > 0: truck 0's qpos every ``every`` periods into
    ``n_trace`` rows).  Returns (Fleet, Corners, Leaves, Air, Springs, EcuState, Records, FleetIndex)."""
    f = np.ascontiguousarray
    s0 = setups[0]
    m0 = s0.model
    ns, nc = len(setups), len(s0.corners)
    index = FleetIndex(setups)
    wnum = s0.data.warning.number  # a strided view into mjData's warning structs (lastinfo, number)
    adr = np.array([[s.data.sensordata.ctypes.data, s.data.ctrl.ctypes.data, s.data.qvel.ctypes.data,
                     s.data.qfrc_constraint.ctypes.data, s.data.warning.number.ctypes.data,
                     s.data.actuator_force.ctypes.data, s.data.actuator_length.ctypes.data,
                     s.data.qpos.ctypes.data, s.data.ten_length.ctypes.data, s.model.dof_damping.ctypes.data]
                    for s in setups], dtype=np.intp)
    fleet = Fleet(np.array([int(s.model._address) for s in setups], dtype=np.intp),
                  np.array([int(s.data._address) for s in setups], dtype=np.intp), adr,
                  np.array([m0.nsensordata, m0.nu, m0.nv, wnum.shape[0], wnum.strides[0] // 4, m0.nq, m0.ntendon],
                           dtype=np.intp),
                  int(s0.nsub), np.array(s0.adr.warn_ids, np.intp), f(s0.adr.free_dofs, dtype=np.intp), float(VELOCITY_LIMIT))
    corners = Corners(index.truck, index.corner, f(s0.adr.damper_act, dtype=np.intp), f(s0.adr.defl_adr, dtype=np.intp),
                      f(s0.adr.vel_adr, dtype=np.intp),
                      np.stack([s0.adr.body_z_adr, s0.adr.wheel_z_adr, s0.adr.body_vz_adr]).astype(np.intp),
                      f([s.static_sensordata for s in setups], dtype=float))
    if s0.leaves is not None:  # each truck's law constants and friction state (compression from its equilibrium)
        fan_c = [f(np.stack([s.leaves.constants[k] for s in setups]), dtype=float) for k in range(3)]
        lcoef, h = s0.leaves.lcoef, s0.leaves.h
        ncl = s0.leaves.leaf_ids.size
        leaves = Leaves(True, f(s0.leaves.leaf_ids, dtype=np.intp), lcoef, float(h),
                        f([s.data.ten_length[s.leaves.leaf_ids] for s in setups], dtype=float), np.zeros((ns, ncl)),
                        np.zeros((ns, ncl)), *fan_c, f(s0.adr.fric_act, dtype=np.intp),
                        f(s0.leaves.rows, dtype=np.intp))
    else:
        z = np.zeros((ns, 0))
        leaves = Leaves(False, np.zeros(0, np.intp), np.zeros((0, m0.nv)), 0.0, z, z.copy(), z.copy(), z.copy(),
                        z.copy(), z.copy(), np.zeros(0, np.intp), np.zeros(0, np.intp))
    air = _air_state(setups)
    springs = Springs(s0.springs.pack()[0], f([s.springs.pack()[1] for s in setups]))
    out = cpl.outputs()
    ecu = EcuState(cpl.icfg, cpl.fcfg, cpl.sig, cpl.term_kind, cpl.term_p0, cpl.term_s0, cpl.term_ns, cpl.term_w,
                   cpl.corner_t0, cpl.corner_nt, cpl.P, cpl.S, cpl.damper_kind, cpl.c_lo, cpl.c_hi, cpl.c_passive,
                   cpl.sens, cpl.dbuf, cpl.vbuf, cpl.head, out["f_out"], out["f_del"], out["clipped"], out["scratch"])
    rec = Records(np.empty((ns, rows, m0.nsensordata)), np.zeros((ns, rows, m0.nv)), np.zeros((ns, rows, nc)),
                  np.zeros((ns, rows, nc)), np.zeros((ns, rows, nc), dtype=np.bool_), np.zeros((ns, rows, nc)),
                  np.empty((n_trace if every else 1, m0.nq)), int(every))
    return fleet, corners, leaves, air, springs, ecu, rec, index


def _air_state(setups) -> Air:
    """The kernel's :class:`Air` for ``setups`` (each at its equilibrium: the gas state its
    :meth:`~truckride.truck.components.AirSprings.begin` charged, copied)."""
    f = np.ascontiguousarray
    s0 = setups[0]
    ns = len(setups)
    a0 = s0.air
    if a0 is None:
        from truckride.suspension.air_spring import N_PACKED

        z = np.zeros((ns, 0))
        return Air(False, np.zeros(0, np.intp), np.zeros((0, s0.model.nv)), 0.0, z, z.copy(), z.copy(),
                   np.zeros((ns, 0, 3)), np.zeros((ns, 0, N_PACKED)), np.zeros((0, 2), np.intp), np.zeros(0, np.intp),
                   z.copy(), z.copy(), np.zeros(0, np.intp))
    st = [s.air.state for s in setups]
    n = a0.size
    return Air(True, f(a0.ten_ids, dtype=np.intp), a0.lcoef, float(a0.h), f([x[0] for x in st], dtype=float),
               f([s.air.k for s in setups], dtype=float), f([x[1] for x in st], dtype=float),
               f([x[2] for x in st], dtype=float), f([s.air.P for s in setups], dtype=float),
               f(a0.pairs, dtype=np.intp), f(a0.act, dtype=np.intp), np.zeros((ns, n)), np.zeros((ns, n)),
               f(a0.rows, dtype=np.intp))


def compiled_plugin(plugin):
    """``(CompiledECU, None)`` for a plugin the kernel transcribes, else ``(None, reason)``.

    The plugin must be reset (:meth:`reset` with the truck's :class:`PluginInfo`) before packing;
    ``None`` (passive) packs to ``(None, None)``.
    """
    if plugin is None:
        return None, None
    ok, why = status()
    if not ok:
        return None, why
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


def _packed_ecu(plugin, nc: int, info, what: str):
    """(CompiledECU, plug) of a plugin reset with ``info`` (None: an empty ECU the kernel never calls)."""
    from truckride.control.compiled import empty_ecu

    if plugin is None:
        return empty_ecu(nc), False
    if hasattr(plugin, "reset"):
        plugin.reset(info)
    cpl, why = compiled_plugin(plugin)
    if cpl is None:
        raise InputError(f"{what} cannot run this plugin: {why}; use engine 'python-loop'")
    return cpl, True


def run_compiled(setup, duration=None, plugin=None, *, trace_rate: float | None = None, on_chunk=None,
                 keep: bool = True, chunk_periods: int = 10000) -> RunRecord | None:
    """Integrate ``duration`` [s] with ``plugin``'s ECU compiled into the loop (see the module notes):
    the fleet kernel with one truck.

    Parameters and return as :func:`~truckride.truck.engines.loop.run_loop` (scheduled road only).

    Raises
    ------
    InputError
        The plugin has no compiled form (the message says why), or the kernels cannot run here.
    UnstableSimulationError
        As the loop.
    """
    from truckride.truck.engines.rollout import friction_from_qfrc
    from truckride.truck.plugin import PluginInfo

    require()
    T, n = setup.n_periods(duration)
    d = setup.data
    every = setup.trace_every(trace_rate)
    setup.reset()
    nc = len(setup.corners)
    cpl, plug = _packed_ecu(plugin, nc, PluginInfo(list(setup.corners), setup.control_period, setup.speed,
                                                   setup.params), "engine 'compiled'")
    C = n + 1 if keep else max(1, min(int(chunk_periods), n + 1))
    F, Cn, L, A, Sp, E, rec, _ = _kernel_state([setup], cpl, C, every, n // every + 1 if every else 1)
    sched = TireSchedule(setup, n, None if keep else C)
    hub_blk, road_blk, U = sched.rows(0, C)
    act = np.ascontiguousarray(setup.adr.sched_act, dtype=np.intp)
    d.ctrl[act] = U[0]
    if every:
        rec.trace[0] = d.qpos
    rec.sd[0, 0] = d.sensordata
    rec.qc[0, 0] = d.qfrc_constraint
    rec_sd, rec_qc, rec_damp, rec_fdel, rec_clip, rec_fric = (a[0] for a in rec[:6])
    log = getattr(plugin, "log", None) if getattr(plugin, "keep_log", False) else None
    dt = setup.control_period
    one = np.zeros(1, dtype=np.intp)
    fidx = np.arange(nc, dtype=np.int64)

    def flush(k0, rows):
        if L.on:
            fric = rec_fric[:rows].copy()
        else:
            fric = friction_from_qfrc(setup, rec_qc[:rows])
            if A.on:  # the bag motors' force along the tendon (no friction-loss row on an air corner)
                fric[:, A.rows] += rec_fric[:rows, A.rows]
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
            log["v_ext"].extend(-rec_sd[r0:rows][:, setup.adr.vel_adr])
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
        R = Schedule(np.ascontiguousarray(U)[None], act)
        failed = _fleet_periods(one, fidx, k, stop, k0, F, R, Cn, L, A, Sp, E, noise, rec, plug)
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
    setup.qpos_trace = rec.trace if every else None
    if not keep:
        return None
    return flush(0, n + 1)


def run_compiled_fleet(setups, plugin, n: int, tables, *, nthread: int = 2):
    """The batch engine's compiled run: per period every truck's steps, then the ECU kernel over its
    corners (axle-major, as the Python batch loop calls the plugin) — the fleet split into
    ``nthread`` groups of trucks, each group's kernel in its own thread without the GIL (the
    corners' ECUs are independent, so the split changes no number).  ``tables``: each set-up's
    (hub x, road z, tire controls) of instants 0 … n, each set-up at its equilibrium
    (:meth:`TruckSetup.reset`).  Returns the records (sensordata, qfrc_constraint, damper force, and
    the Fancher leaves' friction or None), each (n_trucks, n + 1, ·).

    Raises
    ------
    InputError
        The plugin has no compiled form (:func:`compiled_plugin`).
    UnstableSimulationError
        Which run went unstable, and when.
    """
    from concurrent.futures import ThreadPoolExecutor

    from truckride.truck.plugin import PluginInfo

    require("the compiled fleet loop")
    s0 = setups[0]
    ns, nc = len(setups), len(s0.corners)
    index = FleetIndex(setups)
    cpl, plug = _packed_ecu(plugin, ns * nc, PluginInfo(list(index.names), s0.control_period, s0.speed, s0.params,
                                                        n_trucks=ns), "the compiled fleet loop")
    F, Cn, L, A, Sp, E, rec, _ = _kernel_state(setups, cpl, n + 1)
    R = Schedule(np.ascontiguousarray(np.stack([t[2] for t in tables])), np.ascontiguousarray(s0.adr.sched_act,
                                                                                               dtype=np.intp))
    for s, u in zip(setups, R.U, strict=True):
        s.data.ctrl[R.act] = u[0]
    for i, s in enumerate(setups):
        rec.sd[i, 0] = s.data.sensordata
        rec.qc[i, 0] = s.data.qfrc_constraint
    # trucks split into nthread groups, each with its own flat corners and delay-line head: the
    # groups share nothing but read-only inputs, so each runs a whole block in its own thread
    groups = [np.array(g, dtype=np.intp) for g in np.array_split(np.arange(ns), max(1, min(int(nthread), ns)))]
    fidx = [np.nonzero(np.isin(index.truck, g))[0].astype(np.int64) for g in groups]
    ecus = [E._replace(head=E.head.copy()) for _ in groups]
    pool = ThreadPoolExecutor(len(groups)) if len(groups) > 1 else None
    try:
        k, block = 1, 2000  # periods per kernel call: the noise of one block is drawn at a time
        while k <= n:
            stop = min(n, k + block - 1)
            noise = cpl.draw_noise(stop - k + 1)

            def run(gi, k=k, stop=stop, noise=noise):
                return _fleet_periods(groups[gi], fidx[gi], k, stop, 0, F, R, Cn, L, A, Sp, ecus[gi], noise, rec,
                                      plug)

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
        tr, co = index.truck, index.corner
        va = s0.adr.vel_adr[co]
        log["t"].extend([j * dt for j in range(1, n + 1)])
        # rows of one gathered block each (fancy indexing copies): the Python ECU's per-period rows
        log["f_delivered"].extend(rec.fdel[tr, 1:n + 1, co].T)
        log["v_ext"].extend(-rec.sd[tr, 1:n + 1, va].T)
        log["clipped"].extend(rec.clip[tr, 1:n + 1, co].T)
    if A.on and not L.on:  # the friction-loss rows from qfrc_constraint, plus the bag motors' forces
        from truckride.truck.engines.rollout import friction_from_qfrc

        fric = np.stack([friction_from_qfrc(s, rec.qc[i]) for i, s in enumerate(setups)])
        fric[:, :, A.rows] += rec.fric[:, :, A.rows]
        return rec.sd, rec.qc, rec.damp, fric
    return rec.sd, rec.qc, rec.damp, (rec.fric if L.on or A.on else None)
