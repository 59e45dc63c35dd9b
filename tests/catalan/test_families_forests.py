"""Ordered forests and area sequences (issue 22): exhaustive for n <= 8 against brute-force
definitions, their bijections verified for n <= 8, and round trips at size 10^4."""

from functools import cache
from itertools import pairwise, product

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import catalan
from catalan import AreaSequence, InvalidAreaSequence, InvalidOrderedForest, OrderedForest

MAX_N = 8


@cache
def _brute_area(n):
    """Every sequence of length n with a_1 = 0 and a_{i+1} <= a_i + 1, filtered from all the
    sequences with 0 <= a_i <= i - 1 (which holds for each: n! candidates, not n^n)."""
    return {v for v in product(*(range(i + 1) for i in range(n)))
            if (not v or v[0] == 0) and all(b <= a + 1 for a, b in pairwise(v))}


@cache
def _brute_forests(n):
    """Forest texts with n nodes: balanced bracket words (every prefix has no more ] than [)."""
    out = set()
    for word in product("[]", repeat=2 * n):
        depth = 0
        for ch in word:
            depth += 1 if ch == "[" else -1
            if depth < 0:
                break
        else:
            if depth == 0:
                out.add("".join(word))
    return out


def test_area_sequences_are_the_catalan_words():
    for n in range(MAX_N + 1):
        objs = list(AreaSequence.iterate(n))
        assert {a.values for a in objs} == _brute_area(n)
        assert [a.values for a in objs] == sorted(a.values for a in objs)
        assert all(AreaSequence(a.values) == a and AreaSequence.parse(str(a)) == a for a in objs)


def test_forests_are_the_bracket_words():
    for n in range(MAX_N + 1):
        objs = list(OrderedForest.iterate(n))
        assert {str(f) for f in objs} == _brute_forests(n)
        assert all(a < b for a, b in pairwise(objs))
        for f in objs:
            assert OrderedForest(f.trees) == f and OrderedForest.parse(str(f)) == f
            assert OrderedForest.from_tree(f.to_tree()) == f
            assert sum(t.num_nodes for t in f.trees) == n


def test_forest_order_is_the_tree_order():
    for n in range(MAX_N + 1):
        assert [f.to_tree() for f in OrderedForest.iterate(n)] == list(catalan.OrderedTree.iterate(n))


@pytest.mark.parametrize("make, pattern", [
    (lambda: AreaSequence((1,)), r"entry 0 of the area sequence \(1,\) is 1; it must lie in 0..0"),
    (lambda: AreaSequence((0, 1, 3)), "entry 2 .* is 3; it must lie in 0..2"),
    (lambda: AreaSequence((0, 0.5)), "entry 1 .* is 0.5; entries are integers"),
    (lambda: AreaSequence.parse("0,-1"), "entry 1 of '0,-1' is '-1'"),
    (lambda: OrderedForest([catalan.OrderedTree(), "[]"]), "tree 1 is '\\[\\]' of type str"),
    (lambda: OrderedForest.parse("[[]"), "1 unclosed '\\[' at the end of '\\[\\[\\]'"),
    (lambda: OrderedForest.parse("[]x"), "character 2 of '\\[\\]x' is 'x'"),
])
def test_bad_input_names_the_value(make, pattern):
    with pytest.raises((InvalidAreaSequence, InvalidOrderedForest), match=pattern):
        make()


def test_invalid_area_sequence_is_one_class_for_the_family_and_the_map():
    with pytest.raises(AreaSequence.Invalid):
        catalan.area_sequence_to_dyck_path([0, 2])
    assert issubclass(InvalidAreaSequence, catalan.InvalidDyckPath)


def test_bijections_verified_for_n_le_8():
    report = catalan.verify(MAX_N, ["add_root", "natural_correspondence", "area_rows"])
    assert report.ok, str(report)


def test_area_rows_agrees_with_the_tuple_function():
    for n in range(7):
        for p in catalan.DyckPath.iterate(n):
            a = catalan.convert(p, "area_sequence")
            assert a.values == catalan.dyck_path_to_area_sequence(p)


def test_forest_to_binary_tree_is_first_child_next_sibling():
    f = OrderedForest.parse("[[][]][]")
    b = catalan.convert(f, "binary_tree", via="natural_correspondence")
    # the roots form the right branch; the first root's children hang off its left child
    assert str(b) == "[[.,[.,.]],[.,.]]"


@settings(max_examples=5, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1), name=st.sampled_from(["ordered_forest", "area_sequence"]))
def test_large_round_trips(seed, name):
    n = 10_000
    x = catalan.sample(name, n, rng=seed)
    cls = type(x)
    assert cls.parse(str(x)) == x and x.size == n
    assert catalan.unrank(name, n, catalan.rank(x)) == x
    for other in ("dyck_path", "binary_tree", "ordered_tree"):
        assert catalan.convert(catalan.convert(x, other), name) == x
    if name == "area_sequence":
        assert AreaSequence(x.values) == x
    else:
        assert OrderedForest(x.trees) == x
