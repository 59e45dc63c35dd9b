"""The study store: format, resume after truncation and after a real SIGKILL, refusals."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import planning.study.study as study_module
from planning.errors import StoreWarning
from planning.study import ConfigMismatch, StoreError, Study, StudyError, load_study, store

TINY = {"maps": ["map11", "map03"], "methods": ["sade", "pso"], "runs": 2, "budget": 60}


def test_folder_format_and_round_trip(tmp_path):
    result = Study(**TINY).run(tmp_path)
    doc = json.loads((tmp_path / "manifest.json").read_text())
    assert doc["format"] == "catalan-plan-study" and doc["format_version"] == 2
    assert doc["config"] == json.loads(json.dumps(dict(result.config)))
    assert sorted(p.name for p in (tmp_path / "maps").iterdir()) == ["map03.txt", "map11.txt"]
    lines = (tmp_path / "cells.jsonl").read_text().splitlines()
    assert len(lines) == 8
    assert all(set(json.loads(x)) == {*store.CELL_KEYS, "checksum"} for x in lines)
    loaded = load_study(tmp_path)
    assert loaded.records() == result.records()
    assert loaded.maps == result.maps
    assert not list(tmp_path.glob(".*tmp"))  # no temporary files left


def test_resume_recomputes_only_missing_cells(tmp_path, monkeypatch):
    reference = Study(**TINY).run().records()
    Study(**TINY).run(tmp_path)
    path = tmp_path / "cells.jsonl"
    data = path.read_bytes()
    lines = data.splitlines(keepends=True)
    # drop the last record and cut the one before in the middle (a kill mid-write)
    cut = lines[-2][: len(lines[-2]) // 2]
    path.write_bytes(b"".join(lines[:-2]) + cut)
    assert len(store.read_cells(tmp_path)) == len(lines) - 2
    calls = []
    original = study_module.run_task
    monkeypatch.setattr(study_module, "run_task",
                        lambda grid, config, methods: calls.append(methods) or original(
                            grid, config, methods))
    result = Study(**TINY).run(tmp_path, resume=True)
    assert sorted(result.records(), key=str) == sorted(reference, key=str)
    assert result.records() == reference
    # only the pair (map03, pso) has missing runs (tasks carry the optimizer classes)
    assert [[cls.name for cls in methods] for methods in calls] == [["pso"]]
    assert [json.loads(x) for x in path.read_text().splitlines()]  # the cut line is gone
    assert len(path.read_text().splitlines()) == 8
    calls.clear()
    Study(**TINY).run(tmp_path, resume=True)  # complete: nothing to do
    assert calls == []


def test_refusals(tmp_path, monkeypatch):
    Study(**TINY).run(tmp_path)
    with pytest.raises(StudyError, match="already holds a study; pass resume=True"):
        Study(**TINY).run(tmp_path)
    with pytest.raises(ConfigMismatch, match=r"differing keys: budget \(stored 60, requested 70\)"):
        Study(**{**TINY, "budget": 70}).run(tmp_path, resume=True)
    with pytest.raises(ConfigMismatch, match="maps"):
        Study(**{**TINY, "maps": ["map11", "map04"]}).run(tmp_path, resume=True)
    monkeypatch.setattr(study_module, "__version__", "0.0.0-other")
    with pytest.raises(ConfigMismatch, match="package_version"):
        Study(**TINY).run(tmp_path, resume=True)
    monkeypatch.undo()
    lines = (tmp_path / "cells.jsonl").read_text().splitlines(keepends=True)
    (tmp_path / "cells.jsonl").write_text("".join([lines[0], "{not json}\n", *lines[1:]]))
    with pytest.raises(StoreError, match="line 2: not valid JSON"):
        load_study(tmp_path)
    with pytest.warns(StoreWarning, match="line 2: not valid JSON"):
        Study(**TINY).run(tmp_path, resume=True)  # set aside, nothing to recompute
    assert (tmp_path / "cells.jsonl").read_text() == "".join(lines)
    assert json.loads((tmp_path / "cells.rejected.jsonl").read_text())["text"] == "{not json}"
    orphan = tmp_path / "orphan"
    orphan.mkdir()
    (orphan / "cells.jsonl").write_text("")
    with pytest.raises(StoreError, match=r"no manifest\.json"):
        Study(**TINY).run(orphan)
    with pytest.raises(StoreError, match="holds no study"):
        load_study(tmp_path / "nothing")
    partial = tmp_path / "partial"
    Study(**TINY).run(partial)
    text = (partial / "cells.jsonl").read_text().splitlines(keepends=True)
    (partial / "cells.jsonl").write_text("".join(text[:5]))
    with pytest.raises(StoreError, match="3 of 8 cells are missing"):
        load_study(partial)
    assert len(load_study(partial, complete=False).cells) == 5


CHILD = textwrap.dedent("""
    import sys, time
    import planning.study.store as store
    from planning.study import Study
    real = store.append_cells
    def slow(folder, records):
        real(folder, records)
        time.sleep(0.15)
    store.append_cells = slow
    if __name__ == "__main__":
        Study(maps=["map11", "map03", "map12"], methods=["sade", "pso", "derand"], runs=2,
              budget=60).run(sys.argv[1], methods_per_task=1)
""")


@pytest.mark.xdist_group("processes")  # the kill tests, one after the other (make test)
def test_sigkill_mid_run_then_resume_matches_uninterrupted(tmp_path):
    config = {"maps": ["map11", "map03", "map12"], "methods": ["sade", "pso", "derand"],
              "runs": 2, "budget": 60}
    folder = tmp_path / "killed"
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    child = subprocess.Popen([sys.executable, str(script), str(folder)])
    cells = folder / "cells.jsonl"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if cells.exists() and len(cells.read_bytes().splitlines()) >= 4:
            break
        time.sleep(0.02)
    os.kill(child.pid, signal.SIGKILL)
    child.wait()
    done = len(store.read_cells(folder))
    assert 4 <= done < 18, "the kill must land mid-run"
    resumed = Study(**config).run(folder, resume=True)
    uninterrupted = Study(**config).run(tmp_path / "whole")
    assert resumed.records() == uninterrupted.records()
    assert load_study(folder).records() == uninterrupted.records()
