"""Regression tests for the hostile inputs of issue 15 (catalan half): typed errors, limits up front."""

import subprocess
import sys
import time

import pytest

import catalan
from catalan import TooLarge, WrongFamily
from catalan.cli import main

BIG = "9" * 4301  # over CPython's int <-> str limit of 4300 digits


@pytest.fixture
def restore_limit():
    old = catalan.get_memory_limit()
    yield
    catalan.set_memory_limit(old)


@pytest.mark.parametrize(("family", "text"), [
    ("lukasiewicz_word", BIG),
    ("avoiding_permutation", BIG),
    ("avoiding_permutation", f"1 {BIG}"),
    ("noncrossing_partition", "{" + BIG + "}"),
    ("noncrossing_matching", f"1-{BIG}"),
    ("noncrossing_matching", f"{BIG}-1"),
    ("triangulation", f"{BIG}-gon: 0-2"),
    ("triangulation", f"5-gon: 0-{BIG}"),
    ("young_tableau", f"{BIG} / 1"),
    ("young_tableau", f"1 / {BIG}"),
])
def test_int_string_limit_does_not_leak(family, text):
    cls = catalan.family_class(family)
    with pytest.raises(getattr(catalan, f"Invalid{cls.__name__}"), match=r"at most 20|more than 20"):
        catalan.parse(family, text)


@pytest.mark.parametrize(("family", "text", "value"), [
    ("lukasiewicz_word", "0" * 5000 + "1 0", (1, 0)),
    ("avoiding_permutation", "0" * 5000 + "1", (1,)),
])
def test_leading_zeros_are_not_digits_of_the_value(family, text, value):
    assert catalan.parse(family, text)._dyck_word() == catalan.parse(
        family, " ".join(str(v) for v in value))._dyck_word()


@pytest.mark.parametrize("text", ["+1 0", "1_0 0", "١ 0", "²"])
def test_parsers_take_ascii_digits_only(text):
    with pytest.raises(catalan.InvalidLukasiewiczWord):
        catalan.parse("lukasiewicz_word", text)


def test_statistic_of_another_family_is_a_type_error():
    with pytest.raises(WrongFamily, match=r"takes a DyckPath, got .*BinaryTree"):
        catalan.statistic("dyck_path", "peaks")(catalan.BinaryTree())
    assert issubclass(WrongFamily, TypeError)


@pytest.mark.parametrize("call", [
    lambda: next(catalan.iterate("dyck_path", 2**63, order="gray")),
    lambda: catalan.iter_dyck_gray(10**30),
    lambda: catalan.iter_binary_tree_rotations(10**30),
    lambda: next(catalan.iterate("dyck_path", 10**20)),
    lambda: next(catalan.iterate("triangulation", 99999999999999999999)),
    lambda: next(catalan.iterate("binary_tree", 10**12, start=5)),
    lambda: catalan.count("dyck_path", 10**10),
    lambda: catalan.unrank("dyck_path", 10**9, 0),
    lambda: catalan.sample("dyck_path", 3, size=10**11),
    lambda: catalan.sample("dyck_path", 10**10),
    lambda: catalan.sample_array(3, size=10**11),
    lambda: catalan.sample_lukasiewicz(3, 1.0, size=10**11),
    lambda: catalan.ballot_number(10**11, 10**11),
    lambda: catalan.narayana_number(10**11, 10**10),
], ids=["gray-2^63", "iter_dyck_gray", "rotations", "iterate", "iterate-tri", "iterate-range",
        "count", "unrank", "sample-count", "sample-size", "sample_array", "sample_lukasiewicz",
        "ballot", "narayana"])
def test_limits_are_checked_before_work_starts(call):
    begin = time.perf_counter()
    with pytest.raises(TooLarge, match="over the memory limit"):
        call()
    assert time.perf_counter() - begin < 1


def test_a_small_binomial_of_a_huge_size_is_computed():
    # the estimate follows the result's bits (m H(k/m)), not m: N(10^11, 5) has 166 bits
    from math import comb
    n = 10**11
    assert catalan.narayana_number(n, 5) == comb(n, 5) * comb(n, 4) // n
    assert catalan.ballot_number(n, 3) == (n - 2) * comb(n + 3, 3) // (n + 1)


def test_the_limit_is_configurable(restore_limit):
    catalan.set_memory_limit(150_000)  # size 10: 5,024 bytes and the tables' 128 KiB
    with pytest.raises(TooLarge, match="size 100 "):
        catalan.unrank("dyck_path", 100, 0)
    assert len(str(catalan.unrank("dyck_path", 10, 0))) == 20
    catalan.set_memory_limit(None)
    assert catalan.get_memory_limit() == 2 * 1024**3
    assert issubclass(catalan.ArrayTooLarge, TooLarge)


def test_ranks_beyond_sys_maxsize():
    assert catalan.count("dyck_path", 36) > sys.maxsize
    words = [str(p) for p in catalan.iterate("dyck_path", 36, start=1, stop=3)]
    assert words == [str(catalan.unrank("dyck_path", 36, r)) for r in (1, 2)]
    start = 2**70
    words = [str(p) for p in catalan.iterate("dyck_path", 40, start=start, stop=start + 2)]
    assert words == [str(catalan.unrank("dyck_path", 40, r)) for r in (start, start + 1)]
    first = next(catalan.iterate("dyck_path", 40, start=1, stop=2**65))
    assert first == catalan.unrank("dyck_path", 40, 1)
    assert len(list(catalan.iterate("dyck_path", 40, start=-3))) == 3


def test_cli_limit_beyond_sys_maxsize(capsys):
    huge = str(2**70)
    assert main(["list", "dyck_path", "36", "--limit", "2"]) == 0
    assert main(["list", "dyck_path", "4", "--order", "gray", "--limit", huge]) == 0
    assert len(capsys.readouterr().out.split()) == 2 + 14


@pytest.mark.parametrize("argv", [
    ["count", "dyck_path", "1000000000000"],
    ["sample", "dyck_path", "3", "--count", "100000000000"],
    ["list", "triangulation", "99999999999999999999"],
    ["unrank", "dyck_path", "1000000000", "0"],
    ["rank", "lukasiewicz_word", BIG],
])
def test_cli_refusals_are_one_line_and_exit_2(argv, capsys):
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert len(captured.err.strip().splitlines()) == 1
    assert "Traceback" not in captured.err


def test_cli_memory_error_is_one_line(monkeypatch, capsys):
    def boom(*_args, **_kwargs):
        raise MemoryError

    monkeypatch.setattr(catalan, "count", boom)
    assert main(["count", "dyck_path", "5"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("catalan count: error: out of memory") and len(err.splitlines()) == 1


def test_cli_process_exits_2_without_traceback():
    proc = subprocess.run([sys.executable, "-m", "catalan.cli", "count", "dyck_path", "10" * 7],
                          capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and proc.stderr.count("\n") == 1
