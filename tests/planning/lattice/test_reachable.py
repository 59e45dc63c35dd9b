"""The reachable table against brute force, and the restricted sampler's feasibility guarantee."""

from __future__ import annotations

import importlib.util
import itertools
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning import GridMap, benchmark_maps, count_paths, optimal_path, sample_paths
from planning.lattice.collision import COLLISIONS
from planning.lattice.frame import Frame
from planning.lattice.reachable import check_climbs, reachable_table, sample_reachable


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, Path(__file__).parents[1].joinpath(f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_pathcheck = _load("_pathcheck")

CLASSES = ("diagonal", "monotone")


def _compositions(total: int, parts: int):
    """Every tuple of ``parts`` non-negative integers summing to ``total``."""
    for cuts in itertools.combinations_with_replacement(range(total + 1), parts - 1):
        bounds = (0, *cuts, total)
        yield tuple(bounds[i + 1] - bounds[i] for i in range(parts))


def _suffix_free(frame: Frame, collision: str, x: int, y: int, climbs: tuple[int, ...]) -> bool:
    """Whether the climbs from node ``(x, y)`` to the goal form a free path of the class."""
    low = frame.min_heights()
    if y < low[x]:
        return False
    for step, s in enumerate(climbs[:-1], start=x + 1):
        if not frame.transition_free(step, y, y + s, collision) or y + s < low[step]:
            return False
        y += s
    if frame.path_class == "diagonal" and frame.a > 0 and y != frame.b:
        return False
    return bool(frame.final_free(np.array([y]), collision)[0])


def _brute_reach(frame: Frame, collision: str) -> np.ndarray:
    reach = np.zeros((frame.a + 1, frame.b + 1), dtype=bool)
    for x in range(frame.a + 1):
        for y in range(frame.b + 1):
            reach[x, y] = any(_suffix_free(frame, collision, x, y, c)
                              for c in _compositions(frame.b - y, frame.a - x + 1))
    return reach


def _random_map(rng: np.random.Generator) -> GridMap:
    h, w = (int(v) for v in rng.integers(2, 6, size=2))
    blocked = rng.random((h, w)) < rng.uniform(0.1, 0.45)
    start = (int(rng.integers(w)), int(rng.integers(h)))
    goal = (int(rng.integers(w)), int(rng.integers(h)))
    blocked[start[1], start[0]] = blocked[goal[1], goal[0]] = False
    return GridMap(blocked, start, goal)


def _tiny_feasible_tables(rng: np.random.Generator, collision: str, count: int, *, max_a: int,
                          max_b: int, min_a: int = 0) -> Iterator[tuple[GridMap, Frame, Any]]:
    """``(map, frame, table)`` for the frames (both path classes) of random tiny maps with
    ``min_a <= a <= max_a``, ``b <= max_b`` and a feasible table, until ``count`` are given (the
    second frame of the last map may pass it)."""
    given = 0
    while given < count:
        grid = _random_map(rng)
        for path_class in CLASSES:
            frame = Frame.of(grid, path_class=path_class)
            if not (min_a <= frame.a <= max_a and frame.b <= max_b):
                continue
            table = reachable_table(frame, collision)
            if table.feasible:
                given += 1
                yield grid, frame, table


def _feasible_words(frame: Frame, collision: str) -> set[tuple[int, ...]]:
    return {c for c in _compositions(frame.b, frame.a + 1)
            if _suffix_free(frame, collision, 0, 0, c)}


@pytest.mark.parametrize("collision", COLLISIONS)
def test_reach_equals_brute_force_on_random_maps(collision):
    rng = np.random.default_rng(19)
    checked = 0
    for _ in range(40):
        grid = _random_map(rng)
        for side, path_class in itertools.product(("above", "below"), CLASSES):
            frame = Frame.of(grid, side=side, path_class=path_class)
            table = reachable_table(frame, collision)
            assert table.reach.tolist() == _brute_reach(frame, collision).tolist()
            n = count_paths(grid, side=side, collision=collision, path_class=path_class)
            assert table.feasible == (n > 0)
            checked += table.feasible
    assert checked > 20  # the maps are not all infeasible


def _all_rank_vectors(frame: Frame) -> np.ndarray:
    """Lambda vectors reaching every rank of every allowed set (sets have at most b + 1)."""
    step = 1.0 / np.lcm.reduce(np.arange(1, frame.b + 1)) if frame.b else 1.0
    grid = np.arange(0.0, 1.0 + step / 2, step)
    vectors = np.array(list(itertools.product(grid, repeat=frame.a)))
    if frame.a == 0:
        vectors = np.zeros((1, 0))
    return np.vstack([vectors.T, np.zeros((1, vectors.shape[0]))])


@pytest.mark.parametrize("collision", COLLISIONS)
def test_every_vector_is_feasible_and_every_feasible_word_is_reached(collision):
    """Exhaustive on tiny maps: the restricted sampler's support is exactly the feasible words."""
    rng = np.random.default_rng(5)
    for _, frame, table in _tiny_feasible_tables(rng, collision, 25, max_a=3, max_b=4):
        climbs = table.climbs(_all_rank_vectors(frame))
        first, _, count = check_climbs(frame, climbs, collision)
        assert (first == -1).all() and (count == 0).all()
        drawn = {tuple(int(v) for v in col) for col in climbs.T}
        assert drawn == _feasible_words(frame, collision)


def _polyline(frame: Frame, climbs: np.ndarray) -> list[tuple[int, int]]:
    heights = np.concatenate([[0], np.cumsum(climbs[:-1])])
    pts = frame.to_map(np.stack([np.arange(heights.size), heights], axis=-1))
    points = [tuple(int(v) for v in p) for p in pts]
    if points[-1] != frame.goal:
        points.append(frame.goal)
    return points


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), size=st.integers(3, 14),
       density=st.floats(0.0, 0.4), collision=st.sampled_from(tuple(COLLISIONS)),
       path_class=st.sampled_from(CLASSES), side=st.sampled_from(("above", "below")))
