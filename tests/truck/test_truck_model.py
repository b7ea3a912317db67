"""Every truck scene compiles, is fully named, steps on a rough road without MuJoCo warnings, and
is deterministic (the dm_control suite checks, after ../shared/STYLE.md)."""

import mujoco
import numpy as np
import pytest

from truckride.errors import InputError
from truckride.params import load_params
from truckride.terrain import generate_road, to_heightfield
from truckride.truck.assets import ASSET_DIR
from truckride.truck.builder import build_truck_spec
from truckride.truck.options import BuildOptions
from truckride.truck.simulate import TruckSimulation


def _no_warnings(d):
    return all(w.number == 0 for w in d.warning)


@pytest.mark.parametrize("name", ["realistic", "thesis"])
def test_parameter_sets_compile_named_and_rest_in_equilibrium(name):
    p = load_params(name)
    m = build_truck_spec(p).compile()
    for objtype, count in ((mujoco.mjtObj.mjOBJ_BODY, m.nbody), (mujoco.mjtObj.mjOBJ_JOINT, m.njnt),
                           (mujoco.mjtObj.mjOBJ_TENDON, m.ntendon), (mujoco.mjtObj.mjOBJ_ACTUATOR, m.nu),
                           (mujoco.mjtObj.mjOBJ_SENSOR, m.nsensor), (mujoco.mjtObj.mjOBJ_SITE, m.nsite)):
        start = 1 if objtype == mujoco.mjtObj.mjOBJ_BODY else 0  # the world body
        for i in range(start, count):
            assert mujoco.mj_id2name(m, objtype, i), f"unnamed {objtype.name} {i}"
    # the total mass is the parameter set's (frame, lumped, axles, cab, seat, driver)
    drv = p.driver.build().total_mass
    expect = p.sprung_mass + p.unsprung_mass + drv
    assert float(np.sum(m.body_mass)) == pytest.approx(expect, rel=1e-9)


def _road(seed, length=80.0):
    return generate_road("C", length=length, dx=0.05, seed=seed)


def test_rough_road_run_is_warning_free_and_bit_identical():
    runs = []
    for _ in range(2):
        sim = TruckSimulation(load_params("realistic"), _road(7), speed=60 / 3.6, duration=1.5)
        s = sim.run()
        assert _no_warnings(sim.data)
        runs.append(s)
    for n in runs[0].names:
        np.testing.assert_array_equal(runs[0][n], runs[1][n])
    # the road did excite the truck (not a test that cannot fail)
    assert np.std(runs[0]["seat_acc_z"]) > 0.01
    assert np.std(runs[0]["frame_mid_acc_z"]) > 0.05


def test_asset_files_compile_and_hold_the_static_keyframe():
    for f in ("truck.xml", "scene_demo_road.xml", "rigid_6x4.xml", "tractor_semitrailer.xml"):
        m = mujoco.MjModel.from_xml_path(str(ASSET_DIR / f))
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, m.key("static").id)
        mujoco.mj_step(m, d, 1000)
        assert _no_warnings(d)
        assert np.max(np.abs(d.qvel)) < 1e-4  # it stays at rest: the keyframe is the equilibrium


@pytest.mark.parametrize("name", ["realistic", "rigid-6x4", "tractor-semitrailer"])
def test_checked_in_truck_xml_is_the_builders(name):
    from truckride.truck.export import LAYOUT_FILES

    m_file = mujoco.MjModel.from_xml_path(str(ASSET_DIR / LAYOUT_FILES[name]))
    m_new = build_truck_spec(load_params(name)).compile()
    assert (m_file.nbody, m_file.nv, m_file.nu, m_file.ntendon, m_file.nsensor) == (
        m_new.nbody, m_new.nv, m_new.nu, m_new.ntendon, m_new.nsensor)
    # MjSpec.to_xml writes 6 significant digits
    for a, b in ((m_file.body_mass, m_new.body_mass), (m_file.jnt_stiffness, m_new.jnt_stiffness),
                 (m_file.tendon_stiffness, m_new.tendon_stiffness), (m_file.actuator_biasprm, m_new.actuator_biasprm)):
        np.testing.assert_allclose(a, b, rtol=1e-5, err_msg="run python -m truckride.truck.export")


def test_bad_input_is_one_line_error():
    p = load_params("realistic")
    with pytest.raises(InputError, match="speed must be a finite number > 0 m/s, got 0"):
        TruckSimulation(p, None, speed=0.0, duration=1.0)
    with pytest.raises(InputError, match="road too short"):
        TruckSimulation(p, to_heightfield(_road(1, 30.0)), speed=20.0, duration=5.0)
    with pytest.raises(InputError, match="time step 0.0005 s must divide the control period 0.0007 s"):
        TruckSimulation(p, None, speed=10.0, duration=1.0, control_period=7e-4, options=BuildOptions(timestep=5e-4))
    for bad in (0.0, -1e-3, float("nan")):
        with pytest.raises(InputError, match="timestep must be in"):
            TruckSimulation(p, None, speed=10.0, duration=1.0, options=BuildOptions(timestep=bad))
    with pytest.raises(InputError, match="n_segments must be an integer >= 1, got 0"):
        BuildOptions(n_segments=0)
    with pytest.raises(InputError, match="unknown integrator 'verlet'"):
        BuildOptions(integrator="verlet")


