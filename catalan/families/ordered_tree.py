"""Ordered (plane) rooted trees and their preorder degree sequences (Lukasiewicz words)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import TYPE_CHECKING

from catalan._checks import sequence_arg
from catalan.errors import InvalidObject
from catalan.families._base import CatalanObject, batch_factory, trusted_factory
from catalan.families._preorder import (
    check_lukasiewicz,
    dyck_to_lukasiewicz,
    lukasiewicz_blocks,
    lukasiewicz_to_dyck,
    subtree_ends,
    tree_links,
)
from catalan.families._tokens import parse_integers

if TYPE_CHECKING:
    import networkx as nx

__all__ = [
    "InvalidLukasiewiczWord",
    "InvalidOrderedTree",
    "LukasiewiczWord",
    "OrderedTree",
]

_set = object.__setattr__


class InvalidOrderedTree(InvalidObject):
    """Data that does not describe an ordered tree."""


class InvalidLukasiewiczWord(InvalidObject):
    """A sequence that is not a Lukasiewicz word."""


class OrderedTree(CatalanObject):
    """A rooted tree whose children are ordered (a plane tree); size n = its number of edges.

    Parameters
    ----------
    children : iterable of OrderedTree
        The subtrees of the root, left to right; ``OrderedTree()`` is the single node (size 0).

    Raises
    ------
    InvalidOrderedTree
        If a child is not an :class:`OrderedTree` (its position is named).

    Notes
    -----
    The tree is stored as its preorder degree sequence (:meth:`preorder_degrees`), a tuple of
    n + 1 integers; :attr:`children` are views into that tuple, created on demand in O(degree)
    time after one O(n) pass. Equality, hashing and comparisons cost O(n), without recursion.

    Canonical order: lexicographic on :meth:`preorder_degrees`. Text form: brackets, one pair
    per node, children inside their parent in order: the single node is ``[]`` and the root with
    two leaf children ``[[][]]``.

    Building a tree by nesting constructor calls costs O(size) per call; for large or deep trees
    use :meth:`from_preorder_degrees`, :meth:`parse` or :meth:`from_networkx`, which are O(n).

    Examples
    --------
    >>> t = OrderedTree([OrderedTree([OrderedTree()]), OrderedTree()])
    >>> str(t), t.preorder_degrees(), t.size
    ('[[[]][]]', (2, 1, 0, 0), 3)
    >>> t == OrderedTree.from_preorder_degrees([2, 1, 0, 0])
    True
    >>> [str(c) for c in t.children]
    ['[[]]', '[]']
    >>> [str(u) for u in OrderedTree.iterate(2)]
    ['[[[]]]', '[[][]]']
    """

    # A whole tree sets only ``_deg``; a subtree view also sets ``_span = (lo, hi)``, its range
    # in the shared tuple, and every tree may cache ``_ctx`` (the shared subtree ends).
    __slots__ = ("_ctx", "_deg", "_span")
    _code_slot = "_deg"  # a whole tree from its preorder degrees
    family = "ordered_tree"
    Invalid = InvalidOrderedTree
    _deg: tuple[int, ...]
    _span: tuple[int, int]
    _ctx: list

    def __init__(self, children: Iterable[OrderedTree] = ()) -> None:
        kids = sequence_arg(children, "the children of an OrderedTree")
        code = [len(kids)]
        for i, child in enumerate(kids):
            if not isinstance(child, OrderedTree):
                msg = f"child {i} is {child!r} of type {type(child).__name__}, not an OrderedTree"
                raise InvalidOrderedTree(msg)
            code.extend(child.preorder_degrees())
        degrees = tuple(code)
        _set(self, "_deg", degrees)

    @classmethod
    def from_preorder_degrees(cls, degrees: Iterable[int]) -> OrderedTree:
        """Build the tree whose nodes, in preorder, have the given numbers of children.

        O(n): the sequence is checked in one pass with a counter of expected nodes.

        Raises
        ------
        InvalidOrderedTree
            Naming the first position where the sequence cannot be a preorder degree sequence.

        >>> OrderedTree.from_preorder_degrees((1, 1, 0)).size
        2
        >>> OrderedTree.from_preorder_degrees((1, 0, 0))
        Traceback (most recent call last):
        ...
        catalan.families.ordered_tree.InvalidOrderedTree: the preorder degrees (1, 0, 0) describes a complete tree after 2 entries; entry 2 (0) and the 0 after it are extra
        """
        values = sequence_arg(degrees, "the degrees")
        code = check_lukasiewicz(values, InvalidOrderedTree, f"the preorder degrees {values!r}")
        return OrderedTree._from_trusted(code)

    def _code(self) -> tuple[int, ...]:
        return self.preorder_degrees()

    def _dyck_word(self) -> tuple[int, ...]:
        return lukasiewicz_to_dyck(self.preorder_degrees())

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> OrderedTree:
        return OrderedTree._from_trusted(dyck_to_lukasiewicz(steps))

    def preorder_degrees(self) -> tuple[int, ...]:
        """The number of children of each node in preorder: n + 1 entries summing to n, last 0."""
        try:
            lo, hi = self._span
        except AttributeError:
            return self._deg
        return self._deg[lo:hi]

    def _range(self) -> tuple[int, int]:
        try:
            return self._span
        except AttributeError:
            return 0, len(self._deg)

    @property
    def size(self) -> int:
        """The number of edges (one less than the number of nodes)."""
        lo, hi = self._range()
        return hi - lo - 1

    @property
    def num_nodes(self) -> int:
        """The number of nodes, ``size + 1``.

        >>> OrderedTree.parse("[[][[]]]").num_nodes, OrderedTree.parse("[[][[]]]").children[1].num_nodes
        (4, 2)
        """
        lo, hi = self._range()
        return hi - lo

    @property
    def degree(self) -> int:
        """The number of children of the root."""
        return self._deg[self._range()[0]]

    @property
    def children(self) -> tuple[OrderedTree, ...]:
        """The subtrees of the root, left to right (O(degree) after one O(n) pass per tree)."""
        ctx = getattr(self, "_ctx", None)
        if ctx is None:
            ctx = [subtree_ends(self._deg)]
            _set(self, "_ctx", ctx)
        ends = ctx[0]
        deg = self._deg
        out = []
        lo = self._range()[0]
        pos = lo + 1
        for _ in range(deg[lo]):
            end = ends[pos]
            out.append(_view(deg, (pos, end), ctx))
            pos = end
        return tuple(out)

    def __str__(self) -> str:
        out: list[str] = []
        stack: list[int] = []
        for d in self.preorder_degrees():
            out.append("[")
            if d:
                stack.append(d)
                continue
            out.append("]")
            while stack:
                stack[-1] -= 1
                if stack[-1]:
                    break
                stack.pop()
                out.append("]")
        return "".join(out)

    def __repr__(self) -> str:
        return f"OrderedTree.from_preorder_degrees({self.preorder_degrees()!r})"

    @classmethod
    def parse(cls, text: str) -> OrderedTree:
        """Build a tree from its bracket form, e.g. ``"[[][[]]]"``.

        >>> OrderedTree.parse("[[]][]")
        Traceback (most recent call last):
        ...
        catalan.families.ordered_tree.InvalidOrderedTree: text after the root closes at position 4 of '[[]][]'
        """
        text = cls._check_text(text)
        degrees: list[int] = []
        stack: list[int] = []
        for i, ch in enumerate(text):
            if ch == "[":
                if degrees and not stack:
                    msg = f"text after the root closes at position {i} of {text!r}"
                    raise InvalidOrderedTree(msg)
                if stack:
                    degrees[stack[-1]] += 1
                stack.append(len(degrees))
                degrees.append(0)
            elif ch == "]":
                if not stack:
                    msg = f"unmatched ']' at position {i} of {text!r}"
                    raise InvalidOrderedTree(msg)
                stack.pop()
            else:
                msg = f"character {i} of {text!r} is {ch!r}; ordered trees are written with [ and ]"
                raise InvalidOrderedTree(msg)
        if not degrees:
            msg = "empty text; the single-node tree is written '[]'"
            raise InvalidOrderedTree(msg)
        if stack:
            msg = f"{len(stack)} unclosed '[' at the end of {text!r}"
            raise InvalidOrderedTree(msg)
        code = tuple(degrees)
        return OrderedTree._from_trusted(code)

    @classmethod
    def iterate(cls, n: int) -> Iterator[OrderedTree]:
        """Yield every ordered tree with ``n`` edges, lexicographically by preorder degrees."""
        n = cls._check_n(n)
        return _BUILD_TREES(lukasiewicz_blocks(n))

    def to_networkx(self) -> nx.DiGraph:
        """Return a :class:`networkx.DiGraph` with nodes 0..n in preorder, edges parent -> child.

        Each edge has the attribute ``position``: the child's 0-based rank among its siblings.

        >>> g = OrderedTree.parse("[[][]]").to_networkx()
        >>> sorted(g.edges(data="position"))
        [(0, 1, 0), (0, 2, 1)]
        """
        import networkx as nx

        graph = nx.DiGraph()
        parent, position, _ = tree_links(self.preorder_degrees())
        graph.add_nodes_from(range(len(parent)))
        graph.add_edges_from((p, v, {"position": k})
                             for v, (p, k) in enumerate(zip(parent, position)) if p >= 0)
        return graph

    @classmethod
    def from_networkx(cls, graph: nx.DiGraph) -> OrderedTree:
        """Build the tree of a directed rooted tree (an arborescence), inverse of :meth:`to_networkx`.

        Children are ordered by the edge attribute ``position`` when every edge has it, otherwise
        in the graph's adjacency order.

        Raises
        ------
        InvalidOrderedTree
            If the graph is empty or is not an arborescence (one root, every other node with one
            parent, connected).
        """
        import networkx as nx

        if not isinstance(graph, nx.DiGraph):
            msg = f"from_networkx expects a networkx.DiGraph, got {type(graph).__name__}"
            raise InvalidOrderedTree(msg)
        if graph.number_of_nodes() == 0 or not nx.is_arborescence(graph):
            msg = (f"the graph with {graph.number_of_nodes()} nodes and {graph.number_of_edges()} "
                   "edges is not a rooted tree (an arborescence)")
            raise InvalidOrderedTree(msg)
        root = next(v for v, d in graph.in_degree() if d == 0)
        ordered = all("position" in data for _, _, data in graph.edges(data=True))
        degrees: list[int] = []
        stack = [root]
        while stack:
            node = stack.pop()
            kids = list(graph.successors(node))
            if ordered:
                kids.sort(key=lambda k: graph.edges[node, k]["position"])
            degrees.append(len(kids))
            stack.extend(reversed(kids))
        code = tuple(degrees)
        return OrderedTree._from_trusted(code)


_view = trusted_factory(OrderedTree, "_deg", "_span", "_ctx")




class LukasiewiczWord(CatalanObject):
    """A Lukasiewicz word: the preorder child counts of an ordered tree with n edges.

    Parameters
    ----------
    degrees : iterable of int
        n + 1 non-negative integers summing to n, every proper prefix sum of ``d_i - 1`` being
        non-negative (so the last entry is 0). This is the tuple ``t`` of Parque's lattice-path
        paper, with n + 1 nodes.

    Raises
    ------
    InvalidLukasiewiczWord
        Naming the first position that breaks the conditions.

    Notes
    -----
    Canonical order: lexicographic on :attr:`degrees`. Text form: the entries separated by
    commas, e.g. ``"2,0,1,0"``; :meth:`parse` also accepts spaces.

    Examples
    --------
    >>> w = LukasiewiczWord((2, 0, 1, 0))
    >>> w.size, str(w)
    (3, '2,0,1,0')
    >>> [str(u) for u in LukasiewiczWord.iterate(2)]
    ['1,1,0', '2,0,0']
    >>> LukasiewiczWord((0, 1))
    Traceback (most recent call last):
    ...
    catalan.families.ordered_tree.InvalidLukasiewiczWord: the word (0, 1) describes a complete tree after 1 entries; entry 1 (1) and the 0 after it are extra
    """

    __slots__ = ("degrees",)
    _code_slot = "degrees"
    family = "lukasiewicz_word"
    Invalid = InvalidLukasiewiczWord
    degrees: tuple[int, ...]

    def __init__(self, degrees: Iterable[int] = (0,)) -> None:
        values = sequence_arg(degrees, "the degrees")
        _set(self, "degrees", check_lukasiewicz(values, InvalidLukasiewiczWord, f"the word {values!r}"))

    def _code(self) -> tuple[int, ...]:
        return self.degrees

    def _dyck_word(self) -> tuple[int, ...]:
        return lukasiewicz_to_dyck(self.degrees)

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> LukasiewiczWord:
        return cls._from_trusted(dyck_to_lukasiewicz(steps))

    @property
    def size(self) -> int:
        """n: the sum of the entries, one less than the length."""
        return len(self.degrees) - 1

    def __str__(self) -> str:
        return ",".join(map(str, self.degrees))

    def __repr__(self) -> str:
        return f"LukasiewiczWord({self.degrees!r})"

    @classmethod
    def parse(cls, text: str) -> LukasiewiczWord:
        """Build a word from ``"2,0,1,0"`` (commas and/or spaces between entries).

        >>> LukasiewiczWord.parse("1 1 0")
        LukasiewiczWord((1, 1, 0))
        """
        return cls(parse_integers(cls._check_text(text), InvalidLukasiewiczWord, "non-negative"))

    @classmethod
    def iterate(cls, n: int) -> Iterator[LukasiewiczWord]:
        """Yield every Lukasiewicz word of size ``n`` in canonical (lexicographic) order."""
        n = cls._check_n(n)
        return _BUILD_WORDS(lukasiewicz_blocks(n))


_BUILD_TREES = batch_factory(OrderedTree, "_deg")
_BUILD_WORDS = batch_factory(LukasiewiczWord, "degrees")
