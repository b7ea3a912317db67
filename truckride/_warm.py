"""Compile every numba kernel once, so that a user's first ``truckride drive`` loads them from disk.

The kernels (:mod:`truckride._jit`, :mod:`truckride.truck.kernels`, the compiled engine, the ECU
laws) are compiled with ``cache=True`` on their first call: ~15 s for a first drive after an
install.  ``make setup`` runs ``python -m truckride._warm`` after ``pip install``, which drives
the truck for a few control periods in every variant that compiles something of its own:

* each tire model (``point``, ``patch``, ``cam``, ``radial``) and leaf model (``sae3``, ``tendon``),
  on the realistic set (lateral tires, Fancher leaves) and the thesis set (vertical only);
* the ``compiled`` engine passive and with a plugin for every controller law and damper model,
  the ``python-loop`` engine, the batch engine passive and with a plugin;
* the Fancher law over a history (:func:`truckride.leaf_friction.fancher_series`).

Numba writes its cache next to the sources (``__pycache__``) or to ``NUMBA_CACHE_DIR``; a source
edit invalidates that file's entries, and the next call compiles them again.  A variant that
fails here is reported and skipped: the warm-up never fails an install (exit status 0), unless
``--strict``.

Run: ``python -m truckride._warm [--strict] [--quiet]``.
"""

from __future__ import annotations

import argparse
import sys
import time

__all__ = ["cases", "warm", "main"]

#: [s] simulated time of each warm-up drive (a few control periods: the kernels compile on the first)
DURATION = 0.01
#: [m/s] speed of the warm-up drives
SPEED = 60 / 3.6


def _road(params, duration: float):
    from truckride.terrain import generate_road, to_heightfield
    from truckride.terrain.convert import hfield_length

    length = hfield_length(SPEED, duration, vehicle_length=params.length, margin=4.0)
    return to_heightfield(generate_road("C", length=length, dx=0.05, seed=1), cell_y=0.25)


def _sim(params="realistic", *, tire=None, leaf_model="sae3", duration: float = DURATION):
    from truckride.params import load_params
    from truckride.truck.options import BuildOptions
    from truckride.truck.simulate import TruckSimulation

    p = load_params(params) if isinstance(params, str) else params
    return TruckSimulation(p, _road(p, duration), speed=SPEED, duration=duration,
                           options=BuildOptions(leaf_model=leaf_model), tire_model=tire,
                           tire_patch=0.25 if tire == "patch" else 0.0)


def _plugin(params, controller: str, damper: str = "ideal"):
    from truckride.params import load_params
    from truckride.truck.semi_active import make_truck_plugin

    p = load_params(params) if isinstance(params, str) else params
    return make_truck_plugin(p, controller, damper=damper)[0]


def _drive(params="realistic", *, tire=None, leaf_model="sae3", controller=None, damper="ideal",
           engine="auto"):
    def run():
        from truckride.params import load_params

        p = load_params(params)
        plugin = None if controller is None else _plugin(p, controller, damper)
        _sim(p, tire=tire, leaf_model=leaf_model).run(plugin=plugin, engine=engine)
    return run


def _batch(controller=None):
    def run():
        from truckride.params import load_params
        from truckride.truck.engines.batch import run_batch

        p = load_params("realistic")
        roads = [_road(p, DURATION), _road(p, DURATION)]
        plugin = None if controller is None else _plugin(p, controller)
        run_batch(p, roads, speed=SPEED, duration=DURATION, plugin=plugin, nthread=1)
    return run


def _python_ecu(damper: str):
    """The Python ECU's compiled steps (law, projection and inverse in one call; an MR damper's
    law and projection), as a plugin with ``compiled=False`` calls them every period."""
    def run():
        from truckride.params import load_params
        from truckride.truck.semi_active import make_truck_plugin

        p = load_params("realistic")
        plugin = make_truck_plugin(p, "skyhook", damper=damper, compiled=False)[0]
        _sim(p).run(plugin=plugin, engine="python-loop")
    return run


def _law_forces():
    """Every law's vectorised ``force`` (the law classes' one compiled loop over corners)."""
    import numpy as np

    from truckride.control import controller_names, get_controller
    from truckride.control.base import Measured

    z = np.zeros(4)
    m = Measured(0.0, z, z, z, z, z, z, z)
    for name in controller_names():
        law = get_controller(name)
        law.reset(4, 1e-3)
        law.force(m)


def _fancher():
    import numpy as np

    from truckride.leaf_friction import fancher_series

    fancher_series(np.linspace(0.0, 0.01, 64), 1000.0, 0.002)


def cases() -> list[tuple[str, object]]:
    """``(name, callable)`` of every warm-up variant, in the order :func:`warm` runs them."""
    from truckride.control import controller_names
    from truckride.damper import MODELS
    from truckride.truck.setup import TIRE_MODELS

    out = [("drive realistic (default)", _drive())]
    out += [(f"drive realistic tire={t}", _drive(tire=t)) for t in TIRE_MODELS]
    out += [("drive realistic leaf=tendon", _drive(leaf_model="tendon")),
            ("drive thesis (default)", _drive("thesis")),
            ("drive realistic engine=python-loop", _drive(engine="python-loop")),
            ("drive realistic engine=python-loop controller=skyhook", _drive(controller="skyhook", engine="python-loop"))]
    out += [(f"drive realistic controller={c}", _drive(controller=c)) for c in controller_names() if c != "passive"]
    out += [(f"drive realistic controller=skyhook damper={d}", _drive(controller="skyhook", damper=d))
            for d in MODELS if d != "ideal"]
    out += [("batch realistic passive", _batch()), ("batch realistic controller=skyhook", _batch("skyhook")),
            ("fancher_series", _fancher)]
    out += [(f"python ECU damper={d}", _python_ecu(d)) for d in ("ideal", "boucwen")]
    out += [("law forces", _law_forces)]
    return out


def warm(*, strict: bool = False, out=sys.stderr) -> list[tuple[str, float, str | None]]:
    """Run every :func:`cases` variant once; ``[(name, seconds, error or None)]``.

    A variant that raises is reported (``error``: its one-line message) and skipped, unless
    ``strict`` (then the exception propagates).
    """
    from truckride.cli._common import quiet_mujoco_log

    quiet_mujoco_log()  # MuJoCo's warnings into memory: no MUJOCO_LOG.TXT where this runs
    rows = []
    for name, fn in cases():
        t0 = time.perf_counter()
        try:
            fn()
            err = None
        except Exception as exc:  # noqa: BLE001 - a warm-up variant must not fail the install
            if strict:
                raise
            err = f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
        dt = time.perf_counter() - t0
        rows.append((name, dt, err))
        if out is not None:
            print(f"  {dt:6.1f} s  {name}" + (f"  (skipped: {err})" if err else ""), file=out, flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m truckride._warm", description=__doc__.splitlines()[0])
    ap.add_argument("--strict", action="store_true", help="fail on the first variant that fails")
    ap.add_argument("--quiet", action="store_true", help="print only the summary line")
    a = ap.parse_args(argv)
    t0 = time.perf_counter()
    print("truckride: compiling the numba kernels once (cached for every later run) ...", file=sys.stderr, flush=True)
    rows = warm(strict=a.strict, out=None if a.quiet else sys.stderr)
    bad = [r for r in rows if r[2]]
    print(f"truckride: {len(rows) - len(bad)} of {len(rows)} warm-up runs done in {time.perf_counter() - t0:.0f} s"
          + (f"; skipped {len(bad)}" if bad else ""), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
