"""The study report: ``report.md`` with the tables and the figures of a finished study.

:func:`write_report` writes ``<folder>/figures/*.png`` (and ``.svg`` on request,
:mod:`.figures`) and ``<folder>/report.md``; :func:`success_table`, :func:`summary_table`
and :func:`interval_table` return markdown tables alone (the demo prints the first).

The report states its uncertainty: bootstrap 95 % intervals of every success ratio and of
each method's mean success, the pairwise differences of mean success with their intervals
(an ordering *survives* when its interval excludes 0), and the rank-sum wins under no
correction, Holm per map and Holm overall (:mod:`.statistics`). A study with the ``random``
baseline also gets the decisive comparisons of :mod:`.decisive` (every method against random
search, effect sizes, Holm over the family each count sums, Friedman across maps).
"""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from catalan import __version__
from planning.study import statistics
from planning.study.store import write_atomic

if TYPE_CHECKING:
    from planning.study.study import StudyResult

__all__ = [
    "difference_table",
    "format_percent",
    "interval_table",
    "ordering_lines",
    "success_interval_table",
    "success_table",
    "summary_table",
    "write_report",
]


def _table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def format_percent(value: float) -> str:
    """A gap as a percentage with two decimals (a rounding ``-0.00`` shown as ``0.00``).

    Examples
    --------
    >>> format_percent(0.01234), format_percent(-1e-9)
    ('1.23', '0.00')
    """
    return f"{round(value * 100, 2) + 0.0:.2f}"


def _short(name: str) -> str:
    return name[3:] if name.startswith("map") else name


def success_table(result: StudyResult) -> str:
    """Markdown table of success ratios: methods as rows, maps as columns, plus the mean.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map01", "map07"], methods=["sade"], runs=2, budget=60).run()
    >>> print(success_table(res).splitlines()[0])
    | method | 01 | 07 | mean |
    """
    ratios = statistics.success_ratios(result)
    rows = [[h, *(f"{v:.2f}" for v in ratios[j]), f"**{ratios[j].mean():.2f}**"]
            for j, h in enumerate(result.methods)]
    rows.append(["**mean**", *(f"**{v:.2f}**" for v in ratios.mean(axis=0)),
                 f"**{ratios.mean():.2f}**"])
    return _table(["method", *map(_short, result.map_names), "mean"], rows)


def summary_table(result: StudyResult) -> str:
    """Markdown table per method: success, maps always solved, gap, rank-sum wins and losses.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map01", "map07"], methods=["sade", "pso"], runs=2, budget=60).run()
    >>> print(summary_table(res).splitlines()[0])
    | method | mean success | maps solved in every run | maps never solved | median gap % | mean gap % | wins | losses |
    """
    ratios = statistics.success_ratios(result)
    g = statistics.gaps(result)
    w = statistics.wins(result)
    rows = []
    for j, h in enumerate(result.methods):
        finite = g[j][np.isfinite(g[j])]
        rows.append([
            h, f"{ratios[j].mean():.3f}", f"{int((ratios[j] == 1).sum())}/{ratios.shape[1]}",
            f"{int((ratios[j] == 0).sum())}",
            format_percent(np.median(finite)) if finite.size else "-",
            format_percent(np.mean(finite)) if finite.size else "-",
            str(int(w[j].sum())), str(int(w[:, j].sum())),
        ])
    return _table(["method", "mean success", "maps solved in every run", "maps never solved",
                   "median gap %", "mean gap %", "wins", "losses"], rows)


def _ci(lo: float, hi: float, digits: int = 2) -> str:
    return f"[{lo:.{digits}f}, {hi:.{digits}f}]"


def interval_table(result: StudyResult, *, n_resamples: int = statistics.BOOTSTRAP_RESAMPLES,
                   rng: int = 0) -> str:
    """Markdown table per method: mean success with its bootstrap 95 % interval, and wins.

    The wins are counted with raw rank-sum p-values, with Holm's correction per map and
    with Holm's correction over all maps (:func:`planning.study.statistics.wins`).

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map01", "map12"], methods=["sade", "pso"], runs=3, budget=60).run()
    >>> print(interval_table(res, n_resamples=999).splitlines()[0])
    | method | mean success | 95 % interval | wins / losses (raw p) | wins / losses (Holm per map) | wins / losses (Holm overall) |
    """
    ratios = statistics.success_ratios(result)
    ci = statistics.mean_success_intervals(result, n_resamples=n_resamples, rng=rng)
    w = {c: statistics.wins(result, correction=c) for c in statistics.CORRECTIONS}
    rows = []
    for j, h in enumerate(result.methods):
        rows.append([h, f"{ratios[j].mean():.3f}", _ci(*ci[j], 3),
                     *(f"{int(w[c][j].sum())} / {int(w[c][:, j].sum())}"
                       for c in statistics.CORRECTIONS)])
    return _table(["method", "mean success", "95 % interval", "wins / losses (raw p)",
                   "wins / losses (Holm per map)", "wins / losses (Holm overall)"], rows)


