"""Timing helpers shared by the benchmarks: medians of repeated runs, ratios, one-line reports."""

from __future__ import annotations

import os
import statistics
import time
from collections.abc import Callable
from typing import TypeVar

__all__ = ["QUICK", "median_time", "report", "sized"]

T = TypeVar("T")

#: Set by ``run_all.py --quick`` (environment ``CATALAN_BENCH_QUICK=1``): tiny sizes and one
#: timing per figure, so the whole suite runs end to end in seconds (``make test`` runs it, so a
#: benchmark cannot rot unseen). The figures printed in that mode measure nothing.
QUICK = os.environ.get("CATALAN_BENCH_QUICK") == "1"


def sized(full: T, quick: T) -> T:
    """``full``, or ``quick`` under ``--quick``: the size a benchmark runs at."""
    return quick if QUICK else full


def median_time(func: Callable[[], object], *, repeat: int = 5, number: int = 1) -> float:
    """Return the median over ``repeat`` trials of the time of ``number`` calls, per call, in seconds."""
    if QUICK:
        repeat = number = 1
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            func()
        times.append((time.perf_counter() - start) / number)
    return statistics.median(times)


def report(label: str, ours: float, baseline: float | None, *, unit: str, higher_is_better: bool,
           baseline_name: str) -> None:
    """Print our figure, the baseline's (or that it is missing) and the ratio in our favour."""
    if baseline is None:
        print(f"{label:<48} ours {ours:>14,.1f} {unit:<10} {baseline_name}: not installed")
        return
    ratio = ours / baseline if higher_is_better else baseline / ours
    print(f"{label:<48} ours {ours:>14,.1f} {unit:<10} {baseline_name} {baseline:>12,.1f}   "
          f"ratio {ratio:,.1f}x")
