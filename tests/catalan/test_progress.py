"""Progress on stderr: a bar on a terminal, otherwise a line every few seconds (issue 21).

Every command that can run long reports: ``catalan verify``, ``identify`` and an enumerated
``distribution``, ``catalan-plan solve --all``, the study and its report. Under pytest stderr
is not a terminal, so these see the plain lines; ``CATALAN_PROGRESS_INTERVAL=0`` asks for a
line per update so that quick runs show them.
"""

import io
import os
import re
import subprocess
import sys

import pytest

from catalan.cli import main
from catalan.progress import LineProgress, line_interval, progress, tracked

LINE = r"{desc}: [\d,]+/{total} {unit} \(\d+%\), \d+ s elapsed, (about \d+ s left|time left unknown)"


def _lines(err: str, desc: str) -> list[str]:
    return [line for line in err.splitlines() if line.startswith(f"{desc}: ")]


def _check(lines: list[str], desc: str, total: str, unit: str) -> None:
    assert len(lines) >= 2, lines
    for line in lines[:-1]:
        assert re.fullmatch(LINE.format(desc=desc, total=total, unit=unit), line), line
    assert re.fullmatch(rf"{desc}: done, {total}/{total} {unit} in \d+ s", lines[-1]), lines[-1]


def test_lines_say_done_total_and_time_left():
    out = io.StringIO()
    bar = LineProgress(400, "study", "cells", file=out, interval=0.0)
    for _ in range(4):
        bar.update(100)
    bar.close()
    lines = out.getvalue().splitlines()
    assert len(lines) == 5
    assert re.fullmatch(r"study: 100/400 cells \(25%\), \d+ s elapsed, about \d+ s left", lines[0])
    assert lines[-1].startswith("study: done, 400/400 cells in ")


def test_quiet_when_quick_and_silent_when_asked(monkeypatch):
    monkeypatch.delenv("CATALAN_PROGRESS_INTERVAL", raising=False)
    out = io.StringIO()
    bar = LineProgress(10, "study", "cells", file=out)  # 5 s interval: nothing yet
    bar.update(10)
    bar.close()
    assert out.getvalue() == ""
    assert not isinstance(progress(3, "x", "cells", False), LineProgress)
    # under pytest stderr is not a terminal: lines, not a bar
    assert isinstance(progress(3, "x", "cells"), LineProgress)


@pytest.mark.parametrize(("text", "seconds"), [("", 5.0), ("0", 0.0), ("2.5", 2.5),
                                               ("soon", 5.0), ("-1", 5.0)])
def test_the_interval_comes_from_the_environment(monkeypatch, text, seconds):
    monkeypatch.setenv("CATALAN_PROGRESS_INTERVAL", text)
    assert line_interval() == seconds


def test_tracked_counts_in_steps_and_closes_when_broken_off(monkeypatch, capsys):
    monkeypatch.setenv("CATALAN_PROGRESS_INTERVAL", "0")
    assert list(tracked(range(10), 10, "walk", "items", enabled=None, step=4)) == list(range(10))
    lines = _lines(capsys.readouterr().err, "walk")
    assert [line.split()[1] for line in lines[:-1]] == ["4/10", "8/10", "10/10"]
    for item in tracked(range(10), 10, "walk", "items", enabled=None, step=3):
        if item == 4:
            break
    assert _lines(capsys.readouterr().err, "walk")[-1].startswith("walk: done, 3/10 items")
    assert list(tracked(range(3), 3, "walk", "items")) == [0, 1, 2]  # off by default
    assert capsys.readouterr().err == ""


@pytest.fixture
def every_update(monkeypatch):
    monkeypatch.setenv("CATALAN_PROGRESS_INTERVAL", "0")


def test_verify_reports_each_bijection(every_update, capsys):
    import catalan

    assert main(["verify", "--max-n", "3"]) == 0
    total = len(catalan.BIJECTIONS) + len(catalan.AUTOMORPHISMS)
    _check(_lines(capsys.readouterr().err, "verify"), "verify", str(total), "bijections")


