r"""The any-angle backbone of :func:`planning.plan`: Lazy Theta* and an exact taut pass.

**What a path is.** Its vertices are cell centres (the integer points ``(x, y)`` of free
cells) and every segment is *free* under the ``segment`` collision model of
:mod:`planning.search.sight`: it meets no blocked cell's closed unit square, and cells outside the
map count as blocked. So a diagonal step needs both side cells free (no corner cutting) and a
segment may not even touch a blocked corner. These are exactly the paths a robot whose
position is a cell centre can follow on the grid; the *cell-centre any-angle optimum* is the
shortest of them (:func:`centre_optimum` computes it by brute force on small maps,
:func:`planning.search.centre.centre_shortest` exactly on large ones).

**How it is found** (:func:`anyangle_path`):

1. *Lazy Theta** (Nash, Koenig and Tovey 2010): A* over the 8-connected grid (moves without
   corner cutting) with the Euclidean heuristic, where a cell inherits its parent's parent
   whenever that is in sight, so paths leave the grid's 45-degree directions. Lazy Theta*
   assumes the sight and checks it once when the cell is expanded, one sight test per
   expansion instead of one per edge. It stops when the goal is expanded.
2. *Taut pass*: a dynamic programme over the vertex chain of step 1 in which every inner
   vertex may move to any free cell within ``radius`` cells (Chebyshev) of where it was and
   up to ``skip - 1`` consecutive vertices may be dropped; every segment of a candidate is
   tested for sight. It returns the shortest chain of that class, repeated until the length
   stops falling. The chain of step 1 is in the class, so the pass **never lengthens a
   path**, and every segment it keeps was tested, so it **never collides**.

What is optimal: the result is the shortest path in the neighbourhood class of the Lazy
Theta* path (exact over that class), not a proof of global optimality; the benchmark
``benchmarks/bench_movingai.py`` measures its distance to :func:`centre_optimum` and to the
corner-vertex any-angle bound of :func:`planning.anyangle_reference`, and the tests compare
it with :func:`centre_optimum` on small random maps.

**Cost.** Per map (cached, keyed by the map's contents): the padded map and a pool of the
search's work arrays, O(H W) per search running at once (each search holds its own set, so
threads search one map in parallel: the kernels release the GIL). Per query: Lazy Theta* expands at most every free cell once, each
expansion costing one sight test of O(segment length) and 8 neighbours, with a binary heap,
O(n log n); the work arrays are reused through a generation stamp, so nothing of size
``H W`` is cleared per query. The taut pass costs O(m (2 radius + 1)^4 skip) sight tests for
``m`` vertices. Both loops are compiled with numba (``cache=True``): interpreted, the same code
is much slower (``benchmarks/bench_backbone_jit.py`` measures the ratio).

References: A. Nash, S. Koenig, C. Tovey, "Lazy Theta*: Any-Angle Path Planning and Path
Length Analysis in 3D", AAAI 2010; A. Nash, K. Daniel, S. Koenig, A. Felner, "Theta*:
Any-Angle Path Planning on Grids", AAAI 2007; P. E. Hart, N. J. Nilsson, B. Raphael, "A
formal basis for the heuristic determination of minimum cost paths", IEEE Transactions on
Systems Science and Cybernetics 4(2):100-107, 1968.
"""

from __future__ import annotations

import heapq
import math
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from itertools import pairwise
from typing import Any

import numpy as np

from planning._jit import njit
from planning.maps.grid import GridMap, cached_per_map, check_grid, query_cells

__all__ = ["AnyAnglePath", "anyangle_path", "centre_optimum", "padded_map", "path_free",
           "sight_kernel", "taut_pass"]

Cell = tuple[int, int]
_DX = np.array([1, 0, -1, 0, 1, -1, -1, 1], dtype=np.int64)
_DY = np.array([0, 1, 0, -1, 1, 1, -1, -1], dtype=np.int64)


