"""The decisive comparisons of a study: every method against random search, with effect sizes.

The paper's claims, stated as hypotheses each tested once (issue 19):

- **H1 (learning)**: an optimizer finds shorter paths than random search of the same box with
  the same budget. Per map, the runs' final scores (the length, or the penalised score of a
  failed run) of the optimizer and of ``random`` are compared by Wilcoxon's signed-rank test
  when the study pairs runs by seed (``paired=True``) and by the tie-corrected Mann-Whitney
  test otherwise (:mod:`.inference`); the effect size is Vargha-Delaney's
  :math:`A = P(\\text{optimizer's run shorter}) + \\frac12 P(\\text{tie})`. An optimizer
  *beats* random search on a map when the Holm-corrected p-value is below 0.05 and its
  median is lower. Holm runs over the family a headline sums: every (method, map) pair of the
  table for the wins count, the (method, hard map) pairs for the verdict on the hard maps.
- **H2 (across maps)**: Friedman's test of the methods' median scores over the maps, then
  each method against ``random`` on its average rank (Holm, Demšar 2006).
- Success ratios with exact Clopper-Pearson intervals; the reliability of the returned
  parameters (fresh draws) when the study stored it.

:func:`decisive_tables` returns the markdown; :func:`learning_verdict` the one sentence.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from planning.study import statistics
from planning.study.inference import (
    a12_rows,
    clopper_pearson,
    friedman,
    friedman_posthoc,
    paired_test,
    unpaired_tests,
)

if TYPE_CHECKING:
    from planning.study.study import StudyResult

__all__ = ["HARD_MAPS", "Comparison", "compare_to_control", "decisive_rows", "decisive_tables",
           "learning_verdict", "main"]

#: The maps the paper and the issue call hard (narrow passages).
HARD_MAPS = ("map11", "map12", "map13", "map19", "map20")

LEVEL = 0.05
#: The baselines: compared with the control in the tables, never counted as optimizers.
BASELINE_NAMES = ("random", "uniform")
#: The precision goal of issue 19: a median gap to the exact optimum at most 0.5 % per map.
GAP_GOAL = 0.005
#: Vargha and Delaney's threshold of a medium effect.
MEDIUM_EFFECT = 0.64


@dataclass(frozen=True)
class Comparison:
    """Every method against a control, per map (arrays ``(methods, maps)``, study order).

    Attributes
    ----------
    control : str
    methods, maps : tuple of str
        ``methods`` excludes the control.
    pvalues : ndarray
        Raw two-sided p-values (signed-rank when paired, else Mann-Whitney).
    effect : ndarray
        A12: the probability that a run of the method scores lower than one of the control
        (ties count half).
    better : ndarray of bool
        Whether the method's median score is lower than the control's.
    paired : bool
    """

    control: str
    methods: tuple[str, ...]
    maps: tuple[str, ...]
    pvalues: np.ndarray
    effect: np.ndarray
    better: np.ndarray
    paired: bool

    def holm(self, maps: tuple[str, ...] | None = None,
             methods: tuple[str, ...] | None = None) -> np.ndarray:
        """Holm-adjusted p-values over the (method, map) pairs of ``methods`` x ``maps``.

        Default: every method and map. Entries outside the family are NaN.
        """
        cols = [i for i, m in enumerate(self.maps) if maps is None or m in maps]
        rows = [i for i, h in enumerate(self.methods) if methods is None or h in methods]
        out = np.full(self.pvalues.shape, np.nan)
        if cols and rows:
            out[np.ix_(rows, cols)] = statistics.holm(self.pvalues[np.ix_(rows, cols)])
        return out

    def wins(self, maps: tuple[str, ...] | None = None) -> np.ndarray:
        """Per method, the maps of ``maps`` where it beats the control (Holm over them)."""
        adj = self.holm(maps)
        return ((adj < LEVEL) & self.better).sum(axis=1)


def compare_to_control(result: StudyResult, control: str = "random") -> Comparison:
    """Compare every method of ``result`` with ``control`` on every map (module docstring).

    Raises
    ------
    ValueError
        If ``control`` is not a method of the study.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map03"], methods=["pso", "random"], runs=6, budget=60).run()
    >>> cmp = compare_to_control(res)
    >>> cmp.methods, cmp.pvalues.shape, bool(0 <= cmp.effect[0, 0] <= 1)
    (('pso',), (1, 1), True)
    """
    methods = list(result.methods)
    if control not in methods:
        msg = f"control {control!r} is not a method of the study; methods: {', '.join(methods)}"
        raise ValueError(msg)
    store = _comparisons(result)
    if control in store:  # once per result and control (the tables and the verdict share it)
        return store[control]
    values = statistics.final_values(result)  # (methods, maps, runs)
    c = methods.index(control)
    others = [i for i in range(len(methods)) if i != c]
    paired = bool(result.config.get("paired", False))
    n_maps, runs = values.shape[1], values.shape[2]
    x = values[others].reshape(-1, runs)  # (method, map) rows
    y = np.broadcast_to(values[c][None], (len(others), n_maps, runs)).reshape(-1, runs)
    shape = (len(others), n_maps)
    if paired:
        p = np.array([paired_test(a, b) for a, b in zip(x, y, strict=True)]).reshape(shape)
    else:
        p = unpaired_tests(x, y).reshape(shape)
    eff = a12_rows(y, x).reshape(shape)
    better = (np.median(x, axis=1) < np.median(y, axis=1)).reshape(shape)
    for arr in (p, eff, better):
        arr.flags.writeable = False  # shared by every caller of this result
    out = Comparison(control, tuple(methods[i] for i in others), tuple(result.map_names), p,
                     eff, better, paired)
    store[control] = out
    return out


#: Each result's comparisons by control (a result's cells never change).
_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _comparisons(result: StudyResult) -> dict[str, Comparison]:
    try:
        return _CACHE.setdefault(result, {})
    except TypeError:  # not weak-referenceable: no cache
        return {}


def _fmt_gap(gap: float) -> str:
    """A median gap in percent, two decimals (``inf``: more than half the runs failed); the
    rounding noise of a path at the optimum (``|gap| < 1e-12``) prints as 0.00."""
    if not np.isfinite(gap):
        return "inf"
    return f"{100 * (0.0 if abs(gap) < 1e-12 else gap):.2f}"


def _fmt_p(p: float) -> str:
    return "<0.001" if p < 0.001 else f"{p:.3f}"


def learning_verdict(result: StudyResult, control: str = "random",
                     hard: tuple[str, ...] = HARD_MAPS) -> str:
    """One sentence: does any optimizer beat ``control`` on the hard maps (Holm, A12 >= 0.64)?

    An optimizer counts when, on some hard map, its Holm-corrected p-value (over every
    (method, hard map) pair) is below 0.05, its median is lower and A12 >= 0.64.
    """
    cmp = compare_to_control(result, control)
    hard = tuple(m for m in hard if m in cmp.maps)
    if not hard:
        return "No hard map is in this study."
    optimizers = tuple(h for h in cmp.methods if h not in BASELINE_NAMES)
    adj = cmp.holm(hard, optimizers)
    cols = [cmp.maps.index(m) for m in hard]
    n_tests = len(optimizers) * len(cols)
    found = []
    for row, method in enumerate(cmp.methods):
        if method not in optimizers:
            continue
        maps = [cmp.maps[k] for k in cols if adj[row, k] < LEVEL and cmp.better[row, k]
                and cmp.effect[row, k] >= MEDIUM_EFFECT]
        if maps:
            found.append(f"{method} ({', '.join(maps)})")
    if found:
        return (f"Beating {control} search on a hard map (Holm p < 0.05 over the {n_tests} "
                f"(optimizer, hard map) tests, A12 >= {MEDIUM_EFFECT}): " + "; ".join(found)
                + ".")
    return (f"No optimizer beats {control} search on the hard maps ({', '.join(hard)}): no "
            f"Holm-corrected p < 0.05 with A12 >= {MEDIUM_EFFECT} among the {n_tests} "
            f"(optimizer, hard map) tests.")


def _table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def _reliability(result: StudyResult) -> dict[tuple[str, str], tuple[float, float]] | None:
    """Per (method, map): median over runs of the feasible share and of the median length."""
    if not all("reliability" in c.record for c in result.cells):
        return None
    groups: dict[tuple[str, str], list[Any]] = {}
    for cell in result.cells:
        groups.setdefault((cell.method, cell.map), []).append(cell.record["reliability"])
    out = {}
    for key, recs in groups.items():
        share = float(np.median([r["feasible_share"] for r in recs]))
        lengths = [r["median_length"] for r in recs if r["median_length"] is not None]
        out[key] = (share, float(np.median(lengths)) if lengths else float("inf"))
    return out


def decisive_rows(result: StudyResult, control: str = "random",
                  hard: tuple[str, ...] = HARD_MAPS) -> dict[str, tuple[list[str], list[list[str]]]]:
    """The tables of :func:`decisive_tables` as ``{name: (header, rows)}``.

    ``"methods"`` (success with its exact interval, gaps, reliability), ``"control"`` (every
    method against ``control``), ``"gaps"`` (per map and method the median gap to the exact
    optimum in percent, a failed run counting as infinite, and per method the number of maps
    within :data:`GAP_GOAL`), ``"reliability"`` (per map and method: the success ratio of
    the runs, once found, and the median over the runs of the feasible share of fresh draws at
    the returned parameters; only when the study stored it) and ``"friedman"`` (average ranks;
    absent with fewer than three methods or two maps).
    """
    cmp = compare_to_control(result, control)
    success = statistics.success_ratios(result)
    gaps = statistics.gaps(result)
    runs = int(result.config["runs"])
    methods = list(result.methods)
    n_maps = len(result.map_names)
    reliability = _reliability(result)
    tables = {}

    rows = []
    for i, method in enumerate(methods):
        k = int(np.rint((success[i] * runs).sum()))
        lo, hi = clopper_pearson(k, runs * n_maps)
        med = np.median(gaps[i], axis=1)
        worst = float(np.max(med))
        row = [method, f"{k}/{runs * n_maps}", f"[{lo:.3f}, {hi:.3f}]",
               str(int((success[i] == 1.0).sum())),
               "inf" if not np.isfinite(worst) else f"{100 * worst:.2f}",
               str(int((med <= GAP_GOAL).sum()))]
        if reliability is not None:
            shares = [reliability[(method, m)][0] for m in result.map_names]
            row.append(f"{100 * min(shares):.1f}")
        rows.append(row)
    header = ["method", "successful runs", "95% exact interval", f"maps with {runs}/{runs}",
              "worst median gap %", "maps with median gap <= 0.5%"]
    if reliability is not None:
        header.append("lowest median feasible share % (fresh draws)")
    tables["methods"] = (header, rows)

    adj_all = cmp.holm()
    hard_in = tuple(m for m in hard if m in cmp.maps)
    optimizers = tuple(h for h in cmp.methods if h not in BASELINE_NAMES)
    adj_hard = cmp.holm(hard_in, optimizers) if hard_in else None
    wins = cmp.wins()
    rows = []
    for row, method in enumerate(cmp.methods):
        line = [method, str(int(wins[row])),
                str(int(((adj_all[row] < LEVEL) & ~cmp.better[row]).sum())),
                f"{np.median(cmp.effect[row]):.2f}",
                f"{cmp.effect[row].min():.2f}-{cmp.effect[row].max():.2f}"]
        if adj_hard is not None:
            line.append("; ".join(
                f"{cmp.maps[k][3:]}: {cmp.effect[row, k]:.2f}"
                + ("" if np.isnan(adj_hard[row, k]) else f" (p {_fmt_p(adj_hard[row, k])})")
                for k in (cmp.maps.index(m) for m in hard_in)))
        rows.append(line)
    header = ["method", f"maps better than {control}", f"maps worse than {control}",
              "median A12", "A12 range"]
    if adj_hard is not None:
        header.append("hard maps: A12 (Holm p over the optimizers x hard maps)")
    tables["control"] = (header, rows)

    if reliability is not None:
        rows = [[mp] + [f"{success[i, k]:.2f} / {reliability[(h, mp)][0]:.2f}"
                        for i, h in enumerate(methods)]
                for k, mp in enumerate(result.map_names)]
        tables["reliability"] = (["map", *methods], rows)

    medians = np.median(gaps, axis=2)  # (methods, maps); a failed run counts as inf
    rows = [[mp] + [_fmt_gap(medians[i, k]) for i in range(len(methods))]
            for k, mp in enumerate(result.map_names)]
    rows.append([f"maps <= {100 * GAP_GOAL:g}%"]
                + [str(int((medians[i] <= GAP_GOAL).sum())) for i in range(len(methods))])
    tables["gaps"] = (["map", *methods], rows)

    med = np.median(statistics.final_values(result), axis=2).T  # (maps, methods)
    if len(methods) >= 3 and med.shape[0] >= 2:
        fr = friedman(med)
        post = friedman_posthoc(fr, control=methods.index(control))
        rows = [[m, f"{fr.mean_ranks[i]:.2f}", "-" if m == control else _fmt_p(float(post[i]))]
                for i, m in enumerate(methods)]
        tables["friedman"] = (["method", "average rank", f"p vs {control} (Holm)"], rows)
        tables["friedman_test"] = (["statistic", "pvalue"],
                                   [[f"{fr.statistic:.2f}", _fmt_p(fr.pvalue)]])
    return tables


def decisive_tables(result: StudyResult, control: str = "random",
                    hard: tuple[str, ...] = HARD_MAPS) -> str:
    """The markdown of the decisive comparisons (module docstring) for a study with ``control``.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map03", "map11"], methods=["pso", "sade", "random"], runs=4,
    ...             budget=60).run()
    >>> text = decisive_tables(res)
    >>> "A12" in text and "Friedman" in text
    True
    """
    tables = decisive_rows(result, control, hard)
    paired = bool(result.config.get("paired", False))
    test = ("Wilcoxon signed-rank (runs paired by seed)" if paired
            else "Mann-Whitney U, tie corrected")
    n_tests = len(tables["control"][1]) * len(result.map_names)
    parts = [learning_verdict(result, control, hard), "",
             "### Success, gap and reliability per method", "", _table(*tables["methods"]), "",
             f"### Every method against {control} search", "",
             f"{test}; Holm over all {n_tests} (method, map) pairs for the counts. A12 is the "
             f"probability that a run of the method is shorter than a run of {control} "
             f"(0.5: no difference, >= 0.64: medium effect).", "",
             _table(*tables["control"]), ""]
    parts += ["### Median gap to the exact optimum per map (%)", "", _table(*tables["gaps"]), ""]
    if "reliability" in tables:
        parts += ["### Reliability of the returned parameters", "",
                  "Per map and method: success ratio (a collision-free path was once drawn) / "
                  f"median over the runs of the feasible share of "
                  f"{result.config.get('reliability')} fresh draws at the returned parameters.",
                  "", _table(*tables["reliability"]), ""]
    if "friedman" in tables:
        (stat, p), = tables["friedman_test"][1]
        parts += ["### Across maps (Friedman)", "",
                  f"Friedman's test on the median score per map: chi2 = {stat}, p = {p}; "
                  f"average ranks (1 = shortest) and each method against {control} on its "
                  f"average rank (Holm, Demšar 2006).", "", _table(*tables["friedman"]), ""]
    return "\n".join(parts)


def main(argv: list[str] | None = None) -> int:
    """``python -m planning.study.decisive FOLDER [-o DIR --prefix P]``: print or write the tables."""
    import argparse
    from pathlib import Path

    from planning.study.store import write_csv
    from planning.study.study import load_study


    parser = argparse.ArgumentParser(prog="python -m planning.study.decisive",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("-o", "--output", help="write CSV tables and verdict.txt into this folder")
    parser.add_argument("--prefix", default="", help="file name prefix")
    parser.add_argument("--control", default="random")
    args = parser.parse_args(argv)
    result = load_study(args.folder)
    if args.output is None:
        print(decisive_tables(result, args.control))
        return 0
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    for name, (header, rows) in decisive_rows(result, args.control).items():
        write_csv(out / f"{args.prefix}{name}.csv", header, rows)
    (out / f"{args.prefix}verdict.txt").write_text(learning_verdict(result, args.control) + "\n")
    print(f"decisive tables written to {out.resolve()}")
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
