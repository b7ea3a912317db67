"""Group ``thesis``: the thesis results this tool reproduces, side by side with ours.

Source: ``../shared/reference/thesis.txt`` (typos and garbled tables; where we read it a certain
way the row says so).  Each row states the thesis claim as an inequality or range and passes only
when our number satisfies it; where we disagree for a reason (its typos, its parameters, our
models) the notes explain the reason — the claim is not bent to fit.

* Chapter 2 (§2.4, Figs. 2.8–2.9, conclusion §2.6): structural damping lowers the chassis vertical
  acceleration amplitude on the sine input "from 0.8 to 0.7 m/s²" (12–15 %) and the pitch
  acceleration by 20 %.  Ours: :func:`truckride.modal.sine_study` with the thesis parameter set.
* Chapter 3 (§3.4.1, Figs. 3.32–3.36, thesis lines ~1439–1615): exposure times to the ISO 2631
  (1978/1985) reduced-comfort boundary per road class and speed.  Ours: the pitch-plane model with
  the thesis parameters, response PSDs straight from the ISO 8608 PSD
  (:func:`truckride.modal.response_psd`), one-third-octave band r.m.s. by integrating the PSD over
  each band, :func:`truckride.comfort.allowed_exposure_time` (unweighted bands against the
  boundary curves, which is what the 1978 boundaries mean; the thesis labels its spectra
  "RMS weighted").
* Chapter 4 (§4.7–4.8): the controller ranking on the bump input, from
  :func:`truckride.studies.quarter_car.study` when that module is present.

Row kinds (:data:`truckride.validate.core.KINDS`): a chapter-3 claim "at most h hours" met by an
allowed exposure of 0 h — the response is above the ISO table's 1 min level, the end of its scale —
is *not discriminating*: any truck at least that harsh meets it, so it says nothing about agreement
with the thesis (nor does an "at least h hours" met beyond the 24 h end, ``inf``).  The exposure
table row is a did-it-run row (not discriminating); it carries the table and its notes.
"""

from __future__ import annotations

import numpy as np

from truckride.validate._util import plt, require_module
from truckride.validate.core import check

__all__ = ["exposure_table"]


@check("thesis", "ch. 2: structural-damping reduction on the sine input (thesis 12–15 %, pitch 20 %)")
def ch2_sine_study(ctx):
    """Reduction of the steady amplitudes by structural damping, thesis parameters, ω = 50 rad/s."""
    from truckride.modal import sine_study

    r = sine_study("thesis", duration=20.0, fs=2000.0)
    red = r["reduction_percent"]
    amp = r["amplitude"]
    sweep = r["sweep"]
    f = sweep["f"]
    band = f[(sweep["reduction_percent"]["frame_cg_acc"] >= 12.0) & (sweep["reduction_percent"]["frame_cg_acc"] <= 15.0)]
    fig, ax = plt().subplots(figsize=(6, 4))
    for n, lab in (("frame_cg_acc", "frame CG vertical"), ("frame_pitch_acc", "frame pitch")):
        ax.semilogx(f, sweep["reduction_percent"][n], label=lab)
    ax.axhspan(12, 15, color="0.85", label="thesis 12–15 %")
    ax.axvline(r["inputs"]["frequency_hz"], color="k", lw=0.8, ls="--", label="ω = 50 rad/s (7.96 Hz)")
    ax.set_xlabel("sine excitation frequency [Hz]")
    ax.set_ylabel("amplitude reduction by structural damping [%]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Thesis ch. 2 sine study, thesis parameters, A = 1 cm, 60 km/h", fontsize=9)
    figs = ctx.figure(fig, "thesis_ch2_sine_reduction")
    lo_hi = f"{band.min():.1f}–{band.max():.1f} Hz" if band.size else "nowhere in 0.3–100 Hz"
    notes = ("Ours with the thesis parameters: frame CG amplitude "
             f"{amp['undamped']['frame_cg_acc']:.2f} → {amp['damped']['frame_cg_acc']:.2f} m/s² (thesis 0.8 → 0.7). "
             "At 7.96 Hz the excitation is far below the loaded frame's bending modes, where Kelvin–Voigt damping "
             "(ζ_n = τω_n/2, thesis μ_I = 0.1 read as ζ = 10 % on the bare first mode) has almost nothing to act on; "
             f"a 12–15 % reduction of the vertical amplitude occurs only for excitation at {lo_hi}, near the bending "
             f"resonances (largest {r['sweep_max_reduction']['frame_cg_acc']['percent']:.0f} % at "
             f"{r['sweep_max_reduction']['frame_cg_acc']['frequency_hz']:.1f} Hz). The thesis does not state the "
             "speed, and its '50 Hz' / ω notation is ambiguous (a 50 Hz, 1 cm sine would mean ~990 m/s² of road "
             "acceleration); with either reading its 12–15 % at its own amplitudes is not reproduced. Exact FRF "
             "steady state agrees with the time history (module truckride.modal.sine_study).")
    return [ctx.result("frame CG vertical acceleration: reduction by structural damping at ω = 50 rad/s",
                       red["frame_cg_acc"], "inside the thesis range 12–15 %", "thesis §2.4 / §2.6: 0.8 → 0.7 m/s², "
                       "12–15 %", 12.0 <= red["frame_cg_acc"] <= 15.0, unit="%", figures=figs,
                       details={"amplitude": amp, "frf_reduction_percent": r["frf_reduction_percent"],
                                "reduction_band_12_15_hz": [float(band.min()), float(band.max())] if band.size else None},
                       notes=notes),
            ctx.result("frame pitch acceleration: reduction by structural damping at ω = 50 rad/s",
                       red["frame_pitch_acc"], "20 ± 2.5 % (reading of the thesis figure)", "thesis §2.4.2: 20 %",
                       abs(red["frame_pitch_acc"] - 20.0) <= 2.5, unit="%", figures=figs,
                       details={"sweep_max_reduction": r["sweep_max_reduction"]},
                       notes="Same cause as the vertical row: the pitch response at this input is the rigid-body "
                             "pitch mode, which the frame's structural (Kelvin–Voigt) damping does not touch; a "
                             "reduction of this size appears only near the bending resonances (largest "
                             f"{r['sweep_max_reduction']['frame_pitch_acc']['percent']:.0f} % at "
                             f"{r['sweep_max_reduction']['frame_pitch_acc']['frequency_hz']:.1f} Hz in the sweep).")]


