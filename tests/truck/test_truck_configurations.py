"""Other vehicle layouts in the MuJoCo builder: bogies and a semitrailer, against their statics.

References: the lever rule of a walking beam (F1 : F2 = b : a about its pivot) and of an
equal-armed rocker (equal shares), the static equilibrium of the whole vehicle (the tire loads add
up to its weight) and of the semitrailer alone (its weight = its tires + the kingpin), and the
walking beam's pitch frequency on its tires about a held pivot
(:func:`truckride.suspension.bogie.walking_beam_pitch_frequency`).
"""

from __future__ import annotations

import numpy as np
import pytest
from configurations import rigid_6x4, tire_loads, tractor_semitrailer

from truckride.params.statics import static_solution
from truckride.params.vehicle import GRAVITY
from truckride.suspension.bogie import walking_beam_pitch_frequency
from truckride.truck.equilibrium import static_truck
from truckride.truck.subsystems.bogies import ROCKER_MASS
from truckride.truck.subsystems.trailer import coupling_load


@pytest.fixture(scope="module")
def walking_beam():
    return static_truck(rigid_6x4())


@pytest.fixture(scope="module")
def semitrailer():
    return static_truck(tractor_semitrailer())


def _weight(ts, extra_mass=0.0):
    return GRAVITY * (ts.params.gross_mass + ts.driver.total_mass + extra_mass)


def test_walking_beam_static_loads_equal_and_add_up(walking_beam):
    ts, m, d, _ = walking_beam
    f = tire_loads(ts, m, d)
    # the centred beam's lever rule: equal shares whatever the frame's bending (issue: within 1 %;
    # the equilibrium solve stops at a residual of 1e-3 N, which the beam's soft pitch turns into
    # a few 1e-6 of the load)
    assert f["rear1"] == pytest.approx(f["rear2"], rel=2e-5)
    # the whole truck's equilibrium: the tires carry its weight (issue: within 0.5 %; the solve's
    # residual tolerance 1e-3 N leaves ~1e-8)
    assert sum(f.values()) == pytest.approx(_weight(ts), rel=1e-7)


def test_walking_beam_offset_pivot_follows_the_lever_rule():
    e = 0.1
    ts, m, d, _ = static_truck(rigid_6x4(pivot_offset=e))
    f = tire_loads(ts, m, d)
    s = 1.35
    u1, u2 = (ts.params.axles[1].unsprung_mass, ts.params.axles[2].unsprung_mass)
    # the springs' shares b/s and a/s of the group load; the unsprung weights stand on their own tires
    spring = [f["rear1"] - GRAVITY * u1, f["rear2"] - GRAVITY * u2]
    assert spring[0] / spring[1] == pytest.approx((s / 2 - e) / (s / 2 + e), rel=2e-5)


def test_walking_beam_pitch_frequency_matches_closed_form(walking_beam):
    from truckride.truck.modes import truck_modes

    p = walking_beam[0].params
    a1, a2 = p.axles[1], p.axles[2]
    f_cf = walking_beam_pitch_frequency(1.35, a1.tire.axle_stiffness, a2.tire.axle_stiffness, 0.0, 0.0,
                                        a1.unsprung_mass, a2.unsprung_mass)
    modes = [md for md in truck_modes(p, f_max=14.0) if md.label == "bogie rear1_rear2"]
    assert modes, "no mode labelled as the bogie's"
    best = min(modes, key=lambda md: abs(md.frequency - f_cf))
    # the frame is not held in the truck (it moves a little in the beam's mode): 2 %
    assert best.frequency == pytest.approx(f_cf, rel=0.02)


def test_equaliser_shares_and_rocker():
    ts, m, d, _ = static_truck(rigid_6x4("equaliser"))
    f = tire_loads(ts, m, d)
    assert f["rear1"] == pytest.approx(f["rear2"], rel=2e-5)  # equal arms, symmetric leaves
    assert sum(f.values()) == pytest.approx(_weight(ts, 2 * ROCKER_MASS), rel=1e-7)
    for side in ("L", "R"):
        assert m.joint(f"rocker_rear1_rear2_{side}").id >= 0


def test_semitrailer_statics(semitrailer):
    ts, m, d, _ = semitrailer
    p = ts.params
    f = tire_loads(ts, m, d)
    assert sum(f.values()) == pytest.approx(_weight(ts), rel=1e-7)
    # the semitrailer alone: its weight stands on its tires and the kingpin (the channel)
    t = p.trailers[0]
    w_trailer = GRAVITY * (t.mass + sum(a.unsprung_mass for a in p.unit_axles("semitrailer")))
    kingpin = coupling_load(m, d.qpos, "semitrailer", from_sensor=False)
    on_tires = sum(f[a.name] for a in p.unit_axles("semitrailer"))
    # 1e-5: the plate spring's axis turns with the trailer's static pitch (~1e-3 rad), so its force
    # is the kingpin load along that axis, not the vertical one (a second-order difference)
    assert kingpin + on_tires == pytest.approx(w_trailer, rel=1e-5)
    assert kingpin > 0.0


def test_semitrailer_stiff_frames_match_rigid_statics():
    p = tractor_semitrailer(ei_factor=200.0)
    ts, m, d, _ = static_truck(p)
    f = tire_loads(ts, m, d)
    rigid = static_solution(p, ts.driver.total_mass)
    spring = np.array([f[a.name] - GRAVITY * a.unsprung_mass for a in p.axles])
    # stiff trailer frame: the rigid-unit statics; the tractor's own frame (realistic EI), the cab
    # and seat on mounts and the kingpin's plate spring move the loads by a few %
    assert coupling_load(m, d.sensordata, "semitrailer") == pytest.approx(rigid.coupling_loads[0], rel=0.05)
    np.testing.assert_allclose(spring, rigid.axle_loads, rtol=0.08)


def test_semitrailer_modes_are_labelled(semitrailer):
    from truckride.truck.modes import truck_modes

    labels = {md.label for md in truck_modes(semitrailer[0].params, f_max=6.0)}
    assert any(lab.startswith("trailer semitrailer") for lab in labels), labels


def test_walking_beam_drive_class_c_without_range_warnings():
    from truckride.range_checks import truck_range_warnings
    from truckride.truck.drive import run_drive

    sim, _, sig, _ = run_drive(rigid_6x4(), road="C", speed_kmh=80.0, duration=10.0, seed=1)
    # judged as the drive command judges it: after its 2 s run-in
    assert truck_range_warnings(sig.after(2.0), sim.params) == []
    assert all(np.all(np.isfinite(v)) for v in sig.channels.values())


def test_semitrailer_equilibrium_on_a_rough_road_start(monkeypatch):
    """The shipped 16 m combination whose five axles stand on a class D road's start (seed 1, the
    stationarity group's drive): the quasi-Newton static solve (K every 4th step) diverges there; the
    restart with a fresh K every step converges, and the diverged attempt leaves no MuJoCo warning
    behind (truckride.truck.equilibrium)."""
    import truckride.truck.equilibrium as eq
    from truckride.truck.drive import drive_simulation

    tries = []
    newton = eq._newton

    def counted(*a, **k):
        tries.append(k["refresh"])
        return newton(*a, **k)

    monkeypatch.setattr(eq, "_newton", counted)
    sim, _ = drive_simulation("tractor-semitrailer", road="D", speed_kmh=60.0, duration=300.0, seed=1)
    s = sim.setup if hasattr(sim, "setup") else sim
    res = s.reset()
    assert tries[-2:] == [4, 1]  # the case this test is for: the reset's first attempt diverged
    assert res.residual < 1e-3
    assert not np.any(s.data.warning.number)
