"""Drawings of family objects with matplotlib (imported only when a drawing is made).

:func:`draw` picks the picture that suits the family: a mountain for Dyck paths, nested arcs for
parentheses, a grid with its diagonal for lattice paths and Lukasiewicz words, layered node-link
diagrams for trees, a polygon with its diagonals for triangulations; a family without a picture of
its own (one you registered) is drawn as the mountain of its Dyck word.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from catalan.families import (
    AvoidingPermutation,
    BinaryTree,
    CatalanObject,
    DyckPath,
    LatticePath,
    LukasiewiczWord,
    NoncrossingMatching,
    NoncrossingPartition,
    OrderedTree,
    Parentheses,
    Triangulation,
    YoungTableau,
)
from catalan.families._preorder import tree_links

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["draw", "register_drawer"]

_DRAWERS: dict[type, Callable[..., None]] = {}
_COLOR = "#1f5f99"


def register_drawer(cls: type) -> Callable[[Callable[..., None]], Callable[..., None]]:
    """Decorator: register ``func(obj, ax, **style)`` as the drawing of ``cls`` objects."""

    def decorate(func: Callable[..., None]) -> Callable[..., None]:
        _DRAWERS[cls] = func
        return func

    return decorate


def draw(obj: CatalanObject, ax: Axes | None = None, **style: Any) -> Axes:
    """Draw a family object on ``ax`` (a new figure's axes when ``None``) and return the axes.

    Parameters
    ----------
    obj : CatalanObject
        Any object of a registered family.
    ax : matplotlib.axes.Axes, optional
        Where to draw.
    **style
        ``color`` (the main colour) and ``title`` (``True`` for the object's text form, a string,
        or ``False``).

    Raises
    ------
    TypeError
        If ``obj`` is not an object of a Catalan family, or a style option is unknown.

    Notes
    -----
    A family with no drawing of its own (one added with :func:`catalan.register_family`) is
    drawn as the mountain of its Dyck word (the family's ``_dyck_word``), so every family can be
    drawn; :func:`register_drawer` gives it a picture of its own.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import catalan
    >>> ax = catalan.draw(catalan.DyckPath.parse("110100"))
    >>> ax.get_title()
    '110100'
    """
    func = _DRAWERS.get(type(obj))
    if func is None:
        if not isinstance(obj, CatalanObject):
            msg = (f"no drawing for {type(obj).__name__}; draw takes an object of a Catalan "
                   f"family (with a picture of its own: "
                   f"{', '.join(sorted(c.__name__ for c in _DRAWERS))})")
            raise TypeError(msg)
        func = _draw_by_dyck_word
    color = style.pop("color", _COLOR)
    title = style.pop("title", True)
    if style:
        msg = f"unknown style option(s) {', '.join(sorted(style))}; valid: color, title"
        raise TypeError(msg)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(4, 4))
    func(obj, ax, color=color)
    if title is True:
        text = str(obj) or f"empty {type(obj).__name__}"
        ax.set_title(text if len(text) <= 40 else text[:37] + "...")
    elif title:
        ax.set_title(str(title))
    return ax


def _tidy(ax: Axes, *, equal: bool = True) -> None:
    if equal:
        ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)


@register_drawer(DyckPath)
def _draw_dyck(obj: DyckPath, ax: Axes, *, color: str) -> None:
    heights = obj.heights()
    xs = range(len(heights))
    top = max(heights)
    for h in range(top + 1):
        ax.plot([0, len(heights) - 1], [h, h], color="0.88", lw=0.8, zorder=0)
    ax.plot(xs, heights, color=color, lw=2, marker="o", ms=3 if len(heights) > 1 else 8)
    ax.set_xlim(-0.5, len(heights) - 0.5)
    ax.set_ylim(-0.5, top + 0.5)
    _tidy(ax)


def _draw_by_dyck_word(obj: CatalanObject, ax: Axes, *, color: str) -> None:
    """Any family: the mountain of the Dyck word of its order isomorphism."""
    _draw_dyck(DyckPath._from_trusted(tuple(obj._dyck_word())), ax, color=color)


@register_drawer(Parentheses)
def _draw_parentheses(obj: Parentheses, ax: Axes, *, color: str) -> None:
    from matplotlib.patches import Arc

    stack: list[int] = []
    for i, ch in enumerate(obj.text):
        ax.text(i, -0.15, ch, ha="center", va="top", fontsize=10, family="monospace")
        if ch == "(":
            stack.append(i)
        else:
            j = stack.pop()
            ax.add_patch(Arc(((i + j) / 2, 0), i - j, i - j, theta1=0, theta2=180, color=color,
                             lw=1.5))
    width = max(len(obj.text), 1)
    ax.set_xlim(-0.7, width - 0.3)
    ax.set_ylim(-0.8, width / 2 + 0.3)
    _tidy(ax)


def _draw_grid_path(ax: Axes, points: list[tuple[int, int]], n: int, color: str) -> None:
    for k in range(n + 1):
        ax.plot([0, n], [k, k], color="0.85", lw=0.8, zorder=0)
        ax.plot([k, k], [0, n], color="0.85", lw=0.8, zorder=0)
    ax.plot([0, n], [0, n], color="0.5", lw=1, ls="--", zorder=1)
    xs, ys = zip(*points)
    ax.plot(xs, ys, color=color, lw=2.2, marker="o", ms=3, zorder=2)
    ax.set_xlim(-0.3, n + 0.3)
    ax.set_ylim(-0.3, n + 0.3)
    _tidy(ax)


@register_drawer(LatticePath)
def _draw_lattice(obj: LatticePath, ax: Axes, *, color: str) -> None:
    _draw_grid_path(ax, list(obj.points()), obj.size, color)


@register_drawer(LukasiewiczWord)
def _draw_lukasiewicz(obj: LukasiewiczWord, ax: Axes, *, color: str) -> None:
    # Parque's lattice path: node x sits at height t_1 + ... + t_x (x = 1..n), joined by segments.
    points = [(0, 0)]
    height = 0
    for x, t in enumerate(obj.degrees[:-1], start=1):
        height += t
        points.append((x, height))
    _draw_grid_path(ax, points, obj.size, color)


def _draw_layered(ax: Axes, xs: list[float], depth: list[int], parent: list[int], color: str,
                  labels: list[str] | None = None) -> None:
    for v, p in enumerate(parent):
        if p >= 0:
            ax.plot([xs[p], xs[v]], [-depth[p], -depth[v]], color="0.35", lw=1.2, zorder=1)
    ax.scatter(xs, [-d for d in depth], s=60, color=color, zorder=2, edgecolors="white")
    if labels:
        for v, text in enumerate(labels):
            ax.annotate(text, (xs[v], -depth[v]), textcoords="offset points", xytext=(6, 4),
                        fontsize=7, color="0.3")
    if xs:
        ax.set_xlim(min(xs) - 0.7, max(xs) + 0.7)
        ax.set_ylim(-max(depth) - 0.6, 0.6)
    _tidy(ax, equal=False)


@register_drawer(OrderedTree)
def _draw_ordered(obj: OrderedTree, ax: Axes, *, color: str) -> None:
    degrees = obj.preorder_degrees()
    parent, _, depth = tree_links(degrees)
    m = len(degrees)
    # Leaves get consecutive x in preorder; a parent sits midway between its first and last child
    # (children come after their parent in preorder, so a backward pass sees them first).
    xs = [0.0] * m
    leaf = 0
    for v in range(m):
        if not degrees[v]:
            xs[v] = float(leaf)
            leaf += 1
    first = [-1] * m
    last = [-1] * m
    for v in range(m - 1, 0, -1):
        p = parent[v]
        if last[p] < 0:
            last[p] = v
        first[p] = v
    for v in range(m - 1, -1, -1):
        if degrees[v]:
            xs[v] = (xs[first[v]] + xs[last[v]]) / 2
    _draw_layered(ax, xs, depth, parent, color)


@register_drawer(BinaryTree)
def _draw_binary(obj: BinaryTree, ax: Axes, *, color: str) -> None:
    parent, side, depth = tree_links(obj.code(), binary=True)
    if not parent:
        ax.text(0.5, 0.5, "empty tree", ha="center", va="center", transform=ax.transAxes)
        _tidy(ax, equal=False)
        return
    left = [-1] * len(parent)
    right = [-1] * len(parent)
    for v in range(1, len(parent)):
        (right if side[v] else left)[parent[v]] = v
    # In-order position as x, computed without recursion.
    xs = [0.0] * len(parent)
    order = 0
    walk: list[int] = []
    v = 0
    while walk or v >= 0:
        while v >= 0:
            walk.append(v)
            v = left[v]
        v = walk.pop()
        xs[v] = float(order)
        order += 1
        v = right[v]
    _draw_layered(ax, xs, depth, parent, color)


@register_drawer(Triangulation)
def _draw_triangulation(obj: Triangulation, ax: Axes, *, color: str) -> None:
    m = obj.size + 2
    angles = [math.pi / 2 + 2 * math.pi * k / m + math.pi / m for k in range(m)]
    pts = [(math.cos(a), math.sin(a)) for a in angles]
    for k in range(m):
        (x0, y0), (x1, y1) = pts[k], pts[(k + 1) % m]
        ax.plot([x0, x1], [y0, y1], color="0.2", lw=1.8)
    for i, j in sorted(obj.diagonals):
        ax.plot([pts[i][0], pts[j][0]], [pts[i][1], pts[j][1]], color=color, lw=1.5)
    for k, (x, y) in enumerate(pts):
        ax.annotate(str(k), (x, y), textcoords="offset points", xytext=(8 * x, 8 * y),
                    ha="center", va="center", fontsize=8)
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.3, 1.3)
    _tidy(ax)


# -- issue 3 families ------------------------------------------------------------------------
def _empty(ax: Axes, text: str) -> None:
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes)
    _tidy(ax, equal=False)


@register_drawer(NoncrossingPartition)
def _draw_noncrossing_partition(obj: NoncrossingPartition, ax: Axes, *, color: str) -> None:
    # Points 1..n clockwise on a circle from the top; each block is the convex polygon of its points.
    from matplotlib.patches import Polygon

    n = obj.size
    angles = [math.pi / 2 - 2 * math.pi * k / max(n, 1) for k in range(n)]
    pts = [(math.cos(a), math.sin(a)) for a in angles]
    circle = [(math.cos(2 * math.pi * t / 100), math.sin(2 * math.pi * t / 100)) for t in range(101)]
    ax.plot(*zip(*circle), color="0.85", lw=0.8, zorder=0)
    for block in obj.blocks:
        corners = [pts[x - 1] for x in block]
        if len(block) >= 3:
            ax.add_patch(Polygon(corners, closed=True, facecolor=color, alpha=0.3, edgecolor=color,
                                 lw=1.5, zorder=1))
        elif len(block) == 2:
            ax.plot(*zip(*corners), color=color, lw=1.8, zorder=1)
    if pts:
        ax.scatter(*zip(*pts), s=30, color=color, zorder=2, edgecolors="white")
    for k, (x, y) in enumerate(pts, start=1):
        ax.annotate(str(k), (x, y), textcoords="offset points", xytext=(9 * x, 9 * y),
                    ha="center", va="center", fontsize=8)
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.3, 1.3)
    _tidy(ax)


@register_drawer(NoncrossingMatching)
def _draw_noncrossing_matching(obj: NoncrossingMatching, ax: Axes, *, color: str) -> None:
    # Points 1..2n on a line, each arc a half circle above it.
    from matplotlib.patches import Arc

    m = 2 * obj.size
    if not m:
        _empty(ax, "empty matching")
        return
    for i, j in obj.arcs:
        ax.add_patch(Arc(((i + j) / 2, 0), j - i, j - i, theta1=0, theta2=180, color=color, lw=1.5))
    if m:
        ax.scatter(range(1, m + 1), [0] * m, s=20, color="0.2", zorder=2)
    for k in range(1, m + 1):
        ax.text(k, -0.25, str(k), ha="center", va="top", fontsize=8)
    ax.set_xlim(0.3, m + 0.7)
    ax.set_ylim(-1.0, max(m, 2) / 2 + 0.3)
    _tidy(ax)


@register_drawer(AvoidingPermutation)
def _draw_avoiding_permutation(obj: AvoidingPermutation, ax: Axes, *, color: str) -> None:
    # The permutation plot: a dot at (i, pi(i)) on an n x n grid.
    n = obj.size
    if not n:
        _empty(ax, "empty permutation")
        return
    for k in range(1, n + 1):
        ax.plot([0.5, n + 0.5], [k, k], color="0.9", lw=0.8, zorder=0)
        ax.plot([k, k], [0.5, n + 0.5], color="0.9", lw=0.8, zorder=0)
    if n:
        ax.scatter(range(1, n + 1), obj.values, s=40, color=color, zorder=2)
    ax.set_xlim(0.3, n + 0.7)
    ax.set_ylim(0.3, n + 0.7)
    _tidy(ax)


@register_drawer(YoungTableau)
def _draw_young_tableau(obj: YoungTableau, ax: Axes, *, color: str) -> None:
    # English notation: the top row above the bottom one, one unit box per entry.
    from matplotlib.patches import Rectangle

    n = obj.size
    if not n:
        _empty(ax, "empty tableau")
        return
    for r, row in enumerate(obj.rows):
        for c, entry in enumerate(row):
            ax.add_patch(Rectangle((c, -r - 1), 1, 1, facecolor="white", edgecolor=color, lw=1.5))
            ax.text(c + 0.5, -r - 0.5, str(entry), ha="center", va="center", fontsize=9)
    ax.set_xlim(-0.2, max(n, 1) + 0.2)
    ax.set_ylim(-2.2, 0.2)
    _tidy(ax)
