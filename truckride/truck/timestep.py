"""The physics step of a truck run, chosen from the linearised truck.

MuJoCo's Euler integrator treats joint damping implicitly but joint and tendon *stiffness*
explicitly, so the frame chain's stiffest bending mode bounds the step (``shared/notes/mujoco-4.md``;
ω_max grows as N², N the segment count).  Instead of a fixed step for every truck, the run takes
the largest step that

1. divides the control period (the plugin and the tire-road update happen on period boundaries),
2. is at most :data:`CAP` (1 ms: the accuracy gate below is measured up to there), and
3. keeps the linearised truck stable with a margin: the spectral radius of MuJoCo's one-step map
   (:func:`spectral_radius`, ``mjd_transitionFD`` at static equilibrium,
   leaf friction off) is ≤ 1 at :data:`MARGIN` × the step — with the stops open and with the
   bump or the rebound stops engaged (their dead-band springs act explicitly on the frame chain:
   the realistic truck's stops make 1 ms unstable on class H at 100 km/h, measured);
4. keeps every mode of the ISO 2631 band accurate: each eigenvalue λ of the linearised truck with
   damped frequency 0.3–80 Hz, read from the one-step map as λ_h = ln μ / h, is within
   :data:`EIG_TOL` (10 %, |λ_h − λ_ref| / |λ_ref|) of its value at :data:`H_REF` (0.1 ms).
   Stability alone is not enough: Euler integrates tendon damping explicitly, and a stiffly
   damped mount (the thesis set's, ζ ≈ 1 at |λ| ≈ 600 rad/s) is stable but wrong at 1 ms.
   Measured: realistic set worst 6.6 % at 1 ms (a 33 Hz, ζ 0.56 axle mode); seat a_w within
   0.22 % of 0.25 ms with the payload welded and a linear seat; on the built-in set (cargo body on
   mounts, seat friction, rolling tires with lateral freedom, Fancher leaves) x +0.18 %, y +0.01 %,
   z −0.35 % at 1 ms on class C at 60 km/h against a 0.25 ms reference run on its own step (a
   reference sampled on the 1 ms period at its last sub-step read seat y 0.5 % off: the held tire
   controls give the seat's x/y acceleration a ramp within a period); seat z on class D at 90 km/h
   −1.27 %, which no linear mode error of rule 4 shows; thesis set 38 % at 1 ms and
   16 % at 0.5 ms (seat z a_w −3.9 % and −1.4 %), 3.5 % at 0.25 ms — so the thesis set runs at
   0.25 ms.

Measured here (``truck_spectral_radius``, bisection): the realistic and thesis 10-segment trucks
are linearly stable to 1.375 ms, so they run at 1 ms (margin 1.375); 20 segments are stable to
0.654 ms and run at 0.5 ms.  Accuracy (``tests/truck/test_truck_timestep.py``): seat a_w in x, y,
z at the chosen 1 ms within 0.3 % of 0.25 ms on class C and D at 60 and 90 km/h on the welded,
linear-seat set (z 0.6 % with the seat's friction); the built-in set x 0.3 %, y 0.3 %, z 0.5 % on
class C at 60 km/h (measured +0.18 / +0.01 / −0.35 %).

This module owns the linearised truck (:func:`linear_truck`) and the one-step map's eigenvalues
(:func:`one_step_eigenvalues`, :func:`spectral_radius`; :mod:`truckride.truck.studies` uses them).
A choice costs one truck build and equilibrium solve plus ~10 one-step linearisations
(~0.1–0.3 s); it is cached in the process by :func:`truckride.truck.options.structure_key`
(parameters, build options but the step, control period), and the cache holds only the
:class:`TimestepChoice`.  Every model whose step is changed here is a private copy.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import lru_cache

from truckride.errors import InputError

__all__ = ["CAP", "MARGIN", "EIG_TOL", "TimestepChoice", "choose_timestep", "check_timestep", "eigenvalue_error",
           "linear_truck", "one_step_eigenvalues", "spectral_radius"]

CAP = 1e-3  #: [s] largest step ever chosen
EIG_TOL = 0.10  #: relative eigenvalue error allowed on the modes of the comfort band (rule 4)
H_REF = 1e-4  #: [s] reference step of rule 4
BAND = (0.3, 80.0)  #: [Hz] damped frequencies rule 4 looks at (ISO 2631-1 band, above the rigid modes)
MARGIN = 1.25  #: the truck must be linearly stable at MARGIN × the chosen step
_TOL = 1e-9  # rigid-body modes sit at spectral radius 1 up to round-off


@dataclass(frozen=True)
class TimestepChoice:
    """The step a run uses and why.

    Attributes
    ----------
    timestep : float
        [s].
    source : {"model", "explicit"}
        Chosen from the linearised truck, or given by the user.
    margin : float or None
        Largest tested factor f with the truck stable at f × step (≥ :data:`MARGIN` when chosen).
    spectral_radius : float
        Of the one-step map at the step itself.
    reason : str
        One sentence for reports.
    """

    timestep: float
    source: str
    margin: float | None
    spectral_radius: float
    reason: str

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def _candidates(control_period: float):
    """Steps h = T_c / k ≤ CAP, largest first, down to 10 µs."""
    k = max(1, math.ceil(control_period / CAP - 1e-9))
    while control_period / k >= 1e-5:
        yield control_period / k, k
        k += 1


def linear_truck(params, options=None, engaged: str | None = None):
    """``(model, data)`` of the truck at static equilibrium on a flat road, friction loss off: a
    fresh build, private to the caller (nothing here keeps it).

    ``engaged="bump"`` / ``"rebound"``: every stop of that kind (:mod:`truckride.truck.subsystems.stops`,
    dead-band tendon springs, both progressive stages) acting at the equilibrium, its dead band
    closed onto the present length — the stiffest state the truck reaches on a rough road; None:
    the stops open, as at rest.  Returns None for a kind the truck has no stop of.
    """
    from truckride.truck.options import BuildOptions

    lin = _Linearised(params, BuildOptions() if options is None else options)
    return lin.state(engaged)


def one_step_eigenvalues(m, d, timestep: float):
    """Eigenvalues of MuJoCo's linearised one-step map of ``(m, d)`` at ``timestep`` [s]
    (``mjd_transitionFD``), taken on a private copy of ``m`` set to that step: ``m`` is left as it is."""
    import copy

    m = copy.copy(m)  # MjModel copy: a new mjModel, so the caller's step never changes
    return _eigenvalues(m, d, timestep)


def spectral_radius(m, d, timestep: float) -> float:
    """Spectral radius of MuJoCo's linearised one-step map of ``(m, d)`` at ``timestep`` [s]."""
    import numpy as np

    return float(np.max(np.abs(one_step_eigenvalues(m, d, timestep))))


