"""``--set PATH=VALUE`` on the vehicle commands: the same truck as a partial file with ``base =``."""

import dataclasses
import json
from pathlib import Path

import pytest

from truckride.cli import build_parser, main
from truckride.params import load_params

PARTIAL = 'base = "realistic"\n\n[seat]\nsuspension_k = 7500.0\n'
SETS = ["--set", "seat.suspension_k=7500"]
ROUTE = str(Path(__file__).resolve().parents[2] / "examples" / "route_day.toml")


@pytest.fixture
def partial(tmp_path):
    f = tmp_path / "soft_seat.toml"
    f.write_text(PARTIAL)
    return str(f)


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def _untimed(d):
    """The result without wall-clock fields (the only ones two equal runs may differ in)."""
    if isinstance(d, dict):
        return {k: _untimed(v) for k, v in d.items() if "wall" not in k and not k.endswith("_time_s")}
    if isinstance(d, list):
        return [_untimed(v) for v in d]
    return d


def test_a_partial_file_and_set_give_the_same_vehicle(partial):
    from truckride.cli._common import vehicle_params

    args = build_parser().parse_args(["modes", *SETS])
    by_set, by_file = vehicle_params(args), load_params(partial)
    assert by_set == by_file
    assert by_set != load_params("realistic")


def test_modes_of_a_partial_file_and_of_set_are_equal_and_differ_from_the_base(partial, capsys):
    a = _json(capsys, ["modes", "--n", "1", "--params", partial, "--json"])
    b = _json(capsys, ["modes", "--n", "1", *SETS, "--json"])
    c = _json(capsys, ["modes", "--n", "1", "--json"])
    assert a == b
    assert a != c


def test_a_short_mujoco_drive_is_the_same_both_ways(partial, capsys):
    argv = ["drive", "--duration", "0.5", "--json"]
    a = _json(capsys, [*argv, "--params", partial])
    b = _json(capsys, [*argv, *SETS])
    # the report says what was set (the file's changes are in the file), and every number is equal
    assert a.pop("params_set") == {} and b.pop("params_set") == {"seat.suspension_k": 7500}
    assert _untimed(a) == _untimed(b)
    assert a["seat"]  # a real report, not two empty ones


def test_an_unknown_path_exits_2_with_the_nearest_names(capsys):
    assert main(["modes", "--set", "seat.suspenion_k=7500"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("truckride modes: error: unknown parameter path 'seat.suspenion_k'") and \
        "nearest: seat.suspension_k" in err and "Traceback" not in err and err.count("\n") == 1


@pytest.mark.parametrize("value, pattern", [("abc", "seat.suspension_k must be float, got 'abc'"),
                                            ("-1", "suspension_k must be a finite number > 0")])
def test_a_bad_value_exits_2_in_one_line(capsys, value, pattern):
    assert main(["modal-drive", "--set", f"seat.suspension_k={value}"]) == 2
    err = capsys.readouterr().err
    assert pattern in err and err.count("\n") == 1


def test_set_without_a_value_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["modes", "--set", "seat.suspension_k"])
    assert exc.value.code == 2 and "is not PATH=VALUE" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [["drive"], ["modes"], ["modal-drive"], ["sine-study"], ["demo"],
                                  ["learn", "--out", "x"], ["route", "r.toml"], ["seat-test"]])
def test_every_vehicle_command_takes_set(argv):
    args = build_parser().parse_args([*argv, "--set", "a.b=1", "--set", "c=2"])
    assert args.set == [("a.b", 1), ("c", 2)]


def test_route_refuses_an_unknown_path_before_driving(capsys):
    assert main(["route", ROUTE, "--set", "seat.suspenion_k=7500"]) == 2
    assert "nearest: seat.suspension_k" in capsys.readouterr().err


def test_seat_test_set_takes_the_keys_of_a_seat_file(capsys):
    from truckride.cli.seat import seat_with_set
    from truckride.errors import InputError
    from truckride.seat import SEAT_PRESETS

    s = SEAT_PRESETS["truck_air"]
    assert seat_with_set(s, [("spring_rate", 7000)]) == dataclasses.replace(s, spring_rate=7000.0)
    with pytest.raises(InputError, match="unknown parameter path 'spring_rat' in seat 'truck_air'; nearest: "
                       "spring_rate"):
        seat_with_set(s, [("spring_rat", 7000)])
    assert main(["seat-test", "--set", "spring_rate=oops", "--duration", "10", "--no-sweep"]) == 2
    err = capsys.readouterr().err
    assert err == "truckride seat-test: error: --set spring_rate=oops: spring_rate must be float, got 'oops' (seat " \
        "'truck_air')\n"
