"""Warnings when a run leaves the range its model is valid in: pure functions of a run's Signals.

A linear spring, a point-contact tire that may lift off, a suspension without stops: each model
of truckride holds only over a range of motion, and a rough road at speed can leave it while the
run still prints comfort numbers.  These checks read a finished run's
:class:`~truckride.signals.Signals` (no simulation, no MuJoCo) and return one line per finding,
an empty list when nothing applies, for the command line's text and JSON (a ``warnings`` list)
and for an experiment's result row (issue 11, point 6).

Checks
------
MuJoCo truck (:func:`truck_range_warnings`; channels of :mod:`truckride.truck.record`):

* **tire lift-off**, per corner: the fraction of samples with ``tire_<corner>_force`` ≤ 0 (the
  road-follower tire's force range ends at 0: the wheel is off the ground, so the point-contact
  tire and the road input it sees no longer describe the wheel);
* **travel beyond the clearances**, per corner: ``susp_<corner>_defl`` (compression from static)
  above ``SuspensionParams.bump_clearance`` or below −``rebound_clearance``: stop contact where
  the axle has stops (``bump_stop_rate``/``rebound_stop_rate`` > 0); without them the linear leaf
  goes through where a real axle meets its bump stop or rebound strap;
* **seat end-stop contact**: ``seat_travel`` (seat suspension from mid-ride, positive up) beyond
  ± ``SeatParams.clearance`` (``stroke/2``): the fraction of samples on the bottom buffer and on
  the top stop (:func:`seat_stop_fractions`) — stop contact where the seat has end-stops
  (``stop_rate`` > 0), else travel the seat's linear spring goes through where a real seat hits
  its buffers.  A seat on its stops is a jolt the comfort numbers of a linear seat do not show;
* **non-stationary response**, per acceleration channel (``*_acc_{x,y,z}``: frame, axle, cab
  floor, seat, driver; unweighted, since the defect is the model's whatever weighting a report
  applies): the 10-s window r.m.s. values after the run-in have a Mann–Kendall trend, a spread
  above what a stationary Gaussian response of the channel's own statistical bandwidth gives, or
  a correlation time beyond the window (:func:`truckride.comfort.stationarity.assess`; the
  derivation is there).  Only for drives with at least :data:`STATIONARITY_MIN_WINDOWS` = 6
  windows after the run-in (62 s at the default 2 s run-in): fewer windows leave the range bound
  wide and the trend test without power.  The false-alarm probability is
  :data:`STATIONARITY_ALPHA` = 1 % per drive, split over its channels (Bonferroni), so a drive of a
  stationary truck warns in at most 1 % of roads whichever number of channels it records; with
  30 channels the trend test can reject from 8 windows on (smallest p of N windows 2/N!).

Linear modal models (:func:`modal_range_warnings`: the pitch-plane truck,
:func:`truckride.modal.build_pitch_plane`, and the quarter car,
:func:`truckride.modal.quarter_car.build_quarter_car`), whose outputs are dynamic parts about the
static equilibrium:

* **negative tire force**: static wheel load + dynamic tire force < 0 (the linear tire pulls the
  wheel to the road; the result past that instant is not a truck's);
* **deflection beyond the linear range**: a suspension's dynamic deflection beyond its bump or
  rebound clearance.

The static loads come from the model itself, ``K q = −g M r``
(:meth:`truckride.modal.system.LinearModel.static_response`), so the check needs the model,
not the parameters.  Clearances: the pitch-plane model's parameter set (``meta["params_object"]``);
the quarter car's parameters have none, so it uses
:data:`~truckride.params.vehicle.DEFAULT_BUMP_CLEARANCE` / ``DEFAULT_REBOUND_CLEARANCE``
(or ``clearances=``).  The same checks on a quarter-car study run (analytic or MuJoCo,
``travel`` extension-positive): :func:`truckride.modal.quarter_car.quarter_car_range_warnings`.

Not checked in the modal models: the seat suspension (the linear seat has neither the seat's
friction nor its end-stops, so its travel is not the seat's: on class C at 60 km/h the
frictionless linear seat passes ±``SeatParams.clearance`` 0.1–0.4 % of the time where the
MuJoCo truck's seat, with its friction, stays inside; the MuJoCo truck checks the seat) and the
cargo-body mounts (their parameters give no clearance).

Spectral path (:func:`modal_spectral_warnings`, :func:`modal_spectral_range`): no time history,
only each output's r.m.s. ``σ`` from the road PSD
(:attr:`truckride.modal.spectral.SpectralComfort.rms`).  **Assumption**: the response of the
linear model to the Gaussian ISO 8608 road is a zero-mean stationary Gaussian process, so the
fraction of time beyond a level ``a > 0`` is ``P = Q(a/σ) = ½ erfc(a/(σ√2))``
(:func:`gaussian_exceedance`): the tire force negative with ``P = Q(F_static/σ_F)``, the
deflection beyond the bump (rebound) clearance with ``P = Q(bump/σ_d)`` (``Q(rebound/σ_d)``).
A line is given where ``P`` ≥ :data:`SPECTRAL_MIN_PROBABILITY`.

Rig (:func:`rig_range_warnings`, :func:`rig_warnings_from_stats`): the thesis ch. 5 rig's tire
off the cam (its unilateral tire models the lift-off; with ``unilateral_tire=False`` the linear
tire's negative force); the damper's travel against a stroke only where the caller gives one
(``stroke=``): :class:`~truckride.rig.params.RigParams` and
:class:`~truckride.damper.BoucWenParams` hold no stroke and the leaf no clearance.

Fractions are of the samples given (the commands pass the record they evaluate, after the
run-in, as for the truck).  Percentages print with 3 significant digits.
"""

