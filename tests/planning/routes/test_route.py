"""Routes that turn: the collision-free guarantee, start/goal validation, legs and references."""

import importlib.util
import itertools
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest

from planning import GridMap, InvalidCell, PathOptionError, plan, shortest_grid_path
from planning.routes.legs import Leg
from planning.routes.route import RouteObjective, pull_string

_spec = importlib.util.spec_from_file_location(
    "_pathcheck", Path(__file__).parents[1].joinpath("_pathcheck.py"))
oracle = importlib.util.module_from_spec(_spec)  # the independent cell-by-cell checker
_spec.loader.exec_module(oracle)


def polyline_free(blocked, nodes) -> bool:
    """Whether no vertex or segment of the polyline touches a blocked or outside cell."""
    pts = [tuple(p) for p in nodes]
    return all(oracle.segment_collision(blocked, p, q) is None
               for p, q in zip(pts, pts[1:] or pts, strict=False))

SHARED = Path(os.environ.get("CATALAN_MOVINGAI_DIR",
                             Path(__file__).resolve().parents[3] / ".." / "shared" / "data"
                             / "movingai"))


def _check_route(grid, res, start, goal):
    """Re-check a returned route cell by cell and leg by leg."""
    nodes = res.nodes
    oracle.check_path(grid.blocked, nodes, start, goal, res.length)
    assert res.length == pytest.approx(sum(math.dist(p, q) for p, q in itertools.pairwise(nodes)))
    joined = [res.legs[0].start] + [leg.goal for leg in res.legs]
    assert joined[0] == start and joined[-1] == goal
    for leg, nxt in zip(res.legs, res.legs[1:]):
        assert leg.goal == nxt.start
    for leg in res.legs:  # every leg converts to an ordered tree and back
        tree, shift = leg.to_tree()
        assert Leg.from_tree(leg.start, leg.goal, tree, shift) == leg


@pytest.mark.parametrize("seed", range(8))
def test_a_path_whenever_an_8_connected_walk_exists(seed):
    """The guarantee: plan(grid, start=, goal=) finds a collision-free path iff one is reachable."""
    rng = np.random.default_rng(seed)
    size = (int(rng.integers(8, 25)), int(rng.integers(8, 25)))
    grid = GridMap.from_array(rng.random(size) < rng.uniform(0.1, 0.4))
    free = np.argwhere(~grid.blocked)[:, ::-1]
    for _ in range(6):
        start, goal = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
        res = plan(grid, start=start, goal=goal, budget=30, rng=seed, exact=True, legs="auto")
        walk = shortest_grid_path(grid, start=start, goal=goal)
        assert res.feasible == walk.feasible, (start, goal, res.reason)
        if res.feasible:
            _check_route(grid, res, start, goal)
            assert res.optimum.feasible and res.optimum.length <= res.length + 1e-9
        else:
            assert "not reachable" in res.reason and res.nodes == ()


@pytest.mark.parametrize("collision", ["segment", "staircase", "node"])
def test_guarantee_under_every_collision_model(collision):
    rng = np.random.default_rng(7)
    grid = GridMap.from_array(rng.random((20, 20)) < 0.3)
    free = np.argwhere(~grid.blocked)[:, ::-1]
    for _ in range(5):
        start, goal = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
        res = plan(grid, start=start, goal=goal, budget=20, rng=1, collision=collision,
                   legs="auto")
        assert res.feasible == shortest_grid_path(grid, start=start, goal=goal).feasible
        if res.feasible and collision == "segment":
            _check_route(grid, res, start, goal)


def test_a_turning_route_is_shorter_than_the_grid_walk():
    grid = GridMap.from_text("""
        ..........
        ..........
        ########..
        ..........
        ..........
    """.replace(" ", ""))
    res = plan(grid, start=(0, 1), goal=(0, 3), references=("grid", "any_angle"), rng=0,
               legs="auto")
    assert res.feasible and len(res.legs) >= 2
    _check_route(grid, res, (0, 1), (0, 3))
    assert res.references["any_angle"] <= res.length <= res.references["grid"] + 1e-9


