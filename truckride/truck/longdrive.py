"""Drives of hours: the engines' chunks streamed into ISO 2631-1 metrics, memory flat in the length.

A working day at 1 kHz is 28.8 M control instants; its record (~12 GB of ``sensordata``) cannot
be held.  :func:`drive_streamed` runs an engine with ``keep=False`` (the Python loop with a plugin,
the C rollout without) and consumes each chunk of :data:`CHUNK_PERIODS` instants as it comes:

* the seat's x, y, z accelerations into one :class:`~truckride.comfort.StreamingComfort`
  (Wd, Wd, Wk with state carried across chunks: a_w, VDV, MTVV, crest factor, 1/3-octave bands),
  the body segments' and frame stations' z into another;
* tire forces into running sums (dynamic load coefficient σ_F / F̄, lift-off share F ≤ 0) and
  the suspension travel into its running peak, all after the run-in;
* every acceleration channel (unweighted) into 10-s window mean squares and window periodograms
  (:class:`~truckride.comfort.stationarity.WindowStats`, at most one window held per channel),
  from which the non-stationary-response warning is judged exactly as for an in-memory drive
  (:func:`truckride.range_checks.acc_stationarity`);
* optionally every channel, as means over blocks of 1/``record_rate`` s (a boxcar that sets the
  written rate; a user who wants the full rate asks for a divisor of the control rate), into an
  ``.npy`` file written in place through a memory map and renamed into its name at the end
  (nothing half-written is left under the final name).

The road of such a drive is periodic (:func:`truckride.terrain.close_period`, ``TruckSetup``
``periodic=True``): one period of a harmonic ISO 8608 road, wrapped, so the heightfield, too, is
independent of the drive's length.  The seat weighting here is the IIR realisation (streaming):
within 3e-4 of the default FFT a_w on truck signals (:mod:`truckride.comfort.streaming`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from truckride._validate import non_negative, positive
from truckride.errors import InputError
from truckride.truck.record import channel_names, concat_records, to_signals

__all__ = ["CHUNK_PERIODS", "StreamedDrive", "drive_streamed"]

CHUNK_PERIODS = 10000  #: control instants per chunk (10 s at 1 kHz)


@dataclass
class StreamedDrive:
    """What a streamed drive measured (after the run-in).

    Attributes
    ----------
    seat : tuple of StreamedComfortReport
        x, y, z.
    segments : dict of str -> StreamedComfortReport
        Vertical (z) report per body segment / frame station channel.
    tire_dlc : dict of str -> float
        Dynamic load coefficient σ_F / F̄ per corner [-].
    tire_liftoff : dict of str -> float
        Share of instants with tire force ≤ 0 per corner [-].
    travel_peak : dict of str -> float
        Largest |leaf deflection from static| per corner [m].
    warnings : list of str
        Range warnings (:func:`truckride.range_checks.truck_warnings_from_stats`: tire lift-off,
        travel beyond the clearances, seat end-stop contact), empty when the drive stayed in range.
    periods : int
        Control instants simulated.
    engine : str
    files : list of str
    energy : dict or None
        The run's energy balance (:class:`truckride.truck.energy.EnergyAudit`).
    stationarity : dict of str -> StationarityResult
        Per acceleration channel (empty for fewer than 6 windows after the run-in).
    """

    seat: tuple
    segments: dict
    tire_dlc: dict
    tire_liftoff: dict
    travel_peak: dict
    periods: int
    engine: str
    files: list = field(default_factory=list)
    warnings: list = field(default_factory=list)
    stationarity: dict = field(default_factory=dict)
    energy: dict | None = None


class _Writer:
    """Block means of every channel at ``rate`` into ``path`` (.npy via a memory map, renamed at the end)."""

    def __init__(self, path: Path, names, fs: float, rate: float, n_rows: int):
        q = fs / positive("record rate", rate, "Hz")
        if abs(q - round(q)) > 1e-9 or round(q) < 1:
            raise InputError(f"record rate {rate:g} Hz must divide the control rate {fs:g} Hz (e.g. 1, 10, 100)")
        self.q, self.names, self.path = int(round(q)), list(names), Path(path)
        self.tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        self.rows = n_rows // self.q
        self.mm = np.lib.format.open_memmap(self.tmp, mode="w+", dtype=np.float32, shape=(self.rows, len(self.names)))
        self._carry = np.empty((0, len(self.names)))
        self._i = 0

    def add(self, block: np.ndarray) -> None:
        x = np.concatenate([self._carry, block]) if self._carry.size else block
        full = (x.shape[0] // self.q) * self.q
        if full:
            means = x[:full].reshape(-1, self.q, x.shape[1]).mean(axis=1)
            take = min(means.shape[0], self.rows - self._i)
            self.mm[self._i:self._i + take] = means[:take]
            self._i += take
        self._carry = x[full:].copy()

    def close(self) -> None:
        self.mm.flush()
        del self.mm
        os.replace(self.tmp, self.path)

    def abort(self) -> None:
        try:
            del self.mm
        except AttributeError:
            pass
        self.tmp.unlink(missing_ok=True)


def drive_streamed(sim, plugin=None, *, run_in: float, segments=(), record: Path | None = None,
                   record_rate: float = 10.0, progress: bool = False) -> StreamedDrive:
    """Run ``sim`` (a :class:`~truckride.truck.setup.TruckSetup`) streaming its metrics (module docstring).

    Parameters
    ----------
    plugin : DamperPlugin, optional
        With a plugin the compiled engine steps the run where the plugin has a compiled form, else
        the Python loop; passive runs the C rollout.
    run_in : float
        Seconds left out of every metric [s].
    segments : sequence of str
        z-acceleration channels to judge besides the seat (e.g. ``driver_head_acc_z``).
    record : Path, optional
        ``.npy`` file for every channel at ``record_rate`` [Hz] (columns in
        :func:`~truckride.truck.record.channel_names` order, float32).
    progress : bool
        A tqdm bar over the simulated time.
    """
    from truckride.comfort.streaming import StreamingComfort
    from truckride.truck.engines.loop import run_loop
    from truckride.truck.engines.rollout import run_rollout

    run_in = non_negative("run-in", run_in, "s")
    fs = 1.0 / sim.control_period
    n = int(round(sim.duration / sim.control_period))
    if run_in >= sim.duration:
        raise InputError(f"run-in {run_in:g} s must be shorter than the drive ({sim.duration:g} s)")
    seat = StreamingComfort(fs, ("x", "y", "z"), run_in=run_in)
    segs = list(segments)
    seg_sc = StreamingComfort(fs, ("z",) * len(segs), run_in=run_in, spectrum=False) if segs else None
    corners = list(sim.corners)
    nc = len(corners)
    k_in = int(round(run_in * fs))
    acc = {"n": 0, "f1": np.zeros(nc), "f2": np.zeros(nc), "lift": np.zeros(nc), "travel": np.zeros(nc),
           "bump": np.zeros(nc), "reb": np.zeros(nc), "comp": np.full(nc, -np.inf), "ext": np.full(nc, -np.inf)}
    axle_of = {a.name: a for a in sim.params.axles}
    bump = np.array([axle_of[c.rsplit("_", 1)[0]].suspension.bump_clearance for c in corners])
    reb = np.array([axle_of[c.rsplit("_", 1)[0]].suspension.rebound_clearance for c in corners])
    seat_clr = sim.params.seat.clearance
    acc.update(seat_bot=0, seat_top=0, seat_down=-np.inf, seat_up=-np.inf)
    names = channel_names(sim)
    from truckride.comfort.stationarity import WINDOW_S, WindowStats
    from truckride.range_checks import _ACC, STATIONARITY_ALPHA, STATIONARITY_MIN_WINDOWS

    acc_names = [c for c in names if _ACC.search(c)]
    windows = WindowStats(fs, len(acc_names), WINDOW_S)  # fed after the run-in, as the sums below
    writer = _Writer(record, names, fs, record_rate, n + 1) if record is not None else None
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=round(sim.duration), unit="s sim", desc="drive", leave=False)
    state = {"engine": None, "pending": None}  # the engine that ran; a lone row waiting for the next chunk
    from truckride.truck.energy import EnergyAudit

    audit = EnergyAudit(sim)  # the run's energy balance, chunk by chunk

    def on_chunk(k0, rec):
        if state["pending"] is not None:  # the equilibrium row arrives alone: judge it with the next chunk
            k0, rec = k0 - state["pending"].sensordata.shape[0], concat_records(state["pending"], rec)
            state["pending"] = None
        if rec.sensordata.shape[0] < 2:
            state["pending"] = rec
            return
        sig = to_signals(sim, rec, energy=False)
        audit.add(k0, rec)
        state["engine"] = rec.engine
        seat.update(np.column_stack([sig["seat_acc_x"], sig["seat_acc_y"], sig["seat_acc_z"]]))
        if seg_sc is not None:
            seg_sc.update(np.column_stack([sig[c] for c in segs]))
        lo = max(0, k_in - k0)
        if lo < len(sig.t):
            F = np.column_stack([sig[f"tire_{c}_force"][lo:] for c in corners])
            D = np.column_stack([sig[f"susp_{c}_defl"][lo:] for c in corners])
            acc["n"] += F.shape[0]
            acc["f1"] += F.sum(axis=0)
            acc["f2"] += (F * F).sum(axis=0)
            acc["lift"] += (F <= 0).sum(axis=0)
            acc["travel"] = np.maximum(acc["travel"], np.abs(D).max(axis=0))
            acc["bump"] += (D > bump).sum(axis=0)
            acc["reb"] += (D < -reb).sum(axis=0)
            acc["comp"] = np.maximum(acc["comp"], D.max(axis=0))
            acc["ext"] = np.maximum(acc["ext"], (-D).max(axis=0))
            st = sig["seat_travel"][lo:]
            acc["seat_bot"] += int((st < -seat_clr).sum())
            acc["seat_top"] += int((st > seat_clr).sum())
            acc["seat_down"] = max(acc["seat_down"], float(-st.min()))
            acc["seat_up"] = max(acc["seat_up"], float(st.max()))
            windows.update(np.column_stack([sig[c][lo:] for c in acc_names]))
        if writer is not None:
            writer.add(np.column_stack([sig[c] for c in names if c in sig.channels]))
        if bar is not None:
            bar.update(round((k0 + len(sig.t)) * sim.control_period) - bar.n)

    try:
        if plugin is not None:
            from truckride.truck.engines.compiled import run_compiled
            from truckride.truck.simulate import pick_engine

            run = run_compiled if pick_engine(sim, plugin) == "compiled" else run_loop
            run(sim, None, plugin, keep=False, chunk_periods=CHUNK_PERIODS, on_chunk=on_chunk)
        elif sim.stepped is not None:  # Fancher leaves, lateral tires: the compiled loop
            from truckride.truck.engines.compiled import run_compiled

            run_compiled(sim, None, keep=False, chunk_periods=CHUNK_PERIODS, on_chunk=on_chunk)
        else:
            run_rollout(sim, None, keep=False, on_chunk=on_chunk)
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    finally:
        if bar is not None:
            bar.close()
    files = []
    if writer is not None:
        writer.close()
        files.append(str(record))
    mean = acc["f1"] / acc["n"]
    std = np.sqrt(np.maximum(acc["f2"] / acc["n"] - mean * mean, 0.0))
    seg_res = tuple(seg_sc.result()) if seg_sc is not None else ()  # a tuple: one report per column
    from truckride.range_checks import truck_warnings_from_stats

    lift = {c: float(v / acc["n"]) for c, v in zip(corners, acc["lift"], strict=True)}
    travel = {c: (float(acc["bump"][i] / acc["n"]), float(acc["reb"][i] / acc["n"]), float(acc["comp"][i]),
                  float(acc["ext"][i])) for i, c in enumerate(corners)}
    stat = {}
    if windows.n_windows >= STATIONARITY_MIN_WINDOWS:
        stat = dict(zip(acc_names, windows.result(alpha=STATIONARITY_ALPHA / len(acc_names)), strict=True))
    return StreamedDrive(
        seat=seat.result(), segments=dict(zip(segs, seg_res, strict=True)),
        tire_dlc={c: float(s / m) for c, s, m in zip(corners, std, mean, strict=True)},
        tire_liftoff=lift, travel_peak={c: float(v) for c, v in zip(corners, acc["travel"], strict=True)},
        periods=n, engine=state["engine"], files=files, stationarity=stat, energy=audit.result(),
        warnings=truck_warnings_from_stats(
            lift, travel, sim.params,
            seat=(acc["seat_bot"] / acc["n"], acc["seat_top"] / acc["n"], acc["seat_down"], acc["seat_up"]),
            stationarity=stat))
