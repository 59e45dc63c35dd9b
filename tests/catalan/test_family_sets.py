"""Families as objects (catalan.family, catalan.BinaryTrees) and objects that know their graph.

Exhaustive on small sizes for every registered family, the toy family of conftest.py included
(so families registered later get the same), against the facade functions as the oracle.
"""

import pickle

import pytest

import catalan
from catalan import Family, family
from catalan.family_sets import collection_names, family_collection_name


def _all_families():
    return list(catalan.FAMILIES)


@pytest.mark.parametrize("name", _all_families())
def test_sized_collection_matches_the_facade(name):
    for n in range(6):
        coll = family(name, n)
        objs = list(catalan.iterate(name, n))
        assert len(coll) == coll.cardinality() == catalan.count(name, n) == len(objs)
        assert list(coll) == objs == coll.list()
        assert [coll[k] for k in range(len(objs))] == objs
        assert [coll[-k - 1] for k in range(len(objs))] == objs[::-1]
        assert [coll.index(o) for o in objs] == list(range(len(objs)))
        assert [coll.rank(o) for o in objs] == list(range(len(objs)))
        assert coll.unrank(len(objs) - 1) == objs[-1]
        assert coll.first() == objs[0] and coll.last() == objs[-1]
        assert all(o in coll for o in objs)
        for sl in (slice(None), slice(1, -1), slice(2, None, 3), slice(None, 2), slice(5, 1)):
            assert coll[sl] == objs[sl]
        drawn = coll.random(rng=5)
        assert drawn in coll and drawn == coll.random_element(rng=5)
        assert coll == family(name)(n) and hash(coll) == hash(family(name)(n))
        assert pickle.loads(pickle.dumps(coll)) == coll
    assert family(name, 3)[0] not in family(name, 4)
    assert "size 3: 5 objects" in repr(family(name, 3))


def test_sage_style_names_cover_every_family(toy_family):
    names = collection_names()
    assert set(catalan.FAMILIES) <= set(names.values())
    for cls in catalan.FAMILIES.values():
        coll = getattr(catalan, family_collection_name(cls))
        assert isinstance(coll, Family) and coll.object_class is cls
        assert family_collection_name(cls) in dir(catalan)
    assert catalan.BinaryTrees(4)[7] == catalan.unrank("binary_tree", 4, 7)
    assert catalan.DyckWords is not None and catalan.DyckWords == catalan.DyckPaths
    assert catalan.YoungTableaux.name == "young_tableau"
    from catalan import BinaryTrees  # from-import goes through the module's __getattr__

    assert BinaryTrees(3).cardinality() == 5
    with pytest.raises(AttributeError, match="no attribute 'BinaryTreez'"):
        catalan.BinaryTreez  # noqa: B018


def test_whole_family():
    trees = catalan.family("binary_tree")
    assert repr(trees) == "BinaryTrees: the family 'binary_tree'"
    first = [t for _, t in zip(range(1 + 1 + 2 + 5), trees)]
    assert [t.size for t in first] == [0, 1, 2, 2, 3, 3, 3, 3, 3]
    assert catalan.BinaryTree.parse("[.,.]") in trees and catalan.DyckPath() not in trees
    assert trees.parse("[.,.]").size == 1


def test_huge_sizes_are_not_enumerated():
    coll = catalan.DyckPaths(300)
    big = coll.cardinality()
    assert big > 2**200 and "about" in repr(coll)
    with pytest.raises(OverflowError, match=r"cardinality\(\)"):
        len(coll)
    obj = coll[10**100]
    assert coll.index(obj) == 10**100 and coll[-1] == coll.last()
    assert [coll.index(o) for o in coll[big - 3:]] == [big - 3, big - 2, big - 1]


def test_bad_indices_and_members():
    coll = catalan.BinaryTrees(3)
    with pytest.raises(IndexError, match="valid indices are 0 to 4"):
        coll[5]
    with pytest.raises(TypeError, match="indexed by rank"):
        coll["x"]
    with pytest.raises(ValueError, match="is not one of the binary trees of size 3"):
        coll.index(catalan.BinaryTrees(2)[0])
    assert "x" not in coll and catalan.DyckPaths(3)[0] not in coll
    with pytest.raises(catalan.UnknownFamily):
        family("tree")
    with pytest.raises(ValueError, match="n"):
        family("binary_tree", -1)


