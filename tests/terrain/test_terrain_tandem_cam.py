"""Schmeitz's tandem elliptical cam (truckride.terrain.envelope, eq. 3), against closed forms.

References, derived here from the cam's definition (the lowest point of the super-ellipse
(x/a_e)^c_e + (z/b_e)^c_e = 1 resting on the road: h(x) = max_u z(x + u) − e(u), e(u) =
b_e (1 − (1 − |u/a_e|^c_e)^(1/c_e)); w = (h_f + h_r)/2, β = (h_f − h_r)/l_s, Schmeitz & Pacejka 2004):

* a plane z = s x: h = z + e*(s) with e*(s) = max_u (s u − e(u)) the cam's convex conjugate, so the
  effective slope is s exactly and the height a constant offset above the plane;
* a step of height H at x = 0: h(x) = max(0, H − e(−x)) for x < 0, H beyond: the cam starts to climb
  where e(−x) = H, ahead of the hub;
* a flat-topped cleat H × ℓ: h = H over the top, H − e(|x| − ℓ/2) beside it;
* long waves: each cam follows the road (its curvature below the cam's), the two average it over
  l_s: gain cos(π n l_s) (the modal models' filter, ``tandem_cam_gain``), phase kept.

Tolerances: on a road given by its kinks (a step's face, a cleat's corners) the module's maximum of
each straight piece is exact up to its table of e(u) (CAM_TABLE points: ~1e-8 m), so 1e-7 m; a
road given as a function is sampled every CAM_GRID = 5 mm first; on smooth roads the cams ride above the local plane by the conjugate offset 0 <= e*(s) (about
(b_e/c_e)·(s a_e/b_e)^(c_e/(c_e−1)): 9e-5 m at a 3 % slope), the one departure from the linear filter.
"""

import numpy as np
import pytest

from truckride.errors import InputError
from truckride.params import load_params
from truckride.terrain.envelope import (
    CAM_GRID,
    MF_SWIFT_ELLIPSE,
    TandemCam,
    cam_heights,
    cam_shape,
    contact_half_length,
    tandem_cam_gain,
    tandem_cam_road,
    tandem_cam_track,
)

R, D0 = 0.53, 0.03  # the realistic truck's rear tire: free radius and static deflection [m]
CAM = TandemCam.for_tire(R, D0)
X = np.linspace(-1.0, 1.0, 2001)


TOL = 1e-7  # m: the kernel's e(u) table; the closed forms below are exact


def _kinks(*corners):
    """A piecewise-linear road through ``corners`` (x, z), extended flat to ±10 m; a vertical face
    is two corners 1 µm apart (its e(u) difference over 1 µm is below 1e-9 m)."""
    xs, zs = zip(*corners, strict=True)
    return np.array([-10.0, *xs, 10.0]), np.array([zs[0], *zs, zs[-1]])


def _conjugate(s, cam=CAM):
    """e*(s) = max_u (|s| u − e(u)) [m]: how far the cam's lowest point rides above a plane of slope s."""
    u = np.linspace(0, cam.a_e, 400001)
    return float(np.max(abs(s) * u - cam_shape(u, cam.a_e, cam.b_e, cam.c_e)))


def _h_step(x, H, cam):
    return np.where(x >= 0, H, np.maximum(0.0, H - cam_shape(-x, cam.a_e, cam.b_e, cam.c_e)))


def test_mf_swift_sizes_for_the_truck_tire():
    a = contact_half_length(R, D0)
    assert CAM.a_e == pytest.approx(MF_SWIFT_ELLIPSE["ELLIPS_LENGTH"] * R)
    assert CAM.b_e == pytest.approx(MF_SWIFT_ELLIPSE["ELLIPS_HEIGHT"] * R)
    assert CAM.c_e == MF_SWIFT_ELLIPSE["ELLIPS_ORDER"]
    assert CAM.l_s == pytest.approx(0.8 * a) and 0.13 < CAM.l_s < 0.15  # 0.8 x the 0.176 m half length


