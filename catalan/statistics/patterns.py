"""Statistics of the 123-, 132-, 213-, 312- and 321-avoiding permutations.

They are the classical permutation statistics of :mod:`catalan.statistics.permutations` (the
same definitions, evaluated on each class), plus the left-to-right minima that the
Krattenthaler and Simion-Schmidt bijections are built on. Which bijection carries which
statistic is in :data:`catalan.CARRIED`.
"""

from __future__ import annotations

from catalan.families.patterns import PATTERN_CLASSES, PatternAvoidingPermutation
from catalan.statistics import permutations
from catalan.statistics.base import STATISTICS, register_statistic

__all__ = ["permutation_left_to_right_minima"]


def permutation_left_to_right_minima(p: PatternAvoidingPermutation) -> int:
    """Left-to-right minima: positions i with ``pi(i) < pi(j)`` for every j < i. O(n).

    >>> from catalan import Avoiding123Permutation
    >>> permutation_left_to_right_minima(Avoiding123Permutation((3, 1, 2)))
    2
    """
    low = len(p.values) + 1
    count = 0
    for x in p.values:
        if x < low:
            low = x
            count += 1
    return count


for _cls in PATTERN_CLASSES:
    for _stat in STATISTICS[permutations.AvoidingPermutation.family].values():
        register_statistic(_cls, _stat.name, _stat.func, _stat.description)
    register_statistic(_cls, "left_to_right_minima", permutation_left_to_right_minima,
                       "left-to-right minima")
