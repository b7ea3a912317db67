"""Issue 24: repeated kinks of a track on a heightfield row (item 23), huge level crossings (19),
obstacle magnitudes (20) and reach (5)."""

import time

import numpy as np
import pytest

from truckride.errors import InputError
from truckride.terrain import check_reachable, parse_event
from truckride.terrain.envelope import TandemCam, cam_heights, tandem_cam_track
from truckride.terrain.obstacles import level_crossing


def test_repeated_kinks_are_merged_not_refused():
    """A track exactly on a row lists each column twice (one height): the cam reads the same road."""
    cam = TandemCam.for_tire(0.53, 0.03)
    xk = np.arange(0.0, 10.0, 0.05)
    zk = 0.01 * np.sin(xk)
    x = np.linspace(3.0, 7.0, 41)
    twice_x, twice_z = np.repeat(xk, 2)[:-1], np.repeat(zk, 2)[:-1]
    np.testing.assert_array_equal(tandem_cam_track(twice_x, twice_z, x, cam)[0], tandem_cam_track(xk, zk, x, cam)[0])
    with pytest.raises(InputError, match=r"must not decrease; xk\[2\] = 0.05 m follows xk\[1\] = 0.1 m"):
        cam_heights(np.array([0.0, 0.1, 0.05, 0.2]), np.zeros(4), x, cam)


def test_crossing_with_a_billion_tracks_is_fast_and_unchanged():
    x = np.linspace(0.0, 18.0, 1801)  # the 5th railway track begins at 5 + 4 x 3.4 = 18.6 m
    t0 = time.perf_counter()
    z = level_crossing(x, at=5.0, tracks=10**9)
    assert time.perf_counter() - t0 < 1.0
    # only the tracks under the stations are drawn: the same rails as a 4-track crossing there
    np.testing.assert_array_equal(level_crossing(x, at=5.0, tracks=4), z)
    assert z.min() == -0.05 and np.count_nonzero(z) > 50
    ob = parse_event("crossing:at=10,tracks=1e9")  # parsing runs the function once: no loop of 1e9
    assert ob.extent()[1] > 1e9


@pytest.mark.parametrize("spec, match", [
    ("joint:at=20,step=1e6", r"event joint: step = 1e\+06 m is beyond any road obstacle; allowed: \|step\| <= 0.5 m"),
    ("hump:at=20,height=2", r"height = 2 m .* <= 0.5 m"),
    ("pothole:at=20,depth=0.8", r"depth = 0.8 m"),
    ("crossing:at=20,offset=-3", r"offset = -3 m"),
    ("ramp:at=20,height=9,length=10", r"gradient of 90 %; allowed: at most 30 %"),
])
def test_magnitudes_refused_before_the_road(spec, match):
    with pytest.raises(InputError, match=match):
        parse_event(spec)


def test_reach():
    check_reachable(["hump:at=6"], 6.0, 56.0)
    with pytest.raises(InputError, match=r"event hump at 5 m lies behind the start: the front axle starts at 6.00 m"):
        check_reachable(["hump:at=5"], 6.0, 56.0)
    with pytest.raises(InputError, match=r"beyond the end of the run: the front axle drives from 6.00 to 56.00 m"):
        check_reachable([parse_event("cleat:at=60")], 6.0, 56.0)
