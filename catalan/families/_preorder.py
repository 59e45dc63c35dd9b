"""Preorder codes of trees: validation, subtree boundaries and enumeration, all iterative.

An ordered tree is stored as its preorder degree sequence (its Lukasiewicz word) and a binary tree
as its extended preorder code (1 for a node, 0 for an empty subtree). Both are *arity codes*: each
entry says how many subtrees follow it, and the subtrees follow contiguously. Subtree boundaries
come from one right-to-left pass with a stack, so every operation is O(n) with no recursion.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence

from catalan._checks import is_integer
from catalan.orders._lexwords import lex_blocks

__all__ = [
    "binary_code_blocks",
    "check_lukasiewicz",
    "dyck_to_lukasiewicz",
    "lukasiewicz_blocks",
    "lukasiewicz_to_dyck",
    "subtree_ends",
    "tree_links",
]


def subtree_ends(code: Sequence[int], *, binary: bool = False) -> list[int]:
    """Return ``ends`` with ``code[i:ends[i]]`` the subtree rooted at entry ``i``.

    The arity of entry ``i`` is ``code[i]`` (degree codes) or ``2 * code[i]`` (binary codes).

    >>> subtree_ends((2, 1, 0, 0))
    [4, 3, 3, 4]
    >>> subtree_ends((1, 0, 1, 0, 0), binary=True)
    [5, 2, 5, 4, 5]
    """
    ends = [0] * len(code)
    stack: list[int] = []
    for i in range(len(code) - 1, -1, -1):
        arity = 2 * code[i] if binary else code[i]
        if arity:
            end = stack[-arity]
            del stack[-arity:]
        else:
            end = i + 1
        ends[i] = end
        stack.append(end)
    return ends


def tree_links(code: Sequence[int], *, binary: bool = False) -> tuple[list[int], list[int], list[int]]:
    """``(parent, slot, depth)`` of every node, nodes numbered in preorder (the root is 0).

    ``parent`` is -1 for the root; ``slot`` is the child's 0-based position among its siblings
    (for binary codes: 0 for a left child, 1 for a right one, and only the 1-entries are nodes).
    One pass with a stack, O(n).

    >>> tree_links((2, 1, 0, 0))
    ([-1, 0, 1, 0], [0, 0, 0, 1], [0, 1, 2, 1])
    >>> tree_links((1, 0, 1, 0, 0), binary=True)
    ([-1, 0], [0, 1], [0, 1])
    """
    parent: list[int] = []
    slot: list[int] = []
    depth: list[int] = []
    stack: list[list[int]] = []  # [node, subtrees still to come, next slot]
    for c in code:
        p = s = -1
        if stack:
            top = stack[-1]
            p, s = top[0], top[2]
            top[1] -= 1
            top[2] += 1
            if not top[1]:
                stack.pop()
        if binary and not c:
            continue  # an empty subtree: it used its parent's slot, it is not a node
        node = len(parent)
        parent.append(p)
        slot.append(max(s, 0))
        depth.append(depth[p] + 1 if p >= 0 else 0)
        arity = 2 * c if binary else c
        if arity:
            stack.append([node, arity, 0])
    return parent, slot, depth


def check_lukasiewicz(values: Iterable[object], error: type[ValueError], what: str) -> tuple[int, ...]:
    """Validate a Lukasiewicz word (preorder degree sequence) and return it as a tuple of ints.

    Raises ``error`` naming the first bad position: a non-integer or negative entry, an entry
    after the tree is complete, or a sequence that ends while nodes are still expected.
    """
    seq = tuple(values)
    if not seq:
        msg = f"{what} is empty; a tree has at least one node, e.g. (0,)"
        raise error(msg)
    pending = 1
    out = []
    for i, d in enumerate(seq):
        if not is_integer(d):
            msg = f"entry {i} of {what} is {d!r}; entries are non-negative integers"
            raise error(msg)
        d = int(d)  # type: ignore[call-overload]
        if d < 0:
            msg = f"entry {i} of {what} is {d}; entries are non-negative integers"
            raise error(msg)
        if pending == 0:
            msg = (f"{what} describes a complete tree after {i} entries; entry {i} ({d}) and the "
                   f"{len(seq) - i - 1} after it are extra")
            raise error(msg)
        pending += d - 1
        out.append(d)
    if pending:
        msg = (f"{what} ends with {pending} node(s) still expected: the degrees must sum to "
               f"{len(seq) - 1} (length minus one), they sum to {sum(out)}")
        raise error(msg)
    return tuple(out)


def _luka_moves(pending: int, remaining: int) -> Iterator[tuple[tuple[int], int]]:
    return (((d,), pending - 1 + d) for d in range(remaining - pending + 1))


def _luka_viable(pending: int, remaining: int) -> bool:
    return pending == 0 if remaining == 0 else 1 <= pending <= remaining


def lukasiewicz_blocks(n: int) -> Iterator[list[tuple[int, ...]]]:
    """All Lukasiewicz words of length ``n + 1`` (ordered trees with n edges), lexicographically,
    in blocks (see :func:`catalan.orders._lexwords.lex_blocks`).

    >>> [w for block in lukasiewicz_blocks(2) for w in block]
    [(1, 1, 0), (2, 0, 0)]
    """
    return lex_blocks(n + 1, 1, _luka_moves, _luka_viable)


def _bin_moves(pending: int, _remaining: int) -> tuple:
    return ((0,), pending - 1), ((1,), pending + 1)


def _bin_viable(pending: int, remaining: int) -> bool:
    if remaining == 0:
        return pending == 0
    return 1 <= pending <= remaining and (remaining - pending) % 2 == 0


def binary_code_blocks(n: int) -> Iterator[list[tuple[int, ...]]]:
    """All extended preorder codes of binary trees with n nodes (length 2n + 1), lexicographically,
    in blocks (see :func:`catalan.orders._lexwords.lex_blocks`).

    >>> [c for block in binary_code_blocks(2) for c in block]
    [(1, 0, 1, 0, 0), (1, 1, 0, 0, 0)]
    """
    return lex_blocks(2 * n + 1, 1, _bin_moves, _bin_viable)


def lukasiewicz_to_dyck(degrees: Sequence[int]) -> tuple[int, ...]:
    """Write ``d`` ones then a zero for each entry but the last: an order-preserving bijection.

    >>> lukasiewicz_to_dyck((2, 0, 1, 0))
    (1, 1, 0, 0, 1, 0)
    """
    out: list[int] = []
    for d in degrees[:-1]:
        out.extend((1,) * d)
        out.append(0)
    return tuple(out)


def dyck_to_lukasiewicz(steps: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`lukasiewicz_to_dyck`: count the ones before each zero, then append 0.

    >>> dyck_to_lukasiewicz((1, 1, 0, 0, 1, 0))
    (2, 0, 1, 0)
    """
    out: list[int] = []
    run = 0
    for s in steps:
        if s:
            run += 1
        else:
            out.append(run)
            run = 0
    out.append(0)
    return tuple(out)
