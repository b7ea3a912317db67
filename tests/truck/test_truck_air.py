"""Air-sprung axles in the MuJoCo truck (truckride.truck.subsystems.air, components.AirSprings,
kernels.air_springs) against the closed forms of truckride.suspension.air_spring.

The test truck is the realistic set with its rear axle on 2 bags per side, design load = the
axle's static load (tests/truck/_air_truck.py).
"""

import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from truckride.errors import InputError
from truckride.params.air_spring import LevellingValveParams
from truckride.suspension import air_spring as law
from truckride.terrain import generate_road, to_heightfield
from truckride.truck.engines.compiled import run_compiled
from truckride.truck.engines.loop import run_loop
from truckride.truck.kernels import air_springs, compiled
from truckride.truck.setup import TruckSetup

sys.path.insert(0, str(Path(__file__).parent))
from _air_truck import BAGS, air_truck  # noqa: E402

V, T = 60 / 3.6, 1.5


def _setup(params, **kw):
    kw.setdefault("speed", 1.0)
    kw.setdefault("duration", 2.0)
    s = TruckSetup(params, kw.pop("road", None), **kw)
    s.reset()
    return s


def _bag_force(s, dx, h):
    """The rear corners' bag force [N] after moving axle_rear_z by ``dx`` from equilibrium and
    stepping the gas law once over ``h`` (qvel 0: the tendon lengths as MuJoCo computes them)."""
    return _pair_forces(s, {"axle_rear_z": dx}, h, expect_x=dx)


@pytest.mark.parametrize("slope", [0.0, 0.02])
def test_static_rate_in_the_built_truck(slope):
    """Rate of the bags as the built truck sees them, by a central difference of ±0.1 mm (the
    second-order remainder (δ A/V)² ≈ 1e-7 of the rate): the slow limit (one step of 1000 s: the
    pipe has equalised bag and reservoir, eq. (9) exactly) is n p A²/(V_b + V_r) + (p − p_atm) a1,
    the fast limit (a step of 1e-12 s: no gas crosses the pipe) n p A²/V_b + (p − p_atm) a1, per bag
    × 2 bags (eq. 5 of the law), at the pressure the equilibrium charged; asserted to 1e-6."""
    params, spring = air_truck(valve=None, area_slope=slope)
    s = _setup(params)
    a = s.air
    assert list(a.rows) == [2, 3]
    k_side = params.axles[-1].air_rate / 2
    np.testing.assert_allclose(a.k, k_side, rtol=1e-12)  # the tendon carries the linearised bags
    p = a.pressures() + law.P_ATM  # at x = 0: F0 / (2 A0) gauge
    np.testing.assert_allclose(p - law.P_ATM, a.state[1] / (BAGS * spring.effective_area), rtol=1e-12)
    dx = 1e-4
    for h, vol in ((1e3, spring.volume + spring.reservoir_volume), (1e-12, spring.volume)):
        rate = (_bag_force(s, dx, h) - _bag_force(s, -dx, h)) / (2 * dx)
        want = BAGS * law.static_rate(p, spring.effective_area, vol, slope, spring.polytropic_index)
        np.testing.assert_allclose(rate, want, rtol=1e-6)
    # at the design pressure the slow rate is the tendon's: the linear models' air spring
    assert BAGS * spring.static_rate() == pytest.approx(k_side, rel=1e-12)


def test_equilibrium_is_unchanged_by_the_gas_law():
    """At rest on a flat road the bag motors stay at the charge's round-off (the bags carry exactly
    the linear equilibrium's loads: u = 0 at x = 0), and 1 s of the loop moves the suspension
    tendons by less than 1 µm (the equilibrium solve's residual, 1e-3 N, on the softest rate)."""
    params, _ = air_truck()
    s = _setup(params, duration=1.0)
    L_start = s.data.ten_length[s.adr.leaf_ids].copy()
    rec = run_loop(s, 1.0)
    assert np.max(np.abs(rec.leaf_friction[:, 2:])) < 1e-3  # the bag motors [N]
    assert np.max(np.abs(s.data.ten_length[s.adr.leaf_ids] - L_start)) < 1e-6


