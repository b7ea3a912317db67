"""Speed of the shipped vehicle layouts, each against its own bare C loop, side by side in one run.

For each built-in layout (``realistic`` 4x2 rigid, ``rigid-6x4`` on a walking-beam tandem,
``tractor-semitrailer``) on a class C road at 80 km/h:

* ``bare C``: ``mujoco.rollout`` of that layout's compiled model from equilibrium with its controls
  held (the cost of ``mj_step`` alone);
* ``compiled passive`` and ``compiled + ECU`` (skyhook, ideal damper on every corner): the engine a
  drive uses, as a ratio to that bare loop and as a real-time factor;

then the cost per axle and per unit: each layout's bare-loop step time over the two-axle truck's,
next to its dof count, axles and units.  Thread CPU time, interleaved repetitions (min of
``repeat``), one thread: other processes on the shared machine do not count.

    .venv/bin/python benchmarks/bench_layouts.py [duration_s] [repeat]
"""

import sys
import time

from bench_truck import bare_c

from truckride.params import load_params
from truckride.terrain import generate_road, to_heightfield
from truckride.truck.semi_active import make_truck_plugin
from truckride.truck.simulate import TruckSimulation

V = 80 / 3.6
LAYOUTS = ("realistic", "rigid-6x4", "tractor-semitrailer")


def main(T=10.0, repeat=5):
    rows, info = {}, {}
    for name in LAYOUTS:
        p = load_params(name)
        road = to_heightfield(generate_road("C", length=V * T + p.length + 30, dx=0.05, seed=1), cell_y=0.25)
        sim = TruckSimulation(p, road, speed=V, duration=T)
        ecu = make_truck_plugin(p, "skyhook")[0]
        rows[(name, "bare C")] = bare_c(sim)
        rows[(name, "compiled passive")] = lambda sim=sim: sim.run(engine="compiled")
        rows[(name, "compiled + ECU")] = lambda sim=sim, ecu=ecu: sim.run(plugin=ecu, engine="compiled")
        info[name] = (sim.model.nv, len(p.axles), len(p.unit_names), sim.timestep_choice.timestep)
    for fn in rows.values():  # warm-up: numba compilation, caches
        fn()
    times = {k: [] for k in rows}
    for _ in range(repeat):
        for k, fn in rows.items():
            t0 = time.thread_time()
            fn()
            times[k].append(time.thread_time() - t0)
    best = {k: min(v) for k, v in times.items()}
    print(f"class C, 80 km/h, {T:g} s simulated; thread CPU time, min of {repeat}")
    print(f"  {'layout':22s} {'dofs':>5s} {'axles':>5s} {'units':>5s} {'step ms':>7s} {'engine':18s} {'min s':>7s} "
          f"{'x bare':>7s} {'x real time':>11s}")
    for name in LAYOUTS:
        nv, na, nu, h = info[name]
        bare = best[(name, "bare C")]
        for what in ("bare C", "compiled passive", "compiled + ECU"):
            t = best[(name, what)]
            print(f"  {name:22s} {nv:5d} {na:5d} {nu:5d} {h * 1e3:7.2g} {what:18s} {t:7.3f} {t / bare:7.2f} {T / t:11.1f}")
    ref = best[("realistic", "bare C")] / (T / info["realistic"][3])
    print("  cost per step of the bare C loop relative to the two-axle truck (per axle, per unit):")
    for name in LAYOUTS:
        nv, na, nu, h = info[name]
        per_step = best[(name, "bare C")] / (T / h)
        r = per_step / ref
        print(f"    {name:22s} x{r:5.2f}  ({(r - 1) / max(na - 2, 1):+.2f} per extra axle, {nu} unit(s))")


if __name__ == "__main__":
    args = [float(a) for a in sys.argv[1:]]
    main(*(args[:1] or [10.0]), *(int(a) for a in args[1:2]))
