"""The front ends: :func:`minimize` (one run) and :func:`minimize_many` (R runs in lock step)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from planning._checks import brief_repr, check_count
from planning.errors import InvalidBounds, InvalidOption, UnknownMethod
from planning.optimizers._base import Optimizer
from planning.optimizers._registry import get_optimizer

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.optimizers._result import OptimizeResult

__all__ = ["DEFAULT_MAXITER", "minimize", "minimize_many"]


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


#: The default number of generations when neither ``maxfev`` nor ``maxiter`` is given
#: (scipy's ``differential_evolution`` default).
DEFAULT_MAXITER = 1000
_SCIPY_OPTIONS = ("maxfev", "maxiter", "popsize", "disp")
#: The keywords of :func:`minimize` that are about the run, not options of the method.
_RUN_KEYWORDS = ("rng", "seed", "budget", "vectorized", "preset")


def _looks_like_bounds(value: Any) -> bool:
    """Whether a second positional argument is the bounds of the older ``minimize(f, bounds)``."""
    if hasattr(value, "lb") and hasattr(value, "ub"):
        return True
    try:
        return np.ndim(value) == 2  # x0 is 1-D, bounds are (D, 2) or (2, D)
    except (TypeError, ValueError, OverflowError):
        return False


def _budget_of(options: dict[str, Any], budget: Any, popsize: int) -> int:
    """The evaluation budget from ``budget=``, ``options["maxfev"]`` or ``options["maxiter"]``."""
    given = [k for k, v in (("budget", budget), ("maxfev", options.get("maxfev"))) if v is not None]
    if len(given) == 2:
        msg = "give the budget once: budget= or options['maxfev'], not both"
        raise InvalidOption(msg)
    if budget is None:
        budget = options.get("maxfev")
    if budget is None:
        maxiter = options.get("maxiter", DEFAULT_MAXITER)
        maxiter = check_count("options['maxiter']", maxiter, 0, InvalidOption)
        return popsize * (maxiter + 1)
    if "maxiter" in options:
        msg = "give options['maxfev'] (evaluations) or options['maxiter'] (generations), not both"
        raise InvalidOption(msg)
    return check_count("budget (options['maxfev'])", budget, 1, InvalidOption)


def minimize(
    fun: Callable[..., Any],
    x0: ArrayLike | None = None,
    args: tuple[Any, ...] = (),
    method: str | type[Optimizer] = "sade",
    bounds: Any = None,
    tol: float | None = None,
    callback: Callable[[OptimizeResult], Any] | None = None,
    options: Mapping[str, Any] | None = None,
    **method_options: Any,
) -> OptimizeResult:
    """Minimise ``fun`` over the box ``bounds``: :func:`scipy.optimize.minimize`'s call.

    Runs the ask/evaluate/tell loop of the optimizer ``method`` (:meth:`Optimizer.optimize`)
    until its budget is used (the last batch cut to fit), its convergence test passes
    (``tol``) or ``callback`` stops it. The arguments are those of
    :func:`scipy.optimize.minimize` (``minimize(rosen, x0, bounds=Bounds(...))`` works as
    written for scipy), ``seed`` as in :func:`scipy.optimize.differential_evolution`.

    No point outside the bounds, and no non-finite point, is ever evaluated or returned,
    whatever the optimizer (a registered one of a user included) proposes: the driver checks
    every proposal and raises :class:`~planning.errors.ProposalError`, naming the optimizer,
    for a point that is not a finite float inside the box. Bounds whose width ``high - low``
    overflows the float range are refused (:class:`~planning.errors.InvalidBounds`).

    Parameters
    ----------
    fun : callable
        ``fun(x, *args) -> float`` for ``x`` of shape (D,); with ``vectorized=True``,
        ``fun(X, *args) -> (n,)`` for ``X`` of shape (n, D).
    x0 : array_like, shape (D,), optional
        A guess: it replaces the first member of the initial population (scipy's
        ``differential_evolution`` rule), so it is the first point evaluated. For the older
        call ``minimize(fun, bounds, ...)``, a second positional argument of shape (D, 2) or
        (2, D), or a :class:`scipy.optimize.Bounds`, is read as ``bounds`` when ``bounds`` is
        not given (an ``x0`` is one-dimensional, so the two never mix up).
    args : tuple, optional
        Extra arguments passed to ``fun``.
    method : str or Optimizer subclass, default "sade"
        A name of :data:`planning.OPTIMIZERS`.
    bounds : array_like of shape (D, 2) or (2, D), or scipy.optimize.Bounds
        ``(low, high)`` per dimension (see :func:`~planning.optimizers.parse_bounds`);
        required: the optimizers search a box.
    tol : float, optional
        Stop once the population's values satisfy ``std(f) <= tol * |mean(f)|`` after a
        generation (scipy's ``differential_evolution`` test); default: no test.
    callback : callable or None
        Called after each told batch with the result so far; returning True or raising
        :class:`StopIteration` stops the run.
    options : dict, optional
        scipy's options: ``maxfev`` (the budget: maximum number of evaluations),
        ``maxiter`` (generations after the initial population, so the budget is
        ``popsize * (maxiter + 1)``; default :data:`DEFAULT_MAXITER` when neither is given),
        ``popsize`` (default 10, the paper's value), ``disp`` (accepted, ignored); any other
        key is an option of the method (``method`` class's ``all_defaults()``).
    **method_options
        The keywords of the run, which are not options of a method:

        - ``rng`` (int, SeedSequence, Generator or None): the seed; the same seed gives the
          same trajectory bit for bit;
        - ``seed``: scipy's older name of ``rng`` (give one of the two);
        - ``budget`` (int): the same as ``options["maxfev"]`` (give one of the two);
        - ``vectorized`` (bool, default False): whether ``fun`` takes a whole batch;
        - ``preset`` (str or None): ``"paper"`` for the paper's settings (see
          :data:`planning.optimizers.PRESETS`);

        and the options of the method, and ``popsize``, as keywords (the same as putting
        them in ``options``).

    Returns
    -------
    OptimizeResult
        A :class:`scipy.optimize.OptimizeResult`; ``success``, ``status`` and ``message``
        say why the run stopped: status 0 converged (``tol``; ``success`` True), 1 budget
        used, 2 stopped by the callback.

    Raises
    ------
    UnknownMethod
        For an unknown method (the message lists the valid ones) or the abstract base class.
    InvalidOption
        For an unknown option or a bad value (the message lists the valid options), a
        budget that is not an integer >= 1, or a budget or seed given twice.
    InvalidBounds
        For missing or bad bounds or an ``x0`` outside them.
    ObjectiveValueError
        If ``fun`` returns something other than a real number (a bool, a str, ``None``, ...);
        NaN is accepted and counts as +inf.
    AskTellError
        If a vectorised ``fun`` returns an array of the wrong shape;
        :class:`~planning.errors.ProposalError` if the optimizer proposes a point that is not
        finite and in the bounds.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.optimize import Bounds, rosen
    >>> res = minimize(rosen, [0.5, 0.5], bounds=Bounds([-2, -2], [2, 2]),
    ...                options={"maxfev": 3000}, rng=0)
    >>> bool(res.fun < 1e-2), res.nfev, res.status
    (True, 3000, 1)
    >>> res = minimize(lambda x: float((x[0] - 0.3) ** 2), bounds=[(0, 1)], method="pso",
    ...                budget=500, seed=0)
    >>> bool(abs(res.x[0] - 0.3) < 1e-3), res.nfev, res.history.shape
    (True, 500, (500,))
    >>> res = minimize(lambda x, c: float((x[0] - c) ** 2), [0.5], args=(0.3,),
    ...                bounds=[(0, 1)], tol=1e-3, options={"maxiter": 500}, rng=0)
    >>> res.success, res["status"], res.nfev < 5010
    (True, 0, True)
    """
    run = {key: method_options.pop(key, None) for key in _RUN_KEYWORDS}
    rng, seed, budget, preset = run["rng"], run["seed"], run["budget"], run["preset"]
    vectorized = run["vectorized"]  # None: not vectorised
    if bounds is None and x0 is not None and _looks_like_bounds(x0):
        x0, bounds = None, x0
    if bounds is None:
        msg = ("bounds are required: the optimizers search a box; pass bounds=[(low, high), "
               "...] or a scipy.optimize.Bounds")
        raise InvalidBounds(msg)
    if seed is not None:
        if rng is not None:
            msg = "give the seed once: rng= or seed=, not both"
            raise InvalidOption(msg)
        rng = seed
    if options is None:
        options = {}
    if not isinstance(options, Mapping):
        msg = f"options must be a dict, got {brief_repr(options)}"
        raise TypeError(msg)
    options = dict(options)
    for key in options:
        if not isinstance(key, str):
            msg = f"the keys of options must be str, got {key!r}"
            raise InvalidOption(msg)
    twice = sorted(set(options) & set(method_options))
    if twice:
        msg = f"option {twice[0]!r} given twice, in options and as a keyword"
        raise InvalidOption(msg)
    options.update(method_options)
    popsize = check_count("popsize", options.get("popsize", 10), 1, InvalidOption)
    total = _budget_of(options, budget, popsize)
    cls = _check_front_end(method, total)
    rest = {k: v for k, v in options.items() if k not in _SCIPY_OPTIONS}
    opt = cls(bounds, popsize=popsize, budget=total, rng=rng, preset=preset, x0=x0, tol=tol,
              **rest)
    return opt.optimize(fun, args=args, vectorized=vectorized, callback=callback)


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
    bounds, method, budget, popsize
        As in :func:`minimize`; ``budget`` is per run.
    **options
        ``preset`` and the options of the method, as in :func:`minimize`.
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
    opt = cls(bounds, popsize=popsize, budget=budget, rng=rng, runs=runs, **options)
    return opt.optimize(func, vectorized=vectorized)
