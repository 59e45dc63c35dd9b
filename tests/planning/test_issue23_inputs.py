"""Issue 23's reproducers in planning: typed errors, options checked before the query."""

from __future__ import annotations

import numpy as np
import pytest

import planning
from planning.cli import main
from planning.errors import (
    InvalidCell,
    InvalidOption,
    MapFormatError,
    MapTypeError,
    PathOptionError,
    PathOptionTypeError,
    ScenarioError,
    ScenarioTypeError,
    StudyTypeError,
)
from planning.maps.files import (
    Scenario,
    check_scenario_map,
    parse_movingai,
    parse_text,
    read_scenarios,
    scenario_at,
)

MAP01 = planning.benchmark_maps()["map01"]


@pytest.mark.parametrize("budget", [-1, 0])
def test_plan_refuses_a_bad_budget(budget: object) -> None:
    with pytest.raises(PathOptionError, match="budget") as info:
        planning.plan(MAP01, start=(0, 0), goal=(49, 49), budget=budget)
    assert not isinstance(info.value, TypeError)


@pytest.mark.parametrize("budget", [True, "x", 2.5, "3", [3]])
def test_a_budget_of_the_wrong_type_is_a_type_error(budget: object) -> None:
    # issue 23 (session 2): budget="x" was a ValueError
    with pytest.raises(PathOptionTypeError, match="budget") as info:
        planning.plan(MAP01, start=(0, 0), goal=(49, 49), budget=budget)
    assert isinstance(info.value, TypeError) and isinstance(info.value, PathOptionError)


@pytest.mark.parametrize(("options", "error", "fragment"), [
    ({"popsize": 2}, PathOptionError, "popsize must be an integer >= 6"),
    ({"popsize": "x"}, PathOptionTypeError, "popsize"),
    ({"popsize": 2.0}, PathOptionTypeError, "popsize"),
    ({"bogus": 1}, InvalidOption, "unknown option 'bogus' for method 'sade'"),
    ({"method": "pso", "w": 0.5}, InvalidOption, "unknown option 'w' for method 'pso'"),
    ({"method": "pso", "omega": "x"}, InvalidOption, "omega"),
    ({"preset": "zz"}, InvalidOption, "unknown preset 'zz'"),
    ({"method": "descent", "cost": "clearance", "f_mean": 0.5}, PathOptionError,
     "takes no method options"),
    ({"x0": None}, PathOptionError, "'x0' is not an option of plan"),
    ({"tol": 1e-3}, PathOptionError, "'tol' is not an option of plan"),
])
def test_popsize_and_method_options_are_checked_before_the_query(options: dict, error: type,
                                                                 fragment: str) -> None:
    # the start (-1, 0) is off the map: each option must be refused before the query is
    with pytest.raises(error, match=fragment):
        planning.plan(MAP01, start=(-1, 0), goal=(49, 49), **options)


def test_a_good_method_option_still_runs() -> None:
    res = planning.plan(MAP01, start=(0, 0), goal=(49, 49), method="pso", omega=0.5, popsize=8, legs=1,
                        budget=40, rng=1)
    assert res.method == "pso" and res.nfev <= 40


@pytest.mark.parametrize("queries", [None, 5, "((0, 0), (1, 1))", b"", {(0, 0): (1, 1)}])
def test_plan_many_refuses_a_non_sequence_with_a_type_error(queries: object) -> None:
    with pytest.raises(PathOptionTypeError, match="queries must be a sequence"):
        planning.plan_many(MAP01, queries)


def test_scenario_at_refuses_wrong_types_with_a_type_error() -> None:
    one = [Scenario(0, "m.map", 4, 3, 0, 2, 3, 0, 3.41421356)]
    with pytest.raises(ScenarioTypeError, match="list of Scenario"):
        scenario_at(None, None)
    for index in (None, "0", 0.0, True):
        with pytest.raises(ScenarioTypeError, match="is not an integer index"):
            scenario_at(one, index)
    with pytest.raises(ScenarioError, match="out of range") as info:
        scenario_at(one, 1)
    assert not isinstance(info.value, TypeError)


def test_plan_refuses_more_legs_than_the_route_has() -> None:
    with pytest.raises(PathOptionError, match="at most 57 legs"):
        planning.plan(MAP01, start=(0, 0), goal=(49, 49), legs=10**20, budget=5)


