r"""Any-angle routes: the exact any-angle reference length and a coarse route of straight legs.

**The reference** (:func:`anyangle_reference`) is the length of the shortest curve from the
start cell's centre to the goal's that meets no blocked cell, i.e. the infimum of the lengths of
all paths collision-free under the ``segment`` model (:mod:`planning.search.sight`), whatever their
vertices. Every path a planner returns under that model is at least this long, so
``length / reference >= 1`` measures how far a path is from the best any-angle path.

It is computed exactly by a *visibility graph* (Lozano-Perez and Wesley 1979): the shortest
curve among polygonal obstacles is a polyline whose inner vertices are convex corners of the
obstacles, joined by segments that touch but do not enter them. Here the obstacles are the
blocked cells (and the outside of the map); the vertices are the cell corners where exactly one
of the four cells around is blocked, and a segment may run along blocked cells but not enter
their union nor slip between two cells that meet only at a corner (the *clear* model of
:mod:`planning.search.sight`, the limit of free segments). Only edges that are tangent to the
obstacle at both corners can lie on a shortest path (the reduced visibility graph, or tangent
graph), which cuts the edges to about a quarter. The graph over corners is built once per map
(:class:`VisibilityGraph`); a query adds the start and the goal and runs
:func:`scipy.sparse.csgraph.dijkstra`.

Why a visibility graph and not Theta*: Theta* (Nash et al. 2007) returns a feasible any-angle
path but not the shortest one (its paths are often a few percent longer and it is not a lower
bound); the visibility graph gives the exact optimum, so "within 1% of the reference" is a
statement about optimality. Its vertices are cell corners, which a path of cell centres under
the closed-square model can only approach, so the reference is the infimum, not always
attained.

**The coarse route** (:func:`coarse_route`) is the 8-connected optimum of
:mod:`planning.search.grid_paths` pulled taut: starting at the start, repeatedly jump to the farthest later
cell of that path that is in free line of sight (the closed-square ``segment`` model), until the
goal. Its waypoints are cells, every leg is a free straight segment, and it is never longer than
the 8-connected optimum.

References: T. Lozano-Perez, M. A. Wesley, "An algorithm for planning collision-free paths
among polyhedral obstacles", Communications of the ACM 22(10):560-570, 1979; Y.-H. Liu,
S. Arimoto, "Path planning using a tangent graph for mobile robots among polygonal and curved
obstacles", International Journal of Robotics Research 11(4):376-382, 1992; A. Nash, K. Daniel,
S. Koenig, A. Felner, "Theta*: Any-Angle Path Planning on Grids", AAAI 2007.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise
from typing import TYPE_CHECKING

import numpy as np

from planning.maps.grid import GridMap, cached_per_map, query_cells
from planning.search.grid_paths import GridPathResult, grid_graph, walk_back
from planning.search.sight import SightMap

if TYPE_CHECKING:
    from scipy.sparse import csr_matrix

__all__ = [
    "AnyAngleResult",
    "CoarseRoute",
    "VisibilityGraph",
    "anyangle_reference",
    "coarse_route",
    "visibility_graph",
]

Cell = tuple[int, int]
_PAIR_BLOCK = 1 << 18  # corner pairs per vectorised block


@dataclass(frozen=True, slots=True)
class AnyAngleResult:
    """The outcome of :func:`anyangle_reference`.

    Attributes
    ----------
    points : tuple of (float, float)
        The shortest curve's vertices from the start cell to the goal cell: the two cells'
        centres and, between them, cell corners (half-integer points). Empty when unreachable.
    length : float
        Its Euclidean length; ``inf`` when the goal is unreachable.
    feasible : bool
    reason : str
        Empty when feasible, else why not.
    """

    points: tuple[tuple[float, float], ...]
    length: float
    feasible: bool
    reason: str = ""


@dataclass(frozen=True, slots=True)
class CoarseRoute:
    """The outcome of :func:`coarse_route`.

    Attributes
    ----------
    waypoints : tuple of (int, int)
        Cells from start to goal; consecutive ones see each other (a free straight segment).
        Empty when unreachable.
    length : float
        The polyline's Euclidean length (``inf`` when unreachable).
    grid_path : GridPathResult
        The 8-connected optimum it was pulled from.
    feasible : bool
    reason : str
    """

    waypoints: tuple[Cell, ...]
    length: float
    grid_path: GridPathResult
    feasible: bool
    reason: str = ""


class VisibilityGraph:
    """The reduced visibility graph of a map's convex obstacle corners (module docstring).

    Parameters
    ----------
    blocked : ndarray of bool, shape (H, W)
        ``blocked[y, x]``.

    Attributes
    ----------
    corners : ndarray of int, shape (K, 2)
        The convex corners in doubled coordinates ``(2x, 2y)`` (odd numbers).
    matrix : scipy.sparse.csr_matrix, shape (K, K)
        Symmetric, the Euclidean length of each tangent clear corner-to-corner segment.

    Notes
    -----
    Building costs O(K**2) tangency tests and O(m) per clear test of a segment spanning ``m``
    columns, vectorised; a query costs O(K m) for the start's and the goal's sight lines plus
    a Dijkstra run on the graph.

    Examples
    --------
    >>> blocked = np.zeros((3, 3), dtype=bool)
    >>> blocked[1, 1] = True
    >>> vg = VisibilityGraph(blocked)
    >>> len(vg.corners), vg.matrix.nnz // 2  # the square's four corners, its four sides
    (4, 4)
    >>> round(vg.shortest((0, 0), (2, 2)).length, 4)  # 2 sqrt(1/4 + 9/4)
    3.1623
    """

    def __init__(self, blocked: np.ndarray) -> None:
        blocked = np.asarray(blocked, dtype=bool)
        self.blocked = blocked
        self.sight = SightMap(blocked)
        padded = np.pad(blocked, 1, constant_values=True)
        quad = (  # the four cells around corner (x + 1/2, y + 1/2), x = i - 1, y = j - 1
            padded[:-1, :-1], padded[:-1, 1:], padded[1:, :-1], padded[1:, 1:]
        )
        count = sum(q.astype(np.int8) for q in quad)
        js, is_ = np.nonzero(count == 1)
        corners = np.stack([2 * (is_ - 1) + 1, 2 * (js - 1) + 1], axis=1).astype(np.int64)
        # direction from the corner to the centre of its one blocked cell, (+-1, +-1)
        qx = np.where(quad[1][js, is_] | quad[3][js, is_], 1, -1)
        qy = np.where(quad[2][js, is_] | quad[3][js, is_], 1, -1)
        self.corners = corners
        self._sign = (qx * qy).astype(np.int64)
        self.matrix = self._corner_edges()

    def _tangent(self, k: np.ndarray, d: np.ndarray) -> np.ndarray:
        """Whether the line through corner ``k`` with direction ``d`` supports its obstacle."""
        return d[..., 0] * d[..., 1] * self._sign[k] <= 0

    def _corner_edges(self) -> csr_matrix:
        from scipy.sparse import coo_matrix  # deferred, as in grid_paths

        n = len(self.corners)
        rows, cols = [], []
        for i in range(n - 1):  # pairs (i, j > i), tangency first, then sight in blocks
            j = np.arange(i + 1, n)
            d = self.corners[j] - self.corners[i]
            keep = self._tangent(np.full(j.size, i), d) & self._tangent(j, d)
            rows.append(np.full(int(keep.sum()), i))
            cols.append(j[keep])
        u = np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64)
        v = np.concatenate(cols) if cols else np.zeros(0, dtype=np.int64)
        ok = np.zeros(u.size, dtype=bool)
        for lo in range(0, u.size, _PAIR_BLOCK):
            sl = slice(lo, lo + _PAIR_BLOCK)
            ok[sl] = self.sight.clear(self.corners[u[sl]], self.corners[v[sl]])
        u, v = u[ok], v[ok]
        w = np.hypot(*(self.corners[v] - self.corners[u]).T) / 2.0
        both = coo_matrix((np.concatenate([w, w]), (np.concatenate([u, v]), np.concatenate([v, u]))),
                          shape=(n, n))
        return both.tocsr()

    def _sight_from(self, point: np.ndarray, candidates: np.ndarray) -> np.ndarray:
        """The ``candidates`` corners in clear sight of ``point`` (doubled) on a tangent line."""
        d = self.corners[candidates] - point
        keep = candidates[self._tangent(candidates, d)]
        seen = self.sight.clear(point, self.corners[keep])
        return keep[seen]

    def shortest(self, start: Cell, goal: Cell, *, upper: float = math.inf) -> AnyAngleResult:
        """The shortest clear curve between the centres of two free cells (module docstring).

        ``upper``, an upper bound on its length (such as the 8-connected optimum), only
        speeds the search up: corners ``c`` with ``|s - c| + |c - g| > upper`` cannot be on
        the curve and are skipped.
        """
        s = 2 * np.asarray(start, dtype=np.int64)
        g = 2 * np.asarray(goal, dtype=np.int64)
        if bool(self.sight.clear(s, g)[0]):
            points = (tuple(map(float, start)), tuple(map(float, goal)))
            return AnyAngleResult(points, math.dist(start, goal), True, "")
        n = len(self.corners)
        candidates = np.arange(n)
        if math.isfinite(upper):
            through = (np.hypot(*(self.corners - s).T) + np.hypot(*(self.corners - g).T)) / 2.0
            candidates = np.flatnonzero(through <= upper * (1 + 1e-9) + 1e-9)
        from_s, from_g = self._sight_from(s, candidates), self._sight_from(g, candidates)
        ws = np.hypot(*(self.corners[from_s] - s).T) / 2.0
        wg = np.hypot(*(self.corners[from_g] - g).T) / 2.0
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import dijkstra

        base = self.matrix.tocoo()
        rows = [base.row, np.full(from_s.size, n), from_s, np.full(from_g.size, n + 1), from_g]
        cols = [base.col, from_s, np.full(from_s.size, n), from_g, np.full(from_g.size, n + 1)]
        weights = [base.data, ws, ws, wg, wg]
        graph = csr_matrix((np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))),
                           shape=(n + 2, n + 2))
        limit = upper * (1 + 1e-9) + 1e-9 if math.isfinite(upper) else np.inf
        dist, pred = dijkstra(graph, directed=True, indices=n, return_predecessors=True,
                              limit=limit)
        if not np.isfinite(dist[n + 1]):
            reason = f"the goal {tuple(goal)} is not reachable from the start {tuple(start)}"
            return AnyAngleResult((), math.inf, False, reason)
        nodes = walk_back(pred, n + 1, n)
        inner = [tuple((self.corners[k] / 2.0).tolist()) for k in nodes[-2:0:-1]]
        points = (tuple(map(float, start)), *inner, tuple(map(float, goal)))
        return AnyAngleResult(points, float(sum(math.dist(a, b) for a, b in pairwise(points))),
                              True, "")


_graph_of = cached_per_map(VisibilityGraph)


def visibility_graph(blocked: np.ndarray) -> VisibilityGraph:
    """The :class:`VisibilityGraph` of ``blocked[y, x]``, cached for the last few maps seen.

    Examples
    --------
    >>> blocked = np.eye(4, dtype=bool)
    >>> visibility_graph(blocked) is visibility_graph(blocked.copy())
    True
    """
    return _graph_of(blocked)


def anyangle_reference(
    grid: GridMap, *, start: Cell | None = None, goal: Cell | None = None
) -> AnyAngleResult:
    """The length of the shortest any-angle curve from start to goal that meets no blocked cell.

    Equivalent to the infimum of the lengths of all polylines from the start cell's centre to
    the goal's that are free under the ``segment`` collision model (module docstring); so
    ``anyangle_reference(...).length <= `` the length of every path a planner returns, and
    ``<=`` the 8-connected optimum of :func:`~planning.shortest_grid_path`.

    Parameters
    ----------
    grid, start, goal
        The query, as for :func:`~planning.shortest_grid_path` (free cells in any relative
        position; default: the map's own).

    Returns
    -------
    AnyAngleResult
        ``feasible=False`` with a reason when the goal cannot be reached; a bad start or goal
        raises :class:`~planning.errors.InvalidCell`.

    Notes
    -----
    The visibility graph of the map is built once and cached (see
    :class:`VisibilityGraph` for the costs). The 8-connected optimum, found first, bounds the
    search: only corners inside its ellipse around start and goal are tried.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ....
    ... .##.
    ... ....
    ... ''')
    >>> result = anyangle_reference(grid, start=(0, 1), goal=(3, 1))
    >>> result.points  # over the wall's top corners
    ((0.0, 1.0), (0.5, 1.5), (2.5, 1.5), (3.0, 1.0))
    >>> round(result.length, 4)
    3.4142
    """
    source, target = query_cells(grid, start, goal)
    bound = grid_graph(grid.blocked).search(source, target)
    if not bound.feasible:  # the same components: a clear curve exists iff a grid path does
        return AnyAngleResult((), math.inf, False, bound.reason)
    return visibility_graph(grid.blocked).shortest(source, target, upper=bound.length)


def coarse_route(
    grid: GridMap, *, start: Cell | None = None, goal: Cell | None = None
) -> CoarseRoute:
    """The 8-connected optimum pulled taut into straight free legs between cells.

    Equivalent to: walk the path of :func:`~planning.shortest_grid_path`; from the current
    waypoint, the next one is the last cell before the first one not in free sight (the
    closed-square ``segment`` model), until the goal. Every leg is a free segment between cell
    centres and the route is never longer than the 8-connected path.

    Parameters
    ----------
    grid, start, goal
        As for :func:`anyangle_reference`.

    Returns
    -------
    CoarseRoute
        ``feasible=False`` with the reason of the grid search when unreachable (a bad start
        or goal raises :class:`~planning.errors.InvalidCell`, as in the grid search).

    Notes
    -----
    One grid search, then vectorised sight tests from each waypoint over doubling windows of
    the path ahead, up to the first cell out of sight: O(L m) for a path of ``L`` cells and
    segments spanning ``m`` columns.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... .....
    ... .###.
    ... .....
    ... ''')
    >>> route = coarse_route(grid, start=(0, 1), goal=(4, 1))
    >>> route.waypoints, round(route.length, 4), round(route.grid_path.length, 4)
    (((0, 1), (0, 2), (4, 2), (4, 1)), 6.0, 6.0)
    """
    path = grid_graph(grid.blocked).search(*query_cells(grid, start, goal))
    if not path.feasible:
        return CoarseRoute((), math.inf, path, False, path.reason)
    cells = np.asarray(path.path, dtype=np.int64)
    sight = SightMap(grid.blocked)
    last = len(cells) - 1
    at = 0
    chosen = [0]
    while at < last:
        lo, window = at + 1, 16  # look ahead in doubling windows until a cell is out of sight
        while True:
            hi = min(lo + window, last + 1)
            blind = np.flatnonzero(~sight.free(cells[at], cells[lo:hi]))
            if blind.size or hi > last:
                break
            lo, window = hi, 2 * window
        at = lo + int(blind[0]) - 1 if blind.size else last
        chosen.append(at)
    waypoints = tuple(map(tuple, cells[chosen].tolist()))
    length = float(sum(math.dist(a, b) for a, b in pairwise(waypoints)))
    return CoarseRoute(waypoints, length, path, True, "")
