"""catalan-plan: solve, study, report, maps; every error one line on stderr with exit status 2."""

import json
import os
from pathlib import Path

import pytest

from planning import GridMap, benchmark_maps
from planning.cli import main

TINY = ["--maps", "map11,map03", "--methods", "sade", "pso", "--runs", "2", "--budget", "60"]


def test_solve_benchmark_and_files(tmp_path, capsys):
    png = tmp_path / "out" / "path.png"
    assert main(["solve", "map03", "--method", "derand", "--budget", "200", "--seed", "3",
                 "--legs", "1", "--exact", "-o", str(png)]) == 0
    out = capsys.readouterr().out
    assert "map map03 (50 x 50) from (0, 0) to (49, 49), method derand, 200 evaluations" in out
    assert "exact optimum 72.9652" in out and png.stat().st_size > 1000
    assert main(["solve", "map11", "-o", str(png)]) == 0  # the README's
    out = capsys.readouterr().out
    assert "any-angle path of" in out and "collision-free path of length" in out
    assert "optimum" not in out  # references only when asked for
    assert main(["solve", "map11", "--legs", "auto", "--references", "grid", "--budget",
                 "20"]) == 0
    out = capsys.readouterr().out
    assert "a route of" in out and "8-connected optimum 73.3970" in out
    grid = benchmark_maps()["map07"]
    (tmp_path / "m.txt").write_text(grid.to_text())
    grid.to_movingai(tmp_path / "m.map")
    grid.to_image(tmp_path / "m.png")
    for name in ("m.txt", "m.map", "m.png"):
        assert main(["solve", str(tmp_path / name), "--budget", "50", "--collision", "node"]) == 0
        assert "node collision model" in capsys.readouterr().out


