"""What a campaign can run: the MuJoCo truck, the spectral quarter car and the thesis ch. 5 rig.

Each model names its **settings** (the values every run has: road, speed, seed ...; each can be
fixed in ``[experiment]`` or varied in ``[factors]``), the parameter set its dotted paths go into
(:mod:`truckride.params.paths`), and one function that turns a resolved run spec into the
row's numbers. Speeds are km/h in campaign files and the store (the only km/h), converted once
here with the CLI's factor (:data:`truckride.units.KMH`, so a run is bit-identical to
``truckride drive``).

========================  ==================================================================
``truck`` (default)       :mod:`truckride.experiments.drive`: the MuJoCo truck over an ISO 8608
                          road, ISO 2631-1 seat and body, tires, suspension travel. Parameter
                          paths into :class:`~truckride.params.VehicleParams`; controller
                          parameters ``controller.<key>`` (every law of the run) or
                          ``controller.<law>.<key>`` (only runs with that law).
``quarter_car``           the thesis quarter car (:func:`truckride.modal.build_quarter_car`)
                          judged spectrally on the ISO 8608 road (:func:`truckride.modal.spectral.spectral_comfort`,
                          no time simulation, ~ms a run): ``body_a_w`` (Wk), r.m.s. of body
                          acceleration, suspension deflection and dynamic tire force, tire load
                          coefficient. Paths into :class:`~truckride.params.QuarterCarParams`.
``rig``                   the thesis ch. 5 rig model (:func:`truckride.rig.simulate_rig`) under
                          the §5.8 harmonic input, ``max_acc`` as :func:`truckride.rig.rsm.rsm_response`
                          (the response of ``rig-rsm``). Paths into :class:`~truckride.rig.RigParams`.
========================  ==================================================================
"""

from __future__ import annotations

import functools
import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path

from truckride.errors import InputError

__all__ = ["Setting", "Model", "MODELS", "get_model", "param_space", "load_base_params"]

GRAVITY = 9.81


@dataclass(frozen=True)
class Setting:
    """One setting every run of a model has.

    Attributes
    ----------
    name : str
    type : type
        ``float``, ``int``, ``str`` or ``bool``.
    default : object
    unit : str
        Unit in the campaign file and the store.
    doc : str
    check : callable or None
        ``check(value) -> value`` normalises and validates one value (InputError).
    numeric : bool
        Treated as a numeric factor in reports (main effects, regression).
    """

    name: str
    type: type
    default: object
    unit: str = ""
    doc: str = ""
    check: object = None
    numeric: bool = True


@dataclass(frozen=True)
class Model:
    """A model campaigns can run (see the module table)."""

    name: str
    settings: dict
    builtin_sets: dict
    loader: object  # loader(path) -> params
    rebuild: object  # rebuild(table, source) -> params
    evaluate: object  # evaluate(spec, params, signals: bool) -> (metrics, Signals or None)
    responses: tuple
    controller_params: bool = False
    metric_units: dict = field(default_factory=dict)
    columns: object = None  # columns(params) -> list of the numeric columns a run gives
    #: check(spec, params) -> None: what the model's own command refuses before it runs (InputError)
    check: object = None

    @property
    def default_response(self) -> str:
        return self.responses[0]


def _positive(name, unit):
    def check(v):
        from truckride._validate import positive

        return positive(name, v, unit)
    return check


def _non_negative(name, unit):
    def check(v):
        from truckride._validate import non_negative

        return non_negative(name, v, unit)
    return check


def _speed(v):
    if not (math.isfinite(v) and 0 < v < 400):
        raise InputError(f"speed must be > 0 and < 400 km/h, got {v:g}")
    return v


#: the largest road seed: ``truckride drive --seed`` takes 0 to 2**32 - 1 (NumPy's SeedSequence words)
MAX_SEED = 2**32 - 1


def _seed(v):
    if not 0 <= v <= MAX_SEED:
        raise InputError(f"seed must be an integer from 0 to {MAX_SEED} (2^32 - 1, as drive --seed), got {v}")
    return v


