"""An air-sprung test truck: the realistic set with its rear axle on air bags (tests only)."""

import dataclasses

from truckride.params import load_params
from truckride.params.air_spring import AirSpringParams, LevellingValveParams
from truckride.params.statics import static_axle_loads

AREA = 0.04545  #: the default bag's effective area [m²]
BAGS = 2  #: bags per side of the rear axle
VALVE = LevellingValveParams()  #: the default levelling valve (±5 mm, 5 g/s per bag)


def air_truck(base=None, *, valve: LevellingValveParams | None = VALVE, bags: int = BAGS, **air):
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


def air_bogie_truck(*, valve: LevellingValveParams | None = None, bags: int = BAGS):
    """The ``rigid-6x4`` set with its rear tandem on air: both axles on ``bags`` default bags per side,
    the walking beam replaced by an air bogie (one pressure per side); design pressure so that the
    group's bags carry its static load."""
    from truckride.params.bogie import BogieParams

    p = load_params("rigid-6x4")
    rears = [a for a in p.axles if a.name in ("rear1", "rear2")]
    W = sum(static_axle_loads(p)[[i for i, a in enumerate(p.axles) if a in rears]])
    spring = AirSpringParams(effective_area=AREA, design_pressure=W / (2 * 2 * bags * AREA))
    axles = []
    for a in p.axles:
        if a in rears:
            sus = dataclasses.replace(a.suspension, spring_rate=None, friction_force=0.0, friction_model="coulomb")
            a = dataclasses.replace(a, suspension=sus, air_spring=spring, bags_per_side=bags, levelling_valve=valve)
        axles.append(a)
    return p.replace(axles=tuple(axles), bogies=(BogieParams(kind="air", axles=("rear1", "rear2")),)), spring
