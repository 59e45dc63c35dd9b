"""The work limit's estimates against the CPU time they bound (catalan.limits).

For each function the work limit guards, at a few sizes: the median CPU time of the call, the
estimate (work units, about a nanosecond each) and their ratio. The estimates are meant as
upper bounds on this machine: a ratio below 1.0x is printed as ``UNDER`` and means the model
needs a larger constant. The baseline here is the measured time itself: what is compared is the
model, not two implementations. Run with ``python benchmarks/bench_work_limits.py``.
"""

from __future__ import annotations

import matplotlib
from _timing import median_time, sized

import catalan
from catalan.limits import display_work, rank_work
from catalan.numbers import binomial_work, catalan_number_work

matplotlib.use("Agg")


def _cases() -> list[tuple[str, object, int]]:
    """(label, call, estimate in work units)."""
    n_count = sized((10**5, 10**6, 3 * 10**6), (3000,))
    n_rank = sized((3 * 10**3, 3 * 10**4, 10**5), (100,))
    n_binom = sized((10**4, 10**5, 3 * 10**5), (100,))
    n_draw = sized((100, 1000), (5,))
    cases: list[tuple[str, object, int]] = []
    for n in n_count:
        cases.append((f"catalan_number({n:,})", lambda n=n: catalan.catalan_number(n),
                      catalan_number_work(n)))
    for n in n_rank:
        total = catalan.catalan_number(n)
        cases.append((f"unrank(dyck_path, {n:,})",
                      lambda n=n, t=total: catalan.unrank("dyck_path", n, t // 3), rank_work(n)))
    for n in n_binom:
        cases.append((f"ballot_number({n:,}, {n // 2:,})",
                      lambda n=n: catalan.ballot_number(n, n // 2),
                      binomial_work(n + n // 2, n // 2)))
        cases.append((f"narayana_number({n:,}, {n // 2:,})",
                      lambda n=n: catalan.narayana_number(n, n // 2),
                      2 * binomial_work(n, n // 2)))
    for n in n_draw:
        for family in ("young_tableau", "triangulation", "noncrossing_partition", "dyck_path"):
            obj = catalan.sample(family, n, rng=1)
            cases.append((f"to_svg({family}, {n:,})", lambda o=obj: catalan.to_svg(o),
                          display_work(n)))
            cases.append((f"to_png({family}, {n:,})", lambda o=obj: catalan.to_png(o),
                          display_work(n)))
            cases.append((f"to_latex({family}, {n:,})", lambda o=obj: catalan.to_latex(o),
                          display_work(n, "tikz")))
    return cases


def main() -> None:
    old = catalan.set_work_limit(10**15)  # measure past the default limit too
    try:
        print(f"{'call':<44} {'CPU s':>9} {'estimate s':>11} {'estimate/CPU':>13}")
        worst = float("inf")
        for label, call, units in _cases():
            cpu = median_time(call, repeat=3)
            ratio = units / 1e9 / max(cpu, 1e-9)
            worst = min(worst, ratio)
            flag = "" if ratio >= 1 else "  UNDER"
            print(f"{label:<44} {cpu:>9.3f} {units / 1e9:>11.3f} {ratio:>12.1f}x{flag}", flush=True)
        print(f"smallest estimate/CPU: {worst:.2f}x (>= 1.0x: every estimate an upper bound here)")
    finally:
        catalan.set_work_limit(old)


if __name__ == "__main__":
    main()
