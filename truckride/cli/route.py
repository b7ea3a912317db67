"""``truckride route``: drive a working day's route and give the daily vibration exposure.

Examples::

    truckride route examples/route_day.toml
    truckride route examples/route_day.toml --json --out out/route

Each segment of the route file (road class or file, speed, duration or length, passes or
hours a day) is driven as its own MuJoCo simulation from static equilibrium, the seat is
evaluated in x, y, z by ISO 2631-1 after the run-in, and the day's exposure follows from the
segments as partial exposures: A(8) per axis with k = 1.4, 1.4, 1.0, the daily VDV (fourth-power
sum of the segments' doses, each scaled to its daily time), the dominant axis, Directive
2002/44/EC's action and limit values (A(8) 0.5 / 1.15 m/s², VDV 9.1 / 21 m/s^1.75) and the
hours of the route's mix to reach each. Why one simulation per segment: see
:mod:`truckride.experiments.route`. ``--out DIR`` writes ``route.json`` (what ``--json`` prints)
and ``segments.csv`` (one row per segment).
"""

from __future__ import annotations

from pathlib import Path

from truckride.cli._common import add_output_flags, add_set_flag, emit

__all__ = ["register", "run"]


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "route",
        help="drive a route of road segments and give the driver's daily exposure (A(8), VDV; Directive 2002/44/EC)",
        description="Drive each segment of a route file as its own MuJoCo simulation (independent stationary "
        "segments are the partial exposures of ISO 2631-1; the transient between segments lasts a few seconds), "
        "evaluate the seat by ISO 2631-1 and give A(8) per axis, the daily VDV, the dominant axis, the Directive "
        "2002/44/EC action and limit values and the hours to reach each.",
    )
    p.add_argument("route", metavar="ROUTE.toml", help="route file: [route] and [[segment]] tables")
    p.add_argument("--out", metavar="DIR", help="write route.json and segments.csv into this folder")
    add_set_flag(p)  # --set PATH=VALUE on the route's vehicle, every segment
    add_output_flags(p, plot=False)
    p.set_defaults(func=run)


def _write_outputs(result: dict, out: Path) -> list[Path]:
    import csv
    import io

    from truckride._io import atomic_write, write_json

    files = [write_json(out / "route.json", result)]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["name", "road", "speed_kmh", "pass_s", "daily_h", "seed", "evaluated_s",
                *(f"seat_{a}_a_w" for a in "xyz"), *(f"seat_{a}_vdv" for a in "xyz"),
                *(f"a8_partial_{a}" for a in "xyz"), "a8_share"])
    for s, part in zip(result["segments"], result["exposure"]["partial"], strict=True):
        w.writerow([s["name"], s["road"], s["speed_kmh"], s["pass_s"], s["daily_h"],
                    "" if s["seed"] is None else s["seed"], s["evaluated_s"],
                    *(s["seat"][a]["a_w"] for a in "xyz"), *(s["seat"][a]["vdv"] for a in "xyz"),
                    *(part["a8"][a] for a in "xyz"), part["a8_share"]])
    with atomic_write(out / "segments.csv", "w") as fh:
        fh.write(buf.getvalue())
    files.append(out / "segments.csv")
    return files


def run(args) -> dict:
    from truckride.cli._common import vehicle_params
    from truckride.errors import InputError
    from truckride.experiments.route import drive_route, load_route

    if args.out is not None and Path(args.out).exists() and not Path(args.out).is_dir():
        raise InputError(f"--out {args.out!r} exists and is not a folder")
    route = load_route(args.route)  # every check before the first simulation
    res = drive_route(route, params=vehicle_params(args, route.params))  # --set on every segment's truck
    result = res.to_dict()
    text = res.summary()
    if args.out:
        from truckride._io import begin_output_folder, write_manifest

        out = begin_output_folder(args.out)  # created only now: a refused route leaves no folder
        files = _write_outputs(result, out)
        write_manifest(out, files, extra={"kind": "route"})  # last: every output folder has one (README)
        result["files"] = [str(f) for f in files] + [str(out / "manifest.json")]
        text += f"\nwrote {len(files)} files and manifest.json to {out}"
    emit(args, result, text)
    return result
