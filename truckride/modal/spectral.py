"""Spectral ride comfort: output PSDs straight from the ISO 8608 road PSD, without time simulation.

For a single-track model with axles ``i`` at distances ``a_i`` behind the front axle driving at
speed ``V``, every axle sees the same road ``z(t)`` delayed by ``τ_i = a_i/V``. With the road
displacement PSD in time ``S_z(f) = G_d(n = f/V)/V`` [m²/Hz] (one-sided) and the model's
responses to the displacement and velocity inputs of axle ``i``, ``H_zi`` and ``H_vi``, the
output PSD is (wheelbase filtering, cross-spectral terms included)

    S_y(f) = | Σ_i (H_zi(f) + j2πf H_vi(f)) e^{−j2πf τ_i} |² S_z(f)

and the ISO 2631-1 weighted r.m.s. is ``a_w² = ∫ |W(f)|² S_y(f) df`` (Annex A weighting incl.
band limiting, :func:`truckride.comfort.weighting.frequency_response`).

References
----------
.. [1] ISO 8608:2016, Mechanical vibration — Road surface profiles, eq. (1) and Annex C.
.. [2] ISO 2631-1:1997, §6.4 and Annex A (weighted r.m.s. in the frequency domain).
.. [3] D. Cebon, *Handbook of Vehicle-Road Interaction*, 1999, ch. 5 (wheelbase filtering).
.. [4] J. B. Roberts, P. D. Spanos, *Random Vibration and Statistical Linearization*, Wiley 1990
   (Dover 2003), ch. 5: the equivalent linear damping of a Coulomb force ``F_f sign(v)`` under a
   zero-mean Gaussian velocity of standard deviation ``σ_v`` is
   ``c_eq = E[v F_f sign(v)] / E[v²] = sqrt(2/π) F_f / σ_v``.
.. [5] A. Gelb, W. E. Vander Velde, *Multiple-Input Describing Functions and Nonlinear System
   Design*, McGraw-Hill 1968, ch. 2: the describing function of ideal relay friction on a sine
   velocity of amplitude ``ωX`` is ``4 F_f / (π ω X)`` (equal energy dissipated per cycle,
   ``4 F_f X = π c ω X²``).

Leaf friction
-------------
The inter-leaf Coulomb friction of each axle's leaf pack (``SuspensionParams.friction_force``,
the MuJoCo truck's leaf-tendon friction loss) is not linear. :func:`equivalent_friction` replaces
it by the viscous ``c_eq`` of statistical linearisation on each suspension, iterated to the fixed
point ``c_eq = sqrt(2/π) F_f / σ_v(c_eq)`` with ``σ_v`` from the spectral response of the
suspension rate; ``spectral_comfort(..., friction="equivalent")`` does it on the way.
:func:`friction_laws` gives the exact nonlinear force (regularised ``F_f tanh(v/v_ε)``) for the
integrator path :func:`truckride.modal.response.simulate_ivp`, against which the linearisation
is tested.

Where the parameter set's axle has ``SuspensionParams.friction_model = "fancher"`` (Fancher's
exponential law, :mod:`truckride.leaf_friction`: ``dg/dδ = (F_f sgn δ' − g)/β``, a
first-order relaxation towards the band over the length β), :func:`equivalent_friction`
linearises that law instead (:func:`fancher_linearization`): its friction force becomes a
linear *Maxwell* element (rate ``k_M`` in series with a dashpot ``c_M``, one extra state per
axle, :func:`with_maxwell`), whose two parameters satisfy the two statistical-linearisation
conditions of a Gaussian stationary deflection δ with the model's spectrum:

    E[z δ'] = E[g δ']     (equal mean dissipated power: the energy criterion)
    E[z δ]  = E[g δ]      (equal in-phase moment: the least-squares stiffness condition)

``z`` the Maxwell force, ``g`` the law's.  With a frequency-independent pair these two
conditions are the Gaussian least-squares linearisation ``k_eq = E[gδ]/σ_δ²``,
``c_eq = E[gδ']/σ_v²`` [4]; the Maxwell form spreads the same two moments over frequency as the
law does (small fast motion rides the pre-sliding slope, large slow motion slides), which is
what the spectral path needs: a frequency-independent pair puts the seat 7–10 % off the
nonlinear co-simulation on class C at 60 km/h, the Maxwell element 0.4 %
(tests/modal/test_fancher_linearization.py).  The law's two moments under a Gaussian input
have no closed form for a broad-band spectrum; they are evaluated exactly (to sampling error)
on a seeded Gaussian sample of the spectrum (:func:`fancher_moments`).  Limits: β → 0 gives
``g = F_f sgn δ'``, ``E[gδ] = 0`` and ``E[gδ'] = sqrt(2/π) F_f σ_v``: a pure dashpot, the
Coulomb ``c_eq`` above; β → ∞ gives ``g = F_f δ/β``: a pure spring of rate ``F_f/β`` (the law's
virgin slope) and no dissipation.  The narrow-band closed forms (steady loops of Rayleigh
amplitude, Caughey's averaging) are :func:`narrowband_fancher_linearization`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from truckride._validate import positive
from truckride.errors import InputError
from truckride.modal.response import axle_offsets
from truckride.modal.system import LinearModel

__all__ = ["frequency_grid", "road_time_psd", "envelope_gains", "response_psd", "SpectralComfort", "spectral_comfort",
           "DEFAULT_WEIGHTINGS", "FRICTION_MODES", "statistical_linearization_damping",
           "describing_function_damping", "friction_forces", "EquivalentFriction", "equivalent_friction",
           "friction_laws", "sine_equivalent_friction", "friction_models", "fancher_moments",
           "narrowband_fancher_linearization", "maxwell_from_moments", "with_maxwell", "fancher_linearization"]

FRICTION_MODES = ("none", "equivalent")

#: ISO 2631-1 weighting of each vertical acceleration output (Wk seated vertical; We for pitch).
DEFAULT_WEIGHTINGS = {"_pitch_acc": "We"}


def frequency_grid(f_min: float = 0.05, f_max: float = 100.0, n: int = 4000) -> np.ndarray:
    """Log-spaced frequencies [Hz] fine enough for lightly damped peaks (Δf/f ≈ 0.2 % at n = 4000)."""
    positive("f_min", f_min, "Hz")
    if not f_max > f_min:
        raise InputError(f"f_max must be > f_min = {f_min:g} Hz, got {f_max:g}")
    return np.geomspace(f_min, f_max, int(n))


def road_time_psd(f, speed: float, gd_n0: float, *, w: float = 2.0, band=None) -> np.ndarray:
    """One-sided road displacement PSD in time at speed ``V``: ``S_z(f) = G_d(f/V)/V`` [m²/Hz].

    ``band`` = (n_min, n_max) [cycle/m] restricts the road to that spatial band (0 outside), as a
    generated road has (``None``: the ISO 8608 band 0.011–2.83 cycle/m; ``False``: unbounded).
    """
    from truckride.terrain import ISO_BAND, displacement_psd

    v = positive("speed", speed, "m/s")
    f = np.asarray(f, float)
    n = f / v
    S = displacement_psd(n, gd_n0, w) / v
    if band is not False:
        lo, hi = ISO_BAND if band is None else band
        S = np.where((n >= lo) & (n <= hi), S, 0.0)
    return S


def envelope_gains(model: LinearModel, f, speed: float) -> np.ndarray:
    """Per axle, the tires' enveloping filter on the road in time, shape (n_f, n_axles) [-]:
    the tandem cam's long-wave gain cos(π (f/V) l_s) (:func:`truckride.terrain.envelope.tandem_cam_gain`)
    with each axle's tandem base l_s, of the cams in ``meta["tandem_cams"]`` (set by the pitch-plane
    builder when the parameter set's tires roll on cams; the MuJoCo truck's tires follow the same
    cams' effective road), 1 for point followers."""
    from truckride.terrain.envelope import tandem_cam_gain

    f = np.asarray(f, float)
    n_ax = len(model.meta["axle_x"])
    cams = model.meta.get("tandem_cams")
    if cams is None:
        return np.ones((f.size, n_ax))
    n = f / positive("speed", speed, "m/s")
    return np.stack([tandem_cam_gain(n, c.l_s) for c in cams], axis=1)


