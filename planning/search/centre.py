r"""The exact cell-centre any-angle optimum on large maps: A* inside the ellipse of a known path.

**What is computed.** The *cell-centre any-angle optimum* of :mod:`planning.search.backbone`:
the shortest polyline from the start cell's centre to the goal's whose vertices are free cell
centres and whose segments are free under the ``segment`` model (no blocked cell's closed
square is met). It is the shortest path of the *visibility graph* whose vertices are all free
cells and whose edges join every two cells in sight.
:func:`~planning.search.backbone.centre_optimum` builds that graph whole, O(n^2) sight tests
for ``n`` free cells, so it is limited to small maps; :func:`centre_shortest` finds the same
optimum without building the graph.

**Method.** Let ``U`` be the length of a known feasible path (by default the backbone's,
:func:`~planning.search.backbone.anyangle_path`), and ``s``, ``g`` the start and the goal.

1. *Ellipse.* Every point ``P`` of a path of length at most ``U`` satisfies
   ``|s P| + |P g| <= U``: the optimum lies in the ellipse with foci ``s``, ``g`` and major
   axis ``U``.
2. *Lower bounds from grid distances.* Let ``d8(a, b)`` be the 8-connected distance between
   free cells with corner cutting allowed (moves of 1 and sqrt 2 between free 8-neighbours).
   A free segment from ``a`` to ``b`` passes, in each column it spans (each row if it is
   steep), through the closed square of the cell nearest to it, which is therefore free; those
   cells form an 8-connected walk of octile length, at most ``sqrt(4 - 2 sqrt 2) = 1.0824``
   times the segment's length. So ``L_s(v) = max(|s v|, d8(s, v) / 1.0824)`` is a lower bound
   on the any-angle distance from ``s`` to ``v``, and ``L_g(v)`` likewise to ``g``. The walks
   of a path of length at most ``U`` stay within 0.71 of it, so the grid distances are computed
   only over the free cells of the ellipse with major axis ``U + 2``. A cell with
   ``L_s(v) + L_g(v) > U`` is on no path of length at most ``U`` and is dropped; the others
   are the *candidates*.
3. *A\* on the implicit visibility graph* of the candidates with the heuristic ``L_g``
   (consistent, since ``d8(u, g) <= d8(u, v) + d8(v, g)`` and ``d8(u, v) <= 1.0824 |u v|``
   for cells in sight; it dominates the Euclidean one), so a cell is expanded at most once,
   with its exact distance. Expanding ``u`` scans the candidates ``v`` of the smaller ellipse
   with foci ``u`` and ``g`` and major axis ``U - g(u)``; an offer ``g(u) + |u v|`` is tested
   for sight only if it would lower ``g(v)``, keeps ``g(u) + |u v| + L_g(v) <= U``, and is at
   least ``L_s(v)``: an offer below the lower bound cannot come from a cell in sight (it would
   be a shorter path), so that test would fail and is skipped (*lazy* line of sight).

Why it is exact: steps 1 and 2 drop only cells that no path of length at most ``U`` uses, and
step 3 is A* with a consistent heuristic on the visibility graph of the remaining cells,
skipping only tests that would fail. So the answer equals the full visibility graph's shortest
path, up to floating-point rounding (the tests check it against the brute force on random
maps, including maps where the bounds prune).

Not used: a smaller vertex set. The corner-vertex reference of :mod:`planning.search.anyangle`
needs only the cells next to convex obstacle corners, because its vertices may sit on the
corners. Paths through cell centres may bend far from every obstacle: with the start at
``(0, 0)``, one blocked cell ``(20, 0)`` and the goal at ``(100, 1)``, the optimum is
``(0, 0) -> (38, 1) -> (100, 1)``, bending 18 cells from the obstacle, because ``(39, 1)`` is
the first cell of the row out of the start's sight (the example below).

**Cost.** The grid distances are two Dijkstra runs over the ``R`` free cells of the wider
ellipse. A* expands at most the ``E`` candidates, each scanning its smaller ellipse (O(E) per
expansion at worst, less near the goal), and runs a sight test, O(segment length), only for
the offers that pass step 3's checks. :class:`CentreOptimum` reports ``R``, ``E``, the
expansions and the sight tests.

References: P. E. Hart, N. J. Nilsson, B. Raphael, "A formal basis for the heuristic
determination of minimum cost paths", IEEE Transactions on Systems Science and Cybernetics
4(2):100-107, 1968; T. Lozano-Perez, M. A. Wesley, "An algorithm for planning collision-free
paths among polyhedral obstacles", Communications of the ACM 22(10):560-570, 1979 (visibility
graphs); A. Nash, S. Koenig, C. Tovey, "Lazy Theta*", AAAI 2010 (lazy line-of-sight checks).
"""

