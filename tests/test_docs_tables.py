"""Every table of the docs fits the page width of the theme (issue 21: "tables that fit").

Cheap by design: no browser and no Sphinx build. Each page's reST (the ``.rst`` sources, the
pages built from the registries by ``docs/conf.py``'s directives, and the docstrings of the
objects the API reference lists) is parsed with docutils; Sphinx's roles become their displayed
text and its other directives are skipped. Each table is then measured as a browser lays it out
with ``table-layout: auto``: a column is never narrower than its widest *unbreakable piece*
(a word; a word of code, since Sphinx wraps each in a ``nowrap`` span; a line of a literal
block; an image), so a table overflows exactly when the sum of those widths, plus the cells'
padding, exceeds the content column.

The rule and its numbers (pydata-sphinx-theme 0.16+, whose CSS these come from):

- **Content width 720 px**: at the theme's full page width (``$breakpoint-page-width`` 88rem =
  1408 px, a 1440 px screen), the primary sidebar takes 25 % (352 px) and the secondary one
  ``--pst-sidebar-secondary`` 17rem (272 px); the article container has 1rem padding on each
  side and the article 2rem on the left: 1408 - 352 - 272 - 32 - 32 = 720 px (1rem = 16 px).
- **Cell padding** 0.5rem on each side (Bootstrap's ``.table`` cells): 16 px per column.
- **Character widths**: body text 16 px in a system sans-serif font, 0.55 em = 8.8 px per
  character (a little above the average of lower-case Latin letters, so the estimate errs wide);
  header cells are bold, 9.4 px; code is 0.875 em of a monospace font whose characters are
  0.6 em wide, 8.4 px; inline math by its TeX source with each command counted as one symbol.
- **Break opportunities**: spaces, and after a hyphen in plain text (not in code).

The widths are estimates (a real font differs by a few per cent); the budget has no margin on
top, so a table reported here as fitting can still be a hair too wide on a narrow screen, where
the theme scrolls it.
"""

from __future__ import annotations

import importlib.util
import inspect
import os
import re
import sys
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("docutils", reason="the docs extra (`make docs` runs this test)")
pytest.importorskip("sphinx", reason="the docs extra (`make docs` runs this test)")

from docutils import nodes, utils
from docutils.core import publish_doctree
from docutils.parsers.rst import Directive, directives, roles

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"

CONTENT_PX = 720.0  # the article column at the theme's page width (see the module docstring)
PADDING_PX = 16.0  # per column: 0.5rem on each side of a cell
TEXT_PX, BOLD_PX, CODE_PX = 8.8, 9.4, 8.4  # per character: body text, header (bold), code

#: Pages the build does not render (``exclude_patterns`` in docs/conf.py, the gallery's output).
SKIPPED = ("_build", "auto_examples", "generated")