def _road_class_or_file(v):
    from truckride.experiments.drive import is_road_file
    from truckride.terrain import normalize_class

    if is_road_file(v):
        p = Path(v).expanduser()
        if not p.is_file():
            raise InputError(f"road file {v!r} does not exist")
        return str(p.resolve())
    return normalize_class(v)


def _road_class(v):
    from truckride.terrain import normalize_class

    return normalize_class(v)


def _controller(v):
    from truckride.control import controller_names

    names = ["none", *controller_names()]
    if isinstance(v, str) and v.startswith("policy:"):
        # a learned policy (truckride learn): checked now, before any run; the file's content is part of
        # the run spec through its path (edit the file under another name to get new runs)
        from pathlib import Path

        from truckride.control.linear_policy import LinearPolicy

        if not v[len("policy:"):].strip():  # Path("") is the current folder: say what is missing instead
            raise InputError(f"controller {v!r} names no file; allowed: policy:FILE (a policy JSON of truckride learn)")
        path = Path(v[len("policy:"):]).expanduser()
        LinearPolicy.load(path)
        return f"policy:{path.resolve()}"
    if v not in names:
        from truckride.params.paths import nearest

        near = nearest(v, names)
        raise InputError(f"unknown controller {v!r}; nearest: {', '.join(near)} (all: {', '.join(names)}, "
                         "or policy:FILE)")
    return v


def _damper(v):
    from truckride.truck.semi_active import DAMPERS

    if v not in DAMPERS:
        raise InputError(f"unknown damper {v!r}; choose one of: {', '.join(DAMPERS)}")
    return v


def _tire(v):
    from truckride.truck.setup import TIRE_MODELS

    if v not in TIRE_MODELS:
        raise InputError(f"unknown tire model {v!r}; choose one of: {', '.join(TIRE_MODELS)}")
    return v


def _segments(v):
    from truckride.truck.drive import MAX_SEGMENTS  # drive's limit

    if not 1 <= v <= MAX_SEGMENTS:
        raise InputError(f"segments must be an integer from 1 to {MAX_SEGMENTS}, got {v}")
    return v


def _params_setting(default, what):
    return Setting("params", str, default, "", f"{what}: a built-in name or a TOML file", None, numeric=False)


# --------------------------------------------------------------------------------------------- truck
def truck_prepare(spec: dict, params, *, timestep: float | None = None):
    """The :class:`~truckride.experiments.drive.PreparedDrive` of a truck run spec (``timestep``:
    a smaller step for the half-step fallback; default the spec's)."""
    from truckride.experiments.drive import prepare_drive
    from truckride.units import KMH

    ctrl = spec["controller"]
    return prepare_drive(params, spec["road"], speed=spec["speed"] * KMH, duration=spec["duration"],
                         seed=spec["seed"] if spec["seed"] is not None else 0, segments=spec["segments"],
                         timestep=spec.get("timestep") if timestep is None else timestep,
                         controller=None if ctrl == "none" else ctrl, damper=spec["damper"] or "ideal",
                         controller_params=spec.get("controller_params") or {}, tire=spec.get("tire"),
                         tire_fx=spec.get("tire_fx"))


