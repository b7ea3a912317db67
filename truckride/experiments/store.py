"""The result store of a campaign folder: one Parquet row per run, appended in chunks, never half-written.

Folder layout (``OUT``)::

    experiment.toml        the resolved campaign (every setting explicit)
    plan.parquet           the planned runs: run_id, index, factor columns, spec (JSON)
    results/*.parquet      result chunks; a name sorts by the time it was written
    signals/<run_id>.npz   per-run signals (``--signals``)
    manifest.json          the folder's files, the command, the version (written when a run ends)
    .lock                  exists only while a campaign runs in the folder (flock; removed at the end)

Guarantees
----------
* **Atomic chunks.** Every chunk is written to a temporary file in ``results/`` and moved into
  place by :func:`os.replace` (:func:`truckride._io.atomic_write`), so a reader sees a whole chunk
  or none; SIGKILL leaves at most a temporary ``.*.tmp`` file, which readers ignore and the next
  run removes.
* **Finished is on disk.** The runner writes each finished run's chunk before it counts it, so a
  killed campaign loses only the runs in flight.
* **One row per run id.** :func:`read_results` keeps the last-written row of each ``run_id``
  (chunks in name order, rows in file order), so a run that was written twice (a kill between a
  compaction's write and its clean-up, a retried failure) reads once.
* **Compaction** (:func:`compact`, run by ``report`` and at the end of ``run``) merges the chunks into
  one file, written atomically before the merged chunks are removed.

The files are plain Parquet (pyarrow): pandas ``read_parquet(OUT / "results")``, polars
``scan_parquet("OUT/results/*.parquet")`` and DuckDB ``read_parquet('OUT/results/*.parquet')`` read
them without truckride (deduplicate by ``run_id`` there if a campaign was interrupted while compacting).
Column units are in each field's metadata (``unit``).
"""

from __future__ import annotations

import contextlib
import itertools
import os
import time
from pathlib import Path

from truckride.errors import InputError

__all__ = ["RESULTS", "PLAN", "CAMPAIGN_FILE", "SIGNALS", "append_rows", "read_results", "compact", "read_plan",
           "write_plan", "folder_lock", "is_locked", "clean_temporaries", "unit_of", "STATUSES", "LOCK"]

RESULTS = "results"
PLAN = "plan.parquet"
CAMPAIGN_FILE = "experiment.toml"
SIGNALS = "signals"
STATUSES = ("ok", "failed", "unstable")
_SEQ = itertools.count()

#: Column-name suffix → unit, for the Parquet field metadata.
_UNITS = (("_a_w", "m/s^2"), ("_a_v", "m/s^2"), ("_vdv", "m/s^1.75"), ("_mtvv", "m/s^2"), ("_crest", "1"),
          ("_dlc", "1"), ("_liftoff", "1"), ("travel_peak", "m"), ("_share", "1"), ("max_acc", "m/s^2"),
          ("body_rms", "m/s^2"), ("susp_defl_rms", "m"), ("tire_force_rms", "N"), ("contact_loss", "1"),
          ("wall_s", "s"), ("duration", "s"), ("run_in", "s"), ("frequency", "Hz"), ("current", "A"),
          ("fs", "Hz"), ("_s_ed", "MPa"), ("_r_factor", "1"), ("timestep_used", "s"), ("timestep", "s"))


#: Last component of a parameter path → unit (the parameter sets' naming conventions).
_PARAM_UNITS = (("damping", "N s/m"), ("_c", "N s/m"), ("c_sky", "N s/m"), ("c_gnd", "N s/m"), ("c_min", "N s/m"),
                ("c_max", "N s/m"), ("stiffness", "N/m"), ("spring_rate", "N/m"), ("_k", "N/m"), ("k_s", "N/m"),
                ("anti_roll_rate", "N m/rad"), ("mass", "kg"), ("inertia", "kg m^2"), ("EI", "N m^2"),
                ("GJ", "N m^2"), ("friction_force", "N"), ("dead_weight", "N"), ("pressure", "psi"),
                ("length", "m"), ("radius", "m"), ("width", "m"), ("height", "m"), ("spacing", "m"),
                ("thickness", "m"), ("track", "m"), ("lift", "m"), ("x", "m"), ("y", "m"), ("z", "m"),
                ("youngs_modulus", "Pa"), ("structural_damping", "Pa s"))


