"""Longitudinal tire forces from the road slope (BuildOptions.tire_fx, issue 12).

Reference: the road's normal force on a slope s has the fore-aft component F_x = −F_z s (to first
order in s); with the static load F_z0 the force is a column of the tire schedule, so every engine
steps it open-loop and they agree bit for bit.  Physics checks: zero on a flat road (the model
then equals the one without the forces, bit for bit); on a sine road F_x(t) = −F_z0 z'(x_hub(t))
exactly (the actuator's force is its control).  The force is the normal force on the effective
slope, so it acts through the hub; a driven axle's longitudinal slip force acts at the contact
point and damps the SAE leaf's axle wind-up (closed form below).
"""

import numpy as np
import pytest

from truckride.params import load_params
from truckride.terrain import RoadProfile, generate_road, to_heightfield
from truckride.truck.engines.compiled import run_compiled
from truckride.truck.engines.loop import run_loop
from truckride.truck.engines.rollout import run_rollout
from truckride.truck.options import BuildOptions
from truckride.truck.setup import TruckSetup

# the open-loop rollout steps the vertical / roll truck, Coulomb leaves; point followers (the slope
# and track checks below are the road's own)
P = load_params("realistic").open_loop().with_tire_envelope("point")
V = 60 / 3.6
FX = BuildOptions(tire_fx=True)


def _sine_road(amp=0.01, wavelength=2.0, length=80.0):
    x = np.arange(0.0, length, 0.02)
    z = amp * np.sin(2 * np.pi * x / wavelength)
    return to_heightfield(RoadProfile(x, z, z.copy(), {"kind": "sine", "track_width": 2.0}), cell_y=0.25)


def _first_energy_sensor(m) -> int:
    """sensordata address of the first energy-audit sensor (or the end)."""
    from truckride.truck.subsystems.sensors import ENERGY_PREFIX

    for i in range(m.nsensor):
        if m.sensor(i).name.startswith(ENERGY_PREFIX):
            return int(m.sensor_adr[i])
    return int(m.nsensordata)


def test_flat_road_gives_no_force_and_the_same_truck():
    a = TruckSetup(P, None, speed=V, duration=0.5, options=FX)
    b = TruckSetup(P, None, speed=V, duration=0.5)
    assert a.adr.fx_act.size == 4 and b.adr.fx_act.size == 0
    ra, rb = run_rollout(a, leaf_forces=False), run_rollout(b, leaf_forces=False)
    n0 = _first_energy_sensor(a.model)  # the energy audit's sensors (last) follow the actuators
    assert n0 == _first_energy_sensor(b.model)
    np.testing.assert_array_equal(ra.sensordata[:, :n0], rb.sensordata[:, :n0])
    np.testing.assert_array_equal(a.data.actuator_force[a.adr.fx_act], 0.0)


def test_force_is_minus_static_load_times_slope_on_a_sine_road():
    s = TruckSetup(P, _sine_road(), speed=V, duration=1.0, options=FX)
    s.reset()
    fz0 = s.data.actuator_force[s.tires.act].copy()
    assert np.all(fz0 > 1e4)
    hx, z, sx = s.road_schedule(1000)
    U = s.tire_controls(z, sx)
    np.testing.assert_array_equal(U[:, 4:], -fz0 * sx)
    # the slope the tires follow is the road's: z' = 2π A/λ cos(2π x/λ), to the field's sampling
    # (piecewise linear between nodes dx = 2 cm: the segment slope is off the tangent by up to
    # z'' dx/2, i.e. π dx/λ = 3.1 % of the peak slope)
    ref = 0.01 * 2 * np.pi / 2.0 * np.cos(2 * np.pi * hx / 2.0)
    assert np.max(np.abs(sx - ref)) < 0.035 * np.max(np.abs(ref))


def test_engines_agree_with_the_longitudinal_forces():
    from truckride.truck.semi_active import make_truck_plugin

    road = to_heightfield(generate_road("C", length=V * 1.5 + 20, dx=0.05, seed=4), cell_y=0.25)
    s = TruckSetup(P, road, speed=V, duration=1.0, options=FX)
    ref = run_loop(s)
    np.testing.assert_array_equal(run_rollout(s).sensordata, ref.sensordata)
    np.testing.assert_array_equal(run_compiled(s).sensordata, ref.sensordata)
    a = run_loop(s, plugin=make_truck_plugin(P, "skyhook", compiled=False)[0])
    b = run_compiled(s, plugin=make_truck_plugin(P, "skyhook")[0])
    np.testing.assert_array_equal(a.sensordata, b.sensordata)