def test_flat_road_and_planes_keep_their_slope():
    w, b = tandem_cam_road(lambda x: np.full_like(x, 0.04), X, CAM)
    np.testing.assert_allclose(w, 0.04, atol=1e-15)
    np.testing.assert_array_equal(b, 0.0)
    for s in (0.01, 0.05, -0.08):
        w, b = tandem_cam_road(lambda x, s=s: s * x, X, CAM)
        np.testing.assert_allclose(b, s, atol=1e-12)  # effective slope exact
        off = w - s * X
        assert np.ptp(off) < 1e-12  # a constant offset above the plane ...
        conj = _conjugate(s)  # ... the conjugate e*(s), to the grid's resolution: a node next to the
        # continuous contact point u* is within one spacing of it
        assert 0 <= off[0] <= conj + 1e-12
        assert off[0] == pytest.approx(conj, abs=TOL)  # exact on the planes' straight pieces


@pytest.mark.parametrize("H", [0.01, 0.05])
def test_a_step_is_climbed_from_ahead_of_the_hub_on_the_closed_form(H):
    w, b = tandem_cam_track(*_kinks((-1e-6, 0.0), (0.0, H)), X, CAM)
    ls = CAM.l_s
    ref = 0.5 * (_h_step(X + ls / 2, H, CAM) + _h_step(X - ls / 2, H, CAM))
    np.testing.assert_allclose(w, ref, atol=TOL)
    ref_b = (_h_step(X + ls / 2, H, CAM) - _h_step(X - ls / 2, H, CAM)) / ls
    np.testing.assert_allclose(b, ref_b, atol=2 * TOL / ls)
    # the climb starts where the front cam's end meets the edge, u_H = a_e (1 − (1 − H/b_e)^c)^(1/c)
    u_H = CAM.a_e * (1 - (1 - H / CAM.b_e) ** CAM.c_e) ** (1 / CAM.c_e)
    start = X[np.argmax(w > 1e-9)]
    assert start == pytest.approx(-(ls / 2 + u_H), abs=1e-3)  # X is 1 mm apart
    assert start < -0.1  # well ahead of the hub
    # the effective slope integrates to the step, peaks below the point follower's infinite slope
    assert np.trapezoid(b, X) == pytest.approx(H, rel=2e-3)


def test_a_cleat_is_seen_as_a_smooth_wider_lower_hump():
    H, ell = 0.02, 0.02

    def h_cleat(x):
        d = np.abs(x) - ell / 2
        return np.where(d <= 0, H, np.maximum(0.0, H - cam_shape(d, CAM.a_e, CAM.b_e, CAM.c_e)))

    w, b = tandem_cam_track(*_kinks((-ell / 2 - 1e-6, 0.0), (-ell / 2, H), (ell / 2, H), (ell / 2 + 1e-6, 0.0)), X, CAM)
    ref = 0.5 * (h_cleat(X + CAM.l_s / 2) + h_cleat(X - CAM.l_s / 2))
    np.testing.assert_allclose(w, ref, atol=TOL)
    width_cam = np.ptp(X[w > 0.01 * H])
    assert width_cam > 10 * ell  # spread over ~ l_s + 2 u_H
    assert w.max() < 0.75 * H  # the cams lift only 70 % of the cleat: they straddle it
    assert np.max(np.abs(b)) < 0.5  # the point follower's slope is a pair of steps (infinite)


def test_a_function_road_is_its_5mm_interpolant():
    """tandem_cam_road samples a function every CAM_GRID and is exact for that interpolant."""
    road = lambda x: 0.01 * np.sin(7 * x) + 0.02 * (x > 0.3)  # noqa: E731
    w, b = tandem_cam_road(road, X, CAM)
    lo = X.min() - CAM.reach - 2 * CAM_GRID
    xs = lo + CAM_GRID * np.arange(int(np.ceil((X.max() + CAM.reach + 2 * CAM_GRID - lo) / CAM_GRID)) + 1)
    w2, b2 = tandem_cam_track(xs, road(xs), X, CAM)
    np.testing.assert_array_equal(w, w2)
    np.testing.assert_array_equal(b, b2)
    # and against a brute-force dilation of the interpolant on a 0.1 mm grid (another algorithm)
    u = np.arange(-CAM.a_e, CAM.a_e + 5e-5, 1e-4)
    e = cam_shape(u, CAM.a_e, CAM.b_e, CAM.c_e)
    sel = X[::50]
    brute = np.array([np.max(np.interp(q + u, xs, road(xs)) - e) for q in sel])
    got = cam_heights(xs, road(xs), sel, CAM)
    # the brute force misses a contact between its points by at most e'·1e-4 ≈ 3e-5 m
    assert np.all(got >= brute - 1e-9) and np.all(got - brute < 4e-5)


