"""Every optimizer solves the 1-D sphere within the paper's budget, inside the bounds."""

from __future__ import annotations

import numpy as np
import pytest

from planning import OPTIMIZERS, minimize_many

RUNS = 20


@pytest.mark.parametrize("preset", [None, "paper"])
@pytest.mark.parametrize("name", list(OPTIMIZERS))
def test_every_optimizer_reaches_1e_6_on_the_1d_sphere(name: str, preset: str | None) -> None:
    seen = []

    def sphere(X: np.ndarray) -> np.ndarray:
        seen.append(X.copy())
        return (X[:, 0] - 1.3) ** 2

    results = minimize_many(sphere, [(-5.0, 5.0)], method=name, runs=RUNS, budget=1000, rng=8,
                            preset=preset)
    solved = sum(res.evaluations_to(1e-6) is not None for res in results)
    assert solved > RUNS // 2, f"{name}: {solved}/{RUNS}"
    points = np.concatenate(seen)
    assert points.shape == (RUNS * 1000, 1)
    assert points.min() >= -5.0 and points.max() <= 5.0
    assert all(res.nfev == 1000 and res.history.shape == (1000,) for res in results)
