"""One judgement of a drive (truckride.truck.metrics.evaluate_drive): the library's seat_report, a
campaign's columns, the environment's ride_metrics and the ISO 2631 calls they stand for give the same
numbers, bit for bit, on the same signals (synthetic, no simulation)."""

import numpy as np
import pytest

from truckride.comfort import evaluate, total_value
from truckride.comfort.iso2631_5 import shock_dose
from truckride.signals import Signals
from truckride.truck.metrics import SEAT, evaluate_drive, segment_channels

CORNERS = ["front_L", "rear_R"]


@pytest.fixture(scope="module")
def sig():
    fs, n = 1000.0, 5000
    t = np.arange(n) / fs
    rng = np.random.default_rng(4)
    ch = {f"{s}_acc_{a}": rng.normal(0, 0.4, n) for s in ("seat", "driver_head", "cab_floor", "frame_rear",
                                                             "frame_mid", "frame_front") for a in "xyz"}
    for i, c in enumerate(CORNERS):
        ch[f"tire_{c}_force"] = 3e4 + 4e3 * np.sin(2 * np.pi * (2 + i) * t) + rng.normal(0, 500, n)
        ch[f"susp_{c}_defl"] = 0.02 * np.sin(2 * np.pi * 1.3 * t + i)
    return Signals(t, ch)


def test_evaluate_drive_is_the_iso_calls(sig):
    e = evaluate_drive(sig, 1.0)
    ev = sig.after(1.0)
    for ch, ax in SEAT.items():
        ref = evaluate(ev[ch], ev.fs, axis=ax, location="seat")
        assert e.seat[ch].to_dict() == ref.to_dict() and e.axis(ax) is e.seat[ch]
    assert e.a_v == total_value([evaluate(ev[ch], ev.fs, axis=ax, location="seat") for ch, ax in SEAT.items()])
    assert list(e.segments) == segment_channels(sig)
    for ch, r in e.segments.items():
        assert r.a_w == evaluate(ev[ch], ev.fs, axis="z", location="seat", spectrum=False).a_w
    f = ev["tire_front_L_force"]
    assert e.tire_dlc(CORNERS)["front_L"] == float(np.std(f) / np.mean(f))
    assert e.tire_liftoff(CORNERS) == {"front_L": 0.0, "rear_R": 0.0}
    assert e.travel_peak(CORNERS)["rear_R"] == float(np.max(np.abs(ev["susp_rear_R_defl"])))
    d = e.shock_dose(exposure_time=8 * 3600.0)
    assert d.s_ed == shock_dose(ev["seat_acc_x"], ev["seat_acc_y"], ev["seat_acc_z"], ev.fs, exposure_time=8 * 3600.0).s_ed
    # the spectrum only adds the seat's 1/3-octave bands
    quick = evaluate_drive(sig, 1.0, segments=False, spectrum=False)
    assert quick.segments == {} and quick.a_v == e.a_v and quick.axis("z").vdv == e.axis("z").vdv


def test_every_caller_gives_the_same_numbers(sig):
    from truckride.env.learn import ride_metrics
    from truckride.experiments.drive import drive_metrics
    from truckride.truck.drive import seat_report

    e = evaluate_drive(sig, 1.0)
    rep = seat_report(sig, run_in=1.0)
    row = drive_metrics(sig, 1.0, CORNERS)
    env = ride_metrics(sig, 1.0, CORNERS)
    for ax in "xyz":
        assert rep[ax].a_w == row[f"seat_{ax}_a_w"] == env[f"a_w_{ax}"] == e.axis(ax).a_w
        assert rep[ax].vdv == row[f"seat_{ax}_vdv"] == e.axis(ax).vdv
    assert rep["a_v"] == row["seat_a_v"] == env["a_v"] == e.a_v
    assert env["tire_dlc"] == float(np.mean([row[f"tire_{c}_dlc"] for c in CORNERS]))
    assert row["frame_mid_z_a_w"] == e.segments["frame_mid_acc_z"].a_w
