"""Optimisation on the simulator: every evaluation is a row of the result store, so an optimisation resumes.

The campaign file gains an ``[optimise]`` table; its ``[factors]`` become the *conditions* every
candidate is judged over (road classes, speeds, seeds ...; empty: the fixed settings)::

    [optimise]
    objective = "minimise seat_a_v"          # minimise | maximise <store column>
    constraints = ["travel_peak <= 0.08"]    # <column> <= | >= <number>
    budget = 60                              # candidate evaluations at most
    method = "cma"                           # cma (default) | de
    seed = 1
    [optimise.parameters]                    # continuous: a float setting, parameter path or controller.<key>
    "seat.suspension_c" = {min = 500.0, max = 4000.0}
    "controller.c_sky" = {min = 5e3, max = 5e4, log = true}

**Objective** of a candidate: the mean of the column over its condition runs (negated for
``maximise``). **Constraints** by static penalty: each adds ``penalty × max(0, v)`` with the
relative violation ``v = (g − limit)/|limit|`` of the worst condition (``g`` the largest value for
``<=``, the smallest for ``>=``; ``penalty`` default 10 in the objective's unit per 100 %). A
candidate with a failed or unstable run gets :data:`FAILED` (worse than any real value).

**Optimiser.** CMA-ES (Hansen's ``cma``, :data:`METHODS`) by default: it is rank-based (the
penalty's scale and the objective's noise from finite runs matter little), invariant to
rescaling the parameters, needs no gradients, and asks a whole generation at a time — one batch of
runs for the process pool or Ray; with a seed it proposes the same candidates again given the
same values, which is what makes an optimisation resumable from the store (each candidate's runs
have the same run ids, so a rerun finds them finished). It works in the unit cube of the
parameters (log ranges in log), starts at the centre with σ0 = 0.25 and runs whole generations of
λ = 4 + ⌊3 ln n⌋ candidates while they fit the budget. ``de``: SciPy's differential evolution
(``updating='deferred'``, the population evaluated as one batch, ``polish=False``), for comparison.
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from truckride._validate import positive_int
from truckride.errors import InputError

__all__ = ["OptimiseSpec", "parse_optimise", "optimise", "METHODS", "FAILED"]

METHODS = ("cma", "de")
FAILED = 1e9  #: the penalised objective of a candidate with a failed or unstable run
_KEYS = ("objective", "constraints", "budget", "method", "seed", "penalty", "sigma0", "popsize", "parameters")
_OBJ = re.compile(r"^\s*(minimi[sz]e|maximi[sz]e)\s+(\S+)\s*$")
_CON = re.compile(r"^\s*(\S+)\s*(<=|>=)\s*(\S+)\s*$")


@dataclass(frozen=True)
class OptimiseSpec:
    """A parsed ``[optimise]`` table.

    Attributes
    ----------
    column : str
        Store column of the objective.
    sense : {1, -1}
        1 minimise, −1 maximise.
    constraints : tuple of (column, op, limit)
    budget : int
    method : str
    seed : int
    penalty : float
    sigma0 : float
    popsize : int or None
    parameters : tuple of Factor
        Ranges (``low``, ``high``, ``log``).
    """

    column: str
    sense: int
    constraints: tuple
    budget: int
    method: str
    seed: int
    penalty: float
    sigma0: float
    popsize: int | None
    parameters: tuple

    def decode(self, u) -> dict:
        """Parameter values of a point ``u`` of the unit cube."""
        return {f.name: f.from_unit(float(np.clip(x, 0.0, 1.0))) for f, x in zip(self.parameters, u, strict=True)}


def _num(name, v, lo=None, integer=False):
    ok = isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) and (lo is None or v >= lo)
    if integer:
        ok = ok and isinstance(v, int)
    if not ok:
        what = "an integer" if integer else "a number"
        raise InputError(f"[optimise] {name} must be {what}{f' >= {lo:g}' if lo is not None else ''}, got {v!r}")
    return v


def parse_optimise(campaign) -> OptimiseSpec:
    """Validate the ``[optimise]`` table of ``campaign`` (InputError with one line naming the key)."""
    from truckride.experiments.spec import parse_factor
    from truckride.params.paths import nearest

    t = campaign.optimise
    if t is None:
        raise InputError(f"campaign {campaign.source!r} has no [optimise] table")
    for k in t:
        if k not in _KEYS:
            raise InputError(f"unknown key {k!r} in [optimise]; nearest: {', '.join(nearest(k, _KEYS))} "
                             f"(allowed: {', '.join(_KEYS)})")
    obj = t.get("objective")
    m = _OBJ.match(obj) if isinstance(obj, str) else None
    if m is None:
        raise InputError(f"[optimise] objective must be 'minimise COLUMN' or 'maximise COLUMN', got {obj!r}")
    sense = 1 if m.group(1).startswith("minim") else -1
    cons = []
    raw = t.get("constraints", [])
    if not isinstance(raw, list):
        raise InputError(f"[optimise] constraints must be a list of 'COLUMN <= NUMBER' strings, got {raw!r}")
    for c in raw:
        cm = _CON.match(c) if isinstance(c, str) else None
        if cm is None:
            raise InputError(f"[optimise] constraint {c!r} must be 'COLUMN <= NUMBER' or 'COLUMN >= NUMBER'")
        try:
            lim = float(cm.group(3))
        except ValueError:
            raise InputError(f"[optimise] constraint {c!r}: {cm.group(3)!r} is not a number") from None
        if not math.isfinite(lim) or lim == 0:
            raise InputError(f"[optimise] constraint {c!r}: the limit must be a finite non-zero number")
        cons.append((cm.group(1), cm.group(2), lim))
    budget = _num("budget", t.get("budget", 60), 1, integer=True)
    method = t.get("method", "cma")
    if method not in METHODS:
        raise InputError(f"unknown [optimise] method {method!r}; allowed: {', '.join(METHODS)}")
    seed = _num("seed", t.get("seed", 1), 1, integer=True)
    penalty = _num("penalty", t.get("penalty", 10.0), 0)
    sigma0 = _num("sigma0", t.get("sigma0", 0.25), 1e-6)
    popsize = t.get("popsize")
    if popsize is not None:
        _num("popsize", popsize, 2, integer=True)
    pars = t.get("parameters")
    if not isinstance(pars, dict) or not pars:
        raise InputError("[optimise.parameters] must name at least one parameter with {min, max}")
    factors = []
    for name, rng in pars.items():
        if name in campaign.factor_names:
            raise InputError(f"[optimise.parameters] {name!r} is also a factor; a parameter is either optimised or a condition")
        if not isinstance(rng, dict):
            raise InputError(f"[optimise.parameters] {name!r} must be a range {{min = .., max = ..}}, got {rng!r}")
        if "levels" in rng:
            raise InputError(f"[optimise.parameters] {name!r}: levels is for grid factors, not optimiser parameters")
        f = parse_factor(campaign, name, rng)
        if f.type is not float:
            raise InputError(f"[optimise.parameters] {name!r} must be a continuous (float) quantity, it is {f.type.__name__}")
        factors.append(f)
    from truckride.experiments.models import get_model
    from truckride.experiments.spec import check_distinct_params

    levels = [campaign.fixed["params"]] if "params" in campaign.fixed else list(
        next(f.levels for f in campaign.factors if f.name == "params"))
    # a parameter optimised under one name and a condition under another would be set twice
    check_distinct_params(get_model(campaign.model), [*campaign.factors, *factors], levels, campaign._sha)
    _check_columns(campaign, [m.group(2), *[c[0] for c in cons]])
    if method == "cma" and popsize is None:
        popsize = 4 + int(3 * math.log(len(factors)))
    if method == "cma" and budget < popsize:
        raise InputError(f"[optimise] budget {budget} is less than one CMA-ES generation ({popsize} candidates)")
    return OptimiseSpec(m.group(2), sense, tuple(cons), budget, method, seed, float(penalty), float(sigma0), popsize,
                        tuple(factors))


def _check_columns(campaign, cols):
    """Every objective and constraint column is a number the model's runs give (InputError, nearest)."""
    from truckride.experiments.models import get_model, param_space
    from truckride.params.paths import nearest

    model = get_model(campaign.model)
    params = campaign.fixed.get("params")
    levels = [params] if params is not None else list(next(f.levels for f in campaign.factors if f.name == "params"))
    for pl in levels:
        known = model.columns(param_space(model.name, pl, campaign._sha.get(("params", pl))).params)
        for col in cols:
            if col not in known:
                raise InputError(f"[optimise] column {col!r} is not a number the runs give; nearest: "
                                 f"{', '.join(nearest(col, known))}")


