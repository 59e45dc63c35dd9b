"""Parallelogram polyominoes (issue 22): exhaustive for n <= 8 against the definition (all
column sequences of the semiperimeter), the bijection verified for n <= 8, round trips at 10^4."""

from functools import cache
from itertools import pairwise

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import catalan
from catalan import InvalidParallelogramPolyomino, ParallelogramPolyomino

MAX_N = 8


@cache
def _brute(n):
    """Column sequences (bottom, top) with rising bottoms and tops, neighbours sharing a row,
    first bottom 0, and width + height - 1 = n (the empty polyomino for n = 0)."""
    if n == 0:
        return {()}
    out = set()
    stack = [((0, t),) for t in range(n)]
    while stack:
        cols = stack.pop()
        size = len(cols) + cols[-1][1]
        if size == n:
            out.add(cols)
            continue
        pb, pt = cols[-1]
        for b in range(pb, pt + 1):
            for t in range(pt, pt + n - size):
                stack.append((*cols, (b, t)))
    return out


def test_polyominoes_are_the_definition():
    for n in range(MAX_N + 1):
        objs = list(ParallelogramPolyomino.iterate(n))
        assert {p.columns for p in objs} == _brute(n)
        assert all(a < b for a, b in pairwise(objs))
        for p in objs:
            assert ParallelogramPolyomino(p.columns) == p
            assert ParallelogramPolyomino.parse(str(p)) == p
            assert p.size == n and (n == 0 or p.width + p.height - 1 == n)


@pytest.mark.parametrize("columns, pattern", [
    ([(1, 2)], "column 0 starts at row 1"),
    ([(0, 1), (2, 3)], "neighbouring columns share at least one row"),
    ([(0, 2), (1, 1)], "bottoms and tops rise weakly"),
    ([(0, 2), (3, 1)], "its top row is below its bottom row"),
    ([(0, "a")], "its rows must be integers"),
    ([3], "not a pair"),
])
def test_bad_columns_are_named(columns, pattern):
    with pytest.raises(InvalidParallelogramPolyomino, match=pattern):
        ParallelogramPolyomino(columns)


def test_parse_errors_name_the_token():
    with pytest.raises(InvalidParallelogramPolyomino, match=r"column 1 of '0\.\.0 0-1' is '0-1'"):
        ParallelogramPolyomino.parse("0..0 0-1")


def test_bijection_verified_for_n_le_8():
    report = catalan.verify(MAX_N, ["column_heights"])
    assert report.ok, str(report)


def test_peaks_are_columns():
    for n in range(7):
        for p in ParallelogramPolyomino.iterate(n):
            path = catalan.convert(p, "dyck_path")
            assert catalan.statistic("dyck_path", "peaks")(path) == p.width


@settings(max_examples=5, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1))
def test_large_round_trips(seed):
    n = 10_000
    p = catalan.sample("parallelogram_polyomino", n, rng=seed)
    assert ParallelogramPolyomino.parse(str(p)) == p and ParallelogramPolyomino(p.columns) == p
    assert p.width + p.height - 1 == n
    assert catalan.unrank("parallelogram_polyomino", n, catalan.rank(p)) == p
    for other in ("dyck_path", "binary_tree", "avoiding_321_permutation"):
        assert catalan.convert(catalan.convert(p, other), "parallelogram_polyomino") == p
