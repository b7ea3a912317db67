"""``truckride modes``, ``truckride modal-drive`` and ``truckride sine-study``: the analytic modal models.

Examples::

    truckride modes --params thesis --json
    truckride modal-drive --road C --speed 80 --length 2000 --seed 1 --plot drive.png
    truckride sine-study --params thesis --plot sine.png    # thesis Figs. 2.8-2.9
"""

from __future__ import annotations

import argparse

from truckride.cli._common import (
    add_output_flags,
    add_params_flags,
    bounded_float,
    check_size,
    emit,
    kmh,
    positive_float,
    seed,
)
from truckride.errors import InputError

__all__ = ["register", "run_modes", "run_drive", "run_sine"]


def _params_arg(p) -> None:
    add_params_flags(p, help="vehicle parameter set: realistic (default), thesis, or a TOML file")


#: the most flexible frame modes: far above the ISO 2631 band (the 20th free-free mode of a truck frame is > 1 kHz)
MAX_MODES = 20
#: [m] the longest modal-drive road (200 km)
MAX_LENGTH = 200_000.0


def _count(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer; the number of modes must be an integer "
                                         f"from 0 to {MAX_MODES}") from None
    if not 0 <= v <= MAX_MODES:
        raise argparse.ArgumentTypeError(f"{text} is not allowed; the number of modes must be an integer from 0 "
                                         f"to {MAX_MODES}")
    return v


def register(subparsers) -> None:
    m = subparsers.add_parser("modes", help="frame (Euler-Bernoulli, Rayleigh) and loaded-vehicle modes",
                              description="Print the bare frame's free-free bending frequencies (Euler-Bernoulli "
                              "and exact Rayleigh), the loaded frame's modes and the pitch-plane vehicle's modes "
                              "(frequency, damping ratio, dominant degree of freedom).")
    _params_arg(m)
    m.add_argument("--n", type=_count, default=3, help="flexible frame modes (default 3)")
    m.add_argument("--mujoco", action="store_true",
                   help="also linearise the MuJoCo truck and print its modes beside the pitch-plane ones "
                   "(frequency error and MAC of each matched pair; 6 frame modes in the analytic model)")
    m.add_argument("--speed", type=kmh, default=60 / 3.6, metavar="KMH",
                   help="with --mujoco: the truck rolls at this speed [km/h] (default 60): the tires' contact "
                   "patches slip against C/V, which damps the driven axles' wind-up; 0 = standing tires")
    m.add_argument("--f-max", type=float, default=80.0, metavar="HZ",
                   help="with --mujoco: list the MuJoCo modes up to this frequency [Hz] (default 80, the ISO 2631 band)")
    add_output_flags(m, plot=False)
    m.set_defaults(func=run_modes)

    d = subparsers.add_parser("modal-drive", help="pitch-plane modal truck over an ISO 8608 road: ISO 2631 report",
                              description="Drive the pitch-plane modal truck (exact ZOH) over a generated ISO 8608 "
                              "road (single track) and print the ISO 2631-1 weighted accelerations at the seat and "
                              "each body segment, from the time history and straight from the road PSD.")
    _params_arg(d)
    d.add_argument("--road", default="C", metavar="CLASS", help="ISO 8608 class A-H (default C)")
    d.add_argument("--speed", type=kmh, default=80 / 3.6, metavar="KMH", help="speed [km/h] (default 80)")
    d.add_argument("--length", type=bounded_float("road length", 0.0, MAX_LENGTH, lo_open=True, unit="m"),
                   default=2000.0, help=f"road length [m] (default 2000, at most {MAX_LENGTH:g})")
    d.add_argument("--seed", type=seed, default=1, help="road seed (default 1)")
    d.add_argument("--fs", type=bounded_float("sampling rate", 250.0, 20000.0, unit="Hz"), default=500.0,
                   help="sampling rate [Hz], 250-20000 (default 500)")
    d.add_argument("--n", type=_count, default=3, help="flexible frame modes (default 3)")
    d.add_argument("--run-in", type=positive_float, default=5.0, help="seconds skipped before the metrics (default 5)")
    add_output_flags(d)
    d.set_defaults(func=run_drive)

    s = subparsers.add_parser("sine-study", help="thesis ch. 2 sine input with/without structural damping",
                              description="Thesis Figs. 2.8-2.9: 0.01 m sine road, frame vertical and pitch "
                              "acceleration with and without structural damping, and the reduction.")
    _params_arg(s)  # realistic by default like every vehicle command; --params thesis reproduces the thesis
    s.add_argument("--amplitude", type=positive_float, default=0.01, help="sine amplitude [m] (default 0.01)")
    s.add_argument("--omega", type=positive_float, default=50.0, help="excitation [rad/s] (default 50)")
    s.add_argument("--speed", type=kmh, default=60 / 3.6, metavar="KMH", help="speed for the rear delay [km/h] (default 60)")
    s.add_argument("--duration", type=bounded_float("duration", 6.0, 3600.0, unit="s"), default=20.0,
                   help="simulated time [s], 6-3600 (default 20; the amplitudes are taken over the last 5 s)")
    add_output_flags(s)
    s.set_defaults(func=run_sine)


