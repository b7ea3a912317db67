"""Campaign files: ``[experiment]``, ``[factors]``, ``[design]`` (and ``[optimise]``) → resolved run specs.

A campaign (TOML, or the same tables as a Python dict: :func:`campaign_from_dict`)::

    [experiment]
    name = "speed sweep"
    model = "truck"           # truck (default) | quarter_car | rig
    params = "realistic"      # built-in name or a TOML file (relative to this file)
    duration = 20.0           # any setting of the model, fixed for every run
    run_in = 2.0

    [factors]                 # what varies: a list of levels, one value, or a range
    road = ["B", "C"]
    speed = [40, 60, 80]      # km/h
    seed = [1, 2]
    controller = ["passive", "skyhook"]
    "seat.suspension_k" = [5000.0, 7000.0]           # a vehicle parameter by its dotted path
    "controller.skyhook.c_sky" = {min = 1e4, max = 4e4}  # a controller parameter (all laws: controller.c_sky)

    [set]                     # parameters fixed for every run, applied to the set before the factors
    "frame.EI" = 6.0e6

    [design]
    kind = "lhs"              # grid (default) | random | lhs | sobol (scipy.stats.qmc)
    n = 32                    # points of a random/lhs/sobol design
    seed = 0                  # the sampler's seed
    cross = ["road", "seed"]  # factors crossed in full with every sampled point

**Settings** are the values every run of a model has (:mod:`truckride.experiments.models`): for the
truck ``params``, ``duration`` [s], ``run_in`` [s], ``road``, ``speed`` [km/h], ``seed``,
``controller`` (``none`` = the built-in passive dampers, no plugin; ``passive`` = the passive law
through the ECU, as ``drive --controller passive``), ``damper`` and ``segments``.  A setting not
named takes its default; the resolved campaign (``OUT/experiment.toml``) writes every one.

**Fixed parameters.** ``[set]`` gives parameter paths a value for every run, as ``--set PATH=VALUE``
does on the command line: applied to the parameter set (each set of a ``params`` factor) before the
factors, checked as in its TOML file, part of every run's spec (so of its id); a factor may not name
a parameter ``[set]`` fixes. ``params`` may also name a file with ``base =`` (only what differs
from a set: :mod:`truckride.params.io`); its spec's sha256 covers the file and its bases.

**Designs.** ``grid``: the full factorial of the levels (a range needs ``levels = N``: N points,
linear or with ``log = true`` geometric).  ``random``, ``lhs``, ``sobol``: ``n`` points of the
unit cube (NumPy's generator, :class:`scipy.stats.qmc.LatinHypercube`, scrambled
:class:`scipy.stats.qmc.Sobol`; seeded) mapped to each factor — a range uniformly (log-uniformly
with ``log = true``; an integer range to whole numbers, both ends included), a list of levels to
equal shares of [0, 1) — crossed with the ``cross`` factors' levels.

**Run specs.** Every run resolves to a full spec: the model, every setting, the parameter set and
the sha256 of its TOML text (a road file's too), the parameter paths and controller parameters
that apply; it is normalised (no controller → no damper and no controller parameters; a road file
→ no seed) and its **run id** is the first 16 hex digits of the sha256 of its canonical JSON
(sorted keys, shortest round-trip floats): the same run in any campaign, any process, any machine
has the same id. Runs that normalise to the same spec are run once.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path

from truckride.errors import InputError
from truckride.experiments.models import get_model, param_space, resolve_params
from truckride.params.paths import coerce, nearest

__all__ = ["Factor", "Design", "RunSpec", "Campaign", "campaign_from_dict", "load_campaign", "DESIGNS",
           "MAX_RUNS", "SPEC_VERSION", "canonical_json", "run_id_of"]

DESIGNS = ("grid", "random", "lhs", "sobol")
MAX_RUNS = 100_000  #: a campaign larger than this needs ``yes=True`` (``--yes``)
SPEC_VERSION = 1  #: bumped when the meaning of a spec changes (part of every run id)
#: memory one planned run takes while a campaign is resolved and planned [bytes]: its design point,
#: its canonical JSON, its RunSpec and plan row (~1 KB measured on the truck; 4x for headroom)
BYTES_PER_RUN = 4096
_EXPERIMENT_KEYS = ("name", "description", "model")
_DESIGN_KEYS = ("kind", "n", "seed", "scramble", "cross")
_RANGE_KEYS = ("min", "max", "log", "levels")
_TABLES = ("experiment", "factors", "set", "design", "optimise")


def canonical_json(obj) -> str:
    """Sorted keys, no spaces, shortest round-trip floats; NaN/inf refused."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False)


