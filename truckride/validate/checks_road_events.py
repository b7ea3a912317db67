"""Group ``road_events``: obstacles, ISO 2631-5:2004 shock evaluation and the enveloping tire.

Each row compares a sampled or computed quantity with a reference that does not come from the code
under test: the closed-form geometry of the cited traffic-calming guidance, Project Chrono's
reference responses to the ISO 8041 shock test signal, the algebra of the ISO 2631-5:2004 dose,
and closed forms derived here for the radial-spring tire. The truck row compares the radial
tire with the point follower on a random road, where the two must agree.

Obstacles (:mod:`truckride.terrain.obstacles`)
    Every kind is parsed with its defaults (``parse_event("KIND:at=...")``) and sampled onto a flat
    road at ``dx`` = 10 mm by :meth:`~truckride.terrain.obstacles.Obstacle.apply` (the cell average,
    16 sub-points a cell). The sampled peak, length and area are compared with the closed form of
    the kind's geometry. Tolerances come from the sampling step, not from the results:

    * peak: a level top at least two cells long contains one whole cell, so its peak is exact
      (1e-12 m); a circular top of radius R loses at most dx²/(8R) (the nearest sample is within
      dx/2 of the crest) plus dx²/(24R) (the cell mean of a parabola), so dx²/(6R);
    * length: the 16 sub-points span 15/16 of a cell, so each end is seen within half a cell:
      L̂ = c_last − c_first + dx/16 and |L̂ − L| < dx;
    * area: the cell averages are a midpoint rule with step δ = dx/16, whose error is at most
      |J|·δ/2 at a jump J, |ΔK|·δ²/8 at a kink of slope change ΔK and ∫|z''|·δ²/24 on a curve.

    Dimensions that the module marks UNVERIFIED (speed cushion length and ramps, pothole, cleat,
    expansion joint, rail head and flangeway) are reported but **not counted**: the framework has no
    "info" status, so such a row is ``skipped`` with its measured value and "NOT COUNTED" in the
    reason (the convention of :mod:`truckride.validate.checks_realism`); a skip is never a pass.
    The standard gauge, the skew geometry of a crossing and the cushion's cross-section are counted.

ISO 2631-5:2004 (:mod:`truckride.comfort.iso2631_5`)
    The x/y and z spine models on the shock test signal against the reference responses in
    Chrono's unit test (``truckride/data/iso2631_5_shock_test_signal.csv``); the dose algebra
    D = (Σ A_i⁶)^(1/6), D_kd = D_k (t_d/t_m)^(1/6), S_ed and factor R in closed form. Every row
    names the edition (2004); the 2018 edition's method is not implemented.

Enveloping tire (:mod:`truckride.terrain.envelope`, ``TruckSetup(tire_model="radial")``)
    On the realistic truck's own front and rear tires (free radius R and static deflection δ0 from
    :func:`truckride.truck.builder.build_truck_spec`). With N_c rays in contact on the flat road and
    that contact set unchanged, eq. (2) of the module is linear and gives
    z_e(x) = mean over the contact rays of z(x + ρ sin θ_i), ρ = R − δ0 (derived here): exact on a
    flat road and on a slope s while |s|·ρ|sin θ_i| stays below every ray's margin (beyond it, offset
    by a constant: the effective slope stays exact); a sine of wavenumber k passes with gain
    ⟨cos(kρ sin θ_i)⟩ ≈ 1 − ½(kρ)²⟨sin²θ_i⟩, whose loss is below ½(ka)² with a the contact
    half-length; a cleat narrower than the rays' spacing on the road is seen by one ray at a time, so
    z_e,max = h/N_c. Outside the linear regime (a step) the reference is a 60-step bisection of eq. (1)
    itself — another algorithm than the module's closed-form root; the step is met first by the
    largest ray θ* with R cos θ* > ρ − H, at x = −ρ sin θ* (derived), before the contact half-length.
    The radial-spring model is that of Davis (1974) and Captain, Boghani & Wormley (1979) [9].

Running it
    ``truckride validate --group road_events`` (about 7 s on 2 cores); the quick rows take well
    under a second each; the truck row (two 8 s drives, about 2 s) is full-run only.

References
    .. [1] The Highways (Road Humps) Regulations 1999, SI 1999/1025, reg. 4: heights 25–100 mm,
       length >= 900 mm, no vertical face over 6 mm.
    .. [2] TRL Report TRL377 (1998): the standard 3.7 m circular-profile hump up to 100 mm high.
    .. [3] TRL Report TRL186 (1996): 75 mm humps, ramps 1:10 to 1:15.
    .. [4] Leicestershire Highway Design Guide, "Speed control features": flat-top plateau >= 7 m,
       75 mm, ramps 1 in 13.
    .. [5] Honest John (7 Nov 2009), honestjohn.co.uk/askhj/answer/16011: cushion widths 1.8–2.0 m,
       tops ≈ 1.2 m.
    .. [6] UIC / EU standard gauge 1.435 m between the rails' running faces.
    .. [7] ISO 2631-5:2004, Annex A (spine models) and Annex C (S_ed, R).
    .. [8] Project Chrono, ``src/tests/unit_tests/core/utest_CH_ISO2631.cpp`` (shock test signal and
       expected responses, "error limits from ISO 8041"), BSD-3-Clause.
    .. [9] F. F. Davis, "Tire model for vehicle dynamics" (1974), and J. Captain, A. Boghani,
       D. Wormley, "Analytical tire models for dynamic vehicle simulation", Vehicle System Dynamics
       8(1) (1979): the radial-spring tire.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from truckride.validate._util import data_rows, plt
from truckride.validate.core import check

__all__: list[str] = []

NOT_COUNTED_WHY = "dimensions UNVERIFIED"

# ------------------------------------------------------------------------------------------ helpers


def _not_counted(ctx, name, measured, tolerance, reference, unit, *, inside, why=NOT_COUNTED_WHY, details=None,
                 notes=""):
    """A row reported but not counted (skipped with the measured value in the reason; never a pass)."""
    verdict = "within" if inside else "OUTSIDE"
    return ctx.result(name, measured, tolerance, reference, None, unit=unit,
                      details={"not_counted": why, "inside": bool(inside), **(details or {})}, notes=notes,
                      skip_reason=f"NOT COUNTED ({why}): measured {measured:.3g} {unit} is {verdict} the "
                                  f"tolerance {tolerance} ({reference})")


# ---------------------------------------------------------------------------------------- obstacles
DX = 0.01  # m, road spacing of the obstacle rows: resolves the 20 mm cleat (two cells)
AT = 5.0037  # m, off the grid on purpose: no edge falls on a sample by construction
SUB = 1.0 / 16  # the cell average's sub-step, as a fraction of dx (obstacles._OVERSAMPLE)


def _sampled(spec: str, track: str = "left", length: float = 20.0, dx: float = DX):
    """(road x, sampled elevation on one track, Obstacle) of an event on a flat road."""
    from truckride.terrain import RoadProfile, parse_event

    ob = parse_event(spec)
    road = ob.apply(RoadProfile.flat(length, dx))
    return road.x, (road.z_left if track == "left" else road.z_right), ob


def _span(x, z, dx):
    """(start, end, length) of the nonzero part of a cell-averaged profile [m].

    A cell is nonzero when one of its sub-points, which reach ±15/32 dx from its centre, lies on the
    feature: the first nonzero centre c1 lies in (x0 − 15/32 dx, x0 + 17/32 dx], so x0 = c1 − dx/32
    to within dx/2, and likewise x1 = c2 + dx/32; the length is then within one cell.
    """
    nz = np.flatnonzero(z != 0.0)
    c1, c2 = x[nz[0]], x[nz[-1]]
    return c1 - dx / 32, c2 + dx / 32, c2 - c1 + dx / 16


def _geometry(kind: str, p: dict) -> dict:
    """Closed-form peak [m], nonzero length [m], area [m²] and the area error budget of one kind.

    ``jumps`` sums |J| of the vertical faces, ``kinks`` |ΔK| of the slope breaks, ``curve``
    ∫|z''| dx of the curved parts (see the module docstring).
    """
    if kind == "hump":
        h, L = p["height"], p["length"]
        R = (L * L / 4 + h * h) / (2 * h)
        slope = (L / 2) / (R - h)
        return {"peak": h, "length": L, "area": R * R * math.acos((R - h) / R) - (R - h) * L / 2,
                "jumps": 0.0, "kinks": 2 * slope, "curve": 2 * slope, "radius": R}
    if kind == "flat-hump":
        h, g, pl = p["height"], p["gradient"], p["plateau"]
        return {"peak": h, "length": 2 * h * g + pl, "area": h * (pl + h * g), "jumps": 0.0, "kinks": 4 / g,
                "curve": 0.0}
    if kind == "cushion":
        h, L, g = p["height"], p["length"], p["gradient"]
        return {"peak": h, "length": L, "area": h * (L - h * g), "jumps": 0.0, "kinks": 4 / g, "curve": 0.0}
    if kind == "pothole":
        d, L, e = p["depth"], p["length"], p["edge"]
        return {"peak": -d, "length": L, "area": -d * (L - e), "jumps": 0.0 if e > 0 else 2 * d,
                "kinks": 0.0 if e == 0 else 4 * d / e, "curve": 0.0}
    if kind == "cleat":
        h, L = p["height"], p["length"]
        return {"peak": h, "length": L, "area": h * L, "jumps": 2 * h, "kinks": 0.0, "curve": 0.0}
    if kind == "joint":
        d, g = p["depth"], p["gap"]
        return {"peak": -d, "length": g, "area": -d * g, "jumps": 2 * d, "kinks": 0.0, "curve": 0.0}
    if kind == "crossing":
        fd, fw, G = p["flange_depth"], p["flangeway"], p["gauge"]
        # rail heads level with the road (offset 0): the two flangeways are what the wheel meets,
        # their outer edges are the running faces, so the nonzero span is the gauge.
        return {"peak": -fd, "length": G, "area": -2 * fd * fw, "jumps": 4 * fd, "kinks": 0.0, "curve": 0.0}
    raise ValueError(kind)


#: kind -> (event spec, track, row label, source of the dimensions, counted?)
OBSTACLE_ROWS = (
    ("hump", f"hump:at={AT}", "left", "round-top Watts hump 3.7 m × 0.1 m, circular segment",
     "TRL377 [2]: standard 3.7 m circular-profile hump, 100 mm", True),
    ("flat-hump", f"flat-hump:at={AT}", "left", "flat-top hump 75 mm, ramps 1 in 13, plateau 7 m",
     "TRL186 [3] (75 mm, ramps 1:10–1:15), Leicestershire Highway Design Guide [4] (plateau >= 7 m, 1 in 13)",
     True),
    ("cushion", f"cushion:at={AT},y0=1.0", "left", "speed cushion 75 mm × 3.0 m, ramps 1 in 8 (over the left track)",
     "height: SI 1999/1025 [1]; length 3.0 m and ramps 1 in 8 UNVERIFIED (DfT TAL 1/98 from memory)", False),
    ("pothole", f"pothole:at={AT}", "left", "pothole 0.5 m long, 50 mm deep, vertical edges",
     "UNVERIFIED typical values (obstacles module)", False),
    ("cleat", f"cleat:at={AT}", "left", "cleat 10 mm high, 20 mm long",
     "UNVERIFIED typical values of tyre-enveloping tests (obstacles module)", False),
    ("joint", f"joint:at={AT}", "left", "expansion joint, gap 50 mm wide, 20 mm deep",
     "UNVERIFIED typical values (obstacles module)", False),
    ("crossing", f"crossing:at={AT}", "left", "level crossing, one track, flangeways 70 mm wide, 50 mm deep",
     "gauge 1.435 m [6]; rail head 72 mm, flangeway 70 × 50 mm UNVERIFIED", False),
)


def obstacle_profile_row(ctx, kind, spec, track, label, source, counted):
    """One obstacle kind: sampled peak, length, area against its closed form."""
    x, z, ob = _sampled(spec, track)
    g = _geometry(kind, ob.params)
    peak = float(z.max() if g["peak"] > 0 else z.min())
    _, _, length = _span(x, z, DX)
    area = float(z.sum() * DX)
    d = SUB * DX
    tol = {
        "peak": DX * DX / (6 * g["radius"]) if "radius" in g else 1e-12,
        "length": DX,
        "area": g["jumps"] * d / 2 + g["kinks"] * d * d / 8 + g["curve"] * d * d / 24 + 1e-12,
    }
    err = {"peak": peak - g["peak"], "length": length - g["length"], "area": area - g["area"]}
    used = max(abs(err[q]) / tol[q] for q in tol)
    ok = all(abs(err[q]) <= tol[q] for q in tol)
    name = f"{kind} ({label}): sampled peak, length, area vs closed form"
    tolerance = (f"|Δpeak| <= {tol['peak']:.2g} m, |Δlength| < dx = {DX:g} m, |Δarea| <= {tol['area']:.2g} m² "
                 f"(measured: worst share of these)")
    reference = (f"closed form: peak {g['peak']:.4g} m, length {g['length']:.4g} m, area {g['area']:.5g} m²; "
                 f"dimensions {source}")
    details = {"spec": ob.spec, "dx": DX, "sampled": {"peak": peak, "length": length, "area": area},
               "closed_form": {k: g[k] for k in ("peak", "length", "area")}, "error": err, "tolerance": tol}
    notes = ("Sampled by the cell average on a 10 mm grid, the obstacle placed off the grid (at = 5.0037 m). "
             "Tolerances from the sampling step alone: a level top two cells long holds one whole cell (exact "
             "peak), a circular top loses at most dx²/(6R); each end is seen within half a cell; the area is a "
             "midpoint rule at dx/16 (|J|δ/2 per face, |ΔK|δ²/8 per kink, ∫|z''|δ²/24).")
    if counted:
        return ctx.result(name, 100 * used, tolerance, reference, ok, unit="% of tol.", details=details, notes=notes)
    return _not_counted(ctx, name, 100 * used, "<= 100 % of tol.", reference, "% of tol.", inside=ok,
                        details=details | {"tolerance_text": tolerance}, notes=notes)


@check("road_events", "obstacles: sampled profiles vs closed-form geometry of the cited guidance", quick=True)
def obstacle_profiles(ctx):
    """Each obstacle kind's sampled profile against its closed form (counted where its dimensions are cited)."""
    return [obstacle_profile_row(ctx, *row) for row in OBSTACLE_ROWS]


