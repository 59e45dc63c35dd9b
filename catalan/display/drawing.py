"""Drawings of family objects with matplotlib (imported only when a drawing is made).

:func:`draw` picks the picture that suits the family: a mountain for Dyck paths, nested arcs for
parentheses, a grid with its diagonal for lattice paths and Lukasiewicz words, layered node-link
diagrams for trees, a polygon with its diagonals for triangulations, and so on; a family without a
picture of its own is drawn as the mountain of its Dyck word. Markers and line widths follow the
room each element gets on the axes, and a new figure grows with the object, so large objects stay
readable. :func:`to_svg` and :func:`to_png` render a drawing to a string or bytes; they are the
objects' ``_repr_svg_`` and ``_repr_png_`` (what Jupyter shows).
"""

from __future__ import annotations

import io
import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from catalan.display.drawing_work import census, drawing_work, new_axes_box
from catalan.display.layout import (
    HASSE_PICTURES_UPTO,
    PictureTable,
    hasse_labels,
    hasse_layout,
    is_hasse_diagram,
    north_east_points,
    polygon_points,
    tree_layout,
)
from catalan.errors import ArgumentTypeError, InvalidArgument
from catalan.families import (
    AreaSequence,
    AvoidingPermutation,
    BinaryTree,
    CatalanObject,
    DyckPath,
    LatticePath,
    LukasiewiczWord,
    NoncrossingMatching,
    NoncrossingPartition,
    OrderedForest,
    OrderedTree,
    ParallelogramPolyomino,
    Parentheses,
    Triangulation,
    YoungTableau,
)
from catalan.families._base import set_renderer
from catalan.limits import check_display, check_fits, check_work

if TYPE_CHECKING:
    from matplotlib.artist import Artist
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["Style", "check_drawing", "draw", "draw_hasse", "figure_size", "fit_cell_width",
           "is_hasse_diagram", "register_drawer", "render", "summary_png", "to_png", "to_svg"]

_DRAWERS = PictureTable()
_COLOR = "#1f5f99"


def register_drawer(cls: type) -> Callable[[Callable[..., None]], Callable[..., None]]:
    """Decorator: register ``func(obj, ax, style)`` as the drawing of ``cls`` objects.

    ``style`` is a :class:`Style`: the drawer takes its colour, sizes the markers and lines with
    :meth:`Style.sizes` once the axes limits are set, and passes its main artists to
    :meth:`Style.apply`.
    """

    return _DRAWERS.register(cls)


class Style:
    """The colour, marker size, line width and extra matplotlib keywords of one drawing.

    ``markersize`` and ``linewidth`` are in points; ``None`` lets :meth:`sizes` fit them to the
    room one element gets on the axes.
    """

    __slots__ = ("color", "kwargs", "linewidth", "markersize")

    def __init__(self, color: Any = _COLOR, markersize: float | None = None,
                 linewidth: float | None = None, kwargs: dict[str, Any] | None = None) -> None:
        self.color = color
        self.markersize = markersize
        self.linewidth = linewidth
        self.kwargs = dict(kwargs or {})

    def sizes(self, ax: Axes, spacing: float = 1.0, *, marker: float = 7.0,
              line: float = 2.0) -> tuple[float, float]:
        """``(markersize, linewidth)`` in points for elements ``spacing`` data units apart.

        The marker is at most ``marker`` points and at most 70 % of the spacing on screen (so
        neighbours never touch); the line is at most ``line`` points and at most 40 % of the
        marker, but not under 0.2 points. Explicit sizes given to :func:`draw` win.
        """
        unit = _points_per_unit(ax) * spacing
        ms = min(marker, 0.7 * unit)
        lw = max(0.2, min(line, 0.4 * max(ms, 0.5)))
        return (self.markersize if self.markersize is not None else ms,
                self.linewidth if self.linewidth is not None else lw)

    def apply(self, *artists: Artist) -> None:
        """Set the extra keywords on the drawing's main artists (``TypeError`` for one that an
        artist does not have)."""
        if not self.kwargs:
            return
        for artist in artists:
            try:
                artist.set(**self.kwargs)
            except AttributeError as exc:
                msg = (f"draw: {type(artist).__name__} has no property among "
                       f"{', '.join(sorted(self.kwargs))}: {exc}")
                raise ArgumentTypeError(msg) from None