def run_id_of(spec: dict) -> str:
    """The run id of a resolved spec: 16 hex digits of sha256 of its canonical JSON."""
    return hashlib.sha256(canonical_json(spec).encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Factor:
    """One varied quantity of a campaign.

    Attributes
    ----------
    name : str
        As written in ``[factors]`` (and the store's column name).
    kind : {"setting", "param", "controller"}
        A model setting, a dotted parameter path, or a controller parameter.
    type : type
    levels : tuple or None
        Explicit values (None for a range).
    low, high : float or None
        Range ends.
    log : bool
        Geometric spacing / log-uniform sampling of a range.
    count : int or None
        Grid points of a range (``levels = N``).
    law : str or None
        ``controller.<law>.<key>``: only runs with this law take it.
    key : str
        The parameter path or controller key (the setting's name for settings).
    """

    name: str
    kind: str
    type: type
    levels: tuple | None = None
    low: float | None = None
    high: float | None = None
    log: bool = False
    count: int | None = None
    law: str | None = None
    key: str = ""

    @property
    def is_range(self) -> bool:
        return self.levels is None

    def level_count(self) -> int:
        """How many levels a grid design takes of this factor, without making them (a range of a
        billion levels must be refused by its size, not by the memory its levels take)."""
        if self.levels is not None:
            return len(self.levels)
        if self.count is None:
            self.grid_levels()  # raises: a range needs levels = N for a grid
        if self.count <= 1_000_000:  # exact (an integer range rounds levels together) where cheap
            return len(self.grid_levels())
        return self.count if self.type is not int else min(self.count, int(self.high) - int(self.low) + 1)

    def grid_levels(self) -> tuple:
        """The levels of a grid design (a range needs ``count``)."""
        if self.levels is not None:
            return self.levels
        if self.count is None:
            raise InputError(f"factor {self.name!r} is a range {{min, max}}: give levels = N for a grid design, "
                             "or use a random, lhs or sobol design")
        import numpy as np

        pts = (np.geomspace if self.log else np.linspace)(self.low, self.high, self.count)
        if self.type is int:
            return tuple(dict.fromkeys(int(round(v)) for v in pts))
        return tuple(float(v) for v in pts)

    def from_unit(self, u: float):
        """The factor's value at ``u`` in [0, 1) of a sampled design."""
        if self.levels is not None:
            k = len(self.levels)
            return self.levels[min(int(u * k), k - 1)]
        if self.type is int:
            lo, hi = int(self.low), int(self.high)
            return min(lo + int(u * (hi - lo + 1)), hi)
        if self.log:
            return float(math.exp(math.log(self.low) + u * (math.log(self.high) - math.log(self.low))))
        return float(self.low + u * (self.high - self.low))

    def to_toml_value(self):
        if self.levels is not None:
            return list(self.levels)
        d = {"min": self.low, "max": self.high}
        if self.log:
            d["log"] = True
        if self.count is not None:
            d["levels"] = self.count
        return d


@dataclass(frozen=True)
class Design:
    """How the factors' levels make runs (module docstring)."""

    kind: str = "grid"
    n: int | None = None
    seed: int = 0
    scramble: bool = True
    cross: tuple = ()

    def to_dict(self) -> dict:
        d = {"kind": self.kind, "seed": self.seed}
        if self.n is not None:
            d["n"] = self.n
        if self.kind == "sobol":
            d["scramble"] = self.scramble
        if self.cross:
            d["cross"] = list(self.cross)
        return d


@dataclass(frozen=True)
class RunSpec:
    """A fully resolved run: the canonical JSON of its spec and its factor columns.

    Attributes
    ----------
    canonical : str
        :func:`canonical_json` of the spec dict.
    columns : tuple of (str, object)
        The row's setting and factor columns (every setting of the model, then each factor).
    """

    canonical: str
    columns: tuple

    @property
    def spec(self) -> dict:
        return json.loads(self.canonical)

    @property
    def run_id(self) -> str:
        return hashlib.sha256(self.canonical.encode()).hexdigest()[:16]

    def column_dict(self) -> dict:
        return dict(self.columns)


@dataclass(frozen=True)
class Campaign:
    """A parsed, validated campaign (:func:`campaign_from_dict`, :func:`load_campaign`).

    Attributes
    ----------
    name, description : str
    model : str
    fixed : dict
        Every setting of the model not varied: its value (defaults filled in).
    factors : tuple of Factor
    design : Design
    optimise : dict or None
        The raw ``[optimise]`` table (parsed by :mod:`truckride.experiments.optimise`).
    source : str
        Where it came from (for messages).
    base_dir : str
        Folder relative file names are taken from.
    sets : dict
        ``[set]``: parameter path → value applied to every run before the factors.
    """

    name: str
    model: str
    fixed: dict
    factors: tuple
    design: Design
    description: str = ""
    optimise: dict | None = None
    source: str = "<dict>"
    base_dir: str = "."
    _sha: dict = field(default_factory=dict, compare=False, repr=False)
    sets: dict = field(default_factory=dict)

    # --------------------------------------------------------------- size and runs
    @property
    def factor_names(self) -> list[str]:
        return [f.name for f in self.factors]

    def planned_runs(self) -> int:
        """Runs the design makes before removing duplicates (cheap: no resolution)."""
        d = self.design
        if d.kind == "grid":
            return math.prod(f.level_count() for f in self.factors)
        crossed = [f for f in self.factors if f.name in d.cross]
        return d.n * math.prod(len(f.levels) for f in crossed)

    def _size_terms(self) -> str:
        """Where the design's size comes from, for messages: ``speed: 1000000000 levels`` or ``n = ...``."""
        d = self.design
        if d.kind == "grid":
            return " x ".join(f"{f.name}: {f.level_count()} levels" for f in self.factors)
        crossed = [f for f in self.factors if f.name in d.cross]
        return " x ".join([f"n = {d.n}", *(f"{f.name}: {len(f.levels)} levels" for f in crossed)])

    def check_size(self, yes: bool = False) -> int:
        """Raise InputError when the design makes more than :data:`MAX_RUNS` runs and ``yes`` is False,
        or (even with ``yes``) more runs than the memory to plan them allows (:data:`BYTES_PER_RUN`)."""
        from truckride._memory import check_size

        n = self.planned_runs()
        if n > MAX_RUNS and not yes:
            raise InputError(f"the design makes {n} runs, more than {MAX_RUNS}; pass --yes (yes=True) to run them "
                             f"({self._size_terms()})")
        check_size(f"the design's {n} runs ({self._size_terms()})", n * BYTES_PER_RUN)
        return n

    def points(self) -> list[dict]:
        """Design points: ``{factor name: value}`` per run, in design order."""
        d = self.design
        if d.kind == "grid" or not self.factors:
            levels = [f.grid_levels() for f in self.factors]
            return [dict(zip(self.factor_names, combo, strict=True)) for combo in itertools.product(*levels)]
        sampled = [f for f in self.factors if f.name not in d.cross]
        crossed = [f for f in self.factors if f.name in d.cross]
        U = _unit_sample(d, len(sampled))
        combos = list(itertools.product(*[f.levels for f in crossed]))
        out = []
        for u in U:
            base = {f.name: f.from_unit(float(x)) for f, x in zip(sampled, u, strict=True)}
            for combo in combos:
                p = dict(base)
                p.update(zip([f.name for f in crossed], combo, strict=True))
                out.append({n: p[n] for n in self.factor_names})
        return out

    def spec_for(self, point: dict, factors: dict | None = None) -> RunSpec:
        """The resolved run of a design point ``{factor name: value}``; ``factors`` adds factors
        beyond the campaign's (an optimiser's parameters, :func:`parse_factor`) by name."""
        model = get_model(self.model)
        known = {f.name: f for f in self.factors} | dict(factors or {})
        vals = dict(self.fixed)
        overrides, cparams = dict(self.sets), {}
        for name, v in point.items():
            f = known[name]
            if f.kind == "setting":
                vals[name] = v
            elif f.kind == "param":
                overrides[f.key] = v
            else:
                cparams[name] = (f.law, f.key, v)
        spec = {"model": self.model, "spec_version": SPEC_VERSION}
        for s in model.settings:
            spec[s] = vals[s]
        spec["params_sha256"] = self._sha.get(("params", vals["params"]))
        applied = {}
        if model.controller_params:
            if Path(str(vals["road"])).is_absolute():
                spec["road_sha256"] = self._sha.get(("road", vals["road"]))
                spec["seed"] = None
            if vals["controller"] == "none":
                spec["damper"] = None
            else:
                applied = {name: v for name, (law, key, v) in cparams.items() if law in (None, vals["controller"])}
            spec["controller_params"] = dict(sorted((known[n].key, v) for n, v in applied.items()))
        spec["overrides"] = dict(sorted(overrides.items()))
        cols = [(s, spec[s]) for s in model.settings]
        for name, f in known.items():
            if f.kind == "param":
                cols.append((name, spec["overrides"].get(f.key)))
            elif f.kind == "controller":
                cols.append((name, applied.get(name)))
        return RunSpec(canonical_json(spec), tuple(cols))

    def runs(self, *, validate: bool = True) -> list[RunSpec]:
        """Every run of the design, resolved, normalised, duplicates removed (first kept), in design order.

        With ``validate`` each distinct parameter variant is built (every value checked by the
        parameter loader) and each distinct controller, damper and set of controller keys is set
        up once on the truck, so bad input fails here, before anything runs.
        """
        seen, out = set(), []
        for p in self.points():
            r = self.spec_for(p)
            if r.run_id not in seen:
                seen.add(r.run_id)
                out.append(r)
        if validate:
            self.validate(out)
        return out

    def validate(self, runs) -> None:
        """Build each distinct parameter variant, check each distinct run's settings as the model's own
        command does before it runs (``Model.check``: for the truck the checks of ``truckride drive``),
        set up each distinct controller (see :meth:`runs`)."""
        model = get_model(self.model)
        built, ctrl_seen, checked = {}, set(), set()
        # what the checks cannot depend on: the road, speed, seed and controller of a run
        free = ("road", "road_sha256", "speed", "seed", "controller", "damper", "controller_params")
        for r in runs:
            s = r.spec
            key = (s["params"], canonical_json(s["overrides"]))
            if key not in built:
                ps = param_space(self.model, s["params"], s["params_sha256"])
                built[key] = ps.apply(s["overrides"])
            if model.check is not None:
                sk = canonical_json({k: v for k, v in s.items() if k not in free})
                if sk not in checked:
                    checked.add(sk)
                    try:
                        model.check(s, built[key])
                    except InputError as exc:  # name the factor values that made it (a cam of 5 m ...)
                        if not s["overrides"]:
                            raise
                        desc = ", ".join(f"{k} = {v!r}" for k, v in s["overrides"].items())
                        raise InputError(f"{desc}: {str(exc).splitlines()[0]}") from None
            if model.controller_params and s["controller"] != "none":
                ck = (key, s["controller"], s["damper"], tuple(s["controller_params"]))
                if ck not in ctrl_seen:
                    ctrl_seen.add(ck)
                    from truckride.truck.semi_active import make_truck_plugin

                    try:
                        make_truck_plugin(built[key], s["controller"], damper=s["damper"],
                                          overrides=s["controller_params"], log=False)
                    except InputError as exc:
                        raise InputError(f"controller {s['controller']!r} with {s['controller_params'] or 'defaults'}: "
                                         f"{str(exc).splitlines()[0]}") from None

    # --------------------------------------------------------------- resolved file
    def to_dict(self) -> dict:
        """The resolved campaign as TOML tables (every setting explicit, files absolute)."""
        exp = {"name": self.name, "model": self.model}
        if self.description:
            exp["description"] = self.description
        exp.update(self.fixed)
        d = {"experiment": exp, "factors": {f.name: f.to_toml_value() for f in self.factors},
             "design": self.design.to_dict()}
        if self.sets:
            d["set"] = dict(self.sets)
        if self.optimise is not None:
            d["optimise"] = self.optimise
        return d

    def fingerprint(self) -> str:
        """sha256 of the resolved campaign without its name and description (what decides the runs),
        with the parameter files' content hashes."""
        d = self.to_dict()
        d["experiment"] = {k: v for k, v in d["experiment"].items() if k not in ("name", "description")}
        d["_sha"] = sorted(f"{k[0]}:{k[1]}:{v}" for k, v in self._sha.items())
        return hashlib.sha256(canonical_json(d).encode()).hexdigest()

    def to_toml(self) -> str:
        """TOML text of :meth:`to_dict` (reloads to the same campaign)."""
        from truckride.experiments._toml import dumps

        head = (f"# resolved campaign {self.name!r} (truckride); fingerprint {self.fingerprint()[:16]}\n"
                "# every setting explicit; speeds in km/h, everything else SI\n")
        return head + dumps(self.to_dict())


def _unit_sample(d: Design, dim: int):
    import numpy as np
    from scipy.stats import qmc

    if dim == 0:
        return np.zeros((d.n, 0))
    if d.kind == "random":
        return np.random.default_rng(d.seed).random((d.n, dim))
    if d.kind == "lhs":
        return qmc.LatinHypercube(d=dim, seed=np.random.default_rng(d.seed)).random(d.n)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # n not a power of 2: balance is lost, still valid
        return qmc.Sobol(d=dim, scramble=d.scramble, seed=np.random.default_rng(d.seed)).random(d.n)


# ------------------------------------------------------------------------------------------ parsing
def load_campaign(path) -> Campaign:
    """Read and validate a campaign TOML file (relative file names are taken from its folder)."""
    from truckride._io import read_text

    p = Path(path)
    text = read_text(p, "campaign file")  # a folder, a missing file, not UTF-8, too large: named
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"campaign file {str(p)!r} is not valid TOML: {exc}") from None
    return campaign_from_dict(data, source=str(p), base_dir=p.resolve().parent)


