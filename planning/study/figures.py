"""The figures of a study (matplotlib, imported inside each function), as in the paper.

Each function takes a :class:`~planning.study.StudyResult` and returns a
:class:`matplotlib.figure.Figure` (built without pyplot, so no display is needed);
:func:`save_figures` writes them all (PNG by default, SVG on request) with a progress bar.
Map panels are laid out five per row.

**Speed.** The full study's eight figures take a few seconds: the panels are placed on a
fixed grid (no constrained layout, whose tick-label measurements dominated), each panel's
paths or curves are one :class:`~matplotlib.collections.LineCollection`, log axes carry no
minor ticks, the feasible best paths are built from the stored climbs in one numpy step per
map, and the exact optima are computed once per result.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from planning.lattice.exact import optimal_path
from planning.lattice.sampler import cached_frame
from planning.maps.drawing import draw_map
from planning.study import statistics
from planning.study.executors import watch_parent

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from planning.study.study import StudyResult

__all__ = [
    "FIGURES",
    "all_paths_figure",
    "best_paths_figure",
    "convergence_figure",
    "gap_figure",
    "maps_figure",
    "pvalue_figure",
    "save_figures",
    "success_figure",
]


def _grid_of_maps(result: StudyResult, panel: float = 2.6, extra: float = 0.0,
                  top: float = 0.75, bottom: float = 0.1, left: float = 0.1,
                  sharex: bool = False) -> tuple[Figure, list[Any]]:
    """A figure with one panel per map, five per row, on a fixed grid (inches for margins)."""
    from matplotlib.figure import Figure

    n = len(result.map_names)
    cols = min(5, n)
    rows = math.ceil(n / cols)
    width, height = panel * cols + extra + left, panel * rows + top + bottom
    fig = Figure(figsize=(width, height))
    axes = np.atleast_1d(fig.subplots(
        rows, cols, squeeze=False, sharex=sharex,
        gridspec_kw={"left": left / width, "right": 1 - extra / width,
                     "bottom": bottom / height, "top": 1 - top / height,
                     "wspace": 0.25, "hspace": 0.3})).ravel().tolist()
    for ax in axes[n:]:
        ax.axis("off")
    return fig, axes[:n]


def _colors(k: int) -> list[Any]:
    from matplotlib import colormaps

    cmap = colormaps["tab10" if k <= 10 else "tab20"]
    return [cmap(i % cmap.N) for i in range(k)]


def _bare(ax: Any) -> None:
    ax.set_xticks([])
    ax.set_yticks([])


def _legend(fig: Figure, colors: list[Any], labels: tuple[str, ...], extra: float) -> None:
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=c, lw=2, label=h) for c, h in zip(colors, labels)]
    width = fig.get_figwidth()
    fig.legend(handles=handles, loc="center left", fontsize=8, frameon=False,
               bbox_to_anchor=(1 - (extra - 0.1) / width, 0.5))


@lru_cache(maxsize=2)
def _optima(result: StudyResult) -> dict[str, Any]:
    """The exact optimum of every map of ``result``, computed once per result."""
    c = result.config
    return {name: optimal_path(result.maps[name], side=c["side"], collision=c["collision"],
                               path_class=c["family"])
            for name in result.map_names}


def _optimum(result: StudyResult, name: str) -> Any:
    return _optima(result)[name]


def _feasible_polylines(result: StudyResult, name: str, cells: Any) -> np.ndarray:
    """The polylines ``(B, a + 2, 2)`` of the feasible best paths among ``cells`` of map ``name``.

    The same vertices as :meth:`StudyResult.best_path` (nodes, then the goal; when the last
    node is the goal it is repeated, which draws nothing), built in one numpy step.
    """
    c = result.config
    frame = cached_frame(result.maps[name], c["side"], c["family"], None, None)
    feasible = [cell.climbs for cell in cells if cell.feasible]
    if not feasible:
        return np.empty((0, frame.a + 2, 2))
    climbs = np.array(feasible, dtype=np.int64)[:, : frame.a]
    heights = np.zeros((climbs.shape[0], frame.a + 1), dtype=np.int64)
    np.cumsum(climbs, axis=1, out=heights[:, 1:])
    xs = np.broadcast_to(np.arange(frame.a + 1), heights.shape)
    nodes = frame.to_map(np.stack([xs, heights], axis=-1)).astype(float)
    goal = np.broadcast_to(np.asarray(frame.goal, dtype=float), (nodes.shape[0], 1, 2))
    return np.concatenate([nodes, goal], axis=1)


def maps_figure(result: StudyResult) -> Figure:
    """The maps, each with its exact optimum path (red).

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map01", "map11"], methods=["sade"], runs=1, budget=20).run()
    >>> len(maps_figure(res).axes)
    2
    """
    fig, axes = _grid_of_maps(result)
    for ax, name in zip(axes, result.map_names):
        best = _optimum(result, name)
        draw_map(result.maps[name], best if best.feasible else None, ax=ax, alpha=1.0,
                 color="tab:red", linewidth=1.4,
                 title=f"{name}: optimum {best.length:.1f}" if best.feasible else name)
        _bare(ax)
    fig.suptitle("Maps and their exact shortest paths (red)")
    return fig


def all_paths_figure(result: StudyResult) -> Figure:
    """All collision-free best paths of all methods and runs per map, with transparency."""
    fig, axes = _grid_of_maps(result)
    total = len(result.methods) * result.runs
    alpha = float(min(0.5, max(0.03, 6.0 / total)))
    for ax, name in zip(axes, result.map_names):
        cells = [c for h in result.methods for c in result.group(name, h)]
        lines = _feasible_polylines(result, name, cells)
        draw_map(result.maps[name], lines, ax=ax, alpha=alpha, color="tab:blue", linewidth=1.0,
                 title=f"{name}: {len(lines)}/{total} feasible")
        _bare(ax)
    fig.suptitle(f"Obtained paths over {result.runs} runs of {len(result.methods)} methods")
    return fig


def best_paths_figure(result: StudyResult) -> Figure:
    """The best (shortest) path of each method over its runs, per map (one colour a method).

    A method with no collision-free run on a map shows its best attempt dashed, up to its first
    collision, which a cross marks, and the map's title counts such methods: an attempt never
    looks like a path through a wall.
    """
    from matplotlib.collections import LineCollection

    fig, axes = _grid_of_maps(result, extra=1.6)
    colors = _colors(len(result.methods))
    for ax, name in zip(axes, result.map_names):
        draw_map(result.maps[name], None, ax=ax)
        lines, line_colors = [], []
        attempts, attempt_colors, crashes = [], [], []
        for color, h in zip(colors, result.methods):
            group = result.group(name, h)
            cells = [c for c in group if c.feasible]
            if cells:
                best = min(cells, key=lambda c: c.length)
                lines.append(_feasible_polylines(result, name, [best])[0])
                line_colors.append(color)
            elif group:
                attempt = result.best_path(min(group, key=lambda c: c.value))
                points = np.asarray(attempt.polyline, dtype=float).reshape(-1, 2)
                if len(points):
                    attempts.append(points)
                    attempt_colors.append(color)
                    crashes.append(points[-1])
        ax.add_collection(LineCollection(lines, colors=line_colors, linewidths=1.2,
                                         alpha=0.85, zorder=2))
        if attempts:
            ax.add_collection(LineCollection(attempts, colors=attempt_colors, linewidths=1.0,
                                             alpha=0.85, linestyles="--", zorder=2))
            xs, ys = zip(*crashes)
            ax.scatter(xs, ys, marker="x", c=attempt_colors, s=22, zorder=3)
            ax.set_title(f"{ax.get_title()} ({len(attempts)} infeasible, dashed)")
        _bare(ax)
    _legend(fig, colors, result.methods, 1.6)
    fig.suptitle("Best path of each method (dashed: never collision free)")
    return fig


def success_figure(result: StudyResult) -> Figure:
    """Heatmap of the success ratio per method (rows) and map (columns)."""
    from matplotlib.figure import Figure

    ratios = statistics.success_ratios(result)
    n_h, n_m = ratios.shape
    width, height = 2.4 + 0.55 * n_m, 1.2 + 0.42 * n_h
    fig = Figure(figsize=(width, height))
    ax = fig.add_axes((1.0 / width, 0.55 / height, 1 - 2.2 / width, 1 - 1.0 / height))
    im = ax.imshow(ratios, vmin=0, vmax=1, cmap="viridis", aspect="auto")
    for j in range(n_h):
        for i in range(n_m):
            ax.text(i, j, f"{ratios[j, i]:.2g}", ha="center", va="center", fontsize=7,
                    color="black" if ratios[j, i] > 0.6 else "white")
    ax.set_xticks(range(n_m), [m.replace("map", "") for m in result.map_names], fontsize=8)
    ax.set_yticks(range(n_h), result.methods, fontsize=8)
    ax.set_xlabel("map")
    ax.set_title(f"Success ratio over {result.runs} runs (collision-free best path)")
    cax = fig.add_axes((1 - 1.0 / width, 0.55 / height, 0.15 / width, 1 - 1.0 / height))
    fig.colorbar(im, cax=cax)
    return fig


def convergence_figure(result: StudyResult, kind: str = "mean") -> Figure:
    """Convergence grid: per map, the mean (``kind="mean"``) or lower-bound (``"lower"``) curves.

    Raises
    ------
    ValueError
        For another ``kind``.
    """
    if kind not in ("mean", "lower"):
        msg = f"unknown kind {kind!r}; choose 'mean' or 'lower'"
        raise ValueError(msg)
    from matplotlib.collections import LineCollection
    from matplotlib.ticker import LogLocator, MaxNLocator, NullLocator

    mean, lower = statistics.convergence(result)
    curves = mean if kind == "mean" else lower
    fig, axes = _grid_of_maps(result, panel=2.8, extra=1.6, left=0.4, bottom=0.35, sharex=True)
    colors = _colors(len(result.methods))
    x = np.arange(1, curves.shape[2] + 1, dtype=float)
    for i, (ax, name) in enumerate(zip(axes, result.map_names)):
        opt = _optimum(result, name)
        segs = np.stack([np.broadcast_to(x, curves[:, i].shape), curves[:, i]], axis=-1)
        ax.add_collection(LineCollection(segs, colors=colors, linewidths=1.0))
        if opt.feasible:
            ax.axhline(opt.length, color="0.3", ls=":", lw=0.8)
        hi = float(np.percentile(curves[:, i, min(9, curves.shape[2] - 1):], 99))
        lo = opt.length if opt.feasible else float(curves[:, i].min())
        ax.set_ylim(lo - 0.02 * max(hi - lo, 1.0), hi + 0.05 * max(hi - lo, 1.0))
        ax.set_xscale("log")
        ax.set_xlim(1, max(2.0, x[-1]))
        ax.xaxis.set_major_locator(LogLocator(base=10, numticks=5))
        ax.xaxis.set_minor_locator(NullLocator())
        ax.yaxis.set_major_locator(MaxNLocator(4))
        ax.set_title(name, fontsize=9)
        ax.tick_params(labelsize=7)
    _legend(fig, colors, result.methods, 1.6)
    what = "Mean" if kind == "mean" else "Lower bound (minimum) of the"
    fig.suptitle(f"{what} best-so-far score over {result.runs} runs vs evaluations "
                 f"(dotted: exact optimum; scores above the penalty are infeasible)")
    return fig


def pvalue_figure(result: StudyResult) -> Figure:
    """Per map, the matrix of Wilcoxon rank-sum p-values between methods (log colour scale).

    The lower triangle shows the raw p-values, the upper triangle Holm's adjusted ones per
    map (:func:`planning.study.statistics.adjusted_pvalues`); method names label the first
    column and the last row.
    """
    from matplotlib.colors import LogNorm

    raw = statistics.ranksum_pvalues(result)
    holm = statistics.adjusted_pvalues(result, "map")
    n_h = len(result.methods)
    upper = np.triu(np.ones((n_h, n_h), dtype=bool), k=1)
    fig, axes = _grid_of_maps(result, panel=2.6, extra=1.0, left=0.7, bottom=0.7)
    cols = min(5, len(result.map_names))
    im = None
    for k, (ax, name) in enumerate(zip(axes, result.map_names)):
        shown = np.where(upper, holm[k], raw[k])
        im = ax.imshow(np.clip(shown, 1e-6, 1), norm=LogNorm(1e-6, 1), cmap="magma")
        ax.set_title(name, fontsize=9)
        first_col = k % cols == 0
        last_row = k + cols >= len(result.map_names)
        ax.set_xticks(range(n_h), result.methods if last_row else [], rotation=90, fontsize=5)
        ax.set_yticks(range(n_h), result.methods if first_col else [], fontsize=5)
    if im is not None:
        width = fig.get_figwidth()
        cax = fig.add_axes((1 - 0.8 / width, 0.2, 0.15 / width, 0.6))
        fig.colorbar(im, cax=cax, label="p-value (rank-sum, two-sided)")
    fig.suptitle("Wilcoxon rank-sum p-values between the methods' final best scores "
                 "(below the diagonal: raw; above: Holm-adjusted per map)")
    return fig


def gap_figure(result: StudyResult) -> Figure:
    """Gap to the exact optimum: per method over all feasible runs, and the median per map."""
    from matplotlib.figure import Figure

    g = statistics.gaps(result)  # (methods, maps, runs)
    n_h, n_m = g.shape[:2]
    width, height = max(9.0, 2.0 + 0.55 * n_m + 4.0), 1.6 + 0.42 * n_h
    fig = Figure(figsize=(width, height))
    left, right = fig.subplots(1, 2, width_ratios=[1, 1.6], gridspec_kw={
        "left": 0.9 / width, "right": 1 - 1.2 / width, "bottom": 0.75 / height,
        "top": 1 - 0.5 / height, "wspace": 0.12 * 9.0 / width + 0.1})
    data = [np.where(np.isfinite(g[j]), g[j], np.nan).ravel() for j in range(n_h)]
    data = [d[np.isfinite(d)] * 100 for d in data]
    jitter = np.random.default_rng(0)  # fixed: only spreads the dots of the strip plot
    for j, d in enumerate(data):
        if d.size:
            q1, q2, q3 = np.percentile(d, [25, 50, 75])
            left.plot(d, j + jitter.uniform(-0.25, 0.25, d.size), ".", ms=2.5, alpha=0.35,
                      color="tab:blue")
            left.plot([q1, q3], [j, j], color="black", lw=2.5)
            left.plot([q2], [j], "|", color="tab:red", ms=12, mew=2)
    left.set_yticks(range(n_h), list(result.methods))
    left.set_ylim(n_h - 0.5, -0.5)
    left.set_xlabel("gap of the feasible runs (%): dots, quartiles (bar), median (red)")
    med = np.full((n_h, n_m), np.nan)
    for j in range(n_h):
        for i in range(n_m):
            finite = g[j, i][np.isfinite(g[j, i])]
            if finite.size:
                med[j, i] = np.median(finite) * 100
    im = right.imshow(med, cmap="YlOrRd", aspect="auto", vmin=0)
    for j in range(n_h):
        for i in range(n_m):
            if np.isfinite(med[j, i]):
                right.text(i, j, f"{med[j, i]:.1f}", ha="center", va="center", fontsize=6)
    right.set_xticks(range(n_m), [m.replace("map", "") for m in result.map_names], fontsize=8)
    right.set_yticks(range(n_h), result.methods, fontsize=8)
    right.set_xlabel("map (blank: no feasible run)")
    cax = fig.add_axes((1 - 1.0 / width, 0.75 / height, 0.15 / width, 1 - 1.25 / height))
    fig.colorbar(im, cax=cax, label="median gap (%)")
    fig.suptitle("Gap to the exact optimum (planning.optimal_path): length / optimum - 1")
    return fig


#: Figure name -> function, in report order.
FIGURES = {
    "maps": maps_figure,
    "all_paths": all_paths_figure,
    "best_paths": best_paths_figure,
    "success": success_figure,
    "convergence_mean": lambda r: convergence_figure(r, "mean"),
    "convergence_lower": lambda r: convergence_figure(r, "lower"),
    "pvalues": pvalue_figure,
    "gap": gap_figure,
}


#: Drawing order for a pool: the slowest figures first, so that the workers finish together.
_BY_COST = ("pvalues", "convergence_mean", "convergence_lower", "maps", "gap", "all_paths",
            "best_paths", "success")

#: The result being drawn by a forked pool (inherited by the workers, never pickled).
_SHARED: list[Any] = []


def _save_one(result: StudyResult, name: str, folder: Path, formats: tuple[str, ...],
              dpi: int) -> list[Path]:
    fig = FIGURES[name](result)
    paths = []
    for fmt in formats:
        path = folder / f"{name}.{fmt}"
        tmp = folder / f".{name}.tmp.{fmt}"
        fig.savefig(tmp, dpi=dpi, format=fmt)
        tmp.replace(path)
        paths.append(path)
    return paths


def _save_shared(name: str, folder: Path, formats: tuple[str, ...], dpi: int) -> list[Path]:
    return _save_one(_SHARED[0], name, folder, formats, dpi)


def save_figures(result: StudyResult, folder: str | Path, *,
                 formats: tuple[str, ...] = ("png",), dpi: int = 110,
                 progress: bool | None = None, workers: int = 1,
                 while_drawing: Callable[[], Any] | None = None) -> dict[str, list[Path]]:
    """Draw every figure of :data:`FIGURES` and save it as ``folder/<name>.<format>``.

    Parameters
    ----------
    formats : tuple of str, optional
        Any of matplotlib's formats; default ``("png",)`` (add ``"svg"`` for vector files,
        which roughly doubles the time).
    dpi : int, optional
        Resolution of the raster formats.
    progress : bool, optional
        ``True``: a tqdm progress bar on stderr; ``False``: none; default: a bar when stderr is
        a terminal, otherwise a line every few seconds (:mod:`planning.study.progress`).
    workers : int, optional
        Draw in this many forked processes (default 1: in this process). The workers inherit
        the result (nothing is pickled); where ``fork`` is not available the figures are
        drawn here.
    while_drawing : callable, optional
        Called in this process while a pool draws (or before drawing without one); its
        return value is returned as ``written[None]`` (the report computes its tables there).

    Returns
    -------
    dict of str to list of Path
        The files written per figure.
    """
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    from planning.study.progress import progress as reporter

    bar = reporter(len(FIGURES), "figures", "figures", progress)
    written: dict[Any, Any] = {}
    names = [n for n in _BY_COST if n in FIGURES] + [n for n in FIGURES if n not in _BY_COST]
    pool = None
    if workers > 1 and "fork" in mp.get_all_start_methods():
        _SHARED[:] = [result]
        # the drawing workers die with this process, as the study's do (watch_parent)
        pool = ProcessPoolExecutor(min(workers, len(names)), mp_context=mp.get_context("fork"),
                                   initializer=watch_parent, initargs=(os.getpid(),))
    try:
        if pool is not None:
            futures = {pool.submit(_save_shared, n, folder, formats, dpi): n for n in names}
            if while_drawing is not None:
                written[None] = while_drawing()
            for fut in as_completed(futures):
                written[futures[fut]] = fut.result()
                if bar is not None:
                    bar.set_postfix_str(futures[fut])
                    bar.update(1)
        else:
            if while_drawing is not None:
                written[None] = while_drawing()
            for name in names:
                if bar is not None:
                    bar.set_postfix_str(name)
                written[name] = _save_one(result, name, folder, formats, dpi)
                if bar is not None:
                    bar.update(1)
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
            _SHARED.clear()
        if bar is not None:
            bar.close()
    return written
