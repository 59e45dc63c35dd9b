"""Legs: ordered-tree round trips, the ragged sampler against sample_paths, collision checks."""

import importlib.util
from itertools import product
from pathlib import Path

import numpy as np
import pytest

from catalan import OrderedTree
from planning import GridMap, sample_paths
from planning.routes.legs import InvalidLeg, Leg, draw_leg_climbs, leg_frames, legs_free

_spec = importlib.util.spec_from_file_location(
    "_pathcheck", Path(__file__).parents[1].joinpath("_pathcheck.py"))
oracle = importlib.util.module_from_spec(_spec)  # the independent cell-by-cell checker
_spec.loader.exec_module(oracle)


def polyline_free(blocked, nodes) -> bool:
    """Whether no vertex or segment of the polyline touches a blocked or outside cell."""
    pts = [tuple(p) for p in nodes]
    return all(oracle.segment_collision(blocked, p, q) is None
               for p, q in zip(pts, pts[1:] or pts, strict=False))


def _compositions(total: int, parts: int):
    if parts == 1:
        yield (total,)
        return
    for first in range(total + 1):
        for rest in _compositions(total - first, parts - 1):
            yield (first, *rest)


DIRECTIONS = [(1, 1), (-1, 1), (1, -1), (-1, -1)]


@pytest.mark.parametrize("dx, dy", [(dx, dy) for dx in range(5) for dy in range(5)])
def test_every_leg_converts_to_a_tree_and_back(dx, dy):
    """Exhaustive for rectangles up to 4 x 4 in the four directions: a bijection onto its image."""
    for fx, fy in DIRECTIONS:
        start, goal = (10, 10), (10 + fx * dx, 10 + fy * dy)
        a, b = min(dx, dy), max(dx, dy)
        seen = set()
        for climbs in _compositions(b, a + 1):
            leg = Leg(start, goal, climbs)
            tree, shift = leg.to_tree()
            assert isinstance(tree, OrderedTree) and tree.size == b and 0 <= shift <= b
            assert Leg.from_tree(start, goal, tree, shift) == leg
            assert leg.nodes[0] == start and leg.nodes[-1] == goal
            seen.add((tree, shift))
        assert len(seen) == len(list(_compositions(b, a + 1)))  # injective


def test_square_legs_are_the_papers_words():
    leg = Leg((0, 0), (3, 3), (1, 2, 0, 0))
    tree, shift = leg.to_tree()
    assert shift == 0 and tree.preorder_degrees() == (1, 2, 0, 0)


def test_leg_errors():
    with pytest.raises(InvalidLeg, match=r"not 3 non-negative integers summing to 4"):
        Leg((0, 0), (2, 4), (1, 1, 1))
    leg = Leg((0, 0), (1, 3), (3, 0))
    tree, _ = leg.to_tree()
    with pytest.raises(InvalidLeg, match=r"needs a tree with 4 edges and a shift in 0..4; got 3 edges"):
        Leg.from_tree((0, 0), (1, 4), tree, 0)
    bad = OrderedTree.from_preorder_degrees((1, 1, 1, 0))  # rotated back: (1, 1, 1, 0) no zeros
    with pytest.raises(InvalidLeg, match="does not end with 2 zeros"):
        Leg.from_tree((0, 0), (1, 3), bad, 0)


@pytest.mark.parametrize("seed", range(6))
def test_ragged_sampler_matches_sample_paths(seed):
    """One leg of draw_leg_climbs is exactly the monotone family of sample_paths."""
    rng = np.random.default_rng(seed)
    grid = GridMap.from_array(np.zeros((30, 40), dtype=bool))
    starts, goals, expected, rs, alphas, rhos = [], [], [], [], [], []
    for _ in range(5):
        start = tuple(int(v) for v in rng.integers(0, (40, 30)))
        goal = tuple(int(v) for v in rng.integers(0, (40, 30)))
        below, a, b, _, _ = leg_frames([start], [goal])
        side = "below" if below[0] else "above"
        alpha = float(rng.choice([0.0, 0.7, 3.0, 40.0]))
        batch = sample_paths(grid, alpha, size=3, rng=seed, side=side, path_class="monotone",
                             start=start, goal=goal, stop_at_collision=False)
        r = np.random.default_rng(seed).random((int(a[0]) + 2, 3))
        for j in range(3):
            starts.append(start)
            goals.append(goal)
            expected.append(batch.climbs[j])
            rs.append(r[:-1, j])
            rhos.append(r[-1, j])
            alphas.append(alpha)
    _, a, b, _, _ = leg_frames(starts, goals)
    rows = int(a.max()) + 1
    r = np.zeros((rows, len(rs)))
    for j, col in enumerate(rs):
        r[: col.size, j] = col
    climbs = draw_leg_climbs(a, b, np.array(alphas), np.array(rhos), r)
    for j, t in enumerate(expected):
        assert climbs[: a[j] + 1, j].tolist() == t.tolist()
        assert not climbs[a[j] + 1:, j].any()


