"""Bijections of the nonnesting partitions and matchings: the same arc ends as a noncrossing one,
and the Dyck word of a matching's ends.

Reference: Chen, Deng, Du, Stanley and Yan, "Crossings and nestings of matchings and
partitions", Trans. Amer. Math. Soc. 359 (2007); Athanasiadis, Electron. J. Combin. 5 (1998);
Stanley, *Catalan Numbers* (2015). Each map is O(n) and iterative.
"""

from __future__ import annotations

from catalan.bijections._graph import Bijection, register_bijection
from catalan.families import (
    DyckPath,
    NoncrossingMatching,
    NoncrossingPartition,
    NonnestingMatching,
    NonnestingPartition,
)

__all__ = [
    "dyck_path_to_nonnesting_matching",
    "noncrossing_to_nonnesting_matching",
    "noncrossing_to_nonnesting_partition",
    "nonnesting_matching_to_dyck_path",
    "nonnesting_to_noncrossing_matching",
    "nonnesting_to_noncrossing_partition",
]


def nonnesting_matching_to_dyck_path(matching: NonnestingMatching) -> DyckPath:
    """An up step at the left end and a down step at the right end of each arc. O(n).

    The arcs are rebuilt from the word by closing, at each down step, the earliest open up step.

    See Also
    --------
    dyck_path_to_nonnesting_matching : the inverse.

    >>> str(nonnesting_matching_to_dyck_path(NonnestingMatching.parse("1-3 2-4 5-6")))
    '110010'
    """
    return DyckPath._from_trusted(matching._dyck_word())


def dyck_path_to_nonnesting_matching(path: DyckPath) -> NonnestingMatching:
    """Inverse of :func:`nonnesting_matching_to_dyck_path`: a queue of open up steps.

    >>> str(dyck_path_to_nonnesting_matching(DyckPath.parse("110010")))
    '1-3 2-4 5-6'
    """
    return NonnestingMatching._from_dyck_word(path.steps)


def noncrossing_to_nonnesting_matching(matching: NoncrossingMatching) -> NonnestingMatching:
    """The nonnesting matching with the same left ends and right ends. O(n).

    Each right end is joined to the earliest open left end instead of the latest: nestings
    become crossings.

    See Also
    --------
    nonnesting_to_noncrossing_matching : the inverse.

    >>> str(noncrossing_to_nonnesting_matching(NoncrossingMatching.parse("1-4 2-3")))
    '1-3 2-4'
    """
    return NonnestingMatching._from_dyck_word(matching._dyck_word())


def nonnesting_to_noncrossing_matching(matching: NonnestingMatching) -> NoncrossingMatching:
    """Inverse of :func:`noncrossing_to_nonnesting_matching`: join each right end to the latest open left end.

    >>> str(nonnesting_to_noncrossing_matching(NonnestingMatching.parse("1-3 2-4")))
    '1-4 2-3'
    """
    return NoncrossingMatching._from_dyck_word(matching._dyck_word())


def noncrossing_to_nonnesting_partition(partition: NoncrossingPartition) -> NonnestingPartition:
    """The nonnesting partition whose arcs (between consecutive elements of a block) have the same
    left ends and right ends. O(n).

    See Also
    --------
    nonnesting_to_noncrossing_partition : the inverse.

    >>> str(noncrossing_to_nonnesting_partition(NoncrossingPartition.parse("{1,4},{2,3}")))
    '{1,3},{2,4}'
    """
    return NonnestingPartition._from_dyck_word(partition._dyck_word())


def nonnesting_to_noncrossing_partition(partition: NonnestingPartition) -> NoncrossingPartition:
    """Inverse of :func:`noncrossing_to_nonnesting_partition`.

    >>> str(nonnesting_to_noncrossing_partition(NonnestingPartition.parse("{1,3},{2,4}")))
    '{1,4},{2,3}'
    """
    return NoncrossingPartition._from_dyck_word(partition._dyck_word())


register_bijection(Bijection(
    "queue_arcs", "nonnesting_matching", "dyck_path", nonnesting_matching_to_dyck_path,
    dyck_path_to_nonnesting_matching, cost=1.0,
    convention="up step at each left end, down step at each right end; a down step closes the "
               "earliest open arc",
    reference="Stanley, Catalan Numbers (2015); Chen, Deng, Du, Stanley and Yan, Trans. AMS 359 (2007)",
))
register_bijection(Bijection(
    "same_ends_matching", "noncrossing_matching", "nonnesting_matching",
    noncrossing_to_nonnesting_matching, nonnesting_to_noncrossing_matching, cost=1.0,
    convention="the same left and right ends; right ends joined to the earliest open left end",
    reference="Chen, Deng, Du, Stanley and Yan, Trans. AMS 359 (2007)",
))
register_bijection(Bijection(
    "same_ends_partition", "noncrossing_partition", "nonnesting_partition",
    noncrossing_to_nonnesting_partition, nonnesting_to_noncrossing_partition, cost=1.0,
    convention="the arcs between consecutive block elements keep their left and right ends; "
               "each right end is joined to the earliest open left end",
    reference="Athanasiadis, Electron. J. Combin. 5 (1998); Chen, Deng, Du, Stanley and Yan, "
              "Trans. AMS 359 (2007)",
))
