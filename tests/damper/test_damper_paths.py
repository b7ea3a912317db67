"""The damper models' float loops (a few dampers) equal their NumPy path (many dampers) bit for bit.

For a few dampers (1-d float64, <= truckride.damper.base.SMALL entries) every model steps, gives its
envelope and inverts itself on Python floats (~3-7x cheaper at 4 corners); the choice is made from
the inputs alone. The NumPy path is the reference: the same random motions, commands and wanted
forces go to 4 dampers as 1-d arrays (float loops) and as a (4, 1) column (not a small vector:
the NumPy path on the same 4 elements — a longer array could meet NumPy's SIMD loops, which may
round transcendental functions differently by an ulp), and forces, internal states, envelopes and
commands must be *equal*, not close — the float code performs the same IEEE
operations in the same order. (Spencer's step is the exception, compared to 1e-9: see the test.)
Edge values (zero and signed-zero velocities, wanted forces exactly at the envelope ends, beyond it,
NaN) are included, and both paths must refuse the same bad input with the same message. The ideal
and on-off dampers are also checked against their closed forms.
"""

import numpy as np
import pytest

from truckride.damper import (
    BoucWenMRDamper,
    BoucWenParams,
    DelayedDamper,
    IdealVariableDamper,
    OnOffDamper,
    SpencerMRDamper,
    ViscousDamper,
    inverse_command,
)
from truckride.damper.base import SMALL, saturate, saturate_float, small_vector
from truckride.errors import InputError, UnstableSimulationError

N = 4
REP = 5  # N * REP > SMALL dampers: the NumPy path (exact arithmetic only)
FACTORIES = {
    "ideal": lambda: IdealVariableDamper(),
    "ideal-cmin0": lambda: IdealVariableDamper(0.0, 5000.0),
    "onoff": lambda: OnOffDamper(),
    "viscous": lambda: ViscousDamper(8000.0),
    "boucwen": lambda: BoucWenMRDamper(),
    "boucwen-eta": lambda: BoucWenMRDamper(BoucWenParams(eta=120.0)),
    "spencer": lambda: SpencerMRDamper(),
    "delayed-spencer": lambda: DelayedDamper(SpencerMRDamper(), 3e-3, 1e-3),
}


def _motion(seed, n_steps=60):
    """Random-road-like damper motion (x, v) per corner with reversals, exact zeros and -0.0."""
    rng = np.random.default_rng(seed)
    t = np.arange(n_steps) * 1e-3
    f = rng.uniform(2.0, 15.0, N)
    a = rng.uniform(1e-3, 1e-2, N)
    x = a * np.sin(2 * np.pi * f * t[:, None])
    v = a * 2 * np.pi * f * np.cos(2 * np.pi * f * t[:, None])
    v[7, 1], v[9, 2], x[9, 2] = 0.0, -0.0, 0.0
    return x, v, rng


def _run(damper, x, v, cmds, fw):
    """Step through the motion; per step: force, state, envelope and inverse at the state reached."""
    damper.reset()
    out = []
    for k in range(x.shape[0]):
        lo, hi = damper.force_envelope(v[k].copy(), x[k].copy())
        inv = damper.command_for_force(fw[k].copy(), x[k].copy(), v[k].copy())
        f = damper.step(x[k].copy(), v[k].copy(), 1e-3, cmds[k].copy())
        out.append((np.asarray(f), np.asarray(lo), np.asarray(hi), np.asarray(inv),
                    {k_: s.copy() for k_, s in damper.state.items()}))
    return out


@pytest.mark.parametrize("name", list(FACTORIES))
@pytest.mark.parametrize("seed", [0, 1])
def test_float_path_equals_array_path(name, seed):
    x, v, rng = _motion(seed)
    d = FACTORIES[name]()
    cmds = rng.uniform(0, d.command_max, x.shape)
    cmds[3] = [0.0, d.command_max, 0.5 * d.command_max, 0.0]
    # wanted forces: random, zero, and exactly at / beyond the envelope ends of the moment
    fw = rng.normal(0, 1500.0, x.shape)
    fw[5] = 0.0
    fw[11] = [1e6, -1e6, 0.0, np.nan]
    fast = _run(d, x, v, cmds, fw)
    if "spencer" in name:  # Spencer chooses its step by size alone: more than SMALL dampers for NumPy's
        ref = [_first(r) for r in _run(FACTORIES[name](), *(np.tile(a, (1, REP)) for a in (x, v, cmds, fw)))]
    else:
        ref = [_flat(r) for r in _run(FACTORIES[name](), *(_col(a) for a in (x, v, cmds, fw)))]
    # Spencer's step is two implementations of one scheme (the per-corner Newton loop and the array
    # Newton iteration, both to 1e-14 m): they agree to rounding, measured <= 3e-11 relative, so
    # they are compared at 1e-9 of each quantity's scale; everything else must be equal.
    exact = "spencer" not in name
    for k, (a, b) in enumerate(zip(fast, ref, strict=True)):
        for i, what in enumerate(("force", "envelope low", "envelope high", "inverse command")):
            _same(a[i], b[i], exact, f"{name}: {what} at step {k}")
        assert a[4].keys() == b[4].keys()
        for key in a[4]:
            _same(a[4][key], b[4][key], exact, f"{name}: state {key} at step {k}")


