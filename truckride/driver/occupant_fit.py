"""Fit the occupant's rates to published seated biodynamic targets; ``python -m truckride.driver.occupant_fit``.

The fit runs on the linear twin (:mod:`truckride.driver.occupant_twin`) of the reference body
(:data:`~truckride.driver.occupant.REFERENCE_MASS`, :data:`~truckride.driver.occupant.REFERENCE_STATURE`,
male) in the ISO 5982 posture ``lap`` (no backrest, hands in the lap, feet on a footrest moving with
the seat), at the one-third-octave frequencies 0.5–20 Hz. Targets, weighted:

* ISO 5982:2001 mean vertical seat-to-head transmissibility (Annex C Table C.1 target function,
  :func:`truckride.driver.reference.iso5982_stht`; modulus and phase) — weight 1 on
  ln|T| − ln|T_ISO| and 0.5 on the phase difference [rad];
* the normalised vertical apparent mass of Fairley & Griffin (1989): their single-degree-of-freedom
  fit to 60 subjects' mean (5 Hz, ζ = 0.475; :func:`truckride.driver.reference.sdof_apparent_mass`)
  — weight 0.5 on the log modulus, 0.25 on the phase. This is a published fit of measured means,
  not the ISO 5982 apparent-mass range (which could not be obtained).

Only :data:`FREE` rates are fitted (log-parametrised, bounded to a factor :data:`SPAN` about the
start); the others stay the ESTIMATEs of :data:`~truckride.driver.occupant.REFERENCE_RATES`
(lateral, limb joints, floor shear: no vertical-axis target informs them). The optimiser is
``scipy.optimize.least_squares`` (trust-region reflective). Geometry (M, K_g and the elements'
coefficient vectors) does not depend on the rates, so the twin's matrices are assembled once and
only K_e and C are recombined per evaluation.

The result — fitted rates, residuals per frequency, the optimiser's report — is written to
``truckride/data/occupant_fit.json``; the rates are copied into
:data:`~truckride.driver.occupant.REFERENCE_RATES`, and ``tests/driver/test_occupant_fit.py``
checks that the two agree and that the file's residuals are what the twin gives.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

__all__ = ["FREE", "SPAN", "LIMITS", "WEIGHTS", "FIT_FILE", "reference_occupant", "fit_residuals", "fit", "main"]

#: elements whose (k, c) are fitted
FREE = ("pelvis_z", "pelvis_x", "pelvis_pitch", "thigh_seat", "lumbar_pitch", "lumbar_axial", "viscera",
        "neck_pitch", "foot_z", "hand_lap")
#: each fitted rate stays within [start / SPAN, start × SPAN]
SPAN = 20.0
#: hard limits [(k_lo, k_hi), (c_lo, c_hi)] where the free span would allow what a person or the
#: truck's integrator does not (ESTIMATEs): feet damping above 2 kN s/m (an explicit tendon damper:
#: c·h/m must stay small at the truck's 0.5 ms step); a trunk stiffer in bending than ~10 kN m/rad
#: (a rigid block) or softer than 400 N m/rad (its weight, ~110 N m/rad of negative stiffness,
#: would leave it a sub-hertz pendulum); a neck softer than 50 N m/rad (the head, ~7 N m/rad of
#: gravity, would nod at a fraction of a hertz) or with damping ratio below a few per cent; a
#: buttock shear damping below 0.5 kN s/m (the fore-aft mode would ring: no x target sees it)
LIMITS = {"foot_z": ((None, None), (None, 2.0e3)),
          "pelvis_x": ((None, None), (5.0e2, 3.0e3)),
          "lumbar_pitch": ((4.0e2, 1.0e4), (1.0e1, 5.0e2)),
          "neck_pitch": ((5.0e1, None), (2.0, None)),
          "thigh_seat": ((None, None), (5.0e1, None))}
#: least damping ratio of any mode of the fitted occupant (a soft bound): the vertical targets do
#: not see the fore-aft and pitch modes, and left free they ring (ζ ~ 0.05 at 1 Hz in fore-aft)
#: where seated people are well damped (Fairley & Griffin 1989: ζ = 0.475 for the vertical mode;
#: the 0.3 floor is an ESTIMATE)
MIN_DAMPING_RATIO = 0.3
#: weights of the residual groups (module docstring)
WEIGHTS = {"stht_log_modulus": 1.0, "stht_phase": 0.5, "am_log_modulus": 0.5, "am_phase": 0.25}
FIT_FILE = Path(__file__).resolve().parents[1] / "data" / "occupant_fit.json"


def reference_occupant(rates: dict | None = None):
    """The occupant the fit is made on: the reference body, posture ``lap``."""
    from truckride.driver.anthropometry import body_size
    from truckride.driver.occupant import (
        REFERENCE_MASS,
        REFERENCE_RATES,
        REFERENCE_STATURE,
        build_occupant,
    )

    size = body_size(body_mass=REFERENCE_MASS, stature=REFERENCE_STATURE, sex="male")
    return build_occupant(size, "lap", {**REFERENCE_RATES, **(rates or {})})


def _frf(occ, mats, rates, f):
    """Seat-to-head transmissibility and seat-pan apparent mass (z) for ``rates`` on fixed geometry."""
    from truckride.driver.occupant_twin import _element_axis_share, _site_jacobian

    ax = np.array([0.0, 0.0, 1.0])
    Ke = np.zeros_like(mats.M)
    C = np.zeros_like(mats.M)
    for e in occ.elements:
        k, c = rates.get(e.name, (e.k, e.c))
        Ke += k * np.outer(mats.a[e.name], mats.a[e.name])
        C += c * np.outer(mats.a[e.name], mats.a[e.name])
    K = Ke + mats.K_g
    b = mats.Mqu @ ax
    Jh = ax @ _site_jacobian(occ, mats, "head")
    seat = [(e.name, _element_axis_share(e, ax, occ)) for e in occ.elements if e.support == "seat"]
    T = np.empty(len(f), complex)
    A = np.empty(len(f), complex)
    for i, fi in enumerate(f):
        w = 2 * math.pi * fi
        q = np.linalg.solve(K + 1j * w * C - w**2 * mats.M, w**2 * b)
        T[i] = 1.0 + Jh @ q
        F = sum(-(rates.get(n, (occ.element(n).k, occ.element(n).c))[0]
                  + 1j * w * rates.get(n, (occ.element(n).k, occ.element(n).c))[1]) * (mats.a[n] @ q) * s
                for n, s in seat)
        A[i] = F / -(w**2)
    n = K.shape[0]
    Minv = np.linalg.inv(mats.M)
    lam = np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]]))
    return T, A, lam


def _targets(f):
    from truckride.driver.reference import iso5982_stht, sdof_apparent_mass

    return iso5982_stht(f), sdof_apparent_mass(f)


def _wrap(x):
    return (x + math.pi) % (2 * math.pi) - math.pi


def fit_residuals(T, A, f, static_mass: float) -> dict:
    """Residual groups (unweighted) of a model's T and A against the targets at ``f``."""
    Tt, At = _targets(f)
    An = A / static_mass
    return {"stht_log_modulus": np.log(np.abs(T)) - np.log(np.abs(Tt)),
            "stht_phase": _wrap(np.angle(T) - np.angle(Tt)),
            "am_log_modulus": np.log(np.abs(An)) - np.log(np.abs(At)),
            "am_phase": _wrap(np.angle(An) - np.angle(At))}


