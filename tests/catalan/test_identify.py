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
    # the zeta map takes (dinv, area) to (area, bounce): both are now matched through it
    routes = {(m.statistic, m.route) for m in report.matches if m.family == "dyck_path"}
    assert any(stat == "bounce" and "zeta" in "".join(route) for stat, route in routes)
    assert any(stat == "dinv" and "zeta" in "".join(route) for stat, route in routes)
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
        for n in range(0 if m.at_zero else 1, 7):
            for x in catalan.iterate("ordered_tree", n):
                assert leaves(x) == rel(target(m.apply(x)), n)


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


# -- planted statistics (issue 22 item 3) -----------------------------------------------------
def _dyck(name):
    return catalan.statistic("dyck_path", name).func


PLANTED = [  # (user statistic, the registered one it is built from, the relation)
    (lambda p: _dyck("peaks")(p) + 1, "peaks", "x + 1"),
    (lambda p: _dyck("returns")(p) - 1, "returns", "x - 1"),
    (lambda p: p.size - _dyck("double_rises")(p), "double_rises", "n - x"),
    (lambda p: p.size + 1 - _dyck("hills")(p), "hills", "n + 1 - x"),
    (lambda p: 2 * p.size - _dyck("height")(p), "height", "2n - x"),
    (lambda p: _dyck("area")(p) + p.size, "area", "x + n"),
]


@pytest.mark.parametrize(("func", "name", "relation"), PLANTED)
def test_identify_finds_each_planted_relation(func, name, relation):
    report = identify(func, "dyck_path", max_n=5)
    assert catalan.statistics.Match("dyck_path", name, relation, ()) in {
        catalan.statistics.Match(m.family, m.statistic, m.relation, m.route) for m in report.matches}
    for m in report.matches:  # every reported match holds on every object compared
        target = catalan.statistic(m.family, m.statistic)
        rel = catalan.statistics.RELATIONS[m.relation]
        for n in range(0 if m.at_zero else 1, 6):
            for x in catalan.iterate("dyck_path", n):
                assert func(x) == rel(target(m.apply(x)), n)


def test_identify_finds_a_chain_of_two_maps():
    def planted(t):  # peak heights of the reversed contour path of an ordered tree
        path = catalan.convert(t, "dyck_path", via=["contour"])
        return _dyck("peak_heights")(catalan.AUTOMORPHISMS["dyck_reverse"].forward(path))

    report = identify(planted, "ordered_tree", max_n=6)
    assert any(m.route == ("contour", "dyck_reverse") and m.statistic == "peak_heights"
               and m.relation == "equal" for m in report.matches)
    ranks = [(list(catalan.statistics.RELATIONS).index(m.relation), len(m.route))
             for m in report.matches]
    assert ranks == sorted(ranks)  # ranked: simpler relation, then shorter chain


def test_size_zero_is_reported_apart():
    # ordered_tree.leaves is 1 at size 0 where Dyck-path peaks are 0: equal for n >= 1 only
    report = identify("leaves", "ordered_tree", max_n=6)
    contour = [m for m in report.matches if m.family == "dyck_path" and m.statistic == "peaks"
               and m.route == ("contour",)]
    assert contour and contour[0].relation == "equal" and contour[0].at_zero is False
    assert "(not at size 0)" in str(contour[0])
    zeros = identify("zeros", "lukasiewicz_word", max_n=6)
    assert any(m.family == "dyck_path" and m.statistic == "peaks" and m.relation == "equal"
               for m in zeros.matches)


def test_identify_matches_pairs_jointly():
    peaks_plus_one = PLANTED[0][0]
    report = identify((peaks_plus_one, "returns"), "dyck_path", max_n=6)
    assert catalan.statistics.Match("dyck_path", "peaks & returns", "x + 1 & equal", ()) in {
        catalan.statistics.Match(m.family, m.statistic, m.relation, m.route) for m in report.matches}
    assert report.distribution[2] == {(2, 1): 1, (3, 2): 1}
    with pytest.raises(ValueError, match="a pair of two"):
        identify(("peaks", "returns", "area"), "dyck_path")
