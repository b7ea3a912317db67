"""Issue 24, the CLI items: obstacles out of reach (5), CLI consistency (8), huge level crossings (19),
magnitudes before MuJoCo and no MUJOCO_LOG.TXT (20), impossible vehicles (22), thesis + cam (23),
the ISO 2631-5 text (4).

Each refusal: exit 2, one line naming the value and what is allowed, no traceback, nothing left behind.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

import truckride
from truckride.cli import main

REAL = (Path(truckride.__file__).parent / "params" / "realistic.toml").read_text(encoding="utf-8")


def _refused(argv, capsys, fragment, folder):
    before = {str(p) for p in folder.rglob("*")}
    try:
        rc = main(argv)
    except SystemExit as exc:
        rc = exc.code
    cap = capsys.readouterr()
    lines = [ln for ln in cap.err.strip().splitlines() if not ln.startswith("usage:")]
    assert rc == 2, cap.err
    assert "Traceback" not in cap.err and "Warning" not in cap.err, cap.err
    assert len(lines) == 1, cap.err
    assert fragment in cap.err, cap.err
    assert {str(p) for p in folder.rglob("*")} == before, "a refused run left files behind"


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "heavy.toml").write_text(REAL.replace("mass = 12050.0", "mass = 1e12", 1))
    (tmp_path / "tiny_tire.toml").write_text(REAL.replace("radius = 0.50 ", "radius = 0.01 ", 1))
    (tmp_path / "low_mass.toml").write_text(REAL.replace("z = -0.2", "z = -10.0", 1))
    return tmp_path


@pytest.mark.parametrize("argv, fragment", [
    # item 5: behind the start (the front axle starts at 6.0 m on the realistic truck), past the end
    (["drive", "--duration", "3", "--event", "hump:height=0.1,at=5"], "first reachable station is 6.00 m"),
    (["drive", "--duration", "3", "--event", "cleat:at=57"], "beyond the end of the run"),
    # item 19: a million-track crossing is refused at once (the extent), not looped over
    (["drive", "--duration", "3", "--event", "crossing:at=10,tracks=1e9"], "outside the road"),
    (["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--event",
      "crossing:at=10,tracks=1e9"], "outside the road"),
    # item 20: magnitudes checked before MuJoCo sees them
    (["drive", "--duration", "3", "--event", "joint:at=20,step=1e6"], "|step| <= 0.5 m"),
    (["drive", "--duration", "3", "--event", "ramp:at=20,height=9"], "at most 30 %"),
    (["drive", "--duration", "3", "--params", "heavy.toml"], "allowed: up to 200000 kg"),
    # item 22: what cannot be built
    (["drive", "--duration", "3", "--params", "tiny_tire.toml"], "radius = 0.01 m is not a tire that can be built"),
    (["drive", "--duration", "3", "--params", "low_mass.toml"], "below the road"),
    # item 4: the daily-dose options
    (["drive", "--duration", "3", "--events-per-day", "10"], "--events-per-day 10 needs --event"),
    (["drive", "--duration", "3", "--event", "hump:at=20", "--events-per-day", "10", "--exposure-hours", "2"],
     "not both"),
    (["drive", "--events-per-day", "0"], "events per day must be > 0"),
], ids=["behind-start", "past-end", "crossing-drive", "crossing-road", "joint-step", "ramp-steep", "mass-1e12",
        "tire-radius", "lumped-below-road", "events-per-day-alone", "events-and-hours", "events-per-day-zero"])
def test_refused_in_one_line(workdir, capsys, argv, fragment):
    t0 = time.perf_counter()
    _refused(argv, capsys, fragment, workdir)
    assert time.perf_counter() - t0 < 30  # refused before any simulation (tracks=1e9 used to hang)
    assert not (workdir / "MUJOCO_LOG.TXT").exists()


def test_segments_1_and_policy_help(capsys):
    """Item 8: the rigid frame (1 segment) is accepted as the Python API accepts it; --help names policy:FILE."""
    from truckride.cli import build_parser

    args = build_parser().parse_args(["drive", "--segments", "1"])
    assert args.segments == 1
    with pytest.raises(SystemExit):
        main(["drive", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "policy:FILE" in out and "1: a rigid frame" in out


def test_comfort_overflow_is_one_line(workdir, capsys):
    """Item 8: values near 1e298 are refused before any metric squares them (no numpy warnings)."""
    import numpy as np

    t = np.arange(0, 3, 0.001)
    rows = "".join(f"{a:.3f},{float(1e298 * np.sin(7 * a))!r}\n" for a in t)
    (workdir / "big.csv").write_text("t,acc\n" + rows)
    _refused(["comfort", "big.csv"], capsys, "allowed: at most 1e+06 m/s^2", workdir)


def test_validate_lines_read_cleanly():
    """Item 8: the printed skip and not-counted rows (the checks' rows unchanged)."""
    from truckride.cli.validate import clean_line

    raw = ("[SKIP] road_events: cushion (75 mm): sampled peak — not available yet: NOT COUNTED (dimensions "
           "UNVERIFIED): measured 6.25 % of tol. is within the tolerance <= 100 % of tol. (closed form)")
    assert clean_line(raw) == ("[NOT COUNTED] road_events: cushion (75 mm): sampled peak (dimensions UNVERIFIED) — "
                               "measured 6.25 % of tol. is within the tolerance <= 100 % of tol. (closed form)")
    assert clean_line("[SKIP] thesis: x — not available yet: needs ray") == "[SKIP] thesis: x — not run: needs ray"
    assert clean_line("[PASS] a: b: measured 1") == "[PASS] a: b: measured 1"


def test_validate_prints_no_check_lines_on_stderr(capsys, tmp_path):
    from truckride.cli import main as cli_main

    rc = cli_main(["validate", "--quick", "--group", "standards", "--no-report"])
    cap = capsys.readouterr()
    assert rc in (0, 1)
    assert "[PASS]" not in cap.err and "[FAIL]" not in cap.err and "[SKIP]" not in cap.err, cap.err
    assert "[PASS]" in cap.out
    assert "not available yet: NOT COUNTED" not in cap.out


def test_mujoco_warnings_leave_no_log(tmp_path, monkeypatch):
    """Item 20: with the CLI's handler MuJoCo's warnings are kept in memory, never in MUJOCO_LOG.TXT."""
    import mujoco
    import numpy as np

    from truckride.cli._common import MUJOCO_MESSAGES, quiet_mujoco_log

    monkeypatch.chdir(tmp_path)
    quiet_mujoco_log()
    m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><body><joint name="j" type="slide"/><geom size="1"/>'
                                       '</body></worldbody><actuator><motor joint="j"/></actuator></mujoco>')
    d = mujoco.MjData(m)
    d.ctrl[0] = np.nan
    mujoco.mj_step(m, d)
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert any("CTRL" in s for s in MUJOCO_MESSAGES)


