"""The docs are examples, so execute them (issue 24 items 2–3): every command and every TOML and
Python block of README.md and docs/*.md runs as written.

What is checked, per fenced block (```sh / ```console / ```bash, ```toml, ```python; a bare ```
block is a diagram or a synopsis and is not run):

* **shell lines** — a ``truckride`` or ``.venv/bin/truckride`` command must parse through the CLI's
  own parser (:func:`truckride.cli.build_parser`, no ``--help`` shortcut: a misspelt option or
  value fails here), and every input file it names (a campaign, a route) must load through
  truckride's loader; ``make TARGET`` must be a target of the Makefile (``make -n``). That is the
  default tier: cheap, and it catches the drift (renamed options, broken files). The *slow* tier
  runs every docs/*.md command for real, in block order (``experiment status`` needs the ``run``
  before it), in a scratch folder with ``examples/`` linked; README.md's commands are run as
  written by ``tests/cli/test_readme.py`` (slow walk) and ``make demo`` by the slow test here —
  ``make test`` is never run from inside the tests (it would run them again).
* **TOML blocks** must parse (tomllib) and load through truckride's loaders: a campaign
  (``[experiment]``/``[factors]``/``[optimise]``; a fragment without ``[experiment]`` gets a
  minimal one, so its factor paths and ``[optimise]`` are what is checked), a route, or a
  vehicle parameter file. A block of no known kind fails (say which loader it is for).
* **Python blocks** run in a subprocess in a scratch folder with a timeout; the ones measured
  above ~20 s are in the slow tier (:data:`SLOW_PYTHON`).
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
SHELL = {"sh", "console", "bash", "shell"}
FENCE = re.compile(r"^```([A-Za-z0-9_+-]*)[^\n]*\n(.*?)^```[ \t]*$", re.S | re.M)
#: Python blocks slower than ~20 s (measured on 2 cores), by a fragment of their text: slow tier
SLOW_PYTHON = ("run_campaign(",)
PY_TIMEOUT_S = 600


@dataclass(frozen=True)
class Block:
    doc: str  # path relative to the repository
    line: int  # line of the opening fence
    lang: str
    text: str

    @property
    def id(self) -> str:
        return f"{self.doc}:{self.line}"


def _blocks() -> list[Block]:
    out = []
    for path in DOCS:
        src = path.read_text(encoding="utf-8")
        for m in FENCE.finditer(src):
            out.append(Block(str(path.relative_to(ROOT)), src.count("\n", 0, m.start()) + 1, m.group(1).lower(),
                             m.group(2)))
    return out


BLOCKS = _blocks()


@dataclass(frozen=True)
class Command:
    block: Block
    argv: tuple

    @property
    def id(self) -> str:
        return f"{self.block.id} {' '.join(self.argv)[:70]}"


def _commands(block: Block) -> list[Command]:
    """The commands of a shell block: ``$ `` prompts in a console block (other lines are output),
    ``\\`` continuations joined, comments dropped."""
    lines = block.text.splitlines()
    if block.lang == "console":
        lines = [ln[2:] for ln in lines if ln.startswith("$ ")]
    joined, buf = [], ""
    for ln in lines:
        if ln.rstrip().endswith("\\"):
            buf += ln.rstrip()[:-1] + " "
            continue
        joined.append(buf + ln)
        buf = ""
    return [Command(block, tuple(argv)) for ln in joined if (argv := shlex.split(ln, comments=True))]


COMMANDS = [c for b in BLOCKS if b.lang in SHELL for c in _commands(b)]
TOMLS = [b for b in BLOCKS if b.lang == "toml"]
PYTHONS = [b for b in BLOCKS if b.lang == "python"]


def _is_truckride(argv) -> bool:
    return bool(argv) and argv[0] in ("truckride", ".venv/bin/truckride")


def test_the_docs_have_examples():
    """The walk finds what it should (a regex that finds nothing would pass every test below)."""
    assert {b.doc for b in BLOCKS} >= {"README.md", "docs/experiments.md"}
    assert sum(_is_truckride(c.argv) for c in COMMANDS) >= 8
    assert any(c.argv[0] == "make" for c in COMMANDS)
    assert len(TOMLS) >= 3 and len(PYTHONS) >= 3


# ------------------------------------------------------------------------------------- shell lines
def _parse(argv):
    """Parse through the CLI's own parser; a usage error is the parser's message."""
    import contextlib
    import io

    from truckride.cli import build_parser

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        try:
            return build_parser().parse_args(list(argv))
        except SystemExit as exc:
            pytest.fail(f"`{' '.join(argv)}` does not parse (exit {exc.code}): {err.getvalue().strip()}")


def _load_inputs(argv) -> None:
    """Every campaign or route file the command names loads through truckride's loader."""
    sub = [a for a in argv if not a.startswith("-")]
    for a in argv:
        p = ROOT / a
        if not a.endswith(".toml"):
            continue
        assert p.is_file(), f"`{' '.join(argv)}` names {a}, which is not in the repository"
        if sub[:1] == ["experiment"]:
            from truckride.experiments.spec import load_campaign

            c = load_campaign(p)
            if "optimise" in sub[1:2]:
                from truckride.experiments.optimise import parse_optimise

                parse_optimise(c)
        elif sub[:1] == ["route"]:
            from truckride.experiments.route import load_route

            load_route(p)
        else:
            from truckride.params import load_params

            load_params(str(p))


