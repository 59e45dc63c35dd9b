import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import catalan
from catalan.cli import main


def run(capsys, *argv):
    status = main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


def test_count(capsys):
    assert run(capsys, "count", "binary_tree", "10") == (0, "16796\n", "")
    status, out, _ = run(capsys, "count", "dyck_path", "4", "--json")
    assert status == 0 and json.loads(out) == {"family": "dyck_path", "n": 4, "count": 14}


def test_list_orders_and_limits(capsys):
    status, out, _ = run(capsys, "list", "dyck_path", "3")
    assert status == 0 and out.split() == [str(p) for p in catalan.iterate("dyck_path", 3)]
    status, out, _ = run(capsys, "list", "parentheses", "4", "--order", "gray", "--limit", "5")
    expected = [str(p) for p in catalan.iterate("parentheses", 4, order="gray")][:5]
    assert status == 0 and out.split() == expected
    status, out, _ = run(capsys, "list", "triangulation", "3", "--limit", "2", "--json")
    data = json.loads(out)
    assert data["order"] == "lex" and data["objects"] == [
        str(t) for t in catalan.iterate("triangulation", 3)][:2]


def test_rank_unrank_round_trip(capsys):
    for family in catalan.FAMILIES:
        obj = catalan.unrank(family, 5, 17)
        status, out, err = run(capsys, "rank", family, str(obj))
        assert (status, out, err) == (0, "17\n", "")
        status, out, _ = run(capsys, "unrank", family, "5", "17", "--json")
        assert status == 0
        assert json.loads(out) == {"family": family, "n": 5, "index": 17, "object": str(obj)}


def test_sample_is_seeded(capsys):
    first = run(capsys, "sample", "binary_tree", "6", "--seed", "4", "--count", "3")
    again = run(capsys, "sample", "binary_tree", "6", "--seed", "4", "--count", "3")
    assert first == again and first[0] == 0
    trees = first[1].split()
    assert len(trees) == 3 and all(catalan.BinaryTree.parse(t).size == 6 for t in trees)
    assert trees == [str(t) for t in catalan.sample("binary_tree", 6, rng=4, size=3)]
    status, out, _ = run(capsys, "sample", "dyck_path", "5", "--json")
    assert status == 0 and len(json.loads(out)["objects"]) == 1


def test_convert_and_verify(capsys):
    tree = catalan.BinaryTree.parse("[[.,.],[.,.]]")
    status, out, _ = run(capsys, "convert", "binary_tree", str(tree), "--to", "dyck_path")
    assert (status, out) == (0, f"{catalan.convert(tree, 'dyck_path')}\n")
    path = catalan.DyckPath.parse("110100")
    status, out, _ = run(capsys, "convert", "dyck_path", str(path), "--to", "noncrossing_partition",
                         "--json")
    image = catalan.convert(path, "noncrossing_partition")
    assert status == 0 and json.loads(out) == {"from": "dyck_path", "to": "noncrossing_partition",
                                               "object": "110100", "image": str(image)}
    status, out, _ = run(capsys, "verify", "--max-n", "3")
    assert status == 0 and "all passed" in out
    status, out, _ = run(capsys, "verify", "--max-n", "3", "--json")
    data = json.loads(out)
    assert status == 0 and data["ok"] and data["checks"] and all(c["ok"] for c in data["checks"])


