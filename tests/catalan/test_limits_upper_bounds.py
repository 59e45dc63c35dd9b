"""Issue 23, item 2: the guarded estimates are upper bounds; O(n) statistics stay O(n)."""

from __future__ import annotations

import importlib
import re
import time
import tracemalloc

import pytest

import catalan
from catalan.limits import set_memory_limit
from catalan.numbers import catalan_number_bytes
from catalan.statistics.partitions import matching_depth, matching_nestings

art_module = importlib.import_module("catalan.display.ascii_art")  # the package re-exports the function


@pytest.fixture
def limit():
    """Set a small memory limit for the test; restore the old one afterwards."""
    old = catalan.limits.get_memory_limit()
    yield lambda nbytes: set_memory_limit(nbytes)
    set_memory_limit(old)


def _peak(func, *args):
    tracemalloc.start()
    try:
        func(*args)
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def _largest_admitted(estimate, budget: int, low: int, high: int) -> int:
    while low < high:
        mid = (low + high + 1) // 2
        low, high = (mid, high) if estimate(mid) <= budget else (low, mid - 1)
    return low


def test_count_estimate_bounds_the_peak_memory(limit) -> None:
    budget = 24 * 2**20
    limit(budget)
    n = _largest_admitted(catalan_number_bytes, budget, 2001, 10**8)
    assert _peak(catalan.count, "dyck_path", n) <= budget
    with pytest.raises(catalan.TooLarge, match="Catalan number"):
        catalan.count("dyck_path", n + 1000)


def test_issue_23_count_at_a_billion_is_refused_up_front() -> None:
    with pytest.raises(catalan.TooLarge, match="1,000,000,000"):
        catalan.count("dyck_path", 10**9)


@pytest.mark.parametrize(("family", "text_of"), [
    ("dyck_path", lambda n: "1" * n + "0" * n),
    ("lattice_path", lambda n: "N" * n + "E" * n),
    ("avoiding_permutation", lambda n: " ".join(map(str, range(n, 0, -1)))),
])
def test_ascii_art_estimate_bounds_the_peak_memory(limit, family: str, text_of) -> None:
    budget = 16 * 2**20
    limit(budget)
    sizes = {"dyck_path": lambda n: (n, 2 * n), "lattice_path": lambda n: (n + 1, 2 * n + 1),
             "avoiding_permutation": lambda n: (n, 2 * n)}[family]
    n = _largest_admitted(lambda n: art_module.art_bytes(*sizes(n)), budget, 1, 10**5)
    obj = catalan.parse(family, text_of(n))
    assert _peak(catalan.ascii_art, obj) <= budget
    with pytest.raises(catalan.TooLarge, match="ASCII art"):
        catalan.ascii_art(catalan.parse(family, text_of(2 * n)))


def test_issue_23_ascii_art_of_a_deep_tree_is_refused_before_it_is_built() -> None:
    deep = catalan.BinaryTree.from_code((1,) * 10**4 + (0,) * (10**4 + 1))
    with pytest.raises(catalan.TooLarge, match="ASCII art of a tree"):
        catalan.ascii_art(deep)
    with pytest.raises(catalan.TooLarge, match="ASCII art"):
        catalan.ascii_art(catalan.DyckPath((1,) * 10**4 + (0,) * 10**4))


def _brute_force_levels(blocks):
    """Each block of two or more elements at one more than the highest block nested in its span."""
    big = [b for b in blocks if len(b) > 1]
    level = {}
    for b in sorted(big, key=lambda b: b[-1] - b[0]):  # a nested span is shorter
        level[b] = 1 + max((level[c] for c in level if b[0] < c[0] and c[-1] < b[-1]), default=0)
    return level


def _read_blocks_art(art: str, m: int) -> dict:
    """Read a block picture back: ``{block: level}`` from its bars (``+`` at each element, ``-``
    between), after checking the label line and that every other mark is a stroke ``|`` in an
    element's column that runs from its bar down to the labels."""
    rows = art.split("\n")
    width = len(str(m)) + 1
    element_at = {(k - 1) * width: k for k in range(1, m + 1)}
    assert rows[-1] == "".join(str(k).ljust(width) for k in range(1, m + 1)).rstrip()
    top = len(rows) - 1
    grid = [row.ljust(m * width) for row in rows]
    found = {}
    for r, row in enumerate(grid[:-1]):
        for bar in re.finditer(r"\+[-+]*\+", row):
            block = tuple(element_at[bar.start() + i] for i, ch in enumerate(bar.group()) if ch == "+")
            found[block] = top - r
            for x in block:  # the strokes below the bar reach the labels
                assert all(grid[q][(x - 1) * width] in "|+-" for q in range(r + 1, top))
        rest = re.sub(r"\+[-+]*\+", lambda bar: " " * len(bar.group()), row)
        assert all(ch == " " or (ch == "|" and c in element_at) for c, ch in enumerate(rest))
    return found


