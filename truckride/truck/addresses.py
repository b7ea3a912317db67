"""Where the truck's parts are in its compiled model: dofs, actuators, sensors, tendons.

:class:`TruckAddresses` looks every address up by name once per set-up (the builder's names,
:mod:`truckride.truck.builder`), so that no engine looks a name up per step.
"""

from __future__ import annotations

import numpy as np

from truckride.errors import InputError

__all__ = ["TruckAddresses", "sensor_adr", "site_channel"]


def site_channel(site: str) -> str:
    """Channel stem of an accelerometer site (``seat_imu`` → ``seat``)."""
    return site[:-4] if site.endswith("_imu") else site


def sensor_adr(m, name: str) -> int:
    """Address of sensor ``name`` in ``sensordata`` (InputError if the model has none)."""
    import mujoco

    i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, name)
    if i < 0:
        raise InputError(f"the truck has no sensor {name!r}")
    return int(m.sensor_adr[i])


class TruckAddresses:
    """The compiled truck's addresses, per corner in ``corners`` order.

    Attributes
    ----------
    xdof, rolling_dof : int
        ``truck_x``'s dof and the rolling frame's (−1 without longitudinal slip): both move at the set speed.
    free_dofs, static_dofs : ndarray of intp
        Every dof but those two; and those the static solve moves (not the lateral patches).
    patch_dof, patch_qadr : ndarray of intp
        Per corner the rolling tire's lateral contact patch dof and qpos address (−1: standing tire).
    drive_act, damper_act, fx_act, fy_act, fric_act, sched_act : int or ndarray of intp
        The speed servo; per corner the damper, longitudinal force, lateral spring and leaf friction
        actuators (the last three empty where the truck has none); the scheduled actuators (tires,
        then their longitudinal forces).
    defl_adr, vel_adr, tire_adr, speed_adr, acc_adr : ndarray of intp or int
        sensordata addresses: leaf compression and rate, tire force, truck speed, each
        accelerometer site's (x, y, z) (``acc_sites``).
    body_z_adr, wheel_z_adr, body_vz_adr : ndarray of intp
        Per corner the z acceleration of the frame above the axle and of the axle, and the frame's
        world z velocity there (−1: no such sensor) — the ECU's inputs.
    leaf_ids, leaf_k, leaf_c, leaf_L0, leaf_row : ndarray, dict
        Leaf tendons, their rate [N/m], damping [N s/m] and rest length [m]; tendon id → corner.
    warn_ids : list of int
        MuJoCo's bad-state warnings that stop a run.
    """

    def __init__(self, m, corners, truck_spec, tire_act):
        import mujoco

        def aid(n):
            return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n)

        self.xdof = int(m.joint("truck_x").dofadr[0])
        # the rolling frame of the longitudinal slip patches moves at the set speed like truck_x
        # (the road's frame: neither a free dof nor one the static solve moves); −1 without it
        rj = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "rolling_frame_x")
        self.rolling_dof = int(m.jnt_dofadr[rj]) if rj >= 0 else -1
        self.free_dofs = np.array([i for i in range(m.nv) if i not in (self.xdof, self.rolling_dof)])
        # per corner: the rolling tire's lateral contact patch dof and qpos address (−1: standing tire)
        jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"tire_patch_{c}_y") for c in corners]
        self.patch_dof = np.array([int(m.jnt_dofadr[j]) if j >= 0 else -1 for j in jid], dtype=np.intp)
        self.patch_qadr = np.array([int(m.jnt_qposadr[j]) if j >= 0 else -1 for j in jid], dtype=np.intp)
        # the static solve holds the lateral patches on their lane lines (standing tires; their weak
        # lane springs alone would leave the lateral problem nearly singular); the longitudinal ones
        # follow their contact points (truck_x is held: their carcass springs make them determinate)
        self.static_dofs = np.array([i for i in self.free_dofs if i not in set(self.patch_dof.tolist())])
        self.drive_act = aid("drive_speed")
        self.damper_act = np.array([aid(f"damper_{c}") for c in corners], dtype=np.intp)
        self.defl_adr = np.array([sensor_adr(m, f"leaf_{c}_defl") for c in corners], dtype=np.intp)
        self.vel_adr = np.array([sensor_adr(m, f"leaf_{c}_vel") for c in corners], dtype=np.intp)
        self.tire_adr = np.array([sensor_adr(m, f"tire_{c}_force") for c in corners], dtype=np.intp)
        self.leaf_ids = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, f"leaf_{c}") for c in corners],
                                 dtype=np.intp)
        # leaf spring force k (δ − rest) for either leaf model (sae3: the rate sits in the link joints)
        self.leaf_k = np.array([truck_spec.leaf_rate[c] for c in corners])
        self.leaf_c = m.tendon_damping[self.leaf_ids].copy()
        self.leaf_L0 = np.array([truck_spec.leaf_rest[c] for c in corners])
        self.leaf_row = {int(t): k for k, t in enumerate(self.leaf_ids)}
        self.speed_adr = sensor_adr(m, "truck_speed")
        self.acc_sites = list(truck_spec.sensor_sites)
        self.acc_adr = np.array([sensor_adr(m, f"{s}_acc") for s in self.acc_sites], dtype=np.intp)
        # per corner: the z reading of the frame accelerometer above its axle and of the axle (ECU inputs)
        stem = [site_channel(s) for s in self.acc_sites]

        def z_of(site):
            return int(self.acc_adr[stem.index(site)]) + 2 if site in stem else -1

        axles = [c.rsplit("_", 1)[0] for c in corners]
        self.body_z_adr = np.array([z_of(f"frame_{a}") for a in axles], dtype=np.intp)
        self.wheel_z_adr = np.array([z_of(f"axle_{a}") for a in axles], dtype=np.intp)

        def vz_of(a):  # world-frame vertical velocity of the frame above the axle (exact ẋ1)
            i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, f"frame_{a}_vel")
            return int(m.sensor_adr[i]) + 2 if i >= 0 else -1

        self.body_vz_adr = np.array([vz_of(a) for a in axles], dtype=np.intp)
        self.warn_ids = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQVEL,
                                          mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADCTRL)]
        self.warn_array = np.array(self.warn_ids, dtype=np.intp)
        # the scheduled actuators: the tires, then their longitudinal forces (BuildOptions.tire_fx)
        fx = [aid(f"tire_{c}_fx") for c in corners]
        self.fx_act = np.array([a for a in fx if a >= 0], dtype=np.intp)
        if 0 < self.fx_act.size < len(corners):  # pragma: no cover - the builder adds all or none
            raise InputError("the truck has longitudinal tire forces on some corners only")
        self.sched_act = np.concatenate([tire_act, self.fx_act]).astype(np.intp)
        fy = [aid(f"tire_{c}_fy") for c in corners]
        self.fy_act = np.array([a for a in fy if a >= 0], dtype=np.intp)
        fr = [aid(f"leaf_{c}_fric") for c in corners]
        self.fric_act = np.array([a for a in fr if a >= 0], dtype=np.intp)
