"""What road each tire follows: one model per tire model, on MuJoCo's surface, with wrappers.

The road-follower tires (:mod:`truckride.truck.tires`, eq. 2) are fed a road height and slope at
their hubs.  Which road is the tire model's (:data:`truckride.truck.setup.TIRE_MODELS`):

* :class:`PointRoad` — MuJoCo's surface under the hub;
* :class:`PatchRoad` — its mean over a fixed contact patch of length ℓ (Cebon 1999, ch. 5:
  a wavelength λ passes with gain sinc(ℓ/λ));
* :class:`CamRoad` — the effective road of each tire's tandem elliptical cam (Schmeitz 2004,
  :func:`truckride.terrain.envelope.tandem_cam_track`);
* :class:`RadialRoad` — the effective road of the radial-spring tire at its static deflection
  (:func:`truckride.terrain.envelope.radial_spring_height`).

Two wrappers change what every model reads, not how: :class:`PeriodicSurface` makes the
heightfield repeat with its length (a drive of any length on one period of an ISO 8608 road:
memory flat in the drive's length), and :class:`TwinTracks` gives a twin pair the mean of its two
tires' tracks.  Each model reads one track per point (:meth:`RoadModel.track`) and gives a run's
schedule block (:meth:`RoadModel.block`): at constant speed V the hubs pass
x_h(t_k) = x_h(0) + V t_k, so the road under them is a function of time only.
"""

from __future__ import annotations

import numpy as np

__all__ = ["RoadModel", "PointRoad", "PatchRoad", "CamRoad", "RadialRoad", "PeriodicSurface", "TwinTracks",
           "road_model"]


class PeriodicSurface:
    """The heightfield ``surface`` repeated with period ``P`` from ``x0`` [m]: z((x − x0) mod P).

    Its first and last samples must be equal (one period of a harmonic road with its first
    sample appended: :func:`truckride.terrain.generate_road` is periodic on its FFT grid)."""

    def __init__(self, surface, x0: float, period: float):
        self.surface, self.x0, self.period = surface, float(x0), float(period)
        self.dx = surface.dx

    def _wrap(self, x):
        return self.x0 + np.mod(x - self.x0, self.period)

    def height_slope(self, x, y):
        return self.surface.height_slope(self._wrap(x), y)

    def height(self, x, y):
        return self.surface.height(self._wrap(x), y)

    def track(self, y: float, lo: float, hi: float):
        """The surface's kinks along the track y from ``lo`` to ``hi`` [m]: the period's kinks repeated."""
        x0, P = self.x0, self.period
        xk, zk = self.surface.track(y, x0, x0 + P)
        m0, m1 = int(np.floor((lo - x0) / P)), int(np.floor((hi - x0) / P))
        xs = [xk[:-1] + m * P for m in range(m0, m1 + 1)] + [xk[-1:] + m1 * P]
        zs = [zk[:-1]] * (m1 - m0 + 1) + [zk[-1:]]
        return np.concatenate(xs), np.concatenate(zs)


class RoadModel:
    """A tire model's road on ``surface`` (an :class:`~truckride.truck.road.HFieldSampler` or a
    :class:`PeriodicSurface`).  Subclasses give :meth:`track`."""

    def __init__(self, surface):
        self.surface = surface

    def track(self, x, y, cols, slope: bool = True):
        """Height [m] and slope [-] at the points (x, y), one track each; ``cols``: the corners of the
        last axis (None: all); ``slope=False``: the slope may be None."""
        raise NotImplementedError

    def block(self, hub_x0, hub_y, speed: float, dt: float, k0: int, k1: int, at):
        """Road height and slope under the hubs at the control instants k0 … k1 − 1, each
        (k1 − k0, n_corners): the hubs at ``hub_x0`` + V t_k on the lanes ``hub_y``; ``at`` reads
        the road (:meth:`TwinTracks.at`)."""
        hub_x = hub_x0[None, :] + speed * (np.arange(k0, k1)[:, None] * dt)
        return at(hub_x, np.broadcast_to(hub_y[None, :], hub_x.shape))


class PointRoad(RoadModel):
    """MuJoCo's surface under the hub."""

    def track(self, x, y, cols, slope=True):
        z, sx, _ = self.surface.height_slope(x, y)
        return z, sx


class PatchRoad(RoadModel):
    """The surface's mean over a contact patch of ``length`` [m] and the slope across it."""

    def __init__(self, surface, length: float):
        super().__init__(surface)
        self.length = float(length)

    def track(self, x, y, cols, slope=True):
        # trapezoidal mean over the patch at ≤ a quarter cell spacing (the surface is piecewise
        # linear between nodes: the mean is exact to O((dx/4)²) of its kinks)
        smp = self.surface
        half = 0.5 * self.length
        npts = 2 * int(np.ceil(half / (0.25 * smp.dx))) + 1
        offs = np.linspace(-half, half, npts)
        w = np.full(npts, 1.0)
        w[[0, -1]] = 0.5
        w /= w.sum()
        z = np.zeros(np.shape(x))
        for o, wk in zip(offs, w, strict=True):
            z += wk * smp.height(x + o, y)
        sx = (smp.height(x + half, y) - smp.height(x - half, y)) / self.length
        return z, sx


