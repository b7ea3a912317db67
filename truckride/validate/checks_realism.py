"""Group ``realism``: the ``realistic`` truck against published measurements of real trucks.

The other groups prove *consistency* (MuJoCo against its modal twin, the beam, the standards);
this one asks whether the numbers are those of a real truck (a reference against measured
trucks). Each row compares one quantity of the current ``realistic`` parameter set with
a published measurement or range and names its source (author, year, title, page/table).

Measured values
    *Modes* — the whole truck linearised about its static equilibrium
    (:mod:`truckride.truck.linearize`, as :func:`truckride.truck.modes.truck_modes`), each mode
    labelled by its kinetic-energy share (:class:`truckride.truck.modes.EnergySplit`); a ``body``,
    ``cab`` or ``axle`` mode is further named heave / pitch / roll by the root dof of its group
    with the largest ``M_ii v_i²`` (a diagonal approximation, enough to tell the motions apart).
    *Drives* — :func:`truckride.truck.drive.drive_simulation` on ISO 8608 roads (seed 1, 20 s;
    10 s with ``--quick``), evaluated after a 2 s run-in: seat a_w per axis (ISO 2631-1, Wd/Wd/Wk),
    the on-road SEAT (seat z a_w / cab-floor z a_w, both Wk) and the dynamic load coefficient
    DLC = std/mean of each axle's total tyre force (Cebon's definition), and the seat's stick
    fraction (share of samples with the seat suspension slower than :data:`STICK_SPEED`: held by
    its friction). *Seat rig* — the vehicle seat (:func:`truckride.seat.seat_from_seat_params`: its
    friction, stroke and end-stops, as in the truck) on the EM3 input of :func:`truckride.seat.seat_test`.

Verdicts
    A row whose range we read in a source found with the ``search`` tool (its text seen) is
    *counted*: pass or fail. A row whose range rests only on memory or on a reading we could not
    verify is **not counted**: the framework has no "info" status, so it is reported as
    ``skipped`` with the measured value, the range and "NOT COUNTED (unverified)" in the reason —
    a skip is never a pass. Misses are expected and reported as misses: the truck drives straight
    ahead, its lateral and yaw freedom resting on the tires' lateral springs alone; the cab
    suspension's rates (four units and a front anti-roll bar, the layout of [12]) are estimates;
    the seat's friction and end-stops are typical values, UNVERIFIED.

Running it
    ``truckride validate --group realism`` (full run only: the group's counted rows are literature
    comparisons with expected misses, kept out of the ``--quick`` CI gate like ``thesis``; about
    10 s on 2 cores). Not-counted rows appear in the report as "skipped — not available yet: NOT
    COUNTED (...)" with the measured value and the range; ``results.json`` has them under
    ``details`` (``range``, ``inside``, ``not_counted``).

Road classes and roughness
    None of the DLC sources seen states an ISO 8608 class or an IRI. So each drive states its own
    roughness: the International Roughness Index of the very profile driven (both tracks, mean),
    computed by :func:`golden_car_iri` with the Golden Car of ASTM E1926 / World Bank TP 46 [18].
    Our mapping of classes to the verbal scale is the World Bank's IRI scale [17] ("about 2 for
    paved roads in good condition, 6 for moderately rough paved roads, 12 for extremely rough
    paved roads"). The project's ISO 8608 profiles (isotropic two-track generator, seed 1, 500 m,
    band as generated) measure IRI 2.1 (class A), 4.3 (B) and 8.6 m/km (C): IRI doubles per class,
    as the displacement amplitude does. So class B is a road between good and moderately rough,
    class C one between moderately and extremely rough — rougher than "average public road". The
    IRI each drive measured is in the row's notes and ``details['iri']``; that the measured fleets'
    pavements were of this roughness is not stated by any source seen.

References (verified: text seen via ``search``; UNVERIFIED: from memory)
    .. [1] L. Gyenes, C. G. B. Mitchell, S. D. Phillips (Transport Research Laboratory), "Dynamic
       pavement loads and tests of road-friendliness for heavy vehicle suspensions", abstract
       (studylib.net/doc/11380408; venue 3rd Int. Symp. Heavy Vehicle Weights and Dimensions,
       Cambridge 1992 — venue/year UNVERIFIED): dynamic load standard deviations "typically
       10-30% of static loads, depending on the suspension type and road roughness", measured on
       the TRL research track and public highways for steel, rubber and air suspensions. Verified;
       the text seen states neither the roughness nor the speed of any figure and pools all
       suspension types, so it is context for the DLC row, not its range (see [13]).
    .. [2] SAE Technical Paper 2017-01-1836 (2017), "Comparing the Whole Body Vibration Exposures
       Across Three Truck Seats", abstract (papers.sae.org/2017-01-1836): 17 drivers, standardised
       predominantly on-road route, three air-suspension seats; SEAT showed one seat reducing WBV
       by 9 % and two by 25 %, i.e. SEAT 0.75-0.91. Verified (authors not seen).
    .. [3] "Heavy Vehicle Seat Vibration" (movetransport.blogspot.com, 2008), summary of an
       Australian literature review: typical heavy-vehicle driver exposures 0.4-2.0 m/s², mean
       0.7 m/s², vertical (z); vertical highest at 2-4 Hz. Verified as that page's text; a
       secondary source whose primary review is not named there.
    .. [4] NIOSH / CDC Stacks 217143, "Whole-Body Vibration Exposure Intervention Among Professional
       Bus and Truck Drivers: A Laboratory Evaluation of Seat-Suspension Designs" (abstract):
       field-collected tri-axial seat data (city street, freeway, rough road) — "WBV was
       significantly greater in the vertical direction (z-axis) than in the lateral directions
       (x- and y-)". Verified (qualitative only).
    .. [5] H. W. Davies, F. Wang, B. B. Du, R. Viventi, P. W. Johnson, "Exposure to Whole-Body
       Vibration in Commercial Heavy-Truck Driving in On- and Off-Road Conditions: Effect of Seat
       Choice", Ann. Work Expo. Health 66(1) (2022) 69-78, abstract: passive air seats A(8) 0.43,
       0.44 and 0.54 m/s² (ore-haul trucks, mixed on/off-road, 280 km). Verified; the axis of A(8)
       is not stated in the abstract.
    .. [6] Haul-truck drivers at four mines/quarries, Int. J. Ind. Ergon. 64 (2018) 188-198, Table 2
       (PMC5928797): A(8) a_w x 0.21-0.67, y 0.19-0.72, z 0.28-0.65 m/s² (one outlier x 5.64
       left out). Verified; off-road mining trucks, context only.
    .. [7] TRL report SR12 (cars over a bridge joint and a bumpy road): body heave about 1.75 Hz and
       wheel hop 10-15 Hz. Verified; *cars*, context only.
    .. [8] D. Cebon, Handbook of Vehicle-Road Interaction, Swets & Zeitlinger, 1999 (ch. 3-5): body
       bounce/pitch of heavy vehicles 1.5-4 Hz, axle hop 8-15 Hz (steel-leaf ~10-15 Hz); DLC of
       steel-leaf suspensions 0.1-0.3 on highways. UNVERIFIED (from memory; the handbook's text is
       not in the corpora). Searched (pages, docs, code): "sprung mass bounce 1.5-4 Hz unsprung
       axle hop 8-15 Hz heavy vehicles", "Cebon handbook typical DLC", "heavy truck body bounce
       frequency", Cebon, "Vehicle-generated road damage: a review", Vehicle System Dynamics
       18(1-3) (1989) 107-150 (title page only, scribd 618276864), OECD DIVINE technical report
       (1998; abstract: steel-suspension pavement wear "at least 15 per cent faster" than under
       air, no DLC figure), Sweatman 1983 (ARRB; not in the corpora, only cited by [1] and others),
       Heath & Good 1985 ARR 15(4) (abstract: no figures). Body rows stay not counted; what was
       seen for body bounce is context only: [13] a steel mono-leaf *semi-trailer* "bouncing at
       about 3 Hz"; [16] the EU limit for air-equivalent suspensions, sprung-mass frequency "not
       more than 2.0 Hz" (a design limit for air suspensions, not a measurement of steel ones).
    .. [9] Frame modes of laden rigid trucks from modal tests: first vertical bending ~6-12 Hz,
       first torsion ~3-10 Hz (e.g. H. M. Ibrahim et al., "Effect of frame flexibility on the ride
       vibration of trucks", Comput. Struct. 58(4) (1996) 709-713). UNVERIFIED (from memory; the
       search found bare-frame FE/EMA studies only, e.g. a 52 Hz bare-chassis resonance, and, as
       context, Z. Chen, T. Wang, F. Gu, R. Zhang, "Characterizing the dynamic response of a chassis
       frame in a heavy-duty dump vehicle based on an improved stochastic system identification",
       Shock Vib. 2015 (abstract seen): operational frame mode shapes of the running, loaded dump
       truck "between 7 Hz and 40 Hz" — no first-bending figure, so the range stays unverified).
       Also searched: "truck frame first torsion mode Hz modal test", "trid heavy
       truck frame torsional bending natural frequency" — found only cab body-in-white modal tests
       (Fan, Wang, Zhao, Adv. Mech. Eng. 2015, doi 10.1177/1687814015573782: bare cab, no numbers
       in the abstract), a bare frame on a four-post rig (Sharma, Swaminathan, Allemang, Chauhan,
       IMAC; abstract without frequencies) and a Virginia Tech thesis (2002, "Effects of frame design
       and cab suspension on the ride quality of heavy trucks": "the beaming frequency shifted
       downward with the lighter frames", no figure in the abstract). Still UNVERIFIED.
    .. [10] Cab-over cab suspension modes: bounce ~1.5-3 Hz, pitch and roll ~1-2.5 Hz (e.g.
       Lemerle et al. 2002; Hagiwara 1982, SAE Japan, found via TRID, gives no frequencies; the
       cabin-suspension identification of Adv. Mech. Eng. 2016, doi 10.1177/1687814016654429, seen
       as abstract only, gives none either). UNVERIFIED (from memory). Searched again: "cab
       suspension natural frequency pitch roll bounce heavy truck" — Hagiwara's abstract gives only
       the band to reduce ("4 to 20 hz"), the Virginia Tech thesis (see [9]) none.
    .. [11] Body roll of a laden two-axle rigid truck ~0.5-1.5 Hz; lateral seat a_w on highways
       about 0.2-0.6 of vertical. UNVERIFIED (from memory). Searched: "truck roll natural frequency
       laden", "lateral seat vibration truck y-axis ratio vertical", "long-haul truck drivers seat
       vibration fore-aft lateral vertical": J. H. Kim, M. Zigman, L. S. Aulck, J. A. Ibbotson,
       J. T. Dennerlein, P. W. Johnson, "Whole body vibration exposures and health status among
       professional truck drivers: a cross-sectional analysis", Ann. Occup. Hyg. 60(8) (2016)
       936-948, abstract: 96 long-haul drivers, z-axis A(8) 0.35 ± 0.01 m/s², the "daily vector sum
       WBV exposures ... were above action limits while the predominant z-axis exposures were
       below" — x and y not negligible, but no per-axis x/y figure, so no ratio. Still UNVERIFIED.
    .. [12] Cab suspension layouts (the layout, not a rate or a frequency): ContiTech, "Air Springs
       for Cab Suspension" (product page): air cab springs "as a rule" four-corner between cab and
       chassis frame; A. Gross, R. Van Wynsberghe, SAE 2001-01-2708 (abstract): European trucks
       with air springs and shocks on all four corners, conventional trucks rear air springs and
       front rubber mounts. Verified (texts seen via ``search``).
    .. [13] TRL Research Report RR171 (trl.co.uk/reports/RR171, abstract; TRRL, authors not seen):
       a two-axle semi-trailer with a *mono-leaf spring* suspension on "a variety of pavements, at
       different static wheel loads and speeds": "the road loads had standard deviations of
       approximately 5-20 per cent of the static loads", "mainly caused by the semi-trailer
       bouncing at about 3 Hz", and the s.d. "increased almost linearly with the road profile
       roughness", rose with tyre stiffness and was "unaffected by the addition of axle dampers".
       Verified: the DLC row's range (steel leaf, like the truck's); the pavements' roughness is not
       stated in the abstract.
    .. [14] C. G. B. Mitchell, L. Gyenes (TRRL), "Dynamic pavement loads measured for a variety of
       truck suspensions", abstract (studylib.net/doc/11380346): a rigid truck and articulated
       vehicles on the TRRL track, public roads and bridges "at speeds of up to 96 km/h"; "Dynamic
       loads under steel leaf suspensions increase with speed more than do loads under air
       suspensions". Verified (qualitative: no DLC-versus-speed figure in the text seen, so no
       DLC-vs-speed row).
    .. [15] L. E. Davis, J. M. Bunker, "Suspension testing of 3 heavy vehicles – methodology and
       preliminary frequency analysis", report, Queensland Department of Main Roads & QUT, 2008
       (eprints.qut.edu.au/14052, abstract): a tri-axle semi-trailer, a coach and a school bus on
       suburban and highway roads at operating speeds: "Axle-hop at frequencies between 10-15 Hz
       predominated for unsprung masses", air-spring forces "sub-1.0 Hz to approximately 2 Hz".
       Verified: the axle-hop rows' range (measured on road; the vehicles are *air*-sprung, the
       truck's leaves add their rate to the tyre's, so its hop may sit a little higher, not lower).
    .. [16] Council Directive 96/53/EC, Annex II, "Equivalence to air suspension"
       (legislation.gov.uk/eudr/1996/53; German text regelwerke.vbg.de, StVZO Anl. XII): mean
       damping ratio "more than 20 %" and sprung-mass frequency above the driving axle "not more
       than 2,0 Hz". Verified; a limit for air-equivalent suspensions, context for body bounce only.
    .. [17] IATE entry "International Roughness Index" (gaois.ie terminology copy), quoting
       R. S. Archondo-Callao, "Unpaved roads' roughness estimation by subjective evaluation",
       World Bank Infrastructure Note RT-2, 1999: IRI "about 2 for paved roads in good condition, 6
       for moderately rough paved roads, 12 for extremely rough paved roads". Verified (text seen).
    .. [18] The IRI reference quarter car ("Golden Car"): k1 = 653, k2 = 63.3, c = 6.0 (per unit
       sprung mass), mu = 0.15, 80 km/h, 250 mm moving-average input, initial state from the slope
       of the first 11 m — as in M. W. Sayers, T. D. Gillespie, W. D. O. Paterson, World Bank
       Technical Paper 46 (1986) and ASTM E1926. Verified in several public implementations seen
       via ``search`` (e.g. a WTP-46 coefficient script and ASTM E1926 ports, code corpus); the
       WTP-46 text itself was seen only as a title page.
"""

