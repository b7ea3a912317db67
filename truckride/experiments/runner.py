"""Running a campaign: one function per job, a local process pool or Ray, every finished job stored at once.

:func:`execute_job` is the only code that runs specs — in this process (``workers=1``), in a
:class:`concurrent.futures.ProcessPoolExecutor` worker (``forkserver`` start method, truckride
preloaded in the server; ``spawn`` where there is no forkserver) or in a Ray task (``ray.remote``)
— so every backend gives the same row bit for bit. A job is one run
(:func:`~truckride.experiments.execute.execute`, the serial path) or, with ``engine="batch"`` (the
default), a group of truck runs that share a model, stepped together on the batch engine with rows
equal to the serial ones
(:mod:`truckride.experiments.batching`, which says what is grouped). A run that fails or goes unstable
(:class:`~truckride.errors.UnstableSimulationError`) is a row with ``status`` ``failed`` /
``unstable`` and its one-line ``error``; the campaign goes on.

:class:`Runner` keeps the finished rows of the folder in memory, skips specs whose ``run_id`` is
finished (``ok`` and ``unstable`` always; ``failed`` unless ``retry_failed``), keeps at most
``2 × workers`` jobs in flight and writes the rows of each finished job as its own atomic chunk
(:mod:`truckride.experiments.store`) before counting them: a SIGKILL loses only the jobs in flight
(a batch group is rerun whole).
Every :data:`COMPACT_EVERY` chunks (and at the end) the chunks are compacted into one file.
"""

from __future__ import annotations

import os
import socket
import sys
import time
from datetime import UTC, datetime
from pathlib import Path

from truckride._validate import positive_int
from truckride.errors import InputError
from truckride.experiments import store
from truckride.experiments.batching import check_engine, execute_group, plan_jobs
from truckride.experiments.execute import execute, one_line

__all__ = ["BACKENDS", "execute", "execute_job", "Runner", "run_campaign", "prepare_folder", "load_folder_campaign", "status",
           "default_workers", "check_backend"]

BACKENDS = ("local", "ray")
COMPACT_EVERY = 1000  #: chunks written between compactions of a long campaign
RAY_INSTALL = "pip install 'truckride[parallel]'"


