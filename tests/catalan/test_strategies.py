import subprocess
import sys

import pytest
from hypothesis import given

import catalan
from catalan import strategies as cs


@pytest.mark.parametrize("name", sorted(catalan.FAMILIES))
def test_strategies_build_valid_objects_in_range(name):
    @given(cs.for_family(name, min_size=2, max_size=40))
    def check(obj):
        assert type(obj) is catalan.FAMILIES[name]
        assert 2 <= obj.size <= 40
        assert type(obj).parse(str(obj)) == obj  # parse validates from scratch

    check()


def test_named_strategies_exist_for_the_first_families():
    from hypothesis import Phase, find, settings

    first = settings(phases=[Phase.generate])  # no shrinking (the next test shrinks): 6 s -> 0.1 s
    for func, cls in [(cs.dyck_paths, catalan.DyckPath), (cs.parentheses, catalan.Parentheses),
                      (cs.lattice_paths, catalan.LatticePath),
                      (cs.ordered_trees, catalan.OrderedTree),
                      (cs.binary_trees, catalan.BinaryTree),
                      (cs.triangulations, catalan.Triangulation),
                      (cs.lukasiewicz_words, catalan.LukasiewiczWord)]:
        assert type(find(func(max_size=5), lambda _: True, settings=first)) is cls


def test_strategies_shrink_to_the_smallest_object():
    from hypothesis import find

    assert find(cs.binary_trees(), lambda t: t.size >= 4).size == 4
    assert find(cs.dyck_paths(), lambda p: True).size == 0


def test_dyck_words_bounds_checked():
    with pytest.raises(ValueError, match="min_size=5, max_size=2"):
        cs.dyck_words(5, 2)


def test_import_without_hypothesis_names_the_extra():
    code = ("import sys; sys.modules['hypothesis'] = None\n"
            "try:\n    import catalan.strategies\nexcept ImportError as e:\n    print(e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout
    assert "test extra" in out and "catalan-paths[test]" in out
