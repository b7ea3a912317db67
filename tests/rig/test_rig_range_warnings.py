"""Range warnings of the thesis ch. 5 rig: tire off the cam (unilateral tire), the bilateral linear
tire's negative force, the damper stroke only where one is given (the rig's parameters hold none)."""

import dataclasses
import json

import numpy as np
import pytest

from truckride.cli import main
from truckride.damper import BoucWenParams
from truckride.errors import InputError
from truckride.range_checks import rig_range_warnings, rig_warnings_from_stats
from truckride.rig import RigParams, simulate_rig


def test_warnings_from_stats():
    assert rig_warnings_from_stats(0.0, 0.01) == []
    assert rig_warnings_from_stats(0.25, 0.01) == [
        "tire off the cam 25 % of the time (tire force <= 0 N): the wheel bounces off the cam there, the cam lift "
        "no longer drives it"]
    assert rig_warnings_from_stats(0.25, 0.01, unilateral=False)[0].startswith(
        "linear model: rig tire force negative 25 % of the time")
    # no stroke given: travel is not checked, however large
    assert rig_warnings_from_stats(0.0, 1.0) == []
    assert rig_warnings_from_stats(0.0, 0.03, stroke=0.0275) == [
        "damper travel 0.03 m from mid-stroke beyond its stroke +/-0.0275 m: the model has no end-stop"]
    assert rig_warnings_from_stats(0.0, 0.02, stroke=0.0275) == []
    with pytest.raises(InputError, match=r"stroke must be > 0 m, got 0"):
        rig_warnings_from_stats(0.0, 0.02, stroke=0.0)


def test_the_rig_parameters_hold_no_stroke():
    """What the stroke check would need: neither the rig nor its Bouc-Wen damper has a stroke
    field (if one is added, wire it into the rig command's warnings)."""
    names = {f.name for f in dataclasses.fields(RigParams)} | {f.name for f in dataclasses.fields(BoucWenParams)}
    assert not any("stroke" in n or "clearance" in n for n in names), names


def test_signals_of_both_tires():
    uni = simulate_rig("thesis", 6.68, 0.15, duration=1.5, fs=4000.0).after(0.5)
    loss = float(np.mean(uni["contact"] < 0.5))
    assert loss > 0.1  # the 8 mm cam at 6.68 Hz throws the 50 kg wheel off
    assert rig_range_warnings(uni) == rig_warnings_from_stats(loss, float(np.abs(uni["susp_ext"]).max()))
    bil = simulate_rig("thesis", 6.68, 0.15, duration=1.5, fs=4000.0, unilateral_tire=False).after(0.5)
    w = rig_range_warnings(bil)
    assert len(w) == 1 and w[0].startswith("linear model: rig tire force negative")
    # a gentle cam keeps the wheel on it: nothing to say
    assert rig_range_warnings(simulate_rig("thesis", 1.0, 0.15, duration=3.0, fs=4000.0).after(1.0)) == []


def test_cli_json_and_text(capsys):
    base = ["rig", "--freq", "5", "--current", "0.025", "0.38", "--duration", "3", "--fs", "4000"]
    assert main([*base, "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    runs = {(r["frequency_hz"], r["current_a"]): r for r in res["runs"]}
    expect = [f"{f:g} Hz, {i:g} A: {w}" for (f, i), r in runs.items()
              for w in rig_warnings_from_stats(r["contact_loss"], r["damper_travel"])]
    assert res["warnings"] == expect and len(expect) == 2  # both runs leave the cam (measured 29 %, 52 %)
    assert main(base) == 0
    assert capsys.readouterr().out.count("\nwarning: 5 Hz, ") == 2
