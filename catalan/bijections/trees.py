"""Bijections of trees: contour words, preorder degrees, the rotation correspondence, the ``1L0R``
and ``1R0L`` words of binary trees, and the dual tree of a triangulation.

All maps work on the preorder codes the tree classes store (:mod:`catalan.families._preorder`),
with explicit stacks: O(n) time, no recursion, so trees of depth 10^5 are fine.
"""

from __future__ import annotations

from collections.abc import Sequence

from catalan._checks import expects
from catalan.bijections._graph import Bijection, register_bijection
from catalan.families import BinaryTree, DyckPath, LukasiewiczWord, OrderedTree, Triangulation
from catalan.families._preorder import subtree_ends

__all__ = [
    "binary_tree_to_dyck_path_1L0R",
    "binary_tree_to_dyck_path_1R0L",
    "binary_tree_to_ordered_tree",
    "binary_tree_to_triangulation",
    "contour_word",
    "contour_word_to_degrees",
    "dyck_path_to_binary_tree_1L0R",
    "dyck_path_to_binary_tree_1R0L",
    "dyck_path_to_ordered_tree",
    "lukasiewicz_word_to_ordered_tree",
    "mirror_code",
    "ordered_tree_to_binary_tree",
    "ordered_tree_to_dyck_path",
    "ordered_tree_to_lukasiewicz_word",
    "triangulation_to_binary_tree",
]

_dyck = DyckPath._from_trusted
_luka = LukasiewiczWord._from_trusted
_ordered_tree = OrderedTree._from_trusted
_binary_tree = BinaryTree._from_trusted


# -- ordered trees and Dyck paths: the contour ---------------------------------------------------
def contour_word(degrees: Sequence[int]) -> tuple[int, ...]:
    """The depth-first contour of the tree with these preorder degrees: 1 down an edge, 0 back up.

    >>> contour_word((2, 1, 0, 0))
    (1, 1, 0, 0, 1, 0)
    """
    out: list[int] = []
    append = out.append
    stack: list[int] = []  # children still to visit, for each open node
    first = True
    for d in degrees:
        if first:
            first = False
        else:
            append(1)
        if d:
            stack.append(d)
            continue
        if stack:  # a leaf other than the root: climb back while parents are finished
            append(0)
        while stack:
            stack[-1] -= 1
            if stack[-1]:
                break
            stack.pop()
            if stack:
                append(0)
    return tuple(out)


