"""sample_paths: Algorithm 1 equivalence, geometry of the collision models, families, frames."""

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from catalan import sample_lukasiewicz
from planning import GridMap, PathOptionError, sample_paths
from planning.lattice.collision import swept_extents

_spec = importlib.util.spec_from_file_location("_pathref", Path(__file__).parents[1].joinpath("_pathref.py"))
ref = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(ref)

MODELS = ("node", "staircase", "segment")


def random_grid(width, height, density, seed):
    rng = np.random.default_rng(seed)
    blocked = rng.random((height, width)) < density
    blocked[0, 0] = blocked[-1, -1] = False
    return GridMap.from_array(blocked)


@pytest.mark.parametrize("collision", MODELS)
def test_swept_extents_match_exact_geometry(collision):
    for rise in range(12):
        for y0 in range(3):
            p, q = (0, y0), (1, y0 + rise)
            e0, e1 = (int(e) for e in swept_extents(np.array(rise), collision))
            ours = {(0, y) for y in range(y0, y0 + e0 + 1)} | {
                (1, y) for y in range(y0 + rise - e1, y0 + rise + 1)}
            expected = ref.step_cells(p, q, collision)
            assert ours == expected, (rise, y0)


@pytest.mark.parametrize("seed", range(3))
def test_matches_plain_algorithm_1(seed):
    n = 12
    grid = random_grid(n, n, 0.03, seed)
    alphas = np.linspace(0.0, 3.0, 200)
    batch = sample_paths(grid, alphas, size=200, rng=seed, collision="node")
    r = np.random.default_rng(seed).random((n, 200))
    for j, alpha in enumerate(alphas):
        t, feasible, first = ref.algorithm1(grid.blocked, alpha, r[:, j])
        assert batch.climbs[j, : len(t)].tolist() == t
        assert (batch.climbs[j, len(t):] == -1).all()
        assert bool(batch.feasible[j]) == feasible
        assert int(batch.first_collision[j]) == first
    assert 0 < batch.feasible.sum() < 200


def test_square_climbs_are_the_paper_sampler_words():
    grid = GridMap.from_array(np.zeros((20, 20), dtype=bool))
    batch = sample_paths(grid, 0.7, size=500, rng=4)
    assert np.array_equal(batch.climbs, sample_lukasiewicz(20, 0.7, size=500, rng=4))
    assert batch.feasible.all()


@pytest.mark.parametrize("collision", MODELS)
@pytest.mark.parametrize("family", ["diagonal", "monotone"])
def test_collisions_match_exact_geometry_when_completed(collision, family):
    grid = random_grid(9, 7, 0.05, 22)
    batch = sample_paths(grid, np.linspace(0, 2, 300), size=300, rng=2, collision=collision,
                         path_class=family, stop_at_collision=False)
    for j in range(batch.size):
        climbs = batch.climbs[j].tolist()
        bad = ref.colliding_steps(grid.blocked, climbs, collision)
        assert int(batch.collisions[j]) == len(bad)
        assert int(batch.first_collision[j]) == (bad[0] if bad else -1)
        assert batch.lengths[j] == pytest.approx(ref.length_of(climbs))
    assert 0 < batch.feasible.sum() < batch.size


def test_stopping_keeps_the_prefix():
    grid = random_grid(10, 10, 0.1, 8)
    full = sample_paths(grid, 0.3, size=400, rng=5, stop_at_collision=False)
    stop = sample_paths(grid, 0.3, size=400, rng=5)
    assert stop.collisions is None
    assert np.array_equal(full.feasible, stop.feasible)
    assert np.array_equal(full.first_collision, stop.first_collision)
    for j in np.flatnonzero(~stop.feasible):
        c = stop.first_collision[j]
        assert np.array_equal(stop.climbs[j, : c - 1], full.climbs[j, : c - 1])
        assert (stop.climbs[j, c - 1:] == -1).all()
        assert (stop.nodes[j, c:] == -1).all()
        assert stop.lengths[j] == pytest.approx(ref.length_of([*full.climbs[j, : c - 1], 0]))
    assert np.allclose(stop.lengths[stop.feasible], full.lengths[full.feasible])


