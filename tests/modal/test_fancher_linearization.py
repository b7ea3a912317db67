"""Statistical linearisation of Fancher's exponential leaf friction in the modal model
(truckride.modal.spectral: narrowband_fancher_linearization, fancher_moments, maxwell_from_moments,
with_maxwell, equivalent_friction on a parameter set with friction_model = "fancher").

References: the law's steady loops (truckride.leaf_friction), Caughey's narrow-band
averaging over a Rayleigh amplitude, Roberts & Spanos (1990) ch. 5 for the Coulomb limit
c_eq = sqrt(2/pi) F/sigma_v.  The independent references here are simulations of the law on
Gaussian inputs synthesised differently from the model's own sampler (white noise through
scipy.signal.lfilter), and the modal truck co-simulated with the rig's leaf element
(truckride.rig.leaf.LeafSpring, a separate implementation of the same law).
"""

import dataclasses

import numpy as np
import pytest
from scipy.signal import lfilter

from truckride.comfort import rms, weight
from truckride.leaf_friction import fancher_series
from truckride.modal import build_pitch_plane, simulate_cosim, simulate_zoh
from truckride.modal.response import axle_offsets, road_inputs
from truckride.modal.spectral import (
    equivalent_friction,
    fancher_linearization,
    frequency_grid,
    maxwell_from_moments,
    narrowband_fancher_linearization,
    spectral_comfort,
    statistical_linearization_damping,
    with_maxwell,
)
from truckride.params import load_params
from truckride.rig.leaf import LeafSpring
from truckride.terrain import generate_road, wheel_inputs

P = load_params("realistic").with_leaf_friction("coulomb")  # the Coulomb reference; _fancher() the law
V = 60 / 3.6


def _fancher(p, beta=0.002, axles=None):
    return dataclasses.replace(p, axles=tuple(
        dataclasses.replace(a, suspension=dataclasses.replace(a.suspension, friction_model="fancher", friction_beta=beta))
        if axles is None or a.name in axles else a for a in p.axles))


def _narrowband(sd, f0=2.0, zeta=0.01, T=2000.0, fs=400.0, seed=5):
    """A narrow-band Gaussian deflection: white noise through a resonance (ζ = 1 %), scaled to σ = sd."""
    from scipy.signal import bilinear

    w0 = 2 * np.pi * f0
    b, a = bilinear([w0**2], [1.0, 2 * zeta * w0, w0**2], fs)
    x = lfilter(b, a, np.random.default_rng(seed).normal(size=int(T * fs)))[int(50 * fs):]
    x *= sd / x.std()
    v = np.gradient(x, 1 / fs)
    return x, v


@pytest.mark.parametrize("ratio", [0.25, 1.0, 4.0])
def test_narrowband_closed_forms_against_the_simulated_law(ratio):
    """sigma_delta / beta = 0.25, 1, 4: k_eq = E[g d]/sd^2 and c_eq = E[g v]/sv^2 of the law simulated
    on a narrow-band Gaussian sample vs the Rayleigh-averaged steady-loop closed forms.  Tolerance
    4 %: the sample's band is 1 % wide, not zero, and 1950 s long (measured 0.4-3 %)."""
    F, beta = 1000.0, 0.002
    d, v = _narrowband(ratio * beta)
    g = fancher_series(d, F, beta)
    k_mc, c_mc = np.mean(g * d) / np.mean(d * d), np.mean(g * v) / np.mean(v * v)
    k, c = narrowband_fancher_linearization(F, beta, d.std(), v.std())
    assert k == pytest.approx(k_mc, rel=0.04) and c == pytest.approx(c_mc, rel=0.04)


def test_closed_forms_reach_coulomb_and_the_virgin_spring():
    F, sd, sv = 2000.0, 3e-3, 0.08
    k0, c0 = narrowband_fancher_linearization(F, 1e-9, sd, sv)
    assert c0 == pytest.approx(statistical_linearization_damping(F, sv), rel=1e-3) and k0 < 1e-3 * F / sd
    kinf, cinf = narrowband_fancher_linearization(F, 10.0, sd, sv)
    assert kinf == pytest.approx(F / 10.0, rel=1e-4) and cinf < 1e-5 * c0


def test_sampled_linearization_limits_and_maxwell_moments():
    """On the front suspension's deflection spectrum (class C, 60 km/h): beta -> 0 gives the
    Coulomb dashpot (sampling error of E|v| and of E[g d] = 0 on a 300 s sample: 1 %), beta = 0.1 m the virgin
    spring F/beta; the Maxwell element reproduces the two moments it was fitted to."""
    from truckride.modal.spectral import response_psd

    m = build_pitch_plane("realistic", 2, driver=False)
    f = frequency_grid()
    S, _ = response_psd(m, f, V, 256e-6, outputs=["front_susp_defl"])
    S = S[:, 0]
    lin0 = fancher_linearization(S, f, 2000.0, 1e-8)
    c_coulomb = statistical_linearization_damping(2000.0, lin0["sigma_v"])
    kM, cM = lin0["maxwell"]
    # a dashpot to sampling error: relaxation time below 1 ms (omega tau < 0.06 at 10 Hz)
    assert cM == pytest.approx(c_coulomb, rel=0.01) and cM / kM < 1e-3
    big = fancher_linearization(S, f, 2000.0, 0.1)
    # 4 %: the bounded band bends the slope (F - |g|)/beta at |g| ~ F sigma/beta, and g starts at 0
    assert big["maxwell"][0] == pytest.approx(2000.0 / 0.1, rel=0.04) and big["k_eq"] == pytest.approx(2e4, rel=0.04)
    mid = fancher_linearization(S, f, 2000.0, 0.002)
    kM, cM = mid["maxwell"]
    w2, tau = (2 * np.pi * f) ** 2, cM / kM
    q = kM * np.trapezoid(w2 * tau**2 / (1 + w2 * tau**2) * S, f)
    p = kM * np.trapezoid(w2 * tau / (1 + w2 * tau**2) * S, f)
    assert q == pytest.approx(mid["k_eq"] * mid["sigma_delta"] ** 2, rel=1e-6)
    assert p == pytest.approx(mid["c_eq"] * mid["sigma_v"] ** 2, rel=1e-6)
    assert maxwell_from_moments(S, f, -1.0, 5.0)[1] == pytest.approx(5.0 / np.trapezoid(w2 * S, f), rel=1e-5)


