"""The feasibility-preserving encodings in the objective and the study; the two baselines."""

from __future__ import annotations

import collections

import numpy as np
import pytest
from scipy import stats

from planning import (
    ENCODINGS,
    GridMap,
    PathObjective,
    benchmark_maps,
    count_paths,
    minimize,
    optimal_path,
    plan,
)
from planning.errors import InvalidOption
from planning.lattice.collision import COLLISIONS
from planning.lattice.frame import Frame
from planning.lattice.reachable import check_climbs
from planning.lattice.uniform import uniform_climbs
from planning.optimizers import BASELINES, OPTIMIZERS, register_optimizer
from planning.optimizers.random_search import RandomSearch
from planning.planner import objective_seed
from planning.study import Study, load_study
from planning.study.seeding import cell_seed

MAPS = benchmark_maps()


@pytest.mark.parametrize("encoding", ["reachable", "reachable-knots", "reachable-taut"])
def test_every_evaluation_is_feasible_on_every_map(encoding):
    enc = ENCODINGS[encoding]
    rng = np.random.default_rng(0)
    low, high = np.array(enc.bounds((0.0, 10.0))).T
    x = low + rng.random((64, enc.dim)) * (high - low)
    x[0], x[1] = low, high  # the corners of the box
    for name, grid in MAPS.items():
        for collision in COLLISIONS:
            f = PathObjective(grid, encoding=encoding, collision=collision, rng=1)
            scores = f(x)
            assert (scores < f.penalty).all(), (name, collision)
            assert f.best_path.feasible
            assert f.best_value >= optimal_path(grid, collision=collision).length - 1e-9


def test_reachable_knots_is_deterministic_and_infeasible_maps_collide():
    grid = MAPS["map11"]
    x = np.random.default_rng(3).random(10)
    assert PathObjective(grid, encoding="reachable-knots", rng=1)(x) == \
        PathObjective(grid, encoding="reachable-knots", rng=2)(x)
    blocked = GridMap.from_text("..\n#.\n..")  # no path below the diagonal
    f = PathObjective(blocked, side="below", encoding="reachable", rng=0)
    assert (f(np.array([[0.0], [3.0]])) >= f.penalty).all()
    assert not f.best_path.feasible


def test_random_search_is_uniform_in_the_box_and_a_baseline():
    assert "random" not in OPTIMIZERS and BASELINES["random"] is RandomSearch
    seen = []
    res = minimize(lambda x: seen.append(x.copy()) or float(x[0]), [(2.0, 5.0)],
                   method="random", budget=2000, rng=4)
    pts = np.concatenate(seen).ravel()
    assert res.nfev == 2000 and pts.size == 2000
    assert stats.kstest((pts - 2.0) / 3.0, "uniform").pvalue > 0.01
    assert res.fun == pts.min()
    with pytest.raises(InvalidOption, match="taken by the baseline"):
        register_optimizer(type("Fake", (RandomSearch,), {"name": "random"}))


def test_uniform_climbs_are_uniform_on_the_feasible_paths():
    grid = GridMap.from_text("......\n......\n..#...\n......\n...#..\n......")
    for collision in COLLISIONS:
        frame = Frame.of(grid, path_class="monotone")
        climbs, total = uniform_climbs(frame, collision, 40 * 400, rng=5)
        assert total == count_paths(grid, collision=collision, path_class="monotone")
        first, _, _ = check_climbs(frame, climbs, collision)
        assert (first == -1).all()
        counts = collections.Counter(map(tuple, climbs.T.tolist()))
        assert len(counts) == total  # every feasible path drawn (about 40 each)
        assert stats.chisquare(list(counts.values())).pvalue > 0.001


