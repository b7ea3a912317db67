"""Road-follower tires: a linear radial spring–damper per tire fed with the road under its hub.

No contact is used (MuJoCo heightfield contact is not a clean spring and chatters: see
``shared/notes/mujoco-4.md``).  Each tire (or twin pair, rates added) is a ``<general>``
actuator on its hub site with the world reference site as ``refsite``, so its length is the hub
height z_h and its velocity ż_h, and

    F = ctrl − k_t z_h − c_t ż_h,          0 ≤ F                                 (1)

(affine bias; the force range gives lift-off).  Every control period the road follower writes

    ctrl = k_t (z_r + R_0) + c_t ż_r,      ż_r = V ∂z_r/∂x                      (2)

with z_r and its slope read from the model's heightfield under the hub on MuJoCo's triangles
(:class:`truckride.truck.road.HFieldSampler`), R_0 the unloaded radius and V the forward speed
(the ``truck_x`` velocity), so that F = k_t (z_r + R_0 − z_h) + c_t (ż_r − ż_h): the point-contact
tire of the linear models, with its damping integrated implicitly by ``implicitfast``.  The road
is held over one control period (zero-order hold).
"""

from __future__ import annotations

import numpy as np

__all__ = ["RoadFollower"]


class RoadFollower:
    """Writes the tire actuators' ``ctrl`` from the heightfield (eq. 2); indices cached once.

    Parameters
    ----------
    m : mujoco.MjModel
    corners : list of str
        ``<axle>_<side>`` names; tire actuator ``tire_<c>``, hub site ``axle_<axle>_<side>_hub``.
    free_radius : dict
        Unloaded radius R_0 per corner [m].
    sampler : HFieldSampler or None
        None: a flat road at z = 0.
    twin_half : array_like, optional
        Half the dual spacing per corner [m]; a twin pair (> 0) follows the mean of its two tires'
        tracks at y ± this (two equal linear tires in parallel, both in contact).
    """

    def __init__(self, m, corners, free_radius, sampler=None, twin_half=None):
        import mujoco

        def aid(n):
            return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n)

        def sid(n):
            return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, n)

        self.corners = list(corners)
        self.act = np.array([aid(f"tire_{c}") for c in corners], dtype=np.intp)
        self.site = np.array([sid(f"axle_{c.rsplit('_', 1)[0]}_{c.rsplit('_', 1)[1]}_hub") for c in corners],
                             dtype=np.intp)
        self.k = -m.actuator_biasprm[self.act, 1].copy()
        self.c = -m.actuator_biasprm[self.act, 2].copy()
        self.r0 = np.array([free_radius[c] for c in corners])
        self.xdof = int(m.joint("truck_x").dofadr[0])
        self.sampler = sampler
        self.z_road = np.zeros(len(corners))
        self.slope = np.zeros(len(corners))
        self.hub_x = np.zeros(len(corners))
        # Python scalars for the per-period loop (numpy scalar arithmetic is slower for 4 tires)
        self._site = [int(i) for i in self.site]
        self._act = [int(i) for i in self.act]
        self._k, self._c, self._r0 = self.k.tolist(), self.c.tolist(), self.r0.tolist()
        self._half = [0.0] * len(corners) if twin_half is None else [float(v) for v in twin_half]
        #: lateral positions of the tracks [m]; None: under the hubs.  A truck with lateral freedom
        #: reads the road on its lanes (the hubs' y as built): the static solve's hubs then move by
        #: mm across a rough road without changing the road they stand on (Newton's matrix holds)
        self.lane_y = None
        #: stations of the hubs [m] the static solve of such a truck reads the road at (its hubs as
        #: built); None: the hubs' own x (the solve's rolls and yaw would otherwise move them across
        #: the heightfield's triangle edges, a kink Newton bounces on)
        self.station_x = None

    def road_under_hubs(self, d):
        """(z_r [m], ∂z_r/∂x [-]) under each hub now (also keeps the hubs' x in :attr:`hub_x`)."""
        xp = d.site_xpos
        lane = self.lane_y
        sx = self.station_x
        for i, s in enumerate(self._site):
            x = float(xp[s, 0]) if sx is None else float(sx[i])
            self.hub_x[i] = x
            y = float(xp[s, 1]) if lane is None else float(lane[i])
            if self.sampler is None:
                self.z_road[i], self.slope[i] = 0.0, 0.0
            elif self._half[i] > 0.0:  # a twin pair: the mean of its two tracks
                o = self._half[i]
                z1, s1 = self.sampler.height_slope_at(x, y - o)
                z2, s2 = self.sampler.height_slope_at(x, y + o)
                self.z_road[i], self.slope[i] = 0.5 * (z1 + z2), 0.5 * (s1 + s2)
            else:
                self.z_road[i], self.slope[i] = self.sampler.height_slope_at(x, y)
        return self.z_road, self.slope

    def update(self, d) -> None:
        """Write eq. (2) into ``d.ctrl`` (call once per control period, after ``mj_step``)."""
        z, sx = self.road_under_hubs(d)
        v = float(d.qvel[self.xdof])
        ctrl = d.ctrl
        for i, a in enumerate(self._act):
            ctrl[a] = self._k[i] * (z[i] + self._r0[i]) + self._c[i] * v * sx[i]

    def static_ctrl(self) -> np.ndarray:
        """ctrl on a flat road at z = 0 with the truck at rest [N]."""
        return self.k * self.r0
