"""Drives of hours: periodic road and streamed metrics (truckride.truck.longdrive).

References: the in-memory path on the same samples — the streamed seat metrics equal
``evaluate(..., method="iir")`` of the whole record to round-off (the weighting state is carried
across chunks, comfort/streaming.py), the tire and travel statistics equal numpy's over the
record, the written block means equal the record's; and a periodic road equals the same period
tiled into a long road (the wrap moves the read point by round-off only).
"""

import json
from pathlib import Path

import numpy as np
import pytest

from truckride.cli import main
from truckride.comfort import evaluate
from truckride.params import load_params
from truckride.terrain import RoadProfile, close_period, generate_road, to_heightfield
from truckride.truck.longdrive import drive_streamed
from truckride.truck.semi_active import make_truck_plugin
from truckride.truck.simulate import TruckSimulation

P = load_params("realistic")
#: the realistic set with its box body welded to the frame as a spread payload (before issue 11 item 1):
#: the tests below that were measured on it keep its numbers
WELDED = load_params(str(Path(__file__).resolve().parents[1] / "data" / "realistic_welded_payload.toml"))
V = 60 / 3.6
ROAD = generate_road("C", length=120.0, dx=0.05, seed=3)


def _periodic_sim(T):
    return TruckSimulation(P, to_heightfield(close_period(ROAD), cell_y=0.25), speed=V, duration=T, periodic=True)


def test_periodic_road_equals_the_period_tiled():
    """15 s at 60 km/h = 250 m: the 120 m period is wrapped twice."""
    reps, per = 4, ROAD.x[-1] + 0.05
    x = np.concatenate([ROAD.x + i * per for i in range(reps)] + [[reps * per]])
    zl = np.concatenate([ROAD.z_left] * reps + [[ROAD.z_left[0]]])
    zr = np.concatenate([ROAD.z_right] * reps + [[ROAD.z_right[0]]])
    tiled = to_heightfield(RoadProfile(x, zl, zr, dict(ROAD.meta)), cell_y=0.25)
    a = _periodic_sim(15.0).run()
    b = TruckSimulation(P, tiled, speed=V, duration=15.0).run()
    for ch in ("road_front_L", "road_rear_R", "seat_acc_z", "frame_mid_acc_z", "tire_rear_L_force"):
        np.testing.assert_allclose(a[ch], b[ch], rtol=0, atol=1e-9 * np.max(np.abs(b[ch])), err_msg=ch)
    np.testing.assert_array_equal(a["hub_front_L_x"], b["hub_front_L_x"])  # the hubs really travel 250 m


@pytest.mark.parametrize("controller", [None, "skyhook"])
def test_streamed_metrics_equal_the_in_memory_ones(tmp_path, controller, monkeypatch):
    import truckride.truck.longdrive as ld

    monkeypatch.setattr(ld, "CHUNK_PERIODS", 1700)  # several chunks in a short drive
    from truckride.truck.engines import rollout

    monkeypatch.setattr(rollout, "CHUNK_STEPS", 1700)
    T, run_in = 6.0, 1.0
    sim = _periodic_sim(T)
    mk = (lambda: make_truck_plugin(P, controller, log=False)[0]) if controller else (lambda: None)
    rec = tmp_path / "sig.npy"
    res = drive_streamed(sim, mk(), run_in=0.0, segments=["driver_head_acc_z"], record=rec, record_rate=10.0)
    ref = sim.run(plugin=mk())
    for r, ax in zip(res.seat, "xyz", strict=True):
        e = evaluate(ref[f"seat_acc_{ax}"], ref.fs, axis=ax, location="seat", method="iir", spectrum=False)
        assert r.a_w == pytest.approx(e.a_w, rel=1e-9) and r.vdv == pytest.approx(e.vdv, rel=1e-9)
    e = evaluate(ref["driver_head_acc_z"], ref.fs, axis="z", location="seat", method="iir", spectrum=False)
    assert res.segments["driver_head_acc_z"].a_w == pytest.approx(e.a_w, rel=1e-9)
    for c in sim.corners:
        F = ref[f"tire_{c}_force"]
        assert res.tire_dlc[c] == pytest.approx(F.std() / F.mean(), rel=1e-9)
        assert res.travel_peak[c] == pytest.approx(np.abs(ref[f"susp_{c}_defl"]).max(), rel=1e-12)
    # the written file: 10 Hz means of blocks of 100 control instants, float32
    arr = np.load(rec)
    names = sim.channel_names()
    j = names.index("seat_acc_z")
    want = ref["seat_acc_z"][:arr.shape[0] * 100].reshape(-1, 100).mean(axis=1)
    np.testing.assert_allclose(arr[:, j], want, rtol=1e-5, atol=1e-6)
    from truckride.range_checks import truck_range_warnings

    assert res.warnings == truck_range_warnings(ref, P)  # the streamed statistics give the same warnings
    # with a run-in the sums leave it out
    res2 = drive_streamed(sim, mk(), run_in=run_in)
    F = ref.after(run_in)["tire_front_L_force"]
    assert res2.tire_dlc["front_L"] == pytest.approx(F.std() / F.mean(), rel=1e-6)
    assert not list(tmp_path.glob(".*.tmp"))