def test_draw_writes_a_file(capsys, tmp_path):
    target = tmp_path / "tree.png"
    status, out, _ = run(capsys, "draw", "binary_tree", "[[.,.],.]", "-o", str(target))
    assert status == 0 and out == f"wrote {target}\n"
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("argv, message", [
    (["count", "trees", "3"], "catalan count: error: unknown family 'trees'; choose one of"),
    (["count", "dyck_path", "x"], "argument n: invalid integer 'x' (ASCII digits only"),
    (["count", "dyck_path", "\u0663"], "argument n: invalid integer '\u0663'"),
    (["list", "dyck_path", "-1"], "catalan list: error: n must be a non-negative integer, got -1"),
    (["list", "dyck_path", "3", "--order", "grey"], "invalid choice: 'grey'"),
    (["list", "dyck_path", "3", "--limit", "-2"], "--limit must be non-negative, got -2"),
    (["rank", "dyck_path", "1001"], "catalan rank: error: the path goes below the axis at step 2"),
    (["rank", "parentheses", "(()"], "1 unmatched '(' at the end of '(()'"),
    (["unrank", "dyck_path", "3", "5"], "index 5 is out of range for dyck_path of size 3: valid "
                                        "indices are 0 to 4"),
    (["sample", "dyck_path", "3", "--count", "-1"], "--count must be non-negative, got -1"),
    (["convert", "dyck_path", "1100", "--to", "tree"], "unknown family 'tree'"),
    (["convert", "dyck_path", "1100"], "the following arguments are required: --to"),
    (["draw", "dyck_path", "1100", "-o", "/nonexistent/dir/x.png"], "cannot write the drawing to"),
    (["verify"], "the following arguments are required: --max-n"),
    (["verify", "--max-n", "-1"], "max_n must be a non-negative integer"),
    ([], "the following arguments are required: COMMAND"),
    (["frobnicate"], "invalid choice: 'frobnicate'"),
])
def test_bad_input_is_one_line_and_status_2(capsys, argv, message):
    status, out, err = run(capsys, *argv)
    assert status == 2 and out == ""
    assert err.count("\n") == 1 and message in err
    assert "Traceback" not in err


def test_help_exits_zero(capsys):
    status, out, _ = run(capsys, "--help")
    assert status == 0 and "unrank" in out and "verify" in out


def test_installed_console_script():
    script = Path(sys.executable).with_name("catalan")
    path = str(script) if script.exists() else shutil.which("catalan")
    if path is None:
        pytest.skip("the catalan console script is not installed next to this Python")
    done = subprocess.run([path, "unrank", "binary_tree", "3", "2"], capture_output=True,
                          text=True, timeout=60, check=False)
    assert (done.returncode, done.stdout, done.stderr) == (0, "[[.,.],[.,.]]\n", "")
    done = subprocess.run([path, "count", "nope", "3"], capture_output=True, text=True,
                          timeout=60, check=False)
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "unknown family" in done.stderr


