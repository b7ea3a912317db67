"""Suspension seats and their laboratory test (EN ISO 7096 / ISO 10326-1), beside the truck.

:mod:`truckride.seat.model` holds the seat (spring, damper, Dahl friction, progressive end-stops,
cushion), its occupant (rigid test mass or the 7-DOF Patil driver) and the time-domain rig;
:mod:`truckride.seat.iso7096` holds the standard input spectra, the SEAT value and the
transmissibility test. ``truckride seat-test`` runs both from the command line.
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): loaded by the command that uses
# them
_EXPORTS = {
    "iso7096": ("SPECTRAL_CLASSES", "SeatTestResult", "SpectralClass", "Transmissibility", "generate_input",
                "plot_seat_test", "psd_tolerance", "seat_test", "seat_value", "spectral_class", "target_psd",
                "transmissibility_test"),
    "model": ("SEAT_PRESETS", "Occupant", "RigMatrices", "RigRun", "SuspensionSeat",
              "linear_transmissibility", "rig_matrices", "seat_from_seat_params", "seat_preset", "simulate"),
}

__all__ = [
    "SuspensionSeat", "Occupant", "SEAT_PRESETS", "seat_preset", "seat_from_seat_params", "RigMatrices",
    "rig_matrices", "linear_transmissibility", "RigRun", "simulate",
    "SpectralClass", "SPECTRAL_CLASSES", "spectral_class", "target_psd", "psd_tolerance", "generate_input",
    "seat_value", "Transmissibility", "transmissibility_test", "SeatTestResult", "seat_test", "plot_seat_test",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
