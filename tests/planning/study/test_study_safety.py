"""The study store against races, tampering and killed runs (issue 15, items 4 and 5)."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from planning.cli import main as cli_main
from planning.errors import StoreError, StoreLocked, StoreWarning
from planning.study import Study, load_study, store
from planning.study.lock import folder_lock
from planning.study.records import check_record

TINY = {"maps": ["map03"], "methods": ["pso", "derand"], "runs": 2, "budget": 20}
CLI = [sys.executable, "-m", "planning.cli"]
#: The kill and race tests run one after the other in one pytest-xdist worker (make test).
PROCESSES = pytest.mark.xdist_group("processes")


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    """A finished tiny study: its folder and its records."""
    folder = tmp_path_factory.mktemp("stored") / "study"
    result = Study(**TINY).run(folder)
    return folder, result.records()


def _copy(folder: Path, target: Path) -> Path:
    target.mkdir()
    for path in folder.rglob("*"):
        if path.is_file():
            dest = target / path.relative_to(folder)
            dest.parent.mkdir(parents=True, exist_ok=True)
            dest.write_bytes(path.read_bytes())
    return target


def _edit_line(folder: Path, index: int, change, *, rechecksum: bool = False) -> None:
    path = folder / store.CELLS
    lines = path.read_text().splitlines()
    record = json.loads(lines[index])
    change(record)
    if rechecksum:
        record["checksum"] = store.cell_checksum(record)
    lines[index] = json.dumps(record, separators=(",", ":"))
    path.write_text("\n".join(lines) + "\n")


# -- the lock ----------------------------------------------------------------------------------
def test_a_second_writer_is_refused_while_the_first_holds_the_folder(tmp_path):
    folder = tmp_path / "study"
    folder.mkdir()
    with folder_lock(folder), pytest.raises(StoreLocked, match="in use by another study run"):
        Study(**TINY).run(folder)
    assert not (folder / store.MANIFEST).exists()  # refused before anything was written
    Study(**TINY).run(folder)  # the lock is released
    assert len(load_study(folder).cells) == 4


@PROCESSES
def test_two_studies_started_at_once_into_one_folder(tmp_path):
    folder = tmp_path / "race"
    common = ["study", "--maps", "map03", "map11", "--methods", "pso", "sade", "--runs", "3",
              "--no-report", "-o", str(folder)]
    procs = [subprocess.Popen([*CLI, *common, "--budget", str(budget)], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for budget in (20, 30)]
    outcomes = [(p.wait(timeout=300), p.stderr.read()) for p in procs]
    for p in procs:
        p.stdout.close()
        p.stderr.close()
    codes = sorted(code for code, _ in outcomes)
    assert codes == [0, 2], outcomes
    refused = next(err for code, err in outcomes if code == 2)
    assert len(refused.strip().splitlines()) == 1 and "Traceback" not in refused
    assert "in use by another study run" in refused or "already holds a study" in refused
    result = load_study(folder)  # consistent: every cell of the winner's budget
    budget = result.config["budget"]
    assert len(result.cells) == 12 and {c.nfev for c in result.cells} == {budget}


# -- checksums and validation ------------------------------------------------------------------
@pytest.mark.parametrize(("change", "rechecksum", "reason"), [
    (lambda r: r.update(alpha=r["alpha"] + 1), False, "checksum mismatch"),
    (lambda r: r.update(alpha=float("nan")), False, "checksum mismatch"),
    (lambda r: r.update(nfev=7), False, "checksum mismatch"),
    (lambda r: r.update(nfev=7), True, "nfev is 7; the budget is 20"),
    (lambda r: r.update(history=5), True, "history is 5"),
    (lambda r: r.update(seed=None), True, "seed None is not the seed of cell"),
    (lambda r: r.update(feasible="false"), True, "feasible is 'false'"),
    (lambda r: r.update(alpha=float("nan")), True, "alpha is nan"),
    (lambda r: r.update(run=5), True, "run 5 is not a run of this study"),
    (lambda r: r.update(method="sade"), True, "method 'sade' is not a method"),
    (lambda r: r["seed"].update(entropy=1), True, "is not the seed of cell"),
    (lambda r: r.pop("checksum"), False, "no checksum"),
], ids=["alpha+1", "alpha-nan", "nfev", "nfev-rechecksummed", "history", "seed-null",
        "feasible-str", "alpha-nan-rechecksummed", "foreign-run", "foreign-method",
        "foreign-seed", "no-checksum"])
def test_a_damaged_cell_is_named_by_line_and_never_used(stored, tmp_path, capsys, change,
                                                        rechecksum, reason):
    source, records = stored
    folder = _copy(source, tmp_path / "copy")
    _edit_line(folder, 2, change, rechecksum=rechecksum)
    with pytest.raises(StoreError, match=r"line 3: .*" + reason.replace("(", r"\(")):
        load_study(folder)
    assert cli_main(["report", str(folder)]) == 2  # in process; a real process: the next test
    err = capsys.readouterr().err
    assert "line 3" in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    with pytest.warns(StoreWarning, match="line 3: "):
        resumed = Study(**TINY).run(folder, resume=True)
    assert resumed.records() == records  # the cell was computed again, bit for bit
    assert load_study(folder).records() == records
    rejected = [json.loads(x) for x in (folder / "cells.rejected.jsonl").read_text().splitlines()]
    assert [r["line"] for r in rejected] == [3]


def test_the_report_command_names_a_damaged_line_in_one_line_of_stderr(stored, tmp_path):
    source, _ = stored
    folder = _copy(source, tmp_path / "copy")
    _edit_line(folder, 2, lambda r: r.update(nfev=7))
    proc = subprocess.run([*CLI, "report", str(folder)], capture_output=True, text=True,
                          timeout=120, check=False)
    assert proc.returncode == 2 and "line 3: checksum mismatch" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr


def test_a_second_different_record_of_a_cell_is_refused(stored, tmp_path):
    source, _ = stored
    folder = _copy(source, tmp_path / "copy")
    lines = (folder / store.CELLS).read_text().splitlines()
    record = json.loads(lines[0])
    record["value"] += 1
    record["history"][-1][1] = record["value"]
    record["checksum"] = store.cell_checksum(record)
    (folder / store.CELLS).write_text("\n".join([*lines, json.dumps(record)]) + "\n")
    with pytest.raises(StoreError, match="line 5: a second, different record"):
        load_study(folder)
    (folder / store.CELLS).write_text("\n".join([*lines, lines[1]]) + "\n")  # an identical copy
    assert len(load_study(folder).cells) == 4


def test_an_old_store_without_checksums_is_read_with_a_warning(stored, tmp_path):
    source, records = stored
    folder = _copy(source, tmp_path / "old")
    doc = json.loads((folder / store.MANIFEST).read_text())
    doc["format_version"] = 1
    (folder / store.MANIFEST).write_text(json.dumps(doc))
    lines = [json.loads(x) for x in (folder / store.CELLS).read_text().splitlines()]
    for r in lines:
        del r["checksum"]
    (folder / store.CELLS).write_text("".join(json.dumps(r) + "\n" for r in lines))
    with pytest.warns(StoreWarning, match="format version 1"):
        assert load_study(folder).records() == records
    with pytest.raises(StoreError, match="does not resume it"):
        Study(**TINY).run(folder, resume=True)
    lines[1]["nfev"] = 7  # still validated without checksums
    (folder / store.CELLS).write_text("".join(json.dumps(r) + "\n" for r in lines))
    with pytest.warns(StoreWarning), pytest.raises(StoreError, match="line 2: nfev is 7"):
        load_study(folder)


def test_check_record_accepts_every_fresh_record(stored):
    folder, records = stored
    config = json.loads((folder / store.MANIFEST).read_text())["config"]
    assert all(check_record(r, config) is None for r in records)


# -- workers die with their parent -------------------------------------------------------------
def _children() -> dict[int, set[int]]:
    tree: dict[int, set[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            tree.setdefault(int(fields[1]), set()).add(int(entry.name))
    return tree


def _descendants(pid: int) -> set[int]:
    tree, out, todo = _children(), set(), [pid]
    while todo:
        for child in tree.get(todo.pop(), ()):
            if child not in out:
                out.add(child)
                todo.append(child)
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"  # a zombie has ended; only its exit status is left


@PROCESSES
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc (Linux)")
def test_killing_a_two_worker_study_leaves_no_process_behind(tmp_path):
    folder = tmp_path / "killed"
    proc = subprocess.Popen([*CLI, "study", "--workers", "2", "--maps", "map01", "map02",
                             "map03", "--methods", "sade", "pso", "--runs", "20", "--budget",
                             "3000", "--no-report", "-o", str(folder)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        workers: set[int] = set()
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            workers = {p for p in _descendants(proc.pid) if _alive(p)}
            if len(workers) >= 2 and (folder / store.MANIFEST).exists():
                break
            time.sleep(0.05)
        assert len(workers) >= 2 and proc.poll() is None, "the pool never started"
        time.sleep(0.5)  # let the workers take tasks
        workers |= _descendants(proc.pid)
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and any(_alive(p) for p in workers):
        time.sleep(0.05)
    left = [p for p in workers if _alive(p)]
    for pid in left:  # do not leave them to the rest of the suite
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes outlived the killed study: {left}"


def _wait_for_workers(proc: subprocess.Popen, ready: callable, count: int = 2) -> set[int]:
    """The live descendants of ``proc`` once there are ``count`` of them and ``ready()`` holds."""
    workers: set[int] = set()
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        workers = {p for p in _descendants(proc.pid) if _alive(p)}
        if len(workers) >= count and ready():
            return workers
        time.sleep(0.02)
    return workers


@PROCESSES
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc (Linux)")
def test_killing_the_report_leaves_no_drawing_worker_behind(stored, tmp_path):
    """Issue 23, item 6: the report's forked drawing pool dies with its parent (kill -9)."""
    folder = _copy(stored[0], tmp_path / "report")
    proc = subprocess.Popen([*CLI, "report", str(folder), "--workers", "2", "--svg"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        workers = _wait_for_workers(proc, lambda: True)
        assert len(workers) >= 2 and proc.poll() is None, "the drawing pool never started"
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and any(_alive(p) for p in workers):
        time.sleep(0.05)
    left = [p for p in workers if _alive(p)]
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert not left, f"drawing workers outlived the killed report: {left}"


@PROCESSES
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc (Linux)")
def test_a_killed_worker_ends_the_study_in_one_line_with_the_interrupted_code(tmp_path):
    """Issue 23, item 5: kill -9 of one worker gives one line and exit 3, never a traceback."""
    from planning.cli import EXIT_INTERRUPTED

    folder = tmp_path / "one-killed"
    proc = subprocess.Popen([*CLI, "study", "--workers", "2", "--maps", "map01", "map02",
                             "map03", "--methods", "sade", "pso", "--runs", "20", "--budget",
                             "3000", "--no-report", "-o", str(folder)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        workers = _wait_for_workers(proc, lambda: (folder / store.MANIFEST).exists(), count=3)
        spawned = [p for p in workers
                   if "spawn_main" in Path(f"/proc/{p}/cmdline").read_text(errors="replace")]
        assert spawned and proc.poll() is None, "the pool never started"
        time.sleep(0.5)
        os.kill(spawned[0], signal.SIGKILL)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == EXIT_INTERRUPTED, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "worker process died" in lines[0] and "Traceback" not in err
    assert "--resume" in lines[0]
