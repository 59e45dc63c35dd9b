"""Distributions of Dyck-path statistics against SageMath's enumeration, at n = 10..14.

SageMath (passagemath-combinat) computes a distribution the way its users do:
``Counter(w.stat() for w in DyckWords(n))``. We call ``catalan.distribution("dyck_path", stat, n)``,
which uses a recurrence or dynamic program when one is known (every statistic below except
``pyramid_weight`` and ``tunnels``, which enumerate in both libraries). Before timing, the two
distributions are compared and must be equal. Figures are milliseconds of CPU time
(``time.process_time``) per distribution: ours the median of 5 runs, Sage's one run (at n = 14 it enumerates 2,674,440 paths, about a minute per
statistic). The whole run takes tens of minutes; ``python benchmarks/bench_statistics.py 10 11``
restricts the sizes, ``--max-n 12`` stops the table at n = 12 (Sage's 208,012 paths, a few
seconds per statistic) and ``--stats area peaks`` restricts the statistics.
``--with-goals`` runs the goal cases below (without ``--big``) after the table: ``make bench``
runs ``--max-n 12 --with-goals`` (``benchmarks/run_all.py``'s ``SIZES``).

``python benchmarks/bench_statistics.py --goals`` times the exact polynomial arithmetic of issue 22
instead: ``distribution("dyck_path", "area", n)`` and ``qt_catalan(n)`` against the previous
implementation (kept below as the baseline: the area program on Python integers with full
offsets and 64-bit-multiple slots; Haglund's recurrence with its q-binomial products), CPU time
(``time.process_time``), medians, the two alternated, each goal row marked met or not; sizes the
memory limit refuses are reported with the estimate. ``--goals --big`` adds the long rows (area
n = 300 and 500, the latter under a memory limit raised to 12 GiB; qt n = 40 and 50).

Also checked, without timing: the distributions of SageMath's ``Permutation`` statistics over
``Permutations(n, avoiding=[2, 3, 1])`` and of its ``BinaryTree`` statistics over
``BinaryTrees(n)`` equal those of ours for 1 <= n <= 7.
"""

from __future__ import annotations

import statistics
import sys
import time
from collections import Counter
from math import factorial
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np
from _timing import median_time, report, sized

import catalan
from catalan.limits import human_bytes
from catalan.statistics import distribution_method
from catalan.statistics.recurrences import RECURRENCE_BYTES, RECURRENCES

#: our statistic -> how SageMath's DyckWord computes it
SAGE_DYCK = {
    "area": lambda w: w.area(),
    "bounce": lambda w: w.bounce(),
    "dinv": lambda w: w.dinv(),
    "major_index": lambda w: w.major_index(),
    "peaks": lambda w: w.number_of_peaks(),
    "valleys": lambda w: w.number_of_valleys(),
    "returns": lambda w: w.number_of_touch_points(),
    "initial_rises": lambda w: w.number_of_initial_rises(),
    "double_rises": lambda w: w.number_of_double_rises(),
    "height": lambda w: max(w.heights()),
    "pyramid_weight": lambda w: w.pyramid_weight(),
    "tunnels": lambda w: w.number_of_tunnels(),
}

SAGE_PERMUTATION = {
    "inversions": lambda p: p.number_of_inversions(),
    "major_index": lambda p: p.major_index(),
    "descents": lambda p: p.number_of_descents(),
    "fixed_points": lambda p: p.number_of_fixed_points(),
    "peaks": lambda p: p.number_of_peaks(),
    "recoils": lambda p: p.number_of_recoils(),
    "saliances": lambda p: p.number_of_saliances(),
    "lis": lambda p: p.longest_increasing_subsequence_length(),
}

SAGE_BINARY = {
    "canopy_zeros": lambda t: list(t.canopee()).count(0) if not t.is_empty() else 0,
    "left_children": lambda t: t.number_of_left_nodes(),
    "height": lambda t: t.depth(),
    "hook_number": lambda t: t.hook_number(),
}


def _sage():
    try:
        from sage.combinat.binary_tree import BinaryTrees
        from sage.combinat.dyck_word import DyckWords
        from sage.combinat.permutation import Permutations
    except Exception:
        return None
    return DyckWords, Permutations, BinaryTrees


def _check_other_families(sage) -> None:
    _, permutations, binary_trees = sage
    for n in range(1, 8):
        for name, f in SAGE_PERMUTATION.items():
            theirs = dict(sorted(Counter(int(f(p)) for p in permutations(n, avoiding=[2, 3, 1])).items()))
            assert theirs == catalan.distribution("avoiding_permutation", name, n), (name, n)
        for name, f in SAGE_BINARY.items():
            theirs = dict(sorted(Counter(int(f(t)) for t in binary_trees(n)).items()))
            assert theirs == catalan.distribution("binary_tree", name, n), (name, n)
        # hook lengths: n! / prod(hooks) is Sage's q_hook_length_fraction at q = 1
        theirs = Counter(int(t.q_hook_length_fraction()(q=1)) for t in binary_trees(n))
        ours = Counter(factorial(n) // v for v in
                       (catalan.statistic("binary_tree", "hook_product")(t)
                        for t in catalan.iterate("binary_tree", n)))
        assert theirs == ours, n
    print("Permutation (231-avoiding) and BinaryTree statistics: distributions agree for 1 <= n <= 7")


