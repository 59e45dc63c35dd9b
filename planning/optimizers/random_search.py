"""The baselines of the study: random search of the box and uniform feasible paths."""

from __future__ import annotations

import numpy as np

from planning.optimizers._base import Optimizer

__all__ = ["RandomSearch", "UniformFeasible"]


class RandomSearch(Optimizer):
    """Uniform random search of the box: every evaluation a fresh uniform point.

    The baseline of the study's decisive comparisons (issue 19): the same box, budget and
    objective as the optimizers, no learning. Each generation asks ``popsize`` points drawn
    uniformly and independently in the box (the initial population included), so the run
    is ``budget`` independent uniform points and its result the best of them. Known to
    :func:`~planning.optimizers.get_optimizer`, :func:`~planning.plan` and
    :class:`~planning.Study` as ``"random"`` (a baseline, not one of :data:`OPTIMIZERS`).

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x ** 2).sum()), [(-1, 1)] * 2, method="random",
    ...                budget=500, rng=0)
    >>> res.nfev, bool(res.fun < 0.01)
    (500, True)
    """

    name = "random"
    #: Marks a method whose points never depend on the values told: the study asks a run's
    #: whole budget in one generation (the same points, values and best, bit for bit, since
    #: every point is one more uniform draw of the run's generator), so the baseline's paths
    #: are sampled and scored in one batch instead of one generation at a time.
    open_loop = True

    def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
        self._x, self._f = x, f

    def propose(self, idx: np.ndarray) -> np.ndarray:
        return self._low + self.random(len(idx), self._dim) * self._width

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
        self._x, self._f = x, f

    def memory(self) -> tuple[np.ndarray, np.ndarray]:
        return self._x, self._f


class UniformFeasible(Optimizer):
    """The exact uniform sampler of feasible paths as a study baseline: no parameters at all.

    Known to :class:`~planning.Study` as ``"uniform"``: each run draws ``budget`` collision-free
    paths uniformly at random among all feasible paths of the family
    (:mod:`planning.lattice.uniform`, the counts of :func:`planning.sample_feasible`) and keeps
    the shortest, from the run's objective seed. It answers "what does a run get without any
    sampler or optimizer?". The study's runner draws the paths itself (the class only carries
    the name and options through the study's configuration); asking it for points is an error,
    so :func:`~planning.minimize` and :func:`~planning.plan` refuse it.
    """

    name = "uniform"
    #: Marks a method whose runs sample paths directly instead of searching a box.
    samples_paths = True

    def propose(self, idx: np.ndarray) -> np.ndarray:
        msg = "'uniform' is a study baseline that samples paths; it has no points to ask"
        raise NotImplementedError(msg)

    def initial_positions(self) -> np.ndarray:
        return self.propose(np.arange(0))