from __future__ import annotations

import re

import numpy as np

from truckride.errors import InputError
from truckride.params.vehicle import DEFAULT_BUMP_CLEARANCE, DEFAULT_REBOUND_CLEARANCE, GRAVITY

__all__ = ["truck_range_warnings", "truck_warnings_from_stats", "acc_stationarity", "STATIONARITY_ALPHA",
           "STATIONARITY_MIN_WINDOWS", "modal_range_warnings", "lift_off_fractions",
           "travel_excursions", "seat_stop_fractions"]

_TIRE = re.compile(r"^tire_(.+)_force$")
_ACC = re.compile(r"_acc_[xyz]$")

#: false-alarm probability of the stationarity warning per drive (Bonferroni over its channels)
STATIONARITY_ALPHA = 0.01
#: fewest 10-s windows after the run-in for which a drive is judged for stationarity
STATIONARITY_MIN_WINDOWS = 6


def _pct(frac: float) -> str:
    return f"{100.0 * frac:.3g} %"


def lift_off_fractions(signals) -> dict[str, float]:
    """Fraction of samples [-] with the tire force ≤ 0, per corner of a MuJoCo truck run.

    Parameters
    ----------
    signals : truckride.signals.Signals
        With channels ``tire_<corner>_force`` [N].

    Returns
    -------
    dict
        ``{corner: fraction}`` for every corner found, front to rear as recorded.
    """
    out = {}
    for name in signals.names:
        m = _TIRE.match(name)
        if m:
            out[m.group(1)] = float(np.mean(signals[name] <= 0.0))
    return out


def travel_excursions(defl, bump: float, rebound: float) -> tuple[float, float]:
    """Fractions of samples [-] beyond the bump clearance (``defl > bump``) and beyond the
    rebound clearance (``defl < −rebound``); ``defl`` compression-positive [m]."""
    d = np.asarray(defl, float)
    return float(np.mean(d > bump)), float(np.mean(d < -rebound))


def seat_stop_fractions(travel, clearance: float) -> tuple[float, float]:
    """Fractions of samples [-] with the seat beyond its bottom end-stop (``travel < −clearance``)
    and beyond its top end-stop (``travel > clearance``); ``travel`` positive up from mid-ride [m]."""
    t = np.asarray(travel, float)
    return float(np.mean(t < -clearance)), float(np.mean(t > clearance))


