"""Coordinates of the pictures of family objects, shared by the drawings, TikZ and ascii art.

Nothing here imports matplotlib: each function returns plain numbers (a tree's nodes with their
column and depth, a path's points), so the three renderings agree by construction.
"""

from __future__ import annotations

import math

from catalan.families import BinaryTree, OrderedTree
from catalan.families._preorder import tree_links

__all__ = ["binary_tree_layout", "ordered_tree_layout", "polygon_points", "tree_layout"]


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


def tree_layout(tree: OrderedTree | BinaryTree) -> tuple[list[float], list[int], list[int]]:
    """:func:`ordered_tree_layout` or :func:`binary_tree_layout`, whichever fits the tree."""
    if isinstance(tree, BinaryTree):
        return binary_tree_layout(tree)
    return ordered_tree_layout(tree)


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
