"""The argument checks shared by the modules of :mod:`planning` (one definition each).

Internal to the package but a declared API: every module checks a choice, a count or a cell
with these, so the messages read the same everywhere. Each check takes the exception class to
raise, so a study reports a :class:`~planning.errors.StudyError` and an optimizer an
:class:`~planning.errors.InvalidOption` with the same wording.
"""

from __future__ import annotations

import numbers
from collections.abc import Iterable, Mapping
from collections.abc import Set as AbstractSet
from typing import Any

import numpy as np

from planning.errors import InvalidCell, ObjectiveValueError, PathOptionError

__all__ = ["brief_repr", "cell_problem", "check_choice", "check_count", "check_free_cell",
           "check_real_number", "check_values", "parse_cell"]


def check_choice(what: str, value: Any, choices: Iterable[str],
                 error: type[Exception] = PathOptionError) -> str:
    """Return ``value`` if it is one of the strings ``choices``, else raise ``error``.

    The message quotes the value and lists the choices in their given order.

    Examples
    --------
    >>> check_choice("side", "above", ("above", "below"))
    'above'
    >>> check_choice("side", 3, ("above", "below"))
    Traceback (most recent call last):
    ...
    planning.errors.PathOptionError: unknown side 3; choose one of 'above', 'below'
    """
    choices = tuple(choices)
    if not isinstance(value, str) or value not in choices:
        msg = f"unknown {what} {value!r}; choose one of {', '.join(repr(c) for c in choices)}"
        raise error(msg)
    return value


