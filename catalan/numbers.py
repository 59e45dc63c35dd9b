"""Exact Catalan, ballot and Narayana numbers.

All functions return exact Python integers. They are the counting side of every family in
:mod:`catalan`: there are ``catalan_number(n)`` objects of size ``n`` in each family.
"""

from __future__ import annotations

import math
from math import comb
from typing import TYPE_CHECKING

from catalan._checks import check_size
from catalan.limits import check_fits, check_work

if TYPE_CHECKING:  # numpy is imported where it is used: 'import catalan' stays quick
    pass

__all__ = ["ballot_number", "catalan_number", "narayana_number"]


def catalan_number(n: int) -> int:
    r"""Return the n-th Catalan number :math:`C_n = \binom{2n}{n} / (n + 1)`.

    Parameters
    ----------
    n : int
        A non-negative integer.

    Returns
    -------
    int
        The exact value. Above n = 2000 the central binomial coefficient is built from its
        prime factorisation (Legendre's formula) by a balanced product tree, so
        ``catalan_number(100_000)`` (60,199 digits) takes about 10 ms where :func:`math.comb`
        takes about 0.4 s on CPython 3.11.

    Raises
    ------
    TypeError
        If ``n`` is not an integer (booleans and floats included).
    ValueError
        If ``n`` is negative.

    Examples
    --------
    >>> [catalan_number(n) for n in range(10)]
    [1, 1, 2, 5, 14, 42, 132, 429, 1430, 4862]
    """
    n = check_size(n, "n")
    check_fits(catalan_number_bytes(n), f"the Catalan number of {n:,}")
    check_work(catalan_number_work(n), f"the Catalan number of {n:,}")
    central = comb(2 * n, n) if n <= 2000 else _central_binomial(n)
    return central // (n + 1)


def catalan_number_bytes(n: int) -> int:
    """An upper bound on the peak memory, in bytes, of :func:`catalan_number` at ``n``.

    Up to n = 2000, :func:`math.comb` (measured under 1.8 n bytes). Above: the sieve of the
    ``2n + 1`` candidates (one byte each), about ten arrays and lists of the primes up to
    ``2n`` (at most 160 bytes a prime: five int64 arrays and
    their temporaries, the primes and their powers as Python ints), the product tree and the
    quotient (``n`` bytes together, the result having ``2n`` bits); the number of primes is
    bounded by Rosser and Schoenfeld's ``pi(x) < 1.25506 x / ln x`` (Illinois J. Math. 6,
    1962).

    >>> catalan_number_bytes(10**9) > 5 * 10**9  # the 5.1 GB measured in issue 23
    True
    """
    if n <= 2000:
        return 2 * n + 256
    m = 2 * n
    # past 2^60 (refused anyway) pi(m) <= m keeps it an upper bound without float overflow
    primes = math.ceil(1.25506 * m / math.log(m)) if m.bit_length() <= 60 else m
    return 3 * n + 160 * primes + 4096


def catalan_number_work(n: int) -> int:
    """An upper bound on the work units (about a nanosecond of CPU each) of :func:`catalan_number`.

    ``n ** 1.6 / 4 + 10**6``: the product tree's top multiplications of ``n``-bit halves
    (Karatsuba, ``b ** 1.585``) dominate. Measured 0.50 s of CPU at n = 10^6 and 2.35 s at
    3 * 10^6 (estimates 1.0 s and 5.8 s); n = 7 * 10^7 (just under the 2 GiB memory limit) is
    estimated at about 15 min, refused by the default work limit.

    >>> catalan_number_work(10**6) // 10**6  # about a second
    996
    """
    if n <= 2000:
        return 10**6
    return int(min(n, 10**150) ** 1.6 / 4) + 10**6  # (past 10^150 refused anyway)


def _central_binomial(n: int) -> int:
    """``binomial(2n, n)`` by Legendre's formula (:func:`_binomial_product`)."""
    return _binomial_product(2 * n, (n,))


def _binomial_product(m: int, ks: tuple[int, ...]) -> int:
    """The product of ``binomial(m, k)`` over ``k`` in ``ks``, as the product of p ** e_p over the
    primes p <= m (Legendre's formula).

    e_p = the sum over ``k`` and over the powers q = p^j <= m of
    floor(m / q) - floor(k / q) - floor((m - k) / q); the prime powers are multiplied in a
    balanced tree so that the big multiplications are between numbers of similar size. One tree
    for the whole product: ``narayana_number`` multiplies its two binomials' exponents, not the
    binomials.
    """
    import numpy as np
    sieve = np.ones(m + 1, dtype=bool)
    sieve[:2] = False
    for p in range(2, int(m**0.5) + 1):
        if sieve[p]:
            sieve[p * p :: p] = False
    primes = np.flatnonzero(sieve).astype(np.int64)
    exponents = np.zeros(primes.size, dtype=np.int64)
    power = primes.copy()
    live = np.ones(primes.size, dtype=bool)
    while live.any():
        q = power[live]
        for k in ks:
            exponents[live] += m // q - k // q - (m - k) // q
        live &= power <= m // primes  # the next power is at most m: no overflow
        power[live] *= primes[live]
    factors = [p**e for p, e in zip(primes.tolist(), exponents.tolist()) if e]
    while len(factors) > 1:
        pairs = [a * b for a, b in zip(factors[::2], factors[1::2])]
        factors = [*pairs, factors[-1]] if len(factors) % 2 else pairs
    return factors[0] if factors else 1


