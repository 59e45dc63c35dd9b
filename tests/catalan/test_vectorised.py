"""The vectorised distributions (issue 22 item 2) equal the statistics' definitions."""

from collections import Counter

import pytest

import catalan
from catalan.statistics import DistributionTooCostly, distribution_method, joint_distribution
from catalan.statistics.vectorised import VECTORISED, vectorised_distribution


@pytest.mark.parametrize("key", sorted(VECTORISED))
def test_vectorised_equals_the_definition(key):
    fam, name = key
    f = catalan.statistic(fam, name).func
    for n in range(10):
        want = Counter((f(x),) for x in catalan.iterate(fam, n))
        assert vectorised_distribution(fam, [name], n) == dict(sorted(want.items())), n


def test_joint_vectorised_and_method():
    f, g = (catalan.statistic("dyck_path", s).func for s in ("tunnels", "pyramid_weight"))
    want = Counter((f(p), g(p)) for p in catalan.iterate("dyck_path", 7))
    assert joint_distribution("dyck_path", ["tunnels", "pyramid_weight"], 7) == dict(sorted(want.items()))
    assert distribution_method("dyck_path", "tunnels", 16) == (
        "vectorised enumeration of C_16 = 35,357,670 packed words")
    assert catalan.distribution("dyck_path", "tunnels", 12) == dict(sorted(
        Counter(map(f, catalan.iterate("dyck_path", 12))).items()))


def test_vectorised_limits():
    with pytest.raises(DistributionTooCostly, match="vectorised path's limit"):
        catalan.distribution("dyck_path", "tunnels", 25)
    old = catalan.set_memory_limit(10**6)
    try:
        with pytest.raises(catalan.TooLarge, match="vectorised enumeration at n = 12"):
            catalan.distribution("dyck_path", "tunnels", 12)
    finally:
        catalan.set_memory_limit(old)
