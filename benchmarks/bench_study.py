"""The study: cost per path evaluation against bare batched sampling, and the full study's time.

1. Per evaluation, one process: the study restricted to four maps (map01, map07, map11,
   map20) with all ten methods, 20 runs of 1000 evaluations (800,000 evaluations; all methods
   and runs of a map advance in lock step, one sampling call per generation), against the
   bare batched :func:`planning.sample_paths` throughput on the same maps (batches of 200,000
   paths, alphas uniform in the search box, one per path, as the study draws them). Goal:
   within 3x. Also shown: one (map, method) pair per sampling call (``methods_per_task=1``,
   what :func:`planning.minimize_many` alone gives) and one run at a time with
   :func:`planning.plan`.
2. The full study (20 maps x 10 methods x 20 runs x 1000 evaluations = 4,000,000, default
   ``"segment"`` collision model) with ``workers=2``, wall time including the start of the
   worker processes, run once. Goal: <= 60 s.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import QUICK, median_time, report, sized

from planning import benchmark_maps, plan, sample_paths
from planning.planner import ALPHA_BOUNDS
from planning.study import Study
from planning.study.seeding import cell_seed

MAPS = sized(["map01", "map07", "map11", "map20"], ["map01"])
RUNS, BUDGET = sized((20, 1000), (1, 20))


def per_eval_study(**run_options: object) -> float:
    study = Study(maps=MAPS, runs=RUNS, budget=BUDGET)
    n = len(study.cells()) * BUDGET
    return median_time(lambda: study.run(**run_options), repeat=3) / n


def per_path_sampling() -> float:
    maps = benchmark_maps()
    rng = np.random.default_rng(0)
    size = sized(200_000, 100)
    alphas = rng.uniform(*ALPHA_BOUNDS, size=size)

    def sample() -> None:
        for name in MAPS:
            sample_paths(maps[name], alphas, size=size, rng=rng)

    return median_time(sample, repeat=3) / (size * len(MAPS))


def per_eval_plan() -> float:
    maps = benchmark_maps()
    methods = list(Study().methods)
    runs = sized(2, 1)

    def one_at_a_time() -> None:
        for name in MAPS:
            for method in methods:
                for r in range(runs):
                    plan(maps[name], method=method, budget=BUDGET,
                         rng=cell_seed(2026, name, method, r), exact=False)

    return median_time(one_at_a_time, repeat=1) / (len(MAPS) * len(methods) * runs * BUDGET)


def main() -> None:
    bare = per_path_sampling()
    print(f"4 maps x 10 methods x {RUNS} runs x {BUDGET} evaluations, one process; "
          f"microseconds per evaluation (lower is better)")
    ours = per_eval_study()
    report("study, all methods of a map in lock step", ours * 1e6, bare * 1e6, unit="us/eval",
           higher_is_better=False, baseline_name="bare sample_paths")
    pair = per_eval_study(methods_per_task=1)
    report("study, one (map, method) pair per call", pair * 1e6, bare * 1e6, unit="us/eval",
           higher_is_better=False, baseline_name="bare sample_paths")
    single = per_eval_plan()
    report("plan(), one run at a time", single * 1e6, bare * 1e6, unit="us/eval",
           higher_is_better=False, baseline_name="bare sample_paths")
    print(f"(cost ratio study / bare sample_paths: {ours / bare:.2f}x, goal <= 3x)")
    if QUICK:
        return  # (the full study takes tens of seconds)
    study = Study()
    start = time.perf_counter()
    study.run(workers=2)
    wall = time.perf_counter() - start
    n = len(study.cells()) * BUDGET
    print(f"full study, {n:,} evaluations, workers=2: {wall:.1f} s wall "
          f"({n / wall:,.0f} evaluations/s; goal <= 60 s)")


if __name__ == "__main__":
    main()
