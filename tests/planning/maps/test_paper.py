"""Tests of planning.maps.paper (the benchmark maps): structure, determinism, and feasibility proofs.

Feasibility is proved by an independent exact dynamic programme over (column, height) written
here from the geometry of issue 5 (the oracle), whose optimal paths are then re-checked cell by
cell against exact rational geometry of the three collision models.
"""

from __future__ import annotations

import importlib
from fractions import Fraction
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from planning import GridMap, benchmark_map_descriptions, benchmark_maps

bm_module = importlib.import_module("planning.maps.paper")

MODELS = ("node", "staircase", "segment")
NARROW = ("map11", "map12", "map13", "map19")


# -- the oracle --------------------------------------------------------------------------------


def step_columns(model: str, y0, t):
    """Cells of the step from (x-1, y0) to (x, y0+t): list of (column offset, lo, hi)."""
    if model == "node":
        return [(1, y0 + t, y0 + t)]
    if model == "staircase":
        return [(0, y0, y0 + t), (1, y0 + t, y0 + t)]
    return [(0, y0, y0 + (t + 1) // 2), (1, y0 + t // 2, y0 + t)]


def oracle_shortest(blocked: np.ndarray, model: str) -> tuple[float, list[int] | None]:
    """Exact shortest above-diagonal path on a square map: (length, heights Y_0..Y_{N-1})."""
    n = blocked.shape[0]
    if blocked[0, 0]:
        return float("inf"), None
    cum = np.zeros((n, n + 1), dtype=int)
    cum[:, 1:] = np.cumsum(blocked.T, axis=1)
    y0, y1 = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    rise = np.maximum(y1 - y0, 0)
    cost = np.sqrt(1.0 + rise**2)
    dist = np.full(n, np.inf)
    dist[0] = 0.0
    parents = []
    for x in range(1, n):
        ok = (y1 >= y0) & (y1 >= x)
        for dcol, lo, hi in step_columns(model, y0, rise):
            col = cum[x - 1 + dcol]
            ok &= col[np.minimum(hi, n - 1) + 1] - col[lo] == 0
        total = np.where(ok, dist[:, None] + cost, np.inf)
        parents.append(total.argmin(axis=0))
        dist = total.min(axis=0)
    if not np.isfinite(dist[n - 1]):
        return float("inf"), None
    heights = [n - 1]
    for parent in reversed(parents):
        heights.append(int(parent[heights[-1]]))
    return float(dist[n - 1]), heights[::-1]


def segment_meets_cell(x0: int, y0: int, t: int, cx: int, cy: int) -> bool:
    """Exact: does the segment (x0, y0)-(x0+1, y0+t) meet the closed square centred on (cx, cy)?"""
    half = Fraction(1, 2)
    lo, hi = max(Fraction(0), cx - half - x0), min(Fraction(1), cx + half - x0)
    if t == 0:
        return lo <= hi and abs(y0 - cy) <= half
    lo = max(lo, Fraction(cy - y0) / t - half / t)
    hi = min(hi, Fraction(cy - y0) / t + half / t)
    return lo <= hi


def geometric_cells(model: str, heights: list[int]) -> set[tuple[int, int]]:
    """The cells a path occupies, from the definitions (no shared code with the oracle)."""
    cells = {(0, heights[0])}
    for x, (ya, yb) in enumerate(pairwise(heights), start=1):
        if model == "node":
            cells.add((x, yb))
        elif model == "staircase":
            cells.update((x - 1, y) for y in range(ya, yb + 1))
            cells.add((x, yb))
        else:
            cells.update(
                (cx, cy)
                for cx in (x - 2, x - 1, x, x + 1)
                for cy in range(ya - 1, yb + 2)
                if segment_meets_cell(x - 1, ya, yb - ya, cx, cy)
            )
    return cells


# -- the oracle's own correctness -------------------------------------------------------------


@pytest.mark.parametrize("t", range(7))
@pytest.mark.parametrize("y0", [0, 3])
def test_segment_columns_match_exact_geometry(t: int, y0: int) -> None:
    ((_, lo0, hi0), (_, lo1, hi1)) = step_columns("segment", y0, t)
    expected = {(4, y) for y in range(lo0, hi0 + 1)} | {(5, y) for y in range(lo1, hi1 + 1)}
    assert geometric_cells("segment", [y0, y0 + t]) == {(x - 4, y) for x, y in expected}
    got = {
        (cx, cy)
        for cx in range(2, 8)
        for cy in range(y0 - 2, y0 + t + 3)
        if segment_meets_cell(4, y0, t, cx, cy)
    }
    assert got == expected


def test_segment_diagonal_step_takes_four_cells() -> None:
    # no corner cutting: a diagonal step touches both side cells at the shared corner
    assert geometric_cells("segment", [0, 1]) == {(0, 0), (0, 1), (1, 0), (1, 1)}


def _brute_force_shortest(blocked: np.ndarray, model: str) -> float:
    """All above-diagonal paths of a small square map, by explicit enumeration."""
    n = blocked.shape[0]
    best = float("inf")
    stack = [[0]]
    while stack:
        heights = stack.pop()
        x = len(heights)
        if x == n:
            if heights[-1] == n - 1:
                cells = geometric_cells(model, heights)
                if all(not blocked[cy, cx] for cx, cy in cells if 0 <= cx < n and 0 <= cy < n):
                    best = min(best, sum(np.hypot(1, b - a) for a, b in pairwise(heights)))
            continue
        stack.extend([*heights, y] for y in range(max(heights[-1], x), n))
    return best


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("model", MODELS)
def test_oracle_against_brute_force(seed: int, model: str) -> None:
    rng = np.random.default_rng(seed)
    n = 5 + seed % 2
    blocked = rng.random((n, n)) < 0.2
    blocked[0, 0] = blocked[-1, -1] = False
    expected = _brute_force_shortest(blocked, model)
    length, heights = oracle_shortest(blocked, model)
    assert length == pytest.approx(expected)
    if heights is not None:
        assert all(b >= a for a, b in pairwise(heights))
        assert all(y >= x for x, y in enumerate(heights))


# -- the maps ----------------------------------------------------------------------------------


def test_twenty_ordered_maps() -> None:
    maps = benchmark_maps()
    assert list(maps) == [f"map{i:02d}" for i in range(1, 21)]
    for name, grid in maps.items():
        assert isinstance(grid, GridMap)
        assert grid.shape == (50, 50)
        assert grid.start == (0, 0) and grid.goal == (49, 49)
        assert grid.name == name
        assert grid.blocked.any()
        # every map has obstacles in the triangle above the diagonal
        assert np.triu(grid.blocked.T, k=1).any()


def test_mapping_is_read_only_and_cached() -> None:
    maps = benchmark_maps()
    with pytest.raises(TypeError):
        maps["map01"] = maps["map02"]  # type: ignore[index]
    assert benchmark_maps() is maps


def test_deterministic_rebuild() -> None:
    for name, builder in bm_module._BUILDERS.items():
        assert np.array_equal(builder(), benchmark_maps()[name].blocked)


def test_maps_differ() -> None:
    arrays = [grid.blocked.tobytes() for grid in benchmark_maps().values()]
    assert len(set(arrays)) == 20


def test_descriptions() -> None:
    descriptions = benchmark_map_descriptions()
    assert list(descriptions) == list(benchmark_maps())
    assert all(len(text) > 20 and "\n" not in text for text in descriptions.values())


@pytest.mark.parametrize("name", [f"map{i:02d}" for i in range(1, 21)])
def test_feasible_under_every_model(name: str) -> None:
    grid = benchmark_maps()[name]
    for model in MODELS:
        length, heights = oracle_shortest(grid.blocked, model)
        assert np.isfinite(length), (name, model)
        assert heights is not None and heights[0] == 0 and heights[-1] == 49
        assert all(y >= x for x, y in enumerate(heights)), "not above the diagonal"
        cells = geometric_cells(model, heights)
        assert all(grid.is_free(cx, cy) for cx, cy in cells), (name, model)
        steps = [b - a for a, b in pairwise(heights)]
        assert length == pytest.approx(sum(np.hypot(1, s) for s in steps))


@pytest.mark.parametrize("name", [f"map{i:02d}" for i in range(1, 11)])
def test_first_ten_block_the_diagonal(name: str) -> None:
    # the straight diagonal (heights 0, 1, ..., 49; climbs (1,)*49 + (0,)) collides under every
    # model, so the shortest above-diagonal path is longer than it: it must go around
    blocked = benchmark_maps()[name].blocked
    diagonal = list(range(50))
    for model in MODELS:
        cells = [(cx, cy) for cx, cy in geometric_cells(model, diagonal) if 0 <= cx < 50 and 0 <= cy < 50]
        assert any(blocked[cy, cx] for cx, cy in cells), (name, model)
        assert oracle_shortest(blocked, model)[0] > 49 * np.sqrt(2) + 0.1, (name, model)


GAPS = {
    "map11": [[(14, 28), (14, 29), (14, 30)]],
    "map12": [[(25, 36), (25, 37)]],
    "map13": [[(15, 19), (16, 19)], [(32, 43), (32, 44)]],
    "map19": [[(10, 14), (11, 14)], [(15, 24), (16, 24)], [(20, 35), (21, 35)]],
}


@pytest.mark.parametrize("name", NARROW)
def test_narrow_passages_are_the_only_way(name: str) -> None:
    blocked = benchmark_maps()[name].blocked
    for gap in GAPS[name]:
        assert len({x for x, _ in gap}) <= 2 and len({y for _, y in gap}) <= 3
        closed = blocked.copy()
        for x, y in gap:
            assert not closed[y, x]
            closed[y, x] = True
        for model in ("staircase", "segment"):
            assert oracle_shortest(closed, model)[0] == float("inf"), (name, gap, model)


# -- against the paths helper's exact solver and sampler ---------------------------------------


@pytest.mark.parametrize("name", [f"map{i:02d}" for i in range(1, 21)])
def test_optimal_path_agrees_with_the_oracle(name: str) -> None:
    from planning import optimal_path

    grid = benchmark_maps()[name]
    for model in MODELS:
        result = optimal_path(grid, side="above", collision=model)
        assert result.feasible, (name, model, result.reason)
        assert result.length == pytest.approx(oracle_shortest(grid.blocked, model)[0], abs=1e-9)
        heights = [y for _, y in result.nodes]
        assert [x for x, _ in result.nodes] == list(range(50)) and heights[-1] == 49
        assert all(grid.is_free(cx, cy) for cx, cy in geometric_cells(model, heights))


def _feasible_share(name: str, per_alpha: int) -> np.ndarray:
    from planning import sample_paths

    alphas = np.geomspace(0.03, 30.0, 31)
    batch = sample_paths(benchmark_maps()[name], np.repeat(alphas, per_alpha),
                         size=alphas.size * per_alpha, rng=2026)
    return batch.feasible.reshape(alphas.size, per_alpha).mean(axis=1)


@pytest.mark.parametrize("name", NARROW)
def test_narrow_passages_miss_most_samples(name: str) -> None:
    share = _feasible_share(name, 1000)
    assert 0 < share.max() < 0.2, share.max()


@pytest.mark.parametrize("name", [f"map{i:02d}" for i in range(1, 11)])
def test_first_ten_are_found_by_some_alpha(name: str) -> None:
    assert _feasible_share(name, 300).max() > 0.5


def test_docs_table_matches_descriptions() -> None:
    page = Path(__file__).resolve().parents[3] / "docs" / "planning.rst"
    text = page.read_text(encoding="utf-8")
    for name, description in benchmark_map_descriptions().items():
        assert f"{name}      {description}\n" in text, name