def test_below_is_the_transposed_above():
    grid = random_grid(8, 6, 0.1, 9)
    transposed = GridMap.from_array(grid.blocked.T)
    below = sample_paths(grid, 0.5, size=300, rng=1, side="below")
    above = sample_paths(transposed, 0.5, size=300, rng=1)
    assert np.array_equal(below.climbs, above.climbs)
    assert np.array_equal(below.feasible, above.feasible)
    assert np.array_equal(below.nodes, above.nodes[..., ::-1])


@given(width=st.integers(1, 25), height=st.integers(1, 25), alpha=st.floats(0, 20),
       seed=st.integers(0, 2**32 - 1), family=st.sampled_from(["diagonal", "monotone"]))
def test_paths_are_in_their_family(width, height, alpha, seed, family):
    grid = GridMap.from_array(np.zeros((height, width), dtype=bool))
    batch = sample_paths(grid, alpha, size=50, rng=seed, path_class=family)
    a, b = width - 1, height - 1
    assert batch.climbs.shape == (50, width)
    assert (batch.climbs >= 0).all() and (batch.climbs.sum(axis=1) == b).all()
    assert batch.feasible.all()
    nodes = batch.nodes
    assert (nodes[:, 0] == 0).all() and (nodes[:, :, 0] == np.arange(width)).all()
    if family == "diagonal" and a > 0:
        assert (a * nodes[:, :, 1] >= b * nodes[:, :, 0]).all()
        assert (nodes[:, -1] == (a, b)).all()


def test_monotone_rotations_reach_every_square_path():
    n = 4
    grid = GridMap.from_array(np.zeros((n, n), dtype=bool))
    batch = sample_paths(grid, 0.0, size=4000, rng=3, path_class="monotone")
    seen = {tuple(row) for row in batch.climbs.tolist()}
    assert seen == set(ref.all_climbs(n - 1, n - 1, "monotone"))
    assert len(seen) == math.comb(2 * n - 2, n - 1)


def test_alpha_shapes_the_paths():
    grid = GridMap.from_array(np.zeros((40, 40), dtype=bool))
    area = {}
    for alpha in (0.05, 1.0, 20.0):
        nodes = sample_paths(grid, alpha, size=500, rng=0).nodes
        area[alpha] = float((nodes[:, :, 1] - nodes[:, :, 0]).mean())
    assert area[0.05] > area[1.0] > area[20.0]
    assert area[20.0] < 0.5  # hugs the diagonal


def test_other_quadrants_by_reflection():
    grid = random_grid(7, 7, 0.0, 0)
    batch = sample_paths(grid, 0.5, size=50, rng=2, start=(6, 6), goal=(0, 0))
    nodes = batch.nodes
    assert (nodes[:, 0] == (6, 6)).all() and (nodes[:, -1] == (0, 0)).all()
    assert (np.diff(nodes[:, :, 0], axis=1) == -1).all()
    assert (np.diff(nodes[:, :, 1], axis=1) <= 0).all()
    for j in range(3):
        assert batch.path(j).polyline[-1] == (0, 0)


def test_result_is_read_only_and_path_view():
    grid = GridMap.from_array(np.zeros((5, 5), dtype=bool))
    batch = sample_paths(grid, 50.0, size=3, rng=1)
    with pytest.raises(ValueError, match="read-only"):
        batch.climbs[0, 0] = 3
    path = batch.path(0)
    assert path.feasible and path.reason == "ok"
    assert path.length == pytest.approx(4 * math.sqrt(2))


@pytest.mark.parametrize("stop", [True, False])
@pytest.mark.parametrize("side", ["above", "below"])
def test_path_i_is_row_i_of_the_batch(stop, side):
    grid = random_grid(9, 7, 0.15, 2)
    batch = sample_paths(grid, np.repeat([0.0, 0.7, 3.0, 40.0], 10), size=40, rng=6, side=side,
                         start=(8, 6), goal=(0, 0), stop_at_collision=stop)
    nodes = batch.nodes
    assert not batch.feasible.all() and batch.feasible.any()
    for i in range(batch.size):
        path = batch.path(i)
        drawn = tuple((int(x), int(y)) for x, y in nodes[i] if x >= 0)
        assert path.nodes == drawn and path.climbs == tuple(batch.climbs[i].tolist())
        assert path.length == batch.lengths[i]  # the sampler's sum, bit for bit
        assert path.feasible == batch.feasible[i]
        assert path.reason == ("ok" if path.feasible
                               else f"collides at segment {batch.first_collision[i]}")


