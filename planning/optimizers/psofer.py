"""Fitness-Euclidean distance ratio PSO, FER-PSO (Li, GECCO 2007)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._swarm import ConstrictedSwarm

__all__ = ["PSOFER", "fer_neighbours"]


def fer_neighbours(p: np.ndarray, pf: np.ndarray, idx: np.ndarray) -> np.ndarray:
    r"""Return the index of each target's FER neighbourhood best.

    For target :math:`i` it is the :math:`j \ne i` with :math:`p_j \ne p_i` that maximises
    :math:`(f(p_i) - f(p_j)) / \|p_j - p_i\|` (minimisation; Li's scale factor does not change
    the argmax); :math:`i` itself if all personal bests coincide with :math:`p_i`.

    Parameters
    ----------
    p : numpy.ndarray, shape (R, S, D)
    pf : numpy.ndarray, shape (R, S)
    idx : numpy.ndarray of int, shape (n,)

    Returns
    -------
    numpy.ndarray of int, shape (R, n)

    Runtime complexity: O(R n S D).

    Examples
    --------
    >>> p = np.array([[[0.0], [1.0], [3.0]]])
    >>> pf = np.array([[5.0, 4.0, 0.0]])
    >>> fer_neighbours(p, pf, np.arange(3)).tolist()
    [[2, 2, 0]]
    """
    diff = p[:, None, :, :] - p[:, idx, None, :]
    dist = np.sqrt(np.sum(diff**2, axis=-1))
    with np.errstate(divide="ignore", invalid="ignore"):  # inf - inf between unevaluated bests
        gain = pf[:, idx, None] - pf[:, None, :]
        ratio = gain / dist
    ratio = np.where((dist > 0) & ~np.isnan(ratio), ratio, -np.inf)
    best = np.argmax(ratio, axis=-1)
    found = np.take_along_axis(ratio, best[..., None], axis=-1)[..., 0] > -np.inf
    return np.where(found, best, idx)


class PSOFER(ConstrictedSwarm):
    r"""FER-PSO: each particle follows the personal best with the best fitness-distance ratio.

    The neighbourhood best :math:`l_i` is :math:`p_j` for the :math:`j` returned by
    :func:`fer_neighbours`, which favours good *and* near personal bests and so forms niches
    without a radius parameter. Velocity in constriction form,

    .. math::

        v_i \leftarrow \chi [v_i + \phi_1 r_1 (p_i - x_i) + \phi_2 r_2 (l_i - x_i)], \quad
        |v_i| \le V_\max,

    then :math:`x_i \leftarrow x_i + v_i`, bound handling and the personal-best update.

    Options and defaults: ``chi = 0.7298``, ``phi1 = phi2 = 2.05``, ``vmax = 0.5``
    (Vmax = half the range), ``bound_handling = "clip"`` with ``bound_velocity = "zero"``,
    ``acceptance = "<"``, ``synchronous = True``. O(S^2) per step.

    References
    ----------
    X. Li, "A multimodal particle swarm optimizer based on fitness Euclidean-distance ratio",
    Proc. GECCO 2007, 78-85.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="psofer", budget=1000,
    ...                rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "psofer"
    #: The paper's phi1 = phi2 = 2.05; its omega is played by chi = 0.7298, left as defined.
    presets = MappingProxyType({"paper": MappingProxyType({"phi1": 2.05, "phi2": 2.05})})
    defaults = MappingProxyType({**ConstrictedSwarm.defaults, "vmax": 0.5})

    def propose(self, idx: np.ndarray) -> np.ndarray:
        lbest = self._p[self._rows(), fer_neighbours(self._p, self._pf, idx)]
        return self._move(idx, self._constricted_velocity(idx, lbest))
