import itertools

import pytest

import catalan
from catalan import FAMILIES, UnknownOrder, iter_binary_tree_rotations, iter_dyck_gray

NATIVE = {"binary_tree", "triangulation"}
WORD_FAMILIES = {"dyck_path": lambda p: p.steps, "parentheses": str, "lattice_path": str}


def is_prefix_shift(a, b):
    """b is a with its letter at some position k >= 1 moved to position 1 (Ruskey-Williams)."""
    if len(a) != len(b):
        return False
    diff = [i for i in range(len(a)) if a[i] != b[i]]
    if not diff:
        return False
    k = diff[-1]
    return diff[0] >= 1 and b[:1] == a[:1] and b[1] == a[k] and b[2 : k + 1] == a[1:k] \
        and b[k + 1 :] == a[k + 1 :]


def rotations(code):
    """Extended preorder codes of all trees one rotation away (independent nested-tuple model)."""
    pos = 0

    def build():
        nonlocal pos
        bit = code[pos]
        pos += 1
        if not bit:
            return None
        left = build()
        return (left, build())

    def encode(t):
        return (0,) if t is None else (1, *encode(t[0]), *encode(t[1]))

    def rotate_all(t):
        if t is None:
            return []
        left, right = t
        out = []
        if left is not None:  # right rotation at the root
            out.append((left[0], (left[1], right)))
        if right is not None:  # left rotation at the root
            out.append(((left, right[0]), right[1]))
        out += [(x, right) for x in rotate_all(left)]
        out += [(left, x) for x in rotate_all(right)]
        return out

    return {encode(t) for t in rotate_all(build())}


@pytest.mark.parametrize("family", list(FAMILIES))
def test_gray_order_visits_every_object_once(family):
    for n in range(10):
        gray = list(catalan.iterate(family, n, order="gray"))
        assert len(gray) == catalan.catalan_number(n)
        assert sorted(gray) == list(catalan.iterate(family, n))


@pytest.mark.parametrize("family", sorted(WORD_FAMILIES))
def test_word_families_change_by_one_prefix_shift(family):
    text = WORD_FAMILIES[family]
    for n in range(10):
        words = [text(obj) for obj in catalan.iterate(family, n, order="gray")]
        for a, b in itertools.pairwise(words):
            assert is_prefix_shift(a, b), (a, b)
            assert sum(x != y for x, y in zip(a, b)) <= 4  # one or two transpositions


def test_cool_lex_first_last_and_cyclic():
    for n in range(2, 9):
        words = list(iter_dyck_gray(n))
        assert words[0] == (1,) * n + (0,) * n
        assert words[-1] == (1,) * (n - 1) + (0,) * (n - 1) + (1, 0)
        assert is_prefix_shift(words[-1], words[0])
    assert list(iter_dyck_gray(0)) == [()]
    assert list(iter_dyck_gray(1)) == [(1, 0)]


def test_reused_buffer_mode():
    words = iter_dyck_gray(6, reuse=True)
    seen = []
    buffers = set()
    for w in words:
        buffers.add(id(w))
        seen.append(tuple(w))
    assert len(buffers) == 1
    assert seen == list(iter_dyck_gray(6))


def test_binary_trees_change_by_one_rotation():
    for n in range(10):
        codes = list(iter_binary_tree_rotations(n))
        assert len(set(codes)) == len(codes) == catalan.catalan_number(n)
        for a, b in itertools.pairwise(codes):
            assert b in rotations(a)
    trees = list(catalan.iterate("binary_tree", 5, order="gray"))
    assert [t.code() for t in trees] == list(iter_binary_tree_rotations(5))


def test_rotation_checker_can_fail():
    a = catalan.BinaryTree.parse("[[.,.],[.,.]]").code()
    assert catalan.BinaryTree.parse("[.,[.,[.,.]]]").code() in rotations(a)
    assert catalan.BinaryTree.parse("[[[.,.],.],.]").code() in rotations(a)
    assert catalan.BinaryTree.parse("[.,[[.,.],.]]").code() not in rotations(
        catalan.BinaryTree.parse("[[[.,.],.],.]").code())


def test_triangulations_change_by_one_flip():
    for n in range(10):
        tris = list(catalan.iterate("triangulation", n, order="gray"))
        for a, b in itertools.pairwise(tris):
            assert len(a.diagonals - b.diagonals) == 1 == len(b.diagonals - a.diagonals)


def _lukasiewicz_step(a, b):
    """The documented change of a Lukasiewicz word under a prefix shift of its encoding."""
    diff = [i for i in range(len(a)) if a[i] != b[i]]
    if len(diff) == 2 and diff[0] == 0 and b[0] == a[0] + 1 and b[diff[1]] == a[diff[1]] - 1:
        return True  # one unit moves from an entry to the first entry
    # b = (1, a0 - 1, a1, ..., a_{j-1}, a_j + a_{j+1}, a_{j+2}, ...) for some j >= 0
    shifted = (a[0] - 1, *a[1:])
    for j in range(len(a) - 1):
        merged = (*shifted[:j], shifted[j] + shifted[j + 1], *shifted[j + 2 :])
        if b == (1, *merged):
            return True
    return False


@pytest.mark.parametrize("family", ["ordered_tree", "lukasiewicz_word"])
def test_tree_words_change_as_documented(family):
    for n in range(10):
        words = [catalan.LukasiewiczWord._from_dyck_word(obj._dyck_word()).degrees
                 for obj in catalan.iterate(family, n, order="gray")]
        for a, b in itertools.pairwise(words):
            assert _lukasiewicz_step(a, b), (a, b)


@pytest.mark.parametrize("family", sorted(set(FAMILIES) - NATIVE))
def test_mapped_families_follow_the_dyck_gray_code(family):
    for n in range(10):
        words = [obj._dyck_word() for obj in catalan.iterate(family, n, order="gray")]
        assert words == list(iter_dyck_gray(n))


def test_order_errors():
    with pytest.raises(UnknownOrder, match="unknown order 'grey'; choose one of lex, gray"):
        catalan.iterate("dyck_path", 3, order="grey")
    with pytest.raises(ValueError, match="cannot be combined with order='gray'"):
        catalan.iterate("dyck_path", 3, order="gray", start=2)
    with pytest.raises(ValueError, match="n must be"):
        catalan.iterate("binary_tree", -2, order="gray")
