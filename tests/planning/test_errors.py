"""The error roots of planning: every exception under PlanningError and its builtin; limits under
catalan.TooLarge (issue 18, item 5)."""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import catalan
import planning.errors as errors
from planning import GridMap
from planning.search.backbone import centre_optimum

BUILTINS = (ValueError, TypeError, RuntimeError)


def _exceptions() -> list[type[BaseException]]:
    return [obj for _, obj in inspect.getmembers(errors, inspect.isclass)
            if issubclass(obj, BaseException) and not issubclass(obj, Warning)
            and obj.__module__ == errors.__name__]


def test_every_planning_error_is_a_planning_error_and_a_builtin() -> None:
    found = _exceptions()
    assert len(found) >= 20
    for cls in found:
        assert issubclass(cls, errors.PlanningError), cls
        if cls is not errors.PlanningError:
            assert issubclass(cls, BUILTINS), cls
        assert cls.__name__ in errors.__all__


@pytest.mark.parametrize("name", ["MapTooLarge"])
def test_limits_are_catalan_too_large(name: str) -> None:
    cls = getattr(errors, name)
    assert issubclass(cls, catalan.TooLarge)
    assert issubclass(cls, (MemoryError)) and issubclass(cls, ValueError)
    assert issubclass(cls, errors.MapError)


def test_centre_optimum_limit_is_caught_as_too_large() -> None:
    grid = GridMap.from_array(np.zeros((3, 3), dtype=bool))
    with pytest.raises(catalan.TooLarge, match="max_cells=4"):
        centre_optimum(grid, max_cells=4)
    with pytest.raises(MemoryError):
        centre_optimum(grid, max_cells=4)
