"""The built-in vehicles of several units and axles (issue 23 §5): ``rigid-6x4`` (a 26 t 6x4 rigid on a
walking-beam tandem) and ``tractor-semitrailer`` (a 40 t 4x2 tractor with an air-sprung drive axle and a
three-axle air-sprung semitrailer): they load, their statics close and sit inside the EU limits their
files cite, their air springs are charged for their loads; and the refusals of a vehicle's units and
air springs are one line naming the value and the allowed range."""

from __future__ import annotations

import math

import numpy as np
import pytest

from truckride.errors import InputError
from truckride.params import BUILTIN_SETS, load_params
from truckride.params._checks import GRAVITY
from truckride.params.io import to_toml
from truckride.params.statics import sprung_items, static_solution

SETS = ("rigid-6x4", "tractor-semitrailer")
#: [t] 1 tonne-force in N
TONNE = 1000.0 * GRAVITY


def _statics(name):
    p = load_params(name)
    driver = float(p.driver.build().total_mass)
    s = static_solution(p, driver)
    road = s.axle_loads + GRAVITY * np.array([a.unsprung_mass for a in p.axles])  # tire loads on the road [N]
    return p, driver, s, {a.name: float(r) for a, r in zip(p.axles, road, strict=True)}


@pytest.mark.parametrize("name", SETS)
def test_set_loads_by_name_and_round_trips(name, tmp_path):
    p = load_params(name)
    assert p.name == name and name in BUILTIN_SETS
    f = tmp_path / "copy.toml"
    f.write_text(to_toml(p))
    assert load_params(f) == p


@pytest.mark.parametrize("name", SETS)
def test_static_loads_add_up_to_the_weight(name):
    p, driver, s, road = _statics(name)
    weight = GRAVITY * (p.gross_mass + driver)
    assert abs(sum(road.values()) - weight) <= 1e-9 * weight
    assert all(v > 0 for v in road.values())


def test_rigid_6x4_axle_loads_are_inside_the_limits():
    p, driver, s, road = _statics("rigid-6x4")
    assert p.unit_names == ("lead",) and [a.name for a in p.axles] == ["front", "rear1", "rear2"]
    assert (p.gross_mass + driver) / 1000 == pytest.approx(26.0, abs=0.01)  # the 26 t of 96/53/EC (3 axles)
    front, r1, r2 = road["front"] / TONNE, road["rear1"] / TONNE, road["rear2"] / TONNE
    assert 7.1 <= front <= 8.0                      # an 8 t steel front axle, laden
    assert r1 <= 9.5 and r2 <= 9.5 and r1 + r2 <= 19.0  # steel tandem, twin tires: <= 9.5 t an axle, 19 t
    assert r1 == pytest.approx(r2, rel=1e-12)       # a centred walking beam shares equally
    (b,) = p.bogies
    assert b.kind == "walking_beam" and b.axles == ("rear1", "rear2") and 1.3 <= b.spread < 1.8
    assert all(a.driven for a in p.axles[1:]) and not p.axles[0].driven
    # the stated values (file header): front 7.19 t, 9.40 t a driven axle
    assert (round(front, 2), round(r1, 2)) == (7.19, 9.40)


def test_tractor_semitrailer_axle_loads_and_dimensions_are_inside_the_limits():
    p, driver, s, road = _statics("tractor-semitrailer")
    assert p.unit_names == ("lead", "semitrailer")
    assert [a.unit for a in p.axles] == ["lead", "lead", "semitrailer", "semitrailer", "semitrailer"]
    gross = (p.gross_mass + driver) / 1000
    assert gross == pytest.approx(40.0, abs=0.01)   # 5-axle articulated vehicle
    t = {k: v / TONNE for k, v in road.items()}
    assert 6.5 <= t["front"] <= 7.5
    assert t["drive"] <= 11.5 and t["drive"] >= 0.25 * gross  # driving axle limit; >= 25 % on the drive
    tridem = t["trailer1"] + t["trailer2"] + t["trailer3"]
    assert tridem <= 24.0
    xs = [a.x for a in p.unit_axles("semitrailer")]
    assert all(1.3 < b - a <= 1.4 for a, b in zip(xs, xs[1:], strict=False))  # the 24 t spacing band
    trailer = p.trailer("semitrailer")
    assert trailer.frame.length == 13.6
    assert trailer.frame_end - trailer.coupling.x == pytest.approx(12.0)  # kingpin to rear <= 12.00 m
    assert p.length <= 16.5 + 1e-12
    kingpin = s.coupling_loads[0] / TONNE
    assert 9.0 < kingpin < 12.0
    # the tractor's axles carry the tractor and the kingpin load
    tractor = (sum(m for m, _ in sprung_items(p, driver)) + sum(a.unsprung_mass for a in p.lead_axles)) / 1000
    assert t["front"] + t["drive"] == pytest.approx(tractor + kingpin, rel=1e-9)
    # the stated values (file comments)
    assert (round(t["front"], 2), round(t["drive"], 2), round(tridem, 2)) == (7.09, 10.93, 21.98)