def default_workers() -> int:
    """Worker processes by default: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def execute_job(canonicals, want_signals: bool = False, nthread: int = 1) -> list:
    """Run one job of the runner: a single spec on the serial path (:func:`execute`), several
    together on the batch engine (:func:`truckride.experiments.batching.execute_group`)."""
    if len(canonicals) == 1:
        return [execute(canonicals[0], want_signals)]
    return execute_group(canonicals, want_signals, nthread)


def _worker_init():  # pragma: no cover - runs in the pool's processes
    import warnings

    warnings.simplefilter("ignore", DeprecationWarning)


# ------------------------------------------------------------------------------------ backends
def check_backend(backend: str, address: str | None):
    """Refuse an unknown backend, a missing Ray or an unreachable Ray address (InputError), before any work."""
    if backend not in BACKENDS:
        raise InputError(f"unknown backend {backend!r}; allowed: {', '.join(BACKENDS)}")
    if backend == "local":
        if address is not None:
            raise InputError("--address is for --backend ray")
        return
    try:
        import ray  # noqa: F401
    except ImportError:
        raise InputError(f"the ray backend needs Ray, which is not installed: {RAY_INSTALL}") from None
    if address is not None and address != "auto":
        _check_reachable(address)


def _check_reachable(address: str, timeout: float = 3.0) -> None:
    text = address.split("://", 1)[-1]
    host, sep, port = text.rpartition(":")
    if not sep or not port.isdigit() or not host:
        raise InputError(f"Ray address {address!r} must be HOST:PORT (or ray://HOST:PORT, or auto)")
    try:
        with socket.create_connection((host, int(port)), timeout=timeout):
            pass
    except OSError as exc:
        raise InputError(f"cannot reach the Ray cluster at {address!r} ({exc.strerror or type(exc).__name__}); "
                         "start it with 'ray start --head' or check --address") from None


class _Serial:
    def __init__(self):
        self.workers = 1
        self.threads = 1

    def map(self, items, fn):
        for key, args in items:
            yield key, fn(*args)

    def close(self):
        pass


class _Pool:
    def __init__(self, workers: int):
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        try:
            ctx = mp.get_context("forkserver")
            ctx.set_forkserver_preload(["truckride.experiments.runner", "truckride.experiments.drive",
                                        "truckride.truck.simulate", "truckride.experiments.batching",
                                        "truckride.truck.engines.batch", "mujoco"])
        except ValueError:  # pragma: no cover - no forkserver on this platform
            ctx = mp.get_context("spawn")
        self.workers = workers
        self.threads = 1
        self._new = lambda: ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_worker_init)
        self.ex = self._new()

    def map(self, items, fn):
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool

        it = iter(items)
        inflight = {}
        limit = 2 * self.workers

        def fill():
            for key, args in it:
                inflight[self.ex.submit(fn, *args)] = key
                if len(inflight) >= limit:
                    break

        fill()
        while inflight:
            done, _ = wait(inflight, return_when=FIRST_COMPLETED)
            broken = False
            for fut in done:
                key = inflight.pop(fut)
                try:
                    yield key, fut.result()
                except BrokenProcessPool as exc:
                    broken = True
                    yield key, _crashed(exc)
            if broken:
                for fut, key in list(inflight.items()):
                    inflight.pop(fut)
                    yield key, _crashed(RuntimeError("worker pool broke while this run was in flight"))
                self.ex.shutdown(wait=False, cancel_futures=True)
                self.ex = self._new()
            fill()

    def close(self):
        self.ex.shutdown(wait=True, cancel_futures=True)


class _Ray:
    def __init__(self, workers: int, address: str | None):
        import logging

        import ray

        self.started = False
        if not ray.is_initialized():
            try:
                if address is not None:
                    ray.init(address=address, log_to_driver=False, logging_level=logging.ERROR)
                else:
                    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False,
                             logging_level=logging.ERROR, object_store_memory=256 * 1024**2)
            except Exception as exc:  # noqa: BLE001 - ConnectionError and Ray's own
                raise InputError(f"cannot start or reach Ray{f' at {address!r}' if address else ''}: "
                                 f"{one_line(exc)}") from None
            self.started = True
        self.ray = ray
        self.workers = int(ray.cluster_resources().get("CPU", workers)) if address else workers
        self.threads = 1
        self.task = ray.remote(num_cpus=1, max_retries=0)(execute_job)

    def map(self, items, fn):
        ray = self.ray
        it = iter(items)
        inflight = {}
        limit = 2 * self.workers

        def fill():
            for key, args in it:
                task = self.task if len(args[0]) == 1 else self.task.options(num_cpus=self.threads)
                inflight[task.remote(*args)] = key
                if len(inflight) >= limit:
                    break

        fill()
        while inflight:
            done, _ = ray.wait(list(inflight), num_returns=1)
            for ref in done:
                key = inflight.pop(ref)
                try:
                    yield key, ray.get(ref)
                except Exception as exc:  # noqa: BLE001 - worker crash, lost node
                    yield key, _crashed(exc)
            fill()

    def close(self):
        if self.started:
            self.ray.shutdown()


def _crashed(exc):
    from truckride import __version__

    return ({"status": "failed", "error": f"worker process died: {one_line(exc)}", "wall_s": float("nan"),
             "truckride_version": __version__, "warnings": [], "worker": None}, None)


# ------------------------------------------------------------------------------------ runner
class Runner:
    """Runs specs in a campaign folder through one backend, storing each finished row at once.

    Parameters
    ----------
    out : path
        The campaign folder (prepared by :func:`prepare_folder`, lock held by the caller).
    workers : int
        Processes (local) or CPUs (a local Ray); 1 runs in this process.
    backend : {"local", "ray"}
    address : str, optional
        Ray cluster address (``HOST:PORT``, ``ray://HOST:PORT``, ``auto``); None starts a local Ray.
    signals : bool
        Also write ``signals/<run_id>.npz`` per run.
    quiet : bool
        No progress bar (also off when stderr is not a terminal).
    retry_failed : bool
        Run specs whose stored row is ``failed`` again.
    settings : dict, optional
        The model's settings (column units in the Parquet metadata).
    types : dict, optional
        Column name → pyarrow type of the columns that can be null (:func:`column_types`).
    engine : {"batch", "serial"}
        ``batch`` (default): truck runs that share a model run in groups on the batch engine
        (:mod:`truckride.experiments.batching`); ``serial``: every run on its own.
    threads : int, optional
        MuJoCo threads of a batch group (the cores its process may use); default the cores
        divided by ``workers`` (local), 1 (Ray: a group task asks for that many CPUs).
    """

    def __init__(self, out, *, workers: int = 1, backend: str = "local", address: str | None = None,
                 signals: bool = False, quiet: bool = False, retry_failed: bool = False, settings=None,
                 types=None, engine: str = "batch", threads: int | None = None):

        check_engine(engine, threads)
        self.engine = engine
        self.out = Path(out)
        self.signals = bool(signals)
        self.quiet = quiet
        self.retry_failed = retry_failed
        self.settings = settings
        self.types = types
        self.backend_name = backend
        self.workers = int(workers)
        if backend == "ray":
            self.backend = _Ray(self.workers, address)
        elif self.workers == 1:
            self.backend = _Serial()
        else:
            self.backend = _Pool(self.workers)
        if threads is None:
            threads = 1 if backend == "ray" else max(1, default_workers() // self.workers)
        if backend == "ray" and threads > self.backend.workers:  # such a group task would never be scheduled
            self.backend.close()
            raise InputError(f"--threads {threads} asks more CPUs for one batch group than Ray has "
                             f"({self.backend.workers}); allowed: 1 to {self.backend.workers}")
        self.threads = self.backend.threads = threads
        self._rows = None  # read at first use: the caller makes the runner (and starts Ray) before the folder
        self.counts = {s: 0 for s in store.STATUSES}
        self._since_compact = 0

    @property
    def rows(self) -> dict:
        """``{run_id: row}`` of the folder's stored rows (read on first use, under the caller's lock)."""
        if self._rows is None:
            t = store.read_results(self.out)
            self._rows = {} if t is None else {r["run_id"]: r for r in t.to_pylist()}
        return self._rows

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.backend.close()

    def finished(self, run_id: str) -> bool:
        r = self.rows.get(run_id)
        return r is not None and (r["status"] != "failed" or not self.retry_failed)

    def run(self, specs, *, index0: int = 0, desc: str = "runs", extra_columns=None) -> dict:
        """Run every spec not finished; return ``{run_id: row}`` for all ``specs``.

        ``index0`` numbers the rows' ``index`` column; ``extra_columns(i, spec) -> dict`` adds columns.
        """
        specs = list(specs)
        todo = [(i, r) for i, r in enumerate(specs) if not self.finished(r.run_id)]
        seen = set()
        todo = [(i, r) for i, r in todo if not (r.run_id in seen or seen.add(r.run_id))]
        bar = self._bar(len(todo), desc)

        jobs = plan_jobs(todo, engine=self.engine, workers=self.backend.workers)
        try:
            items = ((job, ([r.canonical for _, r in job], self.signals, self.threads)) for job in jobs)
            for job, results in self.backend.map(items, execute_job):
                if isinstance(results, tuple):  # the worker died: every run of its job gets the message
                    results = [results] * len(job)
                now = datetime.now(UTC).isoformat(timespec="milliseconds")
                fulls = []
                for (i, r), (row, blob) in zip(job, results, strict=True):
                    full = {"run_id": r.run_id, "index": index0 + i, **r.column_dict(), **row,
                            "finished_at": now, "spec": r.canonical}
                    if extra_columns is not None:
                        full.update(extra_columns(i, r))
                    if blob is not None:
                        self._write_signals(r.run_id, blob)
                    fulls.append(full)
                store.append_rows(self.out, fulls, settings=self.settings, types=self.types)  # a group: one chunk
                self._since_compact += 1
                if self._since_compact >= COMPACT_EVERY:  # keep the folder to a few files on long campaigns
                    store.compact(self.out)
                    self._since_compact = 0
                for full in fulls:
                    self.rows[full["run_id"]] = full
                    self.counts[full["status"]] += 1
                if bar is not None:
                    bar.update(len(fulls))
                    bar.set_postfix(ok=self.counts["ok"], failed=self.counts["failed"],
                                    unstable=self.counts["unstable"], refresh=False)
        finally:
            if bar is not None:
                bar.close()
        return {r.run_id: self.rows[r.run_id] for r in specs}

    def _bar(self, total, desc):
        if self.quiet or total == 0 or not sys.stderr.isatty():
            return None
        from tqdm import tqdm

        return tqdm(total=total, desc=desc, unit="run", dynamic_ncols=True, file=sys.stderr)

    def _write_signals(self, run_id, blob):
        from truckride._io import atomic_write

        d = self.out / store.SIGNALS
        d.mkdir(exist_ok=True)
        with atomic_write(d / f"{run_id}.npz", "wb") as fh:
            fh.write(blob)


def column_types(campaign, extra_factors=()) -> dict:
    """pyarrow types of a campaign's columns that may be null in a row (settings, factors, error)."""
    import pyarrow as pa

    from truckride.experiments.models import get_model

    arrow = {float: pa.float64(), int: pa.int64(), str: pa.string(), bool: pa.bool_()}
    t = {"run_id": pa.string(), "index": pa.int64(), "status": pa.string(), "error": pa.string(),
         "wall_s": pa.float64(), "truckride_version": pa.string(), "warnings": pa.list_(pa.string()),
         "worker": pa.string(), "finished_at": pa.string(), "spec": pa.string(), "batch_fallback": pa.string()}
    for name, s in get_model(campaign.model).settings.items():
        t[name] = arrow[s.type]
    for f in (*campaign.factors, *extra_factors):
        t[f.name] = arrow[f.type]
    return t