def _conf() -> Any:
    """docs/conf.py as a module (its registry directives), offline."""
    if "docs_conf_tables" in sys.modules:
        return sys.modules["docs_conf_tables"]
    spec = importlib.util.spec_from_file_location("docs_conf_tables", DOCS / "conf.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["docs_conf_tables"] = module
    before = os.environ.get("CATALAN_DOCS_OFFLINE")
    os.environ["CATALAN_DOCS_OFFLINE"] = "1"  # no network probe for intersphinx
    try:
        spec.loader.exec_module(module)
    finally:
        if before is None:
            del os.environ["CATALAN_DOCS_OFFLINE"]
        else:
            os.environ["CATALAN_DOCS_OFFLINE"] = before
    return module


class _AnyOption(dict):
    """An option spec that takes every option (a skipped directive's options are not checked)."""

    def __contains__(self, key: object) -> bool:
        return True

    def __getitem__(self, key: str) -> Any:
        return directives.unchanged


class _Skipped(Directive):
    """A Sphinx directive that adds no table (autosummary, plot, toctree, doctest, ...)."""

    has_content = True
    optional_arguments = 100
    final_argument_whitespace = True
    option_spec = _AnyOption()

    def run(self) -> list[nodes.Node]:
        return []


class _Contents(_Skipped):
    """A Sphinx directive whose content is reST of the page (seealso, versionadded, ...)."""

    def run(self) -> list[nodes.Node]:
        node = nodes.container()
        self.state.nested_parse(self.content, self.content_offset, node)
        return [node]


_PYTHON_ROLES = {"class", "func", "meth", "mod", "data", "attr", "exc", "obj", "const"}
_SPHINX_ROLES = _PYTHON_ROLES | {"ref", "doc", "term", "numref", "download", "any"}


def _role(name: str, rawtext: str, text: str, lineno: int, inliner: Any,
          options: Any = None, content: Any = None) -> tuple[list[nodes.Node], list[Any]]:
    """A Sphinx role as it displays: ``~a.b.c`` as ``c``, ``title <target>`` as ``title``."""
    text = utils.unescape(text)
    match = re.match(r"^(.*?)\s*<(.*)>$", text, re.DOTALL)
    shown = match.group(1) if match else text
    python = name.removeprefix("py:") in _PYTHON_ROLES
    if python and not match:
        shown = shown.lstrip("!")
        if shown.startswith("~"):
            shown = shown[1:].rsplit(".", 1)[-1]
        if name.removeprefix("py:") in ("func", "meth"):
            shown += "()"  # Sphinx's add_function_parentheses
    return [nodes.literal(rawtext, shown) if python else nodes.inline(rawtext, shown)], []


def _parse(text: str, source: str) -> nodes.document:
    conf = _conf()
    for name, cls in (("family-table", conf.FamilyTable), ("bijection-table", conf.BijectionTable),
                      ("statistic-table", conf.StatisticTable),
                      ("family-catalogue", conf.FamilyCatalogue)):
        directives.register_directive(name, cls)
    for name in ("seealso", "versionadded", "versionchanged", "deprecated", "only"):
        directives.register_directive(name, _Contents)
    for name in set(re.findall(r"^\s*\.\. ([A-Za-z][\w:-]*)::", text, re.MULTILINE)):
        if name not in directives._directive_registry and name not in directives._directives:
            directives.register_directive(name, _Skipped)
    used = set(re.findall(r":([A-Za-z][\w:+-]*):`", text))
    for name in used | _SPHINX_ROLES:  # the registry directives' lines use ref and class
        if name not in roles._role_registry and name != "math":
            roles.register_local_role(name, _role)
    return publish_doctree(text, source_path=source,
                           settings_overrides={"report_level": 5, "halt_level": 5,
                                               "warning_stream": False})


def _math_symbols(tex: str) -> int:
    """How many symbols inline math shows, about: a command is one, braces and scripts none."""
    return len(re.sub(r"[{}^_\\\s]", "", re.sub(r"\\[A-Za-z]+", "x", tex)))


def _runs(entry: nodes.Element, header: bool) -> list[tuple[str, float] | None]:
    """An entry's text as (text, px per character) runs in order; None where a block ends."""
    out: list[tuple[str, float] | None] = []

    def walk(node: nodes.Node, px: float) -> None:
        if isinstance(node, nodes.system_message):
            msg = f"reST error in a table: {node.astext()}"
            raise AssertionError(msg)
        if isinstance(node, nodes.Text):
            out.append((str(node).replace("\x00", ""), px))  # \x00: docutils' escapes
        elif isinstance(node, nodes.literal_block):  # each line is one piece
            for line in node.astext().splitlines():
                out.extend([None, (line.replace(" ", "\u00a0"), CODE_PX)])
            out.append(None)
        elif isinstance(node, nodes.math):
            out.append(("m" * _math_symbols(node.astext()), px))
        elif isinstance(node, nodes.image):
            out.extend([None, ("\u00a0" * round(float(str(node.get("width", "0")).rstrip("px")
                                                          or 0) / TEXT_PX), TEXT_PX), None])
        else:
            inner = CODE_PX if isinstance(node, nodes.literal) else (
                BOLD_PX if isinstance(node, nodes.strong) and px == TEXT_PX else px)
            block = isinstance(node, (nodes.paragraph, nodes.list_item, nodes.line))
            if block:
                out.append(None)
            for child in node.children:
                walk(child, inner)
            if block:
                out.append(None)

    walk(entry, BOLD_PX if header else TEXT_PX)
    return out


def widest_piece(entry: nodes.Element, header: bool = False) -> tuple[float, str]:
    """The widest unbreakable piece of a table cell: (its width in px, its text)."""
    best: tuple[float, str] = (0.0, "")
    width, piece = 0.0, ""
    for run in [*_runs(entry, header), None]:
        if run is None:
            best = max(best, (width, piece))
            width, piece = 0.0, ""
            continue
        text, px = run
        for char in text:
            if char.isspace() and char != "\u00a0":
                best = max(best, (width, piece))
                width, piece = 0.0, ""
                continue
            width += px
            piece += char
            if char == "-" and px != CODE_PX:  # a break opportunity after a hyphen
                best = max(best, (width, piece))
                width, piece = 0.0, ""
    return best


def table_width(table: nodes.table) -> tuple[float, list[tuple[float, str]]]:
    """The narrowest width a browser can give ``table`` (px), and each column's widest piece.

    A cell spanning several columns is left out (its width is shared by the columns it spans).
    """
    group = next(table.findall(nodes.tgroup))
    columns: list[tuple[float, str]] = [(0.0, "")] * int(group["cols"])
    for part in group.children:
        if not isinstance(part, (nodes.thead, nodes.tbody)):
            continue
        for row in part.children:
            col = 0
            for entry in row.children:
                span = int(entry.get("morecols", 0))
                if span == 0:
                    columns[col] = max(columns[col],
                                       widest_piece(entry, isinstance(part, nodes.thead)))
                col += 1 + span
    return sum(w for w, _ in columns) + PADDING_PX * len(columns), columns


def _pages() -> list[tuple[str, str]]:
    excluded = {"sg_execution_times.rst"}  # docs/conf.py's exclude_patterns
    return [(str(p.relative_to(DOCS)), p.read_text()) for p in sorted(DOCS.rglob("*.rst"))
            if not set(p.relative_to(DOCS).parts) & set(SKIPPED) and p.name not in excluded]


def _docstrings() -> list[tuple[str, str]]:
    """The docstrings the API reference renders: each listed object's, and its members'."""
    import catalan
    import planning

    out: dict[int, tuple[str, str]] = {}
    for package, page in ((catalan, "catalan.rst"), (planning, "planning.rst")):
        text = (DOCS / "reference" / page).read_text()
        for name in re.findall(r"^   ([A-Za-z_][A-Za-z0-9_]*)\s*$", text, flags=re.MULTILINE):
            obj = getattr(package, name, None)
            members = [(name, obj)]
            if inspect.isclass(obj):
                members += [(f"{name}.{k}", v) for k, v in vars(obj).items()
                            if not k.startswith("_")]
            for label, member in members:
                doc = inspect.getdoc(member) if member is not None else None
                if doc and not isinstance(member, (int, float, str)):
                    out.setdefault(id(doc), (f"{package.__name__}.{label}", doc))
    return list(out.values())


#: A line that can start a table in reST: a simple table's rule, a grid table's border, or a
#: table directive (a docstring without one holds no table and is not parsed, to save time).
_TABLE_SYNTAX = re.compile(r"^\s*(={2,}(\s+={2,})*\s*|\+[-=+]+\+\s*|\.\. (list-|csv-)?table::.*)$",
                           re.MULTILINE)


def _tables() -> list[tuple[str, nodes.table]]:
    found = []
    docstrings = [(label, doc) for label, doc in _docstrings() if _TABLE_SYNTAX.search(doc)]
    for source, text in [*_pages(), *docstrings]:
        for k, table in enumerate(_parse(text, source).findall(nodes.table)):
            title = next(iter(table.findall(nodes.title)), None)
            first = title.astext() if title is not None else table.astext().split("\n")[0]
            found.append((f"{source} table {k + 1} ({first[:40]!r})", table))
    return found


def test_every_docs_table_fits_the_page():
    tables = _tables()
    assert len(tables) >= 60  # the pages' tables and the 44 of the families page, at least
    too_wide = []
    for where, table in tables:
        width, columns = table_width(table)
        if width > CONTENT_PX:
            pieces = ", ".join(f"{text!r} {w:.0f}" for w, text in columns)
            too_wide.append(f"{where}: {width:.0f} px > {CONTENT_PX:.0f} px; widest pieces "
                            f"(px): {pieces}")
    assert not too_wide, "\n".join(too_wide)


def test_no_docs_table_is_malformed():
    # a malformed table renders as an error box, or not at all: catalan.limits' two tables did
    # (a cell ran into the column margin) until session 4
    bad = []
    docstrings = [(label, doc) for label, doc in _docstrings() if _TABLE_SYNTAX.search(doc)]
    for source, text in [*_pages(), *docstrings]:
        bad += [f"{source}: {msg.astext()[:200]}" for msg in _parse(text, source).findall(
                nodes.system_message) if "table" in msg.astext().split("\n")[0].lower()
                and "directive path" not in msg.astext()]  # csv-table files: read by Sphinx
    assert not bad, "\n".join(bad)


def test_the_limits_tables_are_rendered_whole():
    import catalan.limits

    assert "limits" in _listed_names("catalan.rst")  # the reference renders the module's page
    tree = _parse(inspect.getdoc(catalan.limits), "catalan.limits")
    assert [m.astext() for m in tree.findall(nodes.system_message) if m["level"] >= 2] == []
    tables = list(tree.findall(nodes.table))
    assert [len(list(t.findall(nodes.row))) for t in tables] == [9, 7]  # header + operations
    assert all(len(list(row.findall(nodes.entry))) == 2 for t in tables for row in t.findall(nodes.row))


def _listed_names(page: str) -> list[str]:
    text = (DOCS / "reference" / page).read_text()
    return re.findall(r"^   ([A-Za-z_][A-Za-z0-9_]*)\s*$", text, flags=re.MULTILINE)


def _one_table(rst: str) -> nodes.table:
    return next(_parse(rst, "test").findall(nodes.table))


def test_the_measure():
    """The rule on known tables: words, code, hyphens, headers and spanning cells."""
    simple = _one_table("======  ==========\nname    what\n======  ==========\n``ab``  two words"
                        "\n======  ==========\n")
    width, columns = table_width(simple)
    assert columns == [(4 * BOLD_PX, "name"), (5 * TEXT_PX, "words")]
    assert width == 4 * BOLD_PX + 5 * TEXT_PX + 2 * PADDING_PX
    cells = _one_table(".. list-table::\n\n   * - collision-free\n     - ``reachable-taut``\n"
                       "     - :func:`~catalan.progress.stage` :math:`\\lambda_x`\n")
    assert [text for _, text in table_width(cells)[1]] == ["collision-", "reachable-taut",
                                                           "stage()"]
    assert table_width(cells)[1][1][0] == pytest.approx(14 * CODE_PX)  # code: no break at '-'
    wide = _one_table(".. list-table::\n\n   * - " + "x" * 90 + "\n")
    assert table_width(wide)[0] > CONTENT_PX
    for text in ("=====  ===\na      b\n=====  ===\n", "+---+---+\n| a | b |\n+---+---+\n",
                 ".. csv-table::\n\n   a, b\n"):
        assert _TABLE_SYNTAX.search(text) and len(list(_parse(text, "t").findall(nodes.table))) == 1
