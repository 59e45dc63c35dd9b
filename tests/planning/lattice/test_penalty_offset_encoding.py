"""Penalties, both readings of the sampler and the encodings through the objective, plan, Study."""

import json
import math

import numpy as np
import pytest

from planning import ENCODINGS, GridMap, PathObjective, benchmark_maps, plan, sample_paths
from planning.errors import PathOptionError, StudyError
from planning.lattice.objective import BatchObjective
from planning.study import Study, load_study
from planning.study.runner import run_task
from planning.study.seeding import cell_seed

# 4 x 4, cell (2, 2) blocked: the diagonal (0,0)-(1,1)-(2,2) collides at segment 2
TINY = GridMap.from_text("""
....
..#.
....
....
""")


def test_penalties_by_hand():
    # a = b = 3: penalty a + b + 1 = 7; colliding at segment x = 2:
    # progress 7 + (a + 2 - x) = 10, flat 7 + a + 1 = 11 (whatever x)
    for penalty, expected in (("progress", 10.0), ("flat", 11.0)):
        f = PathObjective(TINY, random="common", rng=0, penalty=penalty)
        assert f.penalty == 7.0 and f(100.0) == expected
        assert f.penalty_mode == penalty
    # a feasible path scores its length under both
    open_grid = GridMap.from_array(np.zeros((4, 4), dtype=bool))
    for penalty in ("progress", "flat"):
        f = PathObjective(open_grid, random="common", rng=0, penalty=penalty)
        assert f(100.0) == pytest.approx(3 * math.sqrt(2))
    # every colliding path scores the same under flat: a whole batch
    f = PathObjective(TINY, rng=1, penalty="flat")
    scores = f(np.linspace(0, 20, 50)[:, None])
    assert set(scores[scores >= 7].tolist()) <= {11.0}
    with pytest.raises(PathOptionError, match="penalty"):
        PathObjective(TINY, penalty="zero")


def plain_path_length(n, alpha, r, offset):
    """Length of the square-frame path of the plain equations (a = b = n - 1)."""
    s, u, word = 0, n - 1, []
    for i in range(1, n + 1):
        lower = min(1 - (1 if s > 0 else 0), u)
        t = math.floor(lower + r[i - 1] * ((i - offset) / n) ** alpha * (u - lower) + 0.5)
        word.append(t)
        u -= t
        s += t - 1
    return sum(math.sqrt(1 + t * t) for t in word[:-1]) + word[-1], word


@pytest.mark.parametrize("offset", [0, 1])
def test_offsets_by_hand_on_an_open_map(offset):
    grid = GridMap.from_array(np.zeros((6, 6), dtype=bool))
    for alpha in (0.0, 0.3, 1.0, 4.0):
        f = PathObjective(grid, random="common", rng=11, offset=offset)
        r = np.random.default_rng(11).random(6)  # the common stream: the first path's numbers
        length, word = plain_path_length(6, alpha, r, offset)
        assert f(alpha) == pytest.approx(length)
        batch = sample_paths(grid, alpha, size=1, rng=np.random.default_rng(11), offset=offset)
        assert batch.t[0].tolist() == word
    # n = 6, alpha = 1, r_1 = 0.99: offset 1 forces t_1 = 1; offset 0 gives
    # floor(1 + 0.99 * (1/6) * 4 + 0.5) = floor(2.16) = 2
    assert plain_path_length(6, 1.0, [0.99] * 6, 1)[1][0] == 1
    assert plain_path_length(6, 1.0, [0.99] * 6, 0)[1][0] == 2


def test_defaults_are_unchanged():
    grid = benchmark_maps()["map12"]
    a = plan(grid, method="pso", budget=200, rng=4)
    b = plan(grid, method="pso", budget=200, rng=4, penalty="progress", offset=1,
             encoding="paper")
    assert a.alpha == b.alpha and np.array_equal(a.history, b.history)
    assert a.params == (a.alpha,)