from __future__ import annotations

import functools

import numpy as np

from truckride.validate.core import check

__all__: list[str] = []

PARAMS = "realistic"
SEED = 1
RUN_IN = 2.0  #: [s] as ``truckride drive``
#: (road class, speed km/h) of the drives
ROADS = (("B", 80.0), ("C", 60.0))
#: [m/s] seat-suspension speed below which the seat counts as stuck on its friction (the friction-loss
#: row lets a held seat creep at ~0.3 mm/s: tests/truck/test_truck_seat.py)
STICK_SPEED = 1e-3

# (low, high, source text) — verified ranges (counted)
DLC_RANGE = (0.05, 0.20, "TRL RR171, abstract [13]: two-axle semi-trailer on a mono-leaf (steel) suspension, variety of "
                         "pavements and speeds: wheel-load s.d. approximately 5–20 % of static")
#: context for the DLC row, not its range: all suspension types pooled, roughness and speed not stated [1]
DLC_ALL_SUSPENSIONS = (0.10, 0.30, "Gyenes, Mitchell & Phillips (TRL) [1]: steel, rubber and air suspensions, "
                                   "typically 10–30 %")
AXLE_RANGE = (10.0, 15.0, "Davis & Bunker 2008, QUT/Main Roads report, abstract [15]: axle hop 10–15 Hz measured on "
                          "road (air-sprung semi-trailer, coach, bus)")