#: Thesis §3.4.1 statements, read as (road class, speed km/h, which responses, relation, hours).
#: "all body parts below the 4 h curve" = every segment's allowed exposure >= 4 h, etc.
CH3_CLAIMS = (
    ("B", 100, "segments", ">=", 4.0, "Fig. 3.32 (H2, 100 km/h): all body parts below the 4 h curve"),
    ("B", 100, "seat", ">=", 8.0, "Fig. 3.32 (H2, 100 km/h): seat vibration allowed up to 8 h"),
    ("C", 100, "all", "<=", 4.0, "§3.4.1: discomfort beyond 4 h at 100 km/h in H3"),
    ("C", 40, "all", ">=", 1.5, "Figs. 3.33–3.34: below 90 km/h in H3 a comfortable ride of at least 1.5 h"),
    ("D", 40, "all", "<=", 1.5, "Fig. 3.35 (H4, 40 km/h): harmful beyond 1.5 h"),
    ("D", 80, "all", "<=", 1.5, "Fig. 3.36 (H4, 80 km/h): harmful beyond 1.5 h"),
    ("A", 80, "all", ">=", 8.0, "§3.4 conclusion: comfortable below 80 km/h in H1 (read: >= 8 h)"),
)


def exposure_table(params="thesis", classes=("A", "B", "C", "D"), speeds_kmh=(40, 60, 80, 100)) -> dict:
    """Allowed exposure [h] (ISO 2631:1978 reduced comfort) of seat and driver segments, spectral path.

    Returns ``{(class, speed_kmh): {output: hours}}`` and the band spectra used.
    """
    from truckride.comfort import allowed_exposure_time
    from truckride.comfort.octave import band_edges, band_numbers
    from truckride.modal import build_pitch_plane, frequency_grid, response_psd
    from truckride.terrain import gd_n0

    model = build_pitch_plane(params, n_modes=3)
    outs = ["seat_acc"] + [o for o in model.outputs if o.startswith("driver_") and o.endswith("_acc")]
    f = frequency_grid(0.2, 100.0, 6000)
    fm, lo, hi = band_edges(band_numbers(1.0, 80.0))
    table, spectra = {}, {}
    for cls in classes:
        for v in speeds_kmh:
            S, names = response_psd(model, f, v / 3.6, gd_n0(cls), outputs=outs)
            cum = np.concatenate([np.zeros((1, S.shape[1])),
                                  np.cumsum(0.5 * (S[1:] + S[:-1]) * np.diff(f)[:, None], axis=0)])
            row, sp = {}, {}
            for j, n in enumerate(names):
                ms = np.interp(hi, f, cum[:, j]) - np.interp(lo, f, cum[:, j])
                band_rms = np.sqrt(np.clip(ms, 0.0, None))
                row[n] = allowed_exposure_time(fm, band_rms, "z")["hours"]
                sp[n] = band_rms
            table[(cls, v)] = row
            spectra[(cls, v)] = sp
    return {"hours": table, "centres": fm, "spectra": spectra}


