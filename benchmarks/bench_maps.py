"""Map reading and the A* reference path, on a 256 x 256 street map.

Map: ``Berlin_1_256`` from ``$CATALAN_MOVINGAI_DIR`` (default ``../shared/data/movingai``) when
present, else a generated 256 x 256 map of city blocks (fixed seed). Figures are milliseconds
per call, medians of repeats.

- Reading: :meth:`planning.GridMap.from_movingai` against a plain-Python parser of the same
  format (a list of lists of booleans, then one array), both from the file.
- Grid search: :func:`planning.shortest_grid_path` (the 8-connected optimum, its graph cached
  per map), and the same with the graph built on every call (:class:`planning.search.grid_paths.GridGraph`),
  against :func:`scipy.sparse.csgraph.dijkstra` from the start on the same 8-connected graph
  built here independently (outside the timing: the baseline's figure is the search alone),
  after checking that the two lengths agree. Ours stops early when the goal is near, the
  baseline labels the whole map.
"""

from __future__ import annotations

import math
import sys
import tempfile
from itertools import pairwise
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _data import MOVINGAI
from _timing import median_time, report

from planning import GridMap, shortest_grid_path
from planning.search.grid_paths import GridGraph


def _map_file(folder: Path) -> Path:
    path = MOVINGAI / "Berlin_1_256.map"
    if path.is_file():
        return path
    rng = np.random.default_rng(3)
    blocked = np.zeros((256, 256), dtype=bool)
    edges = np.cumsum(rng.integers(6, 14, size=40))
    edges = edges[edges < 254]
    for x0, x1 in pairwise(edges):
        for y0, y1 in pairwise(edges):
            blocked[y0 + 2 : y1, x0 + 2 : x1] = True
    target = folder / "generated_256.map"
    GridMap.from_array(blocked).to_movingai(target)
    return target


def plain_parse(path: Path) -> np.ndarray:
    lines = path.read_text().splitlines()
    height, width = int(lines[1].split()[1]), int(lines[2].split()[1])
    rows = []
    for line in lines[4 : 4 + height]:
        row = []
        for char in line[:width]:
            row.append(char in "@OTW")
        rows.append(row)
    return np.array(rows[::-1], dtype=bool)


def csr_graph(blocked: np.ndarray):  # a scipy.sparse CSR matrix
    from scipy.sparse import coo_matrix

    free = ~blocked
    h, w = free.shape
    index = np.arange(h * w).reshape(h, w)
    rows, cols, weights = [], [], []
    pairs = [
        (free[:, :-1] & free[:, 1:], index[:, :-1], index[:, 1:], 1.0),
        (free[:-1, :] & free[1:, :], index[:-1, :], index[1:, :], 1.0),
    ]
    square = free[:-1, :-1] & free[:-1, 1:] & free[1:, :-1] & free[1:, 1:]
    pairs.append((square, index[:-1, :-1], index[1:, 1:], math.sqrt(2)))
    pairs.append((square, index[:-1, 1:], index[1:, :-1], math.sqrt(2)))
    for mask, a, b, weight in pairs:
        rows += [a[mask], b[mask]]
        cols += [b[mask], a[mask]]
        weights += [np.full(int(mask.sum()), weight)] * 2
    return coo_matrix(
        (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))), shape=(h * w, h * w)
    ).tocsr()


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = _map_file(Path(folder))
        print(f"map: {path.name}")
        grid = GridMap.from_movingai(path)
        assert np.array_equal(plain_parse(path), grid.blocked)
        ours = median_time(lambda: GridMap.from_movingai(path), repeat=7) * 1e3
        base = median_time(lambda: plain_parse(path), repeat=7) * 1e3
        report("read a .map file (ms)", ours, base, unit="ms", higher_is_better=False,
               baseline_name="plain Python")

    from scipy.sparse.csgraph import dijkstra

    graph = csr_graph(grid.blocked)
    source = grid.start[1] * grid.width + grid.start[0]
    target = grid.goal[1] * grid.width + grid.goal[0]
    expected = float(dijkstra(graph, indices=source)[target])
    result = shortest_grid_path(grid)
    assert math.isclose(result.length, expected, rel_tol=1e-9), (result.length, expected)
    print(f"shortest_grid_path length {result.length:.4f} = scipy Dijkstra length {expected:.4f}")

    base = median_time(lambda: dijkstra(graph, indices=source), repeat=7) * 1e3
    ours = median_time(lambda: shortest_grid_path(grid), repeat=7) * 1e3
    report("shortest_grid_path, graph cached (ms)", ours, base, unit="ms",
           higher_is_better=False, baseline_name="scipy Dijkstra")
    ours = median_time(lambda: GridGraph.of(grid.blocked).search(grid.start, grid.goal),
                       repeat=7) * 1e3
    report("shortest_grid_path, graph built per call (ms)", ours, base, unit="ms",
           higher_is_better=False, baseline_name="scipy Dijkstra")


if __name__ == "__main__":
    main()
