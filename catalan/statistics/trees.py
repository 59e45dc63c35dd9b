"""Statistics of ordered trees, binary trees, Lukasiewicz words and triangulations.

Trees are read from the preorder codes their classes store (an ordered tree's degree sequence, a
binary tree's extended preorder code: 1 for a node, 0 for an empty subtree), with explicit
stacks: O(n), no recursion. An ordered tree of size n has n edges and n + 1 nodes; a binary
tree of size n has n nodes; a triangulation of size n has n triangles in an (n + 2)-gon with
vertices 0, ..., n + 1.

References: Stanley, *Catalan Numbers* (2015) and EC2 (1999), exercise 6.19; Knuth, TAOCP
vol. 1, 2.3.4.5 (path length), vol. 3, 5.1.4 (hook lengths of trees: n!/prod h(v) increasing
labellings); Deutsch, "Dyck path enumeration" (1999); F. Hivert, J.-C. Novelli and J.-Y. Thibon,
"The algebra of binary search trees", Theoret. Comput. Sci. 339 (2005) (canopy);
J.-C. Aval et al. / SageMath's ``BinaryTree.hook_number`` (the partition of a binary tree into
hooks); F. Hurtado and M. Noy, "Ears of triangulations and Catalan numbers", Discrete Math. 149
(1996) (ears).
"""

from __future__ import annotations

from catalan._checks import expects
from catalan.families import BinaryTree, LukasiewiczWord, OrderedTree, Triangulation
from catalan.families._preorder import subtree_ends, tree_links
from catalan.statistics.base import register_statistic

__all__ = [
    "binary_canopy_zeros",
    "binary_full_nodes",
    "binary_height",
    "binary_hook_number",
    "binary_hook_product",
    "binary_leaves",
    "binary_left_branch",
    "binary_left_children",
    "binary_path_length",
    "binary_right_branch",
    "binary_right_children",
    "lukasiewicz_first",
    "lukasiewicz_max",
    "lukasiewicz_ones",
    "lukasiewicz_zeros",
    "tree_height",
    "tree_leaves",
    "tree_leftmost_depth",
    "tree_max_degree",
    "tree_path_length",
    "tree_root_degree",
    "tree_root_leaves",
    "tree_unary_nodes",
    "triangulation_degree_0",
    "triangulation_ears",
    "triangulation_internal",
    "triangulation_max_degree",
]


# -- ordered trees --------------------------------------------------------------------------------
@expects(OrderedTree)
def tree_leaves(t: OrderedTree) -> int:
    """Leaves: nodes without children (the single node of the size-0 tree counts)."""
    return t.preorder_degrees().count(0)


@expects(OrderedTree)
def tree_root_degree(t: OrderedTree) -> int:
    """Root degree: the number of children of the root."""
    return t.degree


@expects(OrderedTree)
def tree_height(t: OrderedTree) -> int:
    """Height: the number of edges on a longest path from the root."""
    return max(tree_links(t.preorder_degrees())[2])


@expects(OrderedTree)
def tree_path_length(t: OrderedTree) -> int:
    """Path length: the sum of the depths of all nodes (Knuth, TAOCP 1, 2.3.4.5)."""
    return sum(tree_links(t.preorder_degrees())[2])


@expects(OrderedTree)
def tree_max_degree(t: OrderedTree) -> int:
    """The largest number of children of a node."""
    return max(t.preorder_degrees())


@expects(OrderedTree)
def tree_unary_nodes(t: OrderedTree) -> int:
    """Nodes with exactly one child."""
    return t.preorder_degrees().count(1)


@expects(OrderedTree)
def tree_leftmost_depth(t: OrderedTree) -> int:
    """The depth of the leftmost leaf (the length of the branch of first children)."""
    k = 0
    for d in t.preorder_degrees():
        if not d:
            break
        k += 1
    return k


@expects(OrderedTree)
def tree_root_leaves(t: OrderedTree) -> int:
    """Children of the root that are leaves."""
    degrees = t.preorder_degrees()
    parent = tree_links(degrees)[0]
    return sum(1 for v, d in enumerate(degrees) if v and not d and parent[v] == 0)


# -- binary trees ---------------------------------------------------------------------------------
@expects(BinaryTree)
def binary_leaves(t: BinaryTree) -> int:
    """Leaves: nodes with no child (0 for the empty tree)."""
    code = t.code()
    return sum(1 for i in range(len(code) - 2) if code[i] and not code[i + 1] and not code[i + 2])


@expects(BinaryTree)
def binary_left_children(t: BinaryTree) -> int:
    """Left nodes (SageMath's ``number_of_left_nodes``): nodes that are a left child."""
    code = t.code()  # in preorder a left child comes right after its parent
    return sum(1 for i in range(len(code) - 1) if code[i] and code[i + 1])