def response_psd(model: LinearModel, f, speed: float, gd_n0: float, *, outputs=None, w: float = 2.0,
                 band=None, envelope: bool = True) -> tuple[np.ndarray, list[str]]:
    """Output PSDs [unit²/Hz] of a single-track model on an ISO 8608 road (module equation), each
    axle's input through its tires' enveloping filter (:func:`envelope_gains`; ``envelope=False``:
    point followers).

    Returns
    -------
    S : ndarray (n_f, n_outputs)
    names : list of str
    """
    f = np.asarray(f, float)
    io = model.output_index(outputs)
    names = [model.outputs[i] for i in io]
    H = model.frf(f, outputs=names, inputs=[i for i in model.inputs if i.startswith("road_")])
    a = axle_offsets(model)
    jw = 2j * np.pi * f
    Ht = np.zeros((f.size, len(names)), complex)
    G = envelope_gains(model, f, speed) if envelope else np.ones((f.size, a.size))
    for i, tau in enumerate(a / positive("speed", speed, "m/s")):
        Ht += (H[:, :, 2 * i] + jw[:, None] * H[:, :, 2 * i + 1]) * (G[:, i] * np.exp(-jw * tau))[:, None]
    S = np.abs(Ht) ** 2 * road_time_psd(f, speed, gd_n0, w=w, band=band)[:, None]
    return S, names


