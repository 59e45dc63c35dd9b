"""The particle swarms: niching on five equal minima, speciation, FER neighbours, clamping."""

from __future__ import annotations

import numpy as np
import pytest

from planning.optimizers import PSO, PSOFER, PSOSP, get_optimizer
from planning.optimizers.psosp import species_seeds

PEAKS = np.array([0.1, 0.3, 0.5, 0.7, 0.9])
ACCURACY = 1e-4  # a minimum is found when a personal best is within 1e-4 of its value


def five_minima(X: np.ndarray) -> np.ndarray:
    return -np.sin(5 * np.pi * X[..., 0]) ** 6


def minima_found(name: str, **options) -> np.ndarray:
    """How many of the five minima each of 20 runs (NP 50, 2000 evaluations) holds at the end."""
    opt = get_optimizer(name)([(0.0, 1.0)], popsize=50, budget=2000, rng=3, runs=20, **options)
    while not opt.stop():
        x = opt.ask()
        opt.tell(x, five_minima(x))
    p, pf = opt.population
    found = []
    for pos, val in zip(p[..., 0], pf):
        good = pos[val <= -1 + ACCURACY]
        found.append(sum(bool(np.any(np.abs(good - peak) < 0.02)) for peak in PEAKS))
    return np.array(found)


def test_speciation_and_fer_find_all_five_minima_where_pso_finds_few() -> None:
    psosp = minima_found("psosp", radius=0.05)
    psofer = minima_found("psofer")
    pso = minima_found("pso", preset="paper")
    assert np.sum(psosp == 5) >= 15
    assert np.sum(psofer == 5) >= 15
    assert np.sum(pso == 5) <= 3 and 1.5 <= pso.mean() <= 3.5


def test_species_are_formed_from_personal_bests_within_the_radius() -> None:
    rng = np.random.default_rng(0)
    p = rng.random((3, 30, 2))
    pf = rng.random((3, 30))
    seed, rank = species_seeds(p, pf, 0.2)
    for r in range(3):
        seeds = np.flatnonzero(seed[r] == np.arange(30))
        assert np.all(rank[r, seeds] == 0)
        # a seed is never within the radius of a better seed
        for s in seeds:
            better = seeds[pf[r, seeds] < pf[r, s]]
            assert np.all(np.linalg.norm(p[r, better] - p[r, s], axis=1) > 0.2)
        # every member is within the radius of its seed, which is not worse
        assert np.all(np.linalg.norm(p[r] - p[r, seed[r]], axis=1) <= 0.2)
        assert np.all(pf[r, seed[r]] <= pf[r])
    one, _ = species_seeds(p, pf, np.inf)
    np.testing.assert_array_equal(one, np.argmin(pf, axis=1)[:, None].repeat(30, axis=1))


def _trajectory(cls, **options) -> np.ndarray:
    opt = cls([(-3.0, 3.0), (-1.0, 2.0)], popsize=8, budget=48, rng=9, **options)
    asked = []
    while not opt.stop():
        x = opt.ask()
        asked.append(x)
        opt.tell(x, np.sum(x**2, axis=1) + np.cos(3 * x[:, 0]))
    return np.concatenate(asked)


def test_infinite_radius_reduces_psosp_to_constricted_gbest_pso() -> None:
    ours = _trajectory(PSOSP, radius=np.inf)
    gbest = _trajectory(PSO, constriction=True)
    np.testing.assert_allclose(ours, gbest, rtol=1e-12, atol=1e-12)
    assert not np.allclose(_trajectory(PSOSP, radius=0.05), gbest)


@pytest.mark.parametrize(("cls", "vmax"), [(PSO, 1.0), (PSOFER, 0.5), (PSOSP, 1.0)])
def test_velocities_are_clamped_to_the_documented_vmax(cls, vmax: float) -> None:
    width = np.array([6.0, 3.0])
    opt = cls([(-3.0, 3.0), (-1.0, 2.0)], popsize=10, rng=4, preset="paper")
    assert opt.options["vmax"] == vmax
    for _ in range(30):
        x = opt.ask()
        opt.tell(x, -np.sum(x**2, axis=1))  # a maximum seeker: drives particles to the walls
        assert np.all(np.abs(opt._v) <= vmax * width)


@pytest.mark.parametrize("rule", ["zero", "keep"])
def test_clipped_components_lose_their_velocity(rule: str) -> None:
    opt = PSO([(-3.0, 3.0), (-1.0, 2.0)], popsize=10, rng=4, preset="paper", bound_velocity=rule)
    clipped_velocities = []
    x = opt.ask()
    opt.tell(x, -np.sum(x**2, axis=1))
    for _ in range(20):
        before = opt._x.copy()
        x = opt.ask()
        on_wall = (opt._x == opt._low) | (opt._x == opt._high)
        newly = on_wall & (opt._x != before)  # clipped in this step (landing there has P = 0)
        clipped_velocities.append(opt._v[newly])
        opt.tell(x, -np.sum(x**2, axis=1))
    clipped = np.concatenate(clipped_velocities)
    assert clipped.size > 10
    assert np.all(clipped == 0) == (rule == "zero")


def test_species_size_cap_reinitialises_the_extra_members() -> None:
    capped = _trajectory(PSOSP, pmax=2, radius=1.0)
    free = _trajectory(PSOSP, radius=1.0)
    assert not np.allclose(capped, free)
    assert np.all(capped >= [-3.0, -1.0]) and np.all(capped <= [3.0, 2.0])
