"""The maps of a family onto itself: registry, verification and the defining properties, checked
against brute-force definitions for all small sizes."""

from collections import Counter
from itertools import combinations

import pytest
from hypothesis import given

import catalan
from catalan import AUTOMORPHISMS, Automorphism, DyckPath, NoncrossingPartition
from catalan.bijections import self_maps
from catalan.strategies import dyck_paths

SIZES = range(7)


# -- definitions, written from the literature independently of the code ------------------------
def area_sequence(path):
    """Row i from the bottom: whole cells between the N/E path and the diagonal."""
    x = y = 0
    out = []
    for s in path.steps:
        if s:
            out.append(y - x)  # the N step of row y + 1 starts at (x, y)
            y += 1
        else:
            x += 1
    return out


def area(path):
    return sum(area_sequence(path))


def dinv(path):
    a = area_sequence(path)
    return sum(1 for i, j in combinations(range(len(a)), 2) if a[i] == a[j] or a[i] == a[j] + 1)


def bounce(path):
    """Haglund's bounce path from (n, n): west to the top of an N step, south to the diagonal."""
    tops = []  # x of the k-th N step
    x = 0
    for s in path.steps:
        if s:
            tops.append(x)
        else:
            x += 1
    j, total = len(tops), 0
    while j > 0:
        j = tops[j - 1]
        total += j
    return total


def peaks(path):
    return sum(1 for a, b in zip(path.steps, path.steps[1:]) if a and not b)


# -- the registry and the verifier -------------------------------------------------------------
@pytest.mark.parametrize("name", list(AUTOMORPHISMS))
def test_every_map_is_verified_named_and_referenced(name):
    m = AUTOMORPHISMS[name]
    report = catalan.verify(7, [name])
    assert report.ok, report
    assert report.checks[0].source == report.checks[0].target == m.family
    assert m.convention and m.reference
    assert m.forward.__doc__ and "Reference" in m.forward.__doc__


def test_default_verification_covers_the_maps():
    names = {c.name for c in catalan.verify(3).checks}
    assert set(AUTOMORPHISMS) <= names


def test_verify_catches_a_wrong_order_and_a_non_bijection():
    # The reversal is an involution, not of order 3.
    wrong = Automorphism("rev3", "dyck_path", self_maps.dyck_path_reverse, self_maps.dyck_path_reverse,
                         order=3)
    failure = catalan.verify(4, [wrong]).failures[0].counterexample
    assert failure.check == "order" and failure.n == 3  # 1010 and 1100 are symmetric
    flat = Automorphism("flat", "dyck_path", lambda p: DyckPath((1, 0) * p.size), lambda p: p)
    assert catalan.verify(3, [flat]).failures[0].counterexample.check == "injective"


def test_register_and_unregister_a_map():
    m = Automorphism("my_reverse", "dyck_path", self_maps.dyck_path_reverse, self_maps.dyck_path_reverse,
                     order=2)
    catalan.register_automorphism(m)
    try:
        assert AUTOMORPHISMS["my_reverse"] is m
        assert catalan.verify(5, ["my_reverse"]).ok
        with pytest.raises(ValueError, match="already registered"):
            catalan.register_automorphism(m)
    finally:
        catalan.unregister_automorphism("my_reverse")
    assert "my_reverse" not in AUTOMORPHISMS
    with pytest.raises(ValueError, match="built-in"):
        catalan.unregister_automorphism("zeta")
    with pytest.raises(catalan.UnknownAutomorphism, match=r"choose one of .*zeta"):
        catalan.unregister_automorphism("zeta_map")
    with pytest.raises(ValueError, match="already registered"):
        catalan.register_automorphism(Automorphism("1L0R", "dyck_path", abs, abs))
    with pytest.raises(catalan.UnknownFamily):
        catalan.register_automorphism(Automorphism("x", "dyck", abs, abs))
    with pytest.raises(ValueError, match="order must be"):
        catalan.register_automorphism(Automorphism("x", "dyck_path", abs, abs, order=0))
    with pytest.raises(TypeError):
        catalan.register_automorphism("zeta")
    with pytest.raises(catalan.UnknownBijection, match="kreweras_complement"):
        catalan.verify(2, ["no_such_map"])


# -- the defining properties -------------------------------------------------------------------
@pytest.mark.parametrize("n", SIZES)
def test_zeta_sends_area_dinv_to_bounce_area(n):
    for path in DyckPath.iterate(n):
        image = catalan.zeta_map(path)
        assert (area(path), dinv(path)) == (bounce(image), area(image))


@pytest.mark.parametrize("n", range(8))
def test_qt_catalan_symmetry_through_the_definitions(n):
    # The oracle above is itself sound: (area, bounce) is symmetric and equals (dinv, area).
    paths = list(DyckPath.iterate(n))
    ab = Counter((area(p), bounce(p)) for p in paths)
    assert ab == Counter((b, a) for a, b in ab.elements())
    assert ab == Counter((dinv(p), area(p)) for p in paths)


@pytest.mark.parametrize("n", range(1, 9))
def test_lalanne_kreweras_exchanges_peaks(n):
    for path in DyckPath.iterate(n):
        assert peaks(catalan.lalanne_kreweras(path)) == n + 1 - peaks(path)