def _check_properties(kwargs: dict[str, Any]) -> None:
    """Refuse, before any figure is made, a keyword that no line, patch or collection takes."""
    if not kwargs:
        return
    from matplotlib.collections import Collection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    unknown = sorted(key for key in kwargs
                     if not any(hasattr(cls, f"set_{key}") for cls in (Line2D, Patch, Collection)))
    if unknown:
        msg = (f"unknown style option(s) {', '.join(unknown)}: no matplotlib line, patch or "
               "collection has such a property (valid: color, title, markersize, linewidth, "
               "and artist properties such as alpha, zorder, linestyle, label)")
        raise ArgumentTypeError(msg)


def _points_per_unit(ax: Axes) -> float:
    """How many points one data unit spans on the axes (the smaller of x and y)."""
    fig = ax.figure
    box = ax.get_position()
    width_in, height_in = fig.get_size_inches()
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    ux = box.width * width_in * 72 / max(abs(x1 - x0), 1e-9)
    uy = box.height * height_in * 72 / max(abs(y1 - y0), 1e-9)
    return min(ux, uy)


def figure_size(obj: CatalanObject) -> tuple[float, float]:
    """The size in inches of a new figure for ``obj``: 4 x 4 up to size 10 or so, growing like
    ``n ** 0.75`` to at most 24 inches wide, so that a tree of size 1000 gets 24 x 12 inches.

    >>> import catalan
    >>> figure_size(catalan.DyckPath.parse("1100")), figure_size(catalan.sample("binary_tree", 1000, rng=1))
    ((4.0, 4.0), (24.0, 12.0))
    """
    if is_hasse_diagram(obj):
        return _hasse_figure_size(obj)
    if not isinstance(obj, CatalanObject):
        msg = f"figure_size expects a family object, got {type(obj).__name__}: {obj!r:.60}"
        raise ArgumentTypeError(msg)
    n = max(obj.size, 1)
    width = min(24.0, max(4.0, 0.6 * n ** 0.75))
    square = isinstance(obj, (LatticePath, LukasiewiczWord, Triangulation, NoncrossingPartition,
                              AvoidingPermutation))
    height = width if square else min(12.0, max(4.0, width / 2))
    return (width, height)


def draw(obj: CatalanObject, ax: Axes | None = None, *, color: Any = _COLOR,
         title: bool | str = True, markersize: float | None = None,
         linewidth: float | None = None, **kwargs: Any) -> Axes:
    """Draw a family object on ``ax`` (a new figure's axes when ``None``) and return the axes.

    Parameters
    ----------
    obj : CatalanObject or Hasse diagram
        Any object of a registered family, or a lattice's Hasse diagram
        (:func:`catalan.tamari_lattice` and the like; drawn by :func:`draw_hasse`).
    ax : matplotlib.axes.Axes, optional
        Where to draw. A new figure is sized by :func:`figure_size`.
    color : matplotlib colour
        The main colour.
    title : bool or str
        ``True`` for the object's text form (cut at 40 characters), a string, or ``False``.
    markersize, linewidth : float, optional
        In points; by default fitted to the room one element gets, so large objects do not
        become a blob (markers never wider than 70 % of the spacing of neighbours).
    **kwargs
        Other matplotlib artist properties (``alpha``, ``zorder``, ``linestyle``, ``label``,
        ...), set on the artists that draw the object itself.

    Raises
    ------
    TypeError
        If ``obj`` is not a family object, or an artist lacks a property in ``kwargs``.
    catalan.TooMuchWork
        If the drawing's work (:func:`check_drawing`: the lines, patches, texts and markers the
        family's drawer makes, counted from the object and weighed for the dearest format) is
        over the work limit (:func:`catalan.set_work_limit`): by default a tree of 25,000 nodes
        is drawn, a Dyck path as tall as 12,000 is not. Checked before any artist is made;
        :func:`to_svg`, :func:`to_png` and :func:`render` check it for their own format.

    Notes
    -----
    Cost: O(n) artists' data; matplotlib's rendering dominates.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import catalan
    >>> ax = catalan.draw(catalan.DyckPath.parse("110100"), alpha=0.5)
    >>> ax.get_title(), ax.lines[-1].get_alpha()
    ('110100', 0.5)
    """
    if is_hasse_diagram(obj):
        return draw_hasse(obj, ax, color=color, title=title, **kwargs)
    _check_object(obj, kwargs)
    check_drawing(obj, ax)  # before any artist (catalan.set_work_limit)
    style = Style(color, markersize, linewidth, kwargs)
    if ax is None:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=figure_size(obj))
        try:
            _draw_on(obj, ax, style, title)
        except BaseException:
            plt.close(fig)
            raise
    else:
        _draw_on(obj, ax, style, title)
    return ax


