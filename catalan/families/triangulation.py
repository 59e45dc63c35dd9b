"""Triangulations of a convex polygon, ordered through their dual binary trees."""

from __future__ import annotations

import re
from bisect import bisect_left
from collections.abc import Iterable, Iterator
from itertools import chain

from catalan._checks import MAX_TOKEN_DIGITS, check_size, is_integer, natural_token_value
from catalan.errors import InvalidObject
from catalan.families._base import CatalanObject, trusted_factory
from catalan.families._preorder import binary_code_blocks, subtree_ends
from catalan.families._tokens import parse_arcs
from catalan.families.binary_tree import BinaryTree

__all__ = ["InvalidTriangulation", "Triangulation"]

_set = object.__setattr__
_HEADER = re.compile(r"\s*([0-9]+)-gon\s*:(.*)\Z", re.DOTALL)


class InvalidTriangulation(InvalidObject):
    """Data that does not describe a triangulation of the convex (n + 2)-gon."""


class Triangulation(CatalanObject):
    """A triangulation of the convex polygon with vertices 0, 1, ..., n + 1 (size n: n triangles).

    Parameters
    ----------
    size : int
        n, so the polygon has n + 2 vertices numbered counter-clockwise.
    diagonals : iterable of pairs of int
        The n - 1 diagonals ``(i, j)`` with ``i < j``; polygon sides are not diagonals.

    Raises
    ------
    InvalidTriangulation
        Naming the offending diagonal: out of range, a side of the polygon, listed twice, with
        ``i >= j``, crossing another one (both are named), or the wrong number of diagonals.

    Notes
    -----
    The *dual binary tree*: its root is the triangle on the side (0, n + 1); the triangle
    ``(i, k, j)`` on a base ``(i, j)`` has as left subtree the triangulation of the polygon
    ``i..k`` and as right subtree that of ``k..j``. Canonical order: the order of the dual trees
    (:class:`~catalan.BinaryTree`'s). Validation is O(n log n): one sort and a stack.

    Text form: ``"<n+2>-gon: i-j i-j ..."`` with the diagonals sorted, e.g. ``"5-gon: 0-2 0-3"``.

    Examples
    --------
    >>> t = Triangulation(3, [(0, 2), (0, 3)])
    >>> str(t), t.size, t.triangles()
    ('5-gon: 0-2 0-3', 3, ((0, 3, 4), (0, 2, 3), (0, 1, 2)))
    >>> [str(u) for u in Triangulation.iterate(2)]
    ['4-gon: 1-3', '4-gon: 0-2']
    >>> Triangulation(3, [(0, 2), (1, 3)])
    Traceback (most recent call last):
    ...
    catalan.families.triangulation.InvalidTriangulation: the diagonals (0, 2) and (1, 3) cross
    """

    __slots__ = ("_n", "_tree", "diagonals")
    family = "triangulation"
    Invalid = InvalidTriangulation
    diagonals: frozenset[tuple[int, int]]
    _n: int
    _tree: tuple[int, ...]

    def __init__(self, size: int, diagonals: Iterable[tuple[int, int]] = ()) -> None:
        try:
            n = check_size(size, "size")
        except (TypeError, ValueError) as exc:
            raise InvalidTriangulation(str(exc)) from None
        last = n + 1
        seen: set[tuple[int, int]] = set()
        for item in diagonals:
            try:
                i, j = item
            except (TypeError, ValueError):
                msg = f"{item!r} is not a pair (i, j) of vertices"
                raise InvalidTriangulation(msg) from None
            if not (is_integer(i) and is_integer(j)):
                msg = f"the diagonal {item!r} must be a pair of integers"
                raise InvalidTriangulation(msg)
            pair = (int(i), int(j))
            if not 0 <= i < j <= last:
                msg = f"the diagonal {pair} must satisfy 0 <= i < j <= {last} for a {n + 2}-gon"
                raise InvalidTriangulation(msg)
            if j - i < 2 or (i, j) == (0, last):
                msg = f"{pair} is a side of the {n + 2}-gon, not a diagonal"
                raise InvalidTriangulation(msg)
            if pair in seen:
                msg = f"the diagonal {pair} is listed twice"
                raise InvalidTriangulation(msg)
            seen.add(pair)
        expected = max(n - 1, 0)
        if len(seen) != expected:
            msg = f"a triangulation of the {n + 2}-gon has {expected} diagonals, got {len(seen)}"
            raise InvalidTriangulation(msg)
        # Non-crossing: as intervals, chords must nest or be disjoint (sharing ends is fine).
        stack: list[tuple[int, int]] = []
        for i, j in sorted(seen, key=lambda p: (p[0], -p[1])):
            while stack and stack[-1][1] <= i:
                stack.pop()
            if stack and j > stack[-1][1]:
                msg = f"the diagonals {stack[-1]} and {(i, j)} cross"
                raise InvalidTriangulation(msg)
            stack.append((i, j))
        diag = frozenset(seen)
        _set(self, "_n", n)
        _set(self, "diagonals", diag)
        _set(self, "_tree", _dual_code(n, diag))

    def _code(self) -> tuple[int, ...]:
        return self._tree

    def _dyck_word(self) -> tuple[int, ...]:
        return self._tree[:-1]

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> Triangulation:
        return cls.from_dual_code((*steps, 0))

    @classmethod
    def _from_trusted(cls, code: tuple[int, ...]) -> Triangulation:
        """The triangulation of a dual tree code, without validation (internal)."""
        return cls.from_dual_code(code)

    def dual_code(self) -> tuple[int, ...]:
        """The extended preorder code of the dual binary tree (see the class notes)."""
        return self._tree

    @classmethod
    def from_dual_code(cls, code: tuple[int, ...]) -> Triangulation:
        """The triangulation whose dual binary tree has this extended preorder code (trusted).

        The code must be a valid extended preorder code (as :meth:`BinaryTree.code` returns);
        it is checked, O(n).

        Raises
        ------
        InvalidTriangulation
            If ``code`` is not the code of a binary tree.
        catalan.ArgumentTypeError
            If ``code`` is not a sequence.

        >>> Triangulation.from_dual_code((1, 1, 0, 0, 0))
        Triangulation(2, [(0, 2)])
        """
        try:  # validated: the code of the dual binary tree
            code = BinaryTree.from_code(code).code()
        except InvalidObject as exc:
            msg = f"not the dual code of a triangulation: {exc}"
            raise InvalidTriangulation(msg) from None
        ends = subtree_ends(code, binary=True)
        n = (len(code) - 1) // 2
        diagonals = []
        stack = [(0, n + 1)]
        pos = 0
        while stack:
            i, j = stack.pop()
            if code[pos] == 0:
                pos += 1
                continue
            left_size = (ends[pos + 1] - pos - 2) // 2
            k = i + left_size + 1
            if k - i >= 2:
                diagonals.append((i, k))
            if j - k >= 2:
                diagonals.append((k, j))
            pos += 1
            stack.append((k, j))
            stack.append((i, k))
        return _triangulation(n, frozenset(diagonals), code)

    @property
    def size(self) -> int:
        """n: the polygon has n + 2 vertices and the triangulation n triangles."""
        return self._n

    def triangles(self) -> tuple[tuple[int, int, int], ...]:
        """The n triangles ``(i, k, j)``, ``i < k < j``, in the preorder of the dual tree."""
        out = []
        stack = [(0, self._n + 1)]
        neighbours = _neighbours(self._n, self.diagonals)
        while stack:
            i, j = stack.pop()
            if j - i < 2:
                continue
            k = _apex(neighbours, i, j)
            out.append((i, k, j))
            stack.append((k, j))
            stack.append((i, k))
        return tuple(out)

    def __str__(self) -> str:
        body = " ".join(f"{i}-{j}" for i, j in sorted(self.diagonals))
        return f"{self._n + 2}-gon: {body}" if body else f"{self._n + 2}-gon:"

    def __repr__(self) -> str:
        return f"Triangulation({self._n}, {sorted(self.diagonals)!r})"

    @classmethod
    def parse(cls, text: str) -> Triangulation:
        """Build from ``"5-gon: 0-2 0-3"`` (diagonals separated by spaces and/or commas).

        >>> Triangulation.parse("5-gon: 0-2, 0-3").size
        3
        """
        text = cls._check_text(text)
        match = _HEADER.match(text)
        if match is None:
            msg = f"{text!r} does not start with '<vertices>-gon:', e.g. '5-gon: 0-2 0-3'"
            raise InvalidTriangulation(msg)
        vertices = natural_token_value(match.group(1))
        if vertices is None:
            msg = (f"the vertex count of {text!r} has more than {MAX_TOKEN_DIGITS} digits; no "
                   "triangulation that fits in memory has that many vertices")
            raise InvalidTriangulation(msg)
        if vertices < 2:
            msg = f"a polygon of a triangulation has at least 2 vertices, got {vertices} in {text!r}"
            raise InvalidTriangulation(msg)
        return cls(vertices - 2, parse_arcs(match.group(2), InvalidTriangulation, "diagonal", text))

    @classmethod
    def iterate(cls, n: int) -> Iterator[Triangulation]:
        """Yield every triangulation of the (n + 2)-gon, in the order of their dual trees."""
        n = cls._check_n(n)
        return map(cls.from_dual_code, chain.from_iterable(binary_code_blocks(n)))