def _legendre_pays(m: int, bits: int) -> bool:
    """Whether :func:`_binomial_product` beats :func:`math.comb` for binomials of ``m`` whose
    product has ``bits`` bits: when ``bits ** 2 >= 12,500 m``.

    CPython's ``comb`` divides big numbers, which costs more than the sieve of the ``m + 1``
    candidates and the product tree once the result has some 10^4 bits, unless ``m`` is much
    longer than the result (a small ``k``). Measured on CPython 3.11 (CPU time, shared machine):
    at ``m = 10**6`` the sieve wins 6.5x at ``k = m / 16`` (337,292 bits), breaks even at
    ``k = m / 64`` (116,117 bits, the rule's boundary) and loses 8x at ``k = m / 256``; at
    ``m = 2 * 10**4`` it wins 8.7x at ``k = m / 2`` and loses at ``k = m / 8``.
    """
    return m >= 2 and bits * bits >= 12_500 * m


def _legendre_bytes(m: int, bits: int) -> int:
    """An upper bound on the peak memory of :func:`_binomial_product` for a product of ``bits``
    bits, with a product and a quotient by small numbers after it: the sieve (a byte a
    candidate), 160 bytes a prime (as :func:`catalan_number_bytes`) and six results' bytes."""
    primes = math.ceil(1.25506 * m / math.log(m)) if m.bit_length() <= 60 else m
    return m + 160 * primes + 6 * ((bits + 7) // 8) + 4096


def _legendre_work(m: int, bits: int) -> int:
    """An upper bound on the work units of :func:`_binomial_product`: ``100 m`` for the sieve
    (measured 20-40 ns a candidate) and :func:`catalan_number_work`'s ``(bits / 2) ** 1.6 / 4``
    for the product tree of a ``bits``-bit result."""
    return 100 * m + int(min(bits // 2, 10**150) ** 1.6 / 4) + 10**6


def ballot_number(n: int, k: int) -> int:
    r"""Return the entry ``(n, k)`` of Catalan's triangle.

    It counts the words with ``n`` up steps and ``k`` down steps in which no prefix has more down
    steps than up steps (ballot sequences), that is
    :math:`\frac{n - k + 1}{n + 1}\binom{n + k}{k}` for ``0 <= k <= n`` and 0 for ``k > n``.
    The diagonal is the Catalan numbers: ``ballot_number(n, n) == catalan_number(n)``.

    Parameters
    ----------
    n, k : int
        Non-negative integers.

    Raises
    ------
    TypeError, ValueError
        As :func:`catalan_number`, naming the offending argument.

    Examples
    --------
    >>> [ballot_number(4, k) for k in range(6)]
    [1, 4, 9, 14, 14, 0]
    >>> ballot_number(7, 7) == catalan_number(7)
    True

    Notes
    -----
    The rows are OEIS A009766. The number of Dyck-path suffixes of length ``m`` that start at
    height ``h`` and end at 0 is ``ballot_number((m + h) // 2, (m - h) // 2)``.
    """
    n = check_size(n, "n")
    k = check_size(k, "k")
    if k > n:
        return 0
    what = f"the ballot number ({n:,}, {k:,})"
    check_fits(ballot_number_bytes(n, k), what)
    check_work(ballot_number_work(n, k), what)
    if _legendre_pays(n + k, binomial_bits(n + k, k)):
        return (n - k + 1) * _binomial_product(n + k, (k,)) // (n + 1)
    return (n - k + 1) * comb(n + k, k) // (n + 1)


def narayana_number(n: int, k: int) -> int:
    r"""Return the Narayana number :math:`N(n, k) = \frac{1}{n}\binom{n}{k}\binom{n}{k-1}`.

    It counts the Dyck paths of size ``n`` with exactly ``k`` peaks (equivalently, ordered trees
    with ``n`` edges and ``k`` leaves, or noncrossing partitions of ``n`` elements into ``k``
    blocks). By convention ``N(0, 0) = 1``; it is 0 outside ``1 <= k <= n``.

    Examples
    --------
    >>> [narayana_number(4, k) for k in range(6)]
    [0, 1, 6, 6, 1, 0]
    >>> sum(narayana_number(6, k) for k in range(7)) == catalan_number(6)
    True
    """
    n = check_size(n, "n")
    k = check_size(k, "k")
    if n == 0:
        return 1 if k == 0 else 0
    if not 1 <= k <= n:
        return 0
    what = f"the Narayana number ({n:,}, {k:,})"
    check_fits(narayana_number_bytes(n, k), what)
    check_work(narayana_number_work(n, k), what)
    if _legendre_pays(n, binomial_bits(n, k) + binomial_bits(n, k - 1)):
        return _binomial_product(n, (k, k - 1)) // n
    return comb(n, k) * comb(n, k - 1) // n


def ballot_number_bytes(n: int, k: int) -> int:
    """An upper bound on the peak memory, in bytes, of :func:`ballot_number` ``(n, k)``, ``k <= n``.

    ``binomial(n + k, k)`` by Legendre's formula where it pays (:func:`_legendre_bytes`), else by
    :func:`math.comb` (:func:`binomial_bytes`).

    >>> ballot_number_bytes(10**6, 10**3) == binomial_bytes(10**6 + 10**3, 10**3)  # by math.comb
    True
    """
    return _binomials_estimate(n + k, (k,), memory=True)


def ballot_number_work(n: int, k: int) -> int:
    """An upper bound on the work units of :func:`ballot_number` ``(n, k)``, ``k <= n``: as
    :func:`ballot_number_bytes`, :func:`_legendre_work` or :func:`binomial_work`.

    >>> ballot_number_work(10**5, 10**5) < binomial_work(2 * 10**5, 10**5) // 50
    True
    """
    return _binomials_estimate(n + k, (k,), memory=False)


def narayana_number_bytes(n: int, k: int) -> int:
    """An upper bound on the peak memory, in bytes, of :func:`narayana_number` ``(n, k)``,
    ``1 <= k <= n``: one Legendre product of both binomials where it pays, else two
    :func:`math.comb` (:func:`binomial_bytes`).

    >>> narayana_number_bytes(10**6, 3) == binomial_bytes(10**6, 3) + binomial_bytes(10**6, 2)
    True
    """
    return _binomials_estimate(n, (k, k - 1), memory=True)


def narayana_number_work(n: int, k: int) -> int:
    """An upper bound on the work units of :func:`narayana_number` ``(n, k)``, ``1 <= k <= n``.

    >>> narayana_number_work(10**5, 5 * 10**4) < binomial_work(10**5, 5 * 10**4)
    True
    """
    return _binomials_estimate(n, (k, k - 1), memory=False)


def _binomials_estimate(m: int, ks: tuple[int, ...], *, memory: bool) -> int:
    """The memory (bytes) or work (units) bound of the product of ``binomial(m, k)`` over ``ks``:
    Legendre's product where :func:`_legendre_pays`, else the sum of the bounds of
    :func:`math.comb` ``(m, k)`` over ``ks``."""
    bits = sum(binomial_bits(m, k) for k in ks)
    if _legendre_pays(m, bits):
        return (_legendre_bytes if memory else _legendre_work)(m, bits)
    bound = binomial_bytes if memory else binomial_work
    return sum(bound(m, k) for k in ks)


def binomial_bits(m: int, k: int) -> int:
    """An upper bound on the bits of ``binomial(m, k)``: ``m H(k / m) + 2`` (H the binary entropy).

    >>> binomial_bits(100, 50) >= comb(100, 50).bit_length()
    True
    """
    if k in (0, m):
        return 2
    if m.bit_length() > 1000:  # past a float's range: binomial(m, k) < min(2^m, m^k, m^(m-k))
        return min(m, min(k, m - k) * m.bit_length()) + 2
    p = k / m
    return int(m * -(p * math.log2(p) + (1 - p) * math.log2(1 - p))) + 2


def binomial_bytes(m: int, k: int) -> int:
    """An upper bound on the peak memory of :func:`math.comb` ``(m, k)`` and of a product with it.

    Twelve times the result plus 16 KiB: CPython's divide-and-conquer ``comb`` peaks at 8.8
    times its result (tracemalloc, for results of 7 KB to 70 KB), and the product and quotient
    that follow hold about three results at once.

    >>> binomial_bytes(2 * 10**6, 10**6)
    3016396
    """
    return 12 * ((binomial_bits(m, k) + 7) // 8) + 16384


def binomial_work(m: int, k: int) -> int:
    """An upper bound on the work units of :func:`math.comb` ``(m, k)``: ``4 b ** 1.7 + 10**5`` for
    a result of ``b`` bits (:func:`binomial_bits`).

    Measured, when :func:`ballot_number` and :func:`narayana_number` still used ``comb`` at
    every size (session 3): ``ballot_number(10**6, 5 * 10**5)`` (1.38 * 10^6 bits) 10.8 s of
    CPU (estimate 109 s), ``narayana_number(10**6, 5 * 10**5)`` 22 s (estimate 127 s); at 10^5,
    0.23 and 0.45 s (estimates 2.2 and 2.5 s). They now use ``comb`` only where it is the faster
    (:func:`_legendre_pays`).

    >>> binomial_work(2 * 10**5, 10**5) > 0.45e9
    True
    """
    bits = min(binomial_bits(m, k), 10**150)
    return int(4 * bits ** 1.7) + 10**5
