"""Group ``frame_modes``: the segmented MuJoCo frame against the beam it stands for.

The MuJoCo frame (:mod:`truckride.flex_chassis.mjcf_frame`, a Hencky bar-chain of rigid segments
on bend/twist hinges) is linearised about its rest state (:mod:`truckride.truck.linearize`) and
compared with

* the free-free Euler–Bernoulli beam (closed form, :func:`truckride.flex_chassis.euler_bernoulli_modes`),
* the exact free-free Rayleigh beam when the segments carry the rails' rotary inertia
  (:func:`truckride.flex_chassis.rayleigh_frequencies`),
* the free-free St-Venant shaft for torsion, and the *exact* eigenvalues of the discrete torsion
  chain (N equal inertias on N − 1 equal springs): ``ω_k = 2 sqrt(k_t/J) sin(kπ/2N)``, so
  ``f_chain/f_shaft = sin(kπ/2N)/(kπ/2N)`` — a closed form for the MuJoCo chain itself,
* an independent finite-element model: the Hermite cubic beam of
  :mod:`truckride.flex_chassis.fe_beam` (200 elements, converged to ~1e-9) and, when the optional
  ``openseespy`` package imports, OpenSees (``elasticBeamColumn`` elements, consistent mass).

Tolerances: the requirement is the first three bending modes and the first torsion mode within
2 % of the analytic beam at the default segment count with MAC ≥ 0.99; the convergence study
must show the error falling at least as N⁻² (the Hencky chain is the central-difference
discretisation of the beam equation, second order; Wang et al. 2015).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from truckride.validate._util import plt
from truckride.validate.core import NotAvailable, check

__all__: list[str] = []

TOL_FREQ = 0.02  #: the requirement: 3 bending + 1 torsion mode within 2 % at the default N
TOL_MAC = 0.99  #: the requirement: MAC >= 0.99
N_STATIONS = 41


def _frame(name):
    from truckride.params import load_params

    return load_params(name).frame


def _beam(frame, rotary=False):
    from truckride.flex_chassis import BeamProperties

    ri = frame.mass_per_length * frame.radius_of_gyration**2 if rotary else 0.0
    return BeamProperties(length=frame.length, EI=frame.EI, mass_per_length=frame.mass_per_length,
                          rotary_inertia_per_length=ri)


@check("frame_modes", "bare frame at the default N vs Euler–Bernoulli beam and St-Venant shaft", quick=True)
def bare_frame_default(ctx):
    """First three bending and the first torsion frequency and MAC of the bare MuJoCo frame."""
    from truckride.truck.frame_modes import compare_frame_modes
    from truckride.truck.options import DEFAULT_SCHEME, DEFAULT_SEGMENTS

    out = []
    for pname in ("realistic", "thesis"):
        fr = _frame(pname)
        c = compare_frame_modes(fr, DEFAULT_SEGMENTS, DEFAULT_SCHEME, n_bend=3, n_twist=1, n_stations=N_STATIONS)
        for k in range(3):
            e = float(c.bend_error[k])
            out.append(ctx.result(
                f"{pname} frame, N={DEFAULT_SEGMENTS}: bending f{k + 1} = {c.bend_hz[k]:.3f} Hz", 100 * e,
                f"|error| <= {100 * TOL_FREQ:g} %", f"Euler–Bernoulli free-free {c.bend_ref_hz[k]:.3f} Hz",
                abs(e) <= TOL_FREQ, unit="%", details={"mujoco_hz": c.bend_hz[k], "reference_hz": c.bend_ref_hz[k]}))
        e = float(c.twist_error[0])
        out.append(ctx.result(
            f"{pname} frame, N={DEFAULT_SEGMENTS}: torsion f1 = {c.twist_hz[0]:.3f} Hz", 100 * e,
            f"|error| <= {100 * TOL_FREQ:g} %", f"St-Venant free-free shaft {c.twist_ref_hz[0]:.3f} Hz",
            abs(e) <= TOL_FREQ, unit="%", details={"mujoco_hz": c.twist_hz[0], "reference_hz": c.twist_ref_hz[0]}))
        macs = np.concatenate([c.bend_mac, c.twist_mac])
        out.append(ctx.result(
            f"{pname} frame, N={DEFAULT_SEGMENTS}: lowest MAC of bending 1–3 and torsion 1", float(macs.min()),
            f">= {TOL_MAC}", f"analytic shapes at {N_STATIONS} stations (torsion: segment centres)",
            macs.min() >= TOL_MAC, details={"bend_mac": c.bend_mac, "twist_mac": c.twist_mac},
            notes="The frame requirement (2 %, MAC ≥ 0.99). The bending MAC compares the rigid segments' piecewise-linear "
                  "deflection with the smooth beam shape, so it stays below 1 even for exact frequencies."))
    return out


@check("frame_modes", "torsion chain vs its exact discrete eigenvalues", quick=True, kind="consistency")
def torsion_chain_exact(ctx):
    """The MuJoCo twist hinges and segment roll inertias reproduce the discrete chain exactly."""
    from truckride.truck.frame_modes import compare_frame_modes

    fr = _frame("realistic")
    out = []
    for n in (6, 10):
        c = compare_frame_modes(fr, n, "equal", n_bend=1, n_twist=3)
        k = np.arange(1, 4)
        x = k * math.pi / (2 * n)
        expect = np.asarray(c.twist_ref_hz) * np.sin(x) / x
        err = float(np.max(np.abs(c.twist_hz / expect - 1)))
        out.append(ctx.result(f"N={n}: torsion f1–f3 vs 2·sqrt(k_t/J)·sin(kπ/2N)", err, "<= 1e-6",
                              "exact eigenvalues of N equal roll inertias on N − 1 equal twist springs", err <= 1e-6,
                              details={"mujoco_hz": c.twist_hz, "discrete_exact_hz": expect},
                              notes="Any error beyond the finite-difference linearisation (~1e-8) would be a wrong "
                                    "hinge rate or segment roll inertia in the builder, not discretisation."))
    return out


@check("frame_modes", "bare frame vs finite-element beam (Hermite FE; OpenSees when installed)", quick=True)
def bare_frame_vs_fe(ctx):
    """FE beam vs the closed form (verifies the FE), then the MuJoCo frame vs the FE beam."""
    from truckride.flex_chassis import euler_bernoulli_modes, fe_beam_frequencies
    from truckride.truck.frame_modes import compare_frame_modes
    from truckride.truck.options import DEFAULT_SEGMENTS

    fr = _frame("realistic")
    beam = _beam(fr)
    fe = fe_beam_frequencies(beam, n_modes=3, n_elements=200)
    eb = euler_bernoulli_modes(beam, 3).frequencies[2:]
    e_fe = float(np.max(np.abs(fe / eb - 1)))
    out = [ctx.result("Hermite FE beam (200 elements) vs Euler–Bernoulli closed form, bending 1–3", e_fe, "<= 1e-6",
                      "free-free Euler–Bernoulli roots of cos βL cosh βL = 1", e_fe <= 1e-6,
                      details={"fe_hz": fe, "eb_hz": eb},
                      notes="Cubic Hermite elements converge as h⁴ in frequency: 200 elements leave ~1e-9.")]
    c = compare_frame_modes(fr, DEFAULT_SEGMENTS, "equal", n_bend=3, n_twist=1)
    e = float(np.max(np.abs(c.bend_hz / fe - 1)))
    out.append(ctx.result(f"MuJoCo N={DEFAULT_SEGMENTS} vs Hermite FE beam, bending 1–3: worst |error|", 100 * e,
                          f"<= {100 * TOL_FREQ:g} %", "Hermite FE beam, 200 elements", e <= TOL_FREQ, unit="%",
                          details={"mujoco_hz": c.bend_hz, "fe_hz": fe}))
    try:
        ops_hz = _opensees_frequencies(beam, 3)
    except NotAvailable as exc:
        out.append(ctx.result("MuJoCo vs OpenSees beam (optional extra openseespy)", None, "", "", None,
                              skip_reason=str(exc)))
    else:
        e = float(np.max(np.abs(c.bend_hz / ops_hz - 1)))
        e_ops = float(np.max(np.abs(ops_hz / eb - 1)))
        out.append(ctx.result("OpenSees beam (100 elasticBeamColumn, consistent mass) vs Euler–Bernoulli", 100 * e_ops,
                              "<= 0.1 %", "free-free Euler–Bernoulli closed form", e_ops <= 1e-3, unit="%",
                              details={"opensees_hz": ops_hz, "eb_hz": eb}))
        out.append(ctx.result(f"MuJoCo N={DEFAULT_SEGMENTS} vs OpenSees beam, bending 1–3: worst |error|", 100 * e,
                              f"<= {100 * TOL_FREQ:g} %", "OpenSees (a real FE program)", e <= TOL_FREQ, unit="%",
                              details={"mujoco_hz": c.bend_hz, "opensees_hz": ops_hz}))
    return out


def _opensees_frequencies(beam, n_modes: int, n_el: int = 100) -> np.ndarray:
    """Free-free bending frequencies [Hz] from OpenSees (2-D ``elasticBeamColumn``, consistent mass).

    Free-free: the two rigid modes make K singular; two soft vertical springs (``zeroLength``,
    k = 1e-9 of the beam's 1st-mode modal stiffness) hold the ends and move the rigid modes to
    ~1e-4 Hz, far below the flexible ones (their effect on bending frequencies is < 1e-8).
    """
    try:
        import openseespy.opensees as ops
    except ModuleNotFoundError:
        raise NotAvailable("optional extra 'openseespy' is not installed (pip install openseespy)") from None
    except (ImportError, RuntimeError) as exc:
        cause = exc.__cause__ or exc.__context__ or exc
        raise NotAvailable(f"openseespy is installed but does not import here: {str(cause).splitlines()[0]}") from None
    L, n = beam.length, n_el
    A, E = 1.0, 1.0e11
    Iz = beam.EI / E
    ops.wipe()
    ops.model("basic", "-ndm", 2, "-ndf", 3)
    for i in range(n + 1):
        ops.node(i + 1, L * i / n, 0.0)
    ops.geomTransf("Linear", 1)
    for i in range(n):
        ops.element("elasticBeamColumn", i + 1, i + 1, i + 2, A, E, Iz, 1, "-mass", beam.mass_per_length, "-cMass")
    # axial dof: fixed (bending only); soft vertical springs at both ends against grounded nodes
    k_soft = 1e-9 * beam.EI / L**3
    ops.uniaxialMaterial("Elastic", 1, k_soft)
    for j, i in enumerate((1, n + 1)):
        gid = n + 10 + j
        ops.node(gid, L * (i - 1) / n, 0.0)
        ops.fix(gid, 1, 1, 1)
        ops.element("zeroLength", n + 10 + j, gid, i, "-mat", 1, "-dir", 2)
    for i in range(n + 1):
        ops.fix(i + 1, 1, 0, 0)
    lam = np.array(ops.eigen(n_modes + 2))
    ops.wipe()
    f = np.sqrt(np.clip(lam, 0.0, None)) / (2 * math.pi)
    return np.sort(f)[2:2 + n_modes]


@check("frame_modes", "Rayleigh frame (segments with rail rotary inertia) vs exact Rayleigh beam", quick=True)
def rayleigh_frame(ctx):
    """MuJoCo frame with rotary_inertia=True vs the exact free-free Rayleigh beam."""
    from truckride.flex_chassis import rayleigh_frequencies
    from truckride.truck.frame_modes import build_bare_frame
    from truckride.truck.linearize import normal_modes
    from truckride.truck.options import DEFAULT_SEGMENTS

    out = []
    for pname in ("realistic", "thesis"):
        fr = _frame(pname)
        bf = build_bare_frame(fr, DEFAULT_SEGMENTS, "equal", rotary_inertia=True)
        f_mj = normal_modes(bf.model, bf.data, bf.bend_dofs).frequency[2:5]
        ref = rayleigh_frequencies(_beam(fr, rotary=True), 3, exact=True)
        eb = rayleigh_frequencies(_beam(fr), 3, exact=True)
        e = float(np.max(np.abs(f_mj / ref - 1)))
        out.append(ctx.result(f"{pname} frame, N={DEFAULT_SEGMENTS}, rotary inertia on: bending 1–3 worst |error|",
                              100 * e, f"<= {100 * TOL_FREQ:g} %",
                              f"exact Rayleigh beam (r = {fr.radius_of_gyration * 1000:.0f} mm): "
                              + ", ".join(f"{x:.2f}" for x in ref) + " Hz", e <= TOL_FREQ, unit="%",
                              details={"mujoco_hz": f_mj, "rayleigh_hz": ref, "euler_bernoulli_hz": eb,
                                       "rotary_inertia_effect": ref / eb - 1},
                              notes="The rails' rotary inertia lowers f3 by only "
                                    f"{100 * (1 - ref[2] / eb[2]):.2f} % for this section, which is why the default "
                                    "frame leaves it out (BuildOptions.rotary_inertia)."))
    return out


@check("frame_modes", "convergence with the segment count N", quick=True)
def convergence(ctx):
    """Frequency error vs N (bending 1–3, torsion 1), its observed order, and a plot."""
    from truckride.truck.studies import segment_convergence

    fr = _frame("realistic")
    counts = (4, 6, 8, 10, 12, 16, 20)
    rows = segment_convergence(fr, counts)
    N = np.array(counts, float)
    err = {f"bend{k + 1}": np.array([abs(r["bend_error"][k]) for r in rows]) for k in range(3)}
    err["twist1"] = np.array([abs(r["twist_error"][0]) for r in rows])
    fig, ax = plt().subplots(figsize=(6, 4))
    for name, e in err.items():
        ax.loglog(N, 100 * e, "o-", label=name)
    ax.loglog(N, 100 * err["twist1"][0] * (N / N[0]) ** -2, "k:", lw=0.8, label="slope −2")
    ax.axhline(100 * TOL_FREQ, color="r", lw=0.8, ls="--", label="2 % requirement")
    ax.set_xlabel("frame segments N [-]")
    ax.set_ylabel("|f_MuJoCo / f_analytic − 1| [%]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(f"Bare realistic frame ({fr.length:g} m, EI {fr.EI:.3g} N·m²): error vs segment count", fontsize=9)
    figs = ctx.figure(fig, "frame_convergence")
    out = []
    big = N >= 8
    for name, e in err.items():
        p = -float(np.polyfit(np.log(N[big]), np.log(e[big]), 1)[0])
        mono = bool(np.all(np.diff(e) < 0))
        out.append(ctx.result(f"{name}: observed order of convergence (N = 8–20), monotone decrease", p, ">= 1.8 and monotone",
                              "second-order Hencky chain (central differences of the beam equation)",
                              p >= 1.8 and mono, details={"N": counts, "abs_error": e}, figures=figs,
                              notes="Bending converges about as N⁻⁴ here (the segments' own pitch inertia m·l²/12 "
                                    "cancels the leading N⁻² term), torsion as N⁻² exactly as the discrete closed "
                                    "form predicts; 1.8 allows the pre-asymptotic curvature at N = 8."))
    return out


def _loaded_note(n, layout):
    """Notes of the loaded-frame rows: why equal segments miss, which configuration to use."""
    from truckride.truck.options import DEFAULT_SEGMENTS

    if layout == "item_centred":
        return ("BuildOptions(frame_layout='item_centred', n_segments=20): each lumped item's station (engine "
                "1.6 m, tank 3.5 m, payload centre 5.02 m) the centre of a segment of L/N, the gaps cut into "
                "near-equal segments (truckride.flex_chassis.mjcf_frame.item_centred_edges). A rigid segment "
                "resolves the jump in the beam's curvature at a concentrated mass or pitch inertia only when it "
                "sits at the segment's centre, so this layout converges with N where equal segments do not. "
                "Recommendation: where the loaded truck's frame modes above ~10 Hz matter, build it with this "
                "configuration (same lumping and armature; the bare frame's modes stay within 0.5 %). The default "
                "(equal, N = 10) is kept for the truck.xml asset and the smaller model.")
    if n != DEFAULT_SEGMENTS:
        return ("Equal segments at N = 20 are worse than at N = 10: the payload centre falls 0.07 m from a hinge "
                "(see the item-centred rows for the configuration that meets the 2 %).")
    return ("The default N = 10 was chosen on the bare frame (first three modes within 0.2 %). Loaded, the chain "
            "must also represent the payload's concentrated pitch inertia (its m·h²/12 beyond the spread mass, on "
            "the one rigid piece at the payload centre) and the short wavelengths of modes 2–3 over the heavy "
            "payload: on equal segments the error is then set by where that piece sits between hinges, not "
            "monotone in N (see the N = 20 rows), while the FE mesh carries it at a node. The 2 % requirement is "
            "kept, not loosened: the default's frame modes of the loaded truck above ~10 Hz are uncertain by "
            "several per cent. Where they matter use BuildOptions(frame_layout='item_centred', n_segments=20) "
            "(item-centred rows below).")


def _items_as_built(params, z_on: bool):
    """Beam items with the mass and pitch-inertia distribution of the MuJoCo builder:
    :func:`truckride.modal.pitch_plane.frame_items` (the payload a uniform stretch of mass and,
    at height z, rotary inertia μ·z² — the continuum of the builder's one rigid piece per segment
    at height z —, its excess pitch inertia whole at its centre; point items J + m·z²).  The FE
    beam carries them exactly (consistent element mass on the stretch, point items at nodes)."""
    from truckride.modal.pitch_plane import frame_items

    return frame_items(params, heights=z_on)


@check("frame_modes", "loaded frame (engine, tank, payload welded on) vs FE beam with the same items")
def loaded_frame(ctx):
    """The realistic frame carrying its lumped items: MuJoCo vs the Hermite FE beam with the same
    items, and the pitch-plane modal model's loaded frame against the same physics.

    The welded-item chain is what is checked: the realistic set's cargo body (on subframe mounts in
    the truck) is welded here as a spread payload
    (:meth:`~truckride.params.VehicleParams.with_welded_body`: 12.05 t over 5.2 m at z = 1.5 m, beside
    the 0.9 t subframe), the welded-payload option the thesis set uses."""
    import scipy.linalg

    from truckride.flex_chassis import fe_beam_frequencies, fe_beam_matrices
    from truckride.modal.pitch_plane import frame_modes
    from truckride.params import load_params
    from truckride.truck.frame_modes import build_bare_frame
    from truckride.truck.linearize import mac, normal_modes, point_jacobian
    from truckride.truck.options import DEFAULT_SEGMENTS

    p = load_params("realistic").with_welded_body()
    fr = p.frame
    beam = _beam(fr)
    out = []
    fe_built = None
    n_ic = 2 * DEFAULT_SEGMENTS  # the item-centred layout's recommended count
    cases = [(n, label, z_on, layout) for label, z_on in (("items on the neutral axis (z = 0)", False),
                                                           ("items at their heights z", True))
             for n, layout in ((DEFAULT_SEGMENTS, "equal"), (2 * DEFAULT_SEGMENTS, "equal"), (n_ic, "item_centred"))]
    for n, label, z_on, layout in cases:
        lumped = p.lumped if z_on else tuple(dataclasses.replace(lm, z=0.0) for lm in p.lumped)
        # item-centred: one segment centred on each distinct item station (subframe and welded body
        # share the body's centre)
        bf = build_bare_frame(fr, n, layout, lumped=lumped,
                              centres=sorted({lm.x for lm in lumped}) if layout == "item_centred" else None)
        m, d, chain = bf.model, bf.data, bf.chain
        nm = normal_modes(m, d, bf.bend_dofs)
        f_mj = nm.frequency[2:5]
        items = _items_as_built(dataclasses.replace(p, lumped=tuple(lumped)), z_on)
        fe = fe_beam_frequencies(beam, items, n_modes=3, n_elements=400)
        if z_on and fe_built is None:
            fe_built = fe
        err = f_mj / fe - 1
        e = float(np.max(np.abs(err)))
        M, K, nodes = fe_beam_matrices(beam, items, n_elements=400)
        _, phi = scipy.linalg.eigh(K, M)
        st = np.linspace(0.0, fr.length, N_STATIONS)
        rows = []
        for s in st:
            i, local = chain.local(float(s))
            bid = m.body(chain.bodies[i].name).id
            pt = d.xpos[bid] + d.xmat[bid].reshape(3, 3) @ np.asarray(local)
            rows.append(point_jacobian(m, d, bid, pt)[0])
        R = np.array(rows)
        macs = [mac(R @ nm.shapes[:, 2 + k], np.interp(st, nodes, phi[0::2, 2 + k])) for k in range(3)]
        where = f"N={n}" + (", item-centred segments" if layout == "item_centred" else "")
        out.append(ctx.result(f"loaded realistic frame, {where}, {label}: bending 1–3 worst |error| "
                              f"({', '.join(f'{100 * x:+.1f}' for x in err)} %)",
                              100 * e, f"<= {100 * TOL_FREQ:g} %", "Hermite FE beam with the same items: "
                              + ", ".join(f"{x:.2f}" for x in fe) + " Hz", e <= TOL_FREQ, unit="%",
                              details={"mujoco_hz": f_mj, "fe_hz": fe, "mac": macs},
                              notes=_loaded_note(n, layout)))
        out.append(ctx.result(f"loaded realistic frame, {where}, {label}: lowest MAC of bending 1–3",
                              float(min(macs)), f">= {TOL_MAC}", "FE beam shapes at 41 stations", min(macs) >= TOL_MAC,
                              details={"mac": macs}))
    modal = np.asarray(frame_modes(p, 3)[0].frequencies[2:5])
    e = float(np.max(np.abs(modal / fe_built - 1)))
    out.append(ctx.result("pitch-plane modal model's loaded frame vs the frame as MuJoCo builds it: bending 1–3 "
                          "worst |difference|", 100 * e, f"<= {100 * TOL_FREQ:g} %",
                          "Hermite FE beam with the items as built (heights, distributed payload inertia): "
                          + ", ".join(f"{x:.2f}" for x in fe_built) + " Hz", e <= TOL_FREQ, unit="%",
                          details={"modal_hz": modal, "as_built_fe_hz": fe_built}, kind="consistency",
                          notes="The modal model's loaded frame (truckride.modal.pitch_plane.frame_modes, default "
                                "heights=True) carries the items as the MuJoCo truck welds them: point items with "
                                "J + m·z² about the neutral axis (parallel axis: an item z above the axis moves "
                                "fore-aft by z·w' when the frame turns under it), the payload as a uniform stretch "
                                "of mass and rotary inertia μ·z² (13 t × 1.5² = 29 000 kg·m² spread over 5.2 m) with "
                                "its excess pitch inertia at its centre, by assumed modes with static corrections "
                                "(incl. a point-force shape at each end of the stretch, where the rotary inertia "
                                "steps). It converges to the independent FE beam (Hermite, 400 elements) to "
                                "~1e-5 (tests/modal/test_as_built_frame.py); with the items on the axis the "
                                "modes come out +64 / +67 / +67 % high."))
    return out


def _pair_modes(f_mj, f_pp, close: float = 0.005):
    """The partner in ``f_pp`` (sorted, at least as many) of each mode of ``f_mj`` (sorted): modes
    that agree within ``close`` are paired first, nearest first (the driver's and seat's modes, the
    same in both models), the rest in frequency order with the lowest unused (a frame-bending mode
    that crosses a driver mode between the models would otherwise be paired with the wrong
    partner)."""
    f_mj, f_pp = np.asarray(f_mj, float), np.asarray(f_pp, float)
    out = np.full(f_mj.size, np.nan)
    free = list(range(f_pp.size))
    cand = sorted((abs(f_mj[i] / f_pp[j] - 1), i, j) for i in range(f_mj.size) for j in range(f_pp.size))
    for e, i, j in cand:
        if e >= close:
            break
        if np.isnan(out[i]) and j in free:
            out[i] = f_pp[j]
            free.remove(j)
    rest = iter(sorted(free))
    for i in range(f_mj.size):
        if np.isnan(out[i]):
            out[i] = f_pp[next(rest)]
    return out


def _truck_vertical_modes(params, options, f_max):
    """Undamped modes of the whole MuJoCo truck at static equilibrium (flat road) that the pitch-plane
    model also has: vertical-plane modes (roll/twist/lateral/yaw kinetic energy < 10 %,
    :func:`~truckride.truck.modes.out_of_plane`) that are not axle
    wind-up modes (``axle_*_windup``, the SAE three-link leaf's axle pitch, energy < 50 %: the
    modal model's axles only heave); frequencies [Hz], labels, and the wind-up frequencies left out."""
    import mujoco

    from truckride.truck.equilibrium import static_truck
    from truckride.truck.linearize import normal_modes
    from truckride.truck.modes import EnergySplit, out_of_plane

    ts, m, d, free = static_truck(params, options)
    nm = normal_modes(m, d, free)
    split = EnergySplit(m, d)  # the labels of truckride modes --mujoco (kinetic energy per body)
    M = split.M
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.dof_jntid[i])) for i in range(m.nv)]
    roll = np.array([out_of_plane(n) for n in names])
    windup = np.array([n.endswith("_windup") for n in names])
    vert, labels, skipped = [], [], []
    for k, f in enumerate(nm.frequency):
        if f < 0.05 or f > f_max:
            continue
        v = nm.shapes[:, k]
        e = np.abs(v * (M @ v))
        if e[roll].sum() / e.sum() >= 0.1:
            continue
        if e[windup].sum() / e.sum() >= 0.5:
            skipped.append(float(f))
            continue
        vert.append(float(f))
        labels.append(split.label(v)[0])
    return np.array(vert), labels, skipped


