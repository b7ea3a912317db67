"""Start-up: lazy package namespaces, one CLI module per command, no heavy import on the drive path."""

from __future__ import annotations

import importlib
import json
import pkgutil
import subprocess
import sys

import pytest

from truckride.cli import COMMANDS, SUBCOMMAND_MODULES, build_parser

LAZY = ["terrain", "comfort", "truck", "modal", "seat", "rig", "driver", "control", "flex_chassis", "validate"]
#: what ``truckride drive`` must not import before it needs it
HEAVY = ["scipy.signal", "scipy.optimize", "scipy.integrate", "scipy.stats", "matplotlib", "pandas", "pyarrow",
         "gymnasium", "dm_control", "numba"]


@pytest.mark.parametrize("name", LAZY)
def test_public_names_resolve_and_are_listed(name):
    pkg = importlib.import_module(f"truckride.{name}")
    listed = dir(pkg)
    for n in pkg.__all__:
        assert n in listed, n
        assert getattr(pkg, n) is not None
    assert len(set(pkg.__all__)) == len(pkg.__all__)
    # a lazy name that is also a submodule's name would turn into the module once it is imported
    subs = {m.name for m in pkgutil.iter_modules(pkg.__path__)}
    lazy = set(getattr(pkg, "_EXPORTS", {}) and [n for ns in pkg._EXPORTS.values() for n in ns])
    assert not (lazy & subs), lazy & subs
    assert set(lazy) <= set(pkg.__all__)
    with pytest.raises(AttributeError):
        pkg.no_such_name  # noqa: B018


def test_submodule_reads_as_attribute():
    import truckride.terrain as t

    assert t.envelope.__name__ == "truckride.terrain.envelope"  # imported on first access, as before


def test_commands_table_is_the_full_parser():
    sub = next(a for a in build_parser()._actions if a.dest == "_subcommand")
    assert sorted(sub.choices) == sorted(COMMANDS)
    assert set(COMMANDS.values()) <= set(SUBCOMMAND_MODULES)


def _fresh(code: str) -> dict:
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.splitlines()[-1])


def test_drive_parser_and_packages_import_nothing_heavy():
    out = _fresh(
        "import json, sys\n"
        "import truckride.cli as c\n"
        "p = c._parser_for(['drive', '--duration', '2'])\n"
        "args = p.parse_args(['drive', '--duration', '2'])\n"
        "import truckride.terrain, truckride.comfort, truckride.truck, truckride.modal, truckride.validate, "
        "truckride.control, truckride.driver, truckride.seat, truckride.rig, truckride.env\n"
        "from truckride.terrain import generate_road, normalize_class, parse_event\n"
        "from truckride.comfort import evaluate, total_value\n"
        "from truckride.truck.drive import run_drive\n"
        f"print(json.dumps({{'heavy': [m for m in {HEAVY!r} if m in sys.modules], "
        "'cli': sorted(m for m in sys.modules if m.startswith('truckride.cli.')), 'cmd': args._subcommand}))")
    assert out["heavy"] == []
    assert out["cmd"] == "drive"
    assert out["cli"] == ["truckride.cli._common", "truckride.cli.truck"]


def test_help_lists_every_command(capsys):
    from truckride.cli import main

    with pytest.raises(SystemExit) as exc:
        main(["--help"])
    assert exc.value.code == 0
    text = capsys.readouterr().out
    for name in COMMANDS:
        assert name in text, name