@expects(BinaryTree)
def binary_right_children(t: BinaryTree) -> int:
    """Right nodes: nodes that are a right child (n - 1 minus the left nodes when n >= 1)."""
    return sum(1 for s in tree_links(t.code(), binary=True)[1][1:] if s == 1)


@expects(BinaryTree)
def binary_height(t: BinaryTree) -> int:
    """Nodes on a longest path from the root (SageMath's ``depth``; 0 for the empty tree)."""
    depth = tree_links(t.code(), binary=True)[2]
    return max(depth) + 1 if depth else 0


@expects(BinaryTree)
def binary_path_length(t: BinaryTree) -> int:
    """Internal path length: the sum of the depths of the nodes, the root at depth 0."""
    return sum(tree_links(t.code(), binary=True)[2])


@expects(BinaryTree)
def binary_full_nodes(t: BinaryTree) -> int:
    """Nodes with two children."""
    code = t.code()
    ends = subtree_ends(code, binary=True)
    return sum(1 for i, c in enumerate(code) if c and code[i + 1] and code[ends[i + 1]])


@expects(BinaryTree)
def binary_left_branch(t: BinaryTree) -> int:
    """Nodes on the left branch from the root (the root, its left child, its left child, ...)."""
    k = 0
    for c in t.code():
        if not c:
            break
        k += 1
    return k


@expects(BinaryTree)
def binary_right_branch(t: BinaryTree) -> int:
    """Nodes on the right branch from the root (the root, its right child, ...)."""
    code = t.code()
    ends = subtree_ends(code, binary=True)
    k = pos = 0
    while code[pos]:
        k += 1
        pos = ends[pos + 1]  # the right subtree starts where the left one ends
    return k


@expects(BinaryTree)
def binary_canopy_zeros(t: BinaryTree) -> int:
    """The number of 0s in the canopy (SageMath's ``canopee``): right leaves between the extremes.

    Go along the empty subtrees (leaves of the completed tree) from left to right, leaving out
    the first and the last; write 0 for a right one (an empty right subtree) and 1 for a left
    one. The canopy has n - 1 letters (Hivert, Novelli and Thibon 2005).
    """
    code = t.code()
    sides = [s for c, s in zip(code, _slots(code), strict=True) if not c]
    return sum(1 for s in sides[1:-1] if s == 1)


def _slots(code: tuple[int, ...]) -> list[int]:
    """For each entry of an extended preorder code, 0 if it is a left subtree, 1 if a right one."""
    out = []
    stack: list[int] = []  # per open node: subtrees seen so far
    for c in code:
        if stack:
            out.append(stack[-1])
            stack[-1] += 1
            if stack[-1] == 2:
                stack.pop()
        else:
            out.append(0)
        if c:
            stack.append(0)
    return out


@expects(BinaryTree)
def binary_hook_number(t: BinaryTree) -> int:
    """SageMath's hook number: the number of hooks in the partition of the nodes into hooks.

    The hook of a node v is v with its left branch and its right branch (the nodes reached from
    v by left edges only, or right edges only). Taking the root's hook away leaves a forest;
    repeating on each tree partitions the nodes. A node starts a new hook unless it continues its
    parent's branch in the same direction (a left child of a node on a left branch or of a hook
    top, likewise on the right).
    """
    parent, slot, _ = tree_links(t.code(), binary=True)
    kind: list[int] = []  # -1 left branch, 1 right branch, 0 top of a hook
    tops = 0
    for v, p in enumerate(parent):
        if p < 0:
            kind.append(0)
            tops += 1
            continue
        side = 1 if slot[v] else -1
        if kind[p] in (0, side):
            kind.append(side)
        else:
            kind.append(0)
            tops += 1
    return tops


@expects(BinaryTree)
def binary_hook_product(t: BinaryTree) -> int:
    """The product of the hook lengths: over the nodes, the size of the subtree rooted there.

    ``n! / hook_product`` is the number of increasing labellings of the tree (the value at q = 1
    of SageMath's ``q_hook_length_fraction``); Knuth, TAOCP 3, 5.1.4, exercise 20.
    """
    code = t.code()
    ends = subtree_ends(code, binary=True)
    prod = 1
    for i, c in enumerate(code):
        if c:
            prod *= (ends[i] - i) // 2  # code[i:ends[i]] has 2k + 1 entries for k nodes
    return prod


# -- Lukasiewicz words ----------------------------------------------------------------------------
@expects(LukasiewiczWord)
def lukasiewicz_zeros(w: LukasiewiczWord) -> int:
    """Entries equal to 0 (the leaves of the ordered tree it encodes)."""
    return w.degrees.count(0)


