"""Range warnings of the quarter-car study (analytic and MuJoCo runs) and of ``truckride quarter-car``:
the thesis half-sine bump (0.1 m x 0.3 m at 60 km/h) lifts the linear tire off, a class A road does not."""

import json

import numpy as np
import pytest

from truckride.cli import main
from truckride.modal.quarter_car import quarter_car_range_warnings
from truckride.params import load_quarter_car
from truckride.signals import Signals
from truckride.studies.quarter_car import bump_input, simulate, study

QP = load_quarter_car("thesis")
W0 = (QP.sprung_mass + QP.unsprung_mass) * 9.81  # static tire load [N]


def _fraction(line: str) -> float:
    return float(line.split("negative ")[1].split(" %")[0]) / 100


def test_bump_lifts_the_linear_tire_a_class_a_road_does_not():
    r = study(["passive", "skyhook"], input="bump", sweep=False)
    for n in ("passive", "skyhook"):
        w = r["warnings"][n]
        assert len(w) == 1 and w[0].startswith("linear model: quarter car tire force negative"), w
        # the fraction is that of the run's own dynamic tire force below -(m_s + m_u) g
        f = r["runs"][n].channels["tire_force"][:, 0]
        assert _fraction(w[0]) == pytest.approx(np.mean(f < -W0), rel=5e-3)
    assert study(["passive"], input="random", road_class="A", sweep=False)["warnings"] == {"passive": []}


def test_travel_sign_of_study_runs():
    """The study records ``travel`` as extension (positive apart): extension beyond the rebound
    clearance is a rebound line, compression a bump line."""
    t = np.arange(0.0, 1.0, 0.01)
    ext = np.where(t < 0.2, 0.08, 0.0)  # 20 % extended 80 mm
    w = quarter_car_range_warnings(Signals(t, {"tire_force": np.zeros(t.size), "travel": ext}))
    assert w == ["linear model: quarter car suspension extended beyond its rebound clearance 0.075 m 20 % of the "
                 "time (max 0.08 m): beyond the linear range of the model"]
    w = quarter_car_range_warnings(Signals(t, {"travel": -ext}))
    assert len(w) == 1 and "compressed beyond its bump clearance 0.075 m 20 %" in w[0]


def test_mujoco_quarter_car_run_carries_the_same_warnings():
    from truckride.studies.mujoco_quarter_car import MujocoQuarterCar

    t, z, zd = bump_input(60 / 3.6, duration=1.0, plant_dt=1e-4)
    mj = MujocoQuarterCar().run("passive", z)
    ana = simulate("passive", z, zd, plant_dt=1e-4)
    w_ana = quarter_car_range_warnings(ana.signals(0), QP)
    w_mj = mj.meta["warnings"]
    assert len(w_mj) == len(w_ana) == 1 and w_mj[0].startswith("linear model: quarter car tire force negative")
    assert _fraction(w_mj[0]) == pytest.approx(_fraction(w_ana[0]), abs=0.002)


@pytest.mark.parametrize("argv, lifts", [(["--input", "bump"], True), (["--input", "random", "--road", "A"], False)])
def test_cli_json_and_text_carry_the_warnings(argv, lifts, capsys):
    base = ["quarter-car", *argv, "--controller", "skyhook", "--no-sweep"]
    assert main([*base, "--json"]) == 0
    w = json.loads(capsys.readouterr().out)["warnings"]
    if lifts:
        assert [x.split(": ")[0] for x in w] == ["passive", "skyhook"]
        assert all("quarter car tire force negative" in x for x in w)
    else:
        assert w == []
    assert main(base) == 0
    text = capsys.readouterr().out
    assert text.count("\nwarning: ") == len(w)
