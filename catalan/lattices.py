"""The Tamari, Stanley and Kreweras lattices: order, meet, join, covers and Hasse diagrams.

Each lattice is an order on the objects of size n of one family, registered in
:data:`LATTICES` as a :class:`Lattice` (its ``leq``, ``meet``, ``join`` and ``covers`` work on
objects of any size, without building the lattice); :func:`lattice` builds the Hasse diagram as
a :class:`networkx.DiGraph` (an edge ``x -> y`` when y covers x) and :func:`count_intervals`
counts its intervals.

* **Tamari** (binary trees): ``s <= t`` when t is reached from s by right rotations
  ``((A x B) y C) -> (A x (B y C))``; the least tree is the left comb. By Huang and Tamari, with
  the nodes numbered in in-order, ``s <= t`` exactly when every node's right subtree in s has at
  most as many nodes as in t, and the meet is the tree of the componentwise minimum of these
  sizes; the join is the mirror image of the meet of the mirror images.
* **Stanley** (Dyck paths): ``p <= q`` when p lies weakly below q at every step; the meet and
  the join are the pointwise minimum and maximum of the heights; a cover turns a valley ``DU``
  into a peak ``UD``.
* **Kreweras** (noncrossing partitions): refinement; the meet is the partition into the
  non-empty intersections of blocks; the join is ``K^(-1)(K(a) meet K(b))`` for the Kreweras
  complement K (which reverses the order); a cover merges two blocks.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from itertools import combinations, pairwise
from typing import TYPE_CHECKING, Any

from catalan._checks import check_size, expects
from catalan.bijections.self_maps import (
    binary_tree_mirror,
    kreweras_complement,
    kreweras_complement_inverse,
)
from catalan.display.layout import binary_tree_layout
from catalan.errors import ArgumentTypeError, CatalanError, InvalidArgument, TooLarge
from catalan.families import BinaryTree, CatalanObject, DyckPath, NoncrossingPartition, family_class
from catalan.families._preorder import tree_links
from catalan.families.noncrossing import partition_blocks_to_dyck
from catalan.limits import check_fits
from catalan.plugins import Registry

if TYPE_CHECKING:
    import networkx as nx

__all__ = [
    "LATTICES",
    "LATTICE_MAX_SIZE",
    "Lattice",
    "LatticeTooLarge",
    "SizeMismatch",
    "UnknownLattice",
    "count_intervals",
    "hasse_diagram_class",
    "kreweras_join",
    "kreweras_lattice",
    "kreweras_leq",
    "kreweras_meet",
    "lattice",
    "register_lattice",
    "stanley_join",
    "stanley_lattice",
    "stanley_leq",
    "stanley_meet",
    "tamari_join",
    "tamari_lattice",
    "tamari_leq",
    "tamari_meet",
    "tamari_right_sizes",
    "unregister_lattice",
]

#: The largest n for which :func:`lattice` builds a Hasse diagram (C_11 = 58786 nodes).
LATTICE_MAX_SIZE = 11


class UnknownLattice(CatalanError, ValueError):
    """A lattice name that is not registered in :data:`LATTICES`."""


class LatticeTooLarge(TooLarge):
    """A Hasse diagram larger than :data:`LATTICE_MAX_SIZE` allows."""


class SizeMismatch(CatalanError, ValueError):
    """Two objects of different sizes given to a lattice's comparison, meet or join."""


def _same_size(a: CatalanObject, b: CatalanObject, cls: type, what: str) -> int:
    for x in (a, b):
        if type(x) is not cls:
            msg = f"{what} takes two {cls.__name__} objects, got {type(x).__name__}: {x!r}"
            raise ArgumentTypeError(msg)
    if a.size != b.size:
        msg = f"{what} compares objects of one size; got sizes {a.size} and {b.size}"
        raise SizeMismatch(msg)
    return a.size


# -- Tamari: binary trees by right rotations -----------------------------------------------------
def _inorder_children(tree: BinaryTree) -> tuple[list[int], list[int]]:
    """``left, right``: the children of each node (-1 for none), nodes numbered in in-order."""
    parent, side, _ = tree_links(tree.code(), binary=True)
    label = [int(x) for x in binary_tree_layout(tree)[0]]  # preorder id -> in-order number
    left = [-1] * len(parent)
    right = [-1] * len(parent)
    for v in range(1, len(parent)):
        (right if side[v] else left)[label[parent[v]]] = label[v]
    return left, right


