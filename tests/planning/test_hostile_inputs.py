"""Regression tests for the hostile inputs of issue 15 (planning half): typed errors, strict files."""

import math
import struct
import time
import zlib

import numpy as np
import pytest

import planning
from planning import GridMap, read_scenarios
from planning.errors import (
    InvalidBounds,
    InvalidOption,
    MapError,
    MapFormatError,
    MapTooLarge,
    MapTypeError,
    ObjectiveValueError,
    StudyError,
    UnknownMethod,
)
from planning.maps.files import MAX_IMAGE_PIXELS, parse_movingai

TINY = GridMap.from_text("...\n...\n...")


# -- wrong types and huge numbers ------------------------------------------------------------
@pytest.mark.parametrize("call", [
    lambda: planning.plan([[0]]),
    lambda: planning.plan(None),
    lambda: planning.optimal_path(None),
    lambda: planning.count_paths(None),
    lambda: planning.sample_feasible("map03"),
    lambda: planning.sample_paths([[0]], [1.0], size=1),
    lambda: planning.shortest_grid_path(None),
    lambda: planning.PathObjective(np.zeros((3, 3))),
], ids=["plan", "plan-None", "optimal_path", "count_paths", "sample_feasible", "sample_paths",
        "shortest_grid_path", "PathObjective"])
def test_planners_refuse_a_non_map(call):
    with pytest.raises(MapTypeError, match="must be a GridMap"):
        call()
    assert issubclass(MapTypeError, TypeError) and issubclass(MapTypeError, MapError)


def test_from_text_refuses_a_non_str():
    for value in (None, b"...", 5):
        with pytest.raises(MapTypeError, match="map text must be a str"):
            GridMap.from_text(value)


@pytest.mark.parametrize("options", [5, {"pso": 5}, {3: {}}, ["pso"]])
def test_study_options_must_be_a_mapping_of_mappings(options):
    with pytest.raises(StudyError, match="options"):
        planning.Study(maps=["map03"], methods=["pso"], options=options)


def test_huge_integers_are_refused_not_overflowed():
    with pytest.raises(InvalidBounds, match="0 <= low < high < inf"):
        planning.plan(TINY, bounds=(0, 10**400))
    with pytest.raises(InvalidOption, match="omega must be a number"):
        planning.PSO([(0, 1)], omega=10**400)
    with pytest.raises(InvalidOption, match="about 5000 digits"):
        planning.PSO([(0, 1)], omega=10**5000)  # the message must not hit the int-str limit
    with pytest.raises(InvalidBounds, match="finite"):
        planning.PSO([(0, 10**400)])


def test_minimize_refuses_the_abstract_base_and_missing_counts():
    f = lambda x: 0.0  # noqa: E731
    with pytest.raises(UnknownMethod, match="abstract"):
        planning.minimize(f, [(0, 1)], method=planning.Optimizer, budget=5)
    begin = time.perf_counter()
    with pytest.raises(InvalidOption, match="budget"):
        planning.minimize(f, [(0, 1)], method="pso", budget=None)
    assert time.perf_counter() - begin < 1
    with pytest.raises(InvalidOption, match="runs"):
        planning.minimize_many(lambda X: X.sum(axis=1), [(0, 1)], method="pso", budget=5,
                               runs=None)
    with pytest.raises(InvalidOption, match="budget"):
        planning.minimize_many(lambda X: X.sum(axis=1), [(0, 1)], method="pso", budget=None,
                               runs=2)


# -- objective values ------------------------------------------------------------------------
@pytest.mark.parametrize("value", ["1.5", None, True, np.bool_(False), 1 + 2j, [1.0], 10**400],
                         ids=["str", "None", "bool", "np.bool", "complex", "list", "huge-int"])
def test_objectives_must_return_a_real_number(value):
    with pytest.raises(ObjectiveValueError, match="objective returned") as info:
        planning.minimize(lambda x: value, [(0, 1)], method="pso", budget=5, rng=0)
    assert issubclass(ObjectiveValueError, TypeError)
    assert "Traceback" not in str(info.value)


