"""Group ``pitch_plane``: the MuJoCo truck on a single-track road vs the pitch-plane modal model.

Both models are driven by *the same road, sample for sample*: the MuJoCo truck
(:class:`truckride.truck.simulate.TruckSimulation`) runs over a heightfield whose left and right
tracks are equal (``coherence="single"``), and the road heights its tire road-followers read under
the front and rear hubs (channels ``road_<axle>_L``) become the displacement inputs of the
pitch-plane model (:func:`truckride.modal.build_pitch_plane` as built: ``carried=True,
fore_aft="servo"`` — items, cab, seat, driver and axles at the heights the MuJoCo builder carries
them, the truck's surge on its speed servo —, leaf friction by statistical linearisation,
:func:`truckride.modal.spectral.equivalent_friction`; exact ZOH), the velocity inputs their
derivative.  Both start at rest in static equilibrium on that road, so the linear model's
inputs are the road heights minus their values at t = 0.  Compared: ISO 2631-1 ``Wk`` weighted
r.m.s. of the vertical acceleration at the seat pan, the driver's head, the cab floor and the
frame over the front axle, at mid-frame and over the rear axle; the frequency of the largest
peak of each Welch PSD; PSD overlays (MuJoCo Welch, modal Welch, modal spectral from the ISO 8608
PSD).

Two variants, same tolerances:

* **matched physics** — the parameter set with the modelling features the linear model cannot
  have switched off in both: leaf-spring friction 0 (MuJoCo's tendon ``frictionloss``; the
  linearisation leaves constraint forces out), the seat linear (:func:`linear_seat`) and the
  lumped items on the frame's neutral axis
  (z = 0; the modal model has no m·z² rotary inertia of items above the axis, see the
  ``frame_modes`` group).  This checks the simulators against each other.
* **as built** — the parameter set as the user gets it: leaf friction (linearised in the modal
  model), items above the neutral axis (m·z² and the surge coupling in the modal model).  What
  differences remain are reported; the tolerance is not widened.  The seat only is not as built:
  both variants take the frictionless, stop-less linear seat (:func:`linear_seat`), the seat the
  modal model has (the seat's Coulomb friction and end-stops are not linearised there); the seat hardware is judged in the ``realism`` group and ``tests/truck/test_truck_seat.py``.

Tolerances (a priori): 5 % on a_w at seat, head and cab floor (isolated from the frame's
bending modes by cab mounts and seat; what remains is MuJoCo's 3-D roll coupling of the offset
seat, the accelerometer tilt and the frame discretisation); 10 % at the frame points (the
default N = 10 leaves −0.4/−2/−6 % on the loaded frame's bending modes 1–3, and the response near
a lightly damped mode follows its frequency); PSD peak frequency within one Welch bin or 5 %.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from truckride.validate._util import plt
from truckride.validate.core import check

__all__ = ["matched_params", "linear_seat", "POINTS", "compare_ride", "plot_ride_comparison", "mujoco_road_inputs"]

#: (MuJoCo channel, modal output, label, tolerance on a_w)
POINTS = (
    ("seat_acc_z", "seat_acc", "seat pan", 0.05),
    ("driver_head_acc_z", "driver_head_acc", "driver head", 0.05),
    ("cab_floor_acc_z", "cab_floor_acc", "cab floor", 0.05),
    ("frame_front_acc_z", "frame_front_acc", "frame over front axle", 0.10),
    ("frame_mid_acc_z", "frame_mid_acc", "mid-frame", 0.10),
    ("frame_rear_acc_z", "frame_rear_acc", "frame over rear axle", 0.10),
)
N_MODES = 6  #: flexible frame modes of the modal model (up to ~40 Hz for the realistic truck)
WELCH_SEG_S = 5.0  #: Welch segment [s]: 0.2 Hz bins


def linear_seat(params):
    """``params`` with the seat the modal model has: friction 0, no end-stops (a linear spring-damper)."""
    return dataclasses.replace(params, seat=dataclasses.replace(params.seat, friction_force=0.0, stop_rate=0.0))


def matched_params(params, *, friction: bool = False):
    """``params`` with what the linear model cannot represent removed (see the module notes); the
    seat is always the linear one (``friction`` is the leaves')."""
    params = linear_seat(params)
    axles = params.axles
    if not friction:
        axles = tuple(dataclasses.replace(a, suspension=dataclasses.replace(a.suspension, friction_force=0.0))
                      for a in params.axles)
    lumped = tuple(dataclasses.replace(lm, z=0.0) for lm in params.lumped)
    return dataclasses.replace(params, axles=axles, lumped=lumped, name=f"{params.name}-matched")


def mujoco_road_inputs(model, s) -> np.ndarray:
    """The modal model's road inputs (height and its rate per axle, :data:`model.meta["axles"]`
    order) from a MuJoCo run's own left-track road under each axle (``road_<axle>_L``), from its
    start: both models then ride the same road [m, m/s]."""
    U = np.zeros((s.t.size, len(model.inputs)))
    for i, ax in enumerate(model.meta["axles"]):
        z = s[f"road_{ax}_L"] - s[f"road_{ax}_L"][0]
        U[:, 2 * i] = z
        U[:, 2 * i + 1] = np.gradient(z, 1.0 / s.fs)
    return U


def compare_ride(params, road_class: str, speed: float, duration: float, *, seed: int = 1,
                 n_modes: int = N_MODES, t_settle: float = 2.0) -> dict:
    """Drive both models over one single-track road; a_w, PSDs and PSD peaks at :data:`POINTS`.

    Parameters
    ----------
    params : truckride.params.VehicleParams
    road_class : str
        ISO 8608 class.
    speed : float
        [m/s].
    duration : float
        Simulated time [s]; the first ``t_settle`` s are left out of the statistics.

    Returns
    -------
    dict
        ``a_w`` {label: (mujoco, modal)} [m/s²], ``peak_hz`` {label: (mujoco, modal)}, ``psd``
        {label: (f, S_mujoco, S_modal, S_spectral)}, ``df`` (Welch bin [Hz]), inputs.
    """
    from scipy import signal

    from truckride.comfort import rms, weight
    from truckride.modal import build_pitch_plane, response_psd, simulate_zoh
    from truckride.modal.spectral import equivalent_friction
    from truckride.terrain import gd_n0, generate_road
    from truckride.truck.options import BuildOptions
    from truckride.truck.simulate import TruckSimulation

    road = generate_road(road_class, length=speed * duration + params.frame.length + 20.0, dx=0.05, seed=seed,
                         coherence="single")
    # no longitudinal tire forces: the pitch-plane model has no fore-aft road input (their share is
    # measured by benchmarks/study_enveloping.py); the tires follow the same (cam) road in both models
    sim = TruckSimulation(params, road, speed=speed, duration=duration, options=BuildOptions(tire_fx=False))
    s = sim.run()
    # the modal model as built (items, cab, seat, driver and axles at their heights) with the
    # leaves' Coulomb friction as statistically linearised damping on this road class and speed
    eq = equivalent_friction(build_pitch_plane(params, n_modes=n_modes, carried=True, fore_aft="servo"), speed,
                             road_class=road_class)
    model = eq.model
    fs = s.fs
    sm = simulate_zoh(model, s.t, mujoco_road_inputs(model, s), outputs=[p[1] for p in POINTS])
    k = s.t >= t_settle
    nper = int(WELCH_SEG_S * fs)
    out = {"a_w": {}, "peak_hz": {}, "psd": {}, "df": fs / nper, "speed_m_s": speed, "road_class": road_class,
           "duration_s": duration, "seed": seed, "params": params.name, "c_eq": dict(eq.c_eq)}
    for ch, o, label, _ in POINTS:
        x, y = s[ch][k], sm[o][k]
        out["a_w"][label] = (float(rms(weight(x, fs, "Wk"))), float(rms(weight(y, fs, "Wk"))))
        f, Sx = signal.welch(x, fs=fs, nperseg=nper)
        _, Sy = signal.welch(y, fs=fs, nperseg=nper)
        band = (f >= 0.5) & (f <= 20.0)
        out["peak_hz"][label] = (float(f[band][np.argmax(Sx[band])]), float(f[band][np.argmax(Sy[band])]))
        fb = f[band]
        Ss, _ = response_psd(model, fb, speed, gd_n0(road_class), outputs=[o])
        out["psd"][label] = (fb, Sx[band], Sy[band], Ss[:, 0])
    return out


def plot_ride_comparison(res: dict, title: str):
    """One panel per point: MuJoCo Welch PSD, modal Welch PSD (same road), modal spectral PSD."""
    fig, axs = plt().subplots(2, 3, figsize=(11, 6), sharex=True)
    for ax, (_, _, label, _) in zip(axs.ravel(), POINTS, strict=True):
        f, Sx, Sy, Ss = res["psd"][label]
        ax.semilogy(f, Sx, lw=1.2, label="MuJoCo truck")
        ax.semilogy(f, Sy, "--", lw=1.0, label="modal, same road")
        ax.semilogy(f, Ss, ":", lw=1.0, color="k", label="modal, spectral (ISO PSD)")
        a, b = res["a_w"][label]
        ax.set_title(f"{label}: a_w {a:.3f} / {b:.3f} m/s²", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
    for ax in axs[1]:
        ax.set_xlabel("frequency [Hz]")
    for ax in axs[:, 0]:
        ax.set_ylabel("vertical acc. PSD [(m/s²)²/Hz]")
    axs[0, 0].legend(fontsize=7)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return fig


def _rows(ctx, res: dict, variant: str, figs: list, notes: str = "") -> list:
    out = []
    tag = f"{variant}, class {res['road_class']}, {res['speed_m_s'] * 3.6:.0f} km/h, {res['duration_s']:g} s"
    for _, _, label, tol in POINTS:
        a, b = res["a_w"][label]
        e = a / b - 1
        out.append(ctx.result(f"{tag}: a_w {label} = {a:.3f} m/s²", 100 * e, f"|difference| <= {100 * tol:g} %",
                              f"pitch-plane modal model, same road: {b:.3f} m/s²", abs(e) <= tol, unit="%",
                              details={"mujoco": a, "modal": b}, figures=figs, notes=notes))
    worst, at = 0.0, ""
    for _, _, label, _ in POINTS:
        pa, pb = res["peak_hz"][label]
        lim = max(res["df"], 0.05 * pb)
        r = abs(pa - pb) / lim
        if r >= worst:
            worst, at = r, f"{label}: {pa:.2f} vs {pb:.2f} Hz"
    out.append(ctx.result(f"{tag}: PSD peak frequencies (0.5–20 Hz), worst difference ({at})", 100 * worst,
                          f"<= 100 % of max(one Welch bin {res['df']:.2f} Hz, 5 %)", "pitch-plane modal model, same road",
                          worst <= 1.0, unit="% of tol.", details={"peak_hz": res["peak_hz"]}, figures=figs))
    return out


@check("pitch_plane", "matched physics: MuJoCo truck vs pitch-plane modal model, single-track road", quick=True,
       kind="consistency")
def matched(ctx):
    """a_w and PSD peaks of the friction-free, axis-loaded MuJoCo truck vs the modal model."""
    from truckride.params import load_params

    p = matched_params(load_params("realistic"))
    cases = [("C", 80 / 3.6, 10.0)] if ctx.quick else [("C", 60 / 3.6, 30.0), ("C", 90 / 3.6, 30.0),
                                                       ("D", 60 / 3.6, 30.0)]
    out = []
    for cls, v, T in cases:
        res = compare_ride(p, cls, v, T, seed=3)
        fig = plot_ride_comparison(res, f"Matched physics (realistic truck, no leaf friction, items on the axis): "
                                        f"class {cls}, {v * 3.6:.0f} km/h, single track, seed 3")
        figs = ctx.figure(fig, f"pitch_plane_matched_{cls}_{v * 3.6:.0f}")
        out += _rows(ctx, res, "matched", figs, notes=_occupant_note(p).strip())
    return out


def _occupant_note(p) -> str:
    return " " + OCCUPANT_NOTE if p.driver.model == "occupant" else ""


#: why the seat pan of the truck with the multibody occupant reads below the modal model
OCCUPANT_NOTE = (
    "With the multibody occupant (the realistic set's driver) MuJoCo's seat pan reads 5–8 % below the modal "
    "model where the 7-DOF driver read 2.4–3.3 % below it (class C 60 km/h matched: −5.1 % at the chosen "
    "1 ms, −4.1 % at 0.25 ms; head −3.4 %, cab floor +0.3 %). About 1 % is the 1 ms step on the seat's "
    "light cushion between the occupant's buttock tissue and the foam (tests/truck/test_truck_timestep.py). "
    "The rest is not traced; candidates are the modal occupant's simplifications: its floor and wheel "
    "supports at the seat station (MuJoCo: under the feet and hands, which move with the cab's pitch) and no "
    "fore-aft input at the seat, so its sagittal joints are driven only by their coupling to the vertical "
    "motion.")


@check("pitch_plane", "as built: MuJoCo truck (leaf friction, items at height) vs pitch-plane modal model",
       kind="consistency")
def as_built(ctx):
    """The realistic truck as the user gets it vs the modal model; then friction alone."""
    from truckride.params import load_params

    p = linear_seat(load_params("realistic"))  # the modal model's seat (module notes)
    out = []
    res = compare_ride(p, "C", 80 / 3.6, 30.0, seed=3)
    figs = ctx.figure(plot_ride_comparison(res, "As built (realistic truck): class C, 80 km/h, single track, seed 3"),
                      "pitch_plane_as_built_C_80")
    c = res["c_eq"]
    out += _rows(ctx, res, "as built", figs, notes=(
        "The modal model as built: items, cab (CG 1.15 m above its mount-plane hinge), seat, driver and axles at "
        "the heights the MuJoCo builder carries them (fore-aft inertia with the frame slope and cab pitch, "
        "weight at height), the truck's surge on the MuJoCo speed servo (M/0.05 s), and the leaves' Coulomb "
        "friction (2 kN front, 6 kN rear) as statistically linearised damping c_eq = sqrt(2/π)·F_f/σ_v at its "
        f"spectral fixed point on this class and speed (c_eq {c.get('front', 0):.0f} / {c.get('rear', 0):.0f} N·s/m; "
        "tested against the nonlinear F_f·tanh(v/v_ε) simulation to 2 %). Without these (items on the axis, no "
        "friction, cab J about its CG) the modal model reads seat −14.3 %, head −15.3 %, cab floor −25.6 %, frame front −43.5 %, mid −49.9 %, "
        "rear +25.3 %. What remains is not in the pitch-plane model: MuJoCo's N = 10 frame has loaded bending "
        "mode 2 −3.8 % low (frame_modes group: it moves the frame points' response), the offset seat "
        "(y = 0.5 m) and the side tank (y = 0.65 m) couple roll and torsion, the SAE leaf's axle wind-up; and "
        "the Gaussian assumption of the friction linearisation." + _occupant_note(p)))
    res = compare_ride(matched_params(p, friction=True), "C", 80 / 3.6, 30.0, seed=3)
    figs = ctx.figure(plot_ride_comparison(res, "Friction only (items on the axis, leaf friction on): class C, 80 km/h"),
                      "pitch_plane_friction_C_80")
    out += _rows(ctx, res, "friction only", figs, notes=(
        "Leaf friction is the only difference from the matched case; the modal model has it as statistically "
        "linearised damping (fixed point of c_eq = sqrt(2/π)·F_f/σ_v on the spectral path)." + _occupant_note(p)))
    return out
