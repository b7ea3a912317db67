"""Dotted parameter paths: ``"seat.suspension_k"`` into a typed parameter set.

A path names one scalar field of the frozen parameter dataclasses (:mod:`truckride.params`,
:mod:`truckride.rig.params`) from the top, one dot a level:

=====================================  ========================================================
``frame.EI``                           a field of a sub-table
``seat.suspension_k``                  (``[seat]`` of the TOML file)
``axles.front.suspension.damping``     an element of an array of tables, by its ``name``
``axles.0.suspension.damping``         ... or by its index (front to rear from 0)
``lumped.engine.mass``                 a lumped mass by name
``damping``                            a top-level field (quarter car, rig)
=====================================  ========================================================

The same paths are campaign factors (:mod:`truckride.experiments.spec`) and the ``--set PATH=VALUE``
of every vehicle command (:func:`truckride.cli._common.vehicle_params`).

The names of things (``name``, ``description``, ``axles.front.name``) are not paths: they are
identity, not parameters. A field that is ``None`` in the set (``frame.pitch_inertia`` of the
realistic truck: the uniform-beam value) can be given a value; a sub-table that is absent (the cab
of a truck without one) has no paths.

Applying values rebuilds the whole set through its TOML loader (:func:`truckride.params.io.build_dataclass`),
so a value is checked exactly as it would be in a parameter file — range, type and the checks
across fields (axle order, mounts on the frame) — and the message names the path.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import types
import typing

from truckride.errors import InputError

__all__ = ["ParamSpace", "nearest", "field_type", "coerce", "parse_assignment", "with_values", "MOVED_PREFIXES"]

#: Fields that name a thing rather than parameterise it.
_IDENTITY = ("name", "description")


#: parts of parameter paths that moved with a change of the sets' layout (old prefix → new): the
#: realistic set's payload was a welded lumped mass ``lumped.payload`` and is now the cargo body
#: on mounts ``[body]``; a path under an old prefix suggests its new place first
MOVED_PREFIXES = {"lumped.payload.": "body."}


def nearest(word: str, candidates, n: int = 3) -> list[str]:
    """The ``n`` closest ``candidates`` to ``word`` for "did you mean" messages: a path whose prefix
    moved (:data:`MOVED_PREFIXES`) first, then :func:`difflib.get_close_matches`, then by shared
    last component."""
    cands = list(candidates)
    out = []
    for old, new in MOVED_PREFIXES.items():
        if word.startswith(old) and new + word[len(old):] in cands:
            out.append(new + word[len(old):])
    out += [c for c in difflib.get_close_matches(word, cands, n=n, cutoff=0.6) if c not in out]
    if len(out) < n:
        tail = word.rsplit(".", 1)[-1]
        for c in difflib.get_close_matches(tail, [c.rsplit(".", 1)[-1] for c in cands], n=2 * n, cutoff=0.6):
            for full in cands:
                if full.rsplit(".", 1)[-1] == c and full not in out:
                    out.append(full)
    if len(out) < n:
        out += [c for c in difflib.get_close_matches(word, cands, n=n, cutoff=0.3) if c not in out]
    return out[:n]


def field_type(cls, name: str) -> type:
    """The scalar type of a dataclass field (``float | None`` → ``float``)."""
    t = typing.get_type_hints(cls)[name]
    if isinstance(t, types.UnionType) or typing.get_origin(t) is typing.Union:
        t = next(a for a in typing.get_args(t) if a is not type(None))
    return t


def _is_dataclass_type(t) -> bool:
    return isinstance(t, type) and dataclasses.is_dataclass(t)


def _walk(obj, prefix: str, out: dict, canon: dict, cprefix: str):
    """Every scalar path under ``obj`` into ``out`` (path → type) and ``canon`` (path → the same
    field's path with every element by its index: one name per field, whichever alias was given)."""
    cls = type(obj)
    for f in dataclasses.fields(obj):
        if f.name in _IDENTITY:
            continue
        v = getattr(obj, f.name)
        key, ckey = f"{prefix}{f.name}", f"{cprefix}{f.name}"
        if dataclasses.is_dataclass(v):
            _walk(v, key + ".", out, canon, ckey + ".")
        elif isinstance(v, tuple):
            names = [getattr(e, "name", None) for e in v]
            unique = all(isinstance(n, str) for n in names) and len(set(names)) == len(names)
            for i, e in enumerate(v):
                if dataclasses.is_dataclass(e):
                    _walk(e, f"{key}.{i}.", out, canon, f"{ckey}.{i}.")
                    if unique:
                        _walk(e, f"{key}.{names[i]}.", out, canon, f"{ckey}.{i}.")
        elif v is None and _is_dataclass_type(field_type(cls, f.name)):
            continue  # an absent sub-table (no cab): nothing to vary
        else:
            t = field_type(cls, f.name)
            if t in (float, int, str, bool):
                out[key] = t
                canon[key] = ckey


class ParamSpace:
    """The dotted paths of one parameter set, their types, and the set with values applied.

    Parameters
    ----------
    params : dataclass instance
        The base set (:class:`~truckride.params.VehicleParams`, :class:`~truckride.params.QuarterCarParams`,
        :class:`~truckride.rig.RigParams`).
    rebuild : callable
        ``rebuild(table: dict, source: str) -> params``: the TOML loader of that kind of set.
    what : str
        What the set is, for messages (``"parameter set 'realistic'"``).

    Examples
    --------
    >>> from truckride.params import load_params, params_from_dict
    >>> ps = ParamSpace(load_params("realistic"), lambda d, s: params_from_dict(d, source=s))
    >>> ps.apply({"seat.suspension_k": 6000.0}).seat.suspension_k
    6000.0
    """

    def __init__(self, params, rebuild, what: str = "parameter set"):
        self.params = params
        self.rebuild = rebuild
        self.what = what
        self.paths: dict[str, type] = {}
        self._canon: dict[str, str] = {}
        _walk(params, "", self.paths, self._canon, "")

    def canonical(self, path: str) -> str:
        """The field ``path`` names, with array elements by index (``axles.front.x`` → ``axles.0.x``)."""
        self.check(path)
        return self._canon[path]

    def check(self, path: str) -> type:
        """The type of ``path``; an unknown path is an :class:`InputError` naming the nearest ones."""
        t = self.paths.get(path)
        if t is None:
            near = nearest(path, self.paths)
            hint = f"; nearest: {', '.join(near)}" if near else ""
            raise InputError(f"unknown parameter path {path!r} in {self.what}{hint}")
        return t

    def coerce(self, path: str, value):
        """``value`` as the field's type (an integer is accepted for a float), else InputError."""
        t = self.check(path)
        return coerce(path, value, t)

    def apply(self, overrides: dict, label: str | None = None):
        """The set with ``{path: value}`` applied, rebuilt and validated by its loader.

        Parameters
        ----------
        overrides : dict
            ``{path: value}``; each value as it would be written in the TOML file.
        label : str or None
            What gave the values (``"--set seat.suspension_k=6000"``): an error is then
            ``"<label>: <what is wrong>"``; ``None``: ``"<path> = <value>, ...: <what is wrong>"``.

        Raises
        ------
        InputError
            An unknown path (the nearest ones named), two paths of one field, a value the
            loader refuses (type, range, checks across fields).
        """
        if not overrides:
            return self.params
        from truckride.params.io import to_dict

        table = to_dict(self.params)
        fields = {}
        for path in overrides:
            other = fields.setdefault(self.canonical(path), path)
            if other != path:  # both would be applied, the later silently winning
                raise InputError(f"{other!r} and {path!r} name the same parameter ({self._canon[path]}); "
                                 "allowed: each parameter once")
        for path, value in overrides.items():
            _set(table, path.split("."), value)
        desc = ", ".join(f"{k} = {v!r}" for k, v in overrides.items())
        if label is not None:
            try:
                return self.rebuild(table, label)
            except InputError as exc:
                # the loader names its source first; the label already says where the values came from
                msg = str(exc).splitlines()[0]
                head = f"{label!r}: "  # after "parameter file", "seat file" ...
                if head in msg:
                    msg = msg[msg.index(head) + len(head):]
                raise InputError(f"{label}: {msg} ({self.what})") from None
        try:
            return self.rebuild(table, f"{self.what} with {desc}")
        except InputError as exc:
            raise InputError(f"{desc}: {str(exc).splitlines()[0]}") from None


def coerce(name: str, value, t: type):
    """``value`` as type ``t`` (float, int, str, bool); an integer is accepted for a float."""
    if t is float and isinstance(value, int | float) and not isinstance(value, bool):
        v = float(value)
        if not math.isfinite(v):
            raise InputError(f"factor {name!r} must be a finite number, got {value!r}")
        return v
    if t is int and isinstance(value, int) and not isinstance(value, bool):
        return int(value)
    if t is int and isinstance(value, float) and value.is_integer():
        return int(value)
    if t in (str, bool) and isinstance(value, t):
        return value
    tn = {float: "a number", int: "an integer", str: "a string", bool: "true or false"}[t]
    raise InputError(f"factor {name!r} must be {tn}, got {value!r}")


def _set(table, parts, value):
    node = table
    for head in parts[:-1]:
        if isinstance(node, list):
            node = node[int(head)] if head.isdigit() else next(e for e in node if e.get("name") == head)
        else:
            node = node[head]
    node[parts[-1]] = value


def parse_assignment(text: str) -> tuple[str, object]:
    """``PATH=VALUE`` (``--set``) as ``(path, value)``.

    ``VALUE`` is read as a TOML value (``6000``, ``1.5e5``, ``true``, ``"thesis"``); a word that is
    not one (``thesis``, ``abc``) is the string itself, so the loader, not this parser, says what
    the field takes.

    Raises
    ------
    InputError
        No ``=`` or an empty path.
    """
    import tomllib

    path, sep, raw = str(text).partition("=")
    path = path.strip()
    if not sep or not path:
        raise InputError(f"--set {text!r} is not PATH=VALUE; allowed: a dotted parameter path, '=', a value "
                         "(e.g. seat.suspension_k=6000)")
    raw = raw.strip()
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw
    return path, value


def _rebuilder(params):
    from truckride.params.io import params_from_dict, quarter_car_from_dict
    from truckride.params.quarter_car import QuarterCarParams
    from truckride.params.vehicle import VehicleParams

    if isinstance(params, VehicleParams):
        return lambda table, source: params_from_dict(table, source=source)
    if isinstance(params, QuarterCarParams):
        return lambda table, source: quarter_car_from_dict(table, source=source)
    raise InputError(f"no TOML loader for {type(params).__name__}; allowed: VehicleParams, QuarterCarParams "
                     "(or give rebuild=)")


def with_values(params, assignments, *, rebuild=None, what: str | None = None):
    """``params`` with ``--set``-style values applied, checked as they would be in its TOML file.

    Parameters
    ----------
    params : dataclass instance
        A :class:`~truckride.params.VehicleParams`, :class:`~truckride.params.QuarterCarParams` or,
        with ``rebuild``, any set :class:`ParamSpace` takes.
    assignments : iterable of str or of (path, value), or dict
        ``"seat.suspension_k=6000"`` (:func:`parse_assignment`), ``("seat.suspension_k", 6000.0)``
        or ``{"seat.suspension_k": 6000.0}``; applied together, each path at most once.
    rebuild : callable or None
        ``rebuild(table, source) -> params``; ``None``: the loader of ``params``' type.
    what : str or None
        The set, for messages; ``None``: ``"parameter set '<params.name>'"``.

    Returns
    -------
    The rebuilt set (``params`` itself when there is nothing to apply).

    Raises
    ------
    InputError
        One line: not PATH=VALUE, a path given twice, an unknown path (with the nearest ones), a
        value the loader refuses.

    Examples
    --------
    >>> from truckride.params import load_params
    >>> with_values(load_params("realistic"), ["seat.suspension_k=7500"]).seat.suspension_k
    7500.0
    """
    items = list(assignments.items()) if isinstance(assignments, dict) else [
        parse_assignment(a) if isinstance(a, str) else tuple(a) for a in assignments]
    if not items:
        return params
    values: dict = {}
    for path, value in items:
        if path in values:
            raise InputError(f"--set {path} is given twice ({values[path]!r} and {value!r}); allowed: each path once")
        values[path] = value
    what = what or f"parameter set {getattr(params, 'name', type(params).__name__)!r}"
    ps = ParamSpace(params, rebuild or _rebuilder(params), what)
    label = "--set " + " ".join(f"{k}={_show(v)}" for k, v in values.items())
    return ps.apply(values, label=label)


def _show(v) -> str:
    from truckride.params.io import toml_value

    return v if isinstance(v, str) else toml_value(v)
