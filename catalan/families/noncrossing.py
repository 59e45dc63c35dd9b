"""Noncrossing set partitions of 1..n and noncrossing perfect matchings of 1..2n.

Both are stored with their Dyck word, which is also their canonical code:

* a partition writes, for i = 1..n, an up step, then ``k`` down steps when i is the largest
  element of a block of size ``k`` (Biane's bijection; blocks become peaks);
* a matching writes an up step at the smaller end of each arc and a down step at the larger end.

No natural order of the block or arc tuples is monotone for a standard Dyck-word bijection (this
was checked exhaustively: lexicographic order of blocks, of restricted growth strings, of arcs,
of partner lists, against the words and their mirror images all fail from n = 3 or 4), so the
canonical order of both families is *the lexicographic order of these Dyck words* (0 < 1).
"""

from __future__ import annotations

import re
from collections import deque
from collections.abc import Iterable, Sequence
from typing import Any

from catalan._checks import MAX_TOKEN_DIGITS, is_integer, natural_token_value
from catalan.errors import InvalidArgument, InvalidObject
from catalan.families._shapes import DyckCoded
from catalan.families._tokens import parse_arcs

__all__ = [
    "InvalidNoncrossingMatching",
    "InvalidNoncrossingPartition",
    "NoncrossingMatching",
    "NoncrossingPartition",
    "PerfectMatchingBase",
    "check_perfect_matching",
    "check_set_partition",
    "dyck_to_matching_arcs",
    "dyck_to_partition_blocks",
    "matching_arcs_to_dyck",
    "parse_arcs",
    "parse_blocks",
    "partition_blocks_to_dyck",
]

_BLOCK = re.compile(r"\{([^{}]*)\}")


class InvalidNoncrossingPartition(InvalidObject):
    """Data that does not describe a noncrossing partition of 1..n."""


class InvalidNoncrossingMatching(InvalidObject):
    """Data that does not describe a noncrossing perfect matching of 1..2n."""




# -- the Dyck-word codes (trusted, O(n), iterative) -----------------------------------------------
def partition_blocks_to_dyck(blocks: Sequence[Sequence[int]]) -> tuple[int, ...]:
    """Biane's Dyck word of a noncrossing partition: for i = 1..n, an up step, then ``|B|`` down
    steps if i is the largest element of the block B.

    ``blocks`` is trusted (canonical form). O(n).

    >>> partition_blocks_to_dyck(((1, 3), (2,), (4,)))
    (1, 1, 0, 1, 0, 0, 1, 0)
    """
    n = sum(len(b) for b in blocks)
    size_at = [0] * (n + 2)
    for b in blocks:
        size_at[b[-1]] = len(b)
    out: list[int] = []
    for i in range(1, n + 1):
        out.append(1)
        k = size_at[i]
        if k:
            out.extend((0,) * k)
    return tuple(out)


def dyck_to_partition_blocks(steps: Sequence[int]) -> tuple[tuple[int, ...], ...]:
    """Inverse of :func:`partition_blocks_to_dyck`: the i-th up step pushes i on a stack, and a
    maximal run of k down steps pops the top k entries as one block (Biane 1997).

    The blocks are then listed by their least element (a bucket pass). ``steps`` is trusted.
    O(n).

    >>> dyck_to_partition_blocks((1, 1, 0, 1, 0, 0, 1, 0))
    ((1, 3), (2,), (4,))
    """
    n = len(steps) // 2
    by_min: list[tuple[int, ...] | None] = [None] * (n + 1)
    stack: list[int] = []
    run = 0
    i = 0
    for s in steps:
        if s:
            if run:
                block = tuple(stack[-run:])
                del stack[-run:]
                by_min[block[0]] = block
                run = 0
            i += 1
            stack.append(i)
        else:
            run += 1
    if run:
        block = tuple(stack[-run:])
        by_min[block[0]] = block
    return tuple(b for b in by_min if b is not None)


