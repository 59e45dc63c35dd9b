r"""The exact minimum of the clearance and turns costs over a path family (dynamic programmes).

:func:`planning.optimal_path` minimises the length; with ``cost="clearance"`` or
``cost="turns"`` it calls :func:`cheapest_heights` here, which returns the node heights of a
path of the family minimising that cost exactly, as :func:`planning.search.costs.path_cost` defines it on the
path's polyline (:attr:`PathResult.polyline`, every node kept). Both costs add up over the
polyline's segments (the segments ``P_{x-1} -> P_x``, then the final climb):

- **clearance.** A segment costs its length plus ``weight`` times the midpoint sum of
  :math:`1/D` that :func:`planning.search.costs.path_cost` takes along it, computed in map coordinates with
  the same formula (so the sum is the same numbers, up to the order of additions). The state is
  the node ``(x, y)``, as for the length: O(a b**2) segments, each summed over ``4 |P_x -
  P_{x-1}|`` points, O(a b**3) work in all (compiled with numba on first use,
  :mod:`planning._jit`).
- **turns.** The turn at ``P_x`` is :math:`|\theta_{x+1} - \theta_x|`, :math:`\theta = \arctan s`
  for a climb ``s`` (the final climb is vertical, :math:`\pi/2`; reflections and the swap of
  ``side="below"`` keep the absolute turns), so the state is the node and the last climb
  ``(x, y, s)``. The minimum over the previous climb ``c`` of :math:`F(y_0, c) + |\theta(s) -
  \theta(c)|` is a lower envelope of V-shaped functions of :math:`\theta`, monotone in ``c``:
  one pass upwards and one downwards give it for every ``s`` in O(b), so each column costs
  O(b**2) and the whole programme O(a b**2) time, as for the length, and O(a b**2) memory for
  the back-pointers (checked against the memory limit first).

Ties go to the lowest predecessor (the lowest previous height, then the lowest previous climb),
as in :func:`planning.optimal_path`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from catalan.limits import check_fits
from planning._jit import njit
from planning.search.costs import clearance_map

if TYPE_CHECKING:
    from planning.lattice.frame import Frame
    from planning.maps.grid import GridMap

__all__ = ["ADDITIVE_COSTS", "cheapest_heights"]

#: The costs :func:`cheapest_heights` minimises (``"length"`` is :func:`planning.optimal_path`'s).
ADDITIVE_COSTS = ("clearance", "turns")

_STEP = 0.25  # planning.search.costs' midpoint step


@njit(cache=True, nogil=True)
def _segment_clearance(px, py, qx, qy, dist, weight):  # pragma: no cover - compiled
    """Length + weight * midpoint sum of 1/D from map point p to q (planning.path_cost's rule)."""
    dx = qx - px
    dy = qy - py
    n = math.hypot(dx, dy)
    if n == 0.0:
        return 0.0
    k = max(1, math.ceil(n / _STEP))
    height, width = dist.shape
    total = 0.0
    for i in range(k):
        t = (i + 0.5) / k
        cx = min(max(math.floor(px + t * dx + 0.5), 0), width - 1)
        cy = min(max(math.floor(py + t * dy + 0.5), 0), height - 1)
        total += 1.0 / max(dist[cy, cx], 1e-9)
    return n + weight * ((n / k) * total)


@njit(cache=True, nogil=True)
def _to_map(x, y, place):  # pragma: no cover - compiled
    """Frame (x, y) to map (x, y): ``place`` = (swap, sx, sy, fx, fy) as in Frame.to_map."""
    u, v = (y, x) if place[0] else (x, y)
    return float(place[1] + place[3] * u), float(place[2] + place[4] * v)


@njit(cache=True, nogil=True)
def _clearance_column(x, prev, ok, place, dist, weight, out, back):  # pragma: no cover
    """One column of the clearance programme: ``out[y1]``, ``back[y1]`` from ``prev[y0]``."""
    b1 = prev.size
    out[:] = np.inf
    back[:] = 0
    for y0 in range(b1):
        if not np.isfinite(prev[y0]):
            continue
        px, py = _to_map(x - 1, y0, place)
        for y1 in range(y0, b1):
            if not ok[y0, y1]:
                continue
            qx, qy = _to_map(x, y1, place)
            value = prev[y0] + _segment_clearance(px, py, qx, qy, dist, weight)
            if value < out[y1]:
                out[y1] = value
                back[y1] = y0


@njit(cache=True, nogil=True)
def _turns_column(prev, ok, theta, out, back):  # pragma: no cover - compiled
    """One column of the turns programme over states (y, last climb s) (module docstring).

    ``prev[y0, c]``: the least turn of a path to ``(x - 1, y0)`` whose last climb is ``c``;
    ``out[y1, s]`` the same at column ``x`` (``s = y1 - y0``), ``back[y1, s]`` the best ``c``.
    """
    b1 = prev.shape[0]
    out[:] = np.inf
    back[:] = 0
    up = np.empty(b1)
    up_arg = np.empty(b1, dtype=np.int64)
    down = np.empty(b1)
    down_arg = np.empty(b1, dtype=np.int64)
    for y0 in range(b1):
        top = b1 - 1 - y0  # the largest climb s from y0
        best, arg = np.inf, 0
        for s in range(b1):  # min over c <= s of prev - theta(c), then + theta(s)
            if s <= y0 and prev[y0, s] - theta[s] < best:
                best, arg = prev[y0, s] - theta[s], s
            up[s], up_arg[s] = best + theta[s], arg
        best, arg = np.inf, 0
        for s in range(b1 - 1, -1, -1):  # min over c >= s of prev + theta(c), then - theta(s)
            if s <= y0 and prev[y0, s] + theta[s] <= best:
                best, arg = prev[y0, s] + theta[s], s
            down[s], down_arg[s] = best - theta[s], arg
        for s in range(top + 1):
            y1 = y0 + s
            if not ok[y0, y1]:
                continue
            if down[s] < up[s] or (down[s] == up[s] and down_arg[s] < up_arg[s]):
                value, c = down[s], down_arg[s]
            else:
                value, c = up[s], up_arg[s]
            if value < out[y1, s]:
                out[y1, s] = value
                back[y1, s] = c


def _place(frame: Frame) -> np.ndarray:
    (sx, sy), (gx, gy) = frame.start, frame.goal
    return np.array([frame.side == "below", sx, sy, 1 if gx >= sx else -1,
                     1 if gy >= sy else -1], dtype=np.int64)


def cheapest_heights(frame: Frame, cost: str, allowed: Callable[[int], np.ndarray],
                     final: np.ndarray, grid: GridMap, *, weight: float = 1.0
                     ) -> tuple[list[int] | None, int]:
    """The node heights ``Y_0..Y_a`` of a cheapest path for ``cost`` (``None``: no path).

    ``allowed(x)`` is the ``(b + 1, b + 1)`` table of free segments into column ``x`` (with the
    family's height bound), ``final[y]`` whether the path may end at height ``y`` of the last
    column; ``grid`` is the map (for the clearance distances). The second entry is the first
    column no path reaches (``a + 1``: the goal), meaningful when the first is ``None``.

    Raises
    ------
    catalan.TooLarge
        If the back-pointers of ``cost="turns"`` (``8 a (b + 1)**2`` bytes) are over the
        memory limit (:func:`catalan.set_memory_limit`).

    Examples
    --------
    >>> from planning import GridMap, optimal_path
    >>> from planning.search.costs import path_cost
    >>> grid = GridMap.from_text("\\n".join(["........"] * 3 + ["...##..."] * 3 + ["........"] * 2))
    >>> straight, calm = optimal_path(grid), optimal_path(grid, cost="turns")
    >>> [round(path_cost(grid, p.polyline, "turns"), 4) for p in (straight, calm)]
    [1.8925, 1.1071]
    >>> calm.nodes
    ((0, 0), (1, 2), (2, 4), (3, 6), (4, 7), (5, 7), (6, 7), (7, 7))
    """
    a, b = frame.a, frame.b
    if cost == "turns":
        check_fits(8 * a * (b + 1) ** 2 + 64 * (b + 1) ** 2,
                   f"the turns programme over {a:,} columns of {b + 1:,} x {b + 1:,} states")
        return _turns_heights(frame, allowed, final)
    return _clearance_heights(frame, allowed, final, grid, weight)


def _clearance_heights(frame: Frame, allowed: Callable[[int], np.ndarray], final: np.ndarray,
                       grid: GridMap, weight: float) -> tuple[list[int] | None, int]:
    a, b = frame.a, frame.b
    dist = clearance_map(grid)
    place = _place(frame)
    cost = np.full(b + 1, np.inf)
    cost[0] = 0.0
    back = np.empty((a + 1, b + 1), dtype=np.int64)
    out = np.empty(b + 1)
    for x in range(1, a + 1):
        _clearance_column(x, cost, np.ascontiguousarray(allowed(x)), place, dist, float(weight),
                          out, back[x])
        cost, out = out, cost
        if not np.isfinite(cost).any():
            return None, x
    gx, gy = (float(v) for v in frame.goal)
    end = np.full(b + 1, np.inf)
    for y in np.flatnonzero(final & np.isfinite(cost)):
        px, py = _to_map(a, int(y), place)
        end[y] = cost[y] + _segment_clearance(px, py, gx, gy, dist, float(weight))
    y = int(np.argmin(end))
    if not np.isfinite(end[y]):
        return None, a + 1
    heights = [y]
    for x in range(a, 0, -1):
        y = int(back[x, y])
        heights.append(y)
    return heights[::-1], a + 1


def _turns_heights(frame: Frame, allowed: Callable[[int], np.ndarray], final: np.ndarray
                   ) -> tuple[list[int] | None, int]:
    a, b = frame.a, frame.b
    theta = np.arctan(np.arange(b + 1, dtype=np.float64))
    state = np.full((b + 1, b + 1), np.inf)  # [y, last climb]
    back = np.zeros((a + 1, b + 1, b + 1), dtype=np.int64)
    if a == 0:
        return ([0], 1) if final[0] else (None, 1)
    first = np.asarray(allowed(1))[0]  # no turn before the first segment
    state[np.arange(b + 1)[first], np.arange(b + 1)[first]] = 0.0
    if not first.any():
        return None, 1
    out = np.empty_like(state)
    for x in range(2, a + 1):
        _turns_column(state, np.ascontiguousarray(allowed(x)), theta, out, back[x])
        state, out = out, state
        if not np.isfinite(state).any():
            return None, x
    ys = np.arange(b + 1)
    climb = np.where(ys[:, None] < b, np.abs(math.pi / 2 - theta[None, :]), 0.0)  # final turn
    end = np.where(final[:, None], state + climb, np.inf)
    y, s = (int(v) for v in np.unravel_index(int(np.argmin(end)), end.shape))
    if not np.isfinite(end[y, s]):
        return None, a + 1
    heights = [y]
    for x in range(a, 1, -1):
        y, s = y - s, int(back[x, y, s])
        heights.append(y)
    heights.append(0)
    return heights[::-1], a + 1
