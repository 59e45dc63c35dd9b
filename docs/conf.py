"""Sphinx configuration: numpydoc docstrings, autosummary reference, sphinx-gallery examples."""

from __future__ import annotations

import os
import socket
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MPLBACKEND", "Agg")

import catalan  # noqa: E402

project = "catalan-paths"
author = "the catalan-paths developers"
copyright = "2026, the catalan-paths developers"
release = version = catalan.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",  # MathJax bundled from PyPI: the math renders offline
    "sphinx.ext.viewcode",
    "numpydoc",
    "matplotlib.sphinxext.plot_directive",
    "sphinx_gallery.gen_gallery",
]

autosummary_generate = True
autodoc_default_options = {"members": True, "inherited-members": False}
autodoc_typehints = "none"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_validation_checks: set[str] = set()

plot_include_source = True
plot_html_show_source_link = False
plot_html_show_formats = False
plot_formats = [("png", 90)]

templates_path = ["_templates"]
exclude_patterns = ["_build", "generated/*.examples", "**/sg_execution_times.rst"]
html_theme = "pydata_sphinx_theme"
html_title = f"catalan-paths {release}"
html_static_path: list[str] = []
html_theme_options = {"navigation_depth": 2, "show_toc_level": 2}


def _online(host: str = "docs.python.org") -> bool:
    """Intersphinx needs the network; the build must still pass (without links) offline."""
    if os.environ.get("CATALAN_DOCS_OFFLINE"):
        return False
    try:
        socket.create_connection((host, 443), timeout=3).close()
    except OSError:
        return False
    return True


intersphinx_mapping = (
    {
        "python": ("https://docs.python.org/3", None),
        "numpy": ("https://numpy.org/doc/stable", None),
        "scipy": ("https://docs.scipy.org/doc/scipy", None),
        "networkx": ("https://networkx.org/documentation/stable", None),
        "matplotlib": ("https://matplotlib.org/stable", None),
    }
    if _online()
    else {}
)

_example_dirs = sorted(p for p in (ROOT / "examples").iterdir() if p.is_dir() and any(p.glob("plot_*.py")))
sphinx_gallery_conf = {
    "examples_dirs": [str(p) for p in _example_dirs],
    "gallery_dirs": [f"auto_examples/{p.name}" for p in _example_dirs],
    "filename_pattern": r"/plot_",
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "abort_on_example_error": True,
    "show_memory": False,
    # the gallery page's thumbnails (minigallery of example files); no per-object back-references
    "backreferences_dir": "generated/backreferences",
    "doc_module": (),
}


# -- tables derived from the registries -------------------------------------------------------
# The pages list the families and the bijections with directives that read catalan's registries
# when the site is built, so a registered addition appears without editing a page.

import re  # noqa: E402

from docutils import nodes  # noqa: E402
from docutils.parsers.rst import Directive  # noqa: E402
from docutils.statemachine import StringList  # noqa: E402
from sphinx.util.nodes import nested_parse_with_titles  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _registry_pages import class_role, escape, families_page, statistics_table  # noqa: E402


class _RegistryTable(Directive):
    """A ``list-table`` whose rows come from a registry (subclasses give the rows)."""

    header: tuple[str, ...] = ()
    widths = ""

    def rows(self) -> list[tuple[str, ...]]:
        raise NotImplementedError

    def run(self) -> list[nodes.Node]:
        lines = [".. list-table::", "   :header-rows: 1"]
        if self.widths:
            lines.append(f"   :widths: {self.widths}")
        lines.append("")
        for row in [self.header, *self.rows()]:
            lines.append(f"   * - {row[0]}")
            lines.extend(f"     - {cell}" for cell in row[1:])
        lines = [part for line in lines for part in line.split("\n")]  # a cell may hold paragraphs
        container = nodes.container()
        self.state.nested_parse(StringList(lines, source="registry"), self.content_offset,
                                container)
        return container.children


def _first_sentence(doc: str | None) -> str:
    """The first sentence of a docstring's first paragraph (its lines joined), or the paragraph
    when no full stop ends a sentence there or the cut would split a ``literal``."""
    paragraph = " ".join((doc or "").strip().split("\n\n")[0].split())
    match = re.match(r"(.+?\.)(?=\s|$)", paragraph)
    if match is None or match.group(1).count("``") % 2:
        return paragraph
    return match.group(1)


class FamilyTable(_RegistryTable):
    """``.. family-table::``: every registered family (:data:`catalan.FAMILIES`), in order.

    Three columns, so that the table fits the page: the registry name above the class (two
    lines of one cell), the first sentence of the class's docstring, an object's text form.
    """

    header = ("name / class", "what it is", "text form (n = 3, rank 3)")
    widths = "28 56 16"

    def rows(self) -> list[tuple[str, ...]]:
        return [(f"``{name}``\n\n       {class_role(cls)}", _first_sentence(cls.__doc__),
                 f"``{catalan.unrank(name, 3, 3)}``")
                for name, cls in catalan.FAMILIES.items()]


class BijectionTable(_RegistryTable):
    """``.. bijection-table::``: every registered bijection (:data:`catalan.BIJECTIONS`).

    Three columns, so that the table fits the page (tests/test_docs_tables.py): the name above
    its families and whether it is a default map, with its cost, in one cell; the convention;
    the reference.
    """

    header = ("name, families (forward), default and cost", "convention", "reference")
    widths = "34 36 30"

    def rows(self) -> list[tuple[str, ...]]:
        return [(f"``{b.name}``\n\n       ``{b.source}`` → ``{b.target}``\n\n       "
                 f"{'default' if b.default else 'not default'}, cost {b.cost:g}",
                 escape(b.convention), escape(b.reference))
                for b in catalan.BIJECTIONS.values()]


class _RegistryLines(Directive):
    """Lines of reST made from the registries (:mod:`_registry_pages`), sections allowed."""

    def lines(self) -> list[str]:
        raise NotImplementedError

    def run(self) -> list[nodes.Node]:
        container = nodes.container()
        nested_parse_with_titles(self.state, StringList(self.lines(), source="registry"),
                                 container)
        return container.children


class FamilyCatalogue(_RegistryLines):
    """``.. family-catalogue::``: a section per registered family (definition, pictures,
    bijections, statistics)."""

    def lines(self) -> list[str]:
        return families_page()


class StatisticTable(_RegistryLines):
    """``.. statistic-table::``: every registered statistic (:data:`catalan.STATISTICS`)."""

    def lines(self) -> list[str]:
        return statistics_table()


def setup(app: object) -> None:
    app.add_directive("family-catalogue", FamilyCatalogue)  # type: ignore[attr-defined]
    app.add_directive("statistic-table", StatisticTable)  # type: ignore[attr-defined]
    app.add_directive("family-table", FamilyTable)  # type: ignore[attr-defined]
    app.add_directive("bijection-table", BijectionTable)  # type: ignore[attr-defined]
