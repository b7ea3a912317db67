"""``truckride quarter-car``: every semi-active law on the thesis quarter car (thesis ch. 4).

Examples::

    truckride quarter-car --input bump --speed 60 --controller all --plot qc_bump.png
    truckride quarter-car --input random --road A --speed 60 --controller skyhook --controller passive --json
"""

from __future__ import annotations

import argparse

from truckride.cli._common import add_output_flags, bounded_float, emit, kmh, progress_enabled, seed

__all__ = ["register", "run"]


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "quarter-car",
        help="semi-active control laws on the thesis quarter car (bump or random road)",
        description="Run controllers on the Table 4.2 (Blanchard 2003) quarter car: peak/RMS body acceleration, "
                    "settling time, body displacement, unsprung acceleration, dynamic tire load, suspension travel "
                    "and closed-loop acceleration transmissibility, ranked (thesis Figs. 4.16-4.39).",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--input", choices=("bump", "random"), default="bump",
                   help="thesis eq. 4.42 half-sine bump (h 0.1 m, L 0.3 m) or an ISO 8608 random road")
    p.add_argument("--speed", type=kmh, default=60 / 3.6, metavar="KMH", help="speed [km/h] (default 60)")
    p.add_argument("--road", default="A", metavar="CLASS", help="ISO 8608 class for --input random (default A)")
    p.add_argument("--controller", action="append", metavar="NAME",
                   help="controller name (repeatable) or 'all' (default); passive is always included")
    p.add_argument("--damper", choices=("ideal", "onoff"), default="ideal",
                   help="controllable damper: ideal continuously variable or on-off, c_min..c_max of Table 4.2")
    p.add_argument("--seed", type=seed, default=1, help="road seed for --input random (default 1)")
    p.add_argument("--duration", type=bounded_float("duration", 0.5, 600.0, unit="s"), default=None, metavar="S",
                   help="simulated time [s], 0.5-600 (default 4 for bump, 10 for random)")
    p.add_argument("--no-sweep", action="store_true", help="skip the transmissibility sweep (faster)")
    p.add_argument("--method", choices=("stacked", "reference"), default="stacked",
                   help="stacked: every law in one loop (default); reference: one law after another, "
                        "the original path (same numbers to rounding, several times slower)")
    p.add_argument("--list", action="store_true", help="list the controllers and exit")
    add_output_flags(p)
    p.set_defaults(func=run)


def run(args) -> dict:
    from truckride.control import CONTROLLERS, controller_names, get_controller

    if args.list:
        rows = {n: d for n, (_, d) in CONTROLLERS.items()}
        emit(args, {"controllers": rows}, "\n".join(f"{n:<20} {d}" for n, d in rows.items()))
        return {"controllers": rows}
    from truckride.params import load_quarter_car

    qc = load_quarter_car("thesis")  # parsed once for every get_controller below (~2 ms a parse)
    names = args.controller or ["all"]
    if "all" in names:
        names = controller_names()
    for n in names:
        get_controller(n, qc)  # one-line InputError for an unknown name
    if "passive" not in names:
        names = ["passive", *names]
    from truckride.studies.quarter_car import plot_study, ranking_table, study

    bar = progress = None
    if progress_enabled(args):  # a terminal, no --json
        from tqdm import tqdm

        bar = tqdm(total=100, desc="quarter-car", unit="%", leave=False, bar_format="{l_bar}{bar}| {elapsed}<{remaining}")

        def progress(frac):
            bar.update(round(100 * frac) - bar.n)
    try:
        res = study(names, input=args.input, speed=args.speed, road_class=args.road, params=qc, damper=args.damper,
                    seed=args.seed, duration=args.duration, sweep=not args.no_sweep, method=args.method,
                    progress=progress)
    finally:
        if bar is not None:
            bar.close()
    out = {"meta": res["meta"], "ranking": res["ranking"], "metrics": res["metrics"],
           "controllers": {n: get_controller(n, qc).describe() for n in names},
           "transmissibility": {n: {k: [float(x) for x in v] for k, v in tr.items()}
                                for n, tr in res["transmissibility"].items()},
           "warnings": [f"{n}: {w}" for n in names for w in res["warnings"][n]]}
    text = ranking_table(res)
    if out["warnings"]:
        text += "\n" + "\n".join(f"warning: {w}" for w in out["warnings"])
    if args.plot:
        plot_study(res, args.plot)
        text += f"\nplot written to {args.plot}"
    emit(args, out, text)
    return out