def contour_word_to_degrees(steps: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`contour_word`: an up step creates the next child of the current node.

    >>> contour_word_to_degrees((1, 1, 0, 0, 1, 0))
    (2, 1, 0, 0)
    """
    degrees = [0]
    stack = [0]
    for s in steps:
        if s:
            degrees[stack[-1]] += 1
            stack.append(len(degrees))
            degrees.append(0)
        else:
            stack.pop()
    return tuple(degrees)


@expects(OrderedTree)
def ordered_tree_to_dyck_path(tree: OrderedTree) -> DyckPath:
    """The contour (depth-first walk) of the tree: an up step down each edge, a down step back up.

    The walk goes around the tree from the root, children left to right; a tree with n edges
    gives a Dyck path of semilength n. Leaves become peaks, the root's children become returns
    to the axis, and the tree's height becomes the path's height. O(n).

    Reference: Stanley, *Catalan Numbers* (2015); Deutsch, "Dyck path enumeration" (1999).

    >>> str(ordered_tree_to_dyck_path(OrderedTree.parse("[[[]][]]")))
    '110010'
    """
    return _dyck(contour_word(tree.preorder_degrees()))


@expects(DyckPath)
def dyck_path_to_ordered_tree(path: DyckPath) -> OrderedTree:
    """Inverse of :func:`ordered_tree_to_dyck_path`.

    >>> str(dyck_path_to_ordered_tree(DyckPath.parse("110010")))
    '[[[]][]]'
    """
    return _ordered_tree(contour_word_to_degrees(path.steps))


# -- ordered trees and Lukasiewicz words ---------------------------------------------------------
@expects(OrderedTree)
def ordered_tree_to_lukasiewicz_word(tree: OrderedTree) -> LukasiewiczWord:
    """The preorder degree sequence of the tree (the tuple ``t`` of Parque's paper). O(n).

    Reference: Stanley, *Catalan Numbers* (2015) (Lukasiewicz words); Knuth, TAOCP vol. 1,
    2.3.3 (preorder sequence with degrees).

    >>> ordered_tree_to_lukasiewicz_word(OrderedTree.parse("[[[]][]]"))
    LukasiewiczWord((2, 1, 0, 0))
    """
    return _luka(tree.preorder_degrees())


@expects(LukasiewiczWord)
def lukasiewicz_word_to_ordered_tree(word: LukasiewiczWord) -> OrderedTree:
    """Inverse of :func:`ordered_tree_to_lukasiewicz_word`.

    >>> str(lukasiewicz_word_to_ordered_tree(LukasiewiczWord((2, 1, 0, 0))))
    '[[[]][]]'
    """
    return _ordered_tree(word.degrees)


# -- ordered trees and binary trees: the rotation correspondence ---------------------------------
@expects(OrderedTree)
def ordered_tree_to_binary_tree(tree: OrderedTree) -> BinaryTree:
    """The rotation correspondence: first child becomes left child, next sibling becomes right child.

    The root of the ordered tree is dropped; its n other nodes become the n nodes of the binary
    tree, whose root is the root's first child. Since the ``1L0R`` word of the result,
    ``1 D(first child's forest) 0 D(next siblings)``, is exactly the contour of the ordered
    tree, the extended preorder code of the binary tree is the contour word followed by 0. O(n).

    Reference: Knuth, TAOCP vol. 1, 2.3.2 (the natural correspondence between forests and
    binary trees); de Bruijn and Morselt, "A note on plane trees", J. Combin. Theory 2 (1967).

    >>> str(ordered_tree_to_binary_tree(OrderedTree.parse("[[[]][]]")))
    '[[.,.],[.,.]]'
    """
    return _binary_tree((*contour_word(tree.preorder_degrees()), 0))


@expects(BinaryTree)
def binary_tree_to_ordered_tree(tree: BinaryTree) -> OrderedTree:
    """Inverse of :func:`ordered_tree_to_binary_tree`: left child = first child, right = next sibling.

    >>> str(binary_tree_to_ordered_tree(BinaryTree.parse("[[.,.],[.,.]]")))
    '[[[]][]]'
    """
    return _ordered_tree(contour_word_to_degrees(tree.code()[:-1]))


# -- binary trees and Dyck paths: 1L0R and 1R0L ---------------------------------------------------
def mirror_code(code: Sequence[int]) -> tuple[int, ...]:
    """The extended preorder code of the mirror image (left and right swapped at every node). O(n).

    >>> mirror_code((1, 1, 0, 0, 0))
    (1, 0, 1, 0, 0)
    """
    ends = subtree_ends(code, binary=True)
    out: list[int] = []
    stack = [0]
    while stack:
        pos = stack.pop()
        if not code[pos]:
            out.append(0)
            continue
        out.append(1)
        left = pos + 1
        stack.append(left)
        stack.append(ends[left])  # the right subtree starts where the left one ends
    return tuple(out)


@expects(BinaryTree)
def binary_tree_to_dyck_path_1L0R(tree: BinaryTree) -> DyckPath:
    """The ``1L0R`` word: ``D(empty) = ()``, ``D(T) = 1 D(left) 0 D(right)``. O(n).

    Equivalently, the extended preorder code of the tree without its final 0. The number of
    nodes with an empty left subtree is the number of peaks.

    Reference: Knuth, TAOCP vol. 4A, 7.2.1.6; the name follows SageMath's
    ``DyckWord.to_binary_tree(usemap='1L0R')``.

    >>> str(binary_tree_to_dyck_path_1L0R(BinaryTree.parse("[[.,.],.]")))
    '1100'
    """
    return _dyck(tree._dyck_word())  # the extended preorder code without its last 0


@expects(DyckPath)
def dyck_path_to_binary_tree_1L0R(path: DyckPath) -> BinaryTree:
    """Inverse of :func:`binary_tree_to_dyck_path_1L0R` (first-return decomposition ``1 L 0 R``).

    >>> str(dyck_path_to_binary_tree_1L0R(DyckPath.parse("1100")))
    '[[.,.],.]'
    """
    return BinaryTree._from_dyck_word(path.steps)


@expects(BinaryTree)
def binary_tree_to_dyck_path_1R0L(tree: BinaryTree) -> DyckPath:
    """The ``1R0L`` word: ``D(empty) = ()``, ``D(T) = 1 D(right) 0 D(left)``. O(n).

    It is the ``1L0R`` word of the mirror image, computed with :func:`mirror_code`.

    Reference: Knuth, TAOCP vol. 4A, 7.2.1.6; SageMath's ``usemap='1R0L'``.

    >>> str(binary_tree_to_dyck_path_1R0L(BinaryTree.parse("[[.,.],.]")))
    '1010'
    """
    return _dyck(mirror_code(tree.code())[:-1])


@expects(DyckPath)
def dyck_path_to_binary_tree_1R0L(path: DyckPath) -> BinaryTree:
    """Inverse of :func:`binary_tree_to_dyck_path_1R0L` (decomposition ``1 R 0 L``).

    >>> str(dyck_path_to_binary_tree_1R0L(DyckPath.parse("1010")))
    '[[.,.],.]'
    """
    return _binary_tree(mirror_code((*path.steps, 0)))


# -- triangulations and binary trees: the dual tree ----------------------------------------------
@expects(Triangulation)
def triangulation_to_binary_tree(triangulation: Triangulation) -> BinaryTree:
    """The dual binary tree: one node per triangle, rooted at the triangle on the side (0, n + 1).

    The triangle ``(i, k, j)`` on the base ``(i, j)`` has as left subtree the dual tree of the
    polygon ``i..k`` and as right subtree that of ``k..j``. O(n log n) (the apexes are found in
    sorted neighbour lists).

    Reference: Stanley, *Catalan Numbers* (2015); Sleator, Tarjan and Thurston, "Rotation
    distance, triangulations, and hyperbolic geometry", J. AMS 1 (1988).

    >>> str(triangulation_to_binary_tree(Triangulation.parse("5-gon: 0-2 0-3")))
    '[[[.,.],.],.]'
    """
    return _binary_tree(triangulation.dual_code())


@expects(BinaryTree)
def binary_tree_to_triangulation(tree: BinaryTree) -> Triangulation:
    """Inverse of :func:`triangulation_to_binary_tree`. O(n).

    >>> str(binary_tree_to_triangulation(BinaryTree.parse("[[[.,.],.],.]")))
    '5-gon: 0-2 0-3'
    """
    return Triangulation.from_dual_code(tree.code())


register_bijection(Bijection(
    "contour", "ordered_tree", "dyck_path", ordered_tree_to_dyck_path, dyck_path_to_ordered_tree,
    cost=1.0,
    convention="depth-first walk around the tree: up step down an edge, down step back up",
    reference="Stanley, Catalan Numbers (2015); Deutsch, Dyck path enumeration (1999)",
))
register_bijection(Bijection(
    "preorder_degrees", "ordered_tree", "lukasiewicz_word", ordered_tree_to_lukasiewicz_word,
    lukasiewicz_word_to_ordered_tree,
    cost=0.5,
    convention="numbers of children of the nodes in preorder (the tuple t of Parque's paper)",
    reference="Stanley, Catalan Numbers (2015); Knuth, TAOCP vol. 1, 2.3.3; Parque (the tuple t of the lattice-path paper)",
))
register_bijection(Bijection(
    "rotation", "ordered_tree", "binary_tree", ordered_tree_to_binary_tree,
    binary_tree_to_ordered_tree,
    cost=1.0,
    convention="root dropped; first child -> left child, next sibling -> right child",
    reference="Knuth, TAOCP vol. 1, 2.3.2; de Bruijn and Morselt, J. Combin. Theory 2 (1967)",
))
register_bijection(Bijection(
    "1L0R", "binary_tree", "dyck_path", binary_tree_to_dyck_path_1L0R,
    dyck_path_to_binary_tree_1L0R,
    cost=0.5,
    convention="D(T) = 1 D(left) 0 D(right) (first-return decomposition)",
    reference="Knuth, TAOCP vol. 4A, 7.2.1.6; SageMath DyckWord.to_binary_tree('1L0R')",
))
register_bijection(Bijection(
    "1R0L", "binary_tree", "dyck_path", binary_tree_to_dyck_path_1R0L,
    dyck_path_to_binary_tree_1R0L,
    cost=1.0,
    convention="D(T) = 1 D(right) 0 D(left)",
    reference="Knuth, TAOCP vol. 4A, 7.2.1.6; SageMath DyckWord.to_binary_tree('1R0L')",
    default=False,
))
register_bijection(Bijection(
    "dual_tree", "triangulation", "binary_tree", triangulation_to_binary_tree,
    binary_tree_to_triangulation,
    cost=2.0,
    convention="root = triangle on side (0, n+1); triangle (i, k, j): left = polygon i..k, right = k..j",
    reference="Stanley, Catalan Numbers (2015); Sleator, Tarjan and Thurston, J. AMS 1 (1988)",
))
