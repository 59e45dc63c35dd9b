"""Nonnesting set partitions of 1..n and nonnesting perfect matchings of 1..2n.

Both are drawn as arc diagrams: a matching's arcs, and a partition's arcs between consecutive
elements of each block. *Nonnesting*: no arc lies strictly inside another (no ``i < k < l < j``
with arcs ``(i, j)`` and ``(k, l)``). In both families the left and right ends of the arcs
determine the object: reading the points left to right, each right end closes the *earliest*
open arc (a queue), where a noncrossing diagram closes the latest one (a stack). Hence the
classical bijections with the noncrossing families that keep the ends (Chen, Deng, Du, Stanley
and Yan, "Crossings and nestings of matchings and partitions", Trans. Amer. Math. Soc. 359
(2007); Athanasiadis, "On noncrossing and nonnesting partitions for classical reflection
groups", Electron. J. Combin. 5 (1998); Stanley, *Catalan Numbers* (2015), items 61 and 77).

Each object is stored with a Dyck word that is its code: a matching writes an up step at each
left end and a down step at each right end; a partition writes the Biane word
(:func:`~catalan.families.noncrossing.partition_blocks_to_dyck`) of the noncrossing partition
with the same ends. Every operation is O(n) and iterative.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Iterable, Sequence

from catalan.errors import InvalidObject
from catalan.families._shapes import DyckCoded
from catalan.families.noncrossing import (
    PerfectMatchingBase,
    check_set_partition,
    dyck_to_partition_blocks,
    parse_blocks,
    partition_blocks_to_dyck,
)

__all__ = [
    "InvalidNonnestingMatching",
    "InvalidNonnestingPartition",
    "NonnestingMatching",
    "NonnestingPartition",
    "blocks_from_ends",
    "dyck_to_nonnesting_arcs",
]


class InvalidNonnestingPartition(InvalidObject):
    """Data that does not describe a nonnesting partition of 1..n."""


class InvalidNonnestingMatching(InvalidObject):
    """Data that does not describe a nonnesting perfect matching of 1..2n."""


def dyck_to_nonnesting_arcs(steps: Sequence[int]) -> tuple[tuple[int, int], ...]:
    """The nonnesting matching of a Dyck word: each down step closes the earliest open up step. O(n).

    >>> dyck_to_nonnesting_arcs((1, 1, 0, 0, 1, 0))
    ((1, 3), (2, 4), (5, 6))
    """
    queue: deque[int] = deque()
    arcs = []
    for pos, s in enumerate(steps, start=1):
        if s:
            queue.append(pos)
        else:
            arcs.append((queue.popleft(), pos))
    arcs.sort()
    return tuple(arcs)


def _ends(blocks: Iterable[Sequence[int]], n: int) -> tuple[list[bool], list[bool]]:
    """Which points are left ends and right ends of the arcs of a partition's blocks."""
    left = [False] * (n + 1)
    right = [False] * (n + 1)
    for b in blocks:
        for x, y in itertools.pairwise(b):
            left[x] = True
            right[y] = True
    return left, right


def blocks_from_ends(left: Sequence[bool], right: Sequence[bool], *, nesting: bool
                     ) -> tuple[tuple[int, ...], ...]:
    """The partition of 1..n whose arcs have these left and right ends (index 1..n).

    Each right end is joined to the latest open left end (``nesting=True``: the noncrossing
    partition) or to the earliest (``nesting=False``: the nonnesting one); at a point that is
    both, the arc ending there is closed first. ``left``/``right`` are trusted. O(n).

    >>> blocks_from_ends([0, 1, 1, 0, 0], [0, 0, 0, 1, 1], nesting=False)
    ((1, 3), (2, 4))
    >>> blocks_from_ends([0, 1, 1, 0, 0], [0, 0, 0, 1, 1], nesting=True)
    ((1, 4), (2, 3))
    """
    n = len(left) - 1
    nxt = [0] * (n + 1)
    has_prev = [False] * (n + 1)
    opened: deque[int] = deque()
    for i in range(1, n + 1):
        if right[i]:
            start = opened.pop() if nesting else opened.popleft()
            nxt[start] = i
            has_prev[i] = True
        if left[i]:
            opened.append(i)
    out = []
    for i in range(1, n + 1):
        if not has_prev[i]:
            block = [i]
            while nxt[block[-1]]:
                block.append(nxt[block[-1]])
            out.append(tuple(block))
    return tuple(out)


def _partition_word(blocks: tuple[tuple[int, ...], ...], n: int) -> tuple[int, ...]:
    left, right = _ends(blocks, n)
    return partition_blocks_to_dyck(blocks_from_ends(left, right, nesting=True))


def _partition_from_word(steps: Sequence[int]) -> tuple[tuple[int, ...], ...]:
    n = len(steps) // 2
    left, right = _ends(dyck_to_partition_blocks(steps), n)
    return blocks_from_ends(left, right, nesting=False)