def _col(a):
    """The corners as a column (shape (..., N, 1)): not a small vector, so the NumPy path."""
    return np.asarray(a, dtype=float)[..., None]


def _flat(rec):
    """A record of the column run as 1-d arrays."""
    f, lo, hi, inv, st = rec
    return f.ravel(), lo.ravel(), hi.ravel(), inv.ravel(), {k: s.ravel() for k, s in st.items()}


def _first(rec):
    """The first N dampers of a record of the run on the corners repeated REP times."""
    f, lo, hi, inv, st = rec
    return f[:N], lo[:N], hi[:N], inv[:N], {k: s[:N] for k, s in st.items()}


def _same(a, b, exact, msg):
    assert a.shape == b.shape, msg
    if exact:
        np.testing.assert_array_equal(a, b, err_msg=msg)
    else:
        scale = np.nanmax(np.abs(b)) if np.any(np.isfinite(b)) else 1.0
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9 * max(scale, 1e-12), err_msg=msg)


@pytest.mark.parametrize("name", ["ideal", "onoff", "spencer", "boucwen"])
def test_inverse_at_envelope_ends_and_random_states(name):
    """At a random internal state, wanted forces exactly at F(0), F(max) and in between: same command."""
    rng = np.random.default_rng(3)
    x, v, _ = _motion(4)
    d, big = FACTORIES[name](), FACTORIES[name]()
    for k in range(20):
        d.step(x[k], v[k], 1e-3, np.full(N, 0.3 * d.command_max))
        big.step(_col(x[k]), _col(v[k]), 1e-3, np.full((N, 1), 0.3 * d.command_max))
    ends = [d.force_at(x[20], v[20], np.full(N, u)) for u in (0.0, d.command_max)]
    for fw in (ends[0], ends[1], 0.5 * (ends[0] + ends[1]), rng.normal(0, 3000.0, N), np.zeros(N)):
        fw = np.asarray(fw, dtype=float)
        a = d.command_for_force(fw, x[20], v[20])
        b = big.command_for_force(_col(fw), _col(x[20]), _col(v[20]))
        np.testing.assert_array_equal(a, b.ravel())


def test_memoryless_scalar_step_equals_array_path_and_closed_form():
    d = IdealVariableDamper()
    for v, u in [(0.13, 0.4), (-0.2, 1.0), (0.0, 0.0), (np.float64(-1e-3), np.float64(0.7))]:
        a = d.step(0.0, v, 1e-3, u)
        b = d.step(0.0, np.asarray(v), 1e-3, np.asarray(u))  # 0-d arrays: the NumPy path
        assert type(a) is float and a == b
        assert a == (d.c_lo + u * (d.c_hi - d.c_lo)) * v  # c(u) = c_min + u (c_max - c_min)


def test_memoryless_closed_forms():
    """Ideal: F = (c_min + u (c_max - c_min)) v, envelope [min, max] of c_min v, c_max v, inverse the
    clipped solution of F = c(u) v; on-off: c_on for u >= 0.5, inverse the nearer end."""
    rng = np.random.default_rng(8)
    v = rng.normal(0, 0.3, N)
    u = rng.uniform(0, 1, N)
    ideal, onoff = IdealVariableDamper(258.0, 2838.0), OnOffDamper(258.0, 2838.0)
    for n in (N, N * REP):
        vv, uu = np.resize(v, n), np.resize(u, n)
        np.testing.assert_array_equal(ideal.step(0.0, vv, 1e-3, uu), (258.0 + uu * (2838.0 - 258.0)) * vv)
        np.testing.assert_array_equal(onoff.step(0.0, vv, 1e-3, uu), np.where(uu >= 0.5, 2838.0, 258.0) * vv)
        lo, hi = ideal.force_envelope(vv)
        np.testing.assert_array_equal(lo, np.minimum(258.0 * vv, 2838.0 * vv))
        np.testing.assert_array_equal(hi, np.maximum(258.0 * vv, 2838.0 * vv))
        f = (258.0 + uu * (2838.0 - 258.0)) * vv
        np.testing.assert_allclose(ideal.command_for_force(f, 0.0, vv), uu, rtol=1e-12)
        np.testing.assert_array_equal(ideal.command_for_force(1e9 * np.sign(vv), 0.0, vv), np.ones(n))
        np.testing.assert_array_equal(onoff.command_for_force(2000.0 * vv, 0.0, vv), np.ones(n))
        np.testing.assert_array_equal(onoff.command_for_force(300.0 * vv, 0.0, vv), np.zeros(n))


