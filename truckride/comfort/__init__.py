"""ISO 2631-1:1997 whole-body vibration evaluation and its peers (BS 6841, VDI 2057, absorbed power).

Data path: acceleration history [m/s²] → :func:`weight` (Annex A weightings, exact
frequency-domain realisation) → :mod:`~truckride.comfort.metrics` (a_w, running r.m.s.,
MTVV, VDV, crest factor) → :mod:`~truckride.comfort.iso2631` rules (total value, comfort
category, health caution zone) → :class:`ComfortReport`. The analytic models use
:func:`spectral_aw` on a PSD instead.

Modules: ``weighting`` (analogue definitions), ``digital`` (sampled realisation),
``metrics``, ``iso2631``, ``octave`` (1/3-octave spectra, ISO 2631:1978 boundaries),
``protocols`` (VDI 2057, absorbed power, BS 6841), ``iso8041`` (meter test signals),
``report`` (:func:`evaluate`).
"""

from truckride._lazy import lazy_exports

# public name -> submodule, imported on first use (truckride._lazy), so a command loads only the
# evaluation it runs.  Also here: daily exposure (A(8), daily VDV, Directive 2002/44/EC values),
# streaming evaluation (memory flat in the record's length, the same report type as evaluate()) and
# ISO 2631-5:2004 shock evaluation (spine response, D_k, S_ed, factor R).
_EXPORTS = {
    "digital": ("check_sampling_rate", "min_sampling_rate", "weight", "weighting_sos"),
    "iso2631": ("comfort_categories", "default_weighting", "health_caution_zone", "multiplying_factor",
                "spectral_aw", "vibration_total_value"),
    "metrics": ("crest_factor", "msdv", "mtvv", "rms", "running_rms", "vdv"),
    "octave": ("allowed_exposure_time", "reduced_comfort_boundary", "third_octave_spectrum"),
    "protocols": ("absorbed_power", "bs6841", "vdi2057_k"),
    "report": ("ComfortReport", "evaluate", "evaluate_signals", "total_value"),
    "weighting": ("WEIGHTINGS", "frequency_response"),
    "exposure": ("A8_ACTION", "A8_LIMIT", "VDV_ACTION", "VDV_LIMIT", "DailyExposure", "PartialExposure",
                 "a8", "daily_exposure", "daily_vdv"),
    "streaming": ("StreamedComfortReport", "StreamingComfort", "ThirdOctaveBank", "evaluate_stream"),
    "iso2631_5": ("ShockDose", "shock_dose", "spine_response"),
}

__all__ = [
    "WEIGHTINGS",
    "frequency_response",
    "weight",
    "weighting_sos",
    "min_sampling_rate",
    "check_sampling_rate",
    "rms",
    "running_rms",
    "mtvv",
    "vdv",
    "msdv",
    "crest_factor",
    "default_weighting",
    "multiplying_factor",
    "vibration_total_value",
    "comfort_categories",
    "health_caution_zone",
    "spectral_aw",
    "third_octave_spectrum",
    "reduced_comfort_boundary",
    "allowed_exposure_time",
    "vdi2057_k",
    "absorbed_power",
    "bs6841",
    "ComfortReport",
    "evaluate",
    "evaluate_signals",
    "total_value",
    "A8_ACTION", "A8_LIMIT", "VDV_ACTION", "VDV_LIMIT", "DailyExposure", "PartialExposure", "a8",
    "daily_exposure", "daily_vdv",
    "StreamingComfort", "StreamedComfortReport", "ThirdOctaveBank", "evaluate_stream",
    "ShockDose", "shock_dose", "spine_response",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