def _draw_on(obj: CatalanObject, ax: Axes, style: Style, title: bool | str) -> None:
    """The family's drawer (or the fallback) on ``ax``, then the title: checks done."""
    (_DRAWERS.get(type(obj)) or _draw_fallback)(obj, ax, style)
    _set_title(obj, ax, title)


def _check_object(obj: object, kwargs: dict[str, Any]) -> None:
    if not isinstance(obj, CatalanObject):
        msg = (f"draw expects a family object or a lattice's Hasse diagram, got "
               f"{type(obj).__name__}: {_short(obj)}")
        raise ArgumentTypeError(msg)
    _check_properties(kwargs)


def _set_title(obj: CatalanObject, ax: Axes, title: bool | str) -> None:
    if title is True:
        text = str(obj) or f"empty {type(obj).__name__}"
        ax.set_title(text if len(text) <= 40 else text[:37] + "...")
    elif title:
        ax.set_title(str(title))


def check_drawing(obj: CatalanObject, ax: Axes | None = None, fmt: str | None = None,
                  dpi: float = 100) -> None:
    """Refuse, before any artist is made, a drawing of ``obj`` over the work limit.

    The estimate (:func:`catalan.display.drawing_work.drawing_work`) counts the elements the
    family's drawer makes on ``ax`` (a new figure's axes when ``None``) and weighs them for the
    format ``fmt`` it is rendered to (``"svg"``, ``"png"`` at ``dpi``, ``"pdf"``; ``None``: the
    dearest, as for :func:`draw`, whose figure may be rendered in any). A drawer registered by
    a user is estimated per size unit (:func:`catalan.limits.display_work`).

    >>> import catalan
    >>> check_drawing(catalan.DyckPath((1,) * 20_000 + (0,) * 20_000))
    Traceback (most recent call last):
    ...
    catalan.errors.TooMuchWork: drawing an object of size 20,000 (20,002 line(s), 0 patch(es), 1 text(s), 0 marker(s) and segment(s)) would take an estimated ... work units (about 5... s of CPU), over the work limit of 30,000,000,000 units (about 30.0 s); raise it with catalan.set_work_limit
    """
    func = _DRAWERS.get(type(obj)) or _draw_fallback
    if func not in _BUILTIN_DRAWERS:
        check_display(obj.size, "drawing")
        return
    if ax is None:
        size = figure_size(obj)
        box = new_axes_box(size)
    else:
        pos = ax.get_position()
        width, height = ax.figure.get_size_inches()
        size, box = (width, height), (pos.width * width, pos.height * height)
    c = census(obj, box)
    check_work(drawing_work(obj, box, fmt, dpi, size, counted=c),
               f"drawing an object of size {obj.size:,} ({c.artists:,} line(s), {c.patches:,} "
               f"patch(es), {c.texts:,} text(s), {c.marks:,} marker(s) and segment(s))")


def _figure(obj: CatalanObject, fmt: str, dpi: float = 100, *, color: Any = _COLOR,
            title: bool | str = True, markersize: float | None = None,
            linewidth: float | None = None, **kwargs: Any) -> Figure:
    """:func:`draw` on a new pyplot-free figure, its work checked for ``fmt`` at ``dpi``."""
    from matplotlib.figure import Figure

    if is_hasse_diagram(obj):
        fig = Figure(figsize=figure_size(obj))
        draw_hasse(obj, fig.add_subplot(), color=color, title=title, **kwargs)
        return fig
    _check_object(obj, kwargs)
    check_drawing(obj, None, fmt, dpi)  # before the figure is made
    fig = Figure(figsize=figure_size(obj))
    _draw_on(obj, fig.add_subplot(), Style(color, markersize, linewidth, kwargs), title)
    return fig


def render(obj: CatalanObject, fmt: str, **style: Any) -> bytes:
    """The drawing of ``obj`` (:func:`draw`, with ``style``) as a ``fmt`` file's bytes (``"svg"``,
    ``"png"`` at 100 dpi or ``"pdf"``), its work checked for that format before it is drawn.

    >>> import catalan
    >>> render(catalan.DyckPath.parse("1100"), "pdf")[:5]
    b'%PDF-'
    """
    buffer = io.BytesIO()
    _figure(obj, fmt, **style).savefig(buffer, format=fmt, bbox_inches="tight")
    return buffer.getvalue()


