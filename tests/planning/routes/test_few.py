"""Few-leg routes: legs drawn through the reachable set, feasible whenever reported so."""

import importlib.util
import itertools
import math
import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning import GridMap, PathOptionError, plan
from planning.lattice.reachable import reachable_table
from planning.routes.few import (
    FewLegObjective,
    candidates,
    few_leg_route,
    few_leg_waypoints,
    greedy_waypoints,
    leg_feasible,
    leg_frame,
    leg_sources,
    one_leg_reach,
)
from planning.routes.legs import Leg, legs_free

_spec = importlib.util.spec_from_file_location(
    "_pathcheck", Path(__file__).parents[1].joinpath("_pathcheck.py"))
oracle = importlib.util.module_from_spec(_spec)  # the independent cell-by-cell checker
_spec.loader.exec_module(oracle)

MODELS = ("segment", "staircase", "node")
SHARED = Path(os.environ.get("CATALAN_MOVINGAI_DIR",
                             Path(__file__).resolve().parents[3] / ".." / "shared" / "data"
                             / "movingai"))


@st.composite
def small_maps(draw, max_side=8):
    h = draw(st.integers(1, max_side))
    w = draw(st.integers(1, max_side))
    seed = draw(st.integers(0, 2**31))
    density = draw(st.sampled_from([0.0, 0.15, 0.3, 0.45]))
    blocked = np.random.default_rng(seed).random((h, w)) < density
    free = np.argwhere(~blocked)
    if free.size == 0:
        blocked[0, 0] = False
        free = np.argwhere(~blocked)
    i, j = draw(st.integers(0, len(free) - 1)), draw(st.integers(0, len(free) - 1))
    cell = lambda k: (int(free[k][1]), int(free[k][0]))  # noqa: E731
    return GridMap.from_array(blocked), cell(i), cell(j)


def _check_legs(grid, route, start, goal, collision):
    """Re-check a route leg by leg: joined ends, trees, and collisions by two other tests."""
    assert route.legs[0].start == start and route.legs[-1].goal == goal
    for leg, nxt in itertools.pairwise(route.legs):
        assert leg.goal == nxt.start
    for leg in route.legs:
        tree, shift = leg.to_tree()
        assert Leg.from_tree(leg.start, leg.goal, tree, shift) == leg
        bad, length = legs_free(grid, [leg.start], [leg.goal], np.array(leg.climbs)[:, None],
                                collision)
        assert bad[0] == 0 and length[0] == pytest.approx(leg.length)
    if collision == "segment":  # cell by cell, exact arithmetic, nothing from planning
        oracle.check_path(grid.blocked, route.nodes, start, goal, route.length)
    assert route.length == pytest.approx(sum(leg.length for leg in route.legs))


@settings(max_examples=60, deadline=None)
@given(small_maps(), st.sampled_from(MODELS))
def test_leg_tests_agree_with_the_reachable_table(case, collision):
    grid, start, goal = case
    expected = reachable_table(leg_frame(grid, start, goal), collision).feasible
    assert leg_feasible(grid, start, goal, collision) == expected
    assert one_leg_reach(grid, start, collision)[goal[1], goal[0]] == expected
    assert leg_sources(grid, goal, collision)[start[1], start[0]] == expected


@settings(max_examples=25, deadline=None)
@given(small_maps(), st.sampled_from(MODELS))
def test_the_masks_cell_by_cell(case, collision):
    grid, start, _ = case
    reach = one_leg_reach(grid, start, collision)
    sources = leg_sources(grid, start, collision)
    for y, x in np.argwhere(~grid.blocked):
        assert reach[y, x] == leg_feasible(grid, start, (int(x), int(y)), collision)
        assert sources[y, x] == leg_feasible(grid, (int(x), int(y)), start, collision)
    assert not (reach & grid.blocked).any() and not (sources & grid.blocked).any()


@settings(max_examples=40, deadline=None)
@given(small_maps(max_side=10), st.integers(1, 4), st.sampled_from(MODELS),
       st.sampled_from(["descent", "swarm"]))
def test_few_leg_routes_are_feasible_whenever_reported_so(case, legs, collision, waypoints):
    grid, start, goal = case
    route = few_leg_route(grid, start, goal, legs, collision=collision, waypoints=waypoints,
                          budget=14, popsize=6, rng=1)
    if route.feasible:
        assert 1 <= len(route.legs) <= legs
        _check_legs(grid, route, start, goal, collision)
        assert route.history[-1] == pytest.approx(route.length)
        assert (np.diff(route.history) <= 1e-12).all()
    else:
        assert route.legs == () and route.length == math.inf and route.reason != "ok"