# -- the previous implementation (main before this change), the baseline of --goals ------------
def prev_area(n: int) -> np.ndarray:
    """The area-sequence program on Python integers with 64-bit-multiple slots, full offsets."""
    from catalan.statistics.kronecker import count_bits, unpack
    if n == 0:
        return np.ones(1, dtype=np.int64)
    bits = count_bits(n)
    cells = [1]
    for _ in range(1, n):
        new = [0] * (len(cells) + 1)
        acc = 0
        for a in range(len(cells) - 1, -1, -1):
            acc += cells[a]
            cells[a] = 0
            new[a + 1] = acc << (bits * (a + 1))
        new[0] = acc
        cells = new
    return unpack(sum(cells), (n * (n - 1) // 2 + 1,), bits)


def prev_area_bytes(n: int) -> int:
    """The previous estimate: two generations of n cells of n(n-1)/2 + 1 slots."""
    from catalan.statistics.kronecker import count_bits, packed_bytes
    return 2 * (n + 1) * packed_bytes((n * (n - 1) // 2 + 1,), count_bits(n))


def prev_qt(n: int):
    """Haglund's recurrence with its q-binomial products on FLINT's fmpz_mpoly, then sympy."""
    import flint
    import sympy

    from catalan.statistics.recurrences import q_binomial
    ctx = flint.fmpz_mpoly_ctx.get(("q", "t"), "lex")
    q, t = ctx.gens()
    zero = ctx.from_dict({})
    qbin = {}

    def binomial(m, r):
        if (m, r) not in qbin:
            qbin[m, r] = ctx.from_dict({(i, 0): c for i, c in enumerate(q_binomial(m, r)) if c})
        return qbin[m, r]

    table = [[None] * (m + 1) for m in range(n + 1)]
    for m in range(1, n + 1):
        for k in range(1, m + 1):
            if k == m:
                table[m][k] = q ** (k * (k - 1) // 2)
                continue
            acc = zero
            for r in range(1, m - k + 1):
                acc += binomial(r + k - 1, r) * table[m - k][r]
            table[m][k] = acc * (t ** (m - k) * q ** (k * (k - 1) // 2))
    total = zero
    for k in range(1, n + 1):
        total += table[n][k]
    counts = {(int(e[0]), int(e[1])): int(c) for e, c in total.to_dict().items()} if n else {(0, 0): 1}
    return sympy.Poly.from_dict(counts, *sympy.symbols("q t"), domain="ZZ")


def prev_qt_bytes(n: int) -> int:
    """The previous estimate: the whole table at 0.3 of its bounding monomials."""
    def term_bytes(m):
        return 16 if 2 * m + 1 <= 62 else 16 + 24 + 8 * ((2 * m + 64) // 64)

    def tri(m):
        d = m * (m - 1) // 2
        return (d + 1) * (d + 2) // 2
    return sum(int(0.3 * m * tri(m)) * term_bytes(m) for m in range(1, n + 1)) + 250 * tri(n)


def _previous_distribution(n: int) -> dict[int, int]:
    """``distribution("dyck_path", "area", n)`` with the previous program and its estimate."""
    key = ("dyck_path", "area")
    saved = RECURRENCES[key], RECURRENCE_BYTES[key]
    RECURRENCES[key], RECURRENCE_BYTES[key] = prev_area, prev_area_bytes
    try:
        return catalan.distribution("dyck_path", "area", n)
    finally:
        RECURRENCES[key], RECURRENCE_BYTES[key] = saved


def _cpu(func) -> float:
    start = time.process_time()
    func()
    return time.process_time() - start


#: (kind, n, repeats, run the baseline): the goals are area n = 100 (0.1 s) and 500 (10 s),
#: qt_catalan n = 30 (1 s) and 50 (60 s)
GOAL_CASES = [("area", 30, 5, True), ("area", 60, 5, True), ("area", 100, 5, True),
              ("area", 200, 3, True), ("area", 300, 1, False), ("area", 500, 1, True),
              ("qt", 12, 5, True), ("qt", 20, 5, True), ("qt", 30, 3, True), ("qt", 40, 1, True),
              ("qt", 50, 1, True)]
GOALS = {("area", 100): 0.1, ("area", 500): 10.0, ("qt", 30): 1.0, ("qt", 50): 60.0}


def goals(big: bool) -> None:
    """Issue 22's goals: area at n = 100 and 500, qt_catalan at 30 and 50 (CPU seconds).

    Each row alternates ours and the baseline (the previous implementation), ours first, and
    prints the medians and their ratio; a size the memory limit refuses is reported with the
    estimate (for the baseline, its own estimate against the same limit). Without ``--big``
    the baseline is skipped where it would take minutes (qt n = 40, 50) and area n = 300, 500
    are not run; ``--big`` runs them, raising the memory limit to 12 GiB for area n = 500.
    """
    print("CPU seconds (process_time), medians; ours alternated with the previous implementation")
    for kind, n, repeat, with_baseline in GOAL_CASES:
        if not big and ((kind == "area" and n >= 300) or (kind == "qt" and n >= 40)):
            continue
        label = f"{'distribution area' if kind == 'area' else 'qt_catalan'} n={n}"
        ours_f = ((lambda n=n: catalan.distribution("dyck_path", "area", n)) if kind == "area"
                  else (lambda n=n: catalan.qt_catalan(n)))
        # the baseline goes the same way: distribution() with the previous area program in
        # the recurrence table, or the previous qt_catalan (its counts through Poly.from_dict)
        base_f = (lambda n=n: _previous_distribution(n)) if kind == "area" else (lambda n=n: prev_qt(n))
        base_need = prev_area_bytes(n) if kind == "area" else prev_qt_bytes(n)
        raised = 12 * 2**30 if (kind, n) == ("area", 500) else None
        old = catalan.set_memory_limit(raised) if raised else None
        old_work = catalan.set_work_limit(10**15)  # times are measured here, past the work limit
        ours_t, base_t, note = [], [], ""
        in_force = catalan.get_memory_limit()
        try:
            for _ in range(repeat):
                ours_t.append(_cpu(ours_f))
                if with_baseline and base_need <= catalan.get_memory_limit():
                    base_t.append(_cpu(base_f))
        except catalan.TooLarge as exc:
            print(f"{label:<30} ours refused: {exc}")
            continue
        finally:
            catalan.set_work_limit(old_work)
            if old is not None:
                catalan.set_memory_limit(old)
        if raised:
            note = f" (memory limit raised to {human_bytes(raised)})"
        ours_s = statistics.median(ours_t)
        goal = GOALS.get((kind, n))
        verdict = "" if goal is None else f"   goal {goal:g} s: {'met' if ours_s <= goal else 'NOT met'}"
        if base_t:
            base_s = statistics.median(base_t)
            print(f"{label:<30} ours {ours_s:>9.4f} s   previous {base_s:>9.4f} s   "
                  f"ratio {base_s / ours_s:,.1f}x{verdict}{note}")
        elif with_baseline and base_need > in_force:
            print(f"{label:<30} ours {ours_s:>9.4f} s   previous refused (estimate "
                  f"{human_bytes(base_need)} over {human_bytes(in_force)}){verdict}{note}")
        else:
            print(f"{label:<30} ours {ours_s:>9.4f} s   previous not run (minutes){verdict}{note}")


def main(argv: list[str] | None = None) -> None:
    argv = list(argv or [])
    if "--goals" in argv:
        goals("--big" in argv)
        return
    with_goals = "--with-goals" in argv
    argv = [a for a in argv if a != "--with-goals"]
    names = list(SAGE_DYCK)
    if "--stats" in argv:
        k = argv.index("--stats")
        names, argv = argv[k + 1:], argv[:k]
    top = 14
    if "--max-n" in argv:
        k = argv.index("--max-n")
        top, argv = int(argv[k + 1]), argv[:k] + argv[k + 2:]
    sizes = [int(a) for a in argv] or sized(list(range(10, top + 1)), [5])
    _table(names, sizes)
    if with_goals:
        goals(big=False)


def _table(names: list[str], sizes: list[int]) -> None:
    """Our distribution of each statistic at each size against Sage's enumeration, checked equal."""
    sage = _sage()
    if sage is None:
        print("SageMath (passagemath-combinat) is not installed: timing ours only")
    else:
        _check_other_families(sage)
    for n in sizes:
        for name in names:
            ours_s = median_time(lambda name=name, n=n: catalan.distribution("dyck_path", name, n))
            method = "recurrence" if "polynomial" in distribution_method("dyck_path", name, n) else "enumeration"
            baseline = None
            if sage is not None:
                words = sage[0]
                f = SAGE_DYCK[name]
                start = time.process_time()
                theirs = Counter(int(f(w)) for w in words(n))
                baseline = (time.process_time() - start) * 1e3
                assert dict(sorted(theirs.items())) == catalan.distribution("dyck_path", name, n), (name, n)
            report(f"n={n} {name} ({method})", ours_s * 1e3, baseline, unit="ms",
                   higher_is_better=False, baseline_name="Sage")


if __name__ == "__main__":
    main(sys.argv[1:])
