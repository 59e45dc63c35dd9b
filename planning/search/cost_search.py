"""Routes for costs beyond length: the backbone's path bent by a waypoint search.

The shortest path hugs obstacle corners; a cost such as ``"clearance"``
(:mod:`planning.search.costs`) prefers to keep away from them. :func:`improve_path` starts from
a free polyline of cells (the backbone's, :func:`planning.anyangle_path`), inserts waypoints so
that no piece is longer than ``piece`` cells (at most ``max_points`` inner points), and
searches integer offsets of every inner point within ``radius`` cells. A candidate scores its
cost when every vertex is a free cell and every segment is free under the ``segment`` model,
else a penalty above every feasible score plus the number of bad segments. The start path is
scored first and the best candidate is kept, so the result is never worse than the start.

Two searches share that objective: ``method="descent"``, a first-improvement descent that moves
one point by one cell at a time (the 8 moves of every point in turn, until a full sweep finds
nothing or the budget is spent); or any optimizer of :data:`planning.OPTIMIZERS`, through the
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

__all__ = ["CostObjective", "improve_path"]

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


def _local_search(objective: CostObjective, budget: int) -> None:
    """First-improvement descent, one point by one cell at a time (module docstring)."""
    current = objective.base.copy()
    value = objective.best_value
    improved = True
    while improved and objective.n_evaluations < budget:
        improved = False
        for i in range(1, len(current) - 1):
            for dx, dy in _MOVES:
                if objective.n_evaluations >= budget:
                    return
                trial = current.copy()
                trial[i] += (dx, dy)
                if np.abs(trial[i] - objective.base[i]).max() > objective.bounds[0, 1] + 0.5:
                    continue
                v = objective.score_points(trial)
                if v < value - 1e-12:
                    current, value, improved = trial, v, True
                    break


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
    objective = CostObjective(grid, start, cost, **neighbourhood)
    objective.score_points(start)
    if objective.dimension and budget > 1:
        objective.score_points(objective.base)
        if method == "descent":
            _local_search(objective, budget)
        else:
            minimize(objective, objective.bounds, method=method, budget=budget - 2, rng=rng,
                     vectorized=True)
    best = objective.best_points
    return best, float(objective.best_value), objective.n_evaluations
