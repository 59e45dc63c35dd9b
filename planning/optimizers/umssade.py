"""UMSSADE: SaDE with an underestimation-based multimutation strategy, our documented resolution."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._sampling import distinct_indices, truncated_normal
from planning.optimizers.sade import SaDE

__all__ = ["UMSSaDE", "underestimate"]


def _to_simplex(t: np.ndarray) -> np.ndarray:
    """Map points of the unit box (..., D) to the unit simplex (..., D + 1)."""
    dim = t.shape[-1]
    part = t / dim
    return np.concatenate([part, 1.0 - part.sum(axis=-1, keepdims=True)], axis=-1)


def _underestimate_1d(t: np.ndarray, tk: np.ndarray, support: np.ndarray) -> np.ndarray:
    """``max_k min(l0_k t, l1_k (1 - t))`` for candidates ``t`` (R, m), by prefix/suffix maxima.

    For :math:`t_k \\le t` the minimum is the second term, for :math:`t_k \\ge t` the first, so
    the maximum over k is the larger of ``(1 - t) * max_{t_k <= t} l1_k`` and
    ``t * max_{t_k >= t} l0_k``: equal to the direct formula up to rounding, in
    O((K + m) log K) instead of O(m K). ``support`` (R, K, 2) holds ``l0, l1`` (``-inf`` for
    points without a value).
    """
    runs, size = tk.shape
    rows = np.arange(runs)[:, None]
    order = np.argsort(tk, axis=1)  # the order among equal t_k does not change the maxima
    keys = tk[rows, order]
    l0 = support[..., 0][rows, order]
    l1 = support[..., 1][rows, order]
    prefix = np.maximum.accumulate(l1, axis=1)  # max of l1 over t_k <= keys
    suffix = np.maximum.accumulate(l0[:, ::-1], axis=1)[:, ::-1]  # max of l0 over t_k >= keys
    right = np.empty(t.shape, dtype=np.intp)
    left = np.empty(t.shape, dtype=np.intp)
    for r in range(runs):  # searchsorted is 1-D; a loop keeps each run's arithmetic its own
        right[r] = np.searchsorted(keys[r], t[r], side="right")
        left[r] = np.searchsorted(keys[r], t[r], side="left")
    below = np.where(right > 0, prefix[rows, np.maximum(right - 1, 0)], -np.inf)
    above = np.where(left < size, suffix[rows, np.minimum(left, size - 1)], -np.inf)
    with np.errstate(invalid="ignore"):
        return np.fmax(below * (1.0 - t), above * t)


def underestimate(
    x: np.ndarray, points: np.ndarray, values: np.ndarray, low: np.ndarray, width: np.ndarray
) -> np.ndarray:
    r"""Return the supporting-vector underestimate :math:`H` of ``f`` at the candidates ``x``.

    Points are mapped to the unit simplex (in 1-D :math:`\tilde x = (t, 1 - t)`,
    :math:`t = (x - low) / width`; in D dimensions :math:`(t / D, 1 - \sum t / D)`), ``f`` is
    shifted by :math:`C` so that :math:`f + C > 0` (:math:`C = s - f_{\min}` with :math:`s` the
    spread of the values, 1 if they are all equal), each evaluated point :math:`y^k` gives the
    support vector :math:`l^k_j = (f(y^k) + C) / \tilde y^k_j` and

    .. math::

        H(x) = \max_k \min_j l^k_j \tilde x_j - C.

    Points with a non-finite value are ignored (``-inf`` if there are none). In 1-D :math:`H` is
    computed by prefix and suffix maxima over the sorted points (equal up to rounding).

    Parameters
    ----------
    x : numpy.ndarray, shape (R, m, D)
    points : numpy.ndarray, shape (R, K, D)
    values : numpy.ndarray, shape (R, K)
    low, width : numpy.ndarray, shape (D,)

    Returns
    -------
    numpy.ndarray, shape (R, m)

    Runtime complexity: O(R m K D) (O(R (K + m) log K) in 1-D).

    Examples
    --------
    >>> pts = np.array([[[0.25], [0.75]]]); vals = np.array([[1.0, 0.0]])
    >>> underestimate(np.array([[[0.25], [0.75]]]), pts, vals, np.array([0.0]), np.array([1.0]))
    array([[1., 0.]])
    """
    xs = _to_simplex((x - low) / width)
    ys = _to_simplex((points - low) / width)
    finite = np.isfinite(values)
    fmin = np.min(np.where(finite, values, np.inf), axis=1, keepdims=True)
    fmax = np.max(np.where(finite, values, -np.inf), axis=1, keepdims=True)
    spread = fmax - fmin
    shift = np.where(spread > 0, spread, 1.0) - fmin
    shift = np.where(np.isfinite(shift), shift, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        support = (values + shift)[..., None] / ys
    support[~finite] = -np.inf  # no support from points without a value
    if support.shape[-1] == 2:
        return _underestimate_1d(xs[..., 0], ys[..., 0], support) - shift
    return _underestimate_direct(xs, support) - shift


def _underestimate_direct(xs: np.ndarray, support: np.ndarray) -> np.ndarray:
    """``max_k min_j l^k_j x_j`` for simplex points ``xs`` (R, m, J), support (R, K, J)."""
    # inf * 0 (a point on a face, a candidate on it) is NaN and is skipped by fmin: such a
    # coordinate does not constrain. Some j always gives a number.
    with np.errstate(invalid="ignore"):
        lower = np.multiply(support[:, None, :, 0], xs[:, :, None, 0])
        term = np.empty_like(lower)
        for j in range(1, xs.shape[-1]):
            np.multiply(support[:, None, :, j], xs[:, :, None, j], out=term)
            np.fmin(lower, term, out=lower)
    return lower.max(axis=-1)


class UMSSaDE(SaDE):
    r"""SaDE whose every target tries all four strategies and evaluates the most promising.

    **The strategy set, the model points and the adaptive rules are our resolution**: the paper
    (Zhou & Zhang 2019) was not available to us, and we implement the principle it states
    following the project's documented resolution (OPTIMIZERS.md). For each target, one
    candidate trial is built with each of SaDE's four strategies (one :math:`F_i` per target,
    :math:`CR_{k,i} \sim N(CRm_k, 0.1)` per strategy, crossover and bound handling as in
    :class:`SaDE`); the candidates are scored with the cheap underestimate :math:`H` of
    :func:`underestimate`, built from all points evaluated so far, and only the candidate with
    the lowest :math:`H` (ties at random) is evaluated; greedy selection; the chosen strategy
    is credited in SaDE's bookkeeping, which adapts :math:`CRm_k` (the strategy probabilities
    are kept for inspection but do not choose, since every strategy is tried).

    Options and defaults: those of :class:`SaDE`. The model costs O(S * 4 * nfev * D) per
    generation.

    References
    ----------
    X.-G. Zhou and G.-J. Zhang, "Differential evolution with underestimation-based multimutation
    strategy", IEEE Transactions on Cybernetics 49(4):1353-1364, 2019.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="umssade", budget=1000,
    ...                rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "umssade"
    #: As SaDE: the paper's preset leaves the reference's defaults.
    presets = MappingProxyType({"paper": MappingProxyType({})})

    def allocate_state(self) -> None:
        super().allocate_state()
        self._arch_x = np.empty((self._runs, 8 * self._popsize, self._dim))
        self._arch_f = np.empty((self._runs, 8 * self._popsize))
        self._arch_n = 0

    def _archive(self, x: np.ndarray, f: np.ndarray) -> None:
        m = f.shape[1]
        if self._arch_n + m > self._arch_f.shape[1]:
            cap = 2 * (self._arch_n + m)
            grown_x = np.empty((self._runs, cap, self._dim))
            grown_f = np.empty((self._runs, cap))
            grown_x[:, : self._arch_n] = self._arch_x[:, : self._arch_n]
            grown_f[:, : self._arch_n] = self._arch_f[:, : self._arch_n]
            self._arch_x, self._arch_f = grown_x, grown_f
        self._arch_x[:, self._arch_n : self._arch_n + m] = x
        self._arch_f[:, self._arch_n : self._arch_n + m] = f
        self._arch_n += m

    def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
        super().init_state(x, f)
        self._archive(x, f)

    def propose(self, idx: np.ndarray) -> np.ndarray:
        n = len(idx)
        rows = np.arange(self._runs)[:, None]
        f, u_cr, k_rand = self._draw_parameters(n, (4,))
        cr = truncated_normal(self._crm[:, None, :], self._cr_sd, 0.0, 1.0, u_cr)
        r = distinct_indices(self.random(n, self._popsize), idx, 5)
        mutants = self._mutants(idx, f, k_rand, r)
        target = np.repeat(self._pop[:, idx][:, :, None], 4, axis=2)
        crossed = self._crossover(
            target.reshape(self._runs, 4 * n, self._dim),
            mutants.reshape(self._runs, 4 * n, self._dim),
            cr.reshape(self._runs, 4 * n),
        ).reshape(mutants.shape)
        crossed[:, :, 3] = mutants[:, :, 3]
        trials = self._repair(
            crossed.reshape(self._runs, 4 * n, self._dim),
            target.reshape(self._runs, 4 * n, self._dim),
        )
        score = underestimate(
            trials, self._arch_x[:, : self._arch_n], self._arch_f[:, : self._arch_n],
            self._low, self._width,
        ).reshape(self._runs, n, 4)
        ties = score <= score.min(axis=-1, keepdims=True)
        k = np.argmax(np.where(ties, self.random(n, 4), -1.0), axis=-1)
        self._pending_k = k
        self._pending_cr = np.take_along_axis(cr, k[..., None], axis=-1)[..., 0]
        chosen = trials.reshape(self._runs, n, 4, self._dim)[rows, np.arange(n)[None], k]
        return chosen

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> np.ndarray:
        self._archive(x, f)
        return super().accept(idx, x, f)