# -- objects that know their graph -----------------------------------------------------------

@pytest.mark.parametrize("name", _all_families())
def test_to_methods_match_convert(name):
    obj = catalan.unrank(name, 4, 9)
    for target in catalan.FAMILIES:
        if target == name:
            continue
        expected = catalan.convert(obj, target)
        assert obj.to(target) == expected
        assert getattr(obj, f"to_{target}")() == expected
        assert f"to_{target}" in dir(obj)
    assert f"to_{name}" not in dir(obj)


@pytest.mark.parametrize("name", _all_families())
def test_statistic_methods_match_the_registry(name):
    stats = catalan.STATISTICS.get(name, {})
    for obj in catalan.iterate(name, 4):
        values = obj.statistics()
        assert set(values) == set(stats)
        for stat_name, stat in stats.items():
            assert obj.statistic(stat_name) == stat(obj) == values[stat_name]
            assert stat_name in dir(obj)
            if not hasattr(type(obj), stat_name):  # else the class's own attribute wins
                assert getattr(obj, stat_name)() == stat(obj)


def test_sage_method_names():
    t = catalan.BinaryTree("[[.,.],[.,.]]")
    assert t.to_dyck_word() == t.to_dyck_path() == catalan.convert(t, "dyck_path")
    assert t.number_of_leaves() == t.leaves() == catalan.statistic("binary_tree", "leaves")(t)
    assert "number_of_leaves" in dir(t) and "to_dyck_word" in dir(t)
    p = catalan.DyckPath("110100")
    assert p.number_of_peaks() == 2
    assert "number_of_leaves" not in dir(p)
    with pytest.raises(AttributeError, match="no attribute 'number_of_leaves'"):
        p.number_of_leaves  # noqa: B018


def test_via_and_unknown_names():
    t = catalan.BinaryTree("[[.,.],.]")
    assert t.to("triangulation", via=["dyck_path", "binary_tree"]) == t.to_triangulation(via=["dyck_path", "binary_tree"])
    with pytest.raises(catalan.UnknownStatistic, match=r"choose one of .*leaves"):
        t.statistic("peaks")
    with pytest.raises(AttributeError, match="'BinaryTree' object has no attribute 'to_tree'"):
        t.to_tree  # noqa: B018
    with pytest.raises(AttributeError):
        t._private  # noqa: B018


def test_registered_statistic_shows_as_a_method(toy_family):
    word = toy_family("aabbab")
    assert "to_binary_tree" in dir(word)
    assert word.to_binary_tree() == catalan.convert(word, "binary_tree")


# -- constructors that get text --------------------------------------------------------------

@pytest.mark.parametrize("name", _all_families())
def test_constructor_reads_the_text_form(name):
    cls = catalan.family_class(name)
    for n in range(5):
        for obj in catalan.iterate(name, n):
            assert cls(str(obj)) == obj


def test_the_issue_examples():
    assert catalan.DyckPath("1100") == catalan.DyckPath([1, 1, 0, 0])
    assert catalan.DyckPath("UUDD") == catalan.DyckPath([1, 1, 0, 0])
    assert catalan.BinaryTree("[[.,.],.]") == catalan.parse("binary_tree", "[[.,.],.]")
    assert catalan.BinaryTree("[[.,.],.]").left == catalan.BinaryTree("[.,.]")
    with pytest.raises(catalan.InvalidDyckPath,
                       match=r"DyckPath\('1x00'\): a string is read as the text form "
                             r"\(catalan.parse\('dyck_path', text\)\), which refused it: .*'x'"):
        catalan.DyckPath("1x00")
    with pytest.raises(catalan.InvalidBinaryTree, match=r"catalan.parse\('binary_tree', text\)"):
        catalan.BinaryTree("[[.,.]")
    # the other constructor forms are unchanged
    assert catalan.BinaryTree(catalan.BinaryTree(), None) == catalan.BinaryTree("[[.,.],.]")
    assert catalan.Triangulation(2, [(0, 2)]) == catalan.Triangulation("4-gon: 0-2")
