"""Statistics against direct computations from the cells; the report and its figures."""

import math

import numpy as np
import pytest
from scipy.stats import ranksums

from planning import optimal_path
from planning.study import Study, success_table, summary_table, write_report
from planning.study import statistics as st
from planning.study.figures import FIGURES, convergence_figure


@pytest.fixture(scope="module")
def result():
    return Study(maps=["map11", "map03"], methods=["sade", "pso", "debest"], runs=4,
                 budget=60).run()


def test_success_lengths_gaps(result):
    ratios, lengths, g = st.success_ratios(result), st.final_lengths(result), st.gaps(result)
    for i, m in enumerate(result.map_names):
        opt = optimal_path(result.maps[m]).length
        for j, h in enumerate(result.methods):
            cells = result.group(m, h)
            assert ratios[j, i] == sum(c.feasible for c in cells) / 4
            for r, c in enumerate(cells):
                assert c.optimum == pytest.approx(opt)
                if c.feasible:
                    assert lengths[j, i, r] == c.length == c.value
                    assert g[j, i, r] == pytest.approx(c.length / opt - 1) and g[j, i, r] >= 0
                else:
                    assert lengths[j, i, r] == math.inf == g[j, i, r]


def test_convergence_is_mean_and_min_of_histories(result):
    mean, lower = st.convergence(result)
    cells = result.group("map03", "pso")
    stack = np.stack([c.history for c in cells])
    i, j = result.map_names.index("map03"), result.methods.index("pso")
    assert np.array_equal(mean[j, i], stack.mean(axis=0))
    assert np.array_equal(lower[j, i], stack.min(axis=0))
    assert np.all(np.diff(lower, axis=2) <= 0)


def test_ranksum_pvalues_and_wins(result):
    p = st.ranksum_pvalues(result)
    values = st.final_values(result)
    assert p.shape == (2, 3, 3)
    assert np.allclose(p, np.swapaxes(p, 1, 2)) and np.all(p[:, [0, 1, 2], [0, 1, 2]] == 1)
    a, b = values[0, 1], values[2, 1]
    expected = 1.0 if np.ptp(np.concatenate([a, b])) == 0 else ranksums(a, b).pvalue
    assert p[1, 0, 2] == pytest.approx(expected)
    w = st.wins(result, level=1.01)  # every lower median counts
    med = np.median(values, axis=2)
    assert w[0, 1] == int(np.sum(med[0] < med[1]))
    assert np.all(np.diag(w) == 0)


def test_report_and_figures(result, tmp_path):
    path = write_report(result, tmp_path, formats=("png", "svg"), dpi=40)
    text = path.read_text()
    for name in FIGURES:
        assert (tmp_path / "figures" / f"{name}.png").stat().st_size > 1000
        assert (tmp_path / "figures" / f"{name}.svg").read_text().lstrip().startswith("<?xml")
        assert f"figures/{name}.png" in text
    assert success_table(result) in text and summary_table(result) in text
    assert "| sade |" in success_table(result)
    with pytest.raises(ValueError, match="no folder"):
        write_report(result)
    with pytest.raises(ValueError, match="unknown kind"):
        convergence_figure(result, "median")


# -- multiple testing and bootstrap intervals ------------------------------------------------

@pytest.mark.parametrize(("pvalues", "expected"), [
    # m = 4: sorted 0.005, 0.01, 0.03, 0.04 -> 4 * 0.005, 3 * 0.01, 2 * 0.03, max(0.06, 0.04)
    ([0.01, 0.04, 0.03, 0.005], [0.03, 0.06, 0.06, 0.02]),
    # capped at 1, and monotone in the sorted order
    ([0.5, 0.2, 0.01], [0.5, 0.4, 0.03]),
    ([0.9, 0.8], [1.0, 1.0]),  # 2 * 0.8 capped at 1, then max(1, 0.9)
    # ties keep equal adjusted values
    ([0.02, 0.02, 0.5], [0.06, 0.06, 0.5]),
    ([0.3], [0.3]),
])
def test_holm_hand_worked(pvalues, expected):
    assert st.holm(pvalues).tolist() == pytest.approx(expected)


def test_holm_is_the_step_down_procedure():
    rng = np.random.default_rng(4)
    for _ in range(200):
        p = rng.random(rng.integers(1, 12)) ** 3
        level = 0.05
        adjusted = st.holm(p)
        # the procedure: reject the k smallest while p_(k) <= level / (m - k + 1)
        order = np.argsort(p)
        reject = np.zeros(p.size, dtype=bool)
        for k, i in enumerate(order):
            if p[i] > level / (p.size - k):
                break
            reject[i] = True
        assert np.array_equal(adjusted <= level, reject)
        assert np.all(adjusted >= p) and np.all(adjusted <= 1)
    assert st.holm(np.ones((2, 3))).shape == (2, 3)
    with pytest.raises(ValueError, match="flat index 1"):
        st.holm([0.1, 1.5])
    with pytest.raises(ValueError, match="in \\[0, 1\\]"):
        st.holm([np.nan])


