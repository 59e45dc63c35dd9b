"""A cell-by-cell check of polylines under the ``segment`` model, from the definition only.

Cell ``(x, y)`` is the closed square ``[x - 1/2, x + 1/2] x [y - 1/2, y + 1/2]``; cells outside
the map are blocked; a polyline is collision free when no blocked cell's square meets any of its
segments. The test is exact integer geometry (coordinates doubled): a closed segment meets a
closed box iff their bounding boxes overlap and the box's corners are not all strictly on one
side of the segment's line (the separating axis theorem). It imports nothing from
:mod:`planning`. Loaded by path.
"""

from itertools import pairwise


def segment_meets_cell(p, q, cell) -> bool:
    """Whether the closed segment ``p``-``q`` meets the closed square of ``cell``."""
    (px, py), (qx, qy) = (2 * p[0], 2 * p[1]), (2 * q[0], 2 * q[1])
    lo_x, hi_x, lo_y, hi_y = 2 * cell[0] - 1, 2 * cell[0] + 1, 2 * cell[1] - 1, 2 * cell[1] + 1
    if max(px, qx) < lo_x or min(px, qx) > hi_x or max(py, qy) < lo_y or min(py, qy) > hi_y:
        return False
    sides = {(qx - px) * (cy - py) - (qy - py) * (cx - px) > 0
             for cx in (lo_x, hi_x) for cy in (lo_y, hi_y)
             if (qx - px) * (cy - py) - (qy - py) * (cx - px) != 0}
    corners_on_line = any((qx - px) * (cy - py) == (qy - py) * (cx - px)
                          for cx in (lo_x, hi_x) for cy in (lo_y, hi_y))
    return corners_on_line or len(sides) == 2


def polyline_free(blocked, nodes) -> bool:
    """Whether the polyline through ``nodes`` (cells) meets no blocked or outside cell.

    ``blocked[y][x]`` is truthy for a blocked cell.
    """
    height, width = len(blocked), len(blocked[0])
    if len(nodes) == 1:
        x, y = nodes[0]
        return 0 <= x < width and 0 <= y < height and not blocked[y][x]
    for p, q in pairwise(nodes):
        for x in range(min(p[0], q[0]) - 1, max(p[0], q[0]) + 2):
            for y in range(min(p[1], q[1]) - 1, max(p[1], q[1]) + 2):
                if not segment_meets_cell(p, q, (x, y)):
                    continue
                if not (0 <= x < width and 0 <= y < height) or blocked[y][x]:
                    return False
    return True