@check("road_events", "obstacles: hump and cushion defaults vs the UK Road Humps Regulations 1999", quick=True)
def obstacle_regulations(ctx):
    """Heights 25–100 mm, lengths >= 0.9 m and no vertical face over 6 mm, from the profiles."""
    rows, ok = {}, True
    for kind, spec in (("hump", f"hump:at={AT}"), ("flat-hump", f"flat-hump:at={AT}"),
                       ("cushion", f"cushion:at={AT},y0=1.0")):
        x, z, ob = _sampled(spec)
        _, _, length = _span(x, z, DX)
        # The largest vertical face: the biggest rise of the exact profile over 0.1 mm (a face of
        # any height shows in full; a 1 in 8 ramp rises 0.0125 mm).
        xf = np.arange(AT - 0.01, AT + length + 0.01, 1e-4)
        face = float(np.max(np.abs(np.diff(ob.elevation(xf, 1.0)))))
        rows[kind] = {"height": float(z.max()), "length": length, "face": face}
        ok &= 0.025 <= z.max() <= 0.100 and length >= 0.9 and face <= 0.006
    text = "; ".join(f"{k} {v['height'] * 1000:.0f} mm × {v['length']:.2f} m, face {v['face'] * 1000:.3f} mm"
                     for k, v in rows.items())
    return ctx.result("hump, flat-top hump, cushion defaults: height, length, vertical face", text,
                      "height 25–100 mm, length >= 0.9 m, vertical face <= 6 mm",
                      "The Highways (Road Humps) Regulations 1999, SI 1999/1025, reg. 4 [1]", ok, details=rows,
                      notes="Read from the sampled profiles (height, length within one cell) and the exact profile "
                            "at 0.1 mm (vertical face); the regulations are not enforced by the parser (roads "
                            "outside Great Britain, test tracks), so this row checks the defaults.")


