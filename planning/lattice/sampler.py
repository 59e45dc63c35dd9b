r"""Tree-sampled lattice paths on grids: Parque's Algorithm 1, vectorised over a batch of paths.

Each path is drawn by the sampler of :mod:`catalan.samplers.biased` (one vectorised numpy step
per column for the whole batch, also for a vector of alphas), placed in the :class:`Frame` of the
map (geometry, families and collision models are defined in :mod:`planning.lattice.frame`), and
checked for collisions, all paths at once.

**Rectangles.** For a frame of ``a`` column steps and total climb ``b`` the climbs
:math:`s_1..s_{a+1}` follow the paper's equations with :math:`U_x = b - Y_{x-1}`,
:math:`L_x = \min(\max(0, \lceil x b / a \rceil - Y_{x-1}), U_x)` and
:math:`\lambda_x = r_x ((x-1)/(a+1))^\alpha` (``offset=1``, the default; ``offset=0`` uses
:math:`x/(a+1)`, equation 13). For a square frame (``a = b = N - 1``) this is
exactly the paper (:math:`\max(0, x - Y_{x-1}) = 1 - \mathrm{sgn}(S_x)`), and the climbs are a
Lukasiewicz word of ``N`` nodes with :math:`P_x = (x, t_1 + \dots + t_x)`.

**Monotone family.** The climbs are a word of the diagonal family rotated by ``k`` places,
:math:`s_x = w_{((x - 1 + k) \bmod (a+1)) + 1}`, with ``k = floor(r (a+1))`` from one more
uniform number per path. For a square frame, (word, rotation) pairs and monotone paths are
in bijection by the cycle lemma (Dvoretzky and Motzkin, 1947): each of the
:math:`\binom{2N-2}{N-1}` sequences of ``N`` climbs summing to ``N - 1`` has exactly one
rotation that is a Lukasiewicz word, and its ``N`` rotations are distinct. So the monotone
support is the set of rotations of the word support: every monotone path for ``alpha = 0``;
for ``alpha > 0`` the words have :math:`t_1 = 1` (see :mod:`catalan.samplers.biased`), so only
rotations of those. Alpha keeps its
meaning: a rotation of a word that hugs the diagonal still hugs it (one flat step moves),
and a rotation of an L-shaped word is an axis-parallel Z or L. For non-square frames the
rotations of diagonal-family words are a proper subset of the monotone paths in general
(e.g. ``a = 1, b = 2``: the climbs ``(1, 1)`` are never drawn); the exact solvers of
:mod:`planning.lattice.exact` always cover the full family.

**Random stream.** Paths are drawn in blocks of up to 16384; for a block of ``m`` paths the
sampler draws ``r = rng.random((a + 1, m))`` (``(a + 2, m)`` for ``"monotone"``, the last row
giving the rotations) and uses ``r[x - 1, j]`` for the climb ``s_x`` of path ``j``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np

from catalan.checks import check_size, checked_rng
from catalan.samplers.biased import check_alpha, climb_block, climb_word, factor_table
from planning.lattice.frame import Frame
from planning.lattice.spec import PathSpec

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.maps.grid import GridMap

__all__ = ["PathBatch", "PathResult", "sample_paths"]

_BLOCK_PATHS = 16384
#: Up to this many paths, a plain-Python loop (same floating-point operations, so the same
#: results) beats numpy's per-call overhead.
_SMALL_BATCH = 32


@dataclass(frozen=True, slots=True)
class PathResult:
    """One path: its climbs, nodes, length and feasibility (returned by the exact solvers).

    Attributes
    ----------
    climbs : tuple of int
        The climbs :math:`s_1..s_{a+1}` in the frame (empty when there is no path). Also
        readable as ``t``, the paper's name (an alias kept for older code).
    nodes : tuple of (int, int)
        The map cells of :math:`P_0..P_a`.
    length : float
        Polyline length (``inf`` when there is no path).
    feasible : bool
    reason : str
        ``"ok"``, or why there is no feasible path.
    goal : tuple of int
        The goal cell; :attr:`polyline` appends it when the path ends with a vertical climb.

    Examples
    --------
    >>> p = PathResult((1, 1, 0), ((0, 0), (1, 1), (2, 2)), 2 * 2 ** 0.5, True, "ok", (2, 2))
    >>> p.polyline
    ((0, 0), (1, 1), (2, 2))
    """

    climbs: tuple[int, ...]
    nodes: tuple[tuple[int, int], ...]
    length: float
    feasible: bool
    reason: str
    goal: tuple[int, int]

    @property
    def t(self) -> tuple[int, ...]:
        """Alias of :attr:`climbs` (the paper's notation :math:`t_1..t_N`)."""
        return self.climbs

    @classmethod
    def from_climbs(cls, frame: Frame, climbs: ArrayLike, first: int = -1,
                    length: float | None = None) -> PathResult:
        r"""The path of the climbs :math:`s_1..s_{a+1}` in ``frame``, drawn up to the first ``-1``.

        ``first`` is the 1-based first colliding segment (``-1``: feasible), as in
        :attr:`PathBatch.first_collision`. The nodes and the default ``length`` cover the
        drawn climbs, those before the first negative entry (a path stopped at its first
        collision has ``-1`` from there on): ``length`` defaults to the sum of
        :math:`\sqrt{1 + s_x^2}` over the drawn segments plus the final climb if drawn. Pass
        the length already known (e.g. a sampler's sum) to keep it bit for bit.
        Runtime complexity: O(a).

        Examples
        --------
        >>> from planning.maps.grid import GridMap
        >>> frame = Frame.of(GridMap.from_array(np.zeros((3, 3), dtype=bool)))
        >>> PathResult.from_climbs(frame, [1, 1, 0]).nodes
        ((0, 0), (1, 1), (2, 2))
        >>> p = PathResult.from_climbs(frame, [2, -1, -1], first=2)
        >>> p.nodes, p.length == 5 ** 0.5, p.reason
        (((0, 0), (1, 2)), True, 'collides at segment 2')
        """
        arr = np.asarray(climbs)
        t = tuple(int(v) for v in arr)
        negative = np.flatnonzero(arr < 0)
        drawn = int(negative[0]) if negative.size else arr.size  # climbs drawn
        rises = arr[: min(drawn, frame.a)]
        heights = np.zeros(rises.size + 1, dtype=np.int64)
        np.cumsum(rises, dtype=np.int64, out=heights[1:])
        pts = frame.to_map(np.stack([np.arange(heights.size), heights], axis=-1))
        if length is None:
            final = arr[frame.a] if drawn > frame.a else 0.0
            length = float(np.sqrt(1.0 + rises.astype(np.float64) ** 2).sum() + final)
        feasible = first < 0
        reason = "ok" if feasible else f"collides at segment {first}"
        return cls(t, tuple((int(p[0]), int(p[1])) for p in pts), float(length), feasible,
                   reason, frame.goal)

    @property
    def polyline(self) -> tuple[tuple[int, int], ...]:
        """The vertices of the drawn path: the nodes, then (if feasible) the goal if not last."""
        if self.feasible and self.nodes and self.nodes[-1] != self.goal:
            return (*self.nodes, self.goal)
        return self.nodes


@dataclass(frozen=True, eq=False)
class PathBatch:
    """A batch of sampled paths (the result of :func:`sample_paths`); read-only arrays.

    Attributes
    ----------
    climbs : ndarray of int64, shape (B, a + 1)
        The climbs per path in the frame (for ``side="below"`` the horizontal runs per row).
        With ``stopped`` true, entries from the first colliding one on are ``-1`` (not drawn,
        as Algorithm 1 stops there). Also readable as ``t`` (the paper's name, an alias).
    alpha : ndarray of float, shape (B,)
    feasible : ndarray of bool, shape (B,)
    first_collision : ndarray of int, shape (B,)
        The 1-based index ``x`` of the first colliding segment :math:`P_{x-1} P_x`
        (``a + 1`` for the final climb), ``-1`` for feasible paths.
    lengths : ndarray of float, shape (B,)
        Polyline length of the whole path, or with ``stopped`` of the collision-free prefix.
    collisions : ndarray of int, shape (B,), or None
        Number of colliding segments when the paths were completed (``stopped`` false).
    frame : Frame
    collision : str
    stopped : bool

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> grid = GridMap.from_array(np.zeros((5, 5), dtype=bool))
    >>> batch = sample_paths(grid, 50.0, size=2, rng=1)
    >>> batch.climbs.tolist(), batch.feasible.tolist()
    ([[1, 1, 1, 1, 0], [1, 1, 1, 1, 0]], [True, True])
    >>> batch.nodes[0].tolist()
    [[0, 0], [1, 1], [2, 2], [3, 3], [4, 4]]
    """

    climbs: np.ndarray
    alpha: np.ndarray
    feasible: np.ndarray
    first_collision: np.ndarray
    lengths: np.ndarray
    collisions: np.ndarray | None
    frame: Frame
    collision: str
    stopped: bool

    @property
    def t(self) -> np.ndarray:
        """Alias of :attr:`climbs` (the paper's notation)."""
        return self.climbs

    @property
    def size(self) -> int:
        """Number of paths ``B``."""
        return int(self.climbs.shape[0])

    @property
    def nodes(self) -> np.ndarray:
        """Map cells of :math:`P_0..P_a`, shape ``(B, a + 1, 2)``; ``-1`` where not drawn.

        Computed on access, O(B a).
        """
        t = self.climbs
        heights = np.zeros(t.shape, dtype=np.int64)
        np.cumsum(np.maximum(t[:, :-1], 0), axis=1, out=heights[:, 1:])
        xs = np.broadcast_to(np.arange(t.shape[1]), t.shape)
        pts = self.frame.to_map(np.stack([xs, heights], axis=-1))
        if self.stopped:
            drawn = np.arange(t.shape[1])[None, :] < np.where(
                self.first_collision < 0, t.shape[1], self.first_collision)[:, None]
            pts = np.where(drawn[..., None], pts, -1)
        return pts

    def path(self, i: int) -> PathResult:
        """Path ``i`` as a :class:`PathResult` (its nodes as in :attr:`nodes`; O(a), row ``i`` only)."""
        return PathResult.from_climbs(self.frame, self.climbs[i], int(self.first_collision[i]),
                                      float(self.lengths[i]))


@lru_cache(maxsize=4)
def _cached_frame(grid: GridMap, side: str, path_class: str, start: Any, goal: Any) -> Frame:
    return Frame.of(grid, side=side, path_class=path_class, start=start, goal=goal)


def cached_frame(grid: GridMap, side: str, path_class: str, start: Any, goal: Any) -> Frame:
    """:meth:`Frame.of`, cached for the last few maps (frames hold derived tables).

    Internal to :mod:`planning` (used by the objective, the exact solvers and the study).
    """
    try:
        return _cached_frame(grid, side, path_class,
                             None if start is None else tuple(start),
                             None if goal is None else tuple(goal))
    except TypeError:  # unhashable arguments: let Frame.of report them
        return Frame.of(grid, side=side, path_class=path_class, start=start, goal=goal)


#: The options of :class:`~planning.PathSpec` the sampler uses (the others concern the objective).
SAMPLER_OPTIONS = ("start", "goal", "side", "path_class", "collision", "offset")


def sample_paths(
    grid: GridMap,
    alpha: float | ArrayLike,
    spec: PathSpec | None = None,
    *,
    size: int,
    rng: np.random.Generator | int | None = None,
    stop_at_collision: bool = True,
    **options: Any,
) -> PathBatch:
    """Draw ``size`` paths from start to goal with Parque's sampler and check them for collisions.

    Parameters
    ----------
    grid : GridMap
    alpha : float or array_like of float
        Curvature preference ``>= 0``, broadcast to ``(size,)`` (one alpha per path).
    size : int
        Number of paths.
    rng : numpy.random.Generator or int or None, optional
        Passed to :func:`numpy.random.default_rng` (module docstring: order of use).
    spec : PathSpec, optional
        What a path is (:class:`planning.PathSpec`): the sampler uses its query, side, path
        class, collision model and offset. The keyword options below override them.
    side : {"above", "below"}, optional
    collision : {"segment", "node", "staircase"}, optional
        ``"node"`` is the paper's Algorithm 1; see :mod:`planning.lattice.frame`.
    path_class : {"diagonal", "monotone"}, optional
        The paths drawn (:mod:`planning.lattice.frame`); ``family`` is its old name.
    start, goal : tuple of int, optional
        Override the grid's cells; any quadrant (handled by reflection).
    stop_at_collision : bool, optional
        True: as Algorithm 1, a path ends at its first collision (climbs after it are ``-1``);
        False: complete every path and count its colliding segments.
    offset : {1, 0}, optional
        The reading of the sampler's index: 1 (default) :math:`((x-1)/(a+1))^\alpha`, 0
        :math:`(x/(a+1))^\alpha` (equation 13); see :mod:`catalan.samplers.biased`.

    Returns
    -------
    PathBatch

    Raises
    ------
    PathOptionError
        For an unknown side, collision model or path class or a bad start/goal.
    TypeError, ValueError
        For a bad ``size`` or ``alpha`` (see :func:`catalan.sample_lukasiewicz`).

    Notes
    -----
    Runtime complexity: O(size (a + 1)): ``a + 1`` vectorised steps (sampling and checking
    fused, column by column) per block of 16384 paths, ending early once every path of a block
    has collided; about 1 to 1.7 million paths per second at ``N = 50`` on one core (see
    ``benchmarks/bench_paths.py``). Batches of at most 32 paths run a plain-Python loop of the
    same operations instead (identical results, less overhead).

    Reference: V. Parque, "Learning Obstacle-Avoiding Lattice Paths using Swarm Heuristics:
    Exploring the Bijection to Ordered Trees", Algorithm 1 and equations 5-12.

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> grid = GridMap.from_text('''
    ... ........
    ... ........
    ... ........
    ... ...##...
    ... ...##...
    ... ...##...
    ... ........
    ... ........
    ... ''')
    >>> batch = sample_paths(grid, [0.0, 0.1, 1.0, 50.0], size=4, rng=0)
    >>> batch.feasible.tolist(), batch.first_collision.tolist()
    ([True, True, False, False], [-1, -1, 3, 3])
    >>> batch.path(1).polyline
    ((0, 0), (1, 1), (2, 6), (3, 7), (4, 7), (5, 7), (6, 7), (7, 7))
    >>> batch.climbs[3].tolist()  # alpha = 50 hugs the diagonal and stops in the block
    [1, 1, -1, -1, -1, -1, -1, -1]
    """
    spec = PathSpec.for_call("sample_paths", spec, options, SAMPLER_OPTIONS)
    collision, offset = spec.collision, spec.offset
    frame = cached_frame(grid, spec.side, spec.path_class, spec.start, spec.goal)
    k = check_size(size, "size")
    alphas = check_alpha(alpha)
    try:
        alphas = np.ascontiguousarray(np.broadcast_to(alphas, (k,)))
    except ValueError:
        msg = f"alpha of shape {alphas.shape} does not broadcast to size ({k},)"
        raise ValueError(msg) from None
    gen = checked_rng(rng)
    n = frame.n_entries
    rows = frame.uniforms_per_path
    t = np.empty((n, k), dtype=np.int64)  # entry-major; exposed as the (k, n) view t.T
    first = np.empty(k, dtype=np.int64)
    lengths = np.empty(k)
    counts = np.empty(k, dtype=np.int64)
    for lo in range(0, k, _BLOCK_PATHS):
        hi = min(k, lo + _BLOCK_PATHS)
        r = gen.random((rows, hi - lo))
        climbs, checker = sample_and_check(frame, alphas[lo:hi], r, collision,
                                           stop=stop_at_collision, offset=offset)
        t[:, lo:hi] = climbs
        first[lo:hi], lengths[lo:hi], counts[lo:hi] = (
            checker.first, checker.length, checker.count)
    for arr in (t, first, lengths, counts, alphas):
        arr.setflags(write=False)
    return PathBatch(t.T, alphas, first < 0, first, lengths,
                     None if stop_at_collision else counts, frame, collision, stop_at_collision)


def draw_climbs(frame: Frame, alphas: np.ndarray, r: np.ndarray,
                on_row: Any = None, *, offset: int = 1, factors: Any = None) -> np.ndarray:
    """The climbs ``(a + 1, m)`` (float, integer valued) for the uniforms ``r`` (module docstring).

    ``r`` has ``a + 1`` rows (``a + 2`` for the monotone family) and is overwritten. ``on_row``
    is passed to :func:`catalan.samplers.biased.climb_block` (diagonal family only).
    ``factors`` is a ready ``(table, index)`` of factors (an encoding's,
    :meth:`planning.lattice.encodings.Encoding.lambdas`), else they are the paper's for ``alphas``
    and ``offset``.
    """
    n = frame.n_entries
    table, index = factor_table(n, n, alphas, offset) if factors is None else factors
    words = climb_block(r[:n], frame.targets(), frame.b, table, index, on_row)
    if frame.path_class == "monotone" and n > 1:
        shift = np.minimum(np.floor(r[n] * n), n - 1).astype(np.int64)
        order = (np.arange(n)[:, None] + shift[None, :]) % n
        words = np.take_along_axis(words, order, axis=0)
    return words


def sample_and_check(frame: Frame, alphas: np.ndarray, r: np.ndarray, collision: str, *,
                     stop: bool, offset: int = 1, factors: Any = None) -> tuple[np.ndarray, Any]:
    """Draw the climbs for ``r`` and check them; fused column by column for the diagonal family.

    With ``stop`` and the diagonal family, sampling ends as soon as every path of the block has
    collided (the uniforms are drawn beforehand, so the stream does not depend on it). Returns
    the climbs (``-1`` after a path's first collision when ``stop``) and the checker.
    """
    if r.shape[1] <= _SMALL_BATCH:
        return _plain_block(frame, alphas, r, collision, stop=stop, offset=offset,
                            factors=factors)
    checker = _Checker(frame, collision, r.shape[1], stop=stop)
    if frame.path_class == "monotone":
        climbs = draw_climbs(frame, alphas, r, offset=offset, factors=factors)
        for x in range(1, frame.a + 2):
            checker.column(x, climbs[x - 1])
        return climbs, checker
    climbs = draw_climbs(frame, alphas, r, on_row=lambda i, row: checker.column(i + 1, row),
                         offset=offset, factors=factors)
    if checker.columns_done < frame.a + 1:  # stopped early: every path has collided
        climbs[checker.columns_done:] = -1.0
    return climbs[: frame.a + 1], checker


@dataclass
class _Outcome:
    first: np.ndarray
    length: np.ndarray
    count: np.ndarray


def _plain_block(frame: Frame, alphas: np.ndarray, r: np.ndarray, collision: str, *,
                 stop: bool, offset: int = 1, factors: Any = None) -> tuple[np.ndarray, _Outcome]:
    """:func:`sample_and_check` one path at a time in plain Python, for small batches.

    The climbs by :func:`catalan.samplers.biased.climb_word`, the plain-Python twin of the
    vectorised loop (the factors come from the same table), so the results are identical.
    """
    n, m = frame.n_entries, r.shape[1]
    a, b = frame.a, frame.b
    table, index = factor_table(n, n, alphas, offset) if factors is None else factors
    targets = frame.targets().tolist()
    seglen = np.sqrt(1.0 + np.arange(b + 1, dtype=np.float64) ** 2).tolist()
    flat = frame.transition_bytes(collision)  # the whole table as bytes, if it is cached
    columns = np.arange(1, a + 1)
    side2 = (b + 1) * (b + 1)
    final = frame.final_free(np.arange(b + 1), collision).tolist()
    climbs = np.empty((n, m))
    first = np.full(m, -1, dtype=np.int64)
    length = np.zeros(m)
    count = np.zeros(m, dtype=np.int64)
    for j in range(m):
        col = 0 if index is None else int(index[j])
        fac = table[:, col].tolist()
        rj = r[:, j].tolist()
        word = climb_word(rj, targets, b, fac)
        if frame.path_class == "monotone" and n > 1:
            k = min(math.floor(rj[n] * n), n - 1)
            word = word[k:] + word[:k]
        free = None
        if flat is None:  # no cached table: the path's a segments checked in one O(a) step
            rises = np.asarray(word[:a], dtype=np.int64)
            heights = np.cumsum(rises)
            below = heights - rises
            free = frame.transition_free(columns, below, heights, collision).tolist()
        yy, total, bad, dead = 0, 0.0, 0, False
        for x in range(1, a + 2):
            t = word[x - 1]
            if x <= a:
                if free is None:
                    ok = flat[(x - 1) * side2 + yy * (b + 1) + yy + t] != 0
                else:
                    ok = free[x - 1]
                seg = seglen[t]
            else:
                ok = final[yy]
                seg = float(t)
            yy += t
            if not ok:
                bad += 1
                if not dead:
                    first[j] = x
                    dead = True
            if stop and dead:
                word[x - 1:] = [-1] * (n - x + 1)
                break
            total += seg
        climbs[:, j] = word
        length[j] = total
        count[j] = bad
    return climbs, _Outcome(first, length, count)


class _Checker:
    """Column-by-column collision check of ``m`` paths: one vectorised step per column.

    Each segment is looked up in :meth:`Frame.transition_matrix` (the shared geometry).
    ``length`` is each path's length, or with ``stop`` that of its collision-free prefix;
    ``count`` the colliding segments (with ``stop``: up to the first collision).
    """

    def __init__(self, frame: Frame, collision: str, m: int, *, stop: bool) -> None:
        self.frame, self.collision, self.stop = frame, collision, stop
        self.seglen = np.sqrt(1.0 + np.arange(frame.b + 1, dtype=np.float64) ** 2)
        self.y = np.zeros(m, dtype=np.int64)
        self.rise = np.empty(m, dtype=np.int64)
        self.idx = np.empty(m, dtype=np.int64)
        self.ok = np.empty(m, dtype=bool)
        self.bad = np.empty(m, dtype=bool)
        self.newly = np.empty(m, dtype=bool)
        self.dead = np.zeros(m, dtype=bool)  # collided at or before the current column
        self.seg = np.empty(m)
        self.first = np.full(m, -1, dtype=np.int64)
        self.count = np.zeros(m, dtype=np.int64)
        self.length = np.zeros(m)
        self.columns_done = 0
        self.table = frame.transition_table(collision)  # None: segments checked one by one

    def column(self, x: int, row: np.ndarray) -> bool:
        """Check segment ``x`` (``a + 1``: the final climb) given the climbs ``row``.

        Returns whether any path is still alive (always true without ``stop``).
        """
        frame, b = self.frame, self.frame.b
        np.copyto(self.rise, row, casting="unsafe")
        if x <= frame.a:
            if self.table is None:  # O(m), not the column's O(b**2) matrix
                below = self.y.copy()
                np.add(self.y, self.rise, out=self.y)
                np.copyto(self.ok, frame.transition_free(x, below, self.y, self.collision))
            else:
                np.multiply(self.y, b + 1, out=self.idx)
                np.add(self.y, self.rise, out=self.y)
                np.add(self.idx, self.y, out=self.idx)
                np.take(self.table[x - 1].ravel(), self.idx, out=self.ok)
            np.take(self.seglen, self.rise, out=self.seg)
        else:  # the final climb in column a, from (a, Y_a) to the goal (a, b)
            np.copyto(self.ok, frame.final_free(self.y, self.collision))
            np.copyto(self.seg, row)
        np.logical_not(self.ok, out=self.bad)
        np.greater(self.bad, self.dead, out=self.newly)
        np.putmask(self.first, self.newly, x)
        np.logical_or(self.dead, self.bad, out=self.dead)
        if self.stop:
            np.putmask(row, self.dead, -1.0)
            np.putmask(self.seg, self.dead, 0.0)
            np.add(self.count, self.newly, out=self.count)
        else:
            np.add(self.count, self.bad, out=self.count)
        np.add(self.length, self.seg, out=self.length)
        self.columns_done = x
        return not (self.stop and self.dead.all())
