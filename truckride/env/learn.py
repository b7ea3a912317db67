"""Policy search for the linear semi-active policy: CMA-ES on random roads, evaluation on held-out ones.

Optimiser: CMA-ES (Hansen 2016; the ``cma`` package), a well-kept derivative-free method that
copes with the noisy, non-smooth ride objective (clipping makes it piecewise smooth) and needs no
gradient through MuJoCo.  Search space: θ of :class:`~truckride.control.linear_policy.LinearPolicy`
(2 axles × 6 gains), start θ = 0 (the passive damper), σ0 = 0.5.

Objective of a candidate, per generation: its seat vibration total value on ``roads_per_gen``
freshly drawn training roads (class uniform in B, C, D, seed from the training stream, one speed
per generation uniform in 40–90 km/h; all candidates of a generation on the same roads: common
random numbers), each divided by the passive truck's on the same road, averaged:
``J = mean_r a_v(θ, r) / a_v(passive, r)`` (< 1: better than passive).  a_v from the seat x, y,
z accelerations weighted Wd, Wd, Wk after a 0.5 s run-in, k = 1 (ISO 2631-1 comfort).  All
candidates × roads of a generation and the passive truck on each road run together on
:class:`~truckride.env.vector.VectorRide` (``mujoco.batch``, one vectorised policy evaluation per
period), which steps every truck the environment steps — the default truck's Fancher leaves and
load-scaled tire springs included (the batch engine runs those only with a compiled plugin, and the
policy has none).  a_v there is the environment's streamed weighting (:func:`_av_fleet`).

Held-out evaluation (:func:`compare`): road seeds ≥ 10⁹ (training seeds are < 10⁶), classes and
speeds listed, every controller on the same roads (``TruckSimulation.run``, engine ``auto``: the
compiled engine for the thesis laws, the Python loop for the policy; a_w after ``run_in`` from the
recorded signals, :func:`ride_metrics`).
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np

from truckride._validate import positive_int
from truckride.control.linear_policy import FEATURES, LinearPolicy
from truckride.errors import InputError

__all__ = ["train", "ride_metrics", "compare", "TRAIN_DEFAULTS", "COMPARE_CONTROLLERS"]

TRAIN_DEFAULTS = {"budget": 400, "popsize": 8, "roads_per_gen": 2, "duration": 4.0, "run_in": 0.5,
                  "classes": ("B", "C", "D"), "speed_range": (40 / 3.6, 90 / 3.6), "sigma0": 0.5, "seed": 1}
#: Controllers of the comparison (semi-active laws at truck scale, ideal damper) besides the learned policy.
COMPARE_CONTROLLERS = ("passive", "skyhook", "sh-add", "lqr", "hy-sh-gh", "hy-sh-b", "hy-gh-b", "hy-sh-gh-b")


def ride_metrics(sig, run_in: float, corners) -> dict:
    """Seat a_w x, y, z and a_v [m/s²], dynamic tire load (std/mean, mean over corners) [-] and
    r.m.s. leaf travel (mean over corners) [m] of a run's signals after ``run_in`` [s]; the seat and
    the tires judged as ``truckride drive`` judges them (:func:`truckride.truck.metrics.evaluate_drive`)."""
    from truckride.truck.metrics import evaluate_drive

    e = evaluate_drive(sig, run_in, segments=False, spectrum=False)
    dlc = float(np.mean(list(e.tire_dlc(corners).values())))
    trav = float(np.mean([np.sqrt(np.mean(e.ev[f"susp_{c}_defl"] ** 2)) for c in corners]))
    return {"a_w_x": float(e.axis("x").a_w), "a_w_y": float(e.axis("y").a_w), "a_w_z": float(e.axis("z").a_w),
            "a_v": float(e.a_v), "tire_dlc": dlc, "travel_rms_m": trav}


def _av_fleet(params, roads, speed, o, thetas, nthread):
    """a_v of each θ on each road (candidates × roads) and of the passive truck on each road, all
    trucks of the generation stepped together by :class:`~truckride.env.vector.VectorRide`.

    The fleet steps any truck the environment steps (the Fancher leaves' friction after every
    physics step, the load-scaled tire springs after every period), which the batch engine does
    only for plugins with a compiled form; truck i drives road ``i % n_roads`` with candidate
    ``i // n_roads``, the last ``n_roads`` trucks with the passive command.  a_v: the streamed
    ISO 2631-1 weighting of the environment's reward (Wd, Wd, Wk, k = 1; filters from t = 0, the
    mean of the periods after ``run_in``): ``a_v² = −mean(reward)``.
    """
    from truckride.env.vector import VectorRide

    nr, ncand = len(roads), len(thetas)
    n = (ncand + 1) * nr
    vec = VectorRide(n, {"params": params, "duration": o["duration"], "speed": speed}, nthread=nthread)
    obs = vec.reset([{"road_class": c, "speed": speed, "road_seed": s, "sensor_seed": 0} for c, s in roads] * (ncand + 1))
    d, nc = vec.dampers, len(vec.corners)
    th = np.concatenate([np.repeat(np.asarray(thetas, dtype=float), nr, axis=0),
                         np.zeros((nr, *np.shape(thetas)[1:]))])  # (n, n_axles, n_features)
    theta_c = th[np.repeat(np.arange(n), nc), d.axle_index]
    passive = np.repeat(np.arange(n) >= ncand * nr, nc)
    u_passive = vec.passive_action.ravel()[passive]
    k_in = int(round(o["run_in"] / vec.task.control_period))
    acc, cnt, done = np.zeros(n), 0, False
    while not done:
        u = LinearPolicy.command(theta_c, d.c_s, d.c_min, d.span, *(obs[f].ravel() for f in FEATURES))
        u[passive] = u_passive
        obs, r, done = vec.step(u.reshape(n, nc))
        if vec.k > k_in:
            acc -= r
            cnt += 1
    av = np.sqrt(acc / max(cnt, 1))
    return av[:ncand * nr].reshape(ncand, nr), av[ncand * nr:]


def _check_options(o: dict) -> None:
    """The training options (:data:`TRAIN_DEFAULTS`), one line per bad value."""
    from truckride._validate import in_range
    from truckride.env.ride import MAX_SPEED, check_episode_size
    from truckride.terrain import normalize_class

    def integer(name, lo, hi):
        v = o[name]
        if isinstance(v, bool) or not isinstance(v, int | np.integer) or not lo <= v <= hi:
            raise InputError(f"{name} must be an integer from {lo} to {hi}, got {v!r}")

    integer("seed", 0, 2**32 - 1)
    integer("popsize", 2, 1000)
    integer("roads_per_gen", 1, 100)
    if isinstance(o["budget"], bool) or not isinstance(o["budget"], int) or o["budget"] < o["popsize"]:
        raise InputError(f"budget must be an integer >= popsize = {o['popsize']}, got {o['budget']!r}")
    if o["budget"] > 1_000_000:
        raise InputError(f"budget must be at most 1000000 candidate evaluations, got {o['budget']}")
    o["duration"] = in_range("duration", o["duration"], 0.0, 600.0, "s", closed=False)
    o["run_in"] = in_range("run_in", o["run_in"], 0.0, o["duration"], "s", closed=False) if o["run_in"] else 0.0
    o["sigma0"] = in_range("sigma0", o["sigma0"], 0.0, 5.0, closed=False)
    if isinstance(o["classes"], str) or not isinstance(o["classes"], list | tuple) or not o["classes"]:
        raise InputError(f"classes must be a non-empty list of ISO 8608 classes, got {o['classes']!r}")
    o["classes"] = tuple(normalize_class(c) for c in o["classes"])
    sr = o["speed_range"]
    if not isinstance(sr, list | tuple) or len(sr) != 2:
        raise InputError(f"speed_range must be two speeds (low, high) [m/s], got {sr!r}")
    lo, hi = (in_range("speed_range", v, 0.0, MAX_SPEED, "m/s", closed=False) for v in sr)
    if hi < lo:
        raise InputError(f"speed_range must be (low, high) with low <= high, got ({lo:g}, {hi:g}) m/s")
    o["speed_range"] = (lo, hi)
    check_episode_size(o["duration"], hi)


def _check_out(out) -> Path:
    """``out`` as a Path: a folder or a path that can be created (nothing is created here)."""
    import os

    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"output folder {str(out)!r} exists and is not a folder")
    anc = out
    while not anc.exists():
        anc = anc.parent
    if not anc.is_dir() or not os.access(anc, os.W_OK | os.X_OK):
        raise InputError(f"output folder {str(out)!r} cannot be created or written ({str(anc)!r} is not writable)")
    return out


def train(out, *, params="realistic", workers: int = 2, progress=print, **kw) -> dict:
    """Train a :class:`LinearPolicy` by CMA-ES (module docstring); write ``policy.json`` and ``history.json``.

    Parameters
    ----------
    out : str or Path
        Folder for the results (created).
    params : str or VehicleParams
    workers : int
        Threads of the batch engine.
    budget : int
        Candidate evaluations (each on ``roads_per_gen`` roads); default 400 (50 generations; on the default truck about 1 min each on 2 shared cores, docs/learning.md).
    popsize, roads_per_gen, duration, run_in, classes, speed_range, sigma0, seed
        See :data:`TRAIN_DEFAULTS` (duration and run-in [s], speeds [m/s]).

    Returns
    -------
    dict
        Best θ, its training score, generations, wall time [s], files.
    """
    import cma

    from truckride.params import VehicleParams, load_params

    bad = sorted(set(kw) - set(TRAIN_DEFAULTS))
    if bad:
        raise InputError(f"unknown training option(s) {', '.join(bad)}; allowed: {', '.join(TRAIN_DEFAULTS)}")
    o = {**TRAIN_DEFAULTS, **kw}
    _check_options(o)
    positive_int("workers", workers)
    if not isinstance(params, str | VehicleParams):
        raise InputError(f"params must be a parameter-set name, a TOML path or a VehicleParams, got {params!r}")
    p = load_params(params)
    axles = [a.name for a in p.axles]
    out = _check_out(out)  # created only when the results are written: a failed run leaves nothing
    rng = np.random.default_rng(o["seed"])
    dim = len(axles) * len(FEATURES)
    # cma's seed 0 means "from the clock": derive a nonzero one from the training seed
    cma_seed = int(np.random.default_rng([o["seed"], 1]).integers(1, 2**32 - 1))
    es = cma.CMAEvolutionStrategy(np.zeros(dim), o["sigma0"],
                                  {"popsize": o["popsize"], "seed": cma_seed, "verbose": -9,
                                   "bounds": [-5.0, 5.0]})
    hist = []
    t0 = time.perf_counter()
    ngen = o["budget"] // o["popsize"]
    best = (math.inf, np.zeros(dim))
    for g in range(ngen):
        X = es.ask()
        roads = [(o["classes"][int(rng.integers(len(o["classes"])))], int(rng.integers(1_000_000)))
                 for _ in range(o["roads_per_gen"])]
        speed = float(rng.uniform(*o["speed_range"]))
        av, av0 = _av_fleet(p, roads, speed, o, [np.reshape(x, (len(axles), len(FEATURES))) for x in X], workers)
        J = (av / av0[None, :]).mean(axis=1)
        es.tell(X, J.tolist())
        i = int(np.argmin(J))
        if J[i] < best[0]:
            best = (float(J[i]), np.array(X[i]))
        hist.append({"generation": g + 1, "evaluations": (g + 1) * o["popsize"], "speed_kmh": speed * 3.6,
                     "roads": roads, "J_min": float(J.min()), "J_median": float(np.median(J)),
                     "mean_theta": list(map(float, es.mean)), "sigma": float(es.sigma),
                     "wall_s": time.perf_counter() - t0})
        if progress is not None:
            progress(f"generation {g + 1}/{ngen}: J min {J.min():.4f} median {np.median(J):.4f} "
                     f"(a_v / passive), sigma {es.sigma:.3f}, {time.perf_counter() - t0:.0f} s")
    # the distribution mean is the estimate of the optimum least biased by one lucky road draw
    theta = np.reshape(np.asarray(es.mean), (len(axles), len(FEATURES)))
    info = {"optimiser": "CMA-ES (cma " + cma.__version__ + ")", **{k: (list(v) if isinstance(v, tuple) else v)
                                                                   for k, v in o.items()},
            "workers": workers, "generations": ngen, "wall_s": time.perf_counter() - t0,
            "final_J_median": hist[-1]["J_median"] if hist else None, "best_single_J": best[0]}
    pol = LinearPolicy(theta, axles, params=p.name, training=info)
    out.mkdir(parents=True, exist_ok=True)
    f1 = pol.save(out / "policy.json")
    f2 = out / "history.json"
    f2.write_text(json.dumps(hist, indent=1))
    return {"theta": theta.tolist(), "files": [str(f1), str(f2)], **info}


def compare(policy_path, *, params="realistic", classes=("B", "C", "D"), speeds=(50 / 3.6, 80 / 3.6),
            seeds=(1_000_000_001, 1_000_000_002), duration: float = 8.0, run_in: float = 1.0,
            controllers=COMPARE_CONTROLLERS, progress=None) -> dict:
    """Every controller and the learned policy on held-out roads; per-run metrics and means.

    Returns
    -------
    dict
        ``rows``: one dict per (controller, class, speed, seed) with :func:`ride_metrics`;
        ``mean``: per controller the mean of each metric and of a_v / a_v(passive).
    """
    from truckride.env.ride import build_road
    from truckride.params import load_params
    from truckride.truck.semi_active import make_truck_plugin, policy_plugin
    from truckride.truck.simulate import TruckSimulation

    p = load_params(params) if isinstance(params, str) else params
    rows = []
    names = list(controllers) + (["learned"] if policy_path is not None else [])
    for c in classes:
        for v in speeds:
            for s in seeds:
                hf = build_road(p, c, v, duration, s)
                sim = TruckSimulation(p, hf, speed=v, duration=duration)  # each run starts from its reset
                for name in names:
                    if name == "passive":
                        plugin = None
                    elif name == "learned":
                        plugin = policy_plugin(policy_path, p)
                    else:
                        plugin = make_truck_plugin(p, name, log=False)[0]
                    # auto: the compiled engine for the registry laws (equal to the Python loop:
                    # tests/truck/test_truck_engines.py), the Python loop for the learned policy
                    sig = sim.run(plugin=plugin, leaf_forces=False, engine="auto")
                    rows.append({"controller": name, "road": c, "speed_kmh": round(v * 3.6, 1), "seed": s,
                                 "engine": str(sig.meta.get("engine", "")), **ride_metrics(sig, run_in, sim.corners)})
                if progress is not None:
                    progress(f"class {c}, {v * 3.6:.0f} km/h, seed {s}: done")
    key = {(r["road"], r["speed_kmh"], r["seed"]): r["a_v"] for r in rows if r["controller"] == "passive"}
    for r in rows:
        r["a_v_ratio"] = r["a_v"] / key[(r["road"], r["speed_kmh"], r["seed"])] if key else float("nan")
    metrics = ("a_w_x", "a_w_y", "a_w_z", "a_v", "a_v_ratio", "tire_dlc", "travel_rms_m")
    mean = {n: {m: float(np.mean([r[m] for r in rows if r["controller"] == n])) for m in metrics} for n in names}
    return {"rows": rows, "mean": mean, "duration_s": duration, "run_in_s": run_in}
