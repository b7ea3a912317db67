"""Air-spring corner of an air-sprung axle: the corner's suspension tendon, its damper and its bag motor.

Template (topology, per side of an axle with ``AxleParams.air_spring``): a fixed tendon
``leaf_<axle>_<side>`` — the corner's suspension tendon, leaf or bag: the engines, sensors, stops
and range checks key on that name — measuring the axle seat up relative to the frame **at the axle
station** (a trailing-arm air suspension: the bag stands over the axle, between the arm's end and
the frame rail), with

* the bags' linearised rate k = ``AxleParams.air_rate / 2`` (``bags_per_side`` bags at the design
  height, polytropic, bag + reservoir: the slow limit, eq. (5) of
  :mod:`truckride.suspension.air_spring`) and the static preload ``springlength = rest = −½W/k``,
  so the equilibrium solve, the linearisation, :mod:`truckride.truck.modes` and the modal
  cross-checks see the linear air spring;
* the suspension table's passive damping, no friction loss (a rolling-lobe bag has no Coulomb
  friction worth modelling here: ``AxleParams`` refuses a friction band on an air axle);
* the plugin damper ``damper_<axle>_<side>`` (a motor on the tendon), as on a leaf corner;
* the bag motor ``air_<axle>_<side>`` (a motor on the same tendon, gear 1): after every physics
  step the engines write into it the nonlinear remainder of the air spring,
  F_static + k (δ − δ_static) − F_air(δ, gas state), so that tendon spring + motor push the axle and
  the frame apart with exactly the bag force F_air of the gas law
  (:func:`truckride.truck.kernels.air_springs`, :class:`truckride.truck.components.AirSprings`).
  A run that never steps it (the motor's control 0) is the linear air spring.

Signs: ``leaf_rear_L = axle_rear_z + (s/2)·axle_rear_roll − Δz_frame(x_axle, s/2)``, Δz the frame
point's displacement relative to the axle's segment through the bend and twist hinges between
them (:func:`~truckride.flex_chassis.mjcf_frame.relative_vertical_coefs`): the bag loads the frame
at the axle station, not at a leaf's eye and shackle.  ``s/2`` is half the rail spacing
(``AxleBuild.leaf_y``): the bags stand under the rails.
"""

from __future__ import annotations

from truckride.errors import InputError
from truckride.flex_chassis.mjcf_frame import relative_vertical_coefs
from truckride.truck.subsystems.axles import AxleBuild, LeafBuild

__all__ = ["add_air_spring", "BAG_RADIUS"]

#: [m] radius of the drawn bag (a picture only: 0.12 m ≈ a 0.045 m² effective area)
BAG_RADIUS = 0.12


def add_air_spring(spec, ab: AxleBuild, fb, options, side: str, sign: float) -> LeafBuild:
    """Add the air spring, damper and bag motor of side ``side`` (``"L"``/``"R"``, ``sign`` ±1) of
    the air-sprung axle ``ab``; the signature and return of
    :func:`~truckride.truck.subsystems.axles.add_leaf`.

    Returns
    -------
    LeafBuild
        ``rate`` the linearised bag rate per side k [N/m], ``rest`` −½W/k [m] (W the axle's
        static spring load), ``wraps`` the tendon's joint coefficients (the stops reuse them),
        ``joints`` None.

    Raises
    ------
    InputError
        The axle is not air-sprung, or its station lies off the frame.

    The builder builds an air axle with the ``tendon`` leaf options (no wind-up hinge: its trailing
    arms locate it in wind-up; :func:`truckride.truck.builder.bogie_member`).
    """
    import mujoco

    a = ab.params
    if not getattr(a, "is_air", False):
        raise InputError(f"axle {a.name!r} has no air_spring; add_air_spring builds air-sprung axles only")
    sus = a.suspension
    chain = fb.chain
    i = ab.segment
    W = ab.spring_load
    y = ab.leaf_y
    cn = f"{a.name}_{side}"
    k_side = 0.5 * a.air_rate
    rest = -0.5 * W / k_side
    lo, hi = float(fb.edges[0]), float(fb.edges[-1])  # the unit's frame ends on the vehicle's station axis
    if not lo - 1e-9 <= a.x <= hi + 1e-9:
        raise InputError(f"air spring of axle {a.name!r} stands at x = {a.x:g} m, off the frame [{lo:g}, {hi:g}] m")
    # picture: a bag between the axle and the rail (drawing only; lean builds delete it)
    ab.body.add_geom(default=spec.find_default("leaf"), name=f"leaf_{cn}", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                     pos=[0, sign * y, fb.ride / 2], size=[BAG_RADIUS, fb.ride / 4, 0])
    t = spec.add_tendon(default=spec.find_default("leaf"), name=f"leaf_{cn}")
    t.stiffness = [k_side, 0.0, 0.0]
    t.damping = [sus.damping_per_side, 0.0, 0.0]
    t.frictionloss = 0.0
    t.springlength = [rest, rest]
    # bag = axle seat up relative to the frame point over the axle at the rail (trailing arm)
    wraps = {f"axle_{a.name}_z": 1.0, f"axle_{a.name}_roll": sign * y}
    for jn, cf in relative_vertical_coefs(chain, i, a.x, sign * y).items():
        wraps[jn] = wraps.get(jn, 0.0) - cf
    for jn, cf in wraps.items():
        t.wrap_joint(jn, cf)
    motor = spec.find_default("damper")  # a plain force motor on the tendon, gear 1, unlimited
    dm = spec.add_actuator(default=motor, name=f"damper_{cn}", target=f"leaf_{cn}",
                           trntype=mujoco.mjtTrn.mjTRN_TENDON)
    dm.set_to_motor()
    am = spec.add_actuator(default=motor, name=f"air_{cn}", target=f"leaf_{cn}", trntype=mujoco.mjtTrn.mjTRN_TENDON)
    am.set_to_motor()
    return LeafBuild(corner=cn, rate=k_side, rest=rest, joints=None, wraps=wraps)
