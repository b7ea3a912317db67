"""Pitch-plane truck with a flexible frame and a seated driver (thesis Figs. 2.1, 3.3).

Model
-----
* **Frame**: rigid bounce + pitch + ``n_modes`` flexible modes of the *loaded* free-free frame
  (bare beam + the lumped masses of the parameter set) from
  :func:`truckride.flex_chassis.assumed_modes`; ``w(x,t) = Σ W_n(x) q_n(t)`` (thesis eq. 3.9).
  Kelvin–Voigt structural damping gives the frame a damping matrix ``τ K`` (thesis eq. 2.38
  with ``τ = μ_I/E``).
* **Axles**: one unsprung mass per axle on its tires (spring + damper to the road input),
  hung from the frame at the axle station by the suspension (spring + linear damper; the damper
  may be replaced by a force input for nonlinear/semi-active dampers). Any number per unit; a
  bogie's two axles share one load-sharing spring (walking beam with its beam inertia, equaliser
  with its rocker condensed, connected air bags), air axles take their bags' slow-limit rate or,
  with ``air="zener"``, the pipe's Zener state (:mod:`truckride.modal.bogies`).
* **Trailers** (``VehicleParams.trailers``): each its own loaded free-free frame (rigid bounce,
  pitch and bending modes), pinned to the unit towing it at the kingpin by elimination of its
  bounce (the articulated pitch-plane vehicle of Cole & Cebon 1992; :mod:`truckride.modal.units`).
* **Cargo body** (when the parameter set has one, ``VehicleParams.body``): rigid bounce + pitch
  on its front (compliant) and rear (shear-plate) subframe mounts, carried fore-aft at the rear
  mounts (:func:`_add_cargo_body`); the subframe, a frame item, is in the frame modes.
* **Cab** (when the parameter set has one): rigid bounce + pitch on front and rear mounts, or
  (``CabParams.kind = "pivot"``) on front pivot bushings and rear springs, pitching about the
  pivot line (its hinge, :attr:`~truckride.params.CabParams.hinge_x`, carries it fore-aft).
* **Seat**: seat frame on the seat suspension, cushion on the seat frame, at the seat station on
  the cab floor (or on the frame, as in thesis Fig. 3.3, when there is no cab).
* **Driver**: the 7-DOF Patil model from :mod:`truckride.driver`, its contact element on the
  cushion.

Single-track: left and right road tracks equal, so no roll. Stations ``x`` are rearward from
the frame front (see :mod:`truckride.params.vehicle`); the rear road input is the front one
delayed by (x_rear − x_front)/V. The pitch coordinate is positive when the rear rises (front
down), which for a truck driving toward −x is ISO 8855's nose-down positive pitch.
The LTI model is about static equilibrium (gravity gives only the static deflections, see
:func:`static_deflections`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from truckride.errors import InputError
from truckride.modal.bogies import group_name
from truckride.modal.system import LinearModel, SystemBuilder
from truckride.params import GRAVITY, VehicleParams, load_params
from truckride.params.vehicle import LEAD_UNIT

__all__ = ["SeatedBody", "CarriedGeometry", "frame_beam", "frame_items", "frame_lumped", "frame_modes", "seated_driver", "build_pitch_plane",
           "static_deflections", "DEFAULT_N_MODES"]

DEFAULT_N_MODES = 3
SPEED_SERVO_TAU = 0.05  #: [s] time constant of the MuJoCo truck's speed servo (truckride.truck.builder)
FORE_AFT = ("held", "servo")
#: air axles: "slow" — the bags' slow-limit rate (bag + reservoir at one pressure); "zener" — with
#: the pipe's Zener branch as one internal state per axle (truckride.modal.bogies.with_air_zener)
AIR_MODELS = ("slow", "zener")

#: Heights of the driver segments' centres above the cushion top [m] (the MuJoCo truck's seated
#: pose, :data:`truckride.truck.driver.POSE`; tested equal).
DRIVER_HEIGHTS = {"pelvis": 0.10, "abdomen": 0.24, "diaphragm": 0.34, "thorax": 0.44, "torso": 0.56,
                  "back": 0.36, "head": 0.86}


@dataclass(frozen=True)
class CarriedGeometry:
    """Heights at which the MuJoCo truck carries the cab, seat and driver (builder geometry, not
    truck data: :mod:`truckride.truck.cab`; tested equal to the builder's constants).

    The cab pitches about a hinge in its mount plane, ``rail_height/2`` above the frame's neutral
    axis (the rail tops) at ``CabParams.hinge_x`` (the mounts' centre, or a tilt cab's pivot
    line); its centre of mass stands ``CabParams.z`` above the neutral axis.  The seat frame's centre is ``cab_floor_height + seat_height − 0.1`` above
    the mount plane, the cushion top 0.1 higher, the driver's segments :data:`DRIVER_HEIGHTS` above
    the cushion top.  Without a cab the seat stands on the rail top at the seat station.

    Attributes
    ----------
    cab_floor_height : float
        Cab floor above the mount plane [m].
    seat_height : float
        Cushion top above the floor [m].
    seat_frame_below_cushion : float
        Seat frame centre below the cushion top [m].
    driver_heights : dict
        Segment name -> height above the cushion top [m].
    """

    cab_floor_height: float = 0.45
    seat_height: float = 0.45
    seat_frame_below_cushion: float = 0.1
    driver_heights: dict = dataclasses.field(default_factory=lambda: dict(DRIVER_HEIGHTS))

    @property
    def cushion(self) -> float:
        """Cushion top above the mount plane (or rail top) [m]."""
        return self.cab_floor_height + self.seat_height


@dataclass(frozen=True)
class SeatedBody:
    """A linear multi-DOF body sitting on a base point (the driver on the cushion).

    ``M q̈ + C q̇ + K q = k_b z_base + c_b ż_base`` with ``K``, ``C`` including the contact
    elements to the base (the base is held fixed in ``K``, ``C``), and the contact rates
    ``k_b``, ``c_b`` per DOF. The reaction on the base follows by symmetry.

    Attributes
    ----------
    names : tuple of str
        Segment names (``pelvis``, ``torso``, ``head`` ...), used in output names ``driver_<name>``.
    M, C, K : ndarray (n, n)
        [kg], [N·s/m], [N/m].
    k_base, c_base : ndarray (n,)
        Contact stiffness [N/m] and damping [N·s/m] of each DOF to the base.
    """

    names: tuple[str, ...]
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    k_base: np.ndarray
    c_base: np.ndarray

    def __post_init__(self):
        n = len(self.names)
        for a in ("M", "C", "K"):
            if np.shape(getattr(self, a)) != (n, n):
                raise InputError(f"SeatedBody.{a} must be {n}x{n}, got shape {np.shape(getattr(self, a))}")
        for a in ("k_base", "c_base"):
            if np.shape(getattr(self, a)) != (n,):
                raise InputError(f"SeatedBody.{a} must have {n} entries, got shape {np.shape(getattr(self, a))}")

    @property
    def total_mass(self) -> float:
        return float(np.sum(self.M))


def seated_driver(params: VehicleParams) -> SeatedBody:
    """The 7-DOF Patil driver of ``params.driver`` as a :class:`SeatedBody`.

    Uses :func:`truckride.driver.patil_matrices`, which returns the mass, damping and stiffness
    matrices with the seat held fixed and the base-coupling vectors.
    """
    from truckride.driver import patil_matrices

    drv = params.driver.build()
    if params.driver.model == "occupant":
        from truckride.modal.occupant import occupant_plane

        return occupant_plane(drv)
    return _as_seated_body(patil_matrices(drv))


def _as_seated_body(pm):
    from truckride.modal.occupant import OccupantPlane

    if isinstance(pm, (SeatedBody, OccupantPlane)):
        return pm
    # truckride.driver.DriverMatrices: M, C, K, b_k, b_c, names
    return SeatedBody(tuple(pm.names), np.asarray(pm.M, float), np.asarray(pm.C, float), np.asarray(pm.K, float),
                      np.asarray(pm.b_k, float), np.asarray(pm.b_c, float))


def frame_beam(params: VehicleParams, *, rayleigh: bool = False, structural_damping: bool = True):
    """:class:`truckride.flex_chassis.BeamProperties` of the bare frame.

    ``rayleigh`` adds the rotary inertia ``ρA r²`` of the rail section (Rayleigh beam);
    the Kelvin–Voigt retardation time is ``τ = μ_I / E``.
    """
    from truckride.flex_chassis import BeamProperties

    f = params.frame
    rho_i = f.mass_per_length * f.radius_of_gyration**2 if rayleigh else 0.0
    tau = f.structural_damping / f.youngs_modulus if structural_damping else 0.0
    return BeamProperties(length=f.length, EI=f.EI, mass_per_length=f.mass_per_length,
                          rotary_inertia_per_length=rho_i, mu_I=tau)


def frame_lumped(params: VehicleParams, n_points: int = 8):
    """The parameter set's lumped masses as :class:`truckride.flex_chassis.LumpedMass` points, on
    the neutral axis (the earlier representation, kept for comparison; the model uses
    :func:`frame_items`).

    A mass with a ``length`` (a payload) is spread uniformly over its length by ``n_points``
    Gauss–Legendre points, with the rest of its pitch inertia (beyond the spread part m·l²/12)
    at its centre. Points only approximate a distributed load: each puts a kink in the modes
    (frequency error ~ n_points⁻², 0.05 % on mode 3 of the realistic frame at 8 points).
    """
    from truckride.flex_chassis import LumpedMass as BeamMass

    out = []
    xg, wg = np.polynomial.legendre.leggauss(n_points)
    for m in params.lumped:
        if m.length > 0:
            xs = m.x + 0.5 * m.length * xg
            for k, (xk, wk) in enumerate(zip(xs, wg, strict=True)):
                out.append(BeamMass(x=float(xk), mass=m.mass * wk / 2, name=f"{m.name}_{k}"))
            rest = m.pitch_inertia - m.mass * m.length**2 / 12.0
            if rest > 1e-9 * max(m.pitch_inertia, 1.0):
                out.append(BeamMass(x=m.x, mass=1e-9 * m.mass, inertia=rest, name=f"{m.name}_rot"))
        else:
            out.append(BeamMass(x=m.x, mass=m.mass, inertia=m.pitch_inertia, name=m.name))
    return out


def frame_items(params: VehicleParams, *, heights: bool = True):
    """The parameter set's lumped masses as the MuJoCo truck carries them, for the beam models.

    * A point item (``length = 0``) is a :class:`~truckride.flex_chassis.LumpedMass` at its
      station with rotary inertia ``J + m·z²`` about the frame's neutral axis: its centre of mass
      stands ``z`` above the axis, so when the frame turns by its slope ``w'`` under it (the
      frame's fore-aft position held) it moves fore-aft by ``z·w'`` — kinetic energy
      ½·(J + m·z²)·ẇ'² (parallel-axis theorem). The MuJoCo builder welds it to a frame segment at
      height z (:func:`truckride.truck.builder._add_lumped`), which is exactly this.
    * A spread item (a payload of length ``l``) is a :class:`~truckride.flex_chassis.DistributedMass`
      of ``μ = m/l`` with rotary inertia ``μ·z²`` per length over ``[x − l/2, x + l/2]``, plus a
      point inertia at its centre for its pitch inertia beyond the spread part, ``J − m·l²/12``
      (a tall load's m·h²/12): the builder cuts it into one rigid piece per segment it covers
      (each with its own m_p·l_p²/12, the rigid-segment form of the same uniform distribution)
      and puts that excess, whole, on the piece at the centre.

    ``heights=False``: every item on the neutral axis (z = 0), as the earlier model had it.
    """
    from truckride.flex_chassis import DistributedMass, LumpedMass

    out = []
    for m in params.lumped:
        zz = m.z**2 if heights else 0.0
        if m.length > 0:
            mu = m.mass / m.length
            out.append(DistributedMass(m.x - m.length / 2, m.x + m.length / 2, mu, mu * zz, name=m.name))
            rest = m.pitch_inertia - m.mass * m.length**2 / 12.0
            if rest > 1e-9 * max(m.pitch_inertia, 1.0):
                out.append(LumpedMass(x=m.x, mass=0.0, inertia=rest, name=f"{m.name}_rot"))
        else:
            out.append(LumpedMass(x=m.x, mass=m.mass, inertia=m.pitch_inertia + m.mass * zz, name=m.name))
    return out


def frame_modes(params: VehicleParams, n_modes: int = DEFAULT_N_MODES, *, n_basis: int | None = None,
                rayleigh: bool = False, structural_damping: bool = True, heights: bool = True):
    """Modes of the loaded frame (rigid bounce, pitch about the loaded CG, ``n_modes`` bending).

    ``heights``: items above the neutral axis carry their parallel-axis rotary inertia
    ``m·z²`` (:func:`frame_items`); ``False`` puts them on the axis.

    The printed frame pitch inertia of a parameter set (``frame.pitch_inertia``, thesis: 24 000
    kg·m²) replaces the uniform-beam value ``m L²/12`` in the rigid pitch modal mass only, as in
    the thesis' decoupled modal equations (3.12)–(3.15).

    Returns
    -------
    (Modes, BeamProperties)
    """
    from truckride.flex_chassis import assumed_modes

    if isinstance(n_modes, bool) or not isinstance(n_modes, int | np.integer) or n_modes < 0:
        raise InputError(f"number of flexible frame modes n must be an integer >= 0, got {n_modes!r}")
    beam = frame_beam(params, rayleigh=rayleigh, structural_damping=structural_damping)
    nb = n_basis if n_basis is not None else max(12, 2 * n_modes + 6)
    modes = assumed_modes(beam, frame_items(params, heights=heights), n_basis=nb, n_modes=int(n_modes))
    f = params.frame
    if f.pitch_inertia is not None:
        dJ = f.pitch_inertia - f.uniform_pitch_inertia
        mm = modes.modal_mass.copy()
        mm[1] += dJ
        if mm[1] <= 0:
            raise InputError(f"frame.pitch_inertia = {f.pitch_inertia:g} kg m^2 makes the loaded pitch inertia "
                             f"non-positive ({mm[1]:g}); allowed: > {-modes.modal_mass[1] + f.uniform_pitch_inertia:g}")
        modes = dataclasses.replace(modes, modal_mass=mm, modal_stiffness=mm * modes.omega**2,
                                    pitch_inertia=float(mm[1]))
    return modes, beam


def build_pitch_plane(
    params="realistic",
    n_modes: int = DEFAULT_N_MODES,
    *,
    structural_damping: bool = True,
    rayleigh: bool = False,
    driver: SeatedBody | bool | None = True,
    force_inputs: bool = True,
    frame_points: dict[str, float] | None = None,
    heights: bool = True,
    carried: bool = False,
    fore_aft: str = "held",
    geometry: CarriedGeometry | None = None,
    coupling="pin",
    air: str = "slow",
) -> LinearModel:
    """Assemble the pitch-plane truck as a named linear state-space model.

    The truck as the MuJoCo builder builds it takes both options ``heights=True, carried=True``
    (what :mod:`truckride.validate` compares):

    * ``heights`` (default on): the frame items' parallel-axis rotary inertia ``m·z²`` in the
      frame modes (:func:`frame_items`): the loaded frame's bending modes as built.
    * ``carried`` (default off): every body at the height the MuJoCo truck carries it — the cab
      pitching about its mount-plane hinge (rail top, at ``CabParams.hinge_x``) with its centre of mass
      ``CabParams.z`` above the frame axis, the seat and driver on the cab floor
      (:class:`CarriedGeometry`), the axles ``FrameParams.height_above_axles`` below the axis —
      moves fore-aft with the rotations of what carries it (fore-aft inertia,
      :meth:`SystemBuilder.carried_mass`), and every weight, including the frame items' and the
      spring loads at the axles, acts at its height (the ``−m g h`` geometric stiffness of a
      mass above its pivot). The truck's fore-aft position is held, as in the MuJoCo truck's
      linearisation (``truck_x`` fixed). Off, the model is the vertical-only one of thesis
      Figs. 2.1/3.3 (cab pitch inertia about its CG only), whose closed forms
      tests/modal/test_modal_pitch_plane.py checks.

    Parameters
    ----------
    params : VehicleParams or str
        Parameter object, built-in name or TOML path (:func:`truckride.params.load_params`).
    n_modes : int
        Flexible frame modes kept (>= 0; default 3).
    structural_damping : bool
        Include the frame's Kelvin–Voigt damping.
    rayleigh : bool
        Include the rotary inertia of the rails in the frame modes (Rayleigh beam).
    driver : True, False/None or SeatedBody
        ``True``: the 7-DOF Patil driver of ``params.driver``; ``False``/``None``: seat only, the
        driver's mass left out; or any :class:`SeatedBody`.
    force_inputs : bool
        Add one force input per suspension, ``<axle>_susp_force`` [N] (tension positive, the
        :mod:`truckride.damper` convention), for nonlinear / semi-active dampers.
    frame_points : dict, optional
        Extra named frame stations [m] whose acceleration is an output ``frame_<name>_acc``.
    heights : bool
        Frame items' ``m·z²`` in the frame modes (see above).
    carried : bool
        Cab, seat, driver and axles at their heights, gravity at every height (see above).
    fore_aft : {"held", "servo"}
        With ``carried``: ``"held"`` — the vehicle's fore-aft position fixed (the MuJoCo truck's
        linearisation, ``truck_x`` held); ``"servo"`` — a surge DOF ``surge`` carrying every mass,
        held to the set speed by a damper ``M_total/τ`` to the road (τ = :data:`SPEED_SERVO_TAU`):
        the MuJoCo truck driving (its ``drive_speed`` velocity servo on ``truck_x``), where the
        fore-aft inertia of the tall items is in part relieved by the truck's surge.
    geometry : CarriedGeometry, optional
        Builder heights of cab floor, seat and driver (default: the MuJoCo builder's).
    coupling : "pin" or float
        Trailers: ``"pin"`` (default) — the fifth wheel as a pin, the trailer's bounce eliminated
        (:func:`truckride.modal.units.add_couplings`); a rate [N/m] >= 0 — a vertical spring
        ``<trailer>_coupling`` between the frames instead (its soft limit: separate bodies).
    air : {"slow", "zener"}
        Air axles: ``"slow"`` (default) — the bags' slow-limit rate ``AxleParams.air_rate`` (bag
        and reservoir at one pressure); ``"zener"`` — plus the linearised pipe as one first-order
        state per axle (:func:`truckride.modal.bogies.with_air_zener`; the model then has no
        builder: no ``with_damping``).

    Returns
    -------
    LinearModel
        Inputs ``road_<axle>_z`` [m], ``road_<axle>_v`` [m/s] per axle (front first), then
        ``<axle>_susp_force`` [N]. Outputs (all accelerations [m/s²] unless noted):
        ``frame_<axle>_acc`` (frame over each axle), ``frame_mid_acc``, ``frame_seat_acc``
        (frame at the seat station), ``frame_cg_acc``, ``frame_pitch_acc`` [rad/s²],
        ``cab_floor_acc`` (cab at the seat station), ``seat_frame_acc``, ``seat_acc``
        (cushion top, what the driver sits on: the ISO 2631 seat-pan point), ``driver_<seg>_acc``,
        ``<axle>_susp_defl`` [m] (compression +), ``<axle>_susp_rate`` [m/s],
        ``<axle>_tire_force`` [N] (dynamic, compression +), ``<axle>_axle_acc``; with a cargo
        body ``cargo_acc`` (its centre of mass), ``cargo_pitch_acc`` [rad/s²] and
        ``cargo_mount<i>_defl`` [m] (mount pair i's compression +, front i = 0). A trailer ``t``
        adds ``t_frame_mid_acc``, ``t_frame_cg_acc``, ``t_frame_pitch_acc`` [rad/s²],
        ``t_coupling_acc`` (its frame at the kingpin), ``t_coupling_force`` [N] (the kingpin's
        load on the plate: the pin's multiplier, or the spring's force, with a coupling spring
        also ``t_coupling_defl`` [m]); ``frame_<axle>_acc`` is on the axle's
        own unit. A bogie ``<a1>_<a2>`` adds ``<a1>_<a2>_spring_defl`` [m], a walking beam's
        ``<a1>_<a2>_beam_pitch`` [rad] (rear up +), an equaliser's ``<a1>_<a2>_rocker_angle``
        [rad] and ``<axle>_leaf_defl`` [m]; its axles' ``<axle>_susp_defl`` is the damper's
        stroke. Static loads, the couplings' too: :func:`truckride.modal.units.static_loads`.

    Raises
    ------
    InputError
        Bad parameters, ``n_modes < 0``, a bad ``coupling`` or ``air``, ``carried`` with
        trailers (not modelled: the trailer's fore-aft carriage through the fifth wheel).
    """
    from truckride._validate import choice
    from truckride.modal.bogies import add_axles
    from truckride.modal.units import add_couplings

    p = load_params(params)
    choice("air", air, AIR_MODELS)
    if carried and p.trailers:
        raise InputError("carried=True is built for a single unit; a trailer's fore-aft carriage through the "
                         "fifth wheel is not modelled: use carried=False for an articulated vehicle")
    if air == "zener" and not force_inputs:
        raise InputError("air='zener' puts its Zener branch on the suspension force inputs: needs force_inputs=True")
    mode_options = dict(rayleigh=rayleigh, structural_damping=structural_damping, heights=heights)
    geo = geometry or CarriedGeometry()
    body = seated_driver(p) if driver is True else (driver or None)
    if body is not None:
        body = _as_seated_body(body)
    L = p.frame.length
    sb = SystemBuilder()
    lead = _unit_frame(sb, p, LEAD_UNIT, n_modes, mode_options)
    modes, sl = lead.modes, lead.dofs
    nf = sl.stop
    frame_pt, frame_slope = lead.pt, lead.slope

    choice("fore_aft", fore_aft, FORE_AFT)
    surge = None
    if carried and fore_aft == "servo":
        sb.add_body(["surge"], [[p.frame.mass]])  # the frame's own mass; every other mass adds its own
        surge = sb.unit("surge")
        _item_surge(sb, p, frame_slope, heights)
    if carried and heights:
        # weight of the frame items at their heights (their m z² inertia is in the frame modes)
        _item_gravity(sb, p, frame_slope)

    rigid = [("frame_bounce", 1.0)]
    # the trailers' frames, each pinned to the unit towing it (truckride.modal.units)
    frames = {LEAD_UNIT: lead}
    for t in p.trailers:
        frames[t.name] = _unit_frame(sb, p, t.name, n_modes, mode_options)
        rigid.append((frames[t.name].bounce, 1.0))
    # axles: single, bogies, air (truckride.modal.bogies)
    group_outputs = add_axles(sb, p, frames, rigid, force_inputs=force_inputs)
    couplings = add_couplings(sb, p, frames, coupling)
    if carried:
        # axles hang height_above_axles below the frame axis on their segment (fore-aft with the
        # frame slope); the spring load W the axle seat carries acts there too, upward: net
        # potential −W·h_a·cos θ with the axle's own weight (tire force W + m_u g up, weight down)
        h_a = p.frame.height_above_axles
        dm = body.total_mass if body is not None else 0.0
        if p.bogies:  # a bogie's load splits by its shares (the rigid statics of the MuJoCo preloads)
            from truckride.params.statics import static_solution

            spring_loads = static_solution(p, dm).axle_loads
        else:
            spring_loads = _static_spring_loads(p, dm)
        for a, W in zip(p.axles, spring_loads, strict=True):
            sb.carried_mass(a.unsprung_mass, [(frame_slope(a.x), -h_a)], surge)
            r = sb.pad(frame_slope(a.x))
            # carried_mass added +m_u g h_a r rᵀ (weight below the pivot); the tire's upward
            # W + m_u g at the same point adds −(W + m_u g) h_a r rᵀ
            sb.add_stiffness(-(W + a.unsprung_mass * GRAVITY) * h_a * np.outer(r, r))
    h_top = p.frame.rail_height / 2
    if p.body is not None:
        _add_cargo_body(sb, p.body, frame_pt, frame_slope, h_top, carried, surge, rigid)
    # cab
    if p.cab is not None:
        c = p.cab
        sb.add_body(["cab_bounce", "cab_pitch"], np.diag([c.mass, c.pitch_inertia]))
        rigid.append(("cab_bounce", 1.0))
        x_m = c.hinge_x  # the mounts' centre, or the pivot line of a tilt cab (kind "pivot")
        if carried:
            # MuJoCo: cab hinge in the mount plane (rail top) at x_m, on the frame segment
            # there; the cab's centre of mass c.z − h_top above the hinge
            carried = [(frame_slope(x_m), h_top), (sb.unit("cab_pitch"), c.z - h_top)]
            sb.carried_mass(c.mass, carried, surge)

        def cab_pt(x):
            return sb.unit("cab_bounce") + (x - c.x) * sb.unit("cab_pitch")

        # front mounts, or the pivot bushings (stiff: the cab then pitches about the pivot line);
        # anti-roll bars act in roll only, out of this plane
        front = "cab_pivot" if c.kind == "pivot" else "cab_mount_front"
        sb.spring(front, cab_pt(c.mount_front_x), frame_pt(c.mount_front_x), c.mount_front_k, c.mount_front_c)
        sb.spring("cab_mount_rear", cab_pt(c.mount_rear_x), frame_pt(c.mount_rear_x), c.mount_rear_k, c.mount_rear_c)
        floor = cab_pt(p.seat.x)
    else:
        floor = frame_pt(p.seat.x)
    # seat
    s = p.seat
    sb.add_body(["seat_frame"], [[s.mass]])
    sb.add_body(["cushion"], [[s.cushion_mass]])
    rigid += [("seat_frame", 1.0), ("cushion", 1.0)]
    sb.spring("seat_suspension", sb.unit("seat_frame"), floor, s.suspension_k, s.suspension_c)
    sb.spring("seat_cushion", sb.unit("cushion"), sb.unit("seat_frame"), s.cushion_k, s.cushion_c)

    def seat_levers(h):
        """Levers of a body ``h`` above the cab's mount plane (or the rail top without a cab)."""
        if p.cab is not None:
            return [(frame_slope(x_m), h_top), (sb.unit("cab_pitch"), h)]
        return [(frame_slope(s.x), h_top + h)]

    if carried:
        sb.carried_mass(s.mass, seat_levers(geo.cushion - geo.seat_frame_below_cushion), surge)
        sb.carried_mass(s.cushion_mass, seat_levers(geo.cushion), surge)
    # driver
    seg_names = []
    occ_outputs = []
    if body is not None and not isinstance(body, SeatedBody):  # the multibody occupant
        from truckride.modal.occupant import add_occupant

        occ_outputs, occ_rigid = add_occupant(sb, body, cushion=sb.unit("cushion"), seat_frame=sb.unit("seat_frame"),
                                              floor=floor, carried=carried, seat_levers=seat_levers, surge=surge,
                                              height=geo.cushion)
        rigid += occ_rigid
    elif body is not None:
        seg_names = [f"driver_{n}" for n in body.names]
        ds = sb.add_body(seg_names, body.M, body.K, body.C)
        cush = sb.dofs.index("cushion")
        # contact: K_dd already holds k_b on the diagonal; add coupling and the base reaction
        sb.add_coupling(*_base_coupling(sb.n, ds, cush, body))
        rigid += [(n, 1.0) for n in seg_names]
        if carried:
            masses = body.M.sum(axis=1)  # each segment's mass (M is diagonal for Patil)
            for name, mk in zip(body.names, masses, strict=True):
                if name not in geo.driver_heights:
                    raise InputError(f"no seated height for driver segment {name!r}; give it in "
                                     f"CarriedGeometry.driver_heights (known: {', '.join(geo.driver_heights)})")
                sb.carried_mass(float(mk), seat_levers(geo.cushion + geo.driver_heights[name]), surge)
    if surge is not None:
        m_all = float(sb.pad(surge) @ _assembled_mass(sb) @ sb.pad(surge))
        e = sb.pad(surge)
        sb.add_coupling(np.zeros((sb.n, sb.n)), m_all / SPEED_SERVO_TAU * np.outer(e, e))
    # outputs
    for a in p.axles:
        sb.output(f"frame_{a.name}_acc", "acc", frames[a.unit].pt(a.x), unit="m/s^2")
    sb.output("frame_mid_acc", "acc", frame_pt(L / 2), unit="m/s^2")
    sb.output("frame_seat_acc", "acc", frame_pt(p.seat.x), unit="m/s^2")
    for name, x in (frame_points or {}).items():
        # a point named "<trailer>_..." lies on that trailer's frame, any other on the lead frame
        unit = next((t.name for t in p.trailers if name.startswith(f"{t.name}_")), None)
        if unit is not None:
            fr = frames[unit]
            if not fr.x0 - 1e-9 <= x <= fr.x0 + fr.length + 1e-9:
                raise InputError(f"frame point {name!r} at x = {x:g} m is off the {unit} frame; allowed: "
                                 f"[{fr.x0:g}, {fr.x0 + fr.length:g}] m")
            sb.output(f"frame_{name}_acc", "acc", fr.pt(x), unit="m/s^2")
            continue
        if not 0 <= x <= L:
            raise InputError(f"frame point {name!r} at x = {x:g} m is off the frame; allowed: [0, {L:g}] m")
        sb.output(f"frame_{name}_acc", "acc", frame_pt(x), unit="m/s^2")
    sb.output("frame_cg_acc", "acc", sb.pad(sb.unit("frame_bounce")[:nf]), unit="m/s^2")
    sb.output("frame_pitch_acc", "acc", sb.pad(sb.unit("frame_pitch")[:nf]), unit="rad/s^2")
    for t in p.trailers:
        fr = frames[t.name]
        x_mid = fr.x0 + fr.length / 2
        sb.output(f"{t.name}_frame_mid_acc", "acc", fr.pt(x_mid), unit="m/s^2")
        sb.output(f"{t.name}_frame_cg_acc", "acc", sb.unit(fr.bounce), unit="m/s^2")
        sb.output(f"{t.name}_frame_pitch_acc", "acc", sb.unit(f"{fr.prefix}frame_pitch"), unit="rad/s^2")
        sb.output(f"{t.name}_coupling_acc", "acc", fr.pt(t.coupling.x), unit="m/s^2")
        if couplings[t.name] == "pin":
            sb.output(f"{t.name}_coupling_force", "constraint", f"{t.name}_coupling", unit="N")
        else:
            sb.output(f"{t.name}_coupling_defl", "deflection", f"{t.name}_coupling", unit="m")
            sb.output(f"{t.name}_coupling_force", "force", f"{t.name}_coupling", unit="N")
    if p.body is not None:
        sb.output("cargo_acc", "acc", sb.unit("cargo_bounce"), unit="m/s^2")
        sb.output("cargo_pitch_acc", "acc", sb.unit("cargo_pitch"), unit="rad/s^2")
        for i in range(len(p.body.mount_x)):
            sb.output(f"cargo_mount{i}_defl", "deflection", f"cargo_mount{i}", unit="m")
    if p.cab is not None:
        sb.output("cab_floor_acc", "acc", floor, unit="m/s^2")
        sb.output("cab_pitch_acc", "acc", sb.unit("cab_pitch"), unit="rad/s^2")
    sb.output("seat_frame_acc", "acc", sb.unit("seat_frame"), unit="m/s^2")
    sb.output("seat_acc", "acc", sb.unit("cushion"), unit="m/s^2")
    for n in seg_names:
        sb.output(f"{n}_acc", "acc", sb.unit(n), unit="m/s^2")
    for n, vec in occ_outputs:
        sb.output(f"{n}_acc", "acc", sb.pad(vec), unit="m/s^2")
    for a in p.axles:
        sb.output(f"{a.name}_axle_acc", "acc", sb.unit(f"{a.name}_axle"), unit="m/s^2")
        sb.output(f"{a.name}_susp_defl", "deflection", f"{a.name}_susp", unit="m")
        sb.output(f"{a.name}_susp_rate", "rate", f"{a.name}_susp", unit="m/s")
        sb.output(f"{a.name}_tire_force", "force", f"{a.name}_tire", unit="N")
    sb.output("seat_susp_defl", "deflection", "seat_suspension", unit="m")
    for name, kind, arg, unit in group_outputs:
        sb.output(name, kind, arg, unit=unit)
    r = np.zeros(sb.n)
    for name, val in rigid:
        r[sb.dofs.index(name)] = val
    r_full = r
    if sb.constraints:  # over the kept coordinates (r satisfies the pins: every unit rises by 1)
        r = r[sb.reduction()[1]]
    meta = {
        "model": "pitch_plane", "params": p.name, "n_modes": int(n_modes),
        "structural_damping": bool(structural_damping), "rayleigh": bool(rayleigh),
        "axle_x": [a.x for a in p.axles], "axles": [a.name for a in p.axles],
        "frame_frequencies_hz": [float(v) for v in modes.frequencies], "rigid_translation": r.tolist(),
        "driver_segments": list(seg_names) + [n for n, _ in occ_outputs], "has_cab": p.cab is not None, "has_body": p.body is not None,
        "heights": bool(heights),
        "carried": bool(carried),
    }
    if p.trailers or p.bogies or any(a.is_air for a in p.axles):
        meta.update({
            "units": list(p.unit_names), "axle_units": [a.unit for a in p.axles],
            "unit_frame_frequencies_hz": {u: [float(v) for v in fr.modes.frequencies] for u, fr in frames.items()},
            "bogies": [{"name": group_name(b), "kind": b.kind, "axles": list(b.axles)} for b in p.bogies],
            "couplings": couplings, "air": air,
        })
    if sb.constraints:
        meta["rigid_translation_full"] = r_full.tolist()  # over every DOF, eliminated ones too
    from truckride.params.statics import axle_cams

    cams = axle_cams(p, body.total_mass if body is not None else 0.0)
    meta["tandem_cams"] = cams  # the tires' enveloping filter (None: point followers)
    model = sb.build(meta)
    model.meta["params_object"] = p
    if air == "zener":
        from truckride.modal.bogies import with_air_zener

        model = with_air_zener(model)
    return model


def _unit_frame(sb: SystemBuilder, p: VehicleParams, unit: str, n_modes: int, mode_options: dict):
    """One unit's loaded frame modes (:func:`frame_modes` of its :func:`~truckride.modal.units.unit_view`)
    added to ``sb`` (:func:`~truckride.modal.units.add_unit_frame`)."""
    from truckride.modal.units import add_unit_frame, unit_view

    view, x0 = unit_view(p, unit)
    modes, beam = frame_modes(view, n_modes, **mode_options)
    return add_unit_frame(sb, unit, x0, view.frame.length, modes, beam)


def _add_cargo_body(sb: SystemBuilder, b, frame_pt, frame_slope, h_top: float, carried: bool, surge, rigid,
                    prefix: str = "") -> None:
    """The cargo body on its subframe mounts (:class:`~truckride.params.BodyParams`), as the MuJoCo
    builder makes it (:func:`truckride.truck.subsystems.payload.build_cargo_body`).

    DOFs ``cargo_bounce`` (vertical displacement of its centre of mass [m]) and ``cargo_pitch``
    [rad] (rear up positive, as the frame's); mass ``m`` and pitch inertia ``J`` about the centre
    of mass.  One spring per mount pair, ``cargo_mount<i>`` (front i = 0), between the body point
    ``z_b + (x − x_b) θ_b`` and the frame at the mount station (rate and damping of the pair).
    With ``carried``: MuJoCo carries the body fore-aft at its pivot, the rearmost (shear-plate)
    mount on the rail top, so its centre of mass moves fore-aft by
    ``u = h_top w'(x_r) + (z − h_top) θ_b`` (:meth:`SystemBuilder.carried_mass`: the fore-aft
    inertia ``m u uᵀ`` and the weight at height ``−m g Σ h r rᵀ``), as the cab about its hinge.
    """
    sb.add_body([f"{prefix}cargo_bounce", f"{prefix}cargo_pitch"], np.diag([b.mass, b.pitch_inertia]))
    rigid.append((f"{prefix}cargo_bounce", 1.0))
    if carried:
        sb.carried_mass(b.mass, [(frame_slope(b.pivot_x), h_top), (sb.unit(f"{prefix}cargo_pitch"), b.z - h_top)],
                        surge)

    def body_pt(x):
        return sb.unit(f"{prefix}cargo_bounce") + (x - b.x) * sb.unit(f"{prefix}cargo_pitch")

    for i, (xm, k, c) in enumerate(zip(b.mount_x, b.mount_k, b.mount_c, strict=True)):
        sb.spring(f"{prefix}cargo_mount{i}", body_pt(xm), frame_pt(xm), k, c)


def _item_gravity(sb: SystemBuilder, p: VehicleParams, frame_slope) -> None:
    """``K −= m g z w'(x) w'(x)ᵀ`` for every frame item at height z (a spread item by 16
    Gauss points over its length: the integrand is a product of slopes, smooth)."""
    xg, wg = np.polynomial.legendre.leggauss(16)
    for m in p.lumped:
        if m.z == 0.0:
            continue
        if m.length > 0:
            for xk, wk in zip(m.x + 0.5 * m.length * xg, wg, strict=True):
                r = frame_slope(float(xk))
                sb.add_stiffness(-GRAVITY * m.mass * wk / 2 * m.z * np.outer(sb.pad(r), sb.pad(r)))
        else:
            r = sb.pad(frame_slope(m.x))
            sb.add_stiffness(-GRAVITY * m.mass * m.z * np.outer(r, r))


def _assembled_mass(sb: SystemBuilder) -> np.ndarray:
    M = np.zeros((sb.n, sb.n))
    for sl_, m in sb._M_blocks:
        M[sl_, sl_] += m
    return M


def _item_surge(sb: SystemBuilder, p: VehicleParams, frame_slope, heights: bool) -> None:
    """Frame items on the surge DOF: their mass moves with it, and (at height z) their fore-aft
    ``z w'`` couples it to the frame (``M[surge, q] += m z w'``; their ``m z²`` is in the modes)."""
    e = sb.unit("surge")
    M = np.zeros((sb.n, sb.n))
    xg, wg = np.polynomial.legendre.leggauss(16)
    for m in p.lumped:
        M += m.mass * np.outer(e, e)
        if not heights or m.z == 0.0:
            continue
        pts = ([(float(x), m.mass * w / 2) for x, w in zip(m.x + 0.5 * m.length * xg, wg, strict=True)]
               if m.length > 0 else [(m.x, m.mass)])
        for x, mk in pts:
            r = sb.pad(frame_slope(x))
            M += mk * m.z * (np.outer(e, r) + np.outer(r, e))
    sb.add_mass(M)


def _static_spring_loads(p: VehicleParams, dm: float) -> np.ndarray:
    """Static loads [N] on the axles' springs, the sprung body taken rigid (two axles: statics;
    more: the rigid body on the axles' series spring–tire rates, as the MuJoCo builder's
    preload estimate)."""
    items = [(p.frame.mass, p.frame.length / 2)] + [(lm.mass, lm.x) for lm in p.lumped]
    if p.body is not None:
        items.append((p.body.mass, p.body.x))
    if p.cab is not None:
        items.append((p.cab.mass, p.cab.x))
    items.append((p.seat.mass + p.seat.cushion_mass + dm, p.seat.x))
    M = sum(m for m, _ in items)
    xg = sum(m * x for m, x in items) / M
    xs = np.array([a.x for a in p.axles])
    k = np.array([1.0 / (1.0 / a.suspension.spring_rate + 1.0 / a.tire.axle_stiffness) for a in p.axles])
    A = np.array([[k.sum(), (k * (xs - xg)).sum()], [(k * (xs - xg)).sum(), (k * (xs - xg) ** 2).sum()]])
    z, th = np.linalg.solve(A, [GRAVITY * M, 0.0])
    return k * (z + th * (xs - xg))


def _base_coupling(n, ds: slice, base: int, body: SeatedBody):
    """Full-size K, C additions coupling a SeatedBody's DOFs ``ds`` to the base DOF."""
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    idx = np.arange(ds.start, ds.stop)
    K[idx, base] -= body.k_base
    K[base, idx] -= body.k_base
    K[base, base] += body.k_base.sum()
    C[idx, base] -= body.c_base
    C[base, idx] -= body.c_base
    C[base, base] += body.c_base.sum()
    return K, C


def static_deflections(model: LinearModel, g: float = GRAVITY) -> dict[str, float]:
    """Every output at static equilibrium under gravity, ``K q = −g M r``.

    The LTI model is written about static equilibrium; this is the equilibrium itself. With the
    output sign conventions, suspension deflections are static *compressions* [m] (positive)
    and tire forces the static wheel loads [N] (positive); displacements are sag [m] (negative).
    """
    return model.static_response(model.gravity_load(g))
