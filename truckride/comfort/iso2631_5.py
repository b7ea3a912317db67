"""ISO 2631-5:2004 evaluation of vibration containing multiple shocks (seat x, y, z).

Edition: **ISO 2631-5:2004** (first edition), Annex A (lumbar spine response models)
and Annex C (daily equivalent static compression dose S_ed, factor R). The 2018 second
edition replaced the method (vertical axis only, two exposure regimes; public preview of
ISO 2631-5:2018, scope, via standards.iteh.ai) but its models are not publicly obtainable,
so they are not implemented; every result carries ``edition = "ISO 2631-5:2004"``.

Data path (all at the model rate of 160 Hz, resampled from the input rate):

1. Seat accelerations a_x, a_y, a_z [m/s²] (dynamic: no 1 g offset in z; x forward,
   y left, z up as in ISO 2631-1 / ISO 8855) resampled to 160 Hz with an anti-aliasing
   polyphase filter (:func:`scipy.signal.resample_poly`).
2. Lumbar spine response A_l(t) [m/s²]:
   x, y — a linear second-order model: absolute acceleration of a base-excited single
   degree of freedom, H(s) = (2ζω_n s + ω_n²)/(s² + 2ζω_n s + ω_n²), realised by the
   difference equation at 160 Hz (:data:`XY_B`, :data:`XY_A`);
   z — the recurrent neural network of Annex A (7 tanh neurons; 4 delayed outputs and 8
   delayed inputs; weights :data:`Z_W_HIDDEN`, :data:`Z_W_OUT`).
3. Peaks A_ik of the *response* (not of the seat signal — see "Differences from Chrono"
   below): the largest |A_l| between consecutive zero crossings for x and y; for z only
   the positive (compressive) half-cycles.
4. Acceleration dose D_k = (Σ_i A_ik⁶)^(1/6) [m/s²]; daily dose D_kd = D_k·(t_d/t_m)^(1/6)
   for a daily exposure t_d and measured duration t_m.
5. S_ed = (Σ_k (m_k·D_kd)⁶)^(1/6) [MPa], m_x = 0.015, m_y = 0.035, m_z = 0.032 MPa/(m/s²).
6. Factor R = (Σ_{i=1}^{n} (S_ed·N^(1/6) / (S_u,i − c))⁶)^(1/6), S_u,i = 6.75 − 0.066·(b + i)
   [MPa] for a start age b [years], year counter i, n years of N exposure days and the
   static (gravity) stress c = 0.25 MPa.

Guidance (Annex B/C of the 2004 edition, informative): S_ed < 0.5 MPa low and > 0.8 MPa
high probability of an adverse health effect; R < 0.8 low, R > 1.2 high.

Sources of every number
-----------------------
- m_x, m_y, m_z: ISO 2631-5:2004 eq. for S_ed as quoted in the issue brief, and the same
  values in Chrono ``ChISO2631_Shock_SeatCushionLogger`` [2] and an independent public
  Python implementation found by code search [4]. Two independent sources: verified.
- x/y difference equation: transcribed from Chrono ``ChISO2631_5_Wxy`` [2] (its stated
  source is the standard). Cross-checked here in closed form: its poles give f_n = 2.13 Hz,
  ζ = 0.220 and its zero at s = −30.3 rad/s equals −ω_n/(2ζ), i.e. exactly the SDOF
  absolute-transmissibility structure above with f_n ≈ 2.125 Hz, ζ = 0.22 (the values the
  2004 text is remembered to give: UNVERIFIED against the printed standard; the test
  compares the two frequency responses).
- z network weights: transcribed from Chrono ``ChISO2631_5_Wz`` [2], which states they are
  the standard's. Not seen in the printed standard: UNVERIFIED against the primary source;
  checked against the ISO 8041 shock test signal's expected responses (next item).
- Test signal for the x/y and z models and their expected maximum, minimum and later
  maximum (x/y 3.025, −4.048, 2.065; z 1.661, −1.512, 0.308 m/s², tolerance 10 %):
  Chrono's unit test ``utest_CH_ISO2631.cpp`` [3] ("error limits from ISO 8041");
  ISO 8041:2005 itself not seen: UNVERIFIED against the primary.
- S_u,i = 6.75 − 0.066(b + i) MPa, c = 0.25 MPa, the form of R: the independent
  implementation [4]; also remembered from Annex C. Single secondary source: treated as
  verified in form, UNVERIFIED against the printed standard.
- Guidance values 0.5 / 0.8 MPa: Chrono's header [2] and Alem (2005) [5]; R 0.8 / 1.2:
  memory of Annex C only — UNVERIFIED.
- Defaults b = 20 years, n = 40 years, N = 240 days/year: assumptions of this package (a
  working life of 5-day weeks), not values of the standard.

Differences from Chrono's implementation [2] (used as a documented-behaviour comparison,
no code taken): Chrono counts the peaks of the *unweighted* seat signal (``CalcPeaks(m_inp_x
...)``) instead of the spine response, ignores the last half-cycle, has no daily scaling
(t_d/t_m) and no factor R, fades the input in over 0.2–0.5 s, and works only with a fixed
sampling step; here the peaks are those of A_l(t), every half-cycle counts, t_d scales the
dose, R is computed, and any input rate ≥ 160 Hz is accepted.

References
----------
.. [1] ISO 2631-5:2004, Mechanical vibration and shock — Evaluation of human exposure to
   whole-body vibration — Part 5: Method for evaluation of vibration containing multiple
   shocks. Geneva: ISO. (Second edition ISO 2631-5:2018 supersedes it; not implemented.)
.. [2] Project Chrono, ``src/chrono/utils/ChFilters.h/.cpp`` (ChISO2631_5_Wxy,
   ChISO2631_5_Wz, ChISO2631_Shock_SeatCushionLogger), github.com/projectchrono/chrono,
   BSD-3-Clause.
.. [3] Project Chrono, ``src/tests/unit_tests/core/utest_CH_ISO2631.cpp`` (ShockWxyFilter,
   ShockWzFilter: test signal and expected values).
.. [4] A public Python ISO 2631-5 calculator (S_ed, S_u,i, R) found by code search; the
   index did not name its repository.
.. [5] N. Alem, "Application of the new ISO 2631-5 to health hazard assessment of repeated
   shocks in U.S. Army vehicles", Industrial Health 43 (2005) 403–412.
.. [6] J. Nicol, J. Morrison, G. Roddan, A. Rawicz, "Modelling the dynamic response of the
   human spine to shock and vibration using a recurrent neural network", Heavy Vehicle
   Systems 4 (1997) — origin of the z network.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from truckride._validate import finite_array, positive
from truckride.errors import InputError

__all__ = [
    "EDITION",
    "FS_MODEL",
    "M_K",
    "XY_B",
    "XY_A",
    "XY_FN",
    "XY_ZETA",
    "Z_W_HIDDEN",
    "Z_W_OUT",
    "ShockDose",
    "shock_dose",
    "spine_response",
    "response_peaks",
    "acceleration_dose",
    "factor_r",
    "xy_frequency_response",
]

EDITION = "ISO 2631-5:2004"
FS_MODEL = 160.0  # Hz: the rate at which Annex A's models are defined [2]

# MPa/(m/s²): constants relating the acceleration dose to the spine stress [1], [2], [4].
M_K = {"x": 0.015, "y": 0.035, "z": 0.032}

# x/y lumbar model at 160 Hz: y[n] = b0 u[n] + b1 u[n-1] + b2 u[n-2] - a1 y[n-1] - a2 y[n-2]
# (transcribed from [2]; closed-form check against the SDOF below in the tests).
XY_B = np.array([0.0192752, 0.00433451, -0.0167763])
XY_A = np.array([1.0, -1.957115, 0.963949])
# The SDOF these coefficients realise (memory of [1], consistent with the poles/zero of
# XY_B/XY_A to 0.2 %): UNVERIFIED against the printed standard.
XY_FN = 2.125  # Hz
XY_ZETA = 0.22

# z network [2]: row k = 0..3 weight the delayed outputs A(t-1..t-4), rows 4..11 the
# delayed inputs a(t-1..t-8), row 12 the neuron bias; column j = neuron 0..6.
Z_W_HIDDEN = np.array(
    [
        [0.00130, 0.01841, -0.00336, 0.01471, 0.00174, 0.00137, 0.00145],
        [-0.00646, -0.00565, -0.00539, 0.01544, -0.00542, 0.00381, 0.00497],
        [-0.00091, -0.02073, 0.00708, -0.00091, 0.00255, -0.00216, 0.01001],
        [0.00898, -0.02626, 0.00438, -0.00595, -0.00774, -0.00034, 0.0128],
        [0.00201, 0.00579, 0.00330, -0.00065, -0.00459, -0.00417, -0.00468],
        [0.00158, 0.00859, 0.00166, 0.00490, -0.00546, 0.00057, -0.00797],
        [0.00361, 0.00490, 0.00452, 0.00079, -0.00604, -0.00638, -0.00529],
        [0.00167, -0.00098, 0.00743, 0.00795, -0.01095, 0.00627, -0.00341],
        [-0.00078, -0.00261, 0.00771, 0.00600, -0.00908, 0.00504, 0.00135],
        [-0.00405, -0.00210, 0.00520, 0.00176, -0.00465, -0.00198, 0.00451],
        [-0.00563, 0.00218, -0.00105, 0.00195, 0.00296, -0.00190, 0.00306],
        [-0.00372, 0.00037, -0.00045, -0.00197, 0.00289, -0.00448, 0.00216],
        [-0.31088, -0.95883, -0.67105, 0.14423, 0.04063, 0.07029, 1.03300],
    ]
)
# Output weights of the 7 neurons and the output bias (last entry) [2].
Z_W_OUT = np.array([57.96539, 52.32773, 49.78227, 53.16885, 56.02619, -27.79550, 72.34446, 21.51959])

S_U_INTERCEPT = 6.75  # MPa, ultimate strength at age 0 of the line S_u = 6.75 − 0.066·age [4]
S_U_SLOPE = 0.066  # MPa/year [4]
C_STATIC = 0.25  # MPa, static stress from gravity [4]

_AXES = ("x", "y", "z")


@dataclass(frozen=True)
class ShockDose:
    """Result of :func:`shock_dose` (ISO 2631-5:2004).

    Attributes
    ----------
    edition : str
        ``"ISO 2631-5:2004"``.
    d_k : dict
        Acceleration dose D_k per axis over the measured record [m/s²].
    d_kd : dict
        Daily acceleration dose D_kd = D_k·(t_d/t_m)^(1/6) per axis [m/s²].
    s_ed : float
        Daily equivalent static compression dose S_ed [MPa].
    r : float
        Factor R for ``years`` years of ``days_per_year`` such days from ``start_age`` [-].
    n_peaks : dict
        Number of response peaks counted per axis.
    measured_time, exposure_time : float
        t_m (the record) and t_d (the day) [s].
    start_age, years, days_per_year : float
        b [years], n [years], N [days/year] used for R.
    """

    edition: str
    d_k: dict
    d_kd: dict
    s_ed: float
    r: float
    n_peaks: dict
    measured_time: float
    exposure_time: float
    start_age: float
    years: int
    days_per_year: float
    notes: tuple = field(default=())

    @property
    def repeats(self) -> float:
        """t_d/t_m: how many times a day the daily dose counts the measured record [-]."""
        return self.exposure_time / self.measured_time

    @property
    def assumption(self) -> str:
        """What the daily extrapolation assumes, in words."""
        return (f"the {self.measured_time:.3g} s record repeated {self.repeats:.4g} times a day "
                f"(t_d = {self.exposure_time / 3600:.3g} h of the same ride)")

    @property
    def s_ed_risk(self) -> str:
        """'low' (S_ed < 0.5 MPa), 'moderate' or 'high' (> 0.8 MPa), Annex of [1] (informative)."""
        return "low" if self.s_ed < 0.5 else "high" if self.s_ed > 0.8 else "moderate"

    @property
    def r_risk(self) -> str:
        """'low' (R < 0.8), 'moderate' or 'high' (R > 1.2), Annex C of [1]; thresholds UNVERIFIED."""
        return "low" if self.r < 0.8 else "high" if self.r > 1.2 else "moderate"

    def as_dict(self) -> dict:
        """Flat JSON-ready dict (keys with units), for ``--json`` and result stores."""
        out = {"edition": self.edition}
        for k in _AXES:
            out[f"D_{k} (m/s2)"] = self.d_k[k]
            out[f"D_{k}d (m/s2)"] = self.d_kd[k]
            out[f"peaks_{k}"] = self.n_peaks[k]
        out |= {
            "S_ed (MPa)": self.s_ed,
            "S_ed risk": self.s_ed_risk,
            "R": self.r,
            "R risk": self.r_risk,
            "measured time (s)": self.measured_time,
            "daily exposure (s)": self.exposure_time,
            "start age (years)": self.start_age,
            "exposure years": self.years,
            "days per year": self.days_per_year,
            "daily repetitions of the record": self.repeats,
        }
        return out


def _resample(a: np.ndarray, fs: float) -> np.ndarray:
    """Resample to 160 Hz with an anti-aliasing polyphase FIR (zero phase, so peaks keep their time)."""
    if fs == FS_MODEL:
        return a
    from scipy import signal  # here, not at import: scipy.signal alone costs ~1 s to import

    frac = Fraction(FS_MODEL / fs).limit_denominator(10000)
    if abs(fs * frac.numerator / frac.denominator - FS_MODEL) <= 1e-9 * FS_MODEL:
        return signal.resample_poly(a, frac.numerator, frac.denominator)
    # Irrational ratio: low-pass below the new Nyquist (zero phase), then interpolate.
    sos = signal.butter(8, 0.45 * FS_MODEL, fs=fs, output="sos")
    af = signal.sosfiltfilt(sos, a)
    t = np.arange(a.size) / fs
    tn = np.arange(int(math.floor(t[-1] * FS_MODEL)) + 1) / FS_MODEL
    return np.interp(tn, t, af)


def _check_fs(fs) -> float:
    fs = positive("sampling rate fs", fs, "Hz")
    if fs < FS_MODEL:
        raise InputError(
            f"sampling rate fs = {fs:g} Hz is too low for ISO 2631-5:2004; its spine models run at "
            f"{FS_MODEL:g} Hz, so fs must be >= {FS_MODEL:g} Hz"
        )
    return fs


def _z_network(a: np.ndarray) -> np.ndarray:
    """Annex A recurrent network at 160 Hz: A(t) = Σ_j W_j tanh(Σ_k w_kj A(t−k) + Σ_m w_mj a(t−m) + b_j) + W_0.

    History before the record is zero (as at rest on a smooth road).
    """
    n = a.size
    w_fb = Z_W_HIDDEN[0:4]  # (4, 7) on A(t-1..t-4)
    w_in = Z_W_HIDDEN[4:12]  # (8, 7) on a(t-1..t-8)
    bias = Z_W_HIDDEN[12]
    # The input part is a linear FIR of the past inputs: computed for all t at once.
    a_pad = np.concatenate([np.zeros(8), a])
    drive = np.tile(bias, (n, 1))
    for m in range(8):  # a(t-1-m)
        drive += np.outer(a_pad[7 - m : 7 - m + n], w_in[m])
    # The feedback part is recursive: one step at a time on plain floats (fast in CPython).
    wf = w_fb.T.tolist()  # 7 lists of 4
    W = Z_W_OUT[:7].tolist()
    W0 = float(Z_W_OUT[7])
    out = np.empty(n)
    h1 = h2 = h3 = h4 = 0.0
    tanh = math.tanh
    drv = drive.tolist()
    for t in range(n):
        d = drv[t]
        y = W0
        for j in range(7):
            f = wf[j]
            y += W[j] * tanh(d[j] + f[0] * h1 + f[1] * h2 + f[2] * h3 + f[3] * h4)
        out[t] = y
        h4, h3, h2, h1 = h3, h2, h1, y
    return out


def spine_response(a, fs: float, axis: str) -> np.ndarray:
    """Lumbar spine response acceleration A_l(t) of ISO 2631-5:2004 Annex A, at 160 Hz.

    Parameters
    ----------
    a : array_like
        Seat acceleration along ``axis`` [m/s²], dynamic (no gravity offset), sampled at ``fs``.
    fs : float
        Sampling rate of ``a`` [Hz], >= 160 Hz.
    axis : {'x', 'y', 'z'}
        'x'/'y': linear SDOF model; 'z': recurrent neural network.

    Returns
    -------
    ndarray
        A_l [m/s²] sampled at :data:`FS_MODEL` = 160 Hz (sample i at time i/160 s).

    Raises
    ------
    InputError
        fs < 160 Hz, non-finite samples, fewer than 2 samples, unknown axis.
    """
    if axis not in _AXES:
        raise InputError(f"unknown axis {axis!r}; allowed: x, y, z")
    fs = _check_fs(fs)
    a = finite_array(f"seat acceleration a_{axis}", a, ndim=1, min_len=2)
    a160 = _resample(a, fs)
    if axis == "z":
        return _z_network(a160)
    from scipy import signal

    return signal.lfilter(XY_B, XY_A, a160)


def xy_frequency_response(f) -> tuple[np.ndarray, np.ndarray]:
    """Frequency response of the x/y model: (difference equation at 160 Hz, analogue SDOF).

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], below 80 Hz.

    Returns
    -------
    h_digital, h_sdof : ndarray (complex)
        H(e^{jωT}) of :data:`XY_B`/:data:`XY_A` and (2ζω_n s + ω_n²)/(s² + 2ζω_n s + ω_n²) at
        s = j2πf with f_n = 2.125 Hz, ζ = 0.22.
    """
    from scipy import signal

    f = np.asarray(f, dtype=float)
    _, hd = signal.freqz(XY_B, XY_A, worN=f, fs=FS_MODEL)
    wn = 2 * math.pi * XY_FN
    s = 2j * math.pi * f
    hs = (2 * XY_ZETA * wn * s + wn**2) / (s**2 + 2 * XY_ZETA * wn * s + wn**2)
    return hd, hs


def response_peaks(A, axis: str) -> np.ndarray:
    """Peaks A_ik of a spine response: one per half-cycle between zero crossings [m/s²].

    x, y: max |A| of every half-cycle (positive and negative). z: max A of the positive
    (compressive) half-cycles only. The partial half-cycles at both ends count too, so a
    shock at the end of a record is not lost. Samples equal to 0 belong to the negative side.
    """
    if axis not in _AXES:
        raise InputError(f"unknown axis {axis!r}; allowed: x, y, z")
    A = np.asarray(A, dtype=float)
    if A.size == 0:
        return np.zeros(0)
    pos = A > 0
    starts = np.concatenate([[0], np.flatnonzero(pos[1:] != pos[:-1]) + 1])
    if axis == "z":
        peak = np.maximum.reduceat(A, starts)
        return peak[pos[starts]]
    return np.maximum.reduceat(np.abs(A), starts)


def acceleration_dose(peaks) -> float:
    """D = (Σ A_i⁶)^(1/6) [m/s²] of peaks A_i [m/s²] (0 when there are none)."""
    p = np.abs(np.asarray(peaks, dtype=float))
    if p.size == 0:
        return 0.0
    # Scale by the largest peak first so that the sixth powers cannot overflow.
    top = float(p.max())
    return 0.0 if top == 0.0 else top * float(np.sum((p / top) ** 6)) ** (1.0 / 6.0)


def factor_r(s_ed: float, *, start_age: float = 20.0, years: int = 40, days_per_year: float = 240.0) -> float:
    """Factor R = (Σ_{i=1}^{n} (S_ed·N^(1/6)/(S_u,i − c))⁶)^(1/6) of ISO 2631-5:2004 Annex C.

    Parameters
    ----------
    s_ed : float
        Daily equivalent static compression dose [MPa].
    start_age : float
        b, age at the start of exposure [years] (default 20, an assumption).
    years : int
        n, number of exposure years (default 40, an assumption).
    days_per_year : float
        N, exposure days per year (default 240, an assumption).

    Notes
    -----
    S_u,i = 6.75 − 0.066·(b + i) MPa is the ultimate strength of the lumbar spine at age b + i
    and c = 0.25 MPa the static stress from gravity (source [4]; UNVERIFIED against [1]).
    """
    if not math.isfinite(float(s_ed)) or float(s_ed) < 0:
        raise InputError(f"S_ed must be a finite number >= 0 MPa, got {s_ed!r}")
    b = positive("start age", start_age, "years")
    N = positive("exposure days per year", days_per_year, "days")
    if N > 366:
        raise InputError(f"exposure days per year must be <= 366, got {N:g}")
    if isinstance(years, bool) or int(years) != years or years < 1:
        raise InputError(f"exposure years must be a whole number >= 1, got {years!r}")
    n = int(years)
    age_last = b + n
    margin = S_U_INTERCEPT - S_U_SLOPE * age_last - C_STATIC
    if margin <= 0:
        raise InputError(
            f"start age {b:g} + {n} exposure years = age {age_last:g}: the strength line "
            f"S_u = 6.75 − 0.066·age MPa falls below the static stress 0.25 MPa after age "
            f"{(S_U_INTERCEPT - C_STATIC) / S_U_SLOPE:.1f}; use a smaller age or fewer years"
        )
    i = np.arange(1, n + 1)
    s_u = S_U_INTERCEPT - S_U_SLOPE * (b + i)
    return float(np.sum((float(s_ed) * N ** (1.0 / 6.0) / (s_u - C_STATIC)) ** 6) ** (1.0 / 6.0))


def shock_dose(
    ax,
    ay,
    az,
    fs: float,
    exposure_time: float | None = None,
    *,
    repeats: float | None = None,
    start_age: float = 20.0,
    years: int = 40,
    days_per_year: float = 240.0,
) -> ShockDose:
    """ISO 2631-5:2004 shock evaluation of seat accelerations: D_k, D_kd, S_ed and R.

    Parameters
    ----------
    ax, ay, az : array_like
        Seat accelerations [m/s²] (x forward, y left, z up; dynamic, no 1 g in z), equal
        lengths, sampled at ``fs``. An axis may be given as ``None`` (taken as zero).
    fs : float
        Sampling rate [Hz], >= 160 Hz.
    exposure_time : float
        t_d, daily exposure to this kind of ride [s] (for example 8 h = 28800 s): the record is
        taken as repeated t_d/t_m times a day (a stationary ride).
    repeats : float, optional
        Instead of ``exposure_time``: how many times a day the record is met (a record of one
        obstacle: the obstacles a day); t_d = repeats·t_m.  Exactly one of the two is given.
    start_age, years, days_per_year : float, int, float
        b [years], n [years], N [days/year] for factor R (see :func:`factor_r`).

    Returns
    -------
    ShockDose
        Per-axis D_k and D_kd [m/s²], S_ed [MPa], R, peak counts, ``edition``.

    Raises
    ------
    InputError
        fs < 160 Hz, NaN/inf samples, unequal lengths, exposure_time <= 0, bad R inputs.

    Examples
    --------
    >>> import numpy as np
    >>> fs = 500.0
    >>> t = np.arange(0, 10, 1 / fs)
    >>> az = 5.0 * np.exp(-(((t % 2.0) - 1.0) / 0.05) ** 2)   # a jolt every 2 s
    >>> res = shock_dose(None, None, az, fs, exposure_time=8 * 3600)
    >>> res.edition, res.n_peaks["z"] > 0, res.s_ed > 0
    ('ISO 2631-5:2004', True, True)
    """
    fs = _check_fs(fs)
    if (exposure_time is None) == (repeats is None):
        raise InputError("shock_dose needs exactly one of exposure_time [s] (the day's exposure) and repeats "
                         "(how many times a day the record is met)")
    if repeats is not None:
        repeats = positive("daily repeats of the record", repeats)
    else:
        t_d = positive("daily exposure time", exposure_time, "s")
    given = {k: v for k, v in zip(_AXES, (ax, ay, az), strict=True) if v is not None}
    if not given:
        raise InputError("shock_dose needs at least one of ax, ay, az")
    arrays = {k: finite_array(f"seat acceleration a_{k}", v, ndim=1, min_len=2) for k, v in given.items()}
    sizes = {a.size for a in arrays.values()}
    if len(sizes) > 1:
        raise InputError(
            "seat accelerations must have equal lengths, got "
            + ", ".join(f"a_{k}: {a.size}" for k, a in arrays.items())
        )
    n = sizes.pop()
    t_m = n / fs
    if repeats is not None:
        t_d = repeats * t_m
    d_k, n_peaks = {}, {}
    for k in _AXES:
        if k not in arrays:
            d_k[k], n_peaks[k] = 0.0, 0
            continue
        p = response_peaks(spine_response(arrays[k], fs, k), k)
        d_k[k], n_peaks[k] = acceleration_dose(p), int(p.size)
    scale = (t_d / t_m) ** (1.0 / 6.0)
    d_kd = {k: d_k[k] * scale for k in _AXES}
    s_ed = float(sum((M_K[k] * d_kd[k]) ** 6 for k in _AXES) ** (1.0 / 6.0))
    r = factor_r(s_ed, start_age=start_age, years=years, days_per_year=days_per_year)
    notes = tuple(f"a_{k} not given: D_{k} = 0" for k in _AXES if k not in arrays)
    return ShockDose(
        edition=EDITION,
        d_k=d_k,
        d_kd=d_kd,
        s_ed=s_ed,
        r=r,
        n_peaks=n_peaks,
        measured_time=t_m,
        exposure_time=t_d,
        start_age=float(start_age),
        years=int(years),
        days_per_year=float(days_per_year),
        notes=notes,
    )
