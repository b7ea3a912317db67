"""Tire enveloping: the effective road a radial-spring tire follows over short obstacles.

A point follower reads the road under the hub; a real tire envelops an obstacle shorter than its
contact patch and starts to climb a step before the hub reaches it.  The **radial-spring tire**
(Davis 1974; Captain, Boghani & Wormley 1979, "Analytical tire models for dynamic vehicle
simulation", Vehicle System Dynamics 8(1)) fills the tread band between hub and road with radial
springs of equal rate per radian: a ray at angle θ from the vertical, reaching the road at
x + ρ sin θ (ρ = R − δ0, the loaded radius), is compressed by

    δ(θ) = max(0, R − (h − z(x + ρ sin θ)) / cos θ)                                  (1)

with h the hub height and R the free radius, and the tire's vertical force is Σ δ(θ) cos θ Δθ up to
a constant.  The **effective road height** z_e(x) is the height of a flat road on which the tire
at the same hub station carries the same load as on the real road: with the static deflection δ0
(the load the envelope is taken at, as in Schmeitz's "effective road" concept of SWIFT), solve

    F(h*) = F_flat(R − δ0),   z_e = h* − (R − δ0)                                      (2)

for h* (F is piecewise linear and decreasing in h: the root is found exactly from the rays sorted
by where they leave the road, no iteration).  Properties (``tests/terrain/test_terrain_envelope.py``): on a flat
or constant-slope road z_e equals the road to the bisection tolerance; on waves much longer than
the contact length 2a, a = √(2Rδ0 − δ0²) (2a = 0.40 m front, 0.35 m rear for the realistic truck), z_e follows the road;
a cleat shorter than the patch is bridged (its effective height a fraction of its own); a step is
climbed over about the contact length, starting before the hub reaches it.

The tire's vertical rate and damping stay those of the road-follower (``truckride.truck.tires``):
the envelope only changes the road it follows (quasi-static enveloping at the static load, the
usual effective-road simplification: the envelope's own dependence on the dynamic load is not
modelled).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from truckride._jit import jitted
from truckride._validate import in_range, positive
from truckride.errors import InputError

__all__ = ["RAYS", "THETA_MAX", "radial_spring_height", "contact_half_length", "TandemCam", "cam_shape",
           "cam_heights", "tandem_cam_track", "tandem_cam_road", "tandem_cam_gain", "CAM_GRID", "CAM_TABLE",
           "MF_SWIFT_ELLIPSE"]

RAYS = 25  #: radial springs (odd: one ray vertical)
THETA_MAX = np.deg2rad(60.0)  #: [rad] the rays span ±60°: a step ahead meets the tread before the patch


def contact_half_length(r_free: float, deflection: float) -> float:
    """Half the flat-road contact length a = √(2 R δ0 − δ0²) [m] of a tire of free radius R [m]
    deflected by δ0 [m] (the chord of the circle at depth δ0)."""
    R = positive("free radius", r_free, "m")
    d = in_range("static deflection", deflection, 0.0, R, "m")
    return float(np.sqrt(max(2 * R * d - d * d, 0.0)))


def radial_spring_height(height, x, y, *, r_free, deflection, rays: int = RAYS) -> np.ndarray:
    """Effective road height z_e [m] of the radial-spring tire at hub stations ``x`` (eqs. 1–2).

    Parameters
    ----------
    height : callable
        ``height(x, y) -> z`` [m] of the road (arrays, broadcast).
    x, y : array_like
        Hub stations along and across the road [m] (one shape).
    r_free : float or array_like
        Free (unloaded) tire radius R [m], broadcast to ``x``.
    deflection : float or array_like
        Static deflection δ0 [m] (0 < δ0 < R), broadcast to ``x``.
    rays : int
        Radial springs over ±:data:`THETA_MAX` (odd, >= 3).

    Raises
    ------
    InputError
        A deflection outside (0, R), too few rays.
    """
    if isinstance(rays, bool) or not isinstance(rays, int) or rays < 3 or rays % 2 == 0:
        raise InputError(f"rays must be an odd integer >= 3, got {rays!r}")
    x = np.asarray(x, dtype=float)
    y = np.broadcast_to(np.asarray(y, dtype=float), x.shape)
    R = np.broadcast_to(np.asarray(r_free, dtype=float), x.shape)
    d0 = np.broadcast_to(np.asarray(deflection, dtype=float), x.shape)
    if not (np.all(d0 > 0) and np.all(d0 < R)):
        raise InputError("tire static deflection must be in (0, R) at every hub (check the tire load and rate)")
    th = np.linspace(-THETA_MAX, THETA_MAX, rays)
    c, s = np.cos(th), np.sin(th)
    rho = (R - d0)[..., None]
    z = height(x[..., None] + rho * s, y[..., None])  # (..., rays)
    h0 = R - d0
    # Each ray's term of eq. (1) times cos θ is max(0, b − h) with b = z + R cos θ: the load is a
    # piecewise-linear, decreasing function of the hub height h, so eq. (2) has the closed-form root
    # h* = (Σ_{top k} b − F_flat) / k with k the number of rays in contact (the k largest b), exact
    # where a bisection is only near (tested against a bisection).
    b = z + R[..., None] * c
    f_ref = np.maximum(0.0, R[..., None] * c - h0[..., None]).sum(axis=-1)  # flat road at z = 0
    bs = -np.sort(-b, axis=-1)  # descending
    k = np.arange(1, rays + 1)
    hk = (np.cumsum(bs, axis=-1) - f_ref[..., None]) / k  # the root if exactly the top k rays touch
    below = np.concatenate([bs[..., 1:], np.full(bs.shape[:-1] + (1,), -np.inf)], axis=-1)
    ok = (hk <= bs) & (hk >= below)  # the k-th ray touches at h_k, the (k+1)-th does not
    pick = np.argmax(ok, axis=-1)  # the first valid k (ties of equal b give one h)
    return np.take_along_axis(hk, pick[..., None], axis=-1)[..., 0] - h0


# ------------------------------------------------------------------------------ tandem elliptical cam
#: [m] node spacing at which :func:`tandem_cam_road` samples a road given as a function (the cams
#: are exact on the samples' linear interpolant; roads given by their kinks need no sampling)
CAM_GRID = 5e-3


#: MF-Swift's ellipse parameters: the defaults an MF-Tyre 6.x reader takes where a property file's
#: [CONTACT_PATCH] section gives none (MFeval's Julia port ``read_tir.jl``; the MF 6.2 example file
#: of MFeval carries the same four numbers).  ESTIMATE for a truck tire: no truck-tire property file
#: with these parameters was found.  A fitted passenger-car set (205/60R15, r0 0.3135 m) reads
#: SHIFT 0.8328, LENGTH 1.4634, HEIGHT 0.9551, ORDER 1.5257 (a TNO-style file inside a C++ tire
#: library).  How they scale (UNVERIFIED: the property-file comments
#: read "semimajor / semiminor axis of ellipsoid", "scaling of distance between front and rear
#: ellipsoid", "order of ellipsoid"; the MF-Swift manual was not readable here): a_e = LENGTH·r0,
#: b_e = HEIGHT·r0, c_e = ORDER, l_s = SHIFT·a with a the contact half length (an assumption;
#: read as SHIFT·2a the base would double and a 10 mm step be climbed over 0.36 m
#: instead of 0.22 m on the rear tire: l_s + u_H, u_H where e(u) = 10 mm).
MF_SWIFT_ELLIPSE = {"ELLIPS_SHIFT": 0.8, "ELLIPS_LENGTH": 1.0, "ELLIPS_HEIGHT": 1.0, "ELLIPS_ORDER": 1.8}


@dataclass(frozen=True)
class TandemCam:
    """The tandem elliptical cam of one tire (Schmeitz 2004; the effective road of MF-Swift).

    Two equal cams, ``l_s`` apart along the road, roll over the unfiltered road; each is the lower
    half of the super-ellipse (x/a_e)^c_e + (z/b_e)^c_e = 1 and rests on the road without
    penetrating it.  Their lowest points' heights h_f (front, x + l_s/2) and h_r (rear,
    x − l_s/2) give the tire's effective road:

        w = (h_f + h_r) / 2,          β = (h_f − h_r) / l_s                             (3)

    (effective height and effective slope at the hub station x; A. J. C. Schmeitz, PhD thesis,
    TU Delft 2004, and Pacejka, *Tire and Vehicle Dynamics*, ch. 10 — cited, not read here: the
    form is the one their property-file parameters describe).

    Attributes
    ----------
    a_e : float
        Half length of the ellipse [m], > 0.
    b_e : float
        Half height of the ellipse [m], > 0.
    c_e : float
        Exponent of the super-ellipse [-], >= 1 (2: an ellipse).
    l_s : float
        Tandem base: distance between the two cams [m], 0 <= l_s < 2 a_e.
    """

    a_e: float
    b_e: float
    c_e: float
    l_s: float

    def __post_init__(self):
        positive("cam half length a_e", self.a_e, "m")
        positive("cam half height b_e", self.b_e, "m")
        in_range("cam exponent c_e", self.c_e, 1.0, 10.0)
        if not 0.0 <= self.l_s < 2 * self.a_e:
            raise InputError(f"tandem base l_s = {self.l_s:g} m must be in [0, 2 a_e) = [0, {2 * self.a_e:g}) m")

    @classmethod
    def for_tire(cls, r_free: float, deflection: float, *, a_e=None, b_e=None, c_e=None, l_s=None) -> TandemCam:
        """The cam of a tire of free radius ``r_free`` [m] at static deflection ``deflection`` [m];
        each size not given from MF-Swift's relations (:data:`MF_SWIFT_ELLIPSE`):
        a_e = ELLIPS_LENGTH · r0, b_e = ELLIPS_HEIGHT · r0, c_e = ELLIPS_ORDER,
        l_s = ELLIPS_SHIFT · a with a the contact half length at that deflection.

        Raises
        ------
        InputError
            A cam larger than the tire (a_e above its diameter 2 r0 or b_e above its radius r0), a
            deflection outside (0, r0).
        """
        R = positive("free radius", r_free, "m")
        a = contact_half_length(R, deflection)
        p = MF_SWIFT_ELLIPSE
        cam = cls(a_e=p["ELLIPS_LENGTH"] * R if a_e is None else float(a_e),
                  b_e=p["ELLIPS_HEIGHT"] * R if b_e is None else float(b_e),
                  c_e=p["ELLIPS_ORDER"] if c_e is None else float(c_e),
                  l_s=p["ELLIPS_SHIFT"] * a if l_s is None else float(l_s))
        for what, v, top in (("half length a_e", cam.a_e, 2 * R), ("half height b_e", cam.b_e, R)):
            if v > top * (1 + 1e-12):
                raise InputError(f"tandem cam {what} = {v:g} m is larger than the tire (free radius {R:g} m); "
                                 f"allowed: (0, {top:g}] m")
        return cam

    @property
    def reach(self) -> float:
        """How far ahead of and behind the hub station the cams read the road [m]."""
        return 0.5 * self.l_s + self.a_e


def cam_shape(u, a_e: float, b_e: float, c_e: float) -> np.ndarray:
    """Height of the cam's lower half above its lowest point at offset ``u`` [m] (|u| <= a_e):
    e(u) = b_e (1 − (1 − |u/a_e|^c_e)^(1/c_e)); b_e at |u| = a_e (the cam's ends)."""
    r = np.minimum(np.abs(np.asarray(u, dtype=float)) / a_e, 1.0)
    return b_e * (1.0 - (1.0 - r ** c_e) ** (1.0 / c_e))


#: points of the tables of e(u) and e'(u) over [0, a_e] the kernel interpolates (linear: e is off
#: by at most e(a_e / CAM_TABLE) ≈ 5e-9 m near u = 0, where e ~ u^c_e, and less elsewhere)
CAM_TABLE = 20001


def _cam_kernel(xk, zk, g, xq, et, du, a_e, gap, out):
    """Lowest point of one cam resting on the piecewise-linear road (xk, zk) at the sorted stations
    ``xq``: out[i] = max over the road's segments k of max_{y in segment} z(y) − e(|y − x|).

    On a straight segment of slope s, z(y) − e(|y − x|) is concave in y (e is convex), its
    unconstrained maximum at y = x + g_k with e'(|g_k|) = |s| (sign of s): the segment's maximum is
    that point clipped to the segment (and to the cam's span).  Segments are scanned outward from
    the one under the station and the scan stops once the road's highest point within reach (a
    sliding maximum over the kinks) less e at the segment's near end cannot beat the best so far.
    ``et``: e on a uniform table of spacing ``du``; ``gap``: the longest segment.
    """
    n = xk.shape[0]
    nt = et.shape[0]
    dq = np.empty(n, dtype=np.int64)
    head = 0
    tail = 0
    nxt = 0
    k0 = 0
    for i in range(xq.shape[0]):
        x = xq[i]
        while k0 < n - 2 and xk[k0 + 1] <= x:
            k0 += 1
        while nxt < n and xk[nxt] <= x + a_e + gap:  # window of kinks: every segment the cam spans
            while tail > head and zk[dq[tail - 1]] <= zk[nxt]:
                tail -= 1
            dq[tail] = nxt
            tail += 1
            nxt += 1
        while tail > head and xk[dq[head]] < x - a_e - gap:
            head += 1
        top = zk[dq[head]]
        best = -1e300
        for direction in (1, -1):
            k = k0 if direction == 1 else k0 - 1
            while 0 <= k < n - 1:
                xa = xk[k]
                xb = xk[k + 1]
                d = xa - x if direction == 1 else x - xb  # distance to the segment's near end
                if d >= a_e:
                    break
                if d > 0.0:
                    t = d / du
                    j = int(t)
                    ed = et[nt - 1] if j >= nt - 1 else et[j] + (t - j) * (et[j + 1] - et[j])
                    if top - ed <= best:
                        break
                lo = xa if xa > x - a_e else x - a_e
                hi = xb if xb < x + a_e else x + a_e
                y = x + g[k]
                if y < lo:
                    y = lo
                elif y > hi:
                    y = hi
                u = abs(y - x)
                t = u / du
                j = int(t)
                eu = et[nt - 1] if j >= nt - 1 else et[j] + (t - j) * (et[j + 1] - et[j])
                v = zk[k] + (zk[k + 1] - zk[k]) * (y - xa) / (xb - xa) - eu
                if v > best:
                    best = v
                k += direction
        out[i] = best


@functools.lru_cache(maxsize=64)
def _tables(cam: TandemCam):
    """u, e(u) and e'(u) on :data:`CAM_TABLE` points over [0, a_e] (e' monotone from 0: a segment's
    maximiser by inverse lookup)."""
    u = np.linspace(0.0, cam.a_e, CAM_TABLE)
    et = cam_shape(u, cam.a_e, cam.b_e, cam.c_e)
    r = np.minimum(u / cam.a_e, 1.0 - 1e-12)
    ep = (cam.b_e / cam.a_e) * r ** (cam.c_e - 1.0) * (1.0 - r ** cam.c_e) ** (1.0 / cam.c_e - 1.0)
    for a in (u, et, ep):
        a.setflags(write=False)
    return u, et, ep


def _merge_kinks(xk, zk):
    """The kinks (``xk`` non-decreasing [m], ``zk`` [m]) with repeated stations merged into one.

    A track that runs exactly along a heightfield row (the thesis set's ±1 m tracks on a 0.25 m
    grid) crosses each cell's diagonal at a column, so
    :meth:`~truckride.truck.road.HFieldSampler.track` lists that station twice (with one height):
    such a repeat is merged (the higher height kept: the cam rests on the top of a vertical edge).
    Stations that decrease are refused."""
    xk = np.ascontiguousarray(xk, dtype=float)
    zk = np.ascontiguousarray(zk, dtype=float)
    if xk.ndim != 1 or xk.shape != zk.shape or xk.size < 2 or not (np.all(np.isfinite(xk)) and np.all(np.isfinite(zk))):
        raise InputError(f"the road's kinks xk, zk must be two finite 1-D arrays of one length (at least 2), "
                         f"got shapes {xk.shape} and {zk.shape}")
    d = np.diff(xk)
    tol = 1e-12 * max(1.0, float(np.max(np.abs(xk))))
    if np.any(d < -tol):
        k = int(np.flatnonzero(d < -tol)[0])
        raise InputError(f"the road's kinks xk must not decrease; xk[{k + 1}] = {xk[k + 1]:g} m follows "
                         f"xk[{k}] = {xk[k]:g} m")
    if np.all(d > tol):
        return xk, zk
    starts = np.flatnonzero(np.concatenate(([True], d > tol)))
    if starts.size < 2:
        raise InputError(f"the road's kinks xk must span a length; all lie at {xk[0]:g} m")
    return np.ascontiguousarray(xk[starts]), np.ascontiguousarray(np.maximum.reduceat(zk, starts))


def cam_heights(xk, zk, x, cam: TandemCam) -> np.ndarray:
    """Height of one cam's lowest point [m] resting on the road at stations ``x`` [m]: h(x) =
    max_{|u| <= a_e} z(x + u) − e(u) (the grey-scale dilation of the road by the cam), exactly, for
    the piecewise-linear road through the kinks (``xk`` non-decreasing [m], a repeated station merged:
    :func:`_merge_kinks`; ``zk`` [m]) — MuJoCo's
    surface along a track (:meth:`truckride.truck.road.HFieldSampler.track`) or a profile's
    linear interpolant.  Stations whose cam reaches past the road's ends see only the road inside."""
    xk, zk = _merge_kinks(xk, zk)
    x = np.asarray(x, dtype=float)
    order = np.argsort(x.ravel(), kind="stable")
    xq = np.ascontiguousarray(x.ravel()[order])
    u, et, ep = _tables(cam)
    slope = np.diff(zk) / np.diff(xk)
    g = np.sign(slope) * np.interp(np.abs(slope), ep, u)
    if xq.size and (xq[0] < xk[0] - cam.a_e or xq[-1] > xk[-1] + cam.a_e):
        raise InputError(f"cam stations {xq[0]:g}..{xq[-1]:g} m reach beyond the road's {xk[0]:g}..{xk[-1]:g} m "
                         f"by more than the cam's half length {cam.a_e:g} m")
    out = np.empty_like(xq)
    jitted(_cam_kernel)(xk, zk, g, xq, et, float(u[1] - u[0]), float(cam.a_e), float(np.max(np.diff(xk))), out)
    h = np.empty_like(out)
    h[order] = out
    return h.reshape(x.shape)


def tandem_cam_track(xk, zk, x, cam: TandemCam):
    """Effective height w [m] and slope β [-] (eq. 3) at hub stations ``x`` of a tire with ``cam``
    on the piecewise-linear road through the kinks (``xk``, ``zk``) [m] (:func:`cam_heights`)."""
    x = np.asarray(x, dtype=float)
    if cam.l_s == 0:
        e = 1e-4  # one cam: its height, and the slope of its path by a central difference
        h = cam_heights(xk, zk, np.stack([x - e, x, x + e]), cam)
        return h[1], (h[2] - h[0]) / (2 * e)
    h = cam_heights(xk, zk, np.stack([x + 0.5 * cam.l_s, x - 0.5 * cam.l_s]), cam)
    return 0.5 * (h[0] + h[1]), (h[0] - h[1]) / cam.l_s


def tandem_cam_road(height, x, cam: TandemCam, *, grid: float = CAM_GRID):
    """:func:`tandem_cam_track` on a road given as a function ``height(xs) -> z`` [m] along the
    track: the road is taken as its linear interpolant between nodes ``grid`` [m] apart
    (:data:`CAM_GRID`), exact for that interpolant (a road that is itself piecewise linear with
    kinks on the nodes: exact).

    Returns
    -------
    w, beta : ndarray, shape of ``x``
    """
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return np.zeros_like(x), np.zeros_like(x)
    lo, hi = float(x.min()) - cam.reach - 2 * grid, float(x.max()) + cam.reach + 2 * grid
    xg = lo + grid * np.arange(int(np.ceil((hi - lo) / grid)) + 1)
    return tandem_cam_track(xg, height(xg), x, cam)


def tandem_cam_gain(n, l_s: float) -> np.ndarray:
    """Small-amplitude, long-wave gain of the tandem cam on a road of wavenumber ``n`` [cycle/m]:
    cos(π n l_s) — to first order in the road's slope each cam's lowest point follows the road
    (it rides e*(s) above the local plane, e* the cam's convex conjugate: second order), and eq. (3)
    averages the two, l_s apart.  The modal models' enveloping filter
    (:mod:`truckride.modal.spectral`); short waves, which the cams bridge, are attenuated further
    (nonlinear: amplitude dependent)."""
    return np.cos(np.pi * np.asarray(n, dtype=float) * float(l_s))
