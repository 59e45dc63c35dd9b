"""Distributions of Dyck-path statistics in polynomial time, by recurrences and dynamic programming.

Coefficient arrays are exact: numpy ``int64`` while the Catalan number fits (every coefficient
is at most C_n), Python integers (``dtype=object``) beyond.

- area, bounce and dinv: Carlitz and Riordan's recurrence for the q-Catalan numbers
  ``C_(n+1)(q) = sum_k q^k C_k(q) C_(n-k)(q)`` (first-return decomposition ``1 A 0 B``, area
  ``area(A) + |A| + area(B)``); bounce and dinv are equidistributed with area because
  ``sum q^area t^bounce = sum q^dinv t^area`` is symmetric in q and t (Haglund 2008,
  Theorem 3.10 and Corollary 3.4).
- area and bounce jointly: Haglund's recurrence for the q,t-Catalan numbers (below).
- local statistics (peaks, valleys, returns, hills, double rises and falls, initial rises,
  major index, area, the heights of the peaks), one at a time or jointly: a transfer-matrix
  dynamic program over (height, previous step, still in the first run) whose cells hold
  coefficient arrays, O(n^2) cells of size the product of the value ranges.
- height: paths that stay below each bound h, by the same kind of program, O(n^3).
- first return: ``C_(k-1) C_(n-k)`` paths return first at 2k.
- binary trees: leaves by Touchard's identity, height by the series of bounded height.
- final falls: equidistributed with initial rises (reversing the path and swapping the steps
  is an involution taking one to the other).

References: L. Carlitz and J. Riordan, "Two element lattice permutation numbers and their
q-generalization", Duke Math. J. 31 (1964); J. Haglund, *The q,t-Catalan numbers and the space of
diagonal harmonics* (2008), Theorem 3.10; A. M. Garsia and J. Haglund, "A proof of the q,t-Catalan
positivity conjecture", Discrete Math. 256 (2002); E. Deutsch, "Dyck path enumeration" (1999).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from math import comb
from typing import TYPE_CHECKING

from catalan.numbers import catalan_number

if TYPE_CHECKING:  # numpy is imported where it is used: 'import catalan' stays quick
    import numpy as np

__all__ = [
    "LOCAL",
    "RECURRENCES",
    "binary_height_counts",
    "binary_leaf_counts",
    "dyck_first_return_counts",
    "dyck_height_counts",
    "dyck_local_counts",
    "q_binomial",
    "q_catalan_coefficients",
    "qt_catalan_coefficients",
]

_INT64_SAFE = 2**62


def _dtype(n: int) -> type | np.dtype:
    import numpy as np
    return np.int64 if catalan_number(n + 1) < _INT64_SAFE else object


def q_catalan_coefficients(n: int) -> np.ndarray:
    """Coefficients of ``sum q^area`` over Dyck paths of semilength n (Carlitz-Riordan). O(n^4).

    >>> q_catalan_coefficients(3).tolist()
    [1, 2, 1, 1]
    """
    import numpy as np
    dtype = _dtype(n)
    polys = [np.ones(1, dtype=dtype)]
    for m in range(n):
        out = np.zeros(m * (m + 1) // 2 + 1, dtype=dtype)
        for k in range(m + 1):
            prod = np.convolve(polys[k], polys[m - k]) if dtype is np.int64 else _convolve(
                polys[k], polys[m - k])
            out[k:k + len(prod)] += prod
        polys.append(out)
    return polys[n]


def _convolve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact convolution of object (Python int) arrays."""
    import numpy as np
    out = np.zeros(len(a) + len(b) - 1, dtype=object)
    for i, x in enumerate(a):
        if x:
            out[i:i + len(b)] += x * b
    return out


def q_binomial(m: int, r: int) -> list[int]:
    """Coefficients of the Gaussian binomial ``[m choose r]_q`` (Pascal's q-recurrence).

    >>> q_binomial(4, 2)
    [1, 1, 2, 1, 1]
    """
    if r < 0 or r > m:
        return [0]
    rows = [[1]]  # [j choose i]_q for the current j, i = 0..j
    for j in range(1, m + 1):
        new = [[1]]
        for i in range(1, j):
            # [j, i] = [j-1, i-1] + q^i [j-1, i]
            a, b = rows[i - 1], rows[i]
            size = max(len(a), len(b) + i)
            c = [0] * size
            for e, x in enumerate(a):
                c[e] += x
            for e, x in enumerate(b):
                c[e + i] += x
            new.append(c)
        new.append([1])
        rows = new
    return rows[r]


