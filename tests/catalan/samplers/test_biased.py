"""Parque's biased sampler: validity (the L_n fix), the plain equations, the support."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from catalan import LukasiewiczState, LukasiewiczWord, catalan_number, sample_lukasiewicz
from catalan.samplers.biased import _BLOCK_WORDS


def is_lukasiewicz(word) -> bool:
    n = len(word)
    prefix = 0
    for i, t in enumerate(word):
        if t < 0:
            return False
        prefix += t - 1
        if i < n - 1 and prefix < 0:
            return False
    return prefix == -1


def plain_sampler(n, alpha, r):
    """The equations of the issue, with the clamp L_i = min(1 - sgn(S_i), U_i)."""
    s, u, word = 0, n - 1, []
    for i in range(1, n + 1):
        lower = min(1 - (1 if s > 0 else 0), u)
        lam = r[i - 1] * ((i - 1) / n) ** alpha
        t = math.floor(lower + lam * (u - lower) + 0.5)
        word.append(t)
        u -= t
        s += t - 1
    return word


def all_words(n):
    """Every Lukasiewicz word of n entries (brute force over compositions)."""
    out = []
    stack = [()]
    while stack:
        prefix = stack.pop()
        if len(prefix) == n:
            if is_lukasiewicz(prefix):
                out.append(prefix)
            continue
        used = sum(prefix)
        stack.extend((*prefix, t) for t in range(n - used))
    return set(out)


@pytest.mark.parametrize("n", range(1, 10))
def test_bounds_admit_exactly_the_lukasiewicz_words(n):
    """Exhaustive over every choice inside the bounds: all completions are valid, all are reached.

    This proves the L_n fix for n < 10 whatever r and alpha: every word the sampler can output
    is an entry-by-entry choice in [L_i, U_i], and those are exactly the C_{n-1} words.
    """
    words = set()
    stack = [((), LukasiewiczState.start(n))]
    while stack:
        prefix, state = stack.pop()
        if state.done:
            words.add(prefix)
            continue
        lower, upper = state.bounds()
        assert lower <= upper  # never empty: the clamp fixes the paper's L_n = 1 > U_n = 0
        if state.position == n:
            assert (lower, upper) == (0, 0)
        stack.extend(((*prefix, t), state.advance(t)) for t in range(lower, upper + 1))
    assert words == all_words(n)
    assert len(words) == catalan_number(n - 1)


@given(n=st.integers(1, 300), alpha=st.one_of(st.floats(0, 60), st.just(math.inf)),
       seed=st.integers(0, 2**32 - 1))
def test_every_output_is_a_valid_word(n, alpha, seed):
    words = sample_lukasiewicz(n, alpha, rng=seed, size=40)
    assert words.shape == (40, n) and words.dtype == np.int64
    assert (words[:, -1] == 0).all()
    assert (words.sum(axis=1) == n - 1).all()
    assert (words >= 0).all()
    prefix = np.cumsum(words - 1, axis=1)
    assert (prefix[:, :-1] >= 0).all()


@pytest.mark.parametrize("n", [1, 2, 7, 30])
def test_batch_matches_plain_equations_and_state_stepping(n):
    alphas = np.linspace(0.0, 4.0, 64)
    words = sample_lukasiewicz(n, alphas, rng=9, size=64)
    r = np.random.default_rng(9).random((n, 64))
    for j, alpha in enumerate(alphas):
        assert words[j].tolist() == plain_sampler(n, alpha, r[:, j])
        state = LukasiewiczState.start(n)
        stepped = []
        for i in range(n):
            t = state.draw(r[i, j], alpha)
            stepped.append(t)
            state = state.advance(t)
        assert stepped == words[j].tolist()


def test_blocks_continue_the_stream():
    n, k = 5, _BLOCK_WORDS + 10
    words = sample_lukasiewicz(n, 1.5, rng=3, size=k)
    gen = np.random.default_rng(3)
    first = gen.random((n, _BLOCK_WORDS))
    rest = gen.random((n, 10))
    assert words[0].tolist() == plain_sampler(n, 1.5, first[:, 0])
    assert words[-1].tolist() == plain_sampler(n, 1.5, rest[:, -1])


def test_single_word_is_a_lukasiewicz_word_object():
    word = sample_lukasiewicz(12, 0.8, rng=5)
    assert isinstance(word, LukasiewiczWord)
    assert list(word.degrees) == sample_lukasiewicz(12, 0.8, rng=5, size=1)[0].tolist()
    assert list(word.degrees) == plain_sampler(12, 0.8, np.random.default_rng(5).random(12))


def test_scalar_and_vector_alpha_agree():
    a = sample_lukasiewicz(20, 0.6, rng=1, size=300)
    b = sample_lukasiewicz(20, np.full(300, 0.6), rng=1, size=300)
    assert np.array_equal(a, b)
    c = sample_lukasiewicz(20, [0.6, 0.1, 5.0], rng=1, size=3)
    r = np.random.default_rng(1).random((20, 3))  # entry-major within a block
    assert [plain_sampler(20, al, r[:, j]) for j, al in enumerate([0.6, 0.1, 5.0])] == c.tolist()


def test_support_alpha_zero_is_all_words():
    n = 5
    seen = {tuple(w) for w in sample_lukasiewicz(n, 0.0, rng=2, size=20000).tolist()}
    assert seen == all_words(n)


def reachable(n, alpha):
    """Words the sampler can output for this alpha (some r_i in [0, 1) for every entry)."""
    out = set()
    for word in all_words(n):
        state, ok = LukasiewiczState.start(n), True
        for i, t in enumerate(word):
            lower, upper = state.bounds()
            reach = (i / n) ** alpha * (upper - lower)  # sup of lambda (U - L), not attained
            if t != lower and not t - lower < reach + 0.5:
                ok = False
                break
            state = state.advance(t)
        if ok:
            out.add(word)
    return out


@pytest.mark.parametrize("alpha", [1e-3, 0.5, 1.0, 3.0])
def test_support_for_positive_alpha(alpha):
    n = 6
    words = sample_lukasiewicz(n, alpha, rng=4, size=40000)
    assert (words[:, 0] == 1).all()  # the factor (0/n)**alpha is 0: the root has one child
    seen = {tuple(w) for w in words.tolist()}
    predicted = reachable(n, alpha)
    assert seen == predicted
    assert {w for w in all_words(n) if w[0] == 1} >= predicted
    if alpha == 1e-3:  # the union over alpha > 0: every word with t_1 = 1
        assert len(predicted) == catalan_number(n - 2)


def test_small_alpha_climbs_first_large_alpha_hugs_the_diagonal():
    n = 40
    excess = {}
    for alpha in (0.05, 1.0, 20.0):
        words = sample_lukasiewicz(n, alpha, rng=0, size=2000)
        heights = np.cumsum(words, axis=1)[:, :-1] - np.arange(1, n)
        excess[alpha] = float(heights.mean())
    assert excess[0.05] > excess[1.0] > excess[20.0]
    assert excess[20.0] < 0.5
    assert (sample_lukasiewicz(n, math.inf, rng=0, size=5)[:, :-1] == 1).all()


def test_zero_size():
    assert sample_lukasiewicz(4, 1.0, size=0).shape == (0, 4)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        (dict(n_nodes=0, alpha=1.0), ValueError, "n_nodes must be at least 1.*got 0"),
        (dict(n_nodes=-2, alpha=1.0), ValueError, "got -2"),
        (dict(n_nodes=2.5, alpha=1.0), TypeError, "n_nodes must be an integer, got 2.5"),
        (dict(n_nodes=True, alpha=1.0), TypeError, "bool"),
        (dict(n_nodes=3, alpha=-0.5), ValueError, "alpha must be >= 0.*-0.5"),
        (dict(n_nodes=3, alpha=math.nan), ValueError, "NaN not.*nan"),
        (dict(n_nodes=3, alpha=[1.0, -1.0], size=2), ValueError, r"-1.0 at index \(1,\)"),
        (dict(n_nodes=3, alpha="x"), TypeError, "'x'"),
        (dict(n_nodes=3, alpha=True), TypeError, "boolean"),
        (dict(n_nodes=3, alpha=1.0, size=-1), ValueError, "size must be a non-negative"),
        (dict(n_nodes=3, alpha=1.0, size=2.0), TypeError, "size must be an integer"),
        (dict(n_nodes=3, alpha=[1.0, 2.0]), ValueError, r"size=None.*shape \(2,\)"),
        (dict(n_nodes=3, alpha=[1.0, 2.0], size=3), ValueError, r"shape \(2,\).*\(3,\)"),
    ],
)
def test_bad_input(kwargs, error, match):
    with pytest.raises(error, match=match):
        sample_lukasiewicz(**kwargs)


def test_state_validation():
    with pytest.raises(ValueError, match="not a sampler state"):
        LukasiewiczState(4, position=2, excess=1, remaining=2)
    state = LukasiewiczState.start(3)
    with pytest.raises(ValueError, match=r"entry 1 must be in \[1, 2\]; got 3"):
        state.advance(3)
    done = state.advance(2).advance(0).advance(0)
    assert done.done and done.excess == -1
    with pytest.raises(ValueError, match="complete"):
        done.bounds()


def test_paper_sampler_is_a_deprecated_alias(monkeypatch):
    import importlib
    import sys

    import catalan.samplers.biased as new

    monkeypatch.delitem(sys.modules, "catalan.paper_sampler", raising=False)
    with pytest.warns(DeprecationWarning, match=r"moved to catalan\.samplers\.biased"):
        old = importlib.import_module("catalan.paper_sampler")
    assert old.__all__ and all(getattr(old, name) is getattr(new, name) for name in old.__all__)


# -- the two readings of the index: offset=1 ((i - 1)/n, default) and offset=0 (i/n) ----------

def plain_sampler_offset(n, alpha, r, offset):
    s, u, word = 0, n - 1, []
    for i in range(1, n + 1):
        lower = min(1 - (1 if s > 0 else 0), u)
        lam = r[i - 1] * ((i - offset) / n) ** alpha
        t = math.floor(lower + lam * (u - lower) + 0.5)
        word.append(t)
        u -= t
        s += t - 1
    return word


def test_offsets_by_hand():
    # n = 4, alpha = 0.5, r_1 = 0.99: entry 1 has L = 1, U = 3.
    # offset 1: factor (0/4)^0.5 = 0, t_1 = floor(1 + 0 + 0.5) = 1
    # offset 0: factor (1/4)^0.5 = 0.5, t_1 = floor(1 + 0.99 * 0.5 * 2 + 0.5) = floor(2.49) = 2,
    #   then S = 1, U = 1, L = 0: entry 2 factor (2/4)^0.5, lam = 0.99 * 0.7071 = 0.700,
    #   t_2 = floor(0 + 0.700 * 1 + 0.5) = 1; entry 3: S = 1, U = 0 -> 0; entry 4 -> 0.
    r = [0.99, 0.99, 0.99, 0.99]
    assert plain_sampler_offset(4, 0.5, r, 1) == [1, 1, 1, 0]
    assert plain_sampler_offset(4, 0.5, r, 0) == [2, 1, 0, 0]
    state = LukasiewiczState.start(4)
    assert state.draw(0.99, 0.5) == 1 and state.draw(0.99, 0.5, offset=0) == 2
    assert state.factor(0.5, offset=0) == 0.5 and state.factor(0.5) == 0.0
    # alpha = 0: 0 ** 0 == 1 under offset 1, so both readings give lam = r
    assert state.factor(0.0) == state.factor(0.0, offset=0) == 1.0


@pytest.mark.parametrize("n", [1, 2, 7, 30])
@pytest.mark.parametrize("offset", [0, 1])
def test_batch_matches_plain_equations_for_both_offsets(n, offset):
    alphas = np.linspace(0.0, 4.0, 64)
    words = sample_lukasiewicz(n, alphas, rng=9, size=64, offset=offset)
    r = np.random.default_rng(9).random((n, 64))
    for j, alpha in enumerate(alphas):
        assert words[j].tolist() == plain_sampler_offset(n, alpha, r[:, j], offset)
        state, stepped = LukasiewiczState.start(n), []
        for i in range(n):
            stepped.append(state.draw(r[i, j], alpha, offset=offset))
            state = state.advance(stepped[-1])
        assert stepped == words[j].tolist()
    if offset == 1:
        assert np.array_equal(words, sample_lukasiewicz(n, alphas, rng=9, size=64))


@given(n=st.integers(1, 200), alpha=st.one_of(st.floats(0, 60), st.just(math.inf)),
       seed=st.integers(0, 2**32 - 1))
def test_offset_zero_outputs_valid_words(n, alpha, seed):
    words = sample_lukasiewicz(n, alpha, rng=seed, size=20, offset=0)
    assert all(is_lukasiewicz(w) for w in words.tolist())


def test_offset_zero_support_grows_to_every_word():
    n = 6
    words = sample_lukasiewicz(n, 1e-3, rng=4, size=40000, offset=0)
    assert {tuple(w) for w in words.tolist()} == all_words(n)  # t_1 is free: all C_5 = 42
    assert len(all_words(n)) == catalan_number(n - 1)
    big = sample_lukasiewicz(n, 3.0, rng=4, size=5000, offset=0)
    assert (big[:, 0] == 1).all()  # (1/6)^3 * 4 < 0.5: the first entry stays at L_1


@pytest.mark.parametrize(("offset", "error"), [(2, ValueError), (-1, ValueError),
                                               (0.0, TypeError), (True, TypeError),
                                               ("1", TypeError)])
def test_bad_offset(offset, error):
    with pytest.raises(error, match="offset"):
        sample_lukasiewicz(5, 1.0, offset=offset)
    with pytest.raises(error, match="offset"):
        LukasiewiczState.start(5).draw(0.5, 1.0, offset=offset)


# -- the one climb loop: the paper's bounds, rectangles, a column per word --------------------
def _general(r, targets, total, table, index):
    """climb_block forced through its general bounds (a target column per word)."""
    from catalan.samplers.biased import climb_block
    k = r.shape[1]
    return climb_block(r, np.repeat(targets[:, None], k, axis=1), np.full(k, total), table,
                       index)


@pytest.mark.parametrize("n", [1, 2, 3, 8, 33])
@pytest.mark.parametrize("offset", [0, 1])
def test_paper_bounds_equal_the_general_bounds_bit_for_bit(n, offset):
    from catalan.samplers.biased import climb_block, factor_table, lukasiewicz_targets
    gen = np.random.default_rng(n + 10 * offset)
    r = gen.random((n, 300))
    alphas = np.concatenate([gen.exponential(2.0, 297), [0.0, np.inf, 1.0]])
    for al in (alphas, np.full(300, 0.7)):
        table, index = factor_table(n, n, al, offset)
        paper = climb_block(r.copy(), lukasiewicz_targets(n), n - 1, table, index)
        general = _general(r.copy(), lukasiewicz_targets(n), n - 1, table, index)
        assert paper.tobytes() == general.tobytes()
        assert (paper[-1] == 0).all() and (paper.sum(axis=0) == n - 1).all()


def test_a_column_per_word_equals_one_call_per_word():
    """Per-word targets, totals and factors (what routes' legs use) run each word's own loop."""
    from catalan.samplers.biased import climb_block
    gen = np.random.default_rng(5)
    n, k = 9, 40
    r = gen.random((n, k))
    totals = gen.integers(0, 30, k)
    targets = np.sort(gen.integers(0, 30, (n, k)), axis=0).astype(float)
    targets[-1] = totals  # the last entry completes the sum
    table = gen.random((n, k))
    together = climb_block(r.copy(), targets, totals, table, None)
    indexed = climb_block(r.copy(), targets, totals, table, np.arange(k))
    assert together.tobytes() == indexed.tobytes()
    for j in range(k):
        alone = climb_block(r[:, j:j + 1].copy(), targets[:, j], int(totals[j]),
                            table[:, j:j + 1], None)
        assert together[:, j].tobytes() == alone[:, 0].tobytes()
        assert together[:, j].sum() == totals[j]


def test_on_row_stops_the_loop_in_both_bounds():
    from catalan.samplers.biased import climb_block, factor_table, lukasiewicz_targets
    r = np.random.default_rng(1).random((6, 4))
    table, index = factor_table(6, 6, np.array([0.5]), 1)
    for targets, total in ((lukasiewicz_targets(6), 5), (np.arange(1.0, 7.0) * 2, 12)):
        rows = []
        out = climb_block(r.copy(), targets, total, table, index,
                          lambda i, row, rows=rows: rows.append(i) or i < 2)
        assert rows == [0, 1, 2]
        assert out[3:].tobytes() == r[3:].tobytes()  # left as uniforms


@pytest.mark.parametrize("n", [1, 2, 9, 40])
def test_climb_word_is_climb_block_for_one_word(n):
    """The plain-Python twin (planning's small batches) gives the loop's entries bit for bit."""
    from catalan.samplers.biased import (
        climb_block,
        climb_word,
        factor_table,
        lukasiewicz_targets,
    )
    gen = np.random.default_rng(n)
    k = 64
    r = gen.random((n, k))
    alphas = np.concatenate([gen.exponential(2.0, k - 2), [0.0, np.inf]])
    table, index = factor_table(n, n, alphas, 1)
    b = 3 * n
    x = np.arange(1, n + 1)
    rect = (-((-x * b) // max(n - 1, 1))).astype(np.float64) if n > 1 else np.array([float(b)])
    for targets, total in ((lukasiewicz_targets(n), n - 1), (rect, b)):
        block = climb_block(r.copy(), targets, total, table, index)
        for j in range(k):
            word = climb_word(r[:, j].tolist(), targets.tolist(), total,
                              table[:, index[j]].tolist())
            assert word == block[:, j].astype(np.int64).tolist()
