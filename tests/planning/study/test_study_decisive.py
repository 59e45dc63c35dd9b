"""Paired runs, the reliability of returned parameters, the decisive tables, the fair ceiling."""

from __future__ import annotations

import numpy as np
import pytest

from planning import PathObjective, benchmark_maps, minimize
from planning.errors import StudyError
from planning.study import Study, load_study
from planning.study.ceiling import fair_ceiling
from planning.study.decisive import compare_to_control, decisive_rows, learning_verdict
from planning.study.inference import a12, unpaired_test
from planning.study.seeding import cell_seed, paired_objective_seed, reliability_seed

MAPS = benchmark_maps()


@pytest.mark.parametrize("encoding", ["paper", "reachable", "knots"])
def test_reliability_is_reproducible_from_the_cell_seed(encoding, tmp_path):
    study = Study(maps=["map12"], methods=["pso", "random", "uniform"], runs=2, budget=60,
                  encoding=encoding, reliability=300)
    result = study.run(tmp_path / "s")
    for cell in result.cells:
        rel = cell.record["reliability"]
        assert rel["draws"] == 300 and 0.0 <= rel["feasible_share"] <= 1.0
        if cell.method == "uniform":
            assert rel["feasible_share"] == 1.0
            continue
        x = np.asarray(cell.record.get("params", [cell.alpha]), dtype=float)
        f = PathObjective(study.maps["map12"], encoding=encoding,
                          rng=reliability_seed(cell_seed(2026, "map12", cell.method, cell.run)))
        scores = f(np.repeat(x[None, :], 300, axis=0)) if x.size > 1 else \
            f(np.full(300, x[0]))
        free = scores[scores < f.penalty]
        assert rel["feasible_share"] == free.size / 300
        assert rel["median_length"] == (float(np.median(free)) if free.size else None)
    assert load_study(tmp_path / "s").records() == result.records()
    default = Study(maps=["map12"], methods=["pso"], runs=2, budget=60, encoding=encoding).run()
    assert all("reliability" not in c.record for c in default.cells)  # off by default


def test_reachable_parameters_are_always_reliable():
    result = Study(maps=["map11", "map19"], methods=["derand", "random"], runs=2, budget=80,
                   encoding="reachable", reliability=500).run()
    assert all(c.record["reliability"]["feasible_share"] == 1.0 for c in result.cells)


def test_paired_runs_share_the_objective_seed():
    grid = MAPS["map03"]
    study = Study(maps=["map03"], methods=["random", "derand"], runs=2, budget=50, paired=True)
    result = study.run()
    assert result.config["paired"] is True
    for cell in result.cells:
        f = PathObjective(grid, rng=paired_objective_seed(2026, "map03", cell.run))
        res = minimize(f, [(0.0, 10.0)], method=cell.method, budget=50, popsize=10,
                       rng=cell_seed(2026, "map03", cell.method, cell.run), vectorized=True,
                       preset="paper")
        assert res.fun == cell.value
    with pytest.raises(StudyError, match="paired must be True or False"):
        Study(maps=["map03"], methods=["pso"], paired="yes")
    with pytest.raises(StudyError, match="reliability"):
        Study(maps=["map03"], methods=["pso"], reliability=-1)


def test_compare_to_control_uses_the_tests_and_effect_sizes():
    result = Study(maps=["map03", "map12"], methods=["pso", "sade", "random"], runs=6,
                   budget=100).run()
    cmp = compare_to_control(result)
    values = {(c.map, c.method): [] for c in result.cells}
    for c in result.cells:
        values[(c.map, c.method)].append(c.value)
    for row, method in enumerate(cmp.methods):
        for k, mp in enumerate(cmp.maps):
            x, y = values[(mp, method)], values[(mp, "random")]
            assert cmp.pvalues[row, k] == pytest.approx(unpaired_test(x, y))
            assert cmp.effect[row, k] == pytest.approx(a12(y, x))
    adj = cmp.holm()
    assert (adj >= cmp.pvalues - 1e-15).all()
    tables = decisive_rows(result)
    assert [r[0] for r in tables["methods"][1]] == ["pso", "sade", "random"]
    assert "random" in learning_verdict(result)
    header, rows = tables["gaps"]
    assert header == ["map", "pso", "sade", "random"] and len(rows) == 3
    for k, mp in enumerate(cmp.maps):
        for i, method in enumerate(header[1:]):
            gaps = [c.gap if c.feasible else np.inf for c in result.group(mp, method)]
            expected = np.median(gaps)
            if abs(expected) < 1e-12:
                expected = 0.0
            assert rows[k][i + 1] == ("inf" if not np.isfinite(expected)
                                      else f"{100 * expected:.2f}")
    assert rows[-1][1:] == [str(sum(r[i] != "inf" and float(r[i]) <= 0.5 for r in rows[:-1]))
                            for i in range(1, 4)]


def test_fair_ceiling_uses_independent_runs_of_the_budget():
    fc = fair_ceiling(MAPS["map07"], budget=200, runs=5, alphas=[0.0, 0.3, 3.0])
    assert fc.alpha in (0.0, 0.3, 3.0)
    assert fc.best_run <= fc.median_run and 0.0 <= fc.success <= 1.0
    again = fair_ceiling(MAPS["map07"], budget=200, runs=5, alphas=[0.0, 0.3, 3.0])
    assert again == fc


def test_cli_study_with_baselines_pairing_and_reliability(tmp_path, capsys):
    from planning.cli import main

    out = tmp_path / "s"
    code = main(["study", "--maps", "map03", "--methods", "pso", "random", "uniform", "--runs",
                 "2", "--budget", "40", "--paired", "--reliability", "50",
                 "--encoding", "reachable", "--no-report", "-o", str(out)])
    assert code == 0
    result = load_study(out)
    assert result.config["paired"] is True and result.config["reliability"] == 50
    assert result.methods == ("pso", "random", "uniform")
    assert all(c.record["reliability"]["feasible_share"] == 1.0 for c in result.cells)
