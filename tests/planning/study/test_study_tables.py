"""The ceiling and the side-by-side tables of the docs' study page."""

import csv

import numpy as np
import pytest

from planning import benchmark_maps, optimal_path, sample_paths
from planning.study import Study
from planning.study.ceiling import ceiling_table, sampler_ceiling
from planning.study.compare import main as compare_main
from planning.study.seeding import name_key


def test_sampler_ceiling_is_the_best_sample():
    grid = benchmark_maps()["map09"]
    alphas = [0.3, 1.2]
    length, alpha = sampler_ceiling(grid, budget=300, alphas=alphas, seed=5)
    best = []
    for k, a in enumerate(alphas):
        gen = np.random.default_rng(np.random.SeedSequence(5, spawn_key=(name_key("map09"), k)))
        batch = sample_paths(grid, a, size=300, rng=gen)
        best.append(batch.lengths[batch.feasible].min() if batch.feasible.any() else np.inf)
    assert length == min(best) and alpha == alphas[int(np.argmin(best))]
    assert length >= optimal_path(grid).length
    # a later alpha keeps its seed index when the grid is extended at its end
    assert sampler_ceiling(grid, budget=300, alphas=[1.2], seed=5, first_index=1)[0] == best[1]


def test_tables(tmp_path):
    a = Study(maps=["map03", "map12"], methods=["pso", "sade"], runs=2, budget=60)
    b = Study(maps=["map03", "map12"], methods=["pso", "sade"], runs=2, budget=60,
              encoding="knots")
    a.run(tmp_path / "a")
    b.run(tmp_path / "b")
    assert compare_main(["-o", str(tmp_path / "t"), "--fields", "success,wins",
                         f"paper={tmp_path / 'a'}", f"knots={tmp_path / 'b'}"]) == 0
    with (tmp_path / "t" / "methods.csv").open() as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["method", "paper: mean success", "paper: wins / losses (Holm per map)",
                       "knots: mean success", "knots: wins / losses (Holm per map)"]
    assert [r[0] for r in rows[1:]] == ["pso", "sade"]
    assert (tmp_path / "t" / "encodings.csv").exists()
    assert (tmp_path / "t" / "orderings.csv").read_text().startswith("variant,ahead")
    assert compare_main(["-o", str(tmp_path / "t"), "nofolder"]) == 2
    values = {"map03": {"optimum": 72.97, "small": 73.5, "small_alpha": 2.6, "large": 73.2,
                        "large_alpha": 2.2}}
    header, rows = ceiling_table(values, studies=[("paper", tmp_path / "a")])
    assert header[-2:] == ["paper: best run", "paper: median run"]
    assert rows[0][:6] == ["map03", "72.97", "73.50", "2.6", "73.20", "2.2"]
    with pytest.raises(ValueError, match="unknown field"):
        from planning.study.compare import methods_rows
        methods_rows({"x": a.run()}, fields=("speed",))
