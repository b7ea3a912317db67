"""``truckride demo``: a fast analytic tour (the MuJoCo ``truckride drive`` is the main job).

Generates a two-track ISO 8608 road, checks its class from its own PSD, drives the
pitch-plane modal truck over it, and judges the seat and every body segment by ISO 2631-1
(time domain and straight from the road PSD). Writes, into ``--out``::

    road.csv, road.crg        the road (x, z_left, z_right), also as OpenCRG
    road_psd.png              its displacement PSD over the ISO 8608 class bands
    signals.csv               seat, body-segment and frame accelerations [m/s²]
    time_history.png          seat and frame acceleration histories
    seat_third_octave.png     seat 1/3-octave spectrum over the ISO 2631 comfort boundaries
    results.json              every number printed
    manifest.json             written last: these files, the command and the version

Every input is checked before the first file is written; a refused run leaves nothing.
"""

from __future__ import annotations

from truckride.cli._common import (
    add_output_flags,
    add_params_flags,
    bounded_float,
    emit,
    kmh,
    output_folder,
    seed,
)

__all__ = ["register", "run"]

#: [m] the longest demo road (100 km: ~2 million samples, well inside memory)
MAX_LENGTH = 100_000.0


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "demo", help="fast analytic tour: road, pitch-plane modal ride, ISO 2631 comfort (about 5 s)",
        description="Generate an ISO 8608 road, classify it, drive the pitch-plane modal truck over it and "
        "evaluate ISO 2631-1 comfort; writes files and figures into --out (default out/tour; the MuJoCo main job, "
        "make demo, writes out/demo).",
    )
    p.add_argument("--out", default="out/tour", help="output folder (created; default out/tour)")
    p.add_argument("--road", default="C", metavar="CLASS", help="ISO 8608 class A-H (default C)")
    p.add_argument("--speed", type=kmh, default=60 / 3.6, metavar="KMH", help="speed [km/h] (default 60, as drive)")
    p.add_argument("--length", type=bounded_float("road length", 0.0, MAX_LENGTH, lo_open=True, unit="m"),
                   default=1500.0, help=f"road length [m] (default 1500, at most {MAX_LENGTH:g})")
    p.add_argument("--seed", type=seed, default=1, help="road seed (default 1)")
    add_params_flags(p)  # --params NAME|FILE and --set PATH=VALUE
    add_output_flags(p, plot=False)
    output_folder(p, "out")
    p.set_defaults(func=run)


