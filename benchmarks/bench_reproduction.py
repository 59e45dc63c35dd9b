"""The reproduction's goals: the fast report, the full command, and the richer encodings.

1. The full study's report (eight figures and ``report.md`` with its bootstrap intervals)
   drawn by two forked workers, against the same report drawn in one process. Goal: <= 5 s.
2. ``catalan-plan study --workers 2`` on the full study (compute and report, wall time, one
   run). Goal: <= 30 s.
3. Each encoding of :data:`planning.ENCODINGS` with the paper's budget (20 maps x 10 methods
   x 20 runs x 1000 evaluations, population 10): the best method (most maps solved in every
   run, then the lowest median gap over all runs), its maps solved in every run and its
   median gap to the exact optimum; the paper's one-alpha encoding is the baseline. Goal:
   some method solves every run of all 20 maps with a median gap <= 1 %.

``python benchmarks/bench_reproduction.py [--runs R]``: ``--runs`` sets the runs per cell of
part 3 (default 20, the paper's; ``make bench`` runs 5, a quarter of the six studies' CPU time;
parts 1 and 2 always use the full study).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import QUICK, median_wall_time

from planning import ENCODINGS
from planning.cli import main as cli_main
from planning.study import Study, write_report
from planning.study.compare import best_method

# --quick (run_all.py): one map, one run, a tiny budget; the full study otherwise
SMALL = {"maps": ["map01"], "runs": 1, "budget": 20} if QUICK else {}
SMALL_ARGS = ["--maps", "map01", "--runs", "1", "--budget", "20", "--no-report", "--workers", "1"] if QUICK else []


def report_times() -> None:
    result = Study(**SMALL).run(workers=1 if QUICK else 2)
    if QUICK:  # the report's figures take most of a quick run: written once, in one process
        with tempfile.TemporaryDirectory() as tmp:
            write_report(result, tmp, progress=False, workers=1)
        return
    with tempfile.TemporaryDirectory() as tmp:
        # wall times: the two workers are forked processes, whose CPU time process_time misses
        two = median_wall_time(lambda: write_report(result, tmp, progress=False, workers=2),
                               repeat=3)
        one = median_wall_time(lambda: write_report(result, tmp, progress=False, workers=1),
                               repeat=3)
    print(f"full study report (8 figures + report.md): {two:.2f} s wall with 2 workers, "
          f"{one:.2f} s wall in one process ({one / two:.2f}x; goal <= 5 s)")


def command_time() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        cli_main(["study", "--workers", "2", "-o", str(Path(tmp) / "s"), *SMALL_ARGS])
        wall = time.perf_counter() - start
    print(f"catalan-plan study --workers 2 (compute and report): {wall:.1f} s (goal <= 30 s)")


def encodings(runs: int) -> None:
    rows = []
    options = SMALL or {"runs": runs}
    print(f"encodings: 20 maps x 10 methods x {options['runs']} runs x "
          f"{options.get('budget', 1000)} evaluations each", flush=True)
    for name in ENCODINGS:
        result = Study(encoding=name, **options).run(workers=1 if QUICK else 2)
        method, solved, median, worst = best_method(result)
        rows.append((name, method, solved, median, worst))
        print(f"encoding {name!r}: best method {method}, {solved}/20 maps solved in every run, "
              f"median gap {median * 100:.2f} % (worst map's median {worst * 100:.2f} %)",
              flush=True)
    paper = rows[0]
    best = min(rows, key=lambda r: (-r[2], r[3]))
    goal = best[2] == 20 and best[3] <= 0.01
    print(f"best encoding {best[0]!r} ({best[1]}) against the paper's ({paper[1]}): "
          f"{best[2]} vs {paper[2]} maps always solved, median gap {best[3] * 100:.2f} % vs "
          f"{paper[3] * 100:.2f} % ({paper[3] / max(best[3], 1e-12):.2f}x lower); goal "
          f"(all 20 maps, median gap <= 1 %): {'met' if goal else 'not met'}")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=20, help="runs per cell of the encodings part")
    args = parser.parse_args([] if argv is None else argv)
    report_times()
    command_time()
    encodings(args.runs)


if __name__ == "__main__":
    main(sys.argv[1:])
