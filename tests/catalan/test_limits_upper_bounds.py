"""Issue 23, item 2: the guarded estimates are upper bounds; O(n) statistics stay O(n)."""

from __future__ import annotations

import importlib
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


def _old_blocks_art(blocks, m):
    """The quadratic block picture before issue 23 (the oracle of the linear one)."""
    if not m:
        return "."
    width = len(str(m)) + 1
    col = [0] + [(k - 1) * width for k in range(1, m + 1)]
    big = sorted((b for b in blocks if len(b) > 1), key=lambda b: b[-1] - b[0])
    level = {}
    for b in big:
        inner = [level[c] for c in level if b[0] < c[0] and c[-1] < b[-1]]
        level[b] = 1 + max(inner, default=0)
    top = max(level.values(), default=0)
    rows = [[" "] * (col[m] + width) for _ in range(top + 1)]
    for k in range(1, m + 1):
        for i, ch in enumerate(str(k)):
            rows[top][col[k] + i] = ch
    for b, lv in level.items():
        bar = rows[top - lv]
        for c in range(col[b[0]], col[b[-1]] + 1):
            bar[c] = "-"
        for x in b:
            bar[col[x]] = "+"
            for r in range(top - lv + 1, top):
                if rows[r][col[x]] == " ":
                    rows[r][col[x]] = "|"
    return "\n".join("".join(row).rstrip() for row in rows)


@pytest.mark.parametrize("n", range(9))
def test_the_linear_block_levels_draw_as_the_quadratic_ones(n: int) -> None:
    for p in catalan.iterate("noncrossing_partition", n):
        assert catalan.ascii_art(p) == _old_blocks_art(p.blocks, n)
    for m in catalan.iterate("noncrossing_matching", min(n, 6)):
        assert catalan.ascii_art(m) == _old_blocks_art(m.arcs, 2 * m.size)


def test_issue_23_matching_statistics_are_linear_at_size_1e5() -> None:
    n = 10**5
    nested = catalan.NoncrossingMatching([(i, 2 * n + 1 - i) for i in range(1, n + 1)])
    assert matching_depth(nested) == n
    assert matching_nestings(nested) == n * (n - 1) // 2
    flat = catalan.NoncrossingMatching([(2 * i - 1, 2 * i) for i in range(1, n + 1)])
    assert matching_depth(flat) == 1 and matching_nestings(flat) == 0
    art = catalan.ascii_art(catalan.NoncrossingMatching([(2 * i - 1, 2 * i) for i in range(1, 2001)]))
    assert art.count("+") == 4000
