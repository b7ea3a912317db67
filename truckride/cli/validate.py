"""``truckride validate``: every cross-check of the MuJoCo models against the reduced models and standards.

Examples::

    truckride validate --quick                 # the CI subset (< 2 min), report in report/
    truckride validate --out docs/validation   # the full report committed with the code
    truckride validate --quick --group standards --json

Exit status: 0 when the run passed (full: every check ran and passed; ``--quick``: no check
failed, skips listed), 1 when it did not, 2 on bad input.
"""

from __future__ import annotations

import re
import sys

from truckride.cli._common import add_output_flags, emit, output_folder, progress_enabled

__all__ = ["register", "run"]


def register(subparsers) -> None:
    from truckride.validate.core import GROUPS

    p = subparsers.add_parser(
        "validate", help="cross-check the MuJoCo truck against the modal models and the standards; write a report",
        description="Run every comparison between the MuJoCo models, the analytic/modal reduced models and the "
        "standards (frame modes, pitch-plane ride, driver, quarter car, ISO 2631/8041/8608, thesis results); print "
        "measured value, tolerance, reference and pass/fail of each, and write OUT/index.md, OUT/results.json and "
        "OUT/figures/*.png. Exit 0 only when the run passed: full run = every check ran and passed (skipped = not "
        "passed); --quick = no check failed (skips are listed).")
    p.add_argument("--quick", action="store_true", help="only the quick checks (what CI runs; < 2 min on 2 cores)")
    p.add_argument("--out", default="report", metavar="DIR", help="report folder (created if missing; default report/)")
    p.add_argument("--group", action="append", choices=GROUPS, metavar="GROUP",
                   help=f"only this group (repeatable): {', '.join(GROUPS)}")
    p.add_argument("--no-report", action="store_true", help="print the results only, write no files")
    add_output_flags(p, plot=False)
    output_folder(p, "out")
    p.set_defaults(func=run)


_NOT_COUNTED = re.compile(r"^\[SKIP\] (?P<row>.*?) — not available yet: NOT COUNTED \((?P<why>[^)]*)\): (?P<rest>.*)$")
_SKIP = " — not available yet: "


def clean_line(line: str) -> str:
    """A check's result line as the command prints it: a row reported but not counted reads
    ``[NOT COUNTED] group: name (why) — measured ... is within ...``, a check that could not run
    ``[SKIP] group: name — not run: why`` (the rows themselves are the checks', unchanged)."""
    m = _NOT_COUNTED.match(line)
    if m:
        return f"[NOT COUNTED] {m['row']} ({m['why']}) — {m['rest']}"
    if line.startswith("[SKIP] ") and _SKIP in line:
        row, _, why = line.partition(_SKIP)
        return f"{row} — not run: {why}"
    return line


def run(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import time

    from truckride._io import begin_output_folder, write_manifest
    from truckride.validate.report import results_dict, write_report
    from truckride.validate.runner import run_checks

    out = None
    started = time.time()
    if not args.no_report:
        out = begin_output_folder(args.out)  # checked before the work by cli._common.check_outputs
    bars, step = {}, None
    if progress_enabled(args):  # a bar per check group, on a terminal only, never with --json
        from tqdm import tqdm

        def step(group, done, total):
            if group not in bars:
                for b in bars.values():
                    b.close()
                bars[group] = tqdm(total=total, desc=group, unit="check", leave=False, file=sys.stderr)
            bars[group].update(done - bars[group].n)

    def progress(line):
        # a result is the command's output (stdout), printed as it comes; stderr holds only the bar
        if bars:
            from tqdm import tqdm

            tqdm.write(clean_line(line), file=sys.stdout)  # above the bar
        else:
            print(clean_line(line), file=sys.stdout, flush=True)

    try:
        vr = run_checks(quick=args.quick, out_dir=out, groups=args.group, progress=None if args.json else progress,
                        step=step)
    finally:
        for b in bars.values():
            b.close()
    data = write_report(vr, out) if out is not None else results_dict(vr)
    lines = []  # without --json the result lines were already printed (stdout) as the checks ran
    if vr.not_run:
        lines.append(f"not run ({'full run only' if args.quick else 'group filter'}): {len(vr.not_run)} check(s), "
                     "listed in the report")
    lines.append(vr.summary())
    if out is not None:
        written = [f for f in sorted(out.rglob("*")) if f.is_file() and not f.name.startswith(".")
                   and f.name != "manifest.json" and f.stat().st_mtime >= started - 1]
        write_manifest(out, written, extra={"passed": bool(vr.ok)})
        lines.append(f"report: {out / 'index.md'} and {out / 'results.json'}")
    emit(args, data, "\n".join(lines))
    return 0 if vr.ok else 1
