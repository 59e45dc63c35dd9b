"""plan checks its method's options by building the optimizer; a good check is remembered."""

import pytest

from planning import GridMap, plan, planner
from planning.errors import InvalidOption

GRID = GridMap.from_text("....\n....\n....")


def test_a_remembered_check_still_refuses_bad_options():
    planner._CHECKED_METHODS.clear()
    assert plan(GRID, start=(0, 0), goal=(3, 2), method="pso").feasible
    assert len(planner._CHECKED_METHODS) == 1
    assert plan(GRID, start=(0, 0), goal=(3, 2), method="pso").feasible  # remembered
    assert len(planner._CHECKED_METHODS) == 1
    with pytest.raises(InvalidOption):
        plan(GRID, start=(0, 0), goal=(3, 2), method="pso", omega="fast")
    with pytest.raises(InvalidOption):
        plan(GRID, start=(0, 0), goal=(3, 2), method="pso", preset="nope")


def test_options_are_never_remembered():
    planner._CHECKED_METHODS.clear()
    assert plan(GRID, start=(0, 0), goal=(3, 2), method="pso", omega=0.5).feasible
    assert not planner._CHECKED_METHODS
