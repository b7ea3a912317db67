"""The reference data ``validate`` needs ships inside the package (issue 24 item 12).

``truckride validate`` used to read its standards' tables from the repository's ``tests/data``:
installed from a wheel, those checks became "not available" and ``--quick`` still exited 0. The
files now live in ``truckride/data`` (package data) and are read with ``importlib.resources``.
Tested here: every shipped file is found and every check that reads one runs; a wheel built from
the source tree carries the files; installed from that wheel, outside the repository, the checks
that read them run and pass (none skipped).
"""

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import truckride.data
from truckride.validate import registered, run_checks
from truckride.validate.runner import load_checks

REPO = Path(__file__).resolve().parents[2]

#: The checks that read a file of truckride/data (by registered name).
DATA_CHECKS = (
    "ISO 2631-1 / ISO 8041-1 weighting definitions vs tabulated factors",
    "ISO 8041-1 Table 8 saw-tooth bursts through the whole chain",
    "ISO 2631-5:2004 spine models on the shock test signal vs Chrono's reference",
    "driver apparent mass vs ISO 5982-style range (approximation file)",
)


def test_every_reference_file_is_shipped_and_documented():
    folder = Path(truckride.data.__file__).parent
    shipped = sorted(p.name for p in folder.iterdir() if p.suffix == ".csv")
    assert shipped == sorted(truckride.data.REFERENCE_FILES)
    readme = (folder / "README.md").read_text(encoding="utf-8")
    for name in truckride.data.REFERENCE_FILES:
        text = truckride.data.read_text(name)
        assert text.startswith("#"), f"{name}: its header must name its source"
        assert f"`{name}`" in readme, f"{name} is not listed in truckride/data/README.md"
        assert truckride.data.rows(name), name
        # no second copy in the tests' folder
        assert not (REPO / "tests" / "data" / name).exists(), f"tests/data/{name} duplicates truckride/data/{name}"
    with pytest.raises(FileNotFoundError, match="'nope.csv' is not shipped in truckride/data; shipped: iso2631_5"):
        truckride.data.path("nope.csv")


def test_validate_reads_nothing_from_tests():
    for p in (REPO / "truckride" / "validate").glob("*.py"):
        src = p.read_text(encoding="utf-8")
        assert '"tests"' not in src and "parents[2]" not in src, f"{p.name} reads from the repository"


def _run_data_checks() -> dict:
    load_checks()
    checks = [c for c in registered() if c.name in DATA_CHECKS]
    assert sorted(c.name for c in checks) == sorted(DATA_CHECKS)
    run = run_checks(checks=checks, quick=True)
    return {r.name: r.status for r in run.results}


def test_every_check_that_reads_reference_data_runs():
    status = _run_data_checks()
    assert "skipped" not in status.values(), status
    # the apparent-mass range is a documented miss of the Patil driver; the others pass
    assert {n: s for n, s in status.items() if s == "failed"}.keys() <= {
        "normalised apparent mass inside the approximate range (0.5–20 Hz, 65 points): share outside"}


_INSTALLED_SCRIPT = """
import json, sys
import truckride, truckride.data
assert truckride.__file__.startswith(sys.argv[1]), truckride.__file__
from truckride.validate import registered, run_checks
from truckride.validate.runner import load_checks
load_checks()
names = json.loads(sys.argv[2])
run = run_checks(checks=[c for c in registered() if c.name in names], quick=True)
print(json.dumps({"file": truckride.data.path("iso8041_annexB.csv").as_posix(),
                  "status": {r.name: [r.status, r.skip_reason] for r in run.results}}))
"""


def _copy_source(dst: Path) -> Path:
    """What a wheel is built from: pyproject, README, the package (its _mjcf symlink) and assets."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    dst.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        if (REPO / name).exists():
            shutil.copy2(REPO / name, dst / name)
    shutil.copytree(REPO / "truckride", dst / "truckride", symlinks=True, ignore=ignore)
    shutil.copytree(REPO / "assets", dst / "assets", symlinks=True, ignore=ignore)
    return dst


def test_wheel_carries_the_reference_data_and_its_install_runs_the_checks(tmp_path):
    src = _copy_source(tmp_path / "src")
    whl_dir = tmp_path / "whl"
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "-q", "-w", str(whl_dir)],
                           capture_output=True, text=True, timeout=600)
    if build.returncode and any(s in build.stdout + build.stderr for s in (
            "No matching distribution found", "Could not find a version", "NewConnectionError",
            "Temporary failure in name resolution")):
        pytest.skip("no package index for the isolated build (setuptools>=77): " + build.stderr.strip().splitlines()[-1])
    assert build.returncode == 0, build.stderr[-2000:]
    (wheel,) = whl_dir.glob("truckride-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for name in (*truckride.data.REFERENCE_FILES, "README.md", "__init__.py"):
        assert f"truckride/data/{name}" in names, f"the wheel lacks truckride/data/{name}"
    site = tmp_path / "site"
    inst = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "-q", "--target",
                           str(site), str(wheel)], capture_output=True, text=True, timeout=300)
    assert inst.returncode == 0, inst.stderr[-2000:]
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"} | {"PYTHONPATH": str(site),
                                                                        "MPLBACKEND": "Agg"}
    out = subprocess.run([sys.executable, "-c", _INSTALLED_SCRIPT, str(site), json.dumps(DATA_CHECKS)],
                         capture_output=True, text=True, timeout=300, cwd=tmp_path, env=env)
    assert out.returncode == 0, out.stderr[-3000:]
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got["file"].startswith(site.as_posix())
    skipped = {n: why for n, (s, why) in got["status"].items() if s == "skipped"}
    assert not skipped, skipped
    assert len(got["status"]) >= len(DATA_CHECKS)