def test_levelling_after_a_load_step():
    """A load step on the frame over the rear axle sinks the bags; the valve (±5 mm band, 2 g/s per
    bag) fills until the height is back at the band's edge.  Against eq. (10) of the law with the
    per-bag loads before (the charge) and after (the bags' force at the end): the levelling time
    within 0.5 s, later, never earlier — the body lags its quasi-static height while the valve
    fills (the bounce mode's 2ζ/ω, ≈ 0.1–0.4 s: gas added while the body still sinks), which the
    quasi-static closed form leaves out; the gas in bags and reservoirs equals the polytrope's mass
    at the end state (both chambers at one pressure, p = p_atm + F/(2 A)) to 1e-6 (8 s after the
    valve closed, bag and reservoir still differ by ~1e-7 of the pressure, measured)."""
    valve = LevellingValveParams(dead_band=0.005, flow_rate=0.002)
    params, spring = air_truck(valve=valve)
    s = _setup(params, duration=14.0)
    m, d, a = s.model, s.data, s.air
    L0, F0, gas, x, u = a.state
    M0 = gas.sum(axis=1)
    site = m.site("frame_rear_imu")
    mujoco.mj_applyFT(m, d, np.array([0.0, 0.0, -8000.0]), np.zeros(3), d.site_xpos[site.id].copy(),
                      int(site.bodyid[0]), d.qfrc_applied)
    n = int(round(12.0 / s.control_period))
    M = np.empty((n, a.size))
    X = np.empty((n, a.size))
    for k in range(n):
        s.step_period()
        M[k], X[k] = gas.sum(axis=1), x
    F1 = F0 + a.k * x - u
    assert np.all(F1 > F0 + 3000.0)  # the step reached the bags
    P1 = spring.packed(valve)
    for i in range(a.size):
        last = np.nonzero(np.diff(M[:, i]) != 0.0)[0][-1] + 1  # the period of the valve's last flow
        t_meas = (last + 1) * s.control_period
        t_want = law.levelling_time(P1, F0[i] / BAGS, F1[i] / BAGS)
        print(f"levelling corner {i}: measured {t_meas:.3f} s, eq. (10) {t_want:.3f} s")
        assert t_want <= t_meas <= t_want + 0.5, (t_meas, t_want)
        assert X[last, i] == pytest.approx(valve.dead_band, abs=2e-4)  # closed at the band's edge
        p1 = law.P_ATM + F1[i] / (BAGS * spring.effective_area)  # a1 = 0
        vb = law.bag_volume(x[i], spring.volume, spring.effective_area)
        m1 = BAGS * law.gas_mass(p1, vb + spring.reservoir_volume, P1)
        assert M[-1, i] == pytest.approx(m1, rel=1e-6)
        assert M[-1, i] - M0[i] > 0


def _road(seed):
    return to_heightfield(generate_road("C", length=V * T + 20, dx=0.05, seed=seed), cell_y=0.25)


def test_air_drive_is_reproducible_and_the_loop_equals_the_compiled_engine():
    """A drive over an ISO class C road: the same seed twice gives the same record bit for bit, and
    the compiled kernel (which inlines the same gas law after the same mj_step) equals the Python
    loop bit for bit (tolerance 0), bag motors included; the gas law acts (its remainder reaches
    more than 100 N on this road)."""
    params, _ = air_truck()
    s1 = TruckSetup(params, _road(3), speed=V, duration=T)
    r1 = run_loop(s1)
    s2 = TruckSetup(params, _road(3), speed=V, duration=T)
    r2 = run_loop(s2)
    assert np.array_equal(r1.sensordata, r2.sensordata)
    assert np.array_equal(r1.leaf_friction, r2.leaf_friction)
    rc = run_compiled(s1)
    assert rc.engine == "compiled"
    assert np.array_equal(rc.sensordata, r1.sensordata)
    assert np.array_equal(rc.leaf_friction, r1.leaf_friction)
    assert np.abs(r1.leaf_friction[:, 2:]).max() > 100.0


def test_rollout_refuses_an_air_truck_and_auto_picks_compiled():
    """A truck whose only stepped law is the air springs' (Coulomb leaves, no lateral freedom): the
    open-loop rollout refuses it, naming the air springs; ``auto`` takes the compiled engine."""
    from truckride.params import load_params
    from truckride.truck.engines.registry import pick
    from truckride.truck.engines.rollout import run_rollout

    base = load_params("realistic").without_lateral().without_longitudinal_slip().with_leaf_friction("coulomb")
    params, _ = air_truck(base)
    s = TruckSetup(params, None, speed=V, duration=0.2)
    assert s.leaves is None and "air springs" in s.stepped
    with pytest.raises(InputError, match="air springs"):
        run_rollout(s)
    assert pick(s).name == "compiled"


def test_air_axle_is_built_on_the_axle_station():
    """The bag's tendon carries no friction loss, the linearised rate and the static preload
    −½W/k; the corner has a damper and a bag motor on it; a leaf axle is refused by the builder."""
    params, _ = air_truck()
    from truckride.truck.builder import build_truck_spec

    ts = build_truck_spec(params)
    m = ts.compile()
    for side in "LR":
        t = m.tendon(f"leaf_rear_{side}").id
        assert m.tendon_frictionloss[t] == 0.0
        assert m.tendon_stiffness[t] == pytest.approx(params.axles[-1].air_rate / 2, rel=1e-12)
        W = ts.static_loads["rear"]
        assert m.tendon_lengthspring[t, 0] == pytest.approx(-0.5 * W / m.tendon_stiffness[t], rel=1e-12)
        for nm in (f"damper_rear_{side}", f"air_rear_{side}"):
            assert m.actuator_trnid[m.actuator(nm).id, 0] == t
    from types import SimpleNamespace

    from truckride.truck.subsystems.air import add_air_spring

    with pytest.raises(InputError, match="no air_spring"):
        add_air_spring(None, SimpleNamespace(params=params.axles[0]), None, None, "L", 1.0)


