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

Each choice is an inverse-transform look-up: the number of cdf entries at or below the
uniform, found by binary search in the column's (nondecreasing) cdf, in one compiled pass
over all paths (numba; O(size a log b)). :func:`uniform_climbs_many` draws the paths of
several generators in that one pass, each exactly as :func:`uniform_climbs` would.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import Any

import numpy as np

from planning._jit import njit
from planning.lattice.frame import Frame

__all__ = ["uniform_climbs", "uniform_climbs_many"]


@lru_cache(maxsize=16)
def _tables(frame: Frame, collision: str) -> tuple[np.ndarray, np.ndarray, int]:
    """Per column the cumulative conditional probabilities ``cdf[x, y1, y0]`` (of ``y0``
    given ``y1``, contiguous in ``y0``; row 0 unused), the last heights' cdf, and the number of
    feasible paths."""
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
    cdfs = np.zeros((a + 1, b + 1, b + 1))
    for x in range(1, a + 1):
        weights = np.where(allowed[x], forward[x - 1][:, None], 0).astype(object)
        cum = np.cumsum(weights, axis=0)
        last = cum[-1]
        safe = np.where(last == 0, 1, last)
        cdfs[x] = (cum / safe).astype(np.float64).T
    end_cdf = (np.cumsum(end) / max(total, 1)).astype(np.float64)
    return cdfs, end_cdf, total


def uniform_climbs(frame: Frame, collision: str, size: int,
                   rng: np.random.Generator | int | None = None) -> tuple[np.ndarray, int]:
    """``size`` uniformly drawn feasible paths of ``frame`` (module docstring), and their number.

    Returns ``(climbs, count)``: the climbs ``(a + 1, size)`` (entry-major) and the number of
    feasible paths; with ``count == 0`` there is no feasible path and ``climbs`` is empty
    ``(a + 1, 0)``. Runtime complexity: O(a b**2) big-integer operations once per frame and
    collision model (cached), then O(size a log b) compiled.

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> frame = Frame.of(GridMap.from_array(np.zeros((4, 4), dtype=bool)))
    >>> climbs, count = uniform_climbs(frame, "node", 2000, rng=1)
    >>> count, len({tuple(c) for c in climbs.T.tolist()})  # C_3 = 5 words, all drawn
    (5, 5)
    """
    return uniform_climbs_many(frame, collision, size, [rng])


def uniform_climbs_many(frame: Frame, collision: str, size: int,
                        rngs: Sequence[Any]) -> tuple[np.ndarray, int]:
    """:func:`uniform_climbs` of every generator of ``rngs`` in one pass: ``size`` paths each.

    Returns the climbs ``(a + 1, len(rngs) * size)``, the ``size`` paths of ``rngs[k]`` in
    columns ``k * size`` to ``(k + 1) * size - 1``, each block exactly
    ``uniform_climbs(frame, collision, size, rngs[k])[0]``; and the number of feasible paths
    (0: every block is empty).

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> frame = Frame.of(GridMap.from_array(np.zeros((4, 4), dtype=bool)))
    >>> many, count = uniform_climbs_many(frame, "node", 3, [1, 2])
    >>> bool(np.array_equal(many[:, 3:], uniform_climbs(frame, "node", 3, rng=2)[0])), count
    (True, 5)
    """
    cdfs, end_cdf, total = _tables(frame, collision)
    a = frame.a
    gens = [np.random.default_rng(r) for r in rngs]
    if total == 0:
        return np.empty((a + 1, 0), dtype=np.int64), 0
    u = np.empty((a + 1, len(gens) * size))
    for k, gen in enumerate(gens):
        u[:, k * size:(k + 1) * size] = gen.random((a + 1, size))
    return _draw_kernel(cdfs, end_cdf, u, frame.b), total


@njit(cache=True, nogil=True)
def _count_at_most(cdf: np.ndarray, u: float) -> int:  # pragma: no cover - compiled
    """The number of entries of the nondecreasing ``cdf`` at or below ``u`` (binary search)."""
    lo, hi = 0, cdf.shape[0]
    while lo < hi:
        mid = (lo + hi) // 2
        if cdf[mid] <= u:
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True, nogil=True)
def _draw_kernel(cdfs: np.ndarray, end_cdf: np.ndarray, u: np.ndarray,
                 b: int) -> np.ndarray:  # pragma: no cover - compiled
    """The climbs of the paths of the uniforms ``u`` (module docstring), backwards from the goal."""
    n, m = u.shape
    a = n - 1
    climbs = np.empty((n, m), dtype=np.int64)
    ys = np.empty(m, dtype=np.int64)
    for j in range(m):
        ys[j] = min(_count_at_most(end_cdf, u[0, j]), b)
        climbs[a, j] = b - ys[j]
    for x in range(a, 0, -1):  # column by column: one column's table serves every path
        table = cdfs[x]
        row = u[a + 1 - x]
        for j in range(m):
            y = ys[j]
            y0 = min(_count_at_most(table[y], row[j]), b)
            climbs[x - 1, j] = y - y0
            ys[j] = y0
    return climbs
