"""The docs pages built from the registries list exactly what the registries hold (issue 22).

``docs/families.rst`` ("The families") and the statistics table of the statistics tutorial are
made at docs build time by ``docs/_registry_pages.py``; the README's family table and statistic
count are Markdown and checked here against the registry too.
"""

import importlib.util
import re
from functools import cache
from pathlib import Path

import catalan

ROOT = Path(__file__).resolve().parent.parent


@cache
def _pages():
    """docs/_registry_pages.py, loaded once (its pages are made from the registries, which the
    tests of this module leave alone)."""
    spec = importlib.util.spec_from_file_location("_registry_pages", ROOT / "docs" / "_registry_pages.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _sections(lines: list[str]) -> dict[str, list[str]]:
    """Family name -> the lines of its section."""
    out: dict[str, list[str]] = {}
    name = None
    for line in lines:
        m = re.match(r"^\.\. _family-([a-z0-9_]+):$", line)
        if m:
            name = m.group(1)
            out[name] = []
        elif name is not None:
            out[name].append(line)
    return out


def test_the_families_page_has_a_section_per_family_in_order():
    sections = _sections(_pages().families_page())
    assert list(sections) == list(catalan.FAMILIES)
    for name, cls in catalan.FAMILIES.items():
        text = "\n".join(sections[name])
        assert f"``{name}``: {cls.__name__}" in text
        first = " ".join(cls.__doc__.strip().split("\n\n")[0].split())
        assert first in text, name


def test_each_section_lists_the_family_bijections_automorphisms_and_statistics():
    sections = _sections(_pages().families_page())
    for name in catalan.FAMILIES:
        text = sections[name]
        table_names = re.findall(r"^   \* - ``([A-Za-z0-9_]+)``$", "\n".join(text), flags=re.MULTILINE)
        maps = [b.name for b in catalan.BIJECTIONS.values() if name in (b.source, b.target)]
        maps += [a.name for a in catalan.AUTOMORPHISMS.values() if a.family == name]
        stats = list(catalan.STATISTICS.get(name, {}))
        assert table_names == maps + stats, name
        for b in catalan.BIJECTIONS.values():
            if name in (b.source, b.target):
                assert any(_pages().escape(b.reference) in line for line in text), b.name


def test_each_section_draws_sizes_3_and_5():
    pages = _pages()
    assert [n for n, _ in pages.PICTURES] == [3, 5]
    for name, lines in _sections(pages.families_page()).items():
        text = "\n".join(lines)
        assert ".. plot::" in text and f"catalan.unrank({name!r}, n, r)" in text
        for n, r in pages.PICTURES:
            assert f"``{catalan.unrank(name, n, r)}`` (size {n}, rank {r})" in text


def test_the_statistics_table_is_the_registry():
    lines = _pages().statistics_table()
    rows = re.findall(r"^   \* - :ref:`([a-z0-9_]+) <family-\1>`\n     - ``([a-z0-9_]+)``$",
                      "\n".join(lines), flags=re.MULTILINE)
    assert rows == [(fam, s) for fam, table in catalan.STATISTICS.items() for s in table]


def test_the_pages_use_the_directives():
    assert ".. family-catalogue::" in (ROOT / "docs" / "families.rst").read_text()
    assert ".. statistic-table::" in (ROOT / "docs" / "tutorials" / "statistics.rst").read_text()
    assert re.search(r"^   families$", (ROOT / "docs" / "index.rst").read_text(), flags=re.MULTILINE)


def test_readme_counts_are_the_registry():
    readme = (ROOT / "README.md").read_text()
    total = sum(len(t) for t in catalan.STATISTICS.values())
    assert re.search(rf"\b{total} statistics over the", readme), "README's statistic count"
    assert f"The {len(catalan.BIJECTIONS)} named bijections" in readme, "README's bijection count"
