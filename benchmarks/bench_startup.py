"""How long a short ``truckride drive`` takes from the shell, against a bare ``import mujoco, numpy``.

Prints the median wall time (and the children's CPU time) of N alternating runs of

* ``python -c "import mujoco, numpy"`` — the floor any truckride command pays, and
* ``truckride drive --duration 2 --json`` — a 2 s drive with the default parameters,

their ratio (the target: a 2 s drive within 4 x the bare import), and the biggest import costs of
the drive (``python -X importtime``, self time summed per package; SciPy and truckride per
sub-package) and which heavy packages it loads at all.  Each command runs once untimed first: Python's bytecode and numba's kernel cache
are then on disk, as after ``make setup``.  Where ``PYTHONDONTWRITEBYTECODE`` is set, the children
write their bytecode under a temporary ``PYTHONPYCACHEPREFIX`` instead of compiling every module
on every run (what a normal install does).  Wall times are only comparable within one run of
this script: on a shared machine the median of alternating runs is the figure of merit.

Run: ``.venv/bin/python benchmarks/bench_startup.py [--runs N]``
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BARE = [sys.executable, "-c", "import mujoco, numpy"]
DRIVE_ARGS = ["drive", "--duration", "2", "--json"]
#: heavy packages a drive should not need at import time (reported when loaded at all)
HEAVY = ("scipy.signal", "scipy.optimize", "scipy.integrate", "scipy.stats", "matplotlib", "pandas", "pyarrow",
         "gymnasium", "dm_control", "numba", "tqdm")


def _drive_cmd() -> list[str]:
    exe = Path(sys.executable).with_name("truckride")
    head = [str(exe)] if exe.exists() else [sys.executable, "-m", "truckride.cli"]
    return head + DRIVE_ARGS


def _env(tmp: str) -> dict:
    env = dict(os.environ)
    if env.pop("PYTHONDONTWRITEBYTECODE", None) is not None:
        env.setdefault("PYTHONPYCACHEPREFIX", tmp)
    return env


def _timed(cmd, env) -> tuple[float, float]:
    """(wall [s], CPU of the child [s]) of one run; raises on a non-zero exit."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    r = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode:
        raise SystemExit(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr[-2000:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def import_costs(env, top: int = 10) -> tuple[list[tuple[str, float]], list[str]]:
    """``([(package, import time [s])], [heavy packages loaded])`` of the drive under
    ``-X importtime``: each module's own (self) time summed per top-level package (per
    ``truckride.<sub-package>`` for truckride), so nesting is never counted twice; the tool's own
    cost inflates every figure, so compare them with each other."""
    r = subprocess.run([sys.executable, "-X", "importtime", "-m", "truckride.cli", *DRIVE_ARGS],
                       env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    per, loaded = {}, set()
    for line in r.stderr.splitlines():
        m = re.match(r"import time:\s+(\d+) \|\s+\d+ \|\s*(\S+)", line)
        if not m:
            continue
        name = m.group(2)
        loaded.add(name)
        parts = name.split(".")
        pkg = ".".join(parts[:2]) if parts[0] in ("truckride", "scipy") else parts[0]
        per[pkg] = per.get(pkg, 0.0) + int(m.group(1)) * 1e-6
    heavy = [h for h in HEAVY if any(n == h or n.startswith(h + ".") for n in loaded)]
    return sorted(per.items(), key=lambda kv: -kv[1])[:top], heavy


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="alternating runs of each command (default 5)")
    a = ap.parse_args(argv)
    drive = _drive_cmd()
    with tempfile.TemporaryDirectory(prefix="truckride_pyc_") as tmp:
        env = _env(tmp)
        for cmd in (BARE, drive):  # untimed: bytecode and the numba cache on disk
            _timed(cmd, env)
        bare, drv = [], []
        for _ in range(a.runs):
            bare.append(_timed(BARE, env))
            drv.append(_timed(drive, env))
        costs, heavy = import_costs(env)
    wb, cb = statistics.median(w for w, _ in bare), statistics.median(c for _, c in bare)
    wd, cd = statistics.median(w for w, _ in drv), statistics.median(c for _, c in drv)
    print(f"start-up, median of {a.runs} alternating runs (load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores)")
    print(f"  python -c 'import mujoco, numpy'     : {wb:6.2f} s wall  {cb:6.2f} s CPU")
    print(f"  truckride drive --duration 2 --json : {wd:6.2f} s wall  {cd:6.2f} s CPU")
    print(f"  ratio drive / bare import           : {wd / wb:6.2f} x wall  {cd / cb:6.2f} x CPU  (target <= 4 x)")
    print("biggest imports of the drive (-X importtime, self time summed per package):")
    for name, t in costs:
        print(f"  {t:6.3f} s  {name}")
    print("heavy packages the drive loads: " + (", ".join(heavy) if heavy else "none"))


if __name__ == "__main__":
    main()
