"""Tuning the sampler's parameters: the path objective, its optimizers and their lock-step loop.

The one wiring behind :func:`planning.plan` (one optimizer, one run) and the study's task runner
(:func:`planning.study.runner.run_task`: several optimizers of ``R`` runs each on one map).
:func:`tune` builds one :class:`~planning.lattice.objective.BatchObjective` with a slot per run,
seeded by the runs' objective seeds, and one optimizer per :class:`Tuner` on the encoding's
search box (:meth:`planning.Encoding.bounds` of the alpha box), then advances them together with
:func:`planning.optimizers.run_lockstep`: each round asks every optimizer still running,
evaluates all their candidates in one vectorised call and tells each its values.

Every slot draws from its own generator (:class:`~planning.lattice.objective.BatchObjective`),
and a batch of runs reproduces separate runs bit for bit, so a run's result does not depend on
what else is tuned with it: run ``r`` of a study cell row is exactly :func:`planning.plan` with
the cell's seed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from planning.lattice.objective import BatchObjective
from planning.lattice.spec import PathSpec
from planning.optimizers import Optimizer, run_lockstep

if TYPE_CHECKING:
    from planning.maps.grid import GridMap
    from planning.optimizers import OptimizeResult

__all__ = ["Tuner", "Tuning", "tune"]


@dataclass(frozen=True)
class Tuner:
    """One optimizer of a tuning: its class and seed, its runs and their objective seeds.

    Attributes
    ----------
    method : Optimizer subclass
    rng : int, SeedSequence, Generator or None
        The optimizer's seed (for ``runs=R`` the runs' seeds are spawned from it,
        :func:`planning.optimizers.spawn_generators`).
    objective_seeds : sequence
        One seed per run: the generator of the run's objective slot.
    runs : int or None
        ``None``: one run without a run axis (what :func:`planning.plan` runs); ``R``: ``R``
        runs in lock step (a study's cells of one method on one map).
    options : mapping
        The optimizer's options (its class's ``all_defaults()``).
    popsize : int or None
        The optimizer's population size if not the tuning's (``None``): the study asks an
        open-loop method (:attr:`planning.optimizers.RandomSearch.open_loop`) for its whole
        budget at once.
    """

    method: type[Optimizer]
    rng: Any
    objective_seeds: Sequence[Any]
    runs: int | None = None
    options: Mapping[str, Any] = field(default_factory=dict)
    popsize: int | None = None

    @property
    def n_runs(self) -> int:
        """The number of runs (1 for ``runs=None``)."""
        return 1 if self.runs is None else self.runs


@dataclass(frozen=True)
class Tuning:
    """The outcome of :func:`tune`: the objective (every run's best path) and the optimizers.

    Run ``r`` of tuner ``j`` is the objective's slot :meth:`slot` ``(j, r)``.
    """

    objective: BatchObjective
    optimizers: Sequence[Optimizer]
    tuners: Sequence[Tuner]

    def slot(self, j: int, r: int = 0) -> int:
        """The objective slot of run ``r`` of tuner ``j``."""
        return sum(t.n_runs for t in self.tuners[:j]) + r

    def results(self, j: int) -> tuple[OptimizeResult, ...]:
        """The results of tuner ``j``'s runs, one per run (a 1-tuple for ``runs=None``)."""
        res = self.optimizers[j].result
        return res if isinstance(res, tuple) else (res,)


def tune(grid: GridMap, spec: PathSpec, tuners: Sequence[Tuner], *, box: tuple[float, float],
         budget: int, popsize: int = 10, preset: str | None = "paper") -> Tuning:
    """Run every tuner's optimizer on the path objective of ``spec`` on ``grid`` (module docstring).

    Parameters
    ----------
    grid : GridMap
    spec : PathSpec
        What a path is; its encoding says what a candidate is and where it is searched
        (:meth:`planning.Encoding.bounds` of ``box``).
    tuners : sequence of Tuner
    box : (float, float)
        The search box of alpha (checked by the caller).
    budget, popsize, preset
        Each optimizer's evaluation budget (per run), population size and preset.

    Returns
    -------
    Tuning

    Examples
    --------
    >>> from planning import benchmark_maps
    >>> from planning.optimizers import get_optimizer
    >>> seeds = np.random.SeedSequence(1).spawn(3)
    >>> tuning = tune(benchmark_maps()["map02"], PathSpec(),
    ...               [Tuner(get_optimizer("pso"), 5, seeds[:2], runs=2),
    ...                Tuner(get_optimizer("derand"), 6, seeds[2:])], box=(0.0, 10.0), budget=40)
    >>> [r.nfev for j in (0, 1) for r in tuning.results(j)], tuning.slot(1)
    ([40, 40, 40], 2)
    >>> bool(tuning.results(1)[0].fun == tuning.objective.best_value[2])
    True
    """
    bounds = spec.encoder.bounds(box)
    optimizers = [t.method(bounds, popsize=t.popsize or popsize, budget=budget, rng=t.rng,
                           runs=t.runs, preset=preset, **t.options) for t in tuners]
    objective = BatchObjective(grid, [s for t in tuners for s in t.objective_seeds], spec)
    one = objective.encoding.dim == 1
    empty = np.empty(0)

    def evaluate(active: list[int], asked: list[np.ndarray]) -> list[np.ndarray]:
        """All candidates of all optimizers and runs in one call (idle slots get none)."""
        given = dict(zip(active, asked, strict=True))
        xs: list[np.ndarray] = []
        for j, t in enumerate(tuners):
            x = given.get(j)
            if x is None:
                xs.extend([empty] * t.n_runs)
                continue
            runs = x if t.runs is not None else x[None]
            xs.extend(runs[r, :, 0] if one else runs[r] for r in range(t.n_runs))
        scores = objective.evaluate(xs)
        out = []
        for j in active:
            lo = sum(t.n_runs for t in tuners[:j])
            f = np.stack(scores[lo:lo + tuners[j].n_runs])
            out.append(f if tuners[j].runs is not None else f[0])
        return out

    run_lockstep(optimizers, evaluate)
    return Tuning(objective, optimizers, tuple(tuners))
