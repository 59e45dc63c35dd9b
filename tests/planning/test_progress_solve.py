"""Progress of one ``catalan-plan solve`` query and of ``maps -o``, in stages (issue 21, item 7).

``CATALAN_PROGRESS_INTERVAL=0`` asks for a line per update; stderr is not a terminal under
pytest, so the commands write plain lines. The results and the standard output do not depend on
the progress report.
"""

import re

import numpy as np
import pytest

import planning
from planning.cli import main


@pytest.fixture
def every_update(monkeypatch):
    monkeypatch.setenv("CATALAN_PROGRESS_INTERVAL", "0")


def _stages(err: str, desc: str) -> list[str]:
    """The stage of each progress line, in order, consecutive repeats once."""
    names: list[str] = []
    for line in err.splitlines():
        assert line.startswith(f"{desc}: "), line
        name = line[len(desc) + 2:].split(",")[0]
        if not names or names[-1] != name:
            names.append(name)
    return names


def test_the_papers_path_reports_load_search_and_the_optimum(every_update, capsys, monkeypatch):
    argv = ["solve", "map09", "--collision", "staircase", "--offset", "0", "--budget", "300",
            "--exact", "--references", "grid"]
    assert main(argv) == 0
    captured = capsys.readouterr()
    assert _stages(captured.err, "solve map09")[:-1] == ["load", "search", "exact optimum",
                                                         "references"]
    counts = [line for line in captured.err.splitlines() if "evaluations" in line]
    assert counts[0].startswith("solve map09: search, 0/300 evaluations (0%)")
    assert re.fullmatch(r"solve map09: search, 300/300 evaluations \(100%\), \d+ s elapsed",
                        counts[-1])
    assert re.fullmatch(r"solve map09: done in \d+ s", captured.err.splitlines()[-1])
    monkeypatch.setenv("CATALAN_PROGRESS_INTERVAL", "3600")
    assert main(argv) == 0  # the same answer, silently
    quiet = capsys.readouterr()
    assert quiet.out == captured.out and quiet.err == ""


@pytest.mark.parametrize(("extra", "stages"), [
    ([], ["load", "backbone"]),
    (["--legs", "3", "--budget", "30"], ["load", "backbone", "waypoints", "search"]),
    (["--collision", "node", "--budget", "20"], ["load", "waypoints", "search"]),
    (["--cost", "turns", "--budget", "20"], ["load", "backbone", "search"]),
])
def test_each_kind_of_query_names_its_stages(every_update, capsys, extra, stages):
    assert main(["solve", "map05", *extra]) == 0
    err = capsys.readouterr().err
    assert _stages(err, "solve map05")[:-1] == stages
    assert err.splitlines()[-1].startswith("solve map05: done in ")


def test_a_picture_is_a_stage(every_update, capsys, tmp_path):
    assert main(["solve", "map05", "-o", str(tmp_path / "p.png")]) == 0
    captured = capsys.readouterr()
    assert _stages(captured.err, "solve map05")[:-1] == ["load", "backbone", "picture"]
    assert (tmp_path / "p.png").stat().st_size > 0 and "picture written to" in captured.out


def test_plan_reports_only_when_asked(every_update, capsys):
    grid = planning.benchmark_maps()["map03"]
    quiet = planning.plan(grid, budget=60, rng=1)
    assert capsys.readouterr().err == ""
    loud = planning.plan(grid, budget=60, rng=1, progress=None)
    err = capsys.readouterr().err
    assert _stages(err, "plan")[:2] == ["search", "exact optimum"]
    assert "plan: search, 60/60 evaluations (100%)" in err
    assert loud.alpha == quiet.alpha and np.array_equal(loud.history, quiet.history)


def test_maps_output_reports_the_maps_written(every_update, capsys, tmp_path):
    out = tmp_path / "maps"
    assert main(["maps", "-o", str(out)]) == 0
    err = capsys.readouterr().err
    desc = f"maps -o {out}"
    assert _stages(err, desc)[:-1] == ["load", "write", "overview figure"]
    counts = [line.split(", ")[1] for line in err.splitlines() if " maps (" in line]
    assert counts == [f"{k}/20 maps ({k * 5}%)" for k in range(21)]
    assert len(list(out.glob("*.map"))) == 20 and (out / "maps_overview.png").is_file()
