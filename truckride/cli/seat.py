"""``truckride seat-test``: the EN ISO 7096 / ISO 10326-1 seat test, simulated.

Examples::

    truckride seat-test                                  # truck_air seat, EM3, Patil driver
    truckride seat-test --seat my_seat.toml --input EM6 --json
    truckride seat-test --scale 0.3 --plot seat.png      # EM3 at a truck cab floor's level
"""

from __future__ import annotations

__all__ = ["register", "run", "load_seat", "seat_with_set"]

#: bytes per step of the seat test (input, three recorded channels per run, weighting work)
_BYTES_PER_STEP = 200


def register(subparsers) -> None:
    from truckride.cli._common import add_output_flags, add_set_flag, bounded_float, seed

    p = subparsers.add_parser(
        "seat-test", help="suspension-seat test: standard input class, SEAT value, transmissibility at resonance",
        description=("Simulate the laboratory seat test of EN ISO 7096 / ISO 10326-1 on a suspension seat "
                     "(spring, damper, Dahl friction, progressive end-stops, cushion): the platform runs the "
                     "input spectral class (EM1-EM9; default EM3, see truckride.seat.iso7096 for why) with the "
                     "7-DOF driver on the seat and reports SEAT %% = 100 a_w,seat / a_w,floor (Wk); a stepped-sine "
                     "sweep with a 75 kg inert mass gives the transmissibility and its resonance."))
    p.add_argument("--seat", default="truck_air",
                   help="built-in seat (truck_air, truck_air_linear, truck_air_high_friction) or a .toml file "
                        "with the keys of truckride.seat.SuspensionSeat (default truck_air)")
    p.add_argument("--input", default="EM3", help="input spectral class EM1-EM9 (default EM3)")
    p.add_argument("--occupant", default=None,
                   help="mass:<kg> (rigid load) or patil[:thesis|:patil1977] for both tests "
                        "(default: Patil driver for SEAT, 75 kg inert mass for the sweep)")
    p.add_argument("--duration", type=bounded_float("duration", 10.0, 3600.0, unit="s"), default=60.0,
                   help="input record [s], 10-3600 (default 60; the first 5 s are the run-in)")
    p.add_argument("--seed", type=seed, default=0, help="seed of the input's phases (default 0)")
    p.add_argument("--scale", type=bounded_float("scale", 0.0, 10.0, lo_open=True), default=1.0,
                   help="factor on the standard input's level, in (0, 10] (default 1)")
    p.add_argument("--no-sweep", action="store_true", help="skip the transmissibility sweep")
    add_set_flag(p, help="change one key of the --seat file (a truckride.seat.SuspensionSeat field), checked as "
                 "in that file (repeatable; e.g. spring_rate=7000)")
    add_output_flags(p)
    p.set_defaults(func=run)


def load_seat(spec: str):
    """``--seat NAME|FILE``: a built-in seat or a TOML file of :class:`truckride.seat.SuspensionSeat` keys."""
    from pathlib import Path

    from truckride.params.io import dataclass_from_dict, read_toml
    from truckride.seat import SEAT_PRESETS, SuspensionSeat

    if spec in SEAT_PRESETS:
        return SEAT_PRESETS[spec]
    path = Path(spec)
    if path.suffix.lower() != ".toml":
        from truckride.errors import InputError

        raise InputError(f"unknown seat {spec!r}; allowed: {', '.join(SEAT_PRESETS)} or a .toml file")
    data = read_toml(path, "seat file")
    data.setdefault("name", path.stem)
    return dataclass_from_dict(SuspensionSeat, data, source=str(path), what="seat file")


def seat_with_set(seat, assignments):
    """``seat`` with ``--set KEY=VALUE`` applied: the keys of a ``--seat`` file (:class:`truckride.seat.SuspensionSeat`
    fields, ``spring_rate``, ``friction_force`` ...), each value checked as it would be in that file."""
    from truckride.params.io import dataclass_from_dict
    from truckride.params.paths import with_values
    from truckride.seat import SuspensionSeat

    return with_values(seat, assignments, what=f"seat {seat.name!r}",
                       rebuild=lambda table, source: dataclass_from_dict(SuspensionSeat, table, source=source,
                                                                         what="seat file"))


def run(args) -> dict:
    from truckride.cli._common import check_size, emit
    from truckride.seat import Occupant, plot_seat_test, seat_test, spectral_class

    seat = seat_with_set(load_seat(args.seat), args.set)
    cls = spectral_class(args.input)
    occupant = Occupant.parse(args.occupant) if args.occupant else None
    fs = 1000.0
    check_size(f"--duration {args.duration:g} s at {fs:g} Hz", args.duration * fs * _BYTES_PER_STEP)
    res = seat_test(seat, cls, occupant, duration=args.duration, seed=args.seed, fs=fs, scale=args.scale,
                    sweep=not args.no_sweep)
    out = res.to_dict()
    inp = out["input"]
    lines = [
        f"seat test of '{out['seat']}' on {cls.name} x{args.scale:g} (seed {args.seed}, {args.duration:g} s), "
        f"{out['occupant']}",
        f"  platform: {inp['floor_rms_m_s2']:.3f} m/s^2 r.m.s. (standard {inp['standard_rms_m_s2']:.2f} in "
        f"{inp['rms_band_hz'][0]:g}-{inp['rms_band_hz'][1]:g} Hz), a_w {out['a_w_floor_m_s2']:.3f} m/s^2 (Wk)",
        f"  seat pan: a_w {out['a_w_seat_m_s2']:.3f} m/s^2 (Wk)",
        f"  SEAT = {out['seat_percent']:.1f} %   (VDV form {out['seat_vdv_percent']:.1f} %)",
        f"  max travel {1e3 * out['max_travel_m']:.1f} mm of ±{1e3 * seat.clearance:.0f} mm, "
        f"end-stop contact {100 * out['stop_contact_fraction']:.1f} % of the time",
    ]
    if not args.no_sweep:
        tr = res.transmissibility
        lines.append(f"  transmissibility (75 kg inert mass unless --occupant, {1e3 * tr.displacement_pp:.0f} mm p-p "
                     f"sine): resonance {tr.f_res:.2f} Hz, T = {tr.T_res:.2f}")
    lines.append("warnings: " + ("; ".join(out["warnings"]) if out["warnings"] else "none"))
    if args.plot:
        plot_seat_test(res, args.plot)
        out["plot"] = args.plot
        lines.append(f"wrote {args.plot}")
    emit(args, out, "\n".join(lines))
    return out
