import pytest
import sympy

from catalan import ballot_number, catalan_number, narayana_number


def test_catalan_agrees_with_sympy():
    for n in range(501):
        assert catalan_number(n) == int(sympy.catalan(n))


def test_catalan_large_is_exact():
    from math import comb

    n = 100_000
    # An independent identity: C_n = binom(2n, n) - binom(2n, n + 1).
    assert catalan_number(n) == comb(2 * n, n) - comb(2 * n, n + 1)


@pytest.mark.parametrize("n", range(10))
def test_ballot_triangle(n):
    # Brute force: words with n ups and k downs whose prefixes never have more downs than ups.
    from itertools import combinations

    for k in range(n + 3):
        brute = 0
        for downs in combinations(range(n + k), k):
            height, ok, d = 0, True, set(downs)
            for i in range(n + k):
                height += -1 if i in d else 1
                if height < 0:
                    ok = False
                    break
            brute += ok
        assert ballot_number(n, k) == brute
    assert ballot_number(n, n) == catalan_number(n)


@pytest.mark.parametrize("n", range(15))
def test_narayana_rows(n):
    row = [narayana_number(n, k) for k in range(n + 2)]
    assert sum(row) == catalan_number(n)
    for k in range(1, n + 1):
        assert row[k] == sympy.binomial(n, k) * sympy.binomial(n, k - 1) / n
    assert row[n + 1] == 0


@pytest.mark.parametrize("func", [catalan_number, lambda n: ballot_number(n, 0),
                                  lambda n: narayana_number(n, 1)])
@pytest.mark.parametrize("bad, exc", [(-1, ValueError), (2.0, TypeError), (True, TypeError),
                                      ("3", TypeError), (None, TypeError)])
def test_bad_input(func, bad, exc):
    with pytest.raises(exc, match=repr(bad) if exc is TypeError else str(bad)):
        func(bad)


def test_error_names_the_argument():
    with pytest.raises(ValueError, match=r"^k must be"):
        ballot_number(3, -2)
    with pytest.raises(TypeError, match=r"^n must be"):
        narayana_number(1.5, 1)


@pytest.mark.parametrize("n", [*range(1995, 2006), 4096, 9973, 30_000])
def test_prime_factorisation_path_agrees_with_math_comb(n):
    from math import comb

    assert catalan_number(n) == comb(2 * n, n) // (n + 1)


# -- ballot and Narayana numbers by Legendre's formula (session 4) ------------------------------
# Sizes on both sides of the rule that picks the product tree over math.comb (bits^2 >= 12,500 m),
# odd and even, k near 0, near n and in between; sympy's binomial is the oracle.
_BALLOT_CASES = [(n, k) for n in (9999, 20_000, 25_013) for k in
                 (0, 1, 2, 7, 512, 3001, n // 3, n // 2 + 1, n - 5, n - 1, n, n + 1)]
_NARAYANA_CASES = [(n, k) for n in (19_999, 40_000, 50_021) for k in
                   (1, 2, 5, 700, 2001, n // 3, n // 2, n // 2 + 1, n - 3, n - 1, n, n + 1)]


@pytest.mark.parametrize(("n", "k"), _BALLOT_CASES)
def test_ballot_agrees_with_sympy_on_both_sides_of_the_switch(n, k):
    expected = 0 if k > n else int(sympy.binomial(n + k, k) * (n - k + 1) / (n + 1))
    assert ballot_number(n, k) == expected


@pytest.mark.parametrize(("n", "k"), _NARAYANA_CASES)
def test_narayana_agrees_with_sympy_on_both_sides_of_the_switch(n, k):
    expected = 0 if k > n else int(sympy.binomial(n, k) * sympy.binomial(n, k - 1) / n)
    assert narayana_number(n, k) == expected


def test_both_sides_of_the_switch_are_exercised():
    from catalan.numbers import _legendre_pays, binomial_bits

    ballot = {_legendre_pays(n + k, binomial_bits(n + k, k)) for n, k in _BALLOT_CASES if k <= n}
    narayana = {_legendre_pays(n, binomial_bits(n, k) + binomial_bits(n, k - 1))
                for n, k in _NARAYANA_CASES if k <= n}
    assert ballot == narayana == {True, False}


def test_big_ballot_and_narayana_numbers_do_not_go_through_math_comb(monkeypatch):
    # math.comb divides big numbers and was about 20x slower than catalan_number's product tree
    # (about 30x at n = 10^5): the big entries are built by Legendre's formula, never by comb
    import catalan.numbers

    n = 30_000
    expected_ballot = catalan_number(n)  # ballot_number(n, n), by the product tree
    expected_narayana = int(sympy.binomial(n, n // 2) * sympy.binomial(n, n // 2 - 1) / n)

    def no_comb(*args):
        msg = f"math.comb{args} called"
        raise AssertionError(msg)

    monkeypatch.setattr(catalan.numbers, "comb", no_comb)
    assert ballot_number(n, n) == expected_ballot
    assert narayana_number(n, n // 2) == expected_narayana
    assert ballot_number(n, n - 1) == expected_ballot  # B(n, n - 1) = B(n, n) = C_n


def test_ballot_and_narayana_identities_at_size_10_5():
    # independent identities at a size only the product tree reaches quickly: the row sums of
    # Catalan's triangle (sum_k B(n, k) = B(n + 1, n + 1)) are too slow; these are local ones
    from math import comb

    n = 100_000
    assert narayana_number(n, n // 2) * n == comb(n, n // 2) * comb(n, n // 2 - 1)
    # B(n, k) = B(n, k - 1) + B(n - 1, k), the triangle's recurrence
    k = n // 3
    assert ballot_number(n, k) == ballot_number(n, k - 1) + ballot_number(n - 1, k)
