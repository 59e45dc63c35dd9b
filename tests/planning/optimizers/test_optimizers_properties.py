"""Properties over random problems: budget, bounds and batched equality hold for every method."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from planning import OPTIMIZERS, minimize, minimize_many
from planning.optimizers import BOUND_HANDLING


@st.composite
def problems(draw):
    name = draw(st.sampled_from(sorted(OPTIMIZERS)))
    dim = draw(st.integers(1, 4))
    low = np.array(draw(st.lists(st.floats(-1e3, 1e3), min_size=dim, max_size=dim)))
    width = np.array(draw(st.lists(st.floats(1e-3, 1e3), min_size=dim, max_size=dim)))
    popsize = draw(st.integers(OPTIMIZERS[name].min_popsize, 12))
    budget = draw(st.integers(1, 120))
    options = {
        "bound_handling": draw(st.sampled_from(BOUND_HANDLING)),
        "synchronous": draw(st.booleans()),
    }
    seed = draw(st.integers(0, 2**32 - 1))
    return name, np.column_stack([low, low + width]), popsize, budget, options, seed


@given(problems())
def test_budget_bounds_and_lock_step_equality(problem) -> None:
    name, bounds, popsize, budget, options, seed = problem
    centre = bounds.mean(axis=1) + 0.3 * (bounds[:, 1] - bounds[:, 0])
    seen = []

    def func(X: np.ndarray) -> np.ndarray:
        seen.append(X.copy())
        return np.sum(((X - centre) / (bounds[:, 1] - bounds[:, 0])) ** 2, axis=1)

    many = minimize_many(func, bounds, method=name, runs=2, budget=budget, rng=seed,
                         popsize=popsize, **options)
    points = np.concatenate(seen)
    assert len(points) == 2 * budget
    assert np.all(points >= bounds[:, 0]) and np.all(points <= bounds[:, 1])
    child = np.random.SeedSequence(seed).spawn(2)[1]
    one = minimize(func, bounds, method=name, budget=budget, rng=child, popsize=popsize,
                   vectorized=True, **options)
    np.testing.assert_array_equal(many[1].history, one.history)
    assert many[1].nfev == one.nfev == budget
    assert np.all(np.diff(one.history) <= 0)