@pytest.mark.parametrize("values", [
    np.array(["1", "2", "3"]), np.array([True, False, True]), [1.0, "2", 3.0],
    np.array([1.0, None, 3.0], dtype=object),
], ids=["str-array", "bool-array", "list-with-str", "object-None"])
def test_vectorised_objectives_must_return_real_numbers(values):
    with pytest.raises(ObjectiveValueError):
        planning.minimize(lambda X: values, [(0, 1)], method="pso", budget=3, popsize=3, rng=0,
                          vectorized=True)


def test_tell_refuses_non_real_values():
    opt = planning.PSO([(0, 1)], popsize=2, rng=0)
    x = opt.ask()
    with pytest.raises(ObjectiveValueError, match="entry 1"):
        opt.tell(x, [0.5, "0.1"])


def test_nan_counts_as_plus_infinity_and_numpy_numbers_are_fine():
    res = planning.minimize(lambda x: float("nan"), [(0, 1)], method="pso", budget=10, rng=0)
    assert res.fun == math.inf
    res = planning.minimize(lambda x: np.float32(x[0]), [(0, 1)], method="pso", budget=10, rng=0)
    assert 0 <= res.fun <= 1
    res = planning.minimize(lambda x: np.array(3), [(0, 1)], method="pso", budget=10, rng=0)
    assert res.fun == 3


# -- images ----------------------------------------------------------------------------------
def _png(width, height, depth=1):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    header = struct.pack(">IIBBBBB", width, height, depth, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(b"\0" * 10)) + chunk(b"IEND", b""))


def _gif(width, height):
    return (b"GIF89a" + struct.pack("<HH", width, height) + b"\x00\x00\x00\x2c"
            + struct.pack("<HHHH", 0, 0, width, height) + b"\x00\x02\x02\x44\x01\x00\x3b")


def _tiff(width, height):
    entries = [(256, 4, 1, width), (257, 4, 1, height), (258, 3, 1, 1), (259, 3, 1, 1),
               (262, 3, 1, 1), (273, 4, 1, 8), (278, 4, 1, height), (279, 4, 1, 1)]
    ifd = (struct.pack("<H", len(entries)) + b"".join(struct.pack("<HHII", *e) for e in entries)
           + struct.pack("<I", 0))
    return b"II*\x00" + struct.pack("<I", 8) + ifd


@pytest.mark.parametrize(("name", "data"), [
    ("huge.png", _png(2**32 - 1, 2**32 - 1)),
    ("bomb.png", _png(20000, 20000)),
    ("over.png", _png(5000, 5000)),
    ("bomb.gif", _gif(65535, 65535)),
    ("over.gif", _gif(5000, 5000)),
    ("bomb.tif", _tiff(100000, 100000)),
    ("over.tif", _tiff(5000, 5000)),
])
def test_images_over_the_pixel_limit_are_refused_from_the_header(tmp_path, name, data):
    path = tmp_path / name
    path.write_bytes(data)
    begin = time.perf_counter()
    with pytest.raises(MapTooLarge, match=f"{MAX_IMAGE_PIXELS:,}"):
        GridMap.from_image(path)
    assert time.perf_counter() - begin < 1


def test_a_broken_image_is_a_format_error(tmp_path):
    path = tmp_path / "broken.png"
    path.write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    with pytest.raises(MapFormatError, match=r"broken\.png"):
        GridMap.from_image(path)


# -- Moving AI files -------------------------------------------------------------------------
@pytest.mark.parametrize("value", ["+2", "1_0", "١", "٢", "²", "-1", "0", "1.0", "9" * 5000])
def test_movingai_header_takes_ascii_digits_only(value):
    text = f"type octile\nheight {value}\nwidth 1\nmap\n.\n"
    with pytest.raises(MapFormatError, match="height must be a positive integer"):
        parse_movingai(text)


