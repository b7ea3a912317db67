"""The SAE three-link leaf (truckride.truck.leaf_sae): rates from its link-joint springs against the
closed form, the force-deflection loop in the running truck, stability at the default step.

References: eq. (2) of truckride.truck.leaf_sae (linearised 3-link with a rigid vertical shackle):
vertical rate k_v per leaf, wind-up rate 2 k_v (L/2)^2 per axle, whatever the SAE link fraction;
the parameter set (realistic.toml) for k_v, damping and friction.
"""

from pathlib import Path

import mujoco
import numpy as np
import pytest

from truckride.errors import InputError
from truckride.params import load_params
from truckride.terrain import generate_road
from truckride.truck.builder import build_truck_spec
from truckride.truck.leaf import identify_leaf
from truckride.truck.leaf_sae import joint_tendon_coefs, sae3_geometry, windup_rate
from truckride.truck.options import BuildOptions
from truckride.truck.simulate import TruckSimulation

P = load_params("realistic").with_leaf_friction("coulomb")  # the friction-loss leaf these tests identify
#: the realistic set with its box body welded to the frame as a spread payload (before issue 11 item 1):
#: the tests below that were measured on it keep its numbers
WELDED = load_params(str(Path(__file__).resolve().parents[1] / "data" / "realistic_welded_payload.toml"))
SAE = BuildOptions(leaf_model="sae3")  # the default; stated so the test keeps its meaning


def _stiffness(m, dof_names):
    """Generalised stiffness of the passive springs on the named dofs (others held): central
    differences of qfrc_passive [N/m, N·m/rad]; damping off by zero velocity."""
    d = mujoco.MjData(m)
    out = {}
    for name in dof_names:
        j = m.joint(name)
        q, v = int(j.qposadr[0]), int(j.dofadr[0])
        f = []
        for h in (1e-6, -1e-6):
            mujoco.mj_resetData(m, d)
            d.qpos[q] += h
            mujoco.mj_fwdPosition(m, d)
            mujoco.mj_fwdVelocity(m, d)
            f.append(d.qfrc_passive[v])
        out[name] = -(f[0] - f[1]) / 2e-6
    return out


def test_link_springs_give_the_vertical_and_windup_rates():
    m = build_truck_spec(P, SAE).compile()
    for a in P.axles:
        k = _stiffness(m, [f"axle_{a.name}_z", f"axle_{a.name}_windup"])
        # heave: both leaves' vertical rates (closed form 2 k_v = axle rate); wind-up: 2 k_v (L/2)^2
        assert k[f"axle_{a.name}_z"] == pytest.approx(a.suspension.spring_rate, rel=1e-6)
        kw = windup_rate(a.suspension.spring_rate_per_side, a.suspension.leaf_length)
        assert k[f"axle_{a.name}_windup"] == pytest.approx(kw, rel=1e-6)
    # realistic set: 3.2e5 (front: 2 x 250 kN/m x 0.8^2) and 5.625e5 N m/rad (rear)
    assert windup_rate(2.5e5, 1.6) == pytest.approx(3.2e5) and windup_rate(5e5, 1.5) == pytest.approx(5.625e5)


@pytest.mark.parametrize("fraction", [0.5, 2 / 3, 0.75, 0.9])
def test_rates_do_not_depend_on_the_link_fraction(fraction):
    """Eq. (2): the energy of the two joint springs k_theta = k_v l^2/2 is k_v w^2/2 + k_v (L/2)^2 phi^2/2."""
    kv, L = 2.5e5, 1.6
    g = sae3_geometry(L, link_fraction=fraction)
    psi_a, psi_b = joint_tendon_coefs(g, {"w": 1.0}, "phi", {}, {})
    kth = kv * g.link**2 / 2
    K = np.zeros((2, 2))
    for c in (psi_a, psi_b):
        J = np.array([c.get("w", 0.0), c.get("phi", 0.0)])
        K += kth * np.outer(J, J)
    np.testing.assert_allclose(K, np.diag([kv, kv * (L / 2) ** 2]), rtol=1e-12, atol=1e-6)


def test_geometry_refuses_a_clamp_longer_than_the_leaf():
    with pytest.raises(InputError, match="clamp_half_length must be < leaf_length/2"):
        sae3_geometry(0.3, clamp_half_length=0.2)


def test_windup_modes_at_their_closed_form_frequency():
    """Axle wind-up on 2 k_v (L/2)^2 with the axle's pitch inertia m (0.15 m)^2: front 22.7, rear 24.0 Hz
    (frame motion couples in weakly: 1 %).  On the welded-payload set: with the cargo body on mounts
    the lighter frame at the axles couples in more (front −5.7 %, measured with 50 MN/m plates)."""
    from truckride.truck.modes import truck_modes

    modes = truck_modes(WELDED, SAE, f_max=30.0, damped=False)
    for a in WELDED.axles:
        kw = windup_rate(a.suspension.spring_rate_per_side, a.suspension.leaf_length)
        f_ref = np.sqrt(kw / (a.unsprung_mass * 0.15**2)) / (2 * np.pi)
        got = min((md.frequency for md in modes if md.label == f"axle {a.name}"), key=lambda f: abs(f - f_ref))
        assert got == pytest.approx(f_ref, rel=0.01)


@pytest.fixture(scope="module")
def rough_run():
    sim = TruckSimulation(P, generate_road("D", length=120, dx=0.05, seed=3), speed=60 / 3.6, duration=3.0,
                          options=SAE)
    s = sim.run()
    assert all(w.number == 0 for w in sim.data.warning)  # stable at the default 0.5 ms, no warnings
    return s


@pytest.mark.parametrize("corner", ["front_L", "front_R", "rear_L", "rear_R"])
def test_sae3_leaf_loop_rate_damping_and_friction(rough_run, corner):
    """Same loop criteria as the tendon leaf (tests/truck/test_truck_leaf.py): rate 2 %, damping and
    friction half-band 5 %."""
    s = rough_run
    axle = next(a for a in P.axles if corner.startswith(a.name + "_"))
    loop = identify_leaf(s[f"susp_{corner}_defl"], s[f"susp_{corner}_vel"], s[f"leaf_{corner}_force"])
    assert loop.rate == pytest.approx(axle.suspension.spring_rate_per_side, rel=0.02)
    assert loop.damping == pytest.approx(axle.suspension.damping_per_side, rel=0.05)
    assert loop.friction == pytest.approx(axle.suspension.friction_force / 2, rel=0.05)
    assert np.ptp(s[f"susp_{corner}_defl"]) > 0.02
