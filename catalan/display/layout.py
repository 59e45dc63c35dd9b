"""Coordinates of the pictures of family objects, shared by the drawings, TikZ and ascii art.

Nothing here imports matplotlib: each function returns plain numbers (a tree's nodes with their
column and depth, a path's points), so the three renderings agree by construction.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable, Iterable
from typing import Any, TypeVar

from catalan import families as fam
from catalan._checks import expects
from catalan.errors import InvalidArgument
from catalan.families import BinaryTree, CatalanObject, OrderedForest, OrderedTree, SegnerBracketing
from catalan.families._preorder import tree_links
from catalan.families.patterns import PATTERN_CLASSES

_F = TypeVar("_F", bound=Callable[..., Any])

__all__ = ["HASSE_LABELS", "HASSE_PICTURES_UPTO", "HASSE_TEXT_UPTO", "PICTURED_AS",
           "PictureTable", "binary_tree_layout", "bracketing_layout", "forest_layout",
           "hasse_labels", "hasse_layout", "is_hasse_diagram", "north_east_points",
           "ordered_tree_layout", "polygon_points", "tree_layout"]

#: The families pictured as another family is, in every rendering that has no picture of their
#: own for them: the pattern classes as the 231 class (dots), a forest as ordered trees, a
#: bracketing as its full binary tree, the nonnesting families on the noncrossing pictures.
PICTURED_AS: dict[type, type] = {
    **dict.fromkeys(PATTERN_CLASSES, fam.AvoidingPermutation),
    fam.OrderedForest: fam.OrderedTree,
    fam.SegnerBracketing: fam.BinaryTree,
    fam.NonnestingPartition: fam.NoncrossingPartition,
    fam.NonnestingMatching: fam.NoncrossingMatching,
}


class PictureTable:
    """The pictures of one rendering (matplotlib, TikZ, ascii art), by family class.

    ``table.register(cls)`` is a decorator registering ``func`` as the picture of ``cls``;
    ``table.get(cls)`` is the picture of ``cls``, or of the family :data:`PICTURED_AS` names
    for it, or ``None``.

    >>> table = PictureTable()
    >>> @table.register(fam.NoncrossingPartition)
    ... def circle(obj):
    ...     return "circle"
    >>> table.get(fam.NonnestingPartition) is circle, table.get(fam.BinaryTree)
    (True, None)
    """

    def __init__(self) -> None:
        self._by_class: dict[type, Callable[..., Any]] = {}

    def register(self, cls: type) -> Callable[[_F], _F]:
        def decorate(func: _F) -> _F:
            self._by_class[cls] = func
            return func

        return decorate

    def functions(self) -> frozenset[Callable[..., Any]]:
        """The pictures registered so far."""
        return frozenset(self._by_class.values())

    def get(self, cls: type) -> Callable[..., Any] | None:
        func = self._by_class.get(cls)
        if func is None and cls in PICTURED_AS:
            func = self._by_class.get(PICTURED_AS[cls])
        return func

#: What may stand at the nodes of a Hasse diagram (matplotlib, SVG and TikZ alike).
HASSE_LABELS = ("auto", "pictures", "text", "none")
#: ``labels="auto"``: small pictures up to this many elements (the Tamari lattice of 4) ...
HASSE_PICTURES_UPTO = 14
#: ... the text forms up to this many, dots beyond.
HASSE_TEXT_UPTO = 60


@expects(OrderedTree)
def ordered_tree_layout(tree: OrderedTree) -> tuple[list[float], list[int], list[int]]:
    """``(x, depth, parent)`` of the nodes in preorder: leaves at consecutive x, each parent
    midway between its first and last child. O(n), iterative.

    >>> ordered_tree_layout(OrderedTree.parse("[[][]]"))
    ([0.5, 0.0, 1.0], [0, 1, 1], [-1, 0, 0])
    """
    degrees = tree.preorder_degrees()
    parent, _, depth = tree_links(degrees)
    m = len(degrees)
    xs = [0.0] * m
    leaf = 0
    for v in range(m):
        if not degrees[v]:
            xs[v] = float(leaf)
            leaf += 1
    first = [-1] * m
    last = [-1] * m
    # Children come after their parent in preorder, so a backward pass sees them first.
    for v in range(m - 1, 0, -1):
        p = parent[v]
        if last[p] < 0:
            last[p] = v
        first[p] = v
    for v in range(m - 1, -1, -1):
        if degrees[v]:
            xs[v] = (xs[first[v]] + xs[last[v]]) / 2
    return xs, depth, parent


@expects(BinaryTree)
def binary_tree_layout(tree: BinaryTree) -> tuple[list[float], list[int], list[int]]:
    """``(x, depth, parent)`` of the nodes in preorder, x being the in-order position (so a left
    child is left of its parent, a right child right of it). O(n), iterative.

    >>> binary_tree_layout(BinaryTree.parse("[[.,.],[.,.]]"))
    ([1.0, 0.0, 2.0], [0, 1, 1], [-1, 0, 0])
    """
    parent, side, depth = tree_links(tree.code(), binary=True)
    m = len(parent)
    left = [-1] * m
    right = [-1] * m
    for v in range(1, m):
        (right if side[v] else left)[parent[v]] = v
    xs = [0.0] * m
    order = 0
    walk: list[int] = []
    v = 0 if m else -1
    while walk or v >= 0:
        while v >= 0:
            walk.append(v)
            v = left[v]
        v = walk.pop()
        xs[v] = float(order)
        order += 1
        v = right[v]
    return xs, depth, parent


@expects(OrderedForest)
def forest_layout(forest: OrderedForest) -> tuple[list[float], list[int], list[int]]:
    """``(x, depth, parent)`` of the nodes of a forest in preorder: the layout of the tree with a
    root above the forest (:func:`ordered_tree_layout`), without that root (the roots of the
    trees are at depth 0 with parent -1). O(n).

    >>> forest_layout(OrderedForest.parse("[[]][]"))
    ([0.0, 0.0, 1.0], [0, 1, 0], [-1, 0, -1])
    """
    xs, depth, parent = ordered_tree_layout(forest.to_tree())
    return xs[1:], [d - 1 for d in depth[1:]], [p - 1 for p in parent[1:]]


@expects(SegnerBracketing)
def bracketing_layout(bracketing: SegnerBracketing) -> tuple[list[float], list[int], list[int]]:
    """``(x, depth, parent)`` of the full binary tree of a bracketing, in preorder: a node per
    bracket pair and a leaf per letter, the letters at x = 0, 1, ..., n and each product midway
    between its two factors. O(n), iterative.

    >>> bracketing_layout(SegnerBracketing("((xx)x)"))
    ([1.25, 0.5, 0.0, 1.0, 2.0], [0, 1, 2, 2, 1], [-1, 0, 1, 1, 0])
    """
    code = bracketing._code()
    m = len(code)
    parent = [-1] * m
    depth = [0] * m
    right = [-1] * m  # the second factor of each product
    open_pairs: list[list[int]] = []  # [node, factors seen]
    for v, entry in enumerate(code):
        if open_pairs:
            top = open_pairs[-1]
            parent[v] = top[0]
            depth[v] = depth[top[0]] + 1
            if top[1] == 1:
                right[top[0]] = v
            top[1] += 1
        if entry:
            open_pairs.append([v, 0])
        else:
            while open_pairs and open_pairs[-1][1] == 2:
                open_pairs.pop()
    xs = [0.0] * m
    letter = 0
    for v, entry in enumerate(code):
        if not entry:
            xs[v] = float(letter)
            letter += 1
    for v in range(m - 1, -1, -1):
        if code[v]:
            xs[v] = (xs[v + 1] + xs[right[v]]) / 2
    return xs, depth, parent


def tree_layout(tree: OrderedTree | BinaryTree | OrderedForest | SegnerBracketing
                ) -> tuple[list[float], list[int], list[int]]:
    """The layout that fits the object: :func:`ordered_tree_layout`, :func:`binary_tree_layout`,
    :func:`forest_layout` or :func:`bracketing_layout`."""
    if isinstance(tree, BinaryTree):
        return binary_tree_layout(tree)
    if isinstance(tree, SegnerBracketing):
        return bracketing_layout(tree)
    if isinstance(tree, OrderedForest):
        return forest_layout(tree)
    return ordered_tree_layout(tree)


def north_east_points(steps: tuple[int, ...]) -> list[tuple[int, int]]:
    """The lattice points of a Dyck word read as a path from (0, 0): 1 north, 0 east. O(n).

    >>> north_east_points((1, 1, 0, 0))
    [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2)]
    """
    x = y = 0
    points = [(0, 0)]
    for s in steps:
        if s:
            y += 1
        else:
            x += 1
        points.append((x, y))
    return points


def polygon_points(m: int, *, start: float = math.pi / 2, clockwise: bool = False,
                   offset: float = 0.0) -> list[tuple[float, float]]:
    """``m`` points on the unit circle, the first at angle ``start + offset * 2 pi / m``.

    >>> [(round(x, 3), round(y, 3)) for x, y in polygon_points(4)]
    [(0.0, 1.0), (-1.0, 0.0), (-0.0, -1.0), (1.0, -0.0)]
    """
    sign = -1.0 if clockwise else 1.0
    step = 2 * math.pi / max(m, 1)
    return [(math.cos(start + sign * (k + offset) * step), math.sin(start + sign * (k + offset) * step))
            for k in range(m)]


def hasse_layout(nodes: Iterable[Hashable], covers: Iterable[tuple[Hashable, Hashable]]
                 ) -> dict[Hashable, tuple[float, int]]:
    """``{node: (x, layer)}`` for a Hasse diagram: layered by rank, the least element at the bottom.

    ``covers`` are the pairs ``(x, y)`` where y covers x. A node's layer is the length of the
    longest chain from a minimal element up to it (the rank, for a graded poset such as the
    Stanley and Kreweras lattices; the Tamari lattice is not graded and gets the same
    longest-chain layering). Within a layer the nodes are ordered by the mean x of the nodes they
    cover (one barycentre sweep upward, which removes most crossings), ties kept in the given
    order, and each layer is centred on x = 0 with unit spacing. Iterative, O(V + E) plus the
    sorts.

    >>> hasse_layout("abcd", [("a", "b"), ("a", "c"), ("b", "d"), ("c", "d")])
    {'a': (0.0, 0), 'b': (-0.5, 1), 'c': (0.5, 1), 'd': (0.0, 2)}
    """
    order = list(nodes)
    index = {v: i for i, v in enumerate(order)}
    below: dict[Hashable, list[Hashable]] = {v: [] for v in order}
    above: dict[Hashable, list[Hashable]] = {v: [] for v in order}
    for x, y in covers:
        above[x].append(y)
        below[y].append(x)
    # longest-chain layers in topological order (Kahn)
    waiting = {v: len(below[v]) for v in order}
    layer = dict.fromkeys(order, 0)
    ready = [v for v in order if not waiting[v]]
    seen = 0
    while ready:
        v = ready.pop()
        seen += 1
        for w in above[v]:
            layer[w] = max(layer[w], layer[v] + 1)
            waiting[w] -= 1
            if not waiting[w]:
                ready.append(w)
    if seen != len(order):
        msg = "the cover relation has a cycle: it is not the Hasse diagram of a poset"
        raise ValueError(msg)
    layers: dict[int, list[Hashable]] = {}
    for v in order:
        layers.setdefault(layer[v], []).append(v)
    pos: dict[Hashable, tuple[float, int]] = {}
    for k in sorted(layers):
        row = layers[k]
        if k:
            def key(v: Hashable) -> tuple[float, int]:
                xs = [pos[u][0] for u in below[v]]
                return (sum(xs) / len(xs) if xs else 0.0, index[v])

            row.sort(key=key)
        offset = (len(row) - 1) / 2
        for i, v in enumerate(row):
            pos[v] = (i - offset, k)
    return {v: pos[v] for v in order}


def hasse_labels(labels: str, n_nodes: int) -> str:
    """The labels a Hasse diagram of ``n_nodes`` elements gets: ``labels``, with ``"auto"``
    resolved (:data:`HASSE_PICTURES_UPTO`, :data:`HASSE_TEXT_UPTO`); anything but one of
    :data:`HASSE_LABELS` raises :class:`~catalan.InvalidArgument`.

    >>> hasse_labels("auto", 14), hasse_labels("auto", 42), hasse_labels("auto", 132)
    ('pictures', 'text', 'none')
    """
    if labels not in HASSE_LABELS:
        msg = f"labels must be one of {', '.join(map(repr, HASSE_LABELS))}; got {labels!r}"
        raise InvalidArgument(msg)
    if labels != "auto":
        return labels
    if n_nodes <= HASSE_PICTURES_UPTO:
        return "pictures"
    return "text" if n_nodes <= HASSE_TEXT_UPTO else "none"


def is_hasse_diagram(obj: object) -> bool:
    """Whether ``obj`` is a lattice's Hasse diagram (a networkx digraph of family objects whose
    ``graph`` attributes name the ``family``, as :func:`catalan.lattice` builds)."""
    graph = getattr(obj, "graph", None)
    return (isinstance(graph, dict) and "family" in graph and hasattr(obj, "edges")
            and hasattr(obj, "nodes") and all(isinstance(v, CatalanObject) for v in obj.nodes))
