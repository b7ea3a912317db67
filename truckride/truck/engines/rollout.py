"""The rollout engine: a passive run stepped in C by MuJoCo's batch rollout (no Python per step).

With the scheduled road the tire controls of a run are a table fixed before it starts
(:meth:`~truckride.truck.setup.TruckSetup.road_schedule`), and without a plugin nothing else
changes the controls: the whole run is open-loop, which ``mujoco.batch.Batch.rollout`` steps in C
(one simulation, the caller's thread).  Period k's steps use the controls written after period
k − 1 (the Python loop's order) and the run starts from the equilibrium's full integration state
(warm start included), so the ``sensordata`` rows equal the Python loop's bit for bit
(``tests/truck/test_truck_engines.py``).

The run is rolled out in chunks (:data:`CHUNK_STEPS`), each continuing from the last state, so
the records held at once stay bounded; ``on_chunk`` lets a caller consume and drop each chunk
(streamed metrics and disk writing, for drives of hours).

Constraint forces are recorded as ``qfrc_constraint`` (``efc_force`` is not a field a batch can
record): the truck's only constraint rows are the leaves' friction losses, so
qfrc_constraint = Jᵀ f with J the leaves' constant fixed-tendon Jacobian, solved for f by least
squares — the leaf-force channel agrees with the loop's to round-off (1e-9 of the static load).
"""

from __future__ import annotations

import numpy as np

from truckride.errors import InputError, UnstableSimulationError
from truckride.truck.record import RunRecord
from truckride.truck.setup import VELOCITY_LIMIT, TireSchedule

__all__ = ["run_rollout", "rollout_chunks", "CHUNK_STEPS", "load_batch_state", "friction_from_qfrc",
           "batch_stability", "tendon_jacobian"]

CHUNK_STEPS = 20000  #: physics steps per rollout call (20 s at 1 ms: ~10 MB of records)


def load_batch_state(b, setups) -> None:
    """Write each set-up's integration state (at equilibrium) into the batch's rows."""
    for f in ("qpos", "qvel", "act", "ctrl", "qacc_warmstart"):
        arr = b.bind(f)
        if arr.size:
            for i, s in enumerate(setups):
                arr[i] = getattr(s.data, f)
    b.bind("time")[:] = 0.0


def batch_stability(b, setups, steps: int, t_last: float | None = None) -> None:
    """Raise if a batch simulation stopped (a MuJoCo warning halts it: its clock falls behind
    ``steps`` physics steps), reported an error, or has a runaway velocity.  ``t_last``: the
    latest time a rollout recorded (MuJoCo resets a simulation's clock when it halts it)."""
    import mujoco

    h = setups[0].model.opt.timestep
    clock, qvel = b.bind("time"), b.bind("qvel")
    for i, s in enumerate(setups):
        err = b.error(i)
        behind = clock[i] < (steps - 0.5) * h
        v = np.abs(qvel[i, s.adr.free_dofs]).max()
        if err or behind or not v <= VELOCITY_LIMIT:
            why = err or f"velocity beyond {VELOCITY_LIMIT:g}"
            if behind:
                warn = b.get_data(i).warning
                names = [mujoco.mjtWarning(w).name for w in s.adr.warn_ids if warn[w].number]
                why = ", ".join(names) or "a MuJoCo warning stopped it"
            who = f"run {i} of the batch" if len(setups) > 1 else "MuJoCo truck"
            t = t_last if t_last is not None and len(setups) == 1 else float(clock[i])
            raise UnstableSimulationError(f"{who} went unstable at t = {t:.4g} s ({why}); "
                                          "reduce the time step or check the parameters")


def tendon_jacobian(m, tendon_ids) -> np.ndarray:
    """Rows dℓ/dq̇ of fixed tendons (joint wraps with constant coefficients) [m/unit]."""
    import mujoco

    J = np.zeros((len(tendon_ids), m.nv))
    for r, t in enumerate(tendon_ids):
        adr, num = int(m.tendon_adr[t]), int(m.tendon_num[t])
        for k in range(adr, adr + num):
            if m.wrap_type[k] != mujoco.mjtWrap.mjWRAP_JOINT:
                raise InputError("the rollout and batch engines need fixed (joint-wrap) leaf tendons")
            J[r, int(m.jnt_dofadr[m.wrap_objid[k]])] += float(m.wrap_prm[k])
    return J


def friction_from_qfrc(setup, qfrc: np.ndarray) -> np.ndarray:
    """Friction-loss force on each leaf tendon [N] from rows of ``qfrc_constraint`` (= Jᵀ f)."""
    J = tendon_jacobian(setup.model, setup.adr.leaf_ids)
    return np.linalg.lstsq(J.T, np.asarray(qfrc).T, rcond=None)[0].T