def _eigenvalues(m, d, timestep: float):
    # m is private to the caller: its step is set in place
    import mujoco
    import numpy as np

    m.opt.timestep = timestep
    n = 2 * m.nv + m.na
    A = np.zeros((n, n))
    mujoco.mjd_transitionFD(m, d, 1e-6, True, A, None, None, None)
    return np.linalg.eigvals(A)


class _Linearised:
    """The linearised truck of one model structure, for one choice of step: the equilibrium built
    once, the stop states as private copies of it, each step's spectral radius and eigenvalues
    computed once.  Never cached across choices (it holds live MuJoCo models); the choices are
    (:func:`choose_timestep`)."""

    def __init__(self, params, options):
        import copy

        import mujoco

        from truckride.truck.equilibrium import static_truck
        from truckride.truck.options import DEFAULT_TIMESTEP

        # the linearisation does not depend on the step itself (friction, whose regularisation is 2h, is off)
        opt = dataclasses.replace(options, timestep=DEFAULT_TIMESTEP)
        _, m, d, _ = static_truck(params, opt)
        m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_FRICTIONLOSS)  # non-smooth: linearise the elastic truck
        self._states = {None: (m, d)}
        names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_TENDON, i) or "" for i in range(m.ntendon)]
        for engaged in ("bump", "rebound"):
            ids = [i for i, name in enumerate(names)
                   if name.startswith("stop_") and any(tag in name for tag in (engaged, "_both"))]
            if not ids:
                self._states[engaged] = None
                continue
            me, de = copy.copy(m), mujoco.MjData(m)  # copies of the equilibrium, taken before any use
            mujoco.mj_copyData(de, m, d)
            mujoco.mj_forward(me, de)
            for i in ids:  # spring at its present length: full rate, no force step
                me.tendon_lengthspring[i] = [de.ten_length[i], de.ten_length[i]]
            self._states[engaged] = (me, de)
        self._radius: dict[float, float] = {}
        self._eigs: dict[float, object] = {}

    def state(self, engaged: str | None = None):
        """``(model, data)`` of a stop state (the models are this object's: they change step)."""
        return self._states[engaged]

    def radius(self, h: float) -> float:
        """Spectral radius at step h, the largest over the stops open, the bump stops and the rebound
        stops engaged (a step stable at rest may not be on a stop: the stops' explicit stiffness acts
        on the frame chain's light hinges)."""
        import numpy as np

        if h not in self._radius:
            self._radius[h] = max(float(np.max(np.abs(_eigenvalues(*md, h))))
                                  for md in self._states.values() if md is not None)
        return self._radius[h]

    def implied_eigs(self, h: float):
        """Continuous eigenvalues λ = ln μ / h implied by the one-step map at step h (stops open)."""
        import numpy as np

        if h not in self._eigs:
            mu = _eigenvalues(*self._states[None], h)
            mu = mu[np.abs(mu) > 1e-12].astype(complex)
            self._eigs[h] = np.log(mu) / h
        return self._eigs[h]

    def eigenvalue_error(self, h: float) -> tuple[float, float]:
        """(worst relative eigenvalue error of the band's modes at step h, that mode's frequency [Hz])."""
        import numpy as np

        ref = self.implied_eigs(H_REF)
        lam = self.implied_eigs(h)
        worst, f_worst = 0.0, 0.0
        for r in ref:
            f = r.imag / (2 * np.pi)
            if not BAND[0] <= f <= BAND[1]:
                continue
            e = float(np.min(np.abs(lam - r)) / abs(r))
            if e > worst:
                worst, f_worst = e, float(f)
        return worst, f_worst


