"""Campaign parsing, every design, run ids and normalisation, the resolved file, bad input (one line, nearest names)."""

import hashlib
import json
import tomllib

import numpy as np
import pytest

from truckride.errors import InputError
from truckride.experiments import campaign_from_dict, load_campaign
from truckride.experiments.spec import MAX_RUNS, canonical_json


def qc(factors, design=None, **exp):
    d = {"experiment": {"model": "quarter_car", **exp}, "factors": factors}
    if design is not None:
        d["design"] = design
    return campaign_from_dict(d)


def test_grid_is_the_full_factorial_in_file_order():
    c = campaign_from_dict({"experiment": {"duration": 3.0, "run_in": 1.0},
                            "factors": {"road": ["B", "C"], "speed": [40, 60, 80], "seed": [1, 2],
                                        "seat.suspension_k": [5000, 7000.0]}})
    runs = c.runs()
    assert c.planned_runs() == len(runs) == 2 * 3 * 2 * 2
    cols = [r.column_dict() for r in runs]
    assert [(x["road"], x["speed"], x["seed"], x["seat.suspension_k"]) for x in cols[:3]] == [
        ("B", 40.0, 1, 5000.0), ("B", 40.0, 1, 7000.0), ("B", 40.0, 2, 5000.0)]
    # types: km/h as float, the seed an integer, an integer accepted for a float parameter
    assert isinstance(cols[0]["speed"], float) and isinstance(cols[0]["seed"], int)
    assert len({r.run_id for r in runs}) == len(runs)


def test_run_id_is_sha256_of_the_canonical_spec():
    """Independent of dict order and of how a number was written (60 vs 60.0)."""
    a = qc({"speed": [60], "damping": [1000]}).runs()[0]
    b = campaign_from_dict({"factors": {"damping": [1000.0], "speed": [60.0]},
                            "experiment": {"model": "quarter_car"}}).runs()[0]
    assert a.run_id == b.run_id
    spec = a.spec
    text = json.dumps(spec, sort_keys=True, separators=(",", ":"))
    assert a.run_id == hashlib.sha256(text.encode()).hexdigest()[:16]
    assert canonical_json(spec) == a.canonical
    # the parameter set's content is in the spec
    assert len(spec["params_sha256"]) == 64 and spec["speed"] == 60.0 and spec["overrides"] == {"damping": 1000.0}


def test_normalisation_removes_what_does_not_apply():
    """No controller: no damper and no controller parameters; a law-scoped parameter only on its
    law; identical runs once."""
    c = campaign_from_dict({"experiment": {"duration": 3.0, "run_in": 1.0},
                            "factors": {"controller": ["none", "passive", "skyhook"],
                                        "damper": ["ideal", "onoff"],
                                        "controller.skyhook.c_sky": [1.0e4, 2.0e4]}})
    runs = c.runs()
    assert c.planned_runs() == 12
    by = {}
    for r in runs:
        by.setdefault(r.spec["controller"], []).append(r)
    assert len(by["none"]) == 1 and by["none"][0].spec["damper"] is None
    assert by["none"][0].spec["controller_params"] == {}
    assert len(by["passive"]) == 2 and all(r.spec["controller_params"] == {} for r in by["passive"])
    assert len(by["skyhook"]) == 4
    assert {r.spec["controller_params"]["c_sky"] for r in by["skyhook"]} == {1.0e4, 2.0e4}
    assert {r.column_dict()["controller.skyhook.c_sky"] for r in by["passive"]} == {None}


