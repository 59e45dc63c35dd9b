"""A textbook Theta* written for the benchmark: the any-angle peer of ``bench_movingai``.

Basic Theta* (A. Nash, K. Daniel, S. Koenig, A. Felner, "Theta*: Any-Angle Path Planning on
Grids", AAAI 2007), in plain Python, on the same paths as :mod:`planning.search.backbone`: vertices are
cell centres, the 8 grid moves never cut a corner, and line of sight is the ``segment`` model
(no blocked cell's closed square meets the segment; outside the map is blocked). When a
neighbour ``v`` of the expanded cell ``u`` is in sight of ``u``'s parent, ``v`` is relaxed from
that parent (path 2), else from ``u`` (path 1). Euclidean heuristic, a binary heap, ties broken
by insertion order. Written from the paper's pseudocode; it imports nothing from ``planning``.
"""

from __future__ import annotations

import heapq
import math

__all__ = ["ThetaStar"]

_MOVES = ((1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, 1), (-1, -1), (1, -1))


class ThetaStar:
    """Theta* on one map ``blocked[y][x]`` (nested lists or an array of booleans)."""

    def __init__(self, blocked) -> None:
        self.height = len(blocked)
        self.width = len(blocked[0])
        self.blocked = [[bool(v) for v in row] for row in blocked]

    def _is_blocked(self, x: int, y: int) -> bool:
        return not (0 <= x < self.width and 0 <= y < self.height) or self.blocked[y][x]

    def sight(self, x0: int, y0: int, x1: int, y1: int) -> bool:
        """Whether the segment between the two cell centres meets no blocked closed square."""
        if x0 > x1:
            x0, y0, x1, y1 = x1, y1, x0, y0
        dx, dy = x1 - x0, y1 - y0
        if dx == 0:
            return not any(self._is_blocked(x0, r) for r in range(min(y0, y1), max(y0, y1) + 1))
        for c in range(x0, x1 + 1):  # column strip [c - 1/2, c + 1/2], doubled coordinates
            xa, xb = max(2 * x0, 2 * c - 1), min(2 * x1, 2 * c + 1)
            na = 2 * y0 * dx + (xa - 2 * x0) * dy
            nb = 2 * y0 * dx + (xb - 2 * x0) * dy
            lo, hi = min(na, nb), max(na, nb)
            for r in range(-((dx - lo) // (2 * dx)), (hi + dx) // (2 * dx) + 1):
                if self._is_blocked(c, r):
                    return False
        return True

    def __call__(self, start, goal):
        """The Theta* path from ``start`` to ``goal`` (cells ``(x, y)``), or None."""
        start, goal = tuple(start), tuple(goal)
        g = {start: 0.0}
        parent = {start: start}
        closed = set()
        heap = [(math.dist(start, goal), 0, start)]
        tie = 1
        while heap:
            _, _, u = heapq.heappop(heap)
            if u in closed:
                continue
            if u == goal:
                path = [u]
                while path[-1] != start:
                    path.append(parent[path[-1]])
                return path[::-1]
            closed.add(u)
            ux, uy = u
            for dx, dy in _MOVES:
                v = (ux + dx, uy + dy)
                if v in closed or self._is_blocked(*v):
                    continue
                if dx and dy and (self._is_blocked(ux + dx, uy) or self._is_blocked(ux, uy + dy)):
                    continue
                p = parent[u]
                if self.sight(*p, *v):
                    cand, via = g[p] + math.dist(p, v), p
                else:
                    cand, via = g[u] + math.dist(u, v), u
                if cand < g.get(v, math.inf):
                    g[v] = cand
                    parent[v] = via
                    heapq.heappush(heap, (cand + math.dist(v, goal), tie, v))
                    tie += 1
        return None
