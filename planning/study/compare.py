"""Side-by-side tables of several finished studies (the variants of the docs' study page).

``python -m planning.study.compare -o DIR NAME=FOLDER [NAME=FOLDER ...]`` loads each study
and writes two CSV files into ``DIR``:

- ``methods.csv``: per method and variant, the mean success with its bootstrap 95 % interval
  (:func:`planning.study.statistics.mean_success_intervals`), the maps solved in every run,
  the median gap of the feasible runs and the rank-sum wins / losses with Holm's correction
  per map;
- ``orderings.csv``: per variant, each neighbouring pair of methods by mean success with the
  bootstrap interval of the difference and whether the ordering survives;
- ``maps.csv``: per map and variant, the mean success over the methods, and for each variant
  the methods solving every run;
- ``encodings.csv`` (only when a variant's encoding is not ``"paper"``): per variant, the
  best method by "every run of every map feasible, then median gap", with its number of maps
  solved in every run and its median gap over all runs.

The first variant orders the rows. Every number is recomputed from the stored cells.
"""

from __future__ import annotations

import argparse
import itertools
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from planning.study import statistics
from planning.study.report import format_percent
from planning.study.store import write_csv

__all__ = ["FIELDS", "best_method", "main", "maps_rows", "methods_rows", "ordering_rows",
           "write_csv"]


#: The columns :func:`methods_rows` can give per variant, in this order.
FIELDS = ("success", "interval", "solved", "gap", "wins")


def methods_rows(results: Mapping[str, Any], *, n_resamples: int = 9999,
                 fields: tuple[str, ...] = FIELDS) -> tuple[list[str], list[list[str]]]:
    """Header and rows of ``methods.csv`` for the studies ``results`` (name -> StudyResult).

    ``fields`` chooses the columns per variant among :data:`FIELDS`: mean success, its 95 %
    interval, maps solved in every run, median gap, rank-sum wins / losses (Holm per map).

    Examples
    --------
    >>> from planning.study import Study
    >>> a = Study(maps=["map03"], methods=["pso", "sade"], runs=2, budget=40).run()
    >>> header, rows = methods_rows({"default": a}, n_resamples=99)
    >>> header[:3], [r[0] for r in rows]
    (['method', 'default: mean success', 'default: 95 % interval'], ['pso', 'sade'])
    """
    names = list(results)
    first = results[names[0]]
    bad = [f for f in fields if f not in FIELDS]
    if bad:
        msg = f"unknown field {bad[0]!r}; choose from {', '.join(FIELDS)}"
        raise ValueError(msg)
    titles = dict(zip(FIELDS, ("mean success", "95 % interval", "maps solved in every run",
                               "median gap %", "wins / losses (Holm per map)"), strict=True))
    header = ["method"] + [f"{n}: {titles[f]}" for n in names for f in fields]
    cols = {}
    for n, res in results.items():
        ratios = statistics.success_ratios(res)
        ci = statistics.mean_success_intervals(res, n_resamples=n_resamples)
        g = statistics.gaps(res)
        w = statistics.wins(res, correction="map")
        per = {}
        for j, h in enumerate(res.methods):
            finite = g[j][np.isfinite(g[j])]
            values = dict(zip(FIELDS, (
                f"{ratios[j].mean():.3f}", f"[{ci[j, 0]:.3f}, {ci[j, 1]:.3f}]",
                f"{int((ratios[j] == 1).sum())}/{ratios.shape[1]}",
                format_percent(np.median(finite)) if finite.size else "-",
                f"{int(w[j].sum())} / {int(w[:, j].sum())}"), strict=True))
            per[h] = [values[f] for f in fields]
        cols[n] = per
    rows = []
    for h in first.methods:
        row = [h]
        for n in names:
            row += cols[n].get(h, ["-"] * len(fields))
        rows.append(row)
    return header, rows


def maps_rows(results: Mapping[str, Any]) -> tuple[list[str], list[list[str]]]:
    """Header and rows of ``maps.csv``: per map, mean success and methods solving every run.

    Rows follow the first variant's mean success, hardest first.

    Examples
    --------
    >>> from planning.study import Study
    >>> a = Study(maps=["map03", "map11"], methods=["pso"], runs=2, budget=40).run()
    >>> maps_rows({"default": a})[0]
    ['map', 'optimum', 'default: mean success', 'default: methods solving every run']
    """
    names = list(results)
    first = results[names[0]]
    header = ["map", "optimum"]
    for n in names:
        header += [f"{n}: mean success", f"{n}: methods solving every run"]
    per = {}
    for n, res in results.items():
        ratios = statistics.success_ratios(res)
        per[n] = {m: (ratios[:, i].mean(), int((ratios[:, i] == 1).sum()), ratios.shape[0])
                  for i, m in enumerate(res.map_names)}
    order = sorted(first.map_names, key=lambda m: (per[names[0]][m][0], m))
    rows = []
    for m in order:
        opt = first.group(m, first.methods[0])[0].optimum
        row = [m, f"{opt:.2f}"]
        for n in names:
            mean, full, total = per[n].get(m, (float("nan"), 0, 0))
            row += [f"{mean:.3f}", f"{full}/{total}"]
        rows.append(row)
    return header, rows


