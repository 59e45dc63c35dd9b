"""Exact coefficient arrays packed into one big integer (Kronecker substitution).

A polynomial with non-negative integer coefficients below ``2^bits`` is stored as its value at
``q = 2^bits``: coefficient ``c_i`` occupies the bits ``[i bits, (i + 1) bits)``. Adding two
packed polynomials adds them, and multiplying by ``q^k`` is a left shift by ``k bits``, so the
dynamic programs of :mod:`catalan.statistics.recurrences` run on Python integers (GMP-like
linear-time additions and shifts in C) instead of arrays of Python objects, with no size cliff
when the coefficients outgrow 64 bits. Several variables pack in mixed radix: variable ``j`` of
an array of shape ``(s_1, ..., s_k)`` has stride ``bits * s_(j+1) * ... * s_k``.

The caller chooses ``bits`` from a bound on the final coefficients; every intermediate value of
a counting program is a partial count, at most the final one, so no slot ever carries into the
next (Kronecker 1882; see also D. Harvey, "Faster polynomial multiplication via multipoint
Kronecker substitution", J. Symbolic Comput. 44 (2009)).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from functools import cache
from math import prod

from catalan._lazy import lazy_module

np = lazy_module("numpy")


__all__ = ["big_blocks_on_the_heap", "count_bits", "packed_bytes", "strides", "unpack", "unpack_bytes"]


def count_bits(n: int) -> int:
    """Slot width for counts of Catalan objects of size n: a multiple of 64 above ``2n + 1`` bits.

    Every count is at most ``C_n < 4^n``, so ``2n + 1`` bits hold it with a spare bit.

    >>> count_bits(3), count_bits(31), count_bits(32), count_bits(100)
    (64, 64, 128, 256)
    """
    return 64 * ((2 * n + 1 + 63) // 64)


def strides(shape: Sequence[int], bits: int) -> tuple[int, ...]:
    """The shift, in bits, of one step along each axis of a packed array of ``shape``.

    >>> strides((3, 4), 64)
    (256, 64)
    """
    out = []
    step = bits
    for size in reversed(shape):
        out.append(step)
        step *= size
    return tuple(reversed(out))


def packed_bytes(shape: Sequence[int], bits: int) -> int:
    """The bytes a packed array of ``shape`` takes at most (its integer's size).

    >>> packed_bytes((10,), 64)
    80
    """
    return prod(shape) * bits // 8


def unpack(value: int, shape: Sequence[int], bits: int) -> np.ndarray:
    """The array of ``shape`` packed in ``value`` with slots of ``bits`` bits (a multiple of 64).

    ``int64`` when every entry fits, Python integers (``dtype=object``) otherwise.

    >>> unpack(3 + (5 << 64), (2,), 64).tolist()
    [3, 5]
    >>> unpack(1 << 128, (1, 2), 128).tolist()
    [[0, 1]]
    """
    size = prod(shape)
    raw = value.to_bytes(size * bits // 8, "little")
    limbs = np.frombuffer(raw, dtype="<u8").reshape(size, bits // 64)
    if bits == 64 or not limbs[:, 1:].any():
        low = limbs[:, 0]
        if not (low >> np.uint64(63)).any():
            return low.astype(np.int64).reshape(shape)
        return np.array([int(x) for x in low], dtype=object).reshape(shape)
    width = bits // 8
    out = np.empty(size, dtype=object)
    for i in range(size):
        out[i] = int.from_bytes(raw[i * width:(i + 1) * width], "little")
    return out.reshape(shape)


def unpack_bytes(value: int, size: int, width: int) -> np.ndarray:
    """The ``size`` slots of ``width`` bytes packed in ``value``, a 1-d array.

    ``int64`` when every entry fits, Python integers (``dtype=object``) otherwise.

    >>> unpack_bytes(3 + (5 << 24), 2, 3).tolist()
    [3, 5]
    >>> unpack_bytes(1 << 142, 2, 9).tolist()  # 2^70 in the second slot
    [0, 1180591620717411303424]
    """
    raw = value.to_bytes(size * width, "little")
    if width <= 8:
        slots = np.zeros((size, 8), dtype=np.uint8)
        slots[:, :width] = np.frombuffer(raw, dtype=np.uint8).reshape(size, width)
        low = slots.view("<u8").reshape(size)
        if not (low >> np.uint64(63)).any():
            return low.astype(np.int64)
        return np.array([int(x) for x in low], dtype=object)
    out = np.empty(size, dtype=object)
    for i in range(size):
        out[i] = int.from_bytes(raw[i * width:(i + 1) * width], "little")
    if all(x < 2**63 for x in out):
        return out.astype(np.int64)
    return out


_M_MMAP_THRESHOLD = -3  # glibc's mallopt parameter
_GLIBC_MMAP_THRESHOLD = 128 * 1024  # glibc's documented default


@cache
def _glibc() -> object | None:
    """glibc's ``mallopt`` and ``malloc_trim`` through ctypes, or None on another C library."""
    import ctypes
    import ctypes.util
    import sys

    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        return libc if hasattr(libc, "mallopt") and hasattr(libc, "malloc_trim") else None
    except OSError:
        return None


@contextmanager
def big_blocks_on_the_heap(nbytes: int) -> Iterator[None]:
    """Serve blocks up to ``nbytes`` (at most 256 MiB) from the heap while the block runs (glibc).

    The packed programs make and drop integers of up to megabytes at every step. glibc maps
    each block past its mmap threshold (128 KiB at first) afresh from the kernel and unmaps it
    when freed, so every step pays page faults on zeroed pages: measured 380,000 faults and
    2.2 s of CPU for ``q_catalan_coefficients(150)``, against 18,000 and 0.55 s with the blocks
    on the heap. Afterwards the threshold returns to glibc's 128 KiB default and the heap's
    free memory goes back to the kernel (``malloc_trim``). Elsewhere than glibc this does nothing.

    >>> with big_blocks_on_the_heap(2**20):
    ...     x = (1 << 10**6) + 1
    >>> x.bit_length()
    1000001
    """
    libc = _glibc()
    if libc is None or nbytes <= _GLIBC_MMAP_THRESHOLD:
        yield
        return
    libc.mallopt(_M_MMAP_THRESHOLD, min(nbytes, 256 * 2**20))
    try:
        yield
    finally:
        libc.mallopt(_M_MMAP_THRESHOLD, _GLIBC_MMAP_THRESHOLD)
        libc.malloc_trim(0)
