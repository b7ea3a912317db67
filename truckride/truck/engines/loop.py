"""The Python-loop engine: one truck, ``mj_step`` per control period, a plugin in the loop.

Per control period (all indices cached before the loop; no name look-ups, no allocation):
step MuJoCo ``nsub`` times, write the scheduled tire controls (one slice), update the
:class:`~truckride.truck.plugin.Measurements` (four ufunc calls on ``sensordata`` views), call the
plugin and write its damper forces, copy ``sensordata`` and the leaves' friction-loss forces
(``efc_force``; a Fancher leaf's friction motor's and an air spring's bag motor's force along its
tendon, :meth:`~truckride.truck.setup.TruckSetup.step_period` steps them).  Every 10 periods, a vectorised stability test
(:meth:`~truckride.truck.setup.TruckSetup.check_stable`).
"""

from __future__ import annotations

import numpy as np

from truckride.truck.addresses import site_channel
from truckride.truck.plugin import Measurements, PluginInfo
from truckride.truck.record import RunRecord
from truckride.truck.setup import TireSchedule

__all__ = ["run_loop", "make_measurements"]


def _contiguous(sd, adr, width=1):
    """``sd`` view of the addresses when they form consecutive blocks (the builder groups them)."""
    adr = np.asarray(adr)
    if adr.size and np.array_equal(adr, adr[0] + width * np.arange(adr.size)):
        v = sd[int(adr[0]):int(adr[0]) + width * adr.size]
        return v.reshape(adr.size, width) if width > 1 else v
    return None


def make_measurements(setup, sd):
    """(Measurements, measure(t)) that refresh the plugin's view of the truck from ``sd`` in place."""
    nc = len(setup.corners)
    na = len(setup.adr.acc_sites)
    bw = np.zeros((3, nc))  # body and wheel z acceleration, body z velocity: one gather, one subtraction
    meas = Measurements(t=0.0, corners=list(setup.corners), deflection=np.zeros(nc), deflection_rate=np.zeros(nc),
                        tire_force=np.zeros(nc), body_acc_z=bw[0], wheel_acc_z=bw[1], body_vel_z=bw[2])
    acc_now = np.zeros((na, 3))
    for k, s in enumerate(setup.adr.acc_sites):
        meas.acc[site_channel(s)] = acc_now[k]
    static_defl, static_acc = setup._static_defl, setup._static_acc
    ss = setup.static_sensordata
    bwa = np.stack([setup.adr.body_z_adr, setup.adr.wheel_z_adr, setup.adr.body_vz_adr])  # (3, nc); -1: no such sensor (reads 0)
    bw_ok = bwa >= 0
    bw_all = bool(bw_ok.all())
    bw_idx = np.where(bw_ok, bwa, 0)
    bw_static = np.where(bw_ok, ss[bw_idx], 0.0)
    bw_static[2] = 0.0  # velocities are not taken relative to the static state (it is rest)
    m_defl, m_vel, m_tire = meas.deflection, meas.deflection_rate, meas.tire_force
    v_defl, v_vel, v_tire = (_contiguous(sd, setup.adr.defl_adr), _contiguous(sd, setup.adr.vel_adr),
                             _contiguous(sd, setup.adr.tire_adr))
    v_acc = _contiguous(sd, setup.adr.acc_adr, 3)
    acc_idx = setup.adr.acc_adr[:, None] + np.arange(3)[None, :]
    all_views = not any(v is None for v in (v_defl, v_vel, v_tire, v_acc))

    def measure(t):
        meas.t = t
        if all_views:
            np.subtract(v_defl, static_defl, out=m_defl)
            np.copyto(m_vel, v_vel)
            np.copyto(m_tire, v_tire)
            np.subtract(v_acc, static_acc, out=acc_now)
        else:
            np.subtract(sd[setup.adr.defl_adr], static_defl, out=m_defl)
            m_vel[:] = sd[setup.adr.vel_adr]
            m_tire[:] = sd[setup.adr.tire_adr]
            np.subtract(sd[acc_idx], static_acc, out=acc_now)
        np.subtract(sd[bw_idx], bw_static, out=bw)
        if not bw_all:
            bw[~bw_ok] = 0.0

    return meas, measure