def unit_of(name: str, settings: dict | None = None) -> str:
    """Unit of a store column (``""`` where unknown or dimensionless text)."""
    if settings and name in settings:
        return settings[name].unit
    if name == "speed":
        return "km/h"
    for suffix, unit in _UNITS:
        if name.endswith(suffix):
            return unit
    last = name.rsplit(".", 1)[-1]
    if "." in name or last in ("damping", "spring_rate", "tire_stiffness", "tire_damping", "sprung_mass",
                               "unsprung_mass", "tire_pressure", "dead_weight"):
        for key in ("structural_damping",):
            if last == key:
                return "Pa s"
        for suffix, unit in _PARAM_UNITS:
            if last == suffix or last.endswith(suffix) and (suffix.startswith("_") or len(last) > len(suffix)):
                return unit
    return ""


def _arrow_type(values):
    import pyarrow as pa

    kinds = {type(v) for v in values if v is not None}
    if not kinds:
        return None
    if kinds <= {bool}:
        return pa.bool_()
    if kinds <= {int}:
        return pa.int64()
    if kinds <= {int, float}:
        return pa.float64()
    if kinds <= {str}:
        return pa.string()
    if kinds <= {list, tuple}:
        return pa.list_(pa.string())
    raise InputError(f"cannot store values of types {sorted(k.__name__ for k in kinds)}")


def rows_to_table(rows: list[dict], *, types: dict | None = None, settings: dict | None = None):
    """A pyarrow Table of ``rows`` (columns in first-seen order; a column that is None in every row
    takes its type from ``types`` or is left out, to be filled with nulls on read)."""
    import pyarrow as pa

    names = list(dict.fromkeys(k for r in rows for k in r))
    fields, arrays = [], []
    for n in names:
        vals = [r.get(n) for r in rows]
        t = (types or {}).get(n) or _arrow_type(vals)
        if t is None:
            continue
        if t == pa.float64():
            vals = [None if v is None else float(v) for v in vals]
        u = unit_of(n, settings)
        fields.append(pa.field(n, t, metadata={"unit": u} if u else None))
        arrays.append(pa.array(vals, type=t))
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields))


def _chunk_name(kind: str) -> str:
    return f"{time.time_ns():020d}-{kind}-{os.getpid()}-{next(_SEQ):06d}.parquet"


def _write_table(table, path: Path) -> Path:
    import pyarrow.parquet as pq

    from truckride._io import atomic_write

    with atomic_write(path, "wb") as fh:
        pq.write_table(table, fh, compression="zstd")
        fh.flush()
        os.fsync(fh.fileno())
    return path


def append_rows(out, rows: list[dict], **kw) -> Path:
    """Write ``rows`` as one new chunk in ``OUT/results/`` (atomically); returns its path."""
    res = Path(out) / RESULTS
    res.mkdir(parents=True, exist_ok=True)
    return _write_table(rows_to_table(rows, **kw), res / _chunk_name("chunk"))


def _chunks(out) -> list[Path]:
    res = Path(out) / RESULTS
    if res.exists() and not res.is_dir():  # not "no rows yet": the store's rows are gone
        raise InputError(f"{str(res)!r} is a file; the result store {RESULTS}/ must be a folder of Parquet chunks")
    if not res.is_dir():
        return []
    return sorted(p for p in res.iterdir() if p.suffix == ".parquet" and not p.name.startswith("."))


def _read_all(files):
    import pyarrow as pa
    import pyarrow.parquet as pq

    tables = []
    for f in files:
        try:
            t = pq.read_table(f)
        except FileNotFoundError:  # compacted away between listing and reading
            continue
        except Exception as exc:  # noqa: BLE001 - any unreadable file is reported the same way
            raise InputError(f"result chunk {str(f)!r} is unreadable ({type(exc).__name__}: "
                             f"{str(exc).splitlines()[0] if str(exc) else ''})") from None
        missing = [c for c in _ROW_COLUMNS if c not in t.column_names]
        if missing:  # another program's Parquet file: never fold it into the store (compaction would)
            raise InputError(f"{str(f)!r} is not a result chunk of truckride (no column {missing[0]!r}); "
                             f"move it out of {RESULTS}/")
        tables.append(t)
    if not tables:
        return None
    return pa.concat_tables(tables, promote_options="permissive")


#: columns every row the runner writes has (a Parquet file without them is not a result chunk)
_ROW_COLUMNS = ("run_id", "status")


def dedupe(table):
    """Keep the last row of each ``run_id`` (in table order)."""
    if table is None or table.num_rows == 0:
        return table
    ids = table.column("run_id").to_pylist()
    last = {}
    for i, r in enumerate(ids):
        last[r] = i
    if len(last) == len(ids):
        return table
    keep = sorted(last.values())
    return table.take(keep)


