"""The numbers of one drive, computed in one place from its Signals.

``truckride drive`` (its report and ``--json``), every campaign run
(:mod:`truckride.experiments.drive`), the library call :func:`truckride.truck.drive.seat_report`
and a route's segments (:mod:`truckride.experiments.route`) all judge a drive with
:func:`evaluate_drive`, so their numbers agree bit for bit:

* after the run-in, ISO 2631-1 at the seat in x, y, z (Wd, Wd, Wk; :func:`truckride.comfort.evaluate`:
  a_w, VDV, MTVV, crest factor) and the vibration total value a_v (Annex C, comfort k factors);
* the vertical a_w (Wk) of every body segment and frame station (:func:`segment_channels`);
* per corner, from the same evaluated span (:class:`DriveEvaluation` methods): the dynamic load
  coefficient of the tire force (std / mean), the share of samples with the tire off the road,
  the largest leaf deflection from static; and the ISO 2631-5 daily dose of the seat
  (:meth:`DriveEvaluation.shock_dose`).

A drive of hours is judged while it runs instead (:func:`truckride.truck.longdrive.drive_streamed`,
IIR weighting); its numbers are those of the streaming evaluation, not of this module.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SEAT", "DRIVER_SEGMENTS", "DriveEvaluation", "evaluate_drive", "segment_channels"]

#: Seat channels and their ISO 2631-1 axes.
SEAT = {"seat_acc_x": "x", "seat_acc_y": "y", "seat_acc_z": "z"}
#: Body segments judged besides the frame stations (where the truck has them).
DRIVER_SEGMENTS = ("driver_pelvis", "driver_torso", "driver_head", "cab_floor")


def segment_channels(sig, params=None) -> list[str]:
    """The vertical acceleration channels judged per body segment: the driver's pelvis, torso and
    head, the cab floor (where there is a cab), then the frame stations front to rear
    (``frame_<axle>`` at the axles, ``frame_mid`` at half the frame length; channel order when
    ``params`` is not given)."""
    names = set(sig.names)
    out = [f"{s}_acc_z" for s in DRIVER_SEGMENTS if f"{s}_acc_z" in names]
    frame = [n for n in sig.names if n.startswith("frame_") and n.endswith("_acc_z")]
    if params is not None:
        x = {f"frame_{a.name}_acc_z": a.x for a in params.axles} | {"frame_mid_acc_z": params.frame.length / 2}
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

    def shock_dose(self, **daily):
        """ISO 2631-5:2004 daily dose of the seat (:func:`truckride.comfort.iso2631_5.shock_dose`;
        ``daily``: its ``exposure_time`` [s] or ``repeats``)."""
        from truckride.comfort.iso2631_5 import shock_dose

        ev = self.ev
        return shock_dose(ev["seat_acc_x"], ev["seat_acc_y"], ev["seat_acc_z"], ev.fs, **daily)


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
