"""Parameter sets from and to TOML, with loud validation.

A vehicle file has the tables ``[frame]``, ``[[axles]]`` (each with ``[axles.suspension]`` and
``[axles.tire]``), ``[[lumped]]``, ``[cab]`` (optional), ``[body]`` (optional: the cargo body on
subframe mounts), ``[seat]`` and ``[driver]``, plus the
top-level keys ``name`` and ``description``; a quarter-car file has its keys at top level with
``kind = "quarter_car"``. Unknown keys are refused with the allowed keys listed, and every
invalid value is refused with the file, the key path, the value and the allowed range.

The built-in sets are TOML files beside this module (``thesis.toml``, ``realistic.toml``,
``quarter_car_thesis.toml``); each value there carries its source in a comment.

**A file on a base.** ``base = "realistic"`` (a built-in set) or ``base = "other.toml"`` (a path
relative to the file) at the top of a file makes it give only what changes::

    base = "realistic"

    [seat]
    suspension_k = 6000.0

    [[axles]]
    name = "rear"             # the axle it changes, by name
    [axles.suspension]
    damping = 30000.0

The file's tables are merged onto the base's (:func:`merge_tables`): a table key by key, the
``[[axles]]`` and ``[[lumped]]`` arrays of tables element by element matched by ``name`` (an axle
with a name the base does not have is an error naming the base's axles; a lumped mass with a new
name is added after the base's), every other value (a number, a string, a plain array such as
``mount_x``) replaced. ``kind``, ``name``, ``description`` and every required key come from the
base unless the file gives them. A base may have a base; a cycle is refused.
"""

from __future__ import annotations

import dataclasses
import math
import re
import tomllib
import types
import typing
from pathlib import Path

from truckride.errors import InputError
from truckride.params.air_spring import AirSpringParams, LevellingValveParams
from truckride.params.bogie import BogieParams
from truckride.params.coupling import CouplingParams, TrailerParams
from truckride.params.vehicle import (
    AxleParams,
    BodyParams,
    CabParams,
    DriverParams,
    FrameParams,
    LumpedMass,
    QuarterCarParams,
    SeatParams,
    SuspensionParams,
    TireParams,
    VehicleParams,
)

__all__ = [
    "BUILTIN_SETS",
    "BUILTIN_QUARTER_CAR_SETS",
    "KINDS",
    "build_dataclass",
    "dataclass_from_dict",
    "load_params",
    "load_quarter_car",
    "merge_tables",
    "params_from_dict",
    "quarter_car_from_dict",
    "read_set",
    "read_toml",
    "resolve_set",
    "set_files",
    "set_sha256",
    "to_toml",
    "to_dict",
]

_HERE = Path(__file__).resolve().parent
BUILTIN_SETS = {"realistic": _HERE / "realistic.toml", "thesis": _HERE / "thesis.toml",
                "rigid-6x4": _HERE / "rigid-6x4.toml", "tractor-semitrailer": _HERE / "tractor-semitrailer.toml"}
BUILTIN_QUARTER_CAR_SETS = {"thesis": _HERE / "quarter_car_thesis.toml"}

# which dataclass a nested table / array of tables becomes
_NESTED = {
    (VehicleParams, "frame"): FrameParams,
    (VehicleParams, "axles"): AxleParams,
    (VehicleParams, "lumped"): LumpedMass,
    (VehicleParams, "cab"): CabParams,
    (VehicleParams, "body"): BodyParams,
    (VehicleParams, "seat"): SeatParams,
    (VehicleParams, "driver"): DriverParams,
    (AxleParams, "suspension"): SuspensionParams,
    (AxleParams, "tire"): TireParams,
    (AxleParams, "air_spring"): AirSpringParams,
    (AxleParams, "levelling_valve"): LevellingValveParams,
    (VehicleParams, "trailers"): TrailerParams,
    (VehicleParams, "bogies"): BogieParams,
    (TrailerParams, "frame"): FrameParams,
    (TrailerParams, "coupling"): CouplingParams,
    (TrailerParams, "lumped"): LumpedMass,
}
_ARRAYS = {(VehicleParams, "axles"), (VehicleParams, "lumped"), (VehicleParams, "trailers"),
           (VehicleParams, "bogies"), (TrailerParams, "lumped")}


def _base_type(cls, name):
    hints = typing.get_type_hints(cls)
    t = hints[name]
    if isinstance(t, types.UnionType) or typing.get_origin(t) is typing.Union:
        args = [a for a in typing.get_args(t) if a is not type(None)]
        t = args[0]
    return t


