"""Semi-active suspension control: laws, an ECU with sensors and the semi-active constraint.

Data path per control instant (1 kHz default, zero-order hold between)::

    plant signals -> SensorModel (noise, latency, velocity integration) -> Controller.force
    -> semi_active_clip (F·v >= 0, inside the damper envelope) -> inverse damper model
    -> command -> damper (truckride.damper) -> delivered force

=========================  ===================================================================
:func:`get_controller`     a law by name (:data:`CONTROLLERS`), defaults from thesis Table 4.2–4.4
:class:`ECU`               sensor model + law + constraint + inverse model, all corners at once
:func:`semi_active_clip`   the one place the semi-active constraint is enforced
:class:`SensorModel`       seeded noise, latency, leaky-integrated velocities
:func:`design_hinf`        H∞ synthesis (``control.hinfsyn``) with γ and closed-loop poles
:class:`TruckPlugin`       adapter for the MuJoCo truck's plugin hook
:func:`cosim_commands`     adapter for :func:`truckride.modal.simulate_cosim`
=========================  ===================================================================

Conventions (extension, tension) are in :mod:`truckride.control.base`.

Each law's arithmetic is one scalar function (:mod:`truckride.control.kernels`, numba-compiled),
which both the law's ``force`` (every corner in one compiled loop) and the compiled ECU kernel
(:mod:`truckride.control.compiled`) call. For the few corners of a vehicle (<= 16) the ECU runs the
envelope, the projection and the inverse damper model on Python floats (:mod:`truckride.damper.base`,
"Few dampers: float loops"), bit-identical to NumPy and several times cheaper.
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): scipy and python-control load
# with the law that uses them
_EXPORTS = {
    "base": ("Controller", "Measured"),
    "constraint": ("semi_active_clip",),
    "ecu": ("ECU", "TruckPlugin", "cosim_commands"),
    "laws": ("BakarModifiedSkyhook", "BalanceContinuous", "BalanceOnOff", "GroundhookContinuous",
             "GroundhookOnOff", "Hybrid", "KashemAdaptiveSkyhook", "Passive", "SkyhookADD",
             "SkyhookContinuous", "SkyhookOnOff", "StreckerModifiedGroundhook"),
    "registry": ("CONTROLLERS", "THESIS_CONTROLLERS", "controller_names", "get_controller"),
    "robust": ("PID", "ClippedLQR", "Hinf", "HinfWeights", "PIDDoubleHinf", "PIDHinf", "design_hinf",
               "lqr_gain", "quarter_car_hinf_plant"),
    "sensors": ("SensorModel",),
}

__all__ = [
    "Controller", "Measured", "semi_active_clip", "ECU", "TruckPlugin", "cosim_commands", "SensorModel",
    "Passive", "SkyhookOnOff", "SkyhookContinuous", "GroundhookOnOff", "GroundhookContinuous", "BalanceOnOff",
    "BalanceContinuous", "StreckerModifiedGroundhook", "BakarModifiedSkyhook", "KashemAdaptiveSkyhook", "Hybrid",
    "SkyhookADD", "PID", "Hinf", "PIDHinf", "PIDDoubleHinf", "ClippedLQR", "HinfWeights", "design_hinf",
    "lqr_gain", "quarter_car_hinf_plant", "CONTROLLERS", "THESIS_CONTROLLERS", "controller_names",
    "get_controller",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
