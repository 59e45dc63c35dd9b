"""Exact baselines: optimum vs brute force, counts vs formulas and a slow DP, uniform sampling."""

import importlib.util
import math
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from scipy.stats import chisquare

from catalan import catalan_number
from planning import (
    GridMap,
    InvalidCell,
    PathOptionError,
    count_paths,
    optimal_path,
    sample_feasible,
)

_spec = importlib.util.spec_from_file_location("_pathref", Path(__file__).parents[1].joinpath("_pathref.py"))
ref = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(ref)

MODELS = ("node", "staircase", "segment")


def random_grid(width, height, density, seed):
    rng = np.random.default_rng(seed)
    blocked = rng.random((height, width)) < density
    blocked[0, 0] = blocked[-1, -1] = False
    return GridMap.from_array(blocked)


def frame_blocked(grid, side):
    return grid.blocked if side == "above" else grid.blocked.T


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("family", ["diagonal", "monotone"])
def test_optimum_and_count_match_brute_force(seed, family):
    n = 4 + seed % 3  # 4..6 (at 7 the brute force took 5 s of CPU per class, the rest together 3 s)
    grid = random_grid(n, n, 0.15 + 0.03 * seed, seed)
    for side in ("above", "below"):
        blocked = frame_blocked(grid, side)
        for collision in MODELS:
            feasible = [c for c in ref.all_climbs(n - 1, n - 1, family)
                        if not ref.colliding_steps(blocked, c, collision)]
            best = optimal_path(grid, side=side, collision=collision, path_class=family)
            assert count_paths(grid, side=side, collision=collision, path_class=family) == len(
                feasible)
            if not feasible:
                assert not best.feasible and math.isinf(best.length)
                assert best.reason.startswith("no feasible path")
                continue
            assert best.feasible and best.reason == "ok"
            assert best.climbs in feasible
            assert best.length == pytest.approx(min(ref.length_of(c) for c in feasible))
            assert best.length == pytest.approx(ref.length_of(best.climbs))


@pytest.mark.parametrize(("width", "height"), [(3, 6), (6, 3), (5, 7), (1, 4), (4, 1)])
def test_rectangles_match_brute_force(width, height):
    grid = random_grid(width, height, 0.2, width * 10 + height)
    for side in ("above", "below"):
        blocked = frame_blocked(grid, side)
        b, a = blocked.shape[0] - 1, blocked.shape[1] - 1
        for family in ("diagonal", "monotone"):
            for collision in MODELS:
                feasible = [c for c in ref.all_climbs(a, b, family)
                            if not ref.colliding_steps(blocked, c, collision)]
                kw = dict(side=side, collision=collision, path_class=family)
                assert count_paths(grid, **kw) == len(feasible)
                best = optimal_path(grid, **kw)
                assert best.feasible == bool(feasible)
                if feasible:
                    assert best.length == pytest.approx(min(ref.length_of(c) for c in feasible))


@pytest.mark.parametrize("n", [1, 2, 5, 12, 30])
def test_counts_on_empty_square_maps(n):
    grid = GridMap.from_array(np.zeros((n, n), dtype=bool))
    for collision in MODELS:
        assert count_paths(grid, collision=collision) == catalan_number(n - 1)
        assert count_paths(grid, side="below", collision=collision) == catalan_number(n - 1)
        assert count_paths(grid, collision=collision, path_class="monotone") == math.comb(
            2 * n - 2, n - 1)


@pytest.mark.parametrize(("a", "b"), [(2, 3), (3, 5), (7, 4), (5, 10), (4, 12), (6, 9), (1, 9)])
def test_counts_on_empty_rectangles(a, b):
    grid = GridMap.from_array(np.zeros((b + 1, a + 1), dtype=bool))
    diagonal = count_paths(grid, collision="node")
    assert diagonal == sum(1 for _ in ref.all_climbs(a, b, "diagonal"))
    if math.gcd(a, b) == 1:  # rational Catalan number
        assert diagonal == math.comb(a + b, a) // (a + b)
    if b % a == 0:  # Fuss-Catalan number
        m = b // a
        assert diagonal == math.comb((m + 1) * a, a) // (m * a + 1)
    assert count_paths(grid, path_class="monotone") == math.comb(a + b, a)