@check("thesis", "ch. 3: exposure time to the ISO 2631 reduced-comfort boundary per road class and speed")
def ch3_exposure(ctx):
    """Our allowed exposure times (thesis parameters, spectral path) against the thesis statements."""
    from truckride.comfort.octave import plot_third_octave

    ex = exposure_table("thesis")
    hours = ex["hours"]
    out = []
    for cls, v, which, rel, h, text in CH3_CLAIMS:
        row = hours[(cls, v)]
        keys = {"seat": ["seat_acc"], "segments": [k for k in row if k.startswith("driver_")], "all": list(row)}[which]
        # the governing (shortest) exposure among the responses the statement is about
        ours = min(row[k] for k in keys)
        ok = ours >= h if rel == ">=" else ours <= h
        # met only because ours is at the end of the ISO scale (0 h: above the 1 min level; inf: beyond 24 h)
        saturated = ok and (ours == 0.0 if rel == "<=" else not np.isfinite(ours))
        governing = min(keys, key=lambda k: row[k])
        out.append(ctx.result(f"H{'ABCD'.index(cls) + 1} ({cls}) at {v} km/h, {which}: shortest allowed exposure",
                              float(ours), f"{rel} {h:g} h (thesis statement)", f"thesis {text}", ok, unit="h",
                              details={k: row[k] for k in keys},
                              kind="not discriminating" if saturated else "validation",
                              notes=("Not discriminating: our allowed exposure is 0 h (the response is above the "
                                     "ISO table's 1 min level, the end of its scale), which meets 'at most "
                                     f"{h:g} h' for any truck at least this harsh; agreement with the thesis' "
                                     f"{h:g} h is not shown." if saturated and rel == "<=" else
                                     "Not discriminating: our allowed exposure is beyond the 24 h end of the ISO "
                                     "table." if saturated else "") if ok else
                              f"Governed by {governing} ({row[governing]:.3g} h). The thesis truck as printed "
                              "(50 kg stiffly sprung axles, its seat) rides harder than its statements imply, and "
                              "the thesis plots weighted band values against the unweighted 1978 curves; see the "
                              "exposure-table row of this check for the details and the realistic truck's times."))
    fig, axs = plt().subplots(1, 2, figsize=(11, 4))
    for ax, key in zip(axs, (("B", 100), ("D", 80)), strict=True):
        sp = ex["spectra"][key]
        for n in ("driver_pelvis_acc", "driver_head_acc"):
            ax.loglog(ex["centres"], sp[n], "o-", ms=3, lw=1, label=n)
        plot_third_octave(ax, ex["centres"], sp["seat_acc"], "z", label="seat_acc")
        ax.set_title(f"H{'ABCD'.index(key[0]) + 1} ({key[0]}), {key[1]} km/h, thesis truck (cf. Figs. 3.32, 3.36)",
                     fontsize=9)
    fig.tight_layout()
    figs = ctx.figure(fig, "thesis_ch3_third_octave")
    def _tab(h):
        return {f"{c}@{v}": {k: (None if not np.isfinite(x) else round(float(x), 3)) for k, x in r.items()}
                for (c, v), r in h.items()}

    tab = _tab(hours)
    real = exposure_table("realistic")["hours"]
    real_txt = ", ".join(f"H{'ABCD'.index(c) + 1} {min(real[(c, 80)].values()):.2g} h" for c in "ABCD")
    out.append(ctx.result("exposure table computed for H1–H4 × 40/60/80/100 km/h (seat and 7 segments)",
                          len(tab), "16 cases, every time finite or > 24 h", "—",
                          all(all(x >= 0 for x in r.values()) for r in hours.values()) and len(tab) == 16,
                          unit="cases", details={"hours": tab, "hours_realistic_truck": _tab(real)}, figures=figs,
                          kind="not discriminating",
                          notes="A did-it-run row (not discriminating): it carries the table, not a comparison. "
                                "Our truck is the thesis parameter set (thesis.toml, incl. its 50 kg unsprung masses). "
                                "Band r.m.s. are unweighted (the 1978 boundary curves carry the frequency dependence); "
                                "the thesis plots 'RMS weighted' values against the same curves, which would lengthen "
                                "its exposure times below 4 Hz and above 8 Hz. Its statements are partly "
                                "contradictory (seat 'up to 8 h' but 'seat r.m.s. the highest'); each is checked as "
                                "written, inf = beyond the 24 h end of the ISO table, 0 = above the 1 min level. "
                                "The thesis truck as printed (stiff 50 kg axles, its seat) rides much harder than its "
                                "statements imply: on H2 at 100 km/h its driver's head governs at 0.2 h. For scale, the "
                                f"realistic truck at 80 km/h (shortest over seat and segments): {real_txt}. The reduced-"
                                "comfort boundary is FDP/3.15, a strict curve: one resonant band governs."))
    return out


