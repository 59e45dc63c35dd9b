"""Statistics of ordered forests, area sequences (Catalan words), Segner bracketings, the
nonnesting partitions and matchings, and parallelogram polyominoes (width, height, area, and the
heights of the first and last columns).

Ordered forests (n nodes): the number of trees, leaves, height (nodes on a longest path from a
root down) and the largest number of children (Stanley, *Enumerative Combinatorics* 2, exercise
6.19; Deutsch, "Dyck path enumeration", Discrete Math. 204 (1999), for the Dyck-path
counterparts). Area sequences ``(a_1, ..., a_n)``: the area (the sum), the zeros, the largest
entry, and the rises ``a_{i+1} = a_i + 1`` and levels ``a_{i+1} = a_i`` (Baril, Kirgizov and
Vajnovszki, Discrete Math. 341 (2018), on Catalan words). Bracketings: the nesting depth, the
products of two letters and the brackets before the first letter (the height, leaves and left
branch of the binary tree). Nonnesting partitions: the statistics of the noncrossing ones, and
the crossings of their arcs; nonnesting matchings: short arcs, crossings and the arc at 1
(Chen, Deng, Du, Stanley and Yan, Trans. Amer. Math. Soc. 359 (2007): crossings of nonnesting
and nestings of noncrossing diagrams with the same ends are equidistributed). Each is O(n) or
O(n log n) and iterative.
"""

from __future__ import annotations

from catalan.families import (
    AreaSequence,
    NoncrossingPartition,
    NonnestingMatching,
    NonnestingPartition,
    OrderedForest,
    ParallelogramPolyomino,
    SegnerBracketing,
)
from catalan.families._preorder import tree_links
from catalan.statistics import partitions  # noqa: F401 - registers the statistics reused below
from catalan.statistics.base import STATISTICS, register_statistic

__all__ = [
    "area_sequence_area",
    "area_sequence_levels",
    "area_sequence_max_entry",
    "area_sequence_rises",
    "area_sequence_zeros",
    "bracketing_depth",
    "bracketing_leading_brackets",
    "bracketing_letter_pairs",
    "forest_height",
    "forest_leaves",
    "forest_max_degree",
    "forest_trees",
    "nonnesting_crossings",
    "nonnesting_first_arc",
    "nonnesting_short_arcs",
    "polyomino_area",
    "polyomino_first_column",
    "polyomino_height",
    "polyomino_last_column",
    "polyomino_width",
]


def forest_trees(f: OrderedForest) -> int:
    """The number of trees (0 for the empty forest)."""
    return f._deg[0]


def forest_leaves(f: OrderedForest) -> int:
    """Nodes without children.

    >>> forest_leaves(OrderedForest.parse("[[][]][]"))
    3
    """
    return sum(1 for d in f._deg[1:] if d == 0)


def forest_height(f: OrderedForest) -> int:
    """The number of nodes on a longest path from a root down to a leaf (0 if empty).

    >>> forest_height(OrderedForest.parse("[[[]]][]"))
    3
    """
    _, _, depth = tree_links(f._deg)  # depths in the tree with a root above the forest
    return max(depth)


def forest_max_degree(f: OrderedForest) -> int:
    """The largest number of children of a node (0 if every node is a leaf or n = 0)."""
    return max(f._deg[1:], default=0)


def area_sequence_area(a: AreaSequence) -> int:
    """The sum of the entries: the area of the Dyck path (whole cells above the diagonal)."""
    return sum(a.values)


def area_sequence_zeros(a: AreaSequence) -> int:
    """Entries equal to 0 (the rows where the path touches the diagonal)."""
    return sum(1 for x in a.values if x == 0)


def area_sequence_max_entry(a: AreaSequence) -> int:
    """The largest entry (0 if n = 0)."""
    return max(a.values, default=0)


def area_sequence_rises(a: AreaSequence) -> int:
    """Positions i with ``a_{i+1} = a_i + 1``.

    >>> area_sequence_rises(AreaSequence((0, 1, 2, 0, 1)))
    3
    """
    v = a.values
    return sum(1 for i in range(len(v) - 1) if v[i + 1] == v[i] + 1)


def area_sequence_levels(a: AreaSequence) -> int:
    """Positions i with ``a_{i+1} = a_i``."""
    v = a.values
    return sum(1 for i in range(len(v) - 1) if v[i + 1] == v[i])


_add = register_statistic
_add(OrderedForest, "trees", forest_trees, "the number of trees")
_add(OrderedForest, "leaves", forest_leaves, "nodes without children")
_add(OrderedForest, "height", forest_height, "nodes on a longest root-to-leaf path")
_add(OrderedForest, "max_degree", forest_max_degree, "the largest number of children")
_add(AreaSequence, "area", area_sequence_area, "the sum of the entries")
_add(AreaSequence, "zeros", area_sequence_zeros, "entries equal to 0")
_add(AreaSequence, "max_entry", area_sequence_max_entry, "the largest entry (0 if n = 0)")
_add(AreaSequence, "rises", area_sequence_rises, "positions with a_{i+1} = a_i + 1")
_add(AreaSequence, "levels", area_sequence_levels, "positions with a_{i+1} = a_i")


