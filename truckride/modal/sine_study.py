"""Thesis chapter-2 sine-input study: frame response with and without structural damping.

Thesis §2.4.1–2.4.2 (Figs. 2.8–2.9): the pitch-plane frame model is driven for 20 s from rest
by a sine road of amplitude ``A = 0.01 m``, the road *velocity* being ``A ω sin(ωt)``
(eq. 2.39) at the front wheel and the same delayed at the rear (eq. 2.40 prints ``t + d/v``, a
lead; a rear wheel lags, so ``t − d/v`` is used). The thesis reports that structural damping
lowers the chassis vertical acceleration amplitude from 0.8 to 0.7 m/s² ("12–15 %") and the
pitch acceleration by 20 %.

Ambiguities resolved here (and said so in the report):

* "input frequency is taken 50 Hz" next to ``ω`` in eq. 2.39: a 50 Hz, 1 cm sine would mean
  ~990 m/s² of road acceleration, while the reported frame accelerations (< 1 m/s²) fit
  ``ω = 50 rad/s`` (7.96 Hz). The default is ``omega = 50 rad/s``; any value may be given.
* the speed (only the rear delay depends on it) is not given: default 60 km/h.
* "without structural damping" is μ_I = 0; "with" is the parameter set's μ_I (the thesis set
  reads the thesis' 0.1 as ζ = 10 % on the bare first bending mode, see ``thesis.toml``).

The study runs both time histories (exact ZOH, 20 s from rest as in the thesis) and the
steady-state amplitudes over a frequency sweep from the FRFs.
"""

from __future__ import annotations

import numpy as np

from truckride._validate import positive
from truckride.modal.pitch_plane import build_pitch_plane
from truckride.modal.response import axle_offsets, simulate_zoh
from truckride.range_checks import modal_range_outputs, modal_range_warnings

__all__ = ["sine_inputs", "sine_study", "plot_sine_study"]

OUTPUTS = ("frame_cg_acc", "frame_pitch_acc", "frame_mid_acc", "seat_acc")


def sine_inputs(model, t, amplitude: float, omega: float, speed: float) -> np.ndarray:
    """Input matrix of thesis eqs. 2.39–2.40: velocity ``Aω sin ω(t − τ_i)``, displacement its integral.

    The displacement ``A(1 − cos ω(t − τ_i))`` starts from 0 (the road rises from the static
    level); each axle's input starts when it reaches the start of the sine (``t ≥ τ_i``).
    """
    U = np.zeros((t.size, len(model.inputs)))
    for i, tau in enumerate(axle_offsets(model) / speed):
        tt = t - tau
        on = tt >= 0
        U[:, 2 * i] = np.where(on, amplitude * (1 - np.cos(omega * tt)), 0.0)
        U[:, 2 * i + 1] = np.where(on, amplitude * omega * np.sin(omega * tt), 0.0)
    return U


