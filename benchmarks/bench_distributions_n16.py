"""Every statistic without a polynomial-time method, at n = 16 (issue 22: at most 10 s each).

One row per registered statistic whose :func:`catalan.distribution_method` at n = 16 is an
enumeration of packed words (:mod:`catalan.statistics.vectorised`: numpy passes or the compiled
kernels). Each row gives, in CPU seconds (``time.process_time``):

* ours at n = 16 (C_16 = 35,357,670 objects), one run after a warm-up at n = 5 (which loads
  the compiled kernels from numba's cache, or compiles them), against the 10 s goal;
* ours and the baseline at n = 11 (58,786 objects), in alternating order, the median of three:
  the baseline is the object-at-a-time enumeration (the statistic's own function on every
  object of ``catalan.iterate``, which is what ``distribution`` did before), with the ratio.

``python benchmarks/bench_distributions_n16.py [--every K] [WORD ...]`` runs the rows whose
family or statistic name contains one of the words; ``--every K`` keeps every K-th of those rows
(in registry order), a sample: each row takes about 8 s of CPU, the 85 rows well over half an
hour on two shared cores, so ``make bench`` runs every 8th (``benchmarks/run_all.py``'s
``SIZES``).
"""

from __future__ import annotations

import statistics
import sys
import time
from collections import Counter
from functools import partial

from _timing import QUICK, sized

import catalan
from catalan.statistics.distributions import distribution_method
from catalan.statistics.vectorised import vectorised_distribution

GOAL_S = 10.0


def _cpu(func) -> float:
    start = time.process_time()
    func()
    return time.process_time() - start


def _ours(fam: str, name: str, n: int) -> object:
    return vectorised_distribution(fam, [name], n)


def _objects(fam: str, func, n: int) -> object:
    return Counter(func(x) for x in catalan.iterate(fam, n))


def rows(words: list[str]) -> list[tuple[str, str]]:
    """The statistics distributed by enumerating packed words at n = 16."""
    out = []
    for fam, table in catalan.STATISTICS.items():
        for name in table:
            if words and not any(w in fam or w in name for w in words):
                continue
            if distribution_method(fam, name, 16).startswith("vectorised"):
                out.append((fam, name))
    return out


def main(argv: list[str] | None = None) -> None:
    words = list(sys.argv[1:] if argv is None else argv)
    every = 1
    if "--every" in words:
        at = words.index("--every")
        every = int(words[at + 1])
        del words[at:at + 2]
    big, small = sized(16, 6), sized(11, 5)
    todo = rows(words)[::every]
    if every > 1:
        print(f"(a sample: every {every}th of the rows)")
    if QUICK:
        todo = todo[:: max(1, len(todo) // 8)]
    print(f"{len(todo)} statistics enumerated as packed words; ours at n = {big} (goal "
          f"{GOAL_S:.0f} s CPU), and at n = {small} against object-at-a-time enumeration")
    print(f"{'family.statistic':<48} {'n=' + str(big):>8} {'goal':>5} {'ours':>9} "
          f"{'objects':>9} {'ratio':>8}")
    met = 0
    for fam, name in todo:
        func = catalan.statistic(fam, name).func
        vectorised_distribution(fam, [name], 5)  # warm-up: load or compile the kernel
        ours_small, base_small = [], []
        for rep in range(1 if QUICK else 3):
            pair = (("ours", ours_small), ("objects", base_small))
            for kind, sink in pair if rep % 2 == 0 else pair[::-1]:
                sink.append(_cpu(partial(_ours, fam, name, small) if kind == "ours"
                                 else partial(_objects, fam, func, small)))
        ours, base = statistics.median(ours_small), statistics.median(base_small)
        t_big = _cpu(partial(catalan.distribution, fam, name, big))
        ok = t_big <= GOAL_S
        met += ok
        print(f"{fam + '.' + name:<48} {t_big:>7.2f}s {'yes' if ok else 'NO':>5} {ours:>8.4f}s "
              f"{base:>8.3f}s {base / max(ours, 1e-9):>7.0f}x", flush=True)
    print(f"goal met by {met} of {len(todo)} statistics (CPU time on this machine, shared or not)")


if __name__ == "__main__":
    main()
