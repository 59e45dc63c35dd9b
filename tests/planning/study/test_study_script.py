"""The docs' study example run as a plain script (issue 21): with two spawned workers it needs
the ``if __name__ == "__main__":`` guard; without it a one-line error says so before any worker
starts and before the folder is touched, and with it the study runs."""

import os
import subprocess
import sys
import textwrap

import pytest

from planning.study.executors import unguarded_main_line

BODY = """\
from planning import Study

study = Study(maps=["map03"], methods=["pso"], runs=2, budget=20)
{indent}result = study.run({folder!r}, workers=2, progress=False)
{indent}print("cells", len(result.cells))
"""


def _run(tmp_path, guarded):
    folder = str(tmp_path / "paper-study")
    body = BODY.format(folder=folder, indent="    " if guarded else "")
    if guarded:
        head, _, tail = body.partition("study = ")
        body = head + 'if __name__ == "__main__":\n    study = ' + tail
    script = tmp_path / "study_script.py"
    script.write_text(body)
    env = {**os.environ, "MPLBACKEND": "Agg"}
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                          env=env, timeout=600, cwd=tmp_path)
    return proc, tmp_path / "paper-study"


def test_unguarded_script_gets_one_clear_line(tmp_path):
    proc, folder = _run(tmp_path, guarded=False)
    assert proc.returncode != 0
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("planning.errors.StudyError: the study starts worker processes with "
                           "'spawn', which re-run study_script.py; put the call at line 4 under "
                           "'if __name__ == \"__main__\":'"), proc.stderr
    assert "BrokenProcessPool" not in proc.stderr and "StoreLocked" not in proc.stderr
    assert not folder.exists()  # refused before anything was written


@pytest.mark.slow
def test_guarded_script_runs(tmp_path):
    proc, folder = _run(tmp_path, guarded=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "cells 2" and (folder / "manifest.json").exists()


def test_detection_reads_the_guard(tmp_path):
    code = textwrap.dedent("""\
        import sys
        from planning.study.executors import unguarded_main_line
        print(unguarded_main_line())
        if __name__ == "__main__":
            print(unguarded_main_line())
        def f():
            return unguarded_main_line()
        print(f())
        """)
    script = tmp_path / "probe.py"
    script.write_text(code)
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=300).stdout.splitlines()
    assert out == [f"('{script}', 3)", "None", f"('{script}', 8)"]
    assert unguarded_main_line() is None  # under pytest
