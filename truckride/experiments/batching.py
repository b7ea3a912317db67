"""Campaign runs that share a model, stepped together on the batch engine (``--engine batch``).

The runner (:mod:`truckride.experiments.runner`) hands a worker process either one run
(:func:`~truckride.experiments.execute.execute`, the serial path) or a **group** of truck runs
(:func:`execute_group`), which it steps as one :func:`truckride.truck.engines.batch.run_batch_setups`
call on ``nthread`` MuJoCo threads. Every row of a group equals the row its serial run gives, bit
for bit, on every metric column (``tests/experiments/test_experiments_batching.py``); only
``engine`` (which engine ran: ``batch-rollout (n trucks, t threads)``, ``batch (n trucks, t
threads, vectorised plugin)``, ``batch (..., compiled plugin)`` or ``batch (..., compiled,
passive)``), ``batch_fallback``, ``wall_s`` and ``worker`` say how.

Which runs are grouped (:func:`group_key`, :func:`plan_jobs`)
    Runs of the ``truck`` model whose specs are equal but for ``road`` (class or file), ``seed``,
    ``speed`` and ``run_in``; passive runs (``controller = "none"``) also across vehicle
    parameter values. A group then is split again in the worker by the **compiled** structure
    (:func:`structure_key`: the model's sizes, the physics step — which the step choice may make
    differ between parameter values — the control period and the corners), the check the batch
    engine itself makes; so a ``segments`` factor, an axle more or a parameter that moves the
    chosen step never lands in one batch. Runs with a controller share one plugin object (the
    engine calls it once per period for all corners of all trucks), so they are grouped only where
    the controller, damper, controller parameters and vehicle parameters are all equal; the truck
    plugin (:class:`truckride.truck.semi_active.SemiActivePlugin`) reads neither the speed nor the
    road, so speeds and roads may still differ.
Group sizes
    At most :data:`MAX_PASSIVE` passive trucks (records and signals held: ~1.5 MB per truck and simulated
    second) and :data:`MAX_PLUGIN` trucks with a plugin: up to 8 trucks each axle's ECU stays on
    its float kernels (:data:`truckride.damper.base.SMALL` corners), the arithmetic of the serial
    run; the fused fleet ECU of larger fleets equals it only to round-off, so it is switched off
    here (``fuse = False``). A campaign is cut into groups of at most ``ceil(pending / workers)``
    runs, so every worker process gets work.
Instability and errors
    The batch raises :class:`~truckride.errors.UnstableSimulationError` for the first unstable run
    (it names only that one); the group is then run again run by run on the serial path, so every
    run gets its own status and message and the serial path's half-step fallback
    (:func:`~truckride.experiments.models.truck_run_serial`) applies. That is the only fallback,
    and each such row says so in ``batch_fallback`` (the batch's message). Any other exception of
    the batch is a fault, not a cause to rerun: every run of the group is a ``failed`` row naming
    it (rerun with ``--engine serial``). A run whose set-up fails (an unknown road file, a bad
    controller parameter) goes to the serial path at once, which records its error.
Storage
    The runner writes the rows of a group as one atomic chunk when the group is done: a SIGKILL
    loses the groups in flight, which are rerun whole next time.
"""

from __future__ import annotations

import json
import math
import time

__all__ = ["ENGINES", "check_engine", "MAX_PASSIVE", "MAX_PLUGIN", "group_key", "plan_jobs", "structure_key", "execute_group"]

ENGINES = ("batch", "serial")
MAX_PASSIVE = 16  #: passive trucks per batch at most
MAX_PLUGIN = 8  #: trucks with a plugin per batch at most (each axle's ECU on its float kernels)

#: spec keys that may differ within a group (every run has its own road and TruckSetup)
_FREE = ("road", "road_sha256", "seed", "speed", "run_in")


def check_engine(engine: str, threads=None) -> None:
    """Refuse an unknown engine or a bad thread count (InputError, one line)."""
    from truckride._validate import positive_int
    from truckride.errors import InputError

    if engine not in ENGINES:
        raise InputError(f"unknown engine {engine!r}; allowed: {', '.join(ENGINES)}")
    if threads is not None:
        positive_int("threads", threads)


def group_key(spec: dict) -> str | None:
    """The key runs must share to be batched together, or None for a run that is never batched."""
    if spec.get("model") != "truck":
        return None
    free = _FREE + (("overrides",) if spec.get("controller") == "none" else ())
    return json.dumps({k: v for k, v in spec.items() if k not in free}, sort_keys=True)


def plan_jobs(todo, *, engine: str = "batch", workers: int = 1) -> list[list]:
    """Cut the pending runs ``todo`` (``[(index, RunSpec)]``) into jobs: lists of runs a worker
    runs together (one run: the serial path). ``serial``: every run its own job."""
    if engine == "serial":
        return [[t] for t in todo]
    cap = max(1, math.ceil(len(todo) / max(1, workers)))
    groups, jobs = {}, []
    for t in todo:
        spec = t[1].spec
        key = group_key(spec)
        if key is None:
            jobs.append([t])
        else:
            groups.setdefault(key, (MAX_PLUGIN if spec["controller"] != "none" else MAX_PASSIVE, []))[1].append(t)
    for most, runs in groups.values():
        size = min(most, cap)
        parts = math.ceil(len(runs) / size)
        step = len(runs) / parts  # near-equal parts: no straggler of one run
        jobs += [runs[round(j * step):round((j + 1) * step)] for j in range(parts)]
    return sorted(jobs, key=lambda j: j[0][0])