def test_dyck_reverse_preserves_area_and_mirrors_the_heights():
    for path in DyckPath.iterate(6):
        image = self_maps.dyck_path_reverse(path)
        assert image.heights() == path.heights()[::-1]
        assert area(image) == area(path)


def test_tree_mirrors_reverse_the_drawings():
    for tree in catalan.iterate("binary_tree", 5):
        image = self_maps.binary_tree_mirror(tree)
        assert str(image) == _swap_binary_text(str(tree))
    for tree in catalan.iterate("ordered_tree", 5):
        kids = [str(c) for c in tree.children]
        assert [str(self_maps.ordered_tree_mirror(c)) for c in reversed(tree.children)] == [
            str(c) for c in self_maps.ordered_tree_mirror(tree).children]
        assert len(kids) == self_maps.ordered_tree_mirror(tree).degree


def _swap_binary_text(text):
    """Mirror a binary tree's text form by parsing it into nested lists (small trees only)."""
    tree = catalan.BinaryTree.parse(text)

    def mirror(t):
        if t is None or t.is_empty:
            return "."
        return f"[{mirror(t.right)},{mirror(t.left)}]"

    return mirror(tree)


def test_large_objects_do_not_recurse():
    path = DyckPath((1,) * 50_000 + (0,) * 50_000)
    assert catalan.zeta_map(path) == DyckPath((1, 0) * 50_000)
    assert self_maps.zeta_map_inverse(catalan.zeta_map(path)) == path
    comb = catalan.BinaryTree.parse("[" * 20_000 + "." + ",.]" * 20_000)
    assert self_maps.binary_tree_mirror(self_maps.binary_tree_mirror(comb)) == comb
    deep = catalan.OrderedTree.from_preorder_degrees((1,) * 30_000 + (0,))
    assert self_maps.ordered_tree_mirror(deep) == deep


# -- the Kreweras complement against its definition --------------------------------------------
def _crossing(blocks):
    owner = {x: k for k, b in enumerate(blocks) for x in b}
    return any(owner[a] == owner[c] != owner[b] == owner[d]
               for a, b, c, d in combinations(sorted(owner), 4))


def _refines(p, q):
    owner = {x: k for k, b in enumerate(q.blocks) for x in b}
    return all(len({owner[x] for x in b}) == 1 for b in p.blocks)


@pytest.mark.parametrize("n", range(1, 7))
def test_kreweras_complement_is_the_coarsest_noncrossing_complement(n):
    partitions = list(NoncrossingPartition.iterate(n))
    for p in partitions:
        # i at position 2i - 1, i' at position 2i on the circle.
        mine = [tuple(2 * x - 1 for x in b) for b in p.blocks]
        fits = [q for q in partitions if not _crossing(mine + [tuple(2 * x for x in b) for b in q.blocks])]
        coarsest = [q for q in fits if all(_refines(r, q) for r in fits)]
        k = catalan.kreweras_complement(p)
        assert coarsest == [k]
        assert p.num_blocks + k.num_blocks == n + 1
        rotated = NoncrossingPartition([[(x - 2) % n + 1 for x in b] for b in p.blocks])
        assert catalan.kreweras_complement(k) == rotated


# -- area sequences ----------------------------------------------------------------------------
def _area_sequences(n):
    """Every a with a_1 = 0 and 0 <= a_{i+1} <= a_i + 1, by brute force over all words."""
    from itertools import product

    return [a for a in product(range(n), repeat=n)
            if (not n or a[0] == 0) and all(a[i + 1] <= a[i] + 1 for i in range(n - 1))]


@pytest.mark.parametrize("n", SIZES)
def test_area_sequences_are_in_bijection_with_dyck_paths(n):
    sequences = _area_sequences(n)
    assert len(sequences) == catalan.catalan_number(n)
    images = {catalan.area_sequence_to_dyck_path(a) for a in sequences}
    assert images == set(DyckPath.iterate(n))
    for path in DyckPath.iterate(n):
        a = catalan.dyck_path_to_area_sequence(path)
        assert list(a) == area_sequence(path)
        assert catalan.area_sequence_to_dyck_path(a) == path


@pytest.mark.parametrize(("bad", "message"), [
    ([1], "entry 0 of the area sequence (1,) is 1; it must lie in 0..0 (the first entry is 0)"),
    ([0, 1, 3], "entry 2 of the area sequence (0, 1, 3) is 3; it must lie in 0..2"),
    ([0, -1], "entry 1 of the area sequence (0, -1) is -1"),
    ([0, 1.0], "entry 1 of the area sequence (0, 1.0) is 1.0; entries are integers"),
])
def test_bad_area_sequences_are_named(bad, message):
    with pytest.raises(catalan.InvalidAreaSequence) as info:
        catalan.area_sequence_to_dyck_path(bad)
    assert message in str(info.value)
    assert isinstance(info.value, catalan.InvalidDyckPath)


@given(path=dyck_paths(20, 80))
def test_maps_round_trip_for_larger_sizes(path):
    z = catalan.zeta_map(path)
    assert self_maps.zeta_map_inverse(z) == path
    assert (area(path), dinv(path)) == (bounce(z), area(z))
    assert catalan.lalanne_kreweras(catalan.lalanne_kreweras(path)) == path
    partition = catalan.convert(path, "noncrossing_partition")
    k = catalan.kreweras_complement(partition)
    assert self_maps.kreweras_complement_inverse(k) == partition
    assert partition.num_blocks + k.num_blocks == path.size + 1
