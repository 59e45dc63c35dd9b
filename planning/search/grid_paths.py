"""8-connected shortest grid paths on :mod:`scipy.sparse.csgraph`: a reference that ignores monotonicity.

The lattice paths of :mod:`planning` only move up and right; an 8-connected path may move in any
direction, so its length bounds every monotone grid walk from below. Moves: the four orthogonal
neighbours (cost 1) and the four diagonal ones (cost sqrt 2), a diagonal move only when both
orthogonal cells it passes between are free (no corner cutting, the convention of the Moving AI
benchmarks, whose published optimal lengths it reproduces). This is exactly the rule that a
move is a segment free under the ``segment`` collision model (:mod:`planning.search.sight`): the
closed squares a diagonal step meets are its two end cells and its two side cells.

The graph of the free cells is built with numpy as a CSR matrix (:class:`GridGraph`, cached per
map) and searched by :func:`scipy.sparse.csgraph.dijkstra`: for a query that is short for its map,
first from both ends at once within half a distance guess from the octile distance (exact
whenever the optimum is within the guess), else from the start over the whole map. The module keeps its historical name (it used networkx's A*).

Reference: E. W. Dijkstra, "A note on two problems in connexion with graphs", Numerische
Mathematik 1:269-271, 1959; N. Sturtevant, "Benchmarks for Grid-Based Pathfinding", IEEE
Transactions on Computational Intelligence and AI in Games 4(2):144-148, 2012 (the octile
moves without corner cutting).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from planning.maps.grid import GridMap, cached_per_map, check_grid, query_cells

if TYPE_CHECKING:
    from scipy.sparse import csr_matrix

__all__ = ["GridGraph", "GridPathResult", "grid_graph", "octile_distance", "shortest_grid_path",
           "walk_back"]

Cell = tuple[int, int]
SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True, slots=True)
class GridPathResult:
    """The outcome of :func:`shortest_grid_path`.

    Attributes
    ----------
    path : tuple of (int, int)
        The cells ``(x, y)`` from start to goal inclusive; empty when the goal is unreachable.
    length : float
        The path length (orthogonal moves 1, diagonal moves sqrt 2); ``inf`` when unreachable.
    feasible : bool
        Whether a path exists.
    reason : str
        Empty when feasible, else why not.

    Examples
    --------
    >>> GridPathResult(((0, 0),), 0.0, True, "").feasible
    True
    """

    path: tuple[Cell, ...]
    length: float
    feasible: bool
    reason: str = ""


def octile_distance(a: Cell, b: Cell) -> float:
    """The 8-connected length between two cells on an empty map: ``max + (sqrt 2 - 1) min``.

    Examples
    --------
    >>> round(octile_distance((0, 0), (3, 1)), 4)
    3.4142
    """
    dx, dy = abs(a[0] - b[0]), abs(a[1] - b[1])
    return max(dx, dy) + (SQRT2 - 1.0) * min(dx, dy)


@dataclass(frozen=True, eq=False)
class GridGraph:
    """The 8-connected graph of a map's free cells, as a symmetric scipy CSR matrix.

    Node ``i`` is the cell ``cells[i]`` (free cells in row-major order ``y``, then ``x``);
    ``index[y, x]`` is the node of a free cell and -1 for a blocked one. Edges weigh 1
    (orthogonal) or sqrt 2 (diagonal, both side cells free).

    Attributes
    ----------
    blocked : ndarray of bool, shape (H, W)
    index : ndarray of int, shape (H, W)
    cells : ndarray of int, shape (n, 2)
        ``(x, y)`` per node.
    matrix : scipy.sparse.csr_matrix, shape (n, n)

    Examples
    --------
    >>> g = GridGraph.of(np.array([[False, True], [False, False]]))
    >>> g.matrix.nnz, g.cells.tolist()
    (4, [[0, 0], [0, 1], [1, 1]])
    >>> g.search((0, 0), (1, 1)).path
    ((0, 0), (0, 1), (1, 1))
    """

    blocked: np.ndarray
    index: np.ndarray
    cells: np.ndarray
    matrix: csr_matrix

    @classmethod
    def of(cls, blocked: np.ndarray) -> GridGraph:
        """Build the graph of ``blocked[y, x]``. Cost: O(H W) time and memory (numpy)."""
        blocked = np.asarray(blocked, dtype=bool)
        free = ~blocked
        index = np.full(blocked.shape, -1, dtype=np.int64)
        ys, xs = np.nonzero(free)
        index[ys, xs] = np.arange(ys.size)
        square = free[:-1, :-1] & free[:-1, 1:] & free[1:, :-1] & free[1:, 1:]
        pairs = (  # (mask, first cell's index, second cell's index, weight)
            (free[:, :-1] & free[:, 1:], index[:, :-1], index[:, 1:], 1.0),
            (free[:-1, :] & free[1:, :], index[:-1, :], index[1:, :], 1.0),
            (square, index[:-1, :-1], index[1:, 1:], SQRT2),
            (square, index[:-1, 1:], index[1:, :-1], SQRT2),
        )
        rows, cols, weights = [], [], []
        for mask, a, b, weight in pairs:
            u, v = a[mask], b[mask]
            rows += [u, v]
            cols += [v, u]
            weights.append(np.full(2 * u.size, weight))
        from scipy.sparse import csr_matrix  # deferred (0.2-0.4 s): the backbone needs none

        n = ys.size
        matrix = csr_matrix(
            (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
        )
        cells = np.stack([xs, ys], axis=1)
        for array in (index, cells):
            array.setflags(write=False)
        return cls(blocked, index, cells, matrix)

    def search(self, start: Cell, goal: Cell) -> GridPathResult:
        """The shortest 8-connected path from the free cell ``start`` to the free cell ``goal``.

        Notes
        -----
        First a bidirectional search for a path of length at most ``L = 1.25 octile + 4``:
        one :func:`scipy.sparse.csgraph.dijkstra` call labels the cells within ``L/2 + sqrt 2``
        of the start and of the goal, and the least sum ``d_s(v) + d_t(v)`` over the cells is
        the optimum when it is ``<= L`` (on a shortest path of length ``D <= L``, the last cell
        with ``d_s <= D/2`` has ``d_t <= D/2 + sqrt 2``; no sum is below ``D``). That labels
        two discs of half the radius, about half the cells of one search to the goal; it is
        tried only when the two discs hold fewer than half the free cells (scipy's search
        labels the whole map, so only then does the limit pay). Otherwise, or when the sum
        is larger, one unlimited Dijkstra run from the start settles it. Each costs at most
        O(n log n) for ``n`` free cells; on long queries it is one run of scipy's Dijkstra.
        """
        from scipy.sparse.csgraph import dijkstra

        source = int(self.index[start[1], start[0]])
        target = int(self.index[goal[1], goal[0]])
        bound = 1.25 * octile_distance(start, goal) + 4.0
        nodes = None
        if 4.0 * math.pi * (bound / 2 + SQRT2) ** 2 < len(self.cells):  # discs < half the map
            dist, pred = dijkstra(self.matrix, directed=True, indices=[source, target],
                                  return_predecessors=True, limit=bound / 2 + SQRT2 + 1e-9)
            total = dist[0] + dist[1]
            meet = int(np.argmin(total))
            if total[meet] <= bound:
                nodes = (walk_back(pred[0], meet, source)[::-1]
                         + walk_back(pred[1], meet, target)[1:])
        if nodes is None:
            dist, pred = dijkstra(self.matrix, directed=True, indices=source,
                                  return_predecessors=True)
            if not np.isfinite(dist[target]):
                reason = f"the goal {tuple(goal)} is not reachable from the start {tuple(start)}"
                return GridPathResult((), math.inf, False, reason)
            nodes = walk_back(pred, target, source)[::-1]
        cells = self.cells[nodes]
        steps = np.abs(np.diff(cells, axis=0)).sum(axis=1)
        length = float(np.count_nonzero(steps == 1) + SQRT2 * np.count_nonzero(steps == 2))
        return GridPathResult(tuple(map(tuple, cells.tolist())), length, True, "")


def walk_back(pred: np.ndarray, node: int, root: int) -> list[int]:
    """The nodes from ``node`` back to ``root`` along a Dijkstra predecessor array.

    Examples
    --------
    >>> walk_back(np.array([-9999, 0, 1, 1]), 3, 0)
    [3, 1, 0]
    """
    nodes = [node]
    while nodes[-1] != root:
        nodes.append(int(pred[nodes[-1]]))
    return nodes


_graph_of = cached_per_map(GridGraph.of)


def grid_graph(blocked: np.ndarray) -> GridGraph:
    """The :class:`GridGraph` of ``blocked[y, x]``, cached for the last few maps seen.

    The cache is keyed by the map's contents, so an equal map reuses the graph.

    Examples
    --------
    >>> blocked = np.zeros((2, 3), dtype=bool)
    >>> grid_graph(blocked) is grid_graph(blocked.copy())
    True
    """
    return _graph_of(blocked)


def shortest_grid_path(
    grid: GridMap, *, start: Cell | None = None, goal: Cell | None = None
) -> GridPathResult:
    """The shortest 8-connected path without corner cutting (moves 1 and sqrt 2).

    Equivalent to :func:`networkx.astar_path` on the 8-connected graph of the free cells (the
    tests compare the two), computed by :func:`scipy.sparse.csgraph.dijkstra` on the cached
    :func:`grid_graph`. Among several shortest paths any one may be returned. It ignores
    monotonicity, so its length bounds from below the length of every up-right 8-connected
    path of free cells. The lattice paths of
    :mod:`planning` are scored by their Euclidean polyline length instead, and a step of rise
    ``t`` costs ``sqrt(1 + t**2)``, less than any grid walk for it (2.236 against 1 + sqrt 2 for
    ``t = 2``): for those scores the 8-connected length is a reference, not a strict bound.

    Parameters
    ----------
    grid : GridMap
        The map.
    start, goal : tuple of int, optional
        Free cells, in any relative position (default: the map's default query).

    Returns
    -------
    GridPathResult
        ``feasible=False`` with a reason when the goal cannot be reached (not an exception).

    Raises
    ------
    InvalidCell
        If the start or goal (given or the map's default) is blocked or outside the map.

    Notes
    -----
    Building the graph costs O(H W) (once per map, cached); Dijkstra then explores at most
    every free cell, O(H W log(H W)).

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ...
    ... ##.
    ... ...
    ... ''')
    >>> result = shortest_grid_path(grid)  # no corner cutting past the wall's end at (1, 1)
    >>> result.path, result.length
    (((0, 0), (1, 0), (2, 0), (2, 1), (2, 2)), 4.0)
    >>> round(shortest_grid_path(GridMap.from_array(np.zeros((3, 3)))).length, 4)
    2.8284
    >>> shortest_grid_path(GridMap.from_text("#.\\n.#")).reason
    'the goal (1, 1) is not reachable from the start (0, 0)'
    """
    check_grid(grid)
    source, target = query_cells(grid, start, goal)
    return grid_graph(grid.blocked).search(source, target)
