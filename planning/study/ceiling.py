"""The sampler's ceiling: the shortest path a fixed alpha reaches with a given number of samples.

An optimizer of alpha can at best find the alpha whose paths are shortest, and with ``budget``
evaluations it sees ``budget`` paths. :func:`sampler_ceiling` measures that limit directly:
for every alpha of a grid it draws ``budget`` paths (:func:`planning.sample_paths`) and keeps
the shortest collision-free one; the best over the grid is what an oracle that knew the best
alpha in advance would get from the same number of samples. Compared with the exact optimum
(:func:`planning.optimal_path`) it separates the two limits of the paper's scheme: the search
for alpha (optimizers below the ceiling) and the one-number encoding (a ceiling far above the
optimum).

``python -m planning.study.ceiling -o ceiling.csv [--study NAME=FOLDER ...]`` writes the table
of the docs' study page: per map the optimum, the ceiling with the study's budget and with 100
times it (and their alphas), and for each given study folder the best and the median final
length over all its runs. The sampled values are kept in ``FILE`` with the suffix ``.json``
and reused while the budget, factor, seed and grids are the same. The large budget searches
the grid :data:`CEILING_ALPHAS_LARGE` (steps of 0.1 below 3, where every map's best alpha
lies) plus the small budget's best alpha when it is not on it, about 3 million samples per
map.

**Seeding.** Alpha ``k`` of map ``m`` draws from ``SeedSequence(seed, spawn_key=(name_key(m),
k))`` (:func:`planning.study.seeding.name_key`), so a map's ceiling does not depend on the
other maps or on the budget's block structure beyond the stream itself.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from planning.lattice.exact import optimal_path
from planning.lattice.sampler import sample_paths
from planning.lattice.spec import PathSpec
from planning.study.compare import write_csv
from planning.study.seeding import name_key
from planning.study.store import write_atomic

__all__ = ["CEILING_ALPHAS", "CEILING_ALPHAS_LARGE", "FairCeiling", "ceiling_table",
           "ceiling_values", "fair_ceiling", "fair_ceiling_table", "main", "sampler_ceiling"]

#: The alpha grid: steps of 0.05 up to 3 (every collision-free window of the 20 maps starts
#: below 3), then steps of 0.5 to 10, the box's end.
CEILING_ALPHAS = np.round(np.concatenate([np.arange(0.0, 3.0, 0.05),
                                          np.arange(3.0, 10.001, 0.5)]), 2)

#: The grid of the large budget: steps of 0.1 up to 3, where every map's best alpha lies
#: (keeps the 100x column at 3 million samples per map).
CEILING_ALPHAS_LARGE = np.round(np.arange(0.0, 3.0, 0.1), 2)

_CHUNK = 65536


def sampler_ceiling(
    grid: Any,
    spec: PathSpec | None = None,
    *,
    budget: int = 1000,
    alphas: Sequence[float] | np.ndarray = CEILING_ALPHAS,
    seed: int = 2026,
    first_index: int = 0,
    **options: Any,
) -> tuple[float, float]:
    """The shortest collision-free path among ``budget`` samples at the best alpha of a grid.

    Returns ``(length, alpha)``: the minimum over ``alphas`` of the shortest feasible length
    among ``budget`` paths drawn at that alpha, and the alpha that reached it (``inf`` and
    ``nan`` when no sample of any alpha is feasible).

    Alpha ``alphas[k]`` draws from the seed index ``first_index + k`` (module docstring), so
    a grid extended at its end keeps the values of its first alphas.

    The paths are those of ``spec`` (:class:`planning.PathSpec`; default the paper's:
    ``segment`` collisions, above the diagonal, the diagonal class, offset 1); the options
    ``collision``, ``side``, ``path_class`` and ``offset`` may also be given as keywords, as in
    :func:`planning.sample_paths` (``family`` is the deprecated old name of ``path_class``).

    Notes
    -----
    Cost: ``len(alphas) * budget`` path samples (about a million per second on one core at
    50 x 50).

    Examples
    --------
    >>> from planning import benchmark_maps, optimal_path
    >>> grid = benchmark_maps()["map03"]
    >>> length, alpha = sampler_ceiling(grid, budget=200, alphas=[0.0, 0.5, 1.0, 2.0])
    >>> bool(optimal_path(grid).length <= length < 80), alpha in (0.0, 0.5, 1.0, 2.0)
    (True, True)
    """
    spec = PathSpec.for_call("sampler_ceiling", spec, options,
                             ("collision", "side", "path_class", "offset"))
    key = name_key(grid.name or "map")
    best, best_alpha = math.inf, math.nan
    for k, alpha in enumerate(np.asarray(alphas, dtype=float), start=first_index):
        gen = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(key, k)))
        left = int(budget)
        while left > 0:
            size = min(left, _CHUNK)
            batch = sample_paths(grid, float(alpha), spec, size=size, rng=gen)
            if batch.feasible.any():
                shortest = float(batch.lengths[batch.feasible].min())
                if shortest < best:
                    best, best_alpha = shortest, float(alpha)
            left -= size
    return best, best_alpha


@dataclass(frozen=True)
class FairCeiling:
    """The fair ceiling of one map (:func:`fair_ceiling`).

    Attributes
    ----------
    alpha : float
        The alpha an oracle picks: the lowest median run over the grid, on selection draws.
    median_run, best_run : float
        The median and the best of ``runs`` fresh runs of ``budget`` samples at that alpha
        (``inf`` when a run has no feasible sample).
    success : float
        The share of those runs with a feasible sample.
    """

    alpha: float
    median_run: float
    best_run: float
    success: float


def _runs_at(grid: Any, alpha: float, budget: int, runs: int, seq: np.random.SeedSequence,
             **options: Any) -> np.ndarray:
    """The shortest feasible length of each of ``runs`` runs of ``budget`` samples."""
    gen = np.random.default_rng(seq)
    batch = sample_paths(grid, float(alpha), size=budget * runs, rng=gen, **options)
    lengths = np.where(batch.feasible, batch.lengths, np.inf).reshape(runs, budget)
    return lengths.min(axis=1)


def fair_ceiling(
    grid: Any,
    *,
    budget: int = 1000,
    runs: int = 20,
    alphas: Sequence[float] | np.ndarray = CEILING_ALPHAS,
    seed: int = 2026,
    collision: str = "segment",
) -> FairCeiling:
    """The ceiling compared on the study's terms: runs of ``budget`` samples, median over runs.

    A run of the study evaluates ``budget`` candidates with one path each, and the study
    reports 20 runs. The fair ceiling gives the oracle exactly that: for every alpha of the
    grid, ``runs`` runs of ``budget`` paths (one sample per evaluation, as a run gets) on
    *selection* draws; the oracle picks the alpha with the lowest median run; then ``runs``
    fresh runs at that alpha, on independent draws, give the values reported (so the
    selection's luck is not counted, unlike :func:`sampler_ceiling`'s minimum over the grid).
    Compare ``median_run`` with a method's median run and ``best_run`` with its best.

    Seeds: alpha ``k`` selects from ``SeedSequence(seed, spawn_key=(name_key(map), 1, k))``,
    the fresh runs from ``(name_key(map), 2)``. Cost: ``(len(alphas) + 1) * runs * budget``
    samples (1.5 million per map with the defaults).

    Examples
    --------
    >>> from planning import benchmark_maps
    >>> fc = fair_ceiling(benchmark_maps()["map03"], budget=100, runs=4, alphas=[0.0, 2.0])
    >>> fc.alpha in (0.0, 2.0), fc.best_run <= fc.median_run
    (True, True)
    """
    key = name_key(grid.name or "map")
    grid_alphas = np.asarray(alphas, dtype=float)
    options = {"collision": collision}
    medians = [float(np.median(_runs_at(grid, a, budget, runs,
                                        np.random.SeedSequence(seed, spawn_key=(key, 1, k)),
                                        **options)))
               for k, a in enumerate(grid_alphas)]
    pick = float(grid_alphas[int(np.argmin(medians))])
    fresh = _runs_at(grid, pick, budget, runs, np.random.SeedSequence(seed, spawn_key=(key, 2)),
                     **options)
    return FairCeiling(pick, float(np.median(fresh)), float(fresh.min()),
                       float(np.isfinite(fresh).mean()))


def fair_ceiling_table(maps: Any = None, *, studies: Sequence[tuple[str, str | Path]] = (),
                       budget: int = 1000, runs: int = 20, seed: int = 2026
                       ) -> tuple[list[str], list[list[str]]]:
    """Per map: the optimum, the fair ceiling (:func:`fair_ceiling`) and each study's methods.

    For each study ``(name, folder)``: the lowest median run over its methods (and which
    method) and how many of its methods have a median run at or below the fair ceiling's.
    """
    from planning.maps.paper import benchmark_maps
    from planning.study.study import load_study

    grids = benchmark_maps() if maps is None else dict(maps)
    loaded = [(name, load_study(folder)) for name, folder in studies]
    header = ["map", "optimum", "fair ceiling: alpha", "median run", "best run", "success"]
    for name, _ in loaded:
        header += [f"{name}: lowest median run", "method", "methods at or below"]
    rows = []
    for mp, grid in grids.items():
        fc = fair_ceiling(grid, budget=budget, runs=runs, seed=seed)
        row = [mp, f"{optimal_path(grid).length:.2f}", f"{fc.alpha:g}", f"{fc.median_run:.2f}",
               f"{fc.best_run:.2f}", f"{fc.success:.2f}"]
        for _, result in loaded:
            meds = {h: float(np.median([c.length for c in result.group(mp, h)]))
                    for h in result.methods}
            best = min(meds, key=meds.get)
            row += [f"{meds[best]:.2f}", best,
                    str(sum(v <= fc.median_run for v in meds.values()))]
        rows.append(row)
    return header, rows


def _study_columns(folder: str | Path) -> dict[str, tuple[float, float]]:
    """Per map: the best and the median final length over every run of the study in ``folder``
    (infeasible runs count as ``inf`` in the median)."""
    from planning.study.study import load_study

    result = load_study(folder)
    out = {}
    for name in result.map_names:
        lengths = np.array([c.length for h in result.methods for c in result.group(name, h)])
        out[name] = (float(lengths.min()), float(np.median(lengths)))
    return out


def ceiling_values(maps: Any = None, *, budget: int = 1000, factor: int = 100,
                   seed: int = 2026, alphas: Sequence[float] | np.ndarray = CEILING_ALPHAS
                   ) -> dict[str, dict[str, float]]:
    """Per map: the exact optimum and the ceilings with ``budget`` and ``factor * budget``.

    Values are ``{"optimum", "small", "small_alpha", "large", "large_alpha"}`` floats.
    """
    from planning.maps.paper import benchmark_maps

    grids = benchmark_maps() if maps is None else dict(maps)
    out = {}
    for name, grid in grids.items():
        small = sampler_ceiling(grid, budget=budget, seed=seed, alphas=alphas)
        large = sampler_ceiling(grid, budget=factor * budget, seed=seed,
                                alphas=CEILING_ALPHAS_LARGE)
        if not np.isclose(CEILING_ALPHAS_LARGE, small[1]).any():  # the small budget's best
            extra = sampler_ceiling(grid, budget=factor * budget, seed=seed,
                                    alphas=[small[1]], first_index=CEILING_ALPHAS_LARGE.size)
            large = min(large, extra)
        out[name] = {"optimum": float(optimal_path(grid).length), "small": small[0],
                     "small_alpha": small[1], "large": large[0], "large_alpha": large[1]}
    return out


def ceiling_table(values: dict[str, dict[str, float]], *, budget: int = 1000,
                  factor: int = 100, studies: Sequence[tuple[str, str | Path]] = ()
                  ) -> tuple[list[str], list[list[str]]]:
    """The ceiling table: ``(header, rows)``, one row per map of ``values`` (two decimals).

    Columns: map, exact optimum, the ceiling with ``budget`` samples and its alpha, the
    ceiling with ``factor * budget`` samples (on :data:`CEILING_ALPHAS_LARGE` and the small
    budget's best alpha) and its alpha
    (from :func:`ceiling_values`),
    then the best and the median final length of each study ``(name, folder)``.

    Examples
    --------
    >>> values = {"m": {"optimum": 70.0, "small": 80.0, "small_alpha": 0.2, "large": 75.5,
    ...                 "large_alpha": 0.25}}
    >>> ceiling_table(values)[1]
    [['m', '70.00', '80.00', '0.2', '75.50', '0.25']]
    """
    cols = [(name, _study_columns(folder)) for name, folder in studies]
    header = ["map", "optimum", f"best alpha, {budget} samples", "its alpha",
              f"best alpha, {factor * budget} samples", "its alpha"]
    for name, _ in cols:
        header += [f"{name}: best run", f"{name}: median run"]
    rows = []
    for name, v in values.items():
        row = [name, f"{v['optimum']:.2f}", f"{v['small']:.2f}", f"{v['small_alpha']:g}",
               f"{v['large']:.2f}", f"{v['large_alpha']:g}"]
        for _, col in cols:
            best, med = col.get(name, (math.nan, math.nan))
            row += [f"{best:.2f}", f"{med:.2f}"]
        rows.append(row)
    return header, rows


def main(argv: list[str] | None = None) -> int:
    """Write the ceiling table as CSV (``-o FILE``); see the module docstring."""
    parser = argparse.ArgumentParser(prog="python -m planning.study.ceiling",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", required=True, help="CSV file to write")
    parser.add_argument("--budget", type=int, default=1000)
    parser.add_argument("--factor", type=int, default=100)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--study", action="append", default=[], metavar="NAME=FOLDER",
                        help="a study folder whose best and median lengths to add")
    parser.add_argument("--fair", action="store_true",
                        help="the fair ceiling (runs of BUDGET samples, median over 20 runs)")
    args = parser.parse_args(argv)
    studies = []
    for item in args.study:
        name, sep, folder = item.partition("=")
        if not sep:
            print(f"python -m planning.study.ceiling: error: --study takes NAME=FOLDER; got "
                  f"{item!r}", file=sys.stderr)
            return 2
        studies.append((name, folder))
    if args.fair:
        header, rows = fair_ceiling_table(studies=studies, budget=args.budget, seed=args.seed)
        out = Path(args.output)
        out.parent.mkdir(parents=True, exist_ok=True)
        write_csv(out, header, rows)
        print(f"fair ceiling table of {len(rows)} maps written to {out.resolve()}")
        return 0
    params = {"budget": args.budget, "factor": args.factor, "seed": args.seed,
              "alphas": CEILING_ALPHAS.tolist(), "alphas_large": CEILING_ALPHAS_LARGE.tolist(), "large_adds_small_best": True}
    cache = Path(args.output).with_suffix(".json")
    values = None
    if cache.exists():
        doc = json.loads(cache.read_text(encoding="ascii"))
        if doc.get("params") == params:
            values = doc["values"]
            print(f"reusing the sampled ceilings of {cache}")
    if values is None:
        values = ceiling_values(budget=args.budget, factor=args.factor, seed=args.seed)
        write_atomic(cache, json.dumps({"params": params, "values": values}, indent=1))
    header, rows = ceiling_table(values, budget=args.budget, factor=args.factor,
                                 studies=studies)
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_csv(out, header, rows)
    print(f"ceiling table of {len(rows)} maps written to {out.resolve()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
