"""DE/best/1/bin (Storn & Price 1997)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._de import DEBase
from planning.optimizers._sampling import distinct_indices

__all__ = ["DEBest"]


class DEBest(DEBase):
    r"""Differential evolution DE/best/1/bin.

    For each target :math:`x_i`, with distinct random :math:`r_1, r_2 \ne i` and
    :math:`x_\mathrm{best}` the best member at the start of the generation:

    .. math::

        v_i = x_\mathrm{best} + F (x_{r_1} - x_{r_2}),

    then binomial crossover with CR and a forced index :math:`j_\mathrm{rand}`, bound handling
    and greedy selection, as in :class:`DERand`.

    Options and defaults: ``F = 0.5``, ``CR = 0.9`` (``paper``: F = 0.7, CR = 0.5),
    ``bound_handling = "midpoint"``, ``acceptance = "<="``, ``synchronous = True``. Known
    behaviour (reproduced by the tests, as scipy's ``best1bin``): with F = 0.5 the population
    collapses and the run stalls near 1e-4 on the 10-D sphere.

    References
    ----------
    R. Storn and K. Price, "Differential evolution - a simple and efficient heuristic for global
    optimization over continuous spaces", Journal of Global Optimization 11:341-359, 1997.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="debest",
    ...                budget=600, rng=2)
    >>> res.fun < 1e-6
    True
    """

    name = "debest"
    #: The paper's settings (population 10; PSO omega = 0.7, c1 = c2 = 2.05; DE CR = 0.5,
    #: F = 0.7; RBDE beta = 2).
    presets = MappingProxyType({"paper": MappingProxyType({"F": 0.7, "CR": 0.5})})

    def propose(self, idx: np.ndarray) -> np.ndarray:
        r = distinct_indices(self.random(len(idx), self._popsize), idx, 2)
        best = self._pop[np.arange(self._runs), np.argmin(self._fit, axis=1)][:, None]
        mutant = best + self._F * (self._members(r[..., 0]) - self._members(r[..., 1]))
        target = self._pop[:, idx]
        return self._repair(self._crossover(target, mutant, self._CR), target)