def _travel_lines(what: str, defl, bump: float, rebound: float, consequence, consequence_rebound=None) -> list[str]:
    d = np.asarray(defl, float)
    f_bump, f_reb = travel_excursions(d, bump, rebound)
    out = []
    if f_bump > 0.0:
        out.append(f"{what} compressed beyond its bump clearance {bump:g} m {_pct(f_bump)} of the time "
                   f"(max {float(d.max()):.3g} m): {consequence}")
    if f_reb > 0.0:
        out.append(f"{what} extended beyond its rebound clearance {rebound:g} m {_pct(f_reb)} of the time "
                   f"(max {float(-d.min()):.3g} m): {consequence_rebound or consequence}")
    return out


def truck_range_warnings(signals, params) -> list[str]:
    """Range warnings of a MuJoCo truck run: tire lift-off and suspension travel, per corner.

    Parameters
    ----------
    signals : truckride.signals.Signals
        A drive's output (:func:`truckride.truck.record.to_signals`): ``tire_<corner>_force`` [N],
        ``susp_<corner>_defl`` [m] (compression from static); corners ``<axle>_<side>``; and
        ``seat_travel`` [m] (seat from mid-ride, positive up; not checked where missing).
    params : truckride.params.VehicleParams
        The truck that ran (its axles' ``suspension.bump_clearance`` / ``rebound_clearance``, its
        seat's ``clearance`` and ``stop_rate``).

    Returns
    -------
    list of str
        One line per finding, corners front to rear; empty when the run stayed in range.

    Examples
    --------
    >>> truck_range_warnings(sig, params)                                # doctest: +SKIP
    ['tire front_L off the ground 31.2 % of the time (tire force <= 0 N): ...', ...]
    """
    axles = {a.name: a for a in params.axles}
    lift = lift_off_fractions(signals)
    travel = {}
    for corner in lift:
        ch = f"susp_{corner}_defl"
        axle = axles.get(corner.rsplit("_", 1)[0])
        if ch not in signals or axle is None:
            continue
        d = np.asarray(signals[ch], float)
        f_bump, f_reb = travel_excursions(d, axle.suspension.bump_clearance, axle.suspension.rebound_clearance)
        travel[corner] = (f_bump, f_reb, float(d.max()), float(-d.min()))
    seat = None
    if "seat_travel" in signals:
        st = np.asarray(signals["seat_travel"], float)
        seat = (*seat_stop_fractions(st, params.seat.clearance), float(-st.min()), float(st.max()))
    return truck_warnings_from_stats(lift, travel, params, seat=seat, stationarity=acc_stationarity(signals))


def acc_stationarity(signals, *, window_s: float | None = None, alpha: float = STATIONARITY_ALPHA) -> dict:
    """Stationarity of every acceleration channel of a truck run (module docstring).

    Parameters
    ----------
    signals : truckride.signals.Signals
        The evaluated record (after the run-in); channels ``*_acc_{x,y,z}`` [m/s²].
    window_s : float, optional
        Window T [s] (default :data:`truckride.comfort.stationarity.WINDOW_S`, 10 s).
    alpha : float
        False-alarm probability of the whole run, split evenly over its channels.

    Returns
    -------
    dict of str -> StationarityResult
        Per channel in recorded order; empty when the record holds fewer than
        :data:`STATIONARITY_MIN_WINDOWS` windows.
    """
    from truckride.comfort.stationarity import WINDOW_S, WindowStats

    T = WINDOW_S if window_s is None else window_s
    names = [n for n in signals.names if _ACC.search(n)]
    if not names or len(signals.t) < STATIONARITY_MIN_WINDOWS * round(T * signals.fs):
        return {}
    w = WindowStats(signals.fs, len(names), T)
    w.update(np.column_stack([signals[n] for n in names]))
    return dict(zip(names, w.result(alpha=alpha / len(names)), strict=True))


