"""identify: a user's statistic recognised through chains of named bijections, equidistributions,
and the typed errors."""

import pytest

import catalan
from catalan import WrongFamily, identify
from catalan.statistics import InvalidStatisticValue, UnknownStatistic


def _area(p):
    h = area = 0
    for s in p.steps:
        area += h if s else 0
        h += 1 if s else -1
    return area


def test_area_is_found_and_bounce_dinv_are_only_equidistributed():
    report = identify(_area, "dyck_path", max_n=6)
    found = {(m.family, m.statistic, m.relation) for m in report.matches}
    assert ("dyck_path", "area", "equal") in found
    assert ("avoiding_permutation", "inversions", "equal") in found  # stack sorting
    assert ("noncrossing_matching", "nestings", "equal") in found
    assert ("ordered_tree", "path_length", "x - n") in found
    assert {"dyck_path.bounce", "dyck_path.dinv"} <= set(report.equidistributed)
    assert report.sizes == tuple(range(7))
    assert report.distribution[3] == {0: 1, 1: 2, 2: 1, 3: 1}
    assert "dyck_path.area via itself" in str(report)


def test_every_match_holds_on_every_object():
    def leaves(t):
        return t.preorder_degrees().count(0)

    report = identify(leaves, "ordered_tree", max_n=6)
    assert report.matches
    for m in report.matches:
        target = catalan.statistic(m.family, m.statistic)
        rel = catalan.statistics.RELATIONS[m.relation]
        for n in range(7):
            for x in catalan.iterate("ordered_tree", n):
                y = catalan.convert(x, m.family, via=list(m.route)) if m.route else x
                assert leaves(x) == rel(target(y), n)


def test_mapping_and_registered_names():
    table = {p: catalan.statistic("dyck_path", "peaks")(p) for n in (3, 4) for p in catalan.iterate("dyck_path", n)}
    report = identify(table, "dyck_path")
    assert report.sizes == (3, 4)
    assert any(m.family == "noncrossing_partition" and m.statistic == "blocks" for m in report.matches)
    by_name = identify("peaks", "dyck_path", max_n=5)
    assert by_name.matches[0] == catalan.statistics.Match("dyck_path", "peaks", "equal", ())


def test_identify_errors():
    with pytest.raises(UnknownStatistic, match="dyck_path has no statistic 'leaves'; choose one of area"):
        identify("leaves", "dyck_path")
    with pytest.raises(UnknownStatistic, match="is one of ordered_tree, not of dyck_path; dyck_path has: area"):
        identify(catalan.statistic("ordered_tree", "leaves"), "dyck_path")
    with pytest.raises(InvalidStatisticValue, match=r"returned 1.5 \(float\) on DyckPath\(\(\)\)"):
        identify(lambda p: 1.5, "dyck_path")
    with pytest.raises(InvalidStatisticValue, match=r"returned True \(bool\)"):
        identify(lambda p: True, "dyck_path")
    with pytest.raises(WrongFamily, match="is not a dyck_path object"):
        identify({catalan.BinaryTree.empty(): 0}, "dyck_path")
    with pytest.raises(InvalidStatisticValue, match="gives no value for 1100"):
        identify({catalan.DyckPath.parse("1010"): 0}, "dyck_path")
    with pytest.raises(ValueError, match="max_n = 11 is more than identify compares"):
        identify(len, "dyck_path", max_n=11)
    with pytest.raises(catalan.UnknownFamily, match="unknown family 'dyck'"):
        identify(len, "dyck")
    with pytest.raises(TypeError, match="a statistic is a function of an object"):
        identify(3, "dyck_path")
