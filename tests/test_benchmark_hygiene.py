"""The benchmarks measure CPU time and use only public names of the packages (issue 18)."""

from __future__ import annotations

import ast
import importlib.util
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BENCHMARKS = ROOT / "benchmarks"


def _timing():
    spec = importlib.util.spec_from_file_location("_timing_under_test", BENCHMARKS / "_timing.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_median_time_is_cpu_time_and_median_wall_time_is_wall_time() -> None:
    timing = _timing()
    def nap() -> None:  # sleeping costs (almost) no CPU time
        time.sleep(0.05)

    assert timing.median_time(nap, repeat=1) < 0.02
    assert timing.median_wall_time(nap, repeat=1) >= 0.045


def _private_uses(path: Path) -> list[str]:
    """Private names (or modules) of catalan/planning imported by a benchmark."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            parts = node.module.split(".")
            if parts[0] not in ("catalan", "planning"):
                continue
            if any(p.startswith("_") for p in parts):
                found.append(f"{path.name}:{node.lineno} from {node.module}")
            found += [f"{path.name}:{node.lineno} {a.name}" for a in node.names
                      if a.name.startswith("_")]
        elif isinstance(node, ast.Import):
            found += [f"{path.name}:{node.lineno} import {a.name}" for a in node.names
                      if a.name.split(".")[0] in ("catalan", "planning")
                      and any(p.startswith("_") for p in a.name.split("."))]
    return found


def test_benchmarks_import_only_public_names() -> None:
    found = [hit for path in sorted(BENCHMARKS.glob("*.py")) for hit in _private_uses(path)]
    assert found == []


def test_the_private_import_check_can_fail(tmp_path: Path) -> None:
    bad = tmp_path / "bench_bad.py"
    bad.write_text("from planning.lattice.sampler import _cached_frame\nimport catalan._lazy\n")
    assert len(_private_uses(bad)) == 2
