r"""The frame shared by the path sampler and the exact solvers: a map seen from start to goal.

**Frame.** Paths run from the start cell to the goal cell. A :class:`Frame` crops the map to the
box spanned by start and goal, reflects it so that the goal is up-right of the start (other
quadrants are thus handled by reflection), and for ``side="below"`` swaps the two coordinates.
In the frame the start is ``(0, 0)`` and the goal ``(a, b)``; a path is given by its *climbs*
:math:`s_1, \dots, s_{a+1} \ge 0` with sum ``b``: :math:`s_x` is climbed in column ``x - 1``
before the step to column ``x`` (:math:`s_{a+1}` is a final climb in the last column). The
nodes are :math:`P_0 = (0, 0)` and :math:`P_x = (x, Y_x)`, :math:`Y_x = s_1 + \dots + s_x`, for
``x = 1..a``, joined by straight segments, then a vertical segment from :math:`P_a` to the goal
when :math:`s_{a+1} > 0`. For an ``N x N`` map with the default corners this is exactly the
word :math:`t_1..t_N` of issue 5: :math:`P_x = (x, t_1 + \dots + t_x)` and, above the diagonal,
:math:`t_N = 0`.

The path classes are in :mod:`planning.lattice.path_class`, the collision models (which cells a
segment sweeps) in :mod:`planning.lattice.collision`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from planning._checks import check_choice, check_free_cell
from planning.lattice.collision import collision_model, swept_extents
from planning.lattice.path_class import SIDES, path_class_arg
from planning.maps.grid import GridMap, check_grid

__all__ = ["Frame", "free_runs"]


@dataclass(frozen=True, eq=False)
class Frame:
    """A map seen from a start cell towards a goal cell, for one side (module docstring).

    Parameters are computed by :meth:`of`; the attributes are:

    Attributes
    ----------
    blocked : ndarray of bool, shape (b + 1, a + 1)
        ``blocked[y, x]`` in frame coordinates.
    a, b : int
        The goal in frame coordinates: ``a`` column steps, total climb ``b`` (the paper's
        names; also readable as :attr:`run` and :attr:`rise`).
    start, goal : tuple of int
        The map cells.
    side, path_class : str
        ``path_class`` is also readable as ``family`` (its old name, deprecated).
    up_free, down_free : ndarray of int, shape (a + 1, b + 1)
        ``up_free[x, y]``: number of consecutive free cells from ``(x, y)`` upwards (0 if
        blocked); ``down_free`` downwards. A run of rows ``[lo, hi]`` of column ``x`` is free iff
        ``up_free[x, lo] > hi - lo``.

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> grid = GridMap.from_array(np.zeros((3, 4), dtype=bool))
    >>> frame = Frame.of(grid, side="below", start=(3, 0), goal=(0, 2))  # up-left, reflected
    >>> frame.a, frame.b, frame.to_map(np.array([[0, 0], [2, 3]])).tolist()
    (2, 3, [[3, 0], [0, 2]])
    """

    blocked: np.ndarray
    a: int
    b: int
    start: tuple[int, int]
    goal: tuple[int, int]
    side: str
    path_class: str
    up_free: np.ndarray
    down_free: np.ndarray
    _cache: dict = field(default_factory=dict, repr=False)

    @classmethod
    def of(
        cls,
        grid: GridMap,
        *,
        side: str = "above",
        path_class: str | None = None,
        start: tuple[int, int] | None = None,
        goal: tuple[int, int] | None = None,
        family: str | None = None,
    ) -> Frame:
        """Build the frame of ``grid`` from ``start`` to ``goal`` (default: the grid's own).

        ``path_class`` is ``"diagonal"`` (default) or ``"monotone"``; ``family`` is its old name.

        Raises
        ------
        PathOptionError
            For an unknown side or path class, or a start/goal outside the map or blocked.
        MapTypeError
            If ``grid`` is not a :class:`~planning.GridMap`.
        """
        check_grid(grid)
        side = check_choice("side", side, SIDES)
        path_class = path_class_arg(path_class, family)
        start = check_free_cell("start", grid.start if start is None else start, grid.blocked)
        goal = check_free_cell("goal", grid.goal if goal is None else goal, grid.blocked)
        (sx, sy), (gx, gy) = start, goal
        box = grid.blocked[min(sy, gy) : max(sy, gy) + 1, min(sx, gx) : max(sx, gx) + 1]
        if gx < sx:
            box = box[:, ::-1]
        if gy < sy:
            box = box[::-1, :]
        if side == "below":
            box = box.T
        box = np.ascontiguousarray(box)
        box.setflags(write=False)
        b, a = box.shape[0] - 1, box.shape[1] - 1
        up, down = free_runs(box)
        return cls(box, a, b, start, goal, side, path_class, up, down)

    @property
    def run(self) -> int:
        """The column steps from start to goal in the frame (the paper's ``a``)."""
        return self.a

    @property
    def rise(self) -> int:
        """The total climb from start to goal in the frame (the paper's ``b``)."""
        return self.b

    @property
    def family(self) -> str:
        """Deprecated old name of :attr:`path_class` (removed in 0.3.0)."""
        warnings.warn("Frame.family is deprecated: read Frame.path_class (family is removed in "
                      "0.3.0)", DeprecationWarning, stacklevel=2)
        return self.path_class

    @property
    def n_entries(self) -> int:
        """Number of climbs ``a + 1`` (the number of nodes of the tree in the square case)."""
        return self.a + 1

    @property
    def uniforms_per_path(self) -> int:
        """Uniform numbers the sampler draws per path: one per climb, plus the rotation's.

        ``a + 1`` for the diagonal family, ``a + 2`` for the monotone one (the last number
        picks the rotation, see :mod:`planning.lattice.sampler`). The one definition of the stream's
        layout used by :func:`~planning.sample_paths` and :class:`~planning.PathObjective`.
        """
        return self.n_entries + (self.path_class == "monotone")

    def targets(self) -> np.ndarray:
        r"""Lower bounds :math:`D_x = \lceil x b / a \rceil` on :math:`Y_x`, ``x = 1..a+1``.

        Used by :func:`catalan.samplers.biased.climb_block`; for a square frame ``D_x = x``, the
        paper's case. A frame with one column (``a = 0``) has the single forced climb ``b``.
        """
        if self.a == 0:
            return np.array([float(self.b)])
        x = np.arange(1, self.a + 2)
        return -((-x * self.b) // self.a).astype(np.float64)

    def min_heights(self) -> np.ndarray:
        r"""The lowest allowed :math:`Y_x` for ``x = 0..a`` in this family (integer array)."""
        if self.path_class == "monotone" or self.a == 0:
            return np.zeros(self.a + 1, dtype=np.int64)
        x = np.arange(self.a + 1)
        return -((-x * self.b) // self.a)

    def to_map(self, points: np.ndarray) -> np.ndarray:
        """Map frame coordinates ``(..., 2)`` (x, y) to map cells ``(..., 2)`` (x, y)."""
        points = np.asarray(points)
        p, q = points[..., 0], points[..., 1]
        u, v = (q, p) if self.side == "below" else (p, q)
        (sx, sy), (gx, gy) = self.start, self.goal
        fx = 1 if gx >= sx else -1
        fy = 1 if gy >= sy else -1
        return np.stack([sx + fx * u, sy + fy * v], axis=-1)

    def transition_free(self, x: np.ndarray | int, y0: np.ndarray, y1: np.ndarray,
                        collision: str) -> np.ndarray:
        """Whether the segment ``(x-1, y0) -> (x, y1)``, ``y1 >= y0``, is free (``1 <= x <= a``).

        The one definition of the swept cells used by every solver (module docstring).
        Runtime complexity: O(1) per segment.

        Examples
        --------
        >>> from planning.maps.grid import GridMap
        >>> frame = Frame.of(GridMap.from_array([[0, 1], [0, 0]]))  # cell (1, 0) blocked
        >>> [bool(frame.transition_free(1, 0, 1, c)) for c in ("node", "staircase", "segment")]
        [True, True, False]
        """
        y0 = np.asarray(y0)
        e0, e1 = swept_extents(np.asarray(y1) - y0, collision)
        return (self.up_free[np.asarray(x) - 1, y0] > e0) & (self.down_free[x, y1] > e1)

    def transition_matrix(self, x: int, collision: str) -> np.ndarray:
        """``ok[y0, y1]``: whether ``(x-1, y0) -> (x, y1)`` is a free segment (``y1 >= y0``).

        Shape ``(b + 1, b + 1)``, false below the diagonal (``y1 < y0``). Cached per frame when
        the whole table has at most 2**25 entries. Runtime complexity: O(b**2).
        """
        table = self._table(collision)
        if table is not None:
            return table[x - 1]
        return self._matrix(x, collision)

    def transition_bytes(self, collision: str) -> bytes | None:
        """The cached table of :meth:`transition_matrix` for all columns as bytes (or None).

        Byte ``(x - 1) (b + 1)**2 + y0 (b + 1) + y1`` is 1 for a free segment; ``None`` when
        the table is too large to cache. For fast look-ups from plain Python.
        """
        key = ("bytes", collision_model(collision))  # the model itself: a name may be reused
        if key not in self._cache:
            table = self.transition_table(collision)
            self._cache[key] = None if table is None else table.tobytes()
        return self._cache[key]

    def transition_table(self, collision: str) -> np.ndarray | None:
        """The cached ``ok[x - 1, y0, y1]`` of :meth:`transition_matrix` for every column, or None.

        ``None`` when the table would have more than 2**25 entries: then a caller checks its
        segments one by one with :meth:`transition_free` (O(1) each) rather than building a
        column's O(b**2) matrix per look-up.
        """
        return self._table(collision)

    def _table(self, collision: str) -> np.ndarray | None:
        key = ("table", collision_model(collision))
        if key not in self._cache:
            if self.a * (self.b + 1) ** 2 > 2**25:
                self._cache[key] = None
            else:
                table = np.empty((self.a, self.b + 1, self.b + 1), dtype=bool)
                for x in range(1, self.a + 1):
                    table[x - 1] = self._matrix(x, collision)
                table.setflags(write=False)
                self._cache[key] = table
        return self._cache[key]

    def _matrix(self, x: int, collision: str) -> np.ndarray:
        ys = np.arange(self.b + 1)
        y0, y1 = ys[:, None], ys[None, :]
        return (y1 >= y0) & self.transition_free(x, y0, np.maximum(y0, y1), collision)

    def final_free(self, y: np.ndarray, collision: str) -> np.ndarray:
        """Whether the final vertical climb from ``(a, y)`` to the goal ``(a, b)`` is free."""
        y = np.asarray(y)
        if not collision_model(collision).final_climb:
            return np.ones(y.shape, dtype=bool)
        return self.up_free[self.a, y] > self.b - y


def free_runs(blocked: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(up, down)`` free-run lengths of a ``[y, x]`` occupancy array, indexed ``[x, y]``.

    ``up[x, y]``: consecutive free cells from ``(x, y)`` upwards (0 if blocked); ``down``
    downwards (see :class:`Frame`).

    Examples
    --------
    >>> up, down = free_runs(np.array([[False, True], [False, False]]))
    >>> up.tolist(), down.tolist()
    ([[2, 1], [0, 1]], [[1, 2], [0, 1]])
    """
    free = ~blocked.T  # [x, y]
    cols, rows = free.shape
    up = np.zeros((cols, rows), dtype=np.int64)
    down = np.zeros((cols, rows), dtype=np.int64)
    run = np.zeros(cols, dtype=np.int64)
    for y in range(rows - 1, -1, -1):
        run = np.where(free[:, y], run + 1, 0)
        up[:, y] = run
    run = np.zeros(cols, dtype=np.int64)
    for y in range(rows):
        run = np.where(free[:, y], run + 1, 0)
        down[:, y] = run
    return up, down
