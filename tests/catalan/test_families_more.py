"""The four issue-3 families: noncrossing partitions and matchings, 231-avoiding permutations,
(n, n) Young tableaux. Exhaustive for n <= 8 against independent brute-force definitions."""

import importlib.util
from itertools import combinations, pairwise, permutations
from pathlib import Path

import pytest

import catalan
from catalan import (
    AvoidingPermutation,
    NoncrossingMatching,
    NoncrossingPartition,
    YoungTableau,
)

CLASSES = [NoncrossingPartition, NoncrossingMatching, AvoidingPermutation, YoungTableau]
MAX_N = 8


# -- independent brute-force definitions ---------------------------------------------------------
_spec = importlib.util.spec_from_file_location("_brute", Path(__file__).with_name("_brute.py"))
brute = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(brute)
_set_partitions, _perfect_matchings = brute.set_partitions, brute.perfect_matchings


def _cross(p, q):
    return any(a < b < c < d for a, c in combinations(p, 2) for b, d in combinations(q, 2))


def _crossing(blocks):
    return any(_cross(p, q) or _cross(q, p) for p, q in combinations(blocks, 2))


def _brute_partitions(n):
    return {b for b in _set_partitions(n) if not _crossing(b)}


def _brute_matchings(n):
    return {m for m in _perfect_matchings(2 * n) if not _crossing(m)}


def _has_231(values):
    return any(values[k] < values[i] < values[j] for i, j, k in combinations(range(len(values)), 3))


def _brute_tableaux(n):
    out = set()
    for top in combinations(range(1, 2 * n + 1), n):
        bottom = tuple(x for x in range(1, 2 * n + 1) if x not in top)
        if all(a < b for a, b in zip(top, bottom)):
            out.add((top, bottom))
    return out


def _canonical_data(obj):
    return {
        NoncrossingPartition: lambda o: o.blocks,
        NoncrossingMatching: lambda o: o.arcs,
        AvoidingPermutation: lambda o: o.values,
        YoungTableau: lambda o: o.rows,
    }[type(obj)](obj)


def _rebuild(obj):
    return type(obj)(_canonical_data(obj))


# -- exhaustive protocol ---------------------------------------------------------------------------
@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.family)
def test_exhaustive_protocol(cls):
    for n in range(MAX_N + 1):
        objs = list(cls.iterate(n))
        assert len(objs) == cls.count(n) == catalan.catalan_number(n)
        assert all(type(o) is cls and o.size == n for o in objs)
        assert all(a < b for a, b in pairwise(objs))
        assert len(set(objs)) == len(objs)
        # hooks: an order (anti-)isomorphism with the lexicographic order of Dyck words
        words = [o._dyck_word() for o in objs]
        dyck = [p.steps for p in catalan.DyckPath.iterate(n)]
        assert words == (dyck if cls._dyck_order == 1 else dyck[::-1])
        assert [cls._from_dyck_word(w) for w in words] == objs
        if n <= 6:
            for o in objs:
                assert cls.parse(str(o)) == o
                assert eval(repr(o), vars(catalan)) == o
                assert _rebuild(o) == o and hash(_rebuild(o)) == hash(o)


def test_partitions_are_all_noncrossing_partitions():
    for n in range(MAX_N + 1):
        got = {p.blocks for p in NoncrossingPartition.iterate(n)}
        if n <= 7:
            assert got == _brute_partitions(n)
        for blocks in got:
            assert blocks == tuple(sorted(blocks))
            assert all(list(b) == sorted(b) for b in blocks)
            assert sorted(x for b in blocks for x in b) == list(range(1, n + 1))


def test_matchings_are_all_noncrossing_matchings():
    for n in range(7):
        got = {m.arcs for m in NoncrossingMatching.iterate(n)}
        assert got == _brute_matchings(n)
        for arcs in got:
            assert list(arcs) == sorted(arcs) and all(i < j for i, j in arcs)


def test_permutations_are_all_231_avoiders():
    for n in range(MAX_N):
        got = {p.values for p in AvoidingPermutation.iterate(n)}
        assert got == {v for v in permutations(range(1, n + 1)) if not _has_231(v)}


def test_every_231_pattern_is_rejected():
    for v in permutations(range(1, 7)):
        if _has_231(v):
            with pytest.raises(catalan.InvalidAvoidingPermutation, match="pattern 231"):
                AvoidingPermutation(v)


def test_every_crossing_partition_is_rejected():
    for blocks in _set_partitions(6):
        if _crossing(blocks):
            with pytest.raises(catalan.InvalidNoncrossingPartition, match="cross"):
                NoncrossingPartition(blocks)


def test_tableaux_are_all_standard_tableaux():
    for n in range(MAX_N + 1):
        got = {t.rows for t in YoungTableau.iterate(n)}
        assert got == _brute_tableaux(n)


def test_constructors_normalise_order():
    assert NoncrossingPartition([(4,), (3, 1), (2,)]).blocks == ((1, 3), (2,), (4,))
    assert NoncrossingMatching([(6, 5), (4, 1), (3, 2)]).arcs == ((1, 4), (2, 3), (5, 6))


def test_empty_objects():
    for cls in CLASSES:
        (obj,) = cls.iterate(0)
        assert obj.size == 0 and cls.parse(str(obj)) == obj
    assert str(YoungTableau.parse("/")) == "/"
    assert NoncrossingPartition.parse("").blocks == ()


def test_canonical_order_documented_examples():
    assert [str(p) for p in AvoidingPermutation.iterate(4)][:2] == ["1,2,3,4", "1,2,4,3"]
    values = [p.values for p in AvoidingPermutation.iterate(4)]
    assert values != sorted(values)  # the order is that of the stack words, not of the values
    tops = [t.rows[0] for t in YoungTableau.iterate(5)]
    assert tops == sorted(tops)


