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
    """The state and the forces the energy audit (:mod:`truckride.truck.energy`) integrates, read
    by every engine with the one ``sensordata`` copy it makes per control period: per joint (all
    1-dof) ``energy_q_<joint>`` (jointpos) and ``energy_v_<joint>`` (jointvel); per actuator
    ``energy_f_<act>``, ``energy_v_<act>``, ``energy_l_<act>`` (force, velocity, length); per damped
    tendon ``energy_tv_<tendon>`` (velocity).  Added last, for every element the spec has then, so
    a new joint, actuator or damped tendon enters the audit without a change here.  Sensors
    compute nothing MuJoCo does not compute anyway (copies of qpos, qvel and the actuator state)."""
    import mujoco
    import numpy as np

    S, Obj = mujoco.mjtSensor, mujoco.mjtObj
    p = ENERGY_PREFIX
    for j in spec.joints:
        spec.add_sensor(name=f"{p}q_{j.name}", type=S.mjSENS_JOINTPOS, objtype=Obj.mjOBJ_JOINT, objname=j.name)
    for j in spec.joints:
        spec.add_sensor(name=f"{p}v_{j.name}", type=S.mjSENS_JOINTVEL, objtype=Obj.mjOBJ_JOINT, objname=j.name)
    for kind, tag in ((S.mjSENS_ACTUATORFRC, "f"), (S.mjSENS_ACTUATORVEL, "v"), (S.mjSENS_ACTUATORPOS, "l")):
        for a in spec.actuators:
            spec.add_sensor(name=f"{p}{tag}_{a.name}", type=kind, objtype=Obj.mjOBJ_ACTUATOR, objname=a.name)
    for t in spec.tendons:
        if np.any(np.asarray(t.damping) > 0):
            spec.add_sensor(name=f"{p}tv_{t.name}", type=S.mjSENS_TENDONVEL, objtype=Obj.mjOBJ_TENDON, objname=t.name)