@pytest.mark.parametrize("encoding", sorted(ENCODINGS))
def test_encodings_through_plan_and_objective(encoding):
    enc = ENCODINGS[encoding]
    grid = benchmark_maps()["map14"]
    res = plan(grid, method="dps", budget=300, rng=2, encoding=encoding)
    assert len(res.params) == enc.dim and res.nfev == 300
    lo = [b[0] for b in enc.bounds((0.0, 10.0))]
    hi = [b[1] for b in enc.bounds((0.0, 10.0))]
    assert all(lo[i] <= v <= hi[i] for i, v in enumerate(res.params))
    # the best parameter vector redraws the best path (deterministic encodings)
    if encoding in ("knots", "reachable-knots", "reachable-taut"):
        f = PathObjective(grid, encoding=encoding, rng=0)
        assert f(np.array(res.params)) == pytest.approx(res.value)
    # batches of vectors and single vectors agree (fresh stream, path by path)
    x = np.array([b[0] + 0.3 * (b[1] - b[0]) for b in enc.bounds((0.0, 10.0))])
    f1, f2 = (PathObjective(grid, encoding=encoding, rng=7) for _ in range(2))
    batch = f1(np.stack([x, x]))
    assert batch.shape == (2,) and [f2(x), f2(x)] == batch.tolist()


def test_encoding_errors():
    f = PathObjective(TINY, encoding="knots", rng=0)
    with pytest.raises(PathOptionError, match="length 6"):
        f(np.zeros(5))
    with pytest.raises(PathOptionError, match="knots lie in"):
        f(np.full(6, 2.0))
    with pytest.raises(PathOptionError, match="unknown encoding"):
        PathObjective(TINY, encoding="spline")
    with pytest.raises(PathOptionError, match="offset"):
        PathObjective(TINY, offset=2)
    batch = BatchObjective(TINY, [0, 1], encoding="segments")
    with pytest.raises(PathOptionError, match="slot 1"):
        batch.evaluate([np.zeros((1, 5)), -np.ones((1, 5))])


@pytest.mark.parametrize("kwargs", [{"penalty": "flat"}, {"offset": 0}, {"encoding": "knots"},
                                    {"encoding": "segments"}, {"encoding": "reachable"},
                                    {"encoding": "reachable-knots"}, {"encoding": "reachable-taut"}])
def test_study_options_cells_are_plan_runs(kwargs, tmp_path):
    study = Study(maps=["map12"], methods=["derand", "pso"], runs=2, budget=80, **kwargs)
    result = study.run(tmp_path / "s")
    manifest = json.loads((tmp_path / "s" / "manifest.json").read_text())["config"]
    for key, value in kwargs.items():
        assert manifest[key] == value == result.config[key]
    for cell in result.cells:
        ref = plan(study.maps["map12"], method=cell.method, budget=80,
                   rng=cell_seed(2026, "map12", cell.method, cell.run), exact=False, **kwargs)
        assert ref.value == cell.value and np.array_equal(ref.history, cell.history)
        if ENCODINGS[kwargs.get("encoding", "paper")].dim > 1:
            assert tuple(cell.record["params"]) == ref.params
        else:
            assert "params" not in cell.record
    assert load_study(tmp_path / "s").records() == result.records()


def test_study_checks_and_old_manifests(tmp_path):
    for kwargs, match in (({"penalty": "none"}, "penalty"), ({"offset": 3}, "offset"),
                          ({"encoding": "x"}, "encoding")):
        with pytest.raises(StudyError, match=match):
            Study(maps=["map03"], methods=["pso"], **kwargs)
    folder = tmp_path / "old"
    Study(maps=["map03"], methods=["pso"], runs=1, budget=20).run(folder)
    doc = json.loads((folder / "manifest.json").read_text())
    for key in ("penalty", "offset", "encoding"):  # a manifest written before these keys
        del doc["config"][key]
    (folder / "manifest.json").write_text(json.dumps(doc))
    assert load_study(folder).config["penalty"] == "progress"
    Study(maps=["map03"], methods=["pso"], runs=1, budget=20).run(folder, resume=True)


def test_run_task_records_params():
    study = Study(maps=["map02"], methods=["sade"], runs=1, budget=40, encoding="knots")
    (rec,) = run_task(study.maps["map02"], study.config, ["sade"])
    assert len(rec["params"]) == 6 and rec["alpha"] == rec["params"][0]
