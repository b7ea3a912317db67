"""``--engine batch`` against ``--engine serial``: the same store, column by column, bit for bit.

Reference: the serial path (one run, one process: :func:`truckride.experiments.execute.execute`),
itself tested equal to ``truckride drive --json`` (``test_experiments_drive.py``). The batch engine
steps the same ``mj_step`` on the same states and controls (``tests/truck/test_truck_engines.py``),
so every metric must agree exactly (tolerance 0); only ``engine``, ``wall_s``, ``worker`` and
``finished_at`` say how and when a run was made.
"""

import json

import pytest

from truckride.errors import InputError, UnstableSimulationError
from truckride.experiments import batching, campaign_from_dict, read_table, run_campaign
from truckride.experiments import models as exp_models

HOW = {"engine", "wall_s", "worker", "finished_at", "batch_fallback"}  # how a row was made, not what it says

# two roads x two speeds, passive and skyhook: 1.5 s drives
MIXED = {"experiment": {"name": "mixed", "duration": 1.5, "run_in": 0.5},
         "factors": {"road": ["B", "C"], "speed": [50, 70], "controller": ["none", "skyhook"]}}
# passive parameter variants of two frame discretisations: grouped by value, never across segments
VARIANTS = {"experiment": {"name": "variants", "duration": 1.0, "run_in": 0.5, "road": "C"},
            "factors": {"segments": [10, 8], "seat.suspension_k": [12000.0, 16000.0]}}


def _store(campaign, out, **kw):
    res = run_campaign(campaign_from_dict(campaign), out, workers=1, threads=2, quiet=True, **kw)
    return res, {r["run_id"]: r for r in read_table(out).to_pylist()}


def _same_rows(a, b):
    assert a.keys() == b.keys()
    for rid in a:
        cols = (set(a[rid]) | set(b[rid])) - HOW
        for c in sorted(cols):
            x, y = a[rid].get(c), b[rid].get(c)
            assert x == y or (x != x and y != y), (rid, c, x, y)  # NaN == NaN here


@pytest.mark.parametrize("campaign", [MIXED, VARIANTS], ids=["roads-speeds-controllers", "parameter-variants"])
def test_batch_store_equals_serial_column_by_column(campaign, tmp_path):
    rs, serial = _store(campaign, tmp_path / "serial", engine="serial")
    rb, batch = _store(campaign, tmp_path / "batch", engine="batch")
    assert rs["ok"] == rb["ok"] == len(serial) and rb["engine"] == "batch"
    _same_rows(serial, batch)
    assert all(not r["engine"].startswith("batch") for r in serial.values())
    assert all(r["engine"].startswith("batch") for r in batch.values())
    if campaign is VARIANTS:  # one batch per frame discretisation, each with both stiffnesses
        # the realistic truck's lateral tires follow the loads every period: the compiled fleet, passive
        assert {r["engine"] for r in batch.values()} == {"batch (2 trucks, 2 threads, compiled, passive)"}
        assert len({r["seat_z_a_w"] for r in batch.values()}) == 4


def test_an_unstable_run_keeps_the_rows_of_its_group(tmp_path, monkeypatch):
    """Seed 2's truck is made 50x stiffer than Euler can step at the chosen step (as in the engine
    test): the batch raises for it, the group is rerun run by run, and every row — the others'
    and its own status from the serial path (with its half-step fallback) — is what serial gives."""
    real = exp_models.truck_prepare

    def stiff_seed_2(spec, params, **kw):
        p = real(spec, params, **kw)
        if spec["seed"] == 2:
            p.sim.model.jnt_stiffness[:] *= 50.0
        return p

    monkeypatch.setattr(exp_models, "truck_prepare", stiff_seed_2)
    c = {"experiment": {"name": "unstable", "duration": 1.0, "run_in": 0.5, "road": "C"},
         "factors": {"seed": [1, 2, 3]}}
    calls = []
    real_group = batching._run_batch

    def spy(*a, **kw):
        try:
            return real_group(*a, **kw)
        except UnstableSimulationError as exc:
            calls.append(str(exc))
            raise

    monkeypatch.setattr(batching, "_run_batch", spy)
    _, batch = _store(c, tmp_path / "batch")
    assert calls and "run 1 of the batch went unstable" in calls[0]
    # the serial rerun is recorded in every row of the group, never silent (issue 24 item 10)
    assert all(r["batch_fallback"].startswith("unstable in a batch of 3 (run 1 of the batch went unstable")
               for r in batch.values())
    _, serial = _store(c, tmp_path / "serial", engine="serial")
    _same_rows(serial, batch)
    by_seed = {r["seed"]: r for r in batch.values()}
    assert by_seed[1]["status"] == by_seed[3]["status"] == "ok"
    assert by_seed[2]["status"] in ("unstable", "ok")
    if by_seed[2]["status"] == "ok":  # made it at a smaller step: the row says so
        assert any("chosen step went unstable" in w for w in by_seed[2]["warnings"])
    else:
        assert "unstable" in by_seed[2]["error"]