from __future__ import annotations

import heapq
import math
import numbers
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from planning._checks import brief_repr, check_count
from planning._jit import njit
from planning.errors import PathOptionError, PathOptionTypeError
from planning.maps.grid import GridMap, check_grid, query_cells
from planning.search.backbone import anyangle_path, padded_map, sight_kernel

__all__ = ["CentreOptimum", "centre_shortest"]

Cell = tuple[int, int]
_SLACK = 1e-9  # relative slack on the bound, against rounding in the known path's length
_MARGIN = 2.0  # the grid-distance region's extra major axis (module docstring, step 2)
#: The largest ratio of the octile to the Euclidean length, sqrt(4 - 2 sqrt 2), rounded up.
_OCTILE = math.sqrt(4.0 - 2.0 * math.sqrt(2.0)) * (1.0 + 1e-12)


@dataclass(frozen=True, slots=True)
class CentreOptimum:
    """The outcome of :func:`centre_shortest`.

    Attributes
    ----------
    points : tuple of (int, int)
        The optimum's vertices, cell centres from start to goal (empty when unreachable).
    length : float
        Its Euclidean length (``inf`` when unreachable).
    feasible : bool
    reason : str
        ``"ok"``, or why not.
    upper : float
        The bound ``U`` the search used (the known path's length).
    region : int
        ``R``, the free cells of the wider ellipse, where the grid distances were computed.
    candidates : int
        ``E``, the cells left after the lower-bound pruning.
    expanded : int
        The cells A* expanded.
    sight_tests : int
        The segments tested for sight.
    exact : bool
        False when the search was stopped by ``max_tests`` (then ``feasible`` is False too).
    lower : float
        A proven lower bound on the optimum's length: the length itself when found, the
        bound reached when stopped, ``upper`` when no path is within it (``inf`` when the
        goal is unreachable).

    Examples
    --------
    >>> CentreOptimum(((0, 0), (1, 1)), math.sqrt(2), True, "ok", 1.5, 2, 2, 1, 1).feasible
    True
    """

    points: tuple[Cell, ...]
    length: float
    feasible: bool
    reason: str
    upper: float
    region: int
    candidates: int
    expanded: int
    sight_tests: int
    exact: bool = True
    lower: float = math.inf


@njit(cache=True, nogil=True)
def _row_span(fx, fy, gx, gy, major, y):
    """A range ``(lo, hi)`` of x covering the row ``y`` of the ellipse ``|P F| + |P G| <= major``.

    From the ellipse's quadratic in rotated coordinates, for a slightly larger ellipse (so
    that rounding cannot lose the foci of a flat one) and widened by one cell on each side:
    the caller tests every candidate exactly, so the range only has to cover it. ``lo > hi``
    when the row misses it.
    """
    a = major / 2.0 * (1.0 + 1e-7) + 1e-3
    cx = (fx + gx) / 2.0
    cy = (fy + gy) / 2.0
    dist = math.hypot(gx - fx, gy - fy)
    if dist > 2.0 * a:
        return 1, 0
    b2 = a * a - dist * dist / 4.0
    if dist > 0:
        c = (gx - fx) / dist
        s = (gy - fy) / dist
    else:
        c = 1.0
        s = 0.0
    dy = y - cy
    qa = c * c / (a * a) + s * s / b2
    qb = 2.0 * dy * (c * s / (a * a) - s * c / b2)
    qc = dy * dy * (s * s / (a * a) + c * c / b2) - 1.0
    disc = qb * qb - 4.0 * qa * qc
    if disc < 0.0:
        return 1, 0
    root = math.sqrt(disc)
    lo = cx + (-qb - root) / (2.0 * qa)
    hi = cx + (-qb + root) / (2.0 * qa)
    return math.floor(lo) - 1, math.ceil(hi) + 1


