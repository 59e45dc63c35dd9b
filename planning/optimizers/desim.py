"""DESIM: DE with a similarity-based mutation vector, our documented resolution."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._de import DEBase
from planning.optimizers._sampling import weighted_distinct

__all__ = ["DESim", "proximity_weights"]


def proximity_weights(pop: np.ndarray, idx: np.ndarray) -> np.ndarray:
    r"""Return the proximity weights :math:`R_{ij} = 1 - d_{ij} / \sum_k d_{ik}` of the targets.

    Distances are Euclidean in the search space; the target's own weight is 0. A collapsed
    population (all distances 0) gets equal weights, and every other member keeps a tiny
    positive weight so that three distinct picks always exist.

    Parameters
    ----------
    pop : numpy.ndarray, shape (R, S, D)
    idx : numpy.ndarray of int, shape (n,)

    Returns
    -------
    numpy.ndarray, shape (R, n, S)

    Examples
    --------
    >>> pop = np.array([[[0.0], [1.0], [3.0]]])
    >>> proximity_weights(pop, np.array([0])).round(3).tolist()
    [[[0.0, 0.75, 0.25]]]
    """
    dist = np.sqrt(np.sum((pop[:, None, :, :] - pop[:, idx, None, :]) ** 2, axis=-1))
    total = dist.sum(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        weights = np.where(total > 0, 1.0 - dist / total, 1.0)
    weights = np.maximum(weights, 1e-12)
    weights[:, np.arange(len(idx)), idx] = 0.0
    return weights


class DESim(DEBase):
    r"""DE/rand/1/bin whose indices favour members close to the target (proximity-based).

    **This is our resolution, not the original algorithm.** The paper's reference for "DE with
    similarity-based mutation vector" could not be located; following the project's documented
    resolution (OPTIMIZERS.md) we implement proximity-based DE after Epitropakis et al.: for
    target :math:`i` each :math:`j \ne i` gets the weight
    :math:`R_{ij} = 1 - d_{ij} / \sum_k d_{ik}` (:func:`proximity_weights`), and
    :math:`r_1, r_2, r_3` are drawn without replacement by roulette on these weights; the rest
    is :class:`DERand`: :math:`v_i = x_{r_1} + F (x_{r_2} - x_{r_3})`, binomial crossover,
    bound handling, greedy selection.

    Options and defaults: ``F = 0.5``, ``CR = 0.9`` (``paper``: F = 0.7, CR = 0.5),
    ``bound_handling = "midpoint"``, ``acceptance = "<="``, ``synchronous = True``. O(S^2 D) per
    generation.

    References
    ----------
    M. G. Epitropakis, D. K. Tasoulis, N. G. Pavlidis, V. P. Plagianakos and M. N. Vrahatis,
    "Enhancing differential evolution utilizing proximity-based mutation operators", IEEE TEC
    15(1):99-119, 2011.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="desim", budget=1000,
    ...                rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "desim"
    #: The paper's settings (population 10; PSO omega = 0.7, c1 = c2 = 2.05; DE CR = 0.5,
    #: F = 0.7; RBDE beta = 2).
    presets = MappingProxyType({"paper": MappingProxyType({"F": 0.7, "CR": 0.5})})

    def propose(self, idx: np.ndarray) -> np.ndarray:
        weights = proximity_weights(self._pop, idx)
        r = weighted_distinct(weights, self.random(len(idx), 3))
        mutant = self._members(r[..., 0]) + self._F * (
            self._members(r[..., 1]) - self._members(r[..., 2])
        )
        target = self._pop[:, idx]
        return self._repair(self._crossover(target, mutant, self._CR), target)
