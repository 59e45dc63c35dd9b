"""Per-evaluation overhead of the ten optimizers against scipy and mealpy.

Setting of the paper's study: a trivial 1-D objective, population 10, budget 1000 evaluations.
Ours: :func:`planning.minimize_many` over 20 lock-step runs (one vectorised objective call per
batch of 20 x 10 points) and :func:`planning.minimize` for one run (one Python call per point).
Baselines, measured in the same process: scipy's ``differential_evolution`` (rand1bin,
``init="random"``, ``polish=False``, ``tol=0``; the same 1000 evaluations, a scalar objective)
and, where installed, mealpy's PSO / DE / SaDE (``OriginalPSO``, ``OriginalDE``, ``SADE``,
100 epochs of 10). Baselines are divided by the evaluations they actually made (scipy stops
early once its population has collapsed). Figures are microseconds per evaluation (wall time of whole runs divided by
their evaluations), medians of repeats; the ratio is baseline / ours.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import median_time, report, sized

from planning import OPTIMIZERS, minimize, minimize_many

RUNS, BUDGET, POP = sized((20, 1000, 10), (2, 40, 10))
BOUNDS = [(-5.0, 5.0)]


def trivial(X: np.ndarray) -> np.ndarray:
    return X[:, 0] * X[:, 0]


def trivial_scalar(x: np.ndarray) -> float:
    return float(x[0] * x[0])


def scipy_us_per_eval() -> float:
    from scipy.optimize import differential_evolution

    nfev = []

    def run() -> None:
        res = differential_evolution(
            trivial_scalar, BOUNDS, strategy="rand1bin", popsize=POP, mutation=0.7,
            recombination=0.5, init="random", updating="deferred", polish=False, tol=0, atol=0,
            maxiter=BUDGET // POP - 1, rng=0,
        )
        nfev.append(res.nfev)  # scipy may stop early once the population has collapsed

    seconds = median_time(run, repeat=5)
    return seconds / float(np.median(nfev)) * 1e6


def mealpy_us_per_eval() -> dict[str, float] | None:
    if importlib.util.find_spec("mealpy") is None:
        return None
    import mealpy
    from mealpy import DE, PSO, FloatVar

    count = [0]

    def counted(x: np.ndarray) -> float:
        count[0] += 1
        return float(x[0] * x[0])

    problem = {
        "obj_func": counted,
        "bounds": FloatVar(lb=[-5.0], ub=[5.0]),
        "minmax": "min",
        "log_to": None,
    }
    models = {
        "pso": lambda: PSO.OriginalPSO(epoch=BUDGET // POP, pop_size=POP, c1=2.05, c2=2.05),
        "derand": lambda: DE.OriginalDE(epoch=BUDGET // POP, pop_size=POP, wf=0.7, cr=0.5),
        "sade": lambda: DE.SADE(epoch=BUDGET // POP, pop_size=POP),
    }
    out = {}
    for name, make in models.items():
        def run(make=make) -> None:
            count[0] = 0
            make().solve(problem, seed=0)

        seconds = median_time(run, repeat=3)
        out[name] = seconds / count[0] * 1e6
    print(f"(mealpy {mealpy.__version__})")
    return out


def ours_many_us_per_eval(name: str) -> float:
    def run() -> None:
        minimize_many(trivial, BOUNDS, method=name, runs=RUNS, budget=BUDGET, rng=0,
                      popsize=POP, preset="paper")

    return median_time(run, repeat=5) / (RUNS * BUDGET) * 1e6


def ours_single_us_per_eval(name: str) -> float:
    def run() -> None:
        minimize(trivial_scalar, BOUNDS, method=name, budget=BUDGET, rng=0, popsize=POP,
                 preset="paper")

    return median_time(run, repeat=3) / BUDGET * 1e6


def main() -> None:
    scipy_fig = scipy_us_per_eval()
    mealpy_fig = mealpy_us_per_eval()
    print(f"1-D trivial objective, population {POP}, budget {BUDGET}; microseconds per evaluation")
    for name in OPTIMIZERS:
        many = ours_many_us_per_eval(name)
        report(f"{name} minimize_many ({RUNS} runs)", many, scipy_fig, unit="us/eval",
               higher_is_better=False, baseline_name="scipy DE")
        single = ours_single_us_per_eval(name)
        report(f"{name} minimize (1 run, scalar objective)", single, scipy_fig, unit="us/eval",
               higher_is_better=False, baseline_name="scipy DE")
        if mealpy_fig is None:
            if name in ("pso", "derand", "sade"):
                report(f"{name} minimize_many ({RUNS} runs)", many, None, unit="us/eval",
                       higher_is_better=False, baseline_name="mealpy")
        elif name in mealpy_fig:
            report(f"{name} minimize_many ({RUNS} runs)", many, mealpy_fig[name], unit="us/eval",
                   higher_is_better=False, baseline_name="mealpy")


if __name__ == "__main__":
    main()
