"""The ask/tell base class: batched state, budget, best-so-far history and options.

Every optimizer keeps its state in arrays with a leading *run* axis of length ``R`` and draws its
random numbers run by run, each run from its own :class:`numpy.random.Generator`, in a fixed
order and amount. One :meth:`Optimizer.ask` therefore builds the candidates of all runs at once,
and a batch of ``R`` runs reproduces, bit for bit, ``R`` separate runs with the same seeds.

A subclass implements four hooks (public methods, overridden by the subclass):

- ``init_state(x, f)``: store the evaluated initial population;
- ``propose(idx) -> (R, n, D)``: the candidates of the targets ``idx`` (all of them in a
  synchronous generation, one at a time otherwise), built from the current state;
- ``accept(idx, x, f)``: the selection after their evaluation;
- ``memory() -> ((R, S, D), (R, S))``: the current points and values;

and optionally ``initial_positions() -> (R, S, D)`` (uniform in the box by default),
``configure()`` (check the options, derive constants; it also runs in
:meth:`Optimizer.check_options`, on an instance without state), ``allocate_state()`` (the arrays
kept from the start) and ``end_generation()`` (bookkeeping
once per generation). It reads the box through :attr:`Optimizer.low`, :attr:`Optimizer.high`,
:attr:`Optimizer.width` and :attr:`Optimizer.bounds`, and draws its random numbers with
:meth:`Optimizer.random`, :meth:`Optimizer.normal` and :meth:`Optimizer.integers`.

The underscore names of planning 0.1 (``_propose``, ``_init_state``, ``_accept``, ``_memory``,
``_initial_positions``, ``_configure``, ``_end_generation``, ``_random``, ``_normal``,
``_integers``: :data:`LEGACY_HOOKS`) still work until 0.3.0, with a :class:`DeprecationWarning`:
a subclass that defines one warns when it is defined, a call of one warns when it is made.

The ask/evaluate/tell loop is written once, in :func:`run_lockstep` (several optimizers
advanced together, as the study does) and :meth:`Optimizer.optimize` (one optimizer, what
:func:`~planning.minimize` and :func:`~planning.minimize_many` call), after pycma's
``OOOptimizer.optimize``.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from catalan.checks import checked_rng, checked_seed
from planning._checks import (
    brief_repr,
    check_choice,
    check_count,
    check_real_number,
    check_values,
)
from planning.errors import AskTellError, InvalidBounds, InvalidOption, ProposalError
from planning.optimizers._bounds import BOUND_HANDLING, parse_bounds
from planning.optimizers._result import result_class

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.optimizers._result import OptimizeResult

__all__ = ["LEGACY_HOOKS", "Optimizer", "run_lockstep", "spawn_generators"]

ACCEPTANCE = ("<=", "<")


_UNIT_BOX = (np.zeros(1), np.ones(1), np.ones(1))  # check_options' box (low, high, width)
for _bound in _UNIT_BOX:
    _bound.flags.writeable = False


def spawn_generators(rng: Any, runs: int | None) -> list[np.random.Generator]:
    """Return the generators of the runs: ``rng`` itself for one run, else spawned children.

    For ``runs = R`` the seeds are ``numpy.random.SeedSequence(rng).spawn(R)`` (a
    :class:`~numpy.random.Generator` is spawned with its own ``spawn``), so run ``r`` of a batch
    equals a single run with ``rng=SeedSequence(rng).spawn(R)[r]``.

    Examples
    --------
    >>> a = spawn_generators(7, 3)[1].random()
    >>> b = np.random.default_rng(np.random.SeedSequence(7).spawn(3)[1]).random()
    >>> a == b
    True
    """
    if runs is None:
        return [checked_rng(rng)]
    if isinstance(rng, np.random.Generator):
        return list(rng.spawn(runs))
    seq = checked_seed(rng)
    return [np.random.default_rng(child) for child in seq.spawn(runs)]


class Optimizer:
    """Base class of the ask/tell optimizers (minimisation in a box).

    Parameters
    ----------
    bounds : array_like, shape (D, 2)
        ``(low, high)`` per dimension.
    popsize : int, default 10
        Population (swarm) size ``S``.
    budget : int or None
        Maximum number of evaluations; the last batch is cut to fit. ``None``: no limit.
    rng : int, SeedSequence, Generator or None
        Seed of the run, or of the runs (see :func:`spawn_generators`).
    runs : int or None
        ``None``: one run, arrays without run axis (``ask() -> (S, D)``). An integer ``R``:
        ``R`` independent runs advanced in lock step (``ask() -> (R, S, D)``).
    preset : str or None
        A named set of options of the class (``"paper"``), see :attr:`presets`.
    x0 : array_like, shape (D,) or (R, D), optional
        A guess that replaces the first member of the initial population (of every run, or
        row ``r`` for run ``r``), as scipy's ``differential_evolution`` does; the random
        stream is unchanged (the member is drawn, then replaced).
    tol : float, optional
        Convergence test (scipy's ``differential_evolution`` rule): after a complete
        generation, stop once the memory's values satisfy ``std(f) <= tol * |mean(f)|``
        (all finite; for ``runs=R``, in every run). ``None`` (default): no test, the budget
        alone ends the run.
    **options
        Algorithm options, see the class's ``defaults``; every optimizer also has
        ``synchronous`` (default True: generational updates, candidates asked in batches of
        ``S``; False: one candidate per ask, the state updated after each evaluation).

    Raises
    ------
    InvalidOption
        For an unknown option (the message lists the valid ones), a bad value or preset.
    InvalidBounds
        For bad bounds, or an ``x0`` outside them.

    Notes
    -----
    Protocol: ``ask()`` returns the points to evaluate; ``tell(x, f)`` takes them back with
    their values (NaN counts as +inf); ``stop()`` returns a dict of the stopping criteria met
    (empty: go on); ``result`` is the :class:`OptimizeResult` so far (a tuple of them for
    ``runs=R``); ``population`` is the current memory.

    Examples
    --------
    The loop :func:`~planning.minimize_many` runs, for three runs in lock step:

    >>> from planning.optimizers import SaDE
    >>> opt = SaDE([(-2, 2), (-2, 2)], budget=200, rng=1, runs=3)
    >>> while not opt.stop():
    ...     x = opt.ask()                      # (3, 10, 2)
    ...     opt.tell(x, (x**2).sum(axis=-1))   # (3, 10)
    >>> [res.nfev for res in opt.result], opt.population[0].shape
    ([200, 200, 200], (3, 10, 2))
    """

    #: Registry name.
    name: ClassVar[str] = ""
    #: The option names and their defaults (reference defaults unless said otherwise).
    defaults: ClassVar[Mapping[str, Any]] = MappingProxyType({})
    #: Smallest population the algorithm can work with.
    min_popsize: ClassVar[int] = 1
    #: Named sets of options, ``presets[preset]`` the options it overrides (explicit options
    #: override a preset). ``"paper"`` holds the settings of the paper's study; a class that
    #: does not set it takes its defaults for it. :data:`planning.PRESETS` is derived from
    #: these.
    presets: ClassVar[Mapping[str, Mapping[str, Any]]] = MappingProxyType(
        {"paper": MappingProxyType({})})

    def __init__(
        self,
        bounds: ArrayLike,
        *,
        popsize: int = 10,
        budget: int | None = None,
        rng: Any = None,
        runs: int | None = None,
        preset: str | None = None,
        x0: ArrayLike | None = None,
        tol: float | None = None,
        **options: Any,
    ) -> None:
        self._set_box(*parse_bounds(bounds))
        self._popsize = check_count("popsize", popsize, self.min_popsize, InvalidOption)
        self._budget = None if budget is None else check_count("budget", budget, 1, InvalidOption)
        self._batched = runs is not None
        self._runs = 1 if runs is None else check_count("runs", runs, 1, InvalidOption)
        self._rngs = spawn_generators(rng, runs)
        self._x0 = None if x0 is None else self._check_x0(x0)
        self._tol = None if tol is None else self._number({"tol": tol}, "tol", 0.0)
        self._converged = False
        self._halted: dict[str, Any] = {}
        self._options = self._resolve_options(preset, options)
        self.configure()
        self.allocate_state()
        self._pending: tuple[np.ndarray, np.ndarray] | None = None
        self._started = False
        self._cursor = 0
        self._nfev = 0
        self._nit = 0
        self._best_f = np.full(self._runs, np.inf)
        self._best_x = np.full((self._runs, self._dim), np.nan)
        self._history: list[np.ndarray] = []

    def _set_box(self, low: np.ndarray, high: np.ndarray, width: np.ndarray | None = None) -> None:
        self._low, self._high = low, high
        self._width = high - low if width is None else width
        self._dim = low.size

    @classmethod
    def check_options(cls, bounds: ArrayLike | None = None, *, popsize: int = 10,
                      preset: str | None = None, **options: Any) -> dict[str, Any]:
        """Check ``popsize``, ``preset`` and ``options`` as the constructor does, without building
        an optimizer; return the options in force.

        No random generator, population or history is made: the class's :meth:`configure` runs
        on a bare instance holding only the box, the shape (one run) and the merged options, so
        a bad option or preset raises here what ``cls(bounds, popsize=popsize, preset=preset,
        **options)`` would raise. With ``bounds=None`` they are checked on the unit box (the box
        changes constants derived from the options, never whether an option is valid). A
        subclass with a constructor of its own may check more there.

        Raises
        ------
        InvalidOption
            For an unknown option, a bad value, a bad preset or a too small ``popsize``.
        InvalidBounds
            For bad ``bounds``.

        Examples
        --------
        >>> from planning.optimizers import PSO
        >>> PSO.check_options(omega=0.5)["omega"]
        0.5
        >>> PSO.check_options(omega="fast")
        Traceback (most recent call last):
        ...
        planning.errors.InvalidOption: omega must be a number in [-1.0, 2.0], got 'fast'
        """
        probe = cls.__new__(cls)
        probe._set_box(*(_UNIT_BOX if bounds is None else parse_bounds(bounds)))
        probe._popsize = check_count("popsize", popsize, cls.min_popsize, InvalidOption)
        probe._batched, probe._runs = False, 1
        probe._options = probe._resolve_options(preset, options)
        probe.configure()
        return probe._options

    def _check_x0(self, x0: ArrayLike) -> np.ndarray:
        """``x0`` as an array ``(R, D)`` inside the bounds."""
        try:
            arr = np.asarray(x0, dtype=float)
        except (TypeError, ValueError, OverflowError):
            msg = f"x0 must be an array of finite floats, got {brief_repr(x0)}"
            raise InvalidBounds(msg) from None
        shapes = [(self._dim,)] + ([(self._runs, self._dim)] if self._batched else [])
        if arr.shape not in shapes:
            want = " or ".join(str(sh) for sh in shapes)
            msg = f"x0 must have shape {want}, got shape {arr.shape}"
            raise InvalidBounds(msg)
        if not (np.isfinite(arr).all() and (arr >= self._low).all() and (arr <= self._high).all()):
            msg = f"x0 {arr.tolist()} lies outside the bounds"
            raise InvalidBounds(msg)
        return np.broadcast_to(arr, (self._runs, self._dim)).copy()

    # -- options -------------------------------------------------------------------------------
    @classmethod
    def all_defaults(cls) -> dict[str, Any]:
        """Return every option of the class with its default, the common ones included.

        Examples
        --------
        >>> from planning.optimizers import DERand
        >>> sorted(DERand.all_defaults())
        ['CR', 'F', 'acceptance', 'bound_handling', 'synchronous']
        """
        return {"synchronous": True, **cls.defaults}

    def _resolve_options(self, preset: str | None, options: Mapping[str, Any]) -> dict[str, Any]:
        merged = self.all_defaults()
        if preset is not None:
            if not isinstance(preset, str) or preset not in self.presets:
                msg = (f"unknown preset {preset!r} for method {self.name!r}; choose one of "
                       f"{', '.join(sorted(self.presets))}")
                raise InvalidOption(msg)
            merged.update(self.presets[preset])
        for key, value in options.items():
            if key not in merged:
                valid = ", ".join(sorted(merged))
                msg = f"unknown option {key!r} for method {self.name!r}; valid options: {valid}"
                raise InvalidOption(msg)
            merged[key] = value
        self._flag(merged, "synchronous")
        if "bound_handling" in merged:
            self._choice(merged, "bound_handling", BOUND_HANDLING)
        if "acceptance" in merged:
            self._choice(merged, "acceptance", ACCEPTANCE)
        return merged

    @staticmethod
    def _flag(options: Mapping[str, Any], key: str) -> bool:
        value = options[key]
        if not isinstance(value, (bool, np.bool_)):
            msg = f"{key} must be True or False, got {value!r}"
            raise InvalidOption(msg)
        return bool(value)

    @staticmethod
    def _choice(options: Mapping[str, Any], key: str, choices: tuple[str, ...]) -> str:
        return check_choice(key, options[key], choices, InvalidOption)

    @staticmethod
    def _number(
        options: Mapping[str, Any], key: str, low: float = -np.inf, high: float = np.inf,
        *, open_low: bool = False, allow_inf: bool = False,
    ) -> float:
        value = options[key]
        ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
            value, bool
        )
        if ok:
            try:
                value = float(value)
            except OverflowError:  # an int beyond the float range
                value = np.inf if value > 0 else -np.inf
            ok = (math.isfinite(value) or (allow_inf and value == math.inf)) and (
                value > low if open_low else value >= low
            )
            ok = ok and value <= high
        if not ok:
            bracket = "(" if open_low else "["
            msg = f"{key} must be a number in {bracket}{low}, {high}], got {brief_repr(options[key])}"
            raise InvalidOption(msg)
        return float(value)

    def configure(self) -> None:
        """Hook: validate the option values and derive constants (subclasses extend).

        Called once by the constructor, after the options are merged (:attr:`options`); read
        them with :meth:`option_number`, :meth:`option_flag` and :meth:`option_choice`.
        """

    def allocate_state(self) -> None:
        """Hook: allocate the arrays the algorithm keeps from the start (subclasses extend).

        Called once by the constructor, after :meth:`configure`; not by :meth:`check_options`,
        so that checking options builds no state.
        """

    @property
    def options(self) -> Mapping[str, Any]:
        """The options in force (defaults, preset and explicit values merged), read-only."""
        return MappingProxyType(self._options)

    def option_number(self, key: str, low: float = -np.inf, high: float = np.inf, *,
                      open_low: bool = False, allow_inf: bool = False) -> float:
        """The option ``key`` as a float in ``[low, high]`` (``(low, high]`` with ``open_low``).

        Raises
        ------
        InvalidOption
            For a value that is not a real number in the range (``inf`` only with
            ``allow_inf``), naming the option and the range.

        Examples
        --------
        >>> from planning.optimizers import DERand
        >>> DERand([(0, 1)], F=0.7).option_number("F", 0.0, 2.0)
        0.7
        """
        return self._number(self._options, key, low, high, open_low=open_low,
                            allow_inf=allow_inf)

    def option_flag(self, key: str) -> bool:
        """The option ``key``, which must be True or False (else :class:`InvalidOption`)."""
        return self._flag(self._options, key)

    def option_choice(self, key: str, choices: tuple[str, ...]) -> str:
        """The option ``key``, which must be one of ``choices`` (else :class:`InvalidOption`)."""
        return self._choice(self._options, key, choices)

    # -- shape, box and counters ---------------------------------------------------------------
    @property
    def popsize(self) -> int:
        """The population size ``S``."""
        return self._popsize

    @property
    def dim(self) -> int:
        """The dimension ``D``."""
        return self._dim

    @property
    def runs(self) -> int | None:
        """The number of lock-step runs (None for a single run without run axis)."""
        return self._runs if self._batched else None

    @property
    def low(self) -> np.ndarray:
        """The lower bounds of the box, shape ``(D,)`` (read-only)."""
        return _read_only(self._low)

    @property
    def high(self) -> np.ndarray:
        """The upper bounds of the box, shape ``(D,)`` (read-only)."""
        return _read_only(self._high)

    @property
    def width(self) -> np.ndarray:
        """``high - low``, shape ``(D,)`` (read-only).

        Examples
        --------
        >>> from planning.optimizers import PSO
        >>> opt = PSO([(0, 1), (-2, 2)])
        >>> opt.low.tolist(), opt.width.tolist(), opt.bounds.tolist()
        ([0.0, -2.0], [1.0, 4.0], [[0.0, 1.0], [-2.0, 2.0]])
        """
        return _read_only(self._width)

    @property
    def bounds(self) -> np.ndarray:
        """The box as ``(low, high)`` per dimension, shape ``(D, 2)`` (a copy)."""
        return np.column_stack((self._low, self._high))

    @property
    def nfev(self) -> int:
        """Evaluations told so far (per run)."""
        return self._nfev

    @property
    def nit(self) -> int:
        """Generations completed after the initial population."""
        return self._nit

    # -- random numbers: one generator per run, fixed amounts --------------------------------
    def random(self, *shape: int) -> np.ndarray:
        """Uniforms in [0, 1) of shape ``(R, *shape)``, row ``r`` from run ``r``'s generator.

        Every random number of an optimizer comes from :meth:`random`, :meth:`normal` and
        :meth:`integers`: that is what makes ``R`` runs in lock step equal ``R`` separate
        runs, bit for bit.

        Examples
        --------
        >>> from planning.optimizers import PSO
        >>> PSO([(0, 1)], rng=0, runs=3).random(4).shape
        (3, 4)
        """
        out = np.empty((self._runs, *shape))
        for gen, row in zip(self._rngs, out):
            gen.random(out=row)
        return out

    def normal(self, *shape: int) -> np.ndarray:
        """Standard normal numbers of shape ``(R, *shape)``, one generator per run (:meth:`random`)."""
        out = np.empty((self._runs, *shape))
        for gen, row in zip(self._rngs, out):
            gen.standard_normal(out=row)
        return out

    def integers(self, high: int, *shape: int) -> np.ndarray:
        """Integers in ``[0, high)`` of shape ``(R, *shape)``, one generator per run (:meth:`random`)."""
        return np.stack([gen.integers(high, size=shape) for gen in self._rngs])

    # -- hooks -----------------------------------------------------------------------------------
    def initial_positions(self) -> np.ndarray:
        """Hook: the initial population, shape ``(R, S, D)`` (default: uniform in the box)."""
        # ``minimum``: ``low + u * width`` may round above ``high`` for u just below 1
        return np.minimum(self._low + self.random(self._popsize, self._dim) * self._width,
                          self._high)

    def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
        """Hook: store the evaluated initial population ``x`` ``(R, S, D)``, values ``f`` ``(R, S)``."""
        raise NotImplementedError

    def propose(self, idx: np.ndarray) -> np.ndarray:
        """Hook: the candidates of the targets ``idx``, shape ``(R, len(idx), D)``.

        All targets in a synchronous generation, one at a time otherwise. The driver checks
        the points (:class:`~planning.errors.ProposalError` for a point outside the box).
        """
        raise NotImplementedError

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
        """Hook: the selection once the candidates ``x`` of the targets ``idx`` are evaluated (``f``)."""
        raise NotImplementedError

    def end_generation(self) -> None:
        """Hook: bookkeeping after each complete generation (default: nothing)."""

    def memory(self) -> tuple[np.ndarray, np.ndarray]:
        """Hook: the current ``(points, values)``, shapes ``(R, S, D)`` and ``(R, S)``."""
        raise NotImplementedError

    # -- the underscore hooks of 0.1 (deprecated) ------------------------------------------------
    def __init_subclass__(cls, **kwargs: Any) -> None:
        """A subclass that still defines an underscore hook (``_propose``...) gets it bridged.

        The hook is called under its public name, and the class definition gives a
        :class:`DeprecationWarning` naming the new name (the underscore hooks are removed in
        0.3.0).
        """
        super().__init_subclass__(**kwargs)
        for old, new in LEGACY_HOOKS.items():
            func = cls.__dict__.get(old)
            if func is None or getattr(func, "_legacy_alias", False):
                continue
            warnings.warn(f"{cls.__qualname__}.{old} is deprecated: name the hook {new} (the "
                          f"underscore hooks are removed in 0.3.0)", DeprecationWarning,
                          stacklevel=2)
            if new not in cls.__dict__:
                setattr(cls, new, _bridge(old, func))

    # -- protocol --------------------------------------------------------------------------------
    def ask(self) -> np.ndarray:
        """Return the next points to evaluate, shape ``(n, D)`` (``(R, n, D)`` for ``runs=R``).

        ``n`` is the population size for the initial population and for synchronous
        generations, 1 for asynchronous steps, and less when the budget would be exceeded.

        Raises
        ------
        AskTellError
            If the previous points were not told yet or the budget is used up.

        Examples
        --------
        >>> from planning.optimizers import DERand
        >>> opt = DERand([(-1, 1), (0, 2)], popsize=6, rng=0)
        >>> opt.ask().shape
        (6, 2)
        """
        if self._pending is not None:
            msg = "ask() called twice without tell()"
            raise AskTellError(msg)
        size = self._popsize
        if self._started and not self._options["synchronous"]:
            size = 1
        if self._budget is not None:
            size = min(size, self._budget - self._nfev)
            if size <= 0:
                msg = f"the budget of {self._budget} evaluations is used up"
                raise AskTellError(msg)
        if not self._started:
            self._initial = self._checked_points(self.initial_positions(),
                                                 (self._runs, self._popsize, self._dim))
            if self._x0 is not None:
                self._initial[:, 0] = self._x0
            idx = np.arange(size)
            x = self._initial[:, :size]
        else:
            idx = np.arange(size) if self._options["synchronous"] else np.array([self._cursor])
            x = self._checked_points(self.propose(idx), (self._runs, idx.size, self._dim))
        self._pending = (idx, x)
        return x.copy() if self._batched else x[0].copy()

    def _checked_points(self, points: Any, shape: tuple[int, ...]) -> np.ndarray:
        """The proposed ``points`` as floats of ``shape``, after checking they are finite and in the box.

        The driver's guarantee: whatever a subclass proposes, nothing else is ever evaluated.
        A point past a bound by rounding alone (at most 8 ulps of the bound) is clipped onto it.

        Raises
        ------
        ProposalError
            Naming the optimizer, for points of another shape or type, or a point that is not
            finite or lies outside the bounds.
        """
        who = f"optimizer {self.name or type(self).__name__!r} ({type(self).__qualname__})"
        arr = np.asarray(points) if isinstance(points, np.ndarray) else None
        if arr is None or arr.dtype.kind not in "fiu":
            kind = type(points).__name__ if arr is None else f"an array of dtype {arr.dtype}"
            msg = f"{who} proposed {kind}; the driver takes only numeric arrays"
            raise ProposalError(msg)
        if arr.shape != shape:
            msg = f"{who} proposed points of shape {arr.shape}; expected {shape}"
            raise ProposalError(msg)
        arr = arr.astype(float)
        # rounding slack: ``low + u * width`` may land an ulp or two past a bound
        slack = 8 * np.spacing(np.maximum(np.abs(self._low), np.abs(self._high)))
        bad = ~(np.isfinite(arr) & (arr >= self._low - slack) & (arr <= self._high + slack))
        if bad.any():
            where = tuple(int(i) for i in np.argwhere(bad)[0])
            msg = (f"{who} proposed {arr[where]!r} in dimension {where[-1]}, outside the bounds "
                   f"[{self._low[where[-1]]!r}, {self._high[where[-1]]!r}] or not finite; the "
                   f"driver evaluates only finite points inside the bounds")
            raise ProposalError(msg)
        return np.clip(arr, self._low, self._high)

    def tell(self, x: ArrayLike, f: ArrayLike) -> None:
        """Take back the points of the last :meth:`ask` with their values ``f``.

        Parameters
        ----------
        x : array_like
            The array returned by :meth:`ask`, unchanged.
        f : array_like, shape (n,) (``(R, n)`` for ``runs=R``)
            Objective values; NaN is taken as +inf.

        Raises
        ------
        AskTellError
            Without a pending ask, or if ``x`` or the shape of ``f`` do not match it.
        ObjectiveValueError
            If a value is not a real number (booleans, strings and ``None`` are refused).

        Examples
        --------
        >>> from planning.optimizers import DERand
        >>> opt = DERand([(-1, 1)], popsize=5, budget=7, rng=0)
        >>> while not opt.stop():
        ...     x = opt.ask()
        ...     opt.tell(x, (x**2).sum(axis=1))
        >>> opt.stop(), opt.nfev, opt.result.history.shape
        ({'budget': 7}, 7, (7,))
        """
        if self._pending is None:
            msg = "tell() without a pending ask()"
            raise AskTellError(msg)
        idx, asked = self._pending
        told = np.asarray(x, dtype=float)
        if not self._batched:
            told = told[None]
        if told.shape != asked.shape or not np.array_equal(told, asked):
            msg = "tell() got points that are not the points of the last ask()"
            raise AskTellError(msg)
        values = check_values(f)
        expected = asked.shape[:2] if self._batched else asked.shape[1:2]
        if values.shape != expected:
            msg = f"tell() got values of shape {values.shape}; expected {expected}"
            raise AskTellError(msg)
        values = np.where(np.isnan(values), np.inf, values).reshape(asked.shape[:2])
        self._pending = None
        self._record(asked, values)
        if not self._started:
            full = np.full((self._runs, self._popsize), np.inf)
            full[:, : values.shape[1]] = values
            self._started = True
            self.init_state(self._initial, full)
            del self._initial
            return
        self.accept(idx, asked, values)
        if self._options["synchronous"]:
            self._nit += 1
            self.end_generation()
            self._converged = self._test_tol()
        else:
            self._cursor += 1
            if self._cursor == self._popsize:
                self._cursor = 0
                self._nit += 1
                self.end_generation()
                self._converged = self._test_tol()

    def _test_tol(self) -> bool:
        """Whether every run's memory passes the ``tol`` test (False without ``tol``)."""
        if self._tol is None:
            return False
        f = self.memory()[1]
        if not np.isfinite(f).all():
            return False
        return bool((f.std(axis=1) <= self._tol * np.abs(f.mean(axis=1))).all())

    def _record(self, x: np.ndarray, f: np.ndarray) -> None:
        self._nfev += f.shape[1]
        running = np.minimum.accumulate(np.concatenate([self._best_f[:, None], f], axis=1), axis=1)
        self._history.append(running[:, 1:])
        j = np.argmin(f, axis=1)
        rows = np.arange(self._runs)
        # ``<`` keeps the first minimum; ``isnan(best_x)`` takes the first point told even when
        # every value so far is +inf, so ``result.x`` is always a point that was evaluated.
        better = (f[rows, j] < self._best_f) | np.isnan(self._best_x[:, 0])
        self._best_f = np.where(better, f[rows, j], self._best_f)
        self._best_x = np.where(better[:, None], x[rows, j], self._best_x)

    def stop(self) -> dict[str, Any]:
        """Return the stopping criteria met (``{}``: go on), as pycma's ``stop()``.

        Keys: ``"budget"`` (the budget is used; value: the budget), ``"tol"`` (the
        convergence test passed; value: ``tol``), ``"callback"`` (a callback of
        :meth:`optimize` asked to stop; value: True).

        Examples
        --------
        >>> from planning.optimizers import PSO
        >>> PSO([(0, 1)], budget=10).stop()
        {}
        """
        met: dict[str, Any] = {}
        if self._budget is not None and self._nfev >= self._budget:
            met["budget"] = self._budget
        if self._converged:
            met["tol"] = self._tol
        met.update(self._halted)
        return met

    def halt(self) -> None:
        """Stop the run at a callback's request: from now on :meth:`stop` has ``"callback"``."""
        self._halted = {"callback": True}

    def optimize(
        self,
        func: Callable[..., Any],
        *,
        args: tuple[Any, ...] = (),
        vectorized: bool = False,
        callback: Callable[[Any], Any] | None = None,
    ) -> OptimizeResult | tuple[OptimizeResult, ...]:
        """Run the ask/evaluate/tell loop on ``func`` until :meth:`stop`; return :attr:`result`.

        ``func(x, *args) -> float`` for a point ``x`` of shape ``(D,)``, or with
        ``vectorized=True`` ``func(X, *args) -> (n,)`` for the rows of ``X`` (``(n, D)``);
        with ``runs=R`` the candidates of all runs are evaluated together, ``X`` of shape
        ``(R * n, D)``. ``callback(result)`` is called after each told batch with
        :attr:`result`; returning True or raising :class:`StopIteration` stops the run
        (:meth:`halt`).

        Examples
        --------
        >>> from planning.optimizers import DERand
        >>> opt = DERand([(-1, 1)], budget=50, rng=0)
        >>> res = opt.optimize(lambda x, c: float((x[0] - c) ** 2), args=(0.5,))
        >>> res.nfev, res.status, opt.stop()
        (50, 1, {'budget': 50})
        """
        def evaluate(_: list[int], asked: list[np.ndarray]) -> list[np.ndarray]:
            x = asked[0]
            flat = x.reshape(-1, x.shape[-1])
            return [evaluate_points(func, flat, vectorized, args).reshape(x.shape[:-1])]

        def tell_back(opt: Optimizer) -> Any:
            return None if callback is None else callback(opt.result)

        run_lockstep([self], evaluate, None if callback is None else tell_back)
        return self.result

    @property
    def result(self) -> OptimizeResult | tuple[OptimizeResult, ...]:
        """The best point and value so far with the history (a tuple of results for ``runs=R``).

        ``status`` and ``message`` say why the run stopped (scipy's codes where they exist):
        0 the convergence test passed (``success`` is True only then), 1 the budget is used,
        2 a callback stopped it, -1 still running.

        Raises
        ------
        AskTellError
            Before the first :meth:`tell`.
        """
        if self._nfev == 0:
            msg = "no evaluation told yet"
            raise AskTellError(msg)
        history = np.concatenate(self._history, axis=1)
        status, message = _status(self.stop(), self._nfev)
        build = result_class()
        results = tuple(
            build(
                x=self._best_x[r].copy(),
                fun=float(self._best_f[r]),
                nfev=self._nfev,
                nit=self._nit,
                success=status == 0,
                message=message,
                history=history[r].copy(),
                status=status,
            )
            for r in range(self._runs)
        )
        return results if self._batched else results[0]

    @property
    def population(self) -> tuple[np.ndarray, np.ndarray]:
        """The current memory: ``(points, values)``, the personal bests for the swarms.

        Shapes ``(S, D)`` and ``(S,)`` (with a leading run axis for ``runs=R``).
        """
        if not self._started:
            msg = "the initial population is not evaluated yet"
            raise AskTellError(msg)
        x, f = self.memory()
        return (x.copy(), f.copy()) if self._batched else (x[0].copy(), f[0].copy())

    def __repr__(self) -> str:
        runs = f", runs={self._runs}" if self._batched else ""
        return f"{type(self).__name__}(dim={self._dim}, popsize={self._popsize}{runs})"


#: The underscore hooks of planning 0.1 and their public names (the old names are removed in
#: 0.3.0). A subclass defining an old name gets a :class:`DeprecationWarning` and still works;
#: calling an old name (``self._random(3)``) warns and calls the new one.
LEGACY_HOOKS: Mapping[str, str] = MappingProxyType({
    "_initial_positions": "initial_positions", "_init_state": "init_state",
    "_propose": "propose", "_accept": "accept", "_end_generation": "end_generation",
    "_memory": "memory", "_configure": "configure", "_random": "random", "_normal": "normal",
    "_integers": "integers",
})


def _read_only(arr: np.ndarray) -> np.ndarray:
    view = arr.view()
    view.flags.writeable = False
    return view


def _bridge(old: str, func: Callable[..., Any]) -> Callable[..., Any]:
    """The public hook of a class that defines the underscore one: it calls ``func``."""
    def hook(self: Optimizer, *args: Any) -> Any:
        return func(self, *args)

    hook._legacy_bridge = True  # type: ignore[attr-defined]
    hook.__name__ = hook.__qualname__ = LEGACY_HOOKS[old]
    hook.__doc__ = f"The deprecated ``{old}`` of this class, under its public name."
    return hook


def _public_after(obj: Optimizer, old: str, new: str) -> Callable[..., Any]:
    """The public implementation a call of the old name ``old`` on ``obj`` reaches.

    Past the last class of the MRO that defines ``old`` itself (the one whose ``super()``
    call got here), skipping the bridges, so an old-style subclass of a built-in optimizer
    that calls ``super()._propose(idx)`` reaches the built-in ``propose``.
    """
    mro = type(obj).__mro__
    last = max((i for i, c in enumerate(mro)
                if old in c.__dict__ and not getattr(c.__dict__[old], "_legacy_alias", False)),
               default=-1)
    for klass in mro[last + 1:]:
        func = klass.__dict__.get(new)
        if func is not None and not getattr(func, "_legacy_bridge", False):
            return func.__get__(obj, type(obj))
    msg = f"{type(obj).__name__} has no {new}"  # (Optimizer defines every hook)
    raise AttributeError(msg)


def _legacy_alias(old: str, new: str) -> Callable[..., Any]:
    def alias(self: Optimizer, *args: Any) -> Any:
        warnings.warn(f"Optimizer.{old} is deprecated: call {new} (the underscore names are "
                      f"removed in 0.3.0)", DeprecationWarning, stacklevel=2)
        return _public_after(self, old, new)(*args)

    alias._legacy_alias = True  # type: ignore[attr-defined]
    alias.__name__ = alias.__qualname__ = old
    alias.__doc__ = f"Deprecated: :meth:`{new}` (removed in 0.3.0)."
    return alias


for _old, _new in LEGACY_HOOKS.items():
    setattr(Optimizer, _old, _legacy_alias(_old, _new))


def _status(stopped: Mapping[str, Any], nfev: int) -> tuple[int, str]:
    """``(status, message)`` of a run whose met stopping criteria are ``stopped``."""
    if "tol" in stopped:
        return 0, f"converged: the population's values agree within tol={stopped['tol']}"
    if "callback" in stopped:
        return 2, "stopped by the callback"
    if "budget" in stopped:
        return 1, (f"budget of {stopped['budget']} evaluations used (maximum number of "
                   f"function evaluations reached)")
    return -1, f"running: {nfev} evaluations told"


def evaluate_points(func: Callable[..., Any], x: np.ndarray, vectorized: bool,
                    args: tuple[Any, ...] = ()) -> np.ndarray:
    """Values of ``func(., *args)`` at the rows of ``x`` (n, D): one call if vectorised, else per row.

    Raises
    ------
    AskTellError
        If a vectorised ``func`` does not return one value per row.
    ObjectiveValueError
        If ``func`` returns something other than real numbers (NaN is accepted).
    """
    if vectorized:
        values = check_values(func(x, *args))
        if values.shape != (x.shape[0],):
            msg = f"a vectorised objective must return shape ({x.shape[0]},), got {values.shape}"
            raise AskTellError(msg)
        return values
    return np.fromiter((check_real_number(func(row, *args)) for row in x), dtype=float,
                       count=x.shape[0])


def run_lockstep(
    optimizers: Sequence[Optimizer],
    evaluate: Callable[[list[int], list[np.ndarray]], Sequence[ArrayLike]],
    callback: Callable[[Optimizer], Any] | None = None,
) -> None:
    """Advance ``optimizers`` together until each one stops: the one ask/evaluate/tell loop.

    Each round asks every optimizer that has not stopped (their indices ``active``), calls
    ``evaluate(active, asked)`` once with the points they asked, in that order, and tells
    each its values. Then ``callback(opt)`` is called for each told optimizer; returning True
    or raising :class:`StopIteration` halts that one (:meth:`Optimizer.halt`).

    Examples
    --------
    >>> from planning.optimizers import DERand, PSO
    >>> opts = [PSO([(-1, 1)], budget=30, rng=1), DERand([(-1, 1)], budget=50, rng=2)]
    >>> calls = []
    >>> def evaluate(active, asked):
    ...     calls.append(active)
    ...     return [(x ** 2).sum(axis=-1) for x in asked]
    >>> run_lockstep(opts, evaluate)
    >>> [o.nfev for o in opts], calls[-1]
    ([30, 50], [1])
    """
    active = [j for j, opt in enumerate(optimizers) if not opt.stop()]
    while active:
        asked = [optimizers[j].ask() for j in active]
        values = evaluate(active, asked)
        for j, x, f in zip(active, asked, values, strict=True):
            optimizers[j].tell(x, f)
        if callback is not None:
            for j in active:
                try:
                    halt = callback(optimizers[j])
                except StopIteration:
                    halt = True
                if halt:
                    optimizers[j].halt()
        active = [j for j in active if not optimizers[j].stop()]