def structure_key(setup) -> tuple:
    """What the batch engine needs equal (:func:`truckride.truck.engines.fleet.check_same_structure`)."""
    from truckride.truck.options import compiled_structure_key

    return compiled_structure_key(setup.model, setup.corners, setup.nsub, setup.control_period)


class _TruckSummary:
    """One truck's corners of a fleet plugin's log, as that truck's own plugin would summarise it
    (``clipped_share`` per corner: the mean of the same boolean column)."""

    def __init__(self, clipped, columns, corners):
        self._cl, self._cols, self._corners = clipped, columns, corners

    def summary(self) -> dict:
        return {c: {"clipped_share": float(self._cl[:, j].mean())}
                for c, j in zip(self._corners, self._cols, strict=True)}


def _fleet_columns(setups):
    """Per truck, the fleet plugin's column of each of its corners (truck corner order)."""
    from truckride.truck.engines.fleet import FleetIndex  # the engine's own axle-major order

    f = FleetIndex(setups)
    col = {(int(t), int(c)): j for j, (t, c) in enumerate(zip(f.truck, f.corner, strict=True))}
    return [[col[(i, c)] for c in range(f.nc)] for i in range(f.ns)]


def _run_batch(specs, members, nthread, want_signals):
    """One batch of prepared runs ``members`` ``[(index, params, PreparedDrive)]``; ``{index: (metrics, sig)}``."""
    import numpy as np

    from truckride.experiments.models import truck_metrics
    from truckride.truck.engines.batch import run_batch_setups

    plugin = members[0][2].plugin
    if plugin is not None and hasattr(plugin, "fuse"):
        plugin.fuse = False  # the fleet ECU equals the per-axle ECUs only to round-off (module docstring)
    setups = [p.sim for _, _, p in members]
    sigs = run_batch_setups(setups, plugin, duration=specs[members[0][0]]["duration"], nthread=nthread,
                            meta=members[0][2].meta)
    cols = _fleet_columns(setups) if plugin is not None and hasattr(plugin, "log") else None
    cl = np.array(plugin.log["clipped"]) if cols is not None else None
    out = {}
    for k, ((i, params, p), sig) in enumerate(zip(members, sigs, strict=True)):
        sig.meta.update(p.meta)
        view = _TruckSummary(cl, cols[k], p.sim.corners) if cols is not None else None
        out[i] = (truck_metrics(specs[i], params, p, sig, plugin=view), sig if want_signals else None)
    return out


def execute_group(canonicals, want_signals: bool = False, nthread: int = 1) -> list:
    """Run the truck specs ``canonicals`` (canonical JSON) together; one ``(row, npz bytes or None)``
    each, in order, as :func:`~truckride.experiments.execute.execute` gives them (module docstring).
    Never raises for a failing run."""
    from truckride.errors import UnstableSimulationError
    from truckride.experiments.execute import execute, one_line, row
    from truckride.experiments.models import param_space, truck_prepare

    specs = [json.loads(c) for c in canonicals]
    results = [None] * len(specs)
    parts, prep = {}, {}
    for i, spec in enumerate(specs):
        t0 = time.perf_counter()
        try:
            params = param_space(spec["model"], spec["params"], spec.get("params_sha256")).apply(spec["overrides"])
            p = truck_prepare(spec, params)
        except Exception:  # noqa: BLE001 - the serial path records the error as this run's row
            results[i] = execute(canonicals[i], want_signals)
            continue
        prep[i] = time.perf_counter() - t0
        parts.setdefault(structure_key(p.sim), []).append((i, params, p))
    for members in parts.values():
        if len(members) == 1:
            i = members[0][0]
            results[i] = execute(canonicals[i], want_signals)
            continue
        t1 = time.perf_counter()
        try:
            done = _run_batch(specs, members, nthread, want_signals)
        except UnstableSimulationError as exc:  # it names only the first: each run on its own (module docstring)
            why = f"unstable in a batch of {len(members)} ({one_line(exc)}): run on its own"
            for i, _, _ in members:
                alone, blob = execute(canonicals[i], want_signals)
                results[i] = ({**alone, "batch_fallback": why}, blob)
            continue
        except Exception as exc:  # noqa: BLE001 - a fault of the batch engine: every run says so, none hides it
            why = f"batch engine failed ({one_line(exc)}); rerun with --engine serial"
            for i, _, _ in members:
                results[i] = row({"status": "failed", "error": why}, None, time.perf_counter() - t1)
            continue
        share = (time.perf_counter() - t1) / len(members)  # wall_s: own set-up + an equal share of the batch
        for i, (metrics, sig) in done.items():
            results[i] = row(metrics, sig, prep[i] + share)
    return results