@check("road_events", "obstacles: level-crossing gauge and skew, cushion cross-section", quick=True)
def obstacle_cross_geometry(ctx):
    """Counted geometry that rests only on verified numbers: gauge, skew b·tanθ, cushion top and base."""
    out = []
    x, z, ob = _sampled(f"crossing:at={AT}")
    x0, x1, span = _span(x, z, DX)
    G = 1.435
    out.append(ctx.result("level crossing: span between the running faces (flangeway edges) vs standard gauge",
                          span, f"|Δ| < dx = {DX:g} m (each edge within half a cell)", f"{G} m standard gauge [6]",
                          abs(span - G) < DX, unit="m", details={"start": x0, "end": x1},
                          notes="Rail heads level with the road (offset 0): the wheel meets the two flangeways, "
                                "whose outer edges are the rails' running faces, one gauge apart."))
    th = 20.0
    b = 2.0  # RoadProfile.flat's track width [m]
    xl, zl, _ = _sampled(f"crossing:at={AT},angle={th:g}", "left")
    xr, zr, _ = _sampled(f"crossing:at={AT},angle={th:g}", "right")
    sl, _, span_l = _span(xl, zl, DX)
    sr, _, _ = _span(xr, zr, DX)
    shift, want = sl - sr, b * math.tan(math.radians(th))
    span_want = G / math.cos(math.radians(th))
    out.append(ctx.result(f"level crossing skewed {th:g}°: left-minus-right arrival b·tanθ and span G/cosθ",
                          shift, f"|Δ| < dx = {DX:g} m (two edges, each within half a cell); span |Δ| < dx",
                          f"b·tanθ = {want:.4f} m, G/cosθ = {span_want:.4f} m (b = {b:g} m track, plane geometry)",
                          abs(shift - want) < DX and abs(span_l - span_want) < DX, unit="m",
                          details={"span_left": span_l, "span_expected": span_want, "shift_expected": want},
                          notes="A skewed crossing reaches the two tracks at different x: the roll input of a "
                                "skew crossing. Pure geometry, independent of the rails' unverified sizes."))
    from truckride.terrain import parse_event

    cu = parse_event(f"cushion:at={AT}")
    h, w, sg = cu.params["height"], cu.params["width"], cu.params["side_gradient"]
    dy = 1e-3
    y = np.arange(-1.5, 1.5 + dy / 2, dy)
    xm = AT + cu.params["length"] / 2  # on the plateau along x
    zy = np.array([cu.elevation(np.array([xm]), yy)[0] for yy in y])
    top = float(np.ptp(y[zy >= h * (1 - 1e-12)]))
    base = float(np.ptp(y[zy > 0])) + dy  # the last nonzero samples lie within dy of the base's edges
    top_want = w - 2 * h * sg
    out.append(ctx.result("speed cushion cross-section: top and base width", top,
                          f"top |Δ| <= dy = {dy:g} m vs {top_want:g} m; base within 1.8–2.0 m",
                          f"survey of UK cushions: widths 1.8–2.0 m, tops ≈ 1.2 m [5]; closed form w − 2h·n = "
                          f"{w:g} − 2·{h:g}·{sg:g} = {top_want:g} m",
                          abs(top - top_want) <= dy and 1.8 - dy <= base <= 2.0 + dy, unit="m",
                          details={"base": base, "top_expected": top_want, "dy": dy},
                          notes="Point samples every 1 mm across the cushion at mid-length; the side chamfer "
                                "1 in 4 is what takes the measured 1.8 m base to the measured ≈ 1.2 m top."))
    return out


# --------------------------------------------------------------------------------------- ISO 2631-5
FS_5 = 160.0  # Hz, the rate of Annex A's models and of the test signal


def shock_test_signal() -> np.ndarray:
    """The trapezoidal shock test signal of Chrono's ISO 2631-5 test [8], 2 s at 160 Hz [m/s²]."""
    t = np.arange(int(round(2.0 * FS_5)) + 1) / FS_5
    return np.select([t <= 0.05, t <= 0.2, t <= 0.4, t <= 0.5, t <= 0.55],
                     [40.0 * t, 2.0, -20.0 * t + 6.0, -2.0, 40.0 * t - 22.0], 0.0)


def _features(A) -> np.ndarray:
    """(max, min, max from sample 80 = 0.5 s on) of a response [m/s²], Chrono's Test1–3."""
    A = np.asarray(A)
    return np.array([A[..., :].max(axis=-1), A.min(axis=-1), A[..., 80:].max(axis=-1)])


def _chrono_reference(model: str) -> np.ndarray:
    rows = {r["quantity"]: float(r["value"]) for r in data_rows("iso2631_5_shock_test_signal.csv")
            if r["model"] == model}
    return np.array([rows["max"], rows["min"], rows["max_after_0.5s"]])


def _z_network_batch(a, w_hidden, w_out) -> np.ndarray:
    """The Annex A z network for S weight sets at once: ``w_hidden`` (S, 13, 7), ``w_out`` (S, 8) → (S, n).

    The same recursion as :func:`truckride.comfort.iso2631_5.spine_response` (zero history), written
    over a batch of perturbed weights to measure how the printed precision of the weights moves the
    response.
    """
    n = a.size
    a_pad = np.concatenate([np.zeros(8), a])
    out = np.empty((w_hidden.shape[0], n))
    hist = np.zeros((w_hidden.shape[0], 4))
    w_fb, w_in, bias = w_hidden[:, 0:4], w_hidden[:, 4:12], w_hidden[:, 12]
    for t in range(n):
        past = a_pad[t:t + 8][::-1]  # a(t-1) ... a(t-8)
        drive = bias + np.einsum("m,smj->sj", past, w_in) + np.einsum("sk,skj->sj", hist, w_fb)
        y = w_out[:, 7] + np.einsum("sj,sj->s", w_out[:, :7], np.tanh(drive))
        out[:, t] = y
        hist = np.concatenate([y[:, None], hist[:, :3]], axis=1)
    return out


