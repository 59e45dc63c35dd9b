"""The 20 benchmark maps of the lattice-path study: 50 x 50 grids, start (0, 0), goal (49, 49).

The paper's figures of its maps are not available, so these maps are designed to its description
(section "Computational experiments" of the reference): maps 1-10 hold convex and non-convex
obstacles (rectangles, discs, L, U and cross shapes, polygons) in the triangle above the diagonal,
which a path above the diagonal must go around (each of them blocks the diagonal, so the straight
diagonal path collides under every model); maps 11, 12, 13 and 19 have narrow passages (one or
two cells wide) that most sampled paths miss; maps 14-18 and 20 mix both. Every map admits a
collision-free path above the diagonal under each collision model (``"node"``, ``"staircase"``
and ``"segment"``); the tests prove it with the exact optimum.

Measured with the paper's sampler (segment model, 31 alphas from 0.03 to 30): on each of maps
1-10 more than half of the samples are collision free at the best alpha (small alphas for the
L-shaped routes around most of them; alpha near 1.5 for map03 and near 1 for map09); on maps
11, 12, 13 and 19 at most about 1 %, 4 %, 3 % and 10 % are, each at a narrow range of alphas
around 1 to 2; every passage is one or two cells wide and closing it leaves no path (under the
staircase and segment models).

The maps are built by rasterising shapes on the cell centres with numpy: a cell ``(x, y)`` is
blocked when its centre, the integer point ``(x, y)``, lies in the shape (closed). No random
numbers are involved.

Reference: the lattice-path/ordered-tree study in ``../shared/reference/`` ("Learning
Obstacle-Avoiding Lattice Paths using Swarm Heuristics: Exploring the Bijection to Ordered
Trees"), figure "Grid map environments used for evaluation".
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from functools import cache
from types import MappingProxyType

import numpy as np

from planning.maps.grid import GridMap

__all__ = ["benchmark_map_descriptions", "benchmark_maps"]

SIZE = 50
_rows, _cols = np.mgrid[0:SIZE, 0:SIZE]


class _Canvas:
    """A mutable ``blocked[y, x]`` array with shape painters (inclusive integer bounds)."""

    def __init__(self) -> None:
        self.blocked = np.zeros((SIZE, SIZE), dtype=bool)

    def rect(self, x0: int, y0: int, x1: int, y1: int, *, value: bool = True) -> _Canvas:
        """Cells with ``x0 <= x <= x1`` and ``y0 <= y <= y1``."""
        self.blocked[max(y0, 0) : y1 + 1, max(x0, 0) : x1 + 1] = value
        return self

    def clear(self, x0: int, y0: int, x1: int, y1: int) -> _Canvas:
        """Free the cells of a rectangle (carve a passage)."""
        return self.rect(x0, y0, x1, y1, value=False)

    def disc(self, cx: float, cy: float, r: float) -> _Canvas:
        """Cells whose centre is within distance ``r`` of ``(cx, cy)``."""
        self.blocked |= (_cols - cx) ** 2 + (_rows - cy) ** 2 <= r * r
        return self

    def ring(self, cx: float, cy: float, r0: float, r1: float) -> _Canvas:
        """Cells whose centre is at a distance in ``[r0, r1]`` from ``(cx, cy)``."""
        d2 = (_cols - cx) ** 2 + (_rows - cy) ** 2
        self.blocked |= (d2 >= r0 * r0) & (d2 <= r1 * r1)
        return self

    def polygon(self, points: Sequence[tuple[float, float]]) -> _Canvas:
        """Cells whose centre is inside the polygon (even-odd rule) or on its boundary."""
        px = np.array([p[0] for p in points], dtype=float)
        py = np.array([p[1] for p in points], dtype=float)
        inside = np.zeros((SIZE, SIZE), dtype=bool)
        on_edge = np.zeros((SIZE, SIZE), dtype=bool)
        for i in range(len(points)):
            xa, ya, xb, yb = px[i - 1], py[i - 1], px[i], py[i]
            crosses = (ya > _rows) != (yb > _rows)
            with np.errstate(divide="ignore", invalid="ignore"):
                x_at = xa + (_rows - ya) * (xb - xa) / (yb - ya)
            inside ^= crosses & (_cols < x_at)
            cross = (xb - xa) * (_rows - ya) - (yb - ya) * (_cols - xa)
            within = (
                (np.minimum(xa, xb) <= _cols)
                & (_cols <= np.maximum(xa, xb))
                & (np.minimum(ya, yb) <= _rows)
                & (_rows <= np.maximum(ya, yb))
            )
            on_edge |= (np.abs(cross) < 1e-9) & within
        self.blocked |= inside | on_edge
        return self

    def l_shape(self, x0: int, y0: int, length: int, height: int, thick: int) -> _Canvas:
        """An L: a vertical bar from ``(x0, y0)`` up ``height`` cells and a foot ``length`` long."""
        self.rect(x0, y0, x0 + thick - 1, y0 + height - 1)
        return self.rect(x0, y0, x0 + length - 1, y0 + thick - 1)

    def u_shape(self, x0: int, y0: int, width: int, height: int, thick: int) -> _Canvas:
        """A U opening upwards: two vertical bars joined at the bottom."""
        self.rect(x0, y0, x0 + thick - 1, y0 + height - 1)
        self.rect(x0 + width - thick, y0, x0 + width - 1, y0 + height - 1)
        return self.rect(x0, y0, x0 + width - 1, y0 + thick - 1)

    def cross(self, cx: int, cy: int, arm: int, half: int) -> _Canvas:
        """A plus sign centred on ``(cx, cy)``: arms ``arm`` cells long, ``2 half + 1`` thick."""
        self.rect(cx - arm, cy - half, cx + arm, cy + half)
        return self.rect(cx - half, cy - arm, cx + half, cy + arm)

    def done(self) -> np.ndarray:
        self.blocked[0, 0] = self.blocked[SIZE - 1, SIZE - 1] = False
        return self.blocked


# -- maps 1-10: convex and non-convex obstacles ---------------------------------------------


def _map01() -> np.ndarray:
    """One large rectangle, x 10..30, y 24..40, across the upper triangle."""
    return _Canvas().rect(10, 24, 30, 40).done()


def _map02() -> np.ndarray:
    """One disc of radius 11 centred on (17, 32)."""
    return _Canvas().disc(17, 32, 11).done()


def _map03() -> np.ndarray:
    """A rectangle filling the top-left corner and one across the diagonal: curve between them."""
    c = _Canvas()
    c.rect(1, 30, 14, 49)
    c.rect(26, 20, 38, 33)
    return c.done()


def _map04() -> np.ndarray:
    """A large L shape (non-convex) whose corner points at the start, plus a small square."""
    c = _Canvas()
    c.l_shape(8, 16, 26, 22, 5)
    c.rect(30, 40, 35, 45)
    return c.done()


def _map05() -> np.ndarray:
    """A U-shaped cup opening upwards in the upper triangle (a trap for steep paths)."""
    return _Canvas().u_shape(6, 22, 24, 18, 4).done()


def _map06() -> np.ndarray:
    """A cross (plus sign) centred on (18, 31), which splits the routes around it in two."""
    return _Canvas().cross(18, 31, 11, 3).done()


def _map07() -> np.ndarray:
    """A convex hexagon across the diagonal, centred on (26, 30): go round its upper-left side."""
    hexagon = [(12, 30), (19, 42), (33, 42), (40, 30), (33, 18), (19, 18)]
    return _Canvas().polygon(hexagon).done()


def _map08() -> np.ndarray:
    """A non-convex five-pointed star centred on (19, 30)."""
    angles = np.pi / 2 + np.arange(10) * np.pi / 5
    radii = np.where(np.arange(10) % 2 == 0, 14.0, 6.0)
    star = [(19 + r * np.cos(a), 30 + r * np.sin(a)) for r, a in zip(radii, angles, strict=True)]
    return _Canvas().polygon(star).done()


def _map09() -> np.ndarray:
    """Six discs of radius 3 to 6, two of them on the diagonal and two near the top-left corner."""
    c = _Canvas()
    for cx, cy, r in [(14, 15, 4), (32, 33, 5), (5, 42, 5), (14, 46, 3), (20, 30, 3), (36, 45, 3)]:
        c.disc(cx, cy, r)
    return c.done()


def _map10() -> np.ndarray:
    """Mixed convex and non-convex shapes: an L, a disc, a triangle and a rectangle."""
    c = _Canvas()
    c.l_shape(4, 10, 12, 14, 3)
    c.disc(26, 36, 6)
    c.polygon([(4, 34), (16, 34), (10, 45)])
    c.rect(34, 42, 44, 45)
    return c.done()


# -- maps 11-13 and 19: narrow passages ---------------------------------------------------------


def _map11() -> np.ndarray:
    """A wall three cells thick (y = 28..30) across the upper triangle, with a 1-cell gap at x = 14."""
    c = _Canvas()
    c.rect(0, 28, 33, 30)
    c.clear(14, 28, 14, 30)
    return c.done()


def _map12() -> np.ndarray:
    """A vertical wall at x = 25 from below the diagonal to the top, with a 2-cell gap at y = 36..37.
    """
    c = _Canvas()
    c.rect(25, 18, 25, 49)
    c.clear(25, 36, 25, 37)
    return c.done()


def _map13() -> np.ndarray:
    """Two walls in series: a horizontal one at y = 19 with a 2-cell gap at x = 15..16, then a
    vertical one at x = 32 with a 2-cell gap at y = 43..44."""
    c = _Canvas()
    c.rect(0, 19, 24, 19)
    c.clear(15, 19, 16, 19)
    c.rect(32, 26, 32, 49)
    c.clear(32, 43, 32, 44)
    return c.done()


def _map19() -> np.ndarray:
    """Three staggered horizontal walls at y = 14, 24 and 35, each with a 2-cell gap, each gap
    further right than the last."""
    c = _Canvas()
    c.rect(0, 14, 16, 14)
    c.clear(10, 14, 11, 14)
    c.rect(0, 24, 26, 24)
    c.clear(15, 24, 16, 24)
    c.rect(0, 35, 37, 35)
    c.clear(20, 35, 21, 35)
    return c.done()


# -- maps 14-18 and 20: mixed ----------------------------------------------------------------


def _map14() -> np.ndarray:
    """A disc above a U-shaped cup, and a rectangle near the goal."""
    c = _Canvas()
    c.disc(12, 38, 7)
    c.u_shape(12, 16, 16, 12, 3)
    c.rect(36, 44, 42, 47)
    return c.done()


def _map15() -> np.ndarray:
    """A cross, two rectangles and a triangle."""
    c = _Canvas()
    c.cross(14, 26, 8, 2)
    c.rect(6, 38, 14, 42)
    c.rect(30, 34, 34, 46)
    c.polygon([(20, 36), (28, 36), (24, 46)])
    return c.done()


def _map16() -> np.ndarray:
    """A regular forest of small 3 x 3 blocks (every 8 cells) above the diagonal, and an L."""
    c = _Canvas()
    for cx in range(4, SIZE, 8):
        for cy in range(8, 41, 8):
            if cy - cx >= 4:
                c.disc(cx + (cy // 8) % 2 * 4, cy, 1.5)
    c.l_shape(30, 36, 10, 8, 2)
    return c.done()


def _map17() -> np.ndarray:
    """Two interlocking L shapes (non-convex) and a triangle."""
    c = _Canvas()
    c.l_shape(4, 14, 16, 12, 3)
    c.rect(12, 30, 30, 32)
    c.rect(28, 20, 30, 32)
    c.polygon([(6, 36), (14, 44), (6, 46)])
    return c.done()


def _map18() -> np.ndarray:
    """A staircase of rectangles parallel to the diagonal: stay close to it or climb early."""
    c = _Canvas()
    for k in range(5):
        c.rect(4 + 8 * k, 12 + 8 * k, 9 + 8 * k, 16 + 8 * k)
    c.disc(8, 34, 5)
    return c.done()


def _map20() -> np.ndarray:
    """Many shapes: a ring segment, a star, a disc, a rectangle and a U."""
    c = _Canvas()
    c.ring(0, 49, 12, 14)
    c.clear(0, 33, 4, 49)
    angles = np.pi / 2 + np.arange(10) * np.pi / 5
    radii = np.where(np.arange(10) % 2 == 0, 7.0, 3.0)
    c.polygon([(24 + r * np.cos(a), 34 + r * np.sin(a)) for r, a in zip(radii, angles, strict=True)])
    c.disc(10, 20, 4)
    c.rect(20, 22, 24, 26)
    c.u_shape(32, 40, 10, 6, 2)
    return c.done()


_BUILDERS: dict[str, Callable[[], np.ndarray]] = {
    f"map{i:02d}": globals()[f"_map{i:02d}"] for i in range(1, 21)
}


@cache
def _build() -> Mapping[str, GridMap]:
    return MappingProxyType(
        {name: GridMap(builder(), name=name) for name, builder in _BUILDERS.items()}
    )


def benchmark_maps() -> Mapping[str, GridMap]:
    """The 20 benchmark maps, an ordered read-only mapping ``"map01"`` .. ``"map20"`` -> GridMap.

    Each map is 50 x 50 with start ``(0, 0)`` and goal ``(49, 49)``; see the module docstring
    and :func:`benchmark_map_descriptions` for what each contains. The maps are built once
    and cached (they are immutable).

    Returns
    -------
    Mapping of str to GridMap
        In order ``map01`` .. ``map20``; the mapping cannot be modified.

    Examples
    --------
    >>> maps = benchmark_maps()
    >>> list(maps)[:3], len(maps)
    (['map01', 'map02', 'map03'], 20)
    >>> maps["map11"]
    GridMap(width=50, height=50, start=(0, 0), goal=(49, 49), blocked=99, name='map11')
    """
    return _build()


def benchmark_map_descriptions() -> Mapping[str, str]:
    """What each benchmark map contains, as a read-only mapping ``"map01"`` .. ``"map20"`` -> str.

    Examples
    --------
    >>> benchmark_map_descriptions()["map06"]
    'A cross (plus sign) centred on (18, 31), which splits the routes around it in two.'
    """
    return MappingProxyType(
        {name: " ".join((builder.__doc__ or "").split()) for name, builder in _BUILDERS.items()}
    )
