"""Engines that step :class:`~truckride.truck.setup.TruckSetup` trucks and return their raw records.

:mod:`~truckride.truck.engines.registry` holds the three engines behind one interface — ``rollout``
(a passive run in MuJoCo's C ``rollout``), ``compiled`` (the per-step physics and the ECU in one
numba kernel, :mod:`~truckride.truck.engines.compiled`), ``python-loop`` (any plugin,
:mod:`~truckride.truck.engines.loop`) — and :func:`~truckride.truck.engines.registry.pick`, the
rule of ``engine="auto"``.  :mod:`~truckride.truck.engines.batch` runs a fleet of trucks of one
structure with the same engines.  The signals' ``engine`` meta names the one that ran.

Submodules load on first use (numba and libmujoco only with the compiled engine).
"""

import importlib

__all__ = ["run_loop", "run_rollout", "run_compiled", "run_batch", "run_batch_setups", "pick", "engine"]

_WHERE = {"run_loop": "loop", "run_rollout": "rollout", "run_compiled": "compiled", "run_batch": "batch",
          "run_batch_setups": "batch", "pick": "registry", "engine": "registry"}


def __getattr__(name):
    if name in _WHERE:
        return getattr(importlib.import_module(f"{__name__}.{_WHERE[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