def test_drive_cli_streams_long_drives(capsys, tmp_path):
    assert main(["drive", "--duration", "4", "--run-in", "1", "--stream", "--json", "--out", str(tmp_path)]) == 0
    out = json.loads(capsys.readouterr().out)
    # compiled: the realistic truck's lateral tires follow the loads every period (rollout cannot)
    assert out["engine"] == "compiled" and out["streamed"]["road_period_m"] == pytest.approx(2000.05)
    assert out["seat"]["z"]["a_w"] > 0 and (tmp_path / "signals_10Hz.npy").exists()
    for extra in (["--video", str(tmp_path / "v.mp4")], ["--compare-passive", "--controller", "skyhook"]):
        assert main(["drive", "--duration", "700", *extra]) == 2
        err = capsys.readouterr().err
        assert "long drives stream their metrics" in err and len(err.strip().splitlines()) == 1


def test_streamed_range_warnings_equal_the_in_memory_ones():
    """Class H at 100 km/h lifts tires and reaches the stops: the streamed drive's warnings, from its
    running counts, are the in-memory truck_range_warnings of the same record, word for word."""
    from truckride.range_checks import truck_range_warnings

    road = generate_road("H", length=150.0, dx=0.05, seed=5)
    # the welded-payload set: the built-in one (body on mounts) goes unstable on this road at the
    # model's 1 ms, which `drive` handles by its half-step rerun (test_truck_cli), not this test
    sim = TruckSimulation(WELDED, to_heightfield(close_period(road), cell_y=0.25), speed=100 / 3.6, duration=3.0,
                          periodic=True)
    res = drive_streamed(sim, None, run_in=0.0)
    ref = truck_range_warnings(sim.run(), WELDED)
    assert res.warnings and res.warnings == ref


@pytest.mark.slow
def test_streamed_stationarity_equals_the_in_memory_one():
    """A 64 s drive (6 windows after the run-in): the streamed window statistics, fed chunk by chunk,
    are the in-memory acc_stationarity of the same record after the same run-in."""
    from truckride.range_checks import acc_stationarity

    sim = _periodic_sim(64.0)
    res = drive_streamed(sim, None, run_in=2.0)
    ref = acc_stationarity(sim.run().after(2.0))
    assert res.stationarity.keys() == ref.keys() and len(ref) == 30
    for ch, r in ref.items():
        np.testing.assert_allclose(res.stationarity[ch].window_rms, r.window_rms, rtol=1e-12)
        assert res.stationarity[ch].stationary == r.stationary
        assert res.stationarity[ch].bandwidth_hz == pytest.approx(r.bandwidth_hz, rel=1e-9)
