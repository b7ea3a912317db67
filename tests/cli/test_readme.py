"""Walk the README: every ``truckride`` command and the Python example in it runs (issue 14).

The fast walk runs the cheap commands as written and the expensive ones shortened (a drive of
1 s, ``--help`` for campaigns, routes and the validation); the ``slow`` walk runs every command
exactly as written. The Python example must give the numbers of ``truckride drive``.
"""

from __future__ import annotations

import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text(encoding="utf-8")
# commands only the full walk runs as written; the fast walk asks for their --help
EXPENSIVE = {"experiment", "route", "validate", "learn"}


def _commands() -> list[list[str]]:
    found = []
    for block in re.findall(r"```sh\n(.*?)```", README, re.S):
        for line in block.splitlines():
            line = line.split("#", 1)[0].strip()
            if re.match(r"(\.venv/bin/)?truckride ", line):
                found.append(line)
    for span in re.findall(r"`((?:\.venv/bin/)?truckride [^`]+)`", README):
        found.append(" ".join(span.split()))
    out = []
    for c in found:
        argv = shlex.split(c)[1:]
        if argv and argv not in out:
            out.append(argv)
    return out


COMMANDS = _commands()


def _shorten(argv: list[str]) -> list[str]:
    if argv[0] in EXPENSIVE:
        sub = argv[1:2] if argv[0] in ("experiment", "learn") and len(argv) > 1 and not argv[1].startswith("-") else []
        return [argv[0], *sub, "--help"]
    a = list(argv)
    if a[0] == "drive":
        if "--video" in a:  # rendering is the drive-with-video test's job
            i = a.index("--video")
            del a[i:i + 2]
        if "--duration" in a:
            i = a.index("--duration") + 1
            if float(a[i]) > 600:  # a long drive streams: keep that path
                a.append("--stream")
            a[i] = "1"
        else:
            a += ["--duration", "1"]
        a += ["--run-in", "0.2"]
    if a[0] == "quarter-car":
        a += ["--no-sweep"]
    if a[0] == "demo":
        a += ["--length", "800"]
    return a


def _run(argv, cwd) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "truckride.cli", *argv], cwd=cwd, capture_output=True, text=True,
                          timeout=1800)


def test_readme_has_commands():
    names = {a[0] for a in COMMANDS}
    assert {"drive", "experiment", "validate", "quarter-car"} <= names, names


@pytest.mark.parametrize("argv", COMMANDS, ids=[" ".join(a)[:60] for a in COMMANDS])
def test_readme_command_runs(argv, tmp_path):
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    r = _run(_shorten(argv), tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "Traceback" not in r.stderr


#: README commands a dedicated slow test already runs as written (one full validation per CI run)
COVERED = {("validate", "--out", "docs/validation"):
           "tests/validate/test_validate_quick.py::test_validate_full_runs_without_crashing"}


@pytest.fixture(scope="module")
def walk_dir(tmp_path_factory):
    """One folder for the whole walk, as a reader has one checkout: a command may read what an
    earlier one wrote (``experiment report out/quick`` after ``experiment run … --out out/quick``)."""
    d = tmp_path_factory.mktemp("readme_walk")
    (d / "examples").symlink_to(ROOT / "examples")
    (d / "docs").mkdir()
    return d


@pytest.mark.slow
@pytest.mark.parametrize("argv", COMMANDS, ids=[" ".join(a)[:60] for a in COMMANDS])
def test_readme_command_runs_as_written(argv, walk_dir):
    if tuple(argv) in COVERED:
        pytest.skip(f"run as written by {COVERED[tuple(argv)]}")
    r = _run(argv, walk_dir)
    ok = (0, 1) if argv[0] == "validate" and "--quick" not in argv else (0,)  # full validate: documented failures
    assert r.returncode in ok, r.stderr[-2000:]


def test_readme_python_example_reproduces_drive(tmp_path):
    block = re.search(r"```python\n(.*?)```", README, re.S).group(1)
    assert "drive_simulation" in block
    code = block.replace("duration=20", "duration=1").replace("run_in=2.0", "run_in=0.2")
    code += "\nimport json; print('JSON ' + json.dumps([seat['a_v'], seat['z'].a_w]))\n"
    py = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert py.returncode == 0, py.stderr[-2000:]
    got = json.loads(py.stdout.split("JSON ", 1)[1])
    cli = _run(["drive", "--road", "C", "--speed", "60", "--duration", "1", "--run-in", "0.2", "--seed", "1", "--json"],
               tmp_path)
    assert cli.returncode == 0, cli.stderr[-2000:]
    res = json.loads(cli.stdout)
    assert got == [res["seat_total_value"], res["seat"]["z"]["a_w"]]  # exactly, not approximately
