"""DPS, a differential particle scheme: our documented resolution (the original was not found)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._sampling import distinct_indices
from planning.optimizers._swarm import SwarmBase

__all__ = ["DPS"]


class DPS(SwarmBase):
    r"""Differential particle scheme: a swarm whose social term is a differential move.

    **This is our interpretation, not the original algorithm.** The paper cites a 2021
    "differential particle scheme" whose text we could not locate; following the project's
    documented resolution (OPTIMIZERS.md), each particle explores like DE: with distinct random
    :math:`r_1, r_2 \ne i` and :math:`r \sim U(0, 1)` per dimension,

    .. math::

        v_i \leftarrow \omega v_i + c_1 r (p_i - x_i) + F (p_{r_1} - p_{r_2}), \quad
        |v_i| \le V_\max, \quad x_i \leftarrow x_i + v_i,

    then bound handling and the greedy personal-best update of :class:`PSO`.

    Options and defaults: ``omega = 0.7``, ``c1 = 2.05`` (the paper's PSO settings, as the
    resolution prescribes), ``F = 0.7``, ``vmax = 1.0``, ``bound_handling = "clip"`` with
    ``bound_velocity = "zero"``, ``acceptance = "<"``, ``synchronous = True``. Needs
    ``popsize >= 3``. Replace it if the original reference is found.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="dps", budget=1000,
    ...                rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "dps"
    #: The paper's settings (population 10; PSO omega = 0.7, c1 = c2 = 2.05; DE CR = 0.5,
    #: F = 0.7; RBDE beta = 2).
    presets = MappingProxyType({"paper": MappingProxyType({"omega": 0.7, "c1": 2.05, "F": 0.7})})
    min_popsize = 3
    defaults = MappingProxyType({"omega": 0.7, "c1": 2.05, "F": 0.7, **SwarmBase.defaults})

    def configure(self) -> None:
        super().configure()
        opts = self._options
        self._omega = self._number(opts, "omega", -1.0, 2.0)
        self._c1 = self._number(opts, "c1", 0.0, 10.0)
        self._F = self._number(opts, "F", 0.0, 2.0, open_low=True)

    def propose(self, idx: np.ndarray) -> np.ndarray:
        n = len(idx)
        r = self.random(n, self._dim)
        pick = distinct_indices(self.random(n, self._popsize), idx, 2)
        rows = self._rows()
        x = self._x[:, idx]
        velocity = (
            self._omega * self._v[:, idx]
            + self._c1 * r * (self._p[:, idx] - x)
            + self._F * (self._p[rows, pick[..., 0]] - self._p[rows, pick[..., 1]])
        )
        return self._move(idx, velocity)
