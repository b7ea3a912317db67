"""The truck's sensors, grouped by kind so that the runner's measurements are slices.

Order (the runner records them all with one ``sensordata`` copy per period, and the plugin's
measurements are contiguous slices of it): ``truck_speed``; one accelerometer ``<site>_acc`` per
IMU site, in the order the subsystems added them; then all leaf deflections
``leaf_<corner>_defl``, all leaf rates ``leaf_<corner>_vel``, all tire forces
``tire_<corner>_force``; for the SAE leaf, the link-joint angles ``leaf_<corner>_jointA|B``
(the leaf force is read from them by virtual work); last, the world-frame velocity
``frame_<axle>_vel`` of the frame above each axle (``framelinvel`` of ``frame_<axle>_imu``): the
exact body velocity ẋ1 of that corner, which an ECU cannot measure (it integrates the
accelerometer) but an analysis of the laws may use (``SensorModel(velocity="true")``); after them
the seat suspension's travel ``seat_travel`` and rate ``seat_vel`` (``seat_z``, positive up, 0 at
mid-ride: end-stop contact and friction stick in the range checks).  A rolling truck (a build for a
speed) then has the energy audit's sensors (:func:`add_energy_sensors`, :mod:`truckride.truck.energy`).
"""

from __future__ import annotations

__all__ = ["add_sensors", "add_energy_sensors", "ENERGY_PREFIX"]

#: name prefix of the energy audit's sensors
ENERGY_PREFIX = "energy_"


def add_sensors(spec, sites, corners, sae_corners=(), axles=(), *, energy: bool = False) -> None:
    """Add the truck's sensors to ``spec``.

    Parameters
    ----------
    spec : mujoco.MjSpec
    sites : sequence of str
        Accelerometer sites.
    corners : sequence of str
        ``<axle>_<side>`` front to rear, left before right.
    sae_corners : collection of str
        Corners with an SAE three-link leaf (joint-angle sensors).
    axles : sequence of str
        Axle names with a ``frame_<axle>_imu`` site (velocity sensors).
    energy : bool
        Also the energy audit's sensors, after all others (:func:`add_energy_sensors`).
    """
    import mujoco

    S, Obj = mujoco.mjtSensor, mujoco.mjtObj
    spec.add_sensor(name="truck_speed", type=S.mjSENS_JOINTVEL, objtype=Obj.mjOBJ_JOINT, objname="truck_x")
    for s in sites:
        spec.add_sensor(name=f"{s}_acc", type=S.mjSENS_ACCELEROMETER, objtype=Obj.mjOBJ_SITE, objname=s)
    for cn in corners:
        spec.add_sensor(name=f"leaf_{cn}_defl", type=S.mjSENS_TENDONPOS, objtype=Obj.mjOBJ_TENDON, objname=f"leaf_{cn}")
    for cn in corners:
        spec.add_sensor(name=f"leaf_{cn}_vel", type=S.mjSENS_TENDONVEL, objtype=Obj.mjOBJ_TENDON, objname=f"leaf_{cn}")
    for cn in corners:
        spec.add_sensor(name=f"tire_{cn}_force", type=S.mjSENS_ACTUATORFRC, objtype=Obj.mjOBJ_ACTUATOR,
                        objname=f"tire_{cn}")
    for cn in corners:
        if cn in sae_corners:
            for tag in "AB":
                spec.add_sensor(name=f"leaf_{cn}_joint{tag}", type=S.mjSENS_TENDONPOS, objtype=Obj.mjOBJ_TENDON,
                                objname=f"leaf_{cn}_joint{tag}")
    for a in axles:
        spec.add_sensor(name=f"frame_{a}_vel", type=S.mjSENS_FRAMELINVEL, objtype=Obj.mjOBJ_SITE,
                        objname=f"frame_{a}_imu")
    # last, so every address before them is that of a truck without them
    spec.add_sensor(name="seat_travel", type=S.mjSENS_JOINTPOS, objtype=Obj.mjOBJ_JOINT, objname="seat_z")
    spec.add_sensor(name="seat_vel", type=S.mjSENS_JOINTVEL, objtype=Obj.mjOBJ_JOINT, objname="seat_z")
    if energy:
        add_energy_sensors(spec)


