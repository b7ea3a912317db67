"""Each law once: the registered scalar functions against independent references.

Every law's arithmetic is one function (:mod:`truckride.control.kernels`) that the law classes'
``force`` and the compiled ECU kernel both call. The references here are written independently of
it: the laws' closed forms in NumPy (thesis eqs. 4.7, 4.9, 4.16, 4.19, 4.26, 4.28–4.32, 1.4, 1.6,
1.10; Savaresi & Spelta's SH-ADD; the LQR state feedback), bit for bit where the reference does the
same operations in the same order, else to 1e-12 relative (stated per test); the PID's step
response in closed form; the H∞ controller against python-control's discrete-time simulation of the
same Tustin-discretised controller. Then the registry's dispatch, the ECU's float loops against its
NumPy path, and the projection's float form against its array form.
"""

import math

import numpy as np
import pytest

from truckride.control import (
    ECU,
    Measured,
    SensorModel,
    TruckPlugin,
    controller_names,
    get_controller,
)
from truckride.control.constraint import semi_active_clip, semi_active_clip_floats
from truckride.control.kernels import KIND, LAWS, KernelLaw, jit_all
from truckride.control.laws import on_balance, on_groundhook, on_skyhook
from truckride.damper import BoucWenMRDamper, IdealVariableDamper, OnOffDamper, SpencerMRDamper
from truckride.damper.base import SMALL
from truckride.errors import InputError

SPECIAL = np.array([0.0, -0.0, 1e-300, -2.5, 3.0, 1e5, -1e5])


def _grid(rng, n, special=True):
    """Random values with zeros, -0.0, tiny and huge ones mixed in."""
    a = rng.normal(0, 1.0, n)
    if special:
        mask = rng.random(n) < 0.3
        a[mask] = rng.choice(SPECIAL, int(mask.sum()))
    return a


def _measured(rng, n=2000, special=True):
    ba, wa, d, r, bv, fl = (s * _grid(rng, n, special) for s in (1.0, 5.0, 0.01, 0.1, 0.1, 2000.0))
    return Measured(0.0, ba, wa, d, r, bv, bv - r, fl)


# ---------------------------------------------------------------- closed forms of the memoryless laws
def _closed_forms(c, m):
    """The wanted force of each memoryless registry law, as its equation reads (NumPy)."""
    a, w, d, v, x1, x2, fl = m.body_acc, m.wheel_acc, m.defl, m.v_rel, m.body_vel, m.wheel_vel, m.f_last
    n = c.name

    def onoff(on):
        return np.where(on, c.c_max, c.c_min) * v

    if n == "passive":
        return c.c * v
    if n == "skyhook-onoff":
        return onoff(x1 * v >= 0)  # eq. 4.9
    if n == "groundhook-onoff":
        return onoff(-x2 * v >= 0)  # eq. 4.28
    if n == "balance-onoff":
        return onoff(d * v <= 0)  # eq. 4.16
    if n == "groundhook-strecker":
        return onoff(w * v >= 0)  # eq. 1.4
    if n == "skyhook":
        return c.c_sky * x1  # eq. 4.7 before the projection
    if n == "groundhook":
        return -c.c_gnd * x2  # eq. 4.26 (sign corrected)
    if n == "balance":
        return -c.k_s * d  # eq. 4.19
    if n == "skyhook-bakar":
        return c.c_ms * (c.alpha * v + (1 - c.alpha) * x1)  # eq. 1.6 (sign corrected)
    if n.startswith("hy-"):  # eqs. 4.29-4.32: weighted on-off component forces
        f = c.sky * onoff(x1 * v >= 0) + c.gnd * onoff(-x2 * v >= 0)
        return f + c.bal * onoff(d * v <= 0) if c.use_balance else f
    if n == "sh-add":
        al2 = (2 * math.pi * c.crossover) ** 2
        return onoff(np.where(a**2 - al2 * x1**2 <= 0, x1 * v > 0, a * v > 0))
    if n == "lqr":
        p = c._p
        tdef = (p.spring_rate * d + fl - p.unsprung_mass * w) / p.tire_stiffness
        return -(c.K[0] * d + c.K[1] * x1 + c.K[2] * tdef + c.K[3] * x2)
    return None


