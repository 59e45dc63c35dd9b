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
that defines it; a helper that several modules use is a public name of the module that owns it.
Caught however it is reached: imported (absolutely or relatively) or read as an attribute of a
module (``grid._validate_blocked``). A private module is private to its package root: within
catalan, ``catalan.families._base`` is fine; planning may not import any private module of
catalan (``catalan._checks``), nor the reverse. The trusted constructors are class attributes
(``cls._from_trusted``, documented on :class:`catalan.families.CatalanObject`), not module names.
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


def _is_private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def _origin(node: ast.ImportFrom, module: str, is_package: bool) -> str:
    """The absolute module a ``from ... import`` reads from (relative imports resolved)."""
    if not node.level:
        return node.module or ""
    base = module.split(".")
    if not is_package:
        base.pop()
    base = base[:len(base) - (node.level - 1)]
    return ".".join([*base, node.module] if node.module else base)


def _private_part(module: str) -> bool:
    """Whether a dotted module name has a private component (``catalan._checks``, ``p._x.m``)."""
    return any(_is_private(part) for part in module.split("."))


def _root(module: str) -> str:
    return module.split(".")[0]


def _dotted(node: ast.expr, bound: dict[str, str]) -> str | None:
    """``a.b.c`` as a dotted name when its head is a name bound to one of our modules."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name) or node.id not in bound:
        return None
    return ".".join([bound[node.id], *reversed(parts)])


def private_uses(package: str, root: Path = ROOT) -> list[str]:
    """``"module:line ..."`` for each private name or module a module of ``package`` reaches in
    another module of catalan or planning.

    Caught: ``from m import _name`` (absolute or relative), ``m._name`` on a module bound by an
    import (``import p.m as m``, ``from p import m``, ``import p`` then ``p.m._name``), and any
    import of a private module of the other package (``from catalan._checks import x`` in
    planning). Private modules are fine within their own package (``catalan.families._base``
    used across catalan): the rule for modules is about package roots.
    """
    ours = {**_module_names("catalan", root), **_module_names("planning", root)}
    found = []
    for module, path in _module_names(package, root).items():
        is_package = path.name == "__init__.py"
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        bound: dict[str, str] = {}  # local name -> our module it is bound to
        for node in _imports(tree):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name not in ours:
                        continue
                    if alias.asname:
                        bound[alias.asname] = alias.name
                    else:
                        bound[alias.name.split(".")[0]] = alias.name.split(".")[0]
                    if _root(alias.name) != package and _private_part(alias.name):
                        found.append(f"{module}:{node.lineno} imports the private module "
                                     f"{alias.name}")
                continue
            origin = _origin(node, module, is_package)
            if origin not in ours:
                continue
            if _root(origin) != package and _private_part(origin):
                found.append(f"{module}:{node.lineno} imports from the private module {origin}")
            for alias in node.names:
                sub = f"{origin}.{alias.name}"
                if sub in ours:  # a module
                    bound[alias.asname or alias.name] = sub
                    if _root(sub) != package and _private_part(sub):
                        found.append(f"{module}:{node.lineno} imports the private module {sub}")
                elif _is_private(alias.name) and origin != module:
                    found.append(f"{module}:{node.lineno} imports {alias.name} from {origin}")
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Attribute) and _is_private(node.attr)):
                continue
            owner = _dotted(node.value, bound)
            if owner is None or owner not in ours or owner == module:
                continue
            target = f"{owner}.{node.attr}"
            if target in ours and _root(target) == package:
                continue  # a private module of our own package
            found.append(f"{module}:{node.lineno} uses {target}")
    return sorted(set(found))


def private_imports(package: str, root: Path = ROOT) -> list[str]:
    """The :func:`private_uses` of ``package`` (kept under its earlier name)."""
    return private_uses(package, root)


@pytest.mark.parametrize("package", DECLARED)
def test_no_private_name_is_imported_across_modules(package: str) -> None:
    found = private_uses(package)
    assert not found, ("private names used across modules (make them public names of the "
                       "module that owns them):\n  " + "\n  ".join(found))


def test_planning_uses_no_private_catalan_name() -> None:
    found = [f for f in private_uses("planning") if " catalan." in f or "from catalan." in f]
    assert not found, "planning reaches into catalan's private names:\n  " + "\n  ".join(found)


def test_the_private_checker_sees_relative_attribute_and_cross_package_uses(tmp_path: Path) -> None:
    """Each way of reaching a private name is caught; the allowed ways are not."""
    for package in ("catalan", "planning"):
        (tmp_path / package).mkdir()
    (tmp_path / "catalan" / "__init__.py").write_text("")
    (tmp_path / "catalan" / "_checks.py").write_text("def check(): ...\n")
    (tmp_path / "catalan" / "grid.py").write_text("def _validate(): ...\ndef ok(): ...\n")
    (tmp_path / "catalan" / "user.py").write_text(
        "from . import grid\n"
        "from .grid import _validate\n"           # relative import of a private name
        "from catalan._checks import check\n"     # a private module of our own package: fine
        "import catalan.grid as g\n"
        "def f():\n"
        "    grid._validate()\n"                  # attribute access on a module
        "    g._validate()\n"
        "    return g.ok, _validate\n")
    (tmp_path / "planning" / "__init__.py").write_text("")
    (tmp_path / "planning" / "use.py").write_text(
        "import catalan\n"
        "from catalan._checks import check\n"     # a private module of the other package
        "from catalan import _checks\n"
        "def f():\n"
        "    return catalan.grid._validate, check, _checks\n")
    assert private_uses("catalan", tmp_path) == [
        "catalan.user:2 imports _validate from catalan.grid",
        "catalan.user:6 uses catalan.grid._validate",
        "catalan.user:7 uses catalan.grid._validate",
    ]
    assert private_uses("planning", tmp_path) == [
        "planning.use:2 imports from the private module catalan._checks",
        "planning.use:3 imports the private module catalan._checks",
        "planning.use:5 uses catalan.grid._validate",
    ]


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