def eigenvalue_error(params, options, h: float) -> tuple[float, float]:
    """(worst relative eigenvalue error of the band's modes at step h, that mode's frequency [Hz]) (rule 4)."""
    return _Linearised(params, options).eigenvalue_error(h)


def choose_timestep(params, options, control_period: float) -> TimestepChoice:
    """The largest stable step (module rules 1–3) for ``params`` discretised by ``options``.

    The choice is cached by :func:`truckride.truck.options.structure_key` (parameters, options but
    the step, control period) in the process; the cache holds the choices only.

    Raises
    ------
    InputError
        No step down to 10 µs meets the margin (a truck this stiff is refused, not run).
    """
    from truckride.truck.options import structure_key

    return _choose(structure_key(params, options, control_period))


@lru_cache(maxsize=64)
def _choose(key) -> TimestepChoice:
    params, options, control_period = key
    lin = _Linearised(params, options)
    rejected = []
    for h, k in _candidates(control_period):
        if lin.radius(MARGIN * h) <= 1 + _TOL:
            err, f_err = lin.eigenvalue_error(h)
            if err > EIG_TOL:
                rejected.append(f"{h * 1e3:g} ms: a {f_err:.1f} Hz mode off by {100 * err:.0f} %")
                continue
            r = lin.radius(h)
            margin = MARGIN
            for f in (2.0, 1.5):  # report how much room there is (two more evaluations)
                if lin.radius(f * h) <= 1 + _TOL:
                    margin = f
                    break
            why = (f"largest divisor of the {control_period * 1e3:g} ms control period <= {CAP * 1e3:g} ms "
                   f"with the linearised truck stable at {margin:g} x the step"
                   + f" and its modes up to {BAND[1]:g} Hz within {100 * EIG_TOL:g} % (worst {100 * err:.1f} %)"
                   + (f"; rejected {'; '.join(rejected)}" if rejected else "")
                   + ("" if k == max(1, math.ceil(control_period / CAP - 1e-9)) or rejected else
                      f" (larger steps fail the {MARGIN:g} x margin)"))
            return TimestepChoice(h, "model", margin, r, why)
    raise InputError(f"no time step down to 10 us keeps this truck stable with a {MARGIN:g} x margin; "
                     "check the stiffness parameters")


def check_timestep(params, options, control_period: float, timestep) -> TimestepChoice:
    """Validate an explicit step: finite, > 0, a divisor of the control period, linearly stable.

    Raises
    ------
    InputError
        One line naming the value and the allowed range.
    """
    try:
        h = float(timestep)
    except (TypeError, ValueError):
        raise InputError(f"time step {timestep!r} is not a number; give seconds > 0") from None
    if not math.isfinite(h) or h <= 0:
        raise InputError(f"time step {timestep!r} s is not allowed; it must be a finite number > 0 "
                         f"that divides the control period {control_period:g} s")
    q = control_period / h
    if abs(q - round(q)) > 1e-6 * q or round(q) < 1:
        raise InputError(f"time step {h:g} s must divide the control period {control_period:g} s "
                         f"(e.g. {control_period:g}, {control_period / 2:g}, {control_period / 4:g} s)")
    from truckride.truck.options import structure_key

    return _check(structure_key(params, options, control_period), h)


@lru_cache(maxsize=64)
def _check(key, h: float) -> TimestepChoice:
    params, options, control_period = key
    lin = _Linearised(params, options)
    r = lin.radius(h)
    if r > 1 + _TOL:
        best = choose_timestep(params, options, control_period).timestep
        raise InputError(f"time step {h:g} s is unstable for this truck (spectral radius {r:.4g} > 1); "
                         f"allowed: <= the stable limit, e.g. the chosen {best:g} s")
    margin = next((f for f in (2.0, 1.5, MARGIN) if lin.radius(f * h) <= 1 + _TOL), 1.0)
    return TimestepChoice(h, "explicit", margin, r, "given by the user")