def test_slope_force_acts_through_the_hub_and_the_slip_force_at_the_contact():
    """The normal force of a round tire on the effective slope passes through the wheel centre: the
    ``_fx`` motors sit on the hubs and put no moment on an axle's wind-up hinge (at the axle centre);
    a driven axle's slip springs (``_fxs``) act a loaded radius under the hub and wind it up by F R."""
    import mujoco

    R = load_params("realistic").with_tire_envelope("point")
    s = TruckSetup(R, None, speed=V, duration=0.5, options=FX)
    m, d = s.model, s.data
    s.reset()
    w = {a: int(m.joint(f"axle_{a}_windup").dofadr[0]) for a in ("front", "rear")}
    d.ctrl[s.adr.fx_act] = 1000.0
    mujoco.mj_forward(m, d)
    base = d.qfrc_actuator.copy()
    d.ctrl[s.adr.fx_act] = 0.0
    mujoco.mj_forward(m, d)
    dq = base - d.qfrc_actuator
    assert abs(dq[w["front"]]) < 1e-6 and abs(dq[w["rear"]]) < 1e-6
    # the slip springs: only on the driven rear axle, their moment on its wind-up = F_x · R
    assert [m.actuator(int(a)).name for a in s.springs.slip_act] == ["tire_rear_L_fxs", "tire_rear_R_fxs"]
    jac = np.zeros((3, m.nv))
    site = m.site("axle_rear_L_contact").id
    mujoco.mj_jacSite(m, d, jac, None, site)
    arm = jac[0, w["rear"]]  # ∂x_contact/∂θ = ŷ × (−R ẑ) · x̂ = −R: the contact a loaded radius under the hinge
    assert arm == pytest.approx(-R.axles[1].tire.radius, rel=1e-4)  # (the static pitch tilts it by ~1e-5)


def test_slip_damps_the_rear_windup_as_its_closed_form():
    """Wind-up of the driven rear axle rolling at 60 km/h, against one degree of freedom: the axle's
    pitch inertia I = m_u (0.15 m)² on the leaves' wind-up rate k_w = 2 k_v (L/2)², and per side the
    tires' carcass spring (k_x + c_x s) in series with the slip damper C_κ/V, both at the lever R
    (:func:`~truckride.truck.subsystems.tires.add_tire_slip`, eq. 1)::

        I s² + k_w + 2 R² (k_x + c_x s)(C_κ/V) s / (k_x + c_x s + (C_κ/V) s) = 0

    The root near the wind-up gives f_n = |s|/2π = 36.0 Hz, ζ = 0.158; the MuJoCo truck's rear
    wind-up mode (frame, axle heave and roll coupled in) is within 2 % in frequency and 10 % in ζ
    (measured 35.94 Hz, 0.1585).  Without the slip (standing tires, ``speed`` None) it was the
    undamped 24 Hz mode that made the frame's response wander with the drive's length."""
    from truckride.truck.leaf_sae import windup_rate
    from truckride.truck.modes import truck_modes

    R = load_params("realistic")
    a = R.axles[1]
    assert a.driven
    t = a.tire
    n = t.count_per_side
    inertia, kw = a.unsprung_mass * 0.15**2, windup_rate(a.suspension.spring_rate_per_side, a.suspension.leaf_length)
    kx, cx, cs, r = t.longitudinal_stiffness * n, t.longitudinal_damping * n, t.longitudinal_slip_stiffness * n / V, t.radius
    # I s² (k + c s + C s) + k_w (k + c s + C s) + 2 r² (k + c s) C s = 0, a cubic in s
    poly = (np.polymul([inertia, 0.0, kw], [cx + cs, kx]) + np.polyadd(np.zeros(4), 2 * r**2 * cs * np.array([0.0, cx, kx, 0.0])))
    roots = np.roots(poly)
    s0 = max((z for z in roots if z.imag > 1.0), key=lambda z: z.imag)
    f_ref, z_ref = abs(s0) / (2 * np.pi), -s0.real / abs(s0)
    modes = [md for md in truck_modes(R, f_max=80.0, speed=V) if md.label == "axle rear"]
    got = min(modes, key=lambda md: abs(md.frequency - f_ref))
    assert got.frequency == pytest.approx(f_ref, rel=0.02)
    assert got.damping_ratio == pytest.approx(z_ref, rel=0.10)
    assert got.damping_ratio > 0.05


def test_tire_fx_must_be_a_bool():
    from truckride.errors import InputError

    with pytest.raises(InputError, match="tire_fx"):
        BuildOptions(tire_fx="yes")


@pytest.mark.parametrize("kw, msg", [
    (dict(longitudinal_slip_stiffness=1e5), r"longitudinal_slip_stiffness = 100000 N needs a longitudinal_stiffness"),
    (dict(longitudinal_damping=3.0), r"longitudinal_damping = 3 N s/m needs a longitudinal_stiffness"),
    (dict(longitudinal_stiffness=-1.0), r"longitudinal_stiffness"),
    (dict(longitudinal_stiffness=8e5, longitudinal_slip_stiffness=0.0), r"longitudinal_slip_stiffness"),
])
def test_bad_longitudinal_tire_parameters_are_refused(kw, msg):
    from truckride.errors import InputError
    from truckride.params.vehicle import TireParams

    with pytest.raises(InputError, match=msg):
        TireParams(stiffness=1e6, **kw)
