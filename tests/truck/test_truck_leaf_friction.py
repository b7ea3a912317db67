"""Fancher's exponential leaf friction (truckride.leaf_friction, SuspensionParams.friction_model).

References: the law's closed forms for a steady loop under a sine (reversal force F_c tanh(X/β),
energy per cycle 4XF_c − 2β(F_c + g_r)(1 − e^{−2X/β}), secant rate k + g_r/X falling with the
amplitude, pre-sliding slope 2F_c/β), the load-dependent band of eq. 2, and the Python loop as the
compiled engine's reference (the same function, numba-compiled: bit for bit).  On the truck, class A
at 60 km/h: MuJoCo's Coulomb friction loss holds the leaves 35–45 % of the time (slower than
1 mm/s), Fancher's law 2–3 % (measured), asserted < 10 % against > 25 %.
"""

import dataclasses
import math

import numpy as np
import pytest

from truckride.errors import InputError
from truckride.leaf_friction import band, steady_loop
from truckride.params import SuspensionParams, load_params
from truckride.terrain import generate_road, to_heightfield
from truckride.truck.engines.compiled import run_compiled
from truckride.truck.engines.loop import run_loop
from truckride.truck.kernels import fancher_update
from truckride.truck.setup import TruckSetup
from truckride.truck.simulate import TruckSimulation

P = load_params("realistic").with_leaf_friction("coulomb")  # the Coulomb reference; _fancher() the law
V = 60 / 3.6


def _fancher(p, beta=0.002):
    return dataclasses.replace(p, axles=tuple(dataclasses.replace(a, suspension=dataclasses.replace(
        a.suspension, friction_model="fancher", friction_beta=beta)) for a in p.axles))


def _loop(X, fc, beta, kw=0.0, cycles=6, n=20000):
    t = np.linspace(0.0, cycles, cycles * n + 1)
    d = X * np.sin(2 * np.pi * t)
    g, out, hist = np.zeros(1), np.zeros(1), np.zeros(t.size)
    for i in range(1, t.size):
        fancher_update(g, d[i - 1:i], d[i:i + 1], np.array([fc]), np.array([kw]), np.array([beta]), out)
        g[:] = out
        hist[i] = g[0]
    last = t >= cycles - 1
    return d[last], hist[last]


@pytest.mark.parametrize("X", [0.5e-3, 2e-3, 10e-3])
def test_steady_loop_matches_its_closed_forms(X):
    fc, beta = 1000.0, 0.002
    d, g = _loop(X, fc, beta)
    ref = steady_loop(X, fc, beta, k=2.5e5)
    # work against the friction over the last cycle (sum of g dδ, step 1/20000 of a cycle: 1e-3)
    e = float(np.sum(g[1:] * np.diff(d)))
    assert e == pytest.approx(ref["energy"], rel=2e-3)
    assert g[np.argmax(d)] == pytest.approx(ref["reversal_force"], rel=1e-3)


def test_effective_rate_falls_with_amplitude_and_the_presliding_slope_is_finite():
    fc, beta, k = 1000.0, 0.002, 2.5e5
    keff = [steady_loop(X, fc, beta, k)["k_eff"] for X in (1e-4, 1e-3, 5e-3, 2e-2)]
    assert all(a > b for a, b in zip(keff, keff[1:], strict=False))
    assert keff[0] == pytest.approx(k + fc / beta, rel=1e-2) and keff[-1] == pytest.approx(k + fc / 2e-2, rel=1e-3)
    # right after a reversal the law's slope is 2 F_c / beta (Coulomb: rigid)
    g, out = np.array([-fc]), np.zeros(1)
    h = 1e-7
    fancher_update(g, np.zeros(1), np.array([h]), np.array([fc]), np.zeros(1), np.array([beta]), out)
    assert (out[0] - g[0]) / h == pytest.approx(2 * fc / beta, rel=1e-4)


@pytest.mark.parametrize("x", [0.05, 0.3, 1.0, 3.0, 10.0, 30.0])
def test_effective_rate_of_simulated_loops_against_amplitude(x):
    """Secant ("diagonal") rate of the simulated steady loop of the whole leaf, (F(+X) - F(-X)) / 2X
    with F = k delta + g, at X = x beta, against the closed form k + F_c tanh(X/beta)/X (0.2 %), and
    its two regimes: X << beta the pre-sliding rate k + F_c/beta (within (X/beta)^2/3), X >> beta
    a friction part inversely proportional to the amplitude, (k_eff - k) X -> F_c (within
    beta/X).  No published beta was found to hold this against numbers; the shape is the one
    measured loops are reported to have (diagonal rate ~ 1/amplitude, bounded at the smallest
    amplitudes: "Analysis on the Hysteresis Loop of the Leaf Spring", SAE International Truck & Bus
    Meeting, Nov. 1991, abstract)."""
    fc, beta, k = 1000.0, 0.002, 2.5e5
    X = x * beta
    d, g = _loop(X, fc, beta)
    F = k * d + g
    keff = (F[np.argmax(d)] - F[np.argmin(d)]) / (d.max() - d.min())
    assert keff == pytest.approx(steady_loop(X, fc, beta, k)["k_eff"], rel=2e-3)
    if x <= 0.3:
        assert keff == pytest.approx(k + fc / beta, rel=x**2 / 3 + 2e-3)
    if x >= 3.0:
        assert (keff - k) * X == pytest.approx(fc, rel=1.0 / x + 2e-3)


