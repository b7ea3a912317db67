"""``truckride drive``: drive the MuJoCo 3-D truck over an ISO 8608 road and judge the ride.

Examples::

    truckride drive --road C --speed 60 --duration 20 --seed 1
    truckride drive --road C --speed 80 --duration 10 --out out/drive --video out/drive.mp4 --json
    truckride drive --controller skyhook --damper ideal --compare-passive
    truckride drive --controller hy-sh-gh --controller-param sky=0.7 --damper onoff

Prints the ISO 2631-1 report of the seat in x, y, z (Wd, Wd, Wk) with the vibration total value,
the ISO 2631-5 dose of the seat by both editions (2004: S_ed and R; 2018: z only, D_zd, R and the
injury probability with the driver's body mass and sex, or why it could not be evaluated), and the
a_w of each body segment in z (Wk), x and y (the weighting of the segment's ISO 2631-1 location:
:func:`truckride.truck.metrics.segment_weightings`) with the head's VDV, after a run-in (``--json``:
``segments_z_a_w``, ``segments_x_a_w``, ``segments_y_a_w``, ``segments_weighting``, ``head_vdv``,
``iso2631_5`` = {"2004", "2018", "2018_reason", "2018_note"} beside the 2004 ``seat_iso2631_5``;
a streamed drive reports z only), then the vehicle (``vehicle`` = {name, mass_kg with the driver,
units}) and a table per axle (``axles``: unit, station, static spring load, the axle's dynamic load
coefficient, travel from static min/max/rms and bump/rebound stop contacts:
:func:`truckride.truck.metrics.axle_table`; a streamed drive: stations and static loads only); with
``--out`` writes the signals
(NPZ and CSV), time histories, PSDs and one-third-octave spectra over the ISO 2631 (1978)
reduced-comfort curves; with ``--video`` an offscreen video (OSMesa, EGL fallback; the
back-end used is reported).

``--controller NAME`` puts a semi-active damper and controller at each corner
(:mod:`truckride.truck.semi_active`: truck-scale gains and damper envelope derived from the
corner's quarter car; ``--controller-param KEY=VALUE`` overrides a gain, in SI, on every axle;
``--damper ideal|onoff|spencer|boucwen``; ``--envelope LO,HI`` the span as multiples of the
passive coefficient). The report gains a controller section: the parameters used per axle,
the share of clipped control steps, mean and peak delivered damper force per corner, and with
``--compare-passive`` the seat and frame a_w of the built-in passive truck on the same road and
their ratios.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from truckride.cli._common import (
    add_output_flags,
    add_params_flags,
    bounded_float,
    bounded_int,
    check_size,
    emit,
    kmh,
    output_file,
    output_folder,
    positive_float,
    progress_enabled,
    seed,
)
from truckride.truck.drive import BYTES_PER_STEP, MAX_DURATION, MAX_SEGMENTS, MIN_EVALUATED

__all__ = ["register", "run"]

#: drives longer than this [s] stream their metrics (truckride.truck.longdrive): memory flat in the length
STREAM_ABOVE = 600.0
#: [m] one period of the periodic road a streamed drive wraps around (Δn = 1/2 km, ~5600 ISO harmonics)
ROAD_PERIOD = 2000.0
#: default daily exposure of a drive without obstacles [h] (ISO 2631-5 S_ed): the record repeated all day
EXPOSURE_HOURS = 8.0
#: default number of times a day a drive's obstacles are met (ISO 2631-5 S_ed with --event): a day of
#: town deliveries over speed humps (an assumption of this package, stated in the report)
EVENTS_PER_DAY = 100.0
#: default run-in [s] (a drive shorter than 4 RUN_IN skips a quarter of its length instead)
RUN_IN = 2.0
SEGMENTS = ("driver_pelvis_acc_z", "driver_torso_acc_z", "driver_head_acc_z", "cab_floor_acc_z",
            "frame_front_acc_z", "frame_mid_acc_z", "frame_rear_acc_z")


def stream_segments(params) -> tuple[str, ...]:
    """The vertical channels a streamed drive judges beside the seat: :data:`SEGMENTS` for the two-axle
    truck; another layout's frame channels over each of its axles (``frame_<axle>_acc_z``)."""
    frames = ("frame_mid_acc_z",) + tuple(f"frame_{a.name}_acc_z" for a in params.axles)
    if set(frames) == {"frame_front_acc_z", "frame_mid_acc_z", "frame_rear_acc_z"}:
        return SEGMENTS
    return SEGMENTS[:4] + frames


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "drive",
        help="drive the MuJoCo 3-D truck over an ISO 8608 road and print the ISO 2631 ride report",
        description="Simulate the flexible-frame MuJoCo truck (leaf springs, road-follower tires on the "
        "heightfield, cab, seat, 7-DOF driver) at constant speed over a random ISO 8608 road from static "
        "equilibrium, and evaluate the seat (x, y, z) and the body segments by ISO 2631-1.",
    )
    p.add_argument("--road", default="C", help="ISO 8608 class A-H (or H1-H8); default C")
    p.add_argument("--speed", type=kmh, default=60 / 3.6, help="speed [km/h] (default 60)")
    p.add_argument("--duration", type=bounded_float("duration", 0.0, MAX_DURATION, lo_open=True, unit="s"), default=20.0,
                   help=f"simulated time [s] (default 20, at most {MAX_DURATION:g})")
    p.add_argument("--run-in", type=bounded_float("run-in", 0.0, MAX_DURATION, unit="s"), default=None,
                   help=f"seconds skipped before evaluating (default {RUN_IN:g}, or a quarter of a shorter drive)")
    p.add_argument("--seed", type=seed, default=1, help="road seed (default 1; same seed, same result)")
    p.add_argument("--event", action="append", default=[], metavar="KIND[:key=value,...]",
                   help="an obstacle on the road (repeatable), at= metres along the road from its start, e.g. "
                   "hump:height=0.1,length=3.7,at=60; kinds: hump, flat-hump, cushion, pothole, cleat, joint, "
                   "crossing, bump, step, ramp")
    p.add_argument("--tire", default=None, choices=["point", "patch", "cam", "radial"],
                   help="road the tires follow: point (under the hub; the thesis set's), patch (mean over "
                   "--tire-patch), cam (Schmeitz's tandem elliptical cam: envelops cleats, climbs steps; the "
                   "realistic set's), radial (the radial-spring tire's effective road); default: the parameter set's")
    p.add_argument("--tire-patch", type=bounded_float("tire patch length", 0.0, 1.0, lo_open=True, unit="m"),
                   default=0.25, help="contact patch length of --tire patch [m] (default 0.25)")
    p.add_argument("--tire-fx", action=argparse.BooleanOptionalAction, default=None,
                   help="longitudinal tire forces F_x = -F_z0 x slope of the road the tires follow (excites "
                        "the axles' wind-up); default: on with an enveloping tire (cam, radial)")
    p.add_argument("--exposure-hours", type=bounded_float("daily exposure", 0.0, 24.0, lo_open=True, unit="h"),
                   default=None, help=f"daily exposure for the ISO 2631-5 dose S_ed: the evaluated record repeated "
                   f"for this many hours a day (default {EXPOSURE_HOURS:g} h without --event)")
    p.add_argument("--events-per-day", type=bounded_float("events per day", 0.0, 1e5, lo_open=True), default=None,
                   metavar="N", help=f"with --event: how many times a day the driver meets the record's obstacles; "
                   f"the ISO 2631-5 dose counts the evaluated record N times a day (default {EVENTS_PER_DAY:g})")
    add_params_flags(p)  # --params NAME|FILE and --set PATH=VALUE
    p.add_argument("--segments", type=bounded_int("the number of frame segments", 1, MAX_SEGMENTS), default=None,
                   help=f"frame segments (default 10, at most {MAX_SEGMENTS}; 1: a rigid frame, the thesis's "
                   "comparison case)")
    p.add_argument("--timestep", type=positive_float, default=None, metavar="S",
                   help="physics step [s] (default: chosen from the linearised truck, the largest divisor of the "
                   "1 ms control period that keeps it stable with a 1.25x margin and its modes to 80 Hz accurate)")
    p.add_argument("--out", metavar="DIR", help="write signals (NPZ, CSV) and plots into this folder")
    p.add_argument("--video", metavar="FILE.mp4", help="render an offscreen video of the run")
    p.add_argument("--fps", type=_fps, default=25.0, help="video frame rate [Hz] (default 25; divides 1000)")
    p.add_argument("--exaggerate", type=positive_float, default=1.0, help="frame bending exaggeration in the video")
    p.add_argument("--video-overlay", action=argparse.BooleanOptionalAction, default=True,
                   help="draw time, speed and the seat's running a_w and a legend into the video (default on)")
    p.add_argument("--controller", metavar="NAME", help="semi-active controller at each corner (e.g. skyhook; "
                   "passive = the built-in damper through the ECU; policy:FILE = a linear policy written by "
                   "truckride learn)")
    p.add_argument("--damper", default="ideal", help="damper model with --controller: ideal, onoff, spencer, boucwen")
    p.add_argument("--controller-param", action="append", default=[], metavar="KEY=VALUE",
                   help="override a controller parameter (SI, every axle); repeatable")
    p.add_argument("--envelope", default=None, metavar="LO,HI",
                   help="damper span c_min,c_max as multiples of the passive coefficient (default 0.2,2.2)")
    p.add_argument("--stream", action="store_true",
                   help=f"stream the metrics on a periodic road (memory flat in the drive's length; automatic "
                   f"above {STREAM_ABOVE:g} s; no video or plots, --out writes 10 Hz block means)")
    p.add_argument("--compare-passive", action="store_true",
                   help="also run the passive truck on the same road and print the a_w ratios")
    add_output_flags(p)
    output_folder(p, "out")
    output_file(p, "video", (".mp4",))
    p.set_defaults(func=run)


