"""Group ``configurations``: the shipped layouts other than the two-axle rigid, against their statics.

Each shipped layout of :data:`LAYOUTS` (a 6x4 rigid on a walking-beam tandem, a tractor with a
three-axle semitrailer on a fifth wheel) is built by the same MuJoCo builder as the two-axle truck
and checked against references that do not come from it:

* **statics** (*validation*, closed forms): at the static equilibrium the tires carry the whole
  weight (the issue's 0.5 %); a walking beam's two axles carry the lever rule's shares (equal with a
  centred pivot: the issue's 1 %); a semitrailer's weight stands on its tires and the kingpin
  (the kingpin channel closes the trailer's own equilibrium);
* **the walking beam's pitch** (*validation*): the MuJoCo mode labelled as the bogie's against the
  beam pitching on its tires about its pivot, :func:`truckride.suspension.bogie.walking_beam_pitch_frequency`;
* **load sharing on the road** (*validation* against the static rule, and the published ranges
  quoted): the load-sharing coefficient of each bogie, eq. (6) of :mod:`truckride.suspension.bogie`
  (Sweatman 1983 / Davis & Bunker 2009), over a class C drive at 80 km/h, and each axle's dynamic load
  coefficient; the issue's range check: no range warning at class C, 80 km/h.

The layouts' modal twin (modes and a_w against the pitch-plane model for any layout) and the air
springs' closed forms in the truck are checked by their own groups' rows where they exist
(:mod:`truckride.validate.checks_pitch_plane`, the air-spring tests of ``tests/truck``).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from truckride.validate.core import check

__all__: list[str] = []

#: the shipped layouts this group checks (built-in parameter sets)
LAYOUTS = ("rigid-6x4", "tractor-semitrailer")
#: the issue's acceptance: static loads add up to the weight within 0.5 %
WEIGHT_RTOL = 0.005
#: the issue's acceptance: a walking beam's axles carry equal static loads within 1 %
SHARE_RTOL = 0.01
#: the semitrailer's own equilibrium closes to second order in its static pitch (tests/truck)
TRAILER_RTOL = 1e-4
#: walking-beam pitch: the frame is not held in the truck; 3 %
PITCH_RTOL = 0.03
#: the drive of the load-sharing rows (the issue's range condition)
DRIVE = {"road": "C", "speed_kmh": 80.0, "duration": 30.0, "seed": 1}
DRIVE_QUICK = {"road": "C", "speed_kmh": 80.0, "duration": 10.0, "seed": 1}
RUN_IN = 2.0


@lru_cache(maxsize=4)
def _static(name: str):
    from truckride.params import load_params
    from truckride.truck.equilibrium import static_truck

    return static_truck(load_params(name))


def _tire_loads(ts, m, d) -> dict:
    return {a.name: sum(float(d.actuator_force[m.actuator(f"tire_{a.name}_{s}").id]) for s in ("L", "R"))
            for a in ts.params.axles}


@check("configurations", "configurations: static tire loads add up to the weight; bogie shares; kingpin", quick=True)
def statics(ctx):
    """Per layout: Σ tire loads vs the weight, each bogie's shares vs its static rule, the trailer's
    equilibrium through the kingpin channel."""
    from truckride.params.statics import bogie_shares
    from truckride.params.vehicle import GRAVITY
    from truckride.truck.subsystems.bogies import ROCKER_MASS
    from truckride.truck.subsystems.trailer import coupling_load

    out = []
    for name in LAYOUTS:
        ts, m, d, _ = _static(name)
        p = ts.params
        f = _tire_loads(ts, m, d)
        rockers = 2 * ROCKER_MASS * sum(b.kind == "equaliser" for b in p.bogies)
        W = GRAVITY * (p.gross_mass + ts.driver.total_mass + rockers)
        e = sum(f.values()) / W - 1.0
        out.append(ctx.result(
            f"{name}: Σ static tire loads ({len(p.axles)} axles) vs the weight m g ({W / 1e3:.1f} kN)", 100 * e,
            f"|error| <= {100 * WEIGHT_RTOL:g} %", "static equilibrium of the whole vehicle (closed form)",
            abs(e) <= WEIGHT_RTOL, unit="%", details={"tire_loads_N": f, "weight_N": W},
            notes="The issue's acceptance (0.5 %). The equilibrium solve stops at a residual of 1e-3 N per dof, "
                  "so the expected error is ~1e-8; a larger one is a preload or mass that the builder adds or "
                  "loses."))
        for b in p.bogies:
            a1, a2 = (next(a for a in p.axles if a.name == n) for n in b.axles)
            s1, s2 = bogie_shares(b, (a1, a2))
            spring = (f[a1.name] - GRAVITY * a1.unsprung_mass, f[a2.name] - GRAVITY * a2.unsprung_mass)
            got = spring[0] / sum(spring)
            e = got / s1 - 1.0
            out.append(ctx.result(
                f"{name}: {b.kind.replace('_', ' ')} bogie {a1.name}+{a2.name}: front axle's share of the group's "
                f"spring load (rule {s1:.4f})", 100 * e, f"|error| <= {100 * SHARE_RTOL:g} %",
                "the bogie's static rule (truckride.suspension.bogie: lever rule, rocker arms, bag areas)",
                abs(e) <= SHARE_RTOL, unit="%", details={"spring_loads_N": spring, "rule": (s1, s2)},
                notes="The issue's acceptance for a walking beam (equal loads within 1 %). A linkage's static "
                      "shares do not depend on the rates or on the frame's bending; the tire loads include each "
                      "axle's own unsprung weight, which is taken off."))
        for t in p.trailers:
            kingpin = coupling_load(m, d.qpos, t.name, from_sensor=False)
            on_tires = sum(f[a.name] for a in p.unit_axles(t.name))
            w_t = GRAVITY * (t.mass + sum(a.unsprung_mass for a in p.unit_axles(t.name)))
            e = (kingpin + on_tires) / w_t - 1.0
            out.append(ctx.result(
                f"{name}: {t.name} weight ({w_t / 1e3:.1f} kN) vs its tires + the kingpin load channel "
                f"({kingpin / 1e3:.1f} kN)", 100 * e, f"|error| <= {100 * TRAILER_RTOL:g} %",
                "the trailer's own static equilibrium (closed form)", abs(e) <= TRAILER_RTOL, unit="%",
                details={"kingpin_N": kingpin, "trailer_tires_N": on_tires},
                notes="The kingpin load is read from the fifth wheel's plate spring (truckride.truck.subsystems."
                      "trailer.coupling_load); its axis turns with the trailer's static pitch (~1e-3 rad), a "
                      "second-order difference from the vertical load (~1e-5)."))
    return out


@check("configurations", "configurations: walking-beam pitch frequency vs its closed form")
def walking_beam_pitch(ctx):
    """The MuJoCo mode labelled as a walking-beam bogie's, against the beam pitching on its tires."""
    from truckride.suspension.bogie import walking_beam_pitch_frequency
    from truckride.truck.modes import truck_modes

    out = []
    for name in LAYOUTS:
        p = _static(name)[0].params
        for b in p.bogies:
            if b.kind != "walking_beam":
                continue
            a1, a2 = (next(a for a in p.axles if a.name == n) for n in b.axles)
            f_cf = walking_beam_pitch_frequency(b.spread, a1.tire.axle_stiffness, a2.tire.axle_stiffness,
                                                b.pivot_offset, b.beam_inertia, a1.unsprung_mass, a2.unsprung_mass)
            modes = [md for md in truck_modes(p, f_max=2 * f_cf) if md.label == f"bogie {b.axles[0]}_{b.axles[1]}"]
            if not modes:
                out.append(ctx.result(f"{name}: walking beam {a1.name}+{a2.name} pitch", "no bogie mode",
                                      f"within {100 * PITCH_RTOL:g} %", "closed form", False))
                continue
            best = min(modes, key=lambda md: abs(md.frequency - f_cf))
            e = best.frequency / f_cf - 1.0
            out.append(ctx.result(
                f"{name}: walking beam {a1.name}+{a2.name} pitch {best.frequency:.2f} Hz vs closed form "
                f"{f_cf:.2f} Hz", 100 * e, f"|error| <= {100 * PITCH_RTOL:g} %",
                "beam pitching about a held pivot on its tires: f = √((k1 a² + k2 b²)/J)/2π "
                "(truckride.suspension.bogie eq. 2)", abs(e) <= PITCH_RTOL, unit="%",
                details={"damping_ratio": best.damping_ratio, "share": best.share},
                notes="The frame is not held in the truck: it pitches and bends a little in the beam's mode, "
                      "and the two beams (left, right) give an in-phase and a roll-wise mode; the one nearer "
                      "the closed form is compared."))
    return out