def test_hypothesis_every_lambda_vector_gives_a_collision_free_path(
        seed, size, density, collision, path_class, side):
    rng = np.random.default_rng(seed)
    blocked = rng.random((size, size)) < density
    blocked[0, 0] = blocked[-1, -1] = False
    grid = GridMap(blocked, (0, 0), (size - 1, size - 1))
    frame = Frame.of(grid, side=side, path_class=path_class)
    table = reachable_table(frame, collision)
    lam = rng.random((frame.a + 1, 50)) ** rng.uniform(0.2, 5.0)
    lam[:, 0], lam[:, 1] = 0.0, 1.0  # the box's corners
    climbs = table.climbs(lam)
    assert (climbs >= 0).all() and (climbs.sum(axis=0) == frame.b).all()
    first, _, _ = check_climbs(frame, climbs, collision)
    if not table.feasible:
        assert count_paths(grid, side=side, collision=collision, path_class=path_class) == 0
        return
    assert (first == -1).all()
    low = frame.min_heights()
    heights = np.cumsum(climbs[:-1], axis=0)
    assert (heights >= low[1:, None]).all()
    if collision == "segment":  # the independent exact check of the swept cells
        for col in climbs.T[:5]:
            _pathcheck.check_path(grid.blocked, _polyline(frame, col), grid.start, grid.goal)


def test_sample_reachable_is_the_paper_sampler_on_an_empty_map():
    grid = GridMap.from_array(np.zeros((20, 20), dtype=bool))
    for alpha in (0.0, 0.3, 1.0, 4.0):
        ours = sample_reachable(grid, alpha, size=500, rng=3)
        paper = sample_paths(grid, alpha, size=500, rng=3)
        assert np.array_equal(ours.climbs, paper.climbs)
        assert np.allclose(ours.lengths, paper.lengths, rtol=1e-12)


def test_sample_reachable_is_feasible_on_every_benchmark_map():
    for name, grid in benchmark_maps().items():
        for collision in COLLISIONS:
            batch = sample_reachable(grid, np.repeat([0.0, 0.5, 2.0, 10.0], 100), size=400, rng=1,
                                     collision=collision)
            assert batch.feasible.all(), (name, collision)
            assert (batch.collisions == 0).all()
            path = batch.path(3)
            assert path.feasible and path.polyline[-1] == grid.goal