SEAT_RANGE = (0.75, 0.91, "SAE 2017-01-1836 (2017), 'Comparing the Whole Body Vibration Exposures Across Three Truck "
                          "Seats', abstract [2]: air seats on a predominantly on-road route cut WBV by 9 % and 25 %")
SEAT_Z_RANGE = (0.4, 2.0, "'Heavy Vehicle Seat Vibration' (2008), summary of an Australian literature review [3]: "
                          "heavy-vehicle drivers z a_w 0.4–2.0 m/s², mean 0.7 (secondary source)")
# unverified ranges (not counted): searched, no text with a range found (references)
FRAME_BEND_RANGE = (6.0, 12.0, "laden rigid trucks, modal tests, e.g. Ibrahim et al. 1996, Comput. Struct. 58(4) [9]")
FRAME_TWIST_RANGE = (3.0, 10.0, "laden rigid trucks, modal tests, e.g. Ibrahim et al. 1996, Comput. Struct. 58(4) [9]")
BODY_RANGE = (1.5, 4.0, "Cebon 1999, Handbook of Vehicle-Road Interaction, ch. 3 [8]; seen as context only: steel "
                        "mono-leaf semi-trailer bounce about 3 Hz [13], air-equivalent limit 2.0 Hz [16]")
ROLL_RANGE = (0.5, 1.5, "laden two-axle rigid truck [11]")
CAB_RANGE = (1.0, 3.0, "cab-over cab suspensions, e.g. Lemerle et al. 2002 [10]")
LAT_RATIO_MAX = (0.0, 0.6, "on-highway truck seat measurements [11]")