def _runs(factors, **exp):
    c = campaign_from_dict({"experiment": {"duration": 1.0, **exp}, "factors": factors})
    return list(enumerate(c.runs(validate=False)))


def test_grouping_keys():
    # roads, seeds and speeds share a model; segments never do; passive parameter values do
    todo = _runs({"road": ["B", "C"], "seed": [1, 2], "speed": [50, 60], "segments": [10, 8]})
    jobs = batching.plan_jobs(todo, workers=1)
    assert sorted(len(j) for j in jobs) == [8, 8]
    for j in jobs:
        assert len({r.spec["segments"] for _, r in j}) == 1
    todo = _runs({"seed": [1, 2, 3], "seat.suspension_k": [12000.0, 16000.0]})
    assert [len(j) for j in batching.plan_jobs(todo, workers=1)] == [6]
    # with a controller the plugin is shared: only equal vehicle and controller parameters group
    todo = _runs({"seed": [1, 2], "seat.suspension_k": [12000.0, 16000.0], "controller.c_sky": [1e4, 2e4]},
                 controller="skyhook")
    assert sorted(len(j) for j in batching.plan_jobs(todo, workers=1)) == [2, 2, 2, 2]
    # group sizes: at most MAX_PLUGIN with a plugin, and split so every worker gets work
    todo = _runs({"seed": list(range(20))}, controller="skyhook")
    assert sorted(len(j) for j in batching.plan_jobs(todo, workers=1)) == [6, 7, 7]
    assert [len(j) for j in batching.plan_jobs(todo, workers=4)] == [5, 5, 5, 5]
    assert all(len(j) == 1 for j in batching.plan_jobs(todo, engine="serial"))
    # other models always run on their own
    qc = list(enumerate(campaign_from_dict({"experiment": {"model": "quarter_car"},
                                            "factors": {"speed": [40, 60, 80]}}).runs()))
    assert all(len(j) == 1 for j in batching.plan_jobs(qc, workers=1))
    key = json.loads(batching.group_key(todo[0][1].spec))
    assert "seed" not in key and "road" not in key and key["controller"] == "skyhook"


def test_bad_engine_and_threads_are_one_line(tmp_path, capsys):
    from truckride.cli import main

    c = campaign_from_dict(VARIANTS)
    with pytest.raises(InputError, match="unknown engine 'gpu'; allowed: batch, serial"):
        run_campaign(c, tmp_path / "x", engine="gpu")
    with pytest.raises(InputError, match="threads must be an integer >= 1, got 0"):
        run_campaign(c, tmp_path / "x", threads=0)
    assert not (tmp_path / "x").exists()  # refused before the folder is touched
    spec = tmp_path / "c.toml"
    spec.write_text('[experiment]\nmodel = "quarter_car"\n[factors]\nspeed = [40, 60]\n')
    assert main(["experiment", "run", str(spec), "--out", str(tmp_path / "y"), "--engine", "gpu"]) == 2
    assert "gpu" in capsys.readouterr().err
    assert main(["experiment", "run", str(spec), "--out", str(tmp_path / "y"), "--engine", "serial",
                 "--workers", "1", "--quiet"]) == 0
    assert "serial engine" in capsys.readouterr().out


def test_sigkill_during_batch_groups_loses_only_groups_in_flight(tmp_path):
    """Three groups of two skyhook runs (one per gain): each finished group is one chunk of two rows;
    after a SIGKILL the rerun runs only the missing groups and duplicates nothing."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import pyarrow.parquet as pq

    from truckride.experiments import store

    spec = tmp_path / "groups.toml"
    spec.write_text('[experiment]\nname = "kill groups"\nduration = 1.0\nrun_in = 0.5\ncontroller = "skyhook"\n'
                    '[factors]\nseed = [1, 2]\n"controller.c_sky" = [1.0e4, 2.0e4, 3.0e4]\n')
    out = tmp_path / "g"
    cmd = [sys.executable, "-m", "truckride.cli", "experiment", "run", str(spec), "--out", str(out),
           "--workers", "1", "--threads", "1", "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    t0, res = time.monotonic(), out / store.RESULTS
    try:
        while time.monotonic() - t0 < 120 and not (res.is_dir() and list(res.glob("*.parquet"))):
            assert proc.poll() is None, proc.stderr.read().decode()[-500:]
            time.sleep(0.01)
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    raw = [pq.read_table(f).to_pylist() for f in sorted((out / store.RESULTS).glob("*.parquet"))]
    assert raw and all(len(chunk) == 2 for chunk in raw)  # a group is written whole, or not at all
    before = {r["run_id"]: r["finished_at"] for chunk in raw for r in chunk}
    done = subprocess.run(cmd, capture_output=True, timeout=300)
    assert done.returncode == 0, done.stderr.decode()[-500:]
    rows = read_table(out).to_pylist()
    assert len(rows) == len({r["run_id"] for r in rows}) == 6 and all(r["status"] == "ok" for r in rows)
    assert {r["run_id"]: r["finished_at"] for r in rows if r["run_id"] in before} == before
    assert all(r["engine"].startswith("batch (2 trucks") for r in rows)