def _fps(text: str) -> float:
    """argparse type: a video frame rate [Hz] that divides the 1 kHz control rate."""
    v = positive_float(text)
    if abs(1000.0 / v - round(1000.0 / v)) > 1e-9 * (1000.0 / v) or v > 1000:
        raise argparse.ArgumentTypeError(f"{text} is not allowed; the video frame rate must divide 1000 Hz "
                                         "(e.g. 10, 20, 25, 40, 50)")
    return v


def _check_outputs(args):
    """The output paths (cli._common.check_outputs; main runs it first, a direct caller gets it here) and
    what only the drive knows: its evaluated span and its memory."""
    from truckride.cli._common import check_outputs
    from truckride.errors import InputError

    if getattr(args, "_outputs", None) is None:
        check_outputs(argparse.Namespace(**vars(args), _outputs=[
            ("plot", "file", (".png", ".pdf", ".svg")), ("out", "dir", ()), ("video", "file", (".mp4",))]))

    if args.run_in is None:  # a 2 s drive is judged after 0.5 s, not refused
        args.run_in = min(RUN_IN, 0.25 * args.duration)
    if not 0 <= args.run_in <= args.duration - MIN_EVALUATED + 1e-9:
        raise InputError(f"run-in must be in [0, duration - {MIN_EVALUATED:g} s] = "
                         f"[0, {max(args.duration - MIN_EVALUATED, 0):g}] s, got {args.run_in:g} (the evaluated "
                         f"span is at least {MIN_EVALUATED:g} s)")
    if not _streamed(args):
        check_size(f"--duration {args.duration:g} s (recorded at 1 kHz)", args.duration * 1000 * BYTES_PER_STEP)