def truck_warnings_from_stats(lift_off: dict, travel: dict, params, seat=None, stationarity=None) -> list[str]:
    """:func:`truck_range_warnings` from statistics gathered elsewhere (a streamed drive's sums).

    Parameters
    ----------
    lift_off : dict of str -> float
        Fraction of samples with the tire force ≤ 0 per corner [-].
    travel : dict of str -> (float, float, float, float)
        Per corner: fractions beyond the bump and the rebound clearance [-], the largest
        compression and the largest extension from static [m].
    params : VehicleParams
    seat : (float, float, float, float), optional
        Fractions of samples on the seat's bottom and top end-stop [-]
        (:func:`seat_stop_fractions`), the largest travel down and up from mid-ride [m].
    stationarity : dict of str -> StationarityResult, optional
        Per acceleration channel (:func:`acc_stationarity`, or
        :class:`~truckride.comfort.stationarity.WindowStats` of a streamed drive): one line
        "non-stationary response in CHANNEL (window r.m.s. from A to B m/s^2): why" for each
        channel judged not stationary.
    """
    axles = {a.name: a for a in params.axles}
    out = []
    for corner, frac in lift_off.items():
        if frac > 0.0:
            out.append(f"tire {corner} off the ground {_pct(frac)} of the time (tire force <= 0 N): the "
                       f"tire no longer follows the road there and carries no vertical or lateral force")
    for corner, (f_bump, f_reb, comp, ext) in travel.items():
        axle = axles.get(corner.rsplit("_", 1)[0])
        if axle is None:
            continue
        s = axle.suspension
        # with a stop (truckride.truck.subsystems.stops) beyond the clearance is stop contact
        if f_bump > 0.0:
            out.append(f"suspension {corner} compressed beyond its bump clearance {s.bump_clearance:g} m "
                       f"{_pct(f_bump)} of the time (max {comp:.3g} m): "
                       + ("on its bump stop" if s.bump_stop_rate > 0 else "the leaf has no stop in this model"))
        if f_reb > 0.0:
            out.append(f"suspension {corner} extended beyond its rebound clearance {s.rebound_clearance:g} m "
                       f"{_pct(f_reb)} of the time (max {ext:.3g} m): "
                       + ("on its rebound stop" if s.rebound_stop_rate > 0 else "the leaf has no stop in this model"))
    if seat is not None:
        f_bot, f_top, down, up = seat
        sp = params.seat
        what = "on its buffer" if sp.stop_rate > 0 else "the seat has no end-stop in this model"
        if f_bot > 0.0:
            out.append(f"seat on its bottom end-stop {_pct(f_bot)} of the time (travel beyond {sp.clearance:g} m "
                       f"below mid-ride, max {down:.3g} m): {what}")
        if f_top > 0.0:
            out.append(f"seat on its top end-stop {_pct(f_top)} of the time (travel beyond {sp.clearance:g} m "
                       f"above mid-ride, max {up:.3g} m): {what}")
    for ch, r in (stationarity or {}).items():
        if not r.stationary:
            rms = r.window_rms
            why = r.reason.split(": ", 1)[-1]
            out.append(f"non-stationary response in {ch} (window r.m.s. from {float(rms.min()):.3g} to "
                       f"{float(rms.max()):.3g} m/s^2 over {rms.size} windows of {r.window_s:g} s): {why}")
    return out


def _modal_elements(model) -> list[tuple[str, str, str]]:
    """(label, tire-force output, suspension-deflection output) per wheel station of a modal model."""
    if model.meta.get("model") == "quarter_car":
        return [("quarter car", "tire_force", "susp_defl")]
    return [(a, f"{a}_tire_force", f"{a}_susp_defl") for a in model.meta.get("axles", [])]


