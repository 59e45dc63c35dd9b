"""Progress on stderr: a bar on a terminal, otherwise a line every few seconds (issue 21)."""

import io
import re
import subprocess
import sys

from planning.study.progress import LineProgress, progress


def test_lines_say_done_total_and_time_left():
    out = io.StringIO()
    bar = LineProgress(400, "study", "cells", file=out, interval=0.0)
    for _ in range(4):
        bar.update(100)
    bar.close()
    lines = out.getvalue().splitlines()
    assert len(lines) == 5
    assert re.fullmatch(r"study: 100/400 cells \(25%\), \d+ s elapsed, about \d+ s left", lines[0])
    assert lines[-1].startswith("study: done, 400/400 cells in ")


def test_quiet_when_quick_and_silent_when_asked():
    out = io.StringIO()
    bar = LineProgress(10, "study", "cells", file=out)  # 5 s interval: nothing yet
    bar.update(10)
    bar.close()
    assert out.getvalue() == ""
    assert not isinstance(progress(3, "x", "cells", False), LineProgress)
    # under pytest stderr is not a terminal: lines, not a bar
    assert isinstance(progress(3, "x", "cells"), LineProgress)


def test_a_redirected_study_reports_progress(tmp_path):
    code = ("import planning.study.progress as p; p.LINE_INTERVAL = 0.0\n"
            "from planning import Study\n"
            "Study(maps=['map03', 'map01'], methods=['pso'], runs=2, budget=20).run()\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=600, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert lines and all(line.startswith("study: ") for line in lines)
    assert "/4 cells" in lines[0] and lines[-1].startswith("study: done, 4/4 cells")
