"""All Dyck words of one size as a numpy array, with a configurable memory limit.

The array functions (:func:`enumerate_array`, :func:`~catalan.orders.ranking.rank_array`,
:func:`~catalan.orders.ranking.unrank_array`, :func:`~catalan.samplers.uniform.sample_array`) hold Dyck words in
one of two layouts:

``"packed"`` (default)
    one ``uint64`` per word, step ``i`` (0-based) in bit ``2n - 1 - i``: the first step is the
    most significant bit, so numeric order is lexicographic order and ``1100`` is ``0b1100``.
    Sizes up to 32.
``"bits"``
    a ``uint8`` array of shape ``(k, 2n)`` holding the steps, 1 for up and 0 for down.

For a family other than ``dyck_path`` row ``r`` holds the Dyck word of the family's ``r``-th
object under the family's order-preserving (or reversing) encoding as a Dyck word:
``"("`` = 1 for parentheses, ``N`` = 1 for lattice paths, the ``1L0R`` word for binary trees
(and for the dual trees of triangulations), ``d`` ones then a zero per node but the last for
ordered trees and Lukasiewicz words.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from catalan.errors import TooLarge
from catalan.families import CatalanObject, family_class
from catalan.limits import get_memory_limit, human_bytes, set_memory_limit
from catalan.numbers import catalan_number
from catalan.orders.ranking import check_array_size, check_layout

if TYPE_CHECKING:  # numpy is imported where it is used: 'import catalan' stays quick
    import numpy as np
    from numpy.typing import NDArray

__all__ = ["ArrayTooLarge", "enumerate_array", "get_memory_limit", "set_memory_limit"]


class ArrayTooLarge(TooLarge):
    """An array enumeration whose result would exceed the memory limit (:mod:`catalan.limits`)."""


def _check_fits(n: int, count: int, layout: str) -> None:
    per_word = 8 if layout == "packed" else 2 * n + 8  # bits are built from the packed words
    need = count * per_word
    limit = get_memory_limit()
    if need > limit:
        what = ("packed uint64" if layout == "packed"
                else f"uint8 rows of {2 * n} steps (with the packed words they are built from)")
        msg = (f"the {count:,} words of size {n} take {need:,} bytes ({human_bytes(need)}) as {what}, "
               f"over the memory limit of {limit:,} bytes ({human_bytes(limit)}); raise it with "
               "catalan.set_memory_limit")
        raise ArrayTooLarge(msg)


def _prefixes(length: int) -> tuple[NDArray[np.uint64], NDArray[np.int64]]:
    """All Dyck prefixes of ``length`` steps (packed, sorted) and their end heights."""
    import numpy as np
    words = np.zeros(1, dtype=np.uint64)
    heights = np.zeros(1, dtype=np.int64)
    for _ in range(length):
        down = heights > 0
        w = np.concatenate(((words[down] << np.uint64(1)), (words << np.uint64(1)) | np.uint64(1)))
        h = np.concatenate((heights[down] - 1, heights + 1))
        order = np.argsort(w, kind="stable")
        words, heights = w[order], h[order]
    return words, heights


def _suffix_blocks(length: int) -> dict[int, NDArray[np.uint64]]:
    """For each height h, all Dyck suffixes of ``length`` steps from h to 0 (packed, sorted).

    Reading a prefix from 0 to h backwards with the steps swapped gives such a suffix.
    """
    import numpy as np
    words, heights = _prefixes(length)
    rev = np.zeros_like(words)
    for i in range(length):
        bit = (words >> np.uint64(i)) & np.uint64(1)
        rev |= (bit ^ np.uint64(1)) << np.uint64(length - 1 - i)
    out = {}
    for h in np.unique(heights).tolist():
        out[h] = np.sort(rev[heights == h])
    return out


def _packed_words(n: int) -> NDArray[np.uint64]:
    import numpy as np
    if n == 0:
        return np.zeros(1, dtype=np.uint64)
    half = n  # 2n steps: the first n and the last n
    heads, head_heights = _prefixes(half)
    tails = _suffix_blocks(half)
    sizes = np.array([tails[h].size if h in tails else 0 for h in head_heights.tolist()])
    out = np.empty(int(sizes.sum()), dtype=np.uint64)
    shift = np.uint64(half)
    pos = 0
    # One slice per head: blocks are contiguous and heads come in lexicographic order.
    for head, h, size in zip(heads.tolist(), head_heights.tolist(), sizes.tolist()):
        if size:
            np.bitwise_or(tails[h], np.uint64(head) << shift, out=out[pos : pos + size])
            pos += size
    return out


def enumerate_array(family: str | type[CatalanObject], n: int, *, layout: str = "packed") -> NDArray:
    """Return the Dyck words of all objects of size ``n`` of ``family``, in the family's canonical order.

    For ``dyck_path`` this is every Dyck word of size ``n`` in lexicographic order; row ``r`` is
    the word of ``unrank(family, n, r)`` (see the module notes for the other families).

    Parameters
    ----------
    family : str or type
        A registered family name (or class).
    n : int
        The size; ``n <= 32`` for the packed layout.
    layout : {"packed", "bits"}
        ``"packed"``: a 1-d ``uint64`` array, first step in the most significant of the ``2n``
        low bits (so the array is sorted). ``"bits"``: a ``uint8`` array of shape
        ``(C_n, 2n)`` of 0/1 steps.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    ArrayTooLarge
        If the result would exceed :func:`get_memory_limit` bytes (the message quotes the size).
    ValueError
        For an unknown layout or ``n > 32``.

    Notes
    -----
    Meet in the middle: every word is a first half (a Dyck prefix of n steps ending at height
    h) followed by a second half from h to 0. The halves are enumerated once (about
    ``binomial(n, n/2)`` of each) and each first half is combined with the sorted block of its
    second halves in one vectorised operation, so the cost is dominated by writing the output:
    tens of millions of words per second.

    Examples
    --------
    >>> [bin(w) for w in enumerate_array("dyck_path", 2)]
    ['0b1010', '0b1100']
    >>> enumerate_array("parentheses", 2, layout="bits").tolist()
    [[1, 1, 0, 0], [1, 0, 1, 0]]
    """
    import numpy as np
    cls = family_class(family)
    n = check_array_size(n)
    check_layout(layout)
    count = catalan_number(n)
    _check_fits(n, count, layout)
    packed = _packed_words(n)
    if cls._dyck_order == -1:
        packed = packed[::-1].copy()
    if layout == "packed":
        return packed
    out = np.empty((count, 2 * n), dtype=np.uint8)
    for i in range(2 * n):
        np.bitwise_and(packed >> np.uint64(2 * n - 1 - i), np.uint64(1), out=out[:, i], casting="unsafe")
    return out