@pytest.mark.parametrize("cmd", COMMANDS, ids=[c.id for c in COMMANDS])
def test_shell_command_parses_and_its_inputs_load(cmd):
    argv = cmd.argv
    if _is_truckride(argv):
        args = _parse(argv[1:])
        assert callable(getattr(args, "func", None)), f"`{' '.join(argv)}` names no subcommand that runs"
        _load_inputs(argv[1:])
    elif argv[0] == "make":
        targets = [a for a in argv[1:] if "=" not in a and not a.startswith("-")]
        assert targets, f"{cmd.block.id}: `make` without a target"
        r = subprocess.run(["make", "-n", *targets], cwd=ROOT, capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, f"{cmd.block.id}: `{' '.join(argv)}` is not a Makefile target: {r.stderr.strip()}"
    else:
        pytest.fail(f"{cmd.block.id}: `{' '.join(argv)}` — the docs walk knows truckride and make commands only; "
                    "teach it this one (tests/docs/test_docs_examples.py)")


def _scratch(tmp_path: Path) -> Path:
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    (tmp_path / "docs").mkdir()
    return tmp_path


@pytest.mark.slow
@pytest.mark.parametrize("doc", sorted({c.block.doc for c in COMMANDS if c.block.doc != "README.md"}))
def test_docs_commands_run_as_written(doc, tmp_path):
    """Every truckride command of one doc, for real and in order (a later one reads an earlier one's
    output); README.md's are tests/cli/test_readme.py's."""
    cwd = _scratch(tmp_path)
    for cmd in (c for c in COMMANDS if c.block.doc == doc and _is_truckride(c.argv)):
        r = subprocess.run([sys.executable, "-m", "truckride.cli", *cmd.argv[1:]], cwd=cwd, capture_output=True,
                           text=True, timeout=1800)
        full_validate = cmd.argv[1] == "validate" and "--quick" not in cmd.argv
        assert r.returncode in ((0, 1) if full_validate else (0,)), f"{cmd.id}: {r.stderr[-2000:]}"
        assert "Traceback" not in r.stderr, f"{cmd.id}: {r.stderr[-2000:]}"


@pytest.mark.slow
def test_make_demo_runs(tmp_path):
    """README's first command, into a scratch folder (3 min on 2 cores: video included)."""
    if not any(c.argv[:2] == ("make", "demo") for c in COMMANDS):
        pytest.skip("no doc names `make demo`")
    r = subprocess.run(["make", "demo", f"OUT={tmp_path / 'demo'}"], cwd=ROOT, capture_output=True, text=True,
                       timeout=1800)
    assert r.returncode == 0, r.stderr[-2000:]
    assert (tmp_path / "demo" / "drive.mp4").stat().st_size > 10_000


# --------------------------------------------------------------------------------------- TOML blocks
def _load_toml_block(block: Block):
    try:
        data = tomllib.loads(block.text)
    except tomllib.TOMLDecodeError as exc:
        pytest.fail(f"{block.id}: the TOML block does not parse: {exc}")
    if {"experiment", "factors", "optimise", "design"} & data.keys():
        from truckride.experiments import campaign_from_dict

        data = {"experiment": {"name": f"docs example {block.id}", "duration": 5.0}} | data
        c = campaign_from_dict(data, source=block.id, base_dir=ROOT)
        if c.optimise is not None:
            from truckride.experiments.optimise import parse_optimise

            parse_optimise(c)
        return c
    if "route" in data or "segment" in data or "segments" in data:
        from truckride.experiments.route import route_from_dict

        return route_from_dict(data, base=ROOT, source=block.id)
    if {"frame", "axles", "seat", "cab", "lumped", "body", "driver", "base"} & data.keys():
        from truckride.params import params_from_dict

        return params_from_dict(data, source=block.id)
    pytest.fail(f"{block.id}: a TOML block of no known kind (campaign, route, parameter set): "
                f"tables {sorted(data)}; teach tests/docs/test_docs_examples.py its loader")


@pytest.mark.parametrize("block", TOMLS, ids=[b.id for b in TOMLS])
def test_toml_block_loads(block):
    from truckride.errors import InputError

    try:
        assert _load_toml_block(block) is not None
    except InputError as exc:
        pytest.fail(f"{block.id}: {exc}")


# ------------------------------------------------------------------------------------- Python blocks
def _python_params():
    out = []
    for b in PYTHONS:
        marks = [pytest.mark.slow] if any(s in b.text for s in SLOW_PYTHON) else []
        out.append(pytest.param(b, marks=marks, id=b.id))
    return out


@pytest.mark.parametrize("block", _python_params())
def test_python_block_runs(block, tmp_path):
    cwd = _scratch(tmp_path)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"} | {"MPLBACKEND": "Agg"}
    r = subprocess.run([sys.executable, "-c", block.text], cwd=cwd, capture_output=True, text=True,
                       timeout=PY_TIMEOUT_S, env=env)
    assert r.returncode == 0, f"{block.id}: {r.stderr[-2000:]}"
    assert "Traceback" not in r.stderr, f"{block.id}: {r.stderr[-2000:]}"


# ---------------------------------------------------------------- the suggestion for an unknown path
def test_unknown_payload_path_suggests_the_body():
    """The docs' old factor names the welded payload; the realistic set carries it as [body]."""
    from truckride.errors import InputError
    from truckride.experiments import campaign_from_dict

    with pytest.raises(InputError, match=r"unknown factor 'lumped.payload.mass'.*nearest: body\.mass"):
        campaign_from_dict({"experiment": {"name": "x", "duration": 5.0},
                            "factors": {"lumped.payload.mass": [6000.0, 9000.0]}})