def run_modes(args) -> dict:
    from truckride.cli._common import vehicle_params
    from truckride.flex_chassis import euler_bernoulli_modes, rayleigh_frequencies
    from truckride.modal.pitch_plane import build_pitch_plane, frame_beam, frame_modes

    p = vehicle_params(args)
    n = args.n
    beam_r = frame_beam(p, rayleigh=True)
    eb = euler_bernoulli_modes(frame_beam(p), n).frequencies[2:] if n else []
    ray = rayleigh_frequencies(beam_r, n) if n else []
    ray_approx = rayleigh_frequencies(beam_r, n, exact=False) if n else []
    loaded, _ = frame_modes(p, n)
    model = build_pitch_plane(p, n)
    modes = model.modes()
    result = {
        "params": p.name,
        "beam": {"euler_bernoulli_hz": [float(v) for v in eb], "rayleigh_exact_hz": [float(v) for v in ray],
                 "rayleigh_eq_2_17_hz": [float(v) for v in ray_approx]},
        "loaded_frame_hz": [float(v) for v in loaded.frequencies[2:]],
        "vehicle_modes": [m.to_dict() for m in modes],
    }
    lines = [f"parameter set: {p.name} ({p.description})", "", "bare frame, free-free bending [Hz]:",
             f"  {'mode':>4} {'Euler-Bernoulli':>16} {'Rayleigh exact':>15} {'Rayleigh eq.2.17':>17}"]
    for k in range(n):
        lines.append(f"  {k + 1:>4} {eb[k]:16.3f} {ray[k]:15.3f} {ray_approx[k]:17.3f}")
    lines += ["", "frame loaded with its lumped masses [Hz]: " + ", ".join(f"{v:.3f}" for v in loaded.frequencies[2:]),
              "", "pitch-plane vehicle modes:", f"  {'f [Hz]':>8} {'zeta':>6}  dominant DOF"]
    for m in modes:
        lines.append(f"  {m.frequency:8.3f} {m.damping_ratio:6.3f}  {m.dominant_dof}")
    if getattr(args, "mujoco", False):
        from truckride.truck.modes import compare_with_pitch_plane, truck_modes

        f_max = float(args.f_max)
        if not (0.0 < f_max <= 1000.0):
            raise InputError(f"--f-max {args.f_max!r} Hz is not allowed; give 0 < f_max <= 1000")
        if not (0.0 <= args.speed <= 50.0):
            raise InputError(f"--speed {args.speed * 3.6:g} km/h is not allowed; give 0 to 180 km/h")
        speed = args.speed if args.speed > 0 else None
        tm = truck_modes(p, f_max=f_max, speed=speed)
        pairs = compare_with_pitch_plane(p, f_max=min(f_max, 30.0))
        result["mujoco_speed_kmh"] = round(args.speed * 3.6, 6)
        result["mujoco_modes"] = [{"frequency_hz": round(md.frequency, 6), "damping_ratio": round(md.damping_ratio, 6),
                                   "label": md.label, "share": round(md.share, 6),
                                   **({"low_damping_reason": md.reason} if md.reason else {}),
                                   "kinetic_energy_shares": {k: round(v, 6) for k, v in md.shares.items()},
                                   "body_kinetic_energy_shares": {k: round(v, 6) for k, v in md.body_shares.items()}}
                                  for md in tm]
        result["mujoco_vs_pitch_plane"] = [pr.to_dict() for pr in pairs]
        rolling = f"rolling at {args.speed * 3.6:g} km/h" if speed else "standing tires"
        lines += ["", f"MuJoCo truck modes below {f_max:g} Hz (damped, linearised at static equilibrium, {rolling}), "
                  "labelled by kinetic-energy share (the chassis split into rigid body, frame bending and torsion):",
                  f"  {'f [Hz]':>8} {'zeta':>6}  label (share); next"]
        for md in tm:
            nxt = sorted(((v, k) for k, v in md.shares.items() if k != md.label), reverse=True)[:1]
            tail = f"; {nxt[0][1]} {100 * nxt[0][0]:.0f} %" if nxt else ""
            why = f"  [zeta < 1 %: {md.reason}]" if md.reason else ""
            lines.append(f"  {md.frequency:8.3f} {md.damping_ratio:6.3f}  {md.label} ({100 * md.share:.0f} %){tail}{why}")
        lines += ["", "MuJoCo truck vs pitch-plane model (6 frame modes), paired by MAC in shared vertical "
                  "coordinates and by label (* = labels differ):",
                  f"  {'analytic [Hz]':>13} {'MuJoCo [Hz]':>11} {'error':>7} {'MAC':>6}  analytic DOF (group) / "
                  "MuJoCo label (share)"]
        for pr in pairs:
            if pr.mujoco_hz != pr.mujoco_hz:  # NaN: unmatched
                lines.append(f"  {pr.analytic_hz:13.3f} {'-':>11} {'-':>7} {pr.mac:6.3f}  {pr.analytic_dof} "
                             f"({pr.analytic_label}) / no MuJoCo counterpart")
            else:
                mark = "" if pr.label_agrees else " *"
                lines.append(f"  {pr.analytic_hz:13.3f} {pr.mujoco_hz:11.3f} {100 * pr.error:6.1f}% {pr.mac:6.3f}  "
                             f"{pr.analytic_dof} ({pr.analytic_label}) / {pr.mujoco_label} "
                             f"({100 * pr.mujoco_share:.0f} %){mark}")
        lines.append("  (near-coincident MuJoCo modes, within 1 %, are compared as their common subspace: the "
                     "partner is the combination that best reproduces the analytic shape)")
    emit(args, result, "\n".join(lines))
    return result


