"""The validate framework: results, statuses, the exit rule, the report files, the CLI's errors.

The checks here are tiny functions built in the test (no physics): what is tested is that a pass,
a failure, a skip and a crash are each reported as what they are, and that the full run does not
pass with a skip while --quick does.
"""

import json

import numpy as np
import pytest

from truckride.cli import main
from truckride.errors import InputError
from truckride.validate import Check, CheckResult, Context, NotAvailable, run_checks, write_report
from truckride.validate.report import jsonable


def _ok(ctx):
    return ctx.result("one equals one", 1.0, "== 1", "arithmetic", True, unit="-")


def _bad(ctx):
    return [ctx.result("two is not three", 2.0, "== 3", "arithmetic", False),
            ctx.result("nan never passes", float("nan"), "finite", "IEEE 754", True)]


def _skip(ctx):
    raise NotAvailable("the widget module is not in the code base yet")


def _crash(ctx):
    raise ZeroDivisionError("division by zero")


def _checks(*fns, quick=True):
    return [Check(fn.__name__, "standards", fn, quick, "") for fn in fns]


def test_result_status_and_nan():
    r = CheckResult("x", "driver", float("nan"), "t", "r", True)
    assert r.status == "failed"  # a NaN never passes
    assert CheckResult("x", "driver", None, "", "", None, skip_reason="why").status == "skipped"
    assert "not available yet: why" in CheckResult("x", "driver", None, "", "", None, skip_reason="why").line()


def test_unknown_group_is_one_line_input_error():
    with pytest.raises(InputError, match="check group 'wheels' is unknown; allowed: frame_modes"):
        CheckResult("x", "wheels", 1.0, "", "", True)
    with pytest.raises(InputError, match="check group 'wheels' is unknown"):
        run_checks(groups=["wheels"], checks=[])


def test_pass_fail_skip_crash_are_reported_as_such():
    run = run_checks(checks=_checks(_ok, _bad, _skip, _crash))
    st = [r.status for r in run.results]
    assert st == ["passed", "failed", "failed", "skipped", "failed"]
    crash = run.results[-1]
    assert "ZeroDivisionError" in crash.measured and "traceback" in crash.details
    assert run.results[3].skip_reason == "the widget module is not in the code base yet"
    assert not run.ok


def test_exit_rule_full_fails_on_skips_quick_does_not():
    full = run_checks(checks=_checks(_ok, _skip))
    quick = run_checks(quick=True, checks=_checks(_ok, _skip))
    assert not full.ok and "skipped checks count as not passed" in full.summary()
    assert quick.ok
    assert run_checks(checks=_checks(_ok)).ok


def test_quick_leaves_out_full_only_checks():
    run = run_checks(quick=True, checks=_checks(_ok) + _checks(_bad, quick=False))
    assert [r.name for r in run.results] == ["one equals one"]
    assert run.not_run == [("standards", "_bad")]
    assert run.ok


def test_report_files(tmp_path):
    run = run_checks(out_dir=tmp_path, checks=_checks(_ok, _bad, _skip))
    data = write_report(run, tmp_path)
    md = (tmp_path / "index.md").read_text(encoding="utf-8")
    assert "| one equals one | validation | 1 - | == 1 | arithmetic | ✅ pass |" in md
    assert "not available yet: the widget module is not in the code base yet" in md
    on_disk = json.loads((tmp_path / "results.json").read_text())
    assert on_disk == data and on_disk["ok"] is False
    assert on_disk["counts"] == {"passed": 1, "failed": 2, "skipped": 1, "not_run": 0}
    nan_row = next(r for r in on_disk["results"] if r["name"] == "nan never passes")
    assert nan_row["measured"] is None and nan_row["status"] == "failed"
    assert not list(tmp_path.glob(".*.tmp"))  # atomic writes leave no temporaries
    with pytest.raises(InputError, match="report folder .* does not exist"):
        write_report(run, tmp_path / "missing")


def test_jsonable_numbers():
    import numpy as np

    assert jsonable({"a": np.float64(1.5), "b": np.array([1, 2]), "c": float("inf"), "d": np.bool_(True)}) == {
        "a": 1.5, "b": [1, 2], "c": "inf", "d": True}


def test_context_figure_without_report_only_closes(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure()
    assert Context(out_dir=None).figure(fig, "x") == []
    fig = plt.figure()
    assert Context(out_dir=tmp_path).figure(fig, "y") == ["figures/y.png"]
    assert (tmp_path / "figures" / "y.png").stat().st_size > 0


def test_cli_bad_output_folder_is_exit_2(tmp_path, capsys):
    f = tmp_path / "a_file"
    f.write_text("x")
    assert main(["validate", "--quick", "--group", "standards", "--out", str(f)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"truckride validate: error: --out {str(f)!r} is a file; a folder is expected (it is created if missing)"]


def test_cli_unknown_group_is_usage_error(capsys):
    with pytest.raises(SystemExit) as e:
        main(["validate", "--group", "wheels"])
    assert e.value.code == 2


def test_sine_amplitude_recovers_a_known_sine_past_a_transient():
    # y = 0.3 sin(2π 2t + 0.7) plus a decaying transient 5 e^{-3t} and a 7 Hz component: after
    # t0 = 6 s the transient is 5e-8 and the 7 Hz term is orthogonal to the 2 Hz basis over whole
    # periods (6..10 s = 8 periods of 2 Hz, 28 of 7 Hz), so the fit is exact to ~1e-8 relative.
    from truckride.validate._util import sine_amplitude

    t = np.arange(10001) * 1e-3
    y = 0.3 * np.sin(2 * np.pi * 2.0 * t + 0.7) + 5.0 * np.exp(-3.0 * t) + 0.1 * np.sin(2 * np.pi * 7.0 * t)
    assert sine_amplitude(y, t, 2.0, 6.0) == pytest.approx(0.3, rel=1e-6)
    assert sine_amplitude(y, t, 7.0, 6.0) == pytest.approx(0.1, rel=1e-5)
