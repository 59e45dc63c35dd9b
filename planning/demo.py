"""The demo (``make demo``): the catalan tour, then a reduced study of the paper with its report.

``python -m planning.demo --output DIR`` runs :mod:`catalan.tour` into ``DIR/catalan``, then
the study of the paper on all 20 maps and all 10 methods with fewer runs and evaluations
(5 runs of 500 evaluations instead of 20 of 1000) on two worker processes into
``DIR/study``, writes its report (``DIR/study/report.md`` with every figure as PNG, drawn by the workers),
prints the success table and says where everything went. Running it again reuses the stored
cells (``resume=True``). The full study is ``catalan-plan study -o DIR --workers 2``.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

__all__ = ["DEMO_CONFIG", "main"]

#: The reduced study of the demo (everything else at the paper's settings).
DEMO_CONFIG = {"runs": 5, "budget": 500, "seed": 2026}


def main(argv: list[str] | None = None) -> int:
    """Run the demo; ``--output DIR`` (default ``demo-output``), ``--workers N`` (default 2)."""
    parser = argparse.ArgumentParser(prog="python -m planning.demo", description=__doc__)
    parser.add_argument("--output", default="demo-output", help="output folder")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    args = parser.parse_args(argv)
    out = Path(args.output)

    from catalan import tour

    tour.main(["--output", str(out / "catalan")])
    print()

    from planning.study import ConfigMismatch, Study, store, success_table, write_report

    study = Study(**DEMO_CONFIG)
    c = study.config
    folder = out / "study"
    print(f"The paper's study, reduced: {len(c['maps'])} maps x {len(c['methods'])} methods x "
          f"{c['runs']} runs x {c['budget']} evaluations, {args.workers} workers")
    start = time.perf_counter()
    try:
        stored = len(store.read_cells(folder)) if store.read_manifest(folder) else 0
        result = study.run(folder, resume=True, workers=args.workers)
    except ConfigMismatch as exc:
        print(f"  {exc}\n  starting the demo study afresh in {folder}")
        for name in (store.MANIFEST, store.CELLS):
            (folder / name).unlink(missing_ok=True)
        shutil.rmtree(folder / "maps", ignore_errors=True)
        stored = 0
        result = study.run(folder, workers=args.workers)
    ran = time.perf_counter() - start
    evals = sum(cell.nfev for cell in result.cells)
    reused = f" ({stored} stored cells reused)" if stored else ""
    print(f"  {len(result.cells)} cells, {evals:,} path evaluations in {ran:.1f} s{reused}\n")
    print("Success ratio (share of runs with a collision-free best path):\n")
    print(success_table(result))
    start = time.perf_counter()
    report = write_report(result, workers=args.workers)
    print(f"\nreport with all figures (PNG) written in {time.perf_counter() - start:.1f} s")
    print(f"  report:  {report.resolve()}")
    print(f"  figures: {(folder / 'figures').resolve()}")
    print(f"  cells:   {(folder / store.CELLS).resolve()}")
    print(f"  catalan tour: {(out / 'catalan').resolve()}")
    print("The full study of the paper (20 runs x 1000 evaluations): "
          "catalan-plan study --workers 2 -o paper-study")
    return 0


if __name__ == "__main__":
    sys.exit(main())