@check("thesis", "ch. 4: controller ranking on the bump input (thesis §4.8)")
def ch4_ranking(ctx):
    """The thesis' qualitative ranking of the semi-active laws, checked on our quarter-car study."""
    qs = require_module("truckride.studies.quarter_car", "the chapter-4 quarter-car study of the controllers")
    names = ["passive", "skyhook-onoff", "groundhook-onoff", "balance-onoff", "skyhook", "groundhook", "balance",
             "hy-sh-gh", "hy-sh-b", "hy-gh-b", "hy-sh-gh-b", "pid-hinf", "pid-double-hinf"]
    res = qs.study(names, input="bump", sweep=False)
    m = res["metrics"]

    def best(group, key):
        return min(group, key=lambda n: m[n][key])

    onoff = ["skyhook-onoff", "groundhook-onoff", "balance-onoff"]
    hyb = ["hy-sh-gh", "hy-sh-b", "hy-gh-b", "hy-sh-gh-b"]
    out = []
    b = best(onoff, "body_acc_rms")
    out.append(ctx.result("on-off laws: lowest body acceleration r.m.s.", b, "skyhook-onoff",
                          "thesis §4.8: on-off skyhook best for body acceleration (bump)", b == "skyhook-onoff",
                          details={n: m[n]["body_acc_rms"] for n in onoff}))
    b = best(onoff, "wheel_acc_rms")
    out.append(ctx.result("on-off laws: lowest wheel acceleration r.m.s.", b, "groundhook-onoff",
                          "thesis §4.8: on-off groundhook best for unsprung acceleration", b == "groundhook-onoff",
                          details={n: m[n]["wheel_acc_rms"] for n in onoff}))
    pairs = [("skyhook", "skyhook-onoff"), ("groundhook", "groundhook-onoff"), ("balance", "balance-onoff")]
    lower = sum(m[c]["body_acc_rms"] < m[o]["body_acc_rms"] for c, o in pairs)
    longer = sum((m[c]["settling_time"] or 0) > (m[o]["settling_time"] or 0) for c, o in pairs)
    out.append(ctx.result("continuous vs on-off laws: pairs with lower body acc. and longer settling", f"{lower}/3, {longer}/3",
                          "3/3 and 3/3", "thesis §4.8: continuous logics lower body acceleration, settle slower",
                          lower == 3 and longer == 3,
                          details={c: {"acc": m[c]["body_acc_rms"], "settle": m[c]["settling_time"],
                                       "acc_onoff": m[o]["body_acc_rms"], "settle_onoff": m[o]["settling_time"]}
                                   for c, o in pairs},
                          notes="Ours (body acc. r.m.s. / settling, continuous vs on-off): "
                                + "; ".join(f"{c} {m[c]['body_acc_rms']:.3g} / {m[c]['settling_time'] or 0:.3g} s vs "
                                            f"{m[o]['body_acc_rms']:.3g} / {m[o]['settling_time'] or 0:.3g} s"
                                            for c, o in pairs)
                                + ". The thesis gives neither its gains nor its settling criterion; with Table 4.2's "
                                  "single gain 1290 N s/m for every law the continuous laws do lower the body "
                                  "acceleration, but not every one settles slower than its on-off twin."))
    b = best(hyb, "body_acc_rms")
    out.append(ctx.result("hybrid laws: lowest body acceleration r.m.s.", b, "hy-sh-gh",
                          "thesis §4.8: HY-SH-GH best sprung-mass acceleration", b == "hy-sh-gh",
                          details={n: m[n]["body_acc_rms"] for n in hyb}))
    ratio = max((m[n]["settling_time"] or 0) / m["passive"]["settling_time"] for n in hyb)
    out.append(ctx.result("hybrid laws: worst settling time / passive", ratio, "<= 0.6",
                          "thesis §4.8: settling reduced almost by half for all hybrids", ratio <= 0.6,
                          details={n: m[n]["settling_time"] for n in hyb + ["passive"]},
                          notes="Settling time = last instant |ẍ1| exceeds 5 % of its peak; ours: "
                                + ", ".join(f"{n} {m[n]['settling_time']:.3f} s" for n in hyb + ["passive"])
                                + ". The thesis gives neither its gains (δ, μ, c_sky, c_gnd) nor its "
                                "settling criterion, so its 'almost half' cannot be matched by construction. The "
                                "gains are the controller owner's (truckride.control.registry)."))
    ok = [n for n in ("pid-hinf", "pid-double-hinf") if m[n]["body_acc_rms"] < m["passive"]["body_acc_rms"]
          and m[n]["tire_load_rms"] < m["passive"]["tire_load_rms"]]
    out.append(ctx.result("robust laws better than passive in body acc. and tire load r.m.s.", f"{len(ok)}/2", "2/2",
                          "thesis §4.8: robust strategies improve ride comfort and road holding", len(ok) == 2,
                          details={n: {"acc": m[n]["body_acc_rms"], "tire": m[n]["tire_load_rms"]}
                                   for n in ("passive", "pid-hinf", "pid-double-hinf")},
                          notes="Our quarter car is the thesis Table 4.2 (Blanchard 2003) plant with the ideal "
                                "semi-active damper; ranking by r.m.s. over the 4 s bump response at 60 km/h. Our "
                                "PID-H∞ designs (truckride.control.robust) are our own syntheses — the thesis prints no "
                                "weights or gains — and on the bump they trade comfort against tire load rather than "
                                "improving both; on the thesis' random road the study's own ranking may differ."))
    return out


