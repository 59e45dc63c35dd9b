"""Statistics: every registered statistic against an independent brute-force definition for
n <= 8, the classical equidistributions (Narayana, ballot), and every claim of the carried-statistics
table, exhaustively for small sizes.

The oracles below work from other representations than the library's code (strings, coordinates,
networkx graphs, sympy permutations, explicit triangle lists) and follow the textbook definitions
literally, at whatever cost.
"""

from fractions import Fraction
from functools import cache
from itertools import accumulate, combinations, pairwise
from math import comb, prod

import networkx as nx
import pytest
from sympy.combinatorics import Permutation

import catalan
import catalan.statistics.carried as carried_module
from catalan import BIJECTIONS, CARRIED, FAMILIES, STATISTICS, WrongFamily
from catalan.statistics import UnknownStatistic

MAX_N = 8


# -- oracles: Dyck paths --------------------------------------------------------------------------
@cache
def _word(p):
    return "".join(map(str, p.steps))


@cache
def _heights(p):
    return [0, *accumulate(1 if s else -1 for s in p.steps)]


def _north_x(p):
    """x-coordinate of each north step, reading 1 as north and 0 as east."""
    xs, x = [], 0
    for s in p.steps:
        if s:
            xs.append(x)
        else:
            x += 1
    return xs


@cache
def _area_seq(p):
    return [i - x for i, x in enumerate(_north_x(p))]


def _matched_pairs(w):
    """(i, j), 1-based: the up step at i and the first later step returning to its height."""
    h = [0, *accumulate(1 if c == "1" else -1 for c in w)]
    out = []
    for i in range(1, len(w) + 1):
        if w[i - 1] == "1":
            j = next(j for j in range(i + 1, len(w) + 1) if h[j] == h[i - 1])
            out.append((i, j))
    return out


def _bounce_oracle(p):
    """Simulate the billiard ball of Haglund's definition on the grid."""
    n = p.size
    north = set()  # north steps as their top end points
    x = y = 0
    for s in p.steps:
        if s:
            y += 1
            north.add((x, y))
        else:
            x += 1
    bx, by, touches = n, n, []
    while (bx, by) != (0, 0):
        while (bx, by) not in north:  # west until the top of a north step
            bx -= 1
        while by > bx:  # south to the diagonal
            by -= 1
        if bx:
            touches.append(bx)
    return sum(touches)


