"""Names: no function shadows a module; descriptive names with the old ones as aliases."""

import importlib
import pkgutil

import numpy as np
import pytest

import planning
import planning.lattice.frame


def test_no_public_name_shadows_a_module() -> None:
    modules = {m.name for m in pkgutil.iter_modules(planning.__path__)}
    for name in planning.__all__:
        if name in modules:
            assert getattr(planning, name) is importlib.import_module(f"planning.{name}"), name


def test_climbs_keep_the_paper_name_as_an_alias() -> None:
    grid = planning.GridMap.from_text("....\n....\n....\n....")
    best = planning.optimal_path(grid)
    batch = planning.sample_paths(grid, 1.0, size=3, rng=0)
    assert best.t == best.climbs and best.climbs[0] >= 1
    assert batch.t is batch.climbs and batch.climbs.shape == (3, 4)


def test_path_class_keeps_family_as_an_alias() -> None:
    grid = planning.benchmark_maps()["map03"]
    new = planning.optimal_path(grid, path_class="monotone")
    with pytest.warns(DeprecationWarning, match="family= is deprecated"):
        old = planning.optimal_path(grid, family="monotone")
    assert new == old
    path_class = importlib.import_module("planning.lattice.path_class")
    with pytest.warns(DeprecationWarning, match="FAMILIES is deprecated"):
        assert path_class.FAMILIES is path_class.PATH_CLASSES
    with pytest.warns(DeprecationWarning, match="family= is deprecated"):
        frame = planning.Frame.of(grid, family="monotone")
    with pytest.warns(DeprecationWarning, match="Frame.family is deprecated"):
        assert frame.path_class == frame.family == "monotone"
    a = planning.sample_paths(grid, 1.0, size=5, rng=2, path_class="monotone")
    with pytest.warns(DeprecationWarning, match="family= is deprecated"):
        b = planning.sample_paths(grid, 1.0, size=5, rng=2, family="monotone")
    assert np.array_equal(a.climbs, b.climbs)
    with pytest.raises(planning.PathOptionError, match="disagree"):
        planning.sample_paths(grid, 1.0, size=5, path_class="monotone", family="diagonal")
    with pytest.raises(planning.PathOptionError, match="unknown path class 'any'"):
        planning.PathObjective(grid, path_class="any")
    study = planning.Study(maps=["map03"], methods=["pso"], runs=1, budget=10,
                           path_class="monotone")
    assert study.config["family"] == "monotone"  # the stored key keeps its name


def test_frame_extents_have_descriptive_names() -> None:
    grid = planning.GridMap.from_array(np.zeros((3, 5), dtype=bool))
    frame = planning.Frame.of(grid)
    assert (frame.run, frame.rise) == (frame.a, frame.b) == (4, 2)
