"""Maps of a family onto itself: the zeta map, the Kreweras complement, reversal and mirror
involutions, the Lalanne-Kreweras involution; and area sequences of Dyck paths.

Each map is iterative and O(n); each is registered in :data:`~catalan.AUTOMORPHISMS` and checked
by :func:`catalan.verify` (a bijection of every size, of the declared order).

Conventions: a Dyck path is read as a lattice path from (0, 0) to (n, n) above the diagonal, an
up step (1) being a north step and a down step (0) an east step. Its *area sequence*
``(a_1, ..., a_n)`` counts, in row i from the bottom, the whole cells between the path and the
diagonal: ``a_i`` is the height of the path just before its i-th up step.
"""

from __future__ import annotations

from collections.abc import Iterable

from catalan._checks import expects, sequence_arg
from catalan.bijections.automorphism_registry import Automorphism, register_automorphism
from catalan.bijections.trees import mirror_code
from catalan.families import BinaryTree, DyckPath, NoncrossingPartition, OrderedTree
from catalan.families._preorder import tree_links
from catalan.families.area import (
    InvalidAreaSequence,
    area_to_dyck_word,
    check_area_sequence,
    dyck_word_to_area,
)
from catalan.families.noncrossing import partition_blocks_to_dyck

__all__ = [
    "InvalidAreaSequence",
    "area_sequence_to_dyck_path",
    "binary_tree_mirror",
    "dyck_path_reverse",
    "dyck_path_to_area_sequence",
    "kreweras_complement",
    "kreweras_complement_inverse",
    "lalanne_kreweras",
    "ordered_tree_mirror",
    "zeta_map",
    "zeta_map_inverse",
]

_dyck = DyckPath._from_trusted


# -- area sequences ------------------------------------------------------------------------------
@expects(DyckPath)
def dyck_path_to_area_sequence(path: DyckPath) -> tuple[int, ...]:
    """The area sequence ``(a_1, ..., a_n)``: ``a_i`` is the height before the i-th up step.

    ``sum(a)`` is the area (whole cells between the path and the diagonal). O(n).

    Reference: Haglund, *The q,t-Catalan Numbers and the Space of Diagonal Harmonics*, AMS
    (2008), chapter 1 (area vector); SageMath's ``DyckWord.to_area_sequence``.

    See Also
    --------
    area_sequence_to_dyck_path : the inverse.

    Examples
    --------
    >>> dyck_path_to_area_sequence(DyckPath.parse("11010100"))
    (0, 1, 1, 1)
    """
    return dyck_word_to_area(path.steps)


def area_sequence_to_dyck_path(sequence: Iterable[int]) -> DyckPath:
    """The Dyck path of an area sequence: ``a_1 = 0`` and ``0 <= a_{i+1} <= a_i + 1``.

    Row i contributes an up step followed by ``a_i + 1 - a_{i+1}`` down steps (``a_{n+1} = 0``).
    O(n).

    Raises
    ------
    InvalidAreaSequence
        Naming the first entry that is not an integer, or breaks ``a_1 = 0`` or
        ``0 <= a_{i+1} <= a_i + 1``.

    See Also
    --------
    dyck_path_to_area_sequence : the inverse.

    Examples
    --------
    >>> str(area_sequence_to_dyck_path([0, 1, 1, 1]))
    '11010100'
    >>> area_sequence_to_dyck_path([0, 2])
    Traceback (most recent call last):
    ...
    catalan.families.area.InvalidAreaSequence: entry 1 of the area sequence (0, 2) is 2; it must lie in 0..1 (one more than the entry before at most)
    """
    return _dyck(area_to_dyck_word(check_area_sequence(sequence_arg(sequence, "the area sequence"))))


