"""What a user sees of a vehicle of several units and axles (issue 23 §7): ``drive --json``'s ``vehicle``
and ``axles`` (and the text report's axle table) for the realistic truck, the 6x4 rigid and the tractor-
semitrailer; a bad vehicle file is refused with exit 2, one line, before any work."""

from __future__ import annotations

import json

import numpy as np
import pytest

from truckride.cli import main

#: every key ``drive --json`` has always had (other tests compare them): still there, in this order
KEYS = ["road", "seed", "speed_kmh", "duration_s", "run_in_s", "params", "params_set", "seat", "seat_total_value",
        "seat_comfort", "seat_comfort_basis", "segments_z_a_w", "segments_x_a_w", "segments_y_a_w",
        "segments_weighting", "head_vdv", "tire_force_std_over_mean", "tire_model", "tire_fx", "timestep", "engine",
        "seat_iso2631_5", "iso2631_5", "warnings"]
ROW = {"name", "unit", "x", "air", "static_load_N", "mean_tire_force_N", "dlc", "travel_m", "bump_stop",
       "rebound_stop"}


def _drive(capsys, *argv):
    capsys.readouterr()
    assert main(["drive", "--duration", "1.5", "--run-in", "0.5", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


@pytest.fixture(scope="module")
def realistic_signals():
    """The realistic drive of the JSON test, as a library call (same road, same simulation)."""
    from truckride.truck.drive import run_drive

    sim, _, sig, _ = run_drive("realistic", road="C", speed_kmh=60.0, duration=1.5, seed=1)
    return sim, sig


def test_drive_json_reports_the_vehicle_and_each_axle(capsys, realistic_signals):
    from truckride.params import load_params
    from truckride.truck.metrics import evaluate_drive

    d = _drive(capsys)
    keys = [k for k in d if k in KEYS]
    assert keys == [k for k in KEYS if k in d] and set(KEYS) <= set(d)  # the old keys unchanged
    p = load_params("realistic")
    sim, sig = realistic_signals
    driver = sim.truck_spec.driver.total_mass
    assert d["vehicle"] == {"name": "realistic", "mass_kg": pytest.approx(p.gross_mass + driver, rel=1e-12),
                            "units": ["lead"]}
    assert [r["name"] for r in d["axles"]] == ["front", "rear"]
    ev = evaluate_drive(sig, 0.5, sim.params).ev
    for r, a in zip(d["axles"], p.axles, strict=True):
        assert set(r) == ROW and r["unit"] == "lead" and r["x"] == a.x and r["air"] is False
        assert r["static_load_N"] == sim.truck_spec.static_loads[a.name]
        f = ev[f"tire_{a.name}_L_force"] + ev[f"tire_{a.name}_R_force"]
        assert r["mean_tire_force_N"] == pytest.approx(np.mean(f), rel=1e-12)
        assert r["dlc"] == pytest.approx(np.std(f) / np.mean(f), rel=1e-12)  # Cebon's axle DLC
        dd = np.concatenate([ev[f"susp_{a.name}_L_defl"], ev[f"susp_{a.name}_R_defl"]])
        assert r["travel_m"]["min"] == pytest.approx(dd.min()) and r["travel_m"]["max"] == pytest.approx(dd.max())
        assert r["travel_m"]["rms"] == pytest.approx(np.sqrt(np.mean(dd ** 2)), rel=1e-12)
        assert r["bump_stop"]["clearance_m"] == a.suspension.bump_clearance
        assert r["bump_stop"]["contacts"] == 0 and r["rebound_stop"]["contacts"] == 0  # class C, 60 km/h
        # the mean tire force holds the unsprung weight beside the spring load (within the frame's bending)
        assert r["mean_tire_force_N"] == pytest.approx(r["static_load_N"] + 9.81 * a.unsprung_mass, rel=0.03)


def test_text_report_has_the_axle_table(capsys):
    capsys.readouterr()
    assert main(["drive", "--duration", "1.5", "--run-in", "0.5"]) == 0
    out = capsys.readouterr().out
    assert "vehicle realistic: 18.008 t with the driver, units lead" in out
    assert "per axle (static spring load; DLC" in out
    rows = [ln.split() for ln in out.splitlines() if ln.startswith(("  front ", "  rear "))]
    assert [r[0] for r in rows] == ["front", "rear"] and all(r[1] == "lead" for r in rows)


def test_stop_contacts_count_each_arrival():
    from truckride.truck.metrics import stop_contacts

    d = np.array([0.0, 0.08, 0.09, 0.0, 0.08, 0.0, -0.09, -0.08, 0.0])
    assert stop_contacts(d, 0.075) == (2, pytest.approx(3 / 9))
    assert stop_contacts(d, 0.075, bump=False) == (1, pytest.approx(2 / 9))
    assert stop_contacts(np.array([0.1, 0.1, 0.0]), 0.075) == (1, pytest.approx(2 / 3))


@pytest.mark.parametrize("name, axles, units", [
    ("rigid-6x4", [("front", "lead"), ("rear1", "lead"), ("rear2", "lead")], ["lead"]),
    ("tractor-semitrailer", [("front", "lead"), ("drive", "lead"), ("trailer1", "semitrailer"),
                             ("trailer2", "semitrailer"), ("trailer3", "semitrailer")], ["lead", "semitrailer"]),
])
def test_new_sets_drive_and_report_per_axle(capsys, name, axles, units):
    from truckride.params import load_params

    d = _drive(capsys, "--params", name)
    p = load_params(name)
    assert d["params"] == name and d["vehicle"]["units"] == units
    assert d["vehicle"]["mass_kg"] == pytest.approx(p.gross_mass + p.driver.build().total_mass, rel=1e-9)
    assert [(r["name"], r["unit"]) for r in d["axles"]] == axles
    assert [r["air"] for r in d["axles"]] == [a.is_air for a in p.axles]
    for r in d["axles"]:
        assert 0.0 < r["dlc"] < 0.5 and r["static_load_N"] > 0
        assert r["travel_m"]["min"] <= r["travel_m"]["rms"] <= max(r["travel_m"]["max"], -r["travel_m"]["min"])
    assert set(d["tire_force_std_over_mean"]) == {f"{a}_{s}" for a, _ in axles for s in "LR"}


# ------------------------------------------------------------------------------------------ refusals
def _tractor_text():
    from truckride.params import BUILTIN_SETS

    return BUILTIN_SETS["tractor-semitrailer"].read_text(encoding="utf-8")


#: (id, file text, fragments of the one-line message)
BAD = [
    ("trailer-without-axles", lambda: _tractor_text().split("# the semitrailer's tridem")[0],
     ["unit 'semitrailer' has 0 axles", "allowed: 1 to 4"]),
    ("axle-off-its-frame", lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "trailer3"\nx = 17.0\n',
     ["= 17 m is off the frame of unit 'semitrailer'", "allowed: [2.75, 16.35] m"]),
    ("coupling-without-trailer", lambda: 'base = "realistic"\n[[axles]]\nname = "rear"\nunit = "semitrailer"\n',
     ["unit = 'semitrailer' names no unit", "allowed: lead"]),
    ("negative-bag-volume",
     lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "trailer1"\n[axles.air_spring]\nvolume = -0.01\n',
     ["volume must be in (0, 1) m³, got -0.01"]),
    ("area-slope-negative-rate",
     lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "drive"\n[axles.air_spring]\narea_slope = -5.0\n',
     ["area_slope = -5 m²/m", "allowed: area_slope > -0.09848 m²/m"]),
    ("negative-dead-band",
     lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "trailer2"\n[axles.levelling_valve]\n'
             'dead_band = -0.001\n',
     ["dead_band must be in [0, 0.1] m, got -0.001"]),
]


@pytest.mark.parametrize("make, fragments", [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_vehicle_file_exits_2_in_one_line_before_any_work(tmp_path, monkeypatch, capsys, make, fragments):
    import truckride.truck.drive as drive

    def no_work(*a, **k):
        raise AssertionError("the drive started before the file was refused")

    monkeypatch.setattr(drive, "run_drive", no_work)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "bad.toml").write_text(make(), encoding="utf-8")
    before = sorted(p.name for p in tmp_path.iterdir())
    capsys.readouterr()
    rc = main(["drive", "--params", "bad.toml", "--duration", "1"])
    err = capsys.readouterr().err
    assert rc == 2, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    for frag in fragments:
        assert frag in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == before
