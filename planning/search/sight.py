r"""Line of sight on a grid under the ``segment`` collision model, many segments at once.

Cell ``(x, y)`` is the closed unit square centred on the integer point ``(x, y)``; cells
outside the map count as blocked. A straight segment is *free* when no blocked cell's closed
square meets it: the ``segment`` model of :mod:`planning.lattice.frame`, for segments of any slope
and length, so a diagonal step needs both side cells free (no corner cutting) and a segment
may not even touch a blocked cell's corner.

:func:`segments_free` answers this for many segments between lattice points (cell centres).
:func:`segments_clear` is the limit model used by the any-angle reference of
:mod:`planning.search.anyangle`: endpoints may be half-integer points (cell corners) and a segment may
touch blocked cells, but not enter their union's interior (no open square, no edge shared by
two blocked cells) nor pass through a point where two blocked cells meet only diagonally.
Every segment free in the first sense is clear in the second; a clear segment is a limit of
free ones.

Method: all coordinates are doubled, so corners are integers. A segment from ``X0`` to ``X1``
(``X0 <= X1``) meets the strip of column ``c``, ``[2c - 1, 2c + 1]``, in a sub-segment whose
``y`` range is exact as a fraction of denominator ``X1 - X0``; the rows whose band meets that
range follow by integer floor division, and a per-column prefix count of blocked cells tells in
O(1) whether any of them is blocked. A segment spanning ``m`` columns costs O(m), with no
floating point.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SightMap", "segments_clear", "segments_free"]

_CHUNK = 1 << 20  # column entries per vectorised block


class SightMap:
    """Prefix counts of a map's blocked cells for O(1)-per-column line-of-sight queries.

    Parameters
    ----------
    blocked : ndarray of bool, shape (H, W)
        ``blocked[y, x]``; the map is not copied and must not change.

    Notes
    -----
    Construction costs O(H W) time and memory.

    Examples
    --------
    >>> sight = SightMap(np.array([[False, False], [False, True]]))
    >>> sight.free([0, 0], [[1, 0], [0, 1], [1, 1]]).tolist()
    [True, True, False]
    """

    def __init__(self, blocked: np.ndarray) -> None:
        blocked = np.asarray(blocked, dtype=bool)
        self.height, self.width = blocked.shape
        self.blocked = blocked
        cols = np.zeros((self.width, self.height + 1), dtype=np.int32)
        np.cumsum(blocked.T, axis=1, out=cols[:, 1:])
        self._col_count = cols  # [x, r]: blocked cells in rows < r of column x
        self._padded = np.pad(blocked, 1, constant_values=True)  # [y + 1, x + 1]
        diag = (blocked[:-1, :-1] & blocked[1:, 1:] & ~blocked[:-1, 1:] & ~blocked[1:, :-1]) | (
            blocked[:-1, 1:] & blocked[1:, :-1] & ~blocked[:-1, :-1] & ~blocked[1:, 1:]
        )
        self._pinch = diag  # [y, x]: the corner (x + 1/2, y + 1/2) joins two cells diagonally

    def free(self, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        """Whether each segment from lattice point ``p`` to ``q`` is free (closed squares).

        ``p`` and ``q`` are integer points ``(x, y)`` of shape ``(2,)`` or ``(n, 2)``
        (broadcast against each other); the result has one boolean per segment. An endpoint
        outside the map or on a blocked cell makes its segment not free.
        """
        p, q = _points(p, q)
        return self._closed(2 * p, 2 * q)

    def clear(self, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        """Whether each segment is clear (the limit model); points in doubled coordinates.

        ``p`` and ``q`` are integer arrays ``(2x, 2y)``: even entries are cell centres, odd
        ones cell boundaries. Only the open segment is checked, so an endpoint may lie on a
        blocked cell's boundary.
        """
        p, q = _points(p, q)
        return self._open(p, q) | (p == q).all(axis=1)  # an empty open segment is clear

    # -- the two models ---------------------------------------------------------------------

    def _closed(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        seg = _normalise(a, b)
        x0, x1 = seg[0], seg[2]
        c_lo = -((1 - x0) // 2)  # ceil((X0 - 1) / 2)
        c_hi = (x1 + 1) // 2
        return self._strips(seg, c_lo, c_hi, closed=True)

    def _open(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        seg = _normalise(a, b)
        x0, y0, x1, y1 = seg[:4]
        c_lo = (x0 - 1) // 2 + 1
        c_hi = -((-(x1 + 1)) // 2) - 1  # ceil((X1 + 1) / 2) - 1
        ok = self._strips(seg, c_lo, c_hi, closed=False)
        rest = np.flatnonzero(ok)  # the rarer tests only for segments still clear
        ends = (x0[rest], y0[rest], x1[rest], y1[rest])
        ok[rest] = self._edges_clear(*ends) & self._pinches_clear(*ends)
        return ok

    def _strips(self, seg, c_lo, c_hi, *, closed: bool) -> np.ndarray:
        """No blocked cell in any column strip's band of rows (see the module docstring).

        ``seg`` is :func:`_normalise`'s ``(x0, y0, x1, y1, den, n0, slope)``; the strips are
        the columns ``c_lo..c_hi`` of each segment.
        """
        x0, y0, x1, y1, den, n0, slope = seg
        n = x0.shape[0]
        ok = np.ones(n, dtype=bool)
        span = np.maximum(c_hi - c_lo + 1, 0)
        if n == 0:
            return ok
        order = np.argsort(span, kind="stable")
        widths = np.maximum(span[order], 1)
        start = 0
        while start < n:  # blocks of similar span, so the padding stays small
            sizes = np.arange(1, n - start + 1) * widths[start:]
            stop = start + max(int(np.searchsorted(sizes, _CHUNK, side="right")), 1)
            idx = order[start:stop]
            width = int(widths[stop - 1])
            k = np.arange(width)
            c = c_lo[idx, None] + k[None, :]
            valid = k[None, :] < span[idx, None]
            vertical = (den[idx] == 0)[:, None]
            xa = np.maximum(x0[idx, None], 2 * c - 1)
            xb = np.minimum(x1[idx, None], 2 * c + 1)
            d = np.where(vertical, 1, den[idx, None])
            na = np.where(vertical, y0[idx, None], n0[idx, None] + (xa - x0[idx, None]) * slope[idx, None])
            nb = np.where(vertical, y1[idx, None], n0[idx, None] + (xb - x0[idx, None]) * slope[idx, None])
            lo, hi = np.minimum(na, nb), np.maximum(na, nb)
            if closed:
                r_lo = -((d - lo) // (2 * d))  # ceil((lo - d) / 2d)
                r_hi = (hi + d) // (2 * d)
            else:
                r_lo = (lo - d) // (2 * d) + 1
                r_hi = (hi + d - 1) // (2 * d)
            empty = r_hi < r_lo
            outside = (c < 0) | (c >= self.width) | (r_lo < 0) | (r_hi >= self.height)
            cc = np.clip(c, 0, self.width - 1)
            count = (self._col_count[cc, np.clip(r_hi + 1, 0, self.height)]
                     - self._col_count[cc, np.clip(r_lo, 0, self.height)])
            hit = valid & ~empty & (outside | (count > 0))
            ok[idx] = ~hit.any(axis=1)
            start = stop
        return ok

    def _edges_clear(self, x0, y0, x1, y1) -> np.ndarray:
        """No axis-parallel run along an edge shared by two blocked cells (outside: blocked)."""
        ok = np.ones(x0.shape[0], dtype=bool)
        for i in np.flatnonzero((y0 == y1) & (y0 % 2 == 1)):
            r = (int(y0[i]) - 1) // 2  # the edge between rows r and r + 1
            c_lo, c_hi = (int(x0[i]) - 1) // 2 + 1, -((-(int(x1[i]) + 1)) // 2) - 1
            ok[i] = not _pair_blocked(self._padded.T, r, c_lo, c_hi)
        for i in np.flatnonzero((x0 == x1) & (x0 % 2 == 1)):
            c = (int(x0[i]) - 1) // 2  # the edge between columns c and c + 1
            ya, yb = sorted((int(y0[i]), int(y1[i])))
            r_lo, r_hi = (ya - 1) // 2 + 1, -((-(yb + 1)) // 2) - 1
            ok[i] = not _pair_blocked(self._padded, c, r_lo, r_hi)
        return ok

    def _pinches_clear(self, x0, y0, x1, y1) -> np.ndarray:
        """No pinch point (two cells meeting only at a corner) inside the open segment."""
        dx, dy = x1 - x0, y1 - y0
        g = np.gcd(dx, dy)
        ok = np.ones(x0.shape[0], dtype=bool)
        many = np.flatnonzero(g >= 2)
        many = many[np.argsort(g[many], kind="stable")]
        start = 0
        while start < many.size:  # blocks of similar gcd, so the padding stays small
            sizes = np.arange(1, many.size - start + 1) * g[many[start:]]
            stop = start + max(int(np.searchsorted(sizes, _CHUNK, side="right")), 1)
            idx = many[start:stop]
            start = stop
            k = np.arange(1, int(g[idx].max()))[None, :]
            gm = g[idx, None]
            px = x0[idx, None] + k * (dx[idx, None] // gm)
            py = y0[idx, None] + k * (dy[idx, None] // gm)
            inside = (k < gm) & (px % 2 == 1) & (py % 2 == 1)
            i = (px - 1) // 2
            j = (py - 1) // 2
            inside &= (i >= 0) & (i < self.width - 1) & (j >= 0) & (j < self.height - 1)
            hit = np.zeros(inside.shape, dtype=bool)
            hit[inside] = self._pinch[j[inside], i[inside]]
            ok[idx] = ~hit.any(axis=1)
        return ok


def _pair_blocked(padded: np.ndarray, line: int, lo: int, hi: int) -> bool:
    """Whether some ``k`` in ``lo..hi`` has both ``padded[k + 1, line + 1]`` and
    ``padded[k + 1, line + 2]`` blocked (``padded`` is the map with a blocked frame, indexed
    ``[along, across]``; beyond the frame everything is blocked)."""
    if hi < lo:
        return False
    n_along, n_across = padded.shape
    if lo + 1 < 0 or hi + 1 >= n_along or line + 1 < 0 or line + 2 >= n_across:
        return True
    run = padded[lo + 1 : hi + 2, line + 1] & padded[lo + 1 : hi + 2, line + 2]
    return bool(run.any())


def _points(p, q) -> tuple[np.ndarray, np.ndarray]:
    p = np.asarray(p, dtype=np.int64)
    q = np.asarray(q, dtype=np.int64)
    p, q = np.broadcast_arrays(np.atleast_2d(p), np.atleast_2d(q))
    return p.reshape(-1, 2), q.reshape(-1, 2)


def _normalise(a: np.ndarray, b: np.ndarray):
    """Orient every segment left to right; ``y(x) = (n0 + (x - X0) slope) / den``."""
    swap = a[:, 0] > b[:, 0]
    lo = np.where(swap[:, None], b, a)
    hi = np.where(swap[:, None], a, b)
    x0, y0, x1, y1 = lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1]
    den = x1 - x0
    return x0, y0, x1, y1, den, y0 * den, y1 - y0


def segments_free(blocked: np.ndarray, p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Whether each segment between cell centres ``p`` and ``q`` misses every blocked cell.

    Equivalent to ``[not any(blocked cell's closed square meets segment(p_i, q_i))]`` with
    the cells outside the map blocked: the ``segment`` model of :mod:`planning.lattice.frame`,
    for any slope.

    Parameters
    ----------
    blocked : ndarray of bool, shape (H, W)
        ``blocked[y, x]``.
    p, q : array_like of int, shape (2,) or (n, 2)
        Cells ``(x, y)``, broadcast against each other.

    Returns
    -------
    ndarray of bool, shape (n,)

    Notes
    -----
    O(H W) to prepare the prefix counts (reuse a :class:`SightMap` for many calls), then
    O(m) per segment spanning ``m`` columns, vectorised.

    Examples
    --------
    >>> blocked = np.zeros((3, 3), dtype=bool)
    >>> blocked[1, 1] = True
    >>> segments_free(blocked, (0, 0), [(2, 0), (2, 2), (0, 2), (2, 1)]).tolist()
    [True, False, True, False]
    """
    return SightMap(blocked).free(p, q)


def segments_clear(blocked: np.ndarray, p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Whether each segment between points ``p/2`` and ``q/2`` is clear (the limit model).

    ``p`` and ``q`` are in doubled coordinates (``(2x, 2y)``: odd entries are cell
    boundaries); see the module docstring for the model.

    Examples
    --------
    >>> blocked = np.array([[True, False], [False, True]])  # two cells meeting at a corner
    >>> segments_clear(blocked, (2, 0), [(0, 2), (1, 1)]).tolist()  # through the pinch, to it
    [False, True]
    """
    return SightMap(blocked).clear(p, q)