def test_band_grows_with_the_leaf_load():
    """Eq. 2: on a large loop the envelope reached at +X is F_c0 (1 + k X / W), at −X F_c0 (1 − k X / W)."""
    fc, k, W, X = 1000.0, 2.5e5, 3.0e4, 0.02
    d, g = _loop(X, fc, 0.5e-3, kw=k / W)
    assert g[np.argmax(d)] == pytest.approx(float(band(X, fc, k, W)), rel=1e-3)
    assert -g[np.argmin(d)] == pytest.approx(float(band(-X, fc, k, W)), rel=1e-3)


def _road(cls="A", T=6.0, seed=1):
    return to_heightfield(generate_road(cls, length=V * T + 20, dx=0.05, seed=seed), cell_y=0.25)


def test_compiled_equals_the_python_loop_bit_for_bit():
    from truckride.truck.semi_active import make_truck_plugin

    s = TruckSetup(_fancher(P), _road("C", 2.0), speed=V, duration=1.5)
    assert s.adr.fric_act.size == 4
    a, b = run_loop(s), run_compiled(s)
    np.testing.assert_array_equal(a.sensordata, b.sensordata)
    np.testing.assert_array_equal(a.leaf_friction, b.leaf_friction)
    a = run_loop(s, plugin=make_truck_plugin(s.params, "skyhook", compiled=False)[0])
    b = run_compiled(s, plugin=make_truck_plugin(s.params, "skyhook")[0])
    np.testing.assert_array_equal(a.sensordata, b.sensordata)


def test_class_a_is_no_longer_dominated_by_stuck_leaves():
    road = _road("A", 6.0)
    stuck = {}
    for label, p in (("coulomb", P), ("fancher", _fancher(P))):
        sim = TruckSimulation(p, road, speed=V, duration=5.0)
        sig = sim.run().after(1.0)
        # both step compiled: the realistic truck's lateral tires follow the loads every period
        assert sig.meta["engine"] == "compiled"
        stuck[label] = max(float(np.mean(np.abs(sig[f"susp_{c}_vel"]) < 1e-3)) for c in ("front_L", "rear_L"))
    assert stuck["coulomb"] > 0.25 and stuck["fancher"] < 0.10, stuck


def test_rollout_says_so_and_the_batch_steps_it_compiled():
    """Rollout refuses in one line; the batch engine's compiled fleet steps the Fancher leaves per
    truck and step as the compiled engine does: every channel bit for bit, passive and with the
    skyhook ECU, on one and two threads."""
    from truckride.truck.engines.batch import run_batch_setups
    from truckride.truck.engines.rollout import run_rollout
    from truckride.truck.semi_active import make_truck_plugin

    pf = _fancher(P)
    with pytest.raises(InputError, match="engine 'compiled'"):
        run_rollout(TruckSetup(pf, None, speed=V, duration=0.3))
    roads = [_road("C", 1.5, seed=sd) for sd in (1, 2)]
    for law in (None, "skyhook"):
        def plug(law=law):
            return make_truck_plugin(pf, law)[0] if law else None

        ref = [TruckSimulation(pf, r, speed=V, duration=1.0).run(plugin=plug(), engine="compiled") for r in roads]
        for nth in (1, 2):
            sigs = run_batch_setups([TruckSetup(pf, r, speed=V, duration=1.0) for r in roads], plug(), nthread=nth)
            assert "compiled" in sigs[0].meta["engine"]
            for a, b in zip(ref, sigs, strict=True):
                assert a.names == b.names
                for ch in a.names:
                    np.testing.assert_array_equal(b[ch], a[ch], err_msg=f"{law} {nth} {ch}")


def test_bad_friction_model_and_beta_are_refused():
    with pytest.raises(InputError, match="friction_model"):
        SuspensionParams(spring_rate=5e5, damping=2e4, friction_model="dahl")
    with pytest.raises(InputError, match="friction_beta"):
        SuspensionParams(spring_rate=5e5, damping=2e4, friction_model="fancher", friction_beta=0.0)
    assert math.isclose(SuspensionParams(spring_rate=5e5, damping=2e4).friction_beta, 0.002)