def _truck_check(spec: dict, params) -> None:
    """What ``truckride drive`` refuses before it runs, for one truck run spec (InputError, one line):
    the duration (at most drive's :data:`~truckride.truck.drive.MAX_DURATION`, and the record it holds
    in memory), the run-in (an evaluated span of at least
    :data:`~truckride.truck.drive.MIN_EVALUATED`), an explicit time step (its range, a divisor of the
    control period, linearly stable: :func:`truckride.truck.timestep.check_timestep`, as the build
    calls it) and the tandem cams of a ``cam`` tire (none larger than its tire)."""
    from truckride._memory import check_size
    from truckride.truck import drive as drive_cli

    d, run_in = spec["duration"], spec["run_in"]
    if not 0 < d <= drive_cli.MAX_DURATION:
        raise InputError(f"duration = {d:g} s is not allowed; allowed: > 0 and <= {drive_cli.MAX_DURATION:g} s")
    if not 0 <= run_in <= d - drive_cli.MIN_EVALUATED + 1e-9:
        raise InputError(f"run_in = {run_in:g} s is not allowed with duration = {d:g} s; allowed: 0 to duration - "
                         f"{drive_cli.MIN_EVALUATED:g} s (the evaluated span is at least {drive_cli.MIN_EVALUATED:g} s)")
    # a campaign run holds its whole record (it is never streamed), as drive does up to its STREAM_ABOVE
    check_size(f"duration = {d:g} s (recorded at 1 kHz)", d * 1000 * drive_cli.BYTES_PER_STEP)
    from truckride.truck.options import BuildOptions

    opts = BuildOptions(n_segments=spec["segments"], timestep=spec.get("timestep"))
    if spec.get("timestep") is not None:
        from truckride.truck.timestep import check_timestep

        check_timestep(params, opts, 1e-3, spec["timestep"])  # the control period of every drive: 1 ms
    envelope = spec.get("tire") or params.tire_envelope
    if envelope == "cam":
        from truckride.params.statics import static_axle_loads, tire_free_radius
        from truckride.truck.subsystems.driver import driver_model

        # the loads the build uses (driver included), so the cam is the one the run would roll on
        loads = static_axle_loads(params, driver_model(params).total_mass)
        for a, w in zip(params.axles, loads, strict=True):
            a.tire.tandem_cam(tire_free_radius(a, w))


def truck_metrics(spec: dict, params, prepared, sig, plugin=None, fallback: str | None = None) -> dict:
    """The row's numbers of a finished truck run (``plugin``: what gives ``clipped_share``)."""
    from truckride.experiments.drive import drive_metrics
    from truckride.range_checks import truck_range_warnings

    m = drive_metrics(sig, spec["run_in"], prepared.sim.corners, params=params, plugin=plugin)
    if "engine" in sig.meta:
        m["engine"] = str(sig.meta["engine"])
    m["warnings"] = truck_range_warnings(sig.after(spec["run_in"]), params)  # the row carries them (issue 11)
    if fallback:
        m["warnings"] = [*m["warnings"], fallback]
    return m


def truck_run_serial(spec: dict, params):
    """Run one truck spec on its own, as ``truckride drive`` does: a model-chosen step that goes
    unstable is rerun at half the step (:func:`truckride.truck.drive.run_halving`).

    Returns
    -------
    prepared, signals, fallback : PreparedDrive, Signals, str or None
    """
    from truckride.truck.drive import run_halving

    return run_halving(lambda h: truck_prepare(spec, params, timestep=h),
                       lambda p: p.sim.run(meta=p.meta, plugin=p.plugin),
                       explicit=spec.get("timestep") is not None)


def _truck_evaluate(spec: dict, params, want_signals: bool):
    p, sig, fallback = truck_run_serial(spec, params)
    m = truck_metrics(spec, params, p, sig, plugin=p.plugin, fallback=fallback)
    return m, (sig if want_signals else None)


def _quarter_car_evaluate(spec: dict, params, want_signals: bool):
    from truckride.modal import build_quarter_car
    from truckride.modal.spectral import spectral_comfort
    from truckride.units import KMH

    model = build_quarter_car(params)
    r = spectral_comfort(model, spec["speed"] * KMH, road_class=spec["road"],
                         outputs=["body_acc", "susp_defl", "tire_force"])
    from truckride.range_checks import modal_spectral_warnings

    static = (params.sprung_mass + params.unsprung_mass) * GRAVITY
    m = {"body_a_w": r.a_w["body_acc"], "body_rms": r.rms["body_acc"], "susp_defl_rms": r.rms["susp_defl"],
         "tire_force_rms": r.rms["tire_force"], "tire_dlc": r.rms["tire_force"] / static}
    # the row carries the range warnings as a truck row does: Gaussian probabilities of the spectral response
    return {**{k: float(v) for k, v in m.items()}, "warnings": modal_spectral_warnings(r, model)}, None


