"""Costs beyond length: the waypoint search (local descent, swarms) against the backbone's path.

On every shared Moving AI map (``../shared/data/movingai`` or ``$CATALAN_MOVINGAI_DIR``),
``--queries`` generated solvable queries (default 20; seeded as in ``bench_movingai``) whose
backbone path has at least one segment. For each cost (``clearance``, ``turns``) and search
(``local``, ``sade``, ``pso``; budget 300 evaluations, the same for all), the share of queries
whose route has a strictly lower cost than the backbone's shortest path, the median cost ratio
route / backbone, and the median CPU time per query (``time.process_time``; a shared machine).
Every returned path is re-checked for collisions.

The exact lattice reference: for each query and cost, the cheapest path of the paper's lattice
class (:func:`planning.optimal_path` with ``cost=``, the monotone class, segment model, the
better of the two sides), where that class has a collision-free path at all (``applies``): the
share of those queries where each search's route is cheaper than that exact lattice optimum,
and the median ratio route / lattice optimum (over the queries where the optimum is positive).

Head to head: for each swarm and cost, on how many queries its route is strictly cheaper than
the descent's and on how many the descent's is. The searches of one query run in an order that
rotates from query to query (each search is seeded by its position in ``--searches``, so the
order changes only the timings). A last table gives, per map, the share of queries on which each
search's route beats the backbone's and the lattice optimum, and the head-to-head counts.
``--rows FILE`` writes one tab-separated line per query, cost and search (the costs of the
route, the backbone and the lattice optimum, the CPU time and the backbone's length). For the
clearance, a table compares the queries each search improves with those it does not: the
backbone's median length and its median wall share (the clearance cost over the length, minus
one).

``--optimum`` runs instead: on the maps of at most 1200 free cells, the exact cell-centre
optimum of the clearance cost (Dijkstra on the visibility graph of all free cells, every edge
weighed by its clearance cost: the cost adds up over segments, so this is exact over all
polylines through cell centres whose segments are free); the share of queries where any route
at all is cheaper than the backbone's, and for each search of ``--searches`` the share where
its route is cheaper than the backbone's and, on the queries where some route is, how often it
reaches the optimum and its median cost over the optimum's.

``python benchmarks/bench_costs.py [--queries N] [--budget B] [--searches descent,sade,pso]
[--rows FILE] [--optimum]``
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
    parser.add_argument("--searches", default=",".join(SEARCHES),
                        help=f"comma-separated, among {', '.join(SEARCHES)} (default all)")
    parser.add_argument("--rows", type=Path, default=None,
                        help="write one tab-separated line per query, cost and search")
    parser.add_argument("--optimum", action="store_true",
                        help="the exact clearance optimum on the small maps (slow)")
    args = parser.parse_args([] if argv is None else argv)
    searches = tuple(v.strip() for v in args.searches.split(",") if v.strip())
    if not searches or any(v not in SEARCHES for v in searches):
        parser.error(f"--searches: choose among {', '.join(SEARCHES)}; got {args.searches!r}")
    if args.optimum:
        optimum_share(args.queries, args.budget, searches)
        return
    if QUICK:  # run_all.py --quick: one query on one map, a tiny budget
        args.queries, args.budget = 1, 20
    if not SHARED.is_dir():
        print(f"skipped: the Moving AI data is not at {SHARED} (set CATALAN_MOVINGAI_DIR)")
        return
    paths = sorted(SHARED.glob("*.map"))[:1] if QUICK else sorted(SHARED.glob("*.map"))
    stats = {(c, m): {"better": [], "ratio": [], "time": [], "beats_lattice": [],
                      "lattice_ratio": []} for c in COSTS for m in searches}
    lattice = {c: {"applies": [], "backbone_beats": [], "time": []} for c in COSTS}
    rows: list[tuple] = []
    query = 0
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
                t0 = time.process_time()
                exact = lattice_optimum(grid, start, goal, cost)
                lattice[cost]["time"].append(time.process_time() - t0)
                lattice[cost]["applies"].append(np.isfinite(exact))
                if np.isfinite(exact):
                    lattice[cost]["backbone_beats"].append(reference < exact - 1e-9)
                turn = query % len(searches)
                for k in (*range(turn, len(searches)), *range(turn)):
                    method = searches[k]
                    t0 = time.process_time()
                    pts, value, _ = improve_path(grid, base.points, cost, method=method,
                                                 budget=args.budget, rng=k)
                    elapsed = time.process_time() - t0
                    assert path_free(grid, pts) and tuple(pts[0]) == start
                    s = stats[(cost, method)]
                    s["better"].append(value < reference - 1e-9)
                    s["ratio"].append(value / reference if reference > 0 else 1.0)
                    s["time"].append(elapsed)
                    if np.isfinite(exact):
                        s["beats_lattice"].append(value < exact - 1e-9)
                        if exact > 0:
                            s["lattice_ratio"].append(value / exact)
                    rows.append((grid.name, done, start, goal, cost, method, value, reference,
                                 exact, elapsed, base.length))
            query += 1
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
    print("against the exact lattice optimum (monotone class, segment model, better side), on "
          "the queries where the class has a path:")
    print(f"{'cost':<10} {'search':<9} {'applies':>9} {'cheaper than lattice':>21} "
          f"{'median ratio':>13} {'DP ms med':>10}")
    for cost in COSTS:
        ref = lattice[cost]
        n, k = len(ref["applies"]), int(np.sum(ref["applies"]))
        dp_ms = 1e3 * np.median(ref["time"])
        share = 100 * np.mean(ref["backbone_beats"]) if k else float("nan")
        print(f"{cost:<10} {'backbone':<9} {f'{k}/{n}':>9} {share:>20.1f}% {'':>13} "
              f"{dp_ms:>10.1f}")
        for method in searches:
            s = stats[(cost, method)]
            share = 100 * np.mean(s["beats_lattice"]) if k else float("nan")
            ratio = np.median(s["lattice_ratio"]) if s["lattice_ratio"] else float("nan")
            print(f"{cost:<10} {method:<9} {f'{k}/{n}':>9} {share:>20.1f}% {ratio:>13.4f}")
    head_to_head(rows, searches)
    unimproved(rows, searches)
    per_map(rows, searches)
    if args.rows is not None:
        with open(args.rows, "w", encoding="utf-8") as out:
            out.write("map\tquery\tstart\tgoal\tcost\tsearch\troute\tbackbone\tlattice"
                      "\tcpu_s\tbackbone_length\n")
            for name, q, start, goal, cost, method, value, ref, exact, cpu, length in rows:
                out.write(f"{name}\t{q}\t{start[0]},{start[1]}\t{goal[0]},{goal[1]}\t{cost}"
                          f"\t{method}\t{value!r}\t{ref!r}\t{exact!r}\t{cpu:.6f}"
                          f"\t{length!r}\n")


def _table(rows: list[tuple]) -> dict:
    """``{(map, query, cost): {search: (route, backbone, lattice)}}`` from the per-query rows."""
    table: dict = {}
    for name, q, _, _, cost, method, value, ref, exact, _, _ in rows:
        table.setdefault((name, q, cost), {})[method] = (value, ref, exact)
    return table


def head_to_head(rows: list[tuple], searches: tuple[str, ...]) -> None:
    """Each swarm against the descent: on how many queries each route is strictly cheaper."""
    if "descent" not in searches or len(searches) < 2:
        return
    table = _table(rows)
    print("head to head with the descent (queries where each route is strictly cheaper):")
    print(f"{'cost':<10} {'search':<7} {'queries':>8} {'search cheaper':>15} "
          f"{'descent cheaper':>16} {'equal':>6}")
    for cost in COSTS:
        for method in searches:
            if method == "descent":
                continue
            pairs = [(v[method][0], v["descent"][0]) for key, v in table.items()
                     if key[2] == cost]
            won = sum(a < b - 1e-9 for a, b in pairs)
            lost = sum(b < a - 1e-9 for a, b in pairs)
            print(f"{cost:<10} {method:<7} {len(pairs):>8} {won:>15} {lost:>16} "
                  f"{len(pairs) - won - lost:>6}")


def unimproved(rows: list[tuple], searches: tuple[str, ...]) -> None:
    """The clearance queries each search improves and those it does not: how long, how near walls.

    The wall share is the backbone path's clearance cost over its length, minus one: the part
    of its cost that the integral of inverse distance to the walls adds.
    """
    print("clearance: the backbone's length (median, cells) and wall share (cost / length - 1, "
          "median) on the queries each search improves and on those it does not:")
    print(f"{'search':<8} {'improved':>9} {'length':>7} {'wall':>6} {'not':>5} {'length':>7} "
          f"{'wall':>6} {'not, length <= 10':>18}")
    for method in searches:
        picked = [(v < ref - 1e-9, length, ref / length - 1 if length > 0 else 0.0)
                  for _, _, _, _, cost, m, v, ref, _, _, length in rows
                  if cost == "clearance" and m == method]
        line = f"{method:<8}"
        for better in (True, False):
            part = [(length, wall) for b, length, wall in picked if b == better]
            length = np.median([p[0] for p in part]) if part else float("nan")
            wall = np.median([p[1] for p in part]) if part else float("nan")
            line += f" {len(part):>{9 if better else 5}} {length:>7.1f} {wall:>6.2f}"
        short = sum(1 for b, length, _ in picked if not b and length <= 10)
        print(f"{line} {short:>18}")


def per_map(rows: list[tuple], searches: tuple[str, ...]) -> None:
    """Per map and cost: each search's shares against the backbone and the lattice optimum."""
    table = _table(rows)
    names = sorted({key[0] for key in table})
    swarms = [m for m in searches if m != "descent"] if "descent" in searches else []
    print("per map: % of queries cheaper than the backbone / than the lattice optimum (of the "
          "queries where it applies)" + ("; swarm vs descent: queries each is cheaper" if swarms
                                        else ""))
    header = f"{'map':<16} {'cost':<10} {'applies':>8}"
    for method in searches:
        header += f" {method + ' bb/lat':>17}"
    for method in swarms:
        header += f" {method + ' vs d':>11}"
    print(header)
    for name in names:
        for cost in COSTS:
            entries = [v for key, v in table.items() if key[0] == name and key[2] == cost]
            applies = [v for v in entries if np.isfinite(next(iter(v.values()))[2])]
            line = f"{name:<16} {cost:<10} {f'{len(applies)}/{len(entries)}':>8}"
            for method in searches:
                bb = 100 * np.mean([v[method][0] < v[method][1] - 1e-9 for v in entries])
                lat = (f"{100 * np.mean([v[method][0] < v[method][2] - 1e-9 for v in applies]):.0f}"
                       if applies else "-")
                line += f" {f'{bb:.0f} / {lat}':>17}"
            for method in swarms:
                won = sum(v[method][0] < v["descent"][0] - 1e-9 for v in entries)
                lost = sum(v["descent"][0] < v[method][0] - 1e-9 for v in entries)
                line += f" {f'{won} / {lost}':>11}"
            print(line)


