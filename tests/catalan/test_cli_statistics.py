"""The ``distribution`` and ``identify`` subcommands: output, JSON, exit codes, one-line errors."""

import json
import subprocess
import sys

import pytest

import catalan
from catalan.cli import main


def test_distribution_text_and_json(capsys):
    assert main(["distribution", "dyck_path", "peaks", "4"]) == 0
    assert capsys.readouterr().out.split("\n") == ["1 1", "2 6", "3 6", "4 1", ""]
    assert main(["distribution", "avoiding_permutation", "inversions", "30", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["method"].startswith("recurrence for dyck_path area")
    assert dict(map(tuple, data["distribution"])) == catalan.distribution("dyck_path", "area", 30)


@pytest.mark.parametrize("argv, message", [
    (["distribution", "dyck_path", "leaves", "3"], "dyck_path has no statistic 'leaves'; choose one of area"),
    (["distribution", "dyck", "peaks", "3"], "unknown family 'dyck'"),
    (["distribution", "binary_tree", "path_length", "18"], "C_18 = 477,638,700 packed words"),
    (["distribution", "binary_tree", "path_length", "16", "--max-objects", "1000"],
     "C_16 = 35,357,670 packed words, more than max_objects = 1,000"),
    (["distribution", "dyck_path", "peaks", "-1"], "n must be a non-negative integer"),
    (["identify", "dyck_path", "x.size / 2"], "returned 0.0 (float)"),
    (["identify", "dyck_path", "x.nope"], "raised AttributeError"),
    (["identify", "dyck_path", "1 +"], "neither module:function nor a Python expression"),
    (["identify", "dyck_path", "no_such_module:f"], "cannot load the statistic"),
    (["identify", "dyck_path", "len", "--max-n", "20"], "max_n = 20 is more than"),
])
def test_bad_input_is_one_line_and_status_2(capsys, argv, message):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "Traceback" not in err


def test_identify_expression_and_module(capsys):
    assert main(["identify", "dyck_path", "sum(1 for a, b in zip(x.steps, x.steps[1:]) if a and not b)",
                 "--max-n", "6"]) == 0  # the default 7 takes 3x the CPU
    out = capsys.readouterr().out
    assert "compared for n = 0..6" in out
    assert "dyck_path.peaks via itself" in out and "noncrossing_partition.blocks via biane" in out
    assert main(["identify", "ordered_tree", "catalan.statistics.trees:tree_height", "--json",
                 "--max-n", "5"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {"family": "dyck_path", "statistic": "height", "relation": "equal", "route": ["contour"],
            "at_zero": True} in data["matches"]
    assert data["sizes"] == [0, 1, 2, 3, 4, 5]


def test_identify_no_match_exits_1(capsys):
    # the number of 1s in the first half of the Dyck word: nothing registered
    assert main(["identify", "dyck_path", "sum(x.steps[:x.size])", "--max-n", "5"]) == 1
    captured = capsys.readouterr()
    assert "equal to no registered statistic" in captured.out
    assert "no registered statistic equals it" in captured.err


def test_module_entry_point():
    proc = subprocess.run([sys.executable, "-m", "catalan.cli", "distribution", "binary_tree", "leaves", "5"],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0 and proc.stdout.split("\n")[:2] == ["1 16", "2 24"]