def modal_range_warnings(signals, model, *, clearances: dict | None = None) -> list[str]:
    """Range warnings of a linear modal run: negative tire force and deflection beyond the linear range.

    Parameters
    ----------
    signals : truckride.signals.Signals
        Outputs of :func:`truckride.modal.response.drive` (or ``simulate_zoh``/``simulate_ivp``)
        on ``model``: ``<axle>_tire_force`` [N] and ``<axle>_susp_defl`` [m] (pitch-plane truck)
        or ``tire_force`` / ``susp_defl`` (quarter car), dynamic parts, compression positive.
        Missing channels are not checked.
    model : truckride.modal.system.LinearModel
        The model that ran (its static wheel loads and, for the pitch-plane truck, its
        parameter set's clearances).
    clearances : dict, optional
        ``{label: (bump, rebound)}`` [m] overriding the clearances, ``label`` the axle name or
        ``"quarter car"``.

    Returns
    -------
    list of str
        One line per finding; empty when the run stayed in range.

    Raises
    ------
    InputError
        A clearance ≤ 0.
    """
    static = model.static_response(model.gravity_load(GRAVITY))
    out = []
    for label, tire, susp in _modal_elements(model):
        if tire in signals:
            f_total = static[tire] + signals[tire]
            frac = float(np.mean(f_total < 0.0))
            if frac > 0.0:
                out.append(f"linear model: {label} tire force negative {_pct(frac)} of the time "
                           f"(static {static[tire]:.4g} N + dynamic, min {float(f_total.min()):.4g} N): the tire "
                           f"would lift off, the linear result is not valid there")
        if susp in signals:
            bump, reb = _modal_clearances(model, label, clearances)
            out += _travel_lines(f"linear model: {label} suspension", signals[susp], bump, reb,
                                 "beyond the linear range of the model")
    return out


def _modal_clearances(model, label: str, clearances: dict | None) -> tuple[float, float]:
    """(bump, rebound) clearance [m] of a modal model's wheel station ``label``: ``clearances``,
    else the parameter set's axle, else the defaults; InputError for one ≤ 0."""
    p = model.meta.get("params_object")
    axles = {a.name: a for a in p.axles} if p is not None and hasattr(p, "axles") else {}
    if clearances is not None and label in clearances:
        bump, reb = (float(v) for v in clearances[label])
    elif label in axles:
        s = axles[label].suspension
        bump, reb = s.bump_clearance, s.rebound_clearance
    else:
        bump, reb = DEFAULT_BUMP_CLEARANCE, DEFAULT_REBOUND_CLEARANCE
    if not (bump > 0.0 and reb > 0.0):
        raise InputError(f"clearances[{label!r}] must be > 0 m, got ({bump:g}, {reb:g})")
    return bump, reb


def modal_range_outputs(model) -> list[str]:
    """The outputs of a modal model that :func:`modal_range_warnings` and
    :func:`modal_spectral_warnings` read (tire forces and suspension deflections), in model order:
    what to request from :func:`truckride.modal.response.simulate_zoh` or
    :func:`truckride.modal.spectral.spectral_comfort` besides the accelerations."""
    names = {n for _, tire, susp in _modal_elements(model) for n in (tire, susp)}
    return [o for o in model.outputs if o in names]


#: [-] the smallest Gaussian exceedance probability a spectral range warning reports: one sample
#: in 10 000, what one sample beyond the level is of a 20 s record at 500 Hz (the time-domain
#: check warns from one sample); far out in the tail the Gaussian assumption, not the linear
#: model, would decide the number
SPECTRAL_MIN_PROBABILITY = 1e-4


def gaussian_exceedance(level: float, sigma: float) -> float:
    """Probability [-] that a zero-mean Gaussian of standard deviation ``sigma`` exceeds ``level``.

    ``P(x > a) = Q(a/σ) = ½ erfc(a / (σ √2))``; with ``σ = 0`` (no response) 1 for ``a < 0``
    and 0 otherwise.

    Parameters
    ----------
    level : float
        The level ``a`` [unit of x].
    sigma : float
        Standard deviation ``σ`` ≥ 0 [unit of x].

    Raises
    ------
    InputError
        ``sigma`` negative or not finite, ``level`` not finite.

    Examples
    --------
    >>> round(gaussian_exceedance(1.0, 1.0), 6)     # Q(1)
    0.158655
    """
    import math

    a, s = float(level), float(sigma)
    if not (math.isfinite(s) and s >= 0.0):
        raise InputError(f"sigma must be a finite number >= 0, got {s:g}")
    if not math.isfinite(a):
        raise InputError(f"level must be finite, got {a:g}")
    if s == 0.0:
        return 1.0 if a < 0.0 else 0.0
    return 0.5 * math.erfc(a / (s * math.sqrt(2.0)))


