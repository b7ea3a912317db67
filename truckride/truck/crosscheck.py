"""Cross-check of the MuJoCo truck against the pitch-plane modal model (:mod:`truckride.modal`).

Both drive the same road from the same position (the MuJoCo front hub's start station) at the same
speed; the modal model follows the left track (give a single-track road, left = right, for a
like-for-like check).  Compared: the Wk-weighted a_w of corresponding channels after a run-in
(:func:`compare_with_modal`) and, in :func:`crosscheck_study`, their PSDs, for three
configurations of the same parameter set:

``as_is``
    the truck as built: inter-leaf friction, engine/payload/cab above the frame axis, the fuel
    tank and the driver off the centreline;
``no_friction``
    inter-leaf friction 0 and the linear seat: friction 0, no end-stops (the modal model is
    linear, its seat the linear spring-damper: the frictionless seat variant is the one it models);
``like_physics``
    :func:`pitch_plane_equivalent`: no friction, every lumped item on the frame's neutral axis
    and centreline, the driver on the centreline — the pitch-plane model's physics, the
    configuration in which the two models are expected to agree (the tested one).

Why ``like_physics`` and not a richer modal model: the two differences are not LTI-pitch-plane
effects.  Inter-leaf friction is amplitude dependent (an equivalent viscous rate
c_eq = 4 F_f / (π ω X) per harmonic of amplitude X, i.e. no single LTI value); an item's height
turns its weight and inertia into pitch–surge coupling with the frame's local slope, which needs
a fore-aft degree of freedom the vertical pitch-plane model does not have.  Which configuration
a real truck is closer to depends on how rigidly body and load are tied to the frame (a subframe
on flexible mounts decouples them).
"""

from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["PAIRS", "CASES", "pitch_plane_equivalent", "compare_with_modal", "crosscheck_study", "CrosscheckResult"]

#: (MuJoCo channel, modal output) pairs compared.
PAIRS = (("seat_acc_z", "seat_acc"), ("driver_head_acc_z", "driver_head_acc"), ("cab_floor_acc_z", "cab_floor_acc"),
         ("frame_front_acc_z", "frame_front_acc"), ("frame_mid_acc_z", "frame_mid_acc"),
         ("frame_rear_acc_z", "frame_rear_acc"), ("axle_front_acc_z", "front_axle_acc"),
         ("axle_rear_acc_z", "rear_axle_acc"))

CASES = ("as_is", "no_friction", "like_physics")


def pitch_plane_equivalent(params, options=None, *, friction: bool = False, items_on_axis: bool = True):
    """The parameter set and build options whose physics the pitch-plane model has.

    Returns ``(params, options)``: no longitudinal tire forces (``tire_fx`` off), inter-leaf
    friction 0 and the linear seat (friction 0, no end-stops; unless ``friction``), every lumped item at
    z = y = 0, the cab's centre of mass in its mount plane (the rail tops, where the MuJoCo cab's
    pitch and roll hinges sit: it then pitches about its centre of mass, as the classic
    pitch-plane cab does) and the driver's seat on the centreline (if ``items_on_axis``).
    """
    from truckride.truck.options import BuildOptions

    p = params
    if not friction:
        p = p.replace(axles=tuple(dataclasses.replace(a, suspension=dataclasses.replace(a.suspension, friction_force=0.0))
                                  for a in p.axles))
        p = p.replace(seat=dataclasses.replace(p.seat, friction_force=0.0, stop_rate=0.0))
    # no longitudinal tire forces: the vertical pitch-plane model has no fore-aft input (on class C
    # at 60 km/h they lift the frame's mid and rear vertical a_w by 45 / 37 % through the driven rear
    # axle's wind-up, the seat's by 1 %: benchmarks/study_enveloping.py)
    opt = dataclasses.replace(options or BuildOptions(), tire_fx=False)
    if items_on_axis:
        p = p.replace(lumped=tuple(dataclasses.replace(m, z=0.0, y=0.0) for m in p.lumped),
                      trailers=tuple(dataclasses.replace(t, lumped=tuple(dataclasses.replace(m, z=0.0, y=0.0)
                                                                         for m in t.lumped)) for t in p.trailers))
        if p.cab is not None:
            p = p.replace(cab=dataclasses.replace(p.cab, z=p.frame.rail_height / 2))
        if p.body is not None:  # the cargo body's centre of mass in its mount plane, as the cab's
            p = p.replace(body=dataclasses.replace(p.body, z=p.frame.rail_height / 2))
        opt = dataclasses.replace(opt, seat_y=0.0)
    return p, opt