def qt_catalan_coefficients(n: int) -> np.ndarray:
    """The matrix ``M[a, b]`` = Dyck paths of semilength n with area a and bounce b.

    Haglund's recurrence (Haglund 2008, Theorem 3.10): with ``C_(n,n) = q^(n(n-1)/2)``,
    ``C_(n,k) = t^(n-k) q^(k(k-1)/2) sum_(r=1)^(n-k) [r+k-1 choose r]_q C_(n-k,r)`` and
    ``C_n = sum_k C_(n,k)``. O(n^6) arithmetic at worst; n = 12 takes milliseconds.

    >>> qt_catalan_coefficients(3).tolist()
    [[0, 0, 0, 1], [0, 1, 1, 0], [0, 1, 0, 0], [1, 0, 0, 0]]
    """
    import numpy as np
    dtype = _dtype(n)
    size = n * (n - 1) // 2 + 1 if n else 1
    # table[m][k]: the matrix of C_(m,k), shape (size_m, size_m)
    table: list[list[np.ndarray | None]] = [[None] * (m + 1) for m in range(n + 1)]
    for m in range(1, n + 1):
        sm = m * (m - 1) // 2 + 1
        for k in range(1, m + 1):
            mat = np.zeros((sm, sm), dtype=dtype)
            qk = k * (k - 1) // 2
            if k == m:
                mat[qk, 0] = 1
            else:
                for r in range(1, m - k + 1):
                    sub = table[m - k][r]
                    rows, cols = sub.shape
                    for e, c in enumerate(q_binomial(r + k - 1, r)):
                        if c:
                            mat[qk + e:qk + e + rows, m - k:m - k + cols] += c * sub
            table[m][k] = mat
    if n == 0:
        return np.ones((1, 1), dtype=dtype)
    out = np.zeros((size, size), dtype=dtype)
    for k in range(1, n + 1):
        out += table[n][k]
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


def dyck_local_counts(names: Sequence[str], n: int) -> np.ndarray:
    """The joint distribution of local statistics as an array ``A[v_1, ..., v_k]``.

    ``A[v]`` is the number of Dyck paths of semilength n whose statistics ``names`` take the
    values ``v``. O(n^2) cells, each an array of the product of the value ranges.

    >>> dyck_local_counts(["peaks"], 4).tolist()
    [0, 1, 6, 6, 1]
    """
    import numpy as np
    rules = [LOCAL[name] for name in names]
    shape = tuple(bound(n) + 1 for _, bound in rules)
    dtype = _dtype(n)
    start = np.zeros(shape, dtype=dtype)
    start[(0,) * len(shape)] = 1
    cells: dict[tuple[int, int | None, bool], np.ndarray] = {(0, None, True): start}
    for t in range(2 * n):
        new: dict[tuple[int, int | None, bool], np.ndarray] = {}
        left = 2 * n - t - 1  # steps after this one
        for (h, prev, ini), arr in cells.items():
            for cur in (1, 0):
                h2 = h + 1 if cur else h - 1
                if h2 < 0 or h2 > left:
                    continue
                shift = tuple(inc(t, h, prev, cur, ini) for inc, _ in rules)
                moved = _shift(arr, shift)
                key = (h2, cur, ini and cur == 1)
                if key in new:
                    new[key] += moved
                else:
                    new[key] = moved
        cells = new
    total = np.zeros(shape, dtype=dtype)
    for arr in cells.values():
        total += arr
    return total


def _shift(arr: np.ndarray, shift: tuple[int, ...]) -> np.ndarray:
    import numpy as np
    if not any(shift):
        return arr.copy()
    out = np.zeros_like(arr)
    dst = tuple(slice(d, None) for d in shift)
    src = tuple(slice(0, s - d) for s, d in zip(arr.shape, shift, strict=True))
    out[dst] = arr[src]
    return out


