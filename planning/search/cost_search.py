"""Routes for costs beyond length: the backbone's path bent by a waypoint search.

The shortest path hugs obstacle corners; a cost such as ``"clearance"``
(:mod:`planning.search.costs`) prefers to keep away from them. :func:`improve_path` starts from
a free polyline of cells (the backbone's, :func:`planning.anyangle_path`), inserts waypoints so
that no piece is longer than ``piece`` cells (at most ``max_points`` inner points), and
searches integer offsets of every inner point within ``radius`` cells. A candidate scores its
cost when every vertex is a free cell and every segment is free under the ``segment`` model,
else a penalty above every feasible score plus the number of bad segments. The start path is
scored first and the best candidate is kept, so the result is never worse than the start. For
``"clearance"`` the search also runs from :func:`clearance_walk` (the cheapest 8-connected walk
for that cost, pulled taut), and for ``"clearance"`` and ``"turns"`` from :func:`lattice_start`
(the exact cheapest monotone lattice path for the cost, when the query's box is small enough);
the given path gets half the budget, each further start half of what is left (the last all of
it), and the cheapest result is returned: never worse than any of the starts.

Two searches share that objective: ``method="descent"``, a first-improvement descent that moves
a run of one to three consecutive points by one cell (the 8 moves of every run in turn, until
a full sweep finds nothing or the budget is spent); or any optimizer of :data:`planning.OPTIMIZERS`, through the
ask/tell protocol on the box of offsets (vectorised batches). docs/maps.rst reports which one
measured better; :func:`planning.plan` uses that one by default.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from planning.maps.grid import GridMap
from planning.search.backbone import path_free
from planning.search.costs import path_cost

__all__ = ["LATTICE_START_CELLS", "CostObjective", "improve_path", "lattice_start"]

#: The largest ``a (b + 1)**2`` of a query's box for which :func:`lattice_start` runs the exact
#: programmes (the clearance one takes O(a b**3) work): about a 100 x 100 box.
LATTICE_START_CELLS = 2**20

_MOVES = ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1))


def _subdivide(grid: GridMap, points: np.ndarray, piece: float, max_points: int) -> np.ndarray:
    """The polyline with points inserted so that no piece exceeds ``piece`` (rounded cells).

    An inserted point is kept only if the segments from the last kept point to it and from it
    to the next vertex are free, so the result is a free polyline whenever ``points`` is.
    """
    seg = np.diff(points, axis=0)
    lengths = np.hypot(seg[:, 0], seg[:, 1])
    while True:
        counts = np.maximum(1, np.ceil(lengths / piece)).astype(int)
        if counts.sum() - 1 <= max_points or piece > lengths.sum():
            break
        piece *= 1.25
    out = [points[0]]
    for p, q, d, c in zip(points[:-1], points[1:], seg, counts, strict=True):
        for j in range(1, c):
            m = np.rint(p + d * j / c).astype(np.int64)
            if (m != out[-1]).any() and path_free(grid, [out[-1], m, q]):
                out.append(m)
        out.append(q)
    return np.asarray(out, dtype=np.int64)


class CostObjective:
    """``f(X) -> scores`` for a batch of offset vectors of a path's inner points (module docstring).

    Attributes
    ----------
    base : ndarray, shape (n, 2)
        The subdivided path; inner points ``base[1:-1]`` move.
    dimension : int
        ``2 (n - 2)``.
    bounds : ndarray, shape (dimension, 2)
    penalty : float
    best_value : float
    best_points : ndarray or None
    n_evaluations : int
    """

    def __init__(self, grid: GridMap, points: Any, cost: str | Callable, *, radius: int = 3,
                 piece: float = 6.0, max_points: int = 24, weight: float = 1.0) -> None:
        self.grid = grid
        self.cost = cost
        self.weight = weight
        self.base = _subdivide(grid, np.asarray(points, dtype=np.int64).reshape(-1, 2), piece,
                               max_points)
        self.dimension = 2 * (len(self.base) - 2)
        self.bounds = np.tile([-radius - 0.499, radius + 0.499], (self.dimension, 1))
        self.penalty = 1e12
        self.best_value = math.inf
        self.best_points: np.ndarray | None = None
        self.n_evaluations = 0

    def points_of(self, x: np.ndarray) -> np.ndarray:
        pts = self.base.copy()
        if self.dimension:
            pts[1:-1] += np.rint(np.asarray(x, dtype=float)).astype(np.int64).reshape(-1, 2)
        return pts

    def score_points(self, pts: np.ndarray) -> float:
        self.n_evaluations += 1
        inside = ((pts >= 0) & (pts < (self.grid.width, self.grid.height))).all(axis=1)
        if not inside.all():
            value = self.penalty + float(np.count_nonzero(~inside))
        elif not path_free(self.grid, pts):
            bad = sum(not path_free(self.grid, pts[i:i + 2]) for i in range(len(pts) - 1))
            value = self.penalty + float(bad)
        else:
            value = path_cost(self.grid, pts, self.cost, weight=self.weight)
        if value < self.best_value:
            self.best_value = value
            self.best_points = pts
        return value

    def __call__(self, x: np.ndarray) -> np.ndarray:
        x = np.atleast_2d(np.asarray(x, dtype=float))
        return np.array([self.score_points(self.points_of(row)) for row in x])


def _local_search(objective: CostObjective, budget: int, windows: tuple[int, ...] = (1, 2, 3)
                  ) -> None:
    """First-improvement descent: a run of ``w`` consecutive points moved by one cell together.

    For each inner point in turn and each run length ``w`` of ``windows``, the 8 moves of the
    run starting there (module docstring), until a full sweep finds nothing or the budget is
    spent; moving a run bends a stretch of the path at once, which a single point cannot do
    without a kink.
    """
    current = objective.base.copy()
    value = objective.best_value
    limit = objective.bounds[0, 1] + 0.5 if objective.dimension else 0
    inner = len(current) - 2
    improved = True
    while improved and objective.n_evaluations < budget:
        improved = False
        for i in range(1, inner + 1):
            for w in windows:
                if i + w - 1 > inner:
                    break
                for dx, dy in _MOVES:
                    if objective.n_evaluations >= budget:
                        return
                    trial = current.copy()
                    trial[i:i + w] += (dx, dy)
                    if np.abs(trial[i:i + w] - objective.base[i:i + w]).max() > limit:
                        continue
                    v = objective.score_points(trial)
                    if v < value - 1e-12:
                        current, value, improved = trial, v, True
                        break
                if improved:
                    break
            if improved:
                break


def _clearance_graph(blocked: np.ndarray, weight: float) -> Any:
    """The 8-connected grid graph weighted by the clearance cost of each step (per map)."""
    from scipy.sparse import csr_matrix

    from planning.search.grid_paths import grid_graph

    graph = grid_graph(blocked)
    coo = graph.matrix.tocoo()
    dist = _clearance_of(blocked)
    cells = graph.cells
    inv = 1.0 / np.maximum(dist[cells[:, 1], cells[:, 0]], 1e-9)
    # a step's cost: its length times (1 + w * the mean of 1/D at its two ends)
    data = coo.data * (1.0 + weight * 0.5 * (inv[coo.row] + inv[coo.col]))
    return graph, csr_matrix((data, (coo.row, coo.col)), shape=coo.shape)


def _clearance_of(blocked: np.ndarray) -> np.ndarray:
    from planning.maps.grid import GridMap as _Grid
    from planning.search.costs import clearance_map

    return clearance_map(_Grid(blocked))


_weighted_graphs: dict[tuple[int, float], Any] = {}


def clearance_walk(grid: GridMap, start: Any, goal: Any, *, weight: float = 1.0
                   ) -> np.ndarray | None:
    """A free polyline from ``start`` to ``goal`` that keeps away from walls, or None.

    The cheapest 8-connected walk for the clearance cost of each step (its length times
    ``1 + weight`` times the mean inverse distance to the walls at its two ends; Dijkstra),
    pulled taut where that does not raise the ``"clearance"`` cost: from each vertex, the
    next is the furthest later cell of the walk whose straight segment is free and costs no
    more than the walk between them. A second start for :func:`improve_path`: far from the
    shortest path when a wider corridor pays (module docstring).

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... .........
    ... .........
    ... .........
    ... ....#....
    ... .........
    ... ''')
    >>> clearance_walk(grid, (0, 1), (8, 1)).tolist()  # over the block, where the room is
    [[0, 1], [6, 2], [8, 1]]
    """
    from scipy.sparse.csgraph import dijkstra

    from planning.search.grid_paths import walk_back

    key = (id(grid), float(weight))
    cached = _weighted_graphs.get(key)
    if cached is None or cached[0] is not grid:
        cached = (grid, *_clearance_graph(grid.blocked, weight))
        if len(_weighted_graphs) > 4:
            _weighted_graphs.clear()
        _weighted_graphs[key] = cached
    _, graph, matrix = cached
    s = int(graph.index[start[1], start[0]])
    t = int(graph.index[goal[1], goal[0]])
    dist, pred = dijkstra(matrix, indices=s, return_predecessors=True)
    if not np.isfinite(dist[t]):
        return None
    walk = graph.cells[walk_back(pred, t, s)[::-1]]
    out = [walk[0]]
    i = 0
    while i < len(walk) - 1:
        j = i + 1
        while j + 1 < len(walk):
            seg = [walk[i], walk[j + 1]]
            if not path_free(grid, seg) or (
                    path_cost(grid, seg, "clearance", weight=weight)
                    > path_cost(grid, walk[i:j + 2], "clearance", weight=weight) + 1e-9):
                break
            j += 1
        out.append(walk[j])
        i = j
    return np.asarray(out, dtype=np.int64)


def improve_path(grid: GridMap, points: Any, cost: str | Callable, *, method: str = "descent",
                 budget: int = 300, rng: Any = None,
                 **neighbourhood: Any) -> tuple[np.ndarray, float, int]:
    """The best path found near ``points`` for ``cost``: ``(points, cost, evaluations)``.

    Module docstring: the search. ``points`` must be a free polyline of cells; the result
    is a free polyline of cells from the same start to the same goal, of cost at most that of
    ``points``. ``**neighbourhood`` are the keywords of :class:`CostObjective` (``radius``,
    ``piece``, ``max_points``, ``weight``), with its defaults.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... .........
    ... .........
    ... ....#....
    ... .........
    ... .........
    ... ''')
    >>> pts, value, n = improve_path(grid, [(0, 2), (3, 3), (5, 3), (8, 2)], "clearance")
    >>> value < path_cost(grid, [(0, 2), (3, 3), (5, 3), (8, 2)], "clearance")
    True
    """
    from planning.optimizers import minimize

    start = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    starts = [start]
    weight = neighbourhood.get("weight", 1.0)
    if isinstance(cost, str) and cost == "clearance" and len(start) >= 2:
        other = clearance_walk(grid, tuple(start[0]), tuple(start[-1]), weight=weight)
        if other is not None and not np.array_equal(other, start):
            starts.append(other)
    if isinstance(cost, str) and cost in ("clearance", "turns") and len(start) >= 2:
        other = lattice_start(grid, tuple(start[0]), tuple(start[-1]), cost, weight=weight)
        if other is not None and not any(np.array_equal(other, s) for s in starts):
            starts.append(other)
    found: list[tuple[float, np.ndarray]] = []
    used = 0
    for k, first in enumerate(starts):
        left = budget - used if k == len(starts) - 1 else max(1, (budget - used) // 2)
        objective = CostObjective(grid, first, cost, **neighbourhood)
        objective.score_points(first)
        if objective.dimension and left > 1:
            objective.score_points(objective.base)
            if method == "descent":
                _local_search(objective, left)
            else:
                minimize(objective, objective.bounds, method=method, budget=left - 2, rng=rng,
                         vectorized=True)
        used += objective.n_evaluations
        found.append((float(objective.best_value), objective.best_points))
    value, best = min(found, key=lambda item: item[0])
    return best, value, used


def _merge_collinear(points: np.ndarray) -> np.ndarray:
    """``points`` without the vertices where the polyline goes straight on (nor repeats)."""
    keep = [points[0]]
    for k in range(1, len(points) - 1):
        a, b = points[k] - keep[-1], points[k + 1] - points[k]
        if (a == 0).all() or (a[0] * b[1] - a[1] * b[0] == 0 and a @ b > 0):
            continue
        keep.append(points[k])
    if len(points) > 1 and not (points[-1] == keep[-1]).all():
        keep.append(points[-1])
    return np.asarray(keep, dtype=np.int64)


def lattice_start(grid: GridMap, start: Any, goal: Any, cost: str, *, weight: float = 1.0
                  ) -> np.ndarray | None:
    """The exact cheapest monotone lattice path for ``cost``, as a start for the search, or None.

    :func:`planning.optimal_path` with ``cost=`` (the monotone class, the ``segment`` model,
    the cheaper of the two sides), its straight runs merged; None when neither side has a
    path, the path is not free under the search's sight model, or the query's box is over
    :data:`LATTICE_START_CELLS`.

    Examples
    --------
    >>> grid = GridMap.from_text("\\n".join(["............."] * 5))
    >>> lattice_start(grid, (0, 0), (12, 4), "clearance").tolist()
    [[0, 0], [2, 1], [7, 2], [11, 3], [12, 4]]
    """
    from planning.lattice.exact import optimal_path

    a, b = abs(goal[0] - start[0]), abs(goal[1] - start[1])
    if max(a, b) * (min(a, b) + 1) ** 2 > LATTICE_START_CELLS:
        return None
    best, value = None, math.inf
    for side in ("above", "below"):
        found = optimal_path(grid, start=start, goal=goal, path_class="monotone",
                             collision="segment", side=side, cost=cost, weight=weight)
        if not found.feasible:
            continue
        pts = _merge_collinear(np.asarray(found.polyline, dtype=np.int64))
        if len(pts) < 2 or not path_free(grid, pts):
            continue
        v = path_cost(grid, pts, cost, weight=weight)
        if v < value:
            best, value = pts, v
    return best
