"""The one tuning wiring of plan and the study (planning.tuning), and plan's recorded query."""

import inspect

import numpy as np
import pytest

from planning import PathObjective, PathSpec, benchmark_maps, minimize, plan
from planning.optimizers import get_optimizer
from planning.planner import ALPHA_BOUNDS, as_seed_sequence, objective_seed
from planning.study.seeding import cell_seed, pair_seed
from planning.tuning import Tuner, tune

MAPS = benchmark_maps()


@pytest.mark.parametrize(("method", "options"), [
    ("sade", {}), ("pso", {"encoding": "segments", "collision": "node"}),
    ("derand", {"random": "common", "n_samples": 2, "penalty": "flat"}),
    ("psosp", {"encoding": "knots", "side": "below", "path_class": "monotone"}),
])
def test_plan_is_minimize_of_the_path_objective_bit_for_bit(method, options):
    """tune with one run is the objective + minimize wiring plan ran before it shared tune."""
    grid = MAPS["map05"]
    res = plan(grid, method=method, budget=70, rng=3, exact=False, **options)
    seq = as_seed_sequence(3)
    f = PathObjective(grid, PathSpec(**options), rng=objective_seed(seq))
    ref = minimize(f, f.encoding.bounds(ALPHA_BOUNDS), method=method, budget=70, rng=seq,
                   vectorized=True, preset="paper")
    assert res.history.tobytes() == ref.history.tobytes()
    assert (res.value, res.nfev) == (float(ref.fun), ref.nfev)
    assert res.params == tuple(float(v) for v in f.best_x)
    assert res.path.climbs == f.best_path.climbs and res.path.nodes == f.best_path.nodes


def test_a_batch_of_tuners_is_its_runs_one_by_one():
    """Several optimizers of several runs tuned together: each run is its own tune (and plan)."""
    grid, spec = MAPS["map11"], PathSpec(collision="staircase")
    classes = [get_optimizer(m) for m in ("pso", "sade", "dps")]
    tuners = [Tuner(cls, pair_seed(9, "map11", cls.name),
                    [objective_seed(cell_seed(9, "map11", cls.name, r)) for r in range(3)], runs=3)
              for cls in classes]
    together = tune(grid, spec, tuners, box=ALPHA_BOUNDS, budget=45)
    for j, cls in enumerate(classes):
        for r, res in enumerate(together.results(j)):
            seq = cell_seed(9, "map11", cls.name, r)
            alone = tune(grid, spec, [Tuner(cls, seq, [objective_seed(seq)])], box=ALPHA_BOUNDS,
                         budget=45)
            (one,) = alone.results(0)
            assert res.history.tobytes() == one.history.tobytes() and res.fun == one.fun
            k = together.slot(j, r)
            assert k == 3 * j + r
            assert together.objective.best_climbs[k].tolist() == \
                alone.objective.best_climbs[0].tolist()
            ref = plan(grid, spec, method=cls.name, budget=45, rng=seq, exact=False)
            assert ref.history.tobytes() == one.history.tobytes()


@pytest.mark.parametrize("call", [
    {}, {"legs": 1, "start": (3, 2), "goal": (45, 40)}, {"start": (2, 3), "goal": (45, 40)},
    {"start": (2, 3), "goal": (45, 40), "collision": "node"},
    {"start": (2, 46), "goal": (45, 9), "collision": "node", "origin": "top"},
])
def test_plan_records_its_query(call):
    """Every mode: the result knows its map and the query's cells, as the CLI drew them."""
    grid = MAPS["map17"]
    res = plan(grid, budget=20, rng=1, exact=False, **call)
    assert res.grid is grid
    origin = call.get("origin", "bottom")
    flip = (lambda c: (c[0], grid.height - 1 - c[1])) if origin == "top" else (lambda c: c)
    assert res.start == flip(call.get("start", grid.start))
    assert res.goal == flip(call.get("goal", grid.goal))


def test_plan_records_the_query_of_a_positional_spec():
    grid = MAPS["map17"]
    spec = PathSpec(start=(2, 3), goal=(45, 40), collision="node")
    res = plan(grid, spec, budget=10, rng=1)
    assert (res.start, res.goal, res.grid) == ((2, 3), (45, 40), grid)
    res = plan(grid, spec, start=(3, 3), budget=10, rng=1)  # a keyword overrides the spec
    assert res.start == (3, 3)


def test_plan_is_a_plain_function():
    """No wrapper: the signature is plan's own (spec positional, the rest keywords)."""
    assert not hasattr(plan, "__wrapped__")
    params = inspect.signature(plan).parameters
    assert list(params)[:2] == ["grid", "spec"]
    assert params["method"].kind is inspect.Parameter.KEYWORD_ONLY
    assert np.isfinite(plan(MAPS["map02"], None, budget=10, rng=0).value)