@pytest.mark.parametrize(("options", "fragment"), [
    ({"budget": "x"}, "budget"),
    ({"legs": "x"}, "legs"),
    ({"collision": "bogus"}, "collision"),
])
def test_options_are_checked_even_when_the_query_fails_early(options: dict,
                                                             fragment: str) -> None:
    with pytest.raises(PathOptionError, match=fragment):
        planning.plan(MAP01, start=(-1, 0), **options)


@pytest.mark.parametrize("cell", [{0: 0, 1: 0}, {0, 1}, "00", (True, 0), (0.5, 0)])
def test_a_dict_or_a_set_is_not_a_cell(cell: object) -> None:
    with pytest.raises((InvalidCell, PathOptionError), match="pair of integers"):
        planning.plan(MAP01, start=cell, goal=(49, 49), budget=5)


def test_solve_with_start_equal_to_goal_reports_a_zero_gap(capsys: pytest.CaptureFixture) -> None:
    assert main(["solve", "map01", "--start", "3,3", "--goal", "3,3"]) == 0
    assert "length 0.0000" in capsys.readouterr().out
    assert main(["solve", "map01", "--start", "3,3", "--goal", "3,3", "--legs", "auto",
                 "--exact", "--references", "grid,any_angle"]) == 0
    out = capsys.readouterr().out
    assert "gap 0.00%" in out and "8-connected optimum 0.0000" in out


@pytest.mark.parametrize("argv", [
    ["solve", "map01", "--budget", "\u0663"],
    ["solve", "map01", "--budget", " 3"],
    ["solve", "map01", "--budget", "1_0"],
    ["solve", "map01", "--start", "\u0663,3", "--goal", "4,4"],
    ["solve", "map01", "--start", "3,3\u00a0", "--goal", "4,4"],
    ["solve", "map01", "--start", "3,3", "--goal", "4,4", "--legs", "\u0662"],
])
def test_the_command_line_takes_ascii_digits_only(argv: list[str],
                                                  capsys: pytest.CaptureFixture) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "Traceback" not in err


HEADER = "type octile\nheight 1\nwidth 3\nmap\n.T.\n"


@pytest.mark.parametrize("text", [
    HEADER.replace("height 1", "height\u00a01"),
    HEADER.replace("height 1", "height\u30001"),
    HEADER.replace("\nheight", "\x0bheight"),
    HEADER.replace("\nwidth", "\u2028width"),
    HEADER.replace("height 1", "height +1"),
    HEADER.replace(".T.", ".T.\u00a0"),
])
def test_movingai_headers_take_ascii_blanks_and_newlines_only(text: str) -> None:
    with pytest.raises(MapFormatError):
        parse_movingai(text)


def test_movingai_and_text_maps_still_read_crlf() -> None:
    assert parse_movingai(HEADER.replace("\n", "\r\n")).shape == (1, 3)
    assert parse_text("#.\r\n..\r\n").shape == (2, 2)
    with pytest.raises(MapFormatError):
        parse_text("#.\u2028..")


@pytest.mark.parametrize("field", ["3\u00a0", "\u0663", "+3", "3.0", "nan"])
def test_scenario_integer_fields_take_ascii_digits_only(field: str, tmp_path) -> None:
    path = tmp_path / "t.scen"
    path.write_text(f"version 1\n0\tt.map\t4\t3\t0\t2\t{field}\t0\t3.4\n", encoding="utf-8")
    with pytest.raises(MapFormatError, match="goal x"):
        read_scenarios(path)


def test_a_scenario_must_name_the_map_it_is_solved_on(tmp_path, capsys) -> None:
    (tmp_path / "tiny.txt").write_text("....\n....\n....\n")
    (tmp_path / "other.scen").write_text("version 1\n0\tother.map\t4\t3\t0\t2\t3\t0\t3.0\n")
    code = main(["solve", str(tmp_path / "tiny.txt"), "--scen", str(tmp_path / "other.scen")])
    err = capsys.readouterr().err
    assert code == 2 and "names the map 'other.map', not tiny.txt" in err
    [s] = read_scenarios(tmp_path / "other.scen")
    check_scenario_map([s], tmp_path / "other.map")
    with pytest.raises(ScenarioError):
        check_scenario_map([s], tmp_path / "tiny.txt")


def test_the_older_leaks_are_typed(tmp_path) -> None:
    with pytest.raises(StudyTypeError, match="maps must be"):
        planning.Study(maps=5)
    grid = planning.GridMap.from_array(np.zeros((4, 4), dtype=bool))
    grid.to_image(tmp_path / "t.png")
    for threshold in ("0.5", None, True):
        with pytest.raises(MapTypeError, match="threshold"):
            planning.GridMap.from_image(tmp_path / "t.png", threshold=threshold)
