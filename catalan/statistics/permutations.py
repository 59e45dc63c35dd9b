"""Statistics of 231-avoiding permutations, in one-line notation ``pi(1) ... pi(n)``.

The definitions are the classical ones for all permutations (positions and values 1-based), as
in SageMath's ``Permutation``; here they are evaluated on the Catalan family of 231-avoiding
permutations. References: R. P. Stanley, *Enumerative Combinatorics* 1, 2nd ed. (2012),
sections 1.3-1.4 (descents, major index, inversions, excedances, left-to-right maxima);
P. A. MacMahon, *Combinatory Analysis* (1915) (major index); C. Schensted, "Longest increasing
and decreasing subsequences", Canad. J. Math. 13 (1961); S. Kitaev, *Patterns in Permutations
and Words* (2011) (peaks, valleys, recoils, saliances).

Each statistic is O(n) or O(n log n) (inversions with a Fenwick tree, the longest monotone
subsequences by patience sorting), without recursion.
"""

from __future__ import annotations

from bisect import bisect_left

from catalan._checks import expects
from catalan.families import AvoidingPermutation
from catalan.statistics.base import register_statistic

__all__ = [
    "permutation_components",
    "permutation_descents",
    "permutation_excedances",
    "permutation_first_value",
    "permutation_fixed_points",
    "permutation_inversions",
    "permutation_lds",
    "permutation_left_to_right_maxima",
    "permutation_lis",
    "permutation_major_index",
    "permutation_peaks",
    "permutation_recoils",
    "permutation_runs",
    "permutation_saliances",
    "permutation_valleys",
]


@expects(AvoidingPermutation)
def permutation_runs(p: AvoidingPermutation) -> int:
    """Maximal decreasing runs (factors ``pi(i) > pi(i + 1) > ...``): ascents + 1; 0 if n = 0.

    The stack-sorting bijection takes them to the peaks of the Dyck path.
    """
    v = p.values
    return (1 if v else 0) + sum(1 for i in range(len(v) - 1) if v[i] < v[i + 1])


@expects(AvoidingPermutation)
def permutation_components(p: AvoidingPermutation) -> int:
    """Components: the k in 1..n with ``{pi(1), ..., pi(k)} = {1, ..., k}``."""
    top = count = 0
    for k, x in enumerate(p.values, start=1):
        top = max(top, x)
        if top == k:
            count += 1
    return count


@expects(AvoidingPermutation)
def permutation_descents(p: AvoidingPermutation) -> int:
    """Descents: positions i with ``pi(i) > pi(i + 1)``."""
    v = p.values
    return sum(1 for i in range(len(v) - 1) if v[i] > v[i + 1])


@expects(AvoidingPermutation)
def permutation_major_index(p: AvoidingPermutation) -> int:
    """Major index: the sum of the descent positions i (MacMahon)."""
    v = p.values
    return sum(i + 1 for i in range(len(v) - 1) if v[i] > v[i + 1])


@expects(AvoidingPermutation)
def permutation_inversions(p: AvoidingPermutation) -> int:
    """Inversions: pairs of positions i < j with ``pi(i) > pi(j)``. O(n log n) (Fenwick tree)."""
    v = p.values
    n = len(v)
    tree = [0] * (n + 1)
    total = 0
    for seen, x in enumerate(v):
        smaller = 0  # earlier values <= x
        i = x
        while i:
            smaller += tree[i]
            i -= i & -i
        total += seen - smaller
        i = x
        while i <= n:
            tree[i] += 1
            i += i & -i
    return total


@expects(AvoidingPermutation)
def permutation_fixed_points(p: AvoidingPermutation) -> int:
    """Fixed points: i with ``pi(i) = i``."""
    return sum(1 for i, x in enumerate(p.values, start=1) if i == x)


@expects(AvoidingPermutation)
def permutation_excedances(p: AvoidingPermutation) -> int:
    """Excedances: i with ``pi(i) > i``."""
    return sum(1 for i, x in enumerate(p.values, start=1) if x > i)


