"""``truckride learn``: train the linear semi-active policy by CMA-ES and compare it on held-out roads.

Examples::

    truckride learn --out out/learn                      # default budget (400 evaluations: 50 generations, ~1 min each)
    truckride learn --out out/learn --budget 80 --workers 2 --no-compare
    truckride learn --out out/learn --compare-only out/learn/policy.json

Writes ``policy.json`` (plain numbers: :class:`truckride.control.linear_policy.LinearPolicy`), ``history.json``
(per generation: roads, scores, the CMA-ES mean and step size) and, unless ``--no-compare``,
``comparison.json`` (learned vs passive, skyhook, SH-ADD, clipped LQR and the hybrids on held-out
roads of classes B, C, D at 50 and 80 km/h).
"""

from __future__ import annotations

from truckride.cli._common import add_params_flags, emit, positive_int, seed

__all__ = ["register", "run"]


def register(subparsers) -> None:
    p = subparsers.add_parser("learn", help="learn a semi-active policy (CMA-ES, linear in the ECU sensors)",
                              description="Train the linear semi-active policy (truckride.control.linear_policy) by CMA-ES on "
                              "random ISO 8608 roads with the batch engine, save it as JSON and compare it with the "
                              "thesis laws on held-out roads.")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for policy.json, history.json, comparison.json")
    p.add_argument("--budget", type=positive_int, default=None,
                   help="candidate evaluations (default 400: 50 generations of 8, each on 2 random roads)")
    p.add_argument("--workers", type=positive_int, default=2, help="threads of the batch engine (default 2)")
    add_params_flags(p)  # --params NAME|FILE and --set PATH=VALUE
    p.add_argument("--seed", type=seed, default=1, help="seed of CMA-ES and of the training roads (0 to 2^32 - 1; default 1)")
    p.add_argument("--no-compare", action="store_true", help="skip the held-out comparison")
    p.add_argument("--compare-only", metavar="POLICY.json", help="no training: compare this policy file")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=run)


def run(args) -> dict:
    from truckride.cli._common import vehicle_params
    from truckride.control.linear_policy import LinearPolicy
    from truckride.env.learn import TRAIN_DEFAULTS, _check_out, compare, train
    from truckride.errors import InputError

    out = _check_out(args.out)  # nothing is created before the first result is written
    params = vehicle_params(args)
    quiet = getattr(args, "json", False)
    say = None if quiet else (lambda s: print(s, flush=True))
    result = {}
    if args.compare_only:
        policy = args.compare_only
        LinearPolicy.load(policy, axles=[a.name for a in params.axles])  # fail before any work
    else:
        budget = TRAIN_DEFAULTS["budget"] if args.budget is None else args.budget
        if budget < TRAIN_DEFAULTS["popsize"]:
            raise InputError(f"--budget must be >= {TRAIN_DEFAULTS['popsize']} (one generation), got {budget}")
        result["training"] = train(out, params=params, workers=args.workers, progress=say, budget=budget,
                                   seed=args.seed)
        policy = out / "policy.json"
    lines = [f"policy {policy}"]
    if not args.no_compare:
        import json

        cmp = compare(policy, params=params, progress=say)
        out.mkdir(parents=True, exist_ok=True)
        (out / "comparison.json").write_text(json.dumps(cmp, indent=1))
        plot_comparison(cmp, out / "comparison.png")
        result["comparison"] = cmp["mean"]
        lines.append("held-out roads (mean over runs): seat a_w x, y, z, a_v [m/s^2], a_v/passive, tire DLC, travel [mm]")
        for n, m in sorted(cmp["mean"].items(), key=lambda kv: kv[1]["a_v"]):
            lines.append(f"  {n:11s} {m['a_w_x']:.3f} {m['a_w_y']:.3f} {m['a_w_z']:.3f}  a_v {m['a_v']:.3f}  "
                         f"ratio {m['a_v_ratio']:.3f}  DLC {m['tire_dlc']:.4f}  travel {1e3 * m['travel_rms_m']:.2f}")
    emit(args, result, "\n".join(lines))
    return result


def plot_comparison(cmp: dict, path) -> None:
    """Bar chart of the held-out comparison: seat a_v / passive per road and its mean, tire DLC and
    travel relative to passive, one group per controller (sorted by mean a_v)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from truckride._io import save_figure

    mean = cmp["mean"]
    names = sorted(mean, key=lambda n: mean[n]["a_v"])
    base = mean["passive"]
    fig, axs = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
    y = np.arange(len(names))
    for ax, (key, label) in zip(axs, (("a_v", "seat a_v"), ("tire_dlc", "tire dynamic load coefficient"),
                                       ("travel_rms_m", "r.m.s. suspension travel")), strict=True):
        vals = [mean[n][key] / base[key] for n in names]
        ax.barh(y, vals, color=["C3" if n == "learned" else "C0" for n in names])
        if key == "a_v":  # the spread over the held-out roads
            for i, n in enumerate(names):
                pts = [r["a_v_ratio"] for r in cmp["rows"] if r["controller"] == n]
                ax.plot(pts, [i] * len(pts), "k.", ms=4)
        ax.axvline(1.0, color="k", lw=0.8)
        ax.set_xlabel(f"{label} / passive")
        ax.grid(True, axis="x", alpha=0.3)
    axs[0].set_yticks(y, names)
    fig.suptitle("held-out ISO 8608 roads: learned linear policy vs the thesis laws (bars: mean; dots: each road)",
                 fontsize=9)
    save_figure(fig, path)
    plt.close(fig)