#: the IRI reference quarter car [18]: k1 = kt/ms, k2 = ks/ms [1/s²], c = cs/ms [1/s], mu = mu/ms [-], speed [km/h]
GOLDEN_CAR = {"k1": 653.0, "k2": 63.3, "c": 6.0, "mu": 0.15, "speed_kmh": 80.0}
#: [m] the Golden Car's moving-average base and the length whose mean slope sets its initial state [18]
IRI_BASE, IRI_LEAD = 0.25, 11.0
#: the World Bank's verbal IRI scale [17] [m/km]
IRI_SCALE = ((2.0, "paved, good condition"), (6.0, "paved, moderately rough"), (12.0, "paved, extremely rough"))


def _in(x, lo, hi) -> bool:
    return bool(lo <= x <= hi)


UNVERIFIED = "range unverified, from memory"


def _not_counted(ctx, name, measured, lo, hi, source, unit, *, why=UNVERIFIED, details=None, notes=""):
    """A row that is not counted (``why``: unverified range, or a source not comparable): reported as
    skipped with the measured value and the range in the reason, never as a pass."""
    inside = "inside" if _in(measured, lo, hi) else "OUTSIDE"
    ref = f"{source} — UNVERIFIED (memory)" if why == UNVERIFIED else source
    return ctx.result(
        name, measured, f"{lo:g}–{hi:g} {unit}".strip(), ref, None, unit=unit,
        details={"range": [lo, hi], "inside": _in(measured, lo, hi), "not_counted": why, **(details or {})},
        notes=notes,
        skip_reason=(f"NOT COUNTED ({why}): measured {measured:.3g} {unit} is {inside} "
                     f"{lo:g}–{hi:g} {unit} ({source})").replace(" - ", " ").replace("  ", " "))