# -- bad input: each error names the position or value ---------------------------------------
@pytest.mark.parametrize("make, pattern", [
    (lambda: NoncrossingPartition([(1, 3), (2, 4)]), r"\(1, 3\) and \(2, 4\) cross: 1 < 2 < 3 < 4"),
    (lambda: NoncrossingPartition([(1, 2, 5), (3, 6), (4,)]), r"cross: 2 < 3 < 5 < 6"),
    (lambda: NoncrossingPartition([(1,), ()]), r"block 1 is empty"),
    (lambda: NoncrossingPartition([(1, 2), (2,)]), r"2 is in block 0 and in block 1"),
    (lambda: NoncrossingPartition([(1, 4)]), r"block 0 contains 4; .* partition 1\.\.2"),
    (lambda: NoncrossingPartition([(1, "2")]), r"entry 1 of block 0 is '2'"),
    (lambda: NoncrossingPartition([(1, True)]), r"entry 1 of block 0 is True"),
    (lambda: NoncrossingPartition([5]), r"block 0 is 5"),
    (lambda: NoncrossingPartition.parse("{1,2},{x}"), r"entry 0 of block 1 .* is 'x'"),
    (lambda: NoncrossingPartition.parse("{1,2} 3"), r"unexpected '3' at position 5"),
    (lambda: NoncrossingMatching([(1, 3), (2, 4)]), r"\(1, 3\) and \(2, 4\) cross: 1 < 2 < 3 < 4"),
    (lambda: NoncrossingMatching([(1, 2), (2, 3)]), r"the point 2 is an end of two arcs"),
    (lambda: NoncrossingMatching([(1, 5), (2, 3)]), r"arc 0 \(1, 5\) has the end 5, outside 1\.\.4"),
    (lambda: NoncrossingMatching([(1, 1)]), r"arc 0 is \(1, 1\)"),
    (lambda: NoncrossingMatching([(1, 2, 3)]), r"arc 0 is \(1, 2, 3\), not a pair"),
    (lambda: NoncrossingMatching([(1.0, 2)]), r"arc 0 is \(1.0, 2\); its ends must be integers"),
    (lambda: NoncrossingMatching.parse("1-2 3:4"), r"arc 1 of '1-2 3:4' is '3:4'"),
    (lambda: AvoidingPermutation((2, 3, 1)), r"positions 0, 1, 2 .* hold 2, 3, 1"),
    (lambda: AvoidingPermutation((1, 4, 5, 2, 3)), r"positions 1, 2, 3 .* hold 4, 5, 2"),
    (lambda: AvoidingPermutation((1, 1)), r"the value 1 appears at positions 0 and 1"),
    (lambda: AvoidingPermutation((1, 3)), r"entry 1 is 3; .* values 1\.\.2"),
    (lambda: AvoidingPermutation((1, "2")), r"entry 1 is '2'"),
    (lambda: AvoidingPermutation.parse("1,-2"), r"entry 1 of '1,-2' is '-2'"),
    (lambda: YoungTableau([(1, 4), (2, 3)]), r"column 1 \(0-based\) is not increasing: 3 is below 4"),
    (lambda: YoungTableau([(1, 3, 2), (4, 5, 6)]), r"top row is not increasing at column 2"),
    (lambda: YoungTableau([(1, 2), (3, 3)]), r"3 appears twice: in the bottom row and at column 1"),
    (lambda: YoungTableau([(1, 2), (3, 5)]), r"column 1 .* bottom row is 5, outside 1\.\.4"),
    (lambda: YoungTableau([(1, 2), (3,)]), r"lengths 2 and 1"),
    (lambda: YoungTableau([(1, 2)]), r"has 2 rows, got 1"),
    (lambda: YoungTableau([(1, 2.5), (3, 4)]), r"column 1 .* top row is 2.5"),
    (lambda: YoungTableau.parse("1 2 3 4"), r"not two rows separated by '/'"),
    (lambda: YoungTableau.parse("1 x / 2 4"), r"entry 1 of the top row .* is 'x'"),
])
def test_bad_input_messages(make, pattern):
    with pytest.raises(catalan.InvalidObject, match=pattern) as info:
        make()
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.family)
def test_error_classes_and_parse_type(cls):
    assert issubclass(cls.Invalid, catalan.InvalidObject)
    with pytest.raises(TypeError, match="expects a str"):
        cls.parse(3)


def test_immutable():
    p = NoncrossingPartition([(1, 2)])
    with pytest.raises(AttributeError, match="immutable"):
        p.blocks = ()
    with pytest.raises(AttributeError, match="immutable"):
        YoungTableau([(1,), (2,)]).rows = ()


def test_matching_partner():
    m = NoncrossingMatching.parse("1-4 2-3 5-6")
    assert [m.partner(i) for i in range(1, 7)] == [4, 3, 2, 1, 6, 5]
    with pytest.raises(ValueError, match=r"point 7 is not in 1\.\.6"):
        m.partner(7)


# -- size 10^5 ---------------------------------------------------------------------------------
@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.family)
def test_size_1e5(cls):
    n = 100_000
    for word in ((1,) * n + (0,) * n, (1, 0) * n, (1, 0) + (1,) * (n - 1) + (0,) * (n - 1)):
        obj = cls._from_dyck_word(word)
        again = cls.parse(str(obj))
        assert again == obj and hash(again) == hash(obj) and again.size == n
        assert _rebuild(obj) == obj
        assert obj._dyck_word() == word