@check("road_events", "ISO 2631-5:2004 spine models on the shock test signal vs Chrono's reference", quick=True)
def iso2631_5_test_signal(ctx):
    """x/y and z spine responses to the shock test signal against the reference values of [8]."""
    from truckride.comfort import iso2631_5 as m

    a = shock_test_signal()
    out = []
    ref = _chrono_reference("xy")
    worst, got = 0.0, {}
    for axis in ("x", "y"):
        f = _features(m.spine_response(a, FS_5, axis))
        got[axis] = f.tolist()
        half_unit = 0.5 * 10.0 ** (np.floor(np.log10(np.abs(ref))) - 3)  # half a unit of the 4th figure
        worst = max(worst, float(np.max(np.abs(f - ref) / half_unit)))
    out.append(ctx.result(
        "ISO 2631-5:2004 x/y spine model, shock test signal: max, min, max after 0.5 s", worst,
        "<= 1 half-unit of the 4th significant figure (the reference's rounding)",
        f"Chrono utest_CH_ISO2631.cpp [8]: {ref[0]:g}, {ref[1]:g}, {ref[2]:g} m/s² (its own tolerance 10 %, ISO 8041)",
        worst <= 1.0, unit="half-units", details={"measured": got, "reference": ref.tolist()},
        notes="The x/y model is a second-order difference equation with coefficients printed to 6–7 digits, so the "
              "only admissible difference from a 4-digit reference is its rounding."))
    ref = _chrono_reference("z")
    A = m.spine_response(a, FS_5, "z")
    f = _features(A)
    dev = f / ref - 1
    # The printed weights have 5 decimals (0.00037 is two figures): draw every weight uniformly within
    # ±0.5e-5 of its printed value and take the scatter of the three quantities (fixed seed).
    rng = np.random.default_rng(2631)
    sets = 400
    wh = m.Z_W_HIDDEN[None] + rng.uniform(-0.5e-5, 0.5e-5, (sets, *m.Z_W_HIDDEN.shape))
    wo = m.Z_W_OUT[None] + rng.uniform(-0.5e-5, 0.5e-5, (sets, m.Z_W_OUT.size))
    nominal = _z_network_batch(a, m.Z_W_HIDDEN[None], m.Z_W_OUT[None])[0]
    scatter = _features(_z_network_batch(a, wh, wo)).std(axis=1) / np.abs(f)
    tol = 2 * scatter
    out.append(ctx.result(
        "ISO 2631-5:2004 z spine network, shock test signal: max, min, max after 0.5 s", 100 * float(np.max(np.abs(dev))),
        "each |deviation| <= 2σ of the scatter that the weights' printed precision (±0.5e-5) gives: "
        + " / ".join(f"{100 * t:.1f}" for t in tol) + " %",
        f"Chrono utest_CH_ISO2631.cpp [8]: {ref[0]:g}, {ref[1]:g}, {ref[2]:g} m/s² (its own tolerance 10 %, ISO 8041)",
        bool(np.all(np.abs(dev) <= tol)), unit="%",
        details={"measured": f.tolist(), "reference": ref.tolist(), "deviation": dev.tolist(),
                 "scatter_1sigma": scatter.tolist(), "batch_vs_module_max_abs": float(np.max(np.abs(nominal - A)))},
        notes="The network's 99 weights are printed to 5 decimals; a reference computed with unrounded weights "
              "differs from ours by an amount whose spread this row measures (400 draws, seed 2631). The three "
              "deviations (" + ", ".join(f"{100 * v:+.1f}" for v in dev) + " %) also lie inside the reference's "
              "own 10 %."))
    return out


def _jolts(fs: float = 500.0, duration: float = 20.0, amp: float = 6.0) -> np.ndarray:
    """Gaussian jolts every 2 s [m/s²] (a stationary shock record)."""
    t = np.arange(0, duration, 1 / fs)
    return amp * np.exp(-((((t % 2.0) - 1.0) / 0.04) ** 2))


@check("road_events", "ISO 2631-5:2004 dose algebra in closed form", quick=True)
def iso2631_5_closed_forms(ctx):
    """D = (Σ A_i⁶)^(1/6), linearity of x/y, repeated records, daily scaling, S_ed, R, zero signal."""
    from truckride.comfort import iso2631_5 as m

    out = []
    peaks = np.array([1.0, 2.0, 3.0, 0.5])
    d = m.acceleration_dose(peaks)
    want = float((1 + 64 + 729 + 0.5 ** 6) ** (1 / 6))
    d64 = m.acceleration_dose(np.ones(64))
    err = max(abs(d / want - 1), abs(d64 / 2.0 - 1))
    out.append(ctx.result("ISO 2631-5:2004 dose of given peaks: D = (Σ A_i⁶)^(1/6)", err, "<= 1e-12 (rounding)",
                          f"(1 + 2⁶ + 3⁶ + 0.5⁶)^(1/6) = {want:.6f}; 64 unit peaks: 64^(1/6) = 2", err <= 1e-12,
                          unit="rel.", details={"dose": d, "dose_64": d64}))
    fs = 500.0
    ax = _jolts(fs, 20.0, 2.0)
    r1 = m.shock_dose(ax, ax, None, fs, exposure_time=28800.0)
    r3 = m.shock_dose(3 * ax, 3 * ax, None, fs, exposure_time=28800.0)
    err = max(abs(r3.d_k[k] / (3 * r1.d_k[k]) - 1) for k in "xy")
    out.append(ctx.result("ISO 2631-5:2004 x/y: D_k(3·a) = 3·D_k(a) (linear spine model)", err, "<= 1e-9 (rounding)",
                          "homogeneity of the linear x/y model and of the peak dose", err <= 1e-9, unit="rel.",
                          details={"D_x": r1.d_k["x"], "D_x(3a)": r3.d_k["x"]}))
    # n repeats of one shock, each after 4 s of rest: the sum of sixth powers grows n-fold. The lead-in
    # lets the z network settle from its zero history to its rest output before the first shock.
    a = shock_test_signal() * 4.0
    rest = np.zeros(int(4 * FS_5))
    once = np.concatenate([rest, a])
    n = 4
    rep = np.concatenate([once] * n)
    d1 = m.shock_dose(once, None, once, FS_5, exposure_time=3600.0)
    dn = m.shock_dose(rep, None, rep, FS_5, exposure_time=3600.0)
    err_k = max(abs(dn.d_k[k] / (d1.d_k[k] * n ** (1 / 6)) - 1) for k in "xz")
    err_kd = max(abs(dn.d_kd[k] / d1.d_kd[k] - 1) for k in "xz")
    err = max(err_k, err_kd)
    out.append(ctx.result(f"ISO 2631-5:2004: {n} repeats of a shock record give D_k × {n}^(1/6), D_kd unchanged (x, z)",
                          err, "<= 1e-4", "D_k = (Σ A_i⁶)^(1/6) over n equal sets of peaks; "
                          "D_kd = D_k (t_d/t_m)^(1/6) with t_m × n", err <= 1e-4, unit="rel.",
                          details={"D_k_once": d1.d_k, "D_k_repeated": dn.d_k, "err_Dk": err_k, "err_Dkd": err_kd},
                          notes="Each shock follows 4 s of rest: the x/y model's response has decayed by "
                                "exp(−ζω_n·4 s) ≈ 8e-6 and the z network has settled to its rest output, so every "
                                "repeat gives the same peaks to far better than 1e-4. A daily dose does not depend "
                                "on how long a stationary record is — the point of the (t_d/t_m)^(1/6) scaling."))
    az = _jolts(fs, 20.0, 6.0)
    rd1 = m.shock_dose(0.5 * az, 0.3 * az, az, fs, exposure_time=4 * 3600.0)
    rd2 = m.shock_dose(0.5 * az, 0.3 * az, az, fs, exposure_time=8 * 3600.0)
    ratios = [rd2.d_kd[k] / rd1.d_kd[k] for k in "xyz"] + [rd2.s_ed / rd1.s_ed]
    s_ed = sum((m.M_K[k] * rd2.d_kd[k]) ** 6 for k in "xyz") ** (1 / 6)
    err = max(max(abs(q / 2 ** (1 / 6) - 1) for q in ratios), abs(rd2.s_ed / s_ed - 1))
    out.append(ctx.result("ISO 2631-5:2004 daily exposure doubled: D_kd and S_ed × 2^(1/6); "
                          "S_ed = (Σ (m_k D_kd)⁶)^(1/6)", err, "<= 1e-12 (rounding)",
                          "Annex C [7]: D_kd = D_k (t_d/t_m)^(1/6); m_x, m_y, m_z = 0.015, 0.035, 0.032 MPa/(m/s²)",
                          err <= 1e-12 and (m.M_K["x"], m.M_K["y"], m.M_K["z"]) == (0.015, 0.035, 0.032), unit="rel.",
                          details={"ratios": ratios, "s_ed_8h": rd2.s_ed}))
    b, N = 30.0, 240.0
    r = m.factor_r(0.5, start_age=b, years=1, days_per_year=N)
    want = 0.5 * N ** (1 / 6) / (6.75 - 0.066 * (b + 1) - 0.25)
    err = abs(r / want - 1)
    out.append(ctx.result("ISO 2631-5:2004 factor R for one year: S_ed N^(1/6) / (S_u,1 − c)", err,
                          "<= 1e-12 (rounding)",
                          f"Annex C [7] (form from an independent implementation): S_u,1 = 6.75 − 0.066·(b + 1) MPa, "
                          f"c = 0.25 MPa; S_ed 0.5 MPa, b {b:g} y, N {N:g} d → {want:.5f}", err <= 1e-12, unit="rel.",
                          details={"R": r}, notes="S_u and c are UNVERIFIED against the printed standard (see "
                                                  "truckride.comfort.iso2631_5); the row checks the formula."))
    zero = np.zeros(int(10 * fs))
    rz = m.shock_dose(zero, zero, zero, fs, exposure_time=28800.0)
    vals = [rz.d_k[k] for k in "xyz"] + [rz.s_ed, rz.r]
    out.append(ctx.result("ISO 2631-5:2004 zero seat signal: D_k, S_ed, R = 0", float(max(vals)), "== 0",
                          "no shock, no dose (the z network rests at a negative output, so no compressive peak)",
                          max(vals) == 0.0, unit="m/s² or MPa", details={"d_k": rz.d_k, "s_ed": rz.s_ed, "r": rz.r}))
    return out