def _counted(ctx, name, measured, lo, hi, source, unit, *, details=None, notes=""):
    return ctx.result(name, measured, f"{lo:g}–{hi:g} {unit}".strip(), source, _in(measured, lo, hi), unit=unit,
                      details={"range": [lo, hi], **(details or {})}, notes=notes)


# ------------------------------------------------------------------------------------------------ IRI
def golden_car_iri(x, z) -> float:
    """International Roughness Index of one profile track [m/km], by the Golden Car [18].

    Parameters
    ----------
    x : array_like
        Distance along the road [m], uniformly spaced, spacing at most :data:`IRI_BASE`.
    z : array_like
        Elevation of the track [m].

    Returns
    -------
    float
        The rectified suspension velocity of the reference quarter car at 80 km/h, averaged over
        the profile and divided by the speed, in m/km (ASTM E1926 / World Bank TP 46 procedure:
        250 mm moving average, initial state from the mean slope of the first 11 m, exact
        zero-order-hold discretisation of the linear quarter car per sample).

    Notes
    -----
    Here only to state the roughness each DLC drive ran on, since none of the DLC sources names an
    ISO 8608 class ([1], [13], [14]); the tests check it on a sinusoid against the quarter car's
    frequency response and on a constant grade (zero).
    """
    from scipy import linalg, signal

    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    dx = float((x[-1] - x[0]) / (x.size - 1))
    if not dx <= IRI_BASE + 1e-12:
        raise ValueError(f"IRI needs a sample spacing of at most {IRI_BASE} m, got {dx:g} m")
    nb = max(1, round(IRI_BASE / dx))
    y = np.convolve(z, np.ones(nb) / nb, mode="valid")  # the tyre's 250 mm footprint, as the standard
    g = GOLDEN_CAR
    k1, k2, c, mu = g["k1"], g["k2"], g["c"], g["mu"]
    v = g["speed_kmh"] / 3.6
    a = np.array([[0.0, 1.0, 0.0, 0.0], [-k2, -c, k2, c], [0.0, 0.0, 0.0, 1.0],
                  [k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu]])
    b = np.array([[0.0], [0.0], [0.0], [k1 / mu]])
    dt = dx / v
    ad = linalg.expm(a * dt)
    bd = np.linalg.solve(a, (ad - np.eye(4)) @ b)  # exact ZOH; A is invertible (k1 > 0)
    n11 = min(y.size - 1, max(1, round(IRI_LEAD / dx)))
    slope = (y[n11] - y[0]) / (n11 * dx)
    x0 = np.array([y[0], slope * v, y[0], slope * v])  # the car already riding the initial grade
    _, out, _ = signal.dlsim((ad, bd, np.array([[0.0, 1.0, 0.0, -1.0]]), np.zeros((1, 1)), dt), y, x0=x0)
    return float(1000.0 * np.mean(np.abs(out[:, 0])) / v)


def _iri_word(iri: float) -> str:
    """Where ``iri`` [m/km] falls on the World Bank scale [17]."""
    (lo, first), *_ = IRI_SCALE
    if iri < lo:
        return f"below '{first}' ({lo:g})"
    for (a, wa), (b, wb) in zip(IRI_SCALE[:-1], IRI_SCALE[1:], strict=True):
        if iri < b:
            return f"between '{wa}' ({a:g}) and '{wb}' ({b:g})"
    return f"beyond '{IRI_SCALE[-1][1]}' ({IRI_SCALE[-1][0]:g})"


# ---------------------------------------------------------------------------------------------- modes
@functools.lru_cache(maxsize=2)
def realistic_modes(params: str = PARAMS, f_max: float = 30.0) -> list[dict]:
    """Modes of the truck below ``f_max`` [Hz]: frequency, label, share and the dominant motion.

    Same linearisation and labels as :func:`truckride.truck.modes.truck_modes` (driven ``truck_x``
    held); ``motion`` is the joint of the mode's label group (``truck_*`` for ``body``, ``cab_*``,
    ``axle_<name>_*``) with the largest ``M_ii v_i²``.
    """
    import mujoco

    from truckride.params import load_params
    from truckride.truck.equilibrium import static_truck
    from truckride.truck.linearize import normal_modes
    from truckride.truck.modes import EnergySplit

    _ts, m, d, free = static_truck(load_params(params), None)
    nm = normal_modes(m, d, free)
    split = EnergySplit(m, d)
    Mdiag = np.diag(split.M)
    joints = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.dof_jntid[i])) for i in range(m.nv)]
    prefix = {"body": "truck_", "cab": "cab_", "cargo": "cargo_"}
    out = []
    for k, f in enumerate(nm.frequency):
        if f < 0.05 or f > f_max:
            continue
        v = nm.shapes[:, k]
        label, share, shares, _ = split.label(v)
        pre = prefix.get(label, "axle_" + label.split()[1] + "_" if label.startswith("axle ") else None)
        motion = ""
        if pre is not None:
            idx = [i for i in range(m.nv) if joints[i].startswith(pre) and joints[i] != "truck_x"]
            if idx:
                e = Mdiag[idx] * v[idx] ** 2
                motion = joints[idx[int(np.argmax(e))]].removeprefix(pre)
        out.append({"frequency": float(f), "label": label, "share": float(share), "motion": motion,
                    "shares": {g: round(float(s), 4) for g, s in shares.items()}})
    return out


