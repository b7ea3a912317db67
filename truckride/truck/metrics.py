"""The numbers of one drive, computed in one place from its Signals.

``truckride drive`` (its report and ``--json``), every campaign run
(:mod:`truckride.experiments.drive`), the library call :func:`truckride.truck.drive.seat_report`
and a route's segments (:mod:`truckride.experiments.route`) all judge a drive with
:func:`evaluate_drive`, so their numbers agree bit for bit:

* after the run-in, ISO 2631-1 at the seat in x, y, z (Wd, Wd, Wk; :func:`truckride.comfort.evaluate`:
  a_w, VDV, MTVV, crest factor) and the vibration total value a_v (Annex C, comfort k factors);
* the vertical a_w (Wk) of every body segment and frame station (:func:`segment_channels`), and on
  request their horizontal a_w (:meth:`DriveEvaluation.segment_reports`: ISO 2631-1 weighting of the
  segment's measurement location, :data:`SEGMENT_LOCATION`) and the head's VDV per axis;
* per corner, from the same evaluated span (:class:`DriveEvaluation` methods): the dynamic load
  coefficient of the tire force (std / mean), the share of samples with the tire off the road,
  the largest leaf deflection from static; and the ISO 2631-5 daily dose of the seat, 2004 edition
  (:meth:`DriveEvaluation.shock_dose`) and 2018 edition (:meth:`DriveEvaluation.shock_dose_2018`, with
  the driver's body mass and sex, :func:`occupant_body`; both editions side by side:
  :func:`iso2631_5_editions`);
* per axle (:func:`axle_table`, ``drive --json``'s ``axles``): its unit and station, its static spring
  load, the dynamic load coefficient of the axle's total tire force (Cebon's DLC: std / mean of the sum
  over its corners), the suspension travel from static (min, max, rms over its corners) and the
  contacts with its bump and rebound stops; and the vehicle (:func:`vehicle_summary`: name, mass with
  the driver, units).

Weightings of the body segments (ISO 2631-1:1997 Tables 1 and 2, clause 8.2.2, comfort of a seated
person; :mod:`truckride.comfort.iso2631`):

* z: Wk for every segment and station, as the drive has always reported it (``segments_z_a_w``);
* x, y by the ISO 2631-1 location closest to the segment (:data:`SEGMENT_LOCATION`): the pelvis sits on
  the seat surface (Wd, Wd); the torso is measured where it meets the seat-back (x Wc, y Wd: the
  standard's seat-back weightings); the cab floor is the floor under the feet (Wk, Wk). ISO 2631-1 has
  no location for the head of a seated person (its Wj is for the head of a recumbent one), so the head
  takes the seat-surface weightings (Wd, Wd; z Wk as before); the frame stations carry no person and
  take the seat-surface weightings as their z does (Wk), so that they compare with the seat.

A drive of hours is judged while it runs instead (:func:`truckride.truck.longdrive.drive_streamed`,
IIR weighting); its numbers are those of the streaming evaluation, not of this module.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["SEAT", "DRIVER_SEGMENTS", "SEGMENT_LOCATION", "DriveEvaluation", "evaluate_drive", "segment_channels",
           "segment_location", "segment_weightings", "occupant_body", "iso2631_5_editions", "axle_table",
           "axle_table_lines", "stop_contacts", "vehicle_summary", "bogie_table", "coupling_table",
           "linkage_lines"]

#: Seat channels and their ISO 2631-1 axes.
SEAT = {"seat_acc_x": "x", "seat_acc_y": "y", "seat_acc_z": "z"}
#: Body segments judged besides the frame stations (where the truck has them).
DRIVER_SEGMENTS = ("driver_pelvis", "driver_torso", "driver_head", "cab_floor")
#: ISO 2631-1 measurement location (:data:`truckride.comfort.iso2631.LOCATIONS`) whose weightings judge a
#: body segment's x and y axes (module docstring); a segment not named here (the frame stations) takes
#: ``"seat"``. The z axis is Wk ("seat") for every segment.
SEGMENT_LOCATION = {"driver_pelvis": "seat", "driver_torso": "backrest", "driver_head": "seat", "cab_floor": "feet"}


def segment_location(segment: str, axis: str) -> str:
    """The ISO 2631-1 location (``seat``, ``backrest``, ``feet``) whose weighting judges ``axis`` of
    ``segment`` (``driver_torso``, ``frame_mid``, ...): ``"seat"`` (Wk) for z, :data:`SEGMENT_LOCATION`
    for x and y."""
    return "seat" if axis == "z" else SEGMENT_LOCATION.get(segment, "seat")


def segment_weightings(segment: str) -> dict:
    """``{"x": ..., "y": ..., "z": ...}``: the ISO 2631-1 weighting of each axis of ``segment``."""
    from truckride.comfort.iso2631 import default_weighting

    return {ax: default_weighting(ax, "seated", segment_location(segment, ax)) for ax in "xyz"}


def segment_channels(sig, params=None, axis: str = "z") -> list[str]:
    """The vertical acceleration channels judged per body segment: the driver's pelvis, torso and
    head, the cab floor (where there is a cab), then the frame stations front to rear
    (``frame_<axle>`` at the axles, ``frame_mid`` at half the frame length; channel order when
    ``params`` is not given). ``axis`` ``"x"`` or ``"y"``: the same segments' channels of that axis."""
    names = set(sig.names)
    out = [f"{s}_acc_{axis}" for s in DRIVER_SEGMENTS if f"{s}_acc_{axis}" in names]
    frame = [n for n in sig.names if n.startswith("frame_") and n.endswith(f"_acc_{axis}")]
    if params is not None:
        x = ({f"frame_{a.name}_acc_{axis}": a.x for a in params.axles}
             | {f"frame_mid_acc_{axis}": params.frame.length / 2})
        frame.sort(key=lambda n: x.get(n, np.inf))
    return out + frame