def to_svg(obj: CatalanObject, **style: Any) -> str:
    """The drawing of ``obj`` (:func:`draw`, with ``style``) as an SVG document.

    Uses a bare :class:`matplotlib.figure.Figure` (no pyplot state, nothing left open).

    >>> import catalan
    >>> to_svg(catalan.BinaryTree.parse("[[.,.],.]")).lstrip().startswith("<?xml")
    True
    """
    buffer = io.StringIO()
    _figure(obj, "svg", **style).savefig(buffer, format="svg", bbox_inches="tight")
    return buffer.getvalue()


#: The resolutions :func:`to_png` accepts (FreeType cannot size text below about 10 dpi).
MIN_DPI, MAX_DPI = 10, 2400


def to_png(obj: CatalanObject, *, dpi: float = 100, **style: Any) -> bytes:
    """The drawing of ``obj`` (:func:`draw`, with ``style``) as PNG bytes.

    ``dpi`` is a real number in ``[MIN_DPI, MAX_DPI]``; the image (4 bytes a pixel of the
    figure at that resolution) must fit in the memory limit (:func:`catalan.set_memory_limit`),
    checked before it is rendered.

    Raises
    ------
    TypeError
        If ``dpi`` is not a real number (a bool included).
    ValueError
        If ``dpi`` is outside ``[MIN_DPI, MAX_DPI]``.
    catalan.TooLarge
        If the image would not fit in the memory limit.

    >>> import catalan
    >>> to_png(catalan.DyckPath.parse("1100"))[:4]
    b'\\x89PNG'
    """
    if isinstance(dpi, bool) or not isinstance(dpi, (int, float)) or isinstance(dpi, complex):
        msg = f"dpi must be a real number, got {dpi!r} of type {type(dpi).__name__}"
        raise ArgumentTypeError(msg)
    if not MIN_DPI <= dpi <= MAX_DPI:  # FreeType cannot size text below ~10 dpi
        msg = f"dpi must lie in [{MIN_DPI}, {MAX_DPI}], got {dpi!r}"
        raise InvalidArgument(msg)
    width, height = figure_size(obj)  # the image checked before anything is drawn
    check_fits(int(4 * math.ceil(width * dpi + 2) * math.ceil(height * dpi + 2)),
               f"a PNG of {width:.1f} x {height:.1f} inches at {dpi} dpi")
    fig = _figure(obj, "png", dpi, **style)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight")
    return buffer.getvalue()


def _tidy(ax: Axes, *, equal: bool = True) -> None:
    if equal:
        ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)


def _empty(ax: Axes, text: str) -> None:
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes)
    _tidy(ax, equal=False)


def _mountain(steps: tuple[int, ...], ax: Axes, style: Style) -> None:
    heights = [0]
    for s in steps:
        heights.append(heights[-1] + (1 if s else -1))
    top = max(heights)
    ax.set_xlim(-0.5, len(heights) - 0.5)
    ax.set_ylim(-0.5, top + 0.5)
    _tidy(ax)
    ms, lw = style.sizes(ax, marker=4 if len(heights) > 1 else 8)
    grid = 0.8 * min(1.0, lw)
    for h in range(top + 1):
        ax.plot([0, len(heights) - 1], [h, h], color="0.88", lw=grid, zorder=0)
    (line,) = ax.plot(range(len(heights)), heights, color=style.color, lw=lw,
                      marker="o" if ms >= 1 else "", ms=ms)
    style.apply(line)


@register_drawer(DyckPath)
def _draw_dyck(obj: DyckPath, ax: Axes, style: Style) -> None:
    _mountain(obj.steps, ax, style)


def _draw_fallback(obj: CatalanObject, ax: Axes, style: Style) -> None:
    """A family without a drawing of its own: the mountain of its Dyck word."""
    _mountain(obj._dyck_word(), ax, style)


@register_drawer(Parentheses)
def _draw_parentheses(obj: Parentheses, ax: Axes, style: Style) -> None:
    from matplotlib.patches import Arc

    width = max(len(obj.text), 1)
    ax.set_xlim(-0.7, width - 0.3)
    ax.set_ylim(-0.8, width / 2 + 0.3)
    _tidy(ax)
    _, lw = style.sizes(ax, line=1.5)
    font = min(10.0, 1.2 * _points_per_unit(ax))
    stack: list[int] = []
    arcs = []
    for i, ch in enumerate(obj.text):
        if font >= 3:
            ax.text(i, -0.15, ch, ha="center", va="top", fontsize=font, family="monospace")
        if ch == "(":
            stack.append(i)
        else:
            j = stack.pop()
            arcs.append(ax.add_patch(Arc(((i + j) / 2, 0), i - j, i - j, theta1=0, theta2=180,
                                         color=style.color, lw=lw)))
    style.apply(*arcs)