def test_thesis_with_cam_tire_runs_and_reports_shock_risk(workdir, capsys):
    """Item 23: the documented combination runs (its ±1 m tracks lie on heightfield rows); item 4: the
    text report prints the ISO 2631-5 risk categories and what the daily dose assumes."""
    assert main(["drive", "--params", "thesis", "--tire", "cam", "--duration", "1.5", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["tire_model"] == "cam"
    assert "8 h of this ride" in out["seat_iso2631_5"]["daily assumption"]
    assert main(["drive", "--duration", "4", "--speed", "30", "--event", "bump:at=12,height=0.05",
                 "--events-per-day", "40"]) == 0
    text = capsys.readouterr().out
    assert " risk (< 0.5 low, > 0.8 MPa high)" in text
    assert "met 40 times a day (--events-per-day;" in text
    assert not (workdir / "MUJOCO_LOG.TXT").exists()


def test_vehicle_warnings_for_legal_but_unreal_values():
    """Item 22: a value that can be built but lies outside any road truck warns (the drive lists it)."""
    from truckride.params import load_params
    from truckride.params.vehicle import vehicle_warnings

    p = load_params("realistic")
    assert vehicle_warnings(p) == []
    a0 = p.axles[0]
    small = p.replace(axles=(a0.__class__(**{**a0.__dict__, "tire": a0.tire.__class__(
        **{**a0.tire.__dict__, "radius": 0.2})}), *p.axles[1:]))
    w = vehicle_warnings(small)
    assert len(w) == 1 and "tire radius 0.2 m is outside road-truck tires (0.35 to 0.65 m)" in w[0]
