"""The exact cell-centre optimum on large maps (A* in the ellipse) against the brute force."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning import GridMap, InvalidCell, anyangle_path, centre_optimum
from planning.errors import PathOptionError, PathOptionTypeError
from planning.search.centre import _OCTILE, _grid_distances, centre_shortest
from planning.search.sight import SightMap


def _query(rng, shape, density):
    grid = GridMap.from_array(rng.random(shape) < density)
    free = np.argwhere(~grid.blocked)[:, ::-1]
    if len(free) < 2:
        return grid, None, None
    s, t = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
    return grid, s, t


def _walls(rng, size):
    """A map of long walls with gaps (so the bounds prune and paths bend far from corners)."""
    blocked = np.zeros((size, size), dtype=bool)
    for _ in range(int(rng.integers(2, 6))):
        row = int(rng.integers(1, size - 1))
        lo, hi = sorted(int(v) for v in rng.integers(0, size, 2))
        if rng.random() < 0.5:
            blocked[row, lo:hi + 1] = True
        else:
            blocked[lo:hi + 1, row] = True
    blocked |= rng.random((size, size)) < 0.04
    return GridMap.from_array(blocked)


@pytest.mark.parametrize("seed", range(8))
def test_equals_the_brute_force_on_random_maps(seed):
    rng = np.random.default_rng(500 + seed)
    for _ in range(12):
        grid, s, t = _query(rng, tuple(int(v) for v in rng.integers(2, 18, 2)),
                            float(rng.uniform(0.0, 0.45)))
        if s is None:
            continue
        best = centre_optimum(grid, start=s, goal=t)
        got = centre_shortest(grid, start=s, goal=t)
        assert got.feasible == best.feasible
        if not best.feasible:
            assert got.points == () and got.length == math.inf
            continue
        assert got.length == pytest.approx(best.length, abs=1e-9)
        assert got.points[0] == s and got.points[-1] == t
        sight = SightMap(grid.blocked)
        assert sight.free(np.array(got.points[:-1]), np.array(got.points[1:])).all()
        assert got.candidates <= got.region


@pytest.mark.parametrize("seed", range(4))
def test_equals_the_brute_force_on_walled_maps_and_prunes(seed):
    rng = np.random.default_rng(900 + seed)
    pruned = 0
    for _ in range(6):
        grid = _walls(rng, int(rng.integers(20, 40)))
        free = np.argwhere(~grid.blocked)[:, ::-1]
        s, t = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
        best = centre_optimum(grid, start=s, goal=t)
        got = centre_shortest(grid, start=s, goal=t)
        assert got.feasible == best.feasible
        if best.feasible:
            assert got.length == pytest.approx(best.length, abs=1e-9)
            # no bound at all (the whole map): the same length
            loose = centre_shortest(grid, start=s, goal=t, upper=4.0 * grid.blocked.size)
            assert loose.length == pytest.approx(best.length, abs=1e-9)
            pruned += got.candidates < got.region
    assert pruned  # the lower bounds do drop cells on these maps


def test_the_bend_far_from_the_obstacle():
    blocked = np.zeros((3, 101), dtype=bool)
    blocked[0, 20] = True
    grid = GridMap.from_array(blocked)
    got = centre_shortest(grid, start=(0, 0), goal=(100, 1))
    assert got.points == ((0, 0), (38, 1), (100, 1))
    assert got.length == pytest.approx(math.hypot(38, 1) + 62)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_grid_distance_bound_is_below_the_centre_distance(seed):
    """Step 2's lower bound: d8 / 1.0824 <= the any-angle distance, for every reachable cell."""
    rng = np.random.default_rng(seed)
    grid, s, _ = _query(rng, tuple(int(v) for v in rng.integers(2, 12, 2)),
                        float(rng.uniform(0.0, 0.4)))
    if s is None:
        return
    blocked = grid.blocked
    ys, xs = np.nonzero(~blocked)
    index = np.full(blocked.shape, -1, dtype=np.int64)
    index[ys, xs] = np.arange(xs.size)
    d8 = _grid_distances(index, xs.astype(np.int64), ys.astype(np.int64), 0, 0,
                         int(index[s[1], s[0]]))
    for k in range(xs.size):
        best = centre_optimum(grid, start=s, goal=(int(xs[k]), int(ys[k])))
        if best.feasible:  # (corner cutting may reach more cells: no check otherwise)
            assert d8[k] / _OCTILE <= best.length + 1e-9


def test_bound_the_contract_and_unreachable():
    grid = GridMap.from_text("....\n.##.\n....")
    best = centre_optimum(grid, start=(0, 0), goal=(3, 2))
    exact = centre_shortest(grid, start=(0, 0), goal=(3, 2), upper=best.length)
    assert exact.feasible and exact.length == pytest.approx(best.length)
    assert exact.upper == best.length
    short = centre_shortest(grid, start=(0, 0), goal=(3, 2), upper=best.length - 0.01)
    assert not short.feasible and "of length at most" in short.reason
    assert centre_shortest(grid, start=(1, 0), goal=(1, 0)).points == ((1, 0),)
    walled = GridMap.from_text("..#..\n..#..")
    res = centre_shortest(walled, start=(0, 0), goal=(4, 1))
    assert not res.feasible and res.reason == anyangle_path(walled, start=(0, 0),
                                                            goal=(4, 1)).reason
    for start, fragment in [((5, 0), r"start \(5, 0\) is outside the map"),
                            ((2, 0), r"start \(2, 0\) is a blocked cell")]:
        with pytest.raises(InvalidCell, match=fragment):
            centre_shortest(walled, start=start, goal=(0, 0))


def test_bad_bounds_and_test_limits_are_refused():
    grid = GridMap.from_text("....\n.##.\n....")
    for upper in (math.nan, math.inf, -1.0):
        with pytest.raises(PathOptionError, match="upper must be a finite length"):
            centre_shortest(grid, start=(0, 0), goal=(3, 2), upper=upper)
    for upper in (True, "5", [5]):
        with pytest.raises(PathOptionTypeError, match="upper must be a real number"):
            centre_shortest(grid, start=(0, 0), goal=(3, 2), upper=upper)
    for cap in (0, -5):
        with pytest.raises(PathOptionError, match="max_tests must be an integer >= 1"):
            centre_shortest(grid, start=(0, 0), goal=(3, 2), max_tests=cap)
    for cap in (0.5, True):
        with pytest.raises(PathOptionTypeError, match="max_tests must be an integer >= 1"):
            centre_shortest(grid, start=(0, 0), goal=(3, 2), max_tests=cap)


def test_a_stopped_search_gives_a_proven_lower_bound():
    rng = np.random.default_rng(77)
    grid = _walls(rng, 40)
    free = np.argwhere(~grid.blocked)[:, ::-1]
    s, t = tuple(int(v) for v in free[0]), tuple(int(v) for v in free[-1])
    full = centre_shortest(grid, start=s, goal=t)
    assert full.exact and full.lower == full.length
    for cap in (1, 10, 100, full.sight_tests // 2):
        part = centre_shortest(grid, start=s, goal=t, max_tests=cap)
        assert not part.exact and not part.feasible and part.points == ()
        assert part.sight_tests > cap and "max_tests" in part.reason
        assert 0 <= part.lower <= full.length + 1e-9
    assert centre_shortest(grid, start=s, goal=t, max_tests=full.sight_tests).exact
