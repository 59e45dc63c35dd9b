"""Why numba in the reachable decoders: the compiled ``follow``/``tighten`` against the vectorised code.

:meth:`planning.ReachableTable.follow` and :meth:`~planning.ReachableTable.tighten` run a
compiled kernel when the stacked per-column tables fit the cache, and the vectorised
column-by-column numpy code otherwise (a long leg on a large map); both give the same climbs
(tests/planning/lattice/test_reachable.py). This prints the median CPU time per decoded path
of each on ``map11`` for a batch of 200 paths (a study generation of one map: 20 runs x
population 10), alternating the order, and their ratio.

``python benchmarks/bench_reachable.py``
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import median_time, report, sized


def main(argv: list[str] | None = None) -> None:
    from planning import benchmark_maps
    from planning.lattice.frame import Frame
    from planning.lattice.reachable import ReachableTable, reachable_table

    frame = Frame.of(benchmark_maps()["map11"])
    compiled = reachable_table(frame, "segment")
    plain = ReachableTable(frame, "segment", compiled.reach)
    plain._rows["stacked"] = None  # the code path of a table too large to stack
    m = sized(200, 20)
    targets = np.random.default_rng(0).uniform(0, frame.b, size=(frame.a, m))
    climbs = compiled.follow(targets)
    compiled.tighten(climbs, 2)  # compile (or load the cache) before timing
    jobs = {
        "follow": (lambda: compiled.follow(targets), lambda: plain.follow(targets)),
        "tighten (width 2)": (lambda: compiled.tighten(climbs, 2),
                              lambda: plain.tighten(climbs, 2)),
    }
    for label, (ours, theirs) in jobs.items():
        times = {"ours": [], "theirs": []}
        for k in range(sized(4, 1)):  # alternate the order
            order = (("ours", ours), ("theirs", theirs))
            for key, func in order if k % 2 == 0 else order[::-1]:
                times[key].append(median_time(func, repeat=3, number=5))
        per_path = {k: 1e6 * float(np.median(v)) / m for k, v in times.items()}
        report(f"reachable {label}, map11, per path", per_path["ours"], per_path["theirs"],
               unit="us", higher_is_better=False, baseline_name="vectorised numpy")


if __name__ == "__main__":
    main(sys.argv[1:])
