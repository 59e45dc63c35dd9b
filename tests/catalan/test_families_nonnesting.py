"""Nonnesting partitions and matchings (issue 22): exhaustive for n <= 8 against brute-force
definitions (all set partitions and perfect matchings, every pair of arcs), the bijections
verified for n <= 8, and round trips at size 10^4."""

import importlib.util
from functools import cache
from itertools import combinations, pairwise
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import catalan
from catalan import (
    InvalidNonnestingMatching,
    InvalidNonnestingPartition,
    NonnestingMatching,
    NonnestingPartition,
)

MAX_N = 8

_spec = importlib.util.spec_from_file_location("_brute", Path(__file__).with_name("_brute.py"))
brute = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(brute)
_set_partitions, _perfect_matchings = brute.set_partitions, brute.perfect_matchings


def _nests(arcs):
    return any(a < c < d < b or c < a < b < d for (a, b), (c, d) in combinations(arcs, 2))


@cache
def _brute_partitions(n):
    return {p for p in _set_partitions(n) if not _nests([e for b in p for e in pairwise(b)])}


@cache
def _brute_matchings(n):
    return {m for m in _perfect_matchings(2 * n) if not _nests(m)}


def test_partitions_are_the_nonnesting_ones():
    for n in range(MAX_N + 1):
        objs = list(NonnestingPartition.iterate(n))
        assert {p.blocks for p in objs} == _brute_partitions(n)
        assert len(objs) == catalan.catalan_number(n)
        assert all(a < b for a, b in pairwise(objs))
        assert all(NonnestingPartition(p.blocks) == p and NonnestingPartition.parse(str(p)) == p
                   for p in objs)


def test_matchings_are_the_nonnesting_ones():
    for n in range(MAX_N + 1):
        objs = list(NonnestingMatching.iterate(n))
        if n <= 7:
            assert {m.arcs for m in objs} == _brute_matchings(n)
        else:  # 15!! = 2027025 matchings are too many to list: check each object instead
            assert len({m.arcs for m in objs}) == catalan.catalan_number(n)
            assert all(sorted(x for a in m.arcs for x in a) == list(range(1, 2 * n + 1))
                       and not _nests(m.arcs) for m in objs)
        assert all(a < b for a, b in pairwise(objs))
        assert all(NonnestingMatching(m.arcs) == m and NonnestingMatching.parse(str(m)) == m
                   for m in objs)


def test_every_nesting_partition_and_matching_is_refused():
    for n in range(6):
        for p in _set_partitions(n):
            if p not in _brute_partitions(n):
                with pytest.raises(InvalidNonnestingPartition, match="lies inside the arc"):
                    NonnestingPartition(p)
        for m in _perfect_matchings(2 * n):
            if m not in _brute_matchings(n):
                with pytest.raises(InvalidNonnestingMatching, match="lies inside the arc"):
                    NonnestingMatching(m)


@pytest.mark.parametrize("make, pattern", [
    (lambda: NonnestingPartition([(1, 2), (2, 3)]), "2 is in block 0 and in block 1"),
    (lambda: NonnestingPartition([()]), "block 0 is empty"),
    (lambda: NonnestingPartition.parse("{1,x}"), "entry 1 of block 0 in '{1,x}' is 'x'"),
    (lambda: NonnestingMatching([(1, 1)]), "an arc joins two different points"),
    (lambda: NonnestingMatching([(1, 5), (2, 3)]), "the end 5, outside 1..4"),
    (lambda: NonnestingMatching.parse("1-2 3"), "arc 1 of '1-2 3' is '3'; write arcs as i-j"),
])
def test_bad_input_names_the_value(make, pattern):
    with pytest.raises((InvalidNonnestingPartition, InvalidNonnestingMatching), match=pattern):
        make()


def test_bijections_verified_for_n_le_8():
    report = catalan.verify(MAX_N, ["queue_arcs", "same_ends_matching", "same_ends_partition"])
    assert report.ok, str(report)


def test_same_ends_keep_the_ends():
    def ends(arcs):
        arcs = list(arcs)
        return sorted(a for a, _ in arcs), sorted(b for _, b in arcs)

    for n in range(7):
        for p in catalan.NoncrossingPartition.iterate(n):
            q = catalan.convert(p, "nonnesting_partition")
            assert ends(e for b in p.blocks for e in pairwise(b)) == ends(q.arcs())
        for m in catalan.NoncrossingMatching.iterate(n):
            assert ends(m.arcs) == ends(catalan.convert(m, "nonnesting_matching").arcs)


@settings(max_examples=5, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1),
       name=st.sampled_from(["nonnesting_partition", "nonnesting_matching"]))
def test_large_round_trips(seed, name):
    n = 10_000
    x = catalan.sample(name, n, rng=seed)
    cls = type(x)
    assert cls.parse(str(x)) == x and x.size == n
    assert catalan.unrank(name, n, catalan.rank(x)) == x
    for other in ("dyck_path", "noncrossing_partition", "binary_tree"):
        assert catalan.convert(catalan.convert(x, other), name) == x
    data = x.blocks if name == "nonnesting_partition" else x.arcs
    assert cls(data) == x
