"""The family protocol, checked exhaustively for small sizes and by hypothesis for large ones.

The family lists come from the registry: every registered family, plus the toy family of
``conftest.py`` (registered for the test, then removed), so a new family is checked by adding it.
"""

import copy
import pickle
from itertools import pairwise

import pytest
from hypothesis import given

import catalan
from catalan import FAMILIES
from catalan.strategies import for_family

NAMES = sorted(FAMILIES)
TOY = "ab_word"  # the toy family of conftest.py, registered by its toy_family fixture
MAX_N = 10


@pytest.fixture(params=[*NAMES, TOY])
def name(request):
    """Each registered family's name, and the toy family's (registered for the test)."""
    if request.param == TOY:
        request.getfixturevalue("toy_family")
    return request.param


def _namespace(cls):
    """Where ``repr`` of a ``cls`` object evaluates: catalan's names and the class itself."""
    return {**vars(catalan), cls.__name__: cls}


def test_iterate_exhaustive(name):
    cls = FAMILIES[name]
    for n in range(MAX_N + 1):
        objs = list(catalan.iterate(name, n))
        assert len(objs) == catalan.count(name, n) == catalan.catalan_number(n)
        assert all(type(o) is cls and o.size == n for o in objs)
        assert all(a < b for a, b in pairwise(objs)), "not strictly increasing"
        if n <= 7:
            for o in objs:
                text = str(o)
                assert cls.parse(text) == o
                assert catalan.parse(name, text) == o
                assert eval(repr(o), _namespace(cls)) == o
                assert hash(cls.parse(text)) == hash(o)


def test_iterate_accepts_class(name):
    cls = FAMILIES[name]
    assert list(catalan.iterate(cls, 4)) == list(catalan.iterate(name, 4))


def test_validation_reconstructs_enumerated(name):
    """Rebuilding each object through its public validating constructors gives it back.

    ``parse(str(o))`` for every family, and the constructor from the data attributes where the
    family has one.
    """
    rebuild = {
        "dyck_path": lambda o: catalan.DyckPath(o.steps),
        "parentheses": lambda o: catalan.Parentheses(o.text),
        "lattice_path": lambda o: catalan.LatticePath(o.steps),
        "ordered_tree": lambda o: catalan.OrderedTree.from_preorder_degrees(o.preorder_degrees()),
        "binary_tree": lambda o: catalan.BinaryTree.from_code(o.code()),
        "triangulation": lambda o: catalan.Triangulation(o.size, o.diagonals),
        "lukasiewicz_word": lambda o: catalan.LukasiewiczWord(o.degrees),
        "noncrossing_partition": lambda o: catalan.NoncrossingPartition(o.blocks),
        "noncrossing_matching": lambda o: catalan.NoncrossingMatching(o.arcs),
        "avoiding_permutation": lambda o: catalan.AvoidingPermutation(o.values),
        "young_tableau": lambda o: catalan.YoungTableau(o.rows),
    }.get(name)
    for n in range(8):
        for o in catalan.iterate(name, n):
            assert type(o).parse(str(o)) == o
            if rebuild is not None:
                assert rebuild(o) == o


def test_trusted_constructor_inverts_the_code(name):
    """The one trusted-constructor convention: ``cls._from_trusted(obj._code()) == obj``."""
    cls = FAMILIES[name]
    for n in range(7):
        for o in catalan.iterate(name, n):
            rebuilt = cls._from_trusted(o._code())
            assert type(rebuilt) is cls and rebuilt == o and str(rebuilt) == str(o)


def test_immutable_and_copyable(name):
    obj = list(catalan.iterate(name, 3))[2]
    attr = next(a for k in type(obj).__mro__ for a in k.__dict__.get("__slots__", ()) if hasattr(obj, a))
    with pytest.raises(AttributeError, match="immutable"):
        setattr(obj, attr, None)
    with pytest.raises(AttributeError, match="immutable"):
        obj.new_attribute = 1
    assert copy.copy(obj) == obj and copy.deepcopy(obj) == obj
    assert pickle.loads(pickle.dumps(obj)) == obj