@expects(BinaryTree)
def tamari_right_sizes(tree: BinaryTree) -> tuple[int, ...]:
    """The number of nodes in the right subtree of each node, nodes in in-order (Huang-Tamari).

    These vectors order the Tamari lattice componentwise. O(n).

    Reference: S. Huang and D. Tamari, "Problems of associativity: a simple proof for the
    lattice property of systems ordered by a semi-associative law", J. Combin. Theory A 13
    (1972).

    >>> tamari_right_sizes(BinaryTree.parse("[[.,.],[.,.]]"))
    (0, 1, 0)
    """
    code = tree.code()  # preorder: 1 for a node, then its left and its right subtree; 0 empty
    left_size: list[int] = []  # of each node, in preorder
    right_size: list[int] = []
    sizes: list[int] = []  # read backwards, a node's left subtree is on top of its right one
    for c in reversed(code):
        if c:
            lsize = sizes.pop()
            rsize = sizes.pop()
            left_size.append(lsize)
            right_size.append(rsize)
            sizes.append(lsize + rsize + 1)
        else:
            sizes.append(0)
    left_size.reverse()
    right_size.reverse()
    out = [0] * len(left_size)
    starts = [0]  # the in-order number of the first node of each subtree still to be read
    k = 0  # the preorder number of the next node
    for c in code:
        start = starts.pop()
        if c:
            here = start + left_size[k]  # this node's in-order number
            out[here] = right_size[k]
            starts.append(here + 1)  # its right subtree, read after
            starts.append(start)  # its left subtree, read next
            k += 1
    return tuple(out)


def _tree_from_right_sizes(sizes: tuple[int, ...] | list[int]) -> BinaryTree:
    """The binary tree whose in-order right-subtree sizes are ``sizes`` (trusted). O(n).

    Node i's subtree ends at ``i + sizes[i]``, so the tree is the Cartesian tree of the keys
    ``(i + sizes[i], -i)`` (maximum at the root), built with one stack.
    """
    m = len(sizes)
    left = [-1] * m
    right = [-1] * m
    stack: list[int] = []
    for i in range(m):
        end = i + sizes[i]
        last = -1
        while stack and stack[-1] + sizes[stack[-1]] < end:
            last = stack.pop()
        left[i] = last
        if stack:
            right[stack[-1]] = i
        stack.append(i)
    code: list[int] = []
    todo = [stack[0]] if stack else [-1]
    while todo:
        v = todo.pop()
        if v < 0:
            code.append(0)
            continue
        code.append(1)
        todo.append(right[v])
        todo.append(left[v])
    return BinaryTree._from_trusted(tuple(code))


@expects(BinaryTree, BinaryTree)
def tamari_leq(s: BinaryTree, t: BinaryTree) -> bool:
    """Whether ``s <= t`` in the Tamari lattice (t is reached from s by right rotations). O(n).

    >>> tamari_leq(BinaryTree.parse("[[.,.],.]"), BinaryTree.parse("[.,[.,.]]"))
    True
    """
    _same_size(s, t, BinaryTree, "tamari_leq")
    return all(a <= b for a, b in zip(tamari_right_sizes(s), tamari_right_sizes(t)))


@expects(BinaryTree, BinaryTree)
def tamari_meet(s: BinaryTree, t: BinaryTree) -> BinaryTree:
    """The greatest tree below both in the Tamari lattice: componentwise minimum of the
    in-order right-subtree sizes (Huang and Tamari 1972). O(n).

    See Also
    --------
    tamari_join : the least tree above both.

    Examples
    --------
    >>> str(tamari_meet(BinaryTree.parse("[.,[[.,.],.]]"), BinaryTree.parse("[[.,.],[.,.]]")))
    '[[[.,.],.],.]'
    """
    _same_size(s, t, BinaryTree, "tamari_meet")
    return _tree_from_right_sizes([min(a, b) for a, b in zip(tamari_right_sizes(s),
                                                              tamari_right_sizes(t))])


@expects(BinaryTree, BinaryTree)
def tamari_join(s: BinaryTree, t: BinaryTree) -> BinaryTree:
    """The least tree above both in the Tamari lattice: the mirror of the meet of the mirrors
    (the mirror image reverses the order). O(n).

    >>> str(tamari_join(BinaryTree.parse("[[.,.],[.,.]]"), BinaryTree.parse("[[.,[.,.]],.]")))
    '[.,[.,[.,.]]]'
    """
    _same_size(s, t, BinaryTree, "tamari_join")
    return binary_tree_mirror(tamari_meet(binary_tree_mirror(s), binary_tree_mirror(t)))


