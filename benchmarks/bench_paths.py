"""Sampled lattice paths and the exact optimum on grids.

1. :func:`planning.sample_paths` at ``N = 50`` (``"segment"`` model, batch of 100,000, scalar
   alpha) against a plain-Python implementation of the paper's Algorithm 1 (the same equations,
   one path at a time, stopping at the first collision, the same segment model checked cell by
   cell), both on benchmark map 1 when :func:`planning.benchmark_maps` is available, else on a
   seeded random 50 x 50 map. Paths per second, medians of repeats; ratio ours / baseline.
   Goal: >= 1,000,000 paths/s and >= 50x.
2. :func:`planning.optimal_path` at ``N = 50`` (goal <= 10 ms) and at 256 x 256: the Moving AI
   map ``Berlin_1_256`` from the shared data folder (``$CATALAN_MOVINGAI_DIR``, default
   ``../shared/data/movingai``) if present (read with
   :meth:`planning.GridMap.from_movingai`, start and goal moved to the nearest free cells of the
   corners), else a seeded random 256 x 256 map; the report says which. There is no baseline
   implementation to compare with, so the figures are printed alone: milliseconds per call
   "cold" (the per-map tables, free runs and the segment lookup table, are rebuilt in every
   call) and "warm" (tables cached, as in repeated queries on one map).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _data import MOVINGAI
from _timing import QUICK, median_time, report, sized

from planning import GridMap, optimal_path, sample_paths

N, BATCH, PLAIN = sized((50, 100_000, 2_000), (50, 200, 10))
BERLIN = MOVINGAI / "Berlin_1_256.map"


def map50() -> tuple[GridMap, str]:
    try:
        from planning import benchmark_maps

        return benchmark_maps()["map01"], "benchmark map01"
    except ImportError:
        rng = np.random.default_rng(1)
        blocked = rng.random((N, N)) < 0.03
        blocked[0, 0] = blocked[-1, -1] = False
        return GridMap.from_array(blocked), "random 50 x 50 map (3% blocked)"


def plain_algorithm1(blocked: list[list[bool]], alphas: list[float],
                     rng: np.random.Generator) -> int:
    """Algorithm 1 in plain Python with the segment model, one path per alpha; returns the
    number of feasible paths."""
    n = len(blocked)
    feasible = 0
    for alpha in alphas:
        r = rng.random(n).tolist()
        s, u, y, ok = 0, n - 1, 0, True
        for i in range(1, n):
            lower = min(1 - (1 if s > 0 else 0), u)
            lam = r[i - 1] * ((i - 1) / n) ** alpha
            t = math.floor(lower + lam * (u - lower) + 0.5)
            e = (t + 1) // 2  # rows the segment (i-1, y) -> (i, y + t) sweeps in each column
            if any(blocked[yy][i - 1] for yy in range(y, y + e + 1)) or any(
                    blocked[yy][i] for yy in range(y + t - e, y + t + 1)):
                ok = False
                break
            y += t
            u -= t
            s += t - 1
        feasible += ok
    return feasible


def corner_free(grid: np.ndarray, corner: tuple[int, int]) -> tuple[int, int]:
    free = np.argwhere(~grid)  # (y, x)
    d = np.abs(free[:, 1] - corner[0]) + np.abs(free[:, 0] - corner[1])
    y, x = free[int(np.argmin(d))]
    return int(x), int(y)


def map256() -> tuple[np.ndarray, tuple[int, int], tuple[int, int], str]:
    if BERLIN.exists():
        grid = GridMap.from_movingai(BERLIN)
        blocked = np.array(grid.blocked)
        label = "Berlin_1_256 (Moving AI)"
    else:
        rng = np.random.default_rng(2)
        blocked = rng.random((256, 256)) < 0.2
        label = "random 256 x 256 map (20% blocked; Berlin_1_256 not found)"
    h, w = blocked.shape
    start, goal = corner_free(blocked, (0, 0)), corner_free(blocked, (w - 1, h - 1))
    return blocked, start, goal, label


def bench_sampling(name: str, grid: GridMap, alpha: float | np.ndarray,
                   rng: np.random.Generator) -> None:
    """Report sample_paths against the plain loop on one map and alpha (or alpha per path)."""
    rows = [[bool(v) for v in row] for row in grid.blocked]
    if np.ndim(alpha) == 0:
        plain_alphas = [float(alpha)] * PLAIN
    else:
        plain_alphas = [float(a) for a in np.asarray(alpha)[:: BATCH // PLAIN]]
    plain = PLAIN / median_time(lambda: plain_algorithm1(rows, plain_alphas, rng), repeat=3)
    sample_paths(grid, 1.0, size=10, rng=rng)  # build the map's cached tables once
    ours = BATCH / median_time(lambda: sample_paths(grid, alpha, size=BATCH, rng=rng), repeat=7)
    share = sample_paths(grid, alpha, size=BATCH, rng=1).feasible.mean()
    report(f"sample_paths N={N} segment, batch {BATCH:,}", ours, plain, unit="paths/s",
           higher_is_better=True, baseline_name="plain Algorithm 1")
    print(f"  ({name}; feasible share {share:.3f})")


def main() -> None:
    grid, label = map50()
    empty = GridMap.from_array(np.zeros((N, N), dtype=bool))
    rng = np.random.default_rng(0)
    bench_sampling(f"{label}, alpha=1", grid, 1.0, rng)
    bench_sampling(f"{label}, one alpha per path in 0..3", grid, np.linspace(0, 3, BATCH), rng)
    bench_sampling("empty map, alpha=1: every path complete", empty, 1.0, rng)

    report_optimal(f"optimal_path N={N} segment", grid, label, goal_ms=10)
    if QUICK:
        return  # (the 256 x 256 maps take seconds even once)
    blocked, start, goal, label = map256()
    big = GridMap.from_array(blocked, start=start, goal=goal)
    report_optimal("optimal_path 256 x 256 segment", big, label, goal_ms=2000)
    report_optimal("optimal_path 256 x 256 segment, monotone", big, label, goal_ms=2000,
                   path_class="monotone")


def report_optimal(title: str, grid: GridMap, label: str, *, goal_ms: float,
                   path_class: str = "diagonal") -> None:
    """Cold (the map's tables built in the call) and warm (cached tables) timings.

    A cold call gets a map it has not seen: an equal copy under a new name (frames are cached
    per map value, the name included), built before the clock starts.
    """
    fresh = iter([GridMap.from_array(grid.blocked, start=grid.start, goal=grid.goal,
                                     name=f"{grid.name or 'map'} (cold copy {k})")
                  for k in range(5)])

    def cold() -> None:
        optimal_path(next(fresh), path_class=path_class)

    cold_ms = median_time(cold, repeat=5) * 1e3
    optimal_path(grid, path_class=path_class)
    warm_ms = median_time(lambda: optimal_path(grid, path_class=path_class), repeat=5) * 1e3
    best = optimal_path(grid, path_class=path_class)
    outcome = f"length {best.length:.3f}" if best.feasible else best.reason
    print(f"{title}: {cold_ms:.1f} ms cold, {warm_ms:.1f} ms warm (goal <= {goal_ms} ms)\n"
          f"  ({label}, start {grid.start}, goal {grid.goal}; {outcome})")


if __name__ == "__main__":
    main()