def test_lhs_sobol_random_map_the_unit_cube():
    """LHS: each factor's n values fall one in each of n equal strata; integer ranges include both
    ends; log ranges are geometric; a list factor is sampled by equal shares; cross multiplies."""
    n = 16
    f = {"damping": {"min": 500.0, "max": 4000.0}, "spring_rate": {"min": 1e4, "max": 4e4, "log": True},
         "road": ["B", "C"], "speed": [40, 80]}
    c = qc(f, {"kind": "lhs", "n": n, "seed": 3, "cross": ["speed"]})
    runs = c.runs()
    assert len(runs) == c.planned_runs() == 2 * n
    pts = c.points()[::2]  # one per sampled point (speed crossed inside)
    d = np.array([p["damping"] for p in pts])
    strata = np.floor((d - 500.0) / 3500.0 * n).astype(int)
    assert sorted(strata) == list(range(n))
    k = np.array([p["spring_rate"] for p in pts])
    ls = np.floor(np.log(k / 1e4) / np.log(4.0) * n).astype(int)
    assert sorted(ls) == list(range(n))
    assert {p["road"] for p in pts} == {"B", "C"} and sum(p["road"] == "B" for p in pts) == n // 2
    assert [p["speed"] for p in c.points()[:2]] == [40.0, 80.0]
    s = qc({"damping": {"min": 0.0, "max": 1.0}}, {"kind": "sobol", "n": 8, "seed": 1}).points()
    v = sorted(p["damping"] for p in s)
    assert [int(x * 8) for x in v] == list(range(8))  # a scrambled Sobol' 2^3 net: one per eighth
    r1 = qc({"damping": {"min": 0.0, "max": 1.0}}, {"kind": "random", "n": 5, "seed": 7}).points()
    assert [p["damping"] for p in r1] == list(np.random.default_rng(7).random((5, 1))[:, 0])
    ci = campaign_from_dict({"experiment": {"duration": 3.0, "run_in": 1.0},
                             "factors": {"seed": {"min": 1, "max": 3}}, "design": {"kind": "random", "n": 60}})
    seeds = [p["seed"] for p in ci.points()]
    assert set(seeds) == {1, 2, 3} and all(isinstance(x, int) for x in seeds)


def test_grid_of_a_range_needs_levels():
    c = qc({"damping": {"min": 500.0, "max": 2000.0, "levels": 4}})
    assert [r.column_dict()["damping"] for r in c.runs()] == [500.0, 1000.0, 1500.0, 2000.0]
    g = qc({"damping": {"min": 100.0, "max": 10000.0, "levels": 3, "log": True}})
    assert [r.column_dict()["damping"] for r in g.runs()] == pytest.approx([100.0, 1000.0, 10000.0], rel=1e-12)
    with pytest.raises(InputError, match="give levels = N for a grid design"):
        qc({"damping": {"min": 500.0, "max": 2000.0}})


def test_resolved_toml_reloads_to_the_same_campaign(tmp_path):
    (tmp_path / "truck.toml").write_text((__import__("truckride.params", fromlist=["x"]).BUILTIN_SETS["realistic"])
                                         .read_text())
    spec = tmp_path / "c.toml"
    spec.write_text('[experiment]\nname = "x"\nparams = "truck.toml"\nduration = 3.0\nrun_in = 1.0\n'
                    '[factors]\nspeed = [40, 60]\n"axles.front.suspension.damping" = {min = 1e4, max = 3e4}\n'
                    '[design]\nkind = "sobol"\nn = 4\nseed = 2\n')
    c = load_campaign(spec)
    assert c.fixed["params"] == str((tmp_path / "truck.toml").resolve())
    from truckride.experiments.runner import campaign_text

    text = campaign_text(c)
    again = campaign_from_dict(tomllib.loads(text))
    assert again.fingerprint() == c.fingerprint()
    assert [r.run_id for r in again.runs()] == [r.run_id for r in c.runs()]
    # a different parameter file content is a different campaign and different runs
    (tmp_path / "truck.toml").write_text((tmp_path / "truck.toml").read_text().replace("mass = 750.0", "mass = 760.0"))
    changed = load_campaign(spec)
    assert changed.fingerprint() != c.fingerprint()
    assert not {r.run_id for r in changed.runs()} & {r.run_id for r in c.runs()}


def test_parameter_paths_by_name_and_index_are_the_same_parameter():
    a = campaign_from_dict({"experiment": {"duration": 3.0, "run_in": 1.0},
                            "factors": {"axles.rear.tire.stiffness": [8e5]}})
    b = campaign_from_dict({"experiment": {"duration": 3.0, "run_in": 1.0},
                            "factors": {"axles.1.tire.stiffness": [8e5]}})
    from truckride.experiments.models import param_space

    ra, rb = a.runs()[0].spec, b.runs()[0].spec
    pa = param_space("truck", "realistic", ra["params_sha256"]).apply(ra["overrides"])
    pb = param_space("truck", "realistic", rb["params_sha256"]).apply(rb["overrides"])
    assert pa == pb and pa.axles[1].tire.stiffness == 8e5 and pa.axles[0].tire.stiffness == 9e5


