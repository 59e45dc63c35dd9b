"""Statistics of the Catalan families, their exact distributions, and the bijections that carry them.

A *statistic* maps each object of a family to a non-negative integer. :data:`STATISTICS` maps
each family name to its statistics by name; :func:`distribution` counts the objects of size n
by value. The standard bijections carry statistics from one family to another; the table below
(also :data:`CARRIED`, checked exhaustively by the test suite) says which. "n - x" means that
the target statistic equals n minus the source statistic.

=====================  ====================================  ====================================  ========  =======
bijection              source statistic                      target statistic                      relation  sizes
=====================  ====================================  ====================================  ========  =======
``contour``            ordered_tree.leaves                   dyck_path.peaks                       equal     n >= 1
``contour``            ordered_tree.root_degree              dyck_path.returns                     equal     n >= 0
``contour``            ordered_tree.height                   dyck_path.height                      equal     n >= 0
``preorder_degrees``   ordered_tree.leaves                   lukasiewicz_word.zeros                equal     n >= 0
``preorder_degrees``   ordered_tree.root_degree              lukasiewicz_word.root_degree          equal     n >= 0
``rotation``           ordered_tree.leaves                   binary_tree.left_children             n - x     n >= 1
``1L0R``               binary_tree.left_children             dyck_path.peaks                       n - x     n >= 0
``biane``              dyck_path.peaks                       noncrossing_partition.blocks          equal     n >= 0
``arcs``               dyck_path.peaks                       noncrossing_matching.short_arcs       equal     n >= 0
``arcs``               dyck_path.returns                     noncrossing_matching.outer_arcs       equal     n >= 0
``rows``               dyck_path.peaks                       young_tableau.descents                equal     n >= 0
``stack_sorting``      avoiding_permutation.runs             dyck_path.peaks                       equal     n >= 0
``stack_sorting``      avoiding_permutation.components       dyck_path.returns                     equal     n >= 0
``north_east``         dyck_path.area                        lattice_path.area                     equal     n >= 0
=====================  ====================================  ====================================  ========  =======

Hence the classical equidistributions: Dyck-path peaks, ordered-tree leaves, noncrossing-partition
blocks, matching short arcs, tableau descents and permutation runs all follow the Narayana
numbers ``N(n, k)``; Dyck-path returns, ordered-tree root degree, matching outer arcs and
permutation components follow the ballot numbers ``k / (2n - k) * binomial(2n - k, n)``
(Deutsch, "Dyck path enumeration", Discrete Math. 204 (1999); Stanley, *Catalan Numbers* (2015)).

Every statistic is computed in one O(n) pass without recursion.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from itertools import pairwise
from types import MappingProxyType
from typing import Any

from catalan.errors import WrongFamily
from catalan.families import (
    AvoidingPermutation,
    BinaryTree,
    CatalanObject,
    DyckPath,
    LatticePath,
    LukasiewiczWord,
    NoncrossingMatching,
    NoncrossingPartition,
    OrderedTree,
    Triangulation,
    YoungTableau,
    family_class,
)
from catalan.families._preorder import tree_links

__all__ = [
    "CARRIED",
    "STATISTICS",
    "Carried",
    "Statistic",
    "UnknownStatistic",
    "distribution",
    "statistic",
]


class UnknownStatistic(ValueError):
    """A statistic name that the family does not have."""


@dataclass(frozen=True, slots=True)
class Statistic:
    """A named integer statistic of one family; calling it evaluates it on an object.

    >>> s = STATISTICS["dyck_path"]["peaks"]
    >>> s(DyckPath.parse("110100")), s.family
    (2, 'dyck_path')
    """

    family: str
    name: str
    func: Callable[[Any], int]
    description: str

    def __call__(self, obj: CatalanObject) -> int:
        cls = family_class(self.family)
        if not isinstance(obj, cls):
            shown = repr(obj) if len(repr(obj)) <= 80 else f"{repr(obj)[:77]}..."
            msg = (f"the statistic {self.name!r} of {self.family} takes a {cls.__name__}, "
                   f"got {shown} of type {type(obj).__name__}")
            raise WrongFamily(msg)
        return self.func(obj)


@dataclass(frozen=True, slots=True)
class Carried:
    """A claim: ``bijection`` maps objects with ``source_stat = x`` to objects with ``target_stat``
    equal to ``x`` (``relation = "equal"``) or to ``n - x`` (``relation = "n - x"``), for sizes
    ``n >= min_n``."""

    bijection: str
    source_stat: str
    target_stat: str
    relation: str = "equal"
    min_n: int = 0

    def expected(self, value: int, n: int) -> int:
        """The value of the target statistic implied by a source value ``value`` at size ``n``."""
        return value if self.relation == "equal" else n - value


# -- the statistics, one O(n) pass each ----------------------------------------------------------
def _dyck_peaks(p: DyckPath) -> int:
    s = p.steps
    return sum(1 for i in range(len(s) - 1) if s[i] and not s[i + 1])


def _dyck_returns(p: DyckPath) -> int:
    h = 0
    count = 0
    for s in p.steps:
        h += 1 if s else -1
        if h == 0:
            count += 1
    return count


def _dyck_height(p: DyckPath) -> int:
    h = top = 0
    for s in p.steps:
        h += 1 if s else -1
        top = max(top, h)
    return top


def _dyck_area(p: DyckPath) -> int:
    h = area = 0
    for s in p.steps:
        if s:
            area += h
            h += 1
        else:
            h -= 1
    return area


def _lattice_area(p: LatticePath) -> int:
    # Whole unit cells between the path and the diagonal: in row y (from y to y + 1), the cells
    # x .. y - 1 to the right of the path's x when it steps north from height y.
    x = area = y = 0
    for ch in p.steps:
        if ch == "N":
            area += y - x
            y += 1
        else:
            x += 1
    return area


def _tree_leaves(t: OrderedTree) -> int:
    return t.preorder_degrees().count(0)


def _tree_height(t: OrderedTree) -> int:
    return max(tree_links(t.preorder_degrees())[2])


def _binary_leaves(t: BinaryTree) -> int:
    # A node is a leaf when both of its subtrees are empty: the two entries after it are 0.
    code = t.code()
    return sum(1 for i in range(len(code) - 2) if code[i] and not code[i + 1] and not code[i + 2])


def _binary_left_children(t: BinaryTree) -> int:
    # In preorder a left child comes right after its parent; a right child after a 0.
    code = t.code()
    return sum(1 for a, b in pairwise(code) if a and b)


def _binary_height(t: BinaryTree) -> int:
    depth = tree_links(t.code(), binary=True)[2]
    return max(depth) + 1 if depth else 0


def _permutation_runs(p: AvoidingPermutation) -> int:
    v = p.values
    return (1 if v else 0) + sum(1 for i in range(len(v) - 1) if v[i] < v[i + 1])


def _permutation_components(p: AvoidingPermutation) -> int:
    top = count = 0
    for k, x in enumerate(p.values, start=1):
        top = max(top, x)
        if top == k:
            count += 1
    return count


def _matching_outer(m: NoncrossingMatching) -> int:
    reach = count = 0
    for i, j in m.arcs:  # sorted by left end: an arc is outer if no earlier arc covers it
        if i > reach:
            count += 1
            reach = j
    return count


def _tableau_descents(t: YoungTableau) -> int:
    top = set(t.rows[0])
    return sum(1 for i in top if i + 1 not in top and i < 2 * t.size)


def _ears(t: Triangulation) -> int:
    return sum(1 for i, k, j in t.triangles()
               if (k - i == 1) + (j - k == 1) + ((i, j) == (0, t.size + 1)) >= 2)


_TABLE: dict[str, dict[str, Statistic]] = {}


def _add(cls: type[CatalanObject], name: str, func: Callable[[Any], int], description: str) -> None:
    _TABLE.setdefault(cls.family, {})[name] = Statistic(cls.family, name, func, description)


_add(DyckPath, "peaks", _dyck_peaks, "occurrences of an up step followed by a down step")
_add(DyckPath, "returns", _dyck_returns, "down steps that end on the axis (height 0)")
_add(DyckPath, "height", _dyck_height, "the largest height reached")
_add(DyckPath, "area", _dyck_area,
     "whole unit cells between the path and the diagonal: the sum, over up steps, of the height "
     "before the step (the area statistic of the q,t-Catalan numbers)")
_add(LatticePath, "area", _lattice_area, "whole unit cells between the path and the diagonal")
_add(OrderedTree, "leaves", _tree_leaves, "nodes without children (the single node counts)")
_add(OrderedTree, "root_degree", lambda t: t.degree, "the number of children of the root")
_add(OrderedTree, "height", _tree_height, "edges on a longest path from the root")
_add(LukasiewiczWord, "zeros", lambda w: w.degrees.count(0), "entries equal to 0")
_add(LukasiewiczWord, "root_degree", lambda w: w.degrees[0], "the first entry")
_add(BinaryTree, "leaves", _binary_leaves, "nodes with no child")
_add(BinaryTree, "left_children", _binary_left_children,
     "nodes that are the left child of their parent")
_add(BinaryTree, "height", _binary_height,
     "nodes on a longest path from the root (0 for the empty tree)")
_add(Triangulation, "ears", _ears, "triangles with at least two sides on the polygon")
_add(NoncrossingPartition, "blocks", lambda p: len(p.blocks), "the number of blocks")
_add(NoncrossingPartition, "singletons", lambda p: sum(1 for b in p.blocks if len(b) == 1),
     "blocks with one element")
_add(NoncrossingMatching, "short_arcs", lambda m: sum(1 for i, j in m.arcs if j == i + 1),
     "arcs (i, i + 1) joining neighbours")
_add(NoncrossingMatching, "outer_arcs", _matching_outer, "arcs under no other arc")
_add(AvoidingPermutation, "runs", _permutation_runs, "maximal increasing runs (ascents + 1; 0 if n = 0)")
_add(AvoidingPermutation, "components", _permutation_components,
     "k in 1..n with {pi(1), ..., pi(k)} = {1, ..., k}")
_add(YoungTableau, "descents", _tableau_descents, "entries i in the top row with i + 1 in the bottom row")

#: Read-only mapping ``family name -> statistic name -> Statistic``.
STATISTICS: Mapping[str, Mapping[str, Statistic]] = MappingProxyType(
    {family: MappingProxyType(stats) for family, stats in _TABLE.items()}
)

#: The claims of the module's table: which bijection carries which statistic to which.
CARRIED: tuple[Carried, ...] = (
    Carried("contour", "leaves", "peaks", min_n=1),
    Carried("contour", "root_degree", "returns"),
    Carried("contour", "height", "height"),
    Carried("preorder_degrees", "leaves", "zeros"),
    Carried("preorder_degrees", "root_degree", "root_degree"),
    Carried("rotation", "leaves", "left_children", relation="n - x", min_n=1),
    Carried("1L0R", "left_children", "peaks", relation="n - x"),
    Carried("biane", "peaks", "blocks"),
    Carried("arcs", "peaks", "short_arcs"),
    Carried("arcs", "returns", "outer_arcs"),
    Carried("rows", "peaks", "descents"),
    Carried("stack_sorting", "runs", "peaks"),
    Carried("stack_sorting", "components", "returns"),
    Carried("north_east", "area", "area"),
)


def statistic(family: str | type[CatalanObject], name: str | Statistic) -> Statistic:
    """Return the :class:`Statistic` called ``name`` of ``family``.

    Raises
    ------
    catalan.UnknownFamily
        If the family is not registered.
    UnknownStatistic
        If the family has no such statistic (the message lists those it has).

    >>> statistic("ordered_tree", "leaves").description
    'nodes without children (the single node counts)'
    >>> statistic("ordered_tree", "peaks")
    Traceback (most recent call last):
    ...
    catalan.statistics.UnknownStatistic: ordered_tree has no statistic 'peaks'; choose one of height, leaves, root_degree
    """
    fam = family_class(family).family
    if isinstance(name, Statistic):
        if name.family != fam:
            msg = f"the statistic {name.name!r} is one of {name.family}, not of {fam}"
            raise UnknownStatistic(msg)
        return name
    stats = _TABLE.get(fam, {})
    try:
        return stats[name]
    except (KeyError, TypeError):
        names = ", ".join(sorted(stats)) or "none registered"
        msg = f"{fam} has no statistic {name!r}; choose one of {names}"
        raise UnknownStatistic(msg) from None


def distribution(family: str | type[CatalanObject], statistic_name: str | Statistic,
                 n: int) -> dict[int, int]:
    """The exact distribution of a statistic over the objects of size ``n``: ``{value: count}``.

    Equivalent to ``Counter(stat(x) for x in iterate(family, n))`` with keys sorted; the counts
    sum to the Catalan number C_n.

    Parameters
    ----------
    family : str or type
        A registered family.
    statistic_name : str or Statistic
        One of ``STATISTICS[family]``.
    n : int
        The size.

    Returns
    -------
    dict
        Values in increasing order, each with the number of objects taking it (zero counts are
        omitted).

    Raises
    ------
    UnknownStatistic, catalan.UnknownFamily
        Listing the valid choices.

    Notes
    -----
    Cost: exhaustive enumeration, O(n C_n) time and O(n) memory (C_12 = 208,012 objects take
    about a second; C_15 is already 9.7 million).

    Examples
    --------
    >>> distribution("dyck_path", "peaks", 4)
    {1: 1, 2: 6, 3: 6, 4: 1}
    >>> distribution("noncrossing_partition", "blocks", 4) == distribution("dyck_path", "peaks", 4)
    True
    >>> distribution("ordered_tree", "root_degree", 4)
    {1: 5, 2: 5, 3: 3, 4: 1}
    """
    stat = statistic(family, statistic_name)
    cls = family_class(family)
    counts = Counter(map(stat.func, cls.iterate(n)))
    return dict(sorted(counts.items()))
