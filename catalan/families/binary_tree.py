"""Binary trees: every node has an optional left and an optional right child."""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING

from catalan._checks import is_integer, sequence_arg
from catalan.errors import InvalidObject
from catalan.families._base import CatalanObject, batch_factory, trusted_factory
from catalan.families._preorder import binary_code_blocks, subtree_ends, tree_links

if TYPE_CHECKING:
    import networkx as nx

__all__ = ["BinaryTree", "InvalidBinaryTree"]

_set = object.__setattr__


class InvalidBinaryTree(InvalidObject):
    """Data that does not describe a binary tree."""


class BinaryTree(CatalanObject):
    """A binary tree with n nodes; ``BinaryTree.empty()`` is the tree of size 0.

    Parameters
    ----------
    left, right : BinaryTree or None
        The subtrees of a new root node; ``None`` (or the empty tree) for a missing child.

    Raises
    ------
    InvalidBinaryTree
        If a child is neither ``None`` nor a :class:`BinaryTree`.

    Notes
    -----
    The tree is stored as its extended preorder code: 1 for a node, 0 for an empty subtree,
    2n + 1 entries (:meth:`code`). :attr:`left` and :attr:`right` are views created on demand.
    Equality, hashing and comparisons cost O(n) without recursion.

    Canonical order: lexicographic on the extended preorder code, which is the order of the
    ``1L0R`` Dyck words of the trees. Text form: ``.`` for the empty tree, ``[L,R]`` for a node,
    e.g. ``[[.,.],.]`` (spaces are allowed by :meth:`parse`).

    Building a tree by nesting constructor calls costs O(size) per call; for large trees use
    :meth:`parse` or :meth:`from_networkx`, which are O(n).

    Examples
    --------
    >>> t = BinaryTree(BinaryTree(), None)
    >>> str(t), t.size, t.left.size, t.right
    ('[[.,.],.]', 2, 1, None)
    >>> [str(u) for u in BinaryTree.iterate(2)]
    ['[.,[.,.]]', '[[.,.],.]']
    >>> BinaryTree.parse("[.,.")
    Traceback (most recent call last):
    ...
    catalan.families.binary_tree.InvalidBinaryTree: '[.,.' ends early: expected ']'
    """

    __slots__ = ("_bits", "_ctx", "_hi", "_lo")
    family = "binary_tree"
    Invalid = InvalidBinaryTree
    _bits: tuple[int, ...]
    _lo: int
    _hi: int
    _ctx: list | None

    def __init__(self, left: BinaryTree | None = None, right: BinaryTree | None = None) -> None:
        code = [1]
        for side, child in (("left", left), ("right", right)):
            if child is None:
                code.append(0)
            elif isinstance(child, BinaryTree):
                code.extend(child.code())
            else:
                msg = f"the {side} child is {child!r} of type {type(child).__name__}; expected a BinaryTree or None"
                raise InvalidBinaryTree(msg)
        bits = tuple(code)
        _set(self, "_bits", bits)
        _set(self, "_lo", 0)
        _set(self, "_hi", len(bits))
        _set(self, "_ctx", None)

    @classmethod
    def empty(cls) -> BinaryTree:
        """The binary tree with no node (size 0)."""
        return _EMPTY

    def code(self) -> tuple[int, ...]:
        """The extended preorder code: 1 per node, 0 per empty subtree (2n + 1 entries).

        >>> BinaryTree.parse("[.,[.,.]]").code()
        (1, 0, 1, 0, 0)
        """
        if self._lo == 0 and self._hi == len(self._bits):
            return self._bits
        return self._bits[self._lo : self._hi]

    _code = code

    @classmethod
    def _from_trusted(cls, code: tuple[int, ...]) -> BinaryTree:
        """A whole tree from its extended preorder code, without validation (internal)."""
        return _binary(code, 0, len(code), None)

    def _dyck_word(self) -> tuple[int, ...]:
        return self.code()[:-1]

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> BinaryTree:
        return BinaryTree._from_trusted((*steps, 0))

    @classmethod
    def from_code(cls, code: tuple[int, ...] | list[int]) -> BinaryTree:
        """Build a tree from its extended preorder code (validated, O(n)).

        >>> BinaryTree.from_code((1, 1, 0, 0, 0)) == BinaryTree(BinaryTree())
        True
        """
        values = sequence_arg(code, "the code of a BinaryTree")
        pending = 1
        for i, b in enumerate(values):
            if not is_integer(b) or b not in (0, 1):
                msg = f"entry {i} of the code {values!r} is {b!r}; entries are 1 (node) or 0 (empty)"
                raise InvalidBinaryTree(msg)
            if pending == 0:
                msg = f"the code {values!r} is complete after {i} entries; the rest is extra"
                raise InvalidBinaryTree(msg)
            pending += 1 if b else -1
        if pending or not values:
            msg = f"the code {values!r} ends with {max(pending, 1)} empty subtree(s) missing"
            raise InvalidBinaryTree(msg)
        bits = tuple(int(b) for b in values)
        return BinaryTree._from_trusted(bits)

    @property
    def size(self) -> int:
        """The number of nodes."""
        return (self._hi - self._lo - 1) // 2

    @property
    def is_empty(self) -> bool:
        """Whether this is the tree with no node."""
        return self._bits[self._lo] == 0

    def _ends(self) -> list[int]:
        ctx = self._ctx
        if ctx is None:
            ctx = [subtree_ends(self._bits, binary=True)]
            _set(self, "_ctx", ctx)
        return ctx[0]

    @property
    def left(self) -> BinaryTree | None:
        """The left subtree, or ``None`` when it is empty (or this tree is empty)."""
        pos = self._lo + 1
        if self._bits[self._lo] == 0 or self._bits[pos] == 0:
            return None
        return _binary(self._bits, pos, self._ends()[pos], self._ctx)

    @property
    def right(self) -> BinaryTree | None:
        """The right subtree, or ``None`` when it is empty (or this tree is empty)."""
        if self._bits[self._lo] == 0:
            return None
        ends = self._ends()
        pos = ends[self._lo + 1]
        if self._bits[pos] == 0:
            return None
        return _binary(self._bits, pos, ends[pos], self._ctx)

    def __str__(self) -> str:
        out: list[str] = []
        stack: list[int] = []  # subtrees still to be written under each open node
        for b in self.code():
            if b:
                out.append("[")
                stack.append(2)
                continue
            out.append(".")
            while stack:
                stack[-1] -= 1
                if stack[-1]:
                    out.append(",")
                    break
                stack.pop()
                out.append("]")
        return "".join(out)

    def __repr__(self) -> str:
        return f"BinaryTree.parse({str(self)!r})"

    @classmethod
    def parse(cls, text: str) -> BinaryTree:
        """Build a tree from its text form ``.`` / ``[L,R]``; whitespace is ignored."""
        text = cls._check_text(text)
        expect = ["tree"]
        bits: list[int] = []
        for i, ch in enumerate(text):
            if ch.isspace():
                continue
            if not expect:
                msg = f"text after the tree ends, at position {i} of {text!r}: {ch!r}"
                raise InvalidBinaryTree(msg)
            wanted = expect.pop()
            if wanted == "tree":
                if ch == ".":
                    bits.append(0)
                elif ch == "[":
                    bits.append(1)
                    expect.extend(("]", "tree", ",", "tree"))
                else:
                    msg = f"character {i} of {text!r} is {ch!r}; expected a subtree ('.' or '[')"
                    raise InvalidBinaryTree(msg)
            elif ch != wanted:
                msg = f"character {i} of {text!r} is {ch!r}; expected {wanted!r}"
                raise InvalidBinaryTree(msg)
        if expect:
            wanted = "a subtree" if expect[-1] == "tree" else repr(expect[-1])
            msg = f"{text!r} ends early: expected {wanted}"
            raise InvalidBinaryTree(msg)
        code = tuple(bits)
        return BinaryTree._from_trusted(code)

    @classmethod
    def iterate(cls, n: int) -> Iterator[BinaryTree]:
        """Yield every binary tree with ``n`` nodes, lexicographically by extended preorder code."""
        n = cls._check_n(n)
        return _BUILD(binary_code_blocks(n))

    def to_networkx(self) -> nx.DiGraph:
        """Return a :class:`networkx.DiGraph`: nodes 0..n-1 in preorder, edges parent -> child.

        Each edge has the attribute ``side``, ``"left"`` or ``"right"``.

        >>> g = BinaryTree.parse("[[.,.],[.,.]]").to_networkx()
        >>> sorted(g.edges(data="side"))
        [(0, 1, 'left'), (0, 2, 'right')]
        """
        import networkx as nx

        graph = nx.DiGraph()
        parent, side, _ = tree_links(self.code(), binary=True)
        graph.add_nodes_from(range(len(parent)))
        graph.add_edges_from((p, v, {"side": "right" if s else "left"})
                             for v, (p, s) in enumerate(zip(parent, side)) if p >= 0)
        return graph

    @classmethod
    def from_networkx(cls, graph: nx.DiGraph) -> BinaryTree:
        """Build the tree of an arborescence whose edges carry ``side`` = ``"left"``/``"right"``.

        The empty graph gives the empty tree. Inverse of :meth:`to_networkx`.

        Raises
        ------
        InvalidBinaryTree
            If the graph is not an arborescence, an edge lacks a valid ``side``, or a node has
            two children on the same side.
        """
        import networkx as nx

        if not isinstance(graph, nx.DiGraph):
            msg = f"from_networkx expects a networkx.DiGraph, got {type(graph).__name__}"
            raise InvalidBinaryTree(msg)
        if graph.number_of_nodes() == 0:
            return _EMPTY
        if not nx.is_arborescence(graph):
            msg = (f"the graph with {graph.number_of_nodes()} nodes and {graph.number_of_edges()} "
                   "edges is not a rooted tree (an arborescence)")
            raise InvalidBinaryTree(msg)
        kids: dict[object, dict[str, object]] = {}
        for u, v, side in graph.edges(data="side"):
            if side not in ("left", "right"):
                msg = f"edge {u!r} -> {v!r} has side {side!r}; expected 'left' or 'right'"
                raise InvalidBinaryTree(msg)
            slot = kids.setdefault(u, {})
            if side in slot:
                msg = f"node {u!r} has two {side} children: {slot[side]!r} and {v!r}"
                raise InvalidBinaryTree(msg)
            slot[side] = v
        root = next(v for v, d in graph.in_degree() if d == 0)
        bits: list[int] = []
        stack: list[object] = [root]
        while stack:
            node = stack.pop()
            if node is None:
                bits.append(0)
                continue
            bits.append(1)
            slot = kids.get(node, {})
            stack.append(slot.get("right"))
            stack.append(slot.get("left"))
        code = tuple(bits)
        return BinaryTree._from_trusted(code)


_binary = trusted_factory(BinaryTree, "_bits", "_lo", "_hi", "_ctx")
_EMPTY = _binary((0,), 0, 1, None)


_BUILD = batch_factory(BinaryTree, "_bits", _lo=0, _hi=len, _ctx=None)
