"""``truckride experiment``: campaigns of drives — run, status, table, report, optimise.

Examples::

    truckride experiment run examples/campaign_quick.toml --out out/quick --workers 2
    truckride experiment run examples/campaign_quick.toml --out out/quick --engine serial
    truckride experiment run campaign.toml --out out/big --backend ray --address 10.0.0.5:6379
    truckride experiment status out/quick --json
    truckride experiment table out/quick --csv out/quick/table.csv
    truckride experiment report out/quick
    truckride experiment optimise examples/optimise_quarter_car.toml --out out/opt

The campaign file format, the result store and the report are described in ``docs/experiments.md``
and :mod:`truckride.experiments`. Running again in the same folder skips the finished runs.
"""

from __future__ import annotations

import math
import sys

__all__ = ["register"]


def register(subparsers) -> None:
    from truckride.cli._common import Parser, add_output_flags, positive_int

    p = subparsers.add_parser(
        "experiment", help="campaigns of drives: run (local pool or Ray), status, table, report, optimise",
        description="Declarative campaigns (TOML: [experiment], [factors], [design], [optimise]) of MuJoCo truck "
        "drives, spectral quarter-car runs or thesis rig runs; a resumable Parquet result store; reports.")
    sub = p.add_subparsers(dest="_experiment", metavar="ACTION", parser_class=Parser)
    sub.required = True

    def backend_flags(q):
        q.add_argument("--workers", type=positive_int, default=None,
                       help="worker processes (local) or CPUs of a local Ray (default: the cores; 1 = this process)")
        q.add_argument("--backend", default="local", help="local (process pool, default) or ray")
        q.add_argument("--address", default=None, help="Ray cluster address HOST:PORT, ray://HOST:PORT or auto "
                       "(default: start a local Ray)")
        q.add_argument("--quiet", action="store_true", help="no progress bar")
        q.add_argument("--force", action="store_true", help="replace another campaign in --out (its rows are kept)")
        q.add_argument("--retry-failed", action="store_true", help="run the runs recorded as failed again")

    r = sub.add_parser("run", help="run a campaign (resumable: finished runs are skipped)",
                       description="Run every run of the campaign that is not finished in --out.")
    r.add_argument("spec", metavar="SPEC.toml", help="campaign file")
    r.add_argument("--out", required=True, metavar="DIR", help="campaign folder (result store)")
    backend_flags(r)
    r.add_argument("--engine", default="batch",
                   help="batch (default): truck runs that share a model (all but road, seed, speed; passive runs "
                   "also across parameter values) step together on the batch engine, rows equal to serial; "
                   "serial: every run on its own")
    r.add_argument("--threads", type=positive_int, default=None,
                   help="MuJoCo threads of a batch group (default: the cores / --workers; 1 on Ray)")
    r.add_argument("--signals", action="store_true", help="also write each run's signals (signals/RUN_ID.npz)")
    r.add_argument("--yes", action="store_true", help="allow a design of more than 100000 runs")
    add_output_flags(r, plot=False)
    r.set_defaults(func=run_cmd)

    s = sub.add_parser("status", help="counts of done / failed / unstable / pending runs, and the failures")
    s.add_argument("dir", metavar="DIR")
    add_output_flags(s, plot=False)
    s.set_defaults(func=status_cmd)

    t = sub.add_parser("table", help="print the result table or export it (--csv)")
    t.add_argument("dir", metavar="DIR")
    t.add_argument("--csv", metavar="FILE", help="write every column of every row to this CSV file")
    t.add_argument("--columns", nargs="+", metavar="COL", help="columns to print (default: factors, status and "
                   "the model's main responses)")
    t.add_argument("--all", action="store_true", help="also rows of runs not in the current campaign")
    add_output_flags(t, plot=False)
    t.set_defaults(func=table_cmd)

    rp = sub.add_parser("report", help="Markdown + PNG report: response vs factors, controller ranking, effects, ANOVA")
    rp.add_argument("dir", metavar="DIR")
    rp.add_argument("--out", metavar="REPORT_DIR", default=None, help="report folder (default DIR/report)")
    rp.add_argument("--response", nargs="+", metavar="COL", default=None,
                    help="store columns to report (default: the model's main response, seat_a_v for the truck)")
    add_output_flags(rp, plot=False)
    rp.set_defaults(func=report_cmd)

    o = sub.add_parser("optimise", help="optimise the [optimise] table of a campaign on the simulator (resumable)")
    o.add_argument("spec", metavar="SPEC.toml")
    o.add_argument("--out", required=True, metavar="DIR")
    backend_flags(o)
    add_output_flags(o, plot=False)
    o.set_defaults(func=optimise_cmd)


def _emit(args, result, text):
    from truckride.cli._common import emit

    emit(args, _jsonable(result), text)


def _jsonable(v):
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    return v


def _quiet(args):
    return args.quiet or getattr(args, "json", False) or not sys.stderr.isatty()


def run_cmd(args) -> dict:
    from truckride.experiments import run_campaign

    res = run_campaign(args.spec, args.out, workers=args.workers, backend=args.backend, address=args.address,
                       signals=args.signals, quiet=_quiet(args), yes=args.yes, force=args.force,
                       retry_failed=args.retry_failed, engine=args.engine, threads=args.threads)
    text = (f"campaign {res['name']!r}: {res['planned']} runs: {res['ok']} ok, {res['failed']} failed, "
            f"{res['unstable']} unstable; ran {res['ran']} now ({res['skipped']} finished before) in "
            f"{res['wall_s']:.1f} s on {res['backend']} with {res['workers']} worker(s), {res['engine']} engine "
            f"({res['threads']} thread(s) a batch) -> {res['out']}")
    _emit(args, res, text)
    return res


