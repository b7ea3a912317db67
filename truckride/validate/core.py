"""The check registry of ``truckride validate``: what a check is, what it returns, how it skips.

A *check* is a function ``fn(ctx) -> CheckResult | list[CheckResult]`` registered with
:func:`check` under one of :data:`GROUPS`.  It compares one quantity of a truckride model with an
independent reference (closed form, analytic model, standard, paper) and says whether the
difference is inside a tolerance that is justified physically (discretisation error, a
standard's printed tolerance, statistical scatter of a finite record), never fitted to the
result.

Statuses
--------
* ``passed`` / ``failed`` — the check ran; ``passed`` is ``True`` / ``False``.
* ``skipped`` — the check could not run because what it needs is not in the code base yet
  (a sub-package still being built, an optional extra not installed): the check raises
  :class:`NotAvailable` with the reason, and the report says ``not available yet: <why>``.
  A skip is never a pass.
* an exception other than :class:`NotAvailable` inside a check is a *failure* (status
  ``failed``, the error in ``details``): a broken model must not look like a missing one.

Kinds (what a pass is worth; :data:`KINDS`)
-------------------------------------------
* ``validation`` — the model against something outside truckride: a closed form of the physics,
  a standard's table or test signal, a published measurement, a thesis statement.
* ``consistency`` — two truckride implementations of the *same* model from the same parameters
  (MuJoCo vs the lumped or modal model assembled from the same links): it catches builder and
  solver bugs, and says nothing about whether the model is right.
* ``not discriminating`` — a row that this model could not have failed: a did-it-run check, or an
  inequality satisfied only because the model's value sits at the end of the reference's scale
  (an allowed exposure of 0 h against "at most 1.5 h").

A check declares the kind of its rows (:func:`check`, default ``validation``); a row may set its
own (``ctx.result(..., kind=...)``).  Every kind can fail and a failure fails the run; only
``validation`` passes are counted as validation in the summary.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from truckride.errors import InputError

__all__ = ["GROUPS", "KINDS", "CheckResult", "NotAvailable", "Check", "Context", "check", "registered", "clear_registry"]

#: Check groups, in report order.
GROUPS = ("frame_modes", "pitch_plane", "driver", "quarter_car", "standards", "road_events", "thesis", "realism",
          "stationarity", "occupant", "configurations")

#: Row kinds, see the module docstring: what a pass is worth.
KINDS = ("validation", "consistency", "not discriminating")


def _check_kind(kind) -> str:
    if kind not in KINDS:
        raise InputError(f"check kind {kind!r} is unknown; allowed: {', '.join(map(repr, KINDS))}")
    return kind


class NotAvailable(Exception):  # noqa: N818 - reads as "raise NotAvailable(why)"
    """Raised by a check that cannot run yet; the message says why (one line)."""


@dataclass
class CheckResult:
    """The outcome of one comparison.

    Attributes
    ----------
    name : str
        What is compared (one line, e.g. ``"bare frame N=10: f1 bending vs Euler–Bernoulli"``).
    group : str
        One of :data:`GROUPS`.
    measured : float, str or None
        The measured value (a relative error, a frequency, a MAC ...); None when skipped.
    tolerance : str
        The acceptance rule, e.g. ``"|error| <= 0.5 %"``, with its justification in ``notes``.
    reference : str
        What ``measured`` is compared with (the reference value and its source).
    passed : bool or None
        True / False when the check ran; None when skipped.
    details : dict
        JSON-able numbers behind the result (both sides of the comparison, arrays as lists).
    figures : list of str
        Figure files, relative to the report folder.
    unit : str
        Unit of ``measured`` (``"%"``, ``"Hz"``, ``"-"`` ...).
    notes : str
        Why the tolerance is what it is; where and why we differ from the reference.
    skip_reason : str
        For a skipped check: what is missing.
    duration_s : float
        Wall time of the check function that produced it [s].
    kind : str or None
        One of :data:`KINDS`; None: the kind its check was registered with (the runner fills it
        in; ``"validation"`` outside a run).
    """

    name: str
    group: str
    measured: float | str | None
    tolerance: str
    reference: str
    passed: bool | None
    details: dict = field(default_factory=dict)
    figures: list = field(default_factory=list)
    unit: str = ""
    notes: str = ""
    skip_reason: str = ""
    duration_s: float = 0.0
    kind: str | None = None

    def __post_init__(self):
        if self.group not in GROUPS:
            raise InputError(f"check group {self.group!r} is unknown; allowed: {', '.join(GROUPS)}")
        if self.kind is not None:
            _check_kind(self.kind)
        if self.passed is not None:
            self.passed = bool(self.passed)
        if isinstance(self.measured, float) and not math.isfinite(self.measured) and self.passed:
            # a NaN never passes a comparison
            self.passed = False

    @property
    def status(self) -> str:
        """``"passed"``, ``"failed"`` or ``"skipped"``."""
        return "skipped" if self.passed is None else "passed" if self.passed else "failed"

    @property
    def row_kind(self) -> str:
        """:attr:`kind`, ``"validation"`` when not set."""
        return self.kind or "validation"

    @property
    def validation_pass(self) -> bool:
        """True for a passed ``validation`` row — the only pass the summary counts as validation."""
        return self.status == "passed" and self.row_kind == "validation"

    def measured_text(self) -> str:
        """``measured`` with its unit, 4 significant digits."""
        if self.measured is None:
            return "—"
        if isinstance(self.measured, float | int):
            return f"{self.measured:.4g} {self.unit}".strip()
        return f"{self.measured} {self.unit}".strip()

    def line(self) -> str:
        """One printable line: status, group/name, measured, tolerance, reference."""
        tag = {"passed": "PASS", "failed": "FAIL", "skipped": "SKIP"}[self.status]
        if self.status == "skipped":
            return f"[{tag}] {self.group}: {self.name} — not available yet: {self.skip_reason}"
        if self.row_kind != "validation":
            tag = f"{tag}, {self.row_kind}"
        return (f"[{tag}] {self.group}: {self.name}: measured {self.measured_text()}; "
                f"tolerance {self.tolerance}; reference {self.reference}")


@dataclass(frozen=True)
class Check:
    """A registered check function."""

    name: str
    group: str
    fn: Callable
    quick: bool
    doc: str
    kind: str = "validation"


_REGISTRY: dict[str, Check] = {}


def check(group: str, name: str, *, quick: bool = False, kind: str = "validation") -> Callable:
    """Register a check function under ``group`` with a unique ``name``.

    ``quick=True``: part of ``truckride validate --quick`` (what CI runs; each such check must
    take seconds, not minutes). ``kind``: one of :data:`KINDS`, the kind of the rows it returns
    unless a row sets its own. The function gets a :class:`Context` (``ctx.quick`` tells it
    which variant to run) and returns one :class:`CheckResult` or a list of them.
    """
    if group not in GROUPS:
        raise InputError(f"check group {group!r} is unknown; allowed: {', '.join(GROUPS)}")
    _check_kind(kind)

    def deco(fn):
        if name in _REGISTRY and _REGISTRY[name].fn is not fn:
            raise InputError(f"check {name!r} is registered twice")
        _REGISTRY[name] = Check(name, group, fn, quick, (fn.__doc__ or "").strip(), kind)
        return fn

    return deco


def registered() -> list[Check]:
    """Registered checks in group order, then registration order."""
    order = {g: i for i, g in enumerate(GROUPS)}
    return sorted(_REGISTRY.values(), key=lambda c: order[c.group])


def clear_registry() -> None:
    """Forget every registered check (for tests of the framework)."""
    _REGISTRY.clear()


class Context:
    """What a check function gets: the run mode and where figures go.

    Parameters
    ----------
    quick : bool
        The ``--quick`` variant: smaller studies, same tolerances.
    out_dir : path or None
        Report folder; figures are written to ``out_dir/figures``.  None: no figures.
    group : str
        Group of the check being run (set by the runner).
    """

    def __init__(self, quick: bool = False, out_dir=None, group: str = GROUPS[0]):
        self.quick = bool(quick)
        self.out_dir = None if out_dir is None else Path(out_dir)
        self.group = group
        self._t0 = time.perf_counter()

    @property
    def figures_enabled(self) -> bool:
        return self.out_dir is not None

    def result(self, name: str, measured, tolerance: str, reference: str, passed, **kw) -> CheckResult:
        """A :class:`CheckResult` in this check's group."""
        if isinstance(measured, int | float) and not isinstance(measured, bool):
            measured = float(measured)
        return CheckResult(name=name, group=self.group, measured=measured, tolerance=tolerance,
                           reference=reference, passed=passed, **kw)

    def figure(self, fig, stem: str) -> list[str]:
        """Save a matplotlib figure as ``figures/<stem>.png`` (atomically); return ``[relpath]``.

        Returns ``[]`` (and only closes the figure) when the run writes no report.
        """
        import matplotlib.pyplot as plt

        from truckride._io import save_figure

        try:
            if self.out_dir is None:
                return []
            folder = self.out_dir / "figures"
            folder.mkdir(parents=True, exist_ok=True)
            save_figure(fig, folder / f"{stem}.png", dpi=90)
            return [f"figures/{stem}.png"]
        finally:
            plt.close(fig)
