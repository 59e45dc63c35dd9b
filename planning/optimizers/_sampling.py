"""Index and parameter sampling for batched runs, written as pure functions of random numbers.

Each function takes the uniform numbers it consumes as an argument (drawn by the optimizer from
each run's own generator, in a fixed amount), so that a batch of runs consumes exactly the random
numbers each run would consume alone, whatever the outcome of the draws.
"""

from __future__ import annotations

import numpy as np

__all__ = ["distinct_indices", "roulette", "truncated_normal", "weighted_distinct"]


def distinct_indices(keys: np.ndarray, targets: np.ndarray, k: int) -> np.ndarray:
    """Return ``k`` distinct indices per target, all different from the target, uniformly.

    The indices are the positions of the ``k`` smallest keys once the target's own key is set to
    infinity: with i.i.d. uniform keys this is a uniformly random ordered sample without
    replacement.

    Parameters
    ----------
    keys : numpy.ndarray, shape (R, n, S)
        U(0, 1) numbers (one row per target); modified in place.
    targets : numpy.ndarray of int, shape (n,)
        The target index of each row.
    k : int
        How many indices, at most ``S - 1``.

    Returns
    -------
    numpy.ndarray of int, shape (R, n, k)

    Runtime complexity: O(R n S log S).

    Examples
    --------
    >>> keys = np.array([[[0.3, 0.1, 0.2, 0.9]]])
    >>> distinct_indices(keys, np.array([1]), 2)
    array([[[2, 0]]])
    """
    keys[:, np.arange(len(targets)), targets] = np.inf
    return np.argsort(keys, axis=-1, kind="stable")[..., :k]


def roulette(weights: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Return the index chosen by roulette wheel from non-negative ``weights`` with uniforms ``u``.

    Index ``j`` is chosen when ``u`` falls in the ``j``-th slice of the cumulated weights
    (inverse-CDF sampling); a zero weight is never chosen. Each row needs a positive weight.

    Parameters
    ----------
    weights : numpy.ndarray, shape (..., S)
    u : numpy.ndarray, shape (...)
        U(0, 1) numbers.

    Returns
    -------
    numpy.ndarray of int, shape (...)

    Examples
    --------
    >>> roulette(np.array([1.0, 0.0, 3.0]), np.array(0.2))
    array(0)
    >>> roulette(np.array([1.0, 0.0, 3.0]), np.array(0.3))
    array(2)
    """
    cum = np.cumsum(weights, axis=-1)
    level = u * cum[..., -1]
    choice = np.sum(cum <= level[..., None], axis=-1)
    size = weights.shape[-1]
    # u * total can round up to total: fall back to the last index with a positive weight.
    last = size - 1 - np.argmax(weights[..., ::-1] > 0, axis=-1)
    return np.where(choice >= size, last, choice)


def weighted_distinct(weights: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Draw ``k = u.shape[-1]`` distinct indices per row, each by roulette among those left.

    This is the law of "draw by roulette, redraw on collision with an earlier pick": each pick
    follows the weights renormalised over the indices not yet chosen.

    Parameters
    ----------
    weights : numpy.ndarray, shape (R, n, S)
        Non-negative; a zero excludes an index (for instance the target itself). Each row needs at
        least ``k`` positive weights. Not modified.
    u : numpy.ndarray, shape (R, n, k)
        U(0, 1) numbers, one per pick.

    Returns
    -------
    numpy.ndarray of int, shape (R, n, k)

    Examples
    --------
    >>> w = np.array([[[1.0, 0.0, 1.0, 2.0]]])
    >>> weighted_distinct(w, np.array([[[0.9, 0.9]]]))
    array([[[3, 2]]])
    """
    w = weights.copy()
    k = u.shape[-1]
    picks = np.empty(u.shape, dtype=np.intp)
    for t in range(k):
        choice = roulette(w, u[..., t])
        picks[..., t] = choice
        np.put_along_axis(w, choice[..., None], 0.0, axis=-1)
    return picks


def truncated_normal(
    mean: np.ndarray, sd: float, low: float, high: float, u: np.ndarray
) -> np.ndarray:
    """Return ``N(mean, sd)`` values conditioned on ``[low, high]``, by inverse CDF of ``u``.

    This is the law of "redraw until inside [low, high]" with a fixed amount of random numbers.

    Examples
    --------
    >>> float(truncated_normal(np.array(0.5), 0.1, 0.0, 1.0, np.array(0.5)))
    0.5
    """
    from scipy.special import ndtr, ndtri  # deferred: about 0.1 s, only SaDE's draws need it

    a = ndtr((low - mean) / sd)
    b = ndtr((high - mean) / sd)
    values = mean + sd * ndtri(a + u * (b - a))
    return np.clip(values, low, high)
