"""The q- and q,t-recurrences under the work limit (issue 23): refused up front, at their estimate.

``distribution("dyck_path", "area", 338)`` passed the memory check and ran about a minute under
the default 30 s work limit; the area program, MacMahon's q-binomials and Haglund's recurrence
now estimate their work from n (:mod:`catalan.statistics.recurrences`).
"""

from __future__ import annotations

import time

import pytest

import catalan
from catalan.statistics.recurrences import macmahon_work, q_catalan_work, qt_catalan_work


@pytest.mark.parametrize("call", [
    lambda: catalan.distribution("dyck_path", "area", 338),
    lambda: catalan.distribution("dyck_path", "bounce", 320),
    lambda: catalan.generating_function("dyck_path", "dinv", 330),
    lambda: catalan.q_catalan(338),
    lambda: catalan.q_catalan(338, "macmahon"),
    lambda: catalan.qt_catalan(51),
    lambda: catalan.statistics.joint_distribution("dyck_path", ["area", "bounce"], 60),
])
def test_past_the_default_limit_they_are_refused_at_once(call) -> None:
    _refused_at_once(call, r"at n = \d+ would take .*set_work_limit")


def _refused_at_once(call, pattern: str) -> None:
    old = catalan.set_memory_limit(2**44)  # the work limit is what refuses them here
    try:
        start = time.process_time()
        with pytest.raises(catalan.TooMuchWork, match=pattern):
            call()
        assert time.process_time() - start < 1.0
    finally:
        catalan.set_memory_limit(old)


@pytest.mark.parametrize(("work", "call"), [
    (q_catalan_work, lambda n: catalan.q_catalan(n)),
    (q_catalan_work, lambda n: catalan.distribution("dyck_path", "area", n)),
    (q_catalan_work, lambda n: catalan.distribution("dyck_path", "dinv", n)),
    (macmahon_work, lambda n: catalan.q_catalan(n, "macmahon")),
    (macmahon_work, lambda n: catalan.distribution("dyck_path", "major_index", n)),
    (qt_catalan_work, lambda n: catalan.qt_catalan(n)),
    (qt_catalan_work, lambda n: catalan.statistics.joint_distribution("dyck_path", ["area", "bounce"], n)),
    (qt_catalan_work, lambda n: catalan.statistics.joint_distribution("dyck_path", ["dinv", "area"], n)),
])
def test_each_is_admitted_at_its_estimate_and_refused_one_size_up(work, call) -> None:
    _admitted_at_its_estimate(work, call)


def _admitted_at_its_estimate(work, call, n: int = 12) -> None:
    old = catalan.set_work_limit(work(n))
    try:
        assert call(n)
        with pytest.raises(catalan.TooMuchWork):
            call(n + 1)
    finally:
        catalan.set_work_limit(old)


def test_the_estimates_grow_and_stay_finite_for_huge_sizes() -> None:
    for work in (q_catalan_work, macmahon_work, qt_catalan_work):
        values = [work(n) for n in (0, 1, 10, 100, 10**6, 10**30)]
        assert values == sorted(values) and all(isinstance(v, int) for v in values)
    # the documented sizes of the default limit
    limit = catalan.get_work_limit()
    assert q_catalan_work(312) <= limit < q_catalan_work(313)
    assert qt_catalan_work(50) <= limit < qt_catalan_work(51)
    assert macmahon_work(303) <= limit < macmahon_work(304)


# -- the other recurrences (local counts, heights, first returns, leaves, the rows) ------------

from catalan.statistics.recurrences import (  # noqa: E402
    RECURRENCE_WORK,
    RECURRENCES,
    binary_height_work,
    dyck_height_work,
    first_return_work,
    leaf_counts_work,
    local_counts_work,
    row_work,
)


def test_every_recurrence_has_a_work_estimate() -> None:
    assert set(RECURRENCE_WORK) == set(RECURRENCES)


@pytest.mark.parametrize("call", [
    lambda: catalan.distribution("dyck_path", "height", 600),
    lambda: catalan.distribution("binary_tree", "height", 500),
    lambda: catalan.distribution("dyck_path", "hills", 600),
    lambda: catalan.distribution("dyck_path", "peak_heights", 170),
    lambda: catalan.distribution("dyck_path", "first_return", 6000),
    lambda: catalan.distribution("binary_tree", "leaves", 9000),
    lambda: catalan.generating_function("binary_tree", "full_nodes", 9000),
    lambda: catalan.statistics.joint_distribution("dyck_path", ["peaks", "returns"], 170),
    lambda: catalan.distribution("ordered_tree", "height", 600),  # carried to the Dyck height
])
def test_the_other_recurrences_past_the_default_limit_are_refused_at_once(call) -> None:
    _refused_at_once(call, r"recurrence for .* at n = [\d,]+ would take .*set_work_limit")


@pytest.mark.parametrize(("work", "call"), [
    (dyck_height_work, lambda n: catalan.distribution("dyck_path", "height", n)),
    (binary_height_work, lambda n: catalan.distribution("binary_tree", "height", n)),
    (first_return_work, lambda n: catalan.distribution("dyck_path", "first_return", n)),
    (leaf_counts_work, lambda n: catalan.distribution("binary_tree", "leaves", n)),
    (leaf_counts_work, lambda n: catalan.distribution("binary_tree", "full_nodes", n)),
    (row_work, lambda n: catalan.distribution("dyck_path", "peaks", n)),
    (row_work, lambda n: catalan.distribution("dyck_path", "returns", n)),
    (lambda n: local_counts_work(["hills"], n), lambda n: catalan.distribution("dyck_path", "hills", n)),
    (lambda n: local_counts_work(["peak_heights"], n),
     lambda n: catalan.distribution("dyck_path", "peak_heights", n)),
    (lambda n: local_counts_work(["peaks", "hills"], n),
     lambda n: catalan.statistics.joint_distribution("dyck_path", ["peaks", "hills"], n)),
])
def test_the_other_recurrences_are_admitted_at_their_estimate_and_refused_one_size_up(work, call) -> None:
    _admitted_at_its_estimate(work, call)


def test_the_other_estimates_grow_and_stay_finite_for_huge_sizes() -> None:
    works = [dyck_height_work, binary_height_work, first_return_work, leaf_counts_work, row_work,
             lambda n: local_counts_work(["hills"], n), lambda n: local_counts_work(["peaks", "returns"], n)]
    for work in works:
        values = [work(n) for n in (0, 1, 10, 100, 10**4, 10**30)]
        assert values == sorted(values) and all(isinstance(v, int) for v in values)
    # the documented sizes of the default limit
    limit = catalan.get_work_limit()
    assert dyck_height_work(509) <= limit < dyck_height_work(510)
    assert binary_height_work(447) <= limit < binary_height_work(448)
    assert local_counts_work(["hills"], 569) <= limit < local_counts_work(["hills"], 570)
    assert first_return_work(5252) <= limit < first_return_work(5253)
    assert leaf_counts_work(8388) <= limit < leaf_counts_work(8389)
