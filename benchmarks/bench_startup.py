"""Start-up time: ``import catalan`` against ``import networkx``, and the two command lines' ``--help``.

Each statement runs in a fresh interpreter, several times; ours and the baseline alternate, so
that a change of load during the run hits both alike. Two clocks are read per run: the child's
CPU time (user + system, from ``getrusage``) and the wall time of the whole ``subprocess.run``.
Each figure is printed twice: as measured (what a user waits for, interpreter start-up
included) and with the interpreter's own start-up (``python -c pass``, measured the same way)
subtracted, which is the import itself. The medians are over the runs. The command lines run as
a user runs them, through their installed console scripts (``catalan``, ``catalan-plan`` next to
the interpreter), or through ``python -c`` where there is none.

The goals (issue 21): ``import catalan`` at most 1.5 times ``import networkx``; ``import
catalan`` and ``catalan --help`` each well under half a second. Wall time on a shared machine
counts the time spent waiting for a core, so it is only meaningful when the machine is quiet; the
load average is printed at the start and the end.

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
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import report, sized

REPEAT = 7

_ENV = {key: value for key, value in os.environ.items() if key != "PYTHONDONTWRITEBYTECODE"}
_ENV["MPLBACKEND"] = "Agg"


def _command(script: str, args: list[str], module: str) -> list[str]:
    """The installed console script ``script`` with ``args``, or ``python -c`` running ``module``."""
    path = Path(sys.executable).parent / script
    if path.exists():
        return [str(path), *args]
    code = (f"import sys; sys.argv = {[script, *args]!r}\nfrom {module} import main\n"
            "try: main()\nexcept SystemExit: pass")
    return [sys.executable, "-c", code]


def _child(command: list[str]) -> tuple[float, float]:
    """(CPU seconds, wall seconds) of one run of ``command`` (user + system time of the child)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, env=_ENV)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), wall


def _medians(commands: dict[str, list[str]], repeat: int) -> dict[str, tuple[float, float]]:
    """Per name, the (CPU, wall) medians over ``repeat`` runs, the order alternating."""
    cpu: dict[str, list[float]] = {name: [] for name in commands}
    wall: dict[str, list[float]] = {name: [] for name in commands}
    names = list(commands)
    for name in names:  # warm-up, not timed: writes the bytecode caches
        _child(commands[name])
    for i in range(repeat):
        for name in names if i % 2 == 0 else reversed(names):
            c, w = _child(commands[name])
            cpu[name].append(c)
            wall[name].append(w)
    return {name: (statistics.median(cpu[name]), statistics.median(wall[name])) for name in names}


def main(repeat: int = REPEAT) -> None:
    repeat = sized(repeat, 1)
    py = sys.executable
    commands = {
        "bare": [py, "-c", "pass"],
        "import catalan": [py, "-c", "import catalan"],
        "import networkx": [py, "-c", "import networkx"],
        "catalan --help": _command("catalan", ["--help"], "catalan.cli"),
        "catalan-plan --help": _command("catalan-plan", ["--help"], "planning.cli"),
        # lists the registries' names: loads the optimizers (no goal; for comparison)
        "catalan-plan solve --help": _command("catalan-plan", ["solve", "--help"], "planning.cli"),
    }
    load = os.getloadavg()[0]
    med = _medians(commands, repeat)
    bare_cpu, bare_wall = med.pop("bare")
    print(f"median of {repeat} fresh interpreters; load average {load:.2f} at the start, "
          f"{os.getloadavg()[0]:.2f} at the end")
    print(f"interpreter start-up alone (python -c pass): {1000 * bare_cpu:.0f} ms CPU, "
          f"{1000 * bare_wall:.0f} ms wall")
    print(f"{'statement':<28} {'CPU ms':>9} {'net CPU':>9} {'wall ms':>9} {'net wall':>9}   "
          "(net: start-up subtracted)")
    for name, (c, w) in med.items():
        goal = {"import catalan": "  goal: well under 500 (and <= 1.5x networkx)",
                "catalan --help": "  goal: well under 500"}.get(name, "")
        print(f"{name:<28} {1000 * c:>9.1f} {1000 * (c - bare_cpu):>9.1f} {1000 * w:>9.1f} "
              f"{1000 * (w - bare_wall):>9.1f}{goal}")
    ours = 1000 * max(med["import catalan"][0] - bare_cpu, 1e-6)
    base = 1000 * max(med["import networkx"][0] - bare_cpu, 1e-6)
    report("import catalan (net ms CPU, lower is better)", ours, base, unit="ms",
           higher_is_better=False, baseline_name="import networkx")
    print(f"  goal: import catalan <= 1.5x import networkx; measured {ours / base:.2f}x")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else REPEAT)
