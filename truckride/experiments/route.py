"""Routes and the working day: drive a sequence of road segments and give the driver's daily
whole-body vibration exposure (ISO 2631-1:1997, Directive 2002/44/EC).

A *route* is a working day's driving as a list of segments, each a road (an ISO 8608 class or
a road file), a speed and how long one pass takes (a duration, or a length at that speed),
driven ``repeat`` times a day (or for ``daily_hours``). :func:`drive_route` simulates each
segment with the MuJoCo truck, evaluates the seat in x, y, z by ISO 2631-1 (Wd, Wd, Wk) after a
run-in, and hands the per-segment a_w and VDV to :func:`truckride.comfort.exposure.daily_exposure`:
A(8) per axis with k = 1.4, 1.4, 1.0, the daily VDV, the dominant axis, the Directive's action
and limit values and the hours of the route's mix to reach each.

One simulation per segment, not one continuous drive
----------------------------------------------------
ISO 2631-1 and the Directive build the daily exposure from *partial exposures*: periods of
roughly stationary vibration, each characterised by its own a_w (and VDV) and its daily
duration (ISO 2631-1 Annex B; Directive Annex B.1; SI 2005/1093 Sched. 2). A segment on one road
class at one speed is exactly such a period, so each is its own simulation, started from static
equilibrium at its speed. A continuous drive would add only the transients where road or speed
change: the truck's slowest ride modes (body bounce and pitch, 1–3 Hz, damping ratio 0.2–0.3)
settle in a few seconds, against segments that last minutes to hours a day. The run-in that
each simulation skips (``run_in``, 2 s by default) removes the start-up transient for the same
reason. Separate simulations also let a segment's simulated time be short: a stationary
segment's a_w does not depend on how long it is measured, so at most ``sample`` seconds (20 s
by default) are simulated and evaluated, and its VDV is scaled from the simulated to the daily
duration by VDV ∝ T^¼ (ISO 2631-1 Annex B.3.2). Segments with shocks (potholes, events) are
not stationary; for them simulate the whole pass (``sample`` ≥ the pass) and count passes with
``repeat``, so the VDV scales by the number of passes.

The route file (TOML)
---------------------
::

    [route]
    name = "regional distribution"
    params = "realistic"     # built-in parameter set or a TOML file (relative to this file)
    seed = 1                 # road seed of segment i (from 0) is seed + i unless it sets its own
    run_in = 2.0             # s simulated before each segment's evaluation
    sample = 20.0            # s evaluated at most per segment
    working_day = 8.0        # h of driving a day: the segments' mix stretched to fill it

    [[segment]]
    name = "motorway"
    road = "A"               # ISO 8608 class A-H (H1-H8) or a .csv/.crg road file
    speed = 85               # km/h
    duration = 3600          # s per pass; or length = ... m
    repeat = 2               # passes a day; or daily_hours = ... h

Units: speed in km/h (as on the command line), hours for the day's durations (as the Directive
writes A(8)), SI otherwise. Every key is checked: an unknown key, a missing one or a value out of
range is an :class:`~truckride.errors.InputError` of one line naming the file, the segment, the
value and what is allowed. Without ``working_day`` the day is the sum of the segments' daily
times; ``working_day`` and a segment's ``daily_hours`` exclude each other.

References
----------
.. [1] ISO 2631-1:1997, 6.3.2 (VDV), 7.2.3 (k), Annex B (health guidance).
.. [2] Directive 2002/44/EC, Art. 3(2) and Annex B.1 (see :mod:`truckride.comfort.exposure`).
"""

from __future__ import annotations

import difflib
import math
import time
import tomllib
from dataclasses import dataclass, replace
from pathlib import Path

from truckride.errors import InputError, UnstableSimulationError
from truckride.truck.drive import ROAD_CELL_Y, ROAD_DX, ROAD_MARGIN  # drive's road
from truckride.units import KMH

