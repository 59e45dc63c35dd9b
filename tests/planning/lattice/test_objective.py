"""PathObjective: scores ordered feasible < infeasible, progress rewarded, shapes, randomness."""

import math

import numpy as np
import pytest

from planning import GridMap, PathObjective, PathOptionError, sample_paths


def random_grid(n, density, seed):
    rng = np.random.default_rng(seed)
    blocked = rng.random((n, n)) < density
    blocked[0, 0] = blocked[-1, -1] = False
    return GridMap.from_array(blocked)


GRID = random_grid(15, 0.04, 2)


def test_common_scores_follow_sample_paths_and_are_ordered():
    alphas = np.linspace(0.0, 3.0, 150)
    scores, firsts, lengths = [], [], []
    for alpha in alphas:
        f = PathObjective(GRID, random="common", rng=7)
        scores.append(f(alpha))
        path = sample_paths(GRID, alpha, size=1, rng=7)  # the same stream of uniforms
        firsts.append(int(path.first_collision[0]))
        lengths.append(float(path.lengths[0]))
    scores, firsts = np.array(scores), np.array(firsts)
    feasible = firsts < 0
    assert 0 < feasible.sum() < len(alphas)
    assert np.allclose(scores[feasible], np.array(lengths)[feasible])
    penalty = PathObjective(GRID).penalty
    assert scores[feasible].max() < penalty < scores[~feasible].min()
    # infeasible: strictly better the further the path got
    inf_first, inf_score = firsts[~feasible], scores[~feasible]
    for i in range(len(inf_first)):
        for j in range(len(inf_first)):
            if inf_first[i] > inf_first[j]:
                assert inf_score[i] < inf_score[j]
            elif inf_first[i] == inf_first[j]:
                assert inf_score[i] == inf_score[j]


def test_penalty_exceeds_every_feasible_length():
    empty = GridMap.from_array(np.zeros((12, 7), dtype=bool))
    f = PathObjective(empty, path_class="monotone", n_samples=1, rng=0)
    batch = sample_paths(empty, np.linspace(0, 5, 2000), size=2000, rng=1, path_class="monotone")
    assert batch.lengths.max() < f.penalty == 6 + 11 + 1


@pytest.mark.parametrize(
    ("shape", "out"),
    [((), ()), ((1,), ()), ((5,), (5,)), ((5, 1), (5,)), ((3, 4, 1), (3, 4)), ((2, 3), (2, 3))],
)
def test_shapes(shape, out):
    f = PathObjective(GRID, random="common", rng=1)
    x = np.full(shape, 0.4)
    value = f(x)
    if out == ():
        assert isinstance(value, float)
    else:
        assert value.shape == out
        assert np.all(value == f(0.4))
    assert f.n_evaluations == math.prod(shape) + (out != ())


def test_common_is_deterministic_fresh_is_reproducible():
    common = PathObjective(GRID, random="common", rng=3)
    alphas = np.linspace(0, 2, 40)
    assert np.array_equal(common(alphas), common(alphas[::-1])[::-1])
    f1 = PathObjective(GRID, random="fresh", rng=3)
    f2 = PathObjective(GRID, random="fresh", rng=3)
    first = f1(alphas)
    assert np.array_equal(first, f2(alphas))
    assert not np.array_equal(first, f1(alphas))  # fresh draws differ between evaluations


def test_best_path_is_tracked_and_rebuilt():
    f = PathObjective(GRID, random="common", rng=4, n_samples=3)
    values = np.concatenate([f(np.linspace(0, 3, 30)), f(np.array([[0.2], [0.9]]))])
    assert f.best_value == values.min()
    assert f.best_path is not None and f.best_path.feasible == (f.best_value < f.penalty)
    if f.best_path.feasible:
        assert f.best_path.length == pytest.approx(f.best_value)
        assert f.best_path.nodes[0] == GRID.start and f.best_path.polyline[-1] == GRID.goal
    rebuilt = f.path(f.best_alpha)
    assert rebuilt == f.best_path
    n = f.n_evaluations
    f.path(0.5)
    assert f.n_evaluations == n


def test_n_samples_takes_the_best():
    one = PathObjective(GRID, random="common", rng=5, n_samples=1)
    many = PathObjective(GRID, random="common", rng=5, n_samples=8)
    alphas = np.linspace(0, 2, 50)
    assert (many(alphas) <= one(alphas)).all()  # the first of the 8 paths is the single one


def test_bad_options():
    with pytest.raises(PathOptionError, match="random mode 'crn'"):
        PathObjective(GRID, random="crn")
    with pytest.raises(PathOptionError, match="n_samples must be an integer >= 1; got 0"):
        PathObjective(GRID, n_samples=0)
    with pytest.raises(PathOptionError, match="random='common'"):
        PathObjective(GRID).path(1.0)
    with pytest.raises(ValueError, match="alpha must be >= 0"):
        PathObjective(GRID)(-1.0)
    with pytest.raises(ValueError, match=r"alpha must be >= 0 .*at index \(1, 0\)"):
        PathObjective(GRID)(np.array([[1.0], [-1.0]]))
    with pytest.raises(ValueError, match="alpha must be >= 0"):
        PathObjective(GRID).evaluate(np.array([1.0, np.nan]))


@pytest.mark.parametrize("family", ["diagonal", "monotone"])
@pytest.mark.parametrize("n_samples", [1, 3])
def test_fresh_batch_equals_one_by_one(family, n_samples):
    # the uniforms are drawn path by path: a batch takes the numbers its alphas would take
    # one at a time (sizes on both sides of the vectorised/plain-loop threshold of 32 paths)
    alphas = np.random.default_rng(1).random(60) * 4
    batched = PathObjective(GRID, path_class=family, n_samples=n_samples, rng=11)
    single = PathObjective(GRID, path_class=family, n_samples=n_samples, rng=11)
    start = 0
    for size in (5, 1, 20, 34):
        chunk = alphas[start:start + size]
        start += size
        got = batched.evaluate(chunk)  # a 1-D batch (a (1,) array would be a scalar alpha)
        want = np.array([single(a) for a in chunk])
        assert np.array_equal(got, want)
    assert batched.best_value == single.best_value and batched.best_alpha == single.best_alpha
    assert batched.best_path == single.best_path


def test_common_stream_is_the_first_fresh_draw():
    # the common stream is path-major too: sample s is the s-th block of rows uniforms, the
    # numbers a fresh single-path objective gives its (s + 1)-th evaluation
    common = PathObjective(GRID, random="common", n_samples=3, rng=8)
    for a in np.linspace(0, 3, 12):
        fresh = PathObjective(GRID, random="fresh", rng=8)
        assert common(a) == min(fresh(a) for _ in range(3))
        assert common(a) == PathObjective(GRID, random="fresh", n_samples=3, rng=8)(a)


@pytest.mark.parametrize("method", ["sade", "pso", "desim"])
def test_minimize_vectorized_equals_one_by_one(method):
    from planning import minimize

    runs = []
    for vectorized in (True, False):
        f = PathObjective(GRID, rng=np.random.SeedSequence(5).spawn(1)[0])
        res = minimize(f, [(0.0, 10.0)], method=method, budget=95, rng=3,  # last batch cut
                       vectorized=vectorized, preset="paper")
        runs.append((res, f))
    (a, fa), (b, fb) = runs
    assert np.array_equal(a.history, b.history) and np.array_equal(a.x, b.x)
    assert a.fun == b.fun and a.nfev == b.nfev == 95
    assert fa.best_path == fb.best_path
