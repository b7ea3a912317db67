"""A campaign whose factor is the vehicle (issue 23 §7): ``params = ["realistic", "rigid-6x4",
"tractor-semitrailer"]`` runs every set, keeps each set's own corner columns, reports, and its row of a
vehicle of several units equals ``truckride drive --json`` of that vehicle."""

from __future__ import annotations

import json

import pytest

from truckride.cli import main
from truckride.experiments import campaign_from_dict, read_table, run_campaign, write_report
from truckride.truck.builder import corner_names

SETS = ["realistic", "rigid-6x4", "tractor-semitrailer"]
SETTINGS = {"duration": 1.5, "run_in": 0.5, "road": "C", "seed": 1, "speed": 60}


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("vehicles") / "c"
    c = campaign_from_dict({"experiment": {"name": "vehicles", **SETTINGS}, "factors": {"params": SETS}})
    run_campaign(c, out, workers=1, quiet=True)
    return out


def test_every_vehicle_runs_with_its_own_corners(folder):
    from truckride.params import load_params

    rows = {r["params"]: r for r in read_table(folder).to_pylist()}
    assert sorted(rows) == sorted(SETS)
    for name, r in rows.items():
        assert r["status"] == "ok", (name, r.get("error"))
        corners = corner_names(load_params(name))
        for c in corners:
            assert r[f"tire_{c}_dlc"] is not None and 0 < r[f"tire_{c}_dlc"] < 0.5
        assert r["tire_dlc_max"] == max(r[f"tire_{c}_dlc"] for c in corners)
        assert 0 < r["seat_a_v"] < 5
    # the vehicles differ: three different seats' a_v
    assert len({r["seat_a_v"] for r in rows.values()}) == 3


def test_report_compares_the_vehicles(folder, tmp_path):
    write_report(folder, tmp_path / "r")
    md = (tmp_path / "r" / "report.md").read_text()
    assert "| params | realistic, rigid-6x4, tractor-semitrailer |" in md
    for name in SETS:
        assert f"| {name} |" in md


def test_row_of_the_tractor_semitrailer_equals_drive_json(folder, capsys):
    row = next(r for r in read_table(folder).to_pylist() if r["params"] == "tractor-semitrailer")
    capsys.readouterr()
    assert main(["drive", "--params", "tractor-semitrailer", "--duration", "1.5", "--run-in", "0.5", "--road", "C",
                 "--seed", "1", "--speed", "60", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert row["seat_a_v"] == d["seat_total_value"]
    for corner, v in d["tire_force_std_over_mean"].items():
        assert row[f"tire_{corner}_dlc"] == v