@pytest.mark.parametrize("factors, msg", [
    ({"seat.suspension_kk": [1.0]}, r"unknown factor 'seat.suspension_kk'.*nearest: seat.suspension_k"),
    ({"axles.front.suspenion.damping": [1.0]}, r"nearest: axles.front.suspension.damping"),
    ({"sped": [60]}, r"unknown factor 'sped'.*nearest: speed"),
    ({"speed": []}, r"factor 'speed' has no values"),
    ({"speed": ["fast"]}, r"factor 'speed' must be a number, got 'fast'"),
    ({"seed": [1.5]}, r"factor 'seed' must be an integer, got 1.5"),
    ({"road": ["Q"]}, r"unknown road class 'Q'"),
    ({"controller": ["skyhok"]}, r"unknown controller 'skyhok'; nearest: skyhook"),
    ({"speed": [500]}, r"speed must be > 0 and < 400 km/h, got 500"),
    ({"seat.suspension_k": [-5.0]}, r"seat.suspension_k = -5.0: .*suspension_k must be"),
    ({"speed": {"min": 80, "max": 40}}, r"min must be < max"),
    ({"road": {"min": 1, "max": 2}}, r"factor 'road' is not numeric"),
    ({"controller": ["skyhook"], "controller.c_skyy": [1e4]}, r"controller 'skyhook'.*unknown parameter 'c_skyy'"),
])
def test_bad_factors_are_one_line_errors(factors, msg):
    with pytest.raises(InputError, match=msg) as e:
        campaign_from_dict({"experiment": {"duration": 3.0, "run_in": 1.0}, "factors": factors}).runs()
    assert "\n" not in str(e.value)


@pytest.mark.parametrize("data, msg", [
    ({"factors": {}}, r"\[factors\] is empty"),
    ({"experiment": {"duraton": 3.0}, "factors": {"speed": [60]}}, r"unknown key 'duraton'.*nearest: duration"),
    ({"experiment": {"model": "bus"}, "factors": {"speed": [60]}}, r"unknown model 'bus'"),
    ({"factors": {"speed": [60]}, "desing": {}}, r"unknown table \[desing\]"),
    ({"factors": {"speed": [60]}, "design": {"kind": "taguchi"}}, r"unknown design kind 'taguchi'"),
    ({"factors": {"speed": [60]}, "design": {"kind": "lhs"}}, r"needs n, an integer >= 1"),
    ({"factors": {"speed": [60]}, "design": {"kind": "grid", "n": 4}}, r"n is for random, lhs and sobol"),
    ({"factors": {"speed": [60]}, "design": {"kind": "lhs", "n": 4, "cross": ["seed"]}}, r"cross names 'seed'"),
    ({"experiment": {"duration": 2.0, "run_in": 3.0}, "factors": {"speed": [60]}}, r"run_in = 3 s is not allowed with duration = 2 s; allowed: 0 to duration - 0.2 s"),
    ({"experiment": {"params": "nope.toml"}, "factors": {"speed": [60]}}, r"parameter file .*nope.toml.* does not exist"),
])
def test_bad_campaigns_are_one_line_errors(data, msg):
    with pytest.raises(InputError, match=msg):
        campaign_from_dict(data).runs()


def test_more_than_100000_runs_needs_yes():
    c = qc({"damping": {"min": 500.0, "max": 4000.0, "levels": 400}, "spring_rate": {"min": 1e4, "max": 4e4,
                                                                                     "levels": 300}})
    assert c.planned_runs() == 120_000 > MAX_RUNS
    with pytest.raises(InputError, match=r"120000 runs, more than 100000; pass --yes"):
        c.check_size()
    assert c.check_size(yes=True) == 120_000
