"""Progress on a fake clock: the line interval, work in stages, and ``catalan list``/``sample``.

Every test drives :mod:`catalan.progress` with a clock of its own (``clock=`` or the module's
``_clock``), so the lines' timings are exact; stderr is not a terminal under pytest, so the
commands write plain lines (issue 21, item 7).
"""

import io
import json
import re
import sys
import time

import pytest

import catalan
import catalan.progress as progress_module
from catalan.cli import main
from catalan.progress import LineProgress, Stages, active_stages, advance, stage


class FakeClock:
    """A clock that moves only when told (``tick``: seconds added on every reading)."""

    def __init__(self, tick: float = 0.0) -> None:
        self.now = 0.0
        self.tick = tick

    def __call__(self) -> float:
        value = self.now
        self.now += self.tick
        return value


def test_a_line_only_once_the_interval_has_passed():
    clock, out = FakeClock(), io.StringIO()
    bar = LineProgress(100, "list", "objects", file=out, interval=5.0, clock=clock)
    for t in range(5):
        clock.now = float(t)
        bar.update(4)
    assert out.getvalue() == ""  # 20 done in 4 s: no line yet
    clock.now = 5.0
    bar.update(5)
    clock.now = 6.0
    bar.update(25)  # within 5 s of the last line: none
    clock.now = 100.0
    bar.close()  # 100 s: in minutes
    assert out.getvalue().splitlines() == [
        "list: 25/100 objects (25%), 5 s elapsed, about 15 s left",
        "list: done, 50/100 objects in 2 min"]


def test_stages_name_the_stage_its_count_and_the_time_left_in_it():
    clock, out = FakeClock(), io.StringIO()
    with Stages("solve map05", file=out, interval=5.0, clock=clock) as work:
        assert active_stages() is work
        stage("load")
        clock.now = 6.0
        stage("search", total=100, unit="evaluations")  # the first line waits for a step
        clock.now = 8.0
        advance(25)
        clock.now = 9.0
        advance(25)  # 1 s after the last line: none
        clock.now = 14.0
        advance(50)
        stage("exact optimum")  # once a line was written, each new stage says so
        clock.now = 15.0
    assert active_stages() is None
    assert out.getvalue().splitlines() == [
        "solve map05: search, 25/100 evaluations (25%), 8 s elapsed, about 6 s left in this stage",
        "solve map05: search, 100/100 evaluations (100%), 14 s elapsed",
        "solve map05: exact optimum, 14 s elapsed",
        "solve map05: done in 15 s"]


def test_quick_stages_write_nothing_and_calls_outside_do_nothing():
    clock, out = FakeClock(), io.StringIO()
    with Stages("solve", file=out, interval=5.0, clock=clock):
        stage("load")
        stage("search", total=10, unit="evaluations")
        clock.now = 4.0
        advance(10)
    assert out.getvalue() == ""
    stage("search", total=3)  # no active Stages: nothing happens
    advance(3)
    with Stages("solve", enabled=False, file=out, interval=0.0) as work:
        assert active_stages() is work  # an inner plan() reports here: nowhere
        stage("load")
        advance()
    assert out.getvalue() == ""


def test_the_timer_writes_a_line_while_a_stage_counts_nothing():
    clock, out = FakeClock(), io.StringIO()
    with Stages("solve map05", file=out, interval=0.01, clock=clock):
        stage("backbone")
        clock.now = 61.0  # a long search with no steps to count
        deadline = time.monotonic() + 30
        while not out.getvalue() and time.monotonic() < deadline:
            time.sleep(0.01)
        clock.now = 62.0
    lines = out.getvalue().splitlines()
    assert lines[0] == "solve map05: backbone, 61 s elapsed"
    assert lines[-1] == "solve map05: done in 62 s"


def test_an_error_ends_the_stages_without_a_done_line():
    out = io.StringIO()
    with pytest.raises(KeyError), Stages("solve", file=out, interval=0.0):
        stage("load")
        raise KeyError(out)
    assert out.getvalue().splitlines() == ["solve: load, 0 s elapsed"]
    assert active_stages() is None


def test_on_a_terminal_a_bar_once_the_work_runs_a_second(capsys, monkeypatch):
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    clock = FakeClock()
    with Stages("solve map05", clock=clock):
        stage("load")
        assert capsys.readouterr().err == ""  # within BAR_DELAY: no bar yet
        clock.now = 2.0
        stage("search", total=4, unit="evaluations")
        clock.now = 3.0
        advance(4)
    err = capsys.readouterr().err
    assert "solve map05: search" in err and "4/4" in err and "\r" in err
    with Stages("catalan count", clock=FakeClock()):
        stage("counting")  # quick work: nothing drawn
    assert capsys.readouterr().err == ""
    with Stages("asked for", enabled=True, clock=FakeClock()):
        stage("counting")  # enabled=True: the bar at once
    assert "asked for: counting" in capsys.readouterr().err


@pytest.fixture
def ticking(monkeypatch):
    """The default 5 s interval on a clock that moves 5 s per reading: a line per update."""
    monkeypatch.delenv("CATALAN_PROGRESS_INTERVAL", raising=False)
    monkeypatch.setattr(progress_module, "_clock", FakeClock(tick=5.0))


LIST_LINE = r"{desc}: [\d,]+/{total} objects \(\d+%\), \d+ s elapsed, about \d+ s left"


