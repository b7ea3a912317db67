"""Issue 24, items 7, 17, 18, 24: registration, headless import, info units, the policy reader,
the environment's argument checks and learning on the default truck."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from truckride import env
from truckride.cli import main
from truckride.control.linear_policy import FEATURES, LinearPolicy
from truckride.params import load_params

PY = sys.executable


def _fresh(code: str, **env_over) -> subprocess.CompletedProcess:
    e = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "MUJOCO_GL",
                                                           "PYOPENGL_PLATFORM")}
    e.update(env_over)
    return subprocess.run([PY, "-c", code], capture_output=True, text=True, env=e, timeout=300)


# ------------------------------------------------------------------ item 7
def test_gym_make_in_a_fresh_interpreter_and_headless_load_is_quiet():
    """gymnasium >= 1.0 reads no plugin entry points: its module:id form imports and registers;
    a headless load prints no GLFW warning; info names its units."""
    pytest.importorskip("gymnasium")
    r = _fresh("import gymnasium as gym\n"
               "e = gym.make('truckride.env:truckride/TruckRide-v0', task_kwargs={'duration': 0.01})\n"
               "obs, info = e.reset(seed=2)\n"
               "print(sorted(info)); print(abs(info['speed_kmh'] - 3.6 * info['speed_m_s']) < 1e-9)\n"
               "import os; print(os.environ['MUJOCO_GL'])")
    assert r.returncode == 0, r.stderr
    out = r.stdout.splitlines()
    assert out[0] == str(sorted(["road_class", "road_seed", "sensor_seed", "speed_kmh", "speed_m_s"]))
    assert out[1] == "True" and out[2] in ("osmesa", "egl", "disable")
    assert "GLFW" not in r.stderr and "DISPLAY" not in r.stderr, r.stderr


def test_user_mujoco_gl_is_kept():
    assert env._headless_gl({"MUJOCO_GL": "glfw"}) is None
    assert env._headless_gl({"DISPLAY": ":0"}) is None
    e = {}
    assert env._headless_gl(e) in ("osmesa", "egl", "disable") and e["MUJOCO_GL"] == env._headless_gl({})


# ------------------------------------------------------------------ item 24
@pytest.mark.parametrize("kw, match", [
    ({"speed_range": 5}, r"speed_range must be two speeds \(low, high\) \[m/s\], got 5"),
    ({"speed_range": (1, 2, 3)}, r"speed_range must be two speeds"),
    ({"sensor_noise": 5}, r"sensor_noise must be a dict of noise channel -> standard deviation, got 5"),
    ({"params": 42}, r"params must be a parameter-set name .* got 42"),
    ({"random": "abc"}, r"random must be a seed \(an integer from 0 to 2\*\*32 - 1\).* got 'abc'"),
    ({"random": -1}, r"random must be a seed"),
    ({"duration": 1e9}, r"duration 1e\+09 s at 90 km/h needs about .* GiB .* at most 2 GiB is allowed"),
    ({"duration": 1e-9}, r"duration must be at least one control period \(0.001 s\), got 1e-09 s"),
    ({"road_classes": 5}, r"road_classes must be a non-empty list of ISO 8608 classes"),
    ({"envelope": 5}, r"envelope must be \(c_min, c_max\)"),
    ({"axis_weights": "ab"}, r"axis_weights must be three numbers >= 0"),
    ({"observe_state": "no"}, r"observe_state must be True or False, got 'no'"),
    ({"speed": 500.0}, r"speed must be in \(0, 111.111\) m/s, got 500"),
])
def test_bad_task_kwargs_are_value_errors(kw, match):
    with pytest.raises(ValueError, match=match):
        env.load("ride", task_kwargs=kw)


def test_bad_kwargs_containers():
    with pytest.raises(ValueError, match=r"task_kwargs must be a dict of argument name -> value \(or None\), got 5"):
        env.load("ride", task_kwargs=5)
    with pytest.raises(ValueError, match=r"environment_kwargs must be a dict"):
        env.load("ride", environment_kwargs=[1])
    pytest.importorskip("gymnasium")
    with pytest.raises(ValueError, match=r"task_kwargs must be a dict .* got 5"):
        env.GymnasiumEnv(task_kwargs=5)


def test_shortest_episode_runs():
    e = env.load("ride", task_kwargs={"duration": 0.001, "random": 1})
    ts = e.reset()
    ts = e.step(e.task.passive_action)
    assert ts.last()


# ------------------------------------------------------------------ item 17
def _good():
    return LinearPolicy(np.full((2, len(FEATURES)), 0.1), ["front", "rear"]).to_dict()


@pytest.mark.parametrize("change, match", [
    ({"theta": [["1"] * 6] * 2}, r"every gain a number, got '1'"),
    ({"theta": [[0.0] * 6, [0.0] * 5]}, r"got rows of lengths \[6, 5\]"),
    ({"theta": {"a": 1}}, r"a list of 2 rows of 6 numbers, got \{'a': 1\}"),
    ({"theta": [[True] * 6] * 2}, r"every gain a number, got True"),
    ({"axles": 5}, r"policy axles must be a list of distinct axle names .* got 5"),
    ({"features": 5}, r"uses the observation layout 5, this version reads"),
    ({"training": "abc"}, r"policy training must be a dict .* got 'abc'"),
    ({"damper": "mr"}, r"policy damper must be one of ideal, spencer, boucwen, got 'mr'"),
    ({"version": 2}, r"version 2 is not read"),
    ({"epsilon_m_per_s": 0.5}, r"epsilon_m_per_s 0.5 is not this law's"),
    ({"extra": 1}, r"unknown key\(s\) 'extra'; allowed: format"),
])
def test_policy_reader_refuses_bad_files(tmp_path, change, match):
    f = tmp_path / "p.json"
    f.write_text(json.dumps({**_good(), **change}))
    with pytest.raises(ValueError, match=match):
        LinearPolicy.load(f)


def test_policy_reader_deep_nan_large_and_empty(tmp_path):
    f = tmp_path / "deep.json"
    f.write_text("[" * 200_000 + "]" * 200_000)
    with pytest.raises(ValueError, match=r"is nested too deeply to be a policy file"):
        LinearPolicy.load(f)
    f = tmp_path / "nan.json"
    f.write_text(json.dumps(_good()).replace("0.1", "NaN", 1))
    with pytest.raises(ValueError, match=r"is not JSON: NaN is not a number a policy file may hold"):
        LinearPolicy.load(f)
    big = tmp_path / "big.json"
    with open(big, "wb") as fh:  # sparse: 257 MiB on paper, nothing on disk
        fh.truncate(257 * 2**20)
    with pytest.raises(ValueError, match=r"is 257 MiB; at most 256 MiB can be read"):
        LinearPolicy.load(big)
    with pytest.raises(ValueError, match=r"policy file path is empty"):
        LinearPolicy.load("")
    doc = Path(__file__).resolve().parents[2] / "docs" / "learning" / "policy.json"  # the docs' policy reads
    assert LinearPolicy.load(doc, axles=["front", "rear"]).theta.shape == (2, 6)


@pytest.mark.parametrize("argv", [
    ["drive", "--duration", "0.5", "--controller", "policy:{f}"],
    ["learn", "--out", "{o}", "--compare-only", "{f}"],
])
def test_bad_policy_file_in_cli_is_one_line(tmp_path, capsys, argv):
    f = tmp_path / "p.json"
    f.write_text(json.dumps({**_good(), "theta": [["x"] * 6] * 2}))
    args = [a.format(f=f, o=tmp_path / "o") for a in argv]
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "every gain a number, got 'x'" in err[0]
    assert not (tmp_path / "o").exists()


# ------------------------------------------------------------------ item 18
@pytest.mark.parametrize("seed", ["-1", str(2**32), "abc"])
def test_learn_seed_is_checked(tmp_path, capsys, seed):
    with pytest.raises(SystemExit) as ex:  # argparse's exit
        main(["learn", "--out", str(tmp_path / "L"), "--budget", "8", "--seed", seed, "--no-compare"])
    assert ex.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "the seed must be an integer from 0 to 4294967295" in err[0]
    assert not (tmp_path / "L").exists()


def test_train_options_checked_before_anything(tmp_path):
    from truckride.env.learn import train

    with pytest.raises(ValueError, match=r"seed must be an integer from 0 to 4294967295, got -1"):
        train(tmp_path / "L", seed=-1, budget=8)
    with pytest.raises(ValueError, match=r"duration must be in \(0, 600\) s, got 1e\+09"):
        train(tmp_path / "L", duration=1e9, budget=8)
    with pytest.raises(ValueError, match=r"params must be a parameter-set name"):
        train(tmp_path / "L", params=42, budget=8)
    assert not (tmp_path / "L").exists()


def test_failed_training_leaves_no_folder(tmp_path, monkeypatch):
    import truckride.env.learn as L

    def boom(*a, **k):
        raise L.InputError("simulated failure")

    monkeypatch.setattr(L, "_av_fleet", boom)
    with pytest.raises(ValueError, match="simulated failure"):
        L.train(tmp_path / "L", budget=8, duration=0.2, run_in=0.05, progress=None)
    assert not (tmp_path / "L").exists()


def test_training_fleet_equals_the_loop_on_the_default_truck():
    """The default truck (Fancher leaves) trains on VectorRide: its passive trucks equal the Python
    loop to round-off (1e-12); a policy truck differs by the first period only (the env acts on the t = 0
    observation, the plugin after the first step): measured 4.4e-4 relative on this road."""
    from truckride.comfort import weight
    from truckride.env.learn import TRAIN_DEFAULTS, _av_fleet
    from truckride.env.ride import build_road
    from truckride.truck.semi_active import PolicyPlugin
    from truckride.truck.simulate import TruckSimulation

    p = load_params("realistic")
    v = 60 / 3.6
    sim = TruckSimulation(p, build_road(p, "C", v, 1.0, 3), speed=v, duration=1.0)
    assert sim.stepped is not None  # the case the batch engine refuses with a Python plugin

    def av(sig):
        return np.sqrt(sum(np.mean(weight(sig[f"seat_acc_{x}"][1:], sig.fs, w, method="iir") ** 2)
                           for x, w in zip("xyz", ("Wd", "Wd", "Wk"), strict=True)))

    th = 0.3 * np.random.default_rng(3).standard_normal((2, len(FEATURES)))
    a, a0 = _av_fleet(p, [("C", 3)], v, {**TRAIN_DEFAULTS, "duration": 1.0, "run_in": 0.0}, [th], 1)
    # equal to round-off: 1 ulp of a_v measured since the Fancher hook also reads the new qvel (the
    # batch's bound rows and mjData's arrays reach the same numba hook; the first differing digit
    # is the 16th), before that bit for bit
    assert a0[0] == pytest.approx(av(sim.run(leaf_forces=False, engine="python-loop")), rel=1e-12, abs=0.0)
    pol = LinearPolicy(th, ["front", "rear"])
    assert a[0, 0] == pytest.approx(av(sim.run(plugin=PolicyPlugin(pol, p), leaf_forces=False, engine="python-loop")), rel=2e-3)


@pytest.mark.slow
def test_learn_runs_on_the_default_truck(tmp_path, capsys):
    out = tmp_path / "L"
    assert main(["learn", "--out", str(out), "--budget", "8", "--no-compare", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["training"]["generations"] == 1
    assert LinearPolicy.load(out / "policy.json", axles=["front", "rear"]).params == "realistic"
