"""Hypothesis strategies for every Catalan family, for your own property-based tests.

Each strategy builds valid objects by construction (never by filtering) and shrinks towards small
objects: a list of booleans is turned into a Dyck word (an up step for ``True`` while ups remain,
a down step otherwise, closing at the end) and the word is mapped to the family through the
family's order isomorphism with Dyck words. Requires the ``test`` extra (hypothesis).

>>> from hypothesis import given
>>> from catalan.strategies import binary_trees
>>> @given(binary_trees(max_size=30))
... def test_round_trip(tree):
...     assert type(tree).parse(str(tree)) == tree
>>> test_round_trip()
"""

from __future__ import annotations

from catalan.errors import InvalidArgument

try:
    from hypothesis import strategies as st
except ImportError as exc:  # pragma: no cover - exercised in a subprocess test
    msg = ("catalan.strategies needs hypothesis; install the test extra: "
           "pip install 'catalan-paths[test]'")
    raise ImportError(msg) from exc

from catalan.families import FAMILIES, CatalanObject, family_class

__all__ = [
    "binary_trees",
    "dyck_paths",
    "dyck_words",
    "families",
    "for_family",
    "lattice_paths",
    "lukasiewicz_words",
    "ordered_trees",
    "parentheses",
    "triangulations",
]

__all__ += [  # issue 3
    "avoiding_permutations",
    "noncrossing_matchings",
    "noncrossing_partitions",
    "young_tableaux",
]

__all__ += [  # issue 22
    "area_sequences",
    "avoiding_123_permutations",
    "avoiding_132_permutations",
    "avoiding_213_permutations",
    "avoiding_312_permutations",
    "avoiding_321_permutations",
    "nonnesting_matchings",
    "nonnesting_partitions",
    "ordered_forests",
    "parallelogram_polyominoes",
    "segner_bracketings",
]

DEFAULT_MAX_SIZE = 200


def _word_from_booleans(bits: list[bool], min_size: int, max_size: int) -> tuple[int, ...]:
    ups = height = 0
    out: list[int] = []
    for bit in bits:
        if (bit and ups < max_size) or height == 0:
            if ups == max_size:
                break
            out.append(1)
            ups += 1
            height += 1
        else:
            out.append(0)
            height -= 1
    while ups < min_size:
        out.append(1)
        ups += 1
        height += 1
    out.extend([0] * height)
    return tuple(out)


def dyck_words(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy[tuple[int, ...]]:
    """Dyck words (tuples of 1 up / 0 down) with between ``min_size`` and ``max_size`` up steps."""
    if not 0 <= min_size <= max_size:
        msg = f"need 0 <= min_size <= max_size, got min_size={min_size}, max_size={max_size}"
        raise InvalidArgument(msg)
    return st.lists(st.booleans(), max_size=2 * max_size).map(
        lambda bits: _word_from_booleans(bits, min_size, max_size)
    )


def for_family(family: str | type[CatalanObject], min_size: int = 0,
               max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy[CatalanObject]:
    """Objects of any registered family (by name or class) of size ``min_size..max_size``.

    >>> from hypothesis import find
    >>> find(for_family("ordered_tree"), lambda t: t.size >= 3).size
    3
    """
    cls = family_class(family)
    return dyck_words(min_size, max_size).map(cls._from_dyck_word)


def dyck_paths(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.DyckPath` objects."""
    return for_family("dyck_path", min_size, max_size)


def parentheses(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.Parentheses` objects."""
    return for_family("parentheses", min_size, max_size)


def lattice_paths(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.LatticePath` objects."""
    return for_family("lattice_path", min_size, max_size)


def ordered_trees(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.OrderedTree` objects (size = number of edges)."""
    return for_family("ordered_tree", min_size, max_size)


def binary_trees(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.BinaryTree` objects (size = number of nodes)."""
    return for_family("binary_tree", min_size, max_size)


def triangulations(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.Triangulation` objects (size n: the (n + 2)-gon)."""
    return for_family("triangulation", min_size, max_size)


def lukasiewicz_words(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.LukasiewiczWord` objects."""
    return for_family("lukasiewicz_word", min_size, max_size)


# -- issue 3 families ------------------------------------------------------------------------
def noncrossing_partitions(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.NoncrossingPartition` objects (size n: partitions of 1..n)."""
    return for_family("noncrossing_partition", min_size, max_size)


def noncrossing_matchings(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.NoncrossingMatching` objects (size n: n arcs on 1..2n)."""
    return for_family("noncrossing_matching", min_size, max_size)


def avoiding_permutations(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.AvoidingPermutation` objects (231-avoiding permutations of 1..n)."""
    return for_family("avoiding_permutation", min_size, max_size)


def young_tableaux(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.YoungTableau` objects (standard tableaux of shape (n, n))."""
    return for_family("young_tableau", min_size, max_size)


def avoiding_123_permutations(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.Avoiding123Permutation` objects."""
    return for_family("avoiding_123_permutation", min_size, max_size)


def avoiding_132_permutations(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.Avoiding132Permutation` objects."""
    return for_family("avoiding_132_permutation", min_size, max_size)


def avoiding_213_permutations(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.Avoiding213Permutation` objects."""
    return for_family("avoiding_213_permutation", min_size, max_size)


def avoiding_312_permutations(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.Avoiding312Permutation` objects."""
    return for_family("avoiding_312_permutation", min_size, max_size)


def avoiding_321_permutations(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.Avoiding321Permutation` objects."""
    return for_family("avoiding_321_permutation", min_size, max_size)



def ordered_forests(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.OrderedForest` objects (size = number of nodes)."""
    return for_family("ordered_forest", min_size, max_size)


def area_sequences(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.AreaSequence` objects (Catalan words)."""
    return for_family("area_sequence", min_size, max_size)


def segner_bracketings(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.SegnerBracketing` objects (bracketings of size + 1 letters)."""
    return for_family("segner_bracketing", min_size, max_size)


def nonnesting_partitions(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.NonnestingPartition` objects."""
    return for_family("nonnesting_partition", min_size, max_size)


def nonnesting_matchings(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.NonnestingMatching` objects."""
    return for_family("nonnesting_matching", min_size, max_size)


def parallelogram_polyominoes(min_size: int = 0, max_size: int = DEFAULT_MAX_SIZE) -> st.SearchStrategy:
    """:class:`~catalan.ParallelogramPolyomino` objects (size = semiperimeter - 1)."""
    return for_family("parallelogram_polyomino", min_size, max_size)

def families() -> st.SearchStrategy[str]:
    """Names of the registered families (handy to parametrise a property over all of them)."""
    return st.sampled_from(sorted(FAMILIES))
