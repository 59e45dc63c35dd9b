"""The extending tutorial's three planning plug-ins, each one module outside the package.

docs/tutorials/local_search.py (an optimizer), strict_collision.py (a collision model) and
halves_encoding.py (an encoding) are the files the tutorial shows; here they are imported from
their files and run through plan and Study, alone and together.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

import planning
from planning.lattice.collision import COLLISIONS, unregister_collision
from planning.lattice.encodings import ENCODINGS, unregister_encoding
from planning.study.seeding import cell_seed

TUTORIALS = Path(__file__).resolve().parents[3] / "docs" / "tutorials"
FILES = {"local": "local_search.py", "strict": "strict_collision.py", "halves": "halves_encoding.py"}


def _load(filename: str) -> object:
    name = f"_tutorial_{Path(filename).stem}"
    spec = importlib.util.spec_from_file_location(name, TUTORIALS / filename)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def tutorial_plugins():
    for name in FILES:  # a doctest of the page run in this process removes its own
        assert name not in planning.OPTIMIZERS.entries and name not in COLLISIONS.entries
    modules = {key: _load(filename) for key, filename in FILES.items()}
    try:
        yield modules
    finally:
        planning.unregister_optimizer("local")
        unregister_collision("strict")
        unregister_encoding("halves")
        for filename in FILES.values():
            sys.modules.pop(f"_tutorial_{Path(filename).stem}", None)


def test_each_module_registers_its_plugin(tutorial_plugins) -> None:
    assert planning.OPTIMIZERS["local"] is tutorial_plugins["local"].LocalSearch
    assert COLLISIONS["strict"] is tutorial_plugins["strict"].STRICT
    assert ENCODINGS["halves"] is tutorial_plugins["halves"].HALVES


def test_each_plugin_alone_through_plan_and_study(tutorial_plugins) -> None:
    grid = planning.benchmark_maps()["map03"]
    alone = [{"method": "local"}, {"collision": "strict", "method": "pso"},
             {"encoding": "halves", "method": "pso"}]
    for options in alone:
        res = planning.plan(grid, budget=60, rng=3, **options)
        assert res.nfev == 60 and res.method == options["method"], options
        assert len(res.params) == (2 if "encoding" in options else 1)
        study_options = {k: v for k, v in options.items() if k != "method"}
        study = planning.Study(maps=["map03"], methods=[options["method"]], runs=1, budget=30,
                               **study_options).run()
        cell = study.cell("map03", options["method"], 0)
        assert cell.nfev == 30
        again = planning.plan(grid, budget=30, rng=cell_seed(2026, "map03", options["method"], 0),
                              **options)
        assert again.value == cell.value  # a study cell is one plan run with the cell's seed


def test_the_three_together(tutorial_plugins) -> None:
    grid = planning.benchmark_maps()["map03"]
    res = planning.plan(grid, method="local", collision="strict", encoding="halves",
                        budget=80, rng=1)
    assert (res.method, res.nfev, len(res.params)) == ("local", 80, 2)
    study = planning.Study(maps=["map03"], methods=["local", "sade"], runs=2, budget=30,
                           collision="strict", encoding="halves").run()
    assert study.methods == ("local", "sade") and study.cell("map03", "local", 1).nfev == 30
