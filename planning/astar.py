"""8-connected shortest grid paths by A* (networkx): a reference that ignores monotonicity.

The lattice paths of :mod:`planning` only move up and right; an 8-connected path may move in any
direction, so its length bounds every monotone grid walk from below. Moves: the four orthogonal
neighbours (cost 1) and the four diagonal ones (cost sqrt 2), a diagonal move only when both
orthogonal cells it passes between are free (no corner cutting, the convention of the Moving AI
benchmarks, whose published optimal lengths it reproduces).

Reference: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic
Determination of Minimum Cost Paths", IEEE Transactions on Systems Science and Cybernetics
4(2):100-107, 1968.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise

import networkx as nx
import numpy as np

from planning._checks import check_free_cell
from planning.grid import GridMap

__all__ = ["GridPathResult", "shortest_grid_path"]

Cell = tuple[int, int]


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


def grid_graph(blocked: np.ndarray) -> nx.Graph:
    """The 8-connected graph of the free cells, nodes ``(x, y)``, edges weighted 1 or sqrt 2.

    A diagonal edge joins two cells only when both cells beside it are free (no corner cutting).
    Cost: O(H W) time and memory.

    Examples
    --------
    >>> g = grid_graph(np.array([[False, True], [False, False]]))
    >>> sorted(g.edges(data="weight"))
    [((0, 0), (0, 1), 1.0), ((0, 1), (1, 1), 1.0)]
    """
    free = ~np.asarray(blocked, dtype=bool)
    graph = nx.Graph()
    ys, xs = np.nonzero(free)
    graph.add_nodes_from(zip(xs.tolist(), ys.tolist(), strict=True))
    # right, up, up-right, up-left; the other four directions are the same undirected edges
    right = free[:, :-1] & free[:, 1:]
    up = free[:-1, :] & free[1:, :]
    square = free[:-1, :-1] & free[:-1, 1:] & free[1:, :-1] & free[1:, 1:]
    for mask, (dx, dy), weight in (
        (right, (1, 0), 1.0),
        (up, (0, 1), 1.0),
        (square, (1, 1), math.sqrt(2.0)),
    ):
        ys, xs = np.nonzero(mask)
        graph.add_weighted_edges_from(
            ((x, y), (x + dx, y + dy), weight) for x, y in zip(xs.tolist(), ys.tolist(), strict=True)
        )
    ys, xs = np.nonzero(square)  # the up-left diagonal of each free 2 x 2 square
    graph.add_weighted_edges_from(
        ((x + 1, y), (x, y + 1), math.sqrt(2.0)) for x, y in zip(xs.tolist(), ys.tolist(), strict=True)
    )
    return graph


def _cell(grid: GridMap, what: str, cell: Cell | None, default: Cell) -> Cell:
    return default if cell is None else check_free_cell(what, cell, grid.blocked)


def shortest_grid_path(
    grid: GridMap, *, start: Cell | None = None, goal: Cell | None = None
) -> GridPathResult:
    """The shortest 8-connected path without corner cutting, by A* with the Euclidean heuristic.

    Equivalent to :func:`networkx.astar_path` on :func:`grid_graph` with
    ``heuristic=math.dist``. It ignores monotonicity, so its length bounds from below the
    length of every up-right 8-connected path of free cells. The lattice paths of
    :mod:`planning` are scored by their Euclidean polyline length instead, and a step of rise
    ``t`` costs ``sqrt(1 + t**2)``, less than any grid walk for it (2.236 against 1 + sqrt 2 for
    ``t = 2``): for those scores the A* length is a reference, not a strict bound.

    Parameters
    ----------
    grid : GridMap
        The map.
    start, goal : tuple of int, optional
        Override the map's cells; any free cells, in any relative position.

    Returns
    -------
    GridPathResult
        ``feasible=False`` with a reason when the goal cannot be reached (not an exception).

    Raises
    ------
    InvalidCell
        If an overriding start or goal is blocked or outside the map.

    Notes
    -----
    Building the graph costs O(H W); A* then explores at most every free cell,
    O(H W log(H W)).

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
    source = _cell(grid, "start", start, grid.start)
    target = _cell(grid, "goal", goal, grid.goal)
    graph = grid_graph(grid.blocked)
    try:
        cells = nx.astar_path(graph, source, target, heuristic=math.dist, weight="weight")
    except nx.NetworkXNoPath:
        reason = f"the goal {target} is not reachable from the start {source}"
        return GridPathResult((), math.inf, False, reason)
    length = 0.0
    for a, b in pairwise(cells):
        length += graph.edges[a, b]["weight"]
    return GridPathResult(tuple(cells), length, True, "")
