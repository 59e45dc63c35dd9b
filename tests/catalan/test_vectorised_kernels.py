"""The compiled kernels of the packed-word distributions (issue 22: every statistic at n = 16).

Three checks: each kernel's decoder is a bijection from the Dyck words onto the family (the
decoded objects are exactly the family's, n <= 8); where a kernel reads the family's own word,
its value on every word equals the statistic on the object the word encodes; and no registered
statistic is left to object-at-a-time enumeration at n = 16. ``test_vectorised.py`` compares
every distribution with its definition for n <= 9.
"""

import pytest

import catalan
from catalan.orders.arrays import enumerate_array
from catalan.statistics import distribution_method, joint_distribution
from catalan.statistics._kernels import decode_partitions, decode_permutations
from catalan.statistics.vectorised import PERMUTATION_CLASSES, VECTORISED


@pytest.mark.parametrize("family", sorted(PERMUTATION_CLASSES))
def test_permutation_decoder_is_onto_the_class(family):
    for n in range(9):
        words = enumerate_array("dyck_path", n)
        got = [tuple(int(v) for v in row) for row in decode_permutations(words, n, PERMUTATION_CLASSES[family])]
        want = {x.values for x in catalan.iterate(family, n)}
        assert len(got) == len(set(got)) == len(want), n
        assert set(got) == want, n


@pytest.mark.parametrize(("family", "fifo"), [("noncrossing_partition", 0), ("nonnesting_partition", 1)])
def test_partition_decoder_is_onto_the_family(family, fifo):
    for n in range(9):
        labels = decode_partitions(enumerate_array("dyck_path", n), n, fifo)
        got = set()
        for row in labels.tolist():
            blocks: dict[int, list[int]] = {}
            for i, b in enumerate(row, start=1):
                blocks.setdefault(b, []).append(i)
            got.add(tuple(sorted(tuple(b) for b in blocks.values())))
        want = {tuple(sorted(tuple(b) for b in x.blocks)) for x in catalan.iterate(family, n)}
        assert len(got) == labels.shape[0] == len(want), n
        assert got == want, n


OWN_WORD = ("binary_tree", "triangulation", "ordered_forest", "area_sequence", "young_tableau",
            "avoiding_312_permutation")


@pytest.mark.parametrize("key", sorted(k for k in VECTORISED if k[0] in OWN_WORD))
def test_kernel_value_of_each_word(key):
    fam, name = key
    f = catalan.statistic(fam, name).func
    for n in range(8):
        got = VECTORISED[key](enumerate_array(fam, n), n).tolist()
        assert got == [f(x) for x in catalan.iterate(fam, n)], n


def test_no_statistic_is_left_to_object_enumeration_at_16():
    slow = [f"{fam}.{name}" for fam, table in catalan.STATISTICS.items() for name in table
            if distribution_method(fam, name, 16).startswith("enumeration")]
    assert slow == []


def test_hook_products_past_a_bincount():
    # the values reach 10! = 3,628,800 > 2^20: the tally takes numpy.unique; the 2^9 paths of
    # 10 nodes are the trees with both the largest hook product and path length 0 + ... + 9
    dist = catalan.distribution("binary_tree", "hook_product", 10)
    assert max(dist) == 3628800 and dist[3628800] == 512
    assert sum(dist.values()) == catalan.catalan_number(10)
    joint = joint_distribution("binary_tree", ["hook_product", "path_length"], 10)
    assert {k: v for k, v in joint.items() if k[1] == 45} == {(3628800, 45): 512}