# ------------------------------------------------------------------------------------ folders
_FINGERPRINT = "fingerprint "


def _stored_fingerprint(out: Path) -> str | None:
    p = out / store.CAMPAIGN_FILE
    if not p.is_file():
        return None
    first = p.read_text().splitlines()[:1]
    if first and _FINGERPRINT in first[0]:
        return first[0].rsplit(_FINGERPRINT, 1)[1].strip()
    return load_folder_campaign(out).fingerprint()


def campaign_text(campaign, kind: str = "campaign") -> str:
    """``experiment.toml`` of a campaign: a header with its full fingerprint, then the resolved tables."""
    from truckride.experiments._toml import dumps

    return (f"# resolved {kind} {campaign.name!r} (truckride); {_FINGERPRINT}{campaign.fingerprint()}\n"
            "# every setting explicit; speeds in km/h, everything else SI; rerun with "
            "'truckride experiment run THIS_FILE --out THIS_FOLDER'\n" + dumps(campaign.to_dict()))


def check_folder(campaign, out, *, force: bool = False) -> bool:
    """Refuse a folder that is a file, holds other things, or holds another campaign (unless
    ``force``). Returns True where the folder already holds this campaign."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {str(out)!r} exists and is not a folder")
    if not out.exists():
        return False
    fp = _stored_fingerprint(out)
    if fp is None:
        if any(p.name not in (".lock",) for p in out.iterdir()):
            raise InputError(f"folder {str(out)!r} is not empty and holds no campaign ({store.CAMPAIGN_FILE}); "
                             "use a new or empty folder")
        return False
    if fp == campaign.fingerprint():
        return True
    if force:
        return False
    try:
        old = load_folder_campaign(out).name
    except InputError:
        old = "?"
    raise InputError(f"folder {str(out)!r} holds another campaign ({old!r}); use another --out, or --force to "
                     "replace it (its rows are kept; runs with the same run id are not run again)")


def prepare_folder(campaign, out, runs, *, kind: str = "campaign") -> None:
    """Create the folder and write ``experiment.toml`` and ``plan.parquet`` (atomically); hold the lock."""
    from truckride._io import MANIFEST, atomic_write
    from truckride.experiments.models import get_model

    out = Path(out)
    (out / store.RESULTS).mkdir(parents=True, exist_ok=True)
    store.clean_temporaries(out)
    (out / MANIFEST).unlink(missing_ok=True)  # written again when the run ends: until then the folder is incomplete
    text = campaign_text(campaign, kind)
    p = out / store.CAMPAIGN_FILE
    if not p.is_file() or p.read_text() != text:
        with atomic_write(p, "w") as fh:
            fh.write(text)
    if runs is not None:
        store.write_plan(out, runs, settings=get_model(campaign.model).settings)


def write_folder_manifest(out, kind: str, extra_files=()) -> None:
    """``OUT/manifest.json`` as every truckride output folder has it (:func:`truckride._io.write_manifest`):
    the folder's files (results, plan, resolved campaign, signals, ``extra_files``), the command, the version."""
    from truckride._io import MANIFEST, write_manifest

    out = Path(out)
    files = [p for p in (out / store.CAMPAIGN_FILE, out / store.PLAN, *extra_files) if Path(p).is_file()]
    for sub in (store.RESULTS, store.SIGNALS):
        if (out / sub).is_dir():
            files += sorted(p for p in (out / sub).iterdir() if p.is_file() and not p.name.startswith("."))
    files = [p for p in files if Path(p).name != MANIFEST]
    write_manifest(out, files, extra={"kind": kind})


