r"""The geometry shared by the path sampler and the exact solvers: frames, families, swept cells.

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

**Families.** ``"diagonal"`` (the paper): every node lies weakly on the ``side`` of the straight
line from start to goal, :math:`a Y_x \ge b x` in the frame. For a square frame the climbs are
then exactly the Lukasiewicz words of ``N = a + 1`` nodes (:math:`C_{N-1}` paths); for an
``a x b`` frame they are the rational ballot paths (:math:`\binom{a+b}{a}/(a+b)` of them when
``gcd(a, b) = 1``). ``"monotone"``: every sequence of climbs, i.e. every weak composition of
``b`` into the ``a + 1`` columns (:math:`\binom{a+b}{a}` paths, all monotone lattice paths).
``side`` then only chooses whether columns (``"above"``) or rows (``"below"``) carry the climbs.

**Collision models** for the segment from :math:`P_{x-1} = (x-1, y_0)` to :math:`P_x = (x, y_1)`,
rise :math:`h = y_1 - y_0`; each model checks the run of rows :math:`[y_0, y_0 + e_0]` in column
``x - 1`` and :math:`[y_1 - e_1, y_1]` in column ``x`` (:func:`swept_extents`):

- ``"node"`` (Algorithm 1 of the paper): only the node :math:`P_x` (:math:`e_1 = 0`, and
  :math:`e_0 = -1`: nothing in column ``x - 1``);
- ``"staircase"`` (the lattice path, up first): :math:`e_0 = h`, :math:`e_1 = 0`;
- ``"segment"`` (every cell whose *closed* unit square, centred on the cell's integer
  coordinates, meets the segment; no corner cutting): :math:`e_0 = e_1 = \lfloor (h+1)/2 \rfloor`.
  The segment is in column ``x - 1`` for the first half of its run, where it rises
  :math:`h/2`, touching rows up to :math:`\lfloor y_0 + h/2 + 1/2 \rfloor`; symmetrically in
  column ``x``. A diagonal step thus also needs its two side neighbours free.

The final vertical climb checks column ``a`` rows :math:`[Y_a, b]` under ``"staircase"`` and
``"segment"``; under ``"node"`` only the goal, which is free by construction.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planning._checks import check_choice, check_free_cell, parse_cell
from planning.errors import InvalidCell, PathOptionError
from planning.maps.grid import GridMap, check_grid

__all__ = [
    "COLLISIONS",
    "FAMILIES",
    "PATH_CLASSES",
    "SIDES",
    "Frame",
    "PathOptionError",
    "check_query",
    "path_class_arg",
    "swept_extents",
]

COLLISIONS = ("node", "staircase", "segment")
SIDES = ("above", "below")
#: The path classes: ``"diagonal"`` (the paper: the nodes stay on one side of the diagonal) and
#: ``"monotone"`` (every monotone lattice path); see the module docstring.
PATH_CLASSES = ("diagonal", "monotone")
#: Old name of :data:`PATH_CLASSES` (kept for older code; "family" means a Catalan family in
#: :mod:`catalan`).
FAMILIES = PATH_CLASSES


#: Old name of :func:`planning._checks.check_choice`, kept for code written against it.
_choose = check_choice


def path_class_arg(path_class: str | None = None, family: str | None = None) -> str:
    """The path class given as ``path_class`` or by its old keyword ``family`` (default diagonal).

    Every function that takes ``path_class=`` also takes ``family=``, its old name.

    Raises
    ------
    PathOptionError
        For an unknown class, or two different values under both names.

    Examples
    --------
    >>> path_class_arg(), path_class_arg("monotone"), path_class_arg(family="monotone")
    ('diagonal', 'monotone', 'monotone')
    """
    if path_class is not None and family is not None and path_class != family:
        msg = f"path_class={path_class!r} and its old name family={family!r} disagree; give one"
        raise PathOptionError(msg)
    value = path_class if path_class is not None else family
    return check_choice("path class", "diagonal" if value is None else value, PATH_CLASSES)


def swept_extents(rise: np.ndarray, collision: str) -> tuple[np.ndarray, np.ndarray]:
    """The extents ``(e0, e1)`` of the row runs a segment of rise ``h`` sweeps (module docstring).

    Examples
    --------
    >>> h = np.arange(5)
    >>> [e.tolist() for e in swept_extents(h, "segment")]
    [[0, 1, 1, 2, 2], [0, 1, 1, 2, 2]]
    >>> [e.tolist() for e in swept_extents(h, "staircase")]
    [[0, 1, 2, 3, 4], [0, 0, 0, 0, 0]]
    >>> [e.tolist() for e in swept_extents(h, "node")]
    [[-1, -1, -1, -1, -1], [0, 0, 0, 0, 0]]
    """
    rise = np.asarray(rise)
    if collision == "segment":
        e = (rise + 1) // 2
        return e, e
    zero = np.zeros_like(rise)
    if collision == "staircase":
        return rise, zero
    if collision == "node":
        return zero - 1, zero  # -1: nothing to check in column x - 1
    check_choice("collision model", collision, COLLISIONS)
    raise AssertionError  # pragma: no cover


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
        ``path_class`` is also readable as ``family`` (its old name).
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
        up, down = _free_runs(box)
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
        """Old name of :attr:`path_class`."""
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
        key = ("bytes", collision)
        if key not in self._cache:
            table = self._table(collision)
            self._cache[key] = None if table is None else table.tobytes()
        return self._cache[key]

    def _table(self, collision: str) -> np.ndarray | None:
        key = ("table", collision)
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
        if collision == "node":
            return np.ones(y.shape, dtype=bool)
        return self.up_free[self.a, y] > self.b - y


def check_query(grid: GridMap, start: Any, goal: Any, *, origin: str = "bottom"
                ) -> tuple[tuple[int, int], tuple[int, int], None]:
    """Parse and check ``start`` and ``goal`` (default: the map's query): the query contract.

    A cell outside the map or on a blocked cell is bad input, whichever function is asked:
    :class:`~planning.errors.InvalidCell` (an unreachable goal, by contrast, is an outcome the
    planners report as ``feasible=False``). With ``origin="top"`` the given cells count rows
    from the top, as Moving AI files do (``y`` becomes ``H - 1 - y``); the returned cells are in
    the maps' convention, ``y = 0`` the bottom row. The third entry is always None (kept for
    callers of the old signature, which returned a problem sentence there).

    Raises
    ------
    InvalidCell
        If a cell is not a pair of integers, outside the map or blocked.
    MapTypeError
        If ``grid`` is not a :class:`~planning.GridMap`.

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> grid = GridMap.from_text("..\\n#.")
    >>> check_query(grid, (1, 0), (0, 1))
    ((1, 0), (0, 1), None)
    >>> check_query(grid, (1, 0), (0, 0), origin="top")  # (0, 0) from the top is (0, 1)
    ((1, 1), (0, 1), None)
    >>> check_query(grid, None, None)
    Traceback (most recent call last):
    ...
    planning.errors.InvalidCell: start (0, 0) is a blocked cell
    """
    check_grid(grid)
    origin = check_choice("origin", origin, ("bottom", "top"))
    cells = []
    for what, cell, default in (("start", start, grid.start), ("goal", goal, grid.goal)):
        if cell is None:
            cells.append(check_free_cell(what, default, grid.blocked))
            continue
        x, y = parse_cell(what, cell)
        if origin == "top":
            if not 0 <= y < grid.height:
                msg = (f"{what} {(x, y)} is outside the map; with origin='top' y must be in "
                       f"0..{grid.height - 1}")
                raise InvalidCell(msg)
            y = grid.height - 1 - y
        cells.append(check_free_cell(what, (x, y), grid.blocked))
    return cells[0], cells[1], None


def _free_runs(blocked: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(up, down)`` free-run lengths, indexed ``[x, y]`` (see :class:`Frame`)."""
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
