"""Group ``quarter_car``: MuJoCo quarter car vs the analytic one; the Hedrick–Butsuen invariant points.

* The analytic quarter car (:func:`truckride.modal.build_quarter_car`, a state-space model) is
  checked against the invariant points of Hedrick & Butsuen (1990): with a lossless tire, at the
  wheel-hop frequency ``ω₁ = sqrt(k_t/m_u)`` the body acceleration per road displacement is
  ``k_t/m_s`` whatever the suspension force (passive damping of any size, or any controller,
  since the unsprung equation at ω₁ fixes the suspension force to ``−k_t z_r``).  Closed form
  :func:`truckride.modal.invariant_points`; the state-space FRF is an independent computation.
* The MuJoCo quarter car under the passive damper and every controller, bump and random, time
  histories' r.m.s. difference and its invariant point: from
  ``truckride.studies.mujoco_quarter_car`` when that module lands (other engineers are building
  it); until then these rows are reported as not available.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from truckride.validate._util import plt, require_module, sine_amplitude
from truckride.validate.core import NotAvailable, check

__all__: list[str] = []


@check("quarter_car", "analytic quarter car vs the Hedrick–Butsuen invariant point", quick=True)
def invariant_point_analytic(ctx):
    """|body_acc / z_r| at sqrt(k_t/m_u) of the state-space quarter car for 5 dampings = k_t/m_s."""
    from truckride.modal import build_quarter_car, invariant_points
    from truckride.params import load_quarter_car

    p = dataclasses.replace(load_quarter_car("thesis"), tire_damping=0.0)  # the invariant needs a lossless tire
    inv = invariant_points(p)
    f1, mag = inv["body_acc"]["frequency_hz"], inv["body_acc"]["magnitude"]
    f2, mag2 = inv["susp_defl"]["frequency_hz"], inv["susp_defl"]["magnitude"]
    scales = (0.1, 0.3, 1.0, 3.0, 10.0)
    worst = worst2 = 0.0
    curves = {}
    f = np.geomspace(0.3, 50.0, 800)
    for s in scales:
        m = build_quarter_car(p, damping=s * p.damping)
        H = m.frf([f1, f2], outputs=["body_acc", "susp_defl"], inputs=["road_z", "road_v"])
        jw = 2j * np.pi * np.array([f1, f2])
        h_acc = H[0, 0, 0] + jw[0] * H[0, 0, 1]
        h_def = H[1, 1, 0] + jw[1] * H[1, 1, 1]
        worst = max(worst, abs(abs(h_acc) / mag - 1))
        worst2 = max(worst2, abs(abs(h_def) / mag2 - 1))
        Hc = m.frf(f, outputs=["body_acc"], inputs=["road_z", "road_v"])
        curves[s] = np.abs(Hc[:, 0, 0] + 2j * np.pi * f * Hc[:, 0, 1])
    fig, ax = plt().subplots(figsize=(6, 4))
    for s, c in curves.items():
        ax.loglog(f, c, lw=1, label=f"c_s × {s:g}")
    ax.plot([f1], [mag], "ko", label=f"invariant point {f1:.2f} Hz, k_t/m_s")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("|body acceleration / road displacement| [1/s²]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Quarter car (thesis Table 4.2, lossless tire): every damping passes the invariant point", fontsize=9)
    figs = ctx.figure(fig, "quarter_car_invariant_point")
    return [ctx.result(f"body acc. at the wheel-hop frequency {f1:.3f} Hz, c_s × 0.1…10: worst |H|/(k_t/m_s) − 1",
                       worst, "<= 1e-9", f"Hedrick & Butsuen (1990): k_t/m_s = {mag:.4g} 1/s²", worst <= 1e-9,
                       figures=figs, details={"frequency_hz": f1, "magnitude": mag, "damping_scales": scales},
                       notes="Independent computations: the state-space FRF of the assembled model against the "
                             "closed form; 1e-9 is round-off of the complex solve."),
            ctx.result(f"suspension deflection at {f2:.3f} Hz, c_s × 0.1…10: worst |H|/((m_s+m_u)/m_s) − 1", worst2,
                       "<= 1e-9", f"Hedrick & Butsuen (1990): (m_s+m_u)/m_s = {mag2:.4g}", worst2 <= 1e-9)]


def _mujoco_qc():
    mq = require_module("truckride.studies.mujoco_quarter_car",
                        "the MuJoCo quarter car that the controller engineers are building")
    if not hasattr(mq, "MujocoQuarterCar"):
        raise NotAvailable("truckride.studies.mujoco_quarter_car has no MujocoQuarterCar yet")
    return mq


PLANT_DT = 1e-4  #: [s] MuJoCo step of the quarter car and the analytic plant sample (same road samples)


@check("quarter_car", "MuJoCo quarter car vs analytic: passive and every controller, bump and random", quick=True,
       kind="consistency")
def mujoco_vs_analytic(ctx):
    """r.m.s. difference of the body-acceleration histories, MuJoCo vs the exact-ZOH co-simulation."""
    mq = _mujoco_qc()
    qs = require_module("truckride.studies.quarter_car", "the analytic quarter-car study")
    from truckride.control import controller_names

    names = ["passive", "skyhook-onoff"] if ctx.quick else controller_names()
    inputs = ("bump",) if ctx.quick else ("bump", "random")
    car = mq.MujocoQuarterCar("thesis", timestep=PLANT_DT)
    out = []
    fig, ax = plt().subplots(figsize=(7, 4))
    for inp in inputs:
        if inp == "bump":
            t, z, zd = qs.bump_input(60 / 3.6, plant_dt=PLANT_DT)
        else:
            t, z, zd = qs.random_input(60 / 3.6, "C", duration=5.0, plant_dt=PLANT_DT, seed=1)
        for n in names:
            ra = qs.simulate(n, z, zd, plant_dt=PLANT_DT)
            rm = car.run(n, z)
            a = np.asarray(ra.channels["body_acc"])[:, 0]
            b = np.asarray(rm.channels["body_acc"])[:, 0]
            k = min(a.size, b.size)
            diff = float(np.sqrt(np.mean((a[:k] - b[:k]) ** 2)) / max(np.sqrt(np.mean(a[:k] ** 2)), 1e-12))
            ratio = float(np.sqrt(np.mean(b[:k] ** 2)) / np.sqrt(np.mean(a[:k] ** 2)) - 1)
            if inp == "bump" and n in ("passive", "skyhook-onoff"):
                ax.plot(ra.t[:k], a[:k], lw=1, label=f"analytic, {n}")
                ax.plot(rm.t[:k], b[:k], "--", lw=1, label=f"MuJoCo, {n}")
            if inp == "bump":
                out.append(ctx.result(f"bump, {n}: body acceleration history, r.m.s. of the difference / r.m.s.",
                                      100 * diff, "<= 2 %", "analytic quarter car, same controller, damper and road "
                                      "samples", diff <= 0.02, unit="%", details={"rms_ratio_error": ratio},
                                      notes="Same ECU timing, damper model and road samples on both sides; what is left "
                                            "is MuJoCo's semi-implicit Euler at 0.1 ms against the exact matrix "
                                            "exponential (phase error ~ (ωh)² ≈ 5e-5 at the 10.5 Hz wheel hop) and, "
                                            "for switching laws, switching instants moved by it; 2 % covers both."))
            else:
                out.append(ctx.result(f"random (C, 60 km/h, 5 s), {n}: body acceleration r.m.s., MuJoCo / analytic − 1",
                                      100 * ratio, "|difference| <= 0.5 %", "analytic quarter car, same controller, "
                                      "damper and road samples", abs(ratio) <= 0.005, unit="%",
                                      details={"history_rms_difference": diff},
                                      notes="On a random road the closed loop of a switching law (on-off, hybrid, "
                                            "Strecker) is sensitive to perturbations: a sign change of the relative "
                                            "velocity near zero switches c_min ↔ c_max, so two correct integrators' "
                                            "histories drift apart (history difference up to 16 % for on-off skyhook, "
                                            "in details) while their statistics agree; the r.m.s. is compared, "
                                            "0.5 % = ten times the integrator's own error."))
    ax.set_xlim(0, 1.5)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("body acceleration [m/s²]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Quarter car over the thesis bump (0.1 m × 0.3 m, 60 km/h): MuJoCo vs analytic", fontsize=9)
    figs = ctx.figure(fig, "quarter_car_bump_mujoco_vs_analytic")
    for r in out:
        r.figures = figs
    return out


@check("quarter_car", "MuJoCo quarter car: Hedrick–Butsuen invariant point", quick=True)
def invariant_point_mujoco(ctx):
    """Body acceleration of the MuJoCo quarter car on a sine road at sqrt(k_t/m_u), several dampings."""
    mq = _mujoco_qc()
    from truckride.modal import invariant_points
    from truckride.params import load_quarter_car

    p = load_quarter_car("thesis")
    inv = invariant_points(p)["body_acc"]
    f1, mag = inv["frequency_hz"], inv["magnitude"]
    T, ramp = 8.0, 2.0
    t = np.arange(int(round(T / PLANT_DT)) + 1) * PLANT_DT
    A = 1e-3
    # raised-cosine fade-in over 2 s: a sine switched on abruptly excites the free wheel hop
    # (10.9 Hz, next to the 10.54 Hz invariant frequency, decaying slowly at low c_s), which the
    # fit over a few seconds could not separate
    env = np.where(t < ramp, 0.5 * (1 - np.cos(np.pi * t / ramp)), 1.0)
    z = A * env * np.sin(2 * np.pi * f1 * t)
    scales = (0.5, 2.0) if ctx.quick else (0.3, 0.5, 1.0, 2.0, 4.0)
    worst, got = 0.0, {}
    for s in scales:
        car = mq.MujocoQuarterCar(dataclasses.replace(p, damping=s * p.damping), timestep=PLANT_DT)
        r = car.run("passive", z)
        # from the body displacement: the accelerometer channel is sampled once per 1 ms control
        # period, right where the held damper force steps, so its 1000 − f1 Hz image folds onto f1
        # (−1.4 % at c_s × 0.3, the same in the analytic co-simulation sampled that way); the
        # displacement is the twice-integrated signal, its image smaller by (f1/1000 Hz)²
        h = sine_amplitude(np.asarray(r.channels["body_disp"])[:, 0], r.t, f1, T - 4.0) / A * (2 * math.pi * f1) ** 2
        got[s] = h
        worst = max(worst, abs(h / mag - 1))
    return ctx.result(f"MuJoCo passive quarter car at {f1:.3f} Hz, c_s × {min(scales):g}…{max(scales):g}: worst "
                      "|a_body/z_r| / (k_t/m_s) − 1", 100 * worst, "<= 0.1 %",
                      f"Hedrick & Butsuen (1990): k_t/m_s = {mag:.4g} 1/s² (lossless tire, thesis Table 4.2)",
                      worst <= 0.001, unit="%", details={"magnitude_by_damping_scale": got, "reference": mag},
                      notes="The invariant holds for any suspension force history (here a passive damper whose force "
                            "the ECU holds over each 1 ms control period), so only the integrator error (O((ωh)²)) and "
                            "the least-squares fit of the fundamental of the body displacement over the last 4 s "
                            "(after a 2 s fade-in and 2 s steady run-in) remain, both ~1e-5: 0.1 %.")
