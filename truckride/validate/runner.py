"""Run the registered checks and decide the exit status.

Exit rule (``truckride validate``):

* full run: exit 0 only when every check ran **and** passed — a skipped check (something not
  built yet) makes the full run fail, so "the whole report passes" means what it says;
* ``--quick`` (what CI runs): exit 0 when no quick check failed; skipped quick checks are listed
  in the report and on stdout but do not fail CI (CI must stay green while sub-packages land),
  and the checks that only the full run does are listed as "full run only".

What is quick: every consistency check between truckride's own implementations — MuJoCo models
against the analytic/modal models built from the same parameters, the comfort chain against the
standards' tables and test signals, the road generator against ISO 8608 — each in a reduced size
(shorter records, fewer cases) with the *same* tolerances.  The full run adds the larger studies
and the comparisons with the outside world (thesis statements, literature ranges) and with the
as-built models, whose differences are documented model limitations in the report.
"""

from __future__ import annotations

import importlib
import sys
import time
import traceback
from dataclasses import dataclass, field

from truckride.errors import InputError
from truckride.validate.core import GROUPS, KINDS, CheckResult, Context, NotAvailable, registered

__all__ = ["CHECK_MODULES", "ValidationRun", "load_checks", "run_checks"]

#: Modules that register checks (one per group).
CHECK_MODULES = tuple(f"truckride.validate.checks_{g}" for g in GROUPS)


def load_checks() -> None:
    """Import every check module (registration happens at import)."""
    for name in CHECK_MODULES:
        importlib.import_module(name)


@dataclass
class ValidationRun:
    """The results of one ``validate`` run.

    Attributes
    ----------
    results : list of CheckResult
    quick : bool
    not_run : list of (group, name)
        Checks left out by ``--quick`` or by a group filter.
    duration_s : float
        Wall time [s].
    """

    results: list
    quick: bool
    not_run: list = field(default_factory=list)
    duration_s: float = 0.0

    def count(self, status: str, kind: str | None = None) -> int:
        """Rows with ``status``; with ``kind``, only rows of that kind (:data:`~.core.KINDS`)."""
        return sum(r.status == status and (kind is None or r.row_kind == kind) for r in self.results)

    @property
    def ok(self) -> bool:
        """The exit rule of the module docstring."""
        if self.count("failed"):
            return False
        return self.quick or self.count("skipped") == 0

    def summary(self) -> str:
        mode = "quick" if self.quick else "full"
        verdict = "PASSED" if self.ok else "FAILED"
        why = ""
        if not self.ok and not self.count("failed"):
            why = " (full run: skipped checks count as not passed)"
        # only validation passes are counted as passes; the other kinds are named apart (core: Kinds)
        extra = [f"{n} {k} passes" if k == "consistency" else f"{n} {k}"
                 for k in KINDS[1:] if (n := self.count("passed", k))]
        apart = f" (+ {', '.join(extra)}: not counted as validation)" if extra else ""
        return (f"validate ({mode}): {verdict}{why} — {self.count('passed', 'validation')} validation passes{apart}, "
                f"{self.count('failed')} failed, {self.count('skipped')} skipped, {len(self.not_run)} not run, "
                f"{self.duration_s:.1f} s")


def _as_list(out) -> list:
    if isinstance(out, CheckResult):
        return [out]
    if isinstance(out, list | tuple) and out and all(isinstance(r, CheckResult) for r in out):
        return list(out)
    raise TypeError(f"a check must return a CheckResult or a non-empty list of them, got {type(out).__name__}")


def run_checks(*, quick: bool = False, out_dir=None, groups=None, progress=None, checks=None,
               step=None) -> ValidationRun:
    """Run the registered checks.

    Parameters
    ----------
    quick : bool
        Run only the checks registered with ``quick=True``, in their quick variant.
    out_dir : path, optional
        Report folder (figures go to ``out_dir/figures``); None: no figures.
    groups : iterable of str, optional
        Only these groups (default all).
    progress : callable, optional
        Called with each result's :meth:`CheckResult.line` as it is produced (e.g. print to stderr).
    step : callable, optional
        Called as ``step(group, done, total)`` before each check that runs (``done`` of the
        group's ``total`` checks finished) and once more when the group's last one has (the
        CLI's progress bar per check group).
    checks : list of Check, optional
        Run these instead of the registered ones (tests of the framework).

    Returns
    -------
    ValidationRun
    """
    if checks is None:
        load_checks()
        checks = registered()
    groups = tuple(GROUPS if groups is None else groups)
    for g in groups:
        if g not in GROUPS:
            raise InputError(f"check group {g!r} is unknown; allowed: {', '.join(GROUPS)}")
    t0 = time.perf_counter()
    results, not_run = [], []
    runs = [c for c in checks if c.group in groups and not (quick and not c.quick)]
    per_group = {g: sum(c.group == g for c in runs) for g in {c.group for c in runs}}
    done = dict.fromkeys(per_group, 0)
    for c in checks:
        if c.group not in groups or (quick and not c.quick):
            not_run.append((c.group, c.name))
            continue
        if step is not None:
            step(c.group, done[c.group], per_group[c.group])
        ctx = Context(quick=quick, out_dir=out_dir, group=c.group)
        t1 = time.perf_counter()
        try:
            out = _as_list(c.fn(ctx))
        except NotAvailable as exc:
            out = [CheckResult(c.name, c.group, None, "", "", None, skip_reason=str(exc).splitlines()[0])]
        except Exception as exc:  # a broken check or model is a failure, never a skip
            tb = traceback.format_exception(exc)
            out = [CheckResult(c.name, c.group, f"error: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}",
                               "runs without error", "—", False, details={"traceback": "".join(tb[-6:])})]
        dt = time.perf_counter() - t1
        for r in out:
            r.duration_s = dt / len(out)
            if r.kind is None:
                r.kind = c.kind
            results.append(r)
            if progress is not None:
                progress(r.line())
        done[c.group] += 1
        if step is not None and done[c.group] == per_group[c.group]:
            step(c.group, done[c.group], per_group[c.group])
    return ValidationRun(results=results, quick=quick, not_run=not_run, duration_s=time.perf_counter() - t0)


def _stderr(line: str) -> None:
    print(line, file=sys.stderr, flush=True)
