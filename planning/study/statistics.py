"""Statistics of a finished study: success ratios, convergence, final lengths, rank-sum tests, gaps.

All functions take a :class:`~planning.study.StudyResult` and return numpy arrays indexed
``[method, map, ...]`` in study order (``result.methods``, ``result.map_names``).

- *success*: the share of runs whose best path is collision free (the paper's figure);
- *convergence*: the best-so-far score after each evaluation, averaged over the runs (mean)
  or its minimum over the runs (the paper's "lower bound"); infeasible scores are above the
  penalty ``a + b + 1`` (:class:`planning.PathObjective`), so failed runs lift the mean;
- *final lengths*: the best path length of each run (``inf`` when infeasible);
- *rank-sum p-values*: :func:`scipy.stats.ranksums` (Wilcoxon rank-sum, two-sided) between the
  final best scores of two methods on one map (infeasible runs rank last, by their score);
- *gap*: ``length / optimum - 1`` against :func:`planning.optimal_path` (``inf`` if infeasible);
- *intervals*: bootstrap confidence intervals (:func:`scipy.stats.bootstrap`, percentile
  method, seeded) for the success ratios and for the pairwise differences of mean success,
  resampling the runs within each (method, map) group (a stratified bootstrap: the maps are
  the design, the runs the independent replicates);
- *multiple testing*: :func:`holm` adjusts a family of p-values (Holm's step-down method);
  :func:`adjusted_pvalues` applies it to the rank-sum tests per map (the pairs of one map) or
  overall (every pair of every map), and :func:`wins` counts wins under either correction.

Reference for the corrections: S. Holm, "A simple sequentially rejective multiple test
procedure", Scandinavian Journal of Statistics 6 (1979) 65-70. For the bootstrap: B. Efron and
R. J. Tibshirani, "An Introduction to the Bootstrap" (1993), chapter 13 (percentile intervals).
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from catalan.checks import checked_seed

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.study.study import StudyResult

__all__ = [
    "BOOTSTRAP_RESAMPLES",
    "CORRECTIONS",
    "adjusted_pvalues",
    "bootstrap_interval",
    "convergence",
    "final_lengths",
    "final_values",
    "gaps",
    "holm",
    "mean_success_intervals",
    "ranksum_pvalues",
    "success_differences",
    "success_intervals",
    "success_ratios",
    "wins",
]

#: Bootstrap resamples of the report's intervals (their Monte Carlo error is about 0.003 on a
#: success difference of 20 runs per map).
BOOTSTRAP_RESAMPLES = 9999

#: The multiple-testing corrections of :func:`adjusted_pvalues` and :func:`wins`: ``None``
#: (raw p-values), ``"map"`` (Holm over the pairs of each map), ``"overall"`` (Holm over every
#: pair of every map).
CORRECTIONS = (None, "map", "overall")


#: Per result, arrays already computed (a result is immutable): the report asks for the same
#: rank-sum tests and cubes many times.
_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _cached(result: StudyResult, key: Any, compute: Callable[[], np.ndarray]) -> np.ndarray:
    """``compute()`` once per (result, key); a fresh copy every call (callers may write)."""
    try:
        store = _CACHE.setdefault(result, {})
    except TypeError:  # not weak-referenceable: no cache
        return compute()
    if key not in store:
        store[key] = compute()
    return store[key].copy()


def _cube(result: StudyResult, field: str) -> np.ndarray:
    def compute() -> np.ndarray:
        n_h, n_m, runs = len(result.methods), len(result.map_names), result.runs
        out = np.empty((n_h, n_m, runs))
        for i, m in enumerate(result.map_names):
            for j, h in enumerate(result.methods):
                out[j, i] = [getattr(c, field) for c in result.group(m, h)]
        return out

    return _cached(result, ("cube", field), compute)


def success_ratios(result: StudyResult) -> np.ndarray:
    """Share of runs with a collision-free best path, shape ``(methods, maps)``.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map01", "map11"], methods=["sade"], runs=2, budget=60).run()
    >>> success_ratios(res).shape
    (1, 2)
    """
    return _cube(result, "feasible").mean(axis=2)


def final_lengths(result: StudyResult) -> np.ndarray:
    """Best path length per run, shape ``(methods, maps, runs)``; ``inf`` when infeasible.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map07"], methods=["pso"], runs=2, budget=100).run()
    >>> final_lengths(res).round(2).tolist()    # the optimum is 80.32
    [[[83.43, 81.65]]]
    """
    return _cube(result, "length")


def final_values(result: StudyResult) -> np.ndarray:
    """Best objective score per run (length, or the penalised score), ``(methods, maps, runs)``.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map11"], methods=["pso"], runs=2, budget=20).run()
    >>> bool((final_values(res) >= 99).all())   # nothing feasible yet: penalised scores
    True
    """
    return _cube(result, "value")


def gaps(result: StudyResult) -> np.ndarray:
    """``length / optimum - 1`` per run, ``(methods, maps, runs)``; ``inf`` when infeasible.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map07"], methods=["pso"], runs=2, budget=100).run()
    >>> gaps(res).round(3).tolist()  # 3.9 % and 1.7 % above the optimum 80.32
    [[[0.039, 0.017]]]
    """
    return _cube(result, "gap")


def convergence(result: StudyResult) -> tuple[np.ndarray, np.ndarray]:
    """Mean and lower-bound (minimum over runs) convergence, each ``(methods, maps, budget)``.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map02"], methods=["pso", "sade"], runs=3, budget=50).run()
    >>> mean, lower = convergence(res)
    >>> mean.shape, bool((lower <= mean).all())
    ((2, 1, 50), True)
    """
    n_h, n_m, runs = len(result.methods), len(result.map_names), result.runs
    budget = int(result.config["budget"])
    hist = np.empty((n_h, n_m, runs, budget))
    for i, m in enumerate(result.map_names):
        for j, h in enumerate(result.methods):
            for r, c in enumerate(result.group(m, h)):
                hist[j, i, r] = c.history
    return hist.mean(axis=2), hist.min(axis=2)


def ranksum_pvalues(result: StudyResult) -> np.ndarray:
    """Two-sided Wilcoxon rank-sum p-values between methods per map, ``(maps, methods, methods)``.

    Entry ``[k, i, j]`` compares the final best scores of methods ``i`` and ``j`` on map ``k``
    as :func:`scipy.stats.ranksums` does (normal approximation, average ranks for ties, no tie
    correction), vectorised over all pairs of a map; the diagonal is 1. Two samples that are
    equal as multisets, or all equal, give 1.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map03"], methods=["pso", "derand"], runs=4, budget=60).run()
    >>> p = ranksum_pvalues(res)
    >>> p.shape, bool(p[0, 0, 1] == p[0, 1, 0]), float(p[0, 0, 0])
    ((1, 2, 2), True, 1.0)
    """
    return _cached(result, "ranksum", lambda: _ranksum_pvalues(result))


def _ranksum_pvalues(result: StudyResult) -> np.ndarray:
    from scipy.special import ndtr
    from scipy.stats import rankdata

    values = final_values(result)
    n_h, n_m, runs = values.shape
    out = np.ones((n_m, n_h, n_h))
    iu, ju = np.triu_indices(n_h, k=1)
    if iu.size == 0 or runs == 0:
        return out
    for k in range(n_m):
        a, b = values[iu, k], values[ju, k]  # (pairs, runs)
        ranks = rankdata(np.concatenate([a, b], axis=1), axis=1)
        s = ranks[:, :runs].sum(axis=1)
        expected = runs * (2 * runs + 1) / 2.0
        z = (s - expected) / np.sqrt(runs * runs * (2 * runs + 1) / 12.0)
        p = 2.0 * ndtr(-np.abs(z))
        same = (np.all(np.sort(a, axis=1) == np.sort(b, axis=1), axis=1)
                | (np.ptp(np.concatenate([a, b], axis=1), axis=1) == 0))
        p = np.where(same, 1.0, np.minimum(p, 1.0))
        out[k, iu, ju] = p
        out[k, ju, iu] = p
    return out


def holm(pvalues: ArrayLike) -> np.ndarray:
    r"""Holm's step-down adjusted p-values of one family of tests, in the input's shape.

    With the ``m`` p-values sorted, :math:`p_{(1)} \le \dots \le p_{(m)}`, the adjusted
    value of :math:`p_{(k)}` is :math:`\max_{j \le k} \min(1, (m - j + 1) p_{(j)})`;
    rejecting the hypotheses with adjusted p below ``level`` is Holm's procedure, which
    controls the family-wise error rate at ``level`` under any dependence (Holm 1979).
    scipy has :func:`scipy.stats.false_discovery_control` for Benjamini-Hochberg (which
    controls the false discovery rate instead), not Holm.

    Parameters
    ----------
    pvalues : array_like of float
        The p-values of the family (any shape; every entry is one test), each in ``[0, 1]``.

    Returns
    -------
    ndarray of float
        The adjusted p-values, same shape.

    Raises
    ------
    ValueError
        If a p-value is NaN or outside ``[0, 1]``.

    Notes
    -----
    Runtime complexity: O(m log m) (one sort).

    Examples
    --------
    >>> holm([0.01, 0.04, 0.03, 0.005]).round(4).tolist()   # 4*0.005, 3*0.01, 2*0.03, then max
    [0.03, 0.06, 0.06, 0.02]
    """
    p = np.asarray(pvalues, dtype=np.float64)
    flat = p.ravel()
    bad = np.flatnonzero(~((flat >= 0.0) & (flat <= 1.0)))
    if bad.size:
        msg = f"p-values must be in [0, 1]; got {float(flat[bad[0]])!r} at flat index {bad[0]}"
        raise ValueError(msg)
    m = flat.size
    order = np.argsort(flat, kind="stable")
    scaled = np.minimum(1.0, (m - np.arange(m)) * flat[order])
    adjusted = np.empty(m)
    adjusted[order] = np.maximum.accumulate(scaled)
    return adjusted.reshape(p.shape)


def adjusted_pvalues(result: StudyResult, correction: str | None = "map") -> np.ndarray:
    """Rank-sum p-values (:func:`ranksum_pvalues`) adjusted by :func:`holm`, ``(maps, methods, methods)``.

    ``correction="map"`` treats the ``h (h - 1) / 2`` pairs of one map as a family (one
    family per map), ``"overall"`` all pairs of all maps as one family, ``None`` returns the
    raw p-values. The diagonal stays 1.

    Raises
    ------
    ValueError
        For another ``correction``.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map03", "map12"], methods=["pso", "derand", "sade"], runs=4,
    ...             budget=60).run()
    >>> raw, per_map = ranksum_pvalues(res), adjusted_pvalues(res, "map")
    >>> bool((per_map >= raw).all()), bool((adjusted_pvalues(res, "overall") >= per_map).all())
    (True, True)
    """
    if correction not in CORRECTIONS:
        msg = f"unknown correction {correction!r}; choose one of None, 'map', 'overall'"
        raise ValueError(msg)
    p = ranksum_pvalues(result)
    if correction is None:
        return p
    n_h = p.shape[1]
    iu, ju = np.triu_indices(n_h, k=1)
    upper = p[:, iu, ju]  # (maps, pairs)
    if correction == "map":
        adjusted = np.stack([holm(row) for row in upper]) if upper.size else upper
    else:
        adjusted = holm(upper)
    out = np.ones_like(p)
    out[:, iu, ju] = adjusted
    out[:, ju, iu] = adjusted
    return out


def wins(result: StudyResult, level: float = 0.05, correction: str | None = None) -> np.ndarray:
    """``[i, j]``: maps where method ``i`` beats ``j`` (p < level and a lower median score).

    ``correction`` chooses the p-values (:func:`adjusted_pvalues`): ``None`` the raw
    rank-sum p-values (default, the paper's reading), ``"map"`` or ``"overall"`` Holm's.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map03"], methods=["pso", "derand"], runs=4, budget=60).run()
    >>> wins(res).shape, bool((wins(res, correction="overall") <= wins(res)).all())
    ((2, 2), True)
    """
    p = adjusted_pvalues(result, correction)
    med = np.median(final_values(result), axis=2)  # (methods, maps)
    better = med[:, None, :] < med[None, :, :]  # [i, j, map]
    significant = np.moveaxis(p, 0, 2) < level
    return (better & significant).sum(axis=2)


def _bootstrap(samples: Sequence[ArrayLike], statistic: Callable[..., Any], *,
               n_resamples: int, rng: Any) -> tuple[float, np.ndarray | None]:
    """``(statistic, replicates)`` by :func:`scipy.stats.bootstrap`; ``None`` replicates when
    every sample is constant (the bootstrap distribution is then the one point ``statistic``)."""
    from scipy.stats import bootstrap

    arrays = tuple(np.asarray(s, dtype=np.float64) for s in samples)
    value = float(statistic(*arrays, axis=-1))
    if all(a.size == 0 or np.ptp(a) == 0 for a in arrays):
        return value, None
    res = bootstrap(arrays, statistic, n_resamples=n_resamples, method="percentile",
                    vectorized=True, rng=rng)
    return value, np.asarray(res.bootstrap_distribution)


def _percentile_interval(replicates: np.ndarray, confidence: float) -> tuple[float, float]:
    """The percentile interval of bootstrap replicates (as :func:`scipy.stats.bootstrap`)."""
    from scipy.stats import quantile

    tail = (1.0 - confidence) / 2.0
    lo, hi = quantile(replicates, np.array([tail, 1.0 - tail]))
    return float(lo), float(hi)


def _check_confidence(confidence: float) -> float:
    if not (isinstance(confidence, (int, float, np.floating)) and 0.0 < confidence < 1.0):
        msg = f"confidence must be a number in (0, 1); got {confidence!r}"
        raise ValueError(msg)
    return float(confidence)


def bootstrap_interval(
    samples: Sequence[ArrayLike],
    statistic: Callable[..., Any],
    *,
    confidence: float = 0.95,
    n_resamples: int = BOOTSTRAP_RESAMPLES,
    rng: Any = 0,
) -> tuple[float, float]:
    """The percentile bootstrap interval of ``statistic(*samples)``, each sample resampled on its own.

    Equal to ``scipy.stats.bootstrap(samples, statistic, method="percentile",
    vectorized=True, rng=rng, ...).confidence_interval``: unpaired, so every sample is
    resampled independently (a stratified bootstrap when the samples are the strata). When
    every sample is constant the bootstrap distribution is a single point and the interval is
    that point (scipy would warn and return NaN).

    Parameters
    ----------
    samples : sequence of array_like
        The independent samples (1-D each).
    statistic : callable
        ``statistic(*samples, axis=-1)``, vectorised over ``axis`` as scipy requires.
    confidence : float, optional
        The confidence level, default 0.95.
    n_resamples : int, optional
        Bootstrap resamples, default :data:`BOOTSTRAP_RESAMPLES`.
    rng : int, Generator or None, optional
        Passed to :func:`scipy.stats.bootstrap`; default 0 (reproducible).

    Returns
    -------
    (float, float)
        The lower and upper ends.

    Raises
    ------
    ValueError
        For a confidence level outside (0, 1).

    Examples
    --------
    >>> x = np.array([0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0])
    >>> lo, hi = bootstrap_interval([x], np.mean, n_resamples=2000)
    >>> bool(lo < x.mean() < hi), bootstrap_interval([np.ones(5)], np.mean)
    (True, (1.0, 1.0))
    """
    confidence = _check_confidence(confidence)
    value, reps = _bootstrap(samples, statistic, n_resamples=n_resamples, rng=rng)
    return (value, value) if reps is None else _percentile_interval(reps, confidence)


def _mean_of_means(*samples: np.ndarray, axis: int = -1) -> Any:
    return sum(s.mean(axis=axis) for s in samples) / len(samples)


def _outcomes(result: StudyResult) -> np.ndarray:
    """Success (1.0) or failure (0.0) per run, ``(methods, maps, runs)``."""
    return _cube(result, "feasible")


def success_intervals(result: StudyResult, *, confidence: float = 0.95,
                      n_resamples: int = BOOTSTRAP_RESAMPLES, rng: Any = 0) -> np.ndarray:
    """Bootstrap intervals of the success ratio per method and map, ``(methods, maps, 2)``.

    Each (method, map) group's runs are resampled (:func:`bootstrap_interval`, seed ``rng``).
    A group of all successes or all failures gives the degenerate interval ``[1, 1]`` or
    ``[0, 0]``: the bootstrap cannot see beyond its sample (20 successes in 20 runs are still
    compatible with a true ratio of 0.85 or so).

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map12"], methods=["sade"], runs=6, budget=200).run()
    >>> lo, hi = success_intervals(res, n_resamples=999)[0, 0]
    >>> bool(lo <= success_ratios(res)[0, 0] <= hi)
    True
    """
    x = _outcomes(result)
    out = np.empty((*x.shape[:2], 2))
    for j in range(x.shape[0]):
        for i in range(x.shape[1]):
            out[j, i] = bootstrap_interval([x[j, i]], np.mean, confidence=confidence,
                                           n_resamples=n_resamples, rng=rng)
    return out


def _mean_success_replicates(result: StudyResult, n_resamples: int, rng: Any
                             ) -> tuple[np.ndarray, np.ndarray]:
    """Each method's mean success and its stratified bootstrap replicates ``(methods, B)``.

    Method ``j`` is resampled with the ``j``-th child of ``SeedSequence(rng)``, so the
    replicates of two methods are independent, as their runs are.
    """
    if isinstance(rng, (int, np.integer)):  # a reproducible seed: compute once per result
        both = _cached(result, ("replicates", int(n_resamples), int(rng)),
                       lambda: np.column_stack(_compute_replicates(result, n_resamples, rng)))
        return both[:, 0], both[:, 1:]
    return _compute_replicates(result, n_resamples, rng)


def _compute_replicates(result: StudyResult, n_resamples: int, rng: Any
                        ) -> tuple[np.ndarray, np.ndarray]:
    x = _outcomes(result)
    n_h = x.shape[0]
    seeds = checked_seed(rng).spawn(n_h)
    means = np.empty(n_h)
    reps = np.empty((n_h, int(n_resamples)))
    for j in range(n_h):
        means[j], rep = _bootstrap(list(x[j]), _mean_of_means, n_resamples=n_resamples,
                                   rng=np.random.default_rng(seeds[j]))
        reps[j] = means[j] if rep is None else rep
    return means, reps


def mean_success_intervals(result: StudyResult, *, confidence: float = 0.95,
                           n_resamples: int = BOOTSTRAP_RESAMPLES, rng: Any = 0) -> np.ndarray:
    """Bootstrap intervals of each method's mean success over the maps, ``(methods, 2)``.

    The statistic is the mean over maps of the per-map success ratio; the runs are resampled
    within each map (stratified, :func:`scipy.stats.bootstrap` with one sample per map).

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map11", "map12"], methods=["pso"], runs=4, budget=100).run()
    >>> mean_success_intervals(res, n_resamples=999).shape
    (1, 2)
    """
    confidence = _check_confidence(confidence)
    _, reps = _mean_success_replicates(result, n_resamples, rng)
    return np.array([_percentile_interval(r, confidence) for r in reps]).reshape(-1, 2)


def success_differences(result: StudyResult, *, confidence: float = 0.95,
                        n_resamples: int = BOOTSTRAP_RESAMPLES, rng: Any = 0
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Pairwise differences of mean success with percentile bootstrap intervals.

    Returns ``(diff, ci)``: ``diff[i, j]`` is method ``i``'s mean success (over maps) minus
    method ``j``'s, ``ci[i, j]`` its interval (shape ``(methods, methods, 2)``; the
    diagonal is 0). An ordering "``i`` ahead of ``j``" *survives* when ``ci[i, j, 0] > 0``.

    Notes
    -----
    The runs of two methods are independent (own seeds), so resampling both within each map
    independently is the bootstrap of the difference; its replicates are the differences of
    the two methods' own stratified replicates (:func:`mean_success_intervals`, one
    :func:`scipy.stats.bootstrap` call per method, independent seeds), which costs ``h``
    bootstrap calls instead of ``h (h - 1) / 2``.

    Examples
    --------
    >>> from planning.study import Study
    >>> res = Study(maps=["map03", "map12"], methods=["pso", "sade"], runs=4, budget=100).run()
    >>> diff, ci = success_differences(res, n_resamples=999)
    >>> bool(diff[0, 1] == -diff[1, 0]), bool(ci[0, 1, 0] <= diff[0, 1] <= ci[0, 1, 1])
    (True, True)
    """
    confidence = _check_confidence(confidence)
    means, reps = _mean_success_replicates(result, n_resamples, rng)
    n_h = means.size
    diff = means[:, None] - means[None, :]
    ci = np.zeros((n_h, n_h, 2))
    for i in range(n_h):
        for j in range(i + 1, n_h):
            d = reps[i] - reps[j]
            lo, hi = (float(d[0]), float(d[0])) if np.ptp(d) == 0 else \
                _percentile_interval(d, confidence)
            ci[i, j] = lo, hi
            ci[j, i] = -hi, -lo
    return diff, ci