MEMORYLESS = [n for n in controller_names() if n not in ("skyhook-kashem", "pid", "hinf", "pid-hinf", "pid-double-hinf")]
#: the hybrids weight the component forces here (w c v), the law packs the weighted coefficients
#: (w c) v: the same value to one rounding
ROUNDED = {"hy-sh-gh", "hy-sh-b", "hy-gh-b", "hy-sh-gh-b", "skyhook-bakar", "lqr"}


@pytest.mark.parametrize("name", MEMORYLESS)
def test_memoryless_laws_equal_their_closed_forms(name):
    """Bit for bit where the reference is the law's own operation order, else 1e-12 relative."""
    m = _measured(np.random.default_rng(1))
    c = get_controller(name)
    c.reset(m.v_rel.size, 1e-3)
    f, ref = c.force(m), _closed_forms(c, m)
    if name in ROUNDED:
        np.testing.assert_allclose(f, ref, rtol=1e-12, atol=1e-12 * np.max(np.abs(ref)))
    else:
        np.testing.assert_array_equal(f, ref)


@pytest.mark.parametrize("name", ["skyhook", "hy-sh-gh-b"])
def test_clipped_skyhook_and_hybrid_equal_the_thesis_forms(name):
    """After the projection: eq. 4.7, ``c_d = max[c_min, min[c_sky ẋ1 / v, c_max]]`` where ``ẋ1 v >= 0``,
    else ``c_min``; the hybrid's on-off components are already inside ``[c_min v, c_max v]``."""
    m = _measured(np.random.default_rng(2), special=False)
    c = get_controller(name)
    lo, hi = np.minimum(258.0 * m.v_rel, 2838.0 * m.v_rel), np.maximum(258.0 * m.v_rel, 2838.0 * m.v_rel)
    f, _ = semi_active_clip(c.force(m), m.v_rel, lo, hi)
    if name == "skyhook":
        cd = np.where(m.body_vel * m.v_rel >= 0, np.clip(1290.0 * m.body_vel / m.v_rel, 258.0, 2838.0), 258.0)
        np.testing.assert_allclose(f, cd * m.v_rel, rtol=1e-12, atol=1e-12)
    else:
        np.testing.assert_array_equal(f, c.force(m))


def test_kashem_running_mean_square_and_gain():
    """Eq. 1.10 with the documented schedule: ``ms ← ms + k (v² − ms)``, ``k = 1 − exp(−dt/window)``,
    the gain linear in ``√ms`` between the smooth and rough gains; ``F = C_sky ẋ1`` (bit for bit)."""
    rng = np.random.default_rng(3)
    c = get_controller("skyhook-kashem")
    n, dt = 50, 1e-3
    c.reset(n, dt)
    k = 1.0 - math.exp(-dt / c.window)
    ms = np.full(n, c.v_smooth**2)
    for _ in range(30):
        m = _measured(rng, n, special=False)
        m.v_rel = 3.0 * m.v_rel
        ms = ms + k * (m.v_rel**2 - ms)
        q = np.clip((np.sqrt(ms) - c.v_smooth) / (c.v_rough - c.v_smooth), 0.0, 1.0)
        gain = c.c_sky_smooth + q * (c.c_sky_rough - c.c_sky_smooth)
        np.testing.assert_array_equal(c.force(m), gain * m.body_vel)
        np.testing.assert_array_equal(c._ms, ms)
        np.testing.assert_array_equal(c.gain(), gain)
    assert c.gain().min() >= c.c_sky_rough and c.gain().max() <= c.c_sky_smooth


