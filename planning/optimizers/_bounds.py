"""Box bounds: parsing and the repair rules applied to candidates that leave the box.

Runtime complexity: O(size of the candidate array) per repair.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from planning._checks import check_choice
from planning.errors import InvalidBounds, InvalidOption

if TYPE_CHECKING:
    pass

__all__ = ["BOUND_HANDLING", "MAX_BOUND", "parse_bounds", "repair"]

#: The bound-handling rules, in the order the documentation lists them.
BOUND_HANDLING = ("clip", "midpoint", "reflect", "resample")


#: The largest bound magnitude accepted: squared distances between points stay far below the
#: float range (``(2 * 1e100) ** 2 * D`` for any practical dimension ``D``).
MAX_BOUND = 1e100


def parse_bounds(bounds: Any) -> tuple[np.ndarray, np.ndarray]:
    """Return the arrays ``(low, high)`` of box bounds, one pair per dimension.

    Parameters
    ----------
    bounds : array_like of shape (D, 2), array_like of shape (2, D), or scipy.optimize.Bounds
        ``(low, high)`` pairs (scipy's ``minimize`` form); or the rows ``low`` and ``high``
        (read so only when the shape is not ``(D, 2)``: a ``(2, 2)`` array is two pairs); or
        any object with ``lb`` and ``ub`` attributes such as :class:`scipy.optimize.Bounds`
        (scalars broadcast against each other). Finite, with ``low < high``.

    Returns
    -------
    low, high : numpy.ndarray, shape (D,)

    Raises
    ------
    InvalidBounds
        If the shape is neither, ``D = 0``, a bound is not finite, ``low >= high`` or a
        bound lies beyond :data:`MAX_BOUND` (``1e100``; the optimizers' arithmetic would
        overflow).

    Examples
    --------
    >>> parse_bounds([(0, 1), (-2, 2)])
    (array([ 0., -2.]), array([1., 2.]))
    >>> parse_bounds([[0, -2, 5], [1, 2, 6]])  # shape (2, D): rows low and high
    (array([ 0., -2.,  5.]), array([1., 2., 6.]))
    >>> from scipy.optimize import Bounds
    >>> parse_bounds(Bounds([0, -2], [1, 2]))
    (array([ 0., -2.]), array([1., 2.]))
    """
    try:
        if hasattr(bounds, "lb") and hasattr(bounds, "ub"):
            low, high = np.broadcast_arrays(np.atleast_1d(np.asarray(bounds.lb, dtype=float)),
                                            np.atleast_1d(np.asarray(bounds.ub, dtype=float)))
            arr = np.stack([low, high], axis=1)
        else:
            arr = np.asarray(bounds, dtype=float)
    except OverflowError:
        msg = "bounds must be finite; got an integer beyond the float range"
        raise InvalidBounds(msg) from None
    except (TypeError, ValueError):
        msg = f"bounds must be a sequence of (low, high) pairs, got {bounds!r}"
        raise InvalidBounds(msg) from None
    if arr.ndim == 2 and arr.shape[0] == 2 and arr.shape[1] != 2:
        arr = arr.T
    if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] == 0:
        msg = (f"bounds must have shape (D, 2) or (2, D) with D >= 1, or be a "
               f"scipy.optimize.Bounds; got shape {arr.shape}")
        raise InvalidBounds(msg)
    for i, (low, high) in enumerate(arr):
        if not (np.isfinite(low) and np.isfinite(high)):
            msg = f"bound {i} is ({low}, {high}); bounds must be finite"
            raise InvalidBounds(msg)
        if not low < high:
            msg = f"bound {i} is ({low}, {high}); low must be below high"
            raise InvalidBounds(msg)
        with np.errstate(over="ignore"):
            width = high - low
        if not np.isfinite(width) or max(abs(low), abs(high)) > MAX_BOUND:
            msg = (f"bound {i} is ({low}, {high}); bounds beyond +-{MAX_BOUND:g} are refused "
                   f"(the optimizers draw points as low + u * width and square distances and "
                   f"velocities, which would overflow the float range); rescale the problem")
            raise InvalidBounds(msg)
    return arr[:, 0].copy(), arr[:, 1].copy()


def repair(
    trial: np.ndarray,
    parent: np.ndarray,
    low: np.ndarray,
    high: np.ndarray,
    rule: str,
    uniform: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Bring the components of ``trial`` that leave ``[low, high]`` back into the box.

    Rules (``rule``):

    - ``"clip"``: the nearest bound.
    - ``"midpoint"``: halfway between the violated bound and the parent's component,
      ``u = (bound + parent) / 2`` (the parent lies in the box, so the result does too).
    - ``"reflect"``: mirror at the violated bound, folded periodically if the step is larger
      than the box.
    - ``"resample"``: a fresh uniform value in the bounds (scipy's rule); ``uniform`` holds
      U(0, 1) numbers of ``trial``'s shape, drawn by the caller so that the random stream does
      not depend on how many components are out of bounds.

    The result is finally clipped, so that rounding can never leave the box.

    Parameters
    ----------
    trial, parent : numpy.ndarray, shape (..., D)
    low, high : numpy.ndarray, shape (D,)
    rule : str
        One of :data:`BOUND_HANDLING`.
    uniform : numpy.ndarray or None
        Required for ``"resample"``.

    Returns
    -------
    repaired : numpy.ndarray
        A new array of ``trial``'s shape inside the box.
    outside : numpy.ndarray of bool
        Which components of ``trial`` were outside.

    Raises
    ------
    InvalidOption
        For an unknown rule.

    Examples
    --------
    >>> lo, hi = np.array([0.0]), np.array([1.0])
    >>> repair(np.array([[1.5], [-0.5]]), np.array([[0.5], [0.5]]), lo, hi, "midpoint")[0]
    array([[0.75],
           [0.25]])
    >>> repair(np.array([[1.25]]), np.array([[0.5]]), lo, hi, "reflect")[0]
    array([[0.75]])
    """
    below = trial < low
    above = trial > high
    outside = below | above
    if rule == "clip":
        out = np.clip(trial, low, high)
    elif rule == "midpoint":
        out = np.where(below, (low + parent) / 2, np.where(above, (high + parent) / 2, trial))
    elif rule == "reflect":
        width = high - low
        y = np.mod(trial - low, 2 * width)
        y = np.where(y > width, 2 * width - y, y)
        out = np.where(outside, low + y, trial)
    elif rule == "resample":
        if uniform is None:
            msg = "the 'resample' rule needs uniform random numbers"
            raise InvalidOption(msg)
        out = np.where(outside, low + uniform * (high - low), trial)
    else:
        check_choice("bound handling", rule, BOUND_HANDLING, InvalidOption)
        raise AssertionError  # pragma: no cover - check_choice raised
    return np.clip(out, low, high), outside
