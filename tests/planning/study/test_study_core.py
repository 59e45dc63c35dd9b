"""Study core: batched objective = separate objectives; cell = plan(); order/grouping independence."""

import numpy as np
import pytest

from planning import GridMap, PathObjective, benchmark_maps, plan
from planning.lattice.objective import BatchObjective
from planning.study import Study, StudyError
from planning.study.runner import compress_history, expand_history
from planning.study.seeding import cell_seed, name_key, pair_seed

TINY = {"maps": ["map11", "map03"], "methods": ["sade", "pso"], "runs": 2, "budget": 60}


def _random_grid(seed):
    rng = np.random.default_rng(seed)
    blocked = rng.random((14, 14)) < 0.06
    blocked[0, 0] = blocked[-1, -1] = False
    return GridMap.from_array(blocked)


@pytest.mark.parametrize(("random", "n_samples"), [("fresh", 1), ("fresh", 3), ("common", 2)])
def test_batch_objective_equals_separate_objectives(random, n_samples):
    grid = _random_grid(4)
    seeds = np.random.SeedSequence(9).spawn(4)
    batch = BatchObjective(grid, seeds, random=random, n_samples=n_samples)
    singles = [PathObjective(grid, rng=s, random=random, n_samples=n_samples) for s in seeds]
    rng = np.random.default_rng(0)
    for step in range(6):
        sizes = [(step + k) % 4 for k in range(4)]  # unequal sizes, empty ones included
        alphas = [rng.random(m) * 4 for m in sizes]
        got = batch.evaluate(alphas)
        for k, f in enumerate(singles):
            if sizes[k] and step % 2:  # the slot's chunk equals its alphas one at a time
                assert np.array_equal(got[k], [f.evaluate(a[None])[0] for a in alphas[k]])
            elif sizes[k]:
                assert np.array_equal(got[k], f.evaluate(alphas[k]))
            else:
                assert got[k].size == 0
    for k, f in enumerate(singles):
        assert batch.best_value[k] == f.best_value and batch.best_alpha[k] == f.best_alpha
        assert tuple(batch.best_climbs[k]) == f.best_path.climbs
        assert (batch.best_first[k] < 0) == f.best_path.feasible
    with pytest.raises(ValueError, match="one per slot"):
        batch.evaluate([np.ones(1)])


def test_cells_are_plan_runs():
    study = Study(**TINY)
    result = study.run()
    for cell in result.cells:
        ref = plan(study.maps[cell.map], method=cell.method, budget=60,
                   rng=cell_seed(2026, cell.map, cell.method, cell.run))
        assert np.array_equal(cell.history, ref.history)
        assert (cell.alpha, cell.value, cell.feasible) == (ref.alpha, ref.value, ref.feasible)
        assert cell.climbs == ref.path.climbs and cell.length == ref.length
        path = result.best_path(cell)
        assert path.nodes == ref.path.nodes and path.feasible == ref.path.feasible
        assert cell.optimum == pytest.approx(ref.optimum.length)


def test_results_do_not_depend_on_order_subset_runs_or_grouping():
    full = {(c.map, c.method, c.run): c.record for c in Study(**TINY).run().cells}
    variants = [
        Study(maps=["map03", "map11"], methods=["pso", "sade"], runs=2, budget=60).run(),
        Study(maps=["map11"], methods=["pso"], runs=3, budget=60).run(),
        Study(**TINY).run(methods_per_task=1),
    ]
    for result in variants:
        for c in result.cells:
            key = (c.map, c.method, c.run)
            if key in full:
                assert c.record == full[key]
    assert len(Study(maps=["map11"], methods=["pso"], runs=3, budget=60).cells()) == 3


def test_seeds_are_keyed_by_names():
    assert pair_seed(5, "a", "b").spawn(4)[3].spawn_key == cell_seed(5, "a", "b", 3).spawn_key
    assert cell_seed(5, "a", "b", 0).spawn_key == (name_key("a"), name_key("b"), 0)
    assert name_key("map01") != name_key("map10")


def test_history_compression_round_trips():
    rng = np.random.default_rng(1)
    for _ in range(20):
        h = np.minimum.accumulate(rng.integers(0, 5, size=rng.integers(1, 40)).astype(float))
        assert np.array_equal(expand_history(compress_history(h), h.size), h)


