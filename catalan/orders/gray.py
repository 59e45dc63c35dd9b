"""Minimal-change (Gray-code) orders of the Catalan families.

``catalan.iterate(family, n, order="gray")`` lists every object of size ``n`` once, consecutive
objects differing by one small change. What "one change" means depends on the family:

=====================  ===========================================================================
family                 one step of the Gray order
=====================  ===========================================================================
``dyck_path``          a *prefix shift*: the step at some position ``k >= 1`` (0-based) moves to
                       position 1, steps 1..k-1 moving one place right; equivalently one or two
                       transpositions of an up and a down step (cool-lex order, Ruskey and
                       Williams 2008)
``parentheses``        the same prefix shift of the characters
``lattice_path``       the same prefix shift of the N/E steps
``binary_tree``        one rotation (left or right, at one node)
``triangulation``      one diagonal flip (a rotation of the dual binary tree)
any other family       the prefix-shift order of the family's Dyck-word encoding; we make no claim
                       that this is a small change of the object itself (for
                       ``ordered_tree`` / ``lukasiewicz_word`` a step either moves one unit from
                       some entry of the Lukasiewicz word to its first entry, or sets the first
                       entry to 1, shifts a block of entries right by one place and merges two
                       neighbours: not a local change of the tree)
=====================  ===========================================================================

The cool-lex generator is loopless (O(1) work per word besides building the output); the
rotation generator is constant amortized time. :func:`iter_dyck_gray` with ``reuse=True`` hands
out one mutable list, changed in place, for callers that only inspect each word.

References
----------
F. Ruskey and A. Williams, "Generating balanced parentheses and binary trees by prefix shifts",
CATS 2008, CRPIT 77, 107-115 (the loopless CoolCat algorithm).

J. M. Lucas, D. Roelants van Baronaigien and F. Ruskey, "On rotations and the generation of binary
trees", J. Algorithms 15 (1993) 343-366 (binary trees with one rotation between successive trees).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

from catalan.errors import CatalanError
from catalan.families import (
    BinaryTree,
    CatalanObject,
    DyckPath,
    LatticePath,
    Parentheses,
    Triangulation,
    family_class,
)
from catalan.limits import check_object_size

__all__ = ["ORDERS", "UnknownOrder", "iter_binary_tree_rotations", "iter_dyck_gray", "iterate_gray"]

#: The orders accepted by :func:`catalan.iterate`.
ORDERS = ("lex", "gray")


class UnknownOrder(CatalanError, ValueError):
    """An ``order`` name that is not one of :data:`ORDERS`."""


def check_order(order: object) -> str:
    """Return ``order`` if it is one of :data:`ORDERS`, else raise :class:`UnknownOrder`.

    >>> check_order("gray")
    'gray'
    >>> check_order("grey")
    Traceback (most recent call last):
    ...
    catalan.orders.gray.UnknownOrder: unknown order 'grey'; choose one of lex, gray
    """
    if order not in ORDERS:
        msg = f"unknown order {order!r}; choose one of {', '.join(ORDERS)}"
        raise UnknownOrder(msg)
    return order  # type: ignore[return-value]


def _coolcat(n: int, buf: Any, up: Any, down: Any, convert: Callable[[Any], Any] | None) -> Iterator:
    """CoolCat on ``buf`` (length 2n, letters ``up``/``down``); yield ``convert(buf)`` or ``buf``.

    ``map`` applies ``convert`` to each word while the generator waits at its ``yield``, so the
    loop is written once and pays no per-step test or identity call.
    """
    words = _coolcat_words(n, buf, up, down)
    return words if convert is None else map(convert, words)


def _coolcat_words(n: int, b: Any, up: Any, down: Any) -> Iterator:
    """Yield ``b`` after each step of CoolCat (the same object, changed in place).

    0-based transcription of Ruskey and Williams' loopless algorithm: ``x`` and ``y`` mark the
    positions the next prefix shift writes.
    """
    yield b
    if n == 0:
        return
    x = y = n - 1
    last = 2 * n - 2
    while x < last:
        b[x] = down
        b[y] = up
        x += 1
        y += 1
        if b[x] == down:
            if x == 2 * y - 1:
                x += 1
            else:
                b[x] = up
                b[1] = down
                x = 2
                y = 1
        yield b


def iter_dyck_gray(n: int, *, reuse: bool = False) -> Iterator[Any]:
    """Yield every Dyck word of size ``n`` (1 up, 0 down) in cool-lex order: one prefix shift per step.

    Each word is obtained from the previous one by moving the step at some position ``k >= 1``
    (0-based) to position 1; this is one or two transpositions. The first word is ``1^n 0^n``
    and the last ``1^(n-1) 0^(n-1) 1 0``, itself one prefix shift away from the first.

    Parameters
    ----------
    n : int
        The size.
    reuse : bool
        ``False``: yield a new tuple per word. ``True``: yield the *same* list every time,
        changed in place between words; the caller must copy it to keep a word. About twice as
        fast.

    Notes
    -----
    Loopless: O(1) work per word (plus O(n) for the tuple when ``reuse`` is false). Ruskey and
    Williams, CATS 2008.

    Examples
    --------
    >>> ["".join(map(str, w)) for w in iter_dyck_gray(3)]
    ['111000', '101100', '110100', '101010', '110010']
    >>> words = iter_dyck_gray(3, reuse=True)
    >>> first = next(words); second = next(words)
    >>> first is second
    True
    """
    n = check_object_size(n)
    buf = [1] * n + [0] * n
    return _coolcat(n, buf, 1, 0, None if reuse else tuple)


def iter_binary_tree_rotations(n: int) -> Iterator[tuple[int, ...]]:
    """Yield the extended preorder code of every binary tree with ``n`` nodes, one rotation per step.

    Nodes carry their in-order labels 1..n. The trees of nodes 1..m are obtained from those of
    nodes 1..m-1 by inserting node m on the right spine (it takes over the spine below it as
    its left subtree); moving m one place along the spine is one rotation at m. Node m sweeps
    its spine down and up alternately while the smaller tree advances, like the
    Steinhaus-Johnson-Trotter plain changes: after each change of the smaller tree, m sits at
    the top (the root of its subtree, the change happening in its left subtree) or at the
    bottom (the right child of node m - 1, which no rotation among smaller nodes moves), so the
    whole tree changes by exactly one rotation at every step. Lucas, Roelants van Baronaigien
    and Ruskey (1993) proved that such rotation Gray codes exist and gave a constant amortized
    time algorithm; this is the classical insertion construction, whose order may differ from
    theirs.

    Notes
    -----
    Constant amortized time for the tree changes (the scan for the node to move stops at node
    n in at least half of the steps, at n - 1 in half of the rest, ...), plus O(n) per code.

    Examples
    --------
    >>> [str(BinaryTree.from_code(c)) for c in iter_binary_tree_rotations(2)]
    ['[[.,.],.]', '[.,[.,.]]']
    """
    return _rotation_codes(check_object_size(n))  # checked now, not at the first next()


def _rotation_codes(n: int) -> Iterator[tuple[int, ...]]:
    """The generator behind :func:`iter_binary_tree_rotations`, for a checked ``n``."""
    left = [0] * (n + 1)
    right = [0] * (n + 1)
    parent = [0] * (n + 1)
    for m in range(2, n + 1):  # start: the left chain n -> n-1 -> ... -> 1, every node on top
        left[m] = m - 1
        parent[m - 1] = m
    root = n
    down = [True] * (n + 1)

    def code() -> tuple[int, ...]:
        out = []
        stack = [root]
        while stack:
            v = stack.pop()
            if v:
                out.append(1)
                stack.append(right[v])
                stack.append(left[v])
            else:
                out.append(0)
        return tuple(out)

    yield code()
    while True:
        m = n
        while m >= 2:
            if down[m]:
                q = left[m]
                if q:  # right rotation at m: q moves up, m becomes its right child
                    p = parent[m]
                    b = right[q]
                    left[m] = b
                    if b:
                        parent[b] = m
                    right[q] = m
                    parent[m] = q
                    parent[q] = p
                    if p == 0:
                        root = q
                    elif left[p] == m:
                        left[p] = q
                    else:
                        right[p] = q
                    break
            else:
                p = parent[m]
                if p and p < m:  # left rotation at p: m (p's right child) moves up
                    b = left[m]
                    right[p] = b
                    if b:
                        parent[b] = p
                    left[m] = p
                    g = parent[p]
                    parent[p] = m
                    parent[m] = g
                    if g == 0:
                        root = m
                    elif left[g] == p:
                        left[g] = m
                    else:
                        right[g] = m
                    break
            down[m] = not down[m]
            m -= 1
        else:
            return
        yield code()


def iterate_gray(family: str | type[CatalanObject], n: int) -> Iterator[CatalanObject]:
    """Yield every object of size ``n`` of ``family`` in its Gray order (see the module table).

    This is ``catalan.iterate(family, n, order="gray")``.

    >>> [str(t) for t in iterate_gray("triangulation", 2)]
    ['4-gon: 0-2', '4-gon: 1-3']
    >>> [str(p) for p in iterate_gray("parentheses", 2)]
    ['(())', '()()']
    """
    cls = family_class(family)
    n = check_object_size(n)
    if cls is DyckPath:
        make = DyckPath._from_trusted
        return _coolcat(n, [1] * n + [0] * n, 1, 0, lambda b: make(tuple(b)))
    if cls is Parentheses or cls is LatticePath:
        up, down = (b"(", b")") if cls is Parentheses else (b"N", b"E")
        make = cls._from_trusted
        buf = bytearray(up * n + down * n)
        return _coolcat(n, buf, up[0], down[0], lambda b: make(b.decode("ascii")))
    if cls is BinaryTree:
        return map(BinaryTree._from_trusted, iter_binary_tree_rotations(n))
    if cls is Triangulation:
        return map(Triangulation.from_dual_code, iter_binary_tree_rotations(n))
    return map(cls._from_dyck_word, _coolcat(n, [1] * n + [0] * n, 1, 0, tuple))
