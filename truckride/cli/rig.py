"""``truckride rig`` and ``truckride rig-rsm``: the thesis chapter-5 test rig and its RSM optimisation.

Examples::

    truckride rig                                   # 3 cam frequencies x 3 currents (Figs. 5.20-5.22)
    truckride rig --freq 5 --current 0.025 0.38 --plot rig_psd.png
    truckride rig-rsm --source thesis-table --json  # refit thesis Table 5.9 (Tables 5.10/5.11)
    truckride rig-rsm --source simulate             # our own 30-run design on the rig model
"""

from __future__ import annotations

__all__ = ["register", "run", "run_rsm"]

#: [s] the shortest rig run: a 0.5 s run-in and 0.5 s Welch windows (run-in and window are a third of the run
#: below 6 s; 12 s, the default, gives 2 s and 4 s)
MIN_DURATION = 1.5


def register(subparsers) -> None:
    from truckride.cli._common import add_output_flags, bounded_float, seed

    p = subparsers.add_parser(
        "rig", help="quarter-car test rig with leaf spring and MR damper on a cam (thesis ch. 5)",
        description=("Simulate the thesis chapter-5 rig (leaf spring Table 5.1 with inter-leaf "
                     "friction, Bouc-Wen MR damper Table 5.7, 8 mm half-sine cam, dead weight "
                     "1000 N) and report the sprung-mass acceleration PSD per cam frequency and "
                     "damper current (thesis Figs. 5.20-5.22)."))
    p.add_argument("--params", default="thesis", help="rig parameter set or TOML file (default thesis)")
    p.add_argument("--freq", dest="frequencies", type=bounded_float("cam frequency", 0.0, 50.0, lo_open=True, unit="Hz"),
                   nargs="+",
                   default=[5.0, 5.85, 6.68], help="cam frequencies [Hz] (default 5 5.85 6.68)")
    p.add_argument("--current", dest="currents", type=float, nargs="+",
                   default=[0.025, 0.15, 0.38], help="damper currents [A] (default 0.025 0.15 0.38)")
    p.add_argument("--dead-weight", type=bounded_float("dead weight", 0.0, 1e6, lo_open=True, unit="N"), default=None,
                   help="sprung weight [N] (default: the set's, 1000 N); the sprung mass follows as W/g")
    p.add_argument("--duration", type=bounded_float("duration", MIN_DURATION, 3600.0, unit="s"), default=12.0,
                   help=f"simulated time [s], {MIN_DURATION:g}-3600 (default 12: 2 s run-in, 4 s PSD window)")
    p.add_argument("--fs", type=bounded_float("step rate", 1000.0, 100000.0, unit="Hz"), default=5000.0,
                   help="step rate [Hz], 1000-100000 (default 5000)")
    p.add_argument("--method", choices=("batch", "reference"), default="batch",
                   help="batch: every run in one time loop (default); reference: one run after another, "
                        "the original path (the same numbers, several times slower)")
    add_output_flags(p)
    p.set_defaults(func=run)

    q = subparsers.add_parser(
        "rig-rsm", help="response-surface optimisation of the rig suspension (thesis sec. 5.8)",
        description=("Face-centred central composite design over k_s, I, k_t, P; quadratic "
                     "response surface (statsmodels OLS), forward selection, ANOVA, optimum "
                     "(scipy). --source thesis-table refits the thesis Table 5.9 responses; "
                     "--source simulate runs the design on the rig model (1 Hz, 0.08 m)."))
    q.add_argument("--source", default="simulate", help="simulate or thesis-table (default simulate)")
    q.add_argument("--power", type=bounded_float("the response power", 0.0, 3.0, lo_open=True), default=1.0,
                   help="fit response**power, in (0, 3] (thesis Table 5.11: 0.25; default 1)")
    q.add_argument("--alpha-in", type=float, default=0.10, help="forward-selection alpha-in, in (0, 1) (default 0.10)")
    q.add_argument("--seed", type=seed, default=0, help="seed of the optimiser's Latin-hypercube starts (default 0)")
    add_output_flags(q)
    q.set_defaults(func=run_rsm)


