"""Few-leg routes on Moving AI maps: the share of queries solved with at most 4 legs, and the
waypoint search (descent or swarm) that gives shorter routes at the same budget.

Queries: ``--queries`` generated solvable queries per shared map (``../shared/data/movingai``
or ``$CATALAN_MOVINGAI_DIR``), the generator and seed of ``bench_movingai.py``. For each query,
:func:`planning.routes.few.few_leg_route` with ``legs = 1, 2, 3, 4`` in turn (``--budget``
evaluations, SaDE, seed 0): the query counts as solved with ``n`` legs at the first ``n`` that
gives a route; every route reported feasible is re-checked segment by segment
(:func:`planning.search.backbone.path_free`). ``legs=4`` is the share solved by one call
with ``legs = 4``, the call ``planning.plan(..., legs=4)`` makes when a user asks for a route of
at most 4 legs (the same default budget of 50; ``plan`` seeds it from its own ``rng``). Then, on the solved queries, the route of that
``n`` legs with each waypoint search, both at the same budget and seed, alternating which runs
first: the median of the length ratio ``descent / swarm`` (below 1: descent shorter), the
share of queries where each is strictly shorter, and the CPU time (``time.process_time``) per
route of each. Lengths are also divided by the backbone's (``planning.anyangle_path``).

``python benchmarks/bench_few_legs.py [--queries N] [--budget B] [--maps a,b,...]``
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import QUICK
from bench_movingai import SEED, SHARED, generated_queries

from planning import GridMap, anyangle_path
from planning.routes.few import MAX_FEW_LEGS, few_leg_route
from planning.search.backbone import path_free


def run_map(grid: GridMap, queries: list, budget: int) -> dict:
    """The per-map figures (module docstring)."""
    fewest, ratio_bb, ratio_ws, cpu = [], [], [], {"descent": [], "swarm": []}
    wins = {"descent": 0, "swarm": 0}
    direct: list[bool] = []
    for q, (s, t) in enumerate(queries):
        backbone = anyangle_path(grid, start=s, goal=t).length
        found = 0
        for n in range(1, MAX_FEW_LEGS + 1):
            route = few_leg_route(grid, s, t, n, budget=budget, rng=0)
            if route.feasible:
                if not path_free(grid, route.nodes):
                    msg = f"a route reported feasible collides: {s} -> {t}, legs={n}"
                    raise AssertionError(msg)
                found = n
                break
        fewest.append(found)
        if found in (0, MAX_FEW_LEGS):  # the loop's own legs=4 call, the same call as plan's
            direct.append(found == MAX_FEW_LEGS)
        else:
            route = few_leg_route(grid, s, t, MAX_FEW_LEGS, budget=budget, rng=0)
            if route.feasible and not path_free(grid, route.nodes):
                msg = f"a route reported feasible collides: {s} -> {t}, legs={MAX_FEW_LEGS}"
                raise AssertionError(msg)
            direct.append(route.feasible)
        if not found or backbone == 0:
            continue
        lengths = {}
        order = ("descent", "swarm") if q % 2 == 0 else ("swarm", "descent")
        for search in order:
            t0 = time.process_time()
            route = few_leg_route(grid, s, t, found, budget=budget, rng=0, waypoints=search)
            cpu[search].append(time.process_time() - t0)
            lengths[search] = route.length
        ratio_ws.append(lengths["descent"] / lengths["swarm"])
        ratio_bb.append(min(lengths.values()) / backbone)
        for search, other in (("descent", "swarm"), ("swarm", "descent")):
            wins[search] += lengths[search] < lengths[other] - 1e-9
    fewest = np.array(fewest)
    return {"n": len(queries), "solved": float((fewest > 0).mean()),
            "direct": float(np.mean(direct)) if direct else float("nan"),
            "by_legs": [float(((fewest > 0) & (fewest <= n)).mean())
                        for n in range(1, MAX_FEW_LEGS + 1)],
            "ratio_ws": float(np.median(ratio_ws)) if ratio_ws else float("nan"),
            "wins": wins, "ratio_bb": float(np.median(ratio_bb)) if ratio_bb else float("nan"),
            "cpu": {k: float(np.median(v)) if v else float("nan") for k, v in cpu.items()}}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--queries", type=int, default=50, help="generated queries per map")
    parser.add_argument("--budget", type=int, default=50, help="evaluations per route")
    parser.add_argument("--maps", default=None, help="comma-separated map names (default all)")
    args = parser.parse_args(argv)
    if not SHARED.is_dir():
        print(f"skipped: the Moving AI data is not at {SHARED} (set CATALAN_MOVINGAI_DIR)")
        return
    names = (args.maps.split(",") if args.maps
             else [p.stem for p in sorted(SHARED.glob("*.map"))])
    if QUICK:  # run_all.py --quick: one query on the smallest map, a tiny budget
        names, args.queries, args.budget = ["empty-32-32"], 1, 10
    seeds = np.random.SeedSequence(SEED).spawn(len(names))
    print(f"few-leg routes, {args.queries} queries per map, budget {args.budget}, SaDE, seed 0")
    print(f"{'map':18} {'solved<=4':>9} {'legs=4':>7} {'<=1':>5} {'<=2':>5} {'<=3':>5} "
          f"{'len/backbone':>12} {'descent/swarm':>13} {'d wins':>6} {'s wins':>6} "
          f"{'cpu d ms':>8} {'cpu s ms':>8}")
    total = solved = direct = 0
    for name, seed in zip(names, seeds, strict=True):
        grid = GridMap.from_movingai(SHARED / f"{name}.map")
        queries = generated_queries(grid, args.queries, np.random.default_rng(seed))
        r = run_map(grid, queries, args.budget)
        total += r["n"]
        solved += round(r["solved"] * r["n"])
        direct += round(r["direct"] * r["n"])
        b = r["by_legs"]
        print(f"{name:18} {r['solved']:9.1%} {r['direct']:7.1%} {b[0]:5.0%} {b[1]:5.0%} "
              f"{b[2]:5.0%} "
              f"{r['ratio_bb']:12.4f} {r['ratio_ws']:13.4f} {r['wins']['descent']:6d} "
              f"{r['wins']['swarm']:6d} {1e3 * r['cpu']['descent']:8.0f} "
              f"{1e3 * r['cpu']['swarm']:8.0f}", flush=True)
    print(f"all maps: {solved}/{total} = {solved / max(total, 1):.1%} solved with at most "
          f"{MAX_FEW_LEGS} legs; {direct}/{total} = {direct / max(total, 1):.1%} by one call "
          f"with legs={MAX_FEW_LEGS}")


if __name__ == "__main__":
    main()