@njit(cache=True, nogil=True)
def _grid_distances(index, cx, cy, x_lo, y_lo, source):
    """8-connected distances from ``source`` over the region's cells, corner cutting allowed.

    ``index[y - y_lo, x - x_lo]`` is a region cell's number (``-1`` outside the region);
    moves join free region cells that are 8-neighbours (cost 1 or sqrt 2), whatever the side
    cells. Dijkstra with a binary heap.
    """
    n = cx.shape[0]
    bh, bw = index.shape
    dist = np.full(n, np.inf)
    done = np.zeros(n, dtype=np.bool_)
    dist[source] = 0.0
    heap = [(0.0, source)]
    root2 = math.sqrt(2.0)
    while len(heap) > 0:
        d, u = heapq.heappop(heap)
        if done[u]:
            continue
        done[u] = True
        for ox in range(-1, 2):
            for oy in range(-1, 2):
                if ox == 0 and oy == 0:
                    continue
                i = cy[u] + oy - y_lo
                j = cx[u] + ox - x_lo
                if i < 0 or j < 0 or i >= bh or j >= bw:
                    continue
                v = index[i, j]
                if v < 0 or done[v]:
                    continue
                nd = d + (1.0 if ox == 0 or oy == 0 else root2)
                if nd < dist[v]:
                    dist[v] = nd
                    heapq.heappush(heap, (nd, v))
    return dist


