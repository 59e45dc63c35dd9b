"""Names: no public function of planning shadows a module of the same name."""

import importlib
import pkgutil

import planning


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