def check_count(what: str, value: Any, minimum: int = 1,
                error: type[Exception] = ValueError,
                type_error: type[Exception] | None = None) -> int:
    """Return ``value`` as an ``int`` if it is an integer (not a bool) ``>= minimum``.

    ``error`` is raised for a bad value; ``type_error`` (default ``error``) for a value that is
    not an integer at all (a str, a float, a bool, None).

    Examples
    --------
    >>> check_count("runs", 3)
    3
    >>> check_count("runs", 2.0)
    Traceback (most recent call last):
    ...
    ValueError: runs must be an integer >= 1; got 2.0
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise (type_error or error)(_count_message(what, value, minimum))
    if value < minimum:
        raise error(_count_message(what, value, minimum))
    return int(value)


def _count_message(what: str, value: Any, minimum: int) -> str:
    return f"{what} must be an integer >= {minimum}; got {brief_repr(value)}"  # built on failure only


def parse_cell(what: str, cell: Any, error: type[Exception] = InvalidCell) -> tuple[int, int]:
    """Return ``cell`` as a pair of Python ints, refusing strings, booleans and non-integers.

    Examples
    --------
    >>> parse_cell("start", (3, 4.0))
    (3, 4)
    >>> parse_cell("goal", (0.5, 1))
    Traceback (most recent call last):
    ...
    planning.errors.InvalidCell: goal must be a pair of integers (x, y); got (0.5, 1)
    """
    try:
        # a dict or a set has a length of 2 too, but no order: it is not a pair
        if isinstance(cell, (str, bytes, Mapping, AbstractSet)) or len(cell) != 2:
            raise TypeError
        x, y = cell
        if isinstance(x, (bool, np.bool_)) or isinstance(y, (bool, np.bool_)):
            raise TypeError
        if int(x) != x or int(y) != y:
            raise TypeError
        return int(x), int(y)
    except (TypeError, ValueError, OverflowError):
        msg = f"{what} must be a pair of integers (x, y); got {cell!r}"
        raise error(msg) from None


def check_free_cell(what: str, cell: Any, blocked: np.ndarray) -> tuple[int, int]:
    """Return ``cell`` as ``(x, y)`` ints if it is a free cell of ``blocked[y, x]``.

    The one "is this cell free" check of the package (maps, path queries, grid search).

    Raises
    ------
    InvalidCell
        If ``cell`` is not a pair of integers, lies outside the map or is blocked.

    Examples
    --------
    >>> blocked = np.array([[False, True]])
    >>> check_free_cell("start", (0, 0), blocked)
    (0, 0)
    >>> check_free_cell("goal", (1, 0), blocked)
    Traceback (most recent call last):
    ...
    planning.errors.InvalidCell: goal (1, 0) is a blocked cell
    >>> check_free_cell("goal", (2, 0), blocked)
    Traceback (most recent call last):
    ...
    planning.errors.InvalidCell: goal (2, 0) is outside the map; x must be in 0..1 and y in 0..0
    """
    x, y = parse_cell(what, cell)
    problem = cell_problem(what, (x, y), blocked)
    if problem is not None:
        raise InvalidCell(problem)
    return x, y


def cell_problem(what: str, cell: tuple[int, int], blocked: np.ndarray) -> str | None:
    """Why the parsed cell ``(x, y)`` cannot be a start or goal (outside, blocked), or None.

    The sentence :func:`check_free_cell` raises; planners report it as ``feasible=False``.

    Examples
    --------
    >>> cell_problem("goal", (3, 0), np.zeros((2, 2), dtype=bool))
    'goal (3, 0) is outside the map; x must be in 0..1 and y in 0..1'
    >>> blocked = np.array([[True, False], [False, False]])  # cell (0, 0) blocked
    >>> cell_problem("start", (0, 0), blocked), cell_problem("goal", (1, 0), blocked)
    ('start (0, 0) is a blocked cell', None)
    """
    x, y = cell
    height, width = blocked.shape
    if not (0 <= x < width and 0 <= y < height):
        return (f"{what} {(x, y)} is outside the map; x must be in 0..{width - 1} "
                f"and y in 0..{height - 1}")
    if blocked[y, x]:
        return f"{what} {(x, y)} is a blocked cell"
    return None


def brief_repr(value: Any, width: int = 80) -> str:
    """``repr(value)`` cut to ``width`` characters, for messages (never fails, even for huge ints).

    >>> brief_repr(10**5000)
    '<an int of about 5000 digits>'
    >>> brief_repr("x" * 100, 10)
    "'xxxxxx..."
    """
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 256:
        return f"<an int of about {round(value.bit_length() * 0.30103)} digits>"
    try:
        text = repr(value)
    except Exception:  # a broken __repr__ must not hide the real error
        text = f"<{type(value).__name__} object>"
    return text if len(text) <= width else f"{text[: width - 3]}..."


_REAL_HINT = "it must return a real number (int or float; NaN counts as +inf)"


def check_real_number(value: Any, what: str = "the objective") -> float:
    """Return ``value`` as a float if it is a real number (Python, numpy, 0-d array), else raise.

    Booleans, strings, ``None`` and complex numbers are refused with
    :class:`~planning.errors.ObjectiveValueError` (a :class:`TypeError`) naming the value, and so
    is an integer too large for a float. NaN is returned as is (the optimizers count it as +inf).

    Examples
    --------
    >>> check_real_number(3), check_real_number(np.float32(0.5))
    (3.0, 0.5)
    >>> check_real_number(True)
    Traceback (most recent call last):
    ...
    planning.errors.ObjectiveValueError: the objective returned True of type bool; it must return a real number (int or float; NaN counts as +inf)
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)):
        try:
            return float(value)
        except OverflowError:
            msg = f"{what} returned an integer too large for a float ({value.bit_length()} bits)"
            raise ObjectiveValueError(msg) from None
    shown = brief_repr(value)
    msg = f"{what} returned {shown} of type {type(value).__name__}; {_REAL_HINT}"
    raise ObjectiveValueError(msg)


def check_values(values: Any, what: str = "the objective") -> np.ndarray:
    """Return ``values`` as a float array if every entry is a real number, else raise.

    An integer or float array is converted at once; any other array (booleans, strings,
    objects) is refused naming its first bad entry.

    Examples
    --------
    >>> check_values([1, 2.5])
    array([1. , 2.5])
    >>> check_values(np.array([1.0, "2"], dtype=object))
    Traceback (most recent call last):
    ...
    planning.errors.ObjectiveValueError: the objective returned '2' of type str (entry 1); it must return a real number (int or float; NaN counts as +inf)
    """
    arr = values if isinstance(values, np.ndarray) else np.asarray(values, dtype=object)
    if arr.dtype.kind in "iuf":
        return arr.astype(float, copy=False)
    flat = arr.reshape(-1)
    out = np.empty(flat.size)
    for i, value in enumerate(flat.tolist() if arr.dtype.kind != "O" else flat):
        try:
            out[i] = check_real_number(value, what)
        except ObjectiveValueError as exc:
            shown = brief_repr(value)
            msg = (f"{what} returned {shown} of type {type(value).__name__} (entry {i}); "
                   f"{_REAL_HINT}")
            raise ObjectiveValueError(msg) from exc
    return out.reshape(arr.shape)