def modal_spectral_range(rms, model, *, clearances: dict | None = None) -> dict:
    """Gaussian exceedance probabilities of a modal model's tire forces and deflections.

    Assumes the response to the Gaussian ISO 8608 road is zero-mean stationary Gaussian (a
    linear model on a Gaussian input), so the fraction of time beyond a level ``a`` is
    ``Q(a/σ)`` (:func:`gaussian_exceedance`) with ``σ`` the output's r.m.s. from the road PSD.

    Parameters
    ----------
    rms : mapping or truckride.modal.spectral.SpectralComfort
        Output name -> r.m.s. [unit] (``SpectralComfort.rms``, or the result itself) with the
        outputs of :func:`modal_range_outputs`; missing ones are not checked.
    model : truckride.modal.system.LinearModel
        The model (static wheel loads, clearances as :func:`modal_range_warnings`).
    clearances : dict, optional
        As :func:`modal_range_warnings`.

    Returns
    -------
    dict
        Per wheel station label: ``static_tire_force_n`` [N], ``tire_force_rms_n`` [N],
        ``p_tire_force_negative`` = Q(F_static/σ_F) [-]; ``susp_defl_rms_m`` [m],
        ``bump_clearance_m``, ``rebound_clearance_m`` [m], ``p_beyond_bump`` = Q(bump/σ_d),
        ``p_beyond_rebound`` = Q(rebound/σ_d) [-] (keys of the outputs present).
    """
    rms = getattr(rms, "rms", rms)
    static = model.static_response(model.gravity_load(GRAVITY))
    out = {}
    for label, tire, susp in _modal_elements(model):
        row = {}
        if tire in rms:
            f0, s = float(static[tire]), float(rms[tire])
            row.update(static_tire_force_n=f0, tire_force_rms_n=s, p_tire_force_negative=gaussian_exceedance(f0, s))
        if susp in rms:
            bump, reb = _modal_clearances(model, label, clearances)
            s = float(rms[susp])
            row.update(susp_defl_rms_m=s, bump_clearance_m=bump, rebound_clearance_m=reb,
                       p_beyond_bump=gaussian_exceedance(bump, s), p_beyond_rebound=gaussian_exceedance(reb, s))
        if row:
            out[label] = row
    return out


def modal_spectral_warnings(rms, model, *, clearances: dict | None = None,
                            min_probability: float = SPECTRAL_MIN_PROBABILITY) -> list[str]:
    """Range warnings of a modal model from its spectral response (no time history).

    The Gaussian exceedance probabilities of :func:`modal_spectral_range` (the response to the
    Gaussian road taken as a zero-mean stationary Gaussian process): a line where the tire
    force is negative with ``P = Q(F_static/σ_F)`` ≥ ``min_probability``, and where the
    deflection passes its bump or rebound clearance with ``P = Q(clearance/σ_d)`` ≥
    ``min_probability``.

    Parameters
    ----------
    rms : mapping or truckride.modal.spectral.SpectralComfort
        Output name -> r.m.s. (see :func:`modal_spectral_range`).
    model : truckride.modal.system.LinearModel
    clearances : dict, optional
        As :func:`modal_range_warnings`.
    min_probability : float
        Smallest probability reported, in (0, 1) [-] (default :data:`SPECTRAL_MIN_PROBABILITY`).

    Returns
    -------
    list of str
        One line per finding; empty when every probability is below ``min_probability``.

    Raises
    ------
    InputError
        ``min_probability`` outside (0, 1); a clearance ≤ 0.
    """
    if not 0.0 < float(min_probability) < 1.0:
        raise InputError(f"min_probability must be in (0, 1), got {min_probability:g}")
    out = []
    gauss = "the response taken as a zero-mean Gaussian"
    for label, r in modal_spectral_range(rms, model, clearances=clearances).items():
        p = r.get("p_tire_force_negative", 0.0)
        if p >= min_probability:
            out.append(f"linear model (spectral): {label} tire force negative with probability {_pct(p)} "
                       f"(dynamic r.m.s. {r['tire_force_rms_n']:.4g} N, static {r['static_tire_force_n']:.4g} N; "
                       f"P = Q(F_static/sigma_F), {gauss}): the tire would lift off, the linear result is not "
                       f"valid there")
        for side, key, what in (("bump", "p_beyond_bump", "compressed beyond"),
                                ("rebound", "p_beyond_rebound", "extended beyond")):
            p = r.get(key, 0.0)
            if p >= min_probability:
                out.append(f"linear model (spectral): {label} suspension {what} its {side} clearance "
                           f"{r[f'{side}_clearance_m']:g} m with probability {_pct(p)} (deflection r.m.s. "
                           f"{r['susp_defl_rms_m']:.3g} m; P = Q({side}/sigma), {gauss}): beyond the linear "
                           f"range of the model")
    return out