def run(args) -> dict:
    from truckride._validate import non_negative
    from truckride.cli._common import check_size, emit, progress_enabled
    from truckride.rig.model import BYTES_PER_STEP
    from truckride.rig.params import load_rig
    from truckride.rig.study import plot_rig_psd, rig_study

    for c in args.currents:
        non_negative("damper current", c, "A")
    runs = len(args.frequencies) * len(args.currents)
    check_size(f"{runs} rig runs of --duration {args.duration:g} s at --fs {args.fs:g} Hz",
               runs * args.duration * args.fs * BYTES_PER_STEP)
    from truckride.params import GRAVITY

    p = load_rig(args.params)
    if args.dead_weight is not None:
        p = p.replace(dead_weight=args.dead_weight, sprung_mass=args.dead_weight / GRAVITY)
    bar = None
    if progress_enabled(args) and args.method == "reference":
        from tqdm import tqdm

        bar = tqdm(total=runs, desc="rig", unit="run", leave=False)
    try:
        study = rig_study(p, args.frequencies, args.currents, duration=args.duration, fs=args.fs,
                          run_in=min(2.0, args.duration / 3), window=min(4.0, args.duration / 3),
                          method=args.method)
    finally:
        if bar is not None:
            bar.close()
    result = study.to_dict()
    from truckride.range_checks import rig_warnings_from_stats

    # tire off the cam per run; the damper stroke is not checked: the rig's parameters give none
    result["warnings"] = [f"{r.frequency_hz:g} Hz, {r.current_a:g} A: {w}" for r in study.runs.values()
                          for w in rig_warnings_from_stats(r.contact_loss, r.damper_travel)]
    lines = [f"rig '{p.name}': leaf rate {p.suspension_rate / 1e3:.1f} kN/m, friction ±{p.leaf.friction_force:g} N, "
             f"m_s {p.sprung_mass:g} kg, m_u {p.unsprung_mass:g} kg, cam {p.cam_shape} {1e3 * p.cam_lift:g} mm",
             f"{'f [Hz]':>7} {'I [A]':>6} {'PSD peak':>10} {'rms':>7} {'peak':>7} {'a_w':>7} {'lift-off':>8} {'travel':>7}",
             f"{'':>7} {'':>6} {'(m/s²)²/Hz':>10} {'m/s²':>7} {'m/s²':>7} {'m/s²':>7} {'%':>8} {'mm':>7}"]
    for r in study.runs.values():
        lines.append(f"{r.frequency_hz:7.2f} {r.current_a:6.3f} {r.peak_psd:10.3g} {r.rms:7.2f} {r.peak_acc:7.2f} "
                     f"{r.a_w:7.2f} {100 * r.contact_loss:8.1f} {1e3 * r.damper_travel:7.2f}")
    lines.append("PSD peak change from lowest to highest current (thesis: up to +70 %):")
    for t in result["trend"]:
        lines.append(f"  {t['frequency_hz']:g} Hz: peak {t['peak_psd_change_pct']:+.0f} %, rms "
                     f"{t['rms_change_pct']:+.0f} %, largest peak at {t['current_of_largest_peak_a']:g} A")
    lines += [f"warning: {w}" for w in result["warnings"]]
    if args.plot:
        plot_rig_psd(study, args.plot)
        result["plot"] = args.plot
        lines.append(f"wrote {args.plot}")
    emit(args, result, "\n".join(lines))
    return result


def run_rsm(args) -> dict:
    import math

    from truckride._validate import choice, in_range
    from truckride.cli._common import emit
    from truckride.errors import InputError
    from truckride.rig import rsm
    from truckride.rig.study import plot_rsm

    choice("rsm source", args.source, ("simulate", "thesis-table"))
    in_range("alpha-in", args.alpha_in, 0.0, 1.0, closed=False)
    if args.source == "thesis-table":
        data = rsm.thesis_table_5_9()
    else:
        data = rsm.simulate_design(rsm.face_centred_ccd(4))
    fit = rsm.forward_selection(data, power=args.power, alpha_in=args.alpha_in)
    if not all(math.isfinite(v) for v in (fit.stats["r2"], *fit.anova["sum_sq"])):
        raise InputError(f"--power {args.power:g}: the transformed responses give no finite fit (ANOVA or R² not "
                         "finite); use a power near 1 (thesis: 0.25)")
    opt = rsm.optimise_surface(fit, seed=args.seed)
    result = {"source": args.source, "fit": fit.to_dict(), "optimum": opt.to_dict(),
              "thesis_optimum": rsm.THESIS_OPTIMUM,
              "thesis_optimum_predicted": float(fit.predict([[rsm.THESIS_OPTIMUM[f.name] for f in fit.factors]])[0]),
              "responses": data["max_acc"].tolist()}
    an = fit.anova
    lines = [f"RSM ({args.source}), response max sprung acceleration" + (f"^{args.power:g}" if args.power != 1 else ""),
             f"forward selection (alpha-in {args.alpha_in:g}): {' + '.join(fit.terms) or 'mean only'}",
             f"{'source':<12} {'SS':>10} {'df':>3} {'MS':>10} {'F':>8} {'p':>8}"]
    for name, r in an.iterrows():
        lines.append(f"{name:<12} {r.sum_sq:10.4g} {int(r.df):3d} {r.mean_sq:10.4g} {r.F:8.3g} {r.p:8.3g}")
    s = fit.stats
    lines.append(f"R² {s['r2']:.4f}, adj {s['r2_adj']:.4f}, pred {s['r2_pred']:.4f}, adeq precision {s['adeq_precision']:.3g}")
    lines.append("optimum: " + ", ".join(f"{k} = {v:.4g}" for k, v in opt.actual.items())
                 + f" -> {opt.predicted:.4g} m/s² (desirability {opt.desirability:.2f})"
                 + (f"; not in model (any level): {', '.join(opt.inactive)}" if opt.inactive else ""))
    lines.append("thesis optimum: ks 633851 N/m, I 0.21 A, kt 3.126e6 N/m, P 69.58 psi -> 0.4703 m/s²; "
                 f"this model predicts {result['thesis_optimum_predicted']:.4g} m/s² there")
    if args.plot:
        src = ("thesis Table 5.9" if args.source == "thesis-table"
               else "rig model 'rsm_truck', 1 Hz 0.08 m sine")
        plot_rsm(fit, data, args.plot, source=src)
        result["plot"] = args.plot
        lines.append(f"wrote {args.plot}")
    emit(args, result, "\n".join(lines))
    return result