@expects(AvoidingPermutation)
def permutation_peaks(p: AvoidingPermutation) -> int:
    """Peaks: positions 1 < i < n with ``pi(i - 1) < pi(i) > pi(i + 1)``."""
    v = p.values
    return sum(1 for i in range(1, len(v) - 1) if v[i - 1] < v[i] > v[i + 1])


@expects(AvoidingPermutation)
def permutation_valleys(p: AvoidingPermutation) -> int:
    """Valleys: positions 1 < i < n with ``pi(i - 1) > pi(i) < pi(i + 1)``."""
    v = p.values
    return sum(1 for i in range(1, len(v) - 1) if v[i - 1] > v[i] < v[i + 1])


@expects(AvoidingPermutation)
def permutation_recoils(p: AvoidingPermutation) -> int:
    """Recoils: values i < n such that i + 1 stands to the left of i (descents of the inverse)."""
    where = [0] * (len(p.values) + 2)
    for pos, x in enumerate(p.values):
        where[x] = pos
    return sum(1 for x in range(1, len(p.values)) if where[x + 1] < where[x])


@expects(AvoidingPermutation)
def permutation_saliances(p: AvoidingPermutation) -> int:
    """Saliances (right-to-left maxima): positions i with ``pi(i) > pi(j)`` for every j > i."""
    top = count = 0
    for x in reversed(p.values):
        if x > top:
            top = x
            count += 1
    return count


@expects(AvoidingPermutation)
def permutation_left_to_right_maxima(p: AvoidingPermutation) -> int:
    """Left-to-right maxima: positions i with ``pi(i) > pi(j)`` for every j < i."""
    top = count = 0
    for x in p.values:
        if x > top:
            top = x
            count += 1
    return count


def _longest_increasing(values: tuple[int, ...] | list[int]) -> int:
    tails: list[int] = []  # patience sorting: the least tail of an increasing run of each length
    for x in values:
        k = bisect_left(tails, x)
        if k == len(tails):
            tails.append(x)
        else:
            tails[k] = x
    return len(tails)


@expects(AvoidingPermutation)
def permutation_lis(p: AvoidingPermutation) -> int:
    """The length of a longest increasing subsequence (Schensted 1961). O(n log n)."""
    return _longest_increasing(p.values)


@expects(AvoidingPermutation)
def permutation_lds(p: AvoidingPermutation) -> int:
    """The length of a longest decreasing subsequence (Schensted 1961). O(n log n)."""
    return _longest_increasing([-x for x in p.values])


@expects(AvoidingPermutation)
def permutation_first_value(p: AvoidingPermutation) -> int:
    """The first entry ``pi(1)`` (0 for the empty permutation)."""
    return p.values[0] if p.values else 0


_add = register_statistic
_P = AvoidingPermutation
_add(_P, "runs", permutation_runs, "maximal decreasing runs (ascents + 1; 0 if n = 0)")
_add(_P, "components", permutation_components, "k in 1..n with {pi(1), ..., pi(k)} = {1, ..., k}")
_add(_P, "inversions", permutation_inversions, "pairs i < j with pi(i) > pi(j)")
_add(_P, "descents", permutation_descents, "positions i with pi(i) > pi(i + 1)")
_add(_P, "major_index", permutation_major_index, "the sum of the descent positions")
_add(_P, "fixed_points", permutation_fixed_points, "i with pi(i) = i")
_add(_P, "excedances", permutation_excedances, "i with pi(i) > i")
_add(_P, "peaks", permutation_peaks, "positions 1 < i < n with pi(i - 1) < pi(i) > pi(i + 1)")
_add(_P, "valleys", permutation_valleys, "positions 1 < i < n with pi(i - 1) > pi(i) < pi(i + 1)")
_add(_P, "recoils", permutation_recoils, "values i with i + 1 to the left of i")
_add(_P, "saliances", permutation_saliances, "right-to-left maxima")
_add(_P, "left_to_right_maxima", permutation_left_to_right_maxima, "left-to-right maxima")
_add(_P, "lis", permutation_lis, "the length of a longest increasing subsequence")
_add(_P, "lds", permutation_lds, "the length of a longest decreasing subsequence")
_add(_P, "first_value", permutation_first_value, "the first entry (0 if n = 0)")