@dataclass
class DriveEvaluation:
    """ISO 2631-1 judgement of a drive after its run-in, and the per-corner numbers of the same span.

    Attributes
    ----------
    ev : truckride.signals.Signals
        The signals after the run-in.
    seat : dict of str -> ComfortReport
        ``seat_acc_x``, ``seat_acc_y``, ``seat_acc_z`` (:data:`SEAT`).
    a_v : float
        Vibration total value of the seat [m/s²] (ISO 2631-1 eq. 10, comfort k factors).
    segments : dict of str -> ComfortReport
        ``<segment>_acc_z`` → vertical (Wk) report of each body segment and frame station.
    """

    ev: object
    seat: dict
    a_v: float
    segments: dict
    _by_axis: dict = field(default_factory=dict, repr=False, compare=False)

    def segment_reports(self, axis: str) -> dict:
        """``<segment>_acc_<axis>`` → ISO 2631-1 report (no spectrum) of the segments of :attr:`segments`
        in ``axis``: ``"z"`` is :attr:`segments` itself (Wk); ``"x"``, ``"y"`` are evaluated on first
        use with the weighting of the segment's location (:func:`segment_location`; a segment without
        that channel is left out)."""
        if axis == "z":
            return self.segments
        if axis not in ("x", "y"):
            from truckride.errors import InputError

            raise InputError(f"segment axis must be x, y or z, got {axis!r}")
        if axis not in self._by_axis:
            from truckride.comfort import evaluate

            ev, names = self.ev, set(self.ev.names)
            segs = [ch[: -len("_acc_z")] for ch in self.segments]
            self._by_axis[axis] = {f"{s}_acc_{axis}": evaluate(ev[f"{s}_acc_{axis}"], ev.fs, axis=axis,
                                                                 location=segment_location(s, axis), spectrum=False)
                                   for s in segs if f"{s}_acc_{axis}" in names}
        return self._by_axis[axis]

    def segment_a_w(self, axis: str) -> dict:
        """``segment`` → a_w [m/s²] of ``axis`` (:meth:`segment_reports`; keys without ``_acc_<axis>``)."""
        return {ch[: -len(f"_acc_{axis}")]: r.a_w for ch, r in self.segment_reports(axis).items()}

    def head_vdv(self) -> dict:
        """``{"x", "y", "z"}`` → VDV [m/s^1.75] of the driver's head (its :meth:`segment_reports`
        weightings: Wd, Wd, Wk); empty without a head channel."""
        out = {}
        for ax in "xyz":
            r = self.segment_reports(ax).get(f"driver_head_acc_{ax}")
            if r is not None:
                out[ax] = r.vdv
        return out

    def axis(self, ax: str):
        """The seat's report of axis ``"x"``, ``"y"`` or ``"z"``."""
        return self.seat[f"seat_acc_{ax}"]

    def tire_dlc(self, corners) -> dict:
        """Dynamic load coefficient per corner: std / mean of ``tire_<c>_force`` [-]."""
        return {c: float(np.std(self.ev[f"tire_{c}_force"]) / np.mean(self.ev[f"tire_{c}_force"])) for c in corners}

    def tire_liftoff(self, corners) -> dict:
        """Share of samples with the tire force <= 0 per corner [-]."""
        return {c: float(np.mean(self.ev[f"tire_{c}_force"] <= 0.0)) for c in corners}

    def travel_peak(self, corners) -> dict:
        """Largest |leaf deflection from static| per corner [m]."""
        return {c: float(np.max(np.abs(self.ev[f"susp_{c}_defl"]))) for c in corners}

    def axle_dlc(self, corners) -> float:
        """Dynamic load coefficient of one axle [-]: std / mean of its total tire force, the sum of
        ``tire_<c>_force`` over its ``corners`` (Cebon's definition of an axle's DLC)."""
        f = np.sum([np.asarray(self.ev[f"tire_{c}_force"], float) for c in corners], axis=0)
        return float(np.std(f) / np.mean(f))

    def shock_dose(self, **daily):
        """ISO 2631-5:2004 daily dose of the seat (:func:`truckride.comfort.iso2631_5.shock_dose`;
        ``daily``: its ``exposure_time`` [s] or ``repeats``)."""
        from truckride.comfort.iso2631_5 import shock_dose

        ev = self.ev
        return shock_dose(ev["seat_acc_x"], ev["seat_acc_y"], ev["seat_acc_z"], ev.fs, **daily)

    def shock_dose_2018(self, *, body_mass: float, sex: str, start_age: float, years: int, days_per_year: float,
                        **daily):
        """ISO 2631-5:2018 daily dose, R and injury probability of the seat (z only;
        :func:`truckride.comfort.iso2631_5_2018.shock_dose_2018`; ``daily``: its ``exposure_time`` [s]
        or ``repeats``). Raises :class:`~truckride.errors.InputError` where the edition cannot judge
        the drive (sampling rate under 160 Hz, body mass or exposure outside its range)."""
        from truckride.comfort.iso2631_5_2018 import shock_dose_2018

        ev = self.ev
        return shock_dose_2018(ev["seat_acc_x"], ev["seat_acc_y"], ev["seat_acc_z"], ev.fs, body_mass=body_mass,
                               sex=sex, start_age=start_age, years=years, days_per_year=days_per_year, **daily)


