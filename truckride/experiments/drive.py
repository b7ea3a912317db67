"""One drive of the MuJoCo truck, set up and judged in one place: ``truckride drive`` and every campaign run.

The steps are those of ``truckride drive`` (:mod:`truckride.cli.truck`), in the same order with
the same calls — the road and the truck through the CLI's own :func:`truckride.truck.drive.drive_simulation`
— so a campaign row and ``drive --json`` agree bit for bit (tested):

1. :func:`make_road`: an ISO 8608 two-track road of the class and seed, long enough for the run
   (:func:`truckride.terrain.convert.hfield_length` with the frame length and 4 m margin, 5 cm
   spacing), or a road file (CSV / OpenCRG, :func:`truckride.terrain.read_road`);
2. :func:`prepare_drive`: the road as a MuJoCo heightfield (0.25 m cells across), the truck on it
   (:class:`truckride.truck.simulate.TruckSimulation`) and, with a controller, the semi-active
   plugin (:func:`truckride.truck.semi_active.make_truck_plugin`); then the caller runs
   ``sim.run(meta=prepared.meta, plugin=prepared.plugin)``;
3. :func:`~truckride.truck.metrics.evaluate_drive` (the one judgement of a drive, also the CLI's):
   after the run-in, ISO 2631-1 at the seat in x, y, z (Wd, Wd, Wk; :func:`truckride.comfort.evaluate`),
   the vibration total value, and the vertical a_w (Wk) of every body segment and frame station;
4. :func:`drive_metrics`: the flat dict of numbers a campaign stores (the result store's columns).

Column names (SI): ``seat_{x,y,z}_a_w``, ``seat_a_v`` [m/s²]; ``seat_{x,y,z}_vdv`` [m/s^1.75];
``seat_{x,y,z}_mtvv`` [m/s²]; ``seat_{x,y,z}_crest`` [-]; ``<segment>_z_a_w`` [m/s²] for the
driver's pelvis, torso and head, the cab floor and the frame stations (``frame_<axle>``,
``frame_mid``, front to rear); per corner ``tire_<corner>_dlc`` (dynamic load coefficient, std/mean
of the tire force [-]), ``tire_<corner>_liftoff`` (share of samples with tire force <= 0 [-]) and
``susp_<corner>_travel_peak`` (largest |leaf deflection from static| [m]); their worst corners
``tire_dlc_max``, ``tire_liftoff_max``, ``travel_peak``; with a controller ``clipped_share`` (mean
over corners of the share of clipped control steps [-]); ``timestep_used``, the physics step of the run [s].
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from truckride.truck.drive import ROAD_CELL_Y, ROAD_DX, ROAD_MARGIN  # the CLI's road sizing
from truckride.truck.metrics import SEAT, DriveEvaluation, evaluate_drive, segment_channels

__all__ = ["SEAT", "PreparedDrive", "DriveEvaluation", "make_road", "prepare_drive", "evaluate_drive",
           "segment_channels", "drive_metrics", "ROAD_DX", "ROAD_CELL_Y", "ROAD_MARGIN"]


@dataclass
class PreparedDrive:
    """A drive ready to run: ``sig = p.sim.run(meta=p.meta, plugin=p.plugin)``.

    Attributes
    ----------
    sim : truckride.truck.simulate.TruckSimulation
    plugin : truckride.truck.semi_active.SemiActivePlugin or None
        None: the built-in passive dampers.
    road : truckride.terrain.RoadProfile
        The road the heightfield was made of (for a passive comparison run on the same road).
    used : dict or None
        Per axle, the controller's parameters and damper envelope (``make_truck_plugin``'s second result).
    meta : dict
        ``road`` (and ``controller``) descriptions for the signals' metadata.
    road_class : str or None
        ISO 8608 class letter, None for a road file.
    options : truckride.truck.options.BuildOptions
    """

    sim: object
    plugin: object
    road: object
    used: dict | None
    meta: dict
    road_class: str | None
    options: object


def is_road_file(road) -> bool:
    """True when ``road`` names a road file (``.csv``, ``.crg``) rather than an ISO 8608 class."""
    return Path(str(road)).suffix.lower() in (".csv", ".crg")


def make_road(road, *, speed: float, duration: float, seed: int, params):
    """The road of a drive: ISO 8608 class ``road`` with ``seed``, or a road file.

    Parameters
    ----------
    road : str
        Class ``A``..``H`` (or thesis ``H1``..``H8``), or the path of a ``.csv`` / ``.crg`` road.
    speed : float
        [m/s].
    duration : float
        Simulated time [s].
    seed : int
        Road seed (ignored for a road file).
    params : truckride.params.VehicleParams

    Returns
    -------
    road : truckride.terrain.RoadProfile
    road_class : str or None
        The class letter, None for a file.
    """
    from truckride.terrain import generate_road, normalize_class
    from truckride.terrain.convert import hfield_length

    if is_road_file(road):
        from truckride.terrain import read_road

        return read_road(road), None
    road_class = normalize_class(road)
    length = hfield_length(speed, duration, vehicle_length=params.length, margin=ROAD_MARGIN)
    return generate_road(road_class, length=length, dx=ROAD_DX, seed=seed), road_class


def prepare_drive(params, road="C", *, speed: float, duration: float, seed: int = 1, segments: int | None = None,
                  timestep: float | None = None, controller: str | None = None, damper: str = "ideal",
                  controller_params: dict | None = None, envelope=None, tire: str | None = None,
                  tire_fx: bool | None = None) -> PreparedDrive:
    """Set up one drive exactly as ``truckride drive`` does.

    The plugin first (:func:`truckride.truck.semi_active.make_truck_plugin`, as the CLI's
    ``--controller``), then the road and the truck through the CLI's own library call
    :func:`truckride.truck.drive.drive_simulation` (given ``speed × 3.6`` km/h, as the CLI passes
    its parsed speed), so a campaign run and ``drive`` build the same simulation; a road file (which
    ``drive`` does not take) is read and put on the same heightfield grid.

    Parameters
    ----------
    params : truckride.params.VehicleParams
    road : str
        ISO 8608 class or a road file (:func:`make_road`).
    speed : float
        Forward speed [m/s].
    duration : float
        Simulated time [s].
    seed : int
        Road seed.
    segments : int or None
        Frame segments (None: :class:`~truckride.truck.options.BuildOptions` default).
    timestep : float or None
        Physics step [s] (None: the run chooses it from the linearised truck).
    controller : str or None
        Semi-active law at every corner (``truckride.control.controller_names()``); None: the
        built-in passive dampers, no plugin.
    damper : str
        Damper model with a controller: ``ideal``, ``onoff``, ``spencer``, ``boucwen``.
    controller_params : dict, optional
        Controller parameter overrides, SI, every axle (``drive --controller-param``).
    envelope : (float, float), optional
        Damper span as multiples of the passive coefficient (default
        :data:`truckride.truck.semi_active.ENVELOPE`).
    tire : {"point", "patch", "cam", "radial"} or None
        The road the tires follow (``drive --tire``; None: the parameter set's).
    tire_fx : bool or None
        Longitudinal tire forces from the followed road's slope (``drive --tire-fx``; None: on with
        an enveloping tire).

    Returns
    -------
    PreparedDrive

    Raises
    ------
    InputError
        Unknown road class or controller or damper, a bad controller parameter, a road too short.
    """
    from truckride.truck.options import BuildOptions

    plugin, used = None, None
    if controller is not None:
        from truckride.truck.semi_active import ENVELOPE, make_truck_plugin

        plugin, used = make_truck_plugin(params, controller, damper=damper, overrides=dict(controller_params or {}),
                                         envelope=ENVELOPE if envelope is None else tuple(envelope))
    opts = BuildOptions(**({} if segments is None else {"n_segments": segments}), tire_fx=None if tire_fx is None else bool(tire_fx),
                        **({} if timestep is None else {"timestep": timestep}))
    if is_road_file(road):
        from truckride.terrain import to_heightfield
        from truckride.truck.simulate import TruckSimulation

        prof, road_class = make_road(road, speed=speed, duration=duration, seed=seed, params=params)
        sim = TruckSimulation(params, to_heightfield(prof, cell_y=ROAD_CELL_Y), speed=speed, duration=duration,
                              options=opts, tire_model=tire, tire_patch=0.25 if tire == "patch" else 0.0)
        desc = f"road file {Path(str(road)).name}"
    else:
        from truckride.terrain import normalize_class
        from truckride.truck.drive import drive_simulation

        road_class = normalize_class(road)
        sim, prof = drive_simulation(params, road=road_class, speed_kmh=speed * 3.6, duration=duration, seed=seed,
                                     segments=segments, timestep=timestep, tire=tire, tire_fx=tire_fx)
        desc = f"ISO 8608 class {road_class}, seed {seed}"
    meta = {"road": desc}
    if plugin is not None:
        meta["controller"] = f"{controller} ({damper} damper)"
    return PreparedDrive(sim, plugin, prof, used, meta, road_class, opts)


def drive_metrics(sig, run_in: float, corners, *, params=None, plugin=None, evaluation=None) -> dict:
    """The numbers of one drive as the result store's columns (module docstring), floats in SI.

    Parameters
    ----------
    sig : truckride.signals.Signals
    run_in : float
        Seconds skipped before evaluating [s].
    corners : list of str
        The truck's corners (``TruckSimulation.corners``: ``front_L`` ...).
    params : truckride.params.VehicleParams, optional
        Orders the frame stations (:func:`segment_channels`).
    plugin : SemiActivePlugin, optional
        Adds ``clipped_share``.
    evaluation : truckride.truck.metrics.DriveEvaluation, optional
        Reuse an :func:`~truckride.truck.metrics.evaluate_drive` result instead of evaluating again.

    Returns
    -------
    dict of str -> float
    """
    e = evaluation if evaluation is not None else evaluate_drive(sig, run_in, params)
    seat = [e.axis(ax) for ax in "xyz"]
    out = {}
    for ax, r in zip("xyz", seat, strict=True):
        out[f"seat_{ax}_a_w"] = float(r.a_w)
    out["seat_a_v"] = float(e.a_v)
    for ax, r in zip("xyz", seat, strict=True):
        out[f"seat_{ax}_vdv"] = float(r.vdv)
    for ax, r in zip("xyz", seat, strict=True):
        out[f"seat_{ax}_mtvv"] = float(r.mtvv)
    for ax, r in zip("xyz", seat, strict=True):
        out[f"seat_{ax}_crest"] = float(r.crest_factor)
    for ch, r in e.segments.items():
        out[ch.replace("_acc_z", "_z_a_w")] = float(r.a_w)
    dlc, lift, travel = e.tire_dlc(corners), e.tire_liftoff(corners), e.travel_peak(corners)
    for c in corners:
        out[f"tire_{c}_dlc"] = dlc[c]
        out[f"tire_{c}_liftoff"] = lift[c]
    for c in corners:
        out[f"susp_{c}_travel_peak"] = travel[c]
    out["tire_dlc_max"] = max(dlc.values())
    out["tire_liftoff_max"] = max(lift.values())
    out["travel_peak"] = max(travel.values())
    if isinstance(sig.meta.get("timestep"), float):
        out["timestep_used"] = float(sig.meta["timestep"])
    if plugin is not None and hasattr(plugin, "summary"):
        s = plugin.summary()
        out["clipped_share"] = float(np.mean([v["clipped_share"] for v in s.values()]))
    # ISO 2631-5:2004 daily dose over 8 h, as `truckride drive` reports it (its default --exposure-hours)
    dose = e.shock_dose(exposure_time=8 * 3600.0)
    out["seat_s_ed"] = float(dose.s_ed)
    out["seat_r_factor"] = float(dose.r)
    return out
