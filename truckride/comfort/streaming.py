"""Streaming ISO 2631-1:1997 evaluation: every metric of :func:`~truckride.comfort.evaluate`,
fed block by block, in memory that does not grow with the record.

An 8-hour working day at 1 kHz is 28.8 M samples per channel (230 MB as float64, several
times that inside an FFT), so the in-memory :func:`~truckride.comfort.evaluate` cannot judge
it. :class:`StreamingComfort` takes the record in blocks of any length and keeps only filter
states and running sums; :meth:`StreamingComfort.result` returns a
:class:`StreamedComfortReport`, a :class:`~truckride.comfort.ComfortReport` with the same
fields (plus ``method`` and ``run_in_s``), so callers use either interchangeably.

Data path per block (``n`` samples × ``k`` channels, acceleration [m/s²], rotations [rad/s²]):

* frequency weighting (ISO 2631-1 6.4, Annex A) by the pre-warped bilinear second-order
  sections of :func:`~truckride.comfort.weighting_sos` (``method="iir"`` of
  :func:`~truckride.comfort.weight`), with the :func:`scipy.signal.sosfilt` state ``zi``
  carried from block to block (:class:`StreamingSos`). ``sosfilt`` runs sample by sample, so any
  split of the record gives the bit-identical weighted signal (tested);
* accumulators after a run-in ``run_in`` [s] (the filters run through it, the sums do not,
  so a start-up transient of model or filters is left out): Σa², Σa_w², Σa_w⁴ (compensated,
  Neumaier), max|a_w|; the exponential running mean square
  ``m[n] = e^{-Δt/τ} m[n-1] + (1 - e^{-Δt/τ}) a_w²[n]`` (6.3.1, as
  :func:`~truckride.comfort.running_rms`, state carried) and its maximum → MTVV; the linear
  (rectangular, τ) running mean square from the last ``τ·fs`` squared samples → linear MTVV;
  VDV ``= [Σ a_w⁴/fs]^¼`` (6.3.2); MSDV ``= [Σ a_w²/fs]^½`` (clause 9, Wf);
  crest factor max|a_w|/a_w (6.2.1);
* BS 6841 (Wb for z, Wd for x, y) and the Pradko absorbed power as further IIR filters with
  state (bilinear transform of their analogue forms);
* the unweighted one-third-octave band r.m.s. 0.5–80 Hz by :class:`ThirdOctaveBank`, a
  multirate bank of order-3 Butterworth band-passes per IEC 61260-1 base-10 band edges.

Agreement (measured in ``tests/comfort/test_comfort_streaming.py``):

* with the in-memory ``evaluate(..., method="iir")`` on the same samples (run-in 0): a_rms,
  a_w, peak, crest factor, MTVV (both forms), VDV, MSDV to round-off (rtol 1e-12; the sums
  are pairwise within a block and compensated across blocks, the in-memory ones pairwise over
  the record);
* with the default FFT weighting of ``evaluate``: the IIR realisation's magnitude error is
  < 0.002 dB below 16 Hz, −0.02 dB at 31.5 Hz, −0.12 dB at 80 Hz, −0.29 dB at 100 Hz (Wk,
  fs = 1 kHz; :mod:`truckride.comfort.digital`). Since ``a_w² = ∫ r(f)² |W(f)|² S(f) df`` with
  ``r = |H_iir|/|W|``, the a_w ratio lies between the extremes of ``r`` over the frequencies
  that carry weighted power; a truck seat or frame signal has < 2 % of its Wk/Wd-weighted
  power above 16 Hz and < 0.1 % above 31.5 Hz, which bounds |Δa_w|/a_w by
  ½(4.4e-4 + 0.02·4.5e-3 + 0.001·6.5e-2) ≈ 3e-4. The tests use rtol 1e-3 on a_w, VDV, MTVV
  and peak (the latter two carry the small phase difference of the two realisations too;
  measured: ≤ 7e-5 on a_w, ≤ 1.5e-4 on peak for the modal truck on a class C road);
* band r.m.s. against the FFT :func:`~truckride.comfort.third_octave_spectrum`: a filter
  bank is not a brick wall. An order-N Butterworth band-pass passes white noise over an
  effective bandwidth (π/2N)/sin(π/2N) times its −3 dB width, 1.047 for N = 3, so on a flat
  spectrum every band reads √1.047 = +2.3 % (+0.20 dB; within the ±0.4 dB normalised
  effective-bandwidth deviation of IEC 61260-1 class 1, a limit quoted from memory, not
  checked against the standard's text in this session); on a spectrum that falls steeply across a band
  the skirts add the neighbours' energy (a band 10 dB below its neighbour read +3.3 dB).
  Tested: on a flat (white) multisine every band's mean square is 1.047 ± 0.5 % times its
  width (measured 1.045–1.046), i.e. +2.3 % r.m.s. over the FFT up to the FFT's whole-bin
  quantisation; on the modal truck's seat and frame (100 s), bands within 20 dB of the
  maximum agree with the FFT within ±1 dB where no neighbour is > 6 dB stronger, and within
  −1…+4 dB in a dip; the 1978 reduced-comfort exposure and the VDI 2057 K within 5 %
  (measured 1.4 %, 0.3 %). The streamed multirate bank itself equals its frequency-domain
  steady state Σ|H_AA·H_band|²·p_k on a periodic multisine to 1e-5 (aliasing included).

Memory: the state is O(bands + τ·fs) floats per channel (filter states, sums, and the last
τ·fs squared samples for the linear running r.m.s.: 8 kB at 1 kHz), independent of the
record's length; a block's temporaries are O(block). Measured (``benchmarks/bench_streaming.py``,
one core): peak heap 1.0 MB for one channel in 10-s blocks whether the record lasts 60 s or
3600 s, against 248 MB for ``evaluate`` of 3600 s (its 29 MB input included). Speed: each
block passes ≈ 35 filters, ≈ 0.3 ms of fixed cost per block, so blocks of >= 10 s amortise it:
0.15 s per 10⁶ samples and channel in 10-s blocks, 0.44 s in 1-s blocks, against 0.30 s for
the in-memory ``evaluate`` (FFT).

References
----------
.. [1] ISO 2631-1:1997, Mechanical vibration and shock — Evaluation of human exposure to
   whole-body vibration — Part 1: General requirements (6.1–6.5, Annex A, clause 9).
.. [2] IEC 61260-1:2014, Electroacoustics — Octave-band and fractional-octave-band filters —
   Part 1: Specifications (base-10 band edges; normalised effective bandwidth).
.. [3] BS 6841:1987; Pradko, Lee & Kaluza (1966), via :mod:`truckride.comfort.protocols`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.signal

from truckride._validate import non_negative, positive
from truckride.comfort import iso2631, metrics, octave, protocols
from truckride.comfort.digital import check_sampling_rate, min_sampling_rate, weighting_sos
from truckride.comfort.report import ComfortReport
from truckride.comfort.weighting import weighting_params
from truckride.errors import InputError

__all__ = ["StreamingComfort", "StreamedComfortReport", "ThirdOctaveBank", "StreamingSos", "evaluate_stream"]

# Multirate bank: a band runs at the lowest stage rate fs/2^j that is >= _RATE_PER_EDGE times
# its upper edge (edge at <= 0.4 of that stage's Nyquist, where the bilinear design is close to
# its analogue prototype); so each stage below the top holds one octave (three bands).
_RATE_PER_EDGE = 5.0
# Anti-alias low-pass before each decimation by 2: Butterworth order 6 at 0.45 of the current
# Nyquist. Pass band needed: the bands of the lower stages, <= 0.2 of the current Nyquist
# (power loss 1e-5 there); what folds onto them lies at >= 0.8 of it, where the digital
# Butterworth (zeros at Nyquist) is down by >= 67 dB (104 dB at 0.9).
_AA_ORDER = 6
_AA_CUTOFF = 0.45
_BAND_ORDER = 3  # IEC 61260-1 filters are commonly order-3 Butterworth band-passes
_FT_PER_M = 1.0 / 0.3048


class _Sum:
    """Neumaier-compensated running sums, an array of them updated together once per block.

    Why: thousands of block sums added in plain float64 would lose ~n_blocks·eps relative;
    compensation keeps each total at round-off whatever the number of blocks. One array add
    per block (not one per band) because each add costs a few µs of numpy calls.
    """

    __slots__ = ("s", "c")

    def __init__(self, shape):
        self.s = np.zeros(shape)
        self.c = np.zeros(shape)

    def add(self, x: np.ndarray) -> None:
        t = self.s + x
        big = np.abs(self.s) >= np.abs(x)
        self.c += np.where(big, (self.s - t) + x, (x - t) + self.s)
        self.s = t

    @property
    def value(self) -> np.ndarray:
        return self.s + self.c


class StreamingSos:
    """A cascade of second-order sections fed a block at a time, its state carried.

    The filter is :func:`scipy.signal.sosfilt` with its state ``zi`` carried from block to
    block, so any split of a record gives the bit-identical output of one call on the whole.
    ``sosfilt`` costs tens of µs a call whatever the block (it validates and re-lays out its
    arguments); blocks of at most :attr:`SHORT` samples (an agent stepping at 1 kHz feeds one)
    run instead on Python floats in the operation order of SciPy's loop
    (``y = b0 x + z0; z0 = b1 x - a1 y + z1; z1 = b2 x - a2 y``), equal to ``sosfilt`` bit for bit
    (``tests/comfort/test_comfort_streaming.py``).

    Parameters
    ----------
    sos : array_like, shape (n_sections, 6)
        Second-order sections (``a0 = 1``), as :func:`scipy.signal.sosfilt` takes them.
    n_channels : int
        Channels filtered side by side, each with its own state.
    axis : {-1, 0}
        The time axis of a block: -1, blocks of shape (n_channels, n_samples); 0, (n_samples, n_channels).
    """

    #: blocks up to this many samples run on Python floats
    SHORT = 8

    def __init__(self, sos, n_channels: int, *, axis: int = -1):
        self.sos = np.ascontiguousarray(sos, dtype=float)
        if self.sos.ndim != 2 or self.sos.shape[1] != 6:
            raise InputError(f"sos must have shape (n_sections, 6), got {self.sos.shape}")
        if axis not in (0, -1, 1):
            raise InputError(f"axis must be 0 (samples, channels) or -1 (channels, samples), got {axis!r}")
        self.axis = 0 if axis == 0 else -1
        self.n = int(n_channels)
        self._c = [tuple(float(v) for v in row[[0, 1, 2, 4, 5]]) for row in self.sos]
        self.reset()

    def reset(self) -> None:
        """Zero state (a filter switched on at rest)."""
        m = self.sos.shape[0]
        self._zi = np.zeros((m, 2, self.n) if self.axis == 0 else (m, self.n, 2))  # sosfilt's layout
        self._z = [[[0.0, 0.0] for _ in self._c] for _ in range(self.n)]  # per channel, per section
        self._in_py = True

    @property
    def zi(self) -> np.ndarray:
        """The state now, in :func:`scipy.signal.sosfilt`'s layout for :attr:`axis` (a copy)."""
        return self._state_array().copy()

    def _state_array(self) -> np.ndarray:
        if self._in_py:
            z = np.array(self._z, dtype=float).reshape(self.n, len(self._c), 2)  # (channel, section, 2)
            self._zi = z.transpose(1, 2, 0).copy() if self.axis == 0 else z.transpose(1, 0, 2).copy()
            self._in_py = False
        return self._zi

    def __call__(self, x) -> np.ndarray:
        """Filter a block (shape by :attr:`axis`); returns a new array of the same shape."""
        x = np.asarray(x, dtype=float)
        n = x.shape[self.axis]
        if n > self.SHORT:
            y, self._zi = scipy.signal.sosfilt(self.sos, x, axis=self.axis, zi=self._state_array())
            return y
        if not self._in_py:
            zi = self._zi if self.axis == -1 else self._zi.transpose(0, 2, 1)  # (section, channel, 2)
            self._z = [[[float(zi[i, ch, 0]), float(zi[i, ch, 1])] for i in range(len(self._c))]
                       for ch in range(self.n)]
            self._in_py = True
        xt = x if self.axis == 0 else x.T  # (samples, channels)
        out = np.empty(xt.shape)
        for j, row in enumerate(xt.tolist()):
            for ch in range(self.n):
                v = row[ch]
                for (b0, b1, b2, a1, a2), z in zip(self._c, self._z[ch], strict=True):
                    y = b0 * v + z[0]
                    z[0] = b1 * v - a1 * y + z[1]
                    z[1] = b2 * v - a2 * y
                    v = y
                out[j, ch] = v
        return out if self.axis == 0 else out.T.copy()


