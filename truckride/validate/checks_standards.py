"""Group ``standards``: ISO 2631-1 weightings, ISO 8041-1 test signals, ISO 8608 roads.

References (files in ``truckride/data`` name their sources in their headers):

* ISO 8041-1:2017 Annex B — weighting factors at the exact band centres, 4 significant figures
  (``iso8041_annexB.csv``): the analogue definitions (ISO 2631-1 Annex A) must reproduce every
  cell to rounding.
* ISO 2631-1:1997 Table 3 (``iso2631_table.csv``, thesis Table 3.1 with its misprints corrected):
  factors ×1000 to 3 significant figures at the nominal frequencies.
* ISO 8041-1:2017 Table 8 — meter indications for the saw-tooth bursts (``iso8041_sawtooth_burst.csv``),
  with the standard's own tolerances (10 % r.m.s./MTVV, 12 % VDV); Tables 10/11 — running r.m.s.
  decay times 0.99 ± 0.05 s (linear) and 4.61 ± 0.25 s (exponential).
* ISO 8608:2016 — Gd(n) = Gd(n0)(n/n0)^−2 of the class; left/right coherence of the isotropic
  road model (Dodds & Robson 1973) and Ammon (1992), realised by :func:`truckride.terrain.generate_road`.
"""

from __future__ import annotations

import math

import numpy as np

from truckride.validate._util import data_rows, plt, sine_amplitude
from truckride.validate.core import check

__all__: list[str] = []


@check("standards", "ISO 2631-1 / ISO 8041-1 weighting definitions vs tabulated factors", quick=True)
def weighting_tables(ctx):
    """Analogue weightings (Annex A) vs ISO 8041-1 Annex B and ISO 2631-1 Table 3."""
    from truckride.comfort import frequency_response

    out = []
    worst, n_cells, worst_at = 0.0, 0, None
    for r in data_rows("iso8041_annexB.csv"):
        f = 10 ** (int(r["n"]) / 10)
        for w in ("Wb", "Wc", "Wd", "We", "Wf", "Wj", "Wk"):
            if not r[w]:
                continue
            tab = float(r[w])
            got = abs(frequency_response(w, f))
            half_unit = 0.5 * 10 ** (math.floor(math.log10(tab)) - 3)
            e = abs(got - tab) / half_unit
            n_cells += 1
            if e > worst:
                worst, worst_at = e, f"{w} at {f:.4g} Hz ({got:.6g} vs {tab:g})"
    out.append(ctx.result(
        f"ISO 8041-1 Annex B, all 7 weightings ({n_cells} cells): worst |definition − table|",
        worst, "<= 1.0 half-unit of the 4th significant figure (pure rounding)",
        "ISO 8041-1:2017 Annex B Tables B.1–B.8", worst <= 1.0001, unit="half-units",
        details={"cells": n_cells, "worst_at": worst_at},
        notes="The table is the definition rounded to 4 significant figures, so the only admissible "
              "difference is rounding; measured in half-units of the last printed digit."))
    worst, n_cells, worst_at = 0.0, 0, None
    for r in data_rows("iso2631_table.csv"):
        f = float(r["f_nominal_hz"])
        for w in ("Wk", "Wd", "Wf"):
            if not r[f"{w}_x1000"]:
                continue
            tab = float(r[f"{w}_x1000"])
            got = abs(frequency_response(w, f)) * 1000
            unit = 10 ** (math.floor(math.log10(tab)) - 2)
            e = abs(got - tab) / unit
            n_cells += 1
            if e > worst:
                worst, worst_at = e, f"{w} at {f:g} Hz ({got:.4g} vs {tab:g})"
    out.append(ctx.result(
        f"ISO 2631-1 Table 3, Wk/Wd/Wf ({n_cells} cells): worst |definition − table|", worst,
        "<= 1 unit of the 3rd significant figure", "ISO 2631-1:1997 Table 3 (thesis Table 3.1, misprints corrected)",
        worst <= 1.0, unit="units", details={"cells": n_cells, "worst_at": worst_at},
        notes="Table 3 is printed at the nominal band frequencies with the standard's own intermediate rounding "
              "(two Wk cells, 1.25 and 16 Hz, sit 0.55–0.70 units off), hence one unit rather than half. The thesis "
              "misprints (Wd 0.8, 3.15, 8, 10, 20 Hz; '30.1 Hz') are corrected in the data file, see its header."))
    return out


