"""Ranking and unranking of every Catalan family, one object at a time or in numpy batches.

Every family class maps its canonical order onto the lexicographic order of Dyck words (``0 < 1``)
or onto its reverse (the Dyck-word hooks of :class:`~catalan.CatalanObject`). The rank of a Dyck
word is the number of Dyck words before it: at each up step that could have been a down step,
add the number of completions of the word that takes the down step there. Those numbers are
ballot numbers: the suffixes of length ``m`` from height ``h`` back to 0 number
``N(m, h) = (h + 1) / (d + 1) * binomial(m, u)`` with ``u = (m - h) / 2`` up and
``d = (m + h) / 2`` down steps.

Small sizes read ``N`` from a cached table (:func:`suffix_counts`); large sizes carry one binomial
coefficient along the word and update it with one multiplication and one exact division by a
small integer per step, so a call costs O(n) big-integer operations (O(n^2) bit operations) and
O(n) memory whatever ``n``.
"""

from __future__ import annotations

import sys
import threading
from collections.abc import Iterator, Sequence
from itertools import islice
from math import comb
from typing import TYPE_CHECKING

from catalan._checks import check_index_arg, check_size
from catalan.errors import ArgumentTypeError, IndexOutOfRange, InvalidArgument
from catalan.families import CatalanObject, InvalidDyckPath, family_class
from catalan.families.words import viable_height
from catalan.limits import check_object_size, check_work, rank_work
from catalan.numbers import catalan_number
from catalan.orders._lexwords import lex_words

if TYPE_CHECKING:  # numpy is imported where it is used: 'import catalan' stays quick
    import numpy as np
    from numpy.typing import ArrayLike, NDArray

__all__ = ["rank", "rank_array", "suffix_counts", "unrank", "unrank_array"]

#: Sizes up to this use the cached table of suffix counts; larger ones the rolling binomial.
TABLE_MAX_SIZE = 64
#: Largest size of the uint64 batch functions: a word of 2n <= 64 steps fits one uint64 (and
#: every rank is below C_32 < 2**56).
ARRAY_MAX_SIZE = 32

_ROWS: list[list[int]] = [[1]]  # _ROWS[m][h] = N(m, h), 0 <= h <= m
_ROWS_LOCK = threading.Lock()


def suffix_counts(m: int) -> list[list[int]]:
    """Return the cached table ``N`` with ``N[k][h]`` = Dyck suffixes of length ``k`` from height ``h``.

    The table has rows ``k = 0 .. m`` (row ``k`` has ``k + 1`` entries) and grows on demand; it is
    shared by every family and size. ``N[k][h]`` is zero when ``k - h`` is odd, and
    ``N[2n][0] == catalan_number(n)``.

    Parameters
    ----------
    m : int
        The longest suffix length needed.

    Returns
    -------
    list of list of int
        The table itself (do not modify it).

    Examples
    --------
    >>> N = suffix_counts(6)
    >>> N[6][0], N[5][1], N[4][2]
    (5, 5, 3)
    """
    m = check_size(m, "m")
    if len(_ROWS) <= m:
        with _ROWS_LOCK:  # rows are appended in order, once, even with several threads
            while len(_ROWS) <= m:
                prev = _ROWS[-1]
                k = len(_ROWS)
                row = [0] * (k + 1)
                for h in range(k + 1):
                    down = prev[h - 1] if h >= 1 else 0
                    up = prev[h + 1] if h + 1 <= k - 1 else 0
                    row[h] = down + up
                _ROWS.append(row)
    return _ROWS


# -- one Dyck word ---------------------------------------------------------------------------
def _rank_word(word: Sequence[int]) -> int:
    """Lexicographic rank (0 < 1) of a Dyck word among the Dyck words of its length."""
    length = len(word)
    if length <= 2 * TABLE_MAX_SIZE:
        table = suffix_counts(length)
        r = 0
        h = 0
        m = length
        for step in word:
            m -= 1
            if step:
                if h:
                    r += table[m][h - 1]
                h += 1
            else:
                h -= 1
        return r
    # Rolling binomial: at state (m steps left, height h) keep T = C(m, u), u ups left.
    m = length
    h = 0
    u = length // 2
    t = comb(m, u)
    r = 0
    for step in word:
        if step:
            if h:
                r += h * t // m  # N(m - 1, h - 1): the words that step down here
            t = t * u // m
            u -= 1
            h += 1
        else:
            t = t * (m - u) // m
            h -= 1
        m -= 1
    return r


