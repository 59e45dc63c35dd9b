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