def matching_arcs_to_dyck(arcs: Sequence[tuple[int, int]]) -> tuple[int, ...]:
    """The Dyck word of a matching: 1 at the left end of each arc, 0 at the right end. O(n).

    >>> matching_arcs_to_dyck(((1, 4), (2, 3), (5, 6)))
    (1, 1, 0, 0, 1, 0)
    """
    out = [0] * (2 * len(arcs))
    for i, _ in arcs:
        out[i - 1] = 1
    return tuple(out)


def dyck_to_matching_arcs(steps: Sequence[int]) -> tuple[tuple[int, int], ...]:
    """Inverse of :func:`matching_arcs_to_dyck`: each down step closes the latest open up step. O(n).

    >>> dyck_to_matching_arcs((1, 1, 0, 0, 1, 0))
    ((1, 4), (2, 3), (5, 6))
    """
    partner = [0] * (len(steps) + 1)
    stack: list[int] = []
    for pos, s in enumerate(steps, start=1):
        if s:
            stack.append(pos)
        else:
            partner[stack.pop()] = pos
    return tuple((i, partner[i]) for i in range(1, len(steps) + 1) if partner[i])


# -- shared checks of set partitions and perfect matchings (also used by the nonnesting ones) -----
def check_set_partition(blocks: Iterable[Iterable[int]], error: type[ValueError]
                        ) -> tuple[tuple[int, ...], ...]:
    """The blocks sorted (each increasing, blocks by least element) if they partition 1..n.

    Raises ``error`` naming the block (by its input position) and entry: not an iterable, empty,
    a non-integer, an element out of 1..n, or one in two blocks. O(n log n).

    >>> check_set_partition([(3, 1), (2,)], ValueError)
    ((1, 3), (2,))
    """
    raw = []
    for k, block in enumerate(blocks):
        try:
            items = tuple(block)
        except TypeError:
            msg = f"block {k} is {block!r}, not an iterable of integers"
            raise error(msg) from None
        if not items:
            msg = f"block {k} is empty; blocks are non-empty"
            raise error(msg)
        for j, x in enumerate(items):
            if not is_integer(x):
                msg = f"entry {j} of block {k} is {x!r}; elements are integers 1..n"
                raise error(msg)
        raw.append(tuple(sorted(int(x) for x in items)))
    n = sum(len(b) for b in raw)
    owner = [-1] * (n + 1)
    for k, block in enumerate(raw):
        for x in block:
            if not 1 <= x <= n:
                msg = (f"block {k} contains {x}; the blocks have {n} elements in all, so they "
                       f"must partition 1..{n}")
                raise error(msg)
            if owner[x] >= 0:
                msg = f"{x} is in block {owner[x]} and in block {k}; blocks are disjoint"
                raise error(msg)
            owner[x] = k
    return tuple(sorted(raw))


def parse_blocks(text: str, error: type[ValueError]) -> list[list[int]]:
    """The blocks of ``"{1,3},{2},{4}"`` (spaces allowed), or ``error`` naming the position.

    >>> parse_blocks("{1, 3} {2}", ValueError)
    [[1, 3], [2]]
    """
    blocks = []
    pos = 0
    for k, match in enumerate(_BLOCK.finditer(text)):
        gap = text[pos : match.start()]
        if gap.replace(",", "").strip():
            msg = f"unexpected {gap.strip()!r} at position {pos} of {text!r}; write blocks as {{1,3}}"
            raise error(msg)
        pos = match.end()
        tokens = match.group(1).replace(",", " ").split()
        block = []
        for j, token in enumerate(tokens):
            value = natural_token_value(token)
            if value is None:
                msg = f"entry {j} of block {k} in {text!r} is {token!r}; elements are positive integers (ASCII digits, at most {MAX_TOKEN_DIGITS} of them)"
                raise error(msg)
            block.append(value)
        blocks.append(block)
    rest = text[pos:]
    if rest.replace(",", "").strip():
        msg = f"unexpected {rest.strip()!r} at position {pos} of {text!r}; write blocks as {{1,3}}"
        raise error(msg)
    return blocks


