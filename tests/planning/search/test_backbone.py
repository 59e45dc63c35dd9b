"""The any-angle backbone: sight, Lazy Theta* + taut pass against brute-force optima, the contract."""

import importlib.util
import math
from itertools import pairwise
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning import (
    GridMap,
    InvalidCell,
    PathOptionError,
    anyangle_path,
    centre_optimum,
    plan,
    shortest_grid_path,
)
from planning.errors import MapTooLarge
from planning.search.backbone import _workspace, path_free, sight_kernel, taut_pass
from planning.search.sight import SightMap

_spec = importlib.util.spec_from_file_location(
    "_pathcheck", Path(__file__).parents[1].joinpath("_pathcheck.py"))
oracle = importlib.util.module_from_spec(_spec)  # the independent cell-by-cell checker
_spec.loader.exec_module(oracle)


def _random_query(rng, shape, density):
    grid = GridMap.from_array(rng.random(shape) < density)
    free = np.argwhere(~grid.blocked)[:, ::-1]
    if len(free) == 0:
        return grid, None, None
    s, t = (tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 2))
    return grid, s, t


def _brute_centre_optimum(grid, start, goal):
    """Dijkstra (networkx) on every pair of free cells that see each other (planning.search.sight)."""
    sight = SightMap(grid.blocked)
    free = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)[:, ::-1]]
    graph = nx.Graph()
    graph.add_nodes_from(free)
    pts = np.array(free)
    for i, p in enumerate(free):
        ok = sight.free(pts[i], pts[i + 1:])
        for j in np.flatnonzero(ok):
            q = free[i + 1 + j]
            graph.add_edge(p, q, weight=math.dist(p, q))
    try:
        return nx.dijkstra_path_length(graph, start, goal)
    except nx.NetworkXNoPath:
        return math.inf


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_compiled_sight_matches_the_sight_map(seed):
    rng = np.random.default_rng(seed)
    blocked = rng.random((int(rng.integers(1, 12)), int(rng.integers(1, 12)))) < 0.3
    free = np.argwhere(~blocked)[:, ::-1]
    if len(free) == 0:
        return
    p = free[rng.integers(len(free), size=40)]
    q = free[rng.integers(len(free), size=40)]
    pad = _workspace(blocked).pad
    got = [bool(sight_kernel(pad, *a, *b)) for a, b in zip(p, q)]
    assert got == SightMap(blocked).free(p, q).tolist()


@pytest.mark.parametrize("seed", range(6))
def test_centre_optimum_matches_brute_force(seed):
    rng = np.random.default_rng(100 + seed)
    for _ in range(4):
        grid, s, t = _random_query(rng, (int(rng.integers(3, 9)), int(rng.integers(3, 9))), 0.3)
        if s is None:
            continue
        best = centre_optimum(grid, start=s, goal=t)
        assert best.length == pytest.approx(_brute_centre_optimum(grid, s, t))
        if best.feasible:
            oracle.check_path(grid.blocked, best.points, s, t, best.length)


def test_backbone_against_the_brute_force_optimum():
    """Never below the optimum, feasible iff reachable, re-checked; mostly optimal (measured)."""
    rng = np.random.default_rng(0)
    gaps = []
    for _ in range(150):
        grid, s, t = _random_query(rng, (int(rng.integers(4, 14)), int(rng.integers(4, 14))),
                                   float(rng.uniform(0.05, 0.35)))
        if s is None:
            continue
        got = anyangle_path(grid, start=s, goal=t)
        best = centre_optimum(grid, start=s, goal=t)
        assert got.feasible == best.feasible == shortest_grid_path(grid, start=s, goal=t).feasible
        if not got.feasible:
            assert "not reachable" in got.reason and got.points == ()
            continue
        oracle.check_path(grid.blocked, got.points, s, t, got.length)
        assert got.length >= best.length - 1e-9
        assert got.length <= got.search_length + 1e-9
        gaps.append(got.length / best.length - 1.0 if best.length else 0.0)
    gaps = np.array(gaps)
    # measured with this seed: 130 of 136 reachable queries optimal, the worst 1.6% above
    assert np.median(gaps) == 0.0 and (gaps < 1e-9).mean() >= 0.9 and gaps.max() < 0.05


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_taut_pass_never_lengthens_and_never_collides(seed):
    rng = np.random.default_rng(seed)
    grid, s, t = _random_query(rng, (int(rng.integers(2, 16)), int(rng.integers(2, 16))),
                               float(rng.uniform(0.0, 0.4)))
    if s is None:
        return
    walk = shortest_grid_path(grid, start=s, goal=t)
    if not walk.feasible:
        return
    radius = int(rng.integers(0, 3))
    points, length = taut_pass(grid, walk.path, radius=radius, skip=int(rng.integers(1, 4)))
    assert length <= walk.length + 1e-9
    assert points[0] == s and points[-1] == t and path_free(grid, points)
    oracle.check_path(grid.blocked, points, s, t, length)


