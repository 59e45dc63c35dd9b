"""The former networkx implementation of ``shortest_grid_path``, kept as a test oracle.

Loaded by path from the test modules. The 8-connected graph of the free cells (moves 1 and
sqrt 2, a diagonal only when both side cells are free) searched by :func:`networkx.astar_path`
with the Euclidean heuristic.
"""

from __future__ import annotations

import math
from itertools import pairwise

import networkx as nx
import numpy as np


def nx_grid_graph(blocked: np.ndarray) -> nx.Graph:
    """The 8-connected graph of the free cells, nodes ``(x, y)``, edges weighted 1 or sqrt 2."""
    free = ~np.asarray(blocked, dtype=bool)
    h, w = free.shape
    graph = nx.Graph()
    for y in range(h):
        for x in range(w):
            if not free[y, x]:
                continue
            graph.add_node((x, y))
            for dx, dy in ((1, 0), (0, 1), (1, 1), (-1, 1)):
                u, v = x + dx, y + dy
                if not (0 <= u < w and 0 <= v < h and free[v, u]):
                    continue
                if dx and dy and not (free[y, u] and free[v, x]):
                    continue  # no corner cutting
                graph.add_edge((x, y), (u, v), weight=math.sqrt(2.0) if dx and dy else 1.0)
    return graph


def nx_shortest(blocked: np.ndarray, start, goal) -> tuple[list, float]:
    """``(cells, length)`` by networkx A*; ``([], inf)`` when the goal is unreachable."""
    graph = nx_grid_graph(blocked)
    try:
        cells = nx.astar_path(graph, tuple(start), tuple(goal), heuristic=math.dist, weight="weight")
    except nx.NetworkXNoPath:
        return [], math.inf
    return cells, sum(graph.edges[a, b]["weight"] for a, b in pairwise(cells))