def _run_pair(params, road, *, speed, duration, run_in, n_modes, options):
    """MuJoCo and modal signals over the same road and window (after the run-in), equal length."""
    from truckride.modal.pitch_plane import build_pitch_plane
    from truckride.modal.response import axle_offsets, road_inputs, simulate_zoh
    from truckride.terrain import to_heightfield, wheel_inputs
    from truckride.truck.simulate import TruckSimulation

    sim = TruckSimulation(params, to_heightfield(road, cell_y=0.25), speed=speed, duration=duration, options=options)
    s = sim.run()
    model = build_pitch_plane(params, n_modes=n_modes)
    wheel = wheel_inputs(road, speed, axle_offsets(model), s.fs, duration, x0=float(s["hub_front_L_x"][0]),
                         cams=model.meta.get("tandem_cams") if sim.tire_model == "cam" else None)
    sm = simulate_zoh(model, wheel.t, road_inputs(model, wheel, "left")).after(run_in)
    s = s.after(run_in)
    n = min(s.t.size, sm.t.size)
    return s, sm, n


def compare_with_modal(params, road, *, speed: float = 60 / 3.6, duration: float = 15.0, run_in: float = 2.0,
                       n_modes: int = 6, options=None) -> dict[str, tuple[float, float]]:
    """a_w (Wk) [m/s²] of each pair in :data:`PAIRS`: ``{mujoco_channel: (mujoco, modal)}``.

    Parameters
    ----------
    params : truckride.params.VehicleParams
        Two axles named ``front`` and ``rear`` (the modal outputs' names).
    road : truckride.terrain.RoadProfile
    """
    from truckride.comfort import rms, weight

    s, sm, n = _run_pair(params, road, speed=speed, duration=duration, run_in=run_in, n_modes=n_modes, options=options)
    return {a: (float(rms(weight(s[a][:n], s.fs, "Wk"))), float(rms(weight(sm[b][:n], sm.fs, "Wk"))))
            for a, b in PAIRS}


@dataclasses.dataclass
class CrosscheckResult:
    """What :func:`crosscheck_study` measured.

    Attributes
    ----------
    a_w : dict case -> dict channel -> (mujoco, modal) [m/s²]
    psd : dict case -> dict channel -> (f [Hz], mujoco PSD, modal PSD) [(m/s²)²/Hz]
    files : list of Path
        Written files (empty without ``out_dir``).
    """

    a_w: dict
    psd: dict
    files: list

    def ratio(self, case: str, channel: str) -> float:
        """MuJoCo / modal a_w."""
        a, b = self.a_w[case][channel]
        return a / b

    def table(self) -> dict:
        """JSON-ready ``{case: {channel: {"mujoco", "modal", "ratio"}}}``."""
        return {c: {ch: {"mujoco": a, "modal": b, "ratio": a / b} for ch, (a, b) in t.items()}
                for c, t in self.a_w.items()}