def fit(max_nfev: int = 400) -> dict:
    """Fit :data:`FREE` (module docstring); returns the fitted rates and the report."""
    import scipy.optimize

    from truckride.driver.occupant import static_support_loads
    from truckride.driver.occupant_twin import occupant_matrices
    from truckride.driver.reference import ISO5982_FREQUENCIES
    from truckride.units import GRAVITY

    f = np.asarray(ISO5982_FREQUENCIES, float)
    occ = reference_occupant()
    mats = occupant_matrices(occ)
    m_seat = static_support_loads(occ)["seat"] / GRAVITY
    x0 = np.log([v for n in FREE for v in (occ.element(n).k, occ.element(n).c)])
    lo, hi = x0 - math.log(SPAN), x0 + math.log(SPAN)
    for i, n in enumerate(FREE):
        for j, (a, b) in enumerate(LIMITS.get(n, ((None, None), (None, None)))):
            if a is not None:
                lo[2 * i + j] = max(lo[2 * i + j], math.log(a))
            if b is not None:
                hi[2 * i + j] = min(hi[2 * i + j], math.log(b))
    x0 = np.clip(x0, lo + 1e-9, hi - 1e-9)

    def rates_of(x):
        e = np.exp(x)
        return {n: (float(e[2 * i]), float(e[2 * i + 1])) for i, n in enumerate(FREE)}

    def resid(x):
        T, A, lam = _frf(occ, mats, rates_of(x), f)
        r = fit_residuals(T, A, f, m_seat)
        out = [math.sqrt(WEIGHTS[k]) * r[k] for k in WEIGHTS]
        # stable, and every mode damped at least MIN_DAMPING_RATIO
        osc = lam[lam.imag > 1e-9]
        zeta = -osc.real / np.abs(osc)
        out.append(np.array([10.0 * max(0.0, float(lam.real.max()))]))
        short = np.zeros(lam.size)  # fixed length: the count of oscillatory modes changes
        short[:zeta.size] = np.clip(MIN_DAMPING_RATIO - zeta, 0.0, None)
        out.append(20.0 * short)
        return np.concatenate(out)

    sol = scipy.optimize.least_squares(resid, x0, bounds=(lo, hi), method="trf", x_scale=1.0, max_nfev=max_nfev)
    rates = rates_of(sol.x)
    # statics change with the rates (the preload split): recompute the seat share for the report
    occ_fit = reference_occupant(rates)
    from truckride.driver.occupant_twin import occupant_frf

    fr = occupant_frf(occ_fit, f, "z")
    m_seat_fit = static_support_loads(occ_fit)["seat"] / GRAVITY
    res = fit_residuals(fr.seat_to_head, fr.apparent_mass, f, m_seat_fit)
    Tt, At = _targets(f)
    return {"rates": {n: list(kc) for n, kc in rates.items()}, "free": list(FREE), "span": SPAN, "limits": {n: [list(x) for x in v] for n, v in LIMITS.items()}, "weights": WEIGHTS,
            "frequencies_hz": f.tolist(),
            "stht_z": {"model_modulus": np.abs(fr.seat_to_head).tolist(), "target_modulus": np.abs(Tt).tolist(),
                       "model_phase_deg": np.degrees(np.angle(fr.seat_to_head)).tolist(),
                       "target_phase_deg": np.degrees(np.angle(Tt)).tolist(),
                       "ratio": (np.abs(fr.seat_to_head) / np.abs(Tt)).tolist()},
            "apparent_mass_z_normalised": {"model_modulus": (np.abs(fr.apparent_mass) / m_seat_fit).tolist(),
                                           "target_modulus": np.abs(At).tolist(),
                                           "static_seat_mass_kg": m_seat_fit},
            "residuals": {k: v.tolist() for k, v in res.items()},
            "cost": float(sol.cost), "nfev": int(sol.nfev), "status": int(sol.status), "message": str(sol.message),
            "at_bounds": [FREE[i // 2] + (".k" if i % 2 == 0 else ".c") for i in range(len(sol.x))
                          if sol.active_mask[i] != 0],
            "body": {"mass_kg": occ.size.mass_kg, "stature_m": occ.size.stature_m, "sex": occ.size.sex},
            "posture": "lap",
            "sources": {"stht": "ISO 5982:2001 Annex C Table C.1 mean seat-to-head transmissibility target "
                                "(second-hand: see truckride.driver.reference)",
                        "apparent_mass": "Fairley & Griffin (1989) SDOF fit of the mean normalised apparent mass "
                                         "(5 Hz, zeta 0.475), not an ISO 5982 range"}}


def main(argv=None) -> int:
    """Run the fit and write :data:`FIT_FILE`; prints the rates to copy into REFERENCE_RATES."""
    out = fit()
    FIT_FILE.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {FIT_FILE} (cost {out['cost']:.4g}, {out['nfev']} evaluations; at bounds: {out['at_bounds']})")
    for n, (k, c) in out["rates"].items():
        print(f'    "{n}": ({k:.4e}, {c:.4e}),')
    print("STHT ratio:", " ".join(f"{r:.2f}" for r in out["stht_z"]["ratio"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
