"""Group ``stationarity`` (truckride.validate.checks_stationarity): registered, its quick subset runs
(the realistic truck, 100 s of class C, with and without the longitudinal tire forces)."""


from truckride.validate.core import GROUPS, Context, registered
from truckride.validate.runner import load_checks


def _checks():
    load_checks()
    return [c for c in registered() if c.group == "stationarity"]


def test_group_registered_with_a_quick_subset():
    assert "stationarity" in GROUPS
    checks = _checks()
    assert [c.name for c in checks if c.quick] == ["stationarity: realistic truck, class C, 100 s, with and without F_x"]
    names = " ".join(c.name for c in checks)
    for p in ("realistic", "thesis"):
        assert f"stationarity: {p} truck, 300 s drives" in names and f"stationarity: {p} truck, a_w of 20 s vs 300 s" in names


def test_quick_subset_runs_and_reports():
    (quick,) = [c for c in _checks() if c.quick]
    rows = quick.fn(Context(quick=True, group="stationarity"))
    assert len(rows) == 2
    for r in rows:
        assert r.unit == "channels" and r.reference and r.notes
        per = {k: v for k, v in r.details.items() if k.endswith(("_x", "_y", "_z"))}
        assert len(per) == 30  # every acceleration channel judged
        assert r.passed == (r.measured == 0.0)
        assert len(r.details["frame_mid_acc_z_window_rms"]) == 9  # (100 - 2) s in 10 s windows
    # without the longitudinal forces the truck had no undamped mode even before issue 20's fix
    assert "F_x off" in rows[1].name and rows[1].passed, rows[1].notes


# the full group runs (and must pass) in the full validation: tests/validate/test_validate_quick.py
# test_validate_full_runs_without_crashing (one full run in the slow tier, not two)
