"""Engines that step :class:`~truckride.truck.setup.TruckSetup` trucks and return their raw records.

:mod:`~truckride.truck.engines.registry` holds the three engines behind one interface — ``rollout``
(a passive run in MuJoCo's C ``rollout``), ``compiled`` (the per-step physics and the ECU in one
numba kernel, :mod:`~truckride.truck.engines.compiled`), ``python-loop`` (any plugin,
:mod:`~truckride.truck.engines.loop`) — and :func:`~truckride.truck.engines.registry.pick`, the
rule of ``engine="auto"``.  :mod:`~truckride.truck.engines.batch` runs a fleet of trucks of one
structure with the same engines.  The signals' ``engine`` meta names the one that ran.

Submodules load on first use (:mod:`truckride._lazy`: numba and libmujoco only with the compiled engine).
"""

from truckride._lazy import lazy_exports

_EXPORTS = {"loop": ("run_loop",), "rollout": ("run_rollout",), "compiled": ("run_compiled",),
            "batch": ("run_batch", "run_batch_setups"), "registry": ("pick", "engine", "ENGINES")}
__all__ = [n for names in _EXPORTS.values() for n in names]
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
