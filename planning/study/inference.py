r"""The tests of a study's decisive comparisons: paired and tie-corrected rank tests, Friedman
across maps with post-hoc comparisons, Vargha-Delaney effect sizes, exact binomial intervals.

Plain functions of arrays (the study-level tables in :mod:`planning.study.decisive` use them).
scipy computes every test it has; what is written here is the glue and the two procedures scipy
lacks (the Vargha-Delaney A12 and the post-hoc comparisons after Friedman's test).

- :func:`paired_test`: Wilcoxon's signed-rank test (:func:`scipy.stats.wilcoxon`, Pratt's
  handling of zero differences, tie-corrected normal approximation when there are ties or
  zeros, exact otherwise) for runs paired by seed.
- :func:`unpaired_test`: the Mann-Whitney U test (:func:`scipy.stats.mannwhitneyu`,
  two-sided; exact without ties for small samples, else the normal approximation *with* the
  tie correction of the variance and the continuity correction).
- :func:`a12`: Vargha and Delaney's A (2000), :math:`A_{12} = P(X > Y) + \frac12 P(X = Y)`.
- :func:`clopper_pearson`: the exact binomial interval (:func:`scipy.stats.binomtest`).
- :func:`friedman`: Friedman's test over blocks (maps) and treatments (methods)
  (:func:`scipy.stats.friedmanchisquare`), with the average ranks.
- :func:`friedman_posthoc`: Nemenyi's all-pairs test or the comparisons with a control with
  Holm's correction, both on the average ranks (Demšar 2006, section 3.2.2).

References: A. Vargha and H. D. Delaney, "A critique and improvement of the CL common language
effect size statistics of McGraw and Wong", J. Educ. Behav. Stat. 25 (2000) 101-132;
C. J. Clopper and E. S. Pearson, Biometrika 26 (1934) 404-413; J. Demšar, "Statistical
comparisons of classifiers over multiple data sets", JMLR 7 (2006) 1-30; S. Holm (1979).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from planning.study.statistics import holm

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["FriedmanResult", "a12", "a12_rows", "clopper_pearson", "friedman",
           "friedman_posthoc", "paired_test", "unpaired_test", "unpaired_tests"]


def a12(x: ArrayLike, y: ArrayLike) -> float:
    r"""Vargha-Delaney :math:`A_{12} = P(X > Y) + \frac12 P(X = Y)` over all pairs of ``x, y``.

    0.5 is no effect; Vargha and Delaney call 0.56, 0.64 and 0.71 small, medium and large
    (symmetrically below 0.5). For scores to minimise, the probability that a run of ``x`` is
    *better* than one of ``y`` is ``a12(y, x)``. Equal to ``U / (n m)`` with ``U`` the
    Mann-Whitney statistic of ``x``. Runtime complexity: O((n + m) log(n + m)).

    Examples
    --------
    >>> a12([3, 4, 5], [1, 2, 3])  # 8 of 9 pairs greater, one tie
    0.9444444444444444
    >>> a12([1, 1], [1, 1])
    0.5
    """
    x, y = np.ravel(np.asarray(x, dtype=float)), np.ravel(np.asarray(y, dtype=float))
    return float(a12_rows(x[None, :], y[None, :])[0])


def a12_rows(x: ArrayLike, y: ArrayLike) -> np.ndarray:
    """:func:`a12` of every row pair ``x[i]``, ``y[i]`` in one vectorised ranking.

    ``x`` is ``(k, n)`` and ``y`` is ``(k, m)``; row ``i`` of the result is exactly
    ``a12(x[i], y[i])``.

    Examples
    --------
    >>> a12_rows([[3, 4, 5], [1, 1, 1]], [[1, 2, 3], [1, 1, 1]]).tolist()
    [0.9444444444444444, 0.5]
    """
    from scipy.stats import rankdata

    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    n, m = x.shape[-1], y.shape[-1]
    if x.ndim != 2 or y.ndim != 2 or x.shape[0] != y.shape[0] or n == 0 or m == 0:
        msg = (f"a12 needs two non-empty samples (rows of equal count); got shapes {x.shape} "
               f"and {y.shape}")
        raise ValueError(msg)
    ranks = rankdata(np.concatenate([x, y], axis=1), axis=1)
    u = ranks[:, :n].sum(axis=1) - n * (n + 1) / 2.0
    return u / (n * m)


def paired_test(x: ArrayLike, y: ArrayLike) -> float:
    """Two-sided Wilcoxon signed-rank p-value of the paired samples ``x``, ``y``.

    :func:`scipy.stats.wilcoxon` with ``zero_method="pratt"`` (zero differences are ranked,
    then dropped, which keeps the test consistent when many runs tie); when every difference
    is zero the samples are identical and the p-value is 1.

    Examples
    --------
    >>> round(paired_test([1, 2, 3, 4, 5, 6], [2, 4, 6, 8, 10, 12]), 4)  # exact: 2 / 2**6
    0.0312
    >>> paired_test([1, 2], [1, 2])
    1.0
    """
    from scipy.stats import wilcoxon

    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.shape != y.shape or x.ndim != 1:
        msg = f"paired samples need equal 1-D shapes; got {x.shape} and {y.shape}"
        raise ValueError(msg)
    d = x - y
    if not np.any(d != 0):
        return 1.0
    return float(wilcoxon(x, y, zero_method="pratt").pvalue)


def unpaired_test(x: ArrayLike, y: ArrayLike) -> float:
    """Two-sided Mann-Whitney p-value of ``x`` and ``y``, tie corrected.

    :func:`scipy.stats.mannwhitneyu` with ``method="auto"``: the exact distribution for
    samples under 8 without ties, else the normal approximation with the tie-corrected
    variance and the continuity correction. Two samples whose values are all equal give 1.

    Examples
    --------
    >>> round(unpaired_test([1, 1, 1, 2, 2, 9], [3, 3, 4, 4, 5, 5]), 4)  # U = 6, ties
    0.0618
    >>> unpaired_test([2, 2, 2], [2, 2])
    1.0
    """
    from scipy.stats import mannwhitneyu

    x, y = np.ravel(np.asarray(x, dtype=float)), np.ravel(np.asarray(y, dtype=float))
    if np.ptp(np.concatenate([x, y])) == 0:
        return 1.0
    return float(mannwhitneyu(x, y, alternative="two-sided", method="auto").pvalue)


def unpaired_tests(x: ArrayLike, y: ArrayLike) -> np.ndarray:
    """:func:`unpaired_test` of every row pair ``x[i]``, ``y[i]`` (``(k, n)`` and ``(k, m)``).

    Where scipy's ``method="auto"`` takes the normal approximation for every row (both
    samples larger than 8) the rows are tested in one vectorised call, otherwise one by one;
    row ``i`` is exactly ``unpaired_test(x[i], y[i])`` either way.

    Examples
    --------
    >>> unpaired_tests([[1, 1, 1, 2, 2, 9], [2, 2, 2, 2, 2, 2]],
    ...                [[3, 3, 4, 4, 5, 5], [2, 2, 2, 2, 2, 2]]).round(4).tolist()
    [0.0618, 1.0]
    """
    from scipy.stats import mannwhitneyu

    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.ndim != 2 or y.ndim != 2 or x.shape[0] != y.shape[0]:
        msg = f"need two 2-D arrays with the same number of rows; got {x.shape} and {y.shape}"
        raise ValueError(msg)
    out = np.ones(x.shape[0])
    live = np.flatnonzero(np.ptp(np.concatenate([x, y], axis=1), axis=1) != 0)
    if x.shape[1] > 8 and y.shape[1] > 8:
        if live.size:
            out[live] = mannwhitneyu(x[live], y[live], alternative="two-sided",
                                     method="auto", axis=1).pvalue
    else:
        for i in live:
            out[i] = unpaired_test(x[i], y[i])
    return out


def clopper_pearson(successes: int, trials: int, confidence: float = 0.95
                    ) -> tuple[float, float]:
    """The exact (Clopper-Pearson) confidence interval of a binomial proportion.

    Examples
    --------
    >>> [round(v, 4) for v in clopper_pearson(20, 20)]  # 20 of 20: not [1, 1]
    [0.8316, 1.0]
    >>> [round(v, 4) for v in clopper_pearson(0, 20)]
    [0.0, 0.1684]
    """
    from scipy.stats import binomtest

    if trials < 1 or not 0 <= successes <= trials:
        msg = f"need 0 <= successes <= trials and trials >= 1; got {successes} of {trials}"
        raise ValueError(msg)
    ci = binomtest(int(successes), int(trials)).proportion_ci(confidence, method="exact")
    return float(ci.low), float(ci.high)


@dataclass(frozen=True)
class FriedmanResult:
    """Friedman's test of ``k`` treatments over ``N`` blocks.

    Attributes
    ----------
    statistic, pvalue : float
        Friedman's chi-square (tie corrected) and its p-value; ``pvalue`` is 1 when every
        block ties all treatments.
    mean_ranks : ndarray, shape (k,)
        The treatments' average ranks over the blocks (1 = lowest value = best when lower is
        better).
    n_blocks : int
    """

    statistic: float
    pvalue: float
    mean_ranks: np.ndarray
    n_blocks: int


def friedman(values: ArrayLike) -> FriedmanResult:
    """Friedman's test on ``values[block, treatment]`` (e.g. a median per map and method).

    Examples
    --------
    >>> res = friedman([[1, 2, 3], [1, 3, 2], [1, 2, 3], [1, 2, 3]])
    >>> round(res.statistic, 3), round(res.pvalue, 4), res.mean_ranks.tolist()
    (6.5, 0.0388, [1.0, 2.25, 2.75])
    """
    from scipy.stats import friedmanchisquare, rankdata

    v = np.asarray(values, dtype=float)
    if v.ndim != 2 or v.shape[1] < 3 or v.shape[0] < 2:
        msg = f"Friedman's test needs values[block, treatment] with >= 2 blocks, >= 3 treatments; got shape {v.shape}"
        raise ValueError(msg)
    ranks = rankdata(v, axis=1).mean(axis=0)
    if np.all(np.ptp(v, axis=1) == 0):
        return FriedmanResult(0.0, 1.0, ranks, v.shape[0])
    res = friedmanchisquare(*v.T)
    return FriedmanResult(float(res.statistic), float(res.pvalue), ranks, v.shape[0])


def friedman_posthoc(result: FriedmanResult, control: int | None = None) -> np.ndarray:
    r"""Post-hoc p-values after :func:`friedman` on the average ranks (Demšar 2006, 3.2.2).

    With :math:`z_{ij} = (R_i - R_j) / \sqrt{k (k + 1) / (6 N)}`:

    - ``control=None``: Nemenyi's test of all pairs, ``p[i, j]`` from the studentized range
      distribution with ``k`` groups and infinite degrees of freedom at :math:`\sqrt2 |z|`
      (:func:`scipy.stats.studentized_range`); a ``(k, k)`` array, diagonal 1.
    - ``control=c``: each treatment against treatment ``c`` by the two-sided normal p-value
      of :math:`z_{ic}`, Holm-corrected over the ``k - 1`` comparisons; a ``(k,)`` array with
      1 at ``c``.

    Examples
    --------
    >>> res = friedman([[1, 2, 3], [1, 3, 2], [1, 2, 3], [1, 2, 3]])
    >>> friedman_posthoc(res, control=2).round(4).tolist()  # z = 1.75/0.7071 for 0 vs 2
    [0.0267, 0.4795, 1.0]
    >>> round(float(friedman_posthoc(res)[0, 2]), 4)  # studentized range at q = 3.5
    0.0356
    """
    from scipy.stats import norm, studentized_range

    r = np.asarray(result.mean_ranks, dtype=float)
    k, n = r.size, result.n_blocks
    scale = np.sqrt(k * (k + 1) / (6.0 * n))
    if control is None:
        q = np.sqrt(2.0) * np.abs(r[:, None] - r[None, :]) / scale
        p = studentized_range.sf(q, k, np.inf)
        p = np.clip(np.where(np.eye(k, dtype=bool), 1.0, p), 0.0, 1.0)
        return p
    if not 0 <= control < k:
        msg = f"control {control!r} is not a treatment index in 0..{k - 1}"
        raise ValueError(msg)
    others = np.array([i for i in range(k) if i != control])
    z = (r[others] - r[control]) / scale
    out = np.ones(k)
    out[others] = holm(2.0 * norm.sf(np.abs(z)))
    return out
