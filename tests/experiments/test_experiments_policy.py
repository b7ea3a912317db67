"""A learned policy (truckride learn) as a campaign controller: the row equals `drive --controller policy:FILE`."""

import json

import numpy as np

from truckride.cli import main
from truckride.control.linear_policy import FEATURES, LinearPolicy
from truckride.params import load_params


def _policy(tmp_path):
    p = load_params("realistic")
    rng = np.random.default_rng(3)
    return LinearPolicy(0.3 * rng.standard_normal((len(p.axles), len(FEATURES))),
                        [a.name for a in p.axles]).save(tmp_path / "pol.json")


def test_policy_campaign_row_equals_drive(tmp_path, capsys):
    pol = _policy(tmp_path)
    spec = tmp_path / "c.toml"
    spec.write_text(f'''[experiment]
name = "policy"
params = "realistic"
duration = 1.5
run_in = 0.5
[factors]
road = ["C"]
speed = [60]
seed = [2]
controller = ["policy:{pol}"]
''')
    assert main(["experiment", "run", str(spec), "--out", str(tmp_path / "out"), "--workers", "1", "--quiet"]) == 0
    capsys.readouterr()
    from truckride.experiments import read_table

    row = read_table(tmp_path / "out").to_pylist()[0]
    assert row["status"] == "ok"
    assert main(["drive", "--road", "C", "--speed", "60", "--seed", "2", "--duration", "1.5", "--run-in", "0.5",
                 "--controller", f"policy:{pol}", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert row["seat_z_a_w"] == d["seat"]["z"]["a_w"] and row["seat_a_v"] == d["seat_total_value"]
    assert row["seat_s_ed"] == d["seat_iso2631_5"]["S_ed (MPa)"]  # the ISO 2631-5 dose in the store (issue 12)


def test_bad_policy_controller_is_refused_before_any_run(tmp_path, capsys):
    spec = tmp_path / "c.toml"
    spec.write_text('''[experiment]
name = "policy"
duration = 1.0
[factors]
controller = ["policy:/nonexistent/pol.json"]
''')
    assert main(["experiment", "run", str(spec), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "does not exist" in err[0]
    assert not (tmp_path / "out").exists()
