"""Trailer subsystem: a towed unit's flexible frame hitched to the unit in front.

Template (topology): under the towing frame's segment holding the coupling station, a welded,
massless body ``hitch_<trailer>`` at the trailer frame's front end (drawn straight behind, level:
:func:`truckride.params.coupling.coupling_height` above the towing frame's neutral axis); under it
the trailer's segmented ladder frame ``<trailer>_seg00`` … (:func:`~truckride.flex_chassis.mjcf_frame.add_frame_chain`,
the same chain as the lead's), whose front segment carries the coupling's joints at the kingpin:

* a fifth wheel: ``<trailer>_z`` (slide z: the plate on its mounting, the coupling's vertical
  stiffness and damping, preloaded with the static kingpin load), ``<trailer>_yaw`` (hinge z, with lateral freedom only: the kingpin),
  ``<trailer>_pitch`` (hinge y, free: the plate's transverse pivot; Coulomb friction moment
  ``CouplingParams.pitch_friction_moment`` as MuJoCo's friction loss) and ``<trailer>_roll``
  (hinge x with the coupling's roll stiffness and damping: the plate and its mounting).

The chain's segment edges are shifted to the vehicle's station axis (``frame_start`` added), so
everything mounted on it — its axles, leaves, tires, lumped items — is placed by station exactly
as on the lead frame.  The coupling's load is a channel: sensor ``coupling_<trailer>_z``, the plate spring's deflection,
F = k (q_ref − q) (:func:`coupling_load`; MuJoCo's body-force sensor cannot serve: the tires'
actuator forces act in joint space, which its interaction force does not see).
"""

from __future__ import annotations

import numpy as np

from truckride.flex_chassis.mjcf_frame import add_frame_chain
from truckride.params.axle import LEAD_UNIT
from truckride.params.coupling import coupling_height
from truckride.truck.subsystems.frame import FrameBuild

__all__ = ["build_trailer", "trailer_ride_height", "coupling_load"]


def trailer_ride_height(params, unit: str) -> float:
    """Design height of the unit's frame neutral axis above the road [m]: its largest loaded tire
    radius plus its frame's ``height_above_axles``."""
    frame = params.frame if unit == LEAD_UNIT else params.trailer(unit).frame
    return max(a.tire.radius for a in params.unit_axles(unit)) + frame.height_above_axles


def build_trailer(spec, params, trailer, towing: FrameBuild, options, *, lateral: bool = False,
                  coupling_load: float = 0.0) -> FrameBuild:
    """Add trailer ``trailer`` (a :class:`~truckride.params.coupling.TrailerParams`) behind ``towing``.

    Parameters
    ----------
    spec : mujoco.MjSpec
    params : truckride.params.VehicleParams
    trailer : truckride.params.coupling.TrailerParams
    towing : FrameBuild
        The towing unit's frame.
    options : truckride.truck.options.BuildOptions
        ``n_segments``, ``scheme``, ``rotary_inertia`` as for the lead frame.
    lateral : bool
        Add the kingpin's yaw hinge.
    coupling_load : float
        Static vertical load on the coupling [N] (:func:`truckride.params.statics.static_solution`):
        the plate's spring is preloaded with it, so the drawn height is the static one.

    Returns
    -------
    FrameBuild
        The trailer's frame (stations on the vehicle's axis).
    """
    import mujoco

    c = trailer.coupling
    z_trailer = trailer_ride_height(params, trailer.name)
    dz = coupling_height(towing.z_frame, z_trailer)
    scheme = "item_centred" if options.frame_layout == "item_centred" else options.scheme
    # the hitch at the trailer's front end, in the frame of the towing segment holding the kingpin:
    # straight behind, level
    i, _ = towing.chain.local(c.x)
    x_rel = -(trailer.frame_start - float(towing.edges[i]))
    hitch = towing.chain.bodies[i].add_body(name=f"hitch_{trailer.name}", pos=[x_rel, 0.0, dz])
    chain = add_frame_chain(spec, hitch, trailer.frame, options.n_segments, scheme,
                            rotary_inertia=options.rotary_inertia, name=trailer.name,
                            centres=[m.x - trailer.frame_start for m in trailer.lumped])
    chain.edges = np.asarray(chain.edges, dtype=float) + trailer.frame_start
    root = chain.bodies[0]
    king = [-(c.x - trailer.frame_start), 0.0, 0.0]  # the kingpin in the front segment's frame
    J = mujoco.mjtJoint
    # the plate on its mounting: a stiff vertical spring whose force is the kingpin load
    jz = root.add_joint(name=f"{trailer.name}_z", type=J.mjJNT_SLIDE, axis=[0, 0, 1], pos=king)
    jz.stiffness = [c.vertical_stiffness, 0.0, 0.0]
    jz.damping = [c.vertical_damping, 0.0, 0.0]
    jz.springref = -coupling_load / c.vertical_stiffness
    if lateral:
        root.add_joint(name=f"{trailer.name}_yaw", type=J.mjJNT_HINGE, axis=[0, 0, 1], pos=king)
    jp = root.add_joint(name=f"{trailer.name}_pitch", type=J.mjJNT_HINGE, axis=[0, 1, 0], pos=king)
    jp.frictionloss = c.pitch_friction_moment
    jp.solref_friction = [2 * options.step, 1.0]
    jr = root.add_joint(name=f"{trailer.name}_roll", type=J.mjJNT_HINGE, axis=[1, 0, 0], pos=king)
    jr.stiffness = [c.roll_stiffness, 0.0, 0.0]
    jr.damping = [c.roll_damping, 0.0, 0.0]
    root.add_site(default=spec.find_default("imu"), name=f"coupling_{trailer.name}_imu", pos=king)
    # the kingpin load F = k (q_ref − q) is read from the plate spring's deflection
    spec.add_sensor(name=f"coupling_{trailer.name}_z", type=mujoco.mjtSensor.mjSENS_JOINTPOS,
                    objtype=mujoco.mjtObj.mjOBJ_JOINT, objname=f"{trailer.name}_z")
    return FrameBuild(chain=chain, params=trailer.frame, ride=trailer.frame.height_above_axles, z_frame=z_trailer)


def coupling_load(m, qpos_or_sensor, trailer_name: str, *, from_sensor: bool = True):
    """The vertical kingpin load of trailer ``trailer_name`` [N] (positive: the towing unit carries
    the trailer): k (q_ref − q) of the plate spring ``<trailer>_z``, from sensordata (``from_sensor``:
    a row, or a record's rows along the last axis) or from qpos; a float for one row, else an array."""
    j = m.joint(f"{trailer_name}_z")
    k, q_ref = float(m.jnt_stiffness[j.id]), float(m.qpos_spring[j.qposadr[0]])
    adr = int(m.sensor_adr[m.sensor(f"coupling_{trailer_name}_z").id]) if from_sensor else int(j.qposadr[0])
    f = k * (q_ref - np.asarray(qpos_or_sensor, dtype=float)[..., adr])
    return float(f) if np.ndim(f) == 0 else f
