"""Exact counting: the ballot and Narayana numbers against math.comb, and against catalan_number.

* ``catalan.ballot_number(n, n // 2)`` and ``catalan.narayana_number(n, n // 2)`` against the
  same numbers by :func:`math.comb` (``(n - k + 1) * comb(n + k, k) // (n + 1)`` and
  ``comb(n, k) * comb(n, k - 1) // n``), the formulas they used up to session 3; each result
  is checked equal to the baseline's.
* ``catalan.ballot_number(n, n)`` (the Catalan number, through the ballot formula) and
  ``catalan.narayana_number(n, n // 2)`` (a result of about the same ``2n`` bits) against
  ``catalan.catalan_number(n)``: a ratio near 1.0x means they are as fast as it.

At n = 10^4, 10^5 and 3 * 10^5 against math.comb (11.5 s at 10^6), 10^4 to 10^6 against
catalan_number. CPU times (``time.process_time``), medians of repeats taken in
alternating order (ours, the baseline, the baseline, ours, ...), in one process run.
"""

from __future__ import annotations

import sys
from math import comb
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import paired_median_times, report, sized

import catalan


def _against_comb(n: int, repeat: int) -> None:
    k = n // 2
    assert catalan.ballot_number(n, k) == (n - k + 1) * comb(n + k, k) // (n + 1)
    assert catalan.narayana_number(n, k) == comb(n, k) * comb(n, k - 1) // n
    ours, theirs = paired_median_times(lambda: catalan.ballot_number(n, k),
                                       lambda: (n - k + 1) * comb(n + k, k) // (n + 1), repeat=repeat)
    report(f"ballot_number({n:,}, {k:,})", ours * 1e3, theirs * 1e3, unit="ms",
           higher_is_better=False, baseline_name="math.comb")
    ours, theirs = paired_median_times(lambda: catalan.narayana_number(n, k),
                                       lambda: comb(n, k) * comb(n, k - 1) // n, repeat=repeat)
    report(f"narayana_number({n:,}, {k:,})", ours * 1e3, theirs * 1e3, unit="ms",
           higher_is_better=False, baseline_name="math.comb")


def _against_catalan_number(n: int, repeat: int) -> None:
    k = n // 2
    ours, theirs = paired_median_times(lambda: catalan.ballot_number(n, n),
                                       lambda: catalan.catalan_number(n), repeat=repeat)
    report(f"ballot_number({n:,}, {n:,})", ours * 1e3, theirs * 1e3, unit="ms",
           higher_is_better=False, baseline_name="catalan_number")
    ours, theirs = paired_median_times(lambda: catalan.narayana_number(n, k),
                                       lambda: catalan.catalan_number(n), repeat=repeat)
    report(f"narayana_number({n:,}, {k:,})", ours * 1e3, theirs * 1e3, unit="ms",
           higher_is_better=False, baseline_name="catalan_number")


def main() -> None:
    catalan.catalan_number(3000)  # numpy's import, out of the first timing
    print("ballot and Narayana numbers against math.comb, ms per call (CPU, medians, alternating)")
    for n in sized((10**4, 10**5, 3 * 10**5), (100, 3000)):  # comb takes 11 s at 10^6
        _against_comb(n, 3 if n > 10**5 else 7)
    print("the same against catalan_number(n), ms per call (CPU, medians, alternating)")
    for n in sized((10**4, 10**5, 10**6), (100, 3000)):
        _against_catalan_number(n, 5 if n >= 10**6 else 7)


if __name__ == "__main__":
    main()