def difference_table(result: StudyResult, *,
                     n_resamples: int = statistics.BOOTSTRAP_RESAMPLES, rng: int = 0) -> str:
    """Markdown matrix of mean-success differences (row minus column) with 95 % intervals.

    A difference whose interval excludes 0 is bold: that ordering survives the resampling.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map01"], methods=["sade", "pso"], runs=3, budget=60).run()
    >>> print(difference_table(res, n_resamples=999).splitlines()[0])
    | row - column | sade | pso |
    """
    diff, ci = statistics.success_differences(result, n_resamples=n_resamples, rng=rng)
    rows = []
    for i, h in enumerate(result.methods):
        row = [h]
        for j in range(len(result.methods)):
            if i == j:
                row.append("-")
                continue
            text = f"{diff[i, j]:+.3f} {_ci(*ci[i, j], 3)}"
            survives = ci[i, j, 0] > 0 or ci[i, j, 1] < 0
            row.append(f"**{text}**" if survives else text)
        rows.append(row)
    return _table(["row - column", *result.methods], rows)


def ordering_lines(result: StudyResult, *, n_resamples: int = statistics.BOOTSTRAP_RESAMPLES,
                   rng: int = 0) -> list[str]:
    """The methods by mean success, each neighbouring ordering marked as surviving or not.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map01"], methods=["sade", "pso"], runs=3, budget=60).run()
    >>> ordering_lines(res, n_resamples=999)[0].startswith("- ")
    True
    """
    diff, ci = statistics.success_differences(result, n_resamples=n_resamples, rng=rng)
    means = statistics.success_ratios(result).mean(axis=1)
    order = np.argsort(-means, kind="stable")
    lines = []
    for a, b in itertools.pairwise(order):
        ha, hb = result.methods[a], result.methods[b]
        verdict = "survives" if ci[a, b, 0] > 0 else "within noise"
        lines.append(f"- {ha} ({means[a]:.3f}) ahead of {hb} ({means[b]:.3f}): "
                     f"{diff[a, b]:+.3f} {_ci(*ci[a, b], 3)}, {verdict}")
    return lines


def success_interval_table(result: StudyResult, *,
                           n_resamples: int = statistics.BOOTSTRAP_RESAMPLES,
                           rng: int = 0) -> str:
    """Markdown table of the bootstrap 95 % interval of every success ratio (method x map).

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map12"], methods=["sade"], runs=3, budget=60).run()
    >>> print(success_interval_table(res, n_resamples=999).splitlines()[0])
    | method | 12 |
    """
    ci = statistics.success_intervals(result, n_resamples=n_resamples, rng=rng)
    rows = [[h, *(f"{lo:.2f}-{hi:.2f}" for lo, hi in ci[j])]
            for j, h in enumerate(result.methods)]
    return _table(["method", *map(_short, result.map_names)], rows)


def _hardest_table(result: StudyResult) -> str:
    ratios = statistics.success_ratios(result)
    g = statistics.gaps(result)
    order = np.argsort(ratios.mean(axis=0), kind="stable")
    rows = []
    for i in order:
        name = result.map_names[i]
        finite = g[:, i][np.isfinite(g[:, i])]
        opt = result.group(name, result.methods[0])[0].optimum
        rows.append([name, f"{ratios[:, i].mean():.3f}",
                     f"{int((ratios[:, i] == 1).sum())}/{ratios.shape[0]}",
                     f"{opt:.2f}",
                     format_percent(np.median(finite)) if finite.size else "-"])
    return _table(["map", "mean success", "methods solving every run", "optimum length",
                   "median gap % (feasible runs)"], rows)


def _wins_table(result: StudyResult) -> str:
    w = statistics.wins(result)
    rows = [[h, *(str(int(v)) if i != j else "-" for i, v in enumerate(w[j]))]
            for j, h in enumerate(result.methods)]
    return _table(["row beats column on ... maps", *result.methods], rows)