@check("frame_modes", "loaded truck: MuJoCo whole-truck vertical modes vs the pitch-plane modal model",
       kind="consistency")
def loaded_truck_modes(ctx):
    """Every vertical-plane mode below 30 Hz of the MuJoCo truck vs the pitch-plane model's, like physics."""
    from truckride.modal import build_pitch_plane
    from truckride.params import load_params
    from truckride.truck.options import BuildOptions
    from truckride.validate.checks_pitch_plane import matched_params

    f_max = 30.0
    p0 = matched_params(load_params("realistic"))
    # the side-hung fuel tank on the centre line too (y = 0): the pitch-plane model has no y, and
    # with the cargo body on mounts the frame's torsion modes (7–12 Hz) lie among the axle hops,
    # where the tank's roll coupling would mix them
    p = dataclasses.replace(p0, cab=dataclasses.replace(p0.cab, z=0.0),
                            lumped=tuple(dataclasses.replace(lm, y=0.0) for lm in p0.lumped))
    f_mj, labels, windup = _truck_vertical_modes(p, BuildOptions(seat_y=0.0), f_max)
    fu = np.sort(build_pitch_plane(p, n_modes=6, carried=True).undamped_frequencies())
    # partners may lie a little above f_max (a MuJoCo mode just below it whose modal twin is above)
    f_pp = fu[(fu > 0.05) & (fu <= 1.25 * f_max)]
    n_pp = int(np.sum(f_pp <= f_max))
    if not n_pp <= f_mj.size <= f_pp.size:
        return ctx.result("number of vertical-plane modes below 30 Hz", f"{f_mj.size} vs {n_pp}", "equal",
                          "pitch-plane modal model", False,
                          details={"mujoco_hz": f_mj, "modal_hz": f_pp, "labels": labels, "windup_hz": windup})
    f_pp = _pair_modes(f_mj, f_pp)
    err = f_mj / f_pp - 1
    frame = np.array([lab == "frame bending" for lab in labels])
    n_close = int(np.sum(np.abs(err) < 0.005))
    out = []
    for sel, what in ((~frame, "body, cab, seat, driver and axle modes"), (frame, "frame-bending modes")):
        k = int(np.argmax(np.abs(err[sel])))
        e = float(err[sel][k])
        out.append(ctx.result(f"{what} ({int(sel.sum())}): worst frequency difference ({f_mj[sel][k]:.3f} vs "
                              f"{f_pp[sel][k]:.3f} Hz, {labels[np.flatnonzero(sel)[k]]})", 100 * e,
                              f"|difference| <= {100 * TOL_FREQ:g} %", "pitch-plane modal model (6 bending modes), "
                              "same parameters", abs(e) <= TOL_FREQ, unit="%",
                              details={"mujoco_hz": f_mj, "modal_hz": f_pp, "labels": labels, "windup_hz": windup},
                              notes="Like physics: no leaf friction (left out of any linearisation), items and cab CG "
                                    "on the frame axis (z = 0), driver's seat and side tank on the centre line (no roll coupling); "
                                    "modal model with carried=True (truckride.modal.build_pitch_plane: cab pitching "
                                    "about its mount-plane hinge at the rail top, seat, cushion and driver at their "
                                    "heights on the cab floor, axles 0.35 m below the frame axis, each moving fore-aft "
                                    "with the rotation of what carries it, weights at their heights; fore-aft held "
                                    "like MuJoCo's truck_x here). Modes paired in frequency order after removing "
                                    "MuJoCo's roll/torsion modes and its axle wind-up modes (SAE leaf; "
                                    + ", ".join(f"{x:.1f}" for x in windup)
                                    + " Hz), which the modal model's heave-only axles cannot have. "
                                    f"{n_close} of {err.size} modes agree within 0.5 %. The cab-pitch mode needs the "
                                    "modal cab's carried items (without them −5 %, 1.401 vs 1.475 Hz): MuJoCo's cab "
                                    "pitches about its mount-plane hinge and carries seat (0.8 m), cushion (0.9 m) and "
                                    "the 80 kg driver (1.0–1.8 m) above it, so they move fore-aft with the cab's pitch: "
                                    "1215 kg·m² about the hinge in MuJoCo's mass matrix against 1000 kg·m² in the "
                                    "vertical-only modal cab (1173 with carried=True, the rest being the horizontal "
                                    "lever about the hinge, which the modal model has through its coordinates)."
                              if what.startswith("body") else
                              "With the realistic set's cargo body on its four subframe mount pairs (the same body "
                              "on the same mounts in the modal model, carried fore-aft at the rearmost pair) frame bending 1 "
                              "agrees: 10.40 vs 10.51 Hz (−1.1 %). Bending 2 misses the 2 % by 0.3 point: 29.50 vs 30.19 Hz "
                              "(−2.3 %), MuJoCo's N = 10 chain on the light frame between the mounts (0.9 m segments; its "
                              "modal twin lies just above 30 Hz and is taken up to 37.5 Hz). The SAE leaf's axle "
                              "wind-up modes (22–24 Hz) are MuJoCo's only: the modal model's axles are heave-only. "
                              "Modes are paired first where they agree within 0.5 % (the driver's), the rest in "
                              "frequency order. Not loosened: an axle wind-up DOF in the modal model (owner: "
                              "modal) or a finer MuJoCo frame would be needed."))
    return out