@njit(cache=True, nogil=True)
def _ellipse_astar(pad, sx, sy, tx, ty, upper, max_tests):
    """A* from ``(sx, sy)`` to ``(tx, ty)`` over the pruned free cells (module docstring).

    Returns ``(xs, ys, found, stopped, region, candidates, expanded, sight_tests, lower)``: the
    path's cells (empty when not found within ``upper``), whether ``max_tests`` stopped the
    search, the counters, and the key of the last expanded cell, a lower bound on the optimum's
    length (keys are expanded in increasing order and the goal's is the optimum's length).
    With ``max_tests > 0`` the search stops, unfinished, before the first expansion once more
    than ``max_tests`` sight tests were made (``found`` False, ``stopped`` True, ``lower`` the
    bound so far).
    """
    height = pad.shape[0] - 2
    width = pad.shape[1] - 2
    wide = upper + _MARGIN  # the region of the grid distances (module docstring, step 2)
    y_lo = max(math.floor(min(sy, ty) - wide / 2.0) - 1, 0)
    y_hi = min(math.ceil(max(sy, ty) + wide / 2.0) + 1, height - 1)
    x_lo = max(math.floor(min(sx, tx) - wide / 2.0) - 1, 0)
    x_hi = min(math.ceil(max(sx, tx) + wide / 2.0) + 1, width - 1)
    bw = x_hi - x_lo + 1
    bh = y_hi - y_lo + 1
    index = np.full((bh, bw), -1, dtype=np.int64)
    n = 0
    for y in range(y_lo, y_hi + 1):
        lo, hi = _row_span(sx, sy, tx, ty, wide, y)
        for x in range(max(lo, x_lo), min(hi, x_hi) + 1):
            if pad[y + 1, x + 1]:
                continue
            if math.hypot(x - sx, y - sy) + math.hypot(x - tx, y - ty) <= wide:
                index[y - y_lo, x - x_lo] = n
                n += 1
    cx = np.empty(n, dtype=np.int64)
    cy = np.empty(n, dtype=np.int64)
    for y in range(bh):
        for x in range(bw):
            k = index[y, x]
            if k >= 0:
                cx[k] = x + x_lo
                cy[k] = y + y_lo
    s = index[sy - y_lo, sx - x_lo]
    t = index[ty - y_lo, tx - x_lo]
    empty = np.empty(0, dtype=np.int64)
    if s < 0 or t < 0:  # the bound is below the straight distance: nothing fits
        return empty, empty, False, False, n, 0, 0, 0, upper
    # lower bounds on the distances from the start and to the goal (step 2)
    from_s = _grid_distances(index, cx, cy, x_lo, y_lo, s)
    to_t = _grid_distances(index, cx, cy, x_lo, y_lo, t)
    low_s = np.empty(n)
    low_t = np.empty(n)
    candidates = 0
    for k in range(n):
        low_s[k] = max(math.hypot(cx[k] - sx, cy[k] - sy), from_s[k] / _OCTILE)
        low_t[k] = max(math.hypot(cx[k] - tx, cy[k] - ty), to_t[k] / _OCTILE)
        if low_s[k] + low_t[k] <= upper:
            candidates += 1
        else:
            index[cy[k] - y_lo, cx[k] - x_lo] = -1  # no path of length <= upper uses it
    if index[sy - y_lo, sx - x_lo] < 0 or index[ty - y_lo, tx - x_lo] < 0:
        return empty, empty, False, False, n, candidates, 0, 0, upper
    g = np.full(n, np.inf)
    parent = np.full(n, -1, dtype=np.int64)
    closed = np.zeros(n, dtype=np.bool_)
    expanded = 0
    tests = 0
    g[s] = 0.0
    parent[s] = s
    heap = [(low_t[s], s)]
    found = False
    lower = 0.0
    while len(heap) > 0:
        key, u = heapq.heappop(heap)
        if closed[u]:
            continue
        if max_tests > 0 and tests > max_tests:
            return empty, empty, False, True, n, candidates, expanded, tests, lower
        lower = key
        closed[u] = True
        expanded += 1
        if u == t:
            found = True
            break
        ux = cx[u]
        uy = cy[u]
        gu = g[u]
        rest = upper - gu
        ry_lo = max(math.floor(min(uy, ty) - rest / 2.0) - 1, y_lo)
        ry_hi = min(math.ceil(max(uy, ty) + rest / 2.0) + 1, y_hi)
        for y in range(ry_lo, ry_hi + 1):
            lo, hi = _row_span(ux, uy, tx, ty, rest, y)
            for x in range(max(lo, x_lo), min(hi, x_hi) + 1):
                v = index[y - y_lo, x - x_lo]
                if v < 0 or closed[v]:
                    continue
                nd = gu + math.hypot(x - ux, y - uy)
                f = nd + low_t[v]
                if nd >= g[v] - 1e-12 or f > upper:
                    continue
                if nd < low_s[v] * (1.0 - 1e-12) - 1e-12:
                    continue  # below the lower bound: u cannot see v (step 3)
                tests += 1
                if not sight_kernel(pad, ux, uy, x, y):
                    continue
                g[v] = nd
                parent[v] = u
                heapq.heappush(heap, (f, v))
    if not found:
        return empty, empty, False, False, n, candidates, expanded, tests, upper
    m = 1
    v = t
    while v != s:
        v = parent[v]
        m += 1
    xs = np.empty(m, dtype=np.int64)
    ys = np.empty(m, dtype=np.int64)
    v = t
    for k in range(m - 1, -1, -1):
        xs[k] = cx[v]
        ys[k] = cy[v]
        v = parent[v]
    return xs, ys, True, False, n, candidates, expanded, tests, g[t]