def lattice_optimum(grid: GridMap, start, goal, cost: str) -> float:
    """The exact least ``cost`` over the monotone lattice paths (segment model, either side)."""
    best = np.inf
    for side in ("above", "below"):
        found = planning.optimal_path(grid, start=start, goal=goal, path_class="monotone",
                                      collision="segment", side=side, cost=cost)
        if found.feasible:
            best = min(best, path_cost(grid, found.polyline, cost))
    return best


def _clearance_graph(grid: GridMap) -> tuple:
    """All pairs of free cells in sight, weighed by the clearance cost of their segment."""
    from scipy.sparse import coo_matrix

    from planning.search.sight import SightMap

    ys, xs = np.nonzero(~grid.blocked)
    cells = np.stack([xs, ys], axis=1).astype(np.int64)
    sight = SightMap(grid.blocked)
    rows, cols, weights = [], [], []
    for i in range(len(cells) - 1):
        seen = np.flatnonzero(sight.free(cells[i], cells[i + 1:])) + i + 1
        for j in seen.tolist():
            rows.append(i)
            cols.append(j)
            weights.append(path_cost(grid, cells[[i, j]], "clearance"))
    cells = [tuple(c) for c in cells.tolist()]
    graph = coo_matrix((weights, (rows, cols)), shape=(len(cells), len(cells))).tocsr()
    return {c: k for k, c in enumerate(cells)}, graph


