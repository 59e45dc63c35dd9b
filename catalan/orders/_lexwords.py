"""Lazy lexicographic enumeration of the words accepted by a small automaton.

Every sequence family of :mod:`catalan` (Dyck words, parenthesis strings, Lukasiewicz words,
extended preorder codes of binary trees) is the set of words of one length accepted by a counter
automaton. :func:`lex_words` lists such a set in lexicographic order, lazily and without
recursion on the word length: a depth-first walk over the viable prefixes, and a table of all
suffixes of the last few letters per automaton state, so that most of the work is one tuple
concatenation per word.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterator, Sequence
from functools import cache
from itertools import chain, islice

from catalan.errors import InvalidArgument

__all__ = ["lex_blocks", "lex_words"]

Moves = Callable[[Hashable, int], Sequence[tuple[object, Hashable]]]


def lex_blocks(
    length: int,
    start: Hashable,
    moves: Moves,
    viable: Callable[[Hashable, int], bool],
    *,
    empty: tuple | str = (),
    tail: int = 12,
    first: tuple | str | None = None,
) -> Iterator[list]:
    """The words of :func:`lex_words`, in the same order, as one list per viable prefix of
    ``length - tail`` letters (the block that shares the prefix); same parameters.

    Callers that build one object per word can then do it block by block with C-level loops.
    With ``first`` (an accepted word) the enumeration starts at that word: the walk is rebuilt
    along its prefix in O(length), nothing before it is generated.

    >>> moves = lambda last, r: [((0,), 0), ((1,), 1)] if last == 0 else [((0,), 0)]
    >>> list(lex_blocks(3, 0, moves, lambda s, r: True, tail=1))
    [[(0, 0, 0), (0, 0, 1)], [(0, 1, 0)], [(1, 0, 0), (1, 0, 1)]]
    >>> list(lex_blocks(3, 0, moves, lambda s, r: True, tail=1, first=(0, 0, 1)))
    [[(0, 0, 1)], [(0, 1, 0)], [(1, 0, 0), (1, 0, 1)]]
    """

    @cache
    def suffixes(state: Hashable, remaining: int) -> tuple:
        # Depth at most ``tail``: a bounded recursion, independent of ``length``.
        if remaining == 0:
            return (empty,)
        out: list = []
        for unit, nxt in moves(state, remaining):
            if viable(nxt, remaining - 1):
                out.extend(map(unit.__add__, suffixes(nxt, remaining - 1)))
        return tuple(out)

    if not viable(start, length):
        return
    tail = min(tail, length, max(1, length // 2))  # a real prefix walk: small suffix tables
    head = length - tail
    # Blocks hold at most about _BLOCK_LETTERS letters, so long words come in short blocks and
    # the memory stays O(length) (a block of the suffix table's size would not, for large n).
    chunk = max(1, _BLOCK_LETTERS // max(length, 1))
    if head == 0:
        table = suffixes(start, length)
        skip = 0 if first is None else _position(table, first, first)
        yield from _chunks(iter(table[skip:]), len(table) - skip, chunk)
        return
    # Depth-first walk over the viable prefixes of length ``head``: one mutable prefix and a
    # stack of lazy child iterators, so memory stays O(length) whatever the alphabet.
    join = "".join if isinstance(empty, str) else _join_units

    def children(state: Hashable, remaining: int) -> Iterator[tuple]:
        return ((unit, nxt) for unit, nxt in moves(state, remaining) if viable(nxt, remaining - 1))

    prefix: list = []
    stack = [children(start, length)]
    if first is not None:
        # Replay ``first``'s prefix: each level's iterator stops just after the letter taken.
        state = start
        for depth in range(head):
            unit = first[depth : depth + 1]
            for taken, state in stack[-1]:  # noqa: B007 - ``state`` is the loop's product
                if taken == unit:
                    break
            else:
                msg = f"{first!r} is not a word of this enumeration (letter {depth})"
                raise InvalidArgument(msg)
            if depth + 1 < head:
                prefix.append(unit)
                stack.append(children(state, length - depth - 1))
        table = suffixes(state, tail)
        skip = _position(table, first[head:], first)
        words = map(join([*prefix, first[head - 1 : head]]).__add__, table[skip:])
        yield from _chunks(words, len(table) - skip, chunk)
    while stack:
        step = next(stack[-1], None)
        if step is None:
            stack.pop()
            if prefix:
                prefix.pop()
            continue
        unit, nxt = step
        if len(prefix) + 1 == head:
            words = map(join([*prefix, unit]).__add__, suffixes(nxt, tail))
            yield from _chunks(words, len(suffixes(nxt, tail)), chunk)
            continue
        prefix.append(unit)
        stack.append(children(nxt, length - len(prefix)))


def lex_words(
    length: int,
    start: Hashable,
    moves: Moves,
    viable: Callable[[Hashable, int], bool],
    *,
    empty: tuple | str = (),
    tail: int = 12,
    first: tuple | str | None = None,
) -> Iterator[tuple | str]:
    """Yield, in lexicographic order, every word of ``length`` letters accepted from ``start``.

    Parameters
    ----------
    length : int
        Number of letters of each word.
    start : hashable
        The automaton's initial state.
    moves : callable
        ``moves(state, remaining)`` returns (or yields) the ``(unit, next_state)`` pairs allowed
        when ``remaining`` letters (this one included) are still to be written, in increasing
        letter order; a unit is the letter as a word of length one (``(1,)`` or ``"("``).
    viable : callable
        ``viable(state, remaining)`` tells whether some accepted word continues from ``state``
        with exactly ``remaining`` more letters; ``viable(state, 0)`` is acceptance.
    empty : tuple or str
        The empty word: ``()`` for tuple words, ``""`` for strings.
    tail : int
        Length of the precomputed suffixes (a memory/speed trade-off, not a semantic choice).
    first : tuple or str, optional
        Start at this accepted word instead of the first one (the words before it are skipped
        without being generated).

    Examples
    --------
    Binary words of length 3 with no two consecutive ones:

    >>> moves = lambda last, r: [((0,), 0), ((1,), 1)] if last == 0 else [((0,), 0)]
    >>> list(lex_words(3, 0, moves, lambda s, r: True))
    [(0, 0, 0), (0, 0, 1), (0, 1, 0), (1, 0, 0), (1, 0, 1)]

    Notes
    -----
    Only viable prefixes are visited, so every visited prefix leads to at least one word; the
    walk keeps one mutable prefix and a stack of lazy child iterators (O(length) memory), and
    each prefix of ``length - tail`` letters is joined once to its table of suffixes, so most
    of the work is one tuple concatenation per word.
    """
    return chain.from_iterable(
        lex_blocks(length, start, moves, viable, empty=empty, tail=tail, first=first)
    )


_BLOCK_LETTERS = 1 << 16


def _position(table: tuple, suffix: tuple | str, word: tuple | str) -> int:
    try:
        return table.index(suffix)
    except ValueError:
        msg = f"{word!r} is not a word of this enumeration"
        raise InvalidArgument(msg) from None


def _chunks(words: Iterator, total: int, chunk: int) -> Iterator[list]:
    """``words`` (``total`` of them) as lists of at most ``chunk``."""
    if total <= chunk:
        yield list(words)
        return
    for _ in range(0, total, chunk):
        yield list(islice(words, chunk))


def _join_units(units: list[tuple]) -> tuple:
    """Concatenate one-letter tuples into one tuple."""
    return tuple(letter for unit in units for letter in unit)
