"""The work estimate of a matplotlib drawing, counted from the object before any artist is made.

A drawing's CPU time is matplotlib's: making and rendering its artists. What one element costs
differs by two orders of magnitude (a line across the figure or a patch about 1-2 ms rendered,
a marker or a segment of a collection about 0.1 ms, a vertex of a line a few microseconds), and
what a family draws differs as much (a tree of size n is one collection of n segments and n
markers; the tallest Dyck path of size n has n + 1 grid lines; a parallelogram polyomino has one
patch per cell, up to about n**2 / 4). So :func:`census` counts, from the object and the size of
the axes in inches, the elements the package's drawer for its family makes, with the same
formulas the drawer uses to decide whether its labels are legible; :func:`drawing_work` weighs
them with :data:`ELEMENT_WORK`. A census is an upper bound of what the drawer makes (tested
against the artists of real drawings of every family), and the weights are upper bounds of the
CPU time of making and rendering each element once, as SVG, as PNG at 100 dpi or as PDF,
whichever is dearest (``benchmarks/bench_work_limits.py`` prints each estimate against the CPU
time it bounds).

Nothing here imports matplotlib except :func:`new_axes_box`, which reads its figure layout.

>>> import catalan
>>> census(catalan.DyckPath.parse("110100"), (3.1, 3.08))
Census(artists=4, patches=0, texts=1, marks=7, points=6)
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Any

from catalan import families as fam
from catalan.display.layout import PICTURED_AS

__all__ = ["BACKEND_WORK", "ELEMENT_WORK", "IMPORT_WORK", "PIXEL_WORK", "Census", "census",
           "drawing_work", "element_work", "new_axes_box"]

#: Work units (about a nanosecond of CPU each) of one element of a drawing, made and rendered
#: once, by format: a figure (its axes, title and saving), a line or a collection, a patch (an
#: arc, a polygon, a box), a text, a marker or a segment of a collection, a vertex of a line
#: without markers. Calibrated from the CPU time of ``Figure`` + :func:`~catalan.draw` +
#: ``savefig`` of one family per drawer, random, tallest and flattest, at n = 10 to 1,000
#: (trees to 25,000), on a shared machine at load 4-9, where CPU times run up to twice the idle
#: ones: a line measured up to 1.6 ms, an arc 3.7 ms, a label placed by offset 6 ms, a tree's
#: node (a marker and a segment) 0.23 ms as SVG and 0.05 ms as PNG past its figure's fixed
#: cost. Each weight is 1.1-1.5x the dearest measured (``benchmarks/bench_work_limits.py``).
ELEMENT_WORK: dict[str, dict[str, int]] = {
    "svg": {"figure": 8 * 10**7, "line": 2_000_000, "patch": 4_500_000, "text": 7_000_000,
            "mark": 180_000, "point": 20_000},
    "png": {"figure": 8 * 10**7, "line": 2_000_000, "patch": 4_500_000, "text": 7_000_000,
            "mark": 60_000, "point": 20_000},
    "pdf": {"figure": 8 * 10**7, "line": 2_500_000, "patch": 4_500_000, "text": 7_000_000,
            "mark": 120_000, "point": 20_000},
}
#: Work units a pixel of a PNG costs (clearing, compositing, compressing): about 0.15 s of CPU
#: for the 2400 x 1200 pixels of a 24 x 12 inch figure at 100 dpi.
PIXEL_WORK = 60
#: The first drawing of a process imports matplotlib (about 0.5 s of CPU): added while
#: ``matplotlib.pyplot`` is not yet imported.
IMPORT_WORK = 10**9
#: The first file of a format imports its backend (the PDF one about 0.2 s, with its fonts):
#: added while the backend is not yet imported.
BACKEND_WORK = 3 * 10**8
_BACKENDS = {"svg": "matplotlib.backends.backend_svg", "png": "matplotlib.backends.backend_agg",
             "pdf": "matplotlib.backends.backend_pdf"}


@dataclass(frozen=True, slots=True)
class Census:
    """The elements a drawing makes: lines and collections, patches (arcs, polygons, boxes),
    texts (the title included), markers and segments of collections, vertices of lines without
    markers."""

    artists: int = 0
    patches: int = 0
    texts: int = 0
    marks: int = 0
    points: int = 0


def new_axes_box(size: tuple[float, float]) -> tuple[float, float]:
    """The width and height in inches of the axes of a new figure of ``size`` inches (one subplot,
    matplotlib's ``figure.subplot.*`` layout)."""
    from matplotlib import rcParams

    return (size[0] * (rcParams["figure.subplot.right"] - rcParams["figure.subplot.left"]),
            size[1] * (rcParams["figure.subplot.top"] - rcParams["figure.subplot.bottom"]))


def _figure_of(box: tuple[float, float]) -> tuple[float, float]:
    """The size in inches of the new figure whose one subplot is ``box`` inches."""
    from matplotlib import rcParams

    return (box[0] / (rcParams["figure.subplot.right"] - rcParams["figure.subplot.left"]),
            box[1] / (rcParams["figure.subplot.top"] - rcParams["figure.subplot.bottom"]))


def _unit(box: tuple[float, float], xspan: float, yspan: float) -> float:
    """Points one data unit spans on axes of ``box`` inches showing ``xspan`` x ``yspan`` (as the
    drawing's ``_points_per_unit``)."""
    return min(box[0] * 72 / max(xspan, 1e-9), box[1] * 72 / max(yspan, 1e-9))


_LEGIBLE = 2.99  # the drawers write labels of at least 3 points (a hair under: float rounding)


def _mountain(steps: tuple[int, ...], box: tuple[float, float]) -> Census:
    height = top = 0
    for s in steps:
        height += 1 if s else -1
        top = max(top, height)
    length = len(steps) + 1
    marked = min(4 if length > 1 else 8, 0.7 * _unit(box, length, top + 1)) >= 0.99
    return Census(artists=top + 2, texts=1, marks=length if marked else 0,
                  points=2 * (top + 1) + (0 if marked else length))


def _parentheses(obj: fam.Parentheses, box: tuple[float, float]) -> Census:
    width = max(len(obj.text), 1)
    font = min(10.0, 1.2 * _unit(box, width + 0.4, width / 2 + 1.1))
    return Census(patches=obj.size, texts=1 + (len(obj.text) if font >= _LEGIBLE else 0))


def _grid_path(n: int, box: tuple[float, float]) -> Census:
    marked = min(4.0, 0.7 * _unit(box, n + 0.6, n + 0.6)) >= 0.99
    points = 2 * n + 1
    return Census(artists=2 * (n + 1) + 2, texts=1, marks=points if marked else 0,
                  points=4 * (n + 1) + 2 + (0 if marked else points))


def _tree(obj: Any, box: tuple[float, float]) -> Census:
    nodes = 2 * obj.size + 1 if isinstance(obj, fam.SegnerBracketing) else obj.size + 1
    return Census(artists=2, texts=2, marks=2 * nodes)


def _triangulation(obj: fam.Triangulation, box: tuple[float, float]) -> Census:
    m = obj.size + 2
    font = min(8.0, 0.5 * 2 * math.sin(math.pi / m) * _unit(box, 2.6, 2.6))
    diagonals = len(obj.diagonals)
    return Census(artists=1 + diagonals, texts=1 + (m if font >= _LEGIBLE else 0),
                  points=m + 1 + 2 * diagonals)


def _partition(obj: Any, box: tuple[float, float]) -> Census:
    n = obj.size
    font = min(8.0, 0.5 * 2 * math.sin(math.pi / max(n, 2)) * _unit(box, 2.6, 2.6))
    polygons = sum(1 for block in obj.blocks if len(block) >= 3)
    segments = sum(1 for block in obj.blocks if len(block) == 2)
    return Census(artists=2 + segments, patches=polygons, texts=1 + (n if font >= _LEGIBLE else 0),
                  marks=n,
                  points=101 + sum(len(block) for block in obj.blocks))


def _matching(obj: Any, box: tuple[float, float]) -> Census:
    m = 2 * obj.size
    unit = _unit(box, m + 0.4, max(m, 2) / 2 + 1.3)
    marked = min(4.5, 0.7 * unit) >= 0.99
    return Census(artists=1, patches=obj.size,
                  texts=2 + (m if min(8.0, 0.8 * unit) >= _LEGIBLE else 0),
                  marks=m if marked else 0)


def _permutation(obj: Any, box: tuple[float, float]) -> Census:
    n = obj.size
    grid = 2 * n if n <= 200 else 0
    return Census(artists=grid + 1, texts=2, marks=n, points=2 * grid)


def _young_tableau(obj: fam.YoungTableau, box: tuple[float, float]) -> Census:
    cells = 2 * obj.size
    font = min(9.0, 0.4 * _unit(box, max(obj.size, 1) + 0.4, 2.4))
    return Census(patches=cells, texts=2 + (cells if font >= _LEGIBLE else 0))


def _polyomino(obj: fam.ParallelogramPolyomino, box: tuple[float, float]) -> Census:
    return Census(patches=sum(top - bottom + 1 for bottom, top in obj.columns), texts=2)


_CENSUS = {
    fam.DyckPath: lambda obj, box: _mountain(obj.steps, box),
    fam.Parentheses: _parentheses,
    fam.LatticePath: lambda obj, box: _grid_path(obj.size, box),
    fam.LukasiewiczWord: lambda obj, box: _grid_path(obj.size, box),
    fam.AreaSequence: lambda obj, box: _grid_path(obj.size, box),
    fam.OrderedTree: _tree,
    fam.BinaryTree: _tree,
    fam.Triangulation: _triangulation,
    fam.NoncrossingPartition: _partition,
    fam.NoncrossingMatching: _matching,
    fam.AvoidingPermutation: _permutation,
    fam.YoungTableau: _young_tableau,
    fam.ParallelogramPolyomino: _polyomino,
}


def census(obj: fam.CatalanObject, box: tuple[float, float]) -> Census:
    """The elements the package's drawing of ``obj`` makes on axes of ``box`` inches: an upper
    bound, counted in O(n) from the object (a family without a drawing of its own is drawn as the
    mountain of its Dyck word, and counted so)."""
    cls = type(obj)
    count = _CENSUS.get(cls) or _CENSUS.get(PICTURED_AS.get(cls, cls))
    if count is None:
        return _mountain(obj._dyck_word(), box)
    return count(obj, box)


def element_work(fmt: str | None = None, dpi: float = 100) -> dict[str, float]:
    """The work units of each element rendered as ``fmt`` (``None``: the dearest format). A PNG
    above 100 dpi costs ``dpi / 100`` times as much an element (its strokes are that much
    longer) and ``(dpi / 100) ** 2`` a text (its glyphs' area)."""
    if fmt is None:
        weights = {k: max(ELEMENT_WORK[f][k] for f in ELEMENT_WORK) for k in ELEMENT_WORK["svg"]}
    else:
        weights = dict(ELEMENT_WORK.get(fmt, ELEMENT_WORK["pdf"]))
    if fmt in (None, "png") and dpi > 100:
        scale = dpi / 100
        weights = {k: v * (scale * scale if k == "text" else scale if k != "figure" else 1)
                   for k, v in weights.items()}
    return weights


def drawing_work(obj: fam.CatalanObject, box: tuple[float, float], fmt: str | None = None,
                 dpi: float = 100, figure: tuple[float, float] | None = None, *,
                 counted: Census | None = None) -> int:
    """Work units of drawing ``obj`` with the package's drawer on axes of ``box`` inches, in a
    figure of ``figure`` inches (``None``: the new figure whose subplot these axes are), and
    rendering it once as ``fmt`` (``None``: the dearest format). ``counted`` is
    ``census(obj, box)`` when the caller has it already.

    :func:`census` weighed by :func:`element_work`, plus :data:`PIXEL_WORK` a pixel of a PNG
    (at ``dpi``; 100 for ``None``), :data:`IMPORT_WORK` while matplotlib is not imported and
    :data:`BACKEND_WORK` while the format's backend is not.

    >>> import catalan, matplotlib.pyplot, matplotlib.backends.backend_agg
    >>> tree = catalan.sample("binary_tree", 25_000, rng=1)
    >>> round(drawing_work(tree, (18.6, 9.24), "png") / 1e9, 1)  # seconds of CPU, about
    3.3
    """
    c = census(obj, box) if counted is None else counted
    w = element_work(fmt, dpi)
    work = (w["figure"] + w["line"] * c.artists + w["patch"] * c.patches + w["text"] * c.texts
            + w["mark"] * c.marks + w["point"] * c.points)
    if fmt in (None, "png"):
        width, height = figure or _figure_of(box)
        work += PIXEL_WORK * (width * dpi + 2) * (height * dpi + 2)
    if "matplotlib.pyplot" not in sys.modules:
        work += IMPORT_WORK
    if any(_BACKENDS[f] not in sys.modules for f in ([fmt] if fmt in _BACKENDS else _BACKENDS)):
        work += BACKEND_WORK
    return int(work)