@check("configurations", "configurations: bogie load sharing and axle DLC on a class C road at 80 km/h", quick=True)
def load_sharing(ctx):
    """Per layout a drive (class C, 80 km/h): no range warning; per bogie the load-sharing coefficient
    (Davis & Bunker's eq. 6); per axle the dynamic load coefficient."""
    from truckride.params import load_params
    from truckride.range_checks import truck_range_warnings
    from truckride.truck.bogie_metrics import axle_dlc, bogie_load_sharing
    from truckride.truck.drive import run_drive

    drive = DRIVE_QUICK if ctx.quick else DRIVE
    out = []
    for name in LAYOUTS:
        p = load_params(name)
        sim, _, sig, _ = run_drive(p, **drive)
        ev = sig.after(RUN_IN)
        warn = truck_range_warnings(ev, sim.params)
        out.append(ctx.result(
            f"{name}: range warnings on class {drive['road']} at {drive['speed_kmh']:g} km/h ({drive['duration']:g} s)",
            len(warn), "0", "the issue's range condition (truckride.range_checks)", not warn, details={"warnings": warn},
            notes="Tire lift-off and suspension travel beyond the stops are the model's range limits; the issue "
                  "asks that a class C road at 80 km/h stays inside them for every shipped layout."))
        dlc = axle_dlc(ev.channels, sim.params)
        ts, m, d, _ = _static(name)
        for b, share in bogie_load_sharing(ev.channels, sim.params, _tire_loads(ts, m, d)).items():
            worst = float(np.max(np.abs(np.asarray(share["lsc"]) - 1.0)))
            out.append(ctx.result(
                f"{name}: bogie {b} ({share['kind'].replace('_', ' ')}) load-sharing coefficient on the road "
                f"({', '.join(f'{x:.3f}' for x in share['lsc'])}); axle DLC "
                f"{', '.join(f'{dlc[a]:.3f}' for a in share['axles'])}", worst, "max |LSC − 1| <= 0.10",
                "the static load-sharing rule (no axle > 10 % over an equal share: Road Traffic (Vehicle "
                "Standards) Rules 2002 (WA) r 59, quoted by Davis & Bunker 2009)", worst <= 0.10,
                details={"lsc": share["lsc"], "lsc_static": share["lsc_static"], "dlc": dlc},
                notes="LSC_j = n F̄_j / Σ F̄_i over the drive (eq. 6 of truckride.suspension.bogie). Sweatman "
                      "(1983), quoted by Davis & Bunker (2009), measured 0.791–0.957 on steel and 0.904–0.925 on "
                      "air suspensions (their worst axles; not a tolerance here: a model road and a model "
                      "linkage, no measurement of these trucks)."))
    return out