def crosscheck_study(params, road, *, cases=CASES, speed: float = 60 / 3.6, duration: float = 15.0,
                     run_in: float = 2.0, n_modes: int = 6, out_dir=None, nperseg: int = 2048) -> CrosscheckResult:
    """a_w table and PSD overlays of the MuJoCo truck vs the pitch-plane model per configuration.

    Parameters
    ----------
    params : VehicleParams
    road : RoadProfile
        Single track (left = right) for a like-for-like comparison.
    cases : iterable of str
        Among :data:`CASES`.
    out_dir : path, optional
        Writes ``crosscheck_aw.json`` (the table), ``crosscheck_aw.csv`` (one row per case and
        channel: case index, channel index, MuJoCo, modal, ratio; indices into :data:`CASES`
        and :data:`PAIRS`) and ``crosscheck_psd.png`` (PSD overlays), each atomically.
    nperseg : int
        Welch segment length [samples] (2048 at 1 kHz: 0.5 Hz resolution).

    Returns
    -------
    CrosscheckResult
    """
    from pathlib import Path

    from scipy.signal import welch

    from truckride.comfort import rms, weight
    from truckride.errors import InputError

    bad = [c for c in cases if c not in CASES]
    if bad:
        raise InputError(f"unknown cross-check case {bad[0]!r}; allowed: {', '.join(CASES)}")
    a_w, psd = {}, {}
    for case in cases:
        if case == "as_is":
            p, opt = params, None
        else:
            p, opt = pitch_plane_equivalent(params, items_on_axis=(case == "like_physics"))
        s, sm, n = _run_pair(p, road, speed=speed, duration=duration, run_in=run_in, n_modes=n_modes, options=opt)
        a_w[case], psd[case] = {}, {}
        for a, b in PAIRS:
            x, y = s[a][:n], sm[b][:n]
            a_w[case][a] = (float(rms(weight(x, s.fs, "Wk"))), float(rms(weight(y, sm.fs, "Wk"))))
            f, px = welch(x, fs=s.fs, nperseg=min(nperseg, n))
            _, py = welch(y, fs=sm.fs, nperseg=min(nperseg, n))
            psd[case][a] = (f, px, py)
    res = CrosscheckResult(a_w=a_w, psd=psd, files=[])
    if out_dir is not None:
        from truckride._io import save_figure, write_csv_table, write_json

        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        res.files.append(write_json(out / "crosscheck_aw.json", {
            "speed_kmh": speed * 3.6, "duration_s": duration, "run_in_s": run_in, "modal_frame_modes": n_modes,
            "weighting": "Wk", "a_w_m_s2": res.table()}))
        rows = [(CASES.index(c), [a for a, _ in PAIRS].index(ch), m_, d_, m_ / d_)
                for c, t in a_w.items() for ch, (m_, d_) in t.items()]
        cols = list(zip(*rows, strict=True))
        res.files.append(write_csv_table(out / "crosscheck_aw.csv", ["case", "channel", "mujoco", "modal", "ratio"], cols))
        res.files.append(_plot_psd(res, out / "crosscheck_psd.png", save_figure))
    return res


def _plot_psd(res: CrosscheckResult, path, save_figure):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chans = [a for a, _ in PAIRS if a != "driver_head_acc_z"]
    fig, axes = plt.subplots(len(chans) // 2 + len(chans) % 2, 2, figsize=(11, 2.6 * ((len(chans) + 1) // 2)),
                             sharex=True)
    styles = {"as_is": ("C0", "-"), "no_friction": ("C2", ":"), "like_physics": ("C1", "-")}
    for ax, ch in zip(axes.ravel(), chans, strict=False):
        f = None
        for case, (f, px, _py) in ((c, res.psd[c][ch]) for c in res.psd):
            col, ls = styles[case]
            ax.semilogy(f, px, color=col, ls=ls, lw=0.9, label=f"MuJoCo {case.replace('_', ' ')}")
        case0 = next(iter(res.psd))
        ax.semilogy(f, res.psd[case0][ch][2], color="k", lw=0.9, ls="--", label="pitch-plane modal")
        ax.set_xlim(0.5, 30)
        band = (f >= 0.5) & (f <= 30)
        vals = np.concatenate([np.r_[res.psd[c][ch][1][band], res.psd[c][ch][2][band]] for c in res.psd])
        vals = vals[vals > 0]
        if vals.size:
            ax.set_ylim(vals.min() / 2, vals.max() * 2)  # the 0 Hz bin would stretch the axis
        ax.set_title(ch.replace("_acc_z", ""), fontsize=9)
        ax.grid(True, which="both", alpha=0.25)
    for ax in axes.ravel()[len(chans):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("frequency [Hz]")
    for ax in axes[:, 0]:
        ax.set_ylabel("PSD [(m/s²)²/Hz]")
    axes.ravel()[0].legend(fontsize=7)
    fig.suptitle("MuJoCo truck vs pitch-plane modal model: vertical acceleration PSDs (single-track road)")
    p = save_figure(fig, path)
    plt.close(fig)
    return p