def test_maxwell_element_tends_to_the_dashpot():
    """tau = 1 us: the Maxwell element is the dashpot c (FRF within 1e-3 below 100 Hz)."""
    m = build_pitch_plane("realistic", 2, driver=False)
    f = frequency_grid(0.1, 100.0, 300)
    a = with_maxwell(m, {"front": (3e4 / 1e-6, 3e4)}).frf(f, outputs=["frame_front_acc", "front_susp_defl"])
    b = m.with_damping({"front_susp": 3e4}).frf(f, outputs=["frame_front_acc", "front_susp_defl"])
    assert np.max(np.abs(a - b) / np.abs(b)) < 1e-3


def test_coulomb_sets_keep_their_path():
    """A set without Fancher axles: no Maxwell element, the same c_eq as before (bit for bit: the
    same code path), and meta without the Fancher keys."""
    m = build_pitch_plane(P, 2, driver=False)
    eq = equivalent_friction(m, V, road_class="C")
    assert eq.maxwell == {} and eq.k_eq == {} and eq.model.n_states == m.n_states
    sc = spectral_comfort(m, V, road_class="C", outputs=["frame_front_acc"], friction="equivalent")
    assert "maxwell" not in sc.meta and sc.meta["c_eq"] == eq.c_eq


def test_mixed_axles():
    """Front Coulomb, rear Fancher: the front keeps a viscous c_eq, the rear gets the Maxwell state."""
    m = build_pitch_plane(_fancher(P, axles={"rear"}), 2, driver=False)
    eq = equivalent_friction(m, V, road_class="C")
    assert set(eq.maxwell) == {"rear"} and eq.model.n_states == m.n_states + 1
    assert statistical_linearization_damping(2000.0, eq.sigma_v["front"]) == pytest.approx(eq.c_eq["front"], rel=1e-4)


def test_fancher_linearization_against_the_nonlinear_cosimulation():
    """Class C, 60 km/h, beta = 2 mm, two 60 s roads: the ZOH response of the linearised model
    (Maxwell elements at the spectral fixed point) against the modal truck co-simulated at 2 kHz
    with the law itself (rig LeafSpring, constant band) on the same roads.

    Tolerance 2.5 % on a_w (measured 0.2-0.6 % on the spectral means of three 77 s roads; per road
    the ZOH and the co-simulation share the realisation).  The test can fail: the frequency-
    independent least-squares pair (k_eq, c_eq) in its place is 7-10 % off at the seat, and the
    Coulomb linearisation (beta -> 0) 3 % low."""
    p = _fancher(P, 0.002)
    m = build_pitch_plane(p, 3)
    eq = equivalent_friction(m, V, road_class="C")
    free = build_pitch_plane(p, 3)
    Ff = {"front": 2000.0, "rear": 6000.0}
    outs = ["seat_acc", "cab_floor_acc", "frame_front_acc", "front_axle_acc"]
    fs, T = 2000.0, 60.0
    nl_aw, lin_aw = {o: [] for o in outs}, {o: [] for o in outs}
    for seed in (1, 2):
        road = generate_road("C", length=V * T + 30.0, dx=0.05, seed=seed, coherence="single")
        wh = wheel_inputs(road, V, axle_offsets(free), fs, T)
        U = road_inputs(free, wh)
        nl = simulate_cosim(free, wh.t, U, {a: LeafSpring(0.0, F, 0.002) for a, F in Ff.items()}, outputs=outs)
        lin = simulate_zoh(eq.model, wh.t, U, outputs=outs)
        k = wh.t >= 3.0
        for o in outs:
            nl_aw[o].append(rms(weight(nl[o][k], fs, "Wk")))
            lin_aw[o].append(rms(weight(lin[o][k], fs, "Wk")))
    for o in outs:
        assert np.mean(lin_aw[o]) == pytest.approx(np.mean(nl_aw[o]), rel=0.025), o
    # the frequency-independent pair misses the seat (what the Maxwell form is for)
    pair = m.with_damping({f"{a}_susp": eq.c_eq[a] for a in Ff})
    import copy

    from truckride.modal.system import Element

    sb = copy.copy(pair.builder)
    sb.elements = [Element(e.name, e.top, e.bottom, e.k + eq.k_eq.get(e.name.removesuffix("_susp"), 0.0)
                           if e.name.endswith("_susp") else e.k, e.c, e.road) for e in pair.builder.elements]
    pair = sb.build(dict(m.meta))
    a_pair = spectral_comfort(pair, V, road_class="C", outputs=["seat_acc"]).a_w["seat_acc"]
    a_max = spectral_comfort(m, V, road_class="C", outputs=["seat_acc"], friction="equivalent").a_w["seat_acc"]
    assert a_pair / a_max - 1 > 0.05