def _draw_grid_path(ax: Axes, points: list[tuple[int, int]], n: int, style: Style) -> None:
    ax.set_xlim(-0.3, n + 0.3)
    ax.set_ylim(-0.3, n + 0.3)
    _tidy(ax)
    ms, lw = style.sizes(ax, marker=4, line=2.2)
    grid = 0.8 * min(1.0, lw)
    for k in range(n + 1):
        ax.plot([0, n], [k, k], color="0.85", lw=grid, zorder=0)
        ax.plot([k, k], [0, n], color="0.85", lw=grid, zorder=0)
    ax.plot([0, n], [0, n], color="0.5", lw=min(1.0, lw), ls="--", zorder=1)
    xs, ys = zip(*points)
    (line,) = ax.plot(xs, ys, color=style.color, lw=lw, marker="o" if ms >= 1 else "", ms=ms,
                      zorder=2)
    style.apply(line)


@register_drawer(LatticePath)
def _draw_lattice(obj: LatticePath, ax: Axes, style: Style) -> None:
    _draw_grid_path(ax, list(obj.points()), obj.size, style)


@register_drawer(LukasiewiczWord)
def _draw_lukasiewicz(obj: LukasiewiczWord, ax: Axes, style: Style) -> None:
    # Parque's lattice path: node x sits at height t_1 + ... + t_x (x = 1..n), joined by segments.
    points = [(0, 0)]
    height = 0
    for x, t in enumerate(obj.degrees[:-1], start=1):
        height += t
        points.append((x, height))
    _draw_grid_path(ax, points, obj.size, style)


def _draw_tree(obj: OrderedTree | BinaryTree | OrderedForest, ax: Axes, style: Style) -> None:
    from matplotlib.collections import LineCollection

    xs, depth, parent = tree_layout(obj)
    if not xs:
        _empty(ax, "empty forest" if isinstance(obj, OrderedForest) else "empty tree")
        return
    ax.set_xlim(min(xs) - 0.7, max(xs) + 0.7)
    ax.set_ylim(-max(depth) - 0.6, 0.6)
    _tidy(ax, equal=False)
    spacing = 0.5 if isinstance(obj, (OrderedTree, OrderedForest)) else 1.0  # half steps
    ms, lw = style.sizes(ax, spacing, marker=8, line=1.2)
    segments = [((xs[p], -depth[p]), (xs[v], -depth[v])) for v, p in enumerate(parent) if p >= 0]
    edges = ax.add_collection(LineCollection(segments, colors="0.35", linewidths=lw, zorder=1))
    (nodes,) = ax.plot(xs, [-d for d in depth], ls="none", marker="o", ms=ms, color=style.color,
                       mec="white", mew=min(0.8, ms / 8), zorder=2)
    style.apply(edges, nodes)


register_drawer(OrderedTree)(_draw_tree)
register_drawer(BinaryTree)(_draw_tree)


@register_drawer(Triangulation)
def _draw_triangulation(obj: Triangulation, ax: Axes, style: Style) -> None:
    m = obj.size + 2
    pts = polygon_points(m, offset=0.5)
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.3, 1.3)
    _tidy(ax)
    side = 2 * math.sin(math.pi / m)
    _, lw = style.sizes(ax, side, line=1.8)
    artists = [ax.plot(*zip(*pts, pts[0]), color="0.2", lw=lw)[0]]
    for i, j in sorted(obj.diagonals):
        artists.append(ax.plot([pts[i][0], pts[j][0]], [pts[i][1], pts[j][1]],
                               color=style.color, lw=0.85 * lw)[0])
    font = min(8.0, 0.5 * side * _points_per_unit(ax))
    if font >= 3:
        for k, (x, y) in enumerate(pts):
            ax.annotate(str(k), (x, y), textcoords="offset points", xytext=(font * x, font * y),
                        ha="center", va="center", fontsize=font)
    style.apply(*artists)


