"""Identical results in process, on 2 worker processes, on a thread pool and on a Dask LocalCluster."""

from concurrent.futures import ThreadPoolExecutor

import pytest

from planning.study import Study, StudyError
from planning.study.executors import as_executor

TINY = {"maps": ["map11", "map03"], "methods": ["sade", "pso"], "runs": 2, "budget": 60}


@pytest.fixture(scope="module")
def reference():
    return Study(**TINY).run().records()


def test_two_worker_processes(reference, tmp_path):
    result = Study(**TINY).run(tmp_path, workers=2)
    assert result.records() == reference


def test_any_executor(reference):
    with ThreadPoolExecutor(3) as pool:
        assert Study(**TINY).run(executor=pool, methods_per_task=1).records() == reference
    with pytest.raises(StudyError, match="not both"):
        Study(**TINY).run(executor=pool, workers=2)
    with pytest.raises(StudyError, match=r"concurrent\.futures\.Executor or a dask"):
        as_executor(object())


@pytest.mark.xdist_group("dask")  # one LocalCluster at a time (make test's two workers)
def test_dask_local_cluster(reference, tmp_path):
    distributed = pytest.importorskip(
        "distributed", reason="dask.distributed is not installed (extra 'dask')")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=":0") as cluster, \
            distributed.Client(cluster) as client:
        via_client = Study(**TINY).run(tmp_path / "client", executor=client)
        via_executor = Study(**TINY).run(executor=client.get_executor(), methods_per_task=1)
    assert via_client.records() == reference
    assert via_executor.records() == reference
