"""The polynomial-time distributions (issue 22 item 1) and their limits (issue 23).

The recurrences run on packed Python integers and FLINT polynomials; they are checked against
enumeration for n <= 9 and against digests of the results of the earlier numpy recurrences for
n <= 30 (``data/recurrence_digests.json``, made on main before the rewrite).
"""

from __future__ import annotations

import hashlib
import json
import math
import subprocess
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

import catalan
from catalan.statistics import STATISTICS, DistributionTooCostly
from catalan.statistics import recurrences as R

DIGESTS = json.loads((Path(__file__).parent / "data" / "recurrence_digests.json").read_text())


def _digest(arr: np.ndarray) -> str:
    a = np.asarray(arr)
    items = [(tuple(int(i) for i in idx), int(a[idx])) for idx in zip(*np.nonzero(a), strict=True)]
    return hashlib.sha256(repr(sorted(items)).encode()).hexdigest()[:16]


@pytest.mark.parametrize("key", sorted(R.RECURRENCES, key=str))
def test_recurrences_equal_enumeration(key):
    fam, name = key
    cls = catalan.family_class(fam)
    stat = STATISTICS[fam][name]
    for n in range(10):
        arr = R.RECURRENCES[key](n)
        got = {i: int(c) for i, c in enumerate(arr) if c}
        assert got == dict(sorted(Counter(map(stat.func, cls.iterate(n))).items())), (key, n)


def test_qt_catalan_equals_enumeration():
    area, bounce = STATISTICS["dyck_path"]["area"].func, STATISTICS["dyck_path"]["bounce"].func
    for n in range(10):
        want = Counter((area(p), bounce(p)) for p in catalan.iterate("dyck_path", n))
        assert R.qt_catalan_counts(n) == dict(want)


def test_joint_local_counts_equal_enumeration():
    names = ["peaks", "returns", "hills"]
    funcs = [STATISTICS["dyck_path"][s].func for s in names]
    for n in range(9):
        arr = R.dyck_local_counts(names, n)
        got = {tuple(int(i) for i in idx): int(arr[idx]) for idx in zip(*np.nonzero(arr), strict=True)}
        want = Counter(tuple(f(p) for f in funcs) for p in catalan.iterate("dyck_path", n))
        assert got == dict(want)


def test_qt_catalan_poly_built_densely_is_a_plain_sympy_poly():
    import sympy
    q, t = sympy.symbols("q t")
    for n in range(13):
        poly = catalan.qt_catalan(n)
        want = sympy.Poly.from_dict(R.qt_catalan_counts(n), q, t, domain="ZZ")
        assert poly == want and poly.gens == (q, t)  # the same dense representation
        assert poly.eval({q: 1, t: 1}) == catalan.catalan_number(n)
        if n <= 9:  # arithmetic and expressions (at n = 10..12 they cost 3.5 s of CPU)
            assert poly.as_expr() == want.as_expr() and (poly * poly - want**2).is_zero


@pytest.mark.parametrize("key", sorted(k for k in DIGESTS if not k.startswith("qt.")))
def test_recurrences_equal_the_earlier_results(key):
    stat, n = key.rsplit(".", 1)
    fam, name = stat.split(".")
    arr = (R.dyck_local_counts(["peaks", "returns"], int(n)) if name == "peaks+returns"
           else R.RECURRENCES[fam, name](int(n)))
    assert _digest(arr) == DIGESTS[key]


@pytest.mark.parametrize("n", [*range(25), *(pytest.param(n, marks=pytest.mark.slow) for n in range(25, 31))])
def test_qt_catalan_equals_the_earlier_results(n):
    assert _digest(R.qt_catalan_coefficients(n)) == DIGESTS[f"qt.{n}"]


def test_q_catalan_kinds_and_sage_convention():
    # Sage's q_catalan_number(4) = q^12 + q^10 + q^9 + 2q^8 + q^7 + 2q^6 + q^5 + 2q^4 + q^3 + q^2 + 1
    assert R.macmahon_coefficients(4).tolist() == [1, 0, 1, 1, 2, 1, 2, 1, 2, 1, 1, 0, 1]
    q = catalan.q_catalan(5, kind="macmahon")
    assert q.eval(1) == 42 and q == catalan.generating_function("dyck_path", "major_index", 5)
    assert catalan.q_catalan(5) == catalan.q_catalan(5, kind="carlitz")
    with pytest.raises(catalan.statistics.UnknownStatistic, match="'carlitz', 'macmahon'"):
        catalan.q_catalan(3, kind="sage")


def test_large_sizes_are_exact():
    n = 100
    assert sum(R.q_catalan_coefficients(n)) == catalan.catalan_number(n)
    assert sum(catalan.distribution("dyck_path", "area", n).values()) == catalan.catalan_number(n)
    assert sum(catalan.q_catalan(60, kind="macmahon").all_coeffs()) == catalan.catalan_number(60)
    height = catalan.distribution("dyck_path", "height", 60)
    assert sum(height.values()) == catalan.catalan_number(60) and height[1] == 1 and height[60] == 1


