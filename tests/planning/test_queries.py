"""plan_many: the same results in process, on 2 worker processes, a thread pool and Dask."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from planning import GridMap, InvalidCell, plan, plan_many
from planning.maps.files import Scenario
from planning.planner import as_seed_sequence

GRID = GridMap.from_array(np.random.default_rng(3).random((16, 20)) < 0.25)
FREE = [tuple(int(v) for v in c) for c in np.argwhere(~GRID.blocked)[:, ::-1]]
QUERIES = [(FREE[i], FREE[-1 - 3 * i]) for i in range(6)]


def _key(results):
    return [(r.feasible, r.nodes, r.length, r.reason, r.nfev) for r in results]


@pytest.fixture(scope="module", params=["any-angle", "auto"])
def case(request):
    options = {"legs": request.param, "budget": 12}
    return options, plan_many(GRID, QUERIES, rng=5, **options)


def test_equivalent_to_plan_with_spawned_seeds(case):
    options, serial = case
    seeds = as_seed_sequence(5).spawn(len(QUERIES))
    expected = [plan(GRID, start=s, goal=t, rng=seeds[i], **options)
                for i, (s, t) in enumerate(QUERIES)]
    assert _key(serial) == _key(expected)


def test_backends_agree(case):
    options, serial = case
    if options["legs"] == "auto":  # worker processes: the seeded optimizer runs ("any-angle"
        # runs none, and its search is the same in a thread; two more processes cost 3 s of CPU)
        assert _key(plan_many(GRID, QUERIES, rng=5, workers=2, **options)) == _key(serial)
    with ThreadPoolExecutor(3) as pool:
        assert _key(plan_many(GRID, QUERIES, rng=5, executor=pool, chunk_size=1,
                              **options)) == _key(serial)


@pytest.mark.xdist_group("dask")  # one LocalCluster at a time (make test's two workers)
def test_dask_local_cluster(case):
    distributed = pytest.importorskip(
        "distributed", reason="dask.distributed is not installed (extra 'dask')")
    options, serial = case
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=":0") as cluster, \
            distributed.Client(cluster) as client:
        assert _key(plan_many(GRID, QUERIES, rng=5, executor=client, **options)) == _key(serial)


def test_scenarios_and_bad_queries_before_any_work():
    h = GRID.height
    scen = [Scenario(0, "m.map", GRID.width, h, s[0], h - 1 - s[1], t[0], h - 1 - t[1], 0.0)
            for s, t in QUERIES[:2]]
    assert _key(plan_many(GRID, scen, rng=1)) == _key(plan_many(GRID, QUERIES[:2], rng=1))
    blocked = tuple(int(v) for v in np.argwhere(GRID.blocked)[0][::-1])
    with pytest.raises(InvalidCell, match=rf"^query 1: goal \({blocked[0]}, {blocked[1]}\) is a blocked"):
        plan_many(GRID, [QUERIES[0], (QUERIES[0][0], blocked)])
