"""Planning on Moving AI maps: success, length and time per query, against python-pathfinding.

Queries: every problem of ``ost003d-random-1.scen`` (1000, in the file's top-left convention,
converted), and on each other shared map (``../shared/data/movingai``, or ``$CATALAN_MOVINGAI_DIR``)
``--queries`` generated solvable queries (default 100; start uniform over the free cells, goal
uniform over the other cells of the start's 8-connected component; seeded by
``SeedSequence(2026).spawn``).

Methods, all run on the same queries in the same process, one query at a time in turn:

- ``pathfinding A*``: python-pathfinding's ``AStarFinder`` (octile heuristic,
  ``DiagonalMovement.only_when_no_obstacle``, i.e. no corner cutting), its grid built once per
  map outside the timing; the baseline.
- ``grid optimum``: :func:`planning.shortest_grid_path`, the 8-connected optimum on
  scipy.sparse.csgraph (graph cached per map; built once outside the timing).
- ``coarse route``: :func:`planning.coarse_route`, the 8-connected optimum pulled taut into
  straight legs between cells.
- ``plan``: :func:`planning.plan` with its defaults and a seeded ``rng`` per query (from
  ``SeedSequence``), when it takes ``start=`` and ``goal=``; otherwise the row says it is
  missing.
- ``any-angle ref.``: :func:`planning.anyangle_reference`, the exact shortest curve that meets
  no blocked cell (a visibility graph; built once per map outside the timing). It is the lower
  bound of every collision-free path, not a path of cell centres.

Reported per map group and method: success (a path from start to goal whose every segment is
free under the ``segment`` model, re-checked here; for the reference, under its limit model),
length / 8-connected optimum (median, 95th percentile, worst; the optimum is the scenario
file's published length on ost003d, ours elsewhere, checked against pathfinding's), length /
any-angle reference (median, worst) and time per query (median ms, and the median over queries
of the time ratio to pathfinding on the same query; > 1 means faster than pathfinding).

``python benchmarks/bench_movingai.py [--quick] [--queries N] [--plan-every K]``: ``--quick``
runs every tenth scenario and 20 queries per other map; ``--plan-every K`` runs the planner on
every K-th query only (the others on all). The full run took about 2.5 to 4 minutes on the loaded
2-core machine (1800 queries, five methods each), ``--quick`` well under a minute.
"""

from __future__ import annotations

import argparse
import inspect
import math
import os
import sys
import time
from itertools import pairwise
from pathlib import Path

import numpy as np

import planning
from planning import GridMap, read_scenarios
from planning.search.anyangle import visibility_graph
from planning.search.grid_paths import grid_graph
from planning.search.sight import SightMap

SHARED = Path(os.environ.get(
    "CATALAN_MOVINGAI_DIR", Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "movingai"))
SCENARIO = "ost003d-random-1.scen"
SEED = 2026


def load_map(path: Path) -> GridMap:
    """The map of a ``.map`` file, whatever cells it holds (any free cell as the default)."""
    try:
        return GridMap.from_movingai(path)
    except planning.MapError:  # older API: the map's own start and goal must be free
        from planning.maps.files import parse_movingai

        blocked = parse_movingai(path.read_text())
        y, x = (int(v) for v in np.argwhere(~blocked)[0])
        return GridMap.from_movingai(path, start=(x, y), goal=(x, y))


def generated_queries(grid: GridMap, count: int, rng: np.random.Generator) -> list:
    """``count`` solvable ``(start, goal, None)`` queries (the optimum is computed later)."""
    from scipy.sparse.csgraph import connected_components

    graph = grid_graph(grid.blocked)
    _, label = connected_components(graph.matrix, directed=False)
    sizes = np.bincount(label)
    queries = []
    while len(queries) < count:
        a = int(rng.integers(len(label)))
        if sizes[label[a]] < 2:
            continue
        same = np.flatnonzero(label == label[a])
        b = int(same[rng.integers(len(same))])
        if a != b:
            queries.append((tuple(graph.cells[a].tolist()), tuple(graph.cells[b].tolist()), None))
    return queries


def _polyline_length(points) -> float:
    return float(sum(math.dist(a, b) for a, b in pairwise(points)))


