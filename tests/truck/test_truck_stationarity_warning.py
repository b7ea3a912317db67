"""The drive's non-stationary-response warning (truckride.range_checks.acc_stationarity), on
synthetic records with the truck's channel names: no simulation."""

import numpy as np
import scipy.signal

from truckride.params import load_params
from truckride.range_checks import (
    STATIONARITY_MIN_WINDOWS,
    acc_stationarity,
    truck_warnings_from_stats,
)
from truckride.signals import Signals

FS = 200.0
P = load_params("realistic")


def _signals(duration, wander=False, seed=0):
    rng = np.random.default_rng(seed)
    n = int(duration * FS)
    t = np.arange(n) / FS
    sos = scipy.signal.butter(4, [1.0, 40.0], btype="band", fs=FS, output="sos")
    ch = {f"{s}_acc_{a}": scipy.signal.sosfilt(sos, rng.standard_normal(n)) for s in ("seat", "frame_mid") for a in "xz"}
    if wander:  # the frame's amplitude wanders by 3x over the run (issue 20's frame_mid_acc_z)
        ch["frame_mid_acc_z"] *= 1.0 + 2.0 * np.sin(np.pi * t / duration)
    ch["tire_front_L_force"] = np.full(n, 3e4)  # not an acceleration: not judged
    return Signals(t, ch, {k: "m/s^2" for k in ch}, {})


def test_wandering_channel_warns_in_the_drive_format():
    st = acc_stationarity(_signals(150.0, wander=True))
    assert set(st) == {"seat_acc_x", "seat_acc_z", "frame_mid_acc_x", "frame_mid_acc_z"}
    lines = truck_warnings_from_stats({}, {}, P, stationarity=st)
    assert len(lines) == 1, lines
    r = st["frame_mid_acc_z"]
    assert lines[0].startswith(f"non-stationary response in frame_mid_acc_z (window r.m.s. from "
                               f"{r.window_rms.min():.3g} to {r.window_rms.max():.3g} m/s^2 over 15 windows of 10 s): ")
    assert r.ratio > r.bound  # a 3x wander of a broadband response is far beyond its bound


def test_stationary_drive_does_not_warn_and_short_drive_is_not_judged():
    assert truck_warnings_from_stats({}, {}, P, stationarity=acc_stationarity(_signals(150.0))) == []
    short = _signals(10.0 * STATIONARITY_MIN_WINDOWS - 0.5, wander=True)
    assert acc_stationarity(short) == {}