def run(args) -> dict:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from truckride._io import begin_output_folder, save_figure, write_json, write_manifest
    from truckride.cli._common import vehicle_params
    from truckride.comfort import evaluate
    from truckride.comfort.octave import plot_third_octave
    from truckride.errors import InputError
    from truckride.modal.pitch_plane import build_pitch_plane
    from truckride.modal.response import axle_offsets, drive
    from truckride.modal.spectral import spectral_comfort
    from truckride.range_checks import (
        modal_range_outputs,
        modal_range_warnings,
        modal_spectral_warnings,
    )
    from truckride.terrain import classify, generate_road, normalize_class, write_crg, write_csv
    from truckride.terrain.plot import plot_psd_classes

    road_class = normalize_class(args.road)
    params = vehicle_params(args)
    # every check before the first file: a refused run leaves nothing behind
    model = build_pitch_plane(params)
    wheelbase = float(axle_offsets(model)[-1])
    run_in = 5.0
    duration = (args.length - wheelbase) / args.speed
    if duration < run_in + 20.0:
        raise InputError(f"--length {args.length:g} m lasts {duration:.1f} s at {args.speed * 3.6:g} km/h; "
                         f"need >= {run_in + 20:g} s (lengthen the road)")
    out = begin_output_folder(args.out)
    written = []

    # Road: two tracks with isotropic coherence (the modal model drives the left one).
    track = params.axles[0].track_width
    road = generate_road(road_class, length=args.length, dx=0.05, seed=args.seed,
                         coherence="isotropic", track_width=track)
    cls = classify(road)
    written += [write_csv(road, out / "road.csv"), write_crg(road, out / "road.crg")]
    fig, ax = plt.subplots(figsize=(7.5, 5))
    plot_psd_classes(cls.n, cls.psd, title=f"generated ISO 8608 class {road_class}, seed {args.seed}",
                     fit=(cls.gd_n0, cls.w), ax=ax)
    written.append(save_figure(fig, out / "road_psd.png"))
    plt.close(fig)

    # Ride: exact-ZOH pitch-plane modal truck with the seated 7-DOF driver.
    segments = [f"{s}_acc" for s in model.meta["driver_segments"]]
    channels = ["seat_acc", *segments, "frame_seat_acc", "frame_mid_acc"]
    range_outputs = modal_range_outputs(model)  # tire forces and deflections, for the range warnings
    sig = drive(model, road, args.speed, fs=500.0, outputs=channels + range_outputs).check_finite("modal drive")
    tail = sig.after(run_in)
    tail.select(channels).to_csv(out / "signals.csv")
    written.append(out / "signals.csv")
    spec = spectral_comfort(model, args.speed, gd_n0=road.meta["gd_n0"], outputs=channels + range_outputs)

    reports = {c: evaluate(tail[c], tail.fs, axis="z") for c in channels}
    seat = reports["seat_acc"]
    fig, ax = plt.subplots(figsize=(7.5, 5))
    plot_third_octave(ax, seat.band_centres_hz, seat.band_rms, axis="z", label="seat, vertical")
    ax.set_title(f"seat 1/3-octave spectrum: '{params.name}' truck, class {road_class}, "
                 f"{args.speed * 3.6:g} km/h", fontsize=9)
    written.append(save_figure(fig, out / "seat_third_octave.png"))
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(9, 4))
    tail.plot(["frame_seat_acc", "seat_acc", "head_acc" if "head_acc" in tail else segments[-1]], ax=ax)
    ax.set_ylabel("vertical acceleration [m/s²]")
    ax.set_title(f"'{params.name}' truck, ISO 8608 class {road_class} seed {args.seed}, {args.speed * 3.6:g} km/h",
                 fontsize=9)
    written.append(save_figure(fig, out / "time_history.png"))
    plt.close(fig)

    result = {
        "road": {"class": road_class, "seed": args.seed, "length_m": road.length, "dx_m": road.dx,
                 "target_gd_n0_m3": road.meta["gd_n0"], "realised": cls.to_dict()},
        "vehicle": {"params": params.name, "speed_kmh": round(args.speed * 3.6, 3), "wheelbase_m": wheelbase},
        "evaluated_s": float(tail.t[-1] - tail.t[0]),
        "comfort": {c: {"a_w_time": r.a_w, "a_w_spectral": spec.a_w[c], "vdv": r.vdv, "mtvv": r.mtvv,
                        "crest_factor": r.crest_factor, "categories": list(r.comfort_categories),
                        "reduced_comfort_hours": r.reduced_comfort_hours}
                    for c, r in reports.items()},
        "seat_report": seat.to_dict(),
        "warnings": modal_range_warnings(tail, model) + modal_spectral_warnings(spec, model),
        "files": sorted(p.name for p in written) + ["results.json", "manifest.json"],  # what this run wrote
    }
    write_json(out / "results.json", result)
    write_manifest(out, [*written, out / "results.json"])
    w = max(map(len, result["comfort"]))
    rows = [f"  {c:<{w}} {r['a_w_time']:8.3f} {r['a_w_spectral']:9.3f} {r['vdv']:8.3f}  {', '.join(r['categories'])}"
            for c, r in result["comfort"].items()]
    text = "\n".join([
        f"road: ISO 8608 class {road_class}, {road.length:g} m, seed {args.seed}: realised Gd(n0) = "
        f"{cls.gd_n0 * 1e6:.1f}e-6 m^3 (target {road.meta['gd_n0'] * 1e6:.1f}e-6), w = {cls.w:.2f} -> class {cls.road_class}",
        f"ride: pitch-plane modal truck '{params.name}' at {args.speed * 3.6:g} km/h, "
        f"{result['evaluated_s']:.0f} s after {run_in:g} s run-in (Wk, vertical)",
        f"  {'channel':<{w}} {'a_w':>8} {'spectral':>9} {'VDV':>8}  ISO 2631-1 comfort",
        *rows,
        "  (a_w [m/s^2] from the time history and from the road PSD; VDV [m/s^1.75])",
        *(f"warning: {x}" for x in result["warnings"]),
        f"wrote {len(result['files'])} files to {out}/: {', '.join(result['files'])}",
    ])
    emit(args, result, text)
    return result