class NonnestingPartition(DyckCoded):
    """A nonnesting partition of {1, ..., n}: joining consecutive elements of each block by arcs,
    no arc lies strictly inside another.

    Parameters
    ----------
    blocks : iterable of iterables of int
        The blocks, non-empty and together covering 1..n exactly once; stored sorted (each
        block increasing, blocks by their least element), so any order is accepted.

    Raises
    ------
    InvalidNonnestingPartition
        Naming the offending block and entry (a non-integer, an empty block, an element out of
        1..n or in two blocks), or two nested arcs.

    Notes
    -----
    Canonical order: the lexicographic order (0 < 1) of the code, the Biane word of the
    noncrossing partition with the same arc ends (``_dyck_order = +1``). Validation is O(n)
    after an O(n log n) sort of the input. Text form: the blocks in braces,
    ``"{1,3},{2,4}"``; ``""`` for n = 0.

    Examples
    --------
    >>> p = NonnestingPartition([(1, 3), (2, 4)])
    >>> str(p), p.size, p.num_blocks
    ('{1,3},{2,4}', 4, 2)
    >>> [str(q) for q in NonnestingPartition.iterate(3)]
    ['{1},{2},{3}', '{1},{2,3}', '{1,2},{3}', '{1,3},{2}', '{1,2,3}']
    >>> NonnestingPartition([(1, 4), (2, 3)])
    Traceback (most recent call last):
    ...
    catalan.families.nonnesting.InvalidNonnestingPartition: the arc (2, 3) of block (2, 3) lies inside the arc (1, 4) of block (1, 4)
    """

    __slots__ = ("_word", "blocks")
    family = "nonnesting_partition"
    Invalid = InvalidNonnestingPartition
    _shape_slot = "blocks"
    _shape_from_word = staticmethod(_partition_from_word)
    blocks: tuple[tuple[int, ...], ...]
    _word: tuple[int, ...]

    def __init__(self, blocks: Iterable[Iterable[int]] = ()) -> None:
        canonical = check_set_partition(blocks, InvalidNonnestingPartition)
        n = sum(len(b) for b in canonical)
        left, right = _ends(canonical, n)
        # The queue rule rebuilds the partition from its ends exactly when no two arcs nest; a
        # nesting is found as an arc that closes while an earlier-opened arc is still open.
        start_of = [0] * (n + 1)
        block_of: list[tuple[int, ...]] = [()] * (n + 1)
        for b in canonical:
            for x in b:
                block_of[x] = b
            for x, y in itertools.pairwise(b):
                start_of[y] = x
        opened: deque[int] = deque()
        closed = [False] * (n + 1)
        for i in range(1, n + 1):
            if right[i]:
                while opened and closed[opened[0]]:
                    opened.popleft()
                first = opened[0]
                if first != start_of[i]:
                    outer_end = next(y for x, y in zip(block_of[first], block_of[first][1:])
                                     if x == first)
                    msg = (f"the arc {(start_of[i], i)} of block {block_of[i]} lies inside the "
                           f"arc {(first, outer_end)} of block {block_of[first]}")
                    raise InvalidNonnestingPartition(msg)
                closed[start_of[i]] = True
            if left[i]:
                opened.append(i)
        object.__setattr__(self, "blocks", canonical)
        object.__setattr__(self, "_word", _partition_word(canonical, n))

    @property
    def num_blocks(self) -> int:
        """The number of blocks."""
        return len(self.blocks)

    def arcs(self) -> tuple[tuple[int, int], ...]:
        """The arcs ``(x, y)`` between consecutive elements of each block, by left end.

        >>> NonnestingPartition.parse("{1,3,4},{2}").arcs()
        ((1, 3), (3, 4))
        """
        return tuple(sorted((x, y) for b in self.blocks for x, y in itertools.pairwise(b)))

    def __str__(self) -> str:
        return ",".join("{" + ",".join(map(str, b)) + "}" for b in self.blocks)

    def __repr__(self) -> str:
        return f"NonnestingPartition({self.blocks!r})"

    @classmethod
    def parse(cls, text: str) -> NonnestingPartition:
        """Build a partition from ``"{1,3},{2,4}"`` (spaces allowed; ``""`` is n = 0)."""
        text = cls._check_text(text)
        return cls(parse_blocks(text, InvalidNonnestingPartition))



class NonnestingMatching(PerfectMatchingBase):
    """A nonnesting perfect matching of {1, ..., 2n}: n arcs, none strictly inside another.

    Parameters
    ----------
    arcs : iterable of pairs of int
        The n arcs ``(i, j)``, stored with ``i < j`` and sorted by ``i``; together they cover
        1..2n exactly once.

    Raises
    ------
    InvalidNonnestingMatching
        Naming the offending arc: not a pair of integers, a loop, an end out of 1..2n, a point in
        two arcs, or two nested arcs.

    Notes
    -----
    Canonical order: the lexicographic order (0 < 1) of the Dyck word with an up step at the
    left end and a down step at the right end of each arc, the code (``_dyck_order = +1``); the
    matching is rebuilt from it by closing, at each down step, the earliest open arc. Text form:
    the arcs as ``i-j``, ``"1-3 2-4 5-6"``; ``""`` for n = 0.

    Examples
    --------
    >>> m = NonnestingMatching([(2, 4), (1, 3)])
    >>> str(m), m.size
    ('1-3 2-4', 2)
    >>> [str(x) for x in NonnestingMatching.iterate(2)]
    ['1-2 3-4', '1-3 2-4']
    >>> NonnestingMatching([(1, 4), (2, 3)])
    Traceback (most recent call last):
    ...
    catalan.families.nonnesting.InvalidNonnestingMatching: the arc (2, 3) lies inside the arc (1, 4)
    """

    __slots__ = ()
    family = "nonnesting_matching"
    Invalid = InvalidNonnestingMatching
    _lifo = False  # nonnesting: the right ends come in the order of the left ends (a queue)

    @staticmethod
    def _conflict(arc: tuple[int, int], other: tuple[int, int]) -> str:
        return f"the arc {arc} lies inside the arc {other}"

    _shape_from_word = staticmethod(dyck_to_nonnesting_arcs)
