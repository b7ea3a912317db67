"""CI gate: ``truckride validate --quick`` passes (exit 0) and writes its report.

Every quick check compares a truckride model with an independent reference at a physically
justified tolerance (see each check's notes in the report); this test fails when any of them
fails, or when a check crashes. The full run (literature and as-built comparisons, larger studies)
is the slow test below.
"""

import json

import pytest

from truckride.cli import main
from truckride.validate.core import GROUPS


def test_validate_quick_passes(tmp_path, capsys):
    rc = main(["validate", "--quick", "--out", str(tmp_path)])
    data = json.loads((tmp_path / "results.json").read_text())
    failed = [r["name"] for r in data["results"] if r["status"] == "failed"]
    assert rc == 0 and not failed, failed
    assert data["meta"]["mode"] == "quick"
    assert (tmp_path / "index.md").is_file()
    # every group with quick checks contributes checks that ran (the thesis and realism comparisons
    # with the literature are full-run only); a skip is listed, never counted as a pass
    ran = {r["group"] for r in data["results"] if r["status"] == "passed"}
    assert ran == set(GROUPS) - {"thesis", "realism"}
    for r in data["results"]:
        for fig in r["figures"]:
            assert (tmp_path / fig).stat().st_size > 1000
    assert "validate (quick): PASSED" in capsys.readouterr().out


@pytest.mark.slow
def test_validate_full_runs_without_crashing(tmp_path):
    """The full report: every check runs (failures must be physics, documented, not crashes)."""
    # exit 1 allowed: some comparisons document known model differences
    assert main(["validate", "--out", str(tmp_path)]) in (0, 1)
    data = json.loads((tmp_path / "results.json").read_text())
    assert data["meta"]["mode"] == "full"
    crashed = [r["name"] for r in data["results"] if "traceback" in r["details"]]
    assert not crashed, crashed
    assert {r["group"] for r in data["results"]} == set(GROUPS)
    assert all(r["notes"] for r in data["results"] if r["status"] == "failed")  # every failure explained
    # the shipped trucks' responses are stationary: every row of the stationarity group passes
    stat = [r for r in data["results"] if r["group"] == "stationarity"]
    assert stat and all(r["status"] == "passed" for r in stat), [(r["name"], r["status"]) for r in stat
                                                                 if r["status"] != "passed"]