def _scen(tmp_path, row, version="1"):
    path = tmp_path / "t.scen"
    path.write_text(f"version {version}\n{row}\n", encoding="utf-8")
    return path


@pytest.mark.parametrize(("row", "field"), [
    ("0\tm.map\t1_0\t3\t0\t2\t3\t0\t3.4", "width"),
    ("0\tm.map\t+4\t3\t0\t2\t3\t0\t3.4", "width"),
    ("0\tm.map\t4\t٣\t0\t2\t3\t0\t3.4", "height"),
    ("0\tm.map\t4\t3\t-0\t2\t3\t0\t3.4", "start x"),
    ("0\tm.map\t4\t3\t0\t2\t3\t0\tnan", "optimal length"),
    ("0\tm.map\t4\t3\t0\t2\t3\t0\tinf", "optimal length"),
    ("0\tm.map\t4\t3\t0\t2\t3\t0\t-5", "optimal length"),
    ("0\tm.map\t4\t3\t0\t2\t3\t0\t1e999", "optimal length"),
    ("0\tm.map\t4\t3\t0\t2\t3\t0\t1_0", "optimal length"),
    ("0\tm.map\t4\t3\t0\t2\t3\t0\t٣.٤", "optimal length"),
])
def test_scenario_rows_are_strict(tmp_path, row, field):
    with pytest.raises(MapFormatError, match=f"{field} must be"):
        read_scenarios(_scen(tmp_path, row))


@pytest.mark.parametrize("version", ["nan", "2", "1e0", "inf", "١"])
def test_scenario_version_must_be_known(tmp_path, version):
    with pytest.raises(MapFormatError, match="unknown version"):
        read_scenarios(_scen(tmp_path, "0\tm.map\t4\t3\t0\t2\t3\t0\t3.4", version))


@pytest.mark.parametrize("length", ["3.41421356", "0", "3", ".5", "1e2", "2.5E-1"])
def test_valid_scenario_lengths(tmp_path, length):
    [s] = read_scenarios(_scen(tmp_path, f"0\tm.map\t4\t3\t0\t2\t3\t0\t{length}", "1.0"))
    assert s.optimal_length == float(length)


# -- the command line ------------------------------------------------------------------------
@pytest.mark.parametrize(("name", "data"), [
    ("bomb.png", _png(20000, 20000)),
    ("huge.png", _png(2**32 - 1, 2**32 - 1)),
    ("bad.map", b"type octile\nheight 1_0\nwidth 1\nmap\n.\n"),
    ("arabic.map", "type octile\nheight ١\nwidth 1\nmap\n.\n".encode()),
])
def test_cli_refusals_are_one_line_and_exit_2(tmp_path, capsys, name, data):
    from planning.cli import main

    path = tmp_path / name
    path.write_bytes(data)
    assert main(["solve", str(path), "--budget", "5"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and err.startswith("catalan-plan: error: ")


def test_cli_memory_error_is_one_line(monkeypatch, capsys):
    from planning.cli import main

    def boom(*_args, **_kwargs):
        raise MemoryError

    monkeypatch.setattr(planning, "plan", boom)
    assert main(["solve", "map03", "--budget", "5"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("catalan-plan: error: out of memory") and len(err.splitlines()) == 1


def test_cli_warnings_are_one_line(tmp_path, capsys):
    from planning.cli import main

    folder = tmp_path / "s"
    argv = ["study", "--maps", "map03", "--methods", "pso", "--runs", "1", "--budget", "10",
            "--no-report", "-o", str(folder)]
    assert main(argv) == 0
    with open(folder / "cells.jsonl", "a") as handle:
        handle.write("{broken\n")
    capsys.readouterr()
    assert main([*argv, "--resume"]) == 0
    err = capsys.readouterr().err
    assert err.startswith("catalan-plan: warning: ") and len(err.strip().splitlines()) == 1
