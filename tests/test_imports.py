"""The import graph of ``src/peda``: no cycle, and every arrow points down the layers of
docs/architecture.md ("Layers"). Imports are read from the source with ``ast`` at every
depth of a file (module level and inside functions alike), so an import moved into a
function still counts. ``from P import x`` reads ``x`` from package ``P``'s namespace (what
its ``__init__`` re-exports, or a lazy module ``__getattr__``), so it is an arrow to ``P``
as well as to the module ``P.x``: a package whose ``__init__`` re-exports a module that
imports from the package is a cycle."""

from __future__ import annotations

import ast
import fnmatch
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "peda"

#: The layers, top first: a module may import modules of its own layer or of a layer below.
#: A module belongs to the first layer with a pattern (``fnmatch``) matching its name.
LAYERS = [
    ("entry", ["peda", "peda.__main__", "peda.cli", "peda.*.cli", "peda.loader"]),
    ("studies", ["peda.budget", "peda.ood"]),
    ("workflow", ["peda.workflow", "peda.workflow.*"]),
    ("report", ["peda.report", "peda.report.*"]),
    ("library", ["peda.*"]),
]


def modules(root: Path) -> dict[str, Path]:
    """Dotted module name -> file, for the package at ``root``."""
    out = {}
    for path in sorted(root.rglob("*.py")):
        parts = list(path.relative_to(root.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def import_graph(root: Path) -> dict[str, set[str]]:
    """Module -> the modules of the package it imports. ``from a import b`` is an arrow to
    ``a`` and, when that is a module, to ``a.b``; an import of a name below a module
    (``a.b.c`` where ``c`` is not a module) is an arrow to the module."""
    mods = modules(root)
    graph = {}
    for name, path in mods.items():
        is_pkg = path.name == "__init__.py"
        here = name.split(".") if is_pkg else name.split(".")[:-1]
        targets = set()
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if isinstance(node, ast.Import):
                targets.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = here[:len(here) - (node.level - 1)]
                    base = ".".join(up + ([node.module] if node.module else []))
                targets.add(base)
                targets.update(f"{base}.{a.name}" for a in node.names
                               if f"{base}.{a.name}" in mods)
        arrows = set()
        for t in targets:
            while t and t not in mods:
                t = t.rpartition(".")[0]
            if t and t != name:
                arrows.add(t)
        graph[name] = arrows
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan, iterative)."""
    index, low, on, stack, out = {}, {}, set(), [], []
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on.add(start)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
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
    return out


def layer_of(module: str, layers) -> int:
    for i, (_, patterns) in enumerate(layers):
        if any(fnmatch.fnmatchcase(module, p) for p in patterns):
            return i
    raise AssertionError(f"{module} is in no layer")


def upward_arrows(graph: dict[str, set[str]], layers) -> list[str]:
    """``a -> b (layer A -> layer B)`` for every import of a higher layer's module."""
    out = []
    for a in sorted(graph):
        for b in sorted(graph[a]):
            la, lb = layer_of(a, layers), layer_of(b, layers)
            if lb < la:
                out.append(f"{a} -> {b} ({layers[la][0]} -> {layers[lb][0]})")
    return out


# --- the package ---------------------------------------------------------------------------
def test_the_package_has_no_import_cycle():
    graph = import_graph(SRC)
    assert len(graph) > 40 and "peda.methods.registry" in graph["peda.methods.bc"]
    assert cycles(graph) == []


def test_imports_only_point_down_the_layers():
    assert upward_arrows(import_graph(SRC), LAYERS) == []


def test_every_layer_holds_a_module_and_the_library_is_most():
    names = list(import_graph(SRC))
    by_layer = [[m for m in names if layer_of(m, LAYERS) == i] for i in range(len(LAYERS))]
    assert all(by_layer), [name for (name, _), mods in zip(LAYERS, by_layer) if not mods]
    assert "peda.errors" in by_layer[-1] and "peda.report.tables" in by_layer[3]
    assert "peda.behavior.cli" in by_layer[0] and "peda.workflow.cli" in by_layer[0]


def test_the_layers_are_the_ones_the_architecture_doc_lists():
    doc = (SRC.parents[1] / "docs" / "architecture.md").read_text()
    section = doc.split("## Layers", 1)[1].split("\n## ", 1)[0]
    for name, patterns in LAYERS:
        row = next((ln for ln in section.splitlines() if ln.startswith(f"| {name} |")), None)
        assert row is not None, name
        for p in patterns:
            assert f"`{p}`" in row, (name, p)


# --- the checker finds what it is for ------------------------------------------------------
def _package(tmp_path: Path, files: dict[str, str]) -> Path:
    root = tmp_path / "pkg"
    for rel, text in {"__init__.py": "", **files}.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    return root


def test_a_cycle_through_a_function_level_import_is_found(tmp_path):
    root = _package(tmp_path, {
        "a.py": "from pkg.b import f\n",
        "b.py": "def f():\n    from pkg import c\n",
        "c.py": "from . import a\n",
        "d.py": "import pkg.a\n",
    })
    graph = import_graph(root)
    assert graph["pkg.c"] == {"pkg", "pkg.a"} and graph["pkg.d"] == {"pkg.a"}
    assert cycles(graph) == [["pkg.a", "pkg.b", "pkg.c"]]
    (root / "b.py").write_text("def f():\n    pass\n")
    assert cycles(import_graph(root)) == []


def test_a_cycle_through_a_package_reexport_is_found(tmp_path):
    # sub/__init__ re-exports sub.x, and sub.x takes its sibling through the package.
    root = _package(tmp_path, {
        "sub/__init__.py": "from pkg.sub.x import f\n",
        "sub/x.py": "from pkg.sub import y\n",
        "sub/y.py": "",
    })
    graph = import_graph(root)
    assert graph["pkg.sub.x"] == {"pkg.sub", "pkg.sub.y"}
    assert cycles(graph) == [["pkg.sub", "pkg.sub.x"]]
    (root / "sub/x.py").write_text("from pkg.sub.y import *\n")
    assert cycles(import_graph(root)) == []


def test_a_cycle_through_a_lazy_package_getattr_is_found(tmp_path):
    root = _package(tmp_path, {
        "__init__.py": "def __getattr__(name):\n    from pkg.api import load\n    return load\n",
        "api.py": "from pkg.lib import g\n",
        "lib.py": "from pkg import util\n",
        "util.py": "",
    })
    assert cycles(import_graph(root)) == [["pkg", "pkg.api", "pkg.lib"]]
    (root / "lib.py").write_text("import pkg.util\n")
    assert cycles(import_graph(root)) == []


@pytest.mark.parametrize("text", ["from pkg.cli import main\n",
                                  "def g():\n    import pkg.report.tables\n",
                                  "from .report import tables\n"])
def test_an_arrow_from_the_library_to_an_upper_layer_is_found(tmp_path, text):
    root = _package(tmp_path, {"cli.py": "from pkg import lib\n", "report/__init__.py": "",
                               "report/tables.py": "import pkg.lib\n", "lib.py": text})
    layers = [("entry", ["pkg", "pkg.cli"]), ("report", ["pkg.report", "pkg.report.*"]),
              ("library", ["pkg.*"])]
    found = upward_arrows(import_graph(root), layers)
    want = "(library -> entry)" if "cli" in text else "(library -> report)"
    assert found and all(f.startswith("pkg.lib -> pkg.") and f.endswith(want) for f in found)