def status_cmd(args) -> dict:
    from truckride.experiments import status

    st = status(args.dir)
    lines = [f"campaign {st['name']!r} ({st['model']}) in {st['out']}: {st['planned']} planned, {st['ok']} ok, "
             f"{st['failed']} failed, {st['unstable']} unstable, {st['pending']} pending"
             + (f", {st['other']} rows of other campaigns" if st["other"] else "")
             + (" (running now)" if st["running"] else "")]
    for f in st["failures"][:20]:
        lines.append(f"  {f['run_id']} {f['status']}: {f['error']}")
    if len(st["failures"]) > 20:
        lines.append(f"  ... {len(st['failures']) - 20} more (--json lists all)")
    _emit(args, st, "\n".join(lines))
    return st


def _fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def table_cmd(args) -> dict:
    from truckride.errors import InputError
    from truckride.experiments.models import get_model
    from truckride.experiments.report import read_table
    from truckride.experiments.runner import load_folder_campaign

    c = load_folder_campaign(args.dir)
    if args.csv is not None:
        from pathlib import Path

        parent = Path(args.csv).parent if str(Path(args.csv).parent) else Path(".")
        if not parent.is_dir():
            raise InputError(f"output folder {str(parent)!r} for the CSV does not exist")
        if Path(args.csv).is_dir():
            raise InputError(f"--csv {args.csv!r} is a folder; allowed: a file name (FILE.csv)")
    t = read_table(args.dir, all_rows=args.all)
    if t is None:
        raise InputError(f"folder {args.dir!r} has no finished run yet")
    cols = t.column_names
    if args.columns:
        bad = [k for k in args.columns if k not in cols]
        if bad:
            from truckride.params.paths import nearest

            raise InputError(f"unknown column {bad[0]!r}; nearest: {', '.join(nearest(bad[0], cols))}")
        show = list(args.columns)
    else:
        model = get_model(c.model)
        opt = []
        if c.optimise is not None:
            from truckride.experiments.optimise import parse_optimise

            opt = ["opt_eval", *[f.name for f in parse_optimise(c).parameters]]
        show = ["run_id", *[f for f in c.factor_names if f in cols], *[k for k in opt if k in cols], "status",
                *[m for m in model.responses[:3] if m in cols]]
    result = {"rows": t.num_rows, "columns": cols}
    if args.csv is not None:
        _write_csv(t, args.csv)
        result["csv"] = args.csv
    rows = t.select(show).to_pylist()
    if args.json:
        result["table"] = rows
    widths = [max(len(k), *(len(_fmt(r[k])) for r in rows)) for k in show]
    lines = ["  ".join(k.ljust(w) for k, w in zip(show, widths, strict=True))]
    for r in rows:
        lines.append("  ".join(_fmt(r[k]).ljust(w) for k, w in zip(show, widths, strict=True)))
    if args.csv is not None:
        lines.append(f"wrote {t.num_rows} rows x {len(cols)} columns to {args.csv}")
    _emit(args, result, "\n".join(lines))
    return result


def _write_csv(t, path):
    import pyarrow as pa
    import pyarrow.csv as pacsv

    from truckride._io import atomic_write

    cols = {}
    for name in t.column_names:
        col = t.column(name)
        if pa.types.is_list(col.type):
            col = pa.array(["; ".join(v or []) for v in col.to_pylist()], type=pa.string())
        cols[name] = col
    try:
        with atomic_write(path, "wb") as fh:
            pacsv.write_csv(pa.table(cols), fh)
    except OSError as exc:  # the OS names our temporary file; the user gave only the CSV's name
        from truckride.errors import InputError

        raise InputError(f"cannot write --csv {str(path)!r}: {exc.strerror or type(exc).__name__}") from None


def report_cmd(args) -> dict:
    from truckride.experiments import write_report

    res = write_report(args.dir, args.out, responses=args.response)
    lines = [f"wrote {res['report']} with {len(res['figures'])} figures"]
    for resp, rank in res["ranking"].items():
        lines.append(f"controller ranking by {resp}: " + ", ".join(f"{r['controller']} {r['mean']:.3f}" for r in rank))
    for resp, a in res["anova"].items():
        lines.append(f"{resp}: OLS R^2 = {a['r2']:.3f} on {a['nobs']} runs")
    _emit(args, res, "\n".join(lines))
    return res


def optimise_cmd(args) -> dict:
    from truckride.experiments import optimise

    res = optimise(args.spec, args.out, workers=args.workers, backend=args.backend, address=args.address,
                   quiet=_quiet(args), force=args.force, retry_failed=args.retry_failed)
    b = res["best"]
    pars = ", ".join(f"{k} = {v:.6g}" for k, v in b["parameters"].items())
    obj = "failed" if b["objective"] is None else f"{b['objective']:.6g}"
    text = (f"{res['method']} on {res['model']}: {res['objective']} over {res['conditions']} condition(s), "
            f"{res['evaluations']} evaluations ({res['runs']} runs) in {res['wall_s']:.1f} s\n"
            f"best: {pars} -> {obj}" + ("" if b["feasible"] else " (constraints violated)")
            + "".join(f"\n  {k}: {'ok' if v <= 0 else f'violated by {100 * v:.1f} %'}" for k, v in b["constraints"].items())
            + f"\nwrote {', '.join(res['files'])}")
    _emit(args, res, text)
    return res