def add_energy_sensors(spec) -> None:
    """The per-period quantities the energy audit (:mod:`truckride.truck.energy`) integrates, read by
    every engine with the one ``sensordata`` copy it makes per control period — only those it needs
    at every period, and only where no sensor of the truck measures the same thing already (the same
    type on the same object: ``truck_speed``, ``seat_vel``, ``leaf_<c>_vel``, ``tire_<c>_force`` serve
    the audit too).  The state at the ends of a run (positions, all velocities) is not a sensor: the
    audit takes it from the engines' start and final states.

    * ``energy_v_<joint>`` (jointvel) of every joint with damping, friction loss or limits (the
      dissipation and the constraint power qfrc_constraint·v need no other dof); of every joint if
      a tendon has friction loss or limits or the model has equality constraints (conservative);
    * ``energy_tv_<tendon>`` (tendonvel) of every damped tendon;
    * per actuator: ``energy_f_<act>`` (force) unless its gain is affine (a load-scaled spring: its
      force is its law of length and velocity), ``energy_l_<act>`` (length) if its force has a
      position term (a spring, a tire), and its velocity: the jointvel/tendonvel of a joint or tendon
      transmission (× gear), else ``energy_v_<act>`` (actuatorvel).

    Added last, for every element the spec has then, so a new joint, actuator or damped tendon
    enters the audit without a change here."""
    import mujoco
    import numpy as np

    S, Obj, Trn = mujoco.mjtSensor, mujoco.mjtObj, mujoco.mjtTrn
    p = ENERGY_PREFIX
    have = {(int(s.type), int(s.objtype), s.objname) for s in spec.sensors}

    def need(kind, obj, name, tag):
        key = (int(kind), int(obj), name)
        if key not in have:
            spec.add_sensor(name=f"{p}{tag}_{name}", type=kind, objtype=obj, objname=name)
            have.add(key)

    def limited(e):
        return e.limited == mujoco.mjtLimited.mjLIMITED_TRUE or (
            e.limited == mujoco.mjtLimited.mjLIMITED_AUTO and float(e.range[0]) < float(e.range[1]))

    every_joint = any(t.frictionloss > 0 or limited(t) for t in spec.tendons) or len(spec.equalities) > 0
    for j in spec.joints:
        if every_joint or float(np.asarray(j.damping).ravel()[0]) > 0 or j.frictionloss > 0 or limited(j):
            need(S.mjSENS_JOINTVEL, Obj.mjOBJ_JOINT, j.name, "v")
    for t in spec.tendons:
        if np.any(np.asarray(t.damping) > 0):
            need(S.mjSENS_TENDONVEL, Obj.mjOBJ_TENDON, t.name, "tv")
    for a in spec.actuators:
        affine_gain = a.gaintype == mujoco.mjtGain.mjGAIN_AFFINE
        position_term = (affine_gain and a.gainprm[1] != 0) or (a.biastype == mujoco.mjtBias.mjBIAS_AFFINE
                                                                and a.biasprm[1] != 0)
        if not affine_gain:
            need(S.mjSENS_ACTUATORFRC, Obj.mjOBJ_ACTUATOR, a.name, "f")
        if position_term:
            need(S.mjSENS_ACTUATORPOS, Obj.mjOBJ_ACTUATOR, a.name, "l")
        if a.trntype == Trn.mjTRN_JOINT:
            need(S.mjSENS_JOINTVEL, Obj.mjOBJ_JOINT, a.target, "v")
        elif a.trntype == Trn.mjTRN_TENDON:
            need(S.mjSENS_TENDONVEL, Obj.mjOBJ_TENDON, a.target, "tv")
        else:
            need(S.mjSENS_ACTUATORVEL, Obj.mjOBJ_ACTUATOR, a.name, "v")
