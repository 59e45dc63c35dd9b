"""Argument checks shared by the public functions."""

from __future__ import annotations

import numbers
import operator

from catalan.errors import ArgumentTypeError, InvalidArgument

__all__ = ["MAX_TOKEN_DIGITS", "check_index_arg", "check_optional_size", "check_size", "is_integer",
           "is_natural_token", "natural_token_value"]

#: The most significant digits an entry of a parsed object may have. Entries are bounded by a
#: small multiple of the size and every size that fits in memory is far below 10**20, so a
#: longer entry is refused before it is converted (CPython refuses to convert strings of more
#: than 4300 digits, with a message that is not about the object).
MAX_TOKEN_DIGITS = 20


def is_integer(value: object) -> bool:
    """Whether ``value`` is an integer (Python or numpy), booleans excluded.

    >>> import numpy as np
    >>> is_integer(3), is_integer(np.int64(3)), is_integer(True), is_integer(3.0)
    (True, True, False, False)
    """
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def is_natural_token(token: str) -> bool:
    """Whether ``token`` is a non-empty string of ASCII digits (no sign, no other digits).

    >>> is_natural_token("042"), is_natural_token("²"), is_natural_token("١"), is_natural_token("")
    (True, False, False, False)
    """
    return token.isascii() and token.isdigit()


def natural_token_value(token: str) -> int | None:
    """The value of a token of ASCII digits with at most :data:`MAX_TOKEN_DIGITS` significant digits, else ``None``.

    Leading zeros are ignored, however many there are.

    >>> natural_token_value("042"), natural_token_value("+2"), natural_token_value("1_0")
    (42, None, None)
    >>> natural_token_value("9" * 4301) is None, natural_token_value("0" * 5000 + "7")
    (True, 7)
    """
    if not is_natural_token(token):
        return None
    digits = token.lstrip("0") or "0"
    return int(digits) if len(digits) <= MAX_TOKEN_DIGITS else None


def check_size(value: object, name: str = "n") -> int:
    """Return ``value`` as a non-negative ``int``, or raise naming the argument.

    Booleans, floats and strings are refused with :class:`TypeError` even when they would convert
    exactly; negative integers raise :class:`ValueError`.

    >>> check_size(3)
    3
    >>> check_size(-1)
    Traceback (most recent call last):
    ...
    catalan.errors.InvalidArgument: n must be a non-negative integer, got -1
    >>> check_size(2.0, "k")
    Traceback (most recent call last):
    ...
    catalan.errors.ArgumentTypeError: k must be an integer, got 2.0 of type float
    """
    result = check_index_arg(value, name)
    if result < 0:
        msg = f"{name} must be a non-negative integer, got {result}"
        raise InvalidArgument(msg)
    return result


def check_index_arg(value: object, name: str) -> int:
    """Return ``value`` as an ``int`` (any sign), refusing booleans and non-integers."""
    if isinstance(value, bool):
        msg = f"{name} must be an integer, got {value!r} of type bool"
        raise ArgumentTypeError(msg)
    try:
        return operator.index(value)  # type: ignore[arg-type]
    except TypeError:
        msg = f"{name} must be an integer, got {value!r} of type {type(value).__name__}"
        raise ArgumentTypeError(msg) from None


def check_optional_size(value: object, name: str = "size") -> int | None:
    """``None``, or ``value`` checked by :func:`check_size` (the ``size=`` of the samplers).

    >>> check_optional_size(None), check_optional_size(3)
    (None, 3)
    """
    return None if value is None else check_size(value, name)