def check_perfect_matching(arcs: Iterable[tuple[int, int]], error: type[ValueError]
                           ) -> tuple[tuple[int, int], ...]:
    """The arcs as sorted pairs ``(i, j)``, ``i < j``, if they match 1..2n perfectly.

    Raises ``error`` naming the arc (by its input position): not a pair of integers, a loop, an
    end out of 1..2n, or a point in two arcs. O(n log n).

    >>> check_perfect_matching([(4, 1), (2, 3)], ValueError)
    ((1, 4), (2, 3))
    """
    pairs = []
    for k, item in enumerate(arcs):
        try:
            i, j = item
        except (TypeError, ValueError):
            msg = f"arc {k} is {item!r}, not a pair (i, j) of integers"
            raise error(msg) from None
        if not (is_integer(i) and is_integer(j)):
            msg = f"arc {k} is {item!r}; its ends must be integers"
            raise error(msg)
        if i == j:
            msg = f"arc {k} is {item!r}; an arc joins two different points"
            raise error(msg)
        pairs.append((int(min(i, j)), int(max(i, j))))
    m = 2 * len(pairs)
    partner = [0] * (m + 1)
    for k, (i, j) in enumerate(pairs):
        for x in (i, j):
            if not 1 <= x <= m:
                msg = f"arc {k} {(i, j)} has the end {x}, outside 1..{m} ({len(pairs)} arcs)"
                raise error(msg)
            if partner[x]:
                msg = f"the point {x} is an end of two arcs ({x}, {partner[x]}) and {(i, j)}"
                raise error(msg)
        partner[i] = j
        partner[j] = i
    return tuple(sorted(pairs))


