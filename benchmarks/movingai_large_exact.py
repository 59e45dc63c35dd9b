"""bench_movingai's 1024 x 1024 row without the sight-test limit, and Theta* on it.

``bench_movingai.py --large`` limits the exact cell-centre optimum on Berlin tiled 4 x 4 with
``--centre-max-tests`` to fit a session, and skips Theta* there (about 20 s a query in plain
Python). This companion takes the same map, the same 50 queries (``generated_queries`` with
``SEED``), the same methods and path check, and prints one line per query, so that the slow
parts can run in several processes and be summed up afterwards:

- ``python benchmarks/movingai_large_exact.py centre K N``: queries ``i`` with ``i % N == K``;
  the lengths of pathfinding's A*, pyastar2d and :func:`planning.plan`, then the optimum
  (:func:`planning.centre_shortest`, no limit), its ``exact`` flag, CPU seconds and sight tests;
- ``python benchmarks/movingai_large_exact.py theta``: Theta*'s and ``plan``'s lengths and CPU
  seconds per query;
- ``python benchmarks/movingai_large_exact.py summary CENTRE_FILES... --theta THETA_FILE``: the
  medians and maxima of each method's length over the optimum and of ``plan`` over Theta*.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))

import bench_movingai as bm

import planning
from planning.search.sight import SightMap

CENTRE_METHODS = ("pathfinding A*", "pyastar2d", "plan")
#: bench_movingai's default ``--large-queries``.
QUERIES = 50


def _setup(names):
    """The map, its 50 queries, the methods (built once, ``plan`` warmed up) and the sight map."""
    grid = bm.large_map()
    queries = bm.generated_queries(grid, QUERIES, np.random.default_rng(bm.SEED))
    methods = bm.methods_for(grid, names)
    planning.plan(grid, start=queries[0][0], goal=queries[0][1])  # caches, compilation
    return grid, queries, methods, SightMap(grid.blocked)


def _lengths(methods, names, start, goal, sight) -> list[tuple[float, float]]:
    """Each method's path length (nan when it fails the check) and CPU seconds."""
    out = []
    for name in names:
        t0 = time.process_time()
        pts = methods[name](start, goal)
        cpu = time.process_time() - t0
        ok = bm.path_ok(sight, pts, start, goal)
        out.append((bm._length(pts) if ok else math.nan, cpu))
    return out


def centre(shard: int, shards: int) -> None:
    grid, queries, methods, sight = _setup(CENTRE_METHODS)
    for i, (start, goal) in enumerate(queries):
        if i % shards != shard:
            continue
        lengths = _lengths(methods, CENTRE_METHODS, start, goal, sight)
        optimum, (cpu, _, _, _, tests, stopped), _ = bm.centre_reference(grid, start, goal, False)
        print(i, start, goal, *(f"{v:.6f}" for v, _ in lengths), f"{optimum:.6f}", not stopped,
              f"{cpu:.2f}", tests, flush=True)


def theta() -> None:
    names = ("Theta*", "plan")
    _, queries, methods, sight = _setup(names)
    for i, (start, goal) in enumerate(queries):
        (t, tc), (p, pc) = _lengths(methods, names, start, goal, sight)
        print(i, start, goal, f"{t:.6f}", f"{tc:.2f}", f"{p:.6f}", f"{pc:.2f}", flush=True)


def summary(centre_files: list[str], theta_file: str | None) -> None:
    rows = [line.split() for f in centre_files for line in Path(f).read_text().splitlines()]
    rows = [r for r in rows if r and r[0].isdigit()]
    exact = [r for r in rows if r[-3] == "True"]  # ... lengths, optimum, exact, CPU, tests
    print(f"{len(rows)} queries, {len(exact)} optima exact; optimum CPU median "
          f"{np.median([float(r[-2]) for r in rows]):.1f} s, largest "
          f"{max(float(r[-2]) for r in rows):.1f} s")
    for k, name in enumerate(CENTRE_METHODS):
        ratio = [float(r[-7 + k]) / float(r[-4]) for r in exact]
        print(f"{name:<16} /centre median {np.median(ratio):.4f}  max {max(ratio):.4f}  "
              f"within 0.1%: {sum(x <= 1.001 for x in ratio)} of {len(ratio)}")
    if theta_file:
        trows = [line.split() for line in Path(theta_file).read_text().splitlines()]
        trows = [r for r in trows if r and r[0].isdigit()]
        ratio = [float(r[-2]) / float(r[-4]) for r in trows]  # plan / Theta*
        print(f"plan /Theta* median {np.median(ratio):.4f}  max {max(ratio):.4f}  "
              f"({len(trows)} queries; Theta* CPU median "
              f"{np.median([float(r[-3]) for r in trows]):.1f} s)")


if __name__ == "__main__":
    mode, rest = sys.argv[1], sys.argv[2:]
    if mode == "centre":
        centre(int(rest[0]), int(rest[1]))
    elif mode == "theta":
        theta()
    else:
        files = [a for a in rest if a != "--theta"]
        t = rest[rest.index("--theta") + 1] if "--theta" in rest else None
        summary([f for f in files if f != t], t)
