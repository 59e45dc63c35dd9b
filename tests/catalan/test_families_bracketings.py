"""Segner bracketings (issue 22): exhaustive for n <= 8 against the recursive definition, the
bijection verified for n <= 8, the picture's layout, and round trips at size 10^4."""

from functools import cache
from itertools import pairwise

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import catalan
from catalan import InvalidSegnerBracketing, SegnerBracketing
from catalan.display.layout import bracketing_layout

MAX_N = 8


@cache
def _brute(n):
    """The bracketings of n + 1 letters from the definition: x, or (AB) with |A| + |B| = n - 1."""
    if n == 0:
        return frozenset({"x"})
    return frozenset(f"({a}{b})" for k in range(n) for a in _brute(k) for b in _brute(n - 1 - k))


def test_bracketings_are_the_definition():
    for n in range(MAX_N + 1):
        objs = list(SegnerBracketing.iterate(n))
        assert {str(b) for b in objs} == _brute(n)
        assert all(a < b for a, b in pairwise(objs))
        assert all(SegnerBracketing(str(b)) == b and b.size == n for b in objs)


def test_order_is_the_binary_tree_order():
    for n in range(MAX_N + 1):
        trees = [catalan.convert(b, "binary_tree") for b in SegnerBracketing.iterate(n)]
        assert trees == list(catalan.BinaryTree.iterate(n))


def test_letters_may_be_any_lower_case_letters_and_spaces_are_ignored():
    assert SegnerBracketing("((ab) c)") == SegnerBracketing("((xx)x)")


@pytest.mark.parametrize("text, pattern", [
    ("(xxx)", "character 3 of '\\(xxx\\)' is 'x'; a bracket pair holds exactly two"),
    ("(x)", "character 2 of '\\(x\\)' is '\\)' closing 1 factor"),
    ("x)", "character 1 of 'x\\)' is '\\)', after the bracketing is complete"),
    (")", "unmatched"),
    ("", "incomplete: no letter"),
    ("((xx)", "incomplete: 1 unclosed"),
    ("(x1)", "character 2 of '\\(x1\\)' is '1'"),
])
def test_bad_input_names_the_position(text, pattern):
    with pytest.raises(InvalidSegnerBracketing, match=pattern):
        SegnerBracketing(text)


def test_bijection_verified_for_n_le_8():
    report = catalan.verify(MAX_N, ["products"])
    assert report.ok, str(report)


def test_layout_puts_letters_in_order_and_products_between_their_factors():
    for n in range(6):
        for b in SegnerBracketing.iterate(n):
            xs, depth, parent = bracketing_layout(b)
            code = b.code
            assert [x for x, c in zip(xs, code) if not c] == list(range(n + 1))
            for v, p in enumerate(parent):
                assert (p == -1) == (v == 0)
                if p >= 0:
                    assert depth[v] == depth[p] + 1 and code[p] == 1


@settings(max_examples=5, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1))
def test_large_round_trips(seed):
    n = 10_000
    b = catalan.sample("segner_bracketing", n, rng=seed)
    assert SegnerBracketing(str(b)) == b and b.size == n
    assert catalan.unrank("segner_bracketing", n, catalan.rank(b)) == b
    for other in ("binary_tree", "triangulation", "dyck_path"):
        assert catalan.convert(catalan.convert(b, other), "segner_bracketing") == b
