"""Any-angle planning on Moving AI maps: success, length and CPU time per query, against peers.

Queries: every problem of ``ost003d-random-1.scen`` (1000, the file's top-left origin
converted; ``--quick``: every tenth) and, on each other shared map (``../shared/data/movingai``,
or ``$CATALAN_MOVINGAI_DIR``), ``--queries`` generated solvable queries (default 100,
``--quick`` 20; start uniform over the free cells, goal uniform over the other cells of the
start's 8-connected component; seeded by ``SeedSequence(2026).spawn``).

Methods, all on the same queries in the same process:

- ``pathfinding A*``: python-pathfinding's ``AStarFinder`` (octile heuristic, no corner
  cutting), its grid built once per map outside the timing (it is reset by the finder); the
  baseline of the time ratios.
- ``Theta*``: a textbook Theta* written for this benchmark (``benchmarks/_thetastar.py``, plain
  Python, the same sight model and moves as ``plan``); the length peer.
- ``pyastar2d``: a compiled (C++) A* from PyPI, 4-connected (its diagonal moves cost 1 and cut
  corners, so they are not paths of this model); a speed peer, its lengths are 4-connected.
- ``plan``: :func:`planning.plan` with its defaults for a query (the any-angle backbone,
  :mod:`planning.search.backbone`).

Every returned path is re-checked (start, goal, every segment free under the ``segment`` model
by :class:`planning.search.sight.SightMap`). Lengths are divided by the *cell-centre any-angle
optimum* (:func:`planning.centre_shortest`, exact, on every map, outside the timing; on the maps
of at most 6000 free cells it is checked against the brute force
:func:`planning.centre_optimum`, and the largest difference is printed) and by Theta*'s length
on the same query. A second table gives the optimum's own cost per query: its CPU time and the
cells, expansions and sight tests of :class:`planning.CentreOptimum` (medians and maxima). Times are CPU times (``time.process_time``) per query: each query is run ``--repeat``
times (default 3) with the methods in an order that alternates between repeats and rotates
between queries, and the median of the repeats is kept (Theta*, the slow length peer, runs once
per query unless ``--theta-repeats``); the table shows the median over the
map's queries and the median over queries of pathfinding's time over the method's (above 1:
faster than pathfinding).

``--large`` adds Berlin_1_256 tiled 4 x 4 (1024 x 1024; ``--large-queries``, default 50, every
method but Theta* unless ``--large-theta``, timed as on the other maps) and one end-to-end ``catalan-plan solve`` of a query on it
in a fresh process (wall and CPU time, peak resident memory). Each map's rows are also printed
to stderr as soon as the map is done.

``python benchmarks/bench_movingai.py [--quick] [--queries N] [--repeat R] [--scen-every K]
[--large]``
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
from itertools import pairwise
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _data import MOVINGAI
from _timing import QUICK

import planning
from planning import GridMap, read_scenarios
from planning.search.grid_paths import grid_graph
from planning.search.sight import SightMap

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _thetastar import ThetaStar

SHARED = MOVINGAI
SCENARIO = "ost003d-random-1.scen"
SEED = 2026
CENTRE_MAX = 6000


def generated_queries(grid: GridMap, count: int, rng: np.random.Generator) -> list:
    """``count`` solvable ``(start, goal)`` queries."""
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
            queries.append((tuple(graph.cells[a].tolist()), tuple(graph.cells[b].tolist())))
    return queries


def _length(points) -> float:
    return float(sum(math.dist(a, b) for a, b in pairwise(points)))


def methods_for(grid: GridMap, names) -> dict:
    """Name -> callable ``(start, goal) -> points or None``; missing peers map to None."""
    out: dict = {}
    if "pathfinding A*" in names:
        try:
            from pathfinding.core.diagonal_movement import DiagonalMovement
            from pathfinding.core.grid import Grid
            from pathfinding.finder.a_star import AStarFinder
        except ImportError:
            out["pathfinding A*"] = None
        else:
            pf_grid = Grid(matrix=(~grid.blocked).astype(int).tolist())
            finder = AStarFinder(diagonal_movement=DiagonalMovement.only_when_no_obstacle)

            def pathfinding(start, goal):
                pf_grid.cleanup()
                path, _ = finder.find_path(pf_grid.node(*start), pf_grid.node(*goal), pf_grid)
                return [(node.x, node.y) for node in path] or None

            out["pathfinding A*"] = pathfinding
    if "Theta*" in names:
        out["Theta*"] = ThetaStar(grid.blocked.tolist())
    if "pyastar2d" in names:
        try:
            import pyastar2d
        except ImportError:
            out["pyastar2d"] = None
        else:
            weights = np.where(grid.blocked, np.inf, 1.0).astype(np.float32)

            def compiled(start, goal):
                path = pyastar2d.astar_path(weights, start[::-1], goal[::-1],
                                            allow_diagonal=False)
                return None if path is None else [(int(j), int(i)) for i, j in path]

            out["pyastar2d"] = compiled
    if "plan" in names:
        def planned(start, goal):
            result = planning.plan(grid, start=start, goal=goal)
            return list(result.nodes) if result.feasible else None

        out["plan"] = planned
    return out


def path_ok(sight: SightMap, points, start, goal) -> bool:
    """Whether ``points`` runs from start to goal with every segment free (re-checked)."""
    if not points or tuple(points[0]) != tuple(start) or tuple(points[-1]) != tuple(goal):
        return False
    cells = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    if len(cells) == 1:
        return bool(sight.free(cells[0], cells[0])[0])
    return bool(sight.free(cells[:-1], cells[1:]).all())


def centre_reference(grid: GridMap, start, goal, brute: bool, max_tests: int | None = None
                     ) -> tuple[float, tuple, float]:
    """The cell-centre optimum's length, its counters and CPU time, and (``brute``) the brute
    force's difference from it (nan without); ``max_tests`` as in ``centre_shortest``."""
    t0 = time.process_time()
    best = planning.centre_shortest(grid, start=start, goal=goal, max_tests=max_tests)
    cpu = time.process_time() - t0
    counters = (cpu, best.region, best.candidates, best.expanded, best.sight_tests,
                not best.exact)
    if not best.exact:  # stopped: its proven lower bound (so the ratio is an upper bound)
        return best.lower, counters, math.nan
    diff = math.nan
    if brute:
        diff = abs(planning.centre_optimum(grid, start=start, goal=goal).length - best.length)
    return best.length, counters, diff