def test_no_cross_family_equality(name):
    obj = next(iter(catalan.iterate(name, 2)))
    others = [next(iter(catalan.iterate(m, 2))) for m in FAMILIES if m != name]
    assert all(obj != o for o in others)
    with pytest.raises(TypeError):
        _ = obj < others[0]


def test_text_round_trip_large(name):
    @given(for_family(name, max_size=200))
    def check(obj):
        cls = type(obj)
        assert cls.parse(str(obj)) == obj
        assert eval(repr(obj), _namespace(cls)) == obj

    check()


def _deep(name, n):
    """A size-n object of each family shaped to stress recursion: as deep as possible."""
    word = (1,) * n + (0,) * n
    return FAMILIES[name]._from_dyck_word(word)


def test_size_1e5_without_recursion(name):
    n = 100_000
    for word in ((1,) * n + (0,) * n, (1, 0) * n):
        obj = FAMILIES[name]._from_dyck_word(word)
        cls = type(obj)
        again = cls.parse(str(obj))
        assert again == obj and hash(again) == hash(obj) and not again < obj
        assert again.size == n


# -- bad input: each error names the position or value -----------------------------------------

@pytest.mark.parametrize("make, pattern", [
    (lambda: catalan.DyckPath((1, 2, 0)), r"step 1 is 2"),
    (lambda: catalan.DyckPath((1, 0, 0, 1)), r"below the axis at step 2"),
    (lambda: catalan.DyckPath((1, 1, 0)), r"ends at height 1"),
    (lambda: catalan.DyckPath((True, False)), r"step 0 is True"),
    (lambda: catalan.DyckPath.parse("1x0"), r"character 1 of '1x0' is 'x'"),
    (lambda: catalan.Parentheses("())("), r"unmatched '\)' at position 2"),
    (lambda: catalan.Parentheses("(a)"), r"character 1 of '\(a\)' is 'a'"),
    (lambda: catalan.Parentheses("(("), r"2 unmatched '\('"),
    (lambda: catalan.LatticePath("NEEN"), r"step 2 .* reaches \(2, 1\), below the diagonal"),
    (lambda: catalan.LatticePath("NNE"), r"ends at \(1, 2\)"),
    (lambda: catalan.LatticePath("NXE"), r"character 1 of 'NXE' is 'X'"),
    (lambda: catalan.OrderedTree.from_preorder_degrees([2, 0]), r"1 node\(s\) still expected"),
    (lambda: catalan.OrderedTree.from_preorder_degrees([1, -1]), r"entry 1 .* is -1"),
    (lambda: catalan.OrderedTree.from_preorder_degrees([]), r"empty"),
    (lambda: catalan.OrderedTree.from_preorder_degrees([0, 0]), r"complete tree after 1 entries"),
    (lambda: catalan.OrderedTree([1]), r"child 0 is 1"),
    (lambda: catalan.OrderedTree.parse("[[]"), r"1 unclosed"),
    (lambda: catalan.OrderedTree.parse("[]]"), r"unmatched '\]' at position 2"),
    (lambda: catalan.OrderedTree.parse("[x]"), r"character 1 of '\[x\]' is 'x'"),
    (lambda: catalan.OrderedTree.parse(""), r"empty text"),
    (lambda: catalan.BinaryTree(3), r"left child is 3"),
    (lambda: catalan.BinaryTree.parse("[.,.]]"), r"text after the tree ends, at position 5"),
    (lambda: catalan.BinaryTree.parse("[.;.]"), r"character 2 of '\[\.;\.\]' is ';'; expected ','"),
    (lambda: catalan.BinaryTree.parse(""), r"ends early: expected a subtree"),
    (lambda: catalan.BinaryTree.from_code((1, 0)), r"missing"),
    (lambda: catalan.BinaryTree.from_code((0, 0)), r"complete after 1 entries"),
    (lambda: catalan.Triangulation(3, [(0, 2), (0, 4)]), r"\(0, 4\) is a side"),
    (lambda: catalan.Triangulation(3, [(0, 2), (2, 0)]), r"0 <= i < j <= 4"),
    (lambda: catalan.Triangulation(3, [(0, 2), (0, 2)]), r"listed twice"),
    (lambda: catalan.Triangulation(3, [(0, 2)]), r"has 2 diagonals, got 1"),
    (lambda: catalan.Triangulation(4, [(0, 2), (1, 3), (0, 4)]), r"\(0, 2\) and \(1, 3\) cross"),
    (lambda: catalan.Triangulation(-1, []), r"size must be a non-negative integer, got -1"),
    (lambda: catalan.Triangulation.parse("0-2"), r"does not start with '<vertices>-gon:'"),
    (lambda: catalan.Triangulation.parse("5-gon: 0-2 03"), r"diagonal 1 of .* is '03'"),
    (lambda: catalan.LukasiewiczWord((1, 1)), r"1 node\(s\) still expected"),
    (lambda: catalan.LukasiewiczWord.parse("1,a,0"), r"entry 1 of '1,a,0' is 'a'"),
])
def test_bad_input_messages(make, pattern):
    with pytest.raises(catalan.InvalidObject, match=pattern) as info:
        make()
    assert isinstance(info.value, ValueError)


