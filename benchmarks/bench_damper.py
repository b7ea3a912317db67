"""Cost of one damper step for the 4 corners of a truck (µs per call), side by side.

Each model is stepped with arrays of 4 (one entry per corner) along a random-road-like
motion at the 1 kHz control rate; the figure is the mean wall time per ``step`` call.
The plain viscous damper is the floor (input checks and one multiply); Spencer's model
splits a 1 ms step into 4 sub-steps of 0.25 ms (see ``SpencerMRDamper.max_substep``).

Each model is timed twice, the path chosen by the inputs' type: ``numpy`` with the 4 corners as a
(4, 1) column (not a small vector: the NumPy path on the same 4 elements) and ``float`` with a 1-d
array of 4 (the float loops for <= 16 dampers; bit-identical, ``tests/damper/test_damper_paths.py``).
Spencer's model chooses by size alone, so both of its columns are its float loop. Thread CPU time.

Run: ``.venv/bin/python benchmarks/bench_damper.py``
"""

from __future__ import annotations

import time

import numpy as np

from truckride.damper import (
    BoucWenMRDamper,
    IdealVariableDamper,
    OnOffDamper,
    SpencerMRDamper,
    ViscousDamper,
    inverse_command,
)


def _motion(n: int, dt: float, seed: int = 0):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    f = rng.uniform(1.0, 12.0, size=(5, 4))
    a = rng.uniform(1e-3, 8e-3, size=(5, 4))
    ph = rng.uniform(0, 2 * np.pi, size=(5, 4))
    arg = 2 * np.pi * f[None] * t[:, None, None] + ph[None]
    x = (a[None] * np.sin(arg)).sum(axis=1)
    v = (a[None] * 2 * np.pi * f[None] * np.cos(arg)).sum(axis=1)
    return x, v


def time_steps(damper, x, v, dt, command, repeat: int = 3) -> float:
    """Best-of-``repeat`` mean µs per ``step`` call over the motion."""
    best = np.inf
    for _ in range(repeat):
        damper.reset()
        t0 = time.thread_time()
        for k in range(x.shape[0]):
            damper.step(x[k], v[k], dt, command)
        best = min(best, (time.thread_time() - t0) / x.shape[0])
    return best * 1e6


def main() -> None:
    dt = 1e-3
    n = 2000
    x, v = _motion(n, dt)
    cases = [
        ("viscous (passive)", ViscousDamper(10000.0), np.zeros(4)),
        ("ideal continuous", IdealVariableDamper(), np.full(4, 0.5)),
        ("on-off", OnOffDamper(), np.ones(4)),
        ("Bouc-Wen (thesis 5.1-5.2)", BoucWenMRDamper(), np.full(4, 0.5)),
        ("Spencer 1997 (4 sub-steps)", SpencerMRDamper(), np.full(4, 1.0)),
    ]
    base = None
    print(f"damper step, 4 corners, dt = {dt * 1e3:g} ms, {n} steps (best of 3, thread CPU time)")
    print(f"{'model':<30} {'numpy us':>9} {'float us':>9} {'x viscous':>10}")
    xc, vc = x[:, :, None].copy(), v[:, :, None].copy()
    for name, d, cmd in cases:
        us_a = time_steps(d, xc, vc, dt, cmd[:, None].copy())
        us = time_steps(d, x, v, dt, cmd)
        base = base or us
        print(f"{name:<30} {us_a:9.1f} {us:9.1f} {us / base:10.1f}")
    # Inverse model per control step, 4 corners: closed form (both paths) and 40 bisection halvings.
    for label, kw in (("closed form", {}), ("bisection", {"method": "bisection"})):
        res = []
        for col in (True, False):
            d = SpencerMRDamper()
            xs, vs = (xc, vc) if col else (x, v)
            d.step(xs[0], vs[0], dt, np.zeros(xs[0].shape))
            f = np.full(xs[0].shape, 500.0)
            t0 = time.thread_time()
            for k in range(200):
                inverse_command(d, f, xs[k], vs[k], **kw)
            res.append((time.thread_time() - t0) / 200 * 1e6)
        print(f"{'Spencer inverse, ' + label:<30} {res[0]:9.1f} {res[1]:9.1f} {res[1] / base:10.1f}")


if __name__ == "__main__":
    main()
