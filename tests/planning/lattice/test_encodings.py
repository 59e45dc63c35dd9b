"""Encodings: every parameter vector gives valid words; the paper encoding is the sampler."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from catalan import sample_lukasiewicz
from catalan.samplers.biased import climb_block, lukasiewicz_targets
from planning.errors import PathOptionError
from planning.lattice.encodings import ENCODINGS, _knot_weights, check_encoding


def words_of(enc, x, n, seed=0, offset=1):
    r = np.random.default_rng(seed).random((n, x.shape[0]))
    rr, table, index = enc.lambdas(enc.check(x), r.copy(), n, offset=offset)
    return climb_block(np.array(rr, dtype=float), lukasiewicz_targets(n), n - 1, table,
                       index).T.astype(np.int64)


def is_lukasiewicz(word):
    prefix = np.cumsum(np.asarray(word) - 1)
    return bool((np.asarray(word) >= 0).all() and prefix[-1] == -1 and (prefix[:-1] >= 0).all())


@st.composite
def encoding_and_params(draw):
    enc = ENCODINGS[draw(st.sampled_from(sorted(ENCODINGS)))]
    m = draw(st.integers(1, 6))
    if enc.kind == "knots":
        value = st.floats(0.0, 1.0)
    else:
        value = st.one_of(st.floats(0.0, 60.0), st.just(math.inf))
    x = np.array(draw(st.lists(st.lists(value, min_size=enc.dim, max_size=enc.dim),
                               min_size=m, max_size=m)))
    return enc, x


@given(pair=encoding_and_params(), n=st.integers(1, 80), seed=st.integers(0, 2**16),
       offset=st.sampled_from([0, 1]))
def test_every_parameter_vector_gives_lukasiewicz_words(pair, n, seed, offset):
    enc, x = pair
    words = words_of(enc, x, n, seed, offset)
    assert words.shape == (x.shape[0], n)
    assert all(is_lukasiewicz(w) for w in words)


@pytest.mark.parametrize("offset", [0, 1])
def test_paper_encoding_is_the_sampler(offset):
    alphas = np.linspace(0, 5, 17)
    n = 30
    ours = words_of(ENCODINGS["paper"], alphas[:, None], n, seed=3, offset=offset)
    ref = sample_lukasiewicz(n, alphas, rng=3, size=17, offset=offset)
    assert np.array_equal(ours, ref)


def test_segments_with_equal_alphas_is_the_paper():
    x = np.array([[0.7] * 5, [2.0] * 5])
    n = 23
    assert np.array_equal(words_of(ENCODINGS["segments"], x, n, seed=1),
                          sample_lukasiewicz(n, [0.7, 2.0], rng=1, size=2))


def test_segments_by_hand():
    # n = 10, five runs of two entries; alpha huge except in run 0: only entries 1, 2 may climb
    # (offset 0: entry 1 factor (1/10)^0 = 1, entry 2 (2/10)^0 = 1), the rest hug their bounds
    x = np.array([[0.0, 1e9, 1e9, 1e9, 1e9]])
    r = np.full((10, 1), 0.99)
    rr, table, index = ENCODINGS["segments"].lambdas(x, r, 10, offset=0)
    assert table[:2, 0].tolist() == [1.0, 1.0] and float(table[2:-1, 0].max()) == 0.0
    assert table[-1, 0] == 1.0  # (10/10)^alpha; entry n is forced to 0 anyway
    word = climb_block(rr.copy(), lukasiewicz_targets(10), 9, table, index)[:, 0]
    # entry 1: L = 1, U = 9: floor(1 + 0.99 * 8 + 0.5) = 9; the rest 0
    assert word.tolist() == [9, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def test_knots_are_deterministic_and_interpolate():
    enc = ENCODINGS["knots"]
    x = np.array([[0.0, 0.2, 0.4, 0.6, 0.8, 1.0]])
    a = words_of(enc, x, 26, seed=1)
    b = words_of(enc, x, 26, seed=99)  # the uniforms are not used
    assert np.array_equal(a, b)
    rr, _, _ = enc.lambdas(x, np.zeros((26, 1)), 26)
    assert rr[:, 0] == pytest.approx(np.interp(np.arange(26), np.linspace(0, 25, 6), x[0]) ** 3)
    assert _knot_weights(7, 3).sum(axis=1) == pytest.approx(np.ones(7))
    # all knots 0: lambda = 0, the path hugs its lower bounds (the diagonal)
    assert words_of(enc, np.zeros((1, 6)), 8)[0].tolist() == [1] * 7 + [0]


def test_bounds_and_checks():
    assert ENCODINGS["paper"].bounds((0.0, 10.0)) == [(0.0, 10.0)]
    assert ENCODINGS["segments"].bounds((0.0, 3.0)) == [(0.0, 3.0)] * 5
    assert ENCODINGS["knots"].bounds((0.0, 3.0)) == [(0.0, 1.0)] * 6
    with pytest.raises(PathOptionError, match="length 6"):
        ENCODINGS["knots"].check(np.zeros((2, 5)))
    with pytest.raises(PathOptionError, match=r"parameter 3 of vector 1 is 1\.5"):
        ENCODINGS["knots"].check(np.array([[0.0] * 6, [0, 0, 0, 1.5, 0, 0]]))
    with pytest.raises(PathOptionError, match="alphas are >= 0"):
        ENCODINGS["segments"].check(np.full((1, 5), -1.0))
    with pytest.raises(PathOptionError, match="choose one of knots, paper, reachable, reachable-knots, reachable-taut, segments"):
        check_encoding("nope")


def test_knot_targets_do_not_depend_on_the_batch():
    # a BLAS matrix product gave other bits for other batch sizes and thread counts
    enc = ENCODINGS["reachable-knots"]
    x = np.random.default_rng(4).random((600, enc.dim))
    t = enc.targets(x, 49)
    for j in (0, 1, 599):
        assert np.array_equal(t[:, j], enc.targets(x[j:j + 1], 49)[:, 0])
    assert np.array_equal(t[:, :513], enc.targets(x[:513], 49))
    assert t == pytest.approx(_knot_weights(49, enc.dim) @ x.T, abs=1e-15)
    assert np.array_equal(t[0], x[:, 0]) and np.array_equal(t[-1], x[:, -1])  # the end knots
