"""The compiled ECU kernel against the Python ECU (truckride.control.compiled).

The laws' arithmetic is shared: both call the registered scalar functions of
:mod:`truckride.control.kernels` on the rows and state the law packed. The sensor model, the
projection and the memoryless dampers' inverse are the kernel's own code, doing the Python ECU's
floating-point operations in the same order. So the two must agree bit for bit: every truck law of
the registry, both memoryless dampers, three sensor models (ideal; noise + a fractional latency;
the exact body velocity with latency), 300 periods of random signals through two plugins built alike
(the actuator force, the delivered damper force and the clip flags all equal).
"""

import numpy as np
import pytest

from truckride.control import SensorModel, controller_names
from truckride.control.compiled import NotCompilable, ecu_period, pack_plugin
from truckride.params import load_params
from truckride.truck.plugin import Measurements, PluginInfo
from truckride.truck.semi_active import make_truck_plugin

CORNERS = ["front_left", "front_right", "rear_left", "rear_right"]
#: pid-double-hinf fixes its weights to the reference quarter car: refused on the truck
LAWS = [n for n in controller_names() if n != "pid-double-hinf"]
SENSORS = {
    "ideal": None,
    "noise+latency": lambda: SensorModel(noise={"body_acc": 0.1, "wheel_acc": 0.5, "defl": 1e-4, "v_rel": 0.01},
                                         latency=2.5e-3, seed=3),
    "true-velocity": lambda: SensorModel(velocity="true", latency=2e-3),
}


@pytest.fixture(scope="module")
def params():
    return load_params("realistic")


def _pair(params, law, damper, sensors):
    info = PluginInfo(CORNERS, 1e-3, 60 / 3.6, params)
    a, _ = make_truck_plugin(params, law, damper=damper, sensors=sensors, compiled=False)
    b, _ = make_truck_plugin(params, law, damper=damper, sensors=sensors, compiled=False)
    a.reset(info)
    b.reset(info)
    return a, b


@pytest.mark.parametrize("sensors", list(SENSORS))
@pytest.mark.parametrize("damper", ["ideal", "onoff"])
@pytest.mark.parametrize("law", LAWS)
def test_kernel_equals_the_python_ecu(params, law, damper, sensors):
    py, other = _pair(params, law, damper, SENSORS[sensors])
    c = pack_plugin(other)
    out = c.outputs()
    rng = np.random.default_rng(0)
    worst, scale = 0.0, 0.0
    for k in range(300):
        ba, wa = rng.normal(0, 1, 4), rng.normal(0, 5, 4)
        de, ra, vt = rng.normal(0, 0.01, 4), rng.normal(0, 0.1, 4), rng.normal(0, 0.1, 4)
        m = Measurements(k * 1e-3, CORNERS, de, ra, np.zeros(4), body_acc_z=ba, wheel_acc_z=wa, body_vel_z=vt)
        f_py = py.step(k * 1e-3, m)
        ecu_period(c, ba, wa, de, ra, vt, c.draw_noise(1)[0], out)
        d_py = py.log["f_delivered"][-1]
        worst = max(worst, float(np.max(np.abs(out["f_out"] - f_py))), float(np.max(np.abs(out["f_del"] - d_py))))
        scale = max(scale, float(np.max(np.abs(d_py))))
        assert np.array_equal(out["clipped"], np.concatenate([tp.ecu.clipped for _, tp in py.groups]))
    assert scale > 0
    assert worst == 0.0, f"{law}/{damper}/{sensors}: {worst:.3g} N of {scale:.3g} N"


def test_plugin_step_uses_the_kernel_and_equals_the_python_path(params):
    info = PluginInfo(CORNERS, 1e-3, 60 / 3.6, params)
    fast, _ = make_truck_plugin(params, "hy-sh-gh-b")
    ref, _ = make_truck_plugin(params, "hy-sh-gh-b", compiled=False)
    fast.reset(info)
    ref.reset(info)
    assert fast._cpl is not None and ref._cpl is None
    rng = np.random.default_rng(1)
    for k in range(200):
        m = Measurements(k * 1e-3, CORNERS, rng.normal(0, 0.01, 4), rng.normal(0, 0.1, 4), np.zeros(4),
                         body_acc_z=rng.normal(0, 1, 4), wheel_acc_z=rng.normal(0, 5, 4),
                         body_vel_z=rng.normal(0, 0.1, 4))
        assert np.array_equal(fast.step(m.t, m), ref.step(m.t, m))
    sf, sr = fast.summary(), ref.summary()
    assert sf == sr


@pytest.mark.parametrize("damper", ["spencer", "boucwen"])
def test_mr_dampers_have_no_compiled_form(params, damper):
    p, _ = make_truck_plugin(params, "skyhook", damper=damper)
    p.reset(PluginInfo(CORNERS, 1e-3, 60 / 3.6, params))
    assert p._cpl is None
    with pytest.raises(NotCompilable, match="damper"):
        pack_plugin(p)


def test_noise_blocks_equal_period_draws(params):
    """The compiled engine draws a block of K periods' sensor noise at once
    (:meth:`CompiledECU.draw_noise`); the kernel is the ECU only if that block equals K draws of one
    period each from ECUs packed alike (same seed, every axle's generator, the (K, 4, nc) layout)."""
    ecus = [pack_plugin(_pair(params, "skyhook", "ideal", SENSORS["noise+latency"])[1]) for _ in range(2)]
    block = ecus[0].draw_noise(50)
    periods = np.stack([ecus[1].draw_noise(1)[0] for _ in range(50)])
    assert block.shape == (50, 4, ecus[0].nc) and np.all(np.isfinite(block))
    assert np.array_equal(block, periods)
    assert np.std(block) == pytest.approx(1.0, rel=0.1)  # standard normal, 800 draws: 4 sigma = 0.1
    # one draw per corner, not one column broadcast to all four
    assert not np.array_equal(block[:, :, 0], block[:, :, -1])
    # ideal sensors draw nothing: zeros, and the generators are not advanced
    quiet = pack_plugin(_pair(params, "skyhook", "ideal", SENSORS["ideal"])[1])
    assert not np.any(quiet.draw_noise(5))
