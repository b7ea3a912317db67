"""Group ``stationarity``: the truck's response is stationary, so runs of different lengths compare.

An undamped mode driven by a random input integrates it: its amplitude wanders on a time scale of
minutes and the a_w of a drive depends on how long it lasted (the default truck's 24 Hz axle
wind-up once made the 10-s window r.m.s. of ``frame_mid_acc_z`` wander by 3.5× over 160 s).  The
checks drive long enough to see it and judge every acceleration channel.

Window check (one row per drive)
    Every ``*_acc_{x,y,z}`` channel (frame, axle, cab floor, seat, driver; unweighted) after a 2 s
    run-in is cut into 10-s windows and judged by :func:`truckride.comfort.stationarity.assess`:
    no Mann–Kendall trend of the window r.m.s.; their max/min within the bound that a stationary
    Gaussian response of the channel's own statistical bandwidth B_e = (∫S df)²/∫S² df exceeds
    with the stated probability (the range of N window mean squares modelled as
    (μ/ν) χ²_ν, ν = 2 B_e T, Bendat & Piersol [1]_ ch. 8; derivation in that module); and
    B_e T ≥ 5 (adjacent windows correlated by ρ₁ ≈ 1/(4 B_e T) ≤ 0.05, the independence both tests
    need).  The false-alarm probability is 1 % per drive, Bonferroni over its channels
    (:data:`truckride.range_checks.STATIONARITY_ALPHA`, the drive warning's own rule), so the
    tolerance is derived, not picked: a stationary truck fails a row with probability ≤ 1 %.

Matrix (full run): for every shipped parameter set (:data:`truckride.params.io.BUILTIN_SETS`, so a
set added later joins by itself), 300-s drives at 60 km/h, seed 1:

* class C: every tire model (point, patch, cam, radial) with and without the longitudinal tire
  forces (``tire_fx``);
* classes B and D: the set's default tire with its default ``tire_fx`` (on where the tire
  envelopes);
* classes C and D with the skyhook controller (ideal dampers) on the default tire.

That is 4·2 + 2 + 2 = 12 drives per two-axle set, about 6 min for both on 2 cores (a 300 s drive takes
10–25 s: the radial and cam tires cost most); a reduced matrix, not the full 4·2·3 factorial (a
quarter of an hour): the tire model and ``tire_fx`` decide what excites the axles and are varied
in full on the middle class, the class scales the amplitude (the ranges of the springs, stops and
tire lift-off) and is varied on the default truck, the controller changes the damping.  The other
layouts (:data:`FULL_MATRIX_SETS` names the two-axle sets) stand on the same tire models: their
reduced matrix is class C with and without ``tire_fx``, class D, and the skyhook on class C (4
drives), which exercises what they add — their linkages, air springs, units and couplings.

a_w of a 20 s and a 300 s drive (full run, one row per set)
    The ISO 2631-1 a_w (Wk) of every vertical seat, driver, cab-floor and frame channel of a 20 s
    and of the 300 s class C drive (default tire, seed 1; each after its 2 s run-in) must agree
    within the seed-to-seed spread, derived from the same statistic: the mean square of the
    weighted signal over T has relative standard deviation 1/√(B_w T) (B_w its statistical
    bandwidth, estimated from the 300 s drive), so ln a_w has σ = ½/√(B_w T) and
    d = ln(a_w,20 / a_w,300) has σ_d = ½ √(1/(B_w T₂₀) + 1/(B_w T₃₀₀)) for independent roads — and
    less where the 20-s road is the start of the 300-s one (positively correlated: the rule is
    conservative).  Tolerance |d| ≤ z σ_d, z = Φ⁻¹(1 − α/(2k)), α = 1 % Bonferroni over the k
    channels.  This is the defect a user sees: an undamped mode (an axle wind-up without its
    damping) makes a channel's a_w grow with the record's length instead of settling.

Quick subset: the ``realistic`` truck on class C at 60 km/h for 100 s (9 windows), with its default
longitudinal tire forces and without them: about 10 s.

References
----------
.. [1] J. S. Bendat, A. G. Piersol, *Random Data*, 4th ed., Wiley (2010), ch. 8.
.. [2] H. B. Mann, "Nonparametric tests against trend", Econometrica 13 (1945) 245–259.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from truckride.validate.core import check

__all__: list[str] = []

SPEED_KMH = 60.0
SEED = 1
RUN_IN = 2.0  # s, as truckride drive
LONG_S = 300.0
SHORT_S = 20.0
QUICK_S = 100.0
TIRES = ("point", "patch", "cam", "radial")
CONTROLLER = "skyhook"
AW_CHANNELS = ("seat_acc_z", "driver_pelvis_acc_z", "driver_torso_acc_z", "driver_head_acc_z", "cab_floor_acc_z",
               "frame_front_acc_z", "frame_mid_acc_z", "frame_rear_acc_z")
#: the two-axle sets, whose matrix varies every tire model; the other layouts (multi-axle rigids,
#: tractor-semitrailers) run the reduced one: class C with and without F_x, class D, skyhook on C
FULL_MATRIX_SETS = ("thesis", "realistic")
REFERENCE = ("stationary Gaussian response of each channel's own statistical bandwidth B_e (Bendat & Piersol, "
             "Random Data, ch. 8: window mean square ~ chi2 with 2 B_e T dof); Mann-Kendall trend test (Mann 1945)")


def _param_sets() -> tuple[str, ...]:
    from truckride.params.io import BUILTIN_SETS

    return tuple(BUILTIN_SETS)


def _drive(params: str, road: str, tire, tire_fx, controller, duration: float):
    """:func:`_summary` with the defaults resolved (the set's tire, ``tire_fx`` on where it envelopes),
    so a drive asked for twice under two spellings runs once."""
    from truckride.params import load_params
    from truckride.truck.options import tire_fx_on

    tire = tire or load_params(params).tire_envelope
    return _summary(params, road, tire, tire_fx_on(tire_fx, tire), controller, float(duration))


@functools.lru_cache(maxsize=64)
def _summary(params: str, road: str, tire, tire_fx, controller, duration: float):
    """Summary of one drive (small, so it can be cached): its description, the stationarity of
    every acceleration channel, and per vertical channel (a_w, B_w of the weighted signal)."""
    from truckride.comfort import evaluate
    from truckride.comfort.digital import weight
    from truckride.comfort.stationarity import statistical_bandwidth
    from truckride.params import load_params
    from truckride.range_checks import acc_stationarity
    from truckride.truck.drive import drive_simulation

    p = load_params(params)
    sim, _ = drive_simulation(p, road=road, speed_kmh=SPEED_KMH, duration=duration, seed=SEED, tire=tire,
                              tire_fx=tire_fx)
    plugin = None
    if controller is not None:
        from truckride.truck.semi_active import make_truck_plugin

        plugin, _ = make_truck_plugin(p, controller, damper="ideal", log=False)
    ev = sim.run(plugin=plugin).after(RUN_IN)
    stat = acc_stationarity(ev)
    aw = {}
    # every axle's frame channel too (a layout's axles are its own: rear1, trailer2 ...)
    for ch in dict.fromkeys(AW_CHANNELS + tuple(f"frame_{a.name}_acc_z" for a in p.axles)):
        if ch in ev:
            x = np.asarray(ev[ch], float)
            a_w = evaluate(x, ev.fs, axis="z", location="seat", spectrum=False).a_w
            bw = statistical_bandwidth(weight(x, ev.fs, "Wk"), ev.fs) if ev.t[-1] - ev.t[0] >= 30.0 else math.nan
            aw[ch] = (float(a_w), float(bw))
    desc = (f"{params} {sim.tire_model} tire, F_x {'on' if sim.options.tire_fx else 'off'}"
            + (f", {controller}" if controller else "") + f", class {road}, {duration:g} s")
    return desc, stat, aw


def _window_row(ctx, params, road, tire=None, tire_fx=None, controller=None, duration=LONG_S):
    from truckride.range_checks import STATIONARITY_ALPHA

    desc, stat, _ = _drive(params, road, tire, tire_fx, controller, duration)
    bad = {ch: r for ch, r in stat.items() if not r.stationary}
    k = len(stat)
    # the channel closest to its bound (or the first failing one) names the row's number
    worst = max(stat, key=lambda c: (not stat[c].stationary, stat[c].ratio / stat[c].bound
                                     if math.isfinite(stat[c].bound) else 0.0)) if stat else None
    notes = ("; ".join(f"{ch}: {r.reason}" for ch, r in bad.items()) if bad else
             f"closest to its bound: {worst} ({stat[worst].reason})" if worst else "")
    details = {ch: {"ratio": r.ratio, "bound": r.bound, "bandwidth_hz": r.bandwidth_hz, "trend_p": r.trend_p,
                    "stationary": r.stationary} for ch, r in stat.items()}
    if "frame_mid_acc_z" in stat:
        details["frame_mid_acc_z_window_rms"] = [float(v) for v in stat["frame_mid_acc_z"].window_rms]
    n_win = stat[worst].n_windows if worst else 0
    return ctx.result(
        f"{desc}: 10 s window r.m.s. of every acceleration channel stationary", float(len(bad)),
        f"0 of {k} channels non-stationary over {n_win} windows (trend, max/min bound, B_e T >= 5; "
        f"false alarm {100 * STATIONARITY_ALPHA:g} % per drive, Bonferroni over the channels)",
        REFERENCE, bool(stat) and not bad, unit="channels", details=details,
        notes=notes + (" | window test and its bound: truckride.comfort.stationarity; a row fails for a stationary "
                       "truck with probability <= 1 %"))


@check("stationarity", "stationarity: realistic truck, class C, 100 s, with and without F_x", quick=True)
def check_quick(ctx):
    """The default truck (its default longitudinal tire forces) and without them: 100 s, class C."""
    return [_window_row(ctx, "realistic", "C", duration=QUICK_S),
            _window_row(ctx, "realistic", "C", tire_fx=False, duration=QUICK_S)]


def _matrix(ctx, params):
    if params not in FULL_MATRIX_SETS:
        # another layout on the same tires: its own suspension, linkages and units decide what it adds
        rows = [_window_row(ctx, params, "C", tire_fx=fx) for fx in (True, False)]
        rows += [_window_row(ctx, params, "D"), _window_row(ctx, params, "C", controller=CONTROLLER)]
        return rows
    rows = [_window_row(ctx, params, "C", tire=t, tire_fx=fx) for t in TIRES for fx in (True, False)]
    rows += [_window_row(ctx, params, road) for road in ("B", "D")]
    rows += [_window_row(ctx, params, road, controller=CONTROLLER) for road in ("C", "D")]
    return rows


def _matrix_check(params):
    def fn(ctx):
        return _matrix(ctx, params)

    fn.__doc__ = f"300 s drives of the {params} truck: every tire with and without F_x, classes B-D, skyhook."
    return fn


def _aw_check(params):
    def fn(ctx):
        from scipy import stats

        _, _, long = _drive(params, "C", None, None, None, LONG_S)
        _, _, short = _drive(params, "C", None, None, None, SHORT_S)
        chans = [c for c in long if c in short and long[c][0] > 0]
        alpha = 0.01
        z = float(stats.norm.ppf(1 - alpha / (2 * len(chans))))
        t_s, t_l = SHORT_S - RUN_IN, LONG_S - RUN_IN
        per = {}
        for c in chans:
            (a_l, bw), (a_s, _) = long[c], short[c]
            sig = 0.5 * math.sqrt(1.0 / (bw * t_s) + 1.0 / (bw * t_l))
            d = math.log(a_s / a_l)
            per[c] = {"a_w_20s": a_s, "a_w_300s": a_l, "B_w_hz": bw, "d": d, "sigma_d": sig, "z": d / sig}
        worst = max(per, key=lambda c: abs(per[c]["z"]))
        m = abs(per[worst]["z"])
        return ctx.result(
            f"{params} truck class C {SPEED_KMH:g} km/h: a_w of a {SHORT_S:g} s and a {LONG_S:g} s drive agree "
            f"(worst {worst})", m,
            f"|ln(a_w,20/a_w,300)| <= {z:.3g} sigma_d (1 % false alarm, Bonferroni over {len(chans)} channels)",
            "seed-to-seed spread of a_w from the B_w T statistic: sigma(ln a_w) = 1/(2 sqrt(B_w T)) (Bendat & "
            "Piersol ch. 8), B_w of the Wk-weighted 300 s signal", m <= z, unit="sigma", details=per,
            notes=f"{worst}: a_w {per[worst]['a_w_20s']:.3g} (20 s) vs {per[worst]['a_w_300s']:.3g} m/s^2 (300 s), "
                  f"sigma_d {per[worst]['sigma_d']:.3g}; the two roads share their start (same seed), which only "
                  "makes the rule conservative")

    fn.__doc__ = f"a_w of a 20 s and a 300 s drive of the {params} truck agree within the seed-to-seed spread."
    return fn


for _p in _param_sets():
    check("stationarity", f"stationarity: {_p} truck, 300 s drives (tires, F_x, classes B-D, skyhook)")(_matrix_check(_p))
    check("stationarity", f"stationarity: {_p} truck, a_w of 20 s vs 300 s")(_aw_check(_p))
