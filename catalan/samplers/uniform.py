"""Exactly uniform random objects of every Catalan family, by the cycle lemma.

A uniformly random arrangement of ``n`` up steps and ``n + 1`` down steps has exactly one cyclic
rotation whose proper prefixes all have height >= 0 (the cycle lemma of Dvoretzky and Motzkin):
the rotation that starts just after the first minimum of the prefix heights. That rotation is a
Dyck word followed by one down step, and every Dyck word of size ``n`` arises from exactly
``2n + 1`` arrangements, so dropping the last step gives a uniform Dyck word. Each family then
maps the word through its Dyck-word bijection, which keeps the distribution uniform.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from catalan._checks import check_optional_size, check_size, checked_rng
from catalan.errors import InvalidArgument
from catalan.families import CatalanObject, family_class
from catalan.limits import check_fits, check_object_size

if TYPE_CHECKING:  # numpy is imported where it is used: 'import catalan' stays quick
    import numpy as np
    from numpy.typing import NDArray

__all__ = ["iter_sample", "sample", "sample_array"]

_BATCH_MAX_SIZE = 1000  # sample(size=k) draws words of larger sizes one by one


def _arrangement(n: int, rng: np.random.Generator) -> NDArray[np.int8]:
    """A uniformly random 0/1 array with ``n`` ones and ``n + 1`` zeros.

    Fair coins give an arrangement that is uniform given its number ``k`` of ones; turning
    ``|k - n|`` uniformly chosen ones into zeros (or zeros into ones) keeps it uniform, because
    every arrangement with ``n`` ones is reached from the same number of (arrangement, subset)
    pairs. This costs one random bit per position instead of a shuffle.
    """
    import numpy as np
    length = 2 * n + 1
    raw = np.frombuffer(rng.bytes((length + 7) // 8), dtype=np.uint8)
    bits = np.unpackbits(raw)[:length].view(np.int8)
    excess = int(bits.sum(dtype=np.int64)) - n
    if excess:
        pool = np.flatnonzero(bits if excess > 0 else bits == 0)
        flip = pool[rng.choice(pool.size, size=abs(excess), replace=False)]
        bits[flip] = 0 if excess > 0 else 1
    return bits


def _one_word(n: int, rng: np.random.Generator) -> NDArray[np.int8]:
    import numpy as np
    bits = _arrangement(n, rng)
    length = 2 * n + 1
    steps = 2 * bits - 1
    heights = np.cumsum(steps, dtype=np.int32 if length < 2**31 else np.int64)
    start = int(np.argmin(heights)) + 1  # first minimum: the rotation of the cycle lemma
    return np.concatenate((bits[start:], bits[:start - 1]))


def _words(n: int, size: int, rng: np.random.Generator) -> NDArray[np.uint8]:
    import numpy as np
    length = 2 * n + 1
    base = np.zeros((size, length), dtype=np.uint8)
    base[:, :n] = 1
    bits = rng.permuted(base, axis=1)
    heights = np.cumsum(2 * bits.astype(np.int32) - 1, axis=1)
    start = np.argmin(heights, axis=1) + 1
    idx = (start[:, None] + np.arange(length - 1)) % length
    return np.take_along_axis(bits, idx, axis=1)


def sample_array(n: int, *, rng: Any = None, size: int | None = None) -> NDArray[np.uint8]:
    """Draw uniformly random Dyck words of size ``n`` as 0/1 arrays (1 = up).

    Parameters
    ----------
    n : int
        The size.
    rng : anything :func:`numpy.random.default_rng` accepts
        The source of randomness (a seed, a ``SeedSequence`` or a ``Generator``).
    size : int, optional
        ``None``: one word, shape ``(2n,)``. An integer ``k``: shape ``(k, 2n)``, one word per row,
        drawn in one vectorised pass (faster than ``k`` separate draws for small ``n``).

    Returns
    -------
    numpy.ndarray of uint8

    Notes
    -----
    Exactly uniform (cycle lemma), O(n) per word: random bits corrected to exactly ``n`` ones
    (single words) or one shuffle per row (batches), then one cumulative sum, one argmin and one
    rotation. A word of size 10^6 takes a few tens of milliseconds.

    Examples
    --------
    >>> import numpy as np
    >>> w = sample_array(5, rng=1)
    >>> w.shape, int(w.sum()), bool((np.cumsum(2 * w.astype(int) - 1) >= 0).all())
    ((10,), 5, True)
    >>> sample_array(3, rng=1, size=4).shape
    (4, 6)
    """
    import numpy as np
    n = check_size(n, "n")
    count = check_optional_size(size)
    check_fits((2 * n + 1) * (1 if count is None else max(count, 1)),  # + 1: a row's work
               f"{'a word' if count is None else f'{count:,} words'} of size {n:,} as uint8 steps")
    gen = checked_rng(rng)
    if count is None:
        return _one_word(n, gen).astype(np.uint8)
    if count == 0:  # no work arrays of 2n steps for no words
        return np.zeros((0, 2 * n), dtype=np.uint8)
    return _words(n, count, gen)


def sample(family: str | type[CatalanObject], n: int, *, rng: Any = None,
           size: int | None = None) -> CatalanObject | list[CatalanObject]:
    """Draw an object of size ``n`` of ``family`` uniformly at random (or a list of ``size`` of them).

    Parameters
    ----------
    family : str or type
        A registered family name (or class).
    n : int
        The size.
    rng : anything :func:`numpy.random.default_rng` accepts
        Same ``rng`` (seed), same objects; no global state is used.
    size : int, optional
        ``None`` for one object, ``k`` for a list of ``k`` independent objects.

    Returns
    -------
    CatalanObject or list of CatalanObject

    Raises
    ------
    UnknownFamily, TypeError, ValueError
        For a bad family, size or count.

    Notes
    -----
    A uniform Dyck word by the cycle lemma (:func:`sample_array`), mapped through the family's
    bijection with Dyck words: exactly uniform, O(n) per object.

    Examples
    --------
    >>> from catalan import BinaryTree
    >>> t = sample("binary_tree", 10, rng=7)
    >>> isinstance(t, BinaryTree), t.size
    (True, 10)
    >>> sample("dyck_path", 4, rng=7, size=3) == sample("dyck_path", 4, rng=7, size=3)
    True
    """
    cls = family_class(family)
    n = check_size(n, "n")
    count = check_optional_size(size)
    check_object_size(n, 1 if count is None else count)
    gen = checked_rng(rng)
    if count is None:
        return cls._from_dyck_word(tuple(_one_word(n, gen).tolist()))
    return list(_objects(cls, n, count, gen))


def iter_sample(family: str | type[CatalanObject], n: int, *, rng: Any = None,
                size: int) -> Iterator[CatalanObject]:
    """The objects of ``sample(family, n, rng=rng, size=size)``, one at a time.

    The same objects in the same order (the same random numbers are drawn), built as they are
    asked for: ``catalan sample`` prints each as it comes and reports its progress. The
    arguments are checked at the call, before the first object is drawn.

    Examples
    --------
    >>> it = iter_sample("dyck_path", 4, rng=7, size=3)
    >>> list(it) == sample("dyck_path", 4, rng=7, size=3)
    True
    """
    cls = family_class(family)
    n = check_size(n, "n")
    count = check_optional_size(size)
    if count is None:
        msg = "iter_sample needs size= (the number of objects)"
        raise InvalidArgument(msg)
    check_object_size(n, count)
    return _objects(cls, n, count, checked_rng(rng))


def _objects(cls: type[CatalanObject], n: int, count: int,
             gen: np.random.Generator) -> Iterator[CatalanObject]:
    """``count`` uniform objects of ``cls`` of size ``n`` drawn with ``gen`` (see :func:`sample`)."""
    make = cls._from_dyck_word
    if n > _BATCH_MAX_SIZE:  # large words one at a time: no (size, 2n) work arrays
        for _ in range(count):
            yield make(tuple(_one_word(n, gen).tolist()))
        return
    for row in _words(n, count, gen).tolist():
        yield make(tuple(row))