def _first(modes, label, motion=None):
    for md in modes:
        if md["label"] == label and (motion is None or md["motion"] == motion):
            return md
    return None


@check("realism", "modes of the realistic truck vs measured trucks (frame, body, axles, cab)")
def modes_vs_measured(ctx):
    """Frame bending and torsion, body heave/pitch/roll, axle hop and cab modes vs published ranges."""
    modes = realistic_modes()
    table = [(round(md["frequency"], 3), md["label"], md["motion"], round(md["share"], 2)) for md in modes]
    cargo = [f"{md['frequency']:.2f} Hz ({md['label']}, cargo {md['shares'].get('cargo', 0.0):.2f})" for md in modes
             if md["shares"].get("cargo", 0.0) >= 0.1]
    why_frame = ("The box body and cargo (12.05 t) are one rigid body on four subframe mount pairs (two compliant "
                 "rubber mounts behind the cab, two shear plates at the drive axle; rates ESTIMATED, UNVERIFIED), the "
                 "subframe (0.9 t) bends with the frame. No mode below 30 Hz is dominated by the body's motion "
                 "on its mounts; modes with a cargo share >= 0.1 of their energy: "
                 + (", ".join(cargo) if cargo else "none") + ". The frame's own bending stiffness only "
                 "(subframe and body stiffness not added): a lower bound.")
    axle_note = ("Counted: the range is measured axle hop of heavy vehicles on the road [15]; those were air-sprung, "
                 "and a steel leaf adds its rate to the tyre's, so like-for-like the truck should sit at, not below, "
                 "the range.")
    # (label, motion, what, range, notes, counted)
    rows = [
        ("frame bending", None, "laden frame: first vertical bending", FRAME_BEND_RANGE, why_frame, False),
        ("frame torsion", None, "laden frame: first torsion", FRAME_TWIST_RANGE, why_frame, False),
        ("body", "z", "body (sprung mass) heave", BODY_RANGE, "", False),
        ("body", "pitch", "body (sprung mass) pitch", BODY_RANGE, "", False),
        ("body", "roll", "body roll", ROLL_RANGE,
         "The body rolls on a hinge at frame height on the centre line (truck_roll); its lateral and yaw freedom "
         "(truck_y, truck_yaw) rest on the tires' lateral springs.",
         False),
        ("axle front", None, "front axle hop", AXLE_RANGE, axle_note, True),
        ("axle rear", None, "rear axle hop", AXLE_RANGE, axle_note, True),
        ("cab", "z", "cab bounce", CAB_RANGE, _cab_note("bounce"), False),
        ("cab", "pitch", "cab pitch", CAB_RANGE, _cab_note("pitch"), False),
        ("cab", "roll", "cab roll", CAB_RANGE, _cab_note("roll"), False),
    ]
    out = []
    for label, motion, what, (lo, hi, src), notes, counted in rows:
        md = _first(modes, label, motion)
        name = f"{PARAMS}: {what}"
        if md is None:
            out.append(ctx.result(name, None, "", "", None,
                                  skip_reason=f"no mode labelled {label!r}{'/' + motion if motion else ''} below 30 Hz"))
            continue
        row = _counted if counted else _not_counted
        out.append(row(ctx, f"{name} = {md['frequency']:.2f} Hz", md["frequency"], lo, hi, src, "Hz",
                       details={"mode": md, "all_modes": table}, notes=notes))
    return out


def _cab_note(motion: str) -> str:
    """What suspension the cab has (:class:`~truckride.params.CabParams`)."""
    from truckride.params import load_params

    c = load_params(PARAMS).cab
    what = {"four_mount": "four vertical mounts only",
            "pivot": (f"a tilt cab: front pivot bushings ({c.mount_front_k:.3g} N/m), front torsion bar "
                      f"({c.front_roll_rate:.3g} N m/rad), rear springs/dampers; pitch is about the pivot line"),
            "four_point_arb": (f"four spring/damper units (front {c.mount_front_k:.3g}, rear {c.mount_rear_k:.3g} N/m a "
                               f"pair, {c.mount_track:g} m apart) and a front anti-roll bar ({c.front_roll_rate:.3g} "
                               f"N m/rad), the layout of [12]; rates ESTIMATED, UNVERIFIED")}[c.kind]
    return (f"Cab suspension kind {c.kind!r}: {what}. Roll rate {c.roll_rate:.3g} N m/rad about the "
            f"mount-plane hinge (springs and bar). No verified frequency range was found for cab {motion} "
            f"or any cab mode.")


