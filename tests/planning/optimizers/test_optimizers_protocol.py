"""The ask/tell protocol, the front ends, options, budget, bounds and reproducibility."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planning import OPTIMIZERS, PRESETS, OptimizeResult, minimize, minimize_many
from planning.optimizers import (
    BOUND_HANDLING,
    AskTellError,
    InvalidBounds,
    InvalidOption,
    UnknownMethod,
    get_optimizer,
)

NAMES = list(OPTIMIZERS)


def sphere(x: np.ndarray) -> np.ndarray:
    return np.sum(np.asarray(x) ** 2, axis=-1)


def test_every_registered_class_is_named_and_documented() -> None:
    for name, cls in OPTIMIZERS.items():
        assert cls.name == name
        assert get_optimizer(cls) is cls
        assert cls.__doc__ and "Examples" in cls.__doc__


def test_unknown_method_lists_the_valid_ones() -> None:
    with pytest.raises(UnknownMethod) as info:
        minimize(sphere, [(0, 1)], method="cmaes", budget=10)
    assert isinstance(info.value, ValueError)
    for name in NAMES:
        assert name in str(info.value)


@pytest.mark.parametrize("name", NAMES)
def test_unknown_option_lists_the_valid_ones(name: str) -> None:
    with pytest.raises(InvalidOption) as info:
        minimize(sphere, [(0, 1)], method=name, budget=10, nonsense=1)
    message = str(info.value)
    assert "'nonsense'" in message
    for option in get_optimizer(name).all_defaults():
        assert option in message


@pytest.mark.parametrize(
    ("method", "options"),
    [
        ("derand", {"F": -0.5}),
        ("derand", {"CR": 1.5}),
        ("derand", {"bound_handling": "wrap"}),
        ("debest", {"acceptance": "="}),
        ("pso", {"synchronous": "yes"}),
        ("pso", {"vmax": 0.0}),
        ("pso", {"bound_velocity": "flip"}),
        ("pso", {"constriction": 1}),
        ("rbde", {"beta": 2.5}),
        ("rbde", {"ranked": "none"}),
        ("sade", {"learning_period": 0}),
        ("psosp", {"radius": -1.0}),
        ("psosp", {"pmax": 2.5}),
        ("sade", {"f_mean": np.inf}),
        ("psofer", {"chi": 1.5}),
    ],
)
def test_bad_option_values_are_rejected(method: str, options: dict) -> None:
    with pytest.raises(InvalidOption):
        minimize(sphere, [(0, 1)], method=method, budget=10, **options)


def test_bad_popsize_budget_preset_and_bounds() -> None:
    with pytest.raises(InvalidOption, match="popsize"):
        minimize(sphere, [(0, 1)], method="sade", budget=10, popsize=5)
    with pytest.raises(InvalidOption, match="budget"):
        minimize(sphere, [(0, 1)], method="pso", budget=0)
    with pytest.raises(InvalidOption, match="paper"):
        minimize(sphere, [(0, 1)], method="pso", budget=10, preset="thesis")
    for bounds in ([(0, 0)], [(0, np.inf)], [], [[0, 1, 2]], "abc"):
        with pytest.raises(InvalidBounds):
            minimize(sphere, bounds, method="pso", budget=10)


def test_paper_preset_sets_the_papers_values_and_explicit_options_win() -> None:
    pso = get_optimizer("pso")([(0, 1)], preset="paper")
    assert (pso.options["omega"], pso.options["c1"], pso.options["c2"]) == (0.7, 2.05, 2.05)
    for name in ("debest", "derand", "desim", "rbde"):
        opt = get_optimizer(name)([(0, 1)], preset="paper")
        assert (opt.options["F"], opt.options["CR"]) == (0.7, 0.5)
    assert get_optimizer("rbde")([(0, 1)], preset="paper").options["beta"] == 2.0
    assert get_optimizer("derand")([(0, 1)], preset="paper", F=0.3).options["F"] == 0.3
    assert get_optimizer("derand")([(0, 1)]).options["F"] == 0.5
    assert set(PRESETS["paper"]) == set(NAMES)
    for name, values in PRESETS["paper"].items():
        assert set(values) <= set(get_optimizer(name).all_defaults())


def test_ask_tell_misuse_is_reported() -> None:
    opt = get_optimizer("derand")([(0, 1)], popsize=5, budget=5, rng=0)
    with pytest.raises(AskTellError):
        opt.tell(np.zeros((5, 1)), np.zeros(5))
    with pytest.raises(AskTellError):
        _ = opt.result
    x = opt.ask()
    with pytest.raises(AskTellError):
        opt.ask()
    with pytest.raises(AskTellError):
        opt.tell(x + 1e-3, sphere(x))
    with pytest.raises(AskTellError):
        opt.tell(x, sphere(x)[:4])
    opt.tell(x, sphere(x))
    assert opt.stop() == {"budget": 5}
    with pytest.raises(AskTellError):
        opt.ask()


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("budget", [3, 23, 101])
def test_budget_is_never_exceeded_and_history_is_best_so_far(name: str, budget: int) -> None:
    calls = []

    def value(x: np.ndarray) -> float:
        return float(sphere(x) + np.sin(7 * x).sum())

    def func(x: np.ndarray) -> float:
        calls.append(x.copy())
        return value(x)

    res = minimize(func, [(-2, 2), (-1, 3)], method=name, budget=budget, rng=5)
    values = np.array([value(x) for x in calls])
    assert len(calls) == budget == res.nfev
    assert res.history.shape == (budget,)
    np.testing.assert_array_equal(res.history, np.minimum.accumulate(values))
    assert res.fun == res.history[-1] == value(res.x)
    assert not res.success and res.status == 1 and "budget" in res.message  # scipy: maxfev


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("rule", BOUND_HANDLING)
def test_no_point_outside_the_bounds_is_ever_evaluated(name: str, rule: str) -> None:
    low, high = np.array([-1.0, 0.0, 10.0]), np.array([1.0, 1e-3, 12.0])
    seen = []

    def corner(X: np.ndarray) -> np.ndarray:  # optimum at a corner: pushes members out
        seen.append(X.copy())
        return -X[:, 0] + X[:, 1] - 3 * X[:, 2]

    minimize_many(corner, np.column_stack([low, high]), method=name, runs=2, budget=300,
                  rng=1, bound_handling=rule)
    pts = np.concatenate(seen)
    assert pts.shape == (600, 3)
    assert np.all(pts >= low) and np.all(pts <= high)


@pytest.mark.parametrize("name", NAMES)
def test_same_seed_same_trajectory_bit_for_bit(name: str) -> None:
    def run(seed: int) -> OptimizeResult:
        return minimize(sphere, [(-3, 3), (-3, 3)], method=name, budget=200, rng=seed)

    a, b, c = run(11), run(11), run(12)
    np.testing.assert_array_equal(a.history, b.history)
    np.testing.assert_array_equal(a.x, b.x)
    assert not np.array_equal(a.history, c.history)


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize(("dim", "synchronous"), [(1, True), (3, True), (2, False)])
def test_minimize_many_equals_separate_runs_with_spawned_seeds(
    name: str, dim: int, synchronous: bool
) -> None:
    bounds = [(-2.0, 3.0)] * dim
    runs, budget, seed = 3, 97, 2026
    many = minimize_many(sphere, bounds, method=name, runs=runs, budget=budget, rng=seed,
                         synchronous=synchronous)
    seeds = np.random.SeedSequence(seed).spawn(runs)
    for res, child in zip(many, seeds):
        one = minimize(sphere, bounds, method=name, budget=budget, rng=child,
                       synchronous=synchronous)
        np.testing.assert_array_equal(res.history, one.history)
        np.testing.assert_array_equal(res.x, one.x)
        assert (res.nfev, res.nit) == (one.nfev, one.nit)


def test_minimize_many_calls_the_objective_once_per_batch() -> None:
    shapes = []

    def func(X: np.ndarray) -> np.ndarray:
        shapes.append(X.shape)
        return sphere(X)

    many = minimize_many(func, [(0, 1)], method="derand", runs=4, budget=25, rng=0)
    assert shapes == [(40, 1), (40, 1), (20, 1)]
    scalar = minimize_many(lambda x: float(sphere(x)), [(0, 1)], method="derand", runs=4,
                           budget=25, rng=0, vectorized=False)
    for a, b in zip(many, scalar):
        np.testing.assert_array_equal(a.history, b.history)


def test_asynchronous_mode_asks_one_point_at_a_time() -> None:
    opt = get_optimizer("pso")([(0, 1)], popsize=4, budget=9, rng=0, synchronous=False)
    sizes = []
    while not opt.stop():
        x = opt.ask()
        sizes.append(len(x))
        opt.tell(x, sphere(x))
    assert sizes == [4, 1, 1, 1, 1, 1]
    assert opt.nit == 1


def test_callback_can_stop_the_run_and_nan_counts_as_infinity() -> None:
    seen = []

    def callback(res: OptimizeResult) -> bool:
        seen.append(res.nfev)
        return res.nfev >= 30

    res = minimize(sphere, [(0, 1)], method="derand", budget=100, rng=0, callback=callback)
    assert seen == [10, 20, 30] and res.nfev == 30 and res.message == "stopped by the callback"
    nan_res = minimize(lambda x: np.nan if x[0] > 0.5 else float(x[0]), [(0, 1)],
                       method="derand", budget=50, rng=0)
    assert np.isfinite(nan_res.fun) and nan_res.x[0] <= 0.5


def test_result_is_frozen() -> None:
    res = minimize(sphere, [(0, 1)], method="pso", budget=10, rng=0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.fun = 1.0  # type: ignore[misc]