@dataclass
class SpectralComfort:
    """Result of :func:`spectral_comfort`.

    Attributes
    ----------
    a_w : dict of str -> float
        ISO 2631-1 weighted r.m.s. of each output [m/s²] (rad/s² for pitch).
    rms : dict of str -> float
        Unweighted r.m.s. within the grid [unit].
    weighting : dict of str -> str
    f : ndarray
        Frequencies [Hz].
    psd : dict of str -> ndarray
        Unweighted one-sided PSD [unit²/Hz].
    meta : dict
    """

    a_w: dict
    rms: dict
    weighting: dict
    f: np.ndarray = field(repr=False)
    psd: dict = field(repr=False)
    meta: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"method": "spectral", "a_w": {k: float(v) for k, v in self.a_w.items()},
                "rms": {k: float(v) for k, v in self.rms.items()}, "weighting": dict(self.weighting),
                "meta": {k: v for k, v in self.meta.items() if isinstance(v, str | int | float | bool | None)}}


def _weighting_for(name: str, weightings: dict) -> str:
    for suffix, wname in {**DEFAULT_WEIGHTINGS, **weightings}.items():
        if name.endswith(suffix) or name == suffix:
            return wname
    return "Wk"


def _gd_n0(road_class, gd_n0):
    if gd_n0 is None:
        if road_class is None:
            raise InputError("give road_class (A..H) or gd_n0 [m^3]")
        from truckride.terrain import gd_n0 as _gd

        return _gd(road_class)
    return positive("gd_n0", gd_n0, "m^3")


def spectral_comfort(model: LinearModel, speed: float, *, road_class=None, gd_n0: float | None = None,
                     outputs=None, weightings: dict | None = None, f=None, w: float = 2.0, band=None,
                     friction: str = "none") -> SpectralComfort:
    """ISO 2631-1 weighted r.m.s. accelerations from the road PSD (no time simulation).

    Parameters
    ----------
    model : LinearModel
    speed : float
        [m/s].
    road_class : str, optional
        ISO 8608 class (``A``..``H``); or give ``gd_n0`` [m³].
    outputs : list of str, optional
        Default: every acceleration output (``*_acc``).
    weightings : dict, optional
        Output-name suffix -> weighting (default ``Wk``; ``We`` for ``*_pitch_acc``).
    f : array_like, optional
        Frequency grid [Hz] (default :func:`frequency_grid`).
    friction : {"none", "equivalent"}
        ``"equivalent"``: the leaf packs' Coulomb friction as the statistically linearised
        damping of :func:`equivalent_friction` (fixed point on this road and speed); the
        ``c_eq`` found are in ``meta["c_eq"]`` [N·s/m] by axle (Fancher axles: also
        ``meta["k_eq"]`` and the Maxwell ``meta["maxwell"]``, :func:`fancher_linearization`).
        ``"none"``: the model as given.
    """
    from truckride._validate import choice
    from truckride.comfort import frequency_response

    choice("friction", friction, FRICTION_MODES)
    gd_n0 = _gd_n0(road_class, gd_n0)
    f = frequency_grid() if f is None else np.asarray(f, float)
    eq = None
    if friction == "equivalent":
        eq = equivalent_friction(model, speed, gd_n0=gd_n0, f=f, w=w, band=band)
        model = eq.model
    if outputs is None:
        outputs = [o for o in model.outputs if o.endswith("_acc")]
    S, names = response_psd(model, f, speed, gd_n0, outputs=outputs, w=w, band=band)
    wts = {n: _weighting_for(n, weightings or {}) for n in names}
    a_w, rms, psd = {}, {}, {}
    cache = {}
    for j, n in enumerate(names):
        wn = wts[n]
        if wn not in cache:
            cache[wn] = np.abs(frequency_response(wn, f)) ** 2
        a_w[n] = float(np.sqrt(np.trapezoid(cache[wn] * S[:, j], f)))
        rms[n] = float(np.sqrt(np.trapezoid(S[:, j], f)))
        psd[n] = S[:, j]
    meta = {"speed_m_s": float(speed), "speed_kmh": round(float(speed) * 3.6, 3), "gd_n0": float(gd_n0),
            "road_class": road_class, "model": model.meta.get("model"), "params": model.meta.get("params"),
            "friction": friction}
    if eq is not None:
        meta.update({"c_eq": dict(eq.c_eq), "sigma_v": dict(eq.sigma_v), "friction_iterations": eq.iterations})
        if eq.maxwell:
            meta.update({"k_eq": dict(eq.k_eq), "maxwell": dict(eq.maxwell)})
    return SpectralComfort(a_w, rms, wts, f, psd, meta)