def test_study_with_reachable_encoding_and_both_baselines(tmp_path):
    methods = ["derand", "random", "uniform"]
    study = Study(maps=["map11", "map13"], methods=methods, runs=3, budget=100,
                  encoding="reachable-knots")
    result = study.run(tmp_path / "s")
    assert result.methods == tuple(methods) or list(result.methods) == methods
    for cell in result.cells:
        assert cell.feasible and cell.gap >= -1e-12
        if cell.method == "uniform":
            assert np.isnan(cell.alpha) and cell.record["alpha"] is None
            continue
        ref = plan(study.maps[cell.map], method=cell.method, budget=100, exact=False,
                   rng=cell_seed(2026, cell.map, cell.method, cell.run),
                   encoding="reachable-knots")
        assert ref.value == cell.value
    uniform = [c for c in result.cells if c.method == "uniform"]
    frame = Frame.of(study.maps[uniform[0].map])
    climbs, _ = uniform_climbs(frame, "segment", 100,
                               objective_seed(cell_seed(2026, uniform[0].map, "uniform", 0)))
    _, lengths, _ = check_climbs(frame, climbs, "segment")
    assert uniform[0].value == lengths.min()
    assert load_study(tmp_path / "s").records() == result.records()


def test_uniform_is_refused_outside_a_study():
    from planning.errors import UnknownMethod
    with pytest.raises(UnknownMethod, match="study baseline"):
        plan(MAPS["map03"], method="uniform")
    with pytest.raises(UnknownMethod, match="study baseline"):
        minimize(lambda x: 0.0, [(0, 1)], method="uniform", budget=10)


def test_random_cells_asked_at_once_equal_plan_generation_by_generation():
    # the study asks the open-loop baseline for its whole budget in one generation; plan
    # runs it generation by generation: the same points, values, best and history
    assert RandomSearch.open_loop
    study = Study(maps=["map05", "map11"], methods=["pso", "random"], runs=3, budget=95)
    for cell in study.run().cells:
        ref = plan(study.maps[cell.map], method=cell.method, budget=95, exact=False,
                   rng=cell_seed(2026, cell.map, cell.method, cell.run))
        assert (ref.value, ref.alpha, ref.nfev) == (cell.value, cell.alpha, cell.nfev)
        assert np.array_equal(ref.history, cell.history)


def _inverse_transform_by_scan(frame, collision, size, rng):
    """The uniform draw written out: each choice counts the cdf entries at or below its
    uniform by a full scan of the column (the compiled kernel binary-searches)."""
    from planning.lattice.uniform import _tables

    cdfs, end_cdf, _ = _tables(frame, collision)
    a, b = frame.a, frame.b
    u = np.random.default_rng(rng).random((a + 1, size))
    y = np.minimum((end_cdf[:, None] <= u[0][None, :]).sum(axis=0), b)
    heights = np.empty((a + 1, size), dtype=np.int64)
    heights[a] = y
    for x in range(a, 0, -1):
        column = cdfs[x][y].T  # (b + 1, size): the cdf over y0 given each path's y1
        y = np.minimum((column <= u[a + 1 - x][None, :]).sum(axis=0), b)
        heights[x - 1] = y
    return np.vstack([np.diff(heights, axis=0), b - heights[a][None, :]])


@pytest.mark.parametrize("path_class", ["diagonal", "monotone"])
def test_uniform_draw_equals_the_scanned_inverse_transform(path_class):
    from planning.lattice.uniform import uniform_climbs_many

    rng = np.random.default_rng(11)
    for trial in range(6):
        cells = rng.random((7, 7)) < 0.2
        cells[0, 0] = cells[0, -1] = cells[-1, 0] = cells[-1, -1] = False  # free ends
        grid = GridMap.from_array(cells)
        frame = Frame.of(grid, path_class=path_class)
        for collision in COLLISIONS:
            climbs, total = uniform_climbs(frame, collision, 300, rng=trial)
            if not total:
                assert climbs.shape[1] == 0
                continue
            assert np.array_equal(climbs, _inverse_transform_by_scan(frame, collision, 300,
                                                                     trial))
            many, _ = uniform_climbs_many(frame, collision, 300, [trial, trial + 1])
            assert np.array_equal(many[:, :300], climbs)
            assert np.array_equal(many[:, 300:], uniform_climbs(frame, collision, 300,
                                                                rng=trial + 1)[0])
