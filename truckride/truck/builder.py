"""Compose the MuJoCo truck from typed parameters with ``mujoco.MjSpec``.

:func:`build_truck_spec` is a short composition of the subsystem builders of
:mod:`truckride.truck.subsystems` (frame, payload, axles and leaves, tires, cab, seat, driver,
sensors: one template each, numbers from the parameters); this module states the axes and the
topology they build together, and collects what they return in a :class:`TruckSpec`.

Axes and signs (ISO 8855 / ISO 2631-1, stated once here for the truck): x forward, y left, z up;
rotations positive about +x (roll: left side up), +y (pitch: nose down), SI units.  Stations ``s``
of :mod:`truckride.params` (rearward from the frame front) sit at x = −s from the frame's front
end; the front end starts at world x = ``x_start``.

Topology (a kinematic tree; parents first)::

    world
    └ frame_seg00  joints truck_x (slide, driven at the set speed), truck_z (slide),
      │            truck_pitch (hinge y), truck_roll (hinge x) — the floating base; with
      │            lateral freedom (tires with a lateral stiffness) also truck_y (slide y),
      │            truck_yaw (hinge z), the axles' roll hinges at their roll centres and
      │            tire_<axle>_<side>_fy lateral tire springs on the contact sites
      ├ frame_seg01 … (bend + twist hinges, :mod:`truckride.flex_chassis.mjcf_frame`)
      ├ lumped_<name>[_seg<i>]   welded masses (engine, tanks, payload spread over segments)
      ├ cargo_body   (a set with ``[body]``) joints cargo_z, cargo_pitch, cargo_roll at the rearmost
      │              (shear-plate) mount pair on the rail top; cargo_mount<i>_{L,R} tendons
      ├ axle_<name>   joints axle_<name>_z (slide), axle_<name>_roll (hinge x), under the
      │               segment holding the axle station; leaf_<name>_{L,R} fixed tendons
      │               carry the leaf rate, damper and inter-leaf friction between the axle seat
      │               and the frame at the leaf's eye and shackle; tire_<name>_{L,R}
      │               road-follower actuators on the hub sites (and, with tire_fx,
      │               tire_<name>_{L,R}_fx motors on the hubs: the normal force on the
      │               effective slope)
      └ cab           joints cab_z, cab_pitch, cab_roll on the segment holding the mounts'
        │             centre (a pivot cab: on its pivot line); cab_mount_{front,rear}_{L,R}
        │             fixed tendons (pivot: cab_pivot and cab_mount_rear_{L,R}); with an
        │             anti-roll bar (pivot, four_point_arb) cab_arb_front
        └ seat → seat_cushion  (slide joints with the seat suspension and cushion; friction
                                loss on seat_z, end-stop tendons stop_seat_*)
    rolling_frame   (rolling, with tire_fx and a driven axle) slide rolling_frame_x at the set
    │               speed: the road's frame for the longitudinal slip
    └ tire_slip_<axle>_<side>  slide tire_slip_<axle>_<side>_x, damping C_κ/V: the driven tires'
                    contact patches; tire_<axle>_<side>_fxs carcass springs from the contact sites

Each fixed tendon is a relative vertical displacement, e.g.
``leaf_front_L = axle_front_z + (s/2)·axle_front_roll − ½(Δz_eye + Δz_shackle)`` (axle seat up
relative to the frame line between the leaf's eye and shackle = spring compression, positive;
Δz the frame points' displacement relative to the axle's segment through the bend and twist
hinges between them, :func:`~truckride.flex_chassis.mjcf_frame.relative_vertical_coefs`), so the
leaf loads the frame at its eye and shackle; ``cab_mount_front_L = cab_z + Δs·cab_pitch +
(s/2)·cab_roll − Δz_mount`` (cab up relative to the frame at the mount = extension, positive).  Spring preloads (``springlength``/``springref``) are set
from a rigid-body static load estimate so that the drawn geometry is close to static
equilibrium; :func:`truckride.truck.equilibrium.solve_equilibrium` then finds it exactly.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from truckride.params.statics import static_axle_loads, static_solution, total_mass
from truckride.params.vehicle import GRAVITY, LEAD_UNIT
from truckride.truck.assets import load_base_spec
from truckride.truck.options import BuildOptions, tire_fx_on
from truckride.truck.subsystems.axles import add_leaf, build_axle
from truckride.truck.subsystems.bogies import BOGIE_BUILDERS, equaliser_leaf_length
from truckride.truck.subsystems.cab import build_cab
from truckride.truck.subsystems.common import SIDES
from truckride.truck.subsystems.driver import add_driver, carried_masses, driver_model
from truckride.truck.subsystems.frame import add_mid_frame_imu, add_speed_servo, build_frame
from truckride.truck.subsystems.payload import build_cargo_body, build_payload
from truckride.truck.subsystems.seat import build_seat
from truckride.truck.subsystems.sensors import add_sensors
from truckride.truck.subsystems.stops import add_leaf_stops, add_seat_stops
from truckride.truck.subsystems.tires import (
    TIRE_FORCE_MAX,
    add_tire,
    add_tire_fx,
    add_tire_lateral,
    add_tire_slip,
)
from truckride.truck.subsystems.trailer import build_trailer

__all__ = ["SIDES", "TIRE_FORCE_MAX", "TruckSpec", "build_truck_spec", "static_axle_loads", "corner_names"]


def suspension_builder(axle):
    """The corner builder of the axle's springs: :func:`~truckride.truck.subsystems.axles.add_leaf`
    for a steel leaf, :func:`~truckride.truck.subsystems.air.add_air_spring` for an air-sprung axle
    (``AxleParams.air_spring``); both ``(spec, axle build, frame build, options, side, sign) ->
    LeafBuild``."""
    if getattr(axle, "is_air", False):
        from truckride.truck.subsystems.air import add_air_spring

        return add_air_spring
    return add_leaf


def bogie_member(params, axle, options):
    """The axle and the build options as its linkage builds it: ``(axle, options)``.

    A bogie's axles are located in wind-up by the beam or their torque rods, an air axle by its
    trailing arms, not by leaves: they are built with the plain ``tendon`` leaf (no wind-up dof,
    whatever ``BuildOptions.leaf_model``); an equaliser's member also gets the leaf length that puts
    its inner eye on the rocker's end (:func:`~truckride.truck.subsystems.bogies.equaliser_leaf_length`).
    A single steel axle is returned with the options unchanged."""
    b = params.bogie_of(axle.name) if params.bogies else None
    if b is None and not axle.is_air:
        return axle, options
    member = dataclasses.replace(options, leaf_model="tendon")
    if b is None or b.kind != "equaliser":
        return axle, member
    return dataclasses.replace(axle, suspension=dataclasses.replace(
        axle.suspension, leaf_length=equaliser_leaf_length(b))), member


#: geoms a lean build keeps (BuildOptions.visual False): the road the tires read, its verge
ROAD_GEOMS = ("road", "road_verge")


def corner_names(params) -> list[str]:
    """``<axle>_<side>`` for every suspension corner, front to rear, left before right."""
    return [f"{a.name}_{s}" for a in params.axles for s, _ in SIDES]


@dataclass
class TruckSpec:
    """The uncompiled truck and what the builder decided (names, preloads, geometry).

    Attributes
    ----------
    spec : mujoco.MjSpec
    params : truckride.params.VehicleParams
    options : BuildOptions
    edges : ndarray
        Frame segment boundary stations [m].
    corners : list of str
        ``<axle>_<side>`` front to rear.
    tire_free_radius : dict
        Unloaded tire radius per corner [m] (loaded radius + static load / rate).
    static_loads : dict
        Estimated static axle loads on the springs [N] by axle name.
    sensor_sites : list of str
        Accelerometer sites (each gives sensors ``<site>_acc``).
    driver : object or None
        The seated :class:`truckride.driver.PatilDriver` (or None).
    bend_joints, twist_joints : list of str
        The frame hinges, front to rear.
    leaf_rate, leaf_rest : dict
        Vertical rate [N/m] and rest length of the vertical leaf tendon [m] per corner (the leaf
        force is k (δ − rest) for either leaf model: for ``sae3`` by eq. (1) of
        :mod:`truckride.truck.leaf_sae`, ψ_A − ψ_B = 2 δ / l).
    frames : dict
        Per unit name (``"lead"``, the trailers') its :class:`~truckride.truck.subsystems.frame.FrameBuild`.
    bogies : list
        The :class:`~truckride.truck.subsystems.bogies.BogieBuild` of each bogie.
    coupling_loads : dict
        Estimated static kingpin load [N] by trailer name (the plate springs' preloads).
    leaf_joints : dict
        ``sae3`` only: per corner the joint rate ``k_theta`` [N·m/rad], ``link`` length l [m]
        and the joint tendons' ``rest`` angles (ψ_A, ψ_B) [rad].
    """

    spec: object
    params: object
    options: BuildOptions
    edges: np.ndarray
    corners: list
    tire_free_radius: dict
    static_loads: dict
    sensor_sites: list = field(default_factory=list)
    driver: object = None
    bend_joints: list = field(default_factory=list)
    twist_joints: list = field(default_factory=list)
    leaf_rate: dict = field(default_factory=dict)
    leaf_rest: dict = field(default_factory=dict)
    leaf_joints: dict = field(default_factory=dict)
    frames: dict = field(default_factory=dict)
    bogies: list = field(default_factory=list)
    coupling_loads: dict = field(default_factory=dict)

    def compile(self):
        """``spec.compile()``: a :class:`mujoco.MjModel`."""
        return self.spec.compile()


def _set_options(spec, opt: BuildOptions) -> None:
    """Step, integrator and solver of the build (the rest of ``<option>`` is ``truck_base.xml``'s)."""
    import mujoco

    spec.option.timestep = opt.step
    spec.option.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{opt.integrator.upper()}")
    spec.option.solver = getattr(mujoco.mjtSolver, f"mjSOL_{opt.solver.upper()}")


def build_truck_spec(params, options: BuildOptions | None = None, *, x_start: float = 0.0,
                     road=None, driver: bool = True, speed: float | None = None) -> TruckSpec:
    """Build the MjSpec of the truck described by ``params``.

    Parameters
    ----------
    params : truckride.params.VehicleParams
    options : BuildOptions, optional
    x_start : float
        World x of the frame's front end at t = 0 [m].
    road : truckride.terrain.HeightField, optional
        Heightfield added as asset and geom ``road`` (the road followers need one to run).
    driver : bool
        Seat the 7-DOF driver (needs :mod:`truckride.driver`).
    speed : float, optional
        Forward speed of the drive [m/s]: with lateral freedom and the tires' cornering stiffness,
        their contact patches slip against C_α / V (:func:`~truckride.truck.subsystems.tires.add_tire_lateral`),
        and with ``tire_fx`` a driven axle's tires slip fore-aft against C_κ / V
        (:func:`~truckride.truck.subsystems.tires.add_tire_slip`); None (the static truck): standing
        tires, no longitudinal slip.

    Returns
    -------
    TruckSpec

    The subsystems are added in a fixed order (frame, payload, then per axle the axle and per
    side its leaf and tire, mid-frame IMU, cab, seat, driver, stops, speed servo, sensors): MuJoCo
    numbers objects in that order, and the committed ``assets/truck_mjcf/truck.xml`` and the
    engines' cached indices (tire actuators interleaved with the dampers) depend on it.
    """
    opt = options or BuildOptions()
    p = params
    spec = load_base_spec()
    spec.modelname = f"truckride_truck_{p.name}"
    _set_options(spec, opt)

    lead = p.lead_axles
    fb = build_frame(spec, p.frame, opt, tire_radius=max(a.tire.radius for a in lead), x_start=x_start,
                     centres=[lm.x for lm in p.lumped], lateral=p.lateral)
    build_payload(spec, fb.chain, p.lumped)
    if p.body is not None:
        build_cargo_body(spec, fb, p.body)
    # the driver's mass enters the static loads that set every preload
    drv = driver_model(p) if driver else None
    driver_mass = drv.total_mass if drv is not None else 0.0
    if p.trailers or p.bogies:
        loads, kingpin = static_solution(p, driver_mass)
    else:
        loads, kingpin = static_axle_loads(p, driver_mass), ()
    frames = {LEAD_UNIT: fb}
    for t, Fc in zip(p.trailers, kingpin, strict=True):  # each behind its towing unit, its payload on its frame
        frames[t.name] = build_trailer(spec, p, t, frames[t.towed_by], opt, lateral=p.lateral, coupling_load=Fc)
        build_payload(spec, frames[t.name].chain, t.lumped)

    sites, corners, r_free, leaves = [f"coupling_{t.name}_imu" for t in p.trailers], [], {}, []
    leaf_rate, leaf_rest, leaf_joints = {}, {}, {}
    axle_builds = []
    for a, W in zip(p.axles, loads, strict=True):
        a, a_opt = bogie_member(p, a, opt)
        ab = build_axle(spec, a, frames[a.unit], a_opt, W, lateral=p.lateral)
        axle_builds.append(ab)
        sites += ab.sites
        spring = suspension_builder(a)
        for side, sg in SIDES:
            leaf = spring(spec, ab, frames[a.unit], a_opt, side, sg)
            tire = add_tire(spec, ab, side, sg)
            if tire_fx_on(opt.tire_fx, p.tire_envelope):
                add_tire_fx(spec, ab, side, sg)
            corners.append(leaf.corner)
            leaves.append((leaf, a.suspension))
            leaf_rate[leaf.corner], leaf_rest[leaf.corner] = leaf.rate, leaf.rest
            if leaf.joints is not None:
                leaf_joints[leaf.corner] = leaf.joints
            r_free[tire.corner] = tire.free_radius
    by_name = {ab.name: ab for ab in axle_builds}
    bogies = [BOGIE_BUILDERS[b.kind](spec, b, (by_name[b.axles[0]], by_name[b.axles[1]]),
                                     frames[by_name[b.axles[0]].params.unit], opt) for b in p.bogies]
    sites.append(add_mid_frame_imu(spec, fb))

    seat_load = (p.seat.mass + p.seat.cushion_mass + driver_mass) * GRAVITY
    mount = build_cab(spec, p.cab, p.seat.x, fb, opt, seat_load)
    sites += mount.sites
    sb = build_seat(spec, p.seat, mount, *carried_masses(drv))
    sites += sb.sites
    if drv is not None:
        sites += add_driver(spec, sb.cushion, drv, pos=(0.0, 0.0, 0.0)).sites

    # stops last: their tendons follow every other tendon, so the ids of a truck without stops
    # (the thesis set, truck.xml before them) are unchanged
    for leaf, sus in leaves:
        add_leaf_stops(spec, leaf.corner, leaf.wraps, sus)
    add_seat_stops(spec, p.seat)
    add_speed_servo(spec, total_mass(p, driver_mass))
    if p.lateral:
        # last, so the actuator ids of a truck without lateral freedom are unchanged
        for ab in axle_builds:
            for side, sg in SIDES:
                add_tire_lateral(spec, ab, side, sg, speed=speed, x_world=x_start - ab.params.x)
    if speed is not None and tire_fx_on(opt.tire_fx, p.tire_envelope):
        # the driven axles' longitudinal slip (after the lateral tires: earlier ids unchanged)
        for ab in axle_builds:
            for side, sg in SIDES:
                add_tire_slip(spec, ab, side, sg, speed=speed, x_world=x_start - ab.params.x)
    add_sensors(spec, sites, corners, sae_corners=leaf_joints, axles=[a.name for a in params.axles],
                energy=speed is not None and opt.energy)  # a rolling truck: the energy audit's sensors (truckride.truck.energy)
    if road is not None:
        from truckride.truck.road import add_heightfield

        add_heightfield(spec, road)
    if opt.visual is False:  # drawing only: every body's inertia is its own (BuildOptions.visual)
        for g in [g for g in spec.geoms if g.name not in ROAD_GEOMS]:
            spec.delete(g)
    return TruckSpec(spec=spec, params=p, options=opt, edges=fb.edges, corners=corners, tire_free_radius=r_free,
                     static_loads={a.name: float(W) for a, W in zip(p.axles, loads, strict=True)},
                     coupling_loads={t.name: float(F) for t, F in zip(p.trailers, kingpin, strict=True)},
                     leaf_rate=leaf_rate, leaf_rest=leaf_rest, leaf_joints=leaf_joints,
                     sensor_sites=sites, driver=drv, bend_joints=list(fb.chain.bend_joints),
                     twist_joints=list(fb.chain.twist_joints), frames=frames, bogies=bogies)