def _rig_check(spec: dict, params) -> None:
    """The rig's limits before any run (InputError, one line): the step rate of ``truckride rig-psd``
    (--fs 1000 to 100 000 Hz), at least two input periods (half of them are analysed), at most an hour
    simulated, and the record's memory."""
    from truckride._memory import check_size
    from truckride.rig.model import BYTES_PER_STEP

    fs, f, cycles = spec["fs"], spec["frequency"], spec["cycles"]
    if not 1000.0 <= fs <= 100_000.0:
        raise InputError(f"fs = {fs:g} Hz is not allowed; allowed: 1000 to 100000 Hz (as rig-psd --fs)")
    if not 0 < f <= 50.0:
        raise InputError(f"frequency = {f:g} Hz is not allowed; allowed: > 0 and <= 50 Hz (as rig-psd --freq)")
    if not 2.0 <= cycles <= 3600.0 * f:
        raise InputError(f"cycles = {cycles:g} is not allowed at frequency = {f:g} Hz; allowed: 2 to {3600.0 * f:g} "
                         "(the last half is analysed; at most 3600 s simulated)")
    check_size(f"cycles = {cycles:g} at frequency = {f:g} Hz and fs = {fs:g} Hz",
               cycles / f * fs * BYTES_PER_STEP)


def _rig_evaluate(spec: dict, params, want_signals: bool):
    import numpy as np

    from truckride.rig import simulate_rig
    from truckride.rig.rsm import rsm_response

    f, cycles = spec["frequency"], spec["cycles"]
    sig = simulate_rig(params, f, spec["current"], duration=cycles / f, fs=spec["fs"], friction=spec["friction"])
    ev = sig.after((cycles / 2) / f)
    m = {"max_acc": rsm_response(sig, run_in_cycles=cycles / 2), "body_rms": float(np.sqrt(np.mean(ev["body_acc"] ** 2))),
         "travel_peak": float(np.max(np.abs(ev["susp_ext"] - np.mean(ev["susp_ext"])))),
         "contact_loss": float(np.mean(ev["contact"] < 0.5))}
    from truckride.range_checks import rig_range_warnings

    # tire off the cam in the analysed half (the rig's parameters give no damper stroke to check)
    return ({**{k: float(v) for k, v in m.items()}, "warnings": rig_range_warnings(ev)},
            (sig if want_signals else None))


def _truck_columns(params) -> list[str]:
    from truckride.truck.builder import corner_names

    cols = [f"seat_{a}_{m}" for m in ("a_w", "vdv", "mtvv", "crest") for a in "xyz"] + ["seat_a_v"]
    segs = ["driver_pelvis", "driver_torso", "driver_head"] + (["cab_floor"] if params.cab is not None else [])
    segs += [f"frame_{a.name}" for a in params.axles] + ["frame_mid"]
    cols += [f"{s}_z_a_w" for s in segs]
    for c in corner_names(params):
        cols += [f"tire_{c}_dlc", f"tire_{c}_liftoff", f"susp_{c}_travel_peak"]
    return cols + ["tire_dlc_max", "tire_liftoff_max", "travel_peak", "clipped_share", "timestep_used", "wall_s"]


def _vehicle_sets():
    from truckride.params import BUILTIN_SETS

    return dict(BUILTIN_SETS)


def _qc_sets():
    from truckride.params import BUILTIN_QUARTER_CAR_SETS

    return dict(BUILTIN_QUARTER_CAR_SETS)


def _rig_sets():
    from truckride.rig.params import BUILTIN_RIG_SETS

    return dict(BUILTIN_RIG_SETS)


def _load_vehicle(path):
    from truckride.params import load_params

    return load_params(path)


