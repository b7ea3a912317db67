"""The MuJoCo 3-D truck: builder, road-follower tires, equilibrium, simulation, studies.

Data path: :mod:`truckride.params` → :func:`build_truck_spec` (MjSpec from
``assets/truck_mjcf/truck_base.xml``) → :class:`TruckSimulation` (static equilibrium, headless
stepping, plugin hook every control period) → :class:`~truckride.signals.Signals`.

One concept per module: ``options`` (discretisation and integration defaults), ``builder``
(the composition :func:`build_truck_spec` and :class:`TruckSpec`), ``subsystems/`` (one template
per subsystem, each taking its typed parameters and the spec and returning a small dataclass:
``frame`` (ladder frame, floating base, speed servo), ``payload`` (welded lumped items),
``axles`` (axle beam, leaves and dampers),
``tires`` (hub and road-follower actuator), ``cab``, ``seat``, ``driver`` (seated Patil driver),
``sensors``), ``cab`` (cab/seat geometry constants, kept for imports), ``driver`` (the driver on a
test rig), ``tires`` (road followers at run time), ``road`` (the heightfield on MuJoCo's
triangles), ``equilibrium``, ``setup`` / ``record`` / ``engines/`` (a run's set-up, channels and
steppers), ``simulate``, ``timestep``, ``linearize`` (M, K, modes), ``frame_modes`` (bare frame
vs analytic beam), ``leaf`` (loop identification), ``leaf_sae`` (SAE three-link leaf), ``modes``
(whole-truck modes, vs the pitch-plane model), ``crosscheck`` (vs the modal model),
``semi_active``, ``plugin``, ``studies`` (segment count and time-step studies), ``video``,
``export`` (the MJCF files of ``assets/truck_mjcf``).  Design note: ``assets/truck_mjcf/README.md``.
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): the engines pull in numba and
# the builder MuJoCo: loaded by the command that uses them
_EXPORTS = {
    "builder": ("TruckSpec", "build_truck_spec", "corner_names", "static_axle_loads"),
    "engines.batch": ("run_batch",),
    "equilibrium": ("EquilibriumResult", "solve_equilibrium"),
    "frame_modes": ("compare_frame_modes",),
    "leaf": ("LeafLoop", "identify_leaf"),
    "linearize": ("NormalModes", "mac", "normal_modes"),
    "options": ("BuildOptions",),
    "road": ("HFieldSampler", "add_heightfield"),
    "simulate": ("DamperPlugin", "Measurements", "PluginInfo", "TruckSimulation"),
    "tires": ("RoadFollower",),
}

__all__ = [
    "BuildOptions",
    "TruckSpec",
    "build_truck_spec",
    "corner_names",
    "static_axle_loads",
    "EquilibriumResult",
    "solve_equilibrium",
    "compare_frame_modes",
    "LeafLoop",
    "identify_leaf",
    "NormalModes",
    "mac",
    "normal_modes",
    "HFieldSampler",
    "add_heightfield",
    "DamperPlugin",
    "Measurements",
    "PluginInfo",
    "TruckSimulation",
    "RoadFollower",
    "run_batch",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