def run_drive(args) -> dict:
    import numpy as np

    from truckride.cli._common import vehicle_params
    from truckride.comfort import evaluate
    from truckride.modal.pitch_plane import build_pitch_plane
    from truckride.modal.response import axle_offsets, drive
    from truckride.modal.spectral import spectral_comfort
    from truckride.range_checks import (
        modal_range_outputs,
        modal_range_warnings,
        modal_spectral_range,
        modal_spectral_warnings,
    )
    from truckride.terrain import generate_road

    p = vehicle_params(args)
    model = build_pitch_plane(p, args.n)
    wb = float(axle_offsets(model)[-1])
    duration = (args.length - wb) / args.speed
    if duration <= args.run_in + 10.0:
        raise InputError(f"--length {args.length:g} m gives {duration:.1f} s at {args.speed * 3.6:g} km/h; "
                         f"need > run-in + 10 s = {args.run_in + 10:g} s (lengthen the road)")
    n_out = len(model.meta["driver_segments"]) + 5
    check_size(f"--length {args.length:g} m at {args.speed * 3.6:g} km/h and --fs {args.fs:g} Hz",
               duration * args.fs * 8 * (n_out + 4 * model.A.shape[0]) + args.length / 0.05 * 40)
    road = generate_road(args.road, length=args.length, dx=0.05, seed=args.seed, coherence="single")
    channels = ["seat_acc"] + [f"{s}_acc" for s in model.meta["driver_segments"]] + ["frame_seat_acc", "frame_mid_acc"]
    if model.meta["has_cab"]:
        channels.append("cab_floor_acc")
    sig = drive(model, road, args.speed, fs=args.fs)
    tail = sig.after(args.run_in)
    range_outputs = modal_range_outputs(model)  # tire forces and deflections, for the range warnings
    spec = spectral_comfort(model, args.speed, road_class=args.road, outputs=channels + range_outputs)
    rows, result = [], {"params": p.name, "road": args.road, "speed_kmh": round(args.speed * 3.6, 3),
                        "seed": args.seed, "length_m": args.length, "duration_s": float(tail.t[-1] - tail.t[0]),
                        "channels": {}}
    for c in channels:
        rep = evaluate(tail[c], tail.fs, axis="z")
        a_t, a_s = rep.a_w, spec.a_w[c]
        result["channels"][c] = {"time_domain": rep.to_dict(), "spectral_a_w": a_s,
                                 "difference_percent": 100 * (a_t / a_s - 1)}
        rows.append(f"  {c:<22} {a_t:9.3f} {a_s:9.3f} {100 * (a_t / a_s - 1):+7.1f}  {rep.vdv:8.3f}  "
                    f"{', '.join(rep.comfort_categories)}")
    # range warnings: the evaluated record's samples, then the Gaussian probabilities of the spectral path
    result["warnings"] = modal_range_warnings(tail, model) + modal_spectral_warnings(spec, model)
    result["spectral_range"] = modal_spectral_range(spec, model)
    text = "\n".join([
        f"pitch-plane modal truck '{p.name}' on ISO 8608 class {args.road} (seed {args.seed}), "
        f"{args.speed * 3.6:g} km/h, {result['duration_s']:.0f} s after {args.run_in:g} s run-in, Wk (vertical)",
        f"  {'channel':<22} {'a_w time':>9} {'spectral':>9} {'diff %':>7}  {'VDV':>8}  ISO 2631-1 comfort",
        *rows,
        "  (a_w in m/s^2, VDV in m/s^1.75; spectral = from the road PSD with the wheelbase delay, no simulation)",
        *(f"warning: {w}" for w in result["warnings"]),
    ])
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from scipy.signal import welch

        from truckride._io import save_figure

        fig, ax = plt.subplots(2, 1, figsize=(9, 7))
        for c in ("frame_seat_acc", "seat_acc"):
            ax[0].plot(tail.t, tail[c], lw=0.5, label=c)
            f, P = welch(tail[c], fs=tail.fs, nperseg=int(8 * tail.fs))
            ln = ax[1].loglog(f[1:], P[1:], lw=0.6, label=f"{c} (time, Welch)")
            ax[1].loglog(spec.f, spec.psd[c], "--", color=ln[0].get_color(), label=f"{c} (spectral)")
        ax[0].set_xlabel("time [s]")
        ax[0].set_ylabel("acceleration [m/s²]")
        ax[1].set_xlabel("frequency [Hz]")
        ax[1].set_ylabel("PSD [(m/s²)²/Hz]")
        ax[1].set_xlim(0.3, 100)
        ax[1].set_ylim(np.max(spec.psd["seat_acc"]) * 1e-6, None)
        for a in ax:
            a.grid(True, alpha=0.3)
            a.legend(fontsize=7)
        fig.suptitle(f"modal truck '{p.name}', ISO 8608 class {args.road} seed {args.seed}, {args.speed * 3.6:g} km/h",
                     fontsize=9)
        fig.tight_layout()
        save_figure(fig, args.plot)
        plt.close(fig)
    emit(args, result, text)
    return result