def _spectrum_fmax(fs: float) -> float:
    """Highest band centre [Hz] evaluate() reports at ``fs`` (80 Hz unless fs/2 <= 89.2 Hz)."""
    if fs / 2 > 89.2:
        return 80.0
    return octave.nominal_centre(int(np.floor(10 * np.log10(fs / 2 / 10 ** (1 / 20)))))


class ThirdOctaveBank:
    """Streaming one-third-octave band r.m.s. by a multirate IIR filter bank.

    Bands per IEC 61260-1 base 10 (:func:`truckride.comfort.octave.band_edges`): exact centre
    10^(n/10) Hz, −3 dB edges at centre·10^(±1/20). Each band is an order-3 Butterworth
    band-pass (:func:`scipy.signal.butter`, digital design with pre-warped edges) run at the
    lowest rate fs/2^j that is >= 5 times its upper edge; the signal reaches that rate by
    successive anti-aliased decimation by 2 (the usual real-time analyser design).

    Why multirate: at fs = 1 kHz a full-rate bank of 23 bands costs 69 sections per sample,
    the multirate one ≈ 15 (three anti-alias sections at the full rate, an octave of bands
    plus anti-alias at each halved rate), and the low bands become well conditioned (a
    0.5 Hz band-pass at 1 kHz has poles within 4e-4 of z = 1). Decimation keeps the samples
    whose global index is even, so blocks of any size give the same band values.

    Parameters
    ----------
    fs : float
        Sampling rate [Hz].
    fmin, fmax : float
        Lowest and highest band centre [Hz] (nominal labels accepted); the upper edge of the
        ``fmax`` band must lie below fs/2.
    n_channels : int
        Columns k of each block.
    skip : int
        Input samples filtered but not accumulated (run-in) [-], >= 0.

    Raises
    ------
    InputError
        A band above Nyquist, no band in [fmin, fmax], n_channels < 1, skip < 0.

    Notes
    -----
    On a flat spectrum each band reads √1.047 = +2.3 % above the FFT band summation of
    :func:`~truckride.comfort.third_octave_spectrum` (effective noise bandwidth of an order-3
    Butterworth, (π/6)/sin(π/6)); see the module notes for peaked spectra.
    """

    def __init__(self, fs: float, fmin: float = 0.5, fmax: float = 80.0, *, n_channels: int = 1, skip: int = 0):
        self.fs = positive("sampling rate fs", fs, "Hz")
        self.band_numbers = octave.band_numbers(fmin, fmax)
        fm, lo, hi = octave.band_edges(self.band_numbers)
        if hi[-1] >= self.fs / 2:
            raise InputError(
                f"band {octave.nominal_centre(self.band_numbers[-1]):g} Hz reaches {hi[-1]:.4g} Hz, above the "
                f"Nyquist frequency {self.fs / 2:g} Hz; raise fs or lower fmax"
            )
        self.centres = np.array([octave.nominal_centre(n) for n in self.band_numbers])
        self.k = int(non_negative("filter bank channels", n_channels))
        self.skip = int(non_negative("filter bank run-in samples", skip))
        if self.k < 1 or self.k != n_channels or self.skip != skip:
            raise InputError(f"filter bank needs a whole n_channels >= 1 and skip >= 0, got {n_channels!r}, {skip!r}")
        # stage of each band: largest j with fs/2^j >= 5·f_upper (0 if even fs is below that)
        stage = np.maximum(0, np.floor(np.log2(self.fs / (_RATE_PER_EDGE * hi)))).astype(int)
        self.n_stages = int(stage.max()) + 1
        self._bands = [[] for _ in range(self.n_stages)]  # per stage: (band index, StreamingSos)
        for b, (j, f_lo, f_hi) in enumerate(zip(stage, lo, hi, strict=True)):
            rate = self.fs / 2**j
            sos = scipy.signal.butter(_BAND_ORDER, [f_lo, f_hi], btype="bandpass", fs=rate, output="sos")
            self._bands[j].append((b, StreamingSos(sos, self.k)))
        aa = scipy.signal.butter(_AA_ORDER, _AA_CUTOFF, output="sos")  # same normalised design at every stage
        self._aa = [StreamingSos(aa, self.k) for _ in range(self.n_stages - 1)]
        self._count = [0] * self.n_stages  # samples seen at each stage's rate
        self._stage = stage
        self._sum = _Sum((self.band_numbers.size, self.k))

    def update(self, x) -> None:
        """Filter one block and accumulate.

        Parameters
        ----------
        x : array_like, shape (k, n)
            Acceleration [m/s²], channel-major (each row one channel), finite.

        Raises
        ------
        InputError
            Wrong shape or non-finite samples.
        """
        x = np.asarray(x, dtype=float)
        if x.ndim != 2 or x.shape[0] != self.k:
            raise InputError(f"filter bank block has shape {x.shape}; it takes (k, n) = ({self.k}, n), one row per channel")
        if not np.isfinite(x).all():
            raise InputError("filter bank block has a non-finite sample; all samples must be finite")
        self._update(np.ascontiguousarray(x))

    def _update(self, x: np.ndarray) -> None:
        """:meth:`update` without the checks (StreamingComfort has made them)."""
        blk = np.zeros((self.band_numbers.size, self.k))
        for j in range(self.n_stages):
            n = x.shape[1]
            if n == 0:
                break
            start = self._count[j]
            self._count[j] += n
            # first local sample whose input time index (start + i)·2^j is past the run-in
            first = max(0, -(-self.skip // 2**j) - start)
            for b, filt in self._bands[j]:
                y = filt(x)
                if first < n:
                    yy = y[:, first:]
                    blk[b] = np.einsum("ij,ij->i", yy, yy)
            if j + 1 < self.n_stages:
                y = self._aa[j](x)
                x = y[:, (-start) % 2 :: 2]  # keep even global indices: block-size invariant
        self._sum.add(blk)

    def accumulated(self, j: int) -> int:
        """Samples accumulated so far at stage ``j`` (rate fs/2^j) [-]."""
        return max(0, self._count[j] - (-(-self.skip // 2**j)))

    def band_rms(self) -> tuple[np.ndarray, np.ndarray]:
        """Nominal centres [Hz] and band r.m.s. [m/s²], shape (bands,) and (bands, k).

        A band at a stage that has accumulated nothing yet reads NaN.
        """
        out = np.full((self.band_numbers.size, self.k), np.nan)
        total = self._sum.value
        for b, j in enumerate(self._stage):
            m = self.accumulated(int(j))
            if m > 0:
                out[b] = np.sqrt(np.maximum(total[b] / m, 0.0))
        return self.centres.copy(), out


def _pradko_sos(fs: float) -> np.ndarray:
    """Pradko vertical absorbed-power filter [per m/s²] as bilinear SOS (protocols.PRADKO_VERTICAL).

    H(s) = 14.5·s·(s + 44)/((s + 63)(s² + 24 s + 750)) with input in ft/s²; its poles lie at
    10 Hz and 4.4 Hz, where the bilinear transform's frequency warping is 0.5 % at the lowest
    allowed fs = 250 Hz and 0.03 % at 1 kHz.
    """
    num, den = protocols.PRADKO_VERTICAL
    z, p, g = scipy.signal.tf2zpk(num, den)
    zd, pd, gd = scipy.signal.bilinear_zpk(z, p, g * _FT_PER_M, fs)
    return scipy.signal.zpk2sos(zd, pd, gd)


@dataclass(frozen=True)
class StreamedComfortReport(ComfortReport):
    """A :class:`~truckride.comfort.ComfortReport` made by :class:`StreamingComfort`.

    Same fields and meaning as :func:`~truckride.comfort.evaluate`'s report, plus:

    Attributes
    ----------
    method : str
        How it was computed (streamed IIR weighting, filter-bank spectrum).
    run_in_s : float
        Time filtered but left out of every metric before ``duration_s`` began [s].
    """

    method: str = "streaming"
    run_in_s: float = 0.0

    def summary(self, name: str = "") -> str:
        """Human-readable multi-line text (ends with how it was computed)."""
        return ComfortReport.summary(self, name) + f"\n  method                  {self.method}; run-in {self.run_in_s:g} s"


_METHOD = ("streaming: IIR weighting (pre-warped bilinear SOS, state across blocks), exponential and linear "
           "running r.m.s., 1/3-octave multirate Butterworth-3 filter bank")


class StreamingComfort:
    """ISO 2631-1:1997 metrics of one or more channels, fed in blocks (memory flat in duration).

    Parameters
    ----------
    fs : float
        Sampling rate [Hz], >= 2.5·f2 of each weighting (250 Hz for Wk, Wd).
    axis : str or sequence of str
        Basicentric axis of the single channel (``"z"``), or one axis per column of a
        multi-channel block (``("x", "y", "z")``).
    weighting : str or sequence of str, optional
        Override of the ISO 2631-1 weighting (one for all channels or one per channel);
        default as :func:`~truckride.comfort.evaluate` (Tables 1, 2: Wk for z, Wd for x, y
        at the seat, ...).
    posture : {"seated", "standing"}
    location : {"seat", "backrest", "feet"}
    tau : float
        Running r.m.s. integration time τ [s] (1 s per ISO 2631-1 6.3.1).
    run_in : float
        Leading time [s] that is filtered but left out of every metric, >= 0.
    spectrum : bool
        Run the one-third-octave filter bank (x, y, z channels) and what depends on it.

    Raises
    ------
    InputError
        fs too low for a weighting, unknown axis/posture/location/weighting, tau <= 0,
        run_in < 0, a weighting sequence of the wrong length.

    Examples
    --------
    >>> import numpy as np
    >>> sc = StreamingComfort(1000.0, "z")
    >>> t = np.arange(60_000) / 1000.0
    >>> for blk in np.array_split(np.sin(2 * np.pi * 5.0 * t), 7):
    ...     _ = sc.update(blk)
    >>> r = sc.result()
    >>> r.weighting, round(r.a_w, 2)
    ('Wk', 0.73)
    """

    def __init__(self, fs: float, axis: str | Sequence[str] = "z", *, weighting: str | Sequence[str] | None = None,
                 posture: str = "seated", location: str = "seat", tau: float = 1.0, run_in: float = 0.0,
                 spectrum: bool = True):
        self._single = isinstance(axis, str)
        axes = (axis,) if self._single else tuple(axis)
        if not axes or not all(isinstance(a, str) for a in axes):
            raise InputError(f"axis must be one axis name or a non-empty sequence of them, got {axis!r}")
        k = len(axes)
        if weighting is None or isinstance(weighting, str):
            wts = (weighting,) * k
        else:
            wts = tuple(weighting)
            if len(wts) != k:
                raise InputError(f"weighting has {len(wts)} entries for {k} channels {axes}; give one per channel or one for all")
        names = []
        for ax, w in zip(axes, wts, strict=True):
            iso2631._key(posture, location, ax)  # InputError for an axis not evaluated there
            names.append(weighting_params(w if w is not None else iso2631.default_weighting(ax, posture, location)).name)
        self.fs = positive("sampling rate fs", fs, "Hz")
        for w in dict.fromkeys(names):
            check_sampling_rate(self.fs, w)
        self.tau = positive("running r.m.s. time constant tau", tau, "s")
        self.run_in = non_negative("run-in time", run_in, "s")
        self.axes, self.weightings = axes, tuple(names)
        self.posture, self.location, self.k = posture, location, k
        self._n0 = int(round(self.run_in * self.fs))
        self._n_fed = 0
        self._n_blocks = 0

        # BS 6841 weighting per channel where evaluate() reports it (seated seat, fs high enough)
        self._bs = [None] * k
        if posture == "seated" and location == "seat":
            for c, ax in enumerate(axes):
                w = protocols.BS6841_WEIGHTING.get(ax)
                if w and self.fs >= min_sampling_rate(w):
                    self._bs[c] = w
        # one filter per distinct weighting over the columns that need it (ISO or BS 6841):
        # x and y at the seat share Wd for both, so their BS 6841 values cost nothing extra
        need: dict[str, list[int]] = {}
        for c in range(k):
            for w in (names[c], self._bs[c]):
                if w is not None and c not in need.setdefault(w, []):
                    need[w].append(c)
        self._filters = {w: (np.array(cols), StreamingSos(weighting_sos(w, self.fs), len(cols))) for w, cols in need.items()}
        self._iso_src = [(names[c], need[names[c]].index(c)) for c in range(k)]
        self._bs_cols = [c for c in range(k) if self._bs[c] is not None]
        self._bs_src = [(self._bs[c], need[self._bs[c]].index(c)) for c in self._bs_cols]
        self._ap_cols = [c for c in self._bs_cols if axes[c] == "z"]
        self._ap = StreamingSos(_pradko_sos(self.fs), len(self._ap_cols)) if self._ap_cols else None

        # accumulators (after the run-in): rows Σa², Σa_w², Σa_w⁴ per channel
        self._sums = _Sum((3, k))
        self._peak = np.zeros(k)
        d = math.exp(-1.0 / (self.fs * self.tau))
        self._exp = StreamingSos(np.array([[1.0 - d, 0.0, 0.0, 1.0, -d, 0.0]]), k)
        self._max_exp = np.zeros(k)
        self._w = max(1, int(round(self.tau * self.fs)))  # as metrics.running_rms(method="linear")
        self._tail = np.zeros((k, self._w - 1))  # last w-1 squared samples (zeros: empty meter)
        self._max_lin = np.zeros(k)
        self._bs_sums = _Sum((2, len(self._bs_cols)))  # Σb², Σb⁴ of the BS 6841-weighted b
        self._ap2 = _Sum(len(self._ap_cols))

        self._spec_cols = [c for c, ax in enumerate(axes) if ax in ("x", "y", "z")] if spectrum else []
        self._fmax = _spectrum_fmax(self.fs)
        self._bank = None
        if self._spec_cols and self._fmax >= 0.5:
            self._bank = ThirdOctaveBank(self.fs, 0.5, self._fmax, n_channels=len(self._spec_cols), skip=self._n0)

    # ---------------------------------------------------------------- input
    def _check(self, block) -> np.ndarray:
        # blocks are numbered as offered (a rejected one counts), so the message names the caller's block
        idx = self._n_blocks
        self._n_blocks += 1
        try:
            x = np.asarray(block, dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"acceleration block {idx} must be numeric, got {type(block).__name__}") from None
        want = "(n,) or (n, 1)" if self.k == 1 else f"(n, {self.k})"
        if x.ndim == 1 and self.k == 1:
            x = x[:, None]
        if x.ndim != 2 or x.shape[1] != self.k:
            raise InputError(
                f"acceleration block {idx} has shape {x.shape}; this evaluator takes {want} for its "
                + (f"{self.k} channels (axes {', '.join(self.axes)})" if self.k > 1 else f"1 channel (axis {self.axes[0]})")
            )
        bad = ~np.isfinite(x)
        if bad.any():
            i, c = (int(v) for v in np.argwhere(bad)[0])
            raise InputError(
                f"acceleration block {idx} has a non-finite sample ({x[i, c]}) at row {i} "
                f"(sample {self._n_fed + i} of the stream), channel {c} (axis {self.axes[c]}); all samples must be finite"
            )
        return np.ascontiguousarray(x.T)  # channel-major (k, n): each channel's samples contiguous

    # ---------------------------------------------------------------- feeding
    def update(self, block) -> StreamingComfort:
        """Feed the next block of samples.

        Parameters
        ----------
        block : array_like, shape (n,) or (n, k)
            Acceleration [m/s²] ([rad/s²] for rotations), finite; n may be 0. A single-channel
            evaluator also takes shape (n,). A rejected block leaves the state unchanged.

        Returns
        -------
        StreamingComfort
            ``self``, so that calls chain.

        Raises
        ------
        InputError
            Wrong shape, non-numeric or non-finite samples (naming block, row and channel).
        """
        x = self._check(block)
        n = x.shape[1]
        if n == 0:
            return self
        start = self._n_fed
        self._n_fed += n
        first = max(0, self._n0 - start)  # first local sample past the run-in
        out = {w: filt(x[cols]) for w, (cols, filt) in self._filters.items()}
        if self._ap is not None:
            ap = self._ap(x[self._ap_cols])
        if self._bank is not None:
            self._bank._update(x[self._spec_cols])
        if first >= n:
            return self
        aw = np.empty((self.k, n - first))
        for c, (w, i) in enumerate(self._iso_src):
            aw[c] = out[w][i, first:]
        xa = x[:, first:]
        a2 = aw * aw
        self._sums.add(np.stack((np.einsum("ij,ij->i", xa, xa), a2.sum(axis=1), np.einsum("ij,ij->i", a2, a2))))
        np.maximum(self._peak, np.abs(aw).max(axis=1), out=self._peak)
        # exponential running mean square (ISO 2631-1 eq. 4 as a first-order recursion;
        # one section [1-d, 0, 0, 1, -d, 0] is bit-identical to metrics.running_rms's lfilter)
        ms = self._exp(a2)
        np.maximum(self._max_exp, ms.max(axis=1), out=self._max_exp)
        # linear running mean square: window sums over the last w squared samples
        cat = np.concatenate((self._tail, a2), axis=1)
        csum = np.concatenate((np.zeros((self.k, 1)), np.cumsum(cat, axis=1)), axis=1)
        win = (csum[:, self._w :] - csum[:, : -self._w]) / self._w
        np.maximum(self._max_lin, win.max(axis=1), out=self._max_lin)
        self._tail = cat[:, cat.shape[1] - (self._w - 1) :].copy()
        if self._bs_cols:
            b = np.stack([out[w][i, first:] for w, i in self._bs_src])
            b2 = b * b
            self._bs_sums.add(np.stack((b2.sum(axis=1), np.einsum("ij,ij->i", b2, b2))))
        if self._ap is not None:
            y = ap[:, first:]
            self._ap2.add(np.einsum("ij,ij->i", y, y))
        return self

    # ---------------------------------------------------------------- state
    @property
    def samples_fed(self) -> int:
        """Samples fed so far, run-in included [-]."""
        return self._n_fed

    @property
    def time_fed_s(self) -> float:
        """Time fed so far, run-in included [s]."""
        return self._n_fed / self.fs

    @property
    def samples_accumulated(self) -> int:
        """Samples after the run-in, i.e. in the metrics [-]."""
        return max(0, self._n_fed - self._n0)

    # ---------------------------------------------------------------- result
    def result(self) -> StreamedComfortReport | tuple[StreamedComfortReport, ...]:
        """The report(s) of what has been fed after the run-in (may be called mid-stream).

        Returns
        -------
        StreamedComfortReport or tuple of StreamedComfortReport
            One report for a single-axis evaluator, else one per channel in column order;
            fields as :func:`~truckride.comfort.evaluate` (the one-third-octave spectrum
            starts at the lowest band the duration resolves, as there).

        Raises
        ------
        InputError
            Fewer than 2 samples after the run-in.
        """
        N = self.samples_accumulated
        if N < 2:
            raise InputError(
                f"only {N} sample{'s' if N != 1 else ''} after the run-in of {self.run_in:g} s "
                f"(fed {self._n_fed} samples, {self.time_fed_s:g} s); need at least 2"
            )
        fs, T = self.fs, N / self.fs
        sa2, sw2, sw4 = self._sums.value
        a_rms = np.sqrt(sa2 / N)
        a_w = np.sqrt(sw2 / N)
        vdv = (sw4 / fs) ** 0.25
        mt = np.sqrt(np.maximum(self._max_exp, 0.0))
        mt_lin = np.sqrt(np.maximum(self._max_lin, 0.0))
        bands = None
        if self._bank is not None:
            fmin = octave.lowest_resolved_band(T, 0.5)
            if fmin <= self._fmax:
                centres, rms = self._bank.band_rms()
                keep = centres >= fmin - 1e-9
                bands = (centres[keep], rms[keep])
        bs2, bs4 = self._bs_sums.value
        bs2, bs4 = bs2 / N, bs4 / fs
        reps = []
        for c, ax in enumerate(self.axes):
            aw_c, pk = float(a_w[c]), float(self._peak[c])
            cf = pk / aw_c if aw_c > 0 else math.inf
            v = float(vdv[c])
            add = metrics.additional_methods(aw_c, cf, float(mt[c]), v, T)
            kc = iso2631.multiplying_factor(ax, self.posture, self.location, purpose="comfort")
            kh = iso2631.multiplying_factor(ax, self.posture, self.location, purpose="health")
            comfort_value = (kc if kc is not None else 1.0) * aw_c
            health = iso2631.health_caution_zone(kh * aw_c, kh * v, T).to_dict() if kh is not None else None
            cen, band = (), ()
            rc_h = gov = k_vdi = None
            if bands is not None and c in self._spec_cols:
                s = self._spec_cols.index(c)
                cen = tuple(float(f) for f in bands[0])
                band = tuple(float(r) for r in bands[1][:, s])
                if bands[0][-1] >= 1.0:
                    ex = octave.allowed_exposure_time(bands[0], bands[1][:, s], ax)
                    rc_h, gov = ex["hours"], ex["governing_band_hz"]
                    k_vdi = protocols.vdi2057_k(bands[0], bands[1][:, s], ax)
            bs = ap = None
            if c in self._bs_cols:
                i = self._bs_cols.index(c)
                b_aw, b_v = float(np.sqrt(bs2[i])), float(bs4[i] ** 0.25)
                bs = {"weighting": self._bs[c], "a_w": b_aw, "vdv": b_v, "evdv": 1.4 * b_aw * T**0.25,
                      "vdv_over_action_level": bool(b_v >= protocols.BS6841_ACTION_VDV)}
            if c in self._ap_cols:
                ap = float(self._ap2.value[self._ap_cols.index(c)] / N)
            reps.append(StreamedComfortReport(
                axis=ax, posture=self.posture, location=self.location, weighting=self.weightings[c], fs=fs,
                duration_s=T, a_rms=float(a_rms[c]), a_w=aw_c, peak_w=pk, crest_factor=cf, tau_s=self.tau,
                mtvv=float(mt[c]), mtvv_linear=float(mt_lin[c]), vdv=v,
                msdv=float(np.sqrt(sw2[c] / fs)) if self.weightings[c] == "Wf" else None,
                mtvv_ratio=add["mtvv_ratio"], vdv_ratio=add["vdv_ratio"], additional_methods_needed=add["needed"],
                k_comfort=kc, k_health=kh, comfort_value=comfort_value,
                comfort_categories=iso2631.comfort_categories(comfort_value), health=health,
                band_centres_hz=cen, band_rms=band, reduced_comfort_hours=rc_h, governing_band_hz=gov,
                vdi2057_k=k_vdi, absorbed_power_w=ap, bs6841=bs, method=_METHOD, run_in_s=self.run_in,
            ))
        return reps[0] if self._single else tuple(reps)


def evaluate_stream(blocks: Iterable, fs: float, axis: str | Sequence[str] = "z", **kw):
    """Feed an iterable of blocks to a :class:`StreamingComfort` and return its result.

    Parameters
    ----------
    blocks : iterable of array_like
        Blocks of shape (n,) or (n, k) [m/s²], e.g. chunks read from disk or yielded by a run.
    fs : float
        Sampling rate [Hz].
    axis : str or sequence of str
        As :class:`StreamingComfort`.
    **kw
        Passed to :class:`StreamingComfort` (weighting, posture, location, tau, run_in, spectrum).

    Returns
    -------
    StreamedComfortReport or tuple of StreamedComfortReport
    """
    sc = StreamingComfort(fs, axis, **kw)
    for blk in blocks:
        sc.update(blk)
    return sc.result()
