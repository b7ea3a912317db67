"""File output that never half-writes, text input with clear errors, and output-folder manifests.

Every file truckride writes goes through :func:`atomic_write`: the data is written to a
temporary file beside the target (``.<name>.<pid>.<random>.tmp``) and moved into place only
when complete, so an error (or Ctrl-C) leaves the previous file, or no file, never a truncated
one. A run killed outright (SIGKILL) can leave such a temporary file behind: every command that
writes a folder opens it with :func:`begin_output_folder`, which removes our stale temporaries
(those whose process is gone) and the folder's old ``manifest.json``, and closes it with
:func:`write_manifest` (what was written, by which command and version), written last — a
folder without a manifest is incomplete.

Every text file truckride reads goes through :func:`read_text`: a folder, a missing file, a
file above the size limit or one that is not UTF-8 is one :class:`InputError` line; a UTF-8 byte
order mark is dropped.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from truckride.errors import InputError

__all__ = ["atomic_write", "save_figure", "write_json", "read_csv_table", "write_csv_table", "read_text",
           "clean_stale_temporaries", "begin_output_folder", "write_manifest", "read_csv_units", "MANIFEST", "MAX_TEXT_BYTES"]

#: the largest text file (CSV, TOML) read into memory [bytes]
MAX_TEXT_BYTES = 256 * 2**20
#: written last into every output folder: the files, the command and the version
MANIFEST = "manifest.json"
# our temporaries: .<name>.<pid>.<random>.tmp (atomic_write) and .<name>.<pid>.tmp (streamed records)
_TEMP = re.compile(r"^\.(?P<name>.+?)\.(?P<pid>\d+)(?:\.[A-Za-z0-9_]+)?\.tmp(?:\.[A-Za-z0-9]+)?$")


@contextlib.contextmanager
def atomic_write(path, mode: str = "w", **kw):
    """Open a temporary file beside ``path``; move it to ``path`` only if the block succeeds."""
    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(f"output folder {str(parent)!r} does not exist")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.{os.getpid()}.", suffix=".tmp", dir=parent)
    os.close(fd)
    try:
        with open(tmp, mode, **kw) as fh:
            yield fh
        # mkstemp makes the file private (0600); give it the permissions a plain open() would.
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def _pid_alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_stale_temporaries(folder, *, min_age: float = 0.0) -> list[Path]:
    """Remove our temporary files in ``folder`` whose writing process is gone; return them.

    Only names of our own pattern (``.<name>.<pid>[.<random>].tmp``) are touched, and only when
    that process no longer exists (or the file is older than a day, for a pid since reused).
    """
    folder = Path(folder)
    removed = []
    if not folder.is_dir():
        return removed
    now = time.time()
    for p in folder.iterdir():
        m = _TEMP.match(p.name)
        if not m or not p.is_file():
            continue
        try:
            age = now - p.stat().st_mtime
        except FileNotFoundError:
            continue
        if age < min_age:
            continue
        if not _pid_alive(int(m["pid"])) or age > 86400:
            with contextlib.suppress(FileNotFoundError):
                p.unlink()
                removed.append(p)
    return removed


def begin_output_folder(folder) -> Path:
    """Create ``folder``, remove our stale temporaries and its old manifest (the folder is now incomplete)."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise InputError(f"output folder {str(folder)!r} exists and is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create output folder {str(folder)!r}: {exc.strerror}") from None
    clean_stale_temporaries(folder)
    with contextlib.suppress(FileNotFoundError):
        (folder / MANIFEST).unlink()
    return folder


def write_manifest(folder, files, *, command: str | None = None, extra: dict | None = None) -> Path:
    """Write ``folder/manifest.json`` last: each file written (name, bytes), the command and the version."""
    from truckride import __version__

    folder = Path(folder)
    rows = []
    for f in files:
        f = Path(f)
        p = f if f.is_absolute() or f.parent != Path(".") else folder / f
        try:
            rel = str(p.resolve().relative_to(folder.resolve()))
        except ValueError:
            rel = str(p)
        rows.append({"file": rel, "bytes": p.stat().st_size})
    data = {"command": command if command is not None else "truckride " + " ".join(sys.argv[1:]),
            "truckride_version": __version__, "written_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "complete": True, "files": rows} | (extra or {})
    return write_json(folder / MANIFEST, data)


def read_text(path, what: str = "file", *, max_bytes: int = MAX_TEXT_BYTES) -> str:
    """The text of ``path`` (UTF-8, a byte-order mark dropped).

    Raises
    ------
    InputError
        The path does not exist, is a folder, is larger than ``max_bytes`` or is not UTF-8.
    """
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{what} {str(p)!r} is a folder; a file is expected")
    if not p.exists():
        raise InputError(f"{what} {str(p)!r} does not exist")
    try:
        size = p.stat().st_size
        if size > max_bytes:
            raise InputError(f"{what} {str(p)!r} is {size / 2**20:.0f} MiB; at most {max_bytes / 2**20:.0f} MiB "
                             "can be read")
        raw = p.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read {what} {str(p)!r}: {exc.strerror}") from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"{what} {str(p)!r} is not UTF-8 text (byte 0x{raw[exc.start]:02x} at offset {exc.start}); "
                         "save it as UTF-8") from None


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def save_figure(fig, path, **kw) -> Path:
    """Save a matplotlib figure atomically; the format follows the file suffix."""
    path = Path(path)
    fmt = path.suffix.lstrip(".").lower() or "png"
    with atomic_write(path, "wb") as fh:
        fig.savefig(fh, format=fmt, **({"dpi": 120, "bbox_inches": "tight"} | kw))
    return path


