"""Costs against hand-computed values; the cost search never worse, never colliding."""

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from planning import GridMap, PathOptionError, anyangle_path, plan
from planning.search.backbone import path_free
from planning.search.cost_search import improve_path
from planning.search.costs import clearance_map, path_cost

_spec = importlib.util.spec_from_file_location(
    "_pathcheck", Path(__file__).parents[1].joinpath("_pathcheck.py"))
oracle = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(oracle)

OPEN = GridMap.from_text("\n".join(["......."] * 5))  # 7 x 5, the frame blocked


def test_length_and_turns_by_hand():
    assert path_cost(OPEN, [(0, 0), (3, 4)]) == 5.0
    assert path_cost(OPEN, [(0, 0), (3, 4)], "turns") == 0.0
    # right angle, then back by 135 degrees: pi/2 + 3 pi/4
    assert path_cost(OPEN, [(0, 0), (2, 0), (2, 2), (1, 1)], "turns") == pytest.approx(
        math.pi / 2 + 3 * math.pi / 4)
    assert path_cost(OPEN, [(0, 0), (2, 0), (2, 0), (2, 2)], "turns") == pytest.approx(math.pi / 2)
    assert path_cost(OPEN, [(1, 1), (4, 2)], lambda pts: float(len(pts))) == 2.0


def test_clearance_by_hand():
    # distances of the middle row y = 2 of the 7 x 5 open map: 1, 2, 3, 3, 3, 2, 1
    assert clearance_map(OPEN)[2].tolist() == [1.0, 2.0, 3.0, 3.0, 3.0, 2.0, 1.0]
    # from (1, 2) to (5, 2): half a cell at D=2, three at D=3, half a cell at D=2
    expected = 4 + (0.5 / 2 + 3 / 3 + 0.5 / 2)
    assert path_cost(OPEN, [(1, 2), (5, 2)], "clearance") == pytest.approx(expected)
    assert path_cost(OPEN, [(1, 2), (5, 2)], "clearance", weight=2.0) == pytest.approx(
        4 + 2 * (expected - 4))
    with pytest.raises(PathOptionError, match="unknown cost 'short'"):
        path_cost(OPEN, [(0, 0)], "short")


@pytest.mark.parametrize("method", ["descent", "pso"])
def test_cost_search_never_worse_and_never_collides(method):
    rng = np.random.default_rng(4)
    for _ in range(6):
        grid = GridMap.from_array(rng.random((14, 18)) < 0.2)
        free = np.argwhere(~grid.blocked)[:, ::-1]
        s, t = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
        base = anyangle_path(grid, start=s, goal=t)
        if not base.feasible or len(base.points) < 2:
            continue
        for cost in ("clearance", "turns"):
            pts, value, n = improve_path(grid, base.points, cost, method=method, budget=60, rng=1)
            assert value <= path_cost(grid, base.points, cost) + 1e-9 and n <= 60
            assert value == pytest.approx(path_cost(grid, pts, cost))
            oracle.check_path(grid.blocked, pts.tolist(), s, t)


def test_plan_with_a_cost():
    grid = GridMap.from_text("\n".join(["............."] * 5))  # 13 x 5
    shortest = plan(grid, start=(0, 0), goal=(12, 0))  # along the bottom row, D = 1
    assert shortest.nodes == ((0, 0), (12, 0)) and shortest.cost == 12.0
    res = plan(grid, start=(0, 0), goal=(12, 0), cost="clearance")
    assert res.method == "backbone+descent" and res.feasible
    assert res.cost < path_cost(grid, shortest.nodes, "clearance") == 24.0
    assert res.cost == pytest.approx(path_cost(grid, res.nodes, "clearance"))
    assert res.length > shortest.length
    oracle.check_path(grid.blocked, res.nodes, (0, 0), (12, 0), res.length)
    swarm = plan(grid, start=(0, 0), goal=(12, 0), cost="clearance", method="pso", budget=40,
                 rng=2)
    assert swarm.method == "backbone+pso" and swarm.cost <= 24.0 and swarm.nfev <= 40
    with pytest.raises(PathOptionError, match="cost='turns' is searched around the any-angle"):
        plan(grid, start=(0, 0), goal=(12, 0), cost="turns", legs="auto")


@pytest.mark.parametrize("seed", range(6))
def test_the_clearance_walk_is_free_and_pulled_without_raising_the_cost(seed):
    from planning.search.cost_search import clearance_walk
    from planning.search.grid_paths import shortest_grid_path

    rng = np.random.default_rng(seed)
    grid = GridMap.from_array(rng.random((12, 15)) < 0.25)
    free = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)[:, ::-1]]
    for i, j in rng.integers(0, len(free), (5, 2)):
        start, goal = free[i], free[j]
        walk = clearance_walk(grid, start, goal)
        if not shortest_grid_path(grid, start=start, goal=goal).feasible:
            assert walk is None
            continue
        assert tuple(walk[0]) == start and tuple(walk[-1]) == goal
        assert path_free(grid, walk)
        pts, value, _ = improve_path(grid, walk, "clearance", budget=40)
        assert path_free(grid, pts) and value <= path_cost(grid, walk, "clearance") + 1e-9


@pytest.mark.parametrize("seed", range(4))
def test_the_route_is_never_worse_than_the_exact_lattice_optimum(seed):
    """The lattice start: free, straight runs merged without changing the turns, and the
    search's result never dearer than it (nor than the backbone)."""
    from planning import optimal_path
    from planning.search.cost_search import lattice_start

    rng = np.random.default_rng(10 + seed)
    grid = GridMap.from_array(rng.random((12, 15)) < 0.15)
    free = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)[:, ::-1]]
    for i, j in rng.integers(0, len(free), (5, 2)):
        start, goal = free[i], free[j]
        base = anyangle_path(grid, start=start, goal=goal)
        if not base.feasible or len(base.points) < 2:
            continue
        for cost in ("clearance", "turns"):
            lattice = lattice_start(grid, start, goal, cost)
            exact = [optimal_path(grid, start=start, goal=goal, path_class="monotone",
                                  collision="segment", side=side, cost=cost)
                     for side in ("above", "below")]
            if lattice is None:
                continue
            assert tuple(lattice[0]) == start and tuple(lattice[-1]) == goal
            oracle.check_path(grid.blocked, lattice.tolist(), start, goal)
            if cost == "turns":  # merging straight runs keeps every turn
                assert path_cost(grid, lattice, cost) == pytest.approx(
                    min(path_cost(grid, e.polyline, cost) for e in exact if e.feasible))
            _, value, n = improve_path(grid, base.points, cost, budget=60)
            assert n <= 60
            assert value <= path_cost(grid, lattice, cost) + 1e-9
            assert value <= path_cost(grid, base.points, cost) + 1e-9


def test_the_lattice_start_skips_large_boxes():
    from planning.search import cost_search

    grid = GridMap.from_array(np.zeros((40, 40), dtype=bool))
    assert cost_search.lattice_start(grid, (0, 0), (39, 39), "turns") is not None
    old = cost_search.LATTICE_START_CELLS
    try:
        cost_search.LATTICE_START_CELLS = 39 * 40**2 - 1
        assert cost_search.lattice_start(grid, (0, 0), (39, 39), "turns") is None
    finally:
        cost_search.LATTICE_START_CELLS = old
