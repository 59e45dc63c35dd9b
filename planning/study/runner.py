"""The work of a study: a *task* is one map and some methods, all their runs in lock step.

:func:`run_task` builds one batched optimizer per method (``runs`` runs each, seeded by
:func:`planning.study.seeding.pair_seed`, so run ``r`` is the cell's sequence) and one
:class:`~planning.lattice.objective.BatchObjective` with a slot per (method, run) seeded by the
cell's objective seed; each generation asks every optimizer, evaluates all candidates of all
methods and runs in one vectorised call, and tells each optimizer its values (the loop is
:func:`planning.optimizers.run_lockstep`, the one :func:`planning.minimize` runs too). Cell
``(m, h, r)`` is therefore exactly ``planning.plan(grid, method=h, rng=cell_seed(seed, m, h, r), ...)``.
The function is pure (picklable arguments, returns plain records), so any executor may run it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from planning.lattice.encodings import check_encoding
from planning.lattice.exact import optimal_path
from planning.lattice.objective import BatchObjective
from planning.maps.grid import GridMap
from planning.optimizers import Optimizer, get_optimizer, run_lockstep
from planning.planner import objective_seed
from planning.study.seeding import cell_seed, pair_seed

__all__ = ["compress_history", "expand_history", "run_task"]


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
    encoding = check_encoding(config.get("encoding", "paper"))
    bounds = encoding.bounds(tuple(config["bounds"]))
    options = config.get("options", {})
    optimizers, seeds = [], []
    classes = [get_optimizer(m) for m in methods]
    methods = [cls.name for cls in classes]
    for cls, method in zip(classes, methods, strict=True):
        optimizers.append(cls(bounds, popsize=int(config["popsize"]), budget=int(config["budget"]),
                              rng=pair_seed(seed, name, method), runs=runs,
                              preset=config["preset"], **options.get(method, {})))
        seeds.extend(objective_seed(cell_seed(seed, name, method, r)) for r in range(runs))
    objective = BatchObjective(grid, seeds, side=config["side"], collision=config["collision"],
                               path_class=config["family"], random=config["random"],
                               n_samples=int(config["n_samples"]),
                               penalty=config.get("penalty", "progress"),
                               offset=int(config.get("offset", 1)), encoding=encoding.name)
    empty = np.empty(0)

    def evaluate(active: list[int], asked: list[np.ndarray]) -> list[np.ndarray]:
        """All candidates of all methods and runs in one call (idle slots get no alphas)."""
        given = dict(zip(active, asked, strict=True))
        alphas = []
        for j in range(len(optimizers)):
            x = given.get(j)
            if x is None:
                alphas.extend([empty] * runs)
            elif encoding.dim == 1:
                alphas.extend(x[r, :, 0] for r in range(runs))
            else:
                alphas.extend(x[r] for r in range(runs))
        scores = objective.evaluate(alphas)
        return [np.stack(scores[j * runs:(j + 1) * runs]) for j in active]

    run_lockstep(optimizers, evaluate)
    optimum = optimal_path(grid, side=config["side"], collision=config["collision"],
                           path_class=config["family"])
    opt_length = float(optimum.length) if optimum.feasible else None
    records = []
    for j, method in enumerate(methods):
        for r, res in enumerate(optimizers[j].result):
            k = j * runs + r
            feasible = bool(objective.best_first[k] < 0)
            length = float(objective.best_value[k]) if feasible else None
            gap = (length / opt_length - 1.0) if feasible and opt_length else None
            if float(res.fun) != float(objective.best_value[k]):  # pragma: no cover
                msg = f"optimizer and objective disagree on the best of {name}/{method}/{r}"
                raise AssertionError(msg)
            seq = cell_seed(seed, name, method, r)
            extra = ({} if encoding.dim == 1 else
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
    return records