def _envelope(text):
    from truckride.errors import InputError
    from truckride.truck.semi_active import ENVELOPE

    if text is None:
        return ENVELOPE
    parts = str(text).split(",")
    try:
        lo, hi = (float(v) for v in parts)
    except ValueError:
        raise InputError(f"--envelope must be LO,HI (two numbers), got {text!r}") from None
    return lo, hi


def _make_plugin(args, params):
    """(plugin, used) for ``--controller`` or (None, None); checks the controller options."""
    from truckride.errors import InputError

    if args.controller is None:
        for flag, bad in (("--controller-param", bool(args.controller_param)), ("--envelope", args.envelope is not None),
                          ("--compare-passive", args.compare_passive), ("--damper", args.damper != "ideal")):
            if bad:
                raise InputError(f"{flag} needs --controller NAME")
        return None, None
    from truckride.truck.semi_active import make_truck_plugin, parse_controller_params

    return make_truck_plugin(params, args.controller, damper=args.damper,
                             overrides=parse_controller_params(args.controller_param), envelope=_envelope(args.envelope),
                             log=not _streamed(args))


def _daily_exposure(args, events) -> dict:
    """``shock_dose``'s daily keyword: ``exposure_time`` [s] (the record repeated for --exposure-hours)
    or, with obstacles, ``repeats`` (--events-per-day, default :data:`EVENTS_PER_DAY`)."""
    from truckride.errors import InputError

    if args.events_per_day is not None and not events:
        raise InputError(f"--events-per-day {args.events_per_day:g} needs --event (it counts the obstacles a day); "
                         "without obstacles give --exposure-hours")
    if args.events_per_day is not None and args.exposure_hours is not None:
        raise InputError("give either --events-per-day (obstacles a day) or --exposure-hours (hours of this ride "
                         "a day), not both")
    if events and args.exposure_hours is None:
        return {"repeats": args.events_per_day if args.events_per_day is not None else EVENTS_PER_DAY}
    return {"exposure_time": (args.exposure_hours if args.exposure_hours is not None else EXPOSURE_HOURS) * 3600.0}


def _streamed(args) -> bool:
    return bool(getattr(args, "stream", False)) or args.duration > STREAM_ABOVE


