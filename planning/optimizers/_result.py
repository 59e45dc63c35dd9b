"""The result object of every optimizer run."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

__all__ = ["OptimizeResult"]


@dataclass(frozen=True, slots=True, eq=False)
class OptimizeResult:
    """The outcome of one optimizer run; reads like :class:`scipy.optimize.OptimizeResult`.

    Fields are read as attributes or as keys (``res.fun`` or ``res["fun"]``, ``"x" in res``,
    ``res.keys()``, ``dict(res)``), as scipy's result allows; unlike it the result is
    immutable.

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
    >>> import numpy as np
    >>> res = OptimizeResult(x=np.array([0.0]), fun=0.0, nfev=2, nit=0, success=False,
    ...                      message="budget of 2 evaluations used", history=np.array([1.0, 0.0]),
    ...                      status=1)
    >>> res.fun, res["nfev"], "status" in res
    (0.0, 2, True)
    """

    x: np.ndarray
    fun: float
    nfev: int
    nit: int
    success: bool
    message: str
    history: np.ndarray
    status: int = -1

    # -- key access, as scipy's OptimizeResult (a dict) ------------------------------------------
    def keys(self) -> list[str]:
        """The field names, in order."""
        return [f.name for f in fields(self)]

    def values(self) -> list[Any]:
        """The field values, in the order of :meth:`keys`."""
        return [getattr(self, k) for k in self.keys()]

    def items(self) -> list[tuple[str, Any]]:
        """``(name, value)`` pairs, in the order of :meth:`keys`."""
        return [(k, getattr(self, k)) for k in self.keys()]

    def get(self, key: str, default: Any = None) -> Any:
        """The field ``key``, or ``default`` if there is no such field."""
        return getattr(self, key) if key in self.keys() else default

    def __getitem__(self, key: str) -> Any:
        if not isinstance(key, str) or key not in self.keys():
            raise KeyError(key)
        return getattr(self, key)

    def __contains__(self, key: object) -> bool:
        return key in self.keys()

    def __iter__(self) -> Iterator[str]:
        return iter(self.keys())

    def __len__(self) -> int:
        return len(self.keys())

    def evaluations_to(self, target: float) -> int | None:
        """Return how many evaluations the run needed to reach ``fun <= target`` (None: never).

        Examples
        --------
        >>> import numpy as np
        >>> res = OptimizeResult(np.array([0.0]), 0.0, 3, 0, True, "", np.array([5.0, 1.0, 0.0]))
        >>> res.evaluations_to(1.0), res.evaluations_to(-1.0)
        (2, None)
        """
        hits = np.flatnonzero(self.history <= target)
        return int(hits[0]) + 1 if hits.size else None
