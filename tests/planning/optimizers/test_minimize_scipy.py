"""minimize reads as scipy's: x0, args, tol, Bounds and (2, D) arrays, StopIteration, status, keys."""

import numpy as np
import pytest
from scipy.optimize import Bounds

from planning.optimizers import (
    OPTIMIZERS,
    DERand,
    InvalidBounds,
    OptimizeResult,
    minimize,
    minimize_many,
    run_lockstep,
)


def sphere(x: np.ndarray) -> float:
    return float((x**2).sum())


@pytest.mark.parametrize("name", list(OPTIMIZERS))
def test_x0_is_the_first_point_and_leaves_the_rest_of_the_stream(name: str) -> None:
    seen: list[list[np.ndarray]] = [[], []]
    for k, x0 in enumerate([None, [0.25, -0.5]]):
        def func(x: np.ndarray, k: int = k) -> float:
            seen[k].append(x.copy())
            return sphere(x)

        minimize(func, [(-1, 1), (-1, 1)], method=name, budget=10, rng=3, x0=x0)
    np.testing.assert_array_equal(seen[1][0], [0.25, -0.5])
    np.testing.assert_array_equal(np.array(seen[1][1:]), np.array(seen[0][1:]))


def test_x0_outside_the_bounds_or_of_the_wrong_shape_is_refused() -> None:
    with pytest.raises(InvalidBounds, match="outside the bounds"):
        minimize(sphere, [(0, 1)], method="pso", budget=10, x0=[2.0])
    with pytest.raises(InvalidBounds, match=r"shape \(1,\)"):
        minimize(sphere, [(0, 1)], method="pso", budget=10, x0=[0.5, 0.5])


def test_args_are_passed_to_func_also_vectorised() -> None:
    res = minimize(lambda x, c: float((x[0] - c) ** 2), [(0, 1)], method="derand",
                   budget=300, args=(0.7,), rng=0)
    vec = minimize(lambda X, c: (X[:, 0] - c) ** 2, [(0, 1)], method="derand", budget=300,
                   args=(0.7,), rng=0, vectorized=True)
    assert abs(res.x[0] - 0.7) < 1e-3 and res.fun == vec.fun


@pytest.mark.parametrize("name", ["derand", "sade", "pso"])
def test_tol_stops_a_converged_run_with_success(name: str) -> None:
    res = minimize(lambda x: 1.0 + sphere(x), [(-1, 1)], method=name, budget=20000,
                   tol=1e-6, rng=1)
    assert res.success and res.status == 0 and "converged" in res.message
    assert res.nfev < 20000 and res.nfev % 10 == 0  # after a complete generation
    assert res.fun < 1.0 + 1e-4


def test_without_tol_the_budget_ends_the_run_as_scipy_maxfev() -> None:
    res = minimize(sphere, [(-1, 1)], method="derand", budget=50, rng=1)
    assert not res.success and res.status == 1 and "budget" in res.message


def test_bounds_object_and_rows_low_high_mean_the_same_box() -> None:
    pairs = [(-1, 1), (0, 2), (3, 4)]
    ref = minimize(sphere, pairs, method="sade", budget=100, rng=2)
    for bounds in (Bounds([-1, 0, 3], [1, 2, 4]), np.array(pairs).T):
        res = minimize(sphere, bounds, method="sade", budget=100, rng=2)
        np.testing.assert_array_equal(res.history, ref.history)
    one = minimize(sphere, Bounds(0.0, 1.0), method="pso", budget=20, rng=0)
    assert one.x.shape == (1,)
    with pytest.raises(InvalidBounds, match=r"shape \(D, 2\) or \(2, D\)"):
        minimize(sphere, np.zeros((3, 3)), method="pso", budget=20)


def test_callback_raising_stop_iteration_stops_the_run() -> None:
    def callback(res: OptimizeResult) -> None:
        if res.nfev >= 20:
            raise StopIteration

    res = minimize(sphere, [(0, 1)], method="derand", budget=100, rng=0, callback=callback)
    assert res.nfev == 20 and res.status == 2 and not res.success
    assert res.message == "stopped by the callback"


def test_result_has_attribute_and_key_access() -> None:
    res = minimize(sphere, [(0, 1)], method="pso", budget=20, rng=0)
    assert res["fun"] == res.fun and res["x"] is res.x and "nfev" in res and "jac" not in res
    assert set(res.keys()) >= {"x", "fun", "nfev", "nit", "success", "status", "message"}
    assert dict(res)["status"] == 1 and res.get("jac") is None
    with pytest.raises(KeyError):
        res["jac"]


def test_run_lockstep_equals_separate_runs_and_minimize_many() -> None:
    def evaluate(active, asked):
        return [(x**2).sum(axis=-1) for x in asked]

    opts = [DERand([(-1, 1)], budget=b, rng=s) for b, s in [(35, 1), (60, 2)]]
    run_lockstep(opts, evaluate)
    for opt, (b, s) in zip(opts, [(35, 1), (60, 2)], strict=True):
        alone = minimize(sphere, [(-1, 1)], method="derand", budget=b, rng=s)
        np.testing.assert_array_equal(opt.result.history, alone.history)
    many = minimize_many(lambda X: (X**2).sum(axis=1), [(-1, 1)], method="derand", runs=2,
                         budget=40, rng=7)
    seeds = np.random.SeedSequence(7).spawn(2)
    assert many[1].fun == minimize(sphere, [(-1, 1)], method="derand", budget=40,
                                   rng=seeds[1]).fun