def test_long_waves_pass_with_the_gain_cos_pi_n_ls():
    rng = np.random.default_rng(3)
    lam = np.array([4.0, 7.0, 12.0, 25.0, 50.0])
    amp = 0.004 * (lam / 4.0)  # slopes 2π A/λ = 6e-3 each: the conjugate offset stays below 1e-5 m
    ph = rng.uniform(0, 2 * np.pi, lam.size)
    xs = np.linspace(0, 60, 6001)

    def road(x):
        return sum(a * np.sin(2 * np.pi * x / L + p) for a, L, p in zip(amp, lam, ph, strict=True))

    w, b = tandem_cam_road(road, xs, CAM)
    G = tandem_cam_gain(1.0 / lam, CAM.l_s)
    ref = sum(g * a * np.sin(2 * np.pi * xs / L + p) for g, a, L, p in zip(G, amp, lam, ph, strict=True))
    off = w - ref
    # what is left is the cams' ride above the local road plane, 0 <= off <= e*(|z'|max) (~ |s|^2.25)
    bound = _conjugate(np.max(np.abs(np.gradient(road(xs), xs)))) + 1e-6
    assert bound < 1e-4  # m, against a 0.1 m road: the filter is the linear one
    assert np.all(off >= -1e-6) and np.all(off <= bound)
    # the gain is the average of two points l_s apart (eq. 3), evaluated on the road itself
    two_points = 0.5 * (road(xs - CAM.l_s / 2) + road(xs + CAM.l_s / 2))
    np.testing.assert_allclose(two_points, ref, rtol=0, atol=1e-12)
    # the 4 m wave's gain fitted from the cams' ride w (least squares on the five waves, ends cut):
    # its attenuation, 0.6 %, against 1 − cos(π l_s/λ); measured 6e-5 relative (leakage between the
    # waves over the 50 m window and the conjugate offset), 2e-3 allowed
    m = (xs > 5.0) & (xs < 55.0)
    basis = [np.ones(m.sum())] + [f(2 * np.pi * xs[m] / L + p) for L, p in zip(lam, ph, strict=True)
                                  for f in (np.sin, np.cos)]
    c, *_ = np.linalg.lstsq(np.column_stack(basis), w[m], rcond=None)
    gain_4m = float(np.hypot(c[1], c[2]) / amp[0])
    assert 1 - gain_4m == pytest.approx(1 - np.cos(np.pi * CAM.l_s / 4.0), rel=2e-3)
    assert 1 - gain_4m == pytest.approx(0.0061, abs=1e-4)  # 0.6 % at 4 m


def test_bad_cams_are_refused():
    with pytest.raises(InputError, match="larger than the tire"):
        TandemCam.for_tire(R, D0, b_e=0.7)
    with pytest.raises(InputError, match="larger than the tire"):
        TandemCam.for_tire(R, D0, a_e=1.2)
    with pytest.raises(InputError, match="tandem base"):
        TandemCam(0.5, 0.5, 1.8, 1.2)
    with pytest.raises(InputError, match="exponent"):
        TandemCam(0.5, 0.5, 0.5, 0.1)
    with pytest.raises(InputError, match="reach beyond the road"):  # no road under the cam
        cam_heights(np.array([0.0, 1.0]), np.zeros(2), np.array([2.0]), CAM)


def test_params_choose_the_road_the_tires_follow():
    p = load_params("realistic")
    assert p.tire_envelope == "cam" and load_params("thesis").tire_envelope == "point"
    assert p.with_tire_envelope("point").tire_envelope == "point"
    with pytest.raises(InputError, match="tire envelope"):
        p.with_tire_envelope("spline")
    import dataclasses

    with pytest.raises(InputError, match="same road"):
        p.replace(axles=(p.axles[0], dataclasses.replace(p.axles[1], tire=dataclasses.replace(
            p.axles[1].tire, envelope="point"))))