# ----------------------------------------------------------------------------------- enveloping tire
@functools.lru_cache(maxsize=1)
def truck_tires() -> dict:
    """{'front': (R, δ0), 'rear': (R, δ0)} of the realistic truck [m]: free radius and static deflection."""
    from truckride.params import load_params
    from truckride.truck.builder import build_truck_spec

    p = load_params("realistic")
    r_free = build_truck_spec(p, driver=False).tire_free_radius
    return {a.name: (float(r_free[f"{a.name}_L"]), float(r_free[f"{a.name}_L"] - a.tire.radius)) for a in p.axles}


def _rays():
    from truckride.terrain.envelope import RAYS, THETA_MAX

    return np.linspace(-THETA_MAX, THETA_MAX, RAYS)


BISECTIONS = 60  # halvings of the reference's bracket: a 0.1 m bracket → 1e-19 m, below rounding


def bisected_effective_height(height, x, R: float, d0: float) -> np.ndarray:
    """Effective height by bisection of eq. (1) of :mod:`truckride.terrain.envelope` itself [m].

    F(h) = Σ_i max(0, R − (h − z_i)/cos θ_i)·cos θ_i with z_i = z(x + ρ sin θ_i), solved for
    F(h*) = F_flat(R − δ0) by halving [ρ + min z_i, ρ + max z_i] :data:`BISECTIONS` times: the same
    equation as the module, by a different algorithm (the module takes the closed-form root of the
    piecewise-linear load), so a slip in either shows.
    """
    th = _rays()
    rho = R - d0
    c = np.cos(th)
    x = np.asarray(x, dtype=float)
    z = height(x[:, None] + rho * np.sin(th)[None, :])
    f_flat = (np.maximum(0.0, R - rho / c) * c).sum()
    lo, hi = rho + z.min(axis=1), rho + z.max(axis=1)
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        above = (np.maximum(0.0, R - (mid[:, None] - z) / c) * c).sum(axis=1) > f_flat  # the hub must rise
        lo, hi = np.where(above, mid, lo), np.where(above, hi, mid)
    return 0.5 * (lo + hi) - rho


ROUND = 1e-12  # m: the module takes the closed-form root of eq. 2, so only rounding separates it from a
# closed form (sums of 25 terms of ~0.5 m: a few 1e-16 m each)


def _contact(R, d0):
    """(rays in flat-road contact, their margins R cos θ − ρ [m])."""
    th = _rays()
    margin = R * np.cos(th) - (R - d0)
    return th[margin > 0], margin