@pytest.mark.parametrize("name", ["ideal", "onoff", "viscous", "boucwen", "spencer"])
def test_both_paths_refuse_the_same_bad_input(name):
    for shape in ((N,), (N, 1)):  # float loops, NumPy
        d = FACTORIES[name]()
        cm = d.command_max
        bad = np.reshape([0.0, 0.5 * cm, cm + 7.0, -1.0], shape)  # the first bad entry is reported
        with pytest.raises(InputError, match=rf"damper command must be in \[0, {cm:g}\] .*, got {cm + 7:g}$"):
            d.step(np.zeros(shape), np.zeros(shape), 1e-3, bad)
        with pytest.raises(UnstableSimulationError, match="damper force is not finite"):
            d.force_envelope(np.reshape([0.1, np.nan, 0.0, 0.2], shape), np.zeros(shape))


def test_viscous_closed_form_inverse_equals_bisection():
    """ViscousDamper's closed-form inverse (new) is the answer of the bisection it replaces."""
    rng = np.random.default_rng(5)
    d = ViscousDamper(8000.0)
    v = rng.normal(0, 0.3, 200)
    f = np.concatenate([8000.0 * v[:50], rng.normal(0, 3000.0, 150)])
    np.testing.assert_array_equal(d.command_for_force(f, 0.0, v), inverse_command(d, f, 0.0, v, method="bisection"))


def test_delayed_damper_inverts_with_the_wrapped_closed_form():
    """DelayedDamper offers the wrapped model's closed form (before: bisection), within 2^-40 of it."""
    x, v, _ = _motion(6)
    inner = SpencerMRDamper()
    dd = DelayedDamper(inner, 5e-3, 1e-3)
    for k in range(10):
        dd.step(x[k], v[k], 1e-3, np.full(N, 1.0))
    fw = np.array([300.0, -200.0, 50.0, 1500.0])
    a = dd.command_for_force(fw, x[10], v[10])
    np.testing.assert_array_equal(a, inner.command_for_force(fw, x[10], v[10]))
    b = inverse_command(dd, fw, x[10], v[10], method="bisection")
    np.testing.assert_allclose(a, b, atol=2.25 * 2.0**-38)


def test_saturate_float_equals_saturate_on_edge_values():
    vals = [0.0, -0.0, 1.0, -1.0, 0.5, 2.0, np.inf, -np.inf, np.nan]
    for u in vals:
        for f in vals:
            for lo, hi in [(0.0, 1.0), (1.0, 0.0), (0.0, 0.0), (-1.0, 2.0)]:
                a = saturate_float(u, f, lo, hi, 1.5)
                b = saturate(np.array([u]), np.array([f]), np.array([lo]), np.array([hi]), 1.5)
                assert np.array_equal(np.array([a]), b, equal_nan=True), (u, f, lo, hi)


def test_small_vector_rule():
    a = np.zeros(4)
    assert small_vector(a, a) and not small_vector(a, np.zeros(3))
    assert not small_vector(np.zeros(SMALL + 1)) and small_vector(np.zeros(SMALL))
    assert not small_vector(np.zeros((4, 1))) and not small_vector([0.0] * 4)
    assert not small_vector(np.zeros(4, dtype=np.float32)) and not small_vector(np.zeros(4, dtype=int))


@pytest.mark.parametrize("name", ["spencer", "boucwen"])
def test_scalar_state_read_by_one_corner(name):
    """A damper stepped with scalars (0-d state, as the MuJoCo quarter car does) and inverted by a
    one-corner ECU (1-element arrays): the float path broadcasts the state as the array path does."""
    x, v, _ = _motion(7)
    res = []
    for shape in ((1,), (1, 1)):  # a one-corner read: float loops, NumPy
        d = FACTORIES[name]()
        for k in range(15):
            d.step(float(x[k, 0]), float(v[k, 0]), 1e-3, 0.4 * d.command_max)
        xa, va = np.full(shape, x[15, 0]), np.full(shape, v[15, 0])
        res.append([np.ravel(r) for r in (d.command_for_force(np.full(shape, 250.0), xa, va),
                                          *d.force_envelope(va, xa), *d.force_envelope(va))])
    for a, b in zip(*res, strict=True):
        np.testing.assert_array_equal(a, b)
