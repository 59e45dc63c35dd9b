"""The work limit's estimates against the CPU time they bound (catalan.limits, planning.lattice.work).

For each function the work limit guards (catalan's and planning's), at a few sizes: the median CPU time of the call, the
estimate (work units, about a nanosecond each) and their ratio. The estimates are meant as
upper bounds on this machine: a ratio below 1.0x is printed as ``UNDER`` and means the model
needs a larger constant. The baseline here is the measured time itself: what is compared is the
model, not two implementations. Run with ``python benchmarks/bench_work_limits.py``.
"""

from __future__ import annotations

import matplotlib
import numpy as np
from _timing import median_time, sized

import catalan
import planning
from catalan.bijections.verify import verify_work
from catalan.display.drawing import figure_size, render
from catalan.display.drawing_work import drawing_work, new_axes_box
from catalan.limits import display_work, rank_work
from catalan.numbers import ballot_number_work, catalan_number_work, narayana_number_work
from catalan.statistics.recurrences import RECURRENCE_WORK, local_counts_work
from planning.lattice.work import count_work, exact_work, plan_work

matplotlib.use("Agg")
for _module in ("pyplot", "backends.backend_svg", "backends.backend_agg", "backends.backend_pdf"):
    __import__(f"matplotlib.{_module}")  # before any estimate: their first-call terms are 0


#: One family per drawer (the others are pictured as one of these).
DRAWN = ("dyck_path", "parentheses", "lattice_path", "ordered_tree", "binary_tree", "triangulation",
         "noncrossing_partition", "noncrossing_matching", "avoiding_permutation", "young_tableau",
         "parallelogram_polyomino")


def _shapes(family: str, n: int) -> list[tuple[str, object]]:
    """A random object of size ``n`` and the images of the tallest and flattest Dyck paths."""
    cls = catalan.family_class(family)
    tall = catalan.convert(catalan.DyckPath((1,) * n + (0,) * n), cls)
    flat = catalan.convert(catalan.DyckPath((1, 0) * n), cls)
    return [("random", catalan.sample(family, n, rng=1)), ("tall", tall), ("flat", flat)]