def _tamari_covers(tree: BinaryTree) -> list[BinaryTree]:
    """The trees one right rotation above: for each node y with a left child x, x's right
    subtree grows by y and y's right subtree. O(n) per cover."""
    left, _ = _inorder_children(tree)
    sizes = tamari_right_sizes(tree)
    out = []
    for y, x in enumerate(left):
        if x >= 0:
            new = list(sizes)
            new[x] += 1 + sizes[y]
            out.append(_tree_from_right_sizes(new))
    return out


# -- Stanley: Dyck paths by heights --------------------------------------------------------------
def _steps_of_heights(heights: list[int]) -> DyckPath:
    return DyckPath._from_trusted(tuple(int(b > a) for a, b in pairwise(heights)))


@expects(DyckPath, DyckPath)
def stanley_leq(p: DyckPath, q: DyckPath) -> bool:
    """Whether p lies weakly below q at every step (the Stanley lattice). O(n).

    >>> stanley_leq(DyckPath.parse("101010"), DyckPath.parse("110100"))
    True
    """
    _same_size(p, q, DyckPath, "stanley_leq")
    return all(a <= b for a, b in zip(p.heights(), q.heights()))


@expects(DyckPath, DyckPath)
def stanley_meet(p: DyckPath, q: DyckPath) -> DyckPath:
    """The pointwise minimum of the two paths' heights (a Dyck path). O(n).

    Reference: R. P. Stanley, "The Fibonacci lattice", Fibonacci Quart. 13 (1975); Bernardi
    and Bonichon, "Intervals in Catalan lattices and realizers of triangulations", J. Combin.
    Theory A 116 (2009).

    See Also
    --------
    stanley_join : the pointwise maximum.

    Examples
    --------
    >>> str(stanley_meet(DyckPath.parse("110010"), DyckPath.parse("101100")))
    '101010'
    """
    _same_size(p, q, DyckPath, "stanley_meet")
    return _steps_of_heights([min(a, b) for a, b in zip(p.heights(), q.heights())])


@expects(DyckPath, DyckPath)
def stanley_join(p: DyckPath, q: DyckPath) -> DyckPath:
    """The pointwise maximum of the two paths' heights (a Dyck path). O(n).

    >>> str(stanley_join(DyckPath.parse("110010"), DyckPath.parse("101100")))
    '110100'
    """
    _same_size(p, q, DyckPath, "stanley_join")
    return _steps_of_heights([max(a, b) for a, b in zip(p.heights(), q.heights())])


def _stanley_covers(path: DyckPath) -> list[DyckPath]:
    steps = path.steps
    return [DyckPath._from_trusted((*steps[:i], 1, 0, *steps[i + 2:]))
            for i in range(len(steps) - 1) if not steps[i] and steps[i + 1]]


# -- Kreweras: noncrossing partitions by refinement ----------------------------------------------
def _owner(p: NoncrossingPartition) -> list[int]:
    owner = [0] * (p.size + 1)
    for k, block in enumerate(p.blocks):
        for x in block:
            owner[x] = k
    return owner


@expects(NoncrossingPartition, NoncrossingPartition)
def kreweras_leq(a: NoncrossingPartition, b: NoncrossingPartition) -> bool:
    """Whether every block of ``a`` lies inside a block of ``b`` (refinement). O(n).

    >>> kreweras_leq(NoncrossingPartition.parse("{1},{2,3}"), NoncrossingPartition.parse("{1,2,3}"))
    True
    """
    _same_size(a, b, NoncrossingPartition, "kreweras_leq")
    owner = _owner(b)
    return all(owner[x] == owner[block[0]] for block in a.blocks for x in block)


