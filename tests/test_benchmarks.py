"""The benchmarks cannot rot unseen: every one runs end to end at tiny sizes (``--quick``).

The figures printed in that mode measure nothing (one timing of a tiny case); what is tested is
that each ``benchmarks/bench_*.py`` still runs against the current API, its baselines skipped
when they are not installed. ``make bench`` runs the real measurements.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BENCHMARKS = sorted(p.stem for p in (ROOT / "benchmarks").glob("bench_*.py"))


@pytest.mark.slow
def test_every_benchmark_runs_quick():
    env = {**os.environ, "MPLBACKEND": "Agg",
           "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "run_all.py"), "--quick"],
                          capture_output=True, text=True, env=env, cwd=ROOT, check=False,
                          timeout=900)
    assert done.returncode == 0, f"run_all.py --quick failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    for name in BENCHMARKS:
        assert f"--- {name} took" in done.stdout, f"{name} did not run to its end"
