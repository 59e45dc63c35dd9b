"""The work of a study: a *task* is one map and some methods, all their runs in lock step.

:func:`run_task` tunes every method on the map with :func:`planning.tuning.tune`, the wiring
:func:`planning.plan` runs too: one batched optimizer per method (``runs`` runs each, seeded by
:func:`planning.study.seeding.pair_seed`, so run ``r`` is the cell's sequence) and one
:class:`~planning.lattice.objective.BatchObjective` with a slot per (method, run) seeded by the
cell's objective seed; each generation asks every optimizer, evaluates all candidates of all
methods and runs in one vectorised call, and tells each optimizer its values. Cell
``(m, h, r)`` is therefore exactly ``planning.plan(grid, method=h, rng=cell_seed(seed, m, h, r), ...)``.
The function is pure (picklable arguments, returns plain records), so any executor may run it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from planning.lattice.encodings import check_encoding
from planning.lattice.exact import optimal_path
from planning.lattice.objective import BatchObjective, penalty_of
from planning.lattice.reachable import path_lengths
from planning.lattice.sampler import cached_frame
from planning.lattice.spec import PathSpec
from planning.lattice.uniform import uniform_climbs_many
from planning.maps.grid import GridMap
from planning.optimizers import Optimizer, get_optimizer
from planning.planner import objective_seed
from planning.study.seeding import (
    cell_seed,
    pair_seed,
    paired_objective_seed,
    reliability_seed,
)
from planning.tuning import Tuner, tune

__all__ = ["add_reliability", "compress_history", "expand_history", "run_task", "study_spec"]


def study_spec(config: Mapping[str, Any]) -> PathSpec:
    """The :class:`PathSpec` a study configuration (:attr:`Study.config`) stores.

    Examples
    --------
    >>> from planning.study import Study
    >>> study_spec(Study(maps=["map03"], methods=["pso"], collision="node").config).collision
    'node'
    """
    return PathSpec(side=config["side"], path_class=config["family"],
                    collision=config["collision"], encoding=config.get("encoding", "paper"),
                    penalty=config.get("penalty", "progress"), offset=int(config.get("offset", 1)),
                    random=config["random"], n_samples=int(config["n_samples"]))


def compress_history(history: np.ndarray) -> list[list[float]]:
    """The best-so-far ``history`` as its change points ``[[k, v], ...]`` (k 1-based).

    Examples
    --------
    >>> compress_history(np.array([5.0, 5.0, 3.0, 3.0, 1.0]))
    [[1, 5.0], [3, 3.0], [5, 1.0]]
    """
    h = np.asarray(history, dtype=float)
    if h.size == 0:
        return []
    change = np.concatenate([[0], np.flatnonzero(h[1:] != h[:-1]) + 1])
    return [[int(k) + 1, float(h[k])] for k in change]


def expand_history(points: Sequence[Sequence[float]], nfev: int) -> np.ndarray:
    """Inverse of :func:`compress_history`: the full history of ``nfev`` evaluations.

    Examples
    --------
    >>> expand_history([[1, 5.0], [3, 3.0], [5, 1.0]], 6).tolist()
    [5.0, 5.0, 3.0, 3.0, 1.0, 1.0]
    """
    out = np.empty(int(nfev))
    ks = [int(p[0]) for p in points] + [int(nfev) + 1]
    for (k, v), nxt in zip(points, ks[1:]):
        out[int(k) - 1:nxt - 1] = v
    return out


def run_task(grid: GridMap, config: Mapping[str, Any],
             methods: Sequence[str | type[Optimizer]]) -> list[dict]:
    """Run every run of ``methods`` on ``grid`` under ``config``; return one record per cell.

    Parameters
    ----------
    grid : GridMap
        The map (its name is the map's name in the study).
    config : mapping
        A study configuration (:meth:`planning.study.Study.config`).
    methods : sequence of str or Optimizer subclass
        Methods of the configuration: registered names, or the classes themselves (a study
        passes classes, so an optimizer class that is not registered runs too).

    Returns
    -------
    list of dict
        The cell records of :mod:`planning.study.store`, by method then run.

    Examples
    --------
    >>> from planning.study import Study
    >>> study = Study(maps=["map02"], methods=["derand"], runs=2, budget=50)
    >>> records = run_task(study.maps["map02"], study.config, ["derand"])
    >>> [(r["method"], r["run"], r["nfev"]) for r in records]
    [('derand', 0, 50), ('derand', 1, 50)]
    """
    name, runs, seed = grid.name, int(config["runs"]), int(config["seed"])
    spec = study_spec(config)
    options = config.get("options", {})
    every = [get_optimizer(m) for m in methods]
    sampled = [cls for cls in every if getattr(cls, "samples_paths", False)]
    classes = [cls for cls in every if not getattr(cls, "samples_paths", False)]
    budget = int(config["budget"])
    tuners = [Tuner(cls, pair_seed(seed, name, cls.name),
                    tuple(_objective_seed(config, name, cls.name, r) for r in range(runs)),
                    runs=runs, options=options.get(cls.name, {}),
                    popsize=budget if getattr(cls, "open_loop", False) else None)
              for cls in classes]
    tuning = tune(grid, spec, tuners, box=tuple(config["bounds"]), budget=budget,
                  popsize=int(config["popsize"]), preset=config["preset"])
    objective = tuning.objective
    optimum = optimal_path(grid, spec)
    opt_length = float(optimum.length) if optimum.feasible else None
    records = []
    for j, cls in enumerate(classes):
        method = cls.name
        for r, res in enumerate(tuning.results(j)):
            k = tuning.slot(j, r)
            feasible = bool(objective.best_first[k] < 0)
            length = float(objective.best_value[k]) if feasible else None
            gap = (length / opt_length - 1.0) if feasible and opt_length else None
            if float(res.fun) != float(objective.best_value[k]):  # pragma: no cover
                msg = f"optimizer and objective disagree on the best of {name}/{method}/{r}"
                raise AssertionError(msg)
            seq = cell_seed(seed, name, method, r)
            extra = ({} if spec.encoder.dim == 1 else
                     {"params": [float(v) for v in objective.best_x[k]]})
            records.append({
                "map": name, "method": method, "run": r,
                "seed": {"entropy": seq.entropy, "spawn_key": list(seq.spawn_key)},
                "alpha": float(objective.best_alpha[k]), "value": float(res.fun),
                "feasible": feasible, "length": length, "gap": gap, "optimum": opt_length,
                "first_collision": int(objective.best_first[k]),
                "climbs": [int(c) for c in objective.best_climbs[k]],
                "nfev": int(res.nfev), "history": compress_history(res.history), **extra,
            })
    for cls in sampled:
        records.extend(_sampled_records(grid, config, cls.name, opt_length))
    draws = int(config.get("reliability", 0))
    if draws:
        add_reliability(grid, config, records, draws)
    order = {m.name: i for i, m in enumerate(every)}
    records.sort(key=lambda rec: order[rec["method"]])  # stable: the runs stay in order
    return records


def _objective_seed(config: Mapping[str, Any], name: str, method: str,
                    run: int) -> np.random.SeedSequence:
    """The seed of a cell's objective: its own (default) or the map's paired seed of the run."""
    seed = int(config["seed"])
    if config.get("paired", False):
        return paired_objective_seed(seed, name, run)
    return objective_seed(cell_seed(seed, name, method, run))


def add_reliability(grid: GridMap, config: Mapping[str, Any], records: list[dict],
                    draws: int) -> None:
    """Add ``"reliability"`` to each record: its best parameters on ``draws`` fresh draws.

    A cell's parameters (``params``, else ``alpha``) are evaluated ``draws`` times by an
    objective of the study's options seeded by :func:`~planning.study.seeding.reliability_seed`
    of the cell (fresh uniforms, ``n_samples`` paths per evaluation as in the run; all cells of
    the map in one batched call). The ``uniform`` baseline's "parameters" are the sampler
    itself: ``draws`` fresh uniform feasible paths. Stored: ``draws``, ``feasible_share``
    (the share of draws whose path is collision free) and ``median_length`` (over those
    draws; ``null`` when none is free).
    """
    encoding = check_encoding(config.get("encoding", "paper"))
    searched = [rec for rec in records if rec["alpha"] is not None]
    seqs = [reliability_seed(cell_seed(int(config["seed"]), rec["map"], rec["method"],
                                       rec["run"])) for rec in records]
    by_id = {id(rec): seq for rec, seq in zip(records, seqs, strict=True)}
    if searched:
        objective = BatchObjective(grid, [by_id[id(rec)] for rec in searched],
                                   study_spec(config), random="fresh")
        xs = []
        for rec in searched:
            x = np.asarray(rec.get("params", [rec["alpha"]]), dtype=float)
            xs.append(np.repeat(x[None, :], draws, axis=0) if encoding.dim > 1
                      else np.full(draws, x[0]))
        for rec, scores in zip(searched, objective.evaluate(xs), strict=True):
            rec["reliability"] = _reliability(scores, objective.penalty, draws)
    sampled = [rec for rec in records if rec["alpha"] is None]
    if sampled:  # all of the map's uniform cells in one pass
        frame = cached_frame(grid, config["side"], config["family"], None, None)
        climbs, count = uniform_climbs_many(frame, config["collision"], draws,
                                            [by_id[id(rec)] for rec in sampled])
        lengths = path_lengths(climbs) if count else np.full(draws * len(sampled), np.inf)
        for i, rec in enumerate(sampled):
            rec["reliability"] = _reliability(lengths[i * draws:(i + 1) * draws],
                                              penalty_of(frame), draws)


def _reliability(scores: np.ndarray, penalty: float, draws: int) -> dict[str, Any]:
    free = scores[scores < penalty]
    return {"draws": draws, "feasible_share": float(free.size / draws),
            "median_length": float(np.median(free)) if free.size else None}


def _sampled_records(grid: GridMap, config: Mapping[str, Any], method: str,
                     opt_length: float | None) -> list[dict]:
    """The cells of the ``uniform`` baseline: the shortest of ``budget`` uniform feasible paths.

    Run ``r`` draws from the cell's objective seed (as an optimizer's objective would); its
    history is the running minimum of the drawn lengths. Without a feasible path every run
    scores the flat penalty ``a + b + 1 + a + 1`` (:func:`planning.lattice.objective.path_scores`).
    """
    name, runs, seed = grid.name, int(config["runs"]), int(config["seed"])
    budget, collision = int(config["budget"]), config["collision"]
    frame = cached_frame(grid, config["side"], config["family"], None, None)
    climbs, count = uniform_climbs_many(  # every run in one pass, each from its own seed
        frame, collision, budget, [_objective_seed(config, name, method, r) for r in range(runs)])
    every = path_lengths(climbs) if count else None
    records = []
    for r in range(runs):
        seq = cell_seed(seed, name, method, r)
        if every is not None:
            lengths = every[r * budget:(r + 1) * budget]
            j = int(np.argmin(lengths))
            value, best, first = float(lengths[j]), climbs[:, r * budget + j], -1
            history = np.minimum.accumulate(lengths)
        else:
            value = penalty_of(frame) + frame.a + 1
            best, first, history = np.empty(0, dtype=np.int64), 1, np.full(budget, value)
        feasible = first < 0
        length = value if feasible else None
        records.append({
            "map": name, "method": method, "run": r,
            "seed": {"entropy": seq.entropy, "spawn_key": list(seq.spawn_key)},
            "alpha": None, "value": value, "feasible": feasible, "length": length,
            "gap": (length / opt_length - 1.0) if feasible and opt_length else None,
            "optimum": opt_length, "first_collision": first,
            "climbs": [int(c) for c in best], "nfev": budget,
            "history": compress_history(history),
        })
    return records