def optimum_share(queries: int, budget: int, searches: tuple[str, ...]) -> None:
    """The ``--optimum`` table (module docstring)."""
    from scipy.sparse.csgraph import dijkstra

    paths = sorted(SHARED.glob("*.map"))
    total = improvable = 0
    better = dict.fromkeys(searches, 0)
    reached = dict.fromkeys(searches, 0)
    gap: dict[str, list[float]] = {m: [] for m in searches}
    for path, seed in zip(paths, np.random.SeedSequence([SEED, 1]).spawn(len(paths)),
                          strict=True):
        grid = GridMap.from_movingai(path)
        if np.count_nonzero(~grid.blocked) > 1200:
            continue
        index, graph = _clearance_graph(grid)
        rng = np.random.default_rng(seed)
        done = 0
        for start, goal in generated_queries(grid, 4 * queries, rng):
            base = planning.anyangle_path(grid, start=start, goal=goal)
            if len(base.points) < 2:
                continue
            reference = path_cost(grid, base.points, "clearance")
            best = dijkstra(graph, directed=False, indices=index[start])[index[goal]]
            total += 1
            improvable += best < reference - 1e-9
            for k, method in enumerate(searches):
                _, value, _ = improve_path(grid, base.points, "clearance", method=method,
                                           budget=budget, rng=k)
                better[method] += value < reference - 1e-9
                if best < reference - 1e-9:
                    reached[method] += value <= best + 1e-9
                    gap[method].append(value / best)
            done += 1
            if done == queries:
                break
        print(f"done {grid.name}", file=sys.stderr)
    print(f"{total} queries on the maps of at most 1200 free cells, budget {budget}: any route "
          f"cheaper than the backbone's on {improvable} ({100 * improvable / total:.1f}%); "
          f"on the others the backbone's path is the optimum")
    for method in searches:
        ratio = np.median(gap[method]) if gap[method] else float("nan")
        print(f"{method:<8} cheaper than the backbone on {better[method]} of {total} "
              f"({100 * better[method] / total:.1f}%); of the {improvable} improvable: at the "
              f"exact optimum on {reached[method]}, median cost / optimum {ratio:.4f}")


if __name__ == "__main__":
    os.environ.setdefault("PYTHONHASHSEED", "0")
    main(sys.argv[1:])
