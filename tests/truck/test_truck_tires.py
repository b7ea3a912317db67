"""Road-follower tires: criteria (a)-(c) of issue 4.

(a) static deflection and vertical rate within 2 % of the parameters (rate by finite
    differences of the compiled model's tire force, deflection from the solved equilibrium);
(b) on a flat heightfield at 80 km/h the tire force varies by < 2 % (std/mean) and adds
    < 0.01 m/s^2 to the seat's Wk-weighted a_w;
(c) the road each tire sees is the heightfield under it: against MuJoCo's own surface by ray
    casting (mj_ray, independent of the sampler) and against the road profile under the hubs.
"""

import mujoco
import numpy as np
import pytest

from truckride.comfort import rms, weight
from truckride.params import GRAVITY, load_params
from truckride.terrain import RoadProfile, to_heightfield
from truckride.truck.builder import build_truck_spec
from truckride.truck.options import BuildOptions
from truckride.truck.road import HFieldSampler
from truckride.truck.simulate import TruckSimulation

PARAMS = load_params("realistic")
ROAD_ONLY = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)  # geom group 0: the road (truck geoms are group 2)


@pytest.fixture(scope="module")
def flat_run():
    sim = TruckSimulation(PARAMS, None, speed=80 / 3.6, duration=3.0)
    return sim, sim.run()


def test_static_tire_load_deflection_and_rate(flat_run):
    sim, _ = flat_run
    sim.reset()
    m, d = sim.model, sim.data
    f = d.actuator_force[sim.tires.act].copy()
    # statics: the tires carry the whole truck (exact up to the equilibrium tolerance)
    total = float(m.body_subtreemass[m.body("frame_seg00").id]) * GRAVITY
    assert f.sum() == pytest.approx(total, rel=1e-6)
    for k, a in enumerate(sim.corners):
        axle = next(ax for ax in PARAMS.axles if a.startswith(ax.name + "_"))
        kt = axle.tire.stiffness * axle.tire.count_per_side
        hub_z = d.site_xpos[sim.tires.site[k], 2]
        deflection = sim.tires.r0[k] + sim.tires.z_road[k] - hub_z
        assert deflection == pytest.approx(f[k] / kt, rel=0.02)
        # vertical rate: dF/dz of the hub by moving the axle slide (both hubs move together)
        dof = m.joint(f"axle_{axle.name}_z").dofadr[0]
        q0 = d.qpos.copy()
        fs = []
        for dz in (1e-4, -1e-4):
            d.qpos[:] = q0
            d.qpos[m.jnt_qposadr[m.joint(f"axle_{axle.name}_z").id]] += dz
            mujoco.mj_forward(m, d)
            fs.append(d.actuator_force[sim.tires.act[k]])
        d.qpos[:] = q0
        mujoco.mj_forward(m, d)
        assert -(fs[0] - fs[1]) / 2e-4 == pytest.approx(kt, rel=0.02), (a, dof)
    # the front/rear split matches the rigid-body statics of the parameter set (the flexible
    # frame redistributes a little: 2 %)
    front = f[:2].sum() / GRAVITY
    assert front == pytest.approx(7000.0, rel=0.02)  # realistic.toml: 7.0 t front axle


def test_flat_road_tire_force_is_steady(flat_run):
    _, s = flat_run
    for c in ("front_L", "front_R", "rear_L", "rear_R"):
        f = s[f"tire_{c}_force"]
        assert np.std(f) / np.mean(f) < 0.02
    aw = rms(weight(s["seat_acc_z"], s.fs, "Wk"))
    assert aw < 0.01
    # speed held: steady-state error < 1 %
    assert np.max(np.abs(s["speed"] / (80 / 3.6) - 1)) < 0.01


def _sine_profile():
    x = np.arange(0.0, 80.0, 0.05)
    zl = 0.02 * np.sin(2 * np.pi * x / 3.0)
    zr = 0.015 * np.sin(2 * np.pi * x / 4.0 + 1.0)
    return RoadProfile(x, zl, zr, meta={"track_width": 2.0})


def test_sampler_matches_mujoco_surface_by_ray_casting():
    hf = to_heightfield(_sine_profile(), cell_y=0.25)
    ts = build_truck_spec(PARAMS, road=hf, driver=False)
    m = ts.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    s = HFieldSampler.from_model(m)
    rng = np.random.default_rng(4)
    x = rng.uniform(hf.x[0] + 0.1, hf.x[-1] - 0.1, 200)
    y = rng.uniform(-1.3, 1.3, 200)
    gid = m.geom("road").id
    geomid = np.zeros(1, dtype=np.int32)
    z_ray = np.empty(200)
    for i in range(200):
        top = 5.0
        dist = mujoco.mj_ray(m, d, np.array([x[i], y[i], top]), np.array([0, 0, -1.0]), None, 1, -1, geomid)
        assert geomid[0] == gid
        z_ray[i] = top - dist
    np.testing.assert_allclose(s.height(x, y), z_ray, atol=1e-6)  # float32 data: µm


