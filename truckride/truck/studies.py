"""Convergence and stability studies that choose the frame's segment count, integrator and step.

* :func:`segment_convergence` — frame mode errors and MAC against the analytic beam vs ``n``.
* :func:`max_stable_timestep` — the largest step for which the linearised one-step map of the
  bare frame (``mjd_transitionFD``, :func:`truckride.truck.timestep.spectral_radius`) has spectral
  radius ≤ 1, found by bisection.  This is the
  exact linear stability limit of MuJoCo's integrator on this model, not an estimate from
  ``2/ω_max``.

``benchmarks/study_frame.py`` prints both tables; the results are recorded in
``assets/truck_mjcf/README.md``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

# the one-step map's eigenvalues are the time-step choice's (truckride.truck.timestep owns them)
from truckride.truck.timestep import linear_truck, one_step_eigenvalues, spectral_radius

__all__ = ["structural_damping_for_ratio", "segment_convergence", "spectral_radius", "one_step_eigenvalues", "max_stable_timestep",
           "truck_spectral_radius", "timestep_accuracy"]


def structural_damping_for_ratio(frame, zeta1: float) -> float:
    """μ_I [Pa·s] that gives damping ratio ``zeta1`` on the first bending mode: μ_I = 2 ζ₁ E / ω₁."""
    from truckride.flex_chassis import BeamProperties, euler_bernoulli_modes

    beam = BeamProperties(length=frame.length, EI=frame.EI, mass_per_length=frame.mass_per_length)
    w1 = euler_bernoulli_modes(beam, 1).omega[2]
    return 2.0 * zeta1 * frame.youngs_modulus / w1


def segment_convergence(frame, counts=(4, 6, 8, 10, 12, 16, 20), scheme: str = "equal") -> list[dict]:
    """Frame mode errors against the analytic beam for each segment count."""
    from truckride.truck.frame_modes import compare_frame_modes

    rows = []
    for n in counts:
        c = compare_frame_modes(frame, n, scheme)
        rows.append({
            "n": n, "scheme": scheme, "bend_error": c.bend_error, "bend_mac": c.bend_mac,
            "twist_error": c.twist_error, "twist_mac": c.twist_mac, "omega_max": c.omega_max,
        })
    return rows


def max_stable_timestep(frame, n: int, integrator: str = "implicitfast", zeta1: float = 0.0,
                        lo: float = 1e-5, hi: float = 5e-3, rtol: float = 0.02, scheme: str = "equal") -> float:
    """Largest stable step [s] of the bare free-free frame (bisection on the spectral radius).

    Parameters
    ----------
    frame : truckride.params.FrameParams
    n : int
        Segment count.
    integrator : {"euler", "implicitfast", "implicit", "rk4", "discrete"}
    zeta1 : float
        Structural damping as the damping ratio of the first bending mode (sets μ_I).
    """
    from truckride.truck.frame_modes import build_bare_frame

    fr = dataclasses.replace(frame, structural_damping=structural_damping_for_ratio(frame, zeta1) if zeta1 else 0.0)
    bf = build_bare_frame(fr, n, scheme, integrator=integrator)
    m, d = bf.model, bf.data
    tol = 1e-9  # rigid-body modes sit at radius 1 up to round-off
    if spectral_radius(m, d, hi) <= 1 + tol:
        return hi
    if spectral_radius(m, d, lo) > 1 + tol:
        return 0.0
    while hi / lo > 1 + rtol:
        mid = np.sqrt(lo * hi)
        if spectral_radius(m, d, mid) <= 1 + tol:
            lo = mid
        else:
            hi = mid
    return float(lo)


def truck_spectral_radius(params, timestep: float, integrator: str | None = None, n_segments: int | None = None) -> float:
    """Spectral radius of the full truck's one-step map at static equilibrium (flat road, leaf friction off)."""
    from truckride.truck.options import BuildOptions

    kw = {}
    if integrator:
        kw["integrator"] = integrator
    if n_segments:
        kw["n_segments"] = n_segments
    m, d = linear_truck(params, BuildOptions(**kw))
    return spectral_radius(m, d, timestep)


def timestep_accuracy(params, road, speed: float, duration: float, timesteps=(5e-4, 2.5e-4),
                      channels=("seat_acc_z", "driver_head_acc_z", "cab_floor_acc_z", "frame_mid_acc_z"),
                      run_in: float = 1.0) -> dict:
    """Wk/Wd-free check of the step: RMS of each channel after ``run_in`` per time step."""
    from truckride.truck.options import BuildOptions
    from truckride.truck.simulate import TruckSimulation

    out = {}
    for h in timesteps:
        sim = TruckSimulation(params, road, speed=speed, duration=duration, options=BuildOptions(timestep=h))
        s = sim.run().after(run_in)
        out[h] = {c: float(np.sqrt(np.mean((s[c] - s[c].mean()) ** 2))) for c in channels}
    return out
