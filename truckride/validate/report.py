"""Write the validation report: ``index.md`` (tables, figures) and ``results.json``.

Both files are written atomically (:mod:`truckride._io`); figures were already written by the
checks into ``figures/``.  The Markdown renders on GitHub and in any Markdown viewer; the JSON
holds every number of every check for scripts.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import math
import platform
import subprocess
from pathlib import Path

import numpy as np

from truckride._io import atomic_write, write_json
from truckride.errors import InputError
from truckride.validate.core import GROUPS, KINDS
from truckride.validate.runner import ValidationRun

__all__ = ["GROUP_TITLES", "jsonable", "run_metadata", "results_dict", "write_report", "markdown"]

GROUP_TITLES = {
    "frame_modes": "1. Frame modes — segmented MuJoCo frame vs analytic free-free beam and FE beam",
    "pitch_plane": "2. Pitch-plane ride — MuJoCo truck vs pitch-plane modal model",
    "driver": "3. Driver — MuJoCo seated driver vs linear 7-DOF model vs ISO 5982-style ranges",
    "quarter_car": "4. Quarter car — MuJoCo vs analytic, passive and controlled; invariant points",
    "standards": "5. Standards — ISO 2631-1 / ISO 8041-1 weightings and test signals, ISO 8608 roads",
    "road_events": "6. Road events — obstacles, ISO 2631-5:2004 shocks, enveloping tire",
    "thesis": "7. Thesis results — side by side with ours",
    "realism": "8. Realism — the realistic truck vs published measurements of real trucks",
    "stationarity": "9. Stationarity — 10 s window r.m.s. of every acceleration channel over long drives",
    "occupant": "10. Occupant — multibody seated occupant: MuJoCo vs its linear twin vs ISO 5982",
    "configurations": "11. Configurations — multi-axle rigids, bogies and tractor–semitrailers vs their statics",
}


def jsonable(v):
    """Numbers, arrays and containers as plain JSON (NaN → None, ±inf → "inf"/"-inf")."""
    if isinstance(v, dict):
        return {str(k): jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [jsonable(x) for x in v]
    if isinstance(v, np.ndarray):
        return jsonable(v.tolist())
    if isinstance(v, np.bool_ | bool):
        return bool(v)
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, float | np.floating):
        x = float(v)
        if math.isnan(x):
            return None
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return x
    if v is None or isinstance(v, str | int):
        return v
    return str(v)


def _git_commit() -> str | None:
    """``git describe --always --dirty`` of the package's checkout; ``$TRUCKRIDE_GIT_COMMIT`` overrides it
    (a report generated from an exported tree, e.g. ``git archive HEAD``, names its commit that way)."""
    import os

    if os.environ.get("TRUCKRIDE_GIT_COMMIT"):
        return os.environ["TRUCKRIDE_GIT_COMMIT"]
    try:
        # --dirty: a report made from a working tree with uncommitted changes says so
        out = subprocess.run(["git", "describe", "--always", "--dirty"], capture_output=True, text=True, timeout=5,
                             cwd=Path(__file__).resolve().parent)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None if out.returncode == 0 else None


def run_metadata(run: ValidationRun) -> dict:
    """When, with what and how long."""
    import scipy

    from truckride import __version__

    try:
        import mujoco

        mj = mujoco.__version__
    except ImportError:  # pragma: no cover - mujoco is a dependency
        mj = None
    return {
        "generated_utc": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC"),
        "truckride": __version__, "git_commit": _git_commit(), "mode": "quick" if run.quick else "full",
        "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__, "mujoco": mj,
        "machine": f"{platform.machine()}, {platform.system()}", "duration_s": round(run.duration_s, 2),
    }


def results_dict(run: ValidationRun, meta: dict | None = None) -> dict:
    """Everything of a run as a JSON-able dict (the content of ``results.json``)."""
    return jsonable({
        "meta": meta or run_metadata(run),
        "ok": run.ok,
        "exit_rule": ("quick: exit 0 when no check failed (skips listed); full: exit 0 only when every "
                      "check ran and passed"),
        "counts": {s: run.count(s) for s in ("passed", "failed", "skipped")} | {"not_run": len(run.not_run)},
        # what a pass is worth (truckride.validate.core, "Kinds"): only validation passes validate
        "counts_by_kind": {k: {s: run.count(s, k) for s in ("passed", "failed", "skipped")} for k in KINDS},
        "results": [dataclasses.asdict(r) | {"status": r.status, "kind": r.row_kind} for r in run.results],
        "not_run": [{"group": g, "name": n} for g, n in run.not_run],
    })


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown(run: ValidationRun, meta: dict) -> str:
    """The report as Markdown."""
    icon = {"passed": "✅ pass", "failed": "❌ FAIL", "skipped": "⏭ skipped"}
    out = ["# truckride validation report", ""]
    out.append(f"**{run.summary()}**")
    out.append("")
    out.append(f"Generated {meta['generated_utc']} by `truckride validate{' --quick' if run.quick else ''}` "
               f"(truckride {meta['truckride']}, commit {meta['git_commit'] or 'unknown'}; Python {meta['python']}, "
               f"numpy {meta['numpy']}, scipy {meta['scipy']}, MuJoCo {meta['mujoco']}; {meta['machine']}).")
    out.append("")
    # no time estimates here: the run's own duration is in the summary line above
    out.append("Regenerate with `truckride validate --out docs/validation` (full run) "
               "or `truckride validate --quick` (the CI subset). Exit rule: the full run exits 0 only "
               "when every check ran and passed (a skipped check is *not* a pass); `--quick` exits 0 when no "
               "quick check failed and lists the skips. Every number is also in `results.json`.")
    out.append("")
    out.append("Kind of each row: **validation** — the model against something outside truckride (closed form, "
               "standard, measurement, thesis); **consistency** — two truckride implementations of the same model "
               "from the same parameters (catches builder and solver bugs, validates nothing); **not "
               "discriminating** — a row this model could not have failed (a did-it-run check, or an inequality "
               "met only because the model's value is at the end of the reference's scale). Only validation passes "
               "are counted as validation; a failure of any kind fails the run.")
    out.append("")
    out.append("| group | validation passed | consistency passed | not discriminating | failed | skipped |")
    out.append("|---|---|---|---|---|---|")
    for g in GROUPS:
        rs = [r for r in run.results if r.group == g]
        npass = {k: sum(r.status == "passed" and r.row_kind == k for r in rs) for k in KINDS}
        out.append(f"| {g} | {npass['validation']} | {npass['consistency']} | {npass['not discriminating']} | "
                   f"{sum(r.status == 'failed' for r in rs)} | {sum(r.status == 'skipped' for r in rs)} |")
    out.append("")
    for g in GROUPS:
        rs = [r for r in run.results if r.group == g]
        skipped_here = [n for gg, n in run.not_run if gg == g]
        if not rs and not skipped_here:
            continue
        out.append(f"## {GROUP_TITLES[g]}")
        out.append("")
        if rs:
            out.append("| check | kind | measured | tolerance | reference | status |")
            out.append("|---|---|---|---|---|---|")
            for r in rs:
                if r.status == "skipped":
                    out.append(f"| {_cell(r.name)} | {r.row_kind} | — | — | — | {icon['skipped']}: not available "
                               f"yet: {_cell(r.skip_reason)} |")
                else:
                    status = icon[r.status]
                    if r.status == "passed" and r.row_kind == "not discriminating":
                        status = "➖ not counted"
                    out.append(f"| {_cell(r.name)} | {r.row_kind} | {_cell(r.measured_text())} | "
                               f"{_cell(r.tolerance)} | {_cell(r.reference)} | {status} |")
            out.append("")
        seen_notes, seen_figs = set(), set()
        for r in rs:
            if r.notes and r.notes not in seen_notes:
                seen_notes.add(r.notes)
                out.append(f"- **{r.name}** — {r.notes}")
        if seen_notes:
            out.append("")
        for r in rs:
            for fig in r.figures:
                if fig not in seen_figs:
                    seen_figs.add(fig)
                    out.append(f"![{_cell(r.name)}]({fig})")
                    out.append("")
        if skipped_here:
            out.append("Not run in this mode (full run only): " + "; ".join(f"`{n}`" for n in skipped_here) + ".")
            out.append("")
    failed = [r for r in run.results if r.status == "failed"]
    if failed:
        out.append("## Failures")
        out.append("")
        for r in failed:
            out.append(f"- {r.line()}")
            tb = r.details.get("traceback") if isinstance(r.details, dict) else None
            if tb:
                out.append("")
                out.append("```")
                out.append(tb.rstrip())
                out.append("```")
        out.append("")
    return "\n".join(out).rstrip() + "\n"


def write_report(run: ValidationRun, out_dir) -> dict:
    """Write ``index.md`` and ``results.json`` into ``out_dir`` (must exist); return the JSON dict."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise InputError(f"report folder {str(out_dir)!r} does not exist")
    meta = run_metadata(run)
    data = results_dict(run, meta)
    write_json(out_dir / "results.json", data)
    with atomic_write(out_dir / "index.md", "w", encoding="utf-8") as fh:
        fh.write(markdown(run, meta))
    return data
