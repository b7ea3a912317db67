"""What every subcommand shares: one-line errors, ``--json``/``--plot`` flags, speed in km/h,
the output-path check and the size guard.

A subcommand module defines ``register(subparsers)`` which adds its parser and sets
``func=run``; ``run(args)`` returns a JSON-able dict (printed with ``--json``) and a
text report. Heavy imports (mujoco, matplotlib) happen inside ``run`` so ``--help``
stays fast.

Outputs are declared once per parser (:func:`output_file`, :func:`output_folder`;
``--plot`` is declared by :func:`add_output_flags`) and :func:`check_outputs` checks all of
them before any work starts (:func:`truckride.cli.main` calls it): a file must not be a
folder, a folder must not be a file, the folder that will hold it must exist (or be an output
folder of the same command) and be writable. :func:`check_size` refuses a run whose arrays
would not fit in memory, naming the memory it would need.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from pathlib import Path

from truckride._memory import MAX_BYTES, check_size, memory_limit
from truckride.errors import InputError
from truckride.units import KMH  # the CLI is the only place km/h is read or written

__all__ = ["Parser", "add_output_flags", "emit", "kmh", "positive_float", "positive_int", "non_negative_int",
           "check_plot_path", "KMH", "seed", "bounded_float", "bounded_int", "output_file", "output_folder",
           "check_outputs", "check_size", "memory_limit", "progress_enabled", "MAX_BYTES", "vehicle_params",
           "add_params_flags", "add_set_flag", "set_assignment",
           "quiet_mujoco_log", "MUJOCO_MESSAGES"]



# "-1,2", "-1e-3", "-.5": values, not options (argparse's own pattern knows only "-1" and "-1.5")
_NEGATIVE = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?([,;:][-+.\deE]*)*$")


class Parser(argparse.ArgumentParser):
    """ArgumentParser whose usage errors are one line and exit with code 2, and which reads
    ``-1,2`` or ``-1e-3`` after an option as a value."""

    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self._negative_number_matcher = _NEGATIVE

    def error(self, message):  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message}\n")


def _number(text: str, what: str, ok, allowed: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number; {what} must be {allowed}") from None
    if not math.isfinite(v) or not ok(v):
        raise argparse.ArgumentTypeError(f"{text} is not allowed; {what} must be {allowed}")
    return v


def kmh(text: str) -> float:
    """argparse type: a speed in km/h (> 0, < 400), returned in m/s."""
    return _number(text, "speed", lambda v: 0 < v < 400, "> 0 and < 400 km/h") * KMH


def positive_float(text: str) -> float:
    """argparse type: a finite number > 0."""
    return _number(text, "the value", lambda v: v > 0, "a finite number > 0")


def _integer(text: str, lowest: int) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer >= {lowest}") from None
    if v < lowest:
        raise argparse.ArgumentTypeError(f"{text} is not allowed; must be an integer >= {lowest}")
    return v


def bounded_float(what: str, lo: float, hi: float, *, lo_open: bool = False, unit: str = ""):
    """argparse type: a finite number in [lo, hi] (``(lo, hi]`` with ``lo_open``), named ``what``."""
    u = f" {unit}" if unit else ""
    allowed = f"{'>' if lo_open else '>='} {lo:g} and <= {hi:g}{u}"
    return lambda text: _number(text, what, (lambda v: lo < v <= hi) if lo_open else (lambda v: lo <= v <= hi), allowed)


def bounded_int(what: str, lo: int, hi: int):
    """argparse type: an integer in [lo, hi], named ``what`` (a documented maximum)."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer; {what} must be an integer "
                                             f"from {lo} to {hi}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"{text} is not allowed; {what} must be an integer from {lo} to {hi}")
        return v
    return parse


