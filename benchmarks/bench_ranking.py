"""Ranking, unranking, bulk arrays, Gray orders and uniform sampling against SageMath.

* ``catalan.rank`` / ``catalan.unrank`` on Dyck paths at n = 10 and n = 1000 against
  ``DyckWords(n).rank`` / ``DyckWords(n).unrank`` (passagemath-combinat), on the same indices.
  Sage ranks and unranks by iterating up to the index, so at n = 1000 it is not run.
* ``catalan.enumerate_array`` at n = 14..16 (words per second, the whole array built) against
  iterating ``DyckWords(n)`` (a prefix of 50,000 words; Sage's rate is steady along the order).
* Gray-order iteration of Dyck words at n = 13: the reused-buffer mode of
  ``catalan.iter_dyck_gray`` and immutable objects from ``catalan.iterate(..., order="gray")``;
  binary trees in rotation order at n = 12. Sage has no Gray order for these, so our figures are
  printed alone.
* ``catalan.sample("dyck_path", 10**4)`` against ``DyckWords(10**4).random_element()``.

Times are medians of repeats, in one process run.
"""

from __future__ import annotations

import sys
from itertools import islice
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np
from _timing import median_time, report, sized

import catalan


def _sage():
    try:
        from sage.combinat.dyck_word import DyckWord, DyckWords
    except Exception:
        return None
    return DyckWord, DyckWords


def _consume(iterable) -> int:
    count = 0
    for _ in iterable:
        count += 1
    return count


def _rank_unrank(sage) -> None:
    print("rank / unrank of Dyck paths, microseconds per call (median over the same indices)")
    for n in sized((10, 1000), (10, 40)):
        total = catalan.catalan_number(n)
        rng = np.random.default_rng(n)
        if n == 10:
            indices = [100, 5000, 15000, 16000]
        else:
            indices = [int(x) * total // 10**6 for x in rng.integers(0, 10**6, size=8)]
        paths = [catalan.unrank("dyck_path", n, i) for i in indices]
        repeat = 7
        ours_unrank = np.median([median_time(lambda i=i, n=n: catalan.unrank("dyck_path", n, i),
                                             repeat=repeat, number=20 if n == 10 else 3)
                                 for i in indices]) * 1e6
        ours_rank = np.median([median_time(lambda p=p: catalan.rank(p), repeat=repeat,
                                           number=20 if n == 10 else 3) for p in paths]) * 1e6
        theirs_unrank = theirs_rank = None
        if sage is not None and n == 10:
            dyck_word, dyck_words = sage
            parent = dyck_words(n)
            words = [dyck_word(list(p.steps)) for p in paths]
            assert [list(parent.unrank(i)) for i in indices] == [list(p.steps) for p in paths]
            assert [parent.rank(w) for w in words] == indices
            theirs_unrank = np.median([median_time(lambda i=i, parent=parent: parent.unrank(i), repeat=3)
                                       for i in indices]) * 1e6
            theirs_rank = np.median([median_time(lambda w=w, parent=parent: parent.rank(w), repeat=3)
                                     for w in words]) * 1e6
        if n == 10:
            report(f"unrank dyck_path n={n}", ours_unrank, theirs_unrank, unit="us/call",
                   higher_is_better=False, baseline_name="Sage DyckWords")
            report(f"rank dyck_path n={n}", ours_rank, theirs_rank, unit="us/call",
                   higher_is_better=False, baseline_name="Sage DyckWords")
        else:  # Sage iterates up to the index: C_1000 has 598 digits
            for label, value in (("unrank", ours_unrank), ("rank", ours_rank)):
                print(f"{label + f' dyck_path n={n}':<48} ours {value:>14,.1f} us/call    "
                      "Sage: not run (it iterates up to the index)")
    n = sized(10_000, 50)
    index = catalan.catalan_number(n) // 3
    path = catalan.unrank("dyck_path", n, index)
    t_unrank = median_time(lambda: catalan.unrank("dyck_path", n, index), repeat=3)
    t_rank = median_time(lambda: catalan.rank(path), repeat=3)
    print(f"{'unrank / rank dyck_path n=10000':<48} ours {t_unrank * 1e3:,.1f} / {t_rank * 1e3:,.1f} ms"
          " per call (no baseline)")


def _arrays(sage) -> None:
    print("enumerate_array: Dyck words per second (the whole packed uint64 array)")
    for n in sized((14, 15, 16), (6,)):
        total = catalan.catalan_number(n)
        ours = total / median_time(lambda n=n: catalan.enumerate_array("dyck_path", n), repeat=3)
        theirs = None
        if sage is not None:
            parent = sage[1](n)
            k = sized(50_000, 100)
            theirs = k / median_time(lambda p=parent, k=k: _consume(islice(iter(p), k)), repeat=3)
        report(f"enumerate_array dyck_path n={n}", ours, theirs, unit="words/s",
               higher_is_better=True, baseline_name="Sage iterate DyckWords")


def _gray() -> None:
    print("Gray-order iteration, objects per second (no Sage counterpart; ours alone)")
    n = sized(13, 5)
    total = catalan.catalan_number(n)
    cases = [
        ("dyck cool-lex, reused buffer", lambda: _consume(catalan.iter_dyck_gray(n, reuse=True))),
        ("dyck cool-lex, tuples", lambda: _consume(catalan.iter_dyck_gray(n))),
        ("dyck_path objects, order='gray'",
         lambda: _consume(catalan.iterate("dyck_path", n, order="gray"))),
        ("parentheses objects, order='gray'",
         lambda: _consume(catalan.iterate("parentheses", n, order="gray"))),
    ]
    for label, func in cases:
        rate = total / median_time(func, repeat=3)
        print(f"{label + f' n={n}':<48} ours {rate:>14,.1f} obj/s")
    m = sized(12, 5)
    rate = catalan.catalan_number(m) / median_time(
        lambda: _consume(catalan.iterate("binary_tree", m, order="gray")), repeat=3)
    print(f"{f'binary_tree rotations, order=gray n={m}':<48} ours {rate:>14,.1f} obj/s")
    lex = total / median_time(lambda: _consume(catalan.iterate("dyck_path", n)), repeat=3)
    print(f"{f'(for scale: dyck_path lex iterate n={n})':<48} ours {lex:>14,.1f} obj/s")


def _sample(sage) -> None:
    print("uniform sampling, milliseconds per object")
    n = sized(10_000, 50)
    rng = np.random.default_rng(0)
    ours = median_time(lambda: catalan.sample("dyck_path", n, rng=rng), repeat=7, number=5) * 1e3
    theirs = None
    if sage is not None:
        parent = sage[1](n)
        theirs = median_time(parent.random_element, repeat=5) * 1e3
    report(f"sample dyck_path n={n}", ours, theirs, unit="ms", higher_is_better=False,
           baseline_name="Sage random_element")
    big = sized(10**6, 100)
    t = median_time(lambda: catalan.sample("dyck_path", big, rng=rng), repeat=3)
    print(f"{'sample dyck_path n=10^6':<48} ours {t * 1e3:,.1f} ms (no baseline)")
    t = median_time(lambda: catalan.sample_array(10, rng=rng, size=sized(100_000, 100)), repeat=3)
    print(f"{'sample_array n=10, 100,000 words':<48} ours {100_000 / t:,.0f} words/s (no baseline)")


def main() -> None:
    sage = _sage()
    if sage is None:
        print("passagemath-combinat is not importable: printing our figures alone")
    _rank_unrank(sage)
    _arrays(sage)
    _gray()
    _sample(sage)


if __name__ == "__main__":
    main()
