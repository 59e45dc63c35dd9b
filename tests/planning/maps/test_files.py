"""Tests of the map and scenario file formats (planning.maps.files and the GridMap methods)."""

from __future__ import annotations

import itertools
import os
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from planning import GridMap, MapError, MapFormatError, Scenario, read_scenarios

#: The shared Moving AI maps; ``CATALAN_MOVINGAI_DIR`` points elsewhere (e.g. from a worktree).
SHARED = Path(os.environ.get("CATALAN_MOVINGAI_DIR",
                           Path(__file__).resolve().parents[3] / ".." / "shared" / "data" / "movingai"))


def _small_maps() -> list[np.ndarray]:
    """Every 2 x 3 map with free corners (start and goal)."""
    out = []
    for bits in itertools.product([False, True], repeat=4):
        arr = np.zeros((2, 3), dtype=bool)
        arr[0, 1], arr[0, 2], arr[1, 0], arr[1, 1] = bits
        out.append(arr)
    return out


def _random_maps(seed: int = 3, count: int = 10) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        h, w = (int(v) for v in rng.integers(1, 9, size=2))
        arr = rng.random((h, w)) < 0.4
        arr[0, 0] = arr[-1, -1] = False
        out.append(arr)
    return out


MAPS = _small_maps() + _random_maps()


@st.composite
def grid_maps(draw: st.DrawFn) -> GridMap:
    """Valid maps by construction: any boolean array, the two corners then freed."""
    shape = draw(st.tuples(st.integers(1, 70), st.integers(1, 70)))
    blocked = draw(arrays(np.bool_, shape))
    blocked[0, 0] = blocked[-1, -1] = False
    return GridMap.from_array(blocked, name="h")


@given(grid_maps())
def test_text_and_movingai_round_trips_property(grid: GridMap) -> None:
    assert GridMap.from_text(grid.to_text(), name="h") == grid
    from planning.maps.files import format_movingai, parse_movingai

    assert np.array_equal(parse_movingai(format_movingai(grid.blocked)), grid.blocked)


# -- text ----------------------------------------------------------------------------------------


@pytest.mark.parametrize("array", MAPS)
def test_text_round_trip(array: np.ndarray) -> None:
    grid = GridMap.from_array(array)
    text = grid.to_text()
    assert GridMap.from_text(text) == grid
    assert len(text.splitlines()) == grid.height


def test_text_first_line_is_top_row() -> None:
    grid = GridMap.from_text(".#.\n@..\n...")
    assert grid.blocked[2, 1] and grid.blocked[1, 0]
    assert grid.blocked.sum() == 2
    assert grid.to_text() == ".#.\n#..\n...\n"


def test_text_ignores_surrounding_blank_lines_and_trailing_spaces() -> None:
    grid = GridMap.from_text("\n\n.#.  \n...\r\n\n")
    assert grid.shape == (2, 3)


@pytest.mark.parametrize(
    "text, pattern",
    [
        ("", r"map.txt, line 1, column 1: the map text has no rows"),
        ("\n  \n", r"map.txt, line 1, column 1: the map text has no rows"),
        ("...\n..\n...", r"map.txt, line 2, column 3: row has 2 characters; expected 3"),
        ("...\n....\n...", r"map.txt, line 2, column 4: row has 4 characters; expected 3"),
        ("...\n.x.\n...", r"map.txt, line 2, column 2: unknown character 'x'; valid characters"),
        ("...\n. .\n...", r"line 2, column 2: unknown character ' '"),
        ("...\n\n...", r"map.txt, line 2, column 1: blank line between map rows"),
    ],
)
def test_text_errors(text: str, pattern: str) -> None:
    with pytest.raises(MapFormatError, match=pattern):
        GridMap.from_text(text, source="map.txt")


def test_text_error_default_source() -> None:
    with pytest.raises(MapFormatError, match=re.escape("<text>, line 1, column 1")):
        GridMap.from_text("x")


# -- Moving AI .map -------------------------------------------------------------------------------


@pytest.mark.parametrize("array", MAPS)
def test_movingai_round_trip(array: np.ndarray, tmp_path: Path) -> None:
    grid = GridMap.from_array(array, name="m")
    grid.to_movingai(tmp_path / "m.map")
    assert GridMap.from_movingai(tmp_path / "m.map") == grid