def _rebuild_vehicle(table, source):
    from truckride.params import params_from_dict

    return params_from_dict(table, source=source)


def _load_qc(path):
    from truckride.params import load_quarter_car

    return load_quarter_car(path)


def _rebuild_qc(table, source):
    from truckride.params import quarter_car_from_dict

    return quarter_car_from_dict(table, source=source)


def _load_rig(path):
    from truckride.rig import load_rig

    return load_rig(path)


def _rebuild_rig(table, source):
    from truckride.rig import rig_from_dict

    return rig_from_dict(table, source=source)


def _settings(*items):
    return {s.name: s for s in items}


_TRUCK = _settings(
    _params_setting("realistic", "vehicle parameter set"),
    Setting("duration", float, 20.0, "s", "simulated time per run", _positive("duration", "s")),
    Setting("run_in", float, 2.0, "s", "seconds skipped before evaluating", _non_negative("run_in", "s")),
    Setting("road", str, "C", "", "ISO 8608 class A-H or a road file (.csv, .crg)", _road_class_or_file, numeric=False),
    Setting("speed", float, 60.0, "km/h", "forward speed", _speed),
    Setting("seed", int, 1, "", "road seed", _seed, numeric=False),
    Setting("controller", str, "none", "", "semi-active law at every corner, or none (built-in passive dampers)",
            _controller, numeric=False),
    Setting("damper", str, "ideal", "", "damper model with a controller", _damper, numeric=False),
    Setting("segments", int, 10, "", "frame segments", _segments),
    Setting("tire", str, None, "", "road the tires follow: point (under the hub), patch (0.25 m mean), cam "
            "(the tandem elliptical cam's effective road), radial (the radial-spring tire's); unset: the parameter "
            "set's (realistic: cam)", _tire, numeric=False),
    Setting("tire_fx", bool, None, "", "longitudinal tire forces from the followed road's slope (drive --tire-fx); "
            "unset: on with an enveloping tire", None, numeric=False),
    Setting("timestep", float, None, "s", "physics step; unset: chosen per run from the linearised truck",
            _positive("timestep", "s")),
)
_QUARTER_CAR = _settings(
    _params_setting("thesis", "quarter-car parameter set"),
    Setting("road", str, "C", "", "ISO 8608 class A-H", _road_class, numeric=False),
    Setting("speed", float, 60.0, "km/h", "forward speed", _speed),
)
_RIG = _settings(
    _params_setting("rsm_truck", "rig parameter set"),
    Setting("frequency", float, 1.0, "Hz", "input frequency (thesis sec. 5.8: 1 Hz)", _positive("frequency", "Hz")),
    Setting("current", float, 0.21, "A", "MR damper current", _non_negative("current", "A")),
    Setting("cycles", float, 6.0, "", "input periods simulated; the last half are analysed", _positive("cycles", "")),
    Setting("fs", float, 2000.0, "Hz", "step rate", _positive("fs", "Hz")),
    Setting("friction", bool, True, "", "leaf inter-leaf friction", None, numeric=False),
)

_SEAT_UNITS = {"_a_w": "m/s^2", "_a_v": "m/s^2", "_vdv": "m/s^1.75", "_mtvv": "m/s^2", "_crest": "1",
               "_dlc": "1", "_liftoff": "1", "travel_peak": "m", "_share": "1", "_rms": "", "max_acc": "m/s^2",
               "contact_loss": "1", "wall_s": "s"}