def test_identify_reports_chains_and_families(every_update, capsys):
    assert main(["identify", "dyck_path", "x.steps[:1].count(1) + x.size", "--max-n", "3"]) in (0, 1)
    lines = _lines(capsys.readouterr().err, "identify")
    _check(lines, "identify", lines[-1].split()[2].split("/")[1], "steps")


@pytest.mark.parametrize(("family", "stat"), [("dyck_path", "tunnels"),
                                              ("noncrossing_partition", "singletons")])
def test_distribution_reports_the_packed_words(every_update, capsys, family, stat):
    assert main(["distribution", family, stat, "7"]) == 0  # vectorised, block by block
    captured = capsys.readouterr()
    assert sum(int(line.split()[1]) for line in captured.out.splitlines()) == 429
    _check(_lines(captured.err, "distribution"), "distribution", "429", "objects")


def test_an_enumerated_distribution_reports_each_block_of_objects(every_update, capsys):
    import catalan

    dist = catalan.distribution("binary_tree", lambda t: t.code()[:3].count(1), 9,
                                progress=None)  # a callable: enumerated, object by object
    assert sum(dist.values()) == 4862
    lines = _lines(capsys.readouterr().err, "distribution")
    _check(lines, "distribution", "4,862", "objects")
    assert lines[0].startswith("distribution: 4,096/4,862 objects")
    gf = catalan.generating_function("dyck_path", lambda p: p.steps[:2].count(1), 9,
                                     progress=None)
    assert gf.eval(1) == 4862 and _lines(capsys.readouterr().err, "distribution")


def test_a_recurrence_is_too_quick_to_report(every_update, capsys):
    assert main(["distribution", "dyck_path", "area", "12"]) == 0
    assert capsys.readouterr().err == ""


def test_quick_commands_stay_silent_at_the_default_interval(monkeypatch, capsys):
    monkeypatch.delenv("CATALAN_PROGRESS_INTERVAL", raising=False)
    assert main(["verify", "--max-n", "2"]) == 0
    assert capsys.readouterr().err == ""


def test_solve_all_reports_the_queries(every_update, tmp_path, capsys):
    from planning import GridMap
    from planning.cli import main as plan_main

    GridMap.from_text("....\n.##.\n....").to_movingai(tmp_path / "m.map")
    rows = [(0, 2, 3, 0), (0, 2, 3, 2), (3, 0, 0, 2)]
    lines = ["version 1"] + [f"0\tm.map\t4\t3\t{a}\t{b}\t{c}\t{d}\t1.0" for a, b, c, d in rows]
    (tmp_path / "m.scen").write_text("\n".join(lines) + "\n")
    assert plan_main(["solve", str(tmp_path / "m.map"), "--scen", str(tmp_path / "m.scen"),
                      "--all"]) == 0
    captured = capsys.readouterr()
    assert "3 of 3 problems solved" in captured.out
    _check(_lines(captured.err, "solve"), "solve", "3", "queries")


def test_a_redirected_command_writes_lines_not_a_bar(tmp_path):
    """A real subprocess with stderr sent to a file, as from a script or CI."""
    err = tmp_path / "err.txt"
    with err.open("w") as handle:
        proc = subprocess.run([sys.executable, "-m", "catalan.cli", "verify", "--max-n", "3"],
                              stdout=subprocess.DEVNULL, stderr=handle, timeout=300,
                              env={**os.environ, "CATALAN_PROGRESS_INTERVAL": "0"}, check=False)
    assert proc.returncode == 0
    text = err.read_text()
    assert "\r" not in text and "\x1b" not in text  # no bar's carriage returns or escapes
    lines = _lines(text, "verify")
    _check(lines, "verify", lines[-1].split()[2].split("/")[1], "bijections")


def test_a_redirected_study_reports_progress(tmp_path):
    code = ("from planning import Study\n"
            "Study(maps=['map03', 'map01'], methods=['pso'], runs=2, budget=20).run()\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=600, cwd=tmp_path,
                          env={**os.environ, "CATALAN_PROGRESS_INTERVAL": "0"})
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert lines and all(line.startswith("study: ") for line in lines)
    assert "/4 cells" in lines[0] and lines[-1].startswith("study: done, 4/4 cells")