#: modes, MuJoCo vs the modal twin on like physics: (analytic label prefix, tolerance, why)
MODE_RULES = (
    ("axle", 0.01, "an axle's hop on its tire: the same masses and rates in both"),
    ("seat", 0.01, "the seat suspension: the same rates"),
    ("trailer", 0.02, "the trailer's pitch and bounce on the kingpin and its axles, its first bending modes"),
    ("body", 0.05, "the lead unit's heave and pitch: MuJoCo's kingpin stands above the tractor's frame "
                   "axis and its leaves load the frame at eye and shackle"),
    ("frame bending", 0.06, "the modal beam keeps 6 modes and loads the frame at the axle stations "
                            "(tests/truck/test_truck_modes.py: the two-axle truck's rule)"),
)
MODE_F_MAX = 30.0
MODE_MAC = 0.99
#: measured mode gaps explained (not loosened), by (layout, pitch-plane DOF)
MODE_NOTES = {
    ("rigid-6x4", "rear2_axle"): "The walking beam's pitch: MuJoCo 8.54 Hz is 1.5 % above the beam on its tires "
                                 "about a held pivot (walking_beam_pitch row of this group); the modal twin's "
                                 "equals that closed form to 1e-12 (tests/modal/test_modal_configurations.py). "
                                 "MuJoCo's segmented frame takes part in the beam's mode at the pivot, the modal "
                                 "twin's 6-mode beam hardly does.",
    ("tractor-semitrailer", "frame_bend1"): "The tractor frame's first bending: in MuJoCo the kingpin stands "
                                            "dz = 0.24 m above the tractor frame's axis (a level semitrailer), so "
                                            "the frame's local rotation drags the 24 t semitrailer fore-aft (the "
                                            "tall-item effect of tests/truck/test_truck_modes.py); the modal twin "
                                            "has no fore-aft trailer. Measured with dz = 0: 16.71 vs 19.89 Hz "
                                            "(−16 %) and the tractor's bounce −1.65 %; the rest is not traced.",
    ("tractor-semitrailer", "frame_bounce"): "As frame_bend1: with the kingpin on the tractor frame's axis "
                                             "(dz = 0) the tractor's bounce is −1.65 %.",
    ("tractor-semitrailer", "semitrailer_frame_bend3"): "The semitrailer's third bending mode mixes in MuJoCo "
                                                        "with the front axle's hop and the tractor's modes "
                                                        "(22.15 Hz: 59 % front axle); the frequency agrees "
                                                        "(−0.1 %), the shape's MAC cannot.",
}


