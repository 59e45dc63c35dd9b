"""``verify`` is bounded before it starts (issue 23): the slow fuzz profile's "memory leak".

The fuzz replay ``FUZZ_PROFILE=slow FUZZ_SEED=78181514`` grew about 11 MB/s to 4.4 GB inside
``CatalanObject.__hash__``: ``catalan.verify(max_n)`` of a large ``max_n`` enumerated every
object up to ``max_n`` with no limit, holding each size's images in a hash set, and reported the
fuzz's time-bound interruption as a counterexample of one map and went on to the next.
"""

from __future__ import annotations

import signal
import time
import tracemalloc
from contextlib import contextmanager

import pytest

import catalan
from catalan.bijections.verify import (
    VERIFY_DEFAULT_UNIT_WORK,
    VERIFY_UNIT_WORK,
    check_unit_work,
    verify_work,
)
from catalan.limits import TABLE_BYTES, object_bytes


class _Timeout(BaseException):  # not an Exception: verify's catch-all cannot report it away
    pass


@contextmanager
def _at_most(seconds: float):
    def alarm(*_: object) -> None:
        raise _Timeout
    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


@pytest.mark.parametrize("max_n", [9, 10, 14, 40, 10**9])
def test_a_verification_that_cannot_finish_soon_is_refused_at_once(max_n: int) -> None:
    # the old code ran verify(14) for hours, its memory growing: here the alarm fails the test
    start = time.process_time()
    with _at_most(10), pytest.raises(catalan.TooMuchWork,
                                      match=r"verifying 46 .*catalan\.set_work_limit"):
        catalan.verify(max_n)
    assert time.process_time() - start < 1.0


def test_under_a_raised_work_limit_the_images_set_is_held_to_the_memory_limit() -> None:
    old = catalan.set_work_limit(10**18)
    try:
        with _at_most(10), pytest.raises(catalan.TooLarge, match="set_memory_limit"):
            catalan.verify(14, ["rotation"])
    finally:
        catalan.set_work_limit(old)


ALL_CHECKS = [*catalan.BIJECTIONS, *catalan.AUTOMORPHISMS]


def test_the_work_estimate_admits_the_documented_verify_8_not_9() -> None:
    assert verify_work(8, ALL_CHECKS) <= catalan.get_work_limit() < verify_work(9, ALL_CHECKS)
    assert verify_work(0, ["rotation"]) > 0


def test_every_registered_check_has_its_own_calibrated_unit_work() -> None:
    # a new bijection or map must be calibrated (benchmarks/bench_work_limits.py, its own row)
    assert set(VERIFY_UNIT_WORK) == set(ALL_CHECKS)
    assert max(VERIFY_UNIT_WORK.values()) == VERIFY_DEFAULT_UNIT_WORK
    for name in ALL_CHECKS:
        b = catalan.BIJECTIONS.get(name) or catalan.AUTOMORPHISMS[name]
        assert check_unit_work(b) == VERIFY_UNIT_WORK[name] > 0


def test_the_estimate_is_the_sum_of_each_checks_own() -> None:
    for n in (0, 5, 9):
        assert verify_work(n, ALL_CHECKS) == sum(verify_work(n, [name]) for name in ALL_CHECKS)
    assert verify_work(7, ["parentheses"]) < verify_work(7, ["kreweras_complement"])
    # a number of checks: each as slow as the slowest registered one
    assert verify_work(7, 3) == 3 * verify_work(7, [max(VERIFY_UNIT_WORK, key=VERIFY_UNIT_WORK.get)])


def test_an_unregistered_check_is_estimated_as_the_slowest_registered_one() -> None:
    rotation = catalan.BIJECTIONS["rotation"]
    own = catalan.Bijection("my_rotation", rotation.source, rotation.target, rotation.forward,
                            rotation.inverse)
    assert check_unit_work(own) == VERIFY_DEFAULT_UNIT_WORK
    assert verify_work(6, [own]) == verify_work(6, 1) > verify_work(6, [rotation])


def test_verify_is_refused_one_unit_under_its_estimate_and_admitted_at_it() -> None:
    old = catalan.set_work_limit(verify_work(6, ["rotation"]))
    try:
        catalan.verify(6, ["rotation"])  # exactly at its estimate: admitted
        with pytest.raises(catalan.TooMuchWork, match="verifying 2 "):
            catalan.verify(6, ["rotation", "parentheses"])
        catalan.set_work_limit(verify_work(6, ["rotation"]) - 1)
        with pytest.raises(catalan.TooMuchWork, match="verifying 1 "):
            catalan.verify(6, ["rotation"])
    finally:
        catalan.set_work_limit(old)


@pytest.mark.parametrize("name", ["rotation", "kreweras_complement", "dyck_reverse"])
def test_the_peak_memory_of_a_verification_stays_under_its_estimate(name: str) -> None:
    n = 7
    tracemalloc.start()
    try:
        catalan.verify(n, [name])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak <= 2 * catalan.catalan_number(n) * object_bytes(n) + TABLE_BYTES


@pytest.mark.parametrize("bijections", [False, 0, "rotation", [0], [None]])
def test_bijections_of_the_wrong_type_are_a_type_error(bijections: object) -> None:
    # verify(0, False) was a foreign "'bool' object is not iterable" (slow fuzz, seed 506020850)
    with pytest.raises(catalan.ArgumentTypeError, match="bijection"):
        catalan.verify(0, bijections)