@expects(NoncrossingPartition, NoncrossingPartition)
def kreweras_meet(a: NoncrossingPartition, b: NoncrossingPartition) -> NoncrossingPartition:
    """The non-empty intersections of a block of ``a`` with a block of ``b`` (noncrossing, as
    in the lattice of all set partitions). O(n log n).

    Reference: G. Kreweras, "Sur les partitions non croisees d'un cycle", Discrete Math. 1
    (1972).

    See Also
    --------
    kreweras_join : the least partition above both.

    Examples
    --------
    >>> str(kreweras_meet(NoncrossingPartition.parse("{1,2},{3}"), NoncrossingPartition.parse("{1},{2,3}")))
    '{1},{2},{3}'
    """
    _same_size(a, b, NoncrossingPartition, "kreweras_meet")
    owner_a, owner_b = _owner(a), _owner(b)
    parts: dict[tuple[int, int], list[int]] = {}
    for x in range(1, a.size + 1):
        parts.setdefault((owner_a[x], owner_b[x]), []).append(x)
    # No validation: the intersections of two noncrossing partitions are noncrossing (two
    # crossing intersections would make the blocks containing them cross), and each part is
    # increasing, in the order of its least element.
    return NoncrossingPartition._from_trusted(partition_blocks_to_dyck(list(parts.values())))


@expects(NoncrossingPartition, NoncrossingPartition)
def kreweras_join(a: NoncrossingPartition, b: NoncrossingPartition) -> NoncrossingPartition:
    """The least noncrossing partition coarser than both: ``K^(-1)(K(a) meet K(b))``, since the
    Kreweras complement K reverses refinement. O(n log n).

    >>> str(kreweras_join(NoncrossingPartition.parse("{1,3},{2},{4}"), NoncrossingPartition.parse("{1},{2,4},{3}")))
    '{1,2,3,4}'
    """
    _same_size(a, b, NoncrossingPartition, "kreweras_join")
    return kreweras_complement_inverse(kreweras_meet(kreweras_complement(a), kreweras_complement(b)))


def _kreweras_covers(p: NoncrossingPartition) -> list[NoncrossingPartition]:
    """Merge two blocks whenever the result is noncrossing. O(b^2 n log n) for b blocks."""
    out = []
    blocks = p.blocks
    for i, j in combinations(range(len(blocks)), 2):
        merged = [*blocks[:i], blocks[i] + blocks[j], *blocks[i + 1:j], *blocks[j + 1:]]
        try:
            out.append(NoncrossingPartition(merged))
        except ValueError:  # the merged block crosses another one
            continue
    return out


# -- the registry and the Hasse diagrams ---------------------------------------------------------
@dataclass(frozen=True, slots=True)
class Lattice:
    """A lattice order on the objects of each size of one family.

    Attributes
    ----------
    name, family : str
        The lattice's name (a key of :data:`LATTICES`) and the family it orders.
    leq, meet, join : callable
        ``leq(x, y)``, ``meet(x, y)``, ``join(x, y)`` on two objects of the same size.
    covers : callable
        ``covers(x)``: the list of the objects that cover x (one step up).
    reference : str
        Where the lattice is described.
    """

    name: str
    family: str
    leq: Callable[[Any, Any], bool]
    meet: Callable[[Any, Any], Any]
    join: Callable[[Any, Any], Any]
    covers: Callable[[Any], list]
    reference: str = ""



#: Read-only mapping from each lattice name to its :class:`Lattice`, in registration order.
LATTICES: Registry[Lattice] = Registry("lattice", unknown=UnknownLattice)
_LATTICES = LATTICES.entries  # the live table


def register_lattice(spec: Lattice) -> Lattice:
    """Add a lattice to :data:`LATTICES` (its tests and :func:`lattice` then cover it).

    Raises
    ------
    TypeError
        If ``spec`` is not a :class:`Lattice`.
    ValueError
        If the name is taken or the family is unknown.
    """
    if not isinstance(spec, Lattice):
        msg = f"register_lattice expects a Lattice, got {type(spec).__name__}"
        raise ArgumentTypeError(msg)
    if spec.name in _LATTICES:
        msg = f"the lattice name {spec.name!r} is already registered"
        raise InvalidArgument(msg)
    family_class(spec.family)  # raises UnknownFamily, listing the families
    LATTICES.register(spec.name, spec)
    return spec


def unregister_lattice(name: str) -> Lattice:
    """Remove a lattice added by :func:`register_lattice` and return it (built-ins stay).

    Raises
    ------
    UnknownLattice
        If no lattice has that name (the message lists them).
    ValueError
        For a built-in lattice.
    """
    return LATTICES.unregister(name)


def _get(name: str) -> Lattice:
    return LATTICES.lookup(name)


register_lattice(Lattice(
    "tamari", "binary_tree", tamari_leq, tamari_meet, tamari_join, _tamari_covers,
    "Tamari, Nieuw Arch. Wisk. 10 (1962); Huang and Tamari, JCTA 13 (1972)"))