__all__ = [
    "ROUTE_KEYS",
    "SEGMENT_KEYS",
    "Segment",
    "Route",
    "SegmentResult",
    "RouteResult",
    "load_route",
    "route_from_dict",
    "drive_segment",
    "drive_route",
]

#: Keys of the ``[route]`` table and their meaning (unit).
ROUTE_KEYS = {
    "name": "label",
    "params": "built-in parameter set or TOML file",
    "seed": "road seed, integer >= 0",
    "run_in": "s simulated before each evaluation",
    "sample": "s evaluated at most per segment",
    "working_day": "h of driving a day",
}
#: Keys of each ``[[segment]]`` table and their meaning (unit).
SEGMENT_KEYS = {
    "name": "label",
    "road": "ISO 8608 class A-H (H1-H8) or a .csv/.crg road file",
    "speed": "km/h",
    "duration": "s per pass",
    "length": "m per pass",
    "repeat": "passes a day",
    "daily_hours": "h a day",
    "seed": "road seed, integer >= 0",
    "sample": "s evaluated at most",
}
_TABLES = ("route", "segment")
MAX_SEED = 2**32 - 1  #: the largest road seed, as ``truckride drive --seed`` (NumPy's SeedSequence words)
SEAT_AXES = ("x", "y", "z")


@dataclass(frozen=True)
class Segment:
    """One stationary part of the working day.

    Attributes
    ----------
    name : str
    road : str or Path
        ISO 8608 class letter ``"A".."H"``, or the path of a road file (``.csv``, ``.crg``).
    speed : float
        [m/s].
    pass_s : float
        Duration of one pass [s].
    daily_s : float
        Time on this segment in a day [s].
    seed : int
        Road seed (class roads only).
    sample_s : float
        Longest evaluated time of its simulation [s].
    """

    name: str
    road: str | Path
    speed: float
    pass_s: float
    daily_s: float
    seed: int
    sample_s: float

    @property
    def road_is_file(self) -> bool:
        return isinstance(self.road, Path)

    @property
    def evaluated_s(self) -> float:
        """Evaluated time of its simulation [s]: the pass, at most ``sample_s``."""
        return min(self.pass_s, self.sample_s)

    @property
    def road_label(self) -> str:
        return str(self.road) if self.road_is_file else f"class {self.road}"


@dataclass(frozen=True)
class Route:
    """A working day's route (see the module notes for the file form).

    Attributes
    ----------
    name : str
    params : str
        Parameter set: built-in name or TOML path.
    seed : int
    run_in : float
        Simulated time before each segment's evaluation [s].
    segments : tuple of Segment
    working_day : float or None
        Hours of driving a day the mix was stretched to [h] (None: the segments' own times).
    source : str
        The route file, or ``"<dict>"``.
    """

    name: str
    params: str
    seed: int
    run_in: float
    segments: tuple[Segment, ...]
    working_day: float | None = None
    source: str = "<dict>"

    @property
    def daily_hours(self) -> float:
        """Total exposure of the day [h]."""
        return sum(s.daily_s for s in self.segments) / 3600.0

    def to_dict(self) -> dict:
        return {"name": self.name, "source": self.source, "params": self.params, "seed": self.seed,
                "run_in_s": self.run_in, "working_day_h": self.working_day, "daily_hours": self.daily_hours}


# ---------------------------------------------------------------- parsing


class _Where:
    """Prefix of every parse error: the file and, inside a segment, its number and name."""

    def __init__(self, source: str):
        self.source = source
        self.part = ""

    def error(self, msg: str) -> InputError:
        return InputError(f"route {self.source}: {self.part}{msg}")