def test_pid_step_response():
    """A unit step of the body acceleration at sample 5: ``F_k = K_P + K_I y_k + K_D d_k`` with the
    trapezoidal leaky integrator ``y_k = y∞ + (q − y∞) p^(k−5)``, ``y∞ = 2q/(1 − p)``, and the
    filtered derivative ``d_k = db da^(k−5)`` (relative 1e-12)."""
    c = get_controller("pid", kp=100.0, ki=16000.0, kd=1.0)
    dt, n = 1e-3, 400
    c.reset(1, dt)
    wc = 2 * math.pi * 0.05
    p, q = (1 - wc * dt / 2) / (1 + wc * dt / 2), (dt / 2) / (1 + wc * dt / 2)
    tau = 1 / (2 * math.pi * 30.0)
    da, db = (2 * tau - dt) / (2 * tau + dt), 2 / (2 * tau + dt)
    yinf = 2 * q / (1 - p)
    got, ref = [], []
    z = np.zeros(1)
    for k in range(n):
        e = 1.0 if k >= 5 else 0.0
        got.append(c.force(Measured(k * dt, np.array([e]), z, z, z, z, z, z))[0])
        if k < 5:
            ref.append(0.0)
        else:
            j = k - 5
            ref.append(100.0 + 16000.0 * (yinf + (q - yinf) * p**j) + 1.0 * db * da**j)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", ["hinf", "pid-hinf"])
def test_hinf_equals_python_control_discrete_simulation(name):
    """The H∞ law's output equals python-control's simulation of ``K`` Tustin-discretised at the
    control period, driven by ``[x1 − x2, ẋ1]``, plus ``c0 v`` (the PID-H∞: α of it plus (1 − α)
    of the PID), relative 1e-9 (another state-space realisation, another rounding)."""
    control = pytest.importorskip("control")
    rng = np.random.default_rng(4)
    c = get_controller(name)
    h = c if name == "hinf" else c._hinf
    dt, n, steps = 1e-3, 3, 400
    c.reset(n, dt)
    ms = [_measured(rng, n, special=False) for _ in range(steps)]
    got = np.array([c.force(m) for m in ms])
    Kd = control.c2d(h.design.K, dt, method="tustin")
    ref = np.empty((steps, n))
    for i in range(n):
        u = np.array([[m.defl[i] for m in ms], [m.body_vel[i] for m in ms]])
        y = control.forced_response(Kd, T=np.arange(steps) * dt, U=u).outputs
        ref[:, i] = h.design.c0 * np.array([m.v_rel[i] for m in ms]) + np.ravel(y)
    if name == "pid-hinf":
        p = get_controller("pid")
        p.reset(n, dt)
        ref = c.alpha * ref + (1 - c.alpha) * np.array([p.force(m) for m in ms])
    np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-9 * np.max(np.abs(ref)))


# ---------------------------------------------------------------- the registry
def test_every_registry_law_is_one_registered_function():
    assert sorted(KIND.values()) == list(range(len(LAWS)))
    assert {k: v.kind for k, v in LAWS.items()} == KIND
    for name in controller_names():
        c = get_controller(name)
        assert isinstance(c, KernelLaw)
        for _, t in c._terms():
            assert t.kernel in LAWS


@pytest.mark.parametrize("name", list(LAWS))
def test_dispatch_calls_the_registered_function(name):
    """``law_force(kind, ...)`` is the registered function of that kind (same result, same state)."""
    k = LAWS[name]
    rng = np.random.default_rng(k.kind)
    order = 3
    if name == "hinf":
        P = np.concatenate([[1000.0, order], rng.normal(0, 1, order + 2 + order * order + 2 * order)])
    else:
        P = rng.uniform(0.1, 0.9, len(k.params))  # (Kashem's averaging factor k must be in (0, 1))
    ns = order if k.state < 0 else k.state
    for _ in range(20):
        S1 = np.abs(rng.normal(0, 0.1, ns + 2))
        S2 = S1.copy()
        args = tuple(float(x) for x in rng.normal(0, 1, 7))
        a = jit_all().law_force(k.kind, P, 0, S1, 1, *args)
        b = k.py(P, 0, S2, 1, *args)
        assert a == b or (a != a and b != b), name
        np.testing.assert_array_equal(S1, S2)


