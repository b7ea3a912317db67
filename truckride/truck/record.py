"""Raw per-period records of a truck run → the named, SI-unit channels of :class:`~truckride.signals.Signals`.

Every engine fills the same :class:`RunRecord` (one ``sensordata`` row per control instant, plus
what is not a sensor: leaf friction, plugin force, road and hub x) and :func:`to_signals` derives
the channels once, after the run.

Channels (SI; accelerations are accelerometer readings in the sensor's body frame minus their
static value, i.e. the dynamic specific force; x fwd, y left, z up):

* ``<site>_acc_{x,y,z}`` for ``seat``, ``cab_floor``, ``driver_{pelvis,torso,head}``,
  ``frame_<axle>``, ``frame_mid``, ``axle_<axle>`` [m/s²];
* ``susp_<axle>_<side>_defl`` leaf compression from static [m], ``..._vel`` [m/s];
* ``tire_<axle>_<side>_force`` vertical tire force [N] (≥ 0);
* ``damper_<axle>_<side>_force`` plugin force [N] (compression-positive direction);
* ``leaf_<axle>_<side>_force`` leaf force, spring + passive damper + inter-leaf friction [N]
  (pushing axle and frame apart: static load positive) — unless the run was asked not to
  record the friction-loss forces (``leaf_forces=False``);
* ``road_<axle>_<side>`` road height under the hub [m], ``hub_<axle>_<side>_x`` hub position
  along the road [m]; ``speed`` [m/s];
* ``seat_travel`` seat-suspension travel from mid-ride (``seat_z``, the static design position;
  positive up) [m] — the end-stops sit at ± ``SeatParams.clearance`` of it — and ``seat_vel``
  its rate [m/s];
* per trailer ``coupling_<trailer>_force``: the kingpin's vertical load on the towing unit [N]
  (the fifth wheel's plate spring, :mod:`truckride.truck.subsystems.trailer`), and the kingpin's
  accelerometer ``coupling_<trailer>_acc_{x,y,z}``.

``meta["engine"]`` names the engine that produced the run; ``meta["energy"]`` is the run's energy
balance (:func:`truckride.truck.energy.energy_of_record`; a rolling truck's, ``energy=False`` skips it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckride._validate import positive
from truckride.errors import InputError
from truckride.signals import Signals
from truckride.truck.addresses import site_channel
from truckride.truck.subsystems.trailer import coupling_load

__all__ = ["RunRecord", "channel_names", "to_signals", "resample", "concat_records"]


@dataclass
class RunRecord:
    """Raw records of one run, shape (n + 1, ·) rows at the control instants t_k = k T_c.

    Attributes
    ----------
    sensordata : ndarray (n + 1, nsensordata)
    leaf_friction : ndarray (n + 1, n_corners) or None
        Friction-loss force on each leaf tendon [N] (None: not recorded).
    damper : ndarray (n + 1, n_corners)
        Plugin force written to the damper actuators [N].
    road, hub_x : ndarray (n + 1, n_corners)
        Road height under each hub [m] and the hub's x [m].
    engine : str
        Which engine stepped the run.
    qfrc_constraint : ndarray (n + 1, nv) or None
        Generalised constraint forces of each row's step (friction losses) for the energy
        balance (:mod:`truckride.truck.energy`); None: not recorded (that term is then NaN).
    final_state : (qpos, qvel) or None
        The state after the run's last step (the engine's data at the end), for the energy balance's
        end; None: not given (the audit then reads the set-up's data, where the engines leave it).
    """

    sensordata: np.ndarray
    leaf_friction: np.ndarray | None
    damper: np.ndarray
    road: np.ndarray
    hub_x: np.ndarray
    engine: str
    qfrc_constraint: np.ndarray | None = None
    final_state: tuple | None = None


def concat_records(a: RunRecord, b: RunRecord) -> RunRecord:
    """``b``'s rows after ``a``'s (consecutive chunks of one run)."""
    fr = None if a.leaf_friction is None or b.leaf_friction is None else np.concatenate([a.leaf_friction,
                                                                                          b.leaf_friction])
    qc = (None if a.qfrc_constraint is None or b.qfrc_constraint is None
          else np.concatenate([a.qfrc_constraint, b.qfrc_constraint]))
    return RunRecord(np.concatenate([a.sensordata, b.sensordata]), fr, np.concatenate([a.damper, b.damper]),
                     np.concatenate([a.road, b.road]), np.concatenate([a.hub_x, b.hub_x]), b.engine, qc,
                     b.final_state)


def channel_names(setup, *, leaf_force: bool = True) -> list[str]:
    """Channel names of a run of ``setup`` in their fixed order."""
    names = []
    for s in setup.adr.acc_sites:
        base = site_channel(s)
        names += [f"{base}_acc_{a}" for a in "xyz"]
    for c in setup.corners:
        names += [f"susp_{c}_defl", f"susp_{c}_vel", f"tire_{c}_force", f"damper_{c}_force", f"road_{c}",
                  f"hub_{c}_x"] + ([f"leaf_{c}_force"] if leaf_force else [])
    names += ["speed", "seat_travel", "seat_vel"]
    names += [f"coupling_{t.name}_force" for t in setup.params.trailers]
    return names


def _unit(nm: str) -> str:
    if "_acc_" in nm:
        return "m/s^2"
    if nm.endswith(("_defl", "_x", "_travel")) or nm.startswith("road_"):
        return "m"
    return "m/s" if nm.endswith("_vel") or nm == "speed" else "N"


def to_signals(setup, rec: RunRecord, meta: dict | None = None, output_rate: float | None = None, *,
               energy: bool = True) -> Signals:
    """The channels of a run (module docstring) from its raw record; ``energy``: also its energy
    balance in ``meta["energy"]`` (:mod:`truckride.truck.energy`; None for a truck without the
    audit's sensors)."""
    m = setup.model
    sd = rec.sensordata
    n = sd.shape[0] - 1
    t = np.arange(n + 1) * setup.control_period
    names = channel_names(setup, leaf_force=rec.leaf_friction is not None)
    ch = {}
    for j, site in enumerate(setup.adr.acc_sites):
        base = site_channel(site)
        for c3, axn in enumerate("xyz"):
            ch[f"{base}_acc_{axn}"] = sd[:, setup.adr.acc_adr[j] + c3] - setup._static_acc[j, c3]
    for i, c in enumerate(setup.corners):
        L, v = sd[:, setup.adr.defl_adr[i]], sd[:, setup.adr.vel_adr[i]]
        ch[f"susp_{c}_defl"] = L - setup._static_defl[i]
        ch[f"susp_{c}_vel"] = v.copy()
        ch[f"tire_{c}_force"] = sd[:, setup.adr.tire_adr[i]].copy()
        ch[f"damper_{c}_force"] = rec.damper[:, i]
        ch[f"road_{c}"] = rec.road[:, i]
        ch[f"hub_{c}_x"] = rec.hub_x[:, i]
        if rec.leaf_friction is None:
            continue
        # leaf pushing apart (compression-positive): spring + damper − friction-loss force on the tendon
        lj = setup.truck_spec.leaf_joints.get(c)
        if lj is None:
            spring = setup.adr.leaf_k[i] * (L - setup.adr.leaf_L0[i])
        else:  # SAE 3-link: vertical force of the joint springs by virtual work, from their angles
            pa = sd[:, setup.sensor_adr(f"leaf_{c}_jointA")] - lj["rest"][0]
            pb = sd[:, setup.sensor_adr(f"leaf_{c}_jointB")] - lj["rest"][1]
            spring = lj["k_theta"] / lj["link"] * (pa - pb)
        ch[f"leaf_{c}_force"] = spring + setup.adr.leaf_c[i] * v - rec.leaf_friction[:, i]
    ch["speed"] = sd[:, setup.adr.speed_adr]
    ch["seat_travel"] = sd[:, setup.sensor_adr("seat_travel")].copy()
    ch["seat_vel"] = sd[:, setup.sensor_adr("seat_vel")].copy()
    for tr in setup.params.trailers:  # the kingpin load, down on the towing unit
        ch[f"coupling_{tr.name}_force"] = coupling_load(m, sd, tr.name)
    units = {nm: _unit(nm) for nm in names}
    tc = setup.timestep_choice
    info = {"model": f"mujoco truck ({setup.params.name})", "speed_kmh": round(setup.speed * 3.6, 3),
            "tire_patch_m": setup.tire_patch,
            "control_period": setup.control_period, "timestep": m.opt.timestep,
            "timestep_source": tc.source, "timestep_margin": tc.margin,
            "solver": setup.options.solver, "engine": rec.engine,
            "n_segments": setup.truck_spec.options.n_segments}
    if energy:
        from truckride.truck.energy import energy_of_record

        info["energy"] = energy_of_record(setup, rec)
    info.update(meta or {})
    sig = Signals(t, {nm: ch[nm] for nm in names}, units, info)
    if output_rate is not None:
        sig = resample(sig, output_rate)
    return sig.check_finite("MuJoCo truck")


def resample(sig: Signals, rate: float) -> Signals:
    """``sig`` at ``rate`` [Hz], a divisor of its rate, decimated with an anti-aliasing FIR."""
    from scipy.signal import resample_poly

    rate = positive("output_rate", rate, "Hz")
    q = sig.fs / rate
    if abs(q - round(q)) > 1e-9 or round(q) < 1:
        raise InputError(f"output_rate {rate:g} Hz must divide the control rate {sig.fs:g} Hz")
    q = int(round(q))
    if q == 1:
        return sig
    ch = {n: resample_poly(v, 1, q) for n, v in sig.channels.items()}
    nn = len(next(iter(ch.values())))
    t = sig.t[0] + np.arange(nn) * q * sig.dt
    return Signals(t, ch, dict(sig.units), dict(sig.meta, resampled_hz=rate))