# -- the zeta map --------------------------------------------------------------------------------
@expects(DyckPath)
def zeta_map(path: DyckPath) -> DyckPath:
    """Haglund's zeta map: ``(area, dinv)`` of the path become ``(bounce, area)`` of the image.

    With the area sequence ``a`` of the path and ``m = max(a)``, the image is written level by
    level for ``u = m, m - 1, ..., 0, -1``: reading ``a`` from right to left, an up step for each
    entry equal to ``u`` and a down step for each entry equal to ``u + 1``. The bounce path of
    the image then has its bounce blocks, from (n, n) down, of lengths ``#{i: a_i = 0}``,
    ``#{i: a_i = 1}``, ... (Haglund's bounce, from (n, n) west and south), so the area of the
    path is the bounce of the image, and its dinv ``#{i < j: a_i = a_j or a_i = a_j + 1}`` is
    the area of the image. O(n) (the entries are bucketed by value).

    Reference: J. Haglund, *The q,t-Catalan Numbers and the Space of Diagonal Harmonics*, AMS
    University Lecture Series 41 (2008), chapter 3 (proof of Theorem 3.15); Haglund, "Conjectured
    statistics for the q,t-Catalan numbers", Adv. Math. 175 (2003).

    See Also
    --------
    zeta_map_inverse : the inverse.

    Examples
    --------
    >>> str(zeta_map(DyckPath.parse("110100")))  # area 2, dinv 1 -> bounce 2, area 1
    '110010'
    """
    area = dyck_path_to_area_sequence(path)
    top = max(area, default=-1)
    where: list[list[int]] = [[] for _ in range(top + 1)]  # positions of each value, decreasing
    for i in range(len(area) - 1, -1, -1):
        where[area[i]].append(i)
    steps: list[int] = []
    for u in range(top, -2, -1):
        ups = where[u] if u >= 0 else []
        downs = where[u + 1] if u + 1 <= top else []
        # Merge the two decreasing position lists: up steps for value u, down steps for u + 1.
        i = j = 0
        while i < len(ups) or j < len(downs):
            if j == len(downs) or (i < len(ups) and ups[i] > downs[j]):
                steps.append(1)
                i += 1
            else:
                steps.append(0)
                j += 1
    return _dyck(tuple(steps))


@expects(DyckPath)
def zeta_map_inverse(path: DyckPath) -> DyckPath:
    """Inverse of :func:`zeta_map`: rebuild the area sequence level by level from the image.

    Read backwards with up and down exchanged, the image is ``U^(c_0)`` followed by one word per
    level v >= 1 over the entries of value v - 1 (``D``) and v (``U``) in reading order; the word
    of level v holds ``c_{v-1}`` letters ``D`` and runs on over the ``U``'s that follow the last of
    them. An entry of value v sits right after the entry of value v - 1 that precedes it in its
    word (nothing of value >= v lies between them), so inserting each level into a linked list
    gives the area sequence back. O(n).

    Reference: Haglund (2008), chapter 3, as for :func:`zeta_map`.

    Examples
    --------
    >>> str(zeta_map_inverse(DyckPath.parse("110010")))
    '110100'
    """
    word = [1 - s for s in reversed(path.steps)]
    n = len(word) // 2
    pos = 0
    while pos < len(word) and word[pos]:
        pos += 1
    value = [0] * pos  # node k -> its value; nodes are created level by level
    nxt = [-1] * pos  # the linked list of the sequence, in order
    for k in range(pos - 1):
        nxt[k] = k + 1
    level = list(range(pos))  # the nodes of the previous level, in reading order
    v = 1
    while pos < len(word):
        new_level: list[int] = []
        after = -1
        seen = 0
        while pos < len(word) and (word[pos] or seen < len(level)):
            if word[pos]:
                node = len(value)
                value.append(v)
                nxt.append(nxt[after])
                nxt[after] = node
                after = node
                new_level.append(node)
            else:
                after = level[seen]
                seen += 1
            pos += 1
        level = new_level
        v += 1
    sequence = []
    node = 0 if n else -1
    while node >= 0:
        sequence.append(value[node])
        node = nxt[node]
    return area_sequence_to_dyck_path(sequence)


# -- reversal and mirrors ------------------------------------------------------------------------
@expects(DyckPath)
def dyck_path_reverse(path: DyckPath) -> DyckPath:
    """The path read backwards (its mirror image): step ``2n - 1 - i`` flipped. An involution, O(n).

    Reference: Deutsch, "Dyck path enumeration", Discrete Math. 204 (1999); SageMath's
    ``DyckWord.reverse``.

    >>> str(dyck_path_reverse(DyckPath.parse("110100")))
    '110100'
    >>> str(dyck_path_reverse(DyckPath.parse("101100")))
    '110010'
    """
    return _dyck(tuple(1 - s for s in reversed(path.steps)))