# -- leaf friction ---------------------------------------------------------------------------
def statistical_linearization_damping(friction_force: float, sigma_v: float) -> float:
    """Equivalent viscous damping [N·s/m] of Coulomb friction ``F_f sign(v)`` under a Gaussian
    zero-mean velocity: ``c_eq = sqrt(2/π) F_f / σ_v`` (Roberts & Spanos 1990, ch. 5 [4]).

    >>> round(statistical_linearization_damping(6000.0, 0.05), 1)
    95746.2
    """
    from truckride._validate import non_negative

    F = non_negative("friction_force", friction_force, "N")
    return math.sqrt(2.0 / math.pi) * F / positive("sigma_v", sigma_v, "m/s")


def describing_function_damping(friction_force: float, omega: float, amplitude: float) -> float:
    """Equivalent viscous damping [N·s/m] of Coulomb friction on a sine of displacement amplitude
    ``X`` [m] at ``ω`` [rad/s]: ``c_eq = 4 F_f / (π ω X)`` (first-harmonic describing function,
    equal dissipation per cycle; Gelb & Vander Velde 1968 [5]).

    >>> round(describing_function_damping(2000.0, 2 * math.pi, 0.01), 1)
    40528.5
    """
    from truckride._validate import non_negative

    F = non_negative("friction_force", friction_force, "N")
    return 4.0 * F / (math.pi * positive("omega", omega, "rad/s") * positive("amplitude", amplitude, "m"))


def friction_forces(model: LinearModel) -> dict[str, float]:
    """Coulomb friction [N] of each axle's leaf pack, ``SuspensionParams.friction_force`` of the
    parameter set the pitch-plane model was built from (``meta["params_object"]``)."""
    p = model.meta.get("params_object")
    if p is None:
        raise InputError("model carries no parameter set (meta['params_object']); build it with build_pitch_plane")
    return {a.name: float(a.suspension.friction_force) for a in p.axles}


@dataclass
class EquivalentFriction:
    """Result of :func:`equivalent_friction`.

    Attributes
    ----------
    model : LinearModel
        The model with ``c_eq`` added to each ``<axle>_susp`` element.
    c_eq : dict axle -> float
        Equivalent damping [N·s/m].
    sigma_v : dict axle -> float
        Standard deviation of the suspension rate at the fixed point [m/s].
    iterations : int
    k_eq : dict axle -> float
        Fancher axles only: the frequency-independent least-squares stiffness ``E[gδ]/σ_δ²``
        [N/m] (their ``c_eq`` is ``E[gδ']/σ_v²``; the model carries the Maxwell element).
    maxwell : dict axle -> (k_M, c_M)
        Fancher axles only: the Maxwell element in the model [N/m, N·s/m].
    """

    model: LinearModel
    c_eq: dict
    sigma_v: dict
    iterations: int
    k_eq: dict = field(default_factory=dict)
    maxwell: dict = field(default_factory=dict)