def _write(tmp_path: Path, text: str, name: str = "t.map") -> Path:
    path = tmp_path / name
    path.write_bytes(text.encode("ascii"))
    return path


def test_movingai_terrain_and_orientation(tmp_path: Path) -> None:
    text = "type octile\nheight 3\nwidth 4\nmap\nG.TS\n@O.W\n..S.\n"
    grid = GridMap.from_movingai(_write(tmp_path, text))
    assert grid.name == "t"
    expected = np.array(
        [
            [0, 0, 0, 0],  # bottom row: "..S."
            [1, 1, 0, 1],  # "@O.W"
            [0, 0, 1, 0],  # top row: "G.TS"
        ],
        dtype=bool,
    )
    assert np.array_equal(grid.blocked, expected)


def test_movingai_variants_accepted(tmp_path: Path) -> None:
    # width before height, CRLF line endings, trailing blank lines
    text = "type octile\r\nwidth 2\r\nheight 1\r\nmap\r\n..\r\n\r\n\r\n"
    grid = GridMap.from_movingai(_write(tmp_path, text), name="x")
    assert grid.shape == (1, 2) and grid.name == "x"


@pytest.mark.parametrize(
    "text, pattern",
    [
        ("", r"line 1, column 1: missing header"),
        ("height 2\nwidth 2\nmap\n..\n..\n", r"line 1, column 1: expected the header line 'type octile'"),
        ("type grid\nheight 1\nwidth 1\nmap\n.\n", r"line 1, column 1: expected the header line 'type octile'"),
        ("type octile\nheight 2\nwidth 2\n..\n..\n", r"line 4, column 1: unexpected header line '..'"),
        ("type octile\nheight 2\nwidth 2\n", r"line 4, column 1: the file ends inside the header; missing 'map'"),
        ("type octile\nheight 1\nmap\n.\n", r"line 3, column 1: the header has no 'width' line"),
        ("type octile\nheight x\nwidth 1\nmap\n.\n", r"line 2, column 8: height must be a positive integer; got 'x'"),
        ("type octile\nheight 0\nwidth 1\nmap\n", r"line 2, column 8: height must be a positive"),
        ("type octile\nheight 1\nheight 1\nwidth 1\nmap\n.\n", r"line 3, column 1: unexpected header line 'height 1'"),
        ("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", r"line 6, column 3: row has 2 characters; expected 3"),
        ("type octile\nheight 2\nwidth 3\nmap\n....\n...\n", r"line 5, column 4: row has 4 characters; expected 3"),
        ("type octile\nheight 2\nwidth 3\nmap\n...\n.#.\n", r"line 6, column 2: unknown character '#'; valid characters are"),
        ("type octile\nheight 3\nwidth 3\nmap\n...\n...\n", r"line 7, column 1: the file ends after 2 of the 3 map rows"),
        ("type octile\nheight 1\nwidth 3\nmap\n...\n\n...\n", r"line 7, column 1: trailing content after the 1 map rows"),
    ],
)
def test_movingai_errors(text: str, pattern: str, tmp_path: Path) -> None:
    path = _write(tmp_path, text, "bad.map")
    with pytest.raises(MapFormatError, match=re.escape(str(path)) + ", " + pattern):
        GridMap.from_movingai(path)


def test_movingai_blocked_corner_loads(tmp_path: Path) -> None:
    path = _write(tmp_path, "type octile\nheight 2\nwidth 2\nmap\n..\n@.\n")
    grid = GridMap.from_movingai(path)  # the default query's start is blocked: still a map
    assert grid.start == (0, 0) and grid.blocked[0, 0]
    assert GridMap.from_movingai(path, start=(1, 0)).start == (1, 0)
    with pytest.raises(MapError, match=r"start \(0, 0\) is a blocked cell"):
        GridMap.from_movingai(path, start=(0, 0))  # an explicit cell must be free


# -- images ------------------------------------------------------------------------------------


@pytest.mark.parametrize("array", _random_maps(seed=8, count=6))
def test_image_round_trip(array: np.ndarray, tmp_path: Path) -> None:
    grid = GridMap.from_array(array, name="pic")
    grid.to_image(tmp_path / "pic.png")
    assert GridMap.from_image(tmp_path / "pic.png") == grid