def build_dataclass(cls, data, path: str = "", *, nested=None, arrays=frozenset()):
    """Construct dataclass ``cls`` from a TOML table, naming ``path`` in every error.

    The one loader of the typed parameter sets (vehicle, quarter car, test rig): unknown keys are
    refused with the allowed keys listed, a value of the wrong type with its key path, a missing
    required key with the required ones, and an :class:`InputError` of the class's own validation
    is prefixed with the table it came from. Integers are accepted for ``float`` fields.

    Parameters
    ----------
    cls : type
        A dataclass whose fields carry type annotations.
    data : dict
        The parsed TOML table.
    path : str
        Key path of the table (``""`` = top level), used in the messages.
    nested : dict or None
        ``{(parent class, field name): child dataclass}`` for the fields that are sub-tables;
        ``None``: those of :class:`VehicleParams`.
    arrays : set
        The ``(parent class, field name)`` of ``nested`` that are arrays of tables (built into
        tuples); with ``nested=None``, those of :class:`VehicleParams`.

    Raises
    ------
    InputError
        ``"<key path>: <what is wrong>"`` (see :func:`params_from_dict`).
    """
    if nested is None:
        nested, arrays = _NESTED, _ARRAYS
    where = path or "top level"
    if not isinstance(data, dict):
        raise InputError(f"[{where}] must be a table, got {type(data).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = [k for k in data if k not in fields]
    if unknown:
        raise InputError(f"unknown key {'.'.join(filter(None, [path, unknown[0]]))!r}; allowed keys: {', '.join(fields)}")
    kwargs = {}
    for name, value in data.items():
        key = f"{path}.{name}" if path else name
        sub = nested.get((cls, name))
        if sub is not None and (cls, name) in arrays:
            if not isinstance(value, list):
                raise InputError(f"{key} must be an array of tables ([[{key}]]), got {type(value).__name__}")
            kwargs[name] = tuple(build_dataclass(sub, v, f"{key}[{i}]", nested=nested, arrays=arrays)
                                 for i, v in enumerate(value))
        elif sub is not None:
            kwargs[name] = build_dataclass(sub, value, key, nested=nested, arrays=arrays)
        elif typing.get_args(_base_type(cls, name))[:1] == (str,):
            # an array of names (``tuple[str, ...]``: a bogie's axles)
            if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
                raise InputError(f"{key} must be an array of names (strings), got {value!r}")
            kwargs[name] = tuple(value)
        elif typing.get_origin(_base_type(cls, name)) is tuple:
            # an array of numbers (``tuple[float, ...]``: the cargo body's mount stations and rates)
            if not isinstance(value, list) or not all(isinstance(v, int | float) and not isinstance(v, bool)
                                                      for v in value):
                raise InputError(f"{key} must be an array of numbers, got {value!r}")
            kwargs[name] = tuple(float(v) for v in value)
        else:
            t = _base_type(cls, name)
            if t is float and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            ok = isinstance(value, t) and not (t in (int, float) and isinstance(value, bool))
            if not ok:
                raise InputError(f"{key} must be {t.__name__}, got {value!r}")
            kwargs[name] = value
    missing = [n for n, f in fields.items() if n not in kwargs and f.default is dataclasses.MISSING
               and f.default_factory is dataclasses.MISSING]
    if missing:
        raise InputError(f"[{where}] is missing required key {missing[0]!r}; required: {', '.join(missing)}")
    try:
        return cls(**kwargs)
    except InputError as exc:
        raise InputError(f"[{where}] {exc}") from None


def dataclass_from_dict(cls, data: dict, *, source: str = "<dict>", what: str = "parameter file",
                        nested=None, arrays=frozenset()):
    """:func:`build_dataclass` of a whole file's table, every error prefixed ``<what> '<source>': ``."""
    try:
        return build_dataclass(cls, data, "", nested=nested, arrays=arrays)
    except InputError as exc:
        raise InputError(f"{what} {source!r}: {exc}") from None


def read_toml(path: Path, what: str = "parameter file") -> dict:
    """Parse the TOML file ``path`` (read by :func:`truckride._io.read_text`: UTF-8, a byte-order mark
    dropped, at most :data:`truckride._io.MAX_TEXT_BYTES`).

    Raises
    ------
    InputError
        One line naming ``what`` and the path: missing, a folder, too large, not UTF-8, not valid TOML.
    """
    from truckride._io import read_text

    text = read_text(path, what)
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{what} {str(path)!r} is not valid TOML: {exc}") from None


def resolve_set(name_or_path, builtins: dict, what: str = "parameter set") -> Path:
    """The file of a parameter set: a key of ``builtins`` (name → path) or a ``.toml`` path.

    Raises
    ------
    InputError
        ``"unknown <what> '<name>'; allowed: <builtins> or a .toml file"``.
    """
    text = str(name_or_path)
    if text in builtins:
        return builtins[text]
    path = Path(text)
    if path.suffix.lower() != ".toml":
        raise InputError(f"unknown {what} {text!r}; allowed: {', '.join(builtins)} or a .toml file")
    return path


#: arrays of tables merged element by element by ``name`` (:func:`merge_tables`), and what an element
#: is called in messages; those in :data:`_MERGE_APPENDS` take an element of a new name after the base's
_MERGE_BY_NAME = {"axles": "axle", "lumped": "lumped mass", "trailers": "trailer"}
_MERGE_APPENDS = ("lumped",)


def merge_tables(base: dict, over: dict, *, source: str = "<dict>", path: str = "") -> dict:
    """``over`` merged onto ``base`` (neither is changed): the rules of a file with ``base =``.

    A table merges key by key (recursively); an array of tables of :data:`_MERGE_BY_NAME`
    (``axles``, ``lumped``) element by element, each element of ``over`` merged onto the base's
    element of the same ``name`` (an axle whose name the base lacks is an error naming the base's
    axles; a lumped mass of a new name is added at the end); any other value, a plain array
    included, replaces the base's.

    Parameters
    ----------
    base, over : dict
        Parsed TOML tables.
    source : str
        The file ``over`` came from, for messages.
    path : str
        Key path of the tables (``""`` = top level), for messages.

    Raises
    ------
    InputError
        ``"parameter file '<source>': <key path> ..."``: an element without a ``name`` or with a
        name the base does not have (the known names listed).
    """
    out = dict(base)
    for key, value in over.items():
        where = f"{path}.{key}" if path else key
        old = out.get(key)
        if isinstance(old, dict) and isinstance(value, dict):
            out[key] = merge_tables(old, value, source=source, path=where)
        elif (not path and key in _MERGE_BY_NAME and isinstance(old, list) and isinstance(value, list)
              and all(isinstance(e, dict) for e in old + value)):
            out[key] = _merge_by_name(old, value, key, source)
        else:
            out[key] = value
    return out


def _merge_by_name(old: list, new: list, key: str, source: str) -> list:
    what = _MERGE_BY_NAME[key]
    merged = [dict(e) for e in old]
    names = [e.get("name") for e in merged]
    for i, e in enumerate(new):
        name = e.get("name")
        known = ", ".join(str(n) for n in names) or "none"
        if not isinstance(name, str):
            raise InputError(f"parameter file {source!r}: [[{key}]] element {i} needs a name: the {what} of the base "
                             f"it changes; known: {known}")
        if name in names:
            j = names.index(name)
            merged[j] = merge_tables(merged[j], e, source=source, path=f"{key}.{name}")
        elif key in _MERGE_APPENDS:
            merged.append(dict(e))
            names.append(name)
        else:
            raise InputError(f"parameter file {source!r}: [[{key}]] name {name!r} is not an {what} of the base; "
                             f"known {what}s: {known}")
    return merged


def _base_of(data: dict, path: Path, builtins: dict, what: str, name: str | None = None) -> Path | None:
    """The file named by ``base`` in the table of ``path`` (popped; ``name``: the table's name in
    messages, default the path), or ``None`` without one."""
    base = data.pop("base", None)
    if base is None:
        return None
    name = str(path) if name is None else name
    allowed = f"{', '.join(builtins)} or a .toml file (relative to this file)"
    if not isinstance(base, str):
        raise InputError(f"{what} {name!r}: base must be a string, got {base!r}; allowed: {allowed}")
    if base in builtins:
        return Path(builtins[base])
    b = Path(base).expanduser()
    if b.suffix.lower() != ".toml":
        raise InputError(f"{what} {name!r}: unknown base {base!r}; allowed: {allowed}")
    b = b if b.is_absolute() else path.parent / b
    if not b.is_file():
        raise InputError(f"{what} {name!r}: base {base!r} ({str(b)!r}) does not exist; allowed: {allowed}")
    return b


def _read_chain(path, builtins: dict, what: str) -> tuple[dict, list[Path]]:
    """(the merged table, the files from ``path`` down to the last base)."""
    path = Path(path)
    files, tables = [], []
    while path is not None:
        if any(path.resolve() == f.resolve() for f in files):
            chain = " -> ".join(str(f) for f in [*files, path])
            raise InputError(f"{what} {str(files[0])!r}: its bases make a cycle ({chain}); allowed: a chain of "
                             "bases that ends in a file without base")
        data = read_toml(path, what)
        files.append(path)
        nxt = _base_of(data, path, builtins, what)
        tables.append((data, path))
        path = nxt
    merged = {}
    for data, src in reversed(tables):
        merged = merge_tables(merged, data, source=str(src))
    return merged, files


def read_set(path, builtins: dict | None = None, what: str = "parameter file") -> dict:
    """The table of a parameter file with its ``base`` chain merged in (module notes).

    Parameters
    ----------
    path : path-like
        The TOML file.
    builtins : dict or None
        ``{name: path}`` a ``base`` may name (:data:`BUILTIN_SETS`, :data:`BUILTIN_QUARTER_CAR_SETS`);
        ``None``: :data:`BUILTIN_SETS`.
    what : str
        What the file is, for messages.

    Raises
    ------
    InputError
        One line naming the file and the key: a file that cannot be read (:func:`read_toml`), a
        ``base`` that is not a built-in name or an existing ``.toml`` file, a cycle of bases, an
        ``[[axles]]`` element with a name the base does not have.
    """
    return _read_chain(path, BUILTIN_SETS if builtins is None else builtins, what)[0]


def set_files(path, builtins: dict | None = None) -> list[Path]:
    """The files a parameter file is read from: itself, then its base, the base's base ..."""
    return _read_chain(path, BUILTIN_SETS if builtins is None else builtins, "parameter file")[1]


def set_sha256(path, builtins: dict | None = None) -> str:
    """sha256 of what a parameter file's set is made of (hex): of the file's bytes for a file without
    ``base``, else of the sha256 hex digests of the file and each of its bases, one a line."""
    import hashlib

    files = set_files(path, builtins)
    digests = [hashlib.sha256(Path(f).read_bytes()).hexdigest() for f in files]
    if len(digests) == 1:
        return digests[0]
    return hashlib.sha256("\n".join(digests).encode()).hexdigest()


#: the ``kind`` key of a parameter file and the loader that takes each kind
KINDS = {"vehicle": "load_params", "quarter_car": "load_quarter_car"}


def _check_kind(data: dict, expected: str, source: str, needed: str) -> None:
    """Refuse a file whose top-level ``kind`` is not ``expected`` (a vehicle file may leave it out)."""
    kind = data.pop("kind", expected)
    if kind != expected:
        raise InputError(f"parameter file {source!r} is of kind {kind!r} (key 'kind'); {needed} is needed "
                         f"(kind {expected!r}{' or no kind' if expected == 'vehicle' else ''}; kinds: "
                         f"{', '.join(map(repr, KINDS))})")


def _with_base(data: dict, source: str, builtins: dict, what: str) -> dict:
    """``data`` (a parsed table, not changed) merged onto the set its ``base`` names; a ``base`` file
    is taken relative to the folder of ``source`` where that is a file, else the current folder."""
    if "base" not in data:
        return data
    data = dict(data)
    src = Path(source)
    here = src if src.suffix.lower() == ".toml" and src.is_file() else Path.cwd() / "<dict>.toml"
    nxt = _base_of(data, here, builtins, what, source)
    base, _ = _read_chain(nxt, builtins, what)
    return merge_tables(base, data, source=source)


def params_from_dict(data: dict, *, source: str = "<dict>") -> VehicleParams:
    """Build :class:`VehicleParams` from a parsed TOML table (with a ``base``: merged onto that set,
    as :func:`load_params` reads a file).

    Raises
    ------
    InputError
        ``"<source>: <key path>: <what is wrong>"``: a file of another kind (``kind =
        "quarter_car"``; allowed: ``"vehicle"`` or no ``kind``), unknown key (allowed keys listed),
        missing key, wrong type, value out of range, position off the frame.
    """
    data = dict(_with_base(data, source, BUILTIN_SETS, "parameter file"))
    _check_kind(data, "vehicle", source, f"a vehicle parameter set ({', '.join(BUILTIN_SETS)} or such a TOML file)")
    return dataclass_from_dict(VehicleParams, data, source=source)


def quarter_car_from_dict(data: dict, *, source: str = "<dict>") -> QuarterCarParams:
    """Build :class:`QuarterCarParams` from a parsed TOML table (see :func:`params_from_dict`)."""
    data = dict(_with_base(data, source, BUILTIN_QUARTER_CAR_SETS, "parameter file"))
    _check_kind(data, "quarter_car", source, "a quarter-car parameter set")
    return dataclass_from_dict(QuarterCarParams, data, source=source)


def load_params(name_or_path="realistic") -> VehicleParams:
    """A vehicle parameter set: a built-in name (``realistic``, ``thesis``) or a TOML file.

    Parameters
    ----------
    name_or_path : str or path-like
        ``"realistic"`` (default), ``"thesis"``, or the path of a TOML file: a whole set, or with
        ``base = "<set or file>"`` only what differs from that set (module notes).

    Raises
    ------
    InputError
        Unknown name / missing file / invalid TOML / invalid values (see :func:`params_from_dict`).
    """
    if isinstance(name_or_path, VehicleParams):
        return name_or_path
    path = resolve_set(name_or_path, BUILTIN_SETS, "parameter set")
    return params_from_dict(read_set(path, BUILTIN_SETS), source=str(path))


def load_quarter_car(name_or_path="thesis") -> QuarterCarParams:
    """A quarter-car set: ``"thesis"`` (Table 4.2, Blanchard 2003) or a TOML file (whole, or with
    ``base = "thesis"`` or another quarter-car file and only what differs: module notes)."""
    if isinstance(name_or_path, QuarterCarParams):
        return name_or_path
    path = resolve_set(name_or_path, BUILTIN_QUARTER_CAR_SETS, "quarter-car set")
    return quarter_car_from_dict(read_set(path, BUILTIN_QUARTER_CAR_SETS), source=str(path))


def to_dict(obj) -> dict:
    """Plain nested dict of a parameter object (``None`` fields left out, as TOML has no null)."""
    out = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if v is None:
            continue
        if dataclasses.is_dataclass(v):
            out[f.name] = to_dict(v)
            if f.name == "suspension" and getattr(obj, "is_air", False):
                # an air axle's rate is derived from its bags: written out, it would refuse any change of them
                out[f.name].pop("spring_rate", None)
        elif isinstance(v, tuple):
            out[f.name] = [to_dict(e) if dataclasses.is_dataclass(e) else e for e in v]
        else:
            out[f.name] = v
    return out


_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def toml_key(k: str) -> str:
    """A TOML key: bare where it can be, else quoted."""
    return k if _BARE_KEY.match(k) else toml_value(str(k))


def toml_value(v) -> str:
    """A TOML value: bool, int, finite float, string, array, inline table (the one writer of truckride's
    TOML files: parameter sets here, resolved campaigns in :mod:`truckride.experiments`)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise InputError(f"cannot write non-finite value {v} to TOML")
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, list | tuple):
        return "[" + ", ".join(toml_value(e) for e in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{toml_key(k)} = {toml_value(e)}" for k, e in v.items()) + "}"
    raise InputError(f"cannot write {type(v).__name__} to TOML")


_toml_value = toml_value


def _emit_table(d: dict, path: str, lines: list[str], array: bool = False) -> None:
    def table_like(v):  # a sub-table or an array of tables (an array of numbers is a value)
        return isinstance(v, dict) or (isinstance(v, list) and all(isinstance(e, dict) for e in v))

    scalars = {k: v for k, v in d.items() if not table_like(v)}
    if path:
        lines.append("")
        lines.append(f"[[{path}]]" if array else f"[{path}]")
    for k, v in scalars.items():
        lines.append(f"{k} = {_toml_value(v)}")
    for k, v in d.items():
        sub = f"{path}.{k}" if path else k
        if isinstance(v, dict):
            _emit_table(v, sub, lines)
        elif table_like(v):
            for e in v:
                _emit_table(e, sub, lines, array=True)


def to_toml(obj) -> str:
    """TOML text of a :class:`VehicleParams` or :class:`QuarterCarParams`; reloads to an equal object."""
    d = to_dict(obj)
    if isinstance(obj, QuarterCarParams):
        d = {"kind": "quarter_car", **d}
    lines: list[str] = [f"# truckride parameter set {obj.name!r} (SI units; see truckride.params.vehicle)"]
    _emit_table(d, "", lines)
    return "\n".join(lines) + "\n"
