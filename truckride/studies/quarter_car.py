"""Quarter-car study of the semi-active control laws (thesis ch. 4, Figs. 4.16–4.39).

The plant is the Table 4.2 (Blanchard 2003) quarter car of :func:`truckride.modal.build_quarter_car`
with its passive damper removed: the whole damper force comes from a damper object of
:mod:`truckride.damper` driven by an :class:`~truckride.control.ECU`. Between plant samples the
linear part is advanced by its exact zero-order-hold discretisation (matrix exponential); the
road is held per plant step (``plant_dt``, default a quarter of the control period), the damper
is stepped once per control period with the true extension and rate at that instant and its
force held over the period (what :func:`truckride.modal.simulate_cosim` does, and what the
MuJoCo runner of :mod:`truckride.studies.mujoco_quarter_car` does too, so the two agree).

Everything is batched: ``n`` independent quarter cars (e.g. the frequencies of a sweep) run in
one loop as ``n`` "corners" of the same ECU, and several laws run in one loop too
(:func:`simulate_many`, :func:`transmissibility_many`; :func:`study` puts every law's input run
and its sweep into a single loop): each law gets its own block of corners through
:class:`~truckride.studies.stacking.StackedController`, and everything that is not the law —
plant, sensors, semi-active projection, inverse model, damper — is evaluated once per step for
all blocks. Per step, Python's overhead is what costs (a 4-state plant, a few NumPy calls per
law), so ``quarter-car --controller all`` takes one loop of 12 000 control periods instead of
twenty, about 6 times faster, with each law's numbers those of its own run
(``tests/studies/test_studies_fast.py`` holds them to a copy of the one-law loop).

Inputs: the thesis half-sine bump (eq. 4.42, ``h = 0.1`` m, ``L = 0.3`` m; at 60 km/h it lasts
18 ms) and ISO 8608 random roads (:func:`truckride.terrain.generate_road`).

Metrics (:func:`metrics`): peak and r.m.s. body acceleration, the ISO 2631-1 ``W_k`` weighted
r.m.s., settling time (bump only: last time the body displacement exceeds 5 % of its peak,
``settling_time``, which reproduces the thesis' reading of Figs. 4.16–4.27 — passive ≈ 2 s, on-off
skyhook ≈ 1 s, hybrids 0.3–1 s, continuous laws longer than passive; and the last time ``|ẍ1|``
exceeds 2 % of its peak, ``acc_settling_time``), peak body displacement, peak and r.m.s. wheel acceleration, peak and r.m.s. dynamic tire load, peak and
r.m.s. suspension travel, the share of control instants clipped by the semi-active constraint.

Transmissibility (:func:`transmissibility`): a stepped-sine sweep on the closed loop (all
frequencies at once), fundamental by least squares over whole periods of the steady state,
``|Ẍ1/Ẍ_r|`` (the usual acceleration transmissibility) and ``|Ẍ1/Ẍ2|`` (body over wheel, the
thesis' "transmissibility of acceleration between sprung and unsprung masses"). For the
homogeneous laws (every law here but the adaptive skyhook and the sensor noise) the result does
not depend on the amplitude: it is their describing function.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from truckride._validate import choice, positive
from truckride.control import ECU, SensorModel, get_controller
from truckride.control.base import Controller
from truckride.errors import InputError, UnstableSimulationError
from truckride.params import QuarterCarParams, load_quarter_car
from truckride.signals import Signals

__all__ = [
    "QuarterCarRun",
    "make_damper",
    "simulate",
    "simulate_many",
    "bump_input",
    "random_input",
    "metrics",
    "transmissibility",
    "transmissibility_many",
    "study",
    "ranking_table",
    "plot_study",
    "DAMPERS",
    "METRICS",
]

DAMPERS = ("ideal", "onoff")
#: metric name -> unit (lower is better for all)
METRICS = {
    "body_acc_peak": "m/s^2", "body_acc_rms": "m/s^2", "body_acc_wk_rms": "m/s^2", "settling_time": "s",
    "acc_settling_time": "s",
    "body_disp_peak": "m", "wheel_acc_peak": "m/s^2", "wheel_acc_rms": "m/s^2", "tire_load_peak": "N",
    "tire_load_rms": "N", "travel_peak": "m", "travel_rms": "m", "clip_fraction": "-",
}
CHANNELS = ("body_acc", "wheel_acc", "body_disp", "wheel_disp", "travel", "travel_rate", "tire_force",
            "f_wanted", "f_target", "f_delivered", "clipped", "road_z")
UNITS = {"body_acc": "m/s^2", "wheel_acc": "m/s^2", "body_disp": "m", "wheel_disp": "m", "travel": "m",
         "travel_rate": "m/s", "tire_force": "N", "f_wanted": "N", "f_target": "N", "f_delivered": "N",
         "clipped": "-", "road_z": "m"}


def _params(params) -> QuarterCarParams:
    return params if isinstance(params, QuarterCarParams) else load_quarter_car(params)


def make_damper(kind: str = "ideal", params="thesis"):
    """The controllable damper of the study: ``ideal`` (c_min…c_max) or ``onoff`` (Table 4.2 range)."""
    from truckride.damper import IdealVariableDamper, OnOffDamper

    choice("damper", kind, DAMPERS)
    p = _params(params)
    return (IdealVariableDamper if kind == "ideal" else OnOffDamper)(p.c_min, p.c_max)


@dataclass
class QuarterCarRun:
    """Batched result: ``t`` (nt,) and each channel (nt, n)."""

    t: np.ndarray
    channels: dict
    meta: dict

    def signals(self, j: int = 0) -> Signals:
        """Case ``j`` as :class:`~truckride.signals.Signals`."""
        return Signals(self.t, {k: v[:, j].astype(float) for k, v in self.channels.items()},
                       dict(UNITS), dict(self.meta))


def _plant(p: QuarterCarParams):
    from truckride.modal import build_quarter_car

    model = build_quarter_car(p, damping=0.0)
    return model


def simulate(controller: Controller | str, road_z, road_v=None, *, plant_dt: float = 2.5e-4,
             control_rate: float = 1000.0, params="thesis", damper="ideal", sensors: SensorModel | None = None,
             record_every: int | None = None, meta: dict | None = None) -> QuarterCarRun:
    """Closed-loop response of ``n`` independent quarter cars to road inputs.

    The one-law case of :func:`simulate_many` (the same loop, the same numbers as before it
    existed: ``tests/studies/test_studies_fast.py`` keeps a copy of the original loop).

    Parameters
    ----------
    controller : Controller or str
        A law or its registry name.
    road_z : array_like, shape (nt,) or (nt, n)
        Road height under the tire at the plant samples [m] (spacing ``plant_dt``).
    road_v : array_like, optional
        Road velocity [m/s] (enters only through a tire damper; default its finite difference).
    plant_dt : float
        Plant sample period [s]; the control period ``1/control_rate`` must be a whole multiple.
    damper : str or Damper
        ``ideal``, ``onoff`` or a :class:`truckride.damper.Damper`.
    sensors : SensorModel, optional
    record_every : int, optional
        Record every this many plant samples (default: once per control period).

    Returns
    -------
    QuarterCarRun
        Channels (see :data:`CHANNELS`): ``body_acc``, ``wheel_acc`` [m/s²], ``body_disp``,
        ``wheel_disp``, ``travel`` (extension ``x1 - x2``) [m], ``travel_rate`` [m/s],
        ``tire_force`` (dynamic, compression +) [N], ``f_wanted``/``f_target``/``f_delivered``
        [N] (tension +), ``clipped`` (0/1), ``road_z`` [m].
    """
    return simulate_many([controller], road_z, road_v, plant_dt=plant_dt, control_rate=control_rate,
                         params=params, damper=damper, sensors=sensors, record_every=record_every,
                         meta=meta)[0]


def simulate_many(controllers, road_z, road_v=None, *, plant_dt: float = 2.5e-4, control_rate: float = 1000.0,
                  params="thesis", damper="ideal", sensors: SensorModel | None = None,
                  record_every: int | None = None, meta: dict | None = None, channels=CHANNELS,
                  record_from: int = 0) -> list[QuarterCarRun]:
    """:func:`simulate` for several laws on the same road, stepped together in one loop.

    Law ``i`` drives its own ``n`` quarter cars (the road's columns); one ECU
    (:class:`~truckride.studies.stacking.StackedController`), one damper and one plant serve
    all ``k n`` of them, so the per-step Python cost of the loop, the sensor model, the
    semi-active projection, the inverse model and the damper is paid once per step instead of
    once per law. Everything but the laws is element-wise and the plant products are taken
    law by law (one stacked ``matmul`` over ``(k, n, 4)`` blocks, which equals the ``(n, 4)``
    products of single runs bit for bit), so each returned run is what :func:`simulate` gives
    for that law alone, bit for bit with the default damper and sensors
    (``tests/studies/test_studies_fast.py``).

    Parameters
    ----------
    controllers : sequence of Controller or str
        Laws or registry names; each object must appear once (laws keep per-run state).
    road_z, road_v, plant_dt, control_rate, params, damper, sensors, record_every, meta
        As :func:`simulate`; the damper object (if one is given) is shared by all laws, one
        entry per corner. A noisy sensor model is copied per law
        (:class:`~truckride.studies.stacking.StackedSensors`) so that each law sees the noise of
        a run of its own.
    channels : sequence of str
        Channels to record (default all of :data:`CHANNELS`).
    record_from : int
        First plant sample to record (the runs' ``t`` then starts at the first recorded
        sample); for analyses that read only the end of a long run.

    Returns
    -------
    list of QuarterCarRun
        One per law, in order.

    Raises
    ------
    InputError
        Bad road, step or channel name (one line).
    UnstableSimulationError
        A state went non-finite (the message names the first law that did).
    """
    group = _group(road_z, road_v, plant_dt, record_every, channels, record_from, meta)
    return _simulate_groups(controllers, [group], control_rate=control_rate, params=params, damper=damper,
                            sensors=sensors)[0]


def _group(road_z, road_v, plant_dt, record_every, channels, record_from, meta) -> dict:
    """One input of :func:`_simulate_groups`, checked: road ``(nt, n)``, its step and what to record."""
    zr = np.asarray(road_z, dtype=float)
    if zr.ndim == 1:
        zr = zr[:, None]
    if zr.ndim != 2 or zr.shape[0] < 2 or not np.all(np.isfinite(zr)):
        raise InputError(f"road_z must be finite with shape (nt,) or (nt, n), nt >= 2, got {np.shape(road_z)}")
    h = positive("plant_dt", plant_dt, "s")
    if road_v is None:
        vr = np.gradient(zr, h, axis=0)
    else:
        vr = np.asarray(road_v, dtype=float).reshape(zr.shape)
    chans = list(channels)
    for c in chans:
        choice("channel", c, CHANNELS)
    return {"zr": zr, "vr": vr, "h": h, "record_every": record_every, "channels": chans,
            "record_from": int(record_from), "meta": meta}


def _simulate_groups(controllers, groups, *, control_rate, params, damper, sensors,
                     progress=None) -> list[list[QuarterCarRun]]:
    """Every law on every input group in one loop at the control rate.

    Corner layout, law-major: law ``i`` owns ``n_tot = Σ n_g`` corners, group ``g`` the block
    ``off_g … off_g + n_g - 1`` of them, so each law is one contiguous slice for the ECU and
    each group a ``(k, n_g, ·)`` view for the plant. Groups may have different plant steps
    (the bump's 0.25 ms, the sweep's 1 ms) and lengths: per control period each advances its
    own ``nsub_g`` exact-ZOH sub-steps with its own matrices, with the damper force held, as
    :func:`simulate` does. A group whose road has ended is held at its last road sample and
    keeps running closed-loop, unrecorded, until the longest group ends (its corners must stay
    finite for the shared ECU; the quarter car at rest does). ``progress(fraction)``, if given,
    is called about 100 times as the loop advances.
    """
    from truckride.control.stacking import StackedController, StackedSensors, needs_own_sensors

    p = _params(params)
    ctrls = [get_controller(c, p) if isinstance(c, str) else c for c in controllers]
    if not ctrls:
        raise InputError("at least one controller is needed")
    dmp = make_damper(damper, p) if isinstance(damper, str) else damper
    L = len(ctrls)
    sizes = [g["zr"].shape[1] for g in groups]
    n_tot = sum(sizes)
    N = L * n_tot
    # One law with one group runs as before (its own law object); else the stacked controller.
    ctrl = ctrls[0] if L == 1 else StackedController(ctrls, n_tot)
    sens = sensors
    if needs_own_sensors(sensors) and (L > 1 or len(groups) > 1):
        sens = StackedSensors(sensors, sizes * L)  # one copy per (law, group) block, in corner order
    ecu = ECU(ctrl, dmp, control_rate=control_rate, sensors=sens)
    model = _plant(p)
    C, D = model.C, model.D  # outputs body_acc, wheel_acc, body_disp, susp_defl, susp_rate, tire_force
    CT, DT = C.T.copy(), D.T.copy()
    G = []
    off = 0
    for g, n in zip(groups, sizes, strict=True):
        h = g["h"]
        nsub_f = ecu.dt / h
        nsub = int(round(nsub_f))
        if nsub < 1 or abs(nsub_f - nsub) > 1e-6:
            raise InputError(f"control period {ecu.dt:g} s must be a whole multiple of plant_dt {h:g} s")
        rec = nsub if g["record_every"] is None else int(g["record_every"])
        nt = g["zr"].shape[0]
        nrec_all = (nt - 1) // rec + 1
        r0 = min(max(0, -(-g["record_from"] // rec)), nrec_all - 1)  # first record (in records)
        Ad, Bd = model.discretize(h)
        Ah, Bh = model.discretize(nsub * h)
        G.append({**g, "n": n, "sl": slice(off, off + n), "nsub": nsub, "rec": rec, "nt": nt, "r0": r0,
                  "k0": r0 * rec, "nrec_all": nrec_all, "AdT": Ad.T.copy(), "BdT": Bd.T.copy(),
                  "held": (Ah.T.copy(), Bh.T.copy()),
                  "out": {c: np.empty((nrec_all - r0, L, n)) for c in g["channels"] if c != "road_z"}})
        off += n
    ecu.reset(N)
    x3 = np.zeros((L, n_tot, 4))
    U3 = np.empty((L, n_tot, 3))
    y3 = np.empty((L, n_tot, 6))
    x, U, y = x3.reshape(N, 4), U3.reshape(N, 3), y3.reshape(N, 6)  # views of the same memory
    F = np.zeros(N)
    ones = np.ones(N)
    n_ctrl = max((g["nt"] - 1) // g["nsub"] + 1 for g in G)
    t_of = G[0]["nsub"] * G[0]["h"]  # the ECU's clock: simulate's k h of the first group
    # Per group, what the loop reads, unpacked once (no dictionary look-ups per step).
    loop = [(g["sl"], g["zr"], g["vr"], g["nsub"], g["rec"], g["nt"], g["k0"], g["r0"], g["AdT"], g["BdT"],
             g["held"], list(g["out"].items())) for g in G]
    tick = max(1, n_ctrl // 100)
    for c in range(n_ctrl):
        if progress is not None and c % tick == 0:
            progress(c / n_ctrl)
        for sl, zr, vr, nsub, _, nt, *_ in loop:  # every group's road now (held after its end)
            k = min(c * nsub, nt - 1)
            U3[:, sl, 0], U3[:, sl, 1] = zr[k], vr[k]
        U[:, 2] = F
        for sl, *_ in loop:  # the outputs group by group: the (k, n_g, 4) products of single runs
            y3[:, sl] = x3[:, sl] @ CT + U3[:, sl] @ DT
        defl, rate = -y[:, 3], -y[:, 4]
        cmd = ecu.update(c * t_of, y[:, 0], y[:, 1], defl, rate, x[:, 2])
        # The damper sees the true extension and rate now; its force is held for the period.
        F = np.asarray(dmp.step(defl, rate, ecu.dt, cmd), dtype=float) * ones
        U[:, 2] = F
        for sl, zr, vr, nsub, rec, nt, k0, r0, AdT, BdT, held, outs in loop:
            kc = c * nsub
            if kc >= nt:
                # Past its road: with road and force held, one exact step of the control period
                # is the nsub sub-steps (to rounding); these corners are no longer recorded.
                x3[:, sl] = x3[:, sl] @ held[0] + U3[:, sl] @ held[1]
                continue
            for k in range(kc, kc + nsub):
                if k > kc and k < nt:
                    U3[:, sl, 0], U3[:, sl, 1] = zr[k], vr[k]
                if k % rec == 0 and k0 <= k < nt:
                    yg = x3[:, sl] @ CT + U3[:, sl] @ DT
                    xg = x3[:, sl]
                    r = k // rec - r0
                    for name, o in outs:
                        o[r] = _channel(name, yg, xg, ecu, F, L, n_tot, sl)
                x3[:, sl] = x3[:, sl] @ AdT + U3[:, sl] @ BdT
        if c % 250 == 0 and not np.all(np.isfinite(x)):
            bad = int(np.argmax(~np.all(np.isfinite(x), axis=1))) // n_tot
            raise UnstableSimulationError(f"quarter car under {ctrls[bad].name} went unstable at "
                                          f"t = {c * ecu.dt:.4g} s")
    results = []
    for g in G:
        t = (np.arange(g["nrec_all"]) * g["rec"] * g["h"])[g["r0"]:]
        road = g["zr"][g["k0"]::g["rec"]][:t.size]
        runs = []
        for i, ct in enumerate(ctrls):
            ch = {name: np.ascontiguousarray(o[:, i]) for name, o in g["out"].items()}
            if "road_z" in g["channels"]:
                ch["road_z"] = road.copy()
            ch = {name: ch[name] for name in g["channels"]}  # the order asked for
            info = {"model": "quarter car (thesis Table 4.2)", "controller": ct.name, "control_rate": control_rate,
                    "plant_dt": g["h"], "damper": type(dmp).__name__, **(g["meta"] or {})}
            runs.append(QuarterCarRun(t, ch, info))
        results.append(runs)
    return results


def _channel(name: str, y, x, ecu, F, L, n_tot, sl):
    """One recorded channel of a group, ``(k, n_g)``, from its outputs ``y`` and states ``x``."""
    if name == "body_acc":
        return y[:, :, 0]
    if name == "wheel_acc":
        return y[:, :, 1]
    if name == "body_disp":
        return y[:, :, 2]
    if name == "wheel_disp":
        return x[:, :, 1]
    if name == "travel":
        return -y[:, :, 3]
    if name == "travel_rate":
        return -y[:, :, 4]
    if name == "tire_force":
        return y[:, :, 5]
    a = F if name == "f_delivered" else getattr(ecu, name)  # f_wanted, f_target, clipped
    return a.reshape(L, n_tot)[:, sl]


def bump_input(speed: float, *, duration: float = 4.0, t0: float = 0.1, plant_dt: float = 2.5e-4,
               height: float = 0.1, length: float = 0.3):
    """Thesis eq. 4.42/4.43 half-sine bump at ``speed`` [m/s]: ``(t, z_r, ż_r)`` at ``plant_dt``."""
    from truckride.terrain import half_sine_bump_time

    v = positive("speed", speed, "m/s")
    t = np.arange(int(round(positive("duration", duration, "s") / plant_dt)) + 1) * plant_dt
    z = half_sine_bump_time(t, v, height=height, length=length, t0=t0)
    tau = t - t0
    inside = (tau >= 0) & (tau <= length / v)
    zd = np.where(inside, height * math.pi * v / length * np.cos(math.pi * v * tau / length), 0.0)
    return t, z, zd


def random_input(speed: float, road_class: str = "A", *, duration: float = 10.0, plant_dt: float = 2.5e-4,
                 seed: int = 1):
    """ISO 8608 random road of ``road_class`` at ``speed`` [m/s]: ``(t, z_r, ż_r)`` at ``plant_dt``."""
    from truckride.terrain import generate_road, wheel_inputs

    v = positive("speed", speed, "m/s")
    T = positive("duration", duration, "s")
    dx = 0.05
    prof = generate_road(road_class, length=v * T + 2.0, dx=dx, seed=seed)
    w = wheel_inputs(prof, v, [0.0], 1.0 / plant_dt, T)
    z = w["z_axle1_left"]
    return w.t, z - z[0], w["zdot_axle1_left"]


def metrics(run: QuarterCarRun, j: int = 0, *, transient: bool = True, t_start: float = 0.0) -> dict:
    """The study's metrics of case ``j`` (see the module notes), as floats in SI units."""
    from truckride.comfort import weight

    t = run.t
    c = {k: v[:, j] for k, v in run.channels.items()}
    fs = 1.0 / (t[1] - t[0])
    a = c["body_acc"]
    peak = float(np.max(np.abs(a)))
    out = {
        "body_acc_peak": peak,
        "body_acc_rms": float(np.sqrt(np.mean(a**2))),
        "body_acc_wk_rms": float(np.sqrt(np.mean(weight(a, fs, "Wk") ** 2))),
        "settling_time": None,
        "body_disp_peak": float(np.max(np.abs(c["body_disp"]))),
        "wheel_acc_peak": float(np.max(np.abs(c["wheel_acc"]))),
        "wheel_acc_rms": float(np.sqrt(np.mean(c["wheel_acc"] ** 2))),
        "tire_load_peak": float(np.max(np.abs(c["tire_force"]))),
        "tire_load_rms": float(np.sqrt(np.mean(c["tire_force"] ** 2))),
        "travel_peak": float(np.max(np.abs(c["travel"]))),
        "travel_rms": float(np.sqrt(np.mean(c["travel"] ** 2))),
        "clip_fraction": float(np.mean(c["clipped"])),
    }
    out["acc_settling_time"] = None
    if transient and peak > 0:
        out["settling_time"] = _settle(t, c["body_disp"], 0.05, t_start)
        out["acc_settling_time"] = _settle(t, a, 0.02, t_start)
    return out


def _settle(t, x, band, t_start):
    """Last time after ``t_start`` at which ``|x|`` exceeds ``band`` × its peak [s]."""
    ax = np.abs(x)
    above = np.nonzero(ax > band * ax.max())[0]
    return float(t[above[-1]] - t_start) if above.size else 0.0


def transmissibility(controller: Controller | str, freqs=None, *, params="thesis", damper="ideal",
                     duration: float = 12.0, window: float = 4.0, velocity_amplitude: float = 0.05,
                     max_amplitude: float = 0.01, control_rate: float = 1000.0, plant_dt: float = 1e-3,
                     sensors: SensorModel | None = None) -> dict:
    """Closed-loop acceleration transmissibility by a stepped-sine sweep (all frequencies at once).

    The road at ``f`` has amplitude ``min(max_amplitude, velocity_amplitude/(2πf))`` [m]. After
    ``duration - window`` seconds of run-in the fundamental of each channel is fitted by least
    squares over the whole periods inside the last ``window`` seconds.

    Returns
    -------
    dict
        ``freq`` [Hz], ``body_road`` = ``|Ẍ1/Ẍ_r|`` [-], ``body_wheel`` = ``|Ẍ1/Ẍ2|`` [-],
        ``travel_road`` = ``|(X1-X2)/X_r|`` [-], ``tire_road`` = ``|F_t/X_r|`` [N/m].
    """
    return transmissibility_many([controller], freqs, params=params, damper=damper, duration=duration,
                                 window=window, velocity_amplitude=velocity_amplitude,
                                 max_amplitude=max_amplitude, control_rate=control_rate, plant_dt=plant_dt,
                                 sensors=sensors)[0]


#: The keyword defaults of :func:`transmissibility`, which :func:`study` sweeps with (a test
#: keeps the two equal).
SWEEP_DEFAULTS = {"duration": 12.0, "window": 4.0, "velocity_amplitude": 0.05, "max_amplitude": 0.01,
                  "control_rate": 1000.0, "plant_dt": 1e-3}

#: The channels the sweep fits (all it records).
_SWEEP_CHANNELS = ("body_acc", "wheel_acc", "travel", "tire_force")


def transmissibility_many(controllers, freqs=None, *, params="thesis", damper="ideal", duration: float = 12.0,
                          window: float = 4.0, velocity_amplitude: float = 0.05, max_amplitude: float = 0.01,
                          control_rate: float = 1000.0, plant_dt: float = 1e-3,
                          sensors: SensorModel | None = None) -> list[dict]:
    """:func:`transmissibility` of several laws, all laws and all frequencies in one loop.

    The sweep of every law is one block of :func:`simulate_many`: ``k`` laws × ``n``
    frequencies quarter cars stepped together. Only the four fitted channels are recorded, and
    only over the fit window (the samples the fit reads are the same, so is the fit). With
    blocks of more than one frequency each result is bit for bit that of
    :func:`transmissibility` for the law alone (see :func:`simulate_many`).

    Returns
    -------
    list of dict
        One :func:`transmissibility` result per law, in order.
    """
    group, fit = _sweep_group(freqs, duration=duration, window=window, velocity_amplitude=velocity_amplitude,
                              max_amplitude=max_amplitude, control_rate=control_rate, plant_dt=plant_dt)
    runs = _simulate_groups(controllers, [group], control_rate=control_rate, params=params, damper=damper,
                            sensors=sensors)[0]
    return [_sweep_fit(run, *fit) for run in runs]


def _sweep_group(freqs, *, duration, window, velocity_amplitude, max_amplitude, control_rate, plant_dt):
    """The stepped-sine input as a group of :func:`_simulate_groups`, and what its fit needs."""
    f = np.geomspace(0.5, 25.0, 30) if freqs is None else np.asarray(freqs, dtype=float)
    if f.ndim != 1 or f.size < 1 or np.any(~np.isfinite(f)) or np.any(f <= 0) or np.any(f > control_rate / 10):
        raise InputError(f"sweep frequencies must be > 0 and <= control_rate/10 = {control_rate / 10:g} Hz")
    amp = np.minimum(max_amplitude, velocity_amplitude / (2 * np.pi * f))
    t = np.arange(int(round(duration / plant_dt)) + 1) * plant_dt
    w = 2 * np.pi * f
    z = amp * np.sin(np.outer(t, w))
    zd = amp * w * np.cos(np.outer(t, w))
    # The record times of simulate (once per control period) and, per frequency, the first
    # sample of its fit window: nothing before the earliest of them is read, so nothing before
    # it is kept (the fit sees the same samples, so it gives the same numbers).
    ecu_dt = 1.0 / positive("control_rate", control_rate, "Hz")
    rec = max(1, int(round(ecu_dt / positive("plant_dt", plant_dt, "s"))))
    tr = np.arange((t.size - 1) // rec + 1) * rec * plant_dt
    sels = [tr >= tr[-1] - max(1, int(math.floor(window * fi))) / fi + 1e-12 for fi in f]
    r0 = min(int(np.argmax(sel)) for sel in sels)
    group = _group(z, zd, plant_dt, None, _SWEEP_CHANNELS, r0 * rec, None)
    return group, (f, w, amp, [sel[r0:] for sel in sels])


def _sweep_fit(run: QuarterCarRun, f, w, amp, sels) -> dict:
    """Least-squares fundamentals of one sweep run (``sels``: each frequency's window on ``run.t``)."""
    tr = run.t
    res = {"freq": f, "body_road": np.empty(f.size), "body_wheel": np.empty(f.size),
           "travel_road": np.empty(f.size), "tire_road": np.empty(f.size)}
    for i, sel in enumerate(sels):
        ts = tr[sel]
        basis = np.column_stack([np.sin(w[i] * ts), np.cos(w[i] * ts)])

        def amp_of(ch, _basis=basis, _sel=sel, _i=i):
            coef, *_ = np.linalg.lstsq(_basis, run.channels[ch][_sel, _i], rcond=None)
            return float(np.hypot(*coef))

        ab, aw = amp_of("body_acc"), amp_of("wheel_acc")
        ar = amp[i] * w[i] ** 2
        res["body_road"][i] = ab / ar
        res["body_wheel"][i] = ab / aw if aw > 0 else math.inf
        res["travel_road"][i] = amp_of("travel") / amp[i]
        res["tire_road"][i] = amp_of("tire_force") / amp[i]
    return res


#: How :func:`study` runs its laws.
METHODS = ("stacked", "reference")


def study(controllers=("passive",), *, input: str = "bump", speed: float = 60 / 3.6, road_class: str = "A",
          params="thesis", damper="ideal", seed: int = 1, duration: float | None = None, sweep: bool = True,
          sensors: SensorModel | None = None, freqs=None, method: str = "stacked", progress=None) -> dict:
    """Run every controller on one input; metrics, ranking and (optionally) transmissibility.

    Parameters
    ----------
    controllers : sequence of str
        Registry names (``"all"`` for every registered law).
    input : {"bump", "random"}
        Thesis eq. 4.42 bump or ISO 8608 road of ``road_class``.
    speed : float
        [m/s].
    method : {"stacked", "reference"}
        ``stacked`` (default): every law on the input and on the sweep in one loop (the input
        and the 30 sweep frequencies are two groups of each law's corners, see
        :func:`simulate_many`); about 6 times faster for the whole registry.
        ``reference``: one law after another (:func:`simulate`, :func:`transmissibility`),
        the original path. The results agree to rounding: the sweep bit for bit, the input
        runs to ~1e-13 (a law with matrix products of its own, the H∞ designs, multiplies
        31 corners at once instead of 1); ``tests/studies/test_studies_fast.py`` holds the
        metrics to 1e-9 relative.
    progress : callable, optional
        Called with the fraction of the simulation done [0-1] as it advances, and with 1.0 at
        its end (the CLI's progress bar).

    Returns
    -------
    dict
        ``metrics`` (name -> dict), ``runs`` (name -> QuarterCarRun), ``transmissibility``
        (name -> dict, if ``sweep``), ``ranking`` (list of names by body acceleration r.m.s.),
        ``warnings`` (name -> list of str: :func:`truckride.modal.quarter_car.quarter_car_range_warnings`
        of the law's input run, the linear tire's negative force and travel beyond the default
        clearances; empty when it stayed in range), ``meta``.
    """
    from truckride.control import controller_names

    choice("input", input, ("bump", "random"))
    choice("study method", method, METHODS)
    params = _params(params)  # loaded once, not once per law
    names = controller_names() if controllers == "all" or controllers == ["all"] else list(controllers)
    for n in names:
        get_controller(n, params)  # fail on a bad name before any work
    # The 18 ms bump needs a fine road sampling; an ISO road at 1 kHz is smooth enough.
    dt = 2.5e-4 if input == "bump" else 1e-3
    if input == "bump":
        T = 4.0 if duration is None else duration
        t, z, zd = bump_input(speed, duration=T, plant_dt=dt)
        t0 = 0.1
    else:
        T = 10.0 if duration is None else duration
        t, z, zd = random_input(speed, road_class, duration=T, plant_dt=dt, seed=seed)
        t0 = 0.0
    meta = {"input": input, "speed_kmh": round(speed * 3.6, 3), "road": road_class if input == "random" else "bump",
            "seed": seed if input == "random" else None}
    kw = {"params": params, "damper": damper, "sensors": sensors}
    if method == "stacked":
        # One loop for everything: the input and the sweep are two groups of corners of every
        # law (a fresh law object per name: a name given twice must not share one law's state).
        groups = [_group(z, zd, dt, None, CHANNELS, 0, meta)]
        if sweep:
            sg, fit = _sweep_group(freqs, **SWEEP_DEFAULTS)
            groups.append(sg)
        # 1 kHz: simulate's default control rate, which the reference path's input runs at
        out = _simulate_groups([get_controller(n, params) for n in names], groups, control_rate=1000.0,
                               progress=progress, **kw)
        runs = dict(zip(names, out[0], strict=True))
        trans = dict(zip(names, (_sweep_fit(r, *fit) for r in out[1]), strict=True)) if sweep else {}
    else:
        runs, trans = {}, {}
        for i, n in enumerate(names):
            if progress is not None:
                progress(i / len(names))
            runs[n] = simulate(n, z, zd, plant_dt=dt, meta=meta, **kw)
            if sweep:
                trans[n] = transmissibility(n, freqs, **SWEEP_DEFAULTS, **kw)
    if progress is not None:
        progress(1.0)
    mets = {}
    for n in names:
        mets[n] = metrics(runs[n], transient=input == "bump", t_start=t0)
        if sweep:
            mets[n]["transmissibility_peak"] = float(np.max(trans[n]["body_road"]))
    ranking = sorted(names, key=lambda k: mets[k]["body_acc_rms"])
    from truckride.modal.quarter_car import quarter_car_range_warnings

    # range warnings of each law's input run (not of the sweep: its amplitudes are the sweep's choice)
    warns = {n: quarter_car_range_warnings(runs[n].signals(0), params) for n in names}
    return {"metrics": mets, "runs": runs, "transmissibility": trans, "ranking": ranking, "meta": meta,
            "warnings": warns}


def ranking_table(result: dict, *, reference: str = "passive") -> str:
    """Text table: one row per controller, sorted by body acceleration r.m.s., % vs the reference."""
    mets = result["metrics"]
    ref = mets.get(reference)
    cols = [("body_acc_rms", "a_rms", 1.0), ("body_acc_peak", "a_peak", 1.0), ("body_acc_wk_rms", "a_wk", 1.0),
            ("settling_time", "t_set", 1.0), ("acc_settling_time", "t_set_a", 1.0), ("body_disp_peak", "x1_pk[mm]", 1e3),
            ("wheel_acc_rms", "a2_rms", 1.0), ("tire_load_rms", "Ft_rms", 1.0), ("tire_load_peak", "Ft_pk", 1.0),
            ("travel_peak", "trav[mm]", 1e3), ("clip_fraction", "clip", 1.0)]
    if any("transmissibility_peak" in m for m in mets.values()):
        cols.append(("transmissibility_peak", "T_max", 1.0))
    head = f"{'#':>2} {'controller':<20}" + "".join(f"{h:>10}" for _, h, _ in cols) + f"{'a_rms vs ref':>14}"
    lines = [head, "-" * len(head)]
    for i, n in enumerate(result["ranking"], 1):
        m = mets[n]
        row = f"{i:>2} {n:<20}"
        for k, _, s in cols:
            v = m.get(k)
            row += f"{'-':>10}" if v is None else f"{v * s:>10.3g}"
        if ref and ref["body_acc_rms"] > 0:
            row += f"{100 * (m['body_acc_rms'] / ref['body_acc_rms'] - 1):>+13.1f}%"
        elif ref:  # the reference did not move (an input that ends before it starts)
            row += f"{'-':>14}"
        lines.append(row)
    meta = result["meta"]
    what = "half-sine bump" if meta["input"] == "bump" else f"ISO 8608 class {meta['road']} road (seed {meta['seed']})"
    lines.append(f"{what} at {meta['speed_kmh']:g} km/h; units SI (m/s^2, s, N) "
                 "unless marked; 'clip' = share of control instants the semi-active constraint clipped")
    return "\n".join(lines)


def plot_study(result: dict, path=None):
    """Figure in the style of thesis Figs. 4.16–4.27: time histories, transmissibility, ranking."""
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(result["runs"])
    cmap = plt.get_cmap("tab20")
    fig, axs = plt.subplots(2, 3, figsize=(16, 9))
    panels = [("body_acc", "body acceleration [m/s²]"), ("wheel_acc", "unsprung acceleration [m/s²]"),
              ("body_disp", "body displacement [m]"), ("tire_force", "dynamic tire load [N]")]
    for ax, (ch, lab) in zip(axs.flat[:4], panels, strict=True):
        for i, n in enumerate(names):
            r = result["runs"][n]
            lw = 1.6 if n == "passive" else 0.8
            ax.plot(r.t, r.channels[ch][:, 0], lw=lw, color="k" if n == "passive" else cmap(i % 20), label=n)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.3)
    if result["meta"]["input"] == "bump":
        for ax in axs.flat[:4]:
            ax.set_xlim(0, 2.5)
    ax = axs.flat[4]
    for i, n in enumerate(result["transmissibility"]):
        tr = result["transmissibility"][n]
        ax.loglog(tr["freq"], tr["body_road"], lw=1.6 if n == "passive" else 0.9,
                  color="k" if n == "passive" else cmap(i % 20), label=n)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("|body acc / road acc| [-]")
    ax.set_title("closed-loop transmissibility (stepped sine)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax = axs.flat[5]
    rk = result["ranking"]
    vals = [result["metrics"][n]["body_acc_rms"] for n in rk]
    ax.barh(range(len(rk)), vals, color=["k" if n == "passive" else "tab:blue" for n in rk])
    ax.set_yticks(range(len(rk)), rk, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("body acceleration r.m.s. [m/s²]")
    ax.grid(True, axis="x", alpha=0.3)
    axs.flat[0].legend(fontsize=6, ncol=2)
    m = result["meta"]
    what = "half-sine bump (eq. 4.42, 0.1 m x 0.3 m)" if m["input"] == "bump" else f"ISO 8608 class {m['road']} road"
    fig.suptitle(f"Quarter car (thesis Table 4.2, Blanchard 2003), {what} at "
                 f"{m['speed_kmh']:g} km/h: semi-active laws vs passive", fontsize=11)
    fig.tight_layout()
    if path is not None:
        from truckride._io import save_figure

        save_figure(fig, path)
        plt.close(fig)
    return fig
