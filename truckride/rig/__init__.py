"""The thesis chapter-5 quarter-car test rig (leaf spring + MR damper on a cam) and its RSM study.

Data path: :mod:`.params` (Tables 5.1/5.2, TOML) → :mod:`.leaf` (rate from geometry, Dahl
inter-leaf friction) + :mod:`.cam` (half-sine cam) + :class:`truckride.damper.BoucWenMRDamper`
(eqs. 5.1–5.2, Table 5.7) → :mod:`.model` (simulation → :class:`truckride.signals.Signals`,
Welch PSD as thesis Figs. 5.20–5.22) → :mod:`.study` (the 3 × 3 test matrix, plots) and
:mod:`.rsm` (§5.8: face-centred central composite design, quadratic response surface with
statsmodels, ANOVA with forward selection, optimum with scipy).

>>> from truckride.rig import simulate_rig, rig_psd
>>> r = rig_psd(simulate_rig("thesis", 5.0, 0.15, duration=4.0), run_in=1.0, window=2.0)
>>> r.peak_psd > 0
True
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): loaded by the command that uses
# them (statsmodels, scipy.optimize under rsm)
_EXPORTS = {
    "cam": ("CAM_SHAPES", "cam_harmonics", "cam_lift"),
    "leaf": ("LeafSpring", "dahl_cycle_energy", "dahl_step", "leaf_spring_rate"),
    "model": ("THESIS_CURRENTS", "THESIS_FREQUENCIES", "RigPSD", "build_rig_model", "linear_part", "rig_psd",
              "simulate_rig", "simulate_rig_batch"),
    "params": ("BUILTIN_RIG_SETS", "PSI", "LeafSpringSpec", "RigParams", "load_rig", "rig_from_dict",
               "tire_stiffness_at_pressure"),
}

__all__ = [
    "BUILTIN_RIG_SETS",
    "CAM_SHAPES",
    "LeafSpring",
    "LeafSpringSpec",
    "PSI",
    "RigPSD",
    "RigParams",
    "THESIS_CURRENTS",
    "THESIS_FREQUENCIES",
    "build_rig_model",
    "cam_harmonics",
    "cam_lift",
    "dahl_cycle_energy",
    "dahl_step",
    "leaf_spring_rate",
    "linear_part",
    "load_rig",
    "rig_from_dict",
    "rig_psd",
    "simulate_rig",
    "simulate_rig_batch",
    "tire_stiffness_at_pressure",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