MODELS = {
    "truck": Model("truck", _TRUCK, {}, _load_vehicle, _rebuild_vehicle, _truck_evaluate,
                   ("seat_a_v", "seat_z_a_w", "seat_x_a_w", "seat_z_vdv", "travel_peak", "tire_dlc_max"),
                   controller_params=True, metric_units=_SEAT_UNITS, columns=_truck_columns, check=_truck_check),
    "quarter_car": Model("quarter_car", _QUARTER_CAR, {}, _load_qc, _rebuild_qc, _quarter_car_evaluate,
                         ("body_a_w", "body_rms", "susp_defl_rms", "tire_dlc"), metric_units=_SEAT_UNITS,
                         columns=lambda p: ["body_a_w", "body_rms", "susp_defl_rms", "tire_force_rms", "tire_dlc",
                                            "wall_s"]),
    "rig": Model("rig", _RIG, {}, _load_rig, _rebuild_rig, _rig_evaluate,
                 ("max_acc", "body_rms", "travel_peak"), metric_units=_SEAT_UNITS,
                 columns=lambda p: ["max_acc", "body_rms", "travel_peak", "contact_loss", "wall_s"], check=_rig_check),
}
_SETS = {"truck": _vehicle_sets, "quarter_car": _qc_sets, "rig": _rig_sets}


def get_model(name: str) -> Model:
    """A model of :data:`MODELS` by name (InputError listing them)."""
    if name not in MODELS:
        raise InputError(f"unknown model {name!r}; allowed: {', '.join(MODELS)}")
    return MODELS[name]


def builtin_sets(model: str) -> dict:
    """Built-in parameter sets of a model: name → TOML path."""
    return _SETS[model]()


def resolve_params(model: str, value: str, base_dir: Path | None = None) -> tuple[str, str]:
    """(``params`` as the spec keeps it, sha256 of the set's TOML text).

    A built-in name stays a name; a file becomes its absolute path (relative paths are taken from
    ``base_dir``, the campaign file's folder). The hash puts the set's content into the run id: a
    file's own bytes, and for a vehicle or quarter-car file with ``base =`` those of its bases too
    (:func:`_params_sha256`), so editing a base file changes the runs of the files built on it.
    """
    sets = builtin_sets(model)
    if value in sets:
        path = Path(sets[value])
        name = value
    else:
        path = Path(value).expanduser()
        if path.suffix.lower() != ".toml":
            raise InputError(f"unknown parameter set {value!r} for model {model!r}; allowed: {', '.join(sets)} or a .toml file")
        if not path.is_absolute() and base_dir is not None:
            path = base_dir / path
        if not path.is_file():
            raise InputError(f"parameter file {str(path)!r} does not exist")
        path = path.resolve()
        name = str(path)
    return name, _params_sha256(model, path)


def _params_sha256(model: str, path: Path) -> str:
    """sha256 of a parameter file: its bytes; a vehicle or quarter-car file with ``base =``, the
    digest of it and its chain of bases (:func:`truckride.params.io.set_sha256`; the same as the
    bytes' for a file without base, so existing run ids stay)."""
    if model in ("truck", "quarter_car"):
        from truckride.params.io import set_sha256

        return set_sha256(path, builtin_sets(model))
    return hashlib.sha256(path.read_bytes()).hexdigest()


@functools.lru_cache(maxsize=32)
def load_base_params(model: str, params: str, sha256: str | None = None):
    """The base parameter set of a spec (cached per process); a file whose content no longer
    matches ``sha256`` is an InputError (the campaign was resolved on another version of it)."""
    m = get_model(model)
    sets = builtin_sets(model)
    path = Path(sets[params]) if params in sets else Path(params)
    if sha256 is not None and path.is_file():
        now = _params_sha256(model, path)
        if now != sha256:
            raise InputError(f"parameter file {str(path)!r} changed since the campaign was resolved "
                             f"(sha256 {now[:12]} != {sha256[:12]})")
    return m.loader(str(path) if params not in sets else params)


@functools.lru_cache(maxsize=32)
def param_space(model: str, params: str, sha256: str | None = None):
    """:class:`~truckride.params.paths.ParamSpace` of a base set (cached per process)."""
    from truckride.params.paths import ParamSpace

    m = get_model(model)
    base = load_base_params(model, params, sha256)
    label = params if params in builtin_sets(model) else Path(params).name
    return ParamSpace(base, m.rebuild, f"{m.name} parameter set {label!r}")
