"""plan(): the documented equivalence with minimize + PathObjective, fields, gap, seeding, errors."""

import math
import re
import sys

import numpy as np
import pytest

from planning import (
    GridMap,
    InvalidCell,
    PathObjective,
    PathOptionError,
    benchmark_maps,
    minimize,
    optimal_path,
    plan,
)
from planning.optimizers import OPTIMIZERS, InvalidBounds, UnknownMethod
from planning.planner import ALPHA_BOUNDS, as_seed_sequence, objective_seed

MAPS = benchmark_maps()


@pytest.mark.parametrize("method", list(OPTIMIZERS))
def test_plan_is_minimize_over_path_objective(method):
    grid = MAPS["map09"]
    seq = np.random.SeedSequence(11, spawn_key=(3,))
    res = plan(grid, method=method, budget=80, rng=seq)
    f = PathObjective(grid, rng=objective_seed(np.random.SeedSequence(11, spawn_key=(3,))))
    ref = minimize(f, [ALPHA_BOUNDS], method=method, budget=80, preset="paper",
                   rng=np.random.SeedSequence(11, spawn_key=(3,)), vectorized=True)
    assert np.array_equal(res.history, ref.history)
    assert res.value == ref.fun == f.best_value
    assert res.alpha == f.best_alpha == float(ref.x[0])
    assert res.path == f.best_path
    assert res.nfev == 80 and res.method == method
    assert seq.n_children_spawned == 0  # objective_seed does not spawn


def test_fields_gap_and_history():
    grid = MAPS["map03"]
    res = plan(grid, method="derand", budget=300, rng=5)
    opt = optimal_path(grid)
    assert res.optimum == opt
    assert np.all(np.diff(res.history) <= 0) and res.history[-1] == res.value
    if res.feasible:
        assert res.length == res.value < res.penalty
        assert res.path.length == pytest.approx(res.length, rel=1e-12)
        assert res.gap == pytest.approx(res.length / opt.length - 1)
        assert res.gap >= -1e-12
        k = res.evaluations_to_feasible()
        assert res.history[k - 1] < res.penalty and (k == 1 or res.history[k - 2] >= res.penalty)
    assert plan(grid, method="derand", budget=50, rng=5, exact=False).optimum is None
    assert math.isnan(plan(grid, method="derand", budget=50, rng=5, exact=False).gap)


def test_infeasible_result_has_infinite_length_and_gap():
    blocked = np.zeros((8, 8), dtype=bool)
    blocked[2:8, 1:3] = True      # a wall that only the lowest paths pass, near-diagonal alphas
    blocked[1, 1] = blocked[0, 2] = False
    grid = GridMap.from_array(blocked)
    res = plan(grid, method="pso", budget=20, rng=0, bounds=(0.0, 0.01))
    assert not res.feasible and res.length == math.inf
    assert res.value >= res.penalty
    assert res.gap == math.inf or math.isnan(res.gap)
    assert res.evaluations_to_feasible() is None


def test_seeds_int_sequence_generator():
    grid = MAPS["map02"]
    a = plan(grid, budget=60, rng=7)
    b = plan(grid, budget=60, rng=np.random.SeedSequence(7))
    assert np.array_equal(a.history, b.history) and a.alpha == b.alpha
    g1 = plan(grid, budget=60, rng=np.random.default_rng(3))
    g2 = plan(grid, budget=60, rng=np.random.default_rng(3))
    assert np.array_equal(g1.history, g2.history)
    assert as_seed_sequence(np.random.default_rng(3)).entropy == as_seed_sequence(
        np.random.default_rng(3)).entropy


def test_options_and_errors():
    grid = MAPS["map07"]
    res = plan(grid, method="pso", budget=40, rng=1, constriction=True, collision="node",
               random="common", n_samples=2)
    assert res.nfev == 40
    with pytest.raises(UnknownMethod, match="choose one of"):
        plan(grid, method="nope")
    with pytest.raises(ValueError, match="unknown option"):
        plan(grid, method="pso", budget=10, bogus=1)
    with pytest.raises(ValueError, match="collision model"):
        plan(grid, budget=10, collision="pixel")


@pytest.mark.parametrize("bounds", [(-1, 1), (3, 1), (0, math.inf), (0, math.nan), (1,), "ab"])
def test_bad_alpha_bounds_raise_before_any_run(bounds, monkeypatch):
    # alpha >= 0: a box reaching below 0 used to start and die at its first negative alpha
    grid = MAPS["map01"]

    def no_run(*args, **kwargs):  # pragma: no cover - must not be reached
        msg = "plan() started a run"
        raise AssertionError(msg)

    module = sys.modules["planning.planner"]
    monkeypatch.setattr(module, "minimize", no_run)
    monkeypatch.setattr(module, "tune", no_run)
    with pytest.raises(InvalidBounds, match=r"bounds must (satisfy 0 <= low < high|be two)"):
        plan(grid, method="pso", budget=20, rng=0, bounds=bounds)


def test_start_and_goal_are_query_arguments():
    grid = GridMap.from_text("....\n.##.\n#...")  # the default start (0, 0) is blocked
    with pytest.raises(InvalidCell, match=r"^start \(0, 0\) is a blocked cell \(the map's "
                       r"default start: pass start=\(x, y\), a free cell\)$"):
        plan(grid, budget=20, rng=0)
    res = plan(grid, start=(1, 0), goal=(3, 0), budget=20, rng=0, exact=True)
    assert res.feasible and res.nodes[0] == (1, 0) and res.nodes[-1] == (3, 0)
    assert res.optimum.feasible and res.optimum.nodes[0] == (1, 0)
    for start, goal, fragment in [((1, 0), (5, 0), "goal (5, 0) is outside the map"),
                                  ((1, 1), (3, 0), "start (1, 1) is a blocked cell")]:
        with pytest.raises(InvalidCell, match=re.escape(fragment)):
            plan(grid, start=start, goal=goal, budget=20, rng=0)
    with pytest.raises(PathOptionError, match="start must be a pair of integers"):
        plan(grid, start=(1.5, 0), budget=20)


def test_default_query_is_unchanged_by_explicit_corners():
    grid = benchmark_maps()["map05"]
    a = plan(grid, method="pso", budget=100, rng=4)
    b = plan(grid, method="pso", budget=100, rng=4, start=(0, 0), goal=(49, 49), legs=1)
    assert a.value == b.value and a.path == b.path and (a.history == b.history).all()
