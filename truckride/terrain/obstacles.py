"""Road obstacles: speed humps (round-top, flat-top), speed cushions, potholes with edges,
cleats, expansion joints, level crossings; and the ``KIND:key=value,...`` event parser.

Frame as in :mod:`truckride.terrain.profile` (ISO 8855): x along the road [m], y to the
left [m], z up [m]; the left track runs at y = +b/2, the right at y = −b/2 (b =
``road.track_width``, 2 m when unknown). Every obstacle is a pure function z(x[, y]) [m]
that is *added* to a road, exactly like the events of :mod:`truckride.terrain.events`
(``half_sine_bump``, ``step``, ``ramp``), which the parser also accepts (kinds ``bump``,
``step``, ``ramp``) without re-implementing them::

    road = generate_road("C", length=300, dx=0.05, seed=1)
    road = parse_event("hump:height=0.075,length=3.7,at=50").apply(road)
    road = apply_events(road, ["cushion:at=120", "crossing:at=200,angle=20"])

The functions are exact at every point x. :meth:`Obstacle.apply` samples them on the road's
grid by the *cell average* over each spacing (16 sub-points a cell), so a feature narrower
than the spacing (a 20 mm cleat on a 50 mm grid, a rail flangeway) keeps its area instead of
falling between two samples or being hit at full height by chance; ``sampling="point"``
gives the exact point values instead.

Geometry sources (defaults in brackets)
---------------------------------------
- Road humps in Great Britain: height 25–100 mm, length ≥ 900 mm, no vertical face over
  6 mm — The Highways (Road Humps) Regulations 1999 (SI 1999/1025), reg. 4 [1] (not
  enforced: the package also models roads outside Great Britain and test-track humps).
- Round-top hump: the standard 3.7 m long circular-profile hump up to 100 mm high (the
  Watts hump, TRRL track trials of the 1970s) [2]; [0.1 m × 3.7 m, circular]. Sinusoidal
  humps (``shape=sine``, z = h·sin²(πs/L)) are among the profiles reviewed in [2].
- Flat-top hump: 75 mm high with on/off ramps of 1:10 to 1:15 [3]; a plateau ≥ 7 m and
  ramps 1 in 13 (Leicestershire Highway Design Guide, speed control features) [4];
  [0.075 m, plateau 7 m, gradient 13].
- Speed cushion: cushions are part of the same regulations [1]; widths measured on UK
  roads 1.8–2.0 m with tops about 1.2 m (a published reader's survey quoting the 1999
  regulations, honestjohn.co.uk, 2009) [5], i.e. side chamfers 0.3–0.4 m: [1.8 m wide, side
  gradient 1 in 4 → 0.3 m chamfers at 75 mm]. Length 3.0 m and on/off ramps 1 in 8:
  UNVERIFIED (remembered from DfT Traffic Advisory Leaflet 1/98, not seen).
- Level crossing: standard gauge 1.435 m between the rails' running faces (UIC / EU
  standard gauge). Rail head 72 mm (60E1 rail), flangeway 70 mm wide and 50 mm deep,
  railway track centres 3.4 m: UNVERIFIED engineering values.
- Pothole [0.5 m long, 50 mm deep, vertical walls], cleat [10 mm × 20 mm], expansion joint
  [50 mm gap, 20 mm deep, no step]: UNVERIFIED typical values for testing (cleat sizes of
  tyre enveloping tests are of this order, e.g. Schmeitz's SWIFT work; not checked).

References
----------
.. [1] The Highways (Road Humps) Regulations 1999, SI 1999/1025 (England and Wales),
   regulation 4 (as quoted at legislation.vlex.co.uk and honestjohn.co.uk).
.. [2] TRL Report TRL377, "Traffic calming — sinusoidal, 'H' and 'S' humps" (TRL, 1998),
   abstract at trl.co.uk/reports/TRL377: the standard 3.7 m circular-profile hump up to
   100 mm high; current regulations 25–100 mm high, at least 900 mm long.
.. [3] TRL Report TRL186, "Traffic calming — speed humps 75 mm high" (TRL, 1996), abstract at
   trl.co.uk/reports/TRL186: round-top and flat-top humps, 75 mm, ramps 1:10 to 1:15.
.. [4] Leicestershire County Council, Leicestershire Highway Design Guide, "Speed control
   features" (leicestershirehighwaydesignguide.uk): flat-topped humps, plateau ≥ 7 m,
   75 mm, approach ramps 1 in 13 (1 in 15 uphill on steep grades).
.. [5] Honest John, "Humpfrey Littleone" (7 Nov 2009), honestjohn.co.uk/askhj/answer/16011:
   regulation 4 text and measured cushion widths 1.8–2.0 m, tops ≈ 1.2 m.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np

from truckride._validate import finite_array, non_negative, positive
from truckride.errors import InputError
from truckride.terrain import events as _events
from truckride.terrain.profile import RoadProfile

__all__ = [
    "Obstacle",
    "check_reachable",
    "EVENT_KINDS",
    "round_top_hump",
    "flat_top_hump",
    "speed_cushion",
    "pothole_edged",
    "cleat",
    "expansion_joint",
    "level_crossing",
    "parse_event",
    "apply_events",
]

_DEFAULT_TRACK_WIDTH = 2.0  # m, when the road does not say (RoadProfile.flat's default)
_OVERSAMPLE = 16  # sub-points per grid cell for the cell average


def _x(x) -> np.ndarray:
    return finite_array("x", x, ndim=1)


def _trapezoid(s: np.ndarray, length: float, ramp: float) -> np.ndarray:
    """0 outside [0, L], rising linearly to 1 over ``ramp`` at each end (ramp 0: a box)."""
    inside = (s >= 0) & (s <= length)
    if ramp <= 0:
        return inside.astype(float)
    return np.where(inside, np.clip(np.minimum(s, length - s) / ramp, 0.0, 1.0), 0.0)


def round_top_hump(x, *, at: float, height: float = 0.1, length: float = 3.7, shape: str = "circular") -> np.ndarray:
    """Round-top road hump over [at, at + length] (full road width).

    ``shape='circular'``: a circular segment of chord L and rise h, radius
    R = (L²/4 + h²)/(2h) (the 3.7 m × 0.1 m Watts hump gives R = 17.16 m, entry slope
    4h/L·(1 + …) ≈ 0.108) [2]. ``shape='sine'``: z = h·sin²(π s/L), s = x − at (smooth
    entry, the sinusoidal hump of [2]).

    Parameters
    ----------
    x : array_like
        Distance along the road [m].
    at : float
        Where the hump begins [m].
    height : float
        h, rise above the road [m] (0.1 m).
    length : float
        L, length along the road [m] (3.7 m).
    shape : {'circular', 'sine'}
    """
    x = _x(x)
    h = positive("hump height", height, "m")
    L = positive("hump length", length, "m")
    if h >= L / 2:
        raise InputError(f"hump height {h:g} m must be less than half its length {L:g} m for a circular segment")
    s = x - float(at)
    inside = (s >= 0) & (s <= L)
    if shape == "circular":
        R = (L * L / 4 + h * h) / (2 * h)
        u = np.clip(s, 0.0, L) - L / 2
        return np.where(inside, np.sqrt(np.maximum(R * R - u * u, 0.0)) - (R - h), 0.0)
    if shape == "sine":
        return np.where(inside, h * np.sin(np.pi * np.clip(s, 0.0, L) / L) ** 2, 0.0)
    raise InputError(f"unknown hump shape {shape!r}; allowed: circular, sine")


def flat_top_hump(x, *, at: float, height: float = 0.075, plateau: float = 7.0, gradient: float = 13.0) -> np.ndarray:
    """Flat-top hump (road table): linear ramps of 1 in ``gradient`` and a level plateau [3], [4].

    Length along the road L = 2·h·gradient + plateau, starting at ``at`` [m].

    Parameters
    ----------
    x : array_like
        Distance [m].
    at : float
        Foot of the on-ramp [m].
    height : float
        Plateau height [m] (0.075 m).
    plateau : float
        Plateau length [m] (7 m), >= 0.
    gradient : float
        Ramps rise 1 m per ``gradient`` m (13: 1 in 13).
    """
    x = _x(x)
    h = positive("flat-hump height", height, "m")
    p = non_negative("flat-hump plateau", plateau, "m")
    g = positive("flat-hump gradient (1 in N)", gradient)
    ramp = h * g
    return h * _trapezoid(x - float(at), 2 * ramp + p, ramp)


def speed_cushion(
    x,
    y: float = 0.0,
    *,
    at: float,
    height: float = 0.075,
    length: float = 3.0,
    width: float = 1.8,
    y0: float = 0.0,
    gradient: float = 8.0,
    side_gradient: float = 4.0,
) -> np.ndarray:
    """Speed cushion: a flat-topped block ``width`` wide, centred at lateral ``y0`` [m].

    Only the part of the track over the cushion rises, which is the cushion's purpose: a
    wide-track vehicle straddles it. z(x, y) = h·min(f_x, f_y) with f_x a trapezoid of on/off
    ramps 1 in ``gradient`` over [at, at + length] and f_y a trapezoid of side chamfers 1 in
    ``side_gradient`` over [y0 − width/2, y0 + width/2] (so the corners are chamfered too).

    Parameters
    ----------
    x : array_like
        Distance [m].
    y : float
        Lateral position of the wheel track [m] (left +).
    at : float
        Where the cushion begins [m].
    height, length, width : float
        [m] (0.075, 3.0, 1.8; see the module sources).
    y0 : float
        Lateral centre of the cushion [m] (0: between the tracks).
    gradient, side_gradient : float
        On/off ramps and side chamfers, 1 in N (8 and 4).
    """
    x = _x(x)
    h = positive("cushion height", height, "m")
    L = positive("cushion length", length, "m")
    w = positive("cushion width", width, "m")
    ramp = h * positive("cushion gradient (1 in N)", gradient)
    side = h * positive("cushion side gradient (1 in N)", side_gradient)
    if 2 * ramp > L or 2 * side > w:
        raise InputError(
            f"cushion {L:g} m × {w:g} m is too small for ramps of {ramp:g} m and side chamfers of {side:g} m "
            f"at height {h:g} m; make it longer/wider or the gradients steeper"
        )
    fy = float(_trapezoid(np.array([float(y) - float(y0) + w / 2]), w, side)[0])
    return h * np.minimum(_trapezoid(x - float(at), L, ramp), fy)


def pothole_edged(
    x,
    y: float = 0.0,
    *,
    at: float,
    depth: float = 0.05,
    length: float = 0.5,
    edge: float = 0.0,
    width: float = math.inf,
    y0: float = 0.0,
) -> np.ndarray:
    """Pothole of ``depth`` over [at, at + length] with defined edges.

    ``edge`` = 0: vertical walls (then identical to ``events.pothole(shape='rect')``);
    ``edge`` > 0: walls broken down to a linear chamfer over ``edge`` [m] inside the length.
    Laterally it spans ``width`` around ``y0`` with vertical sides (default: the whole road).

    Parameters
    ----------
    x : array_like
        Distance [m].
    y : float
        Lateral position of the wheel track [m].
    at, depth, length, edge, width, y0 : float
        [m] (depth 0.05, length 0.5, edge 0, width ∞, y0 0).
    """
    x = _x(x)
    d = positive("pothole depth", depth, "m")
    L = positive("pothole length", length, "m")
    e = non_negative("pothole edge", edge, "m")
    # An unbounded width (the default) is the whole road; a bounded one must be > 0.
    w = math.inf if float(width) == math.inf else positive("pothole width", width, "m")
    if 2 * e > L:
        raise InputError(f"pothole edges 2 × {e:g} m exceed its length {L:g} m")
    if abs(float(y) - float(y0)) > w / 2:
        return np.zeros_like(x)
    return -d * _trapezoid(x - float(at), L, e)


def cleat(x, *, at: float, height: float = 0.01, length: float = 0.02, edge: float = 0.0) -> np.ndarray:
    """Cleat: a bar of ``height`` × ``length`` across the road (rectangular, or trapezoidal
    with chamfers ``edge`` [m]), the short obstacle of tyre enveloping tests.

    Parameters
    ----------
    x : array_like
        Distance [m].
    at, height, length, edge : float
        [m] (height 0.01, length 0.02, edge 0).
    """
    x = _x(x)
    h = positive("cleat height", height, "m")
    L = positive("cleat length", length, "m")
    e = non_negative("cleat edge", edge, "m")
    if 2 * e > L:
        raise InputError(f"cleat edges 2 × {e:g} m exceed its length {L:g} m")
    return h * _trapezoid(x - float(at), L, e)


def expansion_joint(x, *, at: float, gap: float = 0.05, depth: float = 0.02, step: float = 0.0) -> np.ndarray:
    """Bridge expansion joint: a gap of ``gap`` × ``depth`` at ``at`` and a level change
    ``step`` [m] (+ up) from its far side onwards (a deck end that has settled or lifted).

    Parameters
    ----------
    x : array_like
        Distance [m].
    at, gap, depth : float
        [m] (0.05, 0.02).
    step : float
        Height of the road after the joint relative to before [m] (0), any sign.
    """
    x = _x(x)
    g = positive("joint gap", gap, "m")
    d = non_negative("joint depth", depth, "m")
    st = float(step)
    if not math.isfinite(st):
        raise InputError(f"joint step must be finite, got {step!r}")
    s = x - float(at)
    return np.where((s >= 0) & (s < g), -d, np.where(s >= g, st, 0.0))


def _crossing_span(tracks: int, gauge: float, head: float, spacing: float) -> float:
    return (tracks - 1) * spacing + gauge + 2 * head


def level_crossing(
    x,
    y: float = 0.0,
    *,
    at: float,
    tracks: int = 1,
    gauge: float = 1.435,
    head: float = 0.072,
    flangeway: float = 0.07,
    flange_depth: float = 0.05,
    offset: float = 0.0,
    spacing: float = 3.4,
    angle: float = 0.0,
) -> np.ndarray:
    """Level crossing: rails across the road with flangeways, the rails' heads ``offset``
    above (+) or below (−) the road surface.

    Measured across the rails (coordinate u from the outer face of the first rail at y = 0),
    each railway track has two heads ``head`` wide whose running faces are ``gauge`` apart,
    each with a flangeway ``flangeway`` wide and ``flange_depth`` deep on its inner side;
    successive tracks are ``spacing`` apart. The road meets the rails at ``angle`` [deg]
    from square, so the right and left tracks reach them at different x (a roll input):
    u = (x − at − y·tan θ)·cos θ.

    Parameters
    ----------
    x : array_like
        Distance [m].
    y : float
        Lateral position of the wheel track [m].
    at : float
        Where the first rail's outer face crosses the road centre line (y = 0) [m].
    tracks : int
        Railway tracks (1).
    gauge, head, flangeway, flange_depth, spacing : float
        [m] (1.435, 0.072, 0.07, 0.05, 3.4; see the module sources).
    offset : float
        Rail head above the road [m] (0; negative: rails sunk below the surface).
    angle : float
        Skew from a square crossing [deg], |angle| < 80.
    """
    x = _x(x)
    if isinstance(tracks, bool) or int(tracks) != tracks or tracks < 1:
        raise InputError(f"crossing tracks must be a whole number >= 1, got {tracks!r}")
    n = int(tracks)
    G = positive("crossing gauge", gauge, "m")
    hw = positive("crossing rail head", head, "m")
    fw = non_negative("crossing flangeway", flangeway, "m")
    fd = non_negative("crossing flangeway depth", flange_depth, "m")
    sp = positive("crossing track spacing", spacing, "m")
    off = float(offset)
    ang = float(angle)
    if not (math.isfinite(off) and math.isfinite(ang)):
        raise InputError(f"crossing offset and angle must be finite, got {offset!r}, {angle!r}")
    if abs(ang) >= 80:
        raise InputError(f"crossing angle must be within ±80 deg of square, got {ang:g}")
    if fw >= G / 2:
        raise InputError(f"crossing flangeway {fw:g} m must be less than half the gauge {G:g} m")
    if n > 1 and sp <= G + 2 * hw + 2 * fw:
        raise InputError(f"crossing track spacing {sp:g} m must exceed the track width {G + 2 * hw + 2 * fw:g} m")
    th = math.radians(ang)
    u = (x - float(at) - float(y) * math.tan(th)) * math.cos(th)
    z = np.zeros_like(x)
    if x.size == 0:
        return z
    # only the railway tracks whose rails lie within the stations asked for: the loop's length is
    # set by the road sampled, not by ``tracks`` (tracks = 1e9 would otherwise loop a billion times
    # before the event's extent is checked against the road)
    width = 2 * hw + G
    k_lo = max(0, math.floor((float(np.min(u)) - width) / sp))
    k_hi = min(n - 1, math.floor(float(np.max(u)) / sp))
    for k in range(k_lo, k_hi + 1):
        u0 = k * sp
        # rail 1: head [u0, u0+hw], flangeway inside it; rail 2: head beyond the gauge
        for lo, hi, level in (
            (u0 + hw, u0 + hw + fw, -fd),
            (u0 + hw + G - fw, u0 + hw + G, -fd),
            (u0, u0 + hw, off),
            (u0 + hw + G, u0 + 2 * hw + G, off),
        ):
            z = np.where((u >= lo) & (u < hi), level, z)
    return z


# --- the event registry: kind -> (function, lateral?, defaults, required) ----------------


@dataclass(frozen=True)
class _Kind:
    func: Callable
    lateral: bool  # takes the track's y
    defaults: dict
    extent: Callable  # params -> (start offset, end offset) along x at y = 0 [m]
    doc: str
    ints: tuple = ()
    strs: dict = field(default_factory=dict)  # key -> allowed values


def _crossing_extent(p):
    span = _crossing_span(int(p["tracks"]), p["gauge"], p["head"], p["spacing"])
    return 0.0, span / math.cos(math.radians(p["angle"]))


EVENT_KINDS: dict[str, _Kind] = {
    "hump": _Kind(
        round_top_hump, False, {"height": 0.1, "length": 3.7, "shape": "circular"},
        lambda p: (0.0, p["length"]), "round-top road hump (Watts 3.7 m x 0.1 m)",
        strs={"shape": ("circular", "sine")},
    ),
    "flat-hump": _Kind(
        flat_top_hump, False, {"height": 0.075, "plateau": 7.0, "gradient": 13.0},
        lambda p: (0.0, 2 * p["height"] * p["gradient"] + p["plateau"]), "flat-top hump / road table",
    ),
    "cushion": _Kind(
        speed_cushion, True,
        {"height": 0.075, "length": 3.0, "width": 1.8, "y0": 0.0, "gradient": 8.0, "side_gradient": 4.0},
        lambda p: (0.0, p["length"]), "speed cushion (only part of the lane width)",
    ),
    "pothole": _Kind(
        pothole_edged, True, {"depth": 0.05, "length": 0.5, "edge": 0.0, "width": math.inf, "y0": 0.0},
        lambda p: (0.0, p["length"]), "pothole with vertical or chamfered edges",
    ),
    "cleat": _Kind(
        cleat, False, {"height": 0.01, "length": 0.02, "edge": 0.0},
        lambda p: (0.0, p["length"]), "cleat bar across the road",
    ),
    "joint": _Kind(
        expansion_joint, False, {"gap": 0.05, "depth": 0.02, "step": 0.0},
        lambda p: (0.0, p["gap"]), "expansion joint: gap and level step",
    ),
    "crossing": _Kind(
        level_crossing, True,
        {"tracks": 1, "gauge": 1.435, "head": 0.072, "flangeway": 0.07, "flange_depth": 0.05,
         "offset": 0.0, "spacing": 3.4, "angle": 0.0},
        _crossing_extent, "level crossing: rails and flangeways", ints=("tracks",),
    ),
    # The events that already exist in truckride.terrain.events, reused as they are.
    "bump": _Kind(
        lambda x, *, at, height, length: _events.half_sine_bump(x, start=at, height=height, length=length),
        False, {"height": 0.1, "length": 0.3}, lambda p: (0.0, p["length"]), "half-sine bump (thesis eq. 4.42)",
    ),
    "step": _Kind(
        lambda x, *, at, height: _events.step(x, position=at, height=height),
        False, {"height": 0.02}, lambda p: (0.0, 0.0), "step up (+) or down (-) that stays",
    ),
    "ramp": _Kind(
        lambda x, *, at, length, height: _events.ramp(x, start=at, length=length, height=height),
        False, {"length": 10.0, "height": 0.1}, lambda p: (0.0, p["length"]), "linear ramp to a new level",
    ),
}

_COMMON_KEYS = ("at", "side")
_SIDES = ("both", "left", "right")


@dataclass(frozen=True)
class Obstacle:
    """One road event: its kind, where it begins and its parameters (SI units).

    Attributes
    ----------
    kind : str
        One of :data:`EVENT_KINDS`.
    at : float
        Where it begins along the road [m].
    params : dict
        The kind's parameters, defaults filled in.
    side : {'both', 'left', 'right'}
        Tracks it is applied to (lateral kinds decide per track from y in any case).
    """

    kind: str
    at: float
    params: dict
    side: str = "both"

    @property
    def spec(self) -> str:
        """The event in parser syntax (round-trips through :func:`parse_event`)."""
        items = [f"at={self.at:g}"] + [f"{k}={v:g}" if isinstance(v, float | int) else f"{k}={v}"
                                       for k, v in self.params.items()]
        if self.side != "both":
            items.append(f"side={self.side}")
        return f"{self.kind}:" + ",".join(items)

    def elevation(self, x, y: float = 0.0) -> np.ndarray:
        """Exact elevation z(x) [m] this event adds on the track at lateral y [m]."""
        k = EVENT_KINDS[self.kind]
        if k.lateral:
            return k.func(x, float(y), at=self.at, **self.params)
        return k.func(x, at=self.at, **self.params)

    def extent(self, track_width: float = _DEFAULT_TRACK_WIDTH) -> tuple[float, float]:
        """[x0, x1] [m] the event occupies on either track (a step or joint's level change
        continues beyond x1)."""
        a, b = EVENT_KINDS[self.kind].extent(self.params)
        x0, x1 = self.at + a, self.at + b
        if self.kind == "crossing":
            shift = abs(track_width / 2 * math.tan(math.radians(self.params["angle"])))
            x0, x1 = x0 - shift, x1 + shift
        return x0, x1

    def _sample(self, road: RoadProfile, y: float, sampling: str) -> np.ndarray:
        x = road.x
        if sampling == "point":
            return self.elevation(x, y)
        # Cell average: the mean of the exact profile over [x_i − dx/2, x_i + dx/2].
        dx = road.dx
        x0, x1 = self.extent(road.track_width or _DEFAULT_TRACK_WIDTH)
        lo = max(int(np.searchsorted(x, x0 - dx)) - 1, 0)
        hi = min(int(np.searchsorted(x, x1 + dx)) + 1, x.size)
        out = np.empty(x.size)
        out[:lo] = self.elevation(x[:lo], y) if lo else 0.0
        out[hi:] = self.elevation(x[hi:], y) if hi < x.size else 0.0
        if hi > lo:
            off = (np.arange(_OVERSAMPLE) + 0.5) / _OVERSAMPLE - 0.5
            xs = (x[lo:hi, None] + off[None, :] * dx).ravel()
            out[lo:hi] = self.elevation(xs, y).reshape(hi - lo, _OVERSAMPLE).mean(axis=1)
        return out

    def apply(self, road: RoadProfile, *, sampling: str = "average") -> RoadProfile:
        """The road with this event added (recorded in ``meta['events']``).

        Parameters
        ----------
        road : RoadProfile
            Random or flat road; the event must lie inside it.
        sampling : {'average', 'point'}
            Cell average over each spacing (default) or exact point values.

        Raises
        ------
        InputError
            The event lies (partly) outside the road, or an unknown ``sampling``.
        """
        if sampling not in ("average", "point"):
            raise InputError(f"unknown sampling {sampling!r}; allowed: average, point")
        b = road.track_width or _DEFAULT_TRACK_WIDTH
        x0, x1 = self.extent(b)
        if x0 < road.x[0] - 1e-9 or x1 > road.x[-1] + 1e-9:
            raise InputError(
                f"event {self.kind} spans {x0:g} to {x1:g} m, outside the road [{road.x[0]:g}, {road.x[-1]:g}] m"
            )
        zl = self._sample(road, +b / 2, sampling) if self.side in ("both", "left") else np.zeros(road.n)
        zr = self._sample(road, -b / 2, sampling) if self.side in ("both", "right") else np.zeros(road.n)
        return road.add(zl, zr, kind=self.kind, spec=self.spec, x0=x0, x1=x1)


def _number(kind: str, key: str, text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise InputError(f"event {kind}: {key} must be a number, got {text!r}") from None
    if not math.isfinite(v) and not (key == "width" and v == math.inf):
        raise InputError(f"event {kind}: {key} must be finite, got {text!r}")
    return v


#: [m] the largest rise or drop of an obstacle (height, depth, step, rail offset): a tire of ~0.5 m
#: radius cannot climb more, and a larger value reaches the simulation only as a blow-up
MAX_RISE = 0.5
#: [-] the steepest ramp (|height| / length): 30 %, beyond any road's gradient
MAX_RAMP_GRADIENT = 0.3
_VERTICAL_KEYS = ("height", "depth", "step", "offset", "flange_depth")


def _check_magnitudes(kind: str, params: dict) -> None:
    """Refuse an obstacle no road has, before it reaches the road or MuJoCo."""
    if kind == "ramp":
        g = abs(params["height"]) / params["length"] if params["length"] > 0 else 0.0
        if g > MAX_RAMP_GRADIENT:
            raise InputError(f"event ramp: height {params['height']:g} m over length {params['length']:g} m is a "
                             f"gradient of {100 * g:.3g} %; allowed: at most {100 * MAX_RAMP_GRADIENT:g} %")
        return
    for key in _VERTICAL_KEYS:
        v = params.get(key)
        if isinstance(v, float | int) and abs(v) > MAX_RISE:
            raise InputError(f"event {kind}: {key} = {v:g} m is beyond any road obstacle; allowed: |{key}| <= "
                             f"{MAX_RISE:g} m")


def parse_event(spec: str, road: RoadProfile | None = None) -> Obstacle:
    """Parse ``KIND[:key=value,...]`` into an :class:`Obstacle`.

    ``at`` (where it begins [m]) is required; ``side=both|left|right`` is accepted by every
    kind; the other keys are the kind's parameters in SI units (see :data:`EVENT_KINDS`),
    missing ones take their defaults. With ``road`` the event is also checked to lie on it.

    Examples
    --------
    >>> parse_event("hump:height=0.075,length=3.7,at=50").params["height"]
    0.075
    >>> parse_event("crossing:at=10,angle=30").kind
    'crossing'

    Raises
    ------
    InputError
        One line: unknown kind (lists the kinds), unknown key (lists the kind's keys), a
        value that is not a number or not allowed (negative height, zero length ...), a
        missing ``at``, an event outside ``road``.
    """
    if not isinstance(spec, str) or not spec.strip():
        raise InputError(f"event must be KIND[:key=value,...], got {spec!r}; kinds: {', '.join(EVENT_KINDS)}")
    kind, _, rest = spec.strip().partition(":")
    kind = kind.strip().lower()
    if kind not in EVENT_KINDS:
        raise InputError(f"unknown event kind {kind!r}; allowed: {', '.join(EVENT_KINDS)}")
    k = EVENT_KINDS[kind]
    allowed = _COMMON_KEYS + tuple(k.defaults)
    given: dict[str, str] = {}
    for item in filter(None, (s.strip() for s in rest.split(","))):
        key, eq, value = item.partition("=")
        key = key.strip().lower()
        if not eq or not value.strip():
            raise InputError(f"event {kind}: {item!r} must be key=value; keys: {', '.join(allowed)}")
        if key not in allowed:
            raise InputError(f"unknown key {key!r} for event {kind}; allowed: {', '.join(allowed)}")
        if key in given:
            raise InputError(f"event {kind}: key {key!r} given twice")
        given[key] = value.strip()
    if "at" not in given:
        raise InputError(f"event {kind} needs at=POSITION [m] (where it begins); keys: {', '.join(allowed)}")
    at = _number(kind, "at", given.pop("at"))
    side = given.pop("side", "both").lower()
    if side not in _SIDES:
        raise InputError(f"event {kind}: side must be one of {', '.join(_SIDES)}, got {side!r}")
    params = dict(k.defaults)
    for key, text in given.items():
        if key in k.strs:
            if text not in k.strs[key]:
                raise InputError(f"event {kind}: {key} must be one of {', '.join(k.strs[key])}, got {text!r}")
            params[key] = text
        elif key in k.ints:
            v = _number(kind, key, text)
            if v != int(v):
                raise InputError(f"event {kind}: {key} must be a whole number, got {text!r}")
            params[key] = int(v)
        else:
            params[key] = _number(kind, key, text)
    _check_magnitudes(kind, params)
    ob = Obstacle(kind, at, params, side)
    # Validate the values now (negative height, zero length ...), not when first applied:
    # evaluating the exact function once runs every check with its one-line message.
    ob.elevation(np.array([at]), 0.0)
    if road is not None:
        b = road.track_width or _DEFAULT_TRACK_WIDTH
        x0, x1 = ob.extent(b)
        if x0 < road.x[0] - 1e-9 or x1 > road.x[-1] + 1e-9:
            raise InputError(
                f"event {kind} spans {x0:g} to {x1:g} m, outside the road [{road.x[0]:g}, {road.x[-1]:g}] m"
            )
    return ob


def apply_events(road: RoadProfile, events: Iterable, *, sampling: str = "average") -> RoadProfile:
    """Add several events (specs or :class:`Obstacle`) to a road, in order [m]."""
    for ev in events:
        ob = parse_event(ev, road) if isinstance(ev, str) else ev
        if not isinstance(ob, Obstacle):
            raise InputError(f"events must be KIND:key=value strings or Obstacle objects, got {type(ev).__name__}")
        road = ob.apply(road, sampling=sampling)
    return road


def check_reachable(events: Iterable, first: float, last: float, *, what: str = "the front axle") -> None:
    """Refuse an obstacle the vehicle never reaches: one whose start lies behind ``first`` (where
    ``what`` stands at t = 0 [m along the road]) or beyond ``last`` (where it is at the end of
    the run) [m].

    An obstacle under or behind the truck at the start is either settled on in the static
    equilibrium or never met, so the run would silently report the ride without it.

    Raises
    ------
    InputError
        One line naming the event, its start and the reachable stations.
    """
    for ev in events:
        ob = parse_event(ev) if isinstance(ev, str) else ev
        x0, _ = ob.extent()
        if x0 < first - 1e-9:
            raise InputError(f"event {ob.kind} at {x0:g} m lies behind the start: {what} starts at {first:.2f} m "
                             f"along the road, so it is never driven over; allowed: at from {first:.2f} to "
                             f"{last:.2f} m (the first reachable station is {first:.2f} m)")
        if x0 > last + 1e-9:
            raise InputError(f"event {ob.kind} at {x0:g} m lies beyond the end of the run: {what} drives from "
                             f"{first:.2f} to {last:.2f} m along the road; allowed: at from {first:.2f} to "
                             f"{last:.2f} m (or a longer --duration)")
