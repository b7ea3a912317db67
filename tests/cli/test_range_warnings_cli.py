"""Every command that runs a model puts a ``warnings`` list in its JSON (empty when nothing applies)."""

import json

import pytest

from truckride.cli import main

COMMANDS = {
    "modal-drive": ["modal-drive", "--road", "B", "--speed", "60", "--length", "700", "--n", "1"],
    "sine-study": ["sine-study", "--duration", "6"],
    "quarter-car": ["quarter-car", "--controller", "passive", "--no-sweep", "--input", "random"],
    "rig": ["rig", "--freq", "5", "--current", "0.15", "--duration", "1.5", "--fs", "4000"],
}


@pytest.mark.parametrize("name", list(COMMANDS))
def test_json_has_a_warnings_list(name, capsys):
    assert main([*COMMANDS[name], "--json"]) == 0
    w = json.loads(capsys.readouterr().out)["warnings"]
    assert isinstance(w, list) and all(isinstance(x, str) and "\n" not in x for x in w)
    if name != "rig":  # class A/B roads and the realistic truck's sine stay in range; the rig's wheel leaves the cam
        assert w == []


def test_demo_json_has_a_warnings_list(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "--out", str(out), "--length", "800", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["warnings"] == []  # class C at 60 km/h
    assert json.loads((out / "results.json").read_text())["warnings"] == []