def test_list_streams_and_stops_quietly_when_the_reader_closes_the_pipe():
    # 6.6e9 Dyck paths of size 20: only a streaming command can answer two lines in time.
    import os

    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    proc = subprocess.Popen([sys.executable, "-m", "catalan.cli", "list", "dyck_path", "20"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    try:
        lines = [proc.stdout.readline(), proc.stdout.readline()]
        proc.stdout.close()
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    first = [str(p) for p in catalan.iterate("dyck_path", 20, stop=2)]
    assert [line.decode().strip() for line in lines] == first
    assert proc.returncode == 0
    assert err == b""


def test_list_json_streams_the_same_document(capsys):
    status, out, _ = run(capsys, "list", "ordered_tree", "4", "--json")
    assert status == 0 and json.loads(out) == {
        "family": "ordered_tree", "n": 4, "order": "lex",
        "objects": [str(t) for t in catalan.iterate("ordered_tree", 4)]}
    status, out, _ = run(capsys, "list", "binary_tree", "3", "--limit", "0", "--json")
    assert status == 0 and json.loads(out)["objects"] == []


@pytest.mark.parametrize("fmt", ["svg", "png", "pdf", "tex"])
def test_draw_formats(capsys, tmp_path, fmt):
    target = tmp_path / "picture.out"
    status, out, _ = run(capsys, "draw", "ordered_tree", "[[[]][]]", "--format", fmt, "-o",
                         str(target), "--json")
    assert status == 0 and json.loads(out)["format"] == fmt
    data = target.read_bytes()
    head = {"svg": b"<?xml", "png": b"\x89PNG", "pdf": b"%PDF", "tex": b"\\documentclass"}[fmt]
    assert data.lstrip().startswith(head)
    if fmt == "tex":
        tree = catalan.OrderedTree.parse("[[[]][]]")
        assert data.decode() == tree.to_latex(document=True)


def test_draw_to_stdout_and_format_errors(capsys, tmp_path):
    status, out, _ = run(capsys, "draw", "dyck_path", "1100", "--format", "tex")
    assert status == 0 and out == catalan.DyckPath.parse("1100").to_latex(document=True)
    status, out, err = run(capsys, "draw", "dyck_path", "1100")  # stdout: a text picture
    assert status == 0 and out == catalan.DyckPath("1100").ascii_art() + "\n"
    status, out, err = run(capsys, "draw", "dyck_path", "1100", "--format", "ascii", "-o",
                           str(tmp_path / "x.txt"))
    assert status == 0 and (tmp_path / "x.txt").read_text() == catalan.DyckPath("1100").ascii_art() + "\n"
    status, out, err = run(capsys, "draw", "dyck_path", "1100", "-o", str(tmp_path / "x.jpg2"))
    assert status == 2 and "needs a suffix that names the format" in err
    # --format and the suffix must agree: no SVG written into a .png file
    status, out, err = run(capsys, "draw", "dyck_path", "1100", "-o", str(tmp_path / "t.png"),
                           "--format", "svg")
    assert status == 2 and "--format svg does not match the output file" in err
    assert "t.svg or drop --format" in err and not (tmp_path / "t.png").exists()
    status, out, err = run(capsys, "draw", "dyck_path", "1100", "--format", "gif")
    assert status == 2 and "invalid choice: 'gif'" in err
    status, out, _ = run(capsys, "draw", "dyck_path", "1100", "-o", str(tmp_path / "x.TEX"))
    assert status == 0 and (tmp_path / "x.TEX").read_text().startswith("\\documentclass")


def test_discoverable(capsys):
    status, out, _ = run(capsys, "--version")
    assert status == 0 and out.strip() == f"catalan {catalan.__version__} (catalan-paths)"
    status, out, _ = run(capsys, "families")
    assert status == 0 and [line.split()[0] for line in out.splitlines()] == list(catalan.FAMILIES)
    status, out, _ = run(capsys, "families", "--json")
    assert {row["family"] for row in json.loads(out)["families"]} == set(catalan.FAMILIES)
    status, out, _ = run(capsys, "statistics", "binary_tree")
    assert status == 0 and [line.split()[0] for line in out.splitlines()] == list(
        catalan.STATISTICS["binary_tree"])
    status, out, _ = run(capsys, "statistics", "--json")
    rows = json.loads(out)["statistics"]
    assert len(rows) == sum(len(t) for t in catalan.STATISTICS.values())
    status, _, err = run(capsys, "statistics", "tree")
    assert status == 2 and "unknown family 'tree'" in err


def test_every_argument_has_help():
    from catalan.cli import _parser

    parser = _parser()
    subs = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    for name, sub in subs.choices.items():
        for action in sub._actions:
            assert action.help, f"catalan {name}: {action.dest} has no help"


def test_the_limits_are_options_named_in_the_messages(capsys):
    """A refusal says which option raises the limit (not the Python function), and it works."""
    import catalan

    before = (catalan.get_work_limit(), catalan.get_memory_limit())
    assert main(["unrank", "dyck_path", "1000", "5", "--work-limit", "1000"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.rstrip().endswith("raise it with --work-limit UNITS")
    assert main(["unrank", "dyck_path", "1000", "5", "--work-limit", "1e7"]) == 0
    capsys.readouterr()
    assert main(["sample", "dyck_path", "1000", "--count", "100", "--memory-limit", "1000"]) == 2
    assert capsys.readouterr().err.rstrip().endswith("raise it with --memory-limit BYTES")
    assert (catalan.get_work_limit(), catalan.get_memory_limit()) == before  # restored
    for bad in ("0", "-5", "1.5e3", "3e99", "١٠"):
        assert main(["count", "dyck_path", "3", "--work-limit", bad]) == 2
        assert "invalid limit" in capsys.readouterr().err
