r"""Few-leg routes: at most four legs, each drawn through the reachable set of its rectangle.

A route of ``legs=N`` legs joins the start to the goal through ``N - 1`` inner waypoints; each
leg is a monotone lattice path of the rectangle spanned by its two ends, in the leg frames of
:mod:`planning.routes.legs` (the minor axis steps one cell per node, the climbs run along the
major axis). Unlike the legs of :mod:`planning.routes.route`, drawn by the paper's sampler with
one alpha and one rotation, whose draws collide as soon as an obstacle stands inside the
rectangle, every leg here is drawn by the **feasibility-preserving sampler** of
:mod:`planning.lattice.reachable` (issue 19): each climb is restricted to the heights that are
collision free *and* still reach the leg's end (the reachable table of the leg's frame), so a
leg goes round the obstacles inside its rectangle and every draw is collision free.

1. **Waypoints.** The candidates are the vertices of the any-angle backbone
   (:func:`planning.search.backbone.anyangle_path`); a leg between two of them is *feasible*
   when the monotone class of its rectangle has a collision-free path under the collision
   model (:func:`leg_feasible`: a forward pass over the rectangle's columns, equal to
   :attr:`ReachableTable.feasible <planning.lattice.reachable.ReachableTable.feasible>`, which
   the tests check). A dynamic programme over the candidates picks ``n`` feasible legs, ``n``
   the largest number up to ``N`` the candidates allow, with the least total chord length.
   When the backbone zigzags more than ``N`` legs allow, the waypoints leave it
   (:func:`greedy_waypoints`): from each waypoint, the next is the end of a feasible leg
   nearest the goal by the 8-connected distance (the ends of all feasible legs from a cell
   come from one forward pass per quadrant, :func:`one_leg_reach`). Neither finds at most
   ``N`` legs: the route is not found (an outcome, ``feasible=False``, with the fewest legs
   the backbone's vertices need in the reason).
2. **Drawing** (:class:`FewLegObjective`). Leg ``i`` has ``K`` knots
   :math:`d_1..d_K \in [-1, 1]` at evenly spaced columns, interpolated linearly; column ``x``
   of a leg of size ``(a, b)`` gets the target height :math:`T_x = x b / a + d(x)\, b` and the
   leg follows the targets through the reachable set
   (:meth:`ReachableTable.follow <planning.lattice.reachable.ReachableTable.follow>`: each
   column takes the allowed height nearest to its target). All knots zero: the feasible leg
   nearest its chord; every feasible leg is the image of some knots. The climbs, padded with
   zeros, are an ordered tree's preorder degrees (:meth:`planning.routes.legs.Leg.to_tree`).
3. **Search.** The swarm (:data:`planning.OPTIMIZERS`, ask/tell, vectorised batches) searches
   every leg's knots; the inner waypoints move by up to ``shift`` cells in x and y, searched
   either by the same swarm (``waypoints="swarm"``: the shifts are coordinates of its vector)
   or by a first-improvement descent (``waypoints="descent"``: after the swarm has tuned the
   knots on half the budget, each inner waypoint in turn tries its 8 neighbours, keeping a
   move that shortens the route). A shifted waypoint on a blocked cell, or one whose legs
   have no feasible path, scores a penalty above every route. docs/maps.rst reports which
   waypoint search measured better; it is the default.

The result is re-checked independently of the tables (:func:`planning.routes.legs.legs_free`,
the free runs of the whole map): a route is reported feasible only when every leg passes.

Cost: the backbone (one Lazy Theta* search), ``O(m^2)`` leg tests of ``O(a b r)`` for ``m``
backbone vertices and legs of ``a`` columns, rises ``r``; then per distinct leg frame one
reachable table, ``O(a b^2)`` (kept for the objective's life, at most ``max_tables``), and per
evaluation ``O(a log b)`` per leg.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from catalan.progress import stage
from planning._jit import njit
from planning.errors import PathOptionError
from planning.lattice.collision import collision_model, swept_extents
from planning.lattice.encodings import Encoding
from planning.lattice.frame import Frame, free_runs
from planning.lattice.objective import OneRun, ScoreBoard, penalty_above
from planning.lattice.reachable import ReachableTable, reachable_table
from planning.maps.grid import GridMap
from planning.routes.legs import Leg, legs_free

__all__ = [
    "MAX_FEW_LEGS",
    "WAYPOINT_SEARCHES",
    "FewLegObjective",
    "FewLegRoute",
    "candidates",
    "few_leg_route",
    "few_leg_waypoints",
    "greedy_waypoints",
    "leg_feasible",
    "leg_frame",
    "leg_sources",
    "one_leg_reach",
]

Cell = tuple[int, int]

#: The most legs of a few-leg route.
MAX_FEW_LEGS = 4

#: The waypoint searches (module docstring, step 3); the first is the default.
WAYPOINT_SEARCHES = ("descent", "swarm")

#: Knots per leg (module docstring, step 2).
KNOTS = 4

_MOVES = ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1))


def leg_frame(grid: GridMap, start: Cell, goal: Cell) -> Frame:
    """The frame of the leg ``start -> goal``: its rectangle, monotone class, minor axis as x.

    ``side="below"`` (rows carry the climbs) when ``|dx| > |dy|``, as
    :class:`planning.routes.legs.Leg` does, so that ``a <= b``.

    Examples
    --------
    >>> frame = leg_frame(GridMap.from_text("....\\n...."), (3, 0), (0, 1))
    >>> frame.side, frame.a, frame.b
    ('below', 1, 3)
    """
    dx, dy = goal[0] - start[0], goal[1] - start[1]
    side = "below" if abs(dx) > abs(dy) else "above"
    return Frame.of(grid, side=side, path_class="monotone", start=start, goal=goal)


@njit(cache=True, nogil=True)
def _forward_reach(up, down, e0, e1, final):  # pragma: no cover - compiled
    """Whether a monotone path of the frame reaches its goal (module docstring, step 1)."""
    cols, rows = up.shape
    a, b = cols - 1, rows - 1
    cur = np.zeros(rows, dtype=np.bool_)
    if up[0, 0] == 0:
        return False
    cur[0] = True
    for x in range(1, a + 1):
        nxt = np.zeros(rows, dtype=np.bool_)
        any_reach = False
        for y0 in range(rows):
            if not cur[y0]:
                continue
            run = up[x - 1, y0]
            for h in range(b - y0 + 1):
                if run <= e0[h]:
                    break
                y1 = y0 + h
                if not nxt[y1] and down[x, y1] > e1[h]:
                    nxt[y1] = True
                    any_reach = True
        if not any_reach:
            return False
        cur = nxt
    for y in range(rows):  # noqa: SIM110 - a compiled loop, no generator
        if cur[y] and final[y]:
            return True
    return False


def leg_feasible(grid: GridMap, start: Cell, goal: Cell, collision: str = "segment") -> bool:
    """Whether the leg ``start -> goal`` has a collision-free monotone path in its rectangle.

    The forward counterpart of the reachable table's backward pass: the heights reachable in
    column ``x`` are those ``y1`` with a free segment from a height reachable in column
    ``x - 1``; then a free final climb. Equal to
    ``reachable_table(leg_frame(grid, start, goal), collision).feasible`` (tested), without
    storing the table; the segment test stops at the first rise whose swept run is blocked
    (the extents grow with the rise), so it costs ``O(a b r)`` for rises up to ``r``.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ....
    ... .##.
    ... ....
    ... ''')
    >>> leg_feasible(grid, (0, 0), (3, 2)), leg_feasible(grid, (1, 0), (2, 2))
    (True, False)
    """
    frame = leg_frame(grid, start, goal)
    rises = np.arange(frame.b + 1)
    e0, e1 = (np.ascontiguousarray(e, dtype=np.int64) for e in swept_extents(rises, collision))
    if (np.diff(e0) < 0).any():  # a model whose swept run shrinks with the rise: no early stop
        return reachable_table(frame, collision).feasible
    final = np.ascontiguousarray(frame.final_free(rises, collision), dtype=np.bool_)
    return bool(_forward_reach(np.ascontiguousarray(frame.up_free),
                               np.ascontiguousarray(frame.down_free), e0, e1, final))


@njit(cache=True, nogil=True)
def _ends_kernel(up, e0, e1, final_climb, strict):  # pragma: no cover - compiled
    """``ok[x, y]``: frame cell ``(x, y)`` is the end of a free leg from ``(0, 0)``.

    The forward pass of :func:`leg_feasible` over a whole quadrant: a node reached in column
    ``x`` ends a leg at every cell of the free run above it (the final climb; with a model
    without one, at every free cell above a reached node), for ends with ``y >= x``
    (``y > x`` when ``strict``): the leg frames' orientation rule.
    """
    cols, rows = up.shape
    ok = np.zeros((cols, rows), dtype=np.bool_)
    cur = np.zeros(rows, dtype=np.bool_)
    if up[0, 0] == 0:
        return ok
    cur[0] = True
    for x in range(cols):
        if x > 0:
            nxt = np.zeros(rows, dtype=np.bool_)
            alive = False
            for y0 in range(rows):
                if not cur[y0]:
                    continue
                run = up[x - 1, y0]
                for h in range(rows - y0):
                    if run <= e0[h]:
                        break
                    y1 = y0 + h
                    lo = y1 - e1[h]  # the run of column x from y1 down by e1[h] cells
                    if not nxt[y1] and lo >= 0 and up[x, lo] > e1[h]:
                        nxt[y1] = True
                        alive = True
            if not alive:
                break
            cur = nxt
        open_run = False
        seen_node = False
        for y in range(rows):
            free = up[x, y] > 0
            if final_climb:
                open_run = free and (cur[y] or open_run)
            else:
                seen_node = seen_node or cur[y]
                open_run = free and seen_node
            if open_run and ((y > x) if strict else (y >= x)):
                ok[x, y] = True
    return ok


def one_leg_reach(grid: GridMap, start: Cell, collision: str = "segment") -> np.ndarray:
    """``reach[y, x]``: the leg ``start -> (x, y)`` has a collision-free path (a map mask).

    The cells ``c`` with ``leg_feasible(grid, start, c, collision)``, all at once: one
    forward pass per quadrant and leg orientation (eight in all) over the rectangle from
    ``start`` to the map's corner, ``O(H W r)``. The start itself is included.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ....
    ... .##.
    ... ....
    ... ''')
    >>> one_leg_reach(grid, (0, 0)).astype(int)[::-1].tolist()  # printed top row first
    [[1, 0, 0, 1], [1, 0, 0, 0], [1, 1, 1, 1]]

    (A leg climbs its major axis only in its last column, so ``(1, 2)`` is not reached: the
    climb would cross ``(1, 1)``.)
    """
    height, width = grid.shape
    sx, sy = start
    reach = np.zeros((height, width), dtype=bool)
    final_climb = collision_model(collision).final_climb
    for fx in (1, -1):
        for fy in (1, -1):
            box = _quadrant(grid.blocked, sx, sy, fx, fy)
            for side in ("above", "below"):
                e0, e1, up = _frame_runs(box, side, collision)
                ok = _ends_kernel(up, e0, e1, final_climb, side == "below")
                u, v = np.nonzero(ok)  # frame (x, y): minor, major
                px, py = (v, u) if side == "below" else (u, v)
                reach[sy + fy * py, sx + fx * px] = True
    reach[sy, sx] = True
    return reach


@njit(cache=True, nogil=True)
def _sources_kernel(up, e0, e1, final_climb, strict):  # pragma: no cover - compiled
    """``ok[x, y]``: a free leg goes from frame cell ``(x, y)`` to the frame's top-right cell.

    The backward pass of the reachable table over a whole quadrant (the goal at ``(A, B)``,
    the box's last cell): heights of column ``A`` whose final climb is free, then column by
    column the heights with a free segment into a reached height. A cell qualifies when it is
    reached and its leg has ``B - y >= A - x`` (``>`` when ``strict``).
    """
    cols, rows = up.shape
    a, b = cols - 1, rows - 1
    ok = np.zeros((cols, rows), dtype=np.bool_)
    cur = np.zeros(rows, dtype=np.bool_)
    for y in range(rows):
        cur[y] = up[a, y] > (b - y) if final_climb else up[a, y] > 0 and up[a, b] > 0
    for x in range(a, -1, -1):
        for y in range(rows):
            if cur[y] and ((b - y > a - x) if strict else (b - y >= a - x)):
                ok[x, y] = True
        if x == 0:
            break
        prev = np.zeros(rows, dtype=np.bool_)
        alive = False
        for y0 in range(rows):
            run = up[x - 1, y0]
            for h in range(rows - y0):
                if run <= e0[h]:
                    break
                y1 = y0 + h
                lo = y1 - e1[h]
                if cur[y1] and lo >= 0 and up[x, lo] > e1[h]:
                    prev[y0] = True
                    alive = True
                    break
        if not alive:
            break
        cur = prev
    return ok


def leg_sources(grid: GridMap, goal: Cell, collision: str = "segment") -> np.ndarray:
    """``sources[y, x]``: the leg ``(x, y) -> goal`` has a collision-free path (a map mask).

    The cells ``c`` with ``leg_feasible(grid, c, goal, collision)``, all at once: the
    backward pass of the reachable table, once per quadrant and leg orientation, over the
    rectangle from the map's corner to ``goal``, ``O(H W r)``. The goal itself is included.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ....
    ... .##.
    ... ....
    ... ''')
    >>> leg_sources(grid, (3, 2)).astype(int)[::-1].tolist()  # printed top row first
    [[1, 1, 1, 1], [1, 0, 0, 1], [1, 1, 1, 1]]
    """
    height, width = grid.shape
    gx, gy = goal
    sources = np.zeros((height, width), dtype=bool)
    final_climb = collision_model(collision).final_climb
    for fx in (1, -1):  # the direction from a source to the goal
        for fy in (1, -1):
            box = _quadrant(grid.blocked, gx, gy, -fx, -fy)[::-1, ::-1]
            n_rows, n_cols = box.shape
            for side in ("above", "below"):
                e0, e1, up = _frame_runs(box, side, collision)
                ok = _sources_kernel(up, e0, e1, final_climb, side == "below")
                u, v = np.nonzero(ok)
                px, py = (v, u) if side == "below" else (u, v)
                sources[gy - fy * (n_rows - 1 - py), gx - fx * (n_cols - 1 - px)] = True
    sources[gy, gx] = True
    return sources


def _frame_runs(box: np.ndarray, side: str, collision: str
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The swept extents by rise and the up-runs ``[x, y]`` of a quadrant box for ``side``."""
    frame_box = np.ascontiguousarray(box.T if side == "below" else box)
    up, _ = free_runs(frame_box)
    rises = np.arange(frame_box.shape[0])
    e0, e1 = (np.ascontiguousarray(e, dtype=np.int64) for e in swept_extents(rises, collision))
    if (np.diff(e0) < 0).any():
        msg = (f"the leg masks need a collision model whose swept run grows with the rise; "
               f"{collision!r} does not")
        raise PathOptionError(msg)
    return e0, e1, np.ascontiguousarray(up)


def _quadrant(blocked: np.ndarray, sx: int, sy: int, fx: int, fy: int) -> np.ndarray:
    """``blocked`` from ``(sx, sy)`` towards the corner of signs ``(fx, fy)``, reflected so that
    the corner is up-right: ``box[v, u]`` is the cell ``(sx + fx u, sy + fy v)``."""
    rows = blocked[sy:] if fy > 0 else blocked[sy::-1]
    return rows[:, sx:] if fx > 0 else rows[:, sx::-1]


def candidates(grid: GridMap, points: Sequence[Cell], count: int) -> list[Cell]:
    """The backbone's vertices, with the longest segment split at its middle cell (rounded)
    while there are fewer than ``count`` and a free new middle cell exists.

    Examples
    --------
    >>> candidates(GridMap.from_text("......"), [(0, 0), (5, 0)], 4)
    [(0, 0), (2, 0), (4, 0), (5, 0)]
    """
    pts = [tuple(int(v) for v in p) for p in points]
    while len(pts) < count:
        order = sorted(range(len(pts) - 1), key=lambda i: -math.dist(pts[i], pts[i + 1]))
        for i in order:
            mid = tuple(int(v) for v in np.rint((np.array(pts[i]) + pts[i + 1]) / 2.0))
            if mid not in (pts[i], pts[i + 1]) and grid.is_free(*mid):
                pts.insert(i + 1, mid)
                break
        else:
            break
    return pts


def few_leg_waypoints(grid: GridMap, points: Sequence[Cell], legs: int,
                      collision: str = "segment") -> tuple[list[Cell] | None, int]:
    """The waypoints of at most ``legs`` feasible legs among ``points`` (module docstring, 1).

    ``points`` are the candidates in order, from the start to the goal (the backbone's
    vertices). Returns ``(waypoints, fewest)``: the chosen cells (start and goal included),
    with as many legs as the candidates allow up to ``legs`` and the least total chord
    length among those, or None when more legs are needed; ``fewest`` is the least number of
    legs the candidates allow (0 when none).

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... .....
    ... .###.
    ... .....
    ... ''')
    >>> pts = [(0, 1), (0, 2), (4, 2), (4, 1)]  # round the wall's top: not monotone in y
    >>> few_leg_waypoints(grid, pts, 4)
    ([(0, 1), (0, 2), (4, 2), (4, 1)], 2)
    >>> few_leg_waypoints(grid, pts, 2)
    ([(0, 1), (4, 2), (4, 1)], 2)
    >>> few_leg_waypoints(grid, pts, 1)
    (None, 2)
    """
    pts = [tuple(int(v) for v in p) for p in points]
    m = len(pts) - 1
    if m <= 0:
        return [pts[0], pts[0]], 1
    ok = np.zeros((m + 1, m + 1), dtype=bool)
    for i in range(m):
        for j in range(i + 1, m + 1):
            ok[i, j] = leg_feasible(grid, pts[i], pts[j], collision)
    chord = np.array([[math.dist(p, q) for q in pts] for p in pts])
    best = np.full((legs + 1, m + 1), np.inf)  # best[n, j]: least chord sum, n legs to j
    back = np.full((legs + 1, m + 1), -1, dtype=np.int64)
    best[0, 0] = 0.0
    for n in range(1, legs + 1):
        for j in range(1, m + 1):
            cand = np.where(ok[:j, j], best[n - 1, :j] + chord[:j, j], np.inf)
            i = int(np.argmin(cand))
            if np.isfinite(cand[i]):
                best[n, j], back[n, j] = cand[i], i
    reached = np.flatnonzero(np.isfinite(best[:, m]))
    if reached.size == 0:
        return None, _fewest(ok)
    n = int(reached.max())
    chosen = [m]
    for k in range(n, 0, -1):
        chosen.append(int(back[k, chosen[-1]]))
    return [pts[i] for i in reversed(chosen)], int(reached.min())


def greedy_waypoints(grid: GridMap, start: Cell, goal: Cell, legs: int,
                     collision: str = "segment") -> list[Cell] | None:
    """Waypoints off the backbone, each the end of a feasible leg (module docstring, step 1).

    The *sources* are the cells with a feasible leg to the goal (:func:`leg_sources`). From
    the start: a source ends the route with one more leg; else, when the ends of the feasible
    legs from the current waypoint (:func:`one_leg_reach`) include sources, the one with the
    least chord sum ``|w c| + |c goal|`` is the last inner waypoint; else the next waypoint
    is the end nearest the sources by the 8-connected distance (ties: row-major order). At
    most ``legs`` legs, else None. Greedy, so not always the fewest legs: the fallback of
    :func:`few_leg_route` when the backbone's vertices need more than ``legs``.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... .........
    ... .#######.
    ... .#.....#.
    ... .#.###.#.
    ... ...#.....
    ... ''')
    >>> greedy_waypoints(grid, (4, 0), (4, 2), 3)  # into the pocket
    [(4, 0), (6, 2), (4, 2)]
    """
    from scipy.sparse.csgraph import dijkstra

    from planning.search.grid_paths import grid_graph

    sources = leg_sources(grid, goal, collision)
    out = [start]
    dist: np.ndarray | None = None
    while True:
        w = out[-1]
        if sources[w[1], w[0]]:
            return [*out, goal]
        if len(out) + 1 > legs:
            return None
        reach = one_leg_reach(grid, w, collision)
        both = np.argwhere(reach & sources)  # (y, x)
        if both.size:
            chord = (np.hypot(both[:, 1] - w[0], both[:, 0] - w[1])
                     + np.hypot(both[:, 1] - goal[0], both[:, 0] - goal[1]))
            y, x = both[int(np.argmin(chord))]
            return [*out, (int(x), int(y)), goal]
        if len(out) + 2 > legs:
            return None
        if dist is None:
            graph = grid_graph(grid.blocked)
            d = dijkstra(graph.matrix, indices=graph.index[sources], min_only=True)
            dist = np.full(grid.shape, np.inf)
            dist[graph.cells[:, 1], graph.cells[:, 0]] = d
        score = np.where(reach, dist, np.inf)
        y, x = divmod(int(np.argmin(score)), grid.width)
        if not score[y, x] < dist[w[1], w[0]]:
            return None
        out.append((int(x), int(y)))


def _fewest(ok: np.ndarray) -> int:
    """The fewest legs from the first candidate to the last over the feasible pairs ``ok``."""
    m = ok.shape[0] - 1
    dist = np.full(m + 1, -1)
    dist[0] = 0
    frontier = [0]
    while frontier:
        nxt = []
        for i in frontier:
            for j in np.flatnonzero(ok[i] & (dist < 0)):
                dist[j] = dist[i] + 1
                nxt.append(int(j))
        frontier = nxt
    return int(dist[m]) if dist[m] > 0 else 0


class FewLegObjective(OneRun):
    """``f(X) -> lengths`` for a batch of few-leg route parameters (module docstring, step 2).

    Parameters
    ----------
    grid : GridMap
    waypoints : sequence of (int, int)
        The start, the inner waypoints and the goal (``k + 1`` cells for ``k`` legs), each
        leg feasible (:func:`few_leg_waypoints`).
    collision : str, optional
    knots : int, optional
        Knots per leg (default :data:`KNOTS`).
    shift : int, optional
        How far (cells, in x and in y) the parameters may move an inner waypoint (default 1);
        0 fixes the waypoints.
    max_tables : int, optional
        The reachable tables kept (least recently used dropped first).

    Attributes
    ----------
    dimension : int
        ``k K + 2 (k - 1)``: the knots of every leg, then the x and y shifts of the inner
        waypoints (only the knots when ``shift=0``).
    bounds : ndarray, shape (dimension, 2)
    seed : ndarray
        All zeros: every leg nearest its chord, the waypoints where they are.
    penalty : float
        Above every feasible length.
    best_value : float
    best_legs : tuple of Leg or None
    best_x : ndarray
    n_evaluations : int

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ......
    ... ......
    ... ..##..
    ... ..##..
    ... ......
    ... ''')
    >>> f = FewLegObjective(grid, [(0, 0), (5, 4)])
    >>> value = f(f.seed[None, :])[0]  # one leg round the block, nearest its chord
    >>> bool(value < f.penalty), [leg.nodes for leg in f.best_legs]
    (True, [((0, 0), (1, 1), (1, 2), (1, 3), (5, 4))])
    """

    def __init__(self, grid: GridMap, waypoints: Sequence[Cell], collision: str = "segment",
                 *, knots: int = KNOTS, shift: int = 1, max_tables: int = 64) -> None:
        self.grid = grid
        self.collision = collision
        self.waypoints = np.asarray(waypoints, dtype=np.int64).reshape(-1, 2)
        k = len(self.waypoints) - 1
        if k < 1:
            msg = f"a route needs at least two waypoints; got {len(self.waypoints)}"
            raise PathOptionError(msg)
        self.k, self.knots, self.shift = k, int(knots), int(shift)
        self._encoding = Encoding("few-leg knots", self.knots, "knots", reachable=True)
        n_shift = 2 * (k - 1) if self.shift > 0 else 0
        self.dimension = k * self.knots + n_shift
        lo = [-1.0] * (k * self.knots) + [-self.shift - 0.499] * n_shift
        hi = [1.0] * (k * self.knots) + [self.shift + 0.499] * n_shift
        self.bounds = np.array([lo, hi]).T
        self.seed = np.zeros(self.dimension)
        # the penalty, the count and the best on the objectives' shared ScoreBoard
        self.board = ScoreBoard(penalty_above(2 * k * (grid.width + grid.height)), 1,
                                self.dimension)
        self.best_legs: tuple[Leg, ...] | None = None
        self._tables: OrderedDict[tuple[Cell, Cell], ReachableTable | None] = OrderedDict()
        self._max_tables = int(max_tables)

    def table(self, start: Cell, goal: Cell) -> ReachableTable | None:
        """The reachable table of the leg ``start -> goal``, or None when it has no path."""
        key = (start, goal)
        if key in self._tables:
            self._tables.move_to_end(key)
            return self._tables[key]
        found = None
        if leg_feasible(self.grid, start, goal, self.collision):
            found = reachable_table(leg_frame(self.grid, start, goal), self.collision)
        self._tables[key] = found
        if len(self._tables) > self._max_tables:
            self._tables.popitem(last=False)
        return found

    def points_of(self, x: np.ndarray) -> np.ndarray:
        """The waypoints of the parameter vectors ``x`` (``(P, dimension)``): ``(P, k + 1, 2)``."""
        p = x.shape[0]
        pts = np.broadcast_to(self.waypoints, (p, self.k + 1, 2)).copy()
        if self.shift > 0 and self.k > 1:
            sh = np.clip(np.rint(x[:, self.k * self.knots:]), -self.shift, self.shift)
            pts[:, 1:-1] += sh.astype(np.int64).reshape(p, self.k - 1, 2)
        return pts

    def _draw(self, table: ReachableTable, knots: np.ndarray) -> np.ndarray:
        """Climbs ``(a + 1, m)`` of the leg of ``table`` for the knot rows ``knots`` ``(m, K)``."""
        a, b = table.frame.a, table.frame.b
        if a == 0:
            return np.full((1, knots.shape[0]), b, dtype=np.int64)
        cols = np.arange(1, a + 1, dtype=np.float64)[:, None]
        targets = cols * (b / a) + self._encoding.targets(knots, a) * b
        return table.follow(targets)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        x = np.atleast_2d(np.asarray(x, dtype=np.float64))
        p, k = x.shape[0], self.k
        pts = self.points_of(x)
        height, width = self.grid.shape
        inside = ((pts[..., 0] >= 0) & (pts[..., 0] < width)
                  & (pts[..., 1] >= 0) & (pts[..., 1] < height)).all(axis=1)
        cx = np.clip(pts[..., 0], 0, width - 1)
        cy = np.clip(pts[..., 1], 0, height - 1)
        bad = (~inside) | self.grid.blocked[cy, cx].any(axis=1)
        knots = x[:, : k * self.knots].reshape(p, k, self.knots)
        total = np.zeros(p)
        climbs: list[dict[int, np.ndarray]] = [{} for _ in range(k)]
        for i in range(k):
            ends = np.concatenate([pts[:, i], pts[:, i + 1]], axis=1)
            keys, inverse = np.unique(ends, axis=0, return_inverse=True)
            for u, key in enumerate(keys):
                rows = np.flatnonzero((inverse.ravel() == u) & ~bad)
                if rows.size == 0:
                    continue
                table = self.table((int(key[0]), int(key[1])), (int(key[2]), int(key[3])))
                if table is None:
                    bad[rows] = True
                    continue
                c = self._draw(table, knots[rows, i])
                lengths = np.sqrt(1.0 + c[:-1].astype(np.float64) ** 2).sum(axis=0) + c[-1]
                total[rows] += lengths
                for r, col in zip(rows, c.T, strict=True):
                    climbs[i][int(r)] = col
        scores = np.where(bad, self.penalty, total)
        for _, j in self.board.record(np.array([p]), scores, x):
            self.best_legs = tuple(
                Leg(tuple(int(v) for v in pts[j, i]), tuple(int(v) for v in pts[j, i + 1]),
                    tuple(int(v) for v in climbs[i][j])) for i in range(k))
        return scores

    def descend(self, budget: int) -> None:
        """First-improvement descent of the inner waypoints from the best vector (step 3).

        Each inner waypoint in turn tries its 8 neighbours (within ``shift`` of where it
        started), the knots fixed at the best vector's; a shorter route is kept, until a full
        sweep finds nothing or ``budget`` evaluations have been made in all.
        """
        if self.best_legs is None or self.k < 2 or self.shift <= 0:
            return
        current = self.best_x.copy()
        value = self.best_value
        offset = self.k * self.knots
        improved = True
        while improved and self.n_evaluations < budget:
            improved = False
            for w in range(self.k - 1):
                for dx, dy in _MOVES:
                    if self.n_evaluations >= budget:
                        return
                    trial = current.copy()
                    trial[offset + 2 * w] = np.rint(trial[offset + 2 * w]) + dx
                    trial[offset + 2 * w + 1] = np.rint(trial[offset + 2 * w + 1]) + dy
                    if np.abs(trial[offset:]).max() > self.shift:
                        continue
                    v = float(self(trial[None, :])[0])
                    if v < value - 1e-12:
                        current, value, improved = trial, v, True
                        break


def check_waypoint_search(name: Any) -> str:
    """``name`` if it is one of :data:`WAYPOINT_SEARCHES`, else :class:`PathOptionError`.

    >>> check_waypoint_search("swarm")
    'swarm'
    """
    if not isinstance(name, str) or name not in WAYPOINT_SEARCHES:
        msg = (f"unknown waypoint search {name!r}; choose one of "
               f"{', '.join(repr(s) for s in WAYPOINT_SEARCHES)}")
        raise PathOptionError(msg)
    return name


def search_few_legs(objective: FewLegObjective, *, method: Any, budget: int, popsize: int,
                    rng: Any, waypoints: str = "descent", **options: Any) -> np.ndarray:
    """Run the search of step 3 on ``objective``; returns the best-so-far history.

    The seed (all zeros) is evaluated first, so the result is never worse than the legs
    nearest their chords at the backbone's waypoints.
    """
    from planning.optimizers import minimize

    history = [float(objective(objective.seed[None, :])[0])]
    rest = budget - 1
    if rest <= 0:
        return np.array(history)
    if waypoints == "swarm" or objective.k < 2 or objective.shift <= 0:
        res = minimize(objective, objective.bounds, method=method, budget=rest,
                       popsize=popsize, rng=rng, vectorized=True, **options)
        history.extend(res.history)
    else:
        n_knots = objective.k * objective.knots
        swarm_budget = rest // 2
        if swarm_budget > 0:
            def knots_only(x: np.ndarray) -> np.ndarray:
                x = np.atleast_2d(x)
                full = np.zeros((x.shape[0], objective.dimension))
                full[:, :n_knots] = x
                return objective(full)

            res = minimize(knots_only, objective.bounds[:n_knots], method=method,
                           budget=swarm_budget, popsize=popsize, rng=rng, vectorized=True,
                           **options)
            history.extend(res.history)
        objective.descend(budget)
        history.append(objective.best_value)
    return np.minimum.accumulate(np.array(history))


@dataclass(frozen=True)
class FewLegRoute:
    """The outcome of :func:`few_leg_route`.

    Attributes
    ----------
    legs : tuple of Leg
        The route's legs (empty when not found).
    length : float
        Their total polyline length (``inf`` when not found).
    feasible : bool
        Whether every leg is collision free, checked independently of the reachable tables
        (:func:`planning.routes.legs.legs_free`).
    reason : str
        ``"ok"`` or why not.
    history : ndarray
        The best length after each evaluation.
    fewest : int
        The fewest legs the backbone's vertices allow (0: the goal is unreachable).
    """

    legs: tuple[Leg, ...]
    length: float
    feasible: bool
    reason: str
    history: np.ndarray
    fewest: int

    @property
    def nodes(self) -> tuple[Cell, ...]:
        """The route's lattice points from start to goal (shared waypoints once)."""
        out: list[Cell] = []
        for leg in self.legs:
            out.extend(leg.nodes if not out else leg.nodes[1:])
        return tuple(out)


