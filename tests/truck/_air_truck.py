"""An air-sprung test truck: the realistic set with its rear axle on air bags (tests only)."""

import dataclasses

from truckride.params import load_params
from truckride.params.air_spring import AirSpringParams, LevellingValveParams
from truckride.params.statics import static_axle_loads

AREA = 0.04545  #: the default bag's effective area [m²]
BAGS = 2  #: bags per side of the rear axle


def air_truck(base=None, *, valve: LevellingValveParams | None = LevellingValveParams(), bags: int = BAGS, **air):
    """``base`` (default ``load_params("realistic")``) with its last axle air-sprung: ``bags`` bags
    per side, design pressure set so that the bags' design load is the axle's static load
    (:func:`~truckride.params.statics.static_axle_loads`), ``air`` other
    :class:`AirSpringParams` fields; returns (params, AirSpringParams)."""
    p = load_params("realistic") if base is None else base
    W = static_axle_loads(p)[-1]
    area = air.pop("effective_area", AREA)
    spring = AirSpringParams(effective_area=area, design_pressure=W / (2 * bags * area), **air)
    rear = p.axles[-1]
    sus = dataclasses.replace(rear.suspension, spring_rate=None, friction_force=0.0, friction_model="coulomb")
    ax = dataclasses.replace(rear, suspension=sus, air_spring=spring, bags_per_side=bags, levelling_valve=valve)
    return p.replace(axles=(*p.axles[:-1], ax)), spring