# --------------------------------------------------------------------------------------------- drives
@functools.lru_cache(maxsize=4)
def road_drive(road: str, speed_kmh: float, duration: float, seed: int = SEED, linear_seat: bool = False) -> dict:
    """Seat a_w per axis, cab-floor z a_w, on-road SEAT, axle DLCs and the road's IRI of one drive (after the run-in);
    ``linear_seat``: the same truck with the seat's friction and end-stops taken out (the reference
    the seat hardware is measured against)."""
    import dataclasses

    from truckride.comfort import evaluate
    from truckride.params import load_params
    from truckride.truck.drive import drive_simulation, seat_report

    p = load_params(PARAMS)
    if linear_seat:
        p = p.replace(seat=dataclasses.replace(p.seat, friction_force=0.0, stop_rate=0.0))
    sim, profile = drive_simulation(p, road=road, speed_kmh=speed_kmh, duration=duration, seed=seed)
    iri = {side: golden_car_iri(profile.x, profile.track(side)) for side in ("left", "right")}
    sig = sim.run()
    run_in = min(RUN_IN, duration / 4)
    rep = seat_report(sig, run_in=run_in)
    ev = sig.after(run_in)
    floor = evaluate(ev["cab_floor_acc_z"], ev.fs, axis="z", location="seat").a_w  # Wk, as the seat's z
    dlc = {}
    for axle in ("front", "rear"):
        f = ev[f"tire_{axle}_L_force"] + ev[f"tire_{axle}_R_force"]
        dlc[axle] = float(np.std(f) / abs(np.mean(f)))
    a_w = {ax: float(rep[ax].a_w) for ax in "xyz"}
    return {"road": road, "speed_kmh": speed_kmh, "duration_s": duration, "seed": seed, "run_in_s": run_in,
            "a_w": a_w, "a_v": float(rep["a_v"]), "floor_z_a_w": float(floor),
            "seat_on_road": a_w["z"] / float(floor), "dlc": dlc,
            "iri": {**iri, "mean": 0.5 * (iri["left"] + iri["right"])},
            "seat_stick_fraction": float(np.mean(np.abs(ev["seat_vel"]) < STICK_SPEED)),
            "seat_travel_peak": float(np.abs(ev["seat_travel"]).max())}


def _duration(ctx) -> float:
    return 10.0 if ctx.quick else 20.0


