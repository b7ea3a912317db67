"""The ``truckride drive`` run as a library call: the road sized as the CLI sizes it, the seat judged
as the CLI judges it, so a script reproduces the command's numbers exactly.

Example
-------
>>> from truckride.truck.drive import drive_simulation, seat_report
>>> sim, road = drive_simulation(road="C", speed_kmh=60, duration=2.0, seed=1)   # doctest: +SKIP
>>> rep = seat_report(sim.run(), run_in=0.5)                                      # doctest: +SKIP
>>> rep["a_v"], rep["z"].a_w                                                      # doctest: +SKIP
"""

from __future__ import annotations

__all__ = ["drive_simulation", "front_axle_stations", "run_drive", "run_halving", "seat_report", "ROAD_DX", "ROAD_CELL_Y",
           "ROAD_MARGIN", "MAX_HALVINGS", "MAX_DURATION", "MAX_SEGMENTS", "MIN_EVALUATED", "BYTES_PER_STEP"]

#: how many times a drive whose model-chosen step went unstable is rerun at half the step
MAX_HALVINGS = 2

# What a drive accepts (``truckride drive``, every campaign run and route segment refuse the same):
#: the longest drive accepted [s]: a working day of 10 h (streamed)
MAX_DURATION = 36000.0
#: the most frame segments accepted (20 already needs a 0.5 ms step; each segment adds bodies and joints)
MAX_SEGMENTS = 40
#: the shortest evaluated span (duration - run-in) [s]: ISO 2631-1 metrics need some seconds of record
MIN_EVALUATED = 0.2
#: bytes recorded per control period (1 ms) of a drive held in memory: ~150 channels of float64, the video trace
BYTES_PER_STEP = 2400

#: [m] road sample spacing along x of a drive's heightfield
ROAD_DX = 0.05
#: [m] heightfield cell width across the road
ROAD_CELL_Y = 0.25
#: [m] road beyond the distance the truck covers (passed to ``hfield_length``)
ROAD_MARGIN = 4.0


def front_axle_stations(params, speed: float, duration: float) -> tuple[float, float]:
    """Where the front axle stands at the start and at the end of a drive [m along the road]: the
    road of :func:`drive_simulation` (from x = 0) and the truck placed on it as
    :func:`truckride.truck.setup.place_road` places it."""
    from truckride.terrain.convert import hfield_length
    from truckride.truck.setup import place_road

    length = hfield_length(speed, duration, vehicle_length=params.length, margin=ROAD_MARGIN)
    first = place_road(params, speed, duration, 0.0, length) - params.axles[0].x
    return first, first + speed * duration


def drive_simulation(params="realistic", *, road: str = "C", speed_kmh: float = 60.0, duration: float = 20.0,
                     seed: int = 1, segments: int | None = None, timestep: float | None = None, events=(),
                     tire: str | None = None, tire_patch: float = 0.25, tire_fx: bool | None = None):
    """``(TruckSimulation, RoadProfile)`` of ``truckride drive`` with the same options.

    Parameters
    ----------
    params : str or VehicleParams
        ``realistic``, ``thesis``, a TOML file or a parameter object.
    road : str
        ISO 8608 class A-H (or H1-H8).
    speed_kmh : float
        Speed [km/h].
    duration : float
        Simulated time [s].
    seed : int
        Road seed.
    segments, timestep : optional
        ``--segments`` and ``--timestep`` of the CLI.
    tire : {"point", "patch", "cam", "radial"} or None
        The road the tires follow (:class:`truckride.truck.setup.TruckSetup` ``tire_model``; None:
        the parameter set's ``TireParams.envelope``);
        ``tire_patch`` [m] is the ``patch`` model's length.
    tire_fx : bool or None
        Longitudinal tire forces from the followed road's slope
        (:class:`~truckride.truck.options.BuildOptions` ``tire_fx``; None: on with an enveloping tire).
    events : sequence of Obstacle or str
        Obstacles on the random road (:func:`truckride.terrain.parse_event` specs or objects; ``at``
        is metres along the road from its start), the ``--event`` of the CLI.
    """
    from truckride.params import load_params
    from truckride.terrain import generate_road, normalize_class, to_heightfield
    from truckride.terrain.convert import hfield_length
    from truckride.truck.options import BuildOptions
    from truckride.truck.simulate import TruckSimulation

    p = load_params(params) if isinstance(params, str) else params
    speed = float(speed_kmh) / 3.6
    opts = BuildOptions(**({} if segments is None else {"n_segments": segments}), tire_fx=None if tire_fx is None else bool(tire_fx),
                        **({} if timestep is None else {"timestep": timestep}))
    length = hfield_length(speed, duration, vehicle_length=p.length, margin=ROAD_MARGIN)
    profile = generate_road(normalize_class(road), length=length, dx=ROAD_DX, seed=seed)
    if events:
        from truckride.terrain import apply_events, check_reachable, parse_event

        events = [parse_event(e) if isinstance(e, str) else e for e in events]
        check_reachable(events, *front_axle_stations(p, speed, duration))  # one behind the start is never met
        profile = apply_events(profile, events)
    sim = TruckSimulation(p, to_heightfield(profile, cell_y=ROAD_CELL_Y), speed=speed, duration=duration,
                          options=opts, tire_model=tire, tire_patch=tire_patch if tire == "patch" else 0.0)
    return sim, profile