@check("road_events", "enveloping tire: radial-spring effective road vs closed forms", quick=True)
def envelope_closed_forms(ctx):
    """Flat, slope, long wave, cleat and step on the realistic truck's tires (see the module docstring)."""
    from truckride.terrain.envelope import contact_half_length
    from truckride.terrain.envelope import radial_spring_height as rsh

    out = []
    tires = truck_tires()
    src = "radial-spring tire (Davis 1974; Captain, Boghani & Wormley 1979) [9]"
    geo = {k: {"R": R, "d0": d0, "a": contact_half_length(R, d0), "N_c": int(_contact(R, d0)[0].size)}
           for k, (R, d0) in tires.items()}
    tires_txt = "; ".join(f"{k} R {g['R']:.4f} m, δ0 {1000 * g['d0']:.1f} mm, a {g['a']:.3f} m, {g['N_c']} rays in contact"
                          for k, g in geo.items())
    x = np.linspace(-2.0, 2.0, 401)
    # flat road: the bracket is empty (every ray sees one height): exact
    worst = max(float(np.max(np.abs(rsh(lambda x, y: 0.04 + 0.0 * x, x, 0.0, r_free=R, deflection=d0) - 0.04)))
                for R, d0 in tires.values())
    out.append(ctx.result("radial tire, flat road 40 mm up: |z_e − 0.04 m| (front and rear tires)", worst, "<= 1e-12 m",
                          f"a flat road is its own effective road (eq. 2) — {src}", worst <= 1e-12, unit="m",
                          details={"tires": geo}))
    # constant slope: translation along a plane = lifting it, so z_e − s·x is constant (exact slope);
    # the height itself is exact while no ray enters or leaves the contact: |s| < s_max
    rows = {}
    ok = True
    for k, (R, d0) in tires.items():
        # on the plane ray i's margin becomes m_i + s·ρ sin θ_i: it changes sign once |s| > |m_i|/(ρ|sin θ_i|)
        _, margin = _contact(R, d0)
        side = np.abs(np.sin(_rays())) > 0  # the vertical ray's margin does not move
        s_max = float(np.min(np.abs(margin[side]) / ((R - d0) * np.abs(np.sin(_rays()[side])))))
        res = {"s_max": s_max}
        for s in (0.5 * s_max, 0.02, 0.05):
            ze = rsh(lambda x, y, s=s: s * x, x, 0.0, r_free=R, deflection=d0)
            off = ze - s * x
            res[f"{s:.4g}"] = {"offset_mean": float(off.mean()), "offset_ptp": float(np.ptp(off))}
            ok &= float(np.ptp(off)) <= ROUND
            if s < s_max:
                ok &= float(np.max(np.abs(off))) <= ROUND
        rows[k] = res
    ptp = max(v[f"{s:.4g}"]["offset_ptp"] for v in rows.values() for s in (0.02, 0.05))
    out.append(ctx.result("radial tire, constant slopes (½s_max, 2 %, 5 %): effective slope exact, height exact below s_max",
                          ptp, f"z_e − s·x constant to {ROUND:g} m (rounding); = 0 to it below s_max",
                          "derived from eq. 1: on a plane the ray sums' odd terms cancel while the contact set holds "
                          "(|s| < s_max = " + ", ".join(f"{k} {100 * v['s_max']:.2f} %" for k, v in rows.items())
                          + f"); beyond it z_e is offset by a constant — {src}", ok, unit="m", details=rows,
                          notes="Above s_max a boundary ray enters the contact on the uphill side and z_e sits a "
                                "constant amount above the plane (front / rear: "
                                + " / ".join(f"{1000 * v['0.02']['offset_mean']:.2f}" for v in rows.values()) + " mm at 2 %, "
                                + " / ".join(f"{1000 * v['0.05']['offset_mean']:.2f}" for v in rows.values()) + " mm at 5 %): "
                                "a shift of the static ride height, no ride input. The unit test's exactness at 2 % "
                                "holds for its 25 mm deflection, not for every tire of the truck."))
    # 10 m sine: z_e = G z with G = <cos(kρ sinθ_i)> over the contact rays (derived)
    lam, amp = 10.0, 0.01
    k_w = 2 * math.pi / lam
    res, ok = {}, True
    for k, (R, d0) in tires.items():
        th, _ = _contact(R, d0)
        ze = rsh(lambda x, y: amp * np.sin(k_w * x), x, 0.0, r_free=R, deflection=d0)
        G = float(np.linalg.lstsq(np.sin(k_w * x)[:, None], ze, rcond=None)[0][0] / amp)
        G_pred = float(np.mean(np.cos(k_w * (R - d0) * np.sin(th))))
        bound = 0.5 * (k_w * geo[k]["a"]) ** 2
        err_amp = float(np.max(np.abs(ze - amp * np.sin(k_w * x))) / amp)
        res[k] = {"attenuation": 1 - G, "predicted": 1 - G_pred, "bound_half_ka2": bound, "max_error_of_amplitude": err_amp}
        ok &= abs(G - G_pred) <= ROUND / amp and 1 - G <= bound
    out.append(ctx.result("radial tire, 10 m wave 10 mm: attenuation 1 − G vs ⟨cos(kρ sinθ_i)⟩ (front / rear)",
                          " / ".join(f"{100 * v['attenuation']:.4f} %" for v in res.values()),
                          f"|G − G_pred| <= {ROUND / amp:g} (rounding); 1 − G <= ½(ka)²",
                          "derived: " + " / ".join(f"{100 * v['predicted']:.4f} %" for v in res.values())
                          + " (bound ½(ka)²: " + " / ".join(f"{100 * v['bound_half_ka2']:.2f} %" for v in res.values())
                          + f") — {src}", ok, details=res,
                          notes="In the linear regime z_e is the mean of the road under the contact rays, so a sine "
                                "keeps its phase and loses ½(kρ)²⟨sin²θ⟩ of its amplitude. Front / rear: deflections "
                                + " / ".join(f"{1000 * g['d0']:.1f}" for g in geo.values()) + " mm, "
                                + " / ".join(str(g["N_c"]) for g in geo.values()) + " rays in contact, largest amplitude "
                                "error " + " / ".join(f"{100 * v['max_error_of_amplitude']:.3f}" for v in res.values())
                                + " %; the 0.2 % that tests/terrain asserts is for a 25 mm deflection (next row): a "
                                  "tire with a longer contact loses more, as ½(ka)² says."))
    R0, D0 = 0.53, 0.025  # the unit test's tire (tests/terrain/test_terrain_envelope.py)
    xx = np.linspace(-1, 1, 201)
    ze = rsh(lambda x, y: amp * np.sin(k_w * x), xx, 0.0, r_free=R0, deflection=D0)
    e = float(np.max(np.abs(ze - amp * np.sin(k_w * xx))) / amp)
    out.append(ctx.result("radial tire R 0.53 m, δ0 25 mm, 10 m wave: max |z_e − z| / amplitude", 100 * e, "<= 0.2 %",
                          f"long waves pass unchanged (tests/terrain/test_terrain_envelope.py) — {src}", e <= 0.002,
                          unit="%", notes="Wavelength 10 m against a 0.32 m contact: the issue's 'agree for long "
                                          "wavelengths'. The truck's own tires are in the row above."))
    # cleat 20 mm × 20 mm: under one ray at a time → z_e,max = h / N_c
    H, ell = 0.02, 0.02
    xc = np.linspace(-0.4, 0.4, 8001)
    res, ok = {}, True
    for k, (R, d0) in tires.items():
        road = lambda x, y=0.0: np.where(np.abs(x) < ell / 2, H, 0.0)  # noqa: E731
        ze = rsh(road, xc, 0.0, r_free=R, deflection=d0)
        want = H / geo[k]["N_c"]
        rho = R - d0
        cont = H * ell / (2 * rho * math.acos(rho / R))  # the continuous tread's value (∫ over the contact angle)
        inside = np.abs(xc) < geo[k]["a"]
        res[k] = {"max": float(ze.max()), "h_over_Nc": want, "continuous_theory": cont,
                  "share_of_contact_travel_at_zero": float(np.mean(ze[inside] < 1e-9))}
        ok &= abs(ze.max() - want) <= ROUND and ze.max() <= 0.2 * H
    out.append(ctx.result("radial tire, cleat 20 mm × 20 mm: bridged, z_e,max = h/N_c (front / rear)",
                          " / ".join(f"{1000 * v['max']:.3f} mm" for v in res.values()),
                          f"= h/N_c to {ROUND:g} m (rounding), and <= 0.2 h = 4 mm (the unit test's bound)",
                          "derived: h/N_c = " + " / ".join(f"{1000 * v['h_over_Nc']:.3f} mm" for v in res.values())
                          + f" (the cleat is narrower than the rays' spacing on the road, ρ·sin 5° ≈ "
                            f"{1000 * (tires['rear'][0] - tires['rear'][1]) * math.sin(float(_rays()[1] - _rays()[0])):.0f} mm) — {src}", ok,
                          details=res | {"tires": tires_txt},
                          notes="The 25 discrete rays (5° apart) see a cleat narrower than their spacing one at a "
                                "time: z_e is a comb of spikes h/N_c, zero between them "
                                "over " + " / ".join(f"{100 * v['share_of_contact_travel_at_zero']:.0f} %" for v in res.values())
                                + " of the travel under the contact (figure); a continuous tread would give a smooth basin of "
                                  "height h·ℓ/(2ρθ_c) = " + " / ".join(f"{1000 * v['continuous_theory']:.2f} mm" for v in res.values())
                                + ", about half. In the truck the heightfield's bilinear cells widen a cleat and "
                                  "soften the comb."))
    # step 50 mm: exact piecewise-linear solution, onset at −ρ sin θ* before −a, on top by +2a
    Hs = 0.05
    xs = np.linspace(-1.0, 1.0, 2001)  # 1 mm stations
    step = lambda x, y=0.0: np.where(x > 0, Hs, 0.0)  # noqa: E731
    res, ok = {}, True
    for k, (R, d0) in tires.items():
        rho, a = R - d0, geo[k]["a"]
        ze = rsh(step, xs, 0.0, r_free=R, deflection=d0)
        ex = bisected_effective_height(step, xs, R, d0)
        allth = _rays()
        th_star = float(allth[(R * np.cos(allth) - (rho - Hs)) > 0].max())
        onset_want = -rho * math.sin(th_star)
        onset = float(xs[np.flatnonzero(ze > 1e-9)[0]])
        th_cont = math.acos((rho - Hs) / R)
        res[k] = {"onset": onset, "onset_derived": onset_want, "theta_star_deg": math.degrees(th_star), "onset_continuous": -rho * math.sin(th_cont),
                  "a": a, "max_vs_bisection": float(np.max(np.abs(ze - ex))), "z_at_minus_a_over_H": float(np.interp(-a, xs, ze) / Hs),
                  "z_at_0_over_H": float(np.interp(0.0, xs, ze) / Hs), "z_at_2a_minus_H": float(np.interp(2 * a, xs, ze) - Hs),
                  "monotone": bool(np.all(np.diff(ze) >= -1e-9))}
        ok &= (res[k]["max_vs_bisection"] <= ROUND and 0 <= onset - onset_want < 1.001e-3
               and onset < -a and res[k]["monotone"] and abs(res[k]["z_at_2a_minus_H"]) <= 1e-6)
    out.append(ctx.result("radial tire, step 50 mm: climb begins at −ρ sin θ*, before −a; z_e vs a bisection of eq. 1",
                          " / ".join(f"{v['onset']:.3f} m" for v in res.values()),
                          f"onset within one 1 mm station of −ρ sin θ* and < −a; |z_e − bisection of eq. 1| <= {ROUND:g} m; "
                          "monotone; = H by +2a",
                          "derived: onset " + " / ".join(f"{v['onset_derived']:.3f} m" for v in res.values())
                          + ", −a = " + " / ".join(f"{-v['a']:.3f} m" for v in res.values())
                          + f"; a 60-step bisection of eq. 1 — {src}", ok, details=res,
                          notes="θ* is the largest ray with R cos θ* > ρ − H ("
                                + " / ".join(f"{v['theta_star_deg']:.0f}°" for v in res.values()) + "): it reaches the "
                                "raised road first. A continuous tread starts at −ρ sin(acos((ρ − H)/R)) = "
                                + " / ".join(f"{v['onset_continuous']:.3f} m" for v in res.values())
                                + ", one ray spacing earlier. At the step z_e ≈ "
                                + " / ".join(f"{100 * v['z_at_0_over_H']:.0f} %" for v in res.values())
                                + " of H (the unit test asks 30–80 %)."))
    if ctx.figures_enabled:
        p = plt()
        fig, axs = p.subplots(1, 2, figsize=(10, 3.6))
        R, d0 = tires["rear"]
        axs[0].plot(xs, 1000 * step(xs), "k-", lw=1, label="road")
        axs[0].plot(xs, 1000 * rsh(step, xs, 0.0, r_free=R, deflection=d0), label="radial tire, 25 rays")
        axs[0].plot(xs, 1000 * rsh(step, xs, 0.0, r_free=R, deflection=d0, rays=1201), "--", label="continuous tread (1201 rays)")
        axs[0].axvline(-geo["rear"]["a"], color="0.6", lw=0.8)
        axs[0].set(xlabel="hub position relative to the step x [m]", ylabel="effective height z_e [mm]",
                   title="50 mm step, rear tire (realistic truck)", xlim=(-0.5, 0.5))
        axs[0].legend(fontsize=8)
        road = lambda x, y=0.0: np.where(np.abs(x) < ell / 2, H, 0.0)  # noqa: E731
        axs[1].plot(xc, 1000 * rsh(road, xc, 0.0, r_free=R, deflection=d0), label="radial tire, 25 rays")
        axs[1].plot(xc, 1000 * rsh(road, xc, 0.0, r_free=R, deflection=d0, rays=1201), "--", label="continuous tread")
        axs[1].set(xlabel="hub position relative to the cleat x [m]", ylabel="effective height z_e [mm]",
                   title="20 mm × 20 mm cleat, rear tire", xlim=(-0.4, 0.4))
        axs[1].legend(fontsize=8)
        fig.tight_layout()
        out[-1].figures = ctx.figure(fig, "road_events_envelope")
    return out


