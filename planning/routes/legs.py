r"""Legs: the straight-ish pieces of a route, each a monotone lattice path of its own rectangle.

A route from a start to a goal is a chain of **legs** joined at waypoints. A leg from
:math:`W = (s_x, s_y)` to :math:`W' = (g_x, g_y)` is a path of the ``"monotone"`` family of
:mod:`planning.lattice.frame` in the rectangle spanned by the two cells, seen in the frame that
puts :math:`W` at ``(0, 0)`` and :math:`W'` at ``(a, b)`` (reflected for the four directions a
leg may point). The **minor axis**, the one of the shorter displacement, steps by one cell per
node, and the climbs run along the **major axis**: ``a = min(|dx|, |dy|)``,
``b = max(|dx|, |dy|)``, so ``b >= a``; columns carry the climbs (``side="above"``) when
``|dy| >= |dx|``, rows (``side="below"``) otherwise. A leg's climbs :math:`s_1..s_{a+1}` sum
to ``b`` and each segment :math:`(x - 1, Y_{x-1}) \to (x, Y_x)` rises about ``b / a``, so a
steep leg and a shallow leg are both a polyline close to the straight chord (unlike a grid
walk, which needs an octile staircase).

**Drawing.** Each leg's climbs come from Parque's sampler exactly as
:func:`planning.sample_paths` draws the monotone family (equations 5-12 of the paper with the
rectangle's targets :math:`D_x = \lceil x b / a \rceil`, then the word rotated by
``k = min(floor(rho (a + 1)), a)`` places), vectorised over many legs of different sizes at
once: :func:`draw_leg_climbs`. A leg thus has two parameters, its alpha and its rotation
``rho`` in [0, 1); in the limit ``alpha -> inf`` with ``rho = 0`` the leg is the word that
hugs the chord from its side (every climb at its lower bound).

**Ordered trees.** A leg's climbs, padded with ``b - a`` zeros, are ``b + 1`` numbers summing
to ``b``; by the cycle lemma (Dvoretzky and Motzkin, 1947) exactly one rotation of them is a
Lukasiewicz word, the preorder degrees of an ordered tree with ``b`` edges (one per step of the
major axis). :meth:`Leg.to_tree` returns that tree and the rotation; :meth:`Leg.from_tree`
inverts it. For a square leg (``a = b``) nothing is padded: the paper's bijection.

**Collisions** are checked with the cells' free runs in the four directions of the whole map
(:func:`free_runs`): a segment from ``P`` to ``Q`` under the model's swept extents
``(e0, e1)`` (:func:`planning.lattice.collision.swept_extents`) is free when the run from ``P`` towards
the leg's goal along the major axis is longer than ``e0`` and the run from ``Q`` backwards is
longer than ``e1``: the cells of :meth:`planning.Frame.transition_free`, without building a
frame per leg. Cost: O(1) per segment.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from catalan import OrderedTree
from catalan.samplers.biased import climb_block
from planning._checks import parse_cell
from planning.errors import InvalidLeg
from planning.lattice.collision import collision_model, swept_extents
from planning.lattice.frame import free_runs as frame_runs

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.maps.grid import GridMap

__all__ = ["InvalidLeg", "Leg", "draw_leg_climbs", "free_runs", "leg_frames", "legs_free"]

Cell = tuple[int, int]

#: Direction indices of :func:`free_runs`: towards +x, -x, +y, -y.
_RIGHT, _LEFT, _UP, _DOWN = 0, 1, 2, 3


def leg_frames(start: ArrayLike, goal: ArrayLike) -> tuple[np.ndarray, ...]:
    """The frames of legs ``start[i] -> goal[i]``: ``(below, a, b, fx, fy)``, arrays of shape (L,).

    ``below`` is true when rows carry the climbs (``|dx| > |dy|``); ``a <= b`` are the minor and
    major displacements; ``fx, fy`` are the signs (+1 or -1) of the displacement.

    Examples
    --------
    >>> [v.tolist() for v in leg_frames([[0, 0], [5, 5]], [[2, 7], [1, 4]])]
    [[False, True], [2, 1], [7, 4], [1, -1], [1, -1]]
    """
    s = np.asarray(start, dtype=np.int64).reshape(-1, 2)
    g = np.asarray(goal, dtype=np.int64).reshape(-1, 2)
    dx, dy = g[:, 0] - s[:, 0], g[:, 1] - s[:, 1]
    below = np.abs(dx) > np.abs(dy)
    a = np.minimum(np.abs(dx), np.abs(dy))
    b = np.maximum(np.abs(dx), np.abs(dy))
    return below, a, b, np.where(dx < 0, -1, 1), np.where(dy < 0, -1, 1)


def draw_leg_climbs(a: np.ndarray, b: np.ndarray, alpha: np.ndarray, rho: np.ndarray,
                    r: np.ndarray) -> np.ndarray:
    r"""The climbs of ``L`` legs of sizes ``(a, b)`` drawn by Parque's sampler, rotated by ``rho``.

    Leg ``j`` uses ``r[i, j]`` for its climb :math:`s_{i+1}`; rows ``i > a[j]`` of the result are
    0. The climbs are drawn by :func:`catalan.samplers.biased.climb_block` (the loop of the
    tree sampler and of :func:`planning.sample_paths`) with each leg's targets
    :math:`D_x = \lceil x b / a \rceil` and factors :math:`((x - 1) / (a + 1))^\alpha`, so that
    one leg gives the climbs of
    :func:`planning.sample_paths` (``path_class="monotone"``) for the same uniforms; the word is
    then rotated by ``min(floor(rho (a + 1)), a)`` places. ``alpha = inf`` is allowed (the
    limit: every climb at its lower bound).

    Parameters
    ----------
    a, b : ndarray of int, shape (L,)
        Minor and major displacement of each leg (``b >= a``).
    alpha, rho : ndarray of float, shape (L,)
        Each leg's alpha (``>= 0``) and rotation in [0, 1].
    r : ndarray of float, shape (n, L), ``n >= max(a) + 1``
        Uniform numbers in [0, 1); not modified.

    Returns
    -------
    ndarray of int64, shape (n, L)

    Notes
    -----
    One vectorised numpy step per row for all legs: O(n L).

    Examples
    --------
    >>> r = np.full((4, 2), 0.99)
    >>> draw_leg_climbs(np.array([3, 1]), np.array([6, 5]), np.array([np.inf, 0.0]),
    ...                 np.zeros(2), r).T.tolist()
    [[2, 2, 2, 0], [5, 0, 0, 0]]
    """
    n_rows, legs = r.shape
    n = (a + 1).astype(np.float64)
    rows = np.arange(n_rows)[:, None]
    active = rows < (a + 1)[None, :]
    x = rows + 1
    targets = np.where(a > 0, -((-x * b) // np.maximum(a, 1)), b).astype(np.float64)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        fac = np.power(rows / n[None, :], alpha[None, :])
    fac = np.where(active & ~np.isnan(fac), fac, 0.0)  # a factor per leg: column j is leg j
    out = np.zeros((n_rows, legs))
    m = min(n_rows, int(n.max()))  # the later rows stay 0
    out[:m] = r[:m]
    climb_block(out[:m], targets[:m], b, fac[:m], None)
    out = out.astype(np.int64)
    k = np.minimum(np.floor(rho * n), n - 1).astype(np.int64)
    size = (a + 1)[None, :]
    order = np.where(rows < size, (rows + k[None, :]) % size, rows)
    return np.take_along_axis(out, order, axis=0)


@lru_cache(maxsize=8)
def _runs(grid: GridMap) -> np.ndarray:
    along_x = frame_runs(grid.blocked.T)  # rows of the map as the frame's columns: [y, x]
    along_y = frame_runs(grid.blocked)  # [x, y]
    runs = np.stack([along_x[0], along_x[1], along_y[0].T, along_y[1].T]).astype(np.int32)
    runs.setflags(write=False)
    return runs


def free_runs(grid: GridMap) -> np.ndarray:
    """``runs[d, y, x]``: free cells from ``(x, y)`` on in direction ``d`` (+x, -x, +y, -y).

    0 for a blocked cell, 1 for a free cell whose neighbour in that direction is blocked or
    outside. The runs of :func:`planning.lattice.frame.free_runs` (the frames' table) along
    both axes of the whole map; cached for the last few maps; O(H W).

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> runs = free_runs(GridMap.from_text("...\\n.#."))
    >>> runs[:, 0, 0].tolist(), runs[:, 1, 2].tolist()
    ([1, 1, 2, 1], [1, 3, 1, 2])
    """
    return _runs(grid)


def _leg_points(climbs: np.ndarray, a: np.ndarray, start: np.ndarray, below: np.ndarray,
                fx: np.ndarray, fy: np.ndarray) -> np.ndarray:
    """Map cells of the nodes ``P_0..P_n`` of each leg, shape ``(n, L, 2)`` (rows > a repeat)."""
    n_rows = climbs.shape[0]
    heights = np.zeros((n_rows, climbs.shape[1]), dtype=np.int64)
    rows = np.arange(n_rows)[:, None]
    rises = np.where(rows < a[None, :], climbs, 0)  # the last climb is the final one
    np.cumsum(rises[:-1], axis=0, out=heights[1:])
    u = np.minimum(rows, a[None, :])
    minor, major = u, heights
    px = np.where(below, major, minor)
    py = np.where(below, minor, major)
    return np.stack([start[:, 0] + fx * px, start[:, 1] + fy * py], axis=-1)


def legs_free(grid: GridMap, start: ArrayLike, goal: ArrayLike, climbs: ArrayLike,
              collision: str = "segment") -> tuple[np.ndarray, np.ndarray]:
    r"""For legs ``start[j] -> goal[j]`` with climbs ``climbs[:, j]``: colliding segments, length.

    Returns ``(bad, length)``, each of shape (L,): the number of colliding segments of each
    leg (its ``a`` segments and the final climb; 0: collision free) and its polyline length
    :math:`\sum_x \sqrt{1 + s_x^2} + s_{a+1}`. Both ends of every leg must be cells of the
    map (so are all its nodes). See the module docstring for the swept cells.

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> grid = GridMap.from_text('''
    ... ....
    ... .#..
    ... ....
    ... ''')
    >>> climbs = [[3, 1], [0, 1], [0, 0]]  # leg j in column j; rows past a + 1 are ignored
    >>> bad, length = legs_free(grid, [[0, 0], [0, 0]], [[3, 0], [2, 2]], climbs)
    >>> bad.tolist(), [round(float(v), 4) for v in length]
    ([0, 2], [3.0, 2.8284])
    """
    s = np.asarray(start, dtype=np.int64).reshape(-1, 2)
    g = np.asarray(goal, dtype=np.int64).reshape(-1, 2)
    t = np.asarray(climbs, dtype=np.int64).reshape(-1, s.shape[0])
    below, a, _, fx, fy = leg_frames(s, g)
    runs = free_runs(grid)
    height, width = grid.shape
    pts = _leg_points(t, a, s, below, fx, fy)  # (n, L, 2)
    forward = np.where(below, np.where(fx > 0, _RIGHT, _LEFT), np.where(fy > 0, _UP, _DOWN))
    backward = forward ^ 1
    rows = np.arange(t.shape[0])[:, None]
    seg = (rows >= 1) & (rows <= a[None, :])  # segment x = row into node row
    rise = np.where(seg, t[np.maximum(rows - 1, 0), np.arange(t.shape[1])[None, :]], 0)
    e0, e1 = swept_extents(rise, collision)
    p, q = np.roll(pts, 1, axis=0), pts

    flat = runs.ravel()

    def run(d: np.ndarray, cells: np.ndarray) -> np.ndarray:
        # every node of a leg lies in the box of its two ends, inside the map
        return np.take(flat, (d * height + cells[..., 1]) * width + cells[..., 0])

    ok = (run(forward[None, :], p) > e0) & (run(backward[None, :], q) > e1)
    bad = np.where(seg, ~ok, False).sum(axis=0)
    final = t[a, np.arange(t.shape[1])]
    last = pts[a, np.arange(t.shape[1])]
    final_ok = (run(forward, last) > final if collision_model(collision).final_climb
                else run(forward, g) > 0)
    bad = bad + (~final_ok)
    seglen = np.where(seg, np.sqrt(1.0 + rise.astype(np.float64) ** 2), 0.0).sum(axis=0)
    return bad.astype(np.int64), seglen + final


@dataclass(frozen=True, slots=True)
class Leg:
    """One leg of a route: a monotone lattice path from ``start`` to ``goal`` (module docstring).

    Attributes
    ----------
    start, goal : tuple of int
        The waypoints it joins, map cells ``(x, y)``.
    climbs : tuple of int
        :math:`s_1..s_{a+1}` in the leg's frame, summing to ``b``.
    alpha : float
        The alpha that drew it (``inf``: the chord-hugging limit; ``nan``: not drawn); not
        compared (legs are equal when their cells and climbs are).

    Raises
    ------
    InvalidLeg
        If the climbs are not ``a + 1`` non-negative integers summing to ``b``.

    Examples
    --------
    >>> leg = Leg((0, 0), (5, 2), (2, 3, 0))
    >>> leg.side, leg.a, leg.b, leg.nodes
    ('below', 2, 5, ((0, 0), (2, 1), (5, 2)))
    >>> tree, shift = leg.to_tree()
    >>> str(tree), shift, Leg.from_tree((0, 0), (5, 2), tree, shift) == leg
    ('[[[][][]][]]', 0, True)
    """

    start: Cell
    goal: Cell
    climbs: tuple[int, ...]
    alpha: float = field(default=float("nan"), compare=False)

    def __post_init__(self) -> None:
        start = parse_cell("start", self.start, InvalidLeg)
        goal = parse_cell("goal", self.goal, InvalidLeg)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "goal", goal)
        climbs = tuple(self.climbs)
        if (len(climbs) != self.a + 1 or any(not isinstance(v, (int, np.integer)) or v < 0
                                             for v in climbs) or sum(climbs) != self.b):
            msg = (f"climbs {climbs!r} are not {self.a + 1} non-negative integers summing to "
                   f"{self.b} (the leg {start} -> {goal})")
            raise InvalidLeg(msg)
        object.__setattr__(self, "climbs", tuple(int(v) for v in climbs))

    @property
    def side(self) -> str:
        """``"above"`` when columns carry the climbs (``|dy| >= |dx|``), else ``"below"``."""
        dx, dy = self.goal[0] - self.start[0], self.goal[1] - self.start[1]
        return "below" if abs(dx) > abs(dy) else "above"

    @property
    def a(self) -> int:
        """The minor displacement ``min(|dx|, |dy|)``: the leg has ``a + 1`` climbs."""
        return min(abs(self.goal[0] - self.start[0]), abs(self.goal[1] - self.start[1]))

    @property
    def b(self) -> int:
        """The major displacement ``max(|dx|, |dy|)``: the sum of the climbs."""
        return max(abs(self.goal[0] - self.start[0]), abs(self.goal[1] - self.start[1]))

    @property
    def nodes(self) -> tuple[Cell, ...]:
        """The lattice points of the leg's polyline, from ``start`` to ``goal`` (map cells)."""
        below, a, _, fx, fy = leg_frames([self.start], [self.goal])
        t = np.array(self.climbs, dtype=np.int64)[:, None]
        pts = _leg_points(t, a, np.array([self.start]), below, fx, fy)[:, 0]
        out = [(int(p[0]), int(p[1])) for p in pts]
        if out[-1] != self.goal:
            out.append(self.goal)
        return tuple(out)

    @property
    def length(self) -> float:
        r"""The polyline length :math:`\sum_{x \le a} \sqrt{1 + s_x^2} + s_{a+1}`."""
        s = self.climbs
        return float(sum(np.sqrt(1.0 + v * v) for v in s[:-1]) + s[-1])

    def to_tree(self) -> tuple[OrderedTree, int]:
        """The ordered tree of the leg and the rotation ``k`` (module docstring; cycle lemma).

        The climbs padded with ``b - a`` zeros, rotated left by ``k``, are the tree's preorder
        degrees. O(b).
        """
        padded = (*self.climbs, *([0] * (self.b - self.a)))
        heights = np.concatenate([[0], np.cumsum(np.array(padded) - 1)[:-1]])
        k = int(np.argmin(heights))  # the first minimum: the cycle lemma's rotation
        return OrderedTree.from_preorder_degrees(padded[k:] + padded[:k]), k

    @classmethod
    def from_tree(cls, start: Cell, goal: Cell, tree: OrderedTree, shift: int,
                  alpha: float = float("nan")) -> Leg:
        """Inverse of :meth:`to_tree`: the leg ``start -> goal`` of the tree rotated back.

        Raises
        ------
        InvalidLeg
            If the tree does not have ``b`` edges, ``shift`` is not in ``0..b``, or the
            rotated degrees do not end with the ``b - a`` padding zeros.
        """
        dx, dy = goal[0] - start[0], goal[1] - start[1]
        a, b = min(abs(dx), abs(dy)), max(abs(dx), abs(dy))
        degrees = tree.preorder_degrees()
        if len(degrees) != b + 1 or not (isinstance(shift, int) and 0 <= shift <= b):
            msg = (f"a leg {start} -> {goal} needs a tree with {b} edges and a shift in "
                   f"0..{b}; got {len(degrees) - 1} edges and shift {shift!r}")
            raise InvalidLeg(msg)
        n = b + 1
        padded = degrees[n - shift:] + degrees[: n - shift]
        if any(padded[a + 1:]):
            msg = (f"the tree {tree} rotated back by {shift} does not end with {b - a} zeros, "
                   f"so it is not a leg {start} -> {goal}")
            raise InvalidLeg(msg)
        return cls(start, goal, padded[: a + 1], alpha)
