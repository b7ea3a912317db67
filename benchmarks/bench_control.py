"""Per-control-step cost of each controller + damper in the ECU loop, 4 corners (µs per step).

Run: ``python benchmarks/bench_control.py [--quick]``. For every registered law: ``ECU.update``
(sensor model, law, semi-active projection, inverse damper model) plus ``damper.step`` for the 4
corners of a truck, with the ideal continuously variable, the on-off and the thesis Bouc–Wen MR
damper. The law is its registered scalar function (:mod:`truckride.control.kernels`), evaluated on
the 4 corners in one compiled call; envelope, projection and inverse run on Python floats for these
few corners (:mod:`truckride.damper.base`).

Beside them: a bare passive step (``F = -c v``, one numpy call, no ECU), the full
:class:`~truckride.control.TruckPlugin` step (measurement extraction, ECU, damper, log) on
synthetic truck measurements, and the cost of one 1 ms control period of the MuJoCo truck without
a plugin, so the last column is the controller's share of a bare truck step (the truck's target:
all plugins <= 30 %). Times are thread CPU time (``time.thread_time``; the machine is shared, CPU
time is not inflated by waiting for a core), the median of the per-chunk means of ``REPEATS`` runs
of ``N_STEPS`` steps in chunks of ``CHUNK``.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from truckride.control import ECU, TruckPlugin, controller_names, get_controller
from truckride.damper import BoucWenMRDamper, IdealVariableDamper, OnOffDamper

N_CORNERS = 4
N_STEPS = 1000
REPEATS = 5
CHUNK = 100
DT = 1e-3
CLOCK = time.thread_time


def _signals(n=N_STEPS, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * DT
    ph = rng.uniform(0, 2 * np.pi, N_CORNERS)
    ba = np.sin(2 * np.pi * 1.3 * t[:, None] + ph) + 0.2 * rng.standard_normal((n, N_CORNERS))
    wa = 10 * np.sin(2 * np.pi * 10 * t[:, None] + ph)
    x = 0.02 * np.sin(2 * np.pi * 1.5 * t[:, None] + ph)
    v = 0.2 * np.cos(2 * np.pi * 1.5 * t[:, None] + ph)
    return t, ba, wa, x, v


def _robust(samples) -> float:
    """Median of per-chunk means [µs]: robust to the bursts of a shared machine (another process
    taking the core for a few ms inflates a few chunks, not the median)."""
    return float(np.median(samples)) * 1e6


def bench_controller(name, damper, sig, repeats: int = REPEATS, chunk: int = CHUNK) -> float:
    """µs per control step of ECU.update + damper.step for 4 corners (median over chunks of ``chunk``
    steps of ``repeats`` runs)."""
    t, ba, wa, x, v = sig
    # per-step rows as separate arrays, as a plant hands them over (no slicing inside the timing)
    rows = [(t[k], ba[k].copy(), wa[k].copy(), x[k].copy(), v[k].copy()) for k in range(t.size)]
    chunks = [rows[i:i + chunk] for i in range(0, len(rows), chunk)]
    ecu = ECU(get_controller(name), damper)
    update, step = ecu.update, damper.step
    samples = []
    for _ in range(repeats):
        ecu.reset(N_CORNERS)
        for part in chunks:
            t0 = CLOCK()
            for tk, a, w, xk, vk in part:
                cmd = update(tk, a, w, xk, vk)
                step(xk, vk, DT, cmd)
            samples.append((CLOCK() - t0) / len(part))
    return _robust(samples)


class _Meas:
    """Synthetic :class:`truckride.truck.simulate.Measurements` of a 2-axle truck (4 corners)."""

    def __init__(self):
        self.corners = ["front_L", "front_R", "rear_L", "rear_R"]
        self.deflection = np.zeros(4)
        self.deflection_rate = np.zeros(4)
        self.tire_force = np.zeros(4)
        self._acc = np.zeros((4, 3))
        self.acc = {"frame_front": self._acc[0], "frame_rear": self._acc[1], "axle_front": self._acc[2],
                    "axle_rear": self._acc[3]}


def bench_plugin(sig, repeats: int = REPEATS) -> float:
    """µs per :meth:`TruckPlugin.step` (skyhook, ideal damper, log on), synthetic measurements."""
    from types import SimpleNamespace

    t, ba, wa, x, v = sig
    meas = _Meas()
    plug = TruckPlugin(ECU(get_controller("skyhook", c_sky=30000.0), IdealVariableDamper()))
    info = SimpleNamespace(corners=meas.corners, control_period=DT, speed=16.7, params=None)
    samples = []
    for _ in range(repeats):
        plug.reset(info)
        el = 0.0
        for k in range(t.size):
            meas.deflection[:] = -x[k]
            meas.deflection_rate[:] = -v[k]
            meas._acc[:2, 2] = ba[k, ::2]
            meas._acc[2:, 2] = wa[k, ::2]
            t0 = CLOCK()
            plug.step(t[k], meas)
            el += CLOCK() - t0
            if (k + 1) % CHUNK == 0:
                samples.append(el / CHUNK)
                el = 0.0
    return _robust(samples)


def bench_bare(sig) -> float:
    t, _, _, _, v = sig
    c = 1290.0
    out = np.empty(N_CORNERS)
    rows = [v[k].copy() for k in range(t.size)]
    best = np.inf
    for _ in range(REPEATS):
        t0 = CLOCK()
        for vk in rows:
            np.multiply(-c, vk, out=out)
        best = min(best, (CLOCK() - t0) / t.size * 1e6)
    return best


def bench_truck() -> float | None:
    """µs per 1 ms control period of the MuJoCo truck without a plugin (None if it cannot be built).

    ``truckride.truck`` offers no bare-benchmark helper, so this times ``TruckSimulation.run``.
    """
    try:
        from truckride.params import load_params
        from truckride.terrain import generate_road
        from truckride.truck.simulate import TruckSimulation

        sim = TruckSimulation(load_params("realistic"), generate_road("C", length=80, dx=0.05, seed=1),
                              speed=60 / 3.6, duration=2.0)
        sim.run(0.2)
        best = np.inf
        for _ in range(2):
            t0 = CLOCK()
            sim.run(2.0)
            best = min(best, (CLOCK() - t0) / 2000 * 1e6)
        return best
    except Exception as exc:  # pragma: no cover - the truck package is not ours and may be mid-change
        print(f"(MuJoCo truck not timed: {type(exc).__name__}: {exc})")
        return None


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    sig = _signals()
    dampers = {"ideal": IdealVariableDamper, "onoff": OnOffDamper, "boucwen": BoucWenMRDamper}
    names = ["passive", "skyhook", "hy-sh-gh-b", "lqr"] if "--quick" in argv else controller_names()
    bare = bench_bare(sig)
    truck = bench_truck()
    print(f"ECU control step (update + damper.step), {N_CORNERS} corners, {N_STEPS} steps at {1 / DT:g} Hz "
          f"[µs per step, thread CPU time, median of {REPEATS * N_STEPS // CHUNK} chunks]")
    print(f"bare passive step (numpy F = -c v, no ECU): {bare:.2f} µs")
    if truck is not None:
        print(f"MuJoCo truck, one 1 ms control period without plugin: {truck:.1f} µs")
    plug = bench_plugin(sig)
    line = f"TruckPlugin.step (skyhook, ideal, log): {plug:.1f} µs"
    if truck is not None:
        line += f" ({100 * plug / truck:.0f} % of the truck period)"
    print(line)
    head = f"{'controller':<20}" + "".join(f"{d + ' µs':>12}" for d in dampers)
    if truck is not None:
        head += f"{'% truck':>9}"
    print(head)
    print("-" * len(head))
    for name in names:
        cost = {d: bench_controller(name, cls(), sig) for d, cls in dampers.items()}
        row = f"{name:<20}" + "".join(f"{cost[d]:>12.1f}" for d in dampers)
        if truck is not None:
            row += f"{100 * cost['ideal'] / truck:>8.0f}%"
        print(row)
    print("% truck uses the ideal damper: ECU cost / truck period without plugin.")


if __name__ == "__main__":
    main()
