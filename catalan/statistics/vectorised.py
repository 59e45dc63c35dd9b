"""Distributions of statistics without a recurrence, over packed Dyck words in blocks.

:func:`catalan.enumerate_array` lists the C_n objects of a family as packed ``uint64`` Dyck
words (hundreds of millions a second); each statistic here is computed on a block of words at
once, instead of one Python call per object, so that the C_16 = 35,357,670 objects of size 16
take seconds. Two kinds:

* numpy passes over the ``2n`` steps (one contiguous row each) of the block, for statistics
  read off the words: Dyck paths' tunnels and pyramid weight, ordered trees' and Lukasiewicz
  words' largest degree and unary nodes (the words of those families: the nodes in preorder,
  each as ``d`` ones (its number of children) followed by a zero, the last zero left out);
* compiled kernels (:mod:`catalan.statistics._kernels`, numba) that decode each word into an
  object of the family through a named bijection and measure it: the pattern classes,
  noncrossing and nonnesting partitions, binary trees, triangulations, ordered forests, area
  sequences and 2 x n tableaux. A distribution needs only the set of objects, and every
  family's words are all the Dyck words of the size, so the bijection may differ from the
  family's own encoding.

Every entry of :data:`VECTORISED` maps a block of packed words and n to the values; the tests
compare each with the statistic's definition on every object for n <= 9, and check for n <= 8
that the kernels' decoders give exactly the family's objects.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence

from catalan._lazy import lazy_module

np = lazy_module("numpy")


__all__ = ["BLOCK", "PARTITION_STATS", "PERMUTATION_CLASSES", "PERMUTATION_STATS", "TREE_STATS",
           "VECTORISED", "VECTORISED_LIMIT", "vectorised_distribution"]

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


def _on_steps(func: Callable[[np.ndarray], np.ndarray]) -> Callable[[np.ndarray, int], np.ndarray]:
    """A function of the step array as a function of a block of packed words and n."""
    return lambda words, n: func(_steps(words, n))


def _compiled(kernel: str, *args: int) -> Callable[[np.ndarray, int], np.ndarray]:
    """A kernel of :mod:`catalan.statistics._kernels` (numba, imported on first use)."""
    def values(words: np.ndarray, n: int) -> np.ndarray:
        from catalan.statistics import _kernels
        out = np.empty(len(words), dtype=np.int64)
        getattr(_kernels, kernel)(np.ascontiguousarray(words), n, *args, out)
        return out
    return values


#: (family, statistic) -> function of a block of packed words and n giving the values.
VECTORISED: dict[tuple[str, str], Callable[[np.ndarray, int], np.ndarray]] = {
    ("dyck_path", "tunnels"): _on_steps(_tunnels),
    ("dyck_path", "pyramid_weight"): _on_steps(_pyramid_weight),
    ("ordered_tree", "max_degree"): _on_steps(lambda s: _runs_of_ones(s)[0]),
    ("ordered_tree", "unary_nodes"): _on_steps(lambda s: _runs_of_ones(s)[1]),
    ("lukasiewicz_word", "max_entry"): _on_steps(lambda s: _runs_of_ones(s)[0]),
    ("lukasiewicz_word", "ones"): _on_steps(lambda s: _runs_of_ones(s)[1]),
}


#: The statistics of the permutation kernel, by number (the 231 class lacks the last).
PERMUTATION_STATS = ("runs", "components", "inversions", "descents", "major_index",
                     "fixed_points", "excedances", "peaks", "valleys", "recoils", "saliances",
                     "left_to_right_maxima", "lis", "lds", "first_value", "left_to_right_minima")
#: Family -> the class number of the permutation kernel.
PERMUTATION_CLASSES = {"avoiding_312_permutation": 0, "avoiding_213_permutation": 1,
                       "avoiding_132_permutation": 2, "avoiding_permutation": 3,
                       "avoiding_321_permutation": 4, "avoiding_123_permutation": 5}
#: The statistics of the partition kernel, by number (crossings: nonnesting only).
PARTITION_STATS = ("blocks", "singletons", "largest_block", "block_of_1", "crossings")
#: The statistics of the tree kernel, by number.
TREE_STATS = (("binary_tree", "path_length"), ("binary_tree", "hook_number"),
              ("binary_tree", "hook_product"), ("triangulation", "ears"),
              ("triangulation", "degree_0"), ("triangulation", "max_degree"),
              ("triangulation", "internal_triangles"))


def _compiled_table() -> dict[tuple[str, str], Callable[[np.ndarray, int], np.ndarray]]:
    """The statistics computed by the compiled kernels (listing them does not import numba)."""
    table = {}
    for fam, cls in PERMUTATION_CLASSES.items():
        for which, name in enumerate(PERMUTATION_STATS):
            if fam != "avoiding_permutation" or name != "left_to_right_minima":
                table[fam, name] = _compiled("permutation_values", cls, which)
    for fam, fifo in (("noncrossing_partition", 0), ("nonnesting_partition", 1)):
        for which, name in enumerate(PARTITION_STATS):
            if fifo or name != "crossings":
                table[fam, name] = _compiled("partition_values", fifo, which)
    for which, key in enumerate(TREE_STATS):
        table[key] = _compiled("tree_values", which)
    table["ordered_forest", "height"] = _compiled("forest_values", 0)
    table["ordered_forest", "max_degree"] = _compiled("forest_values", 1)
    table["area_sequence", "levels"] = _compiled("word_values", 0)
    table["young_tableau", "major_index"] = _compiled("word_values", 1)
    return table


VECTORISED.update(_compiled_table())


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
    from catalan.progress import progress as reporter

    words = enumerate_array(family, n)
    bar = reporter(len(words), "distribution", "objects", progress)
    for start in range(0, len(words), BLOCK):
        block = words[start:start + BLOCK]
        bar.update(len(block))
        cols = [f(block, n).astype(np.int64, copy=False) for f in funcs]
        for values, c in _tally(cols):
            counts[values] += c
    bar.close()
    return dict(sorted(counts.items()))


def _tally(cols: list[np.ndarray]) -> list[tuple[tuple[int, ...], int]]:
    """The distinct rows of the columns with their counts: one bincount of a mixed-radix code,
    or ``numpy.unique`` when the values are too large for a bincount (hook products)."""
    low = [int(c.min()) for c in cols]
    width = [int(c.max()) - lo + 1 for c, lo in zip(cols, low, strict=True)]
    total = 1
    for w in width:
        total *= w
    if total > 1 << 20:
        if len(cols) == 1:
            values, counts = np.unique(cols[0], return_counts=True)
            return [((v,), c) for v, c in zip(values.tolist(), counts.tolist(), strict=True)]
        rows, counts = np.unique(np.stack(cols, axis=1), axis=0, return_counts=True)
        return [(tuple(row), c) for row, c in zip(rows.tolist(), counts.tolist(), strict=True)]
    code = cols[0] - low[0]
    for c, lo, w in zip(cols[1:], low[1:], width[1:], strict=True):  # mixed radix: one bincount
        code = code * w + (c - lo)
    counts = np.bincount(code)
    keys = np.flatnonzero(counts)
    parts = []
    for lo, w in zip(reversed(low), reversed(width), strict=True):
        keys, v = np.divmod(keys, w)
        parts.append((v + lo).tolist())
    rows = zip(*reversed(parts), strict=True)
    return list(zip(rows, counts[np.flatnonzero(counts)].tolist(), strict=True))


def vectorised_bytes(n: int, k: int) -> int:
    """Peak bytes: the ``8 C_n`` bytes of packed words plus one block's work arrays."""
    from catalan.numbers import catalan_number
    return 8 * catalan_number(n) + min(BLOCK, catalan_number(n)) * (2 * n + 1) * (8 + 2 * k)
