"""The five pattern classes of issue 22 (123-, 132-, 213-, 312-, 321-avoiding permutations).

Exhaustive for n <= 8 against a brute-force definition of pattern containment (every triple of
positions), every named bijection verified for n <= 8, and round trips at size 10^4 by
hypothesis (seeded samples: the objects, their text, their validation and their ranks).
"""

from functools import cache
from itertools import combinations, pairwise, permutations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import catalan
from catalan import (
    Avoiding123Permutation,
    Avoiding132Permutation,
    Avoiding213Permutation,
    Avoiding312Permutation,
    Avoiding321Permutation,
    AvoidingPermutation,
)
from catalan.bijections import patterns as maps
from catalan.families.patterns import find_pattern

CLASSES = [Avoiding123Permutation, Avoiding132Permutation, Avoiding213Permutation,
           Avoiding312Permutation, Avoiding321Permutation]
NAMES = [cls.family for cls in CLASSES]
MAX_N = 8


def _pattern_of(values):
    ranks = sorted(values)
    return tuple(ranks.index(x) + 1 for x in values)


@cache
def _brute(n):
    """pattern -> the set of permutations of 1..n avoiding it, from every triple of positions.

    Vectorised over all n! permutations: each triple of positions gets the pattern its values
    form, coded by the three comparisons.
    """
    if n < 3:
        return {p: set(permutations(range(1, n + 1))) for p in permutations((1, 2, 3))}
    perms = np.array(list(permutations(range(1, n + 1))), dtype=np.int8)
    codes = {}
    for p in permutations((1, 2, 3)):
        codes[(p[0] < p[1]) * 4 + (p[0] < p[2]) * 2 + (p[1] < p[2])] = p
    contains = {p: np.zeros(len(perms), dtype=bool) for p in codes.values()}
    for i, j, k in combinations(range(n), 3):
        a, b, c = perms[:, i], perms[:, j], perms[:, k]
        code = (a < b) * 4 + (a < c) * 2 + (b < c)
        for value, p in codes.items():
            contains[p] |= code == value
    rows = [tuple(int(x) for x in row) for row in perms]
    return {p: {r for r, bad in zip(rows, hit) if not bad} for p, hit in contains.items()}


@pytest.mark.parametrize("cls", CLASSES, ids=NAMES)
def test_each_class_is_the_set_of_avoiders(cls):
    for n in range(MAX_N + 1):
        objs = list(cls.iterate(n))
        assert {o.values for o in objs} == _brute(n)[cls.pattern]
        assert len(objs) == catalan.catalan_number(n)
        assert all(a < b for a, b in pairwise(objs))
        if n <= 7:
            assert all(cls(o.values) == o and cls.parse(str(o)) == o for o in objs)


@pytest.mark.parametrize("cls", CLASSES, ids=NAMES)
def test_every_other_permutation_is_refused_with_an_occurrence(cls):
    for n in range(7):
        good = _brute(n)[cls.pattern]
        for perm in permutations(range(1, n + 1)):
            if perm in good:
                continue
            with pytest.raises(cls.Invalid, match="the pattern") as info:
                cls(perm)
            i, j, k = _positions(str(info.value))
            assert i < j < k and _pattern_of([perm[i], perm[j], perm[k]]) == cls.pattern


def _positions(message):
    head = message.split(" (0-based)")[0].removeprefix("positions ")
    return [int(x) for x in head.split(", ")]


def test_find_pattern_against_brute_force():
    for n in range(7):
        for perm in permutations(range(1, n + 1)):
            for p in permutations((1, 2, 3)):
                found = find_pattern(perm, p)
                assert (found is None) == (perm in _brute(n)[p])
                if found is not None:
                    assert found[0] < found[1] < found[2]
                    assert _pattern_of([perm[i] for i in found]) == p
    with pytest.raises(ValueError, match=r"the pattern \(1, 1, 2\) is not a permutation"):
        find_pattern((1, 2), (1, 1, 2))


