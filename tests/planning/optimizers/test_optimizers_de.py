"""The differential-evolution family: agreement with scipy, crossover, ranking, proximity."""

from __future__ import annotations

import contextlib

import numpy as np
import pytest
from scipy.optimize import differential_evolution

from planning import minimize, minimize_many
from planning.optimizers import DERand, DESim, get_optimizer
from planning.optimizers.desim import proximity_weights
from planning.optimizers.rbde import RBDE, linear_rank_index, rank_probabilities

SEEDS = 10  # the medians of 10 runs differ by about 1.5 %, well inside the 10 % allowed
TARGET = 1e-8
NP = 50


def sphere(X: np.ndarray) -> np.ndarray:
    return np.sum(X**2, axis=-1)


def ackley(X: np.ndarray) -> np.ndarray:
    d = X.shape[-1]
    return (
        -20 * np.exp(-0.2 * np.sqrt(np.sum(X**2, axis=-1) / d))
        - np.exp(np.sum(np.cos(2 * np.pi * X), axis=-1) / d)
        + 20
        + np.e
    )


class _Reached(Exception):
    """Raised by the objective once a run has reached TARGET: the rest would not change its count."""


def scipy_runs(func, bounds, strategy, F, budget):
    """Evaluations to TARGET (None: never) and best of scipy's DE over SEEDS seeds: the final
    best, or the first value at or below TARGET for a run stopped there."""
    hits, finals = [], []
    for seed in range(SEEDS):
        trace: list[np.ndarray] = []

        def f(x: np.ndarray, trace: list = trace) -> np.ndarray:  # x: (D, S), scipy's layout
            values = func(x.T)
            trace.append(values)
            if values.min() <= TARGET:
                raise _Reached
            return values

        with contextlib.suppress(_Reached):
            differential_evolution(
                f, bounds, strategy=strategy, popsize=NP // len(bounds), mutation=F,
                recombination=0.9, init="random", updating="deferred", polish=False, tol=0,
                atol=0, maxiter=budget // NP - 1, rng=seed, vectorized=True,
            )
        best = np.minimum.accumulate(np.concatenate(trace))
        reached = np.flatnonzero(best <= TARGET)
        hits.append(int(reached[0]) + 1 if reached.size else None)
        finals.append(best[-1])
    return hits, np.array(finals)


def our_runs(func, bounds, method, F, budget):
    res = minimize_many(func, bounds, method=method, runs=SEEDS, budget=budget, rng=0,
                        popsize=NP, F=F, CR=0.9, bound_handling="resample")
    return [r.evaluations_to(TARGET) for r in res], np.array([r.fun for r in res])


@pytest.mark.parametrize(
    ("func", "half_width", "method", "strategy", "F", "budget"),
    [
        (sphere, 5.0, "derand", "rand1bin", 0.5, 14_000),
        (ackley, 32.768, "derand", "rand1bin", 0.5, 26_000),
        (sphere, 5.0, "debest", "best1bin", 0.7, 8_000),
        (ackley, 32.768, "debest", "best1bin", 0.7, 15_000),
    ],
    ids=["rand1bin-sphere", "rand1bin-ackley", "best1bin-sphere", "best1bin-ackley"],
)
def test_de_agrees_with_scipy_on_10d_functions(func, half_width, method, strategy, F, budget):
    bounds = [(-half_width, half_width)] * 10
    ours, _ = our_runs(func, bounds, method, F, budget)
    theirs, _ = scipy_runs(func, bounds, strategy, F, budget)
    ours_ok = [n for n in ours if n is not None]
    theirs_ok = [n for n in theirs if n is not None]
    assert len(ours_ok) >= SEEDS - 1 and abs(len(ours_ok) - len(theirs_ok)) <= 1
    ratio = np.median(ours_ok) / np.median(theirs_ok)
    assert 0.9 <= ratio <= 1.1, (np.median(ours_ok), np.median(theirs_ok))


def test_best1bin_with_f_half_stalls_on_the_sphere_as_scipys_does() -> None:
    bounds = [(-5.0, 5.0)] * 10
    ours_hits, ours = our_runs(sphere, bounds, "debest", 0.5, 10_000)
    theirs_hits, theirs = scipy_runs(sphere, bounds, "best1bin", 0.5, 10_000)
    assert ours_hits.count(None) == theirs_hits.count(None) == SEEDS
    # Both stall far above the target, at the same level (within a factor of 3).
    assert np.median(ours) > 1e-6 and np.median(theirs) > 1e-6
    assert abs(np.log10(np.median(ours) / np.median(theirs))) < 0.5
    # ... while F = 0.7 converges within the same budget.
    _, converging = our_runs(sphere, bounds, "debest", 0.7, 10_000)
    assert np.median(converging) < TARGET


