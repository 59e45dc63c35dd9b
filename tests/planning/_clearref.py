"""A brute-force reference for the *clear* (limit) segment model of :mod:`planning.search.sight`.

Loaded by path from the test modules; imports nothing from :mod:`planning`. Points are in
doubled coordinates (``(2x, 2y)``); cells outside the map are blocked. The open segment is
clear when it meets no blocked cell's open square, runs along no edge shared by two blocked
cells, and passes through no corner where two blocked cells meet only diagonally. Every cell,
edge and corner near the segment is tested on its own, with fractions.
"""

from __future__ import annotations

from fractions import Fraction

HALF = Fraction(1, 2)


def _blocked(blocked, x: int, y: int) -> bool:
    h, w = len(blocked), len(blocked[0])
    return not (0 <= x < w and 0 <= y < h) or bool(blocked[y][x])


def _meets_open_box(p, q, lo, hi) -> bool:
    t0, t1 = Fraction(0), Fraction(1)
    for axis in range(2):
        d = q[axis] - p[axis]
        if d == 0:
            if not lo[axis] < p[axis] < hi[axis]:
                return False
            continue
        ta, tb = (lo[axis] - p[axis]) / d, (hi[axis] - p[axis]) / d
        if ta > tb:
            ta, tb = tb, ta
        t0, t1 = max(t0, ta), min(t1, tb)
    return t0 < t1


def clear(blocked, P, Q) -> bool:
    """Whether the open segment between ``P/2`` and ``Q/2`` is clear (module docstring)."""
    p = [Fraction(int(v), 2) for v in P]
    q = [Fraction(int(v), 2) for v in Q]
    if p == q:
        return True
    xs = range(int(min(p[0], q[0])) - 2, int(max(p[0], q[0])) + 3)
    ys = range(int(min(p[1], q[1])) - 2, int(max(p[1], q[1])) + 3)
    length2 = (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2
    for x in xs:
        for y in ys:
            b = _blocked(blocked, x, y)
            if b and _meets_open_box(p, q, (x - HALF, y - HALF), (x + HALF, y + HALF)):
                return False
            if b and _blocked(blocked, x, y + 1) and p[1] == q[1] == y + HALF:
                lo, hi = sorted((p[0], q[0]))
                if max(lo, x - HALF) < min(hi, x + HALF):
                    return False
            if b and _blocked(blocked, x + 1, y) and p[0] == q[0] == x + HALF:
                lo, hi = sorted((p[1], q[1]))
                if max(lo, y - HALF) < min(hi, y + HALF):
                    return False
            a, c, d = _blocked(blocked, x + 1, y), _blocked(blocked, x, y + 1), \
                _blocked(blocked, x + 1, y + 1)
            if (b and d and not a and not c) or (a and c and not b and not d):
                cx, cy = x + HALF, y + HALF
                cross = (q[0] - p[0]) * (cy - p[1]) - (q[1] - p[1]) * (cx - p[0])
                dot = (cx - p[0]) * (q[0] - p[0]) + (cy - p[1]) * (q[1] - p[1])
                if cross == 0 and 0 < dot < length2:
                    return False
    return True
