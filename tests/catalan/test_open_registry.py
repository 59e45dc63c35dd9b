"""A family registered by the user reaches every generic code path, with no special case.

The toy family ``ab_word`` of ``conftest.py`` is registered (with a bijection to Dyck paths) for
each test by the ``toy_family`` fixture and removed afterwards.
"""

import io
from itertools import pairwise

import matplotlib.pyplot as plt
import numpy as np
import pytest
from hypothesis import find, given, settings

import catalan
from catalan.strategies import families, for_family

TOY = "ab_word"


def test_iterate_in_every_order(toy_family):
    assert TOY in catalan.FAMILIES and catalan.family_class(TOY) is toy_family
    for n in range(7):
        lex = list(catalan.iterate(TOY, n))
        assert len(lex) == catalan.count(TOY, n) == catalan.catalan_number(n)
        assert all(a < b for a, b in pairwise(lex))
        assert [catalan.parse(TOY, str(w)) for w in lex] == lex
        assert list(catalan.iterate(TOY, n, start=1, stop=-1)) == lex[1:-1]
        gray = list(catalan.iterate(TOY, n, order="gray"))
        assert sorted(gray) == lex
    assert [str(w) for w in catalan.iterate(TOY, 2)] == ["aabb", "abab"]


def test_rank_unrank_and_sample(toy_family):
    words = list(catalan.iterate(TOY, 5))
    assert [catalan.rank(w) for w in words] == list(range(len(words)))
    assert [catalan.unrank(TOY, 5, i) for i in range(len(words))] == words
    packed = catalan.rank_array(TOY, 5, [sum(b << (9 - i) for i, b in enumerate(w._dyck_word()))
                                         for w in words])
    assert packed.tolist() == list(range(len(words)))
    drawn = catalan.sample(TOY, 12, rng=3, size=4)
    assert all(type(w) is toy_family and w.size == 12 for w in drawn)
    assert drawn == catalan.sample(TOY, 12, rng=3, size=4)


def test_bijections_convert_and_verify(toy_family):
    w = toy_family("aabbab")
    tree = catalan.convert(w, "binary_tree")
    assert catalan.convert(tree, TOY) == w
    assert catalan.route(TOY, "binary_tree")[0] == ("ab_letters", TOY, "dyck_path")
    report = catalan.verify(6)
    assert report.ok and "ab_letters" in {check.name for check in report.checks}


def test_strategies(toy_family):
    @settings(max_examples=30)
    @given(for_family(TOY, max_size=40))
    def check(word):
        assert type(word) is toy_family and catalan.parse(TOY, str(word)) == word

    check()
    assert find(families(), lambda name: name == TOY) == TOY
    assert find(for_family(TOY), lambda w: w.size >= 3).size == 3


def test_drawing(toy_family):
    fig, ax = plt.subplots()
    try:
        assert catalan.draw(toy_family("aababb"), ax=ax) is ax
        assert ax.get_title() == "aababb"
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=60)
        buf.seek(0)
        image = plt.imread(buf)
        assert float(np.ptp(image[..., :3])) > 0.2
    finally:
        plt.close(fig)


def test_unregister_refuses_a_family_still_used(toy_family):
    with pytest.raises(ValueError, match="still used by the bijection"):
        catalan.unregister_family(TOY)


def test_registration_is_undone_after_each_test():
    """Runs after the tests above: none of their registrations is left behind."""
    assert TOY not in catalan.FAMILIES and "ab_letters" not in catalan.BIJECTIONS
    assert TOY not in catalan.bijection_graph()
