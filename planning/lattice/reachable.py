r"""The reachable set and the feasibility-preserving tree sampler: every draw is collision free.

**The reachable table.** For a :class:`~planning.lattice.frame.Frame` (start ``(0, 0)``, goal
``(a, b)``), a path class and a collision model, node ``(x, y)`` is *reachable* when some
collision-free path of the class goes from it to the goal:

.. math::

    R_a(y) = [y \ge m_a] \wedge \mathrm{final}(y), \qquad
    R_{x-1}(y_0) = [y_0 \ge m_{x-1}] \wedge
        \exists\, y_1 \ge y_0 : \mathrm{free}_x(y_0, y_1) \wedge R_x(y_1),

with :math:`m_x` the class's lowest height in column ``x`` (:meth:`Frame.min_heights`:
:math:`\lceil x b / a \rceil` for the diagonal class, 0 for the monotone one),
:math:`\mathrm{free}_x` the segment test of :meth:`Frame.transition_matrix` and
:math:`\mathrm{final}` the final climb's (:meth:`Frame.final_free`; the diagonal class ends at
``y = b``). One backward pass, O(a b**2) time (one vectorised ``(b+1) x (b+1)`` step per
column, a few milliseconds for a 50 x 50 map) and O(a b) memory for the table; the allowed
transitions are then stored column by column in compressed rows (at most
``a (b + 1)(b + 2) / 2`` entries). :func:`reachable_table` caches the table per frame and
collision model, and frames are cached per (map, side, class, start, goal), so a study or a
route computes it once per map and specification.

**The sampler.** The paper draws climb ``x`` as :math:`s_x = \lfloor L_x + \lambda_x
(U_x - L_x) + \frac12 \rfloor`, i.e. it picks the element of rank
:math:`\lfloor \lambda_x (k - 1) + \frac12 \rfloor` of the ``k = U_x - L_x + 1`` heights
:math:`Y_{x-1} + L_x, \dots, Y_{x-1} + U_x` (the same integer; the two roundings agree).
The restricted sampler makes the same pick among the *allowed* heights only,

.. math::

    A_x(y_0) = \{\, y_1 \in [y_0, b] : \mathrm{free}_x(y_0, y_1) \wedge R_x(y_1) \,\},
    \qquad Y_x = \text{the element of rank }
        \lfloor \lambda_x (|A_x(Y_{x-1})| - 1) + \tfrac12 \rfloor \text{ of } A_x(Y_{x-1}),

and ends with the forced final climb :math:`b - Y_a`. Where nothing is blocked
:math:`A_x(y_0)` is exactly the paper's range, so the draw is the paper's; elsewhere the
lambdas keep their meaning (small: the lowest allowed height, large: the highest).

**Every lambda vector yields a feasible path (proof sketch).** Suppose :math:`R_0(0)` holds.
Invariant: :math:`R_{x-1}(Y_{x-1})`. It holds for ``x = 1``. If it holds at ``x``, the
definition of :math:`R_{x-1}` gives some :math:`y_1` in :math:`A_x(Y_{x-1})`, so the set is not
empty; every rank :math:`\lfloor \lambda (k-1) + \frac12 \rfloor` with
:math:`\lambda \in [0, 1]` lies in :math:`[0, k-1]`, so a height is picked, the segment to it is
free, and :math:`R_x(Y_x)` holds. At ``x = a``, :math:`R_a(Y_a)` says the final climb is free
and :math:`Y_a \ge m_a`; every :math:`Y_x \ge m_x`, so the climbs form a word of the class
(for a square frame and the diagonal class, a Lukasiewicz word) and every segment is collision
free. Conversely every feasible path is drawn by some lambda vector (pick
:math:`\lambda_x = j / (k - 1)` for its rank ``j``), so the sampler's support under the
encodings of :mod:`planning.lattice.encodings` that set the lambdas freely is exactly the feasible
words. When :math:`R_0(0)` fails the class has no feasible path at all; the sampler then
uses the paper's unrestricted ranges (and every path collides).

**Following target heights.** :meth:`ReachableTable.follow` decodes target heights instead
of lambdas: each column takes the allowed height nearest to its target. The same invariant
makes every output feasible, and every feasible path is decoded from its own heights, so the
targets too reach exactly the feasible paths. The ``reachable-knots`` encoding
(:mod:`planning.lattice.encodings`) sets the targets by ten interpolated knots.

Cost: O(a) vectorised steps per batch of paths (one gather per column), after the table.

Examples
--------
>>> import numpy as np
>>> from planning.maps.grid import GridMap
>>> from planning.lattice.frame import Frame
>>> from planning.lattice.sampler import sample_paths
>>> grid = GridMap.from_text('''
... ......
... ......
... ..##..
... ..##..
... ......
... ......
... ''')
>>> table = reachable_table(Frame.of(grid), "segment")
>>> table.feasible, table.reach[1].astype(int).tolist()  # column 1: only y >= 3 gets round
(True, [0, 0, 0, 1, 1, 1])
>>> alphas = [0.0, 1.0, 5.0, 50.0]
>>> sample_paths(grid, alphas, size=4, rng=0).feasible.tolist()  # the paper's sampler
[True, False, False, False]
>>> batch = sample_reachable(grid, alphas, size=4, rng=0)
>>> batch.feasible.tolist(), batch.climbs[3].tolist()
([True, True, True, True], [3, 2, 0, 0, 0, 0])
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np

from catalan.checks import check_size
from catalan.samplers.biased import check_alpha, factor_table
from planning._checks import check_choice
from planning._jit import njit
from planning.lattice.collision import COLLISIONS
from planning.lattice.frame import Frame
from planning.lattice.sampler import SAMPLER_OPTIONS, PathBatch, cached_frame
from planning.lattice.spec import PathSpec

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.maps.grid import GridMap

__all__ = ["ReachableTable", "check_climbs", "path_lengths", "reachable_table", "sample_reachable"]

_BLOCK_PATHS = 16384
#: Above this many allowed transitions over all columns, the compressed rows are rebuilt per
#: call instead of kept (a long leg on a large map).
_MAX_CACHED_ENTRIES = 2**25


@dataclass(frozen=True, eq=False)
class ReachableTable:
    """The reachable heights of a frame under a collision model, and the restricted sampler.

    Built by :func:`reachable_table` (module docstring for the definitions).

    Attributes
    ----------
    frame : Frame
    collision : str
    reach : ndarray of bool, shape (a + 1, b + 1)
        ``reach[x, y]``: a collision-free path of the class goes from ``(x, y)`` to the goal.
        Read-only.
    """

    frame: Frame
    collision: str
    reach: np.ndarray
    _rows: dict = field(default_factory=dict, repr=False)

    @property
    def feasible(self) -> bool:
        """Whether the class has a collision-free path from the start at all (``reach[0, 0]``)."""
        return bool(self.reach[0, 0])

    def allowed(self, x: int) -> np.ndarray:
        """``ok[y0, y1]``: the heights the sampler may step to in column ``x`` (``1 <= x <= a``).

        The free segments into reachable heights (:math:`A_x(y_0)`), or, on a map without a
        feasible path, the class's unrestricted range. Shape ``(b + 1, b + 1)``; O(b**2).
        """
        frame = self.frame
        if self.feasible:
            return frame.transition_matrix(x, self.collision) & self.reach[x][None, :]
        ys = np.arange(frame.b + 1)
        low = max(int(frame.min_heights()[x]), 0)
        return (ys[None, :] >= ys[:, None]) & (ys[None, :] >= low)

    def _column(self, x: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Compressed rows of :meth:`allowed`: ``(start, count, heights)`` for column ``x``."""
        rows = self._rows.get(x)
        if rows is not None:
            return rows
        rows_of, heights = np.nonzero(self.allowed(x))
        count = np.bincount(rows_of, minlength=self.frame.b + 1)
        start = np.concatenate([[0], np.cumsum(count)[:-1]])
        rows = (start, count, heights)
        frame = self.frame
        if frame.a * (frame.b + 1) * (frame.b + 2) // 2 <= _MAX_CACHED_ENTRIES:
            self._rows[x] = rows
        return rows

    def climbs(self, lam: np.ndarray) -> np.ndarray:
        r"""The climbs drawn for the lambdas ``lam`` (``(n, m)`` or more rows, values in [0, 1]).

        Row ``x - 1`` of ``lam`` sets climb ``x`` of each of the ``m`` paths (module
        docstring); the last climb is forced, so only rows ``0 .. a - 1`` are read.
        Returns int64 ``(a + 1, m)``. On a feasible table every column of the result is a
        collision-free path of the class. Runtime complexity: O(a m) after the table.

        Examples
        --------
        >>> import numpy as np
        >>> from planning.maps.grid import GridMap
        >>> from planning.lattice.frame import Frame
        >>> grid = GridMap.from_text("...\n.#.\n...")  # the centre is blocked
        >>> table = reachable_table(Frame.of(grid, path_class="monotone"), "node")
        >>> lam = np.array([[0.0, 0.5, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
        >>> table.climbs(lam).T.tolist()  # column 1 may rise 0 or 2, not 1
        [[0, 0, 2], [2, 0, 0], [2, 0, 0]]
        """
        frame = self.frame
        m = lam.shape[1]
        out = np.empty((frame.a + 1, m), dtype=np.int64)
        y = np.zeros(m, dtype=np.int64)
        for x in range(1, frame.a + 1):
            start, count, heights = self._column(x)
            k = count[y]
            rank = np.floor(lam[x - 1] * (k - 1) + 0.5).astype(np.int64)
            np.clip(rank, 0, np.maximum(k - 1, 0), out=rank)
            nxt = heights[np.minimum(start[y] + rank, heights.size - 1)] if heights.size else y
            out[x - 1] = nxt - y
            y = nxt
        out[frame.a] = frame.b - y
        return out


    def follow(self, targets: np.ndarray) -> np.ndarray:
        r"""The climbs of the path that follows the target heights as closely as it can.

        ``targets`` is ``(a, m)`` (or more rows; row ``x - 1`` is the target height of column
        ``x``, any real numbers). From :math:`Y_0 = 0`, each column takes the allowed height
        (:math:`A_x(Y_{x-1})`, module docstring) nearest to its target, the lower one on a tie;
        the last climb is forced. The same invariant as :meth:`climbs` makes every result a
        collision-free path of the class on a feasible table, and every feasible path is the
        result for its own heights as targets (its next height is allowed, at distance 0), so
        the targets reach exactly the feasible paths. Returns int64 ``(a + 1, m)``.
        Runtime complexity: O(a m) after the table (two ``(b + 1) x (b + 1)`` look-up tables
        per column, built once and cached).

        Examples
        --------
        >>> import numpy as np
        >>> from planning.maps.grid import GridMap
        >>> from planning.lattice.frame import Frame
        >>> grid = GridMap.from_text("...\n.#.\n...")  # the centre is blocked
        >>> table = reachable_table(Frame.of(grid, path_class="monotone"), "node")
        >>> table.follow(np.array([[0.9, 1.2], [2.0, 1.0]])).T.tolist()  # 1 is blocked
        [[0, 2, 0], [2, 0, 0]]
        """
        frame = self.frame
        a, b = frame.a, frame.b
        clipped = np.minimum(np.maximum(np.asarray(targets[:a], dtype=np.float64), 0.0), float(b))
        stacked = self._stacked()
        if stacked is not None:
            return _follow_kernel(stacked[0], stacked[1], np.ascontiguousarray(clipped), b)
        m = clipped.shape[1]
        out = np.empty((a + 1, m), dtype=np.int64)
        y = np.zeros(m, dtype=np.int64)
        low_index = np.floor(clipped).astype(np.int64)
        high_index = np.ceil(clipped).astype(np.int64)
        for x in range(1, a + 1):
            below, above = self._nearest(x)
            lo = below[y, low_index[x - 1]]  # the highest allowed height <= the target
            hi = above[y, high_index[x - 1]]  # the lowest allowed height >= the target
            target = clipped[x - 1]
            nxt = np.where((lo >= 0) & ((hi > b) | (target - lo <= hi - target)), lo, hi)
            out[x - 1] = nxt - y
            y = nxt
        out[a] = b - y
        return out

    def _stacked(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """``(below, above, ok)`` of every column stacked, ``(a, b + 1, b + 1)`` each, for the
        compiled kernels; None when they would exceed the cache limit (then the vectorised
        column-by-column code runs, with the same results)."""
        key = "stacked"
        if key in self._rows:
            return self._rows[key]
        frame = self.frame
        stacked = None
        if 3 * frame.a * (frame.b + 1) ** 2 <= _MAX_CACHED_ENTRIES and frame.a > 0:
            below = np.empty((frame.a, frame.b + 1, frame.b + 1), dtype=np.int64)
            above = np.empty_like(below)
            ok = np.empty(below.shape, dtype=np.bool_)
            for x in range(1, frame.a + 1):
                below[x - 1], above[x - 1] = self._nearest(x, keep=False)
                ok[x - 1] = self.allowed(x)
            stacked = (below, above, ok)
        self._rows[key] = stacked
        return stacked

    def tighten(self, climbs: np.ndarray, width: int) -> np.ndarray:
        r"""The shortest collision-free path within ``width`` cells of each given path.

        ``climbs`` is ``(a + 1, m)``, each column a collision-free path of the class (as
        :meth:`follow` returns them). For each path with heights :math:`F_x`, an exact dynamic
        programme over the band :math:`F_x - w \le y \le F_x + w` (the class's lowest height
        and ``b`` bounding it) finds the shortest path of the class whose every segment and
        final climb are free (the paper's length: segments :math:`\sqrt{1 + s^2}`, then the
        final climb). The given path lies in its own band, so a band path exists, and the
        result is collision free and never longer than the given path; ``width=0`` returns
        it unchanged. Among equally short band paths the one lowest at the last column where they differ wins. Not a global search: the band keeps the
        path's route around the obstacles, it only pulls it taut within ``w`` cells.
        Returns int64 ``(a + 1, m)``. Runtime complexity: O(a m w**2).

        Examples
        --------
        >>> import numpy as np
        >>> from planning.maps.grid import GridMap
        >>> from planning.lattice.frame import Frame
        >>> table = reachable_table(Frame.of(GridMap.from_text("....\n....\n....\n....")))
        >>> bent = np.array([[3], [0], [0], [0]])  # up the left side, then along the top
        >>> table.tighten(bent, 1).ravel().tolist(), table.tighten(bent, 3).ravel().tolist()
        ([2, 0, 1, 0], [1, 1, 1, 0])
        """
        frame = self.frame
        a, b = frame.a, frame.b
        w = int(width)
        if w <= 0 or a == 0:
            return np.array(climbs, dtype=np.int64)
        m = climbs.shape[1]
        base = np.zeros((a + 1, m), dtype=np.int64)
        np.cumsum(climbs[:a], axis=0, out=base[1:])
        low = frame.min_heights()
        stacked = self._stacked() if self.feasible else None
        if stacked is not None:
            final = frame.final_free(np.arange(b + 1), self.collision) & (np.arange(b + 1) >= low[a])
            if frame.path_class == "diagonal":
                final &= np.arange(b + 1) == b
            return _tighten_kernel(base, stacked[2], low.astype(np.int64), final, w)
        offsets = np.arange(-w, w + 1)
        rows = np.arange(m)
        heights = np.empty((a + 1, m, offsets.size), dtype=np.int64)
        heights[0] = 0
        back = np.zeros((a + 1, m, offsets.size), dtype=np.int64)
        cost = np.full((m, offsets.size), np.inf)
        cost[:, w] = 0.0  # the start, offset 0 of F_0 = 0
        for x in range(1, a + 1):
            band = base[x][:, None] + offsets[None, :]
            valid = (band >= low[x]) & (band <= b)
            here = np.minimum(np.maximum(band, 0), b)
            y0 = heights[x - 1][:, :, None]
            y1 = here[:, None, :]
            ok = (y1 >= y0) & valid[:, None, :]
            ok &= frame.transition_free(x, y0, np.maximum(y0, y1), self.collision)
            rise = (y1 - y0).astype(np.float64)
            total = np.where(ok, cost[:, :, None] + np.sqrt(1.0 + rise * rise), np.inf)
            back[x] = np.argmin(total, axis=1)
            cost = np.take_along_axis(total, back[x][:, None, :], axis=1)[:, 0, :]
            heights[x] = here
        end = heights[a]
        done = frame.final_free(end, self.collision) & (end >= low[a])
        if frame.path_class == "diagonal":
            done &= end == b
        k = np.argmin(np.where(done, cost + (b - end), np.inf), axis=1)
        out = np.empty((a + 1, m), dtype=np.int64)
        y = end[rows, k]
        out[a] = b - y
        for x in range(a, 0, -1):
            k = back[x][rows, k]
            previous = heights[x - 1][rows, k]
            out[x - 1] = y - previous
            y = previous
        return out

    def _nearest(self, x: int, *, keep: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """``(below, above)`` for column ``x``: from height ``y0``, the highest allowed height
        ``<= j`` (``-1`` if none) and the lowest ``>= j`` (``b + 1`` if none), each
        ``(b + 1, b + 1)``, indexed ``[y0, j]``. Cached beside the compressed rows."""
        key = ("nearest", x)
        tables = self._rows.get(key)
        if tables is not None:
            return tables
        b = self.frame.b
        ok = self.allowed(x)
        ys = np.arange(b + 1, dtype=np.int64)
        below = np.maximum.accumulate(np.where(ok, ys, -1), axis=1)
        above = np.minimum.accumulate(np.where(ok, ys, b + 1)[:, ::-1], axis=1)[:, ::-1]
        tables = (below, np.ascontiguousarray(above))
        frame = self.frame
        if keep and 2 * frame.a * (b + 1) ** 2 <= _MAX_CACHED_ENTRIES:
            self._rows[key] = tables
        return tables



# -- compiled kernels (numba; benchmarks/bench_reachable.py measures them against the
# vectorised column-by-column code kept above for tables too large to stack) -------------


@njit(cache=True, nogil=True)
def _follow_kernel(below: np.ndarray, above: np.ndarray, targets: np.ndarray,
                   b: int) -> np.ndarray:  # pragma: no cover - compiled
    """:meth:`ReachableTable.follow` on the stacked nearest-height tables (``targets`` clipped)."""
    a, m = targets.shape
    out = np.empty((a + 1, m), dtype=np.int64)
    for j in range(m):
        y = 0
        for x in range(a):
            t = targets[x, j]
            lo = below[x, y, int(np.floor(t))]
            hi = above[x, y, int(np.ceil(t))]
            nxt = lo if lo >= 0 and (hi > b or t - lo <= hi - t) else hi
            out[x, j] = nxt - y
            y = nxt
        out[a, j] = b - y
    return out


@njit(cache=True, nogil=True)
def _tighten_kernel(base: np.ndarray, ok: np.ndarray, low: np.ndarray, final: np.ndarray,
                    w: int) -> np.ndarray:  # pragma: no cover - compiled
    """:meth:`ReachableTable.tighten` on the stacked allowed matrices ``ok[x - 1, y0, y1]``.

    The same programme as the vectorised code: band ``base[x] + (-w .. w)``, the first
    minimum (lowest offset) kept at every step and at the end."""
    n, m = base.shape
    a = n - 1
    b = ok.shape[1] - 1
    k = 2 * w + 1
    out = np.empty((n, m), dtype=np.int64)
    cost = np.empty(k)
    new = np.empty(k)
    back = np.empty((n, k), dtype=np.int64)
    for j in range(m):
        for i in range(k):
            cost[i] = np.inf
        cost[w] = 0.0
        for x in range(1, n):
            for i in range(k):
                y1 = base[x, j] + i - w
                best = np.inf
                arg = 0
                if low[x] <= y1 <= b:
                    for p in range(k):
                        if cost[p] == np.inf:
                            continue
                        y0 = base[x - 1, j] + p - w
                        if y0 <= y1 and ok[x - 1, y0, y1]:
                            rise = float(y1 - y0)
                            c = cost[p] + np.sqrt(1.0 + rise * rise)
                            if c < best:
                                best = c
                                arg = p
                new[i] = best
                back[x, i] = arg
            for i in range(k):
                cost[i] = new[i]
        best = np.inf
        arg = 0
        for i in range(k):
            y = base[a, j] + i - w
            if 0 <= y <= b and final[y] and cost[i] < np.inf:
                c = cost[i] + (b - y)
                if c < best:
                    best = c
                    arg = i
        y = base[a, j] + arg - w
        out[a, j] = b - y
        for x in range(a, 0, -1):
            arg = back[x, arg]
            prev = base[x - 1, j] + arg - w
            out[x - 1, j] = y - prev
            y = prev
    return out


@lru_cache(maxsize=16)
def _cached_table(frame: Frame, collision: str) -> ReachableTable:
    a, b = frame.a, frame.b
    ys = np.arange(b + 1)
    low = frame.min_heights()
    reach = np.zeros((a + 1, b + 1), dtype=bool)
    reach[a] = frame.final_free(ys, collision) & (ys >= low[a])
    for x in range(a, 0, -1):
        step = frame.transition_matrix(x, collision) & reach[x][None, :]
        reach[x - 1] = step.any(axis=1) & (ys >= low[x - 1])
    reach.setflags(write=False)
    return ReachableTable(frame, collision, reach)


def reachable_table(frame: Frame, collision: str = "segment") -> ReachableTable:
    """The reachable table of ``frame`` under ``collision`` (module docstring), cached.

    Cached for the last 16 (frame, collision model) pairs; frames themselves are cached per
    map and specification by :func:`planning.lattice.sampler.cached_frame`, so a study computes the table
    once per map. Runtime complexity: O(a b**2) on first use, O(1) after.

    Raises
    ------
    TypeError
        If ``frame`` is not a :class:`Frame`.
    PathOptionError
        For an unknown collision model.
    """
    if not isinstance(frame, Frame):
        msg = (f"reachable_table takes a planning.Frame (Frame.of(grid, ...)), got {frame!r} of "
               f"type {type(frame).__name__}")
        raise TypeError(msg)
    return _cached_table(frame, check_choice("collision model", collision, COLLISIONS))


def check_climbs(frame: Frame, climbs: np.ndarray, collision: str
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The first colliding segment, the length and the collisions of paths given by climbs.

    ``climbs`` is ``(a + 1, m)`` (entry-major, as the samplers produce them). Returns
    ``(first, lengths, count)``: ``first`` the 1-based first colliding segment (``a + 1`` for
    the final climb, ``-1`` when the path is free, as :attr:`planning.PathBatch.first_collision`),
    the length of the whole path (the segment lengths added in order, then the final climb),
    and the number of colliding segments. Checked with :meth:`Frame.transition_free`,
    independently of the reachable table. Runtime complexity: O(a m).

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> frame = Frame.of(GridMap.from_text("...\\n.#.\\n..."))
    >>> first, lengths, count = check_climbs(frame, np.array([[1, 2], [1, 0], [0, 0]]), "node")
    >>> first.tolist(), count.tolist()
    ([1, -1], [1, 0])
    """
    a = frame.a
    m = climbs.shape[1]
    heights = np.zeros((a + 1, m), dtype=np.int64)
    np.cumsum(climbs[:a], axis=0, out=heights[1:])
    columns = np.arange(1, a + 1)[:, None]
    bad = np.zeros((a + 1, m), dtype=bool)
    if a:
        bad[:a] = ~frame.transition_free(columns, heights[:-1], heights[1:], collision)
    bad[a] = ~frame.final_free(heights[a], collision)
    count = bad.sum(axis=0)
    first = np.where(count > 0, np.argmax(bad, axis=0) + 1, -1).astype(np.int64)
    return first, path_lengths(climbs), count


def path_lengths(climbs: np.ndarray) -> np.ndarray:
    """The lengths of the paths of ``climbs`` ``(a + 1, m)``: the segments added in order, then
    the final climb (the lengths :func:`check_climbs` gives).

    Examples
    --------
    >>> path_lengths(np.array([[1, 0], [0, 1], [1, 1]])).tolist()
    [3.414213562373095, 3.414213562373095]
    """
    a = climbs.shape[0] - 1
    steps = climbs[:a].astype(np.float64)
    lengths = np.zeros(climbs.shape[1])
    for row in np.sqrt(1.0 + steps * steps):
        lengths += row
    lengths += climbs[a]
    return lengths


def sample_reachable(
    grid: GridMap,
    alpha: float | ArrayLike,
    spec: PathSpec | None = None,
    *,
    size: int,
    rng: np.random.Generator | int | None = None,
    **options: Any,
) -> PathBatch:
    r"""Draw ``size`` paths with the paper's sampler restricted to the reachable set.

    The lambdas are the paper's, :math:`\lambda_x = r_x ((x - o)/(a+1))^\alpha`
    (:func:`planning.sample_paths`, same options and the same random stream: per block of
    ``m`` paths ``rng.random((rows, m))``, row ``x - 1`` for climb ``x``); each climb is then
    picked among the collision-free heights that still reach the goal (module docstring), so
    every path is collision free whenever the class has a feasible path at all.

    Parameters
    ----------
    grid : GridMap
    alpha : float or array_like of float
        Curvature preference ``>= 0``, broadcast to ``(size,)``.
    spec : PathSpec, optional
        What a path is (:class:`planning.PathSpec`): its query, side, path class, collision
        model and offset are used.
    size : int
        Number of paths.
    rng : numpy.random.Generator or int or None, optional
    **options
        The same options as keywords (``side``, ``collision``, ``path_class``, ``start``,
        ``goal``, ``offset``), overriding ``spec``'s, as in :func:`planning.sample_paths`.

    Returns
    -------
    PathBatch
        With ``stopped=False`` and ``collisions`` counted (all zero on a feasible map).

    Raises
    ------
    PathOptionError
        For an unknown side, collision model or path class, or a bad start or goal.

    Notes
    -----
    Runtime complexity: O(a b**2) once per map and specification for the table
    (:func:`reachable_table`), then O(size a).

    Examples
    --------
    >>> from planning import benchmark_maps
    >>> batch = sample_reachable(benchmark_maps()["map11"], 1.0, size=1000, rng=1)
    >>> bool(batch.feasible.all())
    True
    """
    spec = PathSpec.for_call("sample_reachable", spec, options, SAMPLER_OPTIONS)
    collision, offset = spec.collision, spec.offset
    frame = cached_frame(grid, spec.side, spec.path_class, spec.start, spec.goal)
    table = reachable_table(frame, collision)
    k = check_size(size, "size")
    alphas = check_alpha(alpha)
    try:
        alphas = np.ascontiguousarray(np.broadcast_to(alphas, (k,)))
    except ValueError:
        msg = f"alpha of shape {alphas.shape} does not broadcast to size ({k},)"
        raise ValueError(msg) from None
    gen = np.random.default_rng(rng)
    n = frame.n_entries
    climbs = np.empty((n, k), dtype=np.int64)
    first = np.empty(k, dtype=np.int64)
    lengths = np.empty(k)
    counts = np.empty(k, dtype=np.int64)
    for lo in range(0, k, _BLOCK_PATHS):
        hi = min(k, lo + _BLOCK_PATHS)
        r = gen.random((frame.uniforms_per_path, hi - lo))
        lam = lambdas_of(r[:n], factor_table(n, n, alphas[lo:hi], offset))
        climbs[:, lo:hi] = table.climbs(lam)
        first[lo:hi], lengths[lo:hi], counts[lo:hi] = check_climbs(frame, climbs[:, lo:hi],
                                                                   collision)
    feasible = first < 0
    for arr in (climbs, alphas, feasible, first, lengths, counts):
        arr.setflags(write=False)
    return PathBatch(climbs.T, alphas, feasible, first, lengths, counts, frame, collision,
                     stopped=False)


def lambdas_of(r: np.ndarray, factors: tuple[np.ndarray, Any]) -> np.ndarray:
    """``r * table[:, index]``: the lambdas of :func:`catalan.samplers.biased.climb_block`."""
    table, index = factors
    return r * (table[:, :1] if index is None else table[:, index])