def equivalent_friction(model: LinearModel, speed: float, *, road_class=None, gd_n0: float | None = None,
                        f=None, w: float = 2.0, band=None, rtol: float = 1e-6, max_iter: int = 200) -> EquivalentFriction:
    """Leaf friction by statistical linearisation, iterated to its fixed point on the spectral path.

    Each axle's Coulomb friction ``F_f`` becomes a viscous ``c_eq`` on its suspension element,
    ``c_eq = sqrt(2/π) F_f / σ_v`` [4], where ``σ_v`` is the r.m.s. suspension rate of the model
    *with* the ``c_eq`` (``<axle>_susp_rate`` from :func:`response_psd` on the ISO 8608 road at
    ``speed``). The map ``c → sqrt(2/π) F_f/σ_v(c)`` is increasing and flattens as c grows (σ_v
    falls ever more slowly), so plain iteration from ``c = 0`` climbs monotonically to the fixed
    point; stopped when every ``c_eq`` moves by less than ``rtol``.

    Axles whose ``friction_model`` is ``"fancher"`` get the Maxwell element of
    :func:`fancher_linearization` instead (module notes; the fixed point then iterates both of its
    parameters, and Coulomb axles of the same model keep the ``c_eq`` above); a parameter set with
    only Coulomb axles takes exactly the path above.

    Assumes a Gaussian relative velocity: when the leaves stick for a large share of the time
    (small σ_v against ``F_f/c``) the true velocity is far from Gaussian and the linearisation
    is an estimate (see tests/modal/test_as_built_friction.py for its measured accuracy).

    Raises
    ------
    InputError
        No road given, or the iteration does not settle in ``max_iter`` steps.
    """
    gd_n0 = _gd_n0(road_class, gd_n0)
    f = frequency_grid() if f is None else np.asarray(f, float)
    Ff = {a: F for a, F in friction_forces(model).items() if F > 0.0}
    if Ff and any(friction_models(model)[a][0] == "fancher" for a in Ff):
        return _equivalent_fancher(model, speed, gd_n0, f, w, band, Ff, rtol, max_iter)
    if not Ff:
        S, _ = response_psd(model, f, speed, gd_n0, outputs=[f"{a}_susp_rate" for a in friction_forces(model)],
                            w=w, band=band)
        sig = {a: float(np.sqrt(np.trapezoid(S[:, j], f))) for j, a in enumerate(friction_forces(model))}
        return EquivalentFriction(model, {}, sig, 0)
    names = [f"{a}_susp_rate" for a in Ff]
    c = {a: 0.0 for a in Ff}
    cur = model
    for it in range(1, max_iter + 1):
        S, _ = response_psd(cur, f, speed, gd_n0, outputs=names, w=w, band=band)
        sig = {a: float(np.sqrt(np.trapezoid(S[:, j], f))) for j, a in enumerate(Ff)}
        new = {a: statistical_linearization_damping(Ff[a], sig[a]) for a in Ff}
        done = all(abs(new[a] - c[a]) <= rtol * new[a] for a in Ff)
        c = new
        cur = model.with_damping({f"{a}_susp": c[a] for a in Ff})
        if done:
            return EquivalentFriction(cur, c, sig, it)
    raise InputError(f"equivalent friction damping did not settle in max_iter = {max_iter} iterations "
                     f"(last c_eq {', '.join(f'{a} {v:.4g}' for a, v in c.items())} N s/m); allowed: a larger max_iter")


def sine_equivalent_friction(model: LinearModel, frequency: float, amplitude: float, speed: float, *,
                             rtol: float = 1e-8, max_iter: int = 500) -> EquivalentFriction:
    """Leaf friction by the describing function on a sine road, iterated to its fixed point.

    The road is ``A sin(ωt)`` at the front axle, delayed by ``a_i/V`` at the others (steady
    state). Each axle's friction becomes ``c_eq = 4 F_f / (π ω X)`` [5], ``X`` the amplitude of its
    suspension deflection from the model's FRF *with* the ``c_eq``; plain iteration from
    ``c = 0`` (the map is increasing in ``c`` and flattens), stopped when every ``c_eq`` moves
    by less than ``rtol``. ``sigma_v`` of the result holds the velocity amplitudes ``ωX`` [m/s].

    Valid while the suspension slides through most of the cycle (first harmonic dominant); if
    the friction locks the suspension (``4F_f/π`` above the force the sine can deliver) there
    is no fixed point and the iteration stops with an InputError.
    """
    from truckride.modal.response import axle_offsets

    w = 2.0 * math.pi * positive("frequency", frequency, "Hz")
    A = positive("amplitude", amplitude, "m")
    tau = axle_offsets(model) / positive("speed", speed, "m/s")
    Ff = {a: F for a, F in friction_forces(model).items() if F > 0.0}
    names = [f"{a}_susp_defl" for a in Ff]
    road = [i for i in model.inputs if i.startswith("road_")]

    def amplitudes(m):
        H = m.frf([frequency], outputs=names, inputs=road)[0]
        Ht = sum((H[:, 2 * i] + 1j * w * H[:, 2 * i + 1]) * np.exp(-1j * w * t) for i, t in enumerate(tau))
        return {a: float(A * abs(Ht[j])) for j, a in enumerate(Ff)}

    c = {a: 0.0 for a in Ff}
    cur = model
    for it in range(1, max_iter + 1):
        X = amplitudes(cur)
        new = {a: describing_function_damping(Ff[a], w, max(X[a], 1e-300)) for a in Ff}
        done = all(abs(new[a] - c[a]) <= rtol * new[a] for a in Ff)
        c = new
        cur = model.with_damping({f"{a}_susp": c[a] for a in Ff})
        if done:
            return EquivalentFriction(cur, c, {a: w * X[a] for a in Ff}, it)
    raise InputError(f"describing-function friction damping did not settle in max_iter = {max_iter} iterations "
                     f"(the friction may lock the suspension at this amplitude); allowed: a larger amplitude or "
                     f"max_iter")


