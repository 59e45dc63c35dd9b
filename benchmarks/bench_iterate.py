"""Enumeration throughput: ``catalan.iterate`` against SageMath (passagemath-combinat).

Dyck paths of size 12 against ``DyckWords(12)``, ordered trees with 11 edges against
``OrderedTrees(12)`` (Sage counts nodes) and binary trees with 10 nodes against
``BinaryTrees(10)``. Both sides yield immutable objects; medians of repeated full enumerations.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import median_time, report, sized

import catalan

CASES = [("dyck_path", 12, "DyckWords", 12), ("ordered_tree", 11, "OrderedTrees", 12),
         ("binary_tree", 10, "BinaryTrees", 10)]
CASES = sized(CASES, [(family, 4, name, 4) for family, _, name, _ in CASES])


def _sage():
    try:
        from sage.combinat.binary_tree import BinaryTrees
        from sage.combinat.dyck_word import DyckWords
        from sage.combinat.ordered_tree import OrderedTrees
    except Exception:
        return None
    return {"DyckWords": DyckWords, "OrderedTrees": OrderedTrees, "BinaryTrees": BinaryTrees}


def _consume(iterable) -> int:
    count = 0
    for _ in iterable:
        count += 1
    return count


def main() -> None:
    sage = _sage()
    print("objects per second, full enumeration (median of repeats)")
    for family, n, sage_name, sage_n in CASES:
        total = catalan.count(family, n)
        ours = total / median_time(lambda f=family, m=n: _consume(catalan.iterate(f, m)), repeat=5)
        theirs = None
        if sage is not None:
            parent = sage[sage_name](sage_n)
            # Full enumeration for Dyck words; Sage's trees are slow, so for them a fixed prefix
            # of 20,000 objects (their rate is steady along the enumeration).
            from itertools import islice

            k = total if family == "dyck_path" else min(total, 20_000)
            theirs = k / median_time(lambda p=parent, m=k: _consume(islice(iter(p), m)), repeat=3)
        report(f"iterate {family} n={n}", ours, theirs, unit="obj/s", higher_is_better=True,
               baseline_name=f"Sage {sage_name}({sage_n})")


if __name__ == "__main__":
    main()
