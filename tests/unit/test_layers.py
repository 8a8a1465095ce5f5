"""The layers of pylib (pylib/__init__.py, shared/ARCHITECTURE.md): each imports only the
layers below it, nothing but __main__ imports the command line, and no modules import each
other in a loop.  Imports are read with ``ast`` from the source, so a violation fails here
even in code no other test runs."""
import ast
import os

import pytest

from lmp_run import ROOT

PYLIB = os.path.join(ROOT, "pylib")
LAYERS = ["io", "core", "measure", "report", "studies", "sweep"]
TOP = len(LAYERS)                         # pylib.cli, pylib.__main__, the pylib.calibrate alias
CLI = "pylib.cli"


def module_name(path: str) -> str:
    rel = os.path.relpath(path, ROOT)[:-3].split(os.sep)
    return ".".join(rel[:-1] if rel[-1] == "__init__" else rel)


def modules() -> dict:
    """module name -> source path of every pylib module."""
    out = {}
    for folder, _, files in os.walk(PYLIB):
        for f in files:
            if f.endswith(".py"):
                path = os.path.join(folder, f)
                out[module_name(path)] = path
    return out


def imports(name: str, source: str, is_package: bool, known) -> set:
    """The pylib modules that module ``name`` (its ``source`` text) imports, anywhere in its code."""
    tree = ast.parse(source, name)
    package = name if is_package else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                found.add(sub if sub in known else target)
    return {m for m in found if m == "pylib" or m.startswith("pylib.")}


def layer(name: str) -> int:
    parts = name.split(".")
    if len(parts) > 1 and parts[1] in LAYERS:
        return LAYERS.index(parts[1])
    return TOP                               # pylib itself, cli, __main__, calibrate


def violations(graph: dict) -> list:
    """Every import that breaks a rule, as 'a -> b: why'."""
    bad = []
    for a, targets in sorted(graph.items()):
        for b in sorted(targets):
            if b == CLI and a != "pylib.__main__":
                bad.append(f"{a} -> {b}: only pylib.__main__ imports the command line")
            elif layer(b) > layer(a):
                bad.append(f"{a} -> {b}: layer {layer(a)} imports the higher layer {layer(b)}")
    return bad


def cycles(graph: dict) -> list:
    """Import loops (each as a list of modules), by depth-first search."""
    found, state = [], {}

    def visit(m, stack):
        state[m] = 1
        stack.append(m)
        for n in sorted(graph.get(m, ())):
            if state.get(n) == 1:
                found.append(stack[stack.index(n):] + [n])
            elif n not in state:
                visit(n, stack)
        stack.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [])
    return found


@pytest.fixture(scope="module")
def graph():
    known = modules()
    return {name: imports(name, open(path).read(), path.endswith("__init__.py"), known) - {name}
            for name, path in known.items()}


def test_every_module_is_in_a_layer(graph):
    assert {"pylib.io.dump", "pylib.core.stats", "pylib.measure.tube", "pylib.report.tube",
            "pylib.studies.calibrate", "pylib.sweep.schedule", "pylib.cli"} <= set(graph)
    loose = [m for m in graph if layer(m) == TOP and m not in
             ("pylib", "pylib.cli", "pylib.__main__", "pylib.calibrate")]
    assert not loose, f"modules outside the layers: {loose}"


def test_layers_import_only_downward_and_only_main_imports_the_cli(graph):
    assert violations(graph) == []
    assert CLI in graph["pylib.__main__"]


def test_no_import_cycles(graph):
    assert cycles(graph) == []


def test_the_checks_catch_what_they_forbid():
    """The rules fail on a graph that breaks them (so the two tests above can fail)."""
    bad = {"pylib.io.dump": {"pylib.measure.base"}, "pylib.sweep.collect": {"pylib.cli"},
           "pylib.studies.tube_table": {"pylib.core.fit"}}
    assert len(violations(bad)) == 2
    assert cycles({"pylib.a": {"pylib.b"}, "pylib.b": {"pylib.a"}}) == [["pylib.a", "pylib.b", "pylib.a"]]
    src = "def f():\n    from ..cli import main\nfrom .. import report\nimport pylib.sweep\n"
    found = imports("pylib.io.probe", src, False, {"pylib.report", "pylib.cli"})
    assert found == {"pylib.cli", "pylib.report", "pylib.sweep"}