# -- noncrossing partitions -----------------------------------------------------------------------
class NoncrossingPartition(DyckCoded):
    """A noncrossing partition of {1, ..., n}: no a < b < c < d with a, c in one block, b, d in another.

    Parameters
    ----------
    blocks : iterable of iterables of int
        The blocks, non-empty and together covering 1..n exactly once. They are stored sorted
        (each block increasing, blocks by their least element), so any order is accepted.

    Raises
    ------
    InvalidNoncrossingPartition
        Naming the offending block (by its position in the input) and entry: a non-integer, an
        empty block, an element out of 1..n, an element in two blocks, or two crossing blocks
        (with a witness a < b < c < d).

    Notes
    -----
    Canonical order: the lexicographic order (0 < 1) of Biane's Dyck word, which writes, for
    i = 1..n, an up step, then ``k`` down steps when i is the largest element of a block of size
    ``k`` (:func:`partition_blocks_to_dyck`; Biane, "Some properties of crossings and
    partitions", Discrete Math. 175 (1997)); blocks are then the peaks of the word. This word is the
    code used by ``==``, ``hash`` and ``<``, and the ``_dyck_word`` hook (``_dyck_order = +1``).
    The lexicographic order of the block tuples themselves is *not* used: no standard bijection
    is monotone for it. Validation is O(n) after an O(n log n) sort of the input.

    Text form: the blocks in braces, e.g. ``"{1,3},{2},{4}"``; the empty partition (n = 0) is
    ``""``. :meth:`parse` allows spaces.

    Examples
    --------
    >>> p = NoncrossingPartition([(1, 3), (2,), (4,)])
    >>> str(p), p.size, p.num_blocks
    ('{1,3},{2},{4}', 4, 3)
    >>> [str(q) for q in NoncrossingPartition.iterate(3)]
    ['{1},{2},{3}', '{1},{2,3}', '{1,2},{3}', '{1,3},{2}', '{1,2,3}']
    >>> NoncrossingPartition([(1, 3), (2, 4)])
    Traceback (most recent call last):
    ...
    catalan.families.noncrossing.InvalidNoncrossingPartition: blocks (1, 3) and (2, 4) cross: 1 < 2 < 3 < 4 with 1, 3 in the first and 2, 4 in the second
    """

    __slots__ = ("_word", "blocks")
    family = "noncrossing_partition"
    Invalid = InvalidNoncrossingPartition
    _shape_slot = "blocks"
    _shape_from_word = staticmethod(dyck_to_partition_blocks)
    blocks: tuple[tuple[int, ...], ...]
    _word: tuple[int, ...]

    def __init__(self, blocks: Iterable[Iterable[int]] = ()) -> None:
        canonical = check_set_partition(blocks, InvalidNoncrossingPartition)
        n = sum(len(b) for b in canonical)
        # Scan 1..n with the stack of open blocks: an element must close into the innermost one.
        index = [0] * (n + 1)  # position of each element inside its block
        for block in canonical:
            for j, x in enumerate(block):
                index[x] = j
        block_of = [None] * (n + 1)
        for block in canonical:
            for x in block:
                block_of[x] = block
        stack: list[tuple[int, ...]] = []
        for x in range(1, n + 1):
            block = block_of[x]
            j = index[x]
            if j == 0:
                if len(block) > 1:  # type: ignore[arg-type]
                    stack.append(block)  # type: ignore[arg-type]
                continue
            top = stack[-1]
            if top is not block:
                a = block[j - 1]  # type: ignore[index]
                b = max(y for y in top if y < x)
                d = min(y for y in top if y > x)
                msg = (f"blocks {block} and {top} cross: {a} < {b} < {x} < {d} with {a}, {x} in "
                       f"the first and {b}, {d} in the second")
                raise InvalidNoncrossingPartition(msg)
            if j == len(block) - 1:  # type: ignore[arg-type]
                stack.pop()
        object.__setattr__(self, "blocks", canonical)
        object.__setattr__(self, "_word", partition_blocks_to_dyck(canonical))

    @property
    def num_blocks(self) -> int:
        """The number of blocks (the statistic ``blocks``, Narayana-distributed).

        >>> NoncrossingPartition.parse("{1,4},{2},{3}").num_blocks
        3
        """
        return len(self.blocks)

    def __str__(self) -> str:
        return ",".join("{" + ",".join(map(str, b)) + "}" for b in self.blocks)

    def __repr__(self) -> str:
        return f"NoncrossingPartition({self.blocks!r})"

    @classmethod
    def parse(cls, text: str) -> NoncrossingPartition:
        """Build a partition from ``"{1,3},{2},{4}"`` (spaces allowed; ``""`` is n = 0).

        >>> NoncrossingPartition.parse("{1, 2} {3}").blocks
        ((1, 2), (3,))
        >>> NoncrossingPartition.parse("{1,x}")
        Traceback (most recent call last):
        ...
        catalan.families.noncrossing.InvalidNoncrossingPartition: entry 1 of block 0 in '{1,x}' is 'x'; elements are positive integers (ASCII digits, at most 20 of them)
        """
        text = cls._check_text(text)
        return cls(parse_blocks(text, InvalidNoncrossingPartition))



