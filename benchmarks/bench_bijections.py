"""Conversions out of Dyck paths against SageMath's ``DyckWord.to_*`` maps, at n = 10 and n = 1000.

For each size, the same fixed-seed uniform random Dyck paths are converted by ``catalan.convert``
(the public entry point: route lookup included) and by passagemath-combinat's
``DyckWord.to_binary_tree()``, ``to_ordered_tree()``, ``to_noncrossing_partition()`` and
``to_312_avoiding_permutation()`` on ``DyckWord`` objects built beforehand. Before timing, the
outputs are compared: the binary trees (``1L0R`` in both), ordered trees (contour in both) and
noncrossing partitions agree exactly. Sage's last map targets 312-avoiding permutations while
our family is the 231-avoiding (stack-sortable) one; the two are inverse permutations of each
other (checked here), so we time both our 231 map alone and our map followed by inverting the
permutation (giving the very 312-avoider Sage returns), and the ratio is taken on the latter.

Figures are microseconds per call, medians over repeats and over the paths. Sage's 312 map at
n = 1000 takes seconds per call, so it is timed once on one path.

Then every registered bijection (:data:`catalan.BIJECTIONS`), forward and inverse, on objects
of size 10^5 (``--quick``: 200) of its source family: a uniform random one and the deepest one
(the Dyck path of n up steps then n down steps, converted), CPU milliseconds per call, median of
3; ours alone (Sage has most of these maps only as Python recursions or not at all). The
summary gives the smallest, median and largest time and the slowest maps.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np
from _timing import median_time, report, sized

import catalan


def _sage():
    try:
        from sage.combinat.dyck_word import DyckWord
    except Exception:
        return None
    return DyckWord


def _random_paths(n: int, count: int, seed: int) -> list[catalan.DyckPath]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        steps = np.array([1] * n + [0] * (n + 1))
        rng.shuffle(steps)
        cut = int(np.argmin(np.cumsum(np.where(steps == 1, 1, -1)))) + 1  # cycle lemma
        word = np.concatenate([steps[cut:], steps[:cut]])[:-1]
        out.append(catalan.DyckPath(int(s) for s in word))
    return out


def _inverse(values: tuple[int, ...]) -> tuple[int, ...]:
    out = [0] * len(values)
    for i, v in enumerate(values, start=1):
        out[v - 1] = i
    return tuple(out)


def _to_312(path: catalan.DyckPath) -> tuple[int, ...]:
    return _inverse(catalan.convert(path, "avoiding_permutation").values)


def _check_agreement(paths, words) -> None:
    def flat(obj) -> str:
        return str(obj).replace(" ", "")

    for p, w in zip(paths, words):
        assert flat(catalan.convert(p, "binary_tree")) == flat(w.to_binary_tree())
        assert str(catalan.convert(p, "ordered_tree")) == flat(w.to_ordered_tree()).replace(",", "")
        ours = {frozenset(b) for b in catalan.convert(p, "noncrossing_partition").blocks}
        assert ours == {frozenset(b) for b in w.to_noncrossing_partition()}
        if p.size <= 100:
            assert _to_312(p) == tuple(w.to_312_avoiding_permutation())


def _time_each(func, items, *, repeat: int, number: int) -> float:
    return float(np.median([median_time(lambda x=x: func(x), repeat=repeat, number=number)
                            for x in items])) * 1e6


def _large(n: int) -> None:
    """Every bijection both ways on a random and on the deepest object of size ``n``."""
    rng = np.random.default_rng(1)
    deepest = catalan.DyckPath([1] * n + [0] * n)
    rows = []
    for name, bijection in catalan.BIJECTIONS.items():
        for direction, family, func in (("forward", bijection.source, bijection.forward),
                                        ("inverse", bijection.target, bijection.inverse)):
            for kind, obj in (("random", catalan.sample(family, n, rng=rng)),
                              ("deepest", catalan.convert(deepest, family))):
                rows.append((median_time(lambda f=func, o=obj: f(o), repeat=3) * 1e3,
                             f"{name} {direction} ({kind})"))
    rows.sort()
    times = [t for t, _ in rows]
    print(f"every bijection both ways at size {n:,} ({len(rows)} calls: random and deepest "
          f"objects), CPU ms per call: smallest {times[0]:.1f}, median {float(np.median(times)):.1f}, "
          f"largest {times[-1]:.1f}")
    for t, label in rows[-5:]:
        print(f"  {label:<46} {t:>9.1f} ms")


def main() -> None:
    dyck_word = _sage()
    if dyck_word is None:
        print("passagemath-combinat is not importable: printing our figures alone")
    for n, count in sized(((10, 20), (1000, 5)), ((10, 2), (40, 1))):
        paths = _random_paths(n, count, seed=n)
        words = None if dyck_word is None else [dyck_word(list(p.steps)) for p in paths]
        if words is not None:
            _check_agreement(paths, words)
        number = 200 if n == 10 else 5
        print(f"conversions of Dyck paths, n = {n} ({count} random paths), microseconds per call")
        cases = [
            ("binary_tree", "to_binary_tree", lambda p: catalan.convert(p, "binary_tree")),
            ("ordered_tree", "to_ordered_tree", lambda p: catalan.convert(p, "ordered_tree")),
            ("noncrossing_partition", "to_noncrossing_partition",
             lambda p: catalan.convert(p, "noncrossing_partition")),
        ]
        for family, method, ours_func in cases:
            ours = _time_each(ours_func, paths, repeat=5, number=number)
            theirs = None
            if words is not None:
                theirs = _time_each(lambda w, m=method: getattr(w, m)(), words, repeat=3,
                                    number=20 if n == 10 else 1)
            report(f"dyck -> {family} n={n}", ours, theirs, unit="us/call",
                   higher_is_better=False, baseline_name=f"Sage {method}")
        ours_231 = _time_each(lambda p: catalan.convert(p, "avoiding_permutation"), paths,
                              repeat=5, number=number)
        print(f"{f'dyck -> avoiding_permutation (231) n={n}':<48} ours {ours_231:>14,.1f} us/call"
              "    (our family: 231-avoiders; Sage has no 231 map)")
        ours_312 = _time_each(_to_312, paths, repeat=5, number=number)
        theirs = None
        if words is not None:
            if n == 10:
                theirs = _time_each(lambda w: w.to_312_avoiding_permutation(), words, repeat=3,
                                    number=20)
            else:
                first = words[0]
                theirs = median_time(first.to_312_avoiding_permutation, repeat=1) * 1e6
        report(f"dyck -> 312-avoider (231 map + inverse) n={n}", ours_312, theirs, unit="us/call",
               higher_is_better=False, baseline_name="Sage to_312_avoiding_permutation")
    _large(sized(10**5, 200))


if __name__ == "__main__":
    main()
