"""Generating functions and distributions without enumeration: every polynomial-time method
against the enumerated distribution for n <= 9, the q- and q,t-Catalan numbers against sympy
and their theorems, and the enumeration limit."""

from collections import Counter
from functools import cache

import pytest
import sympy

import catalan
from catalan import STATISTICS
from catalan.statistics import (
    DistributionTooCostly,
    distribution_method,
    generating_function,
    joint_distribution,
)

MAX_N = 9
q, t = sympy.symbols("q t")


@cache
def _enumerated(family, names, n):
    stats = [STATISTICS[family][name] for name in names]
    return dict(Counter(tuple(s(x) for s in stats) for x in catalan.iterate(family, n)))


FAST = [(f, s) for f, table in STATISTICS.items() for s in table
        if not distribution_method(f, s, MAX_N).startswith("enumeration")]


def test_most_statistics_have_a_polynomial_method():
    assert len(FAST) >= 45
    for family, name in [("dyck_path", "area"), ("dyck_path", "peaks"), ("dyck_path", "returns"),
                         ("dyck_path", "height"), ("dyck_path", "initial_rises"),
                         ("dyck_path", "double_rises"), ("binary_tree", "leaves"),
                         ("ordered_tree", "leaves"), ("avoiding_permutation", "inversions")]:
        assert (family, name) in FAST


@pytest.mark.parametrize("family, name", FAST, ids=[f"{f}.{s}" for f, s in FAST])
def test_generating_function_matches_enumeration(family, name):
    for n in range(MAX_N + 1):
        poly = generating_function(family, name, n)
        expected = _enumerated(family, (name,), n)
        assert {m: int(c) for m, c in poly.terms()} == expected, n


JOINT = [("dyck_path", ("area", "bounce")), ("dyck_path", ("bounce", "area")),
         ("dyck_path", ("dinv", "area")), ("dyck_path", ("area", "dinv")),
         ("dyck_path", ("area", "peaks")), ("dyck_path", ("peaks", "returns", "initial_rises")),
         ("dyck_path", ("major_index", "valleys")),
         ("ordered_tree", ("leaves", "root_degree")), ("noncrossing_matching", ("nestings", "short_arcs")),
         ("avoiding_permutation", ("inversions", "descents")),
         ("triangulation", ("ears", "degree_0"))]


@pytest.mark.parametrize("family, names", JOINT, ids=["-".join(n) for _, n in JOINT])
def test_joint_distributions_match_enumeration(family, names):
    for n in range(MAX_N + 1 if family != "triangulation" else 7):
        assert joint_distribution(family, list(names), n) == dict(sorted(_enumerated(family, names, n).items()))


def test_joint_methods_are_polynomial_where_claimed():
    assert "polynomial" in distribution_method("dyck_path", ["area", "bounce"], 20)
    assert "polynomial" in distribution_method("ordered_tree", ["leaves", "root_degree"], 20)
    assert "polynomial" in distribution_method("avoiding_permutation", ["inversions", "descents"], 20)
    assert distribution_method("dyck_path", ["dinv", "bounce"], 5).startswith("enumeration")


def test_qt_catalan_theorems():
    for n in range(8):
        c = catalan.qt_catalan(n)
        assert c.as_expr() == c.as_expr().subs({q: t, t: q}, simultaneous=True)  # symmetric
        expected = _enumerated("dyck_path", ("dinv", "area"), n)  # = sum q^dinv t^area
        assert {m: int(k) for m, k in c.terms()} == expected
        assert c.as_expr().subs(t, 1) == catalan.q_catalan(n).as_expr()
        assert c.eval({q: 1, t: 1}) == sympy.catalan(n)
    # q^(n choose 2) C_n(q, 1/q) is MacMahon's q-Catalan number (Haglund 2008, (3.10))
    for n in range(1, 8):
        lhs = sympy.expand(q ** (n * (n - 1) // 2) * catalan.qt_catalan(n).as_expr().subs(t, 1 / q))
        assert sympy.simplify(lhs - _macmahon(n)) == 0


def _qint(k):
    return sum(q**i for i in range(k))


def _macmahon(n):
    """[2n choose n]_q / [n + 1]_q from q-factorials (sympy does the division)."""
    def qfact(m):
        return sympy.prod([_qint(i) for i in range(1, m + 1)])
    return sympy.cancel(qfact(2 * n) / (qfact(n) * qfact(n) * _qint(n + 1)))


def test_major_index_is_macmahon():
    for n in range(MAX_N):
        gf = generating_function("dyck_path", "major_index", n).as_expr()
        assert sympy.expand(gf - _macmahon(n)) == 0


def test_q_catalan_and_narayana_against_sympy():
    for n in range(12):
        assert catalan.q_catalan(n).eval(1) == sympy.catalan(n)
        nar = catalan.narayana_polynomial(n)
        if n:
            assert nar.as_expr() == sum(sympy.binomial(n, k) * sympy.binomial(n, k - 1) / n * t**k
                                        for k in range(1, n + 1))
        assert nar == generating_function("dyck_path", "peaks", n, variables=["t"])
    assert catalan.q_catalan(4).all_coeffs()[::-1] == [1, 3, 3, 3, 2, 1, 1]  # Carlitz-Riordan


def test_large_sizes_are_exact():
    d = catalan.distribution("dyck_path", "area", 30)
    assert sum(d.values()) == catalan.catalan_number(30) and max(d) == 435
    big = catalan.distribution("dyck_path", "peaks", 40)  # beyond int64: Python integers
    assert sum(big.values()) == catalan.catalan_number(40)
    assert big == {k: catalan.narayana_number(40, k) for k in range(1, 41)}
    assert catalan.qt_catalan(12).eval({q: 1, t: 1}) == catalan.catalan_number(12)


def test_enumeration_limit_is_checked_first():
    with pytest.raises(DistributionTooCostly, match=r"C_16 = 35,357,670 objects.*recurrence: "):
        catalan.distribution("binary_tree", lambda t: t.size, 16)  # a callable: object by object
    with pytest.raises(DistributionTooCostly, match="max_objects = 10"):
        catalan.distribution("triangulation", "ears", 5, max_objects=10)
    assert catalan.distribution("triangulation", "ears", 3, max_objects=10) == {2: 5}


def test_generating_function_errors():
    with pytest.raises(ValueError, match="one distinct variable name per statistic"):
        generating_function("dyck_path", ["area", "peaks"], 3, variables=["q"])
    with pytest.raises(ValueError, match="at least one statistic"):
        generating_function("dyck_path", [], 3)
    with pytest.raises(catalan.UnknownStatistic, match="choose one of"):
        generating_function("dyck_path", ["area", "nope"], 3)


def test_recurrences_check_the_memory_limit_first():
    with pytest.raises(catalan.TooLarge, match=r"recurrence for dyck_path peaks at n = 1000000 would need"):
        catalan.distribution("dyck_path", "peaks", 10**6)
    with pytest.raises(catalan.TooLarge, match="carried from dyck_path by contour"):
        catalan.distribution("ordered_tree", "leaves", 10**6)
    with pytest.raises(catalan.TooLarge, match=r"q-Catalan \(area\) program at n = 100000"):
        catalan.q_catalan(10**5)
    with pytest.raises(catalan.TooLarge, match="Haglund's recurrence at n = 1000"):
        catalan.qt_catalan(1000)