@check("road_events", "radial tire vs point follower: seat z a_w, class C at 80 km/h")
def radial_vs_point_drive(ctx):
    """Two 8 s drives of the realistic truck (class C, 80 km/h, seed 1): seat z a_w within 3 %."""
    from truckride.truck.drive import drive_simulation, seat_report

    aw = {}
    for tire in ("point", "radial"):
        sim, _ = drive_simulation("realistic", road="C", speed_kmh=80.0, duration=8.0, seed=1, tire=tire,
                                  tire_fx=False)  # the road the tires follow alone
        aw[tire] = seat_report(sim.run(), run_in=2.0)["z"].a_w
    diff = aw["radial"] / aw["point"] - 1
    return ctx.result("radial tire vs point follower: seat z a_w, class C, 80 km/h, 8 s (6 s after 2 s run-in)",
                      100 * diff, "|difference| <= 3 %",
                      f"point follower {aw['point']:.4f} m/s² on the same road; long waves dominate the seat "
                      "(contact 0.35–0.40 m vs wavelengths of metres at its 1–10 Hz)", abs(diff) <= 0.03, unit="%",
                      details=aw,
                      notes="The seat's Wk-weighted response lies at 1–10 Hz, i.e. wavelengths of 2–22 m at 22 m/s, "
                            "where the envelope loses ½(kρ)²⟨sin²θ⟩ = 0.01–6 % of the road's amplitude (the 10 m row "
                            "scaled by (10 m/λ)²), and an ISO 8608 road's amplitude grows with wavelength, so the long "
                            "end dominates. 3 % is the bound of tests/truck/test_truck_tires.py: the loss is under "
                            "1 % above 5 m (below 4.4 Hz, where the body and frame modes put most of the seat's "
                            "a_w) and at most 6 % at 10 Hz, so the two tires on one road can differ by a few % at "
                            "most. Full run only: two MuJoCo drives, about 2 s.")


# ------------------------------------------------------------------------------ tandem elliptical cam
CAM_TOL = 1e-7  # m: the cam kernel's maxima are exact per straight road piece up to its e(u) table


