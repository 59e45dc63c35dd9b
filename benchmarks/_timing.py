"""Timing helpers shared by the benchmarks: medians of repeated runs, ratios, one-line reports.

:func:`median_time` measures CPU time (:func:`time.process_time`: this process, all its threads),
not wall time, as the developers' guide asks: these machines are shared, and a wall clock would
count the other jobs' time too. A figure that is a wall time by design (work spread over forked
worker processes, whose CPU time :func:`time.process_time` does not see) uses
:func:`median_wall_time`, and its benchmark says so where it prints it.
"""

from __future__ import annotations

import os
import statistics
import time
from collections.abc import Callable
from typing import TypeVar

__all__ = ["QUICK", "median_time", "median_wall_time", "paired_median_times", "report", "sized"]

T = TypeVar("T")

#: Set by ``run_all.py --quick`` (environment ``CATALAN_BENCH_QUICK=1``): tiny sizes and one
#: timing per figure, so the whole suite runs end to end in seconds (``make test`` runs it, so a
#: benchmark cannot rot unseen). The figures printed in that mode measure nothing.
QUICK = os.environ.get("CATALAN_BENCH_QUICK") == "1"


def sized(full: T, quick: T) -> T:
    """``full``, or ``quick`` under ``--quick``: the size a benchmark runs at."""
    return quick if QUICK else full


def _median(clock: Callable[[], float], func: Callable[[], object], repeat: int,
            number: int) -> float:
    if QUICK:
        repeat = number = 1
    times = []
    for _ in range(repeat):
        start = clock()
        for _ in range(number):
            func()
        times.append((clock() - start) / number)
    return statistics.median(times)


def median_time(func: Callable[[], object], *, repeat: int = 5, number: int = 1) -> float:
    """The median over ``repeat`` trials of the CPU time of ``number`` calls, per call, in seconds.

    CPU time of this process (:func:`time.process_time`, every thread included), so other jobs on
    a shared machine do not inflate it; the time of child processes is not counted (see
    :func:`median_wall_time`).
    """
    return _median(time.process_time, func, repeat, number)


def median_wall_time(func: Callable[[], object], *, repeat: int = 5, number: int = 1) -> float:
    """:func:`median_time` on the wall clock (:func:`time.perf_counter`), for work in worker processes.

    Only for figures that are wall times by design (a pool of forked workers against one
    process); the benchmark must print them as wall times.
    """
    return _median(time.perf_counter, func, repeat, number)


def paired_median_times(ours: Callable[[], object], theirs: Callable[[], object], *,
                        repeat: int = 5) -> tuple[float, float]:
    """Median CPU seconds of ``ours()`` and ``theirs()`` over ``repeat`` trials in alternating
    order (ours first in even trials, theirs first in odd ones); one trial in quick mode."""
    times: tuple[list[float], list[float]] = ([], [])
    funcs = (ours, theirs)
    for trial in range(1 if QUICK else repeat):
        for which in ((0, 1) if trial % 2 == 0 else (1, 0)):
            times[which].append(median_time(funcs[which], repeat=1))
    return statistics.median(times[0]), statistics.median(times[1])


def report(label: str, ours: float, baseline: float | None, *, unit: str, higher_is_better: bool,
           baseline_name: str) -> None:
    """Print our figure, the baseline's (or that it is missing) and the ratio in our favour."""
    if baseline is None:
        print(f"{label:<48} ours {ours:>14,.1f} {unit:<10} {baseline_name}: not installed")
        return
    ratio = ours / baseline if higher_is_better else baseline / ours
    print(f"{label:<48} ours {ours:>14,.1f} {unit:<10} {baseline_name} {baseline:>12,.1f}   "
          f"ratio {ratio:,.1f}x")