def test_unreachable_is_an_outcome_and_bad_cells_are_bad_input():
    walled = GridMap.from_text("..#..\n..#..")
    res = anyangle_path(walled, start=(0, 0), goal=(4, 1))
    assert not res.feasible and res.length == math.inf and res.points == ()
    assert res.reason == "the goal (4, 1) is not reachable from the start (0, 0)"
    for start, goal, fragment in [((5, 0), (0, 0), r"start \(5, 0\) is outside the map"),
                                  ((2, 0), (0, 0), r"start \(2, 0\) is a blocked cell"),
                                  ((0, 0), (0, -1), r"goal \(0, -1\) is outside the map")]:
        for call in (anyangle_path, centre_optimum, shortest_grid_path):
            with pytest.raises(InvalidCell, match=fragment):
                call(walled, start=start, goal=goal)
    with pytest.raises(MapTooLarge, match="max_cells=3"):
        centre_optimum(walled, start=(0, 0), goal=(1, 1), max_cells=3)


def test_plan_defaults_to_the_backbone_and_its_origin_switch():
    grid = GridMap.from_text("....\n.##.\n....")
    res = plan(grid, start=(0, 0), goal=(3, 2), references=("grid", "centre"), exact=True)
    assert res.method == "backbone" and res.feasible and res.legs == ()
    oracle.check_path(grid.blocked, res.nodes, (0, 0), (3, 2), res.length)
    assert res.length == pytest.approx(res.optimum.length)
    assert res.references["centre"] <= res.length <= res.references["grid"]
    top = plan(grid, start=(0, 2), goal=(3, 0), origin="top")  # the same cells, rows from the top
    assert top.nodes == res.nodes
    with pytest.raises(InvalidCell, match=r"with origin='top' y must be in 0..2"):
        plan(grid, start=(0, 3), goal=(3, 0), origin="top")
    with pytest.raises(PathOptionError, match="origin"):
        plan(grid, start=(0, 0), goal=(3, 2), origin="left")
    with pytest.raises(PathOptionError, match="legs='any-angle' plans under the 'segment'"):
        plan(grid, start=(0, 0), goal=(3, 2), legs="any-angle", collision="node")
    assert plan(grid, start=(1, 0), goal=(1, 0)).nodes == ((1, 0),)


def test_backbone_segments_are_straight_and_length_adds_up():
    grid = GridMap.from_array(np.zeros((30, 40), dtype=bool))
    res = anyangle_path(grid, start=(0, 0), goal=(39, 29))
    assert res.points == ((0, 0), (39, 29)) and res.length == pytest.approx(math.hypot(39, 29))
    assert sum(math.dist(p, q) for p, q in pairwise(res.points)) == pytest.approx(res.length)


_THREADS_SCRIPT = """
import resource
import sys
resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))  # a runaway walk back fails fast
from concurrent.futures import ThreadPoolExecutor
import numpy as np
from planning import GridMap, anyangle_path
grid = GridMap.from_array(np.random.default_rng(11).random((120, 140)) < 0.3)
free = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)[:, ::-1]]
rng = np.random.default_rng(4)
queries = [(free[i], free[j]) for i, j in rng.integers(0, len(free), (24, 2))]
def key(q):
    res = anyangle_path(grid, start=q[0], goal=q[1], taut=False)
    return res.points, res.feasible
with ThreadPoolExecutor(4) as pool:  # the first searches compile (a cold cache) at once
    threaded = list(pool.map(key, queries))
serial = [key(q) for q in queries]
sys.exit(0 if threaded == serial else 1)
"""


def test_threads_search_one_map_in_parallel_with_their_own_arrays():
    # Regression: concurrent searches on one map once shared its work arrays; the kernels
    # release the GIL, so they corrupted each other's parent links and the walk back ran
    # without end (make test was OOM-killed in a fresh clone, with a cold numba cache).
    ws = _workspace(GridMap.from_text("....\n....").blocked)
    with ws.work() as a, ws.work() as b:  # two searches at once: two sets of arrays
        assert a is not b and a.parent is not b.parent
    with ws.work() as c:  # then reused
        assert c in (a, b)


@pytest.mark.slow
def test_threads_agree_with_serial_on_a_cold_numba_cache(tmp_path):
    import os
    import subprocess
    import sys

    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))  # nothing compiled yet
    done = subprocess.run([sys.executable, "-c", _THREADS_SCRIPT], env=env, timeout=600,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