def friction_laws(model: LinearModel, v_eps: float = 0.005) -> dict:
    """The leaf packs' Coulomb friction as force laws for :func:`truckride.modal.response.simulate_ivp`.

    ``{axle: law}`` with ``law(x, xdot) = F_f tanh(xdot / v_ε)`` [N]: tension (the
    :mod:`truckride.damper` convention) for extension rate ``xdot`` [m/s], i.e. a force opposing
    the relative motion, regularised over ``|v| ≲ v_ε`` (the integrator needs a continuous force;
    ``v_ε`` [m/s] small against the r.m.s. suspension rate, 0.005 m/s by default, against
    0.05–0.2 m/s on class C–D roads). Axles without friction are left out.
    """
    v = positive("v_eps", v_eps, "m/s")

    def law(F):
        return lambda x, xdot: F * math.tanh(xdot / v)

    return {a: law(F) for a, F in friction_forces(model).items() if F > 0.0}


# -- Fancher's exponential leaf friction ------------------------------------------------------
def friction_models(model: LinearModel) -> dict[str, tuple[str, float]]:
    """``{axle: (friction_model, friction_beta [m])}`` of the parameter set the model was built from."""
    p = model.meta.get("params_object")
    if p is None:
        raise InputError("model carries no parameter set (meta['params_object']); build it with build_pitch_plane")
    return {a.name: (a.suspension.friction_model, float(a.suspension.friction_beta)) for a in p.axles}


def _gaussian_sample(S, f, duration: float, fs: float, seed: int):
    """Deflection and rate samples [m, m/s] of a stationary Gaussian process with the one-sided PSD
    ``S`` [m²/Hz] on ``f`` (random phases, exact amplitudes; seeded)."""
    n = int(round(duration * fs))
    fk = np.fft.rfftfreq(n, 1.0 / fs)
    Sk = np.interp(fk, f, S, left=0.0, right=0.0)
    Z = np.sqrt(Sk * fk[1] / 2.0) * n * np.exp(2j * np.pi * np.random.default_rng(seed).random(fk.size))
    return np.fft.irfft(Z, n), np.fft.irfft(Z * 2j * np.pi * fk, n)


def fancher_moments(S_delta, f, friction_force: float, beta: float, *, duration: float = 300.0,
                    fs: float = 1000.0, seed: int = 0) -> dict:
    """The law's moments ``E[g δ]`` [N·m] and ``E[g δ']`` [W] under a stationary Gaussian deflection.

    ``δ`` has the one-sided PSD ``S_delta`` [m²/Hz] on ``f`` [Hz]; ``g`` is Fancher's friction force
    with the constant band ``friction_force`` [N] (:func:`truckride.leaf_friction.fancher_series`,
    the exact step of the MuJoCo truck's law).  Evaluated on one seeded Gaussian sample of
    ``duration`` [s] at ``fs`` [Hz] (random-phase synthesis): the same seed gives the same numbers,
    so the fixed point of :func:`equivalent_friction` is deterministic; the sampling error of a
    300 s sample is ~1 % on the moments.  The band's load term (eq. 2 of the law) is left out: it
    multiplies the friction by ``1 + kδ/W``, whose first-order contribution ``E[δ g]`` of a zero-mean
    symmetric process vanishes.

    Returns ``{"E_g_delta", "E_g_rate", "sigma_delta", "sigma_v"}`` (the last two of the sample).
    """
    from truckride.leaf_friction import fancher_series

    d, v = _gaussian_sample(np.asarray(S_delta, float), np.asarray(f, float), duration, fs, seed)
    g = fancher_series(d, friction_force, positive("friction_beta", beta, "m"))
    return {"E_g_delta": float(np.mean(g * d)), "E_g_rate": float(np.mean(g * v)),
            "sigma_delta": float(np.std(d)), "sigma_v": float(np.std(v))}