@check("realism", "drives on ISO 8608 roads vs measured trucks (DLC, seat a_w, on-road SEAT)")
def drives_vs_measured(ctx):
    """DLC per axle, seat a_w per axis, lateral/vertical ratio and the on-road SEAT vs published figures."""
    out = []
    for road, v in ROADS:
        r = road_drive(road, v, _duration(ctx))
        tag = f"{PARAMS}, class {road} {v:g} km/h, seed {SEED}, {r['duration_s']:g} s"
        iri = r["iri"]["mean"]
        road_note = (f"The source names no ISO 8608 class or IRI; this road's IRI is {iri:.2f} m/km, {_iri_word(iri)} "
                     f"on the World Bank scale [17] (the mapping is ours, module docstring).")
        lo_all, hi_all, _src_all = DLC_ALL_SUSPENSIONS
        dlc_note = (f"Road roughness: IRI {iri:.2f} m/km (mean of the tracks, Golden Car [18]), "
                    f"{_iri_word(iri)} on the World Bank scale [17]. Like with like: the range is the steel-leaf "
                    f"vehicle's of [13], whose s.d. rose almost linearly with roughness (smooth pavements at the "
                    f"low end; the pavements' IRI is not stated, so where in the range this road belongs is not "
                    f"known — on a road this rough the low end would be suspect), not the {lo_all:g}–{hi_all:g} "
                    f"of [1], which pools steel, rubber and air suspensions and states no roughness or speed; "
                    f"[14] has steel-leaf loads rising with speed (up to 96 km/h) but gives no figure. "
                    f"DLC = std/mean of the axle's total tyre force (Cebon); leaf friction is modelled.")
        for axle in ("front", "rear"):
            out.append(_counted(ctx, f"{tag}: {axle} axle DLC", r["dlc"][axle], *DLC_RANGE, "-", details=r,
                                notes=dlc_note))
        out.append(_counted(ctx, f"{tag}: seat z a_w (Wk)", r["a_w"]["z"], *SEAT_Z_RANGE, "m/s²", details=r,
                            notes=road_note + " The range is for whole shifts of real driving (mixed roads)."))
        for ax, w in (("x", "Wd"), ("y", "Wd")):
            lo, hi = {"x": (0.21, 0.67), "y": (0.19, 0.72)}[ax]
            out.append(_not_counted(
                ctx, f"{tag}: seat {ax} a_w ({w})", r["a_w"][ax], lo, hi,
                "haul-truck drivers, Int. J. Ind. Ergon. 64 (2018) 188–198, Table 2 [6] — off-road mining trucks, "
                "not comparable to an ISO road", "m/s²", details=r,
                why="verified range, but off-road mining trucks: not comparable",
                notes="No verified per-axis x/y figure for on-road trucks was found. The truck's lateral and "
                      "yaw freedom rest on its tires' lateral springs; it drives straight ahead."))
        ratio_y, ratio_x = r["a_w"]["y"] / r["a_w"]["z"], r["a_w"]["x"] / r["a_w"]["z"]
        out.append(_counted(ctx, f"{tag}: seat lateral/vertical a_w ratio y/z", ratio_y, 0.0, 1.0,
                            "NIOSH (CDC Stacks 217143), bus/truck seat-suspension study, abstract [4]: field WBV "
                            "significantly greater in z than in x and y", "-", details=r,
                            notes="The verified source is qualitative only (z dominant), so the counted test is "
                                  "y/z < 1, a weak one; the quantitative row below is not counted."))
        out.append(_not_counted(ctx, f"{tag}: seat lateral/vertical a_w ratio y/z (quantitative)", ratio_y,
                                *LAT_RATIO_MAX, "-", details=r,
                                notes="Lateral excitation comes from left/right road incoherence: it rolls the body "
                                      "on its hinge at frame height and moves it on the tires' lateral springs "
                                      "(lateral and yaw freedom); the truck drives straight, so no cornering input."))
        out.append(_counted(ctx, f"{tag}: seat fore-aft/vertical a_w ratio x/z", ratio_x, 0.0, 1.0,
                            "NIOSH (CDC Stacks 217143), abstract [4]: z dominant over x and y", "-", details=r))
        lin = road_drive(road, v, _duration(ctx), linear_seat=True)["seat_on_road"]
        out.append(_counted(ctx, f"{tag}: on-road SEAT = seat z a_w / cab-floor z a_w", r["seat_on_road"],
                            *SEAT_RANGE, "-", details={**r, "seat_on_road_linear_seat": lin},
                            notes=_seat_note(r, lin)))
    return out


def _seat_note(r, linear: float) -> str:
    """What the on-road SEAT row's seat is, and by how much it misses the range (if it does)."""
    from truckride.params import load_params

    s = load_params(PARAMS).seat
    lo, hi, _ = SEAT_RANGE
    x = r["seat_on_road"]
    miss = (f" MISSES: {lo - x:.3f} below the range's low end ({100 * (lo - x) / lo:.1f} %)." if x < lo else
            f" MISSES: {x - hi:.3f} above the range's high end." if x > hi else "")
    return (f"Air-suspension seat with Coulomb friction {s.friction_force:g} N and end-stops at ±{1e3 * s.clearance:g} mm "
            f"(realistic.toml [seat], the rig's truck_air numbers, UNVERIFIED); stuck (slower than "
            f"{1e3 * STICK_SPEED:g} mm/s) {100 * r['seat_stick_fraction']:.0f} % of the time, peak travel "
            f"{1e3 * r['seat_travel_peak']:.1f} mm. The same truck with the linear seat (no friction, no "
            f"stops): {linear:.3f}.{miss}")


@check("realism", "vehicle seat on the EM3 rig (SEAT) vs measured truck seats")
def seat_rig_vs_measured(ctx):
    """SEAT of the realistic set's seat on the ISO 7096 EM3 input (lab), against on-road truck-seat SEAT."""
    from truckride.params import load_params
    from truckride.seat import seat_from_seat_params, seat_test

    dur = 20.0 if ctx.quick else 60.0
    res = seat_test(seat_from_seat_params(load_params(PARAMS).seat), "EM3", duration=dur, seed=SEED, sweep=False)
    seat = res.seat_values["seat_percent"] / 100.0
    lo, hi, _ = SEAT_RANGE
    sp = load_params(PARAMS).seat
    what = f"friction {sp.friction_force:g} N, ±{1e3 * sp.clearance:g} mm end-stops" if sp.friction_force else "linear"
    return [_not_counted(ctx, f"{PARAMS} seat ({what}) on EM3, {dur:g} s: SEAT", seat, lo, hi,
                         "SAE 2017-01-1836 on-road SEAT [2]; the EM3 lab input and its ISO 7096 limit differ from "
                         "on-road driving", "-", why="verified range, but on-road, not the EM3 lab input",
                         details={"seat_test": {k: v for k, v in res.to_dict().items()
                                                                         if k != "transmissibility"}},
                         notes="Not counted: the verified range is on-road, not EM3; ISO 7096's EM3 acceptance "
                               "limit was not seen (truckride.seat.iso7096 docstring).")]