def stop_contacts(defl, clearance: float, *, bump: bool = True) -> tuple[int, float]:
    """Contacts of one corner with a stop: ``(count, share)``.

    Parameters
    ----------
    defl : array_like
        Suspension deflection from static, compression positive [m] (``susp_<corner>_defl``).
    clearance : float
        Travel from static to the stop [m] (``bump_clearance`` or ``rebound_clearance``, > 0).
    bump : bool
        True: the bump stop (``defl > clearance``); False: the rebound stop (``defl < -clearance``).

    Returns
    -------
    count : int
        Times the corner came onto the stop (a sample beyond the clearance after one inside it; a
        record that starts on the stop counts once).
    share : float
        Share of the samples beyond the clearance [-].
    """
    d = np.asarray(defl, float)
    on = d > clearance if bump else d < -clearance
    if on.size == 0:
        return 0, 0.0
    count = int(on[0]) + int(np.count_nonzero(on[1:] & ~on[:-1]))
    return count, float(np.mean(on))


def axle_table(judged: DriveEvaluation, params, static_loads: dict, corners) -> list[dict]:
    """One row per axle of a drive, front to rear: what ``drive --json`` reports as ``axles``.

    Parameters
    ----------
    judged : DriveEvaluation
        The evaluated span of the drive (its ``tire_<c>_force`` [N] and ``susp_<c>_defl`` [m]).
    params : truckride.params.VehicleParams
        The truck that ran (axle names, units, stations, stop clearances).
    static_loads : dict
        Static spring load of each axle by name [N]: the built truck's
        :attr:`truckride.truck.builder.TruckSpec.static_loads` (the rigid-unit statics that set the
        preloads).
    corners : sequence of str
        The drive's corners ``<axle>_<side>``.

    Returns
    -------
    list of dict
        ``name``, ``unit`` (``"lead"`` or the trailer's name), ``x`` [m] (station, rearward from the
        lead frame's front), ``air`` (air-sprung), ``static_load_N`` [N] (spring load, ``static_loads``),
        ``mean_tire_force_N`` [N] (mean of the axle's total tire force over the evaluated span, the
        DLC's denominator), ``dlc`` [-] (:meth:`DriveEvaluation.axle_dlc`), ``travel_m`` = {``min``,
        ``max``, ``rms``} [m] (deflection from static over its corners, compression positive),
        ``bump_stop`` and ``rebound_stop`` = {``clearance_m``, ``contacts``, ``share``} (contacts
        summed over its corners, the largest corner's share of samples on the stop).
    """
    rows = []
    for a in params.axles:
        cs = [c for c in corners if c.rsplit("_", 1)[0] == a.name]
        if not cs:
            continue
        d = np.concatenate([np.asarray(judged.ev[f"susp_{c}_defl"], float) for c in cs])
        f = np.sum([np.asarray(judged.ev[f"tire_{c}_force"], float) for c in cs], axis=0)
        row = {"name": a.name, "unit": a.unit, "x": float(a.x), "air": bool(a.is_air),
               "static_load_N": float(static_loads[a.name]) if a.name in static_loads else None,
               "mean_tire_force_N": float(np.mean(f)), "dlc": judged.axle_dlc(cs),
               "travel_m": {"min": float(d.min()), "max": float(d.max()), "rms": float(np.sqrt(np.mean(d ** 2)))}}
        for key, clr, bump in (("bump_stop", a.suspension.bump_clearance, True),
                               ("rebound_stop", a.suspension.rebound_clearance, False)):
            hits = [stop_contacts(judged.ev[f"susp_{c}_defl"], clr, bump=bump) for c in cs]
            row[key] = {"clearance_m": float(clr), "contacts": int(sum(n for n, _ in hits)),
                        "share": float(max(sh for _, sh in hits))}
        rows.append(row)
    return rows