def test_tires_see_the_road_under_their_hubs():
    prof = _sine_profile()
    sim = TruckSimulation(PARAMS, to_heightfield(prof, cell_y=0.25), speed=15.0, duration=2.0, driver=False,
                          tire_model="point")
    s = sim.run()
    # reference: MuJoCo's own surface under the hub (ray cast), every 20th sample
    m, d = sim.model, mujoco.MjData(sim.model)
    mujoco.mj_forward(m, d)
    geomid = np.zeros(1, dtype=np.int32)
    for a in PARAMS.axles:
        for side, sg in (("L", 1.0), ("R", -1.0)):
            yh = sim.hub_y[sim.corners.index(f"{a.name}_{side}")]  # the road is scheduled at the static hub y
            assert yh == pytest.approx(sg * a.track_width / 2, abs=5e-3)  # static roll: mm
            xh = s[f"hub_{a.name}_{side}_x"]
            assert xh[-1] - xh[0] == pytest.approx(15.0 * 2.0, rel=0.01)  # it really drove 30 m
            got = s[f"road_{a.name}_{side}"]
            # a twin pair follows the mean of its tires' tracks at ± half the dual spacing
            o = float(sim.twin_half[sim.corners.index(f"{a.name}_{side}")])
            ys = (yh - o, yh + o) if o > 0 else (yh,)
            for k in range(0, xh.size, 20):
                ref = np.mean([5.0 - mujoco.mj_ray(m, d, np.array([xh[k], y, 5.0]), np.array([0, 0, -1.0]),
                                                   ROAD_ONLY, 1, -1, geomid) for y in ys])
                # float32 heightfield data: µm
                assert got[k] == pytest.approx(ref, abs=2e-6)
            # and it is the profile's track where the heightfield holds the track flat (front
            # tires at ±1.025 m inside the ±0.2 m tire band; the rear twins' outer tire at ±1.10 m
            # inside it, the inner one at ±0.75 m in a cell blended towards the other track)
            track = prof.z_left if side == "L" else prof.z_right
            if a.name == "front":
                np.testing.assert_allclose(got, np.interp(xh, prof.x, track), atol=1e-6)


def test_scalar_fast_path_equals_vectorised_sampler():
    rng = np.random.default_rng(5)
    data = rng.random((9, 13)).astype(np.float32)
    s = HFieldSampler(data=data, x0=-3.0, y0=-1.0, dx=0.5, dy=0.25, z0=0.2, scale=0.3)
    x = rng.uniform(-4.0, 4.0, 300)  # also outside the field: clamped to its edge alike
    y = rng.uniform(-1.5, 1.5, 300)
    z, sx, _ = s.height_slope(x, y)
    for i in range(300):
        zi, sxi = s.height_slope_at(float(x[i]), float(y[i]))
        # the vectorised path differences the float32 data in float32, the scalar one in float64
        assert zi == pytest.approx(z[i], abs=1e-7) and sxi == pytest.approx(sx[i], abs=1e-6)


def test_tire_lifts_off_over_a_step_down_and_never_pulls():
    """A 10 cm step down at 80 km/h: the wheels leave the road (force 0, not negative: the
    actuator's force range is the lift-off) and land again."""
    x = np.arange(0.0, 80.0, 0.05)
    z = np.where(x > 30.0, -0.10, 0.0)
    prof = RoadProfile(x, z, z, meta={"track_width": 2.0})
    sim = TruckSimulation(PARAMS, to_heightfield(prof, cell_y=0.25), speed=80 / 3.6, duration=2.0, driver=False)
    s = sim.run()
    f = s["tire_front_L_force"]
    assert f.min() == 0.0 and np.all(f >= 0.0)
    airborne = np.flatnonzero(f == 0.0)
    assert 0.005 < airborne.size * s.dt < 0.2  # briefly in the air
    assert f[-1] > 0.5 * f[0]  # and back on the road


def test_tandem_rear_axle_builds_and_carries_the_truck():
    import dataclasses

    front, rear = PARAMS.axles
    r1 = dataclasses.replace(rear, name="rear1", x=rear.x - 0.65)
    r2 = dataclasses.replace(rear, name="rear2", x=rear.x + 0.65)
    p3 = PARAMS.replace(axles=(front, r1, r2))
    sim = TruckSimulation(p3, None, speed=15.0, duration=0.5)
    sim.reset()
    m, d = sim.model, sim.data
    assert len(sim.corners) == 6
    f = d.actuator_force[sim.tires.act]
    assert f.sum() == pytest.approx(float(m.body_subtreemass[m.body("frame_seg00").id]) * GRAVITY, rel=1e-6)
    s = sim.run()
    assert all(w.number == 0 for w in sim.data.warning) and s["tire_rear2_R_force"].min() > 0


