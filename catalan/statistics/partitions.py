"""Statistics of noncrossing partitions, noncrossing matchings and standard Young tableaux.

A noncrossing partition of size n is a set partition of 1..n whose blocks do not cross; a
noncrossing matching of size n pairs 1..2n by n non-crossing arcs; a tableau of size n is a
standard Young tableau of shape (n, n), a top and a bottom row.

References: G. Kreweras, "Sur les partitions non croisees d'un cycle", Discrete Math. 1 (1972)
(blocks, singletons); R. Simion, "Noncrossing partitions", Discrete Math. 217 (2000);
Stanley, *Catalan Numbers* (2015) (matchings, nestings); Stanley, EC2 (1999), 7.19 (descents
and major index of a standard Young tableau).
"""

from __future__ import annotations

from catalan._checks import expects
from catalan.families import NoncrossingMatching, NoncrossingPartition, YoungTableau
from catalan.statistics.base import register_statistic

__all__ = [
    "matching_depth",
    "matching_nestings",
    "matching_outer",
    "matching_short_arcs",
    "partition_block_of_1",
    "partition_blocks",
    "partition_largest_block",
    "partition_singletons",
    "tableau_descents",
    "tableau_major_index",
]


@expects(NoncrossingPartition)
def partition_blocks(p: NoncrossingPartition) -> int:
    """The number of blocks (Narayana distributed; Kreweras 1972)."""
    return len(p.blocks)


@expects(NoncrossingPartition)
def partition_singletons(p: NoncrossingPartition) -> int:
    """Blocks with one element."""
    return sum(1 for b in p.blocks if len(b) == 1)


@expects(NoncrossingPartition)
def partition_largest_block(p: NoncrossingPartition) -> int:
    """The size of a largest block (0 for the empty partition)."""
    return max((len(b) for b in p.blocks), default=0)


@expects(NoncrossingPartition)
def partition_block_of_1(p: NoncrossingPartition) -> int:
    """The size of the block that contains 1 (0 for the empty partition)."""
    return len(p.blocks[0]) if p.blocks else 0  # blocks are sorted by their least element


@expects(NoncrossingMatching)
def matching_short_arcs(m: NoncrossingMatching) -> int:
    """Short arcs: arcs (i, i + 1) joining neighbours."""
    return sum(1 for i, j in m.arcs if j == i + 1)


@expects(NoncrossingMatching)
def matching_outer(m: NoncrossingMatching) -> int:
    """Outer arcs: arcs under no other arc."""
    reach = count = 0
    for i, j in m.arcs:  # sorted by left end: an arc is outer if no earlier arc covers it
        if i > reach:
            count += 1
            reach = j
    return count


def _openers(m: NoncrossingMatching) -> bytearray:
    """``out[x - 1] = 1`` if point x opens an arc (its partner is larger), for x in 1..2n; O(n)."""
    out = bytearray(2 * m.size)
    for i, _ in m.arcs:
        out[i - 1] = 1
    return out


@expects(NoncrossingMatching)
def matching_nestings(m: NoncrossingMatching) -> int:
    """Nestings: pairs of arcs one of which lies under the other (i < k < l < j).

    In a noncrossing matching every arc under k others contributes k.
    """
    total = 0
    open_arcs = 0
    for x in _openers(m):  # O(n): whether each point 1..2n opens an arc
        if x:
            total += open_arcs
            open_arcs += 1
        else:
            open_arcs -= 1
    return total


@expects(NoncrossingMatching)
def matching_depth(m: NoncrossingMatching) -> int:
    """Depth: the largest number of arcs nested one under the other."""
    top = depth = 0
    for x in _openers(m):
        if x:
            depth += 1
            top = max(top, depth)
        else:
            depth -= 1
    return top


@expects(YoungTableau)
def tableau_descents(t: YoungTableau) -> int:
    """Descents: entries i with i + 1 in a lower row (here: i on top, i + 1 below)."""
    top = set(t.rows[0])
    return sum(1 for i in top if i + 1 not in top and i < 2 * t.size)


@expects(YoungTableau)
def tableau_major_index(t: YoungTableau) -> int:
    """Major index: the sum of the descents (Stanley, EC2, 7.19)."""
    top = set(t.rows[0])
    return sum(i for i in top if i + 1 not in top and i < 2 * t.size)


_add = register_statistic
_add(NoncrossingPartition, "blocks", partition_blocks, "the number of blocks")
_add(NoncrossingPartition, "singletons", partition_singletons, "blocks with one element")
_add(NoncrossingPartition, "largest_block", partition_largest_block, "the size of a largest block")
_add(NoncrossingPartition, "block_of_1", partition_block_of_1, "the size of the block of 1")
_add(NoncrossingMatching, "short_arcs", matching_short_arcs, "arcs (i, i + 1) joining neighbours")
_add(NoncrossingMatching, "outer_arcs", matching_outer, "arcs under no other arc")
_add(NoncrossingMatching, "nestings", matching_nestings, "pairs of nested arcs")
_add(NoncrossingMatching, "depth", matching_depth, "the most arcs nested one under another")
_add(YoungTableau, "descents", tableau_descents,
     "entries i in the top row with i + 1 in the bottom row")
_add(YoungTableau, "major_index", tableau_major_index, "the sum of the descents")
