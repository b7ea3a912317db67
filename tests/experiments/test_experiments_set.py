"""Campaigns: ``[set]`` fixes parameters for every run; ``params`` may name a file with ``base =``."""

import hashlib

import pytest

from truckride.errors import InputError
from truckride.experiments import campaign_from_dict, load_campaign
from truckride.experiments.models import load_base_params, param_space, resolve_params
from truckride.params import BUILTIN_QUARTER_CAR_SETS, load_quarter_car


def qc(factors, sets=None, **exp):
    d = {"experiment": {"model": "quarter_car", **exp}, "factors": factors}
    if sets is not None:
        d["set"] = sets
    return campaign_from_dict(d)


def test_set_goes_into_every_run_before_the_factors_and_into_the_run_id():
    plain = qc({"speed": [40, 60]}).runs()
    fixed = qc({"speed": [40, 60]}, {"tire_stiffness": 200000}).runs()
    assert [r.spec["overrides"] for r in fixed] == [{"tire_stiffness": 200000.0}] * 2
    assert [r.spec["overrides"] for r in plain] == [{}, {}]
    assert {r.run_id for r in plain}.isdisjoint(r.run_id for r in fixed)
    s = fixed[0].spec
    built = param_space(s["model"], s["params"], s["params_sha256"]).apply(s["overrides"])
    assert built.tire_stiffness == 200000.0 != load_quarter_car("thesis").tire_stiffness


def test_set_is_written_to_the_resolved_campaign_and_reloads(tmp_path):
    c = qc({"speed": [40]}, {"damping": 1500})
    f = tmp_path / "resolved.toml"
    f.write_text(c.to_toml())
    again = load_campaign(f)
    assert again.sets == {"damping": 1500.0} and again.runs()[0].run_id == c.runs()[0].run_id


@pytest.mark.parametrize("sets, factors, pattern", [
    ({"dampng": 1.0}, {"speed": [40]}, r"\[set\] unknown parameter path 'dampng' .*nearest: damping"),
    ({"damping": "soft"}, {"speed": [40]}, r"\[set\] 'damping' must be a number, got 'soft'"),
    ({"damping": -1.0}, {"speed": [40]}, r"\[set\] .*damping must be a finite number >= 0"),
    ({"damping": 1500.0}, {"damping": [1000.0, 2000.0]}, r"factor 'damping' names the parameter \[set\] fixes"),
])
def test_a_bad_set_is_refused_in_one_line(sets, factors, pattern):
    with pytest.raises(InputError, match=pattern) as exc:
        qc(factors, sets)
    assert "\n" not in str(exc.value)


def test_a_campaign_on_a_partial_file_whose_hash_covers_its_base(tmp_path):
    base = tmp_path / "qc_full.toml"
    base.write_text(BUILTIN_QUARTER_CAR_SETS["thesis"].read_text())
    part = tmp_path / "qc_soft.toml"
    part.write_text('base = "qc_full.toml"\ndamping = 2000.0\n')
    c = campaign_from_dict({"experiment": {"model": "quarter_car", "params": "qc_soft.toml"},
                            "factors": {"speed": [40]}}, base_dir=tmp_path)
    name, sha = resolve_params("quarter_car", "qc_soft.toml", tmp_path)
    assert sha != hashlib.sha256(part.read_bytes()).hexdigest()  # the base's bytes count too
    s = c.runs()[0].spec
    assert load_base_params("quarter_car", s["params"], s["params_sha256"]).damping == 2000.0
    base.write_text(base.read_text() + "\n# edited\n")
    load_base_params.cache_clear()
    with pytest.raises(InputError, match="changed since the campaign was resolved"):
        load_base_params("quarter_car", s["params"], s["params_sha256"])