def run(args) -> dict:
    _check_outputs(args)
    from truckride.terrain import parse_event

    events = [parse_event(e) for e in args.event]  # bad specs fail before any work
    if not _streamed(args):
        _daily_exposure(args, events)  # a contradictory dose option fails before the work too
    if _streamed(args):
        from truckride.errors import InputError

        for flag, bad in (("--video", args.video is not None), ("--compare-passive", args.compare_passive),
                          ("--plot", getattr(args, "plot", None) is not None), ("--event", bool(events)),
                          ("--events-per-day", getattr(args, "events_per_day", None) is not None),
                          ("--tire patch/radial", args.tire in ("patch", "radial"))):
            if bad:
                raise InputError(f"{flag} needs a drive of at most {STREAM_ABOVE:g} s without --stream "
                                 f"(got {args.duration:g} s): long drives stream their metrics")
        return _run_streamed(args)
    gl_backend = None
    if args.video:
        from truckride.render import select_gl_backend

        gl_backend = select_gl_backend()  # before mujoco is first imported
    from truckride.cli._common import quiet_mujoco_log

    quiet_mujoco_log()  # no MUJOCO_LOG.TXT in the user's folder
    from truckride.cli._common import vehicle_params
    from truckride.comfort.iso2631 import comfort_categories
    from truckride.errors import InputError
    from truckride.terrain import normalize_class
    from truckride.truck.drive import front_axle_stations, run_drive
    from truckride.truck.metrics import (
        axle_table,
        axle_table_lines,
        bogie_table,
        coupling_table,
        evaluate_drive,
        iso2631_5_editions,
        linkage_lines,
        segment_weightings,
        vehicle_summary,
    )

    params = vehicle_params(args)
    plugin, used = _make_plugin(args, params)
    road_class = normalize_class(args.road)
    if events:  # an obstacle behind the start or past the end would silently never be hit
        from truckride.terrain import check_reachable

        check_reachable(events, *front_axle_stations(params, args.speed, args.duration))
    # the library call a script uses (README): the same road, the same simulation
    drive_kw = {"road": road_class, "speed_kmh": args.speed * 3.6, "duration": args.duration, "seed": args.seed,
                "segments": args.segments, "timestep": args.timestep, "events": events, "tire": args.tire,
                "tire_patch": args.tire_patch, "tire_fx": args.tire_fx}
    trace = args.fps if args.video else None
    meta = {"road": f"ISO 8608 class {road_class}, seed {args.seed}"}
    if events:
        meta["events"] = [e.spec for e in events]
    if plugin is not None:
        meta["controller"] = f"{args.controller} ({args.damper} damper)"
    new_folder = None
    if args.out:
        from truckride._io import begin_output_folder

        new_folder = None if Path(args.out).exists() else Path(args.out)
        begin_output_folder(args.out)  # stale temporaries and the old manifest go before the run
    if args.video:
        from truckride._io import clean_stale_temporaries

        clean_stale_temporaries(Path(args.video).parent if str(Path(args.video).parent) else Path("."))
    try:
        sim, road, sig, fallback = run_drive(params, run_kwargs={"meta": meta, "trace_rate": trace, "plugin": plugin},
                                             **drive_kw)
    except InputError:
        # a value only the build can judge (a friction band above the static load ...): the folder
        # this run created goes again, so a refused run leaves nothing behind
        if new_folder is not None and new_folder.is_dir() and not any(new_folder.iterdir()):
            new_folder.rmdir()
        raise
    judged = evaluate_drive(sig, args.run_in, sim.params)  # the campaigns' judgement too
    ev, seat, av, segs = judged.ev, judged.seat, judged.a_v, judged.segments
    result = {
        "road": road_class, "seed": args.seed, "speed_kmh": round(args.speed * 3.6, 3), "duration_s": args.duration,
        "run_in_s": args.run_in, "params": sim.params.name, "params_set": dict(getattr(args, "set", None) or []),
        "seat": {ax: {"weighting": r.weighting, "a_w": r.a_w, "k": r.k_comfort, "vdv": r.vdv, "mtvv": r.mtvv,
                      "crest_factor": r.crest_factor} for ax, r in zip("xyz", seat.values(), strict=True)},
        "seat_total_value": av,
        "seat_comfort": list(comfort_categories(av)),
        "seat_comfort_basis": "vibration total value a_v (ISO 2631-1 Annex C), as in the text",
        "segments_z_a_w": {ch.replace("_acc_z", ""): r.a_w for ch, r in segs.items()},
        "segments_x_a_w": judged.segment_a_w("x"),
        "segments_y_a_w": judged.segment_a_w("y"),
        "segments_weighting": {ch.replace("_acc_z", ""): segment_weightings(ch.replace("_acc_z", ""))
                               for ch in segs},
        "head_vdv": judged.head_vdv(),
        "tire_force_std_over_mean": judged.tire_dlc(sim.corners),
        "tire_model": sim.tire_model,
        "tire_fx": bool(sim.options.tire_fx),
        "timestep": {**sim.timestep_choice.to_dict(), "fallback": fallback},
        "engine": sig.meta["engine"],
        "vehicle": vehicle_summary(sim.params, _driver_mass(sim)),
        "axles": axle_table(judged, sim.params, sim.truck_spec.static_loads, sim.corners),
        "bogies": bogie_table(judged, sim.params, sim.truck_spec.static_loads),
        "couplings": coupling_table(judged, sim.params, sim.truck_spec.coupling_loads),
    }
    from truckride.range_checks import truck_range_warnings

    daily = _daily_exposure(args, events)
    dose = judged.shock_dose(**daily)
    if "repeats" in daily:
        assumption = (f"the {dose.measured_time:.3g} s record with its {len(events)} obstacle"
                      f"{'s' if len(events) > 1 else ''} met {dose.repeats:g} times a day (--events-per-day"
                      f"{'' if args.events_per_day is not None else ', default'}; the rest of the day not counted)")
    else:
        assumption = (f"the {dose.measured_time:.3g} s record repeated {dose.repeats:.4g} times a day = "
                      f"{dose.exposure_time / 3600:g} h of this ride (--exposure-hours"
                      f"{'' if args.exposure_hours is not None else ', default'}; a stationary road)")
    result["seat_iso2631_5"] = dose.as_dict() | {"daily assumption": assumption}
    # both editions, labelled; seat_iso2631_5 stays the 2004 result (campaign stores and tests read it)
    result["iso2631_5"] = iso2631_5_editions(judged, sim.params, dose, report_2004=result["seat_iso2631_5"], **daily)
    from truckride.params.vehicle import vehicle_warnings

    result["warnings"] = vehicle_warnings(params) + truck_range_warnings(ev, sim.params)
    energy = sig.meta.get("energy")
    if energy is not None:  # the run's energy balance (truckride.truck.energy), the whole run from rest
        result["energy"] = {k: energy[k] for k in ("road_input_J", "dissipated_J", "stored_change_J", "balance_error",
                                                   "residual_J", "load_scaling_J", "dissipated_by_J",
                                                   "negative_dissipation", "tolerance", "closes")}
        if not energy["closes"]:
            result["warnings"].append(f"energy balance does not close: residual {energy['residual_J']:.4g} J = "
                                      f"{100 * energy['balance_error']:.2f} % of the road input "
                                      f"(tolerance {100 * energy['tolerance']:g} %)")
        for k in energy["negative_dissipation"]:
            result["warnings"].append(f"energy source: '{k}' dissipates {energy['dissipated_by_J'][k]:.4g} J (< 0)")
    for key in ("tire_fx_fallback", "lateral_fallback"):  # the first warnings, in the order they happened
        if key in sig.meta:
            result["warnings"].insert(0, sig.meta[key])
    if events:
        front = float(sig[f"hub_{sim.corners[0]}_x"][0])
        result["events"] = {"specs": [e.spec for e in events], "front_axle_start_m": front}
    lines = [f"MuJoCo truck ({params.name}) on ISO 8608 class {road_class} road (seed {args.seed}) at "
             f"{args.speed * 3.6:.0f} km/h, {args.duration:g} s, evaluated after {args.run_in:g} s",
             "seat (ISO 2631-1):"]
    for ax, r in zip("xyz", seat.values(), strict=True):
        lines.append(f"  {ax}: a_w = {r.a_w:.3f} m/s^2 ({r.weighting}, k = {r.k_comfort:g}), VDV = {r.vdv:.2f} m/s^1.75,"
                     f" crest {r.crest_factor:.1f}")
    lines.append(f"  vibration total value a_v = {av:.3f} m/s^2: {', '.join(comfort_categories(av))}")
    tc = sim.timestep_choice
    lines.insert(1, f"time step {tc.timestep * 1e3:.4g} ms ({tc.source}: {tc.reason}); engine {sig.meta['engine']}")
    lines.append(f"  MTVV z = {seat['seat_acc_z'].mtvv:.3f} m/s^2")
    lines.append(f"  ISO 2631-5 ({dose.edition}): S_ed = {dose.s_ed:.3f} MPa, {dose.s_ed_risk} risk "
                 f"(< 0.5 low, > 0.8 MPa high); R = {dose.r:.2f}, {dose.r_risk} risk (< 0.8 low, > 1.2 high; "
                 f"{dose.years} years of {dose.days_per_year:g} such days from age {dose.start_age:g})")
    lines.append(f"    daily dose assumes {assumption}")
    d18 = result["iso2631_5"]["2018"]
    if d18 is not None:
        lines.append(f"  ISO 2631-5 ({d18['edition']}, z only): D_zd = {d18['daily_dose_z']:.3g} m/s^2, S_d = "
                     f"{d18['compressive_stress_S_d']:.3f} MPa, R = {d18['R']:.2f}, injury probability "
                     f"{100 * d18['injury_probability']:.3g} % ({d18['risk']} risk; {d18['inputs']['body_mass']:.4g} kg "
                     f"{d18['inputs']['sex']}, same days and years)")
        lines.append(f"    {d18['note']}")
    else:
        lines.append(f"  ISO 2631-5:2018: not evaluated: {result['iso2631_5']['2018_reason']}")
    if events:
        lines.append(f"obstacles: {'; '.join(e.spec for e in events)} (front axle starts at "
                     f"{result['events']['front_axle_start_m']:.1f} m along the road)")
    lines += _segment_table(result)
    v = result["vehicle"]
    lines.append(f"vehicle {v['name']}: {v['mass_kg'] / 1e3:.3f} t with the driver, units {', '.join(v['units'])}")
    lines += axle_table_lines(result["axles"])
    lines += linkage_lines(result["bogies"], result["couplings"])
    if energy is not None:
        lines.append(f"energy: road input {energy['road_input_J']:.4g} J = dissipated {energy['dissipated_J']:.4g} J "
                     f"+ stored change {energy['stored_change_J']:.4g} J (balance error "
                     f"{100 * energy['balance_error']:+.3f} %)")
    lines += [f"warning: {w}" for w in result["warnings"]]
    if plugin is not None:
        cres, clines = _controller_section(args, params, sim, plugin, used, judged)
        result["controller"] = cres
        lines += clines
    files = []
    if args.out:
        out = Path(args.out)
        files = _write_outputs(sig, ev, seat, out)
        result["files"] = [str(f) for f in files]
        lines.append(f"wrote {len(files)} files to {out}")
    if args.plot:
        _plot_summary(sig, ev, seat, args.plot)
        result["plot"] = args.plot
        lines.append(f"wrote {args.plot}")
    if args.video:
        from truckride.truck.video import render_video

        n = render_video(sim, args.video, fps=args.fps, exaggerate=args.exaggerate, progress=progress_enabled(args),
                         signals=sig, run_in=args.run_in, overlay=args.video_overlay)
        result["video"] = {"file": args.video, "frames": n, "gl_backend": gl_backend}
        lines.append(f"wrote video {args.video} ({n} frames, GL back-end {gl_backend})")
        files.append(Path(args.video))
    if args.out:
        from truckride._io import write_manifest

        write_manifest(args.out, files + ([Path(args.plot)] if args.plot else []))
        lines.append(f"manifest {Path(args.out) / 'manifest.json'}")
    emit(args, result, "\n".join(lines))
    return result