@pytest.mark.parametrize("seed", range(4))
def test_every_draw_of_fixed_feasible_legs_is_collision_free(seed):
    """The feasibility-preserving sampler: any knots give free legs (no shift: no penalty)."""
    rng = np.random.default_rng(seed)
    grid = GridMap.from_array(rng.random((14, 18)) < 0.25)
    free = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)[:, ::-1]]
    pairs = [(free[i], free[j]) for i, j in rng.integers(0, len(free), (40, 2))]
    start, goal = next((s, t) for s, t in pairs if s != t and leg_feasible(grid, s, t))
    f = FewLegObjective(grid, [start, goal], shift=0)
    x = rng.uniform(f.bounds[:, 0], f.bounds[:, 1], (64, f.dimension))
    scores = f(x)
    assert (scores < f.penalty).all()
    bad, _ = legs_free(grid, [f.best_legs[0].start], [f.best_legs[0].goal],
                       np.array(f.best_legs[0].climbs)[:, None])
    assert bad[0] == 0


def test_waypoints_and_the_greedy_fallback():
    grid = GridMap.from_text("""
.........
.#######.
.#.....#.
.#.###.#.
...#.....
""")
    assert greedy_waypoints(grid, (4, 0), (4, 2), 1) is None
    pts = greedy_waypoints(grid, (4, 0), (4, 2), 3)
    assert pts[0] == (4, 0) and pts[-1] == (4, 2) and len(pts) - 1 <= 3
    assert all(leg_feasible(grid, p, q) for p, q in itertools.pairwise(pts))
    open_map = GridMap.from_array(np.zeros((6, 9), dtype=bool))
    straight = candidates(open_map, [(0, 0), (8, 5)], 4)
    assert len(straight) == 4 and straight[0] == (0, 0) and straight[-1] == (8, 5)
    chosen, fewest = few_leg_waypoints(open_map, straight, 3)
    assert len(chosen) == 4 and fewest == 1


def test_plan_takes_few_legs():
    grid = GridMap.from_array(np.zeros((6, 9), dtype=bool))
    res = plan(grid, start=(0, 0), goal=(8, 5), legs=3, budget=40, rng=2)
    assert len(res.legs) == 3 and res.feasible
    oracle.check_path(grid.blocked, res.nodes, (0, 0), (8, 5), res.length)
    again = plan(grid, start=(0, 0), goal=(8, 5), legs=3, budget=40, rng=2, waypoints="swarm")
    assert again.feasible and len(again.legs) == 3
    walled = GridMap.from_text("""
..........
..........
########..
..........
""")
    res = plan(walled, start=(0, 0), goal=(0, 3), legs=2, budget=20, rng=0, exact=True)
    assert res.feasible and len(res.legs) == 2 and res.optimum.length <= res.length + 1e-9
    with pytest.raises(PathOptionError, match="waypoint search"):
        plan(walled, start=(0, 0), goal=(0, 3), legs=2, waypoints="anneal")
    with pytest.raises(PathOptionError, match="few-leg route"):
        plan(walled, start=(0, 0), goal=(0, 3), waypoints="swarm")


def test_a_route_that_needs_more_legs_is_an_outcome():
    walled = GridMap.from_text("""
..........
..........
########..
..........
""")
    res = plan(walled, start=(0, 0), goal=(0, 3), legs=1)  # the paper's path: collides
    assert not res.feasible
    route = few_leg_route(walled, (0, 0), (0, 3), 1)
    assert not route.feasible and "at most 1 leg" in route.reason


@pytest.mark.skipif(not (SHARED / "den520d.map").exists(),
                    reason="optional Moving AI data not found (absent in a fresh clone)")
def test_few_legs_on_a_moving_ai_map():
    grid = GridMap.from_movingai(SHARED / "den520d.map")
    free = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)[:, ::-1]]
    rng = np.random.default_rng(7)
    start, goal = free[int(rng.integers(len(free)))], free[int(rng.integers(len(free)))]
    route = few_leg_route(grid, start, goal, 4, budget=20, rng=0)
    if route.feasible:
        _check_legs(grid, route, start, goal, "segment")
    else:
        assert "no path" in route.reason or "at most 4" in route.reason