def test_changed_parameters_are_honoured_and_state_needs_a_reset():
    m = _measured(np.random.default_rng(5), 8, special=False)
    h = get_controller("hy-sh-gh-b")
    f0 = h.force(m)
    h.sky = 0.3
    f1 = h.force(m)
    cmax, cmin = h.c_max, h.c_min
    ref = (0.3 * np.where(on_skyhook(m), cmax, cmin) + h.gnd * np.where(on_groundhook(m), cmax, cmin)
           + h.bal * np.where(on_balance(m), cmax, cmin)) * m.v_rel
    np.testing.assert_allclose(f1, ref, rtol=1e-12)
    assert not np.array_equal(f0, f1)
    s = get_controller("skyhook")
    s.c_sky = 100.0
    np.testing.assert_array_equal(s.force(m), 100.0 * m.body_vel)
    p = get_controller("pid")
    with pytest.raises(InputError, match="reset"):
        p.force(m)
    p.reset(4, 1e-3)
    with pytest.raises(InputError, match="4 corners"):
        p.force(m)
    pidh = get_controller("pid-hinf")
    pidh.reset(8, 1e-3)
    pidh.force(m)
    pidh._pid.kp = 0.0  # a term's parameter changed: the composite's row follows
    pidh.reset(8, 1e-3)
    ref = get_controller("pid-hinf", kp=0.0)
    ref.reset(8, 1e-3)
    np.testing.assert_array_equal(pidh.force(m), ref.force(m))


# ---------------------------------------------------------------- the ECU around the laws
def test_clip_floats_equals_array_clip():
    rng = np.random.default_rng(0)
    n = 4000
    fw, v = 1000 * _grid(rng, n), _grid(rng, n)
    fw[::97] = np.nan
    lo, hi = 800 * _grid(rng, n), 800 * _grid(rng, n)
    lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)  # an envelope may sit wholly on the active side
    lo[:50], hi[:50] = lo[:50] + 5.0, lo[:50] + 5.0  # degenerate envelopes
    f, c = semi_active_clip(fw, v, lo, hi)
    ff, cf = semi_active_clip_floats(fw.tolist(), v.tolist(), lo.tolist(), hi.tolist())
    np.testing.assert_array_equal(np.array(ff), f)
    np.testing.assert_array_equal(np.array(cf), c)


DAMPERS = {"ideal": lambda: IdealVariableDamper(258.0, 2838.0), "onoff": lambda: OnOffDamper(258.0, 2838.0),
           "boucwen": BoucWenMRDamper, "spencer": SpencerMRDamper}


def _signals(seed, n=60, corners=4):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 1e-3
    ph = rng.uniform(0, 2 * np.pi, corners)
    ba = np.sin(2 * np.pi * 1.3 * t[:, None] + ph) + 0.2 * rng.standard_normal((n, corners))
    wa = 10 * np.sin(2 * np.pi * 10 * t[:, None] + ph)
    x = 0.02 * np.sin(2 * np.pi * 6 * t[:, None] + ph)
    v = 0.2 * 2 * np.pi * np.cos(2 * np.pi * 6 * t[:, None] + ph)
    v[10, 0] = 0.0
    return t, ba, wa, x, v


def _ecu_run(name, damper, sensors, sig):
    t, ba, wa, x, v = sig
    ecu = ECU(get_controller(name), damper, sensors=sensors)
    ecu.reset(x.shape[1])
    rec = []
    for k in range(t.size):
        cmd = ecu.update(t[k], ba[k], wa[k], x[k], v[k])
        damper.step(x[k], v[k], ecu.dt, cmd)
        rec.append((ecu.f_wanted, ecu.f_target, ecu.clipped, ecu.command))
    return rec


