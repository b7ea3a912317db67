"""ISO 8608 roads: classes, generation on two coherent wheel tracks, events, analysis,
files (CSV, OpenCRG) and conversion to wheel inputs and MuJoCo heightfields.

One concept per module:

- :mod:`~truckride.terrain.iso8608` — classes A–H (thesis H1–H8), Gd(n), class limits;
- :mod:`~truckride.terrain.profile` — :class:`RoadProfile` (x, z_left, z_right, meta);
- :mod:`~truckride.terrain.generate` — harmonic (ISO Annex), inverse-FFT and thesis generators;
- :mod:`~truckride.terrain.coherence` — isotropic (Dodds & Robson) and Ammon coherence;
- :mod:`~truckride.terrain.events` — half-sine bump (thesis eq. 4.42), sine, step, ramp, pothole;
- :mod:`~truckride.terrain.analysis` — Welch PSD, fitted Gd(n0) and w, ISO class;
- :mod:`~truckride.terrain.io` — CSV and OpenCRG read/write;
- :mod:`~truckride.terrain.convert` — wheel inputs in time, MuJoCo heightfield.
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy): analysis pulls in scipy.signal,
# which a drive does not need
_EXPORTS = {
    "analysis": ("ClassificationResult", "classify", "estimate_psd", "fit_psd"),
    "coherence": ("AmmonCoherence", "ammon_coherency", "isotropic_coherency", "isotropic_coherency_numeric",
                  "track_coherency"),
    "convert": ("HeightField", "hfield_length", "max_cell_size", "to_heightfield", "wheel_inputs"),
    "events": ("half_sine_bump", "half_sine_bump_time", "pothole", "ramp", "sine_road", "step"),
    "generate": ("close_period", "generate_road", "harmonic_sum"),
    "io": ("read_crg", "read_csv", "read_road", "write_crg", "write_csv", "write_road"),
    "iso8608": ("CLASSES", "ISO_BAND", "N0", "class_bounds", "class_of_gd", "displacement_psd", "gd_n0",
                "normalize_class"),
    "obstacles": ("EVENT_KINDS", "Obstacle", "apply_events", "check_reachable", "parse_event"),
    "profile": ("RoadProfile",),
}

__all__ = [
    "Obstacle",
    "EVENT_KINDS",
    "parse_event",
    "apply_events",
    "check_reachable",
    "RoadProfile",
    "CLASSES",
    "ISO_BAND",
    "N0",
    "gd_n0",
    "class_bounds",
    "class_of_gd",
    "normalize_class",
    "displacement_psd",
    "generate_road",
    "close_period",
    "harmonic_sum",
    "AmmonCoherence",
    "isotropic_coherency",
    "isotropic_coherency_numeric",
    "ammon_coherency",
    "track_coherency",
    "half_sine_bump",
    "half_sine_bump_time",
    "sine_road",
    "step",
    "ramp",
    "pothole",
    "estimate_psd",
    "fit_psd",
    "classify",
    "ClassificationResult",
    "read_csv",
    "write_csv",
    "read_crg",
    "write_crg",
    "read_road",
    "write_road",
    "wheel_inputs",
    "to_heightfield",
    "HeightField",
    "max_cell_size",
    "hfield_length",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