# -- perfect matchings: the shared base ----------------------------------------------------------
class PerfectMatchingBase(DyckCoded):
    """What the noncrossing and nonnesting matchings share: n arcs covering 1..2n, stored with
    ``i < j`` and sorted by ``i``, coded by the Dyck word with an up step at each left end and a
    down step at each right end (the code and the ``_dyck_word`` hook, ``_dyck_order = +1``), the
    text form ``"1-4 2-3 5-6"`` (``""`` for n = 0).

    A subclass says which arc each right end must close: the latest open one (``_lifo``: no two
    arcs cross) or the earliest (no two arcs nest); the message for an arc that does not
    (:meth:`_conflict`); and how the arcs come back from the word (``_shape_from_word``). The
    code, the trusted constructor, ``size`` and ``iterate`` come from :class:`DyckCoded`.
    """

    __slots__ = ("_word", "arcs")
    _shape_slot = "arcs"
    arcs: tuple[tuple[int, int], ...]
    _word: tuple[int, ...]
    _lifo: bool

    def __init__(self, arcs: Iterable[tuple[int, int]] = ()) -> None:
        canonical = check_perfect_matching(arcs, self.Invalid)
        m = 2 * len(canonical)
        partner = [0] * (m + 1)
        for i, j in canonical:
            partner[i], partner[j] = j, i
        open_arcs: deque[int] = deque()
        for x in range(1, m + 1):
            y = partner[x]
            if y > x:
                open_arcs.append(x)
                continue
            other = open_arcs.pop() if self._lifo else open_arcs.popleft()
            if other != y:
                raise self.Invalid(self._conflict((y, x), (other, partner[other])))
        object.__setattr__(self, "arcs", canonical)
        object.__setattr__(self, "_word", matching_arcs_to_dyck(canonical))

    @staticmethod
    def _conflict(arc: tuple[int, int], other: tuple[int, int]) -> str:  # pragma: no cover
        raise NotImplementedError

    def __str__(self) -> str:
        return " ".join(f"{i}-{j}" for i, j in self.arcs)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.arcs!r})"

    @classmethod
    def parse(cls, text: str) -> Any:
        """Build a matching from ``"1-4 2-3 5-6"`` (arcs separated by spaces and/or commas).

        >>> NoncrossingMatching.parse("1-2, 3-4").arcs
        ((1, 2), (3, 4))
        """
        text = cls._check_text(text)
        return cls(parse_arcs(text, cls.Invalid))


# -- noncrossing matchings ------------------------------------------------------------------------
class NoncrossingMatching(PerfectMatchingBase):
    """A noncrossing perfect matching of {1, ..., 2n}: n arcs, no two of them crossing.

    Parameters
    ----------
    arcs : iterable of pairs of int
        The n arcs ``(i, j)``; each pair is stored with ``i < j`` and the arcs sorted by ``i``, so
        any order is accepted. Together they cover 1..2n exactly once.

    Raises
    ------
    InvalidNoncrossingMatching
        Naming the offending arc (by its position in the input): not a pair of integers, a loop
        ``(i, i)``, an end out of 1..2n, a point in two arcs, or two crossing arcs.

    Notes
    -----
    Canonical order: the lexicographic order (0 < 1) of the Dyck word with an up step at the left
    end and a down step at the right end of each arc (:func:`matching_arcs_to_dyck`); that word is
    the code and the ``_dyck_word`` hook (``_dyck_order = +1``). Validation is O(n log n).

    Text form: the arcs as ``i-j`` separated by spaces, e.g. ``"1-4 2-3 5-6"``; n = 0 is ``""``.

    Examples
    --------
    >>> m = NoncrossingMatching([(2, 3), (1, 4), (5, 6)])
    >>> str(m), m.size, m.partner(3)
    ('1-4 2-3 5-6', 3, 2)
    >>> [str(x) for x in NoncrossingMatching.iterate(2)]
    ['1-2 3-4', '1-4 2-3']
    >>> NoncrossingMatching([(1, 3), (2, 4)])
    Traceback (most recent call last):
    ...
    catalan.families.noncrossing.InvalidNoncrossingMatching: the arcs (1, 3) and (2, 4) cross: 1 < 2 < 3 < 4
    """

    __slots__ = ()
    family = "noncrossing_matching"
    Invalid = InvalidNoncrossingMatching
    _lifo = True
    _shape_from_word = staticmethod(dyck_to_matching_arcs)

    @staticmethod
    def _conflict(arc: tuple[int, int], other: tuple[int, int]) -> str:
        (y, x), (top, end) = arc, other
        return f"the arcs {arc} and {other} cross: {y} < {top} < {x} < {end}"

    def partner(self, point: int) -> int:
        """The other end of the arc at ``point`` (O(n)).

        Raises
        ------
        ValueError
            If ``point`` is not in 1..2n.
        """
        for i, j in self.arcs:
            if point == i:
                return j
            if point == j:
                return i
        msg = f"point {point!r} is not in 1..{2 * self.size}"
        raise InvalidArgument(msg)
