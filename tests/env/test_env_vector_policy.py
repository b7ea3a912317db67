"""Vectorised env (mujoco.batch) and the learned-policy file, plugin and CLI."""

import json

import numpy as np
import pytest

from truckride import env
from truckride.cli import main
from truckride.control.linear_policy import FEATURES, LinearPolicy
from truckride.params import load_params
from truckride.truck.semi_active import policy_plugin


def test_vector_env_equals_single_env_truck_by_truck():
    """Each truck of the batch is bit-identical to its own single env (same road, passive action)."""
    kw = {"random": 5, "duration": 0.1, "speed": 60 / 3.6, "action_repeat": 2}
    v = env.VectorRide(2, kw)
    v.reset()
    R, rows, done = [], [], False
    while not done:
        _, r, done = v.step(v.passive_action)
        R.append(r)
        rows.append(np.array(v._sd))
    R, rows = np.array(R), np.array(rows)
    for i in range(2):
        sc = v.scenarios[i]
        e = env.load("ride", task_kwargs={**kw, "road_class": sc["road_class"], "road_seed": sc["road_seed"]})
        ts, rr, sd = e.reset(), [], []
        while not ts.last():
            ts = e.step(e.task.passive_action)
            rr.append(ts.reward)
            sd.append(e.physics.data.sensordata.copy())
        np.testing.assert_array_equal(np.array(sd), rows[:, i])
        np.testing.assert_array_equal(np.array(rr), R[:, i])
    with pytest.raises(ValueError, match=r"actions must have shape \(2, 4\)"):
        v.step(np.zeros(4))


def test_policy_file_roundtrip_and_bad_files(tmp_path):
    pol = LinearPolicy(np.arange(12.0).reshape(2, 6) / 10, ["front", "rear"])
    f = pol.save(tmp_path / "p.json")
    back = LinearPolicy.load(f)
    np.testing.assert_array_equal(back.theta, pol.theta)
    d = json.loads(f.read_text())
    d["theta"] = [[0.0] * 5] * 2
    (tmp_path / "bad.json").write_text(json.dumps(d))
    with pytest.raises(ValueError, match=r"policy theta must be finite with shape \(2, 6\)"):
        LinearPolicy.load(tmp_path / "bad.json")
    d["features"] = ["x"]
    (tmp_path / "lay.json").write_text(json.dumps(d))
    with pytest.raises(ValueError, match=r"uses the observation layout"):
        LinearPolicy.load(tmp_path / "lay.json")
    with pytest.raises(ValueError, match=r"does not exist"):
        policy_plugin(tmp_path / "none.json", load_params("realistic"))


def test_zero_policy_is_near_passive_in_drive(tmp_path):
    """θ = 0 asks for the passive force up to the ε = 1 mm/s regularisation of c* = F*/v_rel near the
    velocity reversals: a_v within 5e-5 (measured 5.5e-6 and 7.8e-6 on two machines), and not
    bit-identical (the policy path ran: the regularisation is its only trace)."""
    from truckride.env.learn import ride_metrics
    from truckride.env.ride import build_road
    from truckride.truck.simulate import TruckSimulation

    p = load_params("realistic")
    f = LinearPolicy(np.zeros((2, len(FEATURES))), ["front", "rear"]).save(tmp_path / "zero.json")
    hf = build_road(p, "C", 60 / 3.6, 1.5, 3)
    a = ride_metrics(TruckSimulation(p, hf, speed=60 / 3.6, duration=1.5).run(plugin=policy_plugin(f, p)), 0.3,
                     ["front_L", "front_R", "rear_L", "rear_R"])
    b = ride_metrics(TruckSimulation(p, hf, speed=60 / 3.6, duration=1.5).run(), 0.3,
                     ["front_L", "front_R", "rear_L", "rear_R"])
    assert a["a_v"] == pytest.approx(b["a_v"], rel=5e-5)
    assert a["a_v"] != b["a_v"]


def test_learn_cli_bad_input(tmp_path, capsys):
    assert main(["learn", "--out", str(tmp_path / "o"), "--budget", "3"]) == 2
    assert "--budget must be >= 8" in capsys.readouterr().err
    (tmp_path / "x.json").write_text('{"format": "other"}')
    assert main(["learn", "--out", str(tmp_path / "o"), "--compare-only", str(tmp_path / "x.json")]) == 2
    err = capsys.readouterr().err
    assert "is not a truckride-linear-policy file" in err and len(err.strip().splitlines()) == 1