def run_map(grid: GridMap, queries, names, repeat: int, theta_repeats: bool = False,
            max_tests: int | None = None) -> dict:
    """Per method: ok flags, lengths over the centre optimum and over Theta*, times, ratios.

    The key ``None`` holds the optimum's counters per query and its largest difference from
    the brute force.
    """
    methods = methods_for(grid, names)
    live = [n for n in names if methods.get(n) is not None]
    sight = SightMap(grid.blocked)
    free = int(grid.blocked.size - np.count_nonzero(grid.blocked))
    brute = free <= CENTRE_MAX
    planning.plan(grid, start=queries[0][0], goal=queries[0][1])  # caches, compilation
    s0 = queries[0][0]
    centre_reference(grid, s0, s0, brute)  # compiles the kernels, builds the brute's cache
    rows = {n: {"ok": [], "centre": [], "theta": [], "time": [], "vs_pf": []} for n in live}
    costs: list[tuple] = []
    diffs: list[float] = []
    for k, (start, goal) in enumerate(queries):
        times = {n: [] for n in live}
        paths = {}
        for r in range(repeat):
            order = live[k % len(live):] + live[:k % len(live)]
            for name in (order if r % 2 == 0 else order[::-1]):
                if r and name == "Theta*" and not theta_repeats:
                    continue
                t0 = time.process_time()
                points = methods[name](start, goal)
                times[name].append(time.process_time() - t0)
                paths[name] = points
        centre, counters, diff = centre_reference(grid, start, goal, brute, max_tests)
        costs.append(counters)
        diffs.append(diff)
        lengths = {}
        for name in live:
            ok = path_ok(sight, paths[name], start, goal)
            lengths[name] = _length(paths[name]) if ok else math.nan
            rows[name]["ok"].append(ok)
            rows[name]["time"].append(float(np.median(times[name])))
        theta = lengths.get("Theta*", math.nan)
        for name in live:
            length = lengths[name]
            rows[name]["centre"].append(_ratio(length, centre))
            rows[name]["theta"].append(_ratio(length, theta))
            if "pathfinding A*" in live:
                rows[name]["vs_pf"].append(float(np.median(times["pathfinding A*"]))
                                           / max(float(np.median(times[name])), 1e-9))
    for name in names:
        rows.setdefault(name, None)
    exact = [d for d in diffs if math.isfinite(d)]  # stopped searches have none
    rows[None] = {"costs": costs, "diff": max(exact) if brute and exact else math.nan}
    return rows


def _ratio(length: float, reference: float) -> float:
    """``length / reference``; 1 when both are 0 (start = goal), nan without a reference."""
    if not math.isfinite(reference):
        return math.nan
    return length / reference if reference > 0 else 1.0


def _q(values, q: float) -> str:
    finite = np.asarray([v for v in values if math.isfinite(v)])
    return "-" if finite.size == 0 else f"{np.percentile(finite, q):.4f}"


COLUMNS = ("map", "size", "method", "queries", "solved", "/centre med", "/centre max",
           "/Theta* med", "ms med", "vs pf")


