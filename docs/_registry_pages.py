"""reST for the docs pages built from the registries at docs build time (no Sphinx imports).

``docs/conf.py``'s directives parse these lines; ``tests/test_docs_registry_pages.py`` checks
that they list exactly what :data:`catalan.FAMILIES`, :data:`catalan.BIJECTIONS`,
:data:`catalan.AUTOMORPHISMS` and :data:`catalan.STATISTICS` hold.
"""

from __future__ import annotations

import inspect

import catalan
from catalan.statistics import distribution_method

#: The sizes of the two pictures of each family, and the rank drawn at each.
PICTURES = ((3, 3), (5, 20))


def escape(value: str) -> str:
    """Plain text for reST: markup characters escaped."""
    for char in "\\*`_|":
        value = value.replace(char, "\\" + char)
    return value


def class_role(cls: type) -> str:
    """A link to a class of :mod:`catalan`'s namespace; the plain name of any other class."""
    if getattr(catalan, cls.__name__, None) is cls:
        return f":class:`~catalan.{cls.__name__}`"
    return f"``{cls.__name__}``"


def definition(cls: type) -> str:
    """The first paragraph of a family class's docstring (reST, as written), on one line."""
    doc = inspect.cleandoc(cls.__doc__ or "")
    return " ".join(doc.split("\n\n")[0].split())


def family_bijections(name: str) -> list[catalan.Bijection]:
    """The registered bijections from or to the family, in registration order."""
    return [b for b in catalan.BIJECTIONS.values() if name in (b.source, b.target)]


def family_automorphisms(name: str) -> list:
    """The registered automorphisms of the family."""
    return [a for a in catalan.AUTOMORPHISMS.values() if a.family == name]


def _method(name: str, stat: str) -> str:
    text = distribution_method(name, stat, 16)
    if text.endswith("(polynomial time)"):
        return "recurrence"
    return "packed words" if text.startswith("vectorised") else "objects"


def _list_table(header: tuple[str, ...], rows: list[tuple[str, ...]], widths: str) -> list[str]:
    lines = [".. list-table::", "   :header-rows: 1", f"   :widths: {widths}", ""]
    for row in [header, *rows]:
        lines.extend(f"   * - {row[0]}".split("\n"))  # a cell's later paragraphs indented
        for cell in row[1:]:
            lines.extend(f"     - {cell}".split("\n"))
    return [*lines, ""]


def family_section(name: str) -> list[str]:
    """One family's section: definition, pictures at sizes 3 and 5, bijections, statistics."""
    cls = catalan.FAMILIES[name]
    title = f"``{name}``: {cls.__name__}"
    lines = [f".. _family-{name}:", "", title, "-" * len(title), "", definition(cls), "",
             f"Class {class_role(cls)}; {catalan.catalan_number(5)} objects of size 5, the "
             f"first of size 3 being ``{catalan.unrank(name, 3, 0)}``.", ""]
    shown = ", ".join(f"``{catalan.unrank(name, n, r)}`` (size {n}, rank {r})" for n, r in PICTURES)
    lines += [f"Pictures: {shown}.", "", ".. plot::", "   :include-source: False", "",
              "   import matplotlib.pyplot as plt", "   import catalan",
              f"   fig, axes = plt.subplots(1, {len(PICTURES)}, figsize=(7, 2.6))",
              f"   for ax, (n, r) in zip(axes, {PICTURES!r}):",
              f"       catalan.draw(catalan.unrank({name!r}, n, r), ax=ax)",
              "   fig.tight_layout()", ""]
    rows = []
    for b in family_bijections(name):
        other = b.target if b.source == name else b.source
        way = "to" if b.source == name else "from"
        rows.append((f"``{b.name}``\n\n       {way} :ref:`{other} <family-{other}>`",
                     escape(b.convention), escape(b.reference)))
    for a in family_automorphisms(name):
        rows.append((f"``{a.name}``\n\n       automorphism (order {a.order})",
                     escape(a.convention), escape(a.reference)))
    lines += ["**Bijections**", ""]
    # three columns (the name above its other family), so that the table fits the page
    lines += _list_table(("name and family", "convention", "reference"), rows, "32 38 30")
    stats = catalan.STATISTICS.get(name, {})
    lines += ["**Statistics** (the distribution at n = 16 by a recurrence, by the packed words of "
              ":mod:`catalan.statistics.vectorised`, or object by object)", ""]
    lines += _list_table(("name", "definition", "n = 16"),
                         [(f"``{s}``", escape(stat.description), _method(name, s))
                          for s, stat in stats.items()], "18 66 16")
    return lines


def families_page() -> list[str]:
    """Every registered family's section, in registration order."""
    lines: list[str] = []
    for name in catalan.FAMILIES:
        lines += family_section(name)
    return lines


def statistics_table() -> list[str]:
    """Every registered statistic: family, name, definition and the method at n = 16."""
    rows = [(f":ref:`{fam} <family-{fam}>`", f"``{s}``", escape(stat.description), _method(fam, s))
            for fam, table in catalan.STATISTICS.items() for s, stat in table.items()]
    return _list_table(("family", "statistic", "definition", "n = 16"), rows, "18 18 50 14")