class PathfindingAStar:
    """python-pathfinding's A* on one map (grid built once), or unavailable."""

    def __init__(self, grid: GridMap) -> None:
        try:
            from pathfinding.core.diagonal_movement import DiagonalMovement
            from pathfinding.core.grid import Grid
            from pathfinding.finder.a_star import AStarFinder
        except ImportError:
            self.available = False
            return
        self.available = True
        self.grid = Grid(matrix=(~grid.blocked).astype(int).tolist())
        self.finder = AStarFinder(diagonal_movement=DiagonalMovement.only_when_no_obstacle)

    def __call__(self, start, goal):
        path, _ = self.finder.find_path(self.grid.node(*start), self.grid.node(*goal), self.grid)
        return [(node.x, node.y) for node in path] or None


def _planner():
    """``planning.plan`` if it takes query start and goal cells, else None."""
    try:
        parameters = inspect.signature(planning.plan).parameters
    except (TypeError, ValueError):
        return None
    if "start" not in parameters or "goal" not in parameters:
        return None
    return planning.plan


def methods_for(grid: GridMap) -> dict:
    """Name -> callable ``(start, goal) -> points or None`` (None: no path returned)."""
    pf = PathfindingAStar(grid)
    grid_graph(grid.blocked)  # build the caches outside the timing
    visibility_graph(grid.blocked)

    def grid_optimum(start, goal):
        result = planning.shortest_grid_path(grid, start=start, goal=goal)
        return list(result.path) if result.feasible else None

    def coarse(start, goal):
        result = planning.coarse_route(grid, start=start, goal=goal)
        return list(result.waypoints) if result.feasible else None

    def reference(start, goal):
        result = planning.anyangle_reference(grid, start=start, goal=goal)
        return list(result.points) if result.feasible else None

    plan = _planner()
    root = np.random.SeedSequence([SEED, grid.width, grid.height])

    def planned(start, goal):
        (seed,) = root.spawn(1)  # the next child: one independent stream per query, in order
        result = plan(grid, start=start, goal=goal, rng=np.random.default_rng(seed))
        return [tuple(p) for p in np.asarray(result.nodes).tolist()] if result.feasible else None

    out = {"pathfinding A*": pf if pf.available else None, "grid optimum": grid_optimum,
           "coarse route": coarse, "plan": planned if plan is not None else None,
           "any-angle ref.": reference}
    return out


def path_ok(sight: SightMap, points, start, goal, *, limit_model: bool) -> bool:
    """Whether ``points`` runs from start to goal with every segment free (re-checked)."""
    if not points or tuple(points[0]) != tuple(start) or tuple(points[-1]) != tuple(goal):
        return False
    if len(points) == 1:
        return bool(sight.free(points[0], points[0])[0])
    array = np.asarray(points, dtype=float)
    if limit_model:
        doubled = np.rint(2 * array).astype(np.int64)
        return bool(sight.clear(doubled[:-1], doubled[1:]).all())
    cells = array.astype(np.int64)
    return bool((cells == array).all() and sight.free(cells[:-1], cells[1:]).all())


def run_group(jobs, names, plan_every: int = 1) -> dict:
    """Run every method on every ``(grid, queries)`` job; per-method lists of measurements."""
    rows = {name: {"ok": [], "opt": [], "ref": [], "time": [], "speedup": []} for name in names}
    mismatches = 0
    for grid, queries in jobs:
        methods = methods_for(grid)
        sight = SightMap(grid.blocked)
        for k, (start, goal, published) in enumerate(queries):
            times, lengths = {}, {}
            for name in names:
                method = methods[name]
                if method is None or (name == "plan" and k % plan_every):
                    continue
                t0 = time.perf_counter()
                points = method(start, goal)
                times[name] = time.perf_counter() - t0
                ok = path_ok(sight, points, start, goal, limit_model=name == "any-angle ref.")
                lengths[name] = _polyline_length(points) if ok else math.nan
                rows[name]["ok"].append(ok)
            optimum = published if published is not None else lengths["grid optimum"]
            pf = lengths.get("pathfinding A*")
            if pf is not None and not math.isclose(pf, optimum, rel_tol=1e-9, abs_tol=1e-6):
                mismatches += 1
            reference = lengths["any-angle ref."]
            for name, length in lengths.items():
                rows[name]["opt"].append(length / optimum if optimum > 0 else 1.0)
                rows[name]["ref"].append(length / reference if reference > 0 else 1.0)
                rows[name]["time"].append(times[name])
                if "pathfinding A*" in times:
                    rows[name]["speedup"].append(times["pathfinding A*"] / times[name])
    rows["_mismatches"] = mismatches
    return rows