def test_thesis_set_starts_in_equilibrium_on_a_rough_road():
    """The thesis's 50 kg axles deflect their tires only ~8 mm statically, less than the road's
    local relief: the equilibrium solve must not start from (or stop at) a lifted tire."""
    sim = TruckSimulation(load_params("thesis"), to_heightfield(_road(1, 100.0)), speed=60 / 3.6, duration=1.0)
    res = sim.reset()
    assert res.residual < 1e-3
    assert np.all(sim.data.actuator_force[sim.tires.act] > 0)
    s = sim.run()
    assert _no_warnings(sim.data) and np.isfinite(s["seat_acc_z"]).all()


def test_builder_reads_the_3d_parameter_fields():
    """Ride height, anti-roll rate, cab mount track, frame roll inertia and lumped y come from the
    parameters (changing each changes the compiled model where it should)."""
    import dataclasses

    p = load_params("realistic")
    m = build_truck_spec(p).compile()
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    r = p.axles[0].tire.radius
    # frame axis stands height_above_axles above the axle centres in the drawn geometry
    assert d.xpos[m.body("frame_seg00").id][2] - d.xpos[m.body("axle_front").id][2] == pytest.approx(
        p.frame.height_above_axles, abs=1e-9)
    assert d.xpos[m.body("axle_front").id][2] == pytest.approx(r, abs=1e-9)
    assert m.jnt_stiffness[m.joint("axle_rear_roll").id] == p.axles[1].suspension.anti_roll_rate
    tank = m.body("lumped_fuel_tank")
    assert tank.pos[1] == {lm.name: lm for lm in p.lumped}["fuel_tank"].y
    fr = dataclasses.replace(p.frame, roll_inertia_per_length=8.0, height_above_axles=0.5)
    cab = dataclasses.replace(p.cab, mount_track=1.0)
    m2 = build_truck_spec(p.replace(frame=fr, cab=cab)).compile()
    seg_mass = m2.body_mass[m2.body("frame_seg03").id]
    assert m2.body_inertia[m2.body("frame_seg03").id][0] == pytest.approx(8.0 * seg_mass / (p.frame.mass / p.frame.length),
                                                                          rel=1e-9)
    d2 = mujoco.MjData(m2)
    mujoco.mj_kinematics(m2, d2)
    assert d2.xpos[m2.body("frame_seg00").id][2] - d2.xpos[m2.body("axle_front").id][2] == pytest.approx(0.5, abs=1e-9)
    # the cab mount tendons' roll lever arm is half the mount track
    t = m2.tendon("cab_mount_front_L").id
    roll_dof = m2.joint("cab_roll").dofadr[0]
    adr, num = m2.tendon_adr[t], m2.tendon_num[t]
    coefs = {int(m2.wrap_objid[k]): float(m2.wrap_prm[k]) for k in range(adr, adr + num)}
    assert coefs[int(m2.joint("cab_roll").id)] == pytest.approx(0.5, abs=1e-9) and roll_dof >= 0


def test_item_centred_frame_layout_builds_a_truck_with_items_at_segment_centres():
    """BuildOptions(frame_layout="item_centred"): every lumped item's body sits at the centre of
    its frame segment (welded at x = −L_s/2 in the segment frame), the segment is L/N long, the
    total mass is unchanged, and the truck starts at rest in equilibrium and steps warning-free
    on a rough road.  The default layout stays "equal" (truck.xml: the test above)."""
    p = load_params("realistic")
    assert BuildOptions().frame_layout == "equal"
    opt = BuildOptions(n_segments=20, frame_layout="item_centred")
    m = build_truck_spec(p, opt).compile()
    from truckride.flex_chassis.mjcf_frame import segment_at, segment_edges

    seg_len = p.frame.length / 20
    edges = segment_edges(p.frame.length, 20, "item_centred", [lm.x for lm in p.lumped])
    for lm in p.lumped:
        i = segment_at(edges, lm.x)
        # the spread payload is one piece per segment: the one on the segment holding its centre
        b = m.body(f"lumped_{lm.name}" if lm.length == 0 else f"lumped_{lm.name}_seg{i:02d}")
        assert m.body(int(b.parentid[0])).name == f"frame_seg{i:02d}", lm.name
        assert b.pos[0] == pytest.approx(-seg_len / 2, abs=1e-9), lm.name  # at the segment centre
        assert m.body_mass[m.body(f"frame_seg{i:02d}").id] == pytest.approx(p.frame.mass / 20, rel=1e-9), lm.name
    m_eq = build_truck_spec(p).compile()
    assert float(np.sum(m.body_mass)) == pytest.approx(float(np.sum(m_eq.body_mass)), rel=1e-12)
    sim = TruckSimulation(p, to_heightfield(_road(2, 60.0)), speed=15.0, duration=0.5, options=opt)
    assert sim.reset().residual < 1e-3
    s = sim.run()
    assert _no_warnings(sim.data) and np.isfinite(s["seat_acc_z"]).all()
    with pytest.raises(InputError, match="unknown frame_layout 'centred'; allowed: equal, item_centred"):
        BuildOptions(frame_layout="centred")
    with pytest.raises(InputError, match="frame_layout 'item_centred' needs scheme 'equal', got scheme 'half_end'"):
        BuildOptions(frame_layout="item_centred", scheme="half_end")