def _pair_forces(s, moves, h, expect_x=None):
    """The air corners' bag forces after moving the joints ``moves`` {joint: dq} from equilibrium
    and one gas step over ``h`` (qvel 0); ``expect_x``: the compression every corner's tendon must
    read [m] (the tendon is the bag's compression)."""
    m = s.model
    d = mujoco.MjData(m)
    d.qpos[:] = s.data.qpos
    for j, dq in moves.items():
        d.qpos[m.joint(j).qposadr[0]] += dq
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    mujoco.mj_tendon(m, d)
    a = s.air
    L0, F0, gas, _, _ = a.state
    x, u, ctrl = np.zeros(a.size), np.zeros(a.size), np.zeros(m.nu)
    compiled(air_springs)(d.ten_length, np.zeros(m.nv), a.lcoef, h, a.ten_ids, L0, a.k, F0, gas.copy(), a.P, a.pairs,
                          ctrl, a.act, x, u)
    if expect_x is not None:
        np.testing.assert_allclose(x, expect_x, rtol=1e-12, atol=1e-15)
    return F0 + a.k * x - u  # the tendon spring + the bag motor, pushing apart: the gas force


def test_air_bogie_shares_one_pressure():
    """An air bogie (rigid-6x4's tandem on bags, no valves): each side's two corners are one
    chamber.  Opposite compressions ±δ of its axles change no force (one pressure over a constant
    total volume, a1 = 0: exactly, to the round-off, < 1e-6 of the bounce rate) while equal ones
    see the single corner's slow rate n p A²/(V_b + V_r) × 2 bags (1e-6, as the single axle); the
    charge puts both at one pressure, the pressures stay equal through a drive (1e-12) and no gas
    is lost or made (1e-12 of the total)."""
    from _air_truck import air_bogie_truck

    params, spring = air_bogie_truck()
    s = _setup(params, duration=1.0)
    a = s.air
    assert a.pairs.tolist() == [[0, 2], [1, 3]]  # rear1_L with rear2_L, rear1_R with rear2_R
    p = a.pressures()
    assert p[0] == p[2] and p[1] == p[3]
    dx = 1e-4
    bounce = (_pair_forces(s, {"axle_rear1_z": dx, "axle_rear2_z": dx}, 1e3)
              - _pair_forces(s, {"axle_rear1_z": -dx, "axle_rear2_z": -dx}, 1e3)) / (2 * dx)
    pitch = (_pair_forces(s, {"axle_rear1_z": dx, "axle_rear2_z": -dx}, 1e3)
             - _pair_forces(s, {"axle_rear1_z": -dx, "axle_rear2_z": dx}, 1e3)) / (2 * dx)
    want = BAGS * law.static_rate(p + law.P_ATM, spring.effective_area, spring.volume + spring.reservoir_volume,
                                  0.0, spring.polytropic_index)
    np.testing.assert_allclose(bounce, want, rtol=1e-6)
    assert np.abs(pitch).max() < 1e-6 * want.min()
    m0 = a.state[2][:, :2].sum()
    rec = run_loop(s, 1.0)
    p = a.pressures()
    assert p[0] == pytest.approx(p[2], rel=1e-12) and p[1] == pytest.approx(p[3], rel=1e-12)
    assert a.state[2][:, :2].sum() == pytest.approx(m0, rel=1e-12)
    assert np.all(np.isfinite(rec.sensordata))


def test_batch_of_air_trucks_equals_serial_compiled_runs():
    """Two air-sprung trucks (two road seeds) in the batch engine take the compiled fleet kernel
    (a stepped truck) and give each the serial compiled run's channels bit for bit, the leaf-force
    channel (bag gas force + damper) included."""
    from truckride.truck.engines.batch import run_batch_setups
    from truckride.truck.record import to_signals

    params, _ = air_truck()
    setups = [TruckSetup(params, _road(seed), speed=V, duration=0.5) for seed in (4, 5)]
    sigs = run_batch_setups(setups, duration=0.5)
    assert "compiled" in sigs[0].meta["engine"]
    for s, sig in zip(setups, sigs, strict=True):
        ref = to_signals(s, run_compiled(s, 0.5))
        for ch in ("leaf_rear_L_force", "leaf_front_R_force", "susp_rear_R_defl", "seat_acc_z"):
            assert np.array_equal(sig.channels[ch], ref.channels[ch]), ch
