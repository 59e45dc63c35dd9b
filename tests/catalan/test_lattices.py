"""The Tamari, Stanley and Kreweras lattices: the lattice axioms exhaustively for n <= 6 (meet
and join against the brute-force bounds of the transitive closure), the orders against their
definitions, and the interval counts against the formulas of the literature."""

from math import comb, factorial

import networkx as nx
import pytest
from hypothesis import given
from hypothesis import strategies as st

import catalan
from catalan import lattices as L
from catalan.bijections import self_maps
from catalan.strategies import for_family

NAMES = list(L.LATTICES)


def _closure_bits(graph):
    """``down[x]``: bit set of the elements <= x, by reachability in the Hasse diagram."""
    nodes = list(graph)
    index = {v: i for i, v in enumerate(nodes)}
    down = {}
    for v in nx.topological_sort(graph):
        bits = 1 << index[v]
        for u in graph.predecessors(v):
            bits |= down[u]
        down[v] = bits
    return nodes, index, down


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("n", range(7))
def test_lattice_axioms(name, n):
    spec = L.LATTICES[name]
    graph = L.lattice(name, n)
    assert graph.number_of_nodes() == catalan.catalan_number(n)
    nodes, index, down = _closure_bits(graph)
    up = {v: sum(1 << index[u] for u in nodes if down[u] >> index[v] & 1) for v in nodes}
    # z is the greatest lower bound of x and y iff its down-set is their common down-set.
    by_down = {bits: z for z, bits in down.items()}
    by_up = {bits: z for z, bits in up.items()}
    assert len(by_down) == len(by_up) == len(nodes)
    for x in nodes:
        for y in nodes:
            assert spec.leq(x, y) == bool(down[y] >> index[x] & 1)
        for y in nodes:
            if index[y] < index[x]:
                continue
            glb = by_down.get(down[x] & down[y])
            lub = by_up.get(up[x] & up[y])
            assert glb is not None and glb == spec.meet(x, y) == spec.meet(y, x), (x, y)
            assert lub is not None and lub == spec.join(x, y) == spec.join(y, x), (x, y)


@pytest.mark.parametrize("name", NAMES)
def test_hasse_diagram_edges_are_the_covers(name):
    # An edge x -> y must be a cover: x < y with nothing strictly between (checked on n = 5).
    spec = L.LATTICES[name]
    graph = L.lattice(name, 5)
    closure = nx.transitive_closure_dag(graph)
    for x, y in graph.edges:
        assert spec.leq(x, y) and x != y
        assert not any(closure.has_edge(x, z) and closure.has_edge(z, y) for z in graph)
    assert graph.graph == {"name": name, "family": spec.family, "n": 5}
    bottom = [v for v in graph if graph.in_degree(v) == 0]
    top = [v for v in graph if graph.out_degree(v) == 0]
    assert len(bottom) == len(top) == 1


def test_tamari_is_rotation_order_and_extremes():
    graph = catalan.tamari_lattice(4)
    bottom = next(v for v in graph if graph.in_degree(v) == 0)
    top = next(v for v in graph if graph.out_degree(v) == 0)
    assert str(bottom) == "[[[[.,.],.],.],.]" and str(top) == "[.,[.,[.,[.,.]]]]"
    # every cover is one right rotation: the Dyck words of 1R0L... simply the edge count is
    # (n-1)C_n/2 and each edge changes one right-subtree size
    for x, y in graph.edges:
        a, b = L.tamari_right_sizes(x), L.tamari_right_sizes(y)
        assert sum(u != v for u, v in zip(a, b)) == 1


def _right_sizes_by_recursion(code, i=0):
    """``(sizes in in-order, subtree size, end)`` of the subtree whose code starts at ``i``."""
    if not code[i]:
        return [], 0, i + 1
    left, lsize, j = _right_sizes_by_recursion(code, i + 1)
    right, rsize, k = _right_sizes_by_recursion(code, j)
    return [*left, rsize, *right], lsize + rsize + 1, k


def test_tamari_right_sizes_match_the_recursive_definition():
    for n in range(8):
        for tree in catalan.BinaryTrees(n):
            assert L.tamari_right_sizes(tree) == tuple(_right_sizes_by_recursion(tree.code())[0])
    tree = catalan.BinaryTrees(300).random(rng=1)
    assert L.tamari_right_sizes(tree) == tuple(_right_sizes_by_recursion(tree.code())[0])


@pytest.mark.parametrize("n", range(1, 8))
def test_tamari_counts(n):
    graph = catalan.tamari_lattice(n)
    assert 2 * graph.number_of_edges() == (n - 1) * catalan.catalan_number(n)
    chapoton = 2 * factorial(4 * n + 1) // (factorial(n + 1) * factorial(3 * n + 2))
    assert catalan.count_intervals(graph) == chapoton