@register_drawer(NoncrossingPartition)
def _draw_noncrossing_partition(obj: NoncrossingPartition, ax: Axes, style: Style) -> None:
    # Points 1..n clockwise on a circle from the top; each block is the convex polygon of its points.
    from matplotlib.patches import Polygon

    n = obj.size
    pts = polygon_points(n, clockwise=True)
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.3, 1.3)
    _tidy(ax)
    side = 2 * math.sin(math.pi / max(n, 2))
    ms, lw = style.sizes(ax, side, marker=6, line=1.8)
    circle = polygon_points(100)
    ax.plot(*zip(*circle, circle[0]), color="0.85", lw=0.8, zorder=0)
    artists: list[Any] = []
    for block in obj.blocks:
        corners = [pts[x - 1] for x in block]
        if len(block) >= 3:
            artists.append(ax.add_patch(Polygon(corners, closed=True, facecolor=style.color,
                                                alpha=0.3, edgecolor=style.color, lw=lw, zorder=1)))
        elif len(block) == 2:
            artists.append(ax.plot(*zip(*corners), color=style.color, lw=lw, zorder=1)[0])
    if pts:
        artists.append(ax.plot(*zip(*pts), ls="none", marker="o", ms=ms, color=style.color,
                               mec="white", zorder=2)[0])
    font = min(8.0, 0.5 * side * _points_per_unit(ax))
    if font >= 3:
        for k, (x, y) in enumerate(pts, start=1):
            ax.annotate(str(k), (x, y), textcoords="offset points", xytext=(font * x, font * y),
                        ha="center", va="center", fontsize=font)
    style.apply(*artists)


@register_drawer(NoncrossingMatching)
def _draw_noncrossing_matching(obj: NoncrossingMatching, ax: Axes, style: Style) -> None:
    # Points 1..2n on a line, each arc a half circle above it.
    from matplotlib.patches import Arc

    m = 2 * obj.size
    if not m:
        _empty(ax, "empty matching")
        return
    ax.set_xlim(0.3, m + 0.7)
    ax.set_ylim(-1.0, max(m, 2) / 2 + 0.3)
    _tidy(ax)
    ms, lw = style.sizes(ax, marker=4.5, line=1.5)
    arcs = [ax.add_patch(Arc(((i + j) / 2, 0), j - i, j - i, theta1=0, theta2=180,
                             color=style.color, lw=lw)) for i, j in obj.arcs]
    if ms >= 1:
        ax.plot(range(1, m + 1), [0] * m, ls="none", marker="o", ms=ms, color="0.2", zorder=2)
    font = min(8.0, 0.8 * _points_per_unit(ax))
    if font >= 3:
        for k in range(1, m + 1):
            ax.text(k, -0.25, str(k), ha="center", va="top", fontsize=font)
    style.apply(*arcs)


@register_drawer(AvoidingPermutation)
def _draw_avoiding_permutation(obj: AvoidingPermutation, ax: Axes, style: Style) -> None:
    # The permutation plot: a dot at (i, pi(i)) on an n x n grid.
    n = obj.size
    if not n:
        _empty(ax, "empty permutation")
        return
    ax.set_xlim(0.3, n + 0.7)
    ax.set_ylim(0.3, n + 0.7)
    _tidy(ax)
    ms, lw = style.sizes(ax, marker=6.5)
    if n <= 200:
        for k in range(1, n + 1):
            ax.plot([0.5, n + 0.5], [k, k], color="0.9", lw=0.8 * min(1.0, lw), zorder=0)
            ax.plot([k, k], [0.5, n + 0.5], color="0.9", lw=0.8 * min(1.0, lw), zorder=0)
    (dots,) = ax.plot(range(1, n + 1), obj.values, ls="none", marker="o", ms=max(ms, 0.5),
                      color=style.color, zorder=2)
    style.apply(dots)


@register_drawer(YoungTableau)
def _draw_young_tableau(obj: YoungTableau, ax: Axes, style: Style) -> None:
    # English notation: the top row above the bottom one, one unit box per entry.
    from matplotlib.patches import Rectangle

    n = obj.size
    if not n:
        _empty(ax, "empty tableau")
        return
    ax.set_xlim(-0.2, max(n, 1) + 0.2)
    ax.set_ylim(-2.2, 0.2)
    _tidy(ax)
    _, lw = style.sizes(ax, line=1.5)
    font = min(9.0, 0.4 * _points_per_unit(ax))
    boxes = []
    for r, row in enumerate(obj.rows):
        for c, entry in enumerate(row):
            boxes.append(ax.add_patch(Rectangle((c, -r - 1), 1, 1, facecolor="white",
                                                edgecolor=style.color, lw=lw)))
            if font >= 3:
                ax.text(c + 0.5, -r - 0.5, str(entry), ha="center", va="center", fontsize=font)
    style.apply(*boxes)


