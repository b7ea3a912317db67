"""``truckride comfort``: ISO 2631-1 evaluation of acceleration columns in a CSV file.

The CSV has one header line. If its first column is named ``t`` or ``time`` (any case,
optionally ``time_s``/``t_s``) it is the time base [s]: it must be uniform, it sets the
sampling rate, and ``--fs``, if given, must agree with it within 0.1 % (a mismatch is an
error, not a silent choice). Without a time column ``--fs`` is required. Every other
column is an acceleration [m/s²] evaluated on its own; ``--axis`` gives one axis for all
columns or a comma-separated list, one per column.

A CSV written by truckride (``Signals.to_csv``) names its units in its header (``seat_acc_z [m/s^2]``; older files: a ``# units:`` comment line):
columns whose unit is not an acceleration (m/s², rad/s²), such as road displacements or forces,
are skipped and listed. ``--columns a,b,...`` chooses the columns; naming one that is not an
acceleration is an error.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from truckride.cli._common import add_output_flags, bounded_float, emit, positive_float
from truckride.errors import InputError

__all__ = ["register", "run", "load_acceleration_csv"]

_TIME_NAMES = {"t", "time", "time_s", "t_s", "t [s]", "time [s]"}
_FS_RTOL = 1e-3
#: units of an acceleration column (translational, rotational)
_ACC_UNITS = {"m/s^2", "m/s²", "m s^-2", "rad/s^2", "rad/s²"}
#: the largest |acceleration| evaluated [m/s², rad/s²]: 10^5 g is far beyond any vibration record, and
#: the metrics square it (r.m.s.) and raise it to the 4th power (VDV), which must stay finite
MAX_ABS_ACC = 1e6


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "comfort",
        help="ISO 2631-1 comfort metrics of acceleration columns in a CSV",
        description=__doc__.splitlines()[0].strip("`: "),
    )
    p.add_argument("csv", help="CSV with a header; optional first column t/time [s], then accelerations [m/s^2]")
    p.add_argument("--fs", type=positive_float, help="sampling rate [Hz]; required without a time column, checked against it otherwise")
    p.add_argument("--axis", default=None,
                   help="axis of every column (x, y, z, rx, ry, rz) or a comma list, one per column (default: the "
                   "column name's suffix, as in seat_acc_x, else z)")
    p.add_argument("--weighting", help="override the ISO 2631-1 weighting (Wk, Wd, Wf, Wc, We, Wj, Wb)")
    p.add_argument("--posture", default="seated", help="seated or standing (default seated)")
    p.add_argument("--location", default="seat", help="seat, backrest or feet (default seat)")
    p.add_argument("--tau", type=bounded_float("the running r.m.s. time constant", 0.0, 60.0, lo_open=True, unit="s"),
                   default=1.0, help="running r.m.s. time constant [s] (default 1, ISO 2631-1; at most 60 and at most "
                   "the record's length)")
    p.add_argument("--columns", metavar="A,B,...",
                   help="evaluate only these columns (default: every acceleration column)")
    add_output_flags(p)
    p.set_defaults(func=run)


def load_acceleration_csv(path, fs: float | None = None) -> tuple[float, dict[str, np.ndarray]]:
    """Read the CSV; return the sampling rate [Hz] and the acceleration columns by name."""
    from truckride._io import read_csv_table

    header, data = read_csv_table(path, min_rows=2, min_cols=1)
    if header[0].strip().lower() in _TIME_NAMES:
        if len(header) < 2:
            raise InputError(f"CSV file {str(path)!r} has a time column but no acceleration column")
        t = data[:, 0]
        dt = np.diff(t)
        if not np.all(dt > 0) or not np.allclose(dt, dt.mean(), rtol=1e-4, atol=0):
            raise InputError(f"time column {header[0]!r} of {str(path)!r} must be increasing and uniformly spaced")
        fs_t = 1.0 / float(dt.mean())
        if fs is not None and abs(fs - fs_t) > _FS_RTOL * fs_t:
            raise InputError(f"--fs {fs:g} Hz disagrees with the time column ({fs_t:.6g} Hz); give the right rate or omit --fs")
        cols = {h: data[:, j] for j, h in enumerate(header) if j > 0}
        return fs_t, cols
    if fs is None:
        raise InputError(f"CSV file {str(path)!r} has no time column (first header 't' or 'time'); give the sampling rate with --fs")
    return float(fs), {h: data[:, j] for j, h in enumerate(header)}


def _axes(spec: str | None, names: list[str]) -> dict[str, str]:
    if spec is None:
        return {n: next((a for a in ("rx", "ry", "rz", "x", "y", "z") if n.lower().endswith("_" + a)), "z")
                for n in names}
    parts = [s.strip() for s in spec.split(",") if s.strip()]
    if len(parts) == 1:
        parts = parts * len(names)
    if len(parts) != len(names):
        raise InputError(f"--axis lists {len(parts)} axes for {len(names)} acceleration columns ({', '.join(names)})")
    return dict(zip(names, parts, strict=True))


def select_columns(path, cols: dict, spec: str | None) -> tuple[dict, list[str]]:
    """The columns to evaluate (``--columns`` or every acceleration) and those skipped for their unit."""
    from truckride._io import read_csv_units

    units = read_csv_units(path)
    if spec is not None:
        names = [c.strip() for c in spec.split(",") if c.strip()]
        if not names:
            raise InputError("--columns must name at least one column")
        for n in names:
            if n not in cols:
                raise InputError(f"--columns: no column {n!r} in {str(path)!r}; allowed: {', '.join(cols)}")
            if n in units and units[n] not in _ACC_UNITS:
                raise InputError(f"--columns: column {n!r} is in {units[n]}, not an acceleration (m/s^2 or rad/s^2)")
        return {n: cols[n] for n in names}, []
    keep = {n: v for n, v in cols.items() if n not in units or units[n] in _ACC_UNITS}
    skipped = [f"{n} [{units[n]}]" for n in cols if n not in keep]
    if not keep:
        raise InputError(f"CSV file {str(path)!r} has no acceleration column (units m/s^2 or rad/s^2); "
                         f"its columns are {', '.join(skipped)}")
    return keep, skipped


def run(args):
    from truckride.comfort import evaluate, total_value

    fs, cols = load_acceleration_csv(args.csv, args.fs)
    cols, skipped = select_columns(args.csv, cols, args.columns)
    n = len(next(iter(cols.values())))
    if n / fs < 1.0:
        raise InputError(f"CSV file {str(args.csv)!r} holds {n / fs:.3g} s at {fs:g} Hz; ISO 2631-1 metrics need "
                         "at least 1 s")
    if args.tau > n / fs:
        raise InputError(f"--tau {args.tau:g} s is longer than the record ({n / fs:.3g} s); the running r.m.s. "
                         "(MTVV) needs tau <= the record's length")
    for name, a in cols.items():  # before any metric squares it: no overflow warnings, one line
        peak = float(np.max(np.abs(a)))
        if peak > MAX_ABS_ACC:
            raise InputError(f"column {name!r} of {str(args.csv)!r} holds |a| = {peak:.3g}; allowed: at most "
                             f"{MAX_ABS_ACC:g} m/s^2 (or rad/s^2) — is it an acceleration in SI units?")
    axes = _axes(args.axis, list(cols))
    reports = {
        name: evaluate(a, fs, axis=axes[name], weighting=args.weighting, posture=args.posture, location=args.location, tau=args.tau)
        for name, a in cols.items()
    }
    result = {"file": str(args.csv), "fs": fs, "columns": {n: r.to_dict() for n, r in reports.items()},
              "skipped_columns": skipped}
    text = [r.summary(n) for n, r in reports.items()]
    if skipped:
        text.append(f"skipped {len(skipped)} column(s) that are not accelerations: {', '.join(skipped[:6])}"
                    + (", ..." if len(skipped) > 6 else "") + " (choose with --columns)")
    by_axis = [r for r in reports.values() if r.axis in ("x", "y", "z")]
    if len({r.axis for r in by_axis}) == len(by_axis) >= 2:
        result["total_comfort"] = total_value(by_axis, purpose="comfort")
        text.append(f"vibration total value (comfort, k = 1): {result['total_comfort']:.4g} m/s^2")
        if all(r.k_health is not None for r in by_axis):
            result["total_health"] = total_value(by_axis, purpose="health")
            text.append(f"vibration total value (health, k = 1.4, 1.4, 1): {result['total_health']:.4g} m/s^2")
    if args.plot:
        _plot(args.plot, args.csv, reports)
        text.append(f"plot written to {args.plot}")
    emit(args, result, "\n".join(text))
    return result


def _plot(path, source, reports) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from truckride._io import save_figure
    from truckride.comfort.octave import plot_third_octave

    groups: dict[str, list] = {}
    for name, r in reports.items():
        if r.axis in ("x", "y", "z") and r.band_centres_hz:
            groups.setdefault(r.axis, []).append((name, r))
    if not groups:
        raise InputError("nothing to plot: no x, y or z column with a one-third-octave spectrum (record too short?)")
    fig, axs = plt.subplots(1, len(groups), figsize=(6.5 * len(groups), 4.5), squeeze=False)
    for ax, (axis, items) in zip(axs[0], groups.items(), strict=True):
        for i, (name, r) in enumerate(items):
            curves = (1.0, 2.5, 4.0, 8.0) if i == len(items) - 1 else ()
            plot_third_octave(ax, r.band_centres_hz, r.band_rms, axis, label=f"{name} (unweighted)", curves_h=curves)
        ax.set_title(f"{Path(source).name}: {axis}-axis, ISO 2631 (1978) reduced comfort boundaries", fontsize=9)
    try:
        save_figure(fig, path)
    finally:
        plt.close(fig)