def rig_warnings_from_stats(contact_loss: float, damper_travel: float, *, unilateral: bool = True,
                            stroke: float | None = None) -> list[str]:
    """Range warnings of a thesis ch. 5 rig run from its statistics.

    Parameters
    ----------
    contact_loss : float
        Fraction of samples with the tire off the cam (total tire force ≤ 0) [-]
        (:attr:`truckride.rig.model.RigPSD.contact_loss`).
    damper_travel : float
        Largest |suspension extension| from static [m] (``RigPSD.damper_travel``).
    unilateral : bool
        The tire was unilateral (it leaves the cam, as modelled); False: the linear, bilateral
        tire, whose negative force is outside its range.
    stroke : float, optional
        Half-stroke of the damper from mid-stroke [m]; not checked when None (the rig's
        parameters hold no stroke: nothing is assumed).

    Returns
    -------
    list of str
    """
    out = []
    if contact_loss > 0.0:
        if unilateral:
            out.append(f"tire off the cam {_pct(contact_loss)} of the time (tire force <= 0 N): the wheel bounces "
                       f"off the cam there, the cam lift no longer drives it")
        else:
            out.append(f"linear model: rig tire force negative {_pct(contact_loss)} of the time: the bilateral "
                       f"tire pulls the wheel to the cam, the linear result is not valid there")
    if stroke is not None:
        if not float(stroke) > 0.0:
            raise InputError(f"stroke must be > 0 m, got {float(stroke):g}")
        if damper_travel > stroke:
            out.append(f"damper travel {damper_travel:.3g} m from mid-stroke beyond its stroke +/-{stroke:g} m: the "
                       f"model has no end-stop")
    return out


def rig_range_warnings(signals, *, stroke: float | None = None) -> list[str]:
    """Range warnings of a rig run (:func:`truckride.rig.simulate_rig`): tire off the cam, and
    the damper beyond ``stroke`` where one is given (:func:`rig_warnings_from_stats`).

    Parameters
    ----------
    signals : truckride.signals.Signals
        ``contact`` [1/0], ``susp_ext`` [m] and meta ``unilateral_tire``; pass the analysed
        record (after the run-in).
    stroke : float, optional
        Half-stroke from mid-stroke [m].
    """
    contact = np.asarray(signals["contact"], float)
    ext = np.asarray(signals["susp_ext"], float)
    return rig_warnings_from_stats(float(np.mean(contact < 0.5)), float(np.abs(ext).max()) if ext.size else 0.0,
                                   unilateral=bool(signals.meta.get("unilateral_tire", True)), stroke=stroke)


__all__ += ["modal_range_outputs", "gaussian_exceedance", "modal_spectral_range",
            "modal_spectral_warnings", "SPECTRAL_MIN_PROBABILITY", "rig_range_warnings", "rig_warnings_from_stats"]
