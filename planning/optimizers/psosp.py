"""Species-based particle swarm, SPSO (Li 2004; Parrott & Li 2006)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning._checks import check_count
from planning.errors import InvalidOption
from planning.optimizers._swarm import ConstrictedSwarm

__all__ = ["PSOSP", "species_seeds"]


def species_seeds(p: np.ndarray, pf: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Return each particle's species seed and its rank inside the species (0 for the seed).

    Particles are scanned by personal-best value, best first (stable); a particle joins the
    first seed whose personal best lies within ``radius`` (Euclidean) of its own, otherwise it
    becomes a seed.

    Parameters
    ----------
    p : numpy.ndarray, shape (R, S, D)
        Personal bests.
    pf : numpy.ndarray, shape (R, S)
        Their values.
    radius : float

    Returns
    -------
    seed : numpy.ndarray of int, shape (R, S)
        The particle index of each particle's seed.
    rank : numpy.ndarray of int, shape (R, S)
        Position of the particle in its species, in scan order.

    Runtime complexity: O(R S^2 D).

    Examples
    --------
    >>> p = np.array([[[0.0], [0.05], [0.5], [0.52]]])
    >>> pf = np.array([[1.0, 0.0, 3.0, 2.0]])
    >>> seed, rank = species_seeds(p, pf, 0.1)
    >>> seed.tolist(), rank.tolist()
    ([[1, 1, 3, 3]], [[1, 0, 1, 0]])
    """
    runs, size = pf.shape
    rows = np.arange(runs)
    order = np.argsort(pf, axis=1, kind="stable")
    ps = p[rows[:, None], order]
    dist = np.sqrt(np.sum((ps[:, :, None, :] - ps[:, None, :, :]) ** 2, axis=-1))
    seed_pos = np.empty((runs, size), dtype=np.intp)
    rank_sorted = np.empty((runs, size), dtype=np.intp)
    is_seed = np.zeros((runs, size), dtype=bool)
    counts = np.zeros((runs, size), dtype=np.intp)
    for q in range(size):
        within = (dist[:, q, :q] <= radius) & is_seed[:, :q]
        joins = within.any(axis=1)
        pos = np.where(joins, np.argmax(within, axis=1) if q else 0, q)
        seed_pos[:, q] = pos
        is_seed[:, q] = ~joins
        rank_sorted[:, q] = counts[rows, pos]
        counts[rows, pos] += 1
    seed = np.empty((runs, size), dtype=np.intp)
    rank = np.empty((runs, size), dtype=np.intp)
    seed[rows[:, None], order] = order[rows[:, None], seed_pos]
    rank[rows[:, None], order] = rank_sorted
    return seed, rank


class PSOSP(ConstrictedSwarm):
    r"""Species-based PSO (SPSO): a swarm split into species around seeds, for multimodal search.

    Each iteration the species are formed from the personal bests (:func:`species_seeds`): scan
    best first; a particle joins the first seed within the radius :math:`r_s`, otherwise it
    becomes a seed. Each particle's neighbourhood best is its seed's personal best
    :math:`l_i`, and the velocity is in constriction form,

    .. math::

        v_i \leftarrow \chi [v_i + \phi_1 r_1 (p_i - x_i) + \phi_2 r_2 (l_i - x_i)], \quad
        |v_i| \le V_\max,

    then :math:`x_i \leftarrow x_i + v_i`, bound handling and the personal-best update. With a
    species size cap ``pmax``, the members beyond the ``pmax`` best of a species are
    re-initialised uniformly in the box (their personal best replaced by the new point).
    ``radius=inf`` makes one species: constricted gbest PSO.

    Options and defaults: ``chi = 0.7298``, ``phi1 = phi2 = 2.05``, ``radius = 0.1`` as a
    fraction of the box diagonal :math:`\|high - low\|` (the references suggest 1/20 to 1/10 of
    the range), ``pmax = None`` (= popsize, inactive), ``vmax = 1.0`` (Vmax = range),
    ``bound_handling = "clip"`` with ``bound_velocity = "zero"``, ``acceptance = "<"``,
    ``synchronous = True``. The ``paper`` preset keeps them: the constriction coefficient plays
    the role of the paper's omega.

    References
    ----------
    X. Li, "Adaptively choosing neighbourhood bests using species in a particle swarm optimizer
    for multimodal function optimization", Proc. GECCO 2004, LNCS 3102, 105-116.
    D. Parrott and X. Li, "Locating and tracking multiple dynamic optima by a particle swarm
    model using speciation", IEEE TEC 10(4):440-458, 2006.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="psosp", budget=1000,
    ...                rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "psosp"
    #: The paper's phi1 = phi2 = 2.05; its omega is played by chi = 0.7298, left as defined.
    presets = MappingProxyType({"paper": MappingProxyType({"phi1": 2.05, "phi2": 2.05})})
    defaults = MappingProxyType(
        {"radius": 0.1, "pmax": None, **ConstrictedSwarm.defaults}
    )

    def configure(self) -> None:
        super().configure()
        opts = self._options
        fraction = self._number(opts, "radius", 0.0, np.inf, open_low=True, allow_inf=True)
        self._radius = fraction * float(np.sqrt(np.sum(self._width**2)))
        if opts["pmax"] is None:
            self._pmax = self._popsize
        else:
            self._pmax = min(check_count("pmax", opts["pmax"], 1, InvalidOption), self._popsize)
        self._reset: np.ndarray | None = None

    def propose(self, idx: np.ndarray) -> np.ndarray:
        seed, rank = species_seeds(self._p, self._pf, self._radius)
        rows = self._rows()
        lbest = self._p[rows, seed[:, idx]]
        x = self._move(idx, self._constricted_velocity(idx, lbest))
        if self._pmax < self._popsize:
            fresh = self._low + self.random(len(idx), self._dim) * self._width
            fresh_v = (2 * self.random(len(idx), self._dim) - 1) * (
                self._width if self._vmax is None else self._vmax
            )
            reset = rank[:, idx] >= self._pmax
            x = np.where(reset[..., None], fresh, x)
            self._x[:, idx] = x
            self._v[:, idx] = np.where(reset[..., None], fresh_v, self._v[:, idx])
            self._reset = reset
        return x

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
        if self._reset is None:
            super().accept(idx, x, f)
            return
        reset = self._reset
        super().accept(idx, x, f)
        self._p[:, idx] = np.where(reset[..., None], x, self._p[:, idx])
        self._pf[:, idx] = np.where(reset, f, self._pf[:, idx])
        self._reset = None
