"""A collision model and an encoding from a module outside the package, through plan and Study."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import planning
from planning.lattice.collision import (
    COLLISIONS,
    CollisionModel,
    register_collision,
    unregister_collision,
)
from planning.lattice.encodings import ENCODINGS, register_encoding
from planning.study.seeding import cell_seed

_spec = importlib.util.spec_from_file_location(
    "plugin_models", Path(__file__).with_name("plugin_models.py"))
plugin = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(plugin)


@pytest.fixture
def plugins():
    plugin.register()
    yield plugin
    plugin.unregister()


def test_registered_models_are_listed_and_removed(plugins) -> None:
    assert "strict" in COLLISIONS and "halves" in ENCODINGS
    assert list(COLLISIONS)[:3] == ["node", "staircase", "segment"]
    plugins.unregister()
    assert "strict" not in COLLISIONS and "halves" not in ENCODINGS
    with pytest.raises(planning.PathOptionError, match="unknown collision model 'strict'"):
        planning.PathSpec(collision="strict")
    plugins.register()


def test_the_plugin_collision_model_runs_through_plan_and_the_exact_solver(plugins) -> None:
    grid = planning.benchmark_maps()["map03"]
    strict = planning.optimal_path(grid, collision="strict")
    assert strict.feasible
    for model in ("segment", "staircase"):  # stricter than both: never shorter
        assert strict.length >= planning.optimal_path(grid, collision=model).length
    assert planning.count_paths(grid, collision="strict") <= min(
        planning.count_paths(grid, collision=m) for m in ("segment", "staircase"))
    res = planning.plan(grid, collision="strict", method="pso", budget=300, rng=2)
    assert res.optimum == strict and res.feasible
    frame = planning.Frame.of(grid)
    y = np.concatenate([[0], np.cumsum(res.path.climbs)])
    for x in range(1, frame.a + 1):  # a strict-free path is free under both models
        for model in ("segment", "staircase"):
            assert frame.transition_free(x, y[x - 1], y[x], model)
    route = planning.plan(grid, start=(0, 0), goal=(49, 49), legs=2, collision="strict",
                          budget=10, rng=1)
    assert route.legs


def test_the_plugin_encoding_runs_through_plan_and_study(plugins, tmp_path) -> None:
    grid = planning.benchmark_maps()["map05"]
    res = planning.plan(grid, encoding="halves", method="pso", budget=100, rng=4)
    assert len(res.params) == 2 and res.nfev == 100
    study = planning.Study(maps=["map05", "map11"], methods=["pso", "derand"], runs=2,
                           budget=40, encoding="halves", collision="strict")
    result = study.run(tmp_path / "s")
    assert len(result.cells) == 8
    cell = result.cell("map05", "pso", 1)
    again = planning.plan(grid, encoding="halves", collision="strict", method="pso",
                          budget=40, rng=cell_seed(2026, "map05", "pso", 1))
    assert cell.value == again.value
    assert planning.load_study(tmp_path / "s").config["encoding"] == "halves"


def test_bad_plugins_are_refused(plugins) -> None:
    with pytest.raises(planning.PathOptionError, match="already registered"):
        register_collision(CollisionModel("segment", plugin.strict_extents))
    with pytest.raises(planning.PathOptionError, match="extents"):
        register_collision(CollisionModel("broken", lambda rise: (rise,)))
    with pytest.raises(planning.PathOptionError, match="already registered"):
        register_encoding(plugin.Halves("paper", 2, "halves"))
    with pytest.raises(planning.PathOptionError, match="built in"):
        unregister_collision("node")