def _driver_mass(sim) -> float | None:
    """The seated driver's mass of a built drive [kg] (its ``total_mass``; None: take the set's)."""
    m = getattr(getattr(sim.truck_spec, "driver", None), "total_mass", None)
    return None if m is None else float(m)


def _segment_table(result) -> list:
    """The text report's segment table: a_w in z, x, y with each axis's ISO 2631-1 weighting
    (truckride.truck.metrics.segment_weightings) and the head's VDV: the --json numbers."""
    def cell(v):
        return f"{v:8.3f}" if v is not None else f"{'-':>8s}"

    lines = ["a_w per body segment [m/s^2] (ISO 2631-1 weighting of each axis in brackets):",
             f"  {'segment':14s} {'z':>13s} {'x':>13s} {'y':>13s}"]
    for seg, az in result["segments_z_a_w"].items():
        w = result["segments_weighting"][seg]
        row = [cell(v) + f" ({w[ax]})" for ax, v in (("z", az), ("x", result["segments_x_a_w"].get(seg)),
                                                      ("y", result["segments_y_a_w"].get(seg)))]
        lines.append(f"  {seg:14s} {' '.join(row)}")
    vdv = result["head_vdv"]
    if vdv:
        lines.append("  head VDV: " + ", ".join(f"{ax} {v:.3f}" for ax, v in vdv.items()) + " m/s^1.75")
    return lines