def test_bad_input():
    grid = GridMap.from_array(np.zeros((5, 5), dtype=bool))
    with pytest.raises(PathOptionError, match="collision model 'cells'"):
        sample_paths(grid, 1.0, size=2, collision="cells")
    with pytest.raises(PathOptionError, match="side 'up'"):
        sample_paths(grid, 1.0, size=2, side="up")
    with pytest.raises(ValueError, match="-1"):
        sample_paths(grid, -1.0, size=2)
    with pytest.raises(ValueError, match=r"shape \(3,\).*\(2,\)"):
        sample_paths(grid, [1.0, 2.0, 3.0], size=2)
    with pytest.raises(TypeError, match="size must be an integer"):
        sample_paths(grid, 1.0, size=2.5)
    with pytest.raises(PathOptionError, match=r"start \(9, 0\)"):
        sample_paths(grid, 1.0, size=2, start=(9, 0))


def _small_cases(seed, trials, density, family, stop):
    """Small random maps x both sides x every collision model, with six alphas each: the
    ``(grid, alphas, sample_paths keywords)`` the batch-equivalence tests compare on."""
    rng = np.random.default_rng(seed)
    for trial in range(trials):
        width, height = (int(v) for v in rng.integers(1, 14, 2))
        grid = random_grid(width, height, density, trial)
        for side in ("above", "below"):
            for collision in MODELS:
                alphas = rng.random(6) * 3
                yield grid, alphas, dict(size=6, rng=trial, side=side, collision=collision,
                                         path_class=family, stop_at_collision=stop)


@pytest.mark.parametrize("family", ["diagonal", "monotone"])
@pytest.mark.parametrize("stop", [True, False])
def test_small_batches_plain_loop_equals_vectorised(monkeypatch, family, stop):
    import planning.lattice.sampler as paths_module

    for grid, alphas, kw in _small_cases(17, 12, 0.1, family, stop):
        monkeypatch.setattr(paths_module, "_SMALL_BATCH", 0)
        vec = sample_paths(grid, alphas, **kw)
        monkeypatch.setattr(paths_module, "_SMALL_BATCH", 100)
        plain = sample_paths(grid, alphas, **kw)
        assert np.array_equal(vec.climbs, plain.climbs)
        assert np.array_equal(vec.first_collision, plain.first_collision)
        assert np.array_equal(vec.lengths, plain.lengths)
        if not stop:
            assert np.array_equal(vec.collisions, plain.collisions)


@pytest.mark.parametrize("family", ["diagonal", "monotone"])
@pytest.mark.parametrize("stop", [True, False])
@pytest.mark.parametrize("small", [0, 100])
def test_an_uncached_transition_table_checks_segments_one_by_one(monkeypatch, family, stop, small):
    """Frames too large for the cached table (more than 2**25 entries, from N = 323) check each
    segment in O(1): they used to build every column's O(N**2) matrix, per block of paths in the
    plain loop and per column in the vectorised one, so ``plan(legs=1)`` on 512 x 512 took 8.6 s
    for 20 paths and on 4096 x 4096 ran for more than 10 minutes (issue 23)."""
    import planning.lattice.frame as frame_module
    import planning.lattice.sampler as paths_module

    monkeypatch.setattr(paths_module, "_SMALL_BATCH", small)
    for grid, alphas, kw in _small_cases(23, 8, 0.12, family, stop):
        cached = sample_paths(grid, alphas, **kw)
        with monkeypatch.context() as m:
            m.setattr(frame_module.Frame, "_table", lambda self, collision: None)
            m.setattr(frame_module.Frame, "_matrix", None)  # never an O(b**2) column
            alone = sample_paths(GridMap(grid.blocked.copy()), alphas, **kw)
        assert np.array_equal(cached.climbs, alone.climbs)
        assert np.array_equal(cached.first_collision, alone.first_collision)
        assert np.array_equal(cached.lengths, alone.lengths)
        assert np.array_equal(cached.collisions, alone.collisions)