@expects(BinaryTree)
def binary_tree_mirror(tree: BinaryTree) -> BinaryTree:
    """The mirror image: left and right subtrees exchanged at every node. An involution, O(n).

    It reverses the Tamari order (a right rotation becomes a left one).

    Reference: Knuth, TAOCP vol. 4A, 7.2.1.6; SageMath's ``BinaryTree.left_right_symmetry``.

    >>> str(binary_tree_mirror(BinaryTree.parse("[[.,.],.]")))
    '[.,[.,.]]'
    """
    return BinaryTree._from_trusted(mirror_code(tree.code()))


@expects(OrderedTree)
def ordered_tree_mirror(tree: OrderedTree) -> OrderedTree:
    """The mirror image: the children of every node in reverse order. An involution, O(n).

    Reference: Stanley, *Catalan Numbers* (2015), chapter 1 (plane trees); SageMath's
    ``OrderedTree.left_right_symmetry``.

    >>> str(ordered_tree_mirror(OrderedTree.parse("[[[]][]]")))
    '[[][[]]]'
    """
    degrees = tree.preorder_degrees()
    parent, _, _ = tree_links(degrees)
    children: list[list[int]] = [[] for _ in degrees]
    for v in range(1, len(degrees)):
        children[parent[v]].append(v)
    out: list[int] = []
    stack = [0]
    while stack:
        v = stack.pop()
        out.append(degrees[v])
        stack.extend(children[v])  # the last child is popped first
    return OrderedTree._from_trusted(tuple(out))


# -- the Lalanne-Kreweras involution -------------------------------------------------------------
@expects(DyckPath)
def lalanne_kreweras(path: DyckPath) -> DyckPath:
    """The Lalanne-Kreweras involution: double rises and double falls become the image's runs.

    Number the up steps 1..n and the down steps 1..n from the left. Let ``a_1 < ... < a_k`` be the
    up steps followed by an up step and ``b_1 < ... < b_k`` the down steps followed by a down
    step (there are as many of each: ``n`` minus the number of peaks). The image is
    ``U^(b_1) D^(a_1) U^(b_2 - b_1) D^(a_2 - a_1) ... U^(n - b_k) D^(n - a_k)``: its valleys
    sit after ``b_i`` up steps and ``a_i`` down steps. It is an involution, and a path with ``p``
    peaks goes to one with ``n + 1 - p`` peaks (n >= 1). O(n).

    Reference: G. Kreweras, "Sur les eventails de segments", Cahiers du BURO 15 (1970);
    J.-C. Lalanne, "Une involution sur les chemins de Dyck", European J. Combin. 13 (1992);
    FindStat's map Mp00120 ("Lalanne-Kreweras involution"). The SageMath method of that name is
    not in passagemath's ``DyckWord``; the tests check that this map is an involution taking p
    peaks to n + 1 - p.

    >>> str(lalanne_kreweras(DyckPath.parse("101010")))
    '111000'
    >>> str(lalanne_kreweras(DyckPath.parse("110100")))
    '110100'
    """
    steps = path.steps
    rises: list[int] = []  # a_1 < ... < a_k
    falls: list[int] = []  # b_1 < ... < b_k
    ups = downs = 0
    for i, s in enumerate(steps):
        following = steps[i + 1] if i + 1 < len(steps) else None
        if s:
            ups += 1
            if following == 1:
                rises.append(ups)
        else:
            downs += 1
            if following == 0:
                falls.append(downs)
    n = len(steps) // 2
    out: list[int] = []
    last_a = last_b = 0
    for a, b in zip([*rises, n], [*falls, n]):
        out.extend((1,) * (b - last_b))
        out.extend((0,) * (a - last_a))
        last_a, last_b = a, b
    return _dyck(tuple(out))


# -- the Kreweras complement ---------------------------------------------------------------------
def _block_predecessor(partition: NoncrossingPartition) -> list[int]:
    """The permutation ``P^(-1)`` of 1..n (index 0 unused), where ``P`` sends each element to
    the next of its block and the largest to the smallest."""
    pred = list(range(partition.size + 1))
    for block in partition.blocks:
        for x, y in zip(block, (*block[1:], block[0])):
            pred[y] = x
    return pred


def _partition_of_cycles(perm: list[int]) -> NoncrossingPartition:
    """The trusted partition of 1..n into the cycles of ``perm`` (known to be noncrossing)."""
    n = len(perm) - 1
    seen = [False] * (n + 1)
    blocks = []
    for start in range(1, n + 1):
        if seen[start]:
            continue
        block = []
        x = start
        while not seen[x]:
            seen[x] = True
            block.append(x)
            x = perm[x]
        blocks.append(tuple(sorted(block)))
    return NoncrossingPartition._from_trusted(partition_blocks_to_dyck(blocks))