def fit_cell_width(svg: str) -> str:
    """The SVG with its root element scaled down to the width of its container when wider
    (``max-width: 100%; height: auto``; the ``viewBox`` keeps the proportions): what the
    notebook shows, so a drawing of size 100 or more never overflows the cell.

    >>> fit_cell_width('<?xml version="1.0"?>\\n<svg width="900pt" viewBox="0 0 900 40">')
    '<?xml version="1.0"?>\\n<svg style="max-width: 100%; height: auto" width="900pt" viewBox="0 0 900 40">'
    """
    return svg.replace("<svg ", '<svg style="max-width: 100%; height: auto" ', 1)


def _notebook_svg(obj: Any) -> str:
    return fit_cell_width(to_svg(obj))


def summary_png(obj: CatalanObject, *, points: int = 2000, dpi: float = 80) -> bytes:
    """A summary picture of a huge object, as PNG: the mountain of its Dyck word, each of at most
    ``points`` buckets of steps drawn by its lowest and highest height (so the envelope is exact).

    What the notebook shows above :data:`catalan.families.NOTEBOOK_MAX_SIZE`, where the full
    drawing would take long and weigh megabytes. O(n) with numpy.

    >>> import catalan
    >>> summary_png(catalan.sample("binary_tree", 30000, rng=1))[:4]
    b'\\x89PNG'
    """
    import numpy as np
    from matplotlib.figure import Figure

    word = np.asarray(obj._dyck_word(), dtype=np.int8)
    heights = np.concatenate(([0], np.cumsum(2 * word.astype(np.int64) - 1)))
    bucket = max(1, -(-heights.size // points))
    pad = (-heights.size) % bucket
    padded = np.concatenate((heights, np.full(pad, heights[-1])))
    blocks = padded.reshape(-1, bucket)
    xs = np.arange(blocks.shape[0]) * bucket
    fig = Figure(figsize=(8.0, 2.6))
    ax = fig.add_subplot()
    ax.fill_between(xs, blocks.min(axis=1), blocks.max(axis=1), color=_COLOR, lw=0)
    ax.plot(xs, blocks.max(axis=1), color=_COLOR, lw=0.8)
    ax.set_xlim(0, max(heights.size - 1, 1))
    ax.set_ylim(bottom=0)
    ax.set_xlabel("step of the Dyck word")
    ax.set_ylabel("height")
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    ax.set_title(f"{type(obj).__name__} of size {obj.size:,}: summary (the mountain of its "
                 f"Dyck word{f', {bucket} steps per column' if bucket > 1 else ''})", fontsize=9)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight")
    return buffer.getvalue()


def _short(obj: object) -> str:
    text = repr(obj)
    return text if len(text) <= 80 else f"{text[:77]}..."


# -- Hasse diagrams ----------------------------------------------------------------------------

def _hasse_shape(graph: Any) -> tuple[int, int]:
    pos = hasse_layout(graph.nodes, graph.edges)
    layers: dict[int, int] = {}
    for _, k in pos.values():
        layers[k] = layers.get(k, 0) + 1
    return (max(layers.values(), default=1), len(layers) or 1)


def _hasse_figure_size(graph: Any) -> tuple[float, float]:
    wide, tall = _hasse_shape(graph)
    if graph.number_of_nodes() <= HASSE_PICTURES_UPTO:  # pictures at the nodes (draw_hasse)
        return (min(16.0, max(4.0, 1.7 * wide)), min(16.0, max(3.0, 1.2 * tall)))
    return (min(16.0, max(4.0, 1.1 * wide)), min(16.0, max(3.0, 0.8 * tall)))


def draw_hasse(graph: Any, ax: Axes | None = None, *, labels: str = "auto", color: Any = _COLOR,
               title: bool | str = True, **kwargs: Any) -> Axes:
    """Draw a lattice's Hasse diagram, layered by rank (:func:`catalan.display.layout.hasse_layout`).

    Parameters
    ----------
    graph : networkx.DiGraph
        A Hasse diagram as :func:`catalan.lattice` returns it (edges go up, to the covering
        element).
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure sized to the layers when ``None``.
    labels : {"auto", "pictures", "text", "none"}
        What stands at each node: a small drawing of the object, its text form, or a dot.
        ``"auto"``: pictures up to 14 nodes (the Tamari lattice of 4), text up to 60, dots beyond
        (:func:`catalan.display.layout.hasse_labels`).
    color : matplotlib colour
        The colour of the nodes and pictures.
    title : bool or str
        ``True`` for the lattice's name and size, a string, or ``False``.
    **kwargs
        Line properties for the cover edges (``alpha``, ``linewidth``, ``linestyle``, ...).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import catalan
    >>> ax = catalan.draw(catalan.tamari_lattice(3))
    >>> ax.get_title(), len(ax.child_axes)
    ('Tamari lattice, n = 3 (5 elements, 5 covers)', 5)
    >>> len(catalan.draw(catalan.stanley_lattice(4), labels="text").texts)
    14
    """
    if not is_hasse_diagram(graph):
        msg = f"draw_hasse expects a lattice's Hasse diagram, got {type(graph).__name__}: {_short(graph)}"
        raise ArgumentTypeError(msg)
    nodes = list(graph.nodes)
    labels = hasse_labels(labels, len(nodes))
    from matplotlib.collections import LineCollection

    pos = hasse_layout(nodes, graph.edges)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=_hasse_figure_size(graph))
    xs = [x for x, _ in pos.values()] or [0.0]
    ys = [y for _, y in pos.values()] or [0]
    ax.set_xlim(min(xs) - 0.6, max(xs) + 0.6)
    ax.set_ylim(min(ys) - 0.6, max(ys) + 0.6)
    _tidy(ax, equal=False)
    edges = LineCollection([(pos[a], pos[b]) for a, b in graph.edges],
                           colors="0.55", linewidths=1.0, zorder=1)
    ax.add_collection(edges)
    if kwargs:
        try:
            edges.set(**kwargs)
        except AttributeError as exc:
            msg = f"draw_hasse: the cover edges have no property among {', '.join(sorted(kwargs))}: {exc}"
            raise ArgumentTypeError(msg) from None
    if labels == "none" or labels == "text":
        ax.scatter(xs, ys, s=12 if labels == "none" else 0, color=color, zorder=2)
    if labels == "text":
        size = max(5.0, min(9.0, 0.9 * _points_per_unit(ax) / max(len(str(v)) for v in nodes) * 1.6))
        for v, (x, y) in pos.items():
            ax.text(x, y, str(v) or "(empty)", ha="center", va="center", fontsize=size,
                    family="monospace", zorder=3,
                    bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": color, "lw": 0.6})
    elif labels == "pictures":
        box = 0.72
        for v, (x, y) in pos.items():
            inset = ax.inset_axes((x - box / 2, y - box / 2, box, box), transform=ax.transData,
                                  zorder=3)
            draw(v, inset, color=color, title=False)
            inset.set_facecolor("white")
            inset.patch.set_visible(True)
    if title is True:
        name = str(graph.graph.get("name", "")).capitalize() or "Hasse diagram"
        ax.set_title(f"{name} lattice, n = {graph.graph.get('n', '?')} "
                     f"({len(nodes)} elements, {graph.number_of_edges()} covers)")
    elif title:
        ax.set_title(str(title))
    return ax


set_renderer("svg", to_svg)
set_renderer("png", to_png)
set_renderer("notebook_svg", _notebook_svg)
set_renderer("summary_png", summary_png)


# The pattern classes, forests, bracketings and nonnesting families: layout.PICTURED_AS.


@register_drawer(AreaSequence)
def _draw_area_sequence(obj: AreaSequence, ax: Axes, style: Style) -> None:
    # The north/east path whose row i has a_i whole cells above the diagonal.
    _draw_grid_path(ax, north_east_points(obj._dyck_word()), obj.size, style)


@register_drawer(ParallelogramPolyomino)
def _draw_polyomino(obj: ParallelogramPolyomino, ax: Axes, style: Style) -> None:
    # One unit square per cell: column i holds rows bottom..top.
    from matplotlib.patches import Rectangle

    if not obj.columns:
        _empty(ax, "empty polyomino")
        return
    ax.set_xlim(-0.3, obj.width + 0.3)
    ax.set_ylim(-0.3, obj.height + 0.3)
    _tidy(ax)
    _, lw = style.sizes(ax, line=1.0)
    cells = [ax.add_patch(Rectangle((i, y), 1, 1, facecolor=style.color, alpha=0.35,
                                    edgecolor=style.color, lw=lw))
             for i, (b, t) in enumerate(obj.columns) for y in range(b, t + 1)]
    style.apply(*cells)


#: The package's own drawers, whose elements :func:`check_drawing` counts (a user's is estimated
#: per size unit).
_BUILTIN_DRAWERS = _DRAWERS.functions() | {_draw_fallback}