def test_query_validation():
    """Outside the map or blocked: bad input (InvalidCell); unreachable: an outcome."""
    grid = GridMap.from_text(".#.\n.#.\n...")
    cases = [((5, 0), (0, 0), "start (5, 0) is outside the map"),
             ((1, 2), (0, 0), "start (1, 2) is a blocked cell"),
             ((0, 0), (1, 1), "goal (1, 1) is a blocked cell")]
    for start, goal, fragment in cases:
        for legs in ("any-angle", "auto", 1, 2):
            with pytest.raises(InvalidCell, match=re.escape(fragment)):
                plan(grid, start=start, goal=goal, legs=legs)
    walled = GridMap.from_text("..#..\n..#..")
    for legs in ("any-angle", "auto"):
        res = plan(walled, start=(0, 0), goal=(4, 1), references=("grid",), legs=legs)
        assert not res.feasible and "not reachable" in res.reason and res.nodes == ()
        assert res.references["grid"] == math.inf
    with pytest.raises(PathOptionError, match="goal must be a pair of integers"):
        plan(grid, start=(0, 0), goal="2,2")
    with pytest.raises(PathOptionError, match="legs must be 'auto'"):
        plan(grid, start=(0, 0), goal=(2, 2), legs="many")
    with pytest.raises(PathOptionError, match="number of legs must be an integer >= 1"):
        plan(grid, start=(0, 0), goal=(2, 2), legs=0)
    with pytest.raises(PathOptionError, match="unknown reference 'best'"):
        plan(grid, start=(0, 0), goal=(2, 2), references=("best",))


def test_start_equals_goal_and_user_legs():
    grid = GridMap.from_array(np.zeros((6, 9), dtype=bool))
    res = plan(grid, start=(2, 2), goal=(2, 2))
    assert res.feasible and res.nodes == ((2, 2),) and res.length == 0.0
    res = plan(grid, start=(0, 0), goal=(8, 5), legs=3, budget=40, rng=2)
    assert len(res.legs) == 3 and res.feasible
    _check_route(grid, res, (0, 0), (8, 5))
    res = plan(grid, start=(0, 0), goal=(8, 5), legs=[(4, 5)], budget=40, rng=2)
    assert len(res.legs) == 2 and res.legs[0].goal in {(x, y) for x in (3, 4, 5) for y in (4, 5)}


def test_default_query_keeps_the_papers_single_path():
    from planning import benchmark_maps

    res = plan(benchmark_maps()["map02"], budget=50, rng=0)
    assert res.legs == () and res.nfev == 50


def test_seed_is_evaluated_first_and_pulled_legs_are_free():
    grid = GridMap.from_text("....\n.##.\n....")
    walk = shortest_grid_path(grid, start=(0, 1), goal=(3, 1)).path
    idx = pull_string(grid, walk)
    assert idx[0] == 0 and idx[-1] == len(walk) - 1
    f = RouteObjective(grid, [walk[i] for i in idx], rng=0)
    assert f(f.seed[None, :])[0] < f.penalty


def test_every_shared_map_answers_a_query():
    if not SHARED.is_dir():
        pytest.skip(f"optional Moving AI data not found at {SHARED}")
    rng = np.random.default_rng(3)
    for path in sorted(SHARED.glob("*.map")):
        grid = GridMap.from_movingai(path)
        free = np.argwhere(~grid.blocked)[:, ::-1]
        start, goal = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
        res = plan(grid, start=start, goal=goal, budget=10, rng=0, exact=False)
        assert res.feasible == shortest_grid_path(grid, start=start, goal=goal).feasible
        if res.feasible:
            assert polyline_free(grid.blocked, res.nodes)


def test_route_objective_keeps_its_best_as_the_path_objective_does():
    """Scores by the shared penalised(), best and count on the shared ScoreBoard."""
    from planning import benchmark_maps
    from planning.lattice.objective import ScoreBoard, penalised, penalty_above

    grid = benchmark_maps()["map17"]
    f = RouteObjective(grid, [(2, 3), (20, 25), (45, 40)], collision="node", rng=1)
    assert isinstance(f.board, ScoreBoard)
    assert f.penalty == penalty_above(2 * (grid.width + grid.height))
    gen = np.random.default_rng(0)
    low, high = f.bounds[:, 0], f.bounds[:, 1]
    seen = []
    for _ in range(4):
        x = low + gen.random((9, f.dimension)) * (high - low)
        seen.append((x, f(x)))
    xs = np.concatenate([x for x, _ in seen])
    scores = np.concatenate([s for _, s in seen])
    j = int(np.argmin(scores))  # the first minimum over all evaluations
    assert f.n_evaluations == 36 and f.best_value == scores[j]
    assert f.best_x.tolist() == xs[j].tolist()
    again = RouteObjective(grid, [(2, 3), (20, 25), (45, 40)], collision="node", rng=1)
    assert again(xs[j][None, :])[0] == f.best_value  # common uniforms: reproducible
    assert [leg.climbs for leg in again.best_legs] == [leg.climbs for leg in f.best_legs]
    colliding = scores >= f.penalty
    assert (scores[~colliding] < f.penalty).all()
    assert penalised(np.array([1.5]), np.array([2]), f.penalty)[0] == f.penalty + 2
