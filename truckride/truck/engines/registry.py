"""The engines that step trucks, behind one interface, and the rule that picks one.

An :class:`Engine` says in one line whether it can run a set-up with a plugin (:meth:`Engine.refusal`)
and runs one truck (:meth:`Engine.run`) or a fleet of trucks of one structure (``fleet``, used by
:func:`truckride.truck.engines.batch.run_batch_setups`).  Three engines exist because the physics
and the plugin leave three different amounts of work between MuJoCo steps:

=============  ==========================================================================
engine         what runs between steps, and for whom
=============  ==========================================================================
``rollout``    nothing: a passive truck on the scheduled road is open-loop, so MuJoCo's C
               ``rollout`` steps it (one truck, or a fleet in one ``Batch.rollout``)
``compiled``   the per-step physics of :mod:`truckride.truck.kernels` and an ECU with a
               compiled form, in one numba kernel (one truck is a fleet of one)
``python-loop``  any Python plugin, and the live road (sampled under the actual hubs): one truck
               per ``mj_step`` call, or a fleet per ``Batch.step`` with one vectorised plugin call
=============  ==========================================================================

:func:`pick` takes the first of ``rollout``, ``compiled``, ``python-loop`` that does not refuse.
Every engine records the same rows in the same order (tests/truck/test_truck_engines.py).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from truckride._validate import choice
from truckride.errors import InputError

__all__ = ["Engine", "ENGINES", "engine", "pick", "pick_fleet", "names"]


@dataclass(frozen=True)
class Engine:
    """One way of stepping trucks.

    Attributes
    ----------
    name : str
        ``"rollout"``, ``"compiled"`` or ``"python-loop"``.
    refuse : callable
        ``refuse(setup, plugin, scheduled_road) -> str | None``: why this engine cannot run it (one
        line that names the engine to use instead), or None.
    step : callable
        ``step(setup, duration, plugin, *, trace_rate, scheduled_road, on_chunk, keep, chunk_periods)``
        → :class:`~truckride.truck.record.RunRecord` (None with ``keep=False``).
    records_leaf_forces : bool
        Whether the engine can skip the leaves' friction solve (``leaf_forces=False``) itself.
    """

    name: str
    refuse: Callable
    step: Callable
    records_leaf_forces: bool = False

    def refusal(self, setup, plugin=None, scheduled_road: bool = True) -> str | None:
        """Why this engine cannot run ``setup`` with ``plugin`` (one line), or None."""
        return self.refuse(setup, plugin, scheduled_road)

    def run(self, setup, duration=None, plugin=None, *, trace_rate=None, scheduled_road: bool = True,
            leaf_forces: bool = True, on_chunk=None, keep: bool = True, chunk_periods: int = 10000,
            checked: bool = False):
        """Run one truck (InputError with :meth:`refusal`'s line if it cannot; ``checked``: the caller
        has just asked, e.g. :func:`pick`); the raw record."""
        why = None if checked else self.refusal(setup, plugin, scheduled_road)
        if why is not None:
            raise InputError(why)
        kw = {"leaf_forces": leaf_forces} if self.records_leaf_forces else {}
        rec = self.step(setup, duration, plugin, trace_rate=trace_rate, scheduled_road=scheduled_road,
                        on_chunk=on_chunk, keep=keep, chunk_periods=chunk_periods, **kw)
        if rec is not None and not leaf_forces:
            rec.leaf_friction = None
        return rec


# ---------------------------------------------------------------- the three engines
def _rollout_refuse(setup, plugin, scheduled_road):
    if plugin is not None or not scheduled_road:
        return ("engine 'rollout' runs passive trucks on the scheduled road; "
                "use engine 'python-loop' for a plugin or live road sampling")
    if setup.stepped is not None:
        return f"{setup.stepped}: engine 'rollout' cannot step it; use engine 'compiled' (the default for such a truck)"
    return None


def _rollout_step(setup, duration, plugin, *, trace_rate, scheduled_road, on_chunk, keep, chunk_periods,
                  leaf_forces=True):
    from truckride.truck.engines.rollout import run_rollout

    return run_rollout(setup, duration, on_chunk=on_chunk, keep=keep, leaf_forces=leaf_forces, trace_rate=trace_rate)


def _compiled_refuse(setup, plugin, scheduled_road):
    from truckride.truck.engines.native import status

    ok, why = status()
    if not ok:
        return f"engine 'compiled' cannot run here: {why}; use engine 'python-loop'"
    if not scheduled_road:
        return "engine 'compiled' runs on the scheduled road; use engine 'python-loop' for live road sampling"
    if plugin is None:
        return None
    from truckride.truck.engines.compiled import compiled_plugin
    from truckride.truck.plugin import PluginInfo

    if not hasattr(plugin, "reset"):
        return "engine 'compiled' cannot run this plugin: it is a plain callable; use engine 'python-loop'"
    plugin.reset(PluginInfo(list(setup.corners), setup.control_period, setup.speed, setup.params))
    why = compiled_plugin(plugin)[1]
    return None if why is None else f"engine 'compiled' cannot run this plugin: {why}; use engine 'python-loop'"


def _compiled_step(setup, duration, plugin, *, trace_rate, scheduled_road, on_chunk, keep, chunk_periods):
    from truckride.truck.engines.compiled import run_compiled

    return run_compiled(setup, duration, plugin, trace_rate=trace_rate, on_chunk=on_chunk, keep=keep,
                        chunk_periods=chunk_periods)


def _loop_refuse(setup, plugin, scheduled_road):
    if not scheduled_road and setup.tire_model != "point":
        return (f"tire model {setup.tire_model!r} (enveloping) needs the scheduled road; "
                "use scheduled_road=True")
    if not scheduled_road and setup.adr.fx_act.size:
        return "longitudinal tire forces (tire_fx) need the scheduled road; use scheduled_road=True"
    return None


def _loop_step(setup, duration, plugin, *, trace_rate, scheduled_road, on_chunk, keep, chunk_periods):
    from truckride.truck.engines.loop import run_loop

    return run_loop(setup, duration, plugin, trace_rate=trace_rate, scheduled_road=scheduled_road,
                    on_chunk=on_chunk, keep=keep, chunk_periods=chunk_periods)


#: the engines in the order :func:`pick` tries them
ENGINES = {
    "rollout": Engine("rollout", _rollout_refuse, _rollout_step, records_leaf_forces=True),
    "compiled": Engine("compiled", _compiled_refuse, _compiled_step),
    "python-loop": Engine("python-loop", _loop_refuse, _loop_step),
}


def names() -> tuple[str, ...]:
    """The engine names a user may ask for, ``"auto"`` first."""
    return ("auto", *ENGINES)


def engine(name: str) -> Engine:
    """The engine called ``name`` (InputError naming the allowed ones otherwise)."""
    choice("engine", name, tuple(ENGINES))
    return ENGINES[name]


def pick(setup, plugin=None, scheduled_road: bool = True) -> Engine:
    """The first engine of :data:`ENGINES` that runs ``setup`` with ``plugin`` (``engine="auto"``):
    ``rollout`` for a passive open-loop truck, ``compiled`` for a stepped truck or a plugin with a
    compiled form, else ``python-loop``."""
    for e in ENGINES.values():
        if e.refusal(setup, plugin, scheduled_road) is None:
            return e
    raise InputError(ENGINES["python-loop"].refusal(setup, plugin, scheduled_road))


def pick_fleet(setup, plugin=None, *, compiled: bool = True) -> str:
    """The engine a fleet of trucks like ``setup`` (one structure) steps with:
    ``rollout`` (one ``Batch.rollout``) for passive open-loop trucks, ``compiled`` (the fleet
    kernel) for stepped trucks or a plugin with a compiled form (``compiled=False``: not for a
    plugin), else ``python-loop`` (one ``Batch.step`` a period and one vectorised plugin call).
    A stepped truck with a plugin the kernel cannot run is refused: ``Batch.step`` cannot apply
    the per-step physics."""
    if plugin is None and setup.stepped is None:
        return "rollout"
    if plugin is None or compiled:
        why = ENGINES["compiled"].refusal(setup, plugin)
        if why is None:
            return "compiled"
    else:
        why = "the compiled kernel was not asked for (compiled=False)"
    if setup.stepped is None:
        return "python-loop"
    if plugin is None:
        raise InputError(f"{setup.stepped}: the batch engine steps such trucks compiled ({why})")
    raise InputError(f"{setup.stepped}: the batch engine runs such trucks with a compiled plugin only ({why}); "
                     "run them one by one (engine 'compiled' or 'python-loop')")