# -- issue 23: limits before work, typed errors ------------------------------------------------
def test_narayana_polynomial_refused_up_front():
    for n in (10**5, 10**9):
        with pytest.raises(catalan.TooLarge, match="Narayana polynomial of degree"):
            catalan.narayana_polynomial(n)
    assert catalan.narayana_polynomial(200).eval(1) == catalan.catalan_number(200)


def test_q_catalan_memory_check_uses_true_sizes():
    assert catalan.q_catalan(100).eval(1) == catalan.catalan_number(100)
    with pytest.raises(catalan.TooLarge, match="q-Catalan"):
        catalan.q_catalan(1200)


def test_qt_catalan_refused_under_a_small_limit():
    old = catalan.set_memory_limit(100 * 2**20)
    try:
        with pytest.raises(catalan.TooLarge, match="Haglund's recurrence at n = 36"):
            catalan.qt_catalan(36)
    finally:
        catalan.set_memory_limit(old)


@pytest.mark.parametrize("func", [catalan.distribution, catalan.statistics.joint_distribution])
def test_enumeration_at_huge_sizes_is_refused_without_computing_c_n(func):
    for n in (10**6, 10**9):
        with pytest.raises(DistributionTooCostly, match=r"C_\d+ = about 10\^"):
            func("dyck_path", "tunnels", n)
    assert "enumeration of C_1000000000 = about 10^" in catalan.statistics.distribution_method(
        "dyck_path", "tunnels", 10**9)


def test_lukasiewicz_zeros_at_1000_uses_a_closed_form():
    assert "recurrence" in catalan.statistics.distribution_method("lukasiewicz_word", "zeros", 1000)
    dist = catalan.distribution("lukasiewicz_word", "zeros", 1000)
    assert sum(dist.values()) == catalan.catalan_number(1000)
    assert dist[500] == catalan.narayana_number(1000, 500)


def test_identify_refuses_a_mapping_beyond_its_sizes():
    obj = catalan.unrank("dyck_path", 20, 0)
    with pytest.raises(ValueError, match="size 20"):
        catalan.identify({obj: 1}, "dyck_path")


@pytest.mark.parametrize("bad", ["10", None, math.nan, math.inf, True, 1.5])
def test_max_objects_must_be_an_integer(bad):
    with pytest.raises(TypeError, match="max_objects must be an integer"):
        catalan.distribution("dyck_path", "tunnels", 3, max_objects=bad)
    with pytest.raises(TypeError, match="max_objects must be an integer"):
        catalan.statistics.joint_distribution("dyck_path", ["tunnels"], 3, max_objects=bad)
    with pytest.raises(ValueError, match="max_objects must be a non-negative"):
        catalan.distribution("dyck_path", "tunnels", 3, max_objects=-1)


# -- callables (issue 21 item 2) --------------------------------------------------------------
def test_distribution_accepts_callables():
    def ups_first_half(p):
        return sum(p.steps[: p.size])
    want = Counter(ups_first_half(p) for p in catalan.iterate("dyck_path", 6))
    assert catalan.distribution("dyck_path", ups_first_half, 6) == dict(sorted(want.items()))
    joint = catalan.statistics.joint_distribution("dyck_path", [ups_first_half, "peaks"], 4)
    assert sum(joint.values()) == 14
    gf = catalan.generating_function("dyck_path", [ups_first_half], 4)
    assert gf.eval(1) == 14
    with pytest.raises(catalan.statistics.InvalidStatisticValue, match=r"returned 0\.5"):
        catalan.distribution("dyck_path", lambda p: 0.5, 2)


def test_a_callable_named_like_a_statistic_is_enumerated():
    def area(p):  # not the registered area: enumeration, never its recurrence
        return 0
    assert catalan.distribution("dyck_path", area, 4) == {0: 14}
    assert catalan.statistics.distribution_method("dyck_path", area, 4).startswith("enumeration")


_PEAK_SCRIPT = """
import resource, sys
import flint, numpy  # the libraries' own memory is not the method's
import catalan
from catalan.statistics import recurrences as R
func, est = {"qt": (R.qt_catalan_counts, R.qt_catalan_bytes),
             "q": (R.q_catalan_coefficients, R.q_catalan_bytes)}[sys.argv[1]]
func(3)
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
n = int(sys.argv[2])
func(n)
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 - base, est(n))
"""


@pytest.mark.parametrize(("kind", "n"), [("qt", 26), ("q", 140)])
def test_peak_memory_is_under_the_estimate(kind, n):
    out = subprocess.run([sys.executable, "-c", _PEAK_SCRIPT, kind, str(n)], capture_output=True,
                         text=True, check=True, timeout=300).stdout.split()
    peak, estimate = map(int, out)
    assert peak <= estimate, (peak, estimate)
