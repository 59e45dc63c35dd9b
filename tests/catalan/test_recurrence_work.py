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
    old = catalan.set_memory_limit(2**40)  # the work limit is what refuses them here
    try:
        start = time.process_time()
        with pytest.raises(catalan.TooMuchWork, match=r"at n = \d+ would take .*set_work_limit"):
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
    n = 12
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
    assert macmahon_work(304) <= limit < macmahon_work(305)