def _check_keys(where: _Where, table: dict, allowed: dict, what: str) -> None:
    for key in table:
        if key not in allowed:
            near = difflib.get_close_matches(key, list(allowed), n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise where.error(f"unknown key {key!r} in {what}{hint}; allowed: {', '.join(allowed)}")


def _number(where: _Where, key: str, value, *, lo: float, hi: float = math.inf, open_lo: bool = True,
            unit: str = "") -> float:
    # TOML booleans are ints in Python; a boolean is never a duration or a speed.
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise where.error(f"{key} = {value!r} must be a number{' in ' + unit if unit else ''}")
    v = float(value)
    ok = math.isfinite(v) and (v > lo if open_lo else v >= lo) and v <= hi
    if not ok:
        lo_txt = f"> {lo:g}" if open_lo else f">= {lo:g}"
        rng = lo_txt if math.isinf(hi) else f"{lo_txt} and <= {hi:g}"
        raise where.error(f"{key} = {value!r} is not allowed; allowed: {rng}{' ' + unit if unit else ''}")
    return v


def _integer(where: _Where, key: str, value, lo: int, hi: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < lo or (hi is not None and value > hi):
        rng = f">= {lo}" if hi is None else f"from {lo} to {hi}"
        raise where.error(f"{key} = {value!r} is not allowed; allowed: an integer {rng}")
    return int(value)


def _check_simulation(where: _Where, seg: Segment, run_in: float) -> None:
    """What ``truckride drive`` refuses of one segment's simulation, before any segment runs: an
    evaluated span shorter than drive's :data:`~truckride.truck.drive.MIN_EVALUATED`, a simulated
    time (run-in + evaluated) above its :data:`~truckride.truck.drive.MAX_DURATION`, or a record
    larger than the memory allowed."""
    from truckride._memory import check_size
    from truckride.truck import drive as drive_cli

    ev, sim = seg.evaluated_s, run_in + seg.evaluated_s
    if ev < drive_cli.MIN_EVALUATED:
        raise where.error(f"the evaluated span min(pass {seg.pass_s:g} s, sample {seg.sample_s:g} s) = {ev:g} s "
                          f"is too short; allowed: at least {drive_cli.MIN_EVALUATED:g} s (ISO 2631-1 needs a record)")
    if sim > drive_cli.MAX_DURATION:
        raise where.error(f"run_in {run_in:g} s + evaluated {ev:g} s = {sim:g} s simulated; allowed: at most "
                          f"{drive_cli.MAX_DURATION:g} s (lower run_in or sample)")
    check_size(f"{where.part}run_in {run_in:g} s + evaluated {ev:g} s (recorded at 1 kHz)",
               sim * 1000 * drive_cli.BYTES_PER_STEP)


def _string(where: _Where, key: str, value) -> str:
    if not isinstance(value, str) or not value.strip():
        raise where.error(f"{key} = {value!r} must be a non-empty string")
    return value


def _road(where: _Where, value, base: Path):
    from truckride.terrain.iso8608 import normalize_class

    text = _string(where, "road", value)
    try:
        return normalize_class(text)
    except InputError:
        pass
    if Path(text).suffix.lower() in (".csv", ".crg"):
        p = Path(text) if Path(text).is_absolute() else base / text
        if not p.is_file():
            raise where.error(f"road file {str(p)!r} does not exist")
        return p
    raise where.error(f"road = {text!r} is not allowed; allowed: an ISO 8608 class A-H (or H1-H8) "
                      "or a road file ending in .csv or .crg")


def route_from_dict(data: dict, *, base: Path | str = ".", source: str = "<dict>") -> Route:
    """A :class:`Route` from the parsed TOML (``{"route": {...}, "segment": [{...}, ...]}``).

    Parameters
    ----------
    data : dict
        The route file's tables (module notes).
    base : path
        Folder that relative road files and parameter files are relative to.
    source : str
        Name used in error messages.

    Raises
    ------
    InputError
        Unknown table or key (with the allowed ones), a missing or out-of-range value, an
        unknown road class, a missing road file, both or neither of ``duration``/``length`` or
        ``repeat``/``daily_hours``, ``working_day`` with ``daily_hours``, more than 24 h a day.
    """
    base = Path(base)
    where = _Where(source)
    if not isinstance(data, dict):
        raise where.error("must be a TOML document with a [route] table and [[segment]] tables")
    for key in data:
        if key not in _TABLES:
            raise where.error(f"unknown table {key!r}; allowed: [route] and [[segment]]")
    head = data.get("route", {})
    if not isinstance(head, dict):
        raise where.error("route must be a table: [route]")
    _check_keys(where, head, ROUTE_KEYS, "[route]")
    name = _string(where, "name", head.get("name", Path(source).stem if source != "<dict>" else "route"))
    params = _string(where, "params", head.get("params", "realistic"))
    if params.lower().endswith(".toml") and not Path(params).is_absolute():
        params = str(base / params)  # a parameter file beside the route file
    seed = _integer(where, "seed", head.get("seed", 1), 0, MAX_SEED)
    run_in = _number(where, "run_in", head.get("run_in", 2.0), lo=0.0, open_lo=False, unit="s")
    sample = _number(where, "sample", head.get("sample", 20.0), lo=0.0, unit="s")
    working_day = head.get("working_day")
    if working_day is not None:
        working_day = _number(where, "working_day", working_day, lo=0.0, hi=24.0, unit="h")
    rows = data.get("segment")
    if rows is None or (isinstance(rows, list) and not rows):
        raise where.error("has no segments; add at least one [[segment]] table")
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise where.error("segment must be an array of tables: [[segment]]")
    segments = []
    for i, row in enumerate(rows):
        label = row.get("name", f"segment {i + 1}")
        where.part = f"segment {i + 1} ({label!r}): " if "name" in row else f"segment {i + 1}: "
        _check_keys(where, row, SEGMENT_KEYS, "[[segment]]")
        for key in ("road", "speed"):
            if key not in row:
                raise where.error(f"missing key {key!r} ({SEGMENT_KEYS[key]})")
        seg_name = _string(where, "name", label)
        road = _road(where, row["road"], base)
        speed = _number(where, "speed", row["speed"], lo=0.0, hi=400.0, unit="km/h") * KMH
        if ("duration" in row) == ("length" in row):
            raise where.error("give one of duration (s per pass) or length (m per pass)")
        if "duration" in row:
            pass_s = _number(where, "duration", row["duration"], lo=0.0, unit="s")
        else:
            pass_s = _number(where, "length", row["length"], lo=0.0, unit="m") / speed
        if "repeat" in row and "daily_hours" in row:
            raise where.error("give one of repeat (passes a day) or daily_hours (h a day), not both")
        if "daily_hours" in row:
            if working_day is not None:
                raise where.error("daily_hours and [route] working_day exclude each other; give one")
            daily_s = _number(where, "daily_hours", row["daily_hours"], lo=0.0, hi=24.0, unit="h") * 3600.0
        else:
            daily_s = _integer(where, "repeat", row.get("repeat", 1), 1) * pass_s
        seg_seed = _integer(where, "seed", row.get("seed", seed + i), 0, MAX_SEED)
        seg_sample = _number(where, "sample", row.get("sample", sample), lo=0.0, unit="s")
        seg = Segment(seg_name, road, speed, pass_s, daily_s, seg_seed, seg_sample)
        _check_simulation(where, seg, run_in)
        segments.append(seg)
    where.part = ""
    if working_day is not None:
        # keep the mix, stretch the day: every segment's share of the driving stays the same
        scale = working_day * 3600.0 / sum(s.daily_s for s in segments)
        segments = [replace(s, daily_s=s.daily_s * scale) for s in segments]
    total_h = sum(s.daily_s for s in segments) / 3600.0
    if total_h > 24.0 * (1 + 1e-12):
        raise where.error(f"the segments add up to {total_h:.4g} h a day; allowed: at most 24 h "
                          "(lower repeat or daily_hours, or set [route] working_day)")
    return Route(name, params, seed, run_in, tuple(segments), working_day, source)


def load_route(path) -> Route:
    """Read and check a route TOML file (module notes); relative paths are relative to it.

    Raises
    ------
    InputError
        Missing file, invalid TOML, or anything :func:`route_from_dict` refuses.
    """
    from truckride._io import read_text

    p = Path(path)
    text = read_text(p, "route file")  # a folder, a missing file, not UTF-8, too large: named
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise InputError(f"route file {str(p)!r} is not valid TOML: {msg}") from None
    return route_from_dict(data, base=p.parent, source=str(p))


# ---------------------------------------------------------------- driving


@dataclass(frozen=True)
class SegmentResult:
    """The seat's ISO 2631-1 evaluation of one segment's simulation.

    Attributes
    ----------
    segment : Segment
    simulated_s, evaluated_s : float
        Simulated time (run-in included) and evaluated time [s].
    seat : dict of str to truckride.comfort.ComfortReport
        ``"x"``, ``"y"``, ``"z"`` (Wd, Wd, Wk): a_w [m/s²] and VDV over ``evaluated_s``
        [m/s^1.75], without k.
    wall_s : float
        Wall time of the simulation and evaluation [s].
    """

    segment: Segment
    simulated_s: float
    evaluated_s: float
    seat: dict
    wall_s: float

    def to_dict(self) -> dict:
        s = self.segment
        return {
            "name": s.name, "road": s.road_label, "speed_kmh": round(s.speed / KMH, 6), "pass_s": s.pass_s,
            "daily_h": s.daily_s / 3600.0, "seed": s.seed if not s.road_is_file else None,
            "simulated_s": self.simulated_s, "evaluated_s": self.evaluated_s, "wall_s": self.wall_s,
            "seat": {ax: {"weighting": r.weighting, "a_w": r.a_w, "vdv": r.vdv, "crest_factor": r.crest_factor,
                          "mtvv": r.mtvv} for ax, r in self.seat.items()},
        }


@dataclass(frozen=True)
class RouteResult:
    """A driven route: per-segment seat evaluation and the daily exposure.

    Attributes
    ----------
    route : Route
    params_name : str
    segments : tuple of SegmentResult
    exposure : truckride.comfort.exposure.DailyExposure
    """

    route: Route
    params_name: str
    segments: tuple
    exposure: object

    def to_dict(self) -> dict:
        from truckride import __version__

        return {"route": self.route.to_dict() | {"params": self.params_name},
                "segments": [r.to_dict() for r in self.segments], "exposure": self.exposure.to_dict(),
                "truckride_version": __version__}

    def summary(self) -> str:
        r = self.route
        day = (f"the mix stretched to {r.working_day:g} h of driving a day" if r.working_day
               else f"{r.daily_hours:.3g} h of driving a day")
        lines = [f"route {r.name!r} ({self.params_name} truck, {len(r.segments)} segments, {day})",
                 "one MuJoCo simulation per segment (stationary partial exposures, ISO 2631-1 Annex B), "
                 f"seat evaluated after a {r.run_in:g} s run-in",
                 f"  {'segment':16s} {'road':>10s} {'km/h':>6s} {'pass':>9s} {'a day':>7s} {'eval':>6s}"
                 f"   a_w x / y / z [m/s^2]    VDV x / y / z [m/s^1.75]   A_i(8) {self.exposure.a8_axis} (share)"]
        for res, part in zip(self.segments, self.exposure.partial, strict=True):
            s = res.segment
            aw = " / ".join(f"{res.seat[a].a_w:.3f}" for a in SEAT_AXES)
            vd = " / ".join(f"{res.seat[a].vdv:.2f}" for a in SEAT_AXES)
            lines.append(f"  {s.name[:16]:16s} {_short(s):>10s} {s.speed / KMH:6.0f} {s.pass_s:8.0f}s "
                         f"{s.daily_s / 3600:6.2f}h {res.evaluated_s:5.0f}s   {aw:22s}   {vd:24s}   "
                         f"{part['a8'][self.exposure.a8_axis]:.3f} ({100 * part['a8_share']:.0f} %)")
        lines.append(self.exposure.summary())
        return "\n".join(lines)


def _short(s: Segment) -> str:
    return Path(s.road).name[-10:] if s.road_is_file else s.road


def _heightfield(seg: Segment, params, duration: float):
    """The segment's road as a MuJoCo heightfield, built as ``truckride drive`` builds it."""
    from truckride.terrain import generate_road, read_road, to_heightfield
    from truckride.terrain.convert import hfield_length

    length = hfield_length(seg.speed, duration, vehicle_length=params.length, margin=ROAD_MARGIN)
    if seg.road_is_file:
        # a measured road is driven from its start; it must be long enough for the simulated time
        road = read_road(seg.road)
        return road, to_heightfield(road, cell_y=ROAD_CELL_Y, length=length)
    road = generate_road(seg.road, length=length, dx=ROAD_DX, seed=seg.seed)
    return road, to_heightfield(road, cell_y=ROAD_CELL_Y)


def drive_segment(seg: Segment, params, *, run_in: float = 2.0) -> SegmentResult:
    """Simulate one segment (run-in + evaluated time) and evaluate the seat by ISO 2631-1.

    Uses the public simulation API ``TruckSimulation(params, heightfield, speed, duration).run()``;
    the evaluated window is the last ``seg.evaluated_s`` seconds.

    Raises
    ------
    InputError
        A road file too short for the simulated time.
    UnstableSimulationError
        The simulation diverged (the message names the segment).
    """
    from truckride.truck.metrics import evaluate_drive
    from truckride.truck.simulate import TruckSimulation

    t0 = time.perf_counter()
    duration = run_in + seg.evaluated_s
    try:
        _, hf = _heightfield(seg, params, duration)
        sig = TruckSimulation(params, hf, speed=seg.speed, duration=duration).run(
            meta={"road": seg.road_label, "segment": seg.name})
    except InputError as exc:
        raise InputError(f"segment {seg.name!r}: {exc}") from None
    except UnstableSimulationError as exc:
        raise UnstableSimulationError(f"segment {seg.name!r}: {exc}") from None
    # the drive's own judgement (truckride drive, campaigns); the 1/3-octave spectrum is not needed
    # for the exposure, skipping it saves time
    judged = evaluate_drive(sig, run_in, params, segments=False, spectrum=False)
    seat = {ax: judged.axis(ax) for ax in SEAT_AXES}
    # ev holds evaluated_s of samples; its own duration is the one the VDV was measured over
    return SegmentResult(seg, duration, seat["z"].duration_s, seat, time.perf_counter() - t0)


def drive_route(route: Route, *, params=None, progress=None) -> RouteResult:
    """Drive every segment of a route and compute the daily exposure.

    Parameters
    ----------
    route : Route
    params : truckride.params.VehicleParams, optional
        Default: ``load_params(route.params)``.
    progress : callable, optional
        Called as ``progress(i, n, segment_result)`` after each segment.

    Returns
    -------
    RouteResult
    """
    from truckride.comfort.exposure import PartialExposure, daily_exposure
    from truckride.params import load_params

    params = load_params(route.params) if params is None else params
    results = []
    for i, seg in enumerate(route.segments):
        res = drive_segment(seg, params, run_in=route.run_in)
        results.append(res)
        if progress is not None:
            progress(i + 1, len(route.segments), res)
    parts = [PartialExposure(r.segment.name, r.segment.daily_s / 3600.0,
                             {a: r.seat[a].a_w for a in SEAT_AXES}, {a: r.seat[a].vdv for a in SEAT_AXES},
                             r.evaluated_s) for r in results]
    return RouteResult(route, params.name, tuple(results), daily_exposure(parts))