def test_batch_objective_rejects_bad_alphas_before_drawing():
    grid = _random_grid(4)
    seeds = np.random.SeedSequence(9).spawn(3)
    batch = BatchObjective(grid, seeds)
    with pytest.raises(ValueError, match=r"alpha of slot 2 must be >= 0 .*-1.0 at index \(1,\)"):
        batch.evaluate([np.ones(2), np.empty(0), np.array([0.5, -1.0])])
    with pytest.raises(ValueError, match=r"slot 0 .*NaN not"):
        batch.evaluate([[np.nan], [1.0], [1.0]])
    with pytest.raises(TypeError, match="not a boolean"):
        batch.evaluate([np.ones(1), np.array([True]), np.ones(1)])
    with pytest.raises(TypeError, match="non-negative real number"):
        batch.evaluate([np.ones(1), ["x"], np.ones(1)])
    alphas = [np.array([0.5, 2.0]), np.array([1.0]), np.array([3.0, 0.0])]
    got = batch.evaluate(alphas)  # the failed calls drew nothing: as a fresh objective
    for k, seed in enumerate(seeds):
        assert np.array_equal(got[k], PathObjective(grid, rng=seed).evaluate(alphas[k]))


def test_custom_maps_and_bad_configurations():
    grid = _random_grid(2)
    result = Study({"mine": grid}, ["derand"], runs=1, budget=30).run()
    assert result.map_names == ("mine",) and result.maps["mine"].name == "mine"
    maps = benchmark_maps()
    bad = [
        ({"maps": ["map99"]}, "unknown benchmark map"),
        ({"maps": [grid]}, "map name ''"),
        ({"maps": [maps["map01"], maps["map01"]]}, "appears twice"),
        ({"methods": ["sade", "nope"]}, "unknown method 'nope'"),
        ({"methods": ["sade", "sade"]}, "unique"),
        ({"methods": [["sade"]]}, "unknown method"),
        ({"side": 3}, "unknown side 3; choose one of 'above', 'below'"),
        ({"runs": 0}, "runs must be"),
        ({"budget": 2.5}, "budget must be"),
        ({"seed": -1}, "seed must be"),
        ({"bounds": (3, 1)}, "bounds must satisfy"),
        ({"collision": "pixel"}, "unknown collision model"),
        ({"preset": "fast"}, "unknown preset"),
        ({"methods": ["pso"], "options": {"sade": {}}}, "not among the methods"),
        ({"methods": ["pso"], "options": {"pso": {"omega": "x"}}}, "omega"),
    ]
    for kwargs, match in bad:
        with pytest.raises(StudyError, match=match):
            Study(**{"maps": ["map01"], **kwargs})
    with pytest.raises(StudyError, match="workers must be"):
        Study(maps=["map01"], runs=1, budget=10).run(workers=0)


def test_progress_bar_on_request(capsys):
    Study(maps=["map01"], methods=["pso"], runs=2, budget=20).run(progress=True)
    err = capsys.readouterr().err
    assert "study" in err and "2/2" in err
    Study(maps=["map01"], methods=["pso"], runs=2, budget=20).run()  # not a terminal: quiet
    assert capsys.readouterr().err == ""


def test_a_scenario_file_is_a_set_of_tasks(tmp_path):
    from planning.cli import main
    from planning.study.study import scenario_tasks

    GridMap.from_text("....\n.##.\n....").to_movingai(tmp_path / "m.map")
    rows = ["version 1", "0\tm.map\t4\t3\t0\t2\t3\t2\t3", "0\tm.map\t4\t3\t0\t0\t0\t2\t2"]
    (tmp_path / "q.scen").write_text("\n".join(rows) + "\n")
    tasks = scenario_tasks(tmp_path / "q.scen")
    assert [(n, g.start, g.goal) for n, g in tasks] == [("q-0000", (0, 0), (3, 0)),
                                                        ("q-0001", (0, 2), (0, 0))]
    study = Study(tmp_path / "q.scen", ["derand"], runs=2, budget=20)
    assert list(study.maps) == ["q-0000", "q-0001"]
    result = study.run()
    assert result.cell("q-0000", "derand", 1).nfev == 20
    assert main(["study", "--maps", str(tmp_path / "q.scen"), "--methods", "derand",
                 "--runs", "1", "--budget", "10", "--no-report", "-o", str(tmp_path / "s")]) == 0
    (tmp_path / "bad.scen").write_text("version 1\n0\tm.map\t5\t3\t0\t0\t1\t1\t1\n")
    with pytest.raises(StudyError, match=r"problem 0 is for a 5 x 3 map \(m.map\); m.map is 4 x 3"):
        Study(tmp_path / "bad.scen")