def _table(data, key, source):
    v = data.get(key, {})
    if not isinstance(v, dict):
        raise InputError(f"campaign {source!r}: [{key}] must be a table, got {type(v).__name__}")
    return v


def campaign_from_dict(data: dict, *, source: str = "<dict>", base_dir=None) -> Campaign:
    """Build a :class:`Campaign` from the tables of a campaign file (module docstring).

    Raises
    ------
    InputError
        One line: unknown table or key (nearest valid names), unknown factor or parameter path
        (nearest valid ones), an empty factor, a value of the wrong type, a bad range or design.
    """
    if not isinstance(data, dict):
        raise InputError(f"campaign {source!r} must be a table of tables")
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    for k in data:
        if k not in _TABLES:
            raise InputError(f"campaign {source!r}: unknown table [{k}]; allowed: {', '.join(_TABLES)}")
    exp = _table(data, "experiment", source)
    model = get_model(str(exp.get("model", "truck")))
    allowed = list(_EXPERIMENT_KEYS) + list(model.settings)
    for k in exp:
        if k not in allowed:
            raise InputError(f"campaign {source!r}: unknown key {k!r} in [experiment]; nearest: "
                             f"{', '.join(nearest(k, allowed))} (allowed: {', '.join(allowed)})")
    name = exp.get("name", Path(source).stem if source != "<dict>" else "campaign")
    if not isinstance(name, str) or not name.strip():
        raise InputError(f"campaign {source!r}: [experiment] name must be a non-empty string, got {name!r}")
    desc = exp.get("description", "")
    if not isinstance(desc, str):
        raise InputError(f"campaign {source!r}: [experiment] description must be a string")
    sha: dict = {}

    def setting_value(sname, v):
        s = model.settings[sname]
        v = coerce(sname, v, s.type)
        if sname == "params":
            v, h = resolve_params(model.name, v, base)
            sha[("params", v)] = h
            return v
        if s.check is not None:
            if sname == "road" and isinstance(v, str) and Path(v).suffix.lower() in (".csv", ".crg") \
                    and not Path(v).expanduser().is_absolute():
                v = str(base / v)
            v = s.check(v)
            if sname == "road" and Path(v).is_absolute():
                sha[("road", v)] = hashlib.sha256(Path(v).read_bytes()).hexdigest()
        return v

    fixed = {}
    for sname, s in model.settings.items():
        fixed[sname] = setting_value(sname, exp[sname]) if sname in exp else (
            setting_value(sname, s.default) if sname == "params" else s.default)

    raw = _table(data, "factors", source)
    if not raw and "optimise" not in data:
        raise InputError(f"campaign {source!r}: [factors] is empty; name at least one factor "
                         f"(settings: {', '.join(model.settings)}, or a parameter path)")
    # the parameter sets first: every parameter path must exist in each of them
    order = sorted(raw, key=lambda k: k != "params")
    parsed, params_levels = {}, [fixed["params"]]
    for fname in order:
        parsed[fname] = _parse_factor(model, fname, raw[fname], params_levels, setting_value, source, sha)
        if fname == "params":
            params_levels = list(parsed[fname].levels)
    factors = [parsed[k] for k in raw]
    check_distinct_params(model, factors, params_levels, sha)
    sets = _parse_set(model, _table(data, "set", source), factors, params_levels, sha, source)
    for f in factors:
        if f.kind == "setting":
            fixed.pop(f.name, None)
    design = _parse_design(_table(data, "design", source), factors, source)
    opt = data.get("optimise")
    if opt is not None and not isinstance(opt, dict):
        raise InputError(f"campaign {source!r}: [optimise] must be a table")
    return Campaign(name.strip(), model.name, fixed, tuple(factors), design, desc, opt, source, str(base), sha,
                    sets=sets)


