"""Distributions of Dyck-path statistics in polynomial time, by recurrences and dynamic programming.

Coefficients are exact at every size. The dynamic programs hold each coefficient array packed
into one Python integer (:mod:`catalan.statistics.kronecker`), so additions and shifts run in C
whatever the size of the coefficients; the q,t-Catalan recurrence and the q-binomials use
FLINT's polynomials (python-flint's ``fmpz_mpoly`` and ``fmpz_poly``). Arrays are returned as
numpy ``int64`` while every entry fits, Python integers (``dtype=object``) beyond.

- area, bounce and dinv: Dyck paths of semilength n are their area sequences
  ``a_1 = 0, 0 <= a_(i+1) <= a_i + 1`` (the heights before the up steps), and the area is
  ``sum a_i``; a program over the last entry with suffix sums gives ``C_n(q) = sum q^area``,
  Carlitz and Riordan's q-Catalan number, in O(n^2) packed additions. Bounce and dinv are
  equidistributed with area because ``sum q^area t^bounce = sum q^dinv t^area`` is symmetric in
  q and t (Haglund 2008, Theorem 3.10 and Corollary 3.4).
- major index: MacMahon's ``sum q^maj = [2n choose n]_q / [n + 1]_q`` (MacMahon, *Combinatory
  Analysis* (1915), Vol. I, Sect. III; Fürlinger and Hofbauer, "q-Catalan numbers", J. Combin.
  Theory Ser. A 40 (1985)), an exact division of FLINT polynomials.
- area and bounce jointly: Haglund's recurrence for the q,t-Catalan numbers on FLINT's sparse
  bivariate polynomials, its q-binomial sums unrolled by q-Pascal's rule into O(n^3) additions
  (:func:`qt_catalan_mpoly`).
- local statistics (peaks, valleys, returns, hills, double rises and falls, initial rises,
  area, the heights of the peaks), one at a time or jointly: a transfer-matrix dynamic program
  over (height, previous step, still in the first run) whose cells hold packed coefficient
  arrays, O(n^2) cells of size the product of the value ranges.
- height: paths that stay below each bound h, by the same kind of program, O(n^3).
- first return: ``C_(k-1) C_(n-k)`` paths return first at 2k.
- binary trees: leaves by Touchard's identity, height by the series of bounded height.
- peaks, valleys, double rises and falls: the Narayana numbers (valleys are peaks minus one,
  double rises and double falls n minus the peaks); returns, initial rises and final falls: the
  ballot numbers (reversing the path and swapping the steps takes initial rises to final falls;
  Deutsch 1999, Sect. 6, for returns and initial rises). O(n) multiplications.

Each method has a memory estimate from the true sizes of its packed arrays
(:data:`RECURRENCE_BYTES`), checked before any work starts.

References: L. Carlitz and J. Riordan, "Two element lattice permutation numbers and their
q-generalization", Duke Math. J. 31 (1964); J. Haglund, *The q,t-Catalan numbers and the space of
diagonal harmonics* (2008), Theorem 3.10; A. M. Garsia and J. Haglund, "A proof of the q,t-Catalan
positivity conjecture", Discrete Math. 256 (2002); E. Deutsch, "Dyck path enumeration" (1999).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from math import comb

from catalan._lazy import lazy_module
from catalan.numbers import catalan_number
from catalan.statistics.kronecker import (
    big_blocks_on_the_heap,
    count_bits,
    packed_bytes,
    strides,
    unpack,
    unpack_bytes,
)

flint = lazy_module("flint")
np = lazy_module("numpy")

__all__ = [
    "LOCAL",
    "QT_ALIVE",
    "QT_ROW_FILL",
    "RECURRENCES",
    "RECURRENCE_BYTES",
    "RECURRENCE_WORK",
    "ballot_row",
    "binary_full_node_counts",
    "binary_height_counts",
    "binary_height_work",
    "binary_leaf_counts",
    "dyck_double_rise_counts",
    "dyck_first_return_counts",
    "dyck_height_counts",
    "dyck_height_work",
    "dyck_local_counts",
    "dyck_peak_counts",
    "dyck_return_counts",
    "dyck_valley_counts",
    "first_return_work",
    "leaf_counts_work",
    "local_counts_bytes",
    "local_counts_work",
    "macmahon_bytes",
    "macmahon_coefficients",
    "macmahon_work",
    "narayana_row",
    "q_binomial",
    "q_catalan_bytes",
    "q_catalan_coefficients",
    "q_catalan_work",
    "qt_catalan_bytes",
    "qt_catalan_coefficients",
    "qt_catalan_counts",
    "qt_catalan_mpoly",
    "qt_catalan_work",
    "row_work",
]

_INT64_SAFE = 2**62


def _dtype(n: int) -> type | np.dtype:
    return np.int64 if catalan_number(n + 1) < _INT64_SAFE else object


def _area_max(n: int) -> int:
    return n * (n - 1) // 2 if n else 0


def _q_catalan_width(n: int) -> int:
    """Bytes per slot of :func:`q_catalan_coefficients`: every count is at most ``C_n``."""
    return max(1, (catalan_number(n).bit_length() + 7) // 8)


def _q_catalan_slots(i: int, a: int) -> int:
    """Slots of cell ``a`` after i entries: its areas run from ``a(a+1)/2`` to ``(i-1)(i-2)/2 + a``."""
    return _area_max(i - 1) + a - a * (a + 1) // 2 + 1


def q_catalan_coefficients(n: int) -> np.ndarray:
    """Coefficients of ``sum q^area`` over Dyck paths of semilength n (Carlitz-Riordan).

    The area-sequence program: the generating function of the sequences ``a_1..a_i`` ending at
    ``a`` is ``q^(a(a+1)/2) s_a`` (a(a+1)/2 is the least area of such a sequence, so ``s_a`` is
    a polynomial); the next entry ``a'`` may follow any ``a >= a' - 1``, so with the suffix sums
    ``S_a = s_a + q^(a+1) S_(a+1)`` the next step's cells are ``s'_0 = S_0`` and
    ``s'_(a+1) = S_a``: one shift and one addition per cell, O(n^2) in all, of polynomials of at
    most ``n^2 / 2`` coefficients packed into FLINT integers (GMP additions and shifts), with
    slots of the bytes ``C_n`` takes (every count is a partial count of the result).

    >>> q_catalan_coefficients(3).tolist()
    [1, 2, 1, 1]
    """
    if n == 0:
        return np.ones(1, dtype=np.int64)
    width = _q_catalan_width(n)
    bits = 8 * width
    zero = flint.fmpz(0)
    cells = [flint.fmpz(1)]  # a_1 = 0
    with big_blocks_on_the_heap(2 * (_area_max(n) + 1) * width):
        for i in range(1, n + 1):
            new: list[flint.fmpz] = [zero] * (i + 1)
            acc = zero
            for a in range(i - 1, -1, -1):
                acc = cells[a] + (acc << ((a + 1) * bits))
                cells[a] = zero  # freed as we go
                new[a + 1] = acc
            new[0] = acc
            cells = new
        # after the last step cells[0] = S_0 = the sum of all the cells: C_n(q) itself
        packed = int(cells[0])
        del cells, new, acc
    return unpack_bytes(packed, _area_max(n) + 1, width)


def q_catalan_bytes(n: int) -> int:
    """Peak bytes of :func:`q_catalan_coefficients`: at most two generations of packed cells.

    Cell a after i entries holds :func:`_q_catalan_slots` slots of the bytes ``C_n`` takes, at
    most, plus a GMP header; the old generation is freed as the new one is made, so two whole
    generations at the last step bound the peak; the result's array is added.

    >>> q_catalan_bytes(100) < 2**25
    True
    """
    if n == 0:
        return 64
    width = _q_catalan_width(n)
    generation = sum(_q_catalan_slots(n, a) * width + 32 for a in range(n + 1))
    previous = sum(_q_catalan_slots(n - 1, a) * width + 32 for a in range(n))
    return generation + previous + (_area_max(n) + 1) * (width + 40)


def _fmpz_q_binomial(m: int, r: int) -> flint.fmpz_poly:
    """``[m choose r]_q`` as a FLINT polynomial: ``prod (1 - q^(m-i)) / (1 - q^(i+1))``, exact."""
    if r < 0 or r > m:
        return flint.fmpz_poly(0)
    r = min(r, m - r)
    num = flint.fmpz_poly([1])
    den = flint.fmpz_poly([1])
    for i in range(r):
        num *= flint.fmpz_poly([1, *[0] * (m - i - 1), -1])
        den *= flint.fmpz_poly([1, *[0] * i, -1])
    return num // den


def q_binomial(m: int, r: int) -> list[int]:
    """Coefficients of the Gaussian binomial ``[m choose r]_q`` (exact FLINT division).

    >>> q_binomial(4, 2)
    [1, 1, 2, 1, 1]
    >>> q_binomial(3, 5)
    [0]
    """
    return [int(c) for c in _fmpz_q_binomial(m, r).coeffs()] or [0]


def macmahon_coefficients(n: int) -> np.ndarray:
    """Coefficients of ``sum q^maj`` over Dyck paths: ``[2n choose n]_q / [n + 1]_q`` (MacMahon).

    The major index is the sum of the positions of the valleys (a down step followed by an up
    step, counted at the down step); this is SageMath's ``q_catalan_number``.

    >>> macmahon_coefficients(3).tolist()
    [1, 0, 1, 1, 1, 0, 1]
    """
    quotient = _fmpz_q_binomial(2 * n, n) // flint.fmpz_poly([1] * (n + 1))
    coeffs = [int(c) for c in quotient.coeffs()]
    size = n * (n - 1) + 1 if n else 1
    coeffs += [0] * (size - len(coeffs))
    return np.array(coeffs, dtype=_dtype(n) if n < 34 else object)


#: The fixed work of a first call of the flint programs: importing python-flint and building the
#: first contexts took 0.22 s of CPU at n = 10 (a later call 1 ms).
FLINT_CALL_WORK = 3 * 10**8


def _power_work(n: int, power: float, divisor: int, fixed: int = FLINT_CALL_WORK) -> int:
    """``n ** power / divisor + fixed`` work units, exact enough for any size (no float overflow)."""
    n = min(n, 10**9)  # far past any limit: 10**9 ** 4.5 units is about 10**32 years
    return int(n**power) // divisor + fixed


def q_catalan_work(n: int) -> int:
    """Work units of :func:`q_catalan_coefficients` (the area program): ``n**5 / 100 + 3 * 10**8``.

    About ``n**4`` additions of ``2n``-bit numbers; measured 0.043 s at n = 100, 1.7 s at
    n = 200, 12.3 s at n = 300 and 201 s at n = 500 (CPU, a shared machine): the estimate is
    1.5-2.3 times that, so the default work limit admits n up to 312.

    >>> q_catalan_work(100)
    400000000
    """
    return _power_work(n, 5, 100)


def qt_catalan_work(n: int) -> int:
    """Work units of :func:`qt_catalan_mpoly` (Haglund's recurrence): ``n**6.5 / 4 + 3 * 10**8``.

    Measured 0.44 s at n = 30, 2.6 s at n = 40 and 18.4 s at n = 50 (CPU, a shared machine):
    the estimate is 1.5-2.5 times that; the default work limit admits n up to 50.

    >>> qt_catalan_work(50) < 3 * 10**10 < qt_catalan_work(51)
    True
    """
    return _power_work(n, 6.5, 4)


def macmahon_work(n: int) -> int:
    """Work units of :func:`macmahon_coefficients`: ``n**4.5 / 5 + 3 * 10**8``.

    Measured 0.16 s at n = 100 and 16.5 s at n = 300 (CPU, a shared machine); the default
    work limit admits n up to 303.

    >>> macmahon_work(100)
    500000000
    """
    return _power_work(n, 4.5, 5)


def _words(bits: int) -> int:
    return bits // 64 + 1


def local_counts_work(names: Sequence[str], n: int) -> int:
    """Work units of :func:`dyck_local_counts`: ``2n`` steps of at most ``3(n + 1)`` cells, each
    cell's two moves a call of every statistic's rule (500 units a name) and a shift and an
    addition of its packed integer (0.7 units a 64-bit word), plus ``10**8`` (a first call).

    Measured (CPU, a shared machine at load 10): hills 0.38 s at n = 200 and 3.5 s at 400,
    peak heights 0.62 s at 100 and 13.5 s at 200, peaks and returns together 1.7 s at 100 and
    36.6 s at 200; the estimate is 2.1-7.1 times that (most for peak heights, whose packed
    integers stay far shorter than their bound of ``n**2`` slots).

    >>> local_counts_work(["hills"], 100) < local_counts_work(["hills", "peaks"], 100)
    True
    """
    n = min(n, 10**9)
    words = _words(8 * packed_bytes(_local_shape(names, n), count_bits(n)))
    return 2 * n * 3 * (n + 1) * 2 * (500 * len(names) + 7 * words // 10) + 10**8


def dyck_height_work(n: int) -> int:
    """Work units of :func:`dyck_height_counts`: for each bound h, ``2n`` moves of a packed
    integer of ``h + 1`` slots (200 units and 14 a 64-bit word each), plus ``10**8`` (a first
    call measured 0.09 s at n = 25).

    Measured 0.34 s at n = 200 and 5.5 s at n = 400 (CPU, a shared machine at load 10): the
    estimate is 2.2-2.7 times that.

    >>> dyck_height_work(100) < dyck_height_work(200)
    True
    """
    n = min(n, 10**9)
    slot = count_bits(n) // 64
    return 2 * n * ((n + 1) * 200 + 14 * slot * (n + 1) * (n + 2) // 2) + 10**8


def binary_height_work(n: int) -> int:
    """Work units of :func:`binary_height_counts`: n squarings of an integer of ``(n + 1)`` slots
    (Karatsuba, 60 units a ``words ** 1.585``), plus ``10**8`` (a first call).

    Measured 0.026 s at n = 100, 0.46 s at 200 and 7.1 s at 400 (CPU, a shared machine at
    load 10): the estimate is 2.6-2.8 times that at 200 and 400.

    >>> binary_height_work(100) < binary_height_work(200)
    True
    """
    n = min(n, 10**9)
    words = _words((n + 1) * count_bits(n))
    return 60 * n * int(words**1.585) + 10**8


def first_return_work(n: int) -> int:
    """Work units of :func:`dyck_first_return_counts`: ``15 n ** 2.5 + 10**7`` (n products of two
    Catalan numbers of up to ``2n`` bits).

    Measured 0.10 s at n = 800, 0.76 s at 1600 and 2.7 s at 3200 (CPU, a shared machine at
    load 10): the estimate is 2.0-3.2 times that.

    >>> first_return_work(100)
    11500000
    """
    return 15 * int(min(n, 10**9) ** 2.5) + 10**7


def leaf_counts_work(n: int) -> int:
    """Work units of :func:`binary_leaf_counts` (and the full nodes): ``1.2 n ** 2.65 + 10**7``
    (n/2 binomials and Catalan numbers of up to ``2n`` bits).

    Measured 0.022 s at n = 800, 0.14 s at 1600 and 0.84 s at 3200 (CPU, a shared machine at
    load 10): the estimate is 2.8-3.6 times that (the full nodes' too).

    >>> leaf_counts_work(100) > 10**7
    True
    """
    return 6 * int(min(n, 10**9) ** 2.65) // 5 + 10**7


def row_work(n: int) -> int:
    """Work units of the Narayana and ballot rows (peaks, valleys, returns and the like):
    ``4 n ** 2 + 10**7`` (O(n) products and exact divisions of ``2n``-bit integers).

    Measured through :func:`~catalan.distribution` (the counts made Python integers included):
    0.73 s at n = 20,000 and 3.7 s at 53,503, the largest the memory limit admits (CPU, a
    shared machine at load 10); the estimate is 2.2-3.1 times that.

    >>> row_work(1000)
    14000000
    """
    n = min(n, 10**9)
    return 4 * n * n + 10**7


def macmahon_bytes(n: int) -> int:
    """Bytes of the q-binomials of :func:`macmahon_coefficients`: ``n^2 + 1`` coefficients of 2n bits."""
    return 4 * (n * n + 1) * count_bits(n) // 8


def _qt_context() -> flint.fmpz_mpoly_ctx:
    return flint.fmpz_mpoly_ctx.get(("q", "t"), "lex")


def qt_catalan_mpoly(n: int) -> flint.fmpz_mpoly:
    """``C_n(q, t) = sum q^area t^bounce`` as a FLINT ``fmpz_mpoly`` in q, t (Haglund's recurrence).

    With ``C_(0,0) = 1``, ``C_(m,0) = 0`` for m >= 1 and
    ``C_(n,k) = t^(n-k) q^(k(k-1)/2) sum_(r>=0) [r+k-1 choose r]_q C_(n-k,r)``, ``C_n = sum_k C_(n,k)``
    (Haglund 2008, Theorem 3.10). The sums are never formed with q-binomial products: for the
    source row m let ``A_j(k) = sum_r [r+k-1 choose r]_q C_(m,r+j)``; q-Pascal's rule
    ``[r+k-1 choose r] = [r+k-2 choose r] + q^(k-1) [r+k-2 choose r-1]`` (Andrews, *The Theory
    of Partitions* (1976), Theorem 3.2) gives ``A_j(k) = A_j(k-1) + q^(k-1) A_(j+1)(k)`` with
    ``A_j(0) = C_(m,j)``, so each column k is m + 1 additions and monomial shifts, and
    ``C_(m+k,k) = t^m q^(k(k-1)/2) A_0(k)``. O(n^3) additions of sparse polynomials in all; the
    rows are freed once used as sources and the last row is summed as it is made.

    >>> qt_catalan_mpoly(3)
    q^3 + q^2*t + q*t^2 + q*t + t^3
    """
    ctx = _qt_context()
    one = ctx.from_dict({(0, 0): 1})
    if n == 0:
        return one
    zero = ctx.from_dict({})
    shifts = [ctx.from_dict({(i, 0): 1}) for i in range(n)]
    # rows[m][j] = C_(m,j) for the rows not yet used as sources
    rows: list[list[flint.fmpz_mpoly] | None] = [[one]] + [[zero] * (m + 1) for m in range(1, n)]
    total = zero
    for m in range(n):
        column = rows[m]
        rows[m] = None
        for k in range(1, n - m + 1):
            shift = shifts[k - 1]
            above = zero  # A_(m+1)(k) = 0
            for j in range(m, -1, -1):
                above = column[j] + shift * above
                column[j] = above
            made = column[0] * ctx.from_dict({(k * (k - 1) // 2, m): 1})  # C_(m+k,k)
            if m + k == n:
                total += made
            else:
                rows[m + k][k] = made
    return total


def qt_catalan_counts(n: int) -> dict[tuple[int, int], int]:
    """``{(area, bounce): count}`` over Dyck paths of semilength n, by :func:`qt_catalan_mpoly`.

    >>> sorted(qt_catalan_counts(3).items())
    [((0, 3), 1), ((1, 1), 1), ((1, 2), 1), ((2, 1), 1), ((3, 0), 1)]
    """
    poly = qt_catalan_mpoly(n)
    return {(int(e[0]), int(e[1])): int(c) for e, c in zip(poly.monoms(), poly.coeffs(), strict=True)}


#: Haglund's row m (the polynomials ``C_(m,k)``, k = 1..m) has about this fraction of the
#: ``m (D + 1)(D + 2) / 2`` monomials that bound it (D = m(m-1)/2, area + bounce <= D): measured
#: 0.12 to 0.175 for m <= 30, growing slowly; 0.3 leaves room.
QT_ROW_FILL = 0.3

#: At its peak :func:`qt_catalan_mpoly` holds about this share of the terms of the rows 1..n
#: as :data:`QT_ROW_FILL` bounds them (the rows not yet used as sources, the source's column
#: and the running sum): measured 0.36, 0.29, 0.28 of the terms at n = 10, 20, 30, falling with
#: n; with the byte counts below the peak RSS measured 0.64 to 0.80 of the estimate for
#: n = 16..26 and 0.30 at n = 40. tests/catalan/test_flint_recurrences.py holds the peak memory
#: under the estimate.
QT_ALIVE = 0.35


def qt_catalan_bytes(n: int) -> int:
    """An estimate of the peak bytes of :func:`qt_catalan_mpoly` at size n, from the true sizes.

    Row m of Haglund's table holds about ``QT_ROW_FILL * m * (D + 1)(D + 2) / 2`` terms
    (:data:`QT_ROW_FILL`), at most :data:`QT_ALIVE` of them alive at once; a term takes 16
    bytes (packed exponents and a FLINT integer) plus, past 62 bits, a GMP integer of ``2m + 1``
    bits and its header; the result's dictionary or polynomial takes about 250 bytes a term.

    >>> qt_catalan_bytes(10) < 10**7 < qt_catalan_bytes(40)
    True
    """
    def term_bytes(m: int) -> int:
        bits = 2 * m + 1
        return 16 if bits <= 62 else 16 + 24 + 8 * ((bits + 63) // 64)

    def tri(m: int) -> int:
        d = _area_max(m)
        return (d + 1) * (d + 2) // 2

    rows = sum(int(QT_ROW_FILL * m * tri(m)) * term_bytes(m) for m in range(1, min(n, 2000) + 1))
    if n > 2000:  # each further row is at most the last one
        rows += (n - 2000) * int(QT_ROW_FILL * n * tri(n)) * term_bytes(n)
    return int(QT_ALIVE * rows) + 250 * tri(n)


def qt_catalan_coefficients(n: int) -> np.ndarray:
    """The matrix ``M[a, b]`` = Dyck paths of semilength n with area a and bounce b.

    Haglund's recurrence, :func:`qt_catalan_counts`, as a dense square array.

    >>> qt_catalan_coefficients(3).tolist()
    [[0, 0, 0, 1], [0, 1, 1, 0], [0, 1, 0, 0], [1, 0, 0, 0]]
    """
    size = _area_max(n) + 1
    out = np.zeros((size, size), dtype=_dtype(n))
    poly = qt_catalan_mpoly(n)
    for e, c in zip(poly.monoms(), poly.coeffs(), strict=True):
        out[e[0], e[1]] = int(c)
    return out


# -- local statistics: a transfer-matrix program ------------------------------------------------
# Each local statistic is (increment, bound): increment(t, h, prev, cur, initial) is what the
# step ``cur`` at 0-based position t, from height h, after the step ``prev`` (None at the start),
# adds; ``initial`` says whether every step so far was an up step; bound(n) bounds the value.
Increment = Callable[[int, int, int | None, int, bool], int]

LOCAL: dict[str, tuple[Increment, Callable[[int], int]]] = {
    "area": (lambda t, h, prev, cur, ini: h if cur else 0, lambda n: n * (n - 1) // 2),
    "peaks": (lambda t, h, prev, cur, ini: int(prev == 1 and cur == 0), lambda n: n),
    "valleys": (lambda t, h, prev, cur, ini: int(prev == 0 and cur == 1), lambda n: n),
    "double_rises": (lambda t, h, prev, cur, ini: int(prev == 1 and cur == 1), lambda n: n),
    "double_falls": (lambda t, h, prev, cur, ini: int(prev == 0 and cur == 0), lambda n: n),
    "returns": (lambda t, h, prev, cur, ini: int(cur == 0 and h == 1), lambda n: n),
    "hills": (lambda t, h, prev, cur, ini: int(prev == 1 and cur == 0 and h == 1), lambda n: n),
    "initial_rises": (lambda t, h, prev, cur, ini: int(ini and cur == 1), lambda n: n),
    "major_index": (lambda t, h, prev, cur, ini: t if prev == 0 and cur == 1 else 0,
                    lambda n: 2 * n * n),
    "peak_heights": (lambda t, h, prev, cur, ini: h if prev == 1 and cur == 0 else 0,
                     lambda n: n * n),
}


def _local_shape(names: Sequence[str], n: int) -> tuple[int, ...]:
    return tuple(LOCAL[name][1](n) + 1 for name in names)


def dyck_local_counts(names: Sequence[str], n: int) -> np.ndarray:
    """The joint distribution of local statistics as an array ``A[v_1, ..., v_k]``.

    ``A[v]`` is the number of Dyck paths of semilength n whose statistics ``names`` take the
    values ``v``. O(n^2) cells, each a packed array of the product of the value ranges, so a
    step's contribution is one shift and one addition of a Python integer.

    >>> dyck_local_counts(["peaks"], 4).tolist()
    [0, 1, 6, 6, 1]
    >>> dyck_local_counts(["peaks", "returns"], 2).tolist()
    [[0, 0, 0], [0, 1, 0], [0, 0, 1]]
    """
    rules = [LOCAL[name] for name in names]
    shape = _local_shape(names, n)
    bits = count_bits(n)
    step = strides(shape, bits)
    cells: dict[tuple[int, int | None, bool], int] = {(0, None, True): 1}
    for t in range(2 * n):
        new: dict[tuple[int, int | None, bool], int] = {}
        left = 2 * n - t - 1  # steps after this one
        for (h, prev, ini), packed in cells.items():
            for cur in (1, 0):
                h2 = h + 1 if cur else h - 1
                if h2 < 0 or h2 > left:
                    continue
                shift = sum(inc(t, h, prev, cur, ini) * s for (inc, _), s in zip(rules, step, strict=True))
                key = (h2, cur, ini and cur == 1)
                new[key] = new.get(key, 0) + (packed << shift)
        cells = new
    return unpack(sum(cells.values()), shape, bits)


def local_counts_bytes(names: Sequence[str], n: int) -> int:
    """Peak bytes of :func:`dyck_local_counts`: two generations of at most ``2n + 4`` packed cells.

    >>> local_counts_bytes(["peaks"], 10)
    4224
    """
    return 2 * (2 * n + 4) * packed_bytes(_local_shape(names, n), count_bits(n))


def dyck_height_counts(n: int) -> np.ndarray:
    """``A[h]``: Dyck paths of semilength n with largest height h. O(n^3) slot operations.

    For each bound h the walks on ``0..h`` are one packed integer of h + 1 slots (one per height),
    moved up and down by shifts.

    >>> dyck_height_counts(4).tolist()
    [0, 1, 7, 5, 1]
    """
    bits = count_bits(n)
    below = []  # below[h]: paths of height at most h
    for h in range(n + 1):
        mask = (1 << (bits * (h + 1))) - 1
        row = 1
        for _ in range(2 * n):
            row = ((row << bits) & mask) + (row >> bits)
        below.append(row & ((1 << bits) - 1))
    out = np.zeros(n + 1, dtype=_dtype(n))
    out[0] = 1 if n == 0 else 0
    for h in range(1, n + 1):
        out[h] = below[h] - below[h - 1]
    return out


def narayana_row(n: int) -> list[int]:
    """``[N(n, 0), ..., N(n, n)]``, the Narayana numbers, by their ratio: O(n) small multiplications.

    ``N(n, k+1) / N(n, k) = (n - k)(n - k + 1) / (k (k + 1))`` (Narayana 1955); each step's
    division is exact.

    >>> narayana_row(4)
    [0, 1, 6, 6, 1]
    """
    if n == 0:
        return [1]
    row = [0, 1]
    for k in range(1, n):
        row.append(row[-1] * (n - k) * (n - k + 1) // (k * (k + 1)))
    return row


def ballot_row(n: int) -> list[int]:
    """``A[k]``: Dyck paths of semilength n with k returns, ``k/(2n - k) binomial(2n - k, n)``.

    The same numbers count the paths by their first run of up steps (Deutsch 1999, Sect. 6);
    computed by their ratio, O(n) small multiplications.

    >>> ballot_row(4)
    [0, 5, 5, 3, 1]
    """
    if n == 0:
        return [1]
    out = [0] * (n + 1)
    value = comb(2 * n - 1, n)  # k = 1: binomial(2n - 1, n) / (2n - 1)
    b = value  # binomial(2n - k, n)
    for k in range(1, n + 1):
        out[k] = k * b // (2 * n - k)
        if k < n:  # binomial(2n-k-1, n) = binomial(2n-k, n) (n - k) / (2n - k)
            b = b * (n - k) // (2 * n - k)
    return out


def _array(values: list[int], n: int) -> np.ndarray:
    return np.array(values, dtype=_dtype(n))


def _shifted(values: list[int], by: int, size: int, n: int) -> np.ndarray:
    """``out[k + by] = values[k]`` inside ``0..size-1`` (``by`` may be negative)."""
    out = [0] * size
    for k, v in enumerate(values):
        if v and 0 <= k + by < size:
            out[k + by] = v
    return _array(out, n)


def dyck_peak_counts(n: int) -> np.ndarray:
    """``A[k]``: Dyck paths with k peaks, the Narayana numbers (:func:`narayana_row`).

    >>> dyck_peak_counts(3).tolist()
    [0, 1, 3, 1]
    """
    return _array(narayana_row(n), n)


def dyck_valley_counts(n: int) -> np.ndarray:
    """``A[k]``: paths with k valleys; a nonempty path has one valley fewer than peaks.

    >>> dyck_valley_counts(3).tolist()
    [1, 3, 1, 0]
    """
    return _shifted(narayana_row(n), -1 if n else 0, n + 1, n)


def dyck_double_rise_counts(n: int) -> np.ndarray:
    """``A[k]``: paths with k double rises: an up step is followed by an up step or is a peak,
    so double rises are n minus the peaks (the same numbers, reversed, and the Narayana numbers
    are symmetric: ``N(n, k) = N(n, n + 1 - k)``).

    >>> dyck_double_rise_counts(3).tolist()
    [1, 3, 1, 0]
    """
    row = narayana_row(n)
    return _array([row[n - k] if n - k >= 0 else 0 for k in range(n + 1)], n)


def dyck_return_counts(n: int) -> np.ndarray:
    """``A[k]``: paths with k returns (:func:`ballot_row`).

    >>> dyck_return_counts(3).tolist()
    [0, 2, 2, 1]
    """
    return _array(ballot_row(n), n)


def dyck_first_return_counts(n: int) -> np.ndarray:
    """``A[k]``: Dyck paths whose first return is at position 2k, ``C_(k-1) C_(n-k)``. O(n).

    >>> dyck_first_return_counts(3).tolist()
    [0, 2, 1, 2]
    """
    out = np.zeros(n + 1, dtype=object)
    if n == 0:
        out[0] = 1
    for k in range(1, n + 1):
        out[k] = catalan_number(k - 1) * catalan_number(n - k)
    return out


def binary_leaf_counts(n: int) -> np.ndarray:
    """``A[k]``: binary trees with n nodes and k leaves, ``2^(n-2k+1) binomial(n-1, 2k-2) C_(k-1)``.

    Touchard's identity: remove the unary nodes to get a full binary tree with k leaves
    (C_(k-1) of them), then place the n - 2k + 1 unary nodes on its 2k - 1 nodes' upward
    edges, each with a side (Touchard 1952; Stanley, EC2, exercise 6.19 and its solution). O(n).

    >>> binary_leaf_counts(3).tolist()
    [0, 4, 1, 0]
    """
    out = np.zeros(n + 1, dtype=object)
    if n == 0:
        out[0] = 1
    for k in range(1, n + 1):
        if 2 * k - 1 <= n:
            out[k] = 2 ** (n - 2 * k + 1) * comb(n - 1, 2 * k - 2) * catalan_number(k - 1)
    return out


def binary_full_node_counts(n: int) -> np.ndarray:
    """``A[k]``: binary trees with n nodes and k nodes of two children: the leaves minus one.

    In a nonempty binary tree the nodes with two children are one fewer than the leaves (count
    the edges two ways: ``n - 1 = 2 f + u`` and ``n = f + u + l`` give ``f = l - 1``), so this is
    :func:`binary_leaf_counts` shifted by one. O(n).

    >>> binary_full_node_counts(3).tolist()
    [4, 1, 0, 0]
    """
    leaves = binary_leaf_counts(n)
    out = np.zeros(n + 1, dtype=object)
    if n == 0:
        out[0] = 1
        return out
    out[:n] = leaves[1:]
    return out


def binary_height_counts(n: int) -> np.ndarray:
    """``A[h]``: binary trees with n nodes and h nodes on a longest root path. O(n^3).

    The series of binary trees of height at most h satisfies ``B_h = 1 + x B_(h-1)^2``,
    truncated at degree n (Flajolet and Sedgewick, *Analytic Combinatorics* (2009), III.8).

    >>> binary_height_counts(3).tolist()
    [0, 0, 1, 4]
    """
    bits = count_bits(n)
    slot = (1 << bits) - 1
    mask = (1 << (bits * (n + 1))) - 1  # degrees 0..n
    series = 1  # B_0: the empty tree only (packed, one slot per degree)
    at_most = [(series >> (bits * n)) & slot]
    for _ in range(n):
        series = (1 + ((series * series) << bits)) & mask
        at_most.append((series >> (bits * n)) & slot)
    out = np.zeros(n + 1, dtype=object)
    out[0] = at_most[0]
    for h in range(1, n + 1):
        out[h] = at_most[h] - at_most[h - 1]
    return out


#: The statistics computed from a Narayana or ballot row (:func:`narayana_row`, :func:`ballot_row`).
_ROW_STATISTICS = ("peaks", "valleys", "double_rises", "double_falls", "returns", "initial_rises",
                   "final_falls")
#: The statistics of :data:`LOCAL` computed by the local-counts programme: the others have a
#: programme of their own (area, major index) or a closed row.
_LOCAL_ONLY = tuple(name for name in LOCAL if name not in ("area", "major_index", *_ROW_STATISTICS))

#: Statistics with a polynomial-time distribution: (family, name) -> (n -> coefficient array).
RECURRENCES: dict[tuple[str, str], Callable[[int], np.ndarray]] = {
    ("dyck_path", "area"): q_catalan_coefficients,
    ("dyck_path", "bounce"): q_catalan_coefficients,
    ("dyck_path", "dinv"): q_catalan_coefficients,
    ("dyck_path", "height"): dyck_height_counts,
    ("dyck_path", "first_return"): dyck_first_return_counts,
    **{("dyck_path", name): (lambda n, name=name: dyck_local_counts([name], n))
       for name in _LOCAL_ONLY},
    ("dyck_path", "peaks"): dyck_peak_counts,
    ("dyck_path", "valleys"): dyck_valley_counts,
    ("dyck_path", "double_rises"): dyck_double_rise_counts,
    ("dyck_path", "double_falls"): dyck_double_rise_counts,
    ("dyck_path", "returns"): dyck_return_counts,
    ("dyck_path", "initial_rises"): dyck_return_counts,
    ("dyck_path", "final_falls"): dyck_return_counts,
    ("dyck_path", "major_index"): macmahon_coefficients,
    ("binary_tree", "leaves"): binary_leaf_counts,
    ("binary_tree", "height"): binary_height_counts,
    ("binary_tree", "full_nodes"): binary_full_node_counts,
}


#: Work estimates of the methods of :data:`RECURRENCES`: (family, name) -> (n -> work units),
#: checked before any work starts (:func:`catalan.distribution` and the functions built on it).
RECURRENCE_WORK: dict[tuple[str, str], Callable[[int], int]] = {
    ("dyck_path", "area"): q_catalan_work,
    ("dyck_path", "bounce"): q_catalan_work,
    ("dyck_path", "dinv"): q_catalan_work,
    ("dyck_path", "major_index"): macmahon_work,
    ("dyck_path", "height"): dyck_height_work,
    ("dyck_path", "first_return"): first_return_work,
    **{("dyck_path", name): (lambda n, name=name: local_counts_work([name], n))
       for name in _LOCAL_ONLY},
    **dict.fromkeys((("dyck_path", name) for name in _ROW_STATISTICS), row_work),
    ("binary_tree", "leaves"): leaf_counts_work,
    ("binary_tree", "full_nodes"): leaf_counts_work,
    ("binary_tree", "height"): binary_height_work,
}

#: Peak-memory estimates of the methods of :data:`RECURRENCES`: (family, name) -> (n -> bytes).
RECURRENCE_BYTES: dict[tuple[str, str], Callable[[int], int]] = {
    **{key: (lambda n: 2 * 8 * (n + 1) ** 2) for key in RECURRENCES},
    ("dyck_path", "area"): q_catalan_bytes,
    ("dyck_path", "bounce"): q_catalan_bytes,
    ("dyck_path", "dinv"): q_catalan_bytes,
    ("dyck_path", "major_index"): macmahon_bytes,
    ("dyck_path", "height"): lambda n: 4 * (n + 1) * count_bits(n) // 8 + 8 * (n + 1) ** 2,
    ("binary_tree", "height"): lambda n: 4 * (n + 1) ** 2 * (count_bits(n) // 8 + 40),
    **{("dyck_path", name): (lambda n, name=name: local_counts_bytes([name], n))
       for name in _LOCAL_ONLY},
    **{("dyck_path", name): (lambda n: 3 * (n + 1) * count_bits(n) // 8)
       for name in _ROW_STATISTICS},
}

