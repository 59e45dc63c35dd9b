"""Run every benchmark in this folder: each ``bench_*.py`` module's ``main()``, in name order.

Each benchmark times our code and its named baseline in the same process run and prints both
figures and their ratio (medians of repeated timings). ``python benchmarks/run_all.py NAME ...``
runs only the modules whose name contains one of the given words.

``--quick`` runs every benchmark end to end at tiny sizes with one timing per figure (seconds in
all; baselines that are not installed are skipped as in a full run): the figures mean nothing,
but a benchmark that no longer runs fails. ``make test`` runs it (tests/test_benchmarks.py).

``make bench`` runs the full suite, each benchmark at its own default sizes except those listed
in :data:`SIZES`, whose defaults take too long for one sitting: they run at the sizes given
there (the sizes the docs' figures were measured at). ``--full`` runs those at their defaults
too.
"""

from __future__ import annotations

import importlib.util
import inspect
import os
import resource
import sys
import time
from pathlib import Path

#: The arguments ``make bench`` gives the benchmarks whose default sizes take too long for one
#: sitting (``--full``: none). bench_movingai's defaults (all 1000 problems of the .scen file and
#: 100 queries on each other map, three timed runs each) took over 30 minutes on the shared two
#: cores.
#: bench_distributions_n16's 85 statistics at n = 16 take about 8 s of CPU each (over 25
#: minutes of wall time at a load of 12): every 8th statistic is run. bench_statistics's Sage
#: table costs about 45 s of Sage CPU per statistic at n = 14 (12 statistics) and a quarter of
#: that at n = 13: ``make bench`` stops it at n = 12 and adds the goal cases of issue 22 (area to
#: n = 200, qt_catalan to n = 30; ``--goals --big`` has the long ones).
#:
#: On the shared two cores a niced ``make bench`` gets a tenth of a core or less, so the whole
#: run is kept to about a quarter of an hour of CPU: bench_movingai on every 50th problem and 10
#: queries per other map (docs/maps.rst's table is the issue's sample ``--scen-every 20 --queries
#: 50 --large --large-queries 50``); bench_costs on 5 queries per map and bench_few_legs on 10 (docs/maps.rst: 5 and 50;
#: defaults 20 and 50); bench_reproduction's six encoding studies at 5 runs per cell (default
#: 20, the paper's; its report and command figures use the full study).
SIZES: dict[str, list[str]] = {
    "bench_costs": ["--queries", "5"],
    "bench_distributions_n16": ["--every", "8"],  # 85 rows of about 8 s CPU each in full
    "bench_few_legs": ["--queries", "10"],
    "bench_movingai": ["--scen-every", "50", "--queries", "10"],
    "bench_reproduction": ["--runs", "5"],
    "bench_statistics": ["--max-n", "12", "--with-goals"],  # n = 10..14 in full, no goals
}


def _cpu_seconds() -> float:
    """CPU time of this process and of its finished child processes (user + system)."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    full = "--full" in argv
    argv = [a for a in argv if a not in ("--quick", "--full")]
    if quick:
        os.environ["CATALAN_BENCH_QUICK"] = "1"  # read by _timing when the first module loads
    here = Path(__file__).resolve().parent
    took: list[tuple[str, float, float]] = []
    for path in sorted(here.glob("bench_*.py")):
        if argv and not any(word in path.stem for word in argv):
            continue
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
        assert spec is not None and spec.loader is not None
        spec.loader.exec_module(module)
        print(f"\n=== {path.stem} ===", flush=True)
        start, cpu = time.perf_counter(), _cpu_seconds()
        if "argv" in inspect.signature(module.main).parameters:  # never run_all's own words
            args = [] if quick or full else SIZES.get(path.stem, [])
            if args:
                print(f"(make bench sizes: {' '.join(args)}; run_all.py --full for the defaults)")
            module.main(args)
        else:
            module.main()
        wall, cpu = time.perf_counter() - start, _cpu_seconds() - cpu
        took.append((path.stem, wall, cpu))
        print(f"--- {path.stem} took {wall:.1f} s wall, {cpu:.1f} s CPU (with its finished "
              f"child processes)", flush=True)
    if len(took) > 1:
        print("\nbenchmark                     wall s     CPU s")
        for stem, wall, cpu in took:
            print(f"{stem:<28} {wall:>7.1f} {cpu:>9.1f}")
        print(f"{'total':<28} {sum(t[1] for t in took):>7.1f} {sum(t[2] for t in took):>9.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
