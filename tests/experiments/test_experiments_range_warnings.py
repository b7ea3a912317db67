"""Campaign rows of the modal quarter car and of the rig carry range warnings, as truck rows do: the
spectral quarter car on class H at 100 km/h warns (Gaussian probabilities), on class C at 60 km/h not."""

import pytest

from truckride.experiments import campaign_from_dict, read_table, run_campaign


@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    out = tmp_path_factory.mktemp("qc") / "c"
    c = campaign_from_dict({"experiment": {"name": "qc range", "model": "quarter_car"},
                            "factors": {"road": ["C", "H"], "speed": [60.0, 100.0]}})
    run_campaign(c, out, workers=1, quiet=True)
    return {(r["road"], r["speed"]): r for r in read_table(out).to_pylist()}


def test_quarter_car_rows(rows):
    h = rows[("H", 100.0)]
    assert h["status"] == "ok"
    assert any(w.startswith("linear model (spectral): quarter car tire force negative with probability")
               for w in h["warnings"]), h["warnings"]
    assert any("beyond its bump clearance 0.075 m with probability" in w for w in h["warnings"])
    assert rows[("C", 60.0)]["warnings"] == []


def test_rig_row_carries_its_warnings_key(tmp_path):
    out = tmp_path / "rig"
    c = campaign_from_dict({"experiment": {"name": "rig range", "model": "rig", "cycles": 4.0},
                            "factors": {"current": [0.21]}})
    run_campaign(c, out, workers=1, quiet=True)
    (row,) = read_table(out).to_pylist()
    # the 1 Hz sec. 5.8 input keeps the wheel on the road: an empty list, and the row says so
    assert row["status"] == "ok" and row["contact_loss"] == 0.0 and row["warnings"] == []
