"""The bijection graph: exhaustive verification, conventions checked against independent
definitions, hypothesis round trips, size 10^5, broken bijections and bad routes."""

import itertools

import networkx as nx
import numpy as np
import pytest
from hypothesis import given

import catalan
from catalan import BIJECTIONS, FAMILIES, Bijection, DyckPath
from catalan.bijections import InvalidRoute, UnknownBijection, VerificationError
from catalan.strategies import for_family

NAMES = list(BIJECTIONS)
REQUIRED = {
    ("dyck_path", "parentheses"), ("dyck_path", "lattice_path"), ("ordered_tree", "dyck_path"),
    ("ordered_tree", "lukasiewicz_word"), ("ordered_tree", "binary_tree"),
    ("binary_tree", "dyck_path"), ("triangulation", "binary_tree"),
    ("dyck_path", "noncrossing_matching"), ("dyck_path", "young_tableau"),
    ("dyck_path", "noncrossing_partition"), ("avoiding_permutation", "dyck_path"),
}


# -- the registry and the graph ---------------------------------------------------------------
def test_required_bijections_exist_and_are_documented():
    pairs = {(b.source, b.target) for b in BIJECTIONS.values()}
    assert pairs >= REQUIRED
    assert {"1L0R", "1R0L"} <= set(BIJECTIONS)
    for b in BIJECTIONS.values():
        assert b.convention and b.reference and b.forward.__doc__ and b.inverse.__doc__
        assert ">>>" in b.forward.__doc__ and ">>>" in b.inverse.__doc__


def test_graph_has_every_family_and_both_directions():
    graph = catalan.bijection_graph()
    assert isinstance(graph, nx.DiGraph)
    assert set(graph.nodes) == set(FAMILIES)
    assert nx.is_strongly_connected(graph)
    defaults = graph.edge_subgraph([(u, v) for u, v, d in graph.edges(data="default") if d])
    assert set(defaults.nodes) == set(FAMILIES) and nx.is_strongly_connected(defaults)
    for b in BIJECTIONS.values():
        forward = graph.edges[b.source, b.target]
        backward = graph.edges[b.target, b.source]
        assert b.name in forward["names"] and b.name in backward["names"]
        assert forward["name"] == backward["name"]
        assert forward["cost"] > 0
    assert graph.edges["binary_tree", "dyck_path"]["direction"] == "forward"
    assert graph.edges["dyck_path", "binary_tree"]["direction"] == "inverse"
    graph.remove_node("dyck_path")  # a copy: the registry is untouched
    assert "dyck_path" in catalan.bijection_graph()


def test_every_family_reaches_every_other():
    for a in FAMILIES:
        obj = list(catalan.iterate(a, 4))[7]
        for b in FAMILIES:
            image = catalan.convert(obj, b)
            assert type(image) is FAMILIES[b] and image.size == 4
            assert catalan.convert(image, a) == obj


def test_register_bijection_rejects_bad_entries():
    b = BIJECTIONS["contour"]
    with pytest.raises(ValueError, match="already registered"):
        catalan.register_bijection(b)
    clone = Bijection("contour_again", b.source, b.target, b.forward, b.inverse)
    with pytest.raises(ValueError, match="'contour' is already the default"):
        catalan.register_bijection(clone)
    with pytest.raises(ValueError, match="unknown family 'trees'"):
        catalan.register_bijection(Bijection("x", "trees", "dyck_path", b.forward, b.inverse))
    with pytest.raises(ValueError, match="maps 'dyck_path' to itself"):
        catalan.register_bijection(Bijection("x", "dyck_path", "dyck_path", id, id))
    with pytest.raises(TypeError, match="expects a Bijection"):
        catalan.register_bijection("contour")
    assert "contour_again" not in BIJECTIONS and "x" not in BIJECTIONS


def test_bijection_object():
    b = BIJECTIONS["stack_sorting"]
    perm = catalan.AvoidingPermutation((2, 1, 3))
    assert b(perm) == b.forward(perm)
    r = b.reversed()
    assert (r.source, r.target, r.name) == ("dyck_path", "avoiding_permutation", "stack_sorting")
    assert r(b(perm)) == perm


def test_draw_bijection_graph():
    import matplotlib.pyplot as plt

    ax = catalan.draw_bijection_graph()
    try:
        assert ax.get_title() == "The bijection graph"
        texts = {t.get_text() for t in ax.texts}
        assert any("1L0R" in t for t in texts) and any("dyck" in t for t in texts)
    finally:
        plt.close(ax.figure)


