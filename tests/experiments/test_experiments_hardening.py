"""Issue 24, campaigns and routes: every bad input refused before any run (one line, exit 2, nothing
written), folders that say what they hold (manifest, no stale lock), honest intervals and fallbacks."""

from __future__ import annotations

import json
import sys
import types

import numpy as np
import pytest

from truckride.cli import main
from truckride.errors import InputError, UnstableSimulationError

QC = '[experiment]\nname = "qc"\nmodel = "quarter_car"\n[factors]\nspeed = [40, 80]\ndamping = [1000.0, 1500.0]\n'
TRUCK = '[experiment]\nduration = 2.0\nrun_in = 0.5\n{extra}\n[factors]\nspeed = [40]\n{factors}\n'


def _spec(tmp_path, text, name="c.toml"):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def _refused(tmp_path, capsys, argv, match):
    """exit 2, one line on stderr matching ``match``, no output folder."""
    out = tmp_path / "out"
    assert main([*argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert "Traceback" not in err
    import re

    assert re.search(match, err), err
    assert not out.exists()


# ------------------------------------------------------------------ item 14: settings checked as drive does
@pytest.mark.parametrize("extra, factors, match", [
    ("timestep = 0.0007", "", r"time step 0.0007 s must divide the control period 0.001 s"),
    ("timestep = 1e-9", "", r"timestep must be in \[1e-06, 0.01\] s, got 1e-09"),
    ("timestep = 1.0", "", r"timestep must be in \[1e-06, 0.01\] s, got 1"),
    ("", "duration = [1e7]", r"duration = 1e\+07 s is not allowed; allowed: > 0 and <= 36000 s"),
    ("", "duration = [30000.0]", r"duration = 30000 s \(recorded at 1 kHz\) needs about .* of memory"),
    ("", "duration = [0.001]", r"run_in = 0.5 s is not allowed with duration = 0.001 s; allowed: 0 to duration - 0.2 s"),
    ("segments = 1000", "", r"segments must be an integer from 1 to 40, got 1000"),
    ("", '"axles.0.tire.cam_half_length" = [0.3, 5.0]',
     r"axles.0.tire.cam_half_length = 5.0: tandem cam half length a_e = 5 m is larger than the tire"),
])
def test_truck_settings_are_checked_before_the_first_run(tmp_path, capsys, extra, factors, match):
    spec = _spec(tmp_path, TRUCK.format(extra=extra, factors=factors))
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1"], match)


@pytest.mark.parametrize("setting, match", [
    ("fs = 1e-6", r"fs = 1e-06 Hz is not allowed; allowed: 1000 to 100000 Hz"),
    ("fs = 1e12", r"fs = 1e\+12 Hz is not allowed; allowed: 1000 to 100000 Hz"),
    ("cycles = 1e9", r"cycles = 1e\+09 is not allowed at frequency = 1 Hz; allowed: 2 to 3600"),
])
def test_rig_settings_are_checked_before_the_first_run(tmp_path, capsys, setting, match):
    spec = _spec(tmp_path, f'[experiment]\nmodel = "rig"\n{setting}\n[factors]\ncurrent = [0.1]\n')
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1"], match)


def test_campaign_seed_has_drives_range(tmp_path, capsys):
    spec = _spec(tmp_path, TRUCK.format(extra="", factors="seed = [1, 9223372036854775807]"))
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1"],
             r"seed must be an integer from 0 to 4294967295 \(2\^32 - 1, as drive --seed\), got 9223372036854775807")


def test_empty_policy_path_is_named(tmp_path, capsys):
    spec = _spec(tmp_path, TRUCK.format(extra='controller = "policy:"', factors=""))
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1"],
             r"controller 'policy:' names no file; allowed: policy:FILE")


# ------------------------------------------------------------------ item 15: one parameter, two names
def test_one_parameter_under_two_names_is_refused(tmp_path, capsys):
    spec = _spec(tmp_path, '[experiment]\n[factors]\n"axles.front.suspension.damping" = [1e4]\n'
                           '"axles.0.suspension.damping" = [2e4]\n')
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1"],
             r"factors 'axles.front.suspension.damping' and 'axles.0.suspension.damping' name the same "
             r"parameter \(axles.0.suspension.damping\); allowed: each parameter once")