def _run_streamed(args) -> dict:
    """A drive of hours: periodic road, metrics streamed chunk by chunk (truckride.truck.longdrive)."""
    import sys

    from truckride.cli._common import quiet_mujoco_log, vehicle_params
    from truckride.comfort import total_value
    from truckride.comfort.iso2631 import comfort_categories
    from truckride.params.vehicle import vehicle_warnings
    from truckride.terrain import close_period, generate_road, normalize_class, to_heightfield
    from truckride.truck.longdrive import drive_streamed
    from truckride.truck.metrics import vehicle_summary
    from truckride.truck.options import BuildOptions
    from truckride.truck.simulate import TruckSimulation

    quiet_mujoco_log()  # no MUJOCO_LOG.TXT in the user's folder
    params = vehicle_params(args)
    plugin, used = _make_plugin(args, params)
    road_class = normalize_class(args.road)
    opts = BuildOptions(**({} if args.segments is None else {"n_segments": args.segments}),
                        **({} if args.timestep is None else {"timestep": args.timestep}), tire_fx=args.tire_fx)
    road = close_period(generate_road(road_class, length=ROAD_PERIOD, dx=0.05, seed=args.seed))
    sim = TruckSimulation(params, to_heightfield(road, cell_y=0.25), speed=args.speed, duration=args.duration,
                          options=opts, periodic=True, tire_model=args.tire)
    record = None
    if args.out:
        from truckride._io import begin_output_folder

        out = begin_output_folder(args.out)
        record = out / "signals_10Hz.npy"
    progress = sys.stderr.isatty() and not getattr(args, "json", False)
    res = drive_streamed(sim, plugin, run_in=args.run_in, segments=stream_segments(sim.params), record=record,
                         progress=progress)
    av = total_value(list(res.seat))
    tc = sim.timestep_choice
    result = {
        "road": road_class, "seed": args.seed, "speed_kmh": round(args.speed * 3.6, 3), "duration_s": args.duration,
        "run_in_s": args.run_in, "params": sim.params.name, "params_set": dict(getattr(args, "set", None) or []),
        "seat": {ax: {"weighting": r.weighting, "a_w": r.a_w, "k": r.k_comfort, "vdv": r.vdv, "mtvv": r.mtvv,
                      "crest_factor": r.crest_factor} for ax, r in zip("xyz", res.seat, strict=True)},
        "seat_total_value": av,
        "seat_comfort": list(comfort_categories(av)),
        "segments_z_a_w": {ch.replace("_acc_z", ""): r.a_w for ch, r in res.segments.items()},
        "tire_force_std_over_mean": res.tire_dlc,
        "tire_model": sim.tire_model, "tire_fx": bool(sim.options.tire_fx),
        "tire_liftoff_fraction": res.tire_liftoff,
        "travel_peak_m": res.travel_peak,
        "timestep": tc.to_dict(), "engine": res.engine, "warnings": vehicle_warnings(params) + list(res.warnings),
        "vehicle": vehicle_summary(sim.params, _driver_mass(sim)),
        # streamed: no record to judge per axle; the stations and static loads only
        "axles": [{"name": a.name, "unit": a.unit, "x": float(a.x), "air": bool(a.is_air),
                   "static_load_N": float(sim.truck_spec.static_loads[a.name])} for a in sim.params.axles],
        "streamed": {"road_period_m": float(road.x[-1] - road.x[0]), "weighting": "IIR (streaming)",
                     "records": res.files},
    }
    if used is not None:
        result["controller"] = {"name": args.controller, "damper": args.damper, "parameters": used}
    lines = [f"MuJoCo truck ({params.name}) on ISO 8608 class {road_class} road (seed {args.seed}, periodic, "
             f"{ROAD_PERIOD / 1000:g} km period) at {args.speed * 3.6:.0f} km/h, {args.duration:g} s streamed, "
             f"evaluated after {args.run_in:g} s",
             f"time step {tc.timestep * 1e3:.4g} ms ({tc.source}: {tc.reason}); engine {res.engine}",
             "seat (ISO 2631-1, streaming IIR weighting):"]
    for ax, r in zip("xyz", res.seat, strict=True):
        lines.append(f"  {ax}: a_w = {r.a_w:.3f} m/s^2 ({r.weighting}, k = {r.k_comfort:g}), VDV = {r.vdv:.2f} m/s^1.75,"
                     f" MTVV = {r.mtvv:.3f} m/s^2, crest {r.crest_factor:.1f}")
    lines.append(f"  vibration total value a_v = {av:.3f} m/s^2: {', '.join(comfort_categories(av))}")
    lines.append("vertical a_w (Wk) per body segment:")
    for ch, r in res.segments.items():
        lines.append(f"  {ch.replace('_acc_z', ''):14s} {r.a_w:.3f} m/s^2")
    lines += [f"warning: {w}" for w in result["warnings"]]
    if res.files:
        lines.append(f"wrote {', '.join(res.files)} (10 Hz block means of every channel)")
    if args.out:
        from truckride._io import write_manifest

        write_manifest(args.out, [record] if record.exists() else [])
    emit(args, result, "\n".join(lines))
    return result