def test_study_report_and_resume(tmp_path, capsys):
    out = tmp_path / "s"
    assert main(["study", *TINY, "--no-report", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert text.startswith("| method | 11 | 03 | mean |") and "8 cells stored" in text
    assert not (out / "report.md").exists()
    assert main(["study", *TINY, "--resume", "--no-report", "-o", str(out)]) == 0
    assert "8 cells stored" in capsys.readouterr().out
    assert main(["report", "-o", str(out)]) == 0  # the output folder named as everywhere
    assert "report written to" in capsys.readouterr().out
    assert (out / "report.md").exists() and (out / "figures" / "gap.png").exists()
    assert not (out / "figures" / "gap.svg").exists()
    assert main(["report", "--svg", "--workers", "1", str(out)]) == 0  # the older spelling too
    assert (out / "figures" / "gap.svg").exists()
    assert json.loads((out / "manifest.json").read_text())["config"]["runs"] == 2


def test_discoverable(capsys):
    from catalan import __version__
    from planning.optimizers import OPTIMIZERS

    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"catalan-plan {__version__} (catalan-paths)"
    assert main(["methods"]) == 0
    assert [line.split()[0] for line in capsys.readouterr().out.splitlines()] == list(OPTIMIZERS)
    assert main(["maps"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in lines[:-1]] == list(benchmark_maps())
    assert lines[0].startswith("map01  50x50, ") and "catalan-plan maps -o DIR" in lines[-1]


def test_every_argument_has_help():
    from planning.cli import _parser

    parser = _parser()
    subs = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    for name, sub in subs.choices.items():
        for action in sub._actions:
            assert action.help, f"catalan-plan {name}: {action.dest} has no help"


def test_maps(tmp_path, capsys):
    assert main(["maps", "-o", str(tmp_path)]) == 0
    assert "20 maps" in capsys.readouterr().out
    assert GridMap.from_movingai(tmp_path / "map11.map").blocked.sum() == 99
    assert (tmp_path / "maps_overview.png").exists() and (tmp_path / "map20.png").exists()


@pytest.mark.parametrize("argv", [
    ["solve", "map99"],
    ["solve", "missing.map"],
    ["solve", "map01", "--method", "nope"],
    ["solve", "map01", "--budget", "zero"],
    ["solve", "map01", "--budget", "0"],
    ["solve", "map01", "--legs", "two"],
    ["study", "--runs", "0", "-o", "x"],
    ["study", "--methods", "sade", "nope", "-o", "x"],
    ["study", "--workers", "2", "--scheduler", "tcp://x:1", "-o", "x"],
    ["study", "--maps", "map01"],
    ["report", "no-such-folder"],
    ["report"],
    ["report", "-o", "a", "b"],
    ["frobnicate"],
    [],
])
def test_errors_are_one_line_and_exit_2(argv, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "bad.txt").write_text("..\n.x\n")
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("catalan-plan: error: "), captured.err


def test_bad_map_file_and_existing_study(tmp_path, capsys):
    (tmp_path / "bad.txt").write_text("..\n.x\n")
    assert main(["solve", str(tmp_path / "bad.txt")]) == 2
    assert "line 2, column 2" in capsys.readouterr().err
    out = tmp_path / "s"
    assert main(["study", *TINY, "--no-report", "-o", str(out)]) == 0
    capsys.readouterr()
    assert main(["study", *TINY, "--budget", "70", "--resume", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "differing keys: budget" in err and len(err.splitlines()) == 1


def _scen(tmp_path, rows, width=4, height=3):
    lines = ["version 1"] + [f"0\tm.map\t{width}\t{height}\t{sx}\t{sy}\t{gx}\t{gy}\t1.0"
                             for sx, sy, gx, gy in rows]
    path = tmp_path / "m.scen"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_solve_start_goal_and_scenarios(tmp_path, capsys):
    grid = GridMap.from_text("....\n.##.\n....")
    grid.to_movingai(tmp_path / "m.map")
    m = str(tmp_path / "m.map")
    assert main(["solve", m, "--start", "0,0", "--goal", "3,0", "--budget", "30"]) == 0
    assert "from (0, 0) to (3, 0)" in capsys.readouterr().out
    # the scenario file's origin is the top-left: its (0, 2) is our (0, 0), its (0, 0) our (0, 2)
    scen = _scen(tmp_path, [(0, 2, 0, 0), (0, 2, 3, 2)])
    assert main(["solve", m, "--scen", str(scen), "--index", "1", "--budget", "30"]) == 0
    assert "problem 1 of" in (out := capsys.readouterr().out) and "to (3, 0)" in out
    assert main(["solve", m, "--scen", str(scen), "--all", "--budget", "30"]) == 0
    assert "2 of 2 problems solved" in capsys.readouterr().out


def test_solve_without_a_path_exits_1_and_draws(tmp_path, capsys):
    GridMap.from_text("..#..\n..#..").to_movingai(tmp_path / "m.map")  # a wall
    png = tmp_path / "attempt.png"
    assert main(["solve", str(tmp_path / "m.map"), "--start", "0,0", "--goal", "4,1",
                 "-o", str(png)]) == 1
    out = capsys.readouterr().out
    assert "no collision-free path found: the goal (4, 1) is not reachable from the start" in out
    assert out.count("no path") + out.count("no collision-free path") == 1  # said once
    assert "from (0, 0) to (4, 1)" in out
    assert png.stat().st_size > 1000


def test_solve_bad_cells_exit_2(tmp_path, capsys):
    GridMap.from_text("..#\n.#.\n#..").to_movingai(tmp_path / "m.map")  # blocked corners
    assert main(["solve", str(tmp_path / "m.map"), "--budget", "20"]) == 2
    assert capsys.readouterr().err == ("catalan-plan: error: start (0, 0) is a blocked cell (the "
                                       "map's default start: give --start X,Y, a free cell)\n")
    assert main(["solve", str(tmp_path / "m.map"), "--start", "1,0", "--goal", "9,9"]) == 2
    err = capsys.readouterr().err
    assert "goal (9, 9) is outside the map" in err and err.count("\n") == 1
    # --origin top: (1, 2) from the top is (1, 0) from the bottom; (2, 1) is (2, 1)
    assert main(["solve", str(tmp_path / "m.map"), "--start", "1,2", "--goal", "2,1",
                 "--origin", "top"]) == 0
    assert "from (1, 0) to (2, 1)" in capsys.readouterr().out


def test_solve_references_only_when_asked(tmp_path, capsys):
    GridMap.from_text("....\n.##.\n....").to_movingai(tmp_path / "m.map")
    assert main(["solve", str(tmp_path / "m.map"), "--start", "0,0", "--goal", "3,2"]) == 0
    out = capsys.readouterr().out
    assert "optimum" not in out and "any-angle path of" in out
    assert main(["solve", str(tmp_path / "m.map"), "--start", "0,0", "--goal", "3,2",
                 "--references", "grid,centre"]) == 0
    out = capsys.readouterr().out
    assert "8-connected optimum" in out and "cell-centre any-angle optimum" in out
    assert main(["solve", str(tmp_path / "m.map"), "--start", "0,0", "--goal", "3,2",
                 "--references", "nope"]) == 2
    assert "unknown reference 'nope'" in capsys.readouterr().err


@pytest.mark.parametrize("extra, fragment", [
    (["--start", "3;4"], "--start '3;4' is not a cell; expected X,Y"),
    (["--goal", "1,2,3"], "--goal '1,2,3' is not a cell"),
    (["--index", "1"], "--index and --all need --scen FILE"),
    (["--scen", "m.scen", "--index", "2"], "problem 2 is out of range: m.scen has 2 problems (0..1)"),
    (["--scen", "m.scen", "--start", "0,0"], "--scen gives the start and goal"),
    (["--scen", "small.scen"], "problem 0 is for a 3 x 3 map (m.map); m.map is 4 x 3"),
    (["--scen", "m.scen", "--all", "-o", "x.png"], "-o draws one query"),
    (["--scen", "missing.scen"], "scenario file 'missing.scen' does not exist"),
    (["--scen", "m.scen", "--index", "0", "--all"], "not allowed with argument"),
])
def test_solve_bad_queries_exit_2(extra, fragment, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    GridMap.from_text("....\n.##.\n....").to_movingai(tmp_path / "m.map")
    _scen(tmp_path, [(0, 2, 3, 0), (0, 2, 3, 2)])
    (tmp_path / "small.scen").write_text("version 1\n0\tm.map\t3\t3\t0\t0\t1\t1\t1.4\n")
    assert main(["solve", "m.map", *extra]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and len(captured.err.splitlines()) == 1
    assert fragment in captured.err


def test_messages_in_command_line_words(tmp_path, capsys):
    out = tmp_path / "s"
    args = ["study", "--maps", "map03", "--methods", "pso", "--runs", "1", "--budget", "5",
            "--no-report", "-o", str(out)]
    assert main(args) == 0
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "add --resume to continue it" in err and "resume=True" not in err


def test_solve_prints_no_negative_zero_gap(capsys):
    assert main(["solve", "map01", "--budget", "300", "--legs", "1", "--exact"]) == 0
    out = capsys.readouterr().out
    assert "exact optimum" in out and "gap -0.00%" not in out


def test_sampler_options_select_the_papers_path(capsys):
    """``--offset``/``--penalty``/``--encoding`` without ``--legs``: the paper's path, not a route.

    The default query of a paper map under a lattice collision model is a route of legs, to
    which the sampler's options do not apply; giving one asks for the paper's path (it used to
    exit 2, "offset=0 does not apply to a route of legs").
    """
    import planning

    argv = ["solve", "map09", "--collision", "staircase", "--budget", "300"]
    assert main([*argv, "--offset", "0"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("map map09 (50 x 50) from (0, 0) to (49, 49)") and "best alpha" in out
    expected = planning.plan(planning.benchmark_maps()["map09"], rng=0, collision="staircase",
                             budget=300, offset=0)
    assert expected.legs == () and f"length {expected.length:.4f}" in out
    assert main([*argv, "--penalty", "flat"]) == 0 and "best alpha" in capsys.readouterr().out
    assert main(argv) == 0 and "best alpha" not in capsys.readouterr().out  # the route
    assert main([*argv, "--legs", "auto", "--offset", "0"]) == 2  # asked for both: refused
    assert "offset=0 does not apply to a route" in capsys.readouterr().err


SHARED = Path(os.environ.get("CATALAN_MOVINGAI_DIR",
                             Path(__file__).resolve().parents[2] / ".." / "shared" / "data"
                             / "movingai"))


@pytest.mark.skipif(not (SHARED / "ost003d.map").is_file(), reason="no shared Moving AI data")
def test_the_docs_command_lines_on_ost003d(tmp_path, capsys):
    """docs/maps.rst's console block: the first query twice (--origin top and the file)."""
    m, scen = str(SHARED / "ost003d.map"), str(SHARED / "ost003d-random-1.scen")
    png = tmp_path / "route.png"
    assert main(["solve", m, "--start", "131,50", "--goal", "129,95", "--origin", "top",
                 "-o", str(png)]) == 0
    first = capsys.readouterr().out
    assert "from (131, 143) to (129, 98)" in first and png.stat().st_size > 1000
    assert main(["solve", m, "--scen", scen, "--index", "0"]) == 0
    again = capsys.readouterr().out
    assert "from (131, 143) to (129, 98)" in again
    assert first.splitlines()[1] == again.splitlines()[1]  # the same path
    assert main(["solve", m, "--scen", scen, "--all"]) == 0
    assert "1000 of 1000 problems solved" in capsys.readouterr().out


@pytest.mark.parametrize("package", ["catalan", "planning"])
def test_python_m_runs_the_command_line_and_a_closed_pipe_is_quiet(package):
    """``python -m catalan`` / ``python -m planning`` from a checkout, piped into ``head -1``."""
    import subprocess
    import sys

    argv = ["list", "dyck_path", "12"] if package == "catalan" else ["methods"]
    with subprocess.Popen([sys.executable, "-m", package, *argv], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, cwd=Path(__file__).resolve().parents[2],
                          env={**os.environ, "PYTHONUNBUFFERED": "1"}) as proc:  # line by line
        assert proc.stdout is not None and proc.stdout.readline()
        proc.stdout.close()  # the reader goes away, as ``head -1`` does
        assert proc.stderr is not None
        err = proc.stderr.read()
        assert proc.wait(timeout=300) == 0
    assert err == b""


def test_resume_says_when_there_is_nothing_to_resume(tmp_path, capsys):
    """``--resume`` into a folder without a study (a typo?) starts one, and says so."""
    argv = ["study", "--maps", "map01", "--methods", "pso", "--runs", "1", "--budget", "10",
            "--no-report", "--resume", "-o", str(tmp_path / "s")]
    assert main(argv) == 0
    err = capsys.readouterr().err
    assert f"catalan-plan: note: {tmp_path / 's'} holds no study yet; starting one" in err
    assert main(argv) == 0  # now there is one: resumed without a note
    assert "note:" not in capsys.readouterr().err