def parse_factor(campaign: Campaign, name: str, value) -> Factor:
    """A factor of ``campaign``'s model from a name and a ``[factors]``-style value (the
    optimiser's parameters use it)."""
    model = get_model(campaign.model)

    def setting_value(sname, v):
        s = model.settings[sname]
        v = coerce(sname, v, s.type)
        return s.check(v) if s.check is not None else v

    params = campaign.fixed.get("params")
    levels = [params] if params is not None else list(next(x.levels for x in campaign.factors if x.name == "params"))
    f = _parse_factor(model, name, value, levels, setting_value, campaign.source, campaign._sha)
    if campaign.sets:
        _check_set_vs_factors(model, campaign.sets, [f], levels, campaign._sha, campaign.source)
    return f


def _parse_set(model, table: dict, factors, params_levels, sha, source) -> dict:
    """``[set]``: path → value (of the field's type) checked in every parameter set of the campaign."""
    out = {}
    for path, v in table.items():
        for pl in params_levels:
            ps = param_space(model.name, pl, sha.get(("params", pl)))
            if path not in ps.paths:
                raise InputError(f"campaign {source!r}: [set] unknown parameter path {path!r} ({ps.what}); nearest: "
                                 f"{', '.join(nearest(path, ps.paths))}")
            try:
                out[path] = coerce(path, v, ps.paths[path])
            except InputError as exc:
                raise InputError(f"campaign {source!r}: [set] {str(exc).removeprefix('factor ')}") from None
    # the whole [set] applied once per set: a value refused by the loader fails here, naming [set]
    for pl in params_levels:
        try:
            param_space(model.name, pl, sha.get(("params", pl))).apply(out)
        except InputError as exc:
            raise InputError(f"campaign {source!r}: [set] {str(exc).splitlines()[0]}") from None
    _check_set_vs_factors(model, out, factors, params_levels, sha, source)
    return dict(sorted(out.items()))


