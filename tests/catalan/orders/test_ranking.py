import itertools
import random

import pytest
from hypothesis import given
from hypothesis import strategies as st

import catalan
import catalan.orders.ranking as ranking
from catalan import FAMILIES, catalan_number, rank, unrank
from catalan.orders.ranking import _rank_word, _unrank_word, dyck_words_from
from catalan.strategies import for_family

SMALL = range(8)


@pytest.mark.parametrize("family", list(FAMILIES))
def test_rank_and_unrank_agree_with_iterate(family):
    for n in SMALL:
        objects = list(catalan.iterate(family, n))
        assert [rank(obj) for obj in objects] == list(range(len(objects)))
        assert [unrank(family, n, i) for i in range(len(objects))] == objects
        assert unrank(family, n, -1) == objects[-1]
        assert unrank(family, n, -len(objects)) == objects[0]


@pytest.mark.parametrize("family", list(FAMILIES))
def test_out_of_range_index_names_the_valid_range(family):
    total = catalan_number(4)
    for bad in (total, total + 7, -total - 1):
        with pytest.raises(IndexError, match=f"{bad} is out of range for {family} of size 4: "
                                             f"valid indices are 0 to {total - 1}"):
            unrank(family, 4, bad)


@pytest.mark.parametrize("bad, exc", [(1.0, TypeError), (True, TypeError), ("3", TypeError)])
def test_bad_index_types(bad, exc):
    with pytest.raises(exc, match="index must be an integer"):
        unrank("dyck_path", 3, bad)


def test_bad_family_and_size_and_object():
    with pytest.raises(catalan.UnknownFamily, match="choose one of"):
        unrank("dyck", 3, 0)
    with pytest.raises(ValueError, match="n must be a non-negative integer"):
        unrank("dyck_path", -1, 0)
    with pytest.raises(TypeError, match="rank expects a Catalan family object, got tuple"):
        rank((1, 0))


def test_rolling_binomial_path_matches_the_table(monkeypatch):
    # Force the big-n code path at small sizes and compare with exhaustive enumeration.
    monkeypatch.setattr(ranking, "TABLE_MAX_SIZE", 0)
    for n in range(10):
        words = [p.steps for p in catalan.DyckPath.iterate(n)]
        assert [_rank_word(w) for w in words] == list(range(len(words)))
        assert [_unrank_word(n, i) for i in range(len(words))] == words


@given(st.integers(min_value=60, max_value=400), st.randoms(use_true_random=False))
def test_round_trip_large_sizes(n, rnd):
    index = rnd.randrange(catalan_number(n))
    word = _unrank_word(n, index)
    assert len(word) == 2 * n and sum(word) == n
    height = 0
    for step in word:
        height += 1 if step else -1
        assert height >= 0
    assert _rank_word(word) == index


@pytest.mark.parametrize("family", list(FAMILIES))
@given(data=st.data())
def test_rank_unrank_round_trip_for_larger_objects(family, data):
    obj = data.draw(for_family(family, min_size=20, max_size=150))
    r = rank(obj)
    assert 0 <= r < catalan_number(obj.size)
    assert unrank(family, obj.size, r) == obj
    if r + 1 < catalan_number(obj.size):  # the next rank is the next object in canonical order
        nxt = unrank(family, obj.size, r + 1)
        assert obj < nxt
        assert next(catalan.iterate(family, obj.size, start=r + 1)) == nxt


@pytest.mark.parametrize("n", [1000, 10_000])
def test_extreme_ranks_at_large_sizes(n):
    total = catalan_number(n)
    assert unrank("dyck_path", n, 0).steps == (1, 0) * n
    assert unrank("dyck_path", n, total - 1).steps == (1,) * n + (0,) * n
    assert str(unrank("parentheses", n, 0)) == "(" * n + ")" * n
    index = total // 3
    assert rank(unrank("binary_tree", n, index)) == index


