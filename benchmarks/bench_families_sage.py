"""The families of issue 22 against SageMath (passagemath-combinat): the same sets, and the time
to enumerate them.

For each family Sage has, the set of our objects of size n equals Sage's for every n up to
``--max-n`` (default 9): the permutations avoiding each pattern of S_3 (``Permutations(n,
avoiding=...)``; at n = 0 with ``Permutations(0)``, as Sage's avoiding class of size 0 is
empty although the empty permutation avoids every pattern), Dyck words (``DyckWords``), their area sequences
(``DyckWord.to_area_sequence``), binary trees (``BinaryTrees``), ordered trees and forests
(``OrderedTrees(n + 1)``; a forest is the list of the root's subtrees), Segner bracketings (the
binary trees, a letter per leaf), noncrossing and nonnesting set partitions (``SetPartitions``
filtered by ``is_noncrossing`` / ``is_nonnesting``), noncrossing and nonnesting matchings
(``PerfectMatchings(2n)`` filtered likewise, n <= 6) and, for 1 <= n <= 8, parallelogram
polyominoes (``ParallelogramPolyominoes(n + 1)``: Sage's size is the semiperimeter; compared as
sets of cells, which needs passagemath-modules). Where Sage names a bijection we also have, the two are compared
object by object and the number of agreements is printed (they may use other conventions: that
is reported, not asserted). Then the enumeration time at ``--time-n`` (default 9): the median CPU
time of three runs each, alternating ours and Sage's, and the ratio.

Run with the bench virtualenv: ``.venv-bench/bin/python benchmarks/bench_families_sage.py``.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable, Iterable
from itertools import permutations

import catalan

PATTERNS = {
    (1, 2, 3): "avoiding_123_permutation",
    (1, 3, 2): "avoiding_132_permutation",
    (2, 1, 3): "avoiding_213_permutation",
    (2, 3, 1): "avoiding_permutation",
    (3, 1, 2): "avoiding_312_permutation",
    (3, 2, 1): "avoiding_321_permutation",
}

# Sage's DyckWord methods that are bijections onto a permutation class, and our family for it
SAGE_MAPS = {
    "to_312_avoiding_permutation": "avoiding_312_permutation",
    "to_321_avoiding_permutation": "avoiding_321_permutation",
    "to_132_avoiding_permutation": "avoiding_132_permutation",
    "to_123_avoiding_permutation": "avoiding_123_permutation",
}


def _sage() -> dict | None:
    try:
        from sage.combinat.binary_tree import BinaryTrees
        from sage.combinat.dyck_word import DyckWords
        from sage.combinat.ordered_tree import OrderedTrees
        from sage.combinat.permutation import Permutations
    except Exception:
        return None
    found = {"DyckWords": DyckWords, "Permutations": Permutations, "BinaryTrees": BinaryTrees,
             "OrderedTrees": OrderedTrees}
    try:
        from sage.combinat.set_partition import SetPartitions
        found["SetPartitions"] = SetPartitions
    except Exception:
        pass
    try:
        from sage.combinat.perfect_matching import PerfectMatchings
        found["PerfectMatchings"] = PerfectMatchings
    except Exception:
        pass
    try:  # needs sage.matrix: passagemath-modules (in the bench extra)
        from sage.combinat.parallelogram_polyomino import ParallelogramPolyominoes
        found["ParallelogramPolyominoes"] = ParallelogramPolyominoes
    except Exception:
        pass
    return found


def _sage_cells(polyomino) -> frozenset[tuple[int, int]]:
    """A Sage parallelogram polyomino's cells as (x, y): column j of row i of ``get_array()``."""
    return frozenset((j, i) for i, row in enumerate(polyomino.get_array())
                     for j, cell in enumerate(row) if cell)


def _our_cells(polyomino) -> frozenset[tuple[int, int]]:
    return frozenset((x, y) for x, (bottom, top) in enumerate(polyomino.columns)
                     for y in range(bottom, top + 1))


def _blocks(blocks) -> frozenset[frozenset[int]]:
    return frozenset(frozenset(int(v) for v in b) for b in blocks)


def _sage_bracketing(tree) -> str:
    """Sage binary tree -> our bracketing text, iteratively (a letter per empty subtree)."""
    out: list[str] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, str):
            out.append(t)
        elif t.is_empty():
            out.append("x")
        else:
            stack.extend([")", t[1], t[0]])
            out.append("(")
    return "".join(out)