@pytest.mark.parametrize("dname", list(DAMPERS))
def test_ecu_float_loops_equal_its_numpy_path(dname):
    """4 corners (the float loops of envelope, projection and inverse) against the same 4 corners
    repeated 5 times (20 > SMALL: NumPy): the ideal and on-off dampers bit for bit; the MR models to
    1e-9 relative (their NumPy step may round a transcendental function differently, and Spencer's
    array step is another Newton iteration)."""
    sig = _signals(1)
    rep = 5
    assert 4 * rep > SMALL
    big_sig = (sig[0], *(np.tile(a, (1, rep)) for a in sig[1:]))
    for name in controller_names():
        sensors = SensorModel(latency=2.5e-3)
        few = _ecu_run(name, DAMPERS[dname](), sensors, sig)
        many = _ecu_run(name, DAMPERS[dname](), SensorModel(latency=2.5e-3), big_sig)
        for k, (a, b) in enumerate(zip(few, many, strict=True)):
            for i, what in enumerate(("f_wanted", "f_target", "clipped", "command")):
                msg = f"{name}/{dname}: {what} at step {k}"
                if dname in ("ideal", "onoff") or i == 2:
                    if i == 2 and dname not in ("ideal", "onoff"):
                        continue  # a clip decision may flip on a rounding difference
                    np.testing.assert_array_equal(a[i], b[i][:4], err_msg=msg)
                else:
                    np.testing.assert_allclose(a[i], b[i][:4], rtol=1e-9, atol=1e-9 * max(1.0, np.max(np.abs(b[i]))),
                                               err_msg=msg)
                assert a[i].dtype == b[i].dtype


class _Meas:
    def __init__(self, with_rear=True):
        self.corners = ["front_L", "front_R", "rear_L", "rear_R"]
        self.deflection = np.array([0.01, -0.02, 0.005, 0.0])
        self.deflection_rate = np.array([0.1, -0.2, 0.05, 0.3])
        self.tire_force = np.zeros(4)
        self._acc = np.arange(12.0).reshape(4, 3)
        self.acc = {"frame_front": self._acc[0], "axle_front": self._acc[2]}
        if with_rear:
            self.acc.update({"frame_rear": self._acc[1], "axle_rear": self._acc[3]})


@pytest.mark.parametrize("with_rear", [True, False])
def test_truck_plugin_reads_the_right_sites_and_logs_independent_arrays(with_rear):
    from types import SimpleNamespace

    meas = _Meas(with_rear)
    ecu = ECU(get_controller("passive", c=1000.0), IdealVariableDamper(100.0, 5000.0))
    plug = TruckPlugin(ecu)
    plug.reset(SimpleNamespace(corners=meas.corners, control_period=1e-3, speed=10.0, params=None))
    seen = []
    orig = ecu.update

    def spy(t, ba, wa, defl, vel, *a):
        seen.append((ba.copy(), wa.copy()))
        return orig(t, ba, wa, defl, vel, *a)

    ecu.update = spy
    f1 = plug.step(0.001, meas).copy()
    meas._acc[:, 2] += 100.0  # the truck updates the views in place
    meas.deflection_rate[:] = -meas.deflection_rate
    f2 = plug.step(0.002, meas)
    rear = [5.0, 5.0] if with_rear else [0.0, 0.0]
    np.testing.assert_array_equal(seen[0][0], [2.0, 2.0] + rear)
    np.testing.assert_array_equal(seen[0][1], [8.0, 8.0] + ([11.0, 11.0] if with_rear else [0.0, 0.0]))
    np.testing.assert_array_equal(seen[1][0][:2], [102.0, 102.0])
    # passive c = 1000 N s/m on the extension rate -(compression rate), within the damper's range
    np.testing.assert_allclose(f1, -1000.0 * np.array([0.1, -0.2, 0.05, 0.3]), rtol=1e-12)
    np.testing.assert_array_equal(plug.log["f_delivered"][0], f1)  # not overwritten by step 2
    np.testing.assert_array_equal(plug.log["f_delivered"][1], f2)
    assert plug.log["f_target"][0] is not plug.log["f_target"][1]
    quiet = TruckPlugin(ECU(get_controller("passive"), IdealVariableDamper()), log=False)
    quiet.reset(SimpleNamespace(corners=meas.corners, control_period=1e-3, speed=10.0, params=None))
    quiet.step(0.001, meas)
    assert quiet.log["t"] == []