def test_counts_to_intermediate_goals_are_catalan():
    grid = GridMap.from_array(np.zeros((9, 9), dtype=bool))
    for k in range(9):
        assert count_paths(grid, goal=(k, k), collision="node") == catalan_number(k)


@pytest.mark.parametrize("seed", range(4))
def test_counts_match_slow_dp_on_random_maps(seed):
    grid = random_grid(11, 9, 0.12, 100 + seed)
    for family in ("diagonal", "monotone"):
        for collision in MODELS:
            assert count_paths(grid, path_class=family, collision=collision) == ref.slow_count(
                grid.blocked, family, collision)


def test_big_counts_are_exact_python_ints():
    grid = GridMap.from_array(np.zeros((60, 60), dtype=bool))
    count = count_paths(grid, path_class="monotone", collision="node")
    assert type(count) is int and count == math.comb(118, 59)


def test_reflection_matches_reflected_map():
    grid = random_grid(7, 6, 0.15, 5)
    flipped = GridMap.from_array(grid.blocked[:, ::-1])
    for collision in MODELS:
        here = optimal_path(grid, start=(6, 0), goal=(0, 5), collision=collision)
        there = optimal_path(flipped, collision=collision)
        assert here.feasible == there.feasible
        if here.feasible:
            assert here.climbs == there.climbs and here.length == pytest.approx(there.length)
            assert [(6 - x, y) for x, y in here.nodes] == list(there.nodes)
        assert count_paths(grid, start=(6, 0), goal=(0, 5), collision=collision) == count_paths(
            flipped, collision=collision)


def test_no_feasible_path_is_a_normal_result():
    grid = GridMap.from_text("...\n.#.\n...")
    best = optimal_path(grid, collision="segment")
    assert not best.feasible and best.climbs == () and math.isinf(best.length)
    assert "no feasible path" in best.reason
    assert count_paths(grid) == 0
    drawn = sample_feasible(grid, rng=0)
    assert not drawn.feasible


def test_sample_feasible_is_uniform():
    grid = random_grid(6, 6, 0.15, 3)
    kw = dict(collision="segment", path_class="monotone")
    total = count_paths(grid, **kw)
    assert 10 <= total <= 60
    draws = sample_feasible(grid, size=40 * total, rng=11, **kw)
    assert all(p.feasible and not ref.colliding_steps(grid.blocked, p.climbs, "segment")
               for p in draws)
    freq = Counter(p.climbs for p in draws)
    assert len(freq) == total
    assert chisquare(list(freq.values())).pvalue > 1e-3


def test_sample_feasible_single_and_reproducible():
    grid = random_grid(8, 8, 0.1, 4)
    one = sample_feasible(grid, rng=5)
    assert one.feasible and one == sample_feasible(grid, rng=5)
    assert one.nodes[0] == grid.start and one.polyline[-1] == grid.goal


def test_unknown_options_raise():
    grid = GridMap.from_array(np.zeros((3, 3), dtype=bool))
    with pytest.raises(PathOptionError, match=r"'edge'.*'node', 'staircase', 'segment'"):
        optimal_path(grid, collision="edge")
    with pytest.raises(PathOptionError, match="side 'left'"):
        count_paths(grid, side="left")
    with pytest.raises(PathOptionError, match="path class 'any'"):
        sample_feasible(grid, path_class="any")
    with pytest.raises(PathOptionError, match=r"goal \(5, 5\)"):
        count_paths(grid, goal=(5, 5))
    with pytest.raises(PathOptionError, match=r"goal must be a pair"):
        optimal_path(grid, goal=(5, 5.5))


def test_bad_cells_are_bad_input_of_optimal_path():
    grid = GridMap.from_text("...\n.#.\n#..")  # the default start (0, 0) is blocked
    with pytest.raises(InvalidCell, match=r"^start \(0, 0\) is a blocked cell \(the map's "):
        optimal_path(grid)
    with pytest.raises(InvalidCell, match=r"goal \(7, 0\) is outside the map"):
        optimal_path(grid, start=(1, 0), goal=(7, 0))
    assert optimal_path(grid, start=(1, 0), path_class="monotone").feasible
