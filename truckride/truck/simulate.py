"""Run the MuJoCo truck headless over a heightfield road, with a plugin hook, into ``Signals``.

:class:`TruckSimulation` is the one front door: its set-up is :class:`~truckride.truck.setup.TruckSetup`
(model, step, road, equilibrium, road schedule, done once) and :meth:`TruckSimulation.run` hands it
to one of the engines of :mod:`truckride.truck.engines`:

* ``python-loop`` — one truck, a plugin (damper/controller) called every control period
  (:func:`~truckride.truck.engines.loop.run_loop`);
* ``rollout`` — a passive run stepped in C (``mujoco.batch`` rollout) from the precomputed tire
  schedule, bit-identical to the loop on every sensor, the leaf force to round-off
  (:func:`~truckride.truck.engines.rollout.run_rollout`); the default for passive runs;
* ``compiled`` — one truck with a semi-active plugin whose ECU has a compiled form
  (:func:`~truckride.truck.engines.compiled.run_compiled`: ``mj_step``, the tire schedule and the
  ECU in one numba loop, equal to the Python loop to round-off); the default for such plugins;
* ``batch`` — many trucks of one model at once (:func:`~truckride.truck.engines.batch.run_batch`).

The returned signals say which engine ran (``meta["engine"]``) and which step it used and why
(``meta["timestep"]``, ``meta["timestep_source"]``, :attr:`TruckSetup.timestep_choice`).  Channels:
:mod:`truckride.truck.record`.

Instability (MuJoCo warnings, non-finite state, a velocity beyond :data:`VELOCITY_LIMIT`) raises
:class:`~truckride.errors.UnstableSimulationError`, never returns numbers.
"""

from __future__ import annotations

from truckride._validate import choice
from truckride.signals import Signals
from truckride.truck.engines import registry
from truckride.truck.plugin import DamperPlugin, Measurements, PluginInfo
from truckride.truck.record import channel_names, to_signals
from truckride.truck.setup import VELOCITY_LIMIT, TruckSetup, place_road

__all__ = ["Measurements", "PluginInfo", "DamperPlugin", "TruckSimulation", "VELOCITY_LIMIT", "place_road", "ENGINES",
           "pick_engine"]

ENGINES = registry.names()  #: the engine names a run takes, "auto" first

class TruckSimulation(TruckSetup):
    """The truck on a heightfield road, ready to run (parameters: :class:`TruckSetup`)."""

    def channel_names(self, *, leaf_force: bool = True) -> list[str]:
        return channel_names(self, leaf_force=leaf_force)

    def run(self, duration: float | None = None, plugin=None, *, output_rate: float | None = None,
            meta: dict | None = None, trace_rate: float | None = None, scheduled_road: bool = True,
            engine: str = "auto", leaf_forces: bool = True) -> Signals:
        """Integrate ``duration`` [s] (default the planned one) and return the recorded signals.

        Parameters
        ----------
        plugin : DamperPlugin or callable, optional
        output_rate : float, optional
            Sampling rate of the returned signals [Hz]; default the control rate.  Must divide the
            control rate; decimated with an anti-aliasing FIR (``scipy.signal.resample_poly``).
        trace_rate : float, optional
            Also keep ``qpos`` at this rate [Hz] in :attr:`qpos_trace` (for video); a divisor of
            the control rate.
        scheduled_road : bool
            True (default): tire controls precomputed for the run (:meth:`road_schedule`).
            False: the road is sampled under the actual hubs every period (Python loop only).
        engine : {"auto", "rollout", "compiled", "python-loop"}
            ``auto``: the first that can run it (:func:`truckride.truck.engines.registry.pick`):
            ``rollout`` for a passive open-loop run, ``compiled`` for a stepped truck or a plugin
            with a compiled form, else ``python-loop``.
        leaf_forces : bool
            Record the leaves' friction and the ``leaf_<c>_force`` channels.

        Raises
        ------
        UnstableSimulationError
            MuJoCo warning, non-finite state or a velocity blow-up.
        InputError
            An engine that cannot do what is asked, bad rates.
        """
        choice("engine", engine, ENGINES)
        auto = engine == "auto"
        eng = registry.pick(self, plugin, scheduled_road) if auto else registry.engine(engine)
        rec = eng.run(self, duration, plugin, trace_rate=trace_rate, scheduled_road=scheduled_road,
                      leaf_forces=leaf_forces, checked=auto)
        return to_signals(self, rec, meta, output_rate)


def pick_engine(setup, plugin, scheduled_road: bool = True) -> str:
    """The engine ``engine="auto"`` takes (:func:`truckride.truck.engines.registry.pick`)."""
    return registry.pick(setup, plugin, scheduled_road).name