def test_optimised_parameter_and_condition_under_two_names_is_refused(tmp_path, capsys):
    spec = _spec(tmp_path, '[experiment]\n[factors]\n"axles.front.suspension.damping" = [1e4]\n'
                           '[optimise]\nobjective = "minimise seat_a_v"\nbudget = 10\nmethod = "de"\n'
                           '[optimise.parameters]\n"axles.0.suspension.damping" = {min = 500.0, max = 4000.0}\n')
    _refused(tmp_path, capsys, ["experiment", "optimise", spec, "--workers", "1"], r"name the same parameter")


def test_param_space_apply_refuses_two_names_of_one_field():
    from truckride.experiments.models import param_space

    ps = param_space("truck", "realistic", None)
    assert ps.canonical("axles.front.suspension.damping") == "axles.0.suspension.damping"
    with pytest.raises(InputError, match=r"'axles.front.x' and 'axles.0.x' name the same parameter"):
        ps.apply({"axles.front.x": 1.0, "axles.0.x": 1.1})


# ------------------------------------------------------------------ item 25: sizes named, not out of memory
def test_a_billion_levels_is_refused_by_its_size(tmp_path, capsys):
    spec = _spec(tmp_path, '[experiment]\nmodel = "quarter_car"\n[factors]\n'
                           'speed = {min = 10.0, max = 100.0, levels = 1000000000}\n')
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1"],
             r"the design makes 1000000000 runs, more than 100000; pass --yes .*\(speed: 1000000000 levels\)")
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1", "--yes"],
             r"the design's 1000000000 runs \(speed: 1000000000 levels\) needs about .* of memory")


def test_a_billion_sampled_points_is_refused_by_its_size_with_yes(tmp_path, capsys):
    spec = _spec(tmp_path, '[experiment]\nmodel = "quarter_car"\n[factors]\nspeed = {min = 10.0, max = 100.0}\n'
                           '[design]\nkind = "lhs"\nn = 1000000000\n')
    _refused(tmp_path, capsys, ["experiment", "run", spec, "--workers", "1", "--yes"],
             r"the design's 1000000000 runs \(n = 1000000000\) needs about")


def test_optimise_counts_its_conditions_before_making_them(tmp_path, capsys):
    spec = _spec(tmp_path, '[experiment]\nmodel = "quarter_car"\n[factors]\n'
                           'speed = {min = 10.0, max = 100.0, levels = 800000000}\n[optimise]\n'
                           'objective = "minimise body_a_w"\nbudget = 10\nmethod = "de"\n'
                           '[optimise.parameters]\ndamping = {min = 500.0, max = 4000.0}\n')
    _refused(tmp_path, capsys, ["experiment", "optimise", spec, "--workers", "1"],
             r"could make 8000000000 runs \(800000000 conditions x budget 10\), more than 100000")


def test_campaign_file_that_is_a_folder_or_not_utf8_is_named(tmp_path, capsys):
    (tmp_path / "dir.toml").mkdir()
    _refused(tmp_path, capsys, ["experiment", "run", str(tmp_path / "dir.toml")],
             r"campaign file '.*dir.toml' is a folder; a file is expected")
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"\xff\xfe[experiment]\n")
    _refused(tmp_path, capsys, ["experiment", "run", str(bad)], r"campaign file '.*bad.toml' is not UTF-8")


# ------------------------------------------------------------------ folders: manifest, lock, status, store
def _ran(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["experiment", "run", _spec(tmp_path, QC), "--out", str(out), "--workers", "1", "--quiet"]) == 0
    capsys.readouterr()
    return out


def test_finished_campaign_has_a_manifest_and_no_lock(tmp_path, capsys):
    out = _ran(tmp_path, capsys)
    assert not (out / ".lock").exists()
    m = json.loads((out / "manifest.json").read_text())
    assert m["complete"] and m["kind"] == "campaign"
    names = {f["file"] for f in m["files"]}
    assert {"experiment.toml", "plan.parquet"} <= names
    assert any(n.startswith("results/") for n in names)
    assert all((out / f["file"]).stat().st_size == f["bytes"] for f in m["files"])
    assert main(["experiment", "status", str(out)]) == 0
    assert not (out / ".lock").exists()  # status only looks
    assert main(["experiment", "report", str(out)]) == 0
    assert json.loads((out / "report" / "manifest.json").read_text())["kind"] == "report"