def _sage_tree_text(tree) -> str:
    """Sage ordered tree -> our bracket text, iteratively."""
    out: list[str] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, str):
            out.append(t)
            continue
        out.append("[")
        stack.append("]")
        stack.extend(reversed(list(t)))
    return "".join(out)


def _ours(family: str, n: int, key: Callable) -> set:
    return {key(x) for x in catalan.iterate(family, n)}


def check_sets(sage: dict, max_n: int) -> list[str]:
    """Compare the sets for n = 0..max_n; return the failures (an empty list when all agree)."""
    failures = []
    perms, dyck = sage["Permutations"], sage["DyckWords"]
    for n in range(max_n + 1):
        for pattern, family in PATTERNS.items():
            # Sage's Permutations(0, avoiding=...) is empty, though the empty permutation (the
            # one element of Permutations(0)) avoids every pattern; compare n = 0 with the latter
            source = perms(0) if n == 0 else perms(n, avoiding=[list(pattern)])
            theirs = {tuple(int(v) for v in p) for p in source}
            if theirs != _ours(family, n, lambda x: x.values):
                failures.append(f"{family} n={n}")
        words = [tuple(int(s) for s in w) for w in dyck(n)]
        if set(words) != _ours("dyck_path", n, lambda x: x.steps):
            failures.append(f"dyck_path n={n}")
        areas = {tuple(int(a) for a in w.to_area_sequence()) for w in dyck(n)}
        if areas != _ours("area_sequence", n, lambda x: x.values):
            failures.append(f"area_sequence n={n}")
        bracketings = {_sage_bracketing(t) for t in sage["BinaryTrees"](n)}
        if bracketings != _ours("segner_bracketing", n, str):
            failures.append(f"segner_bracketing n={n}")
        trees = {_sage_tree_text(t) for t in sage["OrderedTrees"](n + 1)}
        if trees != _ours("ordered_tree", n, str):
            failures.append(f"ordered_tree n={n}")
        if {t[1:-1] for t in trees} != _ours("ordered_forest", n, str):
            failures.append(f"ordered_forest n={n}")
        if "SetPartitions" in sage:
            parts = [p for p in sage["SetPartitions"](n)] if n else []
            for family, test in (("noncrossing_partition", "is_noncrossing"),
                                 ("nonnesting_partition", "is_nonnesting")):
                theirs = {_blocks(p) for p in parts if getattr(p, test)()} if n else {frozenset()}
                if theirs != _ours(family, n, lambda x: _blocks(x.blocks)):
                    failures.append(f"{family} n={n}")
        if "PerfectMatchings" in sage and n <= MATCHING_MAX_N:
            matchings = list(sage["PerfectMatchings"](2 * n)) if n else []
            for family, test in (("noncrossing_matching", "is_noncrossing"),
                                 ("nonnesting_matching", "is_nonnesting")):
                theirs = ({tuple(sorted(tuple(sorted(int(v) for v in a)) for a in m))
                           for m in matchings if getattr(m, test)()} if n else {()})
                if theirs != _ours(family, n, lambda x: x.arcs):
                    failures.append(f"{family} n={n}")
        if "ParallelogramPolyominoes" in sage and 1 <= n <= POLYOMINO_MAX_N:
            # Sage's size is the semiperimeter, ours the semiperimeter less one
            theirs = {_sage_cells(p) for p in sage["ParallelogramPolyominoes"](n + 1)}
            if theirs != _ours("parallelogram_polyomino", n, _our_cells):
                failures.append(f"parallelogram_polyomino n={n}")
    return failures


#: Sage's polyominoes are slow to list: compare them up to this size.
POLYOMINO_MAX_N = 8
#: Sage lists all (2n - 1)!! perfect matchings to filter them: up to this size.
MATCHING_MAX_N = 6


def compared(sage: dict) -> list[str]:
    """The families whose sets :func:`check_sets` compares with this Sage."""
    names = ["the six pattern classes", "dyck_path", "area_sequence", "segner_bracketing",
             "ordered_tree", "ordered_forest"]
    if "SetPartitions" in sage:
        names += ["noncrossing_partition", "nonnesting_partition"]
    if "PerfectMatchings" in sage:
        names += [f"noncrossing_matching and nonnesting_matching (n <= {MATCHING_MAX_N})"]
    if "ParallelogramPolyominoes" in sage:
        names.append(f"parallelogram_polyomino (1 <= n <= {POLYOMINO_MAX_N})")
    return names


