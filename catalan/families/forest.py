"""Ordered (plane) forests: sequences of ordered trees, n nodes in all."""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from catalan.errors import InvalidObject
from catalan.families._base import CatalanObject, batch_factory
from catalan.families._preorder import dyck_to_lukasiewicz, lukasiewicz_blocks, lukasiewicz_to_dyck
from catalan.families.ordered_tree import OrderedTree

__all__ = ["InvalidOrderedForest", "OrderedForest"]


class InvalidOrderedForest(InvalidObject):
    """Data that does not describe an ordered forest."""


class OrderedForest(CatalanObject):
    """A sequence of ordered trees; size n = its number of nodes (``C_n`` forests of each size).

    Parameters
    ----------
    trees : iterable of OrderedTree
        The trees, left to right; ``OrderedForest()`` is the empty forest (size 0).

    Raises
    ------
    InvalidOrderedForest
        If an entry is not an :class:`~catalan.OrderedTree` (its position is named), or the text
        is not a sequence of bracketed trees (the position is named).

    Notes
    -----
    Stored as the preorder degree sequence of the ordered tree that a new root above the trees
    makes (:meth:`to_tree`), n + 1 entries; that tuple is the code, so the canonical order is
    the one of :class:`~catalan.OrderedTree` (lexicographic on those degrees) and adding the root
    is an order isomorphism. Text form: the trees' bracket forms one after the other,
    ``"[[]][]"`` for a two-node tree followed by a single node, ``""`` for the empty forest.
    Every operation is O(n) and iterative.

    Reference: Stanley, *Enumerative Combinatorics* 2 (1999), exercise 6.19; Knuth, TAOCP vol.
    1, 2.3.2 (forests).

    Examples
    --------
    >>> f = OrderedForest([OrderedTree.parse("[[]]"), OrderedTree()])
    >>> str(f), f.size, [str(t) for t in f.trees]
    ('[[]][]', 3, ['[[]]', '[]'])
    >>> [str(g) for g in OrderedForest.iterate(3)]
    ['[[[]]]', '[[][]]', '[][[]]', '[[]][]', '[][][]']
    """

    __slots__ = ("_deg",)
    _code_slot = "_deg"
    family = "ordered_forest"
    Invalid = InvalidOrderedForest
    _deg: tuple[int, ...]

    def __init__(self, trees: Iterable[OrderedTree] = ()) -> None:
        items = tuple(trees)
        code = [len(items)]
        for i, tree in enumerate(items):
            if not isinstance(tree, OrderedTree):
                msg = f"tree {i} is {tree!r} of type {type(tree).__name__}, not an OrderedTree"
                raise InvalidOrderedForest(msg)
            code.extend(tree.preorder_degrees())
        object.__setattr__(self, "_deg", tuple(code))

    @classmethod
    def from_tree(cls, tree: OrderedTree) -> OrderedForest:
        """The forest of the subtrees of the root of ``tree`` (the inverse of :meth:`to_tree`). O(n).

        >>> str(OrderedForest.from_tree(OrderedTree.parse("[[[]][]]")))
        '[[]][]'
        """
        if not isinstance(tree, OrderedTree):
            msg = f"from_tree expects an OrderedTree, got {type(tree).__name__}: {tree!r}"
            raise TypeError(msg)
        return cls._from_trusted(tree.preorder_degrees())

    def to_tree(self) -> OrderedTree:
        """The ordered tree whose root has these trees as its subtrees (size n). O(n).

        >>> str(OrderedForest.parse("[[]][]").to_tree())
        '[[[]][]]'
        """
        return OrderedTree._from_trusted(self._deg)

    @property
    def trees(self) -> tuple[OrderedTree, ...]:
        """The trees, left to right (views, O(number of trees) after one O(n) pass)."""
        return self.to_tree().children

    def _code(self) -> tuple[int, ...]:
        return self._deg

    def _dyck_word(self) -> tuple[int, ...]:
        return lukasiewicz_to_dyck(self._deg)

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> OrderedForest:
        return cls._from_trusted(dyck_to_lukasiewicz(steps))

    @property
    def size(self) -> int:
        """The number of nodes."""
        return len(self._deg) - 1

    def __str__(self) -> str:
        return str(self.to_tree())[1:-1]

    def __repr__(self) -> str:
        return f"OrderedForest.parse({str(self)!r})"

    @classmethod
    def parse(cls, text: str) -> OrderedForest:
        """Build a forest from its text, the trees' bracket forms in a row, e.g. ``"[[]][]"``.

        >>> OrderedForest.parse("[[]]][")
        Traceback (most recent call last):
        ...
        catalan.families.forest.InvalidOrderedForest: unmatched ']' at position 4 of '[[]]]['
        """
        text = cls._check_text(text)
        degrees = [0]
        stack = [0]
        for i, ch in enumerate(text):
            if ch == "[":
                degrees[stack[-1]] += 1
                stack.append(len(degrees))
                degrees.append(0)
            elif ch == "]":
                if len(stack) == 1:
                    msg = f"unmatched ']' at position {i} of {text!r}"
                    raise InvalidOrderedForest(msg)
                stack.pop()
            else:
                msg = f"character {i} of {text!r} is {ch!r}; forests are written with [ and ]"
                raise InvalidOrderedForest(msg)
        if len(stack) > 1:
            msg = f"{len(stack) - 1} unclosed '[' at the end of {text!r}"
            raise InvalidOrderedForest(msg)
        return cls._from_trusted(tuple(degrees))

    @classmethod
    def iterate(cls, n: int) -> Iterator[OrderedForest]:
        """Yield every ordered forest with ``n`` nodes, lexicographically by the degrees of :meth:`to_tree`."""
        n = cls._check_n(n)
        return _BUILD(lukasiewicz_blocks(n))


_BUILD = batch_factory(OrderedForest, "_deg")
