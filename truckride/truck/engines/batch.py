"""The batch engine: many trucks of one model stepped together, on MuJoCo's thread pool.

Runs that share the model's structure — other roads (seeds, classes), other speeds, and parameter
variants that compile to the same sizes (stiffness, damping, masses) — step as the simulations of
one persistent ``mujoco.batch.Batch`` (the GIL released, ``nthread`` threads, bit-identical to a
loop over one MjData per simulation), each on its own compiled model (``Batch.set_models``):

* without a plugin, the whole run is open-loop (every run's tire table is fixed before it starts:
  :meth:`~truckride.truck.setup.TruckSetup.road_schedule`) and goes to ``Batch.rollout`` in chunks
  — no Python per step at all;
* with a plugin whose ECU has a compiled form (every registry law on the ideal or on-off damper), the
  same per-period order in one numba loop (:func:`~truckride.truck.engines.compiled.run_compiled_fleet`:
  the trucks' ``mj_step`` on ``nthread`` threads, then the ECU kernel for the whole fleet);
* with any other plugin, one ``Batch.step`` per control period, then **one** plugin call for all corners of
  all trucks: the :class:`~truckride.truck.plugin.Measurements` hold ``n_trucks × n_corners``
  corners, axle-major (every truck's front corners, then every truck's rear ones), so an axle's
  controller (:class:`truckride.truck.semi_active.SemiActivePlugin`) sees one contiguous block and
  evaluates its law once, vectorised, for the whole fleet.

Inter-leaf friction forces, which the Python loop reads from ``efc_force`` (not a field a batch can
record), come from the recorded ``qfrc_constraint``: the truck's only constraint rows are the
leaves' friction losses, so qfrc_constraint = Jᵀ f with J the leaves' constant fixed-tendon
Jacobian, solved for f by least squares (exact to round-off while no other row is active).
"""

from __future__ import annotations

import numpy as np

from truckride._validate import positive_int
from truckride.errors import InputError
from truckride.truck.engines.fleet import FleetIndex, check_same_structure
from truckride.truck.engines.registry import pick_fleet
from truckride.truck.engines.rollout import (
    batch_stability,
    friction_from_qfrc,
    load_batch_state,
    rollout_chunks,
    tendon_jacobian,
)
from truckride.truck.plugin import Measurements, PluginInfo
from truckride.truck.record import RunRecord, to_signals

__all__ = ["run_batch_setups", "run_batch", "tendon_jacobian", "CHUNK_STEPS"]  # tendon_jacobian: from rollout

CHUNK_STEPS = 5000  #: physics steps per Batch.rollout call (bounds the records held per truck)


