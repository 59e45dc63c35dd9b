"""Pictures of maps and paths: :func:`draw_map` (matplotlib, imported only when drawing).

Conventions: cell ``(x, y)`` is the unit square centred on the integer point ``(x, y)``, so the
axes run from ``-0.5`` to ``W - 0.5`` and ``-0.5`` to ``H - 0.5`` with ``y = 0`` at the bottom;
a path is drawn as the polyline through its node coordinates.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from planning.maps.grid import GridMap

__all__ = ["draw_map"]


def _clean(points: np.ndarray, what: str) -> np.ndarray:
    """An ``(N, 2)`` float array, with the rows holding a negative coordinate (not drawn) removed."""
    if points.ndim != 2 or points.shape[1] != 2:
        msg = f"{what} must have shape (N, 2) of (x, y) nodes; got shape {points.shape}"
        raise ValueError(msg)
    return points[(points >= 0).all(axis=1)].astype(float)


def _endpoints(grid: GridMap, paths: Any) -> tuple[tuple[int, int], tuple[int, int]]:
    """The start and goal to mark: those of a path batch's frame (its overrides), else the map's."""
    frame = getattr(paths, "frame", None)
    if frame is not None and hasattr(frame, "start") and hasattr(frame, "goal"):
        return tuple(frame.start), tuple(frame.goal)
    return grid.start, grid.goal


def _polylines(paths: Any) -> list[np.ndarray]:
    """Normalise the accepted path inputs to a list of ``(N, 2)`` arrays (see :func:`draw_map`)."""
    if paths is None:
        return []
    if hasattr(paths, "nodes") and hasattr(paths, "frame"):  # a PathBatch of planning.lattice.sampler
        nodes = np.asarray(paths.nodes)
        feasible = np.asarray(getattr(paths, "feasible", np.ones(len(nodes), dtype=bool)))
        complete = feasible | (not getattr(paths, "stopped", False))
        goal = np.asarray(paths.frame.goal, dtype=float)
        out = []
        for i in range(nodes.shape[0]):
            line = _clean(nodes[i], "batch nodes")
            if complete[i] and len(line) and not np.array_equal(line[-1], goal):
                line = np.vstack([line, goal])  # the final vertical climb
            out.append(line)
        return out
    if hasattr(paths, "polyline"):  # one PathResult
        return [_clean(np.asarray(paths.polyline, dtype=float).reshape(-1, 2), "polyline")]
    if isinstance(paths, np.ndarray):
        if paths.ndim == 3:
            return [_clean(p, "each path") for p in paths]
        return [_clean(paths, "a path")]
    items = list(paths)
    if not items:
        return []
    first = items[0]
    if hasattr(first, "polyline") or (hasattr(first, "nodes") and hasattr(first, "frame")):
        return [line for item in items for line in _polylines(item)]
    array = np.asarray(first, dtype=object)
    if array.ndim == 1 and len(array) == 2 and np.isscalar(array[0]):  # one path of (x, y) pairs
        return [_clean(np.asarray(items, dtype=float), "a path")]
    return [_clean(np.asarray(p, dtype=float), "each path") for p in items]


#: The style keywords of :func:`draw_map` and their defaults (``alpha=None``: 1 for one path,
#: 0.25 for several).
STYLE: Mapping[str, Any] = MappingProxyType(
    {"alpha": None, "color": "tab:blue", "linewidth": 1.5, "cell_color": "tab:orange"})


def draw_map(
    grid: GridMap,
    paths: Any = None,
    ax: Axes | None = None,
    *,
    cells: Iterable[tuple[int, int]] | None = None,
    endpoints: bool = True,
    start: tuple[int, int] | None = None,
    goal: tuple[int, int] | None = None,
    title: str | None = None,
    **style: Any,
) -> Axes:
    """Draw a map (blocked cells dark, ``y = 0`` at the bottom), its start and goal, and paths.

    Many paths are drawn with transparency, so that routes shared by many paths show darker, as
    in the figures of the lattice-path paper; a single path is drawn opaque. A path that is not
    collision free (a :class:`~planning.lattice.sampler.PathResult` or a plan's result) is drawn
    dashed in red, up to its first collision.

    Parameters
    ----------
    grid : GridMap
        The map.
    paths : optional
        One path or many: a sequence of ``(x, y)`` node coordinates, an ``(N, 2)`` array, a
        batch array ``(B, N, 2)``, a list of paths (of different lengths too), a
        :class:`~planning.lattice.sampler.PathResult` (its ``polyline``) or a
        :class:`~planning.lattice.sampler.PathBatch` (its ``nodes``; the final vertical climb to the goal
        is added for complete paths), or the result of :func:`planning.plan` (its best path; its
        start and goal are marked). Rows with a negative coordinate (nodes not drawn, as
        after a collision) are skipped.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure when omitted.
    cells : iterable of (int, int), optional
        Cells ``(x, y)`` to shade, e.g. the cells a path occupies under a collision model.
    endpoints : bool, optional
        Mark the start (circle) and the goal (star).
    start, goal : tuple of int, optional
        The query's cells to mark; default those of a path batch's frame, else the map's
        default query.
    title : str, optional
        Axes title; default the map's name.
    **style
        The style keywords (:data:`STYLE`, with their defaults): ``alpha`` (opacity of each
        path, in [0, 1]; default 1 for one path, 0.25 for several), ``color`` (colour of the
        paths, default ``"tab:blue"``), ``linewidth`` (width of the path lines, default 1.5)
        and ``cell_color`` (colour of the shaded cells, default ``"tab:orange"``).

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    ValueError
        If a path does not have the shape ``(N, 2)`` of ``(x, y)`` nodes.
    TypeError
        For a keyword that is not a style keyword.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from planning import GridMap
    >>> grid = GridMap.from_text('''
    ... ....
    ... .##.
    ... ....
    ... ''', name="tiny")
    >>> ax = draw_map(grid, [[(0, 0), (1, 2), (2, 2), (3, 2)], [(0, 0), (3, 0), (3, 2)]])
    >>> len(ax.collections[0].get_segments()), ax.get_title()
    (2, 'tiny')
    >>> [float(v) for v in ax.get_xlim() + ax.get_ylim()]
    [-0.5, 3.5, -0.5, 2.5]
    >>> import matplotlib.pyplot as plt
    >>> plt.close(ax.figure)
    """
    unknown = sorted(set(style) - set(STYLE))
    if unknown:
        msg = f"draw_map() got an unexpected keyword argument {unknown[0]!r}"
        raise TypeError(msg)
    style = {**STYLE, **style}
    alpha, color, linewidth = style["alpha"], style["color"], style["linewidth"]
    cell_color = style["cell_color"]

    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.colors import ListedColormap, to_rgba
    from matplotlib.patches import Rectangle

    result = paths if hasattr(paths, "path") and hasattr(paths, "nfev") else None  # a PlanResult
    if result is not None:
        paths = result.path
        start = getattr(result, "start", None) if start is None else start
        goal = getattr(result, "goal", None) if goal is None else goal
    if ax is None:
        _, ax = plt.subplots()
    height, width = grid.shape
    extent = (-0.5, width - 0.5, -0.5, height - 0.5)
    ax.imshow(
        grid.blocked,
        origin="lower",
        extent=extent,
        cmap=ListedColormap(["white", "0.2"]),
        vmin=0,
        vmax=1,
        interpolation="nearest",
        zorder=0,
    )
    if cells is not None:
        fill = to_rgba(cell_color, 0.55)
        for x, y in cells:
            square = Rectangle((x - 0.5, y - 0.5), 1, 1, facecolor=fill, edgecolor="none", zorder=1)
            ax.add_patch(square)
    lines = [line for line in _polylines(paths) if len(line)]
    if alpha is None:
        alpha = 1.0 if len(lines) <= 1 else 0.25
    infeasible = getattr(paths, "feasible", True) is False and hasattr(paths, "polyline")
    ax.add_collection(
        LineCollection(lines, colors=[to_rgba("tab:red" if infeasible else color, alpha)],
                       linewidths=linewidth, zorder=2,
                       linestyles="--" if infeasible else "solid")
    )
    if endpoints:
        default_start, default_goal = _endpoints(grid, paths)
        start = default_start if start is None else start
        goal = default_goal if goal is None else goal
        ax.plot(*start, marker="o", color="tab:green", markersize=7, zorder=3, linestyle="")
        ax.plot(*goal, marker="*", color="tab:red", markersize=11, zorder=3, linestyle="")
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_title(grid.name if title is None else title)
    return ax