def axle_table_lines(rows: list[dict]) -> list[str]:
    """The text report's axle table: the rows of :func:`axle_table` (the ``--json`` numbers)."""
    lines = ["per axle (static spring load; DLC = std/mean of the axle's tire force; travel from static, "
             "compression +; stop contacts):",
             f"  {'axle':10s} {'unit':12s} {'x [m]':>6s} {'static [kN]':>11s} {'DLC':>6s} "
             f"{'travel min/max/rms [mm]':>24s} {'bump':>5s} {'rebound':>7s}"]
    for r in rows:
        t = r["travel_m"]
        static = f"{r['static_load_N'] / 1e3:11.1f}" if r["static_load_N"] is not None else f"{'-':>11s}"
        trav = f"{1e3 * t['min']:7.1f} /{1e3 * t['max']:6.1f} /{1e3 * t['rms']:5.1f}"
        lines.append(f"  {r['name']:10s} {r['unit']:12s} {r['x']:6.2f} {static} {r['dlc']:6.3f} {trav:>24s} "
                     f"{r['bump_stop']['contacts']:5d} {r['rebound_stop']['contacts']:7d}")
    return lines


def vehicle_summary(params, driver_mass: float | None = None) -> dict:
    """``{"name", "mass_kg", "units"}`` of a drive's vehicle: its set's name, its gross mass with the
    seated driver [kg] (``params.gross_mass`` + ``driver_mass``; None: the driver's ``total_mass``
    from ``params.driver.build()``), and its units, the lead unit first (``params.unit_names``)."""
    if driver_mass is None:
        driver_mass = float(params.driver.build().total_mass)
    return {"name": params.name, "mass_kg": float(params.gross_mass + driver_mass),
            "units": list(params.unit_names)}


