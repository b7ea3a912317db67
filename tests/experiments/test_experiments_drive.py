"""One code path: a campaign row equals ``truckride drive --json`` bit for bit; the metrics against their definitions."""

import json

import numpy as np
import pytest

from truckride.cli import main
from truckride.experiments import campaign_from_dict, read_table, run_campaign


def _drive_json(capsys, argv):
    capsys.readouterr()
    assert main(["drive", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_campaign_row_equals_drive_json_bit_for_bit(tmp_path, capsys):
    """Passive (no plugin) and skyhook with a controller parameter, 72.5 km/h (a speed whose km/h -> m/s
    conversion is not exact), class C seed 2, 3 s: every number the two share is identical."""
    c = campaign_from_dict({"experiment": {"duration": 3.0, "run_in": 1.0, "road": "C", "seed": 2, "speed": 72.5},
                            "factors": {"controller": ["none", "skyhook"], "controller.c_sky": [15000.0]}})
    run_campaign(c, tmp_path / "c", workers=1, quiet=True)
    rows = {r["controller"]: r for r in read_table(tmp_path / "c").to_pylist()}
    base = ["--road", "C", "--speed", "72.5", "--duration", "3", "--run-in", "1", "--seed", "2"]
    for ctrl, extra in (("none", []), ("skyhook", ["--controller", "skyhook", "--controller-param", "c_sky=15000"])):
        d = _drive_json(capsys, base + extra)
        row = rows[ctrl]
        assert row["status"] == "ok"
        for ax in "xyz":
            assert row[f"seat_{ax}_a_w"] == d["seat"][ax]["a_w"]
            assert row[f"seat_{ax}_vdv"] == d["seat"][ax]["vdv"]
            assert row[f"seat_{ax}_mtvv"] == d["seat"][ax]["mtvv"]
            assert row[f"seat_{ax}_crest"] == d["seat"][ax]["crest_factor"]
        assert row["seat_a_v"] == d["seat_total_value"]
        for seg, v in d["segments_z_a_w"].items():
            assert row[f"{seg}_z_a_w"] == v
        for corner, v in d["tire_force_std_over_mean"].items():
            assert row[f"tire_{corner}_dlc"] == v
        if "engine" in d:
            assert row["engine"] == d["engine"]
        if isinstance(d.get("timestep"), dict):
            assert row["timestep_used"] == d["timestep"]["timestep"]
    assert rows["skyhook"]["seat_z_a_w"] != rows["none"]["seat_z_a_w"]
    assert 0 <= rows["skyhook"]["clipped_share"] <= 1


def test_metrics_follow_their_definitions():
    """Lift-off share, dynamic load coefficient and peak travel from synthetic signals, by hand."""
    from truckride.experiments.drive import drive_metrics, segment_channels
    from truckride.signals import Signals

    fs, n = 1000.0, 6000
    t = np.arange(n) / fs
    rng = np.random.default_rng(0)
    ch = {f"{s}_acc_{a}": rng.normal(0, 0.3, n) for s in ("seat", "driver_pelvis", "frame_mid", "frame_rear",
                                                             "frame_front") for a in "xyz"}
    force = 1000.0 + 1500.0 * np.sin(2 * np.pi * 2 * t)  # below zero for part of each cycle
    ch["tire_fl_force"] = np.maximum(force, 0.0)
    ch["susp_fl_defl"] = 0.03 * np.sin(2 * np.pi * 1.5 * t) - 0.002
    sig = Signals(t, ch)
    m = drive_metrics(sig, 1.0, ["fl"])
    ev = ch["tire_fl_force"][1000:]
    assert m["tire_fl_liftoff"] == pytest.approx(np.mean(ev <= 0), abs=0)
    # share of a sine period with 1000 + 1500 sin < 0: (pi - 2 asin(2/3)) / (2 pi) = 0.2677
    assert m["tire_fl_liftoff"] == pytest.approx((np.pi - 2 * np.arcsin(2 / 3)) / (2 * np.pi), abs=2e-3)
    assert m["tire_fl_dlc"] == pytest.approx(np.std(ev) / np.mean(ev), rel=1e-12)
    assert m["susp_fl_travel_peak"] == pytest.approx(0.032, rel=1e-4) and m["travel_peak"] == m["susp_fl_travel_peak"]
    # frame stations front to rear when the parameters are known, channel order otherwise
    from truckride.params import load_params

    assert segment_channels(sig, load_params("realistic")) == ["driver_pelvis_acc_z", "frame_front_acc_z",
                                                               "frame_mid_acc_z", "frame_rear_acc_z"]
    assert set(m) >= {"seat_a_v", "seat_z_vdv", "seat_z_mtvv", "frame_mid_z_a_w", "driver_pelvis_z_a_w"}


def test_road_file_factor_runs_the_file(tmp_path):
    """A road file as the road: its content hash is in the spec, the seed drops out, and the run equals
    the class road it was written from (the CSV keeps 9 significant digits: equal within 1e-4)."""
    from truckride.experiments.drive import make_road
    from truckride.params import load_params
    from truckride.terrain import write_csv
    from truckride.units import KMH

    prof, _ = make_road("C", speed=60 * KMH, duration=2.0, seed=3, params=load_params("realistic"))
    write_csv(prof, tmp_path / "road.csv")
    c = campaign_from_dict({"experiment": {"duration": 2.0, "run_in": 0.5, "speed": 60.0},
                            "factors": {"road": ["road.csv", "C"], "seed": [3]}}, base_dir=tmp_path)
    runs = c.runs()
    spec = runs[0].spec
    assert spec["road"] == str((tmp_path / "road.csv").resolve()) and spec["seed"] is None
    assert len(spec["road_sha256"]) == 64
    run_campaign(c, tmp_path / "out", workers=1, quiet=True)
    rows = {r["road"]: r for r in read_table(tmp_path / "out").to_pylist()}
    f, cl = rows[spec["road"]], rows["C"]
    assert f["status"] == cl["status"] == "ok"
    assert f["seat_z_a_w"] == pytest.approx(cl["seat_z_a_w"], rel=1e-4)
