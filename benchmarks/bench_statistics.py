"""Distributions of Dyck-path statistics against SageMath's enumeration, at n = 10..14.

SageMath (passagemath-combinat) computes a distribution the way its users do:
``Counter(w.stat() for w in DyckWords(n))``. We call ``catalan.distribution("dyck_path", stat, n)``,
which uses a recurrence or dynamic program when one is known (every statistic below except
``pyramid_weight`` and ``tunnels``, which enumerate in both libraries). Before timing, the two
distributions are compared and must be equal. Figures are milliseconds per distribution: ours
the median of 5 runs, Sage's one run (at n = 14 it enumerates 2,674,440 paths, about a minute per
statistic). The whole run takes tens of minutes; ``python benchmarks/bench_statistics.py 10 11``
restricts the sizes and ``--stats area peaks`` the statistics.

``python benchmarks/bench_statistics.py --goals`` times the exact polynomial arithmetic of issue 22
instead: ``distribution("dyck_path", "area", n)`` and ``qt_catalan(n)`` against the recurrences
they replaced (numpy arrays of Python integers past n = 35, kept below as the baseline), CPU time
(``time.process_time``), medians, the two alternated; sizes the memory limit refuses are
reported with the estimate. ``--goals --big`` raises the memory limit to 8 GiB for
``qt_catalan(50)``.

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
from catalan.statistics import distribution_method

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


# -- the recurrences before issue 22 (the baseline of --goals) ----------------------------------
def _old_convolve(a, b):
    out = np.zeros(len(a) + len(b) - 1, dtype=object)
    for i, x in enumerate(a):
        if x:
            out[i:i + len(b)] += x * b
    return out


def old_area(n: int) -> np.ndarray:
    """Carlitz-Riordan on numpy arrays (int64 up to n = 35, Python integers beyond)."""
    dtype = np.int64 if catalan.catalan_number(n + 1) < 2**62 else object
    polys = [np.ones(1, dtype=dtype)]
    for m in range(n):
        out = np.zeros(m * (m + 1) // 2 + 1, dtype=dtype)
        for k in range(m + 1):
            prod = (np.convolve(polys[k], polys[m - k]) if dtype is np.int64
                    else _old_convolve(polys[k], polys[m - k]))
            out[k:k + len(prod)] += prod
        polys.append(out)
    return polys[n]


def old_qt(n: int) -> np.ndarray:
    """Haglund's recurrence on dense numpy matrices."""
    from catalan.statistics.recurrences import q_binomial
    dtype = np.int64 if catalan.catalan_number(n + 1) < 2**62 else object
    size = n * (n - 1) // 2 + 1 if n else 1
    table = [[None] * (m + 1) for m in range(n + 1)]
    for m in range(1, n + 1):
        sm = m * (m - 1) // 2 + 1
        for k in range(1, m + 1):
            mat = np.zeros((sm, sm), dtype=dtype)
            qk = k * (k - 1) // 2
            if k == m:
                mat[qk, 0] = 1
            else:
                for r in range(1, m - k + 1):
                    sub = table[m - k][r]
                    rows, cols = sub.shape
                    for e, c in enumerate(q_binomial(r + k - 1, r)):
                        if c:
                            mat[qk + e:qk + e + rows, m - k:m - k + cols] += c * sub
            table[m][k] = mat
    out = np.zeros((size, size), dtype=dtype)
    for k in range(1, n + 1):
        out += table[n][k]
    return out


def _cpu(func, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.process_time()
        func()
        times.append(time.process_time() - start)
    return statistics.median(times)


def goals(big: bool) -> None:
    """Issue 22's goals: area at n = 100 and 500, qt_catalan at 30 and 50 (CPU seconds)."""
    print("CPU seconds (process_time), medians; ours alternated with the pre-flint baseline")
    cases = [("area", 30, 5, True), ("area", 60, 3, True), ("area", 100, 3, False),
             ("area", 200, 1, False), ("area", 500, 1, False),
             ("qt", 12, 3, True), ("qt", 20, 3, True), ("qt", 30, 1, False), ("qt", 50, 1, False)]
    for kind, n, repeat, with_baseline in cases:
        ours_f = ((lambda n=n: catalan.distribution("dyck_path", "area", n)) if kind == "area"
                  else (lambda n=n: catalan.qt_catalan(n)))
        base_f = (lambda n=n: old_area(n)) if kind == "area" else (lambda n=n: old_qt(n))
        label = f"{'distribution area' if kind == 'area' else 'qt_catalan'} n={n}"
        old_limit = catalan.set_memory_limit(8 * 2**30) if big and (kind, n) == ("qt", 50) else None
        try:
            ours_t = base_t = None
            for _ in range(repeat):  # alternate: ours, baseline, ours, ...
                ours_t = (ours_t or []) + [_cpu(ours_f, 1)]
                if with_baseline:
                    base_t = (base_t or []) + [_cpu(base_f, 1)]
        except catalan.TooLarge as exc:
            print(f"{label:<34} refused: {exc}")
            continue
        finally:
            if old_limit is not None:
                catalan.set_memory_limit(old_limit)
        ours_s = statistics.median(ours_t)
        if base_t:
            base_s = statistics.median(base_t)
            print(f"{label:<34} ours {ours_s:>9.4f} s   baseline {base_s:>9.4f} s   "
                  f"ratio {base_s / ours_s:,.1f}x")
        else:
            print(f"{label:<34} ours {ours_s:>9.4f} s   baseline: not run (minutes)")


def main(argv: list[str] | None = None) -> None:
    argv = list(argv or [])
    if "--goals" in argv:
        goals("--big" in argv)
        return
    names = list(SAGE_DYCK)
    if "--stats" in argv:
        k = argv.index("--stats")
        names, argv = argv[k + 1:], argv[:k]
    sizes = [int(a) for a in argv] or sized(list(range(10, 15)), [5])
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
                start = time.perf_counter()
                theirs = Counter(int(f(w)) for w in words(n))
                baseline = (time.perf_counter() - start) * 1e3
                assert dict(sorted(theirs.items())) == catalan.distribution("dyck_path", name, n), (name, n)
            report(f"n={n} {name} ({method})", ours_s * 1e3, baseline, unit="ms",
                   higher_is_better=False, baseline_name="Sage")


if __name__ == "__main__":
    main(sys.argv[1:])
