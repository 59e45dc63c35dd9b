"""Bijections of ordered forests: a new root makes an ordered tree, and Knuth's natural
correspondence makes a binary tree.

Both are iterative and O(n).
"""

from __future__ import annotations

from catalan.bijections._graph import Bijection, register_bijection
from catalan.bijections.trees import binary_tree_to_ordered_tree, ordered_tree_to_binary_tree
from catalan.families import BinaryTree, OrderedForest, OrderedTree

__all__ = [
    "binary_tree_to_ordered_forest",
    "ordered_forest_to_binary_tree",
    "ordered_forest_to_ordered_tree",
    "ordered_tree_to_ordered_forest",
]


def ordered_forest_to_ordered_tree(forest: OrderedForest) -> OrderedTree:
    """Add a root above the trees of the forest: n nodes become n edges. O(n).

    Reference: Stanley, *Enumerative Combinatorics* 2 (1999), exercise 6.19.

    See Also
    --------
    ordered_tree_to_ordered_forest : the inverse.

    >>> str(ordered_forest_to_ordered_tree(OrderedForest.parse("[[]][]")))
    '[[[]][]]'
    """
    return forest.to_tree()


def ordered_tree_to_ordered_forest(tree: OrderedTree) -> OrderedForest:
    """Remove the root: the forest of its subtrees. O(n).

    >>> str(ordered_tree_to_ordered_forest(OrderedTree.parse("[[[]][]]")))
    '[[]][]'
    """
    return OrderedForest.from_tree(tree)


def ordered_forest_to_binary_tree(forest: OrderedForest) -> BinaryTree:
    """Knuth's natural correspondence: first child -> left child, next sibling -> right child.

    The roots of the trees form the right branch of the binary tree; its root is the first
    tree's root. O(n).

    Reference: Knuth, TAOCP vol. 1, 2.3.2 (the natural correspondence between forests and
    binary trees).

    See Also
    --------
    binary_tree_to_ordered_forest : the inverse.

    >>> str(ordered_forest_to_binary_tree(OrderedForest.parse("[[]][]")))
    '[[.,.],[.,.]]'
    """
    return ordered_tree_to_binary_tree(forest.to_tree())


def binary_tree_to_ordered_forest(tree: BinaryTree) -> OrderedForest:
    """Inverse of :func:`ordered_forest_to_binary_tree`: left child = first child, right = next sibling.

    >>> str(binary_tree_to_ordered_forest(BinaryTree.parse("[[.,.],[.,.]]")))
    '[[]][]'
    """
    return OrderedForest.from_tree(binary_tree_to_ordered_tree(tree))


register_bijection(Bijection(
    "add_root", "ordered_forest", "ordered_tree", ordered_forest_to_ordered_tree,
    ordered_tree_to_ordered_forest, cost=0.5,
    convention="a new root above the trees; its subtrees are the trees, left to right",
    reference="Stanley, Enumerative Combinatorics 2 (1999), exercise 6.19",
))
register_bijection(Bijection(
    "natural_correspondence", "ordered_forest", "binary_tree", ordered_forest_to_binary_tree,
    binary_tree_to_ordered_forest, cost=1.0,
    convention="first child -> left child, next sibling -> right child (roots: the right branch)",
    reference="Knuth, TAOCP vol. 1, 2.3.2",
))