def _unrank_word(n: int, index: int) -> tuple[int, ...]:
    """The Dyck word of size ``n`` with lexicographic rank ``index`` (trusted to be in range)."""
    length = 2 * n
    out = [0] * length
    if n <= TABLE_MAX_SIZE:
        table = suffix_counts(length)
        h = 0
        m = length
        for i in range(length):
            m -= 1
            if h:
                c = table[m][h - 1]
                if index < c:
                    h -= 1
                    continue
                index -= c
            out[i] = 1
            h += 1
        return tuple(out)
    m = length
    h = 0
    u = n
    t = comb(m, u)
    for i in range(length):
        c = h * t // m if h else 0
        if index < c:
            t = t * (m - u) // m
            h -= 1
        else:
            index -= c
            out[i] = 1
            t = t * u // m
            u -= 1
            h += 1
        m -= 1
    return tuple(out)


def _check_index(cls: type[CatalanObject], n: int, index: object, total: int) -> int:
    i = check_index_arg(index, "index")
    if i < 0:
        i += total
    if not 0 <= i < total:
        msg = (f"index {index} is out of range for {cls.family} of size {n}: valid indices are "
               f"0 to {total - 1} (or -{total} to -1 from the end)")
        raise IndexOutOfRange(msg)
    return i


def rank(obj: CatalanObject) -> int:
    """Return the index of ``obj`` in its family's canonical order: ``list(iterate(f, n)).index(obj)``.

    Parameters
    ----------
    obj : CatalanObject
        An object of any registered family.

    Returns
    -------
    int
        ``0 <= rank(obj) < catalan_number(obj.size)``; the inverse of :func:`unrank`.

    Raises
    ------
    TypeError
        If ``obj`` is not a family object.
    catalan.TooMuchWork
        If :func:`catalan.limits.rank_work` is over the work limit (``n`` over about 120,000 by
        default; :func:`catalan.set_work_limit`).

    Notes
    -----
    Runtime complexity: O(n) table look-ups for n <= 64, otherwise O(n) multiplications and
    exact divisions of O(n)-bit integers by small integers (a few milliseconds at n = 1000).

    Examples
    --------
    >>> from catalan import BinaryTree, Parentheses
    >>> rank(Parentheses("(())()")), rank(BinaryTree.parse("[[.,.],.]"))
    (2, 1)
    """
    if not isinstance(obj, CatalanObject):
        msg = f"rank expects a Catalan family object, got {type(obj).__name__}: {obj!r}"
        raise ArgumentTypeError(msg)
    check_work(rank_work(obj.size), f"ranking at size {obj.size:,}")
    word = obj._dyck_word()
    r = _rank_word(word)
    if type(obj)._dyck_order == -1:
        r = catalan_number(len(word) // 2) - 1 - r
    return r


def unrank(family: str | type[CatalanObject], n: int, index: int) -> CatalanObject:
    """Return the object of size ``n`` at ``index`` in the canonical order: ``list(iterate(family, n))[index]``.

    Parameters
    ----------
    family : str or type
        A registered family name (or class).
    n : int
        The size.
    index : int
        ``0 <= index < catalan_number(n)``; negative indices count from the end as for a list.

    Returns
    -------
    CatalanObject

    Raises
    ------
    IndexError
        If ``index`` is out of range; the message gives the valid range.
    UnknownFamily, TypeError, ValueError
        For a bad family name, size or index type.

    Notes
    -----
    Same cost as :func:`rank`, plus the family's O(n) conversion from its Dyck word.

    Examples
    --------
    >>> str(unrank("dyck_path", 3, 3))
    '110100'
    >>> [str(unrank("parentheses", 3, i)) for i in (0, -1)]
    ['((()))', '()()()']
    >>> unrank("binary_tree", 3, 5)
    Traceback (most recent call last):
    ...
    catalan.errors.IndexOutOfRange: index 5 is out of range for binary_tree of size 3: valid indices are 0 to 4 (or -5 to -1 from the end)
    """
    cls = family_class(family)
    n = check_object_size(n)
    check_work(rank_work(n), f"unranking at size {n:,}")
    total = catalan_number(n)
    i = _check_index(cls, n, index, total)
    if cls._dyck_order == -1:
        i = total - 1 - i
    return cls._from_dyck_word(_unrank_word(n, i))


# -- rank ranges -----------------------------------------------------------------------------
def _down_first(height: int, _remaining: int) -> tuple:
    return ((0,), height - 1), ((1,), height + 1)


def _up_first(height: int, _remaining: int) -> tuple:
    return ((1,), height + 1), ((0,), height - 1)


#: From this size on, :func:`dyck_words_from` steps from word to word by :func:`_lex_successors`
#: instead of the prefix walk of :func:`~catalan.orders._lexwords.lex_words`, whose restart at a
#: given word costs about 7 us a letter in Python (1.4 s at n = 10^5). Per word the two cost
#: the same at n = 100 (7.5-7.8 us, CPU, shared machine); the walk is 1.7-2.5x faster at n = 13-30,
#: the successor 1.3x at n = 1000.
SUCCESSOR_MIN_SIZE = 100


def dyck_words_from(n: int, index: int, *, reverse: bool = False) -> Iterator[tuple[int, ...]]:
    """Yield the Dyck words of size ``n`` in lexicographic order starting at rank ``index``.

    With ``reverse=True`` the order is reversed (the words of rank ``index``, ``index - 1``, ...).
    Nothing before the starting word is generated: it is unranked (O(n) big-integer work; the
    first and the last word are written down directly, so ``index = 0`` costs O(n) whatever
    ``n``), then the words follow one another: by :func:`catalan.orders._lexwords.lex_words`,
    resumed from it, below :data:`SUCCESSOR_MIN_SIZE`, and by :func:`_lex_successors` from it on.

    >>> ["".join(map(str, w)) for w in dyck_words_from(3, 2)]
    ['110010', '110100', '111000']
    >>> ["".join(map(str, w)) for w in dyck_words_from(3, 1, reverse=True)]
    ['101100', '101010']
    """
    n = check_object_size(n)
    index = check_index_arg(index, "index")
    if index == 0:  # the least word, (10)^n: no count and no unranking
        first: tuple[int, ...] = (1, 0) * n
    else:
        total = catalan_number(n)
        if not 0 <= index < total:
            msg = (f"index {index} is out of range for Dyck words of size {n}: valid indices are "
                   f"0 to {total - 1}")
            raise IndexOutOfRange(msg)
        if index == total - 1:  # the greatest word, 1^n 0^n
            first = (1,) * n + (0,) * n
        else:
            check_work(rank_work(n), f"unranking at size {n:,}")
            first = _unrank_word(n, index)
    return _words_after(first, reverse=reverse)


def _words_after(first: tuple[int, ...], *, reverse: bool) -> Iterator[tuple[int, ...]]:
    """``first`` and the Dyck words after it (before it with ``reverse``), by the faster engine."""
    if len(first) >= 2 * SUCCESSOR_MIN_SIZE:
        return _lex_successors(first, reverse=reverse)
    # The lexicographic engine of the families, restarted at the first word; the reversed
    # order is the lexicographic order of the reversed alphabet (up before down).
    moves = _up_first if reverse else _down_first
    return lex_words(len(first), 0, moves, viable_height, first=first)


def _lex_successors(first: tuple[int, ...], *, reverse: bool = False) -> Iterator[tuple[int, ...]]:
    """Yield ``first`` and the Dyck words after it in lexicographic order (``0 < 1``; with
    ``reverse``, the words before it, in decreasing order).

    The next word keeps the longest prefix it can: scanning from the end, with ``h`` the height
    after the letter, the last down step that can become an up step (``h + 2`` does not exceed
    the ``r`` letters left) turns up and is followed by the least suffix, ``0^(h + 2)`` then
    ``(10)^((r - h - 2) / 2)``. Reversed: the last up step that can become a down step
    (``h >= 2``) turns down, followed by the greatest suffix, ``1^u 0^(u + h - 2)``. Each step
    rewrites only the suffix it scanned; the new tuple is one C-level copy of ``2n`` letters.
    Iterative; O(n) memory.

    >>> ["".join(map(str, w)) for w in _lex_successors((1, 0, 1, 1, 0, 0))]
    ['101100', '110010', '110100', '111000']
    >>> ["".join(map(str, w)) for w in _lex_successors((1, 1, 0, 0, 1, 0), reverse=True)]
    ['110010', '101100', '101010']
    """
    word = first
    length = len(word)
    while True:
        yield word
        h = 0  # the height after position j
        for j in range(length - 1, -1, -1):
            if reverse:
                if word[j]:
                    if h >= 2:
                        u = (length - 1 - j - h + 2) // 2
                        word = word[:j] + (0,) + (1,) * u + (0,) * (u + h - 2)
                        break
                    h -= 1
                else:
                    h += 1
            elif word[j]:
                h -= 1
            else:
                r = length - 1 - j
                if h + 2 <= r:
                    word = word[:j] + (1,) + (0,) * (h + 2) + (1, 0) * ((r - h - 2) // 2)
                    break
                h += 1
        else:
            return


def iterate_range(family: str | type[CatalanObject], n: int, start: int | None = None,
                  stop: int | None = None) -> Iterator[CatalanObject]:
    """Yield the objects of ranks ``start <= r < stop``: ``iter(list(iterate(family, n))[start:stop])``.

    ``start`` and ``stop`` follow slice semantics (``None``, negative and out-of-range values
    allowed). Objects before ``start`` are never built, so a large enumeration can be split
    across workers by rank ranges. This is what :func:`catalan.iterate` does when given
    ``start`` or ``stop``.

    >>> [str(t) for t in iterate_range("binary_tree", 3, 1, 3)]
    ['[.,[[.,.],.]]', '[[.,.],[.,.]]']
    """
    cls = family_class(family)
    n = check_object_size(n)
    for name, value in (("start", start), ("stop", stop)):
        if value is not None:
            check_index_arg(value, name)
    reverse = cls._dyck_order == -1
    if not start and (stop is None or stop >= 0):  # from the first object: no count needed
        if stop == 0:
            return iter(())
        # the first object is the least Dyck word, or the greatest for a reversed family
        first = (1,) * n + (0,) * n if reverse else (1, 0) * n
        words = _words_after(first, reverse=reverse)
        if stop is not None:  # the words end by themselves if there are fewer
            words = _take(words, stop)
        return map(cls._from_dyck_word, words)
    if start not in (None, 0, -1):  # an unranking follows: its work is checked before the count
        check_work(rank_work(n), f"unranking at size {n:,}")
    total = catalan_number(n)
    lo, hi, _ = slice(start, stop).indices(total)
    if hi <= lo:
        return iter(())
    words = dyck_words_from(n, total - 1 - lo, reverse=True) if reverse else dyck_words_from(n, lo)
    if hi < total:  # else the words end by themselves (hi - lo may be beyond sys.maxsize)
        words = _take(words, hi - lo)
    return map(cls._from_dyck_word, words)


def _take(items: Iterator, k: int) -> Iterator:
    """The first ``k`` items, for any ``k`` (:func:`itertools.islice` stops at ``sys.maxsize``)."""
    if k <= sys.maxsize:
        return islice(items, k)
    return (item for item, _ in zip(items, range(k)))


# -- numpy batches ---------------------------------------------------------------------------
def _array_table() -> NDArray[np.uint64]:
    import numpy as np
    table = suffix_counts(2 * ARRAY_MAX_SIZE)
    out = np.zeros((2 * ARRAY_MAX_SIZE + 1, 2 * ARRAY_MAX_SIZE + 2), dtype=np.uint64)
    for m, row in enumerate(table[: 2 * ARRAY_MAX_SIZE + 1]):
        out[m, : len(row)] = row
    return out


_ARRAY_TABLE: NDArray[np.uint64] | None = None


def _uint64_table() -> NDArray[np.uint64]:
    global _ARRAY_TABLE
    if _ARRAY_TABLE is None:
        _ARRAY_TABLE = _array_table()
    return _ARRAY_TABLE


def check_array_size(n: object) -> int:
    """``n`` checked by :func:`~catalan._checks.check_size` and ``n <= ARRAY_MAX_SIZE`` (shared with :mod:`catalan.orders.arrays`)."""
    n = check_size(n, "n")
    if n > ARRAY_MAX_SIZE:
        msg = (f"n = {n} is too large for uint64 ranks and packed words (2n steps do not fit in "
               f"uint64); the array functions take n <= {ARRAY_MAX_SIZE}")
        raise InvalidArgument(msg)
    return n


def _as_bits(words: ArrayLike, n: int) -> NDArray[np.uint8]:
    """Words as a (k, 2n) uint8 array of 0/1, from packed uint64 (1-d) or 0/1 rows (2-d)."""
    import numpy as np

    try:
        arr = np.asarray(words)
    except (ValueError, TypeError, OverflowError):  # ragged rows, or entries numpy cannot hold
        shown = repr(words) if len(repr(words)) <= 60 else repr(words)[:57] + "..."
        msg = (f"words must be a 1-d array of packed integers or a 2-d array of shape (k, {2 * n})"
               f" with rows of equal length; got {shown}")
        raise ValueError(msg) from None
    if arr.ndim == 1 and arr.size == 0:
        return np.zeros((0, 2 * n), dtype=np.uint8)
    if arr.ndim == 1:
        if arr.dtype.kind not in "ui":
            msg = f"packed words must be an integer array, got dtype {arr.dtype}"
            raise ArgumentTypeError(msg)
        if arr.dtype.kind == "i" and (arr < 0).any():
            row = int(np.flatnonzero(arr < 0)[0])
            msg = f"packed word {row} is negative ({int(arr[row])}); words are non-negative"
            raise InvalidArgument(msg)
        packed = arr.astype(np.uint64)
        if 2 * n < 64 and (packed >> np.uint64(2 * n)).any():
            row = int(np.flatnonzero(packed >> np.uint64(2 * n))[0])
            msg = (f"packed word {row} ({int(packed[row])}) has bits above the {2 * n} steps of "
                   f"a size-{n} word")
            raise InvalidArgument(msg)
        shifts = np.arange(2 * n - 1, -1, -1, dtype=np.uint64)
        return ((packed[:, None] >> shifts) & np.uint64(1)).astype(np.uint8)
    if arr.ndim != 2 or arr.shape[1] != 2 * n:
        msg = (f"words must be a 1-d array of packed integers or a 2-d array of shape (k, {2 * n}); "
               f"got shape {arr.shape}")
        raise InvalidArgument(msg)
    if arr.dtype.kind not in "uib":
        msg = f"0/1 rows must be an integer or boolean array, got dtype {arr.dtype}"
        raise ArgumentTypeError(msg)
    if arr.size and not np.isin(arr, (0, 1)).all():
        row = int(np.nonzero(~np.isin(arr, (0, 1)).all(axis=1))[0][0])
        msg = f"row {row} of the words has entries other than 0 and 1: {arr[row].tolist()}"
        raise InvalidArgument(msg)
    return arr.astype(np.uint8)


def rank_array(family: str | type[CatalanObject], n: int, words: ArrayLike) -> NDArray[np.uint64]:
    """Return the family ranks of a batch of Dyck words: ``[rank(f._from_dyck_word(w)) for w in words]``.

    Parameters
    ----------
    family : str or type
        The family whose canonical order the ranks refer to (see :func:`enumerate_array` for
        which Dyck word encodes which object).
    n : int
        The size, ``0 <= n <= 32``.
    words : array_like
        Either a 1-d integer array of packed words (step ``i`` is bit ``2n - 1 - i``, so the
        first step is the most significant bit and numeric order is lexicographic order) or a
        2-d array of shape ``(k, 2n)`` of 0/1 steps (1 = up).

    Returns
    -------
    numpy.ndarray of uint64, shape (k,)

    Raises
    ------
    catalan.InvalidDyckPath
        If a row is not a Dyck word (the first such row is named).
    ValueError
        If ``n > 32`` or the array has the wrong shape or entries.

    Notes
    -----
    Vectorised over the batch: 2n numpy passes over k entries, O(k n) in all.

    Examples
    --------
    >>> rank_array("dyck_path", 2, [0b1010, 0b1100]).tolist()
    [0, 1]
    >>> rank_array("parentheses", 2, [[1, 0, 1, 0], [1, 1, 0, 0]]).tolist()
    [1, 0]
    """
    import numpy as np
    cls = family_class(family)
    n = check_array_size(n)
    bits = _as_bits(words, n)
    k = bits.shape[0]
    table = _uint64_table()
    r = np.zeros(k, dtype=np.uint64)
    h = np.zeros(k, dtype=np.int64)
    bad = np.zeros(k, dtype=bool)
    length = 2 * n
    for i in range(length):
        m = length - 1 - i
        up = bits[:, i].astype(bool)
        add = up & (h > 0)
        r += np.where(add, table[m, np.maximum(h - 1, 0)], np.uint64(0))
        h += np.where(up, 1, -1)
        bad |= (h < 0) | (h > m)
    if k and bad.any():
        row = int(np.argmax(bad))
        text = "".join(map(str, bits[row].tolist()))
        msg = f"row {row} of the words, {text}, is not a Dyck word of size {n}"
        raise InvalidDyckPath(msg)
    if cls._dyck_order == -1:
        r = np.uint64(catalan_number(n) - 1) - r
    return r


def unrank_array(family: str | type[CatalanObject], n: int, ranks: ArrayLike, *,
                 layout: str = "packed") -> NDArray:
    """Return the Dyck words of the objects of the given family ranks: the inverse of :func:`rank_array`.

    Parameters
    ----------
    family : str or type
        The family whose canonical order the ranks refer to.
    n : int
        The size, ``0 <= n <= 32``.
    ranks : array_like of int
        Ranks, ``0 <= r < catalan_number(n)``.
    layout : {"packed", "bits"}
        ``"packed"``: a uint64 array, step ``i`` in bit ``2n - 1 - i``; ``"bits"``: a uint8
        array of shape ``(k, 2n)`` of 0/1 steps.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    IndexError
        If a rank is out of range (the first one is named, with the valid range).

    Examples
    --------
    >>> [bin(w) for w in unrank_array("dyck_path", 2, [0, 1])]
    ['0b1010', '0b1100']
    >>> unrank_array("dyck_path", 2, [1], layout="bits").tolist()
    [[1, 1, 0, 0]]
    """
    import numpy as np
    cls = family_class(family)
    n = check_array_size(n)
    check_layout(layout)
    total = catalan_number(n)
    raw = np.asarray(ranks)
    if raw.dtype.kind not in "ui" and raw.size:
        msg = f"ranks must be integers, got dtype {raw.dtype}"
        raise ArgumentTypeError(msg)
    raw = raw.reshape(-1)
    outside = (raw < 0) | (raw >= total) if raw.dtype.kind == "i" else raw >= total
    if outside.any():
        bad = raw[int(np.argmax(outside))]
        msg = f"rank {bad} is out of range for {cls.family} of size {n}: valid ranks are 0 to {total - 1}"
        raise IndexOutOfRange(msg)
    r = raw.astype(np.uint64)
    if cls._dyck_order == -1:
        r = np.uint64(total - 1) - r
    table = _uint64_table()
    length = 2 * n
    k = r.shape[0]
    h = np.zeros(k, dtype=np.int64)
    packed = np.zeros(k, dtype=np.uint64)
    bits = np.zeros((k, length), dtype=np.uint8) if layout == "bits" else None
    for i in range(length):
        m = length - 1 - i
        c = np.where(h > 0, table[m, np.maximum(h - 1, 0)], np.uint64(0))
        up = r >= c
        r = np.where(up, r - c, r)
        h += np.where(up, 1, -1)
        if bits is not None:
            bits[:, i] = up
        else:
            packed = (packed << np.uint64(1)) | up.astype(np.uint64)
    return bits if bits is not None else packed


LAYOUTS = ("packed", "bits")


def check_layout(layout: object) -> None:
    """Refuse a ``layout`` that is not one of :data:`LAYOUTS` (shared with :mod:`catalan.orders.arrays`)."""
    if layout not in LAYOUTS:
        msg = f"unknown layout {layout!r}; choose one of {', '.join(LAYOUTS)}"
        raise InvalidArgument(msg)
