"""The demo: catalan tour, study, report and success table; a rerun reuses the stored cells."""

import functools

import catalan.tour
import planning.study
from planning.demo import DEMO_CONFIG, main


def test_demo_writes_everything_and_reuses_cells(tmp_path, capsys, monkeypatch):
    assert DEMO_CONFIG == {"runs": 5, "budget": 500, "seed": 2026}
    small = functools.partial(planning.study.Study, maps=["map07", "map12"],
                              methods=["sade", "pso"])
    monkeypatch.setattr(planning.study, "Study", small)
    monkeypatch.setitem(DEMO_CONFIG, "budget", 40)
    assert main(["--output", str(tmp_path), "--workers", "1"]) == 0
    out = capsys.readouterr().out
    assert "| method | 07 | 12 | mean |" in out and "20 cells, 800 path evaluations" in out
    assert (tmp_path / "catalan" / "families.png").exists()
    report = (tmp_path / "study" / "report.md").read_text()
    assert "figures/convergence_lower.png" in report
    assert len(list((tmp_path / "study" / "figures").glob("*.png"))) == 8

    # The rerun: the tour and the report were drawn above; here they only record their calls
    # (the point is the reuse of the stored cells); drawing them again cost 4 s of CPU.
    calls = []
    monkeypatch.setattr(catalan.tour, "main", lambda argv: calls.append(("tour", argv)))

    def report_of(result, **options):
        calls.append(("report", len(result.cells), options))
        return tmp_path / "study" / "report.md"

    monkeypatch.setattr(planning.study, "write_report", report_of)
    assert main(["--output", str(tmp_path), "--workers", "1"]) == 0
    out = capsys.readouterr().out
    assert "20 cells, 800 path evaluations" in out and "(20 stored cells reused)" in out
    assert "| method | 07 | 12 | mean |" in out
    assert calls == [("tour", ["--output", str(tmp_path / "catalan")]),
                     ("report", 20, {"workers": 1})]
