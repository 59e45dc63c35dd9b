"""plan checks its method's options at class level (Optimizer.check_options): no optimizer is
built for the check and nothing is remembered, yet a bad option is refused on every call."""

import pytest

import planning
from planning import GridMap, plan, planner
from planning.errors import InvalidOption
from planning.optimizers import Optimizer, get_optimizer

GRID = GridMap.from_text("....\n....\n....")
VALUES = ["x", -5, 0, 0.5, 1, 3, 1e9, float("inf"), None, True]


def _outcome(call, *args, **kwargs):
    try:
        options = call(*args, **kwargs)
    except InvalidOption as error:
        return type(error), str(error)
    return "ok", dict(options)


def _built_options(cls, popsize, preset, options):
    return cls([(0.0, 1.0)], popsize=popsize, rng=0, preset=preset, **options).options


@pytest.mark.parametrize("name", list(planning.OPTIMIZERS))
def test_check_options_raises_what_the_constructor_raises(name):
    cls = get_optimizer(name)
    cases = [({}, None, 10), ({}, "paper", 10), ({}, "nope", 10), ({"bogus": 1}, None, 10),
             ({}, None, cls.min_popsize - 1), ({}, None, cls.min_popsize)]
    cases += [({key: value}, "paper", 10) for key in cls.all_defaults() for value in VALUES]
    for options, preset, popsize in cases:
        built = _outcome(_built_options, cls, popsize, preset, options)
        checked = _outcome(cls.check_options, popsize=popsize, preset=preset, **options)
        assert checked == built, (options, preset, popsize)
    assert cls.check_options([(0, 2), (1, 5)], popsize=10) == dict(cls([(0, 2), (1, 5)]).options)


def test_plans_check_builds_no_optimizer(monkeypatch):
    assert not hasattr(planner, "_CHECKED_METHODS")  # no cache of earlier checks
    calls = []
    original = Optimizer.__init__

    def counted(self, *args, **kwargs):
        calls.append(type(self).name)
        original(self, *args, **kwargs)

    monkeypatch.setattr(Optimizer, "__init__", counted)
    for name in planning.OPTIMIZERS:
        planner._check_method_options(get_optimizer(name), (0.0, 1.0), 10, "paper", {})
    assert calls == []


def test_every_call_still_refuses_bad_options():
    for _ in range(2):
        assert plan(GRID, start=(0, 0), goal=(3, 2), method="pso").feasible
        with pytest.raises(InvalidOption, match="omega must be a number"):
            plan(GRID, start=(0, 0), goal=(3, 2), method="pso", omega="fast")
        with pytest.raises(InvalidOption, match="unknown preset 'nope'"):
            plan(GRID, start=(0, 0), goal=(3, 2), method="pso", preset="nope")
    assert plan(GRID, start=(0, 0), goal=(3, 2), method="pso", omega=0.5).feasible


def test_a_subclass_with_its_own_constructor_is_built_for_the_check():
    class Picky(get_optimizer("pso")):
        name = "picky"

        def __init__(self, bounds, **kwargs):
            if kwargs.get("popsize") == 13:
                msg = "popsize 13 is unlucky"
                raise InvalidOption(msg)
            super().__init__(bounds, **kwargs)

    planner._check_method_options(Picky, (0.0, 1.0), 10, "paper", {})
    with pytest.raises(InvalidOption, match="unlucky"):
        planner._check_method_options(Picky, (0.0, 1.0), 13, "paper", {})