@pytest.mark.parametrize("make, pattern", [
    (lambda: Avoiding123Permutation((1, 2, 2)), "the value 2 appears at positions 1 and 2"),
    (lambda: Avoiding132Permutation((0, 1)), "entry 0 is 0; a permutation of length 2"),
    (lambda: Avoiding213Permutation((1, "2")), "entry 1 is '2'"),
    (lambda: Avoiding312Permutation.parse("3,1,x"), "entry 2 of '3,1,x' is 'x'"),
    (lambda: Avoiding321Permutation((3, 2, 1)), "positions 0, 1, 2 .* the pattern 321"),
    (lambda: Avoiding132Permutation((1, 3, 2, *range(4, 40))),
     "the pattern 132 in the permutation of length 39"),
])
def test_bad_input_names_the_value(make, pattern):
    with pytest.raises(catalan.InvalidObject, match=pattern):
        make()


def test_every_bijection_and_symmetry_of_the_pattern_families_verified():
    names = [b.name for b in catalan.BIJECTIONS.values()
             if {b.source, b.target} & {*NAMES, "avoiding_permutation"}]
    names += [a.name for a in catalan.AUTOMORPHISMS.values() if a.family in NAMES]
    assert len(names) == 20
    # n <= 5 here: tests/catalan/test_bijections.py::test_verify_8_passes_for_every_bijection
    # checks these 20 (with every other bijection and map) for all sizes n <= 8
    report = catalan.verify(5, names)
    assert report.ok, str(report)
    assert {c.name for c in report.checks} == set(names)


def test_orders_are_the_lexicographic_orders_the_docs_state():
    for cls in (Avoiding123Permutation, Avoiding132Permutation, Avoiding312Permutation,
                Avoiding321Permutation):
        for n in range(MAX_N + 1):
            values = [o.values for o in cls.iterate(n)]
            assert values == sorted(values), cls
    # 213, like 231, is not in the lexicographic order of its values from n = 4 on
    values = [o.values for o in Avoiding213Permutation.iterate(4)]
    assert values != sorted(values)


def test_simion_schmidt_keeps_the_left_to_right_minima():
    def minima(v):
        return [(i, x) for i, x in enumerate(v) if all(x < y for y in v[:i])]

    for n in range(MAX_N + 1):
        for p in Avoiding132Permutation.iterate(n):
            q = maps.simion_schmidt(p)
            assert minima(q.values) == minima(p.values)


def test_symmetries_land_in_the_class_of_the_transformed_pattern():
    p = AvoidingPermutation((3, 1, 2))
    assert type(maps.reverse_permutation(p)) is Avoiding132Permutation
    assert type(maps.complement_permutation(p)) is Avoiding213Permutation
    assert type(maps.inverse_permutation(p)) is Avoiding312Permutation
    assert type(maps.reverse_complement_permutation(p)) is Avoiding312Permutation
    q = Avoiding123Permutation((3, 1, 2))
    assert maps.reverse_complement_permutation(q).values == (2, 3, 1)


def test_every_pair_of_permutation_families_converts():
    for a in [*NAMES, "avoiding_permutation"]:
        for b in [*NAMES, "avoiding_permutation"]:
            for x in catalan.iterate(a, 5):
                y = catalan.convert(x, b)
                assert y.family == b and catalan.convert(y, a) == x


@settings(max_examples=5, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1), name=st.sampled_from(NAMES))
def test_large_round_trips(seed, name):
    n = 10_000
    x = catalan.sample(name, n, rng=seed)
    cls = type(x)
    assert cls(x.values) == x and cls.parse(str(x)) == x
    assert catalan.unrank(name, n, catalan.rank(x)) == x
    path = catalan.convert(x, "dyck_path")
    assert catalan.convert(path, name) == x
    assert sorted(x.values) == list(range(1, n + 1))


@settings(max_examples=20, deadline=None, derandomize=True)
@given(st.data())
def test_named_strategies(data):
    from catalan import strategies

    for cls in CLASSES:
        strategy = getattr(strategies, f"avoiding_{''.join(map(str, cls.pattern))}_permutations")
        x = data.draw(strategy(max_size=60))
        assert type(x) is cls and find_pattern(x.values, cls.pattern) is None