def compare_maps(sage: dict, max_n: int) -> None:
    """Print, for each Sage DyckWord-to-permutation map, on how many words it equals ours."""
    for method, family in SAGE_MAPS.items():
        agree = total = 0
        for n in range(max_n + 1):
            for w in sage["DyckWords"](n):
                if not hasattr(w, method):
                    break
                theirs = tuple(int(v) for v in getattr(w, method)())
                ours = catalan.convert(catalan.DyckPath(tuple(int(s) for s in w)), family).values
                agree += theirs == ours
                total += 1
        if total:
            print(f"  DyckWord.{method} vs convert(dyck_path -> {family}): equal on {agree} of "
                  f"{total} words (n <= {max_n})")
        else:
            print(f"  DyckWord.{method}: not in this Sage")


def _median_cpu(func: Callable[[], object], repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.process_time()
        func()
        times.append(time.process_time() - start)
    return statistics.median(times)


def _consume(items: Iterable) -> int:
    return sum(1 for _ in items)


def time_enumeration(sage: dict, n: int) -> None:
    """Median CPU time to list each permutation class at size n, ours and Sage's, alternating."""
    perms = sage["Permutations"]
    print(f"  enumeration at n = {n} (median CPU of 3, alternating; the machine may be shared):")
    for pattern, family in PATTERNS.items():
        ours: list[float] = []
        theirs: list[float] = []
        for k in range(3):
            runs = [("ours", lambda f=family: _consume(catalan.iterate(f, n))),
                    ("sage", lambda p=pattern: _consume(perms(n, avoiding=[list(p)])))]
            for who, func in runs if k % 2 == 0 else runs[::-1]:
                (ours if who == "ours" else theirs).append(_median_cpu(func, 1))
        a, b = statistics.median(ours), statistics.median(theirs)
        print(f"    {family:26s} ours {a * 1e3:8.1f} ms   Sage {b * 1e3:8.1f} ms   "
              f"Sage/ours {b / a if a else float('inf'):6.1f}")


def _brute_check(max_n: int) -> list[str]:
    """Without Sage: our pattern classes against all n! permutations (a weaker, local check)."""
    failures = []
    for n in range(min(max_n, 8) + 1):
        for family in PATTERNS.values():
            cls = catalan.family_class(family)
            good = set()
            for p in permutations(range(1, n + 1)):
                try:
                    cls(p)
                except catalan.InvalidObject:
                    continue
                good.add(p)
            if good != _ours(family, n, lambda x: x.values):
                failures.append(f"{family} n={n}")
    return failures


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=9)
    parser.add_argument("--time-n", type=int, default=9)
    args = parser.parse_args(argv or [])
    sage = _sage()
    if sage is None:
        print("SageMath (passagemath-combinat) is not installed: checking the permutation classes "
              "against all permutations instead (n <= 8)")
        failures = _brute_check(args.max_n)
        print("  all equal" if not failures else f"  DIFFER: {', '.join(failures)}")
        return
    start = time.perf_counter()
    empty = len(list(sage["Permutations"](0, avoiding=[[1, 2, 3]])))
    print(f"  note: Sage's Permutations(0, avoiding=[[1, 2, 3]]) has {empty} element(s), "
          f"Permutations(0) has {len(list(sage['Permutations'](0)))}; n = 0 is compared with the latter")
    failures = check_sets(sage, args.max_n)
    if "ParallelogramPolyominoes" not in sage:
        print("  note: sage.combinat.parallelogram_polyomino did not import (it needs sage.matrix, "
              "from passagemath-modules): polyominoes not compared")
    print(f"  compared: {', '.join(compared(sage))}")
    print(f"  sets equal to Sage's for n <= {args.max_n}: "
          f"{'all of them' if not failures else 'NO: ' + ', '.join(failures)} "
          f"({time.perf_counter() - start:.1f} s)")
    compare_maps(sage, min(args.max_n, 7))
    time_enumeration(sage, args.time_n)


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