@check("thesis", "ch. 5: quarter-car rig, sprung-mass PSD vs MR damper current (thesis §5.7, ch. 6)")
def ch5_rig_current_trend(ctx):
    """The thesis' rig trend — the sprung-mass PSD is largest at the highest current — on our rig model."""
    st = require_module("truckride.rig.study", "the chapter-5 rig model and its test matrix")
    study = st.rig_study("thesis")
    trend = st.current_trend(study)
    top = [r["current_of_largest_peak_a"] == r["current_high_a"] for r in trend]
    up = [r["peak_psd_change_pct"] for r in trend]
    return [ctx.result("conditions (5, 5.85, 6.68 Hz cam) whose largest PSD peak is at the highest current",
                       f"{sum(top)}/{len(top)}", f"{len(top)}/{len(top)}",
                       "thesis §5.7: 'the PSD value is maximum at higher value of electric current'",
                       all(top), details={"trend": trend},
                       notes="Our rig: thesis Tables 5.1/5.2 and the Bouc–Wen MR damper of Table 5.7 (truckride.rig, "
                             "owner: rig engineer), 12 s per run at 5 kHz, PSD of the last 4 s after 2 s run-in; the "
                             "thesis' experimental PSDs (Figs. 5.20–5.22) are not tabulated, so only the trend is "
                             "compared."),
            ctx.result("PSD peak change from the lowest (0.025 A) to the highest (0.38 A) current, smallest over the "
                       "conditions", float(min(up)), "> 0 % (thesis ch. 6: 'up to 70 %')",
                       "thesis ch. 6 summary of §5.7: PSD of sprung mass rises with current", min(up) > 0, unit="%",
                       details={"peak_psd_change_pct": up},
                       notes="Ours: " + ", ".join(f"{r['frequency_hz']:g} Hz {r['peak_psd_change_pct']:+.0f} %"
                                                  for r in trend)
                             + ". For a base-excited isolator more damping lowers the transmitted motion only below "
                               "√2 × its natural frequency and raises it above; the thesis trend therefore says its "
                               "cam frequencies lie above √2·f_n of its rig, ours says the opposite for the rig as "
                               "parameterised from Tables 5.1/5.2 (leaf rate, dead weight) — a parameter question for "
                               "the rig owner, not loosened here.")]
