"""The planning work limit (issue 23): ``plan(legs=1)`` and the exact solvers refuse up front.

``plan(grid, legs=1)`` on a 4096 x 4096 map ran for more than 10 minutes: its sampler built an
O(N**2) transition matrix per column for every block of paths, and its exact optimum is an
O(N**3) programme. The sampler is O(budget N) now; what is left is estimated
(:mod:`planning.lattice.work`) and refused over :func:`catalan.get_work_limit`.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

import catalan
import planning
from planning import GridMap, PlanningError, PlanTooMuchWork
from planning.cli import main
from planning.lattice.work import count_work, exact_work, plan_work, sampling_work


@pytest.fixture(scope="module")
def huge() -> GridMap:
    return GridMap(np.zeros((4096, 4096), dtype=bool))


def test_plan_on_4096_squared_with_the_exact_optimum_is_refused_at_once(huge: GridMap) -> None:
    start = time.process_time()
    with pytest.raises(PlanTooMuchWork) as info:
        planning.plan(huge, legs=1)
    assert time.process_time() - start < 5.0  # checked before any path is drawn
    error = info.value
    assert isinstance(error, PlanningError) and isinstance(error, catalan.TooMuchWork)
    assert isinstance(error, ValueError)
    text = str(error)
    assert "4,096 x 4,096" in text and "budget=1,000" in text and "exact=False" in text
    assert f"{plan_work((4096, 4096), (0, 0), (4095, 4095), budget=1000, exact=True):,}" in text
    assert "30,000,000,000 units" in text and "catalan.set_work_limit" in text


@pytest.mark.parametrize("solver", [planning.optimal_path, planning.count_paths,
                                    planning.sample_feasible])
def test_the_exact_solvers_are_refused_at_once(huge: GridMap, solver) -> None:
    with pytest.raises(catalan.TooLarge, match=r"4,095 x 4,095 frame .*set_(work|memory)_limit"):
        solver(huge)


def test_the_limit_is_checked_at_exactly_its_estimate() -> None:
    grid = GridMap(np.zeros((30, 20), dtype=bool))
    units = plan_work((30, 20), (0, 0), (19, 29), budget=40, exact=True)
    old = catalan.set_work_limit(units)
    try:
        assert planning.plan(grid, legs=1, budget=40, rng=0).feasible
        with pytest.raises(PlanTooMuchWork):
            planning.plan(grid, legs=1, budget=41, rng=0)
        assert planning.plan(grid, legs=1, budget=41, rng=0, exact=False).nfev == 41
        catalan.set_work_limit(units - 1)
        with pytest.raises(PlanTooMuchWork):
            planning.plan(grid, legs=1, budget=40, rng=0)
        catalan.set_work_limit(exact_work(19, 29) - 1)
        with pytest.raises(PlanTooMuchWork, match="exact shortest path"):
            planning.optimal_path(grid)
        catalan.set_work_limit(count_work(19, 29) - 1)
        with pytest.raises(PlanTooMuchWork, match="counting the paths"):
            planning.count_paths(grid)
    finally:
        catalan.set_work_limit(old)


def test_the_cheapest_path_for_a_cost_is_priced_as_its_own_programme() -> None:
    # The clearance programme sums each segment's points: O(a b**3), not the length DP's
    # O(a b**2); a limit that admits the length DP refuses it before it starts.
    grid = GridMap(np.zeros((30, 20), dtype=bool))
    length, clearance = exact_work(19, 29), exact_work(19, 29, "clearance")
    assert clearance - exact_work(19, 29, "turns") == 4 * 19 * 30**3
    old = catalan.set_work_limit(length)
    try:
        assert planning.optimal_path(grid).feasible
        for cost in ("clearance", "turns"):
            with pytest.raises(PlanTooMuchWork, match="exact cheapest path"):
                planning.optimal_path(grid, cost=cost)
        catalan.set_work_limit(clearance)
        assert planning.optimal_path(grid, cost="clearance").feasible
        catalan.set_work_limit(clearance - 1)
        with pytest.raises(PlanTooMuchWork):
            planning.optimal_path(grid, cost="clearance")
    finally:
        catalan.set_work_limit(old)
    # The default limit refuses the clearance programme on 400 x 400 up front (about 30 s of
    # CPU measured at that size by extrapolation from 140 x 140), and admits the length DP.
    big = GridMap(np.zeros((400, 400), dtype=bool))
    with pytest.raises(PlanTooMuchWork, match="cheapest"):
        planning.optimal_path(big, cost="clearance")


def test_the_estimate_grows_with_every_part_of_the_cost() -> None:
    base = plan_work((100, 100), (0, 0), (99, 99), budget=100, exact=False)
    assert plan_work((100, 100), (0, 0), (99, 99), budget=200, exact=False) > base
    assert plan_work((100, 100), (0, 0), (99, 99), budget=100, exact=True) > base
    assert plan_work((100, 100), (0, 0), (99, 99), budget=100, exact=False,
                     encoding="reachable-taut") > base
    # a tall, thin query: either side of the diagonal may make the taller frame
    assert plan_work((100, 100), (0, 0), (9, 99), budget=1, exact=True) == plan_work(
        (100, 100), (0, 0), (99, 9), budget=1, exact=True)
    assert sampling_work(10, 10, 0) > 0 and sampling_work(10**4, 10**4, 0) == 0  # uncached


def test_n_samples_multiplies_the_paths() -> None:
    grid = GridMap(np.zeros((40, 40), dtype=bool))
    old = catalan.set_work_limit(plan_work((40, 40), (0, 0), (39, 39), budget=30, exact=False))
    try:
        planning.plan(grid, legs=1, budget=10, n_samples=3, exact=False, rng=0)
        with pytest.raises(PlanTooMuchWork):
            planning.plan(grid, legs=1, budget=10, n_samples=4, exact=False, rng=0)
    finally:
        catalan.set_work_limit(old)


def test_the_command_line_prints_one_line_and_exits_2(tmp_path, capsys) -> None:
    path = tmp_path / "big.map"
    path.write_text("type octile\nheight 900\nwidth 900\nmap\n" + ("." * 900 + "\n") * 900)
    assert main(["solve", str(path), "--legs", "1", "--exact"]) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if "error" in line]
    assert len(err) == 1
    assert "(drop --exact)" in err[0] and "lower --budget" in err[0]
    assert "Traceback" not in err[0]