def _pyramid_oracle(p):
    w = _word(p)
    total = 0
    for s in range(len(w)):
        for h in range(1, len(w) // 2 + 1):
            if w[s:s + 2 * h] == "1" * h + "0" * h:
                extendable = s > 0 and w[s - 1] == "1" and s + 2 * h < len(w) and w[s + 2 * h] == "0"
                if not extendable:
                    total += h
    return total


DYCK = {
    "peaks": lambda p: _word(p).count("10"),
    "valleys": lambda p: _word(p).count("01"),
    "returns": lambda p: _heights(p)[1:].count(0),
    "height": lambda p: max(_heights(p)),
    "area": lambda p: (sum(_heights(p)) - p.size) // 2,
    "bounce": _bounce_oracle,
    "dinv": lambda p: sum(1 for i, j in combinations(range(p.size), 2)
                          if _area_seq(p)[i] - _area_seq(p)[j] in (0, 1)),
    "major_index": lambda p: sum(i + 1 for i in range(2 * p.size - 1) if _word(p)[i:i + 2] == "01"),
    "pyramid_weight": _pyramid_oracle,
    "double_rises": lambda p: sum(1 for i in range(2 * p.size) if _word(p)[i:i + 2] == "11"),
    "double_falls": lambda p: sum(1 for i in range(2 * p.size) if _word(p)[i:i + 2] == "00"),
    "initial_rises": lambda p: len(_word(p)) - len(_word(p).lstrip("1")),
    "final_falls": lambda p: len(_word(p)) - len(_word(p).rstrip("0")),
    "hills": lambda p: sum(1 for i in range(2 * p.size)
                           if _heights(p)[i] == 0 and _word(p)[i:i + 2] == "10"),
    "first_return": lambda p: min((t for t in range(1, 2 * p.size + 1) if _heights(p)[t] == 0),
                                  default=0) // 2,
    "tunnels": lambda p: sum(1 for i, j in _matched_pairs(_word(p)) if i + j == 2 * p.size + 1),
    "peak_heights": lambda p: sum(_heights(p)[i + 1] for i in range(2 * p.size)
                                  if _word(p)[i:i + 2] == "10"),
}


def _paren_depth(w):
    return max(w.text[:k].count("(") - w.text[:k].count(")") for k in range(len(w.text) + 1))


PARENTHESES = {
    "depth": _paren_depth,
    "adjacent_pairs": lambda w: sum(1 for i in range(len(w.text) - 1) if w.text[i:i + 2] == "()"),
}


@cache
def _lattice_xy(p):
    pts = [(0, 0)]
    for ch in p.steps:
        x, y = pts[-1]
        pts.append((x, y + 1) if ch == "N" else (x + 1, y))
    return pts


LATTICE = {
    # east step from (a, y): the cells [a, a+1] x [b, b+1] with a + 1 <= b <= y - 1
    "area": lambda p: sum(max(0, y - a - 1) for (a, y), (a2, _) in zip(_lattice_xy(p), _lattice_xy(p)[1:])
                          if a2 == a + 1),
    "touches": lambda p: sum(1 for x, y in _lattice_xy(p)[1:] if x == y),
    "height": lambda p: max(y - x for x, y in _lattice_xy(p)),
}


# -- oracles: trees -------------------------------------------------------------------------------
@cache
def _g(t):
    return t.to_networkx()


def _children(g, v):
    return sorted(g.successors(v), key=lambda c: g.edges[v, c]["position"])


def _ordered_leftmost(t):
    g = _g(t)
    v, k = 0, 0
    while _children(g, v):
        v = _children(g, v)[0]
        k += 1
    return k


ORDERED = {
    "leaves": lambda t: sum(1 for v in _g(t) if _g(t).out_degree(v) == 0),
    "root_degree": lambda t: _g(t).out_degree(0),
    "height": lambda t: nx.dag_longest_path_length(_g(t)),
    "path_length": lambda t: sum(nx.shortest_path_length(_g(t), 0).values()),
    "max_degree": lambda t: max(d for _, d in _g(t).out_degree()),
    "unary_nodes": lambda t: sum(1 for _, d in _g(t).out_degree() if d == 1),
    "leftmost_depth": _ordered_leftmost,
    "root_leaves": lambda t: sum(1 for c in _g(t).successors(0)
                                 if _g(t).out_degree(c) == 0),
}


def _child(g, v, side):
    return next((c for c in g.successors(v) if g.edges[v, c]["side"] == side), None)


def _branch(t, side):
    g = _g(t)
    if not len(g):
        return 0
    v, k = 0, 1
    while _child(g, v, side) is not None:
        v = _child(g, v, side)
        k += 1
    return k


def _canopy_oracle(t):
    """Walk the completed tree left to right, listing the empty slots as 'left'/'right'."""
    g = _g(t)
    if not len(g):
        return 0
    slots = []
    stack = [("node", 0)]
    while stack:
        kind, v = stack.pop()
        if kind == "slot":
            slots.append(v)
            continue
        for side in ("right", "left"):  # pushed in reverse: left is visited first
            c = _child(g, v, side)
            stack.append(("node", c) if c is not None else ("slot", side))
    return sum(1 for s in slots[1:-1] if s == "right")


def _hook_number_oracle(t):
    """Take the root's hook away and recurse on the forest left (explicit stack)."""
    g = _g(t)
    if not len(g):
        return 0
    hooks = 0
    roots = [0]
    while roots:
        r = roots.pop()
        hooks += 1
        for side, other in (("left", "right"), ("right", "left")):
            v = _child(g, r, side)
            while v is not None:
                hanging = _child(g, v, other)
                if hanging is not None:
                    roots.append(hanging)
                v = _child(g, v, side)
    return hooks


BINARY = {
    "leaves": lambda t: sum(1 for v in _g(t) if _g(t).out_degree(v) == 0),
    "left_children": lambda t: sum(1 for *_, s in _g(t).edges(data="side") if s == "left"),
    "right_children": lambda t: sum(1 for *_, s in _g(t).edges(data="side") if s == "right"),
    "height": lambda t: nx.dag_longest_path_length(_g(t)) + 1 if t.size else 0,
    "path_length": lambda t: sum(nx.shortest_path_length(_g(t), 0).values()) if t.size else 0,
    "full_nodes": lambda t: sum(1 for _, d in _g(t).out_degree() if d == 2),
    "left_branch": lambda t: _branch(t, "left"),
    "right_branch": lambda t: _branch(t, "right"),
    "canopy_zeros": _canopy_oracle,
    "hook_number": _hook_number_oracle,
    "hook_product": lambda t: prod(len(nx.descendants(_g(t), v)) + 1 for v in _g(t)),
}

LUKASIEWICZ = {
    "zeros": lambda w: sum(1 for d in w.degrees if d == 0),
    "root_degree": lambda w: catalan.convert(w, "ordered_tree").to_networkx().out_degree(0),
    "max_entry": lambda w: max(d for _, d in catalan.convert(w, "ordered_tree").to_networkx().out_degree()),
    "ones": lambda w: sum(1 for d in w.degrees if d == 1),
}


# -- oracles: triangulations ----------------------------------------------------------------------
@cache
def _polygon(t):
    m = t.size + 2
    sides = {(i, i + 1) for i in range(m - 1)} | {(0, m - 1)}
    edges = sides | {tuple(sorted(d)) for d in t.diagonals}
    triangles = [(i, k, j) for i, k, j in combinations(range(m), 3)
                 if {(i, k), (k, j), (i, j)} <= edges]
    return sides, triangles


def _sides_on_polygon(t, tri):
    sides, _ = _polygon(t)
    i, k, j = tri
    return len({(i, k), (k, j), (i, j)} & sides)


TRIANGULATION = {
    "ears": lambda t: sum(1 for tri in _polygon(t)[1] if _sides_on_polygon(t, tri) >= 2),
    "internal_triangles": lambda t: sum(1 for tri in _polygon(t)[1] if _sides_on_polygon(t, tri) == 0),
    "degree_0": lambda t: sum(1 for d in t.diagonals if 0 in d),
    "max_degree": lambda t: max(sum(1 for d in t.diagonals if v in d) for v in range(t.size + 2)),
}


# -- oracles: permutations (sympy), partitions, matchings, tableaux -------------------------------
@cache
def _sp(p):
    return Permutation([x - 1 for x in p.values]) if p.values else None


def _longest(values, better):
    """Longest chain under ``better`` by the quadratic dynamic program over end positions."""
    best = []
    for j, y in enumerate(values):
        best.append(1 + max((best[i] for i in range(j) if better(values[i], y)), default=0))
    return max(best, default=0)


def _decreasing_runs(values):
    runs = 0
    for i, x in enumerate(values):
        if i == 0 or values[i - 1] < x:
            runs += 1
    return runs


PERMUTATION = {
    "runs": lambda p: _decreasing_runs(p.values),
    "components": lambda p: sum(1 for k in range(1, p.size + 1) if set(p.values[:k]) == set(range(1, k + 1))),
    "inversions": lambda p: _sp(p).inversions() if p.values else 0,
    "descents": lambda p: len(_sp(p).descents()) if p.values else 0,
    "major_index": lambda p: sum(i + 1 for i in _sp(p).descents()) if p.values else 0,
    "fixed_points": lambda p: sum(1 for i, x in enumerate(_sp(p).array_form) if i == x) if p.values else 0,
    "excedances": lambda p: sum(1 for i, x in enumerate(_sp(p).array_form) if x > i) if p.values else 0,
    "peaks": lambda p: sum(1 for i in range(1, p.size - 1) if p.values[i - 1] < p.values[i] > p.values[i + 1]),
    "valleys": lambda p: sum(1 for i in range(1, p.size - 1) if p.values[i - 1] > p.values[i] < p.values[i + 1]),
    "recoils": lambda p: len((~_sp(p)).descents()) if p.values else 0,
    "saliances": lambda p: sum(1 for i in range(p.size) if all(p.values[i] > y for y in p.values[i + 1:])),
    "left_to_right_maxima": lambda p: sum(1 for i in range(p.size) if all(p.values[i] > y for y in p.values[:i])),
    "lis": lambda p: _longest(p.values, lambda a, b: a < b),
    "lds": lambda p: _longest(p.values, lambda a, b: a > b),
    "first_value": lambda p: p.values[0] if p.values else 0,
}

PATTERN = {  # the other five pattern classes: the same statistics, and left-to-right minima
    **PERMUTATION,
    "left_to_right_minima": lambda p: sum(1 for i in range(p.size) if all(p.values[i] < y for y in p.values[:i])),
}

def _forest_depths(text):
    """The depth (1 for a root) of each node of a forest, from its bracket text."""
    depth, out = 0, []
    for ch in text:
        if ch == "[":
            depth += 1
            out.append(depth)
        else:
            depth -= 1
    return out


FOREST = {
    "trees": lambda f: len(f.trees),
    "leaves": lambda f: str(f).count("[]"),
    "height": lambda f: max(_forest_depths(str(f)), default=0),
    "max_degree": lambda f: max((t.degree for t in _all_subtrees(f)), default=0),
}


def _all_subtrees(f):
    stack = list(f.trees)
    while stack:
        t = stack.pop()
        yield t
        stack.extend(t.children)


def _row_cells(steps):
    """Whole cells between a north/east path and the diagonal: row y holds y - x of them."""
    x = y = total = 0
    for s in steps:
        if s == "N":
            total += y - x
            y += 1
        else:
            x += 1
    return total


def _bracket_depths(text):
    depth, out = 0, [0]
    for ch in text:
        depth += {"(": 1, ")": -1}.get(ch, 0)
        out.append(depth)
    return out


BRACKETING = {
    "depth": lambda b: max(_bracket_depths(str(b))),
    "letter_pairs": lambda b: str(b).count("(xx)"),
    "leading_brackets": lambda b: len(str(b)) - len(str(b).lstrip("(")),
}


def _crossings(arcs):
    return sum(1 for (a, b), (c, d) in combinations(sorted(arcs), 2) if a < c < b < d)


def _partition_arcs(p):
    return [(x, y) for b in p.blocks for x, y in pairwise(b)]


NONNESTING_MATCHING = {
    "short_arcs": lambda m: sum(1 for a, b in m.arcs if b - a == 1),
    "crossings": lambda m: _crossings(m.arcs),
    "first_arc": lambda m: dict(m.arcs)[1] - 1 if m.arcs else 0,
}


def _cells(p):
    return {(x, y) for x, (b, t) in enumerate(p.columns) for y in range(b, t + 1)}


POLYOMINO = {
    "width": lambda p: len({x for x, _ in _cells(p)}),
    "height": lambda p: len({y for _, y in _cells(p)}),
    "area": lambda p: len(_cells(p)),
    "first_column": lambda p: sum(1 for x, _ in _cells(p) if x == 0),
    "last_column": lambda p: sum(1 for x, _ in _cells(p) if x == len(p.columns) - 1),
}


AREA = {
    "area": lambda a: _row_cells(catalan.convert(a, "lattice_path").steps),
    "zeros": lambda a: a.values.count(0),
    "max_entry": lambda a: max(a.values) if a.values else 0,
    "rises": lambda a: sum(1 for x, y in pairwise(a.values) if y == x + 1),
    "levels": lambda a: sum(1 for x, y in pairwise(a.values) if y == x),
}

PARTITION = {
    "blocks": lambda p: len(str(p).split("},{")) if p.size else 0,
    "singletons": lambda p: sum(1 for b in p.blocks if len(set(b)) == 1),
    "largest_block": lambda p: max((len(b) for b in p.blocks), default=0),
    "block_of_1": lambda p: next((len(b) for b in p.blocks if 1 in b), 0),
}


@cache
def _arcs(m):
    return [(a, b) for a in range(1, 2 * m.size + 1) for b in [m.partner(a)] if a < b]


MATCHING = {
    "short_arcs": lambda m: sum(1 for a, b in _arcs(m) if b - a == 1),
    "outer_arcs": lambda m: sum(1 for a, b in _arcs(m) if not any(c < a < b < d for c, d in _arcs(m))),
    "nestings": lambda m: sum(1 for a, b in _arcs(m) for c, d in _arcs(m) if a < c < d < b),
    "depth": lambda m: max((1 + sum(1 for c, d in _arcs(m) if c < a < b < d) for a, b in _arcs(m)), default=0),
}

TABLEAU = {
    "descents": lambda t: sum(1 for i in range(1, 2 * t.size) if i in t.rows[0] and i + 1 in t.rows[1]),
    "major_index": lambda t: sum(i for i in range(1, 2 * t.size) if i in t.rows[0] and i + 1 in t.rows[1]),
}

NONNESTING_PARTITION = {
    **{name: PARTITION[name] for name in ("blocks", "singletons", "largest_block", "block_of_1")},
    "crossings": lambda p: _crossings(_partition_arcs(p)),
}


ORACLES = {
    "dyck_path": DYCK, "parentheses": PARENTHESES, "lattice_path": LATTICE, "ordered_tree": ORDERED,
    "binary_tree": BINARY, "lukasiewicz_word": LUKASIEWICZ, "triangulation": TRIANGULATION,
    "avoiding_permutation": PERMUTATION, "noncrossing_partition": PARTITION,
    "noncrossing_matching": MATCHING, "young_tableau": TABLEAU,
    **{f"avoiding_{p}_permutation": PATTERN for p in ("123", "132", "213", "312", "321")},
    "ordered_forest": FOREST, "area_sequence": AREA, "segner_bracketing": BRACKETING,
    "nonnesting_partition": NONNESTING_PARTITION, "nonnesting_matching": NONNESTING_MATCHING,
    "parallelogram_polyomino": POLYOMINO,
}
@cache
def _objects(family, n):
    return tuple(catalan.iterate(family, n))


ALL = [(family, name) for family, table in STATISTICS.items() for name in table]


def test_every_statistic_has_an_oracle_and_a_definition():
    assert len(ALL) >= 60
    assert {(f, s) for f, t in ORACLES.items() for s in t} == set(ALL)
    for family, table in STATISTICS.items():
        assert family in FAMILIES
        for name, stat in table.items():
            assert stat.name == name and stat.family == family and stat.description
            assert stat.func.__doc__ and len(stat.definition) > 15, stat.qualname


@pytest.mark.parametrize("family, name", ALL, ids=[f"{f}.{s}" for f, s in ALL])
def test_statistic_against_its_oracle(family, name):
    stat, oracle = STATISTICS[family][name], ORACLES[family][name]
    for n in range(MAX_N + 1):
        for x in _objects(family, n):
            assert stat(x) == oracle(x), (str(x), n)


def test_sage_named_statistics_exist():
    # every SageMath statistic of the issue, by our name (docs/tutorials/statistics.rst maps them)
    required = {
        "dyck_path": {"area", "bounce", "dinv", "major_index", "pyramid_weight", "height", "peaks",
                      "valleys", "double_rises", "initial_rises", "returns", "tunnels"},
        "avoiding_permutation": {"inversions", "major_index", "descents", "fixed_points", "peaks",
                                 "recoils", "saliances", "lis"},
        "binary_tree": {"canopy_zeros", "left_children", "height", "hook_number", "hook_product"},
        "noncrossing_partition": {"blocks", "singletons"},
        "noncrossing_matching": {"nestings"},
        "triangulation": {"ears", "degree_0"},
        "young_tableau": {"descents", "major_index"},
    }
    for family, names in required.items():
        assert names <= set(STATISTICS[family]), names - set(STATISTICS[family])


# -- classical equidistributions ------------------------------------------------------------------
NARAYANA = [
    ("dyck_path", "peaks", 0),
    ("ordered_tree", "leaves", 1),
    ("noncrossing_partition", "blocks", 0),
    ("noncrossing_matching", "short_arcs", 0),
    ("young_tableau", "descents", 0),
    ("avoiding_permutation", "runs", 0),
    ("avoiding_permutation", "lis", 0),
    ("lukasiewicz_word", "zeros", 1),
]
BALLOT = [
    ("dyck_path", "returns"),
    ("ordered_tree", "root_degree"),
    ("lukasiewicz_word", "root_degree"),
    ("noncrossing_matching", "outer_arcs"),
    ("avoiding_permutation", "components"),
    ("avoiding_permutation", "left_to_right_maxima"),
]


def _ballot(n, k):
    """k / (2n - k) * binomial(2n - k, n): Dyck paths of size n with k returns (1 <= k <= n)."""
    value = Fraction(k, 2 * n - k) * comb(2 * n - k, n)
    assert value.denominator == 1
    return int(value)


@pytest.mark.parametrize("family, name, first", NARAYANA)
def test_narayana_equidistribution(family, name, first):
    for n in range(first, MAX_N + 2):
        dist = catalan.distribution(family, name, n)
        expected = {k: catalan.narayana_number(n, k) for k in range(n + 1)}
        assert dist == {k: v for k, v in expected.items() if v}


@pytest.mark.parametrize("family, name", BALLOT)
def test_ballot_equidistribution(family, name):
    assert catalan.distribution(family, name, 0) == {0: 1}
    for n in range(1, MAX_N + 2):
        dist = catalan.distribution(family, name, n)
        assert dist == {k: _ballot(n, k) for k in range(1, n + 1)}


# -- the carried-statistics table ----------------------------------------------------------------
@pytest.mark.parametrize("claim", CARRIED, ids=lambda c: f"{c.bijection}:{c.source_stat}->{c.target_stat}")
def test_carried_claims(claim):
    b = BIJECTIONS[claim.bijection]
    source = catalan.statistic(b.source, claim.source_stat)
    target = catalan.statistic(b.target, claim.target_stat)
    for n in range(claim.min_n, MAX_N + 1):
        for x in catalan.iterate(b.source, n):
            assert target(b(x)) == claim.expected(source(x), n), (x, n)
    # and the claim is not vacuous: below min_n, when there is such a size, it fails
    if claim.min_n:
        (x,) = catalan.iterate(b.source, 0)
        assert target(b(x)) != claim.expected(source(x), 0)


def test_table_in_docstring_lists_every_claim():
    doc = carried_module.__doc__
    for c in CARRIED:
        b = BIJECTIONS[c.bijection]
        row = [line for line in doc.splitlines()
               if line.startswith(f"``{c.bijection}``") and f"{b.source}.{c.source_stat} " in line
               and f"{b.target}.{c.target_stat} " in line]
        assert len(row) == 1, c
        assert c.relation in row[0] and f"n >= {c.min_n}" in row[0]


def test_relations_compose_and_invert():
    rels = catalan.statistics.RELATIONS
    for r in rels.values():
        for s in rels.values():
            for x, n in [(0, 0), (3, 5), (7, 2)]:
                assert r.then(s)(x, n) == s(r(x, n), n)
                assert r.inverse()(r(x, n), n) == x
    assert rels["n - x"].then(rels["n - x"]).text == "equal"


# -- hand-checked values and errors -------------------------------------------------------------
def test_dyck_statistics_by_hand():
    p = catalan.DyckPath.parse("1101001100")
    values = {name: stat(p) for name, stat in STATISTICS["dyck_path"].items()}
    assert values["peaks"] == 3 and values["returns"] == 2 and values["height"] == 2
    assert values["area"] == 3 and values["valleys"] == 2 and values["major_index"] == 3 + 6
    # Haglund's book, Figure 3.1 style check: the staircase has bounce n(n-1)/2, the top path 0
    assert catalan.statistic("dyck_path", "bounce")(catalan.DyckPath.parse("10" * 5)) == 10
    assert catalan.statistic("dyck_path", "bounce")(catalan.DyckPath.parse("1" * 5 + "0" * 5)) == 0
    # SageMath's documented examples: tunnels of 1100 (centred) and the pyramid weight
    assert catalan.statistic("dyck_path", "tunnels")(catalan.DyckPath.parse("1100")) == 2
    assert catalan.statistic("dyck_path", "tunnels")(catalan.DyckPath.parse("11011100001100")) == 0
    assert catalan.distribution("dyck_path", "height", 4) == {1: 1, 2: 7, 3: 5, 4: 1}


def test_binary_tree_examples():
    # SageMath's canopee and hook_number examples
    t = catalan.BinaryTree.parse("[[[.,.],[[.,.],.]],[[.,.],[.,.]]]")
    assert catalan.statistic("binary_tree", "canopy_zeros")(t) == 4  # [0, 1, 0, 0, 1, 0, 1]
    assert catalan.statistic("binary_tree", "hook_number")(catalan.BinaryTree.parse("[[[.,.],.],[.,.]]")) == 1


def test_ears_two_ears_theorem():
    ears = catalan.statistic("triangulation", "ears")
    for n in range(2, MAX_N + 1):
        for t in catalan.Triangulation.iterate(n):
            assert 2 <= ears(t) <= (n + 2) // 2  # two ears theorem; ears never share a polygon side


def test_statistic_errors():
    with pytest.raises(UnknownStatistic, match="dyck_path has no statistic 'leaves'; choose one of "
                                               "area, bounce, dinv"):
        catalan.distribution("dyck_path", "leaves", 3)
    with pytest.raises(ValueError, match="unknown family 'dyck'"):
        catalan.distribution("dyck", "peaks", 3)
    with pytest.raises(UnknownStatistic, match="is one of dyck_path, not of ordered_tree"):
        catalan.distribution("ordered_tree", STATISTICS["dyck_path"]["peaks"], 3)
    with pytest.raises(ValueError, match="n must be a non-negative integer"):
        catalan.distribution("dyck_path", "peaks", -2)
    with pytest.raises(WrongFamily, match=r"takes a DyckPath, got .* of type BinaryTree"):
        catalan.statistic("dyck_path", "peaks")(catalan.BinaryTree.empty())
    with pytest.raises(ValueError, match="already has a statistic named 'peaks'"):
        catalan.statistics.register_statistic("dyck_path", "peaks", len, "x")
    assert catalan.distribution(catalan.DyckPath, STATISTICS["dyck_path"]["peaks"], 2) == {1: 1, 2: 1}
