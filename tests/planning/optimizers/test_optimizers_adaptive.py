"""SaDE's strategy and crossover-rate adaptation; UMSSADE's underestimate and bookkeeping."""

from __future__ import annotations

import numpy as np
import pytest

from planning.optimizers import SaDE, UMSSaDE
from planning.optimizers._sampling import roulette, truncated_normal, weighted_distinct
from planning.optimizers.umssade import underestimate


def rastrigin(X: np.ndarray) -> np.ndarray:
    return 10 * X.shape[-1] + np.sum(X**2 - 10 * np.cos(2 * np.pi * X), axis=-1)


def drive(opt, func, generations: int) -> list[np.ndarray]:
    """Run the initial population and ``generations`` generations; probabilities after each."""
    x = opt.ask()
    opt.tell(x, func(x.reshape(-1, x.shape[-1])).reshape(x.shape[:-1]))
    probs = []
    for _ in range(generations):
        x = opt.ask()
        opt.tell(x, func(x.reshape(-1, x.shape[-1])).reshape(x.shape[:-1]))
        probs.append(opt.strategy_probabilities)
    return probs


@pytest.mark.parametrize("cls", [SaDE, UMSSaDE])
def test_strategy_probabilities_move_after_the_learning_period_and_stay_positive(cls) -> None:
    lp = 50  # the reference's learning period (the default)
    opt = cls([(-5.12, 5.12)] * 3, popsize=10, rng=7, runs=4)
    probs = np.array(drive(opt, rastrigin, 3 * lp))  # (generations, runs, 4)
    np.testing.assert_array_equal(probs[: lp - 1], 0.25)
    after = probs[lp - 1 :]
    assert np.all(np.abs(after - 0.25).max(axis=-1) > 1e-3)
    assert np.all(after > 0)
    np.testing.assert_allclose(after.sum(axis=-1), 1.0)
    crm = opt.crossover_means
    assert np.all((crm >= 0) & (crm <= 1)) and np.any(np.abs(crm[:, :3] - 0.5) > 1e-3)


def test_sade_probabilities_follow_the_success_rates() -> None:
    lp = 5
    opt = SaDE([(-5.12, 5.12)] * 2, popsize=10, rng=3, learning_period=lp)
    drive(opt, rastrigin, 2 * lp)
    ns = opt._ns_mem[0].sum(axis=0)
    nf = opt._nf_mem[0].sum(axis=0)
    assert ns.sum() + nf.sum() == 10 * lp
    rate = np.where(ns + nf > 0, ns / np.maximum(ns + nf, 1), 0.0)
    score = rate + 0.01
    np.testing.assert_allclose(opt.strategy_probabilities, score / score.sum())


def test_truncated_normal_and_roulette_laws() -> None:
    rng = np.random.default_rng(0)
    u = rng.random(200_000)
    values = truncated_normal(np.full(u.shape, 0.95), 0.1, 0.0, 1.0, u)
    assert values.min() >= 0 and values.max() <= 1
    rejected = rng.normal(0.95, 0.1, 600_000)
    rejected = rejected[(rejected >= 0) & (rejected <= 1)]
    assert abs(values.mean() - rejected.mean()) < 2e-3
    w = np.array([0.1, 0.0, 0.6, 0.3])
    freq = np.bincount(roulette(np.broadcast_to(w, (u.size, 4)), u), minlength=4) / u.size
    np.testing.assert_allclose(freq, w, atol=0.005)
    picks = weighted_distinct(np.broadcast_to(w, (1, 50_000, 4)), rng.random((1, 50_000, 2)))
    assert np.all(picks[..., 0] != picks[..., 1]) and not np.any(picks == 1)
    # second pick given first = 2 follows the weights left, renormalised: 0.1 / 0.4, 0.3 / 0.4
    second = picks[0, picks[0, :, 0] == 2, 1]
    assert abs(np.mean(second == 3) - 0.75) < 0.02


def test_underestimate_is_exact_at_a_lone_point_and_grows_with_points() -> None:
    low, width = np.array([0.0]), np.array([1.0])
    rng = np.random.default_rng(1)
    pts = rng.random((1, 30, 1))
    vals = np.sin(6 * pts[..., 0])
    order = np.argsort(vals[0])
    first = np.r_[order[0], order[-1], order[1:9]]  # the first ten hold the min and the max
    rest = np.setdiff1d(np.arange(30), first)
    pts, vals = pts[:, np.r_[first, rest]], vals[:, np.r_[first, rest]]
    cand = rng.random((1, 200, 1))
    h_small = underestimate(cand, pts[:, :10], vals[:, :10], low, width)
    h_large = underestimate(cand, pts, vals, low, width)
    # more support vectors can only raise the max, for the same shift C (same min and max)
    assert np.all(h_large >= h_small) and np.any(h_large > h_small)
    one = underestimate(pts[:, :1], pts[:, :1], vals[:, :1], low, width)
    np.testing.assert_allclose(one, vals[:, :1])
    nonfinite = underestimate(cand, pts, np.where(vals > 0, np.inf, vals), low, width)
    assert np.all(np.isfinite(nonfinite))


def test_umssade_evaluates_one_trial_per_target_and_credits_one_strategy() -> None:
    opt = UMSSaDE([(-5.12, 5.12)] * 2, popsize=10, rng=2, learning_period=50)
    drive(opt, rastrigin, 1)
    assert opt.nfev == 20 and opt._arch_n == 20
    assert opt._ns_mem[0, 0].sum() + opt._nf_mem[0, 0].sum() == 10


def test_one_dimensional_underestimate_equals_the_direct_formula() -> None:
    from planning.optimizers.umssade import _to_simplex, _underestimate_1d, _underestimate_direct

    rng = np.random.default_rng(5)
    t = np.concatenate([rng.random((3, 40)), np.zeros((3, 2)), np.ones((3, 2))], axis=1)
    tk = np.concatenate([rng.random((3, 25)), np.zeros((3, 1)), np.ones((3, 1))], axis=1)
    values = rng.random((3, 27)) + 0.5
    values[1, 3] = -np.inf  # a point without a value gives no support
    with np.errstate(divide="ignore"):
        support = values[..., None] / _to_simplex(tk[..., None])
    direct = _underestimate_direct(_to_simplex(t[..., None]), support)
    fast = _underestimate_1d(t, tk, support)
    np.testing.assert_allclose(fast, direct, rtol=1e-13)
