"""Start-up time: ``import catalan`` against ``import networkx``, and the two command lines' ``--help``.

Each figure is the median CPU time (user + system, of the child process) of a fresh interpreter
running one statement, over several runs; ours and the baseline alternate, so that a change of
load during the run hits both alike. The interpreter's own start-up (``python -c pass``) is
measured the same way and subtracted, so the figures are the import itself. The goals (issue 21):
``import catalan`` at most 1.5 times ``import networkx``; ``catalan --help`` and
``catalan-plan --help`` each well under half a second.

As an installed package runs: each statement runs once first, not timed, with bytecode writing
allowed (``PYTHONDONTWRITEBYTECODE`` unset for the children), so every run reads the cached
bytecode as networkx's installed one is read; with the variable set, every ``import catalan``
compiled its ~100 modules anew and cost three times more.
"""

from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import report

REPEAT = 9


_ENV = {key: value for key, value in os.environ.items() if key != "PYTHONDONTWRITEBYTECODE"}
_ENV["MPLBACKEND"] = "Agg"


def _child_cpu(code: str) -> float:
    """CPU seconds of a fresh ``python -c code`` (user + system time of the child)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, "-c", code], check=True, stdout=subprocess.DEVNULL,
                   env=_ENV)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _medians(codes: dict[str, str], repeat: int) -> dict[str, float]:
    times: dict[str, list[float]] = {name: [] for name in codes}
    names = list(codes)
    for name in names:  # warm-up, not timed: writes the bytecode caches
        _child_cpu(codes[name])
    for i in range(repeat):
        for name in names if i % 2 == 0 else reversed(names):
            times[name].append(_child_cpu(codes[name]))
    return {name: statistics.median(values) for name, values in times.items()}


def main(repeat: int = REPEAT) -> None:
    codes = {
        "bare": "pass",
        "catalan": "import catalan",
        "networkx": "import networkx",
        "catalan --help": "import sys; sys.argv = ['catalan', '--help']\n"
                          "from catalan.cli import main\ntry: main()\nexcept SystemExit: pass",
        "catalan-plan --help": "import sys; sys.argv = ['catalan-plan', '--help']\n"
                               "from planning.cli import main\ntry: main()\nexcept SystemExit: pass",
        "catalan-plan solve --help": "import sys; sys.argv = ['catalan-plan', 'solve', '--help']\n"
                                     "from planning.cli import main\ntry: main()\n"
                                     "except SystemExit: pass",
    }
    med = _medians(codes, repeat)
    bare = med.pop("bare")
    ms = {name: 1000 * max(value - bare, 1e-6) for name, value in med.items()}
    print(f"interpreter start-up alone: {1000 * bare:.0f} ms CPU (subtracted below); "
          f"median of {repeat}")
    report("import catalan (ms CPU, lower is better)", ms["catalan"], ms["networkx"],
           unit="ms", higher_is_better=False, baseline_name="import networkx")
    print(f"  goal: import catalan <= 1.5x import networkx; "
          f"measured {ms['catalan'] / ms['networkx']:.2f}x")
    for name in ("catalan --help", "catalan-plan --help"):
        print(f"{name:<48} ours {ms[name]:>14,.1f} ms         (goal: well under 500 ms)")
    name = "catalan-plan solve --help"  # lists the registries' names: loads the optimizers
    print(f"{name:<48} ours {ms[name]:>14,.1f} ms         (no goal; for comparison)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else REPEAT)
