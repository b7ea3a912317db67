"""Tables and reports of a campaign folder: what a ride engineer reads after a batch of runs.

:func:`read_table` gives the store's rows of the current plan (pyarrow). :func:`write_report`
writes ``REPORT_DIR/report.md`` with PNG figures, for each response (default: the model's first,
``seat_a_v`` for the truck; ``responses=`` for others):

* **Response vs each factor**: the mean over seeds (replicates) against the factor, one line per
  combination of the other categorical factors (road class, controller ...), the band from the
  lowest to the highest seed; a sampled (random/lhs/sobol) continuous factor is shown as points
  with the mean in five equal-count bins.
* **Controller ranking** (when the controller varies): for each law the mean over seeds of its
  per-seed mean response (averaged over every other factor), with the 95 % confidence interval
  ``mean ± t(0.975, n − 1) s / sqrt(n)`` over the ``n`` seeds (Student t); and the ratio to the
  first law listed (the baseline).
* **Main effects** of the numeric factors (mean response at each level; five equal-count bins for a
  sampled factor) and **interaction plots** for each pair (mean response against one factor at the
  low and high half of the other).
* **Regression / ANOVA** (statsmodels): OLS of the response on the numeric factors (linear) and the
  categorical ones (``C(...)``), the type-II ANOVA table (``anova_lm(typ=2)``), R² and adjusted R².

Only ``ok`` rows enter the figures and the fit; failures are listed with their messages.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from truckride.errors import InputError
from truckride.experiments import store

__all__ = ["read_table", "write_report", "t_interval", "STATS_INSTALL"]

STATS_INSTALL = "pip install 'truckride[stats]'"
_REPLICATE = "seed"


def read_table(out, *, all_rows: bool = False):
    """The result rows of folder ``out`` (pyarrow Table; None when no run has finished).

    Only the runs of the current plan, in plan order, unless ``all_rows`` (every stored row,
    including those of a campaign the folder held before ``--force``).
    """
    import pyarrow as pa
    import pyarrow.compute as pc

    out = Path(out)
    if not (out / store.CAMPAIGN_FILE).is_file():
        raise InputError(f"folder {str(out)!r} holds no campaign ({store.CAMPAIGN_FILE} missing)")
    t = store.read_results(out)
    if t is None:
        return None
    plan = store.read_plan(out)
    if all_rows or plan is None or plan.num_rows == 0:
        return t
    t = t.filter(pc.is_in(t.column("run_id"), value_set=plan.column("run_id")))
    order = {r: i for i, r in enumerate(plan.column("run_id").to_pylist())}
    idx = sorted(range(t.num_rows), key=lambda i: order[t.column("run_id")[i].as_py()])
    return t.take(pa.array(idx, type=pa.int64()))


def t_interval(values, level: float = 0.95) -> tuple[float, float, int]:
    """(mean, half-width of the two-sided Student-t confidence interval, n); half-width NaN for n < 2."""
    from scipy.stats import t as student

    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], float)
    n = v.size
    if n == 0:
        return float("nan"), float("nan"), 0
    if n < 2:
        return float(v.mean()), float("nan"), 1
    half = float(student.ppf(0.5 + level / 2, n - 1) * v.std(ddof=1) / math.sqrt(n))
    return float(v.mean()), half, n


def _pandas():
    try:
        import pandas as pd
    except ImportError:
        raise InputError(f"the experiment report needs pandas and statsmodels: {STATS_INSTALL}") from None
    return pd


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", s).strip("_")


class _Ctx:
    """What every section needs: the frame of ok rows, factor roles, where to write."""

    def __init__(self, campaign, df, outdir, extra_factors=()):
        from truckride.experiments.models import get_model

        self.c = campaign
        self.model = get_model(campaign.model)
        self.df = df
        self.outdir = outdir
        self.extra = {f.name for f in extra_factors}  # an optimiser's parameters: continuous, sampled
        self.varying = [f for f in (*campaign.factors, *extra_factors)
                        if f.name in df and df[f.name].dropna().nunique() >= 2]
        self.numeric = [f.name for f in self.varying if self._is_numeric(f)]
        self.categorical = [f.name for f in self.varying if not self._is_numeric(f) and f.name != _REPLICATE]
        self.replicated = any(f.name == _REPLICATE for f in self.varying)
        self.files = []

    def _is_numeric(self, f):
        if f.kind == "setting":
            return self.model.settings[f.name].numeric
        return f.type in (float, int)

    def title(self) -> str:
        fixed = self.c.fixed
        bits = [f"{self.c.model} ({fixed.get('params', 'set varies')})"]
        for k in ("road", "speed", "duration"):
            if k in fixed:
                bits.append(f"{k} {fixed[k]:g}{' km/h' if k == 'speed' else ' s' if k == 'duration' else ''}"
                            if isinstance(fixed[k], float) else f"{k} {fixed[k]}")
        return f"campaign {self.c.name!r}: " + ", ".join(bits)

    def save(self, fig, name):
        import matplotlib.pyplot as plt

        from truckride._io import save_figure

        path = self.outdir / name
        save_figure(fig, path)
        plt.close(fig)
        self.files.append(path)
        return path.name


def _label(ctx, name):
    u = store.unit_of(name, ctx.model.settings)
    return f"{name} [{u}]" if u and u != "1" else name


def _sampled(ctx, x) -> bool:
    """A continuous factor sampled at many values (binned in the figures), not a few levels."""
    if x in ctx.extra:
        return True
    return ctx.c.design.kind != "grid" and x in ctx.numeric and x not in ctx.c.design.cross


def _bins(values, k=5):
    """Equal-count bin index of each value (k bins or fewer for few distinct values)."""
    v = np.asarray(values, float)
    edges = np.unique(np.quantile(v, np.linspace(0, 1, k + 1)))
    return np.clip(np.searchsorted(edges, v, side="right") - 1, 0, max(len(edges) - 2, 0))


def _level_means(df, x, resp, sampled):
    """(x positions, mean response, lo, hi over replicates of the level means)."""
    if sampled:
        b = _bins(df[x].to_numpy())
        g = df.assign(_b=b).groupby("_b")
        xs = g[x].mean().to_numpy()
        m = g[resp].mean().to_numpy()
        return xs, m, g[resp].min().to_numpy(), g[resp].max().to_numpy()
    if _REPLICATE in df and df[_REPLICATE].nunique() > 1:
        per = df.groupby([x, _REPLICATE], sort=True)[resp].mean().unstack(_REPLICATE)
        return per.index.to_numpy(), per.mean(axis=1).to_numpy(), per.min(axis=1).to_numpy(), per.max(axis=1).to_numpy()
    g = df.groupby(x, sort=True)[resp]
    return g.mean().index.to_numpy(), g.mean().to_numpy(), g.min().to_numpy(), g.max().to_numpy()


def _means(df, x, resp, sampled):
    """(levels or bin centres, mean response) of factor ``x``."""
    if sampled:
        xs, m, _, _ = _level_means(df, x, resp, True)
        return xs, m
    g = df.groupby(x, sort=True)[resp].mean()
    return g.index.to_numpy(), g.to_numpy()


def _combos(df, groups) -> list:
    """Distinct value tuples of ``groups`` in ``df`` (sorted), or ``[None]`` for no groups."""
    if not groups:
        return [None]
    return sorted(set(df[groups].itertuples(index=False, name=None)), key=lambda k: tuple(map(str, k)))


def _response_vs_factors(ctx, resp):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs_f = [f.name for f in ctx.varying if f.name != _REPLICATE]
    if not xs_f:
        return None
    n = len(xs_f)
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig, axs = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.8 * rows), squeeze=False)
    for ax, x in zip(axs.flat, xs_f, strict=False):
        groups = [g for g in ctx.categorical if g != x]
        df = ctx.df
        keys = _combos(df, groups)
        if len(keys) > 10:
            groups = groups[:1]
            keys = _combos(df, groups)
        numeric = x in ctx.numeric
        cats = sorted(df[x].dropna().unique(), key=str) if not numeric else None
        for key in keys[:10]:
            sub = df
            if groups:
                kt = key
                for g, v in zip(groups, kt, strict=True):
                    sub = sub[sub[g] == v]
                lab = ", ".join(f"{g}={v}" for g, v in zip(groups, kt, strict=True))
            else:
                lab = resp
            if sub.empty:
                continue
            if _sampled(ctx, x):
                ax.plot(sub[x], sub[resp], ".", alpha=0.35, ms=4)
            xs, m, lo, hi = _level_means(sub, x, resp, _sampled(ctx, x))
            pos = xs if numeric else np.array([cats.index(v) for v in xs])
            line, = ax.plot(pos, m, "o-", ms=4, lw=1.2, label=lab)
            if ctx.replicated or _sampled(ctx, x):
                ax.fill_between(pos, lo, hi, color=line.get_color(), alpha=0.15, lw=0)
        if not numeric:
            ax.set_xticks(range(len(cats)), [str(c) for c in cats], rotation=30 if len(cats) > 4 else 0, fontsize=8)
        ax.set_xlabel(_label(ctx, x))
        ax.set_ylabel(_label(ctx, resp))
        ax.grid(True, alpha=0.3)
        if len(keys) > 1 or groups:
            ax.legend(fontsize=6)
    for ax in list(axs.flat)[n:]:
        ax.set_visible(False)
    spread = "band: lowest to highest seed" if ctx.replicated else "one run per point"
    fig.suptitle(f"{resp} vs each factor ({spread})\n{ctx.title()}", fontsize=9)
    fig.tight_layout()
    return ctx.save(fig, f"{_slug(resp)}_vs_factors.png")


def _ranking(ctx, resp):
    """Controller ranking rows [(law, mean, half, n, ratio)] and figure name, or (None, None)."""
    if "controller" not in [f.name for f in ctx.varying]:
        return None, None
    import matplotlib.pyplot as plt

    df = ctx.df
    order = [v for v in next(f.levels for f in ctx.c.factors if f.name == "controller") if v in set(df["controller"])]
    rows = []
    for law in order:
        sub = df[df["controller"] == law]
        per = sub.groupby(_REPLICATE)[resp].mean().to_numpy() if ctx.replicated else sub[resp].to_numpy()
        m, h, n = t_interval(per)
        rows.append([law, m, h, n])
    base = rows[0][1]
    for r in rows:
        r.append(r[1] / base if base else float("nan"))
    rows.sort(key=lambda r: r[1])
    fig, ax = plt.subplots(figsize=(6.5, 0.45 * len(rows) + 1.6))
    y = np.arange(len(rows))
    ax.barh(y, [r[1] for r in rows], xerr=[0 if math.isnan(r[2]) else r[2] for r in rows], color="C0", alpha=0.7,
            capsize=3)
    ax.set_yticks(y, [r[0] for r in rows])
    ax.invert_yaxis()
    ax.set_xlabel(_label(ctx, resp) + " (mean, 95 % CI over seeds)")
    ax.grid(True, axis="x", alpha=0.3)
    ax.set_title(f"controller ranking by {resp}\n{ctx.title()}", fontsize=8)
    fig.tight_layout()
    return rows, ctx.save(fig, f"{_slug(resp)}_controller_ranking.png")


def _main_effects(ctx, resp):
    if not ctx.numeric:
        return None
    import matplotlib.pyplot as plt

    n = len(ctx.numeric)
    fig, axs = plt.subplots(1, n, figsize=(3.6 * n, 3.4), squeeze=False, sharey=True)
    for ax, x in zip(axs[0], ctx.numeric, strict=True):
        xs, m = _means(ctx.df, x, resp, _sampled(ctx, x))
        ax.plot(xs, m, "o-", color="C3")
        ax.axhline(ctx.df[resp].mean(), color="0.5", lw=0.8, ls="--")
        ax.set_xlabel(_label(ctx, x))
        ax.grid(True, alpha=0.3)
    axs[0][0].set_ylabel(f"mean {_label(ctx, resp)}")
    fig.suptitle(f"main effects on {resp} (dashed: grand mean)\n{ctx.title()}", fontsize=9)
    fig.tight_layout()
    return ctx.save(fig, f"{_slug(resp)}_main_effects.png")


def _interactions(ctx, resp):
    """Mean response against each numeric factor, one line per level of another factor: numeric
    partners split at their median (low / high half), categorical ones (not the seed) by level."""
    pairs = [(a, b) for i, a in enumerate(ctx.numeric) for b in ctx.numeric[i + 1:]]
    pairs += [(a, b) for a in ctx.numeric for b in ctx.categorical]
    pairs = pairs[:6]
    if not pairs:
        return None
    import matplotlib.pyplot as plt

    n = len(pairs)
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig, axs = plt.subplots(rows, cols, figsize=(4.4 * cols, 3.4 * rows), squeeze=False)
    df = ctx.df
    for ax, (a, b) in zip(axs.flat, pairs, strict=False):
        if b in ctx.numeric:
            med = df[b].median()
            lo_b, hi_b = df[df[b] <= med], df[df[b] > med]
            if hi_b.empty:  # two levels with the median at the upper one
                lo_b, hi_b = df[df[b] < med], df[df[b] >= med]
            parts = [(lo_b, f"{b} low"), (hi_b, f"{b} high")]
        else:
            parts = [(df[df[b] == v], f"{b}={v}") for v in sorted(df[b].dropna().unique(), key=str)[:6]]
        for k, (part, lab) in enumerate(parts):
            if part.empty:
                continue
            xs, m = _means(part, a, resp, _sampled(ctx, a))
            ax.plot(xs, m, "o" + ("-", "--", ":", "-.")[k % 4], ms=4, label=lab)
        ax.set_xlabel(_label(ctx, a))
        ax.set_ylabel(f"mean {_label(ctx, resp)}")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    for ax in list(axs.flat)[n:]:
        ax.set_visible(False)
    fig.suptitle(f"interactions on {resp} (non-parallel lines: interaction)\n{ctx.title()}", fontsize=9)
    fig.tight_layout()
    return ctx.save(fig, f"{_slug(resp)}_interactions.png")


def _q(name: str) -> str:
    return f'Q("{name}")'


def _anova(ctx, resp):
    """(markdown lines, dict) of the OLS fit and its type-II ANOVA, or a note why not."""
    try:
        import statsmodels.formula.api as smf
        from statsmodels.stats.anova import anova_lm
    except ImportError:
        return [f"statsmodels is not installed ({STATS_INSTALL}): no regression."], None
    terms = [_q(x) for x in ctx.numeric] + [f"C({_q(x)})" for x in ctx.categorical]
    if ctx.replicated:
        terms.append(f"C({_q(_REPLICATE)})")
    if not terms:
        return ["no factor varies: no regression."], None
    df = ctx.df
    npar = 1 + len(ctx.numeric) + sum(df[x].nunique() - 1 for x in ctx.categorical) + (
        df[_REPLICATE].nunique() - 1 if ctx.replicated else 0)
    if len(df) <= npar:
        return [f"{len(df)} ok runs for {npar} model parameters: too few for a regression."], None
    formula = f"{_q(resp)} ~ " + " + ".join(terms)
    fit = smf.ols(formula, data=df).fit()
    an = anova_lm(fit, typ=2)
    shown = re.sub(r'Q\("([^"]+)"\)', r"\1", formula)
    lines = [f"OLS `{shown}` on {int(fit.nobs)} runs: R² = {fit.rsquared:.4f}, "
             f"adjusted R² = {fit.rsquared_adj:.4f}.", "",
             "| term | sum of squares | df | F | p |", "|---|---:|---:|---:|---:|"]
    res = {"formula": formula, "r2": float(fit.rsquared), "r2_adj": float(fit.rsquared_adj), "nobs": int(fit.nobs),
           "anova": {}}
    for term, r in an.iterrows():
        name = re.sub(r'Q\("([^"]+)"\)', r"\1", str(term))
        F = r.get("F", float("nan"))
        p = r.get("PR(>F)", float("nan"))
        lines.append(f"| {name} | {r['sum_sq']:.4g} | {int(r['df'])} | {_fmt(float(F)) if math.isfinite(F) else ''} | "
                     f"{f'{p:.3g}' if math.isfinite(p) else ''} |")
        res["anova"][name] = {"sum_sq": float(r["sum_sq"]), "df": float(r["df"]),
                              "F": None if not math.isfinite(F) else float(F),
                              "p": None if not math.isfinite(p) else float(p)}
    # the interval of the t-test whose p is printed beside it: t(0.975, residual df), not 1.96
    ci = fit.conf_int(alpha=0.05)
    dof = int(round(fit.df_resid))
    lines += ["", f"Coefficients of the numeric factors (per unit of the factor; 95 % interval "
              f"± t(0.975, {dof}) SE, Student t on the {dof} residual degrees of freedom):", ""]
    res["coefficients"] = {}
    for x in ctx.numeric:
        k = _q(x)
        if k in fit.params:
            lo, hi = float(ci.loc[k, 0]), float(ci.loc[k, 1])
            lines.append(f"- {x}: {fit.params[k]:+.4g} ± {(hi - lo) / 2:.2g} (95 %, t), p = {fit.pvalues[k]:.3g}")
            res["coefficients"][x] = {"estimate": float(fit.params[k]), "ci95": [lo, hi], "df_resid": dof,
                                      "p": float(fit.pvalues[k])}
    return lines, res


#: what an unset setting means (the settings' docs, :mod:`truckride.experiments.models`)
_UNSET = {"tire": "the parameter set's tire model", "tire_fx": "on with an enveloping tire",
          "timestep": "chosen per run from the linearised truck"}


def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.4g}"
    return str(v)


def write_report(out, report_dir=None, *, responses=None) -> dict:
    """Write ``report.md`` and its PNG figures for the campaign in folder ``out``.

    Parameters
    ----------
    out : path
        Campaign folder.
    report_dir : path, optional
        Default ``OUT/report``.
    responses : list of str, optional
        Store columns to report (default: the model's main response, ``seat_a_v`` for the truck).

    Returns
    -------
    dict
        ``report`` (the Markdown file), ``figures``, ``responses``, ``counts``, and per response
        the ``ranking`` and ``anova`` results.

    Raises
    ------
    InputError
        No campaign in ``out``, no finished run, an unknown response column, pandas missing.
    """
    from truckride.experiments.runner import load_folder_campaign, status

    out = Path(out)
    campaign = load_folder_campaign(out)
    lock = store.try_lock(out)
    if lock is not None:  # compact only when no campaign is running here
        try:
            store.compact(out)
        finally:
            lock.__exit__(None, None, None)
    _pandas()  # the report needs pandas (and statsmodels for its regression)
    t = read_table(out)
    if t is None or t.num_rows == 0:
        raise InputError(f"folder {str(out)!r} has no finished run to report")
    df_all = t.drop_columns([c for c in ("warnings",) if c in t.column_names]).to_pandas()
    from truckride.experiments.models import get_model

    model = get_model(campaign.model)
    responses = list(responses) if responses else [model.default_response]
    ok = df_all[df_all["status"] == "ok"]
    for r in responses:
        if r not in df_all.columns:
            from truckride.params.paths import nearest

            metrics = [c for c in df_all.columns if c not in campaign.factor_names and df_all[c].dtype.kind == "f"]
            raise InputError(f"unknown response column {r!r}; nearest: {', '.join(nearest(r, metrics))}")
    extra = ()
    if campaign.optimise is not None:
        from truckride.experiments.optimise import parse_optimise

        extra = parse_optimise(campaign).parameters
    rdir = Path(report_dir) if report_dir is not None else out / "report"
    rdir.mkdir(parents=True, exist_ok=True)
    st = status(out)
    lines = [f"# Campaign report: {campaign.name}", ""]
    if campaign.description:
        lines += [campaign.description, ""]
    lines += [f"Model `{campaign.model}`; {st['planned']} planned runs: {st['ok']} ok, {st['failed']} failed, "
              f"{st['unstable']} unstable, {st['pending']} pending. Folder `{out}`; resolved campaign in "
              f"`{store.CAMPAIGN_FILE}`.", "", "## Settings and factors", "",
              "| setting | value |", "|---|---|"]
    for k, v in campaign.fixed.items():
        u = store.unit_of(k, model.settings)
        if v is None:  # an unset setting is chosen per run: say by what, never an empty cell
            lines.append(f"| {k} | unset: {_UNSET.get(k, 'the default')} |")
        else:
            lines.append(f"| {k} | {_fmt(v)}{' ' + u if u else ''} |")
    lines += ["", "| factor | levels |", "|---|---|"]
    for f in campaign.factors:
        lv = ", ".join(_fmt(v) for v in f.levels) if f.levels is not None else (
            f"{f.low:g} … {f.high:g}{' (log)' if f.log else ''}")
        lines.append(f"| {f.name} | {lv} |")
    d = campaign.design
    lines += ["", f"Design `{d.kind}`" + (f", n = {d.n}, seed {d.seed}" if d.n else "")
              + (f", crossed with {', '.join(d.cross)}" if d.cross else "") + "."]
    if extra:
        t_opt = campaign.optimise
        lines += ["", f"Optimisation: `{t_opt.get('objective')}`"
                  + (f" subject to {', '.join(f'`{c}`' for c in t_opt.get('constraints', []))}" if t_opt.get("constraints")
                     else "") + ", over " + ", ".join(f"{f.name} {f.low:g} … {f.high:g}" for f in extra)
                  + " (the best candidate: `optimum.json`)."]
    if st["failures"]:
        lines += ["", "## Failed and unstable runs", "", "| run_id | status | error |", "|---|---|---|"]
        for fl in st["failures"][:50]:
            lines.append(f"| `{fl['run_id']}` | {fl['status']} | {fl['error']} |")
        if len(st["failures"]) > 50:
            lines.append(f"| … | | {len(st['failures']) - 50} more (`truckride experiment status`) |")
    result = {"responses": responses, "counts": {k: st[k] for k in ("ok", "failed", "unstable", "pending")},
              "ranking": {}, "anova": {}}
    for resp in responses:
        okr = ok[np.isfinite(ok[resp].astype(float))] if len(ok) else ok
        lines += ["", f"## {resp}", ""]
        if okr.empty:
            lines.append("No ok run has this response.")
            continue
        ctx = _Ctx(campaign, okr.copy(), rdir, extra)
        u = store.unit_of(resp, model.settings)
        lines.append(f"Over {len(okr)} ok runs: mean {okr[resp].mean():.4g} {u}, lowest {okr[resp].min():.4g}, "
                     f"highest {okr[resp].max():.4g}.")
        fig = _response_vs_factors(ctx, resp)
        if fig:
            lines += ["", "### Response vs each factor", "", f"![{resp} vs factors]({fig})"]
        rows, fig = _ranking(ctx, resp)
        if rows:
            ci = "95 % CI over seeds" if ctx.replicated else "95 % CI over runs (one seed)"
            lines += ["", "### Controller ranking", "", f"Mean of the per-seed means, {ci}; ratio to "
                      f"`{next(f.levels for f in campaign.factors if f.name == 'controller')[0]}`.", "",
                      f"| rank | controller | mean [{u}] | ± 95 % | seeds | ratio |", "|---:|---|---:|---:|---:|---:|"]
            for i, r in enumerate(rows, 1):
                lines.append(f"| {i} | {r[0]} | {r[1]:.4g} | {_fmt(r[2])} | {r[3]} | {r[4]:.3f} |")
            lines += ["", f"![controller ranking]({fig})"]
            result["ranking"][resp] = [{"controller": r[0], "mean": r[1], "ci95": r[2], "n": r[3], "ratio": r[4]}
                                       for r in rows]
        fig = _main_effects(ctx, resp)
        if fig:
            lines += ["", "### Main effects", "", f"![main effects]({fig})"]
        fig = _interactions(ctx, resp)
        if fig:
            lines += ["", "### Interactions", "", f"![interactions]({fig})"]
        alines, ares = _anova(ctx, resp)
        lines += ["", "### Regression and ANOVA", "", *alines]
        if ares:
            result["anova"][resp] = ares
        best = okr.nsmallest(min(5, len(okr)), resp)
        cols = [c for c in [f.name for f in (*campaign.factors, *extra)] if c in best]
        lines += ["", f"### Lowest {resp}", "", "| run_id | " + " | ".join(cols) + f" | {resp} |",
                  "|---|" + "---|" * len(cols) + "---:|"]
        for _, r in best.iterrows():
            lines.append(f"| `{r['run_id']}` | " + " | ".join(_fmt(r[c]) for c in cols) + f" | {r[resp]:.4g} |")
        result.setdefault("figures", []).extend(str(p) for p in ctx.files)
    from truckride._io import atomic_write

    md = rdir / "report.md"
    with atomic_write(md, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    result["report"] = str(md)
    result.setdefault("figures", [])
    from truckride._io import write_manifest

    write_manifest(rdir, [md, *result["figures"]], extra={"kind": "report"})  # last, as every output folder
    return result
