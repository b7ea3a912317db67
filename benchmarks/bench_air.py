"""Cost of the air springs' gas law: the compiled passive drive of an air-sprung truck against the
same truck on its steel leaves, side by side.

Trucks: the realistic set (Fancher leaves front and rear) and the same set with its rear axle on
2 bags per side with reservoirs and levelling valves (design load = the axle's static load; the
front keeps its Fancher leaves), both over the same ISO class C road at 60 km/h with the engine
``compiled`` (numba kernel: ``mj_step``, the Fancher law, for the air truck also
:func:`truckride.truck.kernels.air_springs` after every step).  Interleaved repetitions, thread
CPU time (the shared machine's other processes do not count), min and median; the ratio
air / leaves of the minima.  The kernel's compile time is paid before the timing.

    .venv/bin/python benchmarks/bench_air.py [duration_s] [repeat]
"""

import dataclasses
import statistics
import sys
import time

from truckride.params import load_params
from truckride.params.air_spring import AirSpringParams, LevellingValveParams
from truckride.params.statics import static_axle_loads
from truckride.terrain import generate_road, to_heightfield
from truckride.truck.engines.compiled import run_compiled
from truckride.truck.setup import TruckSetup

V = 60 / 3.6


def air_params(p, bags=2, area=0.04545):
    """``p`` with its last axle on ``bags`` air springs per side, design load = its static load."""
    W = static_axle_loads(p)[-1]
    rear = p.axles[-1]
    sus = dataclasses.replace(rear.suspension, spring_rate=None, friction_force=0.0, friction_model="coulomb")
    ax = dataclasses.replace(rear, suspension=sus, bags_per_side=bags, levelling_valve=LevellingValveParams(),
                             air_spring=AirSpringParams(effective_area=area, design_pressure=W / (2 * bags * area)))
    return p.replace(axles=(*p.axles[:-1], ax))


def main(duration=10.0, repeat=5):
    p = load_params("realistic")
    road = to_heightfield(generate_road("C", length=V * duration + 20, dx=0.05, seed=1), cell_y=0.25)
    setups = {"leaves": TruckSetup(p, road, speed=V, duration=duration),
              "air": TruckSetup(air_params(p), road, speed=V, duration=duration)}
    for s in setups.values():
        run_compiled(s, 0.1)  # compile / load the kernel
    times = {k: [] for k in setups}
    for _ in range(repeat):
        for k, s in setups.items():
            t0 = time.thread_time()
            run_compiled(s, duration)
            times[k].append(time.thread_time() - t0)
    h = setups["leaves"].model.opt.timestep
    print(f"compiled passive drive, {duration:g} s at 60 km/h, step {h * 1e3:g} ms (air: "
          f"{setups['air'].model.opt.timestep * 1e3:g} ms), {repeat} repetitions, thread CPU time")
    print(f"{'truck':<10}{'min [s]':>10}{'median [s]':>12}{'x real time':>13}")
    for k, ts in times.items():
        print(f"{k:<10}{min(ts):>10.3f}{statistics.median(ts):>12.3f}{duration / min(ts):>13.1f}")
    print(f"ratio air / leaves (min): {min(times['air']) / min(times['leaves']):.3f}")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(float(args[0]) if args else 10.0, int(args[1]) if len(args) > 1 else 5)
