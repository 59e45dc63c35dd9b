"""Brute-force enumerations for the family tests: every set partition and every perfect matching.

Loaded by path from the test modules (``importlib``), so the oracles stay outside the library
and are written once. Iterative, small sizes only.
"""

from __future__ import annotations


def set_partitions(n: int) -> list[tuple[tuple[int, ...], ...]]:
    """All set partitions of 1..n as tuples of sorted tuples (restricted growth, iteratively)."""
    out = []
    stack: list[tuple[int, list[list[int]]]] = [(1, [])]
    while stack:
        x, blocks = stack.pop()
        if x > n:
            out.append(tuple(sorted(tuple(b) for b in blocks)))
            continue
        for k in range(len(blocks)):
            stack.append((x + 1, [[*b, x] if j == k else b for j, b in enumerate(blocks)]))
        stack.append((x + 1, [*blocks, [x]]))
    return out


def perfect_matchings(m: int) -> list[tuple[tuple[int, int], ...]]:
    """All perfect matchings of 1..m (pair the smallest free point with each other one)."""
    out = []
    stack: list[tuple[tuple[tuple[int, int], ...], tuple[int, ...]]] = [((), tuple(range(1, m + 1)))]
    while stack:
        arcs, free = stack.pop()
        if not free:
            out.append(tuple(sorted(arcs)))
            continue
        first, rest = free[0], free[1:]
        for k, other in enumerate(rest):
            stack.append(((*arcs, (first, other)), rest[:k] + rest[k + 1:]))
    return out