def table_rows(label: str, size: str, rows: dict, names) -> list[tuple[str, ...]]:
    out = []
    for name in names:
        r = rows.get(name)
        if r is None:
            out.append((label, size, name, "-", "not installed", *("-",) * 5))
            continue
        n = len(r["ok"])
        solved = f"{100 * sum(r['ok']) / n:.1f}%"
        speed = f"{np.median(r['vs_pf']):.2f}x" if r["vs_pf"] else "-"
        out.append((label, size, name, str(n), solved, _q(r["centre"], 50), _q(r["centre"], 100),
                    _q(r["theta"], 50), f"{1e3 * np.median(r['time']):.3f}", speed))
    return out


COST_COLUMNS = ("map", "size", "free cells", "ms med", "ms max", "region med", "cells med",
                "expanded med", "tests med", "tests max", "stopped", "vs brute")


def cost_row(label: str, size: str, grid: GridMap, rows: dict) -> tuple[str, ...]:
    """The optimum's cost on one map: CPU time, cells, expansions, sight tests."""
    costs = np.asarray(rows[None]["costs"], dtype=float).reshape(-1, 6)
    diff = rows[None]["diff"]
    free = int(grid.blocked.size - np.count_nonzero(grid.blocked))
    med = np.median(costs, axis=0)
    return (label, size, str(free), f"{1e3 * med[0]:.1f}", f"{1e3 * costs[:, 0].max():.1f}",
            f"{med[1]:.0f}", f"{med[2]:.0f}", f"{med[3]:.0f}", f"{med[4]:.0f}",
            f"{costs[:, 4].max():.0f}", f"{int(costs[:, 5].sum())}",
            "-" if math.isnan(diff) else f"{diff:.1e}")