def ordering_rows(results: Mapping[str, Any], *, n_resamples: int = 9999
                  ) -> tuple[list[str], list[list[str]]]:
    """Header and rows of ``orderings.csv``: each variant's methods by mean success, and for
    each neighbouring pair the difference with its bootstrap 95 % interval and whether the
    ordering survives (the interval excludes 0).

    Examples
    --------
    >>> from planning.study import Study
    >>> a = Study(maps=["map12"], methods=["pso", "sade"], runs=3, budget=60).run()
    >>> ordering_rows({"default": a}, n_resamples=99)[0]
    ['variant', 'ahead', 'behind', 'difference', '95 % interval', 'survives']
    """
    rows = []
    for n, res in results.items():
        diff, ci = statistics.success_differences(res, n_resamples=n_resamples)
        means = statistics.success_ratios(res).mean(axis=1)
        order = np.argsort(-means, kind="stable")
        for a, b in itertools.pairwise(order):
            rows.append([n, f"{res.methods[a]} ({means[a]:.3f})",
                         f"{res.methods[b]} ({means[b]:.3f})", f"{diff[a, b]:+.3f}",
                         f"[{ci[a, b, 0]:+.3f}, {ci[a, b, 1]:+.3f}]",
                         "yes" if ci[a, b, 0] > 0 else "no"])
    return ["variant", "ahead", "behind", "difference", "95 % interval", "survives"], rows


def best_method(result: Any) -> tuple[str, int, float, float]:
    """``(method, maps solved in every run, median gap, worst map's median gap)`` of the best method.

    Best: most maps solved in every run, then the lowest median gap over all runs (an
    infeasible run counts as an infinite gap). The gaps are fractions.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map03"], methods=["pso", "sade"], runs=2, budget=100).run()
    >>> best_method(res)[0] in ("pso", "sade")
    True
    """
    ratios = statistics.success_ratios(result)
    g = statistics.gaps(result)
    best = None
    for j, h in enumerate(result.methods):
        solved = int((ratios[j] == 1).sum())
        median = float(np.median(g[j]))
        worst = float(np.max(np.median(g[j], axis=1)))
        key = (-solved, median)
        if best is None or key < best[0]:
            best = (key, (h, solved, median, worst))
    return best[1]  # type: ignore[index]


def main(argv: list[str] | None = None) -> int:
    """Write ``methods.csv``, ``maps.csv`` (and ``encodings.csv``); see the module docstring."""
    from planning.study.study import load_study

    parser = argparse.ArgumentParser(prog="python -m planning.study.compare",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", required=True, help="folder for the CSV files")
    parser.add_argument("--fields", default=",".join(FIELDS),
                        help=f"methods.csv columns per study, from {','.join(FIELDS)}")
    parser.add_argument("--prefix", default="", help="prefix of the file names")
    parser.add_argument("studies", nargs="+", metavar="NAME=FOLDER")
    args = parser.parse_args(argv)
    results = {}
    for item in args.studies:
        name, sep, folder = item.partition("=")
        if not sep:
            print(f"python -m planning.study.compare: error: expected NAME=FOLDER; got "
                  f"{item!r}", file=sys.stderr)
            return 2
        results[name] = load_study(folder)
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    fields = tuple(f for f in args.fields.split(",") if f)
    tables = {"methods.csv": methods_rows(results, fields=fields),
              "maps.csv": maps_rows(results), "orderings.csv": ordering_rows(results)}
    enc = {n: r for n, r in results.items() if r.config.get("encoding", "paper") != "paper"}
    if enc:
        rows = []
        for n, r in results.items():
            h, solved, median, worst = best_method(r)
            rows.append([n, r.config.get("encoding", "paper"), h,
                         f"{solved}/{len(r.map_names)}", format_percent(median), format_percent(worst)])
        tables["encodings.csv"] = (["variant", "encoding", "best method",
                                    "maps solved in every run", "median gap % (all runs)",
                                    "worst map's median gap %"], rows)
    tables = {f"{args.prefix}{k}": v for k, v in tables.items()}
    for fname, (header, rows) in tables.items():
        write_csv(out / fname, header, rows)
    print(f"{', '.join(tables)} written to {out.resolve()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