def narrowband_fancher_linearization(friction_force: float, beta: float, sigma_delta: float,
                                     sigma_v: float, n: int = 200) -> tuple[float, float]:
    """Equivalent ``(k_eq [N/m], c_eq [N·s/m])`` of Fancher's law under narrow-band Gaussian motion.

    A narrow-band Gaussian deflection is a sine of slowly varying Rayleigh amplitude ``X``
    (parameter ``σ_δ``) at ``ω = σ_v/σ_δ``.  Each cycle is the law's steady loop (closed forms of
    :func:`truckride.leaf_friction.steady_loop`, ``x = X/β``): in-phase coefficient
    ``k(X) = 2 F_f I₁(x) / (X cosh x)`` and energy per cycle ``E(X) = 4 F_f (X − β tanh x)``.
    Averaging over ``X`` with the least-squares weights ``X²`` (Caughey's narrow-band averaging):

        k_eq = F_f E[X I₁(X/β)/cosh(X/β)] / σ_δ²
        c_eq = E[E(X)] / (2π ω σ_δ²) = 2 F_f (σ_δ sqrt(π/2) − β E[tanh(X/β)]) / (π σ_v σ_δ)

    β → 0: ``c_eq → sqrt(2/π) F_f/σ_v`` (the Coulomb value, :func:`statistical_linearization_damping`),
    ``k_eq → 0``; β → ∞: ``k_eq → F_f/β``, ``c_eq → 0``.  Expectations by ``n``-point Gauss–Legendre
    over ``[0, 12 σ_δ]``.  Accurate for narrow-band motion (1–3 % against simulation of the law);
    for a broad-band spectrum (a truck suspension: body and axle modes) the reversals are smaller and
    more frequent than this assumes (30–40 % off): :func:`fancher_moments` is what the model uses.
    """
    from scipy.special import ive

    from truckride._validate import non_negative

    F = non_negative("friction_force", friction_force, "N")
    b = positive("friction_beta", beta, "m")
    sd = positive("sigma_delta", sigma_delta, "m")
    sv = positive("sigma_v", sigma_v, "m/s")
    x, wq = np.polynomial.legendre.leggauss(int(n))
    X, W = 6.0 * sd * (x + 1.0), 6.0 * sd * wq
    W = W * X / sd**2 * np.exp(-X**2 / (2 * sd**2))  # Rayleigh density in the weights
    u = X / b
    i1_cosh = 2.0 * ive(1, u) / (1.0 + np.exp(-2.0 * u))  # I1(u)/cosh(u) without overflow
    k = F * float(np.sum(W * X * i1_cosh)) / sd**2
    c = 2.0 * F * (sd * math.sqrt(math.pi / 2.0) - b * float(np.sum(W * np.tanh(u)))) / (math.pi * sv * sd)
    return k, max(c, 0.0)


#: bounds of the Maxwell relaxation time τ = c_M/k_M [s]: a pure dashpot / a pure spring beyond them
_TAU_RANGE = (1e-6, 1e2)


def maxwell_from_moments(S_delta, f, E_g_delta: float, E_g_rate: float) -> tuple[float, float]:
    """Maxwell element ``(k_M [N/m], c_M [N·s/m])`` with the given moments under the deflection PSD.

    A rate ``k_M`` in series with ``c_M`` (``τ = c_M/k_M``) has the complex stiffness
    ``K(ω) = k_M jωτ/(1 + jωτ)``, so under ``S_δ``

        E[z δ]  = k_M ∫ ω²τ²/(1+ω²τ²) S_δ df,    E[z δ'] = k_M ∫ ω²τ/(1+ω²τ²) S_δ df.

    Their ratio falls monotonically in τ (from 1/τ to 0), which fixes τ by bisection (in log τ);
    ``k_M`` then follows from the dissipation.  ``E[gδ] ≤ 0`` (Coulomb, to sampling error) gives
    the dashpot limit τ = 1 µs with ``c_M = E[gδ']/σ_v²``; a vanishing dissipation the spring
    limit τ = 100 s with ``k_M = E[gδ]/σ_δ²``.
    """
    S = np.asarray(S_delta, float)
    f = np.asarray(f, float)
    w2 = (2 * np.pi * f) ** 2

    def parts(tau):
        den = 1.0 + w2 * tau**2
        return float(np.trapezoid(w2 * tau**2 / den * S, f)), float(np.trapezoid(w2 * tau / den * S, f))

    lo, hi = _TAU_RANGE
    if E_g_delta <= 0.0:
        tau = lo
    elif E_g_rate <= 0.0:
        tau = hi
    else:
        target = E_g_rate / E_g_delta
        q_hi, p_hi = parts(hi)
        if p_hi / q_hi >= target:
            tau = hi
        else:
            q_lo, p_lo = parts(lo)
            if p_lo / q_lo <= target:
                tau = lo
            else:
                a, b = math.log(lo), math.log(hi)
                for _ in range(100):
                    m = 0.5 * (a + b)
                    q, p = parts(math.exp(m))
                    a, b = (m, b) if p / q > target else (a, m)
                tau = math.exp(0.5 * (a + b))
    q, p = parts(tau)
    k = E_g_delta / q if tau == hi else E_g_rate / p
    return k, k * tau