@expects(NoncrossingPartition)
def kreweras_complement(partition: NoncrossingPartition) -> NoncrossingPartition:
    """The Kreweras complement: the coarsest partition of the primed points that crosses no block.

    The points sit on a circle in the order ``1 < 1' < 2 < 2' < ... < n < n'``; the complement
    K is the coarsest partition of the primed points such that the blocks of the partition and
    of K do not cross. K is returned on 1..n (``i'`` read as i).

    Computed as a permutation: if ``P`` sends each element to the next of its block (cyclically),
    K is the partition into the cycles of ``i -> P^(-1)(i + 1)`` (indices mod n). It is a
    bijection with ``blocks(P) + blocks(K) = n + 1`` that reverses the refinement order (an
    anti-automorphism of the Kreweras lattice), and ``K(K(P))`` is ``P`` rotated by one
    (each i replaced by i - 1, 1 by n). O(n).

    Reference: G. Kreweras, "Sur les partitions non croisees d'un cycle", Discrete Math. 1 (1972);
    A. Nica and R. Speicher, *Lectures on the Combinatorics of Free Probability*, LMS Lecture
    Note Series 335 (2006), lecture 9 and lecture 18 (``K(pi) = pi^(-1) gamma``).

    See Also
    --------
    kreweras_complement_inverse : the inverse.

    Examples
    --------
    >>> str(kreweras_complement(NoncrossingPartition.parse("{1},{2},{3}")))
    '{1,2,3}'
    >>> str(kreweras_complement(NoncrossingPartition.parse("{1,3},{2}")))
    '{1,2},{3}'
    """
    n = partition.size
    pred = _block_predecessor(partition)
    return _partition_of_cycles([0, *(pred[x % n + 1] for x in range(1, n + 1))])


@expects(NoncrossingPartition)
def kreweras_complement_inverse(partition: NoncrossingPartition) -> NoncrossingPartition:
    """Inverse of :func:`kreweras_complement`: the cycles of ``i -> K^(-1)(i) + 1`` (mod n). O(n).

    >>> str(kreweras_complement_inverse(NoncrossingPartition.parse("{1,2},{3}")))
    '{1,3},{2}'
    """
    n = partition.size
    pred = _block_predecessor(partition)
    return _partition_of_cycles([0, *(pred[x] % n + 1 for x in range(1, n + 1))])


register_automorphism(Automorphism(
    "zeta", "dyck_path", zeta_map, zeta_map_inverse,
    convention="area sequence read level by level from the top, right to left: up for value u, "
               "down for u + 1; (area, dinv) -> (bounce, area)",
    reference="Haglund, The q,t-Catalan Numbers and the Space of Diagonal Harmonics (2008), ch. 3",
))
register_automorphism(Automorphism(
    "dyck_reverse", "dyck_path", dyck_path_reverse, dyck_path_reverse, order=2,
    convention="the path read backwards with up and down exchanged (its mirror image)",
    reference="Deutsch, Dyck path enumeration, Discrete Math. 204 (1999)",
))
register_automorphism(Automorphism(
    "lalanne_kreweras", "dyck_path", lalanne_kreweras, lalanne_kreweras, order=2,
    convention="double rises a_i and double falls b_i give the valleys: U^(b_1) D^(a_1) U^(b_2-b_1) ...",
    reference="Kreweras, Cahiers du BURO 15 (1970); Lalanne, European J. Combin. 13 (1992)",
))
register_automorphism(Automorphism(
    "binary_tree_mirror", "binary_tree", binary_tree_mirror, binary_tree_mirror, order=2,
    convention="left and right subtrees exchanged at every node",
    reference="Knuth, TAOCP vol. 4A, 7.2.1.6",
))
register_automorphism(Automorphism(
    "ordered_tree_mirror", "ordered_tree", ordered_tree_mirror, ordered_tree_mirror, order=2,
    convention="the children of every node in reverse order",
    reference="Stanley, Catalan Numbers (2015), ch. 1",
))
register_automorphism(Automorphism(
    "kreweras_complement", "noncrossing_partition", kreweras_complement,
    kreweras_complement_inverse,
    convention="the coarsest partition of 1', ..., n' (i' between i and i + 1) crossing no block",
    reference="Kreweras, Discrete Math. 1 (1972); Nica and Speicher (2006), lecture 9",
))