class _Evaluator:
    """Candidates → runs in the store → penalised objective values; keeps the history."""

    def __init__(self, campaign, spec: OptimiseSpec, runner, conditions):
        self.c, self.s, self.runner = campaign, spec, runner
        self.conditions = conditions
        self.pf = {f.name: f for f in spec.parameters}
        self.history = []
        self.generation = 0
        self.checked = False

    def specs(self, u):
        vals = self.s.decode(u)
        return vals, [self.c.spec_for({**p, **vals}, self.pf) for p in self.conditions]

    def __call__(self, U) -> list[float]:
        batch = [self.specs(u) for u in U]
        flat, owner = [], {}
        for k, (_, runs) in enumerate(batch):
            for r in runs:
                flat.append(r)
                owner.setdefault(r.run_id, len(self.history) + k)
        gen = self.generation
        rows = self.runner.run(flat, index0=0, desc=f"generation {gen}",
                               extra_columns=lambda i, r: {"opt_eval": owner[r.run_id], "opt_generation": gen})
        out = []
        for vals, runs in batch:
            rr = [rows[r.run_id] for r in runs]
            f, obj, cons, ok = self._value(rr)
            self.history.append({"eval": len(self.history), "generation": gen, "parameters": vals, "objective": obj,
                                 "constraints": cons, "penalised": f, "feasible": ok and all(v <= 0 for v in cons.values()),
                                 "run_ids": [r.run_id for r in runs]})
            out.append(f)
        self.generation += 1
        return out

    def _value(self, rows):
        s = self.s
        if any(r["status"] != "ok" for r in rows):
            return FAILED, None, {}, False
        if not self.checked:
            for col in [s.column, *[c[0] for c in s.constraints]]:
                if col not in rows[0] or not isinstance(rows[0][col], int | float):
                    from truckride.params.paths import nearest

                    cols = [k for k, v in rows[0].items() if isinstance(v, float)]
                    raise InputError(f"[optimise] column {col!r} is not a number the runs give; nearest: "
                                     f"{', '.join(nearest(col, cols))}")
            self.checked = True
        vals = [r[s.column] for r in rows]
        if not all(math.isfinite(v) for v in vals):
            return FAILED, None, {}, False
        obj = float(np.mean(vals))
        f = s.sense * obj
        cons = {}
        for col, op, lim in s.constraints:
            g = [r[col] for r in rows]
            worst = max(g) if op == "<=" else min(g)
            v = (worst - lim) / abs(lim) if op == "<=" else (lim - worst) / abs(lim)
            cons[f"{col} {op} {lim:g}"] = float(v)
            f += s.penalty * max(0.0, v)
        return float(f), obj, cons, True