def with_maxwell(model: LinearModel, elements: dict) -> LinearModel:
    """The model with a Maxwell element ``(k_M, c_M)`` across each named axle's suspension.

    ``elements``: ``{axle: (k_M [N/m], c_M [N·s/m])}``.  Each adds one state, the element's force
    ``z`` (compression +, pushing the bodies apart), ``ż = k_M (δ' − z/c_M)`` with ``δ'`` the
    compression rate of the axle's suspension force input (``<axle>_susp_force``, whose column of
    ``B``/``D`` carries a force of the opposite sign: tension +).  The result is for the spectral
    and ZOH paths (:func:`response_psd`, :func:`~truckride.modal.response.simulate_zoh`); it has no
    builder (no further :meth:`~LinearModel.with_damping`).
    """
    import dataclasses

    from truckride.modal.response import _stroke_rows, damper_input

    n = model.n_states
    items = list(elements.items())
    p = len(items)
    A = np.zeros((n + p, n + p))
    A[:n, :n] = model.A
    C = np.zeros((model.C.shape[0], n + p))
    C[:, :n] = model.C
    for i, (a, (kM, cM)) in enumerate(items):
        j = model.inputs.index(damper_input(model, a))
        _, rr = _stroke_rows(model, j)
        A[:n, n + i] = -model.B[:, j]
        C[:, n + i] = -model.D[:, j]
        A[n + i, :n] = float(kM) * rr
        A[n + i, n + i] = -float(kM) / float(cM)
    B = np.vstack([model.B, np.zeros((p, model.B.shape[1]))])
    return dataclasses.replace(model, A=A, B=B, C=C, states=model.states + tuple(f"{a}_maxwell_force" for a, _ in items),
                               meta=dict(model.meta), builder=None)


def fancher_linearization(S_delta, f, friction_force: float, beta: float, **sample) -> dict:
    """Statistical linearisation of Fancher's law under a Gaussian deflection of PSD ``S_delta``.

    Returns ``{"k_eq", "c_eq", "maxwell": (k_M, c_M), "sigma_delta", "sigma_v"}``: the
    frequency-independent least-squares pair ``k_eq = E[gδ]/σ_δ²``, ``c_eq = E[gδ']/σ_v²`` and the
    Maxwell element with the same two moments (module notes), the moments from
    :func:`fancher_moments` (``sample``: its ``duration``, ``fs``, ``seed``).
    """
    mo = fancher_moments(S_delta, f, friction_force, beta, **sample)
    sd, sv = mo["sigma_delta"], mo["sigma_v"]
    return {"k_eq": mo["E_g_delta"] / sd**2, "c_eq": mo["E_g_rate"] / sv**2,
            "maxwell": maxwell_from_moments(S_delta, f, mo["E_g_delta"], mo["E_g_rate"]),
            "sigma_delta": sd, "sigma_v": sv}


def _equivalent_fancher(model, speed, gd_n0, f, w, band, Ff, rtol, max_iter) -> EquivalentFriction:
    """Fixed point of :func:`equivalent_friction` with Fancher axles (Maxwell) and Coulomb axles (c_eq).

    Plain iteration from the friction-free model, each step the geometric mean of the old and new
    parameters (the map of the Maxwell pair is not monotone in both, so it is relaxed); stops
    when every parameter moves by less than ``rtol`` (floored at 1e-5: the moments come from a
    fixed sample, so the map is deterministic but only smooth to its sampling noise).
    """
    kinds = friction_models(model)
    fan = {a: kinds[a][1] for a in Ff if kinds[a][0] == "fancher"}
    cou = [a for a in Ff if a not in fan]
    names = [f"{a}_susp_defl" for a in Ff] + [f"{a}_susp_rate" for a in Ff]
    tol = max(rtol, 1e-5)
    par = {}
    cur = model
    for it in range(1, max_iter + 1):
        S, _ = response_psd(cur, f, speed, gd_n0, outputs=names, w=w, band=band)
        sig = {a: float(np.sqrt(np.trapezoid(S[:, len(Ff) + j], f))) for j, a in enumerate(Ff)}
        new, lin = {}, {}
        for j, a in enumerate(Ff):
            if a in fan:
                lin[a] = fancher_linearization(S[:, j], f, Ff[a], fan[a])
                new[a] = lin[a]["maxwell"]
            else:
                new[a] = (statistical_linearization_damping(Ff[a], sig[a]),)
        done = bool(par) and all(abs(x / y - 1.0) <= tol for a in Ff for x, y in zip(new[a], par[a], strict=True))
        par = new if not par else {a: tuple(math.sqrt(x * y) for x, y in zip(new[a], par[a], strict=True))
                                   for a in Ff}
        cur = model.with_damping({f"{a}_susp": par[a][0] for a in cou}) if cou else model
        cur = with_maxwell(cur, {a: par[a] for a in fan})
        if done:
            c_eq = {a: (lin[a]["c_eq"] if a in fan else par[a][0]) for a in Ff}
            return EquivalentFriction(cur, c_eq, sig, it, {a: lin[a]["k_eq"] for a in fan},
                                      {a: par[a] for a in fan})
    raise InputError(f"equivalent Fancher friction did not settle in max_iter = {max_iter} iterations; "
                     f"allowed: a larger max_iter")