def bogie_table(judged: DriveEvaluation, params, static_loads: dict) -> dict:
    """Per bogie (``<a1>_<a2>``) of a drive: its kind, axles and load-sharing coefficients on the road
    and at rest (:func:`truckride.truck.bogie_metrics.bogie_load_sharing`, Davis & Bunker's eq. 6 of
    :mod:`truckride.suspension.bogie`); what ``drive --json`` reports as ``bogies``.

    ``static_loads``: each axle's static spring load [N] (:attr:`~truckride.truck.builder.TruckSpec.static_loads`);
    the static coefficient is of the road loads, spring load plus the axle's own weight.
    """
    from truckride.params.vehicle import GRAVITY
    from truckride.truck.bogie_metrics import bogie_load_sharing

    road = {a.name: static_loads[a.name] + GRAVITY * a.unsprung_mass for a in params.axles}
    return bogie_load_sharing(judged.ev.channels, params, road)


def coupling_table(judged: DriveEvaluation, params, static_loads) -> list[dict]:
    """One row per coupling of a drive: the trailer, the kingpin's station, its static load (rigid-unit
    statics, ``static_loads`` by trailer name [N]: :attr:`~truckride.truck.builder.TruckSpec.coupling_loads`)
    and, over the evaluated span, the mean, least and largest kingpin load [N] and its dynamic load
    coefficient σ/mean (channel ``coupling_<trailer>_force``); what ``drive --json`` reports as ``couplings``."""
    rows = []
    for t in params.trailers:
        f0 = static_loads[t.name]
        f = np.asarray(judged.ev[f"coupling_{t.name}_force"], dtype=float)
        rows.append({"trailer": t.name, "towed_by": t.towed_by, "kind": t.coupling.kind, "x": t.coupling.x,
                     "static_load_N": float(f0), "mean_N": float(f.mean()), "min_N": float(f.min()),
                     "max_N": float(f.max()), "dlc": float(f.std() / f.mean())})
    return rows


def linkage_lines(bogies: dict, couplings: list) -> list[str]:
    """The text report's lines of the bogies' load sharing and the couplings' loads."""
    lines = [f"bogie {b} ({r['kind'].replace('_', ' ')}): load-sharing coefficient "
             f"{', '.join(f'{x:.3f}' for x in r['lsc'])} on the road (static "
             f"{', '.join(f'{x:.3f}' for x in r['lsc_static'])})" for b, r in bogies.items()]
    lines += [f"coupling {c['kind'].replace('_', ' ')} of {c['trailer']} at x = {c['x']:.2f} m: kingpin load "
              f"{c['static_load_N'] / 1e3:.1f} kN static, {c['min_N'] / 1e3:.1f}–{c['max_N'] / 1e3:.1f} kN on the "
              f"road (DLC {c['dlc']:.3f})" for c in couplings]
    return lines


def occupant_body(params) -> dict:
    """The body mass [kg] and sex ISO 2631-5:2018 judges the driver of ``params`` with.

    ``params.driver.build()`` is the seated driver: the multibody occupant carries its body size
    (``.size.sex``, ``.size.mass_kg``), the 7-DOF Patil driver only its ``.total_mass``. Body mass is
    ``total_mass``; sex the body size's, else ``"male"`` (said in ``note``).

    Returns
    -------
    dict
        ``body_mass`` [kg], ``sex``, ``model`` (``"occupant"`` or ``"patil"``), ``note``.
    """
    drv = params.driver.build()
    mass = float(drv.total_mass)
    size = getattr(drv, "size", None)
    sex = getattr(size, "sex", None) if size is not None and not callable(size) else None
    if sex is None:
        return {"body_mass": mass, "sex": "male", "model": "patil",
                "note": f"the 7-DOF Patil driver has no body size: body mass = its total mass {mass:.4g} kg, sex "
                        "taken as male (an assumption of this package)"}
    note = f"the multibody occupant: body mass = its total mass {mass:.4g} kg, sex {sex} from its body size"
    body = getattr(size, "mass_kg", None)
    if body is not None and abs(float(body) - mass) > 1e-6 * mass:
        note += f" (its anthropometric body mass is {float(body):.4g} kg)"
    return {"body_mass": mass, "sex": str(sex), "model": "occupant", "note": note}