def _check_set_vs_factors(model, sets: dict, factors, params_levels, sha, source) -> None:
    """Refuse a factor naming a parameter that ``[set]`` fixes (the factor's levels would not be run)."""
    for pl in params_levels:
        ps = param_space(model.name, pl, sha.get(("params", pl)))
        fixed = {ps.canonical(k): k for k in sets}
        for f in factors:
            if f.kind == "param" and ps.canonical(f.key) in fixed:
                raise InputError(f"campaign {source!r}: factor {f.name!r} names the parameter [set] fixes "
                                 f"({fixed[ps.canonical(f.key)]!r}); allowed: each parameter in [set] or in "
                                 "[factors], not both")


def check_distinct_params(model, factors, params_levels, sha) -> None:
    """Refuse two factors that name one parameter (``axles.front.suspension.damping`` and
    ``axles.0.suspension.damping``): both would be columns of a row whose run took only one value."""
    seen = {}
    for f in factors:
        if f.kind != "param":
            continue
        for pl in params_levels:
            canon = param_space(model.name, pl, sha.get(("params", pl))).canonical(f.key)
            other = seen.setdefault((pl, canon), f.name)
            if other != f.name:
                raise InputError(f"factors {other!r} and {f.name!r} name the same parameter ({canon}); "
                                 "allowed: each parameter once")