@expects(LukasiewiczWord)
def lukasiewicz_first(w: LukasiewiczWord) -> int:
    """The first entry (the degree of the root of the ordered tree it encodes)."""
    return w.degrees[0]


@expects(LukasiewiczWord)
def lukasiewicz_max(w: LukasiewiczWord) -> int:
    """The largest entry (the largest degree of the ordered tree it encodes)."""
    return max(w.degrees)


@expects(LukasiewiczWord)
def lukasiewicz_ones(w: LukasiewiczWord) -> int:
    """Entries equal to 1 (the nodes with one child of the ordered tree it encodes)."""
    return w.degrees.count(1)


# -- triangulations -------------------------------------------------------------------------------
@expects(Triangulation)
def triangulation_ears(t: Triangulation) -> int:
    """Ears: triangles with two sides on the polygon (Hurtado and Noy 1996).

    For n = 1 the only triangle is the whole polygon and counts as one ear.
    """
    return sum(1 for i, k, j in t.triangles()
               if (k - i == 1) + (j - k == 1) + ((i, j) == (0, t.size + 1)) >= 2)


@expects(Triangulation)
def triangulation_degree_0(t: Triangulation) -> int:
    """The number of diagonals at vertex 0 (its degree in the triangulation minus its 2 sides)."""
    return sum(1 for i, j in t.diagonals if i == 0 or j == 0)


@expects(Triangulation)
def triangulation_max_degree(t: Triangulation) -> int:
    """The largest number of diagonals at one vertex."""
    degree = [0] * (t.size + 2)
    for i, j in t.diagonals:
        degree[i] += 1
        degree[j] += 1
    return max(degree)


@expects(Triangulation)
def triangulation_internal(t: Triangulation) -> int:
    """Internal triangles: triangles whose three sides are diagonals."""
    m = t.size + 1
    return sum(1 for i, k, j in t.triangles()
               if k - i > 1 and j - k > 1 and (i, j) != (0, m))


_add = register_statistic
_add(OrderedTree, "leaves", tree_leaves, "nodes without children (the single node counts)")
_add(OrderedTree, "root_degree", tree_root_degree, "the number of children of the root")
_add(OrderedTree, "height", tree_height, "edges on a longest path from the root")
_add(OrderedTree, "path_length", tree_path_length, "the sum of the depths of the nodes")
_add(OrderedTree, "max_degree", tree_max_degree, "the largest number of children of a node")
_add(OrderedTree, "unary_nodes", tree_unary_nodes, "nodes with exactly one child")
_add(OrderedTree, "leftmost_depth", tree_leftmost_depth, "the depth of the leftmost leaf")
_add(OrderedTree, "root_leaves", tree_root_leaves, "children of the root that are leaves")
_add(BinaryTree, "leaves", binary_leaves, "nodes with no child")
_add(BinaryTree, "left_children", binary_left_children,
     "nodes that are the left child of their parent")
_add(BinaryTree, "right_children", binary_right_children,
     "nodes that are the right child of their parent")
_add(BinaryTree, "height", binary_height,
     "nodes on a longest path from the root (0 for the empty tree)")
_add(BinaryTree, "path_length", binary_path_length, "the sum of the depths of the nodes")
_add(BinaryTree, "full_nodes", binary_full_nodes, "nodes with two children")
_add(BinaryTree, "left_branch", binary_left_branch, "nodes on the left branch from the root")
_add(BinaryTree, "right_branch", binary_right_branch, "nodes on the right branch from the root")
_add(BinaryTree, "canopy_zeros", binary_canopy_zeros, "0s (right leaves) in the canopy")
_add(BinaryTree, "hook_number", binary_hook_number, "hooks in the hook partition of the nodes")
_add(BinaryTree, "hook_product", binary_hook_product, "the product of the subtree sizes")
_add(LukasiewiczWord, "zeros", lukasiewicz_zeros, "entries equal to 0")
_add(LukasiewiczWord, "root_degree", lukasiewicz_first, "the first entry")
_add(LukasiewiczWord, "max_entry", lukasiewicz_max, "the largest entry")
_add(LukasiewiczWord, "ones", lukasiewicz_ones, "entries equal to 1")
_add(Triangulation, "ears", triangulation_ears, "triangles with at least two sides on the polygon")
_add(Triangulation, "degree_0", triangulation_degree_0, "diagonals at vertex 0")
_add(Triangulation, "max_degree", triangulation_max_degree, "the most diagonals at one vertex")
_add(Triangulation, "internal_triangles", triangulation_internal,
     "triangles whose sides are all diagonals")