def load_folder_campaign(out):
    """The resolved campaign of a folder (its ``experiment.toml``)."""
    from truckride.experiments.spec import load_campaign

    out = Path(out)
    if not out.exists():
        raise InputError(f"campaign folder {str(out)!r} does not exist")
    if not out.is_dir():
        raise InputError(f"campaign folder {str(out)!r} is a file; a campaign folder (--out of experiment run) "
                         "is expected")
    p = out / store.CAMPAIGN_FILE
    if not p.is_file():
        raise InputError(f"folder {str(out)!r} holds no campaign ({store.CAMPAIGN_FILE} missing)")
    return load_campaign(p)


def run_campaign(campaign, out, *, workers: int | None = None, backend: str = "local", address: str | None = None,
                 signals: bool = False, quiet: bool = False, yes: bool = False, force: bool = False,
                 retry_failed: bool = False, engine: str = "batch", threads: int | None = None) -> dict:
    """Run every run of ``campaign`` in folder ``out`` that is not finished there; resumable.

    Everything is checked before the folder is touched: the campaign's size (more than
    :data:`~truckride.experiments.spec.MAX_RUNS` needs ``yes``), every run spec
    (:meth:`Campaign.runs`), the backend (Ray installed, its address reachable) and the folder
    (another campaign there needs ``force``).

    Parameters
    ----------
    campaign : Campaign or path
    out : path
    workers : int, optional
        Default :func:`default_workers`.
    backend, address, signals, quiet, retry_failed, engine, threads
        See :class:`Runner`.
    yes : bool
        Allow more than 100 000 runs.
    force : bool
        Replace another campaign in ``out`` (its rows are kept and reused by run id).

    Returns
    -------
    dict
        ``name``, ``out``, ``planned``, ``ran`` (this call), ``skipped`` (finished before), counts by
        status over the whole plan (``ok``, ``failed``, ``unstable``), ``wall_s``, ``backend``, ``workers``,
        ``engine``, ``threads`` (MuJoCo threads of a batch group).
    """
    from truckride.experiments.models import get_model
    from truckride.experiments.spec import Campaign, load_campaign

    if not isinstance(campaign, Campaign):
        campaign = load_campaign(campaign)
    if campaign.optimise is not None:
        raise InputError("this campaign has an [optimise] table: run it with 'truckride experiment optimise'")
    workers = default_workers() if workers is None else positive_int("workers", int(workers))
    campaign.check_size(yes)
    runs = campaign.runs()
    check_backend(backend, address)

    check_engine(engine, threads)
    check_folder(campaign, out, force=force)
    t0 = time.perf_counter()
    # the backend starts (Ray too) before the folder is made: a backend that fails leaves nothing behind
    with Runner(out, workers=workers, backend=backend, address=address, signals=signals, quiet=quiet,
                retry_failed=retry_failed, settings=get_model(campaign.model).settings,
                types=column_types(campaign), engine=engine, threads=threads) as rn:
        Path(out).mkdir(parents=True, exist_ok=True)
        with store.folder_lock(out):
            prepare_folder(campaign, out, runs)
            skipped = sum(rn.finished(r.run_id) for r in runs)
            rows = rn.run(runs, desc=campaign.name)
            ran = sum(rn.counts.values())
            threads = rn.threads
            store.compact(out)
            write_folder_manifest(out, "campaign")
    counts = {s: 0 for s in store.STATUSES}
    for r in rows.values():
        counts[r["status"]] += 1
    return {"name": campaign.name, "out": str(out), "planned": len(runs), "ran": ran, "skipped": skipped, **counts,
            "wall_s": time.perf_counter() - t0, "backend": backend, "workers": workers, "engine": engine,
            "threads": threads}


def status(out) -> dict:
    """Counts of a campaign folder: ``ok``, ``failed``, ``unstable``, ``pending`` (planned, no row),
    ``other`` (rows of runs not in the current plan), and the failures' messages."""
    out = Path(out)
    c = load_folder_campaign(out)
    plan = store.read_plan(out)
    t = store.read_results(out)
    rows = [] if t is None else t.to_pylist()
    planned = None if plan is None else plan.column("run_id").to_pylist()
    inplan = set(planned) if planned is not None else None
    counts = {s: 0 for s in store.STATUSES}
    other, failures = 0, []
    for r in rows:
        if inplan is not None and r["run_id"] not in inplan:
            other += 1
            continue
        counts[r["status"]] += 1
        if r["status"] != "ok":
            failures.append({"run_id": r["run_id"], "status": r["status"], "error": r["error"]})
    done = sum(counts.values())
    pending = (len(planned) - done) if planned is not None else 0
    running = store.is_locked(out)  # a look only: status writes nothing, not even a .lock
    return {"name": c.name, "model": c.model, "out": str(out), "planned": len(planned) if planned is not None else done,
            **counts, "pending": pending, "other": other, "running": running, "failures": failures}