def test_tire_enveloping_filters_a_sine_road_by_sinc():
    """Contact patch ℓ = 0.25 m (fixed-footprint enveloping, Cebon 1999 ch. 5): the road each tire
    follows is the patch mean, which passes a wavelength λ with gain sinc(ℓ/λ) = sin(πℓ/λ)/(πℓ/λ) and
    no phase (closed form): 0.9886 for the left track's 3 m, 0.9936 for the right's 4 m.  Tolerance 1e-3
    of the amplitude: the heightfield is the sine's piecewise-linear interpolant at 0.05 m cells, whose
    mean over a patch differs from the sine's by up to (π dx/λ)²/6 ≈ 5e-4 of the amplitude (λ = 3 m)."""
    prof = _sine_profile()
    ell = 0.25
    sim = TruckSimulation(PARAMS, to_heightfield(prof, cell_y=0.25), speed=15.0, duration=2.0, driver=False,
                          tire_patch=ell)
    s = sim.run()
    assert s.meta["tire_patch_m"] == ell
    for lam, amp, ph, c in ((3.0, 0.02, 0.0, "front_L"), (4.0, 0.015, 1.0, "front_R")):
        x = s[f"hub_{c}_x"]
        gain = np.sin(np.pi * ell / lam) / (np.pi * ell / lam)
        np.testing.assert_allclose(s[f"road_{c}"], gain * amp * np.sin(2 * np.pi * x / lam + ph), atol=1e-3 * amp)
    point = TruckSimulation(PARAMS, to_heightfield(prof, cell_y=0.25), speed=15.0, duration=2.0, driver=False,
                            tire_model="point").run()
    g3 = np.sin(np.pi * ell / 3.0) / (np.pi * ell / 3.0)
    assert np.std(s["road_front_L"]) / np.std(point["road_front_L"]) == pytest.approx(g3, rel=2e-3)


def test_tire_patch_refused_when_out_of_range_or_live():
    from truckride.errors import InputError

    with pytest.raises(InputError, match="tire_patch must be"):
        TruckSimulation(PARAMS, None, speed=15.0, duration=1.0, tire_patch=-0.1)
    sim = TruckSimulation(PARAMS, None, speed=15.0, duration=1.0, tire_patch=0.2, driver=False)
    with pytest.raises(InputError, match="tire model 'patch' .*needs the scheduled road"):
        sim.run(scheduled_road=False)
    with pytest.raises(InputError, match="tire model 'radial' takes none"):
        TruckSimulation(PARAMS, None, speed=15.0, duration=1.0, tire_patch=0.2, tire_model="radial")
    with pytest.raises(InputError, match="needs tire_patch > 0"):
        TruckSimulation(PARAMS, None, speed=15.0, duration=1.0, tire_model="patch")
    with pytest.raises(InputError, match="unknown tire model"):
        TruckSimulation(PARAMS, None, speed=15.0, duration=1.0, tire_model="swift")


def test_radial_spring_tire_agrees_on_long_waves_and_bridges_a_cleat():
    """The radial-spring envelope (truckride.terrain.envelope) against the point follower: on a
    class C road at 80 km/h the seat responds to waves far longer than the 0.35-0.40 m contact
    length, so seat z a_w agrees within 3 % (measured ~1 %); over a 30 mm x 30 mm cleat at 30 km/h
    the point follower's rear axle sees a ~100 m/s^2 spike and the radial tire less than a fifth."""
    from truckride.comfort import evaluate
    from truckride.terrain import apply_events, generate_road, parse_event

    p = load_params("realistic")
    V, T = 80 / 3.6, 6.0
    hf = to_heightfield(generate_road("C", length=V * T + 20, dx=0.05, seed=3), cell_y=0.25)
    aw = {}
    for tm in ("point", "radial"):
        # like for like: the enveloping tire would bring the longitudinal forces by default, which move
        # seat z by ~3 % themselves (point 0.653 / 0.634, radial 0.650 / 0.631 m/s^2 without / with)
        s = TruckSimulation(p, hf, speed=V, duration=T, tire_model=tm,
                            options=BuildOptions(tire_fx=False)).run(leaf_forces=False).after(1.0)
        aw[tm] = evaluate(s["seat_acc_z"], s.fs, axis="z", spectrum=False).a_w
    assert aw["radial"] == pytest.approx(aw["point"], rel=0.03)
    V, T = 30 / 3.6, 5.0
    road = generate_road("A", length=V * T + 20, dx=0.02, seed=1)
    hf = to_heightfield(apply_events(road, [parse_event("cleat:height=0.03,length=0.03,at=25")]), cell_y=0.25)
    peak = {tm: np.max(np.abs(TruckSimulation(p, hf, speed=V, duration=T, tire_model=tm).run(
        leaf_forces=False)["axle_rear_acc_z"])) for tm in ("point", "radial")}
    assert peak["point"] > 50.0 and peak["radial"] < 0.2 * peak["point"]
