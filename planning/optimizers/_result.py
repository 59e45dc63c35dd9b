"""The result object of every optimizer run: a :class:`scipy.optimize.OptimizeResult`.

The class is built on first use (``OptimizeResult`` is a module attribute resolved by
:func:`__getattr__`, PEP 562): importing :mod:`scipy.optimize` costs about 0.2-0.5 s, which a
``catalan-plan solve`` that runs no optimizer (the any-angle backbone) should not pay. The
built class is one object, cached, so pickling, ``isinstance`` and ``type(res) is ...`` work
as for a class defined at import.
"""

from __future__ import annotations

import functools
import types
from dataclasses import FrozenInstanceError
from typing import TYPE_CHECKING, Any, NoReturn

import numpy as np

if TYPE_CHECKING:
    import scipy.optimize

    OptimizeResult = scipy.optimize.OptimizeResult  # for type checkers; at run time: __getattr__

__all__ = ["OptimizeResult", "result_class"]

_FIELDS = ("x", "fun", "nfev", "nit", "success", "message", "history", "status")


class _Body:  # the namespace of OptimizeResult (not a base class: see result_class)
    """The outcome of one optimizer run, a read-only :class:`scipy.optimize.OptimizeResult`.

    It is scipy's result (a :class:`dict` with attribute access: ``res.fun`` or
    ``res["fun"]``, ``"x" in res``, ``res.keys()``, ``dict(res)``) and prints as scipy's
    does, long arrays elided (``history`` shows its first and last values). Unlike scipy's it
    is immutable: setting or deleting a field raises (``FrozenInstanceError`` for an
    attribute, ``TypeError`` for a key).

    Parameters
    ----------
    x, fun, nfev, nit, success, message, history, status
        The fields below, positionally or by keyword.

    Attributes
    ----------
    x : numpy.ndarray, shape (D,)
        The best point evaluated.
    fun : float
        Its value (the best value ever evaluated).
    nfev : int
        Evaluations used.
    nit : int
        Generations after the initial population (the last one possibly cut by the budget).
    success : bool
        Whether the optimizer met its convergence test (``tol``), as in scipy: a run that
        used its whole budget has ``success=False`` and ``status=1``.
    message : str
        Why the run ended.
    history : numpy.ndarray, shape (nfev,)
        ``history[k]`` is the best value among the first ``k + 1`` evaluations.
    status : int
        Why the run ended: 0 converged (``tol``), 1 budget used, 2 stopped by a callback,
        -1 still running (a result read in the middle of an ask/tell loop).

    Examples
    --------
    >>> import numpy as np, scipy.optimize
    >>> from planning.optimizers import OptimizeResult
    >>> res = OptimizeResult(x=np.array([0.0]), fun=0.0, nfev=2, nit=0, success=False,
    ...                      message="budget of 2 evaluations used", history=np.array([1.0, 0.0]),
    ...                      status=1)
    >>> res.fun, res["nfev"], "status" in res, isinstance(res, scipy.optimize.OptimizeResult)
    (0.0, 2, True, True)
    >>> print(res)
     message: budget of 2 evaluations used
     success: False
      status: 1
         fun: 0.0
           x: [ 0.000e+00]
         nit: 0
        nfev: 2
     history: [ 1.000e+00  0.000e+00]
    """

    def __init__(
        self,
        x: np.ndarray,
        fun: float,
        nfev: int,
        nit: int,
        success: bool,
        message: str,
        history: np.ndarray,
        status: int = -1,
    ) -> None:
        values = (x, fun, nfev, nit, success, message, history, status)
        dict.__init__(self, zip(_FIELDS, values, strict=True))

    # -- read-only -----------------------------------------------------------------------------
    def _frozen(self, *_: Any, **__: Any) -> NoReturn:
        msg = "an OptimizeResult is read-only"
        raise TypeError(msg)

    def __setattr__(self, name: str, value: Any) -> NoReturn:
        msg = f"cannot assign to field {name!r}: an OptimizeResult is read-only"
        raise FrozenInstanceError(msg)

    def __delattr__(self, name: str) -> NoReturn:
        msg = f"cannot delete field {name!r}: an OptimizeResult is read-only"
        raise FrozenInstanceError(msg)

    __setitem__ = __delitem__ = update = pop = popitem = clear = setdefault = _frozen
    __ior__ = _frozen

    def __dir__(self) -> list[str]:
        return [*self.keys(), "evaluations_to"]

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), tuple(self[k] for k in _FIELDS))

    def __copy__(self) -> scipy.optimize.OptimizeResult:
        return self

    def __deepcopy__(self, memo: dict[int, Any]) -> scipy.optimize.OptimizeResult:
        return type(self)(*(np.copy(v) if isinstance(v, np.ndarray) else v
                            for v in (self[k] for k in _FIELDS)))

    def evaluations_to(self, target: float) -> int | None:
        """Return how many evaluations the run needed to reach ``fun <= target`` (None: never).

        Examples
        --------
        >>> import numpy as np
        >>> from planning.optimizers import OptimizeResult
        >>> res = OptimizeResult(np.array([0.0]), 0.0, 3, 0, True, "", np.array([5.0, 1.0, 0.0]))
        >>> res.evaluations_to(1.0), res.evaluations_to(-1.0)
        (2, None)
        """
        hits = np.flatnonzero(self["history"] <= target)
        return int(hits[0]) + 1 if hits.size else None


@functools.cache
def result_class() -> type[scipy.optimize.OptimizeResult]:
    """Return the class :class:`OptimizeResult`, a subclass of scipy's, built on the first call.

    Its namespace is ``_Body``'s (so the methods are its own, as for a class statement);
    :mod:`scipy.optimize` is imported here and only here.

    Examples
    --------
    >>> import scipy.optimize
    >>> cls = result_class()
    >>> issubclass(cls, scipy.optimize.OptimizeResult), cls is result_class(), cls.__qualname__
    (True, True, 'OptimizeResult')
    """
    import scipy.optimize

    namespace = {k: v for k, v in vars(_Body).items() if k not in ("__dict__", "__weakref__")}
    namespace["__qualname__"] = "OptimizeResult"
    for value in namespace.values():
        if isinstance(value, types.FunctionType):
            value.__qualname__ = f"OptimizeResult.{value.__name__}"
    return type("OptimizeResult", (scipy.optimize.OptimizeResult,), namespace)


def __getattr__(name: str) -> Any:
    if name == "OptimizeResult":
        cls = result_class()
        globals()["OptimizeResult"] = cls
        return cls
    msg = f"module {__name__!r} has no attribute {name!r}"
    raise AttributeError(msg)