def centre_shortest(grid: GridMap, *, start: Cell | None = None, goal: Cell | None = None,
                    upper: float | None = None, max_tests: int | None = None) -> CentreOptimum:
    """The exact cell-centre any-angle optimum by A* inside the ellipse of a known path.

    Equivalent to :func:`~planning.search.backbone.centre_optimum` (the shortest polyline of
    free cell centres with free segments), without its map-size limit: module docstring for
    the method, why it is exact, and its cost.

    Parameters
    ----------
    grid : GridMap
    start, goal : tuple of int, optional
        Free cells ``(x, y)``; default the map's own query.
    upper : float, optional
        The length of a known feasible path between them (at least the optimum); default the
        backbone's (:func:`~planning.search.backbone.anyangle_path`). A smaller value than
        the optimum makes the search find nothing, reported as ``feasible=False``.
    max_tests : int, optional
        Stop once more than this many sight tests were made (checked before each expansion, so
        the count may pass it by one expansion's tests; default: no limit). A search stopped so
        returns
        ``exact=False``, no points, and in ``lower`` a proven lower bound on the optimum's
        length (for benchmarks that must bound their time).

    Returns
    -------
    CentreOptimum
        ``feasible=False`` with a reason when the goal is unreachable.

    Raises
    ------
    InvalidCell
        If the start or goal is outside the map or blocked.
    PathOptionError
        If ``upper`` is not a finite length >= 0 or ``max_tests`` not an integer >= 1
        (:class:`~planning.errors.PathOptionTypeError`, also a :class:`TypeError`, for a
        wrong type).

    Examples
    --------
    >>> import numpy as np
    >>> blocked = np.zeros((3, 101), dtype=bool)
    >>> blocked[0, 20] = True  # the module docstring's example, one row up
    >>> res = centre_shortest(GridMap.from_array(blocked), start=(0, 0), goal=(100, 1))
    >>> res.points, round(res.length, 4)
    (((0, 0), (38, 1), (100, 1)), 100.0132)
    """
    check_grid(grid)
    (sx, sy), (tx, ty) = query_cells(grid, start, goal)
    if max_tests is not None:
        max_tests = check_count("max_tests", max_tests, 1, PathOptionError, PathOptionTypeError)
    if upper is not None:
        if isinstance(upper, (bool, np.bool_)) or not isinstance(upper, numbers.Real):
            msg = f"upper must be a real number; got {brief_repr(upper)}"
            raise PathOptionTypeError(msg)
        if not (math.isfinite(upper) and upper >= 0):
            msg = f"upper must be a finite length >= 0; got {brief_repr(upper)}"
            raise PathOptionError(msg)
        upper = float(upper)
    if upper is None:
        known = anyangle_path(grid, start=(sx, sy), goal=(tx, ty))
        if not known.feasible:
            return CentreOptimum((), math.inf, False, known.reason, math.inf, 0, 0, 0, 0)
        upper = known.length
    bound = float(upper) * (1.0 + _SLACK) + _SLACK
    xs, ys, found, stopped, region, n, expanded, tests, lower = _ellipse_astar(
        padded_map(grid.blocked), sx, sy, tx, ty, bound, max_tests or 0)
    if stopped:
        reason = f"stopped after {int(tests)} sight tests (max_tests={int(max_tests)})"
        return CentreOptimum((), math.inf, False, reason, float(upper), int(region), int(n),
                             int(expanded), int(tests), exact=False, lower=float(lower))
    if not found:
        reason = (f"no path from {(sx, sy)} to {(tx, ty)} of length at most {float(upper):g} "
                  f"(the bound)")
        return CentreOptimum((), math.inf, False, reason, float(upper), int(region), int(n),
                             int(expanded), int(tests), lower=float(upper))
    points = tuple(zip(xs.tolist(), ys.tolist(), strict=True))
    length = float(sum(math.dist(a, b) for a, b in pairwise(points)))
    return CentreOptimum(points, length, True, "ok", float(upper), int(region), int(n),
                         int(expanded), int(tests), lower=length)