def write_json(path, data) -> Path:
    """Write ``data`` as indented JSON atomically."""
    with atomic_write(path, "w") as fh:
        json.dump(data, fh, indent=2, allow_nan=False)
        fh.write("\n")
    return Path(path)


def read_csv_table(path, *, min_rows: int = 2, min_cols: int = 2) -> tuple[list[str], np.ndarray]:
    """Read a numeric CSV with one header line.

    Returns
    -------
    header : list of str
        Column names.
    data : ndarray, shape (rows, cols)
        Finite float values.

    Raises
    ------
    InputError
        Missing, empty or malformed file, too few rows/columns, a non-numeric or
        non-finite cell (the message names the line and column).
    """
    p = Path(path)
    lines = [ln for ln in read_text(p, "CSV file").splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InputError(f"CSV file {str(p)!r} is empty; expected a header line and numeric rows")
    # a name may carry its unit, "seat_acc_z [m/s^2]" (write_csv_table): the column is "seat_acc_z"
    header = [split_unit(h)[0] for h in next(csv.reader([lines[0]]))]
    if len(header) < min_cols:
        raise InputError(f"CSV file {str(p)!r} has {len(header)} column(s); at least {min_cols} are required")
    body = lines[1:]
    if len(body) < min_rows:
        raise InputError(f"CSV file {str(p)!r} has {len(body)} data row(s); at least {min_rows} are required")
    try:
        data = np.loadtxt(io.StringIO("\n".join(body)), delimiter=",", ndmin=2)
        ok = data.shape[1] == len(header)
    except ValueError:
        ok = False
    if not ok:
        _locate_bad_cell(p, header, body)  # raises with the line and column
    if not np.isfinite(data).all():
        i, j = np.argwhere(~np.isfinite(data))[0]
        raise InputError(f"CSV file {str(p)!r} line {i + 2} column {header[j]!r}: {data[i, j]} is not finite")
    return header, data


_UNIT_IN_NAME = re.compile(r"^(?P<name>.*?)\s*\[(?P<unit>[^\[\]]*)\]$")


def split_unit(header_name: str) -> tuple[str, str]:
    """``"seat_acc_z [m/s^2]"`` → ``("seat_acc_z", "m/s^2")``; a name without brackets has unit ``""``."""
    h = header_name.strip()
    m = _UNIT_IN_NAME.match(h)
    return (m.group("name"), m.group("unit").strip()) if m and m.group("name") else (h, "")


def read_csv_units(path) -> dict[str, str]:
    """The units of a CSV's columns: from its header names (``seat_acc_z [m/s^2]``, as
    :func:`write_csv_table` writes them), or from the ``# units:`` comment line older truckride
    versions wrote (empty if it has neither)."""
    try:
        with open(path, encoding="utf-8-sig", errors="replace") as fh:
            for line in fh:
                if line.startswith(_UNITS_TAG):
                    pairs = (item.split("=", 1) for item in line[len(_UNITS_TAG):].strip().split(","))
                    return {k.strip(): v.strip() for k, v in (p for p in pairs if len(p) == 2)}
                if line.strip() and not line.lstrip().startswith("#"):
                    names = (split_unit(h) for h in next(csv.reader([line])))
                    return {n: u for n, u in names if u}
    except OSError:
        pass
    return {}


def _locate_bad_cell(p: Path, header: list[str], body: list[str]) -> None:
    for i, r in enumerate(csv.reader(body)):
        if len(r) != len(header):
            raise InputError(f"CSV file {str(p)!r} line {i + 2}: {len(r)} fields, header has {len(header)}")
        for j, c in enumerate(r):
            try:
                float(c)
            except ValueError:
                raise InputError(
                    f"CSV file {str(p)!r} line {i + 2} column {header[j]!r}: {c.strip()!r} is not a number"
                ) from None
    raise InputError(f"CSV file {str(p)!r} is malformed")


_UNITS_TAG = "# units: "


def write_csv_table(path, header, columns, fmt: str = "%.9g", *, units: dict | None = None) -> Path:
    """Write equal-length columns with a header line, atomically.

    ``units`` (column name -> unit) go into the header names, ``t [s],seat_acc_z [m/s^2]``, which
    :func:`read_csv_units` and :func:`read_csv_table` read back. The file is one header line and
    numbers, so a default reader (``pandas.read_csv``, a spreadsheet, ``csv.DictReader``)
    reads it as it is; a comment line above the header (what this wrote before) is read as the header.
    """
    arr = np.column_stack([np.asarray(c, dtype=float) for c in columns])
    units = units or {}
    with atomic_write(path, "w", newline="") as fh:
        fh.write(",".join(f"{h} [{units[h]}]" if units.get(h) else h for h in header) + "\n")
        np.savetxt(fh, arr, delimiter=",", fmt=fmt)
    return Path(path)