def print_table(lines: list[tuple[str, ...]], columns: tuple[str, ...] = COLUMNS,
                file=None) -> None:
    """An aligned table that is also a reStructuredText simple table."""
    widths = [max(len(row[k]) for row in [columns, *lines]) for k in range(len(columns))]
    rule = "  ".join("=" * w for w in widths)
    print(rule, file=file)
    print("  ".join(c.ljust(w) for c, w in zip(columns, widths, strict=True)).rstrip(), file=file)
    print(rule, file=file)
    for row in lines:
        print("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip(), file=file)
    print(rule, file=file)
    if file is not None:
        file.flush()


def large_map() -> GridMap:
    """Berlin_1_256 tiled 4 x 4: a 1024 x 1024 city map."""
    base = GridMap.from_movingai(SHARED / "Berlin_1_256.map")
    return GridMap.from_array(np.tile(base.blocked, (4, 4)), name="Berlin_1_256 x 4 x 4")


def solve_command() -> list[str]:
    """The user's command: the ``catalan-plan`` script beside this interpreter, else ``-m``."""
    script = Path(sys.executable).with_name("catalan-plan")
    return [str(script)] if script.is_file() else [sys.executable, "-m", "planning.cli"]


def solve_end_to_end(grid: GridMap, start, goal, runs: int = 1) -> list[tuple[float, ...]]:
    """``runs`` fresh ``catalan-plan solve`` processes of one query: wall s, CPU s, peak RSS MB.

    Measured by ``/usr/bin/time`` (a small process, so the child's peak memory does not include
    a copy of this benchmark's own, as ``RUSAGE_CHILDREN`` of a fork from here would). Each row
    also holds the one-minute load average before the run: wall time on a shared machine is
    CPU time stretched by the other processes. The children may write bytecode (as a user's
    interpreter does), even when this process runs with ``PYTHONDONTWRITEBYTECODE``.
    """
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "large.map"
        grid.to_movingai(path)
        command = [*solve_command(), "solve", str(path), "--start", f"{start[0]},{start[1]}",
                   "--goal", f"{goal[0]},{goal[1]}"]
        for _ in range(runs):
            load = os.getloadavg()[0]
            done = subprocess.run(["/usr/bin/time", "-f", "%e %U %S %M", *command], check=True,
                                  capture_output=True, text=True, env=env)
            wall, user, system, kbytes = (float(v) for v in done.stderr.split()[-4:])
            rows.append((wall, user + system, kbytes / 1024, load))
    return rows


def print_solve(grid: GridMap, rows: list[tuple[float, ...]]) -> None:
    """Each run of :func:`solve_end_to_end`, then the medians."""
    for k, (wall, cpu, rss, load) in enumerate(rows):
        print(f"  run {k + 1}: {wall:.2f} s wall, {cpu:.2f} s CPU, peak RSS {rss:.0f} MB, "
              f"load {load:.1f}")
    wall, cpu, rss, load = (float(np.median(v)) for v in zip(*rows, strict=True))
    print(f"catalan-plan solve, one query on {grid.name} (1024 x 1024), fresh process, median "
          f"of {len(rows)}: {wall:.2f} s wall, {cpu:.2f} s CPU, peak RSS {rss:.0f} MB "
          f"(load average {load:.1f} on {os.cpu_count()} cores)")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a tenth of the scenarios, 20 queries per map")
    parser.add_argument("--queries", type=int, default=None, help="generated queries per other map")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs per query and method")
    parser.add_argument("--scen-every", type=int, default=None, metavar="K",
                        help="every K-th scenario of the .scen file (default 1, --quick 10)")
    parser.add_argument("--large", action="store_true", help="add the 1024 x 1024 map and solve")
    parser.add_argument("--large-queries", type=int, default=50, help="queries on the large map")
    parser.add_argument("--solve-only", action="store_true",
                        help="only the end-to-end solve on the large map")
    parser.add_argument("--solve-runs", type=int, default=5,
                        help="fresh solve processes timed (after one untimed warm-up)")
    parser.add_argument("--centre-max-tests", type=int, default=0, metavar="N",
                        help="stop the optimum's search after N sight tests and use its proven "
                             "lower bound (default 0: no limit)")
    parser.add_argument("--only-large", action="store_true",
                        help="only the 1024 x 1024 map (with --large)")
    parser.add_argument("--no-solve", action="store_true", help="skip the end-to-end solve")
    parser.add_argument("--large-theta", action="store_true",
                        help="run Theta* on the 1024 x 1024 map too (about 20 s per query)")
    parser.add_argument("--theta-repeats", action="store_true",
                        help="time Theta* --repeat times too (default once per query)")
    args = parser.parse_args([] if argv is None else argv)
    if not (SHARED / SCENARIO).is_file():
        print(f"skipped: the Moving AI data is not at {SHARED} (set CATALAN_MOVINGAI_DIR)")
        return
    began = time.process_time()
    if args.solve_only:
        grid = large_map()
        (start, goal), = generated_queries(grid, 1, np.random.default_rng(SEED))
        solve_end_to_end(grid, start, goal)  # a warm numba cache, as a user's second solve
        print_solve(grid, solve_end_to_end(grid, start, goal, args.solve_runs))
        return
    count = args.queries if args.queries is not None else (20 if args.quick else 100)
    if QUICK:  # run_all.py --quick: two scenarios and one query on one other map
        count = 1
    names = ("pathfinding A*", "Theta*", "pyastar2d", "plan")
    scenarios = read_scenarios(SHARED / SCENARIO)
    every = args.scen_every if args.scen_every is not None else (10 if args.quick else 1)
    chosen = scenarios[::every]
    if QUICK:
        chosen = scenarios[:2]
    jobs = [(GridMap.from_movingai(SHARED / scenarios[0].map),
             [(s.start, s.goal) for s in chosen], f"{len(chosen)} .scen")]
    others = sorted(p for p in SHARED.glob("*.map") if p.name != scenarios[0].map)
    if QUICK:
        others = others[:1]
    for path, seed in zip(others, np.random.SeedSequence(SEED).spawn(len(others)), strict=True):
        grid = GridMap.from_movingai(path)
        jobs.append((grid, generated_queries(grid, count, np.random.default_rng(seed)), ""))
    if args.only_large:
        jobs = []
    if args.large:
        grid = large_map()
        jobs.append((grid, generated_queries(grid, args.large_queries,
                                             np.random.default_rng(SEED)), ""))
    lines, cost_lines = [], []
    for grid, queries, note in jobs:
        large = grid.width * grid.height >= 1 << 20
        here = tuple(n for n in names if n != "Theta*" or not large or args.large_theta)
        rows = run_map(grid, queries, here, 1 if QUICK else args.repeat, args.theta_repeats,
                       args.centre_max_tests or None)
        label = grid.name + (f" ({note})" if note else "")
        size = f"{grid.width}x{grid.height}"
        lines += table_rows(label, size, rows, here)
        cost_lines.append(cost_row(label, size, grid, rows))
        print(f"done {label} (load {os.getloadavg()[0]:.1f})", file=sys.stderr)
        print_table(lines[-len(here):], file=sys.stderr)
        print_table(cost_lines[-1:], COST_COLUMNS, file=sys.stderr)
    print(f"maps from {SHARED}; CPU times (process_time) on a shared machine; "
          f"{args.repeat} runs per query, medians")
    print_table(lines)
    print("the cell-centre optimum (planning.centre_shortest) per query: CPU time, cells of the "
          "grid-distance region and candidates, expansions, sight tests; vs brute: the largest "
          "length difference from planning.centre_optimum where it runs")
    print_table(cost_lines, COST_COLUMNS)
    if args.large and not args.no_solve:
        print_solve(grid, solve_end_to_end(grid, *jobs[-1][1][0], args.solve_runs))
    print(f"benchmark CPU time {time.process_time() - began:.0f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
