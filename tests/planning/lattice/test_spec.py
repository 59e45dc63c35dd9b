"""PathSpec: validated once, immutable, passed down; options a mode cannot use are refused."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import planning
from planning import OptionNotApplicable, PathOptionError, PathSpec, PlanningError
from planning.lattice.objective import BatchObjective

GRID = planning.benchmark_maps()["map05"]


def test_defaults_are_the_papers_and_the_spec_is_frozen_and_hashable() -> None:
    spec = PathSpec()
    assert (spec.side, spec.path_class, spec.collision, spec.encoding, spec.penalty,
            spec.offset, spec.random, spec.n_samples) == (
        "above", "diagonal", "segment", "paper", "progress", 1, "fresh", 1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.side = "below"  # type: ignore[misc]
    assert hash(spec) == hash(PathSpec()) and spec == PathSpec()
    assert spec.non_default() == ()


@pytest.mark.parametrize("field, value, match", [
    ("collision", "fuzzy", "unknown collision model 'fuzzy'"),
    ("penalty", "harsh", "unknown penalty 'harsh'"),
    ("offset", 2, "offset"),
    ("encoding", "nonsense", "unknown encoding 'nonsense'"),
    ("random", "sometimes", "unknown random mode 'sometimes'"),
    ("side", "left", "unknown side 'left'"),
    ("path_class", "any", "unknown path class 'any'"),
    ("n_samples", 0, "n_samples must be an integer >= 1"),
    ("start", "0,0", "start"),
])
def test_every_field_is_checked_when_built(field: str, value: object, match: str) -> None:
    with pytest.raises(PathOptionError, match=match) as info:
        PathSpec(**{field: value})
    assert isinstance(info.value, PlanningError) and isinstance(info.value, ValueError)


def test_keywords_override_the_spec_and_unknown_keywords_are_type_errors() -> None:
    spec = PathSpec(collision="node")
    assert PathSpec.of(spec, side="below") == PathSpec(collision="node", side="below")
    assert PathSpec.of(spec, side=None) is spec
    with pytest.raises(TypeError, match="unexpected keyword argument 'colision'"):
        PathSpec.of(colision="node")
    with pytest.raises(TypeError, match=r"sample_paths\(\) got an unexpected keyword argument"):
        planning.sample_paths(GRID, 1.0, size=2, penalty="flat")


def test_the_spec_and_the_keywords_give_the_same_results() -> None:
    spec = PathSpec(collision="node", side="below", path_class="monotone", offset=0)
    a = planning.sample_paths(GRID, 1.5, spec, size=20, rng=4)
    b = planning.sample_paths(GRID, 1.5, size=20, rng=4, collision="node", side="below",
                              path_class="monotone", offset=0)
    assert np.array_equal(a.climbs, b.climbs)
    assert planning.optimal_path(GRID, spec) == planning.optimal_path(
        GRID, collision="node", side="below", path_class="monotone")
    full = spec.replace(encoding="knots", penalty="flat", random="common", n_samples=2)
    f = planning.PathObjective(GRID, full, rng=3)
    g = planning.PathObjective(GRID, rng=3, **{k: getattr(full, k) for k in full.non_default()})
    x = np.random.default_rng(0).random((5, full.dim))
    assert np.array_equal(f(x), g(x)) and f.spec == g.spec == full
    batch = BatchObjective(GRID, [3], full)
    assert batch.spec is full
    res = planning.plan(GRID, spec.replace(encoding="segments"), method="pso", budget=30, rng=1)
    same = planning.plan(GRID, method="pso", budget=30, rng=1, collision="node", side="below",
                         path_class="monotone", offset=0, encoding="segments")
    assert res.params == same.params and np.array_equal(res.history, same.history)


def test_route_mode_refuses_the_options_it_does_not_use() -> None:
    s, t = (0, 0), (49, 49)
    with pytest.raises(PathOptionError, match="unknown encoding 'nonsense'"):
        planning.plan(GRID, start=s, goal=t, legs=2, encoding="nonsense")
    for option, value in [("encoding", "knots"), ("side", "below"), ("path_class", "monotone"),
                          ("random", "common"), ("n_samples", 2), ("penalty", "flat"),
                          ("offset", 0), ("side", "above")]:
        with pytest.raises(OptionNotApplicable, match=f"{option}=.* not apply to a route"):
            planning.plan(GRID, start=s, goal=t, legs=2, budget=5, **{option: value})
        with pytest.raises(OptionNotApplicable):
            planning.plan(GRID, start=s, goal=t, budget=5, **{option: value})  # legs="auto"
    with pytest.raises(OptionNotApplicable, match="penalty='flat'"):
        planning.plan(GRID, PathSpec(penalty="flat"), start=s, goal=t, legs=2, budget=5)
    ok = planning.plan(GRID, PathSpec(collision="node"), start=s, goal=t, legs=2, budget=5)
    assert ok.legs and len(ok.legs) == 2


def test_a_study_takes_a_spec_without_a_query() -> None:
    spec = PathSpec(collision="node", penalty="flat")
    study = planning.Study(maps=["map03"], methods=["pso"], runs=1, budget=10, spec=spec)
    same = planning.Study(maps=["map03"], methods=["pso"], runs=1, budget=10,
                          collision="node", penalty="flat")
    assert study.spec == spec and study.config == same.config
    with pytest.raises(planning.study.StudyError, match=r"start=.* not apply to a study"):
        planning.Study(maps=["map03"], methods=["pso"], spec=PathSpec(start=(0, 0)))
    with pytest.raises(planning.study.StudyError, match="unknown collision model"):
        planning.Study(maps=["map03"], methods=["pso"], collision="fuzzy")


def test_the_command_line_refuses_route_options_in_one_line(capsys) -> None:
    from planning.cli import main

    assert main(["solve", "map05", "--start", "0,0", "--goal", "49,49", "--legs", "2",
                 "--encoding", "knots"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "encoding='knots' does not apply to a route" in err
    assert main(["solve", "map05", "--legs", "1", "--budget", "20", "--encoding", "knots"]) == 0
