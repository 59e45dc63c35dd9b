"""The open optimizer registry: a user's optimizer runs through minimize, plan and a Study."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

import planning
from planning import OPTIMIZERS, PRESETS, Study, benchmark_maps, minimize, plan
from planning.optimizers import (
    InvalidOption,
    Optimizer,
    SaDE,
    UnknownMethod,
    get_optimizer,
    register_optimizer,
    unregister_optimizer,
)
from planning.study.seeding import cell_seed

#: The methods of the paper's study, in its order (a specification, not the registry's list).
PAPER = ["pso", "psosp", "dps", "psofer", "debest", "derand", "desim", "sade", "umssade", "rbde"]


class RandomSearch(Optimizer):
    """Uniform random search: each generation draws a fresh population; the memory keeps the best.

    Examples
    --------
    >>> RandomSearch([(0, 1)], budget=20, rng=0).optimize(lambda x: float(x[0])).nfev
    20
    """

    name = "random-search"

    def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
        self._x, self._f = x.copy(), f.copy()

    def propose(self, idx: np.ndarray) -> np.ndarray:
        return self.low + self.random(idx.size, self.dim) * self.width

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
        better = f < self._f[:, idx]
        self._f[:, idx] = np.where(better, f, self._f[:, idx])
        self._x[:, idx] = np.where(better[..., None], x, self._x[:, idx])

    def memory(self) -> tuple[np.ndarray, np.ndarray]:
        return self._x, self._f


@pytest.fixture
def registered() -> Iterator[type[Optimizer]]:
    register_optimizer(RandomSearch)
    try:
        yield RandomSearch
    finally:
        unregister_optimizer("random-search")


def test_the_paper_methods_come_first_in_the_paper_order() -> None:
    assert list(OPTIMIZERS)[: len(PAPER)] == PAPER
    assert set(PRESETS["paper"]) == set(OPTIMIZERS)


def test_a_registered_optimizer_runs_through_minimize_plan_and_a_study(registered) -> None:
    assert OPTIMIZERS["random-search"] is RandomSearch and "random-search" in PRESETS["paper"]
    res = minimize(lambda x: float((x[0] - 0.3) ** 2), [(0, 1)], method="random-search",
                   budget=200, rng=0)
    assert res.nfev == 200 and abs(res.x[0] - 0.3) < 0.05
    grid = benchmark_maps()["map02"]
    planned = plan(grid, method="random-search", budget=100, rng=4)
    assert planned.method == "random-search" and planned.nfev == 100
    result = Study(maps=["map02"], methods=["random-search", "pso"], runs=2, budget=60).run()
    cell = result.cell("map02", "random-search", 1)
    alone = plan(grid, method="random-search", budget=60,
                 rng=cell_seed(2026, "map02", "random-search", 1))
    assert cell.value == alone.value and list(cell.climbs) == list(alone.path.climbs)
    assert np.array_equal(cell.history, alone.history)


def test_unregistering_removes_the_name_everywhere(registered) -> None:
    assert "random-search" in OPTIMIZERS
    unregister_optimizer(RandomSearch)
    try:
        assert "random-search" not in OPTIMIZERS and "random-search" not in PRESETS["paper"]
        with pytest.raises(UnknownMethod, match="random-search"):
            minimize(lambda x: 0.0, [(0, 1)], method="random-search", budget=10)
        with pytest.raises(planning.study.StudyError, match="unknown method"):
            Study(maps=["map01"], methods=["random-search"])
    finally:
        register_optimizer(RandomSearch)  # the fixture unregisters it again


def test_a_study_takes_an_unregistered_class_by_its_name() -> None:
    assert "random-search" not in OPTIMIZERS
    result = Study(maps=["map01"], methods=[RandomSearch, SaDE], runs=1, budget=40).run()
    assert result.methods == ("random-search", "sade")
    by_name = Study(maps=["map01"], methods=["sade"], runs=1, budget=40).run()
    assert result.cell("map01", "sade", 0).record == by_name.cell("map01", "sade", 0).record


def test_registration_is_checked() -> None:
    class Nameless(Optimizer):
        pass

    class Impostor(RandomSearch):
        name = "pso"

    with pytest.raises(InvalidOption, match="non-empty 'name'"):
        register_optimizer(Nameless)
    with pytest.raises(InvalidOption, match="already registered for PSO"):
        register_optimizer(Impostor)
    with pytest.raises(planning.study.StudyError, match="name of the registered PSO"):
        Study(maps=["map01"], methods=[Impostor])
    with pytest.raises(InvalidOption, match="built-in"):
        unregister_optimizer("pso")
    assert get_optimizer("pso") is planning.PSO and register_optimizer(planning.PSO) is planning.PSO


def test_presets_live_on_the_classes() -> None:
    for name, cls in OPTIMIZERS.items():
        assert dict(PRESETS["paper"][name]) == dict(cls.presets["paper"])
        opt = cls([(0, 1)], preset="paper")
        for key, value in cls.presets["paper"].items():
            assert opt.options[key] == value
    with pytest.raises(InvalidOption, match="unknown preset 'fast' for method 'pso'"):
        planning.PSO([(0, 1)], preset="fast")