def test_hug_limit_is_the_lower_bound_word():
    climbs = draw_leg_climbs(np.array([3]), np.array([7]), np.array([np.inf]), np.zeros(1),
                             np.full((4, 1), 0.9))
    assert climbs[:, 0].tolist() == [3, 2, 2, 0]  # ceil(7x/3) - ceil(7(x-1)/3), then 0


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("collision", ["segment", "staircase", "node"])
def test_legs_free_matches_sample_paths(seed, collision):
    """The whole-map free runs give the feasibility of the frame-based sampler, every model."""
    rng = np.random.default_rng(100 + seed)
    grid = GridMap.from_array(rng.random((14, 17)) < 0.2)
    free = np.argwhere(~grid.blocked)[:, ::-1]
    for _ in range(6):
        start, goal = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
        below, _a, _b, _, _ = leg_frames([start], [goal])
        side = "below" if below[0] else "above"
        batch = sample_paths(grid, rng.choice([0.0, 1.0, 20.0]), size=20, rng=seed,
                             side=side, path_class="monotone", start=start, goal=goal,
                             collision=collision, stop_at_collision=False)
        bad, length = legs_free(grid, [start] * 20, [goal] * 20, batch.t.T, collision)
        assert ((bad == 0) == batch.feasible).all()
        assert (bad == batch.collisions).all()
        np.testing.assert_allclose(length, batch.lengths)


@pytest.mark.parametrize("seed", range(4))
def test_legs_free_against_the_segment_oracle(seed):
    """Cell by cell with exact geometry, independent of planning's swept-cell tables."""
    rng = np.random.default_rng(seed)
    grid = GridMap.from_array(rng.random((12, 12)) < 0.25)
    for _ in range(40):
        start = tuple(int(v) for v in rng.integers(0, 12, 2))
        goal = tuple(int(v) for v in rng.integers(0, 12, 2))
        _, a, b, _, _ = leg_frames([start], [goal])
        cuts = np.sort(rng.integers(0, b[0] + 1, a[0]))
        climbs = tuple(int(v) for v in np.diff(np.concatenate([[0], cuts, [b[0]]])))
        leg = Leg(start, goal, climbs)
        bad, length = legs_free(grid, [start], [goal], np.array(climbs)[:, None])
        assert (bad[0] == 0) == polyline_free(grid.blocked, leg.nodes)
        assert length[0] == pytest.approx(leg.length)


def test_all_four_directions_of_one_leg():
    grid = GridMap.from_array(np.zeros((7, 7), dtype=bool))
    for (fx, fy), swap in product(DIRECTIONS, (False, True)):
        dx, dy = (2, 5) if not swap else (5, 2)
        leg = Leg((0 if fx > 0 else 6, 0 if fy > 0 else 6),
                  (0 + dx if fx > 0 else 6 - dx, 0 + dy if fy > 0 else 6 - dy), (2, 1, 2))
        assert leg.side == ("below" if swap else "above")
        steps = np.diff(np.array(leg.nodes), axis=0)
        minor = 0 if leg.side == "above" else 1
        assert (np.abs(steps[:-1, minor]) == 1).all()  # one minor step per node
        bad, _ = legs_free(grid, [leg.start], [leg.goal], np.array(leg.climbs)[:, None])
        assert bad[0] == 0


def test_leg_climbs_are_the_tree_samplers_loop_per_leg():
    """draw_leg_climbs runs catalan's climb_block: leg by leg with its own targets and factors."""
    from catalan.samplers.biased import climb_block
    gen = np.random.default_rng(3)
    a = gen.integers(0, 12, 30)
    b = a + gen.integers(0, 15, 30)
    alpha = gen.exponential(2.0, 30)
    r = gen.random((int(a.max()) + 2, 30))
    climbs = draw_leg_climbs(a, b, alpha, np.zeros(30), r)
    for j in range(30):
        n = int(a[j]) + 1
        x = np.arange(1, n + 1)
        targets = (-((-x * b[j]) // a[j])).astype(float) if a[j] else np.array([float(b[j])])
        fac = (np.arange(n) / n)[:, None] ** alpha[j]
        alone = climb_block(r[:n, j:j + 1].copy(), targets, int(b[j]), fac, None)[:, 0]
        assert climbs[:n, j].tolist() == alone.astype(np.int64).tolist()
        assert not climbs[n:, j].any()


def test_free_runs_of_the_map_are_the_frames_table():
    """routes' four-direction table and the frames' (up, down) table are one computation."""
    from planning.lattice.frame import free_runs as frame_runs
    from planning.routes.legs import free_runs
    gen = np.random.default_rng(8)
    blocked = gen.random((7, 11)) < 0.3
    grid = GridMap.from_array(blocked)
    runs = free_runs(grid)
    up, down = frame_runs(blocked)
    assert (runs[2] == up.T).all() and (runs[3] == down.T).all()
    height, width = blocked.shape
    for y, x in product(range(height), range(width)):  # brute force, every direction
        for d, (dx, dy) in enumerate([(1, 0), (-1, 0), (0, 1), (0, -1)]):
            count, cx, cy = 0, x, y
            while 0 <= cx < width and 0 <= cy < height and not blocked[cy, cx]:
                count, cx, cy = count + 1, cx + dx, cy + dy
            assert runs[d, y, x] == count