def test_lock_is_exclusive_and_removed_on_release(tmp_path):
    from truckride.experiments import store

    with store.folder_lock(tmp_path):
        assert store.is_locked(tmp_path)
        with pytest.raises(InputError, match=r"is in use by a running campaign \(pid \d+\)"):
            with store.folder_lock(tmp_path):
                pass
    assert not (tmp_path / ".lock").exists()
    assert not store.is_locked(tmp_path)


def test_corrupted_plan_is_one_line_in_status_and_table(tmp_path, capsys):
    out = _ran(tmp_path, capsys)
    (out / "plan.parquet").write_bytes(b"not parquet")
    for action in ("status", "table"):
        assert main(["experiment", action, str(out)]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "plan '" in err and "is unreadable" in err, err


def test_results_replaced_by_a_file_is_an_error(tmp_path, capsys):
    out = _ran(tmp_path, capsys)
    import shutil

    shutil.rmtree(out / "results")
    (out / "results").write_text("")
    assert main(["experiment", "status", str(out)]) == 2
    assert "is a file; the result store results/ must be a folder" in capsys.readouterr().err


def test_foreign_parquet_is_not_folded_into_the_store(tmp_path, capsys):
    import pyarrow as pa
    import pyarrow.parquet as pq

    out = _ran(tmp_path, capsys)
    before = sorted(p.name for p in (out / "results").iterdir())
    pq.write_table(pa.table({"a": [1, 2]}), out / "results" / "zz.parquet")
    assert main(["experiment", "report", str(out)]) == 2
    assert "zz.parquet' is not a result chunk of truckride (no column 'run_id')" in capsys.readouterr().err
    assert sorted(p.name for p in (out / "results").iterdir()) == sorted([*before, "zz.parquet"])


def test_status_of_missing_folder_and_of_a_file(tmp_path, capsys):
    assert main(["experiment", "status", str(tmp_path / "nope")]) == 2
    assert "campaign folder" in capsys.readouterr().err
    f = tmp_path / "f.toml"
    f.write_text("")
    assert main(["experiment", "status", str(f)]) == 2
    assert "is a file; a campaign folder" in capsys.readouterr().err


def test_table_csv_onto_a_folder_or_unwritable_names_the_csv(tmp_path, capsys, monkeypatch):
    out = _ran(tmp_path, capsys)
    (tmp_path / "d").mkdir()
    assert main(["experiment", "table", str(out), "--csv", str(tmp_path / "d")]) == 2
    assert "is a folder; allowed: a file name" in capsys.readouterr().err
    import tempfile

    def denied(*a, **k):  # what a read-only folder gives to an unprivileged user (root never sees it)
        raise PermissionError(13, "Permission denied", str(tmp_path / ".t.csv.123.abc.tmp"))

    monkeypatch.setattr(tempfile, "mkstemp", denied)
    assert main(["experiment", "table", str(out), "--csv", str(tmp_path / "t.csv")]) == 2
    err = capsys.readouterr().err
    assert "cannot write --csv" in err and "t.csv" in err and ".tmp" not in err, err


# ------------------------------------------------------------------ item 16: a backend that fails first
@pytest.mark.parametrize("action, text", [
    ("run", QC),
    ("optimise", '[experiment]\nmodel = "quarter_car"\n[factors]\nspeed = [60]\n[optimise]\n'
                 'objective = "minimise body_a_w"\nbudget = 6\nmethod = "de"\npopsize = 3\n'
                 '[optimise.parameters]\ndamping = {min = 500.0, max = 4000.0}\n'),
])
def test_failed_ray_start_leaves_no_folder(tmp_path, capsys, monkeypatch, action, text):
    fake = types.ModuleType("ray")
    fake.is_initialized = lambda: False

    def init(**kw):
        raise RuntimeError("Failed to start the GCS server")

    fake.init = init
    monkeypatch.setitem(sys.modules, "ray", fake)
    _refused(tmp_path, capsys, ["experiment", action, _spec(tmp_path, text), "--backend", "ray", "--workers", "1"],
             r"cannot start or reach Ray: RuntimeError: Failed to start the GCS server")


# ------------------------------------------------------------------ item 10: the batch's only fallback
def _group_specs():
    from truckride.experiments.spec import campaign_from_dict

    c = campaign_from_dict({"experiment": {"duration": 1.0, "run_in": 0.25}, "factors": {"speed": [40.0, 50.0]}})
    return [r.canonical for r in c.runs(validate=False)]


def test_batch_fault_is_a_failed_row_not_a_silent_serial_rerun(monkeypatch):
    from truckride.experiments import batching

    def broken(*a, **k):
        raise TypeError("unsupported operand")

    monkeypatch.setattr(batching, "_run_batch", broken)
    rows = batching.execute_group(_group_specs())
    assert [r["status"] for r, _ in rows] == ["failed", "failed"]
    assert all(r["error"] == "batch engine failed (TypeError: unsupported operand); rerun with --engine serial"
               for r, _ in rows)


def test_unstable_batch_reruns_serially_and_the_row_says_so(monkeypatch):
    from truckride.experiments import batching, runner

    def unstable(*a, **k):
        raise UnstableSimulationError("simulation went unstable: channel 'seat_acc_z' non-finite at t = 0.5 s")

    monkeypatch.setattr(batching, "_run_batch", unstable)
    monkeypatch.setattr(runner, "execute", lambda c, s=False: ({"status": "ok", "error": None}, None))
    rows = batching.execute_group(_group_specs())
    assert [r["status"] for r, _ in rows] == ["ok", "ok"]
    assert all(r["batch_fallback"].startswith("unstable in a batch of 2 (simulation went unstable") for r, _ in rows)


# ------------------------------------------------------------------ item 9 and 6: the report
def test_report_coefficient_interval_is_students_t(tmp_path, capsys):
    from scipy.stats import t as student

    out = _ran(tmp_path, capsys)
    assert main(["experiment", "report", str(out), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    co = res["anova"]["body_a_w"]["coefficients"]["speed"]
    dof = co["df_resid"]
    md = (out / "report" / "report.md").read_text()
    assert f"± t(0.975, {dof}) SE" in md
    half = (co["ci95"][1] - co["ci95"][0]) / 2
    import statsmodels.formula.api as smf

    df = __import__("pandas").read_parquet(out / "results")
    fit = smf.ols('body_a_w ~ speed + damping', data=df).fit()
    np.testing.assert_allclose(half, student.ppf(0.975, fit.df_resid) * fit.bse["speed"], rtol=1e-9)
    assert half > 1.96 * fit.bse["speed"]  # wider than the normal interval it replaced


def test_report_settings_table_and_interaction_axis_name_what_they_show(tmp_path, monkeypatch):
    """A truck store with made-up rows (no run needed): unset settings say what decides them, and the
    interactions figure's response axis has its unit."""
    from truckride.experiments import report, store
    from truckride.experiments.runner import prepare_folder
    from truckride.experiments.spec import load_campaign

    c = load_campaign(_spec(tmp_path, TRUCK.format(extra="", factors='seed = [1, 2]\n"seat.suspension_k" = [5000.0, 7000.0]')
                            .replace("speed = [40]", "speed = [40, 60]")))
    runs = c.runs(validate=False)
    out = tmp_path / "out"
    prepare_folder(c, out, runs)
    rows = [{"run_id": r.run_id, "index": i, **r.column_dict(), "status": "ok", "error": None,
             "seat_a_v": 0.3 + 0.01 * i + 0.001 * i * i, "spec": r.canonical} for i, r in enumerate(runs)]
    store.append_rows(out, rows)
    labels = {}
    real_save = report._Ctx.save

    def save(self, fig, name):
        labels[name] = [ax.get_ylabel() for ax in fig.axes if ax.get_visible()]
        return real_save(self, fig, name)

    monkeypatch.setattr(report._Ctx, "save", save)
    res = report.write_report(out)
    md = (out / "report" / "report.md").read_text()
    assert "| tire | unset: the parameter set's tire model |" in md
    assert "| timestep | unset: chosen per run from the linearised truck |" in md
    settings = md.split("| setting | value |")[1].split("| factor | levels |")[0]
    assert "|  |" not in settings and "|  s |" not in settings
    assert labels["seat_a_v_interactions.png"] == ["mean seat_a_v [m/s^2]"]
    assert res["report"].endswith("report.md")


def test_store_units_of_the_iso2631_5_and_step_columns():
    from truckride.experiments.store import unit_of

    assert (unit_of("seat_s_ed"), unit_of("seat_r_factor"), unit_of("timestep_used")) == ("MPa", "1", "s")


# ------------------------------------------------------------------ routes
ROUTE = '[route]\n{head}\n[[segment]]\nroad = "B"\nspeed = 60\nduration = {dur}\n'


@pytest.mark.parametrize("head, dur, match", [
    ("sample = 1e9", 36000, r"segment 1: run_in 2 s \+ evaluated 36000 s = 36002 s simulated; allowed: at most 36000 s"),
    ("run_in = 1e7", 3600, r"segment 1: run_in 1e\+07 s \+ evaluated 20 s = 1e\+07 s simulated; allowed: at most"),
    ("sample = 30000", 36000, r"segment 1: run_in 2 s \+ evaluated 30000 s \(recorded at 1 kHz\) needs about"),
    ("run_in = 0.0", 0.01, r"evaluated span min\(pass 0.01 s, sample 20 s\) = 0.01 s is too short; allowed: at least 0.2 s"),
    ("seed = 4294967296", 60, r"seed = 4294967296 is not allowed; allowed: an integer from 0 to 4294967295"),
])
def test_route_simulations_are_checked_before_the_first_segment(tmp_path, capsys, head, dur, match):
    p = _spec(tmp_path, ROUTE.format(head=head, dur=dur), "r.toml")
    _refused(tmp_path, capsys, ["route", p], match)


def test_route_file_that_is_a_folder_is_named(tmp_path, capsys):
    (tmp_path / "r.toml").mkdir()
    _refused(tmp_path, capsys, ["route", str(tmp_path / "r.toml")], r"route file '.*r.toml' is a folder")


def test_route_folder_has_a_manifest(tmp_path, capsys):
    p = _spec(tmp_path, ROUTE.format(head="run_in = 0.5\nsample = 1.0", dur=1.0), "r.toml")
    out = tmp_path / "route"
    assert main(["route", p, "--out", str(out)]) == 0
    m = json.loads((out / "manifest.json").read_text())
    assert m["kind"] == "route" and {f["file"] for f in m["files"]} == {"route.json", "segments.csv"}


# ------------------------------------------------------------------ signals.csv: default readers
def test_signals_csv_reads_with_plain_pandas_and_round_trips_units(tmp_path):
    import pandas as pd

    from truckride._io import read_csv_units
    from truckride.signals import Signals

    t = np.arange(5) / 1000.0
    s = Signals(t, {"seat_acc_z": np.sin(t), "road_z": t}, {"seat_acc_z": "m/s^2", "road_z": "m"})
    s.to_csv(tmp_path / "signals.csv")
    df = pd.read_csv(tmp_path / "signals.csv")
    assert list(df.columns) == ["t [s]", "seat_acc_z [m/s^2]", "road_z [m]"]
    assert len(df) == 5 and df.dtypes.map(lambda d: d.kind).tolist() == ["f", "f", "f"]
    back = Signals.from_csv(tmp_path / "signals.csv")
    assert back.names == ["seat_acc_z", "road_z"] and back.units == {"seat_acc_z": "m/s^2", "road_z": "m"}
    np.testing.assert_array_equal(back["road_z"], s["road_z"])
    old = tmp_path / "old.csv"  # what earlier versions wrote: still read
    old.write_text("# units: t=s,a=m/s^2\nt,a\n0,1\n0.001,2\n")
    assert read_csv_units(old) == {"t": "s", "a": "m/s^2"}
