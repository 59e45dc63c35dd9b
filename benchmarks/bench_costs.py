"""Costs beyond length: the waypoint search (local descent, swarms) against the backbone's path.

On every shared Moving AI map (``../shared/data/movingai`` or ``$CATALAN_MOVINGAI_DIR``),
``--queries`` generated solvable queries (default 20; seeded as in ``bench_movingai``) whose
backbone path has at least one segment. For each cost (``clearance``, ``turns``) and search
(``local``, ``sade``, ``pso``; budget 300 evaluations, the same for all), the share of queries
whose route has a strictly lower cost than the backbone's shortest path, the median cost ratio
route / backbone, and the median CPU time per query (``time.process_time``; a shared machine).
Every returned path is re-checked for collisions.

``python benchmarks/bench_costs.py [--queries N] [--budget B]``
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

import planning
from planning import GridMap
from planning.search.backbone import path_free
from planning.search.cost_search import improve_path
from planning.search.costs import path_cost

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import QUICK
from bench_movingai import SEED, SHARED, generated_queries

SEARCHES = ("descent", "sade", "pso")
COSTS = ("clearance", "turns")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--queries", type=int, default=20)
    parser.add_argument("--budget", type=int, default=300)
    args = parser.parse_args([] if argv is None else argv)
    if QUICK:  # run_all.py --quick: one query on one map, a tiny budget
        args.queries, args.budget = 1, 20
    if not SHARED.is_dir():
        print(f"skipped: the Moving AI data is not at {SHARED} (set CATALAN_MOVINGAI_DIR)")
        return
    paths = sorted(SHARED.glob("*.map"))[:1] if QUICK else sorted(SHARED.glob("*.map"))
    stats = {(c, m): {"better": [], "ratio": [], "time": []} for c in COSTS for m in SEARCHES}
    for path, seed in zip(paths, np.random.SeedSequence([SEED, 1]).spawn(len(paths)),
                          strict=True):
        grid = GridMap.from_movingai(path)
        rng = np.random.default_rng(seed)
        done = 0
        for start, goal in generated_queries(grid, 4 * args.queries, rng):
            base = planning.anyangle_path(grid, start=start, goal=goal)
            if len(base.points) < 2:
                continue
            for cost in COSTS:
                reference = path_cost(grid, base.points, cost)
                for k, method in enumerate(SEARCHES):
                    t0 = time.process_time()
                    pts, value, _ = improve_path(grid, base.points, cost, method=method,
                                                 budget=args.budget, rng=k)
                    elapsed = time.process_time() - t0
                    assert path_free(grid, pts) and tuple(pts[0]) == start
                    s = stats[(cost, method)]
                    s["better"].append(value < reference - 1e-9)
                    s["ratio"].append(value / reference if reference > 0 else 1.0)
                    s["time"].append(elapsed)
            done += 1
            if done == args.queries:
                break
        print(f"done {grid.name}", file=sys.stderr)
    print(f"{len(paths)} maps x {args.queries} queries, budget {args.budget}; CPU times on a "
          f"shared machine")
    print(f"{'cost':<10} {'search':<7} {'lower than backbone':>20} {'median ratio':>13} "
          f"{'ms med':>8}")
    for (cost, method), s in stats.items():
        print(f"{cost:<10} {method:<7} {100 * np.mean(s['better']):>19.1f}% "
              f"{np.median(s['ratio']):>13.4f} {1e3 * np.median(s['time']):>8.1f}")


if __name__ == "__main__":
    os.environ.setdefault("PYTHONHASHSEED", "0")
    main(sys.argv[1:])