class CamRoad(RoadModel):
    """Each corner's tandem cam (``cams[c]``, :meth:`~truckride.params.TireParams.tandem_cam`) on the
    surface's kinks along its track (eq. 3 of :mod:`truckride.terrain.envelope`)."""

    def __init__(self, surface, cams):
        super().__init__(surface)
        self.cams = cams

    def track(self, x, y, cols, slope=True):
        from truckride.terrain.envelope import tandem_cam_track

        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        shape = np.broadcast_shapes(x.shape, y.shape)
        x, y = np.broadcast_to(x, shape), np.broadcast_to(y, shape)
        cols = range(shape[-1]) if cols is None else cols
        z, sx = np.empty(shape), np.empty(shape)
        for j, c in enumerate(cols):
            reach = self.cams[c].reach + 0.1
            xj = x[..., j]
            # a track's y is its first station's
            xk, zk = self.surface.track(float(y.reshape(-1, shape[-1])[0, j]), float(xj.min()) - reach,
                                        float(xj.max()) + reach)
            z[..., j], sx[..., j] = tandem_cam_track(xk, zk, xj, self.cams[c])
        return z, sx


class RadialRoad(RoadModel):
    """The radial-spring tire's effective road at free radius ``r_free`` and static ``deflection``
    per corner [m]; slope by a central difference over ±2.5 mm."""

    def __init__(self, surface, r_free, deflection):
        super().__init__(surface)
        self.r_free, self.deflection = np.asarray(r_free, dtype=float), np.asarray(deflection, dtype=float)

    def track(self, x, y, cols, slope=True):
        from truckride.terrain.envelope import radial_spring_height

        R, d0 = self.r_free, self.deflection
        if cols is not None:
            R, d0 = R[cols], d0[cols]
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        shape = np.broadcast_shapes(x.shape, y.shape)
        x, y = np.broadcast_to(x, shape), np.broadcast_to(y, shape)
        Rb, db = np.broadcast_to(R, shape), np.broadcast_to(d0, shape)
        h = self.surface.height
        if not slope:
            return radial_spring_height(h, x, y, r_free=Rb, deflection=db), None
        e = 2.5e-3
        xs = np.stack([x - e, x, x + e])
        z3 = radial_spring_height(h, xs, np.broadcast_to(y, xs.shape), r_free=np.broadcast_to(Rb, xs.shape),
                                  deflection=np.broadcast_to(db, xs.shape))
        return z3[1], (z3[2] - z3[0]) / (2 * e)

    def block(self, hub_x0, hub_y, speed, dt, k0, k1, at):
        # the effective road at the instants k0 − 1 … k1 and its slope as the central difference of
        # neighbouring instants, 2 V T_c apart (33 mm at 60 km/h, inside the envelope's own
        # smoothing over the contact length): a third of the ray evaluations of a stencil
        xe = hub_x0[None, :] + speed * (np.arange(k0 - 1, k1 + 1)[:, None] * dt)
        ze = at(xe, np.broadcast_to(hub_y[None, :], xe.shape), slope=False)[0]
        return ze[1:-1], (ze[2:] - ze[:-2]) / (2 * speed * dt)


class TwinTracks:
    """A road model read per corner, a twin pair (``twin_half`` > 0 [m], half its dual spacing)
    following the mean of its two tires' tracks at y ± ``twin_half``."""

    def __init__(self, model: RoadModel, twin_half):
        self.model = model
        self.twin_half = np.asarray(twin_half, dtype=float)

    def at(self, x, y, *, slope: bool = True):
        """Road height [m] and slope [-] at the hubs' world points (last axis: the corners)."""
        twins = self.twin_half > 0
        track = self.model.track
        if not twins.any():
            return track(x, y, None, slope)
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        shape = np.broadcast_shapes(x.shape, y.shape)
        x, y = np.broadcast_to(x, shape), np.broadcast_to(y, shape)
        z, sx = np.empty(shape), np.empty(shape)
        single = np.nonzero(~twins)[0]
        if single.size:
            z[..., single], sx[..., single] = track(x[..., single], y[..., single], single, slope)
        pair = np.nonzero(twins)[0]
        o = self.twin_half[pair]
        zi, si = track(x[..., pair], y[..., pair] - o, pair, slope)
        zo, so = track(x[..., pair], y[..., pair] + o, pair, slope)
        z[..., pair] = 0.5 * (zi + zo)
        if si is None:
            return z, None
        sx[..., pair] = 0.5 * (si + so)
        return z, sx

    def block(self, hub_x0, hub_y, speed: float, dt: float, k0: int, k1: int):
        """:meth:`RoadModel.block` of the wrapped model, read through :meth:`at`."""
        return self.model.block(hub_x0, hub_y, speed, dt, k0, k1, self.at)


def road_model(kind: str, sampler, *, patch: float = 0.0, cams=None, r_free=None, deflection=None,
               period: tuple[float, float] | None = None, twin_half) -> TwinTracks:
    """The road of tire model ``kind`` (``point``, ``patch``, ``cam``, ``radial``) on ``sampler``,
    repeated with ``period`` = (x0, P) [m] where given, read per corner by :class:`TwinTracks`."""
    surface = sampler if period is None else PeriodicSurface(sampler, *period)
    if kind == "cam":
        model = CamRoad(surface, cams)
    elif kind == "radial":
        model = RadialRoad(surface, r_free, deflection)
    elif kind == "patch":
        model = PatchRoad(surface, patch)
    else:
        model = PointRoad(surface)
    return TwinTracks(model, twin_half)