@dataclass(frozen=True, slots=True)
class AnyAnglePath:
    """The outcome of :func:`anyangle_path`.

    Attributes
    ----------
    points : tuple of (int, int)
        The path's vertices, cell centres from start to goal inclusive (empty when the goal is
        unreachable); consecutive ones see each other under the ``segment`` model.
    length : float
        The Euclidean length of the polyline (``inf`` when unreachable).
    feasible : bool
        Whether a path exists.
    reason : str
        ``"ok"``, or why not.
    expanded : int
        The cells Lazy Theta* expanded (a measure of the work).
    search_length : float
        The length before the taut pass (at least ``length``).

    Examples
    --------
    >>> AnyAnglePath(((0, 0), (3, 4)), 5.0, True, "ok", 2, 5.0).feasible
    True
    """

    points: tuple[Cell, ...]
    length: float
    feasible: bool
    reason: str
    expanded: int
    search_length: float


# -- compiled kernels -----------------------------------------------------------------------


@njit(cache=True, nogil=True)
def sight_kernel(pad: np.ndarray, x0: int, y0: int, x1: int, y1: int) -> bool:
    """Whether the segment between the cell centres is free (``pad[y + 1, x + 1]``, framed).

    The compiled sight test of the searches of this package, on the map framed by
    :func:`padded_map`.

    Exact integer arithmetic in doubled coordinates: in column ``c`` the segment spans the
    x-range ``[max(x0, c - 1/2), min(x1, c + 1/2)]``; the rows whose closed square meets its
    y-range there are ``ceil(y_lo - 1/2) .. floor(y_hi + 1/2)``.
    """
    if x0 > x1:
        x0, y0, x1, y1 = x1, y1, x0, y0
    dx = x1 - x0
    dy = y1 - y0
    if dx == 0:
        lo = min(y0, y1)
        hi = max(y0, y1)
        for r in range(lo, hi + 1):  # noqa: SIM110 - a compiled loop, no generator
            if pad[r + 1, x0 + 1]:
                return False
        return True
    two = 2 * dx
    base = 2 * y0 * dx
    for c in range(x0, x1 + 1):
        xa = max(2 * x0, 2 * c - 1)
        xb = min(2 * x1, 2 * c + 1)
        na = base + (xa - 2 * x0) * dy
        nb = base + (xb - 2 * x0) * dy
        lo = min(na, nb)
        hi = max(na, nb)
        r_lo = -((dx - lo) // two)
        r_hi = (hi + dx) // two
        for r in range(r_lo, r_hi + 1):
            if pad[r + 1, c + 1]:
                return False
    return True


@njit(cache=True, nogil=True)
def _step_ok(pad: np.ndarray, x: int, y: int, dx: int, dy: int) -> bool:
    """Whether the grid move from free cell ``(x, y)`` by ``(dx, dy)`` is legal (no corner cut)."""
    if pad[y + dy + 1, x + dx + 1]:
        return False
    if dx != 0 and dy != 0:
        return not (pad[y + 1, x + dx + 1] or pad[y + dy + 1, x + 1])
    return True


@njit(cache=True, nogil=True)
def _lazy_theta(pad, g, parent, seen, closed, gen, s, t):
    """Lazy Theta* from cell ``s`` to cell ``t`` (flat indices ``y W + x``); returns (found, expanded).

    ``g``, ``parent``, ``seen`` and ``closed`` are flat work arrays of the map (``y W + x``),
    valid for this query where ``seen``/``closed`` equal ``gen``. The eight moves are the
    module's constant arrays ``_DX``, ``_DY`` (numba freezes them into the compiled code).
    """
    width = pad.shape[1] - 2
    dxs = _DX
    dys = _DY
    sx = s % width
    sy = s // width
    tx = t % width
    ty = t // width
    g[s] = 0.0
    parent[s] = s
    seen[s] = gen
    heap = [(math.hypot(tx - sx, ty - sy), s)]
    expanded = 0
    while len(heap) > 0:
        _, u = heapq.heappop(heap)
        if closed[u] == gen:
            continue
        ux = u % width
        uy = u // width
        p = parent[u]
        if p != u and not sight_kernel(pad, p % width, p // width, ux, uy):
            best = np.inf  # set-vertex: the best expanded neighbour becomes the parent
            for k in range(8):
                if _step_ok(pad, ux, uy, dxs[k], dys[k]):
                    v = u + dys[k] * width + dxs[k]
                    if closed[v] == gen:
                        cost = g[v] + (1.0 if k < 4 else math.sqrt(2.0))
                        if cost < best:
                            best = cost
                            parent[u] = v
            g[u] = best
        closed[u] = gen
        expanded += 1
        if u == t:
            return True, expanded
        p = parent[u]
        px = p % width
        py = p // width
        for k in range(8):
            if not _step_ok(pad, ux, uy, dxs[k], dys[k]):
                continue
            vx = ux + dxs[k]
            vy = uy + dys[k]
            v = vy * width + vx
            if closed[v] == gen:
                continue
            cand = g[p] + math.hypot(vx - px, vy - py)
            if seen[v] != gen or cand < g[v] - 1e-12:
                seen[v] = gen
                g[v] = cand
                parent[v] = p
                heapq.heappush(heap, (cand + math.hypot(tx - vx, ty - vy), v))
    return False, expanded


@njit(cache=True, nogil=True)
def _taut(pad, chain, radius, skip):
    """One pass of the layered dynamic programme (module docstring, step 2).

    ``chain`` is an ``(m, 2)`` array of cells; returns the best chain of the class.
    """
    m = chain.shape[0]
    side = 2 * radius + 1
    per = side * side
    height = pad.shape[0] - 2
    width = pad.shape[1] - 2
    cx = np.full((m, per), -1, dtype=np.int64)
    cy = np.full((m, per), -1, dtype=np.int64)
    count = np.zeros(m, dtype=np.int64)
    for i in range(m):
        if i == 0 or i == m - 1:
            cx[i, 0] = chain[i, 0]
            cy[i, 0] = chain[i, 1]
            count[i] = 1
            continue
        n = 0
        cx[i, 0] = chain[i, 0]  # the original vertex first, so ties keep it
        cy[i, 0] = chain[i, 1]
        n = 1
        for ox in range(-radius, radius + 1):
            for oy in range(-radius, radius + 1):
                x = chain[i, 0] + ox
                y = chain[i, 1] + oy
                if (ox == 0 and oy == 0) or x < 0 or y < 0 or x >= width or y >= height:
                    continue
                if pad[y + 1, x + 1]:
                    continue
                cx[i, n] = x
                cy[i, n] = y
                n += 1
        count[i] = n
    dist = np.full((m, per), np.inf)
    back_layer = np.full((m, per), -1, dtype=np.int64)
    back_cand = np.full((m, per), -1, dtype=np.int64)
    dist[0, 0] = 0.0
    for i in range(m - 1):
        for a in range(count[i]):
            d0 = dist[i, a]
            if d0 == np.inf:
                continue
            x0 = cx[i, a]
            y0 = cy[i, a]
            for j in range(i + 1, min(i + skip, m - 1) + 1):
                for b in range(count[j]):
                    x1 = cx[j, b]
                    y1 = cy[j, b]
                    d = d0 + math.hypot(x1 - x0, y1 - y0)
                    if d < dist[j, b] - 1e-12 and sight_kernel(pad, x0, y0, x1, y1):
                        dist[j, b] = d
                        back_layer[j, b] = i
                        back_cand[j, b] = a
    out_x = []
    out_y = []
    i = m - 1
    a = 0
    while i >= 0:
        out_x.append(cx[i, a])
        out_y.append(cy[i, a])
        if i == 0:
            break
        i, a = back_layer[i, a], back_cand[i, a]
    n = len(out_x)
    res = np.empty((n, 2), dtype=np.int64)
    for k in range(n):
        res[k, 0] = out_x[n - 1 - k]
        res[k, 1] = out_y[n - 1 - k]
    return res, dist[m - 1, 0]


@njit(cache=True, nogil=True)
def _chain_free(pad, chain):
    for i in range(chain.shape[0] - 1):
        if not sight_kernel(pad, chain[i, 0], chain[i, 1], chain[i + 1, 0], chain[i + 1, 1]):
            return False
    return True


@njit(cache=True, nogil=True)
def _all_pairs_sight(pad, xs, ys):
    """Sight between every pair of the given cells: the edges ``(i, j, length)``, ``i < j``."""
    n = xs.shape[0]
    rows = []
    cols = []
    lens = []
    for i in range(n):
        for j in range(i + 1, n):
            if sight_kernel(pad, xs[i], ys[i], xs[j], ys[j]):
                rows.append(i)
                cols.append(j)
                lens.append(math.hypot(xs[j] - xs[i], ys[j] - ys[i]))
    return np.array(rows, dtype=np.int64), np.array(cols, dtype=np.int64), np.array(lens)


@njit(cache=True, nogil=True)
def _walk_back_kernel(parent, source, target, limit):
    """The nodes from ``source`` to ``target`` along ``parent`` links; empty if over ``limit``."""
    out = [target]
    node = target
    while node != source:
        node = parent[node]
        out.append(node)
        if len(out) > limit:
            return np.empty(0, dtype=np.int64)
    res = np.empty(len(out), dtype=np.int64)
    for k in range(len(out)):
        res[k] = out[len(out) - 1 - k]
    return res


def _walk_back(parent: np.ndarray, width: int, source: int, target: int) -> list[Cell]:
    """The cells of the search's path; a chain longer than the map is a corrupted parent array.

    (That happened once, when concurrent searches shared one set of work arrays: the walk back
    then ran without end; now it stops at once with an error instead.)
    """
    nodes = _walk_back_kernel(parent, source, target, parent.size)
    if nodes.size == 0:  # pragma: no cover - only a corrupted parent array gets here
        msg = "the search's parent links form a cycle (corrupted work arrays)"
        raise RuntimeError(msg)
    return [(int(v) % width, int(v) // width) for v in nodes]


# -- per-map state ----------------------------------------------------------------------------


class _Work:
    """One search's work arrays (``y W + x``): cost, parent, and the generation stamps."""

    def __init__(self, n: int) -> None:
        self.g = np.zeros(n)
        self.parent = np.zeros(n, dtype=np.int64)
        self.seen = np.zeros(n, dtype=np.int64)
        self.closed = np.zeros(n, dtype=np.int64)
        self.gen = 0


class _Workspace:
    """The padded map (shared, read-only) and a pool of work arrays for one map.

    Each search takes a set of work arrays from the pool for its whole duration (and puts it
    back after), so concurrent searches on one map, e.g. the threads of a :func:`plan_many`
    executor (the kernels release the GIL), never share arrays and run in parallel; the pool
    grows to the number of searches running at once and is reused after.
    """

    def __init__(self, blocked: np.ndarray) -> None:
        self.pad = np.pad(np.asarray(blocked, dtype=np.bool_), 1, constant_values=True)
        self._size = blocked.size
        self._idle: list[_Work] = []
        self._lock = threading.Lock()

    @contextmanager
    def work(self) -> Iterator[_Work]:
        """A set of work arrays used by no other search until the block ends."""
        with self._lock:
            work = self._idle.pop() if self._idle else None
        if work is None:
            work = _Work(self._size)
        try:
            yield work
        finally:
            with self._lock:
                self._idle.append(work)


_workspace = cached_per_map(_Workspace)


def padded_map(blocked: np.ndarray) -> np.ndarray:
    """The map framed by blocked cells, ``pad[y + 1, x + 1]`` (cached per map, read-only use).

    Examples
    --------
    >>> padded_map(np.zeros((1, 2), dtype=bool)).astype(int).tolist()
    [[1, 1, 1, 1], [1, 0, 0, 1], [1, 1, 1, 1]]
    """
    return _workspace(blocked).pad


def _length(points: Any) -> float:
    return float(sum(math.dist(p, q) for p, q in pairwise(points)))


def path_free(grid: GridMap, points: Any) -> bool:
    """Whether every segment of the polyline ``points`` (cells) is free under ``segment``.

    Examples
    --------
    >>> grid = GridMap.from_text("...\\n.#.\\n...")
    >>> path_free(grid, [(0, 0), (2, 2)]), path_free(grid, [(0, 0), (2, 0), (2, 2)])
    (False, True)
    """
    check_grid(grid)
    chain = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    inside = ((chain >= 0) & (chain < (grid.width, grid.height))).all()
    if not inside:
        return False
    return bool(_chain_free(_workspace(grid.blocked).pad, chain))


def taut_pass(grid: GridMap, points: Any, *, radius: int = 2, skip: int = 3,
              max_rounds: int = 8) -> tuple[tuple[Cell, ...], float]:
    """The shortest chain near ``points`` (a free polyline of cells), never longer, never colliding.

    Equivalent to: among all chains that keep the first and last point, replace each inner
    point by a free cell within ``radius`` (Chebyshev) of it or drop it (up to ``skip - 1``
    in a row), and whose segments are all free, take the shortest; repeat from the result
    while it gets shorter (at most ``max_rounds`` times). Module docstring: the cost.

    Parameters
    ----------
    grid : GridMap
    points : sequence of (int, int)
        A polyline of cells whose segments are free (as :func:`anyangle_path` returns).
    radius, skip, max_rounds : int, optional

    Returns
    -------
    (points, length)

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... .....
    ... .....
    ... .....
    ... ''')
    >>> taut_pass(grid, [(0, 0), (1, 2), (4, 0)])  # the detour is dropped
    (((0, 0), (4, 0)), 4.0)
    """
    ws = _workspace(check_grid(grid).blocked)
    chain = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    length = _length(chain.tolist())
    for _ in range(max_rounds):
        if len(chain) <= 2:
            break
        new, new_length = _taut(ws.pad, chain, radius, skip)
        if not new_length < length - 1e-9:
            break
        chain, length = new, _length(new.tolist())
    return tuple(map(tuple, chain.tolist())), length


def anyangle_path(grid: GridMap, *, start: Cell | None = None, goal: Cell | None = None,
                  taut: bool = True, radius: int = 2, skip: int = 3) -> AnyAnglePath:
    """A short any-angle path between cell centres: Lazy Theta*, then :func:`taut_pass`.

    Module docstring: which paths qualify, what is optimal, the cost.

    Parameters
    ----------
    grid : GridMap
    start, goal : tuple of int, optional
        Free cells ``(x, y)`` (y = 0 the bottom row); default the map's own query.
    taut : bool, optional
        Run the taut pass (default True).
    radius, skip : int, optional
        Options of :func:`taut_pass`.

    Returns
    -------
    AnyAnglePath
        ``feasible=False`` with a reason when no 8-connected walk reaches the goal (an outcome,
        not an exception).

    Raises
    ------
    InvalidCell
        If the start or goal is outside the map or blocked.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ..........
    ... ..........
    ... ########..
    ... ..........
    ... ''')
    >>> res = anyangle_path(grid, start=(0, 0), goal=(0, 3))
    >>> res.points, round(res.length, 3)
    (((0, 0), (8, 0), (8, 2), (0, 3)), 18.062)
    >>> anyangle_path(GridMap.from_text("..#..\\n..#.."), start=(0, 0), goal=(4, 1)).reason
    'the goal (4, 1) is not reachable from the start (0, 0)'
    """
    check_grid(grid)
    (sx, sy), (tx, ty) = query_cells(grid, start, goal)
    ws = _workspace(grid.blocked)
    width = grid.width
    with ws.work() as work:
        work.gen += 1
        found, expanded = _lazy_theta(ws.pad, work.g, work.parent, work.seen, work.closed,
                                      work.gen, sy * width + sx, ty * width + tx)
        if not found:
            reason = f"the goal {(tx, ty)} is not reachable from the start {(sx, sy)}"
            return AnyAnglePath((), math.inf, False, reason, int(expanded), math.inf)
        chain = _walk_back(work.parent, width, sy * width + sx, ty * width + tx)
    search_length = _length(chain)
    if taut:
        points, length = taut_pass(grid, chain, radius=radius, skip=skip)
    else:
        points, length = tuple(chain), search_length
    return AnyAnglePath(points, length, True, "ok", int(expanded), search_length)


def _centre_graph(blocked: np.ndarray) -> tuple[np.ndarray, np.ndarray, Any]:
    """The free cells and the CSR visibility graph joining every pair in sight (per map)."""
    from scipy.sparse import coo_matrix

    ys, xs = np.nonzero(~blocked)
    xs, ys = xs.astype(np.int64), ys.astype(np.int64)
    rows, cols, lens = _all_pairs_sight(_workspace(blocked).pad, xs, ys)
    n = xs.size
    return xs, ys, coo_matrix((lens, (rows, cols)), shape=(n, n)).tocsr()


_centre_graph_of = cached_per_map(_centre_graph, maxsize=2)


def centre_optimum(grid: GridMap, *, start: Cell | None = None, goal: Cell | None = None,
                   max_cells: int = 6000) -> AnyAnglePath:
    """The cell-centre any-angle optimum by brute force: Dijkstra on the full visibility graph.

    Equivalent to the shortest polyline whose vertices are free cell centres and whose
    segments are free under the ``segment`` model (module docstring). The graph joins every
    pair of free cells that see each other, so the answer is exact; building it costs O(n^2)
    sight tests for ``n`` free cells (once per map, cached for the last two maps), hence
    ``max_cells``: a reference for tests on small maps, not a planner.
    :func:`planning.search.centre.centre_shortest` finds the same optimum on large maps.

    Raises
    ------
    InvalidCell
        If the start or goal is outside the map or blocked.
    MapTooLarge
        If the map has more than ``max_cells`` free cells.

    Examples
    --------
    >>> grid = GridMap.from_text("...\\n.#.\\n...")
    >>> res = centre_optimum(grid, start=(0, 0), goal=(2, 2))
    >>> res.points, res.length
    (((0, 0), (0, 2), (2, 2)), 4.0)
    """
    from scipy.sparse.csgraph import dijkstra

    from planning.errors import MapTooLarge
    from planning.search.grid_paths import walk_back

    check_grid(grid)
    source, target = query_cells(grid, start, goal)
    n_free = int(grid.blocked.size - np.count_nonzero(grid.blocked))
    if n_free > max_cells:
        msg = (f"centre_optimum compares all pairs of free cells; this map has {n_free}, "
               f"more than max_cells={max_cells}")
        raise MapTooLarge(msg)
    xs, ys, graph = _centre_graph_of(grid.blocked)
    index = np.full(grid.blocked.shape, -1, dtype=np.int64)
    index[ys, xs] = np.arange(xs.size)
    s, t = int(index[source[1], source[0]]), int(index[target[1], target[0]])
    dist, pred = dijkstra(graph, directed=False, indices=s, return_predecessors=True)
    if not np.isfinite(dist[t]):
        reason = f"the goal {target} is not reachable from the start {source}"
        return AnyAnglePath((), math.inf, False, reason, 0, math.inf)
    points = tuple((int(xs[i]), int(ys[i])) for i in reversed(walk_back(pred, t, s)))
    return AnyAnglePath(points, float(dist[t]), True, "ok", 0, float(dist[t]))