def dyck_height_counts(n: int) -> np.ndarray:
    """``A[h]``: Dyck paths of semilength n with largest height h. O(n^3).

    >>> dyck_height_counts(4).tolist()
    [0, 1, 7, 5, 1]
    """
    import numpy as np
    dtype = _dtype(n)
    below = []  # below[h]: paths of height at most h
    for h in range(n + 1):
        row = np.zeros(h + 1, dtype=dtype)
        row[0] = 1
        for _ in range(2 * n):
            nxt = np.zeros_like(row)
            nxt[1:] += row[:-1]
            nxt[:-1] += row[1:]
            row = nxt
        below.append(row[0])
    out = np.zeros(n + 1, dtype=dtype)
    out[0] = 1 if n == 0 else 0
    for h in range(1, n + 1):
        out[h] = below[h] - below[h - 1]
    return out


def dyck_first_return_counts(n: int) -> np.ndarray:
    """``A[k]``: Dyck paths whose first return is at position 2k, ``C_(k-1) C_(n-k)``. O(n).

    >>> dyck_first_return_counts(3).tolist()
    [0, 2, 1, 2]
    """
    import numpy as np
    out = np.zeros(n + 1, dtype=object)
    if n == 0:
        out[0] = 1
    for k in range(1, n + 1):
        out[k] = catalan_number(k - 1) * catalan_number(n - k)
    return out


def _final_falls(n: int) -> np.ndarray:
    return dyck_local_counts(["initial_rises"], n)


def binary_leaf_counts(n: int) -> np.ndarray:
    """``A[k]``: binary trees with n nodes and k leaves, ``2^(n-2k+1) binomial(n-1, 2k-2) C_(k-1)``.

    Touchard's identity: remove the unary nodes to get a full binary tree with k leaves
    (C_(k-1) of them), then place the n - 2k + 1 unary nodes on its 2k - 1 nodes' upward
    edges, each with a side (Touchard 1952; Stanley, EC2, exercise 6.19 and its solution). O(n).

    >>> binary_leaf_counts(3).tolist()
    [0, 4, 1, 0]
    """
    import numpy as np
    out = np.zeros(n + 1, dtype=object)
    if n == 0:
        out[0] = 1
    for k in range(1, n + 1):
        if 2 * k - 1 <= n:
            out[k] = 2 ** (n - 2 * k + 1) * comb(n - 1, 2 * k - 2) * catalan_number(k - 1)
    return out


def binary_height_counts(n: int) -> np.ndarray:
    """``A[h]``: binary trees with n nodes and h nodes on a longest root path. O(n^3).

    The series of binary trees of height at most h satisfies ``B_h = 1 + x B_(h-1)^2``,
    truncated at degree n (Flajolet and Sedgewick, *Analytic Combinatorics* (2009), III.8).

    >>> binary_height_counts(3).tolist()
    [0, 0, 1, 4]
    """
    import numpy as np
    dtype = _dtype(n)
    series = np.zeros(n + 1, dtype=dtype)
    series[0] = 1  # B_0: the empty tree only
    at_most = [int(series[n])]
    for _ in range(n):
        square = (np.convolve(series, series) if dtype is np.int64
                  else _convolve(series, series))[:n]
        series = np.zeros(n + 1, dtype=dtype)
        series[0] = 1
        series[1:] = square
        at_most.append(int(series[n]))
    out = np.zeros(n + 1, dtype=object)
    out[0] = at_most[0]
    for h in range(1, n + 1):
        out[h] = at_most[h] - at_most[h - 1]
    return out


#: Statistics with a polynomial-time distribution: (family, name) -> (n -> coefficient array).
RECURRENCES: dict[tuple[str, str], Callable[[int], np.ndarray]] = {
    ("dyck_path", "area"): q_catalan_coefficients,
    ("dyck_path", "bounce"): q_catalan_coefficients,
    ("dyck_path", "dinv"): q_catalan_coefficients,
    ("dyck_path", "height"): dyck_height_counts,
    ("dyck_path", "first_return"): dyck_first_return_counts,
    ("dyck_path", "final_falls"): _final_falls,
    **{("dyck_path", name): (lambda n, name=name: dyck_local_counts([name], n)) for name in LOCAL
       if name != "area"},
    ("binary_tree", "leaves"): binary_leaf_counts,
    ("binary_tree", "height"): binary_height_counts,
}