@check("standards", "sampled weighting (fs = 1 kHz) vs analogue definition", quick=True)
def digital_weighting(ctx):
    """Steady sine gain of :func:`truckride.comfort.weight` at 1 kHz vs |W(f)|, 0.5–80 Hz."""
    from truckride.comfort import frequency_response, weight

    fs = 1000.0
    t = np.arange(int(20 * fs)) / fs
    freqs = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 31.5, 63.0, 80.0]
    out = []
    for w in ("Wk", "Wd"):
        errs = []
        for method in ("fft", "iir"):
            e = []
            for f in freqs:
                g = sine_amplitude(weight(np.sin(2 * np.pi * f * t), fs, w, method=method), t, f, t0=12.0)
                e.append(20 * np.log10(g / abs(frequency_response(w, f))))
            errs.append(max(abs(x) for x in e))
        out.append(ctx.result(f"{w}: sampled realisation at 1 kHz, worst gain error 0.5–80 Hz (fft / iir)",
                              max(errs[0], 0.0), "fft <= 0.1 dB; iir <= 0.13 dB",
                              f"analogue |{w}(f)| (ISO 2631-1 Annex A)", errs[0] <= 0.1 and errs[1] <= 0.13, unit="dB",
                              details={"fft_db": errs[0], "iir_db": errs[1], "frequencies_hz": freqs},
                              notes="0.1 dB is the accuracy the comfort issue requires of the default (FFT) path; "
                                    "the streaming bilinear IIR path documents 0.13 dB at 80 Hz from frequency "
                                    "warping of the 100 Hz low-pass at fs = 1 kHz."))
    return out


@check("standards", "ISO 8041-1 Table 8 saw-tooth bursts through the whole chain", quick=True)
def sawtooth_bursts(ctx):
    """r.m.s., VDV and MTVV (linear, exponential) of the Table 6 bursts vs Table 8."""
    from truckride.comfort import mtvv, rms, vdv, weight
    from truckride.comfort.iso8041 import sawtooth_burst

    fs = 1000.0
    tol = {"rms": 0.10, "vdv": 0.12, "mtvv_linear": 0.10, "mtvv_exponential": 0.10}
    wanted = ("Wk", "Wd") if ctx.quick else ("Wb", "Wc", "Wd", "We", "Wj", "Wk")
    worst, worst_at, n = 0.0, None, 0
    signals = {}
    for r in data_rows("iso8041_sawtooth_burst.csv"):
        if r["weighting"] not in wanted:
            continue
        cyc = int(r["cycles"]) or None
        if cyc not in signals:
            signals[cyc] = sawtooth_burst(fs, cyc)[1]
        aw = weight(signals[cyc], fs, r["weighting"])
        got = {"rms": rms(aw), "vdv": vdv(aw, fs), "mtvv_linear": mtvv(aw, fs, 1.0, method="linear"),
               "mtvv_exponential": mtvv(aw, fs, 1.0)}
        for q, tq in tol.items():
            e = abs(got[q] / float(r[q]) - 1) / tq  # fraction of the standard's tolerance used
            n += 1
            if e > worst:
                worst, worst_at = e, f"{r['weighting']} {cyc or 'continuous'} cycles {q}: {got[q]:.4g} vs {r[q]}"
    return ctx.result(f"Table 8, {'/'.join(wanted)} × 6 signals × 4 indications ({n} cells): worst deviation",
                      100 * worst, "<= 100 % of the standard's tolerance (10 % r.m.s./MTVV, 12 % VDV)",
                      "ISO 8041-1:2017 Table 8", worst <= 1.0, unit="% of tol.",
                      details={"worst_at": worst_at, "cells": n, "weightings": list(wanted)},
                      notes="The standard's own acceptance limits for a class-1 meter; measured at fs = 1 kHz, the "
                            "rate of every truckride simulation. Quick run: Wk and Wd only; full run: all six.")


