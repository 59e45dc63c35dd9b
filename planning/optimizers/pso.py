"""Particle swarm optimisation with inertia weight (Kennedy & Eberhart 1995; Shi & Eberhart 1998)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._swarm import SwarmBase

__all__ = ["PSO"]

#: Clerc & Kennedy's constriction coefficient for phi1 = phi2 = 2.05.
CHI = 0.7298
PHI = 2.05


class PSO(SwarmBase):
    r"""Global-best particle swarm with inertia weight.

    For each particle, with fresh :math:`r_1, r_2 \sim U(0, 1)` per particle and dimension, its
    personal best :math:`p_i` and the swarm's best :math:`g` at the start of the generation:

    .. math::

        v_i \leftarrow \omega v_i + c_1 r_1 (p_i - x_i) + c_2 r_2 (g - x_i), \quad
        |v_i| \le V_\max, \quad x_i \leftarrow x_i + v_i,

    then bound handling, evaluation, :math:`p_i \leftarrow x_i` where strictly better, and
    :math:`g` updated after the whole swarm (synchronous). With ``constriction=True`` the update
    is Clerc & Kennedy's :math:`v_i \leftarrow \chi [v_i + \phi_1 r_1 (p_i - x_i) + \phi_2 r_2
    (g - x_i)]` with :math:`\chi = 0.7298`, :math:`\phi_1 = \phi_2 = 2.05` (``omega``, ``c1``,
    ``c2`` are then not used).

    Options and defaults: ``omega = 0.7298``, ``c1 = c2 = 1.49618`` (the stable inertia-weight
    equivalent of constriction, Eberhart & Shi 2000; the ``paper`` preset uses omega = 0.7,
    c1 = c2 = 2.05), ``vmax = 1.0`` (Vmax = range), ``constriction = False``,
    ``bound_handling = "clip"`` with ``bound_velocity = "zero"``, ``acceptance = "<"``,
    ``synchronous = True``.

    Notes
    -----
    The paper's omega = 0.7, c1 = c2 = 2.05 lie outside PSO's second-order stability region:
    the swarm's spread grows without bound, so the velocity clamp and the bound handling
    (documented above) decide its behaviour. ``constriction=True`` is the standard stable
    alternative for sensitivity checks.

    References
    ----------
    J. Kennedy and R. Eberhart, "Particle swarm optimization", Proc. ICNN 1995, 1942-1948.
    Y. Shi and R. Eberhart, "A modified particle swarm optimizer", Proc. IEEE CEC 1998, 69-73.
    M. Clerc and J. Kennedy, "The particle swarm - explosion, stability, and convergence in a
    multidimensional complex space", IEEE TEC 6(1):58-73, 2002.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="pso", budget=500, rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "pso"
    #: The paper's settings (population 10; PSO omega = 0.7, c1 = c2 = 2.05; DE CR = 0.5,
    #: F = 0.7; RBDE beta = 2).
    presets = MappingProxyType({"paper": MappingProxyType({"omega": 0.7, "c1": 2.05, "c2": 2.05})})
    defaults = MappingProxyType(
        {"omega": 0.7298, "c1": 1.49618, "c2": 1.49618, "constriction": False,
         **SwarmBase.defaults}
    )

    def configure(self) -> None:
        super().configure()
        opts = self._options
        omega = self._number(opts, "omega", -1.0, 2.0)
        c1 = self._number(opts, "c1", 0.0, 10.0)
        c2 = self._number(opts, "c2", 0.0, 10.0)
        if self._flag(opts, "constriction"):
            omega, c1, c2 = CHI, CHI * PHI, CHI * PHI
        self._coef = (omega, c1, c2)

    def propose(self, idx: np.ndarray) -> np.ndarray:
        omega, c1, c2 = self._coef
        n = len(idx)
        r1 = self.random(n, self._dim)
        r2 = self.random(n, self._dim)
        x = self._x[:, idx]
        velocity = (
            omega * self._v[:, idx]
            + c1 * r1 * (self._p[:, idx] - x)
            + c2 * r2 * (self._global_best() - x)
        )
        return self._move(idx, velocity)