def write_report(result: StudyResult, folder: str | Path | None = None, *,
                 formats: tuple[str, ...] = ("png",), dpi: int = 110,
                 progress: bool | None = None,
                 n_resamples: int = statistics.BOOTSTRAP_RESAMPLES, workers: int = 1) -> Path:
    """Write the figures and ``report.md`` into ``folder`` (default: the result's folder).

    Parameters
    ----------
    result : StudyResult
    folder : str or Path, optional
    formats : tuple of str, optional
        Figure formats, default ``("png",)``; add ``"svg"`` for vector figures.
    dpi : int, optional
    progress : bool, optional
        A progress bar while the figures are drawn (default: when stderr is a terminal).
    n_resamples : int, optional
        Bootstrap resamples of the intervals (seeded with 0).
    workers : int, optional
        Draw the figures in this many forked processes while this one computes the
        tables (:func:`planning.study.figures.save_figures`); default 1.

    Returns
    -------
    Path
        The report file.

    Raises
    ------
    ValueError
        Without a folder (an in-memory result needs ``folder``).

    Examples
    --------
    >>> import tempfile
    >>> from planning.study import Study
    >>> res = Study(maps=["map07"], methods=["pso"], runs=1, budget=20).run()
    >>> path = write_report(res, tempfile.mkdtemp(), formats=("png",), dpi=30)
    >>> path.name, (path.parent / "figures" / "success.png").exists()
    ('report.md', True)
    """
    from planning.study.figures import save_figures

    target = Path(folder) if folder is not None else result.folder
    if target is None:
        msg = "this result has no folder; pass folder= to write the report"
        raise ValueError(msg)
    target.mkdir(parents=True, exist_ok=True)

    def text() -> str:
        c = result.config
        n_cells = len(result.cells)
        evals = sum(cell.nfev for cell in result.cells)
        fig = "figures/{}.png"
        svg = " ([SVG](figures/{}.svg))" if "svg" in formats else ""
        boot = {"n_resamples": n_resamples, "rng": 0}
        parts = [
            "# Study report",
            "",
            f"catalan-paths {__version__}. {len(result.map_names)} maps x {len(result.methods)} "
            f"methods x {c['runs']} runs x {c['budget']} evaluations = {n_cells} cells, "
            f"{evals:,} path evaluations. Seed {c['seed']}, population {c['popsize']}, "
            f"alpha in [{c['bounds'][0]:g}, {c['bounds'][1]:g}], preset {c['preset']!r}, "
            f"collision model {c['collision']!r}, paths {c['side']} the diagonal "
            f"({c['family']} family), {c['random']} random numbers, {c['n_samples']} path(s) per "
            f"evaluation; penalty {c.get('penalty', 'progress')!r}, sampler offset "
            f"{c.get('offset', 1)}, encoding {c.get('encoding', 'paper')!r}. The full "
            f"configuration is in `manifest.json`, every cell in `cells.jsonl`.",
            "",
            "## Maps",
            "",
            f"![maps]({fig.format('maps')}){svg.format('maps')}",
            "",
            "## Success ratio",
            "",
            "Share of runs whose best path is collision free.",
            "",
            success_table(result),
            "",
            f"![success]({fig.format('success')}){svg.format('success')}",
            "",
            "Bootstrap 95 % interval of each success ratio (runs resampled, percentile method, "
            f"{n_resamples} resamples, seed 0; an all-or-nothing group gives a one-point "
            "interval):",
            "",
            success_interval_table(result, **boot),
            "",
            "## Uncertainty",
            "",
            "Mean success over the maps with its bootstrap 95 % interval (runs resampled within "
            "each map), and the rank-sum wins (lower median score and p < 0.05) with raw "
            "p-values, with Holm's correction over the pairs of each map, and with Holm's "
            "correction over every pair of every map.",
            "",
            interval_table(result, **boot),
            "",
            "Orderings by mean success: does each survive the resampling (the interval of the "
            "difference excludes 0)?",
            "",
            *ordering_lines(result, **boot),
            "",
            "Pairwise differences of mean success (row minus column) with bootstrap 95 % "
            "intervals; bold: the interval excludes 0.",
            "",
            difference_table(result, **boot),
            "",
            "## Methods",
            "",
            "Gap: `length / optimum - 1` of the feasible runs against the exact optimum of the "
            "family (`planning.optimal_path`). Wins: maps where the method's final best scores "
            "are lower (median) and the Wilcoxon rank-sum test gives p < 0.05.",
            "",
            summary_table(result),
            "",
            "## Maps by difficulty",
            "",
            _hardest_table(result),
            "",
            "## Obtained paths",
            "",
            f"![all paths]({fig.format('all_paths')}){svg.format('all_paths')}",
            "",
            "## Best path per method",
            "",
            f"![best paths]({fig.format('best_paths')}){svg.format('best_paths')}",
            "",
            "## Convergence",
            "",
            "Best-so-far objective score after each evaluation (log scale): mean over the runs, "
            "then the lower bound (minimum over the runs). Scores above the penalty "
            "`a + b + 1` belong to colliding paths.",
            "",
            f"![mean convergence]({fig.format('convergence_mean')})"
            f"{svg.format('convergence_mean')}",
            "",
            f"![lower bound]({fig.format('convergence_lower')}){svg.format('convergence_lower')}",
            "",
            "## Rank-sum tests",
            "",
            "Wins with raw p-values (row beats column on ... maps); the Holm-corrected counts are "
            "in the uncertainty section.",
            "",
            _wins_table(result),
            "",
            f"![p-values]({fig.format('pvalues')}){svg.format('pvalues')}",
            "",
            "## Gap to the optimum",
            "",
            f"![gap]({fig.format('gap')}){svg.format('gap')}",
            "",
        ]
        if "random" in result.methods:  # the baselines' comparisons (planning.study.decisive)
            from planning.study.decisive import decisive_tables

            parts += ["## Decisive comparisons: every method against random search", "",
                      decisive_tables(result), ""]
        return "\n".join(parts)

    written = save_figures(result, target / "figures", formats=formats, dpi=dpi,
                           progress=progress, workers=workers, while_drawing=text)
    path = target / "report.md"
    write_atomic(path, written[None])
    return path