def test_table_is_cached_per_frame_and_collision():
    grid = benchmark_maps()["map11"]
    frame = Frame.of(grid)
    assert reachable_table(frame, "segment") is reachable_table(frame, "segment")
    assert reachable_table(frame, "node") is not reachable_table(frame, "segment")


def test_no_feasible_path_falls_back_to_the_paper_range():
    grid = GridMap.from_text("..\n#.\n..")
    frame = Frame.of(grid, side="below")
    table = reachable_table(frame, "segment")
    assert not table.feasible
    climbs = table.climbs(np.array([[0.0, 1.0], [0.0, 1.0], [0.0, 0.0]]))
    first, _, _ = check_climbs(frame, climbs, "segment")
    assert (first > 0).all()


def test_unknown_collision_model_is_refused():
    from planning.errors import PathOptionError
    with pytest.raises(PathOptionError, match="collision model"):
        reachable_table(Frame.of(GridMap.from_text("..\n..")), "corner")


@pytest.mark.parametrize("collision", COLLISIONS)
def test_follow_reaches_exactly_the_feasible_paths(collision):
    """Exhaustive on tiny maps: each feasible path follows its own heights; targets stay feasible."""
    rng = np.random.default_rng(8)
    for _, frame, table in _tiny_feasible_tables(rng, collision, 20, max_a=4, max_b=5, min_a=1):
        words = sorted(_feasible_words(frame, collision))
        heights = np.array([np.cumsum(w[:-1]) for w in words], dtype=float).T
        climbs = table.follow(heights.reshape(frame.a, -1))
        assert [tuple(int(v) for v in c) for c in climbs.T] == words
        noisy = table.follow(rng.uniform(-2, frame.b + 2, size=(frame.a, 200)))
        first, _, _ = check_climbs(frame, noisy, collision)
        assert (first == -1).all()


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), size=st.integers(3, 16), density=st.floats(0.0, 0.4),
       collision=st.sampled_from(tuple(COLLISIONS)), path_class=st.sampled_from(CLASSES))
def test_hypothesis_every_target_vector_gives_a_collision_free_path(
        seed, size, density, collision, path_class):
    rng = np.random.default_rng(seed)
    blocked = rng.random((size, size)) < density
    blocked[0, 0] = blocked[-1, -1] = False
    grid = GridMap(blocked, (0, 0), (size - 1, size - 1))
    frame = Frame.of(grid, path_class=path_class)
    table = reachable_table(frame, collision)
    if not table.feasible:
        return
    climbs = table.follow(rng.uniform(-1, size + 1, size=(frame.a, 30)))
    first, _, _ = check_climbs(frame, climbs, collision)
    assert (first == -1).all()


def _nearest_brute(ok_row: np.ndarray, target: float, b: int) -> int:
    """The allowed height nearest ``target`` (clipped to [0, b]), the lower one on a tie."""
    t = min(max(target, 0.0), float(b))
    heights = np.flatnonzero(ok_row)
    dist = np.abs(heights - t)
    return int(heights[np.flatnonzero(dist == dist.min())[0]])


@pytest.mark.parametrize("collision", COLLISIONS)
@pytest.mark.parametrize("path_class", CLASSES)
def test_follow_takes_the_nearest_allowed_height_step_by_step(collision, path_class):
    """follow against a step-by-step brute force on the allowed matrices, ties included."""
    rng = np.random.default_rng(21)
    for _ in range(6):
        size = int(rng.integers(4, 12))
        blocked = rng.random((size, size)) < 0.3
        blocked[0, 0] = blocked[-1, -1] = False
        frame = Frame.of(GridMap(blocked, (0, 0), (size - 1, size - 1)), path_class=path_class)
        table = reachable_table(frame, collision)
        targets = rng.uniform(-2, frame.b + 2, size=(frame.a, 40))
        targets[:, :10] = np.round(targets[:, :10])  # integer targets
        targets[:, 10:20] = np.floor(targets[:, 10:20]) + 0.5  # exact ties
        climbs = table.follow(targets)
        for j in range(targets.shape[1]):
            y = 0
            for x in range(1, frame.a + 1):
                nxt = _nearest_brute(table.allowed(x)[y], float(targets[x - 1, j]), frame.b)
                assert climbs[x - 1, j] == nxt - y
                y = nxt
            assert climbs[frame.a, j] == frame.b - y


