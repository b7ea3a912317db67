"""The package's import graph, built from the source: no circle, and no import from a lower layer up.

Every ``import`` and ``from … import`` of every module under ``truckride/`` counts, at module level
or inside a function (a lazy import ties two files just as much).  A package's ``__init__`` that
only hands names on lazily (PEP 562 ``__getattr__``) is read like any other module.

The layers are the README's room table ("What is where"), read from it: the data path from the
ground up (parameters → model → simulation → signals → comfort → reports, the analytic models
beside it); a module may import its own layer's and lower layers' modules only, and every module
of the package must stand in the table.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2] / "truckride"

README = ROOT.parent / "README.md"


def _readme_layers() -> list[set]:
    """The README's room table: layer number → the top-level modules and packages of its rows."""
    layers: dict[int, set] = {}
    for line in README.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3 and cells[0].isdigit():
            for item in cells[1].split(","):
                name = item.strip().strip("`").removeprefix("truckride/").rstrip("/").removesuffix(".py")
                layers.setdefault(int(cells[0]), set()).add(name)
    return [layers[k] for k in sorted(layers)]


#: bottom to top; a name is a top-level module or package of ``truckride`` (its ``__main__`` with the CLI)
LAYERS = _readme_layers()
LAYERS[-1] |= {"__main__"}


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _imports(path: Path, name: str) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    pkg = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    out = set()
    if path.name == "__init__.py":  # a lazy package face (truckride._lazy): its _EXPORTS table's submodules
        for node in tree.body:
            if (isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "_EXPORTS" for t in node.targets)
                    and isinstance(node.value, ast.Dict)):
                out |= {f"{name}.{k.value}" for k in node.value.keys if isinstance(k, ast.Constant)}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("truckride")}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")
                base = base[:len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if mod.startswith("truckride"):
                # ``from pkg import name``: the module ``pkg.name`` where it is one, else ``pkg``
                # itself (its __init__ defines or hands on the name); resolved in _graph
                out |= {f"{mod}:{a.name}" for a in node.names}
    return out


def _graph():
    files = {_module_name(p): p for p in ROOT.rglob("*.py")}
    graph = {}
    for name, path in files.items():
        targets = set()
        for imp in _imports(path, name):
            if ":" in imp:
                mod, attr = imp.split(":")
                imp = f"{mod}.{attr}" if f"{mod}.{attr}" in files else mod
            # the most specific module the import names
            while imp and imp not in files:
                imp = imp.rsplit(".", 1)[0] if "." in imp else ""
            if imp and imp != name:
                targets.add(imp)
        graph[name] = targets
    return graph


def _cycles(graph):
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


def _layer(name: str) -> int:
    top = name.split(".")[1] if "." in name else "__init__"
    for i, room in enumerate(LAYERS):
        if top in room:
            return i
    raise AssertionError(f"module {name} is in no layer: add its room to LAYERS (and the README's room table)")


def test_the_import_graph_has_no_circle():
    cycles = _cycles(_graph())
    assert not cycles, "import circles: " + "; ".join(" -> ".join(c) for c in cycles)


def test_no_import_runs_from_a_lower_layer_up():
    graph = _graph()
    up = []
    for src, targets in graph.items():
        if src == "truckride":
            continue  # the package's face hands on names of every room
        for dst in targets:
            if dst != "truckride" and _layer(dst) > _layer(src):
                up.append(f"{src} -> {dst}")
    assert not up, "imports from a lower layer up: " + ", ".join(sorted(up))


def test_the_graph_reader_sees_lazy_and_relative_imports(tmp_path):
    """The reader is not blind: a lazy import inside a function and a relative import are arrows."""
    pkg = tmp_path / "truckride" / "a"
    pkg.mkdir(parents=True)
    f = pkg / "m.py"
    f.write_text("def g():\n    from truckride.b import x\n\nfrom . import sibling\n", encoding="utf-8")
    got = _imports(f, "truckride.a.m")
    assert {"truckride.b:x", "truckride.a:sibling"} <= got
    face = pkg / "__init__.py"
    face.write_text('_EXPORTS = {"m": ("g",)}\n', encoding="utf-8")
    assert _imports(face, "truckride.a") == {"truckride.a.m"}
    assert _cycles({"a": {"b"}, "b": {"a"}, "c": {"a"}}) == [["a", "b"]]
