"""Analytic modal reduced models: pitch-plane truck with seated driver and quarter car (thesis ch. 2–4).

The MuJoCo truck is trusted where it agrees with these models; they answer many questions in
milliseconds: modes, frequency responses, time responses by exact zero-order hold (or by an
integrator / co-simulation for nonlinear and semi-active dampers) and ISO 2631 comfort straight
from the ISO 8608 road PSD. The same :class:`truckride.params.VehicleParams` feeds the MuJoCo
builder.

>>> from truckride.modal import build_pitch_plane, spectral_comfort
>>> model = build_pitch_plane("realistic", n_modes=3)
>>> a = spectral_comfort(model, 80 / 3.6, road_class="C", outputs=["seat_acc"])
>>> 0.3 < a.a_w["seat_acc"] < 3.0
True

Modules: :mod:`.system` (named linear systems), :mod:`.pitch_plane` (with :mod:`.units`: trailers and
their couplings, :mod:`.bogies`: axles, bogies, air springs), :mod:`.quarter_car`,
:mod:`.response` (ZOH, integrator, co-simulation, drive), :mod:`.spectral`, :mod:`.sine_study`.
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): scipy.linalg and scipy.signal
# load with the model that uses them
_EXPORTS = {
    "pitch_plane": ("DEFAULT_N_MODES", "CarriedGeometry", "SeatedBody", "build_pitch_plane", "frame_beam",
                    "frame_items", "frame_lumped", "frame_modes", "seated_driver", "static_deflections"),
    "quarter_car": ("build_quarter_car", "invariant_points", "quarter_car_tf"),
    "response": ("axle_offsets", "drive", "road_inputs", "simulate_cosim", "simulate_ivp", "simulate_zoh"),
    "spectral": ("EquivalentFriction", "SpectralComfort", "describing_function_damping",
                 "equivalent_friction", "frequency_grid", "friction_laws", "response_psd", "road_time_psd",
                 "spectral_comfort", "statistical_linearization_damping"),
    "system": ("Element", "LinearModel", "Mode", "SystemBuilder"),
    "units": ("StaticLoads", "static_loads"),
    "bogies": ("with_air_zener",),
}

__all__ = [
    "DEFAULT_N_MODES",
    "CarriedGeometry",
    "EquivalentFriction",
    "describing_function_damping",
    "equivalent_friction",
    "frame_items",
    "friction_laws",
    "statistical_linearization_damping",
    "Element",
    "LinearModel",
    "Mode",
    "SeatedBody",
    "SpectralComfort",
    "SystemBuilder",
    "axle_offsets",
    "build_pitch_plane",
    "build_quarter_car",
    "drive",
    "frame_beam",
    "frame_lumped",
    "frame_modes",
    "frequency_grid",
    "invariant_points",
    "plot_sine_study",
    "quarter_car_tf",
    "response_psd",
    "road_inputs",
    "road_time_psd",
    "seated_driver",
    "simulate_cosim",
    "simulate_ivp",
    "simulate_zoh",
    "sine_inputs",
    "sine_study",
    "spectral_comfort",
    "static_deflections",
    "static_loads",
    "StaticLoads",
    "with_air_zener",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

# imported here, not lazily: the function sine_study has its module's name, and importing the module
# binds the package attribute to the module (truckride._lazy); bound after it, the name is the function
from truckride.modal.sine_study import plot_sine_study, sine_inputs, sine_study  # noqa: E402
