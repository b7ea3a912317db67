"""Flexible chassis: analytic free-free beam modes (Euler–Bernoulli, Rayleigh), loaded frames by
assumed modes, structural damping, point-force participation and frame torsion (thesis ch. 2).

The pitch-plane truck builds its modal mass, stiffness and input matrices from a
:class:`Modes` object: ``modes.modal_mass``, ``modes.modal_stiffness``, ``modes.shapes(x)`` and
:func:`modal_forces` / :func:`modal_damping`.
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): scipy.optimize and scipy.linalg
# load with the function that uses them
_EXPORTS = {
    "beam": ("BeamProperties", "Modes", "euler_bernoulli_modes", "free_free_roots", "free_free_shape",
             "modal_damping", "modal_damping_coefficients", "modal_forces", "rayleigh_frequencies"),
    "fe_beam": ("fe_beam_frequencies", "fe_beam_matrices"),
    "torsion": ("TorsionProperties", "torsion_frequencies", "torsion_shapes"),
}

__all__ = [
    "BeamProperties",
    "Modes",
    "LumpedMass",
    "DistributedMass",
    "TorsionProperties",
    "free_free_roots",
    "free_free_shape",
    "euler_bernoulli_modes",
    "rayleigh_frequencies",
    "modal_damping",
    "modal_damping_coefficients",
    "modal_forces",
    "assumed_modes",
    "rigid_properties",
    "ritz_matrices",
    "fe_beam_frequencies",
    "fe_beam_matrices",
    "torsion_frequencies",
    "torsion_shapes",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

# imported here, not lazily: the function assumed_modes has its module's name, and importing the
# module binds the package attribute to the module (truckride._lazy); bound after it, it is the function
from truckride.flex_chassis.assumed_modes import (  # noqa: E402
    DistributedMass,
    LumpedMass,
    assumed_modes,
    rigid_properties,
    ritz_matrices,
)
