r"""Costs of a polyline on a map: length, clearance, turns, or a user's callable.

- ``"length"``: the Euclidean length :math:`L = \sum_i |p_{i+1} - p_i|`.
- ``"clearance"``: :math:`L + w \int_0^L ds / D(p(s))`, where :math:`D` is the Euclidean
  distance (in cells) from the centre of the cell holding :math:`p(s)` to the centre of the
  nearest blocked cell, cells outside the map counting as blocked
  (:func:`scipy.ndimage.distance_transform_edt` of the map framed by one blocked cell). The
  integral is the midpoint rule with steps of at most 1/4 cell along each segment, the point
  rounded to its cell. A path that keeps away from walls pays less; ``w`` is ``weight``.
- ``"turns"``: the total turning angle :math:`\sum_i |\theta_i|` in radians, :math:`\theta_i`
  the angle between segment ``i`` and segment ``i + 1`` (0 for a straight path).
- a callable ``f(points) -> float`` on the ``(n, 2)`` array of vertices.

:func:`path_cost` evaluates one of them; the distance transform is computed once per map
(cached by the map's contents).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from planning._checks import check_choice, check_real_number
from planning.maps.grid import GridMap, cached_per_map

__all__ = ["COSTS", "check_cost", "clearance_map", "path_cost"]

#: The named costs (module docstring).
COSTS = ("length", "clearance", "turns")

#: The default weight of the clearance integral.
CLEARANCE_WEIGHT = 1.0

_STEP = 0.25


def _distances(blocked: np.ndarray) -> np.ndarray:
    from scipy.ndimage import distance_transform_edt

    framed = np.pad(~np.asarray(blocked, dtype=bool), 1, constant_values=False)
    dist = distance_transform_edt(framed)[1:-1, 1:-1]
    dist.setflags(write=False)
    return dist


_distance_of = cached_per_map(_distances)


def clearance_map(grid: GridMap) -> np.ndarray:
    """``D[y, x]``: the distance from each cell's centre to the nearest blocked cell's (0 if blocked).

    Examples
    --------
    >>> clearance_map(GridMap.from_text("...\\n...\\n...")).tolist()[1]  # the frame is blocked
    [1.0, 2.0, 1.0]
    """
    return _distance_of(grid.blocked)


def check_cost(cost: Any) -> str | Callable[[np.ndarray], float]:
    """``cost`` if it is a name of :data:`COSTS` or a callable, else :class:`PathOptionError`.

    Examples
    --------
    >>> check_cost("turns")
    'turns'
    """
    if callable(cost):
        return cost
    from planning.errors import PathOptionError

    return check_choice("cost", cost, COSTS, PathOptionError)


def path_cost(grid: GridMap, points: Any, cost: Any = "length", *,
              weight: float = CLEARANCE_WEIGHT) -> float:
    """The cost of the polyline ``points`` (cells ``(x, y)``) on ``grid`` (module docstring).

    Examples
    --------
    >>> grid = GridMap.from_text(".....\\n.....\\n.....")
    >>> path_cost(grid, [(0, 1), (4, 1)])  # 4 cells, the middle row: D = 1, 2, 2, 2, 1
    4.0
    >>> round(path_cost(grid, [(0, 1), (4, 1)], "clearance"), 4)  # 4 + (0.5/1 + 3/2 + 0.5/1)
    6.5
    >>> round(path_cost(grid, [(0, 0), (2, 0), (2, 2)], "turns"), 4)  # one right angle
    1.5708
    """
    cost = check_cost(cost)
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    if callable(cost):
        return check_real_number(cost(pts), "the cost")
    seg = np.diff(pts, axis=0)
    lengths = np.hypot(seg[:, 0], seg[:, 1])
    length = float(lengths.sum())
    if cost == "length":
        return length
    if cost == "turns":
        keep = seg[lengths > 0]
        if len(keep) < 2:
            return 0.0
        angles = np.arctan2(keep[:, 1], keep[:, 0])
        turn = np.diff(angles)
        turn = (turn + math.pi) % (2 * math.pi) - math.pi
        return float(np.abs(turn).sum())
    dist = clearance_map(grid)
    total = 0.0
    for (p, d), n_len in zip(zip(pts[:-1], seg, strict=True), lengths, strict=True):
        if n_len == 0:
            continue
        k = max(1, math.ceil(n_len / _STEP))
        t = (np.arange(k) + 0.5) / k
        xs = np.clip(np.floor(p[0] + t * d[0] + 0.5).astype(np.int64), 0, grid.width - 1)
        ys = np.clip(np.floor(p[1] + t * d[1] + 0.5).astype(np.int64), 0, grid.height - 1)
        total += float((n_len / k) * np.sum(1.0 / np.maximum(dist[ys, xs], 1e-9)))
    return length + weight * total
