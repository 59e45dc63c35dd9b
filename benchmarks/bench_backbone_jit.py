"""Why numba: the backbone compiled against the same code interpreted (``NUMBA_DISABLE_JIT=1``).

Runs :func:`planning.anyangle_path` on ``--queries`` generated solvable queries (default 10) of
each of ``arena`` and ``random-64-64-20`` (``../shared/data/movingai`` or
``$CATALAN_MOVINGAI_DIR``), once compiled in this process (after a warm-up call) and once in a
child process with numba's JIT disabled, and prints the median CPU time per query of each
(``time.process_time``, measured inside each process) and their ratio.

``python benchmarks/bench_backbone_jit.py [--queries N]``
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import QUICK
from bench_movingai import SEED, SHARED, generated_queries

MAPS = ("arena", "random-64-64-20")


def _times(name: str, count: int) -> list[float]:
    import planning

    grid = planning.GridMap.from_movingai(SHARED / f"{name}.map")
    queries = generated_queries(grid, count, np.random.default_rng(SEED))
    planning.anyangle_path(grid, start=queries[0][0], goal=queries[0][1])  # warm-up
    out = []
    for start, goal in queries:
        t0 = time.process_time()
        planning.anyangle_path(grid, start=start, goal=goal)
        out.append(time.process_time() - t0)
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--queries", type=int, default=10)
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args([] if argv is None else argv)
    if QUICK and not args.child:  # run_all.py --quick: two queries on each map
        args.queries = 2
    if args.child:
        print(json.dumps(_times(args.child, args.queries)))
        return
    if not (SHARED / "arena.map").is_file():
        print(f"skipped: the Moving AI data is not at {SHARED} (set CATALAN_MOVINGAI_DIR)")
        return
    for name in MAPS:
        compiled = float(np.median(_times(name, args.queries)))
        env = dict(os.environ, NUMBA_DISABLE_JIT="1")
        child = subprocess.run([sys.executable, __file__, "--child", name, "--queries",
                                str(args.queries)], env=env, check=True, capture_output=True,
                               text=True)
        interpreted = float(np.median(json.loads(child.stdout)))
        print(f"{name:<16} compiled {1e3 * compiled:8.3f} ms  interpreted "
              f"{1e3 * interpreted:9.3f} ms  ratio {interpreted / compiled:6.1f}x  "
              f"(median CPU time per query, {args.queries} queries)")


if __name__ == "__main__":
    main(sys.argv[1:])
