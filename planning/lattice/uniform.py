r"""Uniform sampling of the feasible paths of a frame, vectorised over a batch of paths.

The same forward counts as :func:`planning.sample_feasible` (:math:`F_x(y)`, the number of
allowed partial paths from the start to ``(x, y)``), then each path is built backwards from the
goal: the last height with probability proportional to :math:`F_a(y)` over the heights that
may end the path, then each earlier height :math:`y_0` with probability proportional to
:math:`F_{x-1}(y_0)` over the free segments into the current height. Every feasible path thus
has probability :math:`1 / F` (``F`` the number of feasible paths).

:func:`planning.sample_feasible` does this with exact big integers, one path at a time (about a
millisecond per path at N = 50). Here the counts are Python integers too, but each column's
conditional probabilities are rounded once to double precision and the choices are made for all
paths at once by inverse transform, so a path's probability is :math:`1/F` up to a relative
error below :math:`2 a \cdot 2^{-52}` (about 2e-14 at N = 50): uniform for every statistical
purpose, not bit-exact. About 100x faster than :func:`planning.sample_feasible`; the study's
``uniform`` baseline uses it.

Random stream: one ``rng.random((a + 1, size))`` per call; row 0 picks the last height, row
``a + 1 - x`` the height of column ``x - 1``.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from planning.lattice.frame import Frame

__all__ = ["uniform_climbs"]


@lru_cache(maxsize=16)
def _tables(frame: Frame, collision: str) -> tuple[list[np.ndarray], np.ndarray, int]:
    """Per column the cumulative conditional probabilities ``cdf[x][y0, y1]``, the last
    heights' cdf, and the number of feasible paths."""
    a, b = frame.a, frame.b
    ys = np.arange(b + 1)
    low = frame.min_heights()
    counts = np.zeros(b + 1, dtype=object)
    counts[0] = 1
    forward = [counts]
    allowed = [None]
    for x in range(1, a + 1):
        ok = frame.transition_matrix(x, collision) & (ys >= low[x])[None, :]
        allowed.append(ok)
        counts = counts.dot(ok.astype(object)) if counts.any() else np.zeros(b + 1, dtype=object)
        forward.append(counts)
    final = ys == b if frame.path_class == "diagonal" and a > 0 else frame.final_free(ys, collision)
    end = np.array([int(c) if f else 0 for c, f in zip(forward[a], final, strict=True)],
                   dtype=object)
    total = int(end.sum())
    cdfs: list[np.ndarray] = [np.empty(0)]
    for x in range(1, a + 1):
        weights = np.where(allowed[x], forward[x - 1][:, None], 0).astype(object)
        cum = np.cumsum(weights, axis=0)
        last = cum[-1]
        safe = np.where(last == 0, 1, last)
        cdfs.append((cum / safe).astype(np.float64))
    end_cdf = (np.cumsum(end) / max(total, 1)).astype(np.float64)
    return cdfs, end_cdf, total


def uniform_climbs(frame: Frame, collision: str, size: int,
                   rng: np.random.Generator | int | None = None) -> tuple[np.ndarray, int]:
    """``size`` uniformly drawn feasible paths of ``frame`` (module docstring), and their number.

    Returns ``(climbs, count)``: the climbs ``(a + 1, size)`` (entry-major) and the number of
    feasible paths; with ``count == 0`` there is no feasible path and ``climbs`` is empty
    ``(a + 1, 0)``. Runtime complexity: O(a b**2) big-integer operations once per frame and
    collision model (cached), then O(size a b) vectorised.

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> frame = Frame.of(GridMap.from_array(np.zeros((4, 4), dtype=bool)))
    >>> climbs, count = uniform_climbs(frame, "node", 2000, rng=1)
    >>> count, len({tuple(c) for c in climbs.T.tolist()})  # C_3 = 5 words, all drawn
    (5, 5)
    """
    cdfs, end_cdf, total = _tables(frame, collision)
    a, b = frame.a, frame.b
    gen = np.random.default_rng(rng)
    if total == 0:
        return np.empty((a + 1, 0), dtype=np.int64), 0
    u = gen.random((a + 1, size))
    heights = np.empty((a + 1, size), dtype=np.int64)
    y = np.minimum(np.searchsorted(end_cdf, u[0], side="right"), b)
    heights[a] = y
    for x in range(a, 0, -1):
        column = cdfs[x][:, y]  # (b + 1, size): the cdf over y0 for each path's current y1
        y = np.minimum((column <= u[a + 1 - x][None, :]).sum(axis=0), b)
        heights[x - 1] = y
    climbs = np.empty((a + 1, size), dtype=np.int64)
    climbs[:a] = np.diff(heights, axis=0)
    climbs[a] = b - heights[a]
    return climbs, total