def few_leg_route(grid: GridMap, start: Cell, goal: Cell, legs: int, *,
                  collision: str = "segment", waypoints: str = "descent", shift: int = 1,
                  **run: Any) -> FewLegRoute:
    """A route of at most ``legs`` legs from ``start`` to ``goal`` (module docstring).

    ``start`` and ``goal`` are checked free cells; ``waypoints`` the waypoint search
    (:data:`WAYPOINT_SEARCHES`) and ``shift`` its reach (cells); ``**run`` the keywords of
    :func:`search_few_legs`: ``method`` (an optimizer of :data:`planning.OPTIMIZERS`, name
    or class, default ``"sade"``), ``budget`` (evaluations in all, default 50), ``popsize``
    (default 10), ``rng`` and the optimizer's own options.

    Examples
    --------
    >>> grid = GridMap.from_text('''
    ... ..........
    ... ..........
    ... ########..
    ... ..........
    ... ''')
    >>> route = few_leg_route(grid, (0, 0), (0, 3), 2, rng=1, budget=20)
    >>> route.feasible, len(route.legs), route.legs[0].goal
    (True, 2, (8, 0))
    >>> few_leg_route(grid, (0, 0), (0, 3), 1).reason
    'no route of at most 1 leg found (through the backbone vertices: 2 needed)'
    """
    from planning.search.backbone import anyangle_path

    if not (isinstance(legs, int) and 1 <= legs <= MAX_FEW_LEGS):
        msg = f"a few-leg route has 1 to {MAX_FEW_LEGS} legs; got legs={legs!r}"
        raise PathOptionError(msg)
    waypoints = check_waypoint_search(waypoints)
    empty = np.empty(0)
    if start == goal:
        return FewLegRoute((Leg(start, goal, (0,)),), 0.0, True, "ok", np.zeros(1), 1)
    stage("backbone")
    backbone = anyangle_path(grid, start=start, goal=goal)
    if not backbone.feasible:
        return FewLegRoute((), math.inf, False, f"no path: {backbone.reason}", empty, 0)
    stage("waypoints")
    chosen, fewest = few_leg_waypoints(grid, candidates(grid, backbone.points, legs + 1),
                                       legs, collision)
    if chosen is None:
        chosen = greedy_waypoints(grid, start, goal, legs, collision)
    if chosen is None:
        why = (f"no route of at most {legs} leg{'s' if legs > 1 else ''} found (through the "
               f"backbone vertices: {fewest} needed)")
        return FewLegRoute((), math.inf, False, why, empty, fewest)
    objective = FewLegObjective(grid, chosen, collision, shift=shift)
    run = {"method": "sade", "budget": 50, "popsize": 10, "rng": None, **run}
    stage("search", total=run["budget"], unit="evaluations")
    history = search_few_legs(objective, waypoints=waypoints, **run)
    best = objective.best_legs or ()
    starts = [leg.start for leg in best]
    goals = [leg.goal for leg in best]
    n = max(len(leg.climbs) for leg in best)
    table = np.zeros((n, len(best)), dtype=np.int64)
    for j, leg in enumerate(best):
        table[: len(leg.climbs), j] = leg.climbs
    bad, lengths = legs_free(grid, starts, goals, table, collision)
    ok = bool((bad == 0).all()) and objective.best_value < objective.penalty
    why = "ok" if ok else f"collides: {int(bad.sum())} colliding segments"
    return FewLegRoute(best, float(lengths.sum()), ok, why, history, fewest)