def run_sine(args) -> dict:
    from truckride.cli._common import vehicle_params
    from truckride.modal.sine_study import OUTPUTS, plot_sine_study, sine_study

    r = sine_study(vehicle_params(args), amplitude=args.amplitude, omega=args.omega, speed=args.speed, duration=args.duration)
    if args.plot:
        plot_sine_study(r, args.plot)
    result = {k: r[k] for k in ("inputs", "amplitude", "frf_amplitude", "reduction_percent", "frf_reduction_percent",
                                "sweep_max_reduction", "thesis_claim", "warnings")}
    inp = r["inputs"]
    lines = [f"thesis ch. 2 sine study, params {inp['params']}: A = {inp['amplitude_m']} m, "
             f"omega = {inp['omega_rad_s']:g} rad/s ({inp['frequency_hz']:.2f} Hz), {inp['speed_m_s'] * 3.6:g} km/h",
             f"  {'output':<16} {'undamped':>10} {'damped':>10} {'reduction %':>12}"]
    for n in OUTPUTS:
        lines.append(f"  {n:<16} {r['amplitude']['undamped'][n]:10.4f} {r['amplitude']['damped'][n]:10.4f} "
                     f"{r['reduction_percent'][n]:12.2f}")
    lines.append("  (steady amplitudes over the last 5 s; m/s^2, pitch rad/s^2. Thesis claims 12-15 % for the "
                 "vertical and 20 % for the pitch acceleration)")
    for n in ("frame_cg_acc", "frame_pitch_acc"):
        m = r["sweep_max_reduction"][n]
        lines.append(f"  largest reduction of {n} over the 0.3-100 Hz sweep: {m['percent']:.1f} % at {m['frequency_hz']:.2f} Hz")
    lines += [f"warning: {w}" for w in result["warnings"]]
    emit(args, result, "\n".join(lines))
    return result