def test_air_axles_are_charged_for_their_loads():
    p, driver, s, road = _statics("tractor-semitrailer")
    air = [(a, F) for a, F in zip(p.axles, s.axle_loads, strict=True) if a.is_air]
    assert [a.name for a, _ in air] == ["drive", "trailer1", "trailer2", "trailer3"]
    assert p.axles[1].bags_per_side == 2
    for a, F in air:
        assert abs(a.air_design_load / F - 1.0) < 0.10, a.name      # within 10 % of the static spring load
        assert a.levelling_valve is not None and a.levelling_valve.supply_pressure > a.air_spring.design_pressure
        assert a.air_spring.design_pressure <= 100 * 6894.757      # the bag's 100 psig maximum
        m = F / GRAVITY
        f = math.sqrt(a.air_rate / m) / (2 * math.pi)
        f_fast = math.sqrt(2 * a.bags_per_side * a.air_spring.static_rate(with_reservoir=False) / m) / (2 * math.pi)
        assert 0.5 < f < f_fast <= 2.0                              # 96/53/EC Annex II: <= 2.0 Hz
        assert a.suspension.damping / (2 * math.sqrt(a.air_rate * m)) > 0.20  # and D > 20 % of critical
        assert a.suspension.spring_rate == pytest.approx(a.air_rate, rel=1e-12)


@pytest.mark.parametrize("name", SETS)
def test_frame_rigidity_follows_the_rail_sections(name):
    p = load_params(name)
    frames = [p.frame] + [t.frame for t in p.trailers]
    for fr in frames:
        assert fr.EI == pytest.approx(2 * fr.youngs_modulus * fr.rail_second_moment, rel=2e-3)


# ------------------------------------------------------------------------------------------ refusals
def _tractor_text():
    return BUILTIN_SETS["tractor-semitrailer"].read_text(encoding="utf-8")


#: (id, file text, fragments of the one-line message: the value and the allowed range)
BAD = [
    ("trailer-without-axles",
     lambda: _tractor_text().split("# the semitrailer's tridem")[0],
     ["unit 'semitrailer' has 0 axles", "allowed: 1 to 4"]),
    ("axle-off-its-frame",
     lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "trailer3"\nx = 17.0\n',
     ["axles[4].x (trailer3) = 17 m is off the frame of unit 'semitrailer'", "allowed: [2.75, 16.35] m"]),
    ("axle-of-no-unit",
     lambda: 'base = "realistic"\n[[axles]]\nname = "rear"\nunit = "semitrailer"\n',
     ["unit = 'semitrailer' names no unit", "allowed: lead", "[[trailers]]"]),
    ("negative-bag-volume",
     lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "trailer1"\n[axles.air_spring]\nvolume = -0.01\n',
     ["axles[2].air_spring", "volume must be in (0, 1) m³, got -0.01"]),
    ("area-slope-negative-rate",
     lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "drive"\n[axles.air_spring]\narea_slope = -5.0\n',
     ["axles[1].air_spring", "area_slope = -5 m²/m", "makes the rate negative", "allowed: area_slope > -0.09848 m²/m"]),
    ("negative-dead-band",
     lambda: 'base = "tractor-semitrailer"\n[[axles]]\nname = "trailer2"\n[axles.levelling_valve]\n'
             'dead_band = -0.001\n',
     ["axles[3].levelling_valve", "dead_band must be in [0, 0.1] m, got -0.001"]),
]


@pytest.mark.parametrize("make, fragments", [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_configuration_is_one_line_with_value_and_range(tmp_path, make, fragments):
    f = tmp_path / "bad.toml"
    f.write_text(make(), encoding="utf-8")
    with pytest.raises(InputError) as exc:
        load_params(f)
    msg = str(exc.value)
    assert "\n" not in msg and str(f) in msg
    for frag in fragments:
        assert frag in msg, msg