def _stats(values, q: float | None = None) -> str:
    finite = np.asarray([v for v in values if math.isfinite(v)])
    if finite.size == 0:
        return "-"
    if q is None:
        return f"{finite.max():.3f}"
    return f"{np.percentile(finite, q):.3f}"


COLUMNS = ("maps", "method", "queries", "success", "/opt med", "/opt p95", "/opt worst",
           "/ref med", "/ref worst", "ms med", "vs pf")


def table_rows(group: str, rows: dict, names) -> list[tuple[str, ...]]:
    out = []
    for name in names:
        r = rows[name]
        if not r["ok"]:
            out.append((group, name, "-", "missing", *("-",) * 7))
            continue
        n = len(r["ok"])
        success = f"{100 * sum(r['ok']) / n:.1f}%"
        speed = f"{np.median(r['speedup']):.2f}x" if r["speedup"] else "-"
        out.append((group, name, str(n), success, _stats(r["opt"], 50), _stats(r["opt"], 95),
                    _stats(r["opt"]), _stats(r["ref"], 50), _stats(r["ref"]),
                    f"{1e3 * np.median(r['time']):.2f}", speed))
    return out


def print_table(lines: list[tuple[str, ...]]) -> None:
    """An aligned table that is also a reStructuredText simple table."""
    widths = [max(len(row[k]) for row in [COLUMNS, *lines]) for k in range(len(COLUMNS))]
    rule = "  ".join("=" * w for w in widths)
    print(rule)
    print("  ".join(c.ljust(w) for c, w in zip(COLUMNS, widths, strict=True)).rstrip())
    print(rule)
    for row in lines:
        print("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip())
    print(rule)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a tenth of the scenarios, 20 queries per map")
    parser.add_argument("--queries", type=int, default=None, help="generated queries per other map")
    parser.add_argument("--plan-every", type=int, default=1, metavar="K",
                        help="run plan() on every K-th query only (it is the slow one)")
    args = parser.parse_args([] if argv is None else argv)
    if not (SHARED / SCENARIO).is_file():
        print(f"skipped: the Moving AI data is not at {SHARED} (set CATALAN_MOVINGAI_DIR)")
        return
    began = time.perf_counter()
    count = args.queries if args.queries is not None else (20 if args.quick else 100)
    names = ("pathfinding A*", "grid optimum", "coarse route", "plan", "any-angle ref.")
    scenarios = read_scenarios(SHARED / SCENARIO)
    ost = load_map(SHARED / scenarios[0].map)
    chosen = scenarios[::10] if args.quick else scenarios
    groups = [(f"ost003d, {len(chosen)} .scen", [(ost, [(s.start, s.goal, s.optimal_length)
                                                        for s in chosen])])]
    others = sorted(p for p in SHARED.glob("*.map") if p.name != scenarios[0].map)
    seeds = np.random.SeedSequence(SEED).spawn(len(others))
    jobs = []
    for path, seed in zip(others, seeds, strict=True):
        grid = load_map(path)
        jobs.append((grid, generated_queries(grid, count, np.random.default_rng(seed))))
    groups.append((f"{len(others)} other maps, {count} each", jobs))
    print(f"maps from {SHARED}; other maps: {', '.join(p.stem for p in others)}")
    lines = []
    per_map = []
    for group, group_jobs in groups:
        parts = [run_group([job], names, args.plan_every) for job in group_jobs]
        rows = {name: {key: [v for part in parts for v in part[name][key]]
                       for key in parts[0][name]} for name in names}
        lines += table_rows(group, rows, names)
        mismatches = sum(part["_mismatches"] for part in parts)
        if mismatches:
            print(f"warning: pathfinding's length differs from the optimum on {mismatches} "
                  f"queries of {group}")
        if len(group_jobs) > 1:
            for path, part in zip(others, parts, strict=True):
                per_map += table_rows(path.stem, part, names)
    print("\nlength / 8-connected optimum (/opt), / any-angle reference (/ref); ms per query;")
    print("vs pf: median over queries of pathfinding's time / the method's (> 1: faster)\n")
    print_table(lines)
    print("\nthe other maps one by one (the same runs):\n")
    print_table(per_map)
    print(f"\ntotal {time.perf_counter() - began:.0f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