def rastrigin(x: np.ndarray) -> float:
    return float(10 * x.size + np.sum(x**2 - 10 * np.cos(2 * np.pi * x)))


@pytest.mark.parametrize("name", ["debest", "derand", "rbde", "desim"])
def test_crossover_rate_is_inert_in_one_dimension(name: str) -> None:
    histories = [
        minimize(rastrigin, [(-5.12, 5.12)], method=name, budget=300, rng=3, CR=cr).history
        for cr in (0.0, 0.5, 1.0)
    ]
    for h in histories[1:]:
        np.testing.assert_array_equal(h, histories[0])
    # In two dimensions it is not inert: the test can fail.
    two = [
        minimize(rastrigin, [(-5.12, 5.12)] * 2, method=name, budget=300, rng=3, CR=cr).history
        for cr in (0.0, 1.0)
    ]
    assert not np.array_equal(two[0], two[1])


def test_linear_ranking_formula_has_the_stated_law() -> None:
    probs = rank_probabilities(10, 2.0)
    k = np.arange(10)
    np.testing.assert_allclose(probs, (2 * (10 - k) - 1) / 100)
    u = np.random.default_rng(0).random(400_000)
    freq = np.bincount(linear_rank_index(u, 10, 2.0), minlength=10) / u.size
    np.testing.assert_allclose(freq, probs, atol=0.003)
    for beta in (1.0, 1.5):
        freq = np.bincount(linear_rank_index(u, 7, beta), minlength=7) / u.size
        np.testing.assert_allclose(freq, rank_probabilities(7, beta), atol=0.003)
    np.testing.assert_allclose(rank_probabilities(7, 1.0), np.full(7, 1 / 7))


def _told(cls, runs: int, values: np.ndarray, **options):
    opt = cls([(0.0, 1.0)], popsize=len(values), rng=1, runs=runs, **options)
    x = opt.ask()
    opt.tell(x, np.broadcast_to(values, x.shape[:2]))
    return opt


def test_rbde_draws_ranked_indices_redrawing_on_collision() -> None:
    values = np.array([5.0, 0.0, 9.0, 3.0, 7.0, 1.0, 8.0, 2.0, 6.0, 4.0])
    rank = np.argsort(np.argsort(values, kind="stable"), kind="stable")
    probs = rank_probabilities(10, 2.0)
    opt = _told(RBDE, 4000, values)
    picks = opt._draw_indices(np.arange(10))  # (runs, 10 targets, 3)
    assert np.all(picks != np.arange(10)[None, :, None])
    assert np.all(picks[..., 0] != picks[..., 1]) and np.all(picks[..., 1] != picks[..., 2])
    assert np.all(picks[..., 0] != picks[..., 2])
    for i in (1, 2, 7):  # the best, the worst, a middle member as target
        freq = np.bincount(picks[:, i, 0], minlength=10) / picks.shape[0]
        expected = np.where(np.arange(10) == i, 0.0, probs[rank])
        np.testing.assert_allclose(freq, expected / expected.sum(), atol=0.02)
    # Ranking the base only: the differential indices are uniform.
    base = _told(RBDE, 4000, values, ranked="base")._draw_indices(np.arange(10))
    freq = np.bincount(base[:, 1, 2], minlength=10) / base.shape[0]
    assert freq[1] == 0 and np.ptp(freq[np.arange(10) != 1]) < 0.04


def test_desim_prefers_close_members() -> None:
    opt = _told(DESim, 1, np.zeros(6))
    pop = opt.population[0]
    weights = proximity_weights(pop, np.arange(6))
    assert np.all(weights[0, np.arange(6), np.arange(6)] == 0)
    d = np.abs(pop[0, :, 0][:, None] - pop[0, :, 0][None])
    for i in range(6):
        others = np.flatnonzero(np.arange(6) != i)
        closer = others[np.argsort(d[i, others])]
        assert np.all(np.diff(weights[0, i, closer]) <= 1e-12)


def test_acceptance_rule_matters_on_a_plateau() -> None:
    flat = lambda X: np.zeros(len(X))  # noqa: E731
    for rule, moves in (("<=", True), ("<", False)):
        opt = get_optimizer("derand")([(0, 1)], popsize=6, budget=60, rng=0, runs=None,
                                      acceptance=rule)
        first = None
        while not opt.stop():
            x = opt.ask()
            opt.tell(x, flat(x))
            if first is None:
                first = opt.population[0]
        assert (not np.array_equal(opt.population[0], first)) == moves


def test_midpoint_rule_is_the_default_for_de() -> None:
    assert DERand.all_defaults()["bound_handling"] == "midpoint"
    assert DERand.all_defaults()["acceptance"] == "<="