def rollout_chunks(b, setups, n: int, controls, record, per: int):
    """Roll the batch ``b`` (loaded with ``setups``' states, :func:`load_batch_state`) out over ``n``
    control periods, ``per`` at a time, the scheduled actuators driven by ``controls(k, kp)`` —
    (n_trucks, kp, n_sched), periods k + 1 … k + kp, each period's steps holding the controls
    written after the period before (the Python loop's order) — and the other controls held.
    Yields (k, kp, out): ``out`` the rollout's records of ``record`` after stability is checked
    (:func:`batch_stability`; the clock of a simulation MuJoCo stopped is the error message's t)."""
    import mujoco

    s0 = setups[0]
    nsub, act = s0.nsub, s0.adr.sched_act
    ctrl0 = np.array([s.data.ctrl for s in setups])
    t_spec = int(mujoco.mjtState.mjSTATE_TIME)
    record = [*record, t_spec]
    k = 0
    while k < n:
        kp = min(n - k, per)
        ctrl = np.repeat(ctrl0[:, None, :], kp * nsub, axis=1)
        ctrl[:, :, act] = np.repeat(controls(k, kp), nsub, axis=1)  # period j's steps use U[j - 1]
        out = b.rollout(nstep=kp * nsub, control=ctrl, control_spec=int(mujoco.mjtState.mjSTATE_CTRL), record=record)
        batch_stability(b, setups, (k + kp) * nsub, t_last=float(np.max(out[t_spec][0])))
        if not np.isfinite(out["sensordata"][:, nsub - 1::nsub]).all():
            raise UnstableSimulationError("MuJoCo truck went unstable (non-finite sensors); "
                                          "reduce the time step or check the parameters")
        yield k, kp, out
        k += kp


def run_rollout(setup, duration=None, *, on_chunk=None, keep: bool = True, leaf_forces: bool = True,
                trace_rate: float | None = None) -> RunRecord | None:
    """Integrate a passive run of ``duration`` [s] in C; the raw record (and ``setup.qpos_trace``).

    Parameters
    ----------
    setup : truckride.truck.setup.TruckSetup
    on_chunk : callable, optional
        ``on_chunk(k0, record)`` with the :class:`RunRecord` of control instants k0 … k0 + len − 1
        (row 0, the equilibrium, comes first on its own).
    keep : bool
        Keep and return the whole record (False with ``on_chunk`` for long drives: returns None).
    leaf_forces : bool
        Record ``qfrc_constraint`` for the leaf-force channels.
    trace_rate : float, optional
        Keep ``qpos`` at this rate [Hz] in ``setup.qpos_trace`` (video); a divisor of the control rate.
    """
    from mujoco.batch import Batch

    if setup.stepped is not None:
        raise InputError(f"{setup.stepped}: engine 'rollout' cannot step it; "
                         "use engine 'compiled' (the default for such a truck)")
    T, n = setup.n_periods(duration)
    m, d = setup.model, setup.data
    every = setup.trace_every(trace_rate)
    setup.reset()
    nsub, nc = setup.nsub, len(setup.corners)
    per = max(1, CHUNK_STEPS // nsub)
    sched = TireSchedule(setup, n, None if keep else per + 1)
    trace = None
    if every:
        trace = np.empty((n // every + 1, m.nq))
        trace[0] = d.qpos

    def part(k0, sd_rows, qc_rows):
        rows = sd_rows.shape[0]
        fric = friction_from_qfrc(setup, qc_rows) if leaf_forces else None
        hx, z, _ = sched.rows(k0, k0 + rows)
        return RunRecord(sd_rows, fric, np.zeros((rows, nc)), z, hx, "rollout", qc_rows)

    rec_sd = np.empty((n + 1, m.nsensordata)) if keep else None
    # the leaves' friction solved chunk by chunk: (n + 1, n_corners) kept, not qfrc_constraint's nv columns
    rec_fr = np.empty((n + 1, len(setup.corners))) if keep and leaf_forces else None
    rec_qc = np.empty((n + 1, m.nv)) if keep else None  # the energy balance's friction term
    if keep:
        rec_sd[0] = d.sensordata
        rec_qc[0] = d.qfrc_constraint
        if leaf_forces:
            rec_fr[0] = friction_from_qfrc(setup, d.qfrc_constraint[None, :])[0]
    if on_chunk is not None:
        on_chunk(0, part(0, d.sensordata.copy()[None, :], d.qfrc_constraint.copy()[None, :]))
    b = Batch(m, nsim=1, nthread=1, persistent=True)
    load_batch_state(b, [setup])
    record = ["sensordata", "qfrc_constraint"] + (["qpos"] if every else [])
    for k, kp, out in rollout_chunks(b, [setup], n, lambda k, kp: sched.rows(k, k + kp)[2][None], record, per):
        sd_rows = out["sensordata"][0, nsub - 1::nsub]
        qc_rows = out["qfrc_constraint"][0, nsub - 1::nsub]
        if keep:
            rec_sd[k + 1:k + 1 + kp] = sd_rows
            rec_qc[k + 1:k + 1 + kp] = qc_rows
            if leaf_forces:
                rec_fr[k + 1:k + 1 + kp] = friction_from_qfrc(setup, qc_rows)
        if on_chunk is not None:
            on_chunk(k + 1, part(k + 1, sd_rows, qc_rows))
        if every:
            q = out["qpos"][0, nsub - 1::nsub]  # instants k+1 … k+kp
            ks = np.arange(k + 1, k + kp + 1)
            sel = ks % every == 0
            trace[ks[sel] // every] = q[sel]
    # leave the set-up's data at the final state, as the loop does
    for f in ("qpos", "qvel", "act", "qacc_warmstart"):
        arr = b.bind(f)
        if arr.size:
            getattr(d, f)[:] = arr[0]
    d.time = n * nsub * m.opt.timestep
    setup.qpos_trace = trace
    if not keep:
        return None
    hx, z, _ = sched.rows(0, n + 1)
    return RunRecord(rec_sd, rec_fr, np.zeros((n + 1, nc)), z, hx, "rollout", rec_qc, (d.qpos.copy(), d.qvel.copy()))