_triangulation = trusted_factory(Triangulation, "_n", "diagonals", "_tree")


def _neighbours(n: int, diagonals: frozenset[tuple[int, int]]) -> list[list[int]]:
    """Sorted neighbour lists of each vertex (sides and diagonals)."""
    last = n + 1
    nbrs: list[list[int]] = [[] for _ in range(last + 1)]
    for v in range(last):
        nbrs[v].append(v + 1)
        nbrs[v + 1].append(v)
    if last >= 2:
        nbrs[0].append(last)
        nbrs[last].append(0)
    for i, j in diagonals:
        nbrs[i].append(j)
        nbrs[j].append(i)
    for lst in nbrs:
        lst.sort()
    return nbrs


def _apex(nbrs: list[list[int]], i: int, j: int) -> int:
    """The third vertex of the triangle on the chord (i, j) inside the polygon i..j."""
    lst = nbrs[i]
    return lst[bisect_left(lst, j) - 1]


def _dual_code(n: int, diagonals: frozenset[tuple[int, int]]) -> tuple[int, ...]:
    nbrs = _neighbours(n, diagonals)
    code = []
    stack = [(0, n + 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            code.append(0)
            continue
        code.append(1)
        k = _apex(nbrs, i, j)
        stack.append((k, j))
        stack.append((i, k))
    return tuple(code)
