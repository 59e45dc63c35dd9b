"""The exact clearance and turns optima of a path family against brute force (every path).

The brute force enumerates every climb sequence of the family (``_pathref.all_climbs``), keeps
the collision-free ones with ``_pathref.colliding_steps`` (exact geometry, no library code), maps
the nodes to the map by its own reflection of the query box, and takes the least
``path_cost`` of the polylines.
"""

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from catalan import TooLarge, set_memory_limit
from planning import GridMap, PathOptionError, optimal_path
from planning.search.costs import path_cost

_spec = importlib.util.spec_from_file_location("_pathref", Path(__file__).parents[1].joinpath("_pathref.py"))
ref = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(ref)

MODELS = ("node", "staircase", "segment")
COSTS = ("clearance", "turns")


def _query_frame(grid, start, goal, side):
    """Frame coordinates of the query: ``(blocked[v, u], to_map)`` by reflection (and swap)."""
    (sx, sy), (gx, gy) = start, goal
    fx, fy = (1 if gx >= sx else -1), (1 if gy >= sy else -1)
    w, h = abs(gx - sx), abs(gy - sy)

    def to_map(p, q):
        u, v = (q, p) if side == "below" else (p, q)
        return (sx + fx * u, sy + fy * v)

    a, b = (h, w) if side == "below" else (w, h)
    blocked = np.array([[grid.blocked[to_map(x, y)[1], to_map(x, y)[0]] for x in range(a + 1)]
                        for y in range(b + 1)])
    return blocked, to_map


def _brute_force(grid, start, goal, side, family, collision):
    """``{climbs: polyline}`` of every collision-free path of the family."""
    blocked, to_map = _query_frame(grid, start, goal, side)
    b, a = blocked.shape[0] - 1, blocked.shape[1] - 1
    out = {}
    for climbs in ref.all_climbs(a, b, family):
        if not ref.colliding_steps(blocked, climbs, collision):
            out[climbs] = [to_map(*p) for p in ref.nodes_of(climbs)]
    return out


def _random_case(seed):
    rng = np.random.default_rng(seed)
    width, height = int(rng.integers(2, 7)), int(rng.integers(2, 7))
    blocked = rng.random((height, width)) < 0.1 + 0.04 * (seed % 5)
    free = np.argwhere(~blocked)
    if len(free) < 2:
        blocked[0, 0] = blocked[-1, -1] = False
        free = np.argwhere(~blocked)
    i, j = rng.choice(len(free), size=2, replace=False)
    (y0, x0), (y1, x1) = free[i], free[j]
    return GridMap.from_array(blocked), (int(x0), int(y0)), (int(x1), int(y1))


@pytest.mark.parametrize("seed", range(14))
@pytest.mark.parametrize("family", ["diagonal", "monotone"])
def test_cheapest_paths_match_brute_force(seed, family):
    grid, start, goal = _random_case(seed)
    for side in ("above", "below"):
        for collision in MODELS:
            paths = _brute_force(grid, start, goal, side, family, collision)
            for cost in COSTS:
                best = optimal_path(grid, start=start, goal=goal, side=side, path_class=family,
                                    collision=collision, cost=cost)
                if not paths:
                    assert not best.feasible
                    assert best.reason.startswith("no feasible path")
                    continue
                assert best.feasible, (side, collision, cost)
                assert best.climbs in paths
                assert list(best.polyline[0]) == list(start)
                assert list(best.polyline[-1]) == list(goal)
                least = min(path_cost(grid, p, cost) for p in paths.values())
                assert path_cost(grid, best.polyline, cost) == pytest.approx(least, abs=1e-9)


def test_a_larger_map_matches_brute_force():
    """A 7 x 6 map (462 monotone paths), both costs, the segment model."""
    rng = np.random.default_rng(7)
    blocked = rng.random((6, 7)) < 0.2
    blocked[0, 0] = blocked[-1, -1] = False
    grid = GridMap.from_array(blocked)
    paths = _brute_force(grid, (0, 0), (6, 5), "above", "monotone", "segment")
    assert len(paths) > 20
    for cost in COSTS:
        best = optimal_path(grid, path_class="monotone", collision="segment", cost=cost)
        least = min(path_cost(grid, p, cost) for p in paths.values())
        assert path_cost(grid, best.polyline, cost) == pytest.approx(least, abs=1e-9)


def test_weight_changes_the_clearance_optimum():
    grid = GridMap.from_text("\n".join(["......"] * 2 + ["..##.."] * 2 + ["......"] * 2))
    paths = _brute_force(grid, (0, 0), (5, 5), "above", "diagonal", "segment")
    for weight in (0.0, 0.3, 5.0):
        best = optimal_path(grid, cost="clearance", weight=weight)
        least = min(path_cost(grid, p, "clearance", weight=weight) for p in paths.values())
        assert path_cost(grid, best.polyline, "clearance", weight=weight) == pytest.approx(least)
    assert math.isclose(path_cost(grid, optimal_path(grid, cost="clearance", weight=0.0).polyline),
                        optimal_path(grid).length)


def test_the_length_default_is_unchanged():
    grid, start, goal = _random_case(3)
    for collision in MODELS:
        a = optimal_path(grid, start=start, goal=goal, collision=collision, path_class="monotone")
        b = optimal_path(grid, start=start, goal=goal, collision=collision, path_class="monotone",
                         cost="length")
        assert a == b


def test_bad_costs_are_refused():
    grid = GridMap.from_text("...\n...\n...")
    with pytest.raises(PathOptionError, match=r"cost.*'speed'.*clearance"):
        optimal_path(grid, cost="speed")
    with pytest.raises(PathOptionError):
        optimal_path(grid, cost=len)
    with pytest.raises(PathOptionError, match="weight"):
        optimal_path(grid, cost="clearance", weight="heavy")


def test_the_turns_programme_checks_memory_first():
    grid = GridMap.from_array(np.zeros((200, 200), dtype=bool))
    old = set_memory_limit(10**6)
    try:
        with pytest.raises(TooLarge, match="turns programme"):
            optimal_path(grid, cost="turns")
    finally:
        set_memory_limit(old)