def _mode_rule(label: str):
    for pre, tol, why in MODE_RULES:
        if label.startswith(pre):
            return tol, why
    return None


@check("configurations", "configurations: modes of the MuJoCo layouts vs the modal twin (like physics)",
       kind="consistency")
def modes_vs_modal(ctx):
    """Per layout: the pitch-plane modes below 30 Hz paired with the MuJoCo truck's (MAC and labels,
    :func:`truckride.truck.modes.compare_with_pitch_plane`) on the pitch-plane model's physics.

    The occupant's modes are left to the ``occupant`` group (MuJoCo vs its twin, 2e-8): their fore-aft
    and pitch shapes are not seen by the vertical shared coordinates (MAC 0.75–0.86 on the realistic
    truck as well)."""
    from truckride.params import load_params
    from truckride.truck.crosscheck import pitch_plane_equivalent
    from truckride.truck.modes import compare_with_pitch_plane

    out = []
    for name in LAYOUTS:
        pairs = compare_with_pitch_plane(*pitch_plane_equivalent(load_params(name)), f_max=MODE_F_MAX)
        for pr in pairs:
            rule = _mode_rule(pr.analytic_label)
            if rule is None or pr.analytic_dof.startswith(("cab", "driver")):
                continue  # the cab modes: the two-axle truck's rule is "at least one within 3 %" (below)
            tol, why = rule
            ok = pr.mujoco_hz == pr.mujoco_hz and abs(pr.error) <= tol and pr.mac >= MODE_MAC
            out.append(ctx.result(
                f"{name}: {pr.analytic_dof} ({pr.analytic_label}) {pr.analytic_hz:.2f} Hz vs MuJoCo "
                f"{pr.mujoco_hz:.2f} Hz ({pr.mujoco_label}), MAC {pr.mac:.3f}",
                100 * pr.error if pr.error == pr.error else "unmatched",
                f"|error| <= {100 * tol:g} % at MAC >= {MODE_MAC}", "pitch-plane modal twin (truckride.modal)", ok,
                unit="%", details=pr.to_dict(), notes=MODE_NOTES.get((name, pr.analytic_dof), why)))
        cab = [pr for pr in pairs if pr.analytic_dof.startswith("cab")]
        best = min(cab, key=lambda pr: abs(pr.error) if pr.error == pr.error else 9.0) if cab else None
        if best is not None:
            out.append(ctx.result(
                f"{name}: cab modes, the closest ({best.analytic_dof} {best.analytic_hz:.2f} vs {best.mujoco_hz:.2f} Hz)",
                100 * best.error, "at least one within 3 % at MAC >= 0.95", "pitch-plane modal twin",
                abs(best.error) <= 0.03 and best.mac >= 0.95, unit="%",
                details={pr.analytic_dof: pr.to_dict() for pr in cab},
                notes="The two-axle truck's rule (tests/truck/test_truck_modes.py): the modal cab's mounts are a "
                      "simpler representation than MuJoCo's four mounts on the flexible frame."))
    return out


#: a_w, MuJoCo vs the modal twin on one single-track road: (channel kind, tolerance), the pitch_plane
#: group's and tests/truck/test_truck_crosscheck.py's rules
AW_TOLERANCE = {"seat": 0.05, "head": 0.05, "cab": 0.05, "frame": 0.10, "axle": 0.05, "coupling": 0.10}


def _aw_pairs(p):
    pairs = [("seat_acc_z", "seat_acc", "seat"), ("driver_head_acc_z", "driver_head_acc", "head"),
             ("cab_floor_acc_z", "cab_floor_acc", "cab"), ("frame_mid_acc_z", "frame_mid_acc", "frame")]
    pairs += [(f"frame_{a.name}_acc_z", f"frame_{a.name}_acc", "frame") for a in p.axles]
    pairs += [(f"axle_{a.name}_acc_z", f"{a.name}_axle_acc", "axle") for a in p.axles]
    pairs += [(f"coupling_{t.name}_acc_z", f"{t.name}_coupling_acc", "coupling") for t in p.trailers]
    return pairs


