"""Issue 23's reproducers in catalan that the first session left open, each a regression test."""

from __future__ import annotations

import pytest

import catalan
from catalan.errors import ArgumentTypeError


@pytest.mark.parametrize("kind", [[], {}, None, 3, ("carlitz",)])
def test_q_catalan_refuses_a_kind_of_the_wrong_type(kind: object) -> None:
    # q_catalan(0, []) was a foreign "unhashable type: 'list'" (found by the slow fuzz profile)
    with pytest.raises(ArgumentTypeError, match="kind is a str"):
        catalan.q_catalan(0, kind)


def test_q_catalan_still_names_the_kinds() -> None:
    with pytest.raises(catalan.statistics.UnknownStatistic, match="carlitz"):
        catalan.q_catalan(3, "bogus")
    assert catalan.q_catalan(3, "macmahon").eval(1) == 5


@pytest.mark.parametrize("call", [
    lambda n: catalan.count("dyck_path", n),
    lambda n: catalan.unrank("dyck_path", n, 0),
    lambda n: catalan.ballot_number(n, n // 2),
    lambda n: catalan.narayana_number(n, n // 3),
    lambda n: catalan.sample("dyck_path", 2, size=n),
    lambda n: catalan.distribution("dyck_path", "area", n),
])
def test_sizes_past_the_int_text_limit_are_too_large_not_a_foreign_error(call) -> None:
    # 10^5000 has more digits than CPython writes as text: its ValueError leaked from messages
    with pytest.raises(catalan.TooLarge, match="about 5000 digits"):
        call(10**5000)
    with pytest.raises(catalan.TooLarge):  # 10^400: a float overflow in the estimates (slow fuzz)
        call(10**400)


def test_a_small_binomial_of_an_astronomic_size_is_still_computed() -> None:
    from math import comb
    n = 10**400
    assert catalan.narayana_number(n, 3) == comb(n, 3) * comb(n, 2) // n
