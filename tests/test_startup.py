"""Quick start-up (issue 21): importing the packages and asking the command lines for help load
none of the heavy libraries; planning's public names are imported on first use, yet listed.

The times themselves are measured in benchmarks/bench_startup.py, never asserted here.
"""

from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

import planning

HEAVY = ("numpy", "scipy", "sympy", "numba", "networkx", "matplotlib", "flint")


def _loaded_after(code: str) -> list[str]:
    """The heavy libraries a fresh interpreter has loaded after running ``code``."""
    probe = (f"import sys\n{code}\n"
             f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=False, timeout=120)
    assert out.returncode == 0, out.stderr
    line = out.stdout.strip().splitlines()[-1] if out.stdout.strip() else ""
    return [m for m in line.split(",") if m]


def _help(package: str, *args: str) -> str:
    return (f"sys.argv = ['x', {', '.join(map(repr, args))}]\n"
            f"from {package}.cli import main\n"
            "import contextlib, io\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    try:\n        main()\n    except SystemExit:\n        pass")


@pytest.mark.parametrize("code", [
    "import catalan",
    "import planning",
    _help("catalan", "--help"),
    _help("catalan", "count", "--help"),
    _help("planning", "--help"),
    _help("planning", "--version"),
], ids=["import catalan", "import planning", "catalan --help", "catalan count --help",
        "catalan-plan --help", "catalan-plan --version"])
def test_start_up_loads_no_heavy_library(code: str) -> None:
    assert _loaded_after(code) == []


def test_a_planning_name_loads_only_what_it_needs() -> None:
    assert "scipy" not in _loaded_after("import planning; planning.GridMap")
    assert "numpy" in _loaded_after("import planning; planning.GridMap")


def test_every_public_planning_name_is_listed_and_resolves() -> None:
    listed = set(dir(planning))
    for name in planning.__all__:
        assert name in listed, name
        value = getattr(planning, name)
        home = importlib.import_module(planning._HOME[name])
        assert value is getattr(home, name), name


def test_star_import_gives_every_public_name() -> None:
    names: dict[str, object] = {}
    exec("from planning import *", names)
    assert set(planning.__all__) <= set(names)
    assert names["plan"] is planning.plan


def test_submodules_are_attributes_and_unknown_names_are_refused() -> None:
    assert planning.maps.grid.GridMap is planning.GridMap
    assert planning.study.Study is planning.Study
    with pytest.raises(AttributeError, match="module 'planning' has no attribute 'nope'"):
        planning.nope  # noqa: B018 (the attribute read is the test)


def test_the_help_lists_registry_choices_yet_a_wrong_one_is_refused(capsys) -> None:
    from planning.cli import main

    with pytest.raises(SystemExit):
        main(["solve", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "optimizer: pso, psosp" in text
    assert "how a path meets the blocked cells: node, staircase, segment" in text
    assert main(["solve", "map01", "--method", "nope"]) == 2
    err = capsys.readouterr().err
    assert "invalid choice: 'nope'" in err and "'sade'" in err
