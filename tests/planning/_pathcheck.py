"""An independent re-check of returned paths under the ``segment`` collision model.

Written from the definitions only (it imports nothing from :mod:`planning`): cell ``(x, y)`` is
the closed unit square ``[x - 1/2, x + 1/2] x [y - 1/2, y + 1/2]``, cells outside the map are
blocked, and a polyline is collision-free when no blocked cell's square meets any of its
segments. Exact arithmetic (fractions): for every column strip the segment crosses, the
segment's ``y`` range inside the strip is computed and every row whose band meets that range is
looked at, so a segment spanning ``m`` columns costs O(m + rows touched).

Use :func:`check_path` on every path a planner returns; it raises ``AssertionError`` naming the
first offending segment and cell. Loaded by path or as ``tests.planning._pathcheck``.
"""

from __future__ import annotations

import math
from fractions import Fraction
from itertools import pairwise

HALF = Fraction(1, 2)


def _floor(v: Fraction) -> int:
    return math.floor(v)


def _ceil(v: Fraction) -> int:
    return math.ceil(v)


def touched_cells(p, q) -> list[tuple[int, int]]:
    """The cells ``(x, y)`` whose closed square meets the closed segment ``p``-``q``.

    ``p`` and ``q`` may be integers or fractions. Cells are listed column by column.

    Examples
    --------
    >>> touched_cells((0, 0), (1, 1))  # a diagonal step touches both side cells
    [(0, 0), (0, 1), (1, 0), (1, 1)]
    >>> touched_cells((0, 0), (2, 1))  # it crosses the line y = 1/2 at x = 1
    [(0, 0), (1, 0), (1, 1), (2, 1)]
    """
    (px, py), (qx, qy) = (tuple(Fraction(v) for v in p), tuple(Fraction(v) for v in q))
    if px > qx:
        (px, py), (qx, qy) = (qx, qy), (px, py)
    cells = []
    for x in range(_ceil(px - HALF), _floor(qx + HALF) + 1):
        lo_x, hi_x = max(px, x - HALF), min(qx, x + HALF)  # the segment's part in this strip
        if px == qx:
            ys = (py, qy)
        else:
            slope = (qy - py) / (qx - px)
            ys = (py + (lo_x - px) * slope, py + (hi_x - px) * slope)
        lo_y, hi_y = min(ys), max(ys)
        for y in range(_ceil(lo_y - HALF), _floor(hi_y + HALF) + 1):
            cells.append((x, y))
    return cells


def blocked_cell(blocked, x: int, y: int) -> bool:
    """Whether cell ``(x, y)`` of ``blocked[y][x]`` is blocked; outside the map it is."""
    height, width = len(blocked), len(blocked[0])
    return not (0 <= x < width and 0 <= y < height) or bool(blocked[y][x])


def segment_collision(blocked, p, q) -> tuple[int, int] | None:
    """The first blocked cell the segment ``p``-``q`` touches, or ``None`` if it is free."""
    for x, y in touched_cells(p, q):
        if blocked_cell(blocked, x, y):
            return (x, y)
    return None


def polyline_length(points) -> float:
    """The Euclidean length of the polyline through ``points``."""
    return sum(math.dist(a, b) for a, b in pairwise(points))


def check_path(blocked, points, start=None, goal=None, length: float | None = None) -> None:
    """Assert that the polyline ``points`` is collision-free on ``blocked[y][x]``.

    Optionally also that it runs from ``start`` to ``goal`` and has the stated ``length``
    (relative tolerance 1e-9).
    """
    points = [tuple(p) for p in points]
    assert points, "empty path"
    if start is not None:
        assert points[0] == tuple(start), f"path starts at {points[0]}, not {tuple(start)}"
    if goal is not None:
        assert points[-1] == tuple(goal), f"path ends at {points[-1]}, not {tuple(goal)}"
    for p in points:
        hit = segment_collision(blocked, p, p)
        assert hit is None, f"path vertex {p} touches the blocked cell {hit}"
    for i, (p, q) in enumerate(pairwise(points)):
        hit = segment_collision(blocked, p, q)
        assert hit is None, f"segment {i} from {p} to {q} touches the blocked cell {hit}"
    if length is not None:
        got = polyline_length(points)
        assert math.isclose(got, length, rel_tol=1e-9, abs_tol=1e-9), (
            f"stated length {length} but the polyline is {got}"
        )