def run_batch_setups(setups, plugin=None, *, duration=None, nthread: int = 2, leaf_forces: bool = True,
                     meta=None, output_rate: float | None = None, compiled: bool = True) -> list:
    """Run every :class:`~truckride.truck.setup.TruckSetup` of ``setups`` together; one ``Signals`` each.

    Parameters
    ----------
    setups : sequence of TruckSetup
        One model structure (module docstring), the same step and control period.
    plugin : DamperPlugin or callable, optional
        Called once per control period with the measurements of all corners of all trucks
        (axle-major; ``PluginInfo.n_trucks`` says how many).
    duration : float, optional
        [s]; default the shortest planned duration.
    nthread : int
        Threads of the batch (the caller's included).
    leaf_forces : bool
        Record ``qfrc_constraint`` and give the ``leaf_<c>_force`` channels.
    compiled : bool
        With a plugin whose ECU has a compiled form, step the fleet and evaluate the ECU in one
        numba loop (:func:`~truckride.truck.engines.compiled.run_compiled_fleet`: trucks on
        ``nthread`` threads, equal to the ``Batch.step`` loop); False: that loop.

    Raises
    ------
    InputError
        No runs, mixed structures, a bad thread count.
    UnstableSimulationError
        A run went unstable (its index and time in the message).
    """
    from mujoco.batch import Batch

    setups = list(setups)
    if not setups:
        raise InputError("the batch engine needs at least one run")
    positive_int("nthread", nthread)
    check_same_structure(setups)
    if duration is None:
        duration = min(s.duration for s in setups)
    n = setups[0].n_periods(duration)[1]
    for s in setups:
        s.n_periods(duration)  # each road must be long enough
    s0 = setups[0]
    m = s0.model
    ns, nc, nsub = len(setups), len(s0.corners), s0.nsub
    tables = []
    for s in setups:
        s.reset()
        hx, z, sx = s.road_schedule(n)
        tables.append((hx, z, s.tire_controls(z, sx)))
    kind = pick_fleet(s0, plugin, compiled=compiled)
    if kind == "compiled":
        from truckride.truck.engines.compiled import run_compiled_fleet

        rec_sd, rec_qc, rec_damp, rec_fric = run_compiled_fleet(setups, plugin, n, tables, nthread=nthread)
        what = "compiled plugin" if plugin is not None else "compiled, passive"
        engine = f"batch ({ns} trucks, {nthread} threads, {what})"
        return _signals(setups, tables, rec_sd, rec_qc if leaf_forces else None, rec_damp, engine, meta, output_rate,
                        rec_fric=rec_fric if leaf_forces else None,
                        final=[(s.data.qpos.copy(), s.data.qvel.copy()) for s in setups])
    b = Batch(m, nsim=ns, nthread=nthread, persistent=True)
    b.set_models([s.model for s in setups])
    load_batch_state(b, setups)
    rec_sd = np.empty((ns, n + 1, m.nsensordata))
    rec_qc = np.zeros((ns, n + 1, m.nv)) if leaf_forces else None
    rec_damp = np.zeros((ns, n + 1, nc))
    for i, s in enumerate(setups):
        rec_sd[i, 0] = s.data.sensordata
        if leaf_forces:
            rec_qc[i, 0] = s.data.qfrc_constraint
    U = np.stack([t[2] for t in tables])  # (ns, n + 1, nc)
    if plugin is None:
        record = ["sensordata"] + (["qfrc_constraint"] if leaf_forces else [])
        per = max(1, CHUNK_STEPS // nsub)
        for k, kp, out in rollout_chunks(b, setups, n, lambda k, kp: U[:, k:k + kp], record, per):
            rec_sd[:, k + 1:k + 1 + kp] = out["sensordata"][:, nsub - 1::nsub]
            if leaf_forces:
                rec_qc[:, k + 1:k + 1 + kp] = out["qfrc_constraint"][:, nsub - 1::nsub]
        engine = f"batch-rollout ({ns} trucks, {nthread} threads)"
    else:
        fleet = FleetIndex(setups)
        _plugin_loop(b, setups, plugin, fleet, U, n, rec_sd, rec_qc, rec_damp)
        engine = f"batch ({ns} trucks, {nthread} threads, vectorised plugin)"
    final = list(zip(b.bind("qpos").copy(), b.bind("qvel").copy(), strict=True))  # the energy balance's ends
    return _signals(setups, tables, rec_sd, rec_qc if leaf_forces else None, rec_damp, engine, meta, output_rate,
                    final=final)


def _signals(setups, tables, rec_sd, rec_qc, rec_damp, engine, meta, output_rate, rec_fric=None,
             final=None) -> list:
    """One ``Signals`` per truck from the fleet's records (``rec_qc`` None: no leaf forces; ``rec_fric``:
    the Fancher leaves' friction, recorded by the kernel; ``final``: each truck's state after the run)."""
    sigs = []
    ns = len(setups)
    for i, s in enumerate(setups):
        # qfrc_constraint = Jᵀ f  →  f (friction-loss force on each leaf tendon, = efc_force)
        if rec_fric is not None:
            fric = rec_fric[i]
        else:
            fric = friction_from_qfrc(s, rec_qc[i]) if rec_qc is not None else None
        hx, z, _ = tables[i]
        rec = RunRecord(rec_sd[i], fric, rec_damp[i], z, hx, engine, None if rec_qc is None else rec_qc[i],
                        None if final is None else final[i])
        sigs.append(to_signals(s, rec, {"batch": f"{i}/{ns}", **(meta or {})}, output_rate))
    return sigs


def _plugin_loop(b, setups, plugin, fleet, U, n, rec_sd, rec_qc, rec_damp):
    """One Batch.step per period and one plugin call for the whole fleet."""
    s0 = setups[0]
    ns, nsub = fleet.ns, s0.nsub
    ctrl, sd = b.bind("ctrl"), b.bind("sensordata")
    qc = b.bind("qfrc_constraint") if rec_qc is not None else None
    static = np.array([s.static_sensordata for s in setups])  # (ns, nsd)
    tr, co = fleet.truck, fleet.corner
    # every measured value of every corner in one gather: rows deflection, rate, tire force, body and
    # wheel z acceleration, body z velocity; address -1 (no such sensor) reads 0
    adr = np.stack([s0.adr.defl_adr, s0.adr.vel_adr, s0.adr.tire_adr, s0.adr.body_z_adr, s0.adr.wheel_z_adr, s0.adr.body_vz_adr])[:, co]
    ok = adr >= 0
    idx = np.where(ok, adr, 0)
    base = np.where(ok, static[tr, idx], 0.0)
    base[[1, 2, 5]] = 0.0  # rates, forces and velocities are not taken from their static value
    every_ok = bool(ok.all())
    buf = np.zeros(adr.shape)
    meas = Measurements(t=0.0, corners=fleet.names, deflection=buf[0], deflection_rate=buf[1], tire_force=buf[2],
                        body_acc_z=buf[3], wheel_acc_z=buf[4], body_vel_z=buf[5])
    step_fn = plugin.step if hasattr(plugin, "step") else plugin
    if hasattr(plugin, "reset"):
        plugin.reset(PluginInfo(list(fleet.names), s0.control_period, s0.speed, s0.params, n_trucks=ns))
    dmp_cols = s0.adr.damper_act[co]
    tire_act = s0.adr.sched_act
    ctrl[:, tire_act] = U[:, 0]
    dt = s0.control_period
    for k in range(1, n + 1):
        b.step(nstep=nsub)
        ctrl[:, tire_act] = U[:, k]
        rec_sd[:, k] = sd
        if qc is not None:
            rec_qc[:, k] = qc
        np.subtract(rec_sd[tr, k, idx], base, out=buf)
        if not every_ok:
            buf[~ok] = 0.0
        meas.t = k * dt
        out = step_fn(meas.t, meas)
        if out is not None:
            f = np.asarray(out, dtype=float)
            ctrl[tr, dmp_cols] = f
            rec_damp[tr, k, co] = f
        if k % 10 == 0 or k == n:
            batch_stability(b, setups, k * nsub)


def run_batch(params, roads, *, speed: float, duration: float, options=None, tire_patch: float = 0.0,
              nthread: int = 2, output_rate: float | None = None, plugin=None, leaf_forces: bool = True) -> list:
    """Run the truck over each road in ``roads`` together (one scenario, many roads); one ``Signals`` each.

    Parameters
    ----------
    params : VehicleParams
    roads : sequence of HeightField or RoadProfile
        Same start (the trucks are placed alike).
    speed, duration : float
        As :class:`~truckride.truck.simulate.TruckSimulation` [m/s], [s].
    nthread : int
        Threads of the batch (the caller's included).
    plugin : DamperPlugin, optional
        Vectorised over the fleet (:func:`run_batch_setups`).
    """
    from truckride.truck.setup import TruckSetup

    roads = list(roads)
    if not roads:
        raise InputError("run_batch needs at least one road")
    positive_int("nthread", nthread)
    setups = [TruckSetup(params, r, speed=speed, duration=duration, options=options, tire_patch=tire_patch)
              for r in roads]
    if any(abs(s.x_start - setups[0].x_start) > 1e-9 for s in setups):
        raise InputError("run_batch needs roads with the same start and length (one scenario, different seeds)")
    return run_batch_setups(setups, plugin, duration=duration, nthread=nthread, leaf_forces=leaf_forces,
                            output_rate=output_rate)
