"""DE/rand/1/bin (Storn & Price 1997)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._de import DEBase
from planning.optimizers._sampling import distinct_indices

__all__ = ["DERand"]


class DERand(DEBase):
    r"""Differential evolution DE/rand/1/bin.

    For each target :math:`x_i`, with distinct random :math:`r_1, r_2, r_3 \ne i`:

    .. math::

        v_i = x_{r_1} + F (x_{r_2} - x_{r_3}), \qquad
        u_{ij} = v_{ij} \text{ if } U_j < CR \text{ or } j = j_\mathrm{rand}, \text{ else } x_{ij},

    then bound handling and greedy selection :math:`x_i \leftarrow u_i` if
    :math:`f(u_i) \le f(x_i)`.

    Options and defaults: ``F = 0.5``, ``CR = 0.9`` (Storn & Price's suggested start; the
    ``paper`` preset uses F = 0.7, CR = 0.5), ``bound_handling = "midpoint"``,
    ``acceptance = "<="``, ``synchronous = True``. Needs ``popsize >= 4``. In 1-D the crossover
    is inert (the trial is the mutant whatever CR).

    References
    ----------
    R. Storn and K. Price, "Differential evolution - a simple and efficient heuristic for global
    optimization over continuous spaces", Journal of Global Optimization 11:341-359, 1997.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="derand",
    ...                budget=1000, rng=1)
    >>> res.fun < 1e-6, res.nfev
    (True, 1000)
    """

    name = "derand"
    #: The paper's settings (population 10; PSO omega = 0.7, c1 = c2 = 2.05; DE CR = 0.5,
    #: F = 0.7; RBDE beta = 2).
    presets = MappingProxyType({"paper": MappingProxyType({"F": 0.7, "CR": 0.5})})

    def propose(self, idx: np.ndarray) -> np.ndarray:
        r = distinct_indices(self.random(len(idx), self._popsize), idx, 3)
        mutant = self._members(r[..., 0]) + self._F * (
            self._members(r[..., 1]) - self._members(r[..., 2])
        )
        target = self._pop[:, idx]
        return self._repair(self._crossover(target, mutant, self._CR), target)
