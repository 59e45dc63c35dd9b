"""Compiled passes over packed Dyck words: one object decoded and measured at a time, in numba.

Each kernel walks a block of :func:`catalan.enumerate_array` words (``uint64``, first step in
bit ``2n - 1``), decodes every word into a small scratch array through a bijection from Dyck
words onto the family and writes one statistic's value per word. A distribution needs only the
set of objects, so the bijection need not be the family's own encoding; each one is named
below with its reference, and the tests check, for n <= 8, that the decoded objects are exactly
the family's objects and, for n <= 9, that every distribution equals the definition's.

Why compiled: the same decoders written as numpy passes over the step rows (one row op per
step and level) took 259 ms per block of 2^19 words for the 312-avoiding permutations alone
(17.6 s of CPU at n = 16, measured on the shared machine), against the 10 s goal for the whole
distribution; compiled, a word costs tens of nanoseconds.

Decoders (all O(n), iterative):

* permutations: the stack word (push 1, 2, ... on an up step, pop on a down step; the pops are
  a 312-avoiding permutation, Knuth, TAOCP 1, 2.2.1, exercise 5); reversal, complement and
  both give the 213-, 132- and 231-avoiding ones (Simion and Schmidt, Europ. J. Combin. 6
  (1985)). A 321-avoiding permutation is fixed by its left-to-right maxima, the other entries
  increasing; the peak after ``y`` down and ``x`` up steps is the maximum ``pi(y + 1) = x``
  (Billey, Jockusch and Stanley, J. Algebraic Combin. 2 (1993); Krattenthaler, Adv. Appl.
  Math. 27 (2001)); its reversal avoids 123.
* set partitions: the word read in pairs of steps, one pair per element ``i``: the first step
  is down when ``i`` closes an arc (has a predecessor in its block), the second up when it opens
  one (has a successor). Every Dyck word is such a word (the height before each pair is twice
  the number of open arcs), and the arcs are closed last-in first-out for the noncrossing
  partitions, first-in first-out for the nonnesting ones (the open/close data of arcs,
  Chen, Deng, Du, Stanley and Yan, Trans. Amer. Math. Soc. 359 (2007)).
* binary trees: the family's own ``1 L 0 R`` word (a node, its left subtree, a down step, its
  right subtree); triangulations through their dual binary tree (the root triangle on the side
  ``(0, n + 1)``, the left subtree triangulating the polygon on its left side).
* ordered forests: the family's word (the preorder degrees of the tree with a root added, each
  degree ``d`` as ``d`` up steps then a down step, the last down step left out).
* area sequences, 2 x n tableaux: the family's words (the height before each up step; the top
  row's entries as the up steps).
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = [
    "decode_partitions",
    "decode_permutations",
    "forest_values",
    "partition_values",
    "permutation_values",
    "tree_values",
    "word_values",
]

@numba.njit(cache=True, nogil=True)
def _step(w, n, t):
    return (w >> np.uint64(2 * n - 1 - t)) & np.uint64(1)


@numba.njit(cache=True, nogil=True)
def _permutation(w, n, cls, p, mark):
    """Decode one word into ``p[0..n-1]`` (values 1..n); ``mark`` is scratch of n + 2 entries.

    Branch-free over the steps (the steps of a random word are unpredictable)."""
    x = w << np.uint64(64 - 2 * n) if n else np.uint64(0)
    if cls <= 3:  # the stack word: pops of 1, 2, ... pushed in order avoid 312
        sp = 0
        label = 0
        j = 0
        for _ in range(2 * n):
            b = np.int64(x >> np.uint64(63))
            x = x << np.uint64(1)
            label += b
            at = sp - 1 + b  # push at sp, or pop from sp - 1
            top = mark[at]
            mark[at] = top + b * (label - top)
            p[j] = top  # kept when popping; a push's write is overwritten by a later pop
            j += 1 - b
            sp += 2 * b - 1
    else:  # left-to-right maxima at the peaks, the other values increasing: avoids 321
        for v in range(n + 2):
            mark[v] = 0
        for q in range(n + 1):
            p[q] = 0
        ups = 0
        downs = 0
        b = np.int64(x >> np.uint64(63))
        for _ in range(2 * n):
            x = x << np.uint64(1)
            nb = np.int64(x >> np.uint64(63))  # the next step (0 past the end)
            ups += b
            peak = b * (1 - nb)
            p[downs] += peak * ups
            mark[ups] += peak
            downs += 1 - b
            b = nb
        free = 0
        for v in range(1, n + 1):  # the values not at a peak, in increasing order
            mark[n + 1 + free] = v  # mark[n + 1 ...] doubles as the list
            free += 1 - mark[v]
        k = 0
        for q in range(n):
            z = p[q] == 0
            p[q] += z * mark[n + 1 + k]
            k += z
    if cls == 1 or cls == 3 or cls == 5:  # reversal
        for i in range(n // 2):
            p[i], p[n - 1 - i] = p[n - 1 - i], p[i]
    if cls == 2 or cls == 3:  # complement
        for i in range(n):
            p[i] = n + 1 - p[i]


@numba.njit(cache=True, nogil=True)
def _bit_counts(bits):
    """The number of ones of every integer below ``2**bits``."""
    ones = np.zeros(1 << bits, dtype=np.int64)
    for i in range(1, 1 << bits):
        ones[i] = ones[i >> 1] + (i & 1)
    return ones


@numba.njit(cache=True, nogil=True)
def _longest_run(p, n, sign, ones):
    """The longest increasing (sign 1) or decreasing (sign -1) subsequence: patience sorting
    with the piles' top values as the bits of one integer (adding x takes the place of the
    least top above it), branch-free; ``ones`` is a table of bit counts."""
    tops = np.uint64(0)
    for i in range(n):
        x = p[i] if sign > 0 else n + 1 - p[i]
        bit = np.uint64(1) << np.uint64(x)
        above = tops & ~((bit << np.uint64(1)) - np.uint64(1))
        tops = (tops ^ (above & (~above + np.uint64(1)))) | bit
    return ones[tops]


@numba.njit(cache=True, nogil=True)
def _permutation_statistic(p, n, which, scratch, ones):
    if which == 0 or which == 3 or which == 4:  # runs (ascents + 1), descents, major index
        asc = 0
        des = 0
        maj = 0
        for i in range(n - 1):
            if p[i] < p[i + 1]:
                asc += 1
            else:
                des += 1
                maj += i + 1
        if which == 0:
            return asc + 1 if n else 0
        return des if which == 3 else maj
    if which == 1:  # components
        top = 0
        count = 0
        for i in range(n):
            top = max(top, p[i])
            if top == i + 1:
                count += 1
        return count
    if which == 2:  # inversions
        count = 0
        seen = np.uint64(0)
        for i in range(n):  # the values seen so far as bits: i - (those below p[i])
            bit = np.uint64(1) << np.uint64(p[i])
            count += i - ones[seen & (bit - np.uint64(1))]
            seen |= bit
        return count
    if which == 5 or which == 6:  # fixed points, excedances
        count = 0
        for i in range(n):
            if (which == 5 and p[i] == i + 1) or (which == 6 and p[i] > i + 1):
                count += 1
        return count
    if which == 7 or which == 8:  # peaks, valleys
        count = 0
        for i in range(1, n - 1):
            up = p[i - 1] < p[i] and p[i] > p[i + 1]
            down = p[i - 1] > p[i] and p[i] < p[i + 1]
            if (which == 7 and up) or (which == 8 and down):
                count += 1
        return count
    if which == 9:  # recoils: values x with x + 1 to their left
        for i in range(n):
            scratch[p[i]] = i
        count = 0
        for x in range(1, n):
            if scratch[x + 1] < scratch[x]:
                count += 1
        return count
    if which == 10:  # saliances (right-to-left maxima)
        top = 0
        count = 0
        for i in range(n - 1, -1, -1):
            if p[i] > top:
                top = p[i]
                count += 1
        return count
    if which == 11 or which == 15:  # left-to-right maxima, minima
        best = 0 if which == 11 else n + 1
        count = 0
        for i in range(n):
            if (which == 11 and p[i] > best) or (which == 15 and p[i] < best):
                best = p[i]
                count += 1
        return count
    if which == 12 or which == 13:  # lis, lds
        return _longest_run(p, n, 1 if which == 12 else -1, ones)
    return p[0] if n else 0  # first value


@numba.njit(cache=True, nogil=True)
def permutation_values(words, n, cls, which, out):
    """Statistic number ``which`` of :data:`~catalan.statistics.vectorised.PERMUTATION_STATS` of
    the class ``cls`` (:data:`~catalan.statistics.vectorised.PERMUTATION_CLASSES`), per word."""
    p = np.zeros(n + 1, dtype=np.int64)
    mark = np.zeros(2 * n + 2, dtype=np.int64)
    scratch = np.zeros(n + 2, dtype=np.int64)
    ones = _bit_counts(n + 2 if which in (2, 12, 13) else 0)
    for r in range(words.size):
        _permutation(words[r], n, cls, p, mark)
        out[r] = _permutation_statistic(p, n, which, scratch, ones)


@numba.njit(cache=True, nogil=True)
def decode_permutations(words, n, cls):
    """The permutations of the words, one row each (for the tests)."""
    out = np.zeros((words.size, n), dtype=np.int64)
    p = np.zeros(n + 1, dtype=np.int64)
    mark = np.zeros(2 * n + 2, dtype=np.int64)
    for r in range(words.size):
        _permutation(words[r], n, cls, p, mark)
        out[r, :] = p[:n]
    return out


@numba.njit(cache=True, nogil=True)
def _partition(w, n, fifo, block, source, queue):
    """Decode one word: ``block[i]`` (blocks numbered by their least elements) and
    ``source[i]``, the element whose arc ends at ``i`` (-1 if none); returns the block count."""
    blocks = 0
    head = 0
    tail = 0
    for i in range(n):
        if not _step(w, n, 2 * i):  # i closes an arc
            if fifo:
                src = queue[head]
                head += 1
            else:
                tail -= 1
                src = queue[tail]
            source[i] = src
            block[i] = block[src]
        else:
            source[i] = -1
            block[i] = blocks
            blocks += 1
        if _step(w, n, 2 * i + 1):  # i opens an arc
            queue[tail] = i
            tail += 1
    return blocks


@numba.njit(cache=True, nogil=True)
def partition_values(words, n, fifo, which, out):
    """Statistic number ``which`` of :data:`~catalan.statistics.vectorised.PARTITION_STATS` of the
    partitions (``fifo``: the nonnesting ones), per word."""
    block = np.zeros(max(n, 1), dtype=np.int64)
    source = np.zeros(max(n, 1), dtype=np.int64)
    queue = np.zeros(max(n, 1), dtype=np.int64)
    sizes = np.zeros(max(n, 1), dtype=np.int64)
    for r in range(words.size):
        blocks = _partition(words[r], n, fifo, block, source, queue)
        for b in range(blocks):
            sizes[b] = 0
        for i in range(n):
            sizes[block[i]] += 1
        if which == 0:
            out[r] = blocks
        elif which == 1:
            out[r] = np.sum(sizes[:blocks] == 1)
        elif which == 2:
            out[r] = np.max(sizes[:blocks]) if blocks else 0
        elif which == 3:
            out[r] = sizes[0] if n else 0
        else:  # crossings: arcs (a, b), (c, d) with a < c < b < d
            count = 0
            for b in range(n):
                a = source[b]
                if a < 0:
                    continue
                for d in range(b + 1, n):
                    c = source[d]
                    if a < c < b:
                        count += 1
            out[r] = count


@numba.njit(cache=True, nogil=True)
def decode_partitions(words, n, fifo):
    """The block of each element, one row per word (for the tests)."""
    out = np.zeros((words.size, n), dtype=np.int64)
    block = np.zeros(max(n, 1), dtype=np.int64)
    source = np.zeros(max(n, 1), dtype=np.int64)
    queue = np.zeros(max(n, 1), dtype=np.int64)
    for r in range(words.size):
        _partition(words[r], n, fifo, block, source, queue)
        out[r, :] = block[:n]
    return out


@numba.njit(cache=True, nogil=True)
def _binary_tree(w, n, left, right, stack):
    """Decode a ``1 L 0 R`` word: children of the nodes, numbered in preorder (-1: none)."""
    sp = 0
    parent = -1
    side = 0  # where the next node goes: 0 the left, 1 the right child of ``parent``
    v = 0
    for t in range(2 * n):
        if _step(w, n, t):
            left[v] = -1
            right[v] = -1
            if parent >= 0:
                if side == 0:
                    left[parent] = v
                else:
                    right[parent] = v
            stack[sp] = v
            sp += 1
            parent = v
            side = 0
            v += 1
        else:
            sp -= 1
            parent = stack[sp]
            side = 1


@numba.njit(cache=True, nogil=True)
def _tree_statistic(n, which, left, right, size, lo, hi, kind):
    for v in range(n - 1, -1, -1):  # children follow their parent in preorder
        size[v] = 1 + (size[left[v]] if left[v] >= 0 else 0) + (size[right[v]] if right[v] >= 0 else 0)
    if which == 0:  # path length: the sum of the depths = the sum of the subtree sizes - n
        return np.sum(size[:n]) - n
    if which == 1:  # hooks: a node starts one unless it continues its parent's branch
        tops = 0
        for v in range(n):
            if v == 0:
                kind[v] = 0
                tops += 1
            for c, s in ((left[v], -1), (right[v], 1)):
                if c >= 0:
                    if kind[v] == 0 or kind[v] == s:
                        kind[c] = s
                    else:
                        kind[c] = 0
                        tops += 1
        return tops if n else 0
    if which == 2:  # hook product
        prod = 1
        for v in range(n):
            prod *= size[v]
        return prod
    # triangulations: node v is the triangle (lo, k, hi) on its parent's side (lo, hi)
    if n == 0:
        return 0
    lo[0] = 0
    hi[0] = n + 1
    ears = 0
    internal = 0
    for v in range(n):
        k = lo[v] + (size[left[v]] if left[v] >= 0 else 0) + 1
        if left[v] >= 0:
            lo[left[v]] = lo[v]
            hi[left[v]] = k
        if right[v] >= 0:
            lo[right[v]] = k
            hi[right[v]] = hi[v]
        sides = (left[v] < 0) + (right[v] < 0) + (v == 0)
        if sides >= 2:
            ears += 1
        if sides == 0:
            internal += 1
    if which == 3:
        return ears
    if which == 6:
        return internal
    for x in range(n + 2):
        kind[x] = 0
    for v in range(1, n):  # the diagonals: the sides shared with the parent
        kind[lo[v]] += 1
        kind[hi[v]] += 1
    return kind[0] if which == 4 else np.max(kind[: n + 2])


@numba.njit(cache=True, nogil=True)
def tree_values(words, n, which, out):
    """Statistic number ``which`` of :data:`~catalan.statistics.vectorised.TREE_STATS`: of the
    binary trees (0-2) or of the triangulations (3-6), per word."""
    m = max(n, 1)
    left = np.zeros(m, dtype=np.int64)
    right = np.zeros(m, dtype=np.int64)
    stack = np.zeros(m, dtype=np.int64)
    size = np.zeros(m, dtype=np.int64)
    lo = np.zeros(m, dtype=np.int64)
    hi = np.zeros(m, dtype=np.int64)
    kind = np.zeros(n + 2, dtype=np.int64)
    for r in range(words.size):
        _binary_tree(words[r], n, left, right, stack)
        out[r] = _tree_statistic(n, which, left, right, size, lo, hi, kind)


@numba.njit(cache=True, nogil=True)
def forest_values(words, n, which, out):
    """Height (nodes on a longest root-to-leaf path) or largest degree of the forests.

    The word lists the degrees of the tree with a root above the forest in preorder; the
    depths come from a stack of the children still to visit."""
    pending = np.zeros(n + 2, dtype=np.int64)
    for r in range(words.size):
        w = words[r]
        t = 0
        sp = 0
        best = 0
        for v in range(n + 1):
            d = 0
            while t < 2 * n and _step(w, n, t):
                d += 1
                t += 1
            t += 1  # the down step closing the degree (absent after the last node)
            depth = sp
            if which == 0:
                best = max(best, depth)
            elif v:
                best = max(best, d)
            if d:
                pending[sp] = d
                sp += 1
            else:
                while sp and pending[sp - 1] == 1:
                    sp -= 1
                if sp:
                    pending[sp - 1] -= 1
        out[r] = best


@numba.njit(cache=True, nogil=True)
def word_values(words, n, which, out):
    """Area sequences' levels (0) and 2 x n tableaux' major index (1), read off the words."""
    for r in range(words.size):
        w = words[r]
        if which == 0:  # a_(i+1) = a_i: exactly one down step between two up steps
            count = 0
            downs = -1  # -1 before the first up step
            for t in range(2 * n):
                if _step(w, n, t):
                    if downs == 1:
                        count += 1
                    downs = 0
                elif downs >= 0:
                    downs += 1
            out[r] = count
        else:  # i on top (step i up) and i + 1 below (step i + 1 down), i < 2n
            total = 0
            for t in range(2 * n - 1):
                if _step(w, n, t) and not _step(w, n, t + 1):
                    total += t + 1
            out[r] = total