@pytest.mark.parametrize("collision", COLLISIONS)
def test_check_climbs_against_segment_by_segment(collision):
    """The vectorised checker against one transition_free call per segment, colliding paths too."""
    rng = np.random.default_rng(5)
    grid = benchmark_maps()["map11"]
    frame = Frame.of(grid)
    heights = np.sort(rng.integers(0, frame.b + 1, size=(frame.a, 60)), axis=0)
    climbs = np.vstack([heights[:1], np.diff(heights, axis=0), frame.b - heights[-1:]])
    first, lengths, count = check_climbs(frame, climbs, collision)
    for j in range(climbs.shape[1]):
        y, bad = 0, []
        for x in range(1, frame.a + 1):
            nxt = y + int(climbs[x - 1, j])
            if not frame.transition_free(x, y, nxt, collision):
                bad.append(x)
            y = nxt
        if not frame.final_free(np.array([y]), collision)[0]:
            bad.append(frame.a + 1)
        assert count[j] == len(bad)
        assert first[j] == (bad[0] if bad else -1)
        expected = sum(np.sqrt(1.0 + float(s) ** 2) for s in climbs[:frame.a, j])
        assert lengths[j] == pytest.approx(expected + climbs[frame.a, j], rel=1e-12)


def _band_optimum(frame: Frame, collision: str, base: np.ndarray, width: int) -> float:
    """Brute force: the shortest feasible word whose heights stay within ``width`` of ``base``."""
    best = np.inf
    for word in _feasible_words(frame, collision):
        heights = np.concatenate([[0], np.cumsum(word[:-1])])
        if np.all(np.abs(heights - base) <= width):
            steps = np.array(word[:-1], dtype=float)
            best = min(best, float(np.sqrt(1.0 + steps ** 2).sum() + word[-1]))
    return best


@pytest.mark.parametrize("collision", COLLISIONS)
def test_tighten_is_the_shortest_feasible_path_in_the_band(collision):
    """Exhaustive on tiny maps: tighten = brute-force band optimum; never longer; feasible."""
    rng = np.random.default_rng(12)
    for grid, frame, table in _tiny_feasible_tables(rng, collision, 15, max_a=4, max_b=5, min_a=1):
        given = table.follow(rng.uniform(-1, frame.b + 1, size=(frame.a, 12)))
        _, before, _ = check_climbs(frame, given, collision)
        assert (table.tighten(given, 0) == given).all()
        for width in (1, 2, frame.b):
            taut = table.tighten(given, width)
            first, after, _ = check_climbs(frame, taut, collision)
            assert (first == -1).all() and (after <= before + 1e-12).all()
            for j in range(given.shape[1]):
                base = np.concatenate([[0], np.cumsum(given[:frame.a, j])])
                assert after[j] == pytest.approx(
                    _band_optimum(frame, collision, base, width), abs=1e-9)
            if width == frame.b:  # the whole frame: the exact optimum
                spec = {"collision": collision, "path_class": frame.path_class}
                assert after.max() == pytest.approx(
                    optimal_path(grid, **spec).length, abs=1e-9)


@pytest.mark.parametrize("collision", COLLISIONS)
def test_compiled_kernels_equal_the_vectorised_code(collision):
    """follow and tighten: the numba kernels against the column-by-column code (large tables)."""
    from planning.lattice.reachable import ReachableTable

    rng = np.random.default_rng(3)
    for name in ("map09", "map11", "map18"):
        for path_class in CLASSES:
            frame = Frame.of(benchmark_maps()[name], path_class=path_class)
            table = reachable_table(frame, collision)
            plain = ReachableTable(frame, collision, table.reach)
            plain._rows["stacked"] = None  # as for a table too large to stack
            targets = rng.uniform(-3, frame.b + 3, size=(frame.a, 64))
            climbs = table.follow(targets)
            assert (plain.follow(targets) == climbs).all()
            for width in (1, 2, 3):
                assert (plain.tighten(climbs, width) == table.tighten(climbs, width)).all()