def test_neighbouring_ranks_at_a_large_size():
    # At n = 300, consecutive ranks are consecutive words of the lexicographic order.
    n = 300
    index = catalan_number(n) // 7
    words = dyck_words_from(n, index)
    first, second = next(words), next(words)
    assert first == unrank("dyck_path", n, index).steps
    assert second == unrank("dyck_path", n, index + 1).steps
    assert first < second


# -- start / stop --------------------------------------------------------------------------
@pytest.mark.parametrize("family", list(FAMILIES))
def test_start_stop_are_slices(family):
    for n in range(6):
        objects = list(catalan.iterate(family, n))
        total = len(objects)
        for start in range(-total - 2, total + 3):
            assert list(catalan.iterate(family, n, start=start)) == objects[start:]
            assert list(catalan.iterate(family, n, stop=start)) == objects[:start]
        rnd = random.Random(n)
        for _ in range(20):
            start, stop = rnd.randrange(-total, total + 1), rnd.randrange(-total, total + 1)
            assert list(catalan.iterate(family, n, start=start, stop=stop)) == objects[start:stop]


@pytest.mark.parametrize("n", [7, 8])
def test_resumed_enumeration_beyond_the_cached_tail(n):
    # For n >= 7 the words are longer than the cached suffix blocks, so the head advances.
    words = [p.steps for p in catalan.DyckPath.iterate(n)]
    total = len(words)
    for start in range(total):
        got = list(zip(range(40), dyck_words_from(n, start)))
        assert [w for _, w in got] == words[start : start + 40]
        back = list(zip(range(40), dyck_words_from(n, start, reverse=True)))
        assert [w for _, w in back] == words[max(start - 39, 0) : start + 1][::-1]
    for start in (0, 1, total // 2, total - 1):
        assert list(dyck_words_from(n, start)) == words[start:]
        assert list(dyck_words_from(n, start, reverse=True)) == words[: start + 1][::-1]


@pytest.mark.parametrize("family", ["parentheses", "binary_tree", "ordered_tree"])
def test_ranges_split_a_larger_enumeration(family):
    n = 8
    objects = list(catalan.iterate(family, n))
    bounds = [0, 1, 100, 777, 778, 1200, len(objects)]
    pieces = []
    for lo, hi in itertools.pairwise(bounds):
        pieces.extend(catalan.iterate(family, n, start=lo, stop=hi))
    assert pieces == objects


def test_resuming_outside_the_range_is_refused():
    with pytest.raises(IndexError, match="index 5 is out of range for Dyck words of size 3: "
                                         "valid indices are 0 to 4"):
        dyck_words_from(3, 5)


def test_start_stop_type_checks():
    with pytest.raises(TypeError, match="start must be an integer"):
        list(catalan.iterate("dyck_path", 3, start=1.5))
    with pytest.raises(TypeError, match="stop must be an integer"):
        list(catalan.iterate("dyck_path", 3, stop="2"))


# -- the first objects without counting or unranking (session 4) --------------------------------
def _walk(n: int, reverse: bool, first=None):
    from catalan.families.words import viable_height
    from catalan.orders._lexwords import lex_words
    from catalan.orders.ranking import _down_first, _up_first

    return lex_words(2 * n, 0, _up_first if reverse else _down_first, viable_height, first=first)


@pytest.mark.parametrize("reverse", [False, True])
def test_the_successor_engine_lists_the_lexicographic_order(reverse):
    from catalan.orders.ranking import _lex_successors

    for n in range(10):
        words = list(_walk(n, reverse))
        assert list(_lex_successors(words[0], reverse=reverse)) == words
        assert len(words) == catalan.catalan_number(n)


@pytest.mark.parametrize("n", [99, 100, 101, 150])
@pytest.mark.parametrize("reverse", [False, True])
def test_resuming_on_both_sides_of_the_engine_switch_agrees_with_the_walk(n, reverse):
    from catalan.orders.ranking import _unrank_word

    total = catalan.catalan_number(n)
    for index in (0, 1, 7, 12_345, total // 3, total - 3, total - 1):
        got = list(itertools.islice(dyck_words_from(n, index, reverse=reverse), 200))
        assert got == list(itertools.islice(_walk(n, reverse, _unrank_word(n, index)), 200))


def _no(name):
    def refuse(*_args, **_kwargs):
        msg = f"{name} called"
        raise AssertionError(msg)
    return refuse


@pytest.mark.parametrize("family", ["dyck_path", "parentheses", "binary_tree", "young_tableau"])
def test_the_first_objects_at_size_10_5_need_no_count_and_no_unranking(family, monkeypatch):
    # `catalan list dyck_path 100000 --limit 1` took about 10 s: iterate(start=0) unranked rank
    # 0 (O(n^2) bit operations), then replayed the prefix walk (7 us a letter)
    import catalan.orders.ranking as ranking

    n = 2000  # the same objects as the plain enumeration, an engine of its own
    assert (list(catalan.iterate(family, n, start=0, stop=3))
            == list(itertools.islice(catalan.iterate(family, n), 3)))
    monkeypatch.setattr(ranking, "catalan_number", _no("catalan_number"))
    monkeypatch.setattr(ranking, "_unrank_word", _no("_unrank_word"))
    n = 100_000
    cls = catalan.family_class(family)
    first, second = catalan.iterate(family, n, stop=2)
    greatest = (1,) * n + (0,) * n
    assert first._dyck_word() == (greatest if cls._dyck_order == -1 else (1, 0) * n)
    assert first < second
    assert list(catalan.iterate(family, n, start=0, stop=0)) == []


def test_cli_list_at_size_10_5_prints_its_first_object_without_counting(monkeypatch, capsys):
    import catalan.orders.ranking as ranking
    from catalan.cli import main

    monkeypatch.setattr(ranking, "catalan_number", _no("catalan_number"))
    monkeypatch.setattr(ranking, "_unrank_word", _no("_unrank_word"))
    monkeypatch.setattr(catalan, "count", _no("count"))
    assert main(["list", "dyck_path", "100000", "--limit", "2"]) == 0
    out = capsys.readouterr().out.split()
    assert out[0] == "10" * 100_000
    assert out[1] == "10" * 99_998 + "1100"


def test_what_cannot_be_done_is_still_refused_up_front(capsys):
    import time

    from catalan.cli import main

    begin = time.process_time()
    with pytest.raises(catalan.TooMuchWork, match="unranking at size 3,000,000"):
        catalan.iterate("dyck_path", 3 * 10**6, start=5)
    with pytest.raises(catalan.TooLarge, match="over the memory limit"):
        catalan.iterate("dyck_path", 10**7, start=0, stop=1)
    assert main(["list", "dyck_path", "10000000", "--limit", "1"]) == 2
    assert main(["list", "dyck_path", "10000000"]) == 2
    assert time.process_time() - begin < 1
    captured = capsys.readouterr()
    assert captured.out == ""
    assert len(captured.err.strip().splitlines()) == 2


def test_a_large_plain_iterate_starts_from_the_rank_engine(monkeypatch):
    # catalan.iterate(family, n) without start/stop takes iterate_range's first word and its
    # successors from SUCCESSOR_MIN_SIZE on (the same objects in the same order as the family's
    # own enumeration, which is not used there)
    from catalan.orders.ranking import SUCCESSOR_MIN_SIZE

    n = SUCCESSOR_MIN_SIZE
    for family in ("dyck_path", "binary_tree", "parentheses"):
        cls = catalan.family_class(family)
        expected = [str(p) for p in itertools.islice(cls.iterate(n), 5)]
        monkeypatch.setattr(cls, "iterate", classmethod(lambda cls, n: iter(())))
        assert [str(p) for p in itertools.islice(catalan.iterate(family, n), 5)] == expected
        assert list(catalan.iterate(family, n - 1)) == []  # below it, the family's own