def bracketing_depth(b: SegnerBracketing) -> int:
    """The largest number of bracket pairs around a letter (0 for the single letter).

    >>> bracketing_depth(SegnerBracketing("((xx)(xx))"))
    2
    """
    depth = best = 0
    for ch in str(b):
        if ch == "(":
            depth += 1
            best = max(best, depth)
        elif ch == ")":
            depth -= 1
    return best


def bracketing_letter_pairs(b: SegnerBracketing) -> int:
    """Bracket pairs whose two factors are both letters, ``(xx)``.

    >>> bracketing_letter_pairs(SegnerBracketing("((xx)(xx))"))
    2
    """
    code = b._code()
    return sum(1 for i in range(len(code) - 2) if code[i] == 1 and code[i + 1] == 0 == code[i + 2])


def bracketing_leading_brackets(b: SegnerBracketing) -> int:
    """Opening brackets before the first letter (the nesting of the first letter)."""
    code = b._code()
    count = 0
    while code[count]:
        count += 1
    return count


_add(SegnerBracketing, "depth", bracketing_depth, "the largest number of bracket pairs around a letter")
_add(SegnerBracketing, "letter_pairs", bracketing_letter_pairs, "bracket pairs of two letters, (xx)")
_add(SegnerBracketing, "leading_brackets", bracketing_leading_brackets,
     "opening brackets before the first letter")


def nonnesting_crossings(obj: NonnestingMatching | NonnestingPartition) -> int:
    """Pairs of crossing arcs ``i < k < j < l`` (for a partition, its arcs between consecutive
    block elements). O(n log n): a Fenwick tree counts the open arcs that close inside each arc.

    >>> nonnesting_crossings(NonnestingMatching.parse("1-4 2-5 3-6"))
    3
    """
    arcs = obj.arcs if isinstance(obj, NonnestingMatching) else obj.arcs()
    m = max((j for _, j in arcs), default=0)
    tree = [0] * (m + 1)
    total = 0
    # arcs by left end; an earlier arc (a, b) crosses (i, j) when i < b < j
    for i, j in sorted(arcs, reverse=True):
        # count the later-starting arcs already seen whose left end lies in (i, j): they start
        # inside (i, j) and, the diagram being nonnesting, end after j
        k, inside = j - 1, 0
        while k > 0:
            inside += tree[k]
            k -= k & -k
        k = i
        while k > 0:
            inside -= tree[k]
            k -= k & -k
        total += inside
        k = i
        while k <= m:
            tree[k] += 1
            k += k & -k
    return total


def nonnesting_short_arcs(m: NonnestingMatching) -> int:
    """Arcs ``(i, i + 1)`` joining neighbours."""
    return sum(1 for i, j in m.arcs if j == i + 1)


def nonnesting_first_arc(m: NonnestingMatching) -> int:
    """The other end of the arc at 1, less one (0 for the empty matching)."""
    return m.arcs[0][1] - 1 if m.arcs else 0


for _name in ("blocks", "singletons", "largest_block", "block_of_1"):
    _stat = STATISTICS[NoncrossingPartition.family][_name]
    _add(NonnestingPartition, _name, _stat.func, _stat.description)
_add(NonnestingPartition, "crossings", nonnesting_crossings, "pairs of crossing arcs")
_add(NonnestingMatching, "short_arcs", nonnesting_short_arcs, "arcs (i, i + 1) joining neighbours")
_add(NonnestingMatching, "crossings", nonnesting_crossings, "pairs of crossing arcs")
_add(NonnestingMatching, "first_arc", nonnesting_first_arc, "the other end of the arc at 1, less one")


def polyomino_width(p: ParallelogramPolyomino) -> int:
    """The number of columns."""
    return p.width


def polyomino_height(p: ParallelogramPolyomino) -> int:
    """The number of rows."""
    return p.height


def polyomino_area(p: ParallelogramPolyomino) -> int:
    """The number of cells."""
    return p.area


def polyomino_first_column(p: ParallelogramPolyomino) -> int:
    """The height of the first column (0 if empty)."""
    return p.columns[0][1] + 1 if p.columns else 0


def polyomino_last_column(p: ParallelogramPolyomino) -> int:
    """The height of the last column (0 if empty)."""
    return p.columns[-1][1] - p.columns[-1][0] + 1 if p.columns else 0


_add(ParallelogramPolyomino, "width", polyomino_width, "the number of columns")
_add(ParallelogramPolyomino, "height", polyomino_height, "the number of rows")
_add(ParallelogramPolyomino, "area", polyomino_area, "the number of cells")
_add(ParallelogramPolyomino, "first_column", polyomino_first_column, "the height of the first column")
_add(ParallelogramPolyomino, "last_column", polyomino_last_column, "the height of the last column")