register_lattice(Lattice(
    "stanley", "dyck_path", stanley_leq, stanley_meet, stanley_join, _stanley_covers,
    "Stanley, Fibonacci Quart. 13 (1975)"))
register_lattice(Lattice(
    "kreweras", "noncrossing_partition", kreweras_leq, kreweras_meet, kreweras_join,
    _kreweras_covers, "Kreweras, Discrete Math. 1 (1972)"))
LATTICES.freeze_builtins()


_HASSE: list[type] = []


def hasse_diagram_class() -> type:
    """The class of the Hasse diagrams :func:`lattice` returns: a :class:`networkx.DiGraph`
    subclass (made on first use, so that ``import catalan`` does not import networkx) with a
    short repr, :meth:`draw`, :meth:`to_latex` and the notebook picture."""
    if _HASSE:
        return _HASSE[0]
    import networkx as nx

    class HasseDiagram(nx.DiGraph):
        """The Hasse diagram of a lattice: a :class:`networkx.DiGraph` (edge ``x -> y`` when y
        covers x) that draws itself (:func:`catalan.display.drawing.draw_hasse`)."""

        def __repr__(self) -> str:
            info = self.graph
            return (f"<HasseDiagram: the {info.get('name')} lattice on {info.get('family')} of "
                    f"size {info.get('n')}, {self.number_of_nodes():,} elements, "
                    f"{self.number_of_edges():,} covers>")

        def draw(self, ax: Any = None, **options: Any) -> Any:
            """Draw on matplotlib axes (:func:`catalan.display.drawing.draw_hasse`)."""
            from catalan.display.drawing import draw_hasse

            return draw_hasse(self, ax, **options)

        plot = draw  # Sage's name

        def to_latex(self, *, document: bool = False, labels: str = "auto") -> str:
            """A TikZ picture (:func:`catalan.to_latex`)."""
            from catalan.display.latex import to_latex

            return to_latex(self, document=document, labels=labels)

        def _repr_svg_(self) -> str | None:
            if self.number_of_nodes() > _NOTEBOOK_SVG_NODES:
                return None
            from catalan.display.drawing import fit_cell_width, to_svg

            return fit_cell_width(to_svg(self))

        def _repr_png_(self) -> bytes | None:
            if self.number_of_nodes() <= _NOTEBOOK_SVG_NODES:
                return None
            from catalan.display.drawing import to_png

            return to_png(self, dpi=60)

    HasseDiagram.__module__ = __name__
    HasseDiagram.__qualname__ = "HasseDiagram"
    _HASSE.append(HasseDiagram)
    return HasseDiagram


# Hasse diagrams up to this many elements show as SVG in a notebook, larger ones as one PNG.
_NOTEBOOK_SVG_NODES = 500


def __getattr__(name: str) -> Any:
    if name == "HasseDiagram":  # pickle finds the class here
        return hasse_diagram_class()
    msg = f"module {__name__!r} has no attribute {name!r}"
    raise AttributeError(msg)


def lattice(name: str, n: int) -> nx.DiGraph:
    """The Hasse diagram of a lattice on the objects of size ``n``: an edge ``x -> y`` when y
    covers x.

    The nodes are the objects (in the family's canonical order); ``graph.graph`` holds
    ``name``, ``family`` and ``n``. The least element is the only node without a predecessor.
    The graph draws itself: ``catalan.draw(g)``, ``g.draw()``, ``g.to_latex()``, and a picture in
    a notebook (see :func:`catalan.display.drawing.draw_hasse`).

    Parameters
    ----------
    name : {"tamari", "stanley", "kreweras"}
        A key of :data:`LATTICES`.
    n : int
        The size, at most :data:`LATTICE_MAX_SIZE`.

    Raises
    ------
    UnknownLattice
        If the name is not registered (the message lists them).
    LatticeTooLarge
        If ``n > LATTICE_MAX_SIZE`` (checked before any work).

    Notes
    -----
    Cost: C_n objects, each with its covers: O(n) per cover for Tamari and Stanley,
    O(b^2 n log n) per object of b blocks for Kreweras.

    Examples
    --------
    >>> g = lattice("tamari", 3)
    >>> g.number_of_nodes(), g.number_of_edges()
    (5, 5)
    >>> g
    <HasseDiagram: the tamari lattice on binary_tree of size 3, 5 elements, 5 covers>
    """
    spec = _get(name)
    n = check_size(n, "n")
    if n > LATTICE_MAX_SIZE:
        msg = (f"the {name} lattice of size {n} has C_{n} elements; Hasse diagrams are built up "
               f"to n = {LATTICE_MAX_SIZE} (the functions {name}_leq/meet/join work at any size)")
        raise LatticeTooLarge(msg)

    graph = hasse_diagram_class()(name=name, family=spec.family, n=n)
    objects = list(family_class(spec.family).iterate(n))
    graph.add_nodes_from(objects)
    for x in objects:
        graph.add_edges_from((x, y) for y in spec.covers(x))
    return graph