def _kind_of(model, fname, params_levels, sha, source):
    """(kind, type, law, key) of a factor name, or InputError naming the nearest valid names."""
    if fname in model.settings:
        return "setting", model.settings[fname].type, None, fname
    if fname.startswith("controller.") and model.controller_params:
        parts = fname.split(".")
        if len(parts) == 2 and parts[1]:
            return "controller", float, None, parts[1]
        if len(parts) == 3 and parts[1] and parts[2]:
            from truckride.experiments.models import _controller

            return "controller", float, _controller(parts[1]), parts[2]
        raise InputError(f"controller factor {fname!r} must be controller.<key> or controller.<law>.<key>")
    t = None
    for pl in params_levels:
        ps = param_space(model.name, pl, sha.get(("params", pl)))
        if fname not in ps.paths:
            cands = list(model.settings) + list(ps.paths)
            near = nearest(fname, cands)
            extra = " or controller.<key>" if model.controller_params else ""
            raise InputError(f"unknown factor {fname!r} for model {model.name!r} ({ps.what}); nearest: "
                             f"{', '.join(near)} (a setting: {', '.join(model.settings)}; a parameter path{extra})")
        t = ps.paths[fname]
    return "param", t, None, fname


def _parse_factor(model, fname, fval, params_levels, setting_value, source, sha) -> Factor:
    if not isinstance(fname, str) or not fname:
        raise InputError(f"campaign {source!r}: factor names must be non-empty strings")
    kind, t, law, key = _kind_of(model, fname, params_levels, sha, source)
    where = f"factor {fname!r}"

    def conv(v):
        return setting_value(fname, v) if kind == "setting" else coerce(fname, v, t)

    if isinstance(fval, dict):
        for k in fval:
            if k not in _RANGE_KEYS:
                raise InputError(f"{where}: unknown key {k!r} in its range; allowed: {', '.join(_RANGE_KEYS)}")
        if t not in (float, int):
            raise InputError(f"{where} is not numeric: give a list of values, not a range")
        if "min" not in fval or "max" not in fval:
            raise InputError(f"{where}: a range needs min and max, got {fval!r}")
        lo, hi = conv(fval["min"]), conv(fval["max"])
        if not lo < hi:
            raise InputError(f"{where}: min must be < max, got min = {lo!r}, max = {hi!r}")
        log = fval.get("log", False)
        if not isinstance(log, bool):
            raise InputError(f"{where}: log must be true or false, got {log!r}")
        if log and lo <= 0:
            raise InputError(f"{where}: a log range needs min > 0, got {lo!r}")
        count = fval.get("levels")
        if count is not None and (isinstance(count, bool) or not isinstance(count, int) or count < 2):
            raise InputError(f"{where}: levels must be an integer >= 2, got {count!r}")
        return Factor(fname, kind, t, None, lo, hi, log, count, law, key)
    values = fval if isinstance(fval, list) else [fval]
    if not values:
        raise InputError(f"{where} has no values; give at least one (a list, a value or {{min, max}})")
    levels = tuple(dict.fromkeys(conv(v) for v in values))
    return Factor(fname, kind, t, levels, None, None, False, None, law, key)