def run_loop(setup, duration=None, plugin=None, *, trace_rate: float | None = None,
             scheduled_road: bool = True, on_chunk=None, keep: bool = True,
             chunk_periods: int = 10000) -> RunRecord | None:
    """Integrate ``duration`` [s] with ``plugin`` in the loop; the raw record (and ``setup.qpos_trace``).

    What it cannot run (an enveloping tire or longitudinal tire forces on the live road) is refused
    by the engine registry (:mod:`truckride.truck.engines.registry`) before it starts.

    Parameters
    ----------
    setup : truckride.truck.setup.TruckSetup
    plugin : DamperPlugin or callable, optional
    trace_rate : float, optional
        Also keep ``qpos`` at this rate [Hz] in ``setup.qpos_trace`` (for video); a divisor of the
        control rate.
    scheduled_road : bool
        True (default): tire controls precomputed for the run (:meth:`TruckSetup.road_schedule`).
        False: the road is sampled under the actual hubs every period (:meth:`RoadFollower.update`).
    on_chunk : callable, optional
        ``on_chunk(k0, record)`` with the :class:`RunRecord` of control instants k0 … k0 + len − 1
        (row 0, the equilibrium, comes first on its own), for streamed metrics and disk writing.
    keep : bool
        Keep and return the whole record; False (with ``on_chunk``): buffers of ``chunk_periods``
        rows only, memory flat in the drive's length, returns None.
    """
    import mujoco

    T, n = setup.n_periods(duration)
    m, d = setup.model, setup.data
    every = setup.trace_every(trace_rate)
    setup.reset()
    nc = len(setup.corners)
    sd = d.sensordata
    C = n + 1 if keep else max(1, min(int(chunk_periods), n + 1))  # rows per buffer
    rec_sd = np.empty((C, sd.size))
    rec_fric = np.zeros((C, nc))
    rec_damp = np.zeros((C, nc))
    rec_efc = np.zeros((C, nc))
    rec_qc = np.zeros((C, m.nv))  # qfrc_constraint of each row's step (the energy balance)
    qfrc_c = d.qfrc_constraint
    meas, measure = make_measurements(setup, sd)
    step_fn = None
    if plugin is not None:
        step_fn = plugin.step if hasattr(plugin, "step") else plugin
        if hasattr(plugin, "reset"):
            plugin.reset(PluginInfo(list(setup.corners), setup.control_period, setup.speed, setup.params))
    damper_f = np.zeros(nc)
    tire = setup.tires
    nsub = setup.nsub
    fric_rows, fric_cols, nefc0 = setup.friction_rows()
    fric_cols_initial = fric_cols
    if scheduled_road:
        sched = TireSchedule(setup, n, None if keep else C)
        hub_blk, road_blk, U = sched.rows(0, C)  # instants k0 … k0 + C − 1 (k0 = 0 here)
    else:
        sched = U = None
    rec_road = np.empty((C, nc))
    rec_hubx = np.empty((C, nc))
    act = setup.adr.sched_act  # the tires' controls (and their longitudinal forces, BuildOptions.tire_fx)
    tire_ctrl = (d.ctrl[int(act[0]):int(act[-1]) + 1]
                 if np.array_equal(act, np.arange(act[0], act[0] + act.size)) else None)
    dmp = setup.adr.damper_act
    damp_ctrl = d.ctrl[int(dmp[0]):int(dmp[-1]) + 1] if np.array_equal(dmp, np.arange(dmp[0], dmp[0] + nc)) else None
    # the truck's constraint rows are the friction losses of the seat (if it has friction: one dof
    # row first) and of the leaves, in a fixed order, so the leaves' block of efc_force is copied
    # and mapped to corners after the run; if the row set ever changes (a limit, a contact) the
    # rows are looked up again
    r0 = int(fric_rows[0]) if fric_rows.size else 0
    in_order = fric_rows.size == nc and np.array_equal(fric_rows, r0 + np.arange(nc))
    r1 = r0 + nc
    trace = None
    if every:
        trace = np.empty((n // every + 1, m.nq))
        trace[0] = d.qpos
    if U is None:
        tire.road_under_hubs(d)
        rec_road[0], rec_hubx[0] = tire.z_road, tire.hub_x
    else:
        d.ctrl[act] = U[0]  # = the equilibrium's controls (same road sample)
    rec_sd[0] = sd
    rec_qc[0] = qfrc_c
    if in_order:
        rec_efc[0] = d.efc_force[r0:r1]
    elif fric_rows.size:
        rec_fric[0, fric_cols] = d.efc_force[fric_rows]
    step = mujoco.mj_step
    check = setup.check_stable
    fan = setup.leaves
    lateral = setup.update_lateral if setup.load_scaled else None
    air = setup.air
    fast = (U is not None and tire_ctrl is not None and step_fn is None and not every and fan is None
            and lateral is None and air is None)
    if fan is not None:  # Fancher leaves: their friction after every physics step (leaf_friction eq. 1)
        fan_g = fan.state[0]  # from the equilibrium (TruckSetup.reset began the leaves there)
        fan_all = fan.rows.size == nc  # every corner a Fancher leaf (no air axle): one row copy
        fan_rows = fan.rows
    if air is not None:  # air springs: the bag motors' force along the tendon after every step
        air_u, air_rows = air.state[4], air.rows

    def flush(k0, rows):
        """Finish rows [0, rows) of the buffers (instants k0 …) and hand them on."""
        if fric_cols_initial.size == nc:
            # efc row r belongs to corner cols0[r]; rows recorded while in order, zeros after
            rec_fric[:rows, fric_cols_initial] += rec_efc[:rows]
        if U is not None:
            rec_road[:rows], rec_hubx[:rows] = road_blk[:rows], hub_blk[:rows]
        part = RunRecord(rec_sd[:rows], rec_fric[:rows], rec_damp[:rows], rec_road[:rows], rec_hubx[:rows],
                         "python-loop", rec_qc[:rows] if keep else rec_qc[:rows].copy())
        if k0 + rows - 1 == n:  # the last rows: the state after the last step (the energy balance's end)
            part.final_state = (d.qpos.copy(), d.qvel.copy())
        if on_chunk is not None:
            on_chunk(k0, part)
        return part

    k0 = 0  # control instant of buffer row 0 (and of the schedule block's row 0)
    if not keep:  # the equilibrium row on its own: every later buffer starts at a fresh instant
        flush(0, 1)
        k0 = 1
        if sched is not None:
            hub_blk, road_blk, U = sched.rows(k0, k0 + C)
        rec_fric[:] = 0.0
        rec_efc[:] = 0.0
        rec_damp[:] = 0.0
    k = 1
    while k <= n:
        stop = min(n, k0 + C - 1, k + 9)  # at most 10 periods between stability checks, inside one buffer
        if fast:
            # passive, scheduled: the per-period Python work is a step, a ctrl slice and two row copies
            for kk in range(k, stop + 1):
                j = kk - k0
                step(m, d, nsub)
                tire_ctrl[:] = U[j]
                rec_sd[j] = sd
                rec_qc[j] = qfrc_c
                if d.nefc != nefc0:
                    fric_rows, fric_cols, nefc0 = setup.friction_rows()
                    in_order = False
                if in_order:
                    rec_efc[j] = d.efc_force[r0:r1]  # re-fetched: the efc arrays live in mjData's arena
                elif fric_rows.size:
                    rec_fric[j, fric_cols] = d.efc_force[fric_rows]
        else:
            for kk in range(k, stop + 1):
                j = kk - k0
                setup.step_period(d)
                if fan is not None:  # the friction force along the leaf tendon, as efc_force
                    if fan_all:
                        rec_fric[j] = -fan_g
                    else:
                        rec_fric[j, fan_rows] = -fan_g
                if air is not None:
                    # the bag motor's force along the tendon in the friction column: the leaf-force
                    # channel (spring + damper − column) is then the bag's gas force + damper
                    rec_fric[j, air_rows] = air_u
                if lateral is not None:
                    lateral(d)  # the lateral tire springs from the vertical loads of this step
                if U is None:
                    tire.update(d)
                    rec_road[j], rec_hubx[j] = tire.z_road, tire.hub_x
                elif tire_ctrl is not None:
                    tire_ctrl[:] = U[j]
                else:
                    d.ctrl[act] = U[j]
                if step_fn is not None:
                    measure(d.time)
                    out = step_fn(d.time, meas)
                    if out is not None:
                        damper_f[:] = out
                        if damp_ctrl is not None:
                            damp_ctrl[:] = damper_f
                        else:
                            d.ctrl[dmp] = damper_f
                        rec_damp[j] = damper_f
                rec_sd[j] = sd
                rec_qc[j] = qfrc_c
                if d.nefc != nefc0:
                    fric_rows, fric_cols, nefc0 = setup.friction_rows()
                    in_order = False
                if in_order:
                    rec_efc[j] = d.efc_force[r0:r1]
                elif fric_rows.size:
                    rec_fric[j, fric_cols] = d.efc_force[fric_rows]
                if every and kk % every == 0:
                    trace[kk // every] = d.qpos
        check()
        k = stop + 1
        if not keep and (k - k0 == C or k > n):
            flush(k0, k - k0)
            k0 = k
            if sched is not None and k <= n:
                hub_blk, road_blk, U = sched.rows(k0, k0 + C)
            rec_fric[:] = 0.0
            rec_efc[:] = 0.0
            rec_damp[:] = 0.0
    setup.qpos_trace = trace
    if not keep:
        return None
    return flush(0, n + 1)