def read_results(out):
    """Every run's row in ``OUT/results/`` (one per ``run_id``, the last written), or None when empty."""
    return dedupe(_read_all(_chunks(out)))


def compact(out) -> int:
    """Merge the chunks of ``OUT/results/`` into one (atomic write, then the merged chunks removed).

    Call it only while holding :func:`folder_lock`. Returns the number of rows.
    """
    files = _chunks(out)
    if len(files) <= 1:
        t = _read_all(files)
        return 0 if t is None else dedupe(t).num_rows
    t = dedupe(_read_all(files))
    if t is None:
        return 0
    # name it after the newest chunk it holds, so it sorts where its rows were
    newest = files[-1].name.split("-", 1)[0]
    target = files[-1].parent / f"{newest}-compact-{os.getpid()}-{next(_SEQ):06d}.parquet"
    _write_table(t, target)
    for f in files:
        with contextlib.suppress(FileNotFoundError):
            f.unlink()
    return t.num_rows


def write_plan(out, runs, settings=None) -> Path:
    """``OUT/plan.parquet``: the planned runs (run_id, index, columns, spec JSON), atomically."""
    rows = [{"run_id": r.run_id, "index": i, **r.column_dict(), "spec": r.canonical} for i, r in enumerate(runs)]
    types = None
    if not rows:
        import pyarrow as pa

        types = {"run_id": pa.string()}
        rows = []
    return _write_table(rows_to_table(rows, types=types, settings=settings), Path(out) / PLAN)


def read_plan(out):
    """The plan table of a campaign folder, or None where there is none."""
    import pyarrow.parquet as pq

    p = Path(out) / PLAN
    if not p.is_file():
        return None
    try:
        t = pq.read_table(p)
    except Exception as exc:  # noqa: BLE001 - any unreadable plan is reported the same way
        raise InputError(f"plan {str(p)!r} is unreadable ({type(exc).__name__}: "
                         f"{str(exc).splitlines()[0] if str(exc) else ''}); run the campaign again to rewrite it") from None
    if "run_id" not in t.column_names:
        raise InputError(f"plan {str(p)!r} has no run_id column; run the campaign again to rewrite it")
    return t


def clean_temporaries(out) -> int:
    """Remove temporary files a killed writer left in ``results/`` and ``signals/`` (hold the lock)."""
    n = 0
    for sub in (RESULTS, SIGNALS, "."):
        d = Path(out) / sub
        if d.is_dir():
            for p in d.iterdir():
                if p.name.startswith(".") and p.name.endswith(".tmp"):
                    with contextlib.suppress(FileNotFoundError):
                        p.unlink()
                        n += 1
    return n


LOCK = ".lock"


@contextlib.contextmanager
def folder_lock(out, *, wait: bool = False):
    """Hold ``OUT/.lock`` (``flock``; the kernel releases it if the process dies) and remove it on release,
    so a finished campaign leaves no lock file holding a dead process id.

    Removing a lock file is safe only if a process that opened it just before checks, once it holds
    the lock, that the file is still the one at the path; so each acquire compares the inodes and
    tries again with the new file when they differ.

    Raises
    ------
    InputError
        Another process holds it (a campaign is running in the folder) and ``wait`` is False.
    """
    import fcntl

    path = Path(out) / LOCK
    while True:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except BlockingIOError:
            other = os.pread(fd, 64, 0).decode(errors="replace").strip() or "another process"
            os.close(fd)
            raise InputError(f"folder {str(out)!r} is in use by a running campaign (pid {other}); "
                             "wait for it or use another --out") from None
        try:
            same = os.stat(path).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)  # the holder removed it while we waited: lock the file now at the path
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
        yield
    finally:
        with contextlib.suppress(FileNotFoundError):
            path.unlink()  # while still held: a waiter that got this file sees it gone and tries again
        os.close(fd)


def is_locked(out) -> bool:
    """True while a campaign runs in ``out`` (its ``.lock`` held); creates and changes nothing."""
    import fcntl

    try:
        fd = os.open(Path(out) / LOCK, os.O_RDONLY)
    except OSError:  # no lock file: nothing runs here (a running campaign always has one)
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)  # closing drops a shared lock taken here
    return False


def try_lock(out):
    """A held :func:`folder_lock` context, or None if another process holds it."""
    cm = folder_lock(out)
    try:
        cm.__enter__()
    except InputError:
        return None
    return cm
