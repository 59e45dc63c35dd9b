"""Distributions of statistics without a recurrence, vectorised over packed Dyck words.

:func:`catalan.enumerate_array` lists the C_n objects of a family as packed ``uint64`` Dyck
words (hundreds of millions a second); each statistic here is a handful of numpy passes over
the ``2n`` steps (one contiguous row each) of a block of words, instead of one Python call per object, so that the
C_16 = 35,357,670 objects of size 16 take seconds. The words are those of the family's
order-preserving encoding (:mod:`catalan.orders.arrays`): the Dyck word itself for Dyck paths;
for ordered trees and Lukasiewicz words, the nodes in preorder, each as ``d`` ones (its number
of children) followed by a zero, the last node's zero left out.

Every function maps a ``(2n, k)`` ``int8`` array of steps (1 up, 0 down) to the ``k`` values;
the tests compare each with the statistic's definition on every object for n <= 9.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence

from catalan._lazy import lazy_module

np = lazy_module("numpy")


__all__ = ["BLOCK", "VECTORISED", "VECTORISED_LIMIT", "vectorised_distribution"]

#: Words per block: each block's work arrays take about ``BLOCK * (2n + 1) * 8`` bytes.
BLOCK = 1 << 19

#: The most objects the vectorised path enumerates (C_17 = 129,644,790 words take ~1 GiB).
VECTORISED_LIMIT = 200_000_000


def _steps(words: np.ndarray, n: int) -> np.ndarray:
    """The ``(2n, k)`` steps of k packed words, one contiguous row per step."""
    out = np.empty((2 * n, len(words)), dtype=np.int8)
    for t in range(2 * n):
        out[t] = (words >> np.uint64(2 * n - 1 - t)) & np.uint64(1)
    return out


def _tunnels(s: np.ndarray) -> np.ndarray:
    """Centred tunnels: up step i matched by the down step 2n - 1 - i (0-based).

    With heights ``h`` (h_0 = 0, h_(t+1) = h_t +- 1), up step i is matched at j when
    ``h_(j+1) = h_i`` and every height strictly between stays above ``h_i``; the minimum over
    the middle window grows outwards from the centre, one pass per i.
    """
    two_n, k = s.shape
    n = two_n // 2
    h = np.zeros((two_n + 1, k), dtype=np.int8)
    for t in range(two_n):
        np.add(h[t], 2 * s[t] - 1, out=h[t + 1])
    count = np.zeros(k, dtype=np.int8)
    inner = np.full(k, np.iinfo(np.int8).max, dtype=np.int8)  # min of h[i+1 .. 2n-i-1]
    for i in range(n - 1, -1, -1):
        j = two_n - 1 - i
        np.minimum(inner, np.minimum(h[i + 1], h[j]), out=inner)
        count += (s[i] == 1) & (h[j + 1] == h[i]) & (inner > h[i])
    return count


def _pyramid_weight(s: np.ndarray) -> np.ndarray:
    """Sum over the peaks of min(run of up steps ending there, run of down steps after it)."""
    two_n, k = s.shape
    up = np.zeros((two_n, k), dtype=np.int8)
    run = np.zeros(k, dtype=np.int8)
    for t in range(two_n):
        run = (run + 1) * s[t]
        up[t] = run
    total = np.zeros(k, dtype=np.int16)
    run[:] = 0
    for t in range(two_n - 1, 0, -1):  # run: down steps from t on
        run = (run + 1) * (1 - s[t])
        total += np.minimum(up[t - 1], run) * (s[t - 1] == 1)
    return total


def _runs_of_ones(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The largest run of ones and the number of runs of exactly one 1, per column."""
    two_n, k = s.shape
    run = np.zeros(k, dtype=np.int8)
    longest = np.zeros(k, dtype=np.int8)
    singles = np.zeros(k, dtype=np.int8)
    for t in range(two_n):
        singles += (s[t] == 0) & (run == 1)
        run = (run + 1) * s[t]
        np.maximum(longest, run, out=longest)
    singles += run == 1
    return longest, singles


#: (family, statistic) -> function of the step array giving the values.
VECTORISED: dict[tuple[str, str], Callable[[np.ndarray], np.ndarray]] = {
    ("dyck_path", "tunnels"): _tunnels,
    ("dyck_path", "pyramid_weight"): _pyramid_weight,
    ("ordered_tree", "max_degree"): lambda s: _runs_of_ones(s)[0],
    ("ordered_tree", "unary_nodes"): lambda s: _runs_of_ones(s)[1],
    ("lukasiewicz_word", "max_entry"): lambda s: _runs_of_ones(s)[0],
    ("lukasiewicz_word", "ones"): lambda s: _runs_of_ones(s)[1],
}


def vectorised_distribution(family: str, names: Sequence[str], n: int, *,
                            progress: bool | None = False) -> dict[tuple[int, ...], int]:
    """The joint distribution of statistics of :data:`VECTORISED` over the objects of size n.

    The caller checks the limits (:data:`VECTORISED_LIMIT` and the memory limit, which
    :func:`~catalan.enumerate_array` checks for its words). ``progress``: as in
    :func:`catalan.progress.progress`, counting the words done block by block.

    >>> vectorised_distribution("dyck_path", ["tunnels"], 3)
    {(0,): 2, (1,): 2, (3,): 1}
    """
    from catalan.orders.arrays import enumerate_array

    funcs = [VECTORISED[family, name] for name in names]
    counts: Counter[tuple[int, ...]] = Counter()
    if n == 0:
        empty = np.zeros((0, 1), dtype=np.int8)
        counts[tuple(int(f(empty)[0]) for f in funcs)] += 1
        return dict(counts)
    from catalan.progress import progress as reporter

    words = enumerate_array(family, n)
    bar = reporter(len(words), "distribution", "objects", progress)
    for start in range(0, len(words), BLOCK):
        bar.update(min(BLOCK, len(words) - start))
        s = _steps(words[start:start + BLOCK], n)
        cols = [f(s).astype(np.int64) for f in funcs]
        width = [int(c.max()) + 1 for c in cols]
        code = np.zeros(len(cols[0]), dtype=np.int64)
        for c, w in zip(cols, width, strict=True):  # mixed radix: one bincount per block
            code = code * w + c
        for key, c in enumerate(np.bincount(code).tolist()):
            if c:
                values = []
                for w in reversed(width):
                    key, v = divmod(key, w)
                    values.append(v)
                counts[tuple(reversed(values))] += c
    bar.close()
    return dict(sorted(counts.items()))


def vectorised_bytes(n: int, k: int) -> int:
    """Peak bytes: the ``8 C_n`` bytes of packed words plus one block's work arrays."""
    from catalan.numbers import catalan_number
    return 8 * catalan_number(n) + min(BLOCK, catalan_number(n)) * (2 * n + 1) * (8 + 2 * k)
