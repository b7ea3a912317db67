"""Cost of the energy audit (:mod:`truckride.truck.energy`) on the compiled engine.

Two trucks built alike but for ``BuildOptions(energy=...)`` (the audit's sensors and the balance in
``meta["energy"]``, or neither), driven side by side in this process: compiled passive and compiled
with the ECU (continuous skyhook, :func:`truckride.truck.semi_active.make_truck_plugin`).  The
figure is the ratio audit-on / audit-off of the best of ``repeat`` (>= 5) interleaved runs, in
thread CPU time (the other processes on a shared machine do not count); the whole ``run`` is timed,
the kernel, the record and :func:`~truckride.truck.record.to_signals` with the balance.  Also the
record's width (``sensordata`` values per period) and its size per 10 s.

    .venv/bin/python benchmarks/bench_energy.py [duration_s] [repeat]
"""

import sys
import time

from truckride.params import load_params
from truckride.terrain import generate_road
from truckride.truck.options import BuildOptions
from truckride.truck.semi_active import make_truck_plugin
from truckride.truck.simulate import TruckSimulation

V = 60 / 3.6


def main(duration: float = 10.0, repeat: int = 7) -> dict:
    repeat = max(5, int(repeat))
    P = load_params("realistic")
    road = generate_road("C", length=V * duration + 40, dx=0.05, seed=1)
    sims = {on: TruckSimulation(P, road, speed=V, duration=duration, options=BuildOptions(energy=on))
            for on in (True, False)}
    ecu = make_truck_plugin(P, "skyhook", log=False)[0]
    cases = {"compiled passive": None, "compiled + ECU": ecu}
    for sim in sims.values():  # compile the kernels, build the audit's layout once per set-up
        for plug in cases.values():
            sim.run(engine="compiled", plugin=plug, duration=0.2)
    best = {(c, on): float("inf") for c in cases for on in sims}
    for _ in range(repeat):
        for c, plug in cases.items():
            for on, sim in sims.items():
                t0 = time.thread_time()
                sig = sim.run(engine="compiled", plugin=plug)
                best[c, on] = min(best[c, on], time.thread_time() - t0)
                assert (sig.meta["energy"] is not None) == on
    out = {}
    nsd = {on: s.model.nsensordata for on, s in sims.items()}
    print(f"energy audit on the compiled engine: {duration:g} s drive, best of {repeat} interleaved, thread CPU time")
    print(f"sensordata per period: {nsd[False]} without the audit, {nsd[True]} with it "
          f"(record {8 * nsd[True] * duration / sims[True].control_period / 1e6:.1f} MB / "
          f"{8 * nsd[False] * duration / sims[False].control_period / 1e6:.1f} MB)")
    for c in cases:
        r = best[c, True] / best[c, False]
        out[c] = r
        print(f"  {c:18s} audit off {best[c, False]:.4f} s   on {best[c, True]:.4f} s   ratio {r:.3f}")
    return out


if __name__ == "__main__":
    a = sys.argv[1:]
    main(float(a[0]) if a else 10.0, int(a[1]) if len(a) > 1 else 7)