def _controller_section(args, params, sim, plugin, used, judged):
    """The report's controller section (dict, text lines); for --compare-passive the passive truck on
    the controlled run's road, step and tire model (``sim``), judged as the controlled run ``judged``."""
    from truckride.truck.metrics import evaluate_drive
    from truckride.truck.simulate import TruckSimulation

    summ = plugin.summary()
    res = {"name": args.controller, "damper": args.damper, "parameters": used, "corners": summ}
    lines = [f"controller {args.controller} with {args.damper} dampers (per axle):"]
    for a, u in used.items():
        pars = ", ".join(f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}"
                         for k, v in u["controller"].items() if k != "name")
        lines.append(f"  {a}: {pars or 'no parameters'}; damper c = {u['c_min']:.4g} ... {u['c_max']:.4g} N s/m"
                     f" (passive {u['passive_c']:.4g})"
                     + (f", {u['units_in_parallel']:.3g} MR units in parallel" if "units_in_parallel" in u else ""))
    lines.append("  corner       clipped   mean |F| [N]   peak |F| [N]")
    for c, v in summ.items():
        lines.append(f"  {c:12s} {100 * v['clipped_share']:6.1f} %   {v['mean_abs_force_N']:11.0f}   "
                     f"{v['peak_abs_force_N']:11.0f}")
    if args.compare_passive:
        ref = evaluate_drive(TruckSimulation(params, sim.heightfield, speed=sim.speed, duration=sim.duration,
                                             options=sim.options, tire_model=sim.tire_model,
                                             tire_patch=sim.tire_patch).run(), args.run_in, sim.params, spectrum=False)
        cmp = {"seat_z_a_w": {"passive": ref.axis("z").a_w, "controlled": judged.axis("z").a_w},
               "seat_total_value": {"passive": ref.a_v, "controlled": judged.a_v}}
        for ch, r in judged.segments.items():
            if ch.startswith("frame_"):
                cmp[ch.replace("_acc_z", "_z_a_w")] = {"passive": ref.segments[ch].a_w, "controlled": r.a_w}
        for v in cmp.values():
            v["ratio"] = v["controlled"] / v["passive"]
        res["vs_passive"] = cmp
        lines.append("  vs passive (same road), a_w controlled / passive:")
        for k, v in cmp.items():
            lines.append(f"    {k:18s} {v['controlled']:.3f} / {v['passive']:.3f} m/s^2 = {v['ratio']:.3f}")
    return res, lines


#: [s] the span of the leaf-spring loop figure (the last seconds of the drive)
LEAF_LOOP_S = 2.0