def test_image_threshold_rgb_and_alpha(tmp_path: Path) -> None:
    import matplotlib.image as mpimg

    # one pixel row, top = the only row: black, dark grey, mid grey (0.6), white, transparent black
    rgba = np.zeros((1, 5, 4))
    rgba[0, :, 3] = 1.0
    rgba[0, 1, :3] = 0.3
    rgba[0, 2, :3] = 0.6
    rgba[0, 3, :3] = 1.0
    rgba[0, 4, 3] = 0.0
    path = tmp_path / "shades.png"
    mpimg.imsave(path, rgba)
    grid = GridMap.from_image(path, start=(3, 0), goal=(3, 0))
    assert grid.blocked.tolist() == [[True, True, False, False, False]]
    grid = GridMap.from_image(path, threshold=0.7, start=(3, 0), goal=(3, 0))
    assert grid.blocked.tolist() == [[True, True, True, False, False]]
    # pure red has luminance 0.299: dark
    red = np.zeros((2, 1, 3))
    red[0, 0] = (1.0, 0.0, 0.0)
    red[1, 0] = (1.0, 1.0, 1.0)
    mpimg.imsave(tmp_path / "red.png", red)
    grid = GridMap.from_image(tmp_path / "red.png", start=(0, 0), goal=(0, 0))
    assert grid.blocked[:, 0].tolist() == [False, True]  # top pixel row is y = 1


def test_image_errors(tmp_path: Path) -> None:
    bogus = tmp_path / "not.png"
    bogus.write_text("hello")
    with pytest.raises(MapFormatError, match=re.escape(str(bogus))):
        GridMap.from_image(bogus)
    GridMap.from_array([[0]]).to_image(tmp_path / "ok.png")
    for threshold in (0.0, 1.5, -1.0):
        with pytest.raises(MapError, match="threshold must be in"):
            GridMap.from_image(tmp_path / "ok.png", threshold=threshold)


# -- scenarios ---------------------------------------------------------------------------------


SCEN = "version 1\n0\tm.map\t5\t4\t0\t3\t4\t0\t5.65685425\n3\tm.map\t5\t4\t2\t1\t1\t2\t1.41421356\n\n"


def test_read_scenarios(tmp_path: Path) -> None:
    path = _write(tmp_path, SCEN, "m.scen")
    scenarios = read_scenarios(path)
    assert scenarios == [
        Scenario(0, "m.map", 5, 4, 0, 3, 4, 0, 5.65685425),
        Scenario(3, "m.map", 5, 4, 2, 1, 1, 2, 1.41421356),
    ]
    assert scenarios[0].start == (0, 0) and scenarios[0].goal == (4, 3)
    assert scenarios[1].start == (2, 2) and scenarios[1].goal == (1, 1)
    with pytest.raises(AttributeError):
        scenarios[0].bucket = 1  # type: ignore[misc]


def test_read_scenarios_space_separated(tmp_path: Path) -> None:
    path = _write(tmp_path, "version 1.0\n1 m.map 2 2 0 0 1 1 1.41421356\n", "s.scen")
    assert read_scenarios(path)[0].goal == (1, 0)


@pytest.mark.parametrize(
    "text, pattern",
    [
        ("", r"line 1, column 1: missing version line"),
        ("0\tm.map\t5\t4\t0\t3\t4\t0\t5.6\n", r"line 1, column 1: missing version line"),
        ("version one\n", r"line 1, column 9: unknown version 'one'; this reader knows version 1 and 1\.0"),
        ("version 1\n0\tm.map\t5\t4\t0\t3\t4\t0\n", r"line 2, column 20: expected 9 fields .* got 8"),
        ("version 1\n0\tm.map\t5\t4\t0\t3\t4\t0\t5.6\tjunk\n", r"line 2, column 25: expected 9 fields"),
        ("version 1\n0\tm.map\t5\tfour\t0\t3\t4\t0\t5.6\n", r"line 2, column 11: height must be a non-negative integer \(ASCII digits\); got 'four'"),
        ("version 1\n0\tm.map\t5\t4\t0\t3\t4\t0\tfar\n", r"line 2, column 21: optimal length must be a finite non-negative decimal number"),
        ("version 1\n0\tm.map\t5\t4\t0\t3\t5\t0\t5.6\n", r"line 2, column 17: goal x 5 is outside the map size 0..4"),
        ("version 1\n0\tm.map\t5\t4\t0\t-1\t4\t0\t5.6\n", r"line 2, column 15: start y must be a non-negative integer \(ASCII digits\); got '-1'"),
    ],
)
def test_read_scenarios_errors(text: str, pattern: str, tmp_path: Path) -> None:
    path = _write(tmp_path, text, "bad.scen")
    with pytest.raises(MapFormatError, match=re.escape(str(path)) + ", " + pattern):
        read_scenarios(path)