def tamari_lattice(n: int) -> nx.DiGraph:
    """The Tamari lattice on binary trees of size ``n``: edges are right rotations.

    It has ``(n - 1) C_n / 2`` covers and ``2 (4n + 1)! / ((n + 1)! (3n + 2)!)`` intervals
    (Chapoton 2006).

    Reference: D. Tamari, "The algebra of bracketings and their enumeration", Nieuw Arch. Wisk.
    10 (1962); F. Chapoton, "Sur le nombre d'intervalles dans les treillis de Tamari", Sem.
    Lothar. Combin. 55 (2006).

    >>> g = tamari_lattice(4)
    >>> g.number_of_edges(), count_intervals(g)
    (21, 68)
    """
    return lattice("tamari", n)


def stanley_lattice(n: int) -> nx.DiGraph:
    """The Stanley lattice on Dyck paths of size ``n``: edges turn a valley into a peak.

    It has ``6 (2n)! (2n + 2)! / (n! (n + 1)! (n + 2)! (n + 3)!)`` intervals (de Sainte-Catherine
    and Viennot 1986).

    Reference: R. P. Stanley, "The Fibonacci lattice", Fibonacci Quart. 13 (1975); M. de
    Sainte-Catherine and G. Viennot, "Enumeration of certain Young tableaux with bounded
    height", LNM 1234 (1986).

    >>> count_intervals(stanley_lattice(3))
    14
    """
    return lattice("stanley", n)


def kreweras_lattice(n: int) -> nx.DiGraph:
    """The Kreweras lattice of noncrossing partitions of size ``n`` under refinement: edges
    merge two blocks.

    It has ``binomial(3n, n) / (2n + 1)`` intervals (Kreweras 1972).

    Reference: G. Kreweras, "Sur les partitions non croisees d'un cycle", Discrete Math. 1
    (1972).

    >>> count_intervals(kreweras_lattice(3))
    12
    """
    return lattice("kreweras", n)


def count_intervals(graph: nx.DiGraph) -> int:
    """The number of pairs ``x <= y`` of the order whose Hasse diagram (or any DAG of it) is
    ``graph``.

    Each node's up-set is a bit set (a Python int) built in reverse topological order; the
    answer is the sum of their sizes. O(V E / w) word operations for w-bit words, O(V^2) bits.

    Raises
    ------
    ValueError
        If the graph has a cycle (it is not an order).
    TypeError
        If ``graph`` is not a :class:`networkx.DiGraph` (an undirected graph included).
    catalan.TooLarge
        If the ``V^2`` bits of the up-sets do not fit in the memory limit.

    >>> import networkx as nx
    >>> count_intervals(nx.DiGraph([(0, 1), (1, 2)]))  # a chain of 3: 3 + 2 + 1
    6
    """
    import networkx as nx

    if not isinstance(graph, nx.DiGraph):
        msg = (f"count_intervals takes a networkx.DiGraph (a Hasse diagram), got {graph!r:.60} "
               f"of type {type(graph).__name__}")
        raise TypeError(msg)
    # the up-sets are V bit sets of V bits each
    check_fits(graph.number_of_nodes() ** 2 // 8 + 64 * graph.number_of_nodes(),
               f"the up-sets of a {graph.number_of_nodes():,}-node order")
    try:
        order = list(nx.topological_sort(graph))
    except nx.NetworkXUnfeasible:
        msg = "the graph has a cycle, so it is not the Hasse diagram of an order"
        raise InvalidArgument(msg) from None
    index = {v: i for i, v in enumerate(order)}
    up = [0] * len(order)
    for v in reversed(order):
        i = index[v]
        bits = 1 << i
        for w in graph.successors(v):
            bits |= up[index[w]]
        up[i] = bits
    return sum(bits.bit_count() for bits in up)
