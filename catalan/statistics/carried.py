"""Which named bijection carries which statistic to which: the table :data:`CARRIED`.

A claim says that ``bijection`` maps every object of size ``n >= min_n`` whose source statistic
is x to an object whose target statistic is ``x`` ("equal"), ``n - x``, ``x + n``,
``n - 1 - x`` or ``x - 1``. The test suite checks every row exhaustively for small sizes (and
that a claim with ``min_n > 0`` fails below it). Chains of claims carry distributions and
generating functions from one family to another (:func:`carried_from`).

=====================  =========================================  =========================================  =========  =======
bijection              source statistic                           target statistic                           relation   sizes
=====================  =========================================  =========================================  =========  =======
``contour``            ordered_tree.leaves                        dyck_path.peaks                            equal      n >= 1
``contour``            ordered_tree.root_degree                   dyck_path.returns                          equal      n >= 0
``contour``            ordered_tree.height                        dyck_path.height                           equal      n >= 0
``contour``            ordered_tree.path_length                   dyck_path.area                             x - n      n >= 0
``contour``            ordered_tree.leftmost_depth                dyck_path.initial_rises                    equal      n >= 0
``contour``            ordered_tree.root_leaves                   dyck_path.hills                            equal      n >= 0
``preorder_degrees``   ordered_tree.leaves                        lukasiewicz_word.zeros                     equal      n >= 0
``preorder_degrees``   ordered_tree.root_degree                   lukasiewicz_word.root_degree               equal      n >= 0
``preorder_degrees``   ordered_tree.max_degree                    lukasiewicz_word.max_entry                 equal      n >= 0
``preorder_degrees``   ordered_tree.unary_nodes                   lukasiewicz_word.ones                      equal      n >= 0
``rotation``           ordered_tree.leaves                        binary_tree.left_children                  n - x      n >= 1
``rotation``           ordered_tree.root_degree                   binary_tree.right_branch                   equal      n >= 0
``rotation``           ordered_tree.leftmost_depth                binary_tree.left_branch                    equal      n >= 0
``1L0R``               binary_tree.left_children                  dyck_path.peaks                            n - x      n >= 0
``1L0R``               binary_tree.right_children                 dyck_path.valleys                          equal      n >= 0
``1L0R``               binary_tree.left_branch                    dyck_path.initial_rises                    equal      n >= 0
``1L0R``               binary_tree.right_branch                   dyck_path.returns                          equal      n >= 0
``1L0R``               binary_tree.canopy_zeros                   dyck_path.double_rises                     equal      n >= 0
``1R0L``               binary_tree.left_branch                    dyck_path.returns                          equal      n >= 0
``1R0L``               binary_tree.right_branch                   dyck_path.initial_rises                    equal      n >= 0
``parentheses``        dyck_path.height                           parentheses.depth                          equal      n >= 0
``parentheses``        dyck_path.peaks                            parentheses.adjacent_pairs                 equal      n >= 0
``biane``              dyck_path.peaks                            noncrossing_partition.blocks               equal      n >= 0
``arcs``               dyck_path.peaks                            noncrossing_matching.short_arcs            equal      n >= 0
``arcs``               dyck_path.returns                          noncrossing_matching.outer_arcs            equal      n >= 0
``arcs``               dyck_path.area                             noncrossing_matching.nestings              equal      n >= 0
``arcs``               dyck_path.height                           noncrossing_matching.depth                 equal      n >= 0
``rows``               dyck_path.peaks                            young_tableau.descents                     equal      n >= 0
``stack_sorting``      avoiding_permutation.runs                  dyck_path.peaks                            equal      n >= 0
``stack_sorting``      avoiding_permutation.components            dyck_path.returns                          equal      n >= 0
``stack_sorting``      avoiding_permutation.inversions            dyck_path.area                             equal      n >= 0
``stack_sorting``      avoiding_permutation.descents              dyck_path.double_rises                     equal      n >= 0
``stack_sorting``      avoiding_permutation.recoils               dyck_path.double_rises                     equal      n >= 0
``stack_sorting``      avoiding_permutation.lis                   dyck_path.peaks                            equal      n >= 0
``stack_sorting``      avoiding_permutation.lds                   dyck_path.height                           equal      n >= 0
``stack_sorting``      avoiding_permutation.saliances             dyck_path.final_falls                      equal      n >= 0
``stack_sorting``      avoiding_permutation.left_to_right_maxima  dyck_path.returns                          equal      n >= 0
``stack_sorting``      avoiding_permutation.first_value           dyck_path.first_return                     equal      n >= 0
``north_east``         dyck_path.area                             lattice_path.area                          equal      n >= 0
``north_east``         dyck_path.returns                          lattice_path.touches                       equal      n >= 0
``north_east``         dyck_path.height                           lattice_path.height                        equal      n >= 0
=====================  =========================================  =========================================  =========  =======

The pattern-avoiding permutations (:mod:`catalan.bijections.patterns`), ordered forests, area
sequences, Segner bracketings and
the nonnesting families (the crossings of a nonnesting matching are the area of its Dyck path)
and parallelogram polyominoes (their area is the sum of the peak heights): Krattenthaler's 132
bijection takes fixed points to tunnels (Elizalde, "Fixed points and excedances in restricted
permutations", 2003), Billey-Jockusch-Stanley takes fixed points to hills, and the symmetries
swap the longest increasing and decreasing subsequences:

============================  =============================================  =============================================  =========  =======
bijection                     source statistic                               target statistic                               relation   sizes
============================  =============================================  =============================================  =========  =======
``krattenthaler_123``         avoiding_123_permutation.left_to_right_minima  dyck_path.peaks                                equal      n >= 0
``krattenthaler_132``         avoiding_132_permutation.left_to_right_minima  dyck_path.peaks                                equal      n >= 0
``krattenthaler_132``         avoiding_132_permutation.fixed_points          dyck_path.tunnels                              equal      n >= 0
``krattenthaler_132``         avoiding_132_permutation.descents              dyck_path.valleys                              equal      n >= 0
``krattenthaler_132``         avoiding_132_permutation.saliances             dyck_path.returns                              equal      n >= 0
``krattenthaler_132``         avoiding_132_permutation.left_to_right_maxima  dyck_path.initial_rises                        equal      n >= 0
``krattenthaler_132``         avoiding_132_permutation.lis                   dyck_path.height                               equal      n >= 0
``decreasing_stack_sorting``  avoiding_213_permutation.lds                   dyck_path.peaks                                equal      n >= 0
``decreasing_stack_sorting``  avoiding_213_permutation.left_to_right_minima  dyck_path.returns                              equal      n >= 0
``decreasing_stack_sorting``  avoiding_213_permutation.lis                   dyck_path.height                               equal      n >= 0
``stack_pushes``              avoiding_312_permutation.runs                  dyck_path.peaks                                equal      n >= 0
``stack_pushes``              avoiding_312_permutation.components            dyck_path.returns                              equal      n >= 0
``stack_pushes``              avoiding_312_permutation.inversions            dyck_path.area                                 equal      n >= 0
``stack_pushes``              avoiding_312_permutation.descents              dyck_path.double_rises                         equal      n >= 0
``stack_pushes``              avoiding_312_permutation.lds                   dyck_path.height                               equal      n >= 0
``stack_pushes``              avoiding_312_permutation.first_value           dyck_path.initial_rises                        equal      n >= 0
``stack_pushes``              avoiding_312_permutation.saliances             dyck_path.final_falls                          equal      n >= 0
``billey_jockusch_stanley``   avoiding_321_permutation.fixed_points          dyck_path.hills                                equal      n >= 0
``billey_jockusch_stanley``   avoiding_321_permutation.components            dyck_path.returns                              equal      n >= 0
``billey_jockusch_stanley``   avoiding_321_permutation.left_to_right_maxima  dyck_path.peaks                                equal      n >= 0
``billey_jockusch_stanley``   avoiding_321_permutation.first_value           dyck_path.initial_rises                        equal      n >= 0
``simion_schmidt``            avoiding_132_permutation.left_to_right_minima  avoiding_123_permutation.left_to_right_minima  equal      n >= 0
``simion_schmidt``            avoiding_132_permutation.first_value           avoiding_123_permutation.first_value           equal      n >= 0
``reverse_231_132``           avoiding_permutation.lis                       avoiding_132_permutation.lds                   equal      n >= 0
``reverse_231_132``           avoiding_permutation.lds                       avoiding_132_permutation.lis                   equal      n >= 0
``reverse_231_132``           avoiding_permutation.peaks                     avoiding_132_permutation.peaks                 equal      n >= 0
``reverse_231_132``           avoiding_permutation.left_to_right_maxima      avoiding_132_permutation.saliances             equal      n >= 0
``reverse_231_132``           avoiding_permutation.descents                  avoiding_132_permutation.descents              n - 1 - x  n >= 1
``complement_231_213``        avoiding_permutation.lis                       avoiding_213_permutation.lds                   equal      n >= 0
``complement_231_213``        avoiding_permutation.lds                       avoiding_213_permutation.lis                   equal      n >= 0
``complement_231_213``        avoiding_permutation.peaks                     avoiding_213_permutation.valleys               equal      n >= 0
``complement_231_213``        avoiding_permutation.left_to_right_maxima      avoiding_213_permutation.left_to_right_minima  equal      n >= 0
``inverse_231_312``           avoiding_permutation.inversions                avoiding_312_permutation.inversions            equal      n >= 0
``inverse_231_312``           avoiding_permutation.descents                  avoiding_312_permutation.recoils               equal      n >= 0
``inverse_231_312``           avoiding_permutation.fixed_points              avoiding_312_permutation.fixed_points          equal      n >= 0
``inverse_231_312``           avoiding_permutation.lis                       avoiding_312_permutation.lis                   equal      n >= 0
``inverse_231_312``           avoiding_permutation.lds                       avoiding_312_permutation.lds                   equal      n >= 0
``reverse_213_312``           avoiding_213_permutation.lis                   avoiding_312_permutation.lds                   equal      n >= 0
``reverse_213_312``           avoiding_213_permutation.lds                   avoiding_312_permutation.lis                   equal      n >= 0
``reverse_213_312``           avoiding_213_permutation.peaks                 avoiding_312_permutation.peaks                 equal      n >= 0
``complement_132_312``        avoiding_132_permutation.lis                   avoiding_312_permutation.lds                   equal      n >= 0
``complement_132_312``        avoiding_132_permutation.lds                   avoiding_312_permutation.lis                   equal      n >= 0
``complement_132_312``        avoiding_132_permutation.peaks                 avoiding_312_permutation.valleys               equal      n >= 0
``complement_132_312``        avoiding_132_permutation.left_to_right_minima  avoiding_312_permutation.left_to_right_maxima  equal      n >= 0
``reverse_123_321``           avoiding_123_permutation.lis                   avoiding_321_permutation.lds                   equal      n >= 0
``reverse_123_321``           avoiding_123_permutation.lds                   avoiding_321_permutation.lis                   equal      n >= 0
``reverse_123_321``           avoiding_123_permutation.peaks                 avoiding_321_permutation.peaks                 equal      n >= 0
``reverse_123_321``           avoiding_123_permutation.left_to_right_maxima  avoiding_321_permutation.saliances             equal      n >= 0
``add_root``                  ordered_forest.trees                           ordered_tree.root_degree                       equal      n >= 0
``add_root``                  ordered_forest.leaves                          ordered_tree.leaves                            equal      n >= 1
``natural_correspondence``    ordered_forest.trees                           binary_tree.right_branch                       equal      n >= 0
``natural_correspondence``    ordered_forest.leaves                          binary_tree.left_children                      n - x      n >= 0
``area_rows``                 dyck_path.returns                              area_sequence.zeros                            equal      n >= 0
``area_rows``                 dyck_path.height                               area_sequence.max_entry                        x - 1      n >= 1
``area_rows``                 dyck_path.area                                 area_sequence.area                             equal      n >= 0
``area_rows``                 dyck_path.double_rises                         area_sequence.rises                            equal      n >= 0
``products``                  segner_bracketing.depth                        binary_tree.height                             equal      n >= 0
``products``                  segner_bracketing.letter_pairs                 binary_tree.leaves                             equal      n >= 0
``products``                  segner_bracketing.leading_brackets             binary_tree.left_branch                        equal      n >= 0
``queue_arcs``                nonnesting_matching.short_arcs                 dyck_path.hills                                equal      n >= 0
``queue_arcs``                nonnesting_matching.crossings                  dyck_path.area                                 equal      n >= 0
``queue_arcs``                nonnesting_matching.first_arc                  dyck_path.initial_rises                        equal      n >= 0
``same_ends_matching``        noncrossing_matching.nestings                  nonnesting_matching.crossings                  equal      n >= 0
``same_ends_partition``       noncrossing_partition.blocks                   nonnesting_partition.blocks                    equal      n >= 0
``same_ends_partition``       noncrossing_partition.singletons               nonnesting_partition.singletons                equal      n >= 0
``column_heights``            parallelogram_polyomino.width                  dyck_path.peaks                                equal      n >= 0
``column_heights``            parallelogram_polyomino.height                 dyck_path.peaks                                n + 1 - x  n >= 1
``column_heights``            parallelogram_polyomino.area                   dyck_path.peak_heights                         equal      n >= 0
``column_heights``            parallelogram_polyomino.first_column           dyck_path.initial_rises                        equal      n >= 0
``column_heights``            parallelogram_polyomino.last_column            dyck_path.final_falls                          equal      n >= 0
============================  =============================================  =============================================  =========  =======

Hence the classical equidistributions: Dyck-path peaks, ordered-tree leaves, noncrossing-partition
blocks, matching short arcs, tableau descents and permutation runs all follow the Narayana
numbers ``N(n, k)``; Dyck-path returns, ordered-tree root degree, matching outer arcs and
permutation components follow the ballot numbers ``k / (2n - k) * binomial(2n - k, n)``
(Deutsch, "Dyck path enumeration", Discrete Math. 204 (1999); Stanley, *Catalan Numbers* (2015)).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

__all__ = ["CARRIED", "RELATIONS", "Carried", "Relation", "carried_from"]


@dataclass(frozen=True, slots=True)
class Relation:
    """The affine map ``x -> a * x + b * n + c`` from a source value x at size n to a target value."""

    a: int = 1
    b: int = 0
    c: int = 0

    def __call__(self, value: int, n: int) -> int:
        return self.a * value + self.b * n + self.c

    def then(self, other: Relation) -> Relation:
        """The relation of applying ``self`` and then ``other``."""
        return Relation(other.a * self.a, other.a * self.b + other.b, other.a * self.c + other.c)

    def inverse(self) -> Relation:
        """The relation back from the target value (``a`` is +1 or -1)."""
        return Relation(self.a, -self.a * self.b, -self.a * self.c)

    @property
    def text(self) -> str:
        """``"equal"``, ``"n - x"``, ... (the forms of :data:`RELATIONS`; others spelt out)."""
        for name, rel in RELATIONS.items():
            if rel == self:
                return name
        return f"{self.a}*x + {self.b}*n + {self.c}"


def _relation_name(a: int, b: int, c: int) -> str:
    """``"x + 1"``, ``"n + 1 - x"``, ``"2n - x"``, ...: the name of ``x -> a x + b n + c``."""
    if (a, b, c) == (1, 0, 0):
        return "equal"

    def n_term(k: int) -> str:
        return "n" if k == 1 else f"{k}n"

    if a == 1:
        out = "x"
        if b:
            out += f" {'+' if b > 0 else '-'} {n_term(abs(b))}"
        if c:
            out += f" {'+' if c > 0 else '-'} {abs(c)}"
        return out
    head = n_term(b) if b else ""
    if c:
        head = f"{head} {'+' if c > 0 else '-'} {abs(c)}" if head else str(c)
    return f"{head} - x"


def _relations() -> dict[str, Relation]:
    """Every ``a x + b n + c`` with a = +-1, b and c in -2..2 (b >= 0 when a = -1), simplest first."""
    forms = [(a, b, c) for a in (1, -1) for b in range(-2, 3) for c in range(-2, 3)
             if not (a == -1 and (b < 0 or (b == 0 and c <= 0)))]
    # cost: one per unit of |b| and |c|, one for a reflection, but "n - x" (the complement) costs 1
    forms.sort(key=lambda f: (abs(f[1]) + abs(f[2]) + (f[0] == -1) - (f[0] == -1 and f[1] == 1),
                              f[0] == -1, abs(f[1]), -f[1], -f[2]))
    return {_relation_name(a, b, c): Relation(a, b, c) for a, b, c in forms}


#: The relations a claim may state and :func:`~catalan.statistics.identify` tries, by name, simplest
#: first: ``x -> a x + b n + c`` with ``a = +-1`` and b, c in -2..2 ("equal", "x + 1", "x - 1",
#: "n - x", "x + n", "n + 1 - x", "n - 1 - x", "2n - x", ...).
RELATIONS: dict[str, Relation] = _relations()


@dataclass(frozen=True, slots=True)
class Carried:
    """A claim: ``bijection`` maps objects with ``source_stat = x`` to objects whose
    ``target_stat`` is ``relation`` applied to ``x`` (see :data:`RELATIONS`), for sizes
    ``n >= min_n``."""

    bijection: str
    source_stat: str
    target_stat: str
    relation: str = "equal"
    min_n: int = 0

    def expected(self, value: int, n: int) -> int:
        """The value of the target statistic implied by a source value ``value`` at size ``n``."""
        return RELATIONS[self.relation](value, n)


#: The claims by bijection: ``(source_stat, target_stat[, relation[, min_n]])`` each.
_CLAIMS: dict[str, tuple[tuple[str | int, ...], ...]] = {
    "contour": (("leaves", "peaks", "equal", 1), ("root_degree", "returns"), ("height", "height"),
        ("path_length", "area", "x - n"), ("leftmost_depth", "initial_rises"),
        ("root_leaves", "hills")),
    "preorder_degrees": (("leaves", "zeros"), ("root_degree", "root_degree"),
        ("max_degree", "max_entry"), ("unary_nodes", "ones")),
    "rotation": (("leaves", "left_children", "n - x", 1), ("root_degree", "right_branch"),
        ("leftmost_depth", "left_branch")),
    "1L0R": (("left_children", "peaks", "n - x"), ("right_children", "valleys"),
        ("left_branch", "initial_rises"), ("right_branch", "returns"),
        ("canopy_zeros", "double_rises")),
    "1R0L": (("left_branch", "returns"), ("right_branch", "initial_rises")),
    "parentheses": (("height", "depth"), ("peaks", "adjacent_pairs")),
    "biane": (("peaks", "blocks"),),
    "arcs": (("peaks", "short_arcs"), ("returns", "outer_arcs"), ("area", "nestings"),
        ("height", "depth")),
    "rows": (("peaks", "descents"),),
    "stack_sorting": (("runs", "peaks"), ("components", "returns"), ("inversions", "area"),
        ("descents", "double_rises"), ("recoils", "double_rises"), ("lis", "peaks"),
        ("lds", "height"), ("saliances", "final_falls"), ("left_to_right_maxima", "returns"),
        ("first_value", "first_return")),
    "north_east": (("area", "area"), ("returns", "touches"), ("height", "height")),
    "krattenthaler_123": (("left_to_right_minima", "peaks"),),
    "krattenthaler_132": (("left_to_right_minima", "peaks"), ("fixed_points", "tunnels"),
        ("descents", "valleys"), ("saliances", "returns"),
        ("left_to_right_maxima", "initial_rises"), ("lis", "height")),
    "decreasing_stack_sorting": (("lds", "peaks"), ("left_to_right_minima", "returns"),
        ("lis", "height")),
    "stack_pushes": (("runs", "peaks"), ("components", "returns"), ("inversions", "area"),
        ("descents", "double_rises"), ("lds", "height"), ("first_value", "initial_rises"),
        ("saliances", "final_falls")),
    "billey_jockusch_stanley": (("fixed_points", "hills"), ("components", "returns"),
        ("left_to_right_maxima", "peaks"), ("first_value", "initial_rises")),
    "simion_schmidt": (("left_to_right_minima", "left_to_right_minima"),
        ("first_value", "first_value")),
    "reverse_231_132": (("lis", "lds"), ("lds", "lis"), ("peaks", "peaks"),
        ("left_to_right_maxima", "saliances"), ("descents", "descents", "n - 1 - x", 1)),
    "complement_231_213": (("lis", "lds"), ("lds", "lis"), ("peaks", "valleys"),
        ("left_to_right_maxima", "left_to_right_minima")),
    "inverse_231_312": (("inversions", "inversions"), ("descents", "recoils"),
        ("fixed_points", "fixed_points"), ("lis", "lis"), ("lds", "lds")),
    "reverse_213_312": (("lis", "lds"), ("lds", "lis"), ("peaks", "peaks")),
    "complement_132_312": (("lis", "lds"), ("lds", "lis"), ("peaks", "valleys"),
        ("left_to_right_minima", "left_to_right_maxima")),
    "reverse_123_321": (("lis", "lds"), ("lds", "lis"), ("peaks", "peaks"),
        ("left_to_right_maxima", "saliances")),
    "add_root": (("trees", "root_degree"), ("leaves", "leaves", "equal", 1)),
    "natural_correspondence": (("trees", "right_branch"), ("leaves", "left_children", "n - x")),
    "area_rows": (("returns", "zeros"), ("height", "max_entry", "x - 1", 1), ("area", "area"),
        ("double_rises", "rises")),
    "products": (("depth", "height"), ("letter_pairs", "leaves"),
        ("leading_brackets", "left_branch")),
    "queue_arcs": (("short_arcs", "hills"), ("crossings", "area"), ("first_arc", "initial_rises")),
    "same_ends_matching": (("nestings", "crossings"),),
    "same_ends_partition": (("blocks", "blocks"), ("singletons", "singletons")),
    "column_heights": (("width", "peaks"), ("height", "peaks", "n + 1 - x", 1),
        ("area", "peak_heights"), ("first_column", "initial_rises"),
        ("last_column", "final_falls")),
}

#: The claims of the module's table: which bijection carries which statistic to which.
CARRIED: tuple[Carried, ...] = tuple(
    Carried(bijection, *claim) for bijection, claims in _CLAIMS.items() for claim in claims)  # type: ignore[arg-type]


def carried_from(family: str, name: str, ends: dict[str, tuple[str, str]]
                 ) -> dict[tuple[str, str], tuple[Relation, int, tuple[str, ...]]]:
    """Every statistic reachable from ``family.name`` through chains of claims.

    ``ends`` maps each bijection name to its ``(source, target)`` families. Returns
    ``{(family, stat): (relation, min_n, bijections)}``: the target statistic equals
    ``relation(x, n)`` for sizes ``n >= min_n``, through the bijections named (breadth first, so
    the shortest chain).
    """
    edges: dict[tuple[str, str], list[tuple[tuple[str, str], Relation, int, str]]] = {}
    for c in CARRIED:
        if c.bijection not in ends:
            continue
        src, dst = ends[c.bijection]
        rel = RELATIONS[c.relation]
        edges.setdefault((src, c.source_stat), []).append(((dst, c.target_stat), rel, c.min_n,
                                                           c.bijection))
        edges.setdefault((dst, c.target_stat), []).append(((src, c.source_stat), rel.inverse(),
                                                           c.min_n, c.bijection))
    start = (family, name)
    found = {start: (Relation(), 0, ())}
    queue = deque([start])
    while queue:
        node = queue.popleft()
        rel, min_n, chain = found[node]
        for nxt, step, m, bij in edges.get(node, ()):
            if nxt not in found:
                found[nxt] = (rel.then(step), max(min_n, m), (*chain, bij))
                queue.append(nxt)
    return found