@check("standards", "ISO 8041-1 Tables 10/11 running r.m.s. decay time", quick=True)
def running_rms_decay(ctx):
    """Decay of the 1 s running r.m.s. to 10 % after the reference sine is switched off."""
    from truckride.comfort import running_rms, weight
    from truckride.comfort.iso8041 import switched_sine

    fs = 1000.0
    f = 100 / (2 * math.pi)
    t, a = switched_sine(fs, f, 0.0, 20.0, 30.0)
    aw = weight(a, fs, "Wk")
    out = []
    for method, expect, tol in (("linear", 0.99, 0.05), ("exponential", 4.61, 0.25)):
        y = running_rms(aw, fs, 1.0, method=method)
        k_off = int(20.0 * fs)
        k10 = k_off + int(np.argmax(y[k_off:] <= 0.1 * y[k_off - 1]))
        decay = float(t[k10] - t[k_off])
        out.append(ctx.result(f"1 s {method} running r.m.s.: decay to 10 % (Wk chain)", decay,
                              f"{expect} ± {tol} s", f"ISO 8041-1:2017 Table {10 if method == 'linear' else 11}",
                              abs(decay - expect) <= tol, unit="s"))
    return out


def _octave_psd_check(ctx, profile, label):
    """Welch PSD of a generated road in octave bands vs Gd(n) of its class, statistical tolerance."""
    from scipy import signal

    from truckride.terrain import displacement_psd

    dx = float(profile.x[1] - profile.x[0])
    nper = int(round(200.0 / dx))
    zs = (profile.z_left, profile.z_right)
    psd = [signal.welch(z, fs=1 / dx, window="hann", nperseg=nper, noverlap=nper // 2)[1] for z in zs]
    n = signal.welch(zs[0], fs=1 / dx, window="hann", nperseg=nper, noverlap=nper // 2)[0]
    g = np.mean(psd, axis=0)
    gd = profile.meta["gd_n0"]
    k_seg = (zs[0].size - nper) // (nper // 2) + 1
    edges = 0.022 * 2.0 ** np.arange(7)  # whole octaves inside the ISO band 0.011–2.83 cycle/m
    worst, rows = 0.0, []
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        k = (n >= lo) & (n < hi)
        ratio = float(np.mean(g[k] / displacement_psd(n[k], gd)))
        # Welch ordinates: chi²(2K_eff)/(2K_eff), K_eff = K/(1 + 2·(1/36)) for 50 % Hann overlap;
        # band average of m bins (neighbours correlated: m/2 independent) and 2 tracks (independent
        # enough at these n for a conservative bound, coherence < 0.5 above 0.05 cycle/m → use 1 track).
        sigma = 1.0 / math.sqrt(k_seg / (1 + 2 / 36) * max(k.sum() / 2, 1))
        tol = 4 * sigma + 0.03
        rows.append({"band": [float(lo), float(hi)], "ratio": ratio, "tol": tol})
        worst = max(worst, abs(ratio - 1) / tol)
    fig, ax = plt().subplots(figsize=(6, 4))
    ax.loglog(n[1:], g[1:], lw=0.7, label=f"realised ({label})")
    ax.loglog(n[1:], displacement_psd(n[1:], gd), "k--", label=f"ISO 8608 class {profile.meta.get('road_class')}")
    ax.set_xlabel("spatial frequency n [cycle/m]")
    ax.set_ylabel("Gd(n) [m³]")
    ax.set_xlim(0.01, 3)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Road PSD, {label}, {profile.x[-1]:.0f} m, seed {profile.meta.get('seed')}", fontsize=9)
    figs = ctx.figure(fig, f"standards_road_psd_{label}")
    return worst, rows, figs


@check("standards", "ISO 8608 road PSD and class of generated roads", quick=True)
def road_psd(ctx):
    """Generated class-C roads (harmonic and inverse FFT): octave-band PSD vs Gd(n); class round trip."""
    from truckride.terrain import classify, gd_n0, generate_road

    length = 1000.0 if ctx.quick else 4000.0
    out = []
    for method in ("harmonic", "ifft"):
        r = generate_road("C", length=length, dx=0.05, seed=11, method=method)
        worst, rows, figs = _octave_psd_check(ctx, r, method)
        out.append(ctx.result(f"class C, {method}, {length:.0f} m: octave-band PSD / Gd(n), worst |ratio − 1|",
                              100 * worst, "<= 100 % of (4σ Welch scatter + 3 % leakage)",
                              "ISO 8608:2016 Gd(n) = 256e-6 (n/0.1)^-2 m³", worst <= 1.0, unit="% of tol.",
                              details={"bands": rows}, figures=figs,
                              notes="σ: relative scatter of a band-averaged Welch estimate (χ² with 2K_eff dof per "
                                    "ordinate, K_eff = K/(1 + 2/36) for 50 % Hann overlap); 3 % allows the Hann "
                                    "window's leakage across the octave edges of a −2 slope."))
        res = classify(r)
        out.append(ctx.result(f"class C, {method}: ISO class recovered from the profile", res.road_class, "exactly C",
                              "ISO 8608:2016 class limits (C: 128–512e-6 m³)", res.road_class == "C",
                              details={"gd_n0_fit": res.gd_n0, "gd_n0_target": gd_n0("C"), "w_fit": res.w}))
    return out


@check("standards", "left/right track coherence realised vs model", quick=True)
def track_coherence(ctx):
    """scipy.signal.coherence of generated tracks vs ρ(n)² (isotropic and Ammon models)."""
    from scipy import signal

    from truckride.terrain import generate_road, track_coherency

    length, dx, nper = (1000.0, 0.1, 1000) if ctx.quick else (4000.0, 0.1, 1000)
    seeds = 2 if ctx.quick else 4
    out = []
    fig, ax = plt().subplots(figsize=(6, 4))
    for model in ("isotropic", "ammon"):
        acc = []
        for s in range(seeds):
            r = generate_road("C", length=length, dx=dx, seed=100 + s, coherence=model, track_width=2.0)
            f, c = signal.coherence(r.z_left, r.z_right, fs=1 / dx, window="hann", nperseg=nper, noverlap=nper // 2)
            acc.append(c)
        c = np.mean(acc, axis=0)
        k_eff = ((r.n - nper) // (nper // 2) + 1) / (1 + 2 / 36)
        edges = 0.02 * 2.0 ** np.arange(8)
        worst, rows = 0.0, []
        for lo, hi in zip(edges[:-1], edges[1:], strict=True):
            k = (f >= lo) & (f < hi)
            g2 = track_coherency(model, f[k], 2.0) ** 2
            expect = float(np.mean(g2 + (1 - g2) ** 2 / k_eff))  # estimator bias (Carter et al. 1973)
            sigma = math.sqrt(np.mean(2 * g2 * (1 - g2) ** 2 / k_eff + 1e-12) * 2 / (k.sum() * seeds))
            tol = 4 * sigma + 0.01
            got = float(np.mean(c[k]))
            rows.append({"band": [float(lo), float(hi)], "realised": got, "model": expect, "tol": tol})
            worst = max(worst, abs(got - expect) / tol)
        ax.semilogx(f[1:], c[1:], lw=0.6, label=f"realised, {model}")
        ax.semilogx(f[1:], track_coherency(model, f[1:], 2.0) ** 2, "--", label=f"model ρ², {model}")
        out.append(ctx.result(f"{model} coherence, 2 m track, {seeds} × {length:.0f} m: worst octave-band deviation",
                              100 * worst, "<= 100 % of (4σ estimator scatter + 0.01)",
                              f"{model} model ρ(n)² + estimator bias (1 − ρ²)²/K_eff", worst <= 1.0, unit="% of tol.",
                              details={"bands": rows},
                              notes="Magnitude-squared coherence from K_eff averaged segments: bias (1 − γ²)²/K_eff, "
                                    "variance 2γ²(1 − γ²)²/K_eff (Carter, Knapp & Nuttall 1973; Bendat & Piersol "
                                    "§9.2.3); neighbouring bins counted as correlated (factor 2)."))
    ax.set_xlabel("spatial frequency n [cycle/m]")
    ax.set_ylabel("coherence γ² [-]")
    ax.set_xlim(0.01, 3)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Left/right track coherence, class C, track width 2 m", fontsize=9)
    figs = ctx.figure(fig, "standards_track_coherence")
    for r in out:
        r.figures = figs
    return out