@pytest.mark.parametrize("n", range(1, 8))
def test_stanley_and_kreweras_interval_counts(n):
    stanley = (6 * factorial(2 * n) * factorial(2 * n + 2)
               // (factorial(n) * factorial(n + 1) * factorial(n + 2) * factorial(n + 3)))
    assert catalan.count_intervals(catalan.stanley_lattice(n)) == stanley
    assert catalan.count_intervals(catalan.kreweras_lattice(n)) == comb(3 * n, n) // (2 * n + 1)


def test_orders_match_their_definitions():
    for p in catalan.iterate("dyck_path", 4):
        for q in catalan.iterate("dyck_path", 4):
            assert L.stanley_leq(p, q) == all(a <= b for a, b in zip(p.heights(), q.heights()))
    for a in catalan.iterate("noncrossing_partition", 4):
        for b in catalan.iterate("noncrossing_partition", 4):
            expected = all(any(set(x) <= set(y) for y in b.blocks) for x in a.blocks)
            assert L.kreweras_leq(a, b) == expected


def test_anti_automorphisms():
    # The mirror reverses Tamari, the Kreweras complement reverses refinement.
    trees = list(catalan.iterate("binary_tree", 4))
    for s in trees:
        for t in trees:
            assert L.tamari_leq(s, t) == L.tamari_leq(self_maps.binary_tree_mirror(t),
                                                     self_maps.binary_tree_mirror(s))
    parts = list(catalan.iterate("noncrossing_partition", 4))
    for a in parts:
        for b in parts:
            assert L.kreweras_leq(a, b) == L.kreweras_leq(catalan.kreweras_complement(b),
                                                         catalan.kreweras_complement(a))


def test_meet_and_join_work_on_large_objects():
    n = 20_000
    left_comb = catalan.BinaryTree.parse("[" * n + "." + ",.]" * n)
    right_comb = self_maps.binary_tree_mirror(left_comb)
    assert L.tamari_meet(left_comb, right_comb) == left_comb
    assert L.tamari_join(left_comb, right_comb) == right_comb
    low = catalan.DyckPath((1, 0) * n)
    high = catalan.DyckPath((1,) * n + (0,) * n)
    assert L.stanley_join(low, high) == high and L.stanley_meet(low, high) == low


def test_bad_input():
    with pytest.raises(L.UnknownLattice, match="choose one of kreweras, stanley, tamari"):
        L.lattice("tamary", 3)
    with pytest.raises(L.LatticeTooLarge, match="up to n = 11"):
        L.lattice("tamari", 12)
    with pytest.raises(ValueError, match="non-negative"):
        L.lattice("stanley", -1)
    with pytest.raises(L.SizeMismatch, match="sizes 2 and 3"):
        L.stanley_meet(catalan.DyckPath.parse("1010"), catalan.DyckPath.parse("101010"))
    with pytest.raises(catalan.WrongFamily, match="takes a BinaryTree, got DyckPath"):
        L.tamari_join(catalan.BinaryTree.parse("[.,.]"), catalan.DyckPath.parse("10"))
    with pytest.raises(ValueError, match="cycle"):
        L.count_intervals(nx.DiGraph([(0, 1), (1, 0)]))


@pytest.mark.parametrize("name", NAMES)
@given(data=st.data())
def test_meet_and_join_laws_for_larger_sizes(name, data):
    # Property check beyond exhaustive sizes: bounds, absorption and leq <-> meet agreement.
    spec = L.LATTICES[name]
    n = data.draw(st.integers(7, 40), label="n")
    x, y, z = (data.draw(for_family(spec.family, n, n)) for _ in range(3))
    meet, join = spec.meet(x, y), spec.join(x, y)
    assert spec.leq(meet, x) and spec.leq(meet, y) and spec.leq(x, join) and spec.leq(y, join)
    assert spec.meet(x, join) == x and spec.join(x, meet) == x
    assert spec.leq(x, y) == (meet == x) == (join == y)
    if spec.leq(z, x) and spec.leq(z, y):
        assert spec.leq(z, meet)
    assert spec.meet(spec.meet(x, y), z) == spec.meet(x, spec.meet(y, z))
    for cover in spec.covers(x):
        assert spec.leq(x, cover) and cover != x


def _stanley_down_covers(p):
    return [q for q in catalan.iterate("dyck_path", p.size) if p in L.LATTICES["stanley"].covers(q)]


def test_register_a_lattice():
    # The dual of the Stanley lattice, registered like a user's: lattice() builds it.
    dual = L.Lattice("stanley_dual", "dyck_path", lambda p, q: L.stanley_leq(q, p),
                     L.stanley_join, L.stanley_meet, _stanley_down_covers)
    L.register_lattice(dual)
    try:
        graph = L.lattice("stanley_dual", 4)
        assert nx.utils.graphs_equal(graph, nx.DiGraph(catalan.stanley_lattice(4).reverse(),
                                                       **graph.graph))
        with pytest.raises(ValueError, match="already registered"):
            L.register_lattice(dual)
    finally:
        L.unregister_lattice("stanley_dual")
    assert "stanley_dual" not in L.LATTICES
    with pytest.raises(ValueError, match="built-in"):
        L.unregister_lattice("tamari")
    with pytest.raises(L.UnknownLattice):
        L.unregister_lattice("stanley_dual")
    with pytest.raises(TypeError):
        L.register_lattice("tamari")
    with pytest.raises(catalan.UnknownFamily):
        L.register_lattice(L.Lattice("x", "dyck", abs, abs, abs, abs))
