"""The drawing work estimate counts, before any artist is made, what the drawers make (issue 23).

The estimate (:mod:`catalan.display.drawing_work`) weighs the elements a family's drawer makes:
these tests hold its census at or above the artists, texts, markers and vertices of real
drawings, for every family, at small sizes exhaustively and at larger ones on random and extreme
objects, on a new figure and on a user's axes; and check the refusals at the limit's boundary.
The CPU time each weight bounds is measured in ``benchmarks/bench_work_limits.py``.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import pytest
from matplotlib.figure import Figure

import catalan
from catalan.display.drawing import check_drawing, draw, figure_size, register_drawer, render
from catalan.display.drawing_work import (
    ELEMENT_WORK,
    IMPORT_WORK,
    census,
    drawing_work,
    element_work,
    new_axes_box,
)

FAMILIES = list(catalan.FAMILIES)


def _drawn(obj: catalan.CatalanObject, size: tuple[float, float] | None = None):
    """The counts of a real drawing on a new figure (of ``size`` inches), and the axes' box."""
    fig = Figure(figsize=size or figure_size(obj))
    ax = fig.add_subplot()
    pos = ax.get_position()
    width, height = fig.get_size_inches()
    box = (pos.width * width, pos.height * height)
    draw(obj, ax=ax, title=True)
    marks = sum(len(line.get_xdata()) for line in ax.lines
                if line.get_marker() not in ("", "None", None, " "))
    vertices = sum(len(line.get_xdata()) for line in ax.lines)
    segments = sum(len(c.get_segments()) for c in ax.collections if hasattr(c, "get_segments"))
    counts = {"artists": len(ax.lines) + len(ax.collections), "patches": len(ax.patches),
              "texts": len(ax.texts) + 1, "marks": marks + segments, "points": vertices - marks}
    return counts, box


def _assert_bounded(obj: catalan.CatalanObject, size: tuple[float, float] | None = None) -> None:
    counts, box = _drawn(obj, size)
    c = census(obj, box)
    assert c.artists >= counts["artists"], (obj, c, counts)
    assert c.patches >= counts["patches"], (obj, c, counts)
    assert c.texts >= counts["texts"], (obj, c, counts)
    # a vertex drawn with a marker is counted as one, and costs more: the two together bound it
    assert c.marks >= counts["marks"], (obj, c, counts)
    assert c.marks + c.points >= counts["marks"] + counts["points"], (obj, c, counts)
    # and the census is tight: an empty object's label counted as its artists, at most
    assert c.artists <= counts["artists"] + 2 and c.texts <= counts["texts"] + 1, (obj, c, counts)
    assert c.patches == counts["patches"], (obj, c, counts)


@pytest.mark.parametrize("family", FAMILIES)
def test_the_census_bounds_every_small_drawing(family: str) -> None:
    for n in range(3):
        for obj in catalan.iterate(family, n):
            _assert_bounded(obj)


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("n", [24])
def test_the_census_bounds_random_and_extreme_drawings(family: str, n: int) -> None:
    cls = catalan.family_class(family)
    tall = catalan.convert(catalan.DyckPath((1,) * n + (0,) * n), cls)
    flat = catalan.convert(catalan.DyckPath((1, 0) * n), cls)
    for obj in (catalan.sample(family, n, rng=n), tall, flat):
        _assert_bounded(obj)


@pytest.mark.parametrize("family", ["parentheses", "young_tableau", "triangulation",
                                    "noncrossing_matching", "noncrossing_partition", "dyck_path"])
@pytest.mark.parametrize("size", [(3.0, 2.0), (40.0, 30.0)])
def test_the_census_follows_a_users_axes(family: str, size: tuple[float, float]) -> None:
    # the labels appear or not with the room on the axes: a big user figure shows more of them
    for n in (12, 40):
        _assert_bounded(catalan.sample(family, n, rng=3), size)


def test_a_tall_path_counts_its_grid_lines_and_a_polyomino_its_cells() -> None:
    n = 300
    box = new_axes_box((24.0, 12.0))
    tall, flat = catalan.DyckPath((1,) * n + (0,) * n), catalan.DyckPath((1, 0) * n)
    assert census(tall, box).artists == n + 2 and census(flat, box).artists == 3
    for path in (tall, flat, catalan.sample("dyck_path", n, rng=2)):
        poly = catalan.convert(path, catalan.ParallelogramPolyomino)
        assert census(poly, box).patches == poly.area


def test_the_dearest_format_bounds_each_and_dpi_scales_png() -> None:
    dearest = element_work()
    for fmt in ELEMENT_WORK:
        for key, weight in element_work(fmt).items():
            assert dearest[key] >= weight > 0
    assert element_work("png", 300)["patch"] == 3 * element_work("png")["patch"]
    tree = catalan.sample("binary_tree", 2000, rng=1)
    box = new_axes_box(figure_size(tree))
    assert drawing_work(tree, box) >= max(drawing_work(tree, box, fmt) for fmt in ELEMENT_WORK)


def test_a_drawing_is_refused_one_unit_under_its_estimate_and_admitted_at_it() -> None:
    import matplotlib.backends.backend_svg  # no first-use terms in the estimate
    import matplotlib.pyplot  # noqa: F401

    obj = catalan.sample("young_tableau", 30, rng=1)
    units = drawing_work(obj, new_axes_box(figure_size(obj)), "svg")
    assert units < IMPORT_WORK
    old = catalan.set_work_limit(units)
    try:
        assert catalan.to_svg(obj).lstrip().startswith("<?xml")
        catalan.set_work_limit(units - 1)
        with pytest.raises(catalan.TooMuchWork, match=r"drawing an object of size 30 .*set_work_limit"):
            catalan.to_svg(obj)
    finally:
        catalan.set_work_limit(old)


def test_the_default_limit_admits_big_trees_and_refuses_tall_paths_at_once() -> None:
    import time

    tree = catalan.sample("binary_tree", 25_000, rng=1)
    check_drawing(tree, None, "png")  # 1.9 s of CPU measured: admitted now (it was refused)
    tall = catalan.DyckPath((1,) * 20_000 + (0,) * 20_000)
    start = time.process_time()
    with pytest.raises(catalan.TooMuchWork, match="20,002 line"):
        render(tall, "png")
    assert time.process_time() - start < 1.0


def test_a_users_drawer_is_estimated_per_size_unit() -> None:
    class Mine(catalan.DyckPath):
        pass

    @register_drawer(Mine)
    def _mine(obj, ax, style):
        ax.plot([0, 1], [0, 1])

    obj = Mine((1, 0) * 10)
    assert draw(obj) is not None
    old = catalan.set_work_limit(catalan.limits.display_work(10) - 1)
    try:
        with pytest.raises(catalan.TooMuchWork, match="drawing of an object of size 10"):
            draw(obj)
    finally:
        catalan.set_work_limit(old)