def _progress_lines(err, desc, total):
    lines = [line for line in err.splitlines() if line.startswith(f"{desc}: ")]
    assert len(lines) >= 2, err
    for line in lines[:-1]:
        assert re.fullmatch(LIST_LINE.format(desc=desc, total=total), line), line
    assert re.fullmatch(rf"{desc}: done, {total}/{total} objects in \d+ s", lines[-1])
    return lines


def test_list_reports_the_objects_written(ticking, capsys):
    assert main(["list", "binary_tree", "9"]) == 0
    captured = capsys.readouterr()
    assert captured.out.splitlines() == [str(t) for t in catalan.iterate("binary_tree", 9)]
    lines = _progress_lines(captured.err, "list binary_tree 9", "4,862")
    assert lines[0].startswith("list binary_tree 9: 4,096/4,862")  # counted in blocks of 4096
    assert main(["list", "dyck_path", "8", "--limit", "5000", "--json"]) == 0
    captured = capsys.readouterr()  # the limit is above the count (1430): the count is the total
    assert len(json.loads(captured.out)["objects"]) == 1430
    assert captured.err.splitlines() == ["list dyck_path 8: 1,430/1,430 objects (100%), 5 s "
                                         "elapsed, about 0 s left",
                                         "list dyck_path 8: done, 1,430/1,430 objects in 10 s"]


def test_sample_reports_and_draws_the_same_objects(ticking, capsys):
    assert main(["sample", "dyck_path", "6", "--count", "9000", "--seed", "3"]) == 0
    captured = capsys.readouterr()
    expected = [str(p) for p in catalan.sample("dyck_path", 6, rng=3, size=9000)]
    assert captured.out.splitlines() == expected
    _progress_lines(captured.err, "sample dyck_path 6", "9,000")
    assert main(["sample", "binary_tree", "3", "--count", "4", "--seed", "1", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)  # the same document as before it streamed
    assert doc == {"family": "binary_tree", "n": 3, "seed": 1,
                   "objects": [str(t) for t in catalan.sample("binary_tree", 3, rng=1, size=4)]}


def test_output_to_a_terminal_shows_no_progress(ticking, capsys, monkeypatch):
    monkeypatch.setattr(sys.stdout, "isatty", lambda: True)  # the lines are the progress
    assert main(["list", "binary_tree", "9"]) == 0
    assert main(["sample", "dyck_path", "6", "--count", "9000"]) == 0
    assert capsys.readouterr().err == ""


def test_iter_sample_is_sample_one_at_a_time():
    from catalan.samplers.uniform import iter_sample

    for n in (5, 1200):  # batched words, and large words drawn one by one
        assert list(iter_sample("dyck_path", n, rng=4, size=3)) == catalan.sample(
            "dyck_path", n, rng=4, size=3)
    with pytest.raises(catalan.InvalidArgument, match="size="):
        iter_sample("dyck_path", 3, rng=1, size=None)
    with pytest.raises(catalan.UnknownFamily):
        iter_sample("nope", 3, size=2)  # checked at the call, before the first object


def test_piped_to_a_program_on_a_terminal_no_bar_to_a_file_a_bar(ticking, capsys, monkeypatch,
                                                                  tmp_path):
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)  # a terminal: a pager may own it
    monkeypatch.setattr(progress_module, "BAR_DELAY", 0)  # the bar at once, however quick
    assert main(["list", "binary_tree", "9"]) == 0  # stdout a pipe (here a buffer): no bar
    assert capsys.readouterr().err == ""
    with (tmp_path / "trees.txt").open("w") as handle:
        monkeypatch.setattr(sys, "stdout", handle)  # ``catalan list ... > trees.txt``
        assert main(["list", "binary_tree", "9"]) == 0
    assert len((tmp_path / "trees.txt").read_text().splitlines()) == 4862
    err = capsys.readouterr().err
    assert "list binary_tree 9" in err and "4862/4862" in err and "\r" in err  # tqdm's bar


def test_a_long_single_computation_says_it_still_runs(monkeypatch, capsys):
    """``catalan rank`` (and count, unrank, convert, draw): one stage, a line past the interval."""
    clock = FakeClock()
    monkeypatch.setattr(progress_module, "_clock", clock)
    monkeypatch.setenv("CATALAN_PROGRESS_INTERVAL", "0.01")
    real_rank = catalan.rank

    seen = []

    def slow_rank(obj):
        clock.now = 61.0  # a minute of ranking, seen by the timer thread
        deadline = time.monotonic() + 30
        while not seen and time.monotonic() < deadline:
            time.sleep(0.01)
            seen.extend(capsys.readouterr().err.splitlines())
        clock.now = 62.0
        return real_rank(obj)

    monkeypatch.setattr(catalan, "rank", slow_rank)
    assert main(["rank", "dyck_path", "1100"]) == 0
    captured = capsys.readouterr()
    assert seen == ["catalan rank: ranking, 61 s elapsed"]
    # the timer thread may say once more that it still runs (at 62 s) before the rank returns
    *still, done = captured.err.splitlines()
    assert captured.out == "1\n" and done == "catalan rank: done in 62 s"
    assert set(still) <= {"catalan rank: ranking, 62 s elapsed"}
    monkeypatch.setattr(catalan, "rank", real_rank)
    assert main(["count", "dyck_path", "5"]) == 0  # quick: nothing said
    assert capsys.readouterr().err == ""


def test_a_quick_bar_is_not_drawn(capsys, monkeypatch):
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    bar = progress_module.progress(10, "list", "objects")  # a tqdm bar, after BAR_DELAY
    bar.update(10)
    bar.close()
    assert capsys.readouterr().err == ""