def _cam_closed_forms(cam, x):
    """(name, w_module, w_closed_form) of a 10 mm and a 50 mm step and a 20 mm × 20 mm cleat on ``cam``
    (derived: h(x) = max_u z(x + u) − e(u); a step of H at 0: h = H − e(−x) ahead of it, H beyond; a
    cleat H × ℓ: H over its top, H − e(|x| − ℓ/2) beside; w = (h(x + l_s/2) + h(x − l_s/2))/2)."""
    from truckride.terrain.envelope import cam_shape, tandem_cam_track

    def e(u):
        return cam_shape(u, cam.a_e, cam.b_e, cam.c_e)

    def tandem(h):
        return 0.5 * (h(x + cam.l_s / 2) + h(x - cam.l_s / 2))

    out = []
    for H in (0.01, 0.05):
        xk, zk = np.array([-10.0, -1e-6, 0.0, 10.0]), np.array([0.0, 0.0, H, H])
        w, _ = tandem_cam_track(xk, zk, x, cam)
        out.append((f"step {1000 * H:.0f} mm", w, tandem(lambda q, H=H: np.where(q >= 0, H, np.maximum(0.0, H - e(-q))))))
    H, ell = 0.02, 0.02
    xk = np.array([-10.0, -ell / 2 - 1e-6, -ell / 2, ell / 2, ell / 2 + 1e-6, 10.0])
    w, _ = tandem_cam_track(xk, np.array([0.0, 0.0, H, H, 0.0, 0.0]), x, cam)
    d = lambda q: np.abs(q) - ell / 2  # noqa: E731
    out.append(("cleat 20 mm × 20 mm", w, tandem(lambda q: np.where(d(q) <= 0, H, np.maximum(0.0, H - e(d(q)))))))
    return out


@check("road_events", "enveloping tire: tandem elliptical cam vs closed forms", quick=True)
def tandem_cam_closed_forms(ctx):
    """Steps, a cleat and long waves on the realistic truck's cams (module truckride.terrain.envelope)."""
    from truckride.params import load_params
    from truckride.params.statics import axle_cams
    from truckride.terrain.envelope import tandem_cam_gain, tandem_cam_road

    p = load_params("realistic")
    cams = dict(zip((a.name for a in p.axles), axle_cams(p), strict=True))
    src = ("Schmeitz's tandem elliptical cam (Schmeitz 2004; MF-Swift), eq. 3 of truckride.terrain.envelope; "
           "sizes MF-Tyre 6.x defaults a_e = b_e = r0, c_e = 1.8, l_s = 0.8 a (ESTIMATE)")
    x = np.linspace(-1.0, 1.0, 2001)
    rows, worst, fig_data = {}, 0.0, {}
    for k, cam in cams.items():
        for name, w, ref in _cam_closed_forms(cam, x):
            err = float(np.max(np.abs(w - ref)))
            worst = max(worst, err)
            rows[f"{k} {name}"] = {"max_error_m": err, "peak_w_m": float(w.max()),
                                   "climb_starts_m": float(x[np.argmax(w > 1e-9)])}
            fig_data[(k, name)] = w
    out = [ctx.result("tandem cam: steps 10 / 50 mm and a 20 mm cleat, |w − closed form| (front, rear cams)", worst,
                      f"<= {CAM_TOL:g} m (the kernel's e(u) table)", f"derived closed forms — {src}", worst <= CAM_TOL,
                      unit="m", details={"cams": {k: vars(c) for k, c in cams.items()}, "rows": rows},
                      notes="Where the point follower jumps, the cams climb from l_s/2 + u_H ahead of the edge "
                            "(front / rear, 10 mm step: " + " / ".join(f"{-1000 * rows[f'{k} step 10 mm']['climb_starts_m']:.0f}"
                                                                      for k in cams) + " mm ahead of the hub), and "
                            "lift the cams only part way onto a 20 mm cleat (peak " + " / ".join(
                                f"{1000 * rows[f'{k} cleat 20 mm × 20 mm']['peak_w_m']:.1f}" for k in cams)
                            + " mm), spreading it over ~0.4 m: the two cams straddle it.")]
    # long waves: the linear filter cos(π n l_s) of the modal models, plus the cams' ride above the plane
    lam = np.array([4.0, 8.0, 16.0, 32.0])
    amp = 0.004 * lam / 4.0
    xs = np.linspace(0, 60, 6001)
    res, ok = {}, True
    for k, cam in cams.items():
        w, _ = tandem_cam_road(lambda q: sum(a * np.sin(2 * np.pi * q / L) for a, L in zip(amp, lam, strict=True)), xs, cam)
        G = tandem_cam_gain(1 / lam, cam.l_s)
        A = np.stack([np.sin(2 * np.pi * xs / L) for L in lam] + [np.ones_like(xs)], axis=1)
        fit = np.linalg.lstsq(A, w, rcond=None)[0]
        err = float(np.max(np.abs(fit[:-1] / amp - G)))
        res[k] = {"gain_4m": float(fit[0] / amp[0]), "predicted_4m": float(G[0]), "max_gain_error": err,
                  "plane_offset_m": float(fit[-1])}
        ok &= err <= 2e-3
    out.append(ctx.result("tandem cam, waves of 4–32 m (slopes 0.6 %): fitted gains vs cos(π n l_s) (front / rear)",
                          max(v["max_gain_error"] for v in res.values()), "<= 2e-3 (the cams' ride e*(s) above the plane)",
                          "derived: each cam follows a road curving less than itself, the two average it over l_s — "
                          "the modal models' enveloping filter (truckride.modal.spectral.envelope_gains) — " + src, ok,
                          details=res, notes="Gains at 4 m: " + " / ".join(f"{v['gain_4m']:.5f} (cos: {v['predicted_4m']:.5f})"
                                                                        for v in res.values())
                          + "; beyond the filter the cams ride a constant " + " / ".join(
                              f"{1e6 * v['plane_offset_m']:.1f}" for v in res.values()) + " µm above the road."))
    if ctx.figures_enabled:
        fig, ax = plt().subplots(figsize=(7, 3.2))
        for (k, name), w in fig_data.items():
            if k == "rear":
                ax.plot(x, 1000 * w, label=f"rear cam, {name}")
        ax.set_xlabel("hub station relative to the obstacle [m]")
        ax.set_ylabel("effective height w [mm]")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        out[0].figures = ctx.figure(fig, "tandem_cam_obstacles")
    return out


@check("road_events", "tandem-cam truck vs point follower on long waves: seat and cab a_w")
def cam_vs_point_long_waves(ctx):
    """Two 10 s drives of the realistic truck on a class C road holding only λ >= 4 m, no F_x."""
    from truckride.comfort import rms, weight
    from truckride.params import load_params
    from truckride.terrain import generate_road, to_heightfield
    from truckride.truck.options import BuildOptions
    from truckride.truck.simulate import TruckSimulation

    p = load_params("realistic")
    V = 60 / 3.6
    hf = to_heightfield(generate_road("C", length=V * 10 + 30, dx=0.05, seed=5, band=(0.011, 0.25)), cell_y=0.25)
    sig = {t: TruckSimulation(p.with_tire_envelope(t), hf, speed=V, duration=10.0,
                              options=BuildOptions(tire_fx=False)).run().after(2.0) for t in ("cam", "point")}
    aw = {t: {ch: float(rms(weight(s[ch], s.fs, "Wk"))) for ch in ("seat_acc_z", "cab_floor_acc_z")} for t, s in sig.items()}
    worst = max(abs(aw["cam"][ch] / aw["point"][ch] - 1) for ch in aw["cam"])
    return ctx.result("tandem cam vs point follower, class C band 0.011–0.25 cycle/m, 60 km/h: max |a_w ratio − 1|",
                      100 * worst, "<= 1 %", "the issue's 'agree for long wavelengths': the filter loses "
                      "1 − cos(π n l_s) <= 0.8 % of the road at 4 m (front tire; rear 0.6 %)", worst <= 0.01, unit="%", details=aw,
                      notes="Seat and cab floor, Wk, after 2 s; the same heightfield for both trucks. The longitudinal "
                            "forces are off in both (the point truck has none by default).")