def test_adjusted_pvalues(result):
    raw = st.ranksum_pvalues(result)
    iu = np.triu_indices(3, k=1)
    per_map = st.adjusted_pvalues(result, "map")
    for k in range(2):
        assert per_map[k][iu].tolist() == pytest.approx(st.holm(raw[k][iu]).tolist())
    overall = st.adjusted_pvalues(result, "overall")
    flat = st.holm(np.concatenate([raw[0][iu], raw[1][iu]]))
    assert np.concatenate([overall[0][iu], overall[1][iu]]).tolist() == pytest.approx(
        flat.tolist())
    assert np.array_equal(st.adjusted_pvalues(result, None), raw)
    assert np.allclose(overall, np.swapaxes(overall, 1, 2))
    with pytest.raises(ValueError, match="unknown correction"):
        st.adjusted_pvalues(result, "bonferroni")
    assert np.all(st.wins(result, correction="overall") <= st.wins(result, correction="map"))
    assert np.all(st.wins(result, correction="map") <= st.wins(result))


def test_bootstrap_interval_matches_scipy():
    from scipy.stats import bootstrap

    rng = np.random.default_rng(1)
    x = (rng.random(20) < 0.7).astype(float)
    y = (rng.random(20) < 0.4).astype(float)
    ours = st.bootstrap_interval([x], np.mean, n_resamples=999, rng=3)
    ref = bootstrap((x,), np.mean, n_resamples=999, method="percentile", rng=3)
    assert ours == pytest.approx((ref.confidence_interval.low, ref.confidence_interval.high))

    def diff(a, b, axis=-1):
        return a.mean(axis=axis) - b.mean(axis=axis)

    ours = st.bootstrap_interval([x, y], diff, n_resamples=999, rng=5)
    ref = bootstrap((x, y), diff, n_resamples=999, method="percentile", rng=5)
    assert ours == pytest.approx((ref.confidence_interval.low, ref.confidence_interval.high))
    assert st.bootstrap_interval([np.zeros(4), np.zeros(3)], diff) == (0.0, 0.0)
    with pytest.raises(ValueError, match="confidence"):
        st.bootstrap_interval([x], np.mean, confidence=95)


def test_success_intervals_and_differences():
    res = Study(maps=["map12", "map13"], methods=["sade", "pso", "derand"], runs=6,
                budget=150).run()
    x = np.array([[[c.feasible for c in res.group(m, h)] for m in res.map_names]
                  for h in res.methods], dtype=float)
    ci = st.success_intervals(res, n_resamples=999)
    assert ci.shape == (3, 2, 2)
    assert np.all(ci[..., 0] <= x.mean(axis=2)) and np.all(x.mean(axis=2) <= ci[..., 1])
    constant = np.ptp(x, axis=2) == 0
    assert np.array_equal(ci[..., 0][constant], x.mean(axis=2)[constant])
    diff, dci = st.success_differences(res, n_resamples=999, rng=2)
    means = x.mean(axis=(1, 2))
    assert diff == pytest.approx(means[:, None] - means[None, :])
    assert np.allclose(dci[0, 1], -dci[1, 0][::-1]) and np.all(dci[[0, 1, 2], [0, 1, 2]] == 0)
    # the interval of the difference is the percentile interval of the differences of the
    # methods' own stratified replicates (independent seeds): check against scipy directly
    from scipy.stats import bootstrap, quantile

    seeds = np.random.SeedSequence(2).spawn(3)
    reps = [bootstrap(tuple(x[j]), st._mean_of_means, n_resamples=999, method="percentile",
                      rng=np.random.default_rng(seeds[j])).bootstrap_distribution
            for j in range(3)]
    lo, hi = quantile(reps[0] - reps[2], np.array([0.025, 0.975]))
    assert dci[0, 2].tolist() == pytest.approx([lo, hi])
    mci = st.mean_success_intervals(res, n_resamples=999, rng=2)
    assert mci[1].tolist() == pytest.approx(quantile(reps[1], np.array([0.025, 0.975])).tolist())


def test_report_contains_intervals(result, tmp_path):
    path = write_report(result, tmp_path, dpi=30, n_resamples=499, workers=2)
    text = path.read_text()
    ci = st.mean_success_intervals(result, n_resamples=499)
    assert "## Uncertainty" in text and "Holm per map" in text and "Holm overall" in text
    assert f"[{ci[0, 0]:.3f}, {ci[0, 1]:.3f}]" in text
    assert "ahead of" in text and ("survives" in text or "within noise" in text)
    for name in FIGURES:
        assert (tmp_path / "figures" / f"{name}.png").stat().st_size > 1000
        assert not (tmp_path / "figures" / f"{name}.svg").exists()