def _run_cma(spec, ev):
    import cma

    n = len(spec.parameters)
    # maxstd = inf: pycma 4.x fails in _stds_into_limits ("not yet initialized (dimension needed)")
    # when a 1-D bounded run sets a finite maximal std; infinite keeps the default behaviour
    opts = {"bounds": [0.0, 1.0], "seed": spec.seed, "verbose": -9, "popsize": spec.popsize, "maxstd": np.inf}
    es = cma.CMAEvolutionStrategy(np.full(n, 0.5), spec.sigma0, opts)
    gens = max(1, spec.budget // spec.popsize)
    for _ in range(gens):
        if es.stop():
            break
        X = es.ask()
        es.tell(X, ev([np.asarray(x) for x in X]))
    return "cma"


def _run_de(spec, ev):
    from scipy.optimize import differential_evolution

    n = len(spec.parameters)
    pop = spec.popsize or 10
    per_gen = pop * n
    maxiter = max(0, spec.budget // per_gen - 1)

    def mapper(func, xs):
        return ev([np.asarray(x) for x in xs])

    differential_evolution(lambda x: 0.0, [(0.0, 1.0)] * n, maxiter=maxiter, popsize=pop, seed=spec.seed,
                           polish=False, updating="deferred", workers=mapper, tol=0.0, atol=0.0)
    return "de"


def optimise(campaign, out, *, workers: int | None = None, backend: str = "local", address: str | None = None,
             quiet: bool = False, force: bool = False, retry_failed: bool = False) -> dict:
    """Optimise the ``[optimise]`` table of ``campaign`` on its model, every run a store row in ``out``.

    Resumable: a second call with the same campaign and folder proposes the same candidates and
    finds their runs finished. Checks everything (campaign, table, backend, folder) before the
    folder is touched.

    Returns
    -------
    dict
        ``best`` (parameters, objective, constraints, penalised value, feasible, run ids),
        ``evaluations``, ``runs``, ``ran`` (runs executed by this call), ``method``, ``objective``, ``history`` (every candidate), ``wall_s``;
        also written to ``OUT/optimum.json``, with ``OUT/optimise.png`` (best so far per evaluation).
    """
    from truckride.experiments import store
    from truckride.experiments.models import get_model
    from truckride.experiments.runner import (
        Runner,
        check_backend,
        check_folder,
        column_types,
        default_workers,
        prepare_folder,
    )
    from truckride.experiments.spec import Campaign, load_campaign

    if not isinstance(campaign, Campaign):
        campaign = load_campaign(campaign)
    spec = parse_optimise(campaign)
    workers = default_workers() if workers is None else positive_int("workers", int(workers))
    # counted before they are made: 8e8 conditions must be refused by their number, not by memory
    n_cond = campaign.planned_runs() if campaign.factors else 1
    if n_cond * spec.budget > 100_000:
        raise InputError(f"the optimisation could make {n_cond * spec.budget} runs ({n_cond} conditions x budget "
                         f"{spec.budget}), more than 100000; lower the budget or the conditions")
    conditions = campaign.points() if campaign.factors else [{}]
    probe = [campaign.spec_for({**p, **spec.decode(np.full(len(spec.parameters), u))}, {f.name: f for f in spec.parameters})
             for p in conditions for u in (0.0, 1.0)]
    campaign.validate(probe)
    check_backend(backend, address)
    check_folder(campaign, out, force=force)
    t0 = time.perf_counter()
    out = Path(out)
    import pyarrow as pa

    from truckride._io import write_json
    from truckride.experiments.runner import write_folder_manifest

    types = column_types(campaign, spec.parameters) | {"opt_eval": pa.int64(), "opt_generation": pa.int64()}
    # the backend starts (Ray too) before the folder is made: a backend that fails leaves nothing behind
    with Runner(out, workers=workers, backend=backend, address=address, quiet=quiet, retry_failed=retry_failed,
                settings=get_model(campaign.model).settings, types=types) as rn:
        out.mkdir(parents=True, exist_ok=True)
        with store.folder_lock(out):
            prepare_folder(campaign, out, None, kind="optimisation")
            ev = _Evaluator(campaign, spec, rn, conditions)
            method = _run_cma(spec, ev) if spec.method == "cma" else _run_de(spec, ev)
            ran = sum(rn.counts.values())
            store.compact(out)
            result = _summary(campaign, spec, ev, method, time.perf_counter() - t0)
            result["ran"] = ran
            write_json(out / "optimum.json", result)
            _plot(ev.history, spec, campaign, out / "optimise.png")
            result["files"] = [str(out / "optimum.json"), str(out / "optimise.png")]
            write_folder_manifest(out, "optimisation", [out / "optimum.json", out / "optimise.png"])
    return result


def _summary(campaign, spec, ev, method, wall):
    hist = ev.history
    feas = [h for h in hist if h["feasible"]]
    pool = feas or [h for h in hist if h["objective"] is not None] or hist
    best = min(pool, key=lambda h: h["penalised"])
    return {"name": campaign.name, "model": campaign.model, "method": method,
            "objective": f"{'minimise' if spec.sense == 1 else 'maximise'} {spec.column}",
            "constraints": [f"{c} {o} {v:g}" for c, o, v in spec.constraints], "budget": spec.budget,
            "evaluations": len(hist), "runs": sum(len(h["run_ids"]) for h in hist), "conditions": len(hist[0]["run_ids"]) if hist else 0,
            "best": best, "feasible_found": bool(feas), "wall_s": wall, "history": hist}


def _plot(hist, spec, campaign, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from truckride._io import save_figure

    f = np.array([h["penalised"] for h in hist], float)
    f[f >= FAILED] = np.nan
    vals = spec.sense * f
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(np.arange(len(f)), vals, ".", color="0.6", label="candidate (penalised)")
    best = np.fmin.accumulate(np.where(np.isnan(f), np.inf, f))
    best[np.isinf(best)] = np.nan
    ax.plot(np.arange(len(f)), spec.sense * best, "-", color="C3", label="best so far")
    from truckride.experiments.store import unit_of

    u = unit_of(spec.column)
    ax.set_xlabel("evaluation")
    ax.set_ylabel(f"{spec.column}{f' [{u}]' if u and u != '1' else ''} (with penalty)")
    fin = vals[np.isfinite(vals)]
    if fin.size and fin.min() > 0 and fin.max() > 10 * fin.min():
        ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{spec.method.upper()} on {campaign.model}: {'minimise' if spec.sense == 1 else 'maximise'} "
                 f"{spec.column}\ncampaign {campaign.name!r}", fontsize=9)
    save_figure(fig, path)
    plt.close(fig)
