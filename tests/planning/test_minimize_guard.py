"""minimize's driver: scipy's call, and no non-finite or out-of-bounds point is ever evaluated."""

from __future__ import annotations

import copy
import pickle
from collections.abc import Iterator

import numpy as np
import pytest
import scipy.optimize
from scipy.optimize import Bounds, rosen

from planning.errors import AskTellError
from planning.optimizers import (
    InvalidBounds,
    InvalidOption,
    Optimizer,
    OptimizeResult,
    ProposalError,
    minimize,
    register_optimizer,
    unregister_optimizer,
)


def test_issue_23_huge_bounds_are_refused_before_any_evaluation() -> None:
    seen: list[np.ndarray] = []
    with pytest.raises(InvalidBounds, match="beyond"):
        minimize(lambda x: seen.append(x) or 0.0, [(-1e308, 1e308)], method="pso", budget=20)
    assert seen == []


def test_issue_23_x0_beyond_the_float_range_is_a_bounds_error() -> None:
    with pytest.raises(InvalidBounds, match="x0"):
        minimize(lambda x: 0.0, [10**400], bounds=[(0, 1)], budget=20)


def test_the_widest_accepted_bounds_give_finite_points_and_a_finite_result() -> None:
    seen: list[np.ndarray] = []
    res = minimize(lambda x: seen.append(x.copy()) or 0.0, bounds=[(-1e100, 1e100)],
                   method="pso", budget=40, rng=0, callback=lambda r: False)
    pts = np.array(seen)
    assert np.isfinite(pts).all() and (np.abs(pts) <= 1e100).all()
    assert np.isfinite(res.x).all()


class _Bad(Optimizer):
    """An optimizer whose proposals are whatever the test sets in ``proposal``."""

    name = "bad-proposals"
    proposal: object = None

    def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
        self._x, self._f = x.copy(), f.copy()

    def propose(self, idx: np.ndarray) -> np.ndarray:
        return type(self).proposal(self, idx)  # type: ignore[operator]

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
        pass

    def memory(self) -> tuple[np.ndarray, np.ndarray]:
        return self._x, self._f


@pytest.fixture
def bad() -> Iterator[type[_Bad]]:
    register_optimizer(_Bad)
    try:
        yield _Bad
    finally:
        unregister_optimizer("bad-proposals")


PROPOSALS = {
    "above": lambda self, idx: np.full((1, idx.size, 1), 2.0),
    "below": lambda self, idx: np.full((1, idx.size, 1), -0.5),
    "inf": lambda self, idx: np.full((1, idx.size, 1), np.inf),
    "nan": lambda self, idx: np.full((1, idx.size, 1), np.nan),
    "object": lambda self, idx: np.full((1, idx.size, 1), 0.5, dtype=object),
    "list": lambda self, idx: [[[0.5]] * idx.size],
    "shape": lambda self, idx: np.full((1, idx.size, 3), 0.5),
}


@pytest.mark.parametrize("kind", list(PROPOSALS))
def test_issue_23_a_registered_optimizers_bad_proposal_is_never_evaluated(
    bad: type[_Bad], kind: str,
) -> None:
    bad.proposal = PROPOSALS[kind]
    seen: list[np.ndarray] = []

    def fun(x: np.ndarray) -> float:
        seen.append(x.copy())
        return float(x[0])

    with pytest.raises(ProposalError, match="bad-proposals") as info:
        minimize(fun, bounds=[(0, 1)], method="bad-proposals", budget=30, rng=0)
    assert isinstance(info.value, AskTellError)
    assert len(seen) == 10  # the initial population only
    assert all(np.isfinite(x).all() and 0 <= x[0] <= 1 for x in seen)


def test_rounding_past_a_bound_is_clipped_onto_it(bad: type[_Bad]) -> None:
    bad.proposal = lambda self, idx: np.full((1, idx.size, 1), np.nextafter(1.0, 2.0))
    seen: list[float] = []
    minimize(lambda x: seen.append(float(x[0])) or 0.0, bounds=[(0, 1)],
             method="bad-proposals", budget=20, rng=0)
    assert max(seen) == 1.0


def test_issue_21_scipy_call_with_defaults_and_a_bounds_object() -> None:
    res = minimize(rosen, [0.0, 0.0], bounds=Bounds([-2, -2], [2, 2]), rng=0,
                   options={"maxfev": 2000})
    assert isinstance(res, scipy.optimize.OptimizeResult)
    assert res.nfev == 2000 and res.fun < 1e-2
    default = minimize(rosen, bounds=Bounds([-2, -2], [2, 2]), seed=0)
    assert default.nfev == 10 * 1001  # options["maxiter"] defaults to 1000 generations
    assert minimize(rosen, bounds=[(-2, 2)] * 2, options={"maxiter": 4}, rng=0).nfev == 50


def test_seed_and_rng_are_the_same_and_not_both() -> None:
    a = minimize(rosen, bounds=[(-2, 2)] * 2, budget=100, seed=5)
    b = minimize(rosen, bounds=[(-2, 2)] * 2, options={"maxfev": 100}, rng=5)
    np.testing.assert_array_equal(a.history, b.history)
    with pytest.raises(InvalidOption, match="once"):
        minimize(rosen, bounds=[(-2, 2)] * 2, budget=100, seed=5, rng=5)
    with pytest.raises(InvalidOption, match="once"):
        minimize(rosen, bounds=[(-2, 2)] * 2, budget=100, options={"maxfev": 100})
    with pytest.raises(InvalidOption, match="maxiter"):
        minimize(rosen, bounds=[(-2, 2)] * 2, options={"maxfev": 100, "maxiter": 3})


def test_options_carry_the_methods_options_and_bad_ones_are_refused() -> None:
    res = minimize(rosen, bounds=[(-2, 2)] * 2, method="derand",
                   options={"maxfev": 60, "popsize": 6, "F": 0.7, "disp": False}, rng=0)
    assert res.nfev == 60
    with pytest.raises(InvalidOption, match="unknown option 'inertia'"):
        minimize(rosen, bounds=[(-2, 2)] * 2, method="derand", options={"inertia": 1})
    with pytest.raises(InvalidOption, match="maxfev"):
        minimize(rosen, bounds=[(-2, 2)] * 2, options={"maxfev": True})
    with pytest.raises(InvalidOption, match="maxfev"):
        minimize(rosen, bounds=[(-2, 2)] * 2, options={"maxfev": 0})
    with pytest.raises(TypeError, match="options"):
        minimize(rosen, bounds=[(-2, 2)] * 2, options=[("maxfev", 5)])  # type: ignore[arg-type]


def test_bounds_are_required() -> None:
    with pytest.raises(InvalidBounds, match="required"):
        minimize(rosen, [0.0, 0.0])


def test_result_is_scipys_prints_like_it_with_arrays_elided_and_stays_read_only() -> None:
    res = minimize(rosen, bounds=[(-2, 2)] * 2, budget=500, rng=0)
    text = repr(res)
    assert text.splitlines()[0].strip().startswith("message:") and "..." in text
    assert len(text) < 600 and len(text.splitlines()) <= 10
    assert dict(res).keys() == set(res.keys()) >= {"x", "fun", "nfev", "history"}
    with pytest.raises(AttributeError):
        res.fun = 1.0  # type: ignore[misc]
    with pytest.raises(TypeError):
        res["fun"] = 1.0
    with pytest.raises(TypeError):
        res.update(fun=1.0)
    again = pickle.loads(pickle.dumps(res))
    assert isinstance(again, OptimizeResult) and again.fun == res.fun
    np.testing.assert_array_equal(copy.deepcopy(res).history, res.history)
