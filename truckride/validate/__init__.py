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

from truckride.validate.core import (
           GROUPS,
           KINDS,
           Check,
           CheckResult,
           Context,
           NotAvailable,
           check,
           registered,
)
from truckride.validate.report import write_report
from truckride.validate.runner import ValidationRun, load_checks, run_checks

__all__ = ["GROUPS", "KINDS", "Check", "CheckResult", "Context", "NotAvailable", "check", "registered", "run_checks",
           "load_checks", "ValidationRun", "write_report"]
