"""Segner's bracketings and binary trees: a bracket pair is a node, its two factors the subtrees."""

from __future__ import annotations

from catalan.bijections._graph import Bijection, register_bijection
from catalan.families import BinaryTree, SegnerBracketing

__all__ = ["binary_tree_to_segner_bracketing", "segner_bracketing_to_binary_tree"]


def segner_bracketing_to_binary_tree(bracketing: SegnerBracketing) -> BinaryTree:
    """Each bracket pair becomes a node whose left and right subtrees are its two factors; each
    letter becomes an empty subtree. O(n).

    The extended preorder code of the tree (1 per node, 0 per empty subtree) is the bracketing
    read left to right (1 per opening bracket, 0 per letter).

    Reference: Stanley, *Catalan Numbers* (2015), items 3 and 4; Knuth, TAOCP vol. 4A, 7.2.1.6.

    See Also
    --------
    binary_tree_to_segner_bracketing : the inverse.

    >>> str(segner_bracketing_to_binary_tree(SegnerBracketing("((xx)x)")))
    '[[.,.],.]'
    """
    return BinaryTree._from_trusted(bracketing._code())


def binary_tree_to_segner_bracketing(tree: BinaryTree) -> SegnerBracketing:
    """Inverse of :func:`segner_bracketing_to_binary_tree`: a node is the product of its subtrees.

    >>> str(binary_tree_to_segner_bracketing(BinaryTree.parse("[.,[.,.]]")))
    '(x(xx))'
    """
    return SegnerBracketing._from_trusted(tree.code())


register_bijection(Bijection(
    "products", "segner_bracketing", "binary_tree", segner_bracketing_to_binary_tree,
    binary_tree_to_segner_bracketing, cost=0.5,
    convention="a bracket pair is a node, its first and second factors the left and right "
               "subtrees; letters are the empty subtrees",
    reference="Stanley, Catalan Numbers (2015), items 3-4; Segner (1758)",
))
