"""Group ``configurations`` (truckride.validate.checks_configurations): registered, its quick statics
check runs on the shipped layouts and passes (the references are closed forms: the weight, the lever
rule, the semitrailer's own equilibrium), and every layout joins the stationarity group."""

from truckride.validate.core import GROUPS, Context, registered
from truckride.validate.runner import load_checks


def _checks():
    load_checks()
    return {c.name: c for c in registered() if c.group == "configurations"}


def test_group_registered_with_quick_checks():
    assert GROUPS[-1] == "configurations"
    checks = _checks()
    quick = sorted(n for n, c in checks.items() if c.quick)
    assert quick == ["configurations: bogie load sharing and axle DLC on a class C road at 80 km/h",
                     "configurations: static tire loads add up to the weight; bogie shares; kingpin"]
    assert {"configurations: modes of the MuJoCo layouts vs the modal twin (like physics)",
            "configurations: a_w of the MuJoCo layouts vs the modal twin, single-track class C road",
            "configurations: walking-beam pitch frequency vs its closed form"} <= set(checks)


def test_statics_rows_pass_on_the_shipped_layouts():
    rows = _checks()["configurations: static tire loads add up to the weight; bogie shares; kingpin"].fn(
        Context(quick=True, group="configurations"))
    names = [r.name for r in rows]
    # one weight row per layout, the 6x4's walking beam, the semitrailer's kingpin
    assert sum("Σ static tire loads" in n for n in names) == 2
    assert any("walking beam bogie rear1+rear2" in n for n in names)
    assert any("semitrailer weight" in n for n in names)
    for r in rows:
        assert r.passed, (r.name, r.measured)
        assert r.notes and r.reference
    weight = [r for r in rows if "Σ static tire loads" in r.name]
    assert all(abs(r.measured) < 1e-6 for r in weight)  # [%]: the equilibrium's residual, not the 0.5 % bound


def test_every_layout_joins_the_stationarity_group():
    load_checks()
    names = " ".join(c.name for c in registered() if c.group == "stationarity")
    for p in ("rigid-6x4", "tractor-semitrailer"):
        assert f"stationarity: {p} truck, 300 s drives" in names and f"stationarity: {p} truck, a_w of 20 s vs 300 s" in names
