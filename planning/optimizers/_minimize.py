"""The front ends: :func:`minimize` (one run) and :func:`minimize_many` (R runs in lock step)."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from planning._checks import check_count
from planning.errors import InvalidOption, UnknownMethod
from planning.optimizers._base import Optimizer
from planning.optimizers._registry import get_optimizer
from planning.optimizers._result import OptimizeResult

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["minimize", "minimize_many"]


def _check_front_end(method: str | type[Optimizer], budget: Any) -> type[Optimizer]:
    """The optimizer class, after checking that the run has a budget (else it never ends)."""
    cls = get_optimizer(method)
    if getattr(cls, "samples_paths", False):
        msg = (f"method {cls.name!r} is a study baseline that samples paths (no parameters "
               f"to optimise); use it in planning.Study")
        raise UnknownMethod(msg)
    if budget is None:
        msg = ("budget is None: minimize runs until the budget is used, so it needs an integer "
               ">= 1 (an Optimizer without budget is for ask/tell loops that stop themselves)")
        raise InvalidOption(msg)
    check_count("budget", budget, 1, InvalidOption)
    return cls


def minimize(
    func: Callable[..., Any],
    bounds: Any,
    *,
    method: str | type[Optimizer],
    budget: int,
    x0: ArrayLike | None = None,
    args: tuple[Any, ...] = (),
    tol: float | None = None,
    popsize: int = 10,
    rng: Any = None,
    vectorized: bool = False,
    callback: Callable[[OptimizeResult], Any] | None = None,
    preset: str | None = None,
    **options: Any,
) -> OptimizeResult:
    """Minimise ``func`` over the box ``bounds`` with at most ``budget`` evaluations.

    Runs the ask/evaluate/tell loop of the optimizer ``method`` (:meth:`Optimizer.optimize`)
    until its budget is used (the last batch cut to fit), its convergence test passes
    (``tol``) or ``callback`` stops it. The arguments read as those of
    :func:`scipy.optimize.minimize` and :func:`scipy.optimize.differential_evolution`.

    Parameters
    ----------
    func : callable
        ``func(x, *args) -> float`` for ``x`` of shape (D,); with ``vectorized=True``,
        ``func(X, *args) -> (n,)`` for ``X`` of shape (n, D).
    bounds : array_like of shape (D, 2) or (2, D), or scipy.optimize.Bounds
        ``(low, high)`` per dimension (see :func:`~planning.optimizers.parse_bounds`); no
        point outside is ever evaluated.
    method : str or Optimizer subclass
        A name of :data:`planning.OPTIMIZERS`.
    budget : int
        Maximum number of evaluations.
    x0 : array_like, shape (D,), optional
        A guess: it replaces the first member of the initial population (scipy's
        ``differential_evolution`` rule), so it is the first point evaluated.
    args : tuple, optional
        Extra arguments passed to ``func``.
    tol : float, optional
        Stop once the population's values satisfy ``std(f) <= tol * |mean(f)|`` after a
        generation (scipy's ``differential_evolution`` test); default: no test.
    popsize : int, default 10
        Population size (the paper's value).
    rng : int, SeedSequence, Generator or None
        Seed; the same seed gives the same trajectory bit for bit.
    vectorized : bool, default False
        Whether ``func`` takes a whole batch.
    callback : callable or None
        Called after each told batch with the result so far; returning True or raising
        :class:`StopIteration` stops the run.
    preset : str or None
        ``"paper"`` for the paper's settings (see :data:`planning.optimizers.PRESETS`).
    **options
        Options of the method (``method`` class's ``all_defaults()``).

    Returns
    -------
    OptimizeResult
        ``success``, ``status`` and ``message`` say why the run stopped: status 0 converged
        (``tol``; ``success`` True), 1 budget used, 2 stopped by the callback.

    Raises
    ------
    UnknownMethod
        For an unknown method (the message lists the valid ones) or the abstract base class.
    InvalidOption
        For an unknown option or a bad value (the message lists the valid options), or a
        budget that is not an integer >= 1 (``None`` included: the run would never end).
    InvalidBounds
        For bad bounds or an ``x0`` outside them.
    ObjectiveValueError
        If ``func`` returns something other than a real number (a bool, a str, ``None``, ...);
        NaN is accepted and counts as +inf.
    AskTellError
        If a vectorised ``func`` returns an array of the wrong shape.

    Examples
    --------
    >>> res = minimize(lambda x: float((x[0] - 0.3) ** 2), [(0, 1)], method="sade",
    ...                budget=500, rng=0)
    >>> bool(abs(res.x[0] - 0.3) < 1e-3), res.nfev, res.history.shape, res.status
    (True, 500, (500,), 1)
    >>> res = minimize(lambda x, c: float((x[0] - c) ** 2), [(0, 1)], method="sade",
    ...                budget=5000, args=(0.3,), tol=1e-3, x0=[0.5], rng=0)
    >>> res.success, res["status"], res.nfev < 5000
    (True, 0, True)
    """
    cls = _check_front_end(method, budget)
    opt = cls(bounds, popsize=popsize, budget=budget, rng=rng, preset=preset, x0=x0, tol=tol,
              **options)
    return opt.optimize(func, args=args, vectorized=vectorized, callback=callback)


def minimize_many(
    func: Callable[..., Any],
    bounds: ArrayLike,
    *,
    method: str | type[Optimizer],
    runs: int,
    budget: int,
    rng: Any = None,
    popsize: int = 10,
    vectorized: bool = True,
    preset: str | None = None,
    **options: Any,
) -> tuple[OptimizeResult, ...]:
    """Run ``runs`` independent minimisations in lock step, one objective call per batch.

    Each ask builds the candidates of all runs, shape (R, n, D); they are evaluated in one call
    ``func(X)`` with ``X`` of shape (R * n, D) (``vectorized=True``), which is what makes many
    short runs fast. Run ``r`` is identical, bit for bit, to
    ``minimize(..., rng=numpy.random.SeedSequence(rng).spawn(runs)[r])``.

    Parameters
    ----------
    func : callable
        ``func(X) -> (m,)`` for ``X`` of shape (m, D); with ``vectorized=False``,
        ``func(x) -> float`` per point.
    bounds, method, budget, popsize, preset, **options
        As in :func:`minimize`; ``budget`` is per run.
    runs : int
        Number of independent runs R.
    rng : int, SeedSequence, Generator or None
        Root seed; run seeds are ``SeedSequence(rng).spawn(runs)``.
    vectorized : bool, default True

    Returns
    -------
    tuple of OptimizeResult
        One per run, in the order of the spawned seeds.

    Raises
    ------
    UnknownMethod, InvalidOption
        As :func:`minimize`.

    Examples
    --------
    >>> import numpy as np
    >>> sphere = lambda X: (X**2).sum(axis=1)
    >>> many = minimize_many(sphere, [(-5, 5)], method="derand", runs=3, budget=200, rng=4)
    >>> seeds = np.random.SeedSequence(4).spawn(3)
    >>> one = minimize(sphere, [(-5, 5)], method="derand", budget=200, rng=seeds[2],
    ...                vectorized=True)
    >>> bool(np.array_equal(many[2].history, one.history)), many[2].fun == one.fun
    (True, True)
    """
    cls = _check_front_end(method, budget)
    check_count("runs", runs, 1, InvalidOption)  # runs=None would mean one unbatched run
    opt = cls(bounds, popsize=popsize, budget=budget, rng=rng, runs=runs, preset=preset,
              **options)
    return opt.optimize(func, vectorized=vectorized)
