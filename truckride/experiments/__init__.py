"""Scripted drive-over-road experiments: campaigns, a resumable result store, local pool and Ray, reports, optimisation.

Data path::

    campaign (TOML or dict) ──spec──▶ run specs (run_id = hash) ──runner──▶ execute_job() per run or group
        (local process pool | Ray | this process) ──store──▶ OUT/results/*.parquet ──▶ table, report, optimise

========================================  ==============================================================
:func:`load_campaign`,                    parse and validate a campaign; :meth:`Campaign.runs` resolves it
:func:`campaign_from_dict`                (:mod:`~truckride.experiments.spec`)
:func:`run_campaign`                      run it in a folder, resumable (:mod:`~truckride.experiments.runner`)
:func:`status`, :func:`read_table`        what a folder holds
:func:`write_report`                      Markdown + PNG report (:mod:`~truckride.experiments.report`)
:func:`optimise`                          optimisation on the simulator (:mod:`~truckride.experiments.optimise`)
:mod:`~truckride.experiments.drive`       one truck drive, as ``truckride drive`` runs it
:mod:`~truckride.experiments.batching`    truck runs sharing a model on the batch engine (``--engine batch``)
========================================  ==============================================================

>>> from truckride.experiments import campaign_from_dict
>>> c = campaign_from_dict({"experiment": {"model": "quarter_car"},
...                         "factors": {"speed": [40, 80], "damping": [1000.0, 2000.0]}})
>>> len(c.runs())
4
"""

from truckride.experiments.runner import default_workers, run_campaign, status
from truckride.experiments.spec import (
    Campaign,
    Design,
    Factor,
    RunSpec,
    campaign_from_dict,
    load_campaign,
)

__all__ = ["Campaign", "Design", "Factor", "RunSpec", "campaign_from_dict", "load_campaign", "run_campaign",
           "status", "default_workers", "read_table", "write_report", "optimise"]


def read_table(out, *, all_rows: bool = False):
    """The result table of a campaign folder (pyarrow Table; one row per run of the current plan,
    or every stored row with ``all_rows``). See :func:`truckride.experiments.report.read_table`."""
    from truckride.experiments.report import read_table as _rt

    return _rt(out, all_rows=all_rows)


def write_report(out, report_dir=None, **kw):
    """Markdown + PNG report of a campaign folder (:func:`truckride.experiments.report.write_report`)."""
    from truckride.experiments.report import write_report as _wr

    return _wr(out, report_dir, **kw)


# imported here, not lazily: importing the submodule ``optimise`` binds the package's attribute of the
# same name to the module, so a lazy wrapper (or ``experiments.optimise(...)``) broke once anything
# had imported truckride.experiments.optimise (the report does); bound after it, the name is the function
from truckride.experiments.optimise import optimise  # noqa: E402
