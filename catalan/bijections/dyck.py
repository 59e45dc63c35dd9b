"""Bijections from Dyck paths to matchings, tableaux, noncrossing partitions and stack words.

Each one reads the Dyck word once, left to right, with at most one stack: O(n), no recursion.
"""

from __future__ import annotations

from catalan._checks import expects
from catalan.bijections._graph import Bijection, register_bijection
from catalan.families import (
    AvoidingPermutation,
    DyckPath,
    NoncrossingMatching,
    NoncrossingPartition,
    YoungTableau,
)

__all__ = [
    "avoiding_permutation_to_dyck_path",
    "dyck_path_to_avoiding_permutation",
    "dyck_path_to_noncrossing_matching",
    "dyck_path_to_noncrossing_partition",
    "dyck_path_to_young_tableau",
    "noncrossing_matching_to_dyck_path",
    "noncrossing_partition_to_dyck_path",
    "young_tableau_to_dyck_path",
]

_dyck = DyckPath._from_trusted


@expects(DyckPath)
def dyck_path_to_noncrossing_matching(path: DyckPath) -> NoncrossingMatching:
    """Match each down step with the latest unmatched up step: arcs join the positions 1..2n.

    The arc ``(i, j)`` joins an up step at position i with its matching down step at j (the
    first step back to the height before i). Peaks become arcs ``(i, i + 1)``; returns to the
    axis become the outer arcs. O(n).

    Reference: Stanley, *Catalan Numbers* (2015); Deutsch, "Dyck path enumeration" (1999).

    >>> str(dyck_path_to_noncrossing_matching(DyckPath.parse("110100")))
    '1-6 2-3 4-5'
    """
    return NoncrossingMatching._from_dyck_word(path.steps)


@expects(NoncrossingMatching)
def noncrossing_matching_to_dyck_path(matching: NoncrossingMatching) -> DyckPath:
    """Inverse of :func:`dyck_path_to_noncrossing_matching`: up at left ends, down at right ends.

    >>> str(noncrossing_matching_to_dyck_path(NoncrossingMatching.parse("1-6 2-3 4-5")))
    '110100'
    """
    return _dyck(matching._dyck_word())


@expects(DyckPath)
def dyck_path_to_young_tableau(path: DyckPath) -> YoungTableau:
    """Put the positions of the up steps in the top row and those of the down steps below.

    Column c is increasing because the c-th down step comes after the c-th up step (the path
    stays above the axis). Peaks become descents of the tableau (i on top, i + 1 below). O(n).

    Reference: Stanley, *Catalan Numbers* (2015); Stanley, EC2 (1999), 7.10.

    >>> str(dyck_path_to_young_tableau(DyckPath.parse("110100")))
    '1 2 4 / 3 5 6'
    """
    return YoungTableau._from_dyck_word(path.steps)


@expects(YoungTableau)
def young_tableau_to_dyck_path(tableau: YoungTableau) -> DyckPath:
    """Inverse of :func:`dyck_path_to_young_tableau`: i is an up step iff it is in the top row.

    >>> str(young_tableau_to_dyck_path(YoungTableau.parse("1 2 4 / 3 5 6")))
    '110100'
    """
    return _dyck(tableau._dyck_word())


@expects(DyckPath)
def dyck_path_to_noncrossing_partition(path: DyckPath) -> NoncrossingPartition:
    """Biane's bijection: the i-th up step is element i, and each maximal run of k down steps
    closes a block made of the k latest elements not yet in a block.

    Reading the path left to right, up steps push 1, 2, ..., n on a stack; a run of k down steps
    pops the top k as one block. Blocks come out noncrossing because a stack is last-in,
    first-out; the partition has one block per peak, and a block's largest element is the up
    step of its peak. This is SageMath's ``DyckWord.to_noncrossing_partition()``. O(n).

    Reference: P. Biane, "Some properties of crossings and partitions", Discrete Math. 175
    (1997); Stanley, *Catalan Numbers* (2015); Kreweras, "Sur les partitions non croisees d'un
    cycle", Discrete Math. 1 (1972).

    >>> str(dyck_path_to_noncrossing_partition(DyckPath.parse("11010100")))
    '{1,4},{2},{3}'
    """
    return NoncrossingPartition._from_dyck_word(path.steps)


@expects(NoncrossingPartition)
def noncrossing_partition_to_dyck_path(partition: NoncrossingPartition) -> DyckPath:
    """Inverse of :func:`dyck_path_to_noncrossing_partition`: for i = 1..n, U, then ``D^|B|`` if i = max B.

    >>> str(noncrossing_partition_to_dyck_path(NoncrossingPartition.parse("{1,4},{2},{3}")))
    '11010100'
    """
    return _dyck(partition._dyck_word())


@expects(AvoidingPermutation)
def avoiding_permutation_to_dyck_path(permutation: AvoidingPermutation) -> DyckPath:
    """Stack sorting: an up step for each push, a down step for each pop (Knuth 1968).

    Read the permutation left to right; before pushing x, pop every entry smaller than x; at
    the end pop the rest. The permutation avoids 231 exactly when the pops output 1, 2, ..., n,
    and the push/pop word is then a Dyck word that determines it. O(n).

    Reference: Knuth, TAOCP vol. 1 (1968), 2.2.1, exercises 4-5; Stanley, *Catalan Numbers*
    (2015). SageMath's ``DyckWord.to_312_avoiding_permutation`` is the analogous map for 312.

    >>> str(avoiding_permutation_to_dyck_path(AvoidingPermutation((2, 1, 3))))
    '110010'
    """
    return _dyck(permutation._dyck_word())


@expects(DyckPath)
def dyck_path_to_avoiding_permutation(path: DyckPath) -> AvoidingPermutation:
    """Inverse of :func:`avoiding_permutation_to_dyck_path`: the k-th down step pops the value k.

    >>> str(dyck_path_to_avoiding_permutation(DyckPath.parse("110010")))
    '2,1,3'
    """
    return AvoidingPermutation._from_dyck_word(path.steps)


register_bijection(Bijection(
    "arcs", "dyck_path", "noncrossing_matching", dyck_path_to_noncrossing_matching,
    noncrossing_matching_to_dyck_path,
    cost=1.0,
    convention="each down step is matched with the latest unmatched up step; arc = their positions",
    reference="Stanley, Catalan Numbers (2015); Deutsch, Dyck path enumeration (1999)",
))
register_bijection(Bijection(
    "rows", "dyck_path", "young_tableau", dyck_path_to_young_tableau, young_tableau_to_dyck_path,
    cost=1.0,
    convention="positions of up steps form the top row, positions of down steps the bottom row",
    reference="Stanley, Catalan Numbers (2015); Stanley, Enumerative Combinatorics 2 (1999)",
))
register_bijection(Bijection(
    "biane", "dyck_path", "noncrossing_partition", dyck_path_to_noncrossing_partition,
    noncrossing_partition_to_dyck_path,
    cost=1.5,
    convention="the i-th up step pushes i; each maximal run of k down steps pops the top k "
               "elements as one block (one block per peak)",
    reference="Biane, Discrete Math. 175 (1997); Stanley, Catalan Numbers (2015); Kreweras (1972)",
))
register_bijection(Bijection(
    "stack_sorting", "avoiding_permutation", "dyck_path", avoiding_permutation_to_dyck_path,
    dyck_path_to_avoiding_permutation,
    cost=1.0,
    convention="push = up step, pop = down step; pop while the top is smaller than the next entry",
    reference="Knuth, TAOCP vol. 1 (1968), 2.2.1 ex. 4-5; Stanley, Catalan Numbers (2015)",
))