def _parse_design(d: dict, factors, source) -> Design:
    for k in d:
        if k not in _DESIGN_KEYS:
            raise InputError(f"campaign {source!r}: unknown key {k!r} in [design]; allowed: {', '.join(_DESIGN_KEYS)}")
    kind = d.get("kind", "grid")
    if kind not in DESIGNS:
        raise InputError(f"unknown design kind {kind!r}; allowed: {', '.join(DESIGNS)}")
    n = d.get("n")
    seed = d.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InputError(f"[design] seed must be an integer >= 0, got {seed!r}")
    scramble = d.get("scramble", True)
    if not isinstance(scramble, bool):
        raise InputError(f"[design] scramble must be true or false, got {scramble!r}")
    cross = d.get("cross", [])
    if not isinstance(cross, list) or not all(isinstance(c, str) for c in cross):
        raise InputError(f"[design] cross must be a list of factor names, got {cross!r}")
    names = [f.name for f in factors]
    for c in cross:
        if c not in names:
            raise InputError(f"[design] cross names {c!r}, which is not a factor; factors: {', '.join(names)}")
    if kind == "grid":
        if n is not None:
            raise InputError("[design] n is for random, lhs and sobol designs; a grid design makes every combination")
        if cross:
            raise InputError("[design] cross is for random, lhs and sobol designs (a grid crosses every factor)")
        for f in factors:
            if f.levels is None and f.count is None:
                f.grid_levels()  # raises: a range needs levels = N (the levels themselves are made later)
        return Design("grid", None, seed, scramble, ())
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise InputError(f"[design] kind {kind!r} needs n, an integer >= 1, got {n!r}")
    for f in factors:
        if f.name in cross and f.levels is None:
            raise InputError(f"[design] cross factor {f.name!r} must have a list of levels, not a range")
    return Design(kind, n, seed, scramble, tuple(cross))