# -- the real Moving AI maps (optional: a fresh clone lacks ../shared) ----------------------------


@pytest.fixture
def shared() -> Path:
    if not SHARED.is_dir():
        pytest.skip(f"optional Moving AI data not found at {SHARED} (absent in a fresh clone)")
    return SHARED


def _header_shape(path: Path) -> tuple[int, int]:
    lines = path.read_text().splitlines()
    sizes = dict(line.split() for line in lines[1:3])
    return int(sizes["height"]), int(sizes["width"])


def _free_corners(blocked: np.ndarray) -> tuple[tuple[int, int], tuple[int, int]]:
    """A free start minimising x + y and a free goal up-right of it maximising x + y."""
    ys, xs = np.nonzero(~blocked)
    i = int(np.argmin(xs + ys))
    sx, sy = int(xs[i]), int(ys[i])
    keep = (xs >= sx) & (ys >= sy)
    j = int(np.argmax(np.where(keep, xs + ys, -1)))
    return (sx, sy), (int(xs[j]), int(ys[j]))


def test_real_movingai_maps(shared: Path, tmp_path: Path) -> None:
    from planning.maps.files import parse_movingai

    paths = sorted(shared.glob("*.map"))
    assert len(paths) >= 5
    for path in paths:
        blocked = parse_movingai(path.read_text(), source=str(path))
        assert blocked.shape == _header_shape(path)
        start, goal = _free_corners(blocked)
        grid = GridMap.from_movingai(path, start=start, goal=goal)
        assert grid.name == path.stem
        # rows are flipped: the first map line of the file is the top row
        first_row = path.read_text().splitlines()[4]
        assert [c in "@OTW" for c in first_row] == grid.blocked[-1].tolist()
        grid.to_movingai(tmp_path / path.name)
        assert GridMap.from_movingai(tmp_path / path.name, start=start, goal=goal) == grid
    for path in paths:  # every map loads as it is, blocked corners included
        assert GridMap.from_movingai(path).shape == _header_shape(path)
    empty = GridMap.from_movingai(shared / "empty-32-32.map")
    assert empty.shape == (32, 32) and not empty.blocked.any()


def test_real_scenarios(shared: Path) -> None:
    scenarios = read_scenarios(shared / "ost003d-random-1.scen")
    assert len(scenarios) == 1000
    grid = GridMap.from_movingai(shared / "ost003d.map", start=(100, 100), goal=(100, 100))
    for s in scenarios:
        assert s.map == "ost003d.map" and (s.width, s.height) == (grid.width, grid.height)
        assert grid.is_free(*s.start) and grid.is_free(*s.goal)


def test_scenario_at_and_sizes() -> None:
    from planning import ScenarioError, check_scenario_sizes, scenario_at

    problems = [Scenario(0, "m.map", 4, 3, 0, 2, 3, 0, 3.41421356),
                Scenario(0, "m.map", 4, 3, 1, 2, 3, 1, 2.41421356)]
    assert scenario_at(problems, 1) is problems[1]
    assert scenario_at(problems, np.int64(0)) is problems[0]
    for bad in (2, -1):
        with pytest.raises(ScenarioError, match=r"out of range: m.scen has 2 problems \(0..1\)"):
            scenario_at(problems, bad, source="m.scen")
    for bad in (True, 1.0, "0"):  # the wrong type: a TypeError too (issue 23)
        with pytest.raises(TypeError, match=r"not an integer index .*m.scen has 2 problems"):
            scenario_at(problems, bad, source="m.scen")
    with pytest.raises(ScenarioError, match=r"has 0 problems \(none\)"):
        scenario_at([], 0)
    check_scenario_sizes(problems, 4, 3)
    with pytest.raises(ScenarioError, match=r"s.scen: problem 0 is for a 4 x 3 map \(m.map\); "
                                            r"big.map is 5 x 3"):
        check_scenario_sizes(problems, 5, 3, source="s.scen", map_name="big.map")
    assert issubclass(ScenarioError, MapError) and issubclass(ScenarioError, ValueError)
