"""Typed parameter sets shared by the analytic modal models and the MuJoCo truck.

>>> from truckride.params import load_params
>>> p = load_params("realistic")        # or "thesis", or a TOML file
>>> round(p.wheelbase, 2)
5.0

Change a few values without copying a set: a TOML file with ``base = "realistic"`` and only the
changed keys (:mod:`truckride.params.io`), or dotted paths (:mod:`truckride.params.paths`):

>>> from truckride.params import with_values
>>> with_values(p, ["seat.suspension_k=7500"]).seat.suspension_k
7500.0

The dataclasses live by subsystem (``frame``, ``body``, ``suspension``, ``tire``, ``axle``, ``cab``,
``seat``, ``driver``, ``quarter_car``; the whole truck in ``vehicle``) and are all importable here.

Built-in sets: ``realistic`` (default; a 2-axle 18 t rigid truck, every value with its source in
``realistic.toml``), ``thesis`` (thesis Tables 2.1/3.3/3.4 as printed, implausible values flagged in
``thesis.toml``) and the quarter car ``thesis`` (Table 4.2, Blanchard 2003).

Flagged in the thesis set (kept to reproduce its figures): 50 kg unsprung masses (a truck axle is
500–1200 kg); a 2.8 m wheelbase under a 10 m frame; the driver at x = 7 m, behind the rear axle;
a frame pitch inertia of 24 000 kg·m² where the printed beam gives m L²/12 = 36 250 kg·m²; a dead
load of only 500 N; the unit-less structural damping "0.01–0.1" (read as the first-mode damping
ratio); tire and seat values that the thesis does not print (chosen and marked in the file).
Chapter 2 puts the dead load at x = 7 m, chapter 3 at x = 3 m (used here).
"""

from truckride.params.io import (
    BUILTIN_QUARTER_CAR_SETS,
    BUILTIN_SETS,
    load_params,
    load_quarter_car,
    params_from_dict,
    quarter_car_from_dict,
    to_dict,
    to_toml,
)
from truckride.params.paths import ParamSpace, with_values
from truckride.params.vehicle import (
    BODY_KINDS,
    CAB_KINDS,
    DRIVER_MODELS,
    GRAVITY,
    AxleParams,
    BodyParams,
    CabParams,
    DriverParams,
    FrameParams,
    LumpedMass,
    QuarterCarParams,
    SeatParams,
    SuspensionParams,
    TireParams,
    VehicleParams,
)

__all__ = [
    "AxleParams",
    "BODY_KINDS",
    "BodyParams",
    "BUILTIN_QUARTER_CAR_SETS",
    "BUILTIN_SETS",
    "CabParams",
    "CAB_KINDS",
    "DRIVER_MODELS",
    "DriverParams",
    "FrameParams",
    "GRAVITY",
    "LumpedMass",
    "ParamSpace",
    "QuarterCarParams",
    "SeatParams",
    "SuspensionParams",
    "TireParams",
    "VehicleParams",
    "load_params",
    "load_quarter_car",
    "params_from_dict",
    "quarter_car_from_dict",
    "to_dict",
    "to_toml",
    "with_values",
]
