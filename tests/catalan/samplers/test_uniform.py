import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.stats import chisquare

import catalan
from catalan import FAMILIES, catalan_number, rank, sample, sample_array
from catalan.samplers.uniform import _arrangement

ALPHA = 1e-4
PER_OBJECT = 30  # expected draws per object in the chi-square tests


def uniformity_pvalue(ranks, total):
    counts = np.bincount(ranks, minlength=total)
    assert counts.size == total
    return chisquare(counts).pvalue


@pytest.mark.parametrize("family", list(FAMILIES))
def test_batches_are_uniform_over_every_object(family):
    seeds = np.random.SeedSequence(2026).spawn(7)
    assert sample(family, 1, rng=seeds[0]) == next(catalan.iterate(family, 1))
    for n in range(2, 7):
        total = catalan_number(n)
        objects = sample(family, n, rng=seeds[n], size=PER_OBJECT * total)
        assert all(type(o) is FAMILIES[family] and o.size == n for o in objects)
        ranks = [rank(o) for o in objects]
        assert set(ranks) == set(range(total))  # every object is reachable
        assert uniformity_pvalue(ranks, total) > ALPHA


@pytest.mark.parametrize("n", [3, 5, 6])
def test_single_draws_are_uniform(n):
    rng = np.random.default_rng(99 + n)
    total = catalan_number(n)
    ranks = [rank(sample("dyck_path", n, rng=rng)) for _ in range(PER_OBJECT * total)]
    assert uniformity_pvalue(ranks, total) > ALPHA


def test_the_chi_square_check_detects_a_biased_sampler():
    # The plain random walk (a fair coin wherever both steps are allowed) is not uniform.
    n = 5
    rng = np.random.default_rng(1)
    ranks = []
    for _ in range(PER_OBJECT * catalan_number(n)):
        steps, h = [], 0
        for i in range(2 * n):
            left = 2 * n - i
            up = h == 0 or (h < left - 1 and rng.random() < 0.5)
            steps.append(1 if up else 0)
            h += 1 if up else -1
        ranks.append(rank(catalan.DyckPath(steps)))
    assert uniformity_pvalue(ranks, catalan_number(n)) < ALPHA


def test_reproducible_and_free_of_global_state():
    state = np.random.get_state()[1].copy()  # noqa: NPY002 - checking the legacy global state
    a = sample("binary_tree", 40, rng=12, size=5)
    b = sample("binary_tree", 40, rng=np.random.default_rng(12), size=5)
    assert a == b
    assert sample("ordered_tree", 30, rng=3) == sample("ordered_tree", 30, rng=3)
    assert sample("ordered_tree", 30, rng=3) != sample("ordered_tree", 30, rng=4)
    gen = np.random.default_rng(8)
    assert sample("dyck_path", 30, rng=gen) != sample("dyck_path", 30, rng=gen)  # it advances
    sample("dyck_path", 10)  # rng=None: fresh entropy, never the global generator
    assert (np.random.get_state()[1] == state).all()  # noqa: NPY002


def test_large_objects_are_valid():
    path = sample("dyck_path", 100_000, rng=1)
    assert catalan.DyckPath(path.steps) == path  # the validating constructor accepts it
    assert path.size == 100_000
    tree = sample("binary_tree", 20_000, rng=2)
    assert catalan.BinaryTree.from_code(tree.code()).size == 20_000
    many = sample("parentheses", 1500, rng=3, size=2)  # above the batch size: drawn one by one
    assert [p.size for p in many] == [1500, 1500]
    assert catalan.Parentheses(str(many[0])) == many[0]


def test_sizes_and_shapes():
    assert sample("dyck_path", 0, rng=1) == catalan.DyckPath(())
    assert sample("dyck_path", 4, rng=1, size=0) == []
    assert sample_array(0, rng=1).shape == (0,)
    assert sample_array(4, rng=1, size=3).shape == (3, 8)
    assert sample_array(4, rng=1, size=0).shape == (0, 8)
    with pytest.raises(ValueError, match="size must be a non-negative integer, got -1"):
        sample("dyck_path", 3, size=-1)
    with pytest.raises(TypeError, match="n must be an integer"):
        sample("dyck_path", 2.0)
    with pytest.raises(catalan.UnknownFamily):
        sample("trees", 3)


@given(st.integers(min_value=0, max_value=300), st.integers(min_value=0, max_value=2**32))
def test_arrays_hold_dyck_words(n, seed):
    for words in (sample_array(n, rng=seed)[None, :], sample_array(n, rng=seed, size=3)):
        assert words.dtype == np.uint8 and words.shape[1] == 2 * n
        assert (words.sum(axis=1) == n).all()
        assert (np.cumsum(2 * words.astype(int) - 1, axis=1) >= 0).all()


@given(st.integers(min_value=0, max_value=500), st.integers(min_value=0, max_value=2**32))
def test_corrected_coin_flips_have_exactly_n_ones(n, seed):
    bits = _arrangement(n, np.random.default_rng(seed))
    assert bits.shape == (2 * n + 1,) and int(bits.sum()) == n
    assert set(np.unique(bits).tolist()) <= {0, 1}


def test_corrected_coin_flips_are_uniform_arrangements():
    # All C(7, 3) = 35 arrangements of 3 ones and 4 zeros, equally often.
    rng = np.random.default_rng(4)
    codes = [int("".join(map(str, _arrangement(3, rng).tolist())), 2) for _ in range(35 * 60)]
    values, counts = np.unique(codes, return_counts=True)
    assert values.size == 35
    assert chisquare(counts).pvalue > ALPHA
