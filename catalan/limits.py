"""The memory limit: work whose result cannot fit is refused before it starts.

One limit, :func:`get_memory_limit` bytes (2 GiB by default, changed with
:func:`set_memory_limit`), bounds every function that builds something whose size follows from
its arguments. Before any work starts, the function estimates the bytes its result (or its
largest work array) needs and raises :class:`~catalan.TooLarge` (a :class:`ValueError`) naming
the estimate and the limit if it is over. The estimates are lower bounds, so nothing that fits is
refused:

============================================  ==================================================
operation                                     estimate
============================================  ==================================================
``count``, :func:`~catalan.catalan_number`    ``2n`` bytes for n > 2000 (the prime sieve of
                                              Legendre's formula), else the ``2n``-bit result
:func:`~catalan.ballot_number`,               the result, ``(n + k) / 8`` bytes
:func:`~catalan.narayana_number`
one object of size ``n`` (``unrank``,         ``16 n + 64`` bytes: the ``2n`` steps of its Dyck
``iterate`` in any order, ``sample``,         word, one 8-byte reference each, and a header
``iter_dyck_gray``, ...)
``sample(..., size=k)``                       ``k`` objects
``sample_array(n, size=k)``                   ``(2n + 1) k`` bytes (``uint8`` rows)
the array functions (:mod:`catalan.orders.arrays`)   the array (``8`` bytes a word packed, ``2n + 8``
                                              as bits)
============================================  ==================================================

Time is not bounded by this rule: an enumeration of a size that fits still yields
``catalan_number(n)`` objects, and ``unrank`` costs O(n^2) bit operations.

>>> from catalan import TooLarge, unrank
>>> unrank("dyck_path", 10**9, 0)
Traceback (most recent call last):
...
catalan.errors.TooLarge: an object of size 1,000,000,000 would need at least 16,000,000,064 bytes (14.9 GiB), over the memory limit of 2,147,483,648 bytes (2.0 GiB); raise it with catalan.set_memory_limit
"""

from __future__ import annotations

from catalan._checks import check_size
from catalan.errors import TooLarge

__all__ = ["DEFAULT_MEMORY_LIMIT", "check_fits", "check_object_size", "get_memory_limit",
           "human_bytes", "object_bytes", "set_memory_limit"]

#: The memory limit when none is set: 2 GiB.
DEFAULT_MEMORY_LIMIT = 2 * 1024**3
_limit = [DEFAULT_MEMORY_LIMIT]


def get_memory_limit() -> int:
    """Return the largest result, in bytes, that a function of :mod:`catalan` may build (default 2 GiB).

    >>> get_memory_limit() > 0
    True
    """
    return _limit[0]


def set_memory_limit(nbytes: int | None) -> int:
    """Set the memory limit in bytes (``None`` restores 2 GiB); return the old one.

    Examples
    --------
    >>> from catalan import enumerate_array, set_memory_limit
    >>> old = set_memory_limit(1000)
    >>> enumerate_array("dyck_path", 10)
    Traceback (most recent call last):
    ...
    catalan.orders.arrays.ArrayTooLarge: the 16,796 words of size 10 take 134,368 bytes (131.2 KiB) as packed uint64, over the memory limit of 1,000 bytes (1000 B); raise it with catalan.set_memory_limit
    >>> _ = set_memory_limit(old)
    """
    old = _limit[0]
    _limit[0] = DEFAULT_MEMORY_LIMIT if nbytes is None else check_size(nbytes, "nbytes")
    return old


def human_bytes(nbytes: int) -> str:
    """``nbytes`` in the largest binary unit below it, e.g. ``'1.5 KiB'``.

    >>> human_bytes(1536), human_bytes(10), human_bytes(3 * 1024**5), human_bytes(10**400)
    ('1.5 KiB', '10 B', '3.0 PiB', 'about 10^384 PiB')
    """
    if nbytes >= 1024**5 * 10**15:  # beyond a float's exact range: say its order of magnitude
        return f"about 10^{len(str(nbytes // 1024**5)) - 1} PiB"
    value = float(nbytes)
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if value < 1024:
            return f"{value:.0f} {unit}" if unit == "B" else f"{value:.1f} {unit}"
        value /= 1024
    return f"{value:.1f} PiB"


def check_fits(need: int, what: str, error: type[TooLarge] = TooLarge) -> None:
    """Raise ``error`` if ``need`` bytes are over the limit; ``what`` says what takes them.

    >>> check_fits(10, "ten bytes")
    >>> check_fits(10**12, "a terabyte")
    Traceback (most recent call last):
    ...
    catalan.errors.TooLarge: a terabyte would need at least 1,000,000,000,000 bytes (931.3 GiB), over the memory limit of 2,147,483,648 bytes (2.0 GiB); raise it with catalan.set_memory_limit
    """
    limit = _limit[0]
    if need > limit:
        # the decimal exponent from the bit length: str() of a huge integer is refused by CPython
        shown = f"{need:,}" if need < 10**60 else f"about 10^{int(need.bit_length() * 0.30103)}"
        msg = (f"{what} would need at least {shown} bytes ({human_bytes(need)}), over the memory limit "
               f"of {limit:,} bytes ({human_bytes(limit)}); raise it with catalan.set_memory_limit")
        raise error(msg)


def object_bytes(n: int) -> int:
    """A lower bound on the bytes one object of size ``n`` takes: 8 per step of its ``2n``-step Dyck word, plus 64.

    The 64 bytes are the object's header and the reference that holds it, so that a list of
    ``k`` empty objects counts too.

    >>> object_bytes(10)
    224
    """
    return 16 * n + 64


def check_object_size(n: object, count: int = 1) -> int:
    """Return ``n`` checked as a size, refusing a size whose ``count`` objects cannot fit.

    >>> check_object_size(1000)
    1000
    >>> check_object_size(10**6, count=10**6)
    Traceback (most recent call last):
    ...
    catalan.errors.TooLarge: 1,000,000 objects of size 1,000,000 would need at least 16,000,064,000,000 bytes (14.6 TiB), over the memory limit of 2,147,483,648 bytes (2.0 GiB); raise it with catalan.set_memory_limit
    """
    n = check_size(n, "n")
    what = f"an object of size {n:,}" if count == 1 else f"{count:,} objects of size {n:,}"
    check_fits(count * object_bytes(n), what)
    return n