def seat_report(sig, run_in: float = 2.0) -> dict:
    """The seat's ISO 2631-1 reports after ``run_in`` [s]: ``{"x", "y", "z"}`` ComfortReports and
    ``"a_v"``, the vibration total value (Annex C, k = 1) whose comfort category the CLI prints
    (:func:`truckride.truck.metrics.evaluate_drive`, the CLI's own judgement)."""
    from truckride.truck.metrics import evaluate_drive

    e = evaluate_drive(sig, run_in, segments=False)
    return {ax: e.axis(ax) for ax in "xyz"} | {"a_v": e.a_v}


def run_halving(build, run, *, explicit: bool):
    """Run ``run(build(None))``; if the model-chosen step goes unstable, rebuild at half the step.

    The step chosen from the model (:mod:`truckride.truck.timestep`) is a *linear* stability and
    accuracy rule; a run far outside the linear range (class G-H roads at speed: wheels in the air,
    axles on their stops) can still blow up at it.  Such a run is rebuilt and rerun at half the
    step, up to :data:`MAX_HALVINGS` times, and says so; an ``explicit`` step is never changed.

    Parameters
    ----------
    build : callable
        ``build(timestep or None) -> obj`` with the simulation as ``obj.sim`` (None: its own step).
    run : callable
        ``run(obj) -> Signals``.

    Returns
    -------
    obj, signals, fallback : the last build, its Signals, and one sentence (or None) when a smaller
    step was needed (also in ``signals.meta`` and the simulation's ``timestep_choice``).

    Raises
    ------
    UnstableSimulationError
        Still unstable at the smallest step tried (or at an explicit step).
    """
    import dataclasses

    from truckride.errors import UnstableSimulationError

    obj, tried = build(None), []
    while True:
        try:
            sig = run(obj)
            break
        except UnstableSimulationError as exc:
            if explicit:
                raise
            h = obj.sim.timestep_choice.timestep
            tried.append(f"{h * 1e3:.4g} ms ({str(exc).split(';')[0]})")
            if len(tried) > MAX_HALVINGS:
                raise UnstableSimulationError(f"unstable at every step tried: {', '.join(tried)}; "
                                              "the road is beyond what this truck model can drive") from None
            obj = build(h / 2)
    fallback = None
    if tried:
        sim = obj.sim
        fallback = (f"the chosen step went unstable ({'; '.join(tried)}); rerun at "
                    f"{sim.timestep_choice.timestep * 1e3:.4g} ms")
        sim.timestep_choice = dataclasses.replace(sim.timestep_choice, source="model, halved", reason=fallback)
        sig.meta["timestep_fallback"] = fallback
        sig.meta["timestep_source"] = "model, halved"
    return obj, sig, fallback


def run_drive(params="realistic", *, run_kwargs=None, **drive_kwargs):
    """Build and run a drive (:func:`drive_simulation`), at half the step if the chosen one fails
    (:func:`run_halving`); a truck with lateral freedom still unstable at every step (a road beyond
    the lateral model's range) is driven as its vertical / roll truck
    (:meth:`~truckride.params.VehicleParams.without_lateral`), said in ``signals.meta["lateral_fallback"]``;
    one still unstable with longitudinal tire forces (effective slopes near 1: class G–H) is driven
    without them, said in ``signals.meta["tire_fx_fallback"]``.

    Returns
    -------
    sim, road, signals, fallback : TruckSimulation, RoadProfile, Signals, str or None
    """
    from types import SimpleNamespace

    from truckride.errors import UnstableSimulationError
    from truckride.params import load_params
    from truckride.truck.options import tire_fx_on

    run_kwargs = dict(run_kwargs or {})
    explicit = drive_kwargs.get("timestep") is not None
    p = load_params(params) if isinstance(params, str) else params
    # the drive as asked, then what a road beyond the truck's range takes away, in turn: (meta key
    # and sentence of the fallback, parameter set, drive keywords)
    attempts = [(None, None, p, drive_kwargs)]
    if p.lateral:  # class H: airborne most of the time, left/right steps of 0.6 m
        attempts.append(("lateral_fallback", "the truck with lateral freedom left its range ({why}); driven without "
                         "it (VehicleParams.without_lateral: the vertical / roll truck)", p.without_lateral(), drive_kwargs))
    if tire_fx_on(drive_kwargs.get("tire_fx"), drive_kwargs.get("tire") or p.tire_envelope):
        # first order in the slope: class G-H's effective slopes near 1
        attempts.append(("tire_fx_fallback", "the longitudinal tire forces F_x = -F_z0 x slope left their range "
                         "({why}; effective slopes near 1 on this road, where the first-order force drives the axles' "
                         "wind-up without bound); driven without them (tire_fx off)", attempts[-1][2],
                         {**drive_kwargs, "tire_fx": False}))

    def attempt(pa, kwargs):
        def build(h):
            sim, road = drive_simulation(pa, **(kwargs if h is None else {**kwargs, "timestep": h}))
            return SimpleNamespace(sim=sim, road=road)

        return run_halving(build, lambda o: o.sim.run(**run_kwargs), explicit=explicit)

    notes, why = {}, None
    for i, (key, text, pa, kwargs) in enumerate(attempts):
        if key is not None:
            notes[key] = text.format(why=why)
        try:
            obj, sig, fallback = attempt(pa, kwargs)
            break
        except UnstableSimulationError as exc:
            if i == len(attempts) - 1:
                raise
            why = str(exc).split(": ", 1)[-1].split(";")[0]
    sig.meta.update(notes)
    return obj.sim, obj.road, sig, fallback