def compare_layout_ride(name: str, road_class: str = "C", speed: float = 60 / 3.6, duration: float = 30.0,
                        seed: int = 3) -> dict:
    """a_w (Wk) [m/s²] of the matched MuJoCo layout and its modal twin on the MuJoCo run's own road under
    each axle: ``{channel: (mujoco, modal, kind)}`` (:data:`AW_TOLERANCE` kinds)."""
    import dataclasses

    from truckride.comfort import rms, weight
    from truckride.modal import build_pitch_plane, simulate_zoh
    from truckride.params import load_params
    from truckride.terrain import generate_road
    from truckride.truck.options import BuildOptions
    from truckride.truck.simulate import TruckSimulation
    from truckride.validate.checks_pitch_plane import matched_params, mujoco_road_inputs

    p = matched_params(load_params(name))
    p = p.replace(trailers=tuple(dataclasses.replace(t, lumped=tuple(dataclasses.replace(m, z=0.0) for m in t.lumped))
                                 for t in p.trailers))
    road = generate_road(road_class, length=speed * duration + p.length + 20.0, dx=0.05, seed=seed,
                         coherence="single")
    s = TruckSimulation(p, road, speed=speed, duration=duration, options=BuildOptions(tire_fx=False)).run()
    if p.trailers:
        # the modal trailer is hitched as MuJoCo's (the plate spring) with the bags' pipe flow; its cab
        # and seat are not carried at their heights (no fore-aft trailer in the modal model)
        model = build_pitch_plane(p, n_modes=6, coupling=p.trailers[0].coupling.vertical_stiffness, air="zener")
    else:
        model = build_pitch_plane(p, n_modes=6, carried=True, fore_aft="servo")
    pairs = _aw_pairs(p)
    sm = simulate_zoh(model, s.t, mujoco_road_inputs(model, s), outputs=[b for _, b, _ in pairs])
    k = s.t >= RUN_IN
    return {a: (float(rms(weight(s[a][k], s.fs, "Wk"))), float(rms(weight(sm[b][k], s.fs, "Wk"))), kind)
            for a, b, kind in pairs}


#: measured gaps explained (not loosened): channel kind -> note, per layout
AW_NOTES = {
    ("rigid-6x4", "seat"): "The realistic truck's matched pitch_plane row measures the same gap with this occupant "
                           "(−5.1 % at class C 60 km/h; the 7-DOF driver −2.4 %): ~1 % is the light cushion's step "
                           "error at 1 ms, the rest is not traced (docs/validation, group pitch_plane).",
    ("tractor-semitrailer", "seat"): "The modal tractor–semitrailer carries no cab and seat at their heights "
                                     "(build_pitch_plane refuses carried=True with a trailer: no fore-aft trailer "
                                     "motion through the fifth wheel). On the rigid-6x4 that costs −10.6 % at the "
                                     "seat (carried: −5.4 %), the size of this gap.",
    ("tractor-semitrailer", "head"): "As the seat row: the cab and seat are not carried at their heights in the "
                                     "articulated modal model (rigid-6x4 uncarried: −10.8 %, carried: −4.1 %).",
}


@check("configurations", "configurations: a_w of the MuJoCo layouts vs the modal twin, single-track class C road",
       kind="consistency")
def ride_vs_modal(ctx):
    """Per layout: seat, head, cab floor, frame over every axle and mid-frame, every axle and the
    kingpin, a_w (Wk) of the matched MuJoCo truck vs its modal twin on the same road (class C, 60 km/h, 30 s)."""
    out = []
    for name in LAYOUTS:
        res = compare_layout_ride(name)
        for ch, (a, b, kind) in res.items():
            tol = AW_TOLERANCE[kind]
            e = a / b - 1.0
            out.append(ctx.result(
                f"{name}, class C, 60 km/h, 30 s: a_w {ch} = {a:.3f} m/s²", 100 * e, f"|difference| <= {100 * tol:g} %",
                f"modal twin, same road: {b:.3f} m/s²", abs(e) <= tol, unit="%", details={"mujoco": a, "modal": b},
                notes=AW_NOTES.get((name, kind), "The pitch_plane group's tolerance for this kind of channel "
                                                 "(5 % body and axles, 10 % frame points).")))
    return out
