"""``truckride validate``: cross-checks of the MuJoCo models against the modal models and the standards.

A small registry of checks (:mod:`.core`), a runner with a ``quick`` mode (:mod:`.runner`) and a
report writer (:mod:`.report`: ``index.md`` with tables and PNG figures, ``results.json``). The
checks live in one module per group: ``checks_frame_modes``, ``checks_pitch_plane``,
``checks_driver``, ``checks_quarter_car``, ``checks_standards``, ``checks_road_events``,
``checks_thesis``, ``checks_realism``.

>>> from truckride.validate import run_checks
>>> run = run_checks(quick=True, groups=["standards"])   # doctest: +SKIP
>>> run.ok                                                # doctest: +SKIP
True
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): the checks and the report
# (numpy, matplotlib) load when a run asks for them
_EXPORTS = {
    "core": ("GROUPS", "KINDS", "Check", "CheckResult", "Context", "NotAvailable", "check", "registered"),
    "report": ("write_report",),
    "runner": ("ValidationRun", "load_checks", "run_checks"),
}

__all__ = ["GROUPS", "KINDS", "Check", "CheckResult", "Context", "NotAvailable", "check", "registered", "run_checks",
           "load_checks", "ValidationRun", "write_report"]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