def test_each_family_has_its_error_class():
    classes = {cls.Invalid for cls in FAMILIES.values()}
    assert len(classes) == len(FAMILIES)
    assert all(issubclass(c, catalan.InvalidObject) for c in classes)


def test_parse_requires_str(name):
    with pytest.raises(TypeError, match="expects a str"):
        catalan.parse(name, 12)


# -- family-specific structure -------------------------------------------------------------------

def test_ordered_tree_children_and_networkx():
    for n in range(7):
        for t in catalan.OrderedTree.iterate(n):
            rebuilt = catalan.OrderedTree(t.children)
            assert rebuilt == t
            g = t.to_networkx()
            assert g.number_of_nodes() == n + 1 and g.number_of_edges() == n
            assert catalan.OrderedTree.from_networkx(g) == t
            degrees = t.preorder_degrees()
            assert len(degrees) == n + 1 and sum(degrees) == n and degrees[-1] == 0


def test_binary_tree_children_and_networkx():
    empty = catalan.BinaryTree.empty()
    assert empty.size == 0 and empty.is_empty and empty.left is None and empty.right is None
    assert catalan.BinaryTree(empty, empty) == catalan.BinaryTree()
    for n in range(7):
        for t in catalan.BinaryTree.iterate(n):
            if n:
                assert catalan.BinaryTree(t.left, t.right) == t
            g = t.to_networkx()
            assert g.number_of_nodes() == n
            assert catalan.BinaryTree.from_networkx(g) == t


def test_from_networkx_rejects_non_trees():
    import networkx as nx

    cycle = nx.DiGraph([(0, 1), (1, 0)])
    with pytest.raises(catalan.InvalidOrderedTree, match="not a rooted tree"):
        catalan.OrderedTree.from_networkx(cycle)
    with pytest.raises(catalan.InvalidBinaryTree, match="not a rooted tree"):
        catalan.BinaryTree.from_networkx(cycle)
    two_left = nx.DiGraph()
    two_left.add_edge(0, 1, side="left")
    two_left.add_edge(0, 2, side="left")
    with pytest.raises(catalan.InvalidBinaryTree, match="two left children"):
        catalan.BinaryTree.from_networkx(two_left)


def test_triangulation_structure():
    for n in range(8):
        for t in catalan.Triangulation.iterate(n):
            tris = t.triangles()
            assert len(tris) == n
            edges = {(i, j) for a, b, c in tris for i, j in ((a, b), (b, c), (a, c))}
            sides = {(k, k + 1) for k in range(n + 1)} | ({(0, n + 1)} if n else set())
            assert edges == set(t.diagonals) | sides or n == 0
            assert catalan.Triangulation.from_dual_code(t.dual_code()) == t


def test_lattice_points_stay_above_diagonal():
    for p in catalan.LatticePath.iterate(6):
        pts = p.points()
        assert pts[0] == (0, 0) and pts[-1] == (6, 6)
        assert all(y >= x for x, y in pts)


def test_dyck_hooks_are_order_isomorphisms(name):
    cls = FAMILIES[name]
    for n in range(8):
        objs = list(cls.iterate(n))
        words = [o._dyck_word() for o in objs]
        dyck = [d.steps for d in catalan.DyckPath.iterate(n)]
        assert words == (dyck if cls._dyck_order == 1 else dyck[::-1]), name
        assert [cls._from_dyck_word(w) for w in words] == objs
