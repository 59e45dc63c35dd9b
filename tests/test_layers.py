"""The packages' modules import downward only, and share no private names.

**No import cycle**, function-level imports included.

The test reads every module's source with :mod:`ast` (nothing is imported), collects each
``import``/``from ... import`` that names a module of the same package, wherever it stands
(module level, inside a function or method, under ``try``), and fails on a cycle of the graph,
naming the modules around it and the line of each import.

What counts as an edge ``a -> b``:

- ``import p.m`` and ``from p.m import name`` give ``a -> p.m``; ``from p import m`` gives
  ``a -> p.m`` when ``p.m`` is a module, ``a -> p`` (the package's ``__init__``) otherwise.
- The parent packages Python also imports on the way (``p`` for ``import p.m``) are not edges:
  they run first whatever the order, and counting them would make every module "depend" on
  its package's facade ``__init__``, which re-exports everything by design.
- Imports under ``if TYPE_CHECKING:`` are left out: they never run, they only name types for
  annotations (which ``from __future__ import annotations`` keeps as strings), so they cannot
  take part in an import cycle at run time.

**No private name across modules**: a name with a leading underscore is private to the module
that defines it; a helper that several modules use is a public name of the module that owns it
(private modules such as ``catalan.families._base`` are fine: the rule is about names). The
trusted constructors are class attributes (``cls._from_trusted``, documented on
:class:`catalan.families.CatalanObject`), not imported names.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import networkx as nx
import pytest

ROOT = Path(__file__).resolve().parent.parent

# The packages checked.
PACKAGES = ["catalan", "planning"]
# The packages whose modules import no underscore name from another module of ours.
DECLARED = ["catalan", "planning"]


def _module_names(package: str, root: Path) -> dict[str, Path]:
    """Map every module name of ``package`` (``p``, ``p.m``, ``p.sub``, ``p.sub.m``) to its file."""
    names = {}
    for path in sorted((root / package).rglob("*.py")):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        names[".".join(parts)] = path
    return names


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imports(tree: ast.AST) -> Iterator[ast.Import | ast.ImportFrom]:
    """Every import statement of ``tree`` except those under ``if TYPE_CHECKING:`` (iterative)."""
    stack = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
            continue
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            stack.extend(node.orelse)
            continue
        stack.extend(ast.iter_child_nodes(node))


def _targets(node: ast.Import | ast.ImportFrom, module: str, is_package: bool,
             modules: dict[str, Path]) -> Iterator[str]:
    """The modules of the package an import statement loads (see the module docstring)."""
    if isinstance(node, ast.Import):
        for alias in node.names:
            if alias.name in modules:
                yield alias.name
        return
    if node.level:
        base = module.split(".")
        if not is_package:
            base.pop()
        base = base[:len(base) - (node.level - 1)]
        origin = ".".join([*base, node.module] if node.module else base)
    else:
        origin = node.module or ""
    if origin not in modules:
        return
    for alias in node.names:
        sub = f"{origin}.{alias.name}"
        yield sub if sub in modules else origin


def import_graph(package: str, root: Path = ROOT) -> nx.DiGraph:
    """The directed graph of imports between the modules of ``package``.

    Each edge carries ``lines``: where the importing module names the imported one.
    """
    modules = _module_names(package, root)
    graph = nx.DiGraph()
    graph.add_nodes_from(modules)
    for module, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node in _imports(tree):
            for target in _targets(node, module, path.name == "__init__.py", modules):
                if target == module:
                    continue
                if graph.has_edge(module, target):
                    graph.edges[module, target]["lines"].append(node.lineno)
                else:
                    graph.add_edge(module, target, lines=[node.lineno])
    return graph


def _describe(graph: nx.DiGraph, cycle: list[str]) -> str:
    steps = []
    for u, v in zip(cycle, [*cycle[1:], cycle[0]]):
        where = ", ".join(str(line) for line in graph.edges[u, v]["lines"])
        steps.append(f"{u} -> {v} (line {where})")
    return "\n    ".join(steps)


@pytest.mark.parametrize("package", PACKAGES)
def test_no_import_cycle(package: str) -> None:
    graph = import_graph(package)
    cycles = []
    for component in nx.strongly_connected_components(graph):
        if len(component) > 1:
            cycles.append(nx.find_cycle(graph.subgraph(component)))
    if cycles:
        described = [_describe(graph, [u for u, _ in cycle]) for cycle in cycles]
        msg = (f"{len(cycles)} group(s) of {package} modules import each other in a cycle "
               "(one cycle shown per group):\n  - " + "\n  - ".join(described))
        pytest.fail(msg)


def private_imports(package: str, root: Path = ROOT) -> list[str]:
    """``"module:line imports _name from origin"`` for each underscore name a module of
    ``package`` imports from a module of catalan or planning (private modules excepted)."""
    ours = {**_module_names("catalan", root), **_module_names("planning", root)}
    found = []
    for module, path in _module_names(package, root).items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node in _imports(tree):
            if not isinstance(node, ast.ImportFrom) or node.level or node.module not in ours:
                continue
            for alias in node.names:
                name = alias.name
                private = name.startswith("_") and not name.startswith("__")
                if private and f"{node.module}.{name}" not in ours:
                    found.append(f"{module}:{node.lineno} imports {name} from {node.module}")
    return found


@pytest.mark.parametrize("package", DECLARED)
def test_no_private_name_is_imported_across_modules(package: str) -> None:
    found = private_imports(package)
    assert not found, ("private names used across modules (make them public names of the "
                       "module that owns them):\n  " + "\n  ".join(found))


def test_planning_uses_no_private_catalan_name() -> None:
    found = [f for f in private_imports("planning") if f.endswith(tuple(
        f"from {m}" for m in _module_names("catalan", ROOT)))]
    assert not found, "planning reaches into catalan's private names:\n  " + "\n  ".join(found)


def test_the_checker_sees_function_level_and_relative_imports(tmp_path: Path) -> None:
    """The graph builder finds a cycle hidden in a function and ignores TYPE_CHECKING blocks."""
    pkg = tmp_path / "toy"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("from toy.a import f\n")
    (pkg / "a.py").write_text("def f():\n    from toy.sub import b\n    return b\n")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "sub" / "b.py").write_text(
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from toy import c\n"
        "from .. import a\n")
    (pkg / "c.py").write_text("import toy.sub.b\n")
    graph = import_graph("toy", tmp_path)
    assert set(graph.edges) == {("toy", "toy.a"), ("toy.a", "toy.sub.b"),
                                ("toy.sub.b", "toy.a"), ("toy.c", "toy.sub.b")}
    assert graph.edges["toy.a", "toy.sub.b"]["lines"] == [2]
    cycle = [u for u, _ in nx.find_cycle(graph.subgraph({"toy.a", "toy.sub.b"}))]
    assert "toy.a -> toy.sub.b (line 2)" in _describe(graph, cycle)
