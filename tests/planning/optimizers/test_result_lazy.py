"""OptimizeResult is built on first use: importing the planner does not import scipy.optimize."""

from __future__ import annotations

import copy
import pickle
import subprocess
import sys

import numpy as np
import pytest
import scipy.optimize

import planning
from planning.optimizers import _result


def test_scipy_optimize_is_imported_by_the_first_result_only() -> None:
    """In one fresh interpreter: the planner, the optimizers and SaDE's construction import
    neither scipy.optimize nor scipy.special; the first result imports scipy.optimize."""
    probe = """
import sys
import planning.planner, planning.optimizers, planning.tuning
planning.optimizers.SaDE(bounds=[(0, 1)], rng=0)
print(int("scipy.optimize" in sys.modules), int("scipy.special" in sys.modules))
planning.minimize(lambda x: float(x[0]), [(0, 1)], budget=20, rng=0)
print(int("scipy.optimize" in sys.modules))
"""
    done = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True,
                          text=True)
    assert done.stdout.split() == ["0", "0", "1"]


def test_one_class_subclassing_scipys() -> None:
    cls = planning.OptimizeResult
    assert cls is planning.optimizers.OptimizeResult is _result.OptimizeResult
    assert cls is _result.result_class()
    assert issubclass(cls, scipy.optimize.OptimizeResult)
    assert (cls.__module__, cls.__qualname__) == ("planning.optimizers._result", "OptimizeResult")
    assert cls.evaluations_to.__qualname__ == "OptimizeResult.evaluations_to"
    assert "evaluations_to" in vars(cls)  # its own methods, not a mixin's
    assert cls.__doc__.startswith("The outcome of one optimizer run")


def test_results_are_instances_pickle_and_copy() -> None:
    res = planning.minimize(lambda x: float(x[0] ** 2), [(-1, 1)], budget=30, rng=1)
    assert type(res) is planning.OptimizeResult
    again = pickle.loads(pickle.dumps(res))
    assert type(again) is planning.OptimizeResult
    assert again.fun == res.fun
    np.testing.assert_array_equal(again.history, res.history)
    deep = copy.deepcopy(res)
    assert type(deep) is planning.OptimizeResult
    assert deep.x is not res.x
    with pytest.raises(TypeError, match="read-only"):
        res["fun"] = 0.0


def test_other_names_still_raise_attribute_error() -> None:
    with pytest.raises(AttributeError, match="no attribute 'Nope'"):
        _ = planning.optimizers.Nope
    with pytest.raises(AttributeError, match="no attribute 'Nope'"):
        _ = _result.Nope