def _cases() -> list[tuple[str, object, int]]:
    """(label, call, estimate in work units)."""
    n_count = sized((10**5, 10**6, 3 * 10**6), (3000,))
    n_rank = sized((3 * 10**3, 3 * 10**4, 10**5), (100,))
    n_binom = sized((10**4, 10**5, 3 * 10**5), (100,))
    n_draw = sized((30, 1000), (5,))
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
                      ballot_number_work(n, n // 2)))
        cases.append((f"narayana_number({n:,}, {n // 2:,})",
                      lambda n=n: catalan.narayana_number(n, n // 2),
                      narayana_number_work(n, n // 2)))
    for n in n_draw:
        for family in DRAWN:
            for kind, obj in _shapes(family, n):
                box = new_axes_box(figure_size(obj))
                for fmt in ("svg", "png", "pdf"):
                    cases.append((f"{fmt}({family}, {n:,}, {kind})",
                                  lambda o=obj, f=fmt: render(o, f), drawing_work(obj, box, fmt)))
        obj = catalan.sample("young_tableau", n, rng=1)
        cases.append((f"to_latex(young_tableau, {n:,})", lambda o=obj: catalan.to_latex(o),
                      display_work(n, "tikz")))
    tree = catalan.sample("binary_tree", sized(25_000, 50), rng=1)
    box = new_axes_box(figure_size(tree))
    for fmt in ("svg", "png"):  # catalan draw's case: the CLI refused it before the census
        cases.append((f"{fmt}(binary_tree, {tree.size:,}, random)",
                      lambda f=fmt: render(tree, f), drawing_work(tree, box, fmt)))
    checks = [*catalan.BIJECTIONS, *catalan.AUTOMORPHISMS]
    for n in sized((7, 8), (4,)):
        cases.append((f"verify({n}) (all {len(checks)})", lambda n=n: catalan.verify(n),
                      verify_work(n, checks)))
    n = sized(8, 4)  # each check alone: its own estimate must bound it too
    for name in checks:
        cases.append((f"verify({n}, [{name}])", lambda n=n, c=name: catalan.verify(n, [c]),
                      verify_work(n, [name])))
    return cases + _recurrence_cases() + _planning_cases()


def _recurrence_cases() -> list[tuple[str, object, int]]:
    """The statistics' recurrences through distribution(), as a user calls them."""
    rows = [("dyck_path", "height", (200, 400)), ("binary_tree", "height", (200, 400)),
            ("dyck_path", "hills", (200, 400)), ("dyck_path", "peak_heights", (100, 150)),
            ("dyck_path", "first_return", (1600, 3200)), ("binary_tree", "leaves", (1600, 3200)),
            ("dyck_path", "peaks", (20_000, 50_000)), ("dyck_path", "area", (100, 200))]
    cases: list[tuple[str, object, int]] = []
    for family, name, sizes in rows:
        for n in sized(sizes, (10,)):
            cases.append((f"distribution({family}, {name}, {n:,})",
                          lambda f=family, s=name, n=n: catalan.distribution(f, s, n),
                          RECURRENCE_WORK[family, name](n)))
    for n in sized((50, 100), (6,)):
        cases.append((f"joint_distribution(peaks, returns, {n})",
                      lambda n=n: catalan.statistics.joint_distribution(
                          "dyck_path", ["peaks", "returns"], n),
                      local_counts_work(["peaks", "returns"], n)))
    return cases


def _empty(n: int) -> planning.GridMap:
    """An empty ``n x n`` map: no path collides, so every sampled path runs its whole length."""
    return planning.GridMap(np.zeros((n, n), dtype=bool))


def _planning_cases() -> list[tuple[str, object, int]]:
    """plan(legs=1) with and without the exact optimum, and the exact solvers."""
    cases: list[tuple[str, object, int]] = []
    for n, budget in sized(((256, 1000), (1024, 1000), (4096, 200)), ((64, 50),)):
        grid = _empty(n)
        for pop in (10, 40):  # the plain loop of small batches and the vectorised one
            cases.append((f"plan({n}^2, legs=1, budget={budget}, pop {pop})",
                          lambda g=grid, b=budget, p=pop: planning.plan(
                              g, legs=1, budget=b, popsize=p, exact=False, rng=0),
                          plan_work((n, n), (0, 0), (n - 1, n - 1), budget=budget, exact=False)))
    for n in sized((128, 512), (32,)):
        grid = _empty(n)
        cases.append((f"plan({n}^2, legs=1, exact, budget 100)",
                      lambda g=grid: planning.plan(g, legs=1, budget=100, rng=0),
                      plan_work((n, n), (0, 0), (n - 1, n - 1), budget=100, exact=True)))
        cases.append((f"optimal_path({n}^2)", lambda g=grid: planning.optimal_path(g),
                      exact_work(n - 1, n - 1)))
    for n in sized((128, 256), (32,)):
        grid = _empty(n)
        for cost in ("clearance", "turns"):
            cases.append((f"optimal_path({n}^2, cost={cost})",
                          lambda g=grid, c=cost: planning.optimal_path(g, cost=c),
                          exact_work(n - 1, n - 1, cost)))
    for n in sized((64, 256), (16,)):
        grid = _empty(n)
        cases.append((f"count_paths({n}^2)", lambda g=grid: planning.count_paths(g),
                      count_work(n - 1, n - 1)))
        cases.append((f"sample_feasible({n}^2, size=10)",
                      lambda g=grid: planning.sample_feasible(g, size=10, rng=0),
                      count_work(n - 1, n - 1, 10)))
    return cases


def main() -> None:
    old = catalan.set_work_limit(10**15)  # measure past the default limit too
    old_memory = catalan.set_memory_limit(2**36)  # the work estimates, not the memory ones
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
        catalan.set_memory_limit(old_memory)


if __name__ == "__main__":
    main()
