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


#: The claims of the module's table: which bijection carries which statistic to which.
CARRIED: tuple[Carried, ...] = (
    Carried("contour", "leaves", "peaks", min_n=1),
    Carried("contour", "root_degree", "returns"),
    Carried("contour", "height", "height"),
    Carried("contour", "path_length", "area", relation="x - n"),
    Carried("contour", "leftmost_depth", "initial_rises"),
    Carried("contour", "root_leaves", "hills"),
    Carried("preorder_degrees", "leaves", "zeros"),
    Carried("preorder_degrees", "root_degree", "root_degree"),
    Carried("preorder_degrees", "max_degree", "max_entry"),
    Carried("preorder_degrees", "unary_nodes", "ones"),
    Carried("rotation", "leaves", "left_children", relation="n - x", min_n=1),
    Carried("rotation", "root_degree", "right_branch"),
    Carried("rotation", "leftmost_depth", "left_branch"),
    Carried("1L0R", "left_children", "peaks", relation="n - x"),
    Carried("1L0R", "right_children", "valleys"),
    Carried("1L0R", "left_branch", "initial_rises"),
    Carried("1L0R", "right_branch", "returns"),
    Carried("1L0R", "canopy_zeros", "double_rises"),
    Carried("1R0L", "left_branch", "returns"),
    Carried("1R0L", "right_branch", "initial_rises"),
    Carried("parentheses", "height", "depth"),
    Carried("parentheses", "peaks", "adjacent_pairs"),
    Carried("biane", "peaks", "blocks"),
    Carried("arcs", "peaks", "short_arcs"),
    Carried("arcs", "returns", "outer_arcs"),
    Carried("arcs", "area", "nestings"),
    Carried("arcs", "height", "depth"),
    Carried("rows", "peaks", "descents"),
    Carried("stack_sorting", "runs", "peaks"),
    Carried("stack_sorting", "components", "returns"),
    Carried("stack_sorting", "inversions", "area"),
    Carried("stack_sorting", "descents", "double_rises"),
    Carried("stack_sorting", "recoils", "double_rises"),
    Carried("stack_sorting", "lis", "peaks"),
    Carried("stack_sorting", "lds", "height"),
    Carried("stack_sorting", "saliances", "final_falls"),
    Carried("stack_sorting", "left_to_right_maxima", "returns"),
    Carried("stack_sorting", "first_value", "first_return"),
    Carried("north_east", "area", "area"),
    Carried("north_east", "returns", "touches"),
    Carried("north_east", "height", "height"),
)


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