# -- exhaustive verification -------------------------------------------------------------------
def test_verify_8_passes_for_every_bijection():
    """Every bijection and automorphism on all 2,056 objects of sizes 0..8 (n = 9 costs four
    times as much, 20.9 s against 5.6 s of CPU; the round trips below reach n = 250 and 10^5)."""
    report = catalan.verify(8, raise_on_failure=True)
    assert report.ok and not report.failures
    assert {c.name for c in report.checks} == set(BIJECTIONS) | set(catalan.AUTOMORPHISMS)
    total = sum(catalan.catalan_number(n) for n in range(9))
    assert all(c.objects == total for c in report.checks)
    assert "all passed" in str(report)


def _broken(name, forward, inverse, source="dyck_path", target="parentheses"):
    return Bijection(name, source, target, forward, inverse)


_paren = catalan.Parentheses._from_trusted
_to_paren = BIJECTIONS["parentheses"].forward
_from_paren = BIJECTIONS["parentheses"].inverse


@pytest.mark.parametrize("bijection, n, check, first", [
    # not injective: every path goes to ()()...()
    (_broken("flat", lambda p: _paren("()" * p.size), _from_paren), 2, "injective", "1100"),
    # invalid images, built with the unvalidating factory
    (_broken("closing_first", lambda p: _paren(")(" * p.size), _from_paren), 1, "valid image", "10"),
    # the wrong size
    (_broken("shrink", lambda p: _paren("()" * (p.size // 2)), _from_paren), 1, "valid image", "10"),
    # a bijection with a wrong inverse
    (_broken("mirror_inverse", _to_paren, lambda q: DyckPath(tuple(reversed(
        [1 - s for s in _from_paren(q).steps])))), 3, "round trip", "101100"),
    # a map that raises on a particular object
    (_broken("fragile", lambda p: _to_paren(p) if p.steps != (1, 1, 0, 0) else 1 / 0, _from_paren),
     2, "raised", "1100"),
])
def test_verify_reports_first_counterexample(bijection, n, check, first):
    report = catalan.verify(5, [bijection])
    assert not report.ok
    (failure,) = report.failures
    ce = failure.counterexample
    assert (ce.bijection, ce.n, ce.check) == (bijection.name, n, check)
    assert str(ce.obj) == first
    assert bijection.name in str(report) and "FAILED" in str(report)
    with pytest.raises(VerificationError, match=f"{bijection.name} at n = {n}: {check}"):
        catalan.verify(5, [bijection], raise_on_failure=True)


def test_verify_reports_missed_target():
    # An injective map into a family whose count is wrong cannot be onto: emulate one by a
    # source that enumerates too few objects.
    class Half(catalan.DyckPath):
        __slots__ = ()

        @classmethod
        def iterate(cls, n):
            return (p for p in catalan.DyckPath.iterate(n) if p.steps[:2] != (1, 1))

    import catalan.families._registry as registry

    bijection = Bijection("half", "dyck_path", "parentheses", _to_paren, _from_paren)
    with pytest.MonkeyPatch.context() as patch:
        patch.setitem(registry.FAMILIES.entries, "dyck_path", Half)
        report = catalan.verify(3, [bijection])
    ce = report.failures[0].counterexample
    assert (ce.n, ce.check) == (2, "onto") and str(ce.obj) == "(())"


def test_verify_bad_arguments():
    with pytest.raises(UnknownBijection, match="unknown bijection 'LR'; choose one of 1L0R, 1R0L"):
        catalan.verify(3, ["LR"])
    with pytest.raises(ValueError, match="max_n must be a non-negative integer"):
        catalan.verify(-1)


# -- conventions, against independent definitions ---------------------------------------------
def _ref_1l0r(tree):
    if tree is None or tree.is_empty:
        return ()
    return (1, *_ref_1l0r(tree.left), 0, *_ref_1l0r(tree.right))


def _ref_1r0l(tree):
    if tree is None or tree.is_empty:
        return ()
    return (1, *_ref_1r0l(tree.right), 0, *_ref_1r0l(tree.left))


def _ref_contour(tree):
    out = []
    for child in tree.children:
        out += [1, *_ref_contour(child), 0]
    return tuple(out)


def test_binary_tree_words_follow_their_decompositions():
    for n in range(7):
        for t in catalan.BinaryTree.iterate(n):
            assert BIJECTIONS["1L0R"](t).steps == _ref_1l0r(t)
            assert BIJECTIONS["1R0L"](t).steps == _ref_1r0l(t)


def test_contour_is_the_depth_first_walk():
    for n in range(7):
        for t in catalan.OrderedTree.iterate(n):
            assert BIJECTIONS["contour"](t).steps == _ref_contour(t)


def test_rotation_is_first_child_next_sibling():
    for n in range(1, 7):
        for t in catalan.OrderedTree.iterate(n):
            g = t.to_networkx()
            children = {v: sorted(g.successors(v), key=lambda c: g.edges[v, c]["position"])
                        for v in g}
            first_child = {v: kids[0] for v, kids in children.items() if kids}
            next_sibling = {a: b for kids in children.values() for a, b in itertools.pairwise(kids)}
            b = catalan.convert(t, "binary_tree", via="rotation")
            # binary nodes in preorder are the non-root ordered nodes in preorder
            edges = {(u + 1, v + 1, side) for u, v, side in b.to_networkx().edges(data="side")}
            expected = {(u, v, "left") for u, v in first_child.items() if u != 0}
            expected |= {(u, v, "right") for u, v in next_sibling.items()}
            assert edges == expected


def test_dual_tree_subtrees_are_the_sub_polygons():
    for n in range(1, 7):
        for tri in catalan.Triangulation.iterate(n):
            tree = BIJECTIONS["dual_tree"](tri)
            code = tree.code()
            from catalan.families._preorder import subtree_ends

            ends = subtree_ends(code, binary=True)
            nodes = [p for p, b in enumerate(code) if b]
            for (i, k, j), p in zip(tri.triangles(), nodes):
                left = (ends[p + 1] - p - 2) // 2
                right = (ends[p] - ends[p + 1] - 1) // 2
                assert (k - i - 1, j - k - 1) == (left, right)


def _heights(steps):
    h = [0]
    for s in steps:
        h.append(h[-1] + (1 if s else -1))
    return h


def test_arcs_join_matching_steps():
    for n in range(7):
        for p in DyckPath.iterate(n):
            h = _heights(p.steps)
            for i, j in BIJECTIONS["arcs"](p).arcs:
                assert p.steps[i - 1] == 1 and p.steps[j - 1] == 0
                assert h[j] == h[i - 1] and min(h[i:j]) > h[i - 1]


def test_rows_are_up_and_down_positions():
    for p in DyckPath.iterate(6):
        top, bottom = BIJECTIONS["rows"](p).rows
        assert top == tuple(i + 1 for i, s in enumerate(p.steps) if s)
        assert bottom == tuple(i + 1 for i, s in enumerate(p.steps) if not s)


def test_biane_blocks_are_the_descending_runs():
    for n in range(1, 8):
        for p in DyckPath.iterate(n):
            runs = [len(r) for r in "".join(map(str, p.steps)).split("1") if r]
            blocks = BIJECTIONS["biane"](p).blocks
            assert sorted(len(b) for b in blocks) == sorted(runs)
            # the block closed by each run of downs ends at the element of the peak before it
            ups = 0
            maxima = []
            for k, s in enumerate(p.steps):
                ups += s
                if s and p.steps[k + 1] == 0:
                    maxima.append(ups)
            assert sorted(b[-1] for b in blocks) == maxima


def _stack_sort(values):
    stack, out, word = [], [], []
    for x in values:
        while stack and stack[-1] < x:
            out.append(stack.pop())
            word.append(0)
        stack.append(x)
        word.append(1)
    while stack:
        out.append(stack.pop())
        word.append(0)
    return out, tuple(word)


def test_stack_sorting_is_the_push_pop_word():
    for n in range(8):
        for perm in catalan.AvoidingPermutation.iterate(n):
            out, word = _stack_sort(perm.values)
            assert out == sorted(perm.values)
            assert BIJECTIONS["stack_sorting"](perm).steps == word


def test_parque_heights_gives_the_column_heights():
    for w in catalan.LukasiewiczWord.iterate(6):
        pts = BIJECTIONS["parque_heights"](w).points()
        tops = {}
        for x, y in pts:
            tops[x] = max(tops.get(x, 0), y)
        assert [tops[x] for x in range(6)] == list(np.cumsum(w.degrees[:-1]))


# -- hypothesis round trips up to size 300, and size 10^5 -------------------------------------
@pytest.mark.parametrize("min_size", [0, 250])
@pytest.mark.parametrize("name", NAMES)
def test_round_trips_hypothesis(name, min_size):
    b = BIJECTIONS[name]

    @given(for_family(b.source, min_size, 300), for_family(b.target, min_size, 300))
    def check(x, y):
        image = b.forward(x)
        assert type(image).parse(str(image)) == image and image.size == x.size
        assert b.inverse(image) == x
        back = b.inverse(y)
        assert type(back).parse(str(back)) == back
        assert b.forward(back) == y

    check()


def _random_dyck_word(n, rng):
    steps = np.array([1] * n + [0] * (n + 1))
    rng.shuffle(steps)
    heights = np.cumsum(np.where(steps == 1, 1, -1))
    cut = int(np.argmin(heights)) + 1  # cycle lemma: rotate after the first lowest point
    word = np.concatenate([steps[cut:], steps[:cut]])[:-1]
    return tuple(int(s) for s in word)


@pytest.mark.parametrize("name", NAMES)
def test_round_trip_size_1e5(name):
    b = BIJECTIONS[name]
    n = 100_000
    for word in (_random_dyck_word(n, np.random.default_rng(2026)), (1,) * n + (0,) * n):
        x = FAMILIES[b.source]._from_dyck_word(word)
        y = b.forward(x)
        assert y.size == n and b.inverse(y) == x


# -- convert and its bad input ----------------------------------------------------------------
def test_convert_examples_and_routes():
    t = catalan.BinaryTree.parse("[[.,.],.]")
    assert str(catalan.convert(t, "dyck_path")) == "1100"
    assert str(catalan.convert(t, catalan.DyckPath, via="1R0L")) == "1010"
    assert str(catalan.convert(t, "dyck_path", via=["1R0L"])) == "1010"
    assert catalan.convert(t, "binary_tree") is t
    p = DyckPath.parse("110100")
    assert str(catalan.convert(p, "noncrossing_partition")) == "{1,3},{2}"
    assert str(catalan.convert(p, "young_tableau")) == "1 2 4 / 3 5 6"
    # through ordered trees, the rotation and then the contour: the same as 1L0R
    for tree in catalan.BinaryTree.iterate(6):
        assert catalan.convert(tree, "dyck_path", via="ordered_tree") == \
            catalan.convert(tree, "dyck_path")
    # the default route is the cheapest one
    graph = catalan.bijection_graph()
    for a in FAMILIES:
        for b in FAMILIES:
            steps = catalan.route(a, b)
            cost = sum(graph.edges[u, v]["cost"] for _, u, v in steps)
            best = nx.shortest_path_length(graph.edge_subgraph(
                [(u, v) for u, v, d in graph.edges(data="default") if d]), a, b, weight="cost")
            assert cost == pytest.approx(best)


def test_convert_bad_input():
    t = catalan.BinaryTree.parse("[[.,.],.]")
    with pytest.raises(ValueError, match="unknown family 'tree'; choose one of area_sequence, avoiding_123_permutation"):
        catalan.convert(t, "tree")
    with pytest.raises(InvalidRoute, match=r"unknown route step .LR.; a step is a family .*1L0R"):
        catalan.convert(t, "dyck_path", via="LR")
    with pytest.raises(InvalidRoute, match="no bijection joins 'binary_tree' and 'young_tableau'; "
                                           "from 'binary_tree' one can go to: dyck_path, "
                                           "ordered_forest, ordered_tree, segner_bracketing, "
                                           "triangulation"):
        catalan.convert(t, "dyck_path", via=["young_tableau"])
    with pytest.raises(InvalidRoute, match="'stack_sorting' joins 'avoiding_permutation' and "
                                           "'dyck_path'; it cannot be applied to a 'binary_tree'"):
        catalan.convert(t, "dyck_path", via="stack_sorting")
    with pytest.raises(InvalidRoute, match="no bijection joins 'dyck_path' and 'triangulation'"):
        catalan.convert(t, "triangulation", via="1L0R")
    with pytest.raises(InvalidRoute, match="route step must be a family or bijection name"):
        catalan.convert(t, "dyck_path", via=[3])
    with pytest.raises(TypeError, match="convert expects an object of a registered family"):
        catalan.convert("[[.,.],.]", "dyck_path")
    assert issubclass(InvalidRoute, ValueError) and issubclass(UnknownBijection, ValueError)


def test_docs_page_lists_every_bijection_and_claim():
    from pathlib import Path

    page = (Path(__file__).resolve().parents[2] / "docs" / "bijections.rst").read_text()
    # the table of bijections is built from BIJECTIONS by this directive (docs/conf.py)
    assert "\n.. bijection-table::\n" in page
    # the claims' table is the docstring of catalan.statistics.carried (checked in
    # test_statistics.py), rendered in the statistics tutorial
    tutorial = (Path(__file__).resolve().parents[2] / "docs" / "tutorials" / "statistics.rst").read_text()
    assert ".. automodule:: catalan.statistics.carried" in tutorial


def test_convert_fast_path_agrees_with_routes():
    p = DyckPath.parse("11011000")
    for target in list(FAMILIES) + list(FAMILIES.values()):
        first = catalan.convert(p, target)  # fills the cache
        again = catalan.convert(p, target)  # served by it
        name = target if isinstance(target, str) else target.family
        steps = catalan.route("dyck_path", name)
        expected = p
        for bname, u, _ in steps:
            b = BIJECTIONS[bname]
            expected = b.forward(expected) if b.source == u else b.inverse(expected)
        assert first == again == expected
    with pytest.raises(ValueError, match="unknown family"):
        catalan.convert(p, ["dyck_path"])
