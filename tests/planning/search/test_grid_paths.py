"""Tests of planning.shortest_grid_path against an independent Dijkstra on small random maps."""

from __future__ import annotations

import heapq
import importlib.util
import math
import os
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from planning import GridMap, GridPathResult, MapError, benchmark_maps, shortest_grid_path
from planning.search.grid_paths import GridGraph, grid_graph, octile_distance

#: The shared Moving AI maps; ``CATALAN_MOVINGAI_DIR`` points elsewhere (e.g. from a worktree).
SHARED = Path(os.environ.get("CATALAN_MOVINGAI_DIR",
                           Path(__file__).resolve().parents[3] / ".." / "shared" / "data" / "movingai"))


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, Path(__file__).parents[1].joinpath(f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_nxgrid = _load("_nxgrid")
_pathcheck = _load("_pathcheck")
SQRT2 = math.sqrt(2.0)


def moves(blocked: np.ndarray, x: int, y: int, *, monotone: bool = False):
    """Neighbours of (x, y) with costs, written from the rules (no corner cutting)."""
    h, w = blocked.shape

    def free(cx: int, cy: int) -> bool:
        return 0 <= cx < w and 0 <= cy < h and not blocked[cy, cx]

    steps = [(1, 0), (0, 1), (1, 1)] if monotone else [
        (dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if (dx, dy) != (0, 0)
    ]
    for dx, dy in steps:
        if not free(x + dx, y + dy):
            continue
        if dx and dy:
            if not (free(x + dx, y) and free(x, y + dy)):
                continue
            yield (x + dx, y + dy), SQRT2
        else:
            yield (x + dx, y + dy), 1.0


def dijkstra(blocked: np.ndarray, start: tuple[int, int], goal: tuple[int, int], **kw) -> float:
    dist = {start: 0.0}
    heap = [(0.0, start)]
    while heap:
        d, cell = heapq.heappop(heap)
        if cell == goal:
            return d
        if d > dist[cell]:
            continue
        for nxt, cost in moves(blocked, *cell, **kw):
            if d + cost < dist.get(nxt, math.inf) - 1e-12:
                dist[nxt] = d + cost
                heapq.heappush(heap, (d + cost, nxt))
    return math.inf


def check_path(grid: GridMap, result: GridPathResult, start, goal) -> None:
    assert result.path[0] == start and result.path[-1] == goal
    total = 0.0
    for a, b in pairwise(result.path):
        options = dict(moves(grid.blocked, *a))
        assert b in options, (a, b)
        total += options[b]
    assert all(grid.is_free(*cell) for cell in result.path)
    assert result.length == pytest.approx(total)


@pytest.mark.parametrize("seed", range(30))
def test_against_dijkstra(seed: int) -> None:
    rng = np.random.default_rng(seed)
    h, w = (int(v) for v in rng.integers(2, 10, size=2))
    blocked = rng.random((h, w)) < 0.35
    blocked[0, 0] = blocked[-1, -1] = False
    grid = GridMap.from_array(blocked)
    result = shortest_grid_path(grid)
    expected = dijkstra(blocked, grid.start, grid.goal)
    assert result.length == pytest.approx(expected)
    assert result.feasible == math.isfinite(expected)
    if result.feasible:
        assert result.reason == ""
        check_path(grid, result, grid.start, grid.goal)
        # it ignores monotonicity: never longer than the best up-right 8-connected path
        assert result.length <= dijkstra(blocked, grid.start, grid.goal, monotone=True) + 1e-9
    else:
        assert result.path == () and result.length == math.inf
        assert str(grid.goal) in result.reason


def test_start_and_goal_overrides_any_direction() -> None:
    rng = np.random.default_rng(11)
    blocked = rng.random((8, 8)) < 0.25
    blocked[0, 0] = blocked[-1, -1] = False
    grid = GridMap.from_array(blocked)
    free = [(int(x), int(y)) for y, x in np.argwhere(~blocked)]
    for k in range(10):
        a, b = free[(7 * k) % len(free)], free[(13 * k + 5) % len(free)]
        result = shortest_grid_path(grid, start=a, goal=b)
        assert result.length == pytest.approx(dijkstra(blocked, a, b))
        if result.feasible:
            check_path(grid, result, a, b)


def test_trivial_and_empty() -> None:
    assert shortest_grid_path(GridMap.from_array([[0]])) == GridPathResult(((0, 0),), 0.0, True, "")
    result = shortest_grid_path(GridMap.from_array(np.zeros((5, 9))))
    assert result.length == pytest.approx(4 * SQRT2 + 4)


def test_no_corner_cutting() -> None:
    grid = GridMap.from_text("#.\n.#")  # the two free cells touch at a corner only
    result = shortest_grid_path(grid)
    assert not result.feasible and result.length == math.inf
    assert result.reason == "the goal (1, 1) is not reachable from the start (0, 0)"


@pytest.mark.parametrize(
    "kwargs, pattern",
    [
        ({"start": (1, 0)}, r"start \(1, 0\) is a blocked cell"),
        ({"goal": (5, 0)}, r"goal \(5, 0\) is outside the map"),
    ],
)
def test_bad_overrides(kwargs: dict[str, tuple[int, int]], pattern: str) -> None:
    grid = GridMap.from_text("...\n.#.\n.#.")
    with pytest.raises(MapError, match=pattern):
        shortest_grid_path(grid, **kwargs)


def test_benchmark_maps_reachable() -> None:
    for name in ("map01", "map11", "map19"):
        result = shortest_grid_path(benchmark_maps()[name])
        assert result.feasible
        assert 49 * SQRT2 - 1e-9 <= result.length <= 98


@pytest.mark.parametrize("seed", range(40))
def test_against_networkx_astar(seed: int) -> None:
    """The csgraph search finds the lengths of the former networkx A*, any start and goal."""
    rng = np.random.default_rng(1000 + seed)
    h, w = (int(v) for v in rng.integers(1, 14, size=2))
    blocked = rng.random((h, w)) < rng.uniform(0.0, 0.45)
    free = np.argwhere(~blocked)
    if free.size == 0:
        return
    grid = GridMap.from_array(blocked, start=tuple(free[0][::-1]), goal=tuple(free[0][::-1]))
    for _ in range(5):
        a, b = (tuple(int(v) for v in free[rng.integers(len(free))][::-1]) for _ in range(2))
        result = shortest_grid_path(grid, start=a, goal=b)
        cells, expected = _nxgrid.nx_shortest(blocked, a, b)
        assert result.feasible == bool(cells)
        assert result.length == pytest.approx(expected, rel=1e-12)
        if result.feasible:
            check_path(grid, result, a, b)
            # every move is a free segment under the segment model (the independent oracle)
            _pathcheck.check_path(blocked, result.path, a, b)


def test_graph_cached_and_read_only() -> None:
    blocked = np.random.default_rng(5).random((6, 7)) < 0.3
    graph = grid_graph(blocked)
    assert graph is grid_graph(blocked.copy()) and graph is not GridGraph.of(blocked)
    assert not graph.index.flags.writeable and not graph.cells.flags.writeable
    for y, x in np.argwhere(~blocked):
        assert tuple(graph.cells[graph.index[y, x]]) == (x, y)
    assert (graph.index[blocked] == -1).all()


def test_search_beyond_the_first_limit() -> None:
    """A goal farther than the first distance limit (a long detour) is still found."""
    blocked = np.zeros((41, 41), dtype=bool)
    blocked[1:, 20] = True  # a wall with a gap at the bottom only
    grid = GridMap.from_array(blocked, start=(19, 40), goal=(21, 40))
    result = shortest_grid_path(grid)
    assert result.length > 1.25 * octile_distance((19, 40), (21, 40)) + 4  # beyond the guess
    assert result.length == pytest.approx(_nxgrid.nx_shortest(blocked, (19, 40), (21, 40))[1])


def test_real_scenarios_optimal_lengths() -> None:
    """Every fourth problem of ost003d-random-1.scen: the published optimum, to 1e-6."""
    if not SHARED.is_dir():
        pytest.skip(f"optional Moving AI data not found at {SHARED} (absent in a fresh clone)")
    from planning import read_scenarios

    scenarios = read_scenarios(SHARED / "ost003d-random-1.scen")
    grid = GridMap.from_movingai(SHARED / "ost003d.map", start=(100, 100), goal=(100, 100))
    assert len(scenarios) == 1000
    for s in scenarios[::4]:
        result = shortest_grid_path(grid, start=s.start, goal=s.goal)
        assert result.length == pytest.approx(s.optimal_length, abs=1e-6)


def test_short_queries_on_a_large_map() -> None:
    """Queries short for their map take the bidirectional limited search; same optima."""
    rng = np.random.default_rng(77)
    blocked = rng.random((60, 60)) < 0.3
    free = np.argwhere(~blocked)
    grid = GridMap.from_array(blocked, start=tuple(free[0][::-1]), goal=tuple(free[0][::-1]))
    graph = _nxgrid.nx_grid_graph(blocked)
    import networkx as nx

    for _ in range(30):
        y, x = free[rng.integers(len(free))]
        near = free[(np.abs(free - (y, x)).max(axis=1) <= 8)]
        v, u = near[rng.integers(len(near))]
        a, b = (int(x), int(y)), (int(u), int(v))
        result = shortest_grid_path(grid, start=a, goal=b)
        try:
            expected = nx.astar_path_length(graph, a, b, heuristic=math.dist, weight="weight")
        except nx.NetworkXNoPath:
            expected = math.inf
        assert result.length == pytest.approx(expected, rel=1e-12)
        if result.feasible:
            _pathcheck.check_path(blocked, result.path, a, b, result.length)