@pytest.mark.parametrize("n", range(9))
def test_the_linear_block_levels_draw_the_brute_force_levels(n: int) -> None:
    for obj, blocks, m in [*((p, p.blocks, n) for p in catalan.iterate("noncrossing_partition", n)),
                           *((a, a.arcs, 2 * a.size)
                             for a in catalan.iterate("noncrossing_matching", min(n, 6)))]:
        art = catalan.ascii_art(obj)
        if m == 0:
            assert art == "."
        else:
            assert _read_blocks_art(art, m) == _brute_force_levels(blocks)


def test_issue_23_matching_statistics_are_linear_at_size_1e5() -> None:
    n = 10**5
    nested = catalan.NoncrossingMatching([(i, 2 * n + 1 - i) for i in range(1, n + 1)])
    assert matching_depth(nested) == n
    assert matching_nestings(nested) == n * (n - 1) // 2
    flat = catalan.NoncrossingMatching([(2 * i - 1, 2 * i) for i in range(1, n + 1)])
    assert matching_depth(flat) == 1 and matching_nestings(flat) == 0
    art = catalan.ascii_art(catalan.NoncrossingMatching([(2 * i - 1, 2 * i) for i in range(1, 2001)]))
    assert art.count("+") == 4000


# -- session 2: the per-object and binomial estimates are upper bounds too ----------------------
@pytest.mark.parametrize("family", sorted(catalan.FAMILIES))
def test_object_estimate_bounds_the_peak_of_building_one(family: str) -> None:
    from catalan.limits import TABLE_BYTES, object_bytes

    catalan.unrank(family, 3, 0)  # the family's caches, counted once by TABLE_BYTES
    for n in (0, 1, 7, 150, 3000):
        total = catalan.count(family, n)
        for index in (0, total // 3, total - 1):
            assert _peak(catalan.unrank, family, n, index) <= object_bytes(n) + TABLE_BYTES


@pytest.mark.parametrize("family", ["triangulation", "noncrossing_matching", "young_tableau",
                                    "dyck_path"])
def test_object_estimate_bounds_the_peak_of_a_sample(family: str) -> None:
    from catalan.limits import TABLE_BYTES, object_bytes

    n, k = 400, 50
    assert _peak(lambda: catalan.sample(family, n, rng=0, size=k)) <= k * object_bytes(n) + TABLE_BYTES


@pytest.mark.parametrize(("func", "n", "k"), [
    (catalan.ballot_number, 40_000, 20_000), (catalan.ballot_number, 40_000, 9),
    (catalan.narayana_number, 40_000, 20_000), (catalan.narayana_number, 40_000, 3),
    (catalan.ballot_number, 3000, 3000),
])
def test_binomial_estimate_bounds_the_peak(limit, func, n: int, k: int) -> None:
    from catalan.numbers import ballot_number_bytes, narayana_number_bytes

    need = (ballot_number_bytes if func is catalan.ballot_number else narayana_number_bytes)(n, k)
    limit(need)  # the call is admitted at a limit of exactly its estimate
    assert _peak(func, n, k) <= need
    limit(need - 1)
    with pytest.raises(catalan.TooLarge, match="over the memory limit"):
        func(n, k)


# -- session 2: the work limit ------------------------------------------------------------------
@pytest.fixture
def work_limit():
    old = catalan.get_work_limit()
    yield catalan.set_work_limit
    catalan.set_work_limit(old)


@pytest.mark.parametrize(("call", "fragment"), [
    # count just under the 2 GiB memory limit (the issue: would run for minutes)
    (lambda: catalan.count("dyck_path", 7 * 10**7), "the Catalan number of 70,000,000"),
    (lambda: catalan.catalan_number(2 * 10**7), "the Catalan number of 20,000,000"),
    (lambda: catalan.unrank("dyck_path", 10**6, 5), "unranking at size 1,000,000"),
    (lambda: catalan.unrank("binary_tree", 3 * 10**5, 0), "unranking at size 300,000"),
    (lambda: next(catalan.iterate("dyck_path", 10**6, start=3)), "unranking at size 1,000,000"),
    (lambda: catalan.rank(catalan.DyckPath((1,) * 200_000 + (0,) * 200_000)),
     "ranking at size 200,000"),
    (lambda: catalan.ballot_number(10**8, 10**7), "the ballot number"),
    (lambda: catalan.narayana_number(10**8, 5 * 10**7), "the Narayana number"),
])
def test_long_work_is_refused_up_front_with_the_estimate(call, fragment: str) -> None:
    import time

    begin = time.process_time()
    with pytest.raises(catalan.TooMuchWork, match=fragment) as info:
        call()
    assert time.process_time() - begin < 1  # refused before the work, not after it
    text = str(info.value)
    assert "work units" in text and "over the work limit of 30,000,000,000" in text
    assert "catalan.set_work_limit" in text
    assert isinstance(info.value, catalan.TooLarge)


def _huge(family: str, n: int):
    return catalan.unrank(family, n, 0)


@pytest.mark.parametrize("family", ["dyck_path", "binary_tree", "triangulation", "young_tableau",
                                    "noncrossing_partition"])
def test_displays_of_huge_objects_are_refused_before_drawing(family: str, work_limit) -> None:
    import matplotlib

    matplotlib.use("Agg")
    from catalan.display.drawing import figure_size
    from catalan.display.drawing_work import drawing_work, new_axes_box

    obj = _huge(family, 20_000)
    box = new_axes_box(figure_size(obj))
    for func, fmt in ((catalan.draw, None), (catalan.to_svg, "svg"), (catalan.to_png, "png")):
        # the estimate counts what the drawer makes: a tree or a one-block partition of 20,000
        # is drawn within the default limit, and is refused under a limit just below its estimate
        units = drawing_work(obj, box, fmt)
        work_limit(min(catalan.limits.DEFAULT_WORK_LIMIT, units - 1))
        begin = time.process_time()
        with pytest.raises(catalan.TooMuchWork, match="drawing an object of size 20,000"):
            func(obj)
        assert time.process_time() - begin < 1  # refused before any artist is made
    work_limit(None)
    assert catalan.to_latex(obj).startswith("\\begin{tikzpicture}")  # 20,000 is fine as text
    if family == "dyck_path":  # the TikZ text is refused too, once over the limit (by default
        # from n = 600,000; a limit just under its estimate spares building so large a path)
        work_limit(catalan.limits.display_work(20_000, "tikz") - 1)
        with pytest.raises(catalan.TooMuchWork, match="TikZ picture of an object of size 20,000"):
            catalan.to_latex(obj)
        assert catalan.limits.display_work(600_000, "tikz") > catalan.limits.DEFAULT_WORK_LIMIT


def test_the_work_limit_is_adjustable(work_limit) -> None:
    assert catalan.get_work_limit() == catalan.limits.DEFAULT_WORK_LIMIT
    work_limit(10**6)
    with pytest.raises(catalan.TooMuchWork, match=r"over the work limit of 1,000,000 units"):
        catalan.unrank("dyck_path", 1000, 0)
    with pytest.raises(catalan.TooMuchWork, match="drawing"):
        catalan.draw(catalan.DyckPath.parse("10"))
    assert catalan.count("dyck_path", 100) == catalan.catalan_number(100)  # under 10^6 units
    # unrank reads the limit in force: admitted exactly at it, refused one size above
    work_limit(catalan.limits.rank_work(2000))
    assert catalan.unrank("dyck_path", 2000, 0).size == 2000
    with pytest.raises(catalan.TooMuchWork, match="unranking at size 2,001"):
        catalan.unrank("dyck_path", 2001, 0)
    # a limit over the default admits what the default refuses: unranking at n = 200,000 (8 * 10^10
    # units; its up-front check, without the minute of CPU the unranking itself would spend)
    work_limit(None)
    with pytest.raises(catalan.TooMuchWork, match="unranking at size 200,000"):
        catalan.unrank("dyck_path", 200_000, 0)
    work_limit(10**12)
    catalan.limits.check_work(catalan.limits.rank_work(200_000), "unranking at size 200,000")
    assert work_limit(None) == 10**12
    assert catalan.get_work_limit() == 30 * 10**9
    with pytest.raises(TypeError):
        work_limit(1.5)
    with pytest.raises(ValueError):
        work_limit(-1)
