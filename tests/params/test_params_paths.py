"""truckride.params.paths: dotted paths, ``--set`` values, and the split modules' names."""

import dataclasses

import pytest

from truckride.errors import InputError
from truckride.params import load_params, load_quarter_car
from truckride.params.paths import parse_assignment, with_values


def test_parse_assignment_reads_toml_values_and_keeps_other_words_as_strings():
    assert parse_assignment("seat.suspension_k=7500") == ("seat.suspension_k", 7500)
    assert parse_assignment(" frame.EI = 1.5e7 ") == ("frame.EI", 1.5e7)
    assert parse_assignment("axles.rear.driven=true") == ("axles.rear.driven", True)
    assert parse_assignment('driver.model="thesis"') == parse_assignment("driver.model=thesis") == \
        ("driver.model", "thesis")
    assert parse_assignment("a=b=c") == ("a", "b=c")
    for bad in ("seat.suspension_k", "=3", ""):
        with pytest.raises(InputError, match="is not PATH=VALUE"):
            parse_assignment(bad)


def test_with_values_equals_the_dataclass_changed_by_hand():
    r = load_params("realistic")
    p = with_values(r, ["seat.suspension_k=7500", "axles.rear.suspension.damping=31000", "frame.pitch_inertia=5000"])
    axles = (r.axles[0], dataclasses.replace(r.axles[1], suspension=dataclasses.replace(r.axles[1].suspension,
                                                                                         damping=31000.0)))
    want = dataclasses.replace(r, seat=dataclasses.replace(r.seat, suspension_k=7500.0), axles=axles,
                               frame=dataclasses.replace(r.frame, pitch_inertia=5000.0))
    assert p == want and p != r
    assert with_values(r, []) is r
    assert with_values(r, {"axles.0.x": r.axles[0].x + 0.1}).axles[0].x == pytest.approx(r.axles[0].x + 0.1)
    q = load_quarter_car("thesis")
    assert with_values(q, ["damping=2000"]) == dataclasses.replace(q, damping=2000.0)


def test_an_unknown_path_is_refused_with_the_nearest_names():
    with pytest.raises(InputError, match=r"^unknown parameter path 'seat\.suspenion_k' in parameter set "
                       r"'realistic'; nearest: seat\.suspension_k, "):
        with_values(load_params("realistic"), ["seat.suspenion_k=7500"])


@pytest.mark.parametrize("text, pattern", [
    ("seat.suspension_k=abc", r"^--set seat\.suspension_k=abc: seat\.suspension_k must be float, got 'abc' "
                              r"\(parameter set 'realistic'\)$"),
    ("seat.suspension_k=-5", r"^--set seat\.suspension_k=-5: \[seat\] suspension_k must be a finite number > 0"),
    ("axles.front.driven=2", r"axles\[0\]\.driven must be bool, got 2"),
    ("axles.1.x=0.5", r"axles\[1\]\.x = 0\.5 m must be behind axles\[0\]\.x"),
])
def test_a_bad_value_is_refused_in_one_line_as_in_a_toml_file(text, pattern):
    with pytest.raises(InputError, match=pattern) as exc:
        with_values(load_params("realistic"), [text])
    assert "\n" not in str(exc.value)


def test_a_path_given_twice_or_by_two_names_is_refused():
    r = load_params("realistic")
    with pytest.raises(InputError, match="--set seat.mass is given twice"):
        with_values(r, ["seat.mass=20", "seat.mass=21"])
    with pytest.raises(InputError, match="name the same parameter"):
        with_values(r, ["axles.front.x=1.2", "axles.0.x=1.3"])


def test_every_name_of_the_split_modules_is_the_one_of_vehicle_and_of_the_package():
    import truckride.params as P
    import truckride.params.vehicle as V
    from truckride.params import axle, body, cab, driver, frame, quarter_car, seat, suspension, tire

    homes = {"FrameParams": frame, "LumpedMass": body, "BodyParams": body, "SuspensionParams": suspension,
             "TireParams": tire, "AxleParams": axle, "CabParams": cab, "SeatParams": seat, "DriverParams": driver,
             "QuarterCarParams": quarter_car, "BODY_KINDS": body, "CAB_KINDS": cab, "DRIVER_MODELS": driver,
             "DEFAULT_BUMP_CLEARANCE": suspension, "TIRE_RADIUS_RANGE": tire}
    for name, mod in homes.items():
        assert getattr(V, name) is getattr(mod, name), name
        if name in P.__all__:
            assert getattr(P, name) is getattr(mod, name), name
    for name in V.__all__:
        assert hasattr(V, name), name
    assert V.VehicleParams.__module__ == "truckride.params.vehicle" and callable(V.vehicle_warnings)