def seed(text: str) -> int:
    """argparse type: a random seed, an integer from 0 to 2**32 - 1."""
    return bounded_int("the seed", 0, 2**32 - 1)(text)


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1."""
    return _integer(text, 1)


def non_negative_int(text: str) -> int:
    """argparse type: an integer >= 0."""
    return _integer(text, 0)


def add_output_flags(p: argparse.ArgumentParser, *, plot: bool = True) -> None:
    """Add ``--json`` (numbers as JSON on stdout) and ``--plot FILE``."""
    p.add_argument("--json", action="store_true", help="print the numbers as JSON on stdout")
    if plot:
        p.add_argument("--plot", metavar="FILE", help="write a figure (PNG, PDF or SVG by suffix)")
        output_file(p, "plot", (".png", ".pdf", ".svg"))


def _declare(p, dest: str, kind: str, suffixes) -> None:
    specs = list(p.get_default("_outputs") or ())
    specs.append((dest, kind, tuple(s.lower() for s in suffixes or ())))
    p.set_defaults(_outputs=specs)


def output_file(p: argparse.ArgumentParser, dest: str, suffixes=None) -> None:
    """Declare ``args.<dest>`` an output file (``suffixes``: the allowed endings), checked before any work."""
    _declare(p, dest, "file", suffixes)


def output_folder(p: argparse.ArgumentParser, dest: str) -> None:
    """Declare ``args.<dest>`` an output folder (created by the run), checked before any work."""
    _declare(p, dest, "dir", ())


def _flag(dest: str) -> str:
    return "--" + dest.replace("_", "-")


def _probe(folder: Path, flag: str) -> None:
    """Fail unless a file can be created in the existing ``folder`` (the nearest existing one)."""
    import tempfile

    try:
        with tempfile.TemporaryFile(dir=folder, prefix=f".truckride-probe.{os.getpid()}."):
            pass
    except OSError as exc:
        raise InputError(f"{flag}: cannot write into folder {str(folder)!r} ({exc.strerror})") from None


def _existing_base(p: Path, flag: str) -> Path:
    """The nearest existing ancestor of the folder ``p`` (``p`` itself if it exists); it must be a folder."""
    q = p
    while not q.exists():
        if q.parent == q:
            break
        q = q.parent
    if q.exists() and not q.is_dir():
        raise InputError(f"{flag}: {str(q)!r} is a file, so the folder {str(p)!r} cannot be made")
    return q


def check_outputs(args) -> None:
    """Check every declared output of ``args`` before any work (module notes); raise InputError."""
    specs = getattr(args, "_outputs", None) or ()
    given = [(dest, kind, suf, Path(v)) for dest, kind, suf in specs if (v := getattr(args, dest, None)) is not None]
    folders = [p for _, kind, _, p in given if kind == "dir"]
    seen: dict = {}
    for dest, kind, suffixes, p in given:
        flag = _flag(dest)
        key = os.path.abspath(p)
        if key in seen:
            raise InputError(f"{flag} {str(p)!r} is also given to {seen[key]}; each output needs its own path")
        seen[key] = flag
        if kind == "file-or-dir":  # a folder (existing, or a name without suffix), else a file with a suffix
            kind = "dir" if p.is_dir() or not p.suffix else "file"
        if kind == "dir":
            if p.exists() and not p.is_dir():
                raise InputError(f"{flag} {str(p)!r} is a file; a folder is expected (it is created if missing)")
            _probe(_existing_base(p, flag), flag)
            continue
        if suffixes and p.suffix.lower() not in suffixes:
            raise InputError(f"{flag} file {str(p)!r} must end in {_alternatives(suffixes)}")
        if p.is_dir():
            raise InputError(f"{flag} {str(p)!r} is a folder; a file name is expected")
        parent = p.parent if str(p.parent) else Path(".")
        if not parent.is_dir():
            made = any(parent == f or f in parent.parents for f in folders)
            if not made:
                raise InputError(f"{flag}: folder {str(parent)!r} for {str(p)!r} does not exist")
        _probe(_existing_base(parent, flag), flag)


def progress_enabled(args) -> bool:
    """Progress bars only on a terminal, never with ``--json``."""
    return sys.stderr.isatty() and not getattr(args, "json", False)


def emit(args, result: dict, text: str) -> None:
    """Print ``result`` as JSON when ``--json`` was given, else the human-readable ``text``."""
    if getattr(args, "json", False):
        json.dump(result, sys.stdout, indent=2, allow_nan=False)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(text.rstrip("\n") + "\n")


def check_plot_path(path) -> None:
    """Fail before any work if the plot file cannot be written (for callers outside :func:`check_outputs`)."""
    if path is None:
        return
    ns = argparse.Namespace(plot=path, _outputs=[("plot", "file", (".png", ".pdf", ".svg"))])
    check_outputs(ns)


def _alternatives(items) -> str:
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " or " + items[-1]


def set_assignment(text: str) -> tuple[str, object]:
    """argparse type of ``--set PATH=VALUE``: ``(path, value)`` (:func:`truckride.params.paths.parse_assignment`)."""
    from truckride.params.paths import parse_assignment

    try:
        return parse_assignment(text)
    except InputError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix("--set ")) from None


def add_set_flag(p: argparse.ArgumentParser, help: str | None = None) -> None:
    """Add ``--set PATH=VALUE`` (repeatable, into ``args.set`` as ``(path, value)`` pairs): one
    parameter of the set by its dotted path (:mod:`truckride.params.paths`)."""
    p.add_argument("--set", action="append", default=[], type=set_assignment, metavar="PATH=VALUE",
                   help=help or "change one vehicle parameter by its dotted path, checked as in the TOML file "
                   "(repeatable; e.g. seat.suspension_k=7500, axles.rear.suspension.damping=31000)")


def add_params_flags(p: argparse.ArgumentParser, default: str = "realistic", help: str | None = None) -> None:
    """Add ``--params NAME|FILE`` (a built-in vehicle set or a TOML file) and ``--set PATH=VALUE``
    (repeatable), read together by :func:`vehicle_params`."""
    p.add_argument("--params", default=default, metavar="NAME|FILE",
                   help=help or f"vehicle parameter set: {', '.join(_builtin_sets())} or a TOML file (default {default})")
    add_set_flag(p)


def vehicle_params(args, spec: str | None = None):
    """The vehicle of a command: ``--params NAME|FILE`` loaded, the ``--set PATH=VALUE`` values applied.

    Parameters
    ----------
    args : argparse.Namespace or str
        The parsed arguments (``args.params``, ``args.set`` of :func:`add_params_flags`), or a set's
        name or file alone (no ``--set``).
    spec : str or None
        The set to load instead of ``args.params`` (``route``: the route file's set).

    Raises
    ------
    InputError
        One line: :func:`truckride.params.load_params` refuses an unknown name, a folder, a missing,
        huge or non-UTF-8 file, a file of another kind (quarter car) and any bad value;
        :func:`truckride.params.paths.with_values` an unknown path (naming the nearest ones), a
        path given twice and a value the TOML loader refuses.
    """
    from truckride.params import load_params
    from truckride.params.paths import with_values

    if isinstance(args, str | os.PathLike):
        return load_params(args)
    params = load_params(spec if spec is not None else args.params)
    return with_values(params, getattr(args, "set", None) or [])


#: MuJoCo's last warnings of this process (at most 100), kept by :func:`quiet_mujoco_log` instead of
#: MuJoCo's default handler, which prints them to stderr and appends them to ``MUJOCO_LOG.TXT`` in
#: the current folder
MUJOCO_MESSAGES: list[str] = []


def _keep_mujoco_warning(text: str) -> None:
    if len(MUJOCO_MESSAGES) >= 100:
        del MUJOCO_MESSAGES[0]
    MUJOCO_MESSAGES.append(str(text))


def quiet_mujoco_log() -> None:
    """Route MuJoCo's warnings into :data:`MUJOCO_MESSAGES`: no ``MUJOCO_LOG.TXT`` in the user's folder
    and no raw warning lines on stderr (issue 24, item 20).  The simulation still sees every
    instability through ``mjData.warning`` and reports it in one line.  Import mujoco only after
    :func:`truckride.render.select_gl_backend` where a video is rendered.  A handler already
    installed (by a script) is left as it is."""
    import mujoco

    if mujoco.get_mju_user_warning() is None:
        mujoco.set_mju_user_warning(_keep_mujoco_warning)


def _builtin_sets() -> tuple[str, ...]:
    """The built-in vehicle parameter sets' names (for help texts)."""
    from truckride.params.io import BUILTIN_SETS

    return tuple(BUILTIN_SETS)