def sine_study(params="realistic", *, amplitude: float = 0.01, omega: float = 50.0, speed: float = 60 / 3.6,
               duration: float = 20.0, fs: float = 5000.0, n_modes: int = 3, f_sweep=None) -> dict:
    """Run the chapter-2 study; return amplitudes, reductions and the histories.

    Parameters
    ----------
    params : VehicleParams or str
    amplitude : float
        Road sine amplitude A [m] (thesis 0.01 m).
    omega : float
        Excitation [rad/s] (default 50, see the module notes).
    speed : float
        [m/s], sets the rear-wheel delay.
    duration, fs : float
        Simulated time [s] (thesis 20 s) and sampling rate [Hz]. The road is held constant over
        each sample (ZOH); the steps of the held road excite the stiff tire/seat modes and, seen
        at the samples, bias the amplitude by ≈ (f_exc/fs)²·const (3 % of the mid-frame
        acceleration at 1 kHz, 0.1 % at the default 5 kHz).

    Returns
    -------
    dict
        ``amplitude`` {case: {output: steady amplitude}} for case ``undamped``/``damped`` (from the
        last 5 s of the time history), ``reduction_percent`` {output: %}, ``frf_amplitude`` (the
        same from the FRF, exact steady state), ``sweep`` (frequencies, amplitudes per case and the
        reduction in %), ``sweep_max_reduction`` {output: {percent, frequency_hz}} (where structural
        damping helps most: near the bending resonances),
        ``signals`` {case: Signals} (with the tire forces and suspension deflections),
        ``warnings`` (:func:`truckride.range_checks.modal_range_warnings` of each case's whole
        run, ``"<case>: "`` before each line; empty when both stayed in range) and the inputs used.
    """
    A = positive("amplitude", amplitude, "m")
    w = positive("omega", omega, "rad/s")
    v = positive("speed", speed, "m/s")
    T = positive("duration", duration, "s")
    fs = positive("fs", fs, "Hz")
    if fs < 20 * w / (2 * np.pi):
        from truckride.errors import InputError

        raise InputError(f"fs must be >= 20 samples per excitation period ({20 * w / (2 * np.pi):g} Hz), got {fs:g}")
    t = np.arange(int(round(T * fs)) + 1) / fs
    f_sweep = np.geomspace(0.3, 100.0, 600) if f_sweep is None else np.asarray(f_sweep, float)
    out = {"inputs": {"amplitude_m": A, "omega_rad_s": w, "frequency_hz": w / (2 * np.pi), "speed_m_s": v,
                      "duration_s": T, "fs_hz": fs, "params": str(getattr(params, "name", params))},
           "amplitude": {}, "frf_amplitude": {}, "sweep": {"f": f_sweep}, "signals": {}, "warnings": []}
    for case, sd in (("undamped", False), ("damped", True)):
        m = build_pitch_plane(params, n_modes, structural_damping=sd, driver=True)
        U = sine_inputs(m, t, A, w, v)
        sig = simulate_zoh(m, t, U, outputs=[*OUTPUTS, *modal_range_outputs(m)], meta={"case": case})
        # the whole run: it starts from rest at static equilibrium and the sine is the study's input
        out["warnings"] += [f"{case}: {x}" for x in modal_range_warnings(sig, m)]
        tail = sig.after(T - 5.0)
        out["amplitude"][case] = {n: float(0.5 * (tail[n].max() - tail[n].min())) for n in OUTPUTS}
        out["signals"][case] = sig

        def steady(f, m=m):
            H = m.frf(f, outputs=list(OUTPUTS), inputs=[i for i in m.inputs if i.startswith("road_")])
            jw = 2j * np.pi * np.asarray(f)
            tot = sum((H[:, :, 2 * i] + jw[:, None] * H[:, :, 2 * i + 1]) * np.exp(-jw * tau)[:, None]
                      for i, tau in enumerate(axle_offsets(m) / v))
            return A * np.abs(tot)

        out["frf_amplitude"][case] = dict(zip(OUTPUTS, map(float, steady([w / (2 * np.pi)])[0]), strict=True))
        out["sweep"][case] = dict(zip(OUTPUTS, steady(f_sweep).T, strict=True))
    out["reduction_percent"] = {
        n: 100.0 * (1 - out["amplitude"]["damped"][n] / out["amplitude"]["undamped"][n]) for n in OUTPUTS
    }
    out["frf_reduction_percent"] = {
        n: 100.0 * (1 - out["frf_amplitude"]["damped"][n] / out["frf_amplitude"]["undamped"][n]) for n in OUTPUTS
    }
    red = {n: 100.0 * (1 - out["sweep"]["damped"][n] / out["sweep"]["undamped"][n]) for n in OUTPUTS}
    out["sweep"]["reduction_percent"] = red
    out["sweep_max_reduction"] = {
        n: {"percent": float(red[n].max()), "frequency_hz": float(f_sweep[int(np.argmax(red[n]))])} for n in OUTPUTS
    }
    out["thesis_claim"] = {"frame_cg_acc": "0.8 -> 0.7 m/s^2 (12-15 %)", "frame_pitch_acc": "20 %"}
    return out


def plot_sine_study(result: dict, path) -> None:
    """Figs. 2.8–2.9 analogues: vertical and pitch acceleration histories, and the sweep."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from truckride._io import save_figure

    inp = result["inputs"]
    fig, ax = plt.subplots(3, 1, figsize=(9, 9))
    for case, ls in (("undamped", "-"), ("damped", "--")):
        s = result["signals"][case]
        ax[0].plot(s.t, s["frame_cg_acc"], ls, lw=0.7, label=case)
        ax[1].plot(s.t, s["frame_pitch_acc"], ls, lw=0.7, label=case)
        ax[2].loglog(result["sweep"]["f"], result["sweep"][case]["frame_cg_acc"], ls, label=f"frame CG, {case}")
        ax[2].loglog(result["sweep"]["f"], result["sweep"][case]["frame_pitch_acc"], ls,
                     label=f"pitch [rad/s²], {case}")
    ax[0].set_ylabel("frame CG vertical acc. [m/s²]")
    ax[1].set_ylabel("frame pitch acc. [rad/s²]")
    ax[1].set_xlabel("time [s]")
    ax[0].set_xlabel("time [s]")
    ax[2].axvline(inp["frequency_hz"], color="k", lw=0.5)
    ax[2].set_xlabel("excitation frequency [Hz]")
    ax[2].set_ylabel("steady amplitude")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle(f"Sine road {inp['amplitude_m']} m, ω = {inp['omega_rad_s']:g} rad/s, "
                 f"{inp['speed_m_s'] * 3.6:.0f} km/h, params {inp['params']} (thesis Figs. 2.8–2.9)", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