def iso2631_5_editions(judged: DriveEvaluation, params, dose, *, report_2004: dict | None = None, **daily) -> dict:
    """Both ISO 2631-5 editions of a drive's seat, labelled by edition.

    Parameters
    ----------
    judged : DriveEvaluation
    params : truckride.params.VehicleParams
        The driven truck's (its driver's body mass and sex: :func:`occupant_body`).
    dose : truckride.comfort.iso2631_5.ShockDose
        The 2004 result (:meth:`DriveEvaluation.shock_dose` with the same ``daily``); its start age,
        exposure years and days a year are the 2018 edition's too, so both judge the same career.
    report_2004 : dict, optional
        What to report for 2004 (default ``dose.as_dict()``; the CLI adds its daily assumption).
    daily : {exposure_time: float} or {repeats: float}
        The day's exposure to the record, as for the 2004 dose.

    Returns
    -------
    dict
        ``"2004"``: the 2004 dict; ``"2018"``: ``ShockDose2018.as_dict()`` with ``occupant`` (body mass,
        sex, model, note) and ``note``, or None where the 2018 edition cannot judge the drive (the
        sampling rate under 160 Hz, a body mass outside 40-150 kg, ...): never raises for that;
        ``"2018_reason"``: None, or why ``"2018"`` is None; ``"2018_note"``: how the body mass and sex
        were chosen (None where they are not known).
    """
    from truckride.comfort.iso2631_5_2018 import FS_MIN
    from truckride.errors import InputError

    out = {"2004": dose.as_dict() if report_2004 is None else report_2004, "2018": None, "2018_reason": None,
           "2018_note": None}
    try:
        body = occupant_body(params)
    except Exception as e:  # noqa: BLE001 - a driver without a mass is reported, not raised
        out["2018_reason"] = f"the driver's body mass and sex are not known ({type(e).__name__}: {e})"
        return out
    out["2018_note"] = body["note"]
    fs = float(judged.ev.fs)
    if not fs >= FS_MIN:
        out["2018_reason"] = (f"the drive is recorded at {fs:g} Hz; ISO 2631-5:2018 needs fs >= {FS_MIN:g} Hz "
                              "(its 0.01-80 Hz band)")
        return out
    try:
        d = judged.shock_dose_2018(body_mass=body["body_mass"], sex=body["sex"], start_age=dose.start_age,
                                   years=int(dose.years), days_per_year=dose.days_per_year, **daily)
    except InputError as e:
        out["2018_reason"] = f"ISO 2631-5:2018 cannot judge this drive: {e}"
        return out
    out["2018"] = d.as_dict() | {"occupant": body, "note": body["note"]}
    return out


def evaluate_drive(sig, run_in: float, params=None, *, segments: bool = True, spectrum: bool = True) -> DriveEvaluation:
    """ISO 2631-1 of a drive after ``run_in`` [s] (module docstring).

    Parameters
    ----------
    sig : truckride.signals.Signals
        What :meth:`TruckSimulation.run` returned.
    run_in : float
        Seconds skipped before evaluating [s].
    params : truckride.params.VehicleParams, optional
        Orders the frame stations front to rear (:func:`segment_channels`).
    segments : bool
        Also judge the body segments and frame stations (False: ``segments`` is empty).
    spectrum : bool
        The seat reports' one-third-octave spectra (what the drive's figures draw); a_w, VDV,
        MTVV and the crest factor do not depend on it.
    """
    from truckride.comfort import evaluate, total_value

    ev = sig.after(run_in)
    seat = {ch: evaluate(ev[ch], ev.fs, axis=ax, location="seat", spectrum=spectrum) for ch, ax in SEAT.items()}
    av = total_value(list(seat.values()))
    segs = ({ch: evaluate(ev[ch], ev.fs, axis="z", location="seat", spectrum=False)
             for ch in segment_channels(sig, params)} if segments else {})
    return DriveEvaluation(ev, seat, av, segs)