def _third_octave_figure(seat, title):
    """The seat's x, y, z one-third-octave spectra, one panel each; titles and labels kept apart."""
    import matplotlib.pyplot as plt

    from truckride.comfort.octave import plot_third_octave

    fig, axs = plt.subplots(1, 3, figsize=(14, 4.6), layout="constrained")
    for ax, (ch, r) in zip(axs, seat.items(), strict=True):
        if r.band_centres_hz:
            plot_third_octave(ax, r.band_centres_hz, r.band_rms, axis=r.axis, label=ch)
        ax.set_title(f"seat {r.axis} ({r.weighting}), a_w = {r.a_w:.3f} m/s²", fontsize=9)
    fig.suptitle(f"seat one-third-octave spectra over the ISO 2631 (1978) reduced-comfort boundaries: {title}",
                 fontsize=9)
    return fig


def _plot_summary(sig, ev, seat, path) -> None:
    """``--plot FILE``: the seat's vertical acceleration and its x, y, z one-third-octave spectra."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from truckride._io import save_figure
    from truckride.comfort.octave import plot_third_octave

    title = f"{sig.meta.get('model', '')}, {sig.meta.get('road', '')}, {sig.meta.get('speed_kmh', '')} km/h"
    fig = plt.figure(figsize=(13, 7.5), layout="constrained")
    grid = fig.add_gridspec(2, 3)
    ax = fig.add_subplot(grid[0, :])
    ax.plot(sig.t, sig["seat_acc_z"], lw=0.6)
    ax.axvspan(sig.t[0], ev.t[0], color="0.85", label="run-in (not evaluated)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("seat vertical acceleration [m/s²]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    for j, (ch, r) in enumerate(seat.items()):
        a = fig.add_subplot(grid[1, j])
        if r.band_centres_hz:
            plot_third_octave(a, r.band_centres_hz, r.band_rms, axis=r.axis, label=ch)
        a.set_title(f"seat {r.axis} ({r.weighting}), a_w = {r.a_w:.3f} m/s²", fontsize=9)
    fig.suptitle(title, fontsize=9)
    save_figure(fig, path)
    plt.close(fig)


def _write_outputs(sig, ev, seat, out: Path) -> list:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from scipy.signal import welch

    from truckride._io import atomic_write, save_figure

    files = []
    with atomic_write(out / "signals.npz", "wb") as fh:  # the temporary is .signals.npz.<pid>.<random>.tmp
        np.savez(fh, t=sig.t, **sig.channels)
    files.append(out / "signals.npz")
    sig.to_csv(out / "signals.csv")
    files.append(out / "signals.csv")
    title = f"{sig.meta.get('model', '')}, {sig.meta.get('road', '')}, {sig.meta.get('speed_kmh', '')} km/h"
    chans = ["seat_acc_z", "driver_head_acc_z", "cab_floor_acc_z", "frame_mid_acc_z"]
    fig, axs = plt.subplots(len(chans), 1, figsize=(9, 7), sharex=True)
    for ax, ch in zip(axs, chans, strict=True):
        ax.plot(sig.t, sig[ch], lw=0.6)
        ax.set_ylabel(f"{ch}\n[m/s²]", fontsize=7)
        ax.grid(True, alpha=0.3)
    axs[0].set_title(title, fontsize=9)
    axs[-1].set_xlabel("time [s]")
    save_figure(fig, out / "time_histories.png")
    plt.close(fig)
    files.append(out / "time_histories.png")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    top = 0.0
    for ch in chans:
        f, p = welch(ev[ch], fs=ev.fs, nperseg=min(4096, ev.t.size))
        band = (f >= 0.3) & (f <= 100)
        top = max(top, float(np.max(p[band])) if band.any() else 0.0)
        ax.loglog(f[1:], p[1:], lw=0.8, label=ch)
    ax.set_xlim(0.3, 100)
    if top > 0:
        ax.set_ylim(top * 1e-4, top * 3)  # four decades below the highest peak: the data, not the noise floor
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("acceleration PSD [(m/s²)²/Hz]")
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    save_figure(fig, out / "psd.png")
    plt.close(fig)
    files.append(out / "psd.png")
    fig = _third_octave_figure(seat, title)
    save_figure(fig, out / "third_octave_seat.png")
    plt.close(fig)
    files.append(out / "third_octave_seat.png")
    from truckride.truck.leaf import plot_leaf_loop

    corners = [n[len("leaf_"):-len("_force")] for n in sig.names if n.startswith("leaf_") and n.endswith("_force")]
    if corners:
        # the last LEAF_LOOP_S seconds only: a few cycles read as loops, 20 s of them as a blob
        tail = ev.after(max(float(ev.t[0]), float(ev.t[-1]) - LEAF_LOOP_S))
        fig, axs = plt.subplots(1, len(corners), figsize=(3.2 * len(corners), 3.4), sharey=False,
                                layout="constrained")
        for ax, c in zip(np.atleast_1d(axs), corners, strict=True):
            plot_leaf_loop(tail[f"susp_{c}_defl"], tail[f"leaf_{c}_force"], ax=ax, label=c)
        fig.suptitle(f"leaf force-deflection loops, last {LEAF_LOOP_S:g} s: {title}", fontsize=8)
        save_figure(fig, out / "leaf_loops.png")
        plt.close(fig)
        files.append(out / "leaf_loops.png")
    return files
