"""Tests of planning.search.anyangle: the visibility-graph reference is exact, the coarse route is free."""

from __future__ import annotations

import heapq
import importlib.util
import math
import os
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from planning import GridMap, MapError, shortest_grid_path
from planning.search.anyangle import (
    VisibilityGraph,
    anyangle_reference,
    coarse_route,
    visibility_graph,
)
from planning.search.sight import SightMap

SHARED = Path(os.environ.get(
    "CATALAN_MOVINGAI_DIR", Path(__file__).resolve().parents[3] / ".." / "shared" / "data" / "movingai"))


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, Path(__file__).parents[1].joinpath(f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_pathcheck = _load("_pathcheck")
_clearref = _load("_clearref")


def shortest_on(points: list[tuple[int, int]], edge_ok, source: int, target: int) -> float:
    """Dijkstra on the complete graph of ``points`` (halved Euclidean weights) with a filter."""
    n = len(points)
    dist = [math.inf] * n
    dist[source] = 0.0
    heap = [(0.0, source)]
    while heap:
        d, u = heapq.heappop(heap)
        if u == target:
            return d
        if d > dist[u]:
            continue
        ok = edge_ok(u)
        for v in range(n):
            if ok[v] and v != u:
                nd = d + math.dist(points[u], points[v]) / 2.0
                if nd < dist[v] - 1e-12:
                    dist[v] = nd
                    heapq.heappush(heap, (nd, v))
    return math.inf


def is_pinch(blocked: np.ndarray, x: int, y: int) -> bool:
    """Whether the doubled point (x, y) is a corner where two cells meet only diagonally.

    Such a point is no vertex of a curve: a curve through it would slip between the cells.
    """
    if x % 2 == 0 or y % 2 == 0:
        return False
    h, w = blocked.shape
    i, j = (x - 1) // 2, (y - 1) // 2

    def b(u: int, v: int) -> bool:
        return not (0 <= u < w and 0 <= v < h) or bool(blocked[v, u])

    return (b(i, j) == b(i + 1, j + 1)) and (b(i + 1, j) == b(i, j + 1)) and b(i, j) != b(i + 1, j)


def random_grid(seed: int, size: int = 7) -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    rng = np.random.default_rng(seed)
    h, w = (int(v) for v in rng.integers(2, size + 1, size=2))
    blocked = rng.random((h, w)) < rng.uniform(0.1, 0.45)
    free = [(int(x), int(y)) for y, x in np.argwhere(~blocked)]
    if len(free) < 2:
        blocked[0, 0] = blocked[-1, -1] = False
        free = [(0, 0), (w - 1, h - 1)]
    a, b = (free[int(i)] for i in rng.choice(len(free), size=2, replace=False))
    return blocked, a, b


@pytest.mark.parametrize("seed", range(40))
def test_exact_against_every_lattice_point(seed: int) -> None:
    """Pruning to convex corners and tangent edges loses nothing: the full graph on every
    half-integer point of the map (clear edges) has the same shortest length."""
    blocked, a, b = random_grid(seed)
    h, w = blocked.shape
    points = [(2 * a[0], 2 * a[1]), (2 * b[0], 2 * b[1])]
    points += [(x, y) for x in range(-1, 2 * w) for y in range(-1, 2 * h)
               if (x, y) not in points and not is_pinch(blocked, x, y)]
    sight = SightMap(blocked)
    array = np.array(points)
    expected = shortest_on(points, lambda u: sight.clear(array[u], array), 0, 1)
    result = VisibilityGraph(blocked).shortest(a, b)
    assert result.length == pytest.approx(expected, rel=1e-12, abs=1e-12)
    assert result.feasible == math.isfinite(expected)


@pytest.mark.parametrize("seed", range(6))
def test_exact_against_the_brute_force_model(seed: int) -> None:
    """The same on tiny maps with every edge tested by the fraction brute force."""
    blocked, a, b = random_grid(200 + seed, size=4)
    h, w = blocked.shape
    points = [(2 * a[0], 2 * a[1]), (2 * b[0], 2 * b[1])]
    points += [(x, y) for x in range(-1, 2 * w) for y in range(-1, 2 * h)
               if x % 2 and y % 2 and not is_pinch(blocked, x, y)]
    expected = shortest_on(
        points, lambda u: [_clearref.clear(blocked, points[u], q) for q in points], 0, 1)
    assert VisibilityGraph(blocked).shortest(a, b).length == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("seed", range(40))
def test_bounds_and_returned_curve(seed: int) -> None:
    """reference <= any-angle path of cell centres (brute force) <= 8-connected optimum."""
    blocked, a, b = random_grid(400 + seed)
    grid = GridMap.from_array(blocked, start=a, goal=a)
    result = anyangle_reference(grid, start=a, goal=b)
    grid_path = shortest_grid_path(grid, start=a, goal=b)
    assert result.feasible == grid_path.feasible
    if not result.feasible:
        assert result.points == () and result.length == math.inf
        assert str(b) in result.reason
        return
    centres = [(2 * a[0], 2 * a[1]), (2 * b[0], 2 * b[1])]
    centres += [(2 * int(x), 2 * int(y)) for y, x in np.argwhere(~blocked)
                if (int(x), int(y)) not in (a, b)]
    lattice = shortest_on(centres, lambda u: [
        _pathcheck.segment_collision(blocked, (centres[u][0] // 2, centres[u][1] // 2),
                                     (q[0] // 2, q[1] // 2)) is None for q in centres], 0, 1)
    assert result.length <= lattice + 1e-9
    assert lattice <= grid_path.length + 1e-9
    # the curve itself: from start to goal, clear, of the stated length
    assert result.points[0] == (float(a[0]), float(a[1]))
    assert result.points[-1] == (float(b[0]), float(b[1]))
    doubled = [(round(2 * x), round(2 * y)) for x, y in result.points]
    for p, q in pairwise(doubled):
        assert _clearref.clear(blocked, p, q)
    assert _pathcheck.polyline_length(result.points) == pytest.approx(result.length)


@pytest.mark.parametrize("seed", range(30))
def test_coarse_route(seed: int) -> None:
    blocked, a, b = random_grid(600 + seed, size=12)
    grid = GridMap.from_array(blocked, start=a, goal=a)
    route = coarse_route(grid, start=a, goal=b)
    assert route.feasible == route.grid_path.feasible
    if not route.feasible:
        assert route.waypoints == () and route.reason
        return
    _pathcheck.check_path(blocked, route.waypoints, a, b, route.length)
    cells = list(route.grid_path.path)
    positions = [cells.index(w) for w in route.waypoints]
    assert positions == sorted(positions)  # waypoints are cells of the grid path, in order
    reference = anyangle_reference(grid, start=a, goal=b).length
    assert reference - 1e-9 <= route.length <= route.grid_path.length + 1e-9


def test_open_map_is_straight() -> None:
    grid = GridMap.from_array(np.zeros((5, 9), dtype=bool))
    assert anyangle_reference(grid).points == ((0.0, 0.0), (8.0, 4.0))
    assert coarse_route(grid).waypoints == ((0, 0), (8, 4))
    assert anyangle_reference(grid).length == pytest.approx(math.hypot(8, 4))


def test_unreachable_and_bad_cells() -> None:
    grid = GridMap.from_text("#.\n.#")  # free cells touching at a corner only
    result = anyangle_reference(grid)
    assert not result.feasible and result.reason == (
        "the goal (1, 1) is not reachable from the start (0, 0)")
    assert not coarse_route(grid).feasible
    grid = GridMap.from_text("...\n.#.\n...")
    for kwargs in ({"start": (1, 1)}, {"goal": (3, 0)}):
        with pytest.raises(MapError):
            anyangle_reference(grid, **kwargs)
        with pytest.raises(MapError):
            coarse_route(grid, **kwargs)


def test_cached_per_map() -> None:
    blocked = np.random.default_rng(1).random((10, 10)) < 0.3
    assert visibility_graph(blocked) is visibility_graph(blocked.copy())


def test_real_scenarios_below_the_grid_optimum() -> None:
    if not SHARED.is_dir():
        pytest.skip(f"optional Moving AI data not found at {SHARED} (absent in a fresh clone)")
    from planning import read_scenarios

    grid = GridMap.from_movingai(SHARED / "ost003d.map", start=(100, 100), goal=(100, 100))
    for s in read_scenarios(SHARED / "ost003d-random-1.scen")[::200]:
        reference = anyangle_reference(grid, start=s.start, goal=s.goal)
        assert reference.feasible
        assert math.dist(s.start, s.goal) - 1e-9 <= reference.length <= s.optimal_length + 1e-9
        route = coarse_route(grid, start=s.start, goal=s.goal)
        _pathcheck.check_path(grid.blocked, route.waypoints, s.start, s.goal, route.length)
        assert reference.length - 1e-9 <= route.length <= s.optimal_length + 1e-9
