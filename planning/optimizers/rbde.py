"""Rank-based differential evolution, RBDE (Sutton, Lunacek & Whitley, GECCO 2007)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._de import DEBase
from planning.optimizers._sampling import weighted_distinct

__all__ = ["RBDE", "linear_rank_index", "rank_probabilities"]

RANKED = ("all", "base")


def linear_rank_index(u: np.ndarray, size: int, beta: float) -> np.ndarray:
    r"""Whitley's linear-ranking draw: the rank (0 = best) selected by the uniform ``u``.

    .. math::

        \mathrm{idx} = \left\lfloor \frac{N (\beta - \sqrt{\beta^2 - 4 (\beta - 1) U})}
        {2 (\beta - 1)} \right\rfloor

    with selection pressure :math:`\beta \in [1, 2]` (:math:`\beta = 1`: uniform). Its law is
    :func:`rank_probabilities`.

    Examples
    --------
    >>> linear_rank_index(np.array([0.0, 0.2, 0.5, 0.999]), 10, 2.0).tolist()
    [0, 1, 2, 9]
    """
    u = np.asarray(u, dtype=float)
    if beta == 1.0:
        idx = np.floor(size * u)
    else:
        idx = np.floor(size * (beta - np.sqrt(beta**2 - 4 * (beta - 1) * u)) / (2 * (beta - 1)))
    return np.clip(idx, 0, size - 1).astype(np.intp)


def rank_probabilities(size: int, beta: float) -> np.ndarray:
    r"""Return P(rank k), k = 0 (best) .. size - 1, of :func:`linear_rank_index`.

    The draw's CDF is :math:`G(t) = \beta t - (\beta - 1) t^2` at :math:`t = k / N`, so
    :math:`P(k) = G((k + 1) / N) - G(k / N)`; for :math:`\beta = 2` this is
    :math:`(2 (N - k) - 1) / N^2`.

    Examples
    --------
    >>> np.round(rank_probabilities(10, 2.0), 2).tolist()
    [0.19, 0.17, 0.15, 0.13, 0.11, 0.09, 0.07, 0.05, 0.03, 0.01]
    """
    t = np.arange(size + 1) / size
    return np.diff(beta * t - (beta - 1) * t**2)


class RBDE(DEBase):
    r"""DE/rand/1/bin whose indices are drawn by linear ranking instead of uniformly.

    Sort the population best first (stable) at the start of the generation; draw
    :math:`r_1, r_2, r_3` by Whitley's linear ranking (:func:`linear_rank_index`), redrawing on
    collision with the target or an earlier pick; then as :class:`DERand`:
    :math:`v_i = x_{r_1} + F (x_{r_2} - x_{r_3})`, binomial crossover, bound handling, greedy
    selection. The redraws are sampled exactly by the inverse CDF of the conditional law (the
    ranking probabilities renormalised over the indices left), which takes one uniform per pick
    and keeps batched runs in lock step. ``ranked="base"`` ranks :math:`r_1` only.
    :math:`\beta = 1` recovers DE/rand/1/bin in distribution.

    Options and defaults: ``beta = 2.0`` (the reference studies :math:`\beta \in (1, 2]`; the
    paper uses 2), ``ranked = "all"``, ``F = 0.5``, ``CR = 0.9`` (``paper``: F = 0.7,
    CR = 0.5), ``bound_handling = "midpoint"``, ``acceptance = "<="``, ``synchronous = True``.

    References
    ----------
    A. M. Sutton, M. Lunacek and L. D. Whitley, "Differential evolution and non-separability:
    using selective pressure to focus search", Proc. GECCO 2007, 1428-1435.
    D. Whitley, "The GENITOR algorithm and selection pressure: why rank-based allocation of
    reproductive trials is best", Proc. ICGA 1989, 116-121.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="rbde", budget=1000,
    ...                rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "rbde"
    #: The paper's settings (population 10; PSO omega = 0.7, c1 = c2 = 2.05; DE CR = 0.5,
    #: F = 0.7; RBDE beta = 2).
    presets = MappingProxyType({"paper": MappingProxyType({"F": 0.7, "CR": 0.5, "beta": 2.0})})
    defaults = MappingProxyType({"beta": 2.0, "ranked": "all", **DEBase.defaults})

    def configure(self) -> None:
        super().configure()
        beta = self._number(self._options, "beta", 1.0, 2.0)
        self._choice(self._options, "ranked", RANKED)
        self._probs = rank_probabilities(self._popsize, beta)

    def _draw_indices(self, idx: np.ndarray) -> np.ndarray:
        """The ranked picks ``r1, r2, r3`` of the targets ``idx``, shape (R, n, 3)."""
        n = len(idx)
        order = np.argsort(self._fit, axis=1, kind="stable")
        rank = np.empty_like(order)
        np.put_along_axis(rank, order, np.arange(self._popsize)[None], axis=1)
        weights = np.repeat(self._probs[rank][:, None, :], n, axis=1)
        weights[:, np.arange(n), idx] = 0.0
        u = self.random(n, 3)
        if self._options["ranked"] == "all":
            return weighted_distinct(weights, u)
        first = weighted_distinct(weights, u[..., :1])
        rest = (weights > 0).astype(float)
        np.put_along_axis(rest, first, 0.0, axis=-1)
        return np.concatenate([first, weighted_distinct(rest, u[..., 1:])], axis=-1)

    def propose(self, idx: np.ndarray) -> np.ndarray:
        r = self._draw_indices(idx)
        mutant = self._members(r[..., 0]) + self._F * (
            self._members(r[..., 1]) - self._members(r[..., 2])
        )
        target = self._pop[:, idx]
        return self._repair(self._crossover(target, mutant, self._CR), target)
