"""The decisive-comparison tests against scipy, hand-worked examples and independent oracles."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, stats

from planning.study.inference import (
    a12,
    a12_rows,
    clopper_pearson,
    friedman,
    friedman_posthoc,
    paired_test,
    unpaired_test,
    unpaired_tests,
)


def test_a12_by_counting_pairs():
    rng = np.random.default_rng(1)
    for _ in range(20):
        x = rng.integers(0, 6, size=int(rng.integers(1, 12)))
        y = rng.integers(0, 6, size=int(rng.integers(1, 12)))
        greater = sum(int(a > b) for a in x for b in y)
        ties = sum(int(a == b) for a in x for b in y)
        assert a12(x, y) == pytest.approx((greater + ties / 2) / (x.size * y.size))
        assert a12(x, y) + a12(y, x) == pytest.approx(1.0)


def test_mann_whitney_tie_corrected_by_hand():
    x, y = [1, 1, 1, 2, 2, 9], [3, 3, 4, 4, 5, 5]
    # ranks: 1,1,1 -> 2; 2,2 -> 4.5; 9 -> 12: R = 27, U = 27 - 21 = 6, mean 18;
    # var = nm/12 (N + 1 - sum(t^3 - t) / (N (N - 1))) with ties 3, 2, 2, 2, 2
    var = 36 / 12 * (13 - (24 + 6 + 6 + 6 + 6) / 132)
    z = (abs(6 - 18) - 0.5) / math.sqrt(var)
    assert unpaired_test(x, y) == pytest.approx(math.erfc(z / math.sqrt(2)), rel=1e-12)


def test_mann_whitney_differs_from_the_uncorrected_ranksum_when_ties_abound():
    x, y = [1] * 12 + [2] * 8, [1] * 6 + [2] * 14
    uncorrected = stats.ranksums(x, y).pvalue
    assert unpaired_test(x, y) < uncorrected  # the tie correction shrinks the variance


def test_signed_rank_exact_by_hand_and_zero_handling():
    x = np.arange(1.0, 7.0)
    assert paired_test(x, 2 * x) == pytest.approx(2 / 2**6)
    assert paired_test(x, x) == 1.0
    rng = np.random.default_rng(2)
    a, b = rng.random(20), rng.random(20)
    b[:3] = a[:3]  # zero differences: Pratt's method, as scipy computes it
    assert paired_test(a, b) == pytest.approx(stats.wilcoxon(a, b, zero_method="pratt").pvalue)


def test_clopper_pearson_against_beta_quantiles():
    for k, n in [(0, 20), (7, 20), (20, 20), (3, 5)]:
        lo, hi = clopper_pearson(k, n)
        exp_lo = 0.0 if k == 0 else stats.beta.ppf(0.025, k, n - k + 1)
        exp_hi = 1.0 if k == n else stats.beta.ppf(0.975, k + 1, n - k)
        assert (lo, hi) == pytest.approx((exp_lo, exp_hi), abs=1e-9)
    with pytest.raises(ValueError, match="21 of 20"):
        clopper_pearson(21, 20)


def test_friedman_by_hand():
    values = [[1, 2, 3], [1, 3, 2], [1, 2, 3], [1, 2, 3]]
    res = friedman(values)
    ranks = np.array([4, 9, 11]) / 4  # rank sums 4, 9, 11
    n, k = 4, 3
    chi2 = 12 / (n * k * (k + 1)) * sum((4 * r) ** 2 for r in ranks) - 3 * n * (k + 1)
    assert res.statistic == pytest.approx(chi2)
    assert res.pvalue == pytest.approx(stats.chi2.sf(chi2, k - 1))
    assert res.mean_ranks.tolist() == ranks.tolist()


def _range_sf(q: float, k: int) -> float:
    """P(range of k iid standard normals > q), by numerical integration (independent oracle)."""
    def f(x):
        return k * stats.norm.pdf(x) * (stats.norm.cdf(x) - stats.norm.cdf(x - q)) ** (k - 1)
    return 1.0 - integrate.quad(f, -12, 12, limit=200)[0]


def test_nemenyi_against_the_range_distribution_and_control_with_holm():
    res = friedman([[1, 2, 3], [1, 3, 2], [1, 2, 3], [1, 2, 3], [2, 1, 3]])
    p = friedman_posthoc(res)
    scale = math.sqrt(3 * 4 / (6 * 5))
    for i, j in [(0, 1), (0, 2), (1, 2)]:
        q = math.sqrt(2) * abs(res.mean_ranks[i] - res.mean_ranks[j]) / scale
        assert p[i, j] == pytest.approx(_range_sf(q, 3), abs=1e-6)
    control = friedman_posthoc(res, control=2)
    raw = [math.erfc(abs(res.mean_ranks[i] - res.mean_ranks[2]) / scale / math.sqrt(2))
           for i in (0, 1)]
    lo, hi = sorted(raw)
    expected = {raw.index(lo): min(1, 2 * lo), raw.index(hi): max(min(1, 2 * lo), hi)}
    assert control[:2].tolist() == pytest.approx([expected[0], expected[1]])
    assert control[2] == 1.0


@pytest.mark.parametrize(("n", "m"), [(20, 20), (9, 12), (6, 6), (20, 5)])
def test_row_wise_tests_equal_the_pairwise_ones_bit_for_bit(n, m):
    rng = np.random.default_rng(n * 100 + m)
    x = rng.integers(0, 5, size=(30, n)).astype(float)  # many ties, as a study's scores
    y = rng.integers(0, 5, size=(30, m)).astype(float)
    x[0], y[0] = 2.0, 2.0  # all equal: p = 1
    x[1] = rng.random(n)  # no ties in this row
    y[1] = rng.random(m) + 0.5
    p = unpaired_tests(x, y)
    e = a12_rows(y, x)
    for i in range(30):
        assert p[i] == unpaired_test(x[i], y[i])
        assert e[i] == a12(y[i], x[i])
        assert e[i] == pytest.approx(np.mean([(b > a) + 0.5 * (b == a) for b in y[i]
                                              for a in x[i]]))
    assert p[0] == 1.0
    with pytest.raises(ValueError, match="same number of rows"):
        unpaired_tests(x, y[:3])
    with pytest.raises(ValueError, match="non-empty"):
        a12_rows(x, y[:, :0])
