"""The multibody occupant in MuJoCo (rig and truck) against its analytic twin and its statics."""

import mujoco
import numpy as np
import pytest

from truckride.driver.occupant import OccupantParams, static_support_loads
from truckride.driver.occupant_twin import occupant_matrices
from truckride.params import load_params
from truckride.truck.occupant_rig import occupant_rig
from truckride.truck.subsystems.occupant import tendon_coefficients


@pytest.fixture(scope="module", params=["lap", "backrest-wheel"])
def occupant(request):
    return OccupantParams(posture=request.param).build()


def test_mujoco_tendon_coefficients_are_the_twins_kinematics(occupant):
    """The point elements' coefficients read from MuJoCo's Jacobians equal the twin's own
    kinematics (finite differences of its transforms: 1e-7 of the largest lever)."""
    coefs = tendon_coefficients(occupant)
    mats = occupant_matrices(occupant)
    for e in occupant.elements:
        if e.joint is not None:
            continue
        mj = np.array([coefs[e.name].get(j, 0.0) for j in mats.joints])
        np.testing.assert_allclose(mj, mats.a[e.name], atol=1e-7 * max(1.0, np.abs(mats.a[e.name]).max()))


def test_rig_posture_is_the_static_equilibrium(occupant):
    """The preloads hold the occupant still at q = 0 under gravity (qacc ~ 0)."""
    m, d, build = occupant_rig(occupant)
    dofs = [m.joint(j).dofadr[0] for j in build.joints]
    assert np.max(np.abs(d.qacc[dofs])) < 1e-6


def _seat_accelerations(p):
    from truckride.truck.builder import build_truck_spec

    m = build_truck_spec(p).compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return np.array([d.qacc[m.joint(j).dofadr[0]] for j in ("seat_z", "seat_cushion_z")])


def test_in_the_truck_the_seat_carries_only_its_share():
    """Realistic truck (its occupant: 50th-percentile male, backrest, hands on the wheel): the seat
    suspension is preloaded with the seat pan's and backrest's share, the cushion with the seat
    pan's; the cab floor and wheel carry the rest. At the built state (q = 0) the seat and cushion
    joints then accelerate as little as with the 7-DOF driver wholly on the cushion (the truck's
    own frame is settled later by the engines, so neither is exactly 0); a seat preloaded with
    the whole occupant would sink at (m_floor + m_wheel) g / m ≈ 1.7 m/s²."""
    import dataclasses

    p = load_params("realistic")
    assert p.driver.model == "occupant"
    occ = p.driver.build()
    loads = static_support_loads(occ)
    assert loads["floor"] > 50.0 and loads["wheel"] > 10.0
    patil = dataclasses.replace(p, driver=dataclasses.replace(p.driver, model="patil1977"))
    wrong = (loads["floor"] + loads["wheel"]) / occ.total_mass
    diff = np.abs(_seat_accelerations(p) - _seat_accelerations(patil))
    assert np.max(diff) < 0.02 * wrong
