import numpy as np
import pytest

import catalan
from catalan import (
    FAMILIES,
    ArrayTooLarge,
    enumerate_array,
    get_memory_limit,
    rank,
    rank_array,
    set_memory_limit,
    unrank,
    unrank_array,
)


def pack(steps):
    value = 0
    for s in steps:
        value = 2 * value + s
    return value


@pytest.fixture
def restore_limit():
    old = get_memory_limit()
    yield
    set_memory_limit(old)


def test_enumerate_array_is_every_dyck_word_in_lex_order():
    for n in range(13):
        packed = enumerate_array("dyck_path", n)
        assert packed.dtype == np.uint64 and packed.shape == (catalan.catalan_number(n),)
        if n <= 9:
            assert packed.tolist() == [pack(p.steps) for p in catalan.DyckPath.iterate(n)]
        assert (np.diff(packed.astype(np.int64)) > 0).all()  # strictly increasing = lex order
        bits = enumerate_array("dyck_path", n, layout="bits")
        assert bits.dtype == np.uint8 and bits.shape == (packed.size, 2 * n)
        assert (bits.sum(axis=1) == n).all()
        assert (np.cumsum(2 * bits.astype(int) - 1, axis=1) >= 0).all()
        weights = np.uint64(1) << np.arange(2 * n - 1, -1, -1, dtype=np.uint64)
        assert ((bits.astype(np.uint64) * weights).sum(axis=1, dtype=np.uint64) == packed).all()


@pytest.mark.parametrize("family", list(FAMILIES))
def test_rows_encode_the_family_order(family):
    cls = FAMILIES[family]
    for n in range(7):
        bits = enumerate_array(family, n, layout="bits")
        assert [cls._from_dyck_word(tuple(row)) for row in bits.tolist()] == list(
            catalan.iterate(family, n))


@pytest.mark.parametrize("family", list(FAMILIES))
def test_batch_rank_unrank_match_the_scalar_functions(family):
    cls = FAMILIES[family]
    for n in range(7):
        objects = list(catalan.iterate(family, n))
        words = np.array([pack(obj._dyck_word()) for obj in objects], dtype=np.uint64)
        assert rank_array(family, n, words).tolist() == [rank(o) for o in objects]
        ranks = np.arange(len(objects))
        assert unrank_array(family, n, ranks).tolist() == words.tolist()
        rows = unrank_array(family, n, ranks, layout="bits")
        assert [cls._from_dyck_word(tuple(r)) for r in rows.tolist()] == objects
        assert rank_array(family, n, rows).tolist() == ranks.tolist()


def test_batch_functions_at_the_largest_size():
    n = 32  # 64 steps: every bit of the uint64 words is used
    total = catalan.catalan_number(n)
    assert total < 2**63
    rng = np.random.default_rng(5)
    ranks = rng.integers(0, total, size=300, dtype=np.uint64)
    ranks[:2] = (0, total - 1)
    words = unrank_array("dyck_path", n, ranks)
    assert rank_array("dyck_path", n, words).tolist() == ranks.tolist()
    for r, w in zip(ranks[:20].tolist(), words[:20].tolist()):
        assert pack(unrank("dyck_path", n, r).steps) == w
    back = rank_array("parentheses", n, unrank_array("parentheses", n, ranks))
    assert back.tolist() == ranks.tolist()


def test_empty_batches():
    assert rank_array("dyck_path", 4, []).shape == (0,)
    assert rank_array("dyck_path", 4, np.zeros((0, 8), dtype=np.uint8)).shape == (0,)
    assert unrank_array("dyck_path", 4, []).shape == (0,)
    assert unrank_array("dyck_path", 4, [], layout="bits").shape == (0, 8)


def test_batch_errors():
    with pytest.raises(ValueError, match="n = 33 is too large for uint64 ranks"):
        rank_array("dyck_path", 33, [0])
    with pytest.raises(ValueError, match="n = 33 is too large"):
        unrank_array("dyck_path", 33, [0])
    with pytest.raises(catalan.InvalidDyckPath, match="row 1 of the words, 1001, is not a Dyck word"):
        rank_array("dyck_path", 2, [0b1010, 0b1001])
    with pytest.raises(catalan.InvalidDyckPath, match="row 0 of the words, 1110"):
        rank_array("dyck_path", 2, [[1, 1, 1, 0]])
    with pytest.raises(ValueError, match=r"shape \(k, 4\); got shape \(1, 3\)"):
        rank_array("dyck_path", 2, [[1, 0, 1]])
    with pytest.raises(ValueError, match="row 0 of the words has entries other than 0 and 1"):
        rank_array("dyck_path", 2, [[1, 2, 0, 0]])
    with pytest.raises(IndexError, match="rank 5 is out of range for dyck_path of size 3: valid "
                                         "ranks are 0 to 4"):
        unrank_array("dyck_path", 3, [0, 5])
    with pytest.raises(IndexError, match="rank -1 is out of range"):
        unrank_array("dyck_path", 3, [-1])
    with pytest.raises(ValueError, match="unknown layout 'rows'; choose one of packed, bits"):
        unrank_array("dyck_path", 3, [0], layout="rows")
    with pytest.raises(ValueError, match="unknown layout"):
        enumerate_array("dyck_path", 3, layout="rows")
    with pytest.raises(ValueError, match="do not fit in uint64"):
        enumerate_array("dyck_path", 33)


def test_memory_limit_refuses_with_the_size(restore_limit):
    default = get_memory_limit()
    assert set_memory_limit(10_000) == default
    assert get_memory_limit() == 10_000
    with pytest.raises(ArrayTooLarge, match=r"the 16,796 words of size 10 take 134,368 bytes "
                                            r"\(131.2 KiB\) as packed uint64, over the memory "
                                            r"limit of 10,000 bytes"):
        enumerate_array("dyck_path", 10)
    with pytest.raises(ArrayTooLarge, match=r"take 470,288 bytes .* uint8 rows of 20 steps"):
        enumerate_array("dyck_path", 10, layout="bits")
    assert enumerate_array("dyck_path", 7).size == 429  # 3,432 bytes fit
    set_memory_limit(None)
    assert get_memory_limit() == 2 * 1024**3
    with pytest.raises(ArrayTooLarge, match=r"the 6,564,120,420 words .* \(48.9 GiB\)"):
        enumerate_array("dyck_path", 20)  # C_20 = 6,564,120,420 words
    assert isinstance(ArrayTooLarge("x"), ValueError)
